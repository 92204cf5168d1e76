//! A third exact method, deliberately naive like [`super::naive`], whose
//! grid grows only where the scene needs it.
//!
//! [`super::naive`] needs one uniform step that every closing instant is a
//! multiple of; a closing at a time such as 9127137409861/2390381632375
//! makes that step, and the work, astronomically fine. Here the instants
//! visited are the lattice `m h` (`h` the rational gcd of the travel times)
//! plus, for each closing that falls strictly between two instants, the
//! shifted lattice `t_c + m h`, all up to the horizon (which is an instant
//! too). That set holds every emission time: a front emitted at an instant
//! of a lattice arrives `tau = n h` later at an instant of the same lattice,
//! and a closing off the instants becomes one by adding its lattice before
//! time moves past it. At every instant, in increasing order, every node
//! applies P-000's rules ([`super::rules`]) to the waves arriving now (what
//! was emitted `tau` earlier, looked up in the far end's record), after all
//! of the instant's arrivals are known. Nothing is shared with the engine
//! but the validated network: no fronts, no event queue, no scheduled
//! closures (the next closing is recomputed from the gap at every instant).
//!
//! A line's record keeps each change of the value it emits, which is what
//! the engine stores too, so the two can be compared list for list.

use std::collections::BTreeSet;

use exactwave::network::{Network, Side};
use exactwave::number::BigRational;
use exactwave::results::TransitionKind;
use num_bigint::BigInt;
use num_traits::ToPrimitive;

use super::naive::{constraint_states, impedances, initial_waves, travel_time_step};
use super::rules;

/// One line's record: the initial content and every change `(time, value)`
/// of what its end emits, in increasing time.
#[derive(Debug, Clone, PartialEq)]
pub struct Record {
    pub initial: BigRational,
    pub changes: Vec<(BigRational, BigRational)>,
}

impl Record {
    /// What the line's end emitted at time `s` (right-continuous; the
    /// initial content before the first change and before `t = 0`).
    pub fn at(&self, s: &BigRational) -> &BigRational {
        match self.changes.partition_point(|(t, _)| t <= s) {
            0 => &self.initial,
            k => &self.changes[k - 1].1,
        }
    }

    fn emit(&mut self, t: &BigRational, value: BigRational) {
        if *self.at(t) != value {
            self.changes.push((t.clone(), value));
        }
    }
}

/// What the lattice method computed.
#[derive(Debug, Clone)]
pub struct LatticeSolution {
    /// The step of every lattice.
    pub h: BigRational,
    /// Every instant visited, in increasing order.
    pub instants: Vec<BigRational>,
    /// Per segment: the right-going line (emitted by its left end) and the
    /// left-going one (emitted by its right end).
    pub f: Vec<Record>,
    pub phi: Vec<Record>,
    /// `(time, constraint name, kind)` for every collision and separation.
    pub transitions: Vec<(BigRational, String, TransitionKind)>,
}

/// The lattice method gave up: it would visit more than `budget` node
/// decisions.
#[derive(Debug, Clone, PartialEq)]
pub struct TooMuchWork {
    pub decisions: u128,
}

/// Solves `network` up to `until`, giving up beyond `budget` node decisions.
pub fn solve_lattice(
    network: &Network,
    until: &BigRational,
    budget: usize,
) -> Result<LatticeSolution, TooMuchWork> {
    let h = travel_time_step(network, &BigRational::from_integer(BigInt::from(0)));
    let nodes = network.node_count() as u128;
    let base = (until / &h).to_integer().to_u128().unwrap_or(u128::MAX);
    let mut decisions = (base + 2).saturating_mul(nodes);
    if decisions > budget as u128 {
        return Err(TooMuchWork { decisions });
    }
    let lattice = |from: &BigRational| -> Vec<BigRational> {
        let count = ((until - from) / &h).to_integer().to_usize().expect("fits");
        (0..=count)
            .map(|m| from + &h * BigRational::from_integer(BigInt::from(m)))
            .collect()
    };
    let zero = BigRational::from_integer(BigInt::from(0));
    let mut pending: BTreeSet<BigRational> = lattice(&zero).into_iter().collect();
    pending.insert(until.clone());

    let taus: Vec<BigRational> = network
        .segments()
        .map(|(_, s)| &s.length / &s.wave_speed)
        .collect();
    let record = |v: BigRational| Record {
        initial: v,
        changes: Vec::new(),
    };
    let (mut f, mut phi): (Vec<Record>, Vec<Record>) = network
        .segments()
        .map(|(_, s)| {
            let (f0, phi0) = initial_waves(s);
            (record(f0), record(phi0))
        })
        .unzip();
    let z = impedances(network);
    let mut constraints = constraint_states(network);
    let mut transitions = Vec::new();
    let mut instants = Vec::new();

    while let Some(t) = pending.pop_first() {
        // Every node's arrivals and decision from the records as they were
        // before this instant; emissions are applied after all have decided.
        let mut emitted: Vec<(usize, Side, BigRational)> = Vec::new();
        for (id, node) in network.nodes() {
            let (w, zs) = rules::incoming(node, &z, |s, side| {
                let sent = &t - &taus[s];
                match side {
                    Side::Right => f[s].at(&sent).clone(),
                    Side::Left => phi[s].at(&sent).clone(),
                }
            });
            let (out, transition) =
                rules::decide(node, &w, &zs, constraints[id.index()].as_mut(), &t);
            if let Some(kind) = transition {
                transitions.push((t.clone(), node.name.clone(), kind));
            }
            // A closing before the next instant becomes an instant, with
            // its lattice.
            let next = pending.first().cloned();
            if let Some(tc) = constraints[id.index()]
                .as_ref()
                .and_then(|c| c.closing_time())
                .filter(|tc| tc <= until && next.as_ref().is_none_or(|n| tc < n))
            {
                let shifted = lattice(&tc);
                decisions += shifted.len() as u128 * nodes;
                if decisions > budget as u128 {
                    return Err(TooMuchWork { decisions });
                }
                pending.extend(shifted);
            }
            for (e, o) in node.ends.iter().zip(out) {
                emitted.push((e.segment.index(), e.side, o));
            }
        }
        for (s, side, value) in emitted {
            match side {
                Side::Left => f[s].emit(&t, value),
                Side::Right => phi[s].emit(&t, value),
            }
        }
        instants.push(t);
    }
    Ok(LatticeSolution {
        h,
        instants,
        f,
        phi,
        transitions,
    })
}
