//! Ride-limited speed: the root found between sweep points is where the absorbed power equals
//! the limit, and a vehicle already over the limit at the lowest speed is limited there.
#![cfg(test)]
#![allow(missing_docs)]

use trackride::model::{LinearDamping, ModelKind, RideModel};
use trackride::random_response::{RandomLinearization, RandomOptions};
use trackride::ride::limit::{PowerLimit, ride_limited_speed, total_power};
use trackride::speed::Speed;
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
    let q =
        trackride::ride::quality::ride_quality(&model, &pave, Speed::from_kmh(20.0), &options, &[(0.1, 20.0)]).unwrap();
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

/// A constructed power curve above 6 W on [5, 15] and [25, 35] km/h and below elsewhere:
/// every window is found from the sampled points, its crossings refined by bisection to the
/// tolerance; windows open at either end of the sweep are flagged.
#[test]
fn every_window_over_the_limit_is_found_from_sampled_points() {
    use trackride::ride::limit::{CROSSING_TOLERANCE_KMH, limit_windows};
    let curve = |v: f64| 6.0 + 3.0 * (std::f64::consts::PI * (v - 5.0) / 10.0).sin();
    let sample = |from: f64, to: f64| -> Vec<(f64, f64)> {
        let n = ((to - from) / 2.0).round() as usize;
        (0..=n).map(|k| from + 2.0 * k as f64).map(|v| (v, curve(v))).collect()
    };
    let windows =
        |sweep: &[(f64, f64)]| limit_windows(sweep, 6.0, CROSSING_TOLERANCE_KMH, |v| Ok::<f64, ()>(curve(v))).unwrap();
    let near = |a: f64, b: f64| (a - b).abs() <= CROSSING_TOLERANCE_KMH;

    // 2..40 km/h: two closed windows, below at both ends.
    let w = windows(&sample(2.0, 40.0));
    assert_eq!(w.len(), 2, "{w:?}");
    for (win, (from, to)) in w.iter().zip([(5.0, 15.0), (25.0, 35.0)]) {
        assert!(near(win.from_kmh, from) && near(win.to_kmh, to), "{win:?}");
        assert!(!win.from_lowest && !win.to_highest, "{win:?}");
    }
    // 6..30 km/h: above at the lowest speed, and still above at the highest.
    let w = windows(&sample(6.0, 30.0));
    assert_eq!(w.len(), 2, "{w:?}");
    assert!(w[0].from_lowest && w[0].from_kmh == 6.0 && near(w[0].to_kmh, 15.0), "{w:?}");
    assert!(near(w[1].from_kmh, 25.0) && w[1].to_highest && w[1].to_kmh == 30.0, "{w:?}");
    // 16..24 km/h: never reached.
    assert!(windows(&sample(16.0, 24.0)).is_empty());
}

/// A real non-monotonic case (Model I, M113 A2, Belgian pavé, statistical reading): the total
/// absorbed power 0.1–10 Hz is above 6 W near 10 km/h, back below it from about 15 to 29 km/h,
/// and above it again at higher speed. The ride-limited speed is the first crossing, and every
/// sweep point over the limit lies inside a window, every one below outside all of them.
#[test]
fn a_power_falling_back_below_the_limit_gives_several_windows() {
    let model = RideModel::new(&Vehicle::load("m113a2").unwrap(), ModelKind::I).unwrap();
    let pave = TerrainSpectrum::named("belgian-pave").unwrap();
    // The reading of `trackride ride-limit` by default.
    let options = RandomOptions { linearization: RandomLinearization::Statistical, ..RandomOptions::default() };
    let criterion = PowerLimit::default();
    let speeds: Vec<f64> = (1..=30).map(|k| 2.0 * k as f64).collect();
    let r = ride_limited_speed(&model, &pave, &options, &criterion, &speeds).unwrap();
    assert!(r.windows.len() >= 2, "{:?}", r.windows);
    assert_eq!(r.speed_kmh, Some(r.windows[0].from_kmh));
    let power = |v: f64| total_power(&model, &pave, v, &options, criterion.band_hz).unwrap();
    assert!(power(10.0) >= 6.0 && power(20.0) < 6.0, "{} / {}", power(10.0), power(20.0));
    for pair in r.windows.windows(2) {
        assert!(pair[0].to_kmh < pair[1].from_kmh, "{pair:?}");
    }
    for &(v, p) in &r.sweep {
        let inside = r.windows.iter().any(|w| w.from_kmh <= v && v <= w.to_kmh);
        assert_eq!(inside, p >= 6.0, "{v} km/h: {p} W, windows {:?}", r.windows);
    }
    // Each crossing is a crossing: the power changes side across it.
    for w in &r.windows {
        if !w.from_lowest {
            assert!(power(w.from_kmh - 0.01) < 6.0 && power(w.from_kmh + 0.01) >= 6.0, "{w:?}");
        }
        if !w.to_highest {
            assert!(power(w.to_kmh - 0.01) >= 6.0 && power(w.to_kmh + 0.01) < 6.0, "{w:?}");
        }
    }
}
