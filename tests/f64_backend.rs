//! The `f64` backend (issue 13): it refuses what it cannot represent before
//! a run, it keeps events at exactly `until`, and it agrees with the exact
//! solution wherever the exact events are farther apart than its tolerance
//! can blur (proofs/P-010-f64-backend.md).

mod common;

use std::process::{Command, Output};

use exactwave::engine::{SolveOptions, solve};
use exactwave::number::{BigRational, F64_TOLERANCE, Number};
use exactwave::results::{Transition, TransitionKind};
use exactwave::scene::Scene;

use common::float::check_f64_against_exact;
use common::{WILD, any_scene, hard, on_scene, q};
use proptest::prelude::*;
use proptest::test_runner::Config;

/// `(constraint index, kind)` of every transition, in order.
fn kinds<T>(transitions: &[Transition<T>]) -> Vec<(usize, TransitionKind)> {
    transitions
        .iter()
        .map(|t| (t.node.index(), t.kind))
        .collect()
}

fn exactwave(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_exactwave"))
        .args(args)
        .output()
        .expect("the binary runs")
}

fn example(name: &str) -> String {
    format!("{}/examples/scenes/{name}", env!("CARGO_MANIFEST_DIR"))
}

/// Example 1 with some of its text replaced, written to a temporary file.
fn example_1_with(name: &str, replacements: &[(&str, &str)]) -> String {
    let mut text = std::fs::read_to_string(example("seed-example-1.toml")).unwrap();
    for (from, to) in replacements {
        assert!(text.contains(from), "Example 1 has {from:?}");
        text = text.replacen(from, to, 1);
    }
    let dir = std::env::temp_dir().join(format!("exactwave-f64-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path.display().to_string()
}

/// `velocity = "1e400"` overflowed to infinity and panicked (exit 101),
/// `area = "1e400"` too, and `length = "1e-400"` underflowed to a bar of
/// length 0 and exited 0 with an initial energy of 0. Each is refused with
/// exit status 2 before solving, naming the item, the field and the backend,
/// every problem at once.
#[test]
fn f64_refuses_values_it_cannot_represent_with_status_2() {
    let cases: [(&str, (&str, &str), &[&str]); 3] = [
        (
            "velocity.toml",
            (r#"velocity = "1""#, r#"velocity = "1e400""#),
            &[
                r#"segment "rod1": velocity is too large for the f64 backend: about 1e400"#,
                // f = phi = (v -+ c eps) / 2 = 5e399.
                r#"segment "rod1": initial f ((v - c strain) / 2) is too large for the f64 backend: about 5e399"#,
            ],
        ),
        (
            "area.toml",
            (r#"area = "9""#, r#"area = "1e400""#),
            &[
                r#"segment "rod1": area is too large for the f64 backend: about 1e400"#,
                r#"segment "rod1": impedance (E A / c) is too large"#,
            ],
        ),
        (
            "length.toml",
            (r#"length = "0.2""#, r#"length = "1e-400""#),
            &[
                r#"segment "rod1": length is too small for the f64 backend: about 1e-400"#,
                r#"segment "rod1": travel time (L / c) is too small"#,
            ],
        ),
    ];
    for (file, replacement, expected) in cases {
        let path = example_1_with(file, &[replacement]);
        let o = exactwave(&["solve", &path, "--numbers", "f64"]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{file}: {err}");
        assert!(o.stdout.is_empty(), "{file}: nothing is solved");
        for line in expected {
            assert!(err.contains(line), "{file}: {line:?} missing from\n{err}");
        }
    }
}

/// A segment whose length or travel time is within the tolerance is one
/// f64 takes for a point: `length = "1e-10"` gave a profile without a
/// piece, and the report panicked reading the bodies (found by the scene
/// strings' property with `PROPTEST_RNG_SEED=20261224`); a travel time of
/// `1e-10` over a length of `1e-6` gave the segment no state domain.
/// Each is refused with exit status 2, naming the segment and the field;
/// the exact backends solve the same scenes, and f64 other values as small
/// (P-010-range).
#[test]
fn f64_refuses_a_segment_it_takes_for_a_point_with_status_2() {
    let cases: [(&str, (&str, &str), &[&str]); 2] = [
        (
            "short.toml",
            (r#"length = "0.2""#, r#"length = "1e-10""#),
            &[
                r#"segment "rod1": length is within the f64 backend's tolerance of zero: about 1e-10, not above 1e-9"#,
                r#"segment "rod1": travel time (L / c) is within the f64 backend's tolerance of zero: about 1e-10"#,
            ],
        ),
        (
            "fast.toml",
            (
                r#"length = "0.2"
area = "9""#,
                r#"length = "1e-6"
area = "9"
wave_speed = "1e4""#,
            ),
            &[
                r#"segment "rod1": travel time (L / c) is within the f64 backend's tolerance of zero: about 1e-10"#,
            ],
        ),
    ];
    for (file, replacement, expected) in cases {
        let path = example_1_with(file, &[replacement]);
        let o = exactwave(&["solve", &path, "--numbers", "f64", "--until", "1/10"]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{file}: {err}");
        assert!(o.stdout.is_empty(), "{file}: nothing is solved");
        for line in expected {
            assert!(err.contains(line), "{file}: {line:?} missing from\n{err}");
        }
        assert_eq!(
            err.matches("tolerance of zero").count(),
            expected.len(),
            "{file}: one problem per field\n{err}"
        );
        for numbers in ["fast", "exact"] {
            let args = ["solve", &path, "--numbers", numbers, "--until", "1e-9"];
            let o = exactwave(&args);
            assert!(
                o.status.success(),
                "{file} with {numbers}: {}",
                String::from_utf8_lossy(&o.stderr)
            );
        }
    }
    // Only the lengths and travel times: a velocity as small (of waves
    // f64 then takes for none) is run.
    let path = example_1_with(
        "slow.toml",
        &[(r#"velocity = "1""#, r#"velocity = "1e-10""#)],
    );
    let o = exactwave(&["solve", &path, "--numbers", "f64", "--until", "1/10"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
}

/// Every problem at once, the horizon included, whether it comes from the
/// scene or from `--until`.
#[test]
fn f64_names_every_unrepresentable_value_and_the_horizon() {
    let path = example_1_with(
        "several.toml",
        &[
            (r#"until = "6""#, r#"until = "1e-70""#),
            (r#"area = "3""#, r#"area = "1e-300""#),
            (
                r#"ends = ["rod1.right", "rod2.left"]"#,
                r#"ends = ["rod1.right", "rod2.left"]
gap = "1e99""#,
            ),
        ],
    );
    let o = exactwave(&["solve", &path, "--numbers", "f64"]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    for line in [
        r#"segment "rod2": area is too small for the f64 backend: about 1e-300"#,
        r#"node "contact": gap is too large for the f64 backend: about 1e99"#,
        "scene: until is too small for the f64 backend: about 1e-70",
    ] {
        assert!(err.contains(line), "{line:?} missing from\n{err}");
    }
    let o = exactwave(&[
        "solve",
        &example("seed-example-1.toml"),
        "--numbers",
        "f64",
        "--until",
        "1e61",
    ]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        err.contains("option --until: is too large for the f64 backend: about 1e61"),
        "{err}"
    );
    // The exact backends take the same values (here the short horizon).
    let o = exactwave(&["solve", &path, "--numbers", "exact", "--until", "1"]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
}

/// Example 2's barrier collision at exactly 1424/455 lies at the horizon
/// `--until 1424/455`. In f64 its time comes out a few units in the last
/// place above the rounded horizon; only the tolerance of the horizon test
/// (`coincides`) keeps it, as P-000's rule that a result up to `until`
/// includes the events at exactly `until` requires. (Removing that tolerance from the solver's loop
/// drops the event, and this test fails.)
#[test]
fn f64_keeps_an_event_at_exactly_until() {
    let scene = Scene::from_file(example("seed-example-2.toml")).unwrap();
    let until = q("1424/455");
    let options = SolveOptions::until(until.clone());
    let exact = solve::<BigRational>(&scene.network, "ex2", &options).unwrap();
    let float = solve::<f64>(&scene.network, "ex2", &options).unwrap();
    let barrier = scene.network.find_node("barrier").unwrap();
    let last = exact.transitions.last().unwrap();
    assert_eq!(
        (&last.time, last.node, last.kind),
        (&until, barrier, TransitionKind::Collision),
        "the exact solution has the collision at the horizon"
    );
    assert_eq!(
        kinds(&float.transitions),
        kinds(&exact.transitions),
        "f64 has the same transitions, the one at the horizon included"
    );
    let t = float.transitions.last().unwrap().time;
    let horizon = f64::from_rational(&until);
    // The premise that makes this test bite: without the tolerance the
    // event would be past the horizon.
    assert!(
        t > horizon,
        "f64 time {t:e} is above the rounded horizon {horizon:e}"
    );
    assert!((t - horizon).abs() <= F64_TOLERANCE);
}

/// Cases per property: `PROPTEST_CASES`, 24 by default.
fn config() -> Config {
    common::cases_config("PROPTEST_CASES", 24)
}

proptest! {
    #![proptest_config(config())]

    /// Wherever the exact solution's features (instants, forces, rates,
    /// gaps, jumps) are farther from zero than the margin, f64 has the same
    /// transitions in the same order, each time within the derived bound
    /// (P-010).
    #[test]
    fn f64_agrees_with_exact_where_events_are_well_separated(spec in any_scene(&WILD)) {
        on_scene(&spec, check_f64_against_exact(&spec))?;
    }

}

proptest! {
    #![proptest_config(hard::hard_config())]

    /// The same on the hard dynamics: long horizons, tiny gaps, repeated
    /// collisions, horizons exactly on event times
    /// (`EXACTWAVE_HARD_CASES` cases, 4 by default).
    #[test]
    fn f64_agrees_with_exact_on_the_hard_dynamics(spec in hard::hard_scene()) {
        on_scene(&spec, check_f64_against_exact(&spec))?;
    }
}

/// The f64 comparison is not vacuous: on most generated scenes, default and
/// hard, the exact features are clear of the margin and the transitions
/// are compared (printed with `-- --nocapture`).
#[test]
fn f64_comparison_covers_most_generated_scenes() {
    use proptest::strategy::ValueTree;
    let mut runner = proptest::test_runner::TestRunner::deterministic();
    let mut compared =
        |strategy: &dyn Fn(&mut proptest::test_runner::TestRunner) -> common::Spec, n: usize| {
            let hits = (0..n)
                .filter(|_| check_f64_against_exact(&strategy(&mut runner)).unwrap())
                .count();
            100.0 * hits as f64 / n as f64
        };
    let default = compared(&|r| any_scene(&WILD).new_tree(r).unwrap().current(), 60);
    let hard = compared(&|r| hard::hard_scene().new_tree(r).unwrap().current(), 30);
    println!(
        "f64 transitions compared with exact on {default:.1} % of 60 default scenes \
         and {hard:.1} % of 30 hard ones"
    );
    assert!(default >= 80.0 && hard >= 40.0, "{default} {hard}");
}
