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

/// The step a stopped run was down to, and its diagnosis.
fn stopped_step(err: &TransientError) -> (f64, &trackride::transient::stiffness::Diagnosis) {
    match err {
        TransientError::StepTooSmall { diagnosis, step_s, .. } => (*step_s, diagnosis),
        TransientError::TooManySteps { diagnosis, stall } => (stall.recent_s / stall.recent_steps as f64, diagnosis),
        other => panic!("{other}"),
    }
}

/// The ideal friction law (sgn v) makes the adaptive integrator chatter from the start, where
/// the linkages stick at rest: its steps fall to a small fraction of what the model's stiffness
/// allows, so the message names the law, not the stiffest element (it used to say "reduce
/// shock_absorbers[1].c1_ns_per_m").
#[test]
fn the_ideal_friction_law_stalls_naming_the_law_not_an_element() {
    let m = model_with(&[]);
    let laws = ForceLaws { friction: FrictionLaw::Ideal, ..ForceLaws::default() };
    let started = Instant::now();
    let err = simulate(&m, &semicircle(&m), &TransientOptions { laws, ..short_run() }).unwrap_err();
    assert!(started.elapsed() < PROMPT, "took {:?}", started.elapsed());
    let (step, diagnosis) = stopped_step(&err);
    assert_eq!(diagnosis.step_taken_s, Some(step));
    assert!(step < 1e-3 * diagnosis.rk4_stable_step_s, "{err}");
    let text = err.to_string();
    for part in ["not the model's stiffness", "the ideal friction law", "--friction regularized"] {
        assert!(text.contains(part), "`{part}` missing from: {text}");
    }
    assert!(!text.contains("reduce shock_absorbers"), "{text}");
}

/// At an absolute tolerance of 1e-12, with the vehicle still at rest, the step cannot get
/// over a block's face (the tire force jumps there): the step collapses far below the
/// stiffness limit, and the message points at the tolerances, not at a damper.
#[test]
fn a_step_collapsing_at_a_blocks_face_names_the_tolerances() {
    let vehicle = Vehicle::load("m113a2").unwrap();
    let m = RideModel::new(&vehicle, ModelKind::I).unwrap();
    let block = Terrain::Block { height_m: 0.0668, length_m: 0.0833 };
    let ex = Excitation::drive(block, 22.0, &m.contact_points(), 0.0662);
    let method =
        trackride::transient::integrate::Method::Adaptive { rtol: 1e-6, atol: 1e-12, max_step: 1e-3, events: true };
    let err =
        simulate(&m, &ex, &TransientOptions { duration_s: 1.0, method, ..TransientOptions::default() }).unwrap_err();
    let (step, diagnosis) = stopped_step(&err);
    assert!(step < 1e-3 * diagnosis.rk4_stable_step_s, "{err}");
    let text = err.to_string();
    for part in ["not the model's stiffness", "loosen --atol and --rtol", "--integrator rk4 (stable for --dt below"] {
        assert!(text.contains(part), "`{part}` missing from: {text}");
    }
    assert!(!text.contains("reduce shock_absorbers"), "{text}");
    // The same run at the default tolerances finishes.
    let method =
        trackride::transient::integrate::Method::Adaptive { rtol: 1e-6, atol: 1e-9, max_step: 1e-3, events: true };
    assert!(simulate(&m, &ex, &TransientOptions { duration_s: 0.2, method, ..TransientOptions::default() }).is_ok());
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

/// Seeded random transient options — presets, Models I–IV, semicircles and blocks of any size,
/// speeds, lead-ins, every force law (friction bands from 1e-4 to 1 m/s), both integrators at
/// steps and tolerances far from the defaults, contact models, output intervals, dense output —
/// give a record (finite, in time order, up to the end) or an error, never a panic. (A 0.1 m/s
/// band sampled every 10 ms once made the adaptive integrator index past its stops.)
#[test]
fn random_options_give_a_record_or_an_error_never_a_panic() {
    use trackride::model::forces::{Contact, DamperLaw};
    use trackride::numeric::rng::SplitMix64;
    use trackride::terrain::contact::ContactModel;
    use trackride::transient::Record;
    use trackride::transient::integrate::Method;
    let mut rng = SplitMix64::new(20261217);
    let mut uniform = move || rng.next_f64();
    let log = |a: f64, b: f64, u: f64| (a.ln() + u * (b / a).ln()).exp();
    let vehicles: Vec<Vehicle> = ["m113a1", "m113a2", "m113a1half"].iter().map(|p| Vehicle::load(p).unwrap()).collect();
    let kinds = [ModelKind::I, ModelKind::II, ModelKind::III, ModelKind::IV];
    let (mut records, mut errors) = (0, 0);
    for case in 0..60 {
        let mut u = || uniform();
        let pick = |u: f64, n: usize| ((u * n as f64) as usize).min(n - 1);
        let m = RideModel::new(&vehicles[pick(u(), 3)], kinds[pick(u(), 4)]).unwrap();
        let height_m = log(0.005, 0.4, u());
        let terrain = if u() < 0.5 {
            Terrain::Semicircle { height_m }
        } else {
            Terrain::Block { height_m, length_m: log(0.01, 3.0, u()) }
        };
        let ex = Excitation::drive(terrain, log(0.5, 25.0, u()), &m.contact_points(), log(0.01, 1.0, u()));
        let method = if u() < 0.25 {
            Method::Rk4 { dt: log(2e-5, 2e-3, u()) }
        } else {
            let (rtol, atol, max_step) = (log(1e-9, 1e-2, u()), log(1e-12, 1e-5, u()), log(1e-4, 0.2, u()));
            Method::Adaptive { rtol, atol, max_step, events: u() < 0.6 }
        };
        let friction = match pick(u(), 3) {
            0 => FrictionLaw::Off,
            1 => FrictionLaw::Ideal,
            _ => FrictionLaw::Regularized { band_m_per_s: log(1e-4, 1.0, u()) },
        };
        let laws = ForceLaws {
            dampers: [DamperLaw::Piecewise, DamperLaw::Linear, DamperLaw::Off][pick(u(), 3)],
            friction,
            bump_stops: u() < 0.7,
            contact: if u() < 0.5 { Contact::Unilateral } else { Contact::Bilateral },
            track_segments: u() < 0.6,
        };
        let options = TransientOptions {
            duration_s: log(0.05, 1.0, u()),
            method,
            output_interval_s: log(1e-4, 0.2, u()),
            laws,
            record: if u() < 0.5 { Record::All } else { Record::Accelerations },
            contact_model: ContactModel::ALL[pick(u(), 3)],
            contact_length_m: if u() < 0.3 { log(0.01, 1.0, u()) } else { 0.0 },
            dense_output: u() < 0.4,
            // Stalls found sooner (the chattering ideal friction law stalls at once).
            limits: Limits { window_steps: 20_000, ..Limits::default() },
        };
        match simulate(&m, &ex, &options) {
            Ok(r) => {
                records += 1;
                let t = &r.time;
                assert!(t[0] == 0.0 && t.windows(2).all(|w| w[1] > w[0]), "case {case}: {options:?}");
                let end = *t.last().unwrap();
                assert!(end <= options.duration_s * (1.0 + 1e-12), "case {case}: ends at {end}");
                assert!(end >= options.duration_s - options.output_interval_s * (1.0 + 1e-9), "case {case}: {end}");
                for c in &r.channels {
                    assert_eq!(c.values.len(), t.len(), "case {case}: {}", c.name);
                    assert!(c.values.iter().all(|x| x.is_finite()), "case {case}: {} not finite", c.name);
                }
            }
            Err(e) => {
                errors += 1;
                assert!(!e.to_string().contains("NaN"), "case {case}: {e}");
            }
        }
    }
    // Both outcomes are exercised (with this seed, 44 records and 16 errors).
    assert!(records >= 20 && errors >= 5, "{records} records, {errors} errors");
}

/// The harmonic steady state refuses, before integrating, a maximum step that would need more
/// than 1e8 steps (1e-9 s used to run for hours) and output rows of another length than the
/// model's coordinates (read short, or with entries ignored).
#[test]
fn the_harmonic_run_refuses_a_step_it_could_not_finish_and_rows_of_the_wrong_length() {
    let m = model_with(&[]);
    let row = m.output_row(OutputKind::HullBounce).unwrap();
    let started = Instant::now();
    let tiny = HarmonicOptions { max_step_s: 1e-9, ..HarmonicOptions::default() };
    let e = steady_state(&m, std::slice::from_ref(&row), &[5.0], &tiny).unwrap_err();
    assert!(matches!(e, TransientError::Invalid { option: "max step", .. }), "{e}");
    assert!(
        e.to_string().contains("1e-9 s needs more than 1e8 steps for the first block of whole cycles at 5 Hz (0.6 s)"),
        "{e}"
    );
    assert!(started.elapsed() < Duration::from_secs(1), "{:?}", started.elapsed());
    for len in [1, row.len() - 1, row.len() + 1] {
        let e = steady_state(&m, &[vec![1.0; len]], &[5.0], &HarmonicOptions::default()).unwrap_err();
        let expected = format!("row 1 has {len} entries for the model's {} coordinates", m.dof());
        assert!(e.to_string().contains(&expected), "{e}");
    }
}

/// An obstacle the height function cannot take is refused before any step, naming the
/// obstacle (not the duration derived from its extent): a semicircle's height is its radius,
/// so a negative or zero one read as flat ground and the shock-limited speed "over" it was
/// that of flat ground; a block of zero height or length is flat ground too, and a negative
/// one (a trench) is not a shape the envelope contact reads.
#[test]
fn an_obstacle_the_height_function_cannot_take_is_refused() {
    let model = model_with(&[]);
    let options = TransientOptions { duration_s: 0.5, ..TransientOptions::default() };
    let run = |terrain: Terrain| {
        let excitation = Excitation::drive(terrain, 5.0, &model.contact_points(), 0.2);
        simulate(&model, &excitation, &options)
    };
    let bad = [
        Terrain::Semicircle { height_m: -0.2 },
        Terrain::Semicircle { height_m: 0.0 },
        Terrain::Semicircle { height_m: f64::NAN },
        Terrain::Semicircle { height_m: -5.0 },
        Terrain::Block { height_m: 0.1, length_m: 0.0 },
        Terrain::Block { height_m: 0.1, length_m: f64::NAN },
        Terrain::Block { height_m: f64::INFINITY, length_m: 0.3 },
        Terrain::Block { height_m: -0.1, length_m: 0.3 },
        Terrain::Block { height_m: 0.0, length_m: 0.3 },
    ];
    for terrain in bad {
        match run(terrain.clone()) {
            Err(TransientError::Invalid { option: "obstacle", reason }) => eprintln!("{terrain:?}: {reason}"),
            other => panic!("{terrain:?}: {other:?}"),
        }
    }
    assert!(run(Terrain::Block { height_m: 0.1, length_m: 0.3 }).is_ok());
    let shock = trackride::mobility::shock::ShockOptions { speeds_kmh: vec![5.0, 10.0], ..Default::default() };
    let e = trackride::mobility::shock::shock_limited_speed(&model, &Terrain::Semicircle { height_m: -0.2 }, &shock);
    assert_eq!(
        e.unwrap_err(),
        TransientError::Invalid {
            option: "obstacle",
            reason: "a semicircle's height must be positive, got -0.2 m".into()
        }
    );
}
