//! The work a run will take, estimated before solving, so that a runaway
//! scene (a segment of length `1e-1000`, a horizon of `1e6`) is refused at
//! once rather than ground through until its event budget runs out.
//!
//! The estimate is what one front in each direction in every segment costs
//! over the whole horizon: each front arrives at a node once per travel
//! time, so `2 × Σ_s until / τ_s` arrivals. It is an estimate, not a bound:
//! fronts multiply at junctions and contacts (the real work is up to 25
//! times the estimate on the scenes of `examples/scenes/`), and a rod that
//! comes to rest carries none (down to 0.41 times there). Those figures
//! are checked by
//! `runaway_estimate_is_of_the_order_of_the_real_work_of_the_example_scenes`
//! (`tests/runaway.rs`). A run refused wrongly goes ahead with a larger
//! `--max-events`, which the refusal names.

use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::ToPrimitive;

use crate::network::Network;

/// Why a run is refused before it starts.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error(
    "the run would take about {} events (one front each way in every segment up to \
     t = {}: 2 × Σ until / τ over {segments} segments, the shortest τ = {}), \
     more than the budget of {limit} events",
    approximate(estimate),
    time_text(until),
    time_text(tau_min)
)]
pub struct WorkEstimateError {
    /// The estimated number of events, `⌈2 Σ until / τ_s⌉`.
    pub estimate: BigInt,
    /// The event budget it exceeds.
    pub limit: u64,
    /// The horizon.
    pub until: BigRational,
    /// The number of segments.
    pub segments: usize,
    /// The shortest travel time.
    pub tau_min: BigRational,
    /// The longest horizon the budget covers by the same estimate (so that
    /// a message can suggest it).
    pub until_within_budget: BigRational,
}

/// `⌈2 Σ_s until / τ_s⌉`, the events of one front each way in every
/// segment over `[0, until]`.
///
/// ```
/// use exactwave::engine::estimated_events;
/// use exactwave::scene::Scene;
/// let scene = Scene::seed_example_1();
/// // τ = 1/5, 2/5, 2/5 up to t = 6: 2 (30 + 15 + 15).
/// assert_eq!(estimated_events(&scene.network, scene.until.as_ref().unwrap()).to_string(), "120");
/// ```
pub fn estimated_events(network: &Network, until: &BigRational) -> BigInt {
    (arrival_rate(network) * until).ceil().to_integer()
}

/// `2 Σ_s 1 / τ_s`: arrivals per unit of time of one front each way in
/// every segment.
fn arrival_rate(network: &Network) -> BigRational {
    network
        .segments()
        .map(|(_, s)| s.travel_time().recip())
        .sum::<BigRational>()
        * BigInt::from(2)
}

/// Refuses a run whose [`estimated_events`] exceed `max_events`; the error
/// carries the estimate and the longest horizon that fits.
pub fn check_work(
    network: &Network,
    until: &BigRational,
    max_events: u64,
) -> Result<(), Box<WorkEstimateError>> {
    let estimate = estimated_events(network, until);
    if estimate <= BigInt::from(max_events) {
        return Ok(());
    }
    // `estimate > max_events >= 0`: some segment exists, the rate is
    // positive.
    let rate = arrival_rate(network);
    Err(Box::new(WorkEstimateError {
        estimate,
        limit: max_events,
        until: until.clone(),
        segments: network.segment_count(),
        tau_min: network
            .segments()
            .map(|(_, s)| s.travel_time())
            .min()
            .expect("a segment exists"),
        until_within_budget: BigRational::from_integer(max_events.into()) / rate,
    }))
}

/// A large integer as `d.ddden`; small ones in full.
pub fn approximate(n: &BigInt) -> String {
    let digits = n.to_string();
    if digits.len() <= 12 {
        return digits;
    }
    let lead = format!("{}.{}", &digits[..1], &digits[1..4]);
    format!("{lead}e{}", digits.len() - 1)
}

/// A positive time for a message: exact when short, else `d.ddde±n`
/// (exact scaling first, so that `1e-1000` does not underflow to 0).
pub fn time_text(t: &BigRational) -> String {
    let text = t.to_string();
    if text.len() <= 16 || *t <= BigRational::from_integer(0.into()) {
        return text;
    }
    let ten = BigRational::from_integer(10.into());
    let mut e = t.numer().to_string().len() as i64 - t.denom().to_string().len() as i64;
    let scale = |e: i64| {
        let p = num_traits::pow(ten.clone(), e.unsigned_abs() as usize);
        if e >= 0 { t / p } else { t * p }
    };
    let mut m = scale(e);
    // One digit's correction either way puts the mantissa in [1, 10).
    if m < BigRational::from_integer(1.into()) {
        e -= 1;
        m = scale(e);
    } else if m >= ten {
        e += 1;
        m = scale(e);
    }
    let mantissa = format!("{:.3}", m.to_f64().unwrap_or(f64::NAN));
    // 9.9996 rounds up to 10.000.
    if mantissa.starts_with("10") {
        return format!("1.000e{}", e + 1);
    }
    format!("{mantissa}e{e}")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::Scene;

    fn bar(length: &str, until: &str) -> Scene {
        Scene::from_toml_str(
            &format!(
                "until = \"{until}\"\n[[segment]]\nname = \"bar\"\nlength = \"{length}\"\narea = \"1\"\nvelocity = \"1\"\n\
                 [[node]]\nname = \"a\"\nkind = \"free\"\nends = [\"bar.left\"]\n\
                 [[node]]\nname = \"b\"\nkind = \"fixed\"\nends = [\"bar.right\"]\n"
            ),
            "test",
        )
        .unwrap()
    }

    #[test]
    fn estimate_is_two_crossings_per_travel_time() {
        // τ = 1/4 up to t = 3: 2 × 12 arrivals.
        let s = bar("1/4", "3");
        assert_eq!(
            estimated_events(&s.network, s.until.as_ref().unwrap()),
            24.into()
        );
        assert!(check_work(&s.network, s.until.as_ref().unwrap(), 24).is_ok());
        let e = check_work(&s.network, s.until.as_ref().unwrap(), 23).unwrap_err();
        assert_eq!(e.estimate, 24.into());
        // 23 events cover 23 / 8 of the horizon.
        assert_eq!(e.until_within_budget, BigRational::new(23.into(), 8.into()));
    }

    #[test]
    fn a_tiny_segment_is_refused_with_the_estimate_in_the_message() {
        let s = bar("1e-1000", "10");
        let e = check_work(&s.network, s.until.as_ref().unwrap(), 10_000_000).unwrap_err();
        // 2 × 10 / 1e-1000 = 2e1001.
        assert_eq!(e.estimate.to_string().len(), 1002);
        assert!(e.to_string().contains("about 2.000e1001 events"), "{e}");
    }

    #[test]
    fn time_text_scales_exactly() {
        let t = |s: &str| time_text(&crate::number::parse_exact(s).unwrap());
        assert_eq!(t("1/5"), "1/5");
        assert_eq!(t("1e-1000"), "1.000e-1000");
        assert_eq!(t("5e-999"), "5.000e-999");
        assert_eq!(t("99999999999999999999"), "1.000e20");
        assert_eq!(t("123456789/1000000000000000000"), "1.235e-10");
    }

    #[test]
    fn approximate_keeps_small_numbers_whole() {
        assert_eq!(
            approximate(&BigInt::from(123_456_789_012u64)),
            "123456789012"
        );
        assert_eq!(approximate(&BigInt::from(1_234_567_890_123u64)), "1.234e12");
    }
}
