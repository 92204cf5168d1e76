//! Bodies — the connected pieces of segments joined by welds — and what
//! each carries: momentum, rigid-body velocity, kinetic and strain energy;
//! and the coefficient of restitution of a constraint between bodies that
//! separated (P-082).
//!
//! Contacts and barriers separate bodies (they can open); a fixed end
//! belongs to its body. The rigid-body velocity of a body is `P / M`, except
//! for a body with a fixed end, whose rigid motion is rest (P-000, "End
//! of impact"; the body's centre of mass moves, but it cannot drift off).

use petgraph::unionfind::UnionFind;

use crate::network::{End, Network, NodeId, NodeKind, SegmentId, Side};
use crate::number::{Accumulator, Number};

use super::account::EnergyMomentum;
use super::{Solution, TransitionKind};

/// A body: segments joined by welds, in scene order.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Body {
    /// Its segments, in scene order.
    pub segments: Vec<SegmentId>,
    /// Whether a segment of it ends at a fixed node.
    pub fixed: bool,
}

impl Body {
    /// `"rod2+rod3"`: its segments' names.
    pub fn name(&self, network: &Network) -> String {
        let names: Vec<&str> = self
            .segments
            .iter()
            .map(|s| network.segment(*s).name.as_str())
            .collect();
        names.join("+")
    }
}

/// The bodies of a network, ordered by their first segment.
pub fn bodies(network: &Network) -> Vec<Body> {
    let mut sets = UnionFind::<usize>::new(network.segment_count());
    for (_, node) in network.nodes() {
        if node.kind == NodeKind::Weld {
            for e in &node.ends[1..] {
                sets.union(node.ends[0].segment.index(), e.segment.index());
            }
        }
    }
    let mut out: Vec<Body> = Vec::new();
    let mut body_of_root = vec![usize::MAX; network.segment_count()];
    for s in network.segment_ids() {
        let root = sets.find(s.index());
        if body_of_root[root] == usize::MAX {
            body_of_root[root] = out.len();
            out.push(Body {
                segments: Vec::new(),
                fixed: false,
            });
        }
        out[body_of_root[root]].segments.push(s);
    }
    for (_, node) in network.nodes() {
        if node.kind == NodeKind::Fixed {
            out[body_of_root[sets.find(node.ends[0].segment.index())]].fixed = true;
        }
    }
    out
}

/// What a body carries at one instant.
#[derive(Debug, Clone, PartialEq)]
pub struct BodyState<T> {
    /// `M = sum rho A L`.
    pub mass: T,
    /// `P = sum rho A ∫ v dx`.
    pub momentum: T,
    /// `P / M`: the velocity of the centre of mass.
    pub velocity: T,
    /// `sum rho A ∫ v^2 / 2 dx`.
    pub kinetic: T,
    /// `sum E A ∫ eps^2 / 2 dx = sum rho A ∫ (phi - f)^2 / 2 dx`.
    pub strain: T,
}

impl<T: Number> BodyState<T> {
    /// Kinetic plus strain energy.
    pub fn energy(&self) -> T {
        self.kinetic.plus(&self.strain)
    }
}

/// Sums over one segment's profile at one instant (`dx` the width of a
/// piece, `v = f + phi`, `d = phi - f = c eps`).
#[derive(Debug, Clone)]
pub(crate) struct ProfileSums<T> {
    pub(crate) segment: SegmentId,
    /// `Σ v dx`.
    pub(crate) v: T,
    /// `Σ v^2 dx`.
    pub(crate) v_squared: T,
    /// `Σ d^2 dx`.
    pub(crate) d_squared: T,
    /// `c ∫_0^L (u(x) - u(0)) dx` (zero unless asked for).
    pub(crate) rise: T,
    /// `Σ d dx = c (u(L) - u(0))`, the segment's stretch times `c` (zero
    /// unless the displacement sums are asked for).
    pub(crate) stretch: T,
}

/// Every body's state at one instant ([`Solution::bodies_at`]), read off
/// one walk of each segment's profile, with the displacement sums of the
/// bodies without a fixed end: the body rows, the energy account at
/// `until` and the end-of-impact certificate all read this one walk
/// (P-011-until).
#[derive(Debug, Clone)]
pub struct BodiesAt<T> {
    /// The instant.
    pub t: T,
    /// The bodies, in the order of [`bodies`].
    pub bodies: Vec<Body>,
    /// Each body's state just after `t`.
    pub states: Vec<BodyState<T>>,
    /// Each body's profile sums.
    pub(crate) sums: Vec<Vec<ProfileSums<T>>>,
    /// Whether the sums hold the displacement sums of the free bodies.
    pub(crate) displacement: bool,
}

impl<T: Number> BodiesAt<T> {
    /// Energy and momentum in all the rods: the bodies' sums. Equal to
    /// [`Solution::energy_momentum_at`], which reads the line windows
    /// instead.
    pub fn energy_momentum(&self) -> EnergyMomentum<T> {
        self.states.iter().fold(
            EnergyMomentum {
                energy: T::zero(),
                momentum: T::zero(),
            },
            |acc, st| EnergyMomentum {
                energy: acc.energy.plus(&st.energy()),
                momentum: acc.momentum.plus(&st.momentum),
            },
        )
    }
}

/// The coefficient of restitution of a constraint whose bodies are apart
/// at `until` after at least one separation.
#[derive(Debug, Clone, PartialEq)]
pub struct Restitution<T> {
    /// The contact or barrier.
    pub node: NodeId,
    /// The first collision.
    pub from: T,
    /// The last separation up to `until` (not proven final unless the run
    /// proves the end of impact).
    pub to: T,
    /// Closing speed of the rigid-body motions at the first collision.
    pub approach: T,
    /// Opening speed of the rigid-body motions at the last separation.
    pub recession: T,
    /// `recession / approach`; `None` when the approach speed is zero.
    pub coefficient: Option<T>,
}

impl<T: Number> Solution<T> {
    /// The state of a body at time `t` (just after `t`), integrated over the
    /// pieces of [`Solution::profile_at`].
    pub fn body_state(&self, body: &Body, t: &T) -> BodyState<T> {
        self.body_state_of(body, &self.body_sums(body, t, false))
    }

    /// One walk of each of a body's segment profiles at `t`: the sums its
    /// state (and, with `displacement`, its mean displacement) is read from.
    /// The segment's constants multiply each sum once, not each piece, and
    /// the sums are the backend's long sums ([`Number::Sum`]: the places of
    /// fronts bring new denominators).
    pub(crate) fn body_sums(&self, body: &Body, t: &T, displacement: bool) -> Vec<ProfileSums<T>> {
        body.segments
            .iter()
            .map(|&s| self.segment_sums(s, t, displacement, false))
            .collect()
    }

    /// One walk of a segment's profile at `t`: the sums of
    /// [`body_sums`](Self::body_sums).
    fn segment_sums(
        &self,
        s: SegmentId,
        t: &T,
        displacement: bool,
        stretch: bool,
    ) -> ProfileSums<T> {
        // Summed by parts over the breakpoints `x_k` of the profile (`x_0 =
        // 0`, `x_n = L`): `Σ g_k (x_{k+1} - x_k) = g_last L - Σ x_k Δg_k`,
        // one product of a (long) place with a (short) jump per breakpoint
        // and quantity, no widths. The displacement sum is `∫_0^L d(y) (L -
        // y) dy = ∫ d dG` with `G(y) = y (L - y/2)`, likewise `d_last G(L) -
        // Σ G(x_k) Δd_k` (P-011-until). With exact numbers it is read from
        // the first two moments, `d_last L²/2 - L Σ x_k Δd_k + Σ x_k² Δd_k
        // / 2`: the places' squares then wait under the places' own
        // denominators, where each `G(x_k)` had one of twice the length;
        // `f64` keeps the `G` form, which has no such cancellation. Each
        // sum is a [`Number::Sum`].
        let moments = displacement && T::EXACT;
        let mut v1 = T::Sum::default();
        let mut v2 = T::Sum::default();
        let mut d2 = T::Sum::default();
        let mut u = T::Sum::default();
        let mut d1 = T::Sum::default();
        let mut x2 = T::Sum::default();
        let length = &self.constants(s).length;
        // `x (now − before)`, or with `square` `x (now² − before²)`: with
        // exact numbers the backend's sum takes it in its cheapest form
        // (a square jump without forming the squares, which of words are
        // each big) and exact zero jumps add nothing.
        let jump = |sum: &mut T::Sum, x: &T, now: &T, before: &T, square: bool| {
            if T::EXACT {
                if now != before {
                    if square {
                        sum.push_product_of_square_difference(x, now, before);
                    } else {
                        sum.push_product_of_difference(x, now, before);
                    }
                }
            } else {
                let delta = if square {
                    now.squared().minus(&before.squared())
                } else {
                    now.minus(before)
                };
                if !delta.is_zero() {
                    sum.push_product(x, &delta);
                }
            }
        };
        let mut last: Option<[T; 2]> = None;
        for p in self.profile_at(s, t) {
            let here = [p.f.plus(&p.phi), p.phi.minus(&p.f)];
            if let Some([v, d]) = &last {
                let x = &p.x_from;
                jump(&mut v1, x, &here[0], v, false);
                jump(&mut v2, x, &here[0], v, true);
                jump(&mut d2, x, &here[1], d, true);
                if moments {
                    if here[1] != *d {
                        x2.push_square_product_of_difference(x, &here[1], d);
                    }
                } else if displacement {
                    let g = x.times(&length.minus(&x.halved()));
                    jump(&mut u, &g, &here[1], d, false);
                }
                if stretch || moments {
                    jump(&mut d1, x, &here[1], d, false);
                }
            }
            last = Some(here);
        }
        let [v, d] = last.expect("a segment's profile has a piece");
        let (v_sq, d_sq) = (v.squared(), d.squared());
        // The sums over the places share them: their totals at once.
        let mut shared = vec![v1, v2, d2];
        if stretch || moments {
            shared.push(d1);
        }
        if moments {
            shared.push(x2);
        }
        let mut totals = T::Sum::totals(&mut shared).into_iter();
        let mut total = || totals.next().expect("a total per sum");
        let (v1, v2, d2) = (total(), total(), total());
        let at_end = |g: &T, total: T| g.times(length).minus(&total);
        // `∫_0^L d dy`, the stretch's sum.
        let first = (stretch || moments).then(|| at_end(&d, total()));
        let rise = if moments {
            // `L ∫ d dy - ∫ y d dy`, `∫ y d dy = (d_last L² - Σ x_k² Δd_k) / 2`.
            let second = d.times(length).times(length).minus(&total()).halved();
            let first = first.as_ref().expect("the first moment with the second");
            length.times(first).minus(&second)
        } else if displacement {
            // `G(L) = L^2 / 2`.
            d.times(&length.halved()).times(length).minus(&u.total())
        } else {
            T::zero()
        };
        let stretch = match first {
            Some(first) if stretch => first,
            _ => T::zero(),
        };
        ProfileSums {
            segment: s,
            v: at_end(&v, v1),
            v_squared: at_end(&v_sq, v2),
            d_squared: at_end(&d_sq, d2),
            rise,
            stretch,
        }
    }

    /// A body's state from its [`body_sums`](Self::body_sums).
    pub(crate) fn body_state_of(&self, body: &Body, sums: &[ProfileSums<T>]) -> BodyState<T> {
        let zero = || T::zero();
        let (mut mass, mut momentum, mut kinetic, mut strain) = (zero(), zero(), zero(), zero());
        for (&s, sum) in body.segments.iter().zip(sums) {
            let k = self.constants(s);
            let rho_a = &k.mass_per_length;
            mass = mass.plus(&rho_a.times(&k.length));
            momentum = momentum.plus(&rho_a.times(&sum.v));
            kinetic = kinetic.plus(&rho_a.times(&sum.v_squared));
            strain = strain.plus(&rho_a.times(&sum.d_squared));
        }
        BodyState {
            velocity: momentum.divided_by(&mass),
            mass,
            momentum,
            kinetic: kinetic.halved(),
            strain: strain.halved(),
        }
    }

    /// Every body's state at `t`, each from one walk of its segments'
    /// profiles (P-011-until).
    pub fn bodies_at(&self, t: &T) -> BodiesAt<T> {
        self.bodies_at_with(t, true)
    }

    /// [`bodies_at`](Self::bodies_at), the displacement sums only when
    /// asked (the certificate reads them).
    pub fn bodies_at_with(&self, t: &T, displacement: bool) -> BodiesAt<T> {
        let bodies = bodies(&self.network);
        let sums: Vec<Vec<ProfileSums<T>>> = bodies
            .iter()
            .map(|b| {
                b.segments
                    .iter()
                    .map(|&s| {
                        // The stretch carries a left end's displacement
                        // across a body of several segments, with exact
                        // numbers (P-011-stretch).
                        let free = displacement && !b.fixed;
                        self.segment_sums(s, t, free, free && T::EXACT && b.segments.len() > 1)
                    })
                    .collect()
            })
            .collect();
        let states = bodies
            .iter()
            .zip(&sums)
            .map(|(b, s)| self.body_state_of(b, s))
            .collect();
        BodiesAt {
            t: t.clone(),
            bodies,
            states,
            sums,
            displacement,
        }
    }

    /// Whether no external force acts on a body over `(t, until]`: each of
    /// its ends is free, welded or held by a contact or barrier that is open
    /// over all of `(t, until]` (open just after `t`, no transition after
    /// it). Its momentum is then the same at `t` and at `until` (P-082-free).
    pub(crate) fn free_after(&self, body: &Body, t: &T) -> bool {
        body.segments.iter().all(|&s| {
            [Side::Left, Side::Right].into_iter().all(|side| {
                let id = self
                    .network
                    .node_at(crate::network::End { segment: s, side });
                match &self.network.node(id).kind {
                    NodeKind::Free | NodeKind::Weld => true,
                    // Open over `(t, until]`: its last transition, if any,
                    // is at or before `t` and is not a collision.
                    kind if kind.is_constraint() => self
                        .transitions
                        .iter()
                        .rev()
                        .find(|tr| tr.node == id)
                        .is_none_or(|tr| {
                            tr.kind != TransitionKind::Collision && tr.time.total_cmp(t).is_le()
                        }),
                    _ => false,
                }
            })
        })
    }

    /// The velocity of a body's rigid motion at `t`: `P / M`, or 0 for a
    /// body with a fixed end.
    pub fn rigid_velocity(&self, body: &Body, t: &T) -> T {
        if body.fixed {
            return T::zero();
        }
        // Momentum from the lines' windows: no state profile needed.
        let (mass, momentum) = body
            .segments
            .iter()
            .fold((T::zero(), T::zero()), |(m, p), &s| {
                let k = self.constants(s);
                (
                    m.plus(&k.mass_per_length.times(&k.length)),
                    p.plus(&self.segment_momentum_at(s, t)),
                )
            });
        momentum.divided_by(&mass)
    }

    /// A body's ends held from outside it: by a contact, a barrier or a
    /// load (a dashpot, an absorbing end, a prescribed force or velocity),
    /// through which power `N v` flows, and, with `fixed`, its fixed ends,
    /// which pass force but no power (they do not move). Free ends carry no
    /// force, welds inside a body pass both on.
    fn held_ends(&self, body: &Body, fixed: bool) -> Vec<End> {
        body.segments
            .iter()
            .flat_map(|&segment| [Side::Left, Side::Right].map(|side| End { segment, side }))
            .filter(|&end| {
                let kind = &self.network.node(self.network.node_at(end)).kind;
                kind.is_constraint() || kind.is_load() || (fixed && *kind == NodeKind::Fixed)
            })
            .collect()
    }

    /// The instants in `(0, until]` where a body's energy may change slope:
    /// where the state changes at one of its ends held by a contact, a
    /// barrier or a load, the ends through which power flows (free ends
    /// carry no force, fixed ends do not move, welds inside a body pass
    /// power on). Between them the energy is linear in time, and the forces
    /// on a body without a fixed end are constant (P-082).
    pub fn body_energy_kinks(&self, body: &Body) -> Vec<T> {
        self.changes_at(&self.held_ends(body, false))
    }

    /// A body's energy and momentum at `0`, at each of its
    /// [kinks](Self::body_energy_kinks) and at `until`: `(t, E, P)`. The
    /// state at `0` is integrated over the profile; from each instant the
    /// state changes at a held end (fixed ends included) to the next, `E`
    /// grows by the power and `P` by the force at those ends times the time
    /// between, both constant there (P-082-carried). Exact, and a few
    /// products per instant and end where a profile at each instant costs
    /// the segments' contents: the energy plot of a long run follows its
    /// kinks. Without `momentum` only the energy is carried (`P` is
    /// `None`), over the kinks alone.
    fn carried_states(&self, body: &Body, momentum: bool) -> Vec<(T, T, Option<T>)> {
        let ends = self.held_ends(body, momentum);
        let steps = self.steps_at(&ends);
        // The kinks are the steps at the ends that pass power: the others
        // (a fixed end's) only carry the momentum on. Without such ends
        // every step is a kink, and none is looked up.
        let all_kinks = !momentum || !body.fixed;
        let mut kinks = if all_kinks {
            Vec::new()
        } else {
            self.body_energy_kinks(body)
        }
        .into_iter()
        .peekable();
        // Each end's section, once.
        let ends: Vec<(End, T)> = ends.iter().map(|&e| (e, self.end_section(e))).collect();
        let start = self.body_state(body, &T::zero());
        let mut out: Vec<(T, T, Option<T>)> = Vec::with_capacity(steps.len());
        let (mut energy, mut p) = (start.energy(), start.momentum);
        out.push((
            steps[0].clone(),
            energy.clone(),
            momentum.then(|| p.clone()),
        ));
        for (k, w) in steps.windows(2).enumerate() {
            let (mut power, mut force) = (T::zero(), T::zero());
            for (end, x) in &ends {
                // The end's state just after `w[0]`, constant up to `w[1]`;
                // the outside pulls a right end by `N`, a left one by `-N`.
                let (f, phi) = self.waves_at(end.segment, x, &w[0]);
                let n = self.constants(end.segment).impedance.times(&phi.minus(&f));
                let n = match end.side {
                    Side::Right => n,
                    Side::Left => n.negated(),
                };
                power = power.plus(&n.times(&f.plus(&phi)));
                if momentum {
                    force = force.plus(&n);
                }
            }
            let dt = w[1].minus(&w[0]);
            energy = energy.plus(&power.times(&dt));
            if momentum {
                p = p.plus(&force.times(&dt));
            }
            // (Past any kink a rounding of `f64` merged into this step.)
            let mut kink = false;
            while kinks
                .next_if(|t| t.coincides(&w[1]) || t.total_cmp(&w[1]).is_lt())
                .is_some()
            {
                kink = true;
            }
            if all_kinks || kink || k + 2 == steps.len() {
                out.push((w[1].clone(), energy.clone(), momentum.then(|| p.clone())));
            }
        }
        out
    }

    /// A body's energy `K + U` at `0`, at each of its
    /// [kinks](Self::body_energy_kinks) and at `until`, linear in between
    /// (P-082-carried).
    pub fn body_energies(&self, body: &Body) -> Vec<(T, T)> {
        self.carried_states(body, false)
            .into_iter()
            .map(|(t, e, _)| (t, e))
            .collect()
    }

    /// The rigid motion of a body over `[0, until]`: at `t = 0`, at each of
    /// its [energy kinks](Self::body_energy_kinks) and at `until`, the time,
    /// the rigid displacement `D(t) = ∫_0^t V ds` and the momentum `P(t)`
    /// (`V = P / M`, or 0 with a fixed end). Between two breakpoints the
    /// forces on a body without a fixed end are constant, so `P` is linear
    /// and `D` quadratic: `D` at the breakpoints is exact (the trapezoid
    /// rule is exact for a linear integrand), and in between `D(t_i + s) =
    /// D_i + (P_i s + (P_{i+1} - P_i) s^2 / (2 Δ)) / M` (P-082). `P` is
    /// carried from `0` by the forces at the body's ends (P-082-carried).
    pub fn rigid_motion(&self, body: &Body) -> Vec<(T, T, T)> {
        let mass = self.body_state(body, &T::zero()).mass;
        let mut out: Vec<(T, T, T)> = Vec::new();
        for (t, _, momentum) in self.carried_states(body, true) {
            let momentum = momentum.expect("carried");
            let d = match out.last() {
                None => T::zero(),
                Some(_) if body.fixed => T::zero(),
                Some((t_prev, d_prev, p_prev)) => {
                    let mean = p_prev.plus(&momentum).halved();
                    d_prev.plus(&mean.times(&t.minus(t_prev)).divided_by(&mass))
                }
            };
            out.push((t, d, momentum));
        }
        out
    }

    /// The coefficient of restitution of every contact and barrier that is
    /// open at `until` after at least one separation, in network order.
    pub fn restitutions(&self) -> Vec<Restitution<T>> {
        self.restitutions_knowing(None)
    }

    /// [`restitutions`](Self::restitutions), with the bodies' states at
    /// `until` when at hand: on exact backends a body on which no external
    /// force acts from a last separation to `until` has there the rigid
    /// velocity it has at `until` (P-082-free), read off those states
    /// instead of its lines' windows at the separation. The same values.
    pub fn restitutions_knowing(&self, at_until: Option<&BodiesAt<T>>) -> Vec<Restitution<T>> {
        let at_until = at_until.filter(|at| T::EXACT && at.t == self.until);
        let all = bodies(&self.network);
        let body_of = |s: SegmentId| {
            all.iter()
                .find(|b| b.segments.contains(&s))
                .expect("every segment is in a body")
        };
        let mut out = Vec::new();
        for (id, node) in self.network.nodes() {
            if !node.kind.is_constraint() {
                continue;
            }
            let last = self.transitions_of(id).last();
            let first = self
                .transitions_of(id)
                .find(|t| t.kind == TransitionKind::Collision);
            let (Some(last), Some(first)) = (last, first) else {
                continue;
            };
            if last.kind != TransitionKind::Separation {
                continue;
            }
            // The rigid velocity of a body at `t`, read at `until` where it
            // is the same (P-082-free).
            let velocity = |body: &Body, t: &T| {
                let lasting = at_until.and_then(|at| {
                    let i = at.bodies.iter().position(|b| b == body)?;
                    (!body.fixed && self.free_after(body, t)).then(|| at.states[i].velocity.clone())
                });
                lasting.unwrap_or_else(|| self.rigid_velocity(body, t))
            };
            // Opening speed of the rigid motions: d(gap)/dt.
            let opening = |t: &T| match (&node.kind, node.ends.as_slice()) {
                (NodeKind::Contact { .. }, [a, b]) => {
                    velocity(body_of(b.segment), t).minus(&velocity(body_of(a.segment), t))
                }
                (_, [e]) => {
                    let v = velocity(body_of(e.segment), t);
                    match e.side {
                        Side::Right => v.negated(),
                        Side::Left => v,
                    }
                }
                _ => unreachable!("constraints have one or two ends"),
            };
            let approach = opening(&first.time).negated();
            let recession = opening(&last.time);
            let coefficient = (!approach.is_zero()).then(|| recession.divided_by(&approach));
            out.push(Restitution {
                node: id,
                from: first.time.clone(),
                to: last.time.clone(),
                approach,
                recession,
                coefficient,
            });
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::number::{BigRational, q};
    use crate::results::fixtures;

    fn example_1() -> Solution<BigRational> {
        fixtures::example_1("6")
    }

    #[test]
    fn the_seed_has_two_bodies_striker_and_stepped_rod() {
        let sol = example_1();
        let b = bodies(&sol.network);
        let names: Vec<String> = b.iter().map(|b| b.name(&sol.network)).collect();
        assert_eq!(names, ["rod1", "rod2+rod3"]);
        assert!(b.iter().all(|b| !b.fixed));
    }

    /// Body energies add up to the account's energy at every transition
    /// time and momenta to the account's momentum, body by body and from
    /// one walk of all of them ([`BodiesAt`]); at t = 0 the striker
    /// (M = 9/5, v = 1) has P = 9/5 and kinetic energy 9/10, no strain.
    #[test]
    fn body_states_add_up_to_the_account() {
        let sol = example_1();
        let b = bodies(&sol.network);
        let s0 = sol.body_state(&b[0], &q("0"));
        assert_eq!(
            (s0.mass.clone(), s0.momentum.clone(), s0.velocity.clone()),
            (q("9/5"), q("9/5"), q("1"))
        );
        assert_eq!((s0.kinetic.clone(), s0.strain.clone()), (q("9/10"), q("0")));
        let times: Vec<BigRational> = sol.transitions.iter().map(|t| t.time.clone()).collect();
        for t in times.iter().chain([q("1/7"), q("6")].iter()) {
            let em = sol.energy_momentum_at(t);
            let (mut e, mut p) = (q("0"), q("0"));
            for body in &b {
                let st = sol.body_state(body, t);
                e += st.energy();
                p += st.momentum;
            }
            // One walk of every body at `t` gives the same sums.
            let at = sol.bodies_at(t);
            assert_eq!(at.energy_momentum(), em, "t = {t}");
            assert_eq!((e, p), (em.energy, em.momentum), "t = {t}");
        }
    }

    /// Between two kinks a body's energy is linear in time, and so is its
    /// momentum: their values at the midpoint are the means of the values
    /// at the ends.
    fn energy_and_momentum_are_linear_between_kinks(sol: &Solution<BigRational>) -> usize {
        let mut pieces = 0;
        for body in bodies(&sol.network) {
            let mut t = vec![q("0")];
            t.extend(sol.body_energy_kinks(&body));
            t.push(sol.until.clone());
            for w in t.windows(2) {
                let mid = (&w[0] + &w[1]) / q("2");
                let e = |t: &BigRational| sol.body_state(&body, t).energy();
                assert_eq!(e(&mid) * q("2"), e(&w[0]) + e(&w[1]), "{w:?}");
                let p = |t: &BigRational| sol.body_state(&body, t).momentum;
                assert_eq!(p(&mid) * q("2"), p(&w[0]) + p(&w[1]), "{w:?}");
                pieces += 1;
            }
        }
        pieces
    }

    #[test]
    fn body_energy_is_linear_between_kinks() {
        energy_and_momentum_are_linear_between_kinks(&example_1());
    }

    /// P-082-carried: the energies carried from `0` by the power at the
    /// ends, and the momenta by the forces, are those integrated over the
    /// profiles at every breakpoint, exactly, on both exact backends (and
    /// the rigid motions' momenta with them), for bodies held by contacts,
    /// barriers, loads and fixed ends.
    #[test]
    fn carried_energies_and_momenta_are_the_profiles() {
        fn check<T: Number>(file: &str, until: &str) -> usize {
            let sol = fixtures::example_scene::<T>(file, until);
            let mut checked = 0;
            for body in bodies(&sol.network) {
                let carried = sol.carried_states(&body, true);
                let energies = sol.body_energies(&body);
                let motion = sol.rigid_motion(&body);
                assert_eq!(carried.len(), energies.len());
                assert_eq!(carried.len(), motion.len());
                for (((t, e, p), (te, ee)), (tm, _, pm)) in
                    carried.iter().zip(&energies).zip(&motion)
                {
                    let st = sol.body_state(&body, t);
                    assert_eq!((t, e), (te, ee));
                    assert_eq!(e, &st.energy(), "energy of {body:?} at {}", t.exact_text());
                    assert_eq!(
                        p.as_ref(),
                        Some(&st.momentum),
                        "momentum at {}",
                        t.exact_text()
                    );
                    assert_eq!((tm, pm), (t, &st.momentum));
                    checked += 1;
                }
            }
            checked
        }
        let scenes = [
            ("seed-example-1.toml", "6"),
            ("chain-of-three-bodies.toml", "6"),
            ("pile-hammer-blow.toml", "12"),
            ("hopkinson-bar.toml", "1/2"),
            ("welded-unrelated-travel-times.toml", "4"),
        ];
        for (file, until) in scenes {
            let n = check::<BigRational>(file, until);
            assert_eq!(n, check::<crate::number::SmallRational>(file, until));
            assert!(n > 10, "{n} instants");
        }
    }

    /// The chain's anvil has a contact at its left end and a fixed right
    /// end: its kinks are the changes at the contact alone (a fixed end
    /// passes no power), though its fixed end changes too.
    #[test]
    fn a_fixed_end_brings_no_energy_kinks() {
        let sol = fixtures::example_scene::<BigRational>("chain-of-three-bodies.toml", "6");
        let anvil = sol.network.find_segment("anvil").unwrap();
        let body = bodies(&sol.network)
            .into_iter()
            .find(|b| b.segments == [anvil])
            .unwrap();
        assert!(body.fixed);
        let at_contact = sol.section_changes(anvil, &q("0"));
        assert_eq!(sol.body_energy_kinks(&body), at_contact);
        let at_fixed = sol.section_changes(anvil, &sol.constants(anvil).length);
        assert!(at_fixed.iter().any(|t| !at_contact.contains(t)));
    }

    /// A pile driven at its head (a prescribed velocity) into soil (a
    /// dashpot at its toe): power flows through both loads, so the changes
    /// at them are kinks too. Before, the pile had none, and its energy
    /// was drawn as one straight line from 0 to `until`.
    #[test]
    fn the_energy_of_a_body_held_by_loads_kinks_where_they_change() {
        let sol = fixtures::example_scene::<BigRational>("pile-hammer-blow.toml", "12");
        let pieces = energy_and_momentum_are_linear_between_kinks(&sol);
        assert!(pieces > 5, "{pieces} pieces");
    }

    /// After its last separation at 14/5 the striker flies free with V =
    /// -11/16 (its momentum from the impulse account: (9/5 - J(14/5)) /
    /// (9/5), checked in the test below): D(6) - D(14/5) = -11/16 * 16/5 =
    /// -11/5. And the momentum is linear between breakpoints.
    #[test]
    fn rigid_motion_of_the_free_striker() {
        let sol = example_1();
        let b = bodies(&sol.network);
        let m = sol.rigid_motion(&b[0]);
        let at = |t: &str| m.iter().find(|(s, _, _)| *s == q(t)).unwrap().clone();
        assert_eq!(at("6").1.clone() - at("14/5").1.clone(), q("-11/5"));
        assert_eq!(m[0], (q("0"), q("0"), q("9/5")));
        for w in m.windows(2) {
            let mid = (&w[0].0 + &w[1].0) / q("2");
            let p = sol.body_state(&b[0], &mid).momentum;
            assert_eq!(p * q("2"), &w[0].2 + &w[1].2);
        }
    }

    /// Example 1. The contact: first collision at 0 with the striker at
    /// v = 1 and the stepped rod at rest (approach 1 by hand); last
    /// separation at 14/5. The barrier: first collision 4/5, last
    /// separation 17/4, the body on the wall's left (approach V, recession
    /// -V). The rigid velocities are checked against momenta from the
    /// impulse account instead of the profiles: the striker (M = 9/5) has
    /// 9/5 - J(t), J the impulse the contact transmitted; the stepped rod
    /// (M = 3 * 2/5 + 2/5 = 8/5) has J(t) plus the barrier's impulse.
    #[test]
    fn restitution_of_the_seed_contact_and_barrier() {
        let sol = example_1();
        let r = sol.restitutions();
        let names: Vec<&str> = r
            .iter()
            .map(|r| sol.network.node(r.node).name.as_str())
            .collect();
        assert_eq!(names, ["contact", "barrier"]);
        let contact = sol.network.find_node("contact").unwrap();
        let barrier = sol.network.find_node("barrier").unwrap();
        let v1 = |t: &str| (q("9/5") - sol.transmitted_impulse(contact, &q(t))) / q("9/5");
        let v2 = |t: &str| {
            (sol.transmitted_impulse(contact, &q(t)) + sol.node_impulse(barrier, &q(t))) / q("8/5")
        };
        assert_eq!((r[0].from.clone(), r[0].to.clone()), (q("0"), q("14/5")));
        assert_eq!(r[0].approach, q("1"));
        assert_eq!(r[0].recession, v2("14/5") - v1("14/5"));
        assert_eq!(r[0].coefficient, Some(r[0].recession.clone()));
        assert_eq!((r[1].from.clone(), r[1].to.clone()), (q("4/5"), q("17/4")));
        assert_eq!(r[1].approach, v2("4/5"));
        assert_eq!(r[1].recession, -v2("17/4"));
        assert_eq!(
            r[1].coefficient,
            Some(r[1].recession.clone() / r[1].approach.clone())
        );
    }

    /// The coefficient is not bounded by 1 where another constraint acts
    /// on a body during the collision (as the README says): three equal
    /// free bars (L = A = E = c = 1) in a row, both contacts touching, the
    /// first at v = 1. The second contact closes at t = 1, when the middle
    /// bar's rigid velocity is 1/2 (it has half the momentum), and opens at
    /// t = 3 with the last bar at 1 and the middle one at rest: e = 2, and
    /// the energy at t = 4 is the initial 1/2.
    #[test]
    fn a_restitution_above_one_without_loss_in_a_row_of_bars() {
        use crate::engine::{SolveOptions, solve};
        use crate::scene::Scene;
        let text = (1..=3).fold(String::from("until = \"4\"\n"), |text, k| {
            let v = if k == 1 { "velocity = \"1\"\n" } else { "" };
            text + &format!("[[segment]]\nname = \"r{k}\"\nlength = \"1\"\narea = \"1\"\n{v}")
        }) + "[[node]]\nname = \"e1\"\nkind = \"free\"\nends = [\"r1.left\"]\n\
               [[node]]\nname = \"c12\"\nkind = \"contact\"\nends = [\"r1.right\", \"r2.left\"]\n\
               [[node]]\nname = \"c23\"\nkind = \"contact\"\nends = [\"r2.right\", \"r3.left\"]\n\
               [[node]]\nname = \"e3\"\nkind = \"free\"\nends = [\"r3.right\"]\n";
        let scene = Scene::from_toml_str(&text, "row").unwrap();
        let sol: Solution<BigRational> =
            solve(&scene.network, "row", &SolveOptions::until(q("4"))).unwrap();
        let r = sol.restitutions();
        assert_eq!(r.len(), 1, "{r:?}");
        assert_eq!(sol.network.node(r[0].node).name, "c23");
        assert_eq!((r[0].from.clone(), r[0].to.clone()), (q("1"), q("3")));
        assert_eq!(
            (r[0].approach.clone(), r[0].recession.clone()),
            (q("1/2"), q("1"))
        );
        assert_eq!(r[0].coefficient, Some(q("2")));
        assert_eq!(sol.energy_momentum_at(&q("4")).energy, q("1/2"));
    }

    /// P-082-free on Example 1: after the contact's last separation (14/5)
    /// the striker is free to `until` (its other end is free) but the
    /// stepped rod is not (the barrier holds it until 17/4); after 17/4 it
    /// is. The restitutions read with the states at `until` are those read
    /// off the lines' windows, on both exact backends and at horizons
    /// before and after the last transitions (where the shortcut applies to
    /// fewer bodies).
    #[test]
    fn a_body_free_after_its_last_separation_has_its_velocity_at_until() {
        let sol = example_1();
        let all = bodies(&sol.network);
        let (striker, stepped) = (&all[0], &all[1]);
        assert_eq!(striker.name(&sol.network), "rod1");
        assert!(sol.free_after(striker, &q("14/5")));
        assert!(!sol.free_after(stepped, &q("14/5")));
        assert!(sol.free_after(stepped, &q("17/4")));
        assert!(!sol.free_after(striker, &q("1")), "the contact is closed");
        // The same restitutions either way, on each backend (`f64` keeps its
        // own rounding: the windows at the separation).
        fn same_either_way<T: Number>(network: &Network, until: &str) {
            let sol: Solution<T> = crate::engine::solve(
                network,
                "seed",
                &crate::engine::SolveOptions::until(q(until)),
            )
            .unwrap();
            let at = sol.bodies_at(&sol.until);
            let read = sol.restitutions_knowing(Some(&at));
            assert_eq!(read, sol.restitutions(), "{} until {until}", T::NAME);
        }
        for until in ["3", "17/4", "5", "6"] {
            same_either_way::<BigRational>(&sol.network, until);
            same_either_way::<crate::number::SmallRational>(&sol.network, until);
            same_either_way::<f64>(&sol.network, until);
        }
        // A body held by a dashpot is never free, open constraints or not.
        let text = "[[segment]]\nname = \"bar\"\nlength = \"1\"\narea = \"1\"\nvelocity = \"1\"\n\
            [[node]]\nname = \"left\"\nkind = \"dashpot\"\ndamping = \"3\"\nends = [\"bar.left\"]\n\
            [[node]]\nname = \"wall\"\nkind = \"barrier\"\ngap = \"1\"\nends = [\"bar.right\"]\n";
        let scene = crate::scene::Scene::from_toml_str(text, "damped").unwrap();
        let damped: Solution<BigRational> = crate::engine::solve(
            &scene.network,
            "damped",
            &crate::engine::SolveOptions::until(q("1/2")),
        )
        .unwrap();
        let body = &bodies(&damped.network)[0];
        assert!(!damped.free_after(body, &q("1/4")));
    }

    /// A bar (L = c = Z = 1, so M = 1) moving at v = 1 into a fixed right
    /// end, its left end free. By hand: f = phi = 1/2 at t = 0; the fixed
    /// end emits phi = -f = -1/2 from t = 0, which brings the bar to rest
    /// behind the front (x > 1 - t), so P(1/2) = 1/2. No contact or barrier:
    /// no kinks, the breakpoints are 0 and the horizon. A body with a fixed
    /// end has no rigid motion (D = 0 at every breakpoint), though its
    /// momentum is not zero (read off P/M it would give D(1/2) = (1 + 1/2)
    /// / 2 * 1/2 = 3/8).
    #[test]
    fn rigid_motion_of_a_fixed_body_is_rest_up_to_the_horizon() {
        use crate::engine::{SolveOptions, solve};
        let network = fixtures::bar("1", "free", "fixed");
        let sol = solve::<BigRational>(&network, "fixed", &SolveOptions::until(q("1/2"))).unwrap();
        let b = bodies(&sol.network);
        assert!(b[0].fixed);
        assert_eq!(
            sol.rigid_motion(&b[0]),
            [(q("0"), q("0"), q("1")), (q("1/2"), q("0"), q("1/2"))]
        );
    }

    /// The rigid motion's breakpoints run from 0 to the horizon, in
    /// increasing time, each once, whether or not a kink falls on the
    /// horizon.
    #[test]
    fn rigid_motion_ends_once_at_the_horizon() {
        for until in ["6", "5", "17/4", "1/7"] {
            let sol = fixtures::example_1(until);
            for body in bodies(&sol.network) {
                let m = sol.rigid_motion(&body);
                assert_eq!(m.first().unwrap().0, q("0"), "until {until}");
                assert_eq!(m.last().unwrap().0, q(until), "until {until}");
                assert!(m.windows(2).all(|w| w[0].0 < w[1].0), "until {until}");
            }
        }
    }

    /// A segment's profile sums against the fields themselves, at instants
    /// with fronts inside the segments: `Σ v dx`, `Σ v² dx` and `Σ d² dx`
    /// piece by piece, and the displacement sum `c ∫_0^L (u(x) - u(0)) dx`
    /// from `state_at`'s displacement at the pieces' ends (`u` is linear on
    /// a piece, so the trapezoid rule is exact there; P-011-until), and the
    /// stretch `c (u(L) - u(0))` (P-011-stretch).
    #[test]
    fn profile_sums_are_the_integrals_of_the_fields() {
        let sol = example_1();
        for t in ["0", "1/7", "37/20", "3", "6"] {
            let t = q(t);
            for s in sol.network.segment_ids() {
                let sums = sol.segment_sums(s, &t, true, true);
                let (mut v, mut v2, mut d2, mut u) = (q("0"), q("0"), q("0"), q("0"));
                let u0 = sol.state_at(s, &q("0"), &t).displacement;
                for p in sol.profile_at(s, &t) {
                    let dx = &p.x_to - &p.x_from;
                    let (vel, diff) = (&p.f + &p.phi, &p.phi - &p.f);
                    v += &vel * &dx;
                    v2 += &vel * &vel * &dx;
                    d2 += &diff * &diff * &dx;
                    let a = sol.state_at(s, &p.x_from, &t).displacement - &u0;
                    let b = sol.state_at(s, &p.x_to, &t).displacement - &u0;
                    u += (a + b) / q("2") * &dx;
                }
                let c = &sol.constants(s).wave_speed;
                // The stretch: `c (u(L) - u(0))` (P-011-stretch).
                let length = &sol.constants(s).length;
                let stretch = c * (sol.state_at(s, length, &t).displacement - &u0);
                assert_eq!(
                    (
                        sums.v,
                        sums.v_squared,
                        sums.d_squared,
                        sums.rise,
                        sums.stretch
                    ),
                    (v, v2, d2, c * u.clone(), stretch.clone()),
                    "t = {t}"
                );
                // Each of the two asked for alone: the other is zero.
                let rise_only = sol.segment_sums(s, &t, true, false);
                assert_eq!((rise_only.rise, rise_only.stretch), (c * u, q("0")));
                let stretch_only = sol.segment_sums(s, &t, false, true);
                assert_eq!((stretch_only.rise, stretch_only.stretch), (q("0"), stretch));
            }
        }
    }

    /// The `f64` backend's profile sums (its own rounded path) are the
    /// exact ones to within rounding, on the seed's Example 1 at the same
    /// instants (an approximate backend: a relative tolerance).
    #[test]
    fn f64_profile_sums_are_the_exact_ones_rounded() {
        let exact = example_1();
        let float = crate::engine::solve::<f64>(
            &exact.network,
            "seed",
            &crate::engine::SolveOptions::until(q("6")),
        )
        .unwrap();
        let close = |a: f64, b: &BigRational| {
            let b = Number::to_f64(b);
            (a - b).abs() <= 1e-9 * (1.0 + b.abs())
        };
        for t in ["1/7", "37/20", "3", "6"] {
            for s in exact.network.segment_ids() {
                let want = exact.segment_sums(s, &q(t), true, false);
                let got = float.segment_sums(s, &Number::to_f64(&q(t)), true, false);
                for (g, w) in [
                    (got.v, &want.v),
                    (got.v_squared, &want.v_squared),
                    (got.d_squared, &want.d_squared),
                    (got.rise, &want.rise),
                ] {
                    assert!(close(g, w), "t = {t}: {g} against {}", Number::to_f64(w));
                }
            }
        }
    }
}
