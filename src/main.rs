//! The `exactwave` command line: `exactwave` solves the seed's Example 1;
//! `exactwave solve SCENE.toml` solves a scene file; `completions` and `man`
//! generate shell completions and the manual page.
//!
//! Every command produces its whole output as text first, then [`emit`]
//! writes it once, so that a closed pipe or an unwritable `-o` file is one
//! clean failure rather than a half-written report. A failure is a
//! [`Failure`]: its exit status (2 for bad input, 1 for a run that could not
//! finish) and the problems it lists, printed as text or, with
//! `--format json`, as one JSON object on stderr.

use std::io::{Read, Write};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use clap::{CommandFactory, Parser, Subcommand, ValueEnum};
use num_rational::BigRational;

use exactwave::engine::{
    SolveOptions, check_work, default_max_events, estimate, solve_to_the_end, solve_with_progress,
};
use exactwave::network::{Item, Problem, Problems, unrepresentable_value};
use exactwave::number::{Number, SmallRational, parse_exact};
use exactwave::render::{
    NumberStyle, Probe, Report, ReportTable, TableFormat, TextOptions, render_json,
    render_text_with, write_report_tables,
};
use exactwave::scene::{SEED_EXAMPLE_1_ORIGIN, Scene, SceneError};

mod commands;
mod map_cli;
mod sweep_cli;

const EXAMPLES: &str = "\
Examples:
  exactwave                                   solve the seed paper's Example 1
  exactwave solve scene.toml                  text report
  exactwave solve scene.toml --format json    the machine interface
  exactwave solve scene.toml --until 37/20    override the scene's horizon
  exactwave solve scene.toml --probe rod2:0.1:1.9
                                              the state at x = 0.1 of rod2, t = 1.9
  cat scene.toml | exactwave solve -          read the scene from stdin
  exactwave solve scene.toml -o report.json --format json
                                              write the report to a file
  exactwave solve scene.toml --format latex --decimals 2
                                              the tables for a paper (md | latex | csv)
  exactwave domains scene.toml                every state domain, labelled I0, I1, …
  exactwave history scene.toml --at rod2:0.1  the exact strain-gauge record at a section
  exactwave lattice scene.toml -o fig.svg     the characteristics diagram
  exactwave plot scene.toml --gap contact -o gap.svg
                                              or --force C, --profile T, --energy
  exactwave report scene.toml -o report.html  one offline page: tables, diagram, plots
  exactwave completions bash > exactwave.bash shell completions
  exactwave man > exactwave.1                 the manual page
  exactwave sweep family.toml --param lambda=1/3,2 -o rows.csv
                                              one row per grid point (resumable)
  exactwave map family.toml --x lambda=1/4:4:200 --y l1=1/10:4/5:200 -o map.svg
                                              a regime map (--boundaries b.csv)

Exit status: 0 on success, 2 for bad input (every problem is listed, each
naming its item and field), 1 when a run stops on its event budget.";

#[derive(Parser)]
#[command(
    name = "exactwave",
    version,
    about = "Exact longitudinal waves in rod systems: collisions, separations, extreme strains, energy and momentum, with no rounding.",
    long_about = "Exact longitudinal waves in rod systems: collisions, separations, extreme \
strains, energy and momentum, with no rounding.\n\n\
With no command, `exactwave` solves the seed paper's Example 1 (a uniform rod \
striking a stepped rod that rests on a rigid barrier) and prints the text report.",
    after_help = EXAMPLES
)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
}

/// The subcommands. Each has its own arguments struct and one arm in
/// [`run`]; a new subcommand adds a variant and an arm, nothing else.
#[derive(Subcommand)]
enum Command {
    /// Solve a scene file exactly and report.
    #[command(after_help = EXAMPLES)]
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
    /// A template over the grid of its parameters: one row per point (CSV or JSON lines).
    Sweep(sweep_cli::SweepArgs),
    /// A regime map over two parameters as SVG, and its boundaries bisected exactly.
    Map(map_cli::MapArgs),
    /// Print a shell completion script to stdout.
    Completions {
        /// The shell to complete for.
        #[arg(value_enum)]
        shell: clap_complete::Shell,
    },
    /// Print the manual page (roff) to stdout.
    Man,
}

#[derive(clap::Args)]
struct SolveArgs {
    /// The scene file (TOML), or `-` to read it from stdin.
    scene: PathBuf,
    /// Horizon, an exact number ("6", "37/20", "0.5"); overrides the scene's `until`.
    #[arg(long, allow_hyphen_values = true)]
    until: Option<String>,
    /// Output format (errors too: with `json` they are a JSON object on stderr).
    #[arg(long, value_enum, default_value_t = Format::Text)]
    format: Format,
    /// Write the report to FILE instead of stdout.
    #[arg(short, long, value_name = "FILE")]
    output: Option<PathBuf>,
    /// Stop after this many events (front arrivals and gap closures): with an error at a
    /// horizon (default 10000000), as "not proven" in a run to the end of impact with no
    /// horizon anywhere (default 200000).
    #[arg(long)]
    max_events: Option<u64>,
    /// Report the state at a section: SEGMENT:X:T, with X from the segment's left end (repeatable).
    #[arg(long = "probe", value_name = "SEGMENT:X:T", allow_hyphen_values = true)]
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
    /// In the text report, print every exact value whole (by default one
    /// over 60 characters is shown by its decimal and its sizes).
    #[arg(long)]
    all_digits: bool,
}

#[derive(Clone, Copy, ValueEnum)]
enum Numbers {
    Fast,
    Exact,
    F64,
}

#[derive(Clone, Copy, PartialEq, Eq, ValueEnum)]
enum Format {
    Text,
    Json,
    /// The tables for a paper: Markdown, LaTeX (booktabs) or CSV.
    Md,
    Latex,
    Csv,
}

/// Why a command failed: the exit status, the error (its chain is the text
/// message), the file it concerns and the individual problems, if any.
struct Failure {
    status: u8,
    error: anyhow::Error,
    file: Option<String>,
    problems: Vec<Problem>,
}

impl Failure {
    /// Bad input (exit 2) without a list of problems.
    fn bad_input(error: impl Into<anyhow::Error>) -> Self {
        Failure {
            status: 2,
            error: error.into(),
            file: None,
            problems: Vec::new(),
        }
    }

    /// A scene that could not be loaded (exit 2), with its problems.
    fn scene(error: SceneError) -> Self {
        Failure {
            status: 2,
            file: Some(error.origin().to_string()),
            problems: error.problems().to_vec(),
            error: error.into(),
        }
    }

    /// The JSON form, for scripts: `{"error", "exit_status", "file",
    /// "problems": [{"item", "field", "message"}]}`; an error that is not a
    /// list of problems is one problem without item or field.
    fn to_json(&self) -> String {
        let problems: Vec<serde_json::Value> = if self.problems.is_empty() {
            vec![serde_json::json!({
                "item": null,
                "field": null,
                "message": format!("{:#}", self.error),
            })]
        } else {
            self.problems
                .iter()
                .map(|p| {
                    serde_json::json!({
                        "item": p.item.to_string(),
                        "field": p.field,
                        "message": p.message,
                    })
                })
                .collect()
        };
        let object = serde_json::json!({
            "error": format!("{:#}", self.error),
            "exit_status": self.status,
            "file": self.file,
            "problems": problems,
        });
        serde_json::to_string_pretty(&object).expect("a JSON value always serializes")
    }
}

/// What a command produced and where it goes.
struct Output {
    text: String,
    to: Option<PathBuf>,
    /// A failure to report once the text is written (a run that stopped on
    /// its budget still writes what it solved).
    failure: Option<Failure>,
}

impl Output {
    fn stdout(text: String) -> Self {
        Output {
            text,
            to: None,
            failure: None,
        }
    }
}

/// A solved scene, rendered: the report's text, and the failure to report
/// after it when the run stopped early.
struct Rendered {
    text: String,
    failure: Option<Failure>,
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => return refuse_arguments(e),
    };
    let format = match &cli.command {
        Some(Command::Solve(args)) => args.format,
        Some(Command::Sweep(args)) if args.format == sweep_cli::SweepFormat::Jsonl => Format::Json,
        Some(Command::Domains(args)) if args.json() => Format::Json,
        Some(Command::History(args)) if args.json() => Format::Json,
        _ => Format::Text,
    };
    let outcome = run(cli.command).and_then(|out| {
        emit(&out)?;
        out.failure.map_or(Ok(()), Err)
    });
    match outcome {
        Ok(()) => ExitCode::SUCCESS,
        Err(failure) => {
            let text = match format {
                Format::Json => failure.to_json(),
                _ => format!("error: {:#}", failure.error),
            };
            // Nothing more can be done if stderr is closed too.
            let _ = writeln!(std::io::stderr(), "{text}");
            ExitCode::from(failure.status)
        }
    }
}

/// Arguments the parser refused: its own message and status, or, when the
/// arguments ask for JSON (`--format json`, `jsonl`), the JSON error object
/// every other error of such a run is, so that a script reads one form.
/// Help and the version are printed as asked.
fn refuse_arguments(e: clap::Error) -> ExitCode {
    use clap::error::ErrorKind;
    let args: Vec<String> = std::env::args().collect();
    let json = args
        .windows(2)
        .any(|w| w[0] == "--format" && matches!(w[1].as_str(), "json" | "jsonl"))
        || args
            .iter()
            .any(|a| matches!(a.as_str(), "--format=json" | "--format=jsonl"));
    let shown = matches!(
        e.kind(),
        ErrorKind::DisplayHelp
            | ErrorKind::DisplayVersion
            | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand
    );
    if !json || shown {
        e.exit();
    }
    let text = e.render().to_string();
    let message = text.trim().trim_start_matches("error: ");
    // Only the error, not the usage and help lines the parser adds.
    let message = ["\n\nUsage:", "\n\nFor more information"]
        .iter()
        .fold(message, |m, tail| m.split(tail).next().unwrap_or(m))
        .trim();
    let failure = Failure::bad_input(anyhow::anyhow!("{message}"));
    let _ = writeln!(std::io::stderr(), "{}", failure.to_json());
    ExitCode::from(failure.status)
}

/// Dispatches one command to its output.
fn run(command: Option<Command>) -> Result<Output, Failure> {
    match command {
        None => {
            let run = RunOptions {
                until: None,
                format: Format::Text,
                max_events: None,
                numbers: Numbers::Fast,
                layout: TextOptions::for_stdout(),
                tables: Vec::new(),
                style: NumberStyle::Exact,
                table_flags: Vec::new(),
            };
            let done = run_scene(&Scene::seed_example_1(), SEED_EXAMPLE_1_ORIGIN, &run, &[])?;
            Ok(Output {
                failure: done.failure,
                ..Output::stdout(done.text)
            })
        }
        Some(Command::Solve(args)) => solve_file(args),
        Some(Command::Domains(args)) => commands::domains(args),
        Some(Command::History(args)) => commands::history(args),
        Some(Command::Lattice(args)) => commands::lattice(args),
        Some(Command::Plot(args)) => commands::plot(args),
        Some(Command::Report(args)) => commands::report(args),
        Some(Command::Sweep(args)) => sweep_cli::sweep(args),
        Some(Command::Map(args)) => map_cli::map(args),
        Some(Command::Completions { shell }) => {
            let mut buf = Vec::new();
            clap_complete::generate(shell, &mut Cli::command(), "exactwave", &mut buf);
            Ok(Output::stdout(utf8(buf)))
        }
        Some(Command::Man) => {
            let mut buf = Vec::new();
            clap_mangen::Man::new(Cli::command())
                .render(&mut buf)
                .expect("writing to a Vec cannot fail");
            Ok(Output::stdout(utf8(buf)))
        }
    }
}

fn utf8(buf: Vec<u8>) -> String {
    String::from_utf8(buf).expect("clap generates UTF-8")
}

/// Writes the output once. A closed stdout (`exactwave … | head -1`) is a
/// quiet success: the reader has all it wanted.
fn emit(out: &Output) -> Result<(), Failure> {
    match &out.to {
        Some(path) => std::fs::write(path, &out.text).map_err(|e| {
            Failure::bad_input(
                anyhow::Error::from(e)
                    .context(format!("cannot write the report to {}", path.display())),
            )
        }),
        None => {
            let mut stdout = std::io::stdout().lock();
            match stdout
                .write_all(out.text.as_bytes())
                .and_then(|()| stdout.flush())
            {
                Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => Err(Failure {
                    status: 1,
                    error: anyhow::Error::from(e).context("cannot write to stdout"),
                    file: None,
                    problems: Vec::new(),
                }),
                _ => Ok(()),
            }
        }
    }
}

/// What a run needs besides the scene and the probes.
struct RunOptions {
    until: Option<String>,
    format: Format,
    /// `None`: the default of the kind of run.
    max_events: Option<u64>,
    numbers: Numbers,
    /// The terminal's width on a terminal, a fixed one in a file or a pipe.
    layout: TextOptions,
    /// For the table formats: which tables, and how numbers are written.
    tables: Vec<ReportTable>,
    style: NumberStyle,
    /// The options given that only the table formats read (refused with
    /// another format, not ignored).
    table_flags: Vec<&'static str>,
}

/// The origin label of a scene read from stdin.
pub(crate) const STDIN_ORIGIN: &str = "<stdin>";

fn solve_file(args: SolveArgs) -> Result<Output, Failure> {
    let (scene, origin) =
        load_scene(&args.scene).map_err(|f| with_until_problems(f, args.until.as_deref()))?;
    let run = RunOptions {
        until: args.until,
        format: args.format,
        max_events: args.max_events,
        numbers: args.numbers,
        layout: match args.output {
            Some(_) => TextOptions::default(),
            None => TextOptions::for_stdout(),
        }
        .with_all_digits(args.all_digits),
        tables: commands::tables(args.table),
        style: args.style.style(),
        table_flags: args
            .table
            .map(|_| "--table")
            .into_iter()
            .chain(args.style.given())
            .collect(),
    };
    let done = run_scene(&scene, &origin, &run, &args.probes)?;
    Ok(Output {
        text: done.text,
        failure: done.failure,
        to: args.output,
    })
}

/// A scene file, or `-` for stdin, and the origin its problems are named
/// under.
fn load_scene(path: &Path) -> Result<(Scene, String), Failure> {
    Ok(if path == Path::new("-") {
        let mut text = String::new();
        std::io::stdin()
            .read_to_string(&mut text)
            .map_err(|e| Failure::bad_input(anyhow::Error::from(e).context("cannot read stdin")))?;
        let mut scene = Scene::from_toml_str(&text, STDIN_ORIGIN).map_err(Failure::scene)?;
        if scene.name.is_empty() {
            scene.name = "stdin".to_string();
        }
        (scene, STDIN_ORIGIN.to_string())
    } else {
        let scene = Scene::from_file(path).map_err(Failure::scene)?;
        (scene, path.display().to_string())
    })
}

fn run_scene(
    scene: &Scene,
    origin: &str,
    run: &RunOptions,
    probes: &[String],
) -> Result<Rendered, Failure> {
    let mut problems = Vec::new();
    if !matches!(run.format, Format::Md | Format::Latex | Format::Csv) {
        for flag in &run.table_flags {
            problems.push(Problem::new(
                Item::Option((*flag).into()),
                None,
                "applies to the tables of --format md, latex or csv".to_string(),
            ));
        }
    }
    // No horizon anywhere: solve to the proven end of impact (P-011).
    let to_the_end = run.until.is_none() && scene.until.is_none();
    let until = if to_the_end {
        None
    } else {
        horizon(scene, run.until.as_deref(), &mut problems)
    };
    let probes: Vec<Probe> = probes
        .iter()
        .filter_map(|p| parse_probe(scene, p, until.as_ref(), &mut problems))
        .collect();
    // Without a horizon only the scene's own values are checked.
    let horizon_for_check = until.clone().unwrap_or_default();
    problems.extend(unrepresentable(
        run.numbers,
        scene,
        &horizon_for_check,
        run.until.is_some(),
    ));
    let report = if to_the_end {
        checked(Some(BigRational::default()), problems, origin)?;
        let max_events = run.max_events.unwrap_or_else(|| default_max_events(false));
        match run.numbers {
            Numbers::Fast => report_to_the_end::<SmallRational>(scene, max_events, &probes),
            Numbers::Exact => report_to_the_end::<BigRational>(scene, max_events, &probes),
            Numbers::F64 => report_to_the_end::<f64>(scene, max_events, &probes),
        }
    } else {
        let until = checked(until, problems, origin)?;
        let mut options = SolveOptions::until(until);
        options.max_events = run.max_events.unwrap_or_else(|| default_max_events(true));
        refuse_runaway(scene, &options, origin)?;
        match run.numbers {
            Numbers::Fast => report::<SmallRational>(scene, &options, &probes),
            Numbers::Exact => report::<BigRational>(scene, &options, &probes),
            Numbers::F64 => report::<f64>(scene, &options, &probes),
        }
    };
    let text = match run.format {
        Format::Text => render_text_with(&report, &run.layout),
        Format::Json => render_json(&report) + "\n",
        Format::Md | Format::Latex | Format::Csv => {
            let format = match run.format {
                Format::Md => TableFormat::Markdown,
                Format::Latex => TableFormat::Latex,
                _ => TableFormat::Csv,
            };
            let mut out = Vec::new();
            write_report_tables(&report, &run.tables, format, run.style, &mut out)
                .expect("writing to memory cannot fail");
            String::from_utf8(out).expect("tables are UTF-8")
        }
    };
    // When the budget ran out, what was solved is still written, then the
    // run fails.
    let failure = report.stopped.as_ref().map(|why| Failure {
        status: 1,
        error: anyhow::anyhow!("{why}; raise --max-events or shorten --until")
            .context(format!("solving {:?}", scene.name)),
        file: Some(origin.to_string()),
        problems: Vec::new(),
    });
    Ok(Rendered { text, failure })
}

/// Refuses at once (exit 1, like a run that ran out of its budget) a run
/// whose estimated work exceeds the event budget, with the estimate and how
/// to go ahead: a larger `--max-events` or a shorter `--until`.
fn refuse_runaway(scene: &Scene, options: &SolveOptions, origin: &str) -> Result<(), Failure> {
    check_work(&scene.network, &options.until, options.max_events).map_err(|e| Failure {
        status: 1,
        error: anyhow::anyhow!(
            "{e}: refused before solving; {}shorten --until to at most {}",
            match u64::try_from(&e.estimate) {
                Ok(n) => format!("raise --max-events to {n} or more, or "),
                // No budget that large can be given.
                Err(_) => String::new(),
            },
            estimate::time_text(&e.until_within_budget),
        )
        .context(format!("solving {:?}", scene.name)),
        file: Some(origin.to_string()),
        problems: Vec::new(),
    })
}

/// The horizon: `--until` if given, else the scene's; problems if neither
/// or if malformed.
fn horizon(scene: &Scene, until: Option<&str>, problems: &mut Vec<Problem>) -> Option<BigRational> {
    match until {
        Some(_) => horizon_option(until, problems),
        None => {
            if scene.until.is_none() {
                let message = "is missing: give it in the scene or with --until";
                problems.push(Problem::new(Item::Scene, Some("until"), message));
            }
            scene.until.clone()
        }
    }
}

/// `--until` of any command: an exact number `>= 0`, or a problem naming
/// the option.
pub(crate) fn horizon_option(
    text: Option<&str>,
    problems: &mut Vec<Problem>,
) -> Option<BigRational> {
    let option = || Item::Option("--until".to_string());
    match parse_exact(text?) {
        Ok(u) if u >= BigRational::from_integer(0.into()) => Some(u),
        Ok(u) => {
            problems.push(Problem::new(
                option(),
                None,
                format!("must be >= 0, got {u}"),
            ));
            None
        }
        Err(e) => {
            problems.push(Problem::new(option(), None, e.to_string()));
            None
        }
    }
}

/// A scene that could not be loaded, with the problems of `--until` too,
/// which do not need the scene: every problem at once (a bad `--until`
/// went unreported beside a bad scene).
fn with_until_problems(failure: Failure, until: Option<&str>) -> Failure {
    let mut extra = Vec::new();
    horizon_option(until, &mut extra);
    match &failure.file {
        Some(origin) if !failure.problems.is_empty() && !extra.is_empty() => {
            let mut problems = failure.problems;
            problems.extend(extra);
            Failure::scene(SceneError::Invalid {
                origin: origin.clone(),
                problems: Problems(problems),
            })
        }
        _ => failure,
    }
}

/// The horizon once every problem is known: problems of the options and of
/// the scene's horizon are reported like those of the file, under its name.
fn checked(
    until: Option<BigRational>,
    problems: Vec<Problem>,
    origin: &str,
) -> Result<BigRational, Failure> {
    until.filter(|_| problems.is_empty()).ok_or_else(|| {
        Failure::scene(SceneError::Invalid {
            origin: origin.to_string(),
            problems: Problems(problems),
        })
    })
}

/// Solves with one number backend and reads the report off the solution
/// (off the partial solution, marked incomplete, when the budget ran out).
fn report<T: Number>(scene: &Scene, options: &SolveOptions, probes: &[Probe]) -> Report {
    let bar = commands::SolveBar::new();
    let solved = solve_with_progress::<T>(&scene.network, &scene.name, options, &bar);
    bar.0.set_message("reading the results");
    let report = match solved {
        Ok(solution) => Report::new(&solution, probes),
        Err(e) => {
            let why = e.to_string();
            let partial = e
                .into_partial()
                .expect("every stop of the engine keeps its partial solution");
            let solved = partial.until.to_rational();
            let within: Vec<Probe> = probes.iter().filter(|p| p.t <= solved).cloned().collect();
            Report::new(&partial, &within).stopped(why)
        }
    };
    bar.0.finish_and_clear();
    report
}

/// Every value of the scene, and the horizon (`--until` when
/// `until_from_option`), that the chosen backend cannot represent: refused
/// before solving (src/number/float.rs, P-010).
fn unrepresentable(
    numbers: Numbers,
    scene: &Scene,
    until: &BigRational,
    until_from_option: bool,
) -> Vec<Problem> {
    fn of<T: Number>(scene: &Scene, until: &BigRational, from_option: bool) -> Vec<Problem> {
        let (item, field) = match from_option {
            true => (Item::Option("--until".into()), None),
            false => (Item::Scene, Some("until")),
        };
        let mut problems = scene.network.unrepresentable::<T>();
        problems.extend(unrepresentable_value::<T>(&item, field, until));
        problems
    }
    match numbers {
        Numbers::Fast => of::<SmallRational>(scene, until, until_from_option),
        Numbers::Exact => of::<BigRational>(scene, until, until_from_option),
        Numbers::F64 => of::<f64>(scene, until, until_from_option),
    }
}

/// Solves to the proven end of impact (or to where the budget ran out,
/// which is then a "not proven by t = …" in the report, not a failure) and
/// reads the report off the last run.
fn report_to_the_end<T: Number>(scene: &Scene, max_events: u64, probes: &[Probe]) -> Report {
    let bar = commands::SolveBar::new();
    let run = solve_to_the_end::<T>(&scene.network, &scene.name, None, max_events, &bar);
    bar.0.set_message("reading the results");
    let solved = run.solution.until.to_rational();
    let within: Vec<Probe> = probes.iter().filter(|p| p.t <= solved).cloned().collect();
    let report = Report::with_end(&run.solution, &within, &run.end, run.stopped.as_deref());
    bar.0.finish_and_clear();
    report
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
    // A segment given in pieces is addressed by its own name, `X` along
    // the whole of it, or by a piece's.
    let net = &scene.network;
    let pieces = net.pieces_of(segment);
    if pieces.is_empty() {
        bad(
            "SEGMENT",
            format!("{segment:?} is not a segment of the scene"),
        );
    }
    let x = parse_exact(x).map_err(|e| bad("X", e.to_string())).ok();
    let x = x.filter(|_| !pieces.is_empty())?;
    let section = net.section(segment, &x);
    if section.is_none() {
        let length: BigRational = pieces.iter().map(|&p| &net.segment(p).length).sum();
        bad(
            "X",
            format!("must be within the segment, 0 <= X <= {length}, got {x}"),
        );
    }
    section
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
