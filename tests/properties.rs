//! Property-based tests of the exact solver (issue 3).
//!
//! Random valid scenes — chains of bodies of welded segments with contacts,
//! free, fixed and barrier ends, and branched networks around welds of three
//! or four ends — are solved exactly, and every property below is checked
//! with exact equalities only (no tolerances).
//!
//! On failure proptest prints the shrunk scene as scene TOML (between the
//! `# ---- scene (TOML) ----` lines): save it to a file and run
//! `exactwave solve FILE.toml` to reproduce.
//!
//! Case counts are small by default so that `cargo test` stays fast. For a
//! deep run:
//!
//! ```text
//! PROPTEST_CASES=2000 cargo test --release --test properties
//! ```
//!
//! (about 2 minutes of test time on two cores, after the build). Generated horizons are a few shortest
//! travel times; `EXACTWAVE_DEPTH=2` (or 3) multiplies them, at a cost that
//! grows exponentially. A failing scene saved to a file is replayed through
//! every single-scene check with
//! `EXACTWAVE_REPLAY=FILE.toml cargo test --test properties replay -- --ignored --nocapture`.

mod common;

use common::*;
use exactwave::network::{End, Side};
use exactwave::number::BigRational;
use exactwave::scene::Scene;
use proptest::prelude::*;
use proptest::test_runner::{Config, TestCaseError};

/// Cases per property: `PROPTEST_CASES`, 32 by default. Failures are not
/// persisted to files; a failure worth keeping becomes a named test in
/// `tests/hard_cases.rs`.
fn config() -> Config {
    let config = cases_config("PROPTEST_CASES", 32);
    // The naive comparisons skip scenes whose grid would be too fine.
    Config {
        max_global_rejects: 64 * config.cases,
        ..config
    }
}

/// Cell updates the naive method may spend on one scene.
const NAIVE_BUDGET: usize = 60_000;

fn fractions() -> impl Strategy<Value = BigRational> {
    prop::sample::select(&[(1i64, 2i64), (1, 3), (3, 4), (2, 5)][..]).prop_map(|(n, d)| frac(n, d))
}

fn factors() -> impl Strategy<Value = BigRational> {
    prop::sample::select(&[(2i64, 1i64), (1, 3), (3, 2), (5, 7)][..]).prop_map(|(n, d)| frac(n, d))
}

proptest! {
    #![proptest_config(config())]

    /// Energy in the delay lines is the same at every transition, at their
    /// midpoints and at `until` (every node kind is lossless, P-002).
    #[test]
    fn energy_is_conserved_exactly(spec in any_scene(&WILD)) {
        on_scene(&spec, spec.solve().and_then(|sol| check_energy(&sol)))?;
    }

    /// momentum(t) = momentum(0) + the impulse of barriers and fixed ends
    /// over [0, t], exactly.
    #[test]
    fn momentum_changes_exactly_by_the_external_impulse(spec in any_scene(&WILD)) {
        on_scene(&spec, spec.solve().and_then(|sol| check_momentum(&sol)))?;
    }

    /// P-082-free: the coefficients of restitution read with the bodies'
    /// states at `until` (a body free from a last separation on has its
    /// rigid velocity there) are those read off the lines' windows at the
    /// separation.
    #[test]
    fn restitutions_read_at_until_are_those_at_the_separations(spec in any_scene(&WILD)) {
        on_scene(&spec, spec.solve().and_then(|sol| {
            let at = sol.bodies_at(&sol.until);
            prop_assert_eq!(sol.restitutions_knowing(Some(&at)), sol.restitutions());
            Ok(())
        }))?;
    }

    /// Gaps (from displacements) >= 0; closed: zero gap, compression or zero
    /// force, balanced forces; open: no force; force * gap = 0; transitions
    /// alternate from a collision.
    #[test]
    fn signorini_holds_at_every_check_time(spec in any_scene(&WILD)) {
        on_scene(&spec, spec.solve().and_then(|sol| check_signorini(&sol)))?;
    }

    /// Splitting a segment into two welded pieces of the same properties
    /// changes no transition and no maximum (the two pieces' maxima combine
    /// to the original's).
    #[test]
    fn refinement_changes_no_result(
        spec in any_scene(&WILD),
        which in any::<prop::sample::Index>(),
        fraction in fractions(),
    ) {
        let index = which.index(spec.segments.len());
        on_scene(&spec, refinement_case(&spec, index, &fraction))?;
    }

    /// The scene reflected in x (ends swapped, velocities negated, strains
    /// kept) has the same transitions and maxima, and at every check time
    /// each end has the negated velocity and the same strain of its mirror.
    #[test]
    fn mirror_symmetry_holds(spec in any_scene(&WILD)) {
        on_scene(&spec, mirror_case(&spec, None))?;
    }

    /// All lengths, gaps (and the horizon) times k: every transition time
    /// times k, the same maxima.
    #[test]
    fn scaling_lengths_scales_event_times(spec in any_scene(&WILD), k in factors()) {
        on_scene(&spec, length_scaling_case(&spec, &k))?;
    }

    /// All velocities, strains and gaps times k: the same transition times,
    /// every maximum times k.
    #[test]
    fn scaling_amplitudes_scales_states(spec in any_scene(&WILD), k in factors()) {
        on_scene(&spec, amplitude_scaling_case(&spec, &k))?;
    }

    /// The fast exact backend (`SmallRational`, machine words promoted to
    /// big integers when needed) gives bit-identical results to
    /// `BigRational`: every transition and every emission of every line.
    #[test]
    fn fast_backend_is_bit_identical_to_bigrational(spec in any_scene(&WILD)) {
        on_scene(&spec, fast_identity_case(&spec))?;
    }

    /// The independent naive fixed-step method agrees exactly with the
    /// engine: transitions, every line value on the grid, maxima.
    #[test]
    fn naive_method_agrees_exactly(spec in any_scene(&TAME)) {
        let compared = on_scene(&spec, spec.solve().and_then(|sol| check_against_naive(&spec, &sol, NAIVE_BUDGET)))?;
        // A grid too fine for the budget is skipped, not failed.
        prop_assume!(compared, "naive grid too fine for this scene");
    }

    /// The signed state — f, phi, strain, force, velocity, displacement — at
    /// sample points of the naive grid off every front (see
    /// `check_states_against_naive`), against the naive method's cells.
    /// Shares the naive comparison's configuration and budget; tame and
    /// generic-rational scenes alike (the latter skipped where the uniform
    /// grid is too fine).
    #[test]
    fn signed_states_agree_with_the_naive_method(spec in prop_oneof![any_scene(&TAME), any_scene(&WILD)]) {
        let naive = naive::solve_naive(&spec.network(), &spec.until, NAIVE_BUDGET);
        prop_assume!(naive.is_ok(), "naive grid too fine for this scene");
        let naive = naive.expect("checked");
        on_scene(&spec, spec.solve().and_then(|sol| check_states_against_naive(&sol, &naive)))?;
    }

    /// Generic rationals too: against the uniform naive grid where it fits
    /// the budget, else against the lattice method (`tests/common/lattice.rs`:
    /// the grid chosen per scene, a shifted copy of the travel-time lattice
    /// added at each off-grid closing), which compares transitions and every
    /// line's every emission. With the uniform grid alone 122 of 300
    /// fixed-seed scenes (40.7 %) were skipped, 109 of them because an
    /// off-grid closing refined the grid past the budget; with the lattice
    /// fallback 16 of 300 (5.3 %) are (178 on the grid, 106 on the lattice),
    /// all where the travel times' own lattice is too fine (the uniform grid
    /// alone skips 300 − Grid of the figures printed). Measured with
    /// `cargo test --test properties generic_rational_skip_rate -- --ignored
    /// --nocapture`.
    #[test]
    fn naive_method_agrees_exactly_on_generic_rationals(spec in any_scene(&WILD)) {
        let compared = on_scene(&spec, spec.solve().and_then(|sol| check_against_grid_or_lattice(&spec, &sol, NAIVE_BUDGET)))?;
        prop_assume!(compared != Compared::Skipped, "naive grid and lattice too fine for this scene");
    }
}

proptest! {
    #![proptest_config(hard::hard_config())]

    /// The hard dynamics (tests/common/hard.rs: bodies in a box, two hubs,
    /// tiny gaps, extreme magnitudes, long horizons, horizons on event
    /// times): energy, momentum and Signorini at every check time.
    #[test]
    fn hard_dynamics_keep_energy_momentum_and_signorini(spec in hard::hard_scene()) {
        on_scene(&spec, spec.solve().and_then(|sol| {
            let times = thinned_check_times(&sol, HARD_CHECK_TIMES);
            check_energy_at(&sol, &times)?;
            check_momentum_at(&sol, &times)?;
            check_signorini_at(&sol, &times)
        }))?;
    }

    /// The hard dynamics: the fast backend stays bit-identical.
    #[test]
    fn hard_dynamics_fast_backend_is_bit_identical(spec in hard::hard_scene()) {
        on_scene(&spec, fast_identity_case(&spec))?;
    }

    /// The hard dynamics: mirror symmetry.
    #[test]
    fn hard_dynamics_mirror_symmetry_holds(spec in hard::hard_scene()) {
        on_scene(&spec, mirror_case(&spec, Some(HARD_CHECK_TIMES)))?;
    }
}

proptest! {
    #![proptest_config(strings_config())]

    /// Scene strings with ordinary, malformed and extreme numbers: whatever
    /// loads is refused or solved and rendered on all three backends, and
    /// nothing panics (a panic fails the case; P-010-range).
    #[test]
    fn scene_strings_load_and_solve_on_every_backend_without_panicking(text in scene_text_strategy()) {
        if let Ok(scene) = Scene::from_toml_str(&text, "strings") {
            load_and_solve::<BigRational>(&scene);
            load_and_solve::<exactwave::number::SmallRational>(&scene);
            load_and_solve::<f64>(&scene);
        }
    }
}

/// The scene-string property's own configuration: `EXACTWAVE_STRING_CASES`
/// cases (24 by default) from a fixed seed unless `PROPTEST_RNG_SEED` names
/// one. Exact arithmetic on the 10^400-sized values it draws costs seconds
/// per case in a debug build and varies by two orders of magnitude between
/// cases, so a random draw made the default run's time unpredictable; deep
/// runs raise the count and vary the seed.
fn strings_config() -> Config {
    let config = cases_config("EXACTWAVE_STRING_CASES", 24);
    let rng_seed = match std::env::var("PROPTEST_RNG_SEED") {
        Ok(_) => config.rng_seed,
        Err(_) => proptest::test_runner::RngSeed::Fixed(0x5eed_0013),
    };
    Config { rng_seed, ..config }
}

/// Check times per hard-dynamics scene (evenly thinned, the horizon kept).
const HARD_CHECK_TIMES: usize = 12;

/// Number strings for the scene-string property: ordinary ones, ones beyond
/// what `f64` represents or just inside its range, and bad ones (zero,
/// negative, malformed), which make most scenes fail to load.
const ORDINARY_TEXTS: &[&str] = &["1", "0.2", "9", "37/20", "3e5", "1.5e-3", "2/7"];
const EXTREME_TEXTS: &[&str] = &[
    "1e400", "1e-400", "1e61", "1e-61", "1e60", "7e-61", "1e200", "1e-9", "1e-12",
];
const BAD_TEXTS: &[&str] = &["0", "-1", "abc", "1/0"];

fn number_text() -> impl Strategy<Value = &'static str> {
    prop_oneof![
        12 => prop::sample::select(ORDINARY_TEXTS),
        6 => prop::sample::select(EXTREME_TEXTS),
        1 => prop::sample::select(BAD_TEXTS),
    ]
}

/// A scene file: a striker, a rod and a third segment behind a contact, a
/// weld and a far node, every number and two node kinds drawn from lists.
fn scene_text_strategy() -> impl Strategy<Value = String> {
    let number = number_text;
    let kind =
        || prop::sample::select(&["contact", "weld", "barrier", "free", "fixed", "bogus"][..]);
    (
        prop::collection::vec(number(), 3 * 5),
        prop::collection::vec(number(), 3),
        kind(),
        kind(),
    )
        .prop_map(|(values, extra, contact_kind, far_kind)| {
            let mut text = format!("name = \"strings\"\nuntil = \"{}\"\n", extra[0]);
            for (i, v) in values.chunks(5).enumerate() {
                text += &format!(
                    "\n[[segment]]\nname = \"s{i}\"\nlength = \"{}\"\narea = \"{}\"\n\
                     wave_speed = \"{}\"\nvelocity = \"{}\"\nstrain = \"{}\"\n",
                    v[0], v[1], v[2], v[3], v[4]
                );
            }
            let gap = |kind: &str, v: &str| match kind {
                "contact" | "barrier" => format!("gap = \"{v}\"\n"),
                _ => String::new(),
            };
            text += "\n[[node]]\nname = \"tail\"\nkind = \"free\"\nends = [\"s0.left\"]\n";
            text += &format!(
                "\n[[node]]\nname = \"contact\"\nkind = \"{contact_kind}\"\n\
                 ends = [\"s0.right\", \"s1.left\"]\n{}",
                gap(contact_kind, extra[1])
            );
            text += "\n[[node]]\nname = \"step\"\nkind = \"weld\"\nends = [\"s1.right\", \"s2.left\"]\n";
            text += &format!(
                "\n[[node]]\nname = \"far\"\nkind = \"{far_kind}\"\nends = [\"s2.right\"]\n{}",
                gap(far_kind, extra[2])
            );
            text
        })
}

/// Loads a scene string and, when it loads, solves it on one backend the
/// way the binary does: refused when the backend cannot represent a value,
/// else solved (within a small event budget) and rendered in both formats.
fn load_and_solve<T: exactwave::number::Number>(scene: &Scene) {
    use exactwave::engine::SolveOptions;
    use exactwave::network::unrepresentable_value;
    use exactwave::render::{Report, render_json, render_text};
    let Some(until) = &scene.until else { return };
    let mut problems = scene.network.unrepresentable::<T>();
    problems.extend(unrepresentable_value::<T>(
        &exactwave::network::Item::Scene,
        Some("until"),
        until,
    ));
    if !problems.is_empty() {
        return;
    }
    // Small: with numbers of hundreds of digits the report of an exact
    // run of a few hundred events takes minutes in a debug build.
    let options = SolveOptions::until(until.clone()).with_max_events(40);
    let report = match scene.solve::<T>(&options) {
        Ok(sol) => Report::new(&sol, &[]),
        Err(e) => Report::new(
            &e.into_partial().expect("a budget stop keeps its partial"),
            &[],
        ),
    };
    render_json(&report);
    render_text(&report);
}

fn fast_identity_case(spec: &Spec) -> Result<(), TestCaseError> {
    use exactwave::engine::{SolveOptions, solve};
    use exactwave::number::{Number, SmallRational};
    let exact = spec.solve()?;
    let scene = spec.scene();
    let options = SolveOptions::until(spec.until.clone()).with_max_events(200_000);
    let fast = solve::<SmallRational>(&scene.network, &scene.name, &options)
        .map_err(|e| TestCaseError::fail(format!("fast backend stopped: {e}")))?;
    let times = |v: &[exactwave::results::Transition<BigRational>]| -> Vec<(String, usize, bool)> {
        v.iter()
            .map(|t| {
                (
                    t.time.exact_text(),
                    t.node.index(),
                    t.kind == exactwave::results::TransitionKind::Collision,
                )
            })
            .collect()
    };
    let fast_times: Vec<(String, usize, bool)> = fast
        .transitions
        .iter()
        .map(|t| {
            (
                t.time.exact_text(),
                t.node.index(),
                t.kind == exactwave::results::TransitionKind::Collision,
            )
        })
        .collect();
    prop_assert_eq!(times(&exact.transitions), fast_times);
    prop_assert_eq!(exact.lines.len(), fast.lines.len());
    for (a, b) in exact.lines.iter().zip(&fast.lines) {
        prop_assert_eq!(&a.initial, &b.initial.to_rational());
        let a: Vec<(BigRational, BigRational)> = a.emissions.clone();
        let b: Vec<(BigRational, BigRational)> = b
            .emissions
            .iter()
            .map(|(t, v)| (t.to_rational(), v.to_rational()))
            .collect();
        prop_assert_eq!(a, b);
    }
    Ok(())
}

fn refinement_case(spec: &Spec, index: usize, fraction: &BigRational) -> Result<(), TestCaseError> {
    let name = spec.segments[index].name.clone();
    let refined = spec.split(index, fraction);
    let (a, b) = (spec.solve()?, refined.solve()?);
    prop_assert_eq!(
        named_transitions(&a),
        named_transitions(&b),
        "split {} at {}",
        name,
        text(fraction)
    );
    let (ma, mb) = (maxima(&a), maxima(&b));
    for (seg, values) in &ma {
        if *seg == name {
            let pa = &mb[&format!("{name}_a")];
            let pb = &mb[&format!("{name}_b")];
            prop_assert_eq!(
                &values.0,
                &max_opt(pa.0.clone(), pb.0.clone()),
                "max |strain| of split {}",
                name
            );
            prop_assert_eq!(
                &values.1,
                &max_opt(pa.1.clone(), pb.1.clone()),
                "max |v| of split {}",
                name
            );
        } else {
            prop_assert_eq!(values, &mb[seg], "maxima of {} (split {})", seg, name);
        }
    }
    prop_assert_eq!(
        a.energy_momentum_at(&a.until),
        b.energy_momentum_at(&b.until)
    );
    Ok(())
}

/// `cap`: compare the states at that many check times only.
fn mirror_case(spec: &Spec, cap: Option<usize>) -> Result<(), TestCaseError> {
    let mirror = spec.mirrored();
    let (a, b) = (spec.solve()?, mirror.solve()?);
    prop_assert_eq!(named_transitions(&a), named_transitions(&b));
    prop_assert_eq!(maxima(&a), maxima(&b));
    let times = match cap {
        Some(cap) => thinned_check_times(&a, cap),
        None => check_times(&a),
    };
    for t in times {
        for s in a.network.segment_ids() {
            for side in [Side::Left, Side::Right] {
                let here = a.end_state(End { segment: s, side }, &t);
                let there = b.end_state(
                    End {
                        segment: s,
                        side: flip(side),
                    },
                    &t,
                );
                prop_assert_eq!(
                    &here.velocity,
                    &-there.velocity.clone(),
                    "velocity at t = {}",
                    text(&t)
                );
                prop_assert_eq!(&here.strain, &there.strain, "strain at t = {}", text(&t));
            }
        }
    }
    let (ea, eb) = (
        a.energy_momentum_at(&a.until),
        b.energy_momentum_at(&b.until),
    );
    prop_assert_eq!(&ea.energy, &eb.energy);
    prop_assert_eq!(&ea.momentum, &-eb.momentum.clone());
    Ok(())
}

fn length_scaling_case(spec: &Spec, k: &BigRational) -> Result<(), TestCaseError> {
    let scaled = spec.scaled_lengths(k);
    let (a, b) = (spec.solve()?, scaled.solve()?);
    let expected: Vec<NamedTransition> = named_transitions(&a)
        .into_iter()
        .map(|(t, n, kind)| (t * k, n, kind))
        .collect();
    prop_assert_eq!(expected, named_transitions(&b), "lengths times {}", text(k));
    prop_assert_eq!(maxima(&a), maxima(&b), "lengths times {}", text(k));
    Ok(())
}

fn amplitude_scaling_case(spec: &Spec, k: &BigRational) -> Result<(), TestCaseError> {
    let scaled = spec.scaled_amplitudes(k);
    let (a, b) = (spec.solve()?, scaled.solve()?);
    prop_assert_eq!(
        named_transitions(&a),
        named_transitions(&b),
        "amplitudes times {}",
        text(k)
    );
    let expected: Vec<_> = maxima(&a)
        .into_iter()
        .map(|(n, (e, v))| (n, (e.map(|x| x * k), v.map(|x| x * k))))
        .collect();
    prop_assert_eq!(
        expected,
        maxima(&b).into_iter().collect::<Vec<_>>(),
        "amplitudes times {}",
        text(k)
    );
    Ok(())
}

/// The seed's Example 1 scene, compared with the naive method over its whole
/// horizon (the grid must refine to 1/70 for the closing at 289/70).
#[test]
fn naive_method_agrees_on_the_seed_example() {
    let scene = Scene::from_toml_str(
        include_str!("../examples/scenes/seed-example-1.toml"),
        "seed",
    )
    .unwrap();
    let spec = spec_of_scene(&scene);
    let sol = spec.solve().unwrap();
    assert!(
        check_against_naive(&spec, &sol, 1_000_000).unwrap(),
        "the seed scene fits the naive budget"
    );
    let naive = naive::solve_naive(&sol.network, &spec.until, 1_000_000).unwrap();
    check_states_against_naive(&sol, &naive).unwrap();
    check_energy(&sol).unwrap();
    check_momentum(&sol).unwrap();
    check_signorini(&sol).unwrap();
}

/// Replays a saved counterexample through every single-scene check:
///
/// ```text
/// EXACTWAVE_REPLAY=scene.toml cargo test --test properties replay -- --ignored --nocapture
/// ```
///
/// Ignored by default (it needs the file), so the suite does not count it.
#[test]
#[ignore = "needs EXACTWAVE_REPLAY=FILE.toml; run with -- --ignored"]
fn replay_a_saved_counterexample() {
    let path =
        std::env::var("EXACTWAVE_REPLAY").expect("EXACTWAVE_REPLAY names the scene file to replay");
    let text = std::fs::read_to_string(&path).unwrap();
    let scene = Scene::from_toml_str(&text, &path).unwrap();
    let spec = spec_of_scene(&scene);
    println!("{spec:?}");
    let sol = spec.solve().unwrap();
    for t in &sol.transitions {
        println!(
            "{} {} {}",
            text_of(&t.time),
            sol.network.node(t.node).name,
            t.kind.as_str()
        );
    }
    check_energy(&sol).unwrap();
    check_momentum(&sol).unwrap();
    check_signorini(&sol).unwrap();
    println!(
        "naive compared: {}",
        check_against_naive(&spec, &sol, 2_000_000).unwrap()
    );
}

fn text_of(r: &BigRational) -> String {
    text(r)
}

/// Scenes of a strategy drawn with a fixed seed, for measurements.
fn sample(strategy: impl Strategy<Value = Spec>, n: usize) -> Vec<Spec> {
    use proptest::strategy::ValueTree;
    let mut runner = proptest::test_runner::TestRunner::deterministic();
    (0..n)
        .map(|_| strategy.new_tree(&mut runner).unwrap().current())
        .collect()
}

/// Shares of `n` scenes (in percent) for which `p` holds.
fn share(reach: &[hard::Reach], p: impl Fn(&hard::Reach) -> bool) -> f64 {
    100.0 * reach.iter().filter(|r| p(r)).count() as f64 / reach.len() as f64
}

/// What the hard-dynamics mode reaches, measured over 120 scenes drawn with
/// a fixed seed and printed (`cargo test --test properties
/// hard_generator_shares -- --nocapture`); the README quotes the figures.
/// At least a third of the scenes have a repeated collision.
#[test]
fn hard_generator_shares_are_reported() {
    let measure = |strategy: &str, specs: Vec<Spec>| -> Vec<hard::Reach> {
        let reach: Vec<hard::Reach> = specs
            .iter()
            .map(|s| hard::Reach::of(s, &s.solve().unwrap()))
            .collect();
        let transitions: usize = reach.iter().map(|r| r.transitions).sum();
        println!(
            "{strategy} ({} scenes): {:.2} transitions per scene; repeated collision {:.1} %; \
             event exactly at until {:.1} %; until past twice the longest travel time {:.1} %; \
             two or more branch points {:.1} %; a tiny gap (<= 1/1000) {:.1} %; \
             extreme magnitudes {:.1} %; two or more constraints meeting repeatedly {:.1} %",
            reach.len(),
            transitions as f64 / reach.len() as f64,
            share(&reach, |r| r.repeated_collision),
            share(&reach, |r| r.event_at_until),
            share(&reach, |r| r.past_twice_the_longest_transit),
            share(&reach, |r| r.branch_points >= 2),
            share(&reach, |r| r.tiny_gap),
            share(&reach, |r| r.extreme_magnitude),
            share(&reach, |r| r.constraints_meeting_repeatedly >= 2),
        );
        reach
    };
    measure("default mode (WILD)", sample(any_scene(&WILD), 120));
    let reach = measure("hard mode", sample(hard::hard_scene(), 120));
    assert!(share(&reach, |r| r.repeated_collision) >= 100.0 / 3.0);
    assert!(share(&reach, |r| r.event_at_until) >= 30.0);
    assert!(share(&reach, |r| r.past_twice_the_longest_transit) >= 75.0);
    assert!(share(&reach, |r| r.branch_points >= 2) >= 15.0);
    assert!(share(&reach, |r| r.tiny_gap) >= 30.0);
    assert!(share(&reach, |r| r.extreme_magnitude) >= 10.0);
}

/// The skip rate of `naive_method_agrees_exactly_on_generic_rationals`,
/// measured over 300 generic-rational scenes drawn with a fixed seed and
/// printed (about 100 s in a debug build; the figures are quoted in that
/// property's doc comment):
/// `cargo test --test properties generic_rational_skip_rate -- --ignored --nocapture`.
#[test]
#[ignore = "a measurement (about 100 s); run with -- --ignored --nocapture"]
fn generic_rational_skip_rate() {
    let specs = sample(any_scene(&WILD), 300);
    let mut counts = std::collections::BTreeMap::new();
    for spec in &specs {
        let sol = spec.solve().unwrap();
        let compared = on_scene(
            spec,
            check_against_grid_or_lattice(spec, &sol, NAIVE_BUDGET),
        )
        .unwrap();
        *counts.entry(format!("{compared:?}")).or_insert(0usize) += 1;
    }
    let skipped = counts.get("Skipped").copied().unwrap_or(0);
    println!(
        "{} scenes: {counts:?}; skipped {:.1} %",
        specs.len(),
        100.0 * skipped as f64 / specs.len() as f64
    );
}
