//! The `exactwave` binary: the README's first command, `solve` in both
//! formats, probes, and the exit status of every kind of failure.

use std::process::{Command, Output};

fn exactwave(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_exactwave"))
        .args(args)
        .output()
        .expect("the binary runs")
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn example(name: &str) -> String {
    format!("{}/examples/scenes/{name}", env!("CARGO_MANIFEST_DIR"))
}

fn temp_scene(name: &str, text: &str) -> String {
    let dir = std::env::temp_dir().join(format!("exactwave-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path.display().to_string()
}

#[test]
fn no_arguments_solves_the_seed_example_1_with_exact_times() {
    let o = exactwave(&[]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    assert!(text.contains("seed example 1"), "{text}");
    // The second collision, which the paper rounds to 1.84.
    assert!(
        text.contains("│ 37/20  ┆ 1.850000 ┆ contact    ┆ collision  │"),
        "{text}"
    );
    assert!(
        text.contains("│ energy   ┆ 9/10 (≈0.900000) ┆ 9/10 (≈0.900000)"),
        "{text}"
    );
}

#[test]
fn json_output_has_the_documented_keys_and_exact_strings() {
    let o = exactwave(&["solve", &example("seed-example-1.toml"), "--format", "json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).expect("valid JSON");
    assert_eq!(v["scene"], "seed example 1");
    assert_eq!(v["until"], "6");
    assert_eq!(
        v["events"][0],
        serde_json::json!({"time": "0", "constraint": "contact", "kind": "collision"})
    );
    let contact = v["constraints"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["name"] == "contact")
        .unwrap();
    assert_eq!(contact["collisions"], 2);
    assert_eq!(contact["separations"], 2);
    let rod1 = v["segments"]
        .as_array()
        .unwrap()
        .iter()
        .find(|s| s["name"] == "rod1")
        .unwrap();
    assert_eq!(rod1["max_abs_velocity"], "1");
    assert_eq!(v["energy"]["initial"], v["energy"]["final"]);
    for key in ["initial", "final", "external_impulse"] {
        assert!(v["momentum"][key].is_string(), "momentum.{key}");
    }
}

#[test]
fn until_overrides_the_scene_and_includes_events_at_that_instant() {
    let o = exactwave(&[
        "solve",
        &example("seed-example-1.toml"),
        "--until",
        "4/5",
        "--format",
        "json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(v["until"], "4/5");
    let times: Vec<&str> = v["events"]
        .as_array()
        .unwrap()
        .iter()
        .map(|e| e["time"].as_str().unwrap())
        .collect();
    assert_eq!(times, ["0", "4/5", "4/5"]);
}

#[test]
fn probes_report_the_state_at_a_section() {
    // rod1 at rest before the impact wave reaches x = 0.1 at t = 0.1? No:
    // the impact wave leaves x = 0.2 at t = 0, so at t = 1/20, x = 1/10 the
    // striker is still undisturbed: v = 1, strain 0, displaced by 1/20.
    let o = exactwave(&[
        "solve",
        &example("seed-example-1.toml"),
        "--probe",
        "rod1:0.1:1/20",
        "--format",
        "json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    let p = &v["probes"][0];
    assert_eq!(
        (p["velocity"].as_str(), p["strain"].as_str()),
        (Some("1"), Some("0"))
    );
    assert_eq!(p["displacement"], "1/20");
}

#[test]
fn bad_scenes_exit_with_status_2_and_name_every_problem() {
    let path = temp_scene(
        "bad.toml",
        "until = \"1\"\n[[segment]]\nname = \"rod2\"\nlength = \"-1/5\"\narea = \"abc\"\n",
    );
    let o = exactwave(&["solve", &path]);
    assert_eq!(o.status.code(), Some(2));
    let err = stderr(&o);
    assert!(
        err.contains(r#"segment "rod2": length must be > 0, got -1/5"#),
        "{err}"
    );
    assert!(
        err.contains(r#"segment "rod2": area "abc" is not an exact number"#),
        "{err}"
    );
    assert!(
        err.contains(r#"segment "rod2": left end is attached to no node"#),
        "{err}"
    );
    assert!(!err.contains("panicked"), "{err}");
}

#[test]
fn an_unreadable_file_exits_with_status_2() {
    let o = exactwave(&["solve", "/nonexistent/scene.toml"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("cannot read scene file /nonexistent/scene.toml: No such file"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn bad_options_exit_with_status_2_and_name_the_option() {
    let o = exactwave(&[
        "solve",
        &example("seed-example-1.toml"),
        "--until",
        "0.2.3",
        "--probe",
        "rod9:0:0",
        "--probe",
        "rod1",
    ]);
    assert_eq!(o.status.code(), Some(2));
    let err = stderr(&o);
    assert!(
        err.contains(r#"option --until: "0.2.3" is not an exact number"#),
        "{err}"
    );
    assert!(
        err.contains(r#"option --probe "rod9:0:0": SEGMENT "rod9" is not a segment of the scene"#),
        "{err}"
    );
    assert!(
        err.contains(r#"option --probe "rod1": must be SEGMENT:X:T"#),
        "{err}"
    );
}

#[test]
fn a_missing_horizon_is_an_error_not_a_default() {
    let path = temp_scene(
        "no-until.toml",
        "[[segment]]\nname = \"a\"\nlength = \"1\"\narea = \"1\"\n[[node]]\nname = \"l\"\nkind = \"free\"\nends = [\"a.left\"]\n[[node]]\nname = \"r\"\nkind = \"free\"\nends = [\"a.right\"]\n",
    );
    let o = exactwave(&["solve", &path]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("scene: until is missing: give it in the scene or with --until"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn the_event_budget_stops_a_run_with_status_1() {
    let o = exactwave(&[
        "solve",
        &example("seed-example-1.toml"),
        "--until",
        "100000",
        "--max-events",
        "1000",
    ]);
    assert_eq!(o.status.code(), Some(1));
    let err = stderr(&o);
    assert!(
        err.contains("the work budget of 1000 events ran out"),
        "{err}"
    );
    assert!(
        err.contains("raise --max-events or shorten --until"),
        "{err}"
    );
    // What was solved is still reported, marked incomplete.
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(out.contains("Collisions and separations"), "{out}");
    let o = exactwave(&[
        "solve",
        &example("seed-example-1.toml"),
        "--until",
        "100000",
        "--max-events",
        "1000",
        "--format",
        "json",
    ]);
    assert_eq!(o.status.code(), Some(1));
    let report: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(report["complete"], false);
    assert!(report["stopped"].as_str().unwrap().contains("ran out"));
    let work = &report["work"];
    let events = work["front_arrivals"].as_u64().unwrap() + work["gap_closures"].as_u64().unwrap();
    assert_eq!(events, 1000);
}
