//! Whether a number backend can run on a network: every input value and
//! every constant derived from the inputs must be one it represents
//! ([`Number::check_representable`]), and every segment's length and
//! travel time one it tells from zero ([`Number::check_resolved`]),
//! checked before a run so that an inexact backend never overflows to
//! infinity, underflows to zero of a nonzero input, or takes a segment for
//! a point, in silence.

use num_rational::BigRational;

use super::problem::shown_name;
use super::{Item, Network, Problem};
use crate::number::Number;

/// A problem naming `item` and `field` when backend `T` cannot represent
/// `value`.
pub fn unrepresentable_value<T: Number>(
    item: &Item,
    field: Option<&str>,
    value: &BigRational,
) -> Option<Problem> {
    T::check_representable(value)
        .err()
        .map(|why| Problem::new(item.clone(), field, why.to_string()))
}

impl Network {
    /// Every segment value, derived segment constant, gap, damping and
    /// history value that backend `T` cannot represent, and every
    /// segment's length or travel time it takes for zero, each naming its
    /// item and field (the horizon is the caller's: it may come from the
    /// scene or an option).
    ///
    /// ```
    /// use exactwave::scene::Scene;
    /// let scene = Scene::from_toml_str(r#"
    ///     [[segment]]
    ///     name = "rod"
    ///     length = "1"
    ///     area = "1e400"
    ///     [[node]]
    ///     name = "a"
    ///     kind = "free"
    ///     ends = ["rod.left"]
    ///     [[node]]
    ///     name = "b"
    ///     kind = "free"
    ///     ends = ["rod.right"]
    /// "#, "inline").unwrap();
    /// assert!(scene.network.unrepresentable::<exactwave::number::BigRational>().is_empty());
    /// let problems = scene.network.unrepresentable::<f64>();
    /// let fields: Vec<_> = problems.iter().map(|p| p.field.clone().unwrap()).collect();
    /// // The area itself, and the constants the engine derives from it.
    /// assert_eq!(fields, ["area", "impedance (E A / c)", "mass per length (E A / c^2)"]);
    /// assert!(problems[0].to_string().starts_with(
    ///     r#"segment "rod": area is too large for the f64 backend: about 1e400"#));
    /// ```
    pub fn unrepresentable<T: Number>(&self) -> Vec<Problem> {
        let mut problems = Vec::new();
        if T::EXACT {
            // An exact backend takes every rational: nothing to derive.
            return problems;
        }
        for (_, s) in self.segments() {
            let item = Item::Segment(shown_name(&s.name));
            // Each value, and whether it is a distance between the two ends
            // or the time a front takes between them, which the backend
            // must also tell from zero ([`Number::check_resolved`]).
            let values = [
                ("length", s.length.clone(), true),
                ("area", s.area.clone(), false),
                ("modulus", s.modulus.clone(), false),
                ("wave_speed", s.wave_speed.clone(), false),
                ("velocity", s.velocity.clone(), false),
                ("strain", s.strain.clone(), false),
                ("impedance (E A / c)", s.impedance(), false),
                ("travel time (L / c)", s.travel_time(), true),
                ("mass per length (E A / c^2)", s.mass_per_length(), false),
                ("initial f ((v - c strain) / 2)", s.initial_f(), false),
                ("initial phi ((v + c strain) / 2)", s.initial_phi(), false),
            ];
            for (field, v, resolved) in &values {
                match unrepresentable_value::<T>(&item, Some(field), v) {
                    Some(problem) => problems.push(problem),
                    // Represented, but a distance or a time span the backend
                    // may take for zero (P-010-range).
                    None if *resolved => problems.extend(
                        T::check_resolved(v)
                            .err()
                            .map(|why| Problem::new(item.clone(), Some(field), why.to_string())),
                    ),
                    None => {}
                }
            }
        }
        for (_, n) in self.nodes() {
            let item = Item::Node(shown_name(&n.name));
            if let Some(gap) = n.kind.gap() {
                problems.extend(unrepresentable_value::<T>(&item, Some("gap"), gap));
            }
            if let super::NodeKind::Dashpot { damping } = &n.kind {
                problems.extend(unrepresentable_value::<T>(&item, Some("damping"), damping));
            }
            for step in n.kind.history().unwrap_or_default() {
                for v in [&step.time, &step.value] {
                    problems.extend(unrepresentable_value::<T>(&item, Some("history"), v));
                }
            }
        }
        problems
    }
}
