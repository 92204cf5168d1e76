//! Properties of the report layer (issue 12): what must hold between the
//! fields of [`Report`] (the JSON of `exactwave solve`) on random scenes.
//!
//! Each property reads the expected value off the solution by a route other
//! than the one the report takes (the transition list directly, the state
//! at the witness point read with `state_at`, offsets summed from the
//! scene's own lengths and gaps), so that a wrong field in the report
//! cannot agree with it by construction.
//!
//! Case counts are small by default; `PROPTEST_CASES=500 cargo test
//! --release --test report_fields` for a deep run.

mod common;

use std::cmp::Ordering;

use common::*;
use exactwave::engine::{SolveError, SolveOptions, solve};
use exactwave::network::Side;
use exactwave::number::BigRational;
use exactwave::render::{Place, Report};
use exactwave::results::{Solution, TransitionKind};
use proptest::prelude::*;
use proptest::test_runner::{Config, TestCaseError};

fn config() -> Config {
    let cases = std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(24);
    Config {
        cases,
        failure_persistence: None,
        ..Config::default()
    }
}

/// Each segment's offset along the line of bodies, summed from the scene's
/// lengths and gaps (segment 0 at 0), when the scene is a chain in scene
/// order; `None` otherwise (a branched network is no line).
fn chain_offsets(spec: &Spec) -> Option<Vec<BigRational>> {
    let mut offsets = vec![int(0)];
    for w in spec.segments.windows(2) {
        let joint = spec.nodes.iter().find(|n| {
            n.ends.len() == 2
                && n.ends[0] == (w[0].name.clone(), Side::Right)
                && n.ends[1] == (w[1].name.clone(), Side::Left)
        })?;
        let gap = joint.kind.gap().cloned().unwrap_or_else(|| int(0));
        let last = offsets.last().expect("at least one");
        offsets.push(last + &w[0].length + gap);
    }
    // Every node of a line has at most two ends.
    spec.nodes
        .iter()
        .all(|n| n.ends.len() <= 2)
        .then_some(offsets)
}

fn check_constraints(sol: &Solution<BigRational>, report: &Report) -> Result<(), TestCaseError> {
    let constraints: Vec<_> = sol
        .network
        .nodes()
        .filter(|(_, n)| n.kind.is_constraint())
        .collect();
    prop_assert_eq!(constraints.len(), report.constraints.len());
    // The library's own summaries (what a library user reads) say the same.
    let summaries = sol.constraint_summaries();
    prop_assert_eq!(summaries.len(), constraints.len());
    for (s, row) in summaries.iter().zip(&report.constraints) {
        prop_assert_eq!(s.collisions, row.collisions);
        prop_assert_eq!(s.separations, row.separations);
        prop_assert_eq!(
            s.first_collision.as_ref(),
            row.first_collision.as_ref().map(|e| &e.value)
        );
        prop_assert_eq!(&s.impulse, &row.impulse.value);
    }
    for ((id, node), row) in constraints.iter().zip(&report.constraints) {
        prop_assert_eq!(&node.name, &row.name);
        let mine: Vec<_> = sol.transitions.iter().filter(|t| t.node == *id).collect();
        let collisions: Vec<&BigRational> = mine
            .iter()
            .filter(|t| t.kind == TransitionKind::Collision)
            .map(|t| &t.time)
            .collect();
        let separations: Vec<&BigRational> = mine
            .iter()
            .filter(|t| t.kind == TransitionKind::Separation)
            .map(|t| &t.time)
            .collect();
        prop_assert_eq!(row.collisions, collisions.len());
        prop_assert_eq!(row.separations, separations.len());
        let repeated = if collisions.is_empty() {
            0
        } else {
            collisions.len() - 1
        };
        prop_assert_eq!(row.repeated_collisions, repeated, "{}", row.name);
        // Earliest and latest by value, not by list position.
        let first = collisions.iter().min().map(|t| (*t).clone());
        let last = separations.iter().max().map(|t| (*t).clone());
        prop_assert_eq!(
            row.first_collision.as_ref().map(|e| e.value.clone()),
            first,
            "{}",
            row.name
        );
        prop_assert_eq!(
            row.last_separation.as_ref().map(|e| e.value.clone()),
            last,
            "{}",
            row.name
        );
        // The latest event decides; at one instant a constraint changes at
        // most once.
        let latest = mine.iter().max_by(|a, b| a.time.cmp(&b.time));
        let closed = latest.is_some_and(|t| t.kind == TransitionKind::Collision);
        prop_assert_eq!(row.closed_at_until, closed, "{}", row.name);
    }
    Ok(())
}

fn check_events(sol: &Solution<BigRational>, report: &Report) -> Result<(), TestCaseError> {
    prop_assert_eq!(report.events.len(), sol.transitions.len());
    for w in report.events.windows(2) {
        let order = w[0]
            .time
            .value
            .cmp(&w[1].time.value)
            .then_with(|| w[0].constraint.cmp(&w[1].constraint));
        prop_assert!(
            order == Ordering::Less,
            "events out of order: {:?} then {:?}",
            w[0],
            w[1]
        );
    }
    Ok(())
}

/// The witness point of a maximum: inside the segment and strictly inside
/// the reported time span, within `[0, until]`, and placed on the line.
fn check_place(
    place: &Place,
    length: &BigRational,
    offset: Option<&BigRational>,
    until: &BigRational,
) -> Result<(), TestCaseError> {
    let zero = int(0);
    prop_assert!(zero < place.x.value && place.x.value < *length);
    prop_assert!(zero <= place.t_from.value);
    prop_assert!(place.t_from.value < place.t.value && place.t.value < place.t_to.value);
    prop_assert!(place.t_to.value <= *until);
    prop_assert_eq!(
        place.position.as_ref().map(|p| p.value.clone()),
        offset.map(|o| o + &place.x.value)
    );
    Ok(())
}

fn check_maxima(
    spec: &Spec,
    sol: &Solution<BigRational>,
    report: &Report,
) -> Result<(), TestCaseError> {
    let offsets = chain_offsets(spec);
    let segments: Vec<_> = sol.network.segments().collect();
    prop_assert_eq!(segments.len(), report.segments.len());
    for (i, ((id, seg), row)) in segments.iter().zip(&report.segments).enumerate() {
        prop_assert_eq!(&seg.name, &row.name);
        let offset = offsets.as_ref().map(|o| &o[i]);
        for (value, at, strain) in [
            (&row.max_abs_strain, &row.max_abs_strain_at, true),
            (&row.max_abs_velocity, &row.max_abs_velocity_at, false),
        ] {
            let (Some(value), Some(at)) = (value, at) else {
                prop_assert!(value.is_none() && at.is_none());
                continue;
            };
            check_place(at, &seg.length, offset, &sol.until)?;
            let st = sol.state_at(*id, &at.x.value, &at.t.value);
            let here = abs(if strain { &st.strain } else { &st.velocity });
            prop_assert_eq!(&here, &value.value, "{} strain={}", row.name, strain);
        }
    }
    Ok(())
}

fn check_report(spec: &Spec) -> Result<(), TestCaseError> {
    let sol = spec.solve()?;
    let report = Report::new(&sol, &[]);
    on_scene(spec, check_constraints(&sol, &report))?;
    on_scene(spec, check_events(&sol, &report))?;
    on_scene(spec, check_maxima(spec, &sol, &report))?;
    prop_assert_eq!(report.work.front_arrivals, sol.stats.arrivals);
    prop_assert_eq!(report.work.gap_closures, sol.stats.gap_closures);
    Ok(())
}

/// A run given fewer events than it needs stops having processed exactly
/// its budget: `budget` counted events, not one more or one less.
fn check_budget(spec: &Spec, fraction: (u64, u64)) -> Result<(), TestCaseError> {
    let full = spec.solve()?;
    let needed = full.stats.arrivals + full.stats.gap_closures;
    prop_assume!(needed >= 2);
    let budget = (needed * fraction.0 / fraction.1).clamp(1, needed - 1);
    let scene = spec.scene();
    let options = SolveOptions::until(spec.until.clone()).with_max_events(budget);
    match solve::<BigRational>(&scene.network, &scene.name, &options) {
        Ok(_) => prop_assert!(false, "{budget} of {needed} events sufficed"),
        Err(SolveError::EventBudget { partial, limit, .. }) => {
            prop_assert_eq!(limit, budget);
            prop_assert_eq!(partial.stats.arrivals + partial.stats.gap_closures, budget);
        }
        Err(other) => prop_assert!(false, "not a budget stop: {other}"),
    }
    // Exactly the events needed is enough.
    let options = SolveOptions::until(spec.until.clone()).with_max_events(needed);
    prop_assert!(solve::<BigRational>(&scene.network, &scene.name, &options).is_ok());
    Ok(())
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn report_fields_agree_with_the_solution_tame(spec in any_scene(&TAME)) {
        check_report(&spec)?;
    }

    #[test]
    fn report_fields_agree_with_the_solution_wild(spec in any_scene(&WILD)) {
        check_report(&spec)?;
    }

    #[test]
    fn event_budget_stops_at_exactly_max_events(
        spec in any_scene(&TAME),
        fraction in prop::sample::select(&[(1u64, 2u64), (1, 3), (9, 10), (0, 1), (1, 1)][..]),
    ) {
        on_scene(&spec, check_budget(&spec, fraction))?;
    }
}

/// The seed's Example 1 through the same checks: a scene with a repeated
/// collision, which random scenes hit only sometimes.
#[test]
fn report_fields_of_seed_example_1() {
    let scene = exactwave::scene::Scene::seed_example_1();
    let spec = spec_of_scene(&scene);
    check_report(&spec).unwrap();
    let sol = spec.solve().unwrap();
    let report = Report::new(&sol, &[]);
    let contact = &report.constraints[0];
    // By the transitions 0, 4/5, 37/20, 14/5 (lib.rs doc example): two
    // collisions, one repeated.
    assert_eq!(contact.repeated_collisions, 1);
    assert_eq!(contact.first_collision.as_ref().unwrap().text(), "0");
}

/// `Exact` prints as its text (no renderer uses `Display`, so only this
/// test guards it; found by cargo-mutants).
#[test]
fn exact_displays_its_text() {
    let e = exactwave::render::Exact::input(frac(37, 20));
    assert_eq!(e.to_string(), "37/20");
    assert_eq!(format!("{e}"), e.text());
}
