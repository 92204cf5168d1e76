//! Regime maps: a measure over a plane of two parameters, and the
//! boundaries of an integer measure located by exact bisection (P-012).
//!
//! Every value in a map is exact: each grid point and each bisection
//! point is a full exact run ([`super::solve_point`]'s way), and a
//! boundary is an interval `[a, b]` of exact parameter values with the
//! exact measure at both ends.

use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::One;
use rayon::prelude::*;

use crate::number::Number;

use super::row::{PointStatus, SweepRow};
use super::run::{SweepOptions, solve_values};
use super::template::Template;

/// The default work budget of each point of a map (and of each
/// bisection step), that of every run to the end of impact without a
/// horizon: far more than a typical point of the seed's family needs (a
/// median of a few hundred events), while a point near a regime boundary,
/// whose certificate waits long (P-011), stops after seconds instead of
/// running for many minutes and gigabytes. Such a point is drawn as "not
/// proven" and its boundaries are listed unresolved; a larger budget
/// proves it.
pub const MAP_MAX_EVENTS: u64 = crate::engine::TO_THE_END_MAX_EVENTS;

/// The largest number of cells of a map (the x values times the y
/// values): each cell is a full exact run and a rectangle of the SVG, so a
/// million (1000 × 1000, more than a screen shows) already means hours of
/// runs and an SVG of some 100 MB; a larger product is more likely a typo
/// than a plan, and is refused before anything is solved.
pub const MAX_CELLS: usize = 1_000_000;

/// The most halvings a boundary's bisection may take, from a cell's side
/// down to the width. Each halving adds about a bit to the parameter's
/// denominator and the exact runs grow with it (the cost grows like the
/// cube of the halvings: a width of 1e-100, some 330 halvings, took 5 s
/// for six points, 1e-1000 over a minute); 200 halvings narrow a cell
/// 10^60-fold, far past any meaning of the model's numbers.
pub const MAX_HALVINGS: u64 = 200;

/// A width the boundaries cannot be bisected to within [`MAX_HALVINGS`].
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error(
    "takes {needed} halvings of the cells' side {side} along {along}; at most {MAX_HALVINGS} are made: give a width of at least that side / 2^{MAX_HALVINGS}"
)]
pub struct TooNarrow {
    /// The halvings the width takes.
    pub needed: u64,
    /// The axis' parameter.
    pub along: String,
    /// The axis' spacing, exact.
    pub side: String,
}

/// Checks that the boundaries of a map on `x` × `y` can be bisected to
/// `width` within [`MAX_HALVINGS`] along either axis (before anything is
/// solved: a bisection meets the limit only after hours).
pub fn check_width(x: &Axis, y: &Axis, width: &BigRational) -> Result<(), TooNarrow> {
    for axis in [x, y] {
        let side = axis.spacing();
        let needed = halvings(&side, width);
        if needed > MAX_HALVINGS {
            return Err(TooNarrow {
                needed,
                along: axis.name.clone(),
                side: side.exact_text(),
            });
        }
    }
    Ok(())
}

/// The halvings [`bisect`] makes of `span` to reach `width`: the least `h`
/// with `span / 2^h <= width` (`width > 0`).
pub fn halvings(span: &BigRational, width: &BigRational) -> u64 {
    let ratio = span / width;
    // 2^(n - d - 1) < ratio < 2^(n - d + 1) for numerator and denominator
    // of n and d bits: start below and step up, at most three times.
    let (n, d) = (ratio.numer().bits(), ratio.denom().bits());
    let mut h = n.saturating_sub(d + 1);
    while BigRational::from_integer(BigInt::one() << h) < ratio {
        h += 1;
    }
    h
}

/// What colours a map.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Measure {
    /// Collisions after the first, at all constraints (integer).
    RepeatedCollisions,
    /// Collisions at all constraints (integer).
    Collisions,
    /// Separations at all constraints (integer).
    Separations,
    /// The proven end of impact `T_II` (real).
    TII,
    /// The largest `|eps|` of any segment up to `T_II` (real).
    MaxEpsII,
}

impl Measure {
    /// Every measure with its command-line name.
    pub const ALL: [(Measure, &'static str); 5] = [
        (Measure::RepeatedCollisions, "repeated_collisions"),
        (Measure::Collisions, "collisions"),
        (Measure::Separations, "separations"),
        (Measure::TII, "T_II"),
        (Measure::MaxEpsII, "max_eps_II"),
    ];

    /// The command-line name.
    pub fn name(self) -> &'static str {
        Measure::ALL
            .iter()
            .find(|(m, _)| *m == self)
            .map(|(_, n)| *n)
            .expect("every measure is listed")
    }

    /// Whether the measure is a count (its regimes have boundaries).
    pub fn is_integer(self) -> bool {
        matches!(
            self,
            Measure::RepeatedCollisions | Measure::Collisions | Measure::Separations
        )
    }

    /// The measure of a row: `None` for an invalid point, a point whose
    /// end is not proven (its counts are not final), or a real measure
    /// that the run did not reach.
    pub fn of(self, row: &SweepRow) -> Option<BigRational> {
        let m = row.measures.as_ref()?;
        if row.status != PointStatus::Proven {
            return None;
        }
        let count = |n: usize| Some(BigRational::from_integer(n.into()));
        match self {
            Measure::RepeatedCollisions => count(m.repeated()),
            Measure::Collisions => count(m.collisions()),
            Measure::Separations => count(m.separations()),
            Measure::TII => m.t_ii.clone(),
            Measure::MaxEpsII => m.max_eps_ii(),
        }
    }
}

/// One axis of a map: a parameter and its values.
#[derive(Debug, Clone, PartialEq)]
pub struct Axis {
    /// The parameter.
    pub name: String,
    /// `n` values from `lo` to `hi`, both included, evenly spaced.
    pub values: Vec<BigRational>,
}

impl Axis {
    /// `n >= 2` evenly spaced exact values from `lo` to `hi` (`n = 1`:
    /// `lo` alone).
    pub fn evenly(name: &str, lo: &BigRational, hi: &BigRational, n: usize) -> Axis {
        let steps = BigRational::from_integer((n.max(2) - 1).into());
        let step = (hi.clone() - lo.clone()) / steps;
        Axis {
            name: name.to_string(),
            values: (0..n)
                .map(|k| lo.clone() + step.clone() * BigRational::from_integer(k.into()))
                .collect(),
        }
    }
}

impl Axis {
    /// The distance between neighbouring values (0 for one value).
    pub fn spacing(&self) -> BigRational {
        match self.values.as_slice() {
            [a, b, ..] => b - a,
            _ => BigRational::from_integer(0.into()),
        }
    }
}

/// A solved map: the rows of its points, x varying slowest.
#[derive(Debug, Clone)]
pub struct RegimeMap {
    /// The horizontal axis.
    pub x: Axis,
    /// The vertical axis.
    pub y: Axis,
    /// The measure.
    pub measure: Measure,
    /// `values[ix * ny + iy]`: the measure at `(x[ix], y[iy])`.
    pub values: Vec<Option<BigRational>>,
    /// `statuses[ix * ny + iy]`: how that point's run ended (why a value
    /// is missing: invalid geometry, not proven within the budget, or an
    /// impact that never ends).
    pub statuses: Vec<PointStatus>,
}

impl RegimeMap {
    /// The measure at `(ix, iy)`.
    pub fn at(&self, ix: usize, iy: usize) -> Option<&BigRational> {
        self.values[ix * self.y.values.len() + iy].as_ref()
    }

    /// How the run at `(ix, iy)` ended.
    pub fn status(&self, ix: usize, iy: usize) -> PointStatus {
        self.statuses[ix * self.y.values.len() + iy]
    }

    /// How many points ended with `status`.
    pub fn count(&self, status: PointStatus) -> usize {
        self.statuses.iter().filter(|s| **s == status).count()
    }
}

/// A boundary between two regimes of an integer measure, between two
/// points that differ in one parameter (P-012).
#[derive(Debug, Clone, PartialEq)]
pub struct Boundary {
    /// The parameter that varies along the interval.
    pub along: String,
    /// The other axis' parameter and its (fixed) value.
    pub at: (String, BigRational),
    /// The interval's ends, `a < b`, at most the width apart (or the grid
    /// spacing when that is already narrower).
    pub a: BigRational,
    /// See `a`.
    pub b: BigRational,
    /// The measure at `a` (exact; `None`: no value there).
    pub measure_a: Option<BigRational>,
    /// The measure at `b`.
    pub measure_b: Option<BigRational>,
    /// Whether the interval is bisected to the width. `false` when a point
    /// of the pair or of the bisection was not proven within the budget:
    /// the change lies somewhere in `[a, b]`, which is then wider, and a
    /// larger `--max-events` can narrow it.
    pub resolved: bool,
}

/// Solves `template` over the plane of `x` × `y` (every other parameter
/// must have one value: the caller checks), coloured by `measure`.
pub fn solve_map(
    template: &Template,
    x: Axis,
    y: Axis,
    measure: Measure,
    options: &SweepOptions,
    done: &(dyn Fn() + Sync),
) -> RegimeMap {
    let ny = y.values.len();
    let (values, statuses) = (0..x.values.len() * ny)
        .into_par_iter()
        .map(|i| {
            let row = at_point(
                template,
                &x,
                &y,
                &x.values[i / ny],
                &y.values[i % ny],
                options,
            );
            done();
            (measure.of(&row), row.status)
        })
        .unzip();
    RegimeMap {
        x,
        y,
        measure,
        values,
        statuses,
    }
}

/// The row at `x = xv, y = yv`, every other parameter at its one value.
fn at_point(
    template: &Template,
    x: &Axis,
    y: &Axis,
    xv: &BigRational,
    yv: &BigRational,
    options: &SweepOptions,
) -> SweepRow {
    let values: Vec<BigRational> = template
        .parameters
        .iter()
        .map(|p| match p.name.as_str() {
            n if n == x.name => xv.clone(),
            n if n == y.name => yv.clone(),
            _ => p.values[0].clone(),
        })
        .collect();
    solve_values(template, 0, values, options)
}

/// Every boundary of the map's integer measure: each pair of neighbouring
/// grid points whose measures differ, bisected exactly until the interval
/// is at most `width` wide (P-012). A pair with one point not proven
/// within the budget is listed unresolved (that point's regime is unknown,
/// so a change may lie there), and so is a bisection that meets such a
/// point.
pub fn boundaries(
    template: &Template,
    map: &RegimeMap,
    width: &BigRational,
    options: &SweepOptions,
) -> Vec<Boundary> {
    let (nx, ny) = (map.x.values.len(), map.y.values.len());
    let unknown = |ix: usize, iy: usize| map.status(ix, iy) == PointStatus::NotProven;
    let differ = |(ix, iy): (usize, usize), (jx, jy): (usize, usize)| {
        // Between two unknown points nothing more is known than the grey
        // cells show: only the edge of an unknown region is listed.
        match (unknown(ix, iy), unknown(jx, jy)) {
            (false, false) => map.at(ix, iy) != map.at(jx, jy),
            (a, b) => a != b,
        }
    };
    // (varies along x?, ix, iy) of the lower point of each differing pair.
    let mut pairs = Vec::new();
    for ix in 0..nx {
        for iy in 0..ny {
            if ix + 1 < nx && differ((ix, iy), (ix + 1, iy)) {
                pairs.push((true, ix, iy));
            }
            if iy + 1 < ny && differ((ix, iy), (ix, iy + 1)) {
                pairs.push((false, ix, iy));
            }
        }
    }
    pairs
        .par_iter()
        .map(|&(along_x, ix, iy)| {
            let (xv, yv) = (&map.x.values[ix], &map.y.values[iy]);
            let measure_at = |t: &BigRational| {
                let row = if along_x {
                    at_point(template, &map.x, &map.y, t, yv, options)
                } else {
                    at_point(template, &map.x, &map.y, xv, t, options)
                };
                (row.status != PointStatus::NotProven).then(|| map.measure.of(&row))
            };
            let (jx, jy) = if along_x { (ix + 1, iy) } else { (ix, iy + 1) };
            let (a, b) = if along_x {
                (xv.clone(), map.x.values[jx].clone())
            } else {
                (yv.clone(), map.y.values[jy].clone())
            };
            let (ma, mb) = (map.at(ix, iy).cloned(), map.at(jx, jy).cloned());
            let (a, b, measure_a, measure_b, resolved) = if unknown(ix, iy) || unknown(jx, jy) {
                (a, b, ma, mb, false)
            } else {
                bisect(a, b, ma, mb, width, measure_at)
            };
            let (along, fixed) = if along_x {
                (&map.x, (&map.y.name, yv))
            } else {
                (&map.y, (&map.x.name, xv))
            };
            Boundary {
                along: along.name.clone(),
                at: (fixed.0.clone(), fixed.1.clone()),
                a,
                b,
                measure_a,
                measure_b,
                resolved,
            }
        })
        .collect()
}

/// Halves `[a, b]` (measures `ma != mb`) until it is at most `width` wide,
/// keeping a change of the measure inside: the midpoint replaces the end
/// whose measure differs from its own (the `a` end when it equals `ma`).
/// `measure_at` answers `None` where the measure is unknown (a run not
/// proven within its budget): the bisection stops there, `[a, b]` still
/// holds a change, and the last value is `false` (not resolved).
pub fn bisect<M: PartialEq + Clone>(
    mut a: BigRational,
    mut b: BigRational,
    mut ma: M,
    mut mb: M,
    width: &BigRational,
    measure_at: impl Fn(&BigRational) -> Option<M>,
) -> (BigRational, BigRational, M, M, bool) {
    let two = BigRational::from_integer(2.into());
    while (b.clone() - a.clone()) > *width {
        let mid = (a.clone() + b.clone()) / two.clone();
        let Some(m) = measure_at(&mid) else {
            return (a, b, ma, mb, false);
        };
        if m == ma {
            (a, ma) = (mid, m);
        } else {
            (b, mb) = (mid, m);
        }
    }
    (a, b, ma, mb, true)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::number::parse_exact;

    fn q(s: &str) -> BigRational {
        parse_exact(s).unwrap()
    }

    #[test]
    fn bisection_keeps_the_change_inside_and_stops_at_the_width() {
        // A step at 1/3: [0, 1] -> intervals of width <= 1/16 around it.
        let step = |t: &BigRational| Some(*t >= q("1/3"));
        let (a, b, ma, mb, resolved) = bisect(q("0"), q("1"), false, true, &q("1/16"), step);
        assert!(resolved);
        assert!(b.clone() - a.clone() <= q("1/16"));
        assert!(a < q("1/3") && q("1/3") <= b, "[{a}, {b}]");
        assert_eq!((ma, mb), (false, true));
        // Halvings of [0, 1]: 1/2, 1/4, 3/8, 5/16: [5/16, 3/8].
        assert_eq!((a, b), (q("5/16"), q("3/8")));
    }

    #[test]
    fn bisection_stops_unresolved_at_a_point_not_proven() {
        // A step at 1/3, unknown on [1/4, 3/8): halvings 1/2 (true), 1/4
        // (unknown): the interval stays [0, 1/2], not resolved.
        let step = |t: &BigRational| {
            (*t < q("1/4") || *t >= q("3/8") || *t == q("1/2")).then(|| *t >= q("1/3"))
        };
        let (a, b, ma, mb, resolved) = bisect(q("0"), q("1"), false, true, &q("1/16"), step);
        assert!(!resolved);
        assert_eq!((a, b, ma, mb), (q("0"), q("1/2"), false, true));
    }

    /// The halvings match those `bisect` makes: [0, 1] to 1/16 takes 4
    /// (the example above), to 1/17 five, to 1 none.
    #[test]
    fn halvings_are_those_of_the_bisection() {
        assert_eq!(halvings(&q("1"), &q("1/16")), 4);
        assert_eq!(halvings(&q("1"), &q("1/17")), 5);
        assert_eq!(halvings(&q("1"), &q("1")), 0);
        assert_eq!(halvings(&q("1"), &q("2")), 0);
        assert_eq!(halvings(&q("3"), &q("1/1000")), 12);
        let steps = std::cell::Cell::new(0);
        let count = |t: &BigRational| {
            steps.set(steps.get() + 1);
            Some(*t >= q("1/3"))
        };
        bisect(q("0"), q("3"), false, true, &q("1/1000"), count);
        assert_eq!(steps.get(), 12);
    }

    /// A width beyond MAX_HALVINGS of either axis' cell is refused, naming
    /// the axis; exactly MAX_HALVINGS is allowed.
    #[test]
    fn a_width_beyond_max_halvings_is_refused() {
        let x = Axis::evenly("v", &q("-1"), &q("1"), 3);
        let y = Axis::evenly("g", &q("1"), &q("2"), 5);
        let two = BigRational::from_integer(2.into());
        let at_limit = q("1") / num_traits::pow(two, MAX_HALVINGS as usize);
        assert_eq!(check_width(&x, &y, &at_limit), Ok(()));
        let err = check_width(&x, &y, &q("1e-1000")).unwrap_err();
        assert_eq!((err.needed, err.along.as_str()), (3322, "v"));
        assert_eq!(
            err.to_string(),
            "takes 3322 halvings of the cells' side 1 along v; at most 200 are made: give a \
             width of at least that side / 2^200"
        );
        // The y axis' cells (1/4) are the ones too wide for 1e-100.
        let narrow_x = Axis::evenly("v", &q("0"), &q("1e-150"), 2);
        let err = check_width(&narrow_x, &y, &q("1e-100")).unwrap_err();
        assert_eq!((err.needed, err.along.as_str()), (331, "g"));
    }

    #[test]
    fn evenly_spaced_axis_includes_both_ends() {
        let a = Axis::evenly("x", &q("1/4"), &q("4"), 4);
        assert_eq!(a.values, [q("1/4"), q("3/2"), q("11/4"), q("4")]);
    }
}
