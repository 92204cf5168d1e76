//! A regime map as an SVG heat map: one cell per grid point, coloured by
//! the measure (a colour per value of an integer measure, a Viridis scale
//! for a real one), with axes, labels and a legend. Points with no value
//! are greys, one per reason (invalid geometry, not proven within the
//! budget, an impact that never ends), counted in the legend.

use plotters::prelude::*;
use plotters::style::colors::colormaps::ViridisRGB;

use crate::sweep::PointStatus;
use crate::sweep::map::RegimeMap;

use super::{FigureError, f64_of};

/// The grey and legend label of a point with no value, by how its run
/// ended (a proven point with no value: a real measure it never reached).
fn no_value(status: PointStatus) -> (RGBColor, &'static str) {
    match status {
        PointStatus::Invalid => (RGBColor(225, 225, 225), "invalid"),
        PointStatus::NotProven => (RGBColor(150, 150, 150), "not proven (budget)"),
        PointStatus::NeverEnds => (RGBColor(80, 80, 80), "never ends"),
        PointStatus::Proven => (RGBColor(190, 190, 190), "no value"),
    }
}

/// The map as SVG text; `title` heads it.
pub fn map_svg(map: &RegimeMap, title: &str) -> Result<String, FigureError> {
    let xs: Vec<f64> = map.x.values.iter().map(f64_of).collect();
    let ys: Vec<f64> = map.y.values.iter().map(f64_of).collect();
    let values: Vec<Option<f64>> = map.values.iter().map(|v| v.as_ref().map(f64_of)).collect();
    // Each cell spans half-way to its neighbours.
    let edges = |v: &[f64]| -> Vec<f64> {
        let half = |i: usize| {
            if v.len() > 1 {
                (v[i + 1] - v[i]) / 2.0
            } else {
                0.5
            }
        };
        let mut e = vec![v[0] - half(0)];
        e.extend((0..v.len() - 1).map(|i| v[i] + half(i)));
        e.push(v[v.len() - 1] + half(v.len().saturating_sub(2)));
        e
    };
    let (ex, ey) = (edges(&xs), edges(&ys));
    let known: Vec<f64> = values.iter().flatten().copied().collect();
    let (lo, hi) = known
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), v| {
            (l.min(*v), h.max(*v))
        });
    // An integer measure: one palette colour per distinct value.
    let mut distinct: Vec<i64> = Vec::new();
    if map.measure.is_integer() {
        distinct = known.iter().map(|v| *v as i64).collect();
        distinct.sort_unstable();
        distinct.dedup();
    }
    let colour = |v: Option<f64>, status: PointStatus| -> RGBColor {
        match v {
            None => no_value(status).0,
            Some(v) if map.measure.is_integer() => {
                let k = distinct.iter().position(|d| *d == v as i64).unwrap_or(0);
                let (r, g, b) = Palette99::pick(k).rgb();
                RGBColor(r, g, b)
            }
            Some(v) => {
                let h = if hi > lo { (v - lo) / (hi - lo) } else { 0.5 };
                ViridisRGB::get_color(h)
            }
        }
    };
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (900, 700)).into_drawing_area();
        root.fill(&WHITE)?;
        let (plot, legend) = root.split_horizontally(720);
        let mut chart = ChartBuilder::on(&plot)
            .caption(title, ("sans-serif", 20))
            .margin(12)
            .x_label_area_size(45)
            .y_label_area_size(60)
            .build_cartesian_2d(ex[0]..ex[ex.len() - 1], ey[0]..ey[ey.len() - 1])?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc(map.x.name.as_str())
            .y_desc(map.y.name.as_str())
            .draw()?;
        let ny = ys.len();
        chart.draw_series((0..xs.len() * ny).map(|i| {
            let (ix, iy) = (i / ny, i % ny);
            Rectangle::new(
                [(ex[ix], ey[iy]), (ex[ix + 1], ey[iy + 1])],
                colour(values[i], map.statuses[i]).filled(),
            )
        }))?;
        // The legend: a swatch per value (integer), or the scale's ends
        // and middle (real), then "no value".
        let mut entries: Vec<(RGBColor, String)> = if map.measure.is_integer() {
            distinct
                .iter()
                .map(|d| (colour(Some(*d as f64), PointStatus::Proven), d.to_string()))
                .collect()
        } else if known.is_empty() {
            Vec::new()
        } else {
            (0..5)
                .map(|k| {
                    let v = lo + (hi - lo) * k as f64 / 4.0;
                    (colour(Some(v), PointStatus::Proven), format!("{v:.4}"))
                })
                .collect()
        };
        for status in [
            PointStatus::Invalid,
            PointStatus::NotProven,
            PointStatus::NeverEnds,
            PointStatus::Proven,
        ] {
            let n = (values.iter().zip(&map.statuses))
                .filter(|(v, s)| v.is_none() && **s == status)
                .count();
            if n > 0 {
                let (c, label) = no_value(status);
                entries.push((c, format!("{label}: {n}")));
            }
        }
        legend.draw(&Text::new(
            map.measure.name(),
            (10, 40),
            ("sans-serif", 16).into_font(),
        ))?;
        for (k, (c, label)) in entries.iter().enumerate() {
            let y = 70 + 24 * k as i32;
            legend.draw(&Rectangle::new([(10, y), (28, y + 16)], c.filled()))?;
            legend.draw(&Text::new(
                label.as_str(),
                (36, y + 2),
                ("sans-serif", 14).into_font(),
            ))?;
        }
        root.present()?;
    }
    Ok(svg)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::number::parse_exact;
    use crate::sweep::map::{Axis, Measure};

    #[test]
    fn a_map_has_one_cell_per_point_and_a_legend_per_value() {
        let q = |s: &str| parse_exact(s).unwrap();
        let map = RegimeMap {
            x: Axis::evenly("lambda", &q("1"), &q("2"), 3),
            y: Axis::evenly("l1", &q("0"), &q("1"), 2),
            measure: Measure::RepeatedCollisions,
            values: vec![
                Some(q("0")),
                Some(q("1")),
                None,
                None,
                Some(q("2")),
                Some(q("0")),
            ],
            statuses: vec![
                PointStatus::Proven,
                PointStatus::Proven,
                PointStatus::NotProven,
                PointStatus::Invalid,
                PointStatus::Proven,
                PointStatus::Proven,
            ],
        };
        let svg = map_svg(&map, "test map").unwrap();
        let doc = svg.as_str();
        for label in [
            "test map",
            "lambda",
            "l1",
            "repeated_collisions",
            "invalid: 1",
            "not proven (budget): 1",
        ] {
            assert!(doc.contains(label), "{label}");
        }
        // Six cells, the frame's rectangle and five legend swatches (0, 1,
        // 2, invalid, not proven) at least.
        assert!(!doc.contains("never ends"));
        assert!(
            doc.matches("<rect").count() >= 6 + 5,
            "{}",
            doc.matches("<rect").count()
        );
    }

    /// The parts of a map's SVG the tests below read.
    struct Drawn {
        /// Each cell's `(left, right, top, bottom)` pixels and fill, in
        /// drawing order (left of the legend, the background excluded).
        cells: Vec<((f64, f64, f64, f64), String)>,
        /// The legend's swatches: `(x, y, width, height)` and fill.
        swatches: Vec<((f64, f64, f64, f64), String)>,
        /// The legend's texts after its heading, with their `(x, y)`.
        labels: Vec<(String, (f64, f64))>,
        /// The pixel of a value on each axis, read off its tick labels
        /// (`plot`'s test helper `chart`).
        px: Box<dyn Fn(f64) -> f64>,
        py: Box<dyn Fn(f64) -> f64>,
    }

    fn drawn(svg: &str) -> Drawn {
        let doc = roxmltree::Document::parse(svg).expect("well-formed SVG");
        let num =
            |n: &roxmltree::Node, a: &str| -> f64 { n.attribute(a).unwrap().parse().unwrap() };
        let mut cells = Vec::new();
        let mut swatches = Vec::new();
        for r in doc.descendants().filter(|n| n.has_tag_name("rect")) {
            let (x, y, w, h) = (
                num(&r, "x"),
                num(&r, "y"),
                num(&r, "width"),
                num(&r, "height"),
            );
            let fill = r.attribute("fill").unwrap().to_string();
            if w == 900.0 {
                continue;
            }
            if x < 720.0 {
                cells.push(((x, x + w, y, y + h), fill));
            } else {
                swatches.push(((x, y, w, h), fill));
            }
        }
        let texts: Vec<(String, f64, f64)> = doc
            .descendants()
            .filter(|n| n.has_tag_name("text"))
            .map(|n| {
                let text = n.text().unwrap_or("").trim().to_string();
                (text, num(&n, "x"), num(&n, "y"))
            })
            .collect();
        let labels = texts
            .iter()
            .filter(|t| t.1 >= 720.0)
            .skip(1)
            .map(|t| (t.0.clone(), (t.1, t.2)))
            .collect();
        let (x, y, _, _) = crate::render::figure::plot::tests::chart(svg, 720.0);
        Drawn {
            cells,
            swatches,
            labels,
            px: Box::new(move |v| x.pixel(v)),
            py: Box::new(move |v| y.pixel(v)),
        }
    }

    fn hex((r, g, b): (u8, u8, u8)) -> String {
        format!("#{r:02X}{g:02X}{b:02X}")
    }

    fn viridis(h: f64) -> String {
        let c = ViridisRGB::get_color(h);
        hex((c.0, c.1, c.2))
    }

    /// Within the rounding of two pixel positions (the rectangle's and the
    /// tick's), each to a whole pixel.
    fn near(got: f64, want: f64) -> bool {
        (got - want).abs() <= 1.5
    }

    /// An uneven x axis (0, 1, 3) and y axis (0, 1/2): each cell spans
    /// half-way to its neighbours, the outer ones as far out as inside. By
    /// hand the x edges are -1/2, 1/2, 2, 4 and the y edges -1/4, 1/4, 3/4;
    /// the pixels of those values are read off the axes' tick labels.
    /// Values are stored x slowest (`ix * 2 + iy`): 5, 7 in the first
    /// column, (none: invalid), 9 in the second, 7, (none: not proven) in
    /// the third. An integer measure takes one palette colour per distinct
    /// value in increasing order: plotters' `Palette99` begins (230, 25,
    /// 75), (60, 180, 75), (255, 225, 25), so 5, 7, 9 are `#E6194B`,
    /// `#3CB44B`, `#FFE119`; the greys are `no_value`'s. The legend: a
    /// swatch per value then one per reason with its count, each 18 × 16
    /// at (10, 70 + 24 k) of the legend area (which starts at x = 720),
    /// its text at (36, 72 + 24 k).
    #[test]
    fn cells_span_half_way_to_their_neighbours_and_take_their_values_colour() {
        let q = |s: &str| parse_exact(s).unwrap();
        let axis = |name: &str, v: &[&str]| Axis {
            name: name.to_string(),
            values: v.iter().map(|s| q(s)).collect(),
        };
        let map = RegimeMap {
            x: axis("a", &["0", "1", "3"]),
            y: axis("b", &["0", "1/2"]),
            measure: Measure::Collisions,
            values: vec![
                Some(q("5")),
                Some(q("7")),
                None,
                Some(q("9")),
                Some(q("7")),
                None,
            ],
            statuses: vec![
                PointStatus::Proven,
                PointStatus::Proven,
                PointStatus::Invalid,
                PointStatus::Proven,
                PointStatus::Proven,
                PointStatus::NotProven,
            ],
        };
        let d = drawn(&map_svg(&map, "uneven").unwrap());
        let (ex, ey) = ([-0.5, 0.5, 2.0, 4.0], [-0.25, 0.25, 0.75]);
        let fills = [
            "#E6194B", "#3CB44B", "#E1E1E1", "#FFE119", "#3CB44B", "#969696",
        ];
        assert_eq!(d.cells.len(), 6, "{:?}", d.cells);
        for (i, ((l, r, top, bottom), fill)) in d.cells.iter().enumerate() {
            let (ix, iy) = (i / 2, i % 2);
            let want = (
                (d.px)(ex[ix]),
                (d.px)(ex[ix + 1]),
                (d.py)(ey[iy + 1]),
                (d.py)(ey[iy]),
            );
            assert!(
                near(*l, want.0) && near(*r, want.1) && near(*top, want.2) && near(*bottom, want.3),
                "cell {i}: {:?} against {want:?}",
                (l, r, top, bottom)
            );
            assert_eq!(fill, fills[i], "cell {i}");
        }
        let labels: Vec<&str> = d.labels.iter().map(|l| l.0.as_str()).collect();
        assert_eq!(
            labels,
            ["5", "7", "9", "invalid: 1", "not proven (budget): 1"]
        );
        let swatch_fills = ["#E6194B", "#3CB44B", "#FFE119", "#E1E1E1", "#969696"];
        assert_eq!(d.swatches.len(), 5);
        for (k, (((x, y, w, h), fill), (_, at))) in d.swatches.iter().zip(&d.labels).enumerate() {
            let y0 = 70.0 + 24.0 * k as f64;
            assert_eq!((*x, *y, *w, *h), (730.0, y0, 18.0, 16.0), "swatch {k}");
            assert_eq!(fill, swatch_fills[k], "swatch {k}");
            assert_eq!(*at, (756.0, y0 + 2.0), "label {k}");
        }
    }

    /// A real measure takes the Viridis scale from its least value (0) to
    /// its greatest (1): the values 2, 3, 6 sit at 0, 1/4 and 1 of it. The
    /// legend shows the scale at 0, 1/4, …, 1, that is 2, 3, 4, 5, 6, then
    /// the points with no value by reason: a proven point that never
    /// reached the measure, one that never ends.
    #[test]
    fn a_real_measure_is_coloured_along_its_range() {
        let q = |s: &str| parse_exact(s).unwrap();
        let map = RegimeMap {
            x: Axis::evenly("a", &q("0"), &q("1"), 5),
            y: Axis::evenly("b", &q("0"), &q("1"), 1),
            measure: Measure::TII,
            values: vec![Some(q("3")), None, Some(q("6")), None, Some(q("2"))],
            statuses: vec![
                PointStatus::Proven,
                PointStatus::NeverEnds,
                PointStatus::Proven,
                PointStatus::Proven,
                PointStatus::Proven,
            ],
        };
        let d = drawn(&map_svg(&map, "real").unwrap());
        let fills: Vec<&str> = d.cells.iter().map(|c| c.1.as_str()).collect();
        let (v0, v14, v1) = (viridis(0.0), viridis(0.25), viridis(1.0));
        assert_eq!(fills, [&v14, "#505050", &v1, "#BEBEBE", &v0]);
        let labels: Vec<&str> = d.labels.iter().map(|l| l.0.as_str()).collect();
        assert_eq!(
            labels,
            [
                "2.0000",
                "3.0000",
                "4.0000",
                "5.0000",
                "6.0000",
                "never ends: 1",
                "no value: 1"
            ]
        );
        let swatches: Vec<String> = d.swatches.iter().map(|s| s.1.clone()).collect();
        let scale: Vec<String> = (0..5).map(|k| viridis(k as f64 / 4.0)).collect();
        assert_eq!(swatches[..5], scale[..]);
        assert_eq!(swatches[5..], ["#505050", "#BEBEBE"]);
    }

    /// One point on each axis: its cell spans 1/2 either side of it (the
    /// width of an axis with no neighbour to go half-way to), so the
    /// single cell fills the plot from the tick at `x - 1/2` to `x + 1/2`.
    /// A real measure with a single value has no range: the middle of the
    /// scale.
    #[test]
    fn a_single_point_fills_the_plot_with_the_middle_of_the_scale() {
        let q = |s: &str| parse_exact(s).unwrap();
        let map = RegimeMap {
            x: Axis::evenly("a", &q("2"), &q("2"), 1),
            y: Axis::evenly("b", &q("1/2"), &q("1/2"), 1),
            measure: Measure::MaxEpsII,
            values: vec![Some(q("1/3"))],
            statuses: vec![PointStatus::Proven],
        };
        let d = drawn(&map_svg(&map, "one").unwrap());
        assert_eq!(d.cells.len(), 1);
        let ((l, r, top, bottom), fill) = &d.cells[0];
        let want = ((d.px)(1.5), (d.px)(2.5), (d.py)(1.0), (d.py)(0.0));
        assert!(
            near(*l, want.0) && near(*r, want.1) && near(*top, want.2) && near(*bottom, want.3),
            "{:?} against {want:?}",
            (l, r, top, bottom)
        );
        assert_eq!(*fill, viridis(0.5));
    }
}
