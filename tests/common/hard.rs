//! The hard-dynamics generator mode (issue 13): scenes that reach what the
//! plain generators rarely do.
//!
//! - *bodies in a box*: a chain of 1..=3 bodies between two barriers, with
//!   tiny gaps (down to 10^-6): confined, they meet again and again. A
//!   single uniform bar moving at `v != 0` between the walls is guaranteed
//!   to: it rebounds from a wall with `-v` after `2 L / c` and crosses the
//!   box, so with the horizons below it hits the first wall a second time;
//! - *two hubs*: two branch points (welds of three ends) joined by a
//!   bridge, each with two arms that end in a free, fixed or barrier end or
//!   in a contact with one more body;
//! - chains with tiny gaps and extreme magnitudes (areas and amplitudes
//!   scaled by 10^±3).
//!
//! Horizons are long — 3 to 8 times the *longest* travel time, and at least
//! the time a box's bar needs for its repeated collision — and half of the
//! scenes have their horizon moved onto an exact event time of the scene
//! (a transition in the second half of those up to the long horizon), so
//! that "events at exactly `until` are included" is exercised on every
//! backend. Travel times stay on a grid of 1/24, which keeps the number of
//! fronts linear in the horizon.
//!
//! `tests/properties.rs::hard_generator_shares_are_reported` measures what
//! this mode achieves.

use num_traits::{Signed, Zero};
use proptest::prelude::*;
use proptest::test_runner::Config;

use super::*;

/// Cases per hard-dynamics property: `EXACTWAVE_HARD_CASES`, 4 by default
/// (each scene runs long: dozens of transitions, hundreds of fronts, so
/// `PROPTEST_CASES` does not apply to them).
pub fn hard_config() -> Config {
    cases_config("EXACTWAVE_HARD_CASES", 4)
}

/// Commensurate travel times (lengths k/12, speeds 1, 2, 1/2), tiny gaps.
pub static HARD: Palette = Palette {
    lengths: &[(1, 1), (1, 2), (1, 3), (2, 3), (1, 4), (3, 4), (5, 12)],
    areas: &[(1, 1), (3, 1), (1, 3), (9, 1), (2, 1)],
    moduli: &[(1, 1), (2, 1)],
    speeds: &[(1, 1), (2, 1), (1, 2)],
    velocities: &[(1, 1), (-1, 1), (0, 1), (2, 1), (-1, 2), (3, 1)],
    strains: &[(0, 1), (0, 1), (-1, 2), (1, 4)],
    gaps: &[(0, 1), (1, 1000), (1, 1_000_000), (1, 10), (1, 3)],
    untils: &[(3, 1), (4, 1), (6, 1), (8, 1)],
};

/// Gaps no larger than this count as tiny in the reported shares.
pub fn tiny_gap() -> BigRational {
    frac(1, 1000)
}

/// Bodies in a box: 1..=3 bodies of 1..=2 segments between two barriers.
pub fn box_strategy() -> impl Strategy<Value = Spec> {
    (
        prop::collection::vec(prop::collection::vec(segment_strategy(&HARD), 1..=2), 1..=3),
        pick(HARD.gaps),
        pick(HARD.gaps),
        prop::collection::vec(pick(HARD.gaps), 2),
        pick(HARD.untils),
    )
        .prop_map(|(mut bodies, left, right, gaps, until)| {
            // Something must move, or nothing ever happens.
            if bodies.iter().flatten().all(|s| s.velocity.is_zero()) {
                bodies[0][0].velocity = int(1);
            }
            let mut spec = build_chain(
                bodies,
                Outer::Barrier(left),
                Outer::Barrier(right),
                gaps,
                until,
            );
            spec.name = "box".into();
            spec.long_horizon()
        })
}

/// Two hubs (welds of three ends) joined by a bridge segment, two arms each.
pub fn two_hub_strategy() -> impl Strategy<Value = Spec> {
    (
        segment_strategy(&HARD),
        prop::collection::vec(arm_strategy(&HARD), 4),
        pick(HARD.untils),
    )
        .prop_map(|(bridge, arms, until)| {
            let mut spec = Spec::new("two hubs", until);
            spec.segments.push(named(bridge, "bridge".into()));
            let mut arms = arms.into_iter();
            for (hub, bridge_side) in [("hubA", Side::Left), ("hubB", Side::Right)] {
                let mut ends = vec![("bridge".to_string(), bridge_side)];
                for k in 0..2 {
                    let mut arm = arms.next().expect("four arms");
                    // Arms point away from the bridge: hub A's to -x, hub B's to +x.
                    arm.hub_on_left = bridge_side == Side::Right;
                    ends.push(add_arm(&mut spec, &format!("{hub}{k}"), arm));
                }
                spec.nodes.push(NodeSpec {
                    name: hub.into(),
                    kind: NodeKind::Weld,
                    ends,
                });
            }
            spec.long_horizon()
        })
}

/// Chains of the hard palette, areas times `10^±3` and amplitudes (velocities,
/// strains, gaps) times `10^±3`, or not.
pub fn extreme_chain_strategy() -> impl Strategy<Value = Spec> {
    (
        prop::collection::vec(prop::collection::vec(segment_strategy(&HARD), 1..=3), 2..=3),
        outer_strategy(&HARD),
        outer_strategy(&HARD),
        prop::collection::vec(pick(HARD.gaps), 2),
        pick(HARD.untils),
        prop::sample::select(&[(1i64, 1i64), (1000, 1), (1, 1000)][..]),
        prop::sample::select(&[(1i64, 1i64), (1000, 1), (1, 1000)][..]),
    )
        .prop_map(|(bodies, left, right, gaps, until, area, amplitude)| {
            let mut spec = build_chain(bodies, left, right, gaps, until);
            spec.name = "extreme chain".into();
            let area = frac(area.0, area.1);
            for s in &mut spec.segments {
                s.area = &s.area * &area;
            }
            spec.scaled_amplitudes(&frac(amplitude.0, amplitude.1))
                .long_horizon()
        })
}

/// The hard mode: boxes (half), two hubs and extreme chains (a quarter
/// each); half of them with the horizon on an exact event time.
pub fn hard_scene() -> impl Strategy<Value = Spec> {
    (
        prop_oneof![
            2 => box_strategy(),
            1 => two_hub_strategy(),
            1 => extreme_chain_strategy(),
        ],
        any::<bool>(),
        any::<prop::sample::Index>(),
    )
        .prop_map(|(spec, on_event, which)| {
            let spec = spec.within_budget();
            if on_event {
                spec.horizon_on_an_event(which)
            } else {
                spec
            }
        })
}

/// The most events (front arrivals and gap closures) a hard scene may take:
/// a run of a few thousand keeps every check on it within a second or so
/// in a debug build, where gap closures off the travel-time grid make the
/// number of fronts grow faster than linearly.
pub const HARD_EVENT_BUDGET: u64 = 3_000;

impl Spec {
    /// Reads `until` as a multiple of the longest travel time and sets the
    /// horizon to that multiple (times `EXACTWAVE_DEPTH`), and for a box at
    /// least long enough for a bar to hit the first wall twice.
    pub fn long_horizon(mut self) -> Spec {
        let taus: Vec<BigRational> = self
            .segments
            .iter()
            .map(|s| &s.length / &s.wave_speed)
            .collect();
        let tau_max = taus.iter().max().expect("a segment").clone();
        let mut until = &self.until * &tau_max * int(horizon_scale());
        if self.name == "box" {
            // A bar of transit tau at speed |v| reaches a wall within g/|v|,
            // is back after 2 tau, crosses (g1 + g2 + the other bodies and
            // contact gaps) and returns: within 4 tau_sum + 3 gaps / |v|.
            let tau_sum: BigRational = taus.iter().sum();
            let gaps: BigRational = self.nodes.iter().filter_map(|n| n.kind.gap()).sum();
            let slowest = self
                .segments
                .iter()
                .map(|s| s.velocity.abs())
                .filter(|v| !v.is_zero())
                .min()
                .expect("a box has a moving segment");
            let needed = int(4) * tau_sum + int(3) * gaps / slowest;
            until = until.max(needed);
        }
        self.until = until;
        self
    }

    /// The horizon halved until the exact run takes at most
    /// [`HARD_EVENT_BUDGET`] events.
    pub fn within_budget(mut self) -> Spec {
        while self.solve_with_budget(HARD_EVENT_BUDGET).is_err() {
            self.until = &self.until / int(2);
        }
        self
    }

    /// The horizon moved onto the time of a transition in the second half
    /// of this scene's transitions (chosen by `which`); unchanged when the
    /// scene has none or does not solve within the generators' budget.
    pub fn horizon_on_an_event(self, which: prop::sample::Index) -> Spec {
        let Ok(sol) = self.solve() else {
            return self;
        };
        let n = sol.transitions.len();
        if n == 0 {
            return self;
        }
        let k = n / 2 + which.index(n - n / 2);
        let at = sol.transitions[k].time.clone();
        self.with_until(at)
    }
}

/// What one generated scene reaches, for the reported shares.
#[derive(Debug, Clone, Default)]
pub struct Reach {
    pub transitions: usize,
    /// Some constraint collides at least twice.
    pub repeated_collision: bool,
    /// A transition happens at exactly `until`.
    pub event_at_until: bool,
    /// `until > 2 tau_max`.
    pub past_twice_the_longest_transit: bool,
    /// Welds of three or more ends.
    pub branch_points: usize,
    /// A gap with `0 < g <= 1/1000`.
    pub tiny_gap: bool,
    /// A value of magnitude `>= 1000` or `<= 1/1000` (nonzero) among areas,
    /// velocities and strains.
    pub extreme_magnitude: bool,
    /// Bodies (pieces joined by welds) that meet another body or a wall
    /// at least twice: constraints with two or more collisions.
    pub constraints_meeting_repeatedly: usize,
}

impl Reach {
    pub fn of(spec: &Spec, sol: &Solution<BigRational>) -> Reach {
        let tau_max = spec
            .segments
            .iter()
            .map(|s| &s.length / &s.wave_speed)
            .max()
            .expect("a segment");
        let mut collisions: BTreeMap<NodeId, usize> = BTreeMap::new();
        for t in &sol.transitions {
            if t.kind == TransitionKind::Collision {
                *collisions.entry(t.node).or_default() += 1;
            }
        }
        let repeated = collisions.values().filter(|c| **c >= 2).count();
        let extreme = |v: &BigRational| {
            let a = v.abs();
            !a.is_zero() && (a >= int(1000) || a <= frac(1, 1000))
        };
        Reach {
            transitions: sol.transitions.len(),
            repeated_collision: repeated > 0,
            event_at_until: sol.transitions.iter().any(|t| t.time == sol.until),
            past_twice_the_longest_transit: spec.until > int(2) * tau_max,
            branch_points: spec
                .nodes
                .iter()
                .filter(|n| n.kind == NodeKind::Weld && n.ends.len() >= 3)
                .count(),
            tiny_gap: spec
                .nodes
                .iter()
                .filter_map(|n| n.kind.gap())
                .any(|g| !g.is_zero() && *g <= tiny_gap()),
            extreme_magnitude: spec
                .segments
                .iter()
                .any(|s| extreme(&s.area) || extreme(&s.velocity) || extreme(&s.strain)),
            constraints_meeting_repeatedly: repeated,
        }
    }
}
