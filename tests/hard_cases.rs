//! Hard cases (issue 3): one named test per case, each asserting the exact
//! answer derived by hand in its comments, then cross-checked against the
//! independent naive method (`tests/common/naive.rs`) and the balance and
//! Signorini checks.
//!
//! Conventions (P-000): `f` right-going, `phi` left-going, `v = f + phi`,
//! `c eps = phi - f`, `N = Z (phi - f)`; a free end emits what arrives, a
//! fixed end its negative; a weld emits `V - w_k` with
//! `V = 2 sum(Z w) / sum(Z)`. Every rod below has `E = c = 1`, so `Z = A`
//! and `tau = L`.

mod common;

use common::*;
use exactwave::network::{End, NodeKind, Side};
use exactwave::number::BigRational;
use exactwave::results::{Solution, TransitionKind};
use num_bigint::BigInt;

use TransitionKind::{Collision, Separation};

fn solve(spec: &Spec) -> Solution<BigRational> {
    spec.solve().unwrap_or_else(|e| panic!("{e}"))
}

/// The transitions as `(time, constraint, kind)`.
fn transitions(sol: &Solution<BigRational>) -> Vec<(BigRational, String, TransitionKind)> {
    named_transitions(sol)
}

fn tr(time: &str, node: &str, kind: TransitionKind) -> (BigRational, String, TransitionKind) {
    (q(time), node.to_string(), kind)
}

fn end(sol: &Solution<BigRational>, segment: &str, side: Side) -> End {
    End {
        segment: sol.network.find_segment(segment).expect("segment"),
        side,
    }
}

fn gap(sol: &Solution<BigRational>, node: &str, t: &str) -> BigRational {
    sol.gap_at(sol.network.find_node(node).expect("node"), &q(t))
        .expect("a constraint")
}

/// Energy, momentum and Signorini checks, and exact agreement with the
/// naive method (which must fit its budget).
fn cross_check(spec: &Spec, sol: &Solution<BigRational>) {
    check_energy(sol).unwrap();
    check_momentum(sol).unwrap();
    check_signorini(sol).unwrap();
    assert!(
        check_against_naive(spec, sol, 2_000_000).unwrap(),
        "the naive method must fit its budget"
    );
}

/// Two prestressed bars welded at x = 1, A = [0, 1] (Z = 1, eps = -1/2) and
/// B = [1, 2] (Z = 2, eps = -1/4): the same force N = -1/2 on both sides, so
/// the weld is in equilibrium at t = 0. Both outer ends are free.
fn prestressed_pair(joint: NodeKind) -> Spec {
    let mut spec = Spec::new("prestressed pair", q("3/2"));
    spec.seg(segment("A", "1", "1", "0", "-1/2"))
        .seg(segment("B", "1", "2", "0", "-1/4"));
    spec.node("tail", NodeKind::Free, &["A.left"]);
    spec.node("joint", joint, &["A.right", "B.left"]);
    spec.node("head", NodeKind::Free, &["B.right"]);
    spec
}

/// A: f = (v - eps)/2 = 1/4, phi = -1/4. B: f = 1/8, phi = -1/8.
/// t = 0: the weld sees w_A = 1/4, w_B = -1/8, V = 2 (1/4 - 2/8) / 3 = 0:
/// it emits phi_A = -1/4 and f_B = 1/8, i.e. nothing changes. The free ends
/// emit the relief fronts f_A = phi_A = -1/4 and phi_B = f_B = 1/8, which
/// reach the weld together at t = 1: w_A = -1/4, w_B = 1/8, so
/// V = 2 (-1/4 + 2/8) / 3 = 0, phi_A = 1/4, f_B = -1/8.
/// After t = 1 at the weld: A has v = 0, eps = 1/4 + 1/4 = 1/2, N = 1/2;
/// B has v = 0, eps = 1/8 + 1/8 = 1/4, N = 2/4 = 1/2 — balanced.
/// Taking A's front alone first (w_B still -1/8) would give V = -1/3 instead.
#[test]
fn fronts_from_both_sides_at_once_are_applied_together() {
    let spec = prestressed_pair(NodeKind::Weld);
    let sol = solve(&spec);
    let a = sol.end_state(end(&sol, "A", Side::Right), &q("1"));
    let b = sol.end_state(end(&sol, "B", Side::Left), &q("1"));
    assert_eq!(
        (a.velocity, a.strain, a.force),
        (q("0"), q("1/2"), q("1/2"))
    );
    assert_eq!(
        (b.velocity, b.strain, b.force),
        (q("0"), q("1/4"), q("1/2"))
    );
    // Exactly one front on each side of the weld, at t = 1.
    let (ia, ib) = (
        sol.network.find_segment("A").unwrap(),
        sol.network.find_segment("B").unwrap(),
    );
    assert_eq!(sol.phi_line(ia).emissions, vec![(q("1"), q("1/4"))]);
    assert_eq!(sol.f_line(ib).emissions, vec![(q("1"), q("-1/8"))]);
    assert!(sol.transitions.is_empty());
    cross_check(&spec, &sol);
}

/// The same pair held by a contact with zero gap: closed at t = 0 (the
/// closed force is N = -1/2 < 0), a collision at 0. At t = 1 both relief
/// fronts arrive; the closed force would be +1/2 (tension, as above), so it
/// separates at exactly t = 1. Open, each end emits what arrives, which is
/// what it already emitted: no front leaves the contact at all. Afterwards
/// A moves at v = 2 w_A = -1/2, B at 2 w_B = 1/4, so the gap opens at
/// 3/4 per unit time: gap(3/2) = 3/8, and momentum 1 (-1/2) + 2 (1/4) = 0.
#[test]
fn simultaneous_relief_fronts_open_a_prestressed_contact_exactly_once() {
    let spec = prestressed_pair(NodeKind::Contact { gap: q("0") });
    let sol = solve(&spec);
    assert_eq!(
        transitions(&sol),
        vec![tr("0", "joint", Collision), tr("1", "joint", Separation)]
    );
    assert_eq!(gap(&sol, "joint", "1"), q("0"));
    assert_eq!(gap(&sol, "joint", "3/2"), q("3/8"));
    let (ia, ib) = (
        sol.network.find_segment("A").unwrap(),
        sol.network.find_segment("B").unwrap(),
    );
    assert!(sol.phi_line(ia).emissions.is_empty());
    assert!(sol.f_line(ib).emissions.is_empty());
    assert_eq!(sol.energy_momentum_at(&q("3/2")).momentum, q("0"));
    cross_check(&spec, &sol);
}

/// Equal impedances: A = [0, 1] at v = 1 hits B = [1, 3] (length 2) at rest;
/// free outer ends, zero gap.
/// t = 0: closed force Z_eff (w_B - w_A) = 1 (0 - 1/2) < 0: collision.
/// V = 1/2, so phi_A = 0 and f_B = 1/2 (compression -1/2 on both sides).
/// t = 1: A's front reaches its free end and returns as f_A = 0.
/// t = 2: it reaches the contact: w_A = 0, and w_B = 0 still (B's front is
/// only now at B's far end). The closed force is exactly 0: the contact
/// stays closed (MODEL: zero force keeps it closed), A is at rest and
/// unstressed, B's left end emits f_B = 0 (the tail of its pulse).
/// t = 4: B's reflected pulse phi_B = 1/2 arrives: force 1 (1/2 - 0) > 0,
/// separation at exactly 4 — not at 2, where the force first vanished.
/// Then B's left end moves at 2 w_B: 1 on [4, 6), 0 on [6, 8), 1 on [8, 10),
/// while A rests: gap(6) = 2, gap(8) = 2, gap(10) = 4.
#[test]
fn equal_rods_keep_touching_at_zero_force_until_tension() {
    let mut spec = Spec::new("equal rods", q("10"));
    spec.seg(segment("A", "1", "1", "1", "0"))
        .seg(segment("B", "2", "1", "0", "0"));
    spec.node("tail", NodeKind::Free, &["A.left"]);
    spec.node(
        "contact",
        NodeKind::Contact { gap: q("0") },
        &["A.right", "B.left"],
    );
    spec.node("head", NodeKind::Free, &["B.right"]);
    let sol = solve(&spec);
    assert_eq!(
        transitions(&sol),
        vec![
            tr("0", "contact", Collision),
            tr("4", "contact", Separation)
        ]
    );
    let a_right = end(&sol, "A", Side::Right);
    for t in ["2", "3", "7/2"] {
        let s = sol.end_state(a_right, &q(t));
        assert_eq!(
            (s.force, s.velocity),
            (q("0"), q("0")),
            "zero force, at rest, at t = {t}"
        );
        assert_eq!(gap(&sol, "contact", t), q("0"));
    }
    let a = sol.network.find_segment("A").unwrap();
    let mid = sol.state_at(a, &q("1/2"), &q("5"));
    assert_eq!((mid.velocity, mid.strain), (q("0"), q("0")));
    for (t, g) in [("5", "1"), ("6", "2"), ("8", "2"), ("10", "4")] {
        assert_eq!(gap(&sol, "contact", t), q(g), "gap at t = {t}");
    }
    // A: |eps| = 1/2 during the impact, |v| = 1 before it; B: |eps| = 1/2,
    // |v| = 1 once its pulse has reflected from the free end.
    let m = maxima(&sol);
    assert_eq!(m["A"], (Some(q("1/2")), Some(q("1"))));
    assert_eq!(m["B"], (Some(q("1/2")), Some(q("1"))));
    cross_check(&spec, &sol);
}

/// A rod on a barrier (zero gap, wall at x = 1): A1 = [0, 1/2] at rest,
/// A2 = [1/2, 1] moving at v = 1 onto the wall; free left end.
/// t = 0: barrier closed force -2 Z w = -2 (1/2) < 0: collision, it emits
/// phi = -1/2. The weld (equal Z) emits phi_A1 = 1/2 and f_A2 = 0.
/// t = 1/2: that f_A2 = 0 front — zero strain, zero velocity behind it in
/// the sense that it carries w = 0 — reaches the closed barrier: force
/// exactly 0, so it stays closed (no separation), emitting phi = 0.
/// t = 1: nothing new arrives at the barrier (the weld re-emitted f_A2 = 0);
/// it still carries zero force at zero velocity.
/// t = 3/2: the weld's t = 1 emission f_A2 = 1/2 arrives: force -1 < 0, the
/// barrier pushes again, still closed. Had zero force opened it, there
/// would be a separation at 1/2 and a second collision at 3/2.
#[test]
fn zero_strain_front_keeps_a_closed_barrier_closed() {
    let mut spec = Spec::new("zero strain front", q("3/2"));
    spec.seg(segment("A1", "1/2", "1", "0", "0"))
        .seg(segment("A2", "1/2", "1", "1", "0"));
    spec.node("tail", NodeKind::Free, &["A1.left"]);
    spec.node("weld", NodeKind::Weld, &["A1.right", "A2.left"]);
    spec.node("wall", NodeKind::Barrier { gap: q("0") }, &["A2.right"]);
    let sol = solve(&spec);
    assert_eq!(transitions(&sol), vec![tr("0", "wall", Collision)]);
    let wall_end = end(&sol, "A2", Side::Right);
    for t in ["1/2", "1", "5/4"] {
        let s = sol.end_state(wall_end, &q(t));
        assert_eq!(
            (s.force, s.velocity, s.strain),
            (q("0"), q("0"), q("0")),
            "t = {t}"
        );
    }
    let s = sol.end_state(wall_end, &q("3/2"));
    assert_eq!((s.force, s.velocity), (q("-1"), q("0")));
    assert_eq!(gap(&sol, "wall", "1"), q("0"));
    cross_check(&spec, &sol);
}

/// Rod [0, 1], free left end, barrier at gap 1/2 beyond its right end;
/// v = 1/4, eps = -1/4, so f = 1/4, phi = 0.
/// t = 0: the left end emits f = phi = 0; the right end (open, free) emits
/// phi = 1/4 and moves at 2 w = 1/2: the gap closes at rate 1/2 and reaches
/// 0 at t = 1, exactly when the f = 0 front arrives: the rate is then 0.
/// A gap that reaches 0 with rate >= 0 is a touch: no collision. On [1, 2)
/// the end rests against the wall (gap 0, rate 0).
/// t = 2: f = 1/4 arrives again (the left end turned the phi = 1/4 from
/// t = 0 into f = 1/4 at t = 1): rate -1/2 < 0 at zero gap: collision at 2.
#[test]
fn grazing_touch_is_not_a_collision() {
    let spec = grazing_rod(q("3/2"));
    let sol = solve(&spec);
    assert!(
        sol.transitions.is_empty(),
        "a touch at t = 1 is not a collision: {:?}",
        transitions(&sol)
    );
    for (t, g) in [("1/2", "1/4"), ("1", "0"), ("5/4", "0"), ("3/2", "0")] {
        assert_eq!(gap(&sol, "wall", t), q(g), "gap at t = {t}");
    }
    let s = sol.end_state(end(&sol, "rod", Side::Right), &q("1"));
    assert_eq!((s.velocity, s.force), (q("0"), q("0")));
    cross_check(&spec, &sol);
}

fn grazing_rod(until: BigRational) -> Spec {
    let mut spec = Spec::new("grazing", until);
    spec.seg(segment("rod", "1", "1", "1/4", "-1/4"));
    spec.node("tail", NodeKind::Free, &["rod.left"]);
    spec.node("wall", NodeKind::Barrier { gap: q("1/2") }, &["rod.right"]);
    spec
}

/// The grazing rod continued: collision at 2 (incoming w = 1/4, closed force
/// -1/2); it emits phi = -1/4. At t = 3 the left end's t = 2 emission f = 0
/// arrives (zero force: stays closed); at t = 4 f = -1/4 arrives (the
/// barrier's phi = -1/4 reflected at the free end): force +1/2, separation.
/// With `until` = 2 the collision at exactly 2 is included; just before, it
/// is not.
#[test]
fn event_exactly_at_until_is_included() {
    let at = solve(&grazing_rod(q("2")));
    assert_eq!(transitions(&at), vec![tr("2", "wall", Collision)]);
    let before = solve(&grazing_rod(q("1999999999/1000000000")));
    assert!(before.transitions.is_empty());
    let spec = grazing_rod(q("4"));
    let sol = solve(&spec);
    assert_eq!(
        transitions(&sol),
        vec![tr("2", "wall", Collision), tr("4", "wall", Separation)]
    );
    assert_eq!(
        sol.end_state(end(&sol, "rod", Side::Right), &q("3")).force,
        q("0")
    );
    assert_eq!(
        sol.end_state(end(&sol, "rod", Side::Right), &q("5/2"))
            .force,
        q("-1/2")
    );
    cross_check(&spec, &sol);

    // A bar at v = 1 on a wall at zero gap: in contact for exactly 2 L / c.
    let mut bar = Spec::new("bar", q("2"));
    bar.seg(segment("bar", "1", "1", "1", "0"));
    bar.node("tail", NodeKind::Free, &["bar.left"]);
    bar.node("wall", NodeKind::Barrier { gap: q("0") }, &["bar.right"]);
    let sol = solve(&bar);
    assert_eq!(
        transitions(&sol),
        vec![tr("0", "wall", Collision), tr("2", "wall", Separation)]
    );
    let short = solve(&bar.with_until(q("1999/1000")));
    assert_eq!(transitions(&short), vec![tr("0", "wall", Collision)]);
}

/// Rod [0, 1] at rest, prestrained eps = -1 (f = 1/2, phi = -1/2), free
/// left end, barrier at gap 1. t = 0: the right end (open) emits phi = 1/2
/// and moves at 2 w = 1: the gap closes at t = 1, exactly when the relief
/// front f = -1/2 from the left end arrives and reverses the end (rate +1).
/// The gap is 0 at t = 1 with rate > 0: no collision. It reopens to 1 at
/// t = 2, where f = 1/2 arrives again (rate -1) and closes at t = 3 exactly
/// when f = -1/2 arrives again: the rod touches the wall every 2 units and
/// never collides.
#[test]
fn closing_instant_coinciding_with_a_reversing_arrival_is_no_collision() {
    let mut spec = Spec::new("reversing", q("4"));
    spec.seg(segment("rod", "1", "1", "0", "-1"));
    spec.node("tail", NodeKind::Free, &["rod.left"]);
    spec.node("wall", NodeKind::Barrier { gap: q("1") }, &["rod.right"]);
    let sol = solve(&spec);
    assert!(sol.transitions.is_empty(), "{:?}", transitions(&sol));
    for (t, g) in [
        ("1/2", "1/2"),
        ("1", "0"),
        ("3/2", "1/2"),
        ("2", "1"),
        ("3", "0"),
        ("4", "1"),
    ] {
        assert_eq!(gap(&sol, "wall", t), q(g), "gap at t = {t}");
    }
    cross_check(&spec, &sol);
}

/// S1 = [0, 1/2] with f = 1/4, phi = 0 (v = 1/4, eps = -1/4), S2 = [1/2, 1]
/// with f = 1/2, phi = 0 (v = 1/2, eps = -1/2); free left end; barrier at
/// gap 1/2. The open right end moves at 2 (1/2) = 1: closing at t = 1/2,
/// exactly when S1's f = 1/4 (transmitted by the equal-Z weld at t = 0)
/// arrives. After the arrival the rate is -1/2 < 0: collision at 1/2, with
/// the closed force from the *updated* wave, N = -2 (1/4) = -1/2 (the stale
/// one would give -1). At t = 1 the left end's relief f = 0 arrives: zero
/// force, still closed.
#[test]
fn closing_instant_coinciding_with_an_arrival_uses_the_updated_waves() {
    let mut spec = Spec::new("closing on an arrival", q("1"));
    spec.seg(segment("S1", "1/2", "1", "1/4", "-1/4"))
        .seg(segment("S2", "1/2", "1", "1/2", "-1/2"));
    spec.node("tail", NodeKind::Free, &["S1.left"]);
    spec.node("weld", NodeKind::Weld, &["S1.right", "S2.left"]);
    spec.node("wall", NodeKind::Barrier { gap: q("1/2") }, &["S2.right"]);
    let sol = solve(&spec);
    assert_eq!(transitions(&sol), vec![tr("1/2", "wall", Collision)]);
    let e = end(&sol, "S2", Side::Right);
    assert_eq!(sol.end_state(e, &q("1/2")).force, q("-1/2"));
    assert_eq!(sol.end_state(e, &q("1")).force, q("0"));
    assert_eq!(gap(&sol, "wall", "1/4"), q("1/4"));
    cross_check(&spec, &sol);
}

/// A rod [0, 1] on a barrier at zero gap, free left end, phi = 0 everywhere
/// and f chosen so that the wave arriving at the wall is (f at x = 1 - t):
/// 1/2 on [0, 1/2), -1/2 on [1/2, 1/2 + 1/2000), 1/2 on [1/2 + 1/2000, 1),
/// then 0 (the left end's relief). Segments S1 = [0, 999/2000] (f = 1/2,
/// v = 1/2, eps = -1/2), S2 of length 1/2000 (f = -1/2, v = -1/2,
/// eps = 1/2), S3 = [1/2, 1] (f = 1/2); equal Z, so the welds only transmit.
/// t = 0: closed force -2 (1/2) < 0: collision. t = 1/2: w = -1/2, closed
/// force +1: separation; open rate -2 w = 1. t = 1/2 + 1/2000: w = 1/2, gap
/// 1/2000, rate -1: it closes at 1/2 + 2/2000 = 501/1000: collision. The
/// separation lasts exactly 1/1000 l/a. t = 1: w = 0, zero force, closed.
#[test]
fn micro_separation_lasting_a_thousandth_is_resolved_exactly() {
    let mut spec = Spec::new("micro separation", q("1"));
    spec.seg(segment("S1", "999/2000", "1", "1/2", "-1/2"))
        .seg(segment("S2", "1/2000", "1", "-1/2", "1/2"))
        .seg(segment("S3", "1/2", "1", "1/2", "-1/2"));
    spec.node("tail", NodeKind::Free, &["S1.left"]);
    spec.node("w12", NodeKind::Weld, &["S1.right", "S2.left"]);
    spec.node("w23", NodeKind::Weld, &["S2.right", "S3.left"]);
    spec.node("wall", NodeKind::Barrier { gap: q("0") }, &["S3.right"]);
    let sol = solve(&spec);
    assert_eq!(
        transitions(&sol),
        vec![
            tr("0", "wall", Collision),
            tr("1/2", "wall", Separation),
            tr("501/1000", "wall", Collision)
        ]
    );
    assert_eq!(gap(&sol, "wall", "2001/4000"), q("1/4000"));
    assert_eq!(gap(&sol, "wall", "1001/2000"), q("1/2000"));
    assert_eq!(gap(&sol, "wall", "501/1000"), q("0"));
    let e = end(&sol, "S3", Side::Right);
    assert_eq!(sol.end_state(e, &q("1001/2000")).force, q("0"));
    assert_eq!(sol.end_state(e, &q("501/1000")).force, q("-1"));
    assert_eq!(sol.end_state(e, &q("1")).force, q("0"));
    cross_check(&spec, &sol);
}

/// A cavity ringing down: A = [0, 1] (Z = 1) at v = 1, fixed left end,
/// welded to B (Z = 2, length 1000, at rest; its far end is free and never
/// heard from before t = 2000). At the weld a wave w_A meets w_B = 0:
/// reflected R w_A with R = (1 - 2)/(1 + 2) = -1/3, transmitted
/// (1 + R) w_A = (2/3) w_A. Let f_n be the f arriving at the weld during
/// [n, n+1): f_0 = 1/2 (initial), f_1 = -1/2 (the fixed end's t = 0
/// reflection of phi = 1/2), and f_{n+2} = -R f_n = f_n / 3 (reflected at
/// the weld, then at the fixed end). So f_n = (-1)^n (1/2) 3^-floor(n/2) and
/// B's left end moves at (2/3) f_n = (-1)^n 3^-(floor(n/2) + 1) during
/// [n, n+1). At t = 60, A holds f = f_60 = 3^-30 / 2 (emitted by the fixed
/// end during [59, 60)) and phi = R f_59 = 3^-30 / 2: v = 3^-30, eps = 0.
/// Energy stays 1/2 (the initial kinetic energy), of which A holds
/// 2 (3^-30 / 2)^2 = 3^-60 / 2 at t = 60.
#[test]
fn long_horizon_ring_down_has_exact_powers_of_three() {
    let mut spec = Spec::new("ring down", q("60"));
    spec.seg(segment("A", "1", "1", "1", "0"))
        .seg(segment("B", "1000", "2", "0", "0"));
    spec.node("fixed", NodeKind::Fixed, &["A.left"]);
    spec.node("weld", NodeKind::Weld, &["A.right", "B.left"]);
    spec.node("far", NodeKind::Free, &["B.right"]);
    let sol = solve(&spec);
    let (a, b) = (
        sol.network.find_segment("A").unwrap(),
        sol.network.find_segment("B").unwrap(),
    );
    let three = BigInt::from(3);
    let pow3 = |k: u32| BigRational::from_integer(three.pow(k));
    for n in 0..60u32 {
        let sign = if n % 2 == 0 { q("1") } else { q("-1") };
        let expected = sign / pow3(n / 2 + 1);
        let t = int(n as i64) + q("1/2");
        assert_eq!(
            sol.state_at(b, &q("0"), &t).velocity,
            expected,
            "B's left end during [{n}, {})",
            n + 1
        );
    }
    assert_eq!(
        sol.f_line(b).emissions.len(),
        61,
        "the weld emits into B at every integer time 0..=60"
    );
    let s = sol.state_at(a, &q("1/2"), &q("60"));
    assert_eq!(
        (s.velocity, s.strain),
        (BigRational::from_integer(1.into()) / pow3(30), q("0"))
    );
    assert_eq!(sol.energy_momentum_at(&q("60")).energy, q("1/2"));
    let in_a = {
        let fa = sol.state_at(a, &q("1/2"), &q("60"));
        &fa.f * &fa.f + &fa.phi * &fa.phi
    };
    assert_eq!(in_a, q("1/2") / pow3(60));
    assert!(sol.transitions.is_empty());
    cross_check(&spec, &sol);
}

/// A 40-segment horn: h0..h39, each of length 1/40, areas 40, 39, …, 1,
/// free far end, struck at t = 0 by a striker of area 40 (same Z as h0) at
/// v = 1 through a contact at zero gap. The head front enters h0 with
/// f = 1/2 (V = 1/2) and crosses weld k (Z_k = 40 - k into Z_k+1 = 39 - k)
/// with transmission 2 Z_k / (Z_k + Z_k+1), nothing having come back yet.
/// Any other wave reaching h39 is at least 2/40 behind the head, so at
/// x = 1/80 of h39 and t = 1 (emission time 79/80, within 1/40 of the head's
/// 39/40) the state is the head front alone, with phi still 0:
/// v = (1/2) prod_k 2 Z_k / (Z_k + Z_k+1) = -eps.
#[test]
fn forty_segment_horn_transmits_the_head_front_exactly() {
    let mut spec = Spec::new("horn", q("5/4"));
    spec.seg(segment("striker", "1/2", "40", "1", "0"));
    for k in 0..40 {
        spec.seg(segment(
            &format!("h{k}"),
            "1/40",
            &(40 - k).to_string(),
            "0",
            "0",
        ));
    }
    spec.node("tail", NodeKind::Free, &["striker.left"]);
    spec.node(
        "contact",
        NodeKind::Contact { gap: q("0") },
        &["striker.right", "h0.left"],
    );
    for k in 0..39 {
        spec.node(
            &format!("w{k}"),
            NodeKind::Weld,
            &[&format!("h{k}.right"), &format!("h{}.left", k + 1)],
        );
    }
    spec.node("tip", NodeKind::Free, &["h39.right"]);
    let sol = solve(&spec);
    let mut head = q("1/2");
    for k in 0..39i64 {
        head = head * int(2 * (40 - k)) / int((40 - k) + (39 - k));
    }
    let h39 = sol.network.find_segment("h39").unwrap();
    let s = sol.state_at(h39, &q("1/80"), &q("1"));
    assert_eq!((s.velocity, s.strain), (head.clone(), -head));
    assert_eq!(transitions(&sol)[0], tr("0", "contact", Collision));
    cross_check(&spec, &sol);
}

/// A weld of three ends: A (Z = 1) at v = 1 into B (Z = 2) and C (Z = 3) at
/// rest, all of length 1, free outer ends. t = 0: w = (1/2, 0, 0),
/// V = 2 (1/2) / 6 = 1/6: A reflects phi_A = 1/6 - 1/2 = -1/3, B and C get
/// f = 1/6. So at t = 1/4, x = 1/8 of B and of C (behind their fronts):
/// v = 1/6, eps = -1/6; at x = 7/8 of A (behind its reflected front, ahead
/// of anything from its free end): v = 1/2 - 1/3 = 1/6,
/// eps = -1/3 - 1/2 = -5/6.
#[test]
fn three_end_weld_splits_a_front_by_impedance() {
    let mut spec = Spec::new("three ends", q("3"));
    spec.seg(segment("A", "1", "1", "1", "0"))
        .seg(segment("B", "1", "2", "0", "0"))
        .seg(segment("C", "1", "3", "0", "0"));
    spec.node("a", NodeKind::Free, &["A.left"]);
    spec.node("hub", NodeKind::Weld, &["A.right", "B.left", "C.left"]);
    spec.node("b", NodeKind::Free, &["B.right"]);
    spec.node("c", NodeKind::Free, &["C.right"]);
    let sol = solve(&spec);
    let seg = |n: &str| sol.network.find_segment(n).unwrap();
    let b = sol.state_at(seg("B"), &q("1/8"), &q("1/4"));
    assert_eq!((b.velocity, b.strain), (q("1/6"), q("-1/6")));
    let c = sol.state_at(seg("C"), &q("1/8"), &q("1/4"));
    assert_eq!((c.velocity, c.strain), (q("1/6"), q("-1/6")));
    let a = sol.state_at(seg("A"), &q("7/8"), &q("1/4"));
    assert_eq!((a.velocity, a.strain), (q("1/6"), q("-5/6")));
    cross_check(&spec, &sol);
}

/// Bodies touching at zero gap with zero force start open: two rods at
/// rest (no transition at all), and two rods moving together at v = 1
/// (rate 0: they touch forever, gap 0, no collision).
#[test]
fn touching_without_force_starts_open_and_stays_touching() {
    for v in ["0", "1"] {
        let mut spec = Spec::new("touching", q("3"));
        spec.seg(segment("A", "1", "1", v, "0"))
            .seg(segment("B", "1", "2", v, "0"));
        spec.node("tail", NodeKind::Free, &["A.left"]);
        spec.node(
            "contact",
            NodeKind::Contact { gap: q("0") },
            &["A.right", "B.left"],
        );
        spec.node("head", NodeKind::Free, &["B.right"]);
        let sol = solve(&spec);
        assert!(
            sol.transitions.is_empty(),
            "v = {v}: {:?}",
            transitions(&sol)
        );
        assert_eq!(gap(&sol, "contact", "3"), q("0"));
        assert_eq!(sol.stats.fronts, 0, "uniform motion emits no front");
        cross_check(&spec, &sol);
    }
}

/// The seed's own slip on a simultaneous arrival (P-007). In Example 1, at
/// t = 53/20 two fronts reach the closed contact together: `f1 = -5/32` from
/// the striker's tail and `phi2 = -3/8` from the step. Applied together
/// (P-000, Switching rules), the contact moves at `V = 2 (9 (-5/32) + 3 (-3/8)) / 12 =
/// -27/64` and emits `phi1 = V - f1 = -17/64` and `f2 = V - phi2 = -3/64`.
/// The paper's domains I23/I24 carry `phi = -0.46` and `v = -0.62`, the
/// values of a decision taken with a stale `phi2 = -0.76`: the two arrivals
/// taken in sequence.
#[test]
fn seed_simultaneous_arrival_at_53_20_is_one_decision() {
    let scene = exactwave::scene::Scene::seed_example_1();
    let sol = exactwave::engine::solve::<BigRational>(
        &scene.network,
        &scene.name,
        &exactwave::engine::SolveOptions::until(q("6")),
    )
    .unwrap();
    let t = q("53/20");
    let striker = sol.end_state(end(&sol, "rod1", Side::Right), &t);
    let struck = sol.end_state(end(&sol, "rod2", Side::Left), &t);
    assert_eq!(
        (striker.f.clone(), striker.phi.clone()),
        (q("-5/32"), q("-17/64"))
    );
    assert_eq!(
        (struck.f.clone(), struck.phi.clone()),
        (q("-3/64"), q("-3/8"))
    );
    assert_eq!(striker.velocity, q("-27/64"));
    assert_eq!(struck.velocity, q("-27/64"));
    // Just before, the contact saw f1 = -1/32 and phi2 = -3/4.
    let before = sol.end_state(end(&sol, "rod2", Side::Left), &q("263/100"));
    assert_eq!(before.phi, q("-3/4"));
    // Taken in sequence, the tail's front alone against that stale phi2
    // gives V = 2 (9 (-5/32) + 3 (-3/4)) / 12 = -39/64 and phi1 = -29/64
    // (-0.45; the paper prints -0.46 and v = -0.62 from rounded inputs),
    // which is not the state of the x-t plane.
    let stale_v = (q("9") * q("-5/32") + q("3") * before.phi.clone()) * q("2") / q("12");
    assert_eq!(stale_v, q("-39/64"));
    assert_ne!(&stale_v - q("-5/32"), striker.phi);
}
