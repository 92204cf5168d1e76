//! The speed of the figures a user draws: `exactwave lattice`, `plot` and
//! `report` as the command line runs them (solve, then the figure written
//! to memory), on the benchmark scenes against the horizon.
//!
//! ```text
//! cargo run --release --example figure_speed > examples/figures/figure-speed.md
//! cargo run --example figure_speed -- --quick   # first horizon of each scene only (CI)
//! ```
//!
//! Each figure is timed over the median of three runs, after one solve
//! (`fast`), which is timed too. The table gives the state domains (one
//! polygon each in the diagram) and the sizes of the diagram and of the
//! page, so that a figure's time can be read against its output.

use std::path::Path;
use std::time::{Duration, Instant};

use exactwave::engine::SolveOptions;
use exactwave::number::{SmallRational, parse_exact};
use exactwave::render::Report;
use exactwave::render::figure::html::report_html;
use exactwave::render::figure::lattice::{LatticeOptions, lattice_svg};
use exactwave::render::figure::plot::{energy_panel, force_panel, gap_panel, panels_svg};
use exactwave::scene::Scene;

/// The jobs: scene file (under `examples/scenes/`) and horizons.
const JOBS: &[(&str, &[&str])] = &[
    ("seed-example-1.toml", &["6", "300"]),
    ("seed-example-2.toml", &["10", "240"]),
    ("chain-of-three-bodies.toml", &["12", "16", "20"]),
    ("welded-unrelated-travel-times.toml", &["10", "20"]),
];

/// The median time of three runs of `job`, and its last output's length.
fn timed(mut job: impl FnMut() -> usize) -> (Duration, usize) {
    let mut times = Vec::new();
    let mut len = 0;
    for _ in 0..3 {
        let start = Instant::now();
        len = job();
        times.push(start.elapsed());
    }
    times.sort();
    (times[1], len)
}

fn ms(d: Duration) -> String {
    format!("{:.1}", d.as_secs_f64() * 1e3)
}

fn mb(bytes: usize) -> String {
    format!("{:.1}", bytes as f64 / 1e6)
}

fn main() {
    let quick = std::env::args().any(|a| a == "--quick");
    println!("# The figures a user draws: speed against output\n");
    println!(
        "`cargo run --release --example figure_speed`, on {} (`nproc` = {}). Times in ms, \
         median of three runs, `fast` backend: solve = the solve alone; diagram = \
         `exactwave lattice` (`lattice_svg`); energy = `plot --energy`; constraints = \
         `plot --gap` and `plot --force` of every contact and barrier; page = `exactwave \
         report` (`Report::new` and `report_html`, which draws all of them). Sizes in MB.\n",
        std::env::consts::ARCH,
        std::thread::available_parallelism().map_or(1, |n| n.get())
    );
    println!(
        "| scene | until | domains | solve | diagram | diagram MB | energy | constraints | page | page MB |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|");
    for (file, horizons) in JOBS {
        let path = Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("examples/scenes")
            .join(file);
        let scene = Scene::from_file(&path).expect("a valid scene");
        let horizons = if quick { &horizons[..1] } else { horizons };
        for until in horizons {
            let options = SolveOptions::until(parse_exact(until).expect("a number"));
            let start = Instant::now();
            let sol = scene
                .solve::<SmallRational>(&options)
                .expect("within budget");
            let solve = start.elapsed();
            let domains: usize = sol.network.segment_ids().map(|s| sol.domain_count(s)).sum();
            let (diagram, diagram_len) = timed(|| {
                lattice_svg(&sol, &LatticeOptions::default())
                    .expect("draws")
                    .len()
            });
            let (energy, _) = timed(|| {
                panels_svg(&[energy_panel(&sol)], (900, 500))
                    .expect("draws")
                    .len()
            });
            let constraints: Vec<_> = sol
                .network
                .nodes()
                .filter(|(_, n)| n.kind.is_constraint())
                .map(|(id, _)| id)
                .collect();
            let (gaps, _) = timed(|| {
                constraints
                    .iter()
                    .map(|&id| {
                        panels_svg(&[gap_panel(&sol, id), force_panel(&sol, id)], (900, 900))
                            .expect("draws")
                            .len()
                    })
                    .sum()
            });
            let (page, page_len) = timed(|| {
                report_html(&sol, &Report::new(&sol, &[]))
                    .expect("draws")
                    .len()
            });
            println!(
                "| {file} | {until} | {domains} | {} | {} | {} | {} | {} | {} | {} |",
                ms(solve),
                ms(diagram),
                mb(diagram_len),
                ms(energy),
                ms(gaps),
                ms(page),
                mb(page_len),
            );
        }
    }
}
