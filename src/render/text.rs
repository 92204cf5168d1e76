//! The text report: readable tables, each exact value with its decimal
//! beside it, laid out to fit a given width.

use std::fmt::Write;

use comfy_table::{ContentArrangement, Table, presets};
use num_rational::BigRational;
use num_traits::{ToPrimitive, Zero};

use crate::number::{abbreviated, significant};

use super::report::{Exact, Place, Report, SegmentRow};

/// How the text report is laid out.
///
/// ```
/// use exactwave::render::{Report, TextOptions, render_text_with};
/// use exactwave::engine::SolveOptions;
/// use exactwave::number::BigRational;
/// use exactwave::scene::Scene;
///
/// let scene = Scene::seed_example_1();
/// let solution = scene
///     .solve::<BigRational>(&SolveOptions::until(scene.until.clone().unwrap()))
///     .unwrap();
/// let text = render_text_with(&Report::new(&solution, &[]), &TextOptions::width(80));
/// assert!(text.lines().all(|line| line.chars().count() <= 80));
/// assert!(text.contains("37/20 = 1.85"));
/// ```
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub struct TextOptions {
    /// The most columns a table may take; cells wrap to fit.
    pub width: u16,
    /// Print every exact value whole. Otherwise an exact value longer than
    /// [`Self::LONGEST_EXACT`] characters is shown by its decimal and the
    /// sizes of its numerator and denominator: a report of a long run is
    /// read, not scrolled through (the JSON report keeps every digit).
    pub all_digits: bool,
}

impl TextOptions {
    /// The width used when the output is not a terminal: stable, so that a
    /// report written to a file or a pipe does not depend on the terminal
    /// it was run from.
    pub const DEFAULT_WIDTH: u16 = 100;

    /// Below this, tables would wrap every word; a narrower terminal gets
    /// lines that wrap instead.
    pub const MIN_WIDTH: u16 = 60;

    /// The longest exact value printed whole unless
    /// [`all_digits`](Self::all_digits) is set.
    pub const LONGEST_EXACT: usize = crate::number::LONGEST_EXACT;

    /// Tables at most `width` columns wide (at least [`Self::MIN_WIDTH`]).
    pub fn width(width: u16) -> Self {
        TextOptions {
            width: width.max(Self::MIN_WIDTH),
            all_digits: false,
        }
    }

    /// The same layout, with every exact value printed whole or not.
    pub fn with_all_digits(self, all_digits: bool) -> Self {
        TextOptions { all_digits, ..self }
    }

    /// The terminal's width when stdout is a terminal, else
    /// [`Self::DEFAULT_WIDTH`].
    pub fn for_stdout() -> Self {
        let probe = Table::new();
        match probe.width() {
            Some(w) if probe.is_tty() => Self::width(w),
            _ => Self::default(),
        }
    }
}

impl Default for TextOptions {
    fn default() -> Self {
        Self::width(Self::DEFAULT_WIDTH)
    }
}

/// How one number is printed: `"37/20 = 1.85"`, `"1/3 ≈ 0.333333"`, `"3"`
/// for an exact report; the decimal alone for an inexact (`f64`) one, whose
/// header says that every figure is approximate.
struct Style {
    exact: bool,
    all_digits: bool,
    /// Set once a value was shown by its decimal and sizes only.
    abbreviated: std::cell::Cell<bool>,
}

impl Style {
    fn num(&self, e: &Exact) -> String {
        // An integer printed whole needs no decimal.
        if self.exact && e.value.is_integer() && (self.all_digits || !self.is_long(e)) {
            return e.text().to_string();
        }
        let (decimal, is_exact) = significant(&e.value);
        let sign = if is_exact { "=" } else { "≈" };
        if !self.exact {
            decimal
        } else if !self.all_digits && self.is_long(e) {
            self.abbreviated.set(true);
            abbreviated(e.text(), &decimal, is_exact)
        } else {
            // Hundreds of these: joined by hand, not by `format!` (whose
            // machinery made this function 216k instructions instead of
            // 155k on the seed's Example 1 until 6).
            let text = e.text();
            let mut out = String::with_capacity(text.len() + decimal.len() + 6);
            out.push_str(text);
            out.push(' ');
            out.push_str(sign);
            out.push(' ');
            out.push_str(&decimal);
            out
        }
    }

    /// Whether a value's exact text is too long to print whole.
    fn is_long(&self, e: &Exact) -> bool {
        e.text().len() > TextOptions::LONGEST_EXACT
    }

    /// `= value` after a name, or the abbreviated value, which carries its
    /// own `=` or `≈`.
    fn is(&self, e: &Exact) -> String {
        let n = self.num(e);
        if n.starts_with("= ") || n.starts_with("≈ ") {
            n
        } else {
            format!("= {n}")
        }
    }

    /// [`is`](Self::is), `= —` when there is no value.
    fn is_opt(&self, e: &Option<Exact>) -> String {
        e.as_ref().map_or_else(|| "= —".to_string(), |e| self.is(e))
    }

    fn opt(&self, e: &Option<Exact>) -> String {
        e.as_ref().map_or_else(|| "—".to_string(), |e| self.num(e))
    }

    /// The cells of a place where an extreme is reached: x, position, t and
    /// the domain's time span.
    fn place(&self, p: &Option<Place>) -> [String; 4] {
        let dash = || "—".to_string();
        match p {
            None => [dash(), dash(), dash(), dash()],
            Some(p) => [
                self.num(&p.x),
                p.position.as_ref().map_or_else(dash, |g| self.num(g)),
                self.num(&p.t),
                format!("{} to {}", self.num(&p.t_from), self.num(&p.t_to)),
            ],
        }
    }
}

/// How well an account balances: `exact` (or `VIOLATED`) for exact numbers,
/// the size of the mismatch for inexact ones.
fn balance(exact: bool, mismatch: &BigRational) -> String {
    match (exact, mismatch.is_zero()) {
        (_, true) => if exact { "exact" } else { "0" }.to_string(),
        (true, false) => format!("VIOLATED by {mismatch}"),
        (false, false) => format!("off by {:.3e}", mismatch.to_f64().unwrap_or(f64::NAN)),
    }
}

/// Reads a segment's maximum of one quantity and where it is reached.
type ExtremeOf = fn(&SegmentRow) -> (&Option<Exact>, &Option<Place>);

/// A titled table, or the title and "none" when it has no rows.
fn section(
    out: &mut String,
    title: &str,
    options: &TextOptions,
    header: &[&str],
    rows: Vec<Vec<String>>,
) {
    let _ = writeln!(out, "{title}");
    if rows.is_empty() {
        let _ = writeln!(out, "none\n");
        return;
    }
    let mut t = Table::new();
    t.load_style(presets::UTF8_FULL_CONDENSED)
        .set_content_arrangement(ContentArrangement::Dynamic)
        .set_width(options.width)
        .set_header(header.to_vec());
    for row in rows {
        t.add_row(row);
    }
    let _ = writeln!(out, "{t}\n");
}

/// The end-of-impact certificate (P-011) and the seed's impact measures.
fn end_of_impact(out: &mut String, r: &Report, s: &Style, options: &TextOptions) {
    let e = &r.end_of_impact;
    let _ = match (&e.end, &e.not_proven_by) {
        (Some(end), _) => writeln!(out, "End of impact: proven, at t {}", s.is(end)),
        // P-011-no-impact: proven, but no separation to date it.
        _ if e.proven => writeln!(
            out,
            "End of impact: proven — no constraint ever closed (no impact, no T_II)"
        ),
        _ if e.outcome == "never ends" => writeln!(
            out,
            "End of impact: never — a body rests against a constraint at zero velocity"
        ),
        (None, Some(by)) => writeln!(out, "End of impact: not proven by t {}", s.is(by)),
        (None, None) => writeln!(out, "End of impact: not proven"),
    };
    if let Some(why) = &e.reason {
        let _ = writeln!(out, "({why})");
    }
    let rows = e
        .constraints
        .iter()
        .map(|c| {
            let b2: Vec<String> = c.vibration_bound_squared.iter().map(|b| s.num(b)).collect();
            vec![
                c.constraint.clone(),
                c.verdict.to_string(),
                s.opt(&c.open_from),
                s.num(&c.rigid_gap),
                s.num(&c.opening_rate),
                b2.join(", "),
            ]
        })
        .collect();
    let title = match &e.certified_at {
        Some(t) => format!("Certificate at t {} (P-011)", s.is(t)),
        None => "Certificate (P-011)".to_string(),
    };
    section(
        out,
        &title,
        options,
        &[
            "constraint",
            "verdict",
            "open from",
            "rigid gap",
            "opening rate",
            "B²",
        ],
        rows,
    );
    let Some(m) = &r.measures else { return };
    let _ = writeln!(
        out,
        "Impact measures: T_I {}, T_II {}, repeated collisions {}",
        s.is_opt(&m.t_i),
        s.is_opt(&m.t_ii),
        m.repeated_collisions_total
    );
    let strain = |v: &Option<Vec<crate::render::SegmentStrain>>, i: usize| {
        v.as_ref()
            .map_or_else(|| "—".to_string(), |v| s.opt(&v[i].max_abs_strain))
    };
    let rows = r
        .segments
        .iter()
        .enumerate()
        .map(|(i, seg)| vec![seg.name.clone(), strain(&m.eps_i, i), strain(&m.eps_ii, i)])
        .collect();
    section(
        out,
        "Largest |strain| up to T_I and T_II",
        options,
        &["segment", "eps_I", "eps_II"],
        rows,
    );
    let rows = m
        .repeated_collisions
        .iter()
        .map(|c| vec![c.constraint.clone(), c.count.to_string()])
        .collect();
    section(
        out,
        "Repeated collisions (after the first)",
        options,
        &["constraint", "count"],
        rows,
    );
}

/// Renders the whole report at [`TextOptions::DEFAULT_WIDTH`].
pub fn render(r: &Report) -> String {
    render_with(r, &TextOptions::default())
}

/// Renders the whole report with the given layout.
pub fn render_with(r: &Report, options: &TextOptions) -> String {
    let s = Style {
        exact: r.exact,
        all_digits: options.all_digits,
        abbreviated: std::cell::Cell::new(false),
    };
    let mut out = String::new();
    // Short lines: every line of the report fits TextOptions::MIN_WIDTH
    // except table cells' own words and the scene's name.
    if r.exact {
        let _ = writeln!(
            out,
            "exactwave — {} — solved exactly up to t {}",
            r.scene,
            s.is(&r.until)
        );
        let _ = writeln!(
            out,
            "numbers: {}, exact rationals (= exact decimal, ≈ rounded)",
            r.numbers
        );
    } else {
        let _ = writeln!(
            out,
            "exactwave — {} — solved approximately up to t {}",
            r.scene,
            s.is(&r.until)
        );
        let _ = writeln!(
            out,
            "numbers: {}, floating point: every figure is approximate",
            r.numbers
        );
    }
    if let Some(why) = &r.stopped {
        let _ = writeln!(out, "INCOMPLETE: {why}.");
    }
    // Where the note on long values goes, once the tables are written.
    let note_at = out.len();
    let _ = writeln!(out);

    let rows = r
        .segments
        .iter()
        .map(|seg| {
            vec![
                seg.name.clone(),
                s.num(&seg.impedance),
                s.num(&seg.travel_time),
                seg.domains.to_string(),
            ]
        })
        .collect();
    section(
        &mut out,
        "Segments (from the scene)",
        options,
        &[
            "segment",
            "impedance Z = E A / c",
            "travel time tau = L / c",
            "state domains",
        ],
        rows,
    );

    let rows = r
        .events
        .iter()
        .map(|e| vec![s.num(&e.time), e.constraint.clone(), e.kind.to_string()])
        .collect();
    section(
        &mut out,
        "Collisions and separations",
        options,
        &["time", "constraint", "event"],
        rows,
    );

    let rows = r
        .constraints
        .iter()
        .map(|c| {
            vec![
                c.name.clone(),
                c.node_kind.to_string(),
                c.collisions.to_string(),
                c.repeated_collisions.to_string(),
                c.separations.to_string(),
                if c.closed_at_until { "yes" } else { "no" }.to_string(),
            ]
        })
        .collect();
    section(
        &mut out,
        "Constraints",
        options,
        &[
            "name",
            "kind",
            "collisions",
            "repeated (after the first)",
            "separations",
            "closed at until",
        ],
        rows,
    );
    let rows = r
        .constraints
        .iter()
        .map(|c| {
            vec![
                c.name.clone(),
                s.opt(&c.first_collision),
                s.opt(&c.last_separation),
                s.num(&c.impulse),
            ]
        })
        .collect();
    section(
        &mut out,
        "Constraint times and impulses",
        options,
        &[
            "name",
            "first collision",
            "last separation",
            "impulse ∫ −N dt (compressive)",
        ],
        rows,
    );

    let extremes: [(&str, ExtremeOf); 2] = [
        ("strain", |seg| {
            (&seg.max_abs_strain, &seg.max_abs_strain_at)
        }),
        ("velocity", |seg| {
            (&seg.max_abs_velocity, &seg.max_abs_velocity_at)
        }),
    ];
    for (quantity, extreme) in extremes {
        let rows = r
            .segments
            .iter()
            .map(|seg| {
                let (value, at) = extreme(seg);
                let [x, position, t, span] = s.place(at);
                vec![seg.name.clone(), s.opt(value), x, position, t, span]
            })
            .collect();
        section(
            &mut out,
            &format!("Maximum |{quantity}| over every state domain, and where"),
            options,
            &[
                "segment",
                &format!("max |{quantity}|"),
                "x (from its left end)",
                "position (along the line)",
                "t",
                "domain's time span",
            ],
            rows,
        );
    }

    let e = &r.energy;
    let energy_gap = &e.r#final.value - &e.initial.value - &e.work.value + &e.dissipated.value;
    let exchanged = if e.work.value.is_zero() && e.dissipated.value.is_zero() {
        "0 (no work)".to_string()
    } else {
        format!(
            "work {} − dissipated {}",
            s.num(&e.work),
            s.num(&e.dissipated)
        )
    };
    let m = &r.momentum;
    let momentum_gap = &m.r#final.value - &m.initial.value - &m.external_impulse.value;
    let rows = vec![
        vec![
            "energy".to_string(),
            s.num(&r.energy.initial),
            s.num(&r.energy.r#final),
            exchanged,
            balance(r.exact, &energy_gap),
        ],
        vec![
            "momentum".to_string(),
            s.num(&m.initial),
            s.num(&m.r#final),
            s.num(&m.external_impulse),
            balance(r.exact, &momentum_gap),
        ],
    ];
    section(
        &mut out,
        "Energy and momentum",
        options,
        &["quantity", "t = 0", "t = until", "from outside", "balance"],
        rows,
    );

    // Per body, what the collisions left it: its rigid motion and the
    // energy in it (P-082).
    let rows = r
        .bodies
        .iter()
        .map(|b| {
            vec![
                b.name.clone(),
                s.num(&b.mass),
                s.num(&b.momentum),
                if b.fixed {
                    format!("{} (fixed end)", s.num(&b.velocity))
                } else {
                    s.num(&b.velocity)
                },
                s.num(&b.kinetic_energy),
                s.num(&b.strain_energy),
            ]
        })
        .collect();
    section(
        &mut out,
        "Bodies at t = until",
        options,
        &[
            "body",
            "mass",
            "momentum",
            "velocity P/M",
            "kinetic energy",
            "strain energy",
        ],
        rows,
    );
    let rows: Vec<Vec<String>> = r
        .constraints
        .iter()
        .filter_map(|c| {
            let e = c.restitution.as_ref()?;
            Some(vec![
                c.name.clone(),
                s.num(&e.first_collision),
                s.num(&e.last_separation),
                s.num(&e.approach_speed),
                s.num(&e.separation_speed),
                s.opt(&e.coefficient),
            ])
        })
        .collect();
    if !rows.is_empty() {
        section(
            &mut out,
            "Restitution (rigid-body P/M; after the last separation up to until)",
            options,
            &[
                "constraint",
                "first collision",
                "last separation",
                "approach speed",
                "separation speed",
                "e",
            ],
            rows,
        );
    }

    if !r.probes.is_empty() {
        let rows = r
            .probes
            .iter()
            .map(|p| {
                vec![
                    p.segment.clone(),
                    s.num(&p.x),
                    s.num(&p.t),
                    s.num(&p.velocity),
                    s.num(&p.strain),
                    s.num(&p.force),
                    s.num(&p.displacement),
                ]
            })
            .collect();
        section(
            &mut out,
            "Probes (the state just after t at section x)",
            options,
            &[
                "segment",
                "x",
                "t",
                "velocity",
                "strain",
                "force",
                "displacement",
            ],
            rows,
        );
    }

    end_of_impact(&mut out, r, &s, options);

    let w = &r.work;
    let count = |label: &str, n: u64, meaning: &str| {
        vec![label.to_string(), n.to_string(), meaning.to_string()]
    };
    let rows = vec![
        count(
            "front arrivals",
            w.front_arrivals,
            "fronts that reached a node",
        ),
        count(
            "gap closures",
            w.gap_closures,
            "times an open gap reached zero while closing; the node then decides \
             from that instant's waves, so a grazing touch counts a gap closure \
             but no collision",
        ),
        count(
            "fronts emitted",
            w.fronts_emitted,
            "changes of an outgoing wave",
        ),
        count(
            "instants",
            w.instants,
            "distinct times at which nodes decided (t = 0 included)",
        ),
    ];
    section(
        &mut out,
        "Work done by the solver",
        options,
        &["counter", "count", "meaning"],
        rows,
    );
    if s.abbreviated.get() {
        out.insert_str(
            note_at,
            &format!(
                "values over {} characters: their decimal [digits of numerator/denominator];\n\
                 --all-digits prints them whole, and the JSON report has every digit\n",
                TextOptions::LONGEST_EXACT
            ),
        );
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::number::parse_exact;
    use num_bigint::BigInt;

    #[test]
    fn width_has_a_floor() {
        assert_eq!(TextOptions::width(10).width, TextOptions::MIN_WIDTH);
        assert_eq!(TextOptions::width(120).width, 120);
    }

    fn report_of(toml: &str, until: &str) -> Report {
        use crate::engine::SolveOptions;
        let scene = crate::scene::Scene::from_toml_str(toml, "test").unwrap();
        let until = parse_exact(until).unwrap();
        let solution = scene
            .solve::<BigRational>(&SolveOptions::until(until))
            .unwrap();
        Report::new(&solution, &[])
    }

    /// The line of a table whose first cell is `first`.
    fn row<'a>(text: &'a str, first: &str) -> &'a str {
        text.lines()
            .find(|l| l.starts_with(&format!("│ {first} ")))
            .unwrap_or_else(|| panic!("no row {first:?} in\n{text}"))
    }

    /// A bar resting against a wall (gap 0, no force) touches it for ever:
    /// the report says the impact never ends, not that it is unproven.
    #[test]
    fn a_body_resting_on_a_barrier_is_reported_as_never_ending() {
        use crate::engine::{SolveOptions, solve};
        let bar = crate::results::fixtures::bar("0", "free", "barrier");
        let until = SolveOptions::until(parse_exact("1").unwrap());
        let r = Report::new(&solve::<BigRational>(&bar, "bar", &until).unwrap(), &[]);
        let text = render(&r);
        assert!(
            text.contains(
                "End of impact: never — a body rests against a constraint at zero velocity\n"
            ),
            "{text}"
        );
        assert!(!text.contains("not proven"), "{text}");
    }

    /// `render` is `render_with` at the documented default width.
    #[test]
    fn render_lays_out_at_the_default_width() {
        let r = report_of(crate::scene::SEED_EXAMPLE_1, "6");
        let text = render(&r);
        assert_eq!(text, render_with(&r, &TextOptions::width(100)));
        // The widest table of the seed's report needs more than 100
        // columns, so it is wrapped to exactly 100.
        let widest = text.lines().map(|l| l.chars().count()).max();
        assert_eq!(widest, Some(100), "{text}");
        assert!(text.contains("37/20 = 1.85"), "{text}");
    }

    /// A bar at v = 1 (Z = 1, free on its left) pressed into a dashpot of
    /// C = Z on its right. By hand (P-014): f = phi = 1/2 at first; the
    /// dashpot reflects (Z - C)/(Z + C) = 0 of the incoming 1/2, the free
    /// end reflects that 0, so the end moves at v = 1/2 for 0 < t < 2 and
    /// the bar is at rest from t = 2. Dissipated C v^2 × 2 = 1/2, all of the
    /// initial 1/2; no work is done on the bar.
    #[test]
    fn energy_without_work_shows_what_the_dashpot_dissipated() {
        let r = report_of(
            r#"
            [[segment]]
            name = "bar"
            length = "1"
            area = "1"
            velocity = "1"
            [[node]]
            name = "tail"
            kind = "free"
            ends = ["bar.left"]
            [[node]]
            name = "soil"
            kind = "dashpot"
            damping = "1"
            ends = ["bar.right"]
            "#,
            "3",
        );
        let text = render(&r);
        let energy = row(&text, "energy");
        for cell in ["1/2 = 0.5", "work 0 − dissipated 1/2 = 0.5", "exact"] {
            assert!(energy.contains(cell), "{cell:?} not in {energy}");
        }
    }

    /// The pile driven at a prescribed velocity into a dashpot soil: work
    /// done on it and energy dissipated, both nonzero; the balance
    /// `final = initial + work − dissipated` holds exactly (P-002, P-006),
    /// so the report says `exact` (a wrong sign of either term would say
    /// VIOLATED).
    #[test]
    fn energy_balance_counts_work_and_dissipation() {
        let toml = include_str!("../../examples/scenes/pile-hammer-blow.toml");
        let r = report_of(toml, "12");
        assert!(!r.energy.work.value.is_zero());
        assert!(!r.energy.dissipated.value.is_zero());
        let text = render(&r);
        let energy = row(&text, "energy");
        assert!(energy.contains("work "), "{energy}");
        let balance = energy.rsplit('┆').next().unwrap();
        assert_eq!(balance.trim_matches(['│', ' ']), "exact", "{energy}");
        assert!(!text.contains("VIOLATED"), "{text}");
    }

    fn style(all_digits: bool) -> Style {
        Style {
            exact: true,
            all_digits,
            abbreviated: std::cell::Cell::new(false),
        }
    }

    /// An exact value over 60 characters shows its decimal and the digits
    /// of its numerator and denominator, unless every digit is asked for;
    /// one of 60 characters is printed whole. By hand: `1/3^130`, 3^130 has
    /// 63 digits and `1/3^130 = 9.42403491...e-63`; `10^61 + 1` has 62
    /// digits and rounds to `1e61`; `1/10^57` is 60 characters.
    #[test]
    fn long_exact_values_are_abbreviated_unless_all_digits() {
        let third = Exact::input(BigRational::new(1.into(), BigInt::from(3).pow(130)));
        let s = style(false);
        assert_eq!(s.num(&third), "≈ 9.42403e-63 [1/63 digits]");
        assert!(s.abbreviated.get());
        assert_eq!(s.is(&third), "≈ 9.42403e-63 [1/63 digits]");
        let big = Exact::input(BigRational::from_integer(BigInt::from(10).pow(61) + 1));
        assert_eq!(s.num(&big), "≈ 1e61 [62 digits]");
        let s = style(false);
        let short = Exact::input(BigRational::new(1.into(), BigInt::from(10).pow(57)));
        assert_eq!(short.text().len(), 60);
        assert_eq!(s.num(&short), format!("{} = 1e-57", short.text()));
        assert_eq!(s.is(&short), format!("= {} = 1e-57", short.text()));
        assert!(!s.abbreviated.get());
        let all = style(true);
        let whole = all.num(&third);
        assert!(
            whole.starts_with("1/") && whole.ends_with(" ≈ 9.42403e-63"),
            "{whole}"
        );
        assert!(!all.abbreviated.get());
    }

    /// The note on abbreviated values heads a report that has some, and
    /// only such a report: the chain of three bodies at t = 12 has event
    /// times of hundreds of digits, the seed's Example 1 none over 60
    /// characters.
    #[test]
    fn the_note_on_long_values_heads_a_report_that_has_them() {
        use crate::engine::SolveOptions;
        use crate::scene::Scene;
        let note = "values over 60 characters";
        let chain = Scene::from_toml_str(
            include_str!("../../examples/scenes/chain-of-three-bodies.toml"),
            "chain",
        )
        .expect("the benchmark scene");
        let sol = chain
            .solve::<BigRational>(&SolveOptions::until(BigRational::from_integer(12.into())))
            .expect("within the budget");
        let report = Report::new(&sol, &[]);
        let short = render_with(&report, &TextOptions::default());
        assert_eq!(
            short.lines().nth(2).map(|l| l.starts_with(note)),
            Some(true)
        );
        assert!(short.contains(" digits]"));
        let whole = render_with(&report, &TextOptions::default().with_all_digits(true));
        assert!(!whole.contains(note) && !whole.contains(" digits]"));
        assert!(whole.len() > short.len());
        let seed = Scene::seed_example_1();
        let sol = seed
            .solve::<BigRational>(&SolveOptions::until(BigRational::from_integer(6.into())))
            .expect("within the budget");
        assert!(!render(&Report::new(&sol, &[])).contains(note));
    }
}
