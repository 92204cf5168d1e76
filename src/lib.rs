//! exactwave solves longitudinal elastic waves in rod systems exactly.
//!
//! # Bird's-eye view
//!
//! A scene (segments, junctions, contacts, barriers, initial state) goes in;
//! a [`results::Solution`] comes out, holding every wave front that every
//! segment end emitted, with its exact time and amplitude. Along
//! characteristics the wave equation is solved exactly by d'Alembert's
//! method, so a piecewise-constant state stays piecewise constant and every
//! amplitude and event time is a rational number (P-003): the engine only
//! adds, multiplies, divides and compares. The physics, sign conventions and
//! switching rules are those of P-000 (`proofs/P-000-model.md`, the model
//! in the project's words); their derivations are in `proofs/` (ids
//! `P-001-…`).
//!
//! ```text
//! scene file ──raw──▶ scene::raw ──validate──▶ network::Network
//!                                                   │
//!                       number::Number (BigRational, …)
//!                                                   ▼
//!                                    engine::solve ──▶ results::Solution
//!                                                   │
//!                                render::Report ◀───┘ ──▶ text, JSON
//! ```
//!
//! # Code map
//!
//! - [`number`]: the [`number::Number`] trait the engine is generic over
//!   (field operations, a total order, a sign, and `coincides` for
//!   inexact backends), with three instances: `BigRational` (the
//!   reference, with num-rational's own operators), [`number::SmallRational`]
//!   (exact in machine words, promoted to dashu's big rationals only when
//!   a result does not fit; the CLI's default) and `f64` (with a documented
//!   tolerance). The two exact backends share no arithmetic, so their
//!   bit-for-bit agreement is a real cross-check. Each backend names how it
//!   adds the results layer's long sums ([`number::Accumulator`]): pairwise
//!   for `BigRational` and `f64`, over one common denominator for
//!   `SmallRational` (P-003-sums). [`number::Enclosure`] holds an exact
//!   value in an outward-rounded `f64` interval (P-019-enclosure). Also
//!   exact parsing of `"37/20"` / `"0.2"` and exact decimal rendering.
//! - [`network`]: the rod network. Segments are the edges and nodes
//!   (junctions and constraints) the vertices of a petgraph graph, behind
//!   the typed ids [`network::SegmentId`] and [`network::NodeId`];
//!   [`network::NetworkBuilder`] checks a whole network at once and returns
//!   every [`network::Problem`] found. petgraph types never appear in the
//!   public API.
//! - [`scene`]: scene files. [`scene::raw`] is the serde layer (every field
//!   optional, unknown keys kept); validation turns it into a
//!   [`scene::Scene`] or a list of problems, each naming its item and field.
//!   A segment given in pieces of initial state becomes its pieces joined
//!   by transparent welds (P-015); what the exact model cannot hold
//!   (lumped masses, springs, tapers) is refused here (P-017). The seed's
//!   Example 1 is embedded here.
//! - [`engine`]: the event loop. Each segment is a pair of delay lines
//!   ([`engine::line`]); nodes apply the scattering rules of
//!   [`engine::junction`] (P-001; dashpot, absorbing and prescribed ends:
//!   P-014, P-016, a history's steps being events too); [`engine::queue`] orders the closed set of
//!   [`engine::event::Event`]s by exact time with a deterministic tie order.
//!   An open constraint's gap (`gap.rs`) is summed exactly only when its
//!   enclosure cannot decide a closure (P-019-lazy-gap).
//!   The loop stops between instants and never depends on the horizon, so
//!   a run can go on ([`engine::ContinuedRun`]): the run to the end of
//!   impact (`to_the_end.rs`) continues one run while its certificate
//!   waits. `estimate.rs` refuses runaway runs before solving (work estimate
//!   `⌈2 Σ until/τ⌉`, neither a lower nor an upper bound: P-013).
//! - [`results`]: plain data ([`results::Solution`], line
//!   [`results::History`]s, transitions) and what is derived from it: the
//!   state at any section and time, the state domains of the x–t plane
//!   (in time order with the seed's labels, P-081), per-segment extremes,
//!   energy, momentum, impulses and gaps, the history at a section
//!   (P-083), the profile along a segment, and bodies with their momenta,
//!   energies and coefficients of restitution (P-082); curves over time
//!   (a body's energy and momentum, a gap) carried from `t = 0` between
//!   their kinks (P-082-carried).
//! - [`render`]: a [`render::Report`] read off a solution, printed as text
//!   tables or as JSON (the stable machine interface); tables for
//!   publication (Markdown, LaTeX booktabs, CSV, HTML: `table.rs`), the
//!   streamed state-domain table with the seed's labels, section histories,
//!   and [`render::figure`]: the characteristics diagram, plots and the
//!   self-contained HTML report, as SVG drawn with plotters.
//! - [`sweep`]: parameter sweeps and regime maps. A scene template's number
//!   fields are exact expressions of named parameters (`"1 - l1 - l2"`,
//!   `"lambda^2"`), loaded point by point through the scene loader; the
//!   Cartesian grid is solved on all cores (rayon), each point to its
//!   proven end of impact, one plain-data row per point in grid order;
//!   [`sweep::map`] colours a plane of two parameters and bisects the
//!   boundaries of an integer measure exactly (P-012).
//! - `baseline`: what exactwave is measured against — a finite-difference
//!   grid method (lumped-mass leapfrog) and the fixed benchmark scenes. No
//!   other module uses it, and it is not public API (`#[doc(hidden)]`:
//!   the speed report and the tests use it).
//! - `main.rs`: the `exactwave` command line (clap), the only place with I/O
//!   and with `anyhow`; `commands.rs` beside it holds the table and figure
//!   subcommands (`domains`, `history`, `lattice`, `plot`, `report`),
//!   `sweep_cli.rs` and `map_cli.rs` the `sweep` and `map` subcommands.
//!
//! # Features
//!
//! - `cli` (default): the `exactwave` binary and what only it uses (clap,
//!   anyhow, shell completions, the man page); implies `text`.
//! - `text`: the text report (`render::render_text`, tables by
//!   comfy-table).
//!
//! A library user who wants neither depends on the crate with
//! `default-features = false`: JSON reports ([`render::render_json`]) and
//! everything else remain.
//!
//! # Invariants
//!
//! - The engine does no I/O and never rounds: with an exact `Number`, every
//!   value it produces is exact.
//! - All events of one instant are applied before any node decides, and a
//!   node decides once per instant from its updated incoming waves
//!   (P-000, Switching rules). The tie order of the queue fixes the order of the work,
//!   never a result; iteration order is deterministic everywhere (scene
//!   order of segments and nodes, `Vec`s and `BTreeMap`s, no hashing).
//! - A front is stored only where an outgoing value changes: zero-amplitude
//!   fronts are never created, so coincident fronts never multiply the work.
//! - Every segment has `tau > 0`, so what a node emits at `t` arrives
//!   somewhere strictly after `t` (P-005).
//! - Results are derived from the line histories alone; the energy and
//!   momentum accounts recompute from those histories rather than trusting
//!   the engine's bookkeeping (P-002, P-006).
//! - Rendering reads only results. A report's long walks (each segment's
//!   domains, each line's integrals for the impulses and end displacements,
//!   each segment's profile at `until` for the bodies, the energy at
//!   `until` and, when read there, the end-of-impact certificate,
//!   P-011-until) run in two halves side by side once a run has about a
//!   thousand emissions, the calling thread working on one while a thread
//!   of rayon's pool works on the other (a smaller report stays on the
//!   calling thread and does not start the pool); each part is a pure
//!   function of the solution, so the report is the same whatever the
//!   scheduling. A report holds its numbers as exact values; their texts
//!   are written when a renderer first asks for one ([`render::Exact::text`]).
//! - A figure decides exactly what it shows and rounds only where it
//!   draws: the diagram's domains are the index's exact ones, their
//!   polygons computed in floats (P-009-drawn), so no figure does exact
//!   arithmetic per domain.
//! - Exact backends agree bit for bit: `SmallRational` and `BigRational`
//!   give identical histories (checked by proptests on the arithmetic and
//!   by the speed report on every benchmark scene).
//!
//! # Example
//!
//! ```
//! use exactwave::engine::SolveOptions;
//! use exactwave::number::{BigRational, Number};
//! use exactwave::scene::Scene;
//!
//! let scene = Scene::seed_example_1();
//! let until = scene.until.clone().unwrap();
//! let sol = scene.solve::<BigRational>(&SolveOptions::until(until)).unwrap();
//! let contact = scene.network.find_node("contact").unwrap();
//! let times: Vec<String> = sol.transitions_of(contact).map(|t| t.time.exact_text()).collect();
//! // Impact at 0, separation at 4/5, the second collision at exactly 37/20.
//! assert_eq!(times, ["0", "4/5", "37/20", "14/5"]);
//! ```

#![warn(missing_docs)]

/// The README's Rust blocks run as doctests, so that it cannot drift.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;

// The project's own measuring stick (the grid method and the benchmark
// scenes of the speed report): not part of the public API, hidden from the
// docs, and free to change in any release.
#[doc(hidden)]
pub mod baseline;
pub mod engine;
pub mod network;
pub mod number;
pub mod render;
pub mod results;
pub mod scene;
pub mod sweep;
