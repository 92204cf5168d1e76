//! `BigRational`: the reference backend. Every operation is exact.

use std::cmp::Ordering;

use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{Signed, Zero};

use super::Number;

/// `"p/q"` in lowest terms, or `"p"` when `q = 1` (what
/// [`Number::exact_text`] writes for an exact backend): word-size parts
/// through [`word_text`], the rest through num-bigint's formatting.
pub(crate) fn rational_text(r: &BigRational) -> String {
    use num_traits::{One, ToPrimitive};
    let (n, d) = (r.numer(), r.denom());
    match (n.to_i64(), d.to_u64()) {
        (Some(n), Some(d)) => word_text(n, d),
        _ if d.is_one() => n.to_string(),
        _ => format!("{n}/{d}"),
    }
}

/// The text of `n / d` (in lowest terms, `d > 0`) held in words, written
/// by `itoa`: a report writes hundreds of them, and the formatting
/// machinery costs several times the digits.
pub(crate) fn word_text(n: i64, d: u64) -> String {
    let mut digits = itoa::Buffer::new();
    let mut text = String::with_capacity(41);
    text.push_str(digits.format(n));
    if d != 1 {
        text.push('/');
        text.push_str(digits.format(d));
    }
    text
}

impl Number for BigRational {
    const NAME: &'static str = "exact";
    const EXACT: bool = true;
    type Sum = super::PairwiseSum<Self>;

    fn zero() -> Self {
        <BigRational as Zero>::zero()
    }
    fn one() -> Self {
        BigRational::from_integer(BigInt::from(1))
    }
    fn from_integer(n: i64) -> Self {
        BigRational::from_integer(BigInt::from(n))
    }
    fn from_rational(r: &BigRational) -> Self {
        r.clone()
    }
    fn to_rational(&self) -> BigRational {
        self.clone()
    }
    fn to_f64(&self) -> f64 {
        num_traits::ToPrimitive::to_f64(self).unwrap_or(f64::NAN)
    }
    // num-rational's own operators and order, on purpose: this backend is
    // the reference the fast one is checked against bit for bit, so it
    // shares no arithmetic with it.
    fn plus(&self, rhs: &Self) -> Self {
        self + rhs
    }
    fn minus(&self, rhs: &Self) -> Self {
        self - rhs
    }
    fn times(&self, rhs: &Self) -> Self {
        self * rhs
    }
    fn divided_by(&self, rhs: &Self) -> Self {
        self / rhs
    }
    fn negated(&self) -> Self {
        -self
    }
    fn total_cmp(&self, other: &Self) -> Ordering {
        self.cmp(other)
    }
    fn sign(&self) -> Ordering {
        if Zero::is_zero(self) {
            Ordering::Equal
        } else if Signed::is_positive(self) {
            Ordering::Greater
        } else {
            Ordering::Less
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::number::parse_exact;

    /// The text is num-rational's own `Display` (`"p"` or `"p/q"`), on
    /// word-size parts, at the word limits and beyond them.
    #[test]
    fn rational_text_is_the_display_of_the_rational() {
        for t in [
            "0",
            "-7",
            "37/20",
            "-5/7",
            "9223372036854775807",
            "-9223372036854775808",
            "9223372036854775808",
            "-1/18446744073709551615",
            "1/18446744073709551616",
            "-123456789012345678901234567890/7",
        ] {
            let r = parse_exact(t).unwrap();
            assert_eq!(rational_text(&r), r.to_string(), "{t}");
        }
    }

    #[test]
    fn exact_text_is_lowest_terms() {
        let r = parse_exact("6/4").unwrap();
        assert_eq!(r.exact_text(), "3/2");
        assert_eq!(parse_exact("-8/4").unwrap().exact_text(), "-2");
        assert_eq!(<BigRational as Number>::zero().exact_text(), "0");
    }

    #[test]
    fn sign_and_order() {
        let a = parse_exact("-1/3").unwrap();
        let b = parse_exact("1/4").unwrap();
        assert_eq!(a.sign(), Ordering::Less);
        assert_eq!(b.sign(), Ordering::Greater);
        assert_eq!(a.total_cmp(&b), Ordering::Less);
        assert_eq!(Number::abs(&a), parse_exact("1/3").unwrap());
    }
}
