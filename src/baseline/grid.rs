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
//! its travel time is a multiple of `dt`, where the scheme is exact at the
//! grid points inside a uniform segment and at welds). Leapfrog (central
//! differences, velocities at half steps) advances it.
//!
//! Nodes: a weld is one shared grid node (the half masses of the ends it
//! joins, summed); a free end is a plain end node; a fixed end has its
//! velocity held at 0. A contact is node-to-node: two end nodes (half masses)
//! that move as one merged node while it is closed; a barrier holds its end
//! node at `v = 0` while it is closed. Each step the constraint takes the
//! *free* velocity of each end node (the velocity it would have for the
//! coming step if nothing held it) and
//! - closed: merges the two half masses (contact: their momentum-weighted
//!   mean; barrier: 0) unless the merged node would carry tension — the free
//!   gap rate positive — in which case it opens and the ends move freely
//!   (zero force keeps it closed, as in P-000);
//! - open: moves the ends freely unless the gap, linear in the step at the
//!   free rate, would reach zero within the step with a negative rate, in
//!   which case it closes at that instant: an inelastic, momentum-conserving
//!   merge, the step's velocity being the free one up to the instant and the
//!   merged one after it (so the gap ends the step at 0).
//!
//! Collisions are reported at that instant, separations at the start of the
//! first free step. Times are good to a step, maxima to a cell.
//!
//! The free velocity of an end node ([`EndUpdate`]): plain leapfrog takes
//! `v + dt F / m`. At Courant number 1 that is exact only while the end's
//! condition does not change: the end node and its neighbour form two
//! interleaved lattices (odd and even `j + n`), each of which sees the end
//! every other step, so the step after a switch puts the wrong condition on
//! one of them and leaves a checkerboard on the end (a freed end spikes to
//! 2 V and 0 on alternate steps, forever; in a scene with repeated contacts
//! the spikes trip further switches — the earlier defect on the seed).
//! [`EndUpdate::Characteristic`] (the default) takes instead twice the
//! incoming wave averaged over the coming step, `2 w`, which the end cell
//! holds exactly at Courant number 1 and leapfrog itself updates:
//! `w_n = v_(n-1/2) - w_(n-1) + dt F_n / (2 m)` (the outgoing wave of the
//! last step is `v - w`). While the condition does not change it equals
//! leapfrog's `v + dt F / m`; at a switch it is the value leapfrog would have
//! had with the right history. In a segment whose Courant number is below 1
//! the cell holds less than a step and the end falls back to leapfrog's
//! value.

use crate::network::{Network, NodeId, NodeKind, Side};
use crate::number::{F64_TOLERANCE, Number};
use crate::results::TransitionKind;

/// The free velocity an end node under a contact or barrier takes (see the
/// module documentation).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum EndUpdate {
    /// Twice the incoming characteristic averaged over the step (exact at
    /// Courant number 1 across switches).
    #[default]
    Characteristic,
    /// Plain leapfrog `v + dt F / m` (checkerboards after every switch).
    Leapfrog,
}

/// How to run the grid.
#[derive(Debug, Clone, Copy)]
pub struct GridOptions {
    /// Cells across the segment of the shortest travel time (>= 1).
    pub cells_per_shortest: usize,
    /// The horizon.
    pub until: f64,
    /// The free velocity of constrained end nodes.
    pub ends: EndUpdate,
    /// Decisions treat a gap rate or a gap within this of zero as zero (a
    /// force that is zero in the model comes out of floating point as a few
    /// units in the last place, of either sign): the `f64` backend's
    /// [`F64_TOLERANCE`] by default.
    pub tolerance: f64,
}

impl GridOptions {
    /// `cells_per_shortest` cells up to `until`, characteristic end update.
    pub fn new(cells_per_shortest: usize, until: f64) -> Self {
        GridOptions {
            cells_per_shortest,
            until,
            ends: EndUpdate::Characteristic,
            tolerance: F64_TOLERANCE,
        }
    }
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

/// An end node under a contact or barrier.
struct EndNode {
    /// Its grid node (its own: constrained ends are never shared).
    g: usize,
    /// The incoming wave averaged over the coming step.
    w: f64,
    /// Courant number 1 in its segment (the characteristic update applies).
    courant_one: bool,
}

enum Enforce {
    /// `a`: the right end of the left segment, `b`: the left end of the right
    /// one (indices into the end nodes).
    Contact {
        a: usize,
        b: usize,
    },
    Barrier {
        e: usize,
        side: Side,
    },
}

struct Constraint {
    node: NodeId,
    enforce: Enforce,
    gap0: f64,
    closed: bool,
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
/// let sol = solve_grid(&scene.network, &GridOptions::new(100, 3.0));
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
    let mut courant_one = Vec::new();
    let mut cells: Vec<Cell> = Vec::new();
    let mut mass: Vec<f64> = vec![0.0; count];
    // Initial velocity times mass, to average where segments meet.
    let mut momentum: Vec<f64> = vec![0.0; count];
    // Grid nodes of each segment, for the velocity maxima.
    let mut seg_nodes: Vec<Vec<usize>> = Vec::new();
    for (id, s) in network.segments() {
        let ratio = taus[id.index()] / dt;
        // Fewer, longer cells where the travel time is not a multiple of
        // the step: `c dt / h <= 1` (more cells would be unstable).
        let n = (ratio * (1.0 + 1e-12)).floor().max(1.0) as usize;
        cells_per_segment.push(n);
        courant_one.push((ratio - n as f64).abs() <= 1e-9 * ratio);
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

    let mut ends: Vec<EndNode> = Vec::new();
    let mut constrained = vec![false; count];
    let mut end_of = |e: &crate::network::End| {
        let g = end_node[e.segment.index()][side_ix(e.side)];
        constrained[g] = true;
        ends.push(EndNode {
            g,
            w: 0.0,
            courant_one: courant_one[e.segment.index()]
                && options.ends == EndUpdate::Characteristic,
        });
        ends.len() - 1
    };
    let mut constraints: Vec<Constraint> = Vec::new();
    for (id, node) in network.nodes() {
        let Some(gap) = node.kind.gap() else {
            continue;
        };
        let enforce = match node.kind {
            NodeKind::Contact { .. } => {
                // `a` is the right end of its segment (the one on the left).
                let (l, r) = if node.ends[0].side == Side::Right {
                    (&node.ends[0], &node.ends[1])
                } else {
                    (&node.ends[1], &node.ends[0])
                };
                Enforce::Contact {
                    a: end_of(l),
                    b: end_of(r),
                }
            }
            _ => Enforce::Barrier {
                e: end_of(&node.ends[0]),
                side: node.ends[0].side,
            },
        };
        constraints.push(Constraint {
            node: id,
            enforce,
            gap0: f(gap),
            closed: false,
        });
    }
    // The free (unconstrained) grid nodes, updated by plain leapfrog.
    let plain: Vec<usize> = (0..count).filter(|&g| !constrained[g]).collect();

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
        for &g in &plain {
            v[g] = if fixed[g] {
                0.0
            } else {
                v[g] + h * force[g] / mass[g]
            };
        }
        // The incoming wave of each constrained end, averaged over the step.
        for e in ends.iter_mut() {
            let (vg, a) = (v[e.g], dt * force[e.g] / mass[e.g]);
            e.w = if step == 0 {
                // Uniform initial state: (v -+ c eps) / 2.
                vg / 2.0 + a / 4.0
            } else if e.courant_one {
                vg - e.w + a / 2.0
            } else {
                (vg + a) / 2.0
            };
        }
        for c in constraints.iter_mut() {
            match c.enforce {
                Enforce::Contact { a, b } => {
                    let (ga, gb) = (ends[a].g, ends[b].g);
                    let (fa, fb) = (2.0 * ends[a].w, 2.0 * ends[b].w);
                    let (ma, mb) = (mass[ga], mass[gb]);
                    let merged = (ma * fa + mb * fb) / (ma + mb);
                    let rate = fb - fa;
                    let gap = c.gap0 + u[gb] - u[ga];
                    let (va, vb) = step_velocities(
                        c,
                        gap,
                        rate,
                        (t, dt, options.tolerance),
                        &mut transitions,
                        (fa, merged),
                        (fb, merged),
                    );
                    v[ga] = va;
                    v[gb] = vb;
                }
                Enforce::Barrier { e, side } => {
                    let g = ends[e].g;
                    let free = 2.0 * ends[e].w;
                    let (rate, gap) = match side {
                        Side::Right => (-free, c.gap0 - u[g]),
                        Side::Left => (free, c.gap0 + u[g]),
                    };
                    let (ve, _) = step_velocities(
                        c,
                        gap,
                        rate,
                        (t, dt, options.tolerance),
                        &mut transitions,
                        (free, 0.0),
                        (0.0, 0.0),
                    );
                    v[g] = ve;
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

/// Decides a constraint for the step from `t` to `t + dt` and returns the
/// step's velocities of its (one or two) ends, each given as (free velocity,
/// merged velocity). `rate` is the free gap rate: positive is tension when
/// closed (P-004: the two are the same condition).
fn step_velocities(
    c: &mut Constraint,
    gap: f64,
    rate: f64,
    (t, dt, tol): (f64, f64, f64),
    transitions: &mut Vec<GridTransition>,
    (free_a, merged_a): (f64, f64),
    (free_b, merged_b): (f64, f64),
) -> (f64, f64) {
    if c.closed {
        // Zero force keeps it closed.
        if rate > tol {
            c.closed = false;
            transitions.push(GridTransition {
                time: t,
                node: c.node,
                kind: TransitionKind::Separation,
            });
            (free_a, free_b)
        } else {
            (merged_a, merged_b)
        }
    } else if rate < -tol && (gap <= tol * dt || gap + dt * rate < -tol * dt) {
        // Closes at t + theta dt: free up to it, merged after it.
        let theta = (gap / (-rate * dt)).clamp(0.0, 1.0);
        c.closed = true;
        transitions.push(GridTransition {
            time: t + theta * dt,
            node: c.node,
            kind: TransitionKind::Collision,
        });
        (
            theta * free_a + (1.0 - theta) * merged_a,
            theta * free_b + (1.0 - theta) * merged_b,
        )
    } else {
        (free_a, free_b)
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
    use crate::baseline::{compare, extremes_f64, max_abs_difference};
    use crate::number::BigRational;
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
    /// at -V; with no spike on the freed end node.
    #[test]
    fn bar_on_a_wall() {
        let net = scene(&BAR_ON_WALL.replace("GAP", "0"));
        for res in [10, 40, 160] {
            let sol = solve_grid(&net, &GridOptions::new(res, 3.0));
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
                (sol.max_abs_strain[0] - 1.0).abs() < 1e-9,
                "res {res}: {}",
                sol.max_abs_strain[0]
            );
            assert!(
                (sol.max_abs_velocity[0] - 1.0).abs() < 1e-9,
                "res {res}: {}",
                sol.max_abs_velocity[0]
            );
        }
    }

    /// Plain leapfrog end nodes (the earlier defect, kept as an option to
    /// show it): the freed end node alternates between 2 V and 0 at every
    /// resolution.
    #[test]
    fn plain_leapfrog_ends_checkerboard_after_a_switch() {
        let net = scene(&BAR_ON_WALL.replace("GAP", "0"));
        for res in [10, 40] {
            let options = GridOptions {
                ends: EndUpdate::Leapfrog,
                ..GridOptions::new(res, 3.0)
            };
            let sol = solve_grid(&net, &options);
            assert!(
                (sol.max_abs_velocity[0] - 2.0).abs() < 1e-9,
                "res {res}: {}",
                sol.max_abs_velocity[0]
            );
        }
    }

    /// With a gap g the bar hits at g / V and leaves 2 L / c later.
    #[test]
    fn bar_closing_a_gap() {
        let net = scene(&BAR_ON_WALL.replace("GAP", "0.25"));
        for res in [10, 64] {
            let sol = solve_grid(&net, &GridOptions::new(res, 3.0));
            assert_eq!(
                kinds(&sol),
                [TransitionKind::Collision, TransitionKind::Separation]
            );
            assert!((sol.transitions[0].time - 0.25).abs() <= 1e-9);
            assert!((sol.transitions[1].time - 2.25).abs() <= 1.5 * sol.dt);
            assert!((sol.max_abs_strain[0] - 1.0).abs() < 1e-9);
            assert!((sol.max_abs_velocity[0] - 1.0).abs() < 1e-9);
        }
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
        let sol = solve_grid(&net, &GridOptions::new(50, 3.0));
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
                (sol.max_abs_strain[s] - 0.5).abs() < 1e-9,
                "{}",
                sol.max_abs_strain[s]
            );
            assert!(
                (sol.max_abs_velocity[s] - 1.0).abs() < 1e-9,
                "{}",
                sol.max_abs_velocity[s]
            );
        }
    }

    /// Errors against the exact solution at each resolution: (event-time
    /// error, strain-maxima error, velocity-maxima error, outcome right).
    fn errors(
        file: &str,
        name: &str,
        until: &str,
        resolutions: &[usize],
    ) -> Vec<(f64, f64, f64, bool)> {
        let scene = Scene::from_toml_str(file, name).unwrap();
        let exact = crate::engine::solve::<BigRational>(
            &scene.network,
            name,
            &crate::engine::SolveOptions::until(crate::number::parse_exact(until).unwrap()),
        )
        .unwrap();
        let (strain, velocity) = extremes_f64(&exact);
        resolutions
            .iter()
            .map(|&res| {
                let sol = solve_grid(
                    &scene.network,
                    &GridOptions::new(res, until.parse().unwrap()),
                );
                let cmp = compare(&exact, &sol.transitions);
                assert!(
                    cmp.max_time_error <= 1.01 * sol.dt,
                    "{name} res {res}: time error {} > dt {}",
                    cmp.max_time_error,
                    sol.dt
                );
                (
                    cmp.max_time_error,
                    max_abs_difference(&strain, &sol.max_abs_strain),
                    max_abs_difference(&velocity, &sol.max_abs_velocity),
                    cmp.outcome_right,
                )
            })
            .collect()
    }

    /// Below this an error is rounding, not the method's.
    const FLOOR: f64 = 1e-9;

    /// The seed's Example 1 (its collision at 289/70 is off every grid, the
    /// separation at 77/20 off the coarsest): the grid finds the exact
    /// sequence of collisions and separations at every resolution, event
    /// times within a step, and errors that do not grow as the grid is
    /// refined. At Courant number 1 on a scene whose travel times are
    /// multiples of the step it is exact up to rounding from 40 cells on.
    #[test]
    fn seed_example_agrees_with_the_exact_solver_to_grid_accuracy() {
        let e = errors(
            include_str!("../../examples/scenes/seed-example-1.toml"),
            "seed-1",
            "5",
            &[10, 40, 160],
        );
        for (k, &(time, strain, velocity, right)) in e.iter().enumerate() {
            assert!(right, "{e:?}");
            assert!(strain < FLOOR && velocity < FLOOR, "{e:?}");
            if k > 0 {
                assert!(time <= e[k - 1].0.max(FLOOR), "{e:?}");
            }
        }
        // 77/20 is a step off at 10 cells (dt = 1/50), on the grid at 40.
        assert!(e[0].0 > 0.5 * 0.02 - FLOOR, "{e:?}");
        assert!(e[1].0 < FLOOR, "{e:?}");
    }

    /// The seed's Example 2 (contact and barrier times with denominators 35,
    /// 65, 2065, …, off every grid): errors shrink with the step, at least
    /// in proportion. Its last contact lasts 92/90545 (about 1/984, from
    /// 29996/6965 to 56/13): a grid of step 1/200 (40 cells) merges it away
    /// and gets the outcome wrong; the heavy test resolves it.
    #[test]
    fn seed_example_2_agrees_with_the_exact_solver_to_grid_accuracy() {
        let e = errors(
            include_str!("../../examples/scenes/seed-example-2.toml"),
            "seed-2",
            "10",
            &[10, 40],
        );
        assert!(e[1].0 <= e[0].0 / 4.0 + FLOOR, "{e:?}");
        assert!(e[1].1 <= e[0].1 / 4.0 + FLOOR, "{e:?}");
        assert!(e[1].2 <= e[0].2 / 4.0 + FLOOR, "{e:?}");
        assert!(!e[1].3, "the micro-contact is below the step: {e:?}");
    }

    /// Heavy (several seconds in debug): run with
    /// `EXACTWAVE_HEAVY_TESTS=1 cargo test --lib baseline`. At 400 cells
    /// (step 1/2000) the grid resolves the seed's Example 2 completely.
    #[test]
    fn seed_example_2_outcome_right_when_resolved() {
        if std::env::var_os("EXACTWAVE_HEAVY_TESTS").is_none() {
            return;
        }
        let e = errors(
            include_str!("../../examples/scenes/seed-example-2.toml"),
            "seed-2",
            "10",
            &[400],
        );
        assert!(e[0].3, "{e:?}");
        assert!(e[0].0 < 5e-4 && e[0].1 < 1e-2, "{e:?}");
    }
}
