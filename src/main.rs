//! The `exactwave` command line: `exactwave` solves the seed's Example 1;
//! `exactwave solve SCENE.toml` solves a scene file.

use std::process::ExitCode;

use clap::{Parser, Subcommand, ValueEnum};
use num_rational::BigRational;

use exactwave::engine::{SolveError, SolveOptions, solve};
use exactwave::network::{Item, Problem, Problems};
use exactwave::number::{Number, SmallRational, parse_exact};
use exactwave::render::{
    Probe, Report, TableFormat, render_json, render_text, write_report_tables,
};
use exactwave::scene::{Scene, SceneError};

mod commands;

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
    /// Every state domain of every segment, exact, in the seed's labels.
    Domains(commands::DomainsArgs),
    /// The exact history of one quantity at one section (a strain gauge).
    History(commands::HistoryArgs),
    /// The characteristics diagram (x–t plane) as SVG.
    Lattice(commands::LatticeArgs),
    /// A plot as SVG: a gap, a contact force, a profile along x, or the energy per body.
    Plot(commands::PlotArgs),
    /// One self-contained HTML page: tables, the diagram and the plots.
    Report(commands::ReportArgs),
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
    /// With --format md|latex|csv: how numbers are written.
    #[command(flatten)]
    style: commands::StyleArgs,
    /// With --format md|latex|csv: only this table.
    #[arg(long, value_enum)]
    table: Option<commands::TableArg>,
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
    Md,
    Latex,
    Csv,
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
                tables: None,
            };
            run_scene(Scene::seed_example_1(), &run, &[])
        }
        Some(Command::Solve(args)) => solve_file(args),
        Some(Command::Domains(args)) => commands::domains(args),
        Some(Command::History(args)) => commands::history(args),
        Some(Command::Lattice(args)) => commands::lattice(args),
        Some(Command::Plot(args)) => commands::plot(args),
        Some(Command::Report(args)) => commands::report(args),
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
    /// For the table formats: which tables and how numbers are written.
    tables: Option<(
        Vec<exactwave::render::ReportTable>,
        exactwave::render::NumberStyle,
    )>,
}

fn solve_file(args: SolveArgs) -> Result<String, Failure> {
    let scene =
        Scene::from_file(&args.scene).map_err(|e: SceneError| Failure::BadInput(e.into()))?;
    let run = RunOptions {
        until: args.until,
        format: args.format,
        max_events: args.max_events,
        numbers: args.numbers,
        tables: Some((commands::tables(args.table), args.style.style())),
    };
    run_scene(scene, &run, &args.probes)
}

fn run_scene(scene: Scene, run: &RunOptions, probes: &[String]) -> Result<String, Failure> {
    let mut problems = Vec::new();
    let until = horizon(&scene, run.until.as_deref(), &mut problems);
    let probes: Vec<Probe> = probes
        .iter()
        .filter_map(|p| parse_probe(&scene, p, until.as_ref(), &mut problems))
        .collect();
    if !problems.is_empty() {
        return Err(Failure::BadInput(Problems(problems).into()));
    }
    let until = until.expect("checked above");
    let options = SolveOptions {
        until,
        max_events: run.max_events,
    };
    let report = match run.numbers {
        Numbers::Fast => report::<SmallRational>(&scene, &options, &probes),
        Numbers::Exact => report::<BigRational>(&scene, &options, &probes),
        Numbers::F64 => report::<f64>(&scene, &options, &probes),
    };
    let text = match run.format {
        Format::Text => render_text(&report),
        Format::Json => render_json(&report) + "\n",
        Format::Md | Format::Latex | Format::Csv => {
            let format = match run.format {
                Format::Md => TableFormat::Markdown,
                Format::Latex => TableFormat::Latex,
                _ => TableFormat::Csv,
            };
            let (tables, style) = run.tables.clone().unwrap_or_default();
            let mut out = Vec::new();
            write_report_tables(&report, &tables, format, style, &mut out)
                .expect("writing to memory cannot fail");
            String::from_utf8(out).expect("tables are UTF-8")
        }
    };
    match &report.stopped {
        None => Ok(text),
        Some(why) => {
            // What was solved is still printed, then the run fails.
            print!("{text}");
            Err(Failure::Run(
                anyhow::anyhow!("{why}; raise --max-events or shorten --until")
                    .context(format!("solving {:?}", scene.name)),
            ))
        }
    }
}

/// The horizon: `--until` if given, else the scene's; problems if neither
/// or if malformed.
fn horizon(scene: &Scene, until: Option<&str>, problems: &mut Vec<Problem>) -> Option<BigRational> {
    match until {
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
    }
}

/// Solves with one number backend and reads the report off the solution
/// (off the partial solution, marked incomplete, when the budget ran out).
fn report<T: Number>(scene: &Scene, options: &SolveOptions, probes: &[Probe]) -> Report {
    match solve::<T>(&scene.network, &scene.name, options) {
        Ok(solution) => Report::new(&solution, probes),
        Err(e) => {
            let SolveError::EventBudget { partial, .. } = &e;
            let solved = partial.until.to_rational();
            let within: Vec<Probe> = probes.iter().filter(|p| p.t <= solved).cloned().collect();
            Report::new(partial, &within).stopped(e.to_string())
        }
    }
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
    let section = parse_section(scene, &item, segment, x, problems);
    let t = parse_time(&item, "T", t, until, problems);
    let ((segment, x), t) = (section?, t?);
    Some(Probe { segment, x, t })
}

/// `SEGMENT` and `X` of a section → the segment and `x`, or problems
/// naming the option and the part.
fn parse_section(
    scene: &Scene,
    item: &Item,
    segment: &str,
    x: &str,
    problems: &mut Vec<Problem>,
) -> Option<(exactwave::network::SegmentId, BigRational)> {
    let mut bad = |field: &str, message: String| {
        problems.push(Problem::new(item.clone(), Some(field), message));
    };
    let id = scene.network.find_segment(segment);
    if id.is_none() {
        bad(
            "SEGMENT",
            format!("{segment:?} is not a segment of the scene"),
        );
    }
    let x = parse_exact(x).map_err(|e| bad("X", e.to_string())).ok();
    let (id, x) = (id?, x?);
    let length = &scene.network.segment(id).length;
    if x < BigRational::from_integer(0.into()) || x > *length {
        bad(
            "X",
            format!("must be within the segment, 0 <= X <= {length}, got {x}"),
        );
        return None;
    }
    Some((id, x))
}

/// A time within `[0, until]`, or a problem naming the option and field.
fn parse_time(
    item: &Item,
    field: &str,
    t: &str,
    until: Option<&BigRational>,
    problems: &mut Vec<Problem>,
) -> Option<BigRational> {
    let mut bad = |message: String| {
        problems.push(Problem::new(item.clone(), Some(field), message));
    };
    let t = parse_exact(t).map_err(|e| bad(e.to_string())).ok()?;
    if let Some(until) = until
        && (t < BigRational::from_integer(0.into()) || t > *until)
    {
        bad(format!(
            "must be within the solved time, 0 <= {field} <= {until}, got {t}"
        ));
        return None;
    }
    Some(t)
}
