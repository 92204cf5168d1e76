//! Hand-derived exact tests of the ends and loads of P-014 to P-016:
//! dashpot and absorbing ends, prescribed force and velocity histories,
//! piecewise-constant initial states. Every expected value is derived by
//! hand in the comment above it (E = c = 1, so Z = A and rho A = A).

use exactwave::engine::SolveOptions;
use exactwave::number::parse_exact;
use exactwave::results::Solution;
use exactwave::scene::Scene;
use num_rational::BigRational;

fn q(s: &str) -> BigRational {
    parse_exact(s).unwrap()
}

fn solve(text: &str, until: &str) -> (Scene, Solution<BigRational>) {
    let scene = Scene::from_toml_str(text, "test").unwrap();
    let sol = scene
        .solve::<BigRational>(&SolveOptions::until(q(until)))
        .unwrap();
    (scene, sol)
}

/// `(time, value)` of every front a line emitted, as text.
fn fronts(sol: &Solution<BigRational>, scene: &Scene, line: &str) -> Vec<(String, String)> {
    let (name, wave) = line.split_once('.').unwrap();
    let id = scene.network.find_segment(name).unwrap();
    let h = if wave == "f" {
        sol.f_line(id)
    } else {
        sol.phi_line(id)
    };
    h.emissions
        .iter()
        .map(|(t, v)| (t.to_string(), v.to_string()))
        .collect()
}

fn pairs(v: &[(&str, &str)]) -> Vec<(String, String)> {
    v.iter()
        .map(|(a, b)| (a.to_string(), b.to_string()))
        .collect()
}

/// The energy balance and the momentum account of P-014 and P-016, exactly.
fn assert_balances(sol: &Solution<BigRational>) {
    let a = sol.account();
    assert_eq!(
        a.at_until.energy,
        &a.initial.energy + &a.work - &a.dissipated,
        "energy: initial + work - dissipated = final"
    );
    assert_eq!(
        a.at_until.momentum,
        &a.initial.momentum + &a.external_impulse,
        "momentum"
    );
}

const DAMPED_BAR: &str = r#"
[[segment]]
name = "bar"
length = "1"
area = "1"
velocity = "1"
strain = "-1"
[[node]]
name = "left"
kind = "absorbing"
ends = ["bar.left"]
[[node]]
name = "right"
kind = "dashpot"
damping = "3"
ends = ["bar.right"]
"#;

/// A bar carrying the right-going wave f = 1 (v = 1, eps = -1: f = (v -
/// eps)/2 = 1, phi = 0), Z = 1, into a dashpot C = 3 at its right end and
/// an absorbing left end. By hand: the dashpot reflects (Z - C)/(Z + C) =
/// -1/2 at t = 0; the absorbing end emits f = 0 at t = 0 (its incoming
/// phi = 0 is absorbed, nothing leaves). At t = 1 the f = 0 front reaches
/// the dashpot, which then emits 0.
#[test]
fn dashpot_end_reflects_z_minus_c_over_z_plus_c() {
    let (scene, sol) = solve(DAMPED_BAR, "2");
    assert_eq!(
        fronts(&sol, &scene, "bar.phi"),
        pairs(&[("0", "-1/2"), ("1", "0")])
    );
    assert_eq!(fronts(&sol, &scene, "bar.f"), pairs(&[("0", "0")]));
}

/// The same bar's account. Over [0, 1) the dashpot end moves at v = 1 -
/// 1/2 = 1/2 and dissipates C v^2 = 3/4 per unit time; over [1, 2) the
/// absorbing end meets phi = -1/2 and moves at v = -1/2, dissipating Z v^2
/// = 1/4. At t = 1/2: dissipated 3/8; in the rod, f = 1 on half the bar
/// and phi = -1/2 on the other half: energy 1/2 + 1/8 = 5/8 = 1 - 3/8;
/// momentum 1/2 - 1/4 = 1/4 = 1 + (-C v) (1/2) = 1 - 3/4. At t = 2 all
/// the initial energy 1 is dissipated and the rod is at rest.
#[test]
fn dashpot_and_absorbing_ends_dissipate_c_v_squared() {
    let (_, sol) = solve(DAMPED_BAR, "1/2");
    let a = sol.account();
    assert_eq!(a.initial.energy, q("1"));
    assert_eq!(a.dissipated, q("3/8"));
    assert_eq!(a.work, q("0"));
    assert_eq!(a.at_until.energy, q("5/8"));
    assert_eq!(a.at_until.momentum, q("1/4"));
    assert_eq!(a.external_impulse, q("-3/4"));
    assert_balances(&sol);
    let (_, sol) = solve(DAMPED_BAR, "2");
    let a = sol.account();
    assert_eq!(a.dissipated, q("1"));
    assert_eq!(a.at_until.energy, q("0"));
    assert_eq!(a.at_until.momentum, q("0"));
    assert_balances(&sol);
}

/// A dashpot of C = 0 is a free end and one of C = Z an absorbing end:
/// f = 1 arriving comes back as 1 and as 0 (no front: the initial phi is
/// already 0).
#[test]
fn dashpot_limits_are_the_free_and_the_absorbing_end() {
    for (damping, expected) in [("0", vec![("0", "1")]), ("1", vec![])] {
        let text = DAMPED_BAR.replace("damping = \"3\"", &format!("damping = \"{damping}\""));
        let (scene, sol) = solve(&text, "1/2");
        assert_eq!(
            fronts(&sol, &scene, "bar.phi"),
            pairs(&expected),
            "C = {damping}"
        );
    }
}

const PULSED_BAR: &str = r#"
[[segment]]
name = "bar"
length = "1"
area = "2"
[[node]]
name = "load"
kind = "force"
history = [["0", "-1"], ["1/2", "0"]]
ends = ["bar.left"]
[[node]]
name = "far"
kind = "absorbing"
ends = ["bar.right"]
"#;

/// A compressive force N = -1 for 1/2 on the left end of a bar at rest, Z
/// = 2, absorbing far end. By hand: at a left end N = Z (w - o), so o = w -
/// N/Z = 1/2 during [0, 1/2), then 0: a pulse f = 1/2 of duration 1/2. The
/// far end absorbs it over [1, 3/2). Work: the force on the rod is -N = 1
/// and the end moves at v = 1/2, for 1/2: 1/4; the rod then holds rho A
/// ∫ f^2 = 2 (1/4)(1/2) = 1/4 and momentum 2 (1/2)(1/2) = 1/2 = the
/// impulse 1 · 1/2. At t = 2 the absorbing end took it all: dissipated
/// Z v^2 (1/2) = 2 (1/4)(1/2) = 1/4.
#[test]
fn force_history_emits_its_pulse_and_its_work() {
    let (scene, sol) = solve(PULSED_BAR, "1");
    assert_eq!(
        fronts(&sol, &scene, "bar.f"),
        pairs(&[("0", "1/2"), ("1/2", "0")])
    );
    let a = sol.account();
    assert_eq!(a.work, q("1/4"));
    assert_eq!(a.at_until.energy, q("1/4"));
    assert_eq!(a.at_until.momentum, q("1/2"));
    assert_eq!(a.dissipated, q("0"));
    assert_balances(&sol);
    let (_, sol) = solve(PULSED_BAR, "2");
    let a = sol.account();
    assert_eq!((a.work.clone(), a.dissipated.clone()), (q("1/4"), q("1/4")));
    assert_eq!(a.at_until.energy, q("0"));
    assert_balances(&sol);
}

const PUSHED_BAR: &str = r#"
[[segment]]
name = "bar"
length = "1"
area = "1"
[[node]]
name = "hammer"
kind = "velocity"
history = [["0", "1"], ["1", "0"]]
ends = ["bar.left"]
[[node]]
name = "tip"
kind = "free"
ends = ["bar.right"]
"#;

/// The left end of a bar at rest (Z = 1, free right end) moves at v = 1
/// over [0, 1), then stops. By hand: o = V - w = 1 from 0 and, w being 0
/// until the reflection returns at t = 2, o = 0 from 1; at t = 2 phi = 1
/// arrives and the held end emits 0 - 1 = -1. The free end reflects f = 1
/// as phi = 1 at t = 1, and f = 0 at t = 2. Work: force on the rod Z (o -
/// w) = 1 times v = 1 over [0, 1): 1, and nothing after (v = 0). At t = 2
/// the rod holds phi = 1 along its length: energy 1, momentum 1 = the
/// impulse of 1 over [0, 1).
#[test]
fn velocity_history_pushes_a_bar() {
    let (scene, sol) = solve(PUSHED_BAR, "2");
    assert_eq!(
        fronts(&sol, &scene, "bar.f"),
        pairs(&[("0", "1"), ("1", "0"), ("2", "-1")])
    );
    assert_eq!(
        fronts(&sol, &scene, "bar.phi"),
        pairs(&[("1", "1"), ("2", "0")])
    );
    let a = sol.account();
    assert_eq!(a.work, q("1"));
    assert_eq!(a.at_until.energy, q("1"));
    assert_eq!(a.at_until.momentum, q("1"));
    assert_balances(&sol);
}

const HALF_MOVING: &str = r#"
[[segment]]
name = "bar"
length = "1"
area = "1"
[[segment.initial]]
from = "0"
to = "1/2"
velocity = "1"
[[segment.initial]]
from = "1/2"
to = "1"
[[node]]
name = "left"
kind = "free"
ends = ["bar.left"]
[[node]]
name = "right"
kind = "free"
ends = ["bar.right"]
"#;

/// A bar whose left half moves at 1 (f = phi = 1/2 there) and whose right
/// half rests. By hand (P-015): at the breakpoint the right-going wave
/// takes the left piece's f = 1/2 and the left-going one the right piece's
/// phi = 0: fronts f 0 -> 1/2 into the right half and phi 1/2 -> 0 into the
/// left half, at t = 0. The free ends emit nothing at 0 (o = w already).
/// Energy: 1/2 (1/2)(1)^2 = 1/4, conserved; momentum 1/2.
#[test]
fn a_half_moving_bar_emits_its_two_fronts_at_the_breakpoint() {
    let (scene, sol) = solve(HALF_MOVING, "1/4");
    assert_eq!(fronts(&sol, &scene, "bar[2].f"), pairs(&[("0", "1/2")]));
    assert_eq!(fronts(&sol, &scene, "bar[1].phi"), pairs(&[("0", "0")]));
    assert_eq!(fronts(&sol, &scene, "bar[1].f"), pairs(&[]));
    assert_eq!(fronts(&sol, &scene, "bar[2].phi"), pairs(&[]));
    let a = sol.account();
    assert_eq!(a.initial.energy, q("1/4"));
    assert_eq!(a.at_until.energy, q("1/4"));
    assert_eq!(a.initial.momentum, q("1/2"));
    assert_balances(&sol);
}

fn example(file: &str) -> (Scene, Solution<BigRational>) {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("examples/scenes")
        .join(file);
    let scene = Scene::from_file(&path).unwrap();
    let until = scene.until.clone().unwrap();
    let sol = scene
        .solve::<BigRational>(&SolveOptions::until(until))
        .unwrap();
    (scene, sol)
}

/// The Hopkinson bar example: the force pulse N = -1 for 1/10 at the
/// incident bar's left end (Z = 40) enters as f = 0 - N/Z = 1/40, then 0
/// (P-016); it reaches the specimen at tau = 1/5, where the front face
/// closes. Work: the end moves at v = w + o = 1/40 while the force on the
/// rod is -N = 1, for 1/10: 1/400; after 1/10 the force is 0, so that is
/// all the work up to `until`.
#[test]
fn hopkinson_bar_example_sends_its_pulse_and_balances() {
    let (scene, sol) = example("hopkinson-bar.toml");
    let f = fronts(&sol, &scene, "incident.f");
    assert_eq!(f[..2], pairs(&[("0", "1/40"), ("1/10", "0")])[..]);
    let front = scene.network.find_node("front-face").unwrap();
    let first = sol.transitions_of(front).next().unwrap();
    assert_eq!(first.time, q("1/5"));
    let a = sol.account();
    assert_eq!(a.work, q("1/400"));
    assert!(
        a.dissipated > q("0"),
        "the far end absorbs what came through"
    );
    assert_balances(&sol);
}

/// The pile example: the head is driven at 2 for 1/2 and then held (Z =
/// 4): f = 2 from 0, f = 0 - w = 0 from 1/2 (P-016). The toe (C = 2)
/// meets f = 2 at tau = 5/2 and reflects (4 - 2)/(4 + 2) · 2 = 2/3
/// (P-014), then 0 at 3. Work of the blow: force on the rod Z (o - w) = 8
/// times v = 2 for 1/2: 8.
#[test]
fn pile_example_drives_the_toe_and_balances() {
    let (scene, sol) = example("pile-hammer-blow.toml");
    let f = fronts(&sol, &scene, "pile.f");
    assert_eq!(f[..2], pairs(&[("0", "2"), ("1/2", "0")])[..]);
    let phi = fronts(&sol, &scene, "pile.phi");
    assert_eq!(phi[..2], pairs(&[("5/2", "2/3"), ("3", "0")])[..]);
    let (_, early) = solve(
        &std::fs::read_to_string(
            std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
                .join("examples/scenes/pile-hammer-blow.toml"),
        )
        .unwrap(),
        "2",
    );
    assert_eq!(early.account().work, q("8"));
    assert_balances(&sol);
}

/// The half-moving bar example: the breakpoint's fronts at t = 0 (P-015),
/// then the bar reaches the wall 1/4 away: its right end rests until the
/// front f = 1/2 arrives at 1/2 and moves at 2 · 1/2 = 1, closing the gap
/// at 1/2 + 1/4 = 3/4.
#[test]
fn half_moving_bar_example_hits_the_wall_at_three_quarters() {
    let (scene, sol) = example("half-moving-bar.toml");
    assert_eq!(
        fronts(&sol, &scene, "bar[2].f")[0],
        ("0".into(), "1/2".into())
    );
    let wall = scene.network.find_node("wall").unwrap();
    assert_eq!(sol.transitions_of(wall).next().unwrap().time, q("3/4"));
    assert_balances(&sol);
}

/// Without a horizon, a scene with a load cannot be certified (P-011
/// needs free bodies): the run stops after its first horizon, twice the
/// sum of the travel times (2 · 1 = 2 for the damped bar), instead of
/// doubling it until the budget runs out.
#[test]
fn a_run_without_horizon_with_a_load_stops_at_once_not_proven() {
    let scene = Scene::from_toml_str(DAMPED_BAR, "test").unwrap();
    let run = exactwave::engine::solve_to_the_end::<BigRational>(
        &scene.network,
        "test",
        None,
        1_000_000,
        &(),
    );
    assert_eq!(run.outcome, exactwave::engine::EndOutcome::NotProven);
    assert_eq!(run.solution.until, q("2"));
    assert!(run.stopped.unwrap().contains("give a horizon"));
}

/// The JSON report carries the balance's terms: the damped bar at t = 1/2
/// (see `dashpot_and_absorbing_ends_dissipate_c_v_squared`).
#[test]
fn json_report_has_work_and_dissipated() {
    let (_, sol) = solve(DAMPED_BAR, "1/2");
    let report = exactwave::render::Report::new(&sol, &[]);
    let json: serde_json::Value =
        serde_json::from_str(&exactwave::render::render_json(&report)).unwrap();
    let energy = &json["energy"];
    assert_eq!(energy["initial"], "1");
    assert_eq!(energy["final"], "5/8");
    assert_eq!(energy["work"], "0");
    assert_eq!(energy["dissipated"], "3/8");
    assert_eq!(json["momentum"]["external_impulse"], "-3/4");
}
