//! A run continued from one horizon to the next is the run solved to the
//! last horizon at once: the loop stops between instants and nothing in it
//! depends on the horizon, so `solve_to_the_end` may continue one run
//! instead of solving again from `t = 0` (src/engine/solver.rs,
//! `ContinuedRun`).

mod common;

use common::*;
use exactwave::engine::{ContinuedRun, SolveOptions, solve};
use exactwave::number::{BigRational, Number, SmallRational};
use exactwave::results::Solution;
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;

/// Everything a solution holds, compared exactly.
fn same<T: Number>(a: &Solution<T>, b: &Solution<T>) -> Result<(), TestCaseError> {
    prop_assert!(a.until.coincides(&b.until));
    prop_assert_eq!(&a.transitions, &b.transitions);
    prop_assert_eq!(&a.lines, &b.lines);
    prop_assert_eq!(a.stats, b.stats);
    Ok(())
}

/// Continues a run through the horizons `until * k / 4`, k = 1..=4 (and
/// once more to the same horizon), and compares each step's solution with
/// a fresh solve to that horizon.
fn continued_equals_fresh<T: Number>(spec: &Spec) -> Result<(), TestCaseError> {
    let scene = spec.scene();
    let mut run = ContinuedRun::<T>::new(&scene.network, &scene.name, 1_000_000);
    for k in [1, 2, 2, 3, 4] {
        let until = &spec.until * BigRational::new(k.into(), 4.into());
        run.advance(&until, &())
            .map_err(|e| TestCaseError::fail(format!("continued run stopped: {e}")))?;
        let fresh = solve::<T>(
            &scene.network,
            &scene.name,
            &SolveOptions::until(until.clone()),
        )
        .map_err(|e| TestCaseError::fail(format!("fresh run stopped: {e}")))?;
        same(&run.solution(), &fresh)?;
        // Read in place (the histories lent and taken back): the same, and
        // the run goes on unharmed (the next step compares again).
        let lent = run.with_solution(|s| s.clone());
        same(&lent, &fresh)?;
    }
    Ok(())
}

proptest! {
    #![proptest_config(cases_config("PROPTEST_CASES", 32))]

    #[test]
    fn a_continued_run_is_the_fresh_run_exact(spec in any_scene(&TAME)) {
        on_scene(&spec, continued_equals_fresh::<BigRational>(&spec))?;
    }

    #[test]
    fn a_continued_run_is_the_fresh_run_fast(spec in any_scene(&TAME)) {
        on_scene(&spec, continued_equals_fresh::<SmallRational>(&spec))?;
    }
}

/// The budget covers the whole continued run: 10 events to a first
/// horizon, then the rest of a budget of 12 runs out on the way on.
#[test]
fn the_budget_of_a_continued_run_is_one_budget() {
    let scene = exactwave::scene::Scene::seed_example_1();
    let q = |s: &str| exactwave::number::parse_exact(s).unwrap();
    let fresh =
        solve::<BigRational>(&scene.network, &scene.name, &SolveOptions::until(q("1"))).unwrap();
    let first = fresh.stats.arrivals + fresh.stats.gap_closures;
    let mut run = ContinuedRun::<BigRational>::new(&scene.network, &scene.name, first + 2);
    run.advance(&q("1"), &()).unwrap();
    assert_eq!(run.events(), first);
    let err = run.advance(&q("6"), &()).unwrap_err();
    let partial = err.into_partial().unwrap();
    assert_eq!(
        partial.stats.arrivals + partial.stats.gap_closures,
        first + 2
    );
}
