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

use super::{EndOfImpact, Extreme, Solution, TransitionKind};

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
        Self::of_knowing(solution, end, &[])
    }

    /// [`of`](Self::of), given per segment (in network order) the largest
    /// `|eps|` over `0 < t < until` with a domain reaching it, as the
    /// report's segment rows find them: with exact numbers, a window whose
    /// top is above that domain's lowest time has the same maximum (P-009,
    /// windows), read without indexing the window again.
    pub fn of_knowing(
        solution: &Solution<T>,
        end: &EndOfImpact<T>,
        until_strains: &[Option<Extreme<T>>],
    ) -> Self {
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
        let eps_up_to = |t: &T| max_strains(solution, t, until_strains);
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

/// Per segment, the largest `|eps|` over the domains of `0 < t < until`
/// (`until` at most the run's), `known` the maxima over the run's whole
/// window where they are at hand.
fn max_strains<T: Number>(
    solution: &Solution<T>,
    until: &T,
    known: &[Option<Extreme<T>>],
) -> Vec<Option<T>> {
    solution
        .network
        .segment_ids()
        .map(|s| {
            // The window's domains are the run's whose lowest time is below
            // `until`: one reaching the run's maximum makes it the window's.
            if T::EXACT
                && let Some(Some(e)) = known.get(s.index())
                && e.domain.time_span().0.total_cmp(until).is_lt()
            {
                return Some(e.value.clone());
            }
            // None only when the interval holds no domain (T = 0).
            solution.segment_domains_to(s, until).max_abs_strain()
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::number::q;
    use crate::results::fixtures;

    /// P-009 (windows): with the run's strain maxima and their domains at
    /// hand, each window's largest `|eps|` is the one its own index finds:
    /// Example 1 to 6 (`exact`) and the chain of three bodies to 8
    /// (`fast`), windows topped at every transition time and halfway
    /// between, where the shortcut applies and where it does not.
    #[test]
    fn windows_read_off_the_runs_maxima_are_the_windows_own() {
        fn check<T: Number>(sol: &Solution<T>) {
            let known: Vec<Option<Extreme<T>>> = sol
                .network
                .segment_ids()
                .map(|s| sol.extremes(s).max_abs_strain)
                .collect();
            let times: Vec<T> = sol.transitions.iter().map(|t| t.time.clone()).collect();
            let mut tops = times.clone();
            tops.extend(times.windows(2).map(|w| w[0].plus(&w[1]).halved()));
            tops.push(sol.until.clone());
            let (mut read, mut indexed) = (0, 0);
            for t in tops.iter().filter(|t| t.is_positive()) {
                for e in &known {
                    let below = e
                        .as_ref()
                        .is_some_and(|e| e.domain.time_span().0.total_cmp(t).is_lt());
                    if below {
                        read += 1;
                    } else {
                        indexed += 1;
                    }
                }
                assert_eq!(
                    max_strains(sol, t, &known),
                    max_strains(sol, t, &[]),
                    "window 0 < t < {}",
                    t.exact_text()
                );
            }
            assert!(
                read > 0 && indexed > 0,
                "both paths: {read} read, {indexed} indexed"
            );
        }
        check(&fixtures::example_1("6"));
        let chain = crate::scene::Scene::from_toml_str(
            include_str!("../../examples/scenes/chain-of-three-bodies.toml"),
            "chain",
        )
        .expect("the example scene");
        let options = crate::engine::SolveOptions::until(q("8"));
        check(
            &chain
                .solve::<crate::number::SmallRational>(&options)
                .expect("within the budget"),
        );
    }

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
