//! The largest |strain| and |velocity| of a segment, read off the indexed
//! domains with range queries (P-009).
//!
//! For one right-going piece `f`, the domains it forms are one run of
//! left-going pieces. `|phi - f|` and `|f + phi|` are largest over a run at
//! the run's largest or smallest `phi` (each is monotone in `phi`, also
//! after rounding), so one arg-max and one arg-min query per right-going
//! piece give its best domain, and only the winners' polygons are built.
//!
//! Where the domains are few against the pieces (at most
//! [`SCAN_FACTOR`]` (n_f + n_phi) (1 + log2 m)`, `m` the longest run), a
//! scan of their approximate keys costs less than building the tables and
//! stays within the same `O(n log m)` bound: [`MaximaSearch`] chooses
//! (P-009-scan).

use std::cmp::Ordering;

use crate::network::SegmentId;
use crate::number::Number;

use super::super::{Solution, strain_of, velocity_of};
use super::range_arg::{Extreme as Which, RangeArg};
use super::{Domain, SegmentDomains};

/// A domain that reaches an extreme, as `(right-going piece, left-going
/// piece)` of the index.
type Winner = (usize, usize);

/// How [`SegmentDomains::extremes_by`] searches the maxima. Every search
/// gives the same extremes, with the same witness domain (P-009,
/// P-009-scan).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MaximaSearch {
    /// The scan where the domains are few against the pieces, else the
    /// range tables (what [`SegmentDomains::extremes`] does).
    Auto,
    /// Range arg-max and arg-min tables over the left-going values: one
    /// query pair per right-going piece, `O(n log m)` whatever the count.
    RangeTables,
    /// Every domain's key in floats, then exact keys for those within the
    /// rounding margin of the largest: `O(domains)`.
    Scan,
}

/// The scan is chosen while the domains number at most this many times
/// `(n_f + n_phi) (1 + log2 m)`: a scan step is one float subtraction and
/// comparison, a table entry an exact-or-float comparison and a store, and
/// two tables are built per key pair.
pub const SCAN_FACTOR: usize = 4;

/// Where an extreme value is reached: the value and one domain reaching it.
#[derive(Debug, Clone, PartialEq)]
pub struct Extreme<T> {
    /// The extreme value (`|eps|` or `|v|`).
    pub value: T,
    /// The first domain, in listing order, reaching it.
    pub domain: Domain<T>,
}

/// The largest `|strain|` and `|velocity|` of a segment over its domains.
#[derive(Debug, Clone, PartialEq)]
pub struct SegmentExtremes<T> {
    /// The segment.
    pub segment: SegmentId,
    /// The largest `|eps|`; `None` when the segment has no domain.
    pub max_abs_strain: Option<Extreme<T>>,
    /// The largest `|v|`; `None` when the segment has no domain.
    pub max_abs_velocity: Option<Extreme<T>>,
}

impl<T: Number> SegmentDomains<'_, T> {
    /// The extremes over these domains: the first domain in listing order
    /// reaching each maximum, as [`Solution::extremes_by_enumeration`]
    /// finds it, in `O(n log m)` comparisons (`m` the longest run).
    pub fn extremes(&self) -> SegmentExtremes<T> {
        self.extremes_by(MaximaSearch::Auto)
    }

    /// [`extremes`](Self::extremes) by a given search: the same answer
    /// whichever (the tests check each against the enumeration).
    pub fn extremes_by(&self, search: MaximaSearch) -> SegmentExtremes<T> {
        let (strain, velocity) = self.winners(true, search);
        let c = &self.solution.constants(self.segment).wave_speed;
        let extreme = |winner: Option<Winner>, value: &dyn Fn(&T, &T) -> T| {
            winner.map(|(i, j)| {
                let cell = self.cell(i, j);
                Extreme {
                    value: value(cell.f, cell.phi),
                    domain: self.solution.domain_of(self.segment, &cell, &self.top),
                }
            })
        };
        SegmentExtremes {
            segment: self.segment,
            max_abs_strain: extreme(strain, &|f, phi| strain_of(f, phi, c).abs()),
            max_abs_velocity: extreme(velocity, &|f, phi| velocity_of(f, phi).abs()),
        }
    }

    /// The largest `|strain|` alone, the value of
    /// [`extremes`](Self::extremes)`().max_abs_strain`: no velocity search
    /// and no domain polygon (what the impact measures read).
    pub fn max_abs_strain(&self) -> Option<T> {
        let c = &self.solution.constants(self.segment).wave_speed;
        self.winners(false, MaximaSearch::Auto).0.map(|(i, j)| {
            let cell = self.cell(i, j);
            strain_of(cell.f, cell.phi, c).abs()
        })
    }

    /// The winning cells of the largest `|strain|` and, when asked, of the
    /// largest `|velocity|`.
    fn winners(&self, velocity: bool, search: MaximaSearch) -> (Option<Winner>, Option<Winner>) {
        let values: Vec<&T> = self.phi.iter().map(|p| p.value).collect();
        let approx: Vec<f64> = values.iter().map(|v| v.to_f64()).collect();
        let f_approx: Vec<f64> = self.f.iter().map(|p| p.value.to_f64()).collect();
        let longest = self
            .runs
            .iter()
            .map(|&(from, to)| to.saturating_sub(from))
            .max()
            .unwrap_or(0);
        let c = &self.solution.constants(self.segment).wave_speed;
        // Exact: `|phi - f|` orders the domains as `|phi - f| / c` does, so
        // the division waits for the winner. Rounded: divide as the
        // enumeration does, so that ties fall the same way.
        let strain_key = |f: &T, phi: &T| {
            if T::EXACT {
                phi.minus(f).abs()
            } else {
                strain_of(f, phi, c).abs()
            }
        };
        let velocity_key = |f: &T, phi: &T| velocity_of(f, phi).abs();
        let strain_x = |f: f64, phi: f64| (phi - f).abs();
        let velocity_x = |f: f64, phi: f64| (f + phi).abs();
        let scan = match search {
            MaximaSearch::Auto => {
                let pieces = self.f.len() + self.phi.len();
                let levels = 1 + longest.max(1).ilog2() as usize;
                self.len() <= SCAN_FACTOR * pieces * levels
            }
            MaximaSearch::RangeTables => false,
            MaximaSearch::Scan => true,
        };
        let keys = Keys {
            values: &values,
            approx: &approx,
            f_approx: &f_approx,
        };
        if scan {
            // The largest magnitude of the approximations (infinite when
            // one is not finite, so that the floats decide nothing).
            let scale = approx.iter().chain(&f_approx).fold(0f64, |m, x| {
                if x.is_finite() {
                    m.max(x.abs())
                } else {
                    f64::INFINITY
                }
            });
            let strain = self.best_by_scan(&keys, scale, &strain_key, strain_x);
            let velocity = velocity
                .then(|| self.best_by_scan(&keys, scale, &velocity_key, velocity_x))
                .flatten();
            return (strain, velocity);
        }
        let max = RangeArg::new(&values, &approx, Which::Max, longest);
        let min = RangeArg::new(&values, &approx, Which::Min, longest);
        let tables = Tables {
            keys,
            max: &max,
            min: &min,
        };
        let strain = self.best(&tables, &strain_key, strain_x);
        let velocity = if velocity {
            self.best(&tables, &velocity_key, velocity_x)
        } else {
            None
        };
        (strain, velocity)
    }

    /// The first domain `(i, j)` in listing order with the largest `key`,
    /// by visiting every domain. Exact: first each run's largest
    /// approximate key `key_x` (a float loop), then exact keys only for the
    /// domains whose approximate key is within the rounding margin of the
    /// largest of all (the true largest is among them); `f64`: its keys, in
    /// order, as the enumeration compares them. `scale` is the largest
    /// `|x|` of the approximations.
    fn best_by_scan(
        &self,
        keys: &Keys<'_, T>,
        scale: f64,
        key: &dyn Fn(&T, &T) -> T,
        key_x: impl Fn(f64, f64) -> f64,
    ) -> Option<Winner> {
        let Keys {
            values,
            approx,
            f_approx,
        } = keys;
        // Below `floor` a domain's key is surely not the largest; `None`
        // where the approximations cannot tell (then every key is exact).
        let mut floor = None;
        let mut run_top = Vec::new();
        if T::EXACT {
            run_top = (self.runs.iter().zip(f_approx.iter()))
                .map(|(&(from, to), &fx)| {
                    let run = approx.get(from..to).unwrap_or_default();
                    // A NaN key is passed over, as `f64::max` would, with
                    // one comparison (a NaN approximation makes the scale
                    // infinite, and then no floor is used).
                    run.iter().fold(f64::NEG_INFINITY, |m, &p| {
                        let k = key_x(fx, p);
                        if k > m { k } else { m }
                    })
                })
                .collect();
            let top = run_top.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            // The keys are off by a few units in the last place of the
            // largest value involved; the margin is far wider.
            let scale = scale.max(top.abs());
            if scale.is_finite() && scale >= f64::MIN_POSITIVE {
                floor = Some(top - 1e-12 * scale);
            }
        }
        let mut best: Option<(Winner, T)> = None;
        for (i, &(from, to)) in self.runs.iter().enumerate() {
            let fx = f_approx[i];
            if floor.is_some_and(|floor| run_top[i] < floor) {
                continue;
            }
            for j in from..to {
                if floor.is_some_and(|floor| key_x(fx, approx[j]) < floor) {
                    continue;
                }
                let here = key(self.f[i].value, values[j]);
                if best
                    .as_ref()
                    .is_none_or(|(_, b)| here.total_cmp(b) == Ordering::Greater)
                {
                    best = Some(((i, j), here));
                }
            }
        }
        best.map(|(winner, _)| winner)
    }

    /// The first domain `(i, j)` in listing order with the largest `key`.
    /// With exact numbers, `key_x` (the key of the values' approximations)
    /// skips the pieces whose best is surely below the best so far, so that
    /// exact keys are computed only where the best may change.
    fn best(
        &self,
        tables: &Tables<'_, T>,
        key: &dyn Fn(&T, &T) -> T,
        key_x: fn(f64, f64) -> f64,
    ) -> Option<(usize, usize)> {
        let Tables {
            keys:
                Keys {
                    values,
                    approx,
                    f_approx,
                },
            max,
            min,
        } = tables;
        let mut best: Option<(usize, T, f64)> = None;
        for (i, &(from, to)) in self.runs.iter().enumerate() {
            if to <= from {
                continue;
            }
            let (hi, lo) = (max.query(from, to), min.query(from, to));
            if T::EXACT
                && let Some((_, _, best_x)) = &best
            {
                let fx = f_approx[i];
                let here_x = key_x(fx, approx[hi]).max(key_x(fx, approx[lo]));
                // The approximate keys are off by a few units in the last
                // place of the largest value involved.
                let scale = fx
                    .abs()
                    .max(approx[hi].abs())
                    .max(approx[lo].abs())
                    .max(best_x.abs());
                if scale.is_finite()
                    && scale >= f64::MIN_POSITIVE
                    && here_x < best_x - 1e-12 * scale
                {
                    continue;
                }
            }
            let f = self.f[i].value;
            let here = key(f, values[hi]).max_of(key(f, values[lo]));
            if best
                .as_ref()
                .is_none_or(|(_, b, _)| here.total_cmp(b) == Ordering::Greater)
            {
                let here_x = here.to_f64();
                best = Some((i, here, here_x));
            }
        }
        let (i, value, _) = best?;
        // The first piece of the run reaching it (the queries found one).
        let (from, to) = self.runs[i];
        let f = self.f[i].value;
        (from..to)
            .find(|&j| key(f, values[j]).total_cmp(&value) == Ordering::Equal)
            .map(|j| (i, j))
    }
}

/// One segment's left-going values and both lines' approximations, what
/// both searches read.
struct Keys<'a, T> {
    values: &'a [&'a T],
    approx: &'a [f64],
    f_approx: &'a [f64],
}

/// The range tables over one segment's left-going values, beside the keys.
struct Tables<'a, T> {
    keys: Keys<'a, T>,
    max: &'a RangeArg<'a, T>,
    min: &'a RangeArg<'a, T>,
}

impl<T: Number> Solution<T> {
    /// The extremes of one segment over its domains (the first domain in
    /// [`domains`](Self::domains) order that reaches each maximum).
    pub fn extremes(&self, s: SegmentId) -> SegmentExtremes<T> {
        self.segment_domains(s).extremes()
    }

    /// The extremes over the domains of `0 < t < until` for an earlier
    /// `until` (at most the run's): those of the run stopped there, read
    /// without copying the histories.
    pub fn extremes_to(&self, s: SegmentId, until: &T) -> SegmentExtremes<T> {
        self.segment_domains_to(s, until).extremes()
    }
}

#[cfg(test)]
mod tests {
    use num_rational::BigRational;

    use crate::network::SegmentId;
    use crate::number::{Number, SmallRational, q};
    use crate::results::{History, SegmentConstants, Solution, Stats, fixtures};

    use super::MaximaSearch;

    /// Both searches, each checked whichever the segment's size chooses.
    const SEARCHES: [MaximaSearch; 2] = [MaximaSearch::RangeTables, MaximaSearch::Scan];

    /// A hand-made solution on the free bar of [`fixtures::bar`] (L = c = 1,
    /// tau = 1) to `until`, whose right-going and left-going lines carry `f`
    /// and `phi` (exact values, converted to `T`). Not a solution of the
    /// bar's end rules: the extremes read only the two histories.
    fn bar_carrying<T: Number>(
        until: &str,
        f: History<BigRational>,
        phi: History<BigRational>,
    ) -> (Solution<T>, SegmentId) {
        let network = fixtures::bar("0", "free", "free");
        let s = network.find_segment("bar").unwrap();
        let line = |h: History<BigRational>| History {
            initial: T::from_rational(&h.initial),
            emissions: h
                .emissions
                .iter()
                .map(|(t, v)| (T::from_rational(t), T::from_rational(v)))
                .collect(),
        };
        let sol = Solution {
            scene: "hand-made".into(),
            until: T::from_rational(&q(until)),
            constants: vec![SegmentConstants::of(network.segment(s))],
            lines: vec![line(f), line(phi)],
            network,
            transitions: vec![],
            stats: Stats::default(),
        };
        (sol, s)
    }

    /// A free bar (L = c = 1, tau = 1) to t = 3 whose right-going line
    /// carries 0, then 1 from t = 1/2, then 1 + 10^-15 from t = 3/2, and
    /// whose left-going line carries 0: every pair of pieces is a domain,
    /// and |eps| = |v| = |f|. The largest is 1 + 10^-15, reached only by
    /// the third piece, which the f64 approximations cannot tell from 1:
    /// the shortcut may skip a piece only when its approximate key is below
    /// the best by more than the rounding margin, never within it.
    #[test]
    fn a_near_tie_within_the_rounding_margin_is_decided_exactly() {
        let top = q("1") + q("1/1000000000000000");
        let (sol, s) = bar_carrying::<BigRational>(
            "3",
            History {
                initial: q("0"),
                emissions: vec![(q("1/2"), q("1")), (q("3/2"), top.clone())],
            },
            History {
                initial: q("0"),
                emissions: vec![],
            },
        );
        for search in SEARCHES {
            let e = sol.segment_domains(s).extremes_by(search);
            let strain = e.max_abs_strain.unwrap();
            let velocity = e.max_abs_velocity.unwrap();
            assert_eq!(
                (strain.value.clone(), strain.domain.f_piece),
                (top.clone(), 2),
                "{search:?}"
            );
            assert_eq!(
                (velocity.value.clone(), velocity.domain.f_piece),
                (top.clone(), 2),
                "{search:?}"
            );
        }
        assert_eq!(sol.extremes(s), sol.extremes_by_enumeration(s));
    }

    /// Where the approximations decide nothing the keys are all exact: on
    /// the bar of [`bar_carrying`] to t = 3 with `f` of `10^400` (beyond
    /// `f64`, its approximation infinite), then `10^400 + 1` from t = 1/2,
    /// then `10^400` again from t = 3/2, and with `phi` 0, the largest
    /// `|eps| = |v|` is `10^400 + 1`, at the second piece; and on a bar at
    /// rest (every key 0, no scale to measure a margin by) it is 0 at the
    /// first domain.
    #[test]
    fn keys_the_floats_cannot_tell_apart_are_compared_exactly() {
        fn check<T: Number>() {
            let huge = q(&format!("1{}", "0".repeat(400)));
            let rest = || History {
                initial: q("0"),
                emissions: vec![],
            };
            let (sol, s) = bar_carrying::<T>(
                "3",
                History {
                    initial: huge.clone(),
                    emissions: vec![(q("1/2"), huge.clone() + q("1")), (q("3/2"), huge.clone())],
                },
                rest(),
            );
            let (still, s_still) = bar_carrying::<T>("3", rest(), rest());
            for search in SEARCHES {
                let e = sol.segment_domains(s).extremes_by(search);
                let strain = e.max_abs_strain.unwrap();
                assert_eq!(
                    (strain.value.to_rational(), strain.domain.f_piece),
                    (huge.clone() + q("1"), 1),
                    "{} {search:?}",
                    T::NAME
                );
                let e = still.segment_domains(s_still).extremes_by(search);
                let strain = e.max_abs_strain.unwrap();
                assert_eq!(
                    (strain.value, strain.domain.f_piece, strain.domain.phi_piece),
                    (T::zero(), 0, 0),
                    "{} {search:?}",
                    T::NAME
                );
            }
            assert_eq!(sol.extremes(s), sol.extremes_by_enumeration(s));
            assert_eq!(
                still.extremes(s_still),
                still.extremes_by_enumeration(s_still)
            );
        }
        check::<BigRational>();
        check::<SmallRational>();
    }

    /// The rounding margin of the shortcut is relative to the magnitude of
    /// the values (`1e-12 × scale`), not absolute and not shrinking with
    /// it. Near `A = 10^6` the spacing of `f64` is `u = 2^-33`. By hand, on
    /// the bar of [`bar_carrying`] to t = 4 (emission times `xi` of `f`,
    /// `eta` of `phi`, both in `[-1, 4]`; two pieces form a domain when
    /// `eta - xi` meets `(-1, 1)`, P-009):
    ///
    /// - `f`: 0 on `xi < 2`, then `-u/4` (exact in `f64`);
    /// - `phi`: `A + 9u/16` on `eta < 1/2` (rounds up to `A + u`), then
    ///   `A + 7u/16` (rounds down to `A`).
    ///
    /// The first `f` piece meets both `phi` pieces; the second (`xi >= 2`)
    /// only the second (`eta - xi < 1/2 - 2`). `|eps| = |phi - f|` (c = 1):
    /// `A + 9u/16` at (f 0, phi 0), `A + 7u/16` at (0, 1), `A + 11u/16` at
    /// (1, 1): the largest is `A + 11u/16`, at (1, 1). Its approximate key
    /// is `fl(A + u/4) = A`, below the best so far (`fl(A + 9u/16) = A + u`)
    /// by `u ≈ 1.2e-10`: within the margin `1e-12 × (A + u) ≈ 1e-6`, so it
    /// is decided exactly. A margin of `1e-12 / scale ≈ 1e-18` would skip
    /// it and report `A + 9u/16` at (0, 0). `|v| = |f + phi|`: `A + 9u/16`
    /// at (0, 0), `A + 7u/16` at (0, 1), `A + 3u/16` at (1, 1): the largest
    /// at (0, 0).
    #[test]
    fn the_rounding_margin_grows_with_the_magnitude_of_the_keys() {
        fn check<T: Number>() {
            let a = q("1000000");
            let u = q("1/8589934592"); // 2^-33
            let sixteenth = |k: &str| a.clone() + q(k) * u.clone() / q("16");
            let (high, low, f1) = (sixteenth("9"), sixteenth("7"), -(u.clone() / q("4")));
            let (sol, s) = bar_carrying::<T>(
                "4",
                History {
                    initial: q("0"),
                    emissions: vec![(q("2"), f1.clone())],
                },
                History {
                    initial: high.clone(),
                    emissions: vec![(q("1/2"), low.clone())],
                },
            );
            // The premises: how the values round.
            let (a_x, u_x) = (1e6, 2f64.powi(-33));
            assert_eq!(T::from_rational(&high).to_f64(), a_x + u_x, "{}", T::NAME);
            assert_eq!(T::from_rational(&low).to_f64(), a_x, "{}", T::NAME);
            assert_eq!(T::from_rational(&f1).to_f64(), -u_x / 4.0, "{}", T::NAME);
            assert_eq!(a_x - (-u_x / 4.0), a_x);

            for search in SEARCHES {
                let e = sol.segment_domains(s).extremes_by(search);
                let strain = e.max_abs_strain.unwrap();
                let top = T::from_rational(&sixteenth("11"));
                assert_eq!(
                    (strain.value, strain.domain.f_piece, strain.domain.phi_piece),
                    (top, 1, 1),
                    "{} {search:?}",
                    T::NAME
                );
                let velocity = e.max_abs_velocity.unwrap();
                assert_eq!(
                    (
                        velocity.value,
                        velocity.domain.f_piece,
                        velocity.domain.phi_piece
                    ),
                    (T::from_rational(&high), 0, 0),
                    "{} {search:?}",
                    T::NAME
                );
            }
            assert_eq!(
                sol.extremes(s),
                sol.extremes_by_enumeration(s),
                "{}",
                T::NAME
            );
        }
        check::<BigRational>();
        check::<SmallRational>();
    }

    /// The strain maximum alone is the value of the full extremes, and of
    /// the enumeration, on every segment of Example 1 at horizons before,
    /// at and after its transitions (exact and machine-word exact).
    #[test]
    fn the_strain_maximum_alone_is_that_of_the_extremes() {
        for until in ["1/10", "4/5", "37/20", "17/4", "6"] {
            let sol = fixtures::example_1(until);
            for s in sol.network.segment_ids() {
                let domains = sol.segment_domains(s);
                let alone = domains.max_abs_strain();
                assert_eq!(
                    alone,
                    domains.extremes().max_abs_strain.map(|e| e.value),
                    "{until}"
                );
                let by_enumeration = sol
                    .extremes_by_enumeration(s)
                    .max_abs_strain
                    .map(|e| e.value);
                assert_eq!(alone, by_enumeration, "{until}");
                // Every segment has domains once `until > 0` (rod3's strain
                // is still 0 at 1/10).
                assert!(alone.is_some(), "{until}");
            }
        }
    }
}
