//! An exact-time priority queue with a deterministic tie order.

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use crate::number::Number;

use super::event::Event;

struct Entry<T> {
    time: T,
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
        other
            .time
            .total_cmp(&self.time)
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
    pub fn new() -> Self {
        EventQueue {
            heap: BinaryHeap::new(),
        }
    }

    pub fn push(&mut self, time: T, event: Event) {
        self.heap.push(Entry { time, event });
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

    pub fn len(&self) -> usize {
        self.heap.len()
    }

    pub fn is_empty(&self) -> bool {
        self.heap.is_empty()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::line::LineId;
    use crate::network::NodeId;
    use num_rational::BigRational;

    #[test]
    fn pops_by_time_then_tie_order() {
        let q = |s: &str| crate::number::parse_exact(s).unwrap();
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
    }
}
