//! The `exactwave` command line: `exactwave` solves the seed's Example 1;
//! `exactwave solve SCENE.toml` solves a scene file.

use std::process::ExitCode;

use clap::{Parser, Subcommand, ValueEnum};
use num_rational::BigRational;

use exactwave::engine::{SolveError, SolveOptions, solve};
use exactwave::network::{Item, Problem, Problems, unrepresentable_value};
use exactwave::number::{Number, SmallRational, parse_exact};
use exactwave::render::{Probe, Report, render_json, render_text};
use exactwave::scene::{Scene, SceneError};

#[derive(Parser)]
#[command(
    name = "exactwave",
    version,
    about = "Exact longitudinal waves in rod systems: collisions, separations, extreme strains, energy and momentum, with no rounding."
)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Subcommand)]
enum Command {
    /// Solve a scene file exactly and report.
    Solve(SolveArgs),
}

#[derive(clap::Args)]
struct SolveArgs {
    /// The scene file (TOML).
    scene: std::path::PathBuf,
    /// Horizon, an exact number ("6", "37/20", "0.5"); overrides the scene's `until`.
    #[arg(long)]
    until: Option<String>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    format: Format,
    /// Stop with an error after this many events (front arrivals and gap closures).
    #[arg(long, default_value_t = SolveOptions::DEFAULT_MAX_EVENTS)]
    max_events: u64,
    /// Report the state at a section: SEGMENT:X:T, with X from the segment's left end (repeatable).
    #[arg(long = "probe", value_name = "SEGMENT:X:T")]
    probes: Vec<String>,
    /// Number backend: `fast` (exact, machine words promoted to big integers when needed),
    /// `exact` (BigRational throughout; the reference) or `f64` (floating point, with a tolerance).
    #[arg(long, value_enum, default_value_t = Numbers::Fast)]
    numbers: Numbers,
}

#[derive(Clone, Copy, ValueEnum)]
enum Numbers {
    Fast,
    Exact,
    F64,
}

#[derive(Clone, Copy, ValueEnum)]
enum Format {
    Text,
    Json,
}

/// A failure and the exit status it gets: 2 for bad input, 1 otherwise.
enum Failure {
    BadInput(anyhow::Error),
    Run(anyhow::Error),
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let outcome = match cli.command {
        None => {
            let run = RunOptions {
                until: None,
                format: Format::Text,
                max_events: SolveOptions::DEFAULT_MAX_EVENTS,
                numbers: Numbers::Fast,
            };
            run_scene(Scene::seed_example_1(), &run, &[])
        }
        Some(Command::Solve(args)) => solve_file(args),
    };
    match outcome {
        Ok(text) => {
            print!("{text}");
            ExitCode::SUCCESS
        }
        Err(Failure::BadInput(e)) => {
            eprintln!("error: {e:#}");
            ExitCode::from(2)
        }
        Err(Failure::Run(e)) => {
            eprintln!("error: {e:#}");
            ExitCode::from(1)
        }
    }
}

/// What a run needs besides the scene and the probes.
struct RunOptions {
    until: Option<String>,
    format: Format,
    max_events: u64,
    numbers: Numbers,
}

fn solve_file(args: SolveArgs) -> Result<String, Failure> {
    let scene =
        Scene::from_file(&args.scene).map_err(|e: SceneError| Failure::BadInput(e.into()))?;
    let run = RunOptions {
        until: args.until,
        format: args.format,
        max_events: args.max_events,
        numbers: args.numbers,
    };
    run_scene(scene, &run, &args.probes)
}

fn run_scene(scene: Scene, run: &RunOptions, probes: &[String]) -> Result<String, Failure> {
    let mut problems = Vec::new();
    let until = match run.until.as_deref() {
        Some(text) => match parse_exact(text) {
            Ok(u) if u < BigRational::from_integer(0.into()) => {
                let message = format!("must be >= 0, got {u}");
                problems.push(Problem::new(Item::Option("--until".into()), None, message));
                None
            }
            Ok(u) => Some(u),
            Err(e) => {
                let message = e.to_string();
                problems.push(Problem::new(Item::Option("--until".into()), None, message));
                None
            }
        },
        None => {
            if scene.until.is_none() {
                let message = "is missing: give it in the scene or with --until";
                problems.push(Problem::new(Item::Scene, Some("until"), message));
            }
            scene.until.clone()
        }
    };
    let probes: Vec<Probe> = probes
        .iter()
        .filter_map(|p| parse_probe(&scene, p, until.as_ref(), &mut problems))
        .collect();
    if !problems.is_empty() {
        return Err(Failure::BadInput(Problems(problems).into()));
    }
    let until = until.expect("checked above");
    let until_item = match run.until {
        Some(_) => (Item::Option("--until".into()), None),
        None => (Item::Scene, Some("until")),
    };
    let options = SolveOptions {
        until,
        max_events: run.max_events,
    };
    let report = match run.numbers {
        Numbers::Fast => report::<SmallRational>(&scene, &options, &probes, until_item),
        Numbers::Exact => report::<BigRational>(&scene, &options, &probes, until_item),
        Numbers::F64 => report::<f64>(&scene, &options, &probes, until_item),
    }?;
    Ok(match run.format {
        Format::Text => render_text(&report),
        Format::Json => render_json(&report) + "\n",
    })
}

/// Solves with one number backend and reads the report off the solution;
/// first refuses every value the backend cannot represent (exit 2).
fn report<T: Number>(
    scene: &Scene,
    options: &SolveOptions,
    probes: &[Probe],
    (until_item, until_field): (Item, Option<&str>),
) -> Result<Report, Failure> {
    let mut problems = scene.network.unrepresentable::<T>();
    problems.extend(unrepresentable_value::<T>(
        &until_item,
        until_field,
        &options.until,
    ));
    if !problems.is_empty() {
        return Err(Failure::BadInput(Problems(problems).into()));
    }
    let solution = solve::<T>(&scene.network, &scene.name, options).map_err(|e: SolveError| {
        Failure::Run(anyhow::Error::from(e).context(format!("solving {:?}", scene.name)))
    })?;
    Ok(Report::new(&solution, probes))
}

/// `SEGMENT:X:T` → a probe, or problems naming the option and the part.
fn parse_probe(
    scene: &Scene,
    text: &str,
    until: Option<&BigRational>,
    problems: &mut Vec<Problem>,
) -> Option<Probe> {
    let item = Item::Option(format!("--probe {text:?}"));
    let parts: Vec<&str> = text.rsplitn(3, ':').collect();
    let [t, x, segment] = parts.as_slice() else {
        problems.push(Problem::new(
            item,
            None,
            "must be SEGMENT:X:T, e.g. rod2:0.1:1.9",
        ));
        return None;
    };
    let mut ok = true;
    let mut bad = |field: &str, message: String| {
        problems.push(Problem::new(item.clone(), Some(field), message));
        ok = false;
    };
    let id = scene.network.find_segment(segment);
    if id.is_none() {
        bad(
            "SEGMENT",
            format!("{segment:?} is not a segment of the scene"),
        );
    }
    let x = parse_exact(x).map_err(|e| bad("X", e.to_string())).ok();
    let t = parse_exact(t).map_err(|e| bad("T", e.to_string())).ok();
    let zero = BigRational::from_integer(0.into());
    if let (Some(id), Some(x)) = (id, &x) {
        let length = &scene.network.segment(id).length;
        if *x < zero || x > length {
            bad(
                "X",
                format!("must be within the segment, 0 <= X <= {length}, got {x}"),
            );
        }
    }
    if let (Some(t), Some(until)) = (&t, until)
        && (*t < zero || t > until)
    {
        bad(
            "T",
            format!("must be within the solved time, 0 <= T <= {until}, got {t}"),
        );
    }
    if !ok {
        return None;
    }
    Some(Probe {
        segment: id?,
        x: x?,
        t: t?,
    })
}
