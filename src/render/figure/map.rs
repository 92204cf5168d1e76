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
}
