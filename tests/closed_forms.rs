//! Classic closed forms of longitudinal impact, checked with exact equality.
//!
//! Conventions (P-000, P-001): `v = f + phi`, `c eps = phi - f`,
//! `N = Z (phi - f)` with tension > 0, `Z = E A / c`, `rho A = Z / c`.
//! A striker with uniform velocity `V0` and no strain has `f = phi = V0 / 2`.
//! Every expected value below is derived by hand in the comment above it.

use exactwave::engine::{SolveOptions, solve};
use exactwave::network::{End, NodeId, SegmentId, Side};
use exactwave::number::{BigRational, parse_exact};
use exactwave::results::{Solution, TransitionKind};
use exactwave::scene::Scene;

fn q(s: &str) -> BigRational {
    parse_exact(s).unwrap()
}

fn solved(toml: &str, until: &str) -> (Scene, Solution<BigRational>) {
    let scene = Scene::from_toml_str(toml, "closed_forms").expect("valid scene");
    let sol = solve::<BigRational>(&scene.network, &scene.name, &SolveOptions::until(q(until)))
        .expect("fits the budget");
    (scene, sol)
}

/// `(time, node name, kind)` of every transition, as text.
fn events(
    scene: &Scene,
    sol: &Solution<BigRational>,
) -> Vec<(BigRational, String, TransitionKind)> {
    sol.transitions
        .iter()
        .map(|t| {
            (
                t.time.clone(),
                scene.network.node(t.node).name.clone(),
                t.kind,
            )
        })
        .collect()
}

fn seg(scene: &Scene, name: &str) -> SegmentId {
    scene.network.find_segment(name).unwrap()
}

fn node(scene: &Scene, name: &str) -> NodeId {
    scene.network.find_node(name).unwrap()
}

/// A striker (free tail) hitting a second rod (free far end) through a
/// contact with zero gap.
#[allow(clippy::too_many_arguments)]
fn two_rods(
    l1: &str,
    a1: &str,
    e1: &str,
    c1: &str,
    v0: &str,
    l2: &str,
    a2: &str,
    e2: &str,
    c2: &str,
) -> String {
    format!(
        r#"
name = "two rods"
[[segment]]
name = "striker"
length = "{l1}"
area = "{a1}"
modulus = "{e1}"
wave_speed = "{c1}"
velocity = "{v0}"
[[segment]]
name = "bar"
length = "{l2}"
area = "{a2}"
modulus = "{e2}"
wave_speed = "{c2}"
[[node]]
name = "tail"
kind = "free"
ends = ["striker.left"]
[[node]]
name = "contact"
kind = "contact"
ends = ["striker.right", "bar.left"]
[[node]]
name = "far"
kind = "free"
ends = ["bar.right"]
"#
    )
}

// ---------------------------------------------------------------------------
// Equal impedances.
//
// At t = 0 the contact closes (incoming f = V0/2 from the striker, phi = 0 from
// the bar: closed force 2 Z Z/(2Z) (0 - V0/2) < 0). Weld rule: V = 2 (Z V0/2 +
// Z 0) / 2Z = V0/2, outgoing phi_1 = V - V0/2 = 0, f_2 = V0/2. The contact
// force is N = Z (phi_2 - f_2) = -Z V0/2 at the bar's left end. The striker's
// phi = 0 reflects at its free tail (f = 0) and is back at the contact at
// 2 L1/c1; then the incoming waves are f_1 = 0 and phi_2 (0 unless the bar's
// own reflection is back), so the contact force becomes 0.
// ---------------------------------------------------------------------------

/// Same material, same length: the contact lasts exactly `2L/c`, the striker
/// ends at rest and the struck rod moves off rigidly at `V0`.
#[test]
fn equal_rods_exchange_velocity_after_two_transit_times() {
    // L = 3/10, c = 5/2, E = 2, A = 3: Z = 12/5, 2L/c = 6/25. V0 = 7/4.
    let (scene, sol) = solved(
        &two_rods("0.3", "3", "2", "5/2", "7/4", "0.3", "3", "2", "5/2"),
        "1/2",
    );
    let contact = node(&scene, "contact");
    // At 2L/c the bar's reflection phi_2 = V0/2 arrives together with f_1 = 0:
    // the would-be closed force Z (V0/2 - 0) > 0, so it separates.
    assert_eq!(
        events(&scene, &sol),
        vec![
            (q("0"), "contact".to_string(), TransitionKind::Collision),
            (q("6/25"), "contact".to_string(), TransitionKind::Separation)
        ]
    );
    // Force pulse: N = -Z V0/2 = -(12/5)(7/8) = -21/10 at the bar's left end
    // while closed.
    let bar = seg(&scene, "bar");
    let striker = seg(&scene, "striker");
    for t in [q("0"), q("1/100"), q("1/10"), q("6/25") - q("1/1000")] {
        assert_eq!(sol.state_at(bar, &q("0"), &t).force, q("-21/10"), "t = {t}");
    }
    // Impulse transmitted = 21/10 * 6/25 = 63/125 = m V0 = (Z/c) L V0
    // = (24/25)(3/10)(7/4) = 63/125.
    assert_eq!(sol.transmitted_impulse(contact, &q("1/2")), q("63/125"));
    // After separation: striker at rest, bar at V0 everywhere, unstrained.
    for x in ["0", "0.1", "0.3"] {
        let s = sol.state_at(striker, &q(x), &q("1/2"));
        assert_eq!(
            (s.velocity, s.strain),
            (q("0"), q("0")),
            "striker at x = {x}"
        );
        let b = sol.state_at(bar, &q(x), &q("0.25"));
        assert_eq!((b.velocity, b.strain), (q("7/4"), q("0")), "bar at x = {x}");
    }
    // The gap opens at rate V0 - 0 after 6/25.
    assert_eq!(
        sol.gap_at(contact, &q("1/2")),
        Some(q("7/4") * (q("1/2") - q("6/25")))
    );
}

/// Equal impedance but different materials (`E`, `c`, `A` all differ) and
/// equal transit times: still no reflection at the contact and a clean
/// velocity exchange at `2 L1 / c1`.
#[test]
fn equal_impedance_different_materials_exchange_velocity() {
    // Striker: E = 1, c = 1, A = 2 -> Z = 2, L = 1/2, tau = 1/2.
    // Bar:     E = 4, c = 2, A = 1 -> Z = 2, L = 1,   tau = 1/2.
    let (scene, sol) = solved(
        &two_rods("1/2", "2", "1", "1", "1", "1", "1", "4", "2"),
        "2",
    );
    assert_eq!(
        events(&scene, &sol),
        vec![
            (q("0"), "contact".to_string(), TransitionKind::Collision),
            (q("1"), "contact".to_string(), TransitionKind::Separation)
        ]
    );
    let bar = seg(&scene, "bar");
    // While closed, N = -Z V0/2 = -1; bar strain -V0/(2 c2) = -1/4.
    let s = sol.state_at(bar, &q("1/4"), &q("1/2"));
    assert_eq!(
        (s.force, s.strain, s.velocity),
        (q("-1"), q("-1/4"), q("1/2"))
    );
    // After separation (t in (1, 3/2) before the next reflection matters), the bar
    // moves at V0 with zero strain.
    let s = sol.state_at(bar, &q("1/2"), &q("5/4"));
    assert_eq!((s.velocity, s.strain), (q("1"), q("0")));
    let s = sol.state_at(seg(&scene, "striker"), &q("1/4"), &q("5/4"));
    assert_eq!((s.velocity, s.strain), (q("0"), q("0")));
    // Energy: (1/2) m V0^2 with m = rho A L = (Z/c) L = 1 -> 1/2, conserved.
    assert_eq!(sol.energy_momentum_at(&q("0")).energy, q("1/2"));
    assert_eq!(sol.energy_momentum_at(&q("2")).energy, q("1/2"));
    assert_eq!(sol.energy_momentum_at(&q("2")).momentum, q("1"));
}

/// Equal impedance, bar longer in transit time: the force is `-Z V0/2` for
/// exactly `2 L1/c1` and then exactly 0, but the ends keep touching (zero
/// force keeps a contact closed, P-000) until the bar's reflection returns
/// at `2 L2/c2`.
#[test]
fn equal_impedance_force_lasts_two_striker_transits_then_ties_at_zero() {
    // Striker as above (Z = 2, tau = 1/2); bar E = 4, c = 2, A = 1, L = 3 (tau = 3/2).
    let (scene, sol) = solved(
        &two_rods("1/2", "2", "1", "1", "1", "3", "1", "4", "2"),
        "4",
    );
    let contact = node(&scene, "contact");
    assert_eq!(
        events(&scene, &sol),
        vec![
            (q("0"), "contact".to_string(), TransitionKind::Collision),
            (q("3"), "contact".to_string(), TransitionKind::Separation)
        ]
    );
    let bar = seg(&scene, "bar");
    assert_eq!(sol.state_at(bar, &q("0"), &q("999/1000")).force, q("-1"));
    // From t = 1 on: f_1 = 0 and phi_2 = 0 meet at the contact, V = 0, N = 0.
    for t in ["1", "2", "2999/1000"] {
        let s = sol.state_at(bar, &q("0"), &q(t));
        assert_eq!((s.force, s.velocity), (q("0"), q("0")), "t = {t}");
    }
    // The impulse is the whole momentum of the striker: (Z/c) L V0 = 1.
    assert_eq!(sol.transmitted_impulse(contact, &q("4")), q("1"));
    // The striker is at rest from t = 1 on.
    let s = sol.state_at(seg(&scene, "striker"), &q("1/4"), &q("3"));
    assert_eq!((s.velocity, s.strain), (q("0"), q("0")));
}

// ---------------------------------------------------------------------------
// A rod against a rigid barrier.
//
// Rod moving at V0 toward the wall: f = phi = V0/2. At t = 0 the barrier's
// closed force at a right end is -2 Z w = -Z V0 < 0: it closes; out phi = -w =
// -V0/2, so behind the front v = 0 and c eps = phi - f = -V0. The front
// reflects at the free tail at L/c (f = phi = -V0/2) and is back at 2L/c with
// w = -V0/2: closed force +Z V0 > 0, so the barrier opens exactly at 2L/c and
// the rod leaves with v = 2 (-V0/2) = -V0 everywhere, unstrained.
// ---------------------------------------------------------------------------

fn rod_on_wall(wall_side: &str, v0: &str) -> String {
    let (tail, wall) = if wall_side == "right" {
        ("left", "right")
    } else {
        ("right", "left")
    };
    format!(
        r#"
name = "rod on a wall"
[[segment]]
name = "rod"
length = "5/7"
area = "3/2"
modulus = "6"
wave_speed = "5"
velocity = "{v0}"
[[node]]
name = "tail"
kind = "free"
ends = ["rod.{tail}"]
[[node]]
name = "wall"
kind = "barrier"
ends = ["rod.{wall}"]
"#
    )
}

#[test]
fn rod_on_a_rigid_barrier_rebounds_with_minus_v0_after_two_transits() {
    // L = 5/7, c = 5: 2L/c = 2/7. Z = E A / c = 9/5. V0 = 3.
    let (scene, sol) = solved(&rod_on_wall("right", "3"), "1");
    let wall = node(&scene, "wall");
    assert_eq!(
        events(&scene, &sol),
        vec![
            (q("0"), "wall".to_string(), TransitionKind::Collision),
            (q("2/7"), "wall".to_string(), TransitionKind::Separation)
        ]
    );
    let rod = seg(&scene, "rod");
    let end = End {
        segment: rod,
        side: Side::Right,
    };
    // While closed: N = -Z V0 = -27/5 at the wall, eps = -V0/c = -3/5.
    let s = sol.end_state(end, &q("1/7"));
    assert_eq!(
        (s.force, s.strain, s.velocity),
        (q("-27/5"), q("-3/5"), q("0"))
    );
    // After: v = -V0 everywhere, no strain.
    for x in ["0", "1/7", "5/7"] {
        let s = sol.state_at(rod, &q(x), &q("1/2"));
        assert_eq!((s.velocity, s.strain), (q("-3"), q("0")), "x = {x}");
    }
    // Momentum: m = (Z/c) L = (9/25)(5/7) = 9/35; from m V0 = 27/35 to -27/35.
    // The wall's impulse is -2 m V0 = -54/35 = N (2L/c) = -27/5 * 2/7.
    let em0 = sol.energy_momentum_at(&q("0"));
    let em1 = sol.energy_momentum_at(&q("1"));
    assert_eq!(
        (em0.momentum.clone(), em1.momentum.clone()),
        (q("27/35"), q("-27/35"))
    );
    assert_eq!(sol.external_impulse(&q("1")), q("-54/35"));
    // Energy (1/2) m V0^2 = 81/70, conserved.
    assert_eq!((em0.energy, em1.energy), (q("81/70"), q("81/70")));
    // The gap grows at V0 after 2/7 (dg/dt = -v at a right end).
    assert_eq!(
        sol.gap_at(wall, &q("1")),
        Some(q("3") * (q("1") - q("2/7")))
    );
}

#[test]
fn rod_on_a_left_barrier_mirrors_the_right_one() {
    // Same rod moving left at -3 onto a wall on its left end.
    let (scene, sol) = solved(&rod_on_wall("left", "-3"), "1");
    let wall = node(&scene, "wall");
    assert_eq!(
        events(&scene, &sol),
        vec![
            (q("0"), "wall".to_string(), TransitionKind::Collision),
            (q("2/7"), "wall".to_string(), TransitionKind::Separation)
        ]
    );
    let rod = seg(&scene, "rod");
    let s = sol.end_state(
        End {
            segment: rod,
            side: Side::Left,
        },
        &q("1/7"),
    );
    assert_eq!(
        (s.force, s.strain, s.velocity),
        (q("-27/5"), q("-3/5"), q("0"))
    );
    let s = sol.state_at(rod, &q("3/7"), &q("1/2"));
    assert_eq!((s.velocity, s.strain), (q("3"), q("0")));
    assert_eq!(sol.external_impulse(&q("1")), q("54/35"));
    // dg/dt = +v at a left end: 3 (1 - 2/7).
    assert_eq!(sol.gap_at(wall, &q("1")), Some(q("15/7")));
}

// ---------------------------------------------------------------------------
// A short striker on a long bar of higher impedance (Z1 < Z2), different
// materials. At t = 0: V = 2 Z1 (V0/2) / (Z1 + Z2) = Z1 V0/(Z1 + Z2); the bar
// carries f_2 = V, so N = Z2 (0 - V) = -Z1 Z2 V0/(Z1 + Z2). The striker carries
// phi_1 = V - V0/2 = r V0/2 with r = (Z1 - Z2)/(Z1 + Z2) < 0. That wave reflects
// at the free tail and is back at 2 L1/c1 as f_1 = r V0/2, while the bar's far
// end reflection is still away (2 L2/c2 > 2 L1/c1): the would-be closed force
// is stiffness * (0 - r V0/2) > 0, so the contact opens at exactly 2 L1/c1.
// The striker then moves rigidly at r V0. Transmitted momentum fraction
// (1 - r) = 2 Z2/(Z1 + Z2), transmitted energy fraction 1 - r^2 =
// 4 Z1 Z2/(Z1 + Z2)^2.
// ---------------------------------------------------------------------------

#[test]
fn short_striker_on_a_stiffer_long_bar_closed_forms() {
    // Striker: L1 = 1/3, A1 = 1, E1 = 2, c1 = 1 -> Z1 = 2, m1 = Z1 L1/c1 = 2/3.
    // Bar: L2 = 5, A2 = 3, E2 = 3, c2 = 3/2 -> Z2 = 6; 2 L2/c2 = 20/3.
    // V0 = 1: V = 2/8 = 1/4, N = -12/8 = -3/2, r = -1/2, duration 2/3.
    let (scene, sol) = solved(
        &two_rods("1/3", "1", "2", "1", "1", "5", "3", "3", "3/2"),
        "1",
    );
    let contact = node(&scene, "contact");
    assert_eq!(
        events(&scene, &sol),
        vec![
            (q("0"), "contact".to_string(), TransitionKind::Collision),
            (q("2/3"), "contact".to_string(), TransitionKind::Separation)
        ]
    );
    let (striker, bar) = (seg(&scene, "striker"), seg(&scene, "bar"));
    // Force pulse height at the contact, for the whole duration.
    for t in [q("0"), q("1/3"), q("2/3") - q("1/1000")] {
        assert_eq!(sol.state_at(bar, &q("0"), &t).force, q("-3/2"), "t = {t}");
    }
    assert_eq!(sol.state_at(bar, &q("0"), &q("2/3")).force, q("0"));
    // Inside the bar the pulse: v = 1/4, eps = -V/c2 = -1/6, length c2 (2/3) = 1.
    // At t = 1 it occupies (c2 (1 - 2/3), c2) = (1/2, 3/2).
    let s = sol.state_at(bar, &q("1"), &q("1"));
    assert_eq!((s.velocity, s.strain), (q("1/4"), q("-1/6")));
    assert_eq!(sol.state_at(bar, &q("1/4"), &q("1")).velocity, q("0"));
    assert_eq!(sol.state_at(bar, &q("2"), &q("1")).velocity, q("0"));
    // The striker rebounds rigidly at r V0 = -1/2.
    for x in ["0", "1/6", "1/3"] {
        let s = sol.state_at(striker, &q(x), &q("1"));
        assert_eq!((s.velocity, s.strain), (q("-1/2"), q("0")), "x = {x}");
    }
    // Momentum: transmitted impulse = |N| 2L1/c1 = 1 = m1 V0 (1 - r) = (2/3)(3/2).
    let p0 = q("2/3");
    let transmitted = sol.transmitted_impulse(contact, &q("1"));
    assert_eq!(transmitted, q("1"));
    assert_eq!(&transmitted / &p0, q("2") * q("6") / q("8"));
    // Energy: E0 = (1/2) m1 V0^2 = 1/3; the striker keeps (1/2) m1 (r V0)^2 =
    // 1/12; the bar gets 1/4 = E0 * 4 Z1 Z2/(Z1 + Z2)^2 = (1/3)(48/64).
    let e0 = sol.energy_momentum_at(&q("0")).energy;
    assert_eq!(e0, q("1/3"));
    let total = sol.energy_momentum_at(&q("1"));
    assert_eq!(total.energy, e0);
    assert_eq!(total.momentum, p0);
    let striker_energy = q("1/2") * &p0 * q("1/4");
    assert_eq!(
        (total.energy - striker_energy) / &e0,
        q("4") * q("2") * q("6") / q("64")
    );
    // The impulse computed from the bar's own pulse, rho2 A2 * V * length
    // = (Z2/c2) (1/4) 1 = 1, agrees.
    assert_eq!(q("6") / q("3/2") * q("1/4") * q("1"), transmitted);
}

/// A heavier striker (Z1 = 3 Z2) on a long bar: the contact force decays in a
/// staircase, the striker wave bouncing between its free tail and the
/// contact: after k round trips the incident wave is f_k = V0/2 * r^k with
/// r = (Z1 - Z2)/(Z1 + Z2) = 1/2 and the contact force
/// N_k = -Z1 Z2 V0 r^k/(Z1 + Z2) -- it never turns tensile, so the contact
/// stays closed until the bar's far-end reflection comes back at 2 L2/c2.
#[test]
fn heavy_striker_staircase_until_the_bar_reflection_returns() {
    // Z1 = 3 (A1 = 3), Z2 = 1, c = 1, L1 = 1/4 (round trip 1/2), L2 = 2 (back at 4).
    let (scene, sol) = solved(
        &two_rods("1/4", "3", "1", "1", "1", "2", "1", "1", "1"),
        "9/2",
    );
    let bar = seg(&scene, "bar");
    // N_0 = -3/4 on (0, 1/2), then -3/8, -3/16, ...; V_k = Z1 V0 r^k/(Z1+Z2) = (3/4) 2^-k.
    let mut expected_force = q("-3/4");
    for k in 0..8 {
        let t = q("1/2") * BigRational::from_integer(k.into()) + q("1/4");
        assert_eq!(
            sol.state_at(bar, &q("0"), &t).force,
            expected_force,
            "k = {k}"
        );
        expected_force /= q("2");
    }
    // At t = 4 the bar's reflection arrives: phi_2 = f_2(emitted at 0) = 3/4 against
    // f_1 = (1/2) 2^-8 = 1/512: tensile, separation at exactly 4.
    let contact = node(&scene, "contact");
    let times: Vec<BigRational> = sol
        .transitions_of(contact)
        .map(|t| t.time.clone())
        .collect();
    assert_eq!(times, vec![q("0"), q("4")]);
}

/// A pre-compressed free-free-like bar (free left end, a wall at distance 2
/// beyond its right end): eps = -1, v = 0 gives f = 1/2, phi = -1/2. At t = 0
/// the free right end emits phi = 1/2, so it moves at +1 toward the wall;
/// at t = 1 the left end's reflection f = -1/2 arrives and it moves at -1;
/// at t = 2 at +1 again, and so on (c = L = 1). Its displacement is the
/// triangle wave 0, 1, 0, 1, ... at t = 0, 1, 2, 3, so the gap 2 - u is 2 at
/// even and 1 at odd times: it never closes. (The gap closure scheduled at
/// t = 0 for t = 2 must not fire after the rate turned positive at t = 1.)
#[test]
fn prestrained_bar_never_reaches_a_distant_wall() {
    let toml = r#"
name = "pre-compressed bar"
[[segment]]
name = "bar"
length = "1"
area = "1"
strain = "-1"
[[node]]
name = "tail"
kind = "free"
ends = ["bar.left"]
[[node]]
name = "wall"
kind = "barrier"
ends = ["bar.right"]
gap = "2"
"#;
    let (scene, sol) = solved(toml, "6");
    let wall = node(&scene, "wall");
    assert_eq!(events(&scene, &sol), vec![]);
    for (t, g) in [
        ("0", "2"),
        ("1/2", "3/2"),
        ("1", "1"),
        ("3/2", "3/2"),
        ("2", "2"),
        ("3", "1"),
        ("6", "2"),
    ] {
        assert_eq!(sol.gap_at(wall, &q(t)), Some(q(g)), "t = {t}");
    }
}

/// The guard of P-005: a run that would need more events than its budget
/// stops with an error instead of running on. The bar on the wall needs
/// two events (the front arrivals at 1/7 and 2/7) to reach t = 1.
#[test]
fn event_budget_stops_a_run() {
    let scene = Scene::from_toml_str(&rod_on_wall("right", "3"), "budget").unwrap();
    let options = SolveOptions::until(q("1")).with_max_events(1);
    let err = solve::<BigRational>(&scene.network, &scene.name, &options).unwrap_err();
    assert!(
        matches!(
            err,
            exactwave::engine::SolveError::EventBudget { limit: 1, .. }
        ),
        "{err}"
    );
    // With the default budget the same run completes.
    assert!(
        solve::<BigRational>(&scene.network, &scene.name, &SolveOptions::until(q("1"))).is_ok()
    );
}
