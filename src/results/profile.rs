//! The state along a segment at one instant: piecewise constant in `x`,
//! read from the line histories (the fronts in the segment at `t` are the
//! emissions of `[t - tau, t]`, each at its exact place).

use crate::network::SegmentId;
use crate::number::{Number, order_by_approx};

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
        // Only the fronts emitted in `(t - tau, t)` are inside the segment at
        // `t`: the cost follows the segment's contents, not its history. A
        // front the left end emitted at `e` is at x = c (t - e), one the
        // right end emitted at x = L - c (t - e): both lines' fronts come
        // sorted in x from their emission order, so the pieces are one
        // merge of two sorted runs (no sort, no lookups).
        let from = t.minus(&k.tau);
        let inner = |h: &'_ super::History<T>| {
            let lo = h
                .emissions
                .partition_point(|(e, _)| e.total_cmp(&from).is_le());
            let hi = h.emissions.partition_point(|(e, _)| e.total_cmp(t).is_lt());
            lo..hi.max(lo)
        };
        let (f_line, phi_line) = (self.f_line(s), self.phi_line(s));
        let (fr, pr) = (inner(f_line), inner(phi_line));
        // f left to right: the latest emission first. Just right of the cut
        // of the emission at `e_j` the value is the one emitted before it;
        // at x = 0+ it is the last one emitted before t.
        let f_value_before = |j: usize| -> &T {
            match j {
                0 => &f_line.initial,
                j => &f_line.emissions[j - 1].1,
            }
        };
        // Each cut's place with its approximation: most comparisons of two
        // (long) places are then one float comparison (`order_by_approx`,
        // the exact order; for `f64` the same as `total_cmp`).
        let f_cuts = fr.clone().rev().map(|j| {
            let x = c.times(&t.minus(&f_line.emissions[j].0));
            let approx = x.to_f64();
            (x, approx, f_value_before(j))
        });
        let mut f_cuts = f_cuts.peekable();
        let mut phi_cuts = pr
            .clone()
            .map(|j| {
                let (e, v) = &phi_line.emissions[j];
                let x = len.minus(&c.times(&t.minus(e)));
                let approx = x.to_f64();
                (x, approx, v)
            })
            .peekable();
        let len_x = len.to_f64();
        // The values at x = 0+: f emitted just before t, phi just after t - tau.
        let mut f = f_value_before(fr.end);
        let mut phi = phi_line.at(&from);
        let mut x_prev = (T::zero(), 0.0);
        let mut out: Vec<ProfilePiece<T>> = Vec::with_capacity(fr.len() + pr.len() + 1);
        loop {
            let next_f = f_cuts.peek().map(|(x, a, _)| (x, *a));
            let next_phi = phi_cuts.peek().map(|(x, a, _)| (x, *a));
            let (x, x_approx) = match (next_f, next_phi) {
                (Some((a, ax)), Some((b, bx))) if order_by_approx(b, bx, a, ax).is_lt() => {
                    (b.clone(), bx)
                }
                (Some((a, ax)), _) => (a.clone(), ax),
                (None, Some((b, bx))) => (b.clone(), bx),
                (None, None) => (len.clone(), len_x),
            };
            // With f64 a computed place may round onto or past an end.
            let (x, x_approx) = if order_by_approx(&x, x_approx, len, len_x).is_ge() {
                (len.clone(), len_x)
            } else {
                (x, x_approx)
            };
            if order_by_approx(&x, x_approx, &x_prev.0, x_prev.1).is_gt() && !x.coincides(&x_prev.0)
            {
                match out.last_mut() {
                    Some(last) if last.f.coincides(f) && last.phi.coincides(phi) => {
                        last.x_to = x.clone();
                    }
                    _ => out.push(ProfilePiece {
                        x_from: x_prev.0,
                        x_to: x.clone(),
                        f: f.clone(),
                        phi: phi.clone(),
                    }),
                }
                x_prev = (x.clone(), x_approx);
            }
            if order_by_approx(&x, x_approx, len, len_x).is_ge() && x.coincides(len) {
                break;
            }
            // Cross every cut at this place (both lines' when they coincide).
            let crossed =
                |a: &T, ax: f64| a.coincides(&x) || order_by_approx(a, ax, &x, x_approx).is_le();
            while let Some((_, _, v)) = f_cuts.next_if(|(a, ax, _)| crossed(a, *ax)) {
                f = v;
            }
            while let Some((_, _, v)) = phi_cuts.next_if(|(b, bx, _)| crossed(b, *bx)) {
                phi = v;
            }
        }
        // An inexact backend takes a segment whose length is within its
        // tolerance for a point: every place coincides with both ends, and
        // no piece has a length. The profile still covers `[0, L]`, as one
        // piece with the state at its right end (runs refuse such segments
        // before solving, P-010-range; a caller of the engine may not).
        if out.is_empty() {
            out.push(ProfilePiece {
                x_from: T::zero(),
                x_to: len.clone(),
                f: f.clone(),
                phi: phi.clone(),
            });
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use std::cmp::Ordering;

    use super::ProfilePiece;
    use crate::engine::{SolveOptions, solve};
    use crate::network::SegmentId;
    use crate::number::{BigRational, Number, SmallRational, q};
    use crate::results::{Solution, fixtures};
    use crate::scene::Scene;

    /// The profile as it was first written: every cut sorted, the waves of
    /// each piece looked up at its midpoint. Slow, and independent of the
    /// merge: the reference for the property below.
    fn profile_by_lookup<T: Number>(
        sol: &Solution<T>,
        s: SegmentId,
        t: &T,
    ) -> Vec<ProfilePiece<T>> {
        let k = sol.constants(s);
        let (len, c) = (&k.length, &k.wave_speed);
        let inside = |x: &T| x.is_positive() && x.total_cmp(len) == Ordering::Less;
        let from = t.minus(&k.tau);
        let mut cuts: Vec<T> = sol
            .f_line(s)
            .emissions
            .iter()
            .filter(|(e, _)| e.total_cmp(&from).is_ge() && e.total_cmp(t).is_le())
            .map(|(e, _)| c.times(&t.minus(e)))
            .chain(
                sol.phi_line(s)
                    .emissions
                    .iter()
                    .filter(|(e, _)| e.total_cmp(&from).is_ge() && e.total_cmp(t).is_le())
                    .map(|(e, _)| len.minus(&c.times(&t.minus(e)))),
            )
            .filter(inside)
            .collect();
        cuts.push(T::zero());
        cuts.push(len.clone());
        cuts.sort_by(|a, b| a.total_cmp(b));
        cuts.dedup_by(|a, b| a.coincides(b));
        let mut out: Vec<ProfilePiece<T>> = Vec::new();
        for w in cuts.windows(2) {
            let (f, phi) = sol.waves_at(s, &w[0].plus(&w[1]).halved(), t);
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

    /// Every segment, at every transition and emission time of the run,
    /// at the midpoints between them and at the horizon: the merge gives
    /// the same pieces as the lookup.
    fn merge_agrees_with_lookup<T: Number>(scene: &str, until: &str) {
        let scene = Scene::from_toml_str(scene, "profile").expect("scene");
        let sol = solve::<T>(&scene.network, &scene.name, &SolveOptions::until(q(until)))
            .expect("solves");
        let mut times: Vec<T> = vec![T::zero(), sol.until.clone()];
        for (s, _) in sol.network.segments() {
            for line in [sol.f_line(s), sol.phi_line(s)] {
                times.extend(line.emissions.iter().map(|(e, _)| e.clone()));
            }
        }
        times.sort_by(|a, b| a.total_cmp(b));
        times.dedup_by(|a, b| a.coincides(b));
        let mids: Vec<T> = times
            .windows(2)
            .map(|w| w[0].plus(&w[1]).halved())
            .collect();
        let mut checked = 0;
        for t in times.iter().chain(&mids) {
            if t.total_cmp(&sol.until).is_gt() {
                continue;
            }
            for (s, _) in sol.network.segments() {
                let (merged, looked_up) = (sol.profile_at(s, t), profile_by_lookup(&sol, s, t));
                // Exact backends: equal. f64: within its tolerance (the
                // lookup could end the last piece a rounding short of L).
                let same = |a: &ProfilePiece<T>, b: &ProfilePiece<T>| {
                    a.x_from.coincides(&b.x_from)
                        && a.x_to.coincides(&b.x_to)
                        && a.f.coincides(&b.f)
                        && a.phi.coincides(&b.phi)
                };
                assert!(
                    merged.len() == looked_up.len()
                        && merged.iter().zip(&looked_up).all(|(a, b)| same(a, b)),
                    "t = {}: {merged:?} against {looked_up:?}",
                    t.exact_text()
                );
                if T::EXACT {
                    assert_eq!(merged, looked_up);
                }
                checked += 1;
            }
        }
        assert!(checked > 100, "only {checked} profiles compared");
    }

    #[test]
    fn the_merged_profile_is_the_looked_up_one() {
        let chain = include_str!("../../examples/scenes/chain-of-three-bodies.toml");
        let welded = include_str!("../../examples/scenes/welded-unrelated-travel-times.toml");
        let seed = include_str!("../../examples/scenes/seed-example-2.toml");
        for (scene, until) in [(chain, "6"), (welded, "4"), (seed, "6")] {
            merge_agrees_with_lookup::<BigRational>(scene, until);
            merge_agrees_with_lookup::<SmallRational>(scene, until);
            merge_agrees_with_lookup::<f64>(scene, until);
        }
    }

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
