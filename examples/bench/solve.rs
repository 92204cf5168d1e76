//! Criterion suite: `solve` on the benchmark scenes for each number backend,
//! the grid baseline at several resolutions, and the whole job of
//! `exactwave solve` (solve, report, text and JSON) on the scenes harder
//! than the seed's (group `job`; the phase split is `examples/job_speed.rs`).
//!
//! `cargo bench --bench solve` (add `-- --quick` for a short run). Kept
//! short on purpose: one second of measurement per case.

use std::time::Duration;

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use exactwave::baseline::{GridOptions, scenes, solve_grid};
use exactwave::engine::{SolveOptions, solve};
use exactwave::number::{BigRational, Number, SmallRational};
use exactwave::render::{Report, render_json, render_text};
use exactwave::scene::Scene;
use num_bigint::BigInt;

fn q(n: i64) -> BigRational {
    BigRational::from_integer(BigInt::from(n))
}

fn backend<T: Number>(c: &mut Criterion, group: &str, scene: &scenes::BenchScene) {
    let options = SolveOptions::until(scene.until.clone());
    c.benchmark_group(group).bench_function(T::NAME, |b| {
        b.iter(|| solve::<T>(&scene.network, &scene.name, &options).expect("within budget"))
    });
}

/// The job the CLI runs: solve, read the report, render text and JSON.
fn job<T: Number>(c: &mut Criterion, file: &str, text: &str, until: i64) {
    let scene = Scene::from_toml_str(text, file).expect("a valid scene");
    let options = SolveOptions::until(q(until));
    let id = format!("{file} until {until}");
    c.benchmark_group("job")
        .bench_function(BenchmarkId::new(T::NAME, id), |b| {
            b.iter(|| {
                let sol = solve::<T>(&scene.network, &scene.name, &options).expect("within budget");
                let report = Report::new(&sol, &[]);
                (render_text(&report), render_json(&report))
            })
        });
}

fn jobs(c: &mut Criterion) {
    let cases = [
        (
            "seed-example-2",
            include_str!("../scenes/seed-example-2.toml"),
            240,
        ),
        (
            "chain-of-three-bodies",
            include_str!("../scenes/chain-of-three-bodies.toml"),
            24,
        ),
        (
            "welded-unrelated-travel-times",
            include_str!("../scenes/welded-unrelated-travel-times.toml"),
            40,
        ),
    ];
    for (file, text, until) in cases {
        job::<SmallRational>(c, file, text, until);
        job::<f64>(c, file, text, until);
    }
}

fn grid(c: &mut Criterion, group: &str, scene: &scenes::BenchScene, resolutions: &[usize]) {
    let mut g = c.benchmark_group(group);
    for &res in resolutions {
        let options = GridOptions::new(res, Number::to_f64(&scene.until));
        g.bench_with_input(BenchmarkId::new("grid", res), &options, |b, o| {
            b.iter(|| solve_grid(&scene.network, o))
        });
    }
}

fn benches(c: &mut Criterion) {
    let seed = Scene::from_toml_str(
        include_str!("../scenes/seed-example-1.toml"),
        "seed-example-1.toml",
    )
    .unwrap();
    let seed = scenes::BenchScene {
        name: seed.name.clone(),
        until: seed.until.clone().unwrap_or(q(6)),
        network: seed.network,
        hard: false,
    };
    let cases = [
        ("seed-example-1", seed, &[10usize, 100, 1000][..]),
        (
            "seed-example-2",
            scenes::seed_example_2(q(10)),
            &[10usize, 100][..],
        ),
        (
            "stepped-horn-50",
            scenes::stepped_horn(50, q(1)),
            &[10, 30][..],
        ),
        (
            "newtons-cradle-5",
            scenes::newtons_cradle(5, q(3)),
            &[10, 100, 1000][..],
        ),
        (
            "long-horizon-300",
            scenes::seed_example_1(q(300)),
            &[10][..],
        ),
    ];
    for (group, scene, resolutions) in &cases {
        backend::<BigRational>(c, group, scene);
        backend::<SmallRational>(c, group, scene);
        backend::<f64>(c, group, scene);
        grid(c, group, scene, resolutions);
    }
}

/// The seed's Table 2 grid (36 points, 24 solved to their proven end) as a
/// sweep, on rayon's default pool.
fn sweep(c: &mut Criterion) {
    let template = exactwave::sweep::Template::from_toml_str(
        include_str!("../templates/seed-family.toml"),
        "seed-family.toml",
        &[],
    )
    .unwrap();
    let indices: Vec<usize> = (0..template.len()).collect();
    let options = exactwave::sweep::SweepOptions::default();
    c.bench_function("sweep/seed-family-36", |b| {
        b.iter(|| exactwave::sweep::solve_points(&template, &indices, &options, &|| ()))
    });
}

criterion_group! {
    name = solve_benches;
    config = Criterion::default()
        .sample_size(10)
        .warm_up_time(Duration::from_millis(300))
        .measurement_time(Duration::from_secs(1));
    targets = benches, jobs, sweep
}
criterion_main!(solve_benches);
