//! Sweeps through the library: the seed's Table 2 and Fig. 6 as a sweep of
//! `examples/templates/seed-family.toml`, checked against the exact values
//! P-008 established independently (stored in tests/common/seed_table_2.rs,
//! shared with tests/seed_paper.rs), and rows independent of the number of
//! threads.

#[path = "common/seed_table_2.rs"]
mod seed_table_2;

use exactwave::number::{BigRational, parse_exact};
use exactwave::sweep::output::{cells, csv_record};
use exactwave::sweep::{PointStatus, SweepOptions, SweepRow, Template, solve_points};
use seed_table_2::{CONFIGS, FIG_6_EXACT, LAMBDAS, TABLE_2_EXACT};

fn q(s: &str) -> BigRational {
    parse_exact(s).unwrap()
}

/// Table 2's lambda as the scene files read it: 0.33 is exactly 1/3.
fn lambda(s: &str) -> BigRational {
    if s == "0.33" { q("1/3") } else { q(s) }
}

fn family() -> Template {
    Template::from_file("examples/templates/seed-family.toml", &[]).unwrap()
}

fn all_rows(t: &Template) -> Vec<SweepRow> {
    let indices: Vec<usize> = (0..t.len()).collect();
    solve_points(t, &indices, &SweepOptions::default(), &|| ())
}

/// The row of configuration (l1, l2, l3) and lambda.
fn row_of<'a>(t: &Template, rows: &'a [SweepRow], c: (&str, &str, &str), l: &str) -> &'a SweepRow {
    let want = [q(c.0), q(c.1), lambda(l)];
    let names: Vec<&str> = t.parameters.iter().map(|p| p.name.as_str()).collect();
    assert_eq!(names, ["l1", "l2", "lambda"]);
    rows.iter()
        .find(|r| r.values == want)
        .expect("a grid point")
}

#[test]
fn seed_family_sweep_reproduces_table_2_exactly() {
    let t = family();
    let rows = all_rows(&t);
    // 3 x 3 x 4 points: the 24 with l1 + l2 < 1 are Table 2's, the 12 with
    // l1 + l2 >= 1 give rod3 a length <= 0.
    assert_eq!(rows.len(), 36);
    let invalid: Vec<&SweepRow> = rows
        .iter()
        .filter(|r| r.status == PointStatus::Invalid)
        .collect();
    assert_eq!(invalid.len(), 12);
    for r in &invalid {
        assert!(r.values[0].clone() + r.values[1].clone() >= q("1"), "{r:?}");
        assert!(
            r.message
                .as_ref()
                .unwrap()
                .contains(r#"segment "rod3": length must be > 0"#)
        );
    }
    let mut wrong = Vec::new();
    for (i, c) in CONFIGS.iter().enumerate() {
        assert_eq!(q(c.2), q("1") - q(c.0) - q(c.1), "l3 = 1 - l1 - l2");
        for (j, l) in LAMBDAS.iter().enumerate() {
            let r = row_of(&t, &rows, *c, l);
            let m = r.measures.as_ref().unwrap();
            if r.status != PointStatus::Proven || m.repeated() != TABLE_2_EXACT[i][j] {
                wrong.push(format!(
                    "{c:?} lambda {l}: {:?}, {} repeated, expected {}",
                    r.status,
                    m.repeated(),
                    TABLE_2_EXACT[i][j]
                ));
            }
        }
    }
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}

/// Fig. 6: the proven end of impact T_II is the last separation (P-008's
/// reading), exactly.
#[test]
fn seed_family_sweep_reproduces_fig_6_end_times() {
    let t = family();
    let rows = all_rows(&t);
    for (c, l, _, t_ii) in FIG_6_EXACT {
        let m = row_of(&t, &rows, c, l).measures.as_ref().unwrap();
        assert_eq!(m.t_ii, Some(q(t_ii)), "{c:?} lambda {l}");
    }
}

/// The rows do not depend on the number of threads nor on the order the
/// points are asked in: byte-identical CSV with 1 and 2 threads.
#[test]
fn sweep_rows_are_identical_with_one_and_two_threads() {
    let t = family();
    let indices: Vec<usize> = (0..t.len()).collect();
    let text = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        let rows = pool.install(|| solve_points(&t, &indices, &SweepOptions::default(), &|| ()));
        let mut w = csv::Writer::from_writer(Vec::new());
        for r in &rows {
            w.write_record(csv_record(&cells(&t, r))).unwrap();
        }
        String::from_utf8(w.into_inner().unwrap()).unwrap()
    };
    let one = text(1);
    assert_eq!(one, text(2));
    assert_eq!(one.lines().count(), 36);
}
