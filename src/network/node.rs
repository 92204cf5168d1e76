//! Nodes: what a segment end is attached to (P-000, Nodes).

use std::fmt;

use num_rational::BigRational;

use super::SegmentId;

/// Which end of a segment.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Side {
    /// The end at `x = 0`.
    Left,
    /// The end at `x = L`.
    Right,
}

impl Side {
    /// `"left"` or `"right"`, as in scene files (`"rod1.right"`).
    pub fn as_str(self) -> &'static str {
        match self {
            Side::Left => "left",
            Side::Right => "right",
        }
    }
}

/// One end of one segment.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct End {
    /// The segment.
    pub segment: SegmentId,
    /// Which of its ends.
    pub side: Side,
}

/// What a node does to the waves that reach it.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum NodeKind {
    /// `N = 0`: outgoing = incoming.
    Free,
    /// `v = 0`: outgoing = −incoming.
    Fixed,
    /// Two or more ends moving together, forces balanced (a step in area
    /// when two).
    Weld,
    /// Unilateral constraint between a right end (`ends[0]`) and a left end
    /// (`ends[1]`), with an initial gap `>= 0`.
    Contact {
        /// The initial gap, `>= 0`.
        gap: BigRational,
    },
    /// Unilateral constraint between one end and a rigid wall on the side
    /// that end faces, with an initial gap `>= 0`.
    Barrier {
        /// The initial gap, `>= 0`.
        gap: BigRational,
    },
}

impl NodeKind {
    /// The word used for this kind in scene files.
    pub fn keyword(&self) -> &'static str {
        match self {
            NodeKind::Free => "free",
            NodeKind::Fixed => "fixed",
            NodeKind::Weld => "weld",
            NodeKind::Contact { .. } => "contact",
            NodeKind::Barrier { .. } => "barrier",
        }
    }

    /// Whether this node is a unilateral constraint (it can open and close).
    pub fn is_constraint(&self) -> bool {
        matches!(self, NodeKind::Contact { .. } | NodeKind::Barrier { .. })
    }

    /// The initial gap of a constraint.
    pub fn gap(&self) -> Option<&BigRational> {
        match self {
            NodeKind::Contact { gap } | NodeKind::Barrier { gap } => Some(gap),
            _ => None,
        }
    }
}

impl fmt::Display for NodeKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.keyword())
    }
}

/// A node of the network: a junction or a constraint.
#[derive(Debug, Clone, PartialEq)]
pub struct Node {
    /// Unique among the nodes.
    pub name: String,
    /// What it does to the waves.
    pub kind: NodeKind,
    /// The ends attached here, in a fixed order (for a contact: the right end
    /// of the left body, then the left end of the right body).
    pub ends: Vec<End>,
}
