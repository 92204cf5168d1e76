//! Regression tests, each named after the mistake it guards against.

use exactwave::engine::{SolveOptions, solve};
use exactwave::number::{BigRational, parse_exact};
use exactwave::scene::Scene;

fn q(s: &str) -> BigRational {
    parse_exact(s).unwrap()
}

/// A gap closure is scheduled from the rate at one decision; a later
/// decision with a non-negative rate must void it. Here a released
/// pre-strained bar's right end oscillates at ±1/10 with period 2 in front of
/// a wall 1/5 away: the closure first scheduled for t = 2 (1/5 at 1/10) is
/// voided at t = 1, when the end turns back. The gap stays within [1/10, 1/5]
/// and never closes. (Before the fix the stale closure zeroed the gap at
/// t = 2 and the bar "hit" the wall there.)
#[test]
fn a_voided_gap_closure_never_fires() {
    let scene = Scene::from_toml_str(
        r#"
        [[segment]]
        name = "bar"
        length = "1"
        area = "1"
        strain = "-1/10"
        [[node]]
        name = "tail"
        kind = "free"
        ends = ["bar.left"]
        [[node]]
        name = "wall"
        kind = "barrier"
        ends = ["bar.right"]
        gap = "1/5"
        "#,
        "test",
    )
    .unwrap();
    let sol = solve::<BigRational>(&scene.network, "t", &SolveOptions::until(q("20"))).unwrap();
    assert!(sol.transitions.is_empty(), "{:?}", sol.transitions);
    let wall = scene.network.find_node("wall").unwrap();
    assert_eq!(sol.gap_at(wall, &q("1")), Some(q("1/10")));
    assert_eq!(sol.gap_at(wall, &q("2")), Some(q("1/5")));
    assert_eq!(sol.stats.gap_closures, 0);
}

/// In floating point, a front of one line and a front of the other that
/// meet exactly in the model can miss each other by a rounding error; the
/// domain enumeration must not turn that into a sliver domain pairing
/// waves that never coexist (it did: the f64 maxima of a stepped horn were
/// off by 1e-2 through such slivers). Every segment has as many domains in
/// f64 as in exact arithmetic, and the same extremes up to rounding.
#[test]
fn f64_rounding_opens_no_sliver_domains() {
    use exactwave::number::Number;
    let horn = exactwave::baseline::scenes::stepped_horn(30, q("2"));
    let options = SolveOptions::until(horn.until.clone());
    let exact = solve::<BigRational>(&horn.network, "horn", &options).unwrap();
    let float = solve::<f64>(&horn.network, "horn", &options).unwrap();
    for s in horn.network.segment_ids() {
        assert_eq!(
            exact.domain_count(s),
            float.domain_count(s),
            "segment {}",
            s.index()
        );
        let e = exact.extremes(s).max_abs_strain.unwrap().value.to_f64();
        let f = float.extremes(s).max_abs_strain.unwrap().value;
        assert!((e - f).abs() < 1e-12, "segment {}: {e} vs {f}", s.index());
    }
}

/// The fast backend promotes to big integers when a result outgrows
/// machine words and demotes when it fits again; through a stepped horn
/// whose numbers reach hundreds of bits it must still agree with
/// `BigRational` bit for bit, emission by emission.
#[test]
fn fast_backend_is_bit_identical_where_numbers_outgrow_machine_words() {
    use exactwave::number::{Number, SmallRational};
    let horn = exactwave::baseline::scenes::stepped_horn(20, q("2"));
    let options = SolveOptions::until(horn.until.clone());
    let exact = solve::<BigRational>(&horn.network, "horn", &options).unwrap();
    let fast = solve::<SmallRational>(&horn.network, "horn", &options).unwrap();
    let widest = exact
        .lines
        .iter()
        .flat_map(|l| l.emissions.iter())
        .map(|(_, v)| v.denom().bits())
        .max()
        .unwrap();
    assert!(
        widest > 128,
        "the scene must leave the small tier (widest {widest} bits)"
    );
    assert_eq!(exact.transitions.len(), fast.transitions.len());
    for (a, b) in exact.lines.iter().zip(&fast.lines) {
        assert_eq!(a.emissions.len(), b.emissions.len());
        for (x, y) in a.emissions.iter().zip(&b.emissions) {
            assert_eq!((&x.0, &x.1), (&y.0.to_rational(), &y.1.to_rational()));
        }
    }
}

/// With `f64`, a genuine state domain can be smaller than the backend's
/// zero tolerance: building its polygon must not trip the exact backends'
/// positive-area assertion, and the listing still equals the enumeration.
#[test]
fn a_tiny_f64_domain_does_not_trip_the_area_assertion() {
    use exactwave::engine::{SolveOptions, solve};
    let scene = exactwave::scene::Scene::from_toml_str(
        include_str!("data/f64-tiny-domain.toml"),
        "f64-tiny-domain",
    )
    .unwrap();
    let options =
        SolveOptions::until(exactwave::number::parse_exact("4/3").unwrap()).with_max_events(5_000);
    let sol = solve::<f64>(&scene.network, &scene.name, &options).unwrap();
    for s in scene.network.segment_ids() {
        assert_eq!(sol.domains(s), sol.domains_by_enumeration(s));
        assert_eq!(sol.extremes(s), sol.extremes_by_enumeration(s));
    }
}

/// The impact measures read `eps_I` and `eps_II` off the solution with the
/// window's top at `T` instead of solving again: a prefix must be exactly
/// the solution a run to that time gives (causality), at event times too,
/// and the window read off the whole run (`segment_domains_to`) exactly
/// the short run's domains.
#[test]
fn a_prefix_of_a_solution_is_the_solution_to_that_time() {
    use exactwave::engine::{SolveOptions, solve};
    use exactwave::number::{Number, SmallRational, parse_exact};
    let scenes = [
        (
            exactwave::scene::Scene::seed_example_1(),
            "6",
            &["4/5", "37/20", "2", "53/20", "6"][..],
        ),
        (
            exactwave::scene::Scene::from_toml_str(
                include_str!("../examples/scenes/chain-of-three-bodies.toml"),
                "chain",
            )
            .unwrap(),
            "9",
            &["1/10", "4/15", "3", "7"][..],
        ),
    ];
    for (scene, until, times) in scenes {
        let long = parse_exact(until).unwrap();
        let full = solve::<SmallRational>(&scene.network, &scene.name, &SolveOptions::until(long))
            .unwrap();
        for t in times {
            let t = parse_exact(t).unwrap();
            let short = solve::<SmallRational>(
                &scene.network,
                &scene.name,
                &SolveOptions::until(t.clone()),
            )
            .unwrap();
            let prefix = full.up_to(&SmallRational::from_rational(&t));
            assert_eq!(prefix.until, short.until, "{} at {t}", scene.name);
            assert_eq!(prefix.lines, short.lines, "{} at {t}", scene.name);
            assert_eq!(
                prefix.transitions, short.transitions,
                "{} at {t}",
                scene.name
            );
            // The window read off the long run is the short run's: its
            // domain count and extremes, witnesses included.
            let top = SmallRational::from_rational(&t);
            for s in scene.network.segment_ids() {
                let window = full.segment_domains_to(s, &top);
                let here = format!("{} at {t}", scene.name);
                assert_eq!(window.len(), short.segment_domains(s).len(), "{here}");
                assert_eq!(window.extremes(), short.extremes(s), "{here}");
            }
        }
    }
}

/// A segment of length `1e-9` is a point to `f64` (every place on it
/// coincides with both ends): its profile had no piece, and reading the
/// report of a run stopped by its budget panicked in the bodies' sums
/// (found by the scene strings' property, `PROPTEST_RNG_SEED=20261224`).
/// A run refuses such a segment before solving (P-010-range); a caller of
/// the engine that does not ask still gets a profile covering the segment,
/// one piece, and a report.
#[test]
fn an_f64_segment_within_the_tolerance_still_has_a_profile_and_a_report() {
    use exactwave::engine::{SolveOptions, solve};
    use exactwave::render::{Report, render_json, render_text};
    let scene = Scene::from_toml_str(
        include_str!("data/f64-point-segment.toml"),
        "f64-point-segment",
    )
    .unwrap();
    let fields: Vec<String> = scene
        .network
        .unrepresentable::<f64>()
        .iter()
        .map(|p| p.to_string())
        .collect();
    assert_eq!(fields.len(), 2, "{fields:?}");
    assert!(fields[0].starts_with(r#"segment "s0": length is within the f64 backend's tolerance"#));
    assert!(fields[1].starts_with(r#"segment "s0": travel time (L / c) is within"#));
    assert!(
        scene
            .network
            .unrepresentable::<exactwave::number::SmallRational>()
            .is_empty()
    );
    let options = SolveOptions::until(q("1")).with_max_events(40);
    let stopped = solve::<f64>(&scene.network, &scene.name, &options)
        .expect_err("the budget stops it")
        .into_partial()
        .expect("a budget stop keeps its partial");
    let s0 = scene.network.find_segment("s0").expect("s0");
    let profile = stopped.profile_at(s0, &stopped.until);
    assert_eq!(profile.len(), 1, "one piece");
    assert_eq!((profile[0].x_from, profile[0].x_to), (0.0, 1e-9));
    let report = Report::new(&stopped, &[]);
    assert!(!render_text(&report).is_empty());
    assert!(!render_json(&report).is_empty());
}
