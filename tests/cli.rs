//! The `exactwave` binary: the README's first command, `solve` in both
//! formats, probes, stdin and `-o`, closed pipes, errors as text and JSON,
//! completions and the man page, and the exit status of every kind of
//! failure.

use std::io::Write;
use std::process::{Command, Output, Stdio};

use assert_cmd::cargo::cargo_bin_cmd;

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
    assert!(text.contains("solved exactly up to t = 6"), "{text}");
    // The second collision, which the paper rounds to 1.84.
    assert!(
        text.contains("│ 37/20 = 1.85     ┆ contact    ┆ collision  │"),
        "{text}"
    );
    // 289/70 = 4.128571428…: six significant digits, marked rounded.
    assert!(text.contains("│ 289/70 ≈ 4.12857 ┆ barrier"), "{text}");
    assert!(
        text.contains("│ energy   ┆ 9/10 = 0.9 ┆ 9/10 = 0.9 "),
        "{text}"
    );
}

#[test]
fn text_report_fits_100_columns_off_a_terminal_and_echoes_the_segments() {
    let text = stdout(&exactwave(&[]));
    let widest = text.lines().map(|l| l.chars().count()).max().unwrap();
    assert!(widest <= 100, "{widest} columns:\n{text}");
    // Z = E A / c and tau = L / c of the seed's rods (E = c = 1): the areas
    // 9, 3, 1 and the lengths 0.2, 0.4, 0.4.
    for row in [
        "│ rod1    ┆ 9                     ┆ 1/5 = 0.2 ",
        "│ rod2    ┆ 3                     ┆ 2/5 = 0.4 ",
        "│ rod3    ┆ 1                     ┆ 2/5 = 0.4 ",
    ] {
        assert!(text.contains(row), "{row}\n{text}");
    }
    // Where the maxima are reached, each with its decimal: rod1's |strain|
    // 23/64 at x = 19/120, t = 101/40 (tests/seed_paper.rs derives them).
    assert!(text.contains("23/64 ="), "{text}");
    assert!(text.contains("19/120 ≈"), "{text}");
    assert!(text.contains("101/40 = 2.525"), "{text}");
    // The work counters say what they count.
    assert!(
        text.contains("a grazing touch counts a gap closure but"),
        "{text}"
    );
}

#[test]
fn text_report_with_f64_says_approximately() {
    let o = exactwave(&["solve", &example("seed-example-1.toml"), "--numbers", "f64"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    assert!(text.contains("solved approximately up to t = 6"), "{text}");
    assert!(!text.contains("exactly"), "{text}");
    assert!(!text.contains("exact rationals"), "{text}");
}

/// A steel bar in SI units, free at both ends: c = 5000 m/s, L = 0.06 m, so
/// tau = 0.06 / 5000 = 3/250000 s = 1.2e-5 s; Z = E A / c = 2.1e11 · 1e-4 /
/// 5000 = 4200. No constraint: the event and constraint tables are empty.
#[test]
fn text_report_prints_si_scales_in_scientific_notation_and_empty_tables_as_none() {
    let path = temp_scene(
        "si-bar.toml",
        r#"
name = "steel bar"
until = "0.0001"
[[segment]]
name = "bar"
length = "0.06"
area = "1e-4"
modulus = "2.1e11"
wave_speed = "5000"
velocity = "1"
[[node]]
name = "left"
kind = "free"
ends = ["bar.left"]
[[node]]
name = "right"
kind = "free"
ends = ["bar.right"]
"#,
    );
    let o = exactwave(&["solve", &path]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    assert!(text.contains("up to t = 1/10000 = 0.0001"), "{text}");
    assert!(text.contains("│ bar     ┆ 4200 "), "{text}");
    assert!(text.contains("3/250000 = 1.2e-5"), "{text}");
    assert!(
        text.contains("Collisions and separations\nnone\n"),
        "{text}"
    );
    assert!(text.contains("Constraints\nnone\n"), "{text}");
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

/// A segment given in pieces is addressed by its own name, `X` along the
/// whole of it (it once had to be `NAME[k]` and `X` along the piece, and
/// the error gave no hint): a bar at rest whose right half moves at v = 1,
/// probed at t = 0 at 3/4 (in `bar[2]`, at 1/4 along it), at the cut 1/2
/// (the right-hand piece, at its left end) and at 1/4; a section past its
/// length is refused with the whole length.
#[test]
fn a_segment_given_in_pieces_is_probed_by_its_own_name() {
    let path = temp_scene(
        "pieces.toml",
        r#"until = "1"
[[segment]]
name = "bar"
length = "1"
area = "1"
[[segment.initial]]
from = "0"
to = "1/2"
[[segment.initial]]
from = "1/2"
to = "1"
velocity = "1"
[[node]]
name = "a"
kind = "free"
ends = ["bar.left"]
[[node]]
name = "b"
kind = "free"
ends = ["bar.right"]
"#,
    );
    let o = exactwave(&[
        "solve",
        &path,
        "--probe",
        "bar:3/4:0",
        "--probe",
        "bar:1/2:0",
        "--probe",
        "bar:1/4:0",
        "--probe",
        "bar[1]:1/4:0",
        "--format",
        "json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    let probe = |k: usize| {
        let p = &v["probes"][k];
        (
            p["segment"].as_str().unwrap().to_string(),
            p["x"].as_str().unwrap().to_string(),
            p["velocity"].as_str().unwrap().to_string(),
        )
    };
    let owned = |(s, x, v): (&str, &str, &str)| (s.to_string(), x.to_string(), v.to_string());
    assert_eq!(probe(0), owned(("bar[2]", "1/4", "1")));
    // At the cut the weld between the pieces has already met the two
    // velocities halfway, just after t = 0.
    assert_eq!(probe(1), owned(("bar[2]", "0", "1/2")));
    assert_eq!(probe(2), owned(("bar[1]", "1/4", "0")));
    assert_eq!(probe(3), probe(2));
    let o = exactwave(&["solve", &path, "--probe", "bar:5/4:0", "--probe", "rod:0:0"]);
    assert_eq!(o.status.code(), Some(2));
    let err = stderr(&o);
    assert!(
        err.contains("must be within the segment, 0 <= X <= 1, got 5/4"),
        "{err}"
    );
    assert!(
        err.contains(r#"SEGMENT "rod" is not a segment of the scene"#),
        "{err}"
    );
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

/// A scene whose velocity was `1` and a million zeros took over a minute
/// to read: one number's text is at most 100,000 characters, in a scene
/// and in an option, refused at once with exit 2.
#[test]
fn overlong_numbers_exit_2_before_they_are_read() {
    let velocity = format!("velocity = \"1{}\"", "0".repeat(1_000_000));
    let path = edited_example_1("long-number.toml", "velocity = \"1\"", &velocity);
    let o = exactwave(&["solve", &path]);
    assert_eq!(o.status.code(), Some(2));
    let err = stderr(&o);
    assert!(
        err.contains(r#"segment "rod1": velocity "10000000000000000000"… has 1000001 characters, more than the 100000 accepted for one number"#),
        "{err}"
    );
    let until = format!("0.{}1", "0".repeat(100_000));
    let o = exactwave(&["solve", &example("seed-example-1.toml"), "--until", &until]);
    assert_eq!(o.status.code(), Some(2));
    let err = stderr(&o);
    assert!(
        err.contains(r#"option --until: "0.000000000000000000"… has 100003 characters"#),
        "{err}"
    );
}

/// `solve` with no horizon anywhere proves the end of impact (P-011): a
/// free bar with no constraint has nothing to end, proven with no end
/// time (P-011-no-impact).
#[test]
fn solve_without_a_horizon_proves_the_end_of_impact() {
    let path = temp_scene(
        "no-until-solve.toml",
        "[[segment]]\nname = \"a\"\nlength = \"1\"\narea = \"1\"\n[[node]]\nname = \"l\"\nkind = \"free\"\nends = [\"a.left\"]\n[[node]]\nname = \"r\"\nkind = \"free\"\nends = [\"a.right\"]\n",
    );
    let o = exactwave(&["solve", &path]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let out = String::from_utf8_lossy(&o.stdout).into_owned();
    assert!(
        out.contains("End of impact: proven — no constraint ever closed (no impact, no T_II)"),
        "{out}"
    );
}

/// Commands that need a horizon to draw or list up to (`domains`) still
/// refuse to guess one.
#[test]
fn a_missing_horizon_is_an_error_not_a_default() {
    let path = temp_scene(
        "no-until.toml",
        "[[segment]]\nname = \"a\"\nlength = \"1\"\narea = \"1\"\n[[node]]\nname = \"l\"\nkind = \"free\"\nends = [\"a.left\"]\n[[node]]\nname = \"r\"\nkind = \"free\"\nends = [\"a.right\"]\n",
    );
    let o = exactwave(&["domains", &path]);
    assert_eq!(o.status.code(), Some(2));
    // Named under the file, like every problem of the scene.
    assert!(
        stderr(&o).contains(&format!(
            "{path}: 1 problem:\nscene: until is missing: give it in the scene or with --until"
        )),
        "{}",
        stderr(&o)
    );
}

/// Example 1 beyond what 1000 events can solve, with a JSON report. The
/// horizon 50 passes the work estimate (2 × 50 × (5 + 5/2 + 5/2) = 1000
/// events), so the run starts, and stops on the budget (it needs 1626).
fn over_budget_in_json() -> Output {
    exactwave(&[
        "solve",
        &example("seed-example-1.toml"),
        "--until",
        "50",
        "--max-events",
        "1000",
        "--format",
        "json",
    ])
}

#[test]
fn the_event_budget_stops_a_run_with_status_1() {
    let o = exactwave(&[
        "solve",
        &example("seed-example-1.toml"),
        "--until",
        "50",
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
    let o = over_budget_in_json();
    assert_eq!(o.status.code(), Some(1));
    let report: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(report["complete"], false);
    assert!(report["stopped"].as_str().unwrap().contains("ran out"));
    let work = &report["work"];
    let events = work["front_arrivals"].as_u64().unwrap() + work["gap_closures"].as_u64().unwrap();
    assert_eq!(events, 1000);
}

#[test]
fn a_closed_pipe_is_a_quiet_exit() {
    // The reading end is closed before the binary writes (it is still
    // waiting for its scene on stdin), as `exactwave solve … | head -1` does
    // once head has its line.
    let mut child = Command::new(env!("CARGO_BIN_EXE_exactwave"))
        .args(["solve", "-"])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take());
    let scene = std::fs::read_to_string(example("seed-example-1.toml")).unwrap();
    let mut stdin = child.stdin.take().unwrap();
    stdin.write_all(scene.as_bytes()).unwrap();
    drop(stdin);
    let o = child.wait_with_output().unwrap();
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert_eq!(stderr(&o), "");
}

#[test]
fn a_negative_until_reaches_the_validator() {
    let o = exactwave(&["solve", &example("seed-example-1.toml"), "--until", "-1"]);
    assert_eq!(o.status.code(), Some(2));
    let err = stderr(&o);
    assert!(
        err.contains("option --until: must be >= 0, got -1"),
        "{err}"
    );
    assert!(!err.contains("unexpected argument"), "{err}");
}

#[test]
fn a_scene_on_stdin_solves_like_the_file() {
    let path = example("seed-example-1.toml");
    let scene = std::fs::read_to_string(&path).unwrap();
    let from_stdin = cargo_bin_cmd!("exactwave")
        .args(["solve", "-", "--format", "json"])
        .write_stdin(scene.clone())
        .output()
        .unwrap();
    assert!(from_stdin.status.success(), "{}", stderr(&from_stdin));
    let from_file = exactwave(&["solve", &path, "--format", "json"]);
    assert_eq!(stdout(&from_stdin), stdout(&from_file));
    // An unnamed scene on stdin is called "stdin"; its errors name <stdin>.
    let unnamed = scene.replace("name = \"seed example 1\"", "");
    assert_ne!(unnamed, scene, "the example names itself");
    let o = cargo_bin_cmd!("exactwave")
        .args(["solve", "-", "--format", "json"])
        .write_stdin(unnamed)
        .output()
        .unwrap();
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(v["scene"], "stdin");
    let o = cargo_bin_cmd!("exactwave")
        .args(["solve", "-"])
        .write_stdin("until = 1.5\n")
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).starts_with("error: <stdin>: 2 problems:"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn output_option_writes_the_report_to_a_file() {
    let path = example("seed-example-1.toml");
    let out = temp_scene("report.json", "");
    let o = exactwave(&["solve", &path, "--format", "json", "-o", &out]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(stdout(&o), "");
    let written = std::fs::read_to_string(&out).unwrap();
    assert_eq!(
        written,
        stdout(&exactwave(&["solve", &path, "--format", "json"]))
    );

    let o = exactwave(&["solve", &path, "--output", "/nonexistent/dir/report.txt"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("cannot write the report to /nonexistent/dir/report.txt"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn help_says_a_bare_exactwave_solves_example_1_and_shows_examples() {
    let o = exactwave(&["--help"]);
    assert!(o.status.success());
    let text = stdout(&o);
    assert!(
        text.contains("With no command, `exactwave` solves the seed paper's Example 1"),
        "{text}"
    );
    assert!(text.contains("Examples:"), "{text}");
    assert!(
        text.contains("cat scene.toml | exactwave solve -"),
        "{text}"
    );
    let o = exactwave(&["solve", "--help"]);
    assert!(stdout(&o).contains("Examples:"), "{}", stdout(&o));
    assert!(stdout(&o).contains("-o, --output <FILE>"), "{}", stdout(&o));
}

#[test]
fn with_json_format_errors_are_a_json_object_on_stderr() {
    let path = temp_scene(
        "bad-json.toml",
        "until = \"1\"\n[[segment]]\nname = \"rod2\"\nlength = \"-1/5\"\narea = \"abc\"\n",
    );
    let o = exactwave(&["solve", &path, "--format", "json"]);
    assert_eq!(o.status.code(), Some(2));
    assert_eq!(stdout(&o), "");
    let v: serde_json::Value = serde_json::from_str(&stderr(&o)).expect("JSON on stderr");
    assert_eq!(v["exit_status"], 2);
    assert_eq!(v["file"], path.as_str());
    let problems: Vec<(String, String, String)> = v["problems"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| {
            let s = |k: &str| p[k].as_str().unwrap_or("").to_string();
            (s("item"), s("field"), s("message"))
        })
        .collect();
    let want = |item: &str, field: &str, message: &str| {
        (item.to_string(), field.to_string(), message.to_string())
    };
    assert_eq!(
        problems,
        [
            // In the order found: the number as read, then the network.
            want(
                r#"segment "rod2""#,
                "area",
                r#""abc" is not an exact number (write "3", "37/20", "0.2" or "1.5e-3")"#
            ),
            want(r#"segment "rod2""#, "length", "must be > 0, got -1/5"),
            want(r#"segment "rod2""#, "", "left end is attached to no node"),
            want(r#"segment "rod2""#, "", "right end is attached to no node"),
        ]
    );

    // An error that is not a list of problems is one problem without item.
    let o = exactwave(&["solve", "/nonexistent/scene.toml", "--format", "json"]);
    assert_eq!(o.status.code(), Some(2));
    let v: serde_json::Value = serde_json::from_str(&stderr(&o)).expect("JSON on stderr");
    assert_eq!(v["problems"][0]["item"], serde_json::Value::Null);
    assert!(
        v["problems"][0]["message"]
            .as_str()
            .unwrap()
            .starts_with("cannot read scene file /nonexistent/scene.toml"),
        "{v}"
    );

    // A run that stops on its budget: exit 1, JSON too.
    let o = over_budget_in_json();
    assert_eq!(o.status.code(), Some(1));
    let v: serde_json::Value = serde_json::from_str(&stderr(&o)).expect("JSON on stderr");
    assert_eq!(v["exit_status"], 1);
}

#[test]
fn completions_and_the_man_page_are_generated() {
    for shell in ["bash", "zsh", "fish", "elvish", "powershell"] {
        let o = exactwave(&["completions", shell]);
        assert!(o.status.success(), "{shell}: {}", stderr(&o));
        assert!(stdout(&o).contains("exactwave"), "{shell}");
        // Subcommands and their options are completed.
        assert!(stdout(&o).contains("max-events"), "{shell}");
    }
    let o = exactwave(&["completions", "tcsh"]);
    assert_eq!(o.status.code(), Some(2));
    let o = exactwave(&["man"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let man = stdout(&o);
    assert!(man.contains(".TH exactwave 1"), "{man}");
    assert!(man.contains("seed paper"), "{man}");
}

/// Whether `part` is found in `whole`: every key of an object with a
/// matching value, every element of an array matching some element.
fn is_part_of(part: &serde_json::Value, whole: &serde_json::Value) -> bool {
    use serde_json::Value;
    match (part, whole) {
        (Value::Object(p), Value::Object(w)) => p
            .iter()
            .all(|(k, v)| w.get(k).is_some_and(|wv| is_part_of(v, wv))),
        (Value::Array(p), Value::Array(w)) => {
            p.iter().all(|pv| w.iter().any(|wv| is_part_of(pv, wv)))
        }
        _ => part == whole,
    }
}

/// The README's abridged JSON report is what the binary prints, row for row.
#[test]
fn readme_json_report_is_part_of_the_real_one() {
    let readme =
        std::fs::read_to_string(format!("{}/README.md", env!("CARGO_MANIFEST_DIR"))).unwrap();
    let section = readme.split("## The JSON report").nth(1).unwrap();
    let block = section.split("```json").nth(1).unwrap();
    let block = block.split("```").next().unwrap();
    let documented: serde_json::Value = serde_json::from_str(block).expect("README JSON parses");
    let o = exactwave(&["solve", &example("seed-example-1.toml"), "--format", "json"]);
    let actual: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert!(
        is_part_of(&documented, &actual),
        "README:\n{documented:#}\nactual:\n{actual:#}"
    );
}

/// Every command line of the README's command-line section runs as written
/// (on the seed's Example 1; lines with shell redirections are run by the
/// tests above).
#[test]
fn readme_command_lines_run_as_written() {
    let readme =
        std::fs::read_to_string(format!("{}/README.md", env!("CARGO_MANIFEST_DIR"))).unwrap();
    let section = readme.split("## The command line").nth(1).unwrap();
    let block = section.split("```sh").nth(1).unwrap();
    let block = block.split("```").next().unwrap();
    let scene = example("seed-example-1.toml");
    let report = temp_scene("readme-report.txt", "");
    let mut ran = 0;
    for line in block.lines() {
        let command = line.split('#').next().unwrap().trim();
        if command.is_empty() || command.contains(['<', '>', '|']) {
            continue;
        }
        let words: Vec<&str> = command
            .split_whitespace()
            .map(|w| match w {
                "SCENE.toml" => scene.as_str(),
                "report.txt" => report.as_str(),
                w => w,
            })
            .collect();
        assert_eq!(words[0], "exactwave", "{line}");
        let o = exactwave(&words[1..]);
        assert!(o.status.success(), "{line}: {}", stderr(&o));
        ran += 1;
    }
    assert!(ran >= 8, "only {ran} README lines ran");
}

/// A run to the end of impact with no horizon anywhere has the budget of a
/// map's point by default, `TO_THE_END_MAX_EVENTS` (200,000): a bar bouncing
/// between two walls never stops, and the run ends "not proven" (exit 0)
/// after exactly that many events; `--max-events` still sets it.
#[test]
fn a_run_to_the_end_without_a_horizon_has_its_own_default_budget() {
    let bounce = temp_scene(
        "bounce.toml",
        "name = \"bounce\"\n[[segment]]\nname = \"bar\"\nlength = \"1\"\narea = \"1\"\n\
         velocity = \"1\"\n[[node]]\nname = \"left_wall\"\nkind = \"barrier\"\ngap = \"1/2\"\n\
         ends = [\"bar.left\"]\n[[node]]\nname = \"right_wall\"\nkind = \"barrier\"\n\
         gap = \"1/2\"\nends = [\"bar.right\"]\n",
    );
    let events = |extra: &[&str]| {
        let mut args = vec!["solve", bounce.as_str(), "--format", "json"];
        args.extend_from_slice(extra);
        let o = exactwave(&args);
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
        let report: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        assert_eq!(report["end_of_impact"]["proven"], false);
        let work = &report["work"];
        work["front_arrivals"].as_u64().unwrap() + work["gap_closures"].as_u64().unwrap()
    };
    assert_eq!(events(&[]), exactwave::engine::TO_THE_END_MAX_EVENTS);
    assert_eq!(events(&["--max-events", "5000"]), 5000);
}

/// A long run's instants are hundreds of digits: the budget message gives
/// them by their decimal and sizes (a short one whole), and the one it says
/// the results hold up to is the report's exact `until`.
#[test]
fn a_budget_message_gives_long_instants_by_their_decimal() {
    let o = exactwave(&[
        "solve",
        &example("chain-of-three-bodies.toml"),
        "--until",
        "40",
        "--max-events",
        "3000",
        "--format",
        "json",
    ]);
    assert_eq!(o.status.code(), Some(1));
    let err = stderr(&o);
    let report: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let until = report["until"].as_str().unwrap();
    assert!(until.len() > exactwave::number::LONGEST_EXACT, "{until}");
    let (n, d) = until.split_once('/').unwrap();
    let (decimal, _) =
        exactwave::number::significant(&exactwave::number::parse_exact(until).unwrap());
    let held = format!(
        "the results hold up to t ≈ {decimal} [{}/{} digits]",
        n.len(),
        d.len()
    );
    assert!(err.contains(&held), "{err}");
    assert!(!err.contains(until), "{err}");
    // The instant the budget ran out at is short here: whole.
    assert!(err.contains("ran out at t = "), "{err}");
    assert!(err.lines().all(|l| l.len() < 300), "{err}");
}

/// Without a horizon, a run that runs out of its work budget is "not
/// proven by t = …": exit status 0, the flag and the reason in the report
/// (P-011-run); with a horizon before the end, the same flag, no failure.
#[test]
fn an_unproven_end_is_reported_not_failed() {
    let text = std::fs::read_to_string(example("seed-example-1.toml")).unwrap();
    let no_until: String = text
        .lines()
        .filter(|l| !l.starts_with("until"))
        .map(|l| format!("{l}\n"))
        .collect();
    let path = temp_scene("example-1-no-until.toml", &no_until);
    let o = exactwave(&["solve", &path, "--max-events", "10", "--format", "json"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let r: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    let e = &r["end_of_impact"];
    assert_eq!(e["proven"], false);
    assert_eq!(e["outcome"], "not proven");
    assert!(e["not_proven_by"].is_string(), "{e}");
    assert!(e["reason"].as_str().unwrap().contains("budget"), "{e}");
    // Fully solved, the same scene ends at 17/4 with two repeated collisions.
    let o = exactwave(&["solve", &path, "--format", "json"]);
    let r: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(r["end_of_impact"]["end"], "17/4");
    assert_eq!(r["measures"]["T_II"], "17/4");
    assert_eq!(r["measures"]["repeated_collisions_total"], 2);
    // A horizon before the end: not proven by it, and no failure.
    let o = exactwave(&["solve", &path, "--until", "4", "--format", "json"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let r: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(r["end_of_impact"]["not_proven_by"], "4");
    assert_eq!(r["measures"]["T_II"], serde_json::Value::Null);
}

/// Example 1 with one edit to its scene text.
fn edited_example_1(name: &str, from: &str, to: &str) -> String {
    let text = std::fs::read_to_string(example("seed-example-1.toml")).unwrap();
    assert!(text.contains(from), "{from:?} is in the scene");
    temp_scene(name, &text.replacen(from, to, 1))
}

/// Runs `solve` on a scene, the report to a file.
fn solve_to_file(path: &str) -> Output {
    let out = std::env::temp_dir().join(format!("exactwave-runaway-{}.txt", std::process::id()));
    exactwave(&["solve", path, "-o", &out.display().to_string()])
}

/// Runaway scenes are refused before solving (exit 1), with the estimate
/// and how to go ahead; they used to grind for minutes without a word.
#[test]
fn runaway_tiny_segment_is_refused_at_once() {
    let path = edited_example_1("tiny.toml", "length = \"0.2\"", "length = \"1e-1000\"");
    let path = {
        let text = std::fs::read_to_string(&path).unwrap();
        temp_scene(
            "tiny10.toml",
            &text.replacen("until = \"6\"", "until = \"10\"", 1),
        )
    };
    let o = solve_to_file(&path);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    let err = stderr(&o);
    // 2 × 10 / 1e-1000 from rod1 alone: 2e1001 (the others add 1e2 or so).
    assert!(err.contains("about 2.000e1001 events"), "{err}");
    assert!(err.contains("the shortest τ = 1.000e-1000"), "{err}");
    assert!(err.contains("refused before solving"), "{err}");
    // No budget that large exists: only a shorter horizon is suggested.
    assert!(!err.contains("raise --max-events"), "{err}");
    assert!(
        err.contains("shorten --until to at most 5.000e-994"),
        "{err}"
    );
}

#[test]
fn runaway_long_horizon_is_refused_at_once() {
    let path = edited_example_1("long.toml", "until = \"6\"", "until = \"1e6\"");
    let o = solve_to_file(&path);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    let err = stderr(&o);
    // 2 × 10^6 × (1/τ = 5 + 5/2 + 5/2) = 2 × 10^7 > 10^7 (the default).
    assert!(err.contains("about 20000000 events"), "{err}");
    assert!(err.contains("budget of 10000000 events"), "{err}");
    // 10^7 events cover 10^7 / 20 = 500000 by the same estimate.
    assert!(
        err.contains(
            "raise --max-events to 20000000 or more, or shorten --until to at most 500000"
        ),
        "{err}"
    );
}

/// A gap of 1e-20 in Example 1: no runaway here (the closure at 1e-20 is
/// one more instant), and the run completes promptly.
#[test]
fn runaway_tiny_gap_completes_promptly() {
    let path = edited_example_1(
        "gap.toml",
        "ends = [\"rod1.right\", \"rod2.left\"]",
        "ends = [\"rod1.right\", \"rod2.left\"]\ngap = \"1e-20\"",
    );
    let o = solve_to_file(&path);
    assert!(o.status.success(), "{}", stderr(&o));
}

/// On a terminal, the text report's tables fit the terminal's width; with
/// stdout piped they take the fixed 100 columns, even when a terminal of
/// another width is at hand (`TextOptions::for_stdout`). util-linux
/// `script` runs the binary on a pseudo-terminal set to 72 columns.
#[cfg(target_os = "linux")]
#[test]
fn text_report_fits_the_terminal_on_a_terminal_and_100_columns_when_piped() {
    let exe = env!("CARGO_BIN_EXE_exactwave");
    let widest_table_line = |command: &str| {
        let o = Command::new("script")
            .args(["-qec", &format!("stty cols 72; {command}"), "/dev/null"])
            .output()
            .expect("util-linux script runs");
        assert!(o.status.success(), "{}", stderr(&o));
        stdout(&o)
            .lines()
            .filter(|l| l.starts_with(['┌', '│', '╞', '└']))
            .map(|l| l.trim_end_matches('\r').chars().count())
            .max()
            .expect("the report has tables")
    };
    // stderr (the progress bar) is dropped: only the report is measured.
    assert!(widest_table_line(&format!("'{exe}' 2>/dev/null")) <= 72);
    assert_eq!(
        widest_table_line(&format!("'{exe}' 2>/dev/null | cat")),
        100
    );
}

/// `--all-digits` prints every exact value of the text report whole; by
/// default the chain of three bodies at t = 12, whose event times run to
/// hundreds of digits, shows those by their decimal and sizes.
#[test]
fn all_digits_prints_long_exact_values_whole() {
    let chain = example("chain-of-three-bodies.toml");
    let short = stdout(&exactwave(&["solve", &chain, "--until", "12"]));
    assert!(short.contains(" digits]"), "{short}");
    let o = exactwave(&["solve", &chain, "--until", "12", "--all-digits"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let whole = stdout(&o);
    assert!(!whole.contains(" digits]"));
    assert!(whole.len() > short.len());
}

/// `--table`, `--decimals` and `--both` shape the tables of `--format md`,
/// `latex` and `csv`: with the text report or JSON they are refused, each
/// named, where they were once ignored without a word.
#[test]
fn table_options_with_another_format_are_refused_not_ignored() {
    let scene = example("seed-example-1.toml");
    for format in ["text", "json"] {
        let o = exactwave(&[
            "solve",
            &scene,
            "--format",
            format,
            "--table",
            "events",
            "--decimals",
            "3",
            "--both",
        ]);
        assert_eq!(o.status.code(), Some(2), "{format}");
        let err = stderr(&o);
        for flag in ["--table", "--decimals", "--both"] {
            assert!(
                err.contains(flag)
                    && err.contains("applies to the tables of --format md, latex or csv"),
                "{format} {flag}: {err}"
            );
        }
    }
    let o = exactwave(&[
        "solve",
        &scene,
        "--format",
        "md",
        "--table",
        "events",
        "--decimals",
        "3",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
}

/// `--decimals` is at most 1000: 65536 once panicked in the formatter
/// (exit 101), and a million spent seconds per value.
#[test]
fn decimals_past_the_limit_are_refused_not_a_panic() {
    let scene = example("seed-example-1.toml");
    for args in [
        vec![
            "solve",
            scene.as_str(),
            "--format",
            "md",
            "--decimals",
            "65536",
        ],
        vec![
            "domains",
            scene.as_str(),
            "--format",
            "md",
            "--decimals",
            "1001",
        ],
    ] {
        let o = exactwave(&args);
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        let err = stderr(&o);
        assert!(
            err.contains("--decimals") && !err.contains("panicked"),
            "{err}"
        );
    }
    let o = exactwave(&[
        "solve",
        &scene,
        "--format",
        "md",
        "--decimals",
        "1000",
        "--table",
        "events",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
}

/// A negative time given to any command is the same refusal, naming the
/// option (`domains`, `history`, `lattice`, `plot`, `report` and `map`
/// once left `-1` to the argument parser: "unexpected argument '-1'", and
/// `map --until=-1` ran every point, "not proven").
#[test]
fn negative_times_are_refused_alike_by_every_command() {
    let scene = example("seed-example-1.toml");
    let template = format!(
        "{}/examples/templates/bar-toward-wall.toml",
        env!("CARGO_MANIFEST_DIR")
    );
    let svg = std::env::temp_dir().join(format!("exactwave-neg-{}.svg", std::process::id()));
    let svg = svg.to_str().unwrap();
    for args in [
        vec!["solve", scene.as_str(), "--until", "-1"],
        vec!["domains", scene.as_str(), "--until", "-1"],
        vec!["history", scene.as_str(), "--at", "rod1:0", "--until", "-1"],
        vec!["lattice", scene.as_str(), "--until", "-1", "-o", svg],
        vec!["report", scene.as_str(), "--until", "-1", "-o", svg],
        vec!["sweep", template.as_str(), "--until", "-1"],
        vec![
            "map",
            template.as_str(),
            "--x",
            "v=-1:1:3",
            "--y",
            "g=1:2:2",
            "--until",
            "-1",
            "-o",
            svg,
        ],
    ] {
        let o = exactwave(&args);
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        assert!(
            stderr(&o).contains("option --until: must be >= 0, got -1"),
            "{args:?}: {}",
            stderr(&o)
        );
    }
    let o = exactwave(&["lattice", &scene, "--from", "-1", "-o", svg]);
    assert!(
        stderr(&o).contains("option --from: T0 must be within the solved time"),
        "{}",
        stderr(&o)
    );
    let o = exactwave(&["plot", &scene, "--profile", "-1", "-o", svg]);
    assert!(
        stderr(&o).contains("option --profile: T must be within the solved time"),
        "{}",
        stderr(&o)
    );
}

/// With `--format json` every error is the one JSON object on stderr: the
/// argument parser's refusals too (they were its plain text), and the
/// scene problems of `domains` and `history` (they were text).
#[test]
fn json_runs_report_every_error_as_json() {
    let scene = example("seed-example-1.toml");
    let bad = temp_scene("bad-json.toml", "[[segment]]\nname = \"a\"\n");
    for (args, expected) in [
        (
            vec!["solve", scene.as_str(), "--format", "json", "--bogus"],
            "unexpected argument '--bogus'",
        ),
        (
            vec!["solve", scene.as_str(), "--format=json", "--numbers", "big"],
            "invalid value 'big'",
        ),
        (
            vec![
                "solve",
                scene.as_str(),
                "--format",
                "json",
                "--max-events",
                "-1",
            ],
            "-1",
        ),
        (
            vec!["domains", bad.as_str(), "--format", "json"],
            "length is missing",
        ),
        (
            vec![
                "history",
                bad.as_str(),
                "--at",
                "a:0",
                "--until",
                "1",
                "--format",
                "json",
            ],
            "length is missing",
        ),
    ] {
        let o = exactwave(&args);
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        let e: serde_json::Value = serde_json::from_str(&stderr(&o))
            .unwrap_or_else(|err| panic!("{args:?}: not one JSON object ({err}): {}", stderr(&o)));
        assert_eq!(e["exit_status"], 2, "{args:?}");
        assert!(
            e["error"].as_str().unwrap().contains(expected),
            "{args:?}: {e}"
        );
        assert!(
            !e["error"].as_str().unwrap().contains("Usage:"),
            "{args:?}: {e}"
        );
    }
    // Help is still help.
    let o = exactwave(&["solve", "--format", "json", "--help"]);
    assert!(o.status.success() && stdout(&o).contains("Usage:"));
}

/// A bad scene and a bad `--until` are reported together, as independent
/// problems (the option's went unreported until the scene was mended).
#[test]
fn a_bad_scene_and_a_bad_horizon_are_reported_at_once() {
    let bad = temp_scene("bad-and-until.toml", "[[segment]]\nname = \"a\"\n");
    for args in [
        vec!["solve", bad.as_str(), "--until", "abc"],
        vec!["domains", bad.as_str(), "--until", "-1"],
    ] {
        let o = exactwave(&args);
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        let err = stderr(&o);
        assert!(err.contains(r#"segment "a": length is missing"#), "{err}");
        assert!(err.contains("option --until: "), "{err}");
    }
}
