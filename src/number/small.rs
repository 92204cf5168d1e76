//! `SmallRational`: the fast exact backend.
//!
//! A rational is held in one of two tiers:
//!
//! - **small**: an `i64` numerator and a positive `i64` denominator in lowest
//!   terms, with `|numerator| <= i64::MAX` (so `i64::MIN` never appears and
//!   negation cannot overflow). Arithmetic is done in `i128`, where every
//!   intermediate product of two such words fits, and reduced with a binary
//!   gcd on machine words: addition with Knuth's gcd trick (TAOCP 4.5.1),
//!   multiplication with cross-gcds, comparison by cross-multiplication. No
//!   allocation.
//! - **big**: a boxed [`dashu_ratio::RBig`], used only when a value does
//!   not fit the small tier. Every result of the big tier that fits again is
//!   demoted. dashu's rationals were measured inside the solver against
//!   num-rational's operators and a hand-written Lehmer gcd (README,
//!   "Speed", big numbers): the fastest of the three, and maintained, with
//!   a licence the crate can take (MIT or Apache-2.0).
//!
//! The representation is canonical — a value is small exactly when it fits —
//! so derived equality is value equality, and every result is the same
//! reduced fraction `BigRational` gives: the two backends — two independent
//! arithmetics, machine words with dashu here, num-rational's own
//! operators there — agree bit for bit (the tests below check it on random
//! operation sequences, overflow boundaries included, and the property
//! suite on whole solutions).

use std::cmp::Ordering;

use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::ToPrimitive;

use dashu_base::Sign as DashuSign;
use dashu_int::{IBig, UBig};
use dashu_ratio::RBig;
use num_bigint::Sign;
use num_integer::gcd as gcd_u64;

use super::Number;

/// A big-tier operation.
type BigOp = fn(&RBig, &RBig) -> RBig;

/// An exact rational with an allocation-free `i64/i64` tier and a
/// big tier (dashu's `RBig`) for values that outgrow it.
///
/// ```
/// use exactwave::number::{Number, SmallRational, BigRational, parse_exact};
/// let a = SmallRational::from_rational(&parse_exact("1/3").unwrap());
/// let b = SmallRational::from_integer(i64::MAX);
/// let big = a.times(&b).times(&b); // does not fit: promoted
/// assert!(!big.is_small());
/// let back = big.divided_by(&b).divided_by(&b); // fits again: demoted
/// assert!(back.is_small());
/// assert_eq!(back.exact_text(), "1/3");
/// ```
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum SmallRational {
    /// `n / d` in lowest terms, `d > 0`, `n != i64::MIN`.
    Small {
        /// The numerator.
        n: i64,
        /// The denominator, `> 0`.
        d: i64,
    },
    /// A value that does not fit the small tier (never one that does).
    Big(Box<RBig>),
}

/// `gcd(t, g)` for a wide `t` and a word `g > 0`.
#[inline]
fn gcd_wide(t: i128, g: u64) -> u64 {
    // Most wide values fit a word: a word remainder, not a 128-bit one.
    let t = t.unsigned_abs();
    let r = match u64::try_from(t) {
        Ok(t) => t % g,
        Err(_) => (t % u128::from(g)) as u64,
    };
    gcd_u64(r, g)
}

/// `t / g` for a wide `t` divisible by a word `g > 0`, by a word division
/// when `t` fits one.
#[inline]
fn div_wide(t: i128, g: i64) -> i128 {
    match i64::try_from(t) {
        Ok(t) => i128::from(t / g),
        Err(_) => t / i128::from(g),
    }
}

impl SmallRational {
    /// Whether the value is held in the small (machine-word) tier.
    pub fn is_small(&self) -> bool {
        matches!(self, SmallRational::Small { .. })
    }

    /// `n / d` for a wide numerator over a word denominator `d > 0`, not
    /// reduced: reduced by a word gcd (a long sum's word part at its
    /// total), promoting when it does not fit.
    pub(super) fn from_wide(n: i128, d: u64) -> Self {
        let g = gcd_wide(n, d);
        let n = match i64::try_from(g) {
            Ok(g) => div_wide(n, g),
            Err(_) => n / i128::from(g),
        };
        Self::from_reduced_wide(n, i128::from(d / g))
    }

    /// From an already reduced fraction with `d > 0`, promoting when it does
    /// not fit.
    #[inline(always)]
    fn from_reduced_wide(n: i128, d: i128) -> Self {
        debug_assert!(d > 0);
        // The word case inline in every operation, the promotion out of
        // line: it allocates, and is rare.
        match (i64::try_from(n), i64::try_from(d)) {
            (Ok(n), Ok(d)) if n != i64::MIN => SmallRational::Small { n, d },
            _ => Self::promoted(n, d),
        }
    }

    /// A reduced wide fraction that does not fit the words.
    #[cold]
    #[inline(never)]
    fn promoted(n: i128, d: i128) -> Self {
        SmallRational::Big(Box::new(RBig::from_parts(
            IBig::from(n),
            UBig::from(d as u128),
        )))
    }

    /// From a reduced big rational, demoting when it fits.
    pub(super) fn from_rbig(r: RBig) -> Self {
        if let (Ok(n), Ok(d)) = (i64::try_from(r.numerator()), i64::try_from(r.denominator()))
            && n != i64::MIN
        {
            return SmallRational::Small { n, d };
        }
        SmallRational::Big(Box::new(r))
    }

    /// Either tier as a big rational (a small value is widened).
    fn to_rbig(&self) -> std::borrow::Cow<'_, RBig> {
        match self {
            SmallRational::Small { n, d } => {
                std::borrow::Cow::Owned(RBig::from_parts(IBig::from(*n), UBig::from(*d as u64)))
            }
            SmallRational::Big(r) => std::borrow::Cow::Borrowed(r),
        }
    }

    /// The operation on the big tier, for any operand that is big.
    #[inline(never)]
    fn big_op(&self, rhs: &Self, op: BigOp) -> Self {
        Self::from_rbig(op(&self.to_rbig(), &rhs.to_rbig()))
    }

    /// The order when either operand is big.
    #[inline(never)]
    fn big_cmp(&self, other: &Self) -> Ordering {
        // Ties are common (a front reaches the far end exactly `tau` after
        // it left; simultaneous events): equal reduced fractions have equal
        // parts, found without the cross-multiplication.
        if self == other {
            return Ordering::Equal;
        }
        match (self, other) {
            // One denominator (a time and its shift by a word multiple of
            // it): the numerators' order, no products.
            (SmallRational::Big(x), SmallRational::Big(y))
                if x.denominator() == y.denominator() =>
            {
                x.numerator().cmp(y.numerator())
            }
            (SmallRational::Big(x), SmallRational::Big(y)) => x.as_ref().cmp(y.as_ref()),
            // A word operand: `a d` against `c b`, with no big rational made
            // of the words (which would take their gcd again).
            _ => {
                let ((a, b), (c, d)) = (self.parts(), other.parts());
                (a.as_ref() * d.as_ref()).cmp(&(c.as_ref() * b.as_ref()))
            }
        }
    }

    /// [`Number::cmp_difference_fast`] with a big operand: in products of
    /// the parts.
    #[inline(never)]
    fn big_cmp_difference(&self, a: &Self, b: &Self) -> Ordering {
        let ((p, q), (r, s), (u, v)) = (self.parts(), a.parts(), b.parts());
        // Two of the three over one denominator (a time against another
        // shifted by a travel time, where the shift keeps the time's
        // denominator): one product fewer and no long-by-long product.
        // Every denominator is positive, so multiplying through keeps the
        // order.
        if q == s {
            // `p/q` against `(r − u q/v)/q`: `(p − r) v` against `−u q`.
            let left = (p.as_ref() - r.as_ref()) * v.as_ref();
            return left.cmp(&-(u.as_ref() * q.as_ref()));
        }
        if q == v {
            // `(p + u)/q` against `r/s`.
            return ((p.as_ref() + u.as_ref()) * s.as_ref()).cmp(&(r.as_ref() * q.as_ref()));
        }
        if s == v {
            // `p/q` against `(r − u)/s`.
            return (p.as_ref() * s.as_ref()).cmp(&((r.as_ref() - u.as_ref()) * q.as_ref()));
        }
        let left = p.as_ref() * s.as_ref() * v.as_ref();
        let right = (r.as_ref() * v.as_ref() - u.as_ref() * s.as_ref()) * q.as_ref();
        left.cmp(&right)
    }

    /// The numerator and denominator, borrowed from the big tier or widened
    /// from the words (reduced already: no gcd).
    fn parts(&self) -> (std::borrow::Cow<'_, IBig>, std::borrow::Cow<'_, UBig>) {
        use std::borrow::Cow;
        match self {
            SmallRational::Small { n, d } => (
                Cow::Owned(IBig::from(*n)),
                Cow::Owned(UBig::from(*d as u64)),
            ),
            SmallRational::Big(r) => (Cow::Borrowed(r.numerator()), Cow::Borrowed(r.denominator())),
        }
    }

    #[inline]
    fn add_small(a: i64, b: i64, c: i64, d: i64) -> Self {
        // a/b + c/d, both reduced, b, d > 0 (Knuth 4.5.1).
        if b == d {
            let t = i128::from(a) + i128::from(c);
            let g = gcd_wide(t, b as u64);
            if g == 1 {
                return Self::from_reduced_wide(t, i128::from(b));
            }
            return Self::from_reduced_wide(div_wide(t, g as i64), i128::from(b / g as i64));
        }
        // An integer term shares no factor with the other denominator.
        let g = if b == 1 || d == 1 {
            1
        } else {
            gcd_u64(b as u64, d as u64) as i64
        };
        if g == 1 {
            let n = i128::from(a) * i128::from(d) + i128::from(c) * i128::from(b);
            return Self::from_reduced_wide(n, i128::from(b) * i128::from(d));
        }
        let (bg, dg) = (b / g, d / g);
        let t = i128::from(a) * i128::from(dg) + i128::from(c) * i128::from(bg);
        let g2 = gcd_wide(t, g as u64) as i64;
        if g2 == 1 {
            return Self::from_reduced_wide(t, i128::from(bg) * i128::from(d));
        }
        Self::from_reduced_wide(div_wide(t, g2), i128::from(bg) * i128::from(d / g2))
    }

    #[inline]
    fn mul_small(a: i64, b: i64, c: i64, d: i64) -> Self {
        // (a/b)(c/d), both reduced, b, d > 0: cancel across first.
        if a == 0 || c == 0 {
            return SmallRational::Small { n: 0, d: 1 };
        }
        // A unit numerator or denominator (integers, a wave speed of one)
        // cancels nothing: no gcd and no division for it.
        let cross = |x: i64, y: i64| {
            if x.unsigned_abs() == 1 || y == 1 {
                1
            } else {
                gcd_u64(x.unsigned_abs(), y as u64) as i64
            }
        };
        let (g1, g2) = (cross(a, d), cross(c, b));
        let cancel = |x: i64, g: i64| if g == 1 { x } else { x / g };
        let n = i128::from(cancel(a, g1)) * i128::from(cancel(c, g2));
        let den = i128::from(cancel(b, g2)) * i128::from(cancel(d, g1));
        Self::from_reduced_wide(n, den)
    }
}

impl Number for SmallRational {
    const NAME: &'static str = "fast";
    const EXACT: bool = true;
    type Sum = super::CommonDenominatorSum;

    fn zero() -> Self {
        SmallRational::Small { n: 0, d: 1 }
    }
    fn one() -> Self {
        SmallRational::Small { n: 1, d: 1 }
    }
    fn from_integer(n: i64) -> Self {
        if n == i64::MIN {
            SmallRational::Big(Box::new(RBig::from(n)))
        } else {
            SmallRational::Small { n, d: 1 }
        }
    }
    fn from_rational(r: &BigRational) -> Self {
        if let (Some(n), Some(d)) = (r.numer().to_i64(), r.denom().to_i64())
            && n != i64::MIN
        {
            return SmallRational::Small { n, d };
        }
        // Already in lowest terms: the parts carry over as they are.
        let (sign, magnitude) = r.numer().to_bytes_le();
        let sign = if sign == Sign::Minus {
            DashuSign::Negative
        } else {
            DashuSign::Positive
        };
        let numerator = IBig::from_parts(sign, UBig::from_le_bytes(&magnitude));
        let denominator = UBig::from_le_bytes(&r.denom().to_bytes_le().1);
        Self::from_rbig(RBig::from_parts(numerator, denominator))
    }
    /// Word values are written straight from their parts.
    fn exact_text(&self) -> String {
        match self {
            SmallRational::Small { n, d } => super::rational::word_text(*n, *d as u64),
            SmallRational::Big(_) => super::rational_text(&self.to_rational()),
        }
    }
    fn to_rational(&self) -> BigRational {
        match self {
            SmallRational::Small { n, d } => {
                BigRational::new_raw(BigInt::from(*n), BigInt::from(*d))
            }
            SmallRational::Big(r) => {
                let (sign, magnitude) = r.numerator().clone().into_parts();
                let sign = if sign == DashuSign::Negative {
                    Sign::Minus
                } else {
                    Sign::Plus
                };
                let numerator = BigInt::from_bytes_le(sign, &magnitude.to_le_bytes());
                let denominator = BigInt::from_bytes_le(Sign::Plus, &r.denominator().to_le_bytes());
                BigRational::new_raw(numerator, denominator)
            }
        }
    }
    fn to_f64(&self) -> f64 {
        match self {
            // Both exact in f64, so one IEEE division rounds correctly, as
            // BigRational's conversion does.
            SmallRational::Small { n, d } if n.unsigned_abs() < 1 << 53 && *d < 1 << 53 => {
                *n as f64 / *d as f64
            }
            // dashu's fast conversion: a few units in the last place off
            // at most (it truncates before dividing; the trait allows a
            // few), at a fraction of the cost of the correctly rounded one
            // on long values.
            SmallRational::Big(r) => r.to_f64_fast(),
            other => other.to_rbig().to_f64().value(),
        }
    }

    #[inline]
    fn plus(&self, rhs: &Self) -> Self {
        match (self, rhs) {
            (&SmallRational::Small { n: a, d: b }, &SmallRational::Small { n: c, d }) => {
                Self::add_small(a, b, c, d)
            }
            // A long value and an integer: no gcd, the denominator stays.
            (SmallRational::Big(r), &SmallRational::Small { n, d: 1 })
            | (&SmallRational::Small { n, d: 1 }, SmallRational::Big(r)) => {
                Self::from_rbig(r.as_ref() + IBig::from(n))
            }
            _ => self.big_op(rhs, |a, b| a + b),
        }
    }
    #[inline]
    fn minus(&self, rhs: &Self) -> Self {
        match (self, rhs) {
            (&SmallRational::Small { n: a, d: b }, &SmallRational::Small { n: c, d }) => {
                Self::add_small(a, b, -c, d)
            }
            (SmallRational::Big(r), &SmallRational::Small { n, d: 1 }) => {
                Self::from_rbig(r.as_ref() - IBig::from(n))
            }
            (&SmallRational::Small { n, d: 1 }, SmallRational::Big(r)) => {
                Self::from_rbig(IBig::from(n) - r.as_ref())
            }
            _ => self.big_op(rhs, |a, b| a - b),
        }
    }
    #[inline]
    fn times(&self, rhs: &Self) -> Self {
        match (self, rhs) {
            (&SmallRational::Small { n: a, d: b }, &SmallRational::Small { n: c, d }) => {
                Self::mul_small(a, b, c, d)
            }
            _ => self.big_op(rhs, |a, b| a * b),
        }
    }
    fn squared(&self) -> Self {
        match self {
            // `|n|, d < 2^63`: both squares fit `i128`, and `gcd(n², d²) = 1`.
            &SmallRational::Small { n, d } => Self::from_reduced_wide(
                i128::from(n) * i128::from(n),
                i128::from(d) * i128::from(d),
            ),
            SmallRational::Big(r) => Self::from_rbig(r.sqr()),
        }
    }
    #[inline]
    fn divided_by(&self, rhs: &Self) -> Self {
        match (self, rhs) {
            (&SmallRational::Small { n: a, d: b }, &SmallRational::Small { n: c, d }) => {
                assert!(c != 0, "division by zero");
                // a/b * (sign(c) d)/|c|; |c| <= i64::MAX as i64::MIN never occurs.
                let (rn, rd) = if c < 0 { (-d, -c) } else { (d, c) };
                Self::mul_small(a, b, rn, rd)
            }
            _ => self.big_op(rhs, |a, b| a / b),
        }
    }
    #[inline]
    fn halved(&self) -> Self {
        match *self {
            // `n / d` reduced: an even `n` leaves an odd `d`, an odd `n`
            // is prime to `2 d`.
            SmallRational::Small { n, d } if n % 2 == 0 => SmallRational::Small { n: n / 2, d },
            SmallRational::Small { n, d } if d <= i64::MAX / 2 => {
                SmallRational::Small { n, d: 2 * d }
            }
            _ => self.divided_by(&Self::from_integer(2)),
        }
    }
    #[inline]
    fn negated(&self) -> Self {
        match self {
            SmallRational::Small { n, d } => SmallRational::Small { n: -n, d: *d },
            SmallRational::Big(r) => Self::from_rbig(-&**r),
        }
    }

    #[inline]
    fn total_cmp(&self, other: &Self) -> Ordering {
        match (self, other) {
            (&SmallRational::Small { n: a, d: b }, &SmallRational::Small { n: c, d }) => {
                if b == d {
                    a.cmp(&c)
                } else {
                    (i128::from(a) * i128::from(d)).cmp(&(i128::from(c) * i128::from(b)))
                }
            }
            _ => self.big_cmp(other),
        }
    }
    #[inline]
    fn word_parts(&self) -> Option<(i64, i64)> {
        match *self {
            SmallRational::Small { n, d } => Some((n, d)),
            SmallRational::Big(_) => None,
        }
    }
    fn cmp_difference_fast(&self, a: &Self, b: &Self) -> Option<Ordering> {
        // `p/q` against `r/s - u/v`: `p s v` against `(r v - u s) q`, all
        // denominators positive, in checked 128-bit products; with a big
        // operand, in products of the parts (five products, where the
        // reduced difference costs a gcd of the long parts).
        let (
            &SmallRational::Small { n: p, d: q },
            &SmallRational::Small { n: r, d: s },
            &SmallRational::Small { n: u, d: v },
        ) = (self, a, b)
        else {
            return Some(self.big_cmp_difference(a, b));
        };
        let (p, q, r, s, u, v) = (
            i128::from(p),
            i128::from(q),
            i128::from(r),
            i128::from(s),
            i128::from(u),
            i128::from(v),
        );
        // Parts below 2^42 (the common case: short times): every product of
        // three is below 2^126, so none needs a check.
        let widest = [p, q, r, s, u, v]
            .iter()
            .fold(0, |m, x| m | x.unsigned_abs());
        if widest < 1 << 42 {
            return Some((p * s * v).cmp(&((r * v - u * s) * q)));
        }
        let left = p.checked_mul(s)?.checked_mul(v)?;
        let right = (r * v).checked_sub(u * s)?.checked_mul(q)?;
        Some(left.cmp(&right))
    }
    #[inline]
    fn sign(&self) -> Ordering {
        match self {
            SmallRational::Small { n, .. } => n.cmp(&0),
            SmallRational::Big(r) => r.numerator().signum().cmp(&IBig::ZERO),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use num_traits::{Signed, Zero};
    use proptest::prelude::*;

    use crate::number::q;
    fn s(x: &str) -> SmallRational {
        SmallRational::from_rational(&q(x))
    }

    /// `from_wide` reduces a wide numerator over a word denominator: to a
    /// word value where it fits (also with a common factor above `i64`,
    /// and for zero), to the big tier where the reduced numerator does not.
    #[test]
    fn a_wide_fraction_over_a_word_is_reduced() {
        let big_d = u64::MAX - 58; // a prime above `i64::MAX`
        let cases: [(i128, u64, &str); 5] = [
            (0, 12, "0"),
            (-36, 24, "-3/2"),
            (3 * i128::from(big_d), big_d, "3"),
            (i128::from(i64::MAX) * 4, 8, "9223372036854775807/2"),
            (i128::from(i64::MAX) * 6, 3, "18446744073709551614"),
        ];
        for (n, d, want) in cases {
            let got = SmallRational::from_wide(n, d);
            assert_eq!(got.to_rational(), q(want), "{n} / {d}");
            assert_eq!(got.is_small(), q(want).numer().bits() < 64, "{n} / {d}");
        }
    }

    /// The approximation the trait promises: the reference's correctly
    /// rounded `f64` when both parts are exact in `f64` (one IEEE
    /// division), and within a few units in the last place of it otherwise:
    /// dashu's fast conversion truncates the numerator to 106 bits and the
    /// denominator to 53 before one division, a relative error below
    /// `2^-52 + 2^-53` before the final rounding, so below `2^-50` in all
    /// (every reader allows `1e-12` relative).
    fn approximates(x: &SmallRational, r: &BigRational) -> bool {
        let (a, b) = (x.to_f64(), Number::to_f64(r));
        match x {
            SmallRational::Small { n, d } if n.unsigned_abs() < 1 << 53 && *d < 1 << 53 => {
                a.to_bits() == b.to_bits()
            }
            // Below 1e-300 (subnormal results among them, whose last
            // place is far above 2^-50 relative) `to_f64` promises only a
            // value below 1e-290 (`Number::to_f64`).
            _ if b.abs() < 1e-300 => a.abs() < 1e-290,
            _ => a == b || (a - b).abs() <= b.abs() * 2f64.powi(-50),
        }
    }

    /// The canonical-tier invariant: small exactly when the value fits.
    fn canonical(x: &SmallRational) -> bool {
        let r = x.to_rational();
        let fits =
            r.numer().to_i64().is_some_and(|n| n != i64::MIN) && r.denom().to_i64().is_some();
        match x {
            SmallRational::Small { n, d } => {
                fits && *d > 0 && gcd_u64(n.unsigned_abs(), *d as u64) == 1
            }
            SmallRational::Big(_) => !fits,
        }
    }

    #[test]
    fn wide_gcd() {
        assert_eq!(gcd_wide(-(1i128 << 100), 1 << 10), 1 << 10);
        assert_eq!(gcd_wide(3 * (1i128 << 90), 6), 6);
        assert_eq!(gcd_wide(7, 1), 1);
    }

    #[test]
    fn small_arithmetic_is_reduced() {
        assert_eq!(s("1/6").plus(&s("1/3")), s("1/2"));
        assert_eq!(s("1/6").minus(&s("1/6")), SmallRational::zero());
        assert_eq!(s("3/4").plus(&s("1/4")), SmallRational::one());
        assert_eq!(s("-2/3").times(&s("9/4")), s("-3/2"));
        assert_eq!(s("2/3").divided_by(&s("-4/9")), s("-3/2"));
        assert_eq!(s("0").times(&s("5/7")), SmallRational::zero());
        assert_eq!(s("5/7").negated().exact_text(), "-5/7");
        assert_eq!(s("37/20").exact_text(), "37/20");
    }

    #[test]
    fn order_and_sign() {
        assert_eq!(s("1/3").total_cmp(&s("1/4")), Ordering::Greater);
        assert_eq!(s("-1/3").total_cmp(&s("1/4")), Ordering::Less);
        assert_eq!(s("2/4").total_cmp(&s("1/2")), Ordering::Equal);
        assert_eq!(s("-1/3").sign(), Ordering::Less);
        assert_eq!(SmallRational::zero().sign(), Ordering::Equal);
        let huge = SmallRational::from_integer(i64::MAX).plus(&SmallRational::one());
        assert!(!huge.is_small());
        assert_eq!(
            huge.total_cmp(&SmallRational::from_integer(i64::MAX)),
            Ordering::Greater
        );
        assert_eq!(
            SmallRational::from_integer(i64::MAX).total_cmp(&huge),
            Ordering::Less
        );
    }

    #[test]
    fn promotes_at_the_word_boundary_and_demotes_back() {
        let max = SmallRational::from_integer(i64::MAX);
        assert!(max.is_small());
        let over = max.plus(&SmallRational::one());
        assert!(!over.is_small());
        assert_eq!(over.exact_text(), "9223372036854775808");
        let back = over.minus(&SmallRational::one());
        assert!(back.is_small());
        assert_eq!(back, max);
        // i64::MIN is not in the small tier (negation must not overflow).
        let min = SmallRational::from_integer(i64::MIN);
        assert!(!min.is_small());
        assert_eq!(min.negated(), over);
        assert_eq!(max.negated().minus(&SmallRational::one()), min);
        // Denominator overflow.
        let tiny = SmallRational::one()
            .divided_by(&max)
            .divided_by(&SmallRational::from_integer(2));
        assert!(!tiny.is_small());
        assert!(tiny.times(&SmallRational::from_integer(2)).is_small());
    }

    #[test]
    fn to_f64_matches_the_reference() {
        for x in [
            "1/3",
            "-2/7",
            "9223372036854775807/3",
            "1/9223372036854775807",
            "0",
        ] {
            assert_eq!(s(x).to_f64(), Number::to_f64(&q(x)));
        }
    }

    /// Values near the edges of the small tier, and ordinary ones.
    fn edge_values() -> Vec<BigRational> {
        let m = BigInt::from(i64::MAX);
        let int = |v: BigInt| BigRational::from_integer(v);
        vec![
            q("0"),
            q("1"),
            q("-1"),
            q("1/2"),
            q("-3/4"),
            q("9/4"),
            q("2/3"),
            int(m.clone()),
            int(-m.clone()),
            int(m.clone() - 1),
            int(m.clone() + 1),
            int(BigInt::from(i64::MIN)),
            BigRational::new(BigInt::from(1), m.clone()),
            BigRational::new(BigInt::from(-1), m.clone() - 1),
            BigRational::new(m.clone() - 2, m.clone()),
            BigRational::new(BigInt::from(1i64 << 62), BigInt::from(3)),
            BigRational::new(BigInt::from(3), BigInt::from(1i64 << 62)),
            BigRational::new(
                BigInt::from(4_294_967_311u64),
                BigInt::from(4_294_967_291u64),
            ),
            BigRational::new(BigInt::from(3).pow(39), BigInt::from(2).pow(62)),
        ]
    }

    #[derive(Debug, Clone, Copy)]
    enum Op {
        Plus,
        Minus,
        Times,
        Divide,
        Negate,
    }

    fn op_strategy() -> impl Strategy<Value = Op> {
        prop_oneof![
            Just(Op::Plus),
            Just(Op::Minus),
            Just(Op::Times),
            Just(Op::Divide),
            Just(Op::Negate)
        ]
    }

    fn value_strategy() -> impl Strategy<Value = BigRational> {
        let edges = edge_values();
        prop_oneof![
            (0..edges.len()).prop_map(move |i| edges[i].clone()),
            (-1000i64..1000, 1i64..1000).prop_map(|(n, d)| BigRational::new(n.into(), d.into())),
            (any::<i64>(), 1i64..=i64::MAX).prop_map(|(n, d)| BigRational::new(n.into(), d.into())),
            // Around 2^42, where the cross-multiplications stop being sure
            // to fit without checks.
            (-(1i64 << 43)..1 << 43, 1i64..1 << 43)
                .prop_map(|(n, d)| BigRational::new(n.into(), d.into())),
            big_value_strategy(),
        ]
    }

    /// An integer of up to `limbs` random 64-bit limbs, of either sign.
    fn big_int(limbs: usize) -> impl Strategy<Value = BigInt> {
        (
            proptest::collection::vec(any::<u32>(), 0..2 * limbs),
            any::<bool>(),
        )
            .prop_map(|(digits, negative)| {
                let m = BigInt::from(num_bigint::BigUint::new(digits));
                if negative { -m } else { m }
            })
    }

    /// Big values of up to ~700 bits whose numerators and denominators
    /// share large factors with each other's and with other values' (a
    /// common base to powers of small primes, as the scenes' denominators
    /// do), so that every gcd path of the big tier is exercised.
    fn big_value_strategy() -> impl Strategy<Value = BigRational> {
        let primes = [2u32, 3, 5, 7, 11, 13, 97, 65_537];
        let smooth =
            proptest::collection::vec((0..primes.len(), 0u32..60), 0..6).prop_map(move |factors| {
                factors.iter().fold(BigInt::from(1), |acc, &(i, e)| {
                    acc * BigInt::from(primes[i]).pow(e)
                })
            });
        (big_int(6), big_int(6), smooth.clone(), smooth).prop_filter_map(
            "zero denominator",
            |(n, d, f, g)| {
                let d = d.abs() * &g + 1u32;
                let n = n * f * &g;
                Some(BigRational::new(n, d * g))
            },
        )
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(512))]

        /// Random sequences on a small register file agree with BigRational
        /// after every step, and every result is in its canonical tier.
        #[test]
        fn random_sequences_agree_with_bigrational(
            init in proptest::collection::vec(value_strategy(), 4),
            steps in proptest::collection::vec((op_strategy(), 0usize..4, 0usize..4, 0usize..4, value_strategy()), 1..40),
        ) {
            let mut reference: Vec<BigRational> = init.clone();
            let mut fast: Vec<SmallRational> = init.iter().map(SmallRational::from_rational).collect();
            for (op, dst, a, b, fresh) in steps {
                // Keep numbers from growing without bound: reload a register.
                if reference[a].numer().bits() + reference[a].denom().bits() > 1024 {
                    reference[a] = fresh.clone();
                    fast[a] = SmallRational::from_rational(&fresh);
                }
                let (ra, rb) = (&reference[a], &reference[b]);
                let (fa, fb) = (&fast[a], &fast[b]);
                let (r, f) = match op {
                    Op::Plus => (ra.plus(rb), fa.plus(fb)),
                    Op::Minus => (ra.minus(rb), fa.minus(fb)),
                    Op::Times => (ra.times(rb), fa.times(fb)),
                    Op::Divide if Zero::is_zero(rb) => continue,
                    Op::Divide => (ra.divided_by(rb), fa.divided_by(fb)),
                    Op::Negate => (ra.negated(), fa.negated()),
                };
                prop_assert_eq!(f.to_rational(), r.clone());
                prop_assert_eq!(f.exact_text(), r.exact_text());
                prop_assert!(canonical(&f), "not canonical: {:?}", f);
                prop_assert_eq!(f.total_cmp(&fast[b]), r.total_cmp(&reference[b]));
                prop_assert_eq!(f.sign(), r.sign());
                prop_assert_eq!(f == fast[b], r == reference[b]);
                prop_assert!(approximates(&f, &r), "{} ≈ {}", f.to_f64(), Number::to_f64(&r));
                reference[dst] = r;
                fast[dst] = f;
            }
        }

        /// Single operations on edge values.
        #[test]
        fn single_operations_agree(x in value_strategy(), y in value_strategy()) {
            let (fx, fy) = (SmallRational::from_rational(&x), SmallRational::from_rational(&y));
            prop_assert!(canonical(&fx) && canonical(&fy));
            prop_assert_eq!(fx.plus(&fy).to_rational(), &x + &y);
            prop_assert_eq!(fx.minus(&fy).to_rational(), &x - &y);
            prop_assert_eq!(fx.times(&fy).to_rational(), &x * &y);
            if !Zero::is_zero(&y) {
                prop_assert_eq!(fx.divided_by(&fy).to_rational(), &x / &y);
                prop_assert!(canonical(&fx.divided_by(&fy)));
            }
            prop_assert!(canonical(&fx.plus(&fy)) && canonical(&fx.minus(&fy)) && canonical(&fx.times(&fy)));
            // Halving: an even numerator halved, an odd one over twice the
            // denominator, promoted where that overflows the words.
            prop_assert_eq!(fx.halved().to_rational(), &x / BigRational::from_integer(2.into()));
            prop_assert!(canonical(&fx.halved()), "not canonical: {:?}", fx.halved());
            prop_assert_eq!(fx.total_cmp(&fy), x.cmp(&y));
        }

        /// The cross-multiplication orders a value against a difference as
        /// the difference itself does, wherever it answers; on word values
        /// that cannot overflow it (parts under 2^40; under 2^42 it needs no
        /// overflow checks) and with a big operand
        /// (products of the parts) it always answers. Edge values, and a
        /// value equal to the difference.
        #[test]
        fn a_difference_compared_in_words_is_the_exact_order(
            x in value_strategy(), y in value_strategy(), z in value_strategy(),
        ) {
            let (fx, fy, fz) = (
                SmallRational::from_rational(&x),
                SmallRational::from_rational(&y),
                SmallRational::from_rational(&z),
            );
            let exact = &y - &z;
            let equal = SmallRational::from_rational(&exact);
            for (value, of) in [(&fx, &x), (&equal, &exact)] {
                if let Some(order) = value.cmp_difference_fast(&fy, &fz) {
                    prop_assert_eq!(order, of.cmp(&exact));
                }
            }
            let short = |r: &BigRational| r.numer().bits() < 40 && r.denom().bits() < 40;
            if short(&x) && short(&y) && short(&z) {
                prop_assert_eq!(fx.cmp_difference_fast(&fy, &fz), Some(x.cmp(&exact)));
            }
            // With a big operand it always answers (in products of parts).
            if !(fx.is_small() && fy.is_small() && fz.is_small()) {
                prop_assert_eq!(fx.cmp_difference_fast(&fy, &fz), Some(x.cmp(&exact)));
            }
            prop_assert_eq!(Number::cmp_difference_fast(&x, &y, &z), None);
        }

        /// The shortcuts of a shared denominator (`p/q` against `r/s −
        /// u/v` with `q = s`, `q = v` or `s = v`, and two big values of one
        /// denominator) give the exact order: each pair of the three made
        /// to share a big value's denominator, with the third a word or
        /// big value, and the value equal to the difference among them.
        #[test]
        fn a_difference_over_a_shared_denominator_is_the_exact_order(
            x in big_value_strategy(), y in big_value_strategy(), k in value_strategy(),
            n in big_int(4), m in big_int(4),
        ) {
            // `n d + 1` and `m d − 1` are prime to `d`: both stay over `d`.
            let d = x.denom().clone();
            let (a, b) = (
                BigRational::new(&n * &d + 1, d.clone()),
                BigRational::new(&m * &d - 1, d.clone()),
            );
            for (p, r, u) in [
                (&a, &b, &k), // q = s
                (&a, &y, &b), // q = v
                (&y, &a, &b), // s = v
                (&a, &b, &y),
                (&x, &a, &b),
            ] {
                let exact = r - u;
                let (fp, fr, fu) = (
                    SmallRational::from_rational(p),
                    SmallRational::from_rational(r),
                    SmallRational::from_rational(u),
                );
                let equal = SmallRational::from_rational(&exact);
                for (value, of) in [(&fp, p), (&equal, &exact)] {
                    if let Some(order) = value.cmp_difference_fast(&fr, &fu) {
                        prop_assert_eq!(order, of.cmp(&exact));
                    }
                }
                prop_assert_eq!(fp.total_cmp(&fr), p.cmp(r));
                prop_assert_eq!(fr.total_cmp(&fu), r.cmp(u));
            }
        }
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(64))]

        /// Single operations on big operands (hundreds of bits), and on
        /// big and small ones mixed, against `Ratio`'s own operators.
        #[test]
        fn big_operations_agree(x in big_value_strategy(), y in big_value_strategy(), k in value_strategy()) {
            for (x, y) in [(&x, &y), (&x, &k), (&k, &y), (&x, &x), (&x, &-&x)] {
                let (fx, fy) = (SmallRational::from_rational(x), SmallRational::from_rational(y));
                for (f, r) in [
                    (fx.plus(&fy), x + y),
                    (fx.minus(&fy), x - y),
                    (fx.times(&fy), x * y),
                ] {
                    prop_assert_eq!(f.to_rational(), r.clone());
                    prop_assert!(canonical(&f), "not canonical: {:?}", f);
                }
                if !Zero::is_zero(y) {
                    let f = fx.divided_by(&fy);
                    prop_assert_eq!(f.to_rational(), x / y);
                    prop_assert!(canonical(&f));
                }
                prop_assert_eq!(fx.total_cmp(&fy), x.cmp(y));
                // A square skips the cross-reduction: still the canonical product.
                prop_assert_eq!(fx.squared().to_rational(), x * x);
                prop_assert!(canonical(&fx.squared()));
                prop_assert_eq!(Number::total_cmp(x, y), x.cmp(y));
                prop_assert!(approximates(&fx, x), "{} ≈ {}", fx.to_f64(), Number::to_f64(x));
            }
        }
    }
}
