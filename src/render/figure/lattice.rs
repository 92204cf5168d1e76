//! The characteristics diagram (the seed's Fig. 2): x across the segments,
//! t up; every state domain filled by its strain on a diverging scale,
//! every front as a thin line (the domains' edges), the segment ends, and
//! the collisions (filled squares) and separations (open circles) of every
//! contact and barrier.

use num_rational::BigRational;
use plotters::element::DashedPathElement;
use plotters::prelude::*;

use crate::network::{End, Side};
use crate::number::Number;
use crate::results::{
    Domain, DrawnDomain, Quantity, Solution, TransitionKind, bodies, domain_label,
};

use super::{FigureError, Placement, clip_to_window, diverging, f64_of};

/// What the diagram shows.
#[derive(Debug, Clone)]
#[non_exhaustive]
pub struct LatticeOptions {
    /// The start of the time window (default: `0`).
    pub from: Option<BigRational>,
    /// The end of the time window (default: the solution's `until`).
    pub until: Option<BigRational>,
    /// Write each domain's label (I0, II3, …) at its centre.
    pub labels: bool,
    /// Draw the path `x + u(t)` of every segment end (exact, piecewise
    /// linear): how the bodies move, and the gaps opening and closing.
    pub displacements: bool,
    /// Draw the path `x + D(t)` of every segment end moved by its body's
    /// rigid displacement (P-082): where the bodies would be if rigid.
    pub rigid: bool,
    /// Pixels.
    pub size: (u32, u32),
}

impl Default for LatticeOptions {
    fn default() -> Self {
        LatticeOptions {
            from: None,
            until: None,
            labels: false,
            displacements: false,
            rigid: false,
            size: (1000, 760),
        }
    }
}

impl LatticeOptions {
    /// Only the window `from <= t <= until` of the diagram.
    ///
    /// ```
    /// use exactwave::number::parse_exact;
    /// use exactwave::render::figure::lattice::LatticeOptions;
    /// let q = |s: &str| parse_exact(s).unwrap();
    /// let opts = LatticeOptions::default().window(Some(q("1")), Some(q("2"))).with_labels();
    /// assert!(opts.labels && opts.until == Some(q("2")));
    /// ```
    pub fn window(mut self, from: Option<BigRational>, until: Option<BigRational>) -> Self {
        (self.from, self.until) = (from, until);
        self
    }

    /// With each domain's label.
    pub fn with_labels(mut self) -> Self {
        self.labels = true;
        self
    }

    /// With the paths of the segment ends, and with `rigid` their rigid
    /// motions too.
    pub fn with_paths(mut self, rigid: bool) -> Self {
        self.displacements = true;
        self.rigid = rigid;
        self
    }

    /// Of `width × height` pixels.
    pub fn with_size(mut self, width: u32, height: u32) -> Self {
        self.size = (width, height);
        self
    }
}

const FRONT: RGBAColor = RGBAColor(20, 20, 20, 0.45);
const BOUNDARY: RGBColor = RGBColor(90, 90, 90);
const PATH: RGBColor = RGBColor(0, 130, 60);
const RIGID: RGBColor = RGBColor(120, 60, 160);

/// The diagram as an SVG document.
pub fn lattice_svg<T: Number>(
    sol: &Solution<T>,
    opts: &LatticeOptions,
) -> Result<String, FigureError> {
    let net = &sol.network;
    let place = Placement::of(net);
    let from = T::from_rational(&opts.from.clone().unwrap_or_default());
    let to = match &opts.until {
        Some(u) if T::from_rational(u).total_cmp(&sol.until).is_lt() => T::from_rational(u),
        _ => sol.until.clone(),
    };
    let (t0, t1) = (from.to_f64(), to.to_f64());
    let t1 = if t1 > t0 { t1 } else { t0 + 1e-9 };
    let paths = if opts.displacements {
        end_paths(sol, &place, &from, &to)
    } else {
        Vec::new()
    };
    let rigid = if opts.rigid {
        rigid_paths(sol, &place, t0, t1)
    } else {
        Vec::new()
    };
    let xs = paths.iter().chain(&rigid).flatten().map(|p| p.0);
    let (x_lo, x_hi) = xs.fold((0.0f64, place.width), |(lo, hi), x| (lo.min(x), hi.max(x)));
    // Whether a domain meets the window, by its rounded time span.
    let shown = |d: &DrawnDomain| {
        let (lo, hi) = d
            .vertices
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
                (lo.min(p.1), hi.max(p.1))
            });
        hi > t0 && lo < t1
    };
    // The domains of each segment, indexed once for both passes; without
    // labels they are drawn from their rounded polygons (P-009-drawn).
    let indices: Vec<_> = net.segment_ids().map(|s| sol.segment_domains(s)).collect();

    // First pass: the colour scale's range over the domains shown.
    let mut max = 0.0f64;
    let mut count = 0usize;
    for index in &indices {
        let c = sol.constants(index.segment()).wave_speed.to_f64();
        index.for_each_drawn(|d| {
            if shown(&d) {
                max = max.max(d.strain(c).abs());
                count += 1;
            }
        });
    }
    // Fronts fade as they crowd, so that the domains' colours still show
    // with thousands of them. Each front is one line, where two domains'
    // outlines used to draw it twice: `1 - (1 - a)^2` keeps the look.
    let fade = (0.45 * (400.0 / count.max(1) as f64).sqrt()).clamp(0.06, 0.45);
    let front = RGBColor(20, 20, 20).mix(1.0 - (1.0 - fade) * (1.0 - fade));

    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, opts.size).into_drawing_area();
        root.fill(&WHITE)?;
        let (main, bar) = root.split_horizontally(opts.size.0.saturating_sub(190));
        let pad = 0.02 * (x_hi - x_lo);
        let mut chart = ChartBuilder::on(&main)
            .caption(
                format!("Characteristics diagram — {}", sol.scene),
                ("sans-serif", 22),
            )
            .margin(12)
            .x_label_area_size(46)
            .y_label_area_size(56)
            .build_cartesian_2d(x_lo - pad..x_hi + pad, t0..t1)?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc(place.axis_label())
            .y_desc("t")
            .axis_desc_style(("sans-serif", 16))
            .draw()?;

        // Domains, filled, then their edges: the fronts, one line each.
        for index in &indices {
            let s = index.segment();
            let off = place.offsets[s.index()];
            let c = sol.constants(s).wave_speed.to_f64();
            let mut draw = |label: Option<String>, d: DrawnDomain| {
                if !shown(&d) {
                    return Ok::<(), FigureError>(());
                }
                let pts: Vec<(f64, f64)> = d.vertices.iter().map(|(x, t)| (off + x, *t)).collect();
                let poly = clip_to_window(&pts, t0, t1);
                if poly.len() < 3 {
                    return Ok(());
                }
                let colour = diverging(d.strain(c), max);
                chart.draw_series([Polygon::new(poly.clone(), colour.filled())])?;
                if let Some(label) = label {
                    let n = poly.len() as f64;
                    let cx = poly.iter().map(|p| p.0).sum::<f64>() / n;
                    let ct = poly.iter().map(|p| p.1).sum::<f64>() / n;
                    let style = ("sans-serif", 11).into_font().color(&BLACK).pos(
                        plotters::style::text_anchor::Pos::new(
                            plotters::style::text_anchor::HPos::Center,
                            plotters::style::text_anchor::VPos::Center,
                        ),
                    );
                    chart.draw_series([Text::new(label, (cx, ct), style)])?;
                }
                Ok(())
            };
            if opts.labels {
                // The labels number the domains in time order, exactly.
                for (k, d) in sol.domains_in_time_order(s).into_iter().enumerate() {
                    draw(Some(domain_label(s, k)), drawn(&d))?;
                }
            } else {
                let mut failure = None;
                index.for_each_drawn(|d| {
                    if failure.is_none()
                        && let Err(e) = draw(None, d)
                    {
                        failure = Some(e);
                    }
                });
                if let Some(e) = failure {
                    return Err(e);
                }
            }
        }

        chart.draw_series(
            fronts(sol, &place, (t0, t1))
                .into_iter()
                .map(|line| PathElement::new(line, front.stroke_width(1))),
        )?;

        // Segment ends.
        let mut ends: Vec<f64> = Vec::new();
        for (s, seg) in net.segments() {
            let off = place.offsets[s.index()];
            ends.push(off);
            ends.push(off + f64_of(&seg.length));
        }
        ends.sort_by(f64::total_cmp);
        ends.dedup();
        chart.draw_series(
            ends.iter()
                .map(|x| PathElement::new(vec![(*x, t0), (*x, t1)], BOUNDARY.stroke_width(2))),
        )?;

        // Segment names along the top.
        let name_font = ("sans-serif", 14).into_font().color(&BLACK).pos(
            plotters::style::text_anchor::Pos::new(
                plotters::style::text_anchor::HPos::Center,
                plotters::style::text_anchor::VPos::Top,
            ),
        );
        chart.draw_series(net.segments().map(|(s, seg)| {
            let mid = place.offsets[s.index()] + f64_of(&seg.length) / 2.0;
            Text::new(seg.name.clone(), (mid, t1), name_font.clone())
        }))?;

        for path in &paths {
            chart.draw_series([PathElement::new(path.clone(), PATH.stroke_width(2))])?;
        }
        for path in &rigid {
            chart.draw_series([DashedPathElement::new(
                path.clone(),
                6,
                4,
                RIGID.stroke_width(2),
            )])?;
        }

        // Collisions and separations, at each end of the constraint.
        let mut collisions = Vec::new();
        let mut separations = Vec::new();
        for tr in &sol.transitions {
            let t = tr.time.to_f64();
            if t < t0 || t > t1 {
                continue;
            }
            for e in &net.node(tr.node).ends {
                let p = (end_x(sol, &place, e), t);
                match tr.kind {
                    TransitionKind::Collision => collisions.push(p),
                    TransitionKind::Separation => separations.push(p),
                }
            }
        }
        chart.draw_series(
            collisions
                .iter()
                .map(|p| EmptyElement::at(*p) + Rectangle::new([(-5, -5), (5, 5)], BLACK.filled())),
        )?;
        chart.draw_series(separations.iter().map(|p| {
            EmptyElement::at(*p)
                + Circle::new((0, 0), 5, WHITE.filled())
                + Circle::new((0, 0), 5, BLACK.stroke_width(2))
        }))?;

        let legend_height = 150;
        let (bar_area, legend_area) =
            bar.split_vertically(opts.size.1.saturating_sub(legend_height));
        colour_bar(&bar_area, max)?;
        legend(&legend_area, opts.displacements, opts.rigid)?;
        root.present()?;
    }
    Ok(svg)
}

/// Every front as drawn: the characteristic it travels along its segment,
/// from its emission at one end to its arrival at the other, within the
/// window and the run (`0 <= t <= until`); its ends rounded. A line's
/// emissions are at distinct instants (a node decides once per instant,
/// P-000), so no two lines coincide. These are the domains' edges inside
/// the strip, one line per front where the domains' outlines are one per
/// domain (P-009-drawn).
fn fronts<T: Number>(
    sol: &Solution<T>,
    place: &Placement,
    (t0, t1): (f64, f64),
) -> Vec<Vec<(f64, f64)>> {
    let (lo, hi) = (t0.max(0.0), t1.min(sol.until.to_f64()));
    let mut out = Vec::new();
    for s in sol.network.segment_ids() {
        let k = sol.constants(s);
        let (off, len) = (place.offsets[s.index()], k.length.to_f64());
        let (tau, c) = (k.tau.to_f64(), k.wave_speed.to_f64());
        for (line, from_left) in [(sol.f_line(s), true), (sol.phi_line(s), false)] {
            for (e, _) in &line.emissions {
                let e = e.to_f64();
                let (a, b) = (e.max(lo), (e + tau).min(hi));
                if b <= a {
                    continue;
                }
                // Travelled `c (t - e)` from the emitting end.
                let x = |t: f64| {
                    let d = (c * (t - e)).clamp(0.0, len);
                    off + if from_left { d } else { len - d }
                };
                out.push(vec![(x(a), a), (x(b), b)]);
            }
        }
    }
    out
}

/// An exact domain as drawn: its vertices and waves rounded.
fn drawn<T: Number>(d: &Domain<T>) -> DrawnDomain {
    DrawnDomain {
        f_piece: d.f_piece,
        phi_piece: d.phi_piece,
        f: d.f.to_f64(),
        phi: d.phi.to_f64(),
        vertices: d
            .vertices
            .iter()
            .map(|(x, t)| (x.to_f64(), t.to_f64()))
            .collect(),
    }
}

/// The path `(x + u(t), t)` of every segment end over the window: exact
/// breakpoints (the kinks of the displacement), then floats for drawing.
fn end_paths<T: Number>(
    sol: &Solution<T>,
    place: &Placement,
    from: &T,
    to: &T,
) -> Vec<Vec<(f64, f64)>> {
    let mut out = Vec::new();
    for (s, seg) in sol.network.segments() {
        let off = place.offsets[s.index()];
        for x in [T::zero(), T::from_rational(&seg.length)] {
            let at = |t: &T| {
                let u = sol.state_at(s, &x, t).displacement;
                (off + x.to_f64() + u.to_f64(), t.to_f64())
            };
            let mut pts = vec![at(from)];
            pts.extend(
                sol.section_history(s, &x, Quantity::Displacement)
                    .iter()
                    .filter(|st| st.t.total_cmp(from).is_gt() && st.t.total_cmp(to).is_lt())
                    .map(|st| (off + x.to_f64() + st.value.to_f64(), st.t.to_f64())),
            );
            pts.push(at(to));
            out.push(pts);
        }
    }
    out
}

/// The path `(x + D(t), t)` of every segment end, `D` its body's rigid
/// displacement: exact at the breakpoints of the rigid motion, and drawn
/// through eight points of each quadratic piece in between.
fn rigid_paths<T: Number>(
    sol: &Solution<T>,
    place: &Placement,
    t0: f64,
    t1: f64,
) -> Vec<Vec<(f64, f64)>> {
    let mut out = Vec::new();
    for body in bodies(&sol.network) {
        let motion: Vec<(f64, f64, f64)> = sol
            .rigid_motion(&body)
            .iter()
            .map(|(t, d, p)| (t.to_f64(), d.to_f64(), p.to_f64()))
            .collect();
        let mass = sol.body_state(&body, &T::zero()).mass.to_f64();
        let mut curve: Vec<(f64, f64)> = Vec::new();
        for w in motion.windows(2) {
            let ((ta, da, pa), (tb, _, pb)) = (w[0], w[1]);
            let span = tb - ta;
            for k in 0..8 {
                let s = span * k as f64 / 8.0;
                let d = if body.fixed {
                    0.0
                } else {
                    da + (pa * s + (pb - pa) * s * s / (2.0 * span)) / mass
                };
                curve.push((d, ta + s));
            }
        }
        if let Some(&(t, d, _)) = motion.last() {
            curve.push((d, t));
        }
        curve.retain(|&(_, t)| t >= t0 && t <= t1);
        for &s in &body.segments {
            let off = place.offsets[s.index()];
            for x in [off, off + sol.constants(s).length.to_f64()] {
                out.push(curve.iter().map(|&(d, t)| (x + d, t)).collect());
            }
        }
    }
    out
}

/// Where a segment end is drawn.
fn end_x<T: Number>(sol: &Solution<T>, place: &Placement, e: &End) -> f64 {
    let off = place.offsets[e.segment.index()];
    match e.side {
        Side::Left => off,
        Side::Right => off + sol.constants(e.segment).length.to_f64(),
    }
}

/// The strain legend: the diverging scale from `-max` to `max`.
fn colour_bar<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    max: f64,
) -> Result<(), FigureError>
where
    DB::ErrorType: 'static,
{
    let m = if max > 0.0 { max } else { 1.0 };
    let mut chart = ChartBuilder::on(area)
        .caption("strain ε", ("sans-serif", 18))
        .margin_top(30)
        .margin_bottom(10)
        .margin_left(10)
        .margin_right(90)
        .set_label_area_size(LabelAreaPosition::Right, 70)
        .build_cartesian_2d(0.0..1.0, -m..m)?;
    chart
        .configure_mesh()
        .disable_mesh()
        .disable_x_axis()
        .disable_y_axis()
        .draw()?;
    // Ticks on the right: plotters draws the secondary axis there.
    let mut chart = chart.set_secondary_coord(0.0..1.0, -m..m);
    chart
        .configure_secondary_axes()
        .y_labels(9)
        .label_style(("sans-serif", 13))
        .y_label_formatter(&|v| format!("{v:.3}"))
        .draw()?;
    let n = 120;
    chart.draw_series((0..n).map(|i| {
        let a = -m + 2.0 * m * i as f64 / n as f64;
        let b = -m + 2.0 * m * (i + 1) as f64 / n as f64;
        Rectangle::new([(0.0, a), (1.0, b)], diverging((a + b) / 2.0, m).filled())
    }))?;
    Ok(())
}

/// The markers and lines, explained.
fn legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    displacements: bool,
    rigid: bool,
) -> Result<(), FigureError>
where
    DB::ErrorType: 'static,
{
    let font = ("sans-serif", 14).into_font();
    let row = |i: i32| 12 + 24 * i;
    let x = 14;
    area.draw(&PathElement::new(
        vec![(x - 8, row(0)), (x + 8, row(0))],
        FRONT.stroke_width(1),
    ))?;
    area.draw(&PathElement::new(
        vec![(x, row(1) - 8), (x, row(1) + 8)],
        BOUNDARY.stroke_width(2),
    ))?;
    area.draw(&Rectangle::new(
        [(x - 5, row(2) - 5), (x + 5, row(2) + 5)],
        BLACK.filled(),
    ))?;
    area.draw(&Circle::new((x, row(3)), 5, BLACK.stroke_width(2)))?;
    let mut texts = vec!["front", "segment end", "collision", "separation"];
    if displacements {
        area.draw(&PathElement::new(
            vec![(x - 8, row(4)), (x + 8, row(4))],
            PATH.stroke_width(2),
        ))?;
        texts.push("end path x + u(t)");
    }
    if rigid {
        let y = row(texts.len() as i32);
        area.draw(&DashedPathElement::new(
            vec![(x - 8, y), (x + 8, y)],
            4,
            3,
            RIGID.stroke_width(2),
        ))?;
        texts.push("rigid motion x + D(t)");
    }
    for (i, t) in texts.iter().enumerate() {
        area.draw(&Text::new(*t, (x + 16, row(i as i32) - 7), font.clone()))?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::engine::{SolveOptions, solve};
    use crate::number::parse_exact;
    use crate::render::figure::plot::tests::{Scale, chart};

    fn q(s: &str) -> BigRational {
        parse_exact(s).unwrap()
    }

    fn example_1(until: &str) -> Solution<BigRational> {
        let scene = crate::scene::Scene::seed_example_1();
        solve(&scene.network, "seed", &SolveOptions::until(q(until))).unwrap()
    }

    /// The main chart's area ends 190 pixels before the right edge (the
    /// colour bar and legend are there).
    fn main_chart(svg: &str, opts: &LatticeOptions) -> (Scale, Scale, (f64, f64), (f64, f64)) {
        chart(svg, f64::from(opts.size.0 - 190))
    }

    fn points(n: &roxmltree::Node) -> Vec<(f64, f64)> {
        n.attribute("points")
            .unwrap()
            .split_whitespace()
            .map(|p| {
                let (x, y) = p.split_once(',').unwrap();
                (x.parse().unwrap(), y.parse().unwrap())
            })
            .collect()
    }

    /// The seed's line is 1 long: the x axis goes 2 % of that beyond each
    /// end, -0.02 to 1.02. A window asked to end after the horizon (10 >
    /// 6) ends at the horizon: t from 0 to 6.
    #[test]
    fn the_axes_span_the_line_with_a_margin_and_the_window_stops_at_the_horizon() {
        let sol = example_1("6");
        let opts = LatticeOptions::default().window(Some(q("0")), Some(q("10")));
        let svg = lattice_svg(&sol, &opts).unwrap();
        let (x, t, xa, ta) = main_chart(&svg, &opts);
        let (x_range, t_range) = (
            (x.value(xa.0), x.value(xa.1)),
            (t.value(ta.0), t.value(ta.1)),
        );
        assert!(
            x.near(x_range.0, -0.02) && x.near(x_range.1, 1.02),
            "{x_range:?}"
        );
        assert!(
            t.near(t_range.0, 0.0) && t.near(t_range.1, 6.0),
            "{t_range:?}"
        );
    }

    /// A window of one instant, t = 1, still shows the domains alive then
    /// (a sliver 1e-9 high): those whose time span holds 1, ending after it.
    #[test]
    fn a_window_of_one_instant_draws_the_domains_alive_then() {
        let sol = example_1("6");
        let opts = LatticeOptions::default().window(Some(q("1")), Some(q("1")));
        let svg = lattice_svg(&sol, &opts).unwrap();
        let doc = roxmltree::Document::parse(&svg).unwrap();
        let alive: usize = sol
            .network
            .segment_ids()
            .map(|s| {
                sol.domains(s)
                    .iter()
                    .filter(|d| {
                        let (lo, hi) = d.time_span();
                        lo <= q("1") && hi > q("1")
                    })
                    .count()
            })
            .sum();
        assert!(alive > 0);
        let drawn = doc
            .descendants()
            .filter(|n| n.has_tag_name("polygon"))
            .count();
        assert_eq!(drawn, alive);
    }

    /// Fronts are drawn at opacity 0.45 up to 400 domains, and fade as
    /// `0.45 × sqrt(400 / n)` beyond (down to 0.06).
    #[test]
    fn fronts_fade_as_they_crowd() {
        let sol = example_1("10");
        let n: usize = sol.network.segment_ids().map(|s| sol.domain_count(s)).sum();
        assert!(n > 400, "{n} domains");
        let fade = 0.45 * (400.0 / n as f64).sqrt();
        let want = 1.0 - (1.0 - fade) * (1.0 - fade);
        let svg = lattice_svg(&sol, &LatticeOptions::default()).unwrap();
        let doc = roxmltree::Document::parse(&svg).unwrap();
        let fronts: Vec<f64> = doc
            .descendants()
            .filter(|n| n.has_tag_name("polyline") && n.attribute("stroke") == Some("#141414"))
            .map(|n| n.attribute("opacity").unwrap().parse().unwrap())
            .collect();
        // One line per front, and the legend's sample.
        let lines = front_count(&sol);
        assert_eq!(fronts.len(), lines + 1);
        for o in &fronts[..lines] {
            assert!((o - want).abs() < 1e-9, "opacity {o}, want {want}");
        }
    }

    /// The fronts a diagram of the whole run draws: the emissions before
    /// `until`.
    pub(crate) fn front_count(sol: &Solution<BigRational>) -> usize {
        let before = |l: &crate::results::History<BigRational>| {
            l.emissions.iter().filter(|(e, _)| *e < sol.until).count()
        };
        sol.lines.iter().map(before).sum()
    }

    /// Each front is drawn once, from its emission at one end to its
    /// arrival at the other (or to the horizon): in the seed's Example 1
    /// to t = 1 the striker's contact end emits at t = 0, and that front
    /// reaches the striker's free left end (x = 0) at tau = 1/5.
    #[test]
    fn each_front_is_one_line_from_its_emission_to_its_arrival() {
        let sol = example_1("1");
        let opts = LatticeOptions::default();
        let svg = lattice_svg(&sol, &opts).unwrap();
        let (x, t, _, _) = main_chart(&svg, &opts);
        let doc = roxmltree::Document::parse(&svg).unwrap();
        let lines: Vec<Vec<(f64, f64)>> = doc
            .descendants()
            .filter(|n| n.has_tag_name("polyline") && n.attribute("stroke") == Some("#141414"))
            .map(|n| points(&n))
            // Not the legend's sample, right of the chart.
            .filter(|p| p.iter().all(|q| q.0 < 810.0))
            .collect();
        assert_eq!(lines.len(), front_count(&sol));
        let near =
            |p: (f64, f64), q: (f64, f64)| (p.0 - q.0).abs() <= 1.5 && (p.1 - q.1).abs() <= 1.5;
        // The striker's free end reflects it at 1/5: a front from x = 0 at
        // t = 1/5 back to the contact end at 2/5.
        for (from, to) in [
            ((x.pixel(0.2), t.pixel(0.0)), (x.pixel(0.0), t.pixel(0.2))),
            ((x.pixel(0.0), t.pixel(0.2)), (x.pixel(0.2), t.pixel(0.4))),
        ] {
            assert!(
                lines.iter().any(|l| near(l[0], from) && near(l[1], to)),
                "no front from {from:?} to {to:?} in {lines:?}"
            );
        }
    }

    /// Each domain lies within its segment (rod1 on [0, 0.2], rod2 on
    /// [0.2, 0.6], rod3 on [0.6, 1] of the line), the domains together
    /// cover the line from 0 to 1, and each label sits inside its domain
    /// (at the mean of its vertices).
    #[test]
    fn domains_lie_within_their_segments_and_labels_within_their_domains() {
        let sol = example_1("2");
        let opts = LatticeOptions::default().with_labels();
        let svg = lattice_svg(&sol, &opts).unwrap();
        let (x, _, _, _) = main_chart(&svg, &opts);
        let doc = roxmltree::Document::parse(&svg).unwrap();
        let spans = [(0.0, 0.2), (0.2, 0.6), (0.6, 1.0)].map(|(a, b)| (x.pixel(a), x.pixel(b)));
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        let mut last_box = None;
        let mut labels = 0;
        for n in doc.descendants() {
            if n.has_tag_name("polygon") {
                let p = points(&n);
                let xs = p.iter().map(|p| p.0);
                let (a, b) = (
                    xs.clone().fold(f64::INFINITY, f64::min),
                    xs.fold(f64::NEG_INFINITY, f64::max),
                );
                let ts = p.iter().map(|p| p.1);
                let (c, d) = (
                    ts.clone().fold(f64::INFINITY, f64::min),
                    ts.fold(f64::NEG_INFINITY, f64::max),
                );
                assert!(
                    spans.iter().any(|s| a >= s.0 - 1.5 && b <= s.1 + 1.5),
                    "domain from {a} to {b} px, segments {spans:?}"
                );
                (lo, hi) = (lo.min(a), hi.max(b));
                last_box = Some((a, b, c, d));
            }
            if n.has_tag_name("text") && n.text().is_some_and(|t| t.trim().starts_with('I')) {
                let (a, b, c, d) = last_box.expect("a label after its domain");
                let (lx, ly): (f64, f64) = (
                    n.attribute("x").unwrap().parse().unwrap(),
                    n.attribute("y").unwrap().parse().unwrap(),
                );
                assert!(
                    lx >= a - 1.0 && lx <= b + 1.0 && ly >= c - 1.0 && ly <= d + 1.0,
                    "label {:?} at ({lx}, {ly}) outside {:?}",
                    n.text(),
                    (a, b, c, d)
                );
                labels += 1;
            }
        }
        assert!(labels > 0);
        assert!(
            (lo - spans[0].0).abs() <= 1.5 && (hi - spans[2].1).abs() <= 1.5,
            "{lo} {hi}"
        );
    }

    /// Each domain is filled by its strain on the diverging scale of the
    /// largest |strain| shown (the chain: wave speeds 1 and 2): the fills, in drawing order (segments in
    /// scene order, each segment's domains in index order), are those of
    /// the exact strains rounded, with and without labels.
    #[test]
    fn each_domain_is_filled_by_its_strain() {
        // Two wave speeds, 1 and 2: the strain is `(phi - f) / c`.
        let chain = crate::results::fixtures::example_scene::<BigRational>(
            "chain-of-three-bodies.toml",
            "3",
        );
        // A bar at 4 into a wall, c = 2: strains of magnitude 2, past c.
        let fast = crate::scene::Scene::from_toml_str(
            "[[segment]]\nname = \"bar\"\nlength = \"1\"\narea = \"1\"\nmodulus = \"4\"\n\
             wave_speed = \"2\"\nvelocity = \"4\"\n[[node]]\nname = \"wall\"\n\
             kind = \"barrier\"\nends = [\"bar.right\"]\n[[node]]\nname = \"tail\"\nkind = \"free\"\n\
             ends = [\"bar.left\"]\n",
            "fast bar",
        )
        .unwrap()
        .solve::<BigRational>(&SolveOptions::until(q("1")))
        .unwrap();
        fills_are_the_strains(&chain);
        fills_are_the_strains(&fast);
    }

    fn fills_are_the_strains(sol: &Solution<BigRational>) {
        let strains: Vec<f64> = sol
            .network
            .segment_ids()
            .flat_map(|s| {
                let c = sol.constants(s).wave_speed.clone();
                sol.domains(s)
                    .into_iter()
                    .map(move |d| d.strain(&c).to_f64())
            })
            .collect();
        let max = strains.iter().fold(0.0f64, |m, e| m.max(e.abs()));
        let fill = |e: f64| {
            let c = diverging(e, max);
            format!("#{:02X}{:02X}{:02X}", c.0, c.1, c.2)
        };
        let want: Vec<String> = strains.iter().map(|&e| fill(e)).collect();
        let fills = |opts: &LatticeOptions| -> Vec<String> {
            let svg = lattice_svg(sol, opts).unwrap();
            let doc = roxmltree::Document::parse(&svg).unwrap();
            doc.descendants()
                .filter(|n| n.has_tag_name("polygon"))
                .map(|n| n.attribute("fill").unwrap().to_string())
                .collect()
        };
        assert_eq!(fills(&LatticeOptions::default()), want);
        // With labels the domains come in time order: the same fills.
        let mut labelled = fills(&LatticeOptions::default().with_labels());
        let mut sorted = want.clone();
        labelled.sort();
        sorted.sort();
        assert_eq!(labelled, sorted);
    }

    /// The segment ends of the seed's line, 0, 0.2, 0.6 and 1, each one
    /// line from the bottom to the top; the names at the segments' middles,
    /// 0.1, 0.4 and 0.8.
    #[test]
    fn segment_ends_and_names_are_drawn_at_their_places() {
        let sol = example_1("2");
        let opts = LatticeOptions::default();
        let svg = lattice_svg(&sol, &opts).unwrap();
        let (x, _, _, _) = main_chart(&svg, &opts);
        let doc = roxmltree::Document::parse(&svg).unwrap();
        let mut ends: Vec<f64> = doc
            .descendants()
            .filter(|n| n.has_tag_name("polyline") && n.attribute("stroke") == Some("#5A5A5A"))
            .map(|n| points(&n))
            .filter(|p| p.len() == 2 && p[0].0 == p[1].0 && (p[0].1 - p[1].1).abs() > 50.0)
            .map(|p| p[0].0)
            .collect();
        // rod2's right end, 0.2 + 0.4 in floats, is 0.6000000000000001 and
        // rod3's left end 0.6: both are drawn, on the same pixel.
        ends.dedup();
        assert_eq!(ends.len(), 4, "{ends:?}");
        for (got, want) in ends.iter().zip([0.0, 0.2, 0.6, 1.0]) {
            assert!(
                (got - x.pixel(want)).abs() <= 1.5,
                "end at {got}, want {want}"
            );
        }
        for (name, mid) in [("rod1", 0.1), ("rod2", 0.4), ("rod3", 0.8)] {
            let text = doc
                .descendants()
                .find(|n| n.has_tag_name("text") && n.text().map(str::trim) == Some(name))
                .unwrap_or_else(|| panic!("no name {name}"));
            let at: f64 = text.attribute("x").unwrap().parse().unwrap();
            assert!((at - x.pixel(mid)).abs() <= 1.5, "{name} at {at}");
        }
    }

    /// A window from one transition to another shows the markers of both
    /// (and of those between): one per end of the constraint, plus the
    /// legend's sample of each kind.
    #[test]
    fn markers_at_the_window_edges_are_drawn() {
        let sol = example_1("6");
        let times: Vec<BigRational> = sol.transitions.iter().map(|t| t.time.clone()).collect();
        assert!(times.len() >= 4, "{times:?}");
        let (a, b) = (times[1].clone(), times[times.len() - 2].clone());
        assert!(a > q("0") && b < q("6"));
        let opts = LatticeOptions::default().window(Some(a.clone()), Some(b.clone()));
        let svg = lattice_svg(&sol, &opts).unwrap();
        let doc = roxmltree::Document::parse(&svg).unwrap();
        let expected = |kind: TransitionKind| -> usize {
            sol.transitions
                .iter()
                .filter(|t| t.kind == kind && t.time >= a && t.time <= b)
                .map(|t| sol.network.node(t.node).ends.len())
                .sum::<usize>()
                + 1
        };
        let squares = doc
            .descendants()
            .filter(|n| {
                n.has_tag_name("rect")
                    && n.attribute("width") == Some("10")
                    && n.attribute("height") == Some("10")
                    && n.attribute("fill") == Some("#000000")
            })
            .count();
        let circles = doc
            .descendants()
            .filter(|n| n.has_tag_name("circle") && n.attribute("stroke") == Some("#000000"))
            .count();
        assert_eq!(squares, expected(TransitionKind::Collision));
        assert_eq!(circles, expected(TransitionKind::Separation));
    }

    #[test]
    fn with_size_sets_the_pixels() {
        let sol = example_1("1");
        let svg = lattice_svg(&sol, &LatticeOptions::default().with_size(640, 480)).unwrap();
        assert!(
            svg.contains(r#"<svg width="640" height="480""#),
            "{}",
            &svg[..80]
        );
    }

    use crate::render::figure::plot::tests::{BAR_TO_WALL, solved};

    /// The paths of the two ends of the bar of `plot`'s `BAR_TO_WALL` (A =
    /// 2, so mass 2; velocity 1; the wall 1/2 away) up to t = 2, by hand:
    /// the tail (x = 0) moves at 1 until the compression front reaches it
    /// at 3/2, then at -1: (0, 0), (3/2, 3/2), (1, 2). The head (x = 1)
    /// moves at 1 until it meets the wall at 1/2 and rests there: (1, 0),
    /// (3/2, 1/2), (3/2, 2). Within the window from 1 to 2 the paths start
    /// at t = 1, at 1 and 3/2, and keep only the kinks inside the window.
    #[test]
    fn end_paths_go_through_the_ends_exact_kinks() {
        let sol = solved(BAR_TO_WALL, "2");
        let place = Placement::of(&sol.network);
        let paths = end_paths(&sol, &place, &q("0"), &q("2"));
        assert_eq!(
            paths,
            [
                vec![(0.0, 0.0), (1.5, 1.5), (1.0, 2.0)],
                vec![(1.0, 0.0), (1.5, 0.5), (1.5, 2.0)]
            ]
        );
        let window = end_paths(&sol, &place, &q("1"), &q("2"));
        assert_eq!(
            window,
            [
                vec![(1.0, 1.0), (1.5, 1.5), (1.0, 2.0)],
                vec![(1.5, 1.0), (1.5, 2.0)]
            ]
        );
    }

    /// The rigid motion of that bar to t = 3, by hand: momentum 2 (mass 2,
    /// velocity 1) until the wall at 1/2, then the wall's force -2 (the
    /// impedance 2 times the velocity 1) until the bar leaves at 5/2 with
    /// momentum -2. So D = t to 1/2; D = 1/2 + u - u^2/2 (u = t - 1/2) to
    /// 5/2, where it is 1/2 again; then D = 1/2 - (t - 5/2), 0 at 3. Each
    /// piece is drawn through 8 points evenly spaced in t (the last piece
    /// ends with the horizon); the head's path is the tail's moved by the
    /// bar's length, 1. Within the window 1 to 2 only the points in it.
    #[test]
    fn rigid_paths_follow_the_bodys_momentum() {
        let sol = solved(BAR_TO_WALL, "3");
        let place = Placement::of(&sol.network);
        let d = |t: f64| {
            if t <= 0.5 {
                t
            } else if t <= 2.5 {
                let u = t - 0.5;
                0.5 + u - u * u / 2.0
            } else {
                0.5 - (t - 2.5)
            }
        };
        let mut times: Vec<f64> = Vec::new();
        for (a, b) in [(0.0, 0.5), (0.5, 2.5), (2.5, 3.0)] {
            times.extend((0..8).map(|k| a + (b - a) * k as f64 / 8.0));
        }
        times.push(3.0);
        let close = |got: &[(f64, f64)], shift: f64, times: &[f64]| {
            got.len() == times.len()
                && got.iter().zip(times).all(|(&(x, t), &want_t)| {
                    (t - want_t).abs() < 1e-12 && (x - (shift + d(want_t))).abs() < 1e-12
                })
        };
        let paths = rigid_paths(&sol, &place, 0.0, 3.0);
        assert_eq!(paths.len(), 2);
        assert!(close(&paths[0], 0.0, &times), "{:?}", paths[0]);
        assert!(close(&paths[1], 1.0, &times), "{:?}", paths[1]);
        let inside: Vec<f64> = times
            .iter()
            .copied()
            .filter(|t| (1.0..=2.0).contains(t))
            .collect();
        assert_eq!(inside, [1.0, 1.25, 1.5, 1.75, 2.0]);
        let window = rigid_paths(&sol, &place, 1.0, 2.0);
        assert!(close(&window[0], 0.0, &inside), "{:?}", window[0]);
        // A bar half as long (mass 1, the same impedance 2) rests on the
        // wall for 2 L / c = 1, from 1/2 to 3/2: momentum 1 - 2 u, so D =
        // 1/2 + u - u^2 (u = t - 1/2), back to 1/2 at 3/2; its 8 points are
        // 1/8 apart.
        let short = solved(
            &BAR_TO_WALL.replace(r#"length = "1""#, r#"length = "1/2""#),
            "3/2",
        );
        let paths = rigid_paths(&short, &Placement::of(&short.network), 0.0, 1.5);
        let want: Vec<(f64, f64)> = (0..8)
            .map(|k| k as f64 / 16.0)
            .map(|t| (t, t))
            .chain((0..8).map(|k| {
                let u = k as f64 / 8.0;
                (0.5 + u - u * u, 0.5 + u)
            }))
            .chain([(0.5, 1.5)])
            .collect();
        assert_eq!(paths[0].len(), want.len());
        for (got, want) in paths[0].iter().zip(&want) {
            assert!(
                (got.0 - want.0).abs() < 1e-12 && (got.1 - want.1).abs() < 1e-12,
                "{got:?} against {want:?}"
            );
        }
    }

    /// The seed's collisions and separations are at its contact (rod1's
    /// right end and rod2's left, both at 0.2 on the line) and its barrier
    /// (rod3's right end, at 1): a marker at each end, none elsewhere.
    #[test]
    fn markers_are_drawn_at_the_constraints_ends() {
        let sol = example_1("6");
        let opts = LatticeOptions::default();
        let svg = lattice_svg(&sol, &opts).unwrap();
        let (x, _, _, _) = main_chart(&svg, &opts);
        let doc = roxmltree::Document::parse(&svg).unwrap();
        let num =
            |n: &roxmltree::Node, a: &str| -> f64 { n.attribute(a).unwrap().parse().unwrap() };
        let mut at: Vec<f64> = doc
            .descendants()
            .filter(|n| {
                n.has_tag_name("rect")
                    && n.attribute("width") == Some("10")
                    && n.attribute("fill") == Some("#000000")
                    && num(n, "x") < 810.0
            })
            .map(|n| x.value(num(&n, "x") + 5.0))
            .collect();
        at.extend(
            doc.descendants()
                .filter(|n| n.has_tag_name("circle") && n.attribute("stroke") == Some("#000000"))
                .filter(|n| num(n, "cx") < 810.0)
                .map(|n| x.value(num(&n, "cx"))),
        );
        for place in [0.2, 1.0] {
            assert!(
                at.iter().any(|a| x.near(*a, place)),
                "no marker at {place}: {at:?}"
            );
        }
        assert!(
            at.iter().all(|a| x.near(*a, 0.2) || x.near(*a, 1.0)),
            "{at:?}"
        );
    }

    /// The colour bar's tick labels (on its right, past x = 810), with the
    /// pixel row each is written at.
    fn bar_ticks(svg: &str) -> Vec<(f64, f64)> {
        let doc = roxmltree::Document::parse(svg).unwrap();
        doc.descendants()
            .filter(|n| n.has_tag_name("text"))
            .filter(|n| n.attribute("x").unwrap().parse::<f64>().unwrap() > 810.0)
            .filter_map(|n| {
                let v = n.text()?.trim().parse().ok()?;
                Some((v, n.attribute("y")?.parse().ok()?))
            })
            .collect()
    }

    fn bar_labels(svg: &str) -> Vec<f64> {
        bar_ticks(svg).into_iter().map(|t| t.0).collect()
    }

    /// The colour bar runs from -max to max |strain|: the bar at velocity
    /// 1/2 into the wall is compressed to -1/2 (its velocity over c = 1),
    /// so its ticks lie within ±0.5 and reach ±0.4 at least. A scene at
    /// rest has no strain: the bar takes ±1. Its 120 bands go up from
    /// -max in equal steps, each coloured by the scale at its middle,
    /// `(2i + 1)/120 - 1` of max.
    #[test]
    fn the_colour_bar_spans_the_largest_strain_in_equal_bands() {
        let slow = BAR_TO_WALL.replace(r#"velocity = "1""#, r#"velocity = "1/2""#);
        let sol = solved(&slow, "3");
        let svg = lattice_svg(&sol, &LatticeOptions::default()).unwrap();
        let labels = bar_labels(&svg);
        let (lo, hi) = labels
            .iter()
            .fold((f64::MAX, f64::MIN), |(l, h), v| (l.min(*v), h.max(*v)));
        assert!(
            (-0.5..=-0.4).contains(&lo) && (0.4..=0.5).contains(&hi),
            "{labels:?}"
        );
        let doc = roxmltree::Document::parse(&svg).unwrap();
        let num =
            |n: &roxmltree::Node, a: &str| -> f64 { n.attribute(a).unwrap().parse().unwrap() };
        let bands: Vec<(f64, f64, String)> = doc
            .descendants()
            .filter(|n| {
                n.has_tag_name("rect")
                    && num(n, "x") >= 810.0
                    && num(n, "width") >= 15.0
                    && num(n, "height") <= 10.0
            })
            .map(|n| {
                (
                    num(&n, "y"),
                    num(&n, "height"),
                    n.attribute("fill").unwrap().to_string(),
                )
            })
            .collect();
        assert_eq!(bands.len(), 120);
        // The pixel row of a strain, through the bar's first and last ticks.
        let ticks = bar_ticks(&svg);
        let ((v0, p0), (v1, p1)) = (ticks[0], ticks[ticks.len() - 1]);
        let row = |v: f64| p0 + (v - v0) * (p1 - p0) / (v1 - v0);
        for (i, (y, h, fill)) in bands.iter().enumerate() {
            // Band i spans [y, y + h]: from -1/2 + i/120 up to the next.
            let (from, to) = (
                row(-0.5 + i as f64 / 120.0),
                row(-0.5 + (i + 1) as f64 / 120.0),
            );
            assert!(
                (y + h - from).abs() <= 1.5 && (y - to).abs() <= 1.5,
                "band {i}: {y} {h}, want {to} to {from}"
            );
            let c = diverging((2 * i + 1) as f64 / 120.0 - 1.0, 1.0);
            assert_eq!(
                *fill,
                format!("#{:02X}{:02X}{:02X}", c.0, c.1, c.2),
                "band {i}"
            );
        }
        let rest = BAR_TO_WALL.replace(r#"velocity = "1""#, r#"velocity = "0""#);
        let labels =
            bar_labels(&lattice_svg(&solved(&rest, "1"), &LatticeOptions::default()).unwrap());
        let hi = labels.iter().fold(f64::MIN, |h, v| h.max(*v));
        assert!(hi > 0.5 && hi <= 1.0, "{labels:?}");
    }

    /// The legend area is the last 150 pixels of the right 190 (from x =
    /// 810, y = 610 of 1000 × 760): row i at y = 12 + 24 i in it, its text
    /// 16 pixels right of the markers' x = 14 and 7 above the row; the
    /// collision sample a 10 × 10 square centred on row 2.
    #[test]
    fn the_legend_rows_are_24_pixels_apart() {
        let sol = example_1("1");
        let svg = lattice_svg(&sol, &LatticeOptions::default().with_paths(true)).unwrap();
        let doc = roxmltree::Document::parse(&svg).unwrap();
        let words = [
            "front",
            "segment end",
            "collision",
            "separation",
            "end path x + u(t)",
            "rigid motion x + D(t)",
        ];
        for (i, word) in words.iter().enumerate() {
            let n = doc
                .descendants()
                .find(|n| n.has_tag_name("text") && n.text().map(str::trim) == Some(word))
                .unwrap_or_else(|| panic!("no {word}"));
            let at = (n.attribute("x").unwrap(), n.attribute("y").unwrap());
            let want = (810 + 14 + 16, 610 + 12 + 24 * i as i32 - 7);
            assert_eq!(
                at,
                (want.0.to_string().as_str(), want.1.to_string().as_str()),
                "{word}"
            );
        }
        let sample = doc
            .descendants()
            .filter(|n| {
                n.has_tag_name("rect")
                    && n.attribute("fill") == Some("#000000")
                    && n.attribute("x") == Some("819")
            })
            .map(|n| ["y", "width", "height"].map(|a| n.attribute(a).unwrap().to_string()))
            .collect::<Vec<_>>();
        assert_eq!(sample, [["665".to_string(), "10".into(), "10".into()]]);
    }

    /// The x axis takes in the end paths: the bar of `BAR_TO_WALL` to t =
    /// 4 has its tail at -1 at the end (moving at -1 from 3/2, when it was
    /// at 3/2) and its head at most at 3/2 (resting on the wall from 1/2 to
    /// 5/2): from -1 to 3/2, 5/2 wide, and 2 % of that, 0.05, beyond each.
    #[test]
    fn the_x_axis_takes_in_the_end_paths_with_a_margin() {
        let sol = solved(BAR_TO_WALL, "4");
        let opts = LatticeOptions::default().with_paths(false);
        let svg = lattice_svg(&sol, &opts).unwrap();
        let (x, _, xa, _) = main_chart(&svg, &opts);
        let range = (x.value(xa.0), x.value(xa.1));
        assert!(x.near(range.0, -1.05) && x.near(range.1, 1.55), "{range:?}");
    }

    /// A window from 1 to 2 shows the domains that meet it inside: a domain
    /// that ends at 1 or begins at 2 only touches it and is not drawn.
    #[test]
    fn a_window_draws_the_domains_that_meet_its_inside() {
        let sol = example_1("6");
        let opts = LatticeOptions::default().window(Some(q("1")), Some(q("2")));
        let svg = lattice_svg(&sol, &opts).unwrap();
        let doc = roxmltree::Document::parse(&svg).unwrap();
        let spans: Vec<(BigRational, BigRational)> = sol
            .network
            .segment_ids()
            .flat_map(|s| sol.domains(s).into_iter().map(|d| d.time_span()))
            .collect();
        let meeting = spans
            .iter()
            .filter(|(lo, hi)| *hi > q("1") && *lo < q("2"))
            .count();
        assert!(
            spans.iter().any(|(lo, _)| *lo == q("2")),
            "no domain begins at 2"
        );
        let drawn = doc
            .descendants()
            .filter(|n| n.has_tag_name("polygon"))
            .count();
        assert_eq!(drawn, meeting);
    }
}
