//! Failed solves are errors, never results: a singular, ill-conditioned or non-finite solve of
//! the frequency domain, the modal analysis or the static equilibrium names the frequency and
//! the cause instead of returning zeros, NaN or a negative damping ratio; impossible speeds are
//! refused; every number in these messages has at most 6 significant digits.
#![cfg(test)]
#![allow(missing_docs)]

use trackride::frequency::linearize::{LinearizationOptions, Linearizer};
use trackride::frequency::{self, C64, InputPattern, SolveCause, SolveError};
use trackride::modal::{self, ModalError};
use trackride::model::{LinearDamping, ModelError, ModelKind, RideModel};
use trackride::random_response::{self, RandomError, RandomLinearization, RandomOptions};
use trackride::ride::quality::{QualityError, ride_quality};
use trackride::speed::Speed;
use trackride::study::sweep::{Design, Metric, PeakTreatment, Sweep, Variation};
use trackride::terrain::spectrum::TerrainSpectrum;
use trackride::vehicle::Vehicle;

/// The A1 with the `--set`-style overrides `sets`.
fn vehicle(sets: &[&str]) -> Vehicle {
    let overrides: Vec<_> = sets.iter().map(|s| s.parse().unwrap()).collect();
    Vehicle::load("m113a1").unwrap().with_overrides(&overrides).unwrap()
}

fn model(sets: &[&str], kind: ModelKind) -> RideModel {
    RideModel::new(&vehicle(sets), kind).unwrap()
}

fn options(linearization: RandomLinearization) -> RandomOptions {
    RandomOptions { linearization, ..RandomOptions::default() }
}

const READINGS: [RandomLinearization; 4] = [
    RandomLinearization::Statistical,
    RandomLinearization::Harmonic { amplitude_m: random_response::HARMONIC_AMPLITUDE_M },
    RandomLinearization::Thesis,
    RandomLinearization::Linear(LinearDamping::Nominal),
];

/// The solve error inside a ride-quality error.
fn solve_error(e: &QualityError) -> SolveError {
    match e {
        QualityError::Random(RandomError::Solve(s)) => *s,
        other => panic!("expected a failed solve, got {other:?}"),
    }
}

/// `ride --set shock_absorbers[1].c1_ns_per_m=1e20` printed 0 W with `converged: true`: the
/// singular frequency response fell back to zeros. Now every reading fails at the first bin,
/// naming the frequency and the cause; 1e15 still solves.
#[test]
fn an_unsolvable_frequency_response_is_an_error_not_zero_watts() {
    let pasture = TerrainSpectrum::named("pasture").unwrap();
    let bands = [(0.1, 10.0), (0.1, 20.0)];
    let stiff = model(&["shock_absorbers[1].c1_ns_per_m=1e20"], ModelKind::IV);
    for reading in READINGS {
        let e = ride_quality(&stiff, &pasture, Speed::from_kmh(15.0), &options(reading), &bands).unwrap_err();
        assert_eq!(solve_error(&e), SolveError { frequency_hz: 0.1, cause: SolveCause::Singular }, "{reading:?}");
        let text = e.to_string();
        assert!(text.contains("at 0.1 Hz") && text.contains("singular to working precision"), "{text}");
    }
    let heavy = model(&["shock_absorbers[1].c1_ns_per_m=1e15"], ModelKind::IV);
    let q = ride_quality(&heavy, &pasture, Speed::from_kmh(15.0), &options(RandomLinearization::Statistical), &bands)
        .unwrap();
    assert!(q.total_w > 100.0 && q.total_w.is_finite(), "{}", q.total_w);
}

/// A friction of 1e20 N (equivalent damping F/v_f = 1e22 N·s/m) and a trailing arm of 1e9 m
/// did the same: zeros from the linearizations.
#[test]
fn extreme_friction_and_arm_geometry_fail_the_solve() {
    let pasture = TerrainSpectrum::named("pasture").unwrap();
    for sets in [["shock_absorbers[1].friction_n=1e20"], ["stations[1].trailing_arm.b_t_m=1e9"]] {
        let m = model(&sets, ModelKind::IV);
        for reading in [READINGS[0], READINGS[1], READINGS[2]] {
            let e = ride_quality(&m, &pasture, Speed::from_kmh(15.0), &options(reading), &[(0.1, 10.0)]).unwrap_err();
            assert_eq!(solve_error(&e).cause, SolveCause::Singular, "{sets:?} {reading:?}");
        }
    }
}

/// The local linearization (`frf --linearize`, `peaks`, the study metrics) and the linear
/// frequency response refuse the same model; the documented "zeros at an undamped resonance"
/// of `in_phase_response` is an error.
#[test]
fn linearized_and_linear_responses_report_the_failed_frequency() {
    let m = model(&["shock_absorbers[1].c1_ns_per_m=1e20"], ModelKind::IV);
    let n = m.station_count();
    let u = |f: f64| frequency::input_vector(InputPattern::InPhase, &vec![0.0; n], f);
    let lin = Linearizer::new(&m, LinearizationOptions::default()).unwrap();
    let e = lin.over(&[0.5, 1.0, 2.0], InputPattern::InPhase).unwrap_err();
    assert_eq!(e, SolveError { frequency_hz: 0.5, cause: SolveCause::Singular });
    assert!(lin.at(3.0, &u(3.0)).is_err());
    let linear = m.linear(LinearDamping::Nominal);
    let e = frequency::coordinate_response(&linear, 2.0, &u(2.0)).unwrap_err();
    assert_eq!(e, SolveError { frequency_hz: 2.0, cause: SolveCause::Singular });
    // A damping matrix beyond the floating-point range: not finite, at any frequency.
    let nominal = model(&[], ModelKind::IV);
    let inf = nominal.linear(LinearDamping::Constant(1e308));
    assert!(inf.damping.iter().any(|x| !x.is_finite()));
    for result in [frequency::in_phase_response(&inf, 1.0), frequency::coordinate_response(&inf, 1.0, &u(1.0))] {
        assert_eq!(result.unwrap_err(), SolveError { frequency_hz: 1.0, cause: SolveCause::NonFinite });
    }
    // 1e300 N·s/m is finite but its squares overflow: scaled first, the solve finds the matrix
    // singular (the true cause), not "not finite".
    let huge = nominal.linear(LinearDamping::Constant(1e300));
    assert!(huge.damping.iter().all(|x| x.is_finite()));
    let e = frequency::coordinate_response(&huge, 1.0, &u(1.0)).unwrap_err();
    assert_eq!(e.cause, SolveCause::Singular);
    // A normal model solves, with a finite response.
    let q = frequency::in_phase_response(&nominal.linear(LinearDamping::Nominal), 1.0).unwrap();
    assert!(q.iter().all(|z| z.re.is_finite() && z.im.is_finite() && z.norm() > 0.0));
}

/// An undamped resonance exactly on the frequency is singular, not a zero response.
#[test]
fn an_exact_undamped_resonance_is_an_error() {
    let m = model(&[], ModelKind::I);
    let undamped = m.linear(LinearDamping::Undamped);
    let modes = modal::undamped_modes(&undamped).unwrap();
    let n = m.station_count();
    let u = vec![C64::new(1.0, 0.0); n];
    let hits =
        modes.iter().filter(|mode| frequency::coordinate_response(&undamped, mode.undamped_hz, &u).is_err()).count();
    assert!(hits > 0, "no mode frequency was found singular");
    for mode in &modes {
        if let Err(e) = frequency::coordinate_response(&undamped, mode.undamped_hz, &u) {
            assert_eq!(e.cause, SolveCause::Singular);
            assert_eq!(e.frequency_hz, mode.undamped_hz);
        }
    }
}

/// `modes --set shock_absorbers[1].c1_ns_per_m=1e20` printed damping ratios of −0.998: the
/// state matrix's round-off swamped the modes. Now it is an error naming the damping matrix;
/// up to 1e16 the modes solve and no damping ratio is negative (1e12 gave −4.7e-10).
#[test]
fn modes_never_report_a_negative_damping_ratio() {
    let e =
        modal::modes(&model(&["shock_absorbers[1].c1_ns_per_m=1e20"], ModelKind::IV).linear(LinearDamping::Nominal))
            .unwrap_err();
    assert!(matches!(e, ModalError::IllConditioned { damped: true, matrix: "damping", .. }), "{e:?}");
    let text = e.to_string();
    assert!(text.contains("damped eigenvalues cannot be resolved in double precision"), "{text}");
    for c in ["1e6", "1e9", "1e12", "1e14", "1e15", "1e16"] {
        let m = model(&[&format!("shock_absorbers[1].c1_ns_per_m={c}")], ModelKind::IV);
        let modes = modal::modes(&m.linear(LinearDamping::Nominal)).unwrap();
        for mode in &modes {
            let zeta = mode.damped.as_ref().and_then(|d| d.damping_ratio);
            assert!(zeta.is_none_or(|z| z >= 0.0 && z.is_finite()), "c1 = {c}: mode {}: {zeta:?}", mode.index);
        }
    }
}

/// A 1e9 m trailing arm makes the mass matrix span 17 decades: the undamped pitch came out at
/// 0 Hz. Now the undamped analysis refuses it, naming the mass matrix.
#[test]
fn an_unresolvable_undamped_analysis_is_an_error() {
    let m = model(&["stations[1].trailing_arm.b_t_m=1e9"], ModelKind::IV);
    let e = modal::undamped_modes(&m.linear(LinearDamping::Undamped)).unwrap_err();
    assert!(matches!(e, ModalError::IllConditioned { damped: false, matrix: "mass", .. }), "{e:?}");
    assert!(modal::modes(&m.linear(LinearDamping::Nominal)).is_err());
    // A damping matrix beyond the floating-point range is named as such.
    let inf = model(&[], ModelKind::IV).linear(LinearDamping::Constant(1e308));
    let e = modal::modes(&inf).unwrap_err();
    assert!(matches!(e, ModalError::NonFinite { matrix: "damping", .. }), "{e:?}");
    assert!(e.to_string().contains("damping matrix holds a non-finite entry (inf)"), "{e}");
}

/// A 1e308 kg hull was reported as "the stiffness matrix is singular": its weight is not
/// finite. A 1e300 N/m track tension makes the stiffness matrix singular to working precision,
/// and the message names the field.
#[test]
fn statics_name_the_mass_or_stiffness_beyond_the_range() {
    let cause = |sets: &[&str]| match RideModel::new(&vehicle(sets), ModelKind::IV) {
        Err(ModelError::Statics { reason, .. }) => reason,
        other => panic!("{sets:?}: expected a statics error, got {other:?}"),
    };
    let hull = cause(&["hull.mass_kg=1e308"]);
    assert!(hull.contains("hull.mass_kg = 1e308 kg") && hull.contains("not a finite number"), "{hull}");
    assert!(!hull.contains("singular"), "{hull}");
    let wheel = cause(&["stations[2].wheel_mass_kg=1e308"]);
    assert!(wheel.contains("stations[2].wheel_mass_kg = 1e308 kg"), "{wheel}");
    let track = cause(&["track.inter_wheel_stiffness_n_per_m=1e300"]);
    assert!(track.contains("singular to working precision") && track.contains("track.inter_wheel_stiffness_n_per_m"));
    assert!(track.contains("2e300 N/m"), "{track}");
}

/// `psd --speed-kmh 1e300` printed rows of inf: every speed must satisfy 0.01 <= V <= 1000 km/h.
#[test]
fn impossible_speeds_are_refused_with_the_range() {
    let m = model(&[], ModelKind::IV);
    let pasture = TerrainSpectrum::named("pasture").unwrap();
    let o = options(RandomLinearization::Statistical);
    for (kmh, expected) in [
        (1e300, "must be at most 1000 km/h (0.01 <= V <= 1000 km/h), got 1e300 km/h"),
        // `ride --speed-kmh 1e-306` failed with a non-finite input spectrum (robustness suite).
        (1e-306, "must be at least 0.01 km/h, got 1e-306 km/h"),
        (1000.5, "got 1000.5 km/h"),
        (-5.0, "must be positive, got -5 km/h"),
        (0.0, "must be positive, got 0 km/h"),
        (f64::NAN, "must be a finite number, got NaN km/h"),
        (f64::INFINITY, "must be a finite number, got inf km/h"),
    ] {
        let e = random_response::random_response(&m, &pasture, Speed::from_kmh(kmh), &o).unwrap_err();
        assert!(matches!(e, RandomError::Invalid { option: "speed", .. }), "{kmh}: {e:?}");
        assert!(e.to_string().contains(expected), "{kmh}: {e}");
    }
    assert!(Speed::from_kmh(1000.0).checked().is_ok() && Speed::from_kmh(0.01).checked().is_ok());
    let q = ride_quality(&m, &pasture, Speed::from_kmh(1000.0), &o, &[(0.1, 10.0)]).unwrap();
    assert!(q.total_w.is_finite());
}

/// A sweep recorded 0 W with no error for a case whose solve failed; now the case carries the
/// error and the others their values.
#[test]
fn a_sweep_case_whose_solve_fails_carries_the_error() {
    let sweep = Sweep {
        configurations: Vec::new(),
        vehicle: Vehicle::load("m113a1").unwrap(),
        model: ModelKind::IV,
        variations: vec!["shock_absorbers[1].c1_ns_per_m=1e15:1e20:2".parse::<Variation>().unwrap()],
        design: Design::Grid,
        terrains: vec!["pasture".into()],
        speeds: vec![15.0, 2000.0],
        metrics: vec![Metric::TotalW, Metric::BouncePeak],
        random: RandomOptions::default(),
        peaks: PeakTreatment::default(),
        contact_models: Vec::new(),
    };
    let results = sweep.run(0, 1, &|| {});
    let outcome = |c1: f64, v: f64| {
        results.iter().find(|r| r.case.values[0] == c1 && r.case.speed_kmh == v).unwrap().outcome.clone()
    };
    let ok = outcome(1e15, 15.0).unwrap();
    assert!(ok[0].is_some_and(|w| w > 100.0 && w.is_finite()), "{ok:?}");
    let failed = outcome(1e20, 15.0).unwrap_err();
    assert!(failed.to_string().contains("cannot be solved at 0.1 Hz"), "{failed}");
    let fast = outcome(1e15, 2000.0).unwrap_err();
    assert!(matches!(fast, trackride::Error::Study(trackride::study::StudyError::Speed { .. })), "{fast}");
    assert!(fast.to_string().contains("at most 1000 km/h"), "{fast}");
}

/// Numbers in messages have at most 6 significant digits.
#[test]
fn numbers_in_messages_are_compact() {
    assert_eq!(trackride::numbers::compact(1234.56789), "1234.57");
    assert_eq!(trackride::numbers::compact(1e300), "1e300");
    let e = SolveError { frequency_hz: 0.1 + 0.2, cause: SolveCause::Singular };
    assert!(e.to_string().starts_with("the frequency response cannot be solved at 0.3 Hz:"), "{e}");
    let e = trackride::ride::RideError::SampleRate { value: 1234.567891 };
    assert_eq!(e.to_string(), "sample rate must be positive and finite, got 1234.57 Hz");
    let e = trackride::ride::RideError::Band { low_hz: 0.1 + 0.2, high_hz: 1.0 / 3.0 };
    assert_eq!(e.to_string(), "frequency band [0.3, 0.333333] Hz is empty or invalid");
    let o: trackride::vehicle::Override = "shock_absorbers[1].c1_ns_per_m=1e308".parse().unwrap();
    assert_eq!(format!("{o:#}"), "shock_absorbers[1].c1_ns_per_m=1e308");
    assert!(format!("{o}").len() > 300, "the plain form stays the TOML value");
}

/// The accelerated fixed point of the per-bin (thesis) linearization extrapolated friction
/// coefficients to 2.4e17 N·s/m (and others to 1e-13) on its way, which made the next solve
/// singular: the nominal A1 on pasture failed at 10.1 Hz, and before failed solves were errors
/// those bins came out as zeros. Every iterate now stays in its element's range, and every
/// damper rate from half to fifty times the nominal solves at every bin.
#[test]
fn the_per_bin_linearization_solves_at_every_bin() {
    let pasture = TerrainSpectrum::named("pasture").unwrap();
    let o = options(RandomLinearization::Thesis);
    for c in ["1e4", "2e4", "22520", "1e5", "1e6"] {
        let m = model(&[&format!("shock_absorbers[1].c1_ns_per_m={c}")], ModelKind::IV);
        let r = random_response::random_response(&m, &pasture, Speed::from_kmh(15.0), &o)
            .unwrap_or_else(|e| panic!("c1 = {c}: {e}"));
        assert!(r.responses.iter().all(|q| q.iter().any(|z| z.norm() > 0.0)), "c1 = {c}: a zero response");
    }
}

/// Linearization options outside their ranges are refused where they are used: a negative
/// friction band made every coefficient's range empty and panicked in the iteration's clamp
/// (through `ride_quality`, `random_response`, the sweep and `Linearizer` alike); no
/// iterations returned no responses, and a contact length outside 0..5 m (or negative) was
/// taken as given. The linear reading, which uses none of them, is unaffected.
#[test]
fn invalid_linearization_options_and_contact_lengths_are_refused() {
    use trackride::frequency::linearize::LinearizationError;
    let m = model(&[], ModelKind::I);
    let pasture = TerrainSpectrum::named("pasture").unwrap();
    let speed = Speed::from_kmh(15.0);
    let bad = [
        LinearizationOptions { friction_band_m_per_s: -0.01, ..LinearizationOptions::default() },
        LinearizationOptions { max_iterations: 0, ..LinearizationOptions::default() },
        LinearizationOptions { relaxation: 0.0, ..LinearizationOptions::default() },
        LinearizationOptions { tolerance: f64::NAN, ..LinearizationOptions::default() },
    ];
    let readings = [
        RandomLinearization::Statistical,
        RandomLinearization::Thesis,
        RandomLinearization::Harmonic { amplitude_m: 0.0254 },
    ];
    for elements in bad {
        assert!(Linearizer::new(&m, elements).is_err(), "{elements:?}");
        for linearization in readings {
            let o = RandomOptions { elements, ..options(linearization) };
            let e = ride_quality(&m, &pasture, speed, &o, &[(0.1, 10.0)]).unwrap_err();
            assert!(e.to_string().starts_with("the linearization"), "{linearization:?} {elements:?}: {e}");
            assert!(matches!(
                random_response::random_response(&m, &pasture, speed, &o),
                Err(RandomError::Linearization(_))
            ));
        }
        let linear = RandomOptions { elements, ..options(RandomLinearization::Linear(LinearDamping::Nominal)) };
        assert!(ride_quality(&m, &pasture, speed, &linear, &[(0.1, 10.0)]).is_ok());
    }
    let band = LinearizationOptions { friction_band_m_per_s: -0.01, ..LinearizationOptions::default() };
    assert_eq!(Linearizer::new(&m, band).err(), Some(LinearizationError::FrictionBand { band_m_per_s: -0.01 }));
    for contact_length_m in [-0.5, 100.0, f64::NAN] {
        let o = RandomOptions { contact_length_m, ..options(RandomLinearization::Linear(LinearDamping::Nominal)) };
        let e = random_response::random_response(&m, &pasture, speed, &o).unwrap_err();
        assert!(e.to_string().starts_with("invalid contact length: must be between 0 and 5 m"), "{e}");
    }
}

/// A statistical linearization's spectral input is checked before any solve: a bin width that
/// is not a positive number (NaN or negative here: the update was NaN and the run iterated to
/// its cap), a spectrum of another length than the grid (3 values on 50 bins silently used 3
/// bins), a negative or non-finite value. Each is refused naming the cause, as bad input.
#[test]
fn a_statistical_spectrum_that_does_not_fit_its_grid_is_refused() {
    let m = model(&[], ModelKind::I);
    let lin = Linearizer::new(&m, LinearizationOptions::default()).unwrap();
    let grid = frequency::linear_grid(0.1, 5.0, 0.1).unwrap();
    let psd = vec![1e-4; grid.len()];
    let pattern = InputPattern::Moving { speed_m_per_s: 4.0 };
    let refused = |step_hz: f64, psd: &[f64]| lin.statistical(&grid, step_hz, psd, pattern).unwrap_err();
    for step_hz in [f64::NAN, -0.1, 0.0, f64::INFINITY] {
        assert_eq!(refused(step_hz, &psd).cause, SolveCause::BinWidth, "step {step_hz}");
    }
    let e = refused(0.1, &psd[..3]);
    assert_eq!(e.cause, SolveCause::SpectrumLength { bins: grid.len(), values: 3 });
    assert_eq!(
        e.to_string(),
        "the frequency response cannot be solved at 0.1 Hz: the input spectrum has 3 values for 50 frequency bins"
    );
    for bad in [-1e-4, f64::NAN, f64::INFINITY] {
        let mut p = psd.clone();
        p[7] = bad;
        let e = refused(0.1, &p);
        assert_eq!((e.cause, e.frequency_hz), (SolveCause::SpectrumValue, grid[7]), "value {bad}");
        assert!(trackride::Error::from(e).is_bad_input());
    }
    assert!(lin.statistical(&grid, 0.1, &psd, pattern).unwrap().converged);
}

/// A harmonic linearization at an amplitude that is not positive used to read as the
/// small-amplitude limit (a negative amplitude gave negative velocity amplitudes, below every
/// break); now refused, naming the amplitude.
#[test]
fn a_linearization_amplitude_that_is_not_positive_is_refused() {
    let m = model(&[], ModelKind::IV);
    let lin = Linearizer::new(&m, LinearizationOptions::default()).unwrap();
    let wheels = m.contact_points()[..m.station_count()].to_vec();
    let u = frequency::input_vector(InputPattern::InPhase, &wheels, 2.0);
    for amplitude_m in [0.0, -0.0254, f64::NAN, f64::INFINITY] {
        let e = lin.at_amplitude(2.0, &u, amplitude_m).unwrap_err();
        assert_eq!(e, SolveCause::Amplitude.at(2.0), "amplitude {amplitude_m}");
        assert!(trackride::Error::from(e).is_bad_input());
    }
    assert!(lin.at_amplitude(2.0, &u, 0.0254).unwrap().converged);
}

/// A grid the library cannot form is an error, not an abort or NaN: a step of 1e-12 Hz over
/// 1 Hz asked for 8 TB, a NaN start gave `[NaN]`, a logarithmic grid from 0 Hz gave NaN.
#[test]
fn frequency_grids_refuse_what_they_cannot_form() {
    use frequency::{GridError, MAX_FREQUENCIES, linear_grid, log_grid};
    assert_eq!(linear_grid(0.0, 1.0, 1e-12), Err(GridError::TooMany { count: 1_000_000_000_001 }));
    assert_eq!(linear_grid(0.0, 1e300, 1e-300), Err(GridError::TooMany { count: usize::MAX }));
    for (start, stop, step) in
        [(f64::NAN, 1.0, 0.1), (0.0, f64::INFINITY, 0.1), (1.0, 0.5, 0.1), (0.0, 1.0, 0.0), (0.0, 1.0, -0.1)]
    {
        let e = linear_grid(start, stop, step).unwrap_err();
        assert!(matches!(e, GridError::Linear { .. }), "{start}:{stop}:{step} gave {e:?}");
    }
    assert_eq!(linear_grid(0.1, 20.0, 0.1).unwrap(), frequency::thesis_grid());
    assert_eq!(linear_grid(2.0, 2.0, 0.5).unwrap(), vec![2.0]);
    for (start, stop, count) in [
        (0.0, 1.0, 10),
        (1.0, 1.0, 10),
        (1.0, 10.0, 1),
        (1.0, f64::INFINITY, 10),
        (f64::NAN, 1.0, 10),
        (1e-200, 1e200, 3),
        (5e-324, 1.0, 10),
    ] {
        let e = log_grid(start, stop, count).unwrap_err();
        assert!(matches!(e, GridError::Log { .. }), "{start}..{stop} x {count} gave {e:?}");
    }
    assert_eq!(log_grid(1.0, 10.0, MAX_FREQUENCIES + 1), Err(GridError::TooMany { count: MAX_FREQUENCIES + 1 }));
    let g = log_grid(0.01, 10.0, 200).unwrap();
    assert_eq!((g.len(), g[0]), (200, 0.01));
    assert!((g[199] - 10.0).abs() < 1e-12 && g.windows(2).all(|w| w[1] > w[0]));
    let message = GridError::Log { start_hz: 0.0, stop_hz: 1.0, count: 10 }.to_string();
    assert_eq!(
        message,
        "a logarithmic frequency grid of 10 points from 0 to 1 Hz: need 0 < start < stop, a finite ratio stop/start and at least 2 points"
    );
    assert!(trackride::Error::from(GridError::TooMany { count: 2 }).is_bad_input());
    // The text grids share the count's arithmetic: a count that saturates is refused, not
    // wrapped to an empty grid (or an overflow panic in a debug build).
    let e = "0:1e300:1e-300".parse::<trackride::grid::Grid>().unwrap_err();
    assert!(e.to_string().contains("more than a million points"), "{e}");
}

/// A wheel mass of 2.2e-308 kg passes as positive and finite, but the reduction of the
/// eigenvalue problem overflows: every frequency was NaN, reported as 0 Hz. Now an error that
/// names the mass matrix, classed as bad input; the damped analysis refuses it too.
#[test]
fn an_overflowing_eigenvalue_problem_is_an_error_not_zero_hertz() {
    for kind in [ModelKind::I, ModelKind::III] {
        let m = model(&["stations[*].wheel_mass_kg=2.2250738585072014e-308"], kind);
        let e = modal::undamped_modes(&m.linear(LinearDamping::Undamped)).unwrap_err();
        assert_eq!(e, ModalError::Overflow { matrix: "mass" }, "{kind:?}");
        assert!(e.to_string().contains("leave the floating-point range"), "{e}");
        assert!(trackride::Error::from(e).is_bad_input());
        match modal::modes(&m.linear(LinearDamping::Nominal)) {
            Err(_) => {}
            Ok(modes) => panic!("{kind:?}: {:?}", modes.iter().map(|m| m.undamped_hz).collect::<Vec<_>>()),
        }
    }
}

/// An input pattern with another length than the model's road wheels is an error naming both
/// (a short one used to leave the missing wheels without input, a long one to drop entries),
/// from the single-frequency, grid and linearized solvers alike; classed as bad input.
#[test]
fn an_input_pattern_of_the_wrong_length_is_refused() {
    let m = model(&[], ModelKind::I);
    let wheels = m.station_count();
    let linear = m.linear(LinearDamping::Nominal);
    let lin = Linearizer::new(&m, LinearizationOptions::default()).unwrap();
    for entries in [0, 1, wheels - 1, wheels + 1] {
        let u = vec![C64::new(1.0, 0.0); entries];
        let expected = SolveError { frequency_hz: 1.2, cause: SolveCause::InputLength { wheels, entries } };
        assert_eq!(frequency::coordinate_response(&linear, 1.2, &u), Err(expected));
        assert_eq!(frequency::coordinate_responses(&linear, &[1.2], |_| u.clone()), Err(expected));
        assert_eq!(lin.at(1.2, &u).err(), Some(expected));
        assert!(trackride::Error::from(expected).is_bad_input());
    }
    let e = SolveCause::InputLength { wheels: 5, entries: 4 }.at(1.2).to_string();
    assert!(e.ends_with("the input pattern has 4 entries for the model's 5 road wheels"), "{e}");
    assert!(frequency::coordinate_response(&linear, 1.2, &vec![C64::new(1.0, 0.0); wheels]).is_ok());
}
