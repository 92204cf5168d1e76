//! The history of one delay line: everything it carried.

use crate::number::Number;

/// Everything one line carried: the uniform initial value (the line's
/// contents at `t = 0`, i.e. what was "emitted" during `[-tau, 0)`) and each
/// emission `(time, value)` in increasing time. A front is stored only where
/// the value changes.
#[derive(Debug, Clone, PartialEq)]
pub struct History<T> {
    pub initial: T,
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
        let mut out = Vec::with_capacity(checkpoints.len());
        let Some(last) = checkpoints.last() else {
            return out;
        };
        let mut total = T::zero();
        let mut next = checkpoints.iter().peekable();
        self.for_each_piece(from, last, |a, b, value| {
            while let Some(c) = next.next_if(|c| c.total_cmp(b).is_le()) {
                out.push(total.plus(&value.times(&c.minus(a))));
            }
            total = total.plus(&value.times(&b.minus(a)));
        });
        out
    }

    /// `∫_a^b g(value(s)) ds` for `a <= b`, summing over the constant pieces.
    pub fn integrate(&self, a: &T, b: &T, g: impl Fn(&T) -> T) -> T {
        let mut total = T::zero();
        self.for_each_piece(a, b, |from, to, value| {
            total = total.plus(&g(value).times(&to.minus(from)));
        });
        total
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
}
