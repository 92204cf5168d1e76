//! A fast gcd for `num_bigint::BigUint`, and reduced rational arithmetic on
//! top of it.
//!
//! num-bigint 0.4's `Integer::gcd` is a binary gcd that shifts and subtracts
//! the whole number once per bit, so on numbers of a few hundred bits and up
//! it dominates every `Ratio` operation (each of which reduces with it, some
//! twice). This module replaces it with Lehmer's algorithm (Knuth, TAOCP
//! 4.5.2, Algorithm L) on 64-bit limbs:
//!
//! - the leading 63 bits of both numbers are run through Euclid in machine
//!   words, with the cosequence `(A, B, C, D)` tracked and every quotient
//!   checked against both ends of the interval the true ratio lies in, so
//!   only quotients the full numbers would also give are accepted;
//! - the accepted steps are then applied to the full numbers at once, in one
//!   fused pass over their limbs (`u, v <- A u + B v, C u + D v`);
//! - when not even the first quotient is certain (it is large, or one number
//!   is much longer than the other) one full division step is taken instead;
//! - numbers of one limb finish with a binary gcd on words.
//!
//! Common factors of two are taken out first (cheap, and denominators of the
//! scenes are often rich in them).
//!
//! [`add`] and [`mul`] are the reduced rational operations on
//! `(numerator, positive denominator)` pairs built on this gcd: addition with
//! Knuth's trick (`g = gcd(b, d)`, then `gcd(t, g)` only), multiplication with
//! cross-gcds before multiplying, so every result is in lowest terms without
//! a final reduction. They give exactly what `Ratio<BigInt>` gives.

use std::cmp::Ordering;

use num_bigint::{BigInt, BigUint, Sign};
use num_traits::{One, Zero};

/// Binary (Stein) gcd of two machine words; `gcd(0, b) = b`.
#[inline]
pub(super) fn gcd_u64(mut a: u64, mut b: u64) -> u64 {
    if a == 0 {
        return b;
    }
    if b == 0 {
        return a;
    }
    let shift = (a | b).trailing_zeros();
    a >>= a.trailing_zeros();
    loop {
        b >>= b.trailing_zeros();
        if a > b {
            std::mem::swap(&mut a, &mut b);
        }
        b -= a;
        if b == 0 {
            return a << shift;
        }
    }
}

/// The greatest common divisor of `a` and `b`; `gcd(0, b) = b`. Equal to
/// `num_integer::Integer::gcd`, much faster past one word.
pub fn gcd(a: &BigUint, b: &BigUint) -> BigUint {
    if a.is_zero() {
        return b.clone();
    }
    if b.is_zero() {
        return a.clone();
    }
    // One of them a word: gcd(a, w) = gcd(a mod w, w), no allocation.
    if b.bits() <= 64 || a.bits() <= 64 {
        let (long, short) = if b.bits() <= 64 { (a, b) } else { (b, a) };
        let w = short.iter_u64_digits().next().unwrap_or(0);
        if long.bits() <= 64 {
            let l = long.iter_u64_digits().next().unwrap_or(0);
            return BigUint::from(gcd_u64(l, w));
        }
        let mut r: u128 = 0;
        for limb in long.iter_u64_digits().rev() {
            r = ((r << 64) | u128::from(limb)) % u128::from(w);
        }
        return BigUint::from(gcd_u64(r as u64, w));
    }
    let mut u = a.to_u64_digits();
    let mut v = b.to_u64_digits();
    // gcd(a, b) = 2^min(i, j) gcd(a / 2^i, b / 2^j).
    let tu = trailing_zeros(&u);
    let tv = trailing_zeros(&v);
    shr_in_place(&mut u, tu);
    shr_in_place(&mut v, tv);
    let g = gcd_odd_limbs(u, v);
    let shift = tu.min(tv);
    let g = from_limbs(&g);
    if shift == 0 { g } else { g << shift }
}

/// `gcd(|a|, |b|)` of two signed integers.
#[inline]
fn gcd_int(a: &BigInt, b: &BigInt) -> BigUint {
    gcd(a.magnitude(), b.magnitude())
}

fn trailing_zeros(x: &[u64]) -> u64 {
    let mut n = 0;
    for &w in x {
        if w == 0 {
            n += 64;
        } else {
            return n + u64::from(w.trailing_zeros());
        }
    }
    n
}

/// `x >>= s` on normalized little-endian limbs.
fn shr_in_place(x: &mut Vec<u64>, s: u64) {
    if s == 0 {
        return;
    }
    let words = (s / 64) as usize;
    let bits = (s % 64) as u32;
    x.drain(..words.min(x.len()));
    if bits > 0 {
        let n = x.len();
        for i in 0..n {
            let hi = if i + 1 < n {
                x[i + 1] << (64 - bits)
            } else {
                0
            };
            x[i] = (x[i] >> bits) | hi;
        }
    }
    normalize(x);
}

#[inline]
fn normalize(x: &mut Vec<u64>) {
    while x.last() == Some(&0) {
        x.pop();
    }
}

fn from_limbs(x: &[u64]) -> BigUint {
    let mut digits = Vec::with_capacity(2 * x.len());
    for &w in x {
        digits.push(w as u32);
        digits.push((w >> 32) as u32);
    }
    BigUint::new(digits)
}

fn cmp_limbs(x: &[u64], y: &[u64]) -> Ordering {
    x.len()
        .cmp(&y.len())
        .then_with(|| x.iter().rev().cmp(y.iter().rev()))
}

/// `x mod w` for limbs `x` and a word `w > 0`.
fn rem_word(x: &[u64], w: u64) -> u64 {
    let w = u128::from(w);
    let mut r: u128 = 0;
    for &limb in x.iter().rev() {
        r = ((r << 64) | u128::from(limb)) % w;
    }
    r as u64
}

/// The bits of `x` from bit `s` on (`x >> s` must fit a word).
#[inline]
fn window(x: &[u64], s: u64) -> u64 {
    let word = (s / 64) as usize;
    let bits = (s % 64) as u32;
    let lo = x.get(word).copied().unwrap_or(0);
    let hi = x.get(word + 1).copied().unwrap_or(0);
    if bits == 0 {
        lo
    } else {
        (lo >> bits) | (hi << (64 - bits))
    }
}

/// One row `a x + b y` (`a b <= 0`) of a cosequence applied limb by limb:
/// written as `p pos - m neg` with `p, m >= 0`, with its two carries and
/// its borrow.
struct Row {
    x_pos: bool,
    p: u128,
    m: u128,
    c1: u128,
    c2: u128,
    borrow: bool,
}

impl Row {
    fn new(a: i64, b: i64) -> Self {
        let x_pos = b <= 0;
        let (p, m) = if x_pos { (a, b) } else { (b, a) };
        Row {
            x_pos,
            p: u128::from(p.unsigned_abs()),
            m: u128::from(m.unsigned_abs()),
            c1: 0,
            c2: 0,
            borrow: false,
        }
    }

    #[inline(always)]
    fn step(&mut self, xi: u64, yi: u64) -> u64 {
        let (pi, ni) = if self.x_pos { (xi, yi) } else { (yi, xi) };
        let s = self.p * u128::from(pi) + self.c1;
        let t = self.m * u128::from(ni) + self.c2;
        self.c1 = s >> 64;
        self.c2 = t >> 64;
        let (r, b1) = (s as u64).overflowing_sub(t as u64);
        let (r, b2) = r.overflowing_sub(u64::from(self.borrow));
        self.borrow = b1 || b2;
        r
    }

    /// Whether the result had no carry out (it is non-negative and fits).
    fn done(&self) -> bool {
        self.c1 == self.c2 + u128::from(self.borrow)
    }
}

/// `(u, v) <- (a u + b v, c u + d v)` in one pass, where `u >= v`, `a b <=
/// 0`, `c d <= 0` and both results are known to be non-negative and no
/// larger than `u` (they are remainders of Euclid's sequence).
fn apply_cosequence(u: &mut Vec<u64>, v: &mut Vec<u64>, (a, b, c, d): (i64, i64, i64, i64)) {
    let (mut r1, mut r2) = (Row::new(a, b), Row::new(c, d));
    v.resize(u.len(), 0);
    for (ui, vi) in u.iter_mut().zip(v.iter_mut()) {
        let (x, y) = (*ui, *vi);
        *ui = r1.step(x, y);
        *vi = r2.step(x, y);
    }
    debug_assert!(r1.done() && r2.done(), "linear combination overflowed");
    normalize(u);
    normalize(v);
}

/// One Lehmer simulation on the leading bits `xh >= yh` (below `2^62`):
/// the cosequence `(A, B, C, D)` of the quotients that are certain, or
/// `None` when not even the first one is.
#[inline]
fn lehmer_cosequence(xh: u64, yh: u64) -> Option<(i64, i64, i64, i64)> {
    // Knuth's Algorithm L: the true ratio of the current pair lies between
    // (x + A) / (y + C) and (x + B) / (y + D); a quotient is accepted when
    // both ends give it. (x, y) run through Euclid's remainders of
    // (xh, yh), so every cofactor is at most xh < 2^62 in magnitude
    // (continuant bound) and none of the sums below overflows; the one
    // product that could, q (y + D), is checked.
    debug_assert!(xh < 1 << 62 && yh <= xh);
    let (mut x, mut y) = (xh as i64, yh as i64);
    let (mut a, mut b, mut c, mut d) = (1i64, 0i64, 0i64, 1i64);
    loop {
        let (d1, d2) = (y + c, y + d);
        if d1 <= 0 || d2 <= 0 {
            break;
        }
        let n1 = x + a;
        // q = n1 / d1, by subtraction for the common small quotients.
        let mut r = n1 - d1;
        if r < 0 {
            break;
        }
        let q = if r < d1 {
            1
        } else {
            r -= d1;
            if r < d1 { 2 } else { n1 / d1 }
        };
        // The other end must give the same quotient.
        let Some(qd2) = q.checked_mul(d2) else {
            break;
        };
        let r2 = x + b - qd2;
        if r2 < 0 || r2 >= d2 {
            break;
        }
        (a, c) = (c, a - q * c);
        (b, d) = (d, b - q * d);
        (x, y) = (y, x - q * y);
    }
    if b == 0 { None } else { Some((a, b, c, d)) }
}

/// Lehmer's gcd on normalized non-zero limbs.
fn gcd_odd_limbs(mut u: Vec<u64>, mut v: Vec<u64>) -> Vec<u64> {
    loop {
        if cmp_limbs(&u, &v) == Ordering::Less {
            std::mem::swap(&mut u, &mut v);
        }
        // u >= v
        if v.is_empty() {
            return u;
        }
        if v.len() == 1 {
            let w = v[0];
            let r = if u.len() == 1 {
                u[0] % w
            } else {
                rem_word(&u, w)
            };
            return vec![gcd_u64(r, w)];
        }
        // Both have at least two limbs: the top 62 bits of u and the same
        // bits of v.
        let bits = 64 * u.len() as u64 - u64::from(u[u.len() - 1].leading_zeros());
        let s = bits - 62;
        let (xh, yh) = (window(&u, s), window(&v, s));
        match lehmer_cosequence(xh, yh) {
            Some(cosequence) => apply_cosequence(&mut u, &mut v, cosequence),
            None => {
                // One full division step: (u, v) <- (v, u mod v).
                let r = from_limbs(&u) % from_limbs(&v);
                u = std::mem::take(&mut v);
                v = r.to_u64_digits();
            }
        }
    }
}

/// `x / g` for a `g` known to divide `x`, skipping the division by one.
#[inline]
fn div_exact(x: &BigInt, g: &BigUint) -> BigInt {
    if g.is_one() {
        x.clone()
    } else {
        let q = x.magnitude() / g;
        BigInt::from_biguint(x.sign(), q)
    }
}

#[inline]
fn div_exact_owned(x: BigInt, g: &BigUint) -> BigInt {
    if g.is_one() {
        x
    } else {
        let (sign, mag) = x.into_parts();
        BigInt::from_biguint(sign, mag / g)
    }
}

/// `a/b + c/d` for reduced fractions with `b, d > 0`: the reduced
/// `(numerator, denominator)`, as `Ratio<BigInt>` gives it.
pub fn add(a: &BigInt, b: &BigInt, c: &BigInt, d: &BigInt) -> (BigInt, BigInt) {
    add_or_sub(a, b, c, d, false)
}

/// `a/b - c/d`, as [`add`].
pub fn sub(a: &BigInt, b: &BigInt, c: &BigInt, d: &BigInt) -> (BigInt, BigInt) {
    add_or_sub(a, b, c, d, true)
}

fn add_or_sub(a: &BigInt, b: &BigInt, c: &BigInt, d: &BigInt, sub: bool) -> (BigInt, BigInt) {
    // a x + c y or a x - c y.
    let combine =
        |x: &BigInt, y: &BigInt| -> BigInt { if sub { a * x - c * y } else { a * x + c * y } };
    if c.is_zero() {
        return (a.clone(), b.clone());
    }
    if a.is_zero() {
        return (if sub { -c } else { c.clone() }, d.clone());
    }
    if b == d {
        let t = if sub { a - c } else { a + c };
        if t.is_zero() {
            return (t, BigInt::one());
        }
        let g = gcd_int(&t, b);
        return (div_exact_owned(t, &g), div_exact(b, &g));
    }
    let g = gcd_int(b, d);
    if g.is_one() {
        // gcd(a d + c b, b d) = 1 when gcd(b, d) = 1.
        return (combine(d, b), b * d);
    }
    let bg = div_exact(b, &g);
    let dg = div_exact(d, &g);
    let t = combine(&dg, &bg);
    if t.is_zero() {
        return (t, BigInt::one());
    }
    // gcd(t, b d / g) = gcd(t, g).
    let g2 = gcd(t.magnitude(), &g);
    let den = bg * div_exact(d, &g2);
    (div_exact_owned(t, &g2), den)
}

/// The order of `a/b` and `c/d` for `b, d > 0`, by cross-multiplication
/// (several times faster than `Ratio`'s `cmp`, which expands continued
/// fractions with a big division per step).
pub fn cmp(a: &BigInt, b: &BigInt, c: &BigInt, d: &BigInt) -> Ordering {
    let (sa, sc) = (a.sign(), c.sign());
    if sa != sc {
        return sa.cmp(&sc);
    }
    if sa == Sign::NoSign || b == d {
        return a.cmp(c);
    }
    (a * d).cmp(&(c * b))
}

/// `(a/b) (c/d)` for reduced fractions with `b, d > 0`: the reduced
/// `(numerator, denominator)`, as `Ratio<BigInt>` gives it.
pub fn mul(a: &BigInt, b: &BigInt, c: &BigInt, d: &BigInt) -> (BigInt, BigInt) {
    if a.is_zero() || c.is_zero() {
        return (BigInt::zero(), BigInt::one());
    }
    let g1 = gcd_int(a, d);
    let g2 = gcd_int(c, b);
    let n = div_exact(a, &g1) * div_exact(c, &g2);
    let den = div_exact(b, &g2) * div_exact(d, &g1);
    (n, den)
}

/// `(a/b) / (c/d)` for reduced fractions with `b, d > 0` and `c != 0`.
pub fn div(a: &BigInt, b: &BigInt, c: &BigInt, d: &BigInt) -> (BigInt, BigInt) {
    assert!(!c.is_zero(), "division by zero");
    if c.sign() == Sign::Minus {
        mul(a, b, &-d, &-c)
    } else {
        mul(a, b, d, c)
    }
}

/// Euclid with full division steps on `BigUint` (`div_rem` is word-level):
/// the other candidate, kept for the timing comparison in the tests.
#[cfg(test)]
fn gcd_euclid(a: &BigUint, b: &BigUint) -> BigUint {
    let (mut u, mut v) = if a >= b {
        (a.clone(), b.clone())
    } else {
        (b.clone(), a.clone())
    };
    while !v.is_zero() {
        if v.bits() <= 64 {
            let w = v.iter_u64_digits().next().unwrap_or(0);
            let r = (&u % w).iter_u64_digits().next().unwrap_or(0);
            return BigUint::from(gcd_u64(r, w));
        }
        let r = &u % &v;
        u = v;
        v = r;
    }
    u
}

#[cfg(test)]
mod tests {
    use super::*;
    use num_integer::Integer;
    use proptest::prelude::*;

    fn reference(a: &BigUint, b: &BigUint) -> BigUint {
        Integer::gcd(a, b)
    }

    fn pow2(k: u32) -> BigUint {
        BigUint::one() << k
    }

    #[test]
    fn small_cases() {
        let n = |v: u64| BigUint::from(v);
        assert_eq!(gcd(&n(0), &n(0)), n(0));
        assert_eq!(gcd(&n(0), &n(7)), n(7));
        assert_eq!(gcd(&n(7), &n(0)), n(7));
        assert_eq!(gcd(&n(12), &n(18)), n(6));
        assert_eq!(gcd(&n(1), &pow2(500)), n(1));
        assert_eq!(gcd(&pow2(300), &pow2(200)), pow2(200));
        let big = (pow2(1001) - 1u32) * 3u32; // 2^1001 - 1 = 1 (mod 3)
        assert_eq!(gcd(&big, &big), big);
        assert_eq!(gcd(&big, &n(9)), n(3));
        assert_eq!(gcd(&(&big << 70u32), &(&big << 5u32)), &big << 5u32);
        assert_eq!(gcd_u64(u64::MAX, u64::MAX - 1), 1);
    }

    #[test]
    fn consecutive_fibonacci_numbers() {
        // The worst case for Euclid: every quotient is one.
        let (mut a, mut b) = (BigUint::one(), BigUint::one());
        for _ in 0..3000 {
            let c = &a + &b;
            a = b;
            b = c;
        }
        assert_eq!(gcd(&a, &b), BigUint::one());
        let g = BigUint::from(0xdead_beef_u64) * &a;
        assert_eq!(gcd(&(&g * &a), &(&g * &b)), g);
    }

    #[test]
    fn rational_ops_match_ratio() {
        use num_rational::BigRational;
        let r = |n: i64, d: i64| BigRational::new(n.into(), d.into());
        let p = BigRational::new(BigInt::from(3).pow(80) * 7, BigInt::from(2).pow(90) * 5);
        let q = BigRational::new(BigInt::from(-5).pow(41), BigInt::from(2).pow(70) * 9);
        for (x, y) in [
            (&p, &q),
            (&q, &p),
            (&p, &p),
            (&p, &-&p),
            (&r(1, 6), &r(1, 3)),
        ] {
            let (n, d) = add(x.numer(), x.denom(), y.numer(), y.denom());
            assert_eq!(BigRational::new_raw(n, d), x + y);
            let (n, d) = sub(x.numer(), x.denom(), y.numer(), y.denom());
            assert_eq!(BigRational::new_raw(n, d), x - y);
            let (n, d) = mul(x.numer(), x.denom(), y.numer(), y.denom());
            assert_eq!(BigRational::new_raw(n, d), x * y);
            let (n, d) = div(x.numer(), x.denom(), y.numer(), y.denom());
            assert_eq!(BigRational::new_raw(n, d), x / y);
            assert_eq!(cmp(x.numer(), x.denom(), y.numer(), y.denom()), x.cmp(y));
        }
    }

    /// Random numbers of 0 to ~4,500 bits, with some structure: plain
    /// random limbs, all-ones limbs, powers of two, and small values.
    fn number() -> impl Strategy<Value = BigUint> {
        prop_oneof![
            4 => proptest::collection::vec(any::<u64>(), 0..70).prop_map(|v| from_limbs(&v)),
            1 => proptest::collection::vec(any::<u64>(), 0..6).prop_map(|v| from_limbs(&v)),
            1 => (0u32..4500).prop_map(pow2),
            1 => (1u32..4500).prop_map(|k| pow2(k) - 1u32),
            1 => (0u64..4).prop_map(BigUint::from),
            1 => any::<u64>().prop_map(BigUint::from),
        ]
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(200))]

        #[test]
        fn agrees_with_num_integer(a in number(), b in number()) {
            prop_assert_eq!(gcd(&a, &b), reference(&a, &b));
            prop_assert_eq!(gcd(&b, &a), reference(&a, &b));
            prop_assert_eq!(gcd(&a, &a), a.clone());
        }

        /// With a large common factor, shifted by powers of two, and one
        /// operand much larger than the other.
        #[test]
        fn common_factors(g in number(), x in number(), y in number(), i in 0u32..200, j in 0u32..200) {
            let a = (&g * &x) << i;
            let b = (&g * &y) << j;
            prop_assert_eq!(gcd(&a, &b), reference(&a, &b));
            let long = &a * &b * &b + &g;
            prop_assert_eq!(gcd(&long, &g), reference(&long, &g));
            prop_assert_eq!(gcd(&g, &long), reference(&long, &g));
            prop_assert_eq!(gcd_euclid(&a, &b), reference(&a, &b));
        }
    }

    /// Timing against the alternatives; run with
    /// `cargo test --release --lib gcd_timing -- --ignored --nocapture`.
    #[test]
    #[ignore]
    fn gcd_timing() {
        use std::time::Instant;
        // A deterministic generator (xorshift) for the operands.
        let mut state = 0x9e37_79b9_7f4a_7c15_u64;
        let mut next = move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state
        };
        println!("bits      lehmer_ns    euclid_ns     num_ns");
        for bits in [64usize, 128, 256, 512, 1000, 2000, 4000] {
            let limbs = bits.div_ceil(64);
            let pairs: Vec<(BigUint, BigUint)> = (0..64)
                .map(|_| {
                    // A common factor of about a quarter of the bits.
                    let g: Vec<u64> = (0..limbs / 4).map(|_| next()).collect();
                    let g = from_limbs(&g) | BigUint::one();
                    let rest = bits - g.bits() as usize;
                    let a: Vec<u64> = (0..limbs).map(|_| next()).collect();
                    let b: Vec<u64> = (0..limbs).map(|_| next()).collect();
                    let trim = |x: BigUint| (x >> (64 * limbs - rest)) | BigUint::one();
                    (trim(from_limbs(&a)) * &g, trim(from_limbs(&b)) * &g)
                })
                .collect();
            let time = |f: &dyn Fn(&BigUint, &BigUint) -> BigUint| {
                let reps = (200_000 / bits).max(4);
                let start = Instant::now();
                let mut sink = 0u64;
                for _ in 0..reps {
                    for (a, b) in &pairs {
                        sink = sink.wrapping_add(f(a, b).bits());
                    }
                }
                std::hint::black_box(sink);
                start.elapsed().as_nanos() as f64 / (reps * pairs.len()) as f64
            };
            for (a, b) in &pairs {
                assert_eq!(gcd(a, b), reference(a, b));
            }
            let l = time(&|a, b| gcd(a, b));
            let e = time(&|a, b| gcd_euclid(a, b));
            let n = time(&|a, b| reference(a, b));
            println!("{bits:5} {l:12.0} {e:12.0} {n:12.0}");
        }
    }
}
