//! An exact-time priority queue with a deterministic tie order.

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use crate::number::{Number, order_by_approx};

use super::event::Event;

struct Entry<T> {
    time: T,
    /// `time` rounded to `f64`, to settle most comparisons without exact
    /// arithmetic.
    approx: f64,
    event: Event,
}

impl<T: Number> PartialEq for Entry<T> {
    fn eq(&self, other: &Self) -> bool {
        self.cmp(other) == Ordering::Equal
    }
}
impl<T: Number> Eq for Entry<T> {}
impl<T: Number> PartialOrd for Entry<T> {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}
impl<T: Number> Ord for Entry<T> {
    /// Reversed, so that the max-heap pops the earliest time first, and for
    /// equal times the smallest event.
    fn cmp(&self, other: &Self) -> Ordering {
        order_by_approx(&other.time, other.approx, &self.time, self.approx)
            .then_with(|| other.event.cmp(&self.event))
    }
}

/// Events ordered by exact time, then by [`Event`]'s order.
pub struct EventQueue<T> {
    heap: BinaryHeap<Entry<T>>,
}

impl<T: Number> Default for EventQueue<T> {
    fn default() -> Self {
        Self::new()
    }
}

impl<T: Number> EventQueue<T> {
    /// An empty queue.
    pub fn new() -> Self {
        EventQueue {
            heap: BinaryHeap::new(),
        }
    }

    /// Schedules `event` at `time`.
    pub fn push(&mut self, time: T, event: Event) {
        let approx = time.to_f64();
        self.heap.push(Entry {
            time,
            approx,
            event,
        });
    }

    /// The earliest time in the queue.
    pub fn next_time(&self) -> Option<&T> {
        self.heap.peek().map(|e| &e.time)
    }

    /// Pops the next event if it happens at the instant `time` (exactly, for
    /// exact numbers; see [`Number::coincides`]).
    pub fn pop_at(&mut self, time: &T) -> Option<Event> {
        if self.heap.peek()?.time.coincides(time) {
            self.heap.pop().map(|e| e.event)
        } else {
            None
        }
    }

    /// How many events are scheduled.
    pub fn len(&self) -> usize {
        self.heap.len()
    }

    /// Whether no event is scheduled.
    pub fn is_empty(&self) -> bool {
        self.heap.is_empty()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::line::LineId;
    use crate::network::NodeId;
    use crate::number::q;
    use num_rational::BigRational;

    /// The approximate shortcut never changes the exact order: times closer
    /// than the shortcut's threshold are compared exactly.
    #[test]
    fn approximate_shortcut_keeps_the_exact_order() {
        let times = [
            "1e-320",
            "1.1e-320",
            "1e-400",
            "1/3",
            "333333333333333333/1000000000000000000",
            "1/3",
            "0",
            "10000000000000000000001/10000000000000000000000",
            "1",
        ];
        for a in times {
            for b in times {
                let (x, y) = (q(a), q(b));
                assert_eq!(
                    order_by_approx(&x, x.to_f64(), &y, y.to_f64()),
                    x.cmp(&y),
                    "{a} vs {b}"
                );
            }
        }
    }

    #[test]
    fn pops_by_time_then_tie_order() {
        let mut queue: EventQueue<BigRational> = EventQueue::new();
        queue.push(
            q("1/3"),
            Event::GapClosure {
                node: NodeId(0),
                generation: 0,
            },
        );
        queue.push(q("1/3"), Event::Arrival { line: LineId(5) });
        queue.push(q("1/4"), Event::Arrival { line: LineId(9) });
        queue.push(q("1/3"), Event::Arrival { line: LineId(2) });
        // Four scheduled, none popped yet.
        assert_eq!((queue.len(), queue.is_empty()), (4, false));
        let t = queue.next_time().unwrap().clone();
        assert_eq!(t, q("1/4"));
        assert_eq!(queue.pop_at(&t), Some(Event::Arrival { line: LineId(9) }));
        assert_eq!(queue.pop_at(&t), None);
        let t = queue.next_time().unwrap().clone();
        let order: Vec<Event> = std::iter::from_fn(|| queue.pop_at(&t)).collect();
        assert_eq!(
            order,
            vec![
                Event::Arrival { line: LineId(2) },
                Event::Arrival { line: LineId(5) },
                Event::GapClosure {
                    node: NodeId(0),
                    generation: 0
                },
            ]
        );
        assert_eq!((queue.len(), queue.is_empty()), (0, true));
    }
}
