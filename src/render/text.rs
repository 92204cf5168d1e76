//! The text report: readable tables with each exact value and its decimal
//! side by side.

use std::fmt::Write;

use comfy_table::{Table, presets};
use num_rational::BigRational;
use num_traits::{ToPrimitive, Zero};

use crate::number::to_decimal;

use super::report::{Exact, Place, Report};

/// Decimal digits printed beside exact values.
const DIGITS: usize = 6;

/// `"37/20 (1.850000)"`, or just `"3"` for an integer.
fn both(e: &Exact) -> String {
    let text = e.text.clone();
    if e.value.is_integer() {
        text
    } else {
        format!("{text} (≈{})", to_decimal(&e.value, DIGITS))
    }
}

fn opt(e: &Option<Exact>) -> String {
    e.as_ref().map_or_else(|| "—".to_string(), both)
}

fn place(p: &Option<Place>) -> String {
    match p {
        None => "—".to_string(),
        Some(p) => {
            let global = p
                .position
                .as_ref()
                .map(|g| format!(" (line {g})"))
                .unwrap_or_default();
            format!("x {}{global}, t {} in [{}, {}]", p.x, p.t, p.t_from, p.t_to)
        }
    }
}

/// How well an account balances: `exact` (or `VIOLATED`) for exact numbers,
/// the size of the mismatch for inexact ones.
fn balance(exact: bool, mismatch: &BigRational) -> String {
    match (exact, mismatch.is_zero()) {
        (_, true) => if exact { "exact" } else { "0" }.to_string(),
        (true, false) => format!("VIOLATED by {mismatch}"),
        (false, false) => format!("off by {:.3e}", mismatch.to_f64().unwrap_or(f64::NAN)),
    }
}

fn table(header: &[&str]) -> Table {
    let mut t = Table::new();
    t.load_style(presets::UTF8_FULL_CONDENSED);
    t.set_header(header.to_vec());
    t
}

/// Renders the whole report.
pub fn render(r: &Report) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "exactwave — {} — solved exactly up to t = {} (numbers: {})\n",
        r.scene,
        both(&r.until),
        r.numbers
    );

    let _ = writeln!(out, "Collisions and separations");
    let mut t = table(&["time", "decimal", "constraint", "event"]);
    for e in &r.events {
        t.add_row(vec![
            e.time.text.clone(),
            to_decimal(&e.time.value, DIGITS),
            e.constraint.clone(),
            e.kind.to_string(),
        ]);
    }
    let _ = writeln!(out, "{t}\n");

    let _ = writeln!(out, "Constraints");
    let mut t = table(&[
        "name",
        "kind",
        "collisions",
        "repeated",
        "separations",
        "first collision",
        "last separation",
        "impulse",
        "closed at end",
    ]);
    for c in &r.constraints {
        t.add_row(vec![
            c.name.clone(),
            c.node_kind.to_string(),
            c.collisions.to_string(),
            c.repeated_collisions.to_string(),
            c.separations.to_string(),
            opt(&c.first_collision),
            opt(&c.last_separation),
            both(&c.impulse),
            if c.closed_at_until { "yes" } else { "no" }.to_string(),
        ]);
    }
    let _ = writeln!(out, "{t}\n");

    let _ = writeln!(
        out,
        "Segments (extremes over all state domains; x from the segment's left end)"
    );
    let mut t = table(&[
        "segment",
        "max |strain|",
        "reached at",
        "max |velocity|",
        "reached at",
        "domains",
    ]);
    for s in &r.segments {
        t.add_row(vec![
            s.name.clone(),
            opt(&s.max_abs_strain),
            place(&s.max_abs_strain_at),
            opt(&s.max_abs_velocity),
            place(&s.max_abs_velocity_at),
            s.domains.to_string(),
        ]);
    }
    let _ = writeln!(out, "{t}\n");

    let _ = writeln!(out, "Energy and momentum");
    let mut t = table(&[
        "quantity",
        "t = 0",
        "t = until",
        "barriers and fixed ends",
        "balance",
    ]);
    let energy_gap = &r.energy.r#final.value - &r.energy.initial.value;
    t.add_row(vec![
        "energy".to_string(),
        both(&r.energy.initial),
        both(&r.energy.r#final),
        "0 (no work)".to_string(),
        balance(r.exact, &energy_gap),
    ]);
    let m = &r.momentum;
    let momentum_gap = &m.r#final.value - &m.initial.value - &m.external_impulse.value;
    t.add_row(vec![
        "momentum".to_string(),
        both(&m.initial),
        both(&m.r#final),
        both(&m.external_impulse),
        balance(r.exact, &momentum_gap),
    ]);
    let _ = writeln!(out, "{t}\n");

    if !r.probes.is_empty() {
        let _ = writeln!(out, "Probes");
        let mut t = table(&[
            "segment",
            "x",
            "t",
            "velocity",
            "strain",
            "force",
            "displacement",
        ]);
        for p in &r.probes {
            t.add_row(vec![
                p.segment.clone(),
                both(&p.x),
                both(&p.t),
                both(&p.velocity),
                both(&p.strain),
                both(&p.force),
                both(&p.displacement),
            ]);
        }
        let _ = writeln!(out, "{t}\n");
    }

    let w = &r.work;
    let _ = writeln!(
        out,
        "Work: {} front arrivals, {} gap closures, {} fronts emitted, {} instants.",
        w.front_arrivals, w.gap_closures, w.fronts_emitted, w.instants
    );
    out
}
