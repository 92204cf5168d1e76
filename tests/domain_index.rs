//! The indexed state domains and the range-query maxima (P-009) against
//! the plain enumeration of every pair of pieces, on random scenes and on
//! every number backend: the same domains in the same order, the same
//! count, the same maxima with the same witness domain.
//!
//! Horizons are stretched (`STRETCH` times the generated one, within a small event budget) so that the
//! segments hold many pieces and the runs of the index have their corners
//! at `t = 0` and `t = until` as well as long middles. On failure the
//! shrunk scene is printed as scene TOML.

mod common;

use common::*;
use exactwave::engine::{SolveOptions, solve};
use exactwave::number::{Number, SmallRational};
use exactwave::results::{MaximaSearch, Solution};
use proptest::prelude::*;
use proptest::test_runner::{Config, TestCaseError};

/// Each search is checked on its own, whichever [`MaximaSearch::Auto`]
/// would choose.
const SEARCHES: [MaximaSearch; 2] = [MaximaSearch::RangeTables, MaximaSearch::Scan];

/// How many times the generated horizon each scene is solved for.
const STRETCH: i64 = 2;

fn config() -> Config {
    cases_config("PROPTEST_CASES", 12)
}

/// One backend: index and enumeration agree on every segment.
fn agree<T: Number>(spec: &Spec) -> Result<(), TestCaseError> {
    let scene = spec.scene();
    let options = SolveOptions::until(&spec.until * int(STRETCH)).with_max_events(5_000);
    let sol: Solution<T> = match solve::<T>(&scene.network, &scene.name, &options) {
        Ok(sol) => sol,
        Err(_) => return Ok(()), // too much work for a test case
    };
    for s in scene.network.segment_ids() {
        let listed = sol.domains(s);
        let enumerated = sol.domains_by_enumeration(s);
        prop_assert_eq!(listed.len(), sol.domain_count(s), "{} count", T::NAME);
        prop_assert!(
            listed == enumerated,
            "{}: domains of segment {} differ",
            T::NAME,
            s.index()
        );
        let slow = sol.extremes_by_enumeration(s);
        let index = sol.segment_domains(s);
        for search in SEARCHES {
            let fast = index.extremes_by(search);
            prop_assert!(
                fast == slow,
                "{}: extremes of segment {} differ ({:?}):\nindexed {:?}\nenumerated {:?}",
                T::NAME,
                s.index(),
                search,
                fast,
                slow
            );
        }
        prop_assert!(sol.extremes(s) == slow, "{}: the chosen search", T::NAME);
    }
    Ok(())
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn indexed_domains_and_maxima_equal_the_enumeration(spec in any_scene(&WILD)) {
        on_scene(&spec, agree::<SmallRational>(&spec))?;
        on_scene(&spec, agree::<f64>(&spec))?;
    }

    /// The reference backend too (num-rational's own, slower arithmetic:
    /// on the tame palette).
    #[test]
    fn indexed_domains_and_maxima_equal_the_enumeration_on_tame_scenes(spec in any_scene(&TAME)) {
        on_scene(&spec, agree::<exactwave::number::BigRational>(&spec))?;
        on_scene(&spec, agree::<SmallRational>(&spec))?;
        on_scene(&spec, agree::<f64>(&spec))?;
    }
}

/// The benchmark scenes with many domains and unrelated travel times, at a
/// horizon where every segment has thousands of them.
#[test]
fn indexed_maxima_equal_the_enumeration_on_the_benchmark_scenes() {
    for (file, until) in [
        ("chain-of-three-bodies.toml", "10"),
        ("welded-unrelated-travel-times.toml", "10"),
    ] {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("examples/scenes")
            .join(file);
        let scene = exactwave::scene::Scene::from_file(&path).unwrap();
        let options = SolveOptions::until(q(until));
        let sol = solve::<SmallRational>(&scene.network, &scene.name, &options).unwrap();
        for s in scene.network.segment_ids() {
            assert!(sol.domain_count(s) > 500, "{file}: a demanding case");
            assert_eq!(sol.domains(s), sol.domains_by_enumeration(s), "{file}");
            let slow = sol.extremes_by_enumeration(s);
            for search in SEARCHES {
                let index = sol.segment_domains(s);
                assert_eq!(index.extremes_by(search), slow, "{file} {search:?}");
            }
            assert_eq!(sol.extremes(s), slow, "{file}");
        }
    }
}
