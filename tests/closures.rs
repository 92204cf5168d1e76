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

/// Striker `a` (length `a`, v = 1) on `b` (length `b`, at rest), equal
/// impedances (c = 1), contact gap 0; `b`'s right end faces a wall at
/// `gap`. By hand (P-001): at 0 the contact closes, V = 1/2, so `b` carries
/// f = 1/2 from 0; `a`'s free end returns phi = 0 as f = 0 at the contact
/// at `2a` (zero force keeps it closed) and `b` carries f = 0 from `2a`.
/// At `b` the front f = 1/2 reaches the wall end, which moves at
/// 2 × 1/2 = 1: the gap closes at `b + gap`, the next arrival there
/// (f = 0) is at `2a + b` (when `2a < b`).
fn striker_bar_and_wall(a: &str, b: &str, gap: &str) -> Scene {
    let text = format!(
        "[[segment]]\nname = \"a\"\nlength = \"{a}\"\narea = \"1\"\nvelocity = \"1\"\n\
         [[segment]]\nname = \"b\"\nlength = \"{b}\"\narea = \"1\"\n\
         [[node]]\nname = \"tail\"\nkind = \"free\"\nends = [\"a.left\"]\n\
         [[node]]\nname = \"contact\"\nkind = \"contact\"\nends = [\"a.right\", \"b.left\"]\n\
         [[node]]\nname = \"wall\"\nkind = \"barrier\"\nends = [\"b.right\"]\ngap = \"{gap}\"\n"
    );
    Scene::from_toml_str(&text, "closure").unwrap()
}

/// The transitions of `scene` solved to `until` on backend `T`.
fn transitions<T: Number>(scene: &Scene, until: &str) -> Vec<common::NamedTransition> {
    let options = SolveOptions::until(q(until));
    let sol = solve::<T>(&scene.network, &scene.name, &options).unwrap();
    common::named_transitions(&sol)
}

/// [`striker_bar_and_wall`] with `a = 1`, `b = 3`, gap 9/5: the gap
/// closes at 3 + 9/5 = 24/5, before the next arrival there (at 2 + 3 =
/// 5). The closure is decided at t = 3 > 1, where a closing time computed
/// with `*` instead of `+` (3 × 9/5 = 27/5 > 5) would be skipped.
#[test]
fn a_closure_before_the_next_arrival_is_kept() {
    let scene = striker_bar_and_wall("1", "3", "9/5");
    assert_eq!(
        transitions::<BigRational>(&scene, "5"),
        [
            (q("0"), "contact".to_string(), TransitionKind::Collision),
            (q("24/5"), "wall".to_string(), TransitionKind::Collision),
        ]
    );
}

/// The margin `may_close_by` leaves for rounding is relative to the size of
/// the times (`1e-9 × scale`), so that a closure whose `f64` time rounds
/// after the next arrival's, though it is exactly before it, is still
/// scheduled. [`striker_bar_and_wall`] with `a = 1/10`, `b = 10000.1` and
/// `g = 1/5 - 10^-15`: the gap closes at `10000.1 + g = 10000.3 - 10^-15`,
/// exactly 10^-15 before the next arrival (f = 0, at 1/5 + 10000.1 =
/// 10000.3). The wall then stays closed to the horizon 10000.3 (the
/// arrival brings zero force: fixed, `o = -w = 0`), and the wall's first
/// reflection reaches the contact only at 20000.2.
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

    let scene = striker_bar_and_wall("0.1", "10000.1", "0.199999999999999");
    let expected = [
        (q("0"), "contact".to_string(), TransitionKind::Collision),
        (
            q("10000.299999999999999"),
            "wall".to_string(),
            TransitionKind::Collision,
        ),
    ];
    assert_eq!(transitions::<BigRational>(&scene, "10000.3"), expected);
    assert_eq!(transitions::<SmallRational>(&scene, "10000.3"), expected);
}

/// A gap that closes only after decisions deferred its exact value
/// (P-019-lazy-gap). A free bar of length 1 (c = 1) whose left half moves
/// at 1 and right half rests, its right end `7/4` from a wall. By hand
/// (P-015, P-001): the breakpoint sends f = 1/2 right and phi = 0 left;
/// the free ends reflect (`o = w`), so the wave reaching the right end is
/// 0 on (0, 1/2), 1/2 on (1/2, 3/2), 0 on (3/2, 5/2), 1/2 from 5/2 on, and
/// the end moves at twice it: 0, 1, 0, 1. The gap is 7/4 to 1/2, closes at
/// rate 1 to 3/4 at 3/2, stays there to 5/2 and closes at 13/4.
///
/// The wall decides at 1/2 (closing, but its closing time 9/4 is surely
/// after the next arrival at 3/2: deferred), at 3/2 (steady: deferred) and
/// at 5/2, where the closing time 13/4 comes before the next arrival at
/// 7/2: the exact gap is summed from the two deferred rate changes.
#[test]
fn a_gap_deferred_over_rate_changes_closes_at_its_exact_time() {
    // The example's half-moving bar (`examples/scenes/half-moving-bar.toml`,
    // its wall 1/4 away) with the wall moved to 7/4.
    let example = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/scenes/half-moving-bar.toml"
    ))
    .unwrap();
    assert!(example.contains("gap = \"1/4\""));
    let text = example.replace("gap = \"1/4\"", "gap = \"7/4\"");
    let scene = Scene::from_toml_str(&text, "deferred").unwrap();
    let expected = [(q("13/4"), "wall".to_string(), TransitionKind::Collision)];
    assert_eq!(transitions::<BigRational>(&scene, "13/4"), expected);
    assert_eq!(transitions::<SmallRational>(&scene, "13/4"), expected);
    // The f64 backend keeps the eager update and agrees.
    assert_eq!(transitions::<f64>(&scene, "13/4"), expected);
}
