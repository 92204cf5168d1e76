//! A delay line: one direction of travel in one segment.
//!
//! A segment of travel time `tau` is a pair of delay lines (P-000, Segments). What a
//! line's near end emits at time `s` reaches its far end at `s + tau`. The
//! line keeps every emission, so its contents at any time — and so the whole
//! wave state of the segment — can be read back from it afterwards.

use crate::network::{End, SegmentId, Side};
use crate::number::Number;
use crate::results::History;

/// `2 s` is the right-going (`f`) line of segment `s`, emitted at its left
/// end; `2 s + 1` the left-going (`phi`) line, emitted at its right end.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct LineId(pub(crate) u32);

impl LineId {
    /// The line leaving a segment end (the wave the end emits).
    pub fn outgoing(end: End) -> LineId {
        LineId(2 * end.segment.0 + u32::from(end.side == Side::Right))
    }

    /// The line arriving at a segment end (the wave incident on it).
    pub fn incoming(end: End) -> LineId {
        LineId(2 * end.segment.0 + u32::from(end.side == Side::Left))
    }

    /// The segment this line belongs to.
    pub fn segment(self) -> SegmentId {
        SegmentId(self.0 / 2)
    }

    /// The end this line arrives at.
    pub fn far_end(self) -> End {
        let side = if self.0.is_multiple_of(2) {
            Side::Right
        } else {
            Side::Left
        };
        End {
            segment: self.segment(),
            side,
        }
    }

    /// The position among all lines, from 0 (two per segment).
    pub fn index(self) -> usize {
        self.0 as usize
    }
}

/// The engine's working view of a line: its history and how much of it has
/// arrived.
#[derive(Debug, Clone)]
pub struct DelayLine<T> {
    pub(crate) history: History<T>,
    /// Emissions `[0, arrived)` have reached the far end.
    pub(crate) arrived: usize,
    /// When the next pending front reaches the far end (its emission time
    /// plus `tau`, as scheduled), with its `f64` approximation.
    pub(crate) next_arrival: Option<(T, f64)>,
}

impl<T: Number> DelayLine<T> {
    /// A line whose whole length carries `initial` at t = 0.
    pub fn new(initial: T) -> Self {
        DelayLine {
            history: History {
                initial,
                emissions: Vec::new(),
            },
            arrived: 0,
            next_arrival: None,
        }
    }

    /// The value now arriving at the far end.
    pub fn incoming(&self) -> &T {
        match self.arrived {
            0 => &self.history.initial,
            k => &self.history.emissions[k - 1].1,
        }
    }

    /// The value the near end is emitting now.
    pub fn outgoing(&self) -> &T {
        self.history
            .emissions
            .last()
            .map_or(&self.history.initial, |(_, v)| v)
    }

    /// Emission time of the next front to arrive, if any is in flight.
    pub fn next_pending(&self) -> Option<&T> {
        self.history.emissions.get(self.arrived).map(|(t, _)| t)
    }

    /// Whether a front emitted earlier is still in flight.
    pub fn has_pending(&self) -> bool {
        self.arrived < self.history.emissions.len()
    }

    /// The near end starts emitting `value` at `time` (a front).
    pub fn emit(&mut self, time: T, value: T) {
        self.history.emissions.push((time, value));
    }

    /// The next pending front reaches the far end.
    pub fn arrive(&mut self) {
        debug_assert!(self.has_pending());
        self.arrived += 1;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn line_ids_pair_ends_with_directions() {
        let s = SegmentId(3);
        let left = End {
            segment: s,
            side: Side::Left,
        };
        let right = End {
            segment: s,
            side: Side::Right,
        };
        assert_eq!(LineId::outgoing(left), LineId::incoming(right));
        assert_eq!(LineId::outgoing(right), LineId::incoming(left));
        assert_eq!(LineId::outgoing(left).far_end(), right);
        assert_eq!(LineId::outgoing(right).far_end(), left);
    }
}
