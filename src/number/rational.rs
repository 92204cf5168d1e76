//! `BigRational`: the reference backend. Every operation is exact.

use std::cmp::Ordering;

use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{Signed, Zero};

use super::Number;
use super::gcd;

impl Number for BigRational {
    const NAME: &'static str = "exact";
    const EXACT: bool = true;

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
    // The field operations reduce with the Lehmer gcd of `super::gcd`
    // (Knuth's trick for sums, cross-gcds for products) and build the
    // already reduced result with `new_raw`: the same value `Ratio`'s
    // operators give, without num-bigint's bit-at-a-time gcd.
    fn plus(&self, rhs: &Self) -> Self {
        let (n, d) = gcd::add(self.numer(), self.denom(), rhs.numer(), rhs.denom());
        BigRational::new_raw(n, d)
    }
    fn minus(&self, rhs: &Self) -> Self {
        let (n, d) = gcd::sub(self.numer(), self.denom(), rhs.numer(), rhs.denom());
        BigRational::new_raw(n, d)
    }
    fn times(&self, rhs: &Self) -> Self {
        let (n, d) = gcd::mul(self.numer(), self.denom(), rhs.numer(), rhs.denom());
        BigRational::new_raw(n, d)
    }
    fn divided_by(&self, rhs: &Self) -> Self {
        let (n, d) = gcd::div(self.numer(), self.denom(), rhs.numer(), rhs.denom());
        BigRational::new_raw(n, d)
    }
    fn negated(&self) -> Self {
        -self
    }
    /// By cross-multiplication (denominators are positive): several times
    /// faster than `Ratio`'s own `cmp`, which expands continued fractions
    /// with a big division per step, and the event queue compares a lot.
    fn total_cmp(&self, other: &Self) -> Ordering {
        gcd::cmp(self.numer(), self.denom(), other.numer(), other.denom())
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

    #[test]
    fn exact_text_is_lowest_terms() {
        let r = parse_exact("6/4").unwrap();
        assert_eq!(r.exact_text(), "3/2");
        assert_eq!(parse_exact("-8/4").unwrap().exact_text(), "-2");
        assert_eq!(<BigRational as Number>::zero().exact_text(), "0");
    }

    #[test]
    fn cross_multiplied_order_agrees_with_ratio_order() {
        let values = [
            "-7/3",
            "-2",
            "-1/3",
            "0",
            "1/4",
            "1/3",
            "2/6",
            "5/2",
            "1000000000000000000001/3",
            "333333333333333333334",
        ];
        for a in values {
            for b in values {
                let (x, y) = (parse_exact(a).unwrap(), parse_exact(b).unwrap());
                assert_eq!(Number::total_cmp(&x, &y), x.cmp(&y), "{a} vs {b}");
            }
        }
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
