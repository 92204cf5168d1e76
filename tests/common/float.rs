//! The `f64` backend against the exact solution (proofs/P-010-f64-backend.md).
//!
//! f64 decides with the tolerance `F64_TOLERANCE = 1e-9` (src/number/float.rs):
//! values within it of zero are zero, times within it (relatively) are one
//! instant. It can therefore differ from the exact solution only where the
//! exact solution has something that small: two distinct instants closer
//! than the tolerance (they merge), a nonzero closed force or open gap rate,
//! a nonzero gap at a decision, or a front whose jump is that small (taken
//! for zero), or an event just off the horizon. [`feature_below`] finds the
//! first of these in the exact solution below [`MARGIN`]; where there is none,
//! [`check_f64_against_exact`] requires the same transitions in the same
//! order, each time within [`time_error_bound`].

use exactwave::engine::{SolveOptions, solve};
use exactwave::network::{NodeId, NodeKind, Side};
use exactwave::number::F64_TOLERANCE;
use num_traits::{Signed, ToPrimitive, Zero};

use super::*;

/// The exact solution's features must be farther than this from zero (or
/// exactly zero) for f64 to be required to agree: a hundred times the
/// tolerance, which leaves room for the rounding errors the f64 run
/// accumulates before it decides (a feature of the f64 run is off the
/// exact one by far less than the tolerance on these scenes, P-010).
pub const MARGIN: f64 = 1e2 * F64_TOLERANCE;

/// Scenes with more fronts than this are only run in f64, not compared: the
/// exact feature scan costs seconds on them in a debug build.
pub const MAX_FRONTS: usize = 1500;

/// The unit roundoff of `f64`, `2^-53`.
pub const UNIT_ROUNDOFF: f64 = f64::EPSILON / 2.0;

/// The bound on `|t_f64 - t_exact|` for an event at `t` preceded by `n`
/// decision instants of the exact run. An event time is the start of the
/// run plus a chain of at most `n + 1` steps, each a travel time or a gap
/// closure `g / (-rate)`. Each step adds the rounding of one addition
/// (relative `u` of a partial sum `<= t`) and the rounding of its own
/// value (the conversion of a travel time, or the division and the
/// rounding of `g` and `rate`, each a few `u` relative): with at most `c =
/// 8` roundings of relative size `u` per step, `|error| <= c (n + 2) u
/// max(t, 1)` (Higham's bound for recursive summation, plus the steps' own
/// roundings). A closure's `g / rate` amplifies the error of a `rate` near
/// zero; the [`MARGIN`] condition keeps rates away from zero.
pub fn time_error_bound(t: f64, n: usize) -> f64 {
    8.0 * (n as f64 + 2.0) * UNIT_ROUNDOFF * t.abs().max(1.0)
}

/// The first feature of the exact solution (see the module docs) that is
/// nonzero but no larger than `margin`, if any: the distance between two
/// distinct decision instants (arrivals, emissions, transitions, the
/// horizon), or the magnitude of a front's jump, of a constraint's closed
/// force or open rate at a decision, or of an open constraint's gap there.
pub fn feature_below(sol: &Solution<BigRational>, margin: &BigRational) -> Option<String> {
    let small = |v: &BigRational| !v.is_zero() && v.abs() <= *margin;
    let net = &sol.network;
    let mut instants: Vec<BigRational> = vec![BigRational::zero(), sol.until.clone()];
    for (id, s) in net.segments() {
        let tau = &sol.constants(id).tau;
        for line in [sol.f_line(id), sol.phi_line(id)] {
            let mut before = &line.initial;
            for (t, v) in &line.emissions {
                if small(&(v - before)) {
                    return Some(format!(
                        "a front of {} jumps by {}",
                        s.name,
                        text(&(v - before))
                    ));
                }
                before = v;
                instants.push(t.clone());
                if t + tau <= sol.until {
                    instants.push(t + tau);
                }
            }
        }
    }
    instants.extend(sol.transitions.iter().map(|t| t.time.clone()));
    instants.sort();
    instants.dedup();
    for w in instants.windows(2) {
        if small(&(&w[1] - &w[0])) {
            return Some(format!("instants {} and {}", text(&w[0]), text(&w[1])));
        }
    }
    for (id, node) in net.nodes() {
        if !node.kind.is_constraint() {
            continue;
        }
        // The node decides at 0, when a wave arrives and when it closes.
        let mut decisions: Vec<BigRational> = vec![BigRational::zero()];
        for end in &node.ends {
            let tau = &sol.constants(end.segment).tau;
            let line = match end.side {
                Side::Right => sol.f_line(end.segment),
                Side::Left => sol.phi_line(end.segment),
            };
            decisions.extend(
                line.emissions
                    .iter()
                    .map(|(t, _)| t + tau)
                    .filter(|t| *t <= sol.until),
            );
        }
        decisions.extend(sol.transitions_of(id).map(|t| t.time.clone()));
        decisions.sort();
        decisions.dedup();
        // The gap is linear between decisions, at the open rate set at the
        // last one (0 while closed).
        let mut gap = node.kind.gap().expect("a constraint").clone();
        let mut last: Option<(BigRational, BigRational)> = None;
        for t in &decisions {
            let (force, rate) = force_and_rate(sol, id, t);
            let what = if closed_after_before(sol, id, t) {
                gap = BigRational::zero();
                [("closed force", force)]
            } else {
                if let Some((since, r)) = &last {
                    gap = &gap + r * (t - since);
                }
                if small(&gap) {
                    return Some(format!(
                        "{} open with gap {} at {}",
                        node.name,
                        text(&gap),
                        text(t)
                    ));
                }
                [("open rate", rate.clone())]
            };
            for (name, v) in what {
                if small(&v) {
                    return Some(format!("{} {name} {} at {}", node.name, text(&v), text(t)));
                }
            }
            last = Some((t.clone(), rate));
        }
    }
    None
}

/// Whether a constraint is closed just before `t` (the state its decision
/// at `t` starts from).
fn closed_after_before(sol: &Solution<BigRational>, node: NodeId, t: &BigRational) -> bool {
    sol.transitions_of(node)
        .filter(|tr| tr.time < *t)
        .last()
        .is_some_and(|tr| tr.kind == TransitionKind::Collision)
}

/// The force a constraint would carry closed and its open gap rate, from
/// the waves arriving at it just after `t` (P-000, from the histories: a
/// wave arriving at `t` was emitted at `t - tau` at the far end).
fn force_and_rate(
    sol: &Solution<BigRational>,
    node: NodeId,
    t: &BigRational,
) -> (BigRational, BigRational) {
    let n = sol.network.node(node);
    let incoming = |k: usize| {
        let end = n.ends[k];
        let tau = &sol.constants(end.segment).tau;
        let line = match end.side {
            Side::Right => sol.f_line(end.segment),
            Side::Left => sol.phi_line(end.segment),
        };
        line.at(&(t - tau)).clone()
    };
    let z = |k: usize| sol.network.segment(n.ends[k].segment).impedance();
    match (&n.kind, n.ends[0].side) {
        (NodeKind::Contact { .. }, _) => {
            let d = incoming(1) - incoming(0);
            let stiffness = int(2) * z(0) * z(1) / (z(0) + z(1));
            (stiffness * &d, int(2) * d)
        }
        (_, Side::Right) => (-int(2) * z(0) * incoming(0), -int(2) * incoming(0)),
        (_, Side::Left) => (int(2) * z(0) * incoming(0), int(2) * incoming(0)),
    }
}

/// Solves `spec` in f64 and compares with the exact solution: always that
/// the f64 run completes; and when the exact solution has no feature
/// below [`MARGIN`] ([`feature_below`]), the same transitions (constraint and kind) in the
/// same order, each time within [`time_error_bound`]. Returns whether the
/// condition held (the transitions were compared).
pub fn check_f64_against_exact(spec: &Spec) -> Result<bool, TestCaseError> {
    let exact = spec.solve()?;
    let scene = spec.scene();
    let options = SolveOptions::until(spec.until.clone()).with_max_events(400_000);
    let float = solve::<f64>(&scene.network, &scene.name, &options)
        .map_err(|e| TestCaseError::fail(format!("f64 stopped: {e}")))?;
    let fronts: usize = exact.lines.iter().map(|l| l.emissions.len()).sum();
    if fronts > MAX_FRONTS {
        return Ok(false);
    }
    let margin = BigRational::from_float(MARGIN).expect("a finite margin");
    if feature_below(&exact, &margin).is_some() {
        return Ok(false);
    }
    let float_kinds: Vec<(NodeId, TransitionKind)> =
        float.transitions.iter().map(|t| (t.node, t.kind)).collect();
    let exact_kinds: Vec<(NodeId, TransitionKind)> =
        exact.transitions.iter().map(|t| (t.node, t.kind)).collect();
    prop_assert_eq!(
        float_kinds,
        exact_kinds,
        "f64 transitions differ where the exact features are farther than {:e} from 0",
        MARGIN
    );
    // Decision instants of the exact run before each transition.
    let mut instants: Vec<BigRational> = exact
        .lines
        .iter()
        .flat_map(|l| l.emissions.iter().map(|(t, _)| t.clone()))
        .chain(exact.transitions.iter().map(|t| t.time.clone()))
        .collect();
    instants.sort();
    instants.dedup();
    for (a, b) in exact.transitions.iter().zip(&float.transitions) {
        let n = instants.partition_point(|t| *t < a.time);
        let exact_t = a.time.to_f64().expect("a finite time");
        let error = (b.time - exact_t).abs();
        let bound = time_error_bound(exact_t, n);
        prop_assert!(
            error <= bound,
            "f64 time {:e} of {} is {:e} off the exact {} (bound {:e} after {} instants)",
            b.time,
            exact.network.node(a.node).name,
            error,
            text(&a.time),
            bound,
            n
        );
    }
    Ok(true)
}
