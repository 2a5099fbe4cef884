//! The classical criteria of thesis §5.2: Dieckmann's K (eq 5.1), Janeway's limit (eq 5.2) and
//! the German k-factor (eqs 5.3–5.5, Table 5.1): their defining properties.
#![cfg(test)]

use std::f64::consts::TAU;
use trackride::ride::criteria::{
    DieckmannZone, JANEWAY_LIMIT, KFactorStep, dieckmann_k, janeway_limit_acceleration, janeway_limit_displacement,
    janeway_value, k_factor_from_acceleration, k_factor_from_displacement, k_factor_from_velocity, sinusoidal_comfort,
};

const INCH: f64 = 0.0254;

/// Test names carry the `ride` prefix so that `cargo test --tests ride` selects them.
mod ride {
    use super::*;

    /// Eq 5.1 in its units (d in mm): d f² at 2 Hz, 5 d f at 20 Hz, 200 d at 100 Hz; the pieces
    /// join at 5 Hz and 40 Hz (the thesis's printed 50 Hz break would jump from 250d to 200d).
    #[test]
    fn dieckmann_pieces_and_continuity() {
        let d = 0.002; // 2 mm
        assert!((dieckmann_k(d, 2.0).unwrap() - 2.0 * 4.0).abs() < 1e-12);
        assert!((dieckmann_k(d, 20.0).unwrap() - 5.0 * 2.0 * 20.0).abs() < 1e-12);
        assert!((dieckmann_k(d, 100.0).unwrap() - 200.0 * 2.0).abs() < 1e-12);
        for f_break in [5.0, 40.0] {
            let below = dieckmann_k(d, f_break - 1e-9).unwrap();
            let above = dieckmann_k(d, f_break + 1e-9).unwrap();
            assert!((below - above).abs() < 1e-6, "jump at {f_break} Hz: {below} → {above}");
        }
        assert_eq!(dieckmann_k(d, 250.0), None);
        assert_eq!(dieckmann_k(d, -1.0), None);
        assert_eq!(DieckmannZone::of(0.5), DieckmannZone::Imperceptible);
        assert_eq!(DieckmannZone::of(5.0), DieckmannZone::Disagreeable);
        assert_eq!(DieckmannZone::of(50.0), DieckmannZone::VeryDisagreeable);
        assert_eq!(DieckmannZone::of(0.01), DieckmannZone::BelowRange);
    }

    /// Eq 5.2 (d in inches) joins at 6 Hz (36d) and 20 Hz (400d) and is linear in d.
    #[test]
    fn janeway_pieces_and_continuity() {
        let d = 0.5 * INCH;
        assert!((janeway_value(d, 3.0).unwrap() - 0.5 * 27.0 / 6.0).abs() < 1e-12);
        assert!((janeway_value(d, 10.0).unwrap() - 0.5 * 100.0).abs() < 1e-12);
        assert!((janeway_value(d, 40.0).unwrap() - 20.0 * 0.5 * 40.0).abs() < 1e-12);
        for (f_break, value) in [(6.0, 36.0), (20.0, 400.0)] {
            let below = janeway_value(d, f_break - 1e-9).unwrap();
            let above = janeway_value(d, f_break + 1e-9).unwrap();
            assert!((below - 0.5 * value).abs() < 1e-6 && (above - 0.5 * value).abs() < 1e-6);
        }
        assert_eq!(janeway_value(d, 0.5), None);
        assert_eq!(janeway_value(d, 61.0), None);
        let j1 = janeway_value(INCH, 8.0).unwrap();
        assert!((janeway_value(3.0 * INCH, 8.0).unwrap() - 3.0 * j1).abs() < 1e-12);
    }

    /// At J = 1/3 the three ranges limit peak jerk, acceleration and velocity to constants:
    /// (2π)³·2 in/s³ = 12.60 m/s³ (1–6 Hz), (2π)²/3 in/s² = 0.334 m/s² (6–20 Hz) and
    /// 2π/60 in/s = 2.66 mm/s (20–60 Hz); Janeway's recommendation as usually quoted is 12.6 m/s³,
    /// 0.33 m/s² and 2.7 mm/s (each to its printed rounding).
    #[test]
    fn janeway_limit_is_constant_jerk_acceleration_velocity() {
        for f in [1.0, 2.0, 3.5, 6.0] {
            let d = janeway_limit_displacement(f).unwrap();
            assert!((janeway_value(d, f).unwrap() - JANEWAY_LIMIT).abs() < 1e-12);
            let jerk = d * (TAU * f).powi(3);
            assert!((jerk - 12.6).abs() < 0.05, "jerk {jerk} m/s³ at {f} Hz");
        }
        for f in [6.5, 10.0, 20.0] {
            let a = janeway_limit_acceleration(f).unwrap();
            assert!((a - 0.33).abs() < 0.005, "peak acceleration {a} m/s² at {f} Hz");
        }
        for f in [21.0, 40.0, 60.0] {
            let v = janeway_limit_displacement(f).unwrap() * TAU * f;
            assert!((v * 1000.0 - 2.7).abs() < 0.05, "peak velocity {v} m/s at {f} Hz");
        }
        assert_eq!(janeway_limit_acceleration(100.0), None);
    }

    /// For a sinusoid, eqs 5.3–5.5 must give the same k from the rms acceleration, velocity
    /// (α = 2πf ν) and displacement (α = (2πf)² σ): the printed χ₂ = 0.112 and χ₃ = 0.71 are
    /// 2π·18/1000 = 0.1131 and (2π)²·18/1000 = 0.7106 rounded, so the forms agree within 1.0 %
    /// and 0.1 %.
    #[test]
    fn k_factor_forms_agree_for_a_sinusoid() {
        for f in [0.5, 1.0, 2.0, 4.0, 8.0, 10.0, 20.0, 50.0] {
            let a_rms = 0.7;
            let v_rms = a_rms / (TAU * f);
            let x_rms = a_rms / (TAU * f).powi(2);
            let ka = k_factor_from_acceleration(a_rms, f);
            let kv = k_factor_from_velocity(v_rms, f);
            let kd = k_factor_from_displacement(x_rms, f);
            assert!((kv / ka - 1.0).abs() < 0.011, "{f} Hz: k from velocity {kv}, acceleration {ka}");
            assert!((kd / ka - 1.0).abs() < 0.001, "{f} Hz: k from displacement {kd}, acceleration {ka}");
        }
        // k = 18α at low frequency, 18α/√2 at f₀ = 10 Hz.
        assert!((k_factor_from_acceleration(1.0, 0.0) - 18.0).abs() < 1e-12);
        assert!((k_factor_from_acceleration(1.0, 10.0) - 18.0 / 2f64.sqrt()).abs() < 1e-12);
    }

    /// Table 5.1: step boundaries 0.1, 0.25, 0.63, 1.6, 4, 10, 25, 63 (a geometric series of ratio
    /// ≈ 2.5) and their descriptions.
    #[test]
    fn k_factor_steps_follow_table_5_1() {
        assert_eq!(KFactorStep::of(0.05), KFactorStep::A);
        assert_eq!(KFactorStep::of(0.1), KFactorStep::B);
        assert_eq!(KFactorStep::of(0.3), KFactorStep::C);
        assert_eq!(KFactorStep::of(1.0), KFactorStep::D);
        assert_eq!(KFactorStep::of(2.0), KFactorStep::E);
        assert_eq!(KFactorStep::of(9.99), KFactorStep::F);
        assert_eq!(KFactorStep::of(24.0), KFactorStep::G);
        assert_eq!(KFactorStep::of(25.0), KFactorStep::H);
        assert_eq!(KFactorStep::of(1000.0), KFactorStep::J);
        assert_eq!(KFactorStep::A.description(), Some("not noticeable"));
        assert_eq!(KFactorStep::F.description(), Some("very strongly noticeable"));
        for pair in KFactorStep::BOUNDARIES.windows(2) {
            let ratio = pair[1] / pair[0];
            assert!((ratio / 10f64.powf(0.4) - 1.0).abs() < 0.04, "{pair:?}");
        }
    }

    /// The bundle of the sinusoidal criteria: 1 mm at 10 Hz gives Dieckmann 5·1·10 = 50, the
    /// k-factor 0.71·(1/√2)·10²/√2 = 35.5 (step H, 25–63); Janeway's limit displacement gives a
    /// ratio of exactly 1; each criterion is absent outside its range.
    #[test]
    fn sinusoidal_comfort_bundle() {
        let c = sinusoidal_comfort(0.001, 10.0);
        assert!((c.dieckmann_k.unwrap() - 50.0).abs() < 1e-9);
        assert!((c.k_factor - 35.5).abs() < 1e-9, "{}", c.k_factor);
        assert_eq!(c.k_step, 'H');
        for f in [2.0, 10.0, 40.0] {
            let ratio = sinusoidal_comfort(janeway_limit_displacement(f).unwrap(), f).janeway_ratio.unwrap();
            assert!((ratio - 1.0).abs() < 1e-12, "{f} Hz: {ratio}");
        }
        assert_eq!(sinusoidal_comfort(0.001, 0.5).janeway_ratio, None);
        assert_eq!(sinusoidal_comfort(0.001, 300.0).dieckmann_k, None);
    }
}
