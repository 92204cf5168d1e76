//! The speed of the job a user runs: `exactwave solve SCENE --until T` from
//! the scene to the printed report, split into its phases, on scenes harder
//! than the seed's, against the horizon.
//!
//! ```text
//! cargo run --release --example job_speed > examples/figures/job-speed.md
//! cargo run --example job_speed -- --quick   # first horizon of each scene only (CI)
//! ```
//!
//! Each run of a job is a fresh child process (this example re-executed),
//! as each run of the binary is: load the scene, solve (`fast`), read the
//! report (`Report::new`: maxima, counts, accounts), render it as text and
//! as JSON, once, then the same job with `f64` for comparison. Each phase
//! is the median over a few runs (at least three). Results / solve is
//! given twice: as the ratio of the two medians, and per run (the median
//! of each run's own ratio, with its range). The peak resident memory is
//! the runs' process's (`VmHWM` of `/proc/self/status`, Linux).
//! Repeating the phases inside one process measures something else: a
//! solve after a report is slowed by rayon's pool thread, which spins a
//! while after its work, and solves one after another are warmer than the
//! binary's one. The table also gives the front arrivals, the state
//! domains and the largest event-time size in bits.
//!
//! ```text
//! cargo run --release --example job_speed -- --job SCENE UNTIL   # one row
//! ```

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

/// Bits of the largest numerator or denominator of an event time.
fn bits_of<T: Number>(t: &T) -> u64 {
    let r: BigRational = t.to_rational();
    r.numer().bits().max(r.denom().bits())
}

/// One run of the job with one backend, as the binary runs it.
fn phases<T: Number>(scene: &Scene, until: &BigRational) -> Phases {
    let options = SolveOptions::until(until.clone());
    let t0 = Instant::now();
    let sol = solve::<T>(&scene.network, &scene.name, &options).expect("within budget");
    let t1 = Instant::now();
    let report = Report::new(&sol, &[]);
    let t2 = Instant::now();
    let text = render_text(&report);
    let json = render_json(&report);
    let t3 = Instant::now();
    std::hint::black_box((text, json));
    Phases {
        solve: t1 - t0,
        results: t2 - t1,
        render: t3 - t2,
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

/// One run, in this (child) process: prints its phases in nanoseconds,
/// the `f64` job's total, the counts and the peak RSS, on one line.
fn run(file: &str, until: &str) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("examples/scenes")
        .join(file);
    let scene = Scene::from_file(&path).expect("a valid scene");
    let until = parse_exact(until).expect("a number");
    let fast = phases::<SmallRational>(&scene, &until);
    let float = phases::<f64>(&scene, &until);
    let ns = |d: Duration| d.as_nanos().to_string();
    println!(
        "{} {} {} {} {} {} {} {}",
        ns(fast.solve),
        ns(fast.results),
        ns(fast.render),
        ns(float.solve + float.results + float.render),
        fast.arrivals,
        fast.domains,
        fast.bits,
        peak_rss_kib(),
    );
}

/// One run as its child process printed it ([`run`]): phases in
/// nanoseconds, the counts and the peak RSS in KiB.
struct Run {
    solve: u128,
    results: u128,
    render: u128,
    float_total: u128,
    arrivals: u128,
    domains: u128,
    bits: u128,
    rss_kib: u128,
}

impl Run {
    fn parse(line: &str) -> Run {
        let fields: Vec<u128> = line
            .split_whitespace()
            .map(|f| f.parse().expect("a number"))
            .collect();
        let [
            solve,
            results,
            render,
            float_total,
            arrivals,
            domains,
            bits,
            rss_kib,
        ] = fields[..]
        else {
            panic!("a run prints eight numbers, not {line:?}");
        };
        Run {
            solve,
            results,
            render,
            float_total,
            arrivals,
            domains,
            bits,
            rss_kib,
        }
    }
}

/// One job's table row: the medians of at least three runs, each in a
/// fresh process, and up to 31 while two seconds have not passed (one run
/// with `quick`).
fn job_row(file: &str, until: &str, quick: bool) -> String {
    let me = std::env::current_exe().expect("this example's path");
    let start = Instant::now();
    let mut runs: Vec<Run> = Vec::new();
    let enough = |runs: usize| {
        runs >= 3 || (quick && runs >= 1) || start.elapsed() >= Duration::from_secs(2) && runs >= 1
    };
    while !enough(runs.len())
        || (!quick && start.elapsed() < Duration::from_secs(2) && runs.len() < 31)
    {
        let out = Command::new(&me)
            .args(["--run", file, until])
            .output()
            .expect("the run's process starts");
        assert!(
            out.status.success(),
            "the run of {file} until {until} failed"
        );
        runs.push(Run::parse(&String::from_utf8_lossy(&out.stdout)));
    }
    let median = |of: fn(&Run) -> u128| Duration::from_nanos(median_of(runs.iter().map(of)) as u64);
    let (solve, results, render, float_total) = (
        median(|r| r.solve),
        median(|r| r.results),
        median(|r| r.render),
        median(|r| r.float_total),
    );
    let last = runs.last().expect("ran");
    let total = solve + results + render;
    // Each process's own ratio: the machine's speed of the moment moves
    // both of its phases, so the ratio within a run moves less than the
    // phases do across runs (in thousandths, for the median).
    let ratios: Vec<u128> = runs
        .iter()
        .map(|r| r.results * 1000 / r.solve.max(1))
        .collect();
    let per_run = format!(
        "{:.2} ({:.2}–{:.2}, {} runs)",
        median_of(ratios.iter().copied()) as f64 / 1e3,
        *ratios.iter().min().expect("ran") as f64 / 1e3,
        *ratios.iter().max().expect("ran") as f64 / 1e3,
        runs.len(),
    );
    format!(
        "| {file} | {until} | {} | {} | {} | {} | {} | {} | {} | {:.2} | {per_run} | {} | {:.1} | {} |",
        last.arrivals,
        last.domains,
        last.bits,
        ms(solve),
        ms(results),
        ms(render),
        ms(total),
        results.as_secs_f64() / solve.as_secs_f64().max(1e-9),
        ms(float_total),
        total.as_secs_f64() / float_total.as_secs_f64().max(1e-9),
        runs.iter().map(|r| r.rss_kib).max().unwrap_or(0) / 1024,
    )
}

fn median_of(values: impl Iterator<Item = u128>) -> u128 {
    let mut v: Vec<u128> = values.collect();
    v.sort_unstable();
    v[v.len() / 2]
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let quick = args.iter().any(|a| a == "--quick");
    match args.as_slice() {
        [_, flag, file, until, ..] if flag == "--run" => return run(file, until),
        [_, flag, file, until, ..] if flag == "--job" => {
            println!("{}", job_row(file, until, quick));
            return;
        }
        _ => {}
    }
    println!("# The job the user runs: speed by phase\n");
    println!(
        "`cargo run --release --example job_speed`, on {} (`nproc` = {}). \
         Times in ms (median of at least three runs, each in a fresh process, as the binary runs); `fast` backend unless said; \
         results = `Report::new` (maxima, domain counts, accounts); render = text and JSON; \
         total = solve + results + render; results/solve is the ratio of the two phases' medians, \
         per run the median of each run's own ratio (its smallest and largest, and the number of runs, in brackets); \
         f64 total is the same job with `--numbers f64`; peak RSS of the job's own process, in MiB.\n",
        std::env::consts::ARCH,
        std::thread::available_parallelism().map_or(1, |n| n.get())
    );
    println!(
        "| scene | until | arrivals | domains | bits | solve | results | render | total | results/solve | per run | f64 total | fast/f64 | peak RSS |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|");
    for (file, horizons) in JOBS {
        let horizons = if quick { &horizons[..1] } else { horizons };
        for until in horizons {
            println!("{}", job_row(file, until, quick));
        }
    }
}
