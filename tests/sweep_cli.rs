//! `exactwave sweep` on the command line: resuming an interrupted run,
//! shards merged back, and bad input (exit 2, every problem named).

use std::path::Path;

use assert_cmd::Command;
use assert_cmd::cargo::cargo_bin_cmd;

const FAMILY: &str = "examples/templates/seed-family.toml";

fn exactwave() -> Command {
    cargo_bin_cmd!("exactwave")
}

fn sweep_to(out: &Path, extra: &[&str]) {
    exactwave()
        .args(["sweep", FAMILY, "-o"])
        .arg(out)
        .args(extra)
        .assert()
        .success();
}

fn read(p: &Path) -> String {
    std::fs::read_to_string(p).unwrap()
}

#[test]
fn an_interrupted_sweep_resumed_gives_the_file_of_one_run() {
    let dir = tempdir();
    for format in ["csv", "jsonl"] {
        let whole = dir.join(format!("whole.{format}"));
        sweep_to(&whole, &["--format", format]);
        let text = read(&whole);
        let lines: Vec<&str> = text.lines().collect();
        // CSV: a header and 36 rows; JSON lines: 36 rows.
        assert_eq!(lines.len(), if format == "csv" { 37 } else { 36 });
        // An interruption: half the lines, and half of the next one.
        let half = lines.len() / 2;
        let cut = lines[..half].join("\n") + "\n" + &lines[half][..10];
        let resumed = dir.join(format!("resumed.{format}"));
        std::fs::write(&resumed, cut).unwrap();
        sweep_to(&resumed, &["--format", format]);
        assert_eq!(read(&resumed), text, "{format}");
        // Once complete, a re-run adds nothing.
        sweep_to(&resumed, &["--format", format]);
        assert_eq!(read(&resumed), text, "{format}");
    }
}

#[test]
fn shards_merged_give_the_file_of_one_run() {
    let dir = tempdir();
    let whole = dir.join("whole.csv");
    sweep_to(&whole, &["--jobs", "1"]);
    let shards: Vec<_> = (1..=3).map(|k| dir.join(format!("shard{k}.csv"))).collect();
    for (k, s) in shards.iter().enumerate() {
        sweep_to(s, &["--shard", &format!("{}/3", k + 1)]);
        // Shard k holds the points i with i mod 3 = k - 1: 12 of 36.
        assert_eq!(read(s).lines().count(), 13);
    }
    let merged = dir.join("merged.csv");
    let mut cmd = exactwave();
    cmd.args(["sweep", FAMILY, "-o"])
        .arg(&merged)
        .arg("--merge");
    // Out of order on purpose: the merge restores grid order.
    cmd.args([&shards[2], &shards[0], &shards[1]]);
    cmd.assert().success();
    assert_eq!(read(&merged), read(&whole));
}

#[test]
fn a_file_of_another_sweep_is_not_resumed() {
    let dir = tempdir();
    let out = dir.join("rows.csv");
    sweep_to(&out, &["--param", "lambda=2"]);
    let before = read(&out);
    // lambda = 3 at index 0 is not the row written for lambda = 2.
    let assert = exactwave()
        .args(["sweep", FAMILY, "-o"])
        .arg(&out)
        .args(["--param", "lambda=3"])
        .assert()
        .code(2);
    let err = String::from_utf8_lossy(&assert.get_output().stderr).into_owned();
    assert!(
        err.contains("line 2: its lambda = \"2\" is not the grid's value 3 at index 0"),
        "{err}"
    );
    assert_eq!(read(&out), before);
}

#[test]
fn bad_sweep_input_names_every_problem_and_exits_2() {
    let dir = tempdir();
    let template = dir.join("bad.toml");
    let text = std::fs::read_to_string(FAMILY)
        .unwrap()
        .replace("length = \"1 - l1 - l2\"", "length = \"1 - l1 - l4\"")
        .replace("area = \"lambda^2\"", "area = \"lambda^\"");
    std::fs::write(&template, text).unwrap();
    let assert = exactwave()
        .args(["sweep"])
        .arg(&template)
        .args([
            "--format", "jsonl", "--shard", "4/3", "--jobs", "0", "--param", "l1=1:0:1",
        ])
        .assert()
        .code(2);
    let err: serde_json::Value = serde_json::from_slice(&assert.get_output().stderr).unwrap();
    let messages: Vec<String> = err["problems"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| format!("{} | {} | {}", p["item"], p["field"], p["message"]))
        .collect();
    let all = messages.join("\n");
    for expected in [
        r#"unknown parameter \"l4\" (known: l1, l2, lambda)"#,
        r#"segment \"rod1\"" | "area" | "expression \"lambda^\": at position 8"#,
        "option --shard",
        "option --jobs",
        "the step must be nonzero and go from start towards stop",
    ] {
        assert!(all.contains(expected), "{expected}\nin\n{all}");
    }
    assert_eq!(messages.len(), 5, "{all}");
}

/// The standard error of a sweep that must fail with exit 2.
fn refused_stderr(template: &str, args: &[&str]) -> String {
    let out = exactwave()
        .args(["sweep", template])
        .args(args)
        .assert()
        .code(2);
    String::from_utf8_lossy(&out.get_output().stderr).into_owned()
}

/// Runs a sweep that must fail with exit 2 and checks that stderr has
/// each of `expected`.
fn refused_sweep(template: &str, args: &[&str], expected: &[&str]) {
    let err = refused_stderr(template, args);
    for words in expected {
        assert!(err.contains(words), "{words}\nin\n{err}");
    }
}

const BAR: &str = "examples/templates/bar-toward-wall.toml";

/// 1.6 × 10^7 points, each range under the cap of a range: refused at
/// once, before the output is opened (10^12 points grew to 3.7 GB with no
/// row written).
#[test]
fn a_grid_of_more_than_max_points_is_refused_with_exit_2() {
    let dir = tempdir();
    let out = dir.join("rows.csv");
    let grid = ["--param", "v=0:1:1/3999", "--param", "g=1:2:1/3999"];
    refused_sweep(
        BAR,
        &[&grid[..], &["-o", out.to_str().unwrap()]].concat(),
        &[
            "scene: the grid v (4000 values) × g (4000 values) has 16000000 points, \
           more than 10000000",
        ],
    );
    assert!(!out.exists());
}

/// More threads than 256 (on a machine of fewer cores) are refused: 5000
/// ran past a minute for one point.
#[test]
fn jobs_beyond_the_maximum_are_refused_with_exit_2() {
    refused_sweep(
        BAR,
        &["--jobs", "5000"],
        &[
            "option --jobs: must be at most 256 (256, or the cores when there are more",
            "got 5000",
        ],
    );
}

/// A misspelt --param is refused, with the name it is one edit from: it
/// added an unused column and kept lambda's values (exit 0).
#[test]
fn a_parameter_no_expression_uses_is_refused_with_exit_2() {
    refused_sweep(
        FAMILY,
        &["--param", "lamda=2"],
        &[
            "option --param \"lamda=2\": names \"lamda\", which no expression of the template \
           uses (did you mean \"lambda\"?)",
        ],
    );
}

/// Two --param for one parameter are refused: only the last was kept.
#[test]
fn a_parameter_given_twice_is_refused_with_exit_2() {
    refused_sweep(
        BAR,
        &["--param", "v=1", "--param", "v=2"],
        &["option --param \"v=2\": gives \"v\" again, after option --param \"v=1\""],
    );
}

/// A misspelt key makes every point invalid whatever the parameters: the
/// template is refused with the problem, as `solve` refuses a scene (it
/// wrote 36 rows saying so, exit 0, nothing on stderr).
#[test]
fn a_problem_of_every_point_refuses_the_template_with_exit_2() {
    let dir = tempdir();
    let (template, rows) = (dir.join("typo.toml"), dir.join("rows.csv"));
    let text = read(Path::new(FAMILY)).replace("\nvelocity = \"1\"", "\nvelocty = \"1\"");
    std::fs::write(&template, text).unwrap();
    refused_sweep(
        template.to_str().unwrap(),
        &["-o", rows.to_str().unwrap()],
        &[
            "typo.toml: 1 problem:\nsegment \"rod1\": unknown key \"velocty\" (did you mean \"velocity\"?)",
        ],
    );
    assert!(!rows.exists());
}

/// `exactwave sweep` on the wall template edited by `edits`, with `extra`
/// options: it must exit 2 with a line starting and ending as each of
/// `expected` says; the others are not checked.
fn assert_sweep_refused(edits: &[(&str, &str)], extra: &[&str], expected: &[(&str, &str)]) {
    let template = tempdir().join("template.toml");
    let mut text = read(Path::new(BAR));
    for (from, to) in edits {
        assert!(text.contains(from), "{from:?} is in the template");
        text = text.replace(from, to);
    }
    std::fs::write(&template, text).unwrap();
    let err = refused_stderr(template.to_str().unwrap(), extra);
    for (start, end) in expected {
        assert!(
            err.lines()
                .any(|l| l.starts_with(start) && l.ends_with(end)),
            "{start:?} … {end:?}\nin\n{err}"
        );
    }
}

/// The fuzzer's deep nestings (5,000 signs in a field, 10,000
/// parentheses in a `[sweep]` value, 20,000 signs in a `--param`) used
/// to overflow the stack (exit 134): an expression error, exit 2.
#[test]
fn deeply_nested_expressions_exit_2_not_overflow_the_stack() {
    let signs = format!("{}1", "-".repeat(5000));
    let parens = format!("{}1{}", "(".repeat(10_000), ")".repeat(10_000));
    let param = format!("v={}1", "-".repeat(20_000));
    let deeper = ": at position 202: nested deeper than 200 levels (parentheses, signs and powers)";
    assert_sweep_refused(
        &[
            ("velocity = \"v\"", &format!("velocity = \"{signs}\"")),
            ("g = [\"1\"]", &format!("g = [\"{parens}\"]")),
        ],
        &["--param", &param],
        &[
            ("segment \"bar\": velocity expression \"---", deeper),
            ("scene: sweep.g expression \"(((", deeper),
            ("option --param \"v=---", deeper),
        ],
    );
}

/// `(10^1000)^1000*0+1` took 52 s, and one more `^1000` forever: refused
/// from the operands' sizes before anything is computed, exit 2.
#[test]
fn huge_powers_exit_2_before_they_are_computed() {
    let beyond = "the result would have up to 3322000 bits, beyond the limit of 100000 bits (about 30,000 digits)";
    assert_sweep_refused(
        &[("g = [\"1\"]", "g = [\"((10^1000)^1000)^1000\"]")],
        &["--param", "v=(10^1000)^1000*0+1"],
        &[
            (
                "scene: sweep.g expression \"((10^1000)^1000)^1000\": at position 11: ",
                beyond,
            ),
            (
                "option --param \"v=(10^1000)^1000*0+1\": VALUES expression \"(10^1000)^1000*0+1\": at position 10: ",
                beyond,
            ),
        ],
    );
}

/// A fresh directory under the target dir (no tempfile crate needed).
fn tempdir() -> std::path::PathBuf {
    use std::sync::atomic::{AtomicUsize, Ordering};
    static N: AtomicUsize = AtomicUsize::new(0);
    let dir = std::env::temp_dir().join(format!(
        "exactwave-sweep-cli-{}-{}",
        std::process::id(),
        N.fetch_add(1, Ordering::SeqCst)
    ));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

#[test]
fn sweep_output_is_identical_with_one_and_two_jobs() {
    let dir = tempdir();
    let (one, two) = (dir.join("one.jsonl"), dir.join("two.jsonl"));
    sweep_to(&one, &["--jobs", "1", "--format", "jsonl"]);
    sweep_to(&two, &["--jobs", "2", "--format", "jsonl"]);
    assert_eq!(read(&one), read(&two));
    assert_eq!(read(&one).lines().count(), 36);
}

/// A point that runs to its end with no horizon has the budget of `solve`
/// run so (`TO_THE_END_MAX_EVENTS`), not the general default of ten
/// million events: a bar bouncing between two walls never ends, and its
/// row is "not proven" after exactly that many events; `--max-events` and
/// a horizon still set the budget as before.
#[test]
fn a_point_without_a_horizon_has_the_budget_of_a_run_to_the_end() {
    let dir = tempdir();
    let template = dir.join("bounce.toml");
    std::fs::write(
        &template,
        "name = \"bounce\"\n[sweep]\nv = [\"1\"]\n[[segment]]\nname = \"bar\"\nlength = \"1\"\n\
         area = \"1\"\nvelocity = \"v\"\n[[node]]\nname = \"left_wall\"\nkind = \"barrier\"\n\
         gap = \"1/2\"\nends = [\"bar.left\"]\n[[node]]\nname = \"right_wall\"\n\
         kind = \"barrier\"\ngap = \"1/2\"\nends = [\"bar.right\"]\n",
    )
    .unwrap();
    let row = |extra: &[&str]| {
        let assert = exactwave()
            .args(["sweep"])
            .arg(&template)
            .args(["--format", "jsonl"])
            .args(extra)
            .assert()
            .success();
        let out = String::from_utf8(assert.get_output().stdout.clone()).unwrap();
        let row: serde_json::Value = serde_json::from_str(out.lines().next().unwrap()).unwrap();
        row
    };
    let default = row(&[]);
    assert_eq!(default["status"], "not proven", "{default}");
    assert_eq!(
        default["events"].as_u64(),
        Some(exactwave::engine::TO_THE_END_MAX_EVENTS)
    );
    assert_eq!(
        row(&["--max-events", "5000"])["events"].as_u64(),
        Some(5000)
    );
    // With a horizon the point stops there, well within the budget.
    let horizon = row(&["--until", "3"]);
    assert_eq!(horizon["solved_until"], "3", "{horizon}");
    assert!(horizon["events"].as_u64().unwrap() < 100, "{horizon}");
}

/// `sweep -` reads its template from standard input, as `solve -` reads a
/// scene (it was "cannot read scene file -"): the rows are the file's, and
/// a bad template's problems are named under `<stdin>`.
#[test]
fn a_template_from_stdin_sweeps_as_the_file() {
    let args = ["--param", "l1=0.2", "--param", "l2=0.2"];
    let from_file = exactwave()
        .args(["sweep", FAMILY])
        .args(args)
        .assert()
        .success();
    let from_stdin = exactwave()
        .args(["sweep", "-"])
        .args(args)
        .write_stdin(read(Path::new(FAMILY)))
        .assert()
        .success();
    assert_eq!(
        from_stdin.get_output().stdout,
        from_file.get_output().stdout
    );
    let bad = exactwave()
        .args(["sweep", "-"])
        .write_stdin("[sweep]\nv = [\"1\"]\n[[segment]]\nname = \"bar\"\n")
        .assert()
        .code(2);
    let err = String::from_utf8_lossy(&bad.get_output().stderr).into_owned();
    assert!(err.starts_with("error: <stdin>: "), "{err}");
}
