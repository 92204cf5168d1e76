//! Per-constraint summaries of the transition list.

use crate::network::NodeId;
use crate::number::Number;

use super::{Impulses, Solution, TransitionKind};

/// What one contact or barrier did over `[0, until]`.
#[derive(Debug, Clone, PartialEq)]
pub struct ConstraintSummary<T> {
    pub node: NodeId,
    pub collisions: usize,
    pub separations: usize,
    pub first_collision: Option<T>,
    pub last_separation: Option<T>,
    /// Compressive impulse transmitted, `∫ -N dt >= 0`.
    pub impulse: T,
    /// Whether it is closed at `until`.
    pub closed_at_until: bool,
}

impl<T: Number> Solution<T> {
    /// One summary per contact and barrier, in network order.
    pub fn constraint_summaries(&self) -> Vec<ConstraintSummary<T>> {
        self.constraint_summaries_with(&self.impulses_at(&self.until))
    }

    /// [`constraint_summaries`](Self::constraint_summaries), with the
    /// impulses over `[0, until]` already walked.
    pub fn constraint_summaries_with(
        &self,
        impulses: &Impulses<'_, T>,
    ) -> Vec<ConstraintSummary<T>> {
        self.network
            .nodes()
            .filter(|(_, n)| n.kind.is_constraint())
            .map(|(id, _)| {
                let of = |kind| self.transitions_of(id).filter(move |t| t.kind == kind);
                let last = self.transitions_of(id).last();
                ConstraintSummary {
                    node: id,
                    collisions: of(TransitionKind::Collision).count(),
                    separations: of(TransitionKind::Separation).count(),
                    first_collision: of(TransitionKind::Collision).next().map(|t| t.time.clone()),
                    last_separation: of(TransitionKind::Separation)
                        .last()
                        .map(|t| t.time.clone()),
                    impulse: impulses.transmitted(id),
                    closed_at_until: last.is_some_and(|t| t.kind == TransitionKind::Collision),
                }
            })
            .collect()
    }
}
