//! Validation: a [`RawScene`] becomes a [`Scene`] with a checked
//! [`Network`], or every problem found, each naming its item and field.

use std::collections::BTreeMap;

use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::One;
use toml::Value;

use super::Scene;
use super::raw::{NODE_KEYS, RawNode, RawScene, RawSegment, SCENE_KEYS, SEGMENT_KEYS};
use crate::network::{Item, NetworkBuilder, NodeKind, Problem, Problems, Segment, Side};
use crate::number::parse_exact;

/// Collects problems for one item.
struct Checker<'a> {
    item: Item,
    problems: &'a mut Vec<Problem>,
}

impl Checker<'_> {
    fn problem(&mut self, field: Option<&str>, message: impl Into<String>) {
        self.problems
            .push(Problem::new(self.item.clone(), field, message));
    }

    fn unknown_keys(&mut self, unknown: &BTreeMap<String, Value>, known: &[&str]) {
        for key in unknown.keys() {
            let hint = closest(key, known)
                .map(|k| format!(" (did you mean {k:?}?)"))
                .unwrap_or_default();
            self.problem(None, format!("unknown key {key:?}{hint}"));
        }
    }

    /// An exact number written as a string (or a TOML integer).
    fn number(&mut self, field: &str, value: Option<&Value>) -> Option<BigRational> {
        match value? {
            // Padding is refused rather than trimmed: a scene file is read
            // to the letter, and `" 1 "` is more likely a slip than a number.
            Value::String(s) if s.trim() != s => {
                self.problem(
                    Some(field),
                    format!("{s:?} has spaces around it: write {:?}", s.trim()),
                );
                None
            }
            Value::String(s) => match parse_exact(s) {
                Ok(q) => Some(q),
                Err(e) => {
                    self.problem(Some(field), e.to_string());
                    None
                }
            },
            Value::Integer(i) => Some(BigRational::from_integer(BigInt::from(*i))),
            Value::Float(x) => {
                self.problem(
                    Some(field),
                    format!("must be written as a string to be exact, e.g. \"{x}\" (a TOML float is rounded)"),
                );
                None
            }
            other => {
                self.problem(
                    Some(field),
                    format!("must be an exact number string, got {}", other.type_str()),
                );
                None
            }
        }
    }

    /// A number that must be present.
    fn required_number(&mut self, field: &str, value: Option<&Value>) -> Option<BigRational> {
        if value.is_none() {
            self.problem(Some(field), "is missing");
        }
        self.number(field, value)
    }

    fn string(&mut self, field: &str, value: Option<&Value>) -> Option<String> {
        match value? {
            Value::String(s) if !s.trim().is_empty() => Some(s.clone()),
            Value::String(_) => {
                self.problem(Some(field), "must not be empty");
                None
            }
            other => {
                self.problem(
                    Some(field),
                    format!("must be a string, got {}", other.type_str()),
                );
                None
            }
        }
    }
}

/// Turns a raw scene into a validated one.
pub fn validate(raw: RawScene) -> Result<Scene, Problems> {
    let mut problems = Vec::new();
    let mut top = Checker {
        item: Item::Scene,
        problems: &mut problems,
    };
    top.unknown_keys(&raw.unknown, SCENE_KEYS);
    let name = top.string("name", raw.name.as_ref()).unwrap_or_default();
    let until = top.number("until", raw.until.as_ref());
    if let Some(u) = &until
        && *u < BigRational::from_integer(0.into())
    {
        top.problem(Some("until"), format!("must be >= 0, got {u}"));
    }
    if raw.segment.is_empty() {
        top.problem(
            Some("segment"),
            "is missing: a scene needs at least one [[segment]]",
        );
    }

    let mut builder = NetworkBuilder::new();
    for (i, seg) in raw.segment.iter().enumerate() {
        builder.segment(segment(seg, i, &mut problems));
    }
    for (i, node) in raw.node.iter().enumerate() {
        let (name, kind, ends) = node_spec(node, i, &mut problems);
        let listed: Vec<(&str, Side)> = ends
            .iter()
            .flatten()
            .map(|(s, side)| (s.as_str(), *side))
            .collect();
        match (kind, ends.is_some()) {
            (Some(kind), true) => builder.node(&name, kind, &listed),
            _ => builder.node_unchecked(&name, &listed),
        };
    }
    match builder.build() {
        Ok(network) if problems.is_empty() => Ok(Scene {
            name,
            until,
            network,
        }),
        Ok(_) => Err(Problems(problems)),
        Err(Problems(more)) => {
            // Unreadable kinds were reported above, with the reason.
            problems.extend(
                more.into_iter()
                    .filter(|p| p.field.as_deref() != Some("kind")),
            );
            Err(Problems(problems))
        }
    }
}

/// A segment. A field that failed to parse is set to 1 so that the
/// structural checks can still run; any problem fails the whole scene, so the
/// placeholder never leaves this function's caller.
fn segment(raw: &RawSegment, index: usize, problems: &mut Vec<Problem>) -> Segment {
    let name_text = match &raw.name {
        Some(Value::String(s)) => Some(s.as_str()),
        _ => None,
    };
    let mut c = Checker {
        item: Item::named(Item::Segment, name_text, index),
        problems,
    };
    c.unknown_keys(&raw.unknown, SEGMENT_KEYS);
    let name = match c.string("name", raw.name.as_ref()) {
        Some(n) => n,
        None => {
            if raw.name.is_none() {
                c.problem(Some("name"), "is missing");
            }
            format!("#{}", index + 1)
        }
    };
    let one = BigRational::one;
    let zero = || BigRational::from_integer(0.into());
    let length = c
        .required_number("length", raw.length.as_ref())
        .unwrap_or_else(one);
    let area = c
        .required_number("area", raw.area.as_ref())
        .unwrap_or_else(one);
    let modulus = c
        .number("modulus", raw.modulus.as_ref())
        .unwrap_or_else(one);
    let wave_speed = c
        .number("wave_speed", raw.wave_speed.as_ref())
        .unwrap_or_else(one);
    let velocity = c
        .number("velocity", raw.velocity.as_ref())
        .unwrap_or_else(zero);
    let strain = c.number("strain", raw.strain.as_ref()).unwrap_or_else(zero);
    Segment {
        name,
        length,
        area,
        modulus,
        wave_speed,
        velocity,
        strain,
    }
}

/// A node as far as it could be read: a missing name becomes `#N`, an
/// unreadable kind or ends list `None`, unreadable entries of the list are
/// left out (all reported).
type NodeSpec = (String, Option<NodeKind>, Option<Vec<(String, Side)>>);

fn node_spec(raw: &RawNode, index: usize, problems: &mut Vec<Problem>) -> NodeSpec {
    let name_text = match &raw.name {
        Some(Value::String(s)) => Some(s.as_str()),
        _ => None,
    };
    let mut c = Checker {
        item: Item::named(Item::Node, name_text, index),
        problems,
    };
    c.unknown_keys(&raw.unknown, NODE_KEYS);
    let name = c.string("name", raw.name.as_ref()).unwrap_or_else(|| {
        if raw.name.is_none() {
            c.problem(Some("name"), "is missing");
        }
        format!("#{}", index + 1)
    });
    let gap = c.number("gap", raw.gap.as_ref());
    let kind = match c.string("kind", raw.kind.as_ref()).as_deref() {
        Some("free") => Some(NodeKind::Free),
        Some("fixed") => Some(NodeKind::Fixed),
        Some("weld") => Some(NodeKind::Weld),
        Some("contact") => Some(NodeKind::Contact {
            gap: gap.clone().unwrap_or_else(zero),
        }),
        Some("barrier") => Some(NodeKind::Barrier {
            gap: gap.clone().unwrap_or_else(zero),
        }),
        Some(other) => {
            let hint = closest(other, KINDS)
                .map(|k| format!(" (did you mean {k:?}?)"))
                .unwrap_or_default();
            c.problem(
                Some("kind"),
                format!(
                    "{other:?} is not a node kind{hint}: use free, fixed, weld, contact or barrier"
                ),
            );
            None
        }
        None => {
            if raw.kind.is_none() {
                c.problem(Some("kind"), "is missing");
            }
            None
        }
    };
    if let Some(k) = &kind
        && raw.gap.is_some()
        && !k.is_constraint()
    {
        c.problem(
            Some("gap"),
            format!("is only for contact and barrier nodes, not {k}"),
        );
    }
    let ends = match &raw.ends {
        None => {
            c.problem(Some("ends"), "is missing");
            None
        }
        Some(Value::Array(items)) => {
            let mut ends = Vec::new();
            for item in items {
                match item.as_str().and_then(parse_end) {
                    Some(end) => ends.push(end),
                    None => c.problem(
                        Some("ends"),
                        format!("entry {item} is not a segment end: write \"SEGMENT.left\" or \"SEGMENT.right\""),
                    ),
                }
            }
            Some(ends)
        }
        Some(other) => {
            c.problem(
                Some("ends"),
                format!("must be an array of segment ends, got {}", other.type_str()),
            );
            None
        }
    };
    (name, kind, ends)
}

const KINDS: &[&str] = &["free", "fixed", "weld", "contact", "barrier"];

fn zero() -> BigRational {
    BigRational::from_integer(0.into())
}

/// `"rod1.right"` → `("rod1", Right)`; the side follows the last dot.
fn parse_end(text: &str) -> Option<(String, Side)> {
    let (segment, side) = text.rsplit_once('.')?;
    let side = match side {
        "left" => Side::Left,
        "right" => Side::Right,
        _ => return None,
    };
    (!segment.is_empty()).then(|| (segment.to_string(), side))
}

/// The known key closest to a misspelled one, if it is close enough.
fn closest<'a>(word: &str, known: &[&'a str]) -> Option<&'a str> {
    known
        .iter()
        .map(|k| (levenshtein(word, k), *k))
        .filter(|(d, k)| *d <= 2.max(k.len() / 3))
        .min()
        .map(|(_, k)| k)
}

fn levenshtein(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut prev = row[0];
        row[0] = i + 1;
        for (j, cb) in b.iter().enumerate() {
            let cur = row[j + 1];
            row[j + 1] = (prev + usize::from(ca != *cb)).min(row[j] + 1).min(cur + 1);
            prev = cur;
        }
    }
    row[b.len()]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ends_parse_at_the_last_dot() {
        assert_eq!(
            parse_end("rod.1.right"),
            Some(("rod.1".into(), Side::Right))
        );
        assert_eq!(parse_end("rod1.middle"), None);
        assert_eq!(parse_end(".left"), None);
    }

    #[test]
    fn misspelled_keys_get_a_hint() {
        assert_eq!(closest("lenght", SEGMENT_KEYS), Some("length"));
        assert_eq!(closest("wavespeed", SEGMENT_KEYS), Some("wave_speed"));
        assert_eq!(closest("colour", SEGMENT_KEYS), None);
        // Keys of 9 letters or more allow len / 3 edits: "wav_spd" is
        // "wave_speed" with three e's deleted.
        assert_eq!(closest("wav_spd", SEGMENT_KEYS), Some("wave_speed"));
    }

    /// Hand-counted edit distances: deletions, insertions, substitutions.
    #[test]
    fn levenshtein_counts_each_kind_of_edit() {
        assert_eq!(levenshtein("abc", ""), 3);
        assert_eq!(levenshtein("", "abc"), 3);
        assert_eq!(levenshtein("abc", "ab"), 1);
        assert_eq!(levenshtein("ab", "abc"), 1);
        assert_eq!(levenshtein("kitten", "sitting"), 3);
    }

    fn scene_problems(text: &str) -> Vec<String> {
        match crate::scene::Scene::from_toml_str(text, "test") {
            Ok(_) => Vec::new(),
            Err(e) => e.problems().iter().map(|p| p.to_string()).collect(),
        }
    }

    const BAR: &str = "[[segment]]\nname = \"bar\"\nlength = \"1\"\narea = \"1\"\n\
        [[node]]\nname = \"a\"\nkind = \"free\"\nends = [\"bar.left\"]\n\
        [[node]]\nname = \"b\"\nkind = \"free\"\nends = [\"bar.right\"]\n";

    /// A blank name is refused, not kept.
    #[test]
    fn a_blank_scene_name_is_refused() {
        assert_eq!(
            scene_problems(&format!("name = \"  \"\n{BAR}")),
            ["scene: name must not be empty"]
        );
    }

    /// `until` may be 0 but not negative.
    #[test]
    fn a_negative_horizon_is_refused_and_zero_accepted() {
        assert_eq!(
            scene_problems(&format!("until = \"-1\"\n{BAR}")),
            ["scene: until must be >= 0, got -1"]
        );
        assert!(scene_problems(&format!("until = \"0\"\n{BAR}")).is_empty());
        assert!(scene_problems(&format!("until = \"1\"\n{BAR}")).is_empty());
    }
}
