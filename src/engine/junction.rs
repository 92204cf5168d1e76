//! The scattering rules of P-000 (Nodes) as pure functions of the incoming waves.
//!
//! Every rule maps the incoming waves `w_k` of a node to its outgoing waves;
//! each is lossless (P-002) and follows from force balance and velocity
//! continuity (P-001).

use crate::network::{End, Network, NodeId, NodeKind, Side};
use crate::number::Number;

use super::line::LineId;

/// What a node does, with everything it needs precomputed in the engine's
/// number type.
#[derive(Debug, Clone)]
pub struct Junction<T> {
    /// The scattering rule.
    pub rule: Rule<T>,
    /// The ends attached, in the node's order.
    pub ends: Vec<End>,
    /// The line bringing waves to each end (same order).
    pub incoming: Vec<LineId>,
    /// The line taking waves away from each end (same order).
    pub outgoing: Vec<LineId>,
    /// A prescribed history's steps `(time, value)` in `T` (empty for every
    /// other node).
    pub steps: Vec<(T, T)>,
}

/// A node's scattering rule with its coefficients (P-001).
#[derive(Debug, Clone)]
pub enum Rule<T> {
    /// Outgoing = incoming.
    Free,
    /// Outgoing = −incoming.
    Fixed,
    /// `coef[k] = 2 Z_k / sum(Z)`, so that `V = sum(coef[k] w_k)`.
    Weld {
        /// One per end.
        coef: Vec<T>,
    },
    /// `coef` as for a weld of the two ends; `stiffness = 2 Z_0 Z_1 / (Z_0 +
    /// Z_1)`, so that the closed force is `stiffness (w_1 - w_0)`.
    Contact {
        /// One per end: right end of the left body, then left end of the right body.
        coef: [T; 2],
        /// The positive factor between the closed force and the open gap rate (P-004).
        stiffness: T,
    },
    /// Wall on the side `side` faces; `twice_z = 2 Z`.
    Barrier {
        /// The end's side.
        side: Side,
        /// `2 Z` of the end's segment.
        twice_z: T,
    },
    /// A dashpot (or absorbing) end: outgoing = `reflect` · incoming, with
    /// `reflect = (Z − C)/(Z + C)` (P-014).
    Dashpot {
        /// `(Z − C)/(Z + C)`, 0 for an absorbing end.
        reflect: T,
    },
    /// A prescribed force: outgoing = incoming + `per_z` · `value`, with
    /// `per_z = 1/Z` at a right end and `−1/Z` at a left end (P-016).
    Force {
        /// `±1/Z`.
        per_z: T,
        /// The force prescribed now (tension > 0).
        value: T,
    },
    /// A prescribed velocity: outgoing = `value` − incoming (P-016).
    Velocity {
        /// The velocity prescribed now.
        value: T,
    },
}

impl<T: Number> Junction<T> {
    /// The junction of node `id`, its coefficients in `T`.
    pub fn new(network: &Network, id: NodeId) -> Self {
        let node = network.node(id);
        let z: Vec<T> = node
            .ends
            .iter()
            .map(|e| T::from_rational(&network.segment(e.segment).impedance()))
            .collect();
        let two = T::from_integer(2);
        let weld_coef = || {
            let total = z.iter().fold(T::zero(), |a, b| a.plus(b));
            z.iter()
                .map(|zk| two.times(zk).divided_by(&total))
                .collect::<Vec<T>>()
        };
        let rule = match &node.kind {
            NodeKind::Free => Rule::Free,
            NodeKind::Fixed => Rule::Fixed,
            NodeKind::Weld => Rule::Weld { coef: weld_coef() },
            NodeKind::Contact { .. } => {
                let c = weld_coef();
                let stiffness = two.times(&z[0]).times(&z[1]).divided_by(&z[0].plus(&z[1]));
                Rule::Contact {
                    coef: [c[0].clone(), c[1].clone()],
                    stiffness,
                }
            }
            NodeKind::Barrier { .. } => Rule::Barrier {
                side: node.ends[0].side,
                twice_z: two.times(&z[0]),
            },
            NodeKind::Dashpot { damping } => {
                let c = T::from_rational(damping);
                Rule::Dashpot {
                    reflect: z[0].minus(&c).divided_by(&z[0].plus(&c)),
                }
            }
            NodeKind::Absorbing => Rule::Dashpot { reflect: T::zero() },
            NodeKind::Force { .. } => {
                let per_z = T::from_integer(1).divided_by(&z[0]);
                Rule::Force {
                    per_z: match node.ends[0].side {
                        Side::Right => per_z,
                        Side::Left => per_z.negated(),
                    },
                    value: T::zero(),
                }
            }
            NodeKind::Velocity { .. } => Rule::Velocity { value: T::zero() },
        };
        let steps = node
            .kind
            .history()
            .unwrap_or_default()
            .iter()
            .map(|s| (T::from_rational(&s.time), T::from_rational(&s.value)))
            .collect();
        Junction {
            rule,
            ends: node.ends.clone(),
            incoming: node.ends.iter().map(|e| LineId::incoming(*e)).collect(),
            outgoing: node.ends.iter().map(|e| LineId::outgoing(*e)).collect(),
            steps,
        }
    }

    /// A prescribed history's step `index` takes effect: the value the
    /// rule applies from now on.
    pub fn take_step(&mut self, index: usize) {
        let value = self.steps[index].1.clone();
        match &mut self.rule {
            Rule::Force { value: v, .. } | Rule::Velocity { value: v } => *v = value,
            _ => unreachable!("only prescribed histories have steps"),
        }
    }
}

/// Common velocity of welded ends: `V = 2 sum(Z_k w_k) / sum(Z_k)`.
pub fn weld_velocity<T: Number>(coef: &[T], w: &[T]) -> T {
    coef.iter()
        .zip(w)
        .fold(T::zero(), |acc, (c, wk)| acc.plus(&c.times(wk)))
}

/// Weld: every outgoing wave is `V - w_k`.
pub fn scatter_weld<T: Number>(coef: &[T], w: &[T], out: &mut Vec<T>) {
    out.clear();
    if let ([c0, c1], [w0, w1]) = (coef, w)
        && T::EXACT
    {
        // Two ends (a step, a closed contact), exactly: `V - w_0 = (c_0 -
        // 1) w_0 + c_1 w_1` and `V - w_1 = c_0 w_0 + (c_1 - 1) w_1`, two
        // sums of long values where `V` and then `V - w_k` take three (a
        // sum of long values pays a reduction; a product with a short
        // coefficient hardly does).
        let one = T::one();
        out.push(c0.minus(&one).times(w0).plus(&c1.times(w1)));
        out.push(c0.times(w0).plus(&c1.minus(&one).times(w1)));
        return;
    }
    let v = weld_velocity(coef, w);
    out.extend(w.iter().map(|wk| v.minus(wk)));
}

/// Free end (`N = 0`): outgoing = incoming.
pub fn scatter_free<T: Number>(w: &[T], out: &mut Vec<T>) {
    out.clear();
    out.extend(w.iter().cloned());
}

/// Fixed end (`v = 0`): outgoing = −incoming.
pub fn scatter_fixed<T: Number>(w: &[T], out: &mut Vec<T>) {
    out.clear();
    out.extend(w.iter().map(|wk| wk.negated()));
}

/// The force a constraint would carry if closed (tension > 0), and its gap
/// rate `dg/dt` if open, from the incoming waves. They always have the same
/// sign (P-004), so one opening criterion serves both.
pub fn constraint_force_and_rate<T: Number>(rule: &Rule<T>, w: &[T]) -> (T, T) {
    let two = T::from_integer(2);
    match rule {
        // Open: both ends free, v = 2 w; dg/dt = v_left_end_of_right - v_right_end_of_left.
        Rule::Contact { stiffness, .. } => {
            let d = w[1].minus(&w[0]);
            (stiffness.times(&d), two.times(&d))
        }
        // Closed: v = 0 so out = -w; N = Z (out - in) at a right end, Z (in - out) at a left end.
        Rule::Barrier {
            side: Side::Right,
            twice_z,
        } => (twice_z.times(&w[0]).negated(), two.times(&w[0]).negated()),
        Rule::Barrier {
            side: Side::Left,
            twice_z,
        } => (twice_z.times(&w[0]), two.times(&w[0])),
        _ => unreachable!("only constraints have a force and a gap rate"),
    }
}

/// The outgoing waves of a node in a given closed/open state.
pub fn scatter<T: Number>(rule: &Rule<T>, closed: bool, w: &[T], out: &mut Vec<T>) {
    match rule {
        Rule::Free => scatter_free(w, out),
        Rule::Fixed => scatter_fixed(w, out),
        Rule::Weld { coef } => scatter_weld(coef, w, out),
        Rule::Contact { coef, .. } if closed => scatter_weld(coef, w, out),
        Rule::Barrier { .. } if closed => scatter_fixed(w, out),
        Rule::Contact { .. } | Rule::Barrier { .. } => scatter_free(w, out),
        Rule::Dashpot { reflect } => {
            out.clear();
            out.push(reflect.times(&w[0]));
        }
        Rule::Force { per_z, value } => {
            out.clear();
            out.push(w[0].plus(&per_z.times(value)));
        }
        Rule::Velocity { value } => {
            out.clear();
            out.push(value.minus(&w[0]));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use num_rational::BigRational;

    use crate::number::q;

    use crate::engine::{SolveOptions, solve};
    use crate::scene::Scene;

    /// Segment `[[segment]]` TOML: name, area, initial velocity and strain
    /// (length 1, E = c = 1, so Z = area and f = (v - eps)/2, phi = (v + eps)/2).
    fn seg(name: &str, area: &str, velocity: &str, strain: &str) -> String {
        format!(
            "[[segment]]\nname = \"{name}\"\nlength = \"1\"\narea = \"{area}\"\n\
             velocity = \"{velocity}\"\nstrain = \"{strain}\"\n"
        )
    }

    fn node(name: &str, kind: &str, ends: &[&str]) -> String {
        let ends: Vec<String> = ends.iter().map(|e| format!("\"{e}\"")).collect();
        format!(
            "[[node]]\nname = \"{name}\"\nkind = \"{kind}\"\nends = [{}]\n",
            ends.join(", ")
        )
    }

    /// Solves a scene through the public path (scene text, validation,
    /// `Junction::new`, the solver) up to t = 1/2 and returns the value each
    /// named line emitted at t = 0 (`"rod.f"` the right-going line emitted
    /// at the left end, `"rod.phi"` the left-going one), `None` when it
    /// emitted no front there (the outgoing value did not change).
    fn emitted_at_zero(text: &str, lines: &[&str]) -> Vec<Option<BigRational>> {
        let scene = Scene::from_toml_str(text, "test").unwrap();
        let sol =
            solve::<BigRational>(&scene.network, "t", &SolveOptions::until(q("1/2"))).unwrap();
        lines
            .iter()
            .map(|l| {
                let (name, wave) = l.split_once('.').unwrap();
                let id = scene.network.find_segment(name).unwrap();
                let line = if wave == "f" {
                    sol.f_line(id)
                } else {
                    sol.phi_line(id)
                };
                line.emissions
                    .iter()
                    .find(|(t, _)| t == &q("0"))
                    .map(|(_, v)| v.clone())
            })
            .collect()
    }

    /// The seed's first impact: a Z = 9 striker at v = 1 (f = phi = 1/2)
    /// hits a Z = 3 rod at rest. By hand: V = 2 (9/2 + 0) / 12 = 3/4, back
    /// into the striker V - 1/2 = 1/4, into the rod V - 0 = 3/4.
    #[test]
    fn a_closed_contact_scatters_the_seed_first_impact() {
        let text = [
            seg("rod1", "9", "1", "0"),
            seg("rod2", "3", "0", "0"),
            node("tail", "free", &["rod1.left"]),
            node("contact", "contact", &["rod1.right", "rod2.left"]),
            node("end", "free", &["rod2.right"]),
        ]
        .concat();
        assert_eq!(
            emitted_at_zero(&text, &["rod1.phi", "rod2.f"]),
            [Some(q("1/4")), Some(q("3/4"))]
        );
    }

    /// Equal impedances (Z = 2): f = 1 arriving (v = 1, eps = -1, so f = 1,
    /// phi = 0) passes the weld whole. By hand: V = 2 (2 + 0) / 4 = 1; the
    /// reflected wave V - 1 = 0 equals the old phi = 0 (no front), the
    /// transmitted one is 1.
    #[test]
    fn a_weld_of_equal_impedances_transmits_without_reflection() {
        let text = [
            seg("a", "2", "1", "-1"),
            seg("b", "2", "0", "0"),
            node("tail", "free", &["a.left"]),
            node("joint", "weld", &["a.right", "b.left"]),
            node("end", "free", &["b.right"]),
        ]
        .concat();
        assert_eq!(
            emitted_at_zero(&text, &["a.phi", "b.f"]),
            [None, Some(q("1"))]
        );
    }

    /// A weld of three ends, Z = 1, 2, 3, with 1, 0, 0 arriving. By hand:
    /// V = 2 (1 * 1) / 6 = 1/3; outgoing V - w = -2/3, 1/3, 1/3. (The
    /// common velocity is 1/3 at every end, and the forces balance:
    /// Z (phi - f) = 1 (-2/3 - 1) = -5/3 on the left of the hub; on its
    /// right 2 (0 - 1/3) + 3 (0 - 1/3) = -5/3.)
    #[test]
    fn a_weld_of_three_ends_balances_velocity_and_force() {
        let text = [
            seg("s1", "1", "1", "-1"),
            seg("s2", "2", "0", "0"),
            seg("s3", "3", "0", "0"),
            node("tail", "free", &["s1.left"]),
            node("hub", "weld", &["s1.right", "s2.left", "s3.left"]),
            node("e2", "free", &["s2.right"]),
            node("e3", "free", &["s3.right"]),
        ]
        .concat();
        assert_eq!(
            emitted_at_zero(&text, &["s1.phi", "s2.f", "s3.f"]),
            [Some(q("-2/3")), Some(q("1/3")), Some(q("1/3"))]
        );
    }

    /// f = 1/3 arriving (v = 1/3, eps = -1/3: f = 1/3, phi = 0) at a free
    /// end comes back as 1/3 (N = 0), at a fixed end as -1/3 (v = 0).
    #[test]
    fn free_and_fixed_ends_reflect() {
        for (kind, expected) in [("free", "1/3"), ("fixed", "-1/3")] {
            let text = [
                seg("bar", "1", "1/3", "-1/3"),
                node("tail", "free", &["bar.left"]),
                node("end", kind, &["bar.right"]),
            ]
            .concat();
            assert_eq!(
                emitted_at_zero(&text, &["bar.phi"]),
                [Some(q(expected))],
                "{kind}"
            );
        }
    }

    #[test]
    fn closed_force_and_open_rate_share_their_sign() {
        let contact = Rule::Contact {
            coef: [q("3/2"), q("1/2")],
            stiffness: q("3/2"),
        };
        // Right body faster than left: they separate (tension if held).
        let (n, r) = constraint_force_and_rate(&contact, &[q("0"), q("1")]);
        assert_eq!((n, r), (q("3/2"), q("2")));
        let right_wall = Rule::Barrier {
            side: Side::Right,
            twice_z: q("2"),
        };
        // A right end moving toward its wall pushes it: compression.
        let (n, r) = constraint_force_and_rate(&right_wall, &[q("1/2")]);
        assert_eq!((n, r), (q("-1"), q("-1")));
        let left_wall = Rule::Barrier {
            side: Side::Left,
            twice_z: q("2"),
        };
        let (n, r) = constraint_force_and_rate(&left_wall, &[q("-1/2")]);
        assert_eq!((n, r), (q("-1"), q("-1")));
    }

    proptest::proptest! {
        /// P-001: the two-end weld of the exact backends (two sums of long
        /// values) is `V - w_k`, with `V = c_0 w_0 + c_1 w_1`, on both exact
        /// backends and with long waves (powers of three beyond `2^64` in
        /// their denominators, as a long run's are).
        #[test]
        fn a_two_end_weld_is_the_common_velocity_less_each_wave(
            c in (1i64..50, 1i64..50),
            w in ((-1_000_000i64..1_000_000, 0u32..80), (-1_000_000i64..1_000_000, 0u32..80)),
        ) {
            use crate::number::SmallRational;
            // `c_0 + c_1 = 2` (the weld's coefficients `2 Z_k / Σ Z`).
            let c0 = BigRational::new((2 * c.0).into(), (c.0 + c.1).into());
            let coef = [c0.clone(), q("2") - &c0];
            let long = |(n, k): (i64, u32)| BigRational::new(n.into(), num_bigint::BigInt::from(3).pow(k));
            let waves = [long(w.0), long(w.1)];
            let v = &coef[0] * &waves[0] + &coef[1] * &waves[1];
            let want: Vec<BigRational> = waves.iter().map(|wk| &v - wk).collect();
            let mut out = Vec::new();
            scatter_weld(&coef, &waves, &mut out);
            proptest::prop_assert_eq!(&out, &want);
            let fast = |x: &BigRational| SmallRational::from_rational(x);
            let mut out_fast = Vec::new();
            scatter_weld(&coef.map(|x| fast(&x)), &waves.map(|x| fast(&x)), &mut out_fast);
            let back: Vec<BigRational> = out_fast.iter().map(|x| x.to_rational()).collect();
            proptest::prop_assert_eq!(back, want);
        }
    }
}
