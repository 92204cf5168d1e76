//! Solving a scene through the library API and reading results off it.
//!
//! `cargo run --example library_api`

use exactwave::engine::{SolveOptions, solve};
use exactwave::number::{BigRational, Number, parse_exact};
use exactwave::scene::Scene;

fn main() {
    let scene = Scene::from_toml_str(
        include_str!("scenes/seed-example-1.toml"),
        "seed-example-1.toml",
    )
    .expect("the seed scene is valid");
    let until = scene.until.clone().expect("the scene names its horizon");
    let solution = solve::<BigRational>(&scene.network, &scene.name, &SolveOptions::until(until))
        .expect("the run fits the default event budget");
    for t in &solution.transitions {
        let name = &solution.network.node(t.node).name;
        println!(
            "{:>12} {:<8} {}",
            t.time.exact_text(),
            name,
            t.kind.as_str()
        );
    }
    let rod2 = scene.network.find_segment("rod2").expect("rod2 exists");
    let x = parse_exact("0.1").unwrap();
    let t = parse_exact("1.9").unwrap();
    let state = solution.state_at(rod2, &x, &t);
    println!(
        "rod2 at x = 1/10, t = 19/10: v = {}, eps = {}",
        state.velocity, state.strain
    );
}
