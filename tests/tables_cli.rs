//! The publication commands of the binary: `domains`, `history` and
//! `solve --format md|latex|csv`, on the seed's Example 1 (values by hand,
//! P-007), and their bad-input errors.

use std::process::{Command, Output};

fn exactwave(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_exactwave"))
        .args(args)
        .output()
        .expect("the binary runs")
}

fn ok(args: &[&str]) -> String {
    let o = exactwave(args);
    assert!(
        o.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    String::from_utf8(o.stdout).unwrap()
}

fn seed() -> String {
    seed_str().to_string()
}

/// I0 is the triangle under the first reflection from the free end: f =
/// phi = 1/2 (v = 1, eps = 0), vertices (0, 0), (0, 1/5), (1/5, 0). I3 is
/// f = 1/4, phi = 1/8: eps = -1/8, v = 3/8, N = 9 (-1/8) = -9/8.
#[test]
fn domains_markdown_lists_the_seed_domains_exactly() {
    let md = ok(&["domains", &seed(), "--segment", "rod1"]);
    assert!(
        md.contains("| rod1 | I0 | 1/2 | 1/2 | 0 | 1 | 0 | (0, 0) (0, 1/5) (1/5, 0) |"),
        "{md}"
    );
    assert!(
        md.contains("| rod1 | I3 | 1/4 | 1/8 | -1/8 | 3/8 | -9/8 |"),
        "{md}"
    );
    assert!(!md.contains("| rod2 |"));
}

/// `--decimals 2` is the paper's presentation (half away from zero: 1/8
/// is 0.13; the paper prints eps = -0.12 in I3).
#[test]
fn domains_with_two_decimals_and_side_by_side() {
    let md = ok(&["domains", &seed(), "--segment", "rod1", "--decimals", "2"]);
    assert!(
        md.contains("| rod1 | I3 | 0.25 | 0.13 | -0.13 | 0.38 | -1.13 |"),
        "{md}"
    );
    let both = ok(&[
        "domains",
        &seed(),
        "--segment",
        "rod1",
        "--both",
        "--decimals",
        "2",
    ]);
    assert!(
        both.contains("| rod1 | I3 | 1/4 | 0.25 | 1/8 | 0.13 | -1/8 | -0.13 | 3/8 | 0.38 |"),
        "{both}"
    );
}

/// The JSON listing has the documented shape; rod2's first two domains
/// share the lowest point (0, 0): II0 (at rest, lying on t = 0) comes
/// before II1 (f = 3/4 behind the impact front), as in the paper.
#[test]
fn domains_json_has_the_documented_shape() {
    let text = ok(&["domains", &seed(), "--format", "json", "--until", "37/20"]);
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    let rod2 = &v["segments"][1];
    assert_eq!(rod2["name"], "rod2");
    assert_eq!(
        rod2["domains"][0],
        serde_json::json!({"label": "II0", "f": "0", "phi": "0", "strain": "0",
            "velocity": "0", "force": "0",
            "vertices": [["0", "0"], ["2/5", "2/5"], ["2/5", "0"]]})
    );
    assert_eq!(rod2["domains"][1]["label"], "II1");
    assert_eq!(rod2["domains"][1]["f"], "3/4");
}

#[test]
fn domains_latex_is_a_booktabs_tabular() {
    let tex = ok(&["domains", &seed(), "--format", "latex", "--until", "1/2"]);
    assert!(
        tex.starts_with("% State domains of seed example 1"),
        "{tex}"
    );
    assert!(
        tex.contains("\\toprule") && tex.contains("\\bottomrule"),
        "{tex}"
    );
    assert!(
        tex.contains("rod1 & I1 & $\\tfrac{1}{2}$ & $\\tfrac{1}{4}$ & $-\\tfrac{1}{4}$"),
        "{tex}"
    );
}

/// The strain gauge in the middle of rod2 (hand history in
/// `src/results/gauge.rs`).
#[test]
fn history_csv_at_a_section() {
    let csv = ok(&["history", &seed(), "--at", "rod2:0.2", "--until", "2"]);
    assert!(
        csv.starts_with("t,strain\n0,0\n1/5,-3/4\n3/5,0\n1,-3/16\n7/5,-9/16\n9/5,3/16\n"),
        "{csv}"
    );
}

/// Displacement at the free end of the striker: v = 1 until the first
/// reflection reaches it at 1/5, then 1/2 until 3/5 (f1 = 1/4 twice): u =
/// 1/5 at 1/5 and 1/5 + 2/5 * 1/2 = 2/5 at 3/5; the last breakpoint is
/// at until.
#[test]
fn history_of_the_displacement_is_piecewise_linear() {
    let text = ok(&[
        "history",
        &seed(),
        "--at",
        "rod1:0",
        "--quantity",
        "displacement",
        "--format",
        "json",
        "--until",
        "3/5",
    ]);
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    assert_eq!(
        v["steps"],
        serde_json::json!([{"t": "0", "value": "0"}, {"t": "1/5", "value": "1/5"},
            {"t": "3/5", "value": "2/5"}])
    );
}

#[test]
fn solve_tables_in_csv_and_markdown() {
    let csv = ok(&["solve", &seed(), "--format", "csv", "--table", "events"]);
    assert!(
        csv.starts_with("t,constraint,event\n0,contact,collision\n"),
        "{csv}"
    );
    assert!(csv.contains("\n37/20,contact,collision\n"), "{csv}");
    let md = ok(&["solve", &seed(), "--format", "md", "--table", "account"]);
    // Lossless and without loads: no work from outside, nothing dissipated;
    // the momentum starts as the striker's (M = 9/5, v = 1).
    assert!(md.contains("| energy | 9/10 | 9/10 | 0 | 0 |"), "{md}");
    assert!(md.contains("| momentum | 9/5 | "), "{md}");
}

/// Bodies at until = 4/5, by hand from the velocities of the seed's Fig.
/// 3b (P-007): rod1 is uniform with f = phi = 1/8 (v = 1/4, no strain):
/// P = 9/5 * 1/4 = 9/20, kinetic 9/5 * (1/4)^2 / 2 = 9/160. rod2 has f =
/// phi = 3/8 (v = 3/4, no strain), rod3 f = 9/8, phi = 0 (v = 9/8, eps =
/// -9/8): P = 3 * 2/5 * 3/4 + 2/5 * 9/8 = 27/20, V = 27/20 / (8/5) =
/// 27/32, kinetic 27/80 + 81/320 = 189/320, strain 2/5 * (9/8)^2 / 2 =
/// 81/320. (Energy 9/160 + 189/320 + 81/320 = 9/10.)
#[test]
fn solve_bodies_table_at_the_first_separation() {
    let csv = ok(&[
        "solve",
        &seed(),
        "--format",
        "csv",
        "--table",
        "bodies",
        "--until",
        "4/5",
    ]);
    assert!(
        csv.starts_with(
            "body,mass,momentum,velocity,kinetic energy,strain energy\nrod1,9/5,9/20,1/4,9/160,0\n"
        ),
        "{csv}"
    );
    assert!(
        csv.contains("\nrod2+rod3,8/5,27/20,27/32,189/320,81/320\n"),
        "{csv}"
    );
}

#[test]
fn bad_sections_and_horizons_are_named_together() {
    let o = exactwave(&["history", &seed(), "--at", "rod9:0.1", "--until=-1"]);
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("rod9") && err.contains("--until"), "{err}");
    let o = exactwave(&["domains", &seed(), "--segment", "nope"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("\"nope\""));
    let o = exactwave(&["history", &seed(), "--at", "rod1:1"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("0 <= X <= 1/5"));
}

fn temp(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("exactwave-tables-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

/// The figure commands write well-formed SVG and HTML to `-o`.
#[test]
fn figure_commands_write_their_files() {
    let cases: [(&str, Vec<&str>); 4] = [
        (
            "lattice.svg",
            vec!["lattice", "--from", "1", "--until", "2", "--labels"],
        ),
        ("gap.svg", vec!["plot", "--gap", "contact"]),
        ("profile.svg", vec!["plot", "--profile", "29/10"]),
        ("report.html", vec!["report"]),
    ];
    for (file, args) in cases {
        let path = temp(file);
        let path_text = path.display().to_string();
        let mut all = vec![args[0], seed_str()];
        all.extend(&args[1..]);
        all.extend(["-o", &path_text]);
        assert_eq!(ok(&all), "", "{file}: nothing on standard output");
        let text = std::fs::read_to_string(&path).unwrap();
        let options = roxmltree::ParsingOptions {
            allow_dtd: true,
            ..Default::default()
        };
        roxmltree::Document::parse_with_options(&text, options)
            .unwrap_or_else(|e| panic!("{file}: {e}"));
    }
}

fn seed_str() -> &'static str {
    concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/scenes/seed-example-1.toml"
    )
}

#[test]
fn plot_and_lattice_options_are_checked() {
    let o = exactwave(&["plot", seed_str(), "--gap", "rod1"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("\"rod1\" is not a contact or barrier"));
    let o = exactwave(&["plot", seed_str(), "--gap", "contact", "--energy"]);
    assert_eq!(o.status.code(), Some(2), "one plot at a time");
    let o = exactwave(&[
        "lattice",
        seed_str(),
        "--from",
        "3",
        "--until",
        "2",
        "--size",
        "5:5",
    ]);
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("--from") && err.contains("--size"), "{err}");
}

/// A run that stops on its budget fails (exit 1) and leaves no file.
#[test]
fn a_run_over_budget_writes_no_figure() {
    let path = temp("over-budget.svg");
    let path_text = path.display().to_string();
    let o = exactwave(&["lattice", seed_str(), "--max-events", "5", "-o", &path_text]);
    assert_eq!(o.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&o.stderr).contains("raise --max-events"));
    assert!(!path.exists());
}
