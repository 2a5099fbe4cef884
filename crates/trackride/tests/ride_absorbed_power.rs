//! Absorbed power (thesis §5.2–5.3, eqs 5.6–5.10 with the corrected numerator of eq 5.10):
//! the coefficient K(f), its spectral factor, the PSD sum and the time-domain filter.
#![cfg(test)]

use std::f64::consts::{PI, TAU};
use trackride::ride::absorbed_power::{
    self, AbsorbedPowerFilter, Axis, HORIZONTAL, VERTICAL, average_power, average_power_time_domain, coefficient,
};
use trackride::ride::{RideError, UniformPsd};

/// Deterministic pseudo-random numbers (xorshift64*), uniform in (0, 1).
struct Rng(u64);

impl Rng {
    fn uniform(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        ((self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    }
    fn gaussian(&mut self) -> f64 {
        let (u, v) = (self.uniform(), self.uniform());
        (-2.0 * u.ln()).sqrt() * (TAU * v).cos()
    }
}

fn sine(amplitude: f64, frequency_hz: f64, sample_rate_hz: f64, seconds: f64) -> Vec<f64> {
    let n = (seconds * sample_rate_hz).round() as usize;
    (0..n).map(|i| amplitude * (TAU * frequency_hz * i as f64 / sample_rate_hz).sin()).collect()
}

/// Test names carry the `ride` prefix so that `cargo test --tests ride` selects them.
mod ride {
    use super::*;

    #[test]
    fn coefficient_is_zero_at_dc_and_positive_on_the_ride_band() {
        for axis in [Axis::Vertical, Axis::Horizontal] {
            assert_eq!(coefficient(axis, 0.0), 0.0, "{axis:?}: K(0) must vanish (F1F4 = F2F3 at ω = 0)");
            for i in 10..=2000 {
                let f = i as f64 * 0.01;
                let k = coefficient(axis, f);
                assert!(k > 0.0, "{axis:?}: K({f}) = {k} not positive");
            }
        }
    }

    /// docs/thesis-reading.md#absorbed-power-numerator: vertical peak ≈ 2.40 W/(m/s²)² near
    /// 4.7 Hz, horizontal ≈ 6.9 near 1.5 Hz.
    /// Measured: vertical 2.3991 at 4.665 Hz, horizontal 6.9148 at 1.472 Hz (1 mHz search);
    /// on the thesis's 0.1 Hz grid 2.3984 at 4.7 Hz and 6.9102 at 1.5 Hz.
    #[test]
    fn coefficient_peaks_match_the_thesis_reading() {
        let peak = |axis: Axis, step: f64| {
            (1..=(20.0 / step) as usize)
                .map(|i| (i as f64 * step, coefficient(axis, i as f64 * step)))
                .fold((0.0, 0.0), |best, p| if p.1 > best.1 { p } else { best })
        };
        let (fv, kv) = peak(Axis::Vertical, 0.001);
        assert!((fv - 4.665).abs() <= 0.002 && (kv - 2.3991).abs() < 5e-4, "vertical peak {kv} at {fv} Hz");
        let (fh, kh) = peak(Axis::Horizontal, 0.001);
        assert!((fh - 1.472).abs() <= 0.002 && (kh - 6.9148).abs() < 5e-4, "horizontal peak {kh} at {fh} Hz");
        let (fv, kv) = peak(Axis::Vertical, 0.1);
        assert!((fv - 4.7).abs() < 1e-9 && (kv - 2.40).abs() < 0.005, "vertical 0.1 Hz grid peak {kv} at {fv}");
        let (fh, kh) = peak(Axis::Horizontal, 0.1);
        assert!((fh - 1.5).abs() < 1e-9 && (kh - 6.9).abs() < 0.05, "horizontal 0.1 Hz grid peak {kh} at {fh}");
    }

    /// K = −Im G(jω)/ω (power = Re(F v*), v = a/(jω), F = G a), computed through the apparent
    /// mass, equals the closed form of eq 5.10 (corrected) term by term.
    #[test]
    fn coefficient_is_the_dissipative_part_of_the_apparent_mass() {
        for axis in [Axis::Vertical, Axis::Horizontal] {
            for i in 1..=400 {
                let f = i as f64 * 0.1;
                let g = absorbed_power::apparent_mass(axis, f);
                let via_g = -g.im / (TAU * f);
                let k = coefficient(axis, f);
                assert!((via_g - k).abs() <= 1e-9 * k.abs(), "{axis:?} {f} Hz: {via_g} vs {k}");
            }
        }
    }

    /// δK₀K₁ converts the static mass K₀ in slug to kg: δK₁ = 10.764·1.356 = 14.596 ≈ 14.5939 kg/slug.
    #[test]
    fn static_apparent_mass_is_the_body_mass() {
        let slug = 14.593_903;
        for (body, k0) in [(&VERTICAL, 4.354), (&HORIZONTAL, 4.353)] {
            let m0 = body.static_mass();
            assert!((m0 / (k0 * slug) - 1.0).abs() < 3e-4, "M0 = {m0} kg");
            let g0 = body.apparent_mass(0.0);
            assert!((g0.re - m0).abs() < 1e-12 * m0 && g0.im == 0.0);
        }
        assert!((VERTICAL.static_mass() - 63.55).abs() < 0.01);
    }

    /// Kramers–Kronig sum rule for a causal apparent mass with G(∞) = 0:
    /// ∫₀^∞ K df = (1/2π)∫₀^∞ −Im G/ω dω = (1/2π)(π/2)(G(0) − G(∞)) = M₀/4.
    #[test]
    fn coefficient_obeys_the_sum_rule() {
        for body in [&VERTICAL, &HORIZONTAL] {
            // f = f_s tan θ maps [0, ∞) to [0, π/2); the integrand K f_s sec²θ stays finite.
            let fs = 5.0;
            let n = 20_000;
            let h = 0.5 * PI / n as f64;
            let g = |theta: f64| {
                if theta >= 0.5 * PI {
                    // K ~ C/f² (vertical) or C/f⁴ (horizontal): the limit of K f_s sec²θ.
                    let f = 1e7;
                    return body.coefficient(f) * f * f / fs;
                }
                let f = fs * theta.tan();
                body.coefficient(f) * fs / theta.cos().powi(2)
            };
            let simpson: f64 = (0..=n)
                .map(|i| {
                    let w = if i == 0 || i == n {
                        1.0
                    } else if i % 2 == 1 {
                        4.0
                    } else {
                        2.0
                    };
                    w * g(i as f64 * h)
                })
                .sum::<f64>()
                * h
                / 3.0;
            let expected = body.static_mass() / 4.0;
            assert!((simpson / expected - 1.0).abs() < 1e-6, "∫K df = {simpson}, M0/4 = {expected}");
        }
    }

    #[test]
    fn spectral_factor_reproduces_the_coefficient() {
        for body in [&VERTICAL, &HORIZONTAL] {
            let h = body.spectral_factor().unwrap();
            for i in 1..=5000 {
                let f = i as f64 * 0.02;
                let k = body.coefficient(f);
                let h2 = h.response(f).norm_sqr();
                assert!((h2 / k - 1.0).abs() < 1e-9, "|H|² = {h2}, K = {k} at {f} Hz");
            }
            // Stable and minimum phase: poles in the open, zeros in the closed left half plane.
            for s in &h.sections {
                let [a0, a1, a2] = s.den;
                assert!(a0 > 0.0 && a1 > 0.0 && a2 >= 0.0, "unstable section {s:?}");
                let [b0, b1, b2] = s.num;
                assert!(b0 >= 0.0 && b1 >= 0.0 && b2 >= 0.0, "non-minimum-phase section {s:?}");
            }
        }
    }

    /// The bin sum of eq 5.6 on the thesis's grid (0.1 Hz from 0.1 Hz): 100 bins up to 10 Hz and
    /// 200 up to 20 Hz, both ends included, equal to a hand-written sum.
    #[test]
    fn psd_sum_uses_inclusive_bins() {
        let values: Vec<f64> = (0..300).map(|j| 0.01 * (1.0 + 0.1 * j as f64)).collect();
        let psd = UniformPsd::new(0.1, 0.1, &values).unwrap();
        for (axis, upper, bins) in [(Axis::Vertical, 10.0, 100), (Axis::Horizontal, 20.0, 200)] {
            let p = average_power(axis, &psd, 0.1, upper).unwrap();
            assert_eq!(p.contributions_w.len(), bins);
            assert!((p.frequencies_hz[0] - 0.1).abs() < 1e-12);
            assert!((p.frequencies_hz[bins - 1] - upper).abs() < 1e-9);
            let by_hand: f64 = (1..=bins).map(|j| coefficient(axis, 0.1 * j as f64) * values[j - 1] * 0.1).sum();
            assert!((p.total_w - by_hand).abs() < 1e-12 * by_hand, "{} vs {by_hand}", p.total_w);
            let sum: f64 = p.contributions_w.iter().sum();
            assert_eq!(sum, p.total_w);
        }
    }

    /// One bin holding a sinusoid of amplitude A (mean square A²/2 = S Δf) gives K(f)·A²/2.
    #[test]
    fn psd_sum_of_a_single_line_is_k_times_mean_square() {
        let (a, df) = (0.8, 0.1);
        let mut values = vec![0.0; 200];
        values[46] = a * a / 2.0 / df; // f = 0.1 + 46·0.1 = 4.7 Hz
        let psd = UniformPsd::new(0.1, df, &values).unwrap();
        let p = average_power(Axis::Vertical, &psd, 0.1, 20.0).unwrap();
        let expected = coefficient(Axis::Vertical, 4.7) * a * a / 2.0;
        assert!((p.total_w - expected).abs() < 1e-12, "{} vs {expected}", p.total_w);
        assert!((expected - 2.3984 * 0.32).abs() < 1e-3);
    }

    /// The digital filter's |H_d|² against K at 1 kHz: measured maximum deviation on 0.1–20 Hz
    /// 0.20 % vertical, 0.52 % horizontal (the bilinear frequency warping, ∝ (f/f_s)², largest at
    /// 20 Hz where K is small and steep); below 5 Hz 0.016 % and 0.027 %, exact at the prewarp
    /// frequency (the peak of K). Tolerances 0.6 % on 0.1–20 Hz, 0.05 % on 0.1–5 Hz, 10⁻⁶ at f_p.
    #[test]
    fn digital_filter_matches_the_coefficient() {
        for axis in [Axis::Vertical, Axis::Horizontal] {
            let filter = AbsorbedPowerFilter::new(axis, 1000.0).unwrap();
            let err = |f: f64| filter.digital().response(f).norm_sqr() / coefficient(axis, f) - 1.0;
            let worst = |lo: usize, hi: usize| (lo..=hi).map(|i| err(0.1 * i as f64).abs()).fold(0.0, f64::max);
            let (band, low) = (worst(1, 200), worst(1, 50));
            eprintln!("{axis:?}: max |H_d|²/K − 1 at 1 kHz: {band:.2e} on 0.1–20 Hz, {low:.2e} on 0.1–5 Hz");
            assert!(band < 6e-3 && low < 5e-4, "{axis:?}: {band}, {low}");
            assert!(err(AbsorbedPowerFilter::prewarp_hz(axis)).abs() < 1e-6);
        }
    }

    /// Time domain against the frequency-domain formula: a sine of amplitude A at f absorbs
    /// K(f)·A²/2. 1 kHz sampling, 4 s discarded, then 40 s (an integer number of periods).
    /// Tolerance 0.6 % (the filter accuracy above); measured ≤ 0.20 % vertical, 0.52 % horizontal.
    #[test]
    fn time_domain_power_of_sines() {
        let fs = 1000.0;
        let a = 1.3;
        for axis in [Axis::Vertical, Axis::Horizontal] {
            let mut worst: f64 = 0.0;
            for f in [0.5, 1.0, 1.5, 2.0, 3.0, 4.7, 6.0, 8.0, 10.0, 15.0, 20.0] {
                let x = sine(a, f, fs, 44.0);
                let p = average_power_time_domain(axis, &x, fs, 4.0).unwrap();
                let expected = coefficient(axis, f) * a * a / 2.0;
                let err = p / expected - 1.0;
                worst = worst.max(err.abs());
                assert!(err.abs() < 6e-3, "{axis:?} {f} Hz: {p} W vs {expected} W ({err:+.2e})");
            }
            eprintln!("{axis:?}: sines, max |P/(K A²/2) − 1| = {worst:.2e}");
        }
    }

    /// "White-ish" noise: a random-phase multisine with Rayleigh-distributed amplitudes (Gaussian
    /// in distribution) on a 0.05 Hz grid from 0.5 to 20 Hz. Its PSD is known exactly
    /// (S_i = A_i²/(2Δf)), so the eq 5.6 sum over it is the exact expectation; averaging the filter
    /// output over whole periods (20 s) must reproduce it. Tolerance 0.5 %; measured −0.03 % vertical, −0.007 % horizontal.
    #[test]
    fn time_domain_power_of_multisine_noise() {
        let (fs, df) = (1000.0, 0.05);
        let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
        let lines: Vec<(f64, f64, f64)> = (10..=400)
            .map(|i| {
                let amp = (-2.0 * rng.uniform().ln()).sqrt() * 0.05; // Rayleigh
                (i as f64 * df, amp, TAU * rng.uniform())
            })
            .collect();
        let n = (44.0 * fs) as usize;
        let x: Vec<f64> = (0..n)
            .map(|k| {
                let t = k as f64 / fs;
                lines.iter().map(|(f, a, ph)| a * (TAU * f * t + ph).sin()).sum()
            })
            .collect();
        let psd_values: Vec<f64> = lines.iter().map(|(_, a, _)| a * a / (2.0 * df)).collect();
        let psd = UniformPsd::new(0.5, df, &psd_values).unwrap();
        for axis in [Axis::Vertical, Axis::Horizontal] {
            let expected = average_power(axis, &psd, 0.5, 20.0).unwrap().total_w;
            let p = average_power_time_domain(axis, &x, fs, 4.0).unwrap();
            let err = p / expected - 1.0;
            eprintln!("{axis:?} multisine: {p:.5} W vs {expected:.5} W ({err:+.2e})");
            assert!(err.abs() < 5e-3, "{axis:?}: {p} vs {expected}");
        }
    }

    /// Gaussian white noise of variance σ² at f_s has the one-sided PSD S₀ = 2σ²/f_s up to f_s/2;
    /// by the sum rule it absorbs S₀·M₀/4 (horizontal: K beyond 250 Hz and the filter's warping
    /// change this by < 0.05 %). The statistical error is estimated from 40 batch means; the test
    /// allows 4 standard errors.
    #[test]
    fn time_domain_power_of_white_noise_obeys_the_sum_rule() {
        let fs = 500.0;
        let sigma = 0.7;
        let mut rng = Rng(0xD1B5_4A32_D192_ED03);
        let x: Vec<f64> = (0..(4000.0 * fs) as usize).map(|_| sigma * rng.gaussian()).collect();
        let filter = AbsorbedPowerFilter::new(Axis::Horizontal, fs).unwrap();
        let p = filter.power_signal(&x);
        let skip = (2.0 * fs) as usize;
        let batches: Vec<f64> = p[skip..].chunks(((p.len() - skip) / 40).max(1)).take(40).map(mean).collect();
        let m = mean(&batches);
        let se = (batches.iter().map(|b| (b - m).powi(2)).sum::<f64>() / (39.0 * 40.0)).sqrt();
        let expected = 2.0 * sigma * sigma / fs * HORIZONTAL.static_mass() / 4.0;
        eprintln!("white noise: {m:.5} W vs {expected:.5} W, standard error {se:.5} W");
        assert!((m - expected).abs() < 4.0 * se + 5e-4 * expected, "{m} vs {expected} (se {se})");
        assert!(se < 0.02 * expected, "record too short for a meaningful check: se = {se}");
    }

    fn mean(v: &[f64]) -> f64 {
        v.iter().sum::<f64>() / v.len() as f64
    }

    #[test]
    fn bad_inputs_are_reported() {
        assert_eq!(AbsorbedPowerFilter::new(Axis::Vertical, 0.0).unwrap_err(), RideError::SampleRate { value: 0.0 });
        // The vertical filter is prewarped at 4.665 Hz, above the 4 Hz Nyquist frequency of 8 Hz sampling.
        assert_eq!(
            AbsorbedPowerFilter::new(Axis::Vertical, 8.0).unwrap_err(),
            RideError::AboveNyquist { frequency_hz: 4.665, nyquist_hz: 4.0 }
        );
        let f = AbsorbedPowerFilter::new(Axis::Vertical, 100.0).unwrap();
        assert_eq!(f.average_power(&[0.0; 10], 1.0).unwrap_err(), RideError::TooShort { samples: 10, discarded: 100 });
        assert_eq!(f.average_power(&[0.0; 10], -1.0).unwrap_err(), RideError::DiscardTime { value: -1.0 });
        assert_eq!(
            UniformPsd::new(0.1, 0.0, &[1.0]).unwrap_err(),
            RideError::SpectrumGrid { start_hz: 0.1, step_hz: 0.0 }
        );
        assert_eq!(
            UniformPsd::new(0.1, 0.1, &[1.0, -2.0]).unwrap_err(),
            RideError::SpectrumValue { index: 1, value: -2.0 }
        );
        let values = [1.0; 10];
        let psd = UniformPsd::new(0.1, 0.1, &values).unwrap();
        assert_eq!(
            average_power(Axis::Vertical, &psd, 5.0, 6.0).unwrap_err(),
            RideError::EmptyBand { low_hz: 5.0, high_hz: 6.0 }
        );
        assert_eq!(
            average_power(Axis::Vertical, &psd, 2.0, 1.0).unwrap_err(),
            RideError::Band { low_hz: 2.0, high_hz: 1.0 }
        );
    }
}
