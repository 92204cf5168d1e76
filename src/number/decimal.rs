//! Decimal rendering of exact rationals, rounded half away from zero, done in
//! integers so that huge numerators and denominators never pass through `f64`.

use num_bigint::{BigInt, Sign};
use num_integer::Integer;
use num_rational::BigRational;
use num_traits::{Signed, Zero};

/// `r` with `digits` digits after the point, rounded half away from zero.
///
/// ```
/// use exactwave::number::{to_decimal, parse_exact};
/// assert_eq!(to_decimal(&parse_exact("23/64").unwrap(), 4), "0.3594");
/// assert_eq!(to_decimal(&parse_exact("-1/3").unwrap(), 2), "-0.33");
/// assert_eq!(to_decimal(&parse_exact("-1/1000").unwrap(), 2), "-0.00");
/// ```
pub fn to_decimal(r: &BigRational, digits: usize) -> String {
    let scale = BigInt::from(10).pow(digits as u32);
    let scaled = r.abs() * BigRational::from_integer(scale.clone());
    let (q, rem) = scaled.numer().div_rem(scaled.denom());
    let twice = rem * 2;
    let rounded = if twice >= *scaled.denom() { q + 1 } else { q };
    let (int_part, frac_part) = rounded.div_rem(&scale);
    let sign = if r.numer().sign() == Sign::Minus && !r.is_zero() {
        "-"
    } else {
        ""
    };
    if digits == 0 {
        format!("{sign}{int_part}")
    } else {
        format!("{sign}{int_part}.{frac_part:0>digits$}")
    }
}
