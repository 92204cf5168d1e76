//! Test fixtures shared by the unit tests of the result modules.

use crate::engine::{SolveOptions, solve};
use crate::number::{BigRational, q};
use crate::scene::Scene;

use super::Solution;

/// The seed's Example 1 solved exactly up to `until`.
pub(crate) fn example_1(until: &str) -> Solution<BigRational> {
    let scene = Scene::seed_example_1();
    solve(&scene.network, "seed", &SolveOptions::until(q(until))).expect("fits the budget")
}
