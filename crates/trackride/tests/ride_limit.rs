//! Ride-limited speed: the root found between sweep points is where the absorbed power equals
//! the limit, and a vehicle already over the limit at the lowest speed is limited there.
#![allow(clippy::unwrap_used, clippy::expect_used, missing_docs)]

use trackride::model::{LinearDamping, ModelKind, RideModel};
use trackride::random::{RandomLinearization, RandomOptions};
use trackride::ride::limit::{PowerLimit, ride_limited_speed, total_power};
use trackride::terrain::spectrum::TerrainSpectrum;
use trackride::vehicle::Vehicle;

/// A band narrower than the bins (0.1–20 Hz): the criterion sums it only.
const BAND: (f64, f64) = (0.5, 12.0);

fn limit(limit_w: f64) -> PowerLimit {
    PowerLimit { limit_w, band_hz: BAND }
}

fn setup() -> (RideModel, TerrainSpectrum, RandomOptions) {
    let model = RideModel::new(&Vehicle::load("m113a1").unwrap(), ModelKind::IV).unwrap();
    let options = RandomOptions {
        linearization: RandomLinearization::Linear(LinearDamping::Nominal),
        ..RandomOptions::default()
    };
    (model, TerrainSpectrum::named("belgian-pave").unwrap(), options)
}

#[test]
fn limited_speed_is_the_crossing_of_the_limit() {
    let (model, pave, options) = setup();
    let speeds: Vec<f64> = (1..=8).map(|k| 5.0 * k as f64).collect();
    let powers: Vec<f64> = speeds.iter().map(|v| total_power(&model, &pave, *v, &options, BAND).unwrap()).collect();
    let highest = powers.iter().copied().fold(0.0, f64::max);
    assert!(highest > powers[0], "{powers:?}");
    let limit_w = 0.5 * (powers[0] + highest);
    let r = ride_limited_speed(&model, &pave, &options, &limit(limit_w), &speeds).unwrap();
    let v = r.speed_kmh.expect("the limit lies between the powers at 5 and 40 km/h");
    assert!(!r.above_at_lowest);
    let (below, above) = (
        total_power(&model, &pave, v - 0.01, &options, BAND).unwrap(),
        total_power(&model, &pave, v + 0.01, &options, BAND).unwrap(),
    );
    assert!(below < limit_w && above >= limit_w, "{below} / {above} around {v} km/h, limit {limit_w}");
    assert!(
        r.sweep.iter().take_while(|(s, _)| *s < v).all(|(_, p)| *p < limit_w),
        "an earlier sweep point reaches the limit"
    );
}

#[test]
fn over_the_limit_at_the_lowest_speed_is_limited_there() {
    let (model, pave, options) = setup();
    let speeds = [5.0, 10.0, 20.0, 40.0];
    let lowest = total_power(&model, &pave, 5.0, &options, BAND).unwrap();
    let r = ride_limited_speed(&model, &pave, &options, &limit(0.5 * lowest), &speeds).unwrap();
    assert!(r.above_at_lowest);
    assert_eq!(r.speed_kmh, Some(5.0));
    let never = ride_limited_speed(&model, &pave, &options, &limit(1e6), &speeds).unwrap();
    assert_eq!(never.speed_kmh, None);
    assert!(!never.above_at_lowest);
}

/// The criterion's band is the band summed: the power over 0.5–12 Hz equals the sum of the
/// per-bin contributions of the whole spectrum's bins in that band, and a band outside the bins
/// is refused.
#[test]
fn criterion_sums_its_band() {
    let (model, pave, options) = setup();
    let part = total_power(&model, &pave, 20.0, &options, BAND).unwrap();
    let q = trackride::ride::quality::ride_quality(&model, &pave, 20.0, &options, &[(0.1, 20.0)]).unwrap();
    let in_band = |f: &f64| *f >= BAND.0 - 1e-9 && *f <= BAND.1 + 1e-9;
    let sum: f64 = q
        .frequencies_hz
        .iter()
        .zip(q.vertical_contributions_w.iter().zip(&q.horizontal_contributions_w))
        .filter(|(f, _)| in_band(f))
        .map(|(_, (v, h))| v + h)
        .sum();
    assert!(part < q.total_w && (part - sum).abs() <= 1e-9 * sum, "{part} vs {sum} (whole {})", q.total_w);
    let outside = PowerLimit { limit_w: 6.0, band_hz: (0.1, 30.0) };
    let err = ride_limited_speed(&model, &pave, &options, &outside, &[5.0, 10.0]).unwrap_err().to_string();
    assert!(err.contains("ride limit") && err.contains("0.1..30"), "{err}");
}
