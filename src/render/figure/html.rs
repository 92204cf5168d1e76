//! The report as one self-contained HTML page (no scripts, no external
//! files; the figures are inline SVG): the scene, the tables of `solve`,
//! the characteristics diagram, the gap and force of every constraint, the
//! energy per body and the state along the line at the horizon.

use std::fmt::Write as _;

use crate::network::NodeKind;
use crate::number::Number;
use crate::results::Solution;

use super::super::report::Report;
use super::super::report_tables::{ReportTable, write_report_tables};
use super::super::table::{NumberStyle, TableFormat, html_escape};
use super::FigureError;
use super::lattice::{LatticeOptions, lattice_svg};
use super::plot::{energy_panel, force_panel, gap_panel, panels_svg, profile_panels};

const STYLE: &str = "body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;color:#222}\
table{border-collapse:collapse;margin:1em 0}caption{text-align:left;font-weight:bold;padding:.3em 0}\
th,td{border-bottom:1px solid #ccc;padding:.25em .6em;text-align:right}th{background:#f3f3f3}\
td:first-child,th:first-child{text-align:left}figure{margin:1.5em 0}svg{max-width:100%;height:auto}\
dl{display:grid;grid-template-columns:max-content auto;gap:.2em 1em}dt{font-weight:bold}";

/// The page. `report` must have been read off `sol`.
pub fn report_html<T: Number>(sol: &Solution<T>, report: &Report) -> Result<String, FigureError> {
    let mut page = String::new();
    let title = format!("exactwave — {}", report.scene);
    let _ = write!(
        page,
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\"/>\n\
         <title>{}</title>\n<style>{STYLE}</style>\n</head>\n<body>\n<h1>{}</h1>\n",
        html_escape(&title),
        html_escape(&title)
    );
    let _ = writeln!(
        page,
        "<dl><dt>horizon</dt><dd>t = {}</dd><dt>numbers</dt><dd>{} ({})</dd>\
         <dt>segments</dt><dd>{}</dd><dt>events</dt><dd>{}</dd></dl>",
        html_escape(report.until.text()),
        report.numbers,
        if report.exact {
            "exact"
        } else {
            "floating point"
        },
        html_escape(
            &report
                .segments
                .iter()
                .map(|s| s.name.as_str())
                .collect::<Vec<_>>()
                .join(", ")
        ),
        report.events.len()
    );

    page.push_str("<h2>Tables</h2>\n");
    let mut tables = Vec::new();
    write_report_tables(
        report,
        &ReportTable::ALL,
        TableFormat::Html,
        NumberStyle::Both(6),
        &mut tables,
    )
    .map_err(|e| FigureError::Draw(e.to_string()))?;
    page.push_str(&String::from_utf8_lossy(&tables));

    let figure = |page: &mut String, caption: &str, svg: String| {
        let _ = write!(
            page,
            "<figure>\n{svg}\n<figcaption>{}</figcaption>\n</figure>\n",
            html_escape(caption)
        );
    };
    page.push_str("<h2>Characteristics diagram</h2>\n");
    figure(
        &mut page,
        "Every state domain filled by its strain; the lines are the fronts; \
         squares: collisions, circles: separations.",
        lattice_svg(sol, &LatticeOptions::default())?,
    );

    page.push_str("<h2>Constraints</h2>\n");
    for (id, node) in sol.network.nodes() {
        if !matches!(
            node.kind,
            NodeKind::Contact { .. } | NodeKind::Barrier { .. }
        ) {
            continue;
        }
        let svg = panels_svg(&[gap_panel(sol, id), force_panel(sol, id)], (900, 900))?;
        figure(
            &mut page,
            &format!("Gap and force at {} (exact breakpoints).", node.name),
            svg,
        );
    }

    page.push_str("<h2>Bodies</h2>\n");
    figure(
        &mut page,
        "Kinetic plus strain energy of each body, linear between changes at its contacts and barriers.",
        panels_svg(&[energy_panel(sol)], (900, 520))?,
    );
    figure(
        &mut page,
        "Velocity and strain along the line at the horizon.",
        panels_svg(&profile_panels(sol, &sol.until), (900, 820))?,
    );
    page.push_str(
        "<p>Every state domain with its exact polygon: <code>exactwave domains SCENE</code>.</p>\n\
         </body>\n</html>\n",
    );
    Ok(page)
}
