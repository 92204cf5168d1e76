//! The largest |strain| and |velocity| of a segment, read off the indexed
//! domains with range queries (P-009).
//!
//! For one right-going piece `f`, the domains it forms are one run of
//! left-going pieces. `|phi - f|` and `|f + phi|` are largest over a run at
//! the run's largest or smallest `phi` (each is monotone in `phi`, also
//! after rounding), so one arg-max and one arg-min query per right-going
//! piece give its best domain, and only the winners' polygons are built.

use std::cmp::Ordering;

use crate::network::SegmentId;
use crate::number::Number;

use super::super::{Solution, strain_of, velocity_of};
use super::range_arg::{Extreme as Which, RangeArg};
use super::{Domain, SegmentDomains};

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
    /// finds it, in `O(n log n)` comparisons.
    pub fn extremes(&self) -> SegmentExtremes<T> {
        let values: Vec<&T> = self.phi.iter().map(|p| p.value).collect();
        let approx: Vec<f64> = values.iter().map(|v| v.to_f64()).collect();
        let max = RangeArg::new(&values, &approx, Which::Max);
        let min = RangeArg::new(&values, &approx, Which::Min);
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
        let tables = Tables {
            values: &values,
            approx: &approx,
            f_approx: self.f.iter().map(|p| p.value.to_f64()).collect(),
            max: &max,
            min: &min,
        };
        let extreme =
            |key: &dyn Fn(&T, &T) -> T, key_x: fn(f64, f64) -> f64, value: &dyn Fn(&T, &T) -> T| {
                self.best(&tables, key, key_x).map(|(i, j)| {
                    let cell = self.cell(i, j);
                    Extreme {
                        value: value(cell.f, cell.phi),
                        domain: self.solution.domain_of(self.segment, &cell, &self.until),
                    }
                })
            };
        SegmentExtremes {
            segment: self.segment,
            max_abs_strain: extreme(&strain_key, |f, phi| (phi - f).abs(), &|f, phi| {
                strain_of(f, phi, c).abs()
            }),
            max_abs_velocity: extreme(&velocity_key, |f, phi| (f + phi).abs(), &velocity_key),
        }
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
            values,
            approx,
            f_approx,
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

/// The range tables over one segment's left-going values, and the
/// approximations of both lines' values.
struct Tables<'a, T> {
    values: &'a [&'a T],
    approx: &'a [f64],
    f_approx: Vec<f64>,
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

    use crate::number::q;
    use crate::results::{History, SegmentConstants, Solution, Stats, fixtures};

    /// A free bar (L = c = 1, tau = 1) to t = 3 whose right-going line
    /// carries 0, then 1 from t = 1/2, then 1 + 10^-15 from t = 3/2, and
    /// whose left-going line carries 0: every pair of pieces is a domain,
    /// and |eps| = |v| = |f|. The largest is 1 + 10^-15, reached only by
    /// the third piece, which the f64 approximations cannot tell from 1:
    /// the shortcut may skip a piece only when its approximate key is below
    /// the best by more than the rounding margin, never within it.
    #[test]
    fn a_near_tie_within_the_rounding_margin_is_decided_exactly() {
        let network = fixtures::bar("0", "free", "free");
        let s = network.find_segment("bar").unwrap();
        let top = q("1") + q("1/1000000000000000");
        let sol: Solution<BigRational> = Solution {
            scene: "near tie".into(),
            until: q("3"),
            constants: vec![SegmentConstants::of(network.segment(s))],
            lines: vec![
                History {
                    initial: q("0"),
                    emissions: vec![(q("1/2"), q("1")), (q("3/2"), top.clone())],
                },
                History {
                    initial: q("0"),
                    emissions: vec![],
                },
            ],
            network,
            transitions: vec![],
            stats: Stats::default(),
        };
        let e = sol.extremes(s);
        let strain = e.max_abs_strain.unwrap();
        let velocity = e.max_abs_velocity.unwrap();
        assert_eq!(
            (strain.value.clone(), strain.domain.f_piece),
            (top.clone(), 2)
        );
        assert_eq!((velocity.value.clone(), velocity.domain.f_piece), (top, 2));
        assert_eq!(sol.extremes(s), sol.extremes_by_enumeration(s));
    }
}
