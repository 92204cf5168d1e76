//! Gap closures the solver schedules between arrivals (`may_close_by` in
//! `src/engine/solver.rs` skips a closure only when it is surely after the
//! next arrival on the constraint's lines).

mod common;

use exactwave::engine::{SolveOptions, solve};
use exactwave::number::{BigRational, parse_exact};
use exactwave::results::TransitionKind;
use exactwave::scene::Scene;

fn q(s: &str) -> BigRational {
    parse_exact(s).unwrap()
}

/// Striker `a` (L = 1, v = 1) on `b` (L = 3, at rest), equal impedances,
/// contact gap 0; `b`'s right end faces a wall at 9/5. By hand (P-001):
/// at 0 the contact closes, V = 1/2, so `b` carries f = 1/2 from 0; `a`'s
/// free end returns phi = 0 as f = 0 at the contact at 2 (zero force keeps
/// it closed) and `b` carries f = 0 from 2. At 3 the front f = 1/2 reaches
/// the wall end, which moves at 2 × 1/2 = 1: the gap 9/5 closes at
/// 3 + 9/5 = 24/5, before the next arrival there (f = 0, at 2 + 3 = 5).
/// The closure is decided at t = 3 > 1, where a closing time computed with
/// `*` instead of `+` (3 × 9/5 = 27/5 > 5) would be skipped.
#[test]
fn a_closure_before_the_next_arrival_is_kept() {
    let scene = Scene::from_toml_str(
        r#"
        until = "5"
        [[segment]]
        name = "a"
        length = "1"
        area = "1"
        velocity = "1"
        [[segment]]
        name = "b"
        length = "3"
        area = "1"
        [[node]]
        name = "tail"
        kind = "free"
        ends = ["a.left"]
        [[node]]
        name = "contact"
        kind = "contact"
        ends = ["a.right", "b.left"]
        [[node]]
        name = "wall"
        kind = "barrier"
        ends = ["b.right"]
        gap = "9/5"
        "#,
        "closure",
    )
    .unwrap();
    let sol =
        solve::<BigRational>(&scene.network, &scene.name, &SolveOptions::until(q("5"))).unwrap();
    assert_eq!(
        common::named_transitions(&sol),
        [
            (q("0"), "contact".to_string(), TransitionKind::Collision),
            (q("24/5"), "wall".to_string(), TransitionKind::Collision),
        ]
    );
}
