//! Range arg-max and arg-min over a fixed sequence (a sparse table).
//!
//! Built once in `O(n log m)` comparisons for queries of ranges up to `m`
//! long, each query is answered with one comparison: the extremes of a
//! segment ask one query per right-going piece instead of visiting every
//! state domain (P-009).

use std::cmp::Ordering;

use crate::number::{Number, order_by_approx};

/// Which extreme a table answers.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Extreme {
    Max,
    Min,
}

/// For every range `[l, r)`, the first index holding the largest (or the
/// smallest) value.
pub(crate) struct RangeArg<'a, T> {
    values: &'a [&'a T],
    approx: &'a [f64],
    extreme: Extreme,
    /// `levels[k][i]`: the first best index of `[i, i + 2^k)`.
    levels: Vec<Vec<u32>>,
}

impl<'a, T: Number> RangeArg<'a, T> {
    /// `approx[i]` is `values[i].to_f64()`, shared by the tables of one
    /// sequence so that most comparisons are float comparisons. Queries
    /// are of ranges at most `longest` long: the levels stop there (a
    /// right-going piece usually meets a few left-going ones, so most of
    /// the `log n` levels would never be read).
    pub(crate) fn new(
        values: &'a [&'a T],
        approx: &'a [f64],
        extreme: Extreme,
        longest: usize,
    ) -> Self {
        let n = values.len();
        let longest = longest.min(n);
        let mut table = RangeArg {
            values,
            approx,
            extreme,
            levels: vec![(0..n as u32).collect()],
        };
        let mut width = 1;
        while 2 * width <= longest {
            let prev = table.levels.last().expect("level 0 exists");
            let next: Vec<u32> = (0..=n - 2 * width)
                .map(|i| table.better(prev[i], prev[i + width]))
                .collect();
            table.levels.push(next);
            width *= 2;
        }
        table
    }

    /// Of two indices `a < b`, the one with the better value; `a` on a tie.
    fn better(&self, a: u32, b: u32) -> u32 {
        let (i, j) = (a as usize, b as usize);
        let order = order_by_approx(
            self.values[i],
            self.approx[i],
            self.values[j],
            self.approx[j],
        );
        let b_wins = match self.extreme {
            Extreme::Max => order == Ordering::Less,
            Extreme::Min => order == Ordering::Greater,
        };
        if b_wins { b } else { a }
    }

    /// The first index of `[l, r)` holding its best value (`l < r`).
    pub(crate) fn query(&self, l: usize, r: usize) -> usize {
        debug_assert!(l < r && r <= self.values.len());
        let k = (r - l).ilog2() as usize;
        debug_assert!(
            k < self.levels.len(),
            "a range longer than the table's longest"
        );
        let level = &self.levels[k];
        let (a, b) = (level[l], level[r - (1 << k)]);
        // `a`'s block starts first: on a tie its index is the first one.
        if a <= b {
            self.better(a, b) as usize
        } else {
            self.better(b, a) as usize
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use num_rational::BigRational;

    use crate::number::q;

    /// Every range of a sequence with repeated values, against a scan, with
    /// tables for all ranges and for ranges up to 5 and 3 long only.
    #[test]
    fn queries_agree_with_a_scan_and_take_the_first_index() {
        let texts = [
            "3", "1/2", "3", "-2", "7/3", "-2", "3", "0", "7/3", "-2", "1",
        ];
        let owned: Vec<BigRational> = texts.iter().map(|t| q(t)).collect();
        let values: Vec<&BigRational> = owned.iter().collect();
        let approx: Vec<f64> = owned.iter().map(|v| v.to_f64()).collect();
        for (extreme, longest) in [
            (Extreme::Max, 11),
            (Extreme::Min, 11),
            (Extreme::Max, 5),
            (Extreme::Min, 3),
        ] {
            let table = RangeArg::new(&values, &approx, extreme, longest);
            for l in 0..values.len() {
                for r in (l + 1..=values.len()).filter(|r| r - l <= longest) {
                    let mut best = l;
                    for i in l + 1..r {
                        let better = match extreme {
                            Extreme::Max => owned[i] > owned[best],
                            Extreme::Min => owned[i] < owned[best],
                        };
                        if better {
                            best = i;
                        }
                    }
                    assert_eq!(table.query(l, r), best, "{extreme:?} over [{l}, {r})");
                }
            }
        }
    }
}
