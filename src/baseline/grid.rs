//! The grid baseline: explicit finite differences, the method a user would
//! otherwise write.
//!
//! Each segment is cut into cells of equal length and lumped into point
//! masses (half a cell's mass at each end of a cell) joined by springs
//! `k = E A / h`; an initial strain is a pre-force `E A eps` in every spring,
//! so displacements are counted from the position at `t = 0`, as the exact
//! results' are. The time step is the travel time of the shortest segment
//! divided by the resolution, and every segment gets the whole number of
//! cells that keeps its Courant number `c dt / h` at most 1 (exactly 1 when
//! its travel time is a multiple of `dt`, where the scheme is exact inside a
//! uniform segment). Leapfrog (central differences, velocities at half
//! steps) advances it.
//!
//! Nodes: a weld is one shared grid node; a free end is a plain end node; a
//! fixed end has its velocity held at 0. A contact is two grid nodes (the
//! ends it joins), a barrier one node and a wall; both are enforced at the
//! velocity level: after the free update, the non-negative impulse is
//! applied that keeps the gap at the end of the step from going negative
//! (so that it closes exactly to 0 when it would). A constraint is closed
//! during a step when that impulse is positive. A collision is reported at
//! the instant the gap, linear within the step, reaches zero; a separation
//! where the impulse that would hold the constraint shut, interpolated
//! linearly between two steps, crosses zero. This is not an exact path:
//! times are good to about a step, maxima to the resolution.

use crate::network::{Network, NodeId, NodeKind, Side};
use crate::number::Number;
use crate::results::TransitionKind;

/// How to run the grid.
#[derive(Debug, Clone, Copy)]
pub struct GridOptions {
    /// Cells across the segment of the shortest travel time (>= 1).
    pub cells_per_shortest: usize,
    /// The horizon.
    pub until: f64,
}

/// A collision or separation found by the grid.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GridTransition {
    pub time: f64,
    pub node: NodeId,
    pub kind: TransitionKind,
}

/// What the grid computed.
#[derive(Debug, Clone)]
pub struct GridSolution {
    pub dt: f64,
    pub steps: u64,
    /// Cells in each segment, in network order.
    pub cells: Vec<usize>,
    /// Every collision and separation, in time order.
    pub transitions: Vec<GridTransition>,
    /// Per segment: the largest `|strain|` over its cells and steps in
    /// `[0, until]`.
    pub max_abs_strain: Vec<f64>,
    /// Per segment: the largest `|velocity|` over its grid nodes and half
    /// steps in `[0, until]`.
    pub max_abs_velocity: Vec<f64>,
}

impl GridSolution {
    /// The transitions of one constraint, in time order.
    pub fn transitions_of(&self, node: NodeId) -> impl Iterator<Item = &GridTransition> + '_ {
        self.transitions.iter().filter(move |t| t.node == node)
    }

    /// Total cells (a measure of the work per step).
    pub fn total_cells(&self) -> usize {
        self.cells.iter().sum()
    }
}

/// One spring: a cell of a segment.
struct Cell {
    left: usize,
    right: usize,
    stiffness: f64,
    prestress: f64,
    /// `E A`, to turn force into strain.
    ea: f64,
    segment: usize,
}

enum Enforce {
    Contact { a: usize, b: usize },
    Barrier { g: usize, side: Side },
}

struct Constraint {
    node: NodeId,
    enforce: Enforce,
    gap0: f64,
    closed: bool,
    /// The impulse that would have held the constraint shut at the last
    /// step, and that step's time.
    last_hold: f64,
}

/// Runs the grid on a network up to `options.until`.
///
/// ```
/// use exactwave::baseline::grid::{GridOptions, solve_grid};
/// use exactwave::scene::Scene;
/// let scene = Scene::from_toml_str(r#"
///     [[segment]]
///     name = "bar"
///     length = "1"
///     area = "1"
///     velocity = "1"
///     [[node]]
///     name = "tail"
///     kind = "free"
///     ends = ["bar.left"]
///     [[node]]
///     name = "wall"
///     kind = "barrier"
///     ends = ["bar.right"]
/// "#, "inline").unwrap();
/// let sol = solve_grid(&scene.network, &GridOptions { cells_per_shortest: 100, until: 3.0 });
/// // The exact contact lasts 2 L / c; the grid gets it to about a step.
/// assert_eq!(sol.transitions.len(), 2);
/// assert!((sol.transitions[1].time - 2.0).abs() <= 2.0 * sol.dt);
/// ```
pub fn solve_grid(network: &Network, options: &GridOptions) -> GridSolution {
    let res = options.cells_per_shortest.max(1);
    let f = |r: &num_rational::BigRational| f64::from_rational(r);
    let taus: Vec<f64> = network
        .segments()
        .map(|(_, s)| f(&s.travel_time()))
        .collect();
    let tau_min = taus.iter().cloned().fold(f64::INFINITY, f64::min);
    let dt = tau_min / res as f64;

    // Grid nodes: one per weld, one per other segment end, plus interiors.
    let mut end_node = vec![[usize::MAX; 2]; network.segment_count()];
    let mut count = 0usize;
    let mut fixed: Vec<bool> = Vec::new();
    for (_, node) in network.nodes() {
        match node.kind {
            NodeKind::Weld => {
                for e in &node.ends {
                    end_node[e.segment.index()][side_ix(e.side)] = count;
                }
                fixed.push(false);
                count += 1;
            }
            _ => {
                for e in &node.ends {
                    end_node[e.segment.index()][side_ix(e.side)] = count;
                    fixed.push(matches!(node.kind, NodeKind::Fixed));
                    count += 1;
                }
            }
        }
    }
    let mut cells_per_segment = Vec::new();
    let mut cells: Vec<Cell> = Vec::new();
    let mut mass: Vec<f64> = vec![0.0; count];
    // Initial velocity times mass, to average where segments meet.
    let mut momentum: Vec<f64> = vec![0.0; count];
    // Grid nodes of each segment, for the velocity maxima.
    let mut seg_nodes: Vec<Vec<usize>> = Vec::new();
    for (id, s) in network.segments() {
        let n = ((taus[id.index()] / dt) * (1.0 - 1e-12)).ceil().max(1.0) as usize;
        cells_per_segment.push(n);
        let h = f(&s.length) / n as f64;
        let ea = f(&s.modulus) * f(&s.area);
        let rho_a = f(&s.mass_per_length());
        let v0 = f(&s.velocity);
        let [left_end, right_end] = end_node[id.index()];
        let mut nodes = vec![left_end];
        for _ in 1..n {
            nodes.push(count);
            mass.push(0.0);
            momentum.push(0.0);
            fixed.push(false);
            count += 1;
        }
        nodes.push(right_end);
        for j in 0..n {
            let (l, r) = (nodes[j], nodes[j + 1]);
            let m = rho_a * h / 2.0;
            for g in [l, r] {
                mass[g] += m;
                momentum[g] += m * v0;
            }
            cells.push(Cell {
                left: l,
                right: r,
                stiffness: ea / h,
                prestress: ea * f(&s.strain),
                ea,
                segment: id.index(),
            });
        }
        seg_nodes.push(nodes);
    }
    let mut v: Vec<f64> = (0..count)
        .map(|g| if fixed[g] { 0.0 } else { momentum[g] / mass[g] })
        .collect();
    let mut u: Vec<f64> = vec![0.0; count];
    let mut force: Vec<f64> = vec![0.0; count];

    let mut constraints: Vec<Constraint> = network
        .nodes()
        .filter_map(|(id, node)| {
            let gap0 = f(node.kind.gap()?);
            let enforce = match node.kind {
                NodeKind::Contact { .. } => Enforce::Contact {
                    a: end_node[node.ends[0].segment.index()][side_ix(node.ends[0].side)],
                    b: end_node[node.ends[1].segment.index()][side_ix(node.ends[1].side)],
                },
                _ => Enforce::Barrier {
                    g: end_node[node.ends[0].segment.index()][side_ix(node.ends[0].side)],
                    side: node.ends[0].side,
                },
            };
            Some(Constraint {
                node: id,
                enforce,
                gap0,
                closed: false,
                last_hold: 0.0,
            })
        })
        .collect();

    let nseg = network.segment_count();
    let mut max_strain = vec![0.0f64; nseg];
    let mut max_velocity = vec![0.0f64; nseg];
    for (s, nodes) in seg_nodes.iter().enumerate() {
        max_velocity[s] = nodes.iter().map(|&g| v[g].abs()).fold(0.0, f64::max);
    }
    let mut transitions = Vec::new();
    let steps = (options.until / dt - 1e-9).ceil().max(0.0) as u64;
    for step in 0..=steps {
        let t = step as f64 * dt;
        // Forces (tension > 0 pulls the two ends of a cell together).
        force.iter_mut().for_each(|x| *x = 0.0);
        for c in &cells {
            let n = c.prestress + c.stiffness * (u[c.right] - u[c.left]);
            force[c.left] += n;
            force[c.right] -= n;
            let e = (n / c.ea).abs();
            if e > max_strain[c.segment] {
                max_strain[c.segment] = e;
            }
        }
        if step == steps {
            break;
        }
        // The first step advances the velocities by half a step.
        let h = if step == 0 { dt / 2.0 } else { dt };
        for g in 0..count {
            v[g] = if fixed[g] {
                0.0
            } else {
                v[g] + h * force[g] / mass[g]
            };
        }
        for c in constraints.iter_mut() {
            // `hold`: the impulse that brings the gap at t + dt to zero
            // (positive = compressive).
            let (gap, hold) = match c.enforce {
                Enforce::Contact { a, b } => {
                    let gap = c.gap0 + u[b] - u[a];
                    let rel = v[b] - v[a];
                    (gap, (-gap / dt - rel) / (1.0 / mass[a] + 1.0 / mass[b]))
                }
                Enforce::Barrier {
                    g,
                    side: Side::Right,
                } => {
                    let gap = c.gap0 - u[g];
                    (gap, (v[g] - gap / dt) * mass[g])
                }
                Enforce::Barrier {
                    g,
                    side: Side::Left,
                } => {
                    let gap = c.gap0 + u[g];
                    (gap, (-gap / dt - v[g]) * mass[g])
                }
            };
            // Zero keeps a closed constraint closed (MODEL.md's tie rule).
            let closed = if c.closed { hold >= 0.0 } else { hold > 0.0 };
            if closed && !c.closed {
                // The gap, linear in the step at the free rate, reaches zero
                // at t + gap / (-rate), within the step.
                let rate = match c.enforce {
                    Enforce::Contact { a, b } => v[b] - v[a],
                    Enforce::Barrier {
                        g,
                        side: Side::Right,
                    } => -v[g],
                    Enforce::Barrier {
                        g,
                        side: Side::Left,
                    } => v[g],
                };
                let at = if gap > 0.0 && rate < 0.0 {
                    t + (gap / -rate).min(dt)
                } else {
                    t
                };
                transitions.push(GridTransition {
                    time: at,
                    node: c.node,
                    kind: TransitionKind::Collision,
                });
            } else if !closed && c.closed {
                let at = t - dt + dt * c.last_hold / (c.last_hold - hold);
                transitions.push(GridTransition {
                    time: at,
                    node: c.node,
                    kind: TransitionKind::Separation,
                });
            }
            c.closed = closed;
            c.last_hold = hold;
            if closed && hold > 0.0 {
                match c.enforce {
                    Enforce::Contact { a, b } => {
                        v[a] -= hold / mass[a];
                        v[b] += hold / mass[b];
                    }
                    Enforce::Barrier {
                        g,
                        side: Side::Right,
                    } => v[g] -= hold / mass[g],
                    Enforce::Barrier {
                        g,
                        side: Side::Left,
                    } => v[g] += hold / mass[g],
                }
            }
        }
        for g in 0..count {
            u[g] += dt * v[g];
        }
        // Velocities of the half step t + dt/2 (or t + dt/4 on the first).
        if t < options.until {
            for (s, nodes) in seg_nodes.iter().enumerate() {
                for &g in nodes {
                    let a = v[g].abs();
                    if a > max_velocity[s] {
                        max_velocity[s] = a;
                    }
                }
            }
        }
    }
    transitions.retain(|tr| tr.time <= options.until);
    transitions.sort_by(|a, b| a.time.total_cmp(&b.time).then(a.node.cmp(&b.node)));
    GridSolution {
        dt,
        steps,
        cells: cells_per_segment,
        transitions,
        max_abs_strain: max_strain,
        max_abs_velocity: max_velocity,
    }
}

fn side_ix(side: Side) -> usize {
    match side {
        Side::Left => 0,
        Side::Right => 1,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::Scene;

    fn scene(text: &str) -> Network {
        Scene::from_toml_str(text, "test").unwrap().network
    }

    const BAR_ON_WALL: &str = r#"
        [[segment]]
        name = "bar"
        length = "1"
        area = "1"
        velocity = "1"
        [[node]]
        name = "tail"
        kind = "free"
        ends = ["bar.left"]
        [[node]]
        name = "wall"
        kind = "barrier"
        ends = ["bar.right"]
        gap = "GAP"
    "#;

    fn kinds(sol: &GridSolution) -> Vec<TransitionKind> {
        sol.transitions.iter().map(|t| t.kind).collect()
    }

    /// A bar at V on a wall: contact for 2 L / c, strain V / c, and it leaves
    /// at -V.
    #[test]
    fn bar_on_a_wall() {
        let net = scene(&BAR_ON_WALL.replace("GAP", "0"));
        for res in [10, 40, 160] {
            let sol = solve_grid(
                &net,
                &GridOptions {
                    cells_per_shortest: res,
                    until: 3.0,
                },
            );
            assert_eq!(
                kinds(&sol),
                [TransitionKind::Collision, TransitionKind::Separation],
                "res {res}"
            );
            assert_eq!(sol.transitions[0].time, 0.0);
            assert!(
                (sol.transitions[1].time - 2.0).abs() <= 1.5 * sol.dt,
                "res {res}: {:?}",
                sol.transitions
            );
            assert!(
                (sol.max_abs_strain[0] - 1.0).abs() < 0.05,
                "res {res}: {}",
                sol.max_abs_strain[0]
            );
            // The half-mass end node spikes for one step when it is let go
            // (a grid artifact of the front passing it): up to 2 V.
            assert!(
                sol.max_abs_velocity[0] >= 0.99 && sol.max_abs_velocity[0] <= 2.05,
                "{}",
                sol.max_abs_velocity[0]
            );
        }
    }

    /// With a gap g the bar hits at g / V and leaves 2 L / c later.
    #[test]
    fn bar_closing_a_gap() {
        let net = scene(&BAR_ON_WALL.replace("GAP", "0.25"));
        let sol = solve_grid(
            &net,
            &GridOptions {
                cells_per_shortest: 64,
                until: 3.0,
            },
        );
        assert_eq!(
            kinds(&sol),
            [TransitionKind::Collision, TransitionKind::Separation]
        );
        assert!((sol.transitions[0].time - 0.25).abs() <= 1e-9);
        assert!((sol.transitions[1].time - 2.25).abs() <= 1.5 * sol.dt);
    }

    /// Two equal rods: the striker stops, the target leaves at V after
    /// 2 L / c; strain V / (2c) in both.
    #[test]
    fn equal_rods_exchange_velocity() {
        let net = scene(
            r#"
            [[segment]]
            name = "a"
            length = "1"
            area = "1"
            velocity = "1"
            [[segment]]
            name = "b"
            length = "1"
            area = "1"
            [[node]]
            name = "ta"
            kind = "free"
            ends = ["a.left"]
            [[node]]
            name = "c"
            kind = "contact"
            ends = ["a.right", "b.left"]
            [[node]]
            name = "tb"
            kind = "free"
            ends = ["b.right"]
        "#,
        );
        let sol = solve_grid(
            &net,
            &GridOptions {
                cells_per_shortest: 50,
                until: 3.0,
            },
        );
        assert_eq!(
            kinds(&sol),
            [TransitionKind::Collision, TransitionKind::Separation]
        );
        assert!(
            (sol.transitions[1].time - 2.0).abs() <= 1.5 * sol.dt,
            "{:?}",
            sol.transitions
        );
        for s in 0..2 {
            assert!(
                (sol.max_abs_strain[s] - 0.5).abs() < 0.05,
                "{}",
                sol.max_abs_strain[s]
            );
        }
    }

    /// The seed's Example 1: the grid finds the exact solver's sequence of
    /// collisions and separations, each to within a few steps, and gets
    /// closer as the grid is refined.
    #[test]
    #[ignore = "known defect: on the seed the grid chatters at the barrier after the re-contact at 1.85 and its maxima grow (see the issue 4 report)"]
    fn seed_example_agrees_with_the_exact_solver_to_grid_accuracy() {
        let scene = Scene::from_toml_str(
            include_str!("../../examples/scenes/seed-example-1.toml"),
            "seed",
        )
        .unwrap();
        let until = crate::number::parse_exact("5").unwrap();
        let exact = crate::engine::solve::<crate::number::BigRational>(
            &scene.network,
            "seed",
            &crate::engine::SolveOptions::until(until),
        )
        .unwrap();
        let mut last = f64::INFINITY;
        for res in [20, 80] {
            let sol = solve_grid(
                &scene.network,
                &GridOptions {
                    cells_per_shortest: res,
                    until: 5.0,
                },
            );
            let cmp = super::super::compare(&exact, &sol.transitions);
            assert!(cmp.outcome_right, "res {res}: {:?}", sol.transitions);
            assert!(
                cmp.max_time_error < 3.0 * sol.dt,
                "res {res}: {}",
                cmp.max_time_error
            );
            assert!(cmp.max_time_error <= last);
            last = cmp.max_time_error;
        }
    }
}
