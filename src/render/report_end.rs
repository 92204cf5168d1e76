//! The report's end-of-impact certificate and impact measures (P-011,
//! P-000 "Impact measures"): rows read off a solution, its certificate and
//! its [`ImpactMeasures`].

use serde::Serialize;

use crate::number::Number;
use crate::results::{EndOfImpact, Extreme, ImpactMeasures, Solution, Verdict};

use super::report::Exact;

/// Whether the run proves the end of impact, and from when each constraint
/// is certified open.
#[derive(Debug, Clone, Serialize)]
pub struct EndOfImpactRow {
    /// `"proven"`, `"never ends"` (a body rests against a constraint at
    /// zero velocity) or `"not proven"`.
    pub outcome: &'static str,
    /// Whether the end of impact is proven.
    pub proven: bool,
    /// The end of impact (the last separation) when proven, as `T_II`:
    /// `None` also when proven with no transition at all (no impact).
    pub end: Option<Exact>,
    /// When not proven: the time up to which the run looked.
    pub not_proven_by: Option<Exact>,
    /// Why not proven, when a reason is known (the work budget, a
    /// constraint closed at the end of the run).
    pub reason: Option<String>,
    /// The instant the certificate was evaluated (the last transition).
    pub certified_at: Option<Exact>,
    /// Per unilateral constraint, in scene order.
    pub constraints: Vec<CertificateRow>,
}

/// One constraint's certificate.
#[derive(Debug, Clone, Serialize)]
pub struct CertificateRow {
    /// The constraint's name.
    pub constraint: String,
    /// `"open from"`, `"closed"`, `"approaching"`, `"stalled"` (the rigid
    /// gap does not grow past the vibration bounds) or `"resting"`.
    pub verdict: &'static str,
    /// Certified open from this time on.
    pub open_from: Option<Exact>,
    /// The gap of the bodies' rigid motions at `certified_at`.
    pub rigid_gap: Exact,
    /// Its rate of growth after `certified_at`.
    pub opening_rate: Exact,
    /// `B^2` of the body at each of its ends.
    pub vibration_bound_squared: Vec<Exact>,
}

impl EndOfImpactRow {
    /// The certificate of `sol` (at its last transition); `budget` is the
    /// work-budget message when the run stopped on it.
    pub fn of<T: Number>(sol: &Solution<T>, budget: Option<&str>) -> Self {
        Self::of_end(sol, &sol.end_of_impact(), budget)
    }

    /// [`of`](Self::of), with the certificate already evaluated.
    pub fn of_end<T: Number>(
        sol: &Solution<T>,
        end: &EndOfImpact<T>,
        budget: Option<&str>,
    ) -> Self {
        let net = &sol.network;
        let never = end.never();
        let outcome = end.outcome().as_str();
        let constraints = end
            .certificate
            .as_ref()
            .map(|c| {
                c.constraints
                    .iter()
                    .map(|c| CertificateRow {
                        constraint: net.node(c.node).name.clone(),
                        verdict: match c.verdict {
                            Verdict::OpenFrom { .. } => "open from",
                            Verdict::Closed => "closed",
                            Verdict::Approaching => "approaching",
                            Verdict::Stalled => "stalled",
                            Verdict::Resting => "resting",
                        },
                        open_from: match &c.verdict {
                            Verdict::OpenFrom { from } => Some(Exact::of(from)),
                            _ => None,
                        },
                        rigid_gap: Exact::of(&c.rigid_gap),
                        opening_rate: Exact::of(&c.opening_rate),
                        vibration_bound_squared: c
                            .vibration_squared
                            .iter()
                            .map(Exact::of)
                            .collect(),
                    })
                    .collect()
            })
            .unwrap_or_default();
        let reason = if end.proven || never {
            None
        } else if let Some(b) = budget {
            Some(b.to_string())
        } else if end.certificate.is_none() && sol.closed_at_until() {
            Some("a constraint is closed at the end of the run".to_string())
        } else if end.certificate.is_none() {
            Some(
                "the certificate (P-011) needs freely moving bodies, and a dashpot or a \
                 prescribed load acts on a body while every constraint is open"
                    .to_string(),
            )
        } else {
            Some("not every constraint is certified open by the end of the run".to_string())
        };
        EndOfImpactRow {
            outcome,
            proven: end.proven,
            // The measures' `T_II`: none when nothing ever closed.
            end: end.t_ii().as_ref().map(Exact::of),
            not_proven_by: (!end.proven).then(|| Exact::of(&sol.until)),
            reason,
            certified_at: end.certificate.as_ref().map(|c| Exact::of(&c.at)),
            constraints,
        }
    }
}

/// The seed paper's measures (its Table 2 and Fig. 6).
#[derive(Debug, Clone, Serialize)]
pub struct MeasuresRow {
    /// The first separation of any constraint.
    #[serde(rename = "T_I")]
    pub t_i: Option<Exact>,
    /// Per segment, the largest |strain| over domains in `0 < t < T_I`.
    #[serde(rename = "eps_I")]
    pub eps_i: Option<Vec<SegmentStrain>>,
    /// The proven end of impact.
    #[serde(rename = "T_II")]
    pub t_ii: Option<Exact>,
    /// Per segment, the largest |strain| over domains in `0 < t < T_II`.
    #[serde(rename = "eps_II")]
    pub eps_ii: Option<Vec<SegmentStrain>>,
    /// Per constraint, its collisions after the first.
    pub repeated_collisions: Vec<RepeatedRow>,
    /// Repeated collisions of all constraints together.
    pub repeated_collisions_total: usize,
}

/// A segment's largest |strain| over an interval.
#[derive(Debug, Clone, Serialize)]
pub struct SegmentStrain {
    /// The segment's name.
    pub segment: String,
    /// Its largest |strain| over the domains of the span (`None` when the span is empty).
    pub max_abs_strain: Option<Exact>,
}

/// A constraint's repeated collisions.
#[derive(Debug, Clone, Serialize)]
pub struct RepeatedRow {
    /// The constraint's name.
    pub constraint: String,
    /// Its collisions after the first.
    pub count: usize,
}

impl MeasuresRow {
    /// The rows of a solution's impact measures.
    /// The measures of `sol`, whose end of impact is `end`: the strain
    /// maxima up to `T_I` and `T_II` are read off the solution's histories
    /// (no new solve, no copy), or off `until_strains`, each segment's
    /// largest `|eps|` over the whole run with a domain reaching it, where
    /// that decides them ([`ImpactMeasures::of_knowing`]; `&[]` when not at
    /// hand).
    pub fn read<T: Number>(
        sol: &Solution<T>,
        end: &EndOfImpact<T>,
        until_strains: &[Option<Extreme<T>>],
    ) -> Self {
        Self::of(sol, &ImpactMeasures::of_knowing(sol, end, until_strains))
    }

    /// The rows of measures already computed.
    pub fn of<T: Number>(sol: &Solution<T>, m: &ImpactMeasures<T>) -> Self {
        let net = &sol.network;
        let strains = |v: &Option<Vec<Option<T>>>| {
            v.as_ref().map(|v| {
                net.segments()
                    .zip(v)
                    .map(|((_, s), e)| SegmentStrain {
                        segment: s.name.clone(),
                        max_abs_strain: e.as_ref().map(Exact::of),
                    })
                    .collect()
            })
        };
        MeasuresRow {
            t_i: m.t_i.as_ref().map(Exact::of),
            eps_i: strains(&m.eps_i),
            t_ii: m.t_ii.as_ref().map(Exact::of),
            eps_ii: strains(&m.eps_ii),
            repeated_collisions: m
                .repeated_collisions
                .iter()
                .map(|(id, n)| RepeatedRow {
                    constraint: net.node(*id).name.clone(),
                    count: *n,
                })
                .collect(),
            repeated_collisions_total: m.repeated_collisions_total,
        }
    }
}
