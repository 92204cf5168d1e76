//! The history of one delay line: everything it carried.

use crate::number::{Accumulator, Number};

/// One constant piece of a history, as
/// [`History::pieces_over`] gives it: `(start, end, value)`, a bound `None`
/// where it is the window's own.
pub type PieceBounds<'a, T> = (Option<&'a T>, Option<&'a T>, &'a T);

/// Everything one line carried: the uniform initial value (the line's
/// contents at `t = 0`, i.e. what was "emitted" during `[-tau, 0)`) and each
/// emission `(time, value)` in increasing time. A front is stored only where
/// the value changes.
#[derive(Debug, Clone, PartialEq)]
pub struct History<T> {
    /// The value the line holds at `t = 0`, from the initial state.
    pub initial: T,
    /// Each front `(time, value)`: the value emitted from `time` on.
    pub emissions: Vec<(T, T)>,
}

impl<T: Number> History<T> {
    /// The value emitted at time `s` (right-continuous: a front emitted at
    /// `s` counts from `s` on); `initial` before the first emission.
    pub fn at(&self, s: &T) -> &T {
        let k = self
            .emissions
            .partition_point(|(t, _)| t.total_cmp(s).is_le());
        self.after(k)
    }

    /// The value after the first `k` emissions (`initial` for none).
    fn after(&self, k: usize) -> &T {
        k.checked_sub(1)
            .map_or(&self.initial, |k| &self.emissions[k].1)
    }

    /// The emissions strictly inside `(a, b)`, found by two searches.
    pub(crate) fn emissions_inside(&self, a: &T, b: &T) -> &[(T, T)] {
        let start = self
            .emissions
            .partition_point(|(t, _)| t.total_cmp(a).is_le());
        let inside = &self.emissions[start..];
        &inside[..inside.partition_point(|(t, _)| t.total_cmp(b).is_lt())]
    }

    /// Each constant piece of the history over `[a, b]` (`a <= b`), in time
    /// order, as `(start, end, value)`: the value at `a` up to the first
    /// emission after `a`, and so on up to `b`. A bound is `None` where it
    /// is `a` (the first start) or `b` (the last end), else the emission
    /// time itself, borrowed: no time is copied.
    pub fn pieces_over<'a>(
        &'a self,
        a: &T,
        b: &T,
    ) -> impl ExactSizeIterator<Item = PieceBounds<'a, T>> + use<'a, T> {
        self.pieces_within(self.emissions_inside(a, b), a)
    }

    /// [`pieces_over`](Self::pieces_over) `[a, b]`, given its emissions
    /// strictly inside ([`emissions_inside`](Self::emissions_inside)).
    pub(crate) fn pieces_within<'a>(
        &'a self,
        inside: &'a [(T, T)],
        a: &T,
    ) -> impl ExactSizeIterator<Item = PieceBounds<'a, T>> + use<'a, T> {
        let first = self.at(a);
        (0..inside.len() + 1).map(move |k| {
            let start = k.checked_sub(1).map(|j| &inside[j].0);
            let end = inside.get(k).map(|(t, _)| t);
            let value = k.checked_sub(1).map_or(first, |j| &inside[j].1);
            (start, end, value)
        })
    }

    /// `∫_from^c value(s) ds` for each checkpoint `c` (in increasing order,
    /// none before `from`), in one walk over the pieces.
    pub fn integrals_to(&self, from: &T, checkpoints: &[&T]) -> Vec<T> {
        self.integrals_of(from, checkpoints, |v| v.clone())
    }

    /// `∫_from^c g(value(s)) ds` for each checkpoint `c`, as
    /// [`integrals_to`](Self::integrals_to).
    pub fn integrals_of(&self, from: &T, checkpoints: &[&T], g: impl Fn(&T) -> T) -> Vec<T> {
        // Summed by parts: over pieces `[s_k, s_{k+1})` of value `v_k`,
        // `∫_from^c = v(c) c - v(from) from - Σ s_k (v_k - v_{k-1})` over the
        // emissions in `(from, c]`: one product and one sum per emission,
        // and no difference of two (large) times. The sum is the backend's
        // long sum (`Number::Sum`): event times bring new denominators, and
        // adding each term to a grown reduced total would make every
        // addition as costly as the total.
        let mut out = Vec::with_capacity(checkpoints.len());
        let mut jumps = T::Sum::default(); // Σ s_k (v_k - v_{k-1})
        let mut value = g(self.at(from));
        let start = value.times(from);
        let mut next = self
            .emissions
            .partition_point(|(t, _)| t.total_cmp(from).is_le());
        for c in checkpoints {
            // The emissions up to `c`, found by one search: no comparison
            // of each (long) time with `c`.
            let to = next + self.emissions[next..].partition_point(|(s, _)| s.total_cmp(c).is_le());
            for (s, v) in &self.emissions[next..to] {
                let v = g(v);
                jumps.push_product_of_difference(s, &v, &value);
                value = v;
            }
            next = to;
            out.push(value.times(c).minus(&start).minus(&jumps.total()));
        }
        out
    }

    /// `∫_a^b g(value(s)) ds` for `a <= b`, summing over the constant pieces.
    pub fn integrate(&self, a: &T, b: &T, g: impl Fn(&T) -> T) -> T {
        // No emission inside `(a, b)`: the value at `a` holds over the
        // whole window (one at `b` itself changes nothing), and the
        // integral is one product, not a sum by parts (P-002-window). Exact
        // numbers only: `f64` keeps the roundings of the sum by parts.
        if T::EXACT {
            let next = self
                .emissions
                .partition_point(|(t, _)| t.total_cmp(a).is_le());
            if self
                .emissions
                .get(next)
                .is_none_or(|(t, _)| t.total_cmp(b).is_ge())
            {
                return g(self.after(next)).times(&b.minus(a));
            }
        }
        self.integrals_of(a, &[b], g).swap_remove(0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::number::{BigRational, q};

    #[test]
    fn history_is_right_continuous_and_integrates_pieces() {
        let h = History {
            initial: q("1"),
            emissions: vec![(q("0"), q("3")), (q("1/2"), q("-1"))],
        };
        assert_eq!(h.at(&q("-1/10")), &q("1"));
        assert_eq!(h.at(&q("0")), &q("3"));
        assert_eq!(h.at(&q("1/2")), &q("-1"));
        // ∫_{-1}^{1} = 1*1 + 3*(1/2) + (-1)*(1/2) = 2
        assert_eq!(h.integrate(&q("-1"), &q("1"), |v| v.clone()), q("2"));
        // ∫ v^2 over [1/4, 3/4] = 9/4 + 1/4
        assert_eq!(h.integrate(&q("1/4"), &q("3/4"), |v| v.times(v)), q("5/2"));
        // One walk: to -1 (nothing), to 0 (1), to 1/4 (1 + 3/4), to 1 (2).
        let (a, b, c, d) = (q("-1"), q("0"), q("1/4"), q("1"));
        assert_eq!(
            h.integrals_to(&a, &[&a, &b, &c, &d]),
            [q("0"), q("1"), q("7/4"), q("2")]
        );
    }

    /// The pieces over a window: the window's own bounds as `None`, the
    /// emissions strictly inside as borrowed times, emissions at or before
    /// `a` and at or after `b` left out.
    #[test]
    fn pieces_over_a_window_borrow_the_emission_times() {
        let h = History {
            initial: q("1"),
            emissions: vec![(q("0"), q("3")), (q("1/2"), q("-1")), (q("2"), q("5"))],
        };
        let shown =
            |a: &str, b: &str| -> Vec<(Option<BigRational>, Option<BigRational>, BigRational)> {
                h.pieces_over(&q(a), &q(b))
                    .map(|(s, e, v)| (s.cloned(), e.cloned(), v.clone()))
                    .collect()
            };
        // [-1, 1]: the initial value to 0, 3 to 1/2, -1 to the end.
        assert_eq!(
            shown("-1", "1"),
            [
                (None, Some(q("0")), q("1")),
                (Some(q("0")), Some(q("1/2")), q("3")),
                (Some(q("1/2")), None, q("-1")),
            ]
        );
        // [0, 2]: an emission at `a` sets the first value, one at `b` is out.
        assert_eq!(
            shown("0", "2"),
            [
                (None, Some(q("1/2")), q("3")),
                (Some(q("1/2")), None, q("-1"))
            ]
        );
        // Inside one piece: one piece, both bounds the window's.
        assert_eq!(shown("3/4", "1"), [(None, None, q("-1"))]);
        // The borrowed bound is the emission's own time, not a copy.
        let (_, end, _) = h.pieces_over(&q("-1"), &q("1")).next().unwrap();
        assert!(std::ptr::eq(end.unwrap(), &h.emissions[0].0));
    }

    proptest::proptest! {
        /// P-002-window: one window's integral, with or without emissions
        /// inside it (and with emissions at its bounds, which change
        /// nothing), is the sum over its constant pieces of value times
        /// length, for the plain and the squared values.
        #[test]
        fn a_window_integral_is_the_sum_over_its_pieces(
            initial in -9i64..9,
            steps in proptest::collection::vec((1i64..4, -9i64..9), 0..6),
            a in -4i64..30,
            length in 0i64..12,
        ) {
            // Emission times on the grid of quarters, so that windows often
            // start or end exactly at one.
            let mut t = 0;
            let emissions: Vec<(BigRational, BigRational)> = steps
                .iter()
                .map(|&(dt, v)| {
                    t += dt;
                    (BigRational::new(t.into(), 4.into()), BigRational::from_integer(v.into()))
                })
                .collect();
            let h = History { initial: BigRational::from_integer(initial.into()), emissions };
            let (a, b) = (BigRational::new(a.into(), 4.into()), BigRational::new((a + length).into(), 4.into()));
            let by_pieces = |g: &dyn Fn(&BigRational) -> BigRational| -> BigRational {
                h.pieces_over(&a, &b)
                    .map(|(s, e, v)| g(v) * (e.unwrap_or(&b) - s.unwrap_or(&a)))
                    .sum()
            };
            proptest::prop_assert_eq!(h.integrate(&a, &b, |v| v.clone()), by_pieces(&|v| v.clone()));
            proptest::prop_assert_eq!(h.integrate(&a, &b, |v| v.squared()), by_pieces(&|v| v.squared()));
        }
    }
}
