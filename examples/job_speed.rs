//! The speed of the job a user runs: `exactwave solve SCENE --until T` from
//! the scene to the printed report, split into its phases, on scenes harder
//! than the seed's, against the horizon.
//!
//! ```text
//! cargo run --release --example job_speed > examples/figures/job-speed.md
//! cargo run --example job_speed -- --quick   # first horizon of each scene only (CI)
//! ```
//!
//! Each job runs in a fresh child process (this example re-executed), so
//! that its peak resident memory (`VmHWM` of `/proc/self/status`, Linux) is
//! its own. In the child the job is what the binary does: load the scene,
//! solve (`fast`), read the report (`Report::new`: maxima, counts,
//! accounts), render it as text and as JSON. Each phase is timed over the
//! median of a few repetitions: the solves first, then the report and its
//! rendering of the last solution, since the binary runs no solve after a
//! report has started rayon's pool. The table also gives the front arrivals,
//! the state domains, the largest event-time size in bits and, for
//! comparison, the same job with `f64`.

use std::path::Path;
use std::process::Command;
use std::time::{Duration, Instant};

use exactwave::engine::{SolveOptions, solve};
use exactwave::number::{BigRational, Number, SmallRational, parse_exact};
use exactwave::render::{Report, render_json, render_text};
use exactwave::scene::Scene;

/// The jobs: scene file (under `examples/scenes/`) and horizons.
const JOBS: &[(&str, &[&str])] = &[
    ("seed-example-1.toml", &["6", "300"]),
    ("seed-example-2.toml", &["10", "240"]),
    (
        "chain-of-three-bodies.toml",
        &["12", "16", "24", "32", "40"],
    ),
    (
        "welded-unrelated-travel-times.toml",
        &["10", "20", "40", "80"],
    ),
];

/// Phase times of one job with one backend.
struct Phases {
    solve: Duration,
    results: Duration,
    render: Duration,
    arrivals: u64,
    domains: usize,
    bits: u64,
}

fn median(mut v: Vec<Duration>) -> Duration {
    v.sort();
    v[v.len() / 2]
}

/// Bits of the largest numerator or denominator of an event time.
fn bits_of<T: Number>(t: &T) -> u64 {
    let r: BigRational = t.to_rational();
    r.numer().bits().max(r.denom().bits())
}

/// The times of `run`, repeated at least three times and up to 31 while
/// two seconds have not passed (once with `quick`).
fn repeated(quick: bool, mut run: impl FnMut() -> Duration) -> Vec<Duration> {
    let start = Instant::now();
    let mut times = Vec::new();
    let enough = |runs: usize| {
        runs >= 3 || (quick && runs >= 1) || start.elapsed() >= Duration::from_secs(2) && runs >= 1
    };
    while !enough(times.len())
        || (!quick && start.elapsed() < Duration::from_secs(2) && times.len() < 31)
    {
        times.push(run());
    }
    times
}

fn phases<T: Number>(scene: &Scene, until: &BigRational, quick: bool) -> Phases {
    let options = SolveOptions::until(until.clone());
    // The solves first, then the reports of the last one: as in the
    // binary, no solve follows a report, whose halves start rayon's pool
    // (its thread spins a while after its work, and solves that followed a
    // report in a loop of whole jobs were slower than those before any).
    let mut last_solution = None;
    let solve_t = repeated(quick, || {
        let t0 = Instant::now();
        let sol = solve::<T>(&scene.network, &scene.name, &options).expect("within budget");
        let elapsed = t0.elapsed();
        last_solution = Some(sol);
        elapsed
    });
    let sol = last_solution.expect("solved");
    let (mut results_t, mut render_t) = (Vec::new(), Vec::new());
    let mut last_report = None;
    repeated(quick, || {
        let t1 = Instant::now();
        let report = Report::new(&sol, &[]);
        let t2 = Instant::now();
        let text = render_text(&report);
        let json = render_json(&report);
        let t3 = Instant::now();
        std::hint::black_box((text, json));
        results_t.push(t2 - t1);
        render_t.push(t3 - t2);
        last_report = Some(report);
        t3 - t1
    });
    let report = last_report.expect("read");
    Phases {
        solve: median(solve_t),
        results: median(results_t),
        render: median(render_t),
        arrivals: sol.stats.arrivals,
        domains: report.segments.iter().map(|s| s.domains).sum(),
        bits: sol
            .transitions
            .iter()
            .map(|t| bits_of(&t.time))
            .max()
            .unwrap_or(0),
    }
}

/// The peak resident set of this process, in KiB.
fn peak_rss_kib() -> u64 {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("VmHWM:"))
                .and_then(|l| l.split_whitespace().nth(1)?.parse().ok())
        })
        .unwrap_or(0)
}

fn ms(d: Duration) -> String {
    format!("{:.1}", d.as_secs_f64() * 1e3)
}

/// One job, in this (child) process: prints one table row.
fn child(file: &str, until: &str, quick: bool) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("examples/scenes")
        .join(file);
    let scene = Scene::from_file(&path).expect("a valid scene");
    let until = parse_exact(until).expect("a number");
    let fast = phases::<SmallRational>(&scene, &until, quick);
    let float = phases::<f64>(&scene, &until, quick);
    let total = fast.solve + fast.results + fast.render;
    let float_total = float.solve + float.results + float.render;
    println!(
        "| {file} | {until} | {} | {} | {} | {} | {} | {} | {} | {:.2} | {} | {:.1} | {} |",
        fast.arrivals,
        fast.domains,
        fast.bits,
        ms(fast.solve),
        ms(fast.results),
        ms(fast.render),
        ms(total),
        fast.results.as_secs_f64() / fast.solve.as_secs_f64().max(1e-9),
        ms(float_total),
        total.as_secs_f64() / float_total.as_secs_f64().max(1e-9),
        peak_rss_kib() / 1024,
    );
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let quick = args.iter().any(|a| a == "--quick");
    if let [_, flag, file, until, ..] = args.as_slice()
        && flag == "--job"
    {
        child(file, until, quick);
        return;
    }
    println!("# The job the user runs: speed by phase\n");
    println!(
        "`cargo run --release --example job_speed`, on {} (`nproc` = {}). \
         Times in ms (median of at least three runs); `fast` backend unless said; \
         results = `Report::new` (maxima, domain counts, accounts); render = text and JSON; \
         total = solve + results + render; results/solve is the ratio of the two phases; \
         f64 total is the same job with `--numbers f64`; peak RSS of the job's own process, in MiB.\n",
        std::env::consts::ARCH,
        std::thread::available_parallelism().map_or(1, |n| n.get())
    );
    println!(
        "| scene | until | arrivals | domains | bits | solve | results | render | total | results/solve | f64 total | fast/f64 | peak RSS |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|---|---|---|");
    let me = std::env::current_exe().expect("this example's path");
    for (file, horizons) in JOBS {
        let horizons = if quick { &horizons[..1] } else { horizons };
        for until in horizons {
            let mut child = Command::new(&me);
            child.args(["--job", file, until]);
            if quick {
                child.arg("--quick");
            }
            let out = child.output().expect("the child runs");
            print!("{}", String::from_utf8_lossy(&out.stdout));
        }
    }
}
