//! Results: plain data out of the engine, and what can be read off it.
//!
//! A [`Solution`] holds the history of every delay line and the list of
//! collisions and separations. Everything else — the state at any section and
//! time, the state domains of the x–t plane, per-segment maxima, energy,
//! momentum, impulses and gaps — is derived from those histories by the
//! functions here, so the renderers need nothing but a `Solution`.

mod account;
mod bodies;
mod domains;
mod end_of_impact;
#[cfg(test)]
pub(crate) mod fixtures;
mod gauge;
mod history;
mod impact_measures;
mod ordered;
mod probe;
mod profile;
mod summary;

pub use account::{Account, EnergyMomentum, Exchange, Impulses};
pub use bodies::{BodiesAt, Body, BodyState, Restitution, bodies};
pub use domains::{
    Domain, DrawnDomain, Extreme, MaximaSearch, SCAN_FACTOR, SegmentDomains, SegmentExtremes,
};
pub use end_of_impact::{
    BodyBound, Certificate, CertificateRead, ConstraintCertificate, EndOfImpact, EndOutcome,
    Verdict,
};
pub use gauge::{Quantity, Step};
pub use history::{History, PieceBounds};
pub use impact_measures::ImpactMeasures;
pub use ordered::domain_label;
pub use probe::SectionState;
pub use profile::ProfilePiece;
pub use summary::ConstraintSummary;

use crate::network::{Network, NodeId, Segment, SegmentId};
use crate::number::Number;

/// Particle velocity from the two waves: `v = f + phi` (P-000, Segments).
pub fn velocity_of<T: Number>(f: &T, phi: &T) -> T {
    f.plus(phi)
}

/// Strain from the two waves: `eps = (phi - f) / c`, compression < 0.
pub fn strain_of<T: Number>(f: &T, phi: &T, wave_speed: &T) -> T {
    phi.minus(f).divided_by(wave_speed)
}

/// What happened to a constraint at an instant.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
#[non_exhaustive]
pub enum TransitionKind {
    /// open → closed (a constraint closed at `t = 0` reports one at 0).
    Collision,
    /// closed → open.
    Separation,
}

impl TransitionKind {
    /// The word used in reports and JSON: `"collision"` or `"separation"`.
    pub fn as_str(self) -> &'static str {
        match self {
            TransitionKind::Collision => "collision",
            TransitionKind::Separation => "separation",
        }
    }
}

/// A collision or separation of one constraint.
#[derive(Debug, Clone, PartialEq)]
pub struct Transition<T> {
    /// The instant, exact with an exact backend (P-003).
    pub time: T,
    /// The contact or barrier.
    pub node: NodeId,
    /// Collision or separation.
    pub kind: TransitionKind,
}

/// How much work a run did.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Stats {
    /// Fronts that reached a node.
    pub arrivals: u64,
    /// Gap closures that fired (stale ones excluded).
    pub gap_closures: u64,
    /// Fronts emitted.
    pub fronts: u64,
    /// Distinct instants at which nodes decided (t = 0 included).
    pub instants: u64,
}

/// A segment's constants in the solution's number type.
#[derive(Debug, Clone, PartialEq)]
pub struct SegmentConstants<T> {
    /// `L`, the length.
    pub length: T,
    /// `c`, the wave speed.
    pub wave_speed: T,
    /// `tau = L / c`.
    pub tau: T,
    /// `Z = E A / c`.
    pub impedance: T,
    /// `rho A = Z / c`.
    pub mass_per_length: T,
}

impl<T: Number> SegmentConstants<T> {
    /// A segment's constants, converted from its exact parameters (inexact
    /// backends round here, once).
    pub fn of(s: &Segment) -> Self {
        SegmentConstants {
            length: T::from_rational(&s.length),
            wave_speed: T::from_rational(&s.wave_speed),
            tau: T::from_rational(&s.travel_time()),
            impedance: T::from_rational(&s.impedance()),
            mass_per_length: T::from_rational(&s.mass_per_length()),
        }
    }
}

/// The complete result of one run, as plain data.
#[derive(Debug, Clone)]
pub struct Solution<T> {
    /// The scene's name.
    pub scene: String,
    /// The horizon; everything at `t <= until` was computed.
    pub until: T,
    /// The network solved.
    pub network: Network,
    /// Per segment, in network order.
    pub constants: Vec<SegmentConstants<T>>,
    /// Per delay line: `2 s` the right-going line of segment `s`, `2 s + 1`
    /// its left-going line.
    pub lines: Vec<History<T>>,
    /// Every collision and separation, by time then constraint name.
    pub transitions: Vec<Transition<T>>,
    /// How much work the run did.
    pub stats: Stats,
}

impl<T: Number> Solution<T> {
    /// Right-going line of a segment (its `f`, emitted at the left end).
    pub fn f_line(&self, s: SegmentId) -> &History<T> {
        &self.lines[2 * s.index()]
    }

    /// Left-going line of a segment (its `phi`, emitted at the right end).
    pub fn phi_line(&self, s: SegmentId) -> &History<T> {
        &self.lines[2 * s.index() + 1]
    }

    /// The constants of segment `s`.
    pub fn constants(&self, s: SegmentId) -> &SegmentConstants<T> {
        &self.constants[s.index()]
    }

    /// The solution up to an earlier horizon `t <= until`, without solving
    /// again: the engine is causal (what is emitted by `t` does not depend
    /// on the horizon), so keeping the emissions and transitions at times
    /// `<= t` gives exactly the solution a run to `t` gives (checked by
    /// `tests/regressions.rs`). `stats`
    /// stay those of the whole run.
    pub fn up_to(&self, t: &T) -> Solution<T> {
        let keep = |time: &T| time.total_cmp(t).is_le() || time.coincides(t);
        Solution {
            scene: self.scene.clone(),
            until: t.clone(),
            network: self.network.clone(),
            constants: self.constants.clone(),
            lines: self
                .lines
                .iter()
                .map(|h| History {
                    initial: h.initial.clone(),
                    emissions: h
                        .emissions
                        .iter()
                        .take_while(|(s, _)| keep(s))
                        .cloned()
                        .collect(),
                })
                .collect(),
            transitions: self
                .transitions
                .iter()
                .take_while(|tr| keep(&tr.time))
                .cloned()
                .collect(),
            stats: self.stats,
        }
    }

    /// The transitions of one constraint, in time order.
    pub fn transitions_of(&self, node: NodeId) -> impl Iterator<Item = &Transition<T>> + '_ {
        self.transitions.iter().filter(move |t| t.node == node)
    }
}
