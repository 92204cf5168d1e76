//! The fast backend's long sums: every term over one common denominator.
//!
//! The terms the results layer sums (a time or a place times a jump) have
//! few distinct denominators — tens among thousands of terms on the
//! benchmark scenes — but adding them as reduced fractions pays a gcd of
//! the (long) partial sums at every step. Over a common denominator `D` (the
//! lcm of the denominators seen so far) a term `n / d` adds `n · (D / d)` to
//! one integer numerator: a multiplication and an addition, and a gcd only
//! when a new denominator makes `D` grow. The multiplier `D / d` of each
//! denominator is kept while `D` stays. Terms of one denominator are first
//! added as integers (pending, by denominator) and join `N / D` only when a
//! total is read, so `D` grows once per denominator and total, not once per
//! term. The one reduction is at [`total`](Accumulator::total)
//! (P-003-sums).
//!
//! Terms and sums that fit machine words are added in words (`D` a `u64`,
//! the numerator an `i128`, every step checked); a word term that would
//! overflow them goes to one of a few further word sums (the times of a
//! run come in families whose denominators share most factors, but two
//! families' lcm seldom fits a word), joins the big terms only when it fits
//! none, and a total adds the parts. A product or jump of word fractions
//! enters the words unreduced: as `n D / d` when `d` divides `n D` (its
//! reduced denominator divides `D`), one product and one division where
//! reducing it cost two or three gcds; reduced only when `D` must grow.
//! Past a word (`da db` beyond 64 bits) a word product waits unreduced
//! under the longer denominator, as a long factor's product does, and a
//! long factor times a jump of words waits with the jump over `lcm(db,
//! dc)`, its numerator not reduced; the jump of a square of words
//! (`x (b² − c²)`, an energy density) waits as the one product `x (b −
//! c)(b + c)` over `lcm(db, dc)²`, no square formed. A product of two big
//! factors (an event time times a long run's wave value) waits unreduced
//! too, under the longer denominator, the shorter ones (the values', far
//! shorter than the times') joined by their lcm: it costs neither the
//! product's cross-gcds nor one key per pair of denominators (on the chain
//! until 24, about a sixth of the keys).

use std::collections::HashMap;

use foldhash::fast::FixedState;

use dashu_base::{DivRem, Gcd};
use dashu_int::{IBig, UBig};
use dashu_ratio::RBig;

use super::{Accumulator, Number, SmallRational};

/// The sum of [`SmallRational`] terms over one common denominator.
///
/// ```
/// use exactwave::number::{Accumulator, CommonDenominatorSum, Number, SmallRational};
/// let mut sum = CommonDenominatorSum::default();
/// for k in 1..=4 {
///     sum.push(SmallRational::one().divided_by(&SmallRational::from_integer(k)));
/// }
/// assert_eq!(sum.total().exact_text(), "25/12");
/// ```
#[derive(Debug, Clone, Default)]
pub struct CommonDenominatorSum {
    /// `numerator / denominator` in words, of the word terms that fit.
    words: Option<Words>,
    /// Further word sums, each over its own denominator, of word terms that
    /// would overflow `words` (and the sums before them): at most
    /// [`SPILL`]. The event times of a run come in families (an event time
    /// plus sums of travel times) whose word denominators share most of
    /// their factors, but the lcm of two families' seldom fits a word.
    spill: Vec<Words>,
    /// Big terms not yet in `big`, by the denominator `d` of their long
    /// factor: `N / (d E)`, `E` a word.
    pending: HashMap<UBig, Pending, FixedState>,
    /// Products of two big factors, by the longer factor's denominator
    /// `d`: `N / (d E)`, `E` the lcm of the other factors' denominators.
    pending_long: HashMap<UBig, Fraction, FixedState>,
    /// Products of a long place's square and a jump, by the place's
    /// denominator `d`: `N / (d² E)`. The square's own denominator `d²`
    /// would be a key twice as long, and its joins gcds and divisions of
    /// twice the length; a fold ([`totals`](Accumulator::totals)) joins
    /// them by `d`, the multiplier squared.
    pending_square: HashMap<UBig, Fraction, FixedState>,
    /// Everything else.
    big: Option<Big>,
}

/// How many word sums beside the first a sum keeps before a word term
/// joins the big terms.
const SPILL: usize = 8;

/// The word part: `numerator / denominator`, not reduced.
#[derive(Debug, Clone, Copy)]
struct Words {
    numerator: i128,
    denominator: u64,
}

impl Words {
    /// `self + n / d` (`d > 0`), or `None` on overflow (self unchanged).
    fn plus(self, n: i64, d: u64) -> Option<Words> {
        let (numerator, denominator) = if self.denominator.is_multiple_of(d) {
            (self.numerator, self.denominator)
        } else {
            let grow = d / self.denominator.gcd(d);
            (
                self.numerator.checked_mul(i128::from(grow))?,
                self.denominator.checked_mul(grow)?,
            )
        };
        let term = i128::from(n).checked_mul(i128::from(denominator / d))?;
        Some(Words {
            numerator: numerator.checked_add(term)?,
            denominator,
        })
    }

    /// `self + n / d` for a term not reduced (`d > 0`) whose reduced
    /// denominator divides `D`, or `None` when it does not or on overflow
    /// (self unchanged). The reduced denominator divides `D` exactly when
    /// `d` divides `n D`, and the term is then the integer `n D / d`: a
    /// product and a division, no gcd (P-003-sums). When `n D` overflows,
    /// `n (D / d)` still serves if `d` divides `D`.
    fn plus_unreduced(self, n: i128, d: u128) -> Option<Words> {
        let term = match n.checked_mul(i128::from(self.denominator)) {
            Some(scaled) => exact_quotient(scaled, d)?,
            None => {
                let d = u64::try_from(d).ok()?;
                if !self.denominator.is_multiple_of(d) {
                    return None;
                }
                n.checked_mul(i128::from(self.denominator / d))?
            }
        };
        Some(Words {
            numerator: self.numerator.checked_add(term)?,
            denominator: self.denominator,
        })
    }
}

/// `b = b' / l` and `c = c' / l` for word fractions `b = nb / db`, `c =
/// nc / dc` over `l = lcm(db, dc) = (db / g) dc` (`g = gcd(db, dc)`):
/// `(b', c', l)` with `b' = nb (dc / g)`, `c' = nc (db / g)`, neither
/// reduced. `|b'|, |c'| < 2^126` and `l < 2^126`, so their sum and
/// difference fit too.
fn over_lcm((nb, db): (i64, i64), (nc, dc): (i64, i64)) -> (i128, i128, u128) {
    let (db, dc) = (db as u64, dc as u64);
    let g = db.gcd(dc);
    (
        i128::from(nb) * i128::from(dc / g),
        i128::from(nc) * i128::from(db / g),
        u128::from(db / g) * u128::from(dc),
    )
}

/// `b − c = t / l` for word fractions over `l = lcm(db, dc)`, `t` not
/// reduced ([`over_lcm`]); `None` when `l` passes a word.
fn word_jump(b: (i64, i64), c: (i64, i64)) -> Option<(i128, u64)> {
    let (b, c, l) = over_lcm(b, c);
    Some((b - c, u64::try_from(l).ok()?))
}

/// `t / d` if `d > 0` divides `t`. Most terms of small runs fit a word: a
/// word division then, not a 128-bit one.
fn exact_quotient(t: i128, d: u128) -> Option<i128> {
    if let (Ok(t), Ok(d)) = (i64::try_from(t), i64::try_from(d)) {
        return (t % d == 0).then_some(i128::from(t / d));
    }
    let d = i128::try_from(d).ok()?;
    let q = t / d;
    (q * d == t).then_some(q)
}

/// The pending terms of one long denominator `d`: `numerator / (d
/// small_denominator)`, not reduced.
#[derive(Debug, Clone)]
struct Pending {
    numerator: IBig,
    small_denominator: u64,
}

/// `numerator / denominator`, not reduced.
#[derive(Debug, Clone)]
struct Fraction {
    numerator: IBig,
    denominator: UBig,
}

/// `D / d`, after `D` grows to `lcm(D, d)` if `d` does not divide it; and
/// the factor it grew by.
fn grow_to(denominator: &mut UBig, d: &UBig) -> (UBig, Option<UBig>) {
    let (q, r) = (&*denominator).div_rem(d);
    if r.is_zero() {
        return (q, None);
    }
    // `D` grows by `grow = d / g`, `g = gcd(D, d) = gcd(d, r)` (the short
    // operands: `D = q d + r`). The new `D / d` is `D / g = q grow + r /
    // g`, no second division of the long `D`.
    let g = d.gcd(&r);
    let grow = d / &g;
    let multiplier = &q * &grow + r / &g;
    *denominator *= &grow;
    (multiplier, Some(grow))
}

/// Adds `n / e` to the fraction waiting under the key `d`.
fn wait_under(waiting: &mut HashMap<UBig, Fraction, FixedState>, d: &UBig, n: IBig, e: &UBig) {
    match waiting.get_mut(d) {
        Some(p) => p.push(&n, e),
        None => {
            waiting.insert(
                d.clone(),
                Fraction {
                    numerator: n,
                    denominator: e.clone(),
                },
            );
        }
    }
}

impl Fraction {
    /// `D / d`, after `D` grows to `lcm(D, d)` (and `N` with it) if `d`
    /// does not divide it; and whether it grew.
    fn multiplier_of(&mut self, d: &UBig) -> (UBig, bool) {
        let (multiplier, grow) = grow_to(&mut self.denominator, d);
        if let Some(grow) = &grow {
            self.numerator *= grow;
        }
        (multiplier, grow.is_some())
    }

    /// Adds `n / d` (`d > 0`).
    fn push(&mut self, n: &IBig, d: &UBig) {
        if self.denominator == *d {
            self.numerator += n;
        } else {
            let (m, _) = self.multiplier_of(d);
            self.numerator += n * m;
        }
    }
}

/// The big part: `numerator / denominator`, not reduced, and the multiplier
/// `denominator / d` of each denominator `d` seen.
#[derive(Debug, Clone)]
struct Big {
    sum: Fraction,
    multipliers: HashMap<UBig, UBig, FixedState>,
}

impl Big {
    fn new() -> Self {
        Big {
            sum: Fraction {
                numerator: IBig::ZERO,
                denominator: UBig::ONE,
            },
            multipliers: HashMap::with_capacity_and_hasher(32, FixedState::default()),
        }
    }

    /// Adds `n / d` (`d > 0`).
    fn push(&mut self, n: &IBig, d: &UBig) {
        if !self.multipliers.contains_key(d) {
            let (m, grew) = self.sum.multiplier_of(d);
            // The kept multipliers are dropped, not grown, when `D` grows:
            // a denominator seen again costs one division, while growing
            // them all costs one product each at every growth.
            if grew {
                self.multipliers.clear();
            }
            self.multipliers.insert(d.clone(), m);
        }
        self.sum.numerator += n * &self.multipliers[d];
    }

    fn total(&self) -> RBig {
        RBig::from_parts(self.sum.numerator.clone(), self.sum.denominator.clone())
    }
}

impl Accumulator<SmallRational> for CommonDenominatorSum {
    fn push(&mut self, term: SmallRational) {
        match &term {
            SmallRational::Small { n, d } => {
                if !self.push_word(*n, *d as u64) {
                    // The words keep their sums; the term joins the big ones.
                    self.pend(&IBig::ONE, i128::from(*n), &UBig::from(*d as u64), 1);
                }
            }
            SmallRational::Big(r) => self.pend(r.numerator(), 1, r.denominator(), 1),
        }
    }

    fn push_product(&mut self, a: &SmallRational, b: &SmallRational) {
        // A long factor times a word fraction goes in unreduced, pending
        // under the long factor's denominator: no cross-gcds, and as many
        // keys as the long factors have denominators.
        match (a, b) {
            (SmallRational::Big(long), &SmallRational::Small { n, d })
            | (&SmallRational::Small { n, d }, SmallRational::Big(long)) => {
                self.pend(
                    long.numerator(),
                    i128::from(n),
                    long.denominator(),
                    d as u64,
                );
            }
            // Both long (the wave values of a long run times event times):
            // unreduced too, under the longer denominator, the other
            // (shorter) denominators joined by their lcm.
            (SmallRational::Big(x), SmallRational::Big(y)) => {
                let (long, other) = if x.denominator() >= y.denominator() {
                    (x, y)
                } else {
                    (y, x)
                };
                let n = x.numerator() * y.numerator();
                self.pend_long(long.denominator(), n, other.denominator());
            }
            // Two word fractions: unreduced (no gcd where the reduced
            // denominator divides the words'), `|na nb|, da db < 2^126`.
            (&SmallRational::Small { n: na, d: da }, &SmallRational::Small { n: nb, d: db }) => {
                let n = i128::from(na) * i128::from(nb);
                if !self.push_unreduced(n, da as u128 * db as u128) {
                    // Past the words: pending unreduced under the longer
                    // denominator (a time's, against a wave value's), as a
                    // long factor times a word fraction is, so that the
                    // keys are the times' denominators, not one per pair.
                    let (long, short) = if da >= db { (da, db) } else { (db, da) };
                    self.pend(&IBig::ONE, n, &UBig::from(long as u64), short as u64);
                }
            }
        }
    }

    fn push_product_of_difference(
        &mut self,
        a: &SmallRational,
        b: &SmallRational,
        c: &SmallRational,
    ) {
        // A jump between two long values (a long run's waves), or a word
        // time or place times a jump with one long end: two products, each
        // pending unreduced (under the longer denominator), where the
        // difference would pay a reduction of long values. Otherwise the
        // difference is the cheaper: of words, or of a long value and a
        // word (a gcd with a word) at a long time or place.
        match (a, b, c) {
            (_, SmallRational::Big(_), SmallRational::Big(_))
            | (SmallRational::Small { .. }, SmallRational::Big(_), _)
            | (SmallRational::Small { .. }, _, SmallRational::Big(_)) => {
                self.push_product(a, b);
                self.push_product(a, &c.negated());
            }
            // A jump of words: at a word time or place first as `na (nb dc
            // − nc db) / (da db dc)` unreduced into the words (the
            // difference below `2^127`); else over `lcm(db, dc)`
            // ([`push_jump_over_lcm`](Self::push_jump_over_lcm)).
            (_, &SmallRational::Small { n: nb, d: db }, &SmallRational::Small { n: nc, d: dc }) => {
                if let &SmallRational::Small { n: na, d: da } = a {
                    let t = i128::from(nb) * i128::from(dc) - i128::from(nc) * i128::from(db);
                    if self.push_word_product(na, da, t, db as u128 * dc as u128) {
                        return;
                    }
                }
                self.push_jump_over_lcm(a, (nb, db), (nc, dc), b, c);
            }
            _ => self.push_product(a, &b.minus(c)),
        }
    }

    fn push_product_of_square_difference(
        &mut self,
        a: &SmallRational,
        b: &SmallRational,
        c: &SmallRational,
    ) {
        // A time or place times the jump of a square of words (an energy
        // density): `b² − c² = (b − c)(b + c)` over `lcm(db, dc)²`,
        // pending under the place's denominator as a product of two big
        // factors does: no square is formed (each would be big), and
        // one product waits where the two squares' products did.
        // A word place waits the same way, under its own denominator (the
        // places of a profile share theirs, the values' vary). Squares that
        // are words themselves (every part below `2^31`) take the words'
        // way, as any word jump.
        const HALF_WORD: u64 = 1 << 31;
        let (b_parts, c_parts) = match (b, c) {
            (&SmallRational::Small { n: nb, d: db }, &SmallRational::Small { n: nc, d: dc })
                if [nb.unsigned_abs(), nc.unsigned_abs(), db as u64, dc as u64]
                    .iter()
                    .any(|&part| part >= HALF_WORD) =>
            {
                ((nb, db), (nc, dc))
            }
            _ => return self.push_product_of_difference(a, &b.squared(), &c.squared()),
        };
        let (b, c, l) = over_lcm(b_parts, c_parts);
        let (minus, plus) = (b - c, b + c);
        if minus == 0 || plus == 0 {
            return;
        }
        let l = UBig::from(l);
        let jump = IBig::from(minus) * IBig::from(plus);
        match a {
            SmallRational::Big(long) => {
                self.pend_long(long.denominator(), long.numerator() * jump, &(&l * &l))
            }
            &SmallRational::Small { n: na, d: da } => {
                self.pend_long(&UBig::from(da as u64), jump * na, &(&l * &l))
            }
        }
    }

    fn push_square_product_of_difference(
        &mut self,
        a: &SmallRational,
        b: &SmallRational,
        c: &SmallRational,
    ) {
        // A long place's square waits under the place's denominator `d`
        // (`N / (d² E)`), its numerator squared and no product reduced; a
        // word place's square is a product of words, added their way.
        let SmallRational::Big(long) = a else {
            return self.push_product_of_difference(&a.squared(), b, c);
        };
        if b == c {
            return;
        }
        let (d, square) = (long.denominator(), IBig::from(long.numerator().sqr()));
        if let (&SmallRational::Small { n: nb, d: db }, &SmallRational::Small { n: nc, d: dc }) =
            (b, c)
            && let Some((t, l)) = word_jump((nb, db), (nc, dc))
        {
            return self.pend_square(d, square * IBig::from(t), &UBig::from(l));
        }
        // Past a word's lcm, or long values: the two products.
        for (value, sign) in [(b, 1), (c, -1)] {
            let (n, e) = match value {
                &SmallRational::Small { n, d } => (IBig::from(n), UBig::from(d as u64)),
                SmallRational::Big(r) => (r.numerator().clone(), r.denominator().clone()),
            };
            if !n.is_zero() {
                self.pend_square(d, &square * n * IBig::from(sign), &e);
            }
        }
    }

    fn totals(sums: &mut [Self]) -> Vec<SmallRational> {
        // The sums of one walk wait under the same long denominators (the
        // places or times): one fold over their union, `D = D_long D_short`
        // with `D_long` the lcm of the long denominators and `D_short` that
        // of the short ones, pays one division of `D_long` per long
        // denominator for all the sums instead of one per sum (P-003-sums).
        if sums.len() > 1 {
            let mut keys: Vec<UBig> = Vec::new();
            let mut seen = std::collections::HashSet::with_hasher(FixedState::default());
            for sum in sums.iter() {
                for d in sum.pending_long.keys().chain(sum.pending_square.keys()) {
                    if seen.insert(d) {
                        keys.push(d.clone());
                    }
                }
            }
            if !keys.is_empty() {
                // `numerators` over `D`, `squares` (a place's square's
                // terms) over `D_long² D_short`: a term of `d²` joins with
                // the square of `d`'s multiplier.
                let (mut long, mut short) = (UBig::ONE, UBig::ONE);
                let mut numerators = vec![IBig::ZERO; sums.len()];
                let mut squares = vec![IBig::ZERO; sums.len()];
                for d in &keys {
                    let (m, grow) = grow_to(&mut long, d);
                    if let Some(grow) = grow {
                        numerators.iter_mut().for_each(|n| *n *= &grow);
                        let grow = grow.sqr();
                        squares.iter_mut().for_each(|n| *n *= &grow);
                    }
                    let mut m_squared: Option<UBig> = None;
                    for k in 0..sums.len() {
                        let plain = sums[k].pending_long.remove(d).map(|p| (p, false));
                        let square = sums[k].pending_square.remove(d).map(|p| (p, true));
                        for (p, squared) in plain.into_iter().chain(square) {
                            let (m_short, grow) = grow_to(&mut short, &p.denominator);
                            if let Some(grow) = grow {
                                numerators.iter_mut().for_each(|n| *n *= &grow);
                                squares.iter_mut().for_each(|n| *n *= &grow);
                            }
                            if squared {
                                let m2 = m_squared.get_or_insert_with(|| m.sqr());
                                squares[k] += p.numerator * &*m2 * m_short;
                            } else {
                                numerators[k] += p.numerator * &m * m_short;
                            }
                        }
                    }
                }
                let joint = &long * &short;
                let joint_squared = long.sqr() * &short;
                for (k, sum) in sums.iter_mut().enumerate() {
                    if !numerators[k].is_zero() {
                        sum.big_part().push(&numerators[k], &joint);
                    }
                    if !squares[k].is_zero() {
                        sum.big_part().push(&squares[k], &joint_squared);
                    }
                }
            }
        }
        sums.iter_mut().map(|s| s.total()).collect()
    }

    fn total(&mut self) -> SmallRational {
        if !self.pending.is_empty() {
            let mut pending = std::mem::take(&mut self.pending);
            let big = self.big_part();
            for (d, p) in pending.drain() {
                big.push(&p.numerator, &(d * p.small_denominator));
            }
            self.pending = pending; // keeps its allocation
        }
        if !self.pending_long.is_empty() {
            let mut pending = std::mem::take(&mut self.pending_long);
            let big = self.big_part();
            for (d, p) in pending.drain() {
                big.push(&p.numerator, &(d * p.denominator));
            }
            self.pending_long = pending;
        }
        if !self.pending_square.is_empty() {
            let mut pending = std::mem::take(&mut self.pending_square);
            let big = self.big_part();
            for (d, p) in pending.drain() {
                big.push(&p.numerator, &(d.sqr() * p.denominator));
            }
            self.pending_square = pending;
        }
        let word = |w: &Words| SmallRational::from_wide(w.numerator, w.denominator);
        let words = self.spill.iter().fold(
            self.words.as_ref().map_or_else(SmallRational::zero, word),
            |sum, w| sum.plus(&word(w)),
        );
        match &self.big {
            None => words,
            Some(big) => words.plus(&SmallRational::from_rbig(big.total())),
        }
    }
}

impl CommonDenominatorSum {
    /// Adds `n / (d e)` to the products waiting under the long
    /// denominator `d`, `e` joining their other denominators' lcm.
    fn pend_long(&mut self, d: &UBig, n: IBig, e: &UBig) {
        wait_under(&mut self.pending_long, d, n, e);
    }

    /// Adds `n / (d² e)` to the products of a place's square waiting under
    /// the place's denominator `d`, `e` joining their other denominators'
    /// lcm.
    fn pend_square(&mut self, d: &UBig, n: IBig, e: &UBig) {
        wait_under(&mut self.pending_square, d, n, e);
    }

    /// Adds `n k / (d e)` to the pending terms of denominator `d`: the long
    /// numerator times one word, `k` times the pending word multiplier
    /// where that fits (one product of a long value, not two).
    fn pend(&mut self, n: &IBig, k: i128, d: &UBig, e: u64) {
        let scaled = |n: &IBig, k: i128| -> IBig {
            match k {
                1 => n.clone(),
                k => n * IBig::from(k),
            }
        };
        let Some(p) = self.pending.get_mut(d) else {
            let p = Pending {
                numerator: scaled(n, k),
                small_denominator: e,
            };
            self.pending.insert(d.clone(), p);
            return;
        };
        let grow = e / p.small_denominator.gcd(e);
        if let Some(small) = p.small_denominator.checked_mul(grow) {
            if grow > 1 {
                p.numerator *= grow;
                p.small_denominator = small;
            }
            let m = small / e;
            match k.checked_mul(i128::from(m)) {
                Some(km) => p.numerator += scaled(n, km),
                None => p.numerator += scaled(n, k) * m,
            }
        } else {
            // The word denominator would overflow: what is pending under
            // `d` joins the big part, and `n k / (d e)` starts afresh.
            let done = std::mem::replace(
                p,
                Pending {
                    numerator: scaled(n, k),
                    small_denominator: e,
                },
            );
            self.big_part()
                .push(&done.numerator, &(d * done.small_denominator));
        }
    }

    /// `a (b − c)` for word fractions `b = nb / db`, `c = nc / dc` (`a` of
    /// either tier), the jump over `lcm(db, dc)`, its numerator not reduced
    /// (a word gcd where the reduced difference paid one more, and a
    /// promotion when it left the words): under the long factor's
    /// denominator, as `push_product` pends it; at a word time or place into
    /// the words when it fits them, else under its denominator. Past a
    /// word's lcm, `a` times the reduced difference.
    fn push_jump_over_lcm(
        &mut self,
        a: &SmallRational,
        b_parts: (i64, i64),
        c_parts: (i64, i64),
        b: &SmallRational,
        c: &SmallRational,
    ) {
        match (word_jump(b_parts, c_parts), a) {
            (Some((0, _)), _) => {}
            (Some((t, l)), SmallRational::Big(long)) => {
                self.pend(long.numerator(), t, long.denominator(), l)
            }
            (Some((t, l)), &SmallRational::Small { n: na, d: da }) => {
                if !self.push_word_product(na, da, t, u128::from(l)) {
                    self.pend(&IBig::from(na), t, &UBig::from(da as u64), l);
                }
            }
            (None, _) => self.push_product(a, &b.minus(c)),
        }
    }

    /// Adds `(na / da)(t / e)` to the words unreduced when `na t` and `da e`
    /// fit and it fits them ([`push_unreduced`](Self::push_unreduced));
    /// false (nothing added) otherwise.
    fn push_word_product(&mut self, na: i64, da: i64, t: i128, e: u128) -> bool {
        match (t.checked_mul(i128::from(na)), e.checked_mul(da as u128)) {
            (Some(n), Some(d)) => self.push_unreduced(n, d),
            _ => false,
        }
    }

    /// Adds the word fraction `n / d` (`d > 0`) to the first word sum it
    /// fits, or to a new one while there are fewer than [`SPILL`] beside
    /// the first; false (nothing added) when it fits none.
    fn push_word(&mut self, n: i64, d: u64) -> bool {
        let words = self.words.get_or_insert(Words {
            numerator: 0,
            denominator: 1,
        });
        if let Some(sum) = words.plus(n, d) {
            *words = sum;
            return true;
        }
        for words in &mut self.spill {
            if let Some(sum) = words.plus(n, d) {
                *words = sum;
                return true;
            }
        }
        if self.spill.len() < SPILL {
            self.spill.push(Words {
                numerator: i128::from(n),
                denominator: d,
            });
            return true;
        }
        false
    }

    /// Adds the word term `n / d` (not reduced, `d > 0`; a word product or
    /// jump): as it is when its reduced denominator divides the word
    /// denominator (no gcd); else reduced, and pushed as the reduced
    /// product or jump is, so that `D` stays the lcm of reduced
    /// denominators (P-003-sums). False (nothing added) when the reduced
    /// term is not a word fraction, or `d` is past a word: the caller then
    /// pushes it as before.
    fn push_unreduced(&mut self, n: i128, d: u128) -> bool {
        let words = self.words.unwrap_or(Words {
            numerator: 0,
            denominator: 1,
        });
        if let Some(sum) = words.plus_unreduced(n, d) {
            self.words = Some(sum);
            return true;
        }
        // A word gcd only: past a word, the factors' cross gcds are cheaper.
        let Ok(d) = u64::try_from(d) else {
            return false;
        };
        let reduced = SmallRational::from_wide(n, d);
        if !reduced.is_small() {
            return false;
        }
        self.push(reduced);
        true
    }

    /// The big part, made on first use.
    fn big_part(&mut self) -> &mut Big {
        self.big.get_or_insert_with(Big::new)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::number::{BigRational, PairwiseSum, q};

    fn s(x: &str) -> SmallRational {
        SmallRational::from_rational(&q(x))
    }

    /// `exact_quotient` past the words: a quotient where `d` divides `t`,
    /// none where it does not, also where `t = q + d` for the truncated
    /// quotient `q` (a sum is not the product it should be checked by).
    #[test]
    fn an_exact_quotient_of_wide_values() {
        let d: u128 = 1 << 65;
        assert_eq!(exact_quotient(1 << 66, d), Some(2));
        assert_eq!(exact_quotient(-(3i128 << 65), d), Some(-3));
        assert_eq!(exact_quotient((1 << 65) + 1, d), None);
        assert_eq!(exact_quotient(12, 4), Some(3));
        assert_eq!(exact_quotient(13, 4), None);
    }

    /// `n (2^64 - 1) / den`: a big value (for `n != 0`) over the integer
    /// `den` given in decimal.
    fn long_over(n: i64, den: &str) -> BigRational {
        BigRational::new(
            num_bigint::BigInt::from(n) * num_bigint::BigInt::from(u64::MAX),
            q(den).numer().clone(),
        )
    }

    /// The sum is the running sum of the reference backend, term by term,
    /// through every way the sum can go: words only, a word denominator
    /// that grows, a word term that would overflow the words and joins the
    /// big terms, big terms with repeated and new denominators, and word
    /// terms after the big part exists.
    #[test]
    fn a_common_denominator_sum_is_the_running_sum() {
        let big_den = "340282366920938463463374607431768211507"; // a prime > 2^128
        let mut terms: Vec<String> = (1..=12)
            .map(|k| format!("{}/{}", k * k - 20, 2 * k + 1))
            .collect();
        terms.extend([
            format!("{}/3", i64::MAX),
            format!("{}/3", i64::MAX - 1),
            format!("-{}/7", i64::MAX),
            format!("1/{big_den}"),
            format!("5/{big_den}"),
            format!("7/{big_den}000"),
            "1/2".into(),
            format!("-3/{big_den}"),
            "-11/13".into(),
        ]);
        let mut sum = CommonDenominatorSum::default();
        let mut reference = PairwiseSum::<BigRational>::default();
        let mut running = q("0");
        for term in &terms {
            running += q(term);
            sum.push(s(term));
            reference.push(q(term));
            assert_eq!(sum.total().to_rational(), running, "after {term}");
            assert_eq!(reference.total(), running, "after {term}");
        }
        assert!(sum.big.is_some(), "the big part was reached");
    }

    /// Products pushed whole, pending under the long factor's denominator
    /// with word denominators that grow (`3`, `4`, then primes whose lcm
    /// passes `u64::MAX`, which sends the pending terms to the big part),
    /// in either order of the factors, and products without a long factor
    /// or with two: the total is the reference's running sum, read only at
    /// the end and once midway.
    #[test]
    fn products_pending_under_the_long_denominator_are_the_running_sum() {
        let long_den = "340282366920938463463374607431768211507"; // a prime > 2^128
        let pairs: Vec<(String, String)> = [
            ("7", "1/3"),
            ("-5", "2/4"),
            ("11", "1/2305843009213693951"), // 2^61 - 1, prime
            ("13", "5/2147483647"),          // 2^31 - 1, prime: the lcm overflows
            ("17", "-1/3"),
            ("2", "9/2305843009213693951"),
        ]
        .iter()
        .map(|(n, short)| (format!("{n}/{long_den}"), short.to_string()))
        .chain([
            ("1/6".to_string(), "5/7".to_string()),
            (format!("3/{long_den}"), format!("1/{long_den}7")),
        ])
        .collect();
        let mut sum = CommonDenominatorSum::default();
        let mut running = q("0");
        for (k, (long, short)) in pairs.iter().enumerate() {
            running += q(long) * q(short);
            if k % 2 == 0 {
                sum.push_product(&s(long), &s(short));
            } else {
                sum.push_product(&s(short), &s(long));
            }
            if k == 3 {
                assert_eq!(sum.total().to_rational(), running, "midway");
            }
        }
        assert_eq!(sum.total().to_rational(), running);
    }

    /// A word fraction `(n, d)`, not reduced: small parts (over a few
    /// denominators, so that terms share them) most often, and parts near
    /// `i64::MAX`, which overflow the unreduced terms or the words.
    fn word_fraction() -> impl proptest::strategy::Strategy<Value = (i64, i64)> {
        use proptest::prelude::*;
        let n = prop_oneof![
            4 => -100i64..100,
            1 => (i64::MAX - 100)..=i64::MAX,
            1 => -i64::MAX..(-i64::MAX + 100),
        ];
        let d = prop_oneof![4 => 1i64..=24, 1 => (i64::MAX - 100)..=i64::MAX];
        (n, d)
    }

    proptest::proptest! {
        /// Random products of a long factor (a big numerator over one of two
        /// big denominators) and a word fraction, and some plain terms, with
        /// totals read at random points: always the running sum
        /// (P-003-sums).
        #[test]
        fn random_products_sum_to_the_running_sum(
            terms in proptest::collection::vec(
                (-1_000_000i64..1_000_000, proptest::bool::ANY, -1000i64..1000, 0usize..5, proptest::bool::ANY),
                1..60,
            )
        ) {
            let longs = ["18446744073709551629", "340282366920938463463374607431768211507"];
            let shorts = ["1", "3", "4", "2305843009213693951", "2147483647"];
            let mut sum = CommonDenominatorSum::default();
            let mut running = q("0");
            for (n, which, m, e, read) in terms {
                let long = long_over(n, longs[usize::from(which)]);
                let short = BigRational::new(m.into(), q(shorts[e]).numer().clone());
                running += &long * &short;
                sum.push_product(&SmallRational::from_rational(&long), &SmallRational::from_rational(&short));
                if read {
                    proptest::prop_assert_eq!(sum.total().to_rational(), running.clone());
                }
            }
            proptest::prop_assert_eq!(sum.total().to_rational(), running);
        }

        /// Random products of two big factors (each a big numerator over
        /// one of a pool of big denominators, the longer one on either
        /// side), with word-fraction products and totals read at random
        /// points between them: always the running sum (P-003-sums).
        #[test]
        fn random_products_of_two_long_factors_sum_to_the_running_sum(
            terms in proptest::collection::vec(
                (-1_000_000i64..1_000_000, 0usize..3, -1000i64..1000, 0usize..4, proptest::bool::ANY),
                1..60,
            )
        ) {
            let longs = ["18446744073709551629", "340282366920938463463374607431768211507", "36893488147419103258"];
            let others = ["3", "717897987691852588770249", "36893488147419103232", "18446744073709551629"];
            let mut sum = CommonDenominatorSum::default();
            let mut running = q("0");
            for (k, (n, which, m, e, read)) in terms.into_iter().enumerate() {
                let (long, other) = (long_over(n, longs[which]), long_over(m, others[e]));
                running += &long * &other;
                let (a, b) = (SmallRational::from_rational(&long), SmallRational::from_rational(&other));
                if k % 2 == 0 { sum.push_product(&a, &b) } else { sum.push_product(&b, &a) }
                if read {
                    proptest::prop_assert_eq!(sum.total().to_rational(), running.clone());
                }
            }
            proptest::prop_assert_eq!(sum.total().to_rational(), running);
        }

        /// Random jumps `a (b - c)` of word and long values at word and
        /// long places (every combination of tiers), with totals read at
        /// random points: always the running sum (P-003-sums).
        #[test]
        fn random_products_of_differences_sum_to_the_running_sum(
            terms in proptest::collection::vec(
                (proptest::bool::ANY, -1000i64..1000, 0usize..3, 0usize..3, -1000i64..1000, -1000i64..1000, proptest::bool::ANY),
                1..40,
            )
        ) {
            let dens = ["7", "18446744073709551629", "717897987691852588770249"];
            let mut sum = CommonDenominatorSum::default();
            let mut running = q("0");
            for (long_place, n, e1, e2, m1, m2, read) in terms {
                let place = if long_place {
                    long_over(n, dens[1])
                } else {
                    BigRational::new(n.into(), 3.into())
                };
                let b = BigRational::new(m1.into(), q(dens[e1]).numer().clone());
                let c = BigRational::new(m2.into(), q(dens[e2]).numer().clone());
                running += &place * (&b - &c);
                let f = SmallRational::from_rational;
                sum.push_product_of_difference(&f(&place), &f(&b), &f(&c));
                if read {
                    proptest::prop_assert_eq!(sum.total().to_rational(), running.clone());
                }
            }
            proptest::prop_assert_eq!(sum.total().to_rational(), running);
        }

        /// Random word products `a b` and jumps `a (b − c)` (all of word
        /// fractions, small or near `i64::MAX`), with totals read at random
        /// points: always the running sum (P-003-sums).
        #[test]
        fn random_word_products_and_jumps_sum_to_the_running_sum(
            terms in proptest::collection::vec(
                (word_fraction(), word_fraction(), proptest::option::of(word_fraction()), proptest::bool::ANY),
                1..40,
            )
        ) {
            let mut sum = CommonDenominatorSum::default();
            let mut running = q("0");
            let value = |(n, d): (i64, i64)| BigRational::new(n.into(), d.into());
            for (a, b, c, read) in terms {
                let (a, b) = (value(a), value(b));
                let f = SmallRational::from_rational;
                match c.map(value) {
                    None => {
                        running += &a * &b;
                        sum.push_product(&f(&a), &f(&b));
                    }
                    Some(c) => {
                        running += &a * (&b - &c);
                        sum.push_product_of_difference(&f(&a), &f(&b), &f(&c));
                    }
                }
                if read {
                    proptest::prop_assert_eq!(sum.total().to_rational(), running.clone());
                }
            }
            proptest::prop_assert_eq!(sum.total().to_rational(), running);
        }

        /// Random jumps `a² (b − c)` of word and long values at word and
        /// long places, mixed with plain jumps `a (b − c)` at the same
        /// places, in two sums: each sum's total, read alone or with the
        /// other's at once, is its running sum (P-003-sums).
        #[test]
        fn random_square_products_of_differences_sum_to_the_running_sum(
            terms in proptest::collection::vec(
                (proptest::bool::ANY, (0usize..2, -1000i64..1000, 0usize..3), (0usize..3, 0usize..3), (-1000i64..1000, -1000i64..1000), proptest::bool::ANY),
                1..40,
            )
        ) {
            let dens = ["7", "18446744073709551629", "717897987691852588770249"];
            let mut sums = vec![CommonDenominatorSum::default(); 2];
            let mut running = vec![q("0"); 2];
            let f = SmallRational::from_rational;
            for (second, (place, n, place_den), (e1, e2), (m1, m2), plain) in terms {
                let which = usize::from(second);
                let x = if place == 1 {
                    long_over(n, dens[1 + place_den % 2])
                } else {
                    BigRational::new(n.into(), 3.into())
                };
                let b = BigRational::new(m1.into(), q(dens[e1]).numer().clone());
                let c = BigRational::new(m2.into(), q(dens[e2]).numer().clone());
                running[which] += &x * &x * (&b - &c);
                sums[which].push_square_product_of_difference(&f(&x), &f(&b), &f(&c));
                if plain {
                    running[which] += &x * (&b - &c);
                    sums[which].push_product_of_difference(&f(&x), &f(&b), &f(&c));
                }
            }
            let mut one_by_one = sums.clone();
            let singly: Vec<BigRational> = one_by_one.iter_mut().map(|s| s.total().to_rational()).collect();
            let at_once: Vec<BigRational> = CommonDenominatorSum::totals(&mut sums).iter().map(|t| t.to_rational()).collect();
            proptest::prop_assert_eq!(&singly, &running);
            proptest::prop_assert_eq!(&at_once, &running);
            let again: Vec<BigRational> = CommonDenominatorSum::totals(&mut sums).iter().map(|t| t.to_rational()).collect();
            proptest::prop_assert_eq!(again, running);
        }

        /// Several sums with products at shared long places (and some
        /// word terms), their totals at once: each is its own total, and
        /// the reference's running sum (P-003-sums).
        #[test]
        fn totals_at_once_are_each_sums_total(
            terms in proptest::collection::vec(
                (0usize..3, -1000i64..1000, 0usize..3, -1000i64..1000, 0usize..3),
                1..50,
            )
        ) {
            let places = ["18446744073709551629", "340282366920938463463374607431768211507", "36893488147419103258"];
            let values = ["1", "717897987691852588770249", "2147483647"];
            let mut sums = vec![CommonDenominatorSum::default(); 3];
            let mut running = vec![q("0"); 3];
            for (which, n, place, m, value) in terms {
                let x = long_over(n, places[place]);
                let v = long_over(m, values[value]);
                running[which] += &x * &v;
                sums[which].push_product(&SmallRational::from_rational(&x), &SmallRational::from_rational(&v));
            }
            let mut one_by_one = sums.clone();
            let singly: Vec<BigRational> = one_by_one.iter_mut().map(|s| s.total().to_rational()).collect();
            let at_once: Vec<BigRational> = CommonDenominatorSum::totals(&mut sums).iter().map(|t| t.to_rational()).collect();
            proptest::prop_assert_eq!(&at_once, &running);
            proptest::prop_assert_eq!(&singly, &running);
            // Read again, nothing pending: the same totals.
            let again: Vec<BigRational> = CommonDenominatorSum::totals(&mut sums).iter().map(|t| t.to_rational()).collect();
            proptest::prop_assert_eq!(again, running);
        }

        /// Random terms over a small pool of denominators, small and big
        /// (word numerators times powers of a prime beyond 2^64, and one
        /// beyond 2^128): the total is the reference's, at every step
        /// (P-003-sums).
        #[test]
        fn random_terms_sum_to_the_running_sum(
            terms in proptest::collection::vec((-1_000_000i64..1_000_000, 0usize..6, 0u32..3, proptest::bool::ANY), 1..60)
        ) {
            let pool = ["1", "3", "10", "18446744073709551629", "7", "340282366920938463463374607431768211507"];
            let mut sum = CommonDenominatorSum::default();
            let mut running = q("0");
            for (n, d, power, huge) in terms {
                let mut numerator = num_bigint::BigInt::from(n);
                if huge {
                    numerator *= num_bigint::BigInt::from(u64::MAX) * num_bigint::BigInt::from(n);
                }
                let denominator = q(pool[d]).numer().pow(power + 1);
                let term = BigRational::new(numerator, denominator);
                running += &term;
                sum.push(SmallRational::from_rational(&term));
                proptest::prop_assert_eq!(sum.total().to_rational(), running.clone());
            }
        }
    }

    /// The ten largest primes below `2^40`: the lcm of any two passes a word.
    const WORD_PRIMES: [u64; 10] = [
        1099511627689,
        1099511627609,
        1099511627581,
        1099511627573,
        1099511627563,
        1099511627491,
        1099511627483,
        1099511627477,
        1099511627387,
        1099511627339,
    ];

    /// Word terms whose denominators' lcm passes a word start further word
    /// sums, [`SPILL`] of them beside the first, and a term that fits none
    /// pends as a big term; a term over a denominator seen goes to its word
    /// sum. By hand: `1/p_1` is the first word sum; `1/p_2 … 1/p_9` start
    /// eight more; `1/p_10` pends; `2/p_3` adds to the third sum (`3/p_3`).
    #[test]
    fn word_terms_that_overflow_the_words_start_further_word_sums() {
        let mut sum = CommonDenominatorSum::default();
        let mut running = q("0");
        for p in WORD_PRIMES {
            sum.push(s(&format!("1/{p}")));
            running += q(&format!("1/{p}"));
        }
        sum.push(s(&format!("2/{}", WORD_PRIMES[2])));
        running += q(&format!("2/{}", WORD_PRIMES[2]));
        let words = sum.words.expect("a word part");
        assert_eq!((words.numerator, words.denominator), (1, WORD_PRIMES[0]));
        assert_eq!(sum.spill.len(), SPILL, "every further word sum is in use");
        let third = sum.spill[1];
        assert_eq!((third.numerator, third.denominator), (3, WORD_PRIMES[2]));
        assert_eq!(sum.pending.len(), 1, "the tenth denominator pends");
        assert!(sum.pending.contains_key(&UBig::from(WORD_PRIMES[9])));
        assert_eq!(sum.total().to_rational(), running);
    }

    /// A word product whose denominators' product passes a word pends
    /// unreduced under the longer denominator with the shorter beside it,
    /// whichever factor comes first; a long factor times a jump of words
    /// pends the jump over `lcm(db, dc)`, its numerator not reduced, and so
    /// does a word time whose product with the jump passes the words. By
    /// hand, with `p = p_1`: `(3/p)(5/p_2)` pends `15 / (p · p_2)` under
    /// `p` (`p > p_2`); `(7/p_2)(1/p)` adds 7 there; and with `P` a prime
    /// past `2^128`, `(1/P)(1/6 − 1/10)` is `(5 − 3) / (P · 30)`, pending
    /// 2 over `30` under `P` (`1/15` reduced).
    #[test]
    fn products_and_jumps_past_the_words_pend_unreduced() {
        let (p, p2) = (WORD_PRIMES[0], WORD_PRIMES[1]);
        let mut sum = CommonDenominatorSum::default();
        sum.push_product(&s(&format!("3/{p}")), &s(&format!("5/{p2}")));
        sum.push_product(&s(&format!("7/{p2}")), &s(&format!("1/{p}")));
        assert_eq!(sum.pending.len(), 1, "one key, the longer denominator");
        let pending = &sum.pending[&UBig::from(p)];
        assert_eq!(
            (pending.numerator.clone(), pending.small_denominator),
            (IBig::from(22), p2)
        );
        let big_p = "340282366920938463463374607431768211507";
        sum.push_product_of_difference(&s(&format!("1/{big_p}")), &s("1/6"), &s("1/10"));
        let key: UBig = big_p.parse().expect("a decimal");
        let pending = &sum.pending[&key];
        assert_eq!(
            (pending.numerator.clone(), pending.small_denominator),
            (IBig::from(2), 30)
        );
        // A word time past the words' reach times a jump of words: `(5/T)(1/p
        // − 1/(2p))` with `T` near `2^62` is `5 (2 − 1) / (T · 2p)`, over
        // `T p² 2 > 2^128` unreduced and `T · 2p > 2^64` over the lcm:
        // pending 5 over `2p` under `T`.
        let t = 4611686018427387847u64;
        sum.push_product_of_difference(
            &s(&format!("5/{t}")),
            &s(&format!("1/{p}")),
            &s(&format!("1/{}", 2 * p)),
        );
        let pending = &sum.pending[&UBig::from(t)];
        assert_eq!(
            (pending.numerator.clone(), pending.small_denominator),
            (IBig::from(5), 2 * p)
        );
        let want = q(&format!("22/{}", u128::from(p) * u128::from(p2)))
            + q(&format!("1/{big_p}")) * (q("1/6") - q("1/10"))
            + q(&format!("5/{}", u128::from(t) * u128::from(2 * p)));
        assert_eq!(sum.total().to_rational(), want);
    }

    /// A jump of words at a word time whose unreduced form `na (nb dc − nc
    /// db) / (da db dc)` passes the words may fit them over `lcm(db, dc)`:
    /// it then enters the words, not the waiting terms. By hand, with `p =
    /// p_1`: `(1/3)(1/p − 1/(2p))` is `p / (3 · 2p²)` unreduced (`2p² >
    /// 2^64`), and `(2 − 1) / (3 · 2p)` over the lcm, which the words take
    /// as `1 / (6p)`.
    #[test]
    fn a_word_jump_over_the_lcm_may_fit_the_words() {
        let p = WORD_PRIMES[0];
        let mut sum = CommonDenominatorSum::default();
        sum.push_product_of_difference(
            &s("1/3"),
            &s(&format!("1/{p}")),
            &s(&format!("1/{}", 2 * p)),
        );
        assert!(sum.pending.is_empty() && sum.big.is_none());
        let words = sum.words.expect("a word part");
        assert_eq!((words.numerator, words.denominator), (1, 6 * p));
        assert_eq!(sum.total().to_rational(), q(&format!("1/{}", 6 * p)));
    }

    /// The jump of a square of words at a place waits as one product,
    /// `(b − c)(b + c)` over `lcm(db, dc)²` under the place's denominator,
    /// when the squares would not be words; squares that are words go in
    /// as word jumps; jumps to the same value or its negative add nothing.
    /// By hand, with `p = p_1 < 2^40` (so `p²` passes a word) and `P` a
    /// prime past `2^128`: `(1/P)((1/p)² − (1/(2p))²)` is `(2 − 1)(2 + 1) /
    /// (2p)²`, so 3 waits over `4 p²` under `P`; `(1/3)((1/p)² − 0²)` waits
    /// as 1 over `p²` under 3.
    #[test]
    fn a_long_place_squared_waits_under_the_place_denominator() {
        // `x² (b − c)` at a long place `x = n / p`: one term under `p`
        // itself (not `p²`), over the jump's word denominator; two such
        // terms at `p` share it, and their total is the running sum.
        let p = UBig::from(18446744073709551629u128);
        let x = SmallRational::from_rational(&long_over(5, "18446744073709551629"));
        let (b, c) = (s("1/3"), s("1/4"));
        let mut sum = CommonDenominatorSum::default();
        sum.push_square_product_of_difference(&x, &b, &c);
        sum.push_square_product_of_difference(&x, &c, &s("-1/6"));
        assert_eq!(sum.pending_square.len(), 1);
        assert_eq!(sum.pending_square[&p].denominator, UBig::from(12u8));
        assert!(sum.pending_long.is_empty() && sum.pending.is_empty());
        let x = x.to_rational();
        let expected = &x * &x * (q("1/3") - q("-1/6"));
        assert_eq!(sum.total().to_rational(), expected);
        // Equal values add nothing.
        sum.push_square_product_of_difference(&SmallRational::from_rational(&x), &b, &b);
        assert!(sum.pending_square.is_empty());
    }

    #[test]
    fn square_jumps_wait_as_one_product() {
        let p = WORD_PRIMES[0];
        let big_p = "340282366920938463463374607431768211507";
        let (b, c) = (format!("1/{p}"), format!("1/{}", 2 * p));
        let mut sum = CommonDenominatorSum::default();
        sum.push_product_of_square_difference(&s(&format!("1/{big_p}")), &s(&b), &s(&c));
        let key: UBig = big_p.parse().expect("a decimal");
        let waiting = &sum.pending_long[&key];
        let p2 = UBig::from(u128::from(p) * u128::from(p));
        assert_eq!(waiting.numerator, IBig::from(3));
        assert_eq!(waiting.denominator, &p2 * UBig::from(4u8));
        sum.push_product_of_square_difference(&s("1/3"), &s(&b), &s("0"));
        let waiting = &sum.pending_long[&UBig::from(3u8)];
        assert_eq!(
            (waiting.numerator.clone(), waiting.denominator.clone()),
            (IBig::ONE, p2)
        );
        // Nothing for `b → b` and `b → −b`, not even a key (at a new place).
        sum.push_product_of_square_difference(&s("1/5"), &s(&b), &s(&b));
        sum.push_product_of_square_difference(&s("1/5"), &s(&b), &s(&format!("-{b}")));
        assert_eq!(sum.pending_long.len(), 2);
        // Word squares: the word part.
        sum.push_product_of_square_difference(&s("1/3"), &s("1/2"), &s("1/4"));
        assert!(sum.words.is_some() && sum.pending_long.len() == 2);
        let square = |x: &str| q(x) * q(x);
        let want = q(&format!("1/{big_p}")) * (square(&b) - square(&c))
            + q("1/3") * square(&b)
            + q("1/3") * (q("1/4") - q("1/16"));
        assert_eq!(sum.total().to_rational(), want);
    }

    proptest::proptest! {
        /// Random word terms over denominators whose lcms pass a word (the
        /// primes below `2^40` and small multiples of them), products and
        /// jumps among them, totals read at random points: always the
        /// running sum, through the further word sums and past them
        /// (P-003-sums).
        #[test]
        fn random_word_terms_past_a_word_sum_to_the_running_sum(
            terms in proptest::collection::vec(
                (-1000i64..1000, 0usize..10, 1u64..4, 0usize..3, proptest::bool::ANY),
                1..80,
            )
        ) {
            let mut sum = CommonDenominatorSum::default();
            let mut running = q("0");
            for (n, p, k, kind, read) in terms {
                let term = format!("{n}/{}", WORD_PRIMES[p] * k);
                let other = format!("{}/{}", n + 1, WORD_PRIMES[(p + 3) % 10]);
                match kind {
                    0 => {
                        running += q(&term);
                        sum.push(s(&term));
                    }
                    1 => {
                        running += q(&term) * q(&other);
                        sum.push_product(&s(&term), &s(&other));
                    }
                    _ => {
                        running += q(&term) * (q(&other) - q("1/7"));
                        sum.push_product_of_difference(&s(&term), &s(&other), &s("1/7"));
                    }
                }
                if read {
                    proptest::prop_assert_eq!(sum.clone().total().to_rational(), running.clone());
                }
            }
            proptest::prop_assert_eq!(sum.total().to_rational(), running);
        }

        /// Random jumps of squares `a (b² − c²)` at word and long places,
        /// of word values with small parts (word squares), parts past
        /// `2^31` (squares past a word) and big values, with totals read
        /// at random points: always the running sum (P-003-sums).
        #[test]
        fn random_square_jumps_sum_to_the_running_sum(
            terms in proptest::collection::vec(
                (proptest::bool::ANY, -1000i64..1000, word_fraction(), word_fraction(), 0usize..3, proptest::bool::ANY),
                1..40,
            )
        ) {
            let mut sum = CommonDenominatorSum::default();
            let mut running = q("0");
            let value = |(n, d): (i64, i64)| BigRational::new(n.into(), d.into());
            for (long_place, n, b, c, kind, read) in terms {
                let place = if long_place {
                    long_over(n, "18446744073709551629")
                } else {
                    BigRational::new(n.into(), 3.into())
                };
                let (b, c) = match kind {
                    0 => (value(b), value(c)),
                    1 => (value(b), -value(b)),
                    _ => (long_over(b.0, "717897987691852588770249"), value(c)),
                };
                running += &place * (&b * &b - &c * &c);
                let f = SmallRational::from_rational;
                sum.push_product_of_square_difference(&f(&place), &f(&b), &f(&c));
                if read {
                    proptest::prop_assert_eq!(sum.clone().total().to_rational(), running.clone());
                }
            }
            proptest::prop_assert_eq!(sum.total().to_rational(), running);
        }
    }

    /// Words add exactly while they fit and give way before they overflow.
    #[test]
    fn words_grow_their_denominator_and_refuse_overflow() {
        let w = Words {
            numerator: 1,
            denominator: 6,
        };
        // 1/6 + 1/4 = 2/12 + 3/12.
        let w = w.plus(1, 4).expect("fits");
        assert_eq!((w.numerator, w.denominator), (5, 12));
        // 5/12 + 1/3 (3 divides 12): 5/12 + 4/12.
        let w = w.plus(1, 3).expect("fits");
        assert_eq!((w.numerator, w.denominator), (9, 12));
        // A denominator whose lcm with 12 passes u64::MAX.
        assert!(w.plus(1, u64::MAX / 2).is_none());
        let full = Words {
            numerator: i128::MAX - 1,
            denominator: 1,
        };
        assert!(full.plus(2, 1).is_none());
    }

    /// Word products and jumps enter the word part unreduced, against the
    /// reference's running sum at every step. By hand: `1/6 × 3/4 = 3/24`
    /// is not over a divisor of `D = 1`, so it is reduced (`1/8`) and `D`
    /// grows to 8; `3/4 × 1/2 = 3/8` adds `3 · 8 / 8 = 3` (no growth); the
    /// jump `2/3 (1/4 − 1/12) = 16/144` is `1/9` reduced, `D` grows to 72
    /// (`4 · 9 + 8 = 44`); `(3^20/2^40)(2^40/3^21)` is over `2^40 3^21 >
    /// 2^64` unreduced, `1/3` reduced: it adds `n · 72 / d = 24`; a product
    /// near `2^124` over 24 overflows `n D` but 24 divides 72: it adds `3 n`.
    /// Then a product whose term overflows the words, and a jump near
    /// `i64::MAX` that overflows `i128`, fall back to the pending terms, and
    /// a word term after them enters the words again.
    #[test]
    fn word_products_and_jumps_enter_the_words_unreduced() {
        let max = i64::MAX;
        let steps: Vec<Vec<String>> = vec![
            vec!["1/6".to_string(), "3/4".into()],
            vec!["3/4".into(), "1/2".into()],
            vec!["2/3".into(), "1/4".into(), "1/12".into()],
            vec![
                format!("{}/{}", 3i64.pow(20), 1i64 << 40),
                format!("{}/{}", 1i64 << 40, 3i64.pow(21)),
            ],
            vec![
                format!("{}/3", 1i64 << 62),
                format!("{}/8", (1i64 << 62) + 1),
            ],
            vec![format!("{max}/2"), format!("{}/3", max - 2)],
            vec![
                format!("{max}"),
                format!("{max}/{}", max - 1),
                format!("-{max}/{}", max - 2),
            ],
            vec!["5/24".into(), "1/3".into()],
        ];
        let n5 = i128::from(1i64 << 62) * i128::from((1i64 << 62) + 1);
        let words: [(i128, u64); 8] = [
            (1, 8),
            (4, 8),
            (44, 72),
            (68, 72),
            (68 + 3 * n5, 72),
            (68 + 3 * n5, 72),
            (68 + 3 * n5, 72),
            (68 + 3 * n5 + 5, 72),
        ];
        let mut sum = CommonDenominatorSum::default();
        let mut running = q("0");
        for (k, (step, want)) in steps.iter().zip(words).enumerate() {
            if let [a, b] = &step[..] {
                running += q(a) * q(b);
                sum.push_product(&s(a), &s(b));
            } else {
                let [a, b, c] = &step[..] else { unreachable!() };
                running += q(a) * (q(b) - q(c));
                sum.push_product_of_difference(&s(a), &s(b), &s(c));
            }
            let w = sum.words.expect("a word part");
            assert_eq!((w.numerator, w.denominator), want, "words after step {k}");
            assert_eq!(sum.pending.is_empty(), k < 5, "pending after step {k}");
            assert_eq!(sum.clone().total().to_rational(), running, "after step {k}");
        }
        assert_eq!(sum.pending.len(), 2, "the two fallbacks");
        assert_eq!(sum.total().to_rational(), running);
    }

    /// A long factor times a word fraction is kept unreduced, pending under
    /// the long factor's denominator with the word denominator beside it
    /// (the cost `push_product` exists for: no product reduced, one key per
    /// long denominator), whichever factor comes first. By hand, with `P`
    /// the prime below: `3/P × 5/6` pends `15 / (P · 6)`; then `1/4 × 7/P`
    /// grows the word denominator to `lcm(6, 4) = 12`, so `15 · 2 + 7 · 3 =
    /// 51` over `P · 12`, whose value is `17 / (4 P)`.
    #[test]
    fn a_product_with_a_long_factor_pends_unreduced_under_its_denominator() {
        let p = "340282366920938463463374607431768211507"; // a prime > 2^128
        let mut sum = CommonDenominatorSum::default();
        sum.push_product(&s(&format!("3/{p}")), &s("5/6"));
        sum.push_product(&s("1/4"), &s(&format!("7/{p}")));
        let key: UBig = p.parse().expect("a decimal");
        assert_eq!(sum.pending.len(), 1, "one key, the long denominator");
        let pending = &sum.pending[&key];
        assert_eq!(pending.numerator, IBig::from(51));
        assert_eq!(pending.small_denominator, 12);
        assert!(sum.words.is_none() && sum.big.is_none());
        assert_eq!(sum.total().to_rational(), q("17/4") / q(p));
    }

    /// A product of two big factors pends unreduced under the longer
    /// denominator, the other denominators joined by their lcm, whichever
    /// factor comes first. By hand, with the primes `P > Q > 2^64` below:
    /// `3/P × 5/Q` pends `15 / (P Q)`; `1/Q × 7/P` adds 7 under the same
    /// key (`P` is the longer): `22 / (P Q)`; `2/P × 1/(2Q)` grows `Q` to
    /// `lcm(Q, 2Q) = 2Q`: `22 · 2 + 2 = 46` over `P · 2Q`, whose value is
    /// `23 / (P Q)` (`15 + 7 + 1`).
    #[test]
    fn a_product_of_two_long_factors_pends_under_the_longer_denominator() {
        let p = "340282366920938463463374607431768211507";
        let q_ = "18446744073709551629";
        let mut sum = CommonDenominatorSum::default();
        sum.push_product(&s(&format!("3/{p}")), &s(&format!("5/{q_}")));
        sum.push_product(&s(&format!("1/{q_}")), &s(&format!("7/{p}")));
        sum.push_product(
            &s(&format!("2/{p}")),
            &s(&format!("1/{}", 2 * 18446744073709551629u128)),
        );
        let key: UBig = p.parse().expect("a decimal");
        assert_eq!(sum.pending_long.len(), 1, "one key, the longer denominator");
        let pending = &sum.pending_long[&key];
        assert_eq!(pending.numerator, IBig::from(46));
        assert_eq!(
            pending.denominator,
            UBig::from(2 * 18446744073709551629u128)
        );
        assert!(sum.pending.is_empty() && sum.words.is_none() && sum.big.is_none());
        assert_eq!(sum.total().to_rational(), q("23") / (q(p) * q(q_)));
    }

    /// A jump between long values at a word place goes in as two pending
    /// products, one under each value's denominator, not as one product of
    /// the reduced difference (which would wait under `lcm(P, Q) = P Q`).
    /// By hand: `2/3 × (5/P − 7/Q)` pends `10 / (P · 3)` and `−14 / (Q · 3)`,
    /// `(10 Q − 14 P) / (3 P Q)` in all.
    #[test]
    fn a_jump_between_long_values_at_a_word_place_pends_two_products() {
        let p = "340282366920938463463374607431768211507";
        let q_ = "18446744073709551629";
        let mut sum = CommonDenominatorSum::default();
        sum.push_product_of_difference(&s("2/3"), &s(&format!("5/{p}")), &s(&format!("7/{q_}")));
        let (kp, kq): (UBig, UBig) = (
            p.parse().expect("a decimal"),
            q_.parse().expect("a decimal"),
        );
        assert_eq!(sum.pending.len(), 2, "one key per value's denominator");
        assert_eq!(
            (
                sum.pending[&kp].numerator.clone(),
                sum.pending[&kp].small_denominator
            ),
            (IBig::from(10), 3)
        );
        assert_eq!(
            (
                sum.pending[&kq].numerator.clone(),
                sum.pending[&kq].small_denominator
            ),
            (IBig::from(-14), 3)
        );
        let want = (q("10") * q(q_) - q("14") * q(p)) / (q("3") * q(p) * q(q_));
        assert_eq!(sum.total().to_rational(), want);
    }

    /// The big part's denominator is the lcm of the denominators pushed,
    /// not a larger multiple of it (which would give the same value with
    /// longer numbers at every later step). By hand: `1/6` makes `D = 6`;
    /// `1/4` grows it by `4 / gcd(6, 4) = 2` to 12, the numerator `1 · 2 +
    /// 1 · 3 = 5`; `1/3` divides 12 (multiplier 4): `9 / 12`.
    #[test]
    fn the_big_part_grows_its_denominator_to_the_lcm() {
        let mut big = Big::new();
        for d in [6u32, 4, 3] {
            big.push(&IBig::ONE, &UBig::from(d));
        }
        assert_eq!(big.sum.denominator, UBig::from(12u32));
        assert_eq!(big.sum.numerator, IBig::from(9));
        assert_eq!(big.multipliers[&UBig::from(3u32)], UBig::from(4u32));
    }
}
