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

#[test]
fn runaway_estimate_is_of_the_order_of_the_real_work_of_the_example_scenes() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/scenes");
    let mut seen = 0;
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
        let estimate = estimated_events(&scene.network, &until);
        // work >= 0.4 estimate, exactly: 5 work >= 2 estimate.
        assert!(
            BigInt::from(5 * work) >= estimate.clone() * BigInt::from(2),
            "{}: real work {work} < 0.4 × the estimate {estimate}",
            path.display()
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
