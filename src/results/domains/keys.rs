//! How a segment's domain index orders its times (P-009-keys): by `f64`
//! approximations, compared exactly where they are too close to call, or
//! by exact integer keys where every time of the window is a small
//! fraction over one common denominator.

use std::cmp::Ordering;

use crate::number::{Number, order_by_approx};

/// A key, and every sum or difference of up to four keys, stays below
/// `2^53` in magnitude: an integer `f64` holds exactly.
const KEY_LIMIT: i64 = 1 << 50;

/// Emission times of each line looked at before all of them.
const PROBES: usize = 8;

/// The keys of one segment's window of emission times `[-tau, until]`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum TimeKeys {
    /// `t.to_f64()`: a few units in the last place off, so an order the
    /// floats cannot tell apart is decided exactly.
    Approximate,
    /// `t D` for the common denominator `D` of the window's times: an
    /// integer below [`KEY_LIMIT`], held exactly, and so are the sums and
    /// differences of two or three keys the index forms (its bounds and
    /// corners). Every order of keys is the exact order of the times.
    Scaled(i64),
}

impl TimeKeys {
    /// Scaled keys when `tau`, `until` and every emission time of `lines`
    /// (the window's emissions, all in `[-tau, until]`) are word fractions
    /// ([`Number::word_parts`]) whose denominators have a common multiple
    /// `D` with `tau D` and `until D` below [`KEY_LIMIT`]; else
    /// approximate keys (always for an inexact backend, and for a backend
    /// without word parts).
    pub(crate) fn for_window<T: Number>(tau: &T, until: &T, lines: [&[(T, T)]; 2]) -> Self {
        if !T::EXACT {
            return TimeKeys::Approximate;
        }
        let scaled = || -> Option<i64> {
            let mut lcm: i64 = 1;
            // Neighbouring times mostly share a denominator: one test each.
            let mut seen = 1;
            // A window with long times mostly has many: a few probes
            // spread over each line (the last first: times grow longer as
            // a run goes on) tell most such windows at once.
            let probes = lines.iter().flat_map(|l| {
                (1..=PROBES)
                    .rev()
                    .filter_map(move |k| (l.len() * k / PROBES).checked_sub(1))
                    .map(move |i| &l[i].0)
            });
            let all = lines.iter().flat_map(|l| l.iter().map(|(t, _)| t));
            for t in [tau, until].into_iter().chain(probes).chain(all) {
                let (_, d) = t.word_parts()?;
                if d == seen {
                    continue;
                }
                if lcm % d != 0 {
                    lcm = lcm.checked_mul(d / num_integer::gcd(lcm, d))?;
                    if lcm >= KEY_LIMIT {
                        return None;
                    }
                }
                seen = d;
            }
            // Every time of the window is at most the larger of these.
            let below_limit = |t: &T| {
                let (n, d) = t.word_parts()?;
                n.checked_mul(lcm / d).filter(|k| k.abs() < KEY_LIMIT)
            };
            below_limit(tau)?;
            below_limit(until)?;
            Some(lcm)
        };
        scaled().map_or(TimeKeys::Approximate, TimeKeys::Scaled)
    }

    /// The key of a time of the window (or of a bound made of at most
    /// three of its times: `until - tau`, `2 until - tau`).
    #[inline]
    pub(crate) fn of<T: Number>(self, t: &T) -> f64 {
        match self {
            TimeKeys::Approximate => t.to_f64(),
            TimeKeys::Scaled(lcm) => {
                let (n, d) = t
                    .word_parts()
                    .expect("the window's times are word fractions over D");
                (n * (lcm / d)) as f64
            }
        }
    }

    /// Whether the keys' order is the exact order.
    #[inline]
    pub(crate) fn exact(self) -> bool {
        matches!(self, TimeKeys::Scaled(_))
    }

    /// The order of two times from their keys: the keys' own with scaled
    /// keys, else [`order_by_approx`].
    #[inline]
    pub(crate) fn order<T: Number>(self, a: &T, a_key: f64, b: &T, b_key: f64) -> Ordering {
        if self.exact() {
            a_key.total_cmp(&b_key)
        } else {
            order_by_approx(a, a_key, b, b_key)
        }
    }

    /// The time of a key as a float: `t.to_f64()` itself. A scaled key
    /// `n D / d` and `D` are integers `f64` holds, so their quotient is
    /// `n / d` correctly rounded, as the conversion of a word fraction is.
    #[inline]
    pub(crate) fn time(self, key: f64) -> f64 {
        match self {
            TimeKeys::Approximate => key,
            TimeKeys::Scaled(lcm) => key / lcm as f64,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::number::{SmallRational, q};

    fn s(x: &str) -> SmallRational {
        SmallRational::from_rational(&q(x))
    }

    /// Word fractions over one common denominator get scaled keys, the
    /// integers `t D`, and a key's time is the time's own conversion.
    #[test]
    fn word_times_get_exact_integer_keys() {
        let times = [s("-1/5"), s("1/20"), s("289/70"), s("17/4")];
        let line: Vec<_> = times.iter().map(|t| (t.clone(), s("1"))).collect();
        let keys = TimeKeys::for_window(&s("1/5"), &s("6"), [&line, &[]]);
        assert_eq!(keys, TimeKeys::Scaled(140));
        let got: Vec<f64> = times.iter().map(|t| keys.of(t)).collect();
        assert_eq!(got, [-28.0, 7.0, 578.0, 595.0]);
        for (t, key) in times.iter().zip(got) {
            assert_eq!(keys.time(key), t.to_f64());
        }
        let (a, b) = (&times[1], &times[0]);
        assert_eq!(keys.order(a, keys.of(a), b, keys.of(b)), Ordering::Greater);
    }

    /// No scaled keys where a time is not a word fraction, where the
    /// common denominator or a key would reach the limit, for the
    /// reference backend (it has no word parts) or for `f64`.
    #[test]
    fn scaled_keys_only_where_they_are_exact() {
        let tau = s("1/5");
        let big = SmallRational::from_rational(&q("1/340282366920938463463374607431768211456"));
        let approximate = |times: &[SmallRational], until: &SmallRational| {
            let line: Vec<_> = times.iter().map(|t| (t.clone(), s("0"))).collect();
            TimeKeys::for_window(&tau, until, [&[], &line]) == TimeKeys::Approximate
        };
        assert!(approximate(&[big], &s("6")));
        // Denominators whose lcm passes 2^50: primes near 2^26.
        assert!(approximate(&[s("1/67108859"), s("1/67108837")], &s("6")));
        // A horizon whose key reaches 2^50 (`D = 5` from `tau`), and one
        // just below it.
        assert!(approximate(&[], &s("1125899906842624/5")));
        assert!(!approximate(&[], &s("1125899906842623/5")));
        let r = |x: &str| q(x);
        let line = [(r("1/20"), r("1"))];
        assert_eq!(
            TimeKeys::for_window(&r("1/5"), &r("6"), [&line, &[]]),
            TimeKeys::Approximate
        );
        let line = [(0.05, 1.0)];
        assert_eq!(
            TimeKeys::for_window(&0.2, &6.0, [&line, &[]]),
            TimeKeys::Approximate
        );
    }
}
