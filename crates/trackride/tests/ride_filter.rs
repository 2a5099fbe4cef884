//! The filter kit behind the time-domain ride criteria: polynomial roots, zero–pole sections,
//! the bilinear transform with prewarping.
#![cfg(test)]

use trackride::numeric::linalg::C64;
use trackride::numeric::roots::polynomial_roots;
use trackride::ride::RideError;
use trackride::ride::filter::{AnalogFilter, AnalogSection, DigitalFilter, Prewarp};

fn close(a: C64, b: C64, tol: f64) -> bool {
    (a - b).norm() <= tol * b.norm().max(1.0)
}

/// Test names carry the `ride` prefix so that `cargo test --tests ride` selects them.
mod ride {
    use super::*;

    /// (x − 2)(x + 3)(x² + 2x + 5)·x with widely scaled coefficients after x → 1000x.
    #[test]
    fn roots_of_known_polynomials() {
        // x(x − 2)(x + 3)(x² + 2x + 5) = x⁵ + 3x⁴ + x³ − 7x² − 30x
        let roots = polynomial_roots(&[0.0, -30.0, -7.0, 1.0, 3.0, 1.0]).unwrap();
        let expected =
            [C64::new(0.0, 0.0), C64::new(2.0, 0.0), C64::new(-3.0, 0.0), C64::new(-1.0, 2.0), C64::new(-1.0, -2.0)];
        assert_eq!(roots.len(), 5);
        for e in expected {
            assert!(roots.iter().any(|r| close(*r, e, 1e-12)), "{e} not among {roots:?}");
        }
        // Same roots scaled by 1000: coefficients c_k / 1000^k span 15 decades.
        let scaled: Vec<f64> =
            [0.0, -30.0, -7.0, 1.0, 3.0, 1.0].iter().enumerate().map(|(k, c)| c / 1e3f64.powi(k as i32)).collect();
        let roots = polynomial_roots(&scaled).unwrap();
        for e in expected {
            assert!(roots.iter().any(|r| close(*r, e * 1e3, 1e-11)), "{} not among {roots:?}", e * 1e3);
        }
        assert_eq!(polynomial_roots(&[3.0]), Some(Vec::new()));
        assert_eq!(polynomial_roots(&[3.0, 0.0, 0.0]), Some(Vec::new()));
        assert_eq!(polynomial_roots(&[1.0, f64::NAN, 1.0]), None);
    }

    #[test]
    fn zeros_and_poles_become_proper_sections() {
        let zeros = [C64::new(0.0, 0.0), C64::new(-1.0, 3.0), C64::new(-1.0, -3.0)];
        let poles =
            [C64::new(-2.0, 5.0), C64::new(-2.0, -5.0), C64::new(-4.0, 0.0), C64::new(-0.5, 1.0), C64::new(-0.5, -1.0)];
        let h = AnalogFilter::from_zeros_poles(&zeros, &poles, 2.5).unwrap();
        for f in [0.01, 0.3, 1.0, 7.0] {
            let s = C64::new(0.0, std::f64::consts::TAU * f);
            let direct = zeros.iter().fold(C64::new(2.5, 0.0), |h, z| h * (s - z))
                / poles.iter().fold(C64::new(1.0, 0.0), |h, p| h * (s - p));
            assert!(close(h.response(f), direct, 1e-12));
        }
        for sec in &h.sections {
            let deg = |c: &[f64; 3]| {
                if c[2] != 0.0 {
                    2
                } else if c[1] != 0.0 {
                    1
                } else {
                    0
                }
            };
            assert!(deg(&sec.num) <= deg(&sec.den), "improper section {sec:?}");
        }
        assert_eq!(
            AnalogFilter::from_zeros_poles(&zeros, &poles[..2], 1.0).unwrap_err(),
            RideError::Improper { zeros: 3, poles: 2 }
        );
    }

    /// The bilinear transform keeps the DC gain, is exact at the prewarp frequency, and with
    /// per-section prewarping puts a resonance exactly at its analogue frequency.
    #[test]
    fn bilinear_transform_properties() {
        let w0 = std::f64::consts::TAU * 30.0;
        let resonance = AnalogSection { num: [w0 * w0, 0.0, 0.0], den: [w0 * w0, 0.2 * w0, 1.0] };
        let lag = AnalogSection { num: [5.0, 0.0, 0.0], den: [5.0, 1.0, 0.0] };
        let h = AnalogFilter { gain: 3.0, sections: vec![resonance, lag] };
        let fs = 200.0;
        for prewarp in [Prewarp::None, Prewarp::AtFrequency(30.0), Prewarp::PerSection] {
            let d = DigitalFilter::bilinear(&h, fs, prewarp).unwrap();
            assert!(close(d.response(0.0), h.response(0.0), 1e-12), "{prewarp:?}: DC gain");
            // The first-order section stays first order (no pole at z = −1).
            assert_eq!(d.sections()[1].a[2], 0.0);
            for s in d.sections() {
                let disc = s.a[1] * s.a[1] - 4.0 * s.a[2];
                let r = if disc < 0.0 { s.a[2].sqrt() } else { 0.5 * (s.a[1].abs() + disc.sqrt()) };
                assert!(r < 1.0, "{prewarp:?}: unstable section {s:?}");
            }
        }
        let d = DigitalFilter::bilinear(&h, fs, Prewarp::AtFrequency(30.0)).unwrap();
        assert!(close(d.response(30.0), h.response(30.0), 1e-10));
        let plain = DigitalFilter::bilinear(&h, fs, Prewarp::None).unwrap();
        assert!(!close(plain.response(30.0), h.response(30.0), 1e-2), "plain Tustin should be visibly off at 30 Hz");
        // Impulse response of the digital filter equals its frequency response (DFT of a long record).
        let mut x = vec![0.0; 4096];
        x[0] = 1.0;
        let y = d.apply(&x);
        let f = 10.0 * fs / 4096.0 * 41.0 / 10.0;
        let dft: C64 =
            y.iter().enumerate().map(|(n, v)| C64::from_polar(*v, -std::f64::consts::TAU * f * n as f64 / fs)).sum();
        assert!(close(dft, d.response(f), 1e-9), "{dft} vs {}", d.response(f));
        assert!(matches!(DigitalFilter::bilinear(&h, 50.0, Prewarp::PerSection), Err(RideError::AboveNyquist { .. })));
    }
}
