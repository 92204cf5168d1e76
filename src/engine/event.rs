//! The closed set of things that can happen at an instant.

use crate::network::NodeId;

use super::line::LineId;

/// An event of the queue. The derived order is the deterministic tie order
/// between events of one instant (arrivals first, by line, then gap
/// closures, by node, then history steps); it never changes a result, because every event of an
/// instant is applied before any node decides (P-000, Switching rules), but it fixes the
/// order of the work.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Event {
    /// The next pending front of a delay line reaches the line's far end.
    Arrival {
        /// The line whose front arrives.
        line: LineId,
    },
    /// An open constraint's gap reaches zero, if `generation` is still the
    /// constraint's current one (a later decision may have rescheduled it).
    GapClosure {
        /// The constraint.
        node: NodeId,
        /// Its decision count when the closure was scheduled.
        generation: u32,
    },
    /// A prescribed history's step takes effect (P-016).
    Step {
        /// The force or velocity end.
        node: NodeId,
        /// The step's position in the node's history.
        index: u32,
    },
}
