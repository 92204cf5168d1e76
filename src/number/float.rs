//! `f64`: the same event algorithm in floating point, as a baseline.
//!
//! # The tolerance, and why
//!
//! The engine makes every discrete decision through two questions: the
//! [`sign`](Number::sign) of a value (is the closed force tensile? is the gap
//! zero? is the gap rate negative?) and the [`total_cmp`](Number::total_cmp)
//! of two times (do these events happen at the same instant?). Exact
//! arithmetic answers both without error. In `f64` a value that is exactly
//! zero in the model — the force of a zero-force tie, the rate of a grazing
//! touch, the gap at the instant it closes, the difference of two arrival
//! times that coincide — comes out as a few units in the last place of the
//! numbers it was computed from, with either sign. Decided literally, such a
//! value flips the discrete outcome: a constraint opens under a tension of
//! `1e-17`, a touch becomes a collision, two simultaneous arrivals become
//! two instants with a node decision in between.
//!
//! So this backend decides with a tolerance [`F64_TOLERANCE`] `= 1e-9`:
//!
//! - `sign(x)` is `Equal` when `|x| <= 1e-9` (absolute);
//! - `coincides(a, b)` — two event times of one instant, or an outgoing
//!   wave that did not change — when `|a - b| <= 1e-9 max(1, |a|, |b|)`
//!   (absolute near zero, relative for large values);
//! - `total_cmp` is `f64::total_cmp`, a strict total order, so the event
//!   queue and sorts stay consistent.
//!
//! The absolute part assumes the scene is written in units where the values
//! are of order one, as the model's relative units are (`c = 1`, `l = 1`,
//! `V0 = 1`): velocities, strains, forces, gaps and times near 1. Then the
//! rounding noise of one operation is about `1e-16`, and a run accumulates
//! it over at most millions of operations along a causal chain, which stays
//! well below `1e-9`; while `1e-9` is far below any difference that means
//! something physically in those units. The price is the other side of the
//! same coin: a genuine force, rate, gap or time difference smaller than the
//! tolerance is taken for zero (a separation shorter than `1e-9 l/a` is
//! missed, a collision at a rate of `1e-10` is taken for a touch). No
//! tolerance is right for every scene; the exact backends need none.
//!
//! `coincides` is not transitive for chains of values each within the
//! tolerance of the next; the engine groups an instant from its earliest
//! event, so a chain cannot drift, and in the model event times are either
//! equal or separated by far more than `1e-9`.
//!
//! [`to_rational`](Number::to_rational) is the exact binary fraction of the
//! float; [`from_rational`](Number::from_rational) rounds to nearest.
//!
//! # The values it accepts
//!
//! A double holds magnitudes from about `2.2e-308` to `1.8e308`; beyond, a
//! value overflows to infinity (and the run computes nonsense or stops on a
//! non-finite number) or underflows to zero (a bar of length `1e-400`
//! becomes a bar of length 0). The results multiply up to four inputs or
//! constants derived from them (an energy is `rho A f^2 L`), so an input
//! that is itself representable can still overflow them. Hence the backend
//! accepts, for every input value and every constant derived from the
//! inputs (impedance, travel time, mass per length, the initial waves),
//! only zero or a magnitude in `[2^-200, 2^200]` (about `6.2e-61` to
//! `1.6e60`), a fifth of the exponent range each way:
//! [`check_representable`](Number::check_representable) refuses the rest
//! before a run, and a product of four accepted values keeps a margin of
//! `2^224` against overflow for the growth of wave amplitudes at junctions
//! and for sums. The exact backends accept every rational.

use std::cmp::Ordering;

use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{Signed, ToPrimitive, Zero};

use super::Number;

/// The tolerance of the `f64` backend's decisions (see the module docs).
pub const F64_TOLERANCE: f64 = 1e-9;

/// The `f64` backend accepts input values and derived constants of
/// magnitude `2^-F64_RANGE_LOG2 ..= 2^F64_RANGE_LOG2`, or zero (see the
/// module docs).
pub const F64_RANGE_LOG2: u32 = 200;

/// Why a backend refuses an exact value before a run.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum Unrepresentable {
    /// The magnitude is above the backend's largest accepted value.
    #[error(
        "is too large for the {backend} backend: about {value}, above its limit {limit} \
         (the exact backends take any value)"
    )]
    TooLarge {
        /// The backend's name (`f64`).
        backend: &'static str,
        /// The value, in scientific notation.
        value: String,
        /// The largest accepted magnitude.
        limit: String,
    },
    /// The magnitude is nonzero but below the backend's smallest accepted
    /// value.
    #[error(
        "is too small for the {backend} backend: about {value}, nonzero but below its limit \
         {limit} (the exact backends take any value)"
    )]
    TooSmall {
        /// The backend's name (`f64`).
        backend: &'static str,
        /// The value, in scientific notation.
        value: String,
        /// The smallest accepted nonzero magnitude.
        limit: String,
    },
    /// A length or a travel time the backend takes for zero: nonzero, but
    /// within its tolerance (P-010-range).
    #[error(
        "is within the {backend} backend's tolerance of zero: about {value}, not above \
         {tolerance}, so it cannot tell the segment's ends, nor a front's emission and its \
         arrival, apart (the exact backends take any value)"
    )]
    WithinTolerance {
        /// The backend's name (`f64`).
        backend: &'static str,
        /// The value, in scientific notation.
        value: String,
        /// The backend's tolerance.
        tolerance: String,
    },
}

/// `2^e` exactly, for `e` of either sign.
fn power_of_two(e: i32) -> BigRational {
    let p = BigRational::from_integer(BigInt::from(1) << e.unsigned_abs());
    if e < 0 { p.recip() } else { p }
}

/// `r` in scientific notation with four significant digits (`1e400`,
/// `-2.5e-70`), computed exactly so that it works far beyond `f64`.
fn scientific(r: &BigRational) -> String {
    if Zero::is_zero(r) {
        return "0".into();
    }
    let digits = |n: &BigInt| n.magnitude().to_string().len() as i64;
    let mut e = digits(r.numer()) - digits(r.denom());
    let scale = BigRational::from_integer(BigInt::from(10).pow(e.unsigned_abs() as u32));
    let scaled = if e >= 0 { r / scale } else { r * scale };
    // |scaled| is within (0.1, 10).
    let mut m = ToPrimitive::to_f64(&scaled).unwrap_or(0.0);
    if m.abs() < 1.0 {
        m *= 10.0;
        e -= 1;
    }
    let mantissa = format!("{m:.3}");
    let mantissa = mantissa.trim_end_matches('0').trim_end_matches('.');
    format!("{mantissa}e{e}")
}

impl Number for f64 {
    const NAME: &'static str = "f64";
    const EXACT: bool = false;
    type Sum = super::PairwiseSum<Self>;

    fn zero() -> Self {
        0.0
    }
    fn one() -> Self {
        1.0
    }
    fn from_integer(n: i64) -> Self {
        n as f64
    }
    fn from_rational(r: &BigRational) -> Self {
        ToPrimitive::to_f64(r).unwrap_or(f64::NAN)
    }
    /// The exact binary fraction of the float.
    ///
    /// # Panics
    /// On NaN or an infinity, which no finite scene produces.
    fn to_rational(&self) -> BigRational {
        BigRational::from_float(*self).expect("a finite f64")
    }
    fn to_f64(&self) -> f64 {
        *self
    }
    /// The shortest decimal that reads back as this float.
    fn exact_text(&self) -> String {
        format!("{self}")
    }

    #[inline]
    fn plus(&self, rhs: &Self) -> Self {
        self + rhs
    }
    #[inline]
    fn minus(&self, rhs: &Self) -> Self {
        self - rhs
    }
    #[inline]
    fn times(&self, rhs: &Self) -> Self {
        self * rhs
    }
    #[inline]
    fn divided_by(&self, rhs: &Self) -> Self {
        self / rhs
    }
    #[inline]
    fn negated(&self) -> Self {
        -self
    }

    #[inline]
    fn total_cmp(&self, other: &Self) -> Ordering {
        f64::total_cmp(self, other)
    }
    #[inline]
    fn coincides(&self, other: &Self) -> bool {
        let scale = 1f64.max(f64::abs(*self)).max(f64::abs(*other));
        f64::abs(self - other) <= F64_TOLERANCE * scale
    }
    #[inline]
    fn sign(&self) -> Ordering {
        if f64::abs(*self) <= F64_TOLERANCE {
            Ordering::Equal
        } else if *self > 0.0 {
            Ordering::Greater
        } else {
            Ordering::Less
        }
    }

    /// Above the tolerance: a place or a time span within it of zero
    /// `coincides` with zero (P-010-range).
    fn check_resolved(value: &BigRational) -> Result<(), Unrepresentable> {
        let x = Self::from_rational(value);
        if x != 0.0 && x.coincides(&0.0) {
            Err(Unrepresentable::WithinTolerance {
                backend: Self::NAME,
                value: scientific(value),
                tolerance: format!("{F64_TOLERANCE:e}"),
            })
        } else {
            Ok(())
        }
    }

    /// Zero, or a magnitude within `2^-200 ..= 2^200` (module docs).
    fn check_representable(value: &BigRational) -> Result<(), Unrepresentable> {
        let limit = F64_RANGE_LOG2 as i32;
        let magnitude = Signed::abs(value);
        if Zero::is_zero(&magnitude) {
            Ok(())
        } else if magnitude > power_of_two(limit) {
            Err(Unrepresentable::TooLarge {
                backend: Self::NAME,
                value: scientific(value),
                limit: format!("2^{limit} = {}", scientific(&power_of_two(limit))),
            })
        } else if magnitude < power_of_two(-limit) {
            Err(Unrepresentable::TooSmall {
                backend: Self::NAME,
                value: scientific(value),
                limit: format!("2^-{limit} = {}", scientific(&power_of_two(-limit))),
            })
        } else {
            Ok(())
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::number::parse_exact;

    #[test]
    fn rounding_noise_is_zero() {
        let x = 0.1 + 0.2 - 0.3;
        assert_ne!(x, 0.0);
        assert_eq!(x.sign(), Ordering::Equal);
        assert!((0.1f64 + 0.2).coincides(&0.3));
        // The order itself stays strict, so queues and sorts are consistent.
        assert_eq!(Number::total_cmp(&(0.1f64 + 0.2), &0.3), Ordering::Greater);
        assert_eq!(1e-8f64.sign(), Ordering::Greater);
        assert_eq!((-1e-8f64).sign(), Ordering::Less);
        assert!(!1.0f64.coincides(&(1.0 + 1e-8)));
        // Relative for large times.
        assert!(1e6f64.coincides(&(1e6 + 1e-4)));
        assert!(!1e6f64.coincides(&(1e6 + 1e-2)));
    }

    #[test]
    fn to_rational_is_the_exact_binary_fraction() {
        assert_eq!(0.5f64.to_rational(), parse_exact("1/2").unwrap());
        assert_eq!(
            0.1f64.to_rational(),
            parse_exact("3602879701896397/36028797018963968").unwrap()
        );
        // Reports print the shortest decimal that reads back as the float.
        assert_eq!(0.1f64.exact_text(), "0.1");
        assert_eq!((-3.0f64).exact_text(), "-3");
        let r = parse_exact("1/3").unwrap();
        let x = f64::from_rational(&r);
        assert_eq!(x, 1.0 / 3.0);
        assert_eq!(f64::from_rational(&x.to_rational()), x);
    }

    #[test]
    fn representable_range_is_zero_or_two_to_the_plus_minus_200() {
        let check = |s: &str| f64::check_representable(&parse_exact(s).unwrap());
        assert_eq!(check("0"), Ok(()));
        assert_eq!(check("-37/20"), Ok(()));
        // The bounds themselves are accepted, exactly.
        let top = BigRational::from_integer(BigInt::from(1) << 200u32);
        assert_eq!(f64::check_representable(&top), Ok(()));
        assert_eq!(f64::check_representable(&-top.recip()), Ok(()));
        let above = &top + BigRational::from_integer(1.into());
        assert!(matches!(
            f64::check_representable(&above),
            Err(Unrepresentable::TooLarge { .. })
        ));
        let below = (&top + BigRational::from_integer(1.into())).recip();
        assert!(matches!(
            f64::check_representable(&below),
            Err(Unrepresentable::TooSmall { .. })
        ));
        // 2^200 = 1.607e60 (by hand: 200 log10 2 = 60.206, 10^0.206 = 1.607).
        assert_eq!(
            check("1e400").unwrap_err().to_string(),
            "is too large for the f64 backend: about 1e400, above its limit 2^200 = 1.607e60 \
             (the exact backends take any value)"
        );
        assert_eq!(
            check("-2.5e-70").unwrap_err().to_string(),
            "is too small for the f64 backend: about -2.5e-70, nonzero but below its limit \
             2^-200 = 6.223e-61 (the exact backends take any value)"
        );
        // Exact backends take anything.
        assert_eq!(
            BigRational::check_representable(&parse_exact("1e-400").unwrap()),
            Ok(())
        );
    }

    #[test]
    fn scientific_notation_is_exact_far_beyond_f64() {
        let sci = |s: &str| scientific(&parse_exact(s).unwrap());
        assert_eq!(sci("1e400"), "1e400");
        assert_eq!(sci("-1e-400"), "-1e-400");
        assert_eq!(sci("37/20"), "1.85e0");
        assert_eq!(sci("0.05"), "5e-2");
        assert_eq!(sci("0"), "0");
    }

    #[test]
    fn name_and_exactness() {
        assert_eq!(<f64 as Number>::NAME, "f64");
        const { assert!(!<f64 as Number>::EXACT) };
    }
}
