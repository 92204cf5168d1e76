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
    /// A linear dashpot between the end and a rigid wall: force `−C v` on
    /// the end, so outgoing = `(Z − C)/(Z + C)` · incoming (P-014).
    Dashpot {
        /// The damping `C >= 0` (force per unit velocity).
        damping: BigRational,
    },
    /// A non-reflecting end: a dashpot matched to the end's impedance,
    /// `C = Z`, so outgoing = 0 (P-014).
    Absorbing,
    /// A prescribed axial force `N(t)` at the end (tension > 0), piecewise
    /// constant (P-016). A free end is the history that stays 0.
    Force {
        /// The steps, in increasing time.
        history: Steps,
    },
    /// A prescribed velocity `v(t)` of the end, piecewise constant
    /// (P-016). A fixed end is the history that stays 0.
    Velocity {
        /// The steps, in increasing time.
        history: Steps,
    },
}

/// One step of a prescribed history: from `time` on (until the next
/// step), the value is `value`. Before the first step the value is 0.
#[derive(Debug, Clone, PartialEq)]
pub struct Step {
    /// When the value takes effect, `>= 0`.
    pub time: BigRational,
    /// The value from `time` on.
    pub value: BigRational,
}

/// A piecewise-constant history: its steps in strictly increasing time.
pub type Steps = Vec<Step>;

/// The value of a history at `t` (right-continuous, 0 before the first
/// step).
pub fn step_value_at<'a>(
    history: &'a [Step],
    t: &BigRational,
    zero: &'a BigRational,
) -> &'a BigRational {
    let k = history.partition_point(|s| s.time <= *t);
    if k == 0 { zero } else { &history[k - 1].value }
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
            NodeKind::Dashpot { .. } => "dashpot",
            NodeKind::Absorbing => "absorbing",
            NodeKind::Force { .. } => "force",
            NodeKind::Velocity { .. } => "velocity",
        }
    }

    /// Whether this node is a unilateral constraint (it can open and close).
    pub fn is_constraint(&self) -> bool {
        matches!(self, NodeKind::Contact { .. } | NodeKind::Barrier { .. })
    }

    /// Whether energy or momentum crosses this one-ended node into the
    /// rods' surroundings: a fixed end, a barrier, a dashpot, an absorbing
    /// end or a prescribed history (what the momentum account calls
    /// external).
    pub fn is_external(&self) -> bool {
        !matches!(
            self,
            NodeKind::Free | NodeKind::Weld | NodeKind::Contact { .. }
        )
    }

    /// Whether this node is one of the ends of P-014 and P-016 (a dashpot,
    /// an absorbing end, a prescribed force or velocity): energy is not
    /// conserved across it, and the end-of-impact certificate does not
    /// apply to the body it holds.
    pub fn is_load(&self) -> bool {
        matches!(
            self,
            NodeKind::Dashpot { .. }
                | NodeKind::Absorbing
                | NodeKind::Force { .. }
                | NodeKind::Velocity { .. }
        )
    }

    /// The prescribed history of a force or velocity end.
    pub fn history(&self) -> Option<&[Step]> {
        match self {
            NodeKind::Force { history } | NodeKind::Velocity { history } => Some(history),
            _ => None,
        }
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
