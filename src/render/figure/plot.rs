//! Plots of exact results over time or along x: a section's history, the
//! gap and the force of a constraint, the state along the line at one
//! instant, the energy of each body. Piecewise-constant results are drawn
//! as steps (vertical jumps at their exact places), piecewise-linear ones
//! through their exact kinks; nothing is sampled.

use plotters::prelude::*;

use crate::network::{NodeId, SegmentId};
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

/// The gap of a contact or barrier over time: linear between the changes
/// of its ends' velocities, drawn through its exact values there.
pub fn gap_panel<T: Number>(sol: &Solution<T>, node: NodeId) -> Panel {
    let points = sol
        .gap_history(node)
        .unwrap_or_default()
        .iter()
        .map(|(t, g)| (t.to_f64(), g.to_f64()))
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
    let mut panel = history_panel(sol, e.segment, &sol.end_section(e), Quantity::Force);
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
        let points = sol
            .body_energies(body)
            .iter()
            .map(|(t, e)| (t.to_f64(), e.to_f64()))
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
pub(super) mod tests {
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

    /// A linear map between an axis's values and pixels, read off its tick
    /// labels (shared by the figure tests of this module's siblings).
    #[derive(Debug, Clone, Copy)]
    pub(in crate::render::figure) struct Scale {
        v0: f64,
        p0: f64,
        /// Value units per pixel (negative on a y axis, pixels grow down).
        per_px: f64,
    }

    impl Scale {
        pub(in crate::render::figure) fn pixel(&self, v: f64) -> f64 {
            self.p0 + (v - self.v0) / self.per_px
        }

        pub(in crate::render::figure) fn value(&self, p: f64) -> f64 {
            self.v0 + (p - self.p0) * self.per_px
        }

        /// Whether `got` is the value `want` to within 1.5 pixels (two
        /// positions each rounded to a whole pixel).
        pub(in crate::render::figure) fn near(&self, got: f64, want: f64) -> bool {
            (got - want).abs() <= 1.5 * self.per_px.abs()
        }
    }

    /// An SVG's chart left of x = `right` pixels: its x and y scales, and
    /// the ends of its axis lines (`(left, right)` and `(bottom, top)`, in
    /// pixels). Tick labels are the texts that are numbers, centred under
    /// the x axis or right-aligned left of the y axis, each written at its
    /// tick's pixel; every tick must lie on the line through the first and
    /// the last, up to the rounding of the labels (a label that lost its
    /// sign does not). The scales are exact to a pixel only where the first
    /// and last labels are exact. The axis lines are the long, black,
    /// opaque two-point lines.
    pub(in crate::render::figure) fn chart(
        svg: &str,
        right: f64,
    ) -> (Scale, Scale, (f64, f64), (f64, f64)) {
        let doc = roxmltree::Document::parse(svg).expect("well-formed SVG");
        let num =
            |n: &roxmltree::Node, a: &str| -> f64 { n.attribute(a).unwrap().parse().unwrap() };
        let left_of = |n: &roxmltree::Node| n.attribute("x").is_none_or(|_| num(n, "x") < right);
        let ticks = |anchor: &str, coordinate: &str| -> Vec<(String, f64)> {
            doc.descendants()
                .filter(|n| n.has_tag_name("text") && n.attribute("text-anchor") == Some(anchor))
                .filter(left_of)
                .filter_map(|n| {
                    let text = n.text()?.trim().to_string();
                    text.parse::<f64>().ok()?;
                    Some((text, num(&n, coordinate)))
                })
                .collect()
        };
        let scale = |t: &[(String, f64)]| {
            assert!(t.len() >= 2, "ticks {t:?}");
            let v = |s: &str| s.parse::<f64>().unwrap();
            let (first, last) = (&t[0], &t[t.len() - 1]);
            let s = Scale {
                v0: v(&first.0),
                p0: first.1,
                per_px: (v(&last.0) - v(&first.0)) / (last.1 - first.1),
            };
            for (label, p) in t {
                // A label is its tick's value rounded to its decimals.
                let decimals = label.split_once('.').map_or(0, |(_, d)| d.len());
                let rounding = 0.5 * 10f64.powi(-(decimals as i32)) / s.per_px.abs();
                let off = s.pixel(v(label)) - p;
                assert!(
                    off.abs() <= 1.5 + 2.0 * rounding,
                    "tick {label} at {p} is {off} pixels off: {t:?}"
                );
            }
            s
        };
        let (mut x_axis, mut y_axis) = (None, None);
        for n in doc.descendants().filter(|n| {
            n.has_tag_name("polyline")
                && n.attribute("stroke") == Some("#000000")
                && n.attribute("opacity") == Some("1")
        }) {
            let p: Vec<(f64, f64)> = n
                .attribute("points")
                .unwrap()
                .split_whitespace()
                .map(|p| {
                    let (x, y) = p.split_once(',').unwrap();
                    (x.parse().unwrap(), y.parse().unwrap())
                })
                .collect();
            if let [a, b] = p[..]
                && a.0 < right
                && b.0 < right
            {
                if a.1 == b.1 && (b.0 - a.0).abs() > 50.0 {
                    x_axis = Some((a.0.min(b.0), a.0.max(b.0)));
                }
                if a.0 == b.0 && (b.1 - a.1).abs() > 50.0 {
                    y_axis = Some((a.1.max(b.1), a.1.min(b.1)));
                }
            }
        }
        (
            scale(&ticks("middle", "x")),
            scale(&ticks("end", "y")),
            x_axis.expect("an x axis line"),
            y_axis.expect("a y axis line"),
        )
    }

    /// What a one-panel plot shows: its axes' ranges (the values at the
    /// ends of the axis lines), its y tick labels, and the SVG.
    struct Drawn {
        x: Scale,
        y: Scale,
        x_range: (f64, f64),
        y_range: (f64, f64),
        y_labels: Vec<String>,
        /// The axis lines' ends in pixels, `(left, right)`, `(bottom, top)`.
        axis_pixels: ((f64, f64), (f64, f64)),
        svg: String,
    }

    impl Drawn {
        /// The polylines of width 2 in `colour` (the curves' runs and the
        /// legend's sample).
        fn curves(&self, colour: &str) -> usize {
            let doc = roxmltree::Document::parse(&self.svg).unwrap();
            doc.descendants()
                .filter(|n| {
                    n.has_tag_name("polyline")
                        && n.attribute("stroke") == Some(colour)
                        && n.attribute("stroke-width") == Some("2")
                })
                .count()
        }

        /// Whether the axes span `x` and `y`, to within 1.5 pixels.
        fn spans(&self, x: (f64, f64), y: (f64, f64)) -> bool {
            self.x.near(self.x_range.0, x.0)
                && self.x.near(self.x_range.1, x.1)
                && self.y.near(self.y_range.0, y.0)
                && self.y.near(self.y_range.1, y.1)
        }
    }

    fn drawn(panel: Panel) -> Drawn {
        let svg = panels_svg(&[panel], (900, 520)).unwrap();
        let (x, y, xa, ya) = chart(&svg, 900.0);
        let doc = roxmltree::Document::parse(&svg).unwrap();
        let y_labels = doc
            .descendants()
            .filter(|n| n.has_tag_name("text") && n.attribute("text-anchor") == Some("end"))
            .filter_map(|n| Some(n.text()?.trim().to_string()))
            .filter(|t| t.parse::<f64>().is_ok())
            .collect();
        Drawn {
            x,
            y,
            x_range: (x.value(xa.0), x.value(xa.1)),
            y_range: (y.value(ya.0), y.value(ya.1)),
            y_labels,
            axis_pixels: (xa, ya),
            svg,
        }
    }

    fn panel(series: Vec<Series>) -> Panel {
        Panel {
            title: "test".into(),
            x_desc: "x".into(),
            y_desc: "y".into(),
            series,
        }
    }

    /// Two curves, x from 1 to 3 and y from -10 to 20 (span 30): the y axis
    /// goes 6 % of the span below, to -10 - 1.8 = -11.8, and above by the
    /// legend's room, 12 % plus 8 % per curve: 20 + 0.28 × 30 = 28.4. A
    /// span of 30 (tens) gets labels with no decimals (one digit below the
    /// span's order, 10^0). The first curve is drawn in the first colour
    /// (33, 102, 172), the second in the second (178, 24, 43).
    #[test]
    fn a_panel_spans_its_curves_with_room_below_and_for_the_legend() {
        let d = drawn(panel(vec![
            Series {
                name: "a".into(),
                curve: Curve::Lines(vec![(1.0, -10.0), (3.0, 20.0)]),
            },
            Series {
                name: "b".into(),
                curve: Curve::Steps {
                    points: vec![(1.0, 10.0)],
                    end: 2.0,
                },
            },
        ]));
        assert!(
            d.spans((1.0, 3.0), (-11.8, 28.4)),
            "{:?} {:?}",
            d.x_range,
            d.y_range
        );
        assert!(
            d.y_labels.iter().all(|l| !l.contains('.')),
            "{:?}",
            d.y_labels
        );
        assert!(
            d.y_labels.iter().any(|l| l.starts_with('-')),
            "{:?}",
            d.y_labels
        );
        // Each curve and its legend sample, in its colour.
        assert_eq!(d.curves("#2166AC"), 2);
        assert_eq!(d.curves("#B2182B"), 2);
    }

    /// Nothing to draw: the unit square, and the legend's room for no
    /// curve (12 % of a span of 1) above: x 0 to 1, y -0.06 to 1.12.
    #[test]
    fn an_empty_panel_shows_the_unit_square() {
        let d = drawn(panel(vec![]));
        assert!(
            d.spans((0.0, 1.0), (-0.06, 1.12)),
            "{:?} {:?}",
            d.x_range,
            d.y_range
        );
    }

    /// A single point (5, 3): the x axis cannot be of width 0 and goes one
    /// unit on, 5 to 6; y goes from 0 (zero is always in view) to 3, with
    /// 6 % of 3 below and 20 % (one curve) above: -0.18 to 3.6.
    #[test]
    fn a_single_point_gets_a_unit_wide_axis_and_keeps_its_height() {
        let d = drawn(panel(vec![Series {
            name: "p".into(),
            curve: Curve::Lines(vec![(5.0, 3.0)]),
        }]));
        assert!(
            d.spans((5.0, 6.0), (-0.18, 3.6)),
            "{:?} {:?}",
            d.x_range,
            d.y_range
        );
    }

    /// A curve at 0 throughout has no height: the y axis takes a span of 1,
    /// from -0.06 to 0.2 (one curve), so the curve lies 0.06 / 0.26 of the
    /// way up the axis. (The tick labels, rounded to one decimal at a step
    /// of 0.05, cannot place it to a pixel: the curve's own height does.)
    #[test]
    fn a_flat_curve_at_zero_gets_a_unit_span() {
        let d = drawn(panel(vec![Series {
            name: "z".into(),
            curve: Curve::Lines(vec![(0.0, 0.0), (2.0, 0.0)]),
        }]));
        let doc = roxmltree::Document::parse(&d.svg).unwrap();
        let curve = doc
            .descendants()
            .find(|n| n.has_tag_name("polyline") && n.attribute("stroke") == Some("#2166AC"))
            .unwrap();
        let p = curve.attribute("points").unwrap();
        let y: f64 = p
            .split_whitespace()
            .next()
            .unwrap()
            .split_once(',')
            .unwrap()
            .1
            .parse()
            .unwrap();
        let (bottom, top) = d.axis_pixels.1;
        let up = (bottom - y) / (bottom - top);
        assert!(
            (up - 0.06 / 0.26).abs() <= 2.0 / (bottom - top),
            "the curve {up} of the way up"
        );
    }

    /// plotters sums its tick steps in floats, so the tick at 0 of an axis
    /// from -0.484 to 1.28 (data from -0.4 to 1) comes out as a tiny
    /// negative number, printed "-0.0" by the format alone: it is labelled
    /// "0.0", and the negative ticks keep their sign.
    #[test]
    fn a_tick_at_zero_is_never_negative_zero() {
        let d = drawn(panel(vec![Series {
            name: "s".into(),
            curve: Curve::Lines(vec![(0.0, -0.4), (1.0, 1.0)]),
        }]));
        assert!(d.y_labels.iter().any(|l| l == "0.0"), "{:?}", d.y_labels);
        assert!(d.y_labels.iter().any(|l| l == "-0.2"), "{:?}", d.y_labels);
        assert!(!d.y_labels.iter().any(|l| l == "-0.0"), "{:?}", d.y_labels);
    }

    pub(in crate::render::figure) fn q(s: &str) -> crate::number::BigRational {
        crate::number::parse_exact(s).unwrap()
    }

    pub(in crate::render::figure) fn solved(
        text: &str,
        until: &str,
    ) -> Solution<crate::number::BigRational> {
        let scene = crate::scene::Scene::from_toml_str(text, "test").unwrap();
        crate::engine::solve(
            &scene.network,
            "test",
            &crate::engine::SolveOptions::until(q(until)),
        )
        .unwrap()
    }

    /// A bar (L = E = c = 1, A = 2, so impedance E A / c = 2 and mass 2)
    /// at velocity 1, half a unit from a wall.
    pub(in crate::render::figure) const BAR_TO_WALL: &str = r#"
        [[segment]]
        name = "bar"
        length = "1"
        area = "2"
        velocity = "1"
        [[node]]
        name = "tail"
        kind = "free"
        ends = ["bar.left"]
        [[node]]
        name = "wall"
        kind = "barrier"
        ends = ["bar.right"]
        gap = "1/2"
    "#;

    /// The bar of `BAR_TO_WALL` until t = 3, by hand: it hits the wall at
    /// t = 1/2; the compression front (the bar at rest behind it) reaches
    /// the free tail at 3/2 and comes back as an unloading front that
    /// leaves the bar at velocity -1; it reaches the wall at 5/2, where the
    /// bar leaves. So the tail moves at 1 until 3/2, then at -1: its
    /// displacement goes through (0, 0), (3/2, 3/2), (3, 0), a line
    /// through its kinks, not steps. The gap, 1/2 - t, closes at 1/2,
    /// stays 0 to 5/2, then opens at 1: (0, 1/2), (1/2, 0), (5/2, 0),
    /// (3, 1/2).
    #[test]
    fn a_displacement_is_drawn_through_its_kinks_and_a_gap_through_its_changes() {
        let sol = solved(BAR_TO_WALL, "3");
        let bar = sol.network.find_segment("bar").unwrap();
        let p = history_panel(&sol, bar, &q("0"), Quantity::Displacement);
        assert_eq!(p.y_desc, "displacement u");
        match &p.series[0].curve {
            Curve::Lines(points) => {
                assert_eq!(points, &[(0.0, 0.0), (1.5, 1.5), (3.0, 0.0)]);
            }
            other => panic!("displacement drawn as {other:?}"),
        }
        let strain = history_panel(&sol, bar, &q("0"), Quantity::Strain);
        assert_eq!(strain.y_desc, "strain ε (compression < 0)");
        assert!(matches!(strain.series[0].curve, Curve::Steps { .. }));
        let wall = sol.network.find_node("wall").unwrap();
        match &gap_panel(&sol, wall).series[0].curve {
            Curve::Lines(points) => {
                assert_eq!(points, &[(0.0, 0.5), (0.5, 0.0), (2.5, 0.0), (3.0, 0.5)]);
            }
            other => panic!("gap drawn as {other:?}"),
        }
    }

    /// The seed's two bodies (the striker rod1, and rod2 welded to rod3)
    /// each have a curve, and their total a third.
    #[test]
    fn two_bodies_have_a_curve_each_and_a_total() {
        let scene = crate::scene::Scene::seed_example_1();
        let sol: Solution<crate::number::BigRational> = crate::engine::solve(
            &scene.network,
            "seed",
            &crate::engine::SolveOptions::until(q("1")),
        )
        .unwrap();
        let names: Vec<String> = energy_panel(&sol)
            .series
            .into_iter()
            .map(|s| s.name)
            .collect();
        assert_eq!(names, ["rod1", "rod2+rod3", "total"]);
    }

    /// One body: its energy alone, no total; the wall is elastic, so it
    /// keeps its 1/2 m v^2 = 1 throughout, drawn through the changes at
    /// the wall (1/2 and 5/2) and ending once at the horizon, 3.
    #[test]
    fn one_body_has_one_energy_curve_ending_at_the_horizon() {
        let sol = solved(BAR_TO_WALL, "3");
        let p = energy_panel(&sol);
        assert_eq!(p.series.len(), 1);
        match &p.series[0].curve {
            Curve::Lines(points) => {
                assert_eq!(points, &[(0.0, 1.0), (0.5, 1.0), (2.5, 1.0), (3.0, 1.0)]);
            }
            other => panic!("energy drawn as {other:?}"),
        }
    }

    /// Two bars on one line, 1 apart: `a` (length 1, velocity 1) from 0 to
    /// 1, `b` (length 2, at rest) from 2 to 4. At t = 1/2 the gap has not
    /// closed (1 - 1/2 > 0): the velocity is 1 on [0, 1] and 0 on [2, 4],
    /// the strain 0 on both.
    #[test]
    fn a_profile_places_each_segment_at_its_offset() {
        let sol = solved(
            r#"
            [[segment]]
            name = "a"
            length = "1"
            area = "1"
            velocity = "1"
            [[segment]]
            name = "b"
            length = "2"
            area = "1"
            [[node]]
            name = "fa"
            kind = "free"
            ends = ["a.left"]
            [[node]]
            name = "c"
            kind = "contact"
            ends = ["a.right", "b.left"]
            gap = "1"
            [[node]]
            name = "fb"
            kind = "free"
            ends = ["b.right"]
            "#,
            "2",
        );
        let panels = profile_panels(&sol, &q("1/2"));
        let pieces = |k: usize| match &panels[k].series[0].curve {
            Curve::Pieces(p) => p.clone(),
            other => panic!("profile drawn as {other:?}"),
        };
        assert_eq!(pieces(0), [(0.0, 1.0, 1.0), (2.0, 4.0, 0.0)]);
        assert_eq!(pieces(1), [(0.0, 1.0, 0.0), (2.0, 4.0, 0.0)]);
        // The gap closes at t = 1; the impedances are equal, so both sides
        // take velocity 1/2 and strain -1/2 behind fronts that leave the
        // contact at c = 1. At t = 3/2 they are half-way into `a` (at 1/2)
        // and into `b` (at 2 + 1/2 on the line).
        let panels = profile_panels(&sol, &q("3/2"));
        let pieces = |k: usize| match &panels[k].series[0].curve {
            Curve::Pieces(p) => p.clone(),
            other => panic!("profile drawn as {other:?}"),
        };
        assert_eq!(
            pieces(0),
            [
                (0.0, 0.5, 1.0),
                (0.5, 1.0, 0.5),
                (2.0, 2.5, 0.5),
                (2.5, 4.0, 0.0)
            ]
        );
        assert_eq!(
            pieces(1),
            [
                (0.0, 0.5, 0.0),
                (0.5, 1.0, -0.5),
                (2.0, 2.5, -0.5),
                (2.5, 4.0, 0.0)
            ]
        );
    }

    /// Pieces meet where their exact ends coincide, which their rounded
    /// positions may miss by a rounding: near 10^6 a difference of 10^-7
    /// is within the margin (10^-12 of the position) and the pieces join
    /// in one run; a difference of 10^-5 is not.
    #[test]
    fn pieces_touching_up_to_rounding_at_large_positions_join() {
        let a = 1.0e6;
        let c = Curve::Pieces(vec![
            (0.0, a, 1.0),
            (a + 1e-7, 2.0e6, 2.0),
            (2.0e6 + 1e-5, 3.0e6, 0.0),
        ]);
        let runs = c.runs();
        assert_eq!(runs.len(), 2, "{runs:?}");
        assert_eq!(runs[0].len(), 4);
    }
}
