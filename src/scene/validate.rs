//! Validation: a [`RawScene`] becomes a [`Scene`] with a checked
//! [`Network`], or every problem found, each naming its item and field.

use std::collections::BTreeMap;

use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::One;
use toml::Value;

use super::Scene;
use super::raw::{NODE_KEYS, PIECE_KEYS, RawNode, RawScene, RawSegment, SCENE_KEYS, SEGMENT_KEYS};
use crate::network::{Item, NetworkBuilder, NodeKind, Problem, Problems, Segment, Side, Step};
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
            if let Some((_, why)) = OUTSIDE_THE_MODEL.iter().find(|(k, _)| k == key) {
                self.problem(Some(key), *why);
                continue;
            }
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

    /// A prescribed history `[["TIME", "VALUE"], …]`; its order is checked
    /// with the network (P-016).
    fn history(&mut self, value: &Value) -> Option<Vec<Step>> {
        let items = self.listed(
            "history",
            value,
            "an array of [\"TIME\", \"VALUE\"] steps",
            "step",
        )?;
        let mut steps = Vec::new();
        let mut ok = true;
        for (k, item) in items.iter().enumerate() {
            match item {
                Value::Array(pair) if pair.len() == 2 => {
                    let time = self.number(&format!("history step {} time", k + 1), Some(&pair[0]));
                    let v = self.number(&format!("history step {} value", k + 1), Some(&pair[1]));
                    match (time, v) {
                        (Some(time), Some(value)) => steps.push(Step { time, value }),
                        _ => ok = false,
                    }
                }
                other => {
                    self.problem(
                        Some("history"),
                        format!(
                            "step {} must be a pair [\"TIME\", \"VALUE\"], got {other}",
                            k + 1
                        ),
                    );
                    ok = false;
                }
            }
        }
        ok.then_some(steps)
    }

    /// A non-empty array (`what` it must be, each entry an `entry`).
    fn listed<'v>(
        &mut self,
        field: &str,
        value: &'v Value,
        what: &str,
        entry: &str,
    ) -> Option<&'v Vec<Value>> {
        match value {
            Value::Array(items) if items.is_empty() => {
                self.problem(Some(field), format!("must list at least one {entry}"));
                None
            }
            Value::Array(items) => Some(items),
            other => {
                self.problem(
                    Some(field),
                    format!("must be {what}, got {}", other.type_str()),
                );
                None
            }
        }
    }

    /// A segment's or node's `name`: a string with no control character (a
    /// line break would split a table's row) and, with `pieces`, no `[` or
    /// `]`, which name the pieces of a segment given in pieces and the
    /// welds between them (P-015). A name with a problem is still returned,
    /// so that the ends naming it are not reported too.
    fn name(&mut self, value: Option<&Value>, pieces: bool) -> Option<String> {
        let name = self.string("name", value)?;
        if name.chars().any(char::is_control) {
            self.problem(
                Some("name"),
                "must not contain control characters (a line break, a tab, …)",
            );
        }
        if pieces && name.contains(['[', ']']) {
            self.problem(
                Some("name"),
                "must not contain \"[\" or \"]\": NAME[k] names the pieces of a segment given \
                 in pieces",
            );
        }
        Some(name)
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
    let name = top.name(raw.name.as_ref(), false).unwrap_or_default();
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
    // A segment given in pieces is solved as its pieces joined by
    // transparent welds (P-015); its own ends are those of its first and
    // last pieces.
    let mut renamed: BTreeMap<String, (String, String)> = BTreeMap::new();
    for (i, seg) in raw.segment.iter().enumerate() {
        let whole = segment(seg, i, &mut problems);
        match pieces(seg, &whole, &mut problems) {
            None => {
                builder.segment(whole);
            }
            Some(parts) => {
                let name = |k: usize| format!("{}[{}]", whole.name, k + 1);
                for (k, part) in parts.into_iter().enumerate() {
                    if k > 0 {
                        let joint = format!("{}[{}|{}]", whole.name, k, k + 1);
                        let (a, b) = (name(k - 1), name(k));
                        builder.node(
                            &joint,
                            NodeKind::Weld,
                            &[(&a, Side::Right), (&b, Side::Left)],
                        );
                    }
                    builder.segment(part);
                }
                let last = name(seg_piece_count(seg) - 1);
                renamed.insert(whole.name.clone(), (name(0), last));
            }
        }
    }
    for (i, node) in raw.node.iter().enumerate() {
        let (name, kind, ends) = node_spec(node, i, &mut problems);
        let listed: Vec<(&str, Side)> = ends
            .iter()
            .flatten()
            .map(|(s, side)| {
                let s = match (renamed.get(s), side) {
                    (Some((first, _)), Side::Left) => first.as_str(),
                    (Some((_, last)), Side::Right) => last.as_str(),
                    (None, _) => s.as_str(),
                };
                (s, *side)
            })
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
    let name = match c.name(raw.name.as_ref(), true) {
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
    if raw.initial.is_some() {
        for (field, value) in [("velocity", &raw.velocity), ("strain", &raw.strain)] {
            if value.is_some() {
                c.problem(
                    Some(field),
                    "cannot be given with \"initial\" pieces: give it per piece",
                );
            }
        }
    }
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

/// How many pieces a segment's `initial` lists (after [`pieces`] accepted
/// them).
fn seg_piece_count(raw: &RawSegment) -> usize {
    match &raw.initial {
        Some(Value::Array(items)) => items.len(),
        _ => 0,
    }
}

/// The pieces of a segment's piecewise-constant initial state, each a
/// segment of its own (P-015); `None` when it has no `initial`, or when
/// the pieces have problems (reported: the scene then fails).
fn pieces(raw: &RawSegment, whole: &Segment, problems: &mut Vec<Problem>) -> Option<Vec<Segment>> {
    let items = raw.initial.as_ref()?;
    let mut c = Checker {
        item: Item::named(Item::Segment, Some(&whole.name), 0),
        problems,
    };
    let items = c.listed(
        "initial",
        items,
        "[[segment.initial]] tables with from, to, velocity and strain",
        "piece",
    )?;
    let before = c.problems.len();
    let mut parts = Vec::new();
    let mut reached = zero();
    for (k, item) in items.iter().enumerate() {
        let field = format!("initial piece {}", k + 1);
        let Value::Table(table) = item else {
            c.problem(
                Some(&field),
                format!("must be a table, got {}", item.type_str()),
            );
            continue;
        };
        for key in table.keys().filter(|k| !PIECE_KEYS.contains(&k.as_str())) {
            c.problem(
                Some(&field),
                format!("has the unknown key {key:?}: a piece has from, to, velocity and strain"),
            );
        }
        let from = c.required_number(&format!("{field} from"), table.get("from"));
        let to = c.required_number(&format!("{field} to"), table.get("to"));
        let velocity = c.number(&format!("{field} velocity"), table.get("velocity"));
        let strain = c.number(&format!("{field} strain"), table.get("strain"));
        let (Some(from), Some(to)) = (from, to) else {
            continue;
        };
        if from != reached {
            let what = if k == 0 {
                "the segment's left end is at 0".to_string()
            } else if from > reached {
                format!("leaves a gap after the previous piece, which ends at {reached}")
            } else {
                format!("overlaps the previous piece, which ends at {reached}")
            };
            c.problem(Some(&field), format!("starts at {from}, but {what}"));
        }
        if to <= from {
            c.problem(
                Some(&field),
                format!("must have to > from, got from {from} and to {to}"),
            );
        }
        if to > whole.length {
            c.problem(
                Some(&field),
                format!(
                    "ends at {to}, outside the segment (length {})",
                    whole.length
                ),
            );
        }
        parts.push(Segment {
            name: format!("{}[{}]", whole.name, k + 1),
            length: &to - &from,
            velocity: velocity.unwrap_or_else(zero),
            strain: strain.unwrap_or_else(zero),
            ..whole.clone()
        });
        reached = to;
    }
    if c.problems.len() == before && reached != whole.length {
        c.problem(
            Some("initial"),
            format!(
                "pieces end at {reached}, short of the segment's right end at {}",
                whole.length
            ),
        );
    }
    (c.problems.len() == before).then_some(parts)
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
    let name = c.name(raw.name.as_ref(), true).unwrap_or_else(|| {
        if raw.name.is_none() {
            c.problem(Some("name"), "is missing");
        }
        format!("#{}", index + 1)
    });
    let gap = c.number("gap", raw.gap.as_ref());
    let damping = c.number("damping", raw.damping.as_ref());
    let kind_text = c.string("kind", raw.kind.as_ref());
    let history = match kind_text.as_deref() {
        Some("force" | "velocity") => {
            if raw.history.is_none() {
                c.problem(
                    Some("history"),
                    "is missing: list the steps as [[\"TIME\", \"VALUE\"], …]",
                );
            }
            raw.history.as_ref().and_then(|h| c.history(h))
        }
        _ => None,
    };
    let kind = match kind_text.as_deref() {
        Some("free") => Some(NodeKind::Free),
        Some("fixed") => Some(NodeKind::Fixed),
        Some("weld") => Some(NodeKind::Weld),
        Some("contact") => Some(NodeKind::Contact {
            gap: gap.clone().unwrap_or_else(zero),
        }),
        Some("barrier") => Some(NodeKind::Barrier {
            gap: gap.clone().unwrap_or_else(zero),
        }),
        Some("dashpot") => {
            if raw.damping.is_none() {
                c.problem(
                    Some("damping"),
                    "is missing: a dashpot end needs its damping C (use kind = \"absorbing\" for C = Z)",
                );
            }
            damping.clone().map(|damping| NodeKind::Dashpot { damping })
        }
        Some("absorbing") => Some(NodeKind::Absorbing),
        Some("force") => history.clone().map(|history| NodeKind::Force { history }),
        Some("velocity") => history
            .clone()
            .map(|history| NodeKind::Velocity { history }),
        Some(word @ ("mass" | "spring")) => {
            c.problem(
                Some("kind"),
                format!("{word:?} is {}", OUTSIDE_THE_MODEL_KINDS),
            );
            None
        }
        Some(other) => {
            let hint = closest(other, KINDS)
                .map(|k| format!(" (did you mean {k:?}?)"))
                .unwrap_or_default();
            c.problem(
                Some("kind"),
                format!(
                    "{other:?} is not a node kind{hint}: use free, fixed, weld, contact, barrier, dashpot, absorbing, force or velocity"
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
    match (&kind, kind_text.as_deref()) {
        (_, Some("dashpot")) | (_, None) => {}
        (Some(k), _) if k.is_constraint() && raw.damping.is_some() => c.problem(
            Some("damping"),
            format!(
                "is refused on a {k}: a dashpot that acts only while the {k} is closed does nothing \
                 (closed, the relative velocity it would damp is 0, P-014); to damp the end, use a \
                 dashpot end"
            ),
        ),
        _ if raw.damping.is_some() => {
            c.problem(Some("damping"), "is only for dashpot nodes")
        }
        _ => {}
    }
    if raw.history.is_some() && !matches!(kind_text.as_deref(), Some("force" | "velocity")) {
        c.problem(Some("history"), "is only for force and velocity nodes");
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

const KINDS: &[&str] = &[
    "free",
    "fixed",
    "weld",
    "contact",
    "barrier",
    "dashpot",
    "absorbing",
    "force",
    "velocity",
];

/// Why a lumped mass or a spring at an end is refused (P-017).
const OUTSIDE_THE_MODEL_KINDS: &str = "outside the exact model: a lumped mass or a linear spring at an end \
     makes the reflected wave an exponential in time, not a finite set of fronts (P-017); \
     model it as a short segment instead (a mass: a short, stiff, heavy segment; a spring: a short, \
     light, compliant one)";

/// Why a tapered segment is refused (P-017).
const TAPER: &str = "is refused: a continuously varying cross-section reflects at every section and \
     makes no finite set of fronts (P-017); approximate it by a staircase of uniform segments \
     joined by welds";

/// Keys that describe something outside the exact model, with the reason
/// and what to write instead (P-017).
const OUTSIDE_THE_MODEL: &[(&str, &str)] = &[
    ("area_from", TAPER),
    ("area_to", TAPER),
    (
        "mass",
        "is refused: a lumped mass makes the reflected wave an exponential in time, not a \
         finite set of fronts (P-017); model it as a short, stiff, heavy segment",
    ),
    (
        "stiffness",
        "is refused: a spring makes the reflected wave an exponential in time, not a finite \
         set of fronts (P-017); model it as a short, light, compliant segment",
    ),
];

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

    /// Each piece of a piecewise initial state keeps its own velocity and
    /// strain, and its segment's area: `bar` of length 1 and area 2 given
    /// as `[0, 1/4]` at rest and `[1/4, 1]` with `v = 1/2`, `eps = -1/10`
    /// becomes `bar[1]` (length 1/4, v = 0, eps = 0) and `bar[2]` (length
    /// 3/4, v = 1/2, eps = -1/10), both of area 2.
    #[test]
    fn each_piece_keeps_its_own_velocity_and_strain() {
        let text = "[[segment]]\nname = \"bar\"\nlength = \"1\"\narea = \"2\"\n\
            [[segment.initial]]\nfrom = \"0\"\nto = \"1/4\"\n\
            [[segment.initial]]\nfrom = \"1/4\"\nto = \"1\"\nvelocity = \"1/2\"\nstrain = \"-1/10\"\n\
            [[node]]\nname = \"a\"\nkind = \"free\"\nends = [\"bar.left\"]\n\
            [[node]]\nname = \"b\"\nkind = \"free\"\nends = [\"bar.right\"]\n";
        let net = crate::scene::Scene::from_toml_str(text, "test")
            .unwrap()
            .network;
        let q = crate::number::q;
        let piece = |name: &str| net.segment(net.find_segment(name).unwrap()).clone();
        let (p1, p2) = (piece("bar[1]"), piece("bar[2]"));
        assert_eq!(
            (p1.length, p1.velocity, p1.strain, p1.area),
            (q("1/4"), q("0"), q("0"), q("2"))
        );
        assert_eq!(
            (p2.length, p2.velocity, p2.strain, p2.area),
            (q("3/4"), q("1/2"), q("-1/10"), q("2"))
        );
    }
}
