//! Baselines to measure the exact solver against: the [`grid`] method a user
//! would otherwise write, the benchmark [`scenes`], and [`compare`], which
//! scores any run's discrete outcome and event times against an exact
//! solution.
//!
//! Nothing here is exact: it exists to show, by measurement, what exactness
//! buys.

pub mod grid;
pub mod scenes;

use std::cmp::Ordering;

use crate::network::NodeId;
use crate::number::Number;
use crate::results::{Solution, TransitionKind};

pub use grid::{GridOptions, GridSolution, GridTransition, solve_grid};

/// The transitions of any solution, in `f64`.
pub fn transitions_f64<T: Number>(sol: &Solution<T>) -> Vec<GridTransition> {
    sol.transitions
        .iter()
        .map(|t| GridTransition {
            time: t.time.to_f64(),
            node: t.node,
            kind: t.kind,
        })
        .collect()
}

/// How a run's collisions and separations compare with the exact ones.
#[derive(Debug, Clone, PartialEq)]
pub struct Comparison {
    /// Same number of transitions, each constraint the same sequence of
    /// kinds, and the same order wherever the exact times differ.
    pub outcome_right: bool,
    /// Transitions of the exact solution.
    pub exact_count: usize,
    /// Transitions of the run compared with it.
    pub other_count: usize,
    /// Largest `|t_other - t_exact|` over the transitions matched per
    /// constraint (the k-th of a constraint with its k-th), over what both
    /// have.
    pub max_time_error: f64,
}

/// Compares transitions (from the grid, the `f64` backend, …) with an exact
/// solution's.
pub fn compare<T: Number>(exact: &Solution<T>, other: &[GridTransition]) -> Comparison {
    let reference = transitions_f64(exact);
    let mut nodes: Vec<NodeId> = reference.iter().chain(other).map(|t| t.node).collect();
    nodes.sort_unstable();
    nodes.dedup();
    let mut kinds_right = reference.len() == other.len();
    let mut max_time_error = 0.0f64;
    // (exact time, other time) for the matched pairs.
    let mut pairs: Vec<(&T, f64)> = Vec::new();
    for node in nodes {
        let ex: Vec<_> = exact
            .transitions
            .iter()
            .filter(|t| t.node == node)
            .collect();
        let ot: Vec<&GridTransition> = other.iter().filter(|t| t.node == node).collect();
        kinds_right &= ex.len() == ot.len();
        for (e, o) in ex.iter().zip(&ot) {
            kinds_right &= e.kind == o.kind;
            max_time_error = max_time_error.max((e.time.to_f64() - o.time).abs());
            pairs.push((&e.time, o.time));
        }
    }
    // Order: every pair exactly earlier than another must stay earlier.
    pairs.sort_by(|a, b| a.0.total_cmp(b.0));
    let mut order_right = true;
    let mut prev_group_max = f64::NEG_INFINITY;
    let mut i = 0;
    while i < pairs.len() {
        let mut j = i;
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        while j < pairs.len() && pairs[j].0.total_cmp(pairs[i].0) == Ordering::Equal {
            lo = lo.min(pairs[j].1);
            hi = hi.max(pairs[j].1);
            j += 1;
        }
        order_right &= lo >= prev_group_max;
        prev_group_max = hi;
        i = j;
    }
    Comparison {
        outcome_right: kinds_right && order_right,
        exact_count: reference.len(),
        other_count: other.len(),
        max_time_error,
    }
}

/// Largest absolute difference of per-segment maxima (`|strain|` or
/// `|velocity|`), exact against other.
pub fn max_abs_difference(exact: &[f64], other: &[f64]) -> f64 {
    exact
        .iter()
        .zip(other)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max)
}

/// Per-segment `max |strain|` and `max |velocity|` of a solution, in `f64`.
pub fn extremes_f64<T: Number>(sol: &Solution<T>) -> (Vec<f64>, Vec<f64>) {
    sol.network
        .segment_ids()
        .map(|s| {
            let e = sol.extremes(s);
            let v = |x: &Option<crate::results::Extreme<T>>| {
                x.as_ref().map_or(0.0, |m| m.value.to_f64())
            };
            (v(&e.max_abs_strain), v(&e.max_abs_velocity))
        })
        .unzip()
}

/// The number of collisions of a transition list.
pub fn collisions(transitions: &[GridTransition]) -> usize {
    transitions
        .iter()
        .filter(|t| t.kind == TransitionKind::Collision)
        .count()
}
