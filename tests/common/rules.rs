//! P-000's node rules at one instant, written from the model alone and
//! shared by the two deliberately naive exact methods ([`super::naive`],
//! one uniform grid; [`super::lattice`], a grid grown by shifted copies).
//!
//! A node is given the waves arriving at its ends now (`f` at a right end,
//! `phi` at a left end), their impedances and, for a contact or barrier,
//! its [`ConstraintState`]; it returns the waves it emits (in its end order)
//! and the transition it made, if any. Nothing here knows about time steps:
//! the caller asks [`ConstraintState::closing_time`] when the gap would
//! next reach zero and makes sure that instant is visited.

use exactwave::network::{Node, NodeKind, Side};
use exactwave::number::BigRational;
use exactwave::results::TransitionKind;
use num_bigint::BigInt;
use num_traits::Zero;

pub fn two() -> BigRational {
    BigRational::from_integer(BigInt::from(2))
}

/// A contact's or barrier's state: closed, or open with the gap linear in
/// time, `gap + rate (t - since)`.
#[derive(Debug, Clone)]
pub struct ConstraintState {
    pub closed: bool,
    pub gap: BigRational,
    pub since: BigRational,
    pub rate: BigRational,
}

impl ConstraintState {
    /// Open at `t = 0` with its initial gap.
    pub fn new(gap: &BigRational) -> Self {
        ConstraintState {
            closed: false,
            gap: gap.clone(),
            since: BigRational::zero(),
            rate: BigRational::zero(),
        }
    }

    /// The gap at `t` while open.
    pub fn gap_at(&self, t: &BigRational) -> BigRational {
        &self.gap + &self.rate * (t - &self.since)
    }

    /// When an open gap reaches zero at its current rate (closing), if it
    /// does.
    pub fn closing_time(&self) -> Option<BigRational> {
        (!self.closed && self.rate < BigRational::zero())
            .then(|| &self.since + &self.gap / -&self.rate)
    }
}

/// The waves arriving at `node`'s ends — `f` at a right end, `phi` at a left
/// end, as `arriving(segment index, side)` reads them — and the impedances
/// `z` (by segment index) of those ends, in the node's end order.
pub fn incoming(
    node: &Node,
    z: &[BigRational],
    arriving: impl Fn(usize, Side) -> BigRational,
) -> (Vec<BigRational>, Vec<BigRational>) {
    node.ends
        .iter()
        .map(|e| {
            let s = e.segment.index();
            (arriving(s, e.side), z[s].clone())
        })
        .unzip()
}

/// The weld rule: common velocity `V = 2 Σ Z w / Σ Z`, outgoing `V - w`.
fn weld(w: &[BigRational], zs: &[BigRational]) -> Vec<BigRational> {
    let num: BigRational = zs.iter().zip(w).map(|(a, b)| a * b).sum();
    let den: BigRational = zs.iter().sum();
    let v = two() * num / den;
    w.iter().map(|wk| &v - wk).collect()
}

fn fixed(w: &[BigRational]) -> Vec<BigRational> {
    w.iter().map(|x| -x.clone()).collect()
}

/// What `node` emits at instant `t` from the arriving waves `w` (impedances
/// `zs`), and the transition it makes. `c` is the state of a contact or
/// barrier (`None` for other kinds). At `t = 0` a zero gap starts closed
/// exactly when the force it would carry closed is compressive; later a
/// closed constraint opens on tension, an open one closes when its gap is
/// zero and its open rate negative.
pub fn decide(
    node: &Node,
    w: &[BigRational],
    zs: &[BigRational],
    c: Option<&mut ConstraintState>,
    t: &BigRational,
) -> (Vec<BigRational>, Option<TransitionKind>) {
    let zero = BigRational::zero();
    let (closed_out, closed_force, rate) = match &node.kind {
        NodeKind::Free => return (w.to_vec(), None),
        NodeKind::Fixed => return (fixed(w), None),
        NodeKind::Weld => return (weld(w, zs), None),
        // A one-ended load: at either side the force on the rod in +x is
        // Z (o - w) and v = w + o (P-001). A dashpot: Z (o - w) = -C (w + o).
        NodeKind::Dashpot { damping } => {
            return (vec![(&zs[0] - damping) / (&zs[0] + damping) * &w[0]], None);
        }
        // The dashpot with C = Z: o = 0.
        NodeKind::Absorbing => return (vec![BigRational::zero()], None),
        NodeKind::Force { history } | NodeKind::Velocity { history } => {
            let value = history
                .iter()
                .rev()
                .find(|st| st.time <= *t)
                .map_or_else(BigRational::zero, |st| st.value.clone());
            let out = match (&node.kind, node.ends[0].side) {
                // Z (o - w) = +N at a right end, -N at a left end.
                (NodeKind::Force { .. }, Side::Right) => &w[0] + &value / &zs[0],
                (NodeKind::Force { .. }, Side::Left) => &w[0] - &value / &zs[0],
                // w + o = V.
                _ => &value - &w[0],
            };
            return (vec![out], None);
        }
        NodeKind::Contact { .. } => {
            let r = node
                .ends
                .iter()
                .position(|e| e.side == Side::Right)
                .expect("a right end");
            let l = 1 - r;
            let out = weld(w, zs);
            // At a right end f is incoming and phi outgoing: N = Z (phi - f).
            let force = &zs[r] * (&out[r] - &w[r]);
            // Open: both ends free, v = 2 w; dg/dt = v(left end of the right
            // segment) - v(right end of the left segment).
            let rate = two() * &w[l] - two() * &w[r];
            (out, force, rate)
        }
        NodeKind::Barrier { .. } => {
            let out = fixed(w);
            let (force, rate) = match node.ends[0].side {
                // Wall on +x: N = Z (phi - f) = Z (-w - w); dg/dt = -v = -2 w.
                Side::Right => (&zs[0] * (&out[0] - &w[0]), -(two() * &w[0])),
                // Wall on -x: N = Z (phi - f) = Z (w - (-w)); dg/dt = +v = 2 w.
                Side::Left => (&zs[0] * (&w[0] - &out[0]), two() * &w[0]),
            };
            (out, force, rate)
        }
        other => panic!("the naive methods do not model {other:?} nodes"),
    };
    let c = c.expect("a constraint has a state");
    let mut transition = None;
    if t.is_zero() {
        if c.gap.is_zero() && closed_force < zero {
            c.closed = true;
            transition = Some(TransitionKind::Collision);
        }
    } else if c.closed {
        if closed_force > zero {
            c.closed = false;
            c.gap = zero.clone();
            transition = Some(TransitionKind::Separation);
        }
    } else {
        let gap = c.gap_at(t);
        assert!(gap >= zero, "{}: a negative gap at t = {t}", node.name);
        if gap.is_zero() && rate < zero {
            c.closed = true;
            transition = Some(TransitionKind::Collision);
        }
        c.gap = gap;
    }
    if c.closed {
        (closed_out, transition)
    } else {
        c.since = t.clone();
        c.rate = rate;
        (w.to_vec(), transition)
    }
}
