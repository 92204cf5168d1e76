//! Test fixtures shared by the unit tests of the result modules.

use crate::engine::{SolveOptions, solve};
use crate::network::Network;
use crate::number::{BigRational, q};
use crate::scene::Scene;

use super::Solution;

/// The seed's Example 1 solved exactly up to `until`.
pub(crate) fn example_1(until: &str) -> Solution<BigRational> {
    let scene = Scene::seed_example_1();
    solve(&scene.network, "seed", &SolveOptions::until(q(until))).expect("fits the budget")
}

/// One bar `"bar"` (L = A = E = c = 1, so Z = rho A = tau = 1) with the
/// given uniform velocity and end kinds (`"free"`, `"fixed"`, …), nodes
/// `"left"` and `"right"`.
pub(crate) fn bar(velocity: &str, left: &str, right: &str) -> Network {
    let text = format!(
        "[[segment]]\nname = \"bar\"\nlength = \"1\"\narea = \"1\"\nvelocity = \"{velocity}\"\n\
         [[node]]\nname = \"left\"\nkind = \"{left}\"\nends = [\"bar.left\"]\n\
         [[node]]\nname = \"right\"\nkind = \"{right}\"\nends = [\"bar.right\"]\n"
    );
    Scene::from_toml_str(&text, "bar")
        .expect("a valid bar")
        .network
}

/// A scene of `examples/scenes/` (by file name) solved up to `until`.
pub(crate) fn example_scene<T: crate::number::Number>(file: &str, until: &str) -> Solution<T> {
    let path = format!("{}/examples/scenes/{file}", env!("CARGO_MANIFEST_DIR"));
    let scene = Scene::from_file(std::path::Path::new(&path)).expect("an example scene");
    solve(&scene.network, &scene.name, &SolveOptions::until(q(until))).expect("fits the budget")
}
