//! State domains of the x–t plane and the per-segment extremes over them.
//!
//! In a segment the right-going wave is constant on bands `xi = t - x/c in
//! [s_i, s_{i+1})` (between two emissions of its left end) and the left-going
//! wave on bands `eta = t - (L - x)/c in [r_j, r_{j+1})`. A state domain is a
//! non-empty intersection of two such bands with the strip `0 <= x <= L`,
//! `0 <= t <= until`: in the `(xi, eta)` plane, a rectangle clipped by four
//! half-planes, which is a convex polygon with exact vertices.

use std::cmp::Ordering;

use crate::network::SegmentId;
use crate::number::Number;

use super::{History, Solution};

/// One state domain: constant `f` and `phi` over a convex polygon of the
/// x–t plane (x from the segment's left end), of positive area.
#[derive(Debug, Clone, PartialEq)]
pub struct Domain<T> {
    pub segment: SegmentId,
    /// Index of the right-going piece: 0 is the initial state, `i` follows
    /// the `i`-th emission of the left end.
    pub f_piece: usize,
    /// Index of the left-going piece, likewise for the right end.
    pub phi_piece: usize,
    pub f: T,
    pub phi: T,
    /// Vertices `(x, t)` in order around the polygon.
    pub vertices: Vec<(T, T)>,
}

impl<T: Number> Domain<T> {
    pub fn velocity(&self) -> T {
        self.f.plus(&self.phi)
    }

    /// `(phi - f) / c`.
    pub fn strain(&self, wave_speed: &T) -> T {
        self.phi.minus(&self.f).divided_by(wave_speed)
    }

    /// A point strictly inside the domain: the mean of its vertices.
    pub fn inner_point(&self) -> (T, T) {
        let n = T::from_integer(self.vertices.len() as i64);
        let (sx, st) =
            self.vertices.iter().fold((T::zero(), T::zero()), |(a, b), (x, t)| (a.plus(x), b.plus(t)));
        (sx.divided_by(&n), st.divided_by(&n))
    }

    /// Earliest and latest time of the domain.
    pub fn time_span(&self) -> (T, T) {
        let mut lo = self.vertices[0].1.clone();
        let mut hi = lo.clone();
        for (_, t) in &self.vertices[1..] {
            if t.total_cmp(&lo) == Ordering::Less {
                lo = t.clone();
            }
            hi = hi.max_of(t.clone());
        }
        (lo, hi)
    }
}

/// Where an extreme value is reached: the value and one domain reaching it.
#[derive(Debug, Clone, PartialEq)]
pub struct Extreme<T> {
    pub value: T,
    pub domain: Domain<T>,
}

/// The largest `|strain|` and `|velocity|` of a segment over its domains.
#[derive(Debug, Clone, PartialEq)]
pub struct SegmentExtremes<T> {
    pub segment: SegmentId,
    pub max_abs_strain: Option<Extreme<T>>,
    pub max_abs_velocity: Option<Extreme<T>>,
}

/// The constant pieces of a history over `[lo, hi]`: `(start, end, value)`.
fn pieces<'a, T: Number>(h: &'a History<T>, lo: &T, hi: &T) -> Vec<(T, T, &'a T)> {
    let mut out = Vec::with_capacity(h.emissions.len() + 1);
    let mut start = lo.clone();
    let mut value = &h.initial;
    for (t, v) in &h.emissions {
        out.push((start, t.clone(), value));
        start = t.clone();
        value = v;
    }
    out.push((start, hi.clone(), value));
    out
}

/// Clips a polygon in the `(xi, eta)` plane to `a xi + b eta <= c`
/// (Sutherland–Hodgman, exact).
fn clip<T: Number>(poly: &[(T, T)], a: i64, b: i64, c: &T) -> Vec<(T, T)> {
    let (a, b) = (T::from_integer(a), T::from_integer(b));
    let level = |p: &(T, T)| a.times(&p.0).plus(&b.times(&p.1)).minus(c);
    let mut out = Vec::with_capacity(poly.len() + 2);
    for i in 0..poly.len() {
        let p = &poly[i];
        let q = &poly[(i + 1) % poly.len()];
        let (lp, lq) = (level(p), level(q));
        let (inp, inq) = (!lp.is_positive(), !lq.is_positive());
        if inp {
            out.push(p.clone());
        }
        if inp != inq && !lp.is_zero() && !lq.is_zero() {
            let s = lp.divided_by(&lp.minus(&lq));
            out.push((p.0.plus(&s.times(&q.0.minus(&p.0))), p.1.plus(&s.times(&q.1.minus(&p.1)))));
        }
    }
    out.dedup();
    if out.len() > 1 && out.first() == out.last() {
        out.pop();
    }
    out
}

/// Twice the signed area of a polygon.
fn twice_area<T: Number>(poly: &[(T, T)]) -> T {
    (0..poly.len()).fold(T::zero(), |acc, i| {
        let (p, q) = (&poly[i], &poly[(i + 1) % poly.len()]);
        acc.plus(&p.0.times(&q.1).minus(&q.0.times(&p.1)))
    })
}

impl<T: Number> Solution<T> {
    /// Every state domain of a segment with positive area in `0 < t < until`,
    /// ordered by right-going piece, then left-going piece.
    pub fn domains(&self, s: SegmentId) -> Vec<Domain<T>> {
        let k = self.constants(s);
        let tau = &k.tau;
        let lo = T::zero().minus(tau);
        let hi = self.until.clone();
        let f_pieces = pieces(self.f_line(s), &lo, &hi);
        let phi_pieces = pieces(self.phi_line(s), &lo, &hi);
        let two = T::from_integer(2);
        // Strip bounds: -tau <= eta - xi <= tau, -tau <= xi + eta <= 2 until - tau.
        let top = two.times(&self.until).minus(tau);
        let mut out = Vec::new();
        let mut first = 0;
        for (i, (a1, a2, f)) in f_pieces.iter().enumerate() {
            if a1.total_cmp(a2).is_ge() {
                continue;
            }
            // Left-going pieces that can meet this band: b2 > a1 - tau and b1 < a2 + tau.
            let low = a1.minus(tau);
            while first < phi_pieces.len() && phi_pieces[first].1.total_cmp(&low).is_le() {
                first += 1;
            }
            let high = a2.plus(tau);
            for (j, (b1, b2, phi)) in phi_pieces.iter().enumerate().skip(first) {
                if b1.total_cmp(&high).is_ge() {
                    break;
                }
                if b1.total_cmp(b2).is_ge() {
                    continue;
                }
                let rect = vec![
                    (a1.clone(), b1.clone()),
                    (a2.clone(), b1.clone()),
                    (a2.clone(), b2.clone()),
                    (a1.clone(), b2.clone()),
                ];
                let mut poly = clip(&rect, -1, 1, tau);
                poly = clip(&poly, 1, -1, tau);
                poly = clip(&poly, -1, -1, tau);
                poly = clip(&poly, 1, 1, &top);
                if poly.len() < 3 || twice_area(&poly).is_zero() {
                    continue;
                }
                let vertices = poly
                    .iter()
                    .map(|(xi, eta)| {
                        let t = xi.plus(eta).plus(tau).divided_by(&two);
                        let x = k.wave_speed.times(&eta.minus(xi).plus(tau)).divided_by(&two);
                        (x, t)
                    })
                    .collect();
                out.push(Domain {
                    segment: s,
                    f_piece: i,
                    phi_piece: j,
                    f: (*f).clone(),
                    phi: (*phi).clone(),
                    vertices,
                });
            }
        }
        out
    }

    /// The extremes of one segment over its domains (the first domain in
    /// [`domains`](Self::domains) order that reaches each maximum).
    pub fn extremes(&self, s: SegmentId) -> SegmentExtremes<T> {
        let c = &self.constants(s).wave_speed;
        let mut strain: Option<Extreme<T>> = None;
        let mut velocity: Option<Extreme<T>> = None;
        for d in self.domains(s) {
            let e = d.strain(c).abs();
            let v = d.velocity().abs();
            if strain.as_ref().is_none_or(|m| e.total_cmp(&m.value) == Ordering::Greater) {
                strain = Some(Extreme { value: e, domain: d.clone() });
            }
            if velocity.as_ref().is_none_or(|m| v.total_cmp(&m.value) == Ordering::Greater) {
                velocity = Some(Extreme { value: v, domain: d });
            }
        }
        SegmentExtremes { segment: s, max_abs_strain: strain, max_abs_velocity: velocity }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use num_rational::BigRational;

    fn q(s: &str) -> BigRational {
        crate::number::parse_exact(s).unwrap()
    }

    #[test]
    fn clipping_a_square_by_a_diagonal_leaves_a_triangle() {
        let square = vec![(q("0"), q("0")), (q("1"), q("0")), (q("1"), q("1")), (q("0"), q("1"))];
        let tri = clip(&square, 1, 1, &q("1"));
        assert_eq!(tri, vec![(q("0"), q("0")), (q("1"), q("0")), (q("0"), q("1"))]);
        assert_eq!(twice_area(&tri), q("1"));
    }

    #[test]
    fn clipping_through_a_vertex_keeps_no_sliver() {
        let square = vec![(q("0"), q("0")), (q("1"), q("0")), (q("1"), q("1")), (q("0"), q("1"))];
        let point = clip(&square, 1, 1, &q("0"));
        assert!(point.len() < 3 || twice_area(&point) == q("0"));
    }
}
