//! Decimal rendering of exact rationals, rounded half away from zero, done in
//! integers so that huge numerators and denominators never pass through `f64`.

use std::cmp::Ordering;

use num_bigint::{BigInt, Sign};
use num_integer::Integer;
use num_rational::BigRational;
use num_traits::{CheckedMul, Signed, ToPrimitive, Zero, checked_pow};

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

/// `r` to six significant digits, rounded half away from zero, with
/// trailing zeros dropped; computed in integers, so that no value passes
/// through `f64`. The flag says whether the decimal is `r` exactly.
///
/// ```
/// use exactwave::number::{parse_exact, significant};
/// assert_eq!(significant(&parse_exact("2/3").unwrap()), ("0.666667".to_string(), false));
/// assert_eq!(significant(&parse_exact("-0.000012").unwrap()), ("-1.2e-5".to_string(), true));
/// ```
pub fn significant(r: &BigRational) -> (String, bool) {
    if r.is_zero() {
        return ("0".to_string(), true);
    }
    let (n, d) = (r.numer().magnitude(), r.denom().magnitude());
    // The bit lengths' difference: an estimate of the exponent.
    let bits = n.bits() as i64 - d.bits() as i64;
    // Most printed values are word fractions: their digits in 128-bit
    // integers, no big number made (P-003-decimal).
    let words = n.to_u64().zip(d.to_u64());
    let (m, e, exact) = words
        .and_then(|(n, d)| digits_of(&u128::from(n), &u128::from(d), bits))
        .or_else(|| digits_of(n, d, bits))
        .expect("big integers do not overflow");
    (positional_or_scientific(m, e, r.is_negative()), exact)
}

/// `(m, e, exact)`: `n/d` (both positive) is `m 10^(e + 1 - DIGITS)`
/// rounded half away from zero, `10^(DIGITS - 1) <= m < 10^DIGITS`, `10^e
/// <= n/d < 10^(e + 1)`, and `exact` when no rounding happened
/// (P-003-decimal). In integers: the orders against powers of ten are
/// products, and `n 10^k / d` is one division, none of them reduced (no
/// gcd). `None` where a product overflows `I` (never for big integers;
/// for word fractions in 128-bit integers none does either: `n/d` lies
/// between `10^-20` and `10^20`, and the powers of ten it is compared with
/// and scaled by keep every product below `10^7` times `n` or `d`, so the
/// check makes a mistaken bound cost time, not digits).
fn digits_of<I>(n: &I, d: &I, bits: i64) -> Option<(u64, i64, bool)>
where
    I: Integer + Clone + CheckedMul + ToPrimitive + From<u8>,
{
    let ten = |k: i64| checked_pow(I::from(10), usize::try_from(k.unsigned_abs()).ok()?);
    // `n/d` against `10^e`.
    let order = |e: i64| -> Option<Ordering> {
        let p = ten(e)?;
        Some(if e >= 0 {
            n.cmp(&d.checked_mul(&p)?)
        } else {
            n.checked_mul(&p)?.cmp(d)
        })
    };
    // The exponent estimated from the bit lengths (`bits` is those of `n`
    // less those of `d`; off by one or two, no decimal conversion of
    // numbers of thousands of bits), then corrected.
    let mut e = (bits as f64 * std::f64::consts::LOG10_2).floor() as i64;
    while order(e)?.is_lt() {
        e -= 1;
    }
    while order(e + 1)?.is_ge() {
        e += 1;
    }
    let k = i64::from(DIGITS) - 1 - e;
    let ten_k = ten(k)?;
    let (num, den) = if k >= 0 {
        (n.checked_mul(&ten_k)?, d.clone())
    } else {
        (n.clone(), d.checked_mul(&ten_k)?)
    };
    let (q, rem) = num.div_rem(&den);
    let exact = rem.is_zero();
    // `2 rem >= den` without doubling.
    let half_up = den - rem.clone() <= rem;
    let m = if half_up { q + I::one() } else { q };
    Some(carried(m.to_u64()?, e, exact))
}

/// A rounding that carried into a new digit (999999.5 → 1000000) moves
/// the exponent: `m` back to `DIGITS` digits.
fn carried(m: u64, e: i64, exact: bool) -> (u64, i64, bool) {
    if m >= 10u64.pow(DIGITS) {
        (m / 10, e + 1, exact)
    } else {
        (m, e, exact)
    }
}

/// The digits `m` of exponent `e` printed positionally inside
/// [`POSITIONAL`], else in scientific notation, trailing zeros dropped.
fn positional_or_scientific(m: u64, e: i64, negative: bool) -> String {
    let all = m.to_string();
    let digits = all.trim_end_matches('0');
    let sign = if negative { "-" } else { "" };
    if POSITIONAL.contains(&e) {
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
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::number::parse_exact;
    use num_bigint::BigUint;

    fn sig(text: &str) -> (String, bool) {
        significant(&parse_exact(text).unwrap())
    }

    /// The reference: the same digits found with rationals (powers of ten
    /// as reduced fractions, the order of rationals), as the renderer
    /// found them before [`significant`] worked in integers.
    fn significant_by_rationals(r: &BigRational) -> (String, bool) {
        let pow10 = |k: i64| {
            let p = BigInt::from(10).pow(k.unsigned_abs() as u32);
            if k >= 0 {
                BigRational::from_integer(p)
            } else {
                BigRational::new(BigInt::from(1), p)
            }
        };
        if r.is_zero() {
            return ("0".to_string(), true);
        }
        let a = r.abs();
        let mut e = 0i64;
        while a < pow10(e) {
            e -= 1;
        }
        while a >= pow10(e + 1) {
            e += 1;
        }
        let scaled = &a * pow10(i64::from(DIGITS) - 1 - e);
        let (q, rem) = scaled.numer().div_rem(scaled.denom());
        let m = if &rem * 2 >= *scaled.denom() {
            q + 1
        } else {
            q
        };
        let (m, e) = if m >= BigInt::from(10).pow(DIGITS) {
            (m / 10, e + 1)
        } else {
            (m, e)
        };
        let m = m.to_u64().unwrap();
        (
            positional_or_scientific(m, e, r.is_negative()),
            rem.is_zero(),
        )
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(512))]

        /// The integer digits (in words where they fit, else in big
        /// integers) are the rationals' digits: on word fractions of every
        /// size, ties of the rounding (`m + 1/2` over a power of ten, in
        /// words and past them), values just below a power of ten, and
        /// fractions past the words.
        #[test]
        fn digits_in_integers_are_the_digits_of_the_rational(
            n in proptest::prelude::any::<i64>(),
            d in 1..=u64::MAX,
            shift in 0u32..12,
            big in proptest::collection::vec(proptest::prelude::any::<u32>(), 1..8),
            pick in 0usize..7,
        ) {
            let r = match pick {
                0 => BigRational::new(n.into(), d.into()),
                // `(2 m + 1) / (2 10^shift)`: a rounding tie when it has
                // seven significant digits.
                1 => BigRational::new(
                    BigInt::from(2 * (n % 10_000_000) + 1),
                    BigInt::from(2) * BigInt::from(10).pow(shift),
                ),
                // Just below a power of ten: `10^shift - 1/d`.
                2 => BigRational::from_integer(BigInt::from(10).pow(shift))
                    - BigRational::new(1.into(), d.into()),
                // The same ties past the words: `(2 m + 1) 5 10^(19 +
                // shift)` and `(2 m + 1) / (2 10^(20 + shift))`.
                3 => BigRational::from_integer(
                    BigInt::from(2 * (n % 10_000_000) + 1)
                        * 5
                        * BigInt::from(10).pow(19 + shift),
                ),
                4 => BigRational::new(
                    BigInt::from(2 * (n % 10_000_000) + 1),
                    BigInt::from(2) * BigInt::from(10).pow(20 + shift),
                ),
                5 => BigRational::new(
                    BigInt::from(BigUint::new(big.clone())) * n.signum(),
                    BigInt::from(d),
                ),
                _ => BigRational::new(
                    BigInt::from(n),
                    BigInt::from(BigUint::new(big.clone())) + 1u32,
                ),
            };
            proptest::prop_assert_eq!(significant(&r), significant_by_rationals(&r));
        }
    }

    #[test]
    fn digits_at_the_edges_of_the_words_are_the_rationals() {
        let max = u64::MAX;
        for (n, d) in [
            (max, 1),
            (1, max),
            (max, max - 1),
            (max - 1, max),
            (1, 3),
            (9_999_995, 10),
        ] {
            let r = BigRational::new(BigInt::from(n), BigInt::from(d));
            assert_eq!(significant(&r), significant_by_rationals(&r), "{n}/{d}");
            assert_eq!(
                significant(&-r.clone()),
                significant_by_rationals(&-r),
                "-{n}/{d}"
            );
        }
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
