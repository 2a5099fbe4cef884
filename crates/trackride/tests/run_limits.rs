//! Runs that cannot finish stop with a typed error naming the cause (issue "Reliability",
//! item 13): a too-stiff damper, near-massless wheels, a vanishing friction band, a wall-clock
//! limit; in the transient, the harmonic steady state, the Monte Carlo check and the sweep's
//! obstacle metrics. Normal runs are unchanged by the limits.
#![cfg(test)]
#![allow(missing_docs)]

use std::time::{Duration, Instant};
use trackride::model::forces::{ForceLaws, FrictionLaw};
use trackride::model::{ModelKind, OutputKind, RideModel};
use trackride::monte_carlo::{MonteCarloError, MonteCarloOptions, time_domain_power};
use trackride::random_response::RandomOptions;
use trackride::speed::Speed;
use trackride::study::sweep::{Design, Metric, PeakTreatment, Sweep, Variation};
use trackride::terrain::Terrain;
use trackride::terrain::spectrum::TerrainSpectrum;
use trackride::transient::excitation::Excitation;
use trackride::transient::harmonic::{HarmonicOptions, steady_state};
use trackride::transient::integrate::Limits;
use trackride::transient::{TransientError, TransientOptions, simulate, simulate_monitored};
use trackride::vehicle::Override;
use trackride::vehicle::Vehicle;

/// Longest a stopped run may take (debug build, shared machine).
const PROMPT: Duration = Duration::from_secs(20);

fn model_with(sets: &[&str]) -> RideModel {
    let overrides: Vec<Override> = sets.iter().map(|s| s.parse().unwrap()).collect();
    let vehicle = Vehicle::load("m113a1").unwrap().with_overrides(&overrides).unwrap();
    RideModel::new(&vehicle, ModelKind::IV).unwrap()
}

/// The 20.32 cm semicircle at 15 km/h, starting 1 m before it (reached after 0.24 s).
fn semicircle(m: &RideModel) -> Excitation {
    Excitation::drive(Terrain::Semicircle { height_m: 0.2032 }, 15.0 / 3.6, &m.contact_points(), 1.0)
}

/// A short run over the semicircle: long enough to reach it.
fn short_run() -> TransientOptions {
    TransientOptions { duration_s: 0.6, ..TransientOptions::default() }
}

#[test]
fn a_too_stiff_damper_stops_the_run_naming_the_shock_absorber() {
    let m = model_with(&["shock_absorbers[1].c1_ns_per_m=1e12"]);
    let started = Instant::now();
    let err = simulate(&m, &semicircle(&m), &short_run()).unwrap_err();
    let elapsed = started.elapsed();
    assert!(elapsed < PROMPT, "took {elapsed:?}");
    let TransientError::TooManySteps { ref diagnosis, stall } = err else { panic!("{err}") };
    assert!(stall.steps > 0 && stall.window_steps == Limits::default().window_steps, "{err}");
    let stiffest = diagnosis.stiffest.as_ref().unwrap();
    // Shock absorber 1 sits at stations 1 and 5; the lighter effective mass is at station 5.
    assert!(stiffest.element.starts_with("the shock absorber at station"), "{err}");
    assert!(stiffest.part_of.as_deref() == Some("shock_absorbers[1], fitted at stations 1, 5"), "{err}");
    assert_eq!(stiffest.coefficient, 1e12);
    // m/c with m about the wheel's mass: well below a nanosecond.
    assert!(stiffest.time_constant_s < 1e-9 && stiffest.time_constant_s > 1e-12, "{stiffest:?}");
    let text = err.to_string();
    for part in
        ["stalled", "the shock absorber at station", "c = C1 = 1e12 N·s/m", "reduce shock_absorbers[1].c1_ns_per_m"]
    {
        assert!(text.contains(part), "`{part}` missing from: {text}");
    }
    assert!(err.is_failed_solve());
}

#[test]
fn near_massless_wheels_stop_the_run_naming_the_mass() {
    let m = model_with(&["stations[*].wheel_mass_kg=1e-9"]);
    let started = Instant::now();
    let err = simulate(&m, &semicircle(&m), &short_run()).unwrap_err();
    assert!(started.elapsed() < PROMPT, "took {:?}", started.elapsed());
    let diagnosis = match &err {
        TransientError::StepTooSmall { diagnosis, min_step_s, .. } => {
            assert_eq!(*min_step_s, 1e-12 * 0.6);
            diagnosis
        }
        TransientError::TooManySteps { diagnosis, .. } => diagnosis,
        other => panic!("{other}"),
    };
    let stiffest = diagnosis.stiffest.as_ref().unwrap();
    assert!(stiffest.mass_kg < 1e-8, "{stiffest:?}");
    assert!(stiffest.station.is_some(), "{stiffest:?}");
    assert!(err.to_string().contains("stations[*].wheel_mass_kg"), "{err}");
}

#[test]
fn a_vanishing_friction_band_stops_the_run_naming_the_friction() {
    let m = model_with(&[]);
    let laws = ForceLaws { friction: FrictionLaw::Regularized { band_m_per_s: 1e-12 }, ..ForceLaws::default() };
    let started = Instant::now();
    let err = simulate(&m, &semicircle(&m), &TransientOptions { laws, ..short_run() }).unwrap_err();
    assert!(started.elapsed() < PROMPT, "took {:?}", started.elapsed());
    let (TransientError::TooManySteps { diagnosis, .. } | TransientError::StepTooSmall { diagnosis, .. }) = &err else {
        panic!("{err}")
    };
    let stiffest = diagnosis.stiffest.as_ref().unwrap();
    assert!(stiffest.element.contains("friction") && stiffest.element.contains("1e-12 m/s"), "{stiffest:?}");
    assert!(err.to_string().contains("--friction-band"), "{err}");
}

#[test]
fn a_wall_clock_limit_stops_a_long_run_with_progress_reported() {
    let m = model_with(&[]);
    let flat = Excitation::drive(Terrain::Flat, 4.0, &m.contact_points(), 1.0);
    let options = TransientOptions {
        duration_s: 20_000.0,
        output_interval_s: 0.01,
        limits: Limits { max_wall_s: Some(0.3), ..Limits::default() },
        ..TransientOptions::default()
    };
    let mut reports = Vec::new();
    let started = Instant::now();
    let err = simulate_monitored(&m, &flat, &options, &vec![0.0; 2 * m.dof()], &mut |p| {
        reports.push(*p);
        std::ops::ControlFlow::Continue(())
    })
    .unwrap_err();
    assert!(started.elapsed() < PROMPT, "took {:?}", started.elapsed());
    let TransientError::WallClock { time, limit_s, .. } = &err else { panic!("{err}") };
    assert_eq!(*limit_s, 0.3);
    assert!(*time > 0.0 && *time < 20_000.0);
    assert!(err.to_string().contains("wall-clock limit of 0.3 s"), "{err}");
    assert!(reports.len() >= 2, "{}", reports.len());
    assert!(reports.windows(2).all(|w| w[1].time_s >= w[0].time_s && w[1].steps > w[0].steps));
    assert!(reports.iter().all(|p| p.end_s == 20_000.0));
}

/// The standard case: the limits change nothing in a run that finishes. Counters recorded
/// before the limits existed: A1, Model IV, 20.32 cm semicircle, 15 km/h, every nonlinearity,
/// adaptive, a step landing on every sample (steps 5847, rejected 113, rhs 42985, events 1153;
/// driver's peak 20.2920 m/s²); re-recorded when the right-hand side's summed form changed its
/// rounding (docs/performance.md, fifth round: steps 5853, rhs 43051, events 1158, the same
/// rejections and peak).
#[test]
fn normal_runs_are_unchanged() {
    let m = model_with(&[]);
    let ex = semicircle(&m);
    let duration_s = trackride::transient::crossing::crossing_duration(
        &m,
        &Terrain::Semicircle { height_m: 0.2032 },
        15.0 / 3.6,
        3.0,
    );
    let base = TransientOptions { duration_s, dense_output: false, ..TransientOptions::default() };
    let limited = simulate(&m, &ex, &base).unwrap();
    let free = simulate(&m, &ex, &TransientOptions { limits: Limits::none(), ..base }).unwrap();
    assert_eq!(limited, free);
    let s = limited.stats;
    assert_eq!((s.steps, s.rejected, s.rhs_evaluations, s.events), (5853, 113, 43051, 1158), "{s:?}");
    let peak = limited.summary().into_iter().find(|c| c.name == "driver_vertical_acc_m_s2").unwrap().peak;
    assert!((peak - 20.29198).abs() < 1e-4, "{peak}");
    // The Monte Carlo check's time domain, over 300 m of pasture.
    let pasture = TerrainSpectrum::named("pasture").unwrap();
    let options = MonteCarloOptions { length_m: 300.0, ..MonteCarloOptions::default() };
    let random = RandomOptions::default();
    let limited = time_domain_power(&m, &pasture, Speed::from_kmh(15.0), &random, &options).unwrap();
    let free = time_domain_power(
        &m,
        &pasture,
        Speed::from_kmh(15.0),
        &random,
        &MonteCarloOptions { limits: Limits::none(), ..options },
    )
    .unwrap();
    assert_eq!(limited, free);
}

#[test]
fn the_harmonic_steady_state_refuses_a_too_stiff_damper_at_once() {
    let m = model_with(&["shock_absorbers[1].c1_ns_per_m=1e12"]);
    let rows = vec![m.output_row(OutputKind::HullBounce).unwrap()];
    let started = Instant::now();
    let err = steady_state(&m, &rows, &[2.0, 8.0], &HarmonicOptions::default()).unwrap_err();
    assert!(started.elapsed() < Duration::from_secs(2), "took {:?}", started.elapsed());
    let TransientError::TooStiff { step_s, diagnosis, .. } = &err else { panic!("{err}") };
    assert!(*step_s < 1e-9, "{step_s}");
    assert!(diagnosis.stiffest.as_ref().unwrap().part_of.as_ref().unwrap().contains("shock_absorbers[1]"), "{err}");
    // The normal model still runs.
    let normal = model_with(&[]);
    let rows = vec![normal.output_row(OutputKind::HullBounce).unwrap()];
    assert!(steady_state(&normal, &rows, &[2.0], &HarmonicOptions::default()).is_ok());
}

/// A frequency of 1e-4 Hz ran its first block of two cycles (20,000 s of simulated time, 40
/// million steps) whatever the maximum duration: now refused at once, naming the frequency.
#[test]
fn the_harmonic_steady_state_refuses_a_frequency_whose_cycles_exceed_the_duration() {
    let m = model_with(&[]);
    let rows = vec![m.output_row(OutputKind::HullBounce).unwrap()];
    let started = Instant::now();
    let err = steady_state(&m, &rows, &[2.0, 1e-4], &HarmonicOptions::default()).unwrap_err();
    assert!(started.elapsed() < Duration::from_secs(2), "took {:?}", started.elapsed());
    assert!(matches!(err, TransientError::Invalid { option: "frequency", .. }), "{err:?}");
    assert!(err.to_string().contains("0.0001 Hz: its first two cycles take 20000 s"), "{err}");
    // 1e300 Hz overflowed the cycle count (a panic the robustness suite found): refused too.
    let err = steady_state(&m, &rows, &[1e300], &HarmonicOptions::default()).unwrap_err();
    assert!(err.to_string().contains("must be at most 1000 Hz"), "{err}");
    let longer = HarmonicOptions { max_duration_s: 1e5, ..HarmonicOptions::default() };
    assert!(steady_state(&m, &rows, &[0.05], &longer).is_ok());
}

#[test]
fn the_monte_carlo_check_stops_with_the_typed_error() {
    let m = model_with(&["shock_absorbers[1].c1_ns_per_m=1e12"]);
    let pasture = TerrainSpectrum::named("pasture").unwrap();
    let options = MonteCarloOptions { length_m: 200.0, ..MonteCarloOptions::default() };
    let started = Instant::now();
    let err = time_domain_power(&m, &pasture, Speed::from_kmh(15.0), &RandomOptions::default(), &options).unwrap_err();
    assert!(started.elapsed() < PROMPT, "took {:?}", started.elapsed());
    let MonteCarloError::Simulation(TransientError::TooManySteps { diagnosis, .. }) = &err else { panic!("{err}") };
    assert!(diagnosis.stiffest.as_ref().unwrap().part_of.as_ref().unwrap().contains("shock_absorbers[1]"), "{err}");
}

#[test]
fn a_sweep_records_the_stalled_obstacle_case_and_goes_on() {
    let sweep = Sweep {
        configurations: Vec::new(),
        vehicle: Vehicle::load("m113a1").unwrap(),
        model: ModelKind::IV,
        variations: vec!["shock_absorbers[1].c1_ns_per_m=40000:1e12:2".parse::<Variation>().unwrap()],
        design: Design::Grid,
        terrains: Vec::new(),
        speeds: vec![15.0],
        metrics: vec![Metric::PeakDriverAcc],
        random: RandomOptions::default(),
        peaks: PeakTreatment::default(),
        contact_models: Vec::new(),
    };
    let started = Instant::now();
    let results = sweep.run(0, 1, &|| {});
    assert!(started.elapsed() < PROMPT, "took {:?}", started.elapsed());
    assert!(results[0].outcome.is_ok(), "{:?}", results[0].outcome);
    let error = results[1].outcome.as_ref().unwrap_err().to_string();
    assert!(matches!(results[1].outcome, Err(trackride::Error::Transient(_))), "{error}");
    assert!(
        error.contains("stalled") && error.contains("(shock_absorbers[1], fitted at stations 1, 5; c = C1 = 1e12"),
        "{error}"
    );
}
