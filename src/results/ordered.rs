//! The state domains of a segment in time order, labelled as in the seed
//! paper's Table 1: `I0, I1, …` for the first segment, `II0, …` for the
//! second (P-081).
//!
//! The order: by the earliest time of the domain (its lowest vertex), then by
//! the smallest `x` among its vertices at that time, then by the largest `x`
//! there, larger first. P-081 shows this is a strict total order (no two
//! domains of a segment share the key), so the labels are well defined.
//! The seed numbers its domains the same way, except that it also splits
//! domains along lines carrying no change (zero-amplitude reflections),
//! which a solution does not store: the paper's `I4`–`I10` are one domain.

use std::cmp::Ordering;

use crate::network::SegmentId;
use crate::number::Number;

use super::{Domain, Solution};

/// The sort key of a domain: `(t_min, x_min at t_min, x_max at t_min)`.
struct TimeKey<T> {
    t: T,
    x_lo: T,
    x_hi: T,
}

impl<T: Number> TimeKey<T> {
    fn of(d: &Domain<T>) -> Self {
        let (t, _) = d.time_span();
        let mut at_t = d.vertices.iter().filter(|(_, vt)| vt.total_cmp(&t).is_eq());
        let first = at_t
            .next()
            .expect("the lowest time is a vertex's")
            .0
            .clone();
        let (x_lo, x_hi) = at_t.fold((first.clone(), first), |(lo, hi), (x, _)| {
            let lo = if x.total_cmp(&lo).is_lt() {
                x.clone()
            } else {
                lo
            };
            (lo, hi.max_of(x.clone()))
        });
        TimeKey { t, x_lo, x_hi }
    }

    fn cmp(&self, other: &Self) -> Ordering {
        self.t
            .total_cmp(&other.t)
            .then_with(|| self.x_lo.total_cmp(&other.x_lo))
            .then_with(|| other.x_hi.total_cmp(&self.x_hi))
    }
}

impl<T: Number> Solution<T> {
    /// Every state domain of a segment (as [`Solution::domains`]) in time
    /// order; the `k`-th is labelled [`domain_label`]`(s, k)`. The domains
    /// of one segment are held once, while they are sorted.
    pub fn domains_in_time_order(&self, s: SegmentId) -> Vec<Domain<T>> {
        let mut keyed = Vec::with_capacity(self.domain_count(s));
        self.for_each_domain(s, |d| keyed.push((TimeKey::of(&d), d)));
        keyed.sort_by(|a, b| a.0.cmp(&b.0));
        keyed.into_iter().map(|(_, d)| d).collect()
    }
}

/// The seed's label of the `k`-th domain (time order) of a segment: the
/// segment's position in the scene as a Roman numeral, then `k`.
///
/// ```
/// use exactwave::results::domain_label;
/// use exactwave::scene::Scene;
/// let net = Scene::seed_example_1().network;
/// let rod3 = net.find_segment("rod3").unwrap();
/// assert_eq!(domain_label(rod3, 5), "III5");
/// ```
pub fn domain_label(s: SegmentId, k: usize) -> String {
    format!("{}{k}", roman(s.index() + 1))
}

/// `n >= 1` in Roman numerals (thousands repeat `M`).
fn roman(mut n: usize) -> String {
    const DIGITS: [(usize, &str); 13] = [
        (1000, "M"),
        (900, "CM"),
        (500, "D"),
        (400, "CD"),
        (100, "C"),
        (90, "XC"),
        (50, "L"),
        (40, "XL"),
        (10, "X"),
        (9, "IX"),
        (5, "V"),
        (4, "IV"),
        (1, "I"),
    ];
    let mut out = String::new();
    for (value, text) in DIGITS {
        while n >= value {
            out.push_str(text);
            n -= value;
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn roman_numerals_of_segment_positions() {
        let got: Vec<String> = [1, 2, 3, 4, 9, 14, 40, 1994].map(roman).to_vec();
        assert_eq!(got, ["I", "II", "III", "IV", "IX", "XIV", "XL", "MCMXCIV"]);
    }
}
