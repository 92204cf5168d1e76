//! The event loop: exact d'Alembert propagation between node decisions.

use std::cmp::Ordering;

use num_rational::BigRational;

use crate::network::{Network, NodeId};
use crate::number::Number;
use crate::results::{SegmentConstants, Solution, Stats, Transition, TransitionKind};

use super::event::Event;
use super::junction::{Junction, constraint_force_and_rate, scatter};
use super::line::{DelayLine, LineId};
use super::queue::EventQueue;

/// How far to solve, and the guard against runaway work.
#[derive(Debug, Clone)]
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

    pub fn until(until: BigRational) -> Self {
        SolveOptions {
            until,
            max_events: Self::DEFAULT_MAX_EVENTS,
        }
    }
}

/// Why a run stopped without a result.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum SolveError {
    #[error(
        "stopped after {limit} events at t = {reached} (before the horizon {until}); \
         raise --max-events or shorten --until"
    )]
    EventBudget {
        limit: u64,
        reached: String,
        until: String,
    },
}

/// The state of one unilateral constraint between its decisions. While open,
/// the gap is `gap + rate (t - since)`.
#[derive(Debug, Clone)]
struct ConstraintState<T> {
    closed: bool,
    gap: T,
    since: T,
    rate: T,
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
) -> Result<Solution<T>, SolveError> {
    let mut run = Run::<T>::new(network);
    let until = T::from_rational(&options.until);
    run.decide_all_at_zero();
    let mut dirty: Vec<NodeId> = Vec::new();
    let mut snapped: Vec<bool> = vec![false; network.node_count()];
    let mut marked: Vec<bool> = vec![false; network.node_count()];
    let mut events: u64 = 0;
    while let Some(t) = run.queue.next_time().cloned() {
        // Events at exactly `until` are included (an inexact backend's
        // rounding must not push them out).
        if t.total_cmp(&until) == Ordering::Greater && !t.coincides(&until) {
            break;
        }
        // Every event of the instant first, then the decisions (P-000, Switching rules).
        while let Some(event) = run.queue.pop_at(&t) {
            events += 1;
            if events > options.max_events {
                return Err(SolveError::EventBudget {
                    limit: options.max_events,
                    reached: t.exact_text(),
                    until: options.until.to_string(),
                });
            }
            let node = match event {
                Event::Arrival { line } => {
                    run.stats.arrivals += 1;
                    let l = &mut run.lines[line.index()];
                    l.arrive();
                    if let Some(next) = l.next_pending() {
                        let at = next.plus(&run.tau[line.segment().index()]);
                        run.queue.push(at, Event::Arrival { line });
                    }
                    run.target[line.index()]
                }
                Event::GapClosure { node, generation } => {
                    if run.constraints[node.index()]
                        .as_ref()
                        .is_some_and(|c| c.generation == generation)
                    {
                        run.stats.gap_closures += 1;
                        snapped[node.index()] = true;
                    }
                    node
                }
            };
            if !marked[node.index()] {
                marked[node.index()] = true;
                dirty.push(node);
            }
        }
        run.stats.instants += 1;
        dirty.sort_unstable();
        for &node in &dirty {
            run.decide(node, &t, snapped[node.index()]);
            snapped[node.index()] = false;
            marked[node.index()] = false;
        }
        dirty.clear();
    }
    Ok(run.finish(network, scene, options.until.clone()))
}

struct Run<T> {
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
                    gap: T::from_rational(g),
                    since: T::zero(),
                    rate: T::zero(),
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
            self.decide(NodeId(i as u32), &zero, false);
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
                    state.gap = T::zero();
                    state.since = t.clone();
                    state.rate = rate;
                    self.transitions.push(Transition {
                        time: t.clone(),
                        node,
                        kind: TransitionKind::Separation,
                    });
                }
            } else {
                let gap = if snapped {
                    T::zero()
                } else {
                    state.gap.plus(&state.rate.times(&t.minus(&state.since)))
                };
                debug_assert!(
                    !T::EXACT || !gap.is_negative(),
                    "an exact gap never goes negative"
                );
                if gap.is_zero() && rate.is_negative() {
                    state.closed = true;
                    state.gap = T::zero();
                    state.rate = T::zero();
                    state.since = t.clone();
                    self.transitions.push(Transition {
                        time: t.clone(),
                        node,
                        kind: TransitionKind::Collision,
                    });
                } else {
                    if rate.is_negative() {
                        let at = t.plus(&gap.divided_by(&rate.negated()));
                        self.queue.push(
                            at,
                            Event::GapClosure {
                                node,
                                generation: state.generation,
                            },
                        );
                    }
                    state.gap = gap;
                    state.since = t.clone();
                    state.rate = rate;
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
                    self.queue.push(at, Event::Arrival { line: *line });
                }
                self.stats.fronts += 1;
            }
        }
    }

    fn finish(self, network: &Network, scene: &str, until: BigRational) -> Solution<T> {
        let mut transitions = self.transitions;
        // By time, then by constraint name (times are already in order).
        transitions.sort_by(|a, b| {
            a.time
                .total_cmp(&b.time)
                .then_with(|| network.node(a.node).name.cmp(&network.node(b.node).name))
        });
        let constants = network
            .segments()
            .map(|(_, s)| SegmentConstants::of(s))
            .collect();
        Solution {
            scene: scene.to_string(),
            until: T::from_rational(&until),
            network: network.clone(),
            constants,
            lines: self.lines.into_iter().map(|l| l.history).collect(),
            transitions,
            stats: self.stats,
        }
    }
}
