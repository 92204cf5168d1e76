//! Regime maps: a boundary known in closed form, located by exact
//! bisection (P-012), and the `exactwave map` command.

use assert_cmd::cargo::cargo_bin_cmd;
use exactwave::number::{BigRational, parse_exact};
use exactwave::sweep::map::{Axis, Measure, boundaries, solve_map};
use exactwave::sweep::{SweepOptions, Template};

const BAR: &str = "examples/templates/bar-toward-wall.toml";

fn q(s: &str) -> BigRational {
    parse_exact(s).unwrap()
}

/// A bar at velocity v towards a wall at gap g (P-012): the gap g - v t
/// closes iff v > 0, so the number of collisions is 0 for v <= 0 and 1 for
/// v > 0 (the bar leaves the wall after 2 L / c). On the grid v = -1, -1/3,
/// 1/3, 1 the change is between -1/3 and 1/3; bisection to width 1/64 asks
/// v = 0 (0 collisions: a = 0), then 1/6, 1/12, 1/24, 1/48, 1/96 (each 1
/// collision: b moves down), and stops at [0, 1/96], width 1/96 <= 1/64.
/// The true change, at v = 0+, lies inside.
#[test]
fn a_boundary_known_in_closed_form_is_bracketed_exactly() {
    let t = Template::from_file(BAR, &[]).unwrap();
    let x = Axis::evenly("v", &q("-1"), &q("1"), 4);
    let y = Axis::evenly("g", &q("1/1000"), &q("1/100"), 2);
    let options = SweepOptions::default();
    let map = solve_map(&t, x, y, Measure::Collisions, &options, &|| ());
    let expected = [0, 0, 0, 0, 1, 1, 1, 1].map(|n: i64| Some(BigRational::from_integer(n.into())));
    assert_eq!(map.values, expected);
    assert_eq!(map.count(exactwave::sweep::PointStatus::Proven), 8);
    let found = boundaries(&t, &map, &q("1/64"), &options);
    assert_eq!(found.len(), 2, "{found:?}");
    for (b, g) in found.iter().zip(["1/1000", "1/100"]) {
        assert_eq!(b.along, "v");
        assert_eq!(b.at, ("g".to_string(), q(g)));
        assert_eq!((b.a.clone(), b.b.clone()), (q("0"), q("1/96")));
        assert_eq!(
            (b.measure_a.clone(), b.measure_b.clone()),
            (Some(q("0")), Some(q("1")))
        );
        assert!(b.resolved);
    }
}

#[test]
fn the_map_command_writes_an_svg_and_the_boundaries() {
    let dir = std::env::temp_dir().join(format!("exactwave-map-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (svg, csv) = (dir.join("m.svg"), dir.join("b.csv"));
    cargo_bin_cmd!("exactwave")
        .args([
            "map",
            BAR,
            "--x",
            "v=-1:1:4",
            "--y",
            "g=1/1000:1/100:2",
            "--color",
            "collisions",
        ])
        .args(["--width", "1/64", "-o"])
        .arg(&svg)
        .arg("--boundaries")
        .arg(&csv)
        .assert()
        .success();
    let text = std::fs::read_to_string(&svg).unwrap();
    let doc = roxmltree::Document::parse(&text).expect("well-formed SVG");
    let labels: Vec<&str> = doc
        .descendants()
        .filter(|n| n.has_tag_name("text"))
        .filter_map(|n| n.text())
        .map(str::trim)
        .collect();
    // The title, both axis captions, the legend's heading and its values.
    for label in [
        "bar toward a wall: collisions",
        "v",
        "g",
        "collisions",
        "0",
        "1",
    ] {
        assert!(labels.contains(&label), "{label} in {labels:?}");
    }
    let rows = std::fs::read_to_string(&csv).unwrap();
    assert_eq!(
        rows,
        "along,at,at_value,a,a_decimal,b,b_decimal,measure_a,measure_b,resolved\n\
         v,g,1/1000,0,0.000000000,1/96,0.010416667,0,1,true\n\
         v,g,1/100,0,0.000000000,1/96,0.010416667,0,1,true\n"
    );
}

/// With a budget of one event, a bar moving toward the wall (v = 1/3, 1)
/// closes the gap (one event) and runs out at its next front arrival: not
/// proven. A bar moving away (v = -1, -1/3) makes no event and is proven
/// at once with 0 collisions. So the only pair across the change, (-1/3,
/// 1/3) at each g, has one unknown end: listed unresolved, not bisected.
/// Pairs of two unknown points, such as (1/3, 1), are not listed (the grey
/// cells say all there is). The grey cells are counted in the legend and a
/// note on stderr says how to prove them.
#[test]
fn points_beyond_the_budget_are_grey_and_their_boundaries_unresolved() {
    let dir = std::env::temp_dir().join(format!("exactwave-map-budget-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (svg, csv) = (dir.join("m.svg"), dir.join("b.csv"));
    let out = cargo_bin_cmd!("exactwave")
        .args(["map", BAR, "--x", "v=-1:1:4", "--y", "g=1/1000:1/100:2"])
        .args(["--color", "collisions", "--max-events", "1", "-o"])
        .arg(&svg)
        .arg("--boundaries")
        .arg(&csv)
        .assert()
        .success();
    let err = String::from_utf8_lossy(&out.get_output().stderr).into_owned();
    assert!(
        err.contains("note: 4 of 8 points not proven within --max-events 1"),
        "{err}"
    );
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(text.contains("not proven (budget): 4"), "legend");
    let rows = std::fs::read_to_string(&csv).unwrap();
    assert_eq!(
        rows,
        "along,at,at_value,a,a_decimal,b,b_decimal,measure_a,measure_b,resolved\n\
         v,g,1/1000,-1/3,-0.333333333,1/3,0.333333333,0,,false\n\
         v,g,1/100,-1/3,-0.333333333,1/3,0.333333333,0,,false\n"
    );
}

#[test]
fn bad_map_input_names_every_problem_and_exits_2() {
    let out = cargo_bin_cmd!("exactwave")
        .args([
            "map", BAR, "--x", "v=1:0:4", "--y", "v=0:1:1", "--color", "speed",
        ])
        .args(["--width", "0", "--boundaries", "b.csv"])
        .assert()
        .code(2);
    let err = String::from_utf8_lossy(&out.get_output().stderr).into_owned();
    for words in [
        "option --x",
        "option --y",
        "\"speed\" is not a measure (known: repeated_collisions",
        "option --width: must be > 0",
    ] {
        assert!(err.contains(words), "{words}\n{err}");
    }
}

/// Runs a map command that must fail with exit 2 and checks that stderr
/// has each of `expected`.
fn refused_map(args: &[&str], expected: &[&str]) {
    let out = cargo_bin_cmd!("exactwave")
        .arg("map")
        .arg(BAR)
        .args(args)
        .assert()
        .code(2);
    let err = String::from_utf8_lossy(&out.get_output().stderr).into_owned();
    for words in expected {
        assert!(err.contains(words), "{words}\nin\n{err}");
    }
}

/// An axis has at most as many values as a sweep's range, and a map at most
/// MAX_CELLS cells, both refused before any value is made: N = 2^64 - 1
/// panicked on the allocation (exit 101), 20,000 × 20,000 asked for
/// 25.6 GB.
#[test]
fn an_axis_or_a_map_too_large_is_refused_with_exit_2() {
    for n in ["18446744073709551615", "99999999999999999999999", "1000001"] {
        refused_map(
            &["--x", &format!("v=-1:1:{n}"), "--y", "g=1:2:2"],
            &[&format!(
                "option --x \"v=-1:1:{n}\": N = {n}: an axis has at most 1000000 values"
            )],
        );
    }
    refused_map(
        &["--x", "v=-1:1:20000", "--y", "g=1:2:20000"],
        &[
            "option --x \"v=-1:1:20000\" --y \"g=1:2:20000\": together make 400000000 cells; \
           a map has at most 1000000",
        ],
    );
}

/// More threads than 256 (on a machine of fewer cores) are refused, as by
/// `sweep`: 3000 took 15 s for a map of six points.
#[test]
fn map_jobs_beyond_the_maximum_are_refused_with_exit_2() {
    refused_map(
        &["--x", "v=-1:1:3", "--y", "g=1:2:2", "--jobs", "3000"],
        &["option --jobs: must be at most 256 (256, or the cores when there are more"],
    );
}

/// A width that the bisection reaches only after more than MAX_HALVINGS
/// halvings of a cell is refused before anything is solved: 1e-1000 (3322
/// halvings of v's cells of 1) ran past a minute.
#[test]
fn a_width_beyond_max_halvings_is_refused_with_exit_2() {
    let boundaries = "never-written.csv";
    let map = ["--x", "v=-1:1:3", "--y", "g=1:2:2", "--color", "collisions"];
    refused_map(
        &[
            &map[..],
            &["--boundaries", boundaries, "--width", "1e-1000"],
        ]
        .concat(),
        &[
            "option --width: 1e-1000: takes 3322 halvings of the cells' side 1 along v; \
           at most 200 are made",
        ],
    );
    assert!(!std::path::Path::new(boundaries).exists());
}

/// A --param that fixes an axis' parameter is refused (the axis silently
/// replaced it), and so is an axis over a parameter no expression uses,
/// named by its option.
#[test]
fn a_param_of_an_axis_or_an_unused_axis_is_refused_with_exit_2() {
    refused_map(
        &[
            "--x", "v=-1:1:3", "--y", "g=1:2:2", "--param", "v=1", "--param", "g=5",
        ],
        &[
            "option --param \"v=1\": fixes \"v\", the parameter of --x",
            "option --param \"g=5\": fixes \"g\", the parameter of --y",
        ],
    );
    refused_map(
        &["--x", "v=-1:1:3", "--y", "zz=1:2:2"],
        &["option --y \"zz=1:2:2\": names \"zz\", which no expression of the template uses"],
    );
}

/// `--width` shapes only the boundaries' bisection: without
/// `--boundaries` it is refused, not ignored (it was, its default not
/// told from a given value).
#[test]
fn a_width_without_boundaries_is_refused_with_exit_2() {
    refused_map(
        &[
            "--x",
            "v=-1:1:3",
            "--y",
            "g=1:2:2",
            "--color",
            "collisions",
            "--width",
            "1/64",
        ],
        &[
            "option --width: applies to --boundaries (the boundaries' bisection), which is not given",
        ],
    );
}
