//! The tables of `solve` — events, constraints, segment maxima, bodies and
//! the energy and momentum account — for publication (Markdown, LaTeX,
//! CSV), read off a [`Report`].

use std::io::{self, Write};

use super::report::{Exact, Place, Report};
use super::table::{Cell, Column, NumberStyle, TableFormat, TableWriter};

/// One of the report's tables.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum ReportTable {
    /// Every collision and separation, in time order.
    Events,
    /// Per contact and barrier: collisions (repeated ones too), separations,
    /// first collision, last separation, impulse and coefficient of restitution
    /// (P-082).
    Constraints,
    /// Per segment: the largest `|eps|` and `|v|` over its state domains, a
    /// point reaching each, and the number of domains.
    Segments,
    /// Per body at `until`: mass, momentum, rigid-body velocity `P / M`,
    /// kinetic and strain energy (P-082).
    Bodies,
    /// Energy and momentum at `t = 0` and at `until`, what came from outside
    /// (the work of prescribed loads; the impulse of supports and loads) and
    /// the energy dissipated in dashpot and absorbing ends: the balance
    /// (P-002, P-006).
    Account,
}

impl ReportTable {
    /// Every table, in the order `solve` writes them.
    pub const ALL: [ReportTable; 5] = [
        ReportTable::Events,
        ReportTable::Constraints,
        ReportTable::Segments,
        ReportTable::Bodies,
        ReportTable::Account,
    ];
}

fn num(e: &Exact) -> Cell {
    Cell::Number(e.clone())
}

fn count(n: usize) -> Cell {
    Cell::Text(n.to_string())
}

fn point(p: &Option<Place>) -> Cell {
    p.as_ref().map_or(Cell::Missing, |p| {
        Cell::Points(vec![(p.x.clone(), p.t.clone())])
    })
}

/// Writes the chosen tables, one after the other (a blank line between
/// them).
pub fn write_report_tables(
    r: &Report,
    tables: &[ReportTable],
    format: TableFormat,
    style: NumberStyle,
    out: &mut dyn Write,
) -> io::Result<()> {
    for (i, table) in tables.iter().enumerate() {
        if i > 0 && format == TableFormat::Csv {
            writeln!(out)?;
        }
        write_one(r, *table, format, style, out)?;
    }
    Ok(())
}

fn write_one(
    r: &Report,
    table: ReportTable,
    format: TableFormat,
    style: NumberStyle,
    out: &mut dyn Write,
) -> io::Result<()> {
    let scene = &r.scene;
    let until = &r.until;
    match table {
        ReportTable::Events => {
            let title = format!("Collisions and separations of {scene} up to t = {until}");
            let columns = [
                Column::number("t"),
                Column::text("constraint"),
                Column::text("event"),
            ];
            let mut w = TableWriter::begin(out, format, style, &title, &columns)?;
            for e in &r.events {
                w.row(&[
                    num(&e.time),
                    Cell::Text(e.constraint.clone()),
                    Cell::Text(e.kind.to_string()),
                ])?;
            }
            w.end()
        }
        ReportTable::Constraints => {
            let title = format!(
                "Constraints of {scene} up to t = {until} (restitution: rigid-body \
                 speeds after the last separation up to until over those at the first collision)"
            );
            let columns = [
                Column::text("constraint"),
                Column::text("kind"),
                Column::text("collisions"),
                Column::text("repeated"),
                Column::text("separations"),
                Column::number("first collision"),
                Column::number("last separation"),
                Column::number("impulse"),
                Column::number("restitution"),
            ];
            let mut w = TableWriter::begin(out, format, style, &title, &columns)?;
            for c in &r.constraints {
                let e = c.restitution.as_ref().and_then(|r| r.coefficient.as_ref());
                w.row(&[
                    Cell::Text(c.name.clone()),
                    Cell::Text(c.node_kind.to_string()),
                    count(c.collisions),
                    count(c.repeated_collisions),
                    count(c.separations),
                    Cell::opt(c.first_collision.as_ref()),
                    Cell::opt(c.last_separation.as_ref()),
                    num(&c.impulse),
                    Cell::opt(e),
                ])?;
            }
            w.end()
        }
        ReportTable::Segments => {
            let title = format!(
                "Segment maxima of {scene} over the state domains in 0 < t < {until} \
                 (where: a point (x, t) inside a domain reaching it)"
            );
            let columns = [
                Column::text("segment"),
                Column::number("max |ε|"),
                Column::text("where"),
                Column::number("max |v|"),
                Column::text("where"),
                Column::text("domains"),
            ];
            let mut w = TableWriter::begin(out, format, style, &title, &columns)?;
            for s in &r.segments {
                w.row(&[
                    Cell::Text(s.name.clone()),
                    Cell::opt(s.max_abs_strain.as_ref()),
                    point(&s.max_abs_strain_at),
                    Cell::opt(s.max_abs_velocity.as_ref()),
                    point(&s.max_abs_velocity_at),
                    count(s.domains),
                ])?;
            }
            w.end()
        }
        ReportTable::Bodies => {
            let title =
                format!("Bodies of {scene} at t = {until} (velocity: P/M of the centre of mass)");
            let columns = [
                Column::text("body"),
                Column::number("mass"),
                Column::number("momentum"),
                Column::number("velocity"),
                Column::number("kinetic energy"),
                Column::number("strain energy"),
            ];
            let mut w = TableWriter::begin(out, format, style, &title, &columns)?;
            for b in &r.bodies {
                let name = if b.fixed {
                    format!("{} (fixed)", b.name)
                } else {
                    b.name.clone()
                };
                w.row(&[
                    Cell::Text(name),
                    num(&b.mass),
                    num(&b.momentum),
                    num(&b.velocity),
                    num(&b.kinetic_energy),
                    num(&b.strain_energy),
                ])?;
            }
            w.end()
        }
        ReportTable::Account => {
            let title = format!("Energy and momentum of {scene}, t = 0 and t = {until}");
            // The balance: t = until = t = 0 + from outside − dissipated,
            // where "from outside" is the work of prescribed loads (energy)
            // and the impulse of supports and loads (momentum).
            let columns = [
                Column::text("quantity"),
                Column::number("t = 0"),
                Column::number("t = until"),
                Column::number("from outside"),
                Column::number("dissipated"),
            ];
            let mut w = TableWriter::begin(out, format, style, &title, &columns)?;
            w.row(&[
                Cell::Text("energy".into()),
                num(&r.energy.initial),
                num(&r.energy.r#final),
                num(&r.energy.work),
                num(&r.energy.dissipated),
            ])?;
            w.row(&[
                Cell::Text("momentum".into()),
                num(&r.momentum.initial),
                num(&r.momentum.r#final),
                num(&r.momentum.external_impulse),
                Cell::Missing,
            ])?;
            w.end()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::SolveOptions;
    use crate::number::BigRational;
    use crate::scene::Scene;

    fn events_and_account(format: TableFormat) -> String {
        let scene = Scene::seed_example_1();
        let options = SolveOptions::until(scene.until.clone().unwrap());
        let solution = scene.solve::<BigRational>(&options).unwrap();
        let mut out = Vec::new();
        write_report_tables(
            &Report::new(&solution, &[]),
            &[ReportTable::Events, ReportTable::Account],
            format,
            NumberStyle::Exact,
            &mut out,
        )
        .unwrap();
        String::from_utf8(out).unwrap()
    }

    /// CSV has no titles, so two tables are told apart by one empty line;
    /// a Markdown table ends with its own blank line and gets no other.
    #[test]
    fn csv_tables_are_separated_by_one_empty_line() {
        let csv = events_and_account(TableFormat::Csv);
        let blocks: Vec<&str> = csv.split("\n\n").collect();
        assert_eq!(blocks.len(), 2, "{csv}");
        assert!(blocks[0].starts_with("t,constraint,event\n"), "{csv}");
        assert!(
            blocks[1].starts_with("quantity,t = 0,t = until,from outside,dissipated\n"),
            "{csv}"
        );
        let markdown = events_and_account(TableFormat::Markdown);
        assert!(!markdown.contains("\n\n\n"), "{markdown}");
    }
}
