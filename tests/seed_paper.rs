//! The seed paper (cited in the README) checked exactly.
//!
//! Example 1: striker rod1 (l1 = 1/5, A1 = 9, V0 = 1) on a stepped rod rod2
//! (l2 = 2/5, A2 = 3) + rod3 (l3 = 2/5, A3 = 1) resting on a barrier at x = 1;
//! E = c = 1, so Z = A and times are the paper's t/(l/a). Conventions
//! (P-000, P-001): v = f + phi, eps = phi - f, N = Z (phi - f).
//!
//! Each Table 1 domain is checked at a hand-chosen point inside it: in a
//! segment the right-going wave at (x, t) is the one its left end emitted at
//! t - x, the left-going one the one its right end emitted at t - (L - x)
//! (x from the segment's left end). The emission histories are derived by
//! hand in the comments (P-007 has the full derivation). "paper ok" means the
//! paper's rounded value is within +-0.005 of the exact one; "ERRATUM" means
//! it is not, see proofs/P-007-seed-paper-errata.md.

mod common;

use exactwave::engine::{SolveOptions, solve};
use exactwave::number::{BigRational, parse_exact};
use exactwave::results::{Solution, TransitionKind};
use exactwave::scene::Scene;

// Table 2's configurations and exact counts, and Fig. 6's exact times,
// shared with tests/sweep.rs.
#[path = "common/seed_table_2.rs"]
mod seed_table_2;
use seed_table_2::{CONFIGS, FIG_6_EXACT, LAMBDAS, TABLE_2_EXACT};

fn q(s: &str) -> BigRational {
    parse_exact(s).unwrap()
}

fn scene(file: &str) -> Scene {
    Scene::from_file(format!(
        "{}/examples/scenes/{file}",
        env!("CARGO_MANIFEST_DIR")
    ))
    .expect("valid seed scene")
}

fn solved(file: &str, until: &str) -> (Scene, Solution<BigRational>) {
    let sc = scene(file);
    let sol = solve::<BigRational>(&sc.network, &sc.name, &SolveOptions::until(q(until)))
        .expect("fits the budget");
    (sc, sol)
}

fn example_1() -> (Scene, Solution<BigRational>) {
    solved("seed-example-1.toml", "6")
}

/// Checks `(f, phi, eps, v)` of one segment at `(x, t)`.
fn assert_state(
    sol: &Solution<BigRational>,
    sc: &Scene,
    label: &str,
    seg: &str,
    (x, t): (&str, &str),
    f: &str,
    phi: &str,
) {
    let s = sol.state_at(sc.network.find_segment(seg).unwrap(), &q(x), &q(t));
    let (f, phi) = (q(f), q(phi));
    assert_eq!(
        (&s.f, &s.phi),
        (&f, &phi),
        "{label}: f, phi at {seg} x = {x}, t = {t}"
    );
    // c = 1: eps = phi - f, v = f + phi.
    assert_eq!(s.strain, &phi - &f, "{label}: eps");
    assert_eq!(s.velocity, &f + &phi, "{label}: v");
}

/// Every transition of Example 1 up to t = 6.
///
/// By hand (Z1 = 9, Z2 = 3, Z3 = 1):
/// - t = 0: contact closed (incoming 1/2 and 0: force (9/2)(0 - 1/2) < 0);
///   V = 2 (9/2)/12 = 3/4, so phi1 = 1/4, f2 = 3/4. The barrier sees f3 = 0:
///   zero force, it does not start closed.
/// - t = 2/5: f2 = 3/4 reaches the step: V = 2 (9/4)/4 = 9/8, f3 = 9/8,
///   phi2 = 3/8. f1 = 1/4 (tail reflection) reaches the contact, phi2 = 0
///   there still: V = 3/8, phi1 = 1/8, f2 = 3/8.
/// - t = 4/5: f3 = 9/8 reaches the barrier with zero gap and closing rate
///   -9/4: collision. At the contact f1 = 1/8 (tail reflection of 1/8) and
///   phi2 = 3/8 arrive together: closed force (9/2)(3/8 - 1/8) > 0:
///   separation, gap rate 2 (3/8 - 1/8) = 1/2.
/// - t = 6/5: phi2 = 3/16 arrives (step at 4/5: V = 2 (9/8)/4 = 9/16, phi2 =
///   9/16 - 3/8): rate 2 (3/16 - 1/8) = 1/8. Gap 1/2 * 2/5 = 1/5.
/// - t = 8/5: phi2 = -3/8 arrives (step at 6/5: f2 = 3/8 and phi3 = -9/8, V =
///   0): rate 2 (-3/8 - 1/8) = -1, gap 1/5 + 1/8 * 2/5 = 1/4. Nothing else
///   reaches the contact before 8/5 + 1/4 (next: 2), so the second collision
///   is at 8/5 + 1/4 = 37/20 exactly.
/// - t = 14/5: f1 = -25/64 and phi2 = -9/64 (see P-007): force
///   (9/2)(-9/64 + 25/64) > 0, separation.
/// - 77/20, 289/70, 17/4: the barrier lets go, is hit again and lets go
///   again (cross-checked with the independent solver of P-007).
#[test]
fn example_1_transitions_are_exact() {
    let (sc, sol) = example_1();
    let got: Vec<(BigRational, String, TransitionKind)> = sol
        .transitions
        .iter()
        .map(|t| (t.time.clone(), sc.network.node(t.node).name.clone(), t.kind))
        .collect();
    use TransitionKind::{Collision as C, Separation as S};
    let want = vec![
        (q("0"), "contact", C),
        (q("4/5"), "barrier", C),
        (q("4/5"), "contact", S),
        // Paper: 1.84 -- ERRATUM (P-007, rounded amplitudes carried forward).
        (q("37/20"), "contact", C),
        // Paper: 2.8 -- paper ok.
        (q("14/5"), "contact", S),
        (q("77/20"), "barrier", S),
        (q("289/70"), "barrier", C),
        (q("17/4"), "barrier", S),
    ];
    let want: Vec<(BigRational, String, TransitionKind)> = want
        .into_iter()
        .map(|(t, n, k)| (t, n.to_string(), k))
        .collect();
    assert_eq!(got, want);
}

/// The gap narrative: delta_1 = 0.20 (paper ok), delta_2 = 0.048 (ERRATUM:
/// 1/20), delta_1 + delta_2 = 0.248 (ERRATUM: 1/4), tau_1 ~ 0.24 (ERRATUM:
/// 1/4). The gap here is computed from the displacements of the two ends.
#[test]
fn example_1_gap_between_the_rods() {
    let (sc, sol) = example_1();
    let contact = sc.network.find_node("contact").unwrap();
    let gap = |t: &str| sol.gap_at(contact, &q(t)).unwrap();
    assert_eq!(gap("4/5"), q("0"));
    // Rate 1/2 on (4/5, 6/5).
    assert_eq!(gap("1"), q("1/10"));
    assert_eq!(gap("6/5"), q("1/5"));
    // Rate 1/8 on (6/5, 8/5): delta_2 = 1/20.
    assert_eq!(gap("8/5") - gap("6/5"), q("1/20"));
    assert_eq!(gap("8/5"), q("1/4"));
    // Rate -1 on (8/5, 37/20): closes after tau_1 = 1/4.
    assert_eq!(gap("7/4"), q("1/10"));
    assert_eq!(gap("37/20"), q("0"));
    // Closed until 14/5, then opening again.
    assert_eq!(gap("2"), q("0"));
    assert_eq!(gap("14/5"), q("0"));
    // At 14/5 the ends move at 2 f1 = -25/32 and 2 phi2 = -9/32: rate 1/2.
    assert_eq!(gap("29/10"), q("1/20"));
}

/// End velocities at the contact: the paper's v1(l1) = 0.26 (ERRATUM: 1/4),
/// v2(l1) = 0.76 (ERRATUM: 3/4), 0.38 (paper ok: 3/8), -0.76 (ERRATUM:
/// -3/4), at 2.8: v1 = -0.80 (ERRATUM: -25/32), v2 = -0.28 (paper ok: -9/32).
/// Fig. 3b at t = 0.8: v = 0.26 / 0.76 / 1.13 in the three segments (1/4
/// ERRATUM, 3/4 ERRATUM, 9/8 paper ok). Fig. 5b at t = 2.9: v1 = -0.80 on
/// 0.1 < x < 0.2 (ERRATUM: -25/32) and v2 = -0.28 on 0.2 < x < 0.3 (paper ok:
/// -9/32).
#[test]
fn example_1_contact_velocities() {
    let (sc, sol) = example_1();
    let (rod1, rod2, rod3) = (
        sc.network.find_segment("rod1").unwrap(),
        sc.network.find_segment("rod2").unwrap(),
        sc.network.find_segment("rod3").unwrap(),
    );
    let v = |s, x: &str, t: &str| sol.state_at(s, &q(x), &q(t)).velocity;
    assert_eq!(v(rod1, "1/5", "1"), q("1/4"));
    assert_eq!(v(rod2, "0", "1"), q("3/4"));
    assert_eq!(v(rod2, "0", "7/5"), q("3/8"));
    assert_eq!(v(rod2, "0", "17/10"), q("-3/4"));
    assert_eq!(v(rod1, "1/5", "17/10"), q("1/4"));
    assert_eq!(v(rod1, "1/5", "14/5"), q("-25/32"));
    assert_eq!(v(rod2, "0", "14/5"), q("-9/32"));
    // Fig. 3b at t = 0.8 (off the fronts leaving the step at 4/5).
    for x in ["0", "1/10", "1/5"] {
        assert_eq!(v(rod1, x, "4/5"), q("1/4"), "rod1 x = {x}");
    }
    for x in ["0", "1/5", "39/100"] {
        assert_eq!(v(rod2, x, "4/5"), q("3/4"), "rod2 x = {x}");
    }
    for x in ["1/100", "1/5", "39/100"] {
        assert_eq!(v(rod3, x, "4/5"), q("9/8"), "rod3 x = {x}");
    }
    // Fig. 5b at 2.9.
    for x in ["11/100", "3/20", "19/100"] {
        assert_eq!(v(rod1, x, "29/10"), q("-25/32"), "rod1 x = {x}");
    }
    for x in ["1/100", "1/20", "9/100"] {
        assert_eq!(v(rod2, x, "29/10"), q("-9/32"), "rod2 x = {x}");
    }
}

/// Table 1, segment 1 (the striker). Emissions by hand: left (free) end f1:
/// 1/2, 1/4 at 1/5, 1/8 at 3/5, -1/8 at 41/20, -1/32 at 11/5, -5/32 at
/// 49/20, -25/64 at 13/5. Right end phi1: 1/2, 1/4 at 0, 1/8 at 2/5, -1/8 at
/// 37/20 (V = 2 (9/8 - 9/8)/12 = 0), -1/32 at 2 (V = 3/32), -5/32 at 9/4
/// (V = -9/32), -25/64 at 12/5 (V = -27/64), -17/64 at 53/20 (V = -27/64).
#[test]
fn table_1_segment_1_domains() {
    let (sc, sol) = example_1();
    let d = |label, x, t, f, phi| assert_state(&sol, &sc, label, "rod1", (x, t), f, phi);
    // Paper I0: 0.50 0.50 0.00 1.00 -- ok.
    d("I0", "1/20", "1/10", "1/2", "1/2");
    // I1: 0.50 0.25 -0.25 0.75 -- ok.
    d("I1", "1/10", "3/20", "1/2", "1/4");
    // I2: 0.25 0.25 0.00 0.50 -- ok.
    d("I2", "1/10", "2/5", "1/4", "1/4");
    // I3: 0.25 0.13 -0.12 0.38 -- ok (1/8, -1/8, 3/8 round either way).
    d("I3", "1/10", "11/20", "1/4", "1/8");
    // I4..I10: 0.13 0.13 0.00 0.26 -- v ERRATUM: 1/4 (0.13 + 0.13 carried).
    d("I4", "1/10", "3/4", "1/8", "1/8");
    d("I5-I10", "1/10", "3/2", "1/8", "1/8");
    // I11, I12: 0.13 -0.13 -0.26 0.00 -- eps ERRATUM: -1/4. (The narrative
    // even says eps = 0, v = -0.26 for I11: both wrong.)
    d("I11", "1/10", "2", "1/8", "-1/8");
    // I13: -0.13 -0.13 0.00 -0.26 -- v ERRATUM: -1/4.
    d("I13", "1/20", "53/25", "-1/8", "-1/8");
    // I14: 0.13 -0.03 -0.16 0.10 -- v ERRATUM: 3/32 = 0.09375.
    d("I14", "3/20", "52/25", "1/8", "-1/32");
    // I15: -0.13 -0.03 0.10 -0.16 -- eps ERRATUM: 3/32.
    d("I15", "1/10", "11/5", "-1/8", "-1/32");
    // I16: -0.03 -0.03 0.00 -0.06 -- ok (v = -1/16).
    d("I16", "1/20", "23/10", "-1/32", "-1/32");
    // I17: -0.13 -0.16 -0.03 -0.29 -- v ERRATUM: -9/32 = -0.28125.
    d("I17", "3/20", "58/25", "-1/8", "-5/32");
    // I18: -0.03 -0.16 -0.13 -0.19 -- ok (eps -1/8, v -3/16).
    d("I18", "1/10", "121/50", "-1/32", "-5/32");
    // I19: -0.16 -0.16 0.00 -0.32 -- v ERRATUM: -5/16 = -0.3125.
    d("I19", "1/50", "5/2", "-5/32", "-5/32");
    // I20: -0.03 -0.40 -0.37 -0.43 -- ERRATUM: phi -25/64, eps -23/64, v -27/64.
    d("I20", "3/20", "5/2", "-1/32", "-25/64");
    // I21: -0.16 -0.40 -0.24 -0.56 -- ERRATUM: eps -15/64, v -35/64.
    d("I21", "1/10", "13/5", "-5/32", "-25/64");
    // I22: -0.40 -0.40 0.00 -0.80 -- ERRATUM: v -25/32.
    d("I22", "1/20", "27/10", "-25/64", "-25/64");
    // I23: -0.40 -0.46 -0.06 -0.86 and I24: -0.16 -0.46 -0.30 -0.62 --
    // ERRATUM: at 53/20 f1 = -5/32 and phi2 = -3/8 reach the contact
    // together; the paper used the stale phi2 = -0.76 (P-007). Exact:
    // phi1 = -17/64, so I24 = (-5/32, -17/64; eps -7/64, v -27/64) and I23 =
    // (-25/64, -17/64; eps +1/8, v -21/32).
    d("I24", "3/20", "68/25", "-5/32", "-17/64");
    d("I23", "1/10", "14/5", "-25/64", "-17/64");
}

/// Table 1, segment 2. Emissions by hand: left (contact) end f2: 3/4 at 0,
/// 3/8 at 2/5, 3/16 at 6/5, -3/8 at 8/5, 3/8 at 37/20, 9/32 at 2, -3/32 at
/// 9/4, 21/64 at 12/5, -3/64 at 53/20. Right (step) end phi2: 0, 3/8 at 2/5,
/// 3/16 at 4/5, -3/8 at 6/5, -3/16 at 8/5, -3/4 at 2, -3/8 at 9/4, -9/64 at
/// 12/5.
#[test]
fn table_1_segment_2_domains() {
    let (sc, sol) = example_1();
    let d = |label, x, t, f, phi| assert_state(&sol, &sc, label, "rod2", (x, t), f, phi);
    // II0: 0 0 0 0 -- ok.
    d("II0", "3/10", "1/10", "0", "0");
    // II1: 0.75 0.00 -0.75 0.75 -- ok.
    d("II1", "1/10", "1/5", "3/4", "0");
    // II2: 0.38 0.00 -0.38 0.38 -- ok.
    d("II2", "1/10", "3/5", "3/8", "0");
    // II3: 0.75 0.38 -0.37 1.13 -- ok (v = 9/8).
    d("II3", "3/10", "3/5", "3/4", "3/8");
    // II4, II5: 0.38 0.38 0.00 0.76 -- v ERRATUM: 3/4.
    d("II4-II5", "1/5", "9/10", "3/8", "3/8");
    // II6, II7: 0.38 0.19 -0.19 0.57 -- v ERRATUM: 9/16 = 0.5625.
    d("II6-II7", "1/5", "6/5", "3/8", "3/16");
    // II8: 0.19 0.19 0.00 0.38 -- ok.
    d("II8", "1/20", "13/10", "3/16", "3/16");
    // II9: 0.38 -0.38 -0.76 0.00 -- eps ERRATUM: -3/4.
    d("II9", "7/20", "7/5", "3/8", "-3/8");
    // II10: 0.19 -0.38 -0.57 -0.19 -- eps ERRATUM: -9/16.
    d("II10", "1/5", "8/5", "3/16", "-3/8");
    // II11: -0.38 -0.38 0.00 -0.76 -- v ERRATUM: -3/4.
    d("II11", "1/20", "17/10", "-3/8", "-3/8");
    // II12: 0.19 -0.19 -0.38 0.00 -- ok.
    d("II12", "7/20", "9/5", "3/16", "-3/16");
    // II13: 0.39 -0.38 -0.77 0.01 -- ERRATUM: f 3/8, eps -3/4, v 0 (the
    // weld at 37/20 gives V = 0 exactly; 0.13/0.38 carried give 0.005).
    d("II13", "1/20", "48/25", "3/8", "-3/8");
    // II14: -0.38 -0.19 0.19 -0.57 -- v ERRATUM: -9/16.
    d("II14", "1/5", "48/25", "-3/8", "-3/16");
    // II15: 0.39 -0.19 -0.58 0.20 -- ERRATUM: f 3/8, eps -9/16, v 3/16.
    d("II15", "1/10", "41/20", "3/8", "-3/16");
    // II16: -0.38 -0.76 -0.38 -1.14 -- v ERRATUM: -9/8 (phi -3/4).
    d("II16", "7/20", "21/10", "-3/8", "-3/4");
    // II17: 0.29 -0.19 -0.48 0.10 -- ERRATUM: f 9/32, eps -15/32, v 3/32.
    d("II17", "1/10", "11/5", "9/32", "-3/16");
    // II18: -0.10 -0.19 -0.09 -0.29 -- ERRATUM: f -3/32 = -0.09375, v -9/32.
    d("II18", "1/50", "23/10", "-3/32", "-3/16");
    // II19: 0.39 -0.76 -1.15 -0.37 -- ERRATUM: eps -9/8 (v -3/8 ok).
    d("II19", "3/10", "9/4", "3/8", "-3/4");
    // II20: 0.29 -0.76 -1.05 -0.47 -- ERRATUM: eps -33/32 (v -15/32 ok).
    d("II20", "1/5", "23/10", "9/32", "-3/4");
    // II21: 0.39 -0.37 -0.76 0.02 -- ERRATUM: f 3/8, eps -3/4, v 0.
    d("II21", "19/50", "47/20", "3/8", "-3/8");
    // Fig. 5 / narrative at 2.8: phi2 = -0.14 -- ok (-9/64).
    d("phi2 at 2.8", "0", "14/5", "-9/64", "-9/64");
}

/// Table 1, segment 3. Emissions by hand: left (step) end f3: 9/8 at 2/5,
/// 9/16 at 4/5, 9/8 at 6/5, 9/16 at 8/5, 0 at 2, 9/8 at 9/4. Right (barrier)
/// end phi3 = -f3 delayed by 2/5 while closed: -9/8 at 4/5, -9/16 at 6/5,
/// -9/8 at 8/5, -9/16 at 2, 0 at 12/5.
#[test]
fn table_1_segment_3_domains() {
    let (sc, sol) = example_1();
    let d = |label, x, t, f, phi| assert_state(&sol, &sc, label, "rod3", (x, t), f, phi);
    d("III0", "3/10", "1/10", "0", "0");
    // III1: 1.13 0.00 -1.13 1.13 -- ok.
    d("III1", "1/5", "4/5", "9/8", "0");
    // III2: 1.13 -1.13 -2.26 0.00 -- eps ERRATUM: -9/4.
    d("III2", "7/20", "1", "9/8", "-9/8");
    // III3: 0.57 0.00 -0.57 0.57 -- ERRATUM: 9/16 = 0.5625.
    d("III3", "1/20", "9/10", "9/16", "0");
    // III4: 0.57 -1.13 -1.70 -0.56 -- ERRATUM: f 9/16, eps -27/16 (v ok).
    d("III4", "1/5", "6/5", "9/16", "-9/8");
    // III5: 1.14 -1.13 -2.27 0.01 -- ERRATUM: 9/8, -9/8, -9/4, 0.
    d("III5", "1/20", "13/10", "9/8", "-9/8");
    // III6: 0.57 -0.57 -1.14 0.00 -- ERRATUM: eps -9/8.
    d("III6", "3/10", "29/20", "9/16", "-9/16");
}

/// Extremes of Example 1 up to t = 6. The values are reached in hand-derived
/// domains: rod1 in I20 (-23/64), rod2 in II19 (-9/8), rod3 in III2 (-9/4);
/// that no other domain exceeds them is the engine's scan of all domains.
#[test]
fn example_1_extreme_strains() {
    let (sc, sol) = example_1();
    let max = |s: &str| {
        sol.extremes(sc.network.find_segment(s).unwrap())
            .max_abs_strain
            .unwrap()
            .value
    };
    assert_eq!(
        (max("rod1"), max("rod2"), max("rod3")),
        (q("23/64"), q("9/8"), q("9/4"))
    );
    // Energy is conserved exactly; the momentum changes only by the barrier's impulse.
    let e0 = sol.energy_momentum_at(&q("0"));
    let e6 = sol.energy_momentum_at(&q("6"));
    // m1 = 9/5, E0 = m1/2 = 9/10, P0 = 9/5.
    assert_eq!(
        (e0.energy.clone(), e0.momentum.clone()),
        (q("9/10"), q("9/5"))
    );
    assert_eq!(e6.energy, e0.energy);
    assert_eq!(e6.momentum, e0.momentum + sol.external_impulse(&q("6")));
}

/// Example 2 (l1 = 0.2, l2 = 0.6, l3 = 0.2, lambda = 3; Fig. 6b). By hand:
/// while phi2 = 0 at the contact the striker wave halves at each round trip
/// (f1 = 1/2, 1/4, 1/8, 1/16 at 0, 2/5, 4/5, 6/5), the force stays
/// compressive; phi2 = 3/8 (step at 3/5: V = 9/8) arrives at 6/5 against
/// f1 = 1/16: separation at T_I = 6/5 (paper 1.2, ok). f3 = 9/8 reaches the
/// barrier at 4/5: eps3 = -9/4 behind the reflection (paper eps_I = 1.08:
/// not reproduced).
#[test]
fn example_2_first_separation_and_strain() {
    let (sc, sol) = solved("seed-example-2.toml", "6/5");
    let contact = sc.network.find_node("contact").unwrap();
    let barrier = sc.network.find_node("barrier").unwrap();
    let c: Vec<BigRational> = sol
        .transitions_of(contact)
        .map(|t| t.time.clone())
        .collect();
    assert_eq!(c, vec![q("0"), q("6/5")]);
    let b: Vec<BigRational> = sol
        .transitions_of(barrier)
        .map(|t| t.time.clone())
        .collect();
    assert_eq!(b, vec![q("4/5")]);
    let rod3 = sc.network.find_segment("rod3").unwrap();
    assert_eq!(sol.extremes(rod3).max_abs_strain.unwrap().value, q("9/4"));
    let rod1 = sc.network.find_segment("rod1").unwrap();
    assert_eq!(sol.state_at(rod1, &q("1/5"), &q("6/5")).f, q("1/16"));
}

fn table_2_file(c: (&str, &str, &str), lambda: &str) -> String {
    format!(
        "seed-table2-l1_{}-l2_{}-l3_{}-lambda_{lambda}.toml",
        c.0, c.1, c.2
    )
}

/// Repeated collisions: collisions after the first, at the contact and at
/// the barrier, summed (P-000, Impact measures). Horizon 10 (the counts are the same with
/// horizon 40 in the independent solver of P-007).
fn repeated(sol: &Solution<BigRational>) -> usize {
    repeated_of(&common::named_transitions(sol))
}

/// [`repeated`] from a list of `(time, constraint name, kind)`.
fn repeated_of(transitions: &[common::NamedTransition]) -> usize {
    ["contact", "barrier"]
        .iter()
        .map(|n| {
            transitions
                .iter()
                .filter(|(_, name, kind)| name == n && *kind == TransitionKind::Collision)
                .count()
                .saturating_sub(1)
        })
        .sum()
}

/// Each of the 24 configurations, solved with no horizon, reaches a proven
/// end of impact (P-011), and its repeated collisions up to that end are
/// Table 2's exact counts (which the horizon-10 runs above found).
#[test]
fn table_2_runs_to_a_proven_end() {
    let mut wrong = Vec::new();
    for (i, c) in CONFIGS.iter().enumerate() {
        for (j, l) in LAMBDAS.iter().enumerate() {
            let sc = scene(&table_2_file(*c, l));
            let run = exactwave::engine::solve_to_the_end::<BigRational>(
                &sc.network,
                &sc.name,
                None,
                SolveOptions::DEFAULT_MAX_EVENTS,
                &(),
            );
            let got = repeated(&run.solution);
            if run.outcome != exactwave::engine::EndOutcome::Proven || got != TABLE_2_EXACT[i][j] {
                wrong.push(format!(
                    "{}: {:?}, {got} repeated collisions, expected {}",
                    table_2_file(*c, l),
                    run.outcome,
                    TABLE_2_EXACT[i][j]
                ));
            }
        }
    }
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}

/// Table 2, exact counts of repeated collisions for the 24 configurations
/// (lambda = 0.33 read as 1/3). Paper's counts in the comments; they
/// disagree in 9 of the 24 cells (P-008). This test guards that the engine
/// still gives the stored counts; `table_2_counts_from_an_independent_method`
/// recomputes them with the lattice method on every run.
#[test]
fn table_2_repeated_collision_counts() {
    let exact = TABLE_2_EXACT;
    let mut wrong = Vec::new();
    for (i, c) in CONFIGS.iter().enumerate() {
        for (j, l) in LAMBDAS.iter().enumerate() {
            let (_, sol) = solved(&table_2_file(*c, l), "10");
            let got = repeated(&sol);
            if got != exact[i][j] {
                wrong.push(format!(
                    "{}: got {got}, expected {}",
                    table_2_file(*c, l),
                    exact[i][j]
                ));
            }
        }
    }
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}

/// Independent of the engine's own gap bookkeeping: at every collision of
/// every Table 2 scene, the gap computed from the displacements of the ends
/// is exactly 0, and it is never negative at any event time.
#[test]
fn table_2_every_collision_happens_at_zero_gap() {
    let mut wrong = Vec::new();
    for c in CONFIGS {
        for l in LAMBDAS {
            let (sc, sol) = solved(&table_2_file(c, l), "10");
            for t in &sol.transitions {
                let gap = sol.gap_at(t.node, &t.time).unwrap();
                if t.kind == TransitionKind::Collision && gap != q("0") {
                    wrong.push(format!(
                        "{}: {} collision at {} with gap {gap}",
                        table_2_file(c, l),
                        sc.network.node(t.node).name,
                        t.time
                    ));
                }
                for n in ["contact", "barrier"] {
                    let g = sol
                        .gap_at(sc.network.find_node(n).unwrap(), &t.time)
                        .unwrap();
                    if g < q("0") {
                        wrong.push(format!(
                            "{}: {n} gap {g} < 0 at {}",
                            table_2_file(c, l),
                            t.time
                        ));
                    }
                }
            }
        }
    }
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}

/// Fig. 6: T_I read as the first separation at the contact, T_II as the last
/// separation of either constraint. Paper: (a) 1.2 / 6.0, (b) 1.2 / 6.0,
/// (c) 3.0 / 0.5, (d) 0.5 / 2.6, (f) 0.75 / 1.5 -- only T_I of (a), (b)
/// agree (P-008).
#[test]
fn fig_6_impact_durations() {
    let cases = FIG_6_EXACT;
    for (c, l, t1, t2) in cases {
        let (sc, sol) = solved(&table_2_file(c, l), "10");
        let contact = sc.network.find_node("contact").unwrap();
        let first = sol
            .transitions_of(contact)
            .find(|t| t.kind == TransitionKind::Separation)
            .map(|t| t.time.clone())
            .unwrap();
        let last = sol
            .transitions
            .iter()
            .rfind(|t| t.kind == TransitionKind::Separation)
            .map(|t| t.time.clone())
            .unwrap();
        assert_eq!((first, last), (q(t1), q(t2)), "{}", table_2_file(c, l));
    }
}

/// Work the lattice method may spend on one Table 2 scene (node decisions).
const TABLE_2_LATTICE_BUDGET: usize = 2_000_000;

/// Table 2's counts from an independent exact method: the deliberately
/// naive lattice method of `tests/common/lattice.rs` (P-000's rules applied
/// at every instant of a grid grown by a shifted lattice at each off-grid
/// closing; no fronts, queue or scheduled closures) solves each
/// configuration to t = 10. Its repeated collisions are the stored counts,
/// and the engine's run agrees with it event for event and on every line's
/// every emission (P-008).
#[test]
fn table_2_counts_from_an_independent_method() {
    let mut wrong = Vec::new();
    let cells = (0..CONFIGS.len()).flat_map(|i| (0..LAMBDAS.len()).map(move |j| (i, j)));
    for (i, j) in cells {
        let file = table_2_file(CONFIGS[i], LAMBDAS[j]);
        let (sc, sol) = solved(&file, "10");
        let lattice = common::lattice::solve_lattice(&sc.network, &q("10"), TABLE_2_LATTICE_BUDGET)
            .unwrap_or_else(|e| panic!("{file}: the lattice method gave up: {e:?}"));
        let mut transitions = lattice.transitions.clone();
        transitions.sort();
        let got = repeated_of(&transitions);
        if std::env::var_os("EXACTWAVE_SHOW_LATTICE").is_some() {
            println!(
                "{file}: {} instants, {got} repeated",
                lattice.instants.len()
            );
        }
        if got != TABLE_2_EXACT[i][j] {
            wrong.push(format!(
                "{file}: the lattice method counts {got}, stored {}",
                TABLE_2_EXACT[i][j]
            ));
        }
        if let Err(e) = common::check_against_lattice(&sol, &lattice) {
            wrong.push(format!("{file}: {e}"));
        }
    }
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}

/// The lattice method on Example 1, against the hand derivation (P-007):
/// contact collision at 0, separation at 4/5, collision at 37/20,
/// separation at 14/5; barrier collision at 4/5, separation at 77/20,
/// collision at 289/70 (off the travel-time lattice of step 1/5, so it
/// needs a shifted lattice), separation at 17/4.
#[test]
fn lattice_method_reproduces_example_1_by_hand() {
    let (sc, _) = example_1();
    let lattice = common::lattice::solve_lattice(&sc.network, &q("5"), 100_000).unwrap();
    let times = |name: &str| -> Vec<BigRational> {
        lattice
            .transitions
            .iter()
            .filter(|(_, n, _)| n == name)
            .map(|(t, _, _)| t.clone())
            .collect()
    };
    assert_eq!(times("contact"), [q("0"), q("4/5"), q("37/20"), q("14/5")]);
    assert_eq!(
        times("barrier"),
        [q("4/5"), q("77/20"), q("289/70"), q("17/4")]
    );
    assert!(lattice.instants.contains(&q("289/70")));
}
