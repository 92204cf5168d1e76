//! Building a [`Network`] from segments and nodes named by their ends,
//! checking everything at once.

use std::collections::{BTreeMap, BTreeSet};

use num_rational::BigRational;
use petgraph::graph::{DiGraph, NodeIndex};

use super::problem::shown_name;
use super::{End, Item, Network, Node, NodeKind, Problem, Problems, Segment, SegmentId, Side};

/// A node named by its ends; kind `None`: a node whose kind or ends could
/// not be read (its ends still count).
type PendingNode = (String, Option<NodeKind>, Vec<(String, Side)>);

/// Collects segments and nodes, then checks them all in [`build`](Self::build).
///
/// ```
/// use exactwave::network::{NetworkBuilder, NodeKind, Segment, Side};
/// use exactwave::number::parse_exact;
/// let q = |s| parse_exact(s).unwrap();
/// let mut b = NetworkBuilder::new();
/// b.segment(Segment::new("bar", q("1"), q("1")).with_velocity(q("1")));
/// b.node("tail", NodeKind::Free, &[("bar", Side::Left)]);
/// b.node("wall", NodeKind::Barrier { gap: q("0") }, &[("bar", Side::Right)]);
/// let net = b.build().unwrap();
/// assert_eq!(net.segment_count(), 1);
///
/// let mut bad = NetworkBuilder::new();
/// bad.segment(Segment::new("bar", q("-1"), q("1")));
/// let err = bad.build().unwrap_err();
/// assert!(err.to_string().contains("segment \"bar\": length must be > 0, got -1"));
/// ```
#[derive(Debug, Default, Clone)]
pub struct NetworkBuilder {
    segments: Vec<Segment>,
    nodes: Vec<PendingNode>,
}

impl NetworkBuilder {
    /// An empty builder.
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds a segment (checked, with everything else, by [`build`](Self::build)).
    pub fn segment(&mut self, segment: Segment) -> &mut Self {
        self.segments.push(segment);
        self
    }

    /// A node attached to the named segment ends.
    pub fn node(&mut self, name: &str, kind: NodeKind, ends: &[(&str, Side)]) -> &mut Self {
        let ends = ends
            .iter()
            .map(|(s, side)| (s.to_string(), *side))
            .collect();
        self.nodes.push((name.to_string(), Some(kind), ends));
        self
    }

    /// A node whose kind or ends list was unreadable: only its name and the
    /// ends it does name are checked (so that they are not reported unused,
    /// nor its arity twice), and the build fails.
    pub(crate) fn node_unchecked(&mut self, name: &str, ends: &[(&str, Side)]) -> &mut Self {
        let ends = ends
            .iter()
            .map(|(s, side)| (s.to_string(), *side))
            .collect();
        self.nodes.push((name.to_string(), None, ends));
        self
    }

    /// Checks every segment and node and returns all problems at once.
    pub fn build(self) -> Result<Network, Problems> {
        let mut problems = Vec::new();
        let seg_item = |name: &str| Item::Segment(shown_name(name));
        let node_item = |name: &str| Item::Node(shown_name(name));

        let mut by_name: BTreeMap<&str, SegmentId> = BTreeMap::new();
        for (i, s) in self.segments.iter().enumerate() {
            if by_name.contains_key(s.name.as_str()) {
                problems.push(Problem::new(
                    seg_item(&s.name),
                    Some("name"),
                    "is used by more than one segment",
                ));
            } else {
                by_name.insert(&s.name, SegmentId(i as u32));
            }
            problems.extend(s.problems(&seg_item(&s.name)));
        }

        let mut node_names: BTreeSet<&str> = BTreeSet::new();
        // Which node holds each end, to find ends used twice or never.
        let mut holder: BTreeMap<End, &str> = BTreeMap::new();
        let mut resolved: Vec<Vec<End>> = Vec::new();
        for (name, kind, ends) in &self.nodes {
            let item = node_item(name);
            if !node_names.insert(name) {
                problems.push(Problem::new(
                    item.clone(),
                    Some("name"),
                    "is used by more than one node",
                ));
            }
            let mut list = Vec::new();
            for (seg, side) in ends {
                let Some(&id) = by_name.get(seg.as_str()) else {
                    problems.push(Problem::new(
                        item.clone(),
                        Some("ends"),
                        format!("name segment {seg:?}, which does not exist"),
                    ));
                    continue;
                };
                let end = End {
                    segment: id,
                    side: *side,
                };
                match holder.get(&end) {
                    Some(other) if other == name => problems.push(Problem::new(
                        item.clone(),
                        Some("ends"),
                        format!("list {seg}.{} twice", side.as_str()),
                    )),
                    Some(other) => problems.push(Problem::new(
                        seg_item(seg),
                        None,
                        format!(
                            "{} end is used by both node {other:?} and node {name:?}",
                            side.as_str()
                        ),
                    )),
                    None => {
                        holder.insert(end, name);
                    }
                }
                list.push(end);
            }
            let Some(kind) = kind else {
                resolved.push(list);
                continue;
            };
            problems.extend(arity_problems(&item, kind, ends));
            if let Some(gap) = kind.gap()
                && *gap < BigRational::from_integer(0.into())
            {
                problems.push(Problem::new(
                    item.clone(),
                    Some("gap"),
                    format!("must be >= 0, got {gap}"),
                ));
            }
            problems.extend(load_problems(&item, kind));
            // A contact always lists the right end (left body) first.
            if matches!(kind, NodeKind::Contact { .. })
                && list.len() == 2
                && list[0].side == Side::Left
            {
                list.swap(0, 1);
            }
            resolved.push(list);
        }
        for (i, s) in self.segments.iter().enumerate() {
            // A second segment of the same name cannot be named by an end.
            if by_name.get(s.name.as_str()) != Some(&SegmentId(i as u32)) {
                continue;
            }
            for side in [Side::Left, Side::Right] {
                if !holder.contains_key(&End {
                    segment: SegmentId(i as u32),
                    side,
                }) {
                    problems.push(Problem::new(
                        seg_item(&s.name),
                        None,
                        format!("{} end is attached to no node", side.as_str()),
                    ));
                }
            }
        }
        // The caller reported why the kind is unknown; fail even if nothing else is wrong.
        if let Some((name, _, _)) = self.nodes.iter().find(|(_, kind, _)| kind.is_none())
            && problems.is_empty()
        {
            problems.push(Problem::new(node_item(name), Some("kind"), "is not known"));
        }
        if !problems.is_empty() {
            return Err(Problems(problems));
        }

        let mut graph =
            DiGraph::<Node, Segment, u32>::with_capacity(self.nodes.len(), self.segments.len());
        let mut at: BTreeMap<End, NodeIndex<u32>> = BTreeMap::new();
        for ((name, kind, _), ends) in self.nodes.into_iter().zip(resolved) {
            let kind = kind.expect("unknown kinds failed above");
            let ix = graph.add_node(Node {
                name,
                kind,
                ends: ends.clone(),
            });
            for e in ends {
                at.insert(e, ix);
            }
        }
        for (i, s) in self.segments.into_iter().enumerate() {
            let id = SegmentId(i as u32);
            let left = at[&End {
                segment: id,
                side: Side::Left,
            }];
            let right = at[&End {
                segment: id,
                side: Side::Right,
            }];
            graph.add_edge(left, right, s);
        }
        Ok(Network { graph })
    }
}

/// Problems with the values of a dashpot or a prescribed history (P-014,
/// P-016): a negative damping; step times that are negative, repeated or
/// out of order.
fn load_problems(item: &Item, kind: &NodeKind) -> Vec<Problem> {
    let zero = BigRational::from_integer(0.into());
    let mut out = Vec::new();
    if let NodeKind::Dashpot { damping } = kind
        && *damping < zero
    {
        out.push(Problem::new(
            item.clone(),
            Some("damping"),
            format!("must be >= 0, got {damping}"),
        ));
    }
    let Some(history) = kind.history() else {
        return out;
    };
    for (k, step) in history.iter().enumerate() {
        if step.time < zero {
            out.push(Problem::new(
                item.clone(),
                Some("history"),
                format!("step {} has time {}, which is negative", k + 1, step.time),
            ));
        }
        if let Some(prev) = k.checked_sub(1).map(|j| &history[j]) {
            if step.time == prev.time {
                out.push(Problem::new(
                    item.clone(),
                    Some("history"),
                    format!("steps {} and {} share the time {}", k, k + 1, step.time),
                ));
            } else if step.time < prev.time {
                out.push(Problem::new(
                    item.clone(),
                    Some("history"),
                    format!(
                        "step {} at time {} comes before step {} at time {}: list the steps in increasing time",
                        k + 1,
                        step.time,
                        k,
                        prev.time
                    ),
                ));
            }
        }
    }
    out
}

fn arity_problems(item: &Item, kind: &NodeKind, ends: &[(String, Side)]) -> Vec<Problem> {
    let n = ends.len();
    let wrong = |msg: String| vec![Problem::new(item.clone(), Some("ends"), msg)];
    match kind {
        NodeKind::Free
        | NodeKind::Fixed
        | NodeKind::Barrier { .. }
        | NodeKind::Dashpot { .. }
        | NodeKind::Absorbing
        | NodeKind::Force { .. }
        | NodeKind::Velocity { .. }
            if n != 1 =>
        {
            wrong(format!(
                "must list exactly one end for a {kind} node, got {n}"
            ))
        }
        NodeKind::Weld if n < 2 => wrong(format!("must list two or more ends for a weld, got {n}")),
        NodeKind::Contact { .. } if n != 2 => {
            wrong(format!("must list exactly two ends for a contact, got {n}"))
        }
        NodeKind::Contact { .. } if ends[0].1 == ends[1].1 => wrong(format!(
            "must join a right end to a left end for a contact, got two {} ends",
            ends[0].1.as_str()
        )),
        // A body cannot hit itself along its own axis.
        NodeKind::Contact { .. } if ends[0].0 == ends[1].0 => wrong(format!(
            "must join two different segments for a contact, got both ends of {:?}",
            ends[0].0
        )),
        _ => Vec::new(),
    }
}
