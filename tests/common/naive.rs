//! A second, independent, deliberately naive exact method.
//!
//! It shares nothing with the engine but the validated [`Network`] (the
//! input) and `BigRational`: no delay-line, queue, junction or results code.
//!
//! Time is cut into steps of one exact length `h` that divides every travel
//! time and the horizon. A segment of travel time `n h` is two shift
//! registers of `n` cells: what an end emits during `[k h, (k+1) h)` comes
//! out at the far end during `[(k+n) h, (k+n+1) h)`. At every grid instant
//! `k h`, every node applies P-000's rules to the cells now arriving (all
//! arrivals of the instant are therefore applied before any decision) and
//! fills the cell it emits. An open constraint's gap is integrated exactly,
//! one step at a time.
//!
//! This is exact only if every event falls on the grid. Fronts can only be
//! emitted at grid instants, so the only way off the grid is a gap closing
//! strictly inside a step; when that happens the run restarts with
//! `h = gcd(h, closing time)` (a rational gcd), until no closing falls
//! inside a step. A run whose grid would need more than `budget` cell
//! updates gives up with [`NaiveError::TooFine`].

use exactwave::network::{Network, Segment, Side};
use exactwave::number::BigRational;
use exactwave::results::TransitionKind;
use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{Signed, ToPrimitive, Zero};

use super::rules::{self, ConstraintState, two};

/// Everything the naive method computed.
#[derive(Debug, Clone)]
pub struct NaiveSolution {
    /// The final grid step.
    pub h: BigRational,
    /// `until = steps * h`.
    pub steps: usize,
    /// Cells per segment: `tau = cells * h`.
    pub cells: Vec<usize>,
    /// Per segment, the right-going values emitted by its left end: index
    /// `j < cells` is the initial content, index `cells + k` the value
    /// emitted during `[k h, (k+1) h)`, for `k = 0..=steps`.
    pub f: Vec<Vec<BigRational>>,
    /// Likewise for the left-going values emitted by the right end.
    pub phi: Vec<Vec<BigRational>>,
    /// `(time, constraint name, kind)` for every collision and separation.
    pub transitions: Vec<(BigRational, String, TransitionKind)>,
    /// Per segment, max |strain| and max |velocity| over the state cells of
    /// positive area in `0 < t < until` (`None` when `until = 0`).
    pub max_abs_strain: Vec<Option<BigRational>>,
    pub max_abs_velocity: Vec<Option<BigRational>>,
}

impl NaiveSolution {
    /// The value a line emitted at grid instant `k` (and until `k + 1`).
    pub fn emitted<'a>(
        &self,
        values: &'a [BigRational],
        cells: usize,
        k: usize,
    ) -> &'a BigRational {
        &values[cells + k]
    }
}

#[derive(Debug, Clone, PartialEq)]
pub enum NaiveError {
    /// The grid needed is finer than the budget allows.
    TooFine { h: BigRational, work: u128 },
}

fn rational_gcd(a: &BigRational, b: &BigRational) -> BigRational {
    if a.is_zero() {
        return b.abs();
    }
    if b.is_zero() {
        return a.abs();
    }
    // gcd(p/q, r/s) = gcd(p, r) / lcm(q, s) for fractions in lowest terms.
    let n = a.numer().gcd(b.numer());
    let d = a.denom().lcm(b.denom());
    BigRational::new(n, d)
}

/// A segment's initial waves `(f, phi) = ((v - c eps) / 2, (v + c eps) / 2)`.
pub fn initial_waves(s: &Segment) -> (BigRational, BigRational) {
    (
        (&s.velocity - &s.wave_speed * &s.strain) / two(),
        (&s.velocity + &s.wave_speed * &s.strain) / two(),
    )
}

/// Every segment's impedance `Z = E A / c`, in network order.
pub fn impedances(network: &Network) -> Vec<BigRational> {
    network
        .segments()
        .map(|(_, s)| &s.modulus * &s.area / &s.wave_speed)
        .collect()
}

/// Per node (by index): the state of a contact or barrier, open with its
/// initial gap; `None` for other kinds.
pub fn constraint_states(network: &Network) -> Vec<Option<ConstraintState>> {
    network
        .nodes()
        .map(|(_, n)| n.kind.gap().map(ConstraintState::new))
        .collect()
}

/// The rational gcd of travel times: the coarsest step they are all
/// multiples of.
pub fn travel_time_step(network: &Network, start: &BigRational) -> BigRational {
    let h = network.segments().fold(start.clone(), |h, (_, s)| {
        rational_gcd(&h, &(&s.length / &s.wave_speed))
    });
    // A prescribed history's steps happen on the grid too.
    network.nodes().fold(h, |h, (_, n)| {
        n.kind
            .history()
            .unwrap_or_default()
            .iter()
            .filter(|step| step.time.is_positive())
            .fold(h, |h, step| rational_gcd(&h, &step.time))
    })
}

/// One grid run: `Ok` when every event was on the grid, `Err(t)` with a
/// closing instant strictly inside a step.
enum Attempt {
    Done(NaiveSolution),
    OffGrid(BigRational),
}

/// Solves `network` up to `until` on a grid fine enough for every event.
pub fn solve_naive(
    network: &Network,
    until: &BigRational,
    budget: usize,
) -> Result<NaiveSolution, NaiveError> {
    let mut h = travel_time_step(network, until);
    loop {
        let steps = (until / &h).to_integer();
        let cells: BigInt = network
            .segments()
            .map(|(_, s)| (&s.length / &s.wave_speed / &h).to_integer())
            .sum();
        let lines = BigInt::from(network.segment_count() + network.node_count());
        let work = (&steps + 1u32) * lines + cells;
        let work = work.to_u128().unwrap_or(u128::MAX);
        if work > budget as u128 {
            return Err(NaiveError::TooFine { h, work });
        }
        match attempt(network, until, &h) {
            Attempt::Done(sol) => return Ok(sol),
            Attempt::OffGrid(t) => {
                let finer = rational_gcd(&h, &t);
                assert!(finer < h, "a closing off the grid must refine it");
                h = finer;
            }
        }
    }
}

fn attempt(network: &Network, until: &BigRational, h: &BigRational) -> Attempt {
    let steps = (until / h).to_integer().to_usize().expect("steps fit");
    let nseg = network.segment_count();
    let mut cells = Vec::with_capacity(nseg);
    let mut f: Vec<Vec<BigRational>> = Vec::with_capacity(nseg);
    let mut phi: Vec<Vec<BigRational>> = Vec::with_capacity(nseg);
    for (_, s) in network.segments() {
        let n = (&s.length / &s.wave_speed / h)
            .to_integer()
            .to_usize()
            .expect("cells fit");
        assert!(n >= 1);
        cells.push(n);
        let (f0, phi0) = initial_waves(s);
        let mut fv = Vec::with_capacity(n + steps + 1);
        let mut pv = Vec::with_capacity(n + steps + 1);
        fv.resize(n, f0);
        pv.resize(n, phi0);
        f.push(fv);
        phi.push(pv);
    }
    let z = impedances(network);
    let mut constraints = constraint_states(network);
    let mut transitions = Vec::new();

    for k in 0..=steps {
        let t = h * BigRational::from_integer(BigInt::from(k));
        // Every node decides from the cells arriving now; emissions go to a
        // separate buffer so that no node sees another's output of this instant.
        let mut emit_f: Vec<Option<BigRational>> = vec![None; nseg];
        let mut emit_phi: Vec<Option<BigRational>> = vec![None; nseg];
        for (id, node) in network.nodes() {
            let (w, zs) = rules::incoming(node, &z, |s, side| match side {
                Side::Right => f[s][k].clone(),
                Side::Left => phi[s][k].clone(),
            });
            let c = constraints[id.index()].as_mut();
            let (out, transition) = rules::decide(node, &w, &zs, c, &t);
            if let Some(kind) = transition {
                transitions.push((t.clone(), node.name.clone(), kind));
            }
            if let Some(c) = &constraints[id.index()] {
                // A closing strictly inside the coming step is off the grid.
                if let Some(tc) = c.closing_time().filter(|tc| k < steps && *tc < &t + h) {
                    return Attempt::OffGrid(tc);
                }
            }
            for (e, o) in node.ends.iter().zip(out) {
                let s = e.segment.index();
                match e.side {
                    Side::Left => emit_f[s] = Some(o),
                    Side::Right => emit_phi[s] = Some(o),
                }
            }
        }
        for s in 0..nseg {
            f[s].push(emit_f[s].take().expect("every left end emits"));
            phi[s].push(emit_phi[s].take().expect("every right end emits"));
        }
    }

    // Maxima over the state cells: f slot a (emitted during [a h, (a+1) h),
    // a >= -n the initial content) meets phi slot b in a cell of positive
    // area inside 0 < x < L, 0 < t < until exactly when |b - a| <= n and
    // -n <= a + b + 1 <= 2 steps - n. For each a the admissible b form a
    // range, so the largest |phi - f| and |phi + f| come from the range's
    // largest and smallest phi (range queries on a sparse table).
    let mut max_abs_strain = Vec::with_capacity(nseg);
    let mut max_abs_velocity = Vec::with_capacity(nseg);
    for (id, s) in network.segments() {
        let i = id.index();
        let n = cells[i] as i64;
        let k = steps as i64;
        let table = RangeTable::new(&phi[i][..(n + k) as usize]);
        let mut me: Option<BigRational> = None;
        let mut mv: Option<BigRational> = None;
        for a in -n..k {
            let lo = (a - n).max(-n - 1 - a).max(-n);
            let hi = (a + n).min(k - 1).min(2 * k - n - 1 - a);
            if lo > hi {
                continue;
            }
            let (pmin, pmax) = table.min_max((lo + n) as usize, (hi + n) as usize);
            let fv = &f[i][(a + n) as usize];
            let e = (pmax - fv).max(fv - pmin) / &s.wave_speed;
            let v = (pmax + fv).max(-(pmin + fv));
            if me.as_ref().is_none_or(|m| e > *m) {
                me = Some(e);
            }
            if mv.as_ref().is_none_or(|m| v > *m) {
                mv = Some(v);
            }
        }
        max_abs_strain.push(me);
        max_abs_velocity.push(mv);
    }
    Attempt::Done(NaiveSolution {
        h: h.clone(),
        steps,
        cells,
        f,
        phi,
        transitions,
        max_abs_strain,
        max_abs_velocity,
    })
}

/// Range minimum and maximum over a fixed slice (a sparse table).
struct RangeTable {
    min: Vec<Vec<BigRational>>,
    max: Vec<Vec<BigRational>>,
}

impl RangeTable {
    fn new(values: &[BigRational]) -> Self {
        let mut min = vec![values.to_vec()];
        let mut max = vec![values.to_vec()];
        let mut width = 1;
        while 2 * width <= values.len() {
            let (pmin, pmax) = (min.last().expect("a level"), max.last().expect("a level"));
            let count = values.len() + 1 - 2 * width;
            let nmin = (0..count)
                .map(|j| pmin[j].clone().min(pmin[j + width].clone()))
                .collect();
            let nmax = (0..count)
                .map(|j| pmax[j].clone().max(pmax[j + width].clone()))
                .collect();
            min.push(nmin);
            max.push(nmax);
            width *= 2;
        }
        RangeTable { min, max }
    }

    /// Smallest and largest value in `lo..=hi`.
    fn min_max(&self, lo: usize, hi: usize) -> (&BigRational, &BigRational) {
        let len = hi - lo + 1;
        let level = (usize::BITS - 1 - len.leading_zeros()) as usize;
        let other = hi + 1 - (1 << level);
        let mn = &self.min[level];
        let mx = &self.max[level];
        (
            std::cmp::min(&mn[lo], &mn[other]),
            std::cmp::max(&mx[lo], &mx[other]),
        )
    }
}
