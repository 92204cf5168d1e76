//! The report: every figure a renderer prints, read off a [`Solution`] once.
//! The JSON form of this struct is the stable machine interface.

use std::borrow::Cow;
use std::sync::OnceLock;

use num_rational::BigRational;
use serde::{Serialize, Serializer};

use crate::network::{NodeId, SegmentId};
use crate::number::{Number, rational_text};
use crate::results::{BodiesAt, CertificateRead, Domain, EndOfImpact, Extreme, Impulses, Solution};

use super::report_end::{EndOfImpactRow, MeasuresRow};

/// A number of the report: the exact value it stands for, and its text in
/// the backend's own notation (`"p/q"` in lowest terms or `"p"` for exact
/// backends, the shortest round-trip decimal for `f64`), which is what JSON
/// carries.
///
/// The text is written when a renderer first asks for it
/// ([`text`](Self::text)), not when the report is read: writing numbers is
/// rendering, and a report read for its values (the library's use, a sweep's
/// rows) writes none.
///
/// ```
/// use exactwave::number::{Number, SmallRational, parse_exact};
/// use exactwave::render::Exact;
/// let e = Exact::of(&SmallRational::from_rational(&parse_exact("-37/20").unwrap()));
/// assert_eq!(e.text(), "-37/20");
/// assert_eq!(Exact::of(&0.1f64).text(), "0.1");
/// ```
#[derive(Debug, Clone)]
pub struct Exact {
    /// The exact value it stands for (of the float itself, for `f64`).
    pub value: BigRational,
    /// The float of an inexact backend, whose shortest decimal is the text;
    /// `None` for exact backends, whose text is the value's.
    float: Option<f64>,
    /// The text, once written.
    text: OnceLock<String>,
}

impl Exact {
    /// A number of the solution's type.
    pub fn of<T: Number>(v: &T) -> Exact {
        Exact {
            value: v.to_rational(),
            float: (!T::EXACT).then(|| v.to_f64()),
            text: OnceLock::new(),
        }
    }

    /// An input value (always exact).
    pub fn input(value: BigRational) -> Exact {
        Exact {
            value,
            float: None,
            text: OnceLock::new(),
        }
    }

    /// The number in the backend's notation (what JSON carries), written
    /// on the first call.
    pub fn text(&self) -> &str {
        self.text.get_or_init(|| match self.float {
            // The backend's own text (`Number::exact_text` of `f64`).
            Some(x) => x.exact_text(),
            None => rational_text(&self.value),
        })
    }
}

/// Equal values in the same notation (whether the texts are written yet
/// does not count); a float by its bits, so `-0` and `0` differ as their
/// texts do.
impl PartialEq for Exact {
    fn eq(&self, other: &Self) -> bool {
        self.value == other.value && self.float.map(f64::to_bits) == other.float.map(f64::to_bits)
    }
}

impl std::fmt::Display for Exact {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.text())
    }
}

impl Serialize for Exact {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(self.text())
    }
}

fn exact<T: Number>(v: &T) -> Exact {
    Exact::of(v)
}

/// Everything the text and JSON reports print.
#[derive(Debug, Clone, Serialize)]
pub struct Report {
    /// The scene's name.
    pub scene: String,
    /// The horizon.
    pub until: Exact,
    /// The number backend (`"exact"` BigRational, `"fast"` small-tier
    /// exact, `"f64"`).
    pub numbers: &'static str,
    /// Whether every number is exact.
    pub exact: bool,
    /// Every collision and separation, by time, then constraint name.
    pub events: Vec<EventRow>,
    /// One row per unilateral constraint, in scene order.
    pub constraints: Vec<ConstraintRow>,
    /// One row per segment, in scene order.
    pub segments: Vec<SegmentRow>,
    /// The energy account.
    pub energy: EnergyRow,
    /// The momentum account.
    pub momentum: MomentumRow,
    /// One row per requested probe.
    pub probes: Vec<ProbeRow>,
    /// Per body (segments joined by welds) at `until`.
    pub bodies: Vec<BodyRow>,
    /// What the solver did.
    pub work: WorkRow,
    /// Whether the run reached its horizon; `false` when it stopped on its
    /// work budget, and then `until` is the last instant solved.
    pub complete: bool,
    /// Why the run stopped early, when it did.
    pub stopped: Option<String>,
    /// The end-of-impact certificate (P-011).
    pub end_of_impact: EndOfImpactRow,
    /// The seed paper's impact measures, when computed.
    pub measures: Option<MeasuresRow>,
}

/// What one body carries at `until` (P-082).
#[derive(Debug, Clone, Serialize)]
pub struct BodyRow {
    /// Its segments' names joined by `+`.
    pub name: String,
    pub segments: Vec<String>,
    /// Whether it has a fixed end (its rigid motion is then rest).
    pub fixed: bool,
    pub mass: Exact,
    pub momentum: Exact,
    /// `P / M`, the velocity of its centre of mass.
    pub velocity: Exact,
    pub kinetic_energy: Exact,
    pub strain_energy: Exact,
}

/// The coefficient of restitution of a constraint open at `until` after a
/// separation: the rigid-body opening speed at the last separation over
/// the closing speed at the first collision (P-082). "Last" is up to
/// `until`: a later collision beyond the horizon is not excluded.
#[derive(Debug, Clone, Serialize)]
pub struct RestitutionRow {
    pub first_collision: Exact,
    pub last_separation: Exact,
    pub approach_speed: Exact,
    pub separation_speed: Exact,
    /// `None` when the approach speed is zero.
    pub coefficient: Option<Exact>,
    pub note: &'static str,
}

/// A collision or separation.
#[derive(Debug, Clone, Serialize)]
pub struct EventRow {
    /// When it happened.
    pub time: Exact,
    /// The constraint's name.
    pub constraint: String,
    /// `"collision"` (open → closed) or `"separation"` (closed → open).
    pub kind: &'static str,
}

/// What one unilateral constraint did up to `until`.
#[derive(Debug, Clone, Serialize)]
pub struct ConstraintRow {
    /// The constraint's name.
    pub name: String,
    /// `"contact"` or `"barrier"`.
    pub node_kind: &'static str,
    /// Open → closed transitions (one at t = 0 if it starts closed).
    pub collisions: usize,
    /// Closed → open transitions.
    pub separations: usize,
    /// Collisions after the first.
    pub repeated_collisions: usize,
    /// The first collision, if any.
    pub first_collision: Option<Exact>,
    /// The last separation, if any.
    pub last_separation: Option<Exact>,
    /// Compressive impulse transmitted over `[0, until]` (`∫ -N dt`).
    pub impulse: Exact,
    /// Whether it is closed at `until`.
    pub closed_at_until: bool,
    /// Present when it is open at `until` after at least one separation.
    pub restitution: Option<RestitutionRow>,
}

/// Where an extreme is reached: a point inside one domain reaching it.
#[derive(Debug, Clone, Serialize)]
pub struct Place {
    /// From the segment's left end.
    pub x: Exact,
    /// Along the whole line of bodies (`x = 0` at its left end), when the
    /// network is a line.
    pub position: Option<Exact>,
    /// A time inside the domain (`t_from < t < t_to`).
    pub t: Exact,
    /// The start of that domain's time span.
    pub t_from: Exact,
    /// The end of that domain's time span.
    pub t_to: Exact,
}

#[derive(Debug, Clone, Serialize)]
/// What one segment reached up to `until`.
pub struct SegmentRow {
    /// The segment's name.
    pub name: String,
    /// `Z = E A / c`, from the scene (P-000, Segments).
    pub impedance: Exact,
    /// `tau = L / c`, from the scene.
    pub travel_time: Exact,
    /// Max |strain| over its domains; `None` when no domain has positive
    /// area (`until = 0`).
    pub max_abs_strain: Option<Exact>,
    /// Where the max |strain| is reached.
    pub max_abs_strain_at: Option<Place>,
    /// Max |velocity|; `None` as for the strain.
    pub max_abs_velocity: Option<Exact>,
    /// Where it is reached.
    pub max_abs_velocity_at: Option<Place>,
    /// Number of state domains of positive area.
    pub domains: usize,
}

#[derive(Debug, Clone, Serialize)]
/// Energy in the rods at the start and at `until`, and what crossed the
/// loaded ends: `final = initial + work − dissipated` exactly (P-002,
/// P-014, P-016).
pub struct EnergyRow {
    /// At t = 0.
    pub initial: Exact,
    /// In the rods at `until`.
    pub r#final: Exact,
    /// Done on the rods by prescribed forces and velocities.
    pub work: Exact,
    /// Dissipated in dashpot and absorbing ends.
    pub dissipated: Exact,
}

#[derive(Debug, Clone, Serialize)]
/// Momentum at the start and at `until`, and what the supports gave (P-006).
pub struct MomentumRow {
    /// At t = 0.
    pub initial: Exact,
    /// At `until`.
    pub r#final: Exact,
    /// Given by fixed ends, barriers, dashpots and prescribed histories;
    /// `final = initial + external_impulse`.
    pub external_impulse: Exact,
}

#[derive(Debug, Clone, Serialize)]
/// The state just after `t` at section `x` of a segment.
pub struct ProbeRow {
    /// The segment's name.
    pub segment: String,
    /// The section, from the segment's left end.
    pub x: Exact,
    /// The time.
    pub t: Exact,
    /// The right-going wave `f`.
    pub f: Exact,
    /// The left-going wave `phi`.
    pub phi: Exact,
    /// `v = f + phi`.
    pub velocity: Exact,
    /// `eps = (phi - f) / c`.
    pub strain: Exact,
    /// `N = Z (phi - f)`, tension > 0.
    pub force: Exact,
    /// The displacement since t = 0.
    pub displacement: Exact,
}

#[derive(Debug, Clone, Serialize)]
/// The solver's work counters (see the text report for what each counts).
pub struct WorkRow {
    /// Fronts that reached a node.
    pub front_arrivals: u64,
    /// Gap closures that fired; a grazing touch counts one but is no collision.
    pub gap_closures: u64,
    /// Fronts emitted (changes of an outgoing wave).
    pub fronts_emitted: u64,
    /// Distinct instants at which nodes decided, t = 0 included.
    pub instants: u64,
}

/// A request for the state at one section and time.
#[derive(Debug, Clone, PartialEq)]
pub struct Probe {
    /// The segment.
    pub segment: SegmentId,
    /// The section, from its left end (`0 <= x <= L`).
    pub x: BigRational,
    /// The time (`0 <= t <= until`).
    pub t: BigRational,
}

impl Report {
    /// Marks the report as that of a run stopped early, and why.
    pub fn stopped(mut self, why: String) -> Report {
        self.complete = false;
        self.stopped = Some(why);
        self
    }

    /// Reads every figure off a solution (and the state at each probe),
    /// the end-of-impact certificate and the impact measures included.
    pub fn new<T: Number>(sol: &Solution<T>, probes: &[Probe]) -> Report {
        Self::new_on(sol, probes, worth_threads(sol))
    }

    /// [`new`](Self::new), its two halves side by side when `parallel`.
    fn new_on<T: Number>(sol: &Solution<T>, probes: &[Probe], parallel: bool) -> Report {
        let at_until = sol.certificate_read() == CertificateRead::AtUntil;
        Self::read(sol, probes, at_until, parallel, |bodies, impulses| {
            let end = if at_until {
                sol.end_of_impact_with(bodies, impulses)
            } else {
                sol.end_of_impact()
            };
            let row = EndOfImpactRow::of_end(sol, &end, None);
            (Cow::Owned(end), row)
        })
    }

    /// [`new`](Self::new) with the end-of-impact certificate already
    /// evaluated (a run to the end has it); `budget` is the work-budget
    /// message when the run stopped on it.
    pub fn with_end<T: Number>(
        sol: &Solution<T>,
        probes: &[Probe],
        end: &EndOfImpact<T>,
        budget: Option<&str>,
    ) -> Report {
        // The certificate is already read: no walk at `until` for it.
        Self::read(sol, probes, false, worth_threads(sol), |_, _| {
            (Cow::Borrowed(end), EndOfImpactRow::of_end(sol, end, budget))
        })
    }

    /// The report, with `end_of_impact` giving the end of impact and its
    /// row from the bodies' states and the impulses at `until` (run beside
    /// the other parts); `certificate` says whether it reads the
    /// certificate there, which needs the displacement sums and the lines
    /// of one segment per free body (P-011-until, P-011-stretch; every
    /// segment's with `f64`); `parallel` whether the two halves
    /// run side by side.
    fn read<'e, T: Number>(
        sol: &Solution<T>,
        probes: &[Probe],
        certificate: bool,
        parallel: bool,
        end_of_impact: impl FnOnce(
            &BodiesAt<T>,
            &Impulses<'_, T>,
        ) -> (Cow<'e, EndOfImpact<T>>, EndOfImpactRow),
    ) -> Report {
        let net = &sol.network;
        // The parts read independent things off the solution, in two
        // halves of about equal work run side by side, and each part's
        // result is the same whatever the scheduling, so the report is
        // deterministic. One walk of each line serves every impulse (and
        // the end displacements), one walk of each profile at `until` the
        // bodies, the energy at `until` and, read there, the end-of-impact
        // certificate.
        let impulses = sol.impulses_at(&sol.until);
        // The lines whose integrals some part reads: those the impulse
        // summaries and the account read, and, when the certificate reads
        // the end displacements, one segment's per free body.
        let lines: Vec<SegmentId> = if certificate {
            sol.certificate_lines(impulses.segments_read())
        } else {
            impulses.segments_read()
        };
        // Off this thread: each segment's profile at `until`, the parts
        // that read them, and the lines from the last one back.
        let at_until: OnceLock<BodiesAt<T>> = OnceLock::new();
        // Read once, by whichever half asks first; the other waits for it.
        let bodies_at_until =
            || at_until.get_or_init(|| sol.bodies_at_with(&sol.until, certificate));
        let profiles = || {
            // The segments one after the other: split over the pool as
            // well, they would put a third thread (the pool's second) on
            // the two cores of the benchmark machine beside the halves.
            let at = bodies_at_until();
            // A body free from a last separation on has its rigid velocity
            // at `until` (P-082-free).
            let restitutions: Vec<(NodeId, RestitutionRow)> = sol
                .restitutions_knowing(Some(at))
                .iter()
                .map(|r| (r.node, restitution_row(r)))
                .collect();
            let bodies = body_rows(sol, at);
            let back: Vec<SegmentId> = lines.iter().rev().copied().collect();
            impulses.walk(&back);
            (at.energy_momentum(), restitutions, bodies)
        };
        // On this thread: the events, the domains of each segment, then the
        // lines from the first one on, the parts that read only lines, and
        // the end of impact, which reads the lines and the bodies' states
        // at `until`. The two walks of the lines meet where the halves'
        // other work lets them: each line is walked once, by whichever half
        // reaches it first.
        let domains = || {
            let events: Vec<EventRow> = sol
                .transitions
                .iter()
                .map(|t| EventRow {
                    time: exact(&t.time),
                    constraint: net.node(t.node).name.clone(),
                    kind: t.kind.as_str(),
                })
                .collect();
            let rows = segment_rows(sol);
            impulses.walk(&lines);
            // Every line the summaries and the external impulse read is
            // walked by now.
            let constraints: Vec<(NodeId, ConstraintRow)> = sol
                .constraint_summaries_with(&impulses)
                .iter()
                .map(|c| (c.node, constraint_row(net, c)))
                .collect();
            let external = impulses.external();
            // The other half reads the bodies' states first: they are at
            // hand by now, or waited for (or read here, if it has not
            // started).
            let at = bodies_at_until();
            let end = end_of_impact(at, &impulses);
            (events, rows, constraints, external, end)
        };
        let (
            (energy_momentum, mut restitutions, bodies),
            (events, (segments, strains), constraints, external, (end, end_of_impact)),
        ) = beside(parallel, profiles, domains);
        let measures = MeasuresRow::read(sol, &end, &strains);
        let account = sol.account_from(external, energy_momentum);
        let constraints: Vec<ConstraintRow> = constraints
            .into_iter()
            .map(|(node, mut row)| {
                row.restitution = restitutions
                    .iter()
                    .position(|(n, _)| *n == node)
                    .map(|k| restitutions.swap_remove(k).1);
                row
            })
            .collect();
        let probes = probes
            .iter()
            .map(|p| {
                let x = T::from_rational(&p.x);
                let t = T::from_rational(&p.t);
                let st = sol.state_at(p.segment, &x, &t);
                ProbeRow {
                    segment: net.segment(p.segment).name.clone(),
                    x: Exact::input(p.x.clone()),
                    t: Exact::input(p.t.clone()),
                    f: exact(&st.f),
                    phi: exact(&st.phi),
                    velocity: exact(&st.velocity),
                    strain: exact(&st.strain),
                    force: exact(&st.force),
                    displacement: exact(&st.displacement),
                }
            })
            .collect();
        Report {
            scene: sol.scene.clone(),
            until: exact(&sol.until),
            numbers: T::NAME,
            exact: T::EXACT,
            events,
            constraints,
            segments,
            energy: EnergyRow {
                initial: exact(&account.initial.energy),
                r#final: exact(&account.at_until.energy),
                work: exact(&account.work),
                dissipated: exact(&account.dissipated),
            },
            momentum: MomentumRow {
                initial: exact(&account.initial.momentum),
                r#final: exact(&account.at_until.momentum),
                external_impulse: exact(&account.external_impulse),
            },
            probes,
            bodies,
            complete: true,
            stopped: None,
            end_of_impact,
            measures: Some(measures),
            work: WorkRow {
                front_arrivals: sol.stats.arrivals,
                gap_closures: sol.stats.gap_closures,
                fronts_emitted: sol.stats.fronts,
                instants: sol.stats.instants,
            },
        }
    }
}

/// One row per segment: its domains indexed once for the count and the
/// maxima; and each segment's largest `|eps|` with a domain reaching it
/// (the impact measures' windows read them).
fn segment_rows<T: Number>(sol: &Solution<T>) -> (Vec<SegmentRow>, Vec<Option<Extreme<T>>>) {
    let net = &sol.network;
    // Exact: the layout in the backend's own (machine-word) arithmetic;
    // `f64` adds a rounding of the exact layout, as it always has.
    let layout: Option<Vec<T>> = if T::EXACT {
        net.layout_as::<T>()
    } else {
        net.layout()
            .map(|l| l.iter().map(T::from_rational).collect())
    };
    let place = |d: &Domain<T>| {
        let (x, t) = d.inner_point();
        let (t_from, t_to) = d.time_span();
        Place {
            position: layout
                .as_ref()
                .map(|l| exact(&l[d.segment.index()].plus(&x))),
            x: exact(&x),
            t: exact(&t),
            t_from: exact(&t_from),
            t_to: exact(&t_to),
        }
    };
    let row = |(id, s): (SegmentId, &crate::network::Segment)| {
        // One index of the segment's domains serves the count and
        // the maxima.
        let domains = sol.segment_domains(id);
        let ex = domains.extremes();
        let value = |e: &Option<Extreme<T>>| e.as_ref().map(|e| exact(&e.value));
        let at = |e: &Option<Extreme<T>>| e.as_ref().map(|e| place(&e.domain));
        // An exact backend's constants are the inputs' values, already
        // computed; `f64` prints the exact inputs, not their roundings.
        let k = sol.constants(id);
        let input = |of_t: &T, exact: fn(&crate::network::Segment) -> BigRational| {
            if T::EXACT {
                Exact::of(of_t)
            } else {
                Exact::input(exact(s))
            }
        };
        let row = SegmentRow {
            name: s.name.clone(),
            impedance: input(&k.impedance, crate::network::Segment::impedance),
            travel_time: input(&k.tau, crate::network::Segment::travel_time),
            max_abs_strain: value(&ex.max_abs_strain),
            max_abs_strain_at: at(&ex.max_abs_strain),
            max_abs_velocity: value(&ex.max_abs_velocity),
            max_abs_velocity_at: at(&ex.max_abs_velocity),
            domains: domains.len(),
        };
        (row, ex.max_abs_strain)
    };
    net.segments().map(row).unzip()
}

/// A constraint's row, without its restitution (read with the bodies).
fn constraint_row<T: Number>(
    net: &crate::network::Network,
    c: &crate::results::ConstraintSummary<T>,
) -> ConstraintRow {
    let node = net.node(c.node);
    ConstraintRow {
        name: node.name.clone(),
        node_kind: node.kind.keyword(),
        collisions: c.collisions,
        separations: c.separations,
        repeated_collisions: c.collisions.saturating_sub(1),
        first_collision: c.first_collision.as_ref().map(exact),
        last_separation: c.last_separation.as_ref().map(exact),
        impulse: exact(&c.impulse),
        closed_at_until: c.closed_at_until,
        restitution: None,
    }
}

/// The restitution row of a constraint open at `until`.
fn restitution_row<T: Number>(r: &crate::results::Restitution<T>) -> RestitutionRow {
    RestitutionRow {
        first_collision: exact(&r.from),
        last_separation: exact(&r.to),
        approach_speed: exact(&r.approach),
        separation_speed: exact(&r.recession),
        coefficient: r.coefficient.as_ref().map(exact),
        note: "rigid-body velocities (P/M; 0 with a fixed end), after the last separation up to until",
    }
}

/// One row per body, at `until`.
fn body_rows<T: Number>(sol: &Solution<T>, at_until: &BodiesAt<T>) -> Vec<BodyRow> {
    let net = &sol.network;
    at_until
        .bodies
        .iter()
        .zip(&at_until.states)
        .map(|(b, st)| BodyRow {
            name: b.name(net),
            segments: b
                .segments
                .iter()
                .map(|s| net.segment(*s).name.clone())
                .collect(),
            fixed: b.fixed,
            mass: exact(&st.mass),
            momentum: exact(&st.momentum),
            velocity: exact(&st.velocity),
            kinetic_energy: exact(&st.kinetic),
            strain_energy: exact(&st.strain),
        })
        .collect()
}

/// Whether a report is worth reading in two halves side by side: below
/// about a thousand emissions waking a thread of the pool takes longer
/// than the halves save (the seed's Example 1 to t = 6 read in halves took
/// 2.8–2.9 times its solve, against 1.4–1.5 on one thread); from there
/// on, a run whose numbers have hundreds of bits (the chain of three
/// bodies to t = 12, 1,030 arrivals) already takes milliseconds.
fn worth_threads<T: Number>(sol: &Solution<T>) -> bool {
    const EMISSIONS: usize = 1024;
    // One thread in rayon's pool (`RAYON_NUM_THREADS=1`) is a request for
    // one thread of work: the halves would add the pool's to this one.
    // The count first: asking rayon its pool's size starts the pool's
    // threads, which a small run's report never uses.
    sol.lines.iter().map(|l| l.emissions.len()).sum::<usize>() >= EMISSIONS
        && rayon::current_num_threads() > 1
}

/// `(off(), here())`: `off` on a thread of rayon's pool while this thread
/// runs `here`, when `parallel`; else one after the other here. This
/// thread works from the start (it is hot with the solution), where
/// `rayon::join` from outside the pool would hand both halves to the pool
/// and wait: on the two-core benchmark machine the report of the chain of
/// three bodies to t = 12 then gained nothing from the second core.
fn beside<A, B, RA, RB>(parallel: bool, off: A, here: B) -> (RA, RB)
where
    A: FnOnce() -> RA + Send,
    B: FnOnce() -> RB,
    RA: Send,
{
    if !parallel {
        return (off(), here());
    }
    let mut done = None;
    let here = rayon::in_place_scope(|scope| {
        scope.spawn(|_| done = Some(off()));
        here()
    });
    (done.expect("the scope waits for what it spawned"), here)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::number::SmallRational;
    use crate::results::fixtures;

    /// Two numbers are equal when their values and notations are, whether
    /// or not their texts are written yet: an exact `1/2` is not the float
    /// `0.5`, nor `-0` the float `0`, and a written text changes nothing.
    #[test]
    fn numbers_are_equal_by_value_and_notation_not_by_written_text() {
        let tenth = SmallRational::from_rational(&crate::number::q("1/10"));
        let (a, b) = (Exact::of(&tenth), Exact::of(&tenth));
        assert_eq!(a.text(), "1/10");
        assert_eq!(a, b, "one text written, the other not");
        assert_ne!(a, Exact::of(&SmallRational::from_integer(1)));
        // The same value, 1/2, in the two notations.
        assert_eq!(
            Exact::of(&0.5f64).value,
            Exact::input(crate::number::q("1/2")).value
        );
        assert_ne!(Exact::of(&0.5f64), Exact::input(crate::number::q("1/2")));
        assert_ne!(Exact::of(&0.0f64), Exact::of(&-0.0f64));
        assert_eq!(Exact::of(&-0.0f64).text(), "-0");
        assert_eq!(Exact::of(&0.1f64), Exact::of(&0.1f64));
    }

    /// The two halves give the same report side by side as one after the
    /// other: the chain until 12 (1,148 emissions, so `new` reads it on two
    /// threads), every number and text of its JSON.
    #[test]
    fn a_report_read_on_two_threads_is_the_one_read_on_one() {
        let sol = fixtures::example_scene::<SmallRational>("chain-of-three-bodies.toml", "12");
        assert!(
            worth_threads(&sol),
            "the case must take the two-thread path"
        );
        // The certificate at `until` is the part that reads both halves.
        assert_eq!(sol.certificate_read(), CertificateRead::AtUntil);
        let two = super::super::render_json(&Report::new(&sol, &[]));
        let one = super::super::render_json(&Report::new_on(&sol, &[], false));
        assert_eq!(two, one);
    }
}
