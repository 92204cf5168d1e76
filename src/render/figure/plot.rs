//! Plots of exact results over time or along x: a section's history, the
//! gap and the force of a constraint, the state along the line at one
//! instant, the energy of each body. Piecewise-constant results are drawn
//! as steps (vertical jumps at their exact places), piecewise-linear ones
//! through their exact kinks; nothing is sampled.

use plotters::prelude::*;

use crate::network::{NodeId, SegmentId, Side};
use crate::number::Number;
use crate::results::{Quantity, Solution, bodies};

use super::{FigureError, Placement};

/// The data of one curve.
#[derive(Debug, Clone)]
#[non_exhaustive]
pub enum Curve {
    /// `(x_i, y_i)`: `y_i` holds from `x_i` to `x_{i+1}`, the last to `end`.
    Steps {
        /// The breakpoints `(x_i, y_i)`, in increasing `x`.
        points: Vec<(f64, f64)>,
        /// Where the last value ends.
        end: f64,
    },
    /// Straight between the points.
    Lines(Vec<(f64, f64)>),
    /// Constant pieces `(x_from, x_to, y)`, joined by a jump where one ends
    /// where the next begins.
    Pieces(Vec<(f64, f64, f64)>),
}

impl Curve {
    /// The polyline drawn, as runs of connected points.
    fn runs(&self) -> Vec<Vec<(f64, f64)>> {
        match self {
            Curve::Lines(p) => vec![p.clone()],
            Curve::Steps { points, end } => {
                let mut run = Vec::with_capacity(2 * points.len());
                for (i, &(x, y)) in points.iter().enumerate() {
                    let next = points.get(i + 1).map_or(*end, |p| p.0);
                    run.push((x, y));
                    run.push((next, y));
                }
                vec![run]
            }
            Curve::Pieces(pieces) => {
                let mut runs: Vec<Vec<(f64, f64)>> = Vec::new();
                let mut last_end = f64::NAN;
                for &(a, b, y) in pieces {
                    // Positions are exact values rounded once (or sums of
                    // two): "touching" allows for that rounding.
                    let touching = (a - last_end).abs() <= 1e-12 * a.abs().max(1.0);
                    if !touching || runs.is_empty() {
                        runs.push(Vec::new());
                    }
                    let run = runs.last_mut().expect("pushed above");
                    run.push((a, y));
                    run.push((b, y));
                    last_end = b;
                }
                runs
            }
        }
    }
}

/// A named curve.
#[derive(Debug, Clone)]
pub struct Series {
    /// The legend's entry.
    pub name: String,
    /// What is drawn.
    pub curve: Curve,
}

/// One panel: a title, axis captions and its curves.
#[derive(Debug, Clone)]
pub struct Panel {
    /// The panel's title.
    pub title: String,
    /// The x axis caption.
    pub x_desc: String,
    /// The y axis caption.
    pub y_desc: String,
    /// The curves, each in its own colour.
    pub series: Vec<Series>,
}

const COLOURS: [RGBColor; 6] = [
    RGBColor(33, 102, 172),
    RGBColor(178, 24, 43),
    RGBColor(0, 130, 60),
    RGBColor(120, 60, 160),
    RGBColor(230, 120, 0),
    RGBColor(60, 60, 60),
];

/// Panels stacked from top to bottom, as an SVG document.
pub fn panels_svg(panels: &[Panel], size: (u32, u32)) -> Result<String, FigureError> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
        root.fill(&WHITE)?;
        let areas = root.split_evenly((panels.len().max(1), 1));
        for (panel, area) in panels.iter().zip(&areas) {
            draw_panel(panel, area)?;
        }
        root.present()?;
    }
    Ok(svg)
}

fn draw_panel<DB: DrawingBackend>(
    panel: &Panel,
    area: &DrawingArea<DB, plotters::coord::Shift>,
) -> Result<(), FigureError>
where
    DB::ErrorType: 'static,
{
    let runs: Vec<Vec<Vec<(f64, f64)>>> = panel.series.iter().map(|s| s.curve.runs()).collect();
    let all = runs.iter().flatten().flatten();
    let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for &(x, y) in all {
        x0 = x0.min(x);
        x1 = x1.max(x);
        y0 = y0.min(y);
        y1 = y1.max(y);
    }
    if x0 > x1 {
        (x0, x1, y0, y1) = (0.0, 1.0, 0.0, 1.0);
    }
    if x1 <= x0 {
        x1 = x0 + 1.0;
    }
    // Zero always in view; room below, and above for the legend.
    y0 = y0.min(0.0);
    y1 = y1.max(0.0);
    let span = if y1 > y0 { y1 - y0 } else { 1.0 };
    let legend_room = 0.12 + 0.08 * panel.series.len() as f64;
    let mut chart = ChartBuilder::on(area)
        .caption(&panel.title, ("sans-serif", 20))
        .margin(12)
        .x_label_area_size(42)
        .y_label_area_size(70)
        .build_cartesian_2d(x0..x1, y0 - 0.06 * span..y1 + legend_room * span)?;
    let digits = (1.0 - span.log10().floor()).max(0.0) as usize;
    let tick = move |v: &f64| {
        let text = format!("{v:.digits$}");
        match text.strip_prefix('-') {
            Some(rest) if rest.chars().all(|c| c == '0' || c == '.') => rest.to_string(),
            _ => text,
        }
    };
    chart
        .configure_mesh()
        .y_label_formatter(&tick)
        .light_line_style(RGBColor(235, 235, 235))
        .bold_line_style(RGBColor(215, 215, 215))
        .x_desc(panel.x_desc.as_str())
        .y_desc(panel.y_desc.as_str())
        .axis_desc_style(("sans-serif", 15))
        .draw()?;
    chart.draw_series([PathElement::new(
        vec![(x0, 0.0), (x1, 0.0)],
        BLACK.mix(0.5).stroke_width(1),
    )])?;
    for (i, (series, runs)) in panel.series.iter().zip(&runs).enumerate() {
        let colour = COLOURS[i % COLOURS.len()];
        let style = colour.stroke_width(2);
        let mut first = true;
        for run in runs {
            let anno = chart.draw_series([PathElement::new(run.clone(), style)])?;
            if first {
                first = false;
                anno.label(series.name.as_str()).legend(move |(x, y)| {
                    PathElement::new(vec![(x - 10, y), (x + 10, y)], colour.stroke_width(2))
                });
            }
        }
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font(("sans-serif", 14))
        .position(SeriesLabelPosition::UpperRight)
        .draw()?;
    Ok(())
}

/// The exact history at one section (the strain-gauge record).
pub fn history_panel<T: Number>(
    sol: &Solution<T>,
    s: SegmentId,
    x: &T,
    quantity: Quantity,
) -> Panel {
    let steps = sol.section_history(s, x, quantity);
    let points: Vec<(f64, f64)> = steps
        .iter()
        .map(|p| (p.t.to_f64(), p.value.to_f64()))
        .collect();
    let curve = match quantity {
        Quantity::Displacement => Curve::Lines(points),
        _ => Curve::Steps {
            points,
            end: sol.until.to_f64(),
        },
    };
    let name = &sol.network.segment(s).name;
    Panel {
        title: format!(
            "{} at {name}, x = {} — {}",
            quantity.as_str(),
            x.exact_text(),
            sol.scene
        ),
        x_desc: "t".into(),
        y_desc: quantity_desc(quantity).into(),
        series: vec![Series {
            name: format!("{name} x = {}", x.exact_text()),
            curve,
        }],
    }
}

fn quantity_desc(q: Quantity) -> &'static str {
    match q {
        Quantity::Strain => "strain ε (compression < 0)",
        Quantity::Velocity => "velocity v",
        Quantity::Force => "force N (tension > 0)",
        Quantity::Displacement => "displacement u",
    }
}

/// The instants where something changes at the ends of a constraint.
fn constraint_changes<T: Number>(sol: &Solution<T>, node: NodeId) -> Vec<T> {
    let mut times = vec![T::zero()];
    for e in &sol.network.node(node).ends {
        let x = match e.side {
            Side::Left => T::zero(),
            Side::Right => sol.constants(e.segment).length.clone(),
        };
        times.extend(sol.section_changes(e.segment, &x));
    }
    times.push(sol.until.clone());
    times.sort_by(|a, b| a.total_cmp(b));
    times.dedup_by(|a, b| a.coincides(b));
    times
}

/// The gap of a contact or barrier over time: linear between the changes
/// of its ends' velocities, drawn through its exact values there.
pub fn gap_panel<T: Number>(sol: &Solution<T>, node: NodeId) -> Panel {
    let points = constraint_changes(sol, node)
        .iter()
        .filter_map(|t| Some((t.to_f64(), sol.gap_at(node, t)?.to_f64())))
        .collect();
    let name = &sol.network.node(node).name;
    Panel {
        title: format!("Gap at {name} — {}", sol.scene),
        x_desc: "t".into(),
        y_desc: "gap".into(),
        series: vec![Series {
            name: format!("gap at {name}"),
            curve: Curve::Lines(points),
        }],
    }
}

/// The force a contact or barrier carries over time (at its first end;
/// compression < 0), piecewise constant.
pub fn force_panel<T: Number>(sol: &Solution<T>, node: NodeId) -> Panel {
    let n = sol.network.node(node);
    let e = n.ends[0];
    let x = match e.side {
        Side::Left => T::zero(),
        Side::Right => sol.constants(e.segment).length.clone(),
    };
    let mut panel = history_panel(sol, e.segment, &x, Quantity::Force);
    panel.title = format!("Force at {} — {}", n.name, sol.scene);
    panel.series[0].name = format!("N at {}", n.name);
    panel
}

/// Velocity and strain along the segments at one instant (the state just
/// after `t`).
pub fn profile_panels<T: Number>(sol: &Solution<T>, t: &T) -> Vec<Panel> {
    let place = Placement::of(&sol.network);
    let mut v = Vec::new();
    let mut e = Vec::new();
    for (s, _) in sol.network.segments() {
        let off = place.offsets[s.index()];
        let c = &sol.constants(s).wave_speed;
        for p in sol.profile_at(s, t) {
            let (a, b) = (off + p.x_from.to_f64(), off + p.x_to.to_f64());
            v.push((a, b, p.f.plus(&p.phi).to_f64()));
            e.push((a, b, p.phi.minus(&p.f).divided_by(c).to_f64()));
        }
    }
    let at = t.exact_text();
    let panel = |what: &str, desc: &str, pieces| Panel {
        title: format!("{what} at t = {at} — {}", sol.scene),
        x_desc: place.axis_label().into(),
        y_desc: desc.into(),
        series: vec![Series {
            name: what.to_string(),
            curve: Curve::Pieces(pieces),
        }],
    };
    vec![
        panel("velocity", "velocity v", v),
        panel("strain", "strain ε (compression < 0)", e),
    ]
}

/// The energy (kinetic + strain) of each body over time, linear between
/// the changes at its contact and barrier ends (P-082), and their sum.
pub fn energy_panel<T: Number>(sol: &Solution<T>) -> Panel {
    let all = bodies(&sol.network);
    let mut series = Vec::new();
    for body in &all {
        let mut times = vec![T::zero()];
        times.extend(sol.body_energy_kinks(body));
        if times.last().is_none_or(|t| !t.coincides(&sol.until)) {
            times.push(sol.until.clone());
        }
        let points = times
            .iter()
            .map(|t| (t.to_f64(), sol.body_state(body, t).energy().to_f64()))
            .collect();
        series.push(Series {
            name: body.name(&sol.network),
            curve: Curve::Lines(points),
        });
    }
    if all.len() > 1 {
        let e0 = sol.energy_momentum_at(&T::zero()).energy.to_f64();
        let e1 = sol.energy_momentum_at(&sol.until).energy.to_f64();
        series.push(Series {
            name: "total".into(),
            curve: Curve::Lines(vec![(0.0, e0), (sol.until.to_f64(), e1)]),
        });
    }
    Panel {
        title: format!("Energy per body — {}", sol.scene),
        x_desc: "t".into(),
        y_desc: "kinetic + strain energy".into(),
        series,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn steps_are_drawn_with_vertical_jumps_at_their_places() {
        let c = Curve::Steps {
            points: vec![(0.0, 0.0), (1.0, 2.0)],
            end: 3.0,
        };
        assert_eq!(
            c.runs(),
            vec![vec![(0.0, 0.0), (1.0, 0.0), (1.0, 2.0), (3.0, 2.0)]]
        );
    }

    #[test]
    fn pieces_join_only_where_they_touch() {
        let c = Curve::Pieces(vec![(0.0, 1.0, 1.0), (1.0, 2.0, -1.0), (2.5, 3.0, 0.0)]);
        assert_eq!(
            c.runs(),
            vec![
                vec![(0.0, 1.0), (1.0, 1.0), (1.0, -1.0), (2.0, -1.0)],
                vec![(2.5, 0.0), (3.0, 0.0)]
            ]
        );
    }
}
