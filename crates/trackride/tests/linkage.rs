//! The inclined shock absorber's line of action in the trailing-arm models (III, IV): one
//! moment arm about the torsion bar, so an arm locked to the hull does not stroke the damper;
//! with a consistent mount geometry it is exactly the thesis's row (eqs 2.24–2.25).
#![cfg(test)]

use trackride::model::{LinkageReading, ModelKind, OutputKind, RideModel};
use trackride::vehicle::{PRESETS, Vehicle};

/// The A1 with a sixth station (a copy of station 5, 0.666 m further back) and the idler moved
/// back to keep it behind the last wheel; dampers at stations 1, 3 and 6.
fn six_wheel_a1() -> Vehicle {
    let text = PRESETS[0].toml;
    let start = text.find("[[stations]]  # station 5").unwrap();
    let end = text.find("[[shock_absorbers]]").unwrap();
    let sixth = text[start..end]
        .replace("station 5", "station 6")
        .replace("a_t_m = -1.089", "a_t_m = -1.755")
        .replace("a_s_m = -1.619", "a_s_m = -2.285");
    let text = format!("{}{sixth}{}", &text[..end], &text[end..])
        .replace("stations = [1, 5]", "stations = [1, 3, 6]")
        .replace("a_m = -2.037", "a_m = -2.7");
    Vehicle::from_toml_str(&text, "six-wheel-a1.toml").unwrap()
}

fn vehicles() -> Vec<Vehicle> {
    let mut v: Vec<Vehicle> = PRESETS.iter().map(|p| Vehicle::load(p.name).unwrap()).collect();
    v.push(six_wheel_a1());
    v
}

/// Hull bounce y_h, pitch φ and every wheel placed so that each arm turns with the hull
/// (θ_w = φ): y_w = y_h + (R cos θ0 − a_t) φ, i.e. the arm-rotation output equals φ.
fn locked(model: &RideModel, y_h: f64, phi: f64) -> Vec<f64> {
    let n = model.dof();
    let mut q = vec![0.0; n];
    q[0] = y_h;
    q[1] = phi;
    for k in 1..=model.station_count() {
        // The arm-rotation row is linear in y_w with slope 1/(R cos θ0): solve row·q = φ.
        let row = model.output_row(OutputKind::ArmRotation(k)).unwrap();
        let rest: f64 = row[0] * y_h + row[1] * phi;
        q[1 + k] = (phi - rest) / row[1 + k];
    }
    q
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

#[test]
fn a_locked_arm_does_not_stroke_the_damper() {
    let mut checked = 0;
    for v in vehicles() {
        for kind in [ModelKind::III, ModelKind::IV] {
            let Ok(model) = RideModel::new(&v, kind) else { continue };
            let q = locked(&model, 0.013, 0.021);
            for k in 1..=model.station_count() {
                let arm = dot(&model.output_row(OutputKind::ArmRotation(k)).unwrap(), &q);
                assert!((arm - 0.021).abs() < 1e-12, "arm {k} not locked: {arm}");
                let Ok(row) = model.output_row(OutputKind::DamperStroke(k)) else { continue };
                let stroke = dot(&row, &q);
                assert!(stroke.abs() < 1e-12, "{} Model {kind} station {k}: stroke {stroke} m", v.name);
                checked += 1;
                // The thesis reading mixes two levers (and reverses one sign): it strokes.
                let thesis = RideModel::with_linkage_reading(&v, kind, LinkageReading::Thesis).unwrap();
                let stroke = dot(&thesis.output_row(OutputKind::DamperStroke(k)).unwrap(), &q);
                assert!(stroke.abs() > 1e-4, "{} Model {kind} station {k}: thesis reading stroke {stroke}", v.name);
            }
        }
    }
    assert_eq!(checked, 2 * (2 + 3 + 3 + 3), "damped stations of A1, A2, A1½ and the six-wheel A1, Models III and IV");
}

/// The arm mount A placed exactly on the line through the hull mount B at β0: then the
/// moment arm of B with β0, κ = (a_t − a_s) sin β0 + (b_s − b_t) cos β0, equals S cos γ0
/// (γ0 = β0 + θ0 + ζ0 − π/2), and the row is the row of eqs 2.24–2.25 (the earlier
/// formulation, λ = S cos γ0/(R cos θ0) on the arm, κ on the hull pitch) to 1e-9.
#[test]
fn with_consistent_mounts_the_row_is_the_thesis_row() {
    for preset in PRESETS {
        let mut v = Vehicle::load(preset.name).unwrap();
        for s in &mut v.stations {
            let arm = s.trailing_arm.as_mut().unwrap();
            let (a_t, b_t, theta0) = (arm.a_t_m, arm.b_t_m, arm.theta0_rad);
            let Some(m) = arm.damper_mount.as_mut() else { continue };
            m.zeta0_rad = None; // ζ0 = atan2(S_P, S_L) exactly
            // A = O + S_L (−cos θ0, sin θ0) + S_P (sin θ0, cos θ0) (a ahead, b below).
            let (ax, ay) = (
                a_t - m.s_l_m * theta0.cos() + m.s_p_m * theta0.sin(),
                b_t + m.s_l_m * theta0.sin() + m.s_p_m * theta0.cos(),
            );
            // Keep B's depth and slide it along the line through A at β0.
            let run = (ay - m.b_s_m) / m.beta0_rad.unwrap().tan();
            m.a_s_m = ax - run;
        }
        for kind in [ModelKind::III, ModelKind::IV] {
            let model = RideModel::new(&v, kind).unwrap();
            for (i, st) in v.stations.iter().enumerate() {
                if v.shock_absorber_at(i).is_none() {
                    continue;
                }
                let arm = st.trailing_arm.as_ref().unwrap();
                let m = arm.damper_mount.as_ref().unwrap();
                let beta0 = m.beta0_rad.unwrap();
                let gamma0 = beta0 + arm.theta0_rad + m.zeta0() - std::f64::consts::FRAC_PI_2;
                let lambda = m.overhang_m() * gamma0.cos() / (arm.arm_length_m * arm.theta0_rad.cos());
                let kappa = (arm.a_t_m - m.a_s_m) * beta0.sin() + (m.b_s_m - arm.b_t_m) * beta0.cos();
                let row = model.output_row(OutputKind::DamperStroke(i + 1)).unwrap();
                let expected = [lambda, kappa - lambda * arm.a_t_m, -lambda];
                let got = [row[0], row[1], row[2 + i]];
                for (g, e) in got.iter().zip(expected) {
                    assert!((g - e).abs() < 1e-9, "{} Model {kind} station {}: {got:?} vs {expected:?}", v.name, i + 1);
                }
            }
        }
    }
}
