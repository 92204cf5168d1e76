//! The seed paper's impact measures (P-000, Impact measures): the first
//! separation `T_I` and the largest strains up to it, the proven end
//! `T_II` and the largest strains up to it, and the repeated collisions.
//!
//! The strain maxima are read off the output-sensitive domain extremes of
//! a run whose horizon is `T_I` (or `T_II`): solving again to that time
//! gives exactly the domains of `0 < t < T` (P-009). The caller solves
//! (results never drive the engine).

use crate::network::NodeId;
use crate::number::Number;

use super::{Solution, TransitionKind};

/// The impact measures of one run.
#[derive(Debug, Clone, PartialEq)]
pub struct ImpactMeasures<T> {
    /// The first separation of any constraint.
    pub t_i: Option<T>,
    /// Per segment, the largest `|eps|` over domains of positive area in
    /// `0 < t < T_I`; `None` without `T_I` or when that run ran out of
    /// budget.
    pub eps_i: Option<Vec<Option<T>>>,
    /// The proven end of impact.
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
    /// The measures of `solution`, with `t_ii` the proven end (if any);
    /// `solve_to(t)` solves the same scene to the horizon `t` (`None` when
    /// that run fails), for the strain maxima up to `T_I` and `T_II`.
    pub fn of(
        solution: &Solution<T>,
        t_ii: Option<&T>,
        solve_to: impl Fn(&T) -> Option<Solution<T>>,
    ) -> Self {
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
        let eps_up_to = |t: &T| solve_to(t).map(|clipped| max_strains(&clipped));
        ImpactMeasures {
            eps_i: t_i.as_ref().and_then(eps_up_to),
            eps_ii: t_ii.and_then(eps_up_to),
            t_ii: t_ii.cloned(),
            t_i,
            repeated_collisions_total: repeated_collisions.iter().map(|(_, n)| n).sum(),
            repeated_collisions,
        }
    }
}

/// Per segment, the largest `|eps|` over the domains of `0 < t < until`.
fn max_strains<T: Number>(clipped: &Solution<T>) -> Vec<Option<T>> {
    clipped
        .network
        .segment_ids()
        // None only when the interval holds no domain (T = 0).
        .map(|s| clipped.extremes(s).max_abs_strain.map(|e| e.value))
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
            let m = ImpactMeasures::of(&sol, None, |t| Some(sol.up_to(t)));
            let c = sol.network.find_node("contact").unwrap();
            let b = sol.network.find_node("barrier").unwrap();
            assert_eq!(m.repeated_collisions, [(c, contact), (b, barrier)]);
            assert_eq!(m.repeated_collisions_total, contact + barrier);
            assert_eq!(m.t_i, Some(q("4/5")), "until {until}");
            assert_eq!((m.t_ii, m.eps_ii), (None, None));
        }
    }
}
