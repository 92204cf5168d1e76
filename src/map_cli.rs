//! `exactwave map`: a regime map of a template over two parameters as
//! SVG, and the boundaries of an integer measure, bisected exactly (P-012).

use std::path::PathBuf;

use num_rational::BigRational;

use exactwave::network::{Item, Problem, Problems};
use exactwave::number::{Number, parse_exact, to_decimal};
use exactwave::render::figure::map::map_svg;
use exactwave::scene::SceneError;
use exactwave::sweep::PointStatus;
use exactwave::sweep::map::{
    Axis, Boundary, MAP_MAX_EVENTS, MAX_CELLS, Measure, boundaries, check_width, solve_map,
};
use exactwave::sweep::output::DECIMALS;
use exactwave::sweep::template::MAX_VALUES;
use exactwave::sweep::{Override, SweepOptions};

use super::sweep_cli::{check_jobs, load_template, points_bar, template_origin, thread_pool};
use super::{Failure, Output};

/// The width boundaries are bisected to without `--width`.
const DEFAULT_WIDTH: &str = "1/1000";

/// `exactwave map`'s arguments.
#[derive(clap::Args)]
pub struct MapArgs {
    /// The scene template (TOML with expressions; see `exactwave sweep`).
    template: PathBuf,
    /// The horizontal axis: NAME=LO:HI:N (N evenly spaced points, both ends included).
    #[arg(long, value_name = "NAME=LO:HI:N", allow_hyphen_values = true)]
    x: String,
    /// The vertical axis: NAME=LO:HI:N.
    #[arg(long, value_name = "NAME=LO:HI:N", allow_hyphen_values = true)]
    y: String,
    /// The measure: repeated_collisions, collisions, separations (integer), T_II or max_eps_II (real).
    #[arg(long, default_value = "repeated_collisions")]
    color: String,
    /// Fix another parameter: NAME=VALUE (repeatable; a map varies only x and y).
    #[arg(long = "param", value_name = "NAME=VALUE", allow_hyphen_values = true)]
    params: Vec<String>,
    /// Write the SVG to FILE instead of stdout.
    #[arg(short, long, value_name = "FILE")]
    output: Option<PathBuf>,
    /// Write the boundaries of the (integer) measure to FILE: JSON lines if it ends in
    /// .json or .jsonl, else CSV.
    #[arg(long, value_name = "FILE")]
    boundaries: Option<PathBuf>,
    /// With --boundaries: the width the boundaries are bisected to, exact, in the varying
    /// parameter's units [default: 1/1000].
    #[arg(long, allow_hyphen_values = true)]
    width: Option<String>,
    /// A horizon for every point; without one each point runs to its proven end.
    #[arg(long, allow_hyphen_values = true)]
    until: Option<String>,
    /// The work budget of each point and bisection step, in events. A point that runs out
    /// is drawn "not proven (budget)" and its boundaries are listed unresolved; raise it
    /// to prove the slow points near regime boundaries.
    #[arg(long, default_value_t = MAP_MAX_EVENTS)]
    max_events: u64,
    /// Threads (default: one per core).
    #[arg(long)]
    jobs: Option<usize>,
}

/// Solves and draws a map (and its boundaries).
pub fn map(args: MapArgs) -> Result<Output, Failure> {
    let mut problems = Vec::new();
    let x = parse_axis("--x", &args.x, &mut problems);
    let y = parse_axis("--y", &args.y, &mut problems);
    if let (Some(x), Some(y)) = (&x, &y) {
        let cells = x.values.len().saturating_mul(y.values.len());
        if cells > MAX_CELLS {
            problems.push(Problem::new(
                Item::Option(format!("--x {:?} --y {:?}", args.x, args.y)),
                None,
                format!("together make {cells} cells; a map has at most {MAX_CELLS} (the x values times the y values)"),
            ));
        }
    }
    let bad = |problems: &mut Vec<Problem>, option: &str, message: String| {
        problems.push(Problem::new(Item::Option(option.into()), None, message));
    };
    let measure = Measure::ALL
        .iter()
        .find(|(_, n)| *n == args.color)
        .map(|(m, _)| *m);
    if measure.is_none() {
        let known: Vec<&str> = Measure::ALL.iter().map(|(_, n)| *n).collect();
        bad(
            &mut problems,
            "--color",
            format!(
                "{:?} is not a measure (known: {})",
                args.color,
                known.join(", ")
            ),
        );
    }
    if measure.is_some_and(|m| !m.is_integer()) && args.boundaries.is_some() {
        bad(
            &mut problems,
            "--boundaries",
            format!("needs an integer measure; {} is real", args.color),
        );
    }
    // Given without --boundaries it would shape nothing: refused, not ignored.
    if args.width.is_some() && args.boundaries.is_none() {
        bad(
            &mut problems,
            "--width",
            "applies to --boundaries (the boundaries' bisection), which is not given".to_string(),
        );
    }
    let width_text = args.width.as_deref().unwrap_or(DEFAULT_WIDTH);
    let width = parse_exact(width_text)
        .map_err(|e| e.to_string())
        .and_then(|w| {
            (w > BigRational::from_integer(0.into()))
                .then_some(w)
                .ok_or_else(|| "must be > 0".to_string())
        });
    let width = width.map_err(|m| bad(&mut problems, "--width", m)).ok();
    if let (Some(x), Some(y), Some(w)) = (&x, &y, &width)
        && let Err(e) = check_width(x, y, w)
    {
        bad(&mut problems, "--width", format!("{width_text}: {e}"));
    }
    let until = crate::horizon_option(args.until.as_deref(), &mut problems);
    check_jobs(args.jobs, &mut problems);
    if let (Some(x), Some(y)) = (&x, &y)
        && x.name == y.name
    {
        bad(
            &mut problems,
            "--y",
            format!("must be another parameter than --x ({})", x.name),
        );
    }
    let axes = [("--x", &args.x, &x), ("--y", &args.y, &y)];
    let mut overrides = Vec::new();
    for text in &args.params {
        let name = text
            .split_once('=')
            .map_or(text.as_str(), |(n, _)| n)
            .trim();
        let axis = axes
            .iter()
            .find(|(_, _, a)| a.as_ref().is_some_and(|a| a.name == name));
        match axis {
            // The axis would silently replace the value.
            Some((option, ..)) => bad(
                &mut problems,
                &format!("--param {text:?}"),
                format!(
                    "fixes {name:?}, the parameter of {option}: a map takes its axes' values from --x and --y"
                ),
            ),
            None => overrides.push(Override::param(text)),
        }
    }
    // The axes' names become parameters (placeholder values, replaced
    // below), reported under their options; a --y that repeats --x's
    // parameter is reported above.
    for (option, text, axis) in axes {
        if let Some(axis) = axis
            && !(option == "--y" && x.as_ref().is_some_and(|x| x.name == axis.name))
        {
            overrides.push(Override {
                item: Item::Option(format!("{option} {text:?}")),
                text: format!("{}={}", axis.name, axis.values[0].exact_text()),
            });
        }
    }
    let template = match load_template(&args.template, &overrides) {
        Ok(t) => Some(t),
        Err(SceneError::Invalid { problems: p, .. }) => {
            problems.splice(0..0, p.0);
            None
        }
        Err(e) => return Err(Failure::scene(e)),
    };
    if let Some(t) = &template {
        for p in &t.parameters {
            let axis = [&x, &y].into_iter().flatten().any(|a| a.name == p.name);
            if !axis && p.values.len() != 1 {
                problems.push(Problem::new(
                    Item::Scene,
                    Some(&format!("sweep.{}", p.name)),
                    format!("has {} values; a map varies only --x and --y: fix it with --param {}=VALUE", p.values.len(), p.name),
                ));
            }
        }
    }
    let (Some(template), Some(x), Some(y), Some(measure), Some(width), true) =
        (template, x, y, measure, width, problems.is_empty())
    else {
        return Err(Failure::scene(SceneError::Invalid {
            origin: template_origin(&args.template),
            problems: Problems(problems),
        }));
    };
    let options = SweepOptions {
        until,
        max_events: Some(args.max_events),
    };
    let pool = thread_pool(args.jobs)?;
    let bar = points_bar(x.values.len() * y.values.len());
    let map = pool.install(|| solve_map(&template, x, y, measure, &options, &|| bar.inc(1)));
    bar.finish_and_clear();
    let unproven = map.count(PointStatus::NotProven);
    if unproven > 0 {
        eprintln!(
            "note: {unproven} of {} points not proven within --max-events {} (grey in the \
             map, unresolved in the boundaries); a larger budget proves them",
            map.statuses.len(),
            args.max_events
        );
    }
    let title = format!("{}: {}", template.name, measure.name());
    let svg = map_svg(&map, &title).map_err(|e| Failure::bad_input(anyhow::Error::from(e)))?;
    if let Some(path) = &args.boundaries {
        let found = pool.install(|| boundaries(&template, &map, &width, &options));
        let json = path
            .extension()
            .is_some_and(|e| e == "json" || e == "jsonl");
        std::fs::write(path, boundaries_text(&found, json)).map_err(|e| {
            Failure::bad_input(
                anyhow::Error::from(e)
                    .context(format!("cannot write the boundaries to {}", path.display())),
            )
        })?;
    }
    Ok(Output {
        text: svg,
        to: args.output,
        failure: None,
    })
}

/// `NAME=LO:HI:N` → an axis, or a problem naming the option. N is checked
/// before the values are made: each is held (and solved), so a mistyped N
/// must not reach the allocation.
fn parse_axis(option: &str, text: &str, problems: &mut Vec<Problem>) -> Option<Axis> {
    let form = "must be NAME=LO:HI:N with exact LO < HI and N >= 2 points, e.g. lambda=1/4:4:200";
    let parsed = text
        .split_once('=')
        .ok_or(form.to_string())
        .and_then(|(name, range)| {
            let parts: Vec<&str> = range.split(':').collect();
            let [lo, hi, n] = parts.as_slice() else {
                return Err(form.to_string());
            };
            let n = n.trim();
            let (lo, hi, count) = (parse_exact(lo), parse_exact(hi), n.parse::<usize>());
            let digits = !n.is_empty() && n.bytes().all(|b| b.is_ascii_digit());
            // The same rule as a sweep's ranges (MAX_VALUES values at most).
            if digits && count.as_ref().map_or(true, |c| *c > MAX_VALUES) {
                return Err(format!("N = {n}: an axis has at most {MAX_VALUES} values"));
            }
            match (lo, hi, count) {
                (Ok(lo), Ok(hi), Ok(n)) if n >= 2 && lo < hi => {
                    Ok(Axis::evenly(name.trim(), &lo, &hi, n))
                }
                _ => Err(form.to_string()),
            }
        });
    parsed
        .map_err(|message| {
            problems.push(Problem::new(
                Item::Option(format!("{option} {text:?}")),
                None,
                message,
            ))
        })
        .ok()
}

/// The boundaries as CSV or JSON lines, each end exact beside its decimal.
fn boundaries_text(found: &[Boundary], json: bool) -> String {
    let header = [
        "along",
        "at",
        "at_value",
        "a",
        "a_decimal",
        "b",
        "b_decimal",
        "measure_a",
        "measure_b",
        "resolved",
    ];
    let exact = |v: &Option<BigRational>| v.as_ref().map_or(String::new(), |v| v.exact_text());
    let rows: Vec<[String; 10]> = found
        .iter()
        .map(|b| {
            [
                b.along.clone(),
                b.at.0.clone(),
                b.at.1.exact_text(),
                b.a.exact_text(),
                to_decimal(&b.a, DECIMALS),
                b.b.exact_text(),
                to_decimal(&b.b, DECIMALS),
                exact(&b.measure_a),
                exact(&b.measure_b),
                b.resolved.to_string(),
            ]
        })
        .collect();
    if json {
        rows.iter()
            .map(|r| {
                let object: serde_json::Map<String, serde_json::Value> = header
                    .iter()
                    .zip(r)
                    .map(|(k, v)| (k.to_string(), serde_json::Value::from(v.as_str())))
                    .collect();
                serde_json::Value::Object(object).to_string() + "\n"
            })
            .collect()
    } else {
        let mut w = csv::Writer::from_writer(Vec::new());
        w.write_record(header)
            .expect("writing to memory cannot fail");
        for r in &rows {
            w.write_record(r).expect("writing to memory cannot fail");
        }
        String::from_utf8(w.into_inner().expect("a Vec flushes")).expect("UTF-8")
    }
}
