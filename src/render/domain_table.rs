//! The state-domain table: every domain of positive area in `0 < t <
//! until`, per segment in time order with the seed's labels (P-081), with
//! `f`, `phi`, strain, velocity, force and its exact polygon. Written as it
//! is produced: one segment's domains are held once (to sort them), each
//! row is converted and written on its own.

use std::cell::RefCell;
use std::io::{self, Write};

use serde::Serialize;
use serde::ser::{SerializeSeq, SerializeStruct, Serializer};

use crate::network::SegmentId;
use crate::number::Number;
use crate::results::{Domain, Solution, domain_label};

use super::report::Exact;
use super::table::{Cell, Column, NumberStyle, TableFormat, TableWriter};

/// One row of the domain table, exact.
#[derive(Debug, Clone, Serialize)]
pub struct DomainRow {
    /// The seed's label (I0, II3, …): the segment as a Roman numeral, then the
    /// domain's place in time order (P-081).
    pub label: String,
    /// The right-going wave `f` in the domain.
    pub f: Exact,
    /// The left-going wave `phi` in the domain.
    pub phi: Exact,
    /// `eps = (phi - f) / c`, compression < 0.
    pub strain: Exact,
    /// `v = f + phi`.
    pub velocity: Exact,
    /// `N = Z (phi - f)`, tension > 0.
    pub force: Exact,
    /// `(x, t)` around the polygon, x from the segment's left end.
    pub vertices: Vec<[Exact; 2]>,
}

impl DomainRow {
    /// The row of domain `d` of `sol`, under `label`.
    pub fn of<T: Number>(sol: &Solution<T>, label: String, d: &Domain<T>) -> DomainRow {
        let k = sol.constants(d.segment);
        DomainRow {
            label,
            f: Exact::of(&d.f),
            phi: Exact::of(&d.phi),
            strain: Exact::of(&d.strain(&k.wave_speed)),
            velocity: Exact::of(&d.velocity()),
            force: Exact::of(&k.impedance.times(&d.phi.minus(&d.f))),
            vertices: d
                .vertices
                .iter()
                .map(|(x, t)| [Exact::of(x), Exact::of(t)])
                .collect(),
        }
    }
}

/// Calls `visit` with the rows of one segment, in label order.
pub fn for_each_domain_row<T: Number>(
    sol: &Solution<T>,
    s: SegmentId,
    mut visit: impl FnMut(DomainRow) -> io::Result<()>,
) -> io::Result<()> {
    for (k, d) in sol.domains_in_time_order(s).iter().enumerate() {
        visit(DomainRow::of(sol, domain_label(s, k), d))?;
    }
    Ok(())
}

/// The JSON document `{"segments": [{"name", "domains": [...]}]}`,
/// serialized lazily.
struct Listing<'a, T> {
    sol: &'a Solution<T>,
    segments: &'a [SegmentId],
    progress: Progress<'a>,
}

/// Rows written so far, and who is told.
struct Progress<'a> {
    written: std::cell::Cell<u64>,
    tell: RefCell<&'a mut dyn FnMut(u64)>,
}

impl Progress<'_> {
    fn one_more(&self) {
        let n = self.written.get() + 1;
        self.written.set(n);
        (self.tell.borrow_mut())(n);
    }
}

struct SegmentDomains<'a, 'p, T> {
    sol: &'a Solution<T>,
    segment: SegmentId,
    progress: &'a Progress<'p>,
}

struct Rows<'a, 'p, T>(&'a Solution<T>, SegmentId, &'a Progress<'p>);

impl<T: Number> Serialize for Listing<'_, T> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut st = s.serialize_struct("Listing", 1)?;
        let segments: Vec<SegmentDomains<'_, '_, T>> = self
            .segments
            .iter()
            .map(|&segment| SegmentDomains {
                sol: self.sol,
                segment,
                progress: &self.progress,
            })
            .collect();
        st.serialize_field("segments", &segments)?;
        st.end()
    }
}

impl<T: Number> Serialize for SegmentDomains<'_, '_, T> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut st = s.serialize_struct("Segment", 2)?;
        st.serialize_field("name", &self.sol.network.segment(self.segment).name)?;
        st.serialize_field("domains", &Rows(self.sol, self.segment, self.progress))?;
        st.end()
    }
}

impl<T: Number> Serialize for Rows<'_, '_, T> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut seq = s.serialize_seq(None)?;
        let mut failure = None;
        let _ = for_each_domain_row(self.0, self.1, |row| {
            if failure.is_none()
                && let Err(e) = seq.serialize_element(&row)
            {
                failure = Some(e);
            }
            self.2.one_more();
            Ok(())
        });
        if let Some(e) = failure {
            return Err(e);
        }
        seq.end()
    }
}

/// Writes the domain listing of `segments` as JSON (pretty, one key per
/// line), streaming row by row; `progress` is told how many rows have been
/// written so far.
pub fn write_domains_json<T: Number>(
    sol: &Solution<T>,
    segments: &[SegmentId],
    out: &mut dyn Write,
    progress: &mut dyn FnMut(u64),
) -> io::Result<()> {
    let listing = Listing {
        sol,
        segments,
        progress: Progress {
            written: std::cell::Cell::new(0),
            tell: RefCell::new(progress),
        },
    };
    serde_json::to_writer_pretty(&mut *out, &listing)?;
    writeln!(out)
}

const COLUMNS: [Column; 8] = [
    Column::text("segment"),
    Column::text("domain"),
    Column::number("f"),
    Column::number("φ"),
    Column::number("ε"),
    Column::number("v"),
    Column::number("N"),
    Column::text("vertices (x, t)"),
];

/// Writes the domain table of `segments` in a text format; `progress` is
/// told how many rows have been written so far.
pub fn write_domains_table<T: Number>(
    sol: &Solution<T>,
    segments: &[SegmentId],
    format: TableFormat,
    style: NumberStyle,
    out: &mut dyn Write,
    progress: &mut dyn FnMut(u64),
) -> io::Result<()> {
    let title = format!(
        "State domains of {}, 0 < t < {} (x from each segment's left end)",
        sol.scene,
        sol.until.exact_text()
    );
    let mut w = TableWriter::begin(out, format, style, &title, &COLUMNS)?;
    let mut written = 0;
    for (i, &s) in segments.iter().enumerate() {
        if i > 0 {
            w.rule()?;
        }
        let name = &sol.network.segment(s).name;
        for_each_domain_row(sol, s, |r| {
            let cells = [
                Cell::Text(name.clone()),
                Cell::Text(r.label),
                Cell::Number(r.f),
                Cell::Number(r.phi),
                Cell::Number(r.strain),
                Cell::Number(r.velocity),
                Cell::Number(r.force),
                Cell::Points(r.vertices.into_iter().map(|[x, t]| (x, t)).collect()),
            ];
            w.row(&cells)?;
            written += 1;
            progress(written);
            Ok(())
        })?;
    }
    w.end()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::number::BigRational;
    use crate::results::fixtures::example_1;

    fn seed(until: &str) -> (Solution<BigRational>, Vec<SegmentId>) {
        let sol = example_1(until);
        let segments = sol.network.segment_ids().collect();
        (sol, segments)
    }

    /// In LaTeX one `\midrule` closes the header and one separates each
    /// pair of consecutive segments, none before the first segment's rows:
    /// with the seed's three rods, 1 + 2 rules, one directly before the
    /// first row of each rod.
    #[test]
    fn latex_rules_separate_the_segments() {
        let (sol, segments) = seed("1/2");
        let mut out = Vec::new();
        write_domains_table(
            &sol,
            &segments,
            TableFormat::Latex,
            NumberStyle::Exact,
            &mut out,
            &mut |_| {},
        )
        .unwrap();
        let text = String::from_utf8(out).unwrap();
        let lines: Vec<&str> = text.lines().collect();
        let rules = lines.iter().filter(|l| **l == "\\midrule").count();
        assert_eq!(rules, 3, "{text}");
        for rod in ["rod1", "rod2", "rod3"] {
            let first = lines
                .iter()
                .position(|l| l.starts_with(&format!("{rod} & ")))
                .unwrap();
            assert_eq!(lines[first - 1], "\\midrule", "{rod}: {text}");
        }
    }

    /// Progress is told once per row written, counting from 1: the counts
    /// are `1..=n` for the `n` rows found in the output (the JSON listing's
    /// domain objects, the CSV table's lines after its header).
    #[test]
    fn progress_counts_each_row_written_once() {
        let (sol, segments) = seed("37/20");
        let mut told = Vec::new();
        let mut out = Vec::new();
        write_domains_json(&sol, &segments, &mut out, &mut |n| told.push(n)).unwrap();
        let v: serde_json::Value = serde_json::from_slice(&out).unwrap();
        let rows: usize = v["segments"]
            .as_array()
            .unwrap()
            .iter()
            .map(|s| s["domains"].as_array().unwrap().len())
            .sum();
        assert!(rows > segments.len());
        assert_eq!(told, (1..=rows as u64).collect::<Vec<_>>());

        let mut told = Vec::new();
        let mut out = Vec::new();
        write_domains_table(
            &sol,
            &segments,
            TableFormat::Csv,
            NumberStyle::Exact,
            &mut out,
            &mut |n| told.push(n),
        )
        .unwrap();
        let lines = String::from_utf8(out).unwrap().lines().count();
        assert_eq!(told, (1..lines as u64).collect::<Vec<_>>());
    }
}
