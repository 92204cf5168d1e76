//! State domains of the x–t plane and the per-segment extremes over them.
//!
//! In a segment the right-going wave is constant on bands `xi = t - x/c in
//! [s_i, s_{i+1})` (between two emissions of its left end) and the left-going
//! wave on bands `eta = t - (L - x)/c in [r_j, r_{j+1})`. A state domain is a
//! non-empty intersection of two such bands with the strip `0 <= x <= L`,
//! `0 <= t <= until`: in the `(xi, eta)` plane, a rectangle clipped by four
//! half-planes, which is a convex polygon with exact vertices.
//!
//! [`SegmentDomains`] indexes the domains of a segment without building
//! them (`cells`); the per-segment extremes are read off that index with
//! range queries (`extremes`, `range_arg`), so that neither counting nor
//! the maxima visit every domain; `keys` says how the index orders a
//! window's times (exact integer keys where they are word fractions over
//! one denominator, P-009-keys). `reference` keeps the plain enumeration
//! of every pair of pieces, the slow reference both are checked against
//! (P-009).

mod cells;
mod extremes;
mod keys;
mod range_arg;
mod reference;

pub use cells::{DrawnDomain, SegmentDomains};
pub use extremes::{Extreme, MaximaSearch, SCAN_FACTOR, SegmentExtremes};

use cells::Cell;

use std::cmp::Ordering;

use crate::network::SegmentId;
use crate::number::{Enclosure, Number};

use super::{Solution, strain_of, velocity_of};

/// One state domain: constant `f` and `phi` over a convex polygon of the
/// x–t plane (x from the segment's left end), of positive area.
#[derive(Debug, Clone, PartialEq)]
pub struct Domain<T> {
    /// The segment the domain lies in.
    pub segment: SegmentId,
    /// Index of the right-going piece: 0 is the initial state, `i` follows
    /// the `i`-th emission of the left end.
    pub f_piece: usize,
    /// Index of the left-going piece, likewise for the right end.
    pub phi_piece: usize,
    /// The right-going wave `f` over the domain.
    pub f: T,
    /// The left-going wave `phi` over the domain.
    pub phi: T,
    /// Vertices `(x, t)` in order around the polygon.
    pub vertices: Vec<(T, T)>,
}

impl<T: Number> Domain<T> {
    /// `f + phi`.
    pub fn velocity(&self) -> T {
        velocity_of(&self.f, &self.phi)
    }

    /// `(phi - f) / c`.
    pub fn strain(&self, wave_speed: &T) -> T {
        strain_of(&self.f, &self.phi, wave_speed)
    }

    /// A point strictly inside the domain: the mean of its vertices.
    pub fn inner_point(&self) -> (T, T) {
        let count = self.vertices.len();
        let n = T::from_integer(count as i64);
        let (sx, st) = self
            .vertices
            .iter()
            .fold((T::zero(), T::zero()), |(a, b), (x, t)| {
                (a.plus(x), b.plus(t))
            });
        // Most domains are whole rectangles of four vertices: an exact
        // quarter is two halvings, no general division.
        let mean = |sum: T| {
            if T::EXACT && count == 4 {
                sum.halved().halved()
            } else {
                sum.divided_by(&n)
            }
        };
        (mean(sx), mean(st))
    }

    /// The area of the domain in the x–t plane.
    pub fn area(&self) -> T {
        twice_area(&self.vertices)
            .abs()
            .divided_by(&T::from_integer(2))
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

/// The sign of a coefficient of a clipping half-plane.
#[derive(Debug, Clone, Copy)]
enum Sign {
    Plus,
    Minus,
}

/// Clips a polygon in the `(xi, eta)` plane to `a xi + b eta <= c`
/// (Sutherland–Hodgman, exact).
fn clip<T: Number>(poly: &[(T, T)], a: Sign, b: Sign, c: &T) -> Vec<(T, T)> {
    // Each vertex's level `a xi + b eta - c` once, by signs (the same
    // roundings as multiplying by ±1, which is exact).
    let signed = |s: Sign, v: &T| match s {
        Sign::Plus => v.clone(),
        Sign::Minus => v.negated(),
    };
    let levels: Vec<T> = poly
        .iter()
        .map(|p| signed(a, &p.0).plus(&signed(b, &p.1)).minus(c))
        .collect();
    let mut out = Vec::with_capacity(poly.len() + 2);
    for i in 0..poly.len() {
        let p = &poly[i];
        let q = &poly[(i + 1) % poly.len()];
        let (lp, lq) = (&levels[i], &levels[(i + 1) % poly.len()]);
        let (inp, inq) = (!lp.is_positive(), !lq.is_positive());
        if inp {
            out.push(p.clone());
        }
        if inp != inq && !lp.is_zero() && !lq.is_zero() {
            let s = lp.divided_by(&lp.minus(lq));
            out.push((
                p.0.plus(&s.times(&q.0.minus(&p.0))),
                p.1.plus(&s.times(&q.1.minus(&p.1))),
            ));
        }
    }
    out.dedup();
    if out.len() > 1 && out.first() == out.last() {
        out.pop();
    }
    out
}

/// A polygon in the `(xi, eta)` plane clipped to the strip `-tau <= eta -
/// xi <= tau`, `-tau <= xi + eta <= top` (`top = 2 until - tau`).
fn clip_to_strip<T: Number>(poly: &[(T, T)], tau: &T, top: &T) -> Vec<(T, T)> {
    clip_to_strip_but(poly.to_vec(), tau, top, [false; 4])
}

/// The strip's four half-planes, in the order of [`clip_to_strip`]: the
/// signs of `xi` and `eta` in `a xi + b eta <= c`, and whether `c` is `top`
/// (else `tau`).
const HALF_PLANES: [(Sign, Sign, bool); 4] = [
    (Sign::Minus, Sign::Plus, false),
    (Sign::Plus, Sign::Minus, false),
    (Sign::Minus, Sign::Minus, false),
    (Sign::Plus, Sign::Plus, true),
];

/// [`clip_to_strip`], without the clips by the half-planes `inside` marks:
/// a polygon inside a half-plane is its own clip by it (every vertex kept,
/// no edge crossing), and so is every part of it the other clips leave.
fn clip_to_strip_but<T: Number>(
    mut poly: Vec<(T, T)>,
    tau: &T,
    top: &T,
    inside: [bool; 4],
) -> Vec<(T, T)> {
    for (&(a, b, at_top), inside) in HALF_PLANES.iter().zip(inside) {
        if !inside {
            poly = clip(&poly, a, b, if at_top { top } else { tau });
        }
    }
    poly
}

/// Which of the strip's half-planes (in the order of [`HALF_PLANES`]) a
/// rectangle `[a1, a2] x [b1, b2]` of exact integer keys (P-009-keys)
/// lies in, `tau` and `top` keyed alike: the tests of [`surely_inside`],
/// exact, touching included.
pub(crate) fn inside_by_keys(
    (a1, a2): (f64, f64),
    (b1, b2): (f64, f64),
    (tau, top): (f64, f64),
) -> [bool; 4] {
    [
        b2 - a1 <= tau,
        a2 - b1 <= tau,
        -(a1 + b1) <= tau,
        a2 + b2 <= top,
    ]
}

/// Which of the strip's half-planes (in the order of [`HALF_PLANES`]) a
/// cell's rectangle `[a1, a2] x [b1, b2]` lies in, as shown by `f64`
/// enclosures of its corners (P-019-enclosure): `b2 - a1 <= tau`, `a2 - b1
/// <= tau`, `-(a1 + b1) <= tau` and `a2 + b2 <= top`. Every corner's level
/// is then at most 0 for that half-plane, so its clip keeps the rectangle
/// as it is (its corners are distinct: a cell's pieces have length).
/// `false` where the enclosures cannot tell.
fn surely_inside<T: Number>(cell: &Cell<'_, T>, tau: &T, top: &T) -> [bool; 4] {
    let check = || -> Option<[bool; 4]> {
        let (a1, a2) = (Enclosure::of(cell.xi.0)?, Enclosure::of(cell.xi.1)?);
        let (b1, b2) = (Enclosure::of(cell.eta.0)?, Enclosure::of(cell.eta.1)?);
        let (tau, top) = (Enclosure::of(tau)?, Enclosure::of(top)?);
        let at_most = |x: Option<Enclosure>, bound: Enclosure| {
            x.and_then(|x| x.minus(bound)).is_some_and(|d| d.hi <= 0.0)
        };
        Some([
            at_most(b2.minus(a1), tau),
            at_most(a2.minus(b1), tau),
            at_most(a1.plus(b1).and_then(|s| Enclosure::ZERO.minus(s)), tau),
            at_most(a2.plus(b2), top),
        ])
    };
    check().unwrap_or([false; 4])
}

/// A cell's rectangle `[a1, a2] x [b1, b2]` in the `(xi, eta)` plane, its
/// corners in order around it.
fn rectangle<T: Clone>((a1, a2): (&T, &T), (b1, b2): (&T, &T)) -> Vec<(T, T)> {
    vec![
        (a1.clone(), b1.clone()),
        (a2.clone(), b1.clone()),
        (a2.clone(), b2.clone()),
        (a1.clone(), b2.clone()),
    ]
}

/// The point `(x, t)` of a segment of travel time `tau` and wave speed `c`
/// where `xi = t - x/c` and `eta = t - (L - x)/c`: `t = (xi + eta + tau) /
/// 2`, `x = c (eta - xi + tau) / 2`.
fn place_of<T: Number>(xi: &T, eta: &T, tau: &T, c: &T) -> (T, T) {
    if T::EXACT {
        // `eta + tau` serves both (the same values, one addition fewer).
        let w = eta.plus(tau);
        return (c.times(&w.minus(xi)).halved(), xi.plus(&w).halved());
    }
    // `f64`: the roundings it has always had.
    let t = xi.plus(eta).plus(tau).halved();
    let x = c.times(&eta.minus(xi).plus(tau)).halved();
    (x, t)
}

/// Twice the signed area of a polygon.
fn twice_area<T: Number>(poly: &[(T, T)]) -> T {
    (0..poly.len()).fold(T::zero(), |acc, i| {
        let (p, q) = (&poly[i], &poly[(i + 1) % poly.len()]);
        acc.plus(&p.0.times(&q.1).minus(&q.0.times(&p.1)))
    })
}

impl<T: Number> Solution<T> {
    /// `2 until - tau`, the top in `xi + eta` of segment `s`'s strip up
    /// to `until`.
    pub(crate) fn strip_top(&self, s: SegmentId, until: &T) -> T {
        T::from_integer(2)
            .times(until)
            .minus(&self.constants(s).tau)
    }

    /// The polygon of a cell, clipped exactly to the strip `0 <= t <=
    /// until`, in `(x, t)`; `top` is `2 until - tau`.
    pub(crate) fn domain_of(&self, s: SegmentId, cell: &Cell<'_, T>, top: &T) -> Domain<T> {
        let k = self.constants(s);
        let tau = &k.tau;
        let rect = rectangle(cell.xi, cell.eta);
        // Strip: -tau <= eta - xi <= tau, -tau <= xi + eta <= 2 until - tau.
        // Most cells lie inside it (all but those at the segment's ends and
        // at t = 0 and until): with exact numbers, enclosures of the corners
        // show it, and every clip would keep the rectangle whole.
        let poly = if T::EXACT {
            // Exactly where the index's keys are exact (P-009-keys), else
            // where enclosures show it.
            let inside = cell.inside.unwrap_or_else(|| surely_inside(cell, tau, top));
            clip_to_strip_but(rect, tau, top, inside)
        } else {
            clip_to_strip(&rect, tau, top)
        };
        // Exact cells have positive area. An inexact backend's zero test has
        // a tolerance, and a genuine but tiny cell may fall within it.
        debug_assert!(
            !T::EXACT || (poly.len() >= 3 && !twice_area(&poly).is_zero()),
            "cells have positive area"
        );
        let vertices = poly
            .iter()
            .map(|(xi, eta)| place_of(xi, eta, tau, &k.wave_speed))
            .collect();
        Domain {
            segment: s,
            f_piece: cell.f_piece,
            phi_piece: cell.phi_piece,
            f: cell.f.clone(),
            phi: cell.phi.clone(),
            vertices,
        }
    }

    /// Every state domain of a segment with positive area in `0 < t < until`,
    /// ordered by right-going piece, then left-going piece.
    pub fn domains(&self, s: SegmentId) -> Vec<Domain<T>> {
        let mut out = Vec::new();
        self.for_each_domain(s, |d| out.push(d));
        out
    }

    /// Calls `visit` for every state domain of a segment, in the order of
    /// [`domains`](Self::domains), building one polygon at a time: a listing
    /// of many domains streams without holding them all.
    pub fn for_each_domain(&self, s: SegmentId, visit: impl FnMut(Domain<T>)) {
        self.segment_domains(s).for_each(visit);
    }

    /// How many state domains [`domains`](Self::domains) would return,
    /// without building them.
    pub fn domain_count(&self, s: SegmentId) -> usize {
        self.segment_domains(s).len()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use num_rational::BigRational;

    use crate::number::q;

    /// The domains of a segment tile its strip `[0, L] x [0, until]`: their
    /// areas add up to `L * until` exactly, so none is missed or counted
    /// twice, and each has positive area.
    #[test]
    fn domains_tile_the_strip_of_every_segment() {
        use crate::engine::{SolveOptions, solve};
        let scene = crate::scene::Scene::seed_example_1();
        for until in ["0", "1/7", "4/5", "37/20", "6"] {
            let sol = solve::<BigRational>(&scene.network, "seed", &SolveOptions::until(q(until)))
                .unwrap();
            for s in scene.network.segment_ids() {
                let domains = sol.domains(s);
                assert_eq!(domains.len(), sol.domain_count(s));
                assert_eq!(domains, sol.domains_by_enumeration(s));
                assert_eq!(sol.extremes(s), sol.extremes_by_enumeration(s));
                let total: BigRational = domains.iter().map(|d| d.area()).sum();
                assert_eq!(
                    total,
                    &scene.network.segment(s).length * q(until),
                    "until {until}"
                );
                assert!(domains.iter().all(|d| d.area() > q("0")));
            }
        }
    }

    proptest::proptest! {
        /// P-019-enclosure: where the enclosures show a cell's rectangle
        /// inside one of the strip's half-planes it is, and the clips
        /// without those half-planes are the four clips; rectangles are
        /// drawn around the strip's edges, some touching or crossing them
        /// exactly.
        #[test]
        fn the_clips_a_rectangle_is_surely_inside_change_nothing(
            corners in proptest::collection::vec((-40i64..40, 1i64..8), 4),
            tau in 1i64..20,
            top in 10i64..40,
        ) {
            let v: Vec<BigRational> = corners
                .iter()
                .map(|&(n, d)| BigRational::new(n.into(), d.into()))
                .collect();
            let (a1, a2) = if v[0] < v[1] { (&v[0], &v[1]) } else { (&v[1], &v[0]) };
            let (b1, b2) = if v[2] < v[3] { (&v[2], &v[3]) } else { (&v[3], &v[2]) };
            proptest::prop_assume!(a1 < a2 && b1 < b2);
            let (tau, top) = (q(&tau.to_string()), q(&top.to_string()));
            let zero = q("0");
            let cell = Cell { f_piece: 0, phi_piece: 0, f: &zero, phi: &zero, xi: (a1, a2), eta: (b1, b2), inside: None };
            let rect = vec![
                (a1.clone(), b1.clone()),
                (a2.clone(), b1.clone()),
                (a2.clone(), b2.clone()),
                (a1.clone(), b2.clone()),
            ];
            let inside = [b2 - a1 <= tau, a2 - b1 <= tau, -(a1 + b1) <= tau, a2 + b2 <= top];
            let sure = surely_inside(&cell, &tau, &top);
            for k in 0..4 {
                proptest::prop_assert!(!sure[k] || inside[k], "half-plane {}", k);
            }
            proptest::prop_assert_eq!(
                clip_to_strip_but(rect.clone(), &tau, &top, sure),
                clip_to_strip(&rect, &tau, &top)
            );
            // The exact decisions too, touching included (P-009-keys).
            proptest::prop_assert_eq!(
                clip_to_strip_but(rect.clone(), &tau, &top, inside),
                clip_to_strip(&rect, &tau, &top)
            );
            if sure == [true; 4] {
                proptest::prop_assert_eq!(clip_to_strip(&rect, &tau, &top), rect);
            }
        }
    }

    /// By hand: the unit square `[0, 1]^2` lies inside the strip of `tau =
    /// 2` and top 10 and is surely so; against `tau = 1` it touches the
    /// edges `eta - xi = 1` and `xi - eta = 1` at two corners, which the
    /// enclosures cannot tell from crossing them (the clips keep it whole
    /// too).
    #[test]
    fn a_rectangle_touching_the_strip_is_left_to_the_clips() {
        let (zero, one) = (q("0"), q("1"));
        let cell = Cell {
            f_piece: 0,
            phi_piece: 0,
            f: &zero,
            phi: &zero,
            xi: (&zero, &one),
            eta: (&zero, &one),
            inside: None,
        };
        assert_eq!(surely_inside(&cell, &q("2"), &q("10")), [true; 4]);
        assert_eq!(
            surely_inside(&cell, &q("1"), &q("10")),
            [false, false, true, true]
        );
        // Against top 1 the square crosses `xi + eta = 1`: that clip alone
        // is made, and leaves the triangle below the diagonal.
        assert_eq!(
            surely_inside(&cell, &q("2"), &q("1")),
            [true, true, true, false]
        );
        let square = vec![
            (q("0"), q("0")),
            (q("1"), q("0")),
            (q("1"), q("1")),
            (q("0"), q("1")),
        ];
        assert_eq!(clip_to_strip(&square, &q("1"), &q("10")), square);
    }

    /// The inner point is the mean of the vertices whatever their number:
    /// a triangle, a quadrilateral (two halvings with exact numbers) and a
    /// pentagon, on every backend.
    #[test]
    fn the_inner_point_is_the_mean_of_the_vertices() {
        fn mean_of<T: Number>(vertices: &[(&str, &str)]) -> (String, String) {
            let domain = Domain {
                segment: SegmentId(0),
                f_piece: 0,
                phi_piece: 0,
                f: T::zero(),
                phi: T::zero(),
                vertices: vertices
                    .iter()
                    .map(|(x, t)| (T::from_rational(&q(x)), T::from_rational(&q(t))))
                    .collect(),
            };
            let (x, t) = domain.inner_point();
            (x.exact_text(), t.exact_text())
        }
        type Point<'a> = (&'a str, &'a str);
        let shapes: [(&[Point], Point); 3] = [
            (&[("0", "0"), ("1", "0"), ("0", "1")], ("1/3", "1/3")),
            (
                &[("0", "0"), ("1", "0"), ("1", "1"), ("0", "3")],
                ("1/2", "1"),
            ),
            (
                &[("0", "0"), ("2", "0"), ("2", "1"), ("1", "2"), ("0", "1")],
                ("1", "4/5"),
            ),
        ];
        for (vertices, (x, t)) in shapes {
            let want = (x.to_string(), t.to_string());
            assert_eq!(mean_of::<BigRational>(vertices), want);
            assert_eq!(mean_of::<crate::number::SmallRational>(vertices), want);
            let (fx, ft) = mean_of::<f64>(vertices);
            let close =
                |a: &str, b: &str| (a.parse::<f64>().unwrap() - q(b).to_f64()).abs() < 1e-15;
            assert!(close(&fx, x) && close(&ft, t), "{fx} {ft}");
        }
    }

    #[test]
    fn clipping_a_square_by_a_diagonal_leaves_a_triangle() {
        let square = vec![
            (q("0"), q("0")),
            (q("1"), q("0")),
            (q("1"), q("1")),
            (q("0"), q("1")),
        ];
        let tri = clip(&square, Sign::Plus, Sign::Plus, &q("1"));
        assert_eq!(
            tri,
            vec![(q("0"), q("0")), (q("1"), q("0")), (q("0"), q("1"))]
        );
        assert_eq!(twice_area(&tri), q("1"));
    }

    #[test]
    fn clipping_through_a_vertex_keeps_no_sliver() {
        let square = vec![
            (q("0"), q("0")),
            (q("1"), q("0")),
            (q("1"), q("1")),
            (q("0"), q("1")),
        ];
        let point = clip(&square, Sign::Plus, Sign::Plus, &q("0"));
        assert!(point.len() < 3 || twice_area(&point) == q("0"));
    }

    /// A polygon touching the line at one vertex keeps that vertex alone:
    /// the square `[0, 1]^2` against `xi + eta <= 0` has only `(0, 0)` on
    /// the kept side, and no edge crosses the line (both crossings would
    /// start at that vertex, of level 0).
    #[test]
    fn clipping_to_a_single_vertex_keeps_that_vertex() {
        let square = vec![
            (q("0"), q("0")),
            (q("1"), q("0")),
            (q("1"), q("1")),
            (q("0"), q("1")),
        ];
        assert_eq!(
            clip(&square, Sign::Plus, Sign::Plus, &q("0")),
            vec![(q("0"), q("0"))]
        );
    }

    /// With `f64` an intersection within half a unit in the last place of a
    /// vertex rounds onto it. Clipping the square `[2^26, 2^26 + 1]^2` by
    /// `eta - xi <= 2e-9` (a level beyond the backend's tolerance of
    /// `1e-9`) crosses the top edge `2e-9` left of `(2^26 + 1, 2^26 + 1)`
    /// and the left edge `2e-9` above `(2^26, 2^26)`, both within half an
    /// ulp of `2^26` (`2^-27 ≈ 7.5e-9`): each crossing rounds onto its
    /// edge's end, and the polygon is the triangle below the diagonal with
    /// each vertex once, the last not repeating the first.
    #[test]
    fn a_crossing_rounded_onto_the_first_vertex_is_not_repeated() {
        let (a, b) = (2f64.powi(26), 2f64.powi(26) + 1.0);
        let square = vec![(a, a), (b, a), (b, b), (a, b)];
        assert_eq!(
            clip(&square, Sign::Minus, Sign::Plus, &2e-9),
            vec![(a, a), (b, a), (b, b)]
        );
    }
}
