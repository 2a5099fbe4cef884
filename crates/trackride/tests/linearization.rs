//! Physics of the frequency domain: equivalent coefficients, symmetry and reciprocity of H,
//! and the linearization checked against direct integration of the nonlinear model.
#![cfg(test)]
#![allow(missing_docs)]

use trackride::frequency::linearize::{
    BumpStopTreatment, LinearizationOptions, Linearizer, Start, amplitude, bump_stop_stiffness, damper_coefficient,
    friction_coefficient,
};
use trackride::frequency::{self, InputPattern};
use trackride::model::forces::{Contact, DamperLaw, ForceLaws, FrictionLaw, damper_force};
use trackride::model::{LinearDamping, ModelKind, OutputKind, RideModel};
use trackride::transient::harmonic::{HarmonicOptions, steady_state};
use trackride::vehicle::{ShockAbsorber, Vehicle};

fn model(vehicle: &str, kind: ModelKind) -> RideModel {
    RideModel::new(&Vehicle::load(vehicle).unwrap(), kind).unwrap()
}

#[test]
fn damper_coefficient_is_c1_below_the_break_and_tends_to_c2() {
    let (c1, c2, vp) = (47387.5, 5835.5, 0.216);
    assert_eq!(damper_coefficient(c1, c2, vp, 0.1), c1);
    assert_eq!(damper_coefficient(c1, c2, vp, vp), c1);
    assert!((damper_coefficient(c1, c2, vp, 1e4) - c2) / c2 < 1e-3);
    // Monotone in between, and equal to the energy dissipated per cycle by the symmetric curve.
    let sa = ShockAbsorber {
        stations: vec![1],
        c1_ns_per_m: c1,
        c2_ns_per_m: c2,
        c3_ns_per_m: c1,
        c4_ns_per_m: c2,
        vp1_m_per_s: vp,
        vp2_m_per_s: -vp,
        friction_n: 0.0,
    };
    let mut last = c1;
    for vr in [0.3, 0.5, 1.0, 2.0, 5.0] {
        let c = damper_coefficient(c1, c2, vp, vr);
        assert!(c < last && c > c2);
        last = c;
        let n = 20000;
        let energy: f64 = (0..n)
            .map(|k| {
                let th = std::f64::consts::TAU * (k as f64 + 0.5) / n as f64;
                let v = vr * th.cos();
                damper_force(&sa, v) * v
            })
            .sum::<f64>()
            / n as f64; // mean power per unit ω: ∮F v dθ / 2π
        let linear = 0.5 * c * vr * vr;
        assert!((energy - linear).abs() / linear < 1e-6, "vr {vr}: {energy} vs {linear}");
    }
}

#[test]
fn friction_damping_falls_as_one_over_amplitude() {
    let f = 444.8;
    use trackride::frequency::linearize::friction_coefficient_thesis as thesis;
    assert_eq!(thesis(f, 0.01, 0.005), f / 0.01);
    let a = thesis(f, 0.01, 0.1);
    let b = thesis(f, 0.01, 0.2);
    assert!((a / b - 2.0).abs() < 1e-12);
    assert!((a - 4.0 * f / (std::f64::consts::PI * 0.1)).abs() < 1e-9);
    // The describing function of the regularized law: continuous at the band edge, ∝ 1/v_r far
    // beyond it, and equal to the energy dissipated per cycle by the regularized force.
    assert_eq!(friction_coefficient(f, 0.01, 0.01), f / 0.01);
    let (x, y) = (friction_coefficient(f, 0.01, 10.0), friction_coefficient(f, 0.01, 20.0));
    assert!((x / y - 2.0).abs() < 1e-4 && (x / thesis(f, 0.01, 10.0) - 1.0).abs() < 1e-4);
    for vr in [0.012, 0.05, 0.3] {
        let n = 20000;
        let energy: f64 = (0..n)
            .map(|k| {
                let v = vr * (std::f64::consts::TAU * (k as f64 + 0.5) / n as f64).cos();
                f * (v / 0.01).clamp(-1.0, 1.0) * v
            })
            .sum::<f64>()
            / n as f64;
        let linear = 0.5 * friction_coefficient(f, 0.01, vr) * vr * vr;
        assert!((energy - linear).abs() / linear < 1e-6, "vr {vr}: {energy} vs {linear}");
    }
    // Bump stops: nothing within the clearance; the describing function tends to k far beyond it.
    assert_eq!(bump_stop_stiffness(BumpStopTreatment::DescribingFunction, 1e6, 0.1, 0.05), 0.0);
    assert_eq!(bump_stop_stiffness(BumpStopTreatment::Binary, 1e6, 0.1, 0.1), 1e6);
    let far = bump_stop_stiffness(BumpStopTreatment::DescribingFunction, 1e6, 0.1, 100.0);
    assert!((far - 1e6) / 1e6 > -2e-3 && far < 1e6);
}

#[test]
fn frequency_response_is_reciprocal_and_tends_to_one_at_low_frequency() {
    for kind in ModelKind::ALL {
        let m = model("m113a2", kind);
        let lin = m.linear(LinearDamping::Nominal);
        for f in [0.7, 2.3, 11.0] {
            let d = frequency::dynamic_stiffness(&lin, f);
            let inv = d.clone().try_inverse().unwrap();
            let n = inv.nrows();
            for i in 0..n {
                for j in 0..n {
                    let asym = (inv[(i, j)] - inv[(j, i)]).norm() / inv[(i, i)].norm().max(inv[(j, j)].norm());
                    assert!(asym < 1e-10, "Model {kind} {f} Hz: receptance not reciprocal at ({i},{j}): {asym}");
                }
            }
        }
        // Quasi-static limit: the whole vehicle follows a slow in-phase input.
        let q = frequency::coordinate_response(&lin, 1e-4, &vec![frequency::C64::new(1.0, 0.0); m.station_count()])
            .unwrap();
        assert!((q[0].norm() - 1.0).abs() < 1e-6 && q[1].norm() < 1e-6, "Model {kind}: {:?}", &q[..2]);
    }
}

#[test]
fn moving_input_at_zero_delay_is_in_phase() {
    let m = model("m113a1", ModelKind::II);
    let wheels = &m.contact_points()[..m.station_count()];
    let a = frequency::input_vector(InputPattern::Moving { speed_m_per_s: 1e12 }, wheels, 3.0);
    assert!(a.iter().all(|z| (z - frequency::C64::new(1.0, 0.0)).norm() < 1e-9));
    let b = frequency::input_vector(InputPattern::Moving { speed_m_per_s: 4.0 }, wheels, 3.0);
    let delay = (wheels[0] - wheels[4]) / 4.0;
    assert!(
        (b[4].arg() + (std::f64::consts::TAU * 3.0 * delay) % std::f64::consts::TAU - std::f64::consts::TAU).abs()
            < 1e-9
            || (b[4] - frequency::C64::from_polar(1.0, -std::f64::consts::TAU * 3.0 * delay)).norm() < 1e-9
    );
}

/// With friction off, at an amplitude where no shock absorber passes its break velocity and no
/// bump stop closes, the linearization is the linear model and direct integration agrees to
/// 0.5 % over 0.5–20 Hz.
#[test]
fn linearization_equals_direct_integration_in_the_linear_range() {
    let m = model("m113a1", ModelKind::IV);
    let y0 = 0.002;
    let options = LinearizationOptions {
        amplitude_m: y0,
        damper_friction: false,
        linkage_friction: false,
        ..LinearizationOptions::default()
    };
    let lin = Linearizer::new(&m, options).unwrap();
    let laws = ForceLaws {
        dampers: DamperLaw::Piecewise,
        friction: FrictionLaw::Off,
        bump_stops: true,
        contact: Contact::Bilateral,
        track_segments: false,
    };
    let rows: Vec<Vec<f64>> =
        [OutputKind::HullBounce, OutputKind::PitchAtFirstStation].iter().map(|k| m.output_row(*k).unwrap()).collect();
    let grid = frequency::linear_grid(0.5, 20.0, 1.5).unwrap();
    let direct =
        steady_state(&m, &rows, &grid, &HarmonicOptions { amplitude_m: y0, laws, ..HarmonicOptions::default() })
            .unwrap();
    let n = m.station_count();
    for p in &direct {
        let point = lin
            .at(p.frequency_hz, &frequency::input_vector(InputPattern::InPhase, &vec![0.0; n], p.frequency_hz))
            .unwrap();
        assert!(point.beyond_break.iter().all(|b| !b), "{} Hz: a damper passes its break velocity", p.frequency_hz);
        for (row, a) in rows.iter().zip(&p.amplitude) {
            let l = amplitude(row, &point);
            let err = (l - a / y0) / (a / y0);
            assert!(
                err.abs() < 5e-3,
                "{} Hz: linearized {l} vs direct {} ({:+.3} %)",
                p.frequency_hz,
                a / y0,
                100.0 * err
            );
        }
    }
}

/// The thesis's Fig 4.18 check (Model IV, all nonlinearities but bump stops, y0 = 0.0265 m):
/// over 0.5–20 Hz the linearized hull bounce and pitch transmissibility stay within the error
/// bounds measured here: median below 1 % for every vehicle; worst 3.4 % (bounce) and 6.5 %
/// (pitch) for the A1, 6.6 % and 12.7 % for the A2 and A1 1/2, at the frequencies between the
/// hull and wheel resonances where the dampers pass their break velocity during part of the
/// cycle.
#[test]
fn linearization_tracks_direct_integration_of_the_nonlinear_model() {
    for vehicle in ["m113a1", "m113a2", "m113a1half"] {
        let m = model(vehicle, ModelKind::IV);
        let options = LinearizationOptions::default();
        let lin = Linearizer::new(&m, options).unwrap();
        let laws = ForceLaws {
            dampers: DamperLaw::Piecewise,
            friction: FrictionLaw::Regularized { band_m_per_s: 0.01 },
            bump_stops: false,
            contact: Contact::Bilateral,
            track_segments: false,
        };
        let rows: Vec<Vec<f64>> = [OutputKind::HullBounce, OutputKind::PitchAtFirstStation]
            .iter()
            .map(|k| m.output_row(*k).unwrap())
            .collect();
        let grid = frequency::linear_grid(0.5, 20.0, 0.5).unwrap();
        let y0 = options.amplitude_m;
        let direct =
            steady_state(&m, &rows, &grid, &HarmonicOptions { amplitude_m: y0, laws, ..HarmonicOptions::default() })
                .unwrap();
        let n = m.station_count();
        let mut errors = vec![Vec::new(), Vec::new()];
        for p in &direct {
            let point = lin
                .at(p.frequency_hz, &frequency::input_vector(InputPattern::InPhase, &vec![0.0; n], p.frequency_hz))
                .unwrap();
            for (j, (row, a)) in rows.iter().zip(&p.amplitude).enumerate() {
                errors[j].push(((amplitude(row, &point) - a / y0) / (a / y0)).abs());
            }
        }
        for (name, e) in ["bounce", "pitch"].iter().zip(&mut errors) {
            e.sort_by(f64::total_cmp);
            let (median, max) = (e[e.len() / 2], e[e.len() - 1]);
            eprintln!("{vehicle} {name}: median {:.2} %, max {:.2} %", 100.0 * median, 100.0 * max);
            let (median_bound, max_bound) = trackride::thesis::FIG_4_18_BOUNDS;
            assert!(median < median_bound && max < max_bound, "{vehicle} {name}: median {median}, max {max}");
        }
    }
}

#[test]
fn linearization_converges_everywhere_on_the_thesis_grid() {
    for vehicle in ["m113a1", "m113a2"] {
        for kind in ModelKind::ALL {
            let m = model(vehicle, kind);
            let lin = Linearizer::new(&m, LinearizationOptions::default()).unwrap();
            let points = lin.over(&frequency::thesis_grid(), InputPattern::InPhase).unwrap();
            let total: usize = points.iter().map(|p| p.iterations).sum();
            let worst = points.iter().map(|p| p.iterations).max().unwrap();
            eprintln!(
                "{vehicle} Model {kind}: mean {:.1} iterations, worst {worst}",
                total as f64 / points.len() as f64
            );
            assert!(
                points.iter().all(|p| p.converged),
                "{vehicle} Model {kind}: not converged at {:?}",
                points.iter().filter(|p| !p.converged).map(|p| p.frequency_hz).collect::<Vec<_>>()
            );
        }
    }
}

/// Starting each bin's iteration from its neighbour's fixed point (the harmonic reading of a
/// random response: one amplitude at every bin) reaches the cold start's fixed points, to the
/// iteration's own accuracy, in fewer iterations, and gives the same bits on one thread as on
/// two. Both are compared with a reference iterated to 1e-13: over 3 vehicles, Models I–IV,
/// 5 terrains and 3 speeds, the cold start's largest difference was 7.6e-7 of the largest
/// response coordinate and the neighbour start's 7.2e-7.
#[test]
fn starting_from_the_neighbouring_bin_reaches_the_cold_starts_fixed_points() {
    let grid: Vec<f64> = (1..=200).map(|k| 0.1 * k as f64).collect();
    let speed_m_per_s = 15.0 / 3.6;
    for vehicle in ["m113a1", "m113a2"] {
        for kind in [ModelKind::I, ModelKind::IV] {
            let m = model(vehicle, kind);
            let wheels = m.contact_points()[..m.station_count()].to_vec();
            let input = |f: f64| frequency::input_vector(InputPattern::Moving { speed_m_per_s }, &wheels, f);
            let at = |tolerance: f64, start: Start| {
                let lin = Linearizer::new(&m, LinearizationOptions { tolerance, ..LinearizationOptions::default() });
                lin.unwrap().over_bins(&grid, input, |_| 0.0254, start).unwrap()
            };
            let (cold, warm, reference) = (at(1e-6, Start::Cold), at(1e-6, Start::Neighbour), at(1e-13, Start::Cold));
            let worst = |points: &[trackride::frequency::linearize::LinearizedPoint]| {
                points.iter().zip(&reference).fold(0.0_f64, |m, (p, r)| {
                    let scale = r.response.iter().map(|z| z.norm()).fold(0.0, f64::max);
                    p.response.iter().zip(&r.response).fold(m, |m, (a, b)| m.max((a - b).norm() / scale))
                })
            };
            let iterations = |points: &[trackride::frequency::linearize::LinearizedPoint]| {
                points.iter().map(|p| p.iterations).sum::<usize>()
            };
            let label = format!("{vehicle} Model {kind}");
            assert!(warm.iter().chain(&cold).all(|p| p.converged), "{label}: not converged");
            eprintln!(
                "{label}: cold {} iterations, off by {:.1e}; neighbour {} iterations, off by {:.1e}",
                iterations(&cold),
                worst(&cold),
                iterations(&warm),
                worst(&warm)
            );
            assert!(worst(&cold) < 3e-6 && worst(&warm) < 3e-6, "{label}: {} {}", worst(&cold), worst(&warm));
            assert!(10 * iterations(&warm) < 7 * iterations(&cold), "{label}");
            let on_threads = |threads: usize| {
                let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
                pool.install(|| at(1e-6, Start::Neighbour))
            };
            assert_eq!(on_threads(1), on_threads(2), "{label}");
            assert_eq!(on_threads(1), warm, "{label}");
        }
    }
}
