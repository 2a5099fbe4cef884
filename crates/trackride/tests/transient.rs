//! Time-domain acceptance tests (issue: nonlinear time-domain simulation).
#![cfg(test)]
#![allow(missing_docs)]

use trackride::frequency;
use trackride::model::forces::{Contact, DamperLaw, ForceLaws, FrictionLaw, NonlinearModel};
use trackride::model::{LinearDamping, ModelKind, OutputKind, RideModel};
use trackride::speed::Speed;
use trackride::terrain::Terrain;
use trackride::transient::excitation::Excitation;
use trackride::transient::harmonic::{HarmonicOptions, steady_state};
use trackride::transient::integrate::Method;
use trackride::transient::{TransientError, TransientOptions, simulate, simulate_from};
use trackride::vehicle::Vehicle;

const PRESETS: [&str; 3] = ["m113a1", "m113a2", "m113a1half"];

fn model(vehicle: &str, kind: ModelKind) -> RideModel {
    RideModel::new(&Vehicle::load(vehicle).unwrap(), kind).unwrap()
}

fn semicircle(m: &RideModel, height: f64, speed_kmh: f64) -> Excitation {
    Excitation::drive(Terrain::Semicircle { height_m: height }, speed_kmh / 3.6, &m.contact_points(), 1.0)
}

#[test]
fn rest_in_static_equilibrium_stays_there() {
    for vehicle in PRESETS {
        for kind in ModelKind::ALL {
            let m = model(vehicle, kind);
            let flat = Excitation::drive(Terrain::Flat, 4.0, &m.contact_points(), 1.0);
            let options = TransientOptions {
                duration_s: 5.0,
                method: Method::Rk4 { dt: 1e-3 },
                output_interval_s: 0.01,
                ..TransientOptions::default()
            };
            let r = simulate(&m, &flat, &options).unwrap();
            let worst = r
                .channels
                .iter()
                .filter(|c| c.unit.ends_with("s2"))
                .flat_map(|c| c.values.iter())
                .fold(0.0_f64, |a, v| a.max(v.abs()));
            assert!(worst < 1e-9, "{vehicle} Model {kind}: acceleration {worst:e}");
        }
    }
}

#[test]
fn energy_is_conserved_without_dissipation() {
    let laws = ForceLaws {
        dampers: DamperLaw::Off,
        friction: FrictionLaw::Off,
        bump_stops: false,
        contact: Contact::Bilateral,
        track_segments: false,
    };
    for kind in [ModelKind::I, ModelKind::IV] {
        let m = model("m113a1", kind);
        let nl = NonlinearModel::new(&m, laws);
        let n = m.dof();
        let mut initial = vec![0.0; 2 * n];
        initial[0] = 0.02; // hull 2 cm down
        initial[1] = 0.01; // 0.01 rad nose-up
        initial[2] = -0.005; // first wheel 5 mm up
        let flat = Excitation::drive(Terrain::Flat, 4.0, &m.contact_points(), 1.0);
        let options = TransientOptions {
            duration_s: 10.0,
            method: Method::Rk4 { dt: 1e-4 },
            output_interval_s: 0.05,
            laws,
            ..TransientOptions::default()
        };
        let r = simulate_from(&m, &flat, &options, &initial).unwrap();
        let q = |k: usize, j: usize| r.channels[3 * j].values[k];
        let qd = |k: usize, j: usize| r.channels[3 * j + 1].values[k];
        let energy = |k: usize| {
            let qs: Vec<f64> = (0..n).map(|j| q(k, j)).collect();
            let qds: Vec<f64> = (0..n).map(|j| qd(k, j)).collect();
            nl.kinetic_energy(&qds) + nl.potential_energy(&qs)
        };
        let e0 = energy(0);
        let drift = (0..r.time.len()).map(|k| ((energy(k) - e0) / e0).abs()).fold(0.0, f64::max);
        eprintln!("Model {kind}: energy {e0:.3} J, max relative drift {drift:.2e}");
        assert!(drift < 1e-6, "Model {kind}: drift {drift:e}");
    }
}

#[test]
fn linear_time_domain_matches_the_frequency_response() {
    let options = HarmonicOptions { amplitude_m: 0.01, laws: ForceLaws::linear(), ..HarmonicOptions::default() };
    for kind in ModelKind::ALL {
        let m = model("m113a2", kind);
        let rows: Vec<Vec<f64>> = [OutputKind::HullBounce, OutputKind::PitchAtFirstStation, OutputKind::WheelBounce(3)]
            .iter()
            .map(|k| m.output_row(*k).unwrap())
            .collect();
        let freqs = [1.0, 2.0, 5.0, 10.0];
        let points = steady_state(&m, &rows, &freqs, &options).unwrap();
        let lin = m.linear(LinearDamping::Nominal);
        for p in &points {
            let h = frequency::in_phase_response(&lin, p.frequency_hz).unwrap();
            for (row, amp) in rows.iter().zip(&p.amplitude) {
                let expected =
                    row.iter().zip(&h).map(|(r, hj)| hj * *r).sum::<trackride::numeric::linalg::C64>().norm() * 0.01;
                let err = (amp - expected) / expected;
                assert!(
                    err.abs() < 5e-3,
                    "Model {kind} at {} Hz: {amp:e} vs {expected:e} ({:+.3} %)",
                    p.frequency_hz,
                    100.0 * err
                );
            }
            assert!(p.settled, "Model {kind} at {} Hz did not settle", p.frequency_hz);
        }
    }
}

fn peak(r: &trackride::transient::TransientResult, name: &str) -> f64 {
    r.summary().into_iter().find(|s| s.name == name).unwrap().peak
}

#[test]
fn rk4_and_adaptive_agree_on_the_semicircle() {
    for kind in ModelKind::ALL {
        let m = model("m113a1", kind);
        let ex = semicircle(&m, 0.2032, 15.0);
        let base = TransientOptions { duration_s: 3.0, ..TransientOptions::default() };
        let rk4 = simulate(&m, &ex, &TransientOptions { method: Method::Rk4 { dt: 1e-4 }, ..base }).unwrap();
        let adaptive = simulate(&m, &ex, &base).unwrap();
        let (a, b) = (peak(&rk4, "driver_vertical_acc_m_s2"), peak(&adaptive, "driver_vertical_acc_m_s2"));
        eprintln!(
            "Model {kind}: peak driver vertical acc rk4 {a:.4} adaptive {b:.4} m/s2; adaptive steps {} rhs {}",
            adaptive.stats.steps, adaptive.stats.rhs_evaluations
        );
        assert!(((a - b) / a).abs() < 0.01, "Model {kind}: {a} vs {b}");
    }
}

/// Two switching functions crossing nearly together once stalled the adaptive integrator (the
/// A2, Model IV, 20.32 cm semicircle at 40 km/h: 240 000 events at one instant, 2.9 million
/// right-hand sides for 3.4 s). Events now stay a fraction of the steps, and the run agrees with
/// RK4.
#[test]
fn adaptive_run_does_not_chatter_at_nearly_simultaneous_kinks() {
    let m = model("m113a2", ModelKind::IV);
    let ex = semicircle(&m, 0.2032, 40.0);
    let base = TransientOptions { duration_s: 3.0, ..TransientOptions::default() };
    let adaptive = simulate(&m, &ex, &base).unwrap();
    let rk4 = simulate(&m, &ex, &TransientOptions { method: Method::Rk4 { dt: 1e-4 }, ..base }).unwrap();
    let s = &adaptive.stats;
    eprintln!("steps {} events {} rhs {} rejected {}", s.steps, s.events, s.rhs_evaluations, s.rejected);
    assert!(s.events < s.steps / 2 && s.rhs_evaluations < 200_000, "{s:?}");
    let (a, b) = (peak(&rk4, "driver_vertical_acc_m_s2"), peak(&adaptive, "driver_vertical_acc_m_s2"));
    assert!(((a - b) / a).abs() < 0.01, "{a} vs {b}");
}

#[test]
fn bad_options_are_clear_errors() {
    let m = model("m113a1", ModelKind::IV);
    let ex = semicircle(&m, 0.2032, 15.0);
    let negative = Excitation::drive(Terrain::Flat, -1.0, &m.contact_points(), 1.0);
    let err = simulate(&m, &negative, &TransientOptions::default()).unwrap_err();
    assert!(matches!(err, TransientError::Invalid { option: "speed", .. }), "{err}");
    let err = simulate(&m, &ex, &TransientOptions { duration_s: 0.0, ..TransientOptions::default() }).unwrap_err();
    assert!(matches!(err, TransientError::Invalid { option: "duration", .. }), "{err}");
    let err = simulate(&m, &ex, &TransientOptions { method: Method::Rk4 { dt: 0.01 }, ..TransientOptions::default() })
        .unwrap_err();
    let TransientError::StepTooLarge { limit, .. } = err else { panic!("{err}") };
    assert!(limit > 1e-4 && limit < 0.01, "{limit}");
    assert!(err.to_string().contains("too large"));
}

fn driver_peak(vehicle: &str, kind: ModelKind, terrain: Terrain, speed_kmh: f64) -> (f64, f64, f64) {
    use trackride::transient::crossing::cross_obstacle;
    let m = model(vehicle, kind);
    let options = TransientOptions { laws: ForceLaws::thesis(), ..TransientOptions::default() };
    let (_, r) = cross_obstacle(&m, &terrain, Speed::from_kmh(speed_kmh), &options).unwrap();
    (r.driver_vertical.peak, r.hull_bounce.peak, r.hull_pitch.peak)
}

/// §4.5.3 / §6.2.2 (b): larger obstacles give larger peak accelerations at the driver's seat,
/// for every vehicle and model at 15 km/h (semicircles 20.32 → 30.49 cm, blocks 6.35 → 12.7 cm).
#[test]
fn larger_obstacles_give_larger_peaks() {
    use trackride::transient::crossing::THESIS_BLOCK_LENGTH_M as L;
    for vehicle in PRESETS {
        for kind in ModelKind::ALL {
            let pairs = [
                (Terrain::Semicircle { height_m: 0.3049 }, Terrain::Semicircle { height_m: 0.2032 }),
                (Terrain::Block { height_m: 0.127, length_m: L }, Terrain::Block { height_m: 0.0635, length_m: L }),
            ];
            for (big, small) in pairs {
                let (a, b) = (
                    driver_peak(vehicle, kind, big.clone(), 15.0).0,
                    driver_peak(vehicle, kind, small.clone(), 15.0).0,
                );
                assert!(a > b, "{vehicle} Model {kind}: {big:?} {a} <= {small:?} {b}");
            }
        }
    }
}

/// §6.2.2 (a): higher speed deteriorates the driver's acceleration. With point contact this holds
/// over the 20.32 cm semicircle for the A1 in every model (and for Models III/IV of all three
/// vehicles); it does not hold in general (see the reproduce report's tally and the README).
#[test]
fn higher_speed_gives_larger_peaks_over_the_semicircle() {
    let small = Terrain::Semicircle { height_m: 0.2032 };
    for (vehicle, kinds) in [("m113a1", &ModelKind::ALL[..]), ("m113a2", &[ModelKind::III, ModelKind::IV][..])] {
        for &kind in kinds {
            let (slow, fast) =
                (driver_peak(vehicle, kind, small.clone(), 15.0).0, driver_peak(vehicle, kind, small.clone(), 25.0).0);
            assert!(fast > slow, "{vehicle} Model {kind}: 25 km/h {fast} <= 15 km/h {slow}");
        }
    }
}

/// §4.5.3: the tracked idealized model (II) has smaller peak hull accelerations than Model I
/// over the semicircles at 15 km/h. Holds for bounce and pitch over the 30.49 cm semicircle for
/// all three vehicles and over both semicircles for the A1; over the 20.32 cm semicircle the A2
/// and A1 1/2 come out 4 % (bounce) and 13 % (pitch) higher with the track (README).
#[test]
fn the_track_lowers_peak_hull_accelerations_over_semicircles() {
    let cases = [("m113a1", 0.2032), ("m113a1", 0.3049), ("m113a2", 0.3049), ("m113a1half", 0.3049)];
    for (vehicle, h) in cases {
        let t = Terrain::Semicircle { height_m: h };
        let (_, b2, p2) = driver_peak(vehicle, ModelKind::II, t.clone(), 15.0);
        let (_, b1, p1) = driver_peak(vehicle, ModelKind::I, t, 15.0);
        assert!(b2 < b1 && p2 < p1, "{vehicle} {h} m: II bounce {b2} pitch {p2} vs I bounce {b1} pitch {p1}");
    }
}

/// The measurement behind the adaptive integrator's kink location: against a tight adaptive
/// reference (rtol 1e-10 with kink location), rtol 1e-6 with and without locating the force-law
/// kinks, on the 20.32 cm semicircle.
#[test]
fn kink_location_keeps_the_adaptive_run_accurate() {
    for kind in [ModelKind::I, ModelKind::IV] {
        let m = model("m113a1", kind);
        let ex = semicircle(&m, 0.2032, 15.0);
        let base = TransientOptions { duration_s: 3.0, ..TransientOptions::default() };
        let tight = Method::Adaptive { rtol: 1e-10, atol: 1e-13, max_step: 0.01, events: true };
        let reference = simulate(&m, &ex, &TransientOptions { method: tight, ..base }).unwrap();
        let rms_error = |r: &trackride::transient::TransientResult| {
            let a = &reference.channel("driver_vertical_acc_m_s2").unwrap().values;
            let b = &r.channel("driver_vertical_acc_m_s2").unwrap().values;
            let num: f64 = a.iter().zip(b).map(|(x, y)| (x - y).powi(2)).sum();
            let den: f64 = a.iter().map(|x| x * x).sum();
            (num / den).sqrt()
        };
        let mut errors = Vec::new();
        for events in [true, false] {
            let method = Method::Adaptive { rtol: 1e-6, atol: 1e-9, max_step: 0.01, events };
            let r = simulate(&m, &ex, &TransientOptions { method, ..base }).unwrap();
            let err = rms_error(&r);
            eprintln!(
                "Model {kind} events={events}: relative rms error of driver acc {err:.2e}, steps {}, rejected {}, rhs {}, events {}",
                r.stats.steps, r.stats.rejected, r.stats.rhs_evaluations, r.stats.events
            );
            errors.push(err);
        }
        assert!(errors[0] < 1e-3, "Model {kind}: with kink location {}", errors[0]);
        assert!(errors[0] < errors[1] / 3.0, "Model {kind}: kink location should pay off: {errors:?}");
    }
}
