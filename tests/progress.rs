//! The progress reports a long run gives its front end
//! (`engine::solve_with_progress`): one every 4096 events, with the events
//! counted so far and a simulated time that only grows up to the horizon.

use std::cell::RefCell;
use std::path::Path;

use exactwave::engine::{Progress, SolveOptions, solve_with_progress};
use exactwave::number::{Number, SmallRational};
use exactwave::scene::Scene;

/// Every report `(reached, until, events)`.
#[derive(Default)]
struct Recorder(RefCell<Vec<(f64, f64, u64)>>);

impl Progress for Recorder {
    fn solving(&self, reached: f64, until: f64, events: u64) {
        self.0.borrow_mut().push((reached, until, events));
    }
}

#[test]
fn progress_is_reported_every_4096_events() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("examples/scenes/welded-unrelated-travel-times.toml");
    let scene = Scene::from_file(&path).unwrap();
    let until = scene.until.clone().unwrap();
    let recorder = Recorder::default();
    let sol = solve_with_progress::<SmallRational>(
        &scene.network,
        &scene.name,
        &SolveOptions::until(until.clone()),
        &recorder,
    )
    .unwrap();
    let events = sol.stats.arrivals + sol.stats.gap_closures;
    let reports = recorder.0.into_inner();
    // The scene is long enough for more than one report.
    assert!(events >= 2 * 4096, "{events} events");
    let counts: Vec<u64> = reports.iter().map(|r| r.2).collect();
    let expected: Vec<u64> = (1..=events / 4096).map(|k| k * 4096).collect();
    assert_eq!(counts, expected);
    // The horizon as a double (a report is for a progress bar, not exact).
    let horizon = until.to_f64();
    let mut last = 0.0;
    for &(reached, until, _) in &reports {
        assert!((until - horizon).abs() <= 1e-12 * horizon, "{reports:?}");
        assert!(last <= reached && reached <= until, "{reports:?}");
        last = reached;
    }
}
