//! Every malformed scene gets a message naming each offending item and
//! field, all independent problems at once, and never a panic.

use exactwave::engine::{SolveError, SolveOptions, solve};
use exactwave::number::{BigRational, parse_exact};
use exactwave::scene::{Scene, SceneError};

/// A valid two-segment scene, as a base to break one thing at a time.
const GOOD: &str = r#"
name = "good"
until = "3"
[[segment]]
name = "rod1"
length = "0.2"
area = "9"
velocity = "1"
[[segment]]
name = "rod2"
length = "0.8"
area = "3"
[[node]]
name = "tail"
kind = "free"
ends = ["rod1.left"]
[[node]]
name = "contact"
kind = "contact"
ends = ["rod1.right", "rod2.left"]
[[node]]
name = "wall"
kind = "barrier"
ends = ["rod2.right"]
"#;

fn problems(text: &str) -> Vec<String> {
    match Scene::from_toml_str(text, "test") {
        Ok(_) => panic!("scene should be refused:\n{text}"),
        Err(e @ SceneError::Invalid { .. }) => e.problems().iter().map(|p| p.to_string()).collect(),
        Err(e) => vec![e.to_string()],
    }
}

fn assert_problems(text: &str, expected: &[&str]) {
    let got = problems(text);
    for want in expected {
        assert!(
            got.iter().any(|g| g == want),
            "missing problem {want:?}; got:\n{}",
            got.join("\n")
        );
    }
    assert_eq!(
        got.len(),
        expected.len(),
        "unexpected extra problems:\n{}",
        got.join("\n")
    );
}

#[test]
fn the_base_scene_is_valid() {
    Scene::from_toml_str(GOOD, "test").unwrap();
}

#[test]
fn unknown_keys_are_named_with_a_hint() {
    let text = GOOD
        .replace("length = \"0.2\"", "lenght = \"0.2\"")
        .replace("name = \"good\"", "name = \"good\"\ncolour = \"red\"");
    assert_problems(
        &text,
        &[
            r#"scene: unknown key "colour""#,
            r#"segment "rod1": unknown key "lenght" (did you mean "length"?)"#,
            r#"segment "rod1": length is missing"#,
        ],
    );
}

#[test]
fn malformed_numbers_are_each_reported() {
    let text = GOOD
        .replace("length = \"0.2\"", "length = \"1/0\"")
        .replace("area = \"9\"", "area = \"0.2.3\"")
        .replace("velocity = \"1\"", "velocity = \"abc\"");
    assert_problems(
        &text,
        &[
            r#"segment "rod1": length "1/0" divides by zero"#,
            r#"segment "rod1": area "0.2.3" is not an exact number (write "3", "37/20", "0.2" or "1.5e-3")"#,
            r#"segment "rod1": velocity "abc" is not an exact number (write "3", "37/20", "0.2" or "1.5e-3")"#,
        ],
    );
}

#[test]
fn toml_floats_are_refused_because_they_are_rounded() {
    let text = GOOD.replace("length = \"0.2\"", "length = 0.2");
    assert_problems(
        &text,
        &[
            r#"segment "rod1": length must be written as a string to be exact, e.g. "0.2" (a TOML float is rounded)"#,
        ],
    );
}

#[test]
fn non_positive_quantities_are_refused() {
    let text = GOOD
        .replace("length = \"0.8\"", "length = \"-1/5\"")
        .replace(
            "area = \"3\"",
            "area = \"0\"\nmodulus = \"-2\"\nwave_speed = \"0\"",
        );
    assert_problems(
        &text,
        &[
            r#"segment "rod2": length must be > 0, got -1/5"#,
            r#"segment "rod2": area must be > 0, got 0"#,
            r#"segment "rod2": modulus must be > 0, got -2"#,
            r#"segment "rod2": wave_speed must be > 0, got 0"#,
        ],
    );
}

#[test]
fn negative_gap_and_gap_on_a_weld_are_refused() {
    let text = GOOD
        .replace(
            "ends = [\"rod1.right\", \"rod2.left\"]",
            "ends = [\"rod1.right\", \"rod2.left\"]\ngap = \"-1/10\"",
        )
        .replace("kind = \"free\"", "kind = \"free\"\ngap = \"0\"");
    assert_problems(
        &text,
        &[
            r#"node "contact": gap must be >= 0, got -1/10"#,
            r#"node "tail": gap is only for contact and barrier nodes, not free"#,
        ],
    );
}

#[test]
fn unknown_kind_is_named_and_its_ends_still_count() {
    let text = GOOD.replace("kind = \"free\"", "kind = \"fre\"");
    assert_problems(
        &text,
        &[
            r#"node "tail": kind "fre" is not a node kind (did you mean "free"?): use free, fixed, weld, contact, barrier, dashpot, absorbing, force or velocity"#,
        ],
    );
}

#[test]
fn an_end_used_twice_or_never_is_named() {
    let text = GOOD.replace("ends = [\"rod1.left\"]", "ends = [\"rod2.right\"]");
    assert_problems(
        &text,
        &[
            r#"segment "rod2": right end is used by both node "tail" and node "wall""#,
            r#"segment "rod1": left end is attached to no node"#,
        ],
    );
}

#[test]
fn contact_joining_two_right_ends_is_refused() {
    let text = GOOD
        .replace(
            "ends = [\"rod1.right\", \"rod2.left\"]",
            "ends = [\"rod1.right\", \"rod2.right\"]",
        )
        .replace("ends = [\"rod2.right\"]", "ends = [\"rod2.left\"]");
    assert_problems(
        &text,
        &[
            r#"node "contact": ends must join a right end to a left end for a contact, got two right ends"#,
        ],
    );
}

#[test]
fn padded_numbers_are_refused_not_trimmed() {
    let text = GOOD
        .replace("length = \"0.2\"", "length = \"  0.2 \"")
        .replace("until = \"3\"", "until = \"3 \"");
    assert_problems(
        &text,
        &[
            r#"scene: until "3 " has spaces around it: write "3""#,
            r#"segment "rod1": length "  0.2 " has spaces around it: write "0.2""#,
        ],
    );
}

#[test]
fn contact_joining_a_segments_own_two_ends_is_refused() {
    let text = r#"
[[segment]]
name = "ring"
length = "1"
area = "1"
[[node]]
name = "slit"
kind = "contact"
ends = ["ring.right", "ring.left"]
"#;
    assert_problems(
        text,
        &[
            r#"node "slit": ends must join two different segments for a contact, got both ends of "ring""#,
        ],
    );
}

/// Documented, not refused: the model is linear (P-000, Segments), so a
/// strain of -1 or less is solved like any other amplitude; refusing it would
/// make a valid scene invalid once its amplitudes are scaled. By hand, a
/// free-free bar (c = 1) at rest with strain `e` has `f = -e/2`, `phi = e/2`;
/// each free end reflects what arrives, so where the two reflections cross
/// `f = e/2`, `phi = -e/2` and the strain is `phi - f = -e`: max |strain| is
/// `|e|`, i.e. 1 for `e = -1` and 3 for `e = -3`.
#[test]
fn a_strain_of_minus_one_or_less_is_solved_linearly() {
    let scene = |strain: &str| {
        format!(
            r#"
[[segment]]
name = "bar"
length = "1"
area = "1"
strain = "{strain}"
[[node]]
name = "tail"
kind = "free"
ends = ["bar.left"]
[[node]]
name = "end"
kind = "free"
ends = ["bar.right"]
"#
        )
    };
    for (strain, max) in [("-1", "1"), ("-3", "3")] {
        let scene = Scene::from_toml_str(&scene(strain), "test").unwrap();
        let options = SolveOptions::until(parse_exact("4").unwrap());
        let sol = solve::<BigRational>(&scene.network, &scene.name, &options).unwrap();
        let bar = scene.network.find_segment("bar").unwrap();
        let got = sol.extremes(bar).max_abs_strain.unwrap().value;
        assert_eq!(got, parse_exact(max).unwrap(), "strain {strain}");
    }
}

#[test]
fn weld_with_one_end_is_refused() {
    let text = GOOD.replace("kind = \"free\"", "kind = \"weld\"");
    assert_problems(
        &text,
        &[r#"node "tail": ends must list two or more ends for a weld, got 1"#],
    );
}

#[test]
fn malformed_ends_and_unknown_segments_are_named() {
    let text = GOOD.replace(
        "ends = [\"rod1.left\"]",
        "ends = [\"rod1.middle\", \"rod9.left\"]",
    );
    assert_problems(
        &text,
        &[
            r#"node "tail": ends entry "rod1.middle" is not a segment end: write "SEGMENT.left" or "SEGMENT.right""#,
            r#"node "tail": ends name segment "rod9", which does not exist"#,
            r#"segment "rod1": left end is attached to no node"#,
        ],
    );
}

#[test]
fn duplicate_names_are_refused() {
    let text = GOOD
        .replace("name = \"rod2\"", "name = \"rod1\"")
        .replace("name = \"wall\"", "name = \"tail\"");
    let got = problems(&text);
    assert!(
        got.contains(&r#"segment "rod1": name is used by more than one segment"#.to_string()),
        "{got:?}"
    );
    assert!(
        got.contains(&r#"node "tail": name is used by more than one node"#.to_string()),
        "{got:?}"
    );
}

#[test]
fn missing_fields_are_named() {
    let text = r#"
[[segment]]
area = "1"
[[node]]
kind = "free"
"#;
    assert_problems(
        text,
        &[
            r#"segment #1: name is missing"#,
            r#"segment #1: length is missing"#,
            r#"node #1: name is missing"#,
            r#"node #1: ends is missing"#,
            r#"segment #1: left end is attached to no node"#,
            r#"segment #1: right end is attached to no node"#,
        ],
    );
}

#[test]
fn a_scene_without_segments_is_refused() {
    assert_problems(
        "name = \"empty\"\n",
        &["scene: segment is missing: a scene needs at least one [[segment]]"],
    );
}

#[test]
fn toml_syntax_errors_point_at_the_line() {
    let err = Scene::from_toml_str("name = \"x\"\nuntil = [\n", "broken.toml").unwrap_err();
    let text = err.to_string();
    assert!(matches!(err, SceneError::Syntax { .. }), "{text}");
    assert!(
        text.starts_with("broken.toml: not a valid TOML scene"),
        "{text}"
    );
    assert!(text.contains("line 2"), "{text}");
}

#[test]
fn an_unreadable_file_is_named() {
    let err = Scene::from_file("/nonexistent/scene.toml").unwrap_err();
    assert!(matches!(err, SceneError::Read { .. }));
    assert_eq!(
        err.to_string(),
        "cannot read scene file /nonexistent/scene.toml"
    );
}

#[test]
fn a_run_over_its_event_budget_stops_with_a_clear_error() {
    let scene = Scene::from_toml_str(GOOD, "test").unwrap();
    let options = SolveOptions::until(parse_exact("1000").unwrap()).with_max_events(50);
    let err = solve::<BigRational>(&scene.network, "good", &options).unwrap_err();
    let SolveError::EventBudget {
        limit,
        reached,
        partial,
        ..
    } = &err;
    assert_eq!(*limit, 50);
    assert!(
        err.to_string()
            .contains("the work budget of 50 events ran out"),
        "{err}"
    );
    // Exactly the budget's events were processed, and what was solved is
    // kept: up to the last instant completed, strictly before the instant
    // at which the budget ran out.
    assert_eq!(partial.stats.arrivals + partial.stats.gap_closures, 50);
    assert!(partial.until < parse_exact(reached).unwrap());
    assert!(partial.until > parse_exact("0").unwrap());
}

mod never_panics {
    //! Whatever the text, loading a scene returns a result: no panic.
    use super::GOOD;
    use exactwave::scene::Scene;
    use proptest::prelude::*;

    /// Values of every TOML type and of every shape the fields expect.
    fn value() -> impl Strategy<Value = String> {
        prop_oneof![
            Just("\"0\"".to_string()),
            Just("\"-1/0\"".to_string()),
            Just("\"1e999999\"".to_string()),
            Just("\"rod1.left\"".to_string()),
            Just("[\"rod1.right\", \"rod1.right\"]".to_string()),
            Just("[]".to_string()),
            Just("[1, 2]".to_string()),
            Just("{ a = 1 }".to_string()),
            Just("0.5".to_string()),
            Just("-7".to_string()),
            Just("true".to_string()),
            "\"[a-z0-9./ -]{0,8}\"",
        ]
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 256, failure_persistence: None, ..ProptestConfig::default() })]

        /// Every `key = value` line of a valid scene replaced by another
        /// value: still no panic.
        #[test]
        fn any_field_value_is_handled(line in 0usize..60, replacement in value()) {
            let lines: Vec<&str> = GOOD.lines().collect();
            let mut text = String::new();
            for (i, l) in lines.iter().enumerate() {
                match l.split_once(" = ") {
                    Some((key, _)) if i == line % lines.len() => text.push_str(&format!("{key} = {replacement}\n")),
                    _ => text.push_str(&format!("{l}\n")),
                }
            }
            let _ = Scene::from_toml_str(&text, "fuzz");
        }

        /// Arbitrary text: no panic.
        #[test]
        fn arbitrary_text_is_handled(text in "[\\[\\]a-z0-9=\".,/ \n-]{0,200}") {
            let _ = Scene::from_toml_str(&text, "fuzz");
        }
    }
}
