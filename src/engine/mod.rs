//! The engine: exact event-driven d'Alembert propagation.
//!
//! Each segment is a pair of delay lines ([`line`](mod@line)); nodes scatter the waves
//! that reach them ([`junction`]); a queue of exact times ([`queue`]) holds
//! the closed set of [`event::Event`]s. The engine does no I/O.

pub mod estimate;
pub mod event;
mod gap;
pub mod junction;
pub mod line;
pub mod queue;
mod solver;
mod to_the_end;

pub use crate::results::EndOutcome;
pub use estimate::{WorkEstimateError, check_work, estimated_events};
pub use solver::{ContinuedRun, Progress, SolveError, SolveOptions, solve, solve_with_progress};
pub use to_the_end::{EndRun, TO_THE_END_MAX_EVENTS, default_max_events, solve_to_the_end};
