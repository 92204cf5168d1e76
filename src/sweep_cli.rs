//! `exactwave sweep`: a template over the grid of its parameters, one row
//! per point, CSV or JSON lines, on all cores, resumable and sharded.
//!
//! Rows are written in grid order, a chunk of points at a time, so that an
//! interrupted run keeps what it finished: re-running with the same `-o`
//! skips the points that already have a row (an incomplete last line, the
//! trace of an interruption, is dropped first) and appends the rest.
//! `--shard K/N` runs the points `i` with `i mod N = K - 1`; `--merge`
//! puts shard files back together in grid order.

use std::collections::BTreeMap;
use std::io::{IsTerminal, Write};
use std::path::{Path, PathBuf};

use clap::ValueEnum;
use indicatif::{ProgressBar, ProgressStyle};

use exactwave::network::{Item, Problem, Problems};
use exactwave::scene::SceneError;
use exactwave::sweep::output::{cells, columns, csv_record, json_line, row_index};
use exactwave::sweep::{Override, SweepOptions, Template, solve_in_order};

use super::{Failure, Output};

/// `exactwave sweep`'s arguments.
#[derive(clap::Args)]
pub struct SweepArgs {
    /// The scene template (TOML with a `[sweep]` table and expressions).
    template: PathBuf,
    /// A parameter's values, NAME=V1,V2,… or NAME=START:STOP:STEP (stop
    /// included); replaces the `[sweep]` table's values or adds a parameter
    /// (repeatable).
    #[arg(long = "param", value_name = "NAME=VALUES", allow_hyphen_values = true)]
    params: Vec<String>,
    /// A horizon for every point, exact; without one (here or in the
    /// template) each point runs to its proven end of impact.
    #[arg(long, allow_hyphen_values = true)]
    until: Option<String>,
    /// The work budget of each point: a point that exceeds it gets a
    /// "not proven" row and the sweep goes on [default: 200000 events for
    /// a point that runs to its proven end with no horizon, 10000000 for
    /// one with a horizon].
    #[arg(long)]
    max_events: Option<u64>,
    /// Row format (errors too: with `jsonl` they are a JSON object on stderr).
    #[arg(long, value_enum, default_value_t = SweepFormat::Csv)]
    pub format: SweepFormat,
    /// Write (or resume, or with --merge: write the merged rows to) FILE.
    #[arg(short, long, value_name = "FILE")]
    output: Option<PathBuf>,
    /// Run only shard K of N: the points i with i mod N = K - 1.
    #[arg(long, value_name = "K/N")]
    shard: Option<String>,
    /// Threads (default: one per core).
    #[arg(long)]
    jobs: Option<usize>,
    /// Merge these row files of the same sweep into grid order instead of
    /// solving.
    #[arg(long, value_name = "FILE", num_args = 1..)]
    merge: Vec<PathBuf>,
}

/// CSV, or one JSON object per line.
#[derive(Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum SweepFormat {
    Csv,
    Jsonl,
}

/// The label a template's problems are named under: its path, or
/// `<stdin>` for `-`, as `solve` names a scene read from stdin.
pub(crate) fn template_origin(path: &Path) -> String {
    if path == Path::new("-") {
        super::STDIN_ORIGIN.to_string()
    } else {
        path.display().to_string()
    }
}

/// A sweep's or a map's template: the file, or standard input for `-`
/// (then named "stdin" when it has no `name`), as `solve` reads a scene.
pub(crate) fn load_template(path: &Path, overrides: &[Override]) -> Result<Template, SceneError> {
    if path != Path::new("-") {
        return Template::file_with_overrides(path, overrides);
    }
    let origin = template_origin(path);
    let mut text = String::new();
    std::io::Read::read_to_string(&mut std::io::stdin(), &mut text).map_err(|source| {
        SceneError::Read {
            origin: origin.clone(),
            source,
        }
    })?;
    let mut template = Template::with_overrides(&text, &origin, overrides)?;
    if template.name.is_empty() {
        template.name = "stdin".to_string();
    }
    Ok(template)
}

/// Runs (or merges) a sweep.
pub fn sweep(args: SweepArgs) -> Result<Output, Failure> {
    let mut problems = Vec::new();
    let until = super::horizon_option(args.until.as_deref(), &mut problems);
    let shard = args
        .shard
        .as_deref()
        .and_then(|s| parse_shard(s, &mut problems));
    check_jobs(args.jobs, &mut problems);
    let overrides: Vec<Override> = args.params.iter().map(|t| Override::param(t)).collect();
    let template = match load_template(&args.template, &overrides) {
        Ok(t) => Some(t),
        Err(SceneError::Invalid { problems: p, .. }) => {
            problems.splice(0..0, p.0);
            None
        }
        Err(e) => return Err(Failure::scene(e)),
    };
    let (Some(template), true) = (template, problems.is_empty()) else {
        return Err(Failure::scene(SceneError::Invalid {
            origin: template_origin(&args.template),
            problems: Problems(problems),
        }));
    };
    if !args.merge.is_empty() {
        return merge(&template, &args);
    }
    let options = SweepOptions {
        until,
        max_events: args.max_events,
    };
    let (k, n) = shard.unwrap_or((1, 1));
    let columns = columns(&template);
    let (mut out, done): (Box<dyn Write>, _) = match &args.output {
        Some(path) => {
            let done = resume(&template, path, args.format)?;
            let fresh = done.is_empty() && !has_header(path);
            let file = std::fs::OpenOptions::new()
                .create(true)
                .append(true)
                .open(path)
                .map_err(|e| cannot_write(path, e))?;
            let mut file: Box<dyn Write> = Box::new(file);
            if fresh && args.format == SweepFormat::Csv {
                write_all(&mut file, &csv_line(&columns), Some(path))?;
            }
            (file, done)
        }
        None => {
            let mut stdout: Box<dyn Write> = Box::new(std::io::stdout());
            if args.format == SweepFormat::Csv {
                write_all(&mut stdout, &csv_line(&columns), None)?;
            }
            (stdout, BTreeMap::new())
        }
    };
    // The points of this shard without a row yet, drawn as the sweep goes
    // rather than listed: the grid may have millions.
    let todo = || {
        (k - 1..template.len())
            .step_by(n)
            .filter(|i| !done.contains_key(i))
    };
    let pool = thread_pool(args.jobs)?;
    let bar = points_bar(todo().count());
    // Each row is written (and flushed) as soon as every point before it
    // is solved: an interruption keeps a prefix in grid order.
    let mut failed = None;
    solve_in_order(&template, todo(), &options, &pool, |row| {
        bar.inc(1);
        let cells = cells(&template, &row);
        let text = match args.format {
            SweepFormat::Csv => csv_line(&csv_record(&cells)),
            SweepFormat::Jsonl => json_line(&columns, &cells) + "\n",
        };
        failed = write_all(&mut out, &text, args.output.as_deref()).err();
        failed.is_none()
    });
    if let Some(failure) = failed {
        return Err(failure);
    }
    bar.finish_and_clear();
    Ok(Output::stdout(String::new()))
}

/// The most threads `--jobs` may ask for: 256, or the cores when there are
/// more. Each point is a CPU-bound exact run, so threads beyond the cores
/// only share them while each costs a stack and a run's memory: 5000 took
/// over a minute for a sweep of one point.
pub(crate) fn max_jobs() -> usize {
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    cores.max(256)
}

/// `--jobs` between 1 and [`max_jobs`] (shared by sweep and map).
pub(crate) fn check_jobs(jobs: Option<usize>, problems: &mut Vec<Problem>) {
    let message = match jobs {
        Some(0) => "must be at least 1".to_string(),
        Some(n) if n > max_jobs() => format!(
            "must be at most {} (256, or the cores when there are more: threads beyond the cores only share them), got {n}",
            max_jobs()
        ),
        _ => return,
    };
    problems.push(Problem::new(Item::Option("--jobs".into()), None, message));
}

/// rayon's pool with `jobs` threads (default: one per core).
pub(crate) fn thread_pool(jobs: Option<usize>) -> Result<rayon::ThreadPool, Failure> {
    rayon::ThreadPoolBuilder::new()
        .num_threads(jobs.unwrap_or(0))
        .build()
        .map_err(|e| Failure::bad_input(anyhow::anyhow!("cannot start the threads: {e}")))
}

/// A bar over `n` points with rate and ETA, drawn only when stderr is a
/// terminal.
pub(crate) fn points_bar(n: usize) -> ProgressBar {
    let bar = ProgressBar::new(n as u64);
    if std::io::stderr().is_terminal() {
        bar.set_style(
            ProgressStyle::with_template("{bar:40} {pos}/{len} points, {per_sec}, ETA {eta}")
                .expect("a valid template"),
        );
    } else {
        bar.set_draw_target(indicatif::ProgressDrawTarget::hidden());
    }
    bar
}

/// `K/N` with 1 <= K <= N.
fn parse_shard(text: &str, problems: &mut Vec<Problem>) -> Option<(usize, usize)> {
    let parsed = text
        .split_once('/')
        .and_then(|(k, n)| {
            Some((
                k.trim().parse::<usize>().ok()?,
                n.trim().parse::<usize>().ok()?,
            ))
        })
        .filter(|&(k, n)| k >= 1 && k <= n);
    if parsed.is_none() {
        problems.push(Problem::new(
            Item::Option("--shard".into()),
            None,
            format!("must be K/N with 1 <= K <= N, e.g. 3/8, got {text:?}"),
        ));
    }
    parsed
}

fn csv_line(record: &[String]) -> String {
    let mut w = csv::Writer::from_writer(Vec::new());
    w.write_record(record)
        .expect("writing to memory cannot fail");
    String::from_utf8(w.into_inner().expect("a Vec flushes")).expect("rows are UTF-8")
}

fn cannot_write(path: &Path, e: std::io::Error) -> Failure {
    Failure::bad_input(
        anyhow::Error::from(e).context(format!("cannot write the rows to {}", path.display())),
    )
}

/// Writes and flushes (a closed stdout ends the sweep quietly).
fn write_all(out: &mut Box<dyn Write>, text: &str, path: Option<&Path>) -> Result<(), Failure> {
    match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        Ok(()) => Ok(()),
        Err(e) if path.is_none() && e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
        Err(e) => Err(match path {
            Some(p) => cannot_write(p, e),
            None => Failure::bad_input(anyhow::Error::from(e).context("cannot write to stdout")),
        }),
    }
}

fn has_header(path: &Path) -> bool {
    std::fs::metadata(path).is_ok_and(|m| m.len() > 0)
}

/// The rows already in `path` (none if it does not exist), by grid index,
/// each as its written line. An incomplete last line is dropped from the
/// file first; a file of another sweep is refused.
fn resume(
    template: &Template,
    path: &Path,
    format: SweepFormat,
) -> Result<BTreeMap<usize, String>, Failure> {
    let Ok(text) = std::fs::read_to_string(path) else {
        return Ok(BTreeMap::new());
    };
    if !text.is_empty() && !text.ends_with('\n') {
        let keep = text.rfind('\n').map_or(0, |i| i + 1);
        let file = std::fs::OpenOptions::new()
            .write(true)
            .open(path)
            .map_err(|e| cannot_write(path, e))?;
        file.set_len(keep as u64)
            .map_err(|e| cannot_write(path, e))?;
        eprintln!(
            "note: {}: dropped an incomplete last line (an interrupted run)",
            path.display()
        );
        return read_rows(template, path, &text[..keep], format);
    }
    read_rows(template, path, &text, format)
}

/// Rows of a file written by `exactwave sweep` for this template.
fn read_rows(
    template: &Template,
    path: &Path,
    text: &str,
    format: SweepFormat,
) -> Result<BTreeMap<usize, String>, Failure> {
    let columns = columns(template);
    let file = path.display().to_string();
    let bad = |line: usize, message: String| {
        Failure::bad_input(anyhow::anyhow!(
            "{file}: line {line}: {message}; it was not written by this sweep (remove it or choose another -o)"
        ))
    };
    let param_at = |k: usize| 1 + 2 * k;
    let mut rows = BTreeMap::new();
    match format {
        SweepFormat::Csv => {
            let mut reader = csv::ReaderBuilder::new().from_reader(text.as_bytes());
            let header = reader.headers().map_err(|e| bad(1, e.to_string()))?.clone();
            if !text.is_empty() && header.iter().ne(columns.iter().map(String::as_str)) {
                return Err(bad(1, "its columns are not this sweep's".to_string()));
            }
            for (n, record) in reader.records().enumerate() {
                let record = record.map_err(|e| bad(n + 2, e.to_string()))?;
                let values: Vec<Option<&str>> = (0..template.parameters.len())
                    .map(|k| record.get(param_at(k)))
                    .collect();
                let i = row_index(template, record.get(0).unwrap_or(""), &values)
                    .map_err(|e| bad(n + 2, e.to_string()))?;
                let fields: Vec<String> = record.iter().map(str::to_string).collect();
                rows.insert(i, csv_line(&fields));
            }
        }
        SweepFormat::Jsonl => {
            for (n, line) in text
                .lines()
                .enumerate()
                .filter(|(_, l)| !l.trim().is_empty())
            {
                let value: serde_json::Value =
                    serde_json::from_str(line).map_err(|e| bad(n + 1, e.to_string()))?;
                let index = value
                    .get("index")
                    .map(|v| v.to_string())
                    .unwrap_or_default();
                let values: Vec<Option<&str>> = template
                    .parameters
                    .iter()
                    .map(|p| value.get(&p.name).and_then(serde_json::Value::as_str))
                    .collect();
                let i =
                    row_index(template, &index, &values).map_err(|e| bad(n + 1, e.to_string()))?;
                rows.insert(i, format!("{line}\n"));
            }
        }
    }
    Ok(rows)
}

/// Shard files of one sweep → one file in grid order; a point with two
/// different rows is refused, missing points are counted on stderr.
fn merge(template: &Template, args: &SweepArgs) -> Result<Output, Failure> {
    let mut all: BTreeMap<usize, String> = BTreeMap::new();
    for path in &args.merge {
        let text = std::fs::read_to_string(path).map_err(|e| {
            Failure::bad_input(
                anyhow::Error::from(e).context(format!("cannot read {}", path.display())),
            )
        })?;
        for (i, row) in read_rows(template, path, &text, args.format)? {
            if let Some(other) = all.get(&i)
                && *other != row
            {
                return Err(Failure::bad_input(anyhow::anyhow!(
                    "point {i} ({}) has two different rows; {} is one of them",
                    template.point_text(&template.point(i)),
                    path.display()
                )));
            }
            all.insert(i, row);
        }
    }
    let missing = template.len() - all.len();
    if missing > 0 {
        eprintln!(
            "note: {missing} of the {} points have no row",
            template.len()
        );
    }
    let mut text = match args.format {
        SweepFormat::Csv => csv_line(&columns(template)),
        SweepFormat::Jsonl => String::new(),
    };
    text.extend(all.into_values());
    Ok(Output {
        text,
        to: args.output.clone(),
        failure: None,
    })
}
