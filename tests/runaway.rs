//! The work estimate that refuses runaway scenes (`engine::check_work`)
//! must not refuse legitimate runs. It is an estimate, not a bound (a rod
//! that comes to rest carries no fronts at all): on the scenes of
//! `examples/scenes/` at their own horizons the real work is between 0.41
//! and 25 times the estimate (measured when this test was written), and
//! this test keeps it at least 0.4 times, so that the estimate refuses a
//! run only when its real work would be of the order of the budget. At the
//! horizons of the README's speed tables it stays within the default
//! budget.

use std::path::Path;

use exactwave::engine::{SolveOptions, check_work, estimated_events, solve};
use exactwave::number::{SmallRational, parse_exact};
use exactwave::scene::Scene;
use num_bigint::BigInt;

fn example(name: &str) -> Scene {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("examples/scenes")
        .join(name);
    Scene::from_file(&path).unwrap()
}

/// Every scene of `examples/scenes/` solved at its own horizon: (path, real
/// work = arrivals + gap closures, the estimate).
fn example_work() -> Vec<(String, u64, BigInt)> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/scenes");
    let mut out = Vec::new();
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_none_or(|e| e != "toml") {
            continue;
        }
        let scene = Scene::from_file(&path).unwrap();
        let until = scene.until.clone().unwrap();
        let sol = solve::<SmallRational>(
            &scene.network,
            &scene.name,
            &SolveOptions::until(until.clone()),
        )
        .unwrap();
        let work = sol.stats.arrivals + sol.stats.gap_closures;
        out.push((
            path.display().to_string(),
            work,
            estimated_events(&scene.network, &until),
        ));
    }
    out
}

#[test]
fn runaway_estimate_is_of_the_order_of_the_real_work_of_the_example_scenes() {
    let mut seen = 0;
    for (path, work, estimate) in example_work() {
        // work >= 0.4 estimate, exactly: 5 work >= 2 estimate.
        assert!(
            BigInt::from(5 * work) >= estimate.clone() * BigInt::from(2),
            "{path}: real work {work} < 0.4 × the estimate {estimate}"
        );
        seen += 1;
    }
    assert!(seen >= 5, "examples/scenes lost its scenes");
}

#[test]
fn runaway_estimate_accepts_the_readme_benchmark_horizons() {
    // The horizons of the README's speed tables.
    for (name, until) in [
        ("seed-example-1.toml", "6"),
        ("seed-example-2.toml", "240"),
        ("chain-of-three-bodies.toml", "24"),
        ("welded-unrelated-travel-times.toml", "40"),
    ] {
        let scene = example(name);
        let until = parse_exact(until).unwrap();
        assert!(
            check_work(&scene.network, &until, SolveOptions::DEFAULT_MAX_EVENTS).is_ok(),
            "{name} until {until}"
        );
    }
}

/// P-013-not-a-lower-bound: a free-free bar in uniform motion, unstrained,
/// emits no front at all (each free end sends back what arrives, which is
/// the initial wave): its work is 0 over any horizon, while the estimate
/// counts 2 × 10 / 1 = 20 arrivals up to t = 10.
#[test]
fn runaway_estimate_is_not_a_lower_bound_a_bar_in_uniform_motion_does_no_work() {
    let scene = Scene::from_toml_str(
        "until = \"10\"\n[[segment]]\nname = \"bar\"\nlength = \"1\"\narea = \"1\"\nvelocity = \"1\"\n\
         [[node]]\nname = \"a\"\nkind = \"free\"\nends = [\"bar.left\"]\n\
         [[node]]\nname = \"b\"\nkind = \"free\"\nends = [\"bar.right\"]\n",
        "uniform motion",
    )
    .unwrap();
    let until = scene.until.clone().unwrap();
    assert_eq!(estimated_events(&scene.network, &until), BigInt::from(20));
    let sol =
        solve::<SmallRational>(&scene.network, &scene.name, &SolveOptions::until(until)).unwrap();
    assert_eq!((sol.stats.arrivals, sol.stats.gap_closures), (0, 0));
}

/// P-013-not-an-upper-bound: fronts multiply at junctions, so the real work
/// can exceed the estimate many times over. The ratios are printed with
/// `cargo test --test runaway ratios -- --nocapture`; on `examples/scenes`
/// the largest is `welded-unrelated-travel-times.toml`, 8790 / 348 ≈ 25.3
/// (the smallest 95 / 234 ≈ 0.41). The test requires more than 5.
#[test]
fn runaway_estimate_is_not_an_upper_bound_work_over_estimate_ratios() {
    let mut largest = (0u64, BigInt::from(1), String::new());
    for (path, work, estimate) in example_work() {
        println!("{path}: work {work}, estimate {estimate}");
        // work / estimate > largest.0 / largest.1, exactly.
        if BigInt::from(work) * &largest.1 > BigInt::from(largest.0) * &estimate {
            largest = (work, estimate, path);
        }
    }
    assert!(
        BigInt::from(largest.0) > largest.1.clone() * BigInt::from(5),
        "largest work / estimate: {} / {} ({})",
        largest.0,
        largest.1,
        largest.2
    );
}

/// P-013-longest-horizon: the horizon a refusal suggests,
/// `max_events / (2 Σ 1/τ)`, is exactly the longest the budget accepts: at
/// it the estimate is `max_events`, a hair later it is one more.
#[test]
fn runaway_refusal_suggests_exactly_the_longest_accepted_horizon() {
    for (name, max_events) in [
        ("seed-example-1.toml", 1000u64),
        ("seed-example-2.toml", 77),
    ] {
        let scene = example(name);
        let long = parse_exact("1e9").unwrap();
        let refused = check_work(&scene.network, &long, max_events).unwrap_err();
        let longest = refused.until_within_budget.clone();
        assert_eq!(
            estimated_events(&scene.network, &longest),
            BigInt::from(max_events),
            "{name}"
        );
        assert!(
            check_work(&scene.network, &longest, max_events).is_ok(),
            "{name}"
        );
        let later = longest + parse_exact("1e-30").unwrap();
        assert_eq!(
            estimated_events(&scene.network, &later),
            BigInt::from(max_events + 1),
            "{name}"
        );
        assert!(
            check_work(&scene.network, &later, max_events).is_err(),
            "{name}"
        );
    }
}
