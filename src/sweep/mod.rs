//! Parameter sweeps: a scene template ([`template`]) whose number fields
//! are exact expressions ([`expression`]) of named parameters, solved at
//! every point of the Cartesian grid of their values ([`run`]), one
//! plain-data [`SweepRow`] per point ([`row`]).
//!
//! The library does no I/O here either: the rows come back in grid order,
//! and the command line writes them (CSV or JSON lines), resumes and
//! shards.

pub mod expression;
pub mod map;
pub mod output;
pub mod row;
pub mod run;
pub mod template;

pub use expression::{Expression, ExpressionError};
pub use row::{PointStatus, SweepRow};
pub use run::{SweepOptions, solve_in_order, solve_point, solve_points, solve_values};
pub use template::{Override, Parameter, Template};
