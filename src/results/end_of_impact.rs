//! The end-of-impact certificate (P-011): once every constraint is open,
//! each body moves rigidly within a vibration bound fixed by its internal
//! energy, so a constraint whose rigid-motion gap outgrows the bounds of
//! the bodies it touches never closes again.
//!
//! Every comparison is exact: the vibration bound `B` is a square root,
//! so the test `x > B_1 + B_2` is done on squares, and the certified time
//! is rational, computed from a rational upper bound of the roots.

use std::cmp::Ordering;

use num_rational::BigRational;

use crate::network::{End, Network, NodeId, NodeKind, SegmentId, Side};
use crate::number::{Enclosure, Number};

mod compliance;

use compliance::{Weights, body_compliance, end_compliance, scene_weights};

use super::account::{Impulses, gap_of};
use super::bodies::{BodiesAt, ProfileSums};
use super::{Body, Solution, TransitionKind};

/// Why a constraint is or is not certified open for good.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum Verdict<T> {
    /// Its gap's lower bound is positive from `from` on (P-011-certificate).
    OpenFrom {
        /// The time from which the gap's lower bound stays positive.
        from: T,
    },
    /// Closed at the instant the certificate was evaluated.
    Closed,
    /// The rigid motions close the gap (`opening rate < 0`): the bodies
    /// will meet again.
    Approaching,
    /// The rigid gap does not grow and does not exceed the vibration
    /// bounds: this certificate can never hold while the motion stays as
    /// it is.
    Stalled,
    /// At rest against the constraint: rigid gap 0, opening rate 0 and no
    /// internal energy. Nothing ever happens again, yet the constraint
    /// stays touching, so the impact never ends (P-011-resting).
    Resting,
}

/// Where the end of impact reads the state its certificate needs
/// ([`Solution::certificate_read`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CertificateRead {
    /// No certificate: a constraint is closed at `until`, or a load acts.
    None,
    /// At the last transition itself.
    AtLastTransition,
    /// At `until` (P-011-until).
    AtUntil,
}

/// The certificate of one constraint at the evaluation instant `t0`.
#[derive(Debug, Clone, PartialEq)]
pub struct ConstraintCertificate<T> {
    /// The constraint.
    pub node: NodeId,
    /// Gap of the rigid motions at `t0` (displacements of the ends' bodies'
    /// rigid motions, in the frame of the scene's initial positions).
    pub rigid_gap: T,
    /// `d(rigid gap)/dt` after `t0`.
    pub opening_rate: T,
    /// `B^2 = 2 E_int K` at each end of the constraint, `K` that end's
    /// compliance in its body (P-011-end-weights): the end stays within `B`
    /// of its rigid motion.
    pub vibration_squared: Vec<T>,
    /// What the certificate says of it.
    pub verdict: Verdict<T>,
}

impl<T: Number> ConstraintCertificate<T> {
    /// The verdict the same rigid gap and opening rate would get at `t0`
    /// with other squared vibration bounds at the constraint's ends (the
    /// whole-body bounds [`BodyBound::vibration_squared`], say): the same
    /// exact test, ignoring whether a constraint is closed at `t0`.
    pub fn verdict_with(&self, t0: &T, vibration_squared: &[T]) -> Verdict<T> {
        verdict(t0, &self.rigid_gap, &self.opening_rate, vibration_squared)
    }
}

/// The rigid motion and vibration bound of one body after `t0`.
#[derive(Debug, Clone, PartialEq)]
pub struct BodyBound<T> {
    /// The body.
    pub body: Body,
    /// `V = P / M`, or 0 with a fixed end.
    pub velocity: T,
    /// `E - P^2 / (2M)`, or `E` with a fixed end.
    pub internal_energy: T,
    /// `B^2 = 2 E_int sum L / (E A)` over the body: every section of it
    /// stays within `B` of the rigid motion. The certificate uses the
    /// sharper bound of each constraint end instead
    /// ([`BodyBound::vibration_squared_at`], P-011-end-weights).
    pub vibration_squared: T,
    /// The fixed end the rigid motion is anchored to (a fixed body).
    fixed_end: Option<End>,
    /// The mass-weighted mean displacement from the unstrained
    /// configuration at `t0` (for a fixed body: that of its fixed end).
    anchor: T,
    /// Per segment of the network (only this body's are set): the
    /// displacement of the unstrained configuration at its left end
    /// relative to the scene's initial positions (P-011-initial-strain).
    initial_offset_left: Vec<Option<T>>,
}

/// The certificate evaluated at one instant `t0` when every constraint is
/// open.
#[derive(Debug, Clone, PartialEq)]
pub struct Certificate<T> {
    /// The evaluation instant (the last transition, in
    /// [`Solution::end_of_impact`]).
    pub at: T,
    /// The bound of every body, in network order.
    pub bodies: Vec<BodyBound<T>>,
    /// Per unilateral constraint, in network order.
    pub constraints: Vec<ConstraintCertificate<T>>,
}

impl<T: Number> Certificate<T> {
    /// The time the run must reach without a closure for the certificate
    /// to prove the end: the latest `OpenFrom`; `None` unless every
    /// constraint is certified.
    pub fn needs_until(&self) -> Option<T> {
        let mut latest = self.at.clone();
        for c in &self.constraints {
            match &c.verdict {
                Verdict::OpenFrom { from } => {
                    if from.total_cmp(&latest) == Ordering::Greater {
                        latest = from.clone();
                    }
                }
                _ => return None,
            }
        }
        Some(latest)
    }

    /// Whether the impact never ends: a constraint rests at zero velocity
    /// and every other is resting or certified open, so nothing ever
    /// disturbs the resting bodies (P-011-resting).
    pub fn resting(&self) -> bool {
        let settled = |c: &ConstraintCertificate<T>| {
            matches!(c.verdict, Verdict::Resting | Verdict::OpenFrom { .. })
        };
        self.constraints
            .iter()
            .any(|c| c.verdict == Verdict::Resting)
            && self.constraints.iter().all(settled)
    }
}

/// What a run tells about the end of impact.
#[derive(Debug, Clone, PartialEq)]
pub struct EndOfImpact<T> {
    /// The last transition up to `until` (the end of impact when proven);
    /// `None` when nothing ever closed or opened.
    pub last_transition: Option<T>,
    /// Whether the end is proven: every constraint certified open, from
    /// times the run reached.
    pub proven: bool,
    /// The certificate at the last transition; `None` when a constraint is
    /// closed at `until`.
    pub certificate: Option<Certificate<T>>,
}

impl<T: Number> EndOfImpact<T> {
    /// The horizon a longer run needs for the certificate to prove the end
    /// (every constraint certified, some from beyond `until`).
    pub fn needs_until(&self) -> Option<T> {
        self.certificate.as_ref()?.needs_until()
    }

    /// `T_II`, the end of impact of the seed's measures (P-000, "Impact
    /// measures"): the last transition when the end is proven. `None` when
    /// it is not proven, and when nothing ever closed or opened: there was
    /// no impact, hence no last separation to end it (P-011-no-impact).
    /// The report and the sweep rows both read it here.
    ///
    /// ```
    /// use exactwave::engine::solve_to_the_end;
    /// use exactwave::number::BigRational;
    /// use exactwave::scene::Scene;
    ///
    /// let sc = Scene::seed_example_1();
    /// let run = solve_to_the_end::<BigRational>(&sc.network, &sc.name, None, 100_000, &());
    /// assert_eq!(run.end.t_ii(), Some(BigRational::new(17.into(), 4.into())));
    /// ```
    pub fn t_ii(&self) -> Option<T> {
        self.last_transition.clone().filter(|_| self.proven)
    }

    /// Whether a constraint rests at zero velocity: the end never comes.
    pub fn never(&self) -> bool {
        self.certificate.as_ref().is_some_and(|c| c.resting())
    }

    /// What the certificate says of the end: proven, never, or not proven.
    pub fn outcome(&self) -> EndOutcome {
        if self.proven {
            EndOutcome::Proven
        } else if self.never() {
            EndOutcome::Never
        } else {
            EndOutcome::NotProven
        }
    }
}

/// How a run to the end of impact ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum EndOutcome {
    /// Every constraint certified open for good: the impact ended at the
    /// last transition.
    Proven,
    /// A body rests against a constraint at zero velocity: it stays
    /// touching forever, so the impact never ends.
    Never,
    /// The horizon or the work budget came first.
    NotProven,
}

impl EndOutcome {
    /// The outcome as the report names it.
    pub fn as_str(self) -> &'static str {
        match self {
            EndOutcome::Proven => "proven",
            EndOutcome::Never => "never ends",
            EndOutcome::NotProven => "not proven",
        }
    }
}

impl<T: Number> Solution<T> {
    /// Whether a constraint is closed just after `t` (`t <= until`): its
    /// last transition at or before `t` is a collision.
    pub fn closed_after(&self, node: NodeId, t: &T) -> bool {
        // The transitions are in time order: searched from the last, which
        // is where `t` (a certificate's time, near `until`) usually lies,
        // with no comparison of the earlier (long) times.
        self.transitions
            .iter()
            .rev()
            .filter(|tr| tr.node == node)
            .find(|tr| tr.time.total_cmp(t).is_le())
            .is_some_and(|tr| tr.kind == TransitionKind::Collision)
    }

    /// The end-of-impact certificate at `t0` (`0 <= t0 <= until`), from
    /// the state just after `t0` (P-011-certificate). A constraint closed
    /// at `t0` gets [`Verdict::Closed`]; the bounds of the others assume
    /// every constraint stays open, which is what the certificate proves
    /// by contradiction once the run has reached [`Certificate::needs_until`].
    pub fn end_of_impact_certificate(&self, t0: &T) -> Certificate<T> {
        self.certificate_from(t0, &self.bodies_at(t0), |e| {
            self.end_state(e, t0).displacement
        })
    }

    /// The certificate at `t0` from the bodies' states at `at.t >= t0` and
    /// the displacements `u` of the segments' left ends there. With `at.t >
    /// t0` this holds only when nothing changes a body's energy and
    /// momentum in `(t0, at.t]` (every constraint open, no load): then each
    /// free body's mean displacement at `t0` is the one at `at.t` less `V
    /// (at.t - t0)` (P-011-until).
    fn certificate_from(
        &self,
        t0: &T,
        at: &BodiesAt<T>,
        displacement: impl Fn(End) -> T,
    ) -> Certificate<T> {
        assert!(
            at.displacement,
            "the certificate reads the displacement sums"
        );
        // `K` in the run's own numbers, from its segment constants (`E A =
        // Z c`): the scene's rationals are slower to compute with.
        // Each segment's once: every body bound and constraint end reads them.
        let table: Vec<(T, T)> = self
            .network
            .segment_ids()
            .map(|s| {
                let k = self.constants(s);
                (
                    k.length.divided_by(&k.impedance.times(&k.wave_speed)),
                    k.mass_per_length.times(&k.length),
                )
            })
            .collect();
        let weights = |s: SegmentId| table[s.index()].clone();
        let bounds: Vec<BodyBound<T>> = (0..at.bodies.len())
            .map(|i| self.body_bound(at, i, t0, &displacement, &weights))
            .collect();
        let body_of = |e: &End| {
            bounds
                .iter()
                .find(|b| b.body.segments.contains(&e.segment))
                .expect("every segment is in a body")
        };
        let any_closed = self
            .network
            .nodes()
            .any(|(id, n)| n.kind.is_constraint() && self.closed_after(id, t0));
        let mut constraints = Vec::new();
        for (id, node) in self.network.nodes() {
            let Some(g0) = node.kind.gap() else { continue };
            let rigid = |e: &End| {
                let b = body_of(e);
                (
                    b.rigid_end_displacement(&self.network, *e),
                    b.velocity.clone(),
                )
            };
            let g0 = T::from_rational(g0);
            // The same signs as `gap_at`, with the rigid motions.
            let rigid_gap = gap_of(node, &g0, |e| rigid(e).0);
            let opening_rate = gap_of(node, &T::zero(), |e| rigid(e).1);
            let vibration_squared: Vec<T> = node
                .ends
                .iter()
                .map(|e| body_of(e).vibration_squared_with(&self.network, *e, &weights))
                .collect();
            let verdict = if self.closed_after(id, t0) {
                Verdict::Closed
            } else if any_closed {
                // Bodies are not free while another constraint holds them.
                Verdict::Stalled
            } else {
                verdict(t0, &rigid_gap, &opening_rate, &vibration_squared)
            };
            constraints.push(ConstraintCertificate {
                node: id,
                rigid_gap,
                opening_rate,
                vibration_squared,
                verdict,
            });
        }
        Certificate {
            at: t0.clone(),
            bodies: bounds,
            constraints,
        }
    }

    /// The end of impact as far as this run shows it: the certificate at
    /// the last transition, proven when every constraint is certified open
    /// from a time the run reached (P-011-certificate).
    ///
    /// The certificate's state is read at whichever of the last transition
    /// and `until` is the shorter walk ([`Solution::certificate_read`]):
    /// both give the same certificate (P-011-until).
    pub fn end_of_impact(&self) -> EndOfImpact<T> {
        if let Some(end) = self.end_without_certificate() {
            return end;
        }
        if self.reads_at_until() {
            self.end_of_impact_with(&self.bodies_at(&self.until), &self.impulses_at(&self.until))
        } else {
            let t0 = self.last_transition_or_start();
            self.end_with(self.end_of_impact_certificate(&t0))
        }
    }

    /// Where [`end_of_impact`](Self::end_of_impact) reads the certificate's
    /// state: at the last transition `t0` while fewer than half of all
    /// emissions came by then (the walks to `t0` are then the shorter:
    /// the profiles at `t0` hold fewer fronts, and the end displacements
    /// integrate the histories up to `t0` only), else at `until`, where the
    /// report walks the profiles and the lines anyway (P-011-until).
    pub fn certificate_read(&self) -> CertificateRead {
        if !self.needs_certificate() {
            CertificateRead::None
        } else if self.reads_at_until() {
            CertificateRead::AtUntil
        } else {
            CertificateRead::AtLastTransition
        }
    }

    /// Whether at least half of all emissions came by the last transition:
    /// the certificate is then read at `until`.
    fn reads_at_until(&self) -> bool {
        let t0 = self.last_transition_or_start();
        let (by_t0, all) = self.lines.iter().fold((0, 0), |(b, a), line| {
            let e = &line.emissions;
            (
                b + e.partition_point(|(t, _)| t.total_cmp(&t0).is_le()),
                a + e.len(),
            )
        });
        2 * by_t0 >= all
    }

    /// The last transition, or `t = 0` when nothing ever closed or opened.
    fn last_transition_or_start(&self) -> T {
        self.transitions
            .last()
            .map_or_else(T::zero, |t| t.time.clone())
    }

    /// The end of impact the certificate at the last transition gives.
    fn end_with(&self, certificate: Certificate<T>) -> EndOfImpact<T> {
        let proven = certificate
            .needs_until()
            .is_some_and(|t| t.total_cmp(&self.until).is_le());
        EndOfImpact {
            last_transition: self.transitions.last().map(|t| t.time.clone()),
            proven,
            certificate: Some(certificate),
        }
    }

    /// [`end_of_impact`](Self::end_of_impact) from the bodies' states and
    /// the impulse walk at `until`, which the report reads too: the
    /// certificate at the last transition `t0` is read off the state at
    /// `until`, since nothing changes a body's energy and momentum after
    /// `t0` (P-011-until).
    pub fn end_of_impact_with(
        &self,
        at_until: &BodiesAt<T>,
        impulses: &Impulses<'_, T>,
    ) -> EndOfImpact<T> {
        assert!(
            at_until.t.coincides(&self.until) && impulses.t().coincides(&self.until),
            "the state and the impulses are those at until"
        );
        if let Some(end) = self.end_without_certificate() {
            return end;
        }
        let t0 = self.last_transition_or_start();
        if !T::EXACT {
            // `f64`: every left end off its own lines, the roundings it has
            // always had.
            return self
                .end_with(self.certificate_from(&t0, at_until, |e| impulses.end_displacement(e)));
        }
        let left = self.left_end_displacements(at_until, &impulses.segments_read(), |e| {
            impulses.end_displacement(e)
        });
        self.end_with(self.certificate_from(&t0, at_until, |e| {
            left[e.segment.index()]
                .clone()
                .unwrap_or_else(|| impulses.end_displacement(e))
        }))
    }

    /// Per segment of a body with displacement sums, the displacement of
    /// its left end at the sums' instant, each body's from the lines of one
    /// segment only, its root (P-011-stretch): the first of the body's
    /// segments in `read` (whose lines the impulses walk anyway), else its
    /// first. Across a weld every end has the same displacement, and along
    /// a segment the right end's is the left end's plus the stretch
    /// `(1/c) ∫ d dx` of its profile less its initial one, `eps0 L`.
    pub(crate) fn left_end_displacements(
        &self,
        at: &BodiesAt<T>,
        read: &[SegmentId],
        walk: impl Fn(End) -> T,
    ) -> Vec<Option<T>> {
        let net = &self.network;
        let mut left: Vec<Option<T>> = vec![None; net.segment_count()];
        if !at.displacement {
            return left;
        }
        // Per segment, the profile's sums, found by index.
        let mut sums_of: Vec<Option<&ProfileSums<T>>> = vec![None; net.segment_count()];
        for sums in at.sums.iter().flatten() {
            sums_of[sums.segment.index()] = Some(sums);
        }
        // `u(L) − u(0)`: the profile's stretch less the initial one, since
        // displacements are measured from the initial positions
        // (P-011-initial-strain).
        let stretch = |s: SegmentId| {
            let sums = sums_of[s.index()].expect("a body's sums cover its segments");
            sums.stretch
                .divided_by(&self.constants(s).wave_speed)
                .minus(&stretch_of::<T>(net, s))
        };
        for body in at.bodies.iter().filter(|b| !b.fixed) {
            // A fixed body is anchored at its fixed end: no displacement read.
            let root = self.displacement_root(body, read);
            let at_root = walk(End {
                segment: root,
                side: Side::Left,
            });
            carry_to_left_ends(net, root, at_root, stretch, &mut left);
        }
        left
    }

    /// The segments whose lines a certificate read at `until` walks, with
    /// `read` those the impulses walk: with exact numbers, `read` and each
    /// free body's root (P-011-stretch); with `f64`, every segment.
    pub(crate) fn certificate_lines(&self, read: Vec<SegmentId>) -> Vec<SegmentId> {
        if !T::EXACT {
            return self.network.segment_ids().collect();
        }
        let roots: Vec<SegmentId> = super::bodies::bodies(&self.network)
            .iter()
            .filter(|b| !b.fixed)
            .map(|b| self.displacement_root(b, &read))
            .collect();
        let mut lines = read;
        lines.extend(roots);
        lines.sort();
        lines.dedup();
        lines
    }

    /// The segment whose lines give a free body's displacements
    /// ([`left_end_displacements`](Self::left_end_displacements)): its
    /// first segment in `read` (sorted, as [`Impulses::segments_read`]
    /// gives it), else its first.
    pub(crate) fn displacement_root(&self, body: &Body, read: &[SegmentId]) -> SegmentId {
        debug_assert!(read.is_sorted(), "the segments read, in order");
        body.segments
            .iter()
            .copied()
            .find(|s| read.binary_search(s).is_ok())
            .unwrap_or(body.segments[0])
    }

    /// Whether [`end_of_impact`](Self::end_of_impact) evaluates the
    /// certificate (every constraint open at `until`, no load), which reads
    /// the displacement of every body segment's left end.
    pub(crate) fn needs_certificate(&self) -> bool {
        self.end_without_certificate().is_none()
    }

    /// The end of impact when no certificate exists: a constraint closed at
    /// `until`, or a dashpot or a prescribed load, which changes a body's
    /// momentum and energy while every constraint is open, so the
    /// certificate's free bodies do not exist (P-014, P-016). `None` when
    /// the certificate is to be evaluated.
    /// Whether some constraint is closed just after `until`.
    pub(crate) fn closed_at_until(&self) -> bool {
        self.network
            .nodes()
            .any(|(id, n)| n.kind.is_constraint() && self.closed_after(id, &self.until))
    }

    fn end_without_certificate(&self) -> Option<EndOfImpact<T>> {
        let loaded = self.network.nodes().any(|(_, n)| n.kind.is_load());
        (self.closed_at_until() || loaded).then(|| EndOfImpact {
            last_transition: self.transitions.last().map(|t| t.time.clone()),
            proven: false,
            certificate: None,
        })
    }

    /// The rigid motion and vibration bound after `t0` of body `i`, from
    /// its state and profile sums at `bodies.t >= t0` and the displacements
    /// of its segments' left ends there.
    fn body_bound(
        &self,
        bodies: &BodiesAt<T>,
        i: usize,
        t0: &T,
        displacement: &impl Fn(End) -> T,
        weights: Weights<'_, T>,
    ) -> BodyBound<T> {
        let (body, st, sums, at) = (
            &bodies.bodies[i],
            &bodies.states[i],
            &bodies.sums[i],
            &bodies.t,
        );
        let offsets = initial_offsets::<T>(&self.network, body);
        let two = T::from_integer(2);
        let (velocity, internal_energy) = if body.fixed {
            (T::zero(), st.energy())
        } else {
            let rigid_kinetic = st
                .momentum
                .times(&st.momentum)
                .divided_by(&two.times(&st.mass));
            (st.velocity.clone(), st.energy().minus(&rigid_kinetic))
        };
        let compliance = body_compliance(body, weights);
        let fixed_end = body.fixed.then(|| {
            self.network
                .nodes()
                .find(|(_, n)| {
                    n.kind == NodeKind::Fixed && body.segments.contains(&n.ends[0].segment)
                })
                .map(|(_, n)| n.ends[0])
                .expect("a fixed body has a fixed end")
        });
        let anchor = match fixed_end {
            // The fixed end never moves from its initial position.
            Some(f) => offset_at(&self.network, &offsets, f),
            // The rigid motion at `t0`, drifted back from `at`.
            None => mean_displacement(self, &offsets, &st.mass, sums, displacement)
                .minus(&velocity.times(&at.minus(t0))),
        };
        BodyBound {
            fixed_end,
            vibration_squared: two.times(&internal_energy).times(&compliance),
            internal_energy,
            velocity,
            anchor,
            initial_offset_left: offsets,
            body: body.clone(),
        }
    }
}

/// `(1/M) sum rho A ∫ (u + w) dx` at the instant of `sums`: the mean
/// displacement from the unstrained configuration (`w` the initial
/// offsets, `displacement` that of each segment's left end at the instant).
/// Along a piece of constant state the displacement `u + w` is linear
/// with slope `eps`, so each piece integrates exactly by its midpoint.
fn mean_displacement<T: Number>(
    sol: &Solution<T>,
    offsets: &[Option<T>],
    mass: &T,
    sums: &[ProfileSums<T>],
    displacement: &impl Fn(End) -> T,
) -> T {
    let mut total = T::zero();
    for sum in sums {
        let s = sum.segment;
        let k = sol.constants(s);
        let left = End {
            segment: s,
            side: Side::Left,
        };
        // `∫_0^L (u + w) dx = (u(0) + w) L + (1/c) ∫ c (u(x) - u(0)) dx`.
        let u0 = displacement(left).plus(
            offsets[s.index()]
                .as_ref()
                .expect("offset of a body segment"),
        );
        let integral = u0
            .times(&k.length)
            .plus(&sum.rise.divided_by(&k.wave_speed));
        total = total.plus(&k.mass_per_length.times(&integral));
    }
    total.divided_by(mass)
}

impl<T: Number> BodyBound<T> {
    /// `B^2 = 2 E_int K(end)` at one end of this body, `K(end)` its
    /// compliance seen from that end (P-011-end-weights): the end's
    /// displacement stays within `B` of its rigid motion. Never above
    /// [`vibration_squared`](Self::vibration_squared).
    pub fn vibration_squared_at(&self, network: &Network, end: End) -> T {
        let scene = scene_weights(network);
        let weights = |s: SegmentId| {
            let (k, m) = scene(s);
            (T::from_rational(&k), T::from_rational(&m))
        };
        self.vibration_squared_with(network, end, &weights)
    }

    /// [`vibration_squared_at`](Self::vibration_squared_at) with the
    /// segments' `L / (E A)` and masses given.
    fn vibration_squared_with(&self, network: &Network, end: End, weights: Weights<'_, T>) -> T {
        let k = end_compliance(network, &self.body, end, self.fixed_end, weights);
        T::from_integer(2).times(&self.internal_energy).times(&k)
    }

    /// The displacement (from the scene's initial positions) of an end of
    /// this body under the body's rigid motion, at `t0`: the body's anchor
    /// less the end's offset of the unstrained configuration.
    fn rigid_end_displacement(&self, network: &Network, end: End) -> T {
        self.anchor
            .minus(&offset_at(network, &self.initial_offset_left, end))
    }
}

/// Per segment, the displacement `w` of the unstrained configuration at
/// its left end relative to the initial positions, up to one constant per
/// body: a uniform initial strain `eps0` stretches a segment by `eps0 L`,
/// and welds keep the displacement continuous (P-011-initial-strain).
fn initial_offsets<T: Number>(network: &Network, body: &Body) -> Vec<Option<T>> {
    let mut w: Vec<Option<T>> = vec![None; network.segment_count()];
    carry_to_left_ends(
        network,
        body.segments[0],
        T::zero(),
        |s| stretch_of(network, s),
        &mut w,
    );
    w
}

/// A quantity of each left end of a body, carried from the left end of
/// `root` (where it is `at_root`) across welds, where every end has the
/// same, and along segments, where the right end's is the left end's plus
/// `stretch` of the segment: written into `left` by segment (the initial
/// offsets, P-011-initial-strain; the displacements at `until`,
/// P-011-stretch).
fn carry_to_left_ends<T: Number>(
    network: &Network,
    root: SegmentId,
    at_root: T,
    stretch: impl Fn(SegmentId) -> T,
    left: &mut [Option<T>],
) {
    left[root.index()] = Some(at_root);
    let mut stack = vec![root];
    while let Some(s) = stack.pop() {
        let at_left = left[s.index()].clone().expect("visited");
        for side in [Side::Left, Side::Right] {
            let node = network.node(network.node_at(End { segment: s, side }));
            if node.kind != NodeKind::Weld {
                continue;
            }
            let here = match side {
                Side::Left => at_left.clone(),
                Side::Right => at_left.plus(&stretch(s)),
            };
            for e in &node.ends {
                if left[e.segment.index()].is_some() {
                    continue;
                }
                left[e.segment.index()] = Some(match e.side {
                    Side::Left => here.clone(),
                    Side::Right => here.minus(&stretch(e.segment)),
                });
                stack.push(e.segment);
            }
        }
    }
}

/// The offset `w` at a segment end.
fn offset_at<T: Number>(network: &Network, offsets: &[Option<T>], end: End) -> T {
    let left = offsets[end.segment.index()]
        .clone()
        .expect("offset of a body segment");
    match end.side {
        Side::Left => left,
        Side::Right => left.plus(&stretch_of(network, end.segment)),
    }
}

/// `eps0 L`, how much a segment's initial strain stretches it: zero
/// without one (most scenes), with no product of the scene's rationals.
fn stretch_of<T: Number>(network: &Network, s: crate::network::SegmentId) -> T {
    let seg = network.segment(s);
    if seg.strain.is_zero() {
        T::zero()
    } else {
        T::from_rational(&(&seg.strain * &seg.length))
    }
}

/// The verdict from the rigid gap `g`, the opening rate `w` and the
/// squared bounds `b2` of the ends' bodies at `t0`: the lower bound
/// `g + w (t - t0) - sum sqrt(b2)` is positive from `t*` on.
fn verdict<T: Number>(t0: &T, g: &T, w: &T, b2: &[T]) -> Verdict<T> {
    if exceeds(g, b2) {
        return if w.is_negative() {
            Verdict::Approaching
        } else {
            Verdict::OpenFrom { from: t0.clone() }
        };
    }
    if w.is_negative() {
        return Verdict::Approaching;
    }
    if w.is_zero() {
        return if g.is_zero() && b2.iter().all(|b| b.is_zero()) {
            Verdict::Resting
        } else {
            Verdict::Stalled
        };
    }
    // Rational `U >= sum B`: the bound is positive after `t0 + (U - g) /
    // w`. At that time rounded up it fails only when it is that time
    // exactly and `U` the sum of the roots exactly; any later time then
    // passes, and the next one on the grid is taken (with `f64`, whose
    // roundings may fail it again, a step twice as long each time). The
    // steps are those of the rounding, relative to the time: none is a
    // fixed length of time (P-011-round).
    let upper = b2.iter().fold(T::zero(), |acc, b| acc.plus(&sqrt_upper(b)));
    let mut from = round_up(&t0.plus(&upper.minus(g).divided_by(w)));
    let mut steps = T::one();
    loop {
        if exceeds(&g.plus(&w.times(&from.minus(t0))), b2) {
            return Verdict::OpenFrom { from };
        }
        let digits = rounding_digits(&from.to_rational());
        let grid = T::from_rational(&BigRational::new(1.into(), ten_to(digits)));
        from = round_up(&from.plus(&grid.times(&steps)));
        steps = steps.times(&T::from_integer(2));
    }
}

/// `10^digits`.
fn ten_to(digits: u32) -> num_bigint::BigInt {
    num_bigint::BigInt::from(10u8).pow(digits)
}

/// The next multiple of `10^-digits` at or above `t`, with `digits` the
/// [`rounding_digits`] of `t`: a later certified time is as valid (the
/// bound only grows) and reads far better than the exact quotient of the
/// root's bound.
fn round_up<T: Number>(t: &T) -> T {
    use num_integer::Integer;
    let r = t.to_rational();
    let digits = rounding_digits(&r);
    // `ceil(t 10^digits)` by one division of integers: the product of
    // rationals would first take the gcd of the long denominator with the
    // scale. In words where the parts fit (`|n| 10^digits` fits `i128`),
    // and `k / 10^digits` then reduced by the backend (a word gcd), not by
    // num-rational.
    let word_scale = 10i64.checked_pow(digits);
    if let (Some(scale), Some(n), Some(d)) = (
        word_scale,
        num_traits::ToPrimitive::to_i64(r.numer()),
        num_traits::ToPrimitive::to_i64(r.denom()),
    ) && let Some(scaled) = i128::from(n).checked_mul(i128::from(scale))
        && let Ok(k) = i64::try_from(Integer::div_ceil(&scaled, &i128::from(d)))
    {
        return T::from_integer(k).divided_by(&T::from_integer(scale));
    }
    let scale = ten_to(digits);
    let k = (r.numer() * &scale).div_ceil(r.denom());
    // A long `t` near a short multiple (the usual case: certified times
    // are of the order of the run's): `k / 10^digits` reduced in words.
    if let (Some(k), Some(scale)) = (num_traits::ToPrimitive::to_i64(&k), word_scale) {
        return T::from_integer(k).divided_by(&T::from_integer(scale));
    }
    T::from_rational(&BigRational::new(k, scale))
}

/// The decimals a certified time `t` is rounded up to: seven significant
/// digits, or six decimals where those are finer (`t >= 1`, and `t <= 0`).
/// Relative below 1, so that the verdict does not depend on the unit of
/// time: a run in seconds of rods of a few micrometres, certified at about
/// `2e-9`, is rounded to `1e-15`, not past its own horizon to `1e-6`.
fn rounding_digits(t: &BigRational) -> u32 {
    use num_integer::Integer;
    if !Number::is_positive(t) || *t >= <BigRational as Number>::one() {
        return 6;
    }
    // `10^-m <= t < 10^-(m-1)` for the smallest `m` with `d <= n 10^m`,
    // that is `ceil(d / n) <= 10^m`: `m` is the number of decimal digits
    // of `ceil(d / n) - 1` (at least 1, as `d > n`).
    let above = t.denom().div_ceil(t.numer()) - 1u8;
    let m = above.to_string().len() as u32;
    6 + m
}

/// Whether `x > sum sqrt(b2)` for one or two non-negative `b2`, exactly:
/// `x > sqrt a` iff `x > 0` and `x^2 > a`; `x > sqrt a + sqrt b` iff
/// `x > 0`, `y = x^2 - a - b > 0` and `y^2 > 4 a b`.
fn exceeds<T: Number>(x: &T, b2: &[T]) -> bool {
    if !x.is_positive() {
        return false;
    }
    // Exact numbers: the enclosures decide unless the two sides are within
    // their widths (the gap and the bounds of a long run have thousands of
    // bits, and their exact squares cost the most of the certificate).
    if T::EXACT
        && let Some(decided) = exceeds_by_enclosures(x, b2)
    {
        return decided;
    }
    exceeds_exactly(x, b2)
}

/// [`exceeds`] decided by `f64` enclosures of `x` and of the roots of
/// `b2` (P-019-enclosure), or `None` where they overlap.
fn exceeds_by_enclosures<T: Number>(x: &T, b2: &[T]) -> Option<bool> {
    let x = Enclosure::of(x)?;
    let roots = b2.iter().try_fold(Enclosure::ZERO, |sum, b| {
        sum.plus(Enclosure::of(b)?.sqrt()?)
    })?;
    if x.lo > roots.hi {
        Some(true)
    } else if x.hi < roots.lo {
        Some(false)
    } else {
        None
    }
}

/// [`exceeds`] in exact arithmetic, for `x > 0`.
fn exceeds_exactly<T: Number>(x: &T, b2: &[T]) -> bool {
    let x2 = x.times(x);
    match b2 {
        [] => true,
        [a] => x2.total_cmp(a) == Ordering::Greater,
        [a, b] => {
            let y = x2.minus(a).minus(b);
            y.is_positive()
                && y.times(&y).total_cmp(&T::from_integer(4).times(a).times(b)) == Ordering::Greater
        }
        _ => unreachable!("constraints have one or two ends"),
    }
}

/// The value of a finite, positive float as a rational in lowest terms:
/// its mantissa over a power of two with the common powers of two shifted
/// out, the value `BigRational::from_float` gives, without its gcd.
fn dyadic(x: f64) -> BigRational {
    use num_bigint::BigInt;
    debug_assert!(x.is_finite() && x > 0.0);
    // `x = m 2^e`.
    let (m, e, _) = num_traits::Float::integer_decode(x);
    let zeros = m.trailing_zeros();
    let (m, e) = (m >> zeros, i32::from(e) + zeros as i32);
    if e >= 0 {
        BigRational::from_integer(BigInt::from(m) << e)
    } else {
        BigRational::new_raw(BigInt::from(m), BigInt::from(1) << -e)
    }
}

/// A rational `r >= sqrt(a)` (`a >= 0`) close to it: one Newton step
/// `(r0 + a / r0) / 2` from a float guess `r0 > 0` is never below the root
/// (the arithmetic–geometric mean inequality).
fn sqrt_upper<T: Number>(a: &T) -> T {
    if a.is_zero() {
        return T::zero();
    }
    let guess = a.to_f64().sqrt();
    let r0 = if guess.is_finite() && guess > 0.0 {
        T::from_rational(&dyadic(guess))
    } else {
        T::one().plus(a)
    };
    r0.plus(&a.divided_by(&r0)).divided_by(&T::from_integer(2))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::number::{BigRational, q};

    proptest::proptest! {
        /// P-011-certificate: the enclosures' decision of `x > sqrt a + sqrt b`
        /// (and of one root), where they make one, is the exact decision,
        /// also at and next to exact ties (`x` the sum of the roots of two
        /// squares, moved by nothing or by a tiny step).
        #[test]
        fn enclosures_decide_exceeds_as_the_exact_test_does(
            r in (1i64..1 << 40, 1i64..1 << 40),
            s in (0i64..1 << 40, 1i64..1 << 40),
            step in -2i64..=2,
            scale in 0u32..80,
        ) {
            let r = BigRational::new(r.0.into(), r.1.into());
            let s = BigRational::new(s.0.into(), s.1.into());
            let tiny = BigRational::new(step.into(), num_bigint::BigInt::from(2).pow(scale));
            let x = &r + &s + tiny;
            let b2 = [&r * &r, &s * &s];
            proptest::prop_assume!(x > q("0"));
            for b2 in [&b2[..], &b2[..1]] {
                if let Some(decided) = exceeds_by_enclosures(&x, b2) {
                    proptest::prop_assert_eq!(decided, exceeds_exactly(&x, b2));
                }
                proptest::prop_assert_eq!(exceeds(&x, b2), exceeds_exactly(&x, b2));
            }
        }
    }

    /// Far from a tie the enclosures decide; at an exact tie they cannot,
    /// and the exact test says "not exceeded".
    #[test]
    fn enclosures_decide_far_from_a_tie_and_not_at_one() {
        let b2 = [q("4"), q("9")];
        assert_eq!(exceeds_by_enclosures(&q("5.001"), &b2), Some(true));
        assert_eq!(exceeds_by_enclosures(&q("4.999"), &b2), Some(false));
        assert_eq!(exceeds_by_enclosures(&q("5"), &b2), None);
        assert!(!exceeds(&q("5"), &b2));
    }

    #[test]
    fn exceeds_compares_sums_of_roots_exactly() {
        // sqrt 2 + sqrt 3 = 3.1462...
        let b2 = [q("2"), q("3")];
        assert!(exceeds(&q("3.147"), &b2));
        assert!(!exceeds(&q("3.146"), &b2));
        // sqrt 4 + sqrt 9 = 5 exactly: not strictly exceeded.
        assert!(!exceeds(&q("5"), &[q("4"), q("9")]));
        assert!(exceeds(&q("5.0000001"), &[q("4"), q("9")]));
        assert!(!exceeds(&q("0"), &[q("0")]));
        assert!(exceeds(&q("1/1000"), &[q("0"), q("0")]));
    }

    /// `closed_after` (searched from the last transition) is the
    /// definition read forwards: the last transition at or before `t` is a
    /// collision. Example 1 to 6, at every transition time, between them
    /// and before the first.
    #[test]
    fn closed_after_reads_the_last_transition_up_to_t() {
        let sol = crate::results::fixtures::example_1("6");
        let mut times: Vec<BigRational> = vec![q("-1"), q("6")];
        for tr in &sol.transitions {
            times.push(tr.time.clone());
            times.push(&tr.time + q("1/1000"));
        }
        for (id, node) in sol.network.nodes() {
            if !node.kind.is_constraint() {
                continue;
            }
            for t in &times {
                let forwards = sol
                    .transitions_of(id)
                    .take_while(|tr| tr.time <= *t)
                    .last()
                    .is_some_and(|tr| tr.kind == TransitionKind::Collision);
                assert_eq!(sol.closed_after(id, t), forwards, "{} at {t}", node.name);
            }
        }
    }

    /// `round_up` is the ceiling on the grid of `10^-6` from 1 on (and at
    /// or below 0), and of seven significant digits below 1
    /// (num-rational's `ceil` of the scaled value, the decade found by
    /// comparing with powers of ten): at, between and below grid points,
    /// at the decades' edges, for negative values, for long denominators
    /// and for long values.
    #[test]
    fn round_up_is_the_ceiling_on_seven_digits_or_the_micro_grid() {
        let long = "1/340282366920938463463374607431768211457";
        for t in [
            "0",
            "1/2",
            "0.500001",
            "0.5000001",
            "1/10",
            "0.0999999999",
            "1/1000000",
            "1/519000000",
            "1",
            "0.99999999",
            "7/3",
            "-7/3",
            "-0.0000005",
            "12",
            long,
            "-1/3",
            "9223372036854775807/3",
            "-9223372036854775807/7",
            "1/9223372036854775807",
            // Long values whose multiple of 10^-6 is past the words, and
            // one near a short multiple.
            "340282366920938463463374607431768211457/3",
            "-340282366920938463463374607431768211457/3",
            "340282366920938463463374607431768211457/340282366920938463463374607431768211459",
        ] {
            let x = q(t);
            let ten = q("10");
            // Below 1: the `k` with `10^(k-1) <= x < 10^k`, seven digits
            // from there.
            let digits = if x > q("0") && x < q("1") {
                let (mut k, mut power) = (0i32, q("1"));
                while x < power {
                    power /= &ten;
                    k -= 1;
                }
                u32::try_from(6 - k).unwrap()
            } else {
                6
            };
            assert_eq!(rounding_digits(&x), digits, "{t}");
            let scale = BigRational::from_integer(num_bigint::BigInt::from(10u8).pow(digits));
            let expected = (&x * &scale).ceil() / &scale;
            assert!(expected >= x, "{t}");
            assert_eq!(round_up::<BigRational>(&x), expected, "{t}");
            let fast = crate::number::SmallRational::from_rational(&x);
            assert_eq!(round_up(&fast).to_rational(), expected, "{t}");
        }
    }

    /// `dyadic` is `from_float`'s value, in lowest terms, for normal and
    /// subnormal floats, integers, powers of two and the extremes.
    #[test]
    fn dyadic_is_the_floats_value() {
        for x in [
            1.0,
            0.5,
            3.0,
            0.1,
            1.0 / 3.0,
            123456789.125,
            2f64.powi(60),
            f64::MAX,
            f64::MIN_POSITIVE,
            f64::MIN_POSITIVE / 3.0,
            5e-324,
        ] {
            let d = dyadic(x);
            assert_eq!(d, BigRational::from_float(x).unwrap(), "{x:e}");
            let reduced = BigRational::new(d.numer().clone(), d.denom().clone());
            assert_eq!(
                (d.numer(), d.denom()),
                (reduced.numer(), reduced.denom()),
                "{x:e}"
            );
        }
    }

    #[test]
    fn sqrt_upper_is_never_below_the_root() {
        for a in ["2", "1/3", "10000000001/7", "4", "1/1000000000000"] {
            let r: BigRational = sqrt_upper(&q(a));
            assert!(&r * &r >= q(a), "{a}");
            // and close: within 1e-12 relative.
            assert!(&r * &r <= q(a) * q("1.000000000001"), "{a}");
        }
    }

    /// g = 1, w = 2, B^2 = 4 (B = 2): g + 2 (t - 0) > 2 from t > 1/2; the
    /// certified time is a rational just above 1/2.
    #[test]
    fn certified_time_is_just_after_the_exact_one() {
        let v: Verdict<BigRational> = verdict(&q("0"), &q("1"), &q("2"), &[q("4")]);
        let Verdict::OpenFrom { from } = v else {
            panic!("{v:?}")
        };
        // The next multiple of 10^-7 above 1/2 (1/2 itself does not pass).
        assert_eq!(from, q("0.5000001"));
        assert_eq!(
            verdict(&q("0"), &q("0"), &q("0"), &[q("0")]),
            Verdict::<BigRational>::Resting
        );
        assert_eq!(
            verdict(&q("0"), &q("1"), &q("0"), &[q("1")]),
            Verdict::<BigRational>::Stalled
        );
        assert_eq!(
            verdict(&q("0"), &q("5"), &q("-1"), &[q("1")]),
            Verdict::<BigRational>::Approaching
        );
        assert_eq!(
            verdict(&q("3"), &q("5"), &q("0"), &[q("1")]),
            Verdict::<BigRational>::OpenFrom { from: q("3") }
        );
    }

    /// With no opening rate, a gap that does not exceed the bounds is
    /// resting only when nothing vibrates at either end: a body touching a
    /// wall with internal energy left (rigid gap 0, B^2 = 1) may knock on
    /// it again, so it is stalled, not resting (P-011-resting).
    #[test]
    fn a_touching_body_that_vibrates_is_stalled_not_resting() {
        let zero = q("0");
        assert_eq!(
            verdict(&zero, &zero, &zero, &[q("1")]),
            Verdict::<BigRational>::Stalled
        );
        assert_eq!(
            verdict(&zero, &zero, &zero, &[q("0"), q("1")]),
            Verdict::<BigRational>::Stalled
        );
        assert_eq!(
            verdict(&zero, &zero, &zero, &[q("0"), q("0")]),
            Verdict::<BigRational>::Resting
        );
    }

    /// The empty sum of roots is 0: any positive gap exceeds it, 0 does not.
    #[test]
    fn a_positive_gap_exceeds_the_empty_sum() {
        assert!(exceeds(&q("1/1000"), &[]));
        assert!(!exceeds(&q("0"), &[]));
    }

    /// Squares beyond the range of `f64` (whose float guess is 0 or
    /// infinite) still get a rational bound above the root, from the guess
    /// `1 + a`: for `a = 10^-400`, `(1 + a + a / (1 + a)) / 2` is just above
    /// 1/2; for `a = 10^400`, just above `a / 2`.
    #[test]
    fn sqrt_upper_holds_beyond_the_range_of_floats() {
        use num_bigint::BigInt;
        let tiny = BigRational::new(1.into(), BigInt::from(10).pow(400));
        let huge = BigRational::from_integer(BigInt::from(10).pow(400));
        for a in [tiny, huge] {
            let r: BigRational = sqrt_upper(&a);
            assert!(&r * &r >= a);
            assert!(r <= &a / q("2") + q("1"));
        }
    }

    /// P-011-stretch: the left ends' displacements carried from one root
    /// segment per free body across welds and along the stretches are
    /// those read off each segment's own lines, on the seed's stepped rod,
    /// on the three welded pieces with unrelated travel times and on the
    /// chain (a long run), whose roots are their bodies' right-hand pieces,
    /// and on two welded pieces thrown against a wall on their left, whose
    /// root is the left-hand one, which starts stretched
    /// (P-011-initial-strain); on both exact backends. The root is the
    /// body's first segment the impulses read.
    #[test]
    fn left_end_displacements_carried_across_welds_are_the_walked_ones() {
        const WALL_ON_THE_LEFT: &str = r#"
            [[segment]]
            name = "a"
            length = "1"
            area = "2"
            velocity = "-1"
            strain = "1/20"
            [[segment]]
            name = "b"
            length = "3/2"
            area = "1"
            velocity = "-1"
            [[node]]
            name = "wall"
            kind = "barrier"
            ends = ["a.left"]
            gap = "1/3"
            [[node]]
            name = "weld"
            kind = "weld"
            ends = ["a.right", "b.left"]
            [[node]]
            name = "tail"
            kind = "free"
            ends = ["b.right"]
        "#;
        fn check<T: Number>(sol: Solution<T>, file: &str) {
            let at = sol.bodies_at(&sol.until);
            let impulses = sol.impulses_at(&sol.until);
            let read = impulses.segments_read();
            let walked = |e: End| impulses.end_displacement(e);
            let left = sol.left_end_displacements(&at, &read, walked);
            for body in at.bodies.iter().filter(|b| !b.fixed) {
                let root = sol.displacement_root(body, &read);
                assert!(body.segments.contains(&root));
                assert!(read.contains(&root) || root == body.segments[0]);
                for &s in &body.segments {
                    let end = End {
                        segment: s,
                        side: Side::Left,
                    };
                    assert_eq!(left[s.index()].as_ref(), Some(&walked(end)), "{file} {s:?}");
                }
            }
        }
        use crate::number::SmallRational;
        use crate::results::fixtures::example_scene;
        for (file, until) in [
            ("seed-example-1.toml", "6"),
            ("welded-unrelated-travel-times.toml", "10"),
            ("chain-of-three-bodies.toml", "12"),
        ] {
            check(example_scene::<BigRational>(file, until), file);
            check(example_scene::<SmallRational>(file, until), file);
        }
        let scene = crate::scene::Scene::from_toml_str(WALL_ON_THE_LEFT, "wall").expect("valid");
        let options = crate::engine::SolveOptions::until(q("7"));
        let sol = scene
            .solve::<SmallRational>(&options)
            .expect("within the budget");
        // Thrown at the wall, and away from it by `until`.
        assert_eq!(sol.transitions.len(), 2);
        check(sol, "wall on the left");
        check(
            scene
                .solve::<BigRational>(&options)
                .expect("within the budget"),
            "wall",
        );
    }

    fn solved(toml: &str, until: &str) -> Solution<BigRational> {
        use crate::engine::SolveOptions;
        crate::scene::Scene::from_toml_str(toml, "test")
            .expect("valid scene")
            .solve::<BigRational>(&SolveOptions::until(q(until)))
            .expect("within the budget")
    }

    /// Striker L = 1 at v = 1 on a bar L = 2 at rest (E = A = c = 1): in
    /// contact from 0 to 4, then the bar rings for ever (its internal energy
    /// is 1/4, `tests/end_of_impact.rs`), the striker at rest.
    const TWO_BARS: &str = r#"
        [[segment]]
        name = "striker"
        length = "1"
        area = "1"
        velocity = "1"
        [[segment]]
        name = "bar"
        length = "2"
        area = "1"
        [[node]]
        name = "tail"
        kind = "free"
        ends = ["striker.left"]
        [[node]]
        name = "contact"
        kind = "contact"
        ends = ["striker.right", "bar.left"]
        [[node]]
        name = "end"
        kind = "free"
        ends = ["bar.right"]
        "#;

    /// Where the certificate is read (P-011-until). Up to 1 the contact is
    /// closed: no certificate. Up to 4, the separation, every emission came
    /// by the last transition: read at `until`. Up to 100: by 4 at most 20
    /// emissions (every travel time is an integer, so every instant up to 4
    /// is one of 0, 1, ..., 4, and each of the four lines emits at most
    /// once an instant), and after 4 at least 48 (the ringing bar holds a
    /// front, and each of its 48 crossings of the bar, tau = 2, ends in an
    /// emission at the end it reaches): read at the last transition. A
    /// dashpot end: no certificate.
    #[test]
    fn the_certificate_is_read_where_the_walk_is_shorter() {
        let at = |until: &str| solved(TWO_BARS, until).certificate_read();
        assert_eq!(at("1"), CertificateRead::None);
        assert_eq!(at("4"), CertificateRead::AtUntil);
        assert_eq!(at("100"), CertificateRead::AtLastTransition);
        let damped = solved(
            r#"
            [[segment]]
            name = "bar"
            length = "1"
            area = "1"
            velocity = "1"
            [[node]]
            name = "left"
            kind = "free"
            ends = ["bar.left"]
            [[node]]
            name = "right"
            kind = "dashpot"
            damping = "3"
            ends = ["bar.right"]
            "#,
            "1",
        );
        assert_eq!(damped.certificate_read(), CertificateRead::None);
    }

    /// A bar (L = E = A = rho = c = 1) fixed at its left end, moving at
    /// v = 1, its right end 2 from a wall; the wall is listed before the
    /// fixed end. At t0 = 0: E = 1/2, a fixed body has V = 0 and E_int =
    /// E; the wall end's compliance is the path to the fixed end, L / (E A)
    /// = 1 (P-011-end-weights), so B^2 = 2 (1/2) 1 = 1 (the end swings
    /// between u = -1 and 1, exactly B). The rigid motion is the fixed
    /// end's: rigid gap 2, opening rate 0; 2 > B: open from 0.
    #[test]
    fn a_fixed_body_is_anchored_at_its_fixed_end_whatever_the_node_order() {
        let sol = solved(
            r#"
            [[segment]]
            name = "bar"
            length = "1"
            area = "1"
            velocity = "1"
            [[node]]
            name = "wall"
            kind = "barrier"
            ends = ["bar.right"]
            gap = "2"
            [[node]]
            name = "root"
            kind = "fixed"
            ends = ["bar.left"]
            "#,
            "1/2",
        );
        let end = sol.end_of_impact();
        let cert = end.certificate.as_ref().expect("every constraint open");
        let wall = &cert.constraints[0];
        assert_eq!(
            (&wall.rigid_gap, &wall.opening_rate, &wall.vibration_squared),
            (&q("2"), &q("0"), &vec![q("1")])
        );
        assert_eq!(wall.verdict, Verdict::OpenFrom { from: q("0") });
        assert_eq!(cert.bodies[0].velocity, q("0"));
        assert_eq!(cert.bodies[0].internal_energy, q("1/2"));
    }

    /// A free bar at rest of two welded halves (L = 1/2 each, E = A = rho =
    /// 1), both stretched by eps0 = 1/10, its right end 1 from a wall
    /// (P-011-initial-strain). The unstrained configuration is `w(x) = eps0
    /// x` from the initial positions (w = 1/20 at the weld, 1/10 at the
    /// right end); the mean of `u + w` at t0 = 0 (u = 0) is eps0 L / 2 =
    /// 1/20, so the right end's rigid displacement is 1/20 - 1/10 = -1/20
    /// and the rigid gap 1 + 1/20 = 21/20, opening at 0. E_int is the
    /// strain energy E A eps0^2 L / 2 = 1/200; the right end of a uniform
    /// rod has K = L / (3 E A) = 1/3 (here (1/2)(1 + 1/2 + 1/4)/3 +
    /// (1/2)(1/4)/3 = 1/3 over the two halves), so B^2 = 1/300.
    #[test]
    fn a_strained_welded_body_relaxes_about_its_mean() {
        let sol = solved(
            r#"
            [[segment]]
            name = "a"
            length = "1/2"
            area = "1"
            strain = "1/10"
            [[segment]]
            name = "b"
            length = "1/2"
            area = "1"
            strain = "1/10"
            [[node]]
            name = "tail"
            kind = "free"
            ends = ["a.left"]
            [[node]]
            name = "weld"
            kind = "weld"
            ends = ["a.right", "b.left"]
            [[node]]
            name = "wall"
            kind = "barrier"
            ends = ["b.right"]
            gap = "1"
            "#,
            "1/10",
        );
        let end = sol.end_of_impact();
        let cert = end.certificate.as_ref().expect("the wall is open");
        let wall = &cert.constraints[0];
        assert_eq!(
            (&wall.rigid_gap, &wall.opening_rate, &wall.vibration_squared),
            (&q("21/20"), &q("0"), &vec![q("1/300")])
        );
        assert_eq!(wall.verdict, Verdict::OpenFrom { from: q("0") });
    }

    /// Exactly half of the emissions by the last transition reads the
    /// certificate at `until`; more after it, at the last transition. Two
    /// welded bars (L = 1, tau = 1, E = A = rho = 1), at rest with strains
    /// 1/10 and 1/5, free ends, no constraint, so nothing ever closes and
    /// the certificate is read at `t0 = 0`. At t = 0 each of the four
    /// lines emits (each free end relieves its strain; the weld, with one
    /// impedance on both sides, passes on the strain step), and at every
    /// later integer time each line's front reaches a node that emits on
    /// every line leaving it: four emissions an instant. Up to 1: 4 of 8
    /// by t0, read at `until`; up to 2: 4 of 12, read at t0.
    #[test]
    fn half_of_the_emissions_by_the_last_transition_reads_at_until() {
        let toml = r#"
            [[segment]]
            name = "a"
            length = "1"
            area = "1"
            strain = "1/10"
            [[segment]]
            name = "b"
            length = "1"
            area = "1"
            strain = "1/5"
            [[node]]
            name = "left"
            kind = "free"
            ends = ["a.left"]
            [[node]]
            name = "weld"
            kind = "weld"
            ends = ["a.right", "b.left"]
            [[node]]
            name = "right"
            kind = "free"
            ends = ["b.right"]
            "#;
        let emissions = |sol: &Solution<BigRational>| -> Vec<usize> {
            sol.lines.iter().map(|l| l.emissions.len()).collect()
        };
        let one = solved(toml, "1");
        assert_eq!(emissions(&one), [2, 2, 2, 2]);
        assert_eq!(one.certificate_read(), CertificateRead::AtUntil);
        let two = solved(toml, "2");
        assert_eq!(emissions(&two), [3, 3, 3, 3]);
        assert_eq!(two.certificate_read(), CertificateRead::AtLastTransition);
    }
}
