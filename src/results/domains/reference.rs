//! The slow reference: every pair of pieces tested one by one.
//!
//! Kept, deliberately plain, to check the indexed domains and the range
//! extremes against (P-009): it visits `O(n_f · window)` pairs and builds a
//! polygon for every new maximum.

use std::cmp::Ordering;

use crate::network::SegmentId;
use crate::number::Number;

use super::super::{Solution, strain_of, velocity_of};
use super::cells::{Cell, before, pieces};
use super::{Domain, Extreme, SegmentExtremes};

impl<T: Number> Solution<T> {
    /// Calls `visit` for every pair of pieces whose bands meet in a region of
    /// positive area of the strip, in right-going then left-going order,
    /// testing the pairs of a sliding window one by one.
    fn for_each_cell_by_enumeration(&self, s: SegmentId, mut visit: impl FnMut(Cell<'_, T>)) {
        if !self.until.is_positive() {
            return; // the strip has no area
        }
        let tau = &self.constants(s).tau;
        let lo = T::zero().minus(tau);
        let hi = self.until.clone();
        let f_pieces = pieces(self.f_line(s), &lo, &hi);
        let phi_pieces = pieces(self.phi_line(s), &lo, &hi);
        let top = self.strip_top(s, &self.until);
        let mut first = 0;
        for (i, (a1, a2, f)) in f_pieces.iter().enumerate() {
            if !before::<T>(a1, a2) {
                continue;
            }
            let low = a1.minus(tau);
            while first < phi_pieces.len() && !before::<T>(&low, &phi_pieces[first].1) {
                first += 1;
            }
            let high = a2.plus(tau);
            for (j, (b1, b2, phi)) in phi_pieces.iter().enumerate().skip(first) {
                if !before::<T>(b1, &high) {
                    break;
                }
                if !before::<T>(b1, b2)
                    || !before::<T>(&low, b2)
                    || !before::<T>(&a1.plus(b1), &top)
                    || !before::<T>(&lo, &a2.plus(b2))
                {
                    continue;
                }
                visit(Cell {
                    f_piece: i,
                    phi_piece: j,
                    f,
                    phi,
                    xi: (a1, a2),
                    eta: (b1, b2),
                    inside: None,
                });
            }
        }
    }

    /// [`domains`](Self::domains) by testing every pair of pieces: the slow
    /// reference the indexed listing is checked against.
    pub fn domains_by_enumeration(&self, s: SegmentId) -> Vec<Domain<T>> {
        let mut out = Vec::new();
        let top = self.strip_top(s, &self.until);
        self.for_each_cell_by_enumeration(s, |cell| out.push(self.domain_of(s, &cell, &top)));
        out
    }

    /// [`extremes`](Self::extremes) by visiting every domain: the slow
    /// reference the range queries are checked against. Each maximum is
    /// the first domain in [`domains`](Self::domains) order that reaches it.
    pub fn extremes_by_enumeration(&self, s: SegmentId) -> SegmentExtremes<T> {
        let c = &self.constants(s).wave_speed;
        let mut strain: Option<Extreme<T>> = None;
        let mut velocity: Option<Extreme<T>> = None;
        let top = self.strip_top(s, &self.until);
        self.for_each_cell_by_enumeration(s, |cell| {
            let e = strain_of(cell.f, cell.phi, c).abs();
            let v = velocity_of(cell.f, cell.phi).abs();
            if strain
                .as_ref()
                .is_none_or(|m| e.total_cmp(&m.value) == Ordering::Greater)
            {
                strain = Some(Extreme {
                    value: e,
                    domain: self.domain_of(s, &cell, &top),
                });
            }
            if velocity
                .as_ref()
                .is_none_or(|m| v.total_cmp(&m.value) == Ordering::Greater)
            {
                velocity = Some(Extreme {
                    value: v,
                    domain: self.domain_of(s, &cell, &top),
                });
            }
        });
        SegmentExtremes {
            segment: s,
            max_abs_strain: strain,
            max_abs_velocity: velocity,
        }
    }
}
