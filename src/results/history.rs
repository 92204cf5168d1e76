//! The history of one delay line: everything it carried.

use crate::number::Number;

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
        if k == 0 {
            &self.initial
        } else {
            &self.emissions[k - 1].1
        }
    }

    /// Calls `visit(start, end, value)` for each constant piece of the
    /// history over `[a, b]` (`a <= b`), in time order: the value at `a` up
    /// to the first emission after `a`, and so on up to `b`.
    pub fn for_each_piece<'a>(&'a self, a: &T, b: &T, mut visit: impl FnMut(&T, &T, &'a T)) {
        let mut from = a.clone();
        let mut value = self.at(a);
        let start = self
            .emissions
            .partition_point(|(t, _)| t.total_cmp(a).is_le());
        for (t, v) in &self.emissions[start..] {
            if t.total_cmp(b).is_ge() {
                break;
            }
            visit(&from, t, value);
            from = t.clone();
            value = v;
        }
        visit(&from, b, value);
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
        // and no difference of two (large) times. The sum is pairwise:
        // event times bring new denominators, and adding each term to a
        // grown total would make every addition as costly as the total.
        let mut out = Vec::with_capacity(checkpoints.len());
        let mut jumps = PairwiseSum::default(); // Σ s_k (v_k - v_{k-1})
        let mut value = g(self.at(from));
        let start = value.times(from);
        let first = self
            .emissions
            .partition_point(|(t, _)| t.total_cmp(from).is_le());
        let mut emissions = self.emissions[first..].iter().peekable();
        for c in checkpoints {
            while let Some((s, v)) = emissions.next_if(|(s, _)| s.total_cmp(c).is_le()) {
                let v = g(v);
                jumps.push(s.times(&v.minus(&value)));
                value = v;
            }
            out.push(value.times(c).minus(&start).minus(&jumps.total()));
        }
        out
    }

    /// `∫_a^b g(value(s)) ds` for `a <= b`, summing over the constant pieces.
    pub fn integrate(&self, a: &T, b: &T, g: impl Fn(&T) -> T) -> T {
        self.integrals_of(a, &[b], g).swap_remove(0)
    }
}

/// An exact sum built as a balanced tree of additions: terms of similar
/// size are added first, so a long sum of terms whose denominators differ
/// costs about a sorting pass of additions, not one addition of the whole
/// total per term. Exact arithmetic is associative: the value is that of the
/// plain running sum.
#[derive(Debug, Clone)]
pub(crate) struct PairwiseSum<T> {
    /// Partial sums of `2^level` terms each, levels decreasing.
    stack: Vec<(u32, T)>,
}

impl<T> Default for PairwiseSum<T> {
    fn default() -> Self {
        PairwiseSum { stack: Vec::new() }
    }
}

impl<T: Number> PairwiseSum<T> {
    pub(crate) fn push(&mut self, term: T) {
        let mut item = (0, term);
        while let Some((level, _)) = self.stack.last()
            && *level == item.0
        {
            let (level, top) = self.stack.pop().expect("just seen");
            item = (level + 1, top.plus(&item.1));
        }
        self.stack.push(item);
    }

    /// The sum of every term so far.
    pub(crate) fn total(&self) -> T {
        self.stack
            .iter()
            .rev()
            .fold(T::zero(), |acc, (_, v)| acc.plus(v))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::number::q;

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

    #[test]
    fn a_pairwise_sum_is_the_running_sum() {
        let mut sum = PairwiseSum::default();
        let mut running = q("0");
        for k in 1..=37 {
            let term = q(&format!("{}/{}", k * k - 20, 2 * k + 1));
            running += &term;
            sum.push(term);
            assert_eq!(sum.total(), running, "after {k} terms");
        }
    }

    /// The cost the doc promises: after `n` terms the sum holds one
    /// partial per binary digit 1 of `n` (a partial of `2^k` terms per bit
    /// `k`, largest first), so each push adds at most `log2 n` pairs and a
    /// total adds `n.count_ones()` partials, never all `n` terms.
    #[test]
    fn a_pairwise_sum_keeps_one_partial_per_binary_digit() {
        let mut sum = PairwiseSum::default();
        for n in 1u32..=37 {
            sum.push(q(&format!("1/{n}")));
            let levels: Vec<u32> = sum.stack.iter().map(|(level, _)| *level).collect();
            let bits: Vec<u32> = (0..32).rev().filter(|k| n & (1 << k) != 0).collect();
            assert_eq!(levels, bits, "after {n} terms");
        }
    }
}
