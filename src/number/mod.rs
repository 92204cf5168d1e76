//! The number trait the engine is generic over, and its exact reference
//! instance [`BigRational`].
//!
//! The engine needs only field operations, a total order and a sign; it never
//! names a concrete type. Exact backends must give the same answer as
//! `BigRational` bit for bit (P-003: every amplitude, state and event time is a
//! rational function of the inputs, so a field is all the engine needs).

mod decimal;
mod enclosure;
mod float;
mod parse;
mod rational;
mod small;
mod small_sum;
mod sum;

#[cfg(feature = "text")]
pub(crate) use decimal::abbreviated;
pub use decimal::{LONGEST_EXACT, brief, significant, to_decimal};
pub use enclosure::Enclosure;
pub use float::{F64_RANGE_LOG2, F64_TOLERANCE, Unrepresentable};
pub use parse::{ParseNumberError, parse_exact};
pub(crate) use rational::rational_text;
pub use small::SmallRational;
pub use small_sum::CommonDenominatorSum;
pub use sum::{Accumulator, PairwiseSum};

use std::cmp::Ordering;
use std::fmt::Debug;

pub use num_rational::BigRational;

/// The arithmetic the engine runs on.
///
/// Operations take references so that big-number backends need not clone.
/// `total_cmp` must be a total order consistent with the field; for exact
/// types it is the usual order of the rationals.
///
/// ```
/// use exactwave::number::{Number, BigRational, parse_exact};
/// let a: BigRational = parse_exact("0.2").unwrap();
/// let b = BigRational::from_rational(&parse_exact("37/20").unwrap());
/// assert_eq!(a.plus(&b).exact_text(), "41/20");
/// ```
pub trait Number: Clone + Debug + PartialEq + Send + Sync + 'static {
    /// Short name used in reports (`"exact"`, `"f64"`, …).
    const NAME: &'static str;
    /// Whether `==` and `total_cmp` are exact (no rounding anywhere).
    const EXACT: bool;
    /// How this backend adds long sums (the results layer's sums over
    /// histories and profiles): any [`Accumulator`] whose total is the
    /// running sum's, exactly for exact backends.
    type Sum: Accumulator<Self>;

    /// The number 0.
    fn zero() -> Self;
    /// The number 1.
    fn one() -> Self;
    /// The integer `n`.
    fn from_integer(n: i64) -> Self;
    /// Converts an exact input value; inexact backends round here.
    fn from_rational(r: &BigRational) -> Self;
    /// The exact value this number stands for (a float's binary fraction).
    fn to_rational(&self) -> BigRational;
    /// An `f64` approximation, a few units in the last place off at most: for
    /// figures, progress reports, and comparisons that the approximations
    /// already decide. It must be within `2^-47` relative of a value of
    /// magnitude at least `1e-300` (or not finite), and below `1e-290` in
    /// magnitude for a smaller value: [`Enclosure`] relies on it
    /// (P-019-enclosure).
    fn to_f64(&self) -> f64;

    /// `self + rhs`.
    fn plus(&self, rhs: &Self) -> Self;
    /// `self - rhs`.
    fn minus(&self, rhs: &Self) -> Self;
    /// `self * rhs`.
    fn times(&self, rhs: &Self) -> Self;
    /// Division; callers guarantee `rhs` is non-zero.
    fn divided_by(&self, rhs: &Self) -> Self;
    /// `-self`.
    fn negated(&self) -> Self;

    /// The total order: the order of the rationals for exact backends,
    /// [`f64::total_cmp`] (no tolerance) for `f64`.
    fn total_cmp(&self, other: &Self) -> Ordering;

    /// Whether two values stand for the same model value: two event times
    /// for the same instant, or a new outgoing wave for no change (then no
    /// front is emitted). Exact backends: equality. Inexact ones may allow a
    /// tolerance here; `total_cmp` must stay a strict total order.
    fn coincides(&self, other: &Self) -> bool {
        self.total_cmp(other) == Ordering::Equal
    }
    /// The sign of `self` compared with zero.
    fn sign(&self) -> Ordering;

    /// Exact text: `"p/q"` in lowest terms, or `"p"` when `q = 1`.
    fn exact_text(&self) -> String {
        rational::rational_text(&self.to_rational())
    }

    /// Whether [`sign`](Self::sign) is zero: exactly zero on exact backends,
    /// within the tolerance on inexact ones.
    fn is_zero(&self) -> bool {
        self.sign() == Ordering::Equal
    }
    /// Whether [`sign`](Self::sign) is positive (for a strain or a force:
    /// tension).
    fn is_positive(&self) -> bool {
        self.sign() == Ordering::Greater
    }
    /// Whether [`sign`](Self::sign) is negative (for a strain or a force:
    /// compression).
    fn is_negative(&self) -> bool {
        self.sign() == Ordering::Less
    }
    /// `self · self`; backends may skip the cross-reduction of a general
    /// product (the square of a reduced fraction is reduced).
    fn squared(&self) -> Self {
        self.times(self)
    }
    /// `self / 2`; backends may skip the general division (halving a
    /// reduced fraction halves an even numerator or doubles the
    /// denominator, and stays reduced).
    fn halved(&self) -> Self {
        self.divided_by(&Self::from_integer(2))
    }
    /// `|self|`.
    fn abs(&self) -> Self {
        if self.is_negative() {
            self.negated()
        } else {
            self.clone()
        }
    }
    /// The order of `self` against `a - b` when the backend can tell it
    /// without forming the reduced difference (a cross-multiplication, no
    /// gcd); `None` when it cannot, and then the
    /// caller forms `a - b`. Exact backends: the exact order.
    ///
    /// ```
    /// use exactwave::number::{Number, SmallRational};
    /// let q = |n, d| SmallRational::from_integer(n).divided_by(&SmallRational::from_integer(d));
    /// // 1/6 against 1/2 - 1/3 = 1/6: equal.
    /// assert_eq!(q(1, 6).cmp_difference_fast(&q(1, 2), &q(1, 3)), Some(std::cmp::Ordering::Equal));
    /// ```
    fn cmp_difference_fast(&self, a: &Self, b: &Self) -> Option<Ordering> {
        let _ = (a, b);
        None
    }

    /// The value as `n / d` in lowest terms with both parts machine words
    /// (`d > 0`), where the backend holds it so and says so cheaply: `fast`'s
    /// word tier. `None` otherwise, and for every value of a backend that
    /// does not offer it (the reference and `f64`): the domain index then
    /// orders times by their approximations (P-009-keys).
    ///
    /// ```
    /// use exactwave::number::{Number, SmallRational};
    /// let third = SmallRational::one().divided_by(&SmallRational::from_integer(3));
    /// assert_eq!(third.word_parts(), Some((1, 3)));
    /// ```
    fn word_parts(&self) -> Option<(i64, i64)> {
        None
    }

    /// The larger of the two by [`total_cmp`](Self::total_cmp); `self` on a
    /// tie.
    fn max_of(self, other: Self) -> Self {
        if other.total_cmp(&self) == Ordering::Greater {
            other
        } else {
            self
        }
    }

    /// Whether this backend can run on an exact input value (or a constant
    /// derived from the inputs) without overflow or underflow; checked
    /// before a run (`Network::unrepresentable`). Exact backends take every
    /// rational; `f64` takes zero or magnitudes in `[2^-200, 2^200]`.
    fn check_representable(value: &BigRational) -> Result<(), Unrepresentable> {
        let _ = value;
        Ok(())
    }

    /// Whether this backend tells a segment's length or travel time (the
    /// distance between its two ends, the time a front takes from one to
    /// the other) from zero; checked before a run with
    /// [`check_representable`](Self::check_representable), on values it
    /// represents. Exact backends tell every positive value; `f64` one above
    /// its tolerance [`F64_TOLERANCE`] (P-010-range).
    fn check_resolved(value: &BigRational) -> Result<(), Unrepresentable> {
        let _ = value;
        Ok(())
    }
}

/// Relative separation beyond which two `f64` approximations of exact
/// values are surely in the order of the values: a conversion is off by a
/// few units in the last place (about `1e-16` relative), far below this.
const SURE: f64 = 1e-12;

/// The order of two numbers, from their `f64` approximations
/// ([`Number::to_f64`]) when these are far enough apart to be sure, else
/// from [`Number::total_cmp`]. It is always the exact order, so it is a
/// consistent total order, and most comparisons of big exact numbers cost a
/// float comparison.
pub(crate) fn order_by_approx<T: Number>(a: &T, a_approx: f64, b: &T, b_approx: f64) -> Ordering {
    let scale = a_approx.abs().max(b_approx.abs());
    // Normal and finite: subnormal conversions lose their relative precision.
    let trusted = scale.is_finite() && scale >= f64::MIN_POSITIVE;
    if trusted && (a_approx - b_approx).abs() > SURE * scale {
        a_approx.total_cmp(&b_approx)
    } else {
        a.total_cmp(b)
    }
}

/// Test shorthand: an exact number from its text.
#[cfg(test)]
pub(crate) fn q(text: &str) -> BigRational {
    parse_exact(text).expect("a valid number in a test")
}
