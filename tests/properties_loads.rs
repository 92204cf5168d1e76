//! Properties of random scenes that use the ends and loads of P-014 to
//! P-016: dashpot and absorbing ends, prescribed force and velocity
//! histories (replacing some free or fixed outer ends of random chains and
//! branched networks), and segments given in pieces (P-015).
//!
//! - the energy balance `E(t) = E(0) + W(t) − D(t)` and the momentum
//!   account `P(t) = P(0) + external impulse(t)`, exactly, at 0, every
//!   transition time, every history step, `until` and the midpoints;
//! - the engine agrees with the naive fixed-step method
//!   (`tests/common/naive.rs`, which applies the rules of P-014 and P-016
//!   written from the proofs alone) on every line value at every grid slot;
//! - the fast exact backend (`SmallRational`) gives the same histories, work
//!   and dissipation bit for bit;
//! - a segment given in pieces solves exactly as its pieces welded.
//!
//! `EXACTWAVE_LOAD_CASES` sets the number of cases (default 48; e.g.
//! `EXACTWAVE_LOAD_CASES=2000 cargo test --release --test properties_loads`).

mod common;

use common::{
    NodeSpec, Spec, TAME, any_scene, cases_config, check_against_naive, check_times, frac,
    on_scene, pick, text,
};
use exactwave::engine::{SolveOptions, solve};
use exactwave::network::{NodeKind, Side, Step};
use exactwave::number::{BigRational, Number, SmallRational};
use exactwave::results::{History, Solution};
use exactwave::scene::Scene;
use proptest::prelude::*;

/// What replaces a free or fixed outer end.
#[derive(Debug, Clone)]
enum Load {
    Keep,
    Dashpot(BigRational),
    Absorbing,
    Force(Vec<Step>),
    Velocity(Vec<Step>),
}

/// 1..=3 steps on the grid of 1/8, in increasing time from 0, 1/4 or 1/2.
fn history() -> impl Strategy<Value = Vec<Step>> {
    (
        pick(&[(0, 1), (1, 4), (1, 2)]),
        prop::collection::vec(
            (
                pick(&[(1, 8), (1, 4), (1, 2), (1, 1)]),
                pick(&[(1, 1), (0, 1), (-1, 1), (1, 2), (-3, 2), (2, 1)]),
            ),
            1..=3,
        ),
    )
        .prop_map(|(start, steps)| {
            let mut at = start;
            let mut out = Vec::new();
            for (k, (gap, value)) in steps.into_iter().enumerate() {
                if k > 0 {
                    at = &at + &gap;
                }
                out.push(Step {
                    time: at.clone(),
                    value,
                });
            }
            out
        })
}

fn load() -> impl Strategy<Value = Load> {
    prop_oneof![
        2 => Just(Load::Keep),
        1 => pick(&[(0, 1), (1, 1), (3, 1), (1, 3), (9, 1)]).prop_map(Load::Dashpot),
        1 => Just(Load::Absorbing),
        1 => history().prop_map(Load::Force),
        1 => history().prop_map(Load::Velocity),
    ]
}

/// A random scene whose free and fixed outer ends become loads, in node
/// order, as the list says; at least one load is used.
fn loaded_scene() -> impl Strategy<Value = Spec> {
    (any_scene(&TAME), prop::collection::vec(load(), 8)).prop_map(|(mut spec, loads)| {
        let mut loads = loads.into_iter().cycle();
        let mut used = false;
        for n in &mut spec.nodes {
            if !matches!(n.kind, NodeKind::Free | NodeKind::Fixed) {
                continue;
            }
            let kind = match loads.next().expect("cycled") {
                Load::Keep => continue,
                Load::Dashpot(damping) => NodeKind::Dashpot { damping },
                Load::Absorbing => NodeKind::Absorbing,
                Load::Force(history) => NodeKind::Force { history },
                Load::Velocity(history) => NodeKind::Velocity { history },
            };
            n.kind = kind;
            used = true;
        }
        if !used && let Some(n) = spec.nodes.iter_mut().find(|n| n.ends.len() == 1) {
            n.kind = NodeKind::Absorbing;
        }
        spec
    })
}

/// The check times of the common properties, with every history step and
/// the midpoints around it.
fn times_with_steps(spec: &Spec, sol: &Solution<BigRational>) -> Vec<BigRational> {
    let mut times = check_times(sol);
    for n in &spec.nodes {
        for s in n.kind.history().unwrap_or_default() {
            if s.time <= spec.until {
                times.push(s.time.clone());
            }
        }
    }
    times.sort();
    times.dedup();
    let mids: Vec<BigRational> = times
        .windows(2)
        .map(|w| (&w[0] + &w[1]) / frac(2, 1))
        .collect();
    times.extend(mids);
    times.sort();
    times.dedup();
    times
}

/// The energy balance and the momentum account at each of `times`.
fn check_balances(sol: &Solution<BigRational>, times: &[BigRational]) -> Result<(), TestCaseError> {
    let zero = BigRational::from_integer(0.into());
    let start = sol.energy_momentum_at(&zero);
    for t in times {
        let now = sol.energy_momentum_at(t);
        let x = sol.exchange_at(t);
        prop_assert!(
            x.dissipated >= zero,
            "negative dissipation at t = {}",
            text(t)
        );
        prop_assert_eq!(
            &now.energy,
            &(&start.energy + &x.work - &x.dissipated),
            "energy balance at t = {}",
            text(t)
        );
        prop_assert_eq!(
            &now.momentum,
            &(&start.momentum + &sol.external_impulse(t)),
            "momentum account at t = {}",
            text(t)
        );
    }
    Ok(())
}

/// The fast exact backend gives the same line histories and the same
/// work and dissipation, bit for bit.
fn check_fast_backend(spec: &Spec, exact: &Solution<BigRational>) -> Result<(), TestCaseError> {
    let scene = spec.scene();
    let options = SolveOptions::until(spec.until.clone()).with_max_events(200_000);
    let fast = solve::<SmallRational>(&scene.network, &scene.name, &options)
        .map_err(|e| TestCaseError::fail(format!("fast backend stopped: {e}")))?;
    let as_exact = |h: &History<SmallRational>| History {
        initial: h.initial.to_rational(),
        emissions: h
            .emissions
            .iter()
            .map(|(t, v)| (t.to_rational(), v.to_rational()))
            .collect(),
    };
    for id in exact.network.segment_ids() {
        prop_assert_eq!(&as_exact(fast.f_line(id)), exact.f_line(id), "fast f line");
        prop_assert_eq!(
            &as_exact(fast.phi_line(id)),
            exact.phi_line(id),
            "fast phi line"
        );
    }
    let (x, y) = (fast.account(), exact.account());
    prop_assert_eq!(x.work.to_rational(), y.work);
    prop_assert_eq!(x.dissipated.to_rational(), y.dissipated);
    Ok(())
}

proptest! {
    #![proptest_config(cases_config("EXACTWAVE_LOAD_CASES", 48))]

    /// P-014, P-016: initial + work − dissipated = energy in the rods, and
    /// momentum moves by the external impulse, exactly, at every check
    /// time; and the engine agrees with the naive method everywhere.
    #[test]
    fn energy_balance_and_momentum_hold_with_loads(spec in loaded_scene()) {
        let sol = spec.solve()?;
        let times = times_with_steps(&spec, &sol);
        on_scene(&spec, check_balances(&sol, &times))?;
        let account = sol.account();
        prop_assert_eq!(
            &account.at_until.energy,
            &(&account.initial.energy + &account.work - &account.dissipated)
        );
        on_scene(&spec, check_against_naive(&spec, &sol, 400_000).map(|_| ()))?;
        on_scene(&spec, check_fast_backend(&spec, &sol))?;
    }

    /// P-015: a segment given as 2..=3 pieces of its own velocity and
    /// strain solves exactly as those pieces written as welded segments,
    /// line by line; and energy is conserved.
    #[test]
    fn a_segment_in_pieces_solves_as_its_pieces_welded(
        spec in any_scene(&TAME),
        cuts in prop::collection::vec(pick(&[(1, 2), (1, 4), (3, 4), (1, 3)]), 1..=2),
        states in prop::collection::vec(
            (pick(&[(0, 1), (1, 1), (-1, 2)]), pick(&[(0, 1), (-1, 2), (1, 4)])),
            3,
        ),
    ) {
        let whole = spec.segments[0].clone();
        // Breakpoints as fractions of the length, increasing and distinct.
        let mut fractions: Vec<BigRational> = cuts;
        fractions.sort();
        fractions.dedup();
        let mut bounds = vec![BigRational::from_integer(0.into())];
        bounds.extend(fractions.iter().map(|f| f * &whole.length));
        bounds.push(whole.length.clone());
        let n = bounds.len() - 1;

        // The scene with pieces: the whole segment at rest, then its pieces.
        let mut plain = spec.clone();
        plain.segments[0].velocity = BigRational::from_integer(0.into());
        plain.segments[0].strain = BigRational::from_integer(0.into());
        let mut toml = plain.to_toml();
        let header = format!("name = {:?}\n", whole.name);
        let at = toml.find(&header).expect("segment header");
        let end = toml[at..].find("\n[[").map_or(toml.len(), |k| at + k);
        let mut pieces = String::new();
        for k in 0..n {
            let (v, eps) = &states[k];
            pieces += &format!(
                "\n[[segment.initial]]\nfrom = \"{}\"\nto = \"{}\"\nvelocity = \"{}\"\nstrain = \"{}\"\n",
                text(&bounds[k]), text(&bounds[k + 1]), text(v), text(eps)
            );
        }
        toml.insert_str(end, &pieces);
        let scene = Scene::from_toml_str(&toml, "pieces")
            .map_err(|e| TestCaseError::fail(format!("{e}\n{toml}")))?;

        // The same pieces written as welded segments, named as a scene may
        // name them (`NAME[k]` is the pieces' own).
        let mut welded = spec.clone();
        let name = |k: usize| format!("{}_{}", whole.name, k + 1);
        let parts: Vec<_> = (0..n)
            .map(|k| {
                let mut s = whole.clone();
                s.name = name(k);
                s.length = &bounds[k + 1] - &bounds[k];
                s.velocity = states[k].0.clone();
                s.strain = states[k].1.clone();
                s
            })
            .collect();
        welded.segments.splice(0..1, parts);
        for node in &mut welded.nodes {
            for (seg, side) in &mut node.ends {
                if *seg == whole.name {
                    *seg = match side {
                        Side::Left => name(0),
                        Side::Right => name(n - 1),
                    };
                }
            }
        }
        for k in 1..n {
            welded.nodes.push(NodeSpec {
                name: format!("{}_{}_{}", whole.name, k, k + 1),
                kind: NodeKind::Weld,
                ends: vec![(name(k - 1), Side::Right), (name(k), Side::Left)],
            });
        }

        let options = SolveOptions::until(spec.until.clone())
            .with_max_events(200_000);
        let a = scene.solve::<BigRational>(&options)
            .map_err(|e| TestCaseError::fail(format!("{e}\n{toml}")))?;
        let b = welded.solve()?;
        for (id, seg) in b.network.segments() {
            // A piece `NAME_k` of the welded scene is `NAME[k]` of the other.
            let piece = (1..=n).find(|&k| seg.name == name(k - 1));
            let in_pieces = piece.map_or(seg.name.clone(), |k| format!("{}[{k}]", whole.name));
            let other = a.network.find_segment(&in_pieces).expect("same segments");
            prop_assert_eq!(a.f_line(other), b.f_line(id), "f of {}\n{}", seg.name, toml);
            prop_assert_eq!(a.phi_line(other), b.phi_line(id), "phi of {}\n{}", seg.name, toml);
        }
        let zero = BigRational::from_integer(0.into());
        let e0 = a.energy_momentum_at(&zero).energy;
        let x = a.exchange_at(&a.until);
        prop_assert_eq!(a.energy_momentum_at(&a.until).energy, &e0 + &x.work - &x.dissipated);
    }
}
