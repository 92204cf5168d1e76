//! Solving without a horizon: run until the end-of-impact certificate
//! proves that no constraint closes again (P-011), bounded by the work
//! budget and, optionally, by a horizon.
//!
//! The engine's loop stays free of results logic: one run is continued to
//! a longer horizon (doubled, or the time the certificate asks for) until
//! the certificate holds, the solution read off it at each horizon. Only
//! the certificates are repeated, never the solving, and one work budget
//! covers the whole run.

use num_rational::BigRational;
use num_traits::{One, Zero};

use crate::network::Network;
use crate::number::Number;
use crate::results::{EndOfImpact, EndOutcome, Solution};

use super::solver::{ContinuedRun, Progress};

/// The default work budget of a run to the end of impact that has no
/// horizon (`exactwave solve` with none anywhere, each point of a map):
/// far more than a seed-like impact needs to be proven over (a few hundred
/// events), while a run whose impact never ends, or whose certificate
/// waits long (P-011), stops after seconds as "not proven" instead of
/// running for hours into gigabytes. Without a horizon the runaway
/// estimate (P-013) has nothing to estimate, and the event times' sizes
/// grow with the run: on the chain of three bodies with no horizon,
/// 20,000 events take 0.34 s and 23 MB, 200,000 take 10 s and 482 MB, and
/// the general default ([`SolveOptions::DEFAULT_MAX_EVENTS`](super::SolveOptions::DEFAULT_MAX_EVENTS))
/// ran for minutes before it was stopped. A larger `--max-events` goes on.
pub const TO_THE_END_MAX_EVENTS: u64 = 200_000;

/// The default work budget of a run: the general default
/// ([`SolveOptions::DEFAULT_MAX_EVENTS`](super::SolveOptions::DEFAULT_MAX_EVENTS))
/// with a horizon, [`TO_THE_END_MAX_EVENTS`] for a run to the end of
/// impact with no horizon anywhere (`exactwave solve`, each point of a
/// sweep).
///
/// ```
/// use exactwave::engine::{SolveOptions, TO_THE_END_MAX_EVENTS, default_max_events};
/// assert_eq!(default_max_events(true), SolveOptions::DEFAULT_MAX_EVENTS);
/// assert_eq!(default_max_events(false), TO_THE_END_MAX_EVENTS);
/// ```
pub fn default_max_events(horizon: bool) -> u64 {
    if horizon {
        super::SolveOptions::DEFAULT_MAX_EVENTS
    } else {
        TO_THE_END_MAX_EVENTS
    }
}

/// The last run of [`solve_to_the_end`] and what it proves.
#[derive(Debug, Clone)]
pub struct EndRun<T> {
    /// The last solution (partial when the budget ran out).
    pub solution: Solution<T>,
    /// The certificate evaluated at the end of the last run.
    pub end: EndOfImpact<T>,
    /// How the run ended.
    pub outcome: EndOutcome,
    /// The budget message when the work budget ran out.
    pub stopped: Option<String>,
}

/// Solves until the end of impact is proven (or proven never to come),
/// the horizon `horizon` (if any) is reached, or the run has processed
/// `max_events` events in all.
pub fn solve_to_the_end<T: Number>(
    network: &Network,
    scene: &str,
    horizon: Option<&BigRational>,
    max_events: u64,
    progress: &dyn Progress,
) -> EndRun<T> {
    // A first horizon on the scene's own scale: twice the sum of the
    // travel times.
    let scale = network
        .segments()
        .fold(<BigRational as Zero>::zero(), |acc, (_, s)| {
            acc + s.travel_time()
        });
    let mut until = scale * BigRational::from_integer(2.into());
    if Zero::is_zero(&until) {
        until = <BigRational as One>::one();
    }
    if let Some(h) = horizon {
        until = until.min(h.clone());
    }
    // Events up to the previous horizon: going further with no more events
    // means nothing moves any more (no front anywhere, no gap closing).
    let mut previous_events: Option<u64> = None;
    let mut run = ContinuedRun::<T>::new(network, scene, max_events);
    loop {
        if let Err(e) = run.advance(&until, progress) {
            let stopped = e.to_string();
            let partial = e
                .into_partial()
                .expect("a budget stop keeps its partial solution");
            let end = partial.end_of_impact();
            return EndRun {
                outcome: end.outcome(),
                solution: partial,
                end,
                stopped: Some(stopped),
            };
        }
        // The certificate reads the run in place; the solution is taken
        // only when the run ends.
        let end = run.with_solution(|s| s.end_of_impact());
        let outcome = end.outcome();
        let at_horizon = horizon.is_some_and(|h| until >= *h);
        // A dashpot or a prescribed load keeps acting on its body: the
        // certificate can never hold, so a longer run would only spend
        // the budget (P-014, P-016).
        if network.nodes().any(|(_, n)| n.kind.is_load()) {
            return EndRun {
                solution: run.into_solution(),
                end,
                outcome,
                stopped: Some(
                    "the end of impact cannot be certified with a dashpot, absorbing, force \
                     or velocity end (P-011 needs freely moving bodies): give a horizon"
                        .to_string(),
                ),
            };
        }
        if outcome != EndOutcome::NotProven || at_horizon {
            return EndRun {
                solution: run.into_solution(),
                end,
                outcome,
                stopped: None,
            };
        }
        let events = run.events();
        // A body in rigid flight toward a constraint makes no event until
        // it arrives: only a doubling without events and without an
        // approaching gap means nothing moves any more.
        let approaching = end.certificate.as_ref().is_some_and(|c| {
            c.constraints
                .iter()
                .any(|k| k.verdict == crate::results::Verdict::Approaching)
        });
        if previous_events == Some(events) && !approaching {
            return EndRun {
                solution: run.into_solution(),
                end,
                outcome,
                stopped: Some(
                    "no event in the last doubling of the horizon: the state no longer \
                     changes and a constraint is held closed (or can never be certified)"
                        .to_string(),
                ),
            };
        }
        previous_events = Some(events);
        let doubled = &until * BigRational::from_integer(2.into());
        // The time the certificate asks for, when every constraint is
        // certified but from beyond this horizon and that time comes
        // before twice this horizon (the run continued to exactly that
        // time evaluates the same certificate unless a constraint closes
        // or opens on the way); otherwise twice as far. Never further:
        // the certificate at an early transition can ask for a time far
        // beyond the one a later transition's certificate asks for (the
        // seed family's point (l1, l2, λ) = (3/22, 1/5, 53/22) asked at t =
        // 4 for t ≈ 262.86, and its last transition's certificate holds
        // from t ≈ 17.28), and a run to the far time would spend its
        // events there without looking. (Not proven here, so a certified
        // time lies beyond this horizon.)
        let mut next = match end.needs_until() {
            Some(t) => t.to_rational().min(doubled),
            None => doubled,
        };
        if let Some(h) = horizon {
            next = next.min(h.clone());
        }
        until = next;
    }
}
