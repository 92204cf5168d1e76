//! The seed paper's Example 1, embedded so that `exactwave` with no
//! arguments can solve it on any machine.

/// Scene file text of the seed's Example 1 (`examples/scenes/seed-example-1.toml`).
pub const SEED_EXAMPLE_1: &str = include_str!("../../examples/scenes/seed-example-1.toml");

/// The origin label used in messages about the embedded scene.
pub const SEED_EXAMPLE_1_ORIGIN: &str = "<embedded seed example 1>";
