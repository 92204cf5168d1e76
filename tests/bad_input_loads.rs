//! Bad input for the ends and loads of P-014 to P-017: every problem at
//! once, each naming its item and field, never a panic.

use exactwave::scene::{Scene, SceneError};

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

const PIECES: &str = r#"
[[segment]]
name = "bar"
length = "1"
area = "1"
velocity = "1"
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
[[node]]
name = "l"
kind = "free"
ends = ["bar.left"]
[[node]]
name = "r"
kind = "free"
ends = ["bar.right"]
"#;

/// Every problem of the pieces at once, naming the segment and the piece.
#[test]
fn initial_pieces_with_gaps_overlaps_and_outside_are_refused() {
    assert_problems(
        PIECES,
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
    let short = r#"
[[segment]]
name = "bar"
length = "1"
area = "1"
[[segment.initial]]
from = "0"
to = "1/2"
[[node]]
name = "l"
kind = "free"
ends = ["bar.left"]
[[node]]
name = "r"
kind = "free"
ends = ["bar.right"]
"#;
    assert_problems(
        short,
        &[r#"segment "bar": initial pieces end at 1/2, short of the segment's right end at 1"#],
    );
}
