//! Renderers: they read only results (a [`Report`] built from a
//! `Solution`), never the engine.

mod domain_table;
pub mod figure;
mod history;
mod report;
mod report_end;
mod report_tables;
mod table;
#[cfg(feature = "text")]
mod text;

pub use domain_table::{DomainRow, for_each_domain_row, write_domains_json, write_domains_table};
pub use history::{SectionHistory, StepRow};
pub use report::{ConstraintRow, EventRow, Exact, Place, Probe, ProbeRow, Report, SegmentRow};
pub use report_end::{CertificateRow, EndOfImpactRow, MeasuresRow, RepeatedRow, SegmentStrain};
pub use report_tables::{ReportTable, write_report_tables};
pub use table::{Cell, Column, NumberStyle, TableFormat, TableWriter};
#[cfg(feature = "text")]
pub use text::{TextOptions, render as render_text, render_with as render_text_with};

/// The report as pretty JSON: the stable machine interface.
pub fn render_json(report: &Report) -> String {
    serde_json::to_string_pretty(report).expect("a report always serializes")
}
