//! The state along a segment at one instant: piecewise constant in `x`,
//! read from the line histories (the fronts in the segment at `t` are the
//! emissions of `[t - tau, t]`, each at its exact place).

use std::cmp::Ordering;

use crate::network::SegmentId;
use crate::number::Number;

use super::Solution;

/// A piece of constant state along a segment at one instant: `f` and `phi`
/// on the open interval `x_from < x < x_to` (x from the segment's left end).
#[derive(Debug, Clone, PartialEq)]
pub struct ProfilePiece<T> {
    /// The piece's left end.
    pub x_from: T,
    /// The piece's right end.
    pub x_to: T,
    /// The right-going wave `f` on the piece.
    pub f: T,
    /// The left-going wave `phi` on the piece.
    pub phi: T,
}

impl<T: Number> Solution<T> {
    /// The pieces of constant state of segment `s` at time `t` (`0 <= t <=
    /// until`, the state just after `t`), left to right, covering `[0, L]`;
    /// neighbouring pieces differ in `f` or `phi`.
    pub fn profile_at(&self, s: SegmentId, t: &T) -> Vec<ProfilePiece<T>> {
        let k = self.constants(s);
        let (len, c) = (&k.length, &k.wave_speed);
        // A front emitted at `e` by the left end is at x = c (t - e); one
        // emitted by the right end is at x = L - c (t - e).
        let inside = |x: &T| x.is_positive() && x.total_cmp(len) == Ordering::Less;
        // Only the fronts emitted in `[t - tau, t]` are inside the segment at
        // `t`: the cost follows the segment's contents, not its history.
        let from = t.minus(&k.tau);
        fn window<'h, T: Number>(h: &'h [(T, T)], from: &T, t: &T) -> &'h [(T, T)] {
            let lo = h.partition_point(|(e, _)| e.total_cmp(from).is_lt());
            let hi = h.partition_point(|(e, _)| e.total_cmp(t).is_le());
            &h[lo..hi.max(lo)]
        }
        let mut cuts: Vec<T> = window(&self.f_line(s).emissions, &from, t)
            .iter()
            .map(|(e, _)| c.times(&t.minus(e)))
            .chain(
                window(&self.phi_line(s).emissions, &from, t)
                    .iter()
                    .map(|(e, _)| len.minus(&c.times(&t.minus(e)))),
            )
            .filter(inside)
            .collect();
        cuts.push(T::zero());
        cuts.push(len.clone());
        cuts.sort_by(|a, b| a.total_cmp(b));
        cuts.dedup_by(|a, b| a.coincides(b));
        let two = T::from_integer(2);
        let mut out: Vec<ProfilePiece<T>> = Vec::with_capacity(cuts.len());
        for w in cuts.windows(2) {
            let mid = w[0].plus(&w[1]).divided_by(&two);
            let (f, phi) = self.waves_at(s, &mid, t);
            match out.last_mut() {
                Some(last) if last.f.coincides(&f) && last.phi.coincides(&phi) => {
                    last.x_to = w[1].clone();
                }
                _ => out.push(ProfilePiece {
                    x_from: w[0].clone(),
                    x_to: w[1].clone(),
                    f,
                    phi,
                }),
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use crate::number::{Number, q};
    use crate::results::fixtures;

    /// The seed's Fig. 3b at t = 4/5 (P-007): one piece per segment, with
    /// v = 1/4, 3/4, 9/8 (the fronts the step and the barrier emit at 4/5
    /// have not moved yet). Fig. 5b at t = 29/10, rod1, by hand: f at x is
    /// f1 emitted at 29/10 - x, phi at x is phi1 emitted at 27/10 + x.
    /// f1 = -25/64 from 13/5, -17/64 from 57/20 (the free end reflecting
    /// phi1 = -17/64 emitted at 53/20); phi1 = -17/64 from 53/20, -25/64
    /// from 14/5 (the separation reflects f1). So v = -17/32 on (0, 1/20),
    /// -21/32 on (1/20, 1/10), -25/32 on (1/10, 1/5): the paper's "-0.80 on
    /// 0.1 l < x < 0.2 l".
    #[test]
    fn velocity_profiles_at_the_seed_instants() {
        let sol = fixtures::example_1("6");
        let v = |seg: &str, t: &str| -> Vec<(String, String, String)> {
            let s = sol.network.find_segment(seg).unwrap();
            sol.profile_at(s, &q(t))
                .iter()
                .map(|p| {
                    (
                        p.x_from.exact_text(),
                        p.x_to.exact_text(),
                        p.f.plus(&p.phi).exact_text(),
                    )
                })
                .collect()
        };
        let one = |a: &str, b: &str, v: &str| vec![(a.into(), b.into(), v.into())];
        assert_eq!(v("rod1", "4/5"), one("0", "1/5", "1/4"));
        assert_eq!(v("rod2", "4/5"), one("0", "2/5", "3/4"));
        assert_eq!(v("rod3", "4/5"), one("0", "2/5", "9/8"));
        let want: Vec<(String, String, String)> = [
            ("0", "1/20", "-17/32"),
            ("1/20", "1/10", "-21/32"),
            ("1/10", "1/5", "-25/32"),
        ]
        .iter()
        .map(|(a, b, c)| (a.to_string(), b.to_string(), c.to_string()))
        .collect();
        assert_eq!(v("rod1", "29/10"), want);
    }
}
