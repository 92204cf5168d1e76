//! The seed paper's impact measures (P-000, Impact measures): the first
//! separation `T_I` and the largest strains up to it, the proven end
//! `T_II` and the largest strains up to it, and the repeated collisions.
//!
//! The strain maxima are read off the output-sensitive domain extremes
//! (P-009) of the run's own histories with the window's top at `T_I` (or
//! `T_II`): exactly the domains of the run stopped there, since nothing
//! after `T` enters the window (`Solution::extremes_to`), with no new solve
//! and no copy of the histories.

use crate::network::NodeId;
use crate::number::Number;

use super::{EndOfImpact, Solution, TransitionKind};

/// The impact measures of one run.
#[derive(Debug, Clone, PartialEq)]
pub struct ImpactMeasures<T> {
    /// The first separation of any constraint.
    pub t_i: Option<T>,
    /// Per segment, the largest `|eps|` over domains of positive area in
    /// `0 < t < T_I`; `None` without `T_I`.
    pub eps_i: Option<Vec<Option<T>>>,
    /// The proven end of impact ([`EndOfImpact::t_ii`]).
    pub t_ii: Option<T>,
    /// The same maxima over `0 < t < T_II`.
    pub eps_ii: Option<Vec<Option<T>>>,
    /// Per unilateral constraint in network order: collisions after its
    /// first.
    pub repeated_collisions: Vec<(NodeId, usize)>,
    /// Their sum.
    pub repeated_collisions_total: usize,
}

impl<T: Number> ImpactMeasures<T> {
    /// The measures of `solution`, whose end of impact is `end` (`T_II`
    /// is [`EndOfImpact::t_ii`], at most the run's `until`).
    pub fn of(solution: &Solution<T>, end: &EndOfImpact<T>) -> Self {
        let t_ii = end.t_ii();
        let network = &solution.network;
        let t_i = solution
            .transitions
            .iter()
            .find(|t| t.kind == TransitionKind::Separation)
            .map(|t| t.time.clone());
        let repeated_collisions: Vec<(NodeId, usize)> = network
            .nodes()
            .filter(|(_, n)| n.kind.is_constraint())
            .map(|(id, _)| {
                let collisions = solution
                    .transitions_of(id)
                    .filter(|t| t.kind == TransitionKind::Collision)
                    .count();
                (id, collisions.saturating_sub(1))
            })
            .collect();
        let eps_up_to = |t: &T| max_strains(solution, t);
        ImpactMeasures {
            eps_i: t_i.as_ref().map(eps_up_to),
            eps_ii: t_ii.as_ref().map(eps_up_to),
            t_ii,
            t_i,
            repeated_collisions_total: repeated_collisions.iter().map(|(_, n)| n).sum(),
            repeated_collisions,
        }
    }
}

/// Per segment, the largest `|eps|` over the domains of `0 < t < until`.
fn max_strains<T: Number>(solution: &Solution<T>, until: &T) -> Vec<Option<T>> {
    solution
        .network
        .segment_ids()
        // None only when the interval holds no domain (T = 0).
        .map(|s| solution.segment_domains_to(s, until).max_abs_strain())
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::number::q;
    use crate::results::fixtures;

    /// Example 1's transitions (P-007): the contact collides at 0, separates
    /// at 4/5, collides at 37/20 and separates at 14/5; the barrier collides
    /// at 4/5, separates at 77/20, collides at 289/70, separates at 17/4.
    /// At t = 2 the contact is closed after two collisions and one
    /// separation: one repeated collision; the barrier has had one
    /// collision: none. At t = 6 each has had two collisions: one each. The
    /// first separation is the contact's at 4/5.
    #[test]
    fn repeated_collisions_count_collisions_not_separations() {
        for (until, contact, barrier) in [("2", 1, 0), ("6", 1, 1)] {
            let sol = fixtures::example_1(until);
            // Not proven (as at t = 2, where the contact is closed): no T_II.
            let end = EndOfImpact {
                last_transition: sol.transitions.last().map(|t| t.time.clone()),
                proven: false,
                certificate: None,
            };
            let m = ImpactMeasures::of(&sol, &end);
            let c = sol.network.find_node("contact").unwrap();
            let b = sol.network.find_node("barrier").unwrap();
            assert_eq!(m.repeated_collisions, [(c, contact), (b, barrier)]);
            assert_eq!(m.repeated_collisions_total, contact + barrier);
            assert_eq!(m.t_i, Some(q("4/5")), "until {until}");
            assert_eq!((m.t_ii, m.eps_ii), (None, None));
        }
    }
}
