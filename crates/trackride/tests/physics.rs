//! Physics checks of the linear ride models: structure of M, K, C, static equilibrium,
//! idealized vs trailing-arm equivalence, modes of made-up vehicles against independent
//! hand-assembled eigenproblems and closed forms, damped modes and output rows.
//!
//! Everything that serves as a reference here (matrix assembly, Jacobi eigenvalues) is written
//! in this file, independently of the library's `linalg`.
#![cfg(test)]

use std::f64::consts::TAU;

use trackride::modal::{self, Mode, ModeLabel};
use trackride::model::{LinearDamping, ModelKind, OutputKind, RideModel};
use trackride::numeric::linalg::{self, Matrix};
use trackride::vehicle::{
    Driver, GuideWheel, GuideWheelRole, Hull, IdealizedSuspension, PRESETS, ShockAbsorber, Station, Track,
    TrackSegment, TrailingArm, Vehicle,
};

// ---------------------------------------------------------------------------------------------
// Independent small-matrix helpers
// ---------------------------------------------------------------------------------------------

type Dense = Vec<Vec<f64>>;

fn dense(m: &Matrix) -> Dense {
    (0..m.nrows()).map(|i| (0..m.ncols()).map(|j| m[(i, j)]).collect()).collect()
}

fn zeros(n: usize) -> Dense {
    vec![vec![0.0; n]; n]
}

/// Adds `scale · r rᵀ` to `a`.
fn add_outer(a: &mut Dense, r: &[f64], scale: f64) {
    for i in 0..r.len() {
        for j in 0..r.len() {
            a[i][j] += scale * r[i] * r[j];
        }
    }
}

/// Eigenvalues (ascending) of a symmetric matrix by the cyclic Jacobi method.
fn jacobi_eigenvalues(mut a: Dense) -> Vec<f64> {
    let n = a.len();
    for _sweep in 0..200 {
        let off: f64 = (0..n)
            .flat_map(|i| (0..n).map(move |j| (i, j)))
            .filter(|(i, j)| i != j)
            .map(|(i, j)| a[i][j] * a[i][j])
            .sum();
        let diag: f64 = (0..n).map(|i| a[i][i] * a[i][i]).sum();
        if off <= 1e-32 * diag.max(f64::MIN_POSITIVE) {
            break;
        }
        for p in 0..n {
            for q in p + 1..n {
                if a[p][q] == 0.0 {
                    continue;
                }
                let theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
                let t = if theta == 0.0 { 1.0 } else { theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt()) };
                let c = 1.0 / (t * t + 1.0).sqrt();
                let s = t * c;
                for row in a.iter_mut() {
                    let (kp, kq) = (row[p], row[q]);
                    row[p] = c * kp - s * kq;
                    row[q] = s * kp + c * kq;
                }
                let (upper, lower) = a.split_at_mut(q);
                for (xp, xq) in upper[p].iter_mut().zip(lower[0].iter_mut()) {
                    let (pk, qk) = (*xp, *xq);
                    *xp = c * pk - s * qk;
                    *xq = s * pk + c * qk;
                }
            }
        }
    }
    let mut values: Vec<f64> = (0..n).map(|i| a[i][i]).collect();
    values.sort_by(f64::total_cmp);
    values
}

/// Natural frequencies (Hz, ascending) of K ψ = ω² M ψ for a *diagonal* M, via
/// D^{-1/2} K D^{-1/2} and Jacobi.
fn frequencies_diagonal_mass(k: &Dense, m_diag: &[f64]) -> Vec<f64> {
    let n = k.len();
    let a: Dense = (0..n).map(|i| (0..n).map(|j| k[i][j] / (m_diag[i] * m_diag[j]).sqrt()).collect()).collect();
    jacobi_eigenvalues(a).into_iter().map(|w2| w2.sqrt() / TAU).collect()
}

fn max_abs(a: &Matrix) -> f64 {
    a.amax()
}

/// max |A − B| / max |B|.
fn matrix_rel_diff(a: &Matrix, b: &Matrix) -> f64 {
    assert_eq!(a.shape(), b.shape());
    (a - b).amax() / max_abs(b).max(f64::MIN_POSITIVE)
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

fn sorted_hz(modes: &[Mode]) -> Vec<f64> {
    let mut f: Vec<f64> = modes.iter().map(|m| m.undamped_hz).collect();
    f.sort_by(f64::total_cmp);
    f
}

fn undamped(model: &RideModel) -> Vec<Mode> {
    modal::undamped_modes(&model.linear(LinearDamping::Undamped)).unwrap()
}

fn presets() -> Vec<Vehicle> {
    PRESETS.iter().map(|p| Vehicle::load(p.name).unwrap()).collect()
}

// ---------------------------------------------------------------------------------------------
// Vehicles built in code
// ---------------------------------------------------------------------------------------------

fn idealized_station(a: f64, k_i: f64, m_w: f64, k_w: f64) -> Station {
    Station {
        wheel_mass_kg: m_w,
        tire_stiffness_n_per_m: k_w,
        wheel_diameter_m: None,
        linkage_friction_n: 0.0,
        idealized: Some(IdealizedSuspension { a_m: a, stiffness_n_per_m: k_i, bump_stop: None }),
        trailing_arm: None,
    }
}

#[derive(Clone, Copy)]
struct Arm {
    a_t: f64,
    b_t: f64,
    r: f64,
    theta0: f64,
    k_theta: f64,
    m_w: f64,
    k_w: f64,
}

impl Arm {
    fn lever(&self) -> f64 {
        self.r * self.theta0.cos()
    }
    fn a_i(&self) -> f64 {
        self.a_t - self.lever()
    }
    fn k_i(&self) -> f64 {
        self.k_theta / self.lever().powi(2)
    }
    fn station(&self) -> Station {
        Station {
            wheel_mass_kg: self.m_w,
            tire_stiffness_n_per_m: self.k_w,
            wheel_diameter_m: None,
            linkage_friction_n: 0.0,
            idealized: None,
            trailing_arm: Some(TrailingArm {
                a_t_m: self.a_t,
                b_t_m: self.b_t,
                arm_length_m: self.r,
                theta0_rad: self.theta0,
                k_theta_nm_per_rad: self.k_theta,
                damper_mount: None,
                bump_stop: None,
                idealized_bump_stop: None,
            }),
        }
    }
    /// The idealized station equivalent by a_i = a_t − R cos θ0, K_i = K_θ/(R cos θ0)².
    fn idealized(&self) -> Station {
        idealized_station(self.a_i(), self.k_i(), self.m_w, self.k_w)
    }
}

fn track(pad: f64, mu_w: f64, front_a: f64, rear_a: f64) -> Track {
    let segment = TrackSegment {
        stiffness_n_per_m: 5.0e4,
        length_m: Some(0.6),
        inclination_rad: Some(0.3),
        clearance_m: Some(0.1),
    };
    Track {
        pad_stiffness_n_per_m: pad,
        inter_wheel_stiffness_n_per_m: mu_w,
        inter_wheel_length_m: None,
        weight_n_per_m: None,
        static_tension_n: None,
        leading: segment.clone(),
        trailing: segment,
        front_wheel: GuideWheel { role: GuideWheelRole::Sprocket, a_m: front_a, b_m: 0.5, diameter_m: 0.5 },
        rear_wheel: GuideWheel { role: GuideWheelRole::Idler, a_m: rear_a, b_m: 0.6, diameter_m: 0.5 },
    }
}

fn vehicle(name: &str, mass: f64, inertia: f64, stations: Vec<Station>, track: Option<Track>) -> Vehicle {
    let tracked = track.is_some();
    Vehicle {
        name: name.to_string(),
        description: String::new(),
        source: String::new(),
        hull: Hull {
            mass_kg: mass,
            pitch_inertia_kg_m2: inertia,
            track_share_kg: tracked.then_some(0.04 * mass),
            track_share_pitch_inertia_kg_m2: tracked.then_some(0.05 * inertia),
            mass_tracked_kg: None,
            pitch_inertia_tracked_kg_m2: None,
        },
        driver: Driver { a_m: 0.9, b_m: -0.35 },
        stations,
        shock_absorbers: Vec::new(),
        track,
    }
}

fn shock(stations: Vec<usize>, c: f64) -> ShockAbsorber {
    ShockAbsorber {
        stations,
        c1_ns_per_m: c,
        c2_ns_per_m: 0.2 * c,
        c3_ns_per_m: c,
        c4_ns_per_m: 0.2 * c,
        vp1_m_per_s: 0.3,
        vp2_m_per_s: -0.3,
        friction_n: 0.0,
    }
}

/// A four-station trailing-arm vehicle with a track, loosely M113-like, with unequal stations.
fn arms(theta0: f64, b_t: f64) -> Vec<Arm> {
    let base = Arm { a_t: 0.0, b_t, r: 0.32, theta0, k_theta: 1.0e4, m_w: 110.0, k_w: 6.0e5 };
    vec![
        Arm { a_t: 1.6, k_theta: 1.1e4, m_w: 120.0, ..base },
        Arm { a_t: 0.55, ..base },
        Arm { a_t: -0.5, k_theta: 0.9e4, m_w: 100.0, ..base },
        Arm { a_t: -1.55, k_theta: 1.2e4, m_w: 130.0, k_w: 6.5e5, ..base },
    ]
}

fn arm_and_idealized(theta0: f64, b_t: f64, mass: f64, inertia: f64) -> (Vehicle, Vehicle, Vec<Arm>) {
    let a = arms(theta0, b_t);
    let t = track(1.5e6, 6.5e4, 2.0, -2.1);
    let arm = vehicle("arm", mass, inertia, a.iter().map(Arm::station).collect(), Some(t.clone()));
    let ideal = vehicle("ideal", mass, inertia, a.iter().map(Arm::idealized).collect(), Some(t));
    (arm, ideal, a)
}

// ---------------------------------------------------------------------------------------------
// 0. The reference eigen-solver itself
// ---------------------------------------------------------------------------------------------

#[test]
fn jacobi_reference_solver_is_correct() {
    let v = jacobi_eigenvalues(vec![vec![2.0, 1.0], vec![1.0, 2.0]]);
    assert!((v[0] - 1.0).abs() < 1e-14 && (v[1] - 3.0).abs() < 1e-14, "{v:?}");
    // tridiagonal [−1, 2, −1] of size 6: λ_k = 2 − 2 cos(kπ/7).
    let n = 6;
    let mut a = zeros(n);
    for i in 0..n {
        a[i][i] = 2.0;
        if i + 1 < n {
            a[i][i + 1] = -1.0;
            a[i + 1][i] = -1.0;
        }
    }
    let v = jacobi_eigenvalues(a);
    for (k, value) in v.iter().enumerate() {
        let exact = 2.0 - 2.0 * ((k + 1) as f64 * std::f64::consts::PI / 7.0).cos();
        assert!((value - exact).abs() < 1e-13, "λ{k} = {value} vs {exact}");
    }
}

// ---------------------------------------------------------------------------------------------
// 1. Matrix structure and statics, every preset × every model
// ---------------------------------------------------------------------------------------------

#[test]
fn presets_matrices_symmetric_definite_and_statics_balanced() {
    let mut worst_residual = 0.0_f64;
    let mut worst_load = 0.0_f64;
    for v in presets() {
        for kind in ModelKind::ALL {
            let model = RideModel::new(&v, kind).unwrap();
            let tag = format!("{} Model {kind}", v.name);
            let lin = model.linear(LinearDamping::Nominal);
            for (name, m) in [("M", &lin.mass), ("K", &lin.stiffness), ("C", &lin.damping)] {
                assert_eq!(m.shape(), (model.dof(), model.dof()), "{tag}: {name} shape");
                let asym = linalg::asymmetry(m);
                assert!(asym < 1e-12, "{tag}: {name} asymmetry {asym:e}");
            }
            assert!(linalg::is_positive_definite(&lin.mass), "{tag}: M not PD (Cholesky)");
            assert!(linalg::is_positive_definite(&lin.stiffness), "{tag}: K not PD (Cholesky)");
            // Independent check with the Jacobi eigenvalues.
            let em = jacobi_eigenvalues(dense(&lin.mass));
            let ek = jacobi_eigenvalues(dense(&lin.stiffness));
            let ec = jacobi_eigenvalues(dense(&lin.damping));
            assert!(em[0] > 1e-9 * em[em.len() - 1], "{tag}: min eig M {}", em[0]);
            assert!(ek[0] > 1e-9 * ek[ek.len() - 1], "{tag}: min eig K {}", ek[0]);
            let c_max = ec[ec.len() - 1];
            assert!(c_max > 0.0, "{tag}: nominal damping matrix is zero");
            assert!(ec[0] > -1e-12 * c_max, "{tag}: C not PSD, min eig {}", ec[0]);
            // C has rank at most the number of damped stations.
            let damped = model.stations().iter().filter(|s| s.shock_absorber.is_some()).count();
            let rank = ec.iter().filter(|&&x| x > 1e-9 * c_max).count();
            assert_eq!(rank, damped, "{tag}: rank of C");

            let residual = model.static_residual();
            worst_residual = worst_residual.max(residual);
            assert!(residual < 1e-9, "{tag}: static residual {residual:e}");

            let loads: f64 = 2.0 * model.statics().wheel_load_n.iter().sum::<f64>();
            let err = rel(loads, model.weight());
            worst_load = worst_load.max(err);
            assert!(err < 1e-9, "{tag}: 2 Σ wheel loads {loads} vs weight {}", model.weight());
            let expected_weight =
                (model.hull_mass_kg() + 2.0 * model.stations().iter().map(|s| s.wheel_mass).sum::<f64>()) * 9.80665;
            assert!(rel(model.weight(), expected_weight) < 1e-14, "{tag}: weight");

            for (i, d) in model.statics().suspension_deflection_m.iter().enumerate() {
                assert!(*d > 0.0 && d.is_finite(), "{tag}: static suspension deflection {} = {d}", i + 1);
            }
            for (i, d) in model.statics().ground_deflection_m.iter().enumerate() {
                assert!(*d > 0.0, "{tag}: static ground deflection {} = {d}", i + 1);
            }
            if kind.linkage() {
                for (st, (th, d)) in model
                    .stations()
                    .iter()
                    .zip(model.statics().arm_deflection_rad.iter().zip(&model.statics().suspension_deflection_m))
                {
                    let th = th.expect("arm deflection for a linkage model");
                    assert!(rel(th * st.suspension.arm_lever(), *d) < 1e-12, "{tag}: θ_s R cos θ0 ≠ y_hs");
                }
            }
        }
    }
    eprintln!("worst static residual {worst_residual:e}, worst wheel-load/weight error {worst_load:e}");
}

// ---------------------------------------------------------------------------------------------
// 2. Idealized vs trailing arm
// ---------------------------------------------------------------------------------------------

#[test]
fn trailing_arm_stiffness_equals_idealized_equivalent() {
    let (arm, ideal, _) = arm_and_idealized(0.4, 0.6, 9000.0, 16000.0);
    for (linkage, idealized) in [(ModelKind::III, ModelKind::I), (ModelKind::IV, ModelKind::II)] {
        let a = RideModel::new(&arm, linkage).unwrap();
        let i = RideModel::new(&ideal, idealized).unwrap();
        let d = matrix_rel_diff(&a.stiffness_matrix(), &i.stiffness_matrix());
        eprintln!("K(Model {linkage}, arm) vs K(Model {idealized}, idealized): rel diff {d:e}");
        assert!(d < 1e-9, "Model {linkage} vs {idealized}: stiffness differs by {d:e}");
        // Same statics then (same K, and same gravity for the same hull mass).
        for (x, y) in a.statics().suspension_deflection_m.iter().zip(&i.statics().suspension_deflection_m) {
            assert!(rel(*x, *y) < 1e-9);
        }
    }
    // Models I/II derived from the arm vehicle are the idealized vehicle.
    for kind in [ModelKind::I, ModelKind::II] {
        let a = RideModel::new(&arm, kind).unwrap();
        let i = RideModel::new(&ideal, kind).unwrap();
        assert!(matrix_rel_diff(&a.stiffness_matrix(), &i.stiffness_matrix()) < 1e-12);
        assert!(matrix_rel_diff(&a.mass_matrix(), &i.mass_matrix()) < 1e-15);
    }
}

#[test]
fn trailing_arm_mass_is_idealized_mass_plus_fore_aft_kinetic_energy() {
    let (arm, ideal, arms) = arm_and_idealized(0.4, 0.6, 9000.0, 16000.0);
    let m3 = RideModel::new(&arm, ModelKind::III).unwrap();
    let m1 = RideModel::new(&ideal, ModelKind::I).unwrap();
    let n = m3.dof();
    // Independently: T = ½ Σ 2 m_w ẋ_w², x_w = b_t φ + (y_w − y_h + a_t φ) tan θ0.
    let mut expected = dense(&m1.mass_matrix());
    for (i, a) in arms.iter().enumerate() {
        let t = a.theta0.tan();
        let mut r = vec![0.0; n];
        r[0] = -t;
        r[1] = a.b_t + a.a_t * t;
        r[2 + i] = t;
        add_outer(&mut expected, &r, 2.0 * a.m_w);
        // The output row of the wheel's fore-aft motion is the same row.
        let out = m3.output_row(OutputKind::WheelForeAft(i + 1)).unwrap();
        for (x, y) in out.iter().zip(&r) {
            assert!((x - y).abs() < 1e-14, "fore-aft row station {}", i + 1);
        }
    }
    let got = dense(&m3.mass_matrix());
    for i in 0..n {
        for j in 0..n {
            assert!(
                (got[i][j] - expected[i][j]).abs() <= 1e-12 * expected[i][j].abs().max(1.0),
                "M[{i}][{j}] {} vs {}",
                got[i][j],
                expected[i][j]
            );
        }
    }
}

#[test]
fn trailing_arm_without_inclination_or_depth_is_model_i() {
    let (arm, ideal, arms) = arm_and_idealized(0.0, 0.0, 9000.0, 16000.0);
    for (linkage, idealized) in [(ModelKind::III, ModelKind::I), (ModelKind::IV, ModelKind::II)] {
        let a = RideModel::new(&arm, linkage).unwrap();
        let i = RideModel::new(&ideal, idealized).unwrap();
        let dm = matrix_rel_diff(&a.mass_matrix(), &i.mass_matrix());
        let dk = matrix_rel_diff(&a.stiffness_matrix(), &i.stiffness_matrix());
        assert!(dm < 1e-12, "Model {linkage} vs {idealized} mass differs by {dm:e} at θ0 = 0, b_t = 0");
        assert!(dk < 1e-12, "stiffness differs by {dk:e}");
        let fa = sorted_hz(&undamped(&a));
        let fi = sorted_hz(&undamped(&i));
        for (x, y) in fa.iter().zip(&fi) {
            assert!(rel(*x, *y) < 1e-9, "Model {linkage} {x} Hz vs {idealized} {y} Hz");
        }
    }
    // θ0 = 0 but b_t ≠ 0: only the pitch inertia grows, by Σ 2 m_w b_t² (floor fore-aft motion).
    let b_t = 0.6;
    let (arm_b, _, _) = arm_and_idealized(0.0, b_t, 9000.0, 16000.0);
    let m3 = RideModel::new(&arm_b, ModelKind::III).unwrap().mass_matrix();
    let m1 = RideModel::new(&ideal, ModelKind::I).unwrap().mass_matrix();
    let extra: f64 = arms.iter().map(|a| 2.0 * a.m_w * b_t * b_t).sum();
    assert!(
        rel(m3[(1, 1)] - m1[(1, 1)], extra) < 1e-12,
        "pitch inertia increment {} vs {extra}",
        m3[(1, 1)] - m1[(1, 1)]
    );
    let mut d = &m3 - &m1;
    d[(1, 1)] = 0.0;
    assert!(d.amax() < 1e-12, "other mass terms changed with b_t at θ0 = 0: {}", d.amax());
}

#[test]
fn inclined_arm_lowers_decoupled_wheel_frequency_by_cos_theta0() {
    // Hull 10⁶ times heavier than a normal one: the wheels are decoupled, each an SDOF with
    // mass 2 m_w (1 + tan²θ0) and stiffness 2 (K_i + K_w).
    let theta0: f64 = 0.5;
    let (arm, ideal, arms) = arm_and_idealized(theta0, 0.6, 9000.0e6, 16000.0e6);
    let linkage = undamped(&RideModel::new(&arm, ModelKind::III).unwrap());
    let idealized = undamped(&RideModel::new(&ideal, ModelKind::I).unwrap());
    let mut worst = 0.0_f64;
    for (k, a) in arms.iter().enumerate() {
        let label = ModeLabel::Wheel(k + 1);
        let f3 = linkage.iter().find(|m| m.label == label).expect("linkage wheel mode").undamped_hz;
        let f1 = idealized.iter().find(|m| m.label == label).expect("idealized wheel mode").undamped_hz;
        let w2_formula = (a.k_i() + a.k_w) / (a.m_w * (1.0 + theta0.tan().powi(2)));
        let w2_ideal = (a.k_i() + a.k_w) / a.m_w;
        let e3 = rel((f3 * TAU).powi(2), w2_formula);
        let e1 = rel((f1 * TAU).powi(2), w2_ideal);
        let ratio = f3 / f1;
        eprintln!(
            "wheel {}: III {f3:.6} Hz, I {f1:.6} Hz, ratio {ratio:.8} (cos θ0 = {:.8}), ω² err {e3:e}",
            k + 1,
            theta0.cos()
        );
        assert!(e3 < 1e-6, "wheel {}: Model III ω² off the decoupled formula by {e3:e}", k + 1);
        assert!(e1 < 1e-6, "wheel {}: Model I ω² off (K_i + K_w)/m_w by {e1:e}", k + 1);
        assert!(rel(ratio, theta0.cos()) < 1e-6, "wheel {}: ratio {ratio} vs cos θ0", k + 1);
        worst = worst.max(e3);
    }
    eprintln!("worst decoupled-wheel ω² error {worst:e}");
}

// ---------------------------------------------------------------------------------------------
// 3. 2-wheel and 7-wheel vehicles
// ---------------------------------------------------------------------------------------------

/// Hand-assembled Model I matrices: M diagonal, K from the suspension and tire springs
/// (both sides), given (a_i, K_i, m_w, K_w) per station.
fn hand_model_i(m_h: f64, i_h: f64, stations: &[(f64, f64, f64, f64)]) -> (Dense, Vec<f64>) {
    let n = 2 + stations.len();
    let mut k = zeros(n);
    let mut m = vec![m_h, i_h];
    for (s, &(a, k_i, m_w, k_w)) in stations.iter().enumerate() {
        let w = 2 + s;
        // suspension: δ = y_h − a φ − y_w
        k[0][0] += 2.0 * k_i;
        k[0][1] -= 2.0 * k_i * a;
        k[1][0] -= 2.0 * k_i * a;
        k[1][1] += 2.0 * k_i * a * a;
        k[0][w] -= 2.0 * k_i;
        k[w][0] -= 2.0 * k_i;
        k[1][w] += 2.0 * k_i * a;
        k[w][1] += 2.0 * k_i * a;
        k[w][w] += 2.0 * k_i + 2.0 * k_w;
        m.push(2.0 * m_w);
    }
    (k, m)
}

#[test]
fn two_wheel_vehicle_matches_hand_assembled_4x4_and_decouples() {
    let (m_h, i_h, a, k_i, m_w, k_w) = (5000.0, 6000.0, 1.2, 1.0e5, 50.0, 5.0e5);
    let v =
        vehicle("two", m_h, i_h, vec![idealized_station(a, k_i, m_w, k_w), idealized_station(-a, k_i, m_w, k_w)], None);
    let model = RideModel::new(&v, ModelKind::I).unwrap();
    let modes = undamped(&model);
    assert_eq!(modes.len(), 4);
    assert!(modes.iter().all(|m| m.undamped_hz.is_finite() && m.undamped_hz > 0.0));
    let (k, m) = hand_model_i(m_h, i_h, &[(a, k_i, m_w, k_w), (-a, k_i, m_w, k_w)]);
    let reference = frequencies_diagonal_mass(&k, &m);
    for (x, y) in sorted_hz(&modes).iter().zip(&reference) {
        assert!(rel(*x, *y) < 1e-9, "{x} Hz vs hand-assembled {y} Hz");
    }
    // Symmetric layout: bounce has no pitch, pitch has no bounce.
    let bounce = modes.iter().find(|m| m.label == ModeLabel::Bounce).unwrap();
    let pitch = modes.iter().find(|m| m.label == ModeLabel::Pitch).unwrap();
    assert!(bounce.shape[1].abs() < 1e-9, "bounce mode pitches: {:?}", bounce.shape);
    assert!(pitch.shape[0].abs() < 1e-9, "pitch mode bounces: {:?}", pitch.shape);
    // The bounce mode moves both wheels alike, the pitch mode in opposition.
    assert!(rel(bounce.shape[2], bounce.shape[3]) < 1e-9);
    assert!(rel(pitch.shape[2], -pitch.shape[3]) < 1e-9);

    // Very light wheels: hull on suspension and tire in series.
    let light = 1e-3;
    let v = vehicle(
        "two-light",
        m_h,
        i_h,
        vec![idealized_station(a, k_i, light, k_w), idealized_station(-a, k_i, light, k_w)],
        None,
    );
    let modes = undamped(&RideModel::new(&v, ModelKind::I).unwrap());
    let k_eq = k_i * k_w / (k_i + k_w);
    let bounce_formula = (2.0 * 2.0 * k_eq / m_h).sqrt() / TAU;
    let pitch_formula = (2.0 * 2.0 * k_eq * a * a / i_h).sqrt() / TAU;
    let fb = modes.iter().find(|m| m.label == ModeLabel::Bounce).unwrap().undamped_hz;
    let fp = modes.iter().find(|m| m.label == ModeLabel::Pitch).unwrap().undamped_hz;
    eprintln!("light wheels: bounce {fb} vs {bounce_formula}, pitch {fp} vs {pitch_formula}");
    assert!(rel(fb, bounce_formula) < 1e-6, "bounce {fb} vs {bounce_formula}");
    assert!(rel(fp, pitch_formula) < 1e-6, "pitch {fp} vs {pitch_formula}");
}

fn tank(tracked: bool) -> Vehicle {
    let stations = (0..7).map(|i| idealized_station(2.4 - 0.8 * i as f64, 3.0e5, 200.0, 1.2e6)).collect();
    let t = tracked.then(|| track(5.0e6, 1.0e5, 3.1, -3.1));
    vehicle("tank", 40_000.0, 1.5e5, stations, t)
}

#[test]
fn seven_wheel_tank_has_sensible_modes() {
    for (v, kind) in [(tank(false), ModelKind::I), (tank(true), ModelKind::I), (tank(true), ModelKind::II)] {
        let model = RideModel::new(&v, kind).unwrap();
        let modes = undamped(&model);
        assert_eq!(modes.len(), 9);
        let summary: Vec<String> = modes.iter().map(|m| format!("{} {:.3}", m.label, m.undamped_hz)).collect();
        eprintln!("tank Model {kind}: {summary:?}");
        assert!(modes.iter().all(|m| m.undamped_hz.is_finite() && m.undamped_hz > 0.0));
        assert_eq!(modes[0].label, ModeLabel::Pitch, "{summary:?}");
        assert_eq!(modes[1].label, ModeLabel::Bounce, "{summary:?}");
        for m in &modes[..2] {
            assert!((0.5..3.0).contains(&m.undamped_hz), "hull mode {} at {} Hz", m.label, m.undamped_hz);
        }
        for m in &modes[2..] {
            assert!(stations_of(&m.label).iter().all(|k| (1..=7).contains(k)) && m.label.is_wheel(), "{summary:?}");
            assert!((5.0..30.0).contains(&m.undamped_hz), "wheel mode {} at {} Hz", m.label, m.undamped_hz);
        }
        // Against the hand-assembled idealized model (plus pads in series and μ_W spans for II).
        let ground = if kind.tracked() { 1.2e6 * 5.0e6 / (1.2e6 + 5.0e6) } else { 1.2e6 };
        let st: Vec<_> = (0..7).map(|i| (2.4 - 0.8 * i as f64, 3.0e5, 200.0, ground)).collect();
        let (m_h, i_h) = if kind.tracked() { (1.04 * 40_000.0, 1.05 * 1.5e5) } else { (40_000.0, 1.5e5) };
        let (mut k, m) = hand_model_i(m_h, i_h, &st);
        if kind.tracked() {
            for i in 0..6 {
                let mut r = vec![0.0; 9];
                r[2 + i] = -1.0;
                r[3 + i] = 1.0;
                add_outer(&mut k, &r, 2.0 * 1.0e5);
            }
        }
        let reference = frequencies_diagonal_mass(&k, &m);
        for (x, y) in sorted_hz(&modes).iter().zip(&reference) {
            assert!(rel(*x, *y) < 1e-9, "tank Model {kind}: {x} Hz vs hand-assembled {y} Hz");
        }
    }
}

#[test]
fn seven_wheel_untracked_tank_labels_each_wheel_once() {
    // Without a track the only wheel coupling is through the hull; make each wheel distinct so
    // that every wheel mode is clearly one wheel.
    let stations =
        (0..7).map(|i| idealized_station(2.4 - 0.8 * i as f64, 3.0e5, 180.0 + 10.0 * i as f64, 1.2e6)).collect();
    let v = vehicle("tank-graded", 40_000.0, 1.5e5, stations, None);
    let modes = undamped(&RideModel::new(&v, ModelKind::I).unwrap());
    let mut wheels: Vec<usize> =
        modes.iter().filter_map(|m| if let ModeLabel::Wheel(k) = m.label { Some(k) } else { None }).collect();
    wheels.sort_unstable();
    assert_eq!(wheels, (1..=7).collect::<Vec<_>>());
    // Descending wheel frequency in table order = ascending wheel mass = station order here.
    for (idx, m) in modes[2..].iter().enumerate() {
        assert_eq!(m.label, ModeLabel::Wheel(idx + 1));
    }
}

// ---------------------------------------------------------------------------------------------
// 4. Model I of the presets against an independent assembly from the TOML numbers
// ---------------------------------------------------------------------------------------------

#[test]
fn model_i_presets_match_hand_assembled_eigenproblem() {
    for v in presets() {
        let st: Vec<_> = v
            .stations
            .iter()
            .map(|s| {
                let arm = s.trailing_arm.as_ref().expect("presets use trailing arms");
                let lever = arm.arm_length_m * arm.theta0_rad.cos();
                (arm.a_t_m - lever, arm.k_theta_nm_per_rad / (lever * lever), s.wheel_mass_kg, s.tire_stiffness_n_per_m)
            })
            .collect();
        assert!(st.iter().all(|s| s.3 == 612_900.0));
        let (k, m) = hand_model_i(v.hull.mass_kg, v.hull.pitch_inertia_kg_m2, &st);
        let reference = frequencies_diagonal_mass(&k, &m);
        let model = RideModel::new(&v, ModelKind::I).unwrap();
        let got = sorted_hz(&undamped(&model));
        let worst = got.iter().zip(&reference).map(|(x, y)| rel(*x, *y)).fold(0.0, f64::max);
        eprintln!("{} Model I: {got:.5?} Hz; worst rel diff vs hand assembly {worst:e}", v.name);
        assert!(worst < 1e-9, "{}: {got:?} vs {reference:?}", v.name);
        // And the assembled matrices themselves.
        let kd = dense(&model.stiffness_matrix());
        for i in 0..k.len() {
            for j in 0..k.len() {
                assert!(
                    (kd[i][j] - k[i][j]).abs() <= 1e-9 * k[i][i].abs().max(k[j][j].abs()),
                    "{} K[{i}][{j}]",
                    v.name
                );
            }
        }
    }
}

// ---------------------------------------------------------------------------------------------
// 5. Damped modes
// ---------------------------------------------------------------------------------------------

#[test]
fn zero_damping_gives_undamped_frequencies() {
    for v in presets() {
        for kind in ModelKind::ALL {
            let model = RideModel::new(&v, kind).unwrap();
            let modes = modal::modes(&model.linear(LinearDamping::Constant(0.0))).unwrap();
            assert_eq!(modes.len(), model.dof());
            for m in &modes {
                let d = m.damped.as_ref().expect("damped analysis");
                assert!(!d.overdamped, "{} {kind} {}: overdamped without damping", v.name, m.label);
                let fd = d.damped_hz.unwrap();
                assert!(rel(fd, m.undamped_hz) < 1e-6, "{} {kind} {}: {fd} vs {}", v.name, m.label, m.undamped_hz);
                assert!(
                    d.damping_ratio.unwrap().abs() < 1e-9,
                    "{} {kind} {}: ζ = {:?}",
                    v.name,
                    m.label,
                    d.damping_ratio
                );
            }
        }
    }
}

#[test]
fn decoupled_wheel_damping_ratio_is_sdof() {
    let (k_i, k_w, c) = (1.0e5, 5.0e5, 500.0);
    let stations = vec![idealized_station(1.0, k_i, 100.0, k_w), idealized_station(-1.0, k_i, 140.0, k_w)];
    let mut v = vehicle("sdof", 1.0e9, 1.0e9, stations, None);
    v.shock_absorbers = vec![shock(vec![1], 1.0)];
    let model = RideModel::new(&v, ModelKind::I).unwrap();
    let modes = modal::modes(&model.linear(LinearDamping::Constant(c))).unwrap();
    let w1 = modes.iter().find(|m| m.label == ModeLabel::Wheel(1)).unwrap();
    let w2 = modes.iter().find(|m| m.label == ModeLabel::Wheel(2)).unwrap();
    let d1 = w1.damped.as_ref().unwrap();
    let zeta_formula = c / (2.0 * ((k_i + k_w) * 100.0_f64).sqrt());
    let zeta = d1.damping_ratio.unwrap();
    let wn = ((k_i + k_w) / 100.0_f64).sqrt();
    let fd_formula = wn * (1.0 - zeta_formula * zeta_formula).sqrt() / TAU;
    eprintln!("SDOF wheel: ζ {zeta:.9} vs {zeta_formula:.9}; f_d {:.9} vs {fd_formula:.9}", d1.damped_hz.unwrap());
    assert!(rel(zeta, zeta_formula) < 1e-6, "ζ {zeta} vs c/(2√(km)) {zeta_formula}");
    assert!(rel(d1.damped_hz.unwrap(), fd_formula) < 1e-6);
    assert!(rel(w1.undamped_hz, wn / TAU) < 1e-6);
    let zeta2 = w2.damped.as_ref().unwrap().damping_ratio.unwrap();
    assert!(zeta2.abs() < 1e-6, "undamped wheel 2 has ζ = {zeta2}");
}

#[test]
fn heavy_damping_overdamps_exactly_the_damped_wheels() {
    let v = Vehicle::load("m113a2").unwrap();
    let model = RideModel::new(&v, ModelKind::I).unwrap();
    let modes = modal::modes(&model.linear(LinearDamping::Constant(47_387.5))).unwrap();
    let summary: Vec<String> = modes
        .iter()
        .map(|m| {
            let d = m.damped.as_ref().unwrap();
            format!("{} {:.4} Hz -> {:?} (ζ {:?})", m.label, m.undamped_hz, d.damped_hz, d.damping_ratio)
        })
        .collect();
    eprintln!("m113a2 Model I, c = 47387.5: {summary:#?}");
    let over: Vec<&Mode> = modes.iter().filter(|m| m.damped.as_ref().unwrap().overdamped).collect();
    assert_eq!(over.len(), 3, "{summary:#?}");
    for m in &over {
        let d = m.damped.as_ref().unwrap();
        assert!(d.damped_hz.is_none() && d.damping_ratio.is_none());
        assert!(m.label.is_wheel(), "overdamped {}", m.label);
    }
    // Hull modes stay underdamped, and the undamped stations 3, 4 keep a lightly damped wheel
    // mode close to (K_i + K_w)/m_w (they couple to the damped wheels only through the hull).
    for label in [ModeLabel::Pitch, ModeLabel::Bounce] {
        let m = modes.iter().find(|m| m.label == label).unwrap();
        let z = m.damped.as_ref().unwrap().damping_ratio.unwrap();
        assert!(z > 0.0 && z < 1.0, "{label}: ζ {z}");
    }
    let st = &model.stations()[2];
    let wheel_hz = ((st.suspension.vertical_rate() + st.ground_stiffness) / st.wheel_mass).sqrt() / TAU;
    let light: Vec<&Mode> =
        modes.iter().filter(|m| m.label.is_wheel() && !m.damped.as_ref().unwrap().overdamped).collect();
    assert_eq!(light.len(), 2);
    for m in light {
        let d = m.damped.as_ref().unwrap();
        assert!(rel(d.damped_hz.unwrap(), wheel_hz) < 0.02, "{}: {:?} vs {wheel_hz}", m.label, d.damped_hz);
        assert!(d.damping_ratio.unwrap() < 0.05);
    }
}

/// The stations a wheel label names.
fn stations_of(label: &ModeLabel) -> Vec<usize> {
    match label {
        ModeLabel::Wheel(k) => vec![*k],
        ModeLabel::Wheels { stations, .. } | ModeLabel::Degenerate { stations, .. } => stations.clone(),
        ModeLabel::Pitch | ModeLabel::Bounce => Vec::new(),
    }
}

#[test]
fn damped_modes_are_labelled_from_their_own_shapes() {
    // m113a2 Model I: the shock absorbers are at stations 1, 2 and 5. Heavily damped, those
    // wheels are overdamped and the modes that still oscillate move stations 3 and 4 only.
    let v = Vehicle::load("m113a2").unwrap();
    let model = RideModel::new(&v, ModelKind::I).unwrap();
    let modes = modal::modes(&model.linear(LinearDamping::Constant(47_387.5))).unwrap();
    let mut overdamped_stations = Vec::new();
    for m in modes.iter().filter(|m| m.label.is_wheel()) {
        let d = m.damped.as_ref().unwrap();
        let stations = stations_of(d.label.as_ref().expect("every wheel mode has a damped label"));
        if d.overdamped {
            assert!(stations.iter().all(|k| [1, 2, 5].contains(k)), "overdamped {:?}: {stations:?}", d.label);
            overdamped_stations.extend(stations);
        } else {
            assert_eq!(stations, vec![3, 4], "{}: damped {:?}", m.label, d.label);
        }
    }
    overdamped_stations.sort_unstable();
    overdamped_stations.dedup();
    assert_eq!(overdamped_stations, vec![1, 2, 5]);
}

/// The M113 A1's five wheel units are identical: undamped, three of its Model I wheel modes
/// share one frequency exactly (the two the hull's bounce and pitch split off apart), so they
/// are one degenerate group, and the in-phase wheel mode is named as such, not after one wheel.
#[test]
fn coincident_and_in_phase_wheel_modes_are_named_as_such() {
    let v = Vehicle::load("m113a1").unwrap();
    let model = RideModel::new(&v, ModelKind::I).unwrap();
    let modes = modal::modes(&model.linear(LinearDamping::Nominal)).unwrap();
    let group: Vec<&Mode> = modes.iter().filter(|m| matches!(m.label, ModeLabel::Degenerate { .. })).collect();
    assert_eq!(group.len(), 3, "{:?}", modes.iter().map(|m| m.label.to_string()).collect::<Vec<_>>());
    assert!(group.iter().all(|m| m.label == ModeLabel::Degenerate { stations: vec![1, 2, 3, 4, 5], modes: 3 }));
    let all_in_phase = ModeLabel::Wheels { stations: vec![1, 2, 3, 4, 5], in_phase: vec![true; 5] };
    assert!(modes.iter().any(|m| m.label == all_in_phase));
    // Damped, stations 1 and 5 are overdamped; no oscillating damped mode names them.
    for m in &modes {
        let d = m.damped.as_ref().unwrap();
        if !d.overdamped && m.label.is_wheel() {
            let stations = stations_of(d.label.as_ref().unwrap());
            assert!(!stations.contains(&1) && !stations.contains(&5), "{}: {:?}", m.label, d.label);
        }
    }
    // Every label names each station at most once and the labels of the table differ from
    // one another except inside a degenerate group.
    for m in &modes {
        let mut st = stations_of(&m.label);
        let n = st.len();
        st.dedup();
        assert_eq!(st.len(), n);
    }
}

/// Model IV of the A1 (track springs couple neighbouring wheels): no two undamped modes carry
/// the same label (the old dominant-coordinate labels named station 3 twice and station 4
/// never).
#[test]
fn linkage_tracked_wheel_modes_have_distinct_labels() {
    let v = Vehicle::load("m113a1").unwrap();
    let model = RideModel::new(&v, ModelKind::IV).unwrap();
    let modes = modal::undamped_modes(&model.linear(LinearDamping::Undamped)).unwrap();
    let labels: Vec<String> = modes.iter().map(|m| m.label.to_string()).collect();
    let mut unique = labels.clone();
    unique.sort();
    unique.dedup();
    assert_eq!(unique.len(), labels.len(), "{labels:?}");
    let lowest_wheel =
        modes.iter().filter(|m| m.label.is_wheel()).min_by(|a, b| a.undamped_hz.total_cmp(&b.undamped_hz));
    assert_eq!(
        lowest_wheel.unwrap().label,
        ModeLabel::Wheels { stations: vec![1, 2, 3, 4, 5], in_phase: vec![true; 5] },
        "the lowest wheel mode moves all wheels in phase: {labels:?}"
    );
}

// ---------------------------------------------------------------------------------------------
// 6. Outputs
// ---------------------------------------------------------------------------------------------

fn unit(n: usize, j: usize) -> Vec<f64> {
    let mut r = vec![0.0; n];
    r[j] = 1.0;
    r
}

fn assert_rows_close(a: &[f64], b: &[f64], tol: f64, what: &str) {
    assert_eq!(a.len(), b.len(), "{what}: length");
    for (j, (x, y)) in a.iter().zip(b).enumerate() {
        assert!((x - y).abs() <= tol, "{what}: component {j}: {x} vs {y} (rows {a:?} vs {b:?})");
    }
}

#[test]
fn output_rows_have_the_defined_kinematics() {
    for v in presets() {
        for kind in ModelKind::ALL {
            let model = RideModel::new(&v, kind).unwrap();
            let n = model.dof();
            let tag = format!("{} Model {kind}", v.name);
            let mut driver = unit(n, 0);
            driver[1] = -v.driver.a_m;
            assert_eq!(model.output_row(OutputKind::DriverVertical).unwrap(), driver, "{tag}");
            let mut lon = vec![0.0; n];
            lon[1] = v.driver.b_m;
            assert_eq!(model.output_row(OutputKind::DriverLongitudinal).unwrap(), lon, "{tag}");
            assert_eq!(model.output_row(OutputKind::HullBounce).unwrap(), unit(n, 0));
            assert_eq!(model.output_row(OutputKind::HullPitch).unwrap(), unit(n, 1));
            for k in 1..=model.station_count() {
                let st = &model.stations()[k - 1];
                let arm = v.stations[k - 1].trailing_arm.as_ref().unwrap();
                let lever = arm.arm_length_m * arm.theta0_rad.cos();
                let a_i = arm.a_t_m - lever;
                let mut defl = unit(n, 0);
                defl[1] = -a_i;
                defl[1 + k] = -1.0;
                assert_rows_close(&model.output_row(OutputKind::SuspensionDeflection(k)).unwrap(), &defl, 1e-15, &tag);
                assert_eq!(model.output_row(OutputKind::WheelBounce(k)).unwrap(), unit(n, 1 + k));
                if kind.linkage() {
                    let rot = model.output_row(OutputKind::ArmRotation(k)).unwrap();
                    let twist = model.output_row(OutputKind::ArmTwist(k)).unwrap();
                    // θ_w + (φ_h − θ_w) = φ_h
                    let sum: Vec<f64> = rot.iter().zip(&twist).map(|(a, b)| a + b).collect();
                    assert_rows_close(&sum, &unit(n, 1), 1e-12, &format!("{tag} station {k}: rotation + twist"));
                    // R cos θ0 · θ_w = y_w − y_h + a_t φ_h
                    let scaled: Vec<f64> = rot.iter().map(|x| x * lever).collect();
                    let mut expected = vec![0.0; n];
                    expected[0] = -1.0;
                    expected[1] = arm.a_t_m;
                    expected[1 + k] = 1.0;
                    assert_rows_close(&scaled, &expected, 1e-12, &format!("{tag} station {k}: lever · rotation"));
                    // R cos θ0 · twist = suspension deflection
                    let tw: Vec<f64> = twist.iter().map(|x| x * lever).collect();
                    assert_rows_close(&tw, &defl, 1e-12, &format!("{tag} station {k}: lever · twist"));
                } else {
                    assert!(model.output_row(OutputKind::ArmRotation(k)).is_err());
                    assert!(model.output_row(OutputKind::ArmTwist(k)).is_err());
                    assert!(model.output_row(OutputKind::WheelForeAft(k)).is_err());
                    if st.shock_absorber.is_some() {
                        let stroke = model.output_row(OutputKind::DamperStroke(k)).unwrap();
                        assert_eq!(
                            stroke,
                            model.output_row(OutputKind::SuspensionDeflection(k)).unwrap(),
                            "{tag} damper {k}"
                        );
                    }
                }
                if st.shock_absorber.is_none() {
                    assert!(
                        model.output_row(OutputKind::DamperStroke(k)).is_err(),
                        "{tag}: damper-{k} at an undamped station"
                    );
                }
            }
            let first = model.output_row(OutputKind::PitchAtFirstStation).unwrap();
            let arm1 = v.stations[0].trailing_arm.as_ref().unwrap();
            let lever1 =
                if kind.linkage() { arm1.a_t_m } else { arm1.a_t_m - arm1.arm_length_m * arm1.theta0_rad.cos() };
            assert_rows_close(
                &first,
                &{
                    let mut r = vec![0.0; n];
                    r[1] = lever1;
                    r
                },
                1e-15,
                &tag,
            );
            // Out-of-range stations are errors.
            for k in [0, model.station_count() + 1] {
                assert!(model.output_row(OutputKind::WheelBounce(k)).is_err(), "{tag}: wheel-{k}");
                assert!(model.output_row(OutputKind::SuspensionDeflection(k)).is_err(), "{tag}: suspension-{k}");
            }
        }
    }
}

#[test]
fn damper_rows_build_the_damping_matrix() {
    // C = Σ 2 c r rᵀ over the damper-stroke rows: the output and the matrix agree.
    for v in presets() {
        for kind in ModelKind::ALL {
            let model = RideModel::new(&v, kind).unwrap();
            let c = 1000.0;
            let mut expected = zeros(model.dof());
            for k in 1..=model.station_count() {
                if let Ok(row) = model.output_row(OutputKind::DamperStroke(k)) {
                    add_outer(&mut expected, &row, 2.0 * c);
                }
            }
            let got = dense(&model.damping_matrix(LinearDamping::Constant(c)));
            let scale = expected.iter().flatten().fold(0.0_f64, |m, x| m.max(x.abs()));
            for (gr, er) in got.iter().zip(&expected) {
                for (g, e) in gr.iter().zip(er) {
                    assert!((g - e).abs() <= 1e-12 * scale, "{} Model {kind}: C {g} vs {e}", v.name);
                }
            }
        }
    }
}

#[test]
fn output_kinds_round_trip_and_unknown_names_fail() {
    let mut seen = 0;
    for v in presets() {
        for kind in ModelKind::ALL {
            let model = RideModel::new(&v, kind).unwrap();
            for map in model.output_maps() {
                let name = map.kind.to_string();
                let back: OutputKind = name.parse().unwrap_or_else(|e| panic!("`{name}` does not parse: {e}"));
                assert_eq!(back, map.kind, "round trip of `{name}`");
                assert_eq!(model.output_row(back).unwrap(), map.row);
                seen += 1;
            }
        }
    }
    assert!(seen > 100);
    for bad in
        ["", "bogus", "hull_bounce", "Hull-Bounce", "wheel-", "wheel-x", "damper-1.5", "arm-rotation--1", "suspension-"]
    {
        assert!(bad.parse::<OutputKind>().is_err(), "`{bad}` should not parse");
    }
}

// ---------------------------------------------------------------------------------------------
// Exact planar geometry of the trailing arm, differentiated numerically
// ---------------------------------------------------------------------------------------------

/// Hull-fixed point (a ahead, b below the c.g.) after the hull moves down by `y_h` and pitches
/// nose-up by `phi`: (x forward, y downward), exact rigid rotation.
fn hull_point(a: f64, b: f64, y_h: f64, phi: f64) -> (f64, f64) {
    (a * phi.cos() + b * phi.sin(), -a * phi.sin() + b * phi.cos() + y_h)
}

/// Point at `along` (towards the wheel) and `below` (perpendicular, downward side) of an arm
/// hinged at the hull point (a_t, b_t) and inclined at the absolute angle `theta` below the
/// horizontal (x forward, y downward).
fn arm_point(a_t: f64, b_t: f64, along: f64, below: f64, y_h: f64, phi: f64, theta: f64) -> (f64, f64) {
    let (hx, hy) = hull_point(a_t, b_t, y_h, phi);
    (hx - along * theta.cos() + below * theta.sin(), hy + along * theta.sin() + below * theta.cos())
}

/// Gradient of f(y_h, φ, y_w) by central differences, where the arm angle follows the wheel's
/// vertical position exactly: y_w = (hinge y) + R sin θ − R sin θ0.
fn gradient_q(f: &dyn Fn(f64, f64, f64) -> f64, a_t: f64, b_t: f64, r: f64, theta0: f64) -> [f64; 3] {
    let eval = |y_h: f64, phi: f64, y_w: f64| {
        let (_, hy) = hull_point(a_t, b_t, y_h, phi);
        let sin_theta = (y_w - hy + b_t + r * theta0.sin()) / r;
        f(y_h, phi, sin_theta.asin())
    };
    let h = 1e-6;
    [
        (eval(h, 0.0, 0.0) - eval(-h, 0.0, 0.0)) / (2.0 * h),
        (eval(0.0, h, 0.0) - eval(0.0, -h, 0.0)) / (2.0 * h),
        (eval(0.0, 0.0, h) - eval(0.0, 0.0, -h)) / (2.0 * h),
    ]
}

#[test]
fn trailing_arm_damper_row_is_the_geometric_damper_compression() {
    // Damper end B placed on the line through end A at the inclination β0, so the geometry is
    // exactly consistent with (β0, θ0, ζ0, S).
    let (a_t, b_t, r, theta0, s_l, s_p, beta0, length) = (1.2, 0.6, 0.32, 0.45, 0.2, 0.17, 0.65_f64, 0.5);
    let (ax, ay) = arm_point(a_t, b_t, s_l, s_p, 0.0, 0.0, theta0);
    let (a_s, b_s) = (ax - length * beta0.cos(), ay - length * beta0.sin());
    let arm = Arm { a_t, b_t, r, theta0, k_theta: 1.0e4, m_w: 100.0, k_w: 6.0e5 };
    let rear = Arm { a_t: -1.0, ..arm };
    let mut front = arm.station();
    front.trailing_arm.as_mut().unwrap().damper_mount = Some(trackride::vehicle::DamperMount {
        a_s_m: a_s,
        b_s_m: b_s,
        beta0_rad: Some(beta0),
        s_l_m: s_l,
        s_p_m: s_p,
        zeta0_rad: None,
    });
    let mut v = vehicle("damper-geometry", 9000.0, 16000.0, vec![front, rear.station()], None);
    v.shock_absorbers = vec![shock(vec![1], 2.0e4)];
    let model = RideModel::new(&v, ModelKind::III).unwrap();
    let row = model.output_row(OutputKind::DamperStroke(1)).unwrap();

    let damper_length = |y_h: f64, phi: f64, theta: f64| {
        let (bx, by) = hull_point(a_s, b_s, y_h, phi);
        let (ax, ay) = arm_point(a_t, b_t, s_l, s_p, y_h, phi, theta);
        (bx - ax).hypot(by - ay)
    };
    let g = gradient_q(&damper_length, a_t, b_t, r, theta0);
    // The library's stroke is compression-positive (like δ = y_h − a φ − y_w): −dℓ.
    let expected = [-g[0], -g[1], -g[2], 0.0];
    eprintln!("damper row {row:?} vs geometric −∇ℓ {expected:?}");
    assert_rows_close(&row, &expected, 1e-7, "damper row vs geometry");
    // Sanity: the lever λ = S cos γ0 /(R cos θ0) is what the wheel sees.
    let gamma0 = beta0 + theta0 + s_p.atan2(s_l) - std::f64::consts::FRAC_PI_2;
    let lambda = s_l.hypot(s_p) * gamma0.cos() / (r * theta0.cos());
    assert!(rel(-row[2], lambda) < 1e-12);
}

#[test]
fn trailing_arm_mass_matrix_is_the_exact_kinetic_energy() {
    // M = diag(m_h, I_h) + Σ 2 m_w JᵀJ with J the Jacobian of the exact wheel-centre position.
    let (arm, _, arms) = arm_and_idealized(0.45, 0.6, 9000.0, 16000.0);
    let model = RideModel::new(&arm, ModelKind::III).unwrap();
    let n = model.dof();
    let mut expected = zeros(n);
    expected[0][0] = 9000.0;
    expected[1][1] = 16000.0;
    for (i, a) in arms.iter().enumerate() {
        let x = |y_h: f64, phi: f64, theta: f64| arm_point(a.a_t, a.b_t, a.r, 0.0, y_h, phi, theta).0;
        let y = |y_h: f64, phi: f64, theta: f64| arm_point(a.a_t, a.b_t, a.r, 0.0, y_h, phi, theta).1;
        for f in [&x as &dyn Fn(f64, f64, f64) -> f64, &y] {
            let g = gradient_q(f, a.a_t, a.b_t, a.r, a.theta0);
            let mut row = vec![0.0; n];
            row[0] = g[0];
            row[1] = g[1];
            row[2 + i] = g[2];
            add_outer(&mut expected, &row, 2.0 * a.m_w);
        }
    }
    let got = dense(&model.mass_matrix());
    for i in 0..n {
        for j in 0..n {
            let tol = 1e-6 * expected[i][i].abs().max(expected[j][j].abs());
            assert!(
                (got[i][j] - expected[i][j]).abs() <= tol,
                "M[{i}][{j}]: {} vs exact {}",
                got[i][j],
                expected[i][j]
            );
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Terrain contact points
// ---------------------------------------------------------------------------------------------

/// Every wheel reads the terrain under its centre; each free track segment reads it between its
/// guide wheel and the outermost road wheel it spans (thesis eqs 4.23–4.26): the leading
/// segment between the front guide wheel and road wheel 1, the trailing one between the last
/// road wheel and the rear guide wheel.
#[test]
fn segment_contact_points_lie_between_their_guide_wheel_and_outer_road_wheel() {
    let six = (0..6).map(|i| idealized_station(2.0 - 0.8 * i as f64, 2.5e5, 150.0, 1.0e6)).collect();
    let mut vehicles = presets();
    vehicles.push(vehicle("six", 20_000.0, 6.0e4, six, Some(track(2.0e6, 6.0e4, 2.7, -2.6))));
    for v in vehicles {
        let t = v.track.as_ref().expect("tracked vehicle");
        for kind in [ModelKind::II, ModelKind::IV] {
            let Ok(model) = RideModel::new(&v, kind) else { continue };
            let n = model.station_count();
            let points = model.contact_points();
            assert_eq!(points.len(), n + 2, "{} Model {kind}", v.name);
            let (first, last) = (points[0], points[n - 1]);
            let (leading, trailing) = (points[n], points[n + 1]);
            let name = &v.name;
            let tag = format!("{name} Model {kind}: wheels {first}..{last}, leading {leading}, trailing {trailing}");
            assert!(first < leading && leading < t.front_wheel.a_m, "{tag}");
            assert!(t.rear_wheel.a_m < trailing && trailing < last, "{tag}");
            assert!((leading - 0.5 * (first + t.front_wheel.a_m)).abs() < 1e-12, "{tag}");
            assert!((trailing - 0.5 * (last + t.rear_wheel.a_m)).abs() < 1e-12, "{tag}");
        }
    }
}

/// The grid solver (`frequency::coordinate_responses`: the model's matrices laid out once for
/// every frequency) gives the single-frequency solver's responses bit for bit, for the moving
/// vehicle's input, in both capacities of the stack solver: the M113 A1 in Models I–IV (order
/// 3 + wheels ≤ 8) and the seven-wheel tank in Model II (order 9).
#[test]
fn the_grid_solver_is_the_single_frequency_solver() {
    use trackride::frequency::{self, InputPattern};
    let a1 = Vehicle::load("m113a1").unwrap();
    let cases = [
        (a1.clone(), ModelKind::I),
        (a1.clone(), ModelKind::II),
        (a1.clone(), ModelKind::III),
        (a1, ModelKind::IV),
        (tank(true), ModelKind::II),
    ];
    let bits = |q: &[frequency::C64]| q.iter().map(|z| (z.re.to_bits(), z.im.to_bits())).collect::<Vec<_>>();
    for (vehicle, kind) in cases {
        let model = RideModel::new(&vehicle, kind).unwrap();
        let lin = model.linear(LinearDamping::Nominal);
        let wheels = model.contact_points()[..model.station_count()].to_vec();
        let pattern = |f: f64| frequency::input_vector(InputPattern::Moving { speed_m_per_s: 4.2 }, &wheels, f);
        let grid = frequency::thesis_grid();
        let on_grid = frequency::coordinate_responses(&lin, &grid, pattern).unwrap();
        assert_eq!(on_grid.len(), grid.len());
        for (&f, q) in grid.iter().zip(&on_grid) {
            let single = frequency::coordinate_response(&lin, f, &pattern(f)).unwrap();
            assert_eq!(q.len(), model.dof());
            assert_eq!(bits(q), bits(&single), "{} Model {kind} at {f} Hz", vehicle.name);
        }
    }
}

/// The transient right-hand side's summed form (`NonlinearModel::accelerations` without a
/// record: the linear elements' forces as matrix products, the others grouped by law on padded
/// rows) gives the element-by-element accelerations (the form with a record) to rounding: every
/// preset in Models I–IV, the M113 A1 with a tensioned track (its constant track pulls) and the
/// seven-wheel tank in Model II (order 9, the 16-wide form), under all 72 combinations of the
/// force laws, at seeded random states (coordinates ± 5 cm or rad/20, rates ± 1 m/s, terrain
/// ± 0.15 m), with and without an external load, and with the terrain heights left out (read
/// as flat by both forms).
#[test]
fn the_summed_right_hand_side_is_the_element_by_element_one() {
    use trackride::model::element::ElementKind;
    use trackride::model::forces::{Contact, DamperLaw, ElementForces, ForceLaws, FrictionLaw, NonlinearModel};
    use trackride::numeric::rng::SplitMix64;
    let mut rng = SplitMix64::new(11);
    let mut uniform = |half: f64| (2.0 * rng.next_f64() - 1.0) * half;
    let mut cases: Vec<(Vehicle, ModelKind)> = Vec::new();
    let mut tensioned = Vehicle::load("m113a1").unwrap();
    tensioned.track.as_mut().unwrap().static_tension_n = Some(30_000.0);
    for v in ["m113a1", "m113a2", "m113a1half"].map(|p| Vehicle::load(p).unwrap()).into_iter().chain([tensioned]) {
        cases.extend([ModelKind::I, ModelKind::II, ModelKind::III, ModelKind::IV].map(|k| (v.clone(), k)));
    }
    cases.push((tank(true), ModelKind::II));
    let mut all_laws = Vec::new();
    for dampers in [DamperLaw::Piecewise, DamperLaw::Linear, DamperLaw::Off] {
        for friction in [FrictionLaw::Off, FrictionLaw::Ideal, FrictionLaw::Regularized { band_m_per_s: 0.01 }] {
            for (bump_stops, track_segments) in [(false, false), (false, true), (true, false), (true, true)] {
                for contact in [Contact::Bilateral, Contact::Unilateral] {
                    all_laws.push(ForceLaws { dampers, friction, bump_stops, contact, track_segments });
                }
            }
        }
    }
    let (mut worst, mut pulls) = (0.0_f64, 0);
    for (vehicle, kind) in &cases {
        let model = RideModel::new(vehicle, *kind).unwrap();
        pulls += model.elements().iter().filter(|e| matches!(e.kind, ElementKind::TrackPull { .. })).count();
        for &laws in &all_laws {
            let nl = NonlinearModel::new(&model, laws);
            let n = nl.dof();
            let points = nl.contact_points().len();
            for trial in 0..12 {
                let q: Vec<f64> = (0..n).map(|_| uniform(0.05)).collect();
                let qd: Vec<f64> = (0..n).map(|_| uniform(1.0)).collect();
                let heights: Vec<f64> = (0..points).map(|_| uniform(0.15)).collect();
                let heights = if trial % 4 == 3 { &[][..] } else { &heights[..] };
                let (mut summed, mut by_element) = (vec![0.0; n], vec![0.0; n]);
                let load: Vec<f64> = (0..n).map(|_| uniform(2.0e4)).collect();
                let load = (trial % 2 == 1).then_some(load.as_slice());
                nl.accelerations_loaded(&q, &qd, heights, load, &mut summed, None);
                let mut record = ElementForces::default();
                nl.accelerations_loaded(&q, &qd, heights, load, &mut by_element, Some(&mut record));
                // The scale of the terms summed: gravity's 9.81 m/s² against the preloads, or
                // the largest acceleration.
                let scale = by_element.iter().fold(9.81_f64, |m, a| m.max(a.abs()));
                for (a, b) in summed.iter().zip(&by_element) {
                    let difference = (a - b).abs() / scale;
                    assert!(difference.is_finite(), "{} Model {kind} {laws}: {summed:?} {by_element:?}", vehicle.name);
                    worst = worst.max(difference);
                }
            }
        }
    }
    assert!(pulls > 0, "no case with constant track pulls");
    eprintln!("largest difference: {worst:e} of the scale");
    assert!(worst < 1e-12, "summed and element-by-element accelerations differ by {worst:e} of their scale");
}
