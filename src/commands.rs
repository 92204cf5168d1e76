//! The table and figure subcommands of the binary (`domains`, `history`,
//! …): their arguments and a thin dispatch into `exactwave::render`.

use std::io::{self, BufWriter, Write};
use std::path::PathBuf;

use clap::ValueEnum;
use num_rational::BigRational;

use exactwave::engine::{SolveError, SolveOptions, solve};
use exactwave::network::{Item, Problem, Problems, SegmentId};
use exactwave::number::{Number, SmallRational};
use exactwave::render::{
    NumberStyle, ReportTable, SectionHistory, TableFormat, write_domains_json, write_domains_table,
};
use exactwave::results::{Quantity, Solution};
use exactwave::scene::{Scene, SceneError};

use super::{Failure, Numbers, horizon, parse_section};

/// What every subcommand that solves a scene takes.
#[derive(clap::Args)]
pub struct SceneArgs {
    /// The scene file (TOML).
    scene: PathBuf,
    /// Horizon, an exact number; overrides the scene's `until`.
    #[arg(long)]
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
    /// seed paper's presentation).
    #[arg(long, value_name = "N")]
    decimals: Option<usize>,
    /// Exact fractions and decimals side by side (N places, default 6).
    #[arg(long)]
    both: bool,
}

impl StyleArgs {
    pub fn style(&self) -> NumberStyle {
        match (self.both, self.decimals) {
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

/// Work done on a solution of any number backend.
trait Job {
    fn run<T: Number>(&self, sol: &Solution<T>, out: &mut dyn Write) -> io::Result<()>;
}

/// Loads the scene and its horizon; problems are collected, not returned.
fn load(
    args: &SceneArgs,
    problems: &mut Vec<Problem>,
) -> Result<(Scene, Option<BigRational>), Failure> {
    let scene =
        Scene::from_file(&args.scene).map_err(|e: SceneError| Failure::BadInput(e.into()))?;
    let until = horizon(&scene, args.until.as_deref(), problems);
    Ok((scene, until))
}

/// Solves with the chosen backend and runs the job into the output.
fn solve_and_run(
    args: &SceneArgs,
    scene: &Scene,
    until: Option<BigRational>,
    problems: Vec<Problem>,
    job: &impl Job,
) -> Result<String, Failure> {
    if !problems.is_empty() {
        return Err(Failure::BadInput(Problems(problems).into()));
    }
    let options = SolveOptions {
        until: until.expect("no problems: the horizon is known"),
        max_events: args.max_events,
    };
    let mut out: Box<dyn Write> = match &args.output {
        Some(path) => Box::new(BufWriter::new(std::fs::File::create(path).map_err(
            |e| {
                Failure::BadInput(
                    anyhow::Error::from(e).context(format!("creating {}", path.display())),
                )
            },
        )?)),
        None => Box::new(BufWriter::new(io::stdout().lock())),
    };
    let written = match args.numbers {
        Numbers::Fast => run_with::<SmallRational>(scene, &options, job, &mut *out),
        Numbers::Exact => run_with::<BigRational>(scene, &options, job, &mut *out),
        Numbers::F64 => run_with::<f64>(scene, &options, job, &mut *out),
    }?;
    written
        .and_then(|_| out.flush())
        .map_err(|e| Failure::Run(anyhow::Error::from(e).context("writing the output")))?;
    Ok(String::new())
}

fn run_with<T: Number>(
    scene: &Scene,
    options: &SolveOptions,
    job: &impl Job,
    out: &mut dyn Write,
) -> Result<io::Result<()>, Failure> {
    let sol = solve::<T>(&scene.network, &scene.name, options).map_err(|e: SolveError| {
        Failure::Run(anyhow::Error::from(e).context(format!("solving {:?}", scene.name)))
    })?;
    Ok(job.run(&sol, out))
}

struct DomainsJob {
    segments: Vec<SegmentId>,
    format: ListingFormat,
    style: NumberStyle,
}

impl Job for DomainsJob {
    fn run<T: Number>(&self, sol: &Solution<T>, out: &mut dyn Write) -> io::Result<()> {
        match self.format.table() {
            None => write_domains_json(sol, &self.segments, out),
            Some(format) => {
                write_domains_table(sol, &self.segments, format, self.style, out, &mut |_| {})
            }
        }
    }
}

/// `exactwave domains`.
pub fn domains(args: DomainsArgs) -> Result<String, Failure> {
    let mut problems = Vec::new();
    let (scene, until) = load(&args.scene, &mut problems)?;
    let segments: Vec<SegmentId> = match &args.segment {
        None => scene.network.segment_ids().collect(),
        Some(name) => match scene.network.find_segment(name) {
            Some(id) => vec![id],
            None => {
                problems.push(Problem::new(
                    Item::Option("--segment".into()),
                    None,
                    format!("{name:?} is not a segment of the scene"),
                ));
                Vec::new()
            }
        },
    };
    let job = DomainsJob {
        segments,
        format: args.format,
        style: args.style.style(),
    };
    solve_and_run(&args.scene, &scene, until, problems, &job)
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
        }
    }
}

/// `exactwave history`.
pub fn history(args: HistoryArgs) -> Result<String, Failure> {
    let mut problems = Vec::new();
    let (scene, until) = load(&args.scene, &mut problems)?;
    let item = Item::Option(format!("--at {:?}", args.at));
    let section = match args.at.rsplit_once(':') {
        Some((segment, x)) => parse_section(&scene, &item, segment, x, &mut problems),
        None => {
            problems.push(Problem::new(item, None, "must be SEGMENT:X, e.g. rod2:0.1"));
            None
        }
    };
    let Some((segment, x)) = section else {
        return Err(Failure::BadInput(Problems(problems).into()));
    };
    let job = HistoryJob {
        segment,
        x,
        quantity: args.quantity.quantity(),
        format: args.format,
        style: args.style.style(),
    };
    solve_and_run(&args.scene, &scene, until, problems, &job)
}
