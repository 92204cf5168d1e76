//! The exact history at one section: what a strain gauge there records
//! (P-083).
//!
//! At section `x` the right-going wave is the one the left end emitted at
//! `t - x/c`, the left-going one the one the right end emitted at
//! `t - (L - x)/c`. So the state there changes only at the emission times
//! of the two lines shifted by `x/c` and `(L - x)/c`: the history is read by
//! walking the two emission lists, never by sampling. Strain, velocity and
//! force are piecewise constant; the displacement is piecewise linear with
//! kinks where the velocity changes.

use std::cmp::Ordering;

use crate::network::{End, SegmentId};
use crate::number::Number;

use super::{Solution, strain_of, velocity_of};

/// A quantity read at a section.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum Quantity {
    /// `eps = (phi - f) / c`, compression < 0.
    Strain,
    /// `v = f + phi`.
    Velocity,
    /// `N = Z (phi - f)`, tension > 0.
    Force,
    /// `u(x, t) - u(x, 0)`, piecewise linear in time.
    Displacement,
}

impl Quantity {
    /// The name used in reports, JSON and table headers (`"strain"`, …).
    pub fn as_str(self) -> &'static str {
        match self {
            Quantity::Strain => "strain",
            Quantity::Velocity => "velocity",
            Quantity::Force => "force",
            Quantity::Displacement => "displacement",
        }
    }
}

/// One breakpoint of a section history. For a piecewise-constant quantity
/// `value` holds from `t` (included) to the next step's `t`; for the
/// displacement it is the value at `t`, linear in between.
#[derive(Debug, Clone, PartialEq)]
pub struct Step<T> {
    /// The breakpoint's time.
    pub t: T,
    /// The value from `t` on (or at `t`, for the displacement).
    pub value: T,
}

impl<T: Number> Solution<T> {
    /// The instants in `(0, until]` at which the state at section `x` of
    /// segment `s` changes, in increasing order, without repeats.
    pub fn section_changes(&self, s: SegmentId, x: &T) -> Vec<T> {
        let k = self.constants(s);
        let to_left = x.divided_by(&k.wave_speed);
        let to_right = k.tau.minus(&to_left);
        let shifted = |line: &super::History<T>, delay: &T| -> Vec<T> {
            line.emissions
                .iter()
                .map(|(e, _)| e.plus(delay))
                .filter(|t| t.is_positive() && t.total_cmp(&self.until).is_le())
                .collect()
        };
        let (a, b) = (
            shifted(self.f_line(s), &to_left),
            shifted(self.phi_line(s), &to_right),
        );
        let mut out: Vec<T> = Vec::with_capacity(a.len() + b.len());
        let (mut i, mut j) = (0, 0);
        while i < a.len() || j < b.len() {
            let next = match (a.get(i), b.get(j)) {
                (Some(p), Some(q)) if p.total_cmp(q) == Ordering::Greater => {
                    j += 1;
                    q
                }
                (Some(p), _) => {
                    i += 1;
                    p
                }
                (None, Some(q)) => {
                    j += 1;
                    q
                }
                (None, None) => unreachable!("loop condition"),
            };
            if out.last().is_none_or(|l| !l.coincides(next)) {
                out.push(next.clone());
            }
        }
        out
    }

    /// The instants in `(0, until]` at which the state changes at one of
    /// `ends`, in increasing order, without repeats.
    pub(crate) fn changes_at(&self, ends: &[End]) -> Vec<T> {
        let mut out: Vec<T> = Vec::new();
        for &end in ends {
            out.extend(self.section_changes(end.segment, &self.end_section(end)));
        }
        out.sort_by(|a, b| a.total_cmp(b));
        out.dedup_by(|a, b| a.coincides(b));
        out
    }

    /// `0`, the [changes](Self::changes_at) at `ends` and `until`: the
    /// steps between which the state at every one of `ends` is constant.
    pub(crate) fn steps_at(&self, ends: &[End]) -> Vec<T> {
        let mut steps = vec![T::zero()];
        steps.extend(self.changes_at(ends));
        if steps.last().is_none_or(|t| !t.coincides(&self.until)) {
            steps.push(self.until.clone());
        }
        steps
    }

    /// The exact history of `quantity` at section `x` of segment `s` over
    /// `[0, until]`: the first step is at `t = 0`, later ones only where the
    /// value really changes (for the displacement: at `0`, at each kink and
    /// at `until`).
    pub fn section_history(&self, s: SegmentId, x: &T, quantity: Quantity) -> Vec<Step<T>> {
        let k = self.constants(s);
        let value = |t: &T| {
            let (f, phi) = self.waves_at(s, x, t);
            match quantity {
                Quantity::Strain => strain_of(&f, &phi, &k.wave_speed),
                Quantity::Velocity | Quantity::Displacement => velocity_of(&f, &phi),
                Quantity::Force => k.impedance.times(&phi.minus(&f)),
            }
        };
        let mut times = vec![T::zero()];
        times.extend(self.section_changes(s, x));
        let mut steps: Vec<Step<T>> = Vec::with_capacity(times.len() + 1);
        if quantity == Quantity::Displacement {
            // Integrate the piecewise-constant velocity; keep the kinks.
            let mut u = T::zero();
            let mut last: Option<(T, T)> = None; // (from, velocity)
            for t in times {
                let v = value(&t);
                if let Some((from, w)) = &last {
                    if w.coincides(&v) {
                        continue;
                    }
                    u = u.plus(&w.times(&t.minus(from)));
                }
                steps.push(Step {
                    t: t.clone(),
                    value: u.clone(),
                });
                last = Some((t, v));
            }
            if let Some((from, w)) = last
                && from.total_cmp(&self.until).is_lt()
            {
                u = u.plus(&w.times(&self.until.minus(&from)));
                steps.push(Step {
                    t: self.until.clone(),
                    value: u,
                });
            }
        } else {
            for t in times {
                let v = value(&t);
                if steps.last().is_none_or(|l| !l.value.coincides(&v)) {
                    steps.push(Step { t, value: v });
                }
            }
        }
        steps
    }

    /// `(f, phi)` at section `x` just after time `t`.
    pub fn waves_at(&self, s: SegmentId, x: &T, t: &T) -> (T, T) {
        let k = self.constants(s);
        let to_left = x.divided_by(&k.wave_speed);
        let to_right = k.tau.minus(&to_left);
        (
            self.f_line(s).at(&t.minus(&to_left)).clone(),
            self.phi_line(s).at(&t.minus(&to_right)).clone(),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::number::{BigRational, q};
    use crate::results::fixtures;

    fn example_1() -> Solution<BigRational> {
        fixtures::example_1("6")
    }

    /// The strain at the middle of rod2 (x = 1/5), by hand from the
    /// emission histories of P-007: f2 reaches it 1/5 after its emission,
    /// phi2 1/5 after its. eps = phi2 - f2 (c = 1): 0 until 1/5; -3/4 from
    /// 1/5 (f2 = 3/4); from 3/5 f2 = 3/8 and phi2 = 3/8 arrive together: 0;
    /// from 1 phi2 = 3/16: -3/16; from 7/5 f2 = 3/16 and phi2 = -3/8:
    /// -9/16; from 9/5 f2 = -3/8, phi2 = -3/16: 3/16.
    #[test]
    fn strain_gauge_in_the_middle_of_rod2_matches_the_hand_history() {
        let sol = example_1();
        let rod2 = sol.network.find_segment("rod2").unwrap();
        let h = sol.section_history(rod2, &q("1/5"), Quantity::Strain);
        let got: Vec<(String, String)> = h
            .iter()
            .take(6)
            .map(|s| (s.t.exact_text(), s.value.exact_text()))
            .collect();
        let want = [
            ("0", "0"),
            ("1/5", "-3/4"),
            ("3/5", "0"),
            ("1", "-3/16"),
            ("7/5", "-9/16"),
            ("9/5", "3/16"),
        ];
        let want: Vec<(String, String)> = want
            .iter()
            .map(|(a, b)| (a.to_string(), b.to_string()))
            .collect();
        assert_eq!(got, want);
    }

    /// Each step's value is the state just after its time, and the value
    /// really changes at each step; the displacement's breakpoints agree
    /// with the independently integrated displacement of `state_at`.
    #[test]
    fn section_histories_agree_with_state_at() {
        let sol = example_1();
        for (s, _) in sol.network.segments() {
            let len = sol.constants(s).length.clone();
            for x in [q("0"), len.clone() / q("3"), len] {
                for quantity in [Quantity::Strain, Quantity::Velocity, Quantity::Force] {
                    let h = sol.section_history(s, &x, quantity);
                    for w in h.windows(2) {
                        assert_ne!(w[0].value, w[1].value);
                    }
                    for step in &h {
                        let st = sol.state_at(s, &x, &step.t);
                        let want = match quantity {
                            Quantity::Strain => st.strain,
                            Quantity::Velocity => st.velocity,
                            _ => st.force,
                        };
                        assert_eq!(step.value, want);
                    }
                }
                let u = sol.section_history(s, &x, Quantity::Displacement);
                assert_eq!(u.last().unwrap().t, sol.until);
                for step in &u {
                    assert_eq!(step.value, sol.state_at(s, &x, &step.t).displacement);
                }
            }
        }
    }
}
