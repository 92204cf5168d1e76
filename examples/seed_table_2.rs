//! The seed paper's Table 2 and Fig. 6 as a sweep of
//! `examples/templates/seed-family.toml`: every cell exact, the paper's value
//! beside it, every differing cell flagged with P-008's explanation.
//!
//! ```text
//! cargo run --example seed_table_2
//! ```

#[path = "../tests/common/seed_table_2.rs"]
mod seed_table_2;

use exactwave::number::{BigRational, Number, parse_exact, to_decimal};
use exactwave::sweep::{PointStatus, SweepOptions, SweepRow, Template, solve_points};
use seed_table_2::{CONFIGS, FIG_6_PAPER, LAMBDAS, TABLE_2_PAPER};

fn q(s: &str) -> BigRational {
    parse_exact(s).unwrap()
}

fn main() {
    let t =
        Template::from_file("examples/templates/seed-family.toml", &[]).expect("a valid template");
    let indices: Vec<usize> = (0..t.len()).collect();
    let rows = solve_points(&t, &indices, &SweepOptions::default(), &|| ());
    // 0.33 in the paper is its intended 1/3 (P-008).
    let lambda = |s: &str| if s == "0.33" { q("1/3") } else { q(s) };
    let row = |c: (&str, &str, &str), l: &str| -> &SweepRow {
        let want = [q(c.0), q(c.1), lambda(l)];
        rows.iter()
            .find(|r| r.values == want)
            .expect("a grid point")
    };
    println!(
        "Table 2: repeated collisions (contact + barrier), each run to its proven end (P-011)"
    );
    println!("exact (paper); * = differs from the paper\n");
    println!(
        "{:<13}| {:<9}| {:<9}| {:<9}| {:<9}",
        "l1 l2 l3", "λ = 2", "λ = 3", "λ = 1/2", "λ = 1/3"
    );
    let mut differing = 0;
    for (i, c) in CONFIGS.iter().enumerate() {
        let mut line = format!("{:<13}", format!("{} {} {}", c.0, c.1, c.2));
        for (j, l) in LAMBDAS.iter().enumerate() {
            let r = row(*c, l);
            assert_eq!(r.status, PointStatus::Proven, "{c:?} {l}: {:?}", r.message);
            let exact = r.measures.as_ref().expect("solved").repeated();
            let paper = TABLE_2_PAPER[i][j];
            let flag = if exact == paper { " " } else { "*" };
            differing += usize::from(exact != paper);
            line += &format!("| {:<9}", format!("{exact}{flag} ({paper})"));
        }
        println!("{line}");
    }
    println!(
        "\n{differing} of 24 cells differ. P-008: the exact counts include micro-separations \
(the barrier opening at 3.8173 and hit again at 3.8183 for 0.4 0.2 0.4, λ = 3) that a \
computation to the paper's resolution does not see; for 0.6 0.2 0.2, λ = 3 the contact \
stays closed from 0 to 18/5 and the barrier from 2/5 to 4, so there is no repeated \
collision at all. The paper's qualitative claim (λ > 1: repeated collisions, λ < 1: \
practically none) holds."
    );
    println!("\nFig. 6: T_I (first separation) and T_II (proven end of impact)\n");
    println!(
        "{:<4}{:<19}{:<15}{:<30}",
        "fig", "l1 l2 l3, λ", "paper T_I/T_II", "exact T_I / T_II"
    );
    for (fig, c, l, p1, p2) in FIG_6_PAPER {
        let m = row(c, l).measures.clone().expect("solved");
        let show = |v: Option<BigRational>| {
            v.map_or("-".to_string(), |v| {
                format!("{} ≈ {}", v.exact_text(), to_decimal(&v, 3))
            })
        };
        let agrees = |paper: &str, v: &Option<BigRational>| {
            v.as_ref()
                .is_some_and(|v| (v.clone() - q(paper)).abs() <= q("0.005"))
        };
        let flag = if agrees(p1, &m.t_i) && agrees(p2, &m.t_ii) {
            ""
        } else {
            " *"
        };
        println!(
            "{fig:<4}{:<19}{:<15}{} / {}{flag}",
            format!("{} {} {}, {l}", c.0, c.1, c.2),
            format!("{p1} / {p2}"),
            show(m.t_i),
            show(m.t_ii)
        );
    }
    println!(
        "\n* = differs from the paper by more than its rounding (0.005). P-008: only T_I of a and b \
agree; c has T_II < T_I and e repeats a's configuration with other values, so the figure data \
as extracted are garbled; no reading of ε_I/ε_II found reproduces the paper's strains."
    );
}
