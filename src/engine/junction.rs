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
        };
        Junction {
            rule,
            ends: node.ends.clone(),
            incoming: node.ends.iter().map(|e| LineId::incoming(*e)).collect(),
            outgoing: node.ends.iter().map(|e| LineId::outgoing(*e)).collect(),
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
    let v = weld_velocity(coef, w);
    out.clear();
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
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use num_rational::BigRational;

    use crate::number::q;

    fn weld(z: &[&str], w: &[&str]) -> Vec<BigRational> {
        let z: Vec<BigRational> = z.iter().map(|s| q(s)).collect();
        let total: BigRational = z.iter().sum();
        let coef: Vec<BigRational> = z.iter().map(|zk| q("2") * zk / &total).collect();
        let w: Vec<BigRational> = w.iter().map(|s| q(s)).collect();
        let mut out = Vec::new();
        scatter_weld(&coef, &w, &mut out);
        out
    }

    /// The seed's first impact: Z = 9 striker at f = 1/2 on a Z = 3 rod at rest.
    #[test]
    fn weld_of_two_gives_the_seed_first_impact() {
        assert_eq!(weld(&["9", "3"], &["1/2", "0"]), vec![q("1/4"), q("3/4")]);
    }

    #[test]
    fn weld_of_equal_impedances_transmits_without_reflection() {
        assert_eq!(weld(&["2", "2"], &["1", "0"]), vec![q("0"), q("1")]);
    }

    #[test]
    fn weld_of_three_ends_balances_velocity() {
        let out = weld(&["1", "2", "3"], &["1", "0", "0"]);
        // V = 2 * 1 / 6 = 1/3; out = V - w.
        assert_eq!(out, vec![q("-2/3"), q("1/3"), q("1/3")]);
    }

    #[test]
    fn free_and_fixed_reflect() {
        let mut out = Vec::new();
        scatter_free(&[q("1/3")], &mut out);
        assert_eq!(out, vec![q("1/3")]);
        scatter_fixed(&[q("1/3")], &mut out);
        assert_eq!(out, vec![q("-1/3")]);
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
}
