//! Figures as SVG, drawn with plotters: the characteristics diagram
//! ([`lattice`]), plots of histories, gaps, forces, profiles and energies
//! ([`plot`]), and the self-contained HTML report ([`html`]).
//!
//! Figures are pictures of exact results: the values are exact up to the
//! moment they become pixel positions (`f64`), and steps and kinks are
//! drawn at their exact places — nothing is resampled.

pub mod html;
pub mod lattice;
pub mod map;
pub mod plot;

use num_rational::BigRational;
use num_traits::ToPrimitive;
use plotters::style::RGBColor;

use crate::network::Network;

/// A figure could not be drawn.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum FigureError {
    /// plotters could not draw; its message.
    #[error("drawing the figure failed: {0}")]
    Draw(String),
}

impl<E: std::error::Error + Send + Sync> From<plotters::drawing::DrawingAreaErrorKind<E>>
    for FigureError
{
    fn from(e: plotters::drawing::DrawingAreaErrorKind<E>) -> Self {
        FigureError::Draw(e.to_string())
    }
}

/// Where the segments go along the figure's x axis.
#[derive(Debug, Clone)]
pub struct Placement {
    /// The x of each segment's left end, in network order.
    pub offsets: Vec<f64>,
    /// The whole width drawn.
    pub width: f64,
    /// Whether the segments are one line of bodies (else side by side).
    pub is_line: bool,
}

impl Placement {
    /// The network's own line layout when it is a line of bodies; else the
    /// segments side by side in scene order, each with its own `x` from its
    /// left end, separated by a gap of 4 % of their total length.
    pub fn of(network: &Network) -> Placement {
        let lengths: Vec<f64> = network.segments().map(|(_, s)| f64_of(&s.length)).collect();
        if let Some(layout) = network.layout() {
            let offsets: Vec<f64> = layout.iter().map(f64_of).collect();
            let width = offsets
                .iter()
                .zip(&lengths)
                .map(|(o, l)| o + l)
                .fold(0.0, f64::max);
            return Placement {
                offsets,
                width,
                is_line: true,
            };
        }
        let gap = 0.04 * lengths.iter().sum::<f64>();
        let mut offsets = Vec::with_capacity(lengths.len());
        let mut x = 0.0;
        for l in &lengths {
            offsets.push(x);
            x += l + gap;
        }
        Placement {
            offsets,
            width: x - gap,
            is_line: false,
        }
    }

    /// What the x axis shows, for its caption.
    pub fn axis_label(&self) -> &'static str {
        if self.is_line {
            "x along the line of bodies"
        } else {
            "x: segments side by side in scene order (branched network; the spaces between them are not physical)"
        }
    }
}

/// A rational as the nearest float, for drawing only.
pub fn f64_of(r: &BigRational) -> f64 {
    r.to_f64().unwrap_or(f64::NAN)
}

/// A diverging scale: blue for compression (< 0), white at 0, red for
/// tension, saturated at `±max`.
pub fn diverging(value: f64, max: f64) -> RGBColor {
    let s = if max > 0.0 {
        (value / max).clamp(-1.0, 1.0)
    } else {
        0.0
    };
    // From white towards (33, 102, 172) (blue) or (178, 24, 43) (red).
    let (r, g, b) = if s < 0.0 {
        (33.0, 102.0, 172.0)
    } else {
        (178.0, 24.0, 43.0)
    };
    let a = s.abs();
    let mix = |c: f64| (255.0 + (c - 255.0) * a).round() as u8;
    RGBColor(mix(r), mix(g), mix(b))
}

/// Clips a polygon to the time window `t0 <= t <= t1` (Sutherland–Hodgman on
/// the two horizontal lines).
pub fn clip_to_window(poly: &[(f64, f64)], t0: f64, t1: f64) -> Vec<(f64, f64)> {
    let clip = |poly: Vec<(f64, f64)>, level: f64, keep_above: bool| {
        let inside = |p: &(f64, f64)| {
            if keep_above {
                p.1 >= level
            } else {
                p.1 <= level
            }
        };
        let mut out = Vec::with_capacity(poly.len() + 2);
        for i in 0..poly.len() {
            let (p, q) = (poly[i], poly[(i + 1) % poly.len()]);
            if inside(&p) {
                out.push(p);
            }
            if inside(&p) != inside(&q) {
                let s = (level - p.1) / (q.1 - p.1);
                out.push((p.0 + s * (q.0 - p.0), level));
            }
        }
        out
    };
    clip(clip(poly.to_vec(), t0, true), t1, false)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn diverging_scale_is_white_at_zero_and_saturates() {
        assert_eq!(diverging(0.0, 1.0), RGBColor(255, 255, 255));
        assert_eq!(diverging(-2.0, 1.0), RGBColor(33, 102, 172));
        assert_eq!(diverging(1.0, 1.0), RGBColor(178, 24, 43));
    }

    #[test]
    fn clipping_a_triangle_to_a_window_cuts_it_at_both_lines() {
        let tri = [(0.0, 0.0), (2.0, 2.0), (0.0, 2.0)];
        let c = clip_to_window(&tri, 1.0, 1.5);
        assert_eq!(c, vec![(1.0, 1.0), (1.5, 1.5), (0.0, 1.5), (0.0, 1.0)]);
    }

    /// Half-way to saturation each channel is half-way from white: at
    /// `value / max = 1/2`, red `(178, 24, 43)` mixes to `(255 + c) / 2`
    /// rounded half away from zero: `(216.5, 139.5, 149)` → `(217, 140,
    /// 149)`; at `-1/2` blue `(33, 102, 172)` gives `(144, 178.5, 213.5)` →
    /// `(144, 179, 214)`. A maximum of 0 (a picture at rest) is white.
    #[test]
    fn diverging_scale_mixes_linearly_and_is_white_without_a_range() {
        assert_eq!(diverging(1.0, 2.0), RGBColor(217, 140, 149));
        assert_eq!(diverging(-1.0, 2.0), RGBColor(144, 179, 214));
        assert_eq!(diverging(1.0, 0.0), RGBColor(255, 255, 255));
        assert_eq!(diverging(0.0, 0.0), RGBColor(255, 255, 255));
    }

    fn placement_of(text: &str) -> Placement {
        Placement::of(
            &crate::scene::Scene::from_toml_str(text, "test")
                .unwrap()
                .network,
        )
    }

    /// A line of bodies is placed by its own layout: the seed's rods of
    /// lengths 0.2, 0.4, 0.4 start at 0, 0.2 and 0.6 and end at 1.
    #[test]
    fn a_line_of_bodies_is_placed_end_to_end() {
        let p = placement_of(crate::scene::SEED_EXAMPLE_1);
        assert!(p.is_line);
        assert_eq!(p.offsets, [0.0, 0.2, 0.6]);
        assert_eq!(p.width, 1.0);
        assert_eq!(p.axis_label(), "x along the line of bodies");
    }

    /// A branched network is placed side by side: rods of lengths 1, 1 and
    /// 1/2 (total 5/2) with gaps of 4 % of that, 1/10: offsets 0, 11/10,
    /// 22/10, and the width ends at the last rod's end, 27/10.
    #[test]
    fn a_branched_network_is_placed_side_by_side() {
        let p = placement_of(
            r#"
            [[segment]]
            name = "a"
            length = "1"
            area = "1"
            [[segment]]
            name = "b"
            length = "1"
            area = "1"
            [[segment]]
            name = "c"
            length = "1/2"
            area = "1"
            [[node]]
            name = "y"
            kind = "weld"
            ends = ["a.right", "b.left", "c.left"]
            [[node]]
            name = "fa"
            kind = "free"
            ends = ["a.left"]
            [[node]]
            name = "fb"
            kind = "free"
            ends = ["b.right"]
            [[node]]
            name = "fc"
            kind = "free"
            ends = ["c.right"]
            "#,
        );
        assert!(!p.is_line);
        let close = |a: f64, b: f64| (a - b).abs() < 1e-12;
        assert_eq!(p.offsets.len(), 3);
        for (got, want) in p.offsets.iter().zip([0.0, 1.1, 2.2]) {
            assert!(close(*got, want), "{:?}", p.offsets);
        }
        assert!(close(p.width, 2.7), "{}", p.width);
        assert!(p.axis_label().starts_with("x: segments side by side"));
    }
}
