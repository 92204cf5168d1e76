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

/// The longest exact text printed whole in a sentence or a text report
/// (unless every digit is asked for): a longer one is shown by its decimal
/// and the sizes of its numerator and denominator ([`brief`]).
pub const LONGEST_EXACT: usize = 60;

/// `r` after a name in a sentence: `"= p/q"` when its exact text is at most
/// [`LONGEST_EXACT`] characters, else its decimal with the number of
/// digits of its numerator and denominator, so that a message about a long
/// run is read, not scrolled through.
///
/// ```
/// use exactwave::number::{brief, parse_exact};
/// assert_eq!(brief(&parse_exact("-7/2").unwrap()), "= -7/2");
/// let long = parse_exact(&format!("{}/3", "1".repeat(70))).unwrap();
/// assert_eq!(brief(&long), "≈ 3.7037e68 [70/1 digits]");
/// ```
pub fn brief(r: &BigRational) -> String {
    let text = super::rational_text(r);
    if text.len() <= LONGEST_EXACT {
        return format!("= {text}");
    }
    let (decimal, is_exact) = significant(r);
    abbreviated(&text, &decimal, is_exact)
}

/// `"≈ decimal [n/d digits]"` (`=` when the decimal is exact) for a value
/// of exact text `text`: the sizes read off the text, no second conversion
/// of a long number.
pub(crate) fn abbreviated(text: &str, decimal: &str, is_exact: bool) -> String {
    let sign = if is_exact { "=" } else { "≈" };
    let text = text.trim_start_matches('-');
    match text.split_once('/') {
        Some((n, d)) => format!("{sign} {decimal} [{}/{} digits]", n.len(), d.len()),
        None => format!("{sign} {decimal} [{} digits]", text.len()),
    }
}

/// Significant digits of the decimals printed beside exact values.
const DIGITS: u32 = 6;

/// `|r|`'s decimal exponent range printed positionally: `1e-4 <= |r| < 1e6`;
/// outside it, scientific notation (`1.2e-5`), so that SI-unit scenes do
/// not print `0.000012`-like runs of zeros or drop every digit.
const POSITIONAL: std::ops::Range<i64> = -4..6;

/// `10^k` as a rational, `k` of either sign.
fn pow10(k: i64) -> BigRational {
    let p = BigInt::from(10).pow(k.unsigned_abs() as u32);
    if k >= 0 {
        BigRational::from_integer(p)
    } else {
        BigRational::new(BigInt::from(1), p)
    }
}

/// `r` to six significant digits, rounded half away from zero, with
/// trailing zeros dropped; computed in integers, so that no value passes
/// through `f64`. The flag says whether the decimal is `r` exactly.
pub fn significant(r: &BigRational) -> (String, bool) {
    if r.is_zero() {
        return ("0".to_string(), true);
    }
    let a = r.abs();
    // The exponent e with 10^e <= a < 10^(e+1), estimated from the bit
    // lengths (off by at most one or two: no decimal conversion of numbers
    // of thousands of bits), then corrected exactly.
    let bits = |n: &BigInt| n.bits() as f64;
    let mut e = ((bits(a.numer()) - bits(a.denom())) * std::f64::consts::LOG10_2).floor() as i64;
    while a < pow10(e) {
        e -= 1;
    }
    while a >= pow10(e + 1) {
        e += 1;
    }
    // `a 10^k` as a numerator over a denominator, not reduced: the
    // quotient and remainder need no gcd, which on numbers of thousands of
    // digits would cost more than all the rest.
    let k = i64::from(DIGITS) - 1 - e;
    let ten_k = BigInt::from(10).pow(k.unsigned_abs() as u32);
    let (num, den) = if k >= 0 {
        (a.numer() * ten_k, a.denom().clone())
    } else {
        (a.numer().clone(), a.denom() * ten_k)
    };
    let (q, rem) = num.div_rem(&den);
    let exact = rem.is_zero();
    let mut m = if rem * 2 >= den { q + 1 } else { q };
    if m >= BigInt::from(10).pow(DIGITS) {
        // Rounding carried into a new digit (999999.5 → 1000000).
        m /= 10;
        e += 1;
    }
    let all = m.to_string();
    let digits = all.trim_end_matches('0');
    let sign = if r.is_negative() { "-" } else { "" };
    let text = if POSITIONAL.contains(&e) {
        if e < 0 {
            let zeros = "0".repeat((-e - 1) as usize);
            format!("{sign}0.{zeros}{digits}")
        } else {
            let int = (e + 1) as usize;
            if digits.len() <= int {
                format!("{sign}{digits:0<int$}")
            } else {
                format!("{sign}{}.{}", &digits[..int], &digits[int..])
            }
        }
    } else {
        let (first, rest) = digits.split_at(1);
        let dot = if rest.is_empty() { "" } else { "." };
        format!("{sign}{first}{dot}{rest}e{e}")
    };
    (text, exact)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::number::parse_exact;

    fn sig(text: &str) -> (String, bool) {
        significant(&parse_exact(text).unwrap())
    }

    /// Expected values by hand: six significant digits, half away from
    /// zero, trailing zeros dropped.
    #[test]
    fn decimals_have_six_significant_digits() {
        assert_eq!(sig("37/20"), ("1.85".into(), true));
        assert_eq!(sig("23/64"), ("0.359375".into(), true));
        assert_eq!(sig("1/3"), ("0.333333".into(), false));
        assert_eq!(sig("2/3"), ("0.666667".into(), false));
        assert_eq!(sig("-1/1000"), ("-0.001".into(), true));
        assert_eq!(sig("0.0001"), ("0.0001".into(), true));
        assert_eq!(sig("2000000/3"), ("666667".into(), false));
        assert_eq!(sig("120"), ("120".into(), true));
        assert_eq!(sig("0"), ("0".into(), true));
    }

    #[test]
    fn small_and_large_decimals_are_scientific() {
        // An SI-unit travel time: 12 µs.
        assert_eq!(sig("0.000012"), ("1.2e-5".into(), true));
        assert_eq!(sig("-1/7000000"), ("-1.42857e-7".into(), false));
        assert_eq!(sig("1234567"), ("1.23457e6".into(), false));
        assert_eq!(sig("2e11"), ("2e11".into(), true));
    }

    #[test]
    fn rounding_that_carries_gains_a_digit() {
        // 999999.5 rounds to 1000000, which has seven digits: 1e6.
        assert_eq!(sig("999999.5"), ("1e6".into(), false));
        // 0.09999996 rounds to 0.1 (exponent -2 becomes -1).
        assert_eq!(sig("0.09999996"), ("0.1".into(), false));
    }

    /// A long value in a sentence: its decimal and sizes, `=` when that
    /// decimal is exact; a short one whole.
    #[test]
    fn a_brief_value_is_whole_up_to_the_longest_exact_text() {
        let whole = format!("1/{}", "9".repeat(LONGEST_EXACT - 2));
        assert_eq!(brief(&parse_exact(&whole).unwrap()), format!("= {whole}"));
        let long = format!("1/{}", "9".repeat(LONGEST_EXACT - 1));
        assert_eq!(brief(&parse_exact(&long).unwrap()), "≈ 1e-59 [1/59 digits]");
        let power = format!("-1{}", "0".repeat(LONGEST_EXACT));
        assert_eq!(brief(&parse_exact(&power).unwrap()), "= -1e60 [61 digits]");
    }
}
