//! Speed against error: every backend and grid resolution on the benchmark
//! scenes, scored against the exact solution, then how time, memory and the
//! size of the exact numbers grow.
//!
//! ```text
//! cargo run --release --example speed_vs_error -- [--quick] [--svg PATH]
//!     [--no-scaling] [--profile BACKEND SCENE REPS]
//! ```
//!
//! - the Markdown tables go to stdout; the plot of wall time against
//!   event-time error to `PATH` (default `target/speed-vs-error.svg`);
//! - `--quick`: shorter timing budgets and fewer grid resolutions;
//! - `--profile exact|fast|f64 N REPS`: only solves scene `N` (index into
//!   `scenes::all()`) `REPS` times, for a profiler (`valgrind
//!   --tool=callgrind`).
//!
//! Columns of the main table:
//! - *median time*: median wall time of `solve` (or of one grid run) over
//!   repetitions filling a budget (at least one run);
//! - *arrivals/s*: front arrivals at nodes (`Solution::stats.arrivals`) per
//!   second of median time, event backends only; for the grid, cell updates
//!   per second;
//! - *peak heap*: the largest number of heap bytes live at once during one
//!   run, above what was live before it (a counting global allocator in this
//!   example: requested sizes, without allocator overhead, stack or code);
//! - *event-time error*: the largest `|t - t_exact|` over the collisions and
//!   separations matched per constraint (k-th with k-th);
//! - *strain error*: the largest difference of per-segment `max |strain|`;
//! - *outcome*: right when the number, kinds and order of collisions and
//!   separations are the exact ones.
//!
//! `f64-raw` is the `f64` event algorithm with no tolerance at all (exact
//! zero tests), `grid N` the grid baseline with `N` cells across the
//! shortest segment (its default tolerance 1e-9), `grid N tol 0` the grid
//! deciding literally and `grid N leapfrog ends` with plain leapfrog end
//! nodes (the baseline's earlier defect).

use std::alloc::{GlobalAlloc, Layout, System};
use std::cmp::Ordering;
use std::sync::atomic::{AtomicUsize, Ordering::Relaxed};
use std::time::{Duration, Instant};

use exactwave::baseline::grid::EndUpdate;
use exactwave::baseline::{
    Comparison, GridOptions, compare, extremes_f64, max_abs_difference, scenes, solve_grid,
    transitions_f64,
};
use exactwave::engine::{SolveOptions, solve};
use exactwave::number::{BigRational, Number, SmallRational};
use exactwave::results::Solution;
use num_bigint::BigInt;

/// Counts live heap bytes and their peak.
struct Counting;

static LIVE: AtomicUsize = AtomicUsize::new(0);
static PEAK: AtomicUsize = AtomicUsize::new(0);

fn grew(by: usize) {
    let now = LIVE.fetch_add(by, Relaxed) + by;
    PEAK.fetch_max(now, Relaxed);
}

// SAFETY: every call is forwarded to `System` unchanged; only counters are
// added.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let p = unsafe { System.alloc(layout) };
        if !p.is_null() {
            grew(layout.size());
        }
        p
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) };
        LIVE.fetch_sub(layout.size(), Relaxed);
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        let p = unsafe { System.realloc(ptr, layout, new_size) };
        if !p.is_null() {
            if new_size >= layout.size() {
                grew(new_size - layout.size());
            } else {
                LIVE.fetch_sub(layout.size() - new_size, Relaxed);
            }
        }
        p
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

/// Runs `run` once and returns its result with the peak heap bytes above
/// the live bytes before it.
fn peak_heap<R>(run: impl FnOnce() -> R) -> (R, usize) {
    let base = LIVE.load(Relaxed);
    PEAK.store(base, Relaxed);
    let r = run();
    (r, PEAK.load(Relaxed).saturating_sub(base))
}

/// `f64` decided literally: no tolerance anywhere.
#[derive(Debug, Clone, Copy, PartialEq)]
struct RawF64(f64);

impl Number for RawF64 {
    const NAME: &'static str = "f64-raw";
    const EXACT: bool = false;
    type Sum = exactwave::number::PairwiseSum<Self>;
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
    fn coincides(&self, other: &Self) -> bool {
        self.0 == other.0
    }
    fn sign(&self) -> Ordering {
        self.0.partial_cmp(&0.0).unwrap_or(Ordering::Equal)
    }
}

/// Median wall time of `run`, repeated until about `budget` is spent (at
/// most 31 runs), the peak heap of its first run, and its last result.
fn measure<R>(budget: Duration, mut run: impl FnMut() -> R) -> (Duration, usize, R) {
    let start = Instant::now();
    let (mut result, heap) = peak_heap(&mut run);
    let first = start.elapsed();
    let reps = if first.is_zero() {
        31
    } else {
        (budget.as_secs_f64() / first.as_secs_f64()).clamp(1.0, 31.0) as usize
    };
    let mut times = vec![first];
    for _ in 1..reps {
        drop(result);
        let t = Instant::now();
        result = run();
        times.push(t.elapsed());
    }
    times.sort();
    (times[times.len() / 2], heap, result)
}

#[derive(Clone, Copy, PartialEq)]
enum Kind {
    Exact,
    Fast,
    Float,
    RawFloat,
    Grid,
}

struct Row {
    method: String,
    kind: Kind,
    time: Duration,
    /// Arrivals (event backends) or cell updates (grid).
    work: u64,
    heap: usize,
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

fn fmt_bytes(b: usize) -> String {
    if b >= 1 << 20 {
        format!("{:.1} MiB", b as f64 / (1u64 << 20) as f64)
    } else if b >= 1 << 10 {
        format!("{:.1} KiB", b as f64 / 1024.0)
    } else {
        format!("{b} B")
    }
}

fn fmt_err(e: f64) -> String {
    if e == 0.0 {
        "0".to_string()
    } else {
        format!("{e:.1e}")
    }
}

fn event_row<T: Number>(
    scene: &scenes::BenchScene,
    budget: Duration,
    exact: &Solution<SmallRational>,
    exact_strain: &[f64],
) -> Option<Row> {
    let options = SolveOptions::until(scene.until.clone());
    let (time, heap, sol) = measure(budget, || solve::<T>(&scene.network, &scene.name, &options));
    let sol = sol.ok()?;
    let strain_error = max_abs_difference(exact_strain, &extremes_f64(&sol).0);
    let kind = match T::NAME {
        "exact" => Kind::Exact,
        "fast" => Kind::Fast,
        "f64" => Kind::Float,
        _ => Kind::RawFloat,
    };
    Some(Row {
        method: T::NAME.to_string(),
        kind,
        time,
        work: sol.stats.arrivals,
        heap,
        cmp: compare(exact, &transitions_f64(&sol)),
        strain_error,
    })
}

/// Cells times steps of a grid run, without running it.
fn grid_work(scene: &scenes::BenchScene, res: usize) -> f64 {
    let until = scene.until.to_f64();
    let probe = solve_grid(&scene.network, &GridOptions::new(res, 0.0));
    probe.total_cells() as f64 * (until / probe.dt)
}

fn grid_row(
    scene: &scenes::BenchScene,
    budget: Duration,
    exact: &Solution<SmallRational>,
    exact_strain: &[f64],
    options: GridOptions,
    label: String,
) -> Row {
    let (time, heap, g) = measure(budget, || solve_grid(&scene.network, &options));
    Row {
        method: label,
        kind: Kind::Grid,
        time,
        work: g.total_cells() as u64 * g.steps,
        heap,
        cmp: compare(exact, &g.transitions),
        strain_error: max_abs_difference(exact_strain, &g.max_abs_strain),
    }
}

fn bits(n: &BigInt) -> u64 {
    n.bits()
}

/// Largest numerator and denominator bit sizes over the line histories
/// (emission times and values, and initial values) up to each checkpoint.
fn bit_growth(sol: &Solution<BigRational>, checkpoints: &[BigRational]) -> Vec<(u64, u64)> {
    checkpoints
        .iter()
        .map(|cp| {
            let mut nb = 0;
            let mut db = 0;
            for line in &sol.lines {
                let mut see = |r: &BigRational| {
                    nb = nb.max(bits(r.numer()));
                    db = db.max(bits(r.denom()));
                };
                see(&line.initial);
                for (t, w) in &line.emissions {
                    if t > cp {
                        break;
                    }
                    see(t);
                    see(w);
                }
            }
            (nb, db)
        })
        .collect()
}

fn q(n: i64) -> BigRational {
    BigRational::from_integer(BigInt::from(n))
}

struct Args {
    quick: bool,
    svg: String,
    scaling: bool,
    profile: Option<(String, usize, usize)>,
}

fn args() -> Args {
    let mut a = Args {
        quick: false,
        svg: "target/speed-vs-error.svg".to_string(),
        scaling: true,
        profile: None,
    };
    let argv: Vec<String> = std::env::args().skip(1).collect();
    let mut i = 0;
    while i < argv.len() {
        match argv[i].as_str() {
            "--quick" => a.quick = true,
            "--no-scaling" => a.scaling = false,
            "--svg" => {
                i += 1;
                a.svg = argv.get(i).expect("--svg PATH").clone();
            }
            "--profile" => {
                let backend = argv.get(i + 1).expect("--profile BACKEND SCENE REPS");
                let scene = argv.get(i + 2).and_then(|s| s.parse().ok()).expect("SCENE");
                let reps = argv.get(i + 3).and_then(|s| s.parse().ok()).expect("REPS");
                a.profile = Some((backend.clone(), scene, reps));
                i += 3;
            }
            other => panic!("unknown argument {other}"),
        }
        i += 1;
    }
    a
}

fn profile(backend: &str, scene: usize, reps: usize) {
    let sc = &scenes::all()[scene];
    let options = SolveOptions::until(sc.until.clone());
    let mut arrivals = 0;
    for _ in 0..reps {
        arrivals += match backend {
            "exact" => {
                solve::<BigRational>(&sc.network, &sc.name, &options)
                    .unwrap()
                    .stats
                    .arrivals
            }
            "fast" => {
                solve::<SmallRational>(&sc.network, &sc.name, &options)
                    .unwrap()
                    .stats
                    .arrivals
            }
            "f64" => {
                solve::<f64>(&sc.network, &sc.name, &options)
                    .unwrap()
                    .stats
                    .arrivals
            }
            other => panic!("unknown backend {other}"),
        };
    }
    println!("{}: {reps} runs of {backend}, {arrivals} arrivals", sc.name);
}

/// One point of the plot.
struct Point {
    scene: usize,
    kind: Kind,
    time: f64,
    error: f64,
}

/// Errors below this (exact backends: 0) are drawn at it.
const FLOOR: f64 = 1e-15;

fn main() {
    let args = args();
    if let Some((backend, scene, reps)) = &args.profile {
        profile(backend, *scene, *reps);
        return;
    }
    let budget = Duration::from_millis(if args.quick { 60 } else { 300 });
    let resolutions: &[usize] = if args.quick {
        &[10, 100]
    } else {
        &[10, 30, 100, 300, 1000]
    };
    // Grid runs above this many cell updates are skipped.
    let grid_budget: f64 = if args.quick { 3e7 } else { 4e8 };
    println!("## Speed against error\n");
    println!(
        "| scene | method | median time | arrivals/s (grid: cell updates/s) | peak heap | max event-time error | max strain error | outcome (transitions got/exact) |"
    );
    println!("|---|---|---:|---:|---:|---:|---:|---|");
    let all = scenes::all();
    let mut points: Vec<Point> = Vec::new();
    for (si, scene) in all.iter().enumerate() {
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
        drop(big);
        let (exact_strain, _) = extremes_f64(&fast);
        let mut rows = Vec::new();
        rows.extend(event_row::<BigRational>(
            scene,
            budget,
            &fast,
            &exact_strain,
        ));
        rows.extend(event_row::<SmallRational>(
            scene,
            budget,
            &fast,
            &exact_strain,
        ));
        rows.extend(event_row::<f64>(scene, budget, &fast, &exact_strain));
        if scene.hard {
            rows.extend(event_row::<RawF64>(scene, budget, &fast, &exact_strain));
        }
        let until = scene.until.to_f64();
        let mut finest = None;
        let mut scene_resolutions = resolutions.to_vec();
        if scene.name.starts_with("growing") {
            // Multiples of 21 cells across the shortest (1/5) make the step
            // divide 1/3 and 2/7 too: Courant number 1 everywhere.
            scene_resolutions.extend([21, 105, 420]);
            scene_resolutions.sort_unstable();
        }
        for &res in &scene_resolutions {
            if grid_work(scene, res) > grid_budget {
                continue;
            }
            finest = Some(res);
            rows.push(grid_row(
                scene,
                budget,
                &fast,
                &exact_strain,
                GridOptions::new(res, until),
                format!("grid {res}"),
            ));
        }
        if let Some(res) = finest {
            if scene.hard || si == 0 {
                rows.push(grid_row(
                    scene,
                    budget,
                    &fast,
                    &exact_strain,
                    GridOptions {
                        tolerance: 0.0,
                        ..GridOptions::new(res, until)
                    },
                    format!("grid {res} tol 0"),
                ));
            }
            if si <= 1 {
                rows.push(grid_row(
                    scene,
                    budget,
                    &fast,
                    &exact_strain,
                    GridOptions {
                        ends: EndUpdate::Leapfrog,
                        ..GridOptions::new(res, until)
                    },
                    format!("grid {res} leapfrog ends"),
                ));
            }
        }
        for r in rows {
            let rate = format!("{:.3e}", r.work as f64 / r.time.as_secs_f64());
            println!(
                "| {} | {} | {} | {} | {} | {} | {} | {} ({}/{}) |",
                scene.name,
                r.method,
                fmt_time(r.time),
                rate,
                fmt_bytes(r.heap),
                fmt_err(r.cmp.max_time_error),
                fmt_err(r.strain_error),
                if r.cmp.outcome_right {
                    "right"
                } else {
                    "**WRONG**"
                },
                r.cmp.other_count,
                r.cmp.exact_count,
            );
            let plain_grid =
                r.kind == Kind::Grid && !r.method.contains(" tol") && !r.method.contains("ends");
            let plotted = !matches!(r.kind, Kind::RawFloat);
            if !scene.hard && plotted && (r.kind != Kind::Grid || plain_grid) {
                points.push(Point {
                    scene: si,
                    kind: r.kind,
                    time: r.time.as_secs_f64(),
                    error: r.cmp.max_time_error.max(FLOOR),
                });
            }
        }
    }
    let names: Vec<String> = all.iter().map(|s| s.name.clone()).collect();
    match plot(&args.svg, &points, &names) {
        Ok(()) => println!("\nPlot: {}", args.svg),
        Err(e) => eprintln!("plot to {} failed: {e}", args.svg),
    }
    if args.scaling {
        scaling(args.quick, budget);
    }
}

fn scaling_row<T: Number>(label: &str, sc: &scenes::BenchScene, budget: Duration) {
    let options = SolveOptions::until(sc.until.clone());
    let (time, heap, sol) = measure(budget, || solve::<T>(&sc.network, &sc.name, &options));
    match sol {
        Ok(sol) => println!(
            "| {label} | {} | {} | {} | {:.3e} | {} |",
            T::NAME,
            fmt_time(time),
            sol.stats.arrivals,
            sol.stats.arrivals as f64 / time.as_secs_f64(),
            fmt_bytes(heap)
        ),
        Err(e) => println!("| {label} | {} | failed: {e} | | | |", T::NAME),
    }
}

fn scaling(quick: bool, budget: Duration) {
    println!("\n## Scaling with the horizon (seed Example 1)\n");
    println!("| until | backend | median time | arrivals | arrivals/s | peak heap |");
    println!("|---:|---|---:|---:|---:|---:|");
    let horizons: &[i64] = if quick {
        &[10, 100, 1000]
    } else {
        &[10, 30, 100, 300, 1000, 3000]
    };
    for &h in horizons {
        let sc = scenes::seed_example_1(q(h));
        let label = h.to_string();
        scaling_row::<BigRational>(&label, &sc, budget);
        scaling_row::<SmallRational>(&label, &sc, budget);
        scaling_row::<f64>(&label, &sc, budget);
    }
    println!("\n## Scaling with the number of segments (stepped horn, until 1)\n");
    println!("| segments | backend | median time | arrivals | arrivals/s | peak heap |");
    println!("|---:|---|---:|---:|---:|---:|");
    let sizes: &[usize] = if quick {
        &[10, 50]
    } else {
        &[10, 20, 50, 100, 200]
    };
    for &n in sizes {
        let sc = scenes::stepped_horn(n, q(1));
        let label = n.to_string();
        scaling_row::<BigRational>(&label, &sc, budget);
        scaling_row::<SmallRational>(&label, &sc, budget);
        scaling_row::<f64>(&label, &sc, budget);
    }
    println!("\n## Growth of the exact numbers with time\n");
    println!(
        "Largest numerator / denominator, in bits, over every line history (emission times, wave values) up to t.\n"
    );
    println!("| scene | t | numerator bits | denominator bits |");
    println!("|---|---:|---:|---:|");
    let cases: Vec<(scenes::BenchScene, Vec<i64>)> = vec![
        (
            scenes::seed_example_1(q(1000)),
            vec![1, 3, 10, 30, 100, 300, 1000],
        ),
        (scenes::growing_denominators(q(10)), vec![1, 2, 3, 5, 10]),
        (scenes::stepped_horn(50, q(2)), vec![1, 2]),
    ];
    for (sc, cps) in cases {
        let options = SolveOptions::until(sc.until.clone());
        let sol = solve::<BigRational>(&sc.network, &sc.name, &options).expect("within budget");
        let cps: Vec<BigRational> = cps.into_iter().map(q).collect();
        for (cp, (nb, db)) in cps.iter().zip(bit_growth(&sol, &cps)) {
            println!("| {} | {cp} | {nb} | {db} |", sc.name);
        }
    }
}

fn plot(path: &str, points: &[Point], names: &[String]) -> Result<(), Box<dyn std::error::Error>> {
    use plotters::prelude::*;
    if let Some(dir) = std::path::Path::new(path).parent()
        && !dir.as_os_str().is_empty()
    {
        std::fs::create_dir_all(dir)?;
    }
    let (tmin, tmax) = points.iter().fold((f64::INFINITY, 0.0f64), |(a, b), p| {
        (a.min(p.time), b.max(p.time))
    });
    let root = SVGBackend::new(path, (960, 640)).into_drawing_area();
    root.fill(&WHITE)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(
            "Wall time against event-time error (exact backends: error 0, drawn at 1e-15)",
            ("sans-serif", 18),
        )
        .margin(12)
        .x_label_area_size(44)
        .y_label_area_size(64)
        .build_cartesian_2d(
            ((tmin / 2.0)..(tmax * 2.0)).log_scale(),
            (FLOOR / 3.0..10.0f64).log_scale(),
        )?;
    chart
        .configure_mesh()
        .x_desc("median wall time [s]")
        .y_desc("max event-time error [l/a]")
        .x_label_formatter(&|x| format!("{x:.0e}"))
        .y_label_formatter(&|y| format!("{y:.0e}"))
        .draw()?;
    let palette = [
        RGBColor(31, 119, 180),
        RGBColor(255, 127, 14),
        RGBColor(44, 160, 44),
        RGBColor(214, 39, 40),
        RGBColor(148, 103, 189),
        RGBColor(140, 86, 75),
        RGBColor(227, 119, 194),
        RGBColor(127, 127, 127),
    ];
    let mut scenes_seen: Vec<usize> = points.iter().map(|p| p.scene).collect();
    scenes_seen.dedup();
    for &s in &scenes_seen {
        let color = palette[s % palette.len()];
        let grid: Vec<(f64, f64)> = points
            .iter()
            .filter(|p| p.scene == s && p.kind == Kind::Grid)
            .map(|p| (p.time, p.error))
            .collect();
        chart
            .draw_series(LineSeries::new(grid.clone(), color.stroke_width(2)))?
            .label(format!("{} (grid: line)", names[s]))
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2))
            });
        chart.draw_series(grid.iter().map(|&c| Circle::new(c, 4, color.filled())))?;
        for p in points
            .iter()
            .filter(|p| p.scene == s && p.kind != Kind::Grid)
        {
            let c = (p.time, p.error);
            match p.kind {
                Kind::Exact => chart.draw_series([Cross::new(c, 6, color.stroke_width(2))])?,
                Kind::Fast => chart.draw_series([Rectangle::new(
                    [
                        (p.time / 1.12, p.error / 1.6),
                        (p.time * 1.12, p.error * 1.6),
                    ],
                    color.filled(),
                )])?,
                _ => chart.draw_series([TriangleMarker::new(c, 7, color.filled())])?,
            };
        }
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font(("sans-serif", 13))
        .draw()?;
    root.draw(&Text::new(
        "markers: × exact (BigRational), ■ fast (small rationals), ▲ f64 events, ● grid resolutions",
        (70, 615),
        ("sans-serif", 14),
    ))?;
    root.present()?;
    Ok(())
}
