//! The rod network: segments as the edges and nodes (junctions and
//! constraints) as the vertices of a graph, behind typed ids.
//!
//! A segment is an edge from the node at its left end to the node at its
//! right end. petgraph stays private: the public API speaks only of
//! [`SegmentId`], [`NodeId`], [`End`] and [`Side`].

mod builder;
mod node;
mod problem;
mod representable;
mod segment;

pub use builder::NetworkBuilder;
pub use node::{End, Node, NodeKind, Side, Step, Steps, step_value_at};
pub use problem::{Item, Problem, Problems};
pub use representable::unrepresentable_value;
pub use segment::Segment;

use num_rational::BigRational;
use petgraph::graph::{DiGraph, EdgeIndex, NodeIndex};

/// Index of a segment in its network (the order of the scene file).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct SegmentId(pub(crate) u32);

/// Index of a node in its network (the order of the scene file).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct NodeId(pub(crate) u32);

impl SegmentId {
    /// The position in scene order, from 0 (an index into per-segment vectors).
    pub fn index(self) -> usize {
        self.0 as usize
    }
}

impl NodeId {
    /// The position in scene order, from 0 (an index into per-node vectors).
    pub fn index(self) -> usize {
        self.0 as usize
    }
}

/// A validated rod network: every segment end is attached to exactly one
/// node, every node has the ends its kind needs, every value is in range.
#[derive(Debug, Clone)]
pub struct Network {
    graph: DiGraph<Node, Segment, u32>,
}

impl Network {
    /// How many segments.
    pub fn segment_count(&self) -> usize {
        self.graph.edge_count()
    }

    /// How many nodes.
    pub fn node_count(&self) -> usize {
        self.graph.node_count()
    }

    /// A segment by id.
    pub fn segment(&self, id: SegmentId) -> &Segment {
        &self.graph[EdgeIndex::new(id.index())]
    }

    /// A node by id.
    pub fn node(&self, id: NodeId) -> &Node {
        &self.graph[NodeIndex::new(id.index())]
    }

    /// Segments in scene order.
    pub fn segment_ids(&self) -> impl ExactSizeIterator<Item = SegmentId> + '_ {
        (0..self.segment_count() as u32).map(SegmentId)
    }

    /// Nodes in scene order.
    pub fn node_ids(&self) -> impl ExactSizeIterator<Item = NodeId> + '_ {
        (0..self.node_count() as u32).map(NodeId)
    }

    /// Segments with their ids, in scene order.
    pub fn segments(&self) -> impl Iterator<Item = (SegmentId, &Segment)> + '_ {
        self.segment_ids().map(|id| (id, self.segment(id)))
    }

    /// Nodes with their ids, in scene order.
    pub fn nodes(&self) -> impl Iterator<Item = (NodeId, &Node)> + '_ {
        self.node_ids().map(|id| (id, self.node(id)))
    }

    /// The node a segment end is attached to.
    pub fn node_at(&self, end: End) -> NodeId {
        let (left, right) = self
            .graph
            .edge_endpoints(EdgeIndex::new(end.segment.index()))
            .expect("segment ids come from this network");
        NodeId(
            match end.side {
                Side::Left => left,
                Side::Right => right,
            }
            .index() as u32,
        )
    }

    /// The segment of that name.
    pub fn find_segment(&self, name: &str) -> Option<SegmentId> {
        self.segments()
            .find(|(_, s)| s.name == name)
            .map(|(id, _)| id)
    }

    /// The segments a scene's segment of that name is made of, left to
    /// right: the segment itself, or, for one given in pieces (P-015), its
    /// pieces `NAME[1]`, `NAME[2]`, …; none for no such segment.
    ///
    /// ```
    /// use exactwave::scene::Scene;
    /// let scene = Scene::from_toml_str(r#"
    ///     [[segment]]
    ///     name = "bar"
    ///     length = "1"
    ///     area = "1"
    ///     [[segment.initial]]
    ///     from = "0"
    ///     to = "1/4"
    ///     [[segment.initial]]
    ///     from = "1/4"
    ///     to = "1"
    ///     velocity = "1"
    ///     [[node]]
    ///     name = "a"
    ///     kind = "free"
    ///     ends = ["bar.left"]
    ///     [[node]]
    ///     name = "b"
    ///     kind = "free"
    ///     ends = ["bar.right"]
    /// "#, "doc").unwrap();
    /// let net = &scene.network;
    /// let names: Vec<&str> = net.pieces_of("bar").iter().map(|&s| net.segment(s).name.as_str()).collect();
    /// assert_eq!(names, ["bar[1]", "bar[2]"]);
    /// assert!(net.pieces_of("rod").is_empty());
    /// ```
    pub fn pieces_of(&self, name: &str) -> Vec<SegmentId> {
        if let Some(id) = self.find_segment(name) {
            return vec![id];
        }
        (1..)
            .map_while(|k| self.find_segment(&format!("{name}[{k}]")))
            .collect()
    }

    /// The section `x` along a scene's segment `name` (measured from its
    /// left end) as a segment of the network and `x` along it: for a
    /// segment given in pieces, the piece that holds `x`, the right-hand
    /// one at a cut between two. `None` for no such segment or `x` outside
    /// `[0, L]`.
    pub fn section(&self, name: &str, x: &BigRational) -> Option<(SegmentId, BigRational)> {
        let pieces = self.pieces_of(name);
        let mut start = BigRational::from_integer(0.into());
        if *x < start {
            return None;
        }
        for (k, &id) in pieces.iter().enumerate() {
            let end = &start + &self.segment(id).length;
            if *x < end || (k + 1 == pieces.len() && *x == end) {
                return Some((id, x - &start));
            }
            start = end;
        }
        None
    }

    /// The node of that name.
    pub fn find_node(&self, name: &str) -> Option<NodeId> {
        self.nodes().find(|(_, n)| n.name == name).map(|(id, _)| id)
    }

    /// Positions of the left ends of the segments along one x axis, when the
    /// network is a single line of bodies (every node joins at most one right
    /// end to one left end); `None` for branched or ring networks. The
    /// leftmost point is at `x = 0`; a contact's initial gap is the distance
    /// between the bodies it joins.
    pub fn layout(&self) -> Option<Vec<BigRational>> {
        self.layout_as::<BigRational>()
    }

    /// [`layout`](Self::layout) in an exact backend's numbers: the same
    /// values, in its own arithmetic (a report places its extremes with
    /// them; `f64` would round the sums, so it converts the exact layout).
    pub fn layout_as<T: crate::number::Number>(&self) -> Option<Vec<T>> {
        let n = self.segment_count();
        if n == 0 {
            return None;
        }
        let mut x: Vec<Option<T>> = vec![None; n];
        x[0] = Some(T::zero());
        let length = |s: SegmentId| T::from_rational(&self.segment(s).length);
        let mut stack = vec![SegmentId(0)];
        while let Some(s) = stack.pop() {
            let here = x[s.index()].clone()?;
            for side in [Side::Left, Side::Right] {
                let node = self.node(self.node_at(End { segment: s, side }));
                let (offset, [a, b]) = match (&node.kind, node.ends.as_slice()) {
                    (NodeKind::Weld, [a, b]) => (T::zero(), [*a, *b]),
                    (NodeKind::Contact { gap }, [a, b]) => (T::from_rational(gap), [*a, *b]),
                    (_, [_]) => continue,
                    _ => return None,
                };
                let (right, left) = match (a.side, b.side) {
                    (Side::Right, Side::Left) => (a, b),
                    (Side::Left, Side::Right) => (b, a),
                    _ => return None,
                };
                let (other, other_x) = if right.segment == s && side == Side::Right {
                    (left.segment, here.plus(&length(s)).plus(&offset))
                } else if left.segment == s && side == Side::Left {
                    (
                        right.segment,
                        here.minus(&offset).minus(&length(right.segment)),
                    )
                } else {
                    return None;
                };
                match &x[other.index()] {
                    Some(known) if known.total_cmp(&other_x).is_ne() => return None,
                    Some(_) => {}
                    None => {
                        x[other.index()] = Some(other_x);
                        stack.push(other);
                    }
                }
            }
        }
        let x: Vec<T> = x.into_iter().collect::<Option<_>>()?;
        let min = x
            .iter()
            .reduce(|a, b| if b.total_cmp(a).is_lt() { b } else { a })?
            .clone();
        Some(x.iter().map(|v| v.minus(&min)).collect())
    }
}

#[cfg(test)]
mod tests {
    use crate::number::{BigRational, SmallRational, q};
    use crate::scene::Scene;

    fn scene(file: &str) -> Scene {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("examples/scenes")
            .join(file);
        Scene::from_file(&path).expect("a valid scene")
    }

    /// The chain of three bodies: the striker at 0, the contacts' gaps
    /// between the bodies (1/10, then 0), each left end after the one
    /// before by its length; in either exact arithmetic the same values.
    #[test]
    fn a_line_of_bodies_is_laid_out_with_its_gaps() {
        let net = scene("chain-of-three-bodies.toml").network;
        let want = vec![
            q("0"),
            q("1/2") + q("1/10"),
            q("1/2") + q("1/10") + q("1/3"),
        ];
        assert_eq!(net.layout(), Some(want.clone()));
        let words: Option<Vec<SmallRational>> = net.layout_as();
        let words: Vec<BigRational> = words
            .unwrap()
            .iter()
            .map(crate::number::Number::to_rational)
            .collect();
        assert_eq!(words, want);
    }

    /// Two segments welded into a ring are not a line: the walk comes back
    /// to the first segment at another place, and there is no layout.
    #[test]
    fn a_ring_has_no_layout() {
        let text = "[[segment]]\nname = \"a\"\nlength = \"1\"\narea = \"1\"\n\
            [[segment]]\nname = \"b\"\nlength = \"2\"\narea = \"1\"\n\
            [[node]]\nname = \"j1\"\nkind = \"weld\"\nends = [\"a.right\", \"b.left\"]\n\
            [[node]]\nname = \"j2\"\nkind = \"weld\"\nends = [\"b.right\", \"a.left\"]\n";
        assert_no_layout(text);
    }

    /// Three segments welded at one node are not a line: no layout.
    #[test]
    fn a_branched_network_has_no_layout() {
        let text = "[[segment]]\nname = \"a\"\nlength = \"1\"\narea = \"1\"\n\
            [[segment]]\nname = \"b\"\nlength = \"1\"\narea = \"1\"\n\
            [[segment]]\nname = \"c\"\nlength = \"1\"\narea = \"1\"\n\
            [[node]]\nname = \"joint\"\nkind = \"weld\"\nends = [\"a.right\", \"b.left\", \"c.left\"]\n\
            [[node]]\nname = \"a_end\"\nkind = \"free\"\nends = [\"a.left\"]\n\
            [[node]]\nname = \"b_end\"\nkind = \"free\"\nends = [\"b.right\"]\n\
            [[node]]\nname = \"c_end\"\nkind = \"fixed\"\nends = [\"c.right\"]\n";
        assert_no_layout(text);
    }

    /// The scene `text` is valid and has no layout, in either arithmetic.
    fn assert_no_layout(text: &str) {
        let net = Scene::from_toml_str(text, "no line")
            .expect("a valid scene")
            .network;
        assert_eq!(net.layout(), None);
        assert_eq!(net.layout_as::<SmallRational>(), None);
    }
}
