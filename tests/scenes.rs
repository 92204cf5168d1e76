//! Data-driven cases: every `tests/cases/NAME.toml` scene is solved exactly
//! and its report compared with `tests/cases/NAME.expect.toml`, whose values
//! are derived by hand (see the comments in each file).
//!
//! An expectation may hold `events` (the whole list, compared exactly),
//! `segments.NAME.FIELD`, `constraints.NAME.FIELD`, `energy.FIELD`,
//! `momentum.FIELD`, `work.FIELD` and `probes` (a list of tables with
//! `segment`, `x`, `t` and the expected fields of the probe), with the
//! field names of the JSON report. A table value (a maximum's witness, `max_abs_strain_at`) is
//! compared whole: every field of the report's object must be given. A key the
//! report does not have fails the case, so a typo cannot make it vacuous.

use std::path::{Path, PathBuf};

use exactwave::engine::{SolveOptions, solve};
use exactwave::number::{BigRational, parse_exact};
use exactwave::render::{Probe, Report};
use exactwave::scene::Scene;
use serde_json::Value;

fn cases() -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/cases");
    let mut scenes: Vec<PathBuf> = std::fs::read_dir(&dir)
        .expect("tests/cases exists")
        .map(|e| e.expect("readable entry").path())
        .filter(|p| {
            p.extension().is_some_and(|e| e == "toml")
                && !p.to_string_lossy().ends_with(".expect.toml")
        })
        .collect();
    scenes.sort();
    scenes
}

/// The report's entry of a named list (`segments`, `constraints`).
fn named<'a>(report: &'a Value, list: &str, name: &str) -> Option<&'a Value> {
    report[list].as_array()?.iter().find(|v| v["name"] == name)
}

fn check_fields(
    case: &str,
    what: &str,
    expected: &Value,
    actual: Option<&Value>,
    failures: &mut Vec<String>,
) {
    let Some(actual) = actual else {
        failures.push(format!("{case}: the report has no {what}"));
        return;
    };
    for (key, want) in expected.as_object().expect("a table of fields") {
        match actual.get(key) {
            None => failures.push(format!("{case}: {what} has no field {key:?}")),
            Some(got) if got != want => {
                failures.push(format!("{case}: {what}.{key} = {got}, expected {want}"))
            }
            Some(_) => {}
        }
    }
}

/// The probes an expectation asks for (`segment`, `x`, `t` of each entry
/// of `probes`), in order.
fn probes_of(
    case: &str,
    scene: &Scene,
    expected: &Value,
    failures: &mut Vec<String>,
) -> Vec<Probe> {
    let Some(list) = expected.get("probes") else {
        return Vec::new();
    };
    let mut probes = Vec::new();
    for p in list.as_array().expect("a list of probes") {
        let segment = p["segment"]
            .as_str()
            .and_then(|n| scene.network.find_segment(n));
        let number = |k: &str| p[k].as_str().and_then(|v| parse_exact(v).ok());
        match (segment, number("x"), number("t")) {
            (Some(segment), Some(x), Some(t)) => probes.push(Probe { segment, x, t }),
            _ => failures.push(format!("{case}: a probe needs a segment, x and t: {p}")),
        }
    }
    probes
}

fn check_case(scene_path: &Path, failures: &mut Vec<String>) {
    let case = scene_path
        .file_stem()
        .unwrap()
        .to_string_lossy()
        .to_string();
    let expect_path = scene_path.with_extension("expect.toml");
    let Ok(expect_text) = std::fs::read_to_string(&expect_path) else {
        failures.push(format!("{case}: no {}", expect_path.display()));
        return;
    };
    let expected: Value = serde_json::to_value(
        toml::from_str::<toml::Table>(&expect_text).expect("valid expectation"),
    )
    .expect("TOML converts to JSON");
    let scene = Scene::from_file(scene_path).unwrap_or_else(|e| panic!("{case}: {e}"));
    let options = SolveOptions::until(scene.until.clone().expect("cases name their horizon"));
    let solution =
        solve::<BigRational>(&scene.network, &scene.name, &options).expect("within budget");
    let probes = probes_of(&case, &scene, &expected, failures);
    let report = serde_json::to_value(Report::new(&solution, &probes)).unwrap();
    for (key, want) in expected.as_object().unwrap() {
        match key.as_str() {
            "events" => {
                if report["events"] != *want {
                    failures.push(format!(
                        "{case}: events = {}, expected {want}",
                        report["events"]
                    ));
                }
            }
            "segments" | "constraints" => {
                for (name, fields) in want.as_object().expect("a table per item") {
                    check_fields(
                        &case,
                        &format!("{key}.{name}"),
                        fields,
                        named(&report, key, name),
                        failures,
                    );
                }
            }
            "energy" | "momentum" | "work" => {
                check_fields(&case, key, want, report.get(key), failures)
            }
            "probes" => {
                for (i, fields) in want
                    .as_array()
                    .expect("a list of probes")
                    .iter()
                    .enumerate()
                {
                    let got = report["probes"].get(i);
                    check_fields(&case, &format!("probes[{i}]"), fields, got, failures);
                }
            }
            other => failures.push(format!("{case}: unknown expectation key {other:?}")),
        }
    }
}

#[test]
fn every_case_matches_its_hand_derived_expectation() {
    let cases = cases();
    assert!(cases.len() >= 5, "the cases folder lost its scenes");
    let mut failures = Vec::new();
    for c in &cases {
        check_case(c, &mut failures);
    }
    assert!(
        failures.is_empty(),
        "{} mismatches:\n{}",
        failures.len(),
        failures.join("\n")
    );
}
