//! The state at one section and time, read from the line histories.

use crate::network::{End, SegmentId, Side};
use crate::number::Number;

use super::{Solution, strain_of, velocity_of};

/// The state at a section `x` (from the segment's left end) at time `t`.
/// On a front the state just after `t` is given (histories are
/// right-continuous in time).
#[derive(Debug, Clone, PartialEq)]
pub struct SectionState<T> {
    /// The right-going wave `f`.
    pub f: T,
    /// The left-going wave `phi`.
    pub phi: T,
    /// `v = f + phi`.
    pub velocity: T,
    /// `eps = (phi - f) / c`, compression < 0.
    pub strain: T,
    /// `N = Z (phi - f)`, tension > 0.
    pub force: T,
    /// `u(x, t) - u(x, 0) = ∫_0^t v(x, s) ds`: displacement from the
    /// position at `t = 0`.
    pub displacement: T,
}

impl<T: Number> Solution<T> {
    /// Emission times whose waves are at section `x` at time `t`: `t - x/c`
    /// on the right-going line, `t - (L - x)/c` on the left-going one.
    fn retarded(&self, s: SegmentId, x: &T, t: &T) -> (T, T) {
        let k = self.constants(s);
        let to_left = x.divided_by(&k.wave_speed);
        let to_right = k.tau.minus(&to_left);
        (t.minus(&to_left), t.minus(&to_right))
    }

    /// The state at section `x` of segment `s` (`0 <= x <= L`) and time `t`
    /// (`0 <= t <= until`).
    pub fn state_at(&self, s: SegmentId, x: &T, t: &T) -> SectionState<T> {
        let k = self.constants(s);
        let (a, b) = self.retarded(s, x, t);
        let f = self.f_line(s).at(&a).clone();
        let phi = self.phi_line(s).at(&b).clone();
        let (a0, b0) = self.retarded(s, x, &T::zero());
        let id = |v: &T| v.clone();
        let displacement = self
            .f_line(s)
            .integrate(&a0, &a, id)
            .plus(&self.phi_line(s).integrate(&b0, &b, id));
        SectionState {
            velocity: velocity_of(&f, &phi),
            strain: strain_of(&f, &phi, &k.wave_speed),
            force: k.impedance.times(&phi.minus(&f)),
            f,
            phi,
            displacement,
        }
    }

    /// The section `x` of a segment end: `0` at its left end, `L` at its
    /// right.
    pub fn end_section(&self, end: End) -> T {
        match end.side {
            Side::Left => T::zero(),
            Side::Right => self.constants(end.segment).length.clone(),
        }
    }

    /// The state at a segment end.
    pub fn end_state(&self, end: End, t: &T) -> SectionState<T> {
        self.state_at(end.segment, &self.end_section(end), t)
    }
}
