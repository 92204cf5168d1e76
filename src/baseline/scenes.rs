//! The fixed benchmark scenes, built in code (all with `E = c = 1`, so times
//! are in units of `l/a` and velocities of `V0`).

use num_bigint::BigInt;
use num_rational::BigRational;

use crate::network::{Network, NetworkBuilder, NodeKind, Segment, Side};

/// A benchmark scene: a network, its name and its horizon.
#[derive(Debug, Clone)]
pub struct BenchScene {
    pub name: String,
    pub network: Network,
    pub until: BigRational,
    /// A scene built to make inexact methods get the outcome wrong.
    pub hard: bool,
}

fn q(n: i64, d: i64) -> BigRational {
    BigRational::new(BigInt::from(n), BigInt::from(d))
}

fn contact(gap: BigRational) -> NodeKind {
    NodeKind::Contact { gap }
}

fn barrier(gap: BigRational) -> NodeKind {
    NodeKind::Barrier { gap }
}

fn scene(name: &str, b: NetworkBuilder, until: BigRational, hard: bool) -> BenchScene {
    BenchScene {
        name: name.to_string(),
        network: b.build().expect("benchmark scenes are valid"),
        until,
        hard,
    }
}

/// A scene file of the seed (embedded, so that the benchmark scenes are
/// exactly the published ones), with its horizon replaced.
fn seed_file(text: &str, label: &str, until: BigRational) -> BenchScene {
    let scene = crate::scene::Scene::from_toml_str(text, label).expect("the seed scenes are valid");
    BenchScene {
        name: format!("{label} (until {until})"),
        network: scene.network,
        until,
        hard: false,
    }
}

/// The seed's Example 1 (`examples/scenes/seed-example-1.toml`): a rod of
/// length 1/5 and area 9 at `V0 = 1` strikes a stepped rod (areas 3, 1,
/// lengths 2/5) resting on a barrier.
pub fn seed_example_1(until: BigRational) -> BenchScene {
    seed_file(crate::scene::SEED_EXAMPLE_1, "seed-example-1", until)
}

/// The seed's Example 2 (`examples/scenes/seed-example-2.toml`): the
/// striker of Example 1 on a stepped rod of lengths 3/5 and 1/5 (areas 3
/// and 1) resting on a barrier. Its event times have denominators 35, 65,
/// 2065 and more (off every grid), and its last contact lasts 92/90545.
pub fn seed_example_2(until: BigRational) -> BenchScene {
    seed_file(
        include_str!("../../examples/scenes/seed-example-2.toml"),
        "seed-example-2",
        until,
    )
}

/// Growing denominators: a striker of length 1/3 (area 2, `V0 = 1`)
/// across a gap of 1/7 to a rod of lengths 1/5 + 2/7 (areas 3, 5) whose far
/// end is 1/11 from a barrier. Travel times share no grid (a grid step that
/// divides 1/3, 1/5 and 2/7 is 1/105 of the shortest), impedance ratios are
/// 2:3:5, and every gap closure lands at a new rational instant, so
/// numerators and denominators grow with time.
pub fn growing_denominators(until: BigRational) -> BenchScene {
    let mut b = NetworkBuilder::new();
    b.segment(Segment::new("striker", q(1, 3), q(2, 1)).with_velocity(q(1, 1)));
    b.segment(Segment::new("rod_a", q(1, 5), q(3, 1)));
    b.segment(Segment::new("rod_b", q(2, 7), q(5, 1)));
    b.node("tail", NodeKind::Free, &[("striker", Side::Left)]);
    b.node(
        "contact",
        contact(q(1, 7)),
        &[("striker", Side::Right), ("rod_a", Side::Left)],
    );
    b.node(
        "step",
        NodeKind::Weld,
        &[("rod_a", Side::Right), ("rod_b", Side::Left)],
    );
    b.node("barrier", barrier(q(1, 11)), &[("rod_b", Side::Right)]);
    scene(
        &format!("growing denominators (until {until})"),
        b,
        until,
        false,
    )
}

/// A horn of `n` welded segments of length `1/n`, areas `2n, 2n - 1, …,
/// n + 1`, struck at its wide end by a rod of length 1/5 and area `2n` at
/// `V0 = 1`, its narrow end on a barrier. Impedance steps of odd ratio: the
/// denominators of the amplitudes grow with every scattering.
pub fn stepped_horn(n: usize, until: BigRational) -> BenchScene {
    let n = n as i64;
    let mut b = NetworkBuilder::new();
    b.segment(Segment::new("striker", q(1, 5), q(2 * n, 1)).with_velocity(q(1, 1)));
    let names: Vec<String> = (0..n).map(|k| format!("horn{k}")).collect();
    for (k, name) in names.iter().enumerate() {
        b.segment(Segment::new(name.clone(), q(1, n), q(2 * n - k as i64, 1)));
    }
    b.node("tail", NodeKind::Free, &[("striker", Side::Left)]);
    b.node(
        "contact",
        contact(q(0, 1)),
        &[("striker", Side::Right), (&names[0], Side::Left)],
    );
    for k in 1..names.len() {
        b.node(
            &format!("step{k}"),
            NodeKind::Weld,
            &[(&names[k - 1], Side::Right), (&names[k], Side::Left)],
        );
    }
    b.node(
        "barrier",
        barrier(q(0, 1)),
        &[(names.last().unwrap(), Side::Right)],
    );
    scene(&format!("stepped horn of {n}"), b, until, false)
}

/// Newton's cradle: `k` equal rods of length 1/5 touching (zero gaps), the
/// first at `V0 = 1`. Numbers stay small. It is also a case of zero-force
/// ties: each rod comes to rest with its contact force exactly zero, and
/// the contact stays closed (P-000, Switching rules); only the last one opens.
pub fn newtons_cradle(k: usize, until: BigRational) -> BenchScene {
    let mut b = NetworkBuilder::new();
    let names: Vec<String> = (1..=k).map(|i| format!("ball{i}")).collect();
    for (i, name) in names.iter().enumerate() {
        let s = Segment::new(name.clone(), q(1, 5), q(1, 1));
        b.segment(if i == 0 { s.with_velocity(q(1, 1)) } else { s });
    }
    b.node("left", NodeKind::Free, &[(&names[0], Side::Left)]);
    for i in 1..k {
        b.node(
            &format!("c{i}"),
            contact(q(0, 1)),
            &[(&names[i - 1], Side::Right), (&names[i], Side::Left)],
        );
    }
    b.node(
        "right",
        NodeKind::Free,
        &[(names.last().unwrap(), Side::Right)],
    );
    scene(&format!("newton's cradle of {k}"), b, until, false)
}

/// Hard case, simultaneous arrivals: a rod of length 7/10 struck at the
/// same instant from both sides, at `±1`, by a rod of length 3/10 on the
/// right and by two welded pieces of lengths 1/10 + 1/5 on the left (areas
/// 2). Every front meets its mirror image at the same exact instant, but
/// the left side's times are sums of other floats than the right side's.
pub fn simultaneous_arrivals() -> BenchScene {
    let mut b = NetworkBuilder::new();
    b.segment(Segment::new("left_a", q(1, 10), q(2, 1)).with_velocity(q(1, 1)));
    b.segment(Segment::new("left_b", q(1, 5), q(2, 1)).with_velocity(q(1, 1)));
    b.segment(Segment::new("middle", q(7, 10), q(1, 1)));
    b.segment(Segment::new("right", q(3, 10), q(2, 1)).with_velocity(q(-1, 1)));
    b.node("left_tail", NodeKind::Free, &[("left_a", Side::Left)]);
    b.node(
        "left_weld",
        NodeKind::Weld,
        &[("left_a", Side::Right), ("left_b", Side::Left)],
    );
    b.node(
        "left_contact",
        contact(q(0, 1)),
        &[("left_b", Side::Right), ("middle", Side::Left)],
    );
    b.node(
        "right_contact",
        contact(q(0, 1)),
        &[("middle", Side::Right), ("right", Side::Left)],
    );
    b.node("right_tail", NodeKind::Free, &[("right", Side::Right)]);
    scene("hard: simultaneous arrivals", b, q(4, 1), true)
}

/// Hard case, grazing touch: a bar of length 7/10, at rest, compressed to
/// strain -3/10 and released; its right end swings out by exactly
/// `3/10 * 7/10 = 21/100`, which is the gap to a wall: it reaches the wall
/// at `t = 7/10` with speed exactly 0 — a touch, not a collision.
pub fn grazing_touch() -> BenchScene {
    let mut b = NetworkBuilder::new();
    b.segment(Segment::new("bar", q(7, 10), q(1, 1)).with_strain(q(-3, 10)));
    b.node("free", NodeKind::Free, &[("bar", Side::Left)]);
    b.node("wall", barrier(q(21, 100)), &[("bar", Side::Right)]);
    scene("hard: grazing touch", b, q(3, 1), true)
}

/// Hard case, a micro-contact: as [`grazing_touch`], with the wall
/// `3/10 * 1/1000` closer, so that the end hits it at `t = 7/10 - 1/1000`
/// and leaves it at 7/10: a contact lasting 1/1000.
pub fn micro_contact() -> BenchScene {
    let mut b = NetworkBuilder::new();
    b.segment(Segment::new("bar", q(7, 10), q(1, 1)).with_strain(q(-3, 10)));
    b.node("free", NodeKind::Free, &[("bar", Side::Left)]);
    b.node(
        "wall",
        barrier(q(21, 100) - q(3, 10_000)),
        &[("bar", Side::Right)],
    );
    scene("hard: micro-contact 1/1000", b, q(3, 1), true)
}

/// Hard case, a micro-separation: a rod of length 1 at `V0 = 1` strikes a
/// rod of length 1 (same impedance) whose far end is `1/2000` from a wall.
/// The target reaches the wall at `t = 2001/2000`; the contact opens at
/// `t = 2` and the compression reflected from the wall closes it again at
/// `t = 2001/1000`: a separation lasting 1/1000.
pub fn micro_separation() -> BenchScene {
    micro_separation_of(q(1, 2000))
}

fn micro_separation_of(wall_gap: BigRational) -> BenchScene {
    let mut b = NetworkBuilder::new();
    b.segment(Segment::new("striker", q(1, 1), q(1, 1)).with_velocity(q(1, 1)));
    b.segment(Segment::new("target", q(1, 1), q(1, 1)));
    b.node("tail", NodeKind::Free, &[("striker", Side::Left)]);
    b.node(
        "contact",
        contact(q(0, 1)),
        &[("striker", Side::Right), ("target", Side::Left)],
    );
    b.node("wall", barrier(wall_gap), &[("target", Side::Right)]);
    scene("hard: micro-separation 1/1000", b, q(5, 1), true)
}

/// Hard case below the `f64` tolerance: [`micro_separation`] with a
/// separation of `1e-10` (wall gap `1e-10 / 2`).
pub fn nano_separation() -> BenchScene {
    let mut sc = micro_separation_of(q(1, 20_000_000_000));
    sc.name = "hard: micro-separation 1e-10".to_string();
    sc
}

/// Every scene of the report: the main ones, then the hard cases.
pub fn all() -> Vec<BenchScene> {
    vec![
        seed_example_1(q(6, 1)),
        seed_example_2(q(10, 1)),
        stepped_horn(50, q(2, 1)),
        newtons_cradle(5, q(3, 1)),
        seed_example_1(q(300, 1)),
        growing_denominators(q(10, 1)),
        simultaneous_arrivals(),
        grazing_touch(),
        micro_contact(),
        micro_separation(),
        nano_separation(),
    ]
}
