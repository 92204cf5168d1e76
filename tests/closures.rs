//! Gap closures the solver schedules between arrivals (`may_close_by` in
//! `src/engine/solver.rs` skips a closure only when it is surely after the
//! next arrival on the constraint's lines).

mod common;

use exactwave::engine::{SolveOptions, solve};
use exactwave::number::{BigRational, Number, SmallRational, parse_exact};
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

/// The margin `may_close_by` leaves for rounding is relative to the size of
/// the times (`1e-9 × scale`), so that a closure whose `f64` time rounds
/// after the next arrival's, though it is exactly before it, is still
/// scheduled. Striker `a` (L = 1/10, v = 1) on `b` (L = 10000.1, at rest),
/// equal impedances, contact gap 0; `b`'s right end faces a wall at
/// `g = 1/5 - 10^-15`. By hand, as in
/// [`a_closure_before_the_next_arrival_is_kept`]: the contact closes at 0
/// (V = 1/2, `b` carries f = 1/2); `a`'s tail returns f = 0 to the contact
/// at 1/5 (zero force keeps it closed), so `b` carries f = 0 from 1/5. At
/// 10000.1 the front f = 1/2 reaches the wall end, which moves at 1: the
/// gap closes at `10000.1 + g = 10000.3 - 10^-15`, exactly 10^-15 before
/// the next arrival (f = 0, at 1/5 + 10000.1 = 10000.3). The wall then
/// stays closed to the horizon 10000.3 (the arrival brings zero force),
/// and the wall's first reflection reaches the contact only at 20000.2.
///
/// In `f64` (spacing `u = 2^-39` there): `fl(10000.1) = 10000.1 + u/5`,
/// and adding `fl(g)` gives `10000.3 - 10^-15 + u/5`, which is `0.6u`
/// above `fl(10000.3) = 10000.3 - 2u/5`: it rounds to
/// `fl(10000.3) + u`. The approximations thus put the closure `u ≈ 1.8e-12`
/// after the arrival: inside `1e-9 × 10000.3 ≈ 1e-5`, outside
/// `1e-9 / 10000.3 ≈ 1e-13`.
#[test]
fn a_closure_just_before_an_arrival_at_large_times_is_kept() {
    // The premise: the rounded closure time is after the rounded arrival.
    let (at, next) = (10000.1_f64 + 0.199999999999999_f64, 10000.3_f64);
    assert_eq!(at - next, 2f64.powi(-39));

    let scene = Scene::from_toml_str(
        r#"
        until = "10000.3"
        [[segment]]
        name = "a"
        length = "0.1"
        area = "1"
        velocity = "1"
        [[segment]]
        name = "b"
        length = "10000.1"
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
        gap = "0.199999999999999"
        "#,
        "closure at large times",
    )
    .unwrap();
    let expected = [
        (q("0"), "contact".to_string(), TransitionKind::Collision),
        (
            q("10000.299999999999999"),
            "wall".to_string(),
            TransitionKind::Collision,
        ),
    ];
    fn transitions<T: Number>(scene: &Scene) -> Vec<common::NamedTransition> {
        let options = SolveOptions::until(q("10000.3"));
        let sol = solve::<T>(&scene.network, &scene.name, &options).unwrap();
        common::named_transitions(&sol)
    }
    assert_eq!(transitions::<BigRational>(&scene), expected);
    assert_eq!(transitions::<SmallRational>(&scene), expected);
}
