//! The seed paper's Example 1 reproduced: its Table 1 side by side with the
//! exact solution, and its Figs. 2–5 as SVG.
//!
//! ```sh
//! cargo run --example seed_example_1 -- --figures examples/figures > examples/figures/seed-table-1.md
//! ```
//!
//! prints the table (Markdown) and writes `fig2-characteristics.svg`,
//! `fig3-state-at-0.8.svg`, `fig4-state-at-1.6.svg`, `fig5-state-at-2.9.svg`
//! and `fig3-5-gap.svg` into the folder given.
//!
//! The paper's printed values (two decimals) are kept below as data, cited
//! from the seed paper's Table 1; `proofs/P-007-seed-paper-errata.md` derives
//! the exact values by hand and explains every difference. Each paper domain
//! is located by a point inside it, chosen by hand (the same points as
//! `tests/seed_paper.rs`); the exact domain containing that point gives the
//! exact values and this crate's label (time order, P-081). The paper also
//! splits domains along lines that carry no change (its I4–I10 are one
//! domain), so its numbering runs ahead of the exact one. A cell is flagged
//! when it differs from the exact value by more than rounding (0.005).

use std::cmp::Ordering;

use exactwave::engine::{SolveOptions, solve};
use exactwave::number::{BigRational, Number, parse_exact, to_decimal};
use exactwave::render::figure::lattice::{LatticeOptions, lattice_svg};
use exactwave::render::figure::plot::{gap_panel, panels_svg, profile_panels};
use exactwave::results::{Domain, Solution, domain_label};
use exactwave::scene::Scene;

/// The paper's domain, a point inside it `(x, t)` (x from its segment's
/// left end), its printed `f, phi, eps, v`, and why it differs where it
/// does.
struct Row {
    label: &'static str,
    segment: &'static str,
    at: (&'static str, &'static str),
    paper: [&'static str; 4],
    reason: &'static str,
}

const CARRIED: &str = "rounded amplitudes carried forward (P-007 a)";
const STALE: &str = "stale wave at t = 2.65 (P-007 b)";

/// Seed paper, Table 1 (Example 1), printed values.
const TABLE_1: [Row; 46] = [
    row(
        "I0",
        "rod1",
        ("1/20", "1/10"),
        ["0.50", "0.50", "0.00", "1.00"],
        CARRIED,
    ),
    row(
        "I1",
        "rod1",
        ("1/10", "3/20"),
        ["0.50", "0.25", "-0.25", "0.75"],
        CARRIED,
    ),
    row(
        "I2",
        "rod1",
        ("1/10", "2/5"),
        ["0.25", "0.25", "0.00", "0.50"],
        CARRIED,
    ),
    row(
        "I3",
        "rod1",
        ("1/10", "11/20"),
        ["0.25", "0.13", "-0.12", "0.38"],
        CARRIED,
    ),
    row(
        "I4",
        "rod1",
        ("1/10", "3/4"),
        ["0.13", "0.13", "0.00", "0.26"],
        CARRIED,
    ),
    row(
        "I5–I10",
        "rod1",
        ("1/10", "3/2"),
        ["0.13", "0.13", "0.00", "0.26"],
        CARRIED,
    ),
    row(
        "I11, I12",
        "rod1",
        ("1/10", "2"),
        ["0.13", "-0.13", "-0.26", "0.00"],
        CARRIED,
    ),
    row(
        "I13",
        "rod1",
        ("1/20", "53/25"),
        ["-0.13", "-0.13", "0.00", "-0.26"],
        CARRIED,
    ),
    row(
        "I14",
        "rod1",
        ("3/20", "52/25"),
        ["0.13", "-0.03", "-0.16", "0.10"],
        CARRIED,
    ),
    row(
        "I15",
        "rod1",
        ("1/10", "11/5"),
        ["-0.13", "-0.03", "0.10", "-0.16"],
        CARRIED,
    ),
    row(
        "I16",
        "rod1",
        ("1/20", "23/10"),
        ["-0.03", "-0.03", "0.00", "-0.06"],
        CARRIED,
    ),
    row(
        "I17",
        "rod1",
        ("3/20", "58/25"),
        ["-0.13", "-0.16", "-0.03", "-0.29"],
        CARRIED,
    ),
    row(
        "I18",
        "rod1",
        ("1/10", "121/50"),
        ["-0.03", "-0.16", "-0.13", "-0.19"],
        CARRIED,
    ),
    row(
        "I19",
        "rod1",
        ("1/50", "5/2"),
        ["-0.16", "-0.16", "0.00", "-0.32"],
        CARRIED,
    ),
    row(
        "I20",
        "rod1",
        ("3/20", "5/2"),
        ["-0.03", "-0.40", "-0.37", "-0.43"],
        CARRIED,
    ),
    row(
        "I21",
        "rod1",
        ("1/10", "13/5"),
        ["-0.16", "-0.40", "-0.24", "-0.56"],
        CARRIED,
    ),
    row(
        "I22",
        "rod1",
        ("1/20", "27/10"),
        ["-0.40", "-0.40", "0.00", "-0.80"],
        CARRIED,
    ),
    row(
        "I23",
        "rod1",
        ("1/10", "14/5"),
        ["-0.40", "-0.46", "-0.06", "-0.86"],
        STALE,
    ),
    row(
        "I24",
        "rod1",
        ("3/20", "68/25"),
        ["-0.16", "-0.46", "-0.30", "-0.62"],
        STALE,
    ),
    row(
        "II0",
        "rod2",
        ("3/10", "1/10"),
        ["0.00", "0.00", "0.00", "0.00"],
        CARRIED,
    ),
    row(
        "II1",
        "rod2",
        ("1/10", "1/5"),
        ["0.75", "0.00", "-0.75", "0.75"],
        CARRIED,
    ),
    row(
        "II2",
        "rod2",
        ("1/10", "3/5"),
        ["0.38", "0.00", "-0.38", "0.38"],
        CARRIED,
    ),
    row(
        "II3",
        "rod2",
        ("3/10", "3/5"),
        ["0.75", "0.38", "-0.37", "1.13"],
        CARRIED,
    ),
    row(
        "II4, II5",
        "rod2",
        ("1/5", "9/10"),
        ["0.38", "0.38", "0.00", "0.76"],
        CARRIED,
    ),
    row(
        "II6, II7",
        "rod2",
        ("1/5", "6/5"),
        ["0.38", "0.19", "-0.19", "0.57"],
        CARRIED,
    ),
    row(
        "II8",
        "rod2",
        ("1/20", "13/10"),
        ["0.19", "0.19", "0.00", "0.38"],
        CARRIED,
    ),
    row(
        "II9",
        "rod2",
        ("7/20", "7/5"),
        ["0.38", "-0.38", "-0.76", "0.00"],
        CARRIED,
    ),
    row(
        "II10",
        "rod2",
        ("1/5", "8/5"),
        ["0.19", "-0.38", "-0.57", "-0.19"],
        CARRIED,
    ),
    row(
        "II11",
        "rod2",
        ("1/20", "17/10"),
        ["-0.38", "-0.38", "0.00", "-0.76"],
        CARRIED,
    ),
    row(
        "II12",
        "rod2",
        ("7/20", "9/5"),
        ["0.19", "-0.19", "-0.38", "0.00"],
        CARRIED,
    ),
    row(
        "II13",
        "rod2",
        ("1/20", "48/25"),
        ["0.39", "-0.38", "-0.77", "0.01"],
        CARRIED,
    ),
    row(
        "II14",
        "rod2",
        ("1/5", "48/25"),
        ["-0.38", "-0.19", "0.19", "-0.57"],
        CARRIED,
    ),
    row(
        "II15",
        "rod2",
        ("1/10", "41/20"),
        ["0.39", "-0.19", "-0.58", "0.20"],
        CARRIED,
    ),
    row(
        "II16",
        "rod2",
        ("7/20", "21/10"),
        ["-0.38", "-0.76", "-0.38", "-1.14"],
        CARRIED,
    ),
    row(
        "II17",
        "rod2",
        ("1/10", "11/5"),
        ["0.29", "-0.19", "-0.48", "0.10"],
        CARRIED,
    ),
    row(
        "II18",
        "rod2",
        ("1/50", "23/10"),
        ["-0.10", "-0.19", "-0.09", "-0.29"],
        CARRIED,
    ),
    row(
        "II19",
        "rod2",
        ("3/10", "9/4"),
        ["0.39", "-0.76", "-1.15", "-0.37"],
        CARRIED,
    ),
    row(
        "II20",
        "rod2",
        ("1/5", "23/10"),
        ["0.29", "-0.76", "-1.05", "-0.47"],
        CARRIED,
    ),
    row(
        "II21",
        "rod2",
        ("19/50", "47/20"),
        ["0.39", "-0.37", "-0.76", "0.02"],
        CARRIED,
    ),
    row(
        "III0",
        "rod3",
        ("3/10", "1/10"),
        ["0.00", "0.00", "0.00", "0.00"],
        CARRIED,
    ),
    row(
        "III1",
        "rod3",
        ("1/5", "4/5"),
        ["1.13", "0.00", "-1.13", "1.13"],
        CARRIED,
    ),
    row(
        "III2",
        "rod3",
        ("7/20", "1"),
        ["1.13", "-1.13", "-2.26", "0.00"],
        CARRIED,
    ),
    row(
        "III3",
        "rod3",
        ("1/20", "9/10"),
        ["0.57", "0.00", "-0.57", "0.57"],
        CARRIED,
    ),
    row(
        "III4",
        "rod3",
        ("1/5", "6/5"),
        ["0.57", "-1.13", "-1.70", "-0.56"],
        CARRIED,
    ),
    row(
        "III5",
        "rod3",
        ("1/20", "13/10"),
        ["1.14", "-1.13", "-2.27", "0.01"],
        CARRIED,
    ),
    row(
        "III6",
        "rod3",
        ("3/10", "29/20"),
        ["0.57", "-0.57", "-1.14", "0.00"],
        CARRIED,
    ),
];

const fn row(
    label: &'static str,
    segment: &'static str,
    at: (&'static str, &'static str),
    paper: [&'static str; 4],
    reason: &'static str,
) -> Row {
    Row {
        label,
        segment,
        at,
        paper,
        reason,
    }
}

fn q(s: &str) -> BigRational {
    parse_exact(s).expect("a number of the table")
}

/// Whether `(x, t)` lies strictly inside a convex polygon (either
/// orientation), exactly.
fn inside(d: &Domain<BigRational>, x: &BigRational, t: &BigRational) -> bool {
    let v = &d.vertices;
    let signs: Vec<Ordering> = (0..v.len())
        .map(|i| {
            let (a, b) = (&v[i], &v[(i + 1) % v.len()]);
            ((&b.0 - &a.0) * (t - &a.1) - (&b.1 - &a.1) * (x - &a.0)).cmp(&q("0"))
        })
        .collect();
    signs.iter().all(|s| *s == Ordering::Greater) || signs.iter().all(|s| *s == Ordering::Less)
}

/// The exact domain (and its label) containing the point.
fn find(sol: &Solution<BigRational>, r: &Row) -> (String, Domain<BigRational>) {
    let s = sol.network.find_segment(r.segment).expect("a seed segment");
    let (x, t) = (q(r.at.0), q(r.at.1));
    sol.domains_in_time_order(s)
        .into_iter()
        .enumerate()
        .find(|(_, d)| inside(d, &x, &t))
        .map(|(k, d)| (domain_label(s, k), d))
        .unwrap_or_else(|| panic!("{}: the point is on a front", r.label))
}

fn table(sol: &Solution<BigRational>) -> String {
    let mut out = String::from(
        "| paper | exact domain | f (paper / exact) | φ | ε | v | differs beyond rounding |\n\
         |---|---|---|---|---|---|---|\n",
    );
    let mut flagged = 0;
    for r in &TABLE_1 {
        let (label, d) = find(sol, r);
        let exact = [d.f.clone(), d.phi.clone(), &d.phi - &d.f, &d.f + &d.phi];
        let names = ["f", "φ", "ε", "v"];
        let mut cells = Vec::new();
        let mut differs = Vec::new();
        for ((paper, exact), name) in r.paper.iter().zip(&exact).zip(names) {
            let off = (q(paper) - exact).abs() > q("0.005");
            let mark = if off { " **≠**" } else { "" };
            cells.push(format!(
                "{paper} / {} ({}){mark}",
                exact.exact_text(),
                to_decimal(exact, 3)
            ));
            if off {
                differs.push(name);
            }
        }
        let why = if differs.is_empty() {
            "—".to_string()
        } else {
            flagged += 1;
            format!("{}: {}", differs.join(", "), r.reason)
        };
        out.push_str(&format!(
            "| {} | {label} | {} | {why} |\n",
            r.label,
            cells.join(" | ")
        ));
    }
    out.push_str(&format!(
        "\n{flagged} of {} rows differ beyond rounding (c = 1, so ε = φ − f and v = f + φ).\n",
        TABLE_1.len()
    ));
    out
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let figures = match args.as_slice() {
        [] => None,
        [flag, dir] if flag == "--figures" => Some(std::path::PathBuf::from(dir)),
        _ => return Err("usage: seed_example_1 [--figures DIR]".into()),
    };
    let scene = Scene::seed_example_1();
    let sol = solve::<BigRational>(&scene.network, &scene.name, &SolveOptions::until(q("6")))?;
    println!(
        "# Seed paper, Example 1: Table 1 against the exact solution\n\n\
         Regenerate with `cargo run --example seed_example_1 -- --figures examples/figures`. \
         Paper values as printed (two decimals); exact values with three decimals. \
         Domains located by a point inside each; labels of the exact domains in time order \
         (P-081). Reasons: proofs/P-007-seed-paper-errata.md.\n"
    );
    print!("{}", table(&sol));
    if let Some(dir) = figures {
        std::fs::create_dir_all(&dir)?;
        let lattice = LatticeOptions::default()
            .window(None, Some(q("3")))
            .with_labels();
        std::fs::write(
            dir.join("fig2-characteristics.svg"),
            lattice_svg(&sol, &lattice)?,
        )?;
        for (file, t) in [
            ("fig3-state-at-0.8.svg", "4/5"),
            ("fig4-state-at-1.6.svg", "8/5"),
            ("fig5-state-at-2.9.svg", "29/10"),
        ] {
            let svg = panels_svg(&profile_panels(&sol, &q(t)), (900, 820))?;
            std::fs::write(dir.join(file), svg)?;
        }
        let to_3 = solve::<BigRational>(&scene.network, &scene.name, &SolveOptions::until(q("3")))?;
        let contact = scene
            .network
            .find_node("contact")
            .expect("the seed's contact");
        let gap = panels_svg(&[gap_panel(&to_3, contact)], (900, 520))?;
        std::fs::write(dir.join("fig3-5-gap.svg"), gap)?;
    }
    Ok(())
}
