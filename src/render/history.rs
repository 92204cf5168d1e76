//! The history at one section as a document: JSON with exact strings, or a
//! table of breakpoints (P-083).

use std::io::{self, Write};

use serde::Serialize;

use crate::network::SegmentId;
use crate::number::Number;
use crate::results::{Quantity, Solution};

use super::report::Exact;
use super::table::{Cell, Column, NumberStyle, TableFormat, TableWriter};

/// One breakpoint: for strain, velocity and force `value` holds from `t` to
/// the next step's `t` (the last to `until`); for the displacement it is
/// the value at `t`, linear in between.
#[derive(Debug, Clone, Serialize)]
pub struct StepRow {
    /// The breakpoint's time.
    pub t: Exact,
    /// The value from `t` on (or at `t`, for the displacement).
    pub value: Exact,
}

/// The exact history of one quantity at one section over `[0, until]`.
#[derive(Debug, Clone, Serialize)]
pub struct SectionHistory {
    /// The segment's name.
    pub segment: String,
    /// From the segment's left end.
    pub x: Exact,
    /// `"strain"`, `"velocity"`, `"force"` or `"displacement"`
    /// ([`Quantity::as_str`]).
    pub quantity: &'static str,
    /// The horizon.
    pub until: Exact,
    /// The breakpoints in time order, the first at `t = 0`.
    pub steps: Vec<StepRow>,
}

impl SectionHistory {
    /// The history of `quantity` at section `x` of segment `s` (P-083).
    pub fn new<T: Number>(
        sol: &Solution<T>,
        s: SegmentId,
        x: &T,
        quantity: Quantity,
    ) -> SectionHistory {
        SectionHistory {
            segment: sol.network.segment(s).name.clone(),
            x: Exact::of(x),
            quantity: quantity.as_str(),
            until: Exact::of(&sol.until),
            steps: sol
                .section_history(s, x, quantity)
                .iter()
                .map(|st| StepRow {
                    t: Exact::of(&st.t),
                    value: Exact::of(&st.value),
                })
                .collect(),
        }
    }

    /// Pretty JSON.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("a history always serializes") + "\n"
    }

    /// The breakpoints as a table (`t`, value).
    pub fn write_table(
        &self,
        format: TableFormat,
        style: NumberStyle,
        out: &mut dyn Write,
    ) -> io::Result<()> {
        let title = format!(
            "{} at {} x = {}, 0 <= t <= {}",
            self.quantity, self.segment, self.x, self.until
        );
        let columns = [Column::number("t"), Column::number(self.quantity)];
        let mut w = TableWriter::begin(out, format, style, &title, &columns)?;
        for s in &self.steps {
            w.row(&[Cell::Number(s.t.clone()), Cell::Number(s.value.clone())])?;
        }
        w.end()
    }
}
