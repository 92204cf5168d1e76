//! An open constraint's gap between its decisions, known exactly only
//! when a decision needs it (P-019-lazy-gap).
//!
//! The gap is `gap(since) + ∫ rate dt`, with the rate constant between
//! decisions. Updated exactly at every decision, `gap + rate (t − since)`
//! carries the least common multiple of the denominators of every decision
//! time since the constraint opened: on a chain of contacts that update
//! was most of the solve. Here each decision only records its rate change
//! as one pending product in the backend's long sum and moves a rigorous
//! `f64` enclosure of the gap; the exact gap is summed when the enclosure
//! cannot decide.

use crate::number::{Accumulator, Enclosure, Number};

/// The gap of an open constraint (the state a closed one keeps is unused).
#[derive(Debug, Clone)]
pub(super) struct OpenGap<T: Number> {
    /// The exact gap at `since`.
    gap: T,
    since: T,
    /// The rate on `[since, s_1)`, `s_1` the first deferred decision.
    since_rate: T,
    /// The rate since the last decision.
    rate: T,
    /// `Σ s_j (r_j − r_{j−1})` over the deferred decisions `s_j` whose rate
    /// changed, so that `gap(t) = gap(since) + rate t − since_rate since −
    /// jumps` (summation by parts).
    jumps: T::Sum,
    pending: bool,
    /// Enclosures of the gap at the last decision, of its time, and of the
    /// rate since; `None` where unknown (an untrusted magnitude).
    at_last: Option<Enclosure>,
    last: Option<Enclosure>,
    rate_enclosure: Option<Enclosure>,
}

impl<T: Number> OpenGap<T> {
    /// The exact gap `gap` at `at`, changing at `rate` from then on.
    pub(super) fn anchored(gap: T, at: &T, at_enclosure: Option<Enclosure>, rate: T) -> Self {
        OpenGap {
            at_last: Enclosure::of(&gap),
            last: at_enclosure,
            rate_enclosure: Enclosure::of(&rate),
            gap,
            since: at.clone(),
            since_rate: rate.clone(),
            rate,
            jumps: T::Sum::default(),
            pending: false,
        }
    }

    /// An enclosure of the gap at a later time `t` (given by its
    /// enclosure): the last one moved at the current rate.
    pub(super) fn enclosure_at(&self, t: Option<Enclosure>) -> Option<Enclosure> {
        let elapsed = t?.minus(self.last?)?;
        self.at_last?.plus(self.rate_enclosure?.times(elapsed)?)
    }

    /// A decision at `t` that needs no exact gap: the rate becomes `rate`.
    /// `at_t` is [`enclosure_at`](Self::enclosure_at)`(t_enclosure)`.
    pub(super) fn defer(
        &mut self,
        t: &T,
        t_enclosure: Option<Enclosure>,
        at_t: Option<Enclosure>,
        rate: T,
    ) {
        // Only exact backends defer, so `!=` is exact. The backend's long
        // sum takes `t (r - r_old)` in its cheapest form (with long rates,
        // two products, not the reduction of their difference: most of a
        // deferral on long runs of big values).
        debug_assert!(T::EXACT, "only exact backends defer");
        if rate != self.rate {
            self.jumps.push_product_of_difference(t, &rate, &self.rate);
            self.pending = true;
            self.rate_enclosure = Enclosure::of(&rate);
            self.rate = rate;
        }
        self.at_last = at_t;
        self.last = t_enclosure;
    }

    /// The exact gap at `t` (no earlier than the last decision).
    pub(super) fn exact_at(&mut self, t: &T) -> T {
        if self.pending {
            self.gap
                .plus(&self.rate.times(t))
                .minus(&self.since_rate.times(&self.since))
                .minus(&self.jumps.total())
        } else {
            self.gap.plus(&self.rate.times(&t.minus(&self.since)))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::number::{BigRational, SmallRational, q};
    use proptest::prelude::*;

    /// A rational `n / d` with small parts, as rates and time steps.
    fn small() -> impl Strategy<Value = BigRational> {
        (-50i64..50, 1i64..40).prop_map(|(n, d)| BigRational::new(n.into(), d.into()))
    }

    fn replay<T: Number>(
        gap: &BigRational,
        steps: &[(BigRational, BigRational)],
    ) -> (Vec<T>, Vec<Option<Enclosure>>) {
        // Decisions at the running sums of the (positive) steps, each
        // deferred; the exact gap and its enclosure read after each.
        let zero = T::zero();
        let mut open = OpenGap::anchored(
            T::from_rational(gap),
            &zero,
            Enclosure::of(&zero),
            T::zero(),
        );
        let mut t = T::zero();
        let (mut exact, mut enclosures) = (Vec::new(), Vec::new());
        for (step, rate) in steps {
            t = t.plus(&T::from_rational(step));
            let te = Enclosure::of(&t);
            let at_t = open.enclosure_at(te);
            exact.push(open.exact_at(&t));
            enclosures.push(at_t);
            open.defer(&t, te, at_t, T::from_rational(rate));
        }
        (exact, enclosures)
    }

    #[test]
    fn a_deferred_gap_is_the_integral_of_its_rates() {
        // Gap 1 at 0, rate 0 to 1/2, -1 to 3/2, 2 to 2: 1, 1, 0, 1.
        let steps = [(q("1/2"), q("-1")), (q("1"), q("2")), (q("1/2"), q("0"))];
        let (exact, enclosures) = replay::<BigRational>(&q("1"), &steps);
        assert_eq!(exact, [q("1"), q("0"), q("1")]);
        // The zero gap at 3/2 is enclosed, not decided positive.
        let at_zero = enclosures[1].unwrap();
        assert!(at_zero.lo <= 0.0 && 0.0 <= at_zero.hi && !at_zero.is_positive());
        assert!(enclosures[2].unwrap().is_positive());
    }

    proptest! {
        /// P-019-lazy-gap: after any deferred decisions, the exact gap is
        /// `gap(0) + Σ rate_j (s_{j+1} − s_j)` (summed here step by step,
        /// independently), the enclosure holds it, and both exact backends
        /// agree.
        #[test]
        fn deferred_decisions_keep_the_exact_gap_enclosed(
            gap in (0i64..100, 1i64..30).prop_map(|(n, d)| BigRational::new(n.into(), d.into())),
            steps in prop::collection::vec(
                ((1i64..60, 1i64..37).prop_map(|(n, d)| BigRational::new(n.into(), d.into())), small()),
                1..40,
            ),
        ) {
            let (exact, enclosures) = replay::<BigRational>(&gap, &steps);
            let (fast, _) = replay::<SmallRational>(&gap, &steps);
            let mut expected = gap.clone();
            let mut rate = BigRational::from_integer(0.into());
            for (k, (step, next_rate)) in steps.iter().enumerate() {
                expected += &rate * step;
                prop_assert_eq!(&exact[k], &expected);
                prop_assert_eq!(fast[k].to_rational(), expected.clone());
                prop_assert!(enclosures[k].unwrap().holds(&expected));
                rate = next_rate.clone();
            }
        }
    }
}
