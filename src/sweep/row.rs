//! One sweep point's result as plain data: its parameter values, how its
//! run ended, and the seed's measures (P-000, Impact measures), all exact.

use num_rational::BigRational;

/// How a point's run ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PointStatus {
    /// Solved to the proven end of impact (P-011).
    Proven,
    /// A body rests against a constraint at zero velocity: the impact
    /// never ends.
    NeverEnds,
    /// The horizon or the work budget came first; the measures are those
    /// of the run so far.
    NotProven,
    /// The scene at this point is not valid (e.g. a length `1 - l1 - l2`
    /// that is not positive); no measures.
    Invalid,
}

impl PointStatus {
    /// The status as rows write it.
    pub fn as_str(self) -> &'static str {
        match self {
            PointStatus::Proven => "proven",
            PointStatus::NeverEnds => "never ends",
            PointStatus::NotProven => "not proven",
            PointStatus::Invalid => "invalid",
        }
    }
}

/// Collisions and separations at one unilateral constraint.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ConstraintCounts {
    /// The constraint's name.
    pub name: String,
    /// Its collisions (closings).
    pub collisions: usize,
    /// Its collisions after its first.
    pub repeated: usize,
    /// Its separations (openings).
    pub separations: usize,
}

/// The measures of a solved point (exact).
#[derive(Debug, Clone, PartialEq)]
pub struct PointMeasures {
    /// How far the last run reached.
    pub solved_until: BigRational,
    /// The time the end-of-impact certificate was evaluated at (the last
    /// transition), when one could be.
    pub certified_at: Option<BigRational>,
    /// The first separation of any constraint.
    pub t_i: Option<BigRational>,
    /// Per segment (scene order, by name), the largest `|eps|` up to `T_I`.
    pub eps_i: Option<Vec<(String, Option<BigRational>)>>,
    /// The proven end of impact.
    pub t_ii: Option<BigRational>,
    /// Per segment, the largest `|eps|` up to `T_II`.
    pub eps_ii: Option<Vec<(String, Option<BigRational>)>>,
    /// Per unilateral constraint, in scene order.
    pub constraints: Vec<ConstraintCounts>,
    /// Front arrivals and gap closures of the last run (its work).
    pub events: u64,
}

impl PointMeasures {
    /// Collisions at all constraints.
    pub fn collisions(&self) -> usize {
        self.constraints.iter().map(|c| c.collisions).sum()
    }

    /// Repeated collisions at all constraints (the seed's Table 2 count).
    pub fn repeated(&self) -> usize {
        self.constraints.iter().map(|c| c.repeated).sum()
    }

    /// Separations at all constraints.
    pub fn separations(&self) -> usize {
        self.constraints.iter().map(|c| c.separations).sum()
    }

    /// The largest of the per-segment maxima up to `T_I`.
    pub fn max_eps_i(&self) -> Option<BigRational> {
        max_of(self.eps_i.as_deref())
    }

    /// The largest of the per-segment maxima up to `T_II`.
    pub fn max_eps_ii(&self) -> Option<BigRational> {
        max_of(self.eps_ii.as_deref())
    }
}

fn max_of(eps: Option<&[(String, Option<BigRational>)]>) -> Option<BigRational> {
    eps?.iter().filter_map(|(_, e)| e.clone()).max()
}

/// One point of a sweep.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepRow {
    /// The point's position in the whole grid (0-based; the grid order).
    pub index: usize,
    /// Its parameter values, in parameter order.
    pub values: Vec<BigRational>,
    /// How its run ended.
    pub status: PointStatus,
    /// Why it is invalid, or why its end is not proven.
    pub message: Option<String>,
    /// The measures (`None` for an invalid point).
    pub measures: Option<PointMeasures>,
}
