//! Shared helpers of the integration tests (issue 3, verification).
//!
//! - [`q`]: an exact number from text, `q("3/4")`.
//! - [`Spec`]: a scene as plain data that prints itself as scene TOML (its
//!   `Debug` is the TOML, so a shrunk proptest counterexample reads as a
//!   scene file) and is solved *through* that TOML, so the printed text is
//!   exactly what was solved.
//! - generators of random valid scenes (chains of bodies, branched networks),
//!   transformations (split a segment, mirror, scale) and the checks shared by
//!   `tests/properties.rs` and `tests/hard_cases.rs`.
//! - [`naive`]: an independent, deliberately naive fixed-step exact solver,
//!   and [`lattice`], its variant whose grid grows by a shifted lattice at
//!   each off-grid closing (for scenes whose uniform grid would be too fine);
//!   both apply the node rules of [`rules`].
//!
//! Every comparison is an exact equality of rationals.

#![allow(dead_code)]

pub mod float;
pub mod hard;
pub mod lattice;
pub mod naive;
pub mod rules;

use std::cmp::Ordering;
use std::collections::BTreeMap;
use std::fmt;

use exactwave::engine::{SolveOptions, solve};
use exactwave::network::{End, Network, NodeId, NodeKind, Segment, SegmentId, Side};
use exactwave::number::{BigRational, parse_exact};
use exactwave::results::{Solution, TransitionKind};
use exactwave::scene::Scene;
use num_bigint::BigInt;
use num_traits::{One, Signed, Zero};
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;

/// An exact number from text: `q("3/4")`, `q("-2")`, `q("0.2")`.
pub fn q(text: &str) -> BigRational {
    parse_exact(text).unwrap_or_else(|e| panic!("test number {text:?}: {e}"))
}

/// An exact integer.
pub fn int(n: i64) -> BigRational {
    BigRational::from_integer(BigInt::from(n))
}

/// `n / d`.
pub fn frac(n: i64, d: i64) -> BigRational {
    BigRational::new(BigInt::from(n), BigInt::from(d))
}

/// `p/q` or `p`, the way scene files write exact numbers.
pub fn text(r: &BigRational) -> String {
    if r.denom().is_one() {
        r.numer().to_string()
    } else {
        format!("{}/{}", r.numer(), r.denom())
    }
}

/// A node of a [`Spec`]: ends named by segment name and side.
#[derive(Clone, PartialEq)]
pub struct NodeSpec {
    pub name: String,
    pub kind: NodeKind,
    pub ends: Vec<(String, Side)>,
}

/// A scene as plain data. `Debug` and `Display` print it as scene TOML.
#[derive(Clone, PartialEq)]
pub struct Spec {
    pub name: String,
    pub until: BigRational,
    pub segments: Vec<Segment>,
    pub nodes: Vec<NodeSpec>,
}

impl Spec {
    pub fn new(name: &str, until: BigRational) -> Self {
        Spec {
            name: name.to_string(),
            until,
            segments: Vec::new(),
            nodes: Vec::new(),
        }
    }

    /// Adds a segment (builder style).
    pub fn seg(&mut self, segment: Segment) -> &mut Self {
        self.segments.push(segment);
        self
    }

    /// Adds a node; ends are written `"rod1.right"`.
    pub fn node(&mut self, name: &str, kind: NodeKind, ends: &[&str]) -> &mut Self {
        let ends = ends
            .iter()
            .map(|e| {
                let (seg, side) = e.rsplit_once('.').expect("end written SEGMENT.side");
                let side = match side {
                    "left" => Side::Left,
                    "right" => Side::Right,
                    other => panic!("bad side {other:?}"),
                };
                (seg.to_string(), side)
            })
            .collect();
        self.nodes.push(NodeSpec {
            name: name.to_string(),
            kind,
            ends,
        });
        self
    }

    /// The scene file for this spec.
    pub fn to_toml(&self) -> String {
        let mut s = String::new();
        s += &format!(
            "name = {:?}\nuntil = \"{}\"\n",
            self.name,
            text(&self.until)
        );
        for seg in &self.segments {
            s += &format!(
                "\n[[segment]]\nname = {:?}\nlength = \"{}\"\narea = \"{}\"\n",
                seg.name,
                text(&seg.length),
                text(&seg.area)
            );
            if !seg.modulus.is_one() {
                s += &format!("modulus = \"{}\"\n", text(&seg.modulus));
            }
            if !seg.wave_speed.is_one() {
                s += &format!("wave_speed = \"{}\"\n", text(&seg.wave_speed));
            }
            if !seg.velocity.is_zero() {
                s += &format!("velocity = \"{}\"\n", text(&seg.velocity));
            }
            if !seg.strain.is_zero() {
                s += &format!("strain = \"{}\"\n", text(&seg.strain));
            }
        }
        for n in &self.nodes {
            let ends: Vec<String> = n
                .ends
                .iter()
                .map(|(seg, side)| format!("{:?}", format!("{seg}.{}", side.as_str())))
                .collect();
            s += &format!(
                "\n[[node]]\nname = {:?}\nkind = \"{}\"\nends = [{}]\n",
                n.name,
                n.kind.keyword(),
                ends.join(", ")
            );
            if let Some(g) = n.kind.gap() {
                s += &format!("gap = \"{}\"\n", text(g));
            }
            if let NodeKind::Dashpot { damping } = &n.kind {
                s += &format!("damping = \"{}\"\n", text(damping));
            }
            if let Some(history) = n.kind.history() {
                let steps: Vec<String> = history
                    .iter()
                    .map(|st| format!("[\"{}\", \"{}\"]", text(&st.time), text(&st.value)))
                    .collect();
                s += &format!("history = [{}]\n", steps.join(", "));
            }
        }
        s
    }

    /// The validated scene, parsed from [`to_toml`](Self::to_toml).
    pub fn scene(&self) -> Scene {
        let toml = self.to_toml();
        Scene::from_toml_str(&toml, "spec")
            .unwrap_or_else(|e| panic!("generated scene is invalid: {e}\n{toml}"))
    }

    pub fn network(&self) -> Network {
        self.scene().network
    }

    /// Solves with the engine up to `until` (event budget `max_events`).
    pub fn solve_with_budget(
        &self,
        max_events: u64,
    ) -> Result<Solution<BigRational>, TestCaseError> {
        let scene = self.scene();
        let options = SolveOptions::until(self.until.clone()).with_max_events(max_events);
        solve::<BigRational>(&scene.network, &scene.name, &options)
            .map_err(|e| TestCaseError::fail(format!("engine stopped: {e}\n{}", self.to_toml())))
    }

    /// Solves with the engine up to `until`, with a budget generous for the
    /// generated scenes.
    pub fn solve(&self) -> Result<Solution<BigRational>, TestCaseError> {
        self.solve_with_budget(200_000)
    }

    /// Reads `until` as a multiple of the shortest travel time and sets the
    /// horizon to that multiple.
    pub fn horizon_in_tau_min(mut self) -> Spec {
        let tau_min = self
            .segments
            .iter()
            .map(|s| &s.length / &s.wave_speed)
            .min()
            .expect("a segment");
        self.until = &self.until * tau_min * int(horizon_scale());
        self
    }

    pub fn with_until(&self, until: BigRational) -> Spec {
        Spec {
            until,
            ..self.clone()
        }
    }

    pub fn segment_named(&self, name: &str) -> &Segment {
        self.segments
            .iter()
            .find(|s| s.name == name)
            .expect("segment exists")
    }

    /// Splits segment `index` into two welded pieces of the same material and
    /// initial state, the left piece `fraction` of the length. The pieces are
    /// `NAME_a` (left) and `NAME_b` (right), joined by the weld `NAME_cut`.
    pub fn split(&self, index: usize, fraction: &BigRational) -> Spec {
        let mut out = self.clone();
        let original = out.segments[index].clone();
        let a_name = format!("{}_a", original.name);
        let b_name = format!("{}_b", original.name);
        let mut a = original.clone();
        a.name = a_name.clone();
        a.length = &original.length * fraction;
        let mut b = original.clone();
        b.name = b_name.clone();
        b.length = &original.length - &a.length;
        out.segments[index] = a;
        out.segments.push(b);
        for n in &mut out.nodes {
            for (seg, side) in &mut n.ends {
                if *seg == original.name {
                    *seg = match side {
                        Side::Left => a_name.clone(),
                        Side::Right => b_name.clone(),
                    };
                }
            }
        }
        out.nodes.push(NodeSpec {
            name: format!("{}_cut", original.name),
            kind: NodeKind::Weld,
            ends: vec![(a_name, Side::Right), (b_name, Side::Left)],
        });
        out
    }

    /// The scene reflected in x: left and right ends swap, velocities change
    /// sign, strains stay.
    pub fn mirrored(&self) -> Spec {
        let mut out = self.clone();
        out.name = format!("{} (mirrored)", self.name);
        for s in &mut out.segments {
            s.velocity = -s.velocity.clone();
        }
        for n in &mut out.nodes {
            for (_, side) in &mut n.ends {
                *side = flip(*side);
            }
        }
        out
    }

    /// Every length, every gap and the horizon times `k`.
    pub fn scaled_lengths(&self, k: &BigRational) -> Spec {
        let mut out = self.clone();
        out.until = &self.until * k;
        for s in &mut out.segments {
            s.length = &s.length * k;
        }
        for n in &mut out.nodes {
            scale_gap(&mut n.kind, k);
        }
        out
    }

    /// Every initial velocity, strain and gap times `k`.
    pub fn scaled_amplitudes(&self, k: &BigRational) -> Spec {
        let mut out = self.clone();
        for s in &mut out.segments {
            s.velocity = &s.velocity * k;
            s.strain = &s.strain * k;
        }
        for n in &mut out.nodes {
            scale_gap(&mut n.kind, k);
        }
        out
    }
}

fn scale_gap(kind: &mut NodeKind, k: &BigRational) {
    match kind {
        NodeKind::Contact { gap } | NodeKind::Barrier { gap } => *gap = &*gap * k,
        _ => {}
    }
}

pub fn flip(side: Side) -> Side {
    match side {
        Side::Left => Side::Right,
        Side::Right => Side::Left,
    }
}

impl fmt::Debug for Spec {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "\n# ---- scene (TOML) ----\n{}# ----------------------",
            self.to_toml()
        )
    }
}

impl fmt::Display for Spec {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.to_toml())
    }
}

/// A proptest configuration of `default` cases, or as many as the
/// environment variable `var` says; failures are not persisted to files (a
/// failure worth keeping becomes a named test).
pub fn cases_config(var: &str, default: u32) -> proptest::test_runner::Config {
    let cases = std::env::var(var)
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(default);
    proptest::test_runner::Config {
        cases,
        failure_persistence: None,
        ..proptest::test_runner::Config::default()
    }
}

/// `EXACTWAVE_DEPTH` (default 1): multiplies the generated horizons, for
/// deep runs (`EXACTWAVE_DEPTH=3 PROPTEST_CASES=500 cargo test --release
/// --test properties`). The number of fronts grows exponentially with it.
pub fn horizon_scale() -> i64 {
    std::env::var("EXACTWAVE_DEPTH")
        .ok()
        .and_then(|s| s.parse().ok())
        .filter(|k| *k >= 1)
        .unwrap_or(1)
}

/// The spec of a parsed scene (its `until` is required).
pub fn spec_of_scene(scene: &Scene) -> Spec {
    let mut spec = Spec::new(
        &scene.name,
        scene.until.clone().expect("the scene names its horizon"),
    );
    for (_, s) in scene.network.segments() {
        spec.segments.push(s.clone());
    }
    for (_, n) in scene.network.nodes() {
        let ends = n
            .ends
            .iter()
            .map(|e| (scene.network.segment(e.segment).name.clone(), e.side))
            .collect();
        spec.nodes.push(NodeSpec {
            name: n.name.clone(),
            kind: n.kind.clone(),
            ends,
        });
    }
    spec
}

/// Adds the scene's TOML to a failure, so that the message names the exact
/// scene that failed (whatever proptest prints as the shrunk input).
pub fn on_scene<T>(spec: &Spec, result: Result<T, TestCaseError>) -> Result<T, TestCaseError> {
    result.map_err(|e| match e {
        TestCaseError::Fail(reason) => {
            TestCaseError::fail(format!("{reason}\nin the scene:{spec:?}"))
        }
        other => other,
    })
}

/// A segment with every property given.
pub fn segment(name: &str, length: &str, area: &str, velocity: &str, strain: &str) -> Segment {
    Segment::new(name, q(length), q(area))
        .with_velocity(q(velocity))
        .with_strain(q(strain))
}

// ---------------------------------------------------------------------------
// Observables, compared exactly between runs.

/// A transition by constraint name, so that runs of transformed scenes (whose
/// node ids differ) can be compared.
pub type NamedTransition = (BigRational, String, TransitionKind);

/// Every transition of a solution, sorted by time, then name, then kind
/// (times as exact rationals, whatever the backend).
pub fn named_transitions<T: exactwave::number::Number>(sol: &Solution<T>) -> Vec<NamedTransition> {
    let mut out: Vec<NamedTransition> = sol
        .transitions
        .iter()
        .map(|t| {
            (
                exactwave::number::Number::to_rational(&t.time),
                sol.network.node(t.node).name.clone(),
                t.kind,
            )
        })
        .collect();
    out.sort();
    out
}

/// Per segment name: (max |strain|, max |velocity|) over its domains.
pub fn maxima(
    sol: &Solution<BigRational>,
) -> BTreeMap<String, (Option<BigRational>, Option<BigRational>)> {
    sol.network
        .segments()
        .map(|(id, s)| {
            let e = sol.extremes(id);
            (
                s.name.clone(),
                (
                    e.max_abs_strain.map(|m| m.value),
                    e.max_abs_velocity.map(|m| m.value),
                ),
            )
        })
        .collect()
}

/// The times at which the properties are checked: 0, every transition time,
/// `until`, and the midpoint of every two consecutive ones.
pub fn check_times(sol: &Solution<BigRational>) -> Vec<BigRational> {
    let mut times: Vec<BigRational> = vec![BigRational::zero(), sol.until.clone()];
    times.extend(sol.transitions.iter().map(|t| t.time.clone()));
    times.sort();
    times.dedup();
    let mids: Vec<BigRational> = times.windows(2).map(|w| (&w[0] + &w[1]) / int(2)).collect();
    times.extend(mids);
    times.sort();
    times
}

/// Whether a constraint is closed just after `t` (the transitions up to and
/// including `t` replayed from "open").
pub fn closed_after(sol: &Solution<BigRational>, node: NodeId, t: &BigRational) -> bool {
    sol.transitions_of(node)
        .filter(|tr| tr.time <= *t)
        .last()
        .is_some_and(|tr| tr.kind == TransitionKind::Collision)
}

/// At most `cap` of the check times, evenly spaced, the first and the last
/// (the horizon) always among them: long runs have hundreds of transitions,
/// and each check time costs a pass over every history.
pub fn thinned_check_times(sol: &Solution<BigRational>, cap: usize) -> Vec<BigRational> {
    let all = check_times(sol);
    if all.len() <= cap {
        return all;
    }
    (0..cap)
        .map(|i| all[i * (all.len() - 1) / (cap - 1)].clone())
        .collect()
}

/// Energy exactly conserved at every check time.
pub fn check_energy(sol: &Solution<BigRational>) -> Result<(), TestCaseError> {
    check_energy_at(sol, &check_times(sol))
}

/// Energy exactly conserved at each of `times`.
pub fn check_energy_at(
    sol: &Solution<BigRational>,
    times: &[BigRational],
) -> Result<(), TestCaseError> {
    let e0 = sol.energy_momentum_at(&BigRational::zero()).energy;
    for t in times {
        let e = sol.energy_momentum_at(t).energy;
        prop_assert_eq!(
            &e,
            &e0,
            "energy at t = {} differs from the initial energy",
            text(t)
        );
    }
    Ok(())
}

/// momentum(t) = momentum(0) + external impulse(t), exactly, at every check time.
pub fn check_momentum(sol: &Solution<BigRational>) -> Result<(), TestCaseError> {
    check_momentum_at(sol, &check_times(sol))
}

/// The momentum balance at each of `times`.
pub fn check_momentum_at(
    sol: &Solution<BigRational>,
    times: &[BigRational],
) -> Result<(), TestCaseError> {
    let p0 = sol.energy_momentum_at(&BigRational::zero()).momentum;
    for t in times {
        let p = sol.energy_momentum_at(t).momentum;
        let impulse = sol.external_impulse(t);
        prop_assert_eq!(&p, &(&p0 + &impulse), "momentum balance at t = {}", text(t));
    }
    Ok(())
}

/// Signorini at every check time for every contact and barrier: gap >= 0;
/// closed: gap = 0, force <= 0 (and equal forces and velocities at a
/// contact's two ends, zero velocity at a barrier); open: zero force;
/// force * gap = 0. Transitions of one constraint alternate, starting with a
/// collision.
pub fn check_signorini(sol: &Solution<BigRational>) -> Result<(), TestCaseError> {
    check_signorini_at(sol, &check_times(sol))
}

/// Signorini (as [`check_signorini`]) at each of `times`.
pub fn check_signorini_at(
    sol: &Solution<BigRational>,
    times: &[BigRational],
) -> Result<(), TestCaseError> {
    let zero = BigRational::zero();
    for (id, node) in sol.network.nodes() {
        if !node.kind.is_constraint() {
            continue;
        }
        let kinds: Vec<TransitionKind> = sol.transitions_of(id).map(|t| t.kind).collect();
        for (i, k) in kinds.iter().enumerate() {
            let expected = if i % 2 == 0 {
                TransitionKind::Collision
            } else {
                TransitionKind::Separation
            };
            prop_assert_eq!(
                *k,
                expected,
                "transitions of {} must alternate from a collision",
                node.name
            );
        }
        for t in times {
            let t = t.clone();
            let gap = sol.gap_at(id, &t).expect("constraints have gaps");
            prop_assert!(
                gap >= zero,
                "gap of {} at t = {} is {} < 0",
                node.name,
                text(&t),
                text(&gap)
            );
            let first = sol.end_state(node.ends[0], &t);
            let force = first.force.clone();
            prop_assert_eq!(
                &(&force * &gap),
                &zero,
                "force * gap at {} t = {}",
                node.name,
                text(&t)
            );
            if closed_after(sol, id, &t) {
                prop_assert_eq!(
                    &gap,
                    &zero,
                    "closed {} has a gap at t = {}",
                    node.name,
                    text(&t)
                );
                prop_assert!(
                    force <= zero,
                    "closed {} carries tension {} at t = {}",
                    node.name,
                    text(&force),
                    text(&t)
                );
                match &node.kind {
                    NodeKind::Contact { .. } => {
                        let second = sol.end_state(node.ends[1], &t);
                        prop_assert_eq!(
                            &second.force,
                            &force,
                            "closed contact {} unbalanced at t = {}",
                            node.name,
                            text(&t)
                        );
                        prop_assert_eq!(
                            &second.velocity,
                            &first.velocity,
                            "closed contact {} ends move apart",
                            node.name
                        );
                    }
                    _ => prop_assert_eq!(
                        &first.velocity,
                        &zero,
                        "closed barrier {} moves at t = {}",
                        node.name,
                        text(&t)
                    ),
                }
            } else {
                prop_assert_eq!(
                    &force,
                    &zero,
                    "open {} carries force at t = {}",
                    node.name,
                    text(&t)
                );
                if node.ends.len() == 2 {
                    prop_assert_eq!(
                        &sol.end_state(node.ends[1], &t).force,
                        &zero,
                        "open {} second end",
                        node.name
                    );
                }
            }
        }
    }
    Ok(())
}

/// Every segment end state at every check time, for the mirror comparison.
pub fn end_states(
    sol: &Solution<BigRational>,
) -> Vec<(SegmentId, Side, BigRational, BigRational, BigRational)> {
    let mut out = Vec::new();
    for t in check_times(sol) {
        for s in sol.network.segment_ids() {
            for side in [Side::Left, Side::Right] {
                let st = sol.end_state(End { segment: s, side }, &t);
                out.push((s, side, t.clone(), st.velocity, st.strain));
            }
        }
    }
    out
}

// ---------------------------------------------------------------------------
// Generators.

/// The values a generator draws from, as `(numerator, denominator)`; the
/// first entry of each list is the simplest, which shrinking prefers.
pub struct Palette {
    pub lengths: &'static [(i64, i64)],
    pub areas: &'static [(i64, i64)],
    pub moduli: &'static [(i64, i64)],
    pub speeds: &'static [(i64, i64)],
    pub velocities: &'static [(i64, i64)],
    pub strains: &'static [(i64, i64)],
    pub gaps: &'static [(i64, i64)],
    /// The horizon as a multiple of the shortest travel time of the scene:
    /// that bounds how many scatterings deep the solution goes, hence its
    /// number of fronts (which grows like 2^(until / tau_min) with generic
    /// travel times).
    pub untils: &'static [(i64, i64)],
}

/// Travel times on a grid of 1/8 (lengths k/4, wave speeds 1, 2, 1/2): the
/// naive method's grids stay coarse.
pub static TAME: Palette = Palette {
    lengths: &[(1, 1), (1, 2), (1, 4), (3, 4), (3, 2), (5, 4)],
    areas: &[(1, 1), (2, 1), (3, 1), (1, 2), (9, 1)],
    moduli: &[(1, 1), (2, 1), (1, 3)],
    speeds: &[(1, 1), (2, 1), (1, 2)],
    velocities: &[(0, 1), (1, 1), (-1, 1), (1, 2), (-1, 2), (2, 1)],
    strains: &[(0, 1), (-1, 2), (1, 4), (-1, 1)],
    gaps: &[(0, 1), (1, 4), (1, 8), (1, 2), (1, 1)],
    untils: &[(4, 1), (2, 1), (6, 1), (3, 1), (11, 2)],
};

/// Generic rationals: travel times with unrelated denominators.
pub static WILD: Palette = Palette {
    lengths: &[(1, 1), (1, 3), (2, 5), (3, 7), (5, 6), (7, 5)],
    areas: &[(1, 1), (2, 1), (3, 1), (2, 3), (5, 7)],
    moduli: &[(1, 1), (3, 1), (2, 5)],
    speeds: &[(1, 1), (3, 2), (2, 3), (5, 4)],
    velocities: &[(0, 1), (1, 1), (-1, 1), (1, 3), (-2, 5), (3, 2)],
    strains: &[(0, 1), (-1, 3), (1, 5), (-3, 4)],
    gaps: &[(0, 1), (1, 3), (1, 10), (2, 7)],
    untils: &[(4, 1), (2, 1), (6, 1), (3, 1), (9, 2)],
};

pub fn pick(values: &'static [(i64, i64)]) -> impl Strategy<Value = BigRational> {
    prop::sample::select(values).prop_map(|(n, d)| frac(n, d))
}

/// A segment's properties (the name is given when the scene is assembled).
pub fn segment_strategy(p: &'static Palette) -> impl Strategy<Value = Segment> {
    (
        pick(p.lengths),
        pick(p.areas),
        pick(p.moduli),
        pick(p.speeds),
        pick(p.velocities),
        pick(p.strains),
    )
        .prop_map(|(length, area, modulus, speed, velocity, strain)| {
            Segment::new("", length, area)
                .with_material(modulus, speed)
                .with_velocity(velocity)
                .with_strain(strain)
        })
}

/// What closes an outer end.
#[derive(Debug, Clone)]
pub enum Outer {
    Free,
    Fixed,
    Barrier(BigRational),
}

impl Outer {
    pub fn kind(&self) -> NodeKind {
        match self {
            Outer::Free => NodeKind::Free,
            Outer::Fixed => NodeKind::Fixed,
            Outer::Barrier(gap) => NodeKind::Barrier { gap: gap.clone() },
        }
    }
}

pub fn outer_strategy(p: &'static Palette) -> impl Strategy<Value = Outer> {
    prop_oneof![
        Just(Outer::Free),
        Just(Outer::Fixed),
        pick(p.gaps).prop_map(Outer::Barrier),
    ]
}

pub fn named(mut s: Segment, name: String) -> Segment {
    s.name = name;
    s
}

/// A chain of 1..=3 bodies, each of 1..=4 welded segments, with contacts
/// (random gaps) between consecutive bodies and free, fixed or barrier outer
/// ends.
pub fn chain_strategy(p: &'static Palette) -> impl Strategy<Value = Spec> {
    (
        prop::collection::vec(prop::collection::vec(segment_strategy(p), 1..=4), 1..=3),
        outer_strategy(p),
        outer_strategy(p),
        prop::collection::vec(pick(p.gaps), 2),
        pick(p.untils),
    )
        .prop_map(|(bodies, left, right, gaps, until)| {
            build_chain(bodies, left, right, gaps, until).horizon_in_tau_min()
        })
}

/// Assembles a chain: segments `b{i}s{j}`, welds `b{i}w{j}`, contacts `c{i}`,
/// outer ends `left` and `right`.
pub fn build_chain(
    bodies: Vec<Vec<Segment>>,
    left: Outer,
    right: Outer,
    gaps: Vec<BigRational>,
    until: BigRational,
) -> Spec {
    let mut spec = Spec::new("chain", until);
    let mut previous_right: Option<String> = None;
    for (i, body) in bodies.into_iter().enumerate() {
        let names: Vec<String> = (0..body.len()).map(|j| format!("b{i}s{j}")).collect();
        for (s, name) in body.into_iter().zip(&names) {
            spec.segments.push(named(s, name.clone()));
        }
        match previous_right.take() {
            None => spec.nodes.push(NodeSpec {
                name: "left".into(),
                kind: left.kind(),
                ends: vec![(names[0].clone(), Side::Left)],
            }),
            Some(prev) => spec.nodes.push(NodeSpec {
                name: format!("c{i}"),
                kind: NodeKind::Contact {
                    gap: gaps[(i - 1) % gaps.len()].clone(),
                },
                ends: vec![(prev, Side::Right), (names[0].clone(), Side::Left)],
            }),
        }
        for j in 1..names.len() {
            spec.nodes.push(NodeSpec {
                name: format!("b{i}w{j}"),
                kind: NodeKind::Weld,
                ends: vec![
                    (names[j - 1].clone(), Side::Right),
                    (names[j].clone(), Side::Left),
                ],
            });
        }
        previous_right = names.last().cloned();
    }
    spec.nodes.push(NodeSpec {
        name: "right".into(),
        kind: right.kind(),
        ends: vec![(previous_right.expect("at least one body"), Side::Right)],
    });
    spec
}

/// One arm of a branched network.
#[derive(Debug, Clone)]
pub struct Arm {
    /// The arm's segments, from the hub outwards.
    pub segments: Vec<Segment>,
    /// Whether the hub holds the arm's first segment by its left end (the
    /// arm extends to +x) or by its right end (to −x).
    pub hub_on_left: bool,
    pub outer: Outer,
    /// A body in contact at the outer end: its gap, segments and far end.
    pub body: Option<(BigRational, Vec<Segment>, Outer)>,
}

pub fn arm_strategy(p: &'static Palette) -> impl Strategy<Value = Arm> {
    (
        prop::collection::vec(segment_strategy(p), 1..=2),
        any::<bool>(),
        outer_strategy(p),
        prop::option::weighted(
            0.3,
            (
                pick(p.gaps),
                prop::collection::vec(segment_strategy(p), 1..=2),
                outer_strategy(p),
            ),
        ),
    )
        .prop_map(|(segments, hub_on_left, outer, body)| Arm {
            segments,
            hub_on_left,
            outer,
            body,
        })
}

/// A weld of 3..=4 ends (the hub), each arm of 1..=2 segments ending in a
/// free, fixed or barrier end or in a contact with one more body.
pub fn branched_strategy(p: &'static Palette) -> impl Strategy<Value = Spec> {
    (
        prop::collection::vec(arm_strategy(p), 3..=4),
        pick(p.untils),
    )
        .prop_map(|(arms, until)| build_branched(arms, until).horizon_in_tau_min())
}

/// Assembles a branched network: arm `i` has segments `a{i}s{j}`, welds
/// `a{i}w{j}`, an outer node `a{i}end` (or contact `a{i}c` with a body of
/// segments `a{i}b{j}`, welds `a{i}bw{j}` and far end `a{i}far`).
pub fn build_branched(arms: Vec<Arm>, until: BigRational) -> Spec {
    let mut spec = Spec::new("branched", until);
    let hub_ends = arms
        .into_iter()
        .enumerate()
        .map(|(i, arm)| add_arm(&mut spec, &format!("a{i}"), arm))
        .collect();
    spec.nodes.push(NodeSpec {
        name: "hub".into(),
        kind: NodeKind::Weld,
        ends: hub_ends,
    });
    spec
}

/// Adds one arm (named with `prefix` as in [`build_branched`]) and returns
/// the end the hub holds.
pub fn add_arm(spec: &mut Spec, prefix: &str, arm: Arm) -> (String, Side) {
    // Along the arm, the side of each segment that faces away from the hub.
    let away = if arm.hub_on_left {
        Side::Right
    } else {
        Side::Left
    };
    let toward = flip(away);
    let names: Vec<String> = (0..arm.segments.len())
        .map(|j| format!("{prefix}s{j}"))
        .collect();
    for (s, name) in arm.segments.into_iter().zip(&names) {
        spec.segments.push(named(s, name.clone()));
    }
    for j in 1..names.len() {
        spec.nodes.push(NodeSpec {
            name: format!("{prefix}w{j}"),
            kind: NodeKind::Weld,
            ends: vec![(names[j - 1].clone(), away), (names[j].clone(), toward)],
        });
    }
    let tip = names.last().expect("an arm has a segment").clone();
    match arm.body {
        None => spec.nodes.push(NodeSpec {
            name: format!("{prefix}end"),
            kind: arm.outer.kind(),
            ends: vec![(tip, away)],
        }),
        Some((gap, body, far)) => {
            let bnames: Vec<String> = (0..body.len()).map(|j| format!("{prefix}b{j}")).collect();
            for (s, name) in body.into_iter().zip(&bnames) {
                spec.segments.push(named(s, name.clone()));
            }
            spec.nodes.push(NodeSpec {
                name: format!("{prefix}c"),
                kind: NodeKind::Contact { gap },
                ends: vec![(tip, away), (bnames[0].clone(), toward)],
            });
            for j in 1..bnames.len() {
                spec.nodes.push(NodeSpec {
                    name: format!("{prefix}bw{j}"),
                    kind: NodeKind::Weld,
                    ends: vec![(bnames[j - 1].clone(), away), (bnames[j].clone(), toward)],
                });
            }
            let last = bnames.last().expect("a body has a segment").clone();
            spec.nodes.push(NodeSpec {
                name: format!("{prefix}far"),
                kind: far.kind(),
                ends: vec![(last, away)],
            });
        }
    }
    (names[0].clone(), toward)
}

/// Chains (mostly) and branched networks.
pub fn any_scene(p: &'static Palette) -> impl Strategy<Value = Spec> {
    prop_oneof![3 => chain_strategy(p), 1 => branched_strategy(p)]
}

// ---------------------------------------------------------------------------
// Differential comparison against the naive method.

/// The engine and the naive method agree exactly: the same transitions, the
/// same value on every line at every grid slot (so the same solution
/// everywhere, the grid holding every emission time), the same per-segment
/// maxima.
pub fn check_against_naive(
    spec: &Spec,
    sol: &Solution<BigRational>,
    budget: usize,
) -> Result<bool, TestCaseError> {
    let network = &sol.network;
    let naive = match naive::solve_naive(network, &spec.until, budget) {
        Ok(n) => n,
        Err(naive::NaiveError::TooFine { .. }) => return Ok(false),
    };
    check_lines_against_naive(sol, &naive)?;
    Ok(true)
}

/// [`check_against_naive`] on a naive solution already computed.
pub fn check_lines_against_naive(
    sol: &Solution<BigRational>,
    naive: &naive::NaiveSolution,
) -> Result<(), TestCaseError> {
    let network = &sol.network;
    let mut engine_tr = named_transitions(sol);
    engine_tr.sort();
    let mut naive_tr = naive.transitions.clone();
    naive_tr.sort();
    prop_assert_eq!(
        &engine_tr,
        &naive_tr,
        "transitions differ (naive grid h = {})",
        text(&naive.h)
    );
    for (id, seg) in network.segments() {
        let s = id.index();
        for (line, values, name) in [
            (sol.f_line(id), &naive.f[s], "f"),
            (sol.phi_line(id), &naive.phi[s], "phi"),
        ] {
            prop_assert_eq!(
                &line.initial,
                &values[0],
                "initial {} of {}",
                name,
                seg.name
            );
            for k in 0..=naive.steps {
                let t = &naive.h * int(k as i64);
                prop_assert_eq!(
                    line.at(&t),
                    naive.emitted(values, naive.cells[s], k),
                    "{} emitted by {} at t = {} (grid h = {})",
                    name,
                    seg.name,
                    text(&t),
                    text(&naive.h)
                );
            }
        }
        let e = sol.extremes(id);
        prop_assert_eq!(
            e.max_abs_strain.map(|m| m.value),
            naive.max_abs_strain[s].clone(),
            "max |strain| of {}",
            seg.name
        );
        prop_assert_eq!(
            e.max_abs_velocity.map(|m| m.value),
            naive.max_abs_velocity[s].clone(),
            "max |v| of {}",
            seg.name
        );
    }
    Ok(())
}

/// Sample points per segment of [`check_states_against_naive`].
pub const STATE_SAMPLES: usize = 48;

/// The engine's signed state — `f`, `phi`, strain, force, velocity,
/// displacement — read with `state_at` at sample points, against the same
/// quantities computed from the naive method's cells with P-000's formulas
/// (`v = f + phi`, `c eps = phi - f`, `N = Z (phi - f)` with `Z = E A / c`,
/// `u = ∫ v dt` summed over the steps), all exactly equal.
///
/// The sample points are `x = j c h` (a grid node, `0 <= j <= n` for a
/// segment of `n` cells) at `t = (k + 1/2) h` (the middle of a step,
/// `0 <= k < steps`). Every front of the naive solution is emitted at a grid
/// instant, so along either characteristic through such a point the
/// emission time, `t - x/c = (k - j + 1/2) h` or `t - (L - x)/c =
/// (k - n + j + 1/2) h`, lies strictly inside a step: the point is on no
/// front, its state is the single value of one cell on each line (`f` slot
/// `k - j`, `phi` slot `k - n + j`), and no right- or left-continuity
/// convention enters the comparison. Over each step `[m h, (m+1) h)` the
/// velocity at such an `x` is constant, so the displacement is the exact sum
/// `h Σ_{m<k} v_m + (h/2) v_k`. A strain or force of the wrong sign differs
/// wherever `phi != f`, and the generators' initial strains and velocities
/// make that most of the plane. At most [`STATE_SAMPLES`] points per
/// segment, spread over the whole `(j, k)` grid.
pub fn check_states_against_naive(
    sol: &Solution<BigRational>,
    naive: &naive::NaiveSolution,
) -> Result<(), TestCaseError> {
    let h = &naive.h;
    let half = frac(1, 2);
    for (id, seg) in sol.network.segments() {
        let s = id.index();
        let n = naive.cells[s];
        let steps = naive.steps;
        let points = (n + 1) * steps;
        let picks: Vec<usize> = if points <= STATE_SAMPLES {
            (0..points).collect()
        } else {
            (0..STATE_SAMPLES)
                .map(|i| i * points / STATE_SAMPLES)
                .collect()
        };
        // The naive cells seen at section j during step m.
        let f_at = |j: usize, m: usize| &naive.f[s][m + n - j];
        let phi_at = |j: usize, m: usize| &naive.phi[s][m + j];
        let z = &seg.modulus * &seg.area / &seg.wave_speed;
        for p in picks {
            let (j, k) = (p % (n + 1), p / (n + 1));
            let x = &seg.wave_speed * h * int(j as i64);
            let t = h * (int(k as i64) + &half);
            let (f, phi) = (f_at(j, k), phi_at(j, k));
            let velocity = f + phi;
            let mut displacement = &velocity * h * &half;
            for m in 0..k {
                displacement += (f_at(j, m) + phi_at(j, m)) * h;
            }
            let got = sol.state_at(id, &x, &t);
            let at = || format!("{} at x = {}, t = {}", seg.name, text(&x), text(&t));
            prop_assert_eq!(&got.f, f, "f of {}", at());
            prop_assert_eq!(&got.phi, phi, "phi of {}", at());
            prop_assert_eq!(&got.velocity, &velocity, "velocity of {}", at());
            prop_assert_eq!(
                &got.strain,
                &((phi - f) / &seg.wave_speed),
                "strain of {}",
                at()
            );
            prop_assert_eq!(&got.force, &(&z * (phi - f)), "force of {}", at());
            prop_assert_eq!(&got.displacement, &displacement, "displacement of {}", at());
        }
    }
    Ok(())
}

/// The larger of two optional values.
pub fn max_opt(a: Option<BigRational>, b: Option<BigRational>) -> Option<BigRational> {
    match (a, b) {
        (Some(a), Some(b)) => Some(if a.cmp(&b) == Ordering::Less { b } else { a }),
        (a, None) => a,
        (None, b) => b,
    }
}

/// `|x|`.
pub fn abs(x: &BigRational) -> BigRational {
    x.abs()
}

// ---------------------------------------------------------------------------
// Differential comparison against the lattice method.

/// The engine and the lattice method agree exactly: the same transitions and,
/// on every line, the same initial content and the same list of changes
/// `(time, value)` up to `until` (so the same solution everywhere).
pub fn check_against_lattice(
    sol: &Solution<BigRational>,
    lattice: &lattice::LatticeSolution,
) -> Result<(), TestCaseError> {
    let mut lattice_tr = lattice.transitions.clone();
    lattice_tr.sort();
    prop_assert_eq!(
        named_transitions(sol),
        lattice_tr,
        "transitions differ from the lattice method's (h = {})",
        text(&lattice.h)
    );
    for (id, seg) in sol.network.segments() {
        let s = id.index();
        for (line, record, name) in [
            (sol.f_line(id), &lattice.f[s], "f"),
            (sol.phi_line(id), &lattice.phi[s], "phi"),
        ] {
            prop_assert_eq!(
                &line.initial,
                &record.initial,
                "initial {} of {}",
                name,
                seg.name
            );
            let engine: Vec<&(BigRational, BigRational)> = line
                .emissions
                .iter()
                .filter(|(t, _)| *t <= sol.until)
                .collect();
            let lattice: Vec<&(BigRational, BigRational)> = record.changes.iter().collect();
            prop_assert_eq!(engine, lattice, "{} emitted by {}", name, seg.name);
        }
    }
    Ok(())
}

/// How a scene was compared with an independent method.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Compared {
    /// With the uniform naive grid (transitions, lines, maxima).
    Grid,
    /// With the lattice method (transitions and lines).
    Lattice,
    /// Neither method fits its budget.
    Skipped,
}

/// Compares with the uniform naive grid where it fits `budget`, else with
/// the lattice method where that fits.
pub fn check_against_grid_or_lattice(
    spec: &Spec,
    sol: &Solution<BigRational>,
    budget: usize,
) -> Result<Compared, TestCaseError> {
    if check_against_naive(spec, sol, budget)? {
        return Ok(Compared::Grid);
    }
    match lattice::solve_lattice(&sol.network, &spec.until, budget) {
        Ok(lat) => check_against_lattice(sol, &lat).map(|()| Compared::Lattice),
        Err(_) => Ok(Compared::Skipped),
    }
}
