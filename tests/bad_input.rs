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
    } = &err
    else {
        panic!("a budget stop: {err}")
    };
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

// The ends and loads of P-014 to P-017.

/// A bar whose left end is the node given, and whose right end is free.
fn bar_with(left: &str) -> String {
    format!(
        "[[segment]]\nname = \"bar\"\nlength = \"1\"\narea = \"1\"\n\
         [[node]]\nname = \"far\"\nkind = \"free\"\nends = [\"bar.right\"]\n\
         [[node]]\nname = \"end\"\nends = [\"bar.left\"]\n{left}\n"
    )
}

#[test]
fn negative_or_missing_damping_is_refused() {
    assert_problems(
        &bar_with("kind = \"dashpot\"\ndamping = \"-1/2\""),
        &[r#"node "end": damping must be >= 0, got -1/2"#],
    );
    assert_problems(
        &bar_with("kind = \"dashpot\""),
        &[
            r#"node "end": damping is missing: a dashpot end needs its damping C (use kind = "absorbing" for C = Z)"#,
        ],
    );
    assert_problems(
        &bar_with("kind = \"free\"\ndamping = \"1\""),
        &[r#"node "end": damping is only for dashpot nodes"#],
    );
}

/// P-014: a dashpot acting only while closed does nothing, so the field
/// is refused rather than silently ignored.
#[test]
fn damping_on_a_closed_constraint_is_refused_with_the_reason() {
    let got = problems(&bar_with("kind = \"barrier\"\ndamping = \"1\""));
    assert_eq!(got.len(), 1, "{got:?}");
    assert!(
        got[0].starts_with(r#"node "end": damping is refused on a barrier: a dashpot that acts only while the barrier is closed does nothing"#),
        "{got:?}"
    );
    assert!(got[0].contains("use a dashpot end"), "{got:?}");
}

/// Every problem of one history at once: out of order, repeated, negative,
/// not a number, not a pair.
#[test]
fn unsorted_repeated_and_negative_history_steps_are_refused() {
    assert_problems(
        &bar_with(
            "kind = \"force\"\nhistory = [[\"1\", \"2\"], [\"1/2\", \"0\"], [\"1/2\", \"1\"], [\"-1\", \"3\"]]",
        ),
        &[
            r#"node "end": history step 2 at time 1/2 comes before step 1 at time 1: list the steps in increasing time"#,
            r#"node "end": history steps 2 and 3 share the time 1/2"#,
            r#"node "end": history step 4 has time -1, which is negative"#,
            r#"node "end": history step 4 at time -1 comes before step 3 at time 1/2: list the steps in increasing time"#,
        ],
    );
    let got = problems(&bar_with(
        "kind = \"velocity\"\nhistory = [[\"0\", \"fast\"], [\"1\"], [0.5, \"1\"]]",
    ));
    assert_eq!(got.len(), 3, "{got:?}");
    assert!(
        got[0].starts_with(r#"node "end": history step 1 value "#),
        "{got:?}"
    );
    assert_eq!(
        got[1],
        r#"node "end": history step 2 must be a pair ["TIME", "VALUE"], got ["1"]"#
    );
    assert!(
        got[2].starts_with(
            r#"node "end": history step 3 time must be written as a string to be exact"#
        ),
        "{got:?}"
    );
    assert_problems(
        &bar_with("kind = \"force\""),
        &[r#"node "end": history is missing: list the steps as [["TIME", "VALUE"], …]"#],
    );
    assert_problems(
        &bar_with("kind = \"force\"\nhistory = []"),
        &[r#"node "end": history must list at least one step"#],
    );
    assert_problems(
        &bar_with("kind = \"fixed\"\nhistory = [[\"0\", \"1\"]]"),
        &[r#"node "end": history is only for force and velocity nodes"#],
    );
}

#[test]
fn mass_and_spring_ends_are_refused_with_what_to_use() {
    for word in ["mass", "spring"] {
        let got = problems(&bar_with(&format!("kind = \"{word}\"")));
        assert_eq!(got.len(), 1, "{got:?}");
        assert!(
            got[0].starts_with(&format!("node \"end\": kind \"{word}\" is outside the exact model: a lumped mass or a linear spring at an end makes the reflected wave an exponential in time")),
            "{got:?}"
        );
        assert!(got[0].contains("(P-017)") && got[0].contains("model it as a short segment"));
    }
    let got = problems(&bar_with("kind = \"free\"\nmass = \"2\""));
    assert_eq!(got.len(), 1, "{got:?}");
    assert!(
        got[0].starts_with(
            r#"node "end": mass is refused: a lumped mass makes the reflected wave an exponential"#
        ),
        "{got:?}"
    );
}

#[test]
fn a_tapered_segment_is_refused_with_a_staircase_hint() {
    let text = bar_with("kind = \"free\"").replace(
        "area = \"1\"\n",
        "area = \"1\"\narea_from = \"1\"\narea_to = \"2\"\n",
    );
    let got = problems(&text);
    assert_eq!(got.len(), 2, "{got:?}");
    for (g, key) in got.iter().zip(["area_from", "area_to"]) {
        assert!(
            g.starts_with(&format!(
                "segment \"bar\": {key} is refused: a continuously varying cross-section"
            )),
            "{g}"
        );
        assert!(
            g.ends_with("approximate it by a staircase of uniform segments joined by welds"),
            "{g}"
        );
    }
}

/// The bar of [`bar_with`] (free left end) with `extra` after its table:
/// keys of the segment, then its `[[segment.initial]]` pieces.
fn bar_in_pieces(extra: &str) -> String {
    bar_with("kind = \"free\"").replacen("area = \"1\"\n", &format!("area = \"1\"\n{extra}"), 1)
}

const PIECES: &str = r#"velocity = "1"
[[segment.initial]]
from = "1/10"
to = "1/2"
[[segment.initial]]
from = "1/4"
to = "3/4"
[[segment.initial]]
from = "4/5"
to = "3/5"
[[segment.initial]]
from = "3/5"
to = "6/5"
colour = "red"
"#;

/// Every problem of the pieces at once, naming the segment and the piece.
#[test]
fn initial_pieces_with_gaps_overlaps_and_outside_are_refused() {
    assert_problems(
        &bar_in_pieces(PIECES),
        &[
            r#"segment "bar": velocity cannot be given with "initial" pieces: give it per piece"#,
            r#"segment "bar": initial piece 1 starts at 1/10, but the segment's left end is at 0"#,
            r#"segment "bar": initial piece 2 starts at 1/4, but overlaps the previous piece, which ends at 1/2"#,
            r#"segment "bar": initial piece 3 starts at 4/5, but leaves a gap after the previous piece, which ends at 3/4"#,
            r#"segment "bar": initial piece 3 must have to > from, got from 4/5 and to 3/5"#,
            r#"segment "bar": initial piece 4 has the unknown key "colour": a piece has from, to, velocity and strain"#,
            r#"segment "bar": initial piece 4 ends at 6/5, outside the segment (length 1)"#,
        ],
    );
    let short = bar_in_pieces("[[segment.initial]]\nfrom = \"0\"\nto = \"1/2\"\n");
    assert_problems(
        &short,
        &[r#"segment "bar": initial pieces end at 1/2, short of the segment's right end at 1"#],
    );
}

/// Names that would collide with those of a segment's pieces (`NAME[k]`,
/// the welds `NAME[k|k+1]`), or split a table's row (a line break), are
/// refused, each naming its item: a user segment `bar[1]` beside a
/// segment `bar` in pieces was once refused with false messages only
/// (a name "used by more than one segment", ends "used by both nodes").
#[test]
fn names_with_brackets_or_control_characters_are_refused() {
    let text = GOOD
        .replace("name = \"rod2\"", "name = \"rod[2]\"")
        .replace("\"rod2.", "\"rod[2].")
        .replace("name = \"wall\"", "name = \"wall\\nleft\"")
        .replace("name = \"good\"", "name = \"good\\tscene\"");
    assert_problems(
        &text,
        &[
            r#"segment "rod[2]": name must not contain "[" or "]": NAME[k] names the pieces of a segment given in pieces"#,
            "node \"wall\\nleft\": name must not contain control characters (a line break, a tab, …)",
            "scene: name must not contain control characters (a line break, a tab, …)",
        ],
    );
}
