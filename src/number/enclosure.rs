//! Rigorous `f64` enclosures of exact values: an interval `[lo, hi]` that
//! surely holds the value, so that a decision its bounds already make
//! needs no exact arithmetic (P-019-enclosure).
//!
//! Each operation rounds to nearest and then steps one float outward
//! (`next_down` / `next_up`): the exact result of a floating operation is
//! within half a unit in the last place of the rounded one, so it lies
//! between the two neighbours. A crate of interval arithmetic (inari) needs
//! CPU features and a build setup this crate does not ask of its users; the
//! four operations here are all the solver needs.

use super::Number;

/// The half-width of an enclosure relative to its approximation: `2^-46`,
/// twice the error [`Number::to_f64`] may have (`2^-47`, far above the few
/// units in the last place, `2^-52` each, of every backend).
const HALF_WIDTH: f64 = 1.0 / (1u64 << 46) as f64;
/// Below this magnitude a conversion may be subnormal or zero, and its
/// relative error unbounded: such values get no enclosure.
const MIN_TRUSTED: f64 = 1e-290;
/// Above this, products of two enclosures could overflow.
const MAX_TRUSTED: f64 = 1e150;

/// A closed interval `[lo, hi]` of `f64` that holds an exact value.
///
/// ```
/// # use exactwave::number::{BigRational, Enclosure, Number, parse_exact};
/// let third: BigRational = parse_exact("1/3").unwrap();
/// let e = Enclosure::of(&third).unwrap();
/// assert!(e.lo < 1.0 / 3.0 && 1.0 / 3.0 < e.hi);
/// assert!(e.is_positive());
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Enclosure {
    /// A lower bound of the value.
    pub lo: f64,
    /// An upper bound of the value.
    pub hi: f64,
}

impl Enclosure {
    /// The exact zero.
    pub const ZERO: Enclosure = Enclosure { lo: 0.0, hi: 0.0 };

    /// An enclosure of `x` from its approximation, or `None` where the
    /// approximation's error is not bounded (tiny, huge or not finite).
    pub fn of<T: Number>(x: &T) -> Option<Enclosure> {
        Self::with_approximation(x, x.to_f64())
    }

    /// [`of`](Self::of) `x`, given its approximation `a = x.to_f64()`.
    pub fn with_approximation<T: Number>(x: &T, a: f64) -> Option<Enclosure> {
        if x.is_zero() {
            return Some(Enclosure::ZERO);
        }
        Self::around(a)
    }

    /// An enclosure of a nonzero exact value from its approximation `a`
    /// (its [`Number::to_f64`]).
    pub fn around(a: f64) -> Option<Enclosure> {
        let m = a.abs();
        if !(MIN_TRUSTED..=MAX_TRUSTED).contains(&m) {
            return None;
        }
        // `m · 2^-46` is exact (a power-of-two scaling of a normal float).
        let delta = m * HALF_WIDTH;
        Some(Enclosure {
            lo: (a - delta).next_down(),
            hi: (a + delta).next_up(),
        })
    }

    /// The interval of `x + y` for `x` in `self`, `y` in `other`.
    pub fn plus(self, other: Enclosure) -> Option<Enclosure> {
        Self::checked(
            (self.lo + other.lo).next_down(),
            (self.hi + other.hi).next_up(),
        )
    }

    /// The interval of `x - y`.
    pub fn minus(self, other: Enclosure) -> Option<Enclosure> {
        Self::checked(
            (self.lo - other.hi).next_down(),
            (self.hi - other.lo).next_up(),
        )
    }

    /// The interval of `x · y`: the extreme products of the ends.
    pub fn times(self, other: Enclosure) -> Option<Enclosure> {
        let p = [
            self.lo * other.lo,
            self.lo * other.hi,
            self.hi * other.lo,
            self.hi * other.hi,
        ];
        let (lo, hi) = p
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &x| {
                (lo.min(x), hi.max(x))
            });
        Self::checked(lo.next_down(), hi.next_up())
    }

    /// The interval of `sqrt(x)` for the nonnegative `x` in `self` (its
    /// negative part, where a root does not exist, cut off); `None` when
    /// all of it is negative. IEEE `sqrt` rounds correctly, so one step
    /// outward holds the root.
    pub fn sqrt(self) -> Option<Enclosure> {
        if self.hi < 0.0 {
            return None;
        }
        let lo = if self.lo > 0.0 {
            self.lo.sqrt().next_down().max(0.0)
        } else {
            0.0
        };
        Self::checked(lo, self.hi.sqrt().next_up())
    }

    /// Whether every value in the interval is positive.
    pub fn is_positive(self) -> bool {
        self.lo > 0.0
    }

    /// Whether `x` lies in the interval, compared exactly (every finite
    /// `f64` is a binary fraction): the tests' check of an enclosure.
    #[cfg(test)]
    pub(crate) fn holds(self, x: &super::BigRational) -> bool {
        let lo = super::BigRational::from_float(self.lo).unwrap();
        let hi = super::BigRational::from_float(self.hi).unwrap();
        lo <= *x && *x <= hi
    }

    fn checked(lo: f64, hi: f64) -> Option<Enclosure> {
        // NaN fails both tests, so a NaN end gives `None` too.
        (lo.is_finite() && hi.is_finite()).then_some(Enclosure { lo, hi })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::number::{BigRational, SmallRational, q};
    use proptest::prelude::*;

    /// A rational of up to 60-bit numerator and denominator, any sign.
    fn rational() -> impl Strategy<Value = BigRational> {
        (any::<i64>(), 1..u64::MAX)
            .prop_map(|(n, d)| BigRational::new((n >> 4).into(), (d >> 4).max(1).into()))
    }

    #[test]
    fn zero_is_exact_and_untrusted_magnitudes_have_no_enclosure() {
        assert_eq!(Enclosure::of(&q("0")), Some(Enclosure::ZERO));
        assert_eq!(Enclosure::around(f64::NAN), None);
        assert_eq!(Enclosure::around(f64::INFINITY), None);
        assert_eq!(Enclosure::around(1e-300), None);
        assert_eq!(Enclosure::around(1e200), None);
        // 10^-300 as an exact value converts to a float too tiny to trust.
        let tiny = BigRational::new(1.into(), num_bigint::BigInt::from(10).pow(300));
        assert_eq!(Enclosure::of(&tiny), None);
    }

    #[test]
    fn an_overflowing_product_has_no_enclosure() {
        let big = Enclosure::around(1e150).unwrap();
        let square = big.times(big).unwrap();
        // 10^300 squared overflows.
        assert!(square.lo > 1e299 && square.times(square).is_none());
        assert!(!Enclosure::ZERO.is_positive());
    }

    /// A negative interval holds no value with a root; the root of zero is
    /// zero, held by `[0, up(0)]`.
    #[test]
    fn roots_of_negative_intervals_do_not_exist_and_of_zero_is_zero() {
        assert_eq!(Enclosure { lo: -2.0, hi: -1.0 }.sqrt(), None);
        let root = Enclosure::ZERO.sqrt().unwrap();
        assert_eq!((root.lo, root.hi), (0.0, 0f64.next_up()));
    }

    proptest! {
        /// P-019-enclosure: the enclosure of a value's approximation, and
        /// the sum, difference and product of two enclosures, hold the
        /// exact values, on both exact backends' conversions.
        #[test]
        fn enclosures_hold_the_exact_results(a in rational(), b in rational()) {
            let ea = Enclosure::of(&a).unwrap();
            let eb = Enclosure::of(&b).unwrap();
            prop_assert!(ea.holds(&a));
            let fast = Enclosure::of(&SmallRational::from_rational(&a)).unwrap();
            prop_assert!(fast.holds(&a));
            prop_assert!(ea.plus(eb).unwrap().holds(&(&a + &b)));
            prop_assert!(ea.minus(eb).unwrap().holds(&(&a - &b)));
            prop_assert!(ea.times(eb).unwrap().holds(&(&a * &b)));
            // Chained, as the solver chains them: a + b (a - b).
            let chained = ea.plus(eb.times(ea.minus(eb).unwrap()).unwrap()).unwrap();
            prop_assert!(chained.holds(&(&a + &b * (&a - &b))));
        }

        /// P-019-enclosure: the root of the enclosure of a nonnegative
        /// value holds the value's root (`lo^2 <= a <= hi^2`, exactly).
        #[test]
        fn roots_hold_the_exact_root(a in rational()) {
            let a = Number::abs(&a);
            let root = Enclosure::of(&a).unwrap().sqrt().unwrap();
            let lo = BigRational::from_float(root.lo).unwrap();
            let hi = BigRational::from_float(root.hi).unwrap();
            prop_assert!(root.lo >= 0.0 && &lo * &lo <= a && a <= &hi * &hi);
            // The cut-off negative part: a root of what may be zero.
            let around_zero = Enclosure { lo: -root.hi, hi: root.hi }.sqrt().unwrap();
            prop_assert_eq!(around_zero.lo, 0.0);
        }

        /// Long values (the fast backend's big tier, converted by the fast
        /// conversion) are held too.
        #[test]
        fn long_values_are_held(n in rational(), k in 1u32..12) {
            // |a| < 1, so the value stays below k while its numerator and
            // denominator grow by some 60 bits a step.
            let a = &n / (Number::abs(&n) + BigRational::from_integer(1.into()));
            let long = (0..k).fold(a.clone(), |acc, i| {
                &acc * &a + BigRational::new(1.into(), (3 + i).into())
            });
            prop_assume!(long != BigRational::from_integer(0.into()));
            if let Some(e) = Enclosure::of(&SmallRational::from_rational(&long)) {
                prop_assert!(e.holds(&long));
            }
            if let Some(e) = Enclosure::of(&long) {
                prop_assert!(e.holds(&long));
            }
        }
    }
}
