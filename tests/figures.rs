//! The figures are well-formed SVG with the elements they promise: one
//! filled polygon and one outline (its fronts) per state domain, a marker
//! per collision and separation at each end of its constraint, the legend;
//! plots draw steps as steps, through every breakpoint.

use exactwave::engine::{SolveOptions, solve};
use exactwave::number::{BigRational, parse_exact};
use exactwave::render::figure::lattice::{LatticeOptions, lattice_svg};
use exactwave::render::figure::plot::{
    energy_panel, force_panel, gap_panel, history_panel, panels_svg, profile_panels,
};
use exactwave::results::{Quantity, Solution, TransitionKind};
use exactwave::scene::Scene;

fn q(s: &str) -> BigRational {
    parse_exact(s).unwrap()
}

fn example_1(until: &str) -> Solution<BigRational> {
    let scene = Scene::seed_example_1();
    solve(
        &scene.network,
        "seed example 1",
        &SolveOptions::until(q(until)),
    )
    .unwrap()
}

fn texts(doc: &roxmltree::Document) -> Vec<String> {
    doc.descendants()
        .filter(|n| n.has_tag_name("text"))
        .map(|n| n.text().unwrap_or("").trim().to_string())
        .collect()
}

fn count(doc: &roxmltree::Document, tag: &str, attr: &[(&str, &str)]) -> usize {
    doc.descendants()
        .filter(|n| n.has_tag_name(tag) && attr.iter().all(|(k, v)| n.attribute(*k) == Some(*v)))
        .count()
}

/// Markers per kind: one per end of the constraint at each transition.
fn markers(sol: &Solution<BigRational>, kind: TransitionKind) -> usize {
    sol.transitions
        .iter()
        .filter(|t| t.kind == kind)
        .map(|t| sol.network.node(t.node).ends.len())
        .sum()
}

#[test]
fn lattice_has_every_domain_front_marker_and_the_legend() {
    let sol = example_1("6");
    let svg = lattice_svg(&sol, &LatticeOptions::default().with_labels()).unwrap();
    let doc = roxmltree::Document::parse(&svg).expect("well-formed SVG");
    let domains: usize = sol.network.segment_ids().map(|s| sol.domain_count(s)).sum();
    // 66 + 122 + 120 (the counts of `solve`).
    assert_eq!(domains, 308);
    assert_eq!(count(&doc, "polygon", &[]), domains);
    // Fronts: one line each (the emissions before the horizon), plus the
    // legend's sample line.
    let before = |l: &exactwave::results::History<BigRational>| {
        l.emissions.iter().filter(|(e, _)| *e < sol.until).count()
    };
    let emitted: usize = sol.lines.iter().map(before).sum();
    let fronts = count(&doc, "polyline", &[("stroke", "#141414")]);
    assert_eq!(fronts, emitted + 1);
    // Collisions: filled 10 x 10 squares; separations: stroked circles.
    let squares = count(
        &doc,
        "rect",
        &[("width", "10"), ("height", "10"), ("fill", "#000000")],
    );
    assert_eq!(squares, markers(&sol, TransitionKind::Collision) + 1);
    let circles = count(&doc, "circle", &[("stroke", "#000000")]);
    assert_eq!(circles, markers(&sol, TransitionKind::Separation) + 1);
    let t = texts(&doc);
    for word in [
        "front",
        "segment end",
        "collision",
        "separation",
        "strain ε",
        "I0",
        "II0",
        "III2",
    ] {
        assert!(t.iter().any(|x| x == word), "no text {word:?} in {t:?}");
    }
    assert!(t.iter().any(|x| x == "x along the line of bodies"));
}

/// A window shows only the domains that meet it, clipped to it.
#[test]
fn lattice_window_draws_only_what_meets_it() {
    let sol = example_1("6");
    let opts = LatticeOptions::default().window(Some(q("1")), Some(q("2")));
    let doc_text = lattice_svg(&sol, &opts).unwrap();
    let doc = roxmltree::Document::parse(&doc_text).unwrap();
    let meeting: usize = sol
        .network
        .segment_ids()
        .map(|s| {
            sol.domains(s)
                .iter()
                .filter(|d| {
                    let (lo, hi) = d.time_span();
                    hi > q("1") && lo < q("2")
                })
                .count()
        })
        .sum();
    assert!(meeting < 308);
    assert_eq!(count(&doc, "polygon", &[]), meeting);
}

/// A branched network (three rods welded at one node) is drawn segment by
/// segment, and says so on its axis.
#[test]
fn lattice_of_a_branched_network_says_what_it_draws() {
    let text = r#"
        until = "2"
        [[segment]]
        name = "a"
        length = "1"
        area = "1"
        velocity = "1"
        [[segment]]
        name = "b"
        length = "1"
        area = "1"
        [[segment]]
        name = "c"
        length = "1/2"
        area = "2"
        [[node]]
        name = "fa"
        kind = "free"
        ends = ["a.left"]
        [[node]]
        name = "y"
        kind = "weld"
        ends = ["a.right", "b.left", "c.left"]
        [[node]]
        name = "fb"
        kind = "free"
        ends = ["b.right"]
        [[node]]
        name = "wall"
        kind = "barrier"
        ends = ["c.right"]
    "#;
    let scene = Scene::from_toml_str(text, "y").unwrap();
    let sol: Solution<BigRational> =
        solve(&scene.network, "y", &SolveOptions::until(q("2"))).unwrap();
    let svg = lattice_svg(&sol, &LatticeOptions::default()).unwrap();
    let doc = roxmltree::Document::parse(&svg).unwrap();
    let domains: usize = sol.network.segment_ids().map(|s| sol.domain_count(s)).sum();
    assert_eq!(count(&doc, "polygon", &[]), domains);
    assert!(
        texts(&doc)
            .iter()
            .any(|t| t.starts_with("x: segments side by side in scene order"))
    );
}

/// `points` of the first curve drawn in the plot colour.
fn curve_points(doc: &roxmltree::Document, colour: &str) -> Vec<Vec<(f64, f64)>> {
    doc.descendants()
        .filter(|n| {
            n.has_tag_name("polyline")
                && n.attribute("stroke") == Some(colour)
                && n.attribute("stroke-width") == Some("2")
        })
        .map(|n| {
            n.attribute("points")
                .unwrap()
                .split_whitespace()
                .map(|p| {
                    let (x, y) = p.split_once(',').unwrap();
                    (x.parse().unwrap(), y.parse().unwrap())
                })
                .collect()
        })
        .collect()
}

const BLUE: &str = "#2166AC";

/// A strain-gauge history is drawn as steps: two points per step (its
/// start and the next step's time), the jumps vertical.
#[test]
fn history_plot_draws_each_step() {
    let sol = example_1("6");
    let rod2 = sol.network.find_segment("rod2").unwrap();
    let steps = sol.section_history(rod2, &q("1/5"), Quantity::Strain);
    let panel = history_panel(&sol, rod2, &q("1/5"), Quantity::Strain);
    let svg = panels_svg(&[panel], (900, 520)).unwrap();
    let doc = roxmltree::Document::parse(&svg).unwrap();
    let curves = curve_points(&doc, BLUE);
    // The curve and its legend sample.
    assert_eq!(curves.len(), 2);
    let p = &curves[0];
    assert_eq!(p.len(), 2 * steps.len());
    for w in p.chunks(2).collect::<Vec<_>>().windows(2) {
        // The end of one step and the start of the next share their x.
        assert_eq!(w[0][1].0, w[1][0].0);
    }
    assert!(texts(&doc).iter().any(|t| t == "rod2 x = 1/5"));
}

#[test]
fn gap_force_profile_and_energy_plots_have_their_curves_and_legends() {
    let sol = example_1("6");
    let contact = sol.network.find_node("contact").unwrap();
    let cases = [
        (vec![gap_panel(&sol, contact)], vec!["gap at contact"]),
        (vec![force_panel(&sol, contact)], vec!["N at contact"]),
        (
            profile_panels(&sol, &q("29/10")),
            vec!["velocity", "strain"],
        ),
        (vec![energy_panel(&sol)], vec!["rod1", "rod2+rod3", "total"]),
    ];
    for (panels, names) in cases {
        let svg = panels_svg(&panels, (900, 520 * panels.len() as u32)).unwrap();
        let doc = roxmltree::Document::parse(&svg).unwrap();
        let t = texts(&doc);
        for name in names {
            assert!(t.iter().any(|x| x == name), "no legend {name:?} in {t:?}");
        }
        assert!(!curve_points(&doc, BLUE).is_empty());
    }
}

/// The HTML report is one offline page: well-formed, no scripts, nothing
/// fetched; the five tables, the diagram, one gap-and-force figure per
/// constraint, the energy and the profile.
#[test]
fn html_report_is_self_contained_with_every_part() {
    let sol = example_1("6");
    let report = exactwave::render::Report::new(&sol, &[]);
    let page = exactwave::render::figure::html::report_html(&sol, &report).unwrap();
    let options = roxmltree::ParsingOptions {
        allow_dtd: true,
        ..Default::default()
    };
    let doc = roxmltree::Document::parse_with_options(&page, options).expect("well-formed");
    assert_eq!(count(&doc, "table", &[]), 5);
    let svgs = doc
        .descendants()
        .filter(|n| n.tag_name().name() == "svg")
        .count();
    assert_eq!(svgs, 1 + 2 + 2);
    assert!(doc.descendants().all(|n| !n.has_tag_name("script")));
    assert!(
        doc.descendants()
            .all(|n| n.attribute("src").is_none() && n.attribute("href").is_none())
    );
    assert!(page.contains("<td>37/20</td><td>1.850000</td>"));
    // One gap-and-force figure per constraint, none for the free end or
    // the weld (the seed has two of each, so the count alone cannot tell).
    for node in ["contact", "barrier"] {
        assert!(page.contains(&format!("Gap and force at {node} (exact breakpoints).")));
    }
    for node in ["striker_tail", "step"] {
        assert!(!page.contains(&format!("Gap and force at {node} ")));
    }
}

/// With `displacements` and `rigid` the diagram adds, per segment end, the
/// path of the section (solid) and of its body's rigid motion (dashed),
/// each explained in the legend.
#[test]
fn lattice_shows_end_paths_and_rigid_motions_on_request() {
    let sol = example_1("6");
    let opts = LatticeOptions::default().with_paths(true);
    let svg = lattice_svg(&sol, &opts).unwrap();
    let doc = roxmltree::Document::parse(&svg).unwrap();
    // Six segment ends, one solid path each, plus the legend's sample.
    assert_eq!(count(&doc, "polyline", &[("stroke", "#00823C")]), 6 + 1);
    let dashes = doc
        .descendants()
        .filter(|n| n.attribute("stroke") == Some("#783CA0"))
        .count();
    assert!(dashes > 6, "dashed rigid paths: {dashes} pieces");
    let t = texts(&doc);
    for word in ["end path x + u(t)", "rigid motion x + D(t)"] {
        assert!(t.iter().any(|x| x == word), "no text {word:?}");
    }
}
