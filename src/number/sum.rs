//! Long exact sums: the [`Accumulator`] a backend adds them with, and the
//! balanced [`PairwiseSum`] every backend can use.
//!
//! The results layer sums one product per front — a place or a time (long:
//! event times bring new denominators) times a jump (short) — over whole
//! histories and profiles (P-011-until). How such a sum is best added depends
//! on the number type, so each backend names its own accumulator
//! ([`Number::Sum`]). Exact arithmetic is associative and commutative: every
//! exact accumulator gives the value of the plain running sum, so two exact
//! backends that add in different ways still agree bit for bit (the fast
//! backend's [`CommonDenominatorSum`](super::CommonDenominatorSum) against
//! the reference's pairwise sum; P-003-sums).

use std::fmt::Debug;

use super::Number;

/// A sum built term by term; [`total`](Self::total) may be read at any point.
pub trait Accumulator<T>: Default + Clone + Debug + Send {
    /// Adds one term.
    fn push(&mut self, term: T);
    /// Adds the product `a · b`; an accumulator may add it unreduced.
    fn push_product(&mut self, a: &T, b: &T)
    where
        T: Number,
    {
        self.push(a.times(b));
    }
    /// Adds `a · (b − c)` (the jump of a piecewise-constant value at a
    /// time or place `a`); an accumulator may add it as the two products
    /// `a b` and `a (−c)` where that is cheaper than the difference.
    fn push_product_of_difference(&mut self, a: &T, b: &T, c: &T)
    where
        T: Number,
    {
        self.push_product(a, &b.minus(c));
    }
    /// Adds `a · (b² − c²)` (the jump of a squared value, an energy
    /// density, at a place `a`); an accumulator may add it without forming
    /// the squares, as `a (b − c)(b + c)` (P-003-sums).
    fn push_product_of_square_difference(&mut self, a: &T, b: &T, c: &T)
    where
        T: Number,
    {
        self.push_product_of_difference(a, &b.squared(), &c.squared());
    }
    /// Adds `a² · (b − c)` (the jump of a value at a place `a`, weighted
    /// by the place's square: a first moment's term); an accumulator may
    /// keep it under `a`'s own denominator rather than its square's
    /// (P-003-sums).
    fn push_square_product_of_difference(&mut self, a: &T, b: &T, c: &T)
    where
        T: Number,
    {
        self.push_product_of_difference(&a.squared(), b, c);
    }
    /// The sum of every term so far (zero before the first). It may fold
    /// what it holds into a cheaper form, hence `&mut`.
    fn total(&mut self) -> T;
    /// The totals of several sums, in order: what [`total`](Self::total)
    /// gives each. An accumulator may share work between sums whose terms
    /// share their long factors (the sums of one walk, at the same places).
    fn totals(sums: &mut [Self]) -> Vec<T>
    where
        Self: Sized,
    {
        sums.iter_mut().map(|s| s.total()).collect()
    }
}

/// An exact sum built as a balanced tree of additions: terms of similar
/// size are added first, so a long sum of terms whose denominators differ
/// costs about a sorting pass of additions, not one addition of the whole
/// total per term.
///
/// ```
/// use exactwave::number::{Accumulator, BigRational, Number, PairwiseSum};
/// let int = <BigRational as Number>::from_integer;
/// let mut sum = PairwiseSum::<BigRational>::default();
/// for n in 1..=4 {
///     sum.push(int(1).divided_by(&int(n)));
/// }
/// assert_eq!(sum.total().exact_text(), "25/12");
/// ```
#[derive(Debug, Clone)]
pub struct PairwiseSum<T> {
    /// Partial sums of `2^level` terms each, levels decreasing.
    stack: Vec<(u32, T)>,
}

impl<T> Default for PairwiseSum<T> {
    fn default() -> Self {
        PairwiseSum { stack: Vec::new() }
    }
}

impl<T: Number> Accumulator<T> for PairwiseSum<T> {
    fn push(&mut self, term: T) {
        let mut item = (0, term);
        while let Some((level, _)) = self.stack.last()
            && *level == item.0
        {
            let (level, top) = self.stack.pop().expect("just seen");
            item = (level + 1, top.plus(&item.1));
        }
        self.stack.push(item);
    }

    fn total(&mut self) -> T {
        self.stack
            .iter()
            .rev()
            .fold(T::zero(), |acc, (_, v)| acc.plus(v))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::number::q;

    #[test]
    fn a_pairwise_sum_is_the_running_sum() {
        let mut sum = PairwiseSum::default();
        let mut running = q("0");
        for k in 1..=37 {
            let term = q(&format!("{}/{}", k * k - 20, 2 * k + 1));
            running += &term;
            sum.push(term);
            assert_eq!(sum.total(), running, "after {k} terms");
        }
    }

    /// The cost the doc promises: after `n` terms the sum holds one
    /// partial per binary digit 1 of `n` (a partial of `2^k` terms per bit
    /// `k`, largest first), so each push adds at most `log2 n` pairs and a
    /// total adds `n.count_ones()` partials, never all `n` terms.
    #[test]
    fn a_pairwise_sum_keeps_one_partial_per_binary_digit() {
        let mut sum = PairwiseSum::default();
        for n in 1u32..=37 {
            sum.push(q(&format!("1/{n}")));
            let levels: Vec<u32> = sum.stack.iter().map(|(level, _)| *level).collect();
            let bits: Vec<u32> = (0..32).rev().filter(|k| n & (1 << k) != 0).collect();
            assert_eq!(levels, bits, "after {n} terms");
        }
    }
}
