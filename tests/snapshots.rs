//! Snapshot tests of the command line's reports (issue 12): the text and
//! JSON of `exactwave solve` for the seed's Examples 1 and 2 and two more
//! scenes of `examples/scenes/`, so that any change to a report a user
//! reads is a reviewed diff.
//!
//! The snapshots live in `tests/snapshots/`. After an intended change,
//! review and accept with `cargo insta review` (cargo-insta) or
//! `INSTA_UPDATE=always cargo test --test snapshots` and `git diff`.
//! Reports are written with `-o FILE`, so the text's width is the fixed
//! default, never the terminal's; nothing in them depends on timing.

use std::path::PathBuf;
use std::process::Command;

/// The report of `exactwave solve SCENE --format FORMAT`, written to a file.
fn report(scene: &str, format: &str) -> String {
    let dir = std::env::temp_dir().join(format!("exactwave-snapshots-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let out: PathBuf = dir.join(format!("{scene}.{format}"));
    let path = format!(
        "{}/examples/scenes/{scene}.toml",
        env!("CARGO_MANIFEST_DIR")
    );
    let o = Command::new(env!("CARGO_BIN_EXE_exactwave"))
        .args(["solve", &path, "--format", format, "-o"])
        .arg(&out)
        .output()
        .expect("the binary runs");
    assert!(
        o.status.success(),
        "{scene}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    std::fs::read_to_string(&out).expect("the report was written")
}

fn snapshot(scene: &str) {
    insta::assert_snapshot!(format!("{scene}.txt"), report(scene, "text"));
    insta::assert_snapshot!(format!("{scene}.json"), report(scene, "json"));
}

#[test]
fn seed_example_1_report_is_unchanged() {
    snapshot("seed-example-1");
}

#[test]
fn seed_example_2_report_is_unchanged() {
    snapshot("seed-example-2");
}

#[test]
fn chain_of_three_bodies_report_is_unchanged() {
    snapshot("chain-of-three-bodies");
}

#[test]
fn seed_table2_lambda_2_report_is_unchanged() {
    snapshot("seed-table2-l1_0.2-l2_0.4-l3_0.4-lambda_2");
}
