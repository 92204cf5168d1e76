//! Energy, momentum and impulse accounts, each computed straight from the
//! line histories, so that the balances are real checks of the node rules
//! (P-002 energy, P-006 momentum).

use std::sync::OnceLock;

use crate::network::{End, Node, NodeId, NodeKind, SegmentId, Side};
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
    /// At `t = 0`.
    pub initial: EnergyMomentum<T>,
    /// At the horizon `until`.
    pub at_until: EnergyMomentum<T>,
    /// Momentum given to the rods over `[0, until]` by the ends that hold
    /// them against the outside (fixed ends, barriers, dashpots, prescribed
    /// histories); `at_until.momentum = initial.momentum + external_impulse`.
    pub external_impulse: T,
    /// Work done on the rods by prescribed forces and velocities over
    /// `[0, until]` (P-016).
    pub work: T,
    /// Energy dissipated in dashpot and absorbing ends over `[0, until]`
    /// (P-014); `at_until.energy = initial.energy + work − dissipated`.
    pub dissipated: T,
}

/// What crossed the loaded ends (P-014, P-016) over `[0, t]`.
#[derive(Debug, Clone, PartialEq)]
pub struct Exchange<T> {
    /// Work of prescribed forces and velocities on the rods.
    pub work: T,
    /// Energy taken out by dashpots.
    pub dissipated: T,
}

impl<T: Number> Solution<T> {
    /// Energy and momentum in the rods at time `t`, from the contents of the
    /// delay lines: the right-going line holds the emissions of
    /// `[t - tau, t]`, spread over the segment at speed `c`.
    pub fn energy_momentum_at(&self, t: &T) -> EnergyMomentum<T> {
        self.network.segment_ids().fold(
            EnergyMomentum {
                energy: T::zero(),
                momentum: T::zero(),
            },
            |acc, s| {
                let here = self.segment_energy_momentum_at(s, t);
                EnergyMomentum {
                    energy: acc.energy.plus(&here.energy),
                    momentum: acc.momentum.plus(&here.momentum),
                }
            },
        )
    }

    /// The momentum alone of [`segment_energy_momentum_at`](Self::segment_energy_momentum_at):
    /// one sum per line window, no squares.
    pub fn segment_momentum_at(&self, s: SegmentId, t: &T) -> T {
        let k = self.constants(s);
        let from = t.minus(&k.tau);
        let lin = [self.f_line(s), self.phi_line(s)]
            .iter()
            .fold(T::zero(), |acc, line| {
                acc.plus(&line.integrate(&from, t, |v| v.clone()))
            });
        k.mass_per_length.times(&k.wave_speed).times(&lin)
    }

    /// Energy and momentum in one segment at time `t`, from the window
    /// `[t - tau, t]` of its two lines.
    pub fn segment_energy_momentum_at(&self, s: SegmentId, t: &T) -> EnergyMomentum<T> {
        let k = self.constants(s);
        let from = t.minus(&k.tau);
        let sq = [self.f_line(s), self.phi_line(s)]
            .iter()
            .fold(T::zero(), |acc, line| {
                acc.plus(&line.integrate(&from, t, |v| v.squared()))
            });
        EnergyMomentum {
            energy: k.mass_per_length.times(&k.wave_speed).times(&sq),
            momentum: self.segment_momentum_at(s, t),
        }
    }

    /// `∫_0^t N ds` at a segment end (tension > 0). At a right end `N = Z
    /// (phi(s) - f(s - tau))`, at a left end `N = Z (phi(s - tau) - f(s))`.
    pub fn end_impulse(&self, end: End, t: &T) -> T {
        let s = end.segment;
        let f = LineIntegrals::of(self, self.f_line(s), s, t);
        let phi = LineIntegrals::of(self, self.phi_line(s), s, t);
        end_impulse(self, &f, &phi, end)
    }

    /// Momentum a node gives the rods over `[0, t]`: `+∫N` through a right
    /// end, `−∫N` through a left end, summed over its ends.
    pub fn node_impulse(&self, node: NodeId, t: &T) -> T {
        self.impulses_at(t).node(node)
    }

    /// The compressive impulse a constraint transmitted over `[0, t]`
    /// (`∫ -N ds >= 0`, the force at its first end).
    pub fn transmitted_impulse(&self, node: NodeId, t: &T) -> T {
        self.end_impulse(self.network.node(node).ends[0], t)
            .negated()
    }

    /// Work of the prescribed loads and energy dissipated in the dashpots
    /// over `[0, t]`, each integrated exactly over the constant pieces of
    /// the end's velocity and force, read off the line histories: `C v²` at
    /// a dashpot, force × velocity at a prescribed end, the prescribed
    /// value taken from the scene (P-014, P-016). Zero, with no work at
    /// all, for a network without such ends.
    pub fn exchange_at(&self, t: &T) -> Exchange<T> {
        let mut work = T::zero();
        let mut dissipated = T::zero();
        for (_, node) in self.network.nodes().filter(|(_, n)| n.kind.is_load()) {
            let end = node.ends[0];
            let z = &self.constants(end.segment).impedance;
            // The force the end exerts on its rod in +x: +N at a right
            // end, −N at a left end (P-001).
            let on_rod = |n: T| match end.side {
                Side::Right => n,
                Side::Left => n.negated(),
            };
            let history = node.kind.history().unwrap_or_default();
            let steps: Vec<(T, T)> = history
                .iter()
                .map(|s| (T::from_rational(&s.time), T::from_rational(&s.value)))
                .collect();
            let prescribed = |s: &T| {
                let k = steps.partition_point(|(at, _)| at.total_cmp(s).is_le());
                if k == 0 {
                    T::zero()
                } else {
                    steps[k - 1].1.clone()
                }
            };
            let step_times: Vec<&T> = steps.iter().map(|(at, _)| at).collect();
            self.for_each_end_piece(end, t, &step_times, |from, to, w, o| {
                let dt = to.minus(from);
                let v = w.plus(o);
                match &node.kind {
                    NodeKind::Dashpot { damping } => {
                        let c = T::from_rational(damping);
                        dissipated = dissipated.plus(&c.times(&v).times(&v).times(&dt));
                    }
                    NodeKind::Absorbing => {
                        dissipated = dissipated.plus(&z.times(&v).times(&v).times(&dt));
                    }
                    NodeKind::Force { .. } => {
                        let f = on_rod(prescribed(from));
                        work = work.plus(&f.times(&v).times(&dt));
                    }
                    NodeKind::Velocity { .. } => {
                        // N = Z (o − w) at a right end, Z (w − o) at a left
                        // end, so the force on the rod is Z (o − w) at both.
                        let f = z.times(&o.minus(w));
                        work = work.plus(&f.times(&prescribed(from)).times(&dt));
                    }
                    _ => unreachable!("only loaded ends"),
                }
            });
        }
        Exchange { work, dissipated }
    }

    /// Calls `visit(from, to, w, o)` for each piece of `[0, t]` over which
    /// the wave arriving at `end` (`w`), the wave leaving it (`o`) and a
    /// prescribed history (its step times `extra`) are all constant.
    fn for_each_end_piece(
        &self,
        end: End,
        t: &T,
        extra: &[&T],
        mut visit: impl FnMut(&T, &T, &T, &T),
    ) {
        let s = end.segment;
        let tau = &self.constants(s).tau;
        let (incoming, outgoing) = match end.side {
            Side::Right => (self.f_line(s), self.phi_line(s)),
            Side::Left => (self.phi_line(s), self.f_line(s)),
        };
        let zero = T::zero();
        let inside = |x: &T| x.is_positive() && x.total_cmp(t).is_lt();
        let mut cuts: Vec<T> = outgoing
            .emissions
            .iter()
            .map(|(at, _)| at.clone())
            .chain(incoming.emissions.iter().map(|(at, _)| at.plus(tau)))
            .chain(extra.iter().map(|&at| at.clone()))
            .filter(|x| inside(x))
            .collect();
        cuts.push(zero.clone());
        cuts.push(t.clone());
        cuts.sort_by(|a, b| a.total_cmp(b));
        cuts.dedup_by(|a, b| a.total_cmp(b).is_eq());
        for pair in cuts.windows(2) {
            let (from, to) = (&pair[0], &pair[1]);
            let w = incoming.at(&from.minus(tau));
            let o = outgoing.at(from);
            visit(from, to, w, o);
        }
    }

    /// Momentum given over `[0, t]` by fixed ends, barriers, dashpots and
    /// prescribed histories.
    pub fn external_impulse(&self, t: &T) -> T {
        self.impulses_at(t).external()
    }

    /// The impulses over `[0, t]`: each segment's two line histories are
    /// walked once, when an impulse first needs them.
    pub fn impulses_at(&self, t: &T) -> Impulses<'_, T> {
        Impulses {
            solution: self,
            t: t.clone(),
            segments: (0..self.network.segment_count())
                .map(|_| [OnceLock::new(), OnceLock::new()])
                .collect(),
        }
    }

    /// The gap of a constraint at time `t`, from the displacements of its
    /// ends (independent of the engine's own gap bookkeeping).
    pub fn gap_at(&self, node: NodeId, t: &T) -> Option<T> {
        let n = self.network.node(node);
        let g0 = T::from_rational(n.kind.gap()?);
        Some(gap_of(n, &g0, |e| self.end_state(*e, t).displacement))
    }

    /// A constraint's gap at `0`, at each instant in `(0, until]` where the
    /// state changes at one of its ends, and at `until`: `(t, gap)`, linear
    /// in between (its ends' velocities are constant there). Carried from
    /// the scene's gap by the opening rate at its ends (the gap of the
    /// velocities) times the time between (P-082-carried): a few products
    /// per instant, where [`gap_at`](Self::gap_at) integrates the ends'
    /// whole histories at each. `None` for a node without a gap.
    pub fn gap_history(&self, node: NodeId) -> Option<Vec<(T, T)>> {
        let n = self.network.node(node);
        let g0 = T::from_rational(n.kind.gap()?);
        let steps = self.steps_at(&n.ends);
        let mut out = vec![(steps[0].clone(), g0)];
        for w in steps.windows(2) {
            let rate = gap_of(n, &T::zero(), |e| {
                let (f, phi) = self.waves_at(e.segment, &self.end_section(*e), &w[0]);
                f.plus(&phi)
            });
            let (_, gap) = out.last().expect("the gap at 0");
            let next = gap.plus(&rate.times(&w[1].minus(&w[0])));
            out.push((w[1].clone(), next));
        }
        Some(out)
    }

    /// The energy and momentum account over `[0, until]`.
    pub fn account(&self) -> Account<T> {
        self.account_with(&self.impulses_at(&self.until))
    }

    /// [`account`](Self::account), with the impulses over `[0, until]`
    /// already walked.
    pub fn account_with(&self, impulses: &Impulses<'_, T>) -> Account<T> {
        self.account_from(impulses.external(), self.energy_momentum_at(&self.until))
    }

    /// [`account_with`](Self::account_with), with the external impulse
    /// ([`Impulses::external`]) and the energy and momentum at `until`
    /// already read (off the bodies' profiles, say:
    /// [`BodiesAt::energy_momentum`](super::BodiesAt::energy_momentum)).
    pub fn account_from(&self, external_impulse: T, at_until: EnergyMomentum<T>) -> Account<T> {
        let exchange = self.exchange_at(&self.until);
        Account {
            initial: self.energy_momentum_at(&T::zero()),
            at_until,
            external_impulse,
            work: exchange.work,
            dissipated: exchange.dissipated,
        }
    }
}

/// The gap of a constraint whose ends moved by `u(end)` from where the gap
/// was `g0`: a contact's grows with its second end's displacement and
/// shrinks with its first's, a barrier's grows as its end moves away from
/// the wall. Linear in `u`, so with `g0 = 0` and velocities for `u` it is
/// the gap's rate of opening.
pub(crate) fn gap_of<T: Number>(node: &Node, g0: &T, u: impl Fn(&End) -> T) -> T {
    match (&node.kind, node.ends.as_slice()) {
        (NodeKind::Contact { .. }, [right_end, left_end]) => {
            g0.plus(&u(left_end)).minus(&u(right_end))
        }
        (_, [e]) if e.side == Side::Right => g0.minus(&u(e)),
        (_, [e]) => g0.plus(&u(e)),
        _ => unreachable!("constraints have one or two ends"),
    }
}

/// `F(x) = ∫_{-tau}^{x} value` of one line at the three points the
/// impulses over `[0, t]` need.
#[derive(Debug, Clone)]
struct LineIntegrals<T> {
    to_zero: T,
    to_t_less_tau: T,
    to_t: T,
}

impl<T: Number> LineIntegrals<T> {
    fn of(sol: &Solution<T>, line: &super::History<T>, s: SegmentId, t: &T) -> Self {
        let tau = &sol.constants(s).tau;
        let from = T::zero().minus(tau);
        let zero = T::zero();
        let t_less_tau = t.minus(tau);
        let (to_zero, to_t_less_tau, to_t) = if t_less_tau.total_cmp(&zero).is_le() {
            let [a, b, c] = three(line.integrals_to(&from, &[&t_less_tau, &zero, t]));
            (b, a, c)
        } else {
            let [a, b, c] = three(line.integrals_to(&from, &[&zero, &t_less_tau, t]));
            (a, b, c)
        };
        LineIntegrals {
            to_zero,
            to_t_less_tau,
            to_t,
        }
    }
}

fn three<T>(v: Vec<T>) -> [T; 3] {
    v.try_into()
        .unwrap_or_else(|_| unreachable!("three checkpoints"))
}

/// `∫_0^t N ds` at one end, from the integrals of its segment's
/// right-going line `f` and left-going line `phi`.
fn end_impulse<T: Number>(
    sol: &Solution<T>,
    f: &LineIntegrals<T>,
    phi: &LineIntegrals<T>,
    end: End,
) -> T {
    let net = match end.side {
        Side::Right => over_run(phi).minus(&delayed(f)),
        Side::Left => delayed(phi).minus(&over_run(f)),
    };
    sol.constants(end.segment).impedance.times(&net)
}

/// `∫_0^t` of a line's value.
fn over_run<T: Number>(l: &LineIntegrals<T>) -> T {
    l.to_t.minus(&l.to_zero)
}

/// `∫_{-tau}^{t - tau}` of a line's value: what reached the far end by `t`.
fn delayed<T: Number>(l: &LineIntegrals<T>) -> T {
    l.to_t_less_tau.clone()
}

/// Every impulse over `[0, t]`, read off at most one walk of each line
/// history ([`Solution::impulses_at`]).
#[derive(Debug, Clone)]
pub struct Impulses<'a, T> {
    solution: &'a Solution<T>,
    t: T,
    /// Per segment, the integrals of its right- and left-going lines, each
    /// once walked.
    segments: Vec<[OnceLock<LineIntegrals<T>>; 2]>,
}

impl<T: Number> Impulses<'_, T> {
    /// The instant `t` the impulses are taken up to.
    pub(crate) fn t(&self) -> &T {
        &self.t
    }

    /// The segments whose lines [`transmitted`](Self::transmitted) and
    /// [`external`](Self::external) read: a constraint's first end, and
    /// every end held from outside. In network order, each once.
    pub fn segments_read(&self) -> Vec<SegmentId> {
        let mut read: Vec<SegmentId> = self
            .solution
            .network
            .nodes()
            .flat_map(|(_, n)| {
                let ends = if n.kind.is_external() {
                    &n.ends[..]
                } else if n.kind.is_constraint() {
                    &n.ends[..1]
                } else {
                    &[]
                };
                ends.iter().map(|e| e.segment)
            })
            .collect();
        read.sort();
        read.dedup();
        read
    }

    /// Walks both lines of these segments now, in order, so that later
    /// reads find them done. A line another thread is walking is waited
    /// for, not walked again: two threads walking the same list from
    /// opposite ends share its lines.
    pub fn walk(&self, segments: &[SegmentId]) {
        for &s in segments {
            self.line(s, 0);
            self.line(s, 1);
        }
    }

    /// The integrals of a segment's right-going (`k = 0`) or left-going
    /// (`k = 1`) line, walked on first use.
    fn line(&self, s: SegmentId, k: usize) -> &LineIntegrals<T> {
        let sol = self.solution;
        self.segments[s.index()][k].get_or_init(|| {
            let line = if k == 0 {
                sol.f_line(s)
            } else {
                sol.phi_line(s)
            };
            LineIntegrals::of(sol, line, s, &self.t)
        })
    }

    /// `∫_0^t N ds` at a segment end (tension > 0).
    pub fn end(&self, end: End) -> T {
        let s = end.segment;
        end_impulse(self.solution, self.line(s, 0), self.line(s, 1), end)
    }

    /// The displacement `u(end, t) - u(end, 0)` of a segment end, from the
    /// same walk as its impulse (P-011-until): `∫_0^t v ds` with `v = f +
    /// phi` there, so the sum of the two line integrals where the impulse
    /// is their difference. Equal to
    /// [`end_state`](Solution::end_state)`(end, t).displacement`.
    pub fn end_displacement(&self, end: End) -> T {
        let (f, phi) = (self.line(end.segment, 0), self.line(end.segment, 1));
        match end.side {
            Side::Right => over_run(phi).plus(&delayed(f)),
            Side::Left => delayed(phi).plus(&over_run(f)),
        }
    }

    /// Momentum a node gave the rods: `+∫N` through a right end, `−∫N`
    /// through a left end, summed over its ends.
    pub fn node(&self, node: NodeId) -> T {
        self.solution
            .network
            .node(node)
            .ends
            .iter()
            .fold(T::zero(), |acc, e| {
                let i = self.end(*e);
                match e.side {
                    Side::Right => acc.plus(&i),
                    Side::Left => acc.minus(&i),
                }
            })
    }

    /// The compressive impulse a constraint transmitted (`∫ -N ds >= 0`,
    /// the force at its first end).
    pub fn transmitted(&self, node: NodeId) -> T {
        self.end(self.solution.network.node(node).ends[0]).negated()
    }

    /// Momentum given by the ends held against the outside: fixed ends,
    /// barriers, dashpots and prescribed histories.
    pub fn external(&self) -> T {
        self.solution
            .network
            .nodes()
            .filter(|(_, n)| n.kind.is_external())
            .fold(T::zero(), |acc, (id, _)| acc.plus(&self.node(id)))
    }
}

#[cfg(test)]
mod tests {
    use crate::engine::{SolveOptions, solve};
    use crate::network::{End, Side};
    use crate::number::{BigRational, q};
    use crate::results::Solution;
    use crate::results::fixtures;

    /// Every end's displacement from the impulses' walk of its lines is the
    /// one `end_state` integrates (P-011-until), at instants before and
    /// after waves reach the ends; the striker's free left end moves at
    /// `v0 = 1` until the impact's wave reaches it at `L / c = 1/5`, so by
    /// hand `u = 1/10` at `t = 1/10`.
    #[test]
    fn end_displacements_from_the_impulse_walk_are_the_end_states() {
        for t in ["1/10", "3/10", "37/20", "6"] {
            let sol = fixtures::example_1(t);
            let impulses = sol.impulses_at(&sol.until);
            for s in sol.network.segment_ids() {
                for side in [Side::Left, Side::Right] {
                    let end = End { segment: s, side };
                    let u: BigRational = impulses.end_displacement(end);
                    assert_eq!(u, sol.end_state(end, &sol.until).displacement, "t = {t}");
                }
            }
            if t == "1/10" {
                let striker = sol.network.find_segment("rod1").expect("rod1");
                let left = End {
                    segment: striker,
                    side: Side::Left,
                };
                assert_eq!(impulses.end_displacement(left), q("1/10"));
            }
        }
    }

    /// P-082-carried: a constraint's gap carried from the scene's gap by
    /// the opening rate at its ends is the gap the ends' displacements give
    /// ([`Solution::gap_at`]) at every instant of the history, exactly, on
    /// both exact backends; contacts and barriers with and without gaps.
    #[test]
    fn carried_gaps_are_the_gaps_of_the_displacements() {
        fn check<T: crate::number::Number>(file: &str, until: &str) -> usize {
            let sol = fixtures::example_scene::<T>(file, until);
            let mut checked = 0;
            for (id, node) in sol.network.nodes() {
                let Some(history) = sol.gap_history(id) else {
                    assert!(node.kind.gap().is_none());
                    continue;
                };
                assert_eq!(history.first().map(|p| &p.0), Some(&T::zero()));
                assert_eq!(history.last().map(|p| &p.0), Some(&sol.until));
                for (t, gap) in &history {
                    assert_eq!(
                        Some(gap),
                        sol.gap_at(id, t).as_ref(),
                        "{} at {}",
                        node.name,
                        t.exact_text()
                    );
                    checked += 1;
                }
            }
            checked
        }
        let scenes = [
            ("seed-example-1.toml", "6"),
            ("chain-of-three-bodies.toml", "6"),
            ("hopkinson-bar.toml", "1/2"),
            ("half-moving-bar.toml", "4"),
        ];
        let mut total = 0;
        for (file, until) in scenes {
            let n = check::<BigRational>(file, until);
            assert_eq!(n, check::<crate::number::SmallRational>(file, until));
            assert!(n >= 3, "{n} instants");
            total += n;
        }
        assert!(total > 50, "{total} instants");
    }

    /// The segments the impulses read, by hand from the scenes: in the
    /// seed's Example 1 the contact's first end is `rod1.right` and the
    /// barrier holds `rod3.right` (the free tail and the weld are read by
    /// neither `transmitted` nor `external`), so `rod1` and `rod3`; a bar
    /// fixed at both ends is read once; a free bar not at all.
    #[test]
    fn segments_read_are_the_constraints_first_ends_and_the_held_ends() {
        let names = |sol: &Solution<BigRational>| -> Vec<String> {
            let impulses = sol.impulses_at(&sol.until);
            let read = impulses.segments_read().into_iter();
            read.map(|s| sol.network.segment(s).name.clone()).collect()
        };
        assert_eq!(names(&fixtures::example_1("1")), ["rod1", "rod3"]);
        for (ends, expected) in [("fixed", vec!["bar"]), ("free", vec![])] {
            let network = fixtures::bar("1", ends, ends);
            let sol =
                solve(&network, "bar", &SolveOptions::until(q("1"))).expect("fits the budget");
            assert_eq!(names(&sol), expected, "a bar with {ends} ends");
        }
    }
}
