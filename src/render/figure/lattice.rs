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
use crate::results::{Quantity, Solution, TransitionKind, bodies, domain_label};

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
    let shown = |span: (T, T)| span.1.to_f64() > t0 && span.0.to_f64() < t1;

    // First pass: the colour scale's range over the domains shown.
    let mut max = 0.0f64;
    let mut count = 0usize;
    for (s, _) in net.segments() {
        let c = &sol.constants(s).wave_speed;
        sol.for_each_domain(s, |d| {
            if shown(d.time_span()) {
                max = max.max(d.strain(c).to_f64().abs());
                count += 1;
            }
        });
    }
    // Fronts fade as they crowd, so that the domains' colours still show
    // with thousands of them.
    let front =
        RGBColor(20, 20, 20).mix((0.45 * (400.0 / count.max(1) as f64).sqrt()).clamp(0.06, 0.45));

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

        // Domains, filled, then their edges: the fronts.
        for (s, _) in net.segments() {
            let off = place.offsets[s.index()];
            let c = sol.constants(s).wave_speed.clone();
            let mut draw = |label: Option<String>, d: crate::results::Domain<T>| {
                if !shown(d.time_span()) {
                    return Ok::<(), FigureError>(());
                }
                let pts: Vec<(f64, f64)> = d
                    .vertices
                    .iter()
                    .map(|(x, t)| (off + x.to_f64(), t.to_f64()))
                    .collect();
                let poly = clip_to_window(&pts, t0, t1);
                if poly.len() < 3 {
                    return Ok(());
                }
                let colour = diverging(d.strain(&c).to_f64(), max);
                chart.draw_series([Polygon::new(poly.clone(), colour.filled())])?;
                let mut outline = poly.clone();
                outline.push(poly[0]);
                chart.draw_series([PathElement::new(outline, front.stroke_width(1))])?;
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
                for (k, d) in sol.domains_in_time_order(s).into_iter().enumerate() {
                    draw(Some(domain_label(s, k)), d)?;
                }
            } else {
                let mut failure = None;
                sol.for_each_domain(s, |d| {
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
