//! Speed against error: every backend and grid resolution on the benchmark
//! scenes, scored against the exact solution.
//!
//! `cargo run --release --example speed_vs_error [-- --quick]`
//!
//! Columns: median wall time of `solve` (or of the grid run); front
//! arrivals per second (`Solution::stats.arrivals`, event backends only);
//! the largest event-time error and the largest per-segment `max |strain|`
//! error against the exact result; and whether the discrete outcome — the
//! number, kinds and order of collisions and separations — is right.
//! `f64-raw` is the same floating-point run without any tolerance (exact
//! zero tests, `f64::total_cmp`), to show what the tolerance of the `f64`
//! backend buys.

use std::cmp::Ordering;
use std::time::{Duration, Instant};

use exactwave::baseline::{
    Comparison, GridOptions, compare, extremes_f64, max_abs_difference, scenes, solve_grid,
    transitions_f64,
};
use exactwave::engine::{SolveOptions, solve};
use exactwave::number::{BigRational, Number, SmallRational};
use exactwave::results::Solution;

/// `f64` decided literally: no tolerance anywhere.
#[derive(Debug, Clone, Copy, PartialEq)]
struct RawF64(f64);

impl Number for RawF64 {
    const NAME: &'static str = "f64-raw";
    const EXACT: bool = false;
    fn zero() -> Self {
        RawF64(0.0)
    }
    fn one() -> Self {
        RawF64(1.0)
    }
    fn from_integer(n: i64) -> Self {
        RawF64(n as f64)
    }
    fn from_rational(r: &BigRational) -> Self {
        RawF64(f64::from_rational(r))
    }
    fn to_rational(&self) -> BigRational {
        self.0.to_rational()
    }
    fn to_f64(&self) -> f64 {
        self.0
    }
    fn plus(&self, rhs: &Self) -> Self {
        RawF64(self.0 + rhs.0)
    }
    fn minus(&self, rhs: &Self) -> Self {
        RawF64(self.0 - rhs.0)
    }
    fn times(&self, rhs: &Self) -> Self {
        RawF64(self.0 * rhs.0)
    }
    fn divided_by(&self, rhs: &Self) -> Self {
        RawF64(self.0 / rhs.0)
    }
    fn negated(&self) -> Self {
        RawF64(-self.0)
    }
    fn total_cmp(&self, other: &Self) -> Ordering {
        self.0.total_cmp(&other.0)
    }
    fn sign(&self) -> Ordering {
        self.0.partial_cmp(&0.0).unwrap_or(Ordering::Equal)
    }
}

/// Median wall time of `run`, repeated until about `budget` is spent.
fn median<R>(budget: Duration, mut run: impl FnMut() -> R) -> (Duration, R) {
    let start = Instant::now();
    let mut result = run();
    let first = start.elapsed();
    let reps = if first.is_zero() {
        31
    } else {
        (budget.as_secs_f64() / first.as_secs_f64()).clamp(1.0, 31.0) as usize
    };
    let mut times = vec![first];
    for _ in 1..reps {
        let t = Instant::now();
        result = run();
        times.push(t.elapsed());
    }
    times.sort();
    (times[times.len() / 2], result)
}

struct Row {
    method: String,
    time: Duration,
    arrivals: Option<u64>,
    cmp: Comparison,
    strain_error: f64,
}

fn fmt_time(d: Duration) -> String {
    let s = d.as_secs_f64();
    if s >= 1.0 {
        format!("{s:.2} s")
    } else if s >= 1e-3 {
        format!("{:.2} ms", s * 1e3)
    } else {
        format!("{:.1} µs", s * 1e6)
    }
}

fn event_row<T: Number>(
    scene: &scenes::BenchScene,
    budget: Duration,
    exact: &Solution<SmallRational>,
    exact_strain: &[f64],
) -> Option<Row> {
    let options = SolveOptions::until(scene.until.clone());
    let (time, sol) = median(budget, || solve::<T>(&scene.network, &scene.name, &options));
    let sol = sol.ok()?;
    let strain_error = if T::EXACT {
        0.0
    } else {
        max_abs_difference(exact_strain, &extremes_f64(&sol).0)
    };
    Some(Row {
        method: T::NAME.to_string(),
        time,
        arrivals: Some(sol.stats.arrivals),
        cmp: compare(exact, &transitions_f64(&sol)),
        strain_error,
    })
}

fn main() {
    let quick = std::env::args().any(|a| a == "--quick");
    let budget = Duration::from_millis(if quick { 100 } else { 400 });
    let resolutions: &[usize] = if quick {
        &[10, 100]
    } else {
        &[10, 30, 100, 300, 1000]
    };
    // Grid runs above this many cell-steps are skipped (too slow to be a
    // candidate anyway).
    let grid_budget: f64 = if quick { 2e7 } else { 3e8 };
    println!(
        "| scene | method | median time | arrivals/s | max event-time error | max strain error | outcome (transitions: got/exact) |"
    );
    println!("|---|---|---:|---:|---:|---:|---|");
    for scene in scenes::all() {
        let options = SolveOptions::until(scene.until.clone());
        // The reference, and the check that the fast backend is bit-identical.
        let big =
            solve::<BigRational>(&scene.network, &scene.name, &options).expect("within budget");
        let fast =
            solve::<SmallRational>(&scene.network, &scene.name, &options).expect("within budget");
        let identical = big.transitions.len() == fast.transitions.len()
            && big
                .transitions
                .iter()
                .zip(&fast.transitions)
                .all(|(a, b)| a.time == b.time.to_rational())
            && big.lines.iter().zip(&fast.lines).all(|(a, b)| {
                a.initial == b.initial.to_rational()
                    && a.emissions.len() == b.emissions.len()
                    && a.emissions
                        .iter()
                        .zip(&b.emissions)
                        .all(|(x, y)| x.0 == y.0.to_rational() && x.1 == y.1.to_rational())
            });
        assert!(
            identical,
            "{}: SmallRational differs from BigRational",
            scene.name
        );
        let (exact_strain, _) = extremes_f64(&fast);
        let mut rows = Vec::new();
        rows.extend(event_row::<BigRational>(
            &scene,
            budget,
            &fast,
            &exact_strain,
        ));
        rows.extend(event_row::<SmallRational>(
            &scene,
            budget,
            &fast,
            &exact_strain,
        ));
        rows.extend(event_row::<f64>(&scene, budget, &fast, &exact_strain));
        rows.extend(event_row::<RawF64>(&scene, budget, &fast, &exact_strain));
        let until = scene.until.to_f64();
        for &res in resolutions {
            let probe = solve_grid(
                &scene.network,
                &GridOptions {
                    cells_per_shortest: 1,
                    until: until.min(1e-9),
                },
            );
            let cells = probe.total_cells() as f64 * res as f64;
            let steps = until / (probe.dt / res as f64);
            if cells * steps > grid_budget {
                continue;
            }
            let grid_options = GridOptions {
                cells_per_shortest: res,
                until,
            };
            let (time, g) = median(budget, || solve_grid(&scene.network, &grid_options));
            rows.push(Row {
                method: format!("grid {res}"),
                time,
                arrivals: None,
                cmp: compare(&fast, &g.transitions),
                strain_error: max_abs_difference(&exact_strain, &g.max_abs_strain),
            });
        }
        for r in rows {
            let rate = r.arrivals.map_or("-".to_string(), |a| {
                format!("{:.3e}", a as f64 / r.time.as_secs_f64())
            });
            println!(
                "| {} | {} | {} | {} | {:.1e} | {:.1e} | {} ({}/{}) |",
                scene.name,
                r.method,
                fmt_time(r.time),
                rate,
                r.cmp.max_time_error,
                r.strain_error,
                if r.cmp.outcome_right {
                    "right"
                } else {
                    "WRONG"
                },
                r.cmp.other_count,
                r.cmp.exact_count,
            );
        }
    }
}
