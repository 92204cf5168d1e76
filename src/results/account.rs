//! Energy, momentum and impulse accounts, each computed straight from the
//! line histories, so that the balances are real checks of the node rules
//! (P-002 energy, P-006 momentum).

use crate::network::{End, NodeId, NodeKind, Side};
use crate::number::Number;

use super::Solution;

/// Energy and momentum at one time.
#[derive(Debug, Clone, PartialEq)]
pub struct EnergyMomentum<T> {
    /// `sum rho A ∫ (f^2 + phi^2) dx` (kinetic + strain).
    pub energy: T,
    /// `sum rho A ∫ v dx`.
    pub momentum: T,
}

/// The account between `t = 0` and the horizon.
#[derive(Debug, Clone, PartialEq)]
pub struct Account<T> {
    pub initial: EnergyMomentum<T>,
    pub at_until: EnergyMomentum<T>,
    /// Momentum given to the rods by barriers and fixed ends over
    /// `[0, until]`; `at_until.momentum = initial.momentum + external_impulse`.
    pub external_impulse: T,
}

impl<T: Number> Solution<T> {
    /// Energy and momentum in the rods at time `t`, from the contents of the
    /// delay lines: the right-going line holds the emissions of
    /// `[t - tau, t]`, spread over the segment at speed `c`.
    pub fn energy_momentum_at(&self, t: &T) -> EnergyMomentum<T> {
        let mut energy = T::zero();
        let mut momentum = T::zero();
        for s in self.network.segment_ids() {
            let k = self.constants(s);
            let from = t.minus(&k.tau);
            let weight = k.mass_per_length.times(&k.wave_speed);
            let mut sq = T::zero();
            let mut lin = T::zero();
            for line in [self.f_line(s), self.phi_line(s)] {
                sq = sq.plus(&line.integrate(&from, t, |v| v.times(v)));
                lin = lin.plus(&line.integrate(&from, t, |v| v.clone()));
            }
            energy = energy.plus(&weight.times(&sq));
            momentum = momentum.plus(&weight.times(&lin));
        }
        EnergyMomentum { energy, momentum }
    }

    /// `∫_0^t N ds` at a segment end (tension > 0). At a right end `N = Z
    /// (phi(s) - f(s - tau))`, at a left end `N = Z (phi(s - tau) - f(s))`.
    pub fn end_impulse(&self, end: End, t: &T) -> T {
        let k = self.constants(end.segment);
        let zero = T::zero();
        let delayed_from = zero.minus(&k.tau);
        let delayed_to = t.minus(&k.tau);
        let id = |v: &T| v.clone();
        let (f, phi) = (self.f_line(end.segment), self.phi_line(end.segment));
        let net = match end.side {
            Side::Right => {
                phi.integrate(&zero, t, id)
                    .minus(&f.integrate(&delayed_from, &delayed_to, id))
            }
            Side::Left => phi
                .integrate(&delayed_from, &delayed_to, id)
                .minus(&f.integrate(&zero, t, id)),
        };
        k.impedance.times(&net)
    }

    /// Momentum a node gives the rods over `[0, t]`: `+∫N` through a right
    /// end, `−∫N` through a left end, summed over its ends.
    pub fn node_impulse(&self, node: NodeId, t: &T) -> T {
        self.network
            .node(node)
            .ends
            .iter()
            .fold(T::zero(), |acc, e| {
                let i = self.end_impulse(*e, t);
                match e.side {
                    Side::Right => acc.plus(&i),
                    Side::Left => acc.minus(&i),
                }
            })
    }

    /// The compressive impulse a constraint transmitted over `[0, t]`
    /// (`∫ -N ds >= 0`, the force at its first end).
    pub fn transmitted_impulse(&self, node: NodeId, t: &T) -> T {
        self.end_impulse(self.network.node(node).ends[0], t)
            .negated()
    }

    /// Momentum given by barriers and fixed ends over `[0, t]`.
    pub fn external_impulse(&self, t: &T) -> T {
        self.network
            .nodes()
            .filter(|(_, n)| matches!(n.kind, NodeKind::Fixed | NodeKind::Barrier { .. }))
            .fold(T::zero(), |acc, (id, _)| {
                acc.plus(&self.node_impulse(id, t))
            })
    }

    /// The gap of a constraint at time `t`, from the displacements of its
    /// ends (independent of the engine's own gap bookkeeping).
    pub fn gap_at(&self, node: NodeId, t: &T) -> Option<T> {
        let n = self.network.node(node);
        let g0 = T::from_rational(n.kind.gap()?);
        let u = |e: &End| self.end_state(*e, t).displacement;
        Some(match (&n.kind, n.ends.as_slice()) {
            (NodeKind::Contact { .. }, [right_end, left_end]) => {
                g0.plus(&u(left_end)).minus(&u(right_end))
            }
            (_, [e]) if e.side == Side::Right => g0.minus(&u(e)),
            (_, [e]) => g0.plus(&u(e)),
            _ => unreachable!("constraints have one or two ends"),
        })
    }

    /// The energy and momentum account over `[0, until]`.
    pub fn account(&self) -> Account<T> {
        Account {
            initial: self.energy_momentum_at(&T::zero()),
            at_until: self.energy_momentum_at(&self.until),
            external_impulse: self.external_impulse(&self.until),
        }
    }
}
