//! The JSON domain listing (`exactwave domains --format json`) is exactly
//! its definition (P-081): every state domain of positive area in
//! `0 < t < until` of every segment, labelled in time order, with the right
//! states and polygon. Checked against an independent enumeration written
//! here: every pair of constant pieces of the two line histories is
//! intersected with the strip by brute-force vertex enumeration (all
//! crossings of the eight boundary lines that satisfy every inequality,
//! then an exact convex hull), in the `(x, t)` plane directly.

mod common;

use std::cmp::Ordering;

use common::{Spec, WILD, any_scene, text};
use exactwave::number::BigRational;
use exactwave::render::write_domains_json;
use exactwave::results::{History, Solution};
use num_traits::{One, Signed, Zero};
use proptest::prelude::*;
use proptest::test_runner::Config;

type Q = BigRational;
type Point = (Q, Q);

/// `a x + b t <= k`.
struct Half {
    a: Q,
    b: Q,
    k: Q,
}

/// Constant pieces of a history: `(from, to, value)` in emission time,
/// `None` for unbounded.
fn pieces(h: &History<Q>) -> Vec<(Option<Q>, Option<Q>, Q)> {
    let mut out = Vec::new();
    let mut from = None;
    let mut value = h.initial.clone();
    for (t, v) in &h.emissions {
        out.push((from, Some(t.clone()), value));
        from = Some(t.clone());
        value = v.clone();
    }
    out.push((from, None, value));
    out
}

fn cross(o: &Point, a: &Point, b: &Point) -> Q {
    (&a.0 - &o.0) * (&b.1 - &o.1) - (&a.1 - &o.1) * (&b.0 - &o.0)
}

/// Andrew's monotone chain, exact, without collinear points.
fn hull(mut p: Vec<Point>) -> Vec<Point> {
    p.sort();
    p.dedup();
    if p.len() < 3 {
        return p;
    }
    let mut lower: Vec<Point> = Vec::new();
    for q in &p {
        while lower.len() >= 2
            && !cross(&lower[lower.len() - 2], &lower[lower.len() - 1], q).is_positive()
        {
            lower.pop();
        }
        lower.push(q.clone());
    }
    let mut upper: Vec<Point> = Vec::new();
    for q in p.iter().rev() {
        while upper.len() >= 2
            && !cross(&upper[upper.len() - 2], &upper[upper.len() - 1], q).is_positive()
        {
            upper.pop();
        }
        upper.push(q.clone());
    }
    lower.pop();
    upper.pop();
    lower.extend(upper);
    lower
}

fn twice_area(p: &[Point]) -> Q {
    (0..p.len()).fold(Q::zero(), |acc, i| {
        let (a, b) = (&p[i], &p[(i + 1) % p.len()]);
        acc + &a.0 * &b.1 - &b.0 * &a.1
    })
}

/// The polygon `{h : a x + b t <= k for all h}`, by vertex enumeration.
fn polygon(halves: &[Half]) -> Vec<Point> {
    let mut points = Vec::new();
    for (i, p) in halves.iter().enumerate() {
        for q in &halves[i + 1..] {
            let det = &p.a * &q.b - &p.b * &q.a;
            if det.is_zero() {
                continue;
            }
            let x = (&p.k * &q.b - &p.b * &q.k) / &det;
            let t = (&p.a * &q.k - &p.k * &q.a) / &det;
            if halves.iter().all(|h| &h.a * &x + &h.b * &t <= h.k) {
                points.push((x, t));
            }
        }
    }
    hull(points)
}

/// One expected domain: the polygon and its two waves.
struct Expected {
    f: Q,
    phi: Q,
    vertices: Vec<Point>,
}

/// Every domain of positive area of one segment, by brute force.
fn enumerate(sol: &Solution<Q>, s: exactwave::network::SegmentId) -> Vec<Expected> {
    let seg = sol.network.segment(s);
    let (len, c) = (&seg.length, &seg.wave_speed);
    let tau = len / c;
    let one = Q::one();
    let mut strip = vec![
        Half {
            a: -&one,
            b: Q::zero(),
            k: Q::zero(),
        },
        Half {
            a: one.clone(),
            b: Q::zero(),
            k: len.clone(),
        },
        Half {
            a: Q::zero(),
            b: -&one,
            k: Q::zero(),
        },
        Half {
            a: Q::zero(),
            b: one.clone(),
            k: sol.until.clone(),
        },
    ];
    let mut out = Vec::new();
    let f_pieces = pieces(sol.f_line(s));
    let phi_pieces = pieces(sol.phi_line(s));
    for (s_lo, s_hi, f) in &f_pieces {
        for (r_lo, r_hi, phi) in &phi_pieces {
            // A quick necessary condition: eta - xi = (2 x - L) / c lies in
            // [-tau, tau], so the bands can meet only if r_lo - s_hi < tau
            // and r_hi - s_lo > -tau.
            if let (Some(r_lo), Some(s_hi)) = (r_lo, s_hi)
                && r_lo - s_hi >= tau
            {
                continue;
            }
            if let (Some(r_hi), Some(s_lo)) = (r_hi, s_lo)
                && r_hi - s_lo <= -&tau
            {
                continue;
            }
            let mut halves: Vec<Half> = std::mem::take(&mut strip);
            let base = halves.len();
            // t - x/c >= s_lo  <=>  x - c t <= -c s_lo; t - x/c <= s_hi.
            if let Some(s_lo) = s_lo {
                halves.push(Half {
                    a: one.clone(),
                    b: -c,
                    k: -(c * s_lo),
                });
            }
            if let Some(s_hi) = s_hi {
                halves.push(Half {
                    a: -&one,
                    b: c.clone(),
                    k: c * s_hi,
                });
            }
            // t - (L - x)/c >= r_lo  <=>  -x - c t <= -(c r_lo + L).
            if let Some(r_lo) = r_lo {
                halves.push(Half {
                    a: -&one,
                    b: -c,
                    k: -(c * r_lo + len),
                });
            }
            if let Some(r_hi) = r_hi {
                halves.push(Half {
                    a: one.clone(),
                    b: c.clone(),
                    k: c * r_hi + len,
                });
            }
            let vertices = polygon(&halves);
            halves.truncate(base);
            strip = halves;
            if vertices.len() >= 3 && !twice_area(&vertices).is_zero() {
                out.push(Expected {
                    f: f.clone(),
                    phi: phi.clone(),
                    vertices,
                });
            }
        }
    }
    // Time order (P-081): lowest time, then the smallest x there, then the
    // largest x there, larger first.
    let key = |d: &Expected| {
        let t = d.vertices.iter().map(|v| v.1.clone()).min().unwrap();
        let xs: Vec<Q> = d
            .vertices
            .iter()
            .filter(|v| v.1 == t)
            .map(|v| v.0.clone())
            .collect();
        (
            t,
            xs.iter().min().unwrap().clone(),
            xs.iter().max().unwrap().clone(),
        )
    };
    out.sort_by(|a, b| {
        let (ka, kb) = (key(a), key(b));
        ka.0.cmp(&kb.0).then(ka.1.cmp(&kb.1)).then(kb.2.cmp(&ka.2))
    });
    out
}

const ROMAN: [&str; 12] = [
    "I", "II", "III", "IV", "V", "VI", "VII", "VIII", "IX", "X", "XI", "XII",
];

fn parse(v: &serde_json::Value) -> Q {
    exactwave::number::parse_exact(v.as_str().expect("exact strings")).unwrap()
}

fn check(spec: &Spec) -> Result<(), TestCaseError> {
    let sol = spec.solve()?;
    let segments: Vec<_> = sol.network.segment_ids().collect();
    prop_assume!(segments.len() <= ROMAN.len());
    let mut json = Vec::new();
    write_domains_json(&sol, &segments, &mut json, &mut |_| {}).unwrap();
    let listing: serde_json::Value = serde_json::from_slice(&json).expect("valid JSON");
    let got = listing["segments"].as_array().unwrap();
    prop_assert_eq!(got.len(), segments.len());
    for (g, &s) in got.iter().zip(&segments) {
        let seg = sol.network.segment(s);
        prop_assert_eq!(g["name"].as_str().unwrap(), seg.name.as_str());
        let want = enumerate(&sol, s);
        // The enumeration itself tiles the strip.
        let area: Q = want
            .iter()
            .map(|d| twice_area(&d.vertices).abs())
            .sum::<Q>()
            / Q::from_integer(2.into());
        prop_assert_eq!(area, &seg.length * &sol.until);
        let domains = g["domains"].as_array().unwrap();
        prop_assert_eq!(domains.len(), want.len(), "segment {}", seg.name);
        let z = &seg.modulus * &seg.area / &seg.wave_speed;
        for (k, (d, w)) in domains.iter().zip(&want).enumerate() {
            prop_assert_eq!(
                d["label"].as_str().unwrap(),
                format!("{}{k}", ROMAN[s.index()])
            );
            prop_assert_eq!(d["f"].as_str().unwrap(), text(&w.f));
            prop_assert_eq!(d["phi"].as_str().unwrap(), text(&w.phi));
            prop_assert_eq!(
                d["strain"].as_str().unwrap(),
                text(&((&w.phi - &w.f) / &seg.wave_speed))
            );
            prop_assert_eq!(d["velocity"].as_str().unwrap(), text(&(&w.f + &w.phi)));
            prop_assert_eq!(d["force"].as_str().unwrap(), text(&(&z * (&w.phi - &w.f))));
            let vertices: Vec<Point> = d["vertices"]
                .as_array()
                .unwrap()
                .iter()
                .map(|p| (parse(&p[0]), parse(&p[1])))
                .collect();
            // The listed polygon, in its own order, is convex with no
            // repeated or collinear vertex, and has the expected vertices.
            let n = vertices.len();
            let turns: Vec<Ordering> = (0..n)
                .map(|i| {
                    cross(&vertices[i], &vertices[(i + 1) % n], &vertices[(i + 2) % n])
                        .cmp(&Q::zero())
                })
                .collect();
            prop_assert!(
                turns
                    .iter()
                    .all(|o| *o == turns[0] && *o != Ordering::Equal),
                "{}: not a strictly convex polygon: {:?}",
                d["label"],
                d["vertices"]
            );
            let mut sorted = vertices.clone();
            sorted.sort();
            let mut expected = w.vertices.clone();
            expected.sort();
            prop_assert_eq!(sorted, expected, "{} vertices", d["label"]);
            // And the state inside is the one listed.
            let inner = (
                vertices.iter().map(|v| v.0.clone()).sum::<Q>()
                    / Q::from_integer((n as i64).into()),
                vertices.iter().map(|v| v.1.clone()).sum::<Q>()
                    / Q::from_integer((n as i64).into()),
            );
            let st = sol.state_at(s, &inner.0, &inner.1);
            prop_assert_eq!((&st.f, &st.phi), (&w.f, &w.phi));
        }
    }
    Ok(())
}

fn config() -> Config {
    let cases = std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(12);
    Config {
        cases,
        failure_persistence: None,
        ..Config::default()
    }
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn json_domain_listing_equals_an_independent_enumeration(spec in any_scene(&WILD)) {
        check(&spec)?;
    }
}

/// The seed's Example 1 up to t = 6, the same check on a known scene.
#[test]
fn json_domain_listing_of_the_seed_example_1() {
    let scene = exactwave::scene::Scene::seed_example_1();
    let spec = common::spec_of_scene(&scene).with_until(common::q("6"));
    check(&spec).unwrap();
}
