//! The end-of-impact certificate and solving without a horizon (P-011):
//! hand-derived cases, the cases where the certificate must wait or never
//! holds, and a property: a certified end is never followed by a collision
//! in a longer run.

mod common;

use common::{Spec, WILD, any_scene, on_scene, q};
use exactwave::engine::{EndOutcome, SolveOptions, solve, solve_to_the_end};
use exactwave::network::NodeId;
use exactwave::number::{BigRational, Number, SmallRational};
use exactwave::render::Report;
use exactwave::results::{ImpactMeasures, Solution, TransitionKind, Verdict};
use exactwave::scene::Scene;
use exactwave::sweep::{PointStatus, SweepOptions, Template, solve_point};
use proptest::prelude::*;
use proptest::test_runner::Config;
use proptest::test_runner::TestCaseError;

const BUDGET: u64 = 1_000_000;

fn scene(toml: &str) -> Scene {
    Scene::from_toml_str(toml, "test").expect("valid scene")
}

fn to_the_end(sc: &Scene) -> exactwave::engine::EndRun<BigRational> {
    solve_to_the_end::<BigRational>(&sc.network, &sc.name, None, BUDGET, &())
}

fn verdict_of(run: &exactwave::engine::EndRun<BigRational>, node: NodeId) -> Verdict<BigRational> {
    run.end
        .certificate
        .as_ref()
        .expect("a certificate")
        .constraints
        .iter()
        .find(|c| c.node == node)
        .expect("the constraint")
        .verdict
        .clone()
}

/// A bar (L = E = A = c = 1, free left end) at velocity `v` toward a rigid
/// wall `gap` away from its right end.
fn bar_toward_a_wall(v: &str, gap: &str) -> Scene {
    scene(&format!(
        r#"
        [[segment]]
        name = "bar"
        length = "1"
        area = "1"
        velocity = "{v}"
        [[node]]
        name = "tail"
        kind = "free"
        ends = ["bar.left"]
        [[node]]
        name = "wall"
        kind = "barrier"
        ends = ["bar.right"]
        gap = "{gap}"
        "#
    ))
}

/// A bar (L = 1, v = 1, E = A = c = 1) on a rigid wall: in contact for
/// exactly 2 L / c, then it leaves at v = -1, unstrained (B = 0). At t0 = 2
/// its mean displacement is ∫_0^2 (1 - t) dt = 0 (momentum falls linearly
/// from 1 to -1), so the rigid gap is 0 and opens at rate 1: the bound `t -
/// 2` is positive for every t > 2; the certified time is the first
/// multiple of 10^-6 after 2.
#[test]
fn a_bar_rebounding_off_a_barrier_ends_at_its_separation() {
    let sc = bar_toward_a_wall("1", "0");
    let run = to_the_end(&sc);
    assert_eq!(run.outcome, EndOutcome::Proven);
    assert_eq!(run.end.last_transition, Some(q("2")));
    let wall = sc.network.find_node("wall").unwrap();
    let c = &run.end.certificate.as_ref().unwrap().constraints[0];
    assert_eq!(
        (c.rigid_gap.clone(), c.opening_rate.clone()),
        (q("0"), q("1"))
    );
    assert_eq!(c.vibration_squared, vec![q("0")]);
    assert_eq!(
        verdict_of(&run, wall),
        Verdict::OpenFrom {
            from: q("2.000001")
        }
    );
}

/// Regression: a body in rigid flight makes no event until it arrives, and
/// the run to the end once stopped on "no event in the last doubling"
/// before the collision. The bar (L = E = A = c = 1) flies at v = 1/96
/// toward a wall 1/2 away: it touches at t = (1/2) / (1/96) = 48, leaves
/// after 2 L / c at 50 with v = -1/96 and no strain, and is certified open
/// from the first multiple of 10^-6 after 50.
#[test]
fn a_slow_flight_toward_a_wall_is_waited_for() {
    let sc = bar_toward_a_wall("1/96", "1/2");
    let run = to_the_end(&sc);
    assert_eq!(run.outcome, EndOutcome::Proven, "{:?}", run.stopped);
    let times: Vec<BigRational> = run
        .solution
        .transitions
        .iter()
        .map(|t| t.time.clone())
        .collect();
    assert_eq!(times, vec![q("48"), q("50")]);
    let wall = sc.network.find_node("wall").unwrap();
    assert_eq!(
        verdict_of(&run, wall),
        Verdict::OpenFrom {
            from: q("50.000001")
        }
    );
}

/// Equal impedances, striker L = 1 at v = 1 on a bar L = 2 at rest (E = A
/// = c = 1). At t = 2 the striker's wave is back: the striker is at rest
/// and unstrained (B = 0); the bar's left end stays at rest, at zero force,
/// until the reflection from its free far end returns at 2 L2 = 4, where
/// the contact opens. The bar carries P = 1, M = 2, V = 1/2, E = 1/2,
/// E_int = 1/2 - 1/4 = 1/4. The bar's contact end is the end of a uniform
/// rod: its compliance is L / (3 E A) = 2/3 (P-011-end-weights), so
/// B^2 = 2 (1/4) (2/3) = 1/3 (the whole-body bound would be
/// 2 (1/4) (2/1) = 1). Mean displacements at 4: striker ∫_0^2 (1 - t/2) dt
/// = 1, bar ∫_0^2 (t/2) dt / 2 + (1/2) 2 = 3/2, so the rigid gap is 1/2,
/// opening at 1/2. The bound 1/2 + (t - 4)/2 - sqrt(1/3) is positive only
/// for t > 3 + 2/sqrt(3) = 4.15470053...: the end (4) is proven only by a
/// run that reaches past it, from the next multiple of 10^-6, 4.154701
/// (with the whole-body bound it was t > 5).
#[test]
fn two_bars_separating_slowly_the_certificate_waits() {
    let sc = two_bars();
    let run = to_the_end(&sc);
    assert_eq!(run.outcome, EndOutcome::Proven);
    assert_eq!(run.end.last_transition, Some(q("4")));
    let contact = sc.network.find_node("contact").unwrap();
    let c = &run.end.certificate.as_ref().unwrap().constraints[0];
    assert_eq!(
        (c.rigid_gap.clone(), c.opening_rate.clone()),
        (q("1/2"), q("1/2"))
    );
    assert_eq!(c.vibration_squared, vec![q("0"), q("1/3")]);
    assert_eq!(
        verdict_of(&run, contact),
        Verdict::OpenFrom {
            from: q("4.154701")
        }
    );
    assert!(run.solution.until >= q("4.154701"));
    // A horizon of 4.1 is past the separation but not past 4.1547: not
    // proven.
    let short =
        solve_to_the_end::<BigRational>(&sc.network, &sc.name, Some(&q("4.1")), BUDGET, &());
    assert_eq!(short.outcome, EndOutcome::NotProven);
    assert_eq!(short.solution.until, q("4.1"));
}

/// The seed's Example 1: the contact separates at 4/5 and the striker comes
/// back at 37/20; the barrier closes at 4/5 and opens for good at 17/4. A
/// run to 1 is not proven (the barrier is closed), and the run to the end
/// goes through the second collision to the proven end at 17/4.
#[test]
fn a_body_that_comes_back_is_waited_for() {
    let sc = Scene::seed_example_1();
    let early = solve::<BigRational>(&sc.network, &sc.name, &SolveOptions::until(q("1"))).unwrap();
    let end = early.end_of_impact();
    assert!(!end.proven && end.certificate.is_none());
    let run = to_the_end(&sc);
    assert_eq!(run.outcome, EndOutcome::Proven);
    assert_eq!(run.end.last_transition, Some(q("17/4")));
    let contact = sc.network.find_node("contact").unwrap();
    let times: Vec<BigRational> = run
        .solution
        .transitions_of(contact)
        .map(|t| t.time.clone())
        .collect();
    assert_eq!(times, [q("0"), q("4/5"), q("37/20"), q("14/5")]);
}

/// A bar at rest touching a wall (gap 0, no force): rigid gap 0, opening
/// rate 0, no internal energy. It stays touching for ever: the impact
/// never ends, and the run says so instead of running out its budget.
#[test]
fn a_body_resting_on_a_barrier_never_ends() {
    let sc = scene(
        r#"
        [[segment]]
        name = "bar"
        length = "1"
        area = "1"
        [[node]]
        name = "tail"
        kind = "free"
        ends = ["bar.left"]
        [[node]]
        name = "wall"
        kind = "barrier"
        ends = ["bar.right"]
        "#,
    );
    let run = to_the_end(&sc);
    assert_eq!(run.outcome, EndOutcome::Never);
    assert!(!run.end.proven);
    let wall = sc.network.find_node("wall").unwrap();
    assert_eq!(verdict_of(&run, wall), Verdict::Resting);
    assert!(run.stopped.is_none());
}

/// After a certified end (at `end`), no constraint collides in a run to
/// `until`.
fn no_collision_after<T: Number>(sol: &Solution<T>, end: &T) -> Result<(), String> {
    match sol
        .transitions
        .iter()
        .find(|t| t.kind == TransitionKind::Collision && t.time.total_cmp(end).is_gt())
    {
        Some(t) => Err(format!(
            "collision of {} at {} after the certified end {}",
            sol.network.node(t.node).name,
            t.time.exact_text(),
            end.exact_text()
        )),
        None => Ok(()),
    }
}

/// Each end's bound against the whole-body bound of P-000: never above it,
/// and never a later certified time (P-011-end-weights). With no
/// constraint closed, a constraint the whole-body bounds certify is
/// certified by the end weights too.
fn check_end_weights<T: Number>(
    sc: &Scene,
    cert: &exactwave::results::Certificate<T>,
) -> Result<(), TestCaseError> {
    let closed = cert
        .constraints
        .iter()
        .any(|c| c.verdict == Verdict::Closed);
    for c in &cert.constraints {
        let whole: Vec<T> = sc
            .network
            .node(c.node)
            .ends
            .iter()
            .map(|e| {
                cert.bodies
                    .iter()
                    .find(|b| b.body.segments.contains(&e.segment))
                    .expect("the end's body")
                    .vibration_squared
                    .clone()
            })
            .collect();
        for (end, body) in c.vibration_squared.iter().zip(&whole) {
            prop_assert!(end.total_cmp(body).is_le(), "end B^2 above the body's");
        }
        if let Verdict::OpenFrom { from: old } = c.verdict_with(&cert.at, &whole) {
            match &c.verdict {
                Verdict::OpenFrom { from } => prop_assert!(
                    from.total_cmp(&old).is_le(),
                    "certified from {} with the end weights, {} without",
                    from.exact_text(),
                    old.exact_text()
                ),
                v => prop_assert!(
                    closed,
                    "not certified ({v:?}) though the body bounds certify"
                ),
            }
        }
    }
    Ok(())
}

fn check_certified_end<T: Number>(spec: &Spec) -> Result<(), TestCaseError> {
    let sc = spec.scene();
    let run = solve_to_the_end::<T>(&sc.network, &sc.name, None, 3_000, &());
    if let Some(cert) = &run.end.certificate {
        check_end_weights(&sc, cert)?;
    }
    if run.outcome == EndOutcome::NotProven {
        return Ok(()); // nothing claimed
    }
    let end = run.end.last_transition.clone().unwrap_or_else(T::zero);
    let certified = run
        .end
        .needs_until()
        .unwrap_or_else(|| run.solution.until.clone())
        .to_rational();
    for k in ["2", "4"] {
        let until = &certified * q(k) + q("1");
        let options = SolveOptions::until(until).with_max_events(20_000);
        // A longer run that exceeds the budget checks what it solved.
        let longer = match solve::<T>(&sc.network, &sc.name, &options) {
            Ok(s) => s,
            Err(e) => e
                .into_partial()
                .expect("a budget stop keeps its partial solution"),
        };
        no_collision_after(&longer, &end).map_err(TestCaseError::fail)?;
        if run.outcome == EndOutcome::Never {
            prop_assert!(
                longer
                    .transitions
                    .iter()
                    .all(|t| t.time.total_cmp(&end).is_le())
            );
        }
    }
    Ok(())
}

/// The certificate read off the state at `until` is the one evaluated at
/// the last transition itself (P-011-until), exactly.
fn check_certificate_from_until<T: Number>(spec: &Spec) -> Result<(), TestCaseError> {
    let sc = spec.scene();
    // Run to the end: most runs then stop with a certificate.
    let run = solve_to_the_end::<T>(&sc.network, &sc.name, None, 3_000, &());
    let sol = &run.solution;
    let from_until =
        sol.end_of_impact_with(&sol.bodies_at(&sol.until), &sol.impulses_at(&sol.until));
    // Whichever side the run's own end was read at, it is the same.
    prop_assert_eq!(&from_until, &run.end);
    let Some(cert) = &from_until.certificate else {
        return Ok(()); // a constraint closed at the horizon, or a load
    };
    let t0 = run.end.last_transition.clone().unwrap_or_else(T::zero);
    prop_assert!(sol.until.total_cmp(&t0).is_ge());
    prop_assert_eq!(cert, &sol.end_of_impact_certificate(&t0));
    Ok(())
}

/// The end of impact does not depend on the unit of time: with every
/// length, gap and the horizon times `k` (the times scale with them;
/// velocities and strains stay) the run to the end has the same outcome
/// and its last transition at the scaled time (P-011-round). It did not:
/// certified times were rounded up on an absolute grid of `10^-6`, past the
/// horizon of a run in seconds of rods a few micrometres long.
fn check_unit_free<T: Number>(spec: &Spec, k: &str) -> Result<(), TestCaseError> {
    let k = q(k);
    let (sc, small) = (spec.scene(), spec.scaled_lengths(&k).scene());
    let run = solve_to_the_end::<T>(&sc.network, &sc.name, None, 3_000, &());
    let scaled = solve_to_the_end::<T>(&small.network, &small.name, None, 3_000, &());
    if run.stopped.is_some() || scaled.stopped.is_some() {
        // The budget (or a load, which no run certifies).
        return Ok(());
    }
    prop_assert_eq!(run.outcome, scaled.outcome);
    let last =
        |r: &exactwave::engine::EndRun<T>| r.end.last_transition.as_ref().map(|t| t.to_rational());
    prop_assert_eq!(last(&run).map(|t| t * &k), last(&scaled));
    Ok(())
}

fn config() -> Config {
    let cases = std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(16);
    Config {
        cases,
        failure_persistence: None,
        ..Config::default()
    }
}

proptest! {
    #![proptest_config(config())]

    /// Whenever the certificate proves the end (or that it never comes),
    /// solving further, to 2x and 4x the certified time, shows no later
    /// collision (P-011-certificate); each end's bound is at most the
    /// whole body's and certifies no later (P-011-end-weights).
    /// The outcome and the last transition of a run to the end do not
    /// depend on the unit of time (P-011-round).
    #[test]
    fn the_end_of_impact_does_not_depend_on_the_unit_of_time(
        spec in any_scene(&WILD),
        k in proptest::sample::select(vec!["1/1000000000", "1/1000", "1000"]),
    ) {
        on_scene(&spec, check_unit_free::<BigRational>(&spec, k))?;
    }

    #[test]
    fn a_certified_end_has_no_later_collision(spec in any_scene(&WILD)) {
        on_scene(&spec, check_certified_end::<BigRational>(&spec))?;
    }

    /// The same on the machine-word exact backend.
    #[test]
    fn a_certified_end_has_no_later_collision_fast(spec in any_scene(&WILD)) {
        on_scene(&spec, check_certified_end::<SmallRational>(&spec))?;
    }

    /// The certificate of a run, read off the state at its horizon, is the
    /// one evaluated at its last transition (P-011-until).
    #[test]
    fn the_certificate_from_the_horizon_is_the_one_at_the_last_transition(spec in any_scene(&WILD)) {
        on_scene(&spec, check_certificate_from_until::<BigRational>(&spec))?;
        on_scene(&spec, check_certificate_from_until::<SmallRational>(&spec))?;
    }
}

/// The seed's Example 1 at its end, 17/4: two free bodies, the striker
/// rod1 (L = 1/5, A = 9) and the stepped rod rod2 + rod3 (λ = 3, l2 = l3 =
/// 2/5; E = rho = 1). Each end's compliance by hand (P-011-end-weights):
/// the striker's contact end L / (3 E A) = 1/135, a third of its 1/45; the
/// stepped rod, M = 8/5: at the contact end (m = l3 / M = 1/4)
/// l2 (1 + m + m²) / (3 λ) + l3 m² / 3 = 7/120 + 1/120 = 1/15, at the
/// barrier end (n = λ l2 / M = 3/4) l3 (1 + n + n²) / 3 + l2 n² / (3 λ) =
/// 37/120 + 1/40 = 1/3, against the whole body's l2 / λ + l3 = 8/15. So
/// each end's B² is the body's times 1/3, 1/8 and 5/8.
/// The certified times (60-digit decimal arithmetic, outside the crate):
/// at the contact, the rigid gap 197977/573440 = 0.3452 already exceeds
/// sqrt(1/5120) + sqrt(284733/13107200) = 0.1614, so it is open from 17/4
/// (it was 5.500189 with the whole-body bounds); at the barrier,
/// 17/4 + (sqrt(284733/2621440) - 15867/114688) / (1251/2048) =
/// 4.5630472..., next multiple of 10^-6: 4.563048 (was 4.705977).
#[test]
fn example_1_certificate_uses_the_bound_of_each_end() {
    let sc = Scene::seed_example_1();
    let run = to_the_end(&sc);
    assert_eq!(run.outcome, EndOutcome::Proven);
    let cert = run.end.certificate.as_ref().unwrap();
    assert_eq!(cert.at, q("17/4"));
    let whole: Vec<BigRational> = cert
        .bodies
        .iter()
        .map(|b| b.vibration_squared.clone())
        .collect();
    // The bodies' B² of the report before the end weights.
    assert_eq!(whole, [q("3/5120"), q("284733/1638400")]);
    let contact = &cert.constraints[0];
    let barrier = &cert.constraints[1];
    assert_eq!(
        contact.vibration_squared,
        [&whole[0] / q("3"), &whole[1] / q("8")]
    );
    assert_eq!(barrier.vibration_squared, [&whole[1] * q("5/8")]);
    assert_eq!(contact.verdict, Verdict::OpenFrom { from: q("17/4") });
    assert_eq!(
        barrier.verdict,
        Verdict::OpenFrom {
            from: q("4.563048")
        }
    );
    assert_eq!(run.end.needs_until(), Some(q("4.563048")));
}

/// The seed's Example 1 measures by hand. Striker Z = 9 on rod2 Z = 3: the
/// contact moves at 9/(9+3) = 3/4, so |eps| = 1/4 in rod1 and 3/4 in
/// rod2; at the step (Z 3 → 1) the transmitted front carries 2 (3)/(3+1)
/// (3/4) = 9/8 into rod3, which reaches the wall at t = 4/5 (rod2 and
/// rod3 have tau = 2/5 each), when the contact first separates: T_I = 4/5, and eps_I = (1/4, 3/4, 9/8). The wall doubles the
/// 9/8 front: eps_II of rod3 is 9/4. The end is 17/4 with one repeated
/// collision at the contact and one at the barrier.
#[test]
fn example_1_impact_measures() {
    let sc = Scene::seed_example_1();
    let run = to_the_end(&sc);
    let m = ImpactMeasures::of(&run.solution, &run.end);
    assert_eq!(m.t_i, Some(q("4/5")));
    assert_eq!(m.t_ii, Some(q("17/4")));
    let eps_i: Vec<BigRational> = m.eps_i.unwrap().into_iter().map(Option::unwrap).collect();
    assert_eq!(eps_i, [q("1/4"), q("3/4"), q("9/8")]);
    assert_eq!(m.eps_ii.unwrap()[2], Some(q("9/4")));
    let counts: Vec<usize> = m.repeated_collisions.iter().map(|(_, n)| *n).collect();
    assert_eq!((counts, m.repeated_collisions_total), (vec![1, 1], 2));
}

/// Regression: a proven end with no transition at all once gave `T_II = 0`
/// in a sweep row and `T_II: null` in the `solve` report. A bar (L = E =
/// A = c = 1) moving away at v = -1 from a wall 1/2 away never touches it:
/// rigid gap 1/2, opening at 1, B = 0, certified open from t = 0 — proven,
/// yet no impact happened, so there is no end of impact to report
/// (P-011-no-impact): `T_II` is empty in both, and so is the report's end.
#[test]
fn no_impact_has_no_t_ii_in_the_report_nor_in_the_sweep() {
    let sc = bar_toward_a_wall("-1", "1/2");
    let run = to_the_end(&sc);
    assert_eq!(run.outcome, EndOutcome::Proven);
    assert!(run.solution.transitions.is_empty());
    assert_eq!(run.end.t_ii(), None);
    let report = Report::with_end(&run.solution, &[], &run.end, None);
    assert!(report.end_of_impact.proven);
    assert!(report.end_of_impact.end.is_none());
    assert!(report.measures.as_ref().unwrap().t_ii.is_none());
    let template = Template::from_toml_str(
        r#"
        [sweep]
        v = ["-1"]
        [[segment]]
        name = "bar"
        length = "1"
        area = "1"
        velocity = "v"
        [[node]]
        name = "tail"
        kind = "free"
        ends = ["bar.left"]
        [[node]]
        name = "wall"
        kind = "barrier"
        ends = ["bar.right"]
        gap = "1/2"
        "#,
        "test",
        &[],
    )
    .unwrap();
    let row = solve_point(&template, 0, &SweepOptions::default());
    assert_eq!(row.status, PointStatus::Proven);
    assert_eq!(row.measures.unwrap().t_ii, None);
}

/// Two equal bars (E = A = c = 1, length `l`), the striker at v = 1: the
/// striker stops at t = 2 l and the bar leaves at v = 1, both unstrained,
/// and no front moves any more. The run to the end is proven at the
/// separation whatever the unit of length: it was not for `l = 10^-9`,
/// where the certified time was rounded up to `10^-6`, far past the
/// doublings of a run in which nothing moves any more (P-011-round).
#[test]
fn equal_bars_end_at_their_separation_in_any_unit() {
    for (l, certified) in [("1", "2.000001"), ("1/1000000000", "2.000001e-9")] {
        let sc = bars(l, l);
        let run = to_the_end(&sc);
        assert_eq!(run.outcome, EndOutcome::Proven, "l = {l}");
        assert_eq!(run.end.last_transition, Some(q("2") * q(l)), "l = {l}");
        let contact = sc.network.find_node("contact").unwrap();
        assert_eq!(
            verdict_of(&run, contact),
            Verdict::OpenFrom { from: q(certified) },
            "l = {l}"
        );
    }
}

/// Each reason the report gives for an end not proven is the one that
/// holds: a constraint closed at the horizon (with and without a load on a
/// body; with a load the report once blamed the load "while every
/// constraint is open"), a load while every constraint is open, and a
/// constraint open at the horizon but not yet certified.
#[test]
fn an_end_not_proven_is_given_the_reason_that_holds() {
    // A striker (area `a`, v = 1) on a bar with an absorbing far end
    // (E = c = 1, lengths 1), or with a free one when `far` says so.
    let striker_on_bar = |a: &str, far: &str, until: &str| {
        scene(&format!(
            r#"
            until = "{until}"
            [[segment]]
            name = "striker"
            length = "1"
            area = "{a}"
            velocity = "1"
            [[segment]]
            name = "bar"
            length = "1"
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
            name = "far"
            kind = "{far}"
            ends = ["bar.right"]
            "#
        ))
    };
    let reason = |sc: &Scene| {
        let until = sc.until.clone().expect("a horizon");
        let sol = solve::<BigRational>(&sc.network, &sc.name, &SolveOptions::until(until)).unwrap();
        let report = Report::new(&sol, &[]);
        assert!(!report.end_of_impact.proven);
        report.end_of_impact.reason.expect("a reason")
    };
    let closed = "a constraint is closed at the end of the run";
    let load = "the certificate (P-011) needs freely moving bodies, and a dashpot or a \
                prescribed load acts on a body while every constraint is open";
    // The heavy striker keeps pushing on the absorbing bar: closed at 10.
    assert_eq!(reason(&striker_on_bar("3", "absorbing", "10")), closed);
    // The light one leaves at t = 2: open, with the absorbing end a load.
    assert_eq!(reason(&striker_on_bar("1/3", "absorbing", "10")), load);
    // Equal bars, free: in contact at t = 1, and open but not yet
    // certified at t = 2, the separation itself.
    assert_eq!(reason(&striker_on_bar("1", "free", "1")), closed);
    assert_eq!(
        reason(&striker_on_bar("1", "free", "2")),
        "not every constraint is certified open by the end of the run"
    );
}

/// The two bars of `two_bars_separating_slowly_the_certificate_waits`
/// (striker L = 1 at v = 1 on a bar L = 2, E = A = c = 1).
fn two_bars() -> Scene {
    bars("1", "2")
}

/// A striker of length `striker` at v = 1 on a bar of length `bar`, both
/// free at their far ends (E = A = c = 1).
fn bars(striker: &str, bar: &str) -> Scene {
    scene(&format!(
        r#"
        [[segment]]
        name = "striker"
        length = "{striker}"
        area = "1"
        velocity = "1"
        [[segment]]
        name = "bar"
        length = "{bar}"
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
        "#
    ))
}

/// P-011-run: the first horizon is twice the sum of the travel times. The
/// bar moving away from its wall (tau = 1) is certified open from t = 0 at
/// once, so its run ends at the first horizon, 2; the two bars (tau = 1 +
/// 2) are certified from 4.154701, before their first horizon 6, so theirs
/// ends at 6.
#[test]
fn a_run_to_the_end_starts_at_twice_the_travel_times() {
    let away = to_the_end(&bar_toward_a_wall("-1", "1/2"));
    assert_eq!(away.outcome, EndOutcome::Proven);
    assert_eq!(away.solution.until, q("2"));
    let bars = to_the_end(&two_bars());
    assert_eq!(bars.outcome, EndOutcome::Proven);
    assert_eq!(bars.solution.until, q("6"));
}

/// P-011-run: past the first horizon, a run goes on to exactly the time
/// the certificate asks for when every constraint is certified from beyond
/// the horizon, and to twice the horizon otherwise. The rebounding bar
/// (tau = 1): at its first horizon 2 it has just separated and is
/// certified from 2.000001, so the run ends at 2.000001. The slow flight
/// of `a_slow_flight_toward_a_wall_is_waited_for` (tau = 1) touches the
/// wall at 48 and leaves it at 50: at 2, 4, ..., 32 the bar is still in
/// flight toward the wall (approaching, no certificate), so the run
/// doubles from 2 to 64, the first horizon past 50.000001.
#[test]
fn a_run_to_the_end_goes_on_to_the_certified_time_or_doubles() {
    let rebound = to_the_end(&bar_toward_a_wall("1", "0"));
    assert_eq!(rebound.outcome, EndOutcome::Proven);
    assert_eq!(rebound.solution.until, q("2.000001"));
    let slow = to_the_end(&bar_toward_a_wall("1/96", "1/2"));
    assert_eq!(slow.outcome, EndOutcome::Proven);
    assert_eq!(slow.solution.until, q("64"));
}

/// P-011-run: a run goes no further than twice its horizon, even where the
/// certificate asks for a later time. The seed family's point (l1, l2, λ)
/// = (3/22, 1/5, 53/22): at the horizon 4 its certificate (at an early
/// transition) asks for t = 65714541/250000 ≈ 262.86, and a run straight
/// there took 293,320 events; the certificate at its last transition (T_II
/// ≈ 15.948) holds from t = 8639137/500000 ≈ 17.278, which the run reaches
/// from the horizon 16 in 6,351 events.
#[test]
fn a_run_to_the_end_goes_no_further_than_twice_its_horizon() {
    // The template's parameters in declaration order: l1, l2, lambda.
    let family = Template::from_file("examples/templates/seed-family.toml", &[]).unwrap();
    let sc = family
        .scene_at(&[q("3/22"), q("1/5"), q("53/22")])
        .expect("a valid point");
    let run = solve_to_the_end::<SmallRational>(&sc.network, &sc.name, None, BUDGET, &());
    assert_eq!(run.outcome, EndOutcome::Proven);
    assert_eq!(run.solution.until.to_rational(), q("8639137/500000"));
    let certificate = run.end.certificate.as_ref().expect("a certificate");
    assert_eq!(
        certificate.at.to_rational(),
        q("53785883174286271102/3372557415295234595")
    );
    let events = run.solution.stats.arrivals + run.solution.stats.gap_closures;
    assert_eq!(events, 6351);
}

/// P-011-run: a given horizon ends the run only once the run reaches it,
/// and then with no message (no budget stop, no "no event"). The two bars
/// to 4.1 (certified only from 4.154701): not proven at 4.1, no message.
/// The rebounding bar with a horizon of 10 goes on past its first horizon
/// 2, where the end is not yet proven, to the certified 2.000001.
#[test]
fn a_given_horizon_ends_the_run_only_once_reached() {
    let sc = two_bars();
    let short =
        solve_to_the_end::<BigRational>(&sc.network, &sc.name, Some(&q("4.1")), BUDGET, &());
    assert_eq!(short.outcome, EndOutcome::NotProven);
    assert_eq!(short.solution.until, q("4.1"));
    assert_eq!(short.stopped, None);
    let sc = bar_toward_a_wall("1", "0");
    let run = solve_to_the_end::<BigRational>(&sc.network, &sc.name, Some(&q("10")), BUDGET, &());
    assert_eq!(run.outcome, EndOutcome::Proven);
    assert_eq!(run.solution.until, q("2.000001"));
    assert_eq!(run.stopped, None);
}

/// Each outcome's name is the one the report prints for it (its
/// `outcome` field, which the text report reads): the rebounding bar is
/// proven, the bar resting on its wall never ends, the two bars to 4.1 are
/// not proven.
#[test]
fn an_outcome_is_named_as_the_report_names_it() {
    let two = two_bars();
    let runs = [
        (to_the_end(&bar_toward_a_wall("1", "0")), "proven"),
        (to_the_end(&bar_toward_a_wall("0", "0")), "never ends"),
        (
            solve_to_the_end::<BigRational>(&two.network, &two.name, Some(&q("4.1")), BUDGET, &()),
            "not proven",
        ),
    ];
    for (run, name) in runs {
        assert_eq!(run.outcome.as_str(), name);
        let report = Report::with_end(&run.solution, &[], &run.end, run.stopped.as_deref());
        assert_eq!(report.end_of_impact.outcome, name);
    }
}
