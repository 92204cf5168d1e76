//! Which pairs of pieces of a segment's two line histories form state
//! domains: for every right-going piece, one contiguous run of left-going
//! pieces, found by binary search (P-009).

use std::borrow::Cow;
use std::cmp::Ordering;

use crate::network::SegmentId;
use crate::number::Number;

use super::super::{History, Solution};
use super::keys::TimeKeys;

/// A non-empty constant piece of one line's history within the strip's
/// range of emission times `[-tau, until]`.
pub(crate) struct Piece<'a, T: Clone> {
    /// 0 for the initial value, `i` after the `i`-th emission.
    pub(crate) index: usize,
    /// The emission that starts it, `None` for the window's bottom
    /// ([`SegmentDomains::start`] reads either).
    start: Option<&'a T>,
    /// The emission that ends it, `None` for the window's top.
    end: Option<&'a T>,
    pub(crate) value: &'a T,
    /// The keys of `start` and `end` ([`TimeKeys`]), for cheap comparisons.
    start_key: f64,
    end_key: f64,
}

/// A domain before its polygon is built: the indices of its two pieces and
/// their intervals of emission time.
pub(crate) struct Cell<'a, T> {
    pub(crate) f_piece: usize,
    pub(crate) phi_piece: usize,
    pub(crate) f: &'a T,
    pub(crate) phi: &'a T,
    pub(crate) xi: (&'a T, &'a T),
    pub(crate) eta: (&'a T, &'a T),
    /// Which of the strip's half-planes the rectangle lies in, decided
    /// exactly from integer keys (P-009-keys), in the order of the clips;
    /// `None` where the keys are approximations.
    pub(crate) inside: Option<[bool; 4]>,
}

/// `a < b`, and not merely by rounding: for exact numbers plain `<`; an
/// inexact backend's [`Number::coincides`] keeps slivers that rounding
/// opens between pieces that meet exactly from passing for domains.
pub(crate) fn before<T: Number>(a: &T, b: &T) -> bool {
    a.total_cmp(b) == Ordering::Less && !a.coincides(b)
}

/// A bound `x - y` known by an approximation, compared exactly only when a
/// comparison with it is too close to call from the approximations: by
/// the backend's word cross-multiplication where it has one
/// ([`Number::cmp_difference_fast`]), else against the difference formed
/// once.
struct Lazy<'a, T> {
    approx: f64,
    /// Whether `approx` is exact, from exact keys (P-009-keys): then it
    /// decides every comparison.
    exact: bool,
    /// The magnitude the approximation's error is relative to.
    scale: f64,
    value: Option<T>,
    x: &'a T,
    y: &'a T,
}

impl<'a, T: Number> Lazy<'a, T> {
    /// `approx` is the bound computed in `f64` from `terms`, each a time's
    /// key ([`TimeKeys`]): with approximate keys (conversions, a unit or so
    /// in the last place off) its error is a few units in the last place of
    /// the largest term; with integer keys it is exact.
    fn new(keys: TimeKeys, approx: f64, terms: &[f64], (x, y): (&'a T, &'a T)) -> Self {
        let exact = keys.exact();
        let scale = if exact {
            0.0
        } else {
            terms.iter().fold(approx.abs(), |m, t| m.max(t.abs()))
        };
        Lazy {
            approx,
            exact,
            scale,
            value: None,
            x,
            y,
        }
    }

    /// The order of `p` against the bound.
    fn cmp(&mut self, p: &T, p_approx: f64) -> Ordering {
        if self.exact {
            return p_approx.total_cmp(&self.approx);
        }
        let scale = self.scale.max(p_approx.abs());
        let trusted = scale.is_finite() && scale >= f64::MIN_POSITIVE;
        if trusted && (p_approx - self.approx).abs() > 1e-12 * scale {
            return p_approx.total_cmp(&self.approx);
        }
        if self.value.is_none()
            && let Some(order) = p.cmp_difference_fast(self.x, self.y)
        {
            return order;
        }
        let (x, y) = (self.x, self.y);
        p.total_cmp(self.value.get_or_insert_with(|| x.minus(y)))
    }
}

/// The constant pieces of a history over `[lo, hi]`, with the index
/// [`super::Domain::f_piece`] counts them by (piece `i` follows the `i`-th
/// emission when `lo` is before every emission).
pub(crate) fn pieces<'a, T: Number>(
    h: &'a History<T>,
    lo: &T,
    hi: &T,
) -> Vec<(Cow<'a, T>, Cow<'a, T>, &'a T)> {
    let bound =
        |b: Option<&'a T>, window: &T| b.map_or_else(|| Cow::Owned(window.clone()), Cow::Borrowed);
    h.pieces_over(lo, hi)
        .map(|(a, b, value)| (bound(a, lo), bound(b, hi), value))
        .collect()
}

/// The state domains of one segment, indexed but not built: for each
/// right-going piece, the run of left-going pieces it forms a domain with.
/// Counting them, listing them and finding the extremes over them all start
/// from this index, which takes `O((n_f + n_phi) log n_phi)` work.
pub struct SegmentDomains<'a, T: Clone> {
    pub(crate) solution: &'a Solution<T>,
    pub(crate) segment: SegmentId,
    /// Non-empty right-going pieces.
    pub(crate) f: Vec<Piece<'a, T>>,
    /// Non-empty left-going pieces.
    pub(crate) phi: Vec<Piece<'a, T>>,
    /// Per right-going piece (in `f` order), the run `[from, to)` of `phi`
    /// it forms domains with (empty when `to <= from`).
    pub(crate) runs: Vec<(usize, usize)>,
    /// The window's bottom `-tau`, where the first pieces start.
    lo: T,
    /// `until - tau` and its key: right-going pieces ending by
    /// then meet no domain clipped by `t = until`.
    last_full: (T, f64),
    /// The window's top: the domains are those of `0 < t < until`.
    pub(crate) until: T,
    /// How the pieces' times are keyed.
    keys: TimeKeys,
    /// The strip's top in `xi + eta`, `2 until - tau`, and the keys of
    /// `tau` and of the top.
    pub(crate) top: T,
    bound_keys: (f64, f64),
}

/// The non-empty constant pieces of a history over `[lo, hi]`, as
/// [`pieces`] counts them, read in one pass over the history.
fn non_empty<'a, T: Number>(
    h: &'a History<T>,
    (lo, hi): (&T, &T),
    inside: &'a [(T, T)],
    keys: TimeKeys,
) -> Vec<Piece<'a, T>> {
    let pieces = h.pieces_within(inside, lo);
    let mut out = Vec::with_capacity(pieces.len());
    // Consecutive pieces share their boundary: one key each.
    let mut start_key = keys.of(lo);
    let hi_key = keys.of(hi);
    for (index, (start, end, value)) in pieces.enumerate() {
        let end_key = end.map_or(hi_key, |e| keys.of(e));
        let (a, b) = (start.unwrap_or(lo), end.unwrap_or(hi));
        // Exact: decided by the keys unless too close to call.
        let has_length = if T::EXACT {
            keys.order::<T>(a, start_key, b, end_key).is_lt()
        } else {
            before::<T>(a, b)
        };
        if has_length {
            out.push(Piece {
                index,
                start_key,
                end_key,
                start,
                end,
                value,
            });
        }
        start_key = end_key;
    }
    out
}

impl<T: Number> Solution<T> {
    /// The state domains of a segment with positive area in `0 < t <
    /// until`, indexed (see [`SegmentDomains`]).
    pub fn segment_domains(&self, s: SegmentId) -> SegmentDomains<'_, T> {
        self.segment_domains_to(s, &self.until)
    }

    /// The state domains of a segment with positive area in `0 < t <
    /// until` for an earlier `until` (at most the run's): exactly those of
    /// the run stopped there ([`Solution::up_to`]), since nothing after
    /// `until` enters the window, without copying the histories.
    pub fn segment_domains_to<'a>(&'a self, s: SegmentId, until: &T) -> SegmentDomains<'a, T> {
        let tau = &self.constants(s).tau;
        let lo = T::zero().minus(tau);
        let (f_line, phi_line) = (self.f_line(s), self.phi_line(s));
        // The window's emissions, and from their times its keys
        // (P-009-keys).
        let (f_inside, phi_inside) = (
            f_line.emissions_inside(&lo, until),
            phi_line.emissions_inside(&lo, until),
        );
        let keys = TimeKeys::for_window(tau, until, [f_inside, phi_inside]);
        let last_full = until.minus(tau);
        let last_full_x = keys.of(&last_full);
        let top = self.strip_top(s, until);
        let (top_x, tau_x) = (keys.of(&top), keys.of(tau));
        let mut index = SegmentDomains {
            solution: self,
            segment: s,
            f: Vec::new(),
            phi: Vec::new(),
            runs: Vec::new(),
            lo,
            last_full: (last_full, last_full_x),
            until: until.clone(),
            keys,
            top,
            bound_keys: (tau_x, top_x),
        };
        if !until.is_positive() {
            return index; // the strip has no area
        }
        let window = (&index.lo, until);
        index.f = non_empty(f_line, window, f_inside, keys);
        index.phi = non_empty(phi_line, window, phi_inside, keys);
        // Each run's bounds (A) and (B) grow with the right-going piece:
        // the search for the next starts from the last (galloping).
        let mut hint = (0, 0);
        index.runs = index
            .f
            .iter()
            .map(|p| {
                let (run, bounds) = index.run(p, (tau, tau_x), (&index.top, top_x), hint);
                hint = bounds;
                run
            })
            .collect();
        index
    }
}

impl<'a, T: Number> SegmentDomains<'a, T> {
    /// The left-going pieces whose band meets the band of `f` in a region
    /// of positive area of the strip. Both the open rectangle of the two
    /// bands and the strip are convex, so they share an open region exactly
    /// when their projections overlap as open intervals on each edge
    /// normal: `eta - xi` in `(-tau, tau)` and `xi + eta` in
    /// `(-tau, 2 until - tau)` (the pieces already lie in the strip's range
    /// of `xi` and `eta`). Each of the four conditions holds on a prefix or
    /// a suffix of the (increasing) left-going pieces, so together they
    /// hold on one run; the corner conditions at `t = 0` and `t = until`
    /// move that run's ends against the others, so each end is found by
    /// its own search rather than by a sliding window.
    /// The run `[from, to)` of one right-going piece, and its bounds (A)
    /// and (B) alone, the `hint` of the next piece's searches.
    fn run(
        &self,
        f: &Piece<'a, T>,
        (tau, tau_x): (&T, f64),
        top: (&T, f64),
        hint: (usize, usize),
    ) -> ((usize, usize), (usize, usize)) {
        let lo = &self.lo;
        let (a1, a2) = (self.start(f), self.end(f));
        let phi = &self.phi;
        if !T::EXACT {
            // Rounded sums are compared as the enumeration compares them,
            // so an inexact backend finds exactly the domains it lists.
            let low = a1.minus(tau);
            let high = a2.plus(tau);
            let (a, b) = (
                partition_point_near(phi, hint.0, |p| !before::<T>(&low, self.end(p))),
                partition_point_near(phi, hint.1, |p| before::<T>(self.start(p), &high)),
            );
            return (
                (
                    a.max(phi.partition_point(|p| !before::<T>(lo, &a2.plus(self.end(p))))),
                    b.min(phi.partition_point(|p| before::<T>(&a1.plus(self.start(p)), top.0))),
                ),
                (a, b),
            );
        }
        // Exact: each bound is a sum known first by its approximation and
        // compared exactly only when a comparison is too close to call
        // (P-009).
        let (a1, a2): (&T, &T) = (a1, a2);
        // (A) eta_end > xi_start - tau
        let keys = self.keys;
        let mut low = Lazy::new(keys, f.start_key - tau_x, &[f.start_key, tau_x], (a1, tau));
        let from = partition_point_near(phi, hint.0, |p| low.cmp(self.end(p), p.end_key).is_le());
        // (B) eta_start < xi_end + tau
        let mut high = Lazy::new(keys, f.end_key + tau_x, &[f.end_key, tau_x], (a2, lo));
        let mut to = partition_point_near(phi, hint.1, |p| {
            high.cmp(self.start(p), p.start_key).is_lt()
        });
        let bounds = (from, to);
        // (C) xi_end + eta_end > -tau never binds (P-009): every piece
        // but the initial one has a1 >= 0, and then (A) implies it; the
        // initial one ends at a2 >= 0 (an emission, at t >= 0, or until),
        // and every left-going piece ends after -tau.
        debug_assert!(!a2.is_negative(), "a right-going piece ends at t >= 0");
        // The corner (D) is a lazy bound too: near t = until every piece of
        // the last `tau` meets it, and its exact corner would be a sum of
        // long times computed for comparisons the floats decide.
        // (D) xi_start + eta_start < 2 until - tau: implied by (B) unless
        // the piece ends after until - tau (a2 <= until - tau otherwise).
        let (last_full, last_full_x) = &self.last_full;
        if keys
            .order::<T>(a2, f.end_key, last_full, *last_full_x)
            .is_gt()
        {
            let (top, top_x) = top;
            let mut corner = Lazy::new(keys, top_x - f.start_key, &[top_x, f.start_key], (top, a1));
            to = to.min(phi.partition_point(|p| corner.cmp(self.start(p), p.start_key).is_lt()));
        }
        ((from, to), bounds)
    }

    /// Where a piece starts: its emission, or the window's bottom.
    fn start<'s>(&'s self, p: &Piece<'s, T>) -> &'s T {
        p.start.unwrap_or(&self.lo)
    }

    /// Where a piece ends: its emission, or the window's top `until`.
    fn end<'s>(&'s self, p: &Piece<'s, T>) -> &'s T {
        p.end.unwrap_or(&self.until)
    }

    /// The segment these domains belong to.
    pub fn segment(&self) -> SegmentId {
        self.segment
    }

    /// How many state domains the segment has.
    pub fn len(&self) -> usize {
        self.runs
            .iter()
            .map(|&(from, to)| to.saturating_sub(from))
            .sum()
    }

    /// Whether the segment has no state domain (`until = 0`).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The cell of right-going piece `i` and left-going piece `j` (both in
    /// the order of the non-empty pieces).
    pub(crate) fn cell(&self, i: usize, j: usize) -> Cell<'_, T> {
        let (f, phi) = (&self.f[i], &self.phi[j]);
        // Exact keys decide the half-planes exactly, touching included.
        let inside = self.keys.exact().then(|| {
            super::inside_by_keys(
                (f.start_key, f.end_key),
                (phi.start_key, phi.end_key),
                self.bound_keys,
            )
        });
        Cell {
            f_piece: f.index,
            phi_piece: phi.index,
            f: f.value,
            phi: phi.value,
            xi: (self.start(f), self.end(f)),
            eta: (self.start(phi), self.end(phi)),
            inside,
        }
    }

    /// Calls `visit` for every domain, ordered by right-going piece, then
    /// left-going piece, building one polygon at a time.
    pub fn for_each(&self, mut visit: impl FnMut(super::Domain<T>)) {
        for (i, &(from, to)) in self.runs.iter().enumerate() {
            for j in from..to {
                visit(
                    self.solution
                        .domain_of(self.segment, &self.cell(i, j), &self.top),
                );
            }
        }
    }
}

/// A state domain as a figure draws it: which it is (exactly), and its
/// polygon and waves rounded to `f64`.
#[derive(Debug, Clone, PartialEq)]
pub struct DrawnDomain {
    /// As [`Domain::f_piece`](super::Domain::f_piece).
    pub f_piece: usize,
    /// As [`Domain::phi_piece`](super::Domain::phi_piece).
    pub phi_piece: usize,
    /// The right-going wave `f`, rounded.
    pub f: f64,
    /// The left-going wave `phi`, rounded.
    pub phi: f64,
    /// Vertices `(x, t)` around the polygon, computed in `f64` from the
    /// pieces' rounded ends: within a few units in the last place of the
    /// exact ones, far below a pixel. A domain thinner than that may come
    /// out with fewer than three vertices or no area.
    pub vertices: Vec<(f64, f64)>,
}

impl DrawnDomain {
    /// `(phi - f) / c`, rounded.
    pub fn strain(&self, wave_speed: f64) -> f64 {
        (self.phi - self.f) / wave_speed
    }
}

impl<T: Number> SegmentDomains<'_, T> {
    /// Calls `visit` for every domain, in the order of
    /// [`for_each`](Self::for_each), with its polygon computed in `f64`
    /// (a figure's pixels): which domains there are is this index's exact
    /// decision, only their shapes are rounded. The work per domain is a
    /// few float operations whatever the sizes of the exact times, where
    /// the exact polygon of a long run costs products and gcds of
    /// kilobit numbers (P-009-drawn).
    pub fn for_each_drawn(&self, mut visit: impl FnMut(DrawnDomain)) {
        let k = self.solution.constants(self.segment);
        let (tau, c) = (k.tau.to_f64(), k.wave_speed.to_f64());
        let top = 2.0 * self.until.to_f64() - tau;
        // A left-going piece is in many runs: its value rounded and its
        // ends' times read off their keys once.
        let time = |key| self.keys.time(key);
        let phi_values: Vec<(f64, f64, f64)> = self
            .phi
            .iter()
            .map(|p| (p.value.to_f64(), time(p.start_key), time(p.end_key)))
            .collect();
        for (f, &(from, to)) in self.f.iter().zip(&self.runs) {
            let (a1, a2) = (time(f.start_key), time(f.end_key));
            let f_value = f.value.to_f64();
            let run = from..to.max(from);
            for (phi, &(phi_value, b1, b2)) in self.phi[run.clone()].iter().zip(&phi_values[run]) {
                let rect = super::rectangle((&a1, &a2), (&b1, &b2));
                let vertices = super::clip_to_strip(&rect, &tau, &top)
                    .iter()
                    .map(|(xi, eta)| super::place_of(xi, eta, &tau, &c))
                    .collect();
                visit(DrawnDomain {
                    f_piece: f.index,
                    phi_piece: phi.index,
                    f: f_value,
                    phi: phi_value,
                    vertices,
                });
            }
        }
    }
}

/// `items.partition_point(pred)`, searched from `hint` outwards: steps of
/// 1, 2, 4, … to the side where the answer lies, then a binary search
/// between the last two probes. `O(log d)` calls of `pred` for an answer
/// `d` away from the hint, and the same answer as `partition_point` (`pred`
/// true on a prefix of `items`, false after it) wherever the hint is.
fn partition_point_near<P>(items: &[P], hint: usize, mut pred: impl FnMut(&P) -> bool) -> usize {
    let n = items.len();
    let hint = hint.min(n);
    let (lo, hi) = if hint < n && pred(&items[hint]) {
        // The answer is after `hint`.
        let mut lo = hint + 1;
        let mut step = 1;
        loop {
            let probe = hint + step;
            if probe >= n {
                break (lo, n);
            }
            if !pred(&items[probe]) {
                break (lo, probe);
            }
            lo = probe + 1;
            step *= 2;
        }
    } else {
        // The answer is at or before `hint`.
        let mut hi = hint;
        let mut step = 1;
        loop {
            if step > hint {
                break (0, hi);
            }
            let probe = hint - step;
            if pred(&items[probe]) {
                break (probe + 1, hi);
            }
            hi = probe;
            step *= 2;
        }
    };
    lo + items[lo..hi].partition_point(pred)
}

#[cfg(test)]
mod tests {
    use num_rational::BigRational;

    use crate::engine::SolveOptions;
    use crate::number::q;
    use crate::results::fixtures::example_1;
    use crate::scene::{SEED_EXAMPLE_1, Scene};

    use super::partition_point_near;

    /// The drawn domains are the exact ones, in the same order, their
    /// waves and polygons rounded (P-009-drawn): each polygon's bounding
    /// box and area agree with the exact polygon's to rounding (a float
    /// path; the tolerance is its rounding, `1e-9` of the strip's size),
    /// on every backend and on scenes with long event times.
    #[test]
    fn drawn_domains_are_the_exact_ones_rounded() {
        fn check<T: crate::number::Number>(toml: &str, until: &str) -> usize {
            let scene = Scene::from_toml_str(toml, "drawn").unwrap();
            let sol = scene.solve::<T>(&SolveOptions::until(q(until))).unwrap();
            let mut checked = 0;
            for s in sol.network.segment_ids() {
                let index = sol.segment_domains(s);
                let (mut exact, mut drawn) = (Vec::new(), Vec::new());
                index.for_each(|d| exact.push(d));
                index.for_each_drawn(|d| drawn.push(d));
                assert_eq!(exact.len(), drawn.len());
                let k = sol.constants(s);
                let size = k.length.to_f64().max(sol.until.to_f64()).max(1.0);
                let close = |a: f64, b: f64| (a - b).abs() <= 1e-9 * size;
                let area = |p: &[(f64, f64)]| {
                    (0..p.len())
                        .map(|i| {
                            let (a, b) = (p[i], p[(i + 1) % p.len()]);
                            a.0 * b.1 - b.0 * a.1
                        })
                        .sum::<f64>()
                        .abs()
                        / 2.0
                };
                let bbox = |p: &[(f64, f64)]| {
                    p.iter().fold(
                        [
                            f64::INFINITY,
                            f64::NEG_INFINITY,
                            f64::INFINITY,
                            f64::NEG_INFINITY,
                        ],
                        |[x0, x1, t0, t1], v| [x0.min(v.0), x1.max(v.0), t0.min(v.1), t1.max(v.1)],
                    )
                };
                for (e, d) in exact.iter().zip(&drawn) {
                    assert_eq!((e.f_piece, e.phi_piece), (d.f_piece, d.phi_piece));
                    assert_eq!((e.f.to_f64(), e.phi.to_f64()), (d.f, d.phi));
                    let rounded: Vec<(f64, f64)> = e
                        .vertices
                        .iter()
                        .map(|(x, t)| (x.to_f64(), t.to_f64()))
                        .collect();
                    let (a, b) = (bbox(&rounded), bbox(&d.vertices));
                    assert!(a.iter().zip(&b).all(|(a, b)| close(*a, *b)), "{a:?} {b:?}");
                    assert!(
                        close(area(&rounded), area(&d.vertices)),
                        "{rounded:?} {:?}",
                        d.vertices
                    );
                    checked += 1;
                }
            }
            checked
        }
        let chain = include_str!("../../../examples/scenes/chain-of-three-bodies.toml");
        let welded = include_str!("../../../examples/scenes/welded-unrelated-travel-times.toml");
        for (scene, until) in [(chain, "8"), (welded, "6"), (SEED_EXAMPLE_1, "6")] {
            let n = check::<BigRational>(scene, until);
            assert_eq!(n, check::<crate::number::SmallRational>(scene, until));
            assert!(n > 100, "{n} domains");
            check::<f64>(scene, until);
        }
    }

    /// From every hint, on sequences whose answer is anywhere (start, end,
    /// inside, empty), the search finds what `partition_point` finds.
    #[test]
    fn a_search_from_a_hint_is_partition_point() {
        for n in 0..40usize {
            let items: Vec<usize> = (0..n).collect();
            for cut in 0..=n {
                for hint in 0..=n + 2 {
                    let mut calls = 0;
                    let got = partition_point_near(&items, hint, |&i| {
                        calls += 1;
                        i < cut
                    });
                    assert_eq!(
                        got,
                        items.partition_point(|&i| i < cut),
                        "n {n} cut {cut} hint {hint}"
                    );
                    // Galloping: about 2 log2 of the distance, never a scan.
                    let d = cut.abs_diff(hint.min(n)) + 1;
                    assert!(
                        calls <= 2 * (d.ilog2() as usize + 2),
                        "n {n} cut {cut} hint {hint}: {calls} calls"
                    );
                }
            }
        }
    }

    /// The seed's Example 1 with every length and time scaled by `k`: the
    /// waves do not depend on the scale (`c = 1` throughout), so its
    /// domains are the unscaled seed's with every vertex scaled by `k`,
    /// and the index must list exactly those, as the enumeration does. At
    /// `k = 10^-320` every time is a subnormal `f64` of a few significant
    /// digits, and at `k = 10^6 / 3` the times are about `10^6` with
    /// rounding errors of about `10^-10`: in both the index's float
    /// shortcut must give way to exact comparisons (P-009), or a tie
    /// between a piece's end and a band's bound (`eta_end = xi_start -
    /// tau`) is decided by rounding.
    #[test]
    fn scaled_seed_domains_are_the_seed_domains_scaled() {
        for (k, short, long) in [
            ("1e-320", "2e-321", "4e-321"),
            ("1000000/3", "200000/3", "400000/3"),
        ] {
            let scaled = Scene::from_toml_str(
                &SEED_EXAMPLE_1
                    .replace("length = \"0.2\"", &format!("length = \"{short}\""))
                    .replace("length = \"0.4\"", &format!("length = \"{long}\"")),
                "scaled",
            )
            .unwrap();
            let k = q(k);
            for until in ["4/5", "37/20", "6"] {
                let sol = example_1(until);
                let small = scaled
                    .solve::<BigRational>(&SolveOptions::until(q(until) * &k))
                    .unwrap();
                for s in sol.network.segment_ids() {
                    let mut want = sol.domains(s);
                    for d in &mut want {
                        for (x, t) in &mut d.vertices {
                            *x *= &k;
                            *t *= &k;
                        }
                    }
                    assert!(!want.is_empty());
                    assert_eq!(
                        small.domains_by_enumeration(s),
                        want,
                        "k {k}, until {until}"
                    );
                    assert_eq!(small.domains(s), want, "k {k}, until {until}");
                }
            }
        }
    }

    /// P-009-keys: where a window's times are word fractions over one
    /// word denominator, `fast` orders them by exact integer keys; the
    /// reference backend (no word parts) by approximations. Both list the
    /// same domains with the same maxima as the enumeration: the seed's
    /// Examples 1 and 2 and the welded scene (short times: integer keys
    /// everywhere) and the chain of three bodies (long times: some windows
    /// of each kind), at horizons with corners at `t = until` on grid
    /// points and off them.
    #[test]
    fn integer_keys_give_the_domains_of_the_approximations() {
        use super::super::super::Domain;
        use crate::number::{Number, SmallRational};
        use crate::results::Solution;
        let chain = include_str!("../../../examples/scenes/chain-of-three-bodies.toml");
        let welded = include_str!("../../../examples/scenes/welded-unrelated-travel-times.toml");
        let seed_2 = include_str!("../../../examples/scenes/seed-example-2.toml");
        let as_exact = |d: &Domain<SmallRational>| Domain {
            segment: d.segment,
            f_piece: d.f_piece,
            phi_piece: d.phi_piece,
            f: d.f.to_rational(),
            phi: d.phi.to_rational(),
            vertices: d
                .vertices
                .iter()
                .map(|(x, t)| (x.to_rational(), t.to_rational()))
                .collect(),
        };
        fn values<T: Number>(
            e: &Option<super::super::Extreme<T>>,
        ) -> Option<(BigRational, usize, usize)> {
            e.as_ref()
                .map(|e| (e.value.to_rational(), e.domain.f_piece, e.domain.phi_piece))
        }
        let (mut scaled, mut approximate) = (0, 0);
        for (scene, untils) in [
            (SEED_EXAMPLE_1, &["4/5", "37/20", "6", "289/70"][..]),
            (seed_2, &["10", "21/4"][..]),
            (welded, &["6", "13/3"][..]),
            (chain, &["3", "8"][..]),
        ] {
            let scene = Scene::from_toml_str(scene, "keys").unwrap();
            for until in untils {
                let options = SolveOptions::until(q(until));
                let fast: Solution<SmallRational> = scene.solve(&options).unwrap();
                let exact: Solution<BigRational> = scene.solve(&options).unwrap();
                for s in fast.network.segment_ids() {
                    let index = fast.segment_domains(s);
                    assert_eq!(exact.segment_domains(s).keys, super::TimeKeys::Approximate);
                    if index.keys.exact() {
                        scaled += 1;
                    } else {
                        approximate += 1;
                    }
                    let listed: Vec<_> = fast.domains(s).iter().map(as_exact).collect();
                    assert_eq!(listed, exact.domains(s), "{} until {until}", scene.name);
                    assert_eq!(listed, exact.domains_by_enumeration(s));
                    assert_eq!(fast.domains(s), fast.domains_by_enumeration(s));
                    assert_eq!(index.extremes(), fast.extremes_by_enumeration(s));
                    let (a, b) = (index.extremes(), exact.extremes(s));
                    assert_eq!(values(&a.max_abs_strain), values(&b.max_abs_strain));
                    assert_eq!(values(&a.max_abs_velocity), values(&b.max_abs_velocity));
                }
            }
        }
        assert!(
            scaled > 20 && approximate > 0,
            "{scaled} scaled, {approximate} approximate"
        );
    }

    /// A strip of no height has no domain (`until = 0`); any positive
    /// horizon gives rod1 at least the domain at its start.
    #[test]
    fn no_domain_without_a_horizon() {
        let none = example_1("0");
        let rod1 = none.network.find_segment("rod1").unwrap();
        assert!(none.segment_domains(rod1).is_empty());
        let some = example_1("1/10");
        assert!(!some.segment_domains(rod1).is_empty());
    }
}
