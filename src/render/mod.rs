//! Renderers: they read only results (a [`Report`] built from a
//! `Solution`), never the engine.

mod report;
#[cfg(feature = "text")]
mod text;

pub use report::{ConstraintRow, EventRow, Exact, Place, Probe, ProbeRow, Report, SegmentRow};
#[cfg(feature = "text")]
pub use text::{TextOptions, render as render_text, render_with as render_text_with};

/// The report as pretty JSON: the stable machine interface.
pub fn render_json(report: &Report) -> String {
    serde_json::to_string_pretty(report).expect("a report always serializes")
}
