//! The table and figure subcommands of the binary (`domains`, `history`,
//! …): their arguments and a thin dispatch into `exactwave::render`.

use std::io::{self, BufWriter, Write};
use std::path::{Path, PathBuf};

use clap::ValueEnum;
use indicatif::{ProgressBar, ProgressStyle};
use num_rational::BigRational;

use exactwave::engine::{Progress, SolveError, SolveOptions, solve_with_progress};
use exactwave::network::{Item, NodeId, Problem, Problems, SegmentId};
use exactwave::number::{Number, SmallRational};
use exactwave::render::Report;
use exactwave::render::figure::FigureError;
use exactwave::render::figure::html::report_html;
use exactwave::render::figure::lattice::{LatticeOptions, lattice_svg};
use exactwave::render::figure::plot::{
    energy_panel, force_panel, gap_panel, history_panel, panels_svg, profile_panels,
};
use exactwave::render::{
    NumberStyle, ReportTable, SectionHistory, TableFormat, write_domains_json, write_domains_table,
};
use exactwave::results::{Quantity, Solution};
use exactwave::scene::{Scene, SceneError};

use super::{
    Failure, Numbers, Output, checked, horizon, load_scene, parse_section, parse_time,
    refuse_runaway,
};

/// What every subcommand that solves a scene takes.
#[derive(clap::Args)]
pub struct SceneArgs {
    /// The scene file (TOML).
    scene: PathBuf,
    /// Horizon, an exact number; overrides the scene's `until`.
    #[arg(long, allow_hyphen_values = true)]
    until: Option<String>,
    /// Number backend: fast | exact | f64.
    #[arg(long, value_enum, default_value_t = Numbers::Fast)]
    numbers: Numbers,
    /// Stop with an error after this many events.
    #[arg(long, default_value_t = SolveOptions::DEFAULT_MAX_EVENTS)]
    max_events: u64,
    /// Write to this file instead of standard output.
    #[arg(short, long)]
    output: Option<PathBuf>,
}

/// How numbers are written in tables.
#[derive(clap::Args)]
pub struct StyleArgs {
    /// Decimals rounded to N places instead of exact fractions (2 gives the
    /// seed paper's presentation; at most 1000, where the exact fraction
    /// has every digit).
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u16).range(..=MAX_DECIMALS))]
    decimals: Option<u16>,
    /// Exact fractions and decimals side by side (N places, default 6).
    #[arg(long)]
    both: bool,
}

/// The most places `--decimals` takes: past it the formatter's width runs
/// out (a panic at 65,536), and a run spends seconds per value.
const MAX_DECIMALS: i64 = 1000;

impl StyleArgs {
    /// The options of these that were given, by name.
    pub fn given(&self) -> impl Iterator<Item = &'static str> {
        let decimals = self.decimals.map(|_| "--decimals");
        decimals.into_iter().chain(self.both.then_some("--both"))
    }

    pub fn style(&self) -> NumberStyle {
        match (self.both, self.decimals.map(usize::from)) {
            (true, n) => NumberStyle::Both(n.unwrap_or(6)),
            (false, Some(n)) => NumberStyle::Decimal(n),
            (false, None) => NumberStyle::Exact,
        }
    }
}

/// One table of `solve`.
#[derive(Clone, Copy, ValueEnum)]
pub enum TableArg {
    Events,
    Constraints,
    Segments,
    Bodies,
    Account,
}

/// The tables `solve --table` picks (all when none is named).
pub fn tables(table: Option<TableArg>) -> Vec<ReportTable> {
    match table {
        None => ReportTable::ALL.to_vec(),
        Some(TableArg::Events) => vec![ReportTable::Events],
        Some(TableArg::Constraints) => vec![ReportTable::Constraints],
        Some(TableArg::Segments) => vec![ReportTable::Segments],
        Some(TableArg::Bodies) => vec![ReportTable::Bodies],
        Some(TableArg::Account) => vec![ReportTable::Account],
    }
}

#[derive(Clone, Copy, ValueEnum)]
pub enum ListingFormat {
    Md,
    Latex,
    Csv,
    Json,
}

impl ListingFormat {
    fn table(self) -> Option<TableFormat> {
        match self {
            ListingFormat::Md => Some(TableFormat::Markdown),
            ListingFormat::Latex => Some(TableFormat::Latex),
            ListingFormat::Csv => Some(TableFormat::Csv),
            ListingFormat::Json => None,
        }
    }
}

#[derive(clap::Args)]
pub struct DomainsArgs {
    #[command(flatten)]
    scene: SceneArgs,
    /// Only this segment.
    #[arg(long)]
    segment: Option<String>,
    #[arg(long, value_enum, default_value_t = ListingFormat::Md)]
    format: ListingFormat,
    #[command(flatten)]
    style: StyleArgs,
}

#[derive(Clone, Copy, ValueEnum)]
pub enum QuantityArg {
    Strain,
    Velocity,
    Force,
    Displacement,
}

impl QuantityArg {
    fn quantity(self) -> Quantity {
        match self {
            QuantityArg::Strain => Quantity::Strain,
            QuantityArg::Velocity => Quantity::Velocity,
            QuantityArg::Force => Quantity::Force,
            QuantityArg::Displacement => Quantity::Displacement,
        }
    }
}

#[derive(Clone, Copy, ValueEnum)]
pub enum HistoryFormat {
    Csv,
    Json,
    Md,
    Svg,
}

#[derive(clap::Args)]
pub struct HistoryArgs {
    #[command(flatten)]
    scene: SceneArgs,
    /// The section: SEGMENT:X, X from the segment's left end.
    #[arg(long, value_name = "SEGMENT:X")]
    at: String,
    #[arg(long, value_enum, default_value_t = QuantityArg::Strain)]
    quantity: QuantityArg,
    #[arg(long, value_enum, default_value_t = HistoryFormat::Csv)]
    format: HistoryFormat,
    #[command(flatten)]
    style: StyleArgs,
}

#[derive(clap::Args)]
pub struct LatticeArgs {
    #[command(flatten)]
    scene: SceneArgs,
    /// Draw from this time on (default 0); the diagram ends at the horizon
    /// (`--until`).
    #[arg(long, value_name = "T0", allow_hyphen_values = true)]
    from: Option<String>,
    /// Write each domain's label (I0, II3, …) in it.
    #[arg(long)]
    labels: bool,
    /// Draw the path x + u(t) of every segment end.
    #[arg(long)]
    displacements: bool,
    /// Draw the path x + D(t) of every segment end moved by its body's rigid displacement.
    #[arg(long)]
    rigid: bool,
    /// Width and height in pixels.
    #[arg(long, value_name = "W:H", default_value = "1000:760")]
    size: String,
}

#[derive(clap::Args)]
#[group(required = true, multiple = false)]
pub struct PlotWhat {
    /// The gap of a contact or barrier over time.
    #[arg(long, value_name = "CONSTRAINT")]
    gap: Option<String>,
    /// Velocity and strain along x at time T.
    #[arg(long, value_name = "T", allow_hyphen_values = true)]
    profile: Option<String>,
    /// The force a contact or barrier carries over time.
    #[arg(long, value_name = "CONSTRAINT")]
    force: Option<String>,
    /// The energy of each body over time.
    #[arg(long)]
    energy: bool,
}

#[derive(clap::Args)]
pub struct PlotArgs {
    #[command(flatten)]
    scene: SceneArgs,
    #[command(flatten)]
    what: PlotWhat,
}

#[derive(clap::Args)]
pub struct ReportArgs {
    #[command(flatten)]
    scene: SceneArgs,
}

/// Pixels of a one-panel plot.
const PLOT_SIZE: (u32, u32) = (900, 520);

/// Work done on a solution of any number backend.
trait Job {
    fn run<T: Number>(&self, sol: &Solution<T>, out: &mut dyn Write) -> io::Result<()>;
}

/// A scene loaded for a subcommand: the scene, the origin its problems are
/// named under, and its horizon (when it has one).
struct Loaded {
    scene: Scene,
    origin: String,
    until: Option<BigRational>,
}

/// Loads the scene and its horizon; problems are collected, not returned.
fn load(args: &SceneArgs, problems: &mut Vec<Problem>) -> Result<Loaded, Failure> {
    let (scene, origin) = load_scene(&args.scene)
        .map_err(|f| crate::with_until_problems(f, args.until.as_deref()))?;
    let until = horizon(&scene, args.until.as_deref(), problems);
    Ok(Loaded {
        scene,
        origin,
        until,
    })
}

/// Bad options, named under the scene's origin like the file's own.
fn invalid(loaded: &Loaded, problems: Vec<Problem>) -> Failure {
    Failure::scene(SceneError::Invalid {
        origin: loaded.origin.clone(),
        problems: Problems(problems),
    })
}

/// A run that could not finish (exit 1).
fn run_failure(error: anyhow::Error) -> Failure {
    Failure {
        status: 1,
        error,
        file: None,
        problems: Vec::new(),
    }
}

/// Solves with the chosen backend and runs the job into the output.
fn solve_and_run(
    args: &SceneArgs,
    loaded: &Loaded,
    mut problems: Vec<Problem>,
    job: &impl Job,
) -> Result<Output, Failure> {
    if let Some(u) = &loaded.until {
        let from_option = args.until.is_some();
        problems.extend(crate::unrepresentable(
            args.numbers,
            &loaded.scene,
            u,
            from_option,
        ));
    }
    let until = checked(loaded.until.clone(), problems, &loaded.origin)?;
    let mut options = SolveOptions::until(until);
    options.max_events = args.max_events;
    refuse_runaway(&loaded.scene, &options, &loaded.origin)?;
    let (scene, output) = (&loaded.scene, args.output.as_deref());
    match args.numbers {
        Numbers::Fast => run_with::<SmallRational>(scene, &options, job, output),
        Numbers::Exact => run_with::<BigRational>(scene, &options, job, output),
        Numbers::F64 => run_with::<f64>(scene, &options, job, output),
    }?;
    // Written already, as it was produced.
    Ok(Output::stdout(String::new()))
}

/// A bar on standard error for long solves, drawn only on a terminal.
pub(crate) struct SolveBar(pub(crate) ProgressBar);

impl SolveBar {
    /// Per mille of the horizon.
    pub(crate) fn new() -> SolveBar {
        let bar = ProgressBar::new(1000).with_style(
            ProgressStyle::with_template("solving {bar:40} {msg}").expect("a valid template"),
        );
        SolveBar(bar)
    }
}

impl Progress for SolveBar {
    fn solving(&self, reached: f64, until: f64, events: u64) {
        if until > 0.0 {
            self.0
                .set_position((1000.0 * reached / until).clamp(0.0, 1000.0) as u64);
        }
        self.0
            .set_message(format!("t = {reached:.4} of {until:.4}, {events} events"));
    }
}

/// Solves, then opens the output (so that a failed run leaves no file) and
/// runs the job into it.
fn run_with<T: Number>(
    scene: &Scene,
    options: &SolveOptions,
    job: &impl Job,
    output: Option<&Path>,
) -> Result<(), Failure> {
    let bar = SolveBar::new();
    let solved = solve_with_progress::<T>(&scene.network, &scene.name, options, &bar);
    bar.0.finish_and_clear();
    let sol = solved.map_err(|e: SolveError<T>| {
        run_failure(
            anyhow::anyhow!("{e}; raise --max-events or shorten --until")
                .context(format!("solving {:?}", scene.name)),
        )
    })?;
    let mut out: Box<dyn Write> = match output {
        Some(path) => Box::new(BufWriter::new(std::fs::File::create(path).map_err(
            |e| {
                Failure::bad_input(
                    anyhow::Error::from(e)
                        .context(format!("cannot write the output to {}", path.display())),
                )
            },
        )?)),
        None => Box::new(BufWriter::new(io::stdout().lock())),
    };
    match job.run(&sol, &mut *out).and_then(|_| out.flush()) {
        // A closed stdout (`exactwave … | head`) is a quiet success, as for
        // `solve`: the reader has all it wanted.
        Err(e) if output.is_none() && e.kind() == io::ErrorKind::BrokenPipe => Ok(()),
        written => {
            written.map_err(|e| run_failure(anyhow::Error::from(e).context("writing the output")))
        }
    }
}

struct DomainsJob {
    segments: Vec<SegmentId>,
    format: ListingFormat,
    style: NumberStyle,
}

impl Job for DomainsJob {
    fn run<T: Number>(&self, sol: &Solution<T>, out: &mut dyn Write) -> io::Result<()> {
        // A bar on standard error, drawn only when it is a terminal.
        let total = self
            .segments
            .iter()
            .map(|s| sol.domain_count(*s) as u64)
            .sum();
        let bar = ProgressBar::new(total).with_style(
            ProgressStyle::with_template("{bar:40} {pos}/{len} domains, {eta} left")
                .expect("a valid template"),
        );
        let mut tell = |n: u64| bar.set_position(n);
        let written = match self.format.table() {
            None => write_domains_json(sol, &self.segments, out, &mut tell),
            Some(format) => {
                write_domains_table(sol, &self.segments, format, self.style, out, &mut tell)
            }
        };
        bar.finish_and_clear();
        written
    }
}

impl DomainsArgs {
    /// Whether the output is JSON (and so the errors are).
    pub fn json(&self) -> bool {
        matches!(self.format, ListingFormat::Json)
    }
}

impl HistoryArgs {
    /// Whether the output is JSON (and so the errors are).
    pub fn json(&self) -> bool {
        matches!(self.format, HistoryFormat::Json)
    }
}

/// `exactwave domains`.
pub fn domains(args: DomainsArgs) -> Result<Output, Failure> {
    let mut problems = Vec::new();
    let loaded = load(&args.scene, &mut problems)?;
    let scene = &loaded.scene;
    let segments: Vec<SegmentId> = match &args.segment {
        None => scene.network.segment_ids().collect(),
        // A segment given in pieces: every piece.
        Some(name) => {
            let pieces = scene.network.pieces_of(name);
            if pieces.is_empty() {
                problems.push(Problem::new(
                    Item::Option("--segment".into()),
                    None,
                    format!("{name:?} is not a segment of the scene"),
                ));
            }
            pieces
        }
    };
    let job = DomainsJob {
        segments,
        format: args.format,
        style: args.style.style(),
    };
    solve_and_run(&args.scene, &loaded, problems, &job)
}

struct HistoryJob {
    segment: SegmentId,
    x: BigRational,
    quantity: Quantity,
    format: HistoryFormat,
    style: NumberStyle,
}

impl Job for HistoryJob {
    fn run<T: Number>(&self, sol: &Solution<T>, out: &mut dyn Write) -> io::Result<()> {
        let h = SectionHistory::new(sol, self.segment, &T::from_rational(&self.x), self.quantity);
        match self.format {
            HistoryFormat::Json => out.write_all(h.to_json().as_bytes()),
            HistoryFormat::Csv => h.write_table(TableFormat::Csv, self.style, out),
            HistoryFormat::Md => h.write_table(TableFormat::Markdown, self.style, out),
            HistoryFormat::Svg => {
                let x = T::from_rational(&self.x);
                let panel = history_panel(sol, self.segment, &x, self.quantity);
                write_figure(panels_svg(&[panel], PLOT_SIZE), out)
            }
        }
    }
}

/// `exactwave history`.
pub fn history(args: HistoryArgs) -> Result<Output, Failure> {
    let mut problems = Vec::new();
    let loaded = load(&args.scene, &mut problems)?;
    let scene = &loaded.scene;
    let item = Item::Option(format!("--at {:?}", args.at));
    let section = match args.at.rsplit_once(':') {
        Some((segment, x)) => parse_section(scene, &item, segment, x, &mut problems),
        None => {
            problems.push(Problem::new(item, None, "must be SEGMENT:X, e.g. rod2:0.1"));
            None
        }
    };
    let Some((segment, x)) = section else {
        return Err(invalid(&loaded, problems));
    };
    let job = HistoryJob {
        segment,
        x,
        quantity: args.quantity.quantity(),
        format: args.format,
        style: args.style.style(),
    };
    solve_and_run(&args.scene, &loaded, problems, &job)
}

/// A figure drawn from the solution, written as it is.
/// Runs `draw` with a spinner saying `what` on standard error, drawn only
/// on a terminal: a long run's figure takes seconds after its solve.
fn drawing<R>(what: &'static str, draw: impl FnOnce() -> R) -> R {
    let spinner = ProgressBar::new_spinner().with_message(what);
    spinner.enable_steady_tick(std::time::Duration::from_millis(120));
    let drawn = draw();
    spinner.finish_and_clear();
    drawn
}

fn write_figure(svg: Result<String, FigureError>, out: &mut dyn Write) -> io::Result<()> {
    let svg = svg.map_err(io::Error::other)?;
    out.write_all(svg.as_bytes())
}

struct LatticeJob {
    options: LatticeOptions,
}

impl Job for LatticeJob {
    fn run<T: Number>(&self, sol: &Solution<T>, out: &mut dyn Write) -> io::Result<()> {
        write_figure(
            drawing("drawing the diagram", || lattice_svg(sol, &self.options)),
            out,
        )
    }
}

/// `W:H` in pixels.
fn parse_size(text: &str, problems: &mut Vec<Problem>) -> (u32, u32) {
    let parsed = text
        .split_once(':')
        .and_then(|(w, h)| Some((w.parse::<u32>().ok()?, h.parse::<u32>().ok()?)))
        .filter(|(w, h)| (200..=20_000).contains(w) && (200..=20_000).contains(h));
    parsed.unwrap_or_else(|| {
        problems.push(Problem::new(
            Item::Option("--size".into()),
            None,
            format!("must be W:H in pixels, each 200 to 20000, got {text:?}"),
        ));
        (1000, 760)
    })
}

/// `exactwave lattice`.
pub fn lattice(args: LatticeArgs) -> Result<Output, Failure> {
    let mut problems = Vec::new();
    let loaded = load(&args.scene, &mut problems)?;
    let until = &loaded.until;
    let item = Item::Option("--from".into());
    let from = args
        .from
        .as_deref()
        .and_then(|t| parse_time(&item, "T0", t, until.as_ref(), &mut problems));
    if let (Some(from), Some(until)) = (&from, &until)
        && from >= until
    {
        problems.push(Problem::new(
            item,
            None,
            format!("must be before the horizon {until}, got {from}"),
        ));
    }
    let mut options = LatticeOptions::default();
    options.from = from;
    options.labels = args.labels;
    options.displacements = args.displacements;
    options.rigid = args.rigid;
    options.size = parse_size(&args.size, &mut problems);
    solve_and_run(&args.scene, &loaded, problems, &LatticeJob { options })
}

enum PlotJob {
    Gap(NodeId),
    Force(NodeId),
    Profile(BigRational),
    Energy,
}

impl Job for PlotJob {
    fn run<T: Number>(&self, sol: &Solution<T>, out: &mut dyn Write) -> io::Result<()> {
        let svg = drawing("drawing the plot", || match self {
            PlotJob::Gap(n) => panels_svg(&[gap_panel(sol, *n)], PLOT_SIZE),
            PlotJob::Force(n) => panels_svg(&[force_panel(sol, *n)], PLOT_SIZE),
            PlotJob::Energy => panels_svg(&[energy_panel(sol)], PLOT_SIZE),
            PlotJob::Profile(t) => {
                panels_svg(&profile_panels(sol, &T::from_rational(t)), (900, 820))
            }
        });
        write_figure(svg, out)
    }
}

/// A contact or barrier by name, or a problem naming the option.
fn constraint(
    scene: &Scene,
    option: &str,
    name: &str,
    problems: &mut Vec<Problem>,
) -> Option<NodeId> {
    let found = scene
        .network
        .find_node(name)
        .filter(|n| scene.network.node(*n).kind.is_constraint());
    if found.is_none() {
        problems.push(Problem::new(
            Item::Option(option.into()),
            None,
            format!("{name:?} is not a contact or barrier of the scene"),
        ));
    }
    found
}

/// `exactwave plot`.
pub fn plot(args: PlotArgs) -> Result<Output, Failure> {
    let mut problems = Vec::new();
    let loaded = load(&args.scene, &mut problems)?;
    let (scene, until) = (&loaded.scene, &loaded.until);
    let w = &args.what;
    let job = if let Some(name) = &w.gap {
        constraint(scene, "--gap", name, &mut problems).map(PlotJob::Gap)
    } else if let Some(name) = &w.force {
        constraint(scene, "--force", name, &mut problems).map(PlotJob::Force)
    } else if let Some(t) = &w.profile {
        parse_time(
            &Item::Option("--profile".into()),
            "T",
            t,
            until.as_ref(),
            &mut problems,
        )
        .map(PlotJob::Profile)
    } else {
        Some(PlotJob::Energy)
    };
    let Some(job) = job else {
        return Err(invalid(&loaded, problems));
    };
    solve_and_run(&args.scene, &loaded, problems, &job)
}

struct ReportJob;

impl Job for ReportJob {
    fn run<T: Number>(&self, sol: &Solution<T>, out: &mut dyn Write) -> io::Result<()> {
        write_figure(
            drawing("reading the results and drawing the page", || {
                report_html(sol, &Report::new(sol, &[]))
            }),
            out,
        )
    }
}

/// `exactwave report`.
pub fn report(args: ReportArgs) -> Result<Output, Failure> {
    let mut problems = Vec::new();
    let loaded = load(&args.scene, &mut problems)?;

    solve_and_run(&args.scene, &loaded, problems, &ReportJob)
}
