//! The event loop: exact d'Alembert propagation between node decisions.

use std::cmp::Ordering;

use num_rational::BigRational;

use crate::network::{Network, NodeId};
use crate::number::{Enclosure, Number, order_by_approx};
use crate::results::{SegmentConstants, Solution, Stats, Transition, TransitionKind};

use super::event::Event;
use super::gap::OpenGap;
use super::junction::{Junction, constraint_force_and_rate, scatter};
use super::line::{DelayLine, LineId};
use super::queue::EventQueue;

/// How far to solve, and the guard against runaway work. Built with
/// [`SolveOptions::until`] and [`SolveOptions::with_max_events`], so that
/// options added later do not break callers.
#[derive(Debug, Clone)]
#[non_exhaustive]
pub struct SolveOptions {
    /// The horizon; events at exactly `until` are included.
    pub until: BigRational,
    /// The most events (front arrivals plus gap closures) the run may process:
    /// finitely many happen in finite time (P-005), but their number can
    /// grow fast, so a run is bounded all the same.
    pub max_events: u64,
}

impl SolveOptions {
    /// The default event budget: ten million events.
    pub const DEFAULT_MAX_EVENTS: u64 = 10_000_000;

    /// Solves up to `until` (events at exactly `until` included) with the
    /// default event budget, [`Self::DEFAULT_MAX_EVENTS`]. The horizon may
    /// be given in any backend's numbers — the one the run uses, so that
    /// one number type serves the options, the solution and its readers
    /// such as [`Solution::state_at`] — and is kept exactly (an `f64` as
    /// the rational it is).
    ///
    /// ```
    /// use exactwave::engine::SolveOptions;
    /// use exactwave::number::{Number, SmallRational, parse_exact};
    /// use exactwave::scene::Scene;
    ///
    /// let scene = Scene::seed_example_1();
    /// let q = |s: &str| parse_exact(s).unwrap();
    /// let t = SmallRational::from_rational(&q("3/2"));
    /// let sol = scene.solve::<SmallRational>(&SolveOptions::until(t.clone())).unwrap();
    /// let rod1 = sol.network.find_segment("rod1").unwrap();
    /// let x = SmallRational::from_rational(&q("1/10"));
    /// let state = sol.state_at(rod1, &x, &t);
    /// assert_eq!(SolveOptions::until(t).until, q("3/2"));
    /// assert!(state.velocity.to_f64().is_finite());
    /// ```
    pub fn until<U: Number>(until: U) -> Self {
        SolveOptions {
            until: until.to_rational(),
            max_events: Self::DEFAULT_MAX_EVENTS,
        }
    }

    /// The same options with another event budget.
    pub fn with_max_events(mut self, max_events: u64) -> Self {
        self.max_events = max_events;
        self
    }
}

/// Why a run stopped before its horizon.
#[derive(Debug, Clone, thiserror::Error)]
#[non_exhaustive]
pub enum SolveError<T> {
    /// The work budget ran out. The solution up to the last instant that
    /// was completely solved is kept (`partial.until` is that instant).
    /// The message gives the two instants [`brief`](crate::number::brief)ly
    /// (a long run's are hundreds of digits); the fields keep them exact.
    #[error(
        "the work budget of {limit} events ran out at t {}, before the horizon {until}; \
         the results hold up to t {}",
        brief_text(.reached),
        brief_text(.solved)
    )]
    EventBudget {
        /// The budget that ran out (`SolveOptions::max_events`).
        limit: u64,
        /// The instant at which the budget ran out (exact text).
        reached: String,
        /// The requested horizon.
        until: String,
        /// The last instant completely solved (exact text; the partial
        /// solution's `until`).
        solved: String,
        /// Everything up to `solved`.
        partial: Box<Solution<T>>,
    },
}

/// An exact text in a sentence ([`crate::number::brief`]).
fn brief_text(text: &str) -> String {
    match crate::number::parse_exact(text) {
        Ok(r) => crate::number::brief(&r),
        Err(_) => format!("= {text}"),
    }
}

impl<T> SolveError<T> {
    /// The solution up to the last instant completely solved, where the
    /// stop kept one (every stop so far does).
    pub fn into_partial(self) -> Option<Solution<T>> {
        match self {
            SolveError::EventBudget { partial, .. } => Some(*partial),
        }
    }
}

/// What a long run tells a front end as it goes (the engine does no I/O:
/// a command line draws a progress bar from these calls).
pub trait Progress {
    /// Called every few thousand events with the simulated time reached,
    /// the horizon and the events processed so far.
    fn solving(&self, reached: f64, until: f64, events: u64);
}

/// No progress reports.
impl Progress for () {
    fn solving(&self, _: f64, _: f64, _: u64) {}
}

/// How many events pass between two progress reports.
const PROGRESS_EVERY: u64 = 1 << 12;

/// The state of one unilateral constraint between its decisions.
#[derive(Debug, Clone)]
struct ConstraintState<T: Number> {
    closed: bool,
    /// The gap while open (P-019-lazy-gap); unused while closed.
    open: OpenGap<T>,
    /// Bumped at every decision, so that a gap closure scheduled from an
    /// older rate is ignored.
    generation: u32,
}

/// Solves a network exactly (with an exact `T`) up to `options.until`.
///
/// ```
/// use exactwave::{engine::{solve, SolveOptions}, number::parse_exact, scene::Scene};
/// use num_rational::BigRational;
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
/// let sol = solve::<BigRational>(&scene.network, "bar", &SolveOptions::until(parse_exact("3").unwrap())).unwrap();
/// // A bar on a rigid wall stays in contact for exactly 2 L / c.
/// let times: Vec<String> = sol.transitions.iter().map(|t| t.time.to_string()).collect();
/// assert_eq!(times, ["0", "2"]);
/// ```
pub fn solve<T: Number>(
    network: &Network,
    scene: &str,
    options: &SolveOptions,
) -> Result<Solution<T>, SolveError<T>> {
    solve_with_progress(network, scene, options, &())
}

/// [`solve`], reporting progress to `progress` as it goes.
pub fn solve_with_progress<T: Number>(
    network: &Network,
    scene: &str,
    options: &SolveOptions,
    progress: &dyn Progress,
) -> Result<Solution<T>, SolveError<T>> {
    let mut run = ContinuedRun::new(network, scene, options.max_events);
    run.advance(&options.until, progress)?;
    Ok(run.into_solution())
}

/// A run that goes on: solved to one horizon, read, then continued to a
/// later one without solving the start again ([`crate::engine::solve_to_the_end`]
/// uses it). One work budget covers the whole run. The solution at a
/// horizon is the one [`solve`] gives for that horizon: the loop stops
/// between instants, and nothing in it depends on the horizon.
pub struct ContinuedRun<'n, T: Number> {
    network: &'n Network,
    scene: String,
    run: Run<T>,
    max_events: u64,
    /// Events processed so far (front arrivals plus gap closures).
    events: u64,
    /// The horizon reached.
    until: BigRational,
    /// The last instant whose events and decisions are all done.
    solved: T,
    /// Set when the budget ran out: the run stopped inside an instant.
    exhausted: bool,
}

impl<'n, T: Number> ContinuedRun<'n, T> {
    /// The run at `t = 0`, with every node decided.
    pub fn new(network: &'n Network, scene: &str, max_events: u64) -> Self {
        let mut run = Run::<T>::new(network);
        run.decide_all_at_zero();
        ContinuedRun {
            network,
            scene: scene.to_string(),
            run,
            max_events,
            events: 0,
            until: BigRational::from_integer(0.into()),
            solved: T::zero(),
            exhausted: false,
        }
    }

    /// Solves on to `until` (events at exactly `until` included). When the
    /// budget runs out the error keeps the solution up to the last instant
    /// completely solved, and the run cannot go on.
    ///
    /// # Panics
    /// If called again after the budget ran out.
    pub fn advance(
        &mut self,
        until: &BigRational,
        progress: &dyn Progress,
    ) -> Result<(), SolveError<T>> {
        assert!(!self.exhausted, "a run whose budget ran out cannot go on");
        let (network, run) = (self.network, &mut self.run);
        let horizon = T::from_rational(until);
        let until_approx = horizon.to_f64();
        let mut dirty: Vec<NodeId> = Vec::new();
        let mut snapped: Vec<bool> = vec![false; network.node_count()];
        let mut marked: Vec<bool> = vec![false; network.node_count()];
        while let Some(t) = run.queue.next_time().cloned() {
            // Events at exactly `until` are included (an inexact backend's
            // rounding must not push them out).
            if t.total_cmp(&horizon) == Ordering::Greater && !t.coincides(&horizon) {
                break;
            }
            // Every event of the instant first, then the decisions (P-000, Switching rules).
            while let Some(event) = run.queue.pop_at(&t) {
                if let Event::GapClosure { node, generation } = event
                    && run.constraints[node.index()]
                        .as_ref()
                        .is_none_or(|c| c.generation != generation)
                {
                    // Voided by a later decision: nothing happens, and it is no
                    // work of the model's.
                    continue;
                }
                self.events += 1;
                if self.events > self.max_events {
                    self.exhausted = true;
                    let partial = run.snapshot(network, &self.scene, self.solved.to_rational());
                    return Err(SolveError::EventBudget {
                        limit: self.max_events,
                        reached: t.exact_text(),
                        until: until.to_string(),
                        solved: partial.until.exact_text(),
                        partial: Box::new(partial),
                    });
                }
                let node = match event {
                    Event::Arrival { line } => {
                        run.stats.arrivals += 1;
                        run.lines[line.index()].arrive();
                        let next = run.lines[line.index()].next_pending().cloned();
                        run.lines[line.index()].next_arrival = None;
                        if let Some(next) = next {
                            let at = next.plus(&run.tau[line.segment().index()]);
                            schedule_arrival(&mut run.lines, &mut run.queue, line, at);
                        }
                        run.target[line.index()]
                    }
                    Event::GapClosure { node, .. } => {
                        run.stats.gap_closures += 1;
                        snapped[node.index()] = true;
                        node
                    }
                    Event::Step { node, index } => {
                        run.junctions[node.index()].take_step(index as usize);
                        node
                    }
                };
                if self.events.is_multiple_of(PROGRESS_EVERY) {
                    progress.solving(t.to_f64(), until_approx, self.events);
                }
                if !marked[node.index()] {
                    marked[node.index()] = true;
                    dirty.push(node);
                }
            }
            if dirty.is_empty() {
                continue; // only voided closures at this instant
            }
            run.stats.instants += 1;
            dirty.sort_unstable();
            for &node in &dirty {
                run.decide(node, &t, snapped[node.index()]);
                snapped[node.index()] = false;
                marked[node.index()] = false;
            }
            dirty.clear();
            self.solved = t;
        }
        self.until = until.clone();
        Ok(())
    }

    /// The solution up to the horizon reached.
    pub fn solution(&self) -> Solution<T> {
        self.run
            .snapshot(self.network, &self.scene, self.until.clone())
    }

    /// Reads the solution up to the horizon reached without copying its
    /// line histories: they are lent to a [`Solution`] for the call and
    /// taken back, so that a long run read at each horizon (the run to the
    /// end of impact) holds its histories once.
    pub fn with_solution<R>(&mut self, read: impl FnOnce(&Solution<T>) -> R) -> R {
        let empty = || crate::results::History {
            initial: T::zero(),
            emissions: Vec::new(),
        };
        let lines = self
            .run
            .lines
            .iter_mut()
            .map(|l| std::mem::replace(&mut l.history, empty()))
            .collect();
        let transitions = self.run.transitions.clone();
        let sol = assemble(
            self.network,
            &self.scene,
            self.until.clone(),
            lines,
            transitions,
            self.run.stats,
        );
        let out = read(&sol);
        for (line, history) in self.run.lines.iter_mut().zip(sol.lines) {
            line.history = history;
        }
        out
    }

    /// The solution up to the horizon reached, without copying it.
    pub fn into_solution(self) -> Solution<T> {
        self.run.finish(self.network, &self.scene, self.until)
    }

    /// Events processed so far.
    pub fn events(&self) -> u64 {
        self.events
    }
}

struct Run<T: Number> {
    junctions: Vec<Junction<T>>,
    constraints: Vec<Option<ConstraintState<T>>>,
    lines: Vec<DelayLine<T>>,
    /// The node each line arrives at.
    target: Vec<NodeId>,
    tau: Vec<T>,
    queue: EventQueue<T>,
    transitions: Vec<Transition<T>>,
    stats: Stats,
    incoming: Vec<T>,
    outgoing: Vec<T>,
}

impl<T: Number> Run<T> {
    fn new(network: &Network) -> Self {
        let mut lines = Vec::with_capacity(2 * network.segment_count());
        let mut tau = Vec::with_capacity(network.segment_count());
        for (_, s) in network.segments() {
            lines.push(DelayLine::new(T::from_rational(&s.initial_f())));
            lines.push(DelayLine::new(T::from_rational(&s.initial_phi())));
            tau.push(T::from_rational(&s.travel_time()));
        }
        let constraints = network
            .nodes()
            .map(|(_, n)| {
                n.kind.gap().map(|g| ConstraintState {
                    // Every constraint starts open with its initial gap; the
                    // t = 0 decision closes those with zero gap under
                    // compression, which is P-000's starting rule (P-004).
                    closed: false,
                    open: OpenGap::anchored(
                        T::from_rational(g),
                        &T::zero(),
                        Some(Enclosure::ZERO),
                        T::zero(),
                    ),
                    generation: 0,
                })
            })
            .collect();
        Run {
            junctions: network
                .node_ids()
                .map(|id| Junction::new(network, id))
                .collect(),
            constraints,
            target: (0..lines.len() as u32)
                .map(|l| network.node_at(LineId(l).far_end()))
                .collect(),
            lines,
            tau,
            queue: EventQueue::new(),
            transitions: Vec::new(),
            stats: Stats::default(),
            incoming: Vec::new(),
            outgoing: Vec::new(),
        }
    }

    fn decide_all_at_zero(&mut self) {
        let zero = T::zero();
        for i in 0..self.junctions.len() {
            let node = NodeId(i as u32);
            // A history's steps at 0 hold from the start; the later ones
            // are events (P-016). Only force and velocity ends have steps.
            for k in 0..self.junctions[i].steps.len() {
                let at = self.junctions[i].steps[k].0.clone();
                if at.is_zero() {
                    self.junctions[i].take_step(k);
                } else {
                    let index = k as u32;
                    self.queue.push(at, Event::Step { node, index });
                }
            }
            self.decide(node, &zero, false);
        }
        self.stats.instants += 1;
    }

    /// One node decides at `t` from its (already updated) incoming waves.
    /// `snapped`: a current gap closure fired at `t`, so the gap is exactly 0.
    fn decide(&mut self, node: NodeId, t: &T, snapped: bool) {
        let junction = &self.junctions[node.index()];
        self.incoming.clear();
        self.incoming.extend(
            junction
                .incoming
                .iter()
                .map(|l| self.lines[l.index()].incoming().clone()),
        );
        let mut closed = false;
        if let Some(state) = self.constraints[node.index()].as_mut() {
            let (force, rate) = constraint_force_and_rate(&junction.rule, &self.incoming);
            // Any pending gap closure was computed from the old rate: void it.
            state.generation += 1;
            if state.closed {
                // Opens exactly when the closed force would be tensile; zero
                // keeps it closed. Its open rate is then > 0 (P-004), so it
                // cannot close again at this instant.
                if force.is_positive() {
                    state.closed = false;
                    state.open = OpenGap::anchored(T::zero(), t, Enclosure::of(t), rate);
                    self.transitions.push(Transition {
                        time: t.clone(),
                        node,
                        kind: TransitionKind::Separation,
                    });
                }
            } else {
                let t_approx = t.to_f64();
                let t_enclosure = Enclosure::with_approximation(t, t_approx);
                let next = || earliest_arrival(&junction.incoming, &self.lines);
                // Most decisions need to know only that the gap stays open
                // until the node's next arrival, which decides again: an
                // opening or steady gap always does, a closing one when its
                // enclosure is positive and its earliest closing time surely
                // later. Those defer the exact gap (P-019-lazy-gap).
                let at_t = state.open.enclosure_at(t_enclosure);
                let deferred = T::EXACT
                    && !snapped
                    && (!rate.is_negative()
                        || at_t.is_some_and(|g| {
                            g.is_positive() && !may_close_by(g.lo, &rate, t_approx, next())
                        }));
                if deferred {
                    state.open.defer(t, t_enclosure, at_t, rate);
                } else {
                    let gap = if snapped {
                        T::zero()
                    } else {
                        state.open.exact_at(t)
                    };
                    debug_assert!(
                        !T::EXACT || !gap.is_negative(),
                        "an exact gap never goes negative"
                    );
                    if gap.is_zero() && rate.is_negative() {
                        state.closed = true;
                        self.transitions.push(Transition {
                            time: t.clone(),
                            node,
                            kind: TransitionKind::Collision,
                        });
                    } else {
                        // A closure is scheduled only if it can come before
                        // the node's next arrival: that arrival makes the node
                        // decide again, from a new rate, and schedule anew.
                        if rate.is_negative() && may_close_by(gap.to_f64(), &rate, t_approx, next())
                        {
                            let at = t.plus(&gap.divided_by(&rate.negated()));
                            self.queue.push(
                                at,
                                Event::GapClosure {
                                    node,
                                    generation: state.generation,
                                },
                            );
                        }
                        state.open = OpenGap::anchored(gap, t, t_enclosure, rate);
                    }
                }
            }
            closed = state.closed;
        }
        scatter(&junction.rule, closed, &self.incoming, &mut self.outgoing);
        for (k, line) in junction.outgoing.iter().enumerate() {
            let l = &mut self.lines[line.index()];
            // A front only where the outgoing value changes.
            if !l.outgoing().coincides(&self.outgoing[k]) {
                let idle = !l.has_pending();
                l.emit(t.clone(), self.outgoing[k].clone());
                if idle {
                    let at = t.plus(&self.tau[line.segment().index()]);
                    schedule_arrival(&mut self.lines, &mut self.queue, *line, at);
                }
                self.stats.fronts += 1;
            }
        }
    }

    fn finish(self, network: &Network, scene: &str, until: BigRational) -> Solution<T> {
        let lines = self.lines.into_iter().map(|l| l.history).collect();
        assemble(network, scene, until, lines, self.transitions, self.stats)
    }

    /// [`finish`](Self::finish) without consuming the run.
    fn snapshot(&self, network: &Network, scene: &str, until: BigRational) -> Solution<T> {
        let lines = self.lines.iter().map(|l| l.history.clone()).collect();
        let transitions = self.transitions.clone();
        assemble(network, scene, until, lines, transitions, self.stats)
    }
}

/// The solution of a run's line histories and transitions.
fn assemble<T: Number>(
    network: &Network,
    scene: &str,
    until: BigRational,
    lines: Vec<crate::results::History<T>>,
    mut transitions: Vec<Transition<T>>,
    stats: Stats,
) -> Solution<T> {
    // By time, then by constraint name (times are already in order).
    transitions.sort_by(|a, b| {
        a.time
            .total_cmp(&b.time)
            .then_with(|| network.node(a.node).name.cmp(&network.node(b.node).name))
    });
    Solution {
        scene: scene.to_string(),
        until: T::from_rational(&until),
        network: network.clone(),
        constants: network
            .segments()
            .map(|(_, s)| SegmentConstants::of(s))
            .collect(),
        lines,
        transitions,
        stats,
    }
}

/// Queues the arrival of a line's next pending front at `at`.
fn schedule_arrival<T: Number>(
    lines: &mut [DelayLine<T>],
    queue: &mut EventQueue<T>,
    line: LineId,
    at: T,
) {
    let approx = at.to_f64();
    lines[line.index()].next_arrival = Some((at.clone(), approx));
    queue.push(at, Event::Arrival { line });
}

/// The earliest scheduled arrival on any of these lines.
fn earliest_arrival<'a, T: Number>(
    incoming: &[LineId],
    lines: &'a [DelayLine<T>],
) -> Option<&'a (T, f64)> {
    incoming
        .iter()
        .filter_map(|l| lines[l.index()].next_arrival.as_ref())
        .min_by(|a, b| order_by_approx(&a.0, a.1, &b.0, b.1))
}

/// Whether a gap closing at `rate < 0` from `gap` (an approximation of the
/// exact gap, or a lower bound of it) at `t` may reach zero by the arrival
/// `next` (always, when nothing is on its way). Decided from `f64`
/// approximations only when they are far enough apart to be sure;
/// otherwise `true`, and the exact closing time is scheduled (a closure
/// after the arrival is voided by the arrival's decision).
fn may_close_by<T: Number>(gap: f64, rate: &T, t: f64, next: Option<&(T, f64)>) -> bool {
    let Some((_, next)) = next else {
        return true;
    };
    let at = t + gap / -rate.to_f64();
    let scale = at.abs().max(next.abs()).max(1.0);
    !(at.is_finite() && next.is_finite() && at - next > 1e-9 * scale)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::number::{SmallRational, brief, parse_exact};

    /// The budget message gives each instant by [`brief`]: whole when its
    /// exact text is short, by its decimal and digit counts when long; the
    /// fields keep the exact texts.
    #[test]
    fn the_budget_message_gives_instants_briefly() {
        let scene = crate::scene::Scene::from_toml_str(
            include_str!("../../examples/scenes/chain-of-three-bodies.toml"),
            "chain",
        )
        .unwrap();
        let options = SolveOptions::until(parse_exact("40").unwrap()).with_max_events(3000);
        let e = solve::<SmallRational>(&scene.network, &scene.name, &options).unwrap_err();
        let message = e.to_string();
        let SolveError::EventBudget {
            reached, solved, ..
        } = &e;
        let (reached, solved) = (parse_exact(reached).unwrap(), parse_exact(solved).unwrap());
        assert!(
            message.contains(&format!("ran out at t {},", brief(&reached))),
            "{message}"
        );
        let held = format!("hold up to t {}", brief(&solved));
        assert!(message.ends_with(&held), "{message}");
        assert!(held.ends_with(" digits]"), "{held}");
    }
}
