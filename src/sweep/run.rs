//! Solving the points of a sweep: each to the proven end of impact
//! (P-011) or to a horizon, with the work budget per point, on all cores.
//!
//! The rows come back in the order of the indices asked for, whatever the
//! thread scheduling: rayon's indexed `collect` keeps the order, and each
//! point is solved on its own, so the same points give the same rows with
//! any number of threads.

use num_rational::BigRational;
use rayon::prelude::*;

use crate::engine::{EndOutcome, default_max_events, solve_to_the_end};
use crate::network::NodeId;
use crate::number::{Number, SmallRational};
use crate::results::{EndOfImpact, ImpactMeasures, Solution, TransitionKind};

use super::row::{ConstraintCounts, PointMeasures, PointStatus, SweepRow};
use super::template::Template;

/// How each point is solved.
#[derive(Debug, Clone, Default)]
pub struct SweepOptions {
    /// A horizon for every point (overrides the template's `until`);
    /// without one anywhere, each point runs to its proven end.
    pub until: Option<BigRational>,
    /// The work budget of each point's run; `None` for the default of
    /// [`SweepOptions::budget`].
    pub max_events: Option<u64>,
}

impl SweepOptions {
    /// The work budget of a point with or without a horizon: `max_events`
    /// when set, else the default of a run so ([`default_max_events`]): a
    /// point that runs to its proven end with no horizon has the budget of
    /// `exactwave solve` run so
    /// ([`TO_THE_END_MAX_EVENTS`](crate::engine::TO_THE_END_MAX_EVENTS)), since one
    /// whose impact never ends would otherwise run the general default of
    /// [`SolveOptions::DEFAULT_MAX_EVENTS`](crate::engine::SolveOptions::DEFAULT_MAX_EVENTS)
    /// events, for hours.
    ///
    /// ```
    /// use exactwave::engine::{SolveOptions, TO_THE_END_MAX_EVENTS};
    /// use exactwave::sweep::SweepOptions;
    /// let default = SweepOptions::default();
    /// assert_eq!(default.budget(false), TO_THE_END_MAX_EVENTS);
    /// assert_eq!(default.budget(true), SolveOptions::DEFAULT_MAX_EVENTS);
    /// let set = SweepOptions { max_events: Some(5000), ..default };
    /// assert_eq!(set.budget(false), 5000);
    /// ```
    pub fn budget(&self, horizon: bool) -> u64 {
        self.max_events
            .unwrap_or_else(|| default_max_events(horizon))
    }
}

/// Solves grid point `index` of `template` (exact, in machine words
/// promoted to big integers when needed: the CLI's default backend).
pub fn solve_point(template: &Template, index: usize, options: &SweepOptions) -> SweepRow {
    solve_values(template, index, template.point(index), options)
}

/// Solves `template` at any parameter values (in parameter order), not
/// only at grid points (for the bisection of regime boundaries); `index`
/// is the row's label.
pub fn solve_values(
    template: &Template,
    index: usize,
    values: Vec<BigRational>,
    options: &SweepOptions,
) -> SweepRow {
    let invalid = |message: String| SweepRow {
        index,
        values: values.clone(),
        status: PointStatus::Invalid,
        message: Some(message),
        measures: None,
    };
    let scene = match template.scene_at(&values) {
        Ok(s) => s,
        Err(e) => return invalid(e.to_string()),
    };
    let unrepresentable = scene.network.unrepresentable::<SmallRational>();
    if !unrepresentable.is_empty() {
        let lines: Vec<String> = unrepresentable.iter().map(|p| p.to_string()).collect();
        return invalid(lines.join("\n"));
    }
    let horizon = options.until.as_ref().or(scene.until.as_ref());
    let run = solve_to_the_end::<SmallRational>(
        &scene.network,
        &scene.name,
        horizon,
        options.budget(horizon.is_some()),
        &(),
    );
    let status = match run.outcome {
        EndOutcome::Proven => PointStatus::Proven,
        EndOutcome::Never => PointStatus::NeverEnds,
        EndOutcome::NotProven => PointStatus::NotProven,
    };
    let message = match (&run.stopped, status) {
        (Some(why), _) => Some(why.clone()),
        (None, PointStatus::NotProven) => Some(format!(
            "not proven by t = {}",
            run.solution.until.exact_text()
        )),
        _ => None,
    };
    SweepRow {
        index,
        values,
        status,
        message,
        measures: Some(measures_of(
            &run.solution,
            &run.end,
            run.end.certificate.as_ref().map(|c| c.at.to_rational()),
        )),
    }
}

/// The rows of `indices`, in that order, solved on rayon's pool (the
/// caller sets its size); `done` is called once per finished point (for a
/// progress bar).
pub fn solve_points(
    template: &Template,
    indices: &[usize],
    options: &SweepOptions,
    done: &(dyn Fn() + Sync),
) -> Vec<SweepRow> {
    indices
        .par_iter()
        .map(|&i| {
            let row = solve_point(template, i, options);
            done();
            row
        })
        .collect()
}

/// Solves `indices` on `pool` and hands each row to `on_row` in the order
/// of `indices`, as soon as it and all before it are solved (for writing
/// rows as a sweep goes: an interruption keeps a prefix in grid order).
/// The threads take the points in order, one at a time, so one slow point
/// never holds the others back; `on_row` returning `false` stops the
/// sweep (points being solved are finished, no new one is started).
/// `indices` is drawn from as the threads go, never collected: a sweep of
/// millions of points holds only the rows waiting for a slower one.
pub fn solve_in_order(
    template: &Template,
    indices: impl Iterator<Item = usize> + Send,
    options: &SweepOptions,
    pool: &rayon::ThreadPool,
    mut on_row: impl FnMut(SweepRow) -> bool,
) {
    use std::collections::BTreeMap;
    use std::sync::atomic::{AtomicBool, Ordering};
    use std::sync::{Mutex, PoisonError};
    // A lock is held only to draw the next index: a point's run takes far
    // longer, so the threads never wait on it.
    let next = Mutex::new(indices.enumerate());
    let stop = AtomicBool::new(false);
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::scope(|scope| {
        let (next, stop) = (&next, &stop);
        scope.spawn(move || {
            pool.broadcast(|_| {
                loop {
                    if stop.load(Ordering::SeqCst) {
                        break;
                    }
                    let drawn = next.lock().unwrap_or_else(PoisonError::into_inner).next();
                    let Some((k, index)) = drawn else {
                        break;
                    };
                    let row = solve_point(template, index, options);
                    if tx.send((k, row)).is_err() {
                        break;
                    }
                }
            });
            // Every worker is done: the channel closes when `tx` drops.
        });
        let mut pending = BTreeMap::new();
        let mut first = 0;
        for (k, row) in rx.iter() {
            pending.insert(k, row);
            while let Some(row) = pending.remove(&first) {
                first += 1;
                if !on_row(row) {
                    stop.store(true, Ordering::SeqCst);
                    return;
                }
            }
        }
    });
}

fn measures_of<T: Number>(
    sol: &Solution<T>,
    end: &EndOfImpact<T>,
    certified_at: Option<BigRational>,
) -> PointMeasures {
    let m = ImpactMeasures::of(sol, end);
    let net = &sol.network;
    let per_segment = |eps: Option<Vec<Option<T>>>| {
        eps.map(|v| {
            net.segments()
                .zip(v)
                .map(|((_, s), e)| (s.name.clone(), e.map(|e| e.to_rational())))
                .collect()
        })
    };
    let count = |id: NodeId, kind: TransitionKind| {
        sol.transitions_of(id).filter(|t| t.kind == kind).count()
    };
    PointMeasures {
        solved_until: sol.until.to_rational(),
        certified_at,
        t_i: m.t_i.map(|t| t.to_rational()),
        eps_i: per_segment(m.eps_i),
        t_ii: m.t_ii.map(|t| t.to_rational()),
        eps_ii: per_segment(m.eps_ii),
        constraints: m
            .repeated_collisions
            .iter()
            .map(|&(id, repeated)| ConstraintCounts {
                name: net.node(id).name.clone(),
                collisions: count(id, TransitionKind::Collision),
                repeated,
                separations: count(id, TransitionKind::Separation),
            })
            .collect(),
        events: sol.stats.arrivals + sol.stats.gap_closures,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::number::parse_exact;

    /// A bar of length 1 at velocity -1 towards a wall at gap g: it arrives
    /// at t = g, rebounds and leaves the wall at g + 2L/c = g + 2 (P-011's
    /// "bar off a wall"), so T_I = T_II = g + 2, one collision, no repeat.
    /// A bar at velocity v (1 here) towards a wall at gap g (P-012).
    const BAR: &str = include_str!("../../examples/templates/bar-toward-wall.toml");

    #[test]
    fn rows_come_in_order_whatever_the_threads() {
        let t = Template::from_toml_str(BAR, "bar", &["g=0:3:1/4".into()]).unwrap();
        let indices: Vec<usize> = (0..t.len()).rev().collect();
        let expected = solve_points(&t, &indices, &SweepOptions::default(), &|| ());
        for threads in [1, 2, 3] {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            let mut rows = Vec::new();
            let order = indices.iter().copied();
            solve_in_order(&t, order, &SweepOptions::default(), &pool, |r| {
                rows.push(r);
                true
            });
            assert_eq!(rows, expected, "{threads} threads");
            // Stopping after 3 rows hands over exactly those.
            let mut n = 0;
            let order = indices.iter().copied();
            solve_in_order(&t, order, &SweepOptions::default(), &pool, |_| {
                n += 1;
                n < 3
            });
            assert_eq!(n, 3);
        }
    }

    /// The indices are drawn as the threads go, never collected first: an
    /// endless sequence is solved until `on_row` stops it, in its order.
    #[test]
    fn indices_are_drawn_as_the_sweep_goes() {
        let t = Template::from_toml_str(BAR, "bar", &["g=0:3:1/4".into()]).unwrap();
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(2)
            .build()
            .unwrap();
        let mut seen = Vec::new();
        solve_in_order(
            &t,
            (0..).map(|i| i % 3),
            &SweepOptions::default(),
            &pool,
            |r| {
                seen.push(r.index);
                seen.len() < 5
            },
        );
        assert_eq!(seen, [0, 1, 2, 0, 1]);
    }

    #[test]
    fn a_bar_off_a_wall_at_each_gap() {
        let t = Template::from_toml_str(BAR, "bar", &["g=0,1/2,-1".into()]).unwrap();
        let rows = solve_points(&t, &[0, 1, 2], &SweepOptions::default(), &|| ());
        let q = |s: &str| parse_exact(s).unwrap();
        for (row, g) in rows.iter().zip(["0", "1/2"]) {
            assert_eq!(row.status, PointStatus::Proven, "{row:?}");
            let m = row.measures.as_ref().unwrap();
            assert_eq!(m.t_i, Some(q(g) + q("2")));
            assert_eq!(m.t_ii, Some(q(g) + q("2")));
            assert_eq!((m.collisions(), m.repeated(), m.separations()), (1, 0, 1));
        }
        // A negative gap is refused by the scene loader: that point only.
        assert_eq!(rows[2].status, PointStatus::Invalid);
        assert!(
            rows[2].message.as_ref().unwrap().contains("gap"),
            "{:?}",
            rows[2]
        );
        assert_eq!(rows.iter().map(|r| r.index).collect::<Vec<_>>(), [0, 1, 2]);
    }
}
