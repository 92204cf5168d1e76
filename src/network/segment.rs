//! A segment: a uniform piece of rod, and the quantities P-000 derives
//! from it.

use num_rational::BigRational;
use num_traits::{One, Zero};

use super::problem::{Item, Problem};

/// A uniform piece of rod. All values are exact and, once in a
/// [`Network`](super::Network), `length`, `area`, `modulus` and `wave_speed`
/// are > 0.
#[derive(Debug, Clone, PartialEq)]
pub struct Segment {
    /// Unique among the segments.
    pub name: String,
    /// Length `L`.
    pub length: BigRational,
    /// Cross-section area `A`.
    pub area: BigRational,
    /// Young's modulus `E`.
    pub modulus: BigRational,
    /// Wave speed `c`.
    pub wave_speed: BigRational,
    /// Initial uniform particle velocity.
    pub velocity: BigRational,
    /// Initial uniform strain (compression < 0). Any value is accepted: the
    /// model is linear (P-000, Segments), so -1 or less is solved too.
    pub strain: BigRational,
}

impl Segment {
    /// A segment at rest with `E = c = 1`.
    ///
    /// ```
    /// use exactwave::network::Segment;
    /// use exactwave::number::parse_exact;
    /// let s = Segment::new("rod1", parse_exact("0.2").unwrap(), parse_exact("9").unwrap());
    /// assert_eq!(s.impedance().to_string(), "9");
    /// assert_eq!(s.travel_time().to_string(), "1/5");
    /// ```
    pub fn new(name: impl Into<String>, length: BigRational, area: BigRational) -> Self {
        Segment {
            name: name.into(),
            length,
            area,
            modulus: BigRational::one(),
            wave_speed: BigRational::one(),
            velocity: BigRational::zero(),
            strain: BigRational::zero(),
        }
    }

    /// Builder-style initial velocity.
    pub fn with_velocity(mut self, v: BigRational) -> Self {
        self.velocity = v;
        self
    }

    /// Builder-style initial strain.
    pub fn with_strain(mut self, eps: BigRational) -> Self {
        self.strain = eps;
        self
    }

    /// Builder-style material: Young's modulus and wave speed.
    pub fn with_material(mut self, modulus: BigRational, wave_speed: BigRational) -> Self {
        self.modulus = modulus;
        self.wave_speed = wave_speed;
        self
    }

    /// `Z = E A / c`.
    pub fn impedance(&self) -> BigRational {
        &self.modulus * &self.area / &self.wave_speed
    }

    /// `tau = L / c`.
    pub fn travel_time(&self) -> BigRational {
        &self.length / &self.wave_speed
    }

    /// Mass per unit length `rho A = E A / c^2 = Z / c`.
    pub fn mass_per_length(&self) -> BigRational {
        self.impedance() / &self.wave_speed
    }

    /// Initial right-going wave `f = (v - c eps) / 2`.
    pub fn initial_f(&self) -> BigRational {
        (&self.velocity - &self.wave_speed * &self.strain) / BigRational::from_integer(2.into())
    }

    /// Initial left-going wave `phi = (v + c eps) / 2`.
    pub fn initial_phi(&self) -> BigRational {
        (&self.velocity + &self.wave_speed * &self.strain) / BigRational::from_integer(2.into())
    }

    /// Problems with the values themselves (each positive quantity > 0).
    pub(crate) fn problems(&self, item: &Item) -> Vec<Problem> {
        let positive = [
            ("length", &self.length),
            ("area", &self.area),
            ("modulus", &self.modulus),
            ("wave_speed", &self.wave_speed),
        ];
        positive
            .into_iter()
            .filter(|(_, v)| **v <= BigRational::zero())
            .map(|(field, v)| {
                Problem::new(item.clone(), Some(field), format!("must be > 0, got {v}"))
            })
            .collect()
    }
}
