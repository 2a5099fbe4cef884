//! FFT against a direct DFT, and Welch PSD/CSD scaling: Parseval for sines, the level of white
//! noise of known variance, and the phase of a delayed copy (the form of thesis eq 3.7).
#![cfg(test)]

use std::f64::consts::PI;
use trackride::numeric::linalg::C64;
use trackride::numeric::rng::SplitMix64;
use trackride::signal::{SignalError, fft, hann, ifft, rfft, welch_csd, welch_psd};

fn dft(x: &[C64]) -> Vec<C64> {
    let n = x.len();
    (0..n)
        .map(|k| {
            x.iter().enumerate().fold(C64::new(0.0, 0.0), |acc, (j, v)| {
                let a = -2.0 * PI * ((k * j) % n) as f64 / n as f64;
                acc + v * C64::new(a.cos(), a.sin())
            })
        })
        .collect()
}

fn random_complex(n: usize, seed: u64) -> Vec<C64> {
    let mut rng = SplitMix64::new(seed);
    (0..n).map(|_| C64::new(rng.next_gaussian(), rng.next_gaussian())).collect()
}

fn white_noise(n: usize, sigma: f64, seed: u64) -> Vec<f64> {
    let mut rng = SplitMix64::new(seed);
    (0..n).map(|_| sigma * rng.next_gaussian()).collect()
}

#[test]
fn fft_matches_direct_dft() {
    for p in 0..=10 {
        let n = 1usize << p;
        let x = random_complex(n, 17 + p as u64);
        let mut y = x.clone();
        fft(&mut y).unwrap();
        let reference = dft(&x);
        let scale = reference.iter().map(|z| z.norm()).fold(1.0, f64::max);
        let err = y.iter().zip(&reference).map(|(a, b)| (a - b).norm()).fold(0.0, f64::max);
        assert!(err < 1e-13 * scale * (n as f64).log2().max(1.0), "n = {n}: error {err:e}");
        ifft(&mut y).unwrap();
        let back = y.iter().zip(&x).map(|(a, b)| (a - b).norm()).fold(0.0, f64::max);
        assert!(back < 1e-13 * (n as f64).log2().max(1.0), "n = {n}: round trip {back:e}");
    }
}

#[test]
fn fft_of_known_signals() {
    // A unit impulse transforms to all ones; a cosine on bin 3 to N/2 at bins 3 and N − 3.
    let n = 64;
    let mut impulse = vec![C64::new(0.0, 0.0); n];
    impulse[0] = C64::new(1.0, 0.0);
    fft(&mut impulse).unwrap();
    assert!(impulse.iter().all(|z| (z - C64::new(1.0, 0.0)).norm() < 1e-15));
    let x: Vec<f64> = (0..n).map(|j| (2.0 * PI * 3.0 * j as f64 / n as f64).cos()).collect();
    let bins = rfft(&x).unwrap();
    assert_eq!(bins.len(), n / 2 + 1);
    for (k, z) in bins.iter().enumerate() {
        let want = if k == 3 { n as f64 / 2.0 } else { 0.0 };
        assert!((z - C64::new(want, 0.0)).norm() < 1e-12, "bin {k}: {z}");
    }
    // rfft equals the first half of the complex FFT.
    let r: Vec<f64> = white_noise(128, 1.0, 5);
    let mut full: Vec<C64> = r.iter().map(|&v| C64::new(v, 0.0)).collect();
    fft(&mut full).unwrap();
    for (a, b) in rfft(&r).unwrap().iter().zip(&full) {
        assert!((a - b).norm() < 1e-12);
    }
}

#[test]
fn fft_rejects_other_lengths() {
    for n in [0, 3, 6, 100] {
        let mut v = vec![C64::new(1.0, 0.0); n];
        assert_eq!(fft(&mut v), Err(SignalError::NotPowerOfTwo { len: n }));
    }
    assert_eq!(rfft(&[1.0, 2.0, 3.0]), Err(SignalError::NotPowerOfTwo { len: 3 }));
}

#[test]
fn welch_sine_satisfies_parseval() {
    let fs = 100.0; // Hz
    let seg = 256;
    let amp = 0.03;
    // On a bin (f0 = 20 Δf): ∫ PSD df = A²/2 to rounding, the segment means are zero.
    let f0 = 20.0 * fs / seg as f64;
    let x: Vec<f64> = (0..8192).map(|i| amp * (2.0 * PI * f0 * i as f64 / fs + 0.4).sin()).collect();
    let psd = welch_psd(&x, fs, seg).unwrap();
    assert_eq!(psd.segments, (8192 - seg) / (seg / 2) + 1);
    assert!((psd.resolution - fs / seg as f64).abs() < 1e-15);
    let var = amp * amp / 2.0;
    assert!(((psd.variance() - var) / var).abs() < 1e-12, "on-bin: {:e} vs {var:e}", psd.variance());
    // The Hann main lobe holds it: bins 19–21 carry all of it.
    assert!(((psd.band_power(19.0 * psd.resolution, 21.0 * psd.resolution) - var) / var).abs() < 1e-12);
    // Off a bin (f0 = 13.37 Hz): within 1 %, peak at the nearest bin.
    let f0 = 13.37;
    let x: Vec<f64> = (0..8192).map(|i| amp * (2.0 * PI * f0 * i as f64 / fs).sin()).collect();
    let psd = welch_psd(&x, fs, seg).unwrap();
    let err = (psd.variance() - var) / var;
    assert!(err.abs() < 0.01, "off-bin Parseval error {err:e}");
    let peak = psd.density.iter().enumerate().max_by(|a, b| a.1.total_cmp(b.1)).unwrap().0;
    assert!((psd.frequencies[peak] - f0).abs() <= psd.resolution / 2.0);
    println!("Welch sine: on-bin ∫PSD/variance − 1 < 1e-12, off-bin {err:.2e}");
}

#[test]
fn welch_white_noise_level() {
    let fs = 50.0;
    let sigma = 2.0;
    let seg = 256;
    let x = white_noise(1 << 17, sigma, 42);
    let psd = welch_psd(&x, fs, seg).unwrap();
    let level = 2.0 * sigma * sigma / fs; // one-sided: σ² spread over [0, fs/2]
    let inner = &psd.density[1..psd.density.len() - 1];
    let mean = inner.iter().sum::<f64>() / inner.len() as f64;
    assert!(((mean - level) / level).abs() < 0.01, "mean level {mean} vs {level}");
    let var_err = (psd.variance() - sigma * sigma) / (sigma * sigma);
    assert!(var_err.abs() < 0.01, "∫PSD df = {} vs σ² = {}", psd.variance(), sigma * sigma);
    // Each bin: ~1/√K scatter (K ≈ 1023 segments, Hann 50 % overlap), 4σ bound.
    let worst = inner.iter().map(|p| ((p - level) / level).abs()).fold(0.0, f64::max);
    assert!(worst < 0.2, "worst bin deviates {worst}");
    // Half the power lies below fs/4.
    let low = psd.band_power(0.0, fs / 4.0) / psd.variance();
    assert!((low - 0.5).abs() < 0.02, "{low}");
    println!("Welch white noise σ² = 4: level {mean:.5} vs {level:.5}, ∫PSD = {:.4}", psd.variance());
}

#[test]
fn welch_csd_of_delayed_copy() {
    let fs = 20.0;
    let seg = 512;
    let delay = 3; // samples: τ = 0.15 s
    let tau = delay as f64 / fs;
    let long = white_noise((1 << 16) + delay, 1.0, 7);
    let x = &long[delay..];
    let y = &long[..long.len() - delay]; // y(t) = x(t − τ)
    let csd = welch_csd(x, y, fs, seg).unwrap();
    let pxx = welch_psd(x, fs, seg).unwrap();
    let mut worst_phase: f64 = 0.0;
    let mut worst_mag: f64 = 0.0;
    for k in 1..seg / 4 {
        let f = csd.frequencies[k];
        let want = -2.0 * PI * f * tau;
        let got = csd.density[k].arg();
        let d = (got - want + PI).rem_euclid(2.0 * PI) - PI;
        worst_phase = worst_phase.max(d.abs());
        worst_mag = worst_mag.max((csd.density[k].norm() / pxx.density[k] - 1.0).abs());
    }
    assert!(worst_phase < 0.1, "phase error {worst_phase} rad");
    assert!(worst_mag < 0.1, "|Sxy|/Sxx − 1 up to {worst_mag}");
    // S_xx from the CSD is the PSD, real.
    let sxx = welch_csd(x, x, fs, seg).unwrap();
    for (a, b) in sxx.density.iter().zip(&pxx.density) {
        assert!((a.re - b).abs() <= 1e-15 * b.abs().max(1e-300) && a.im.abs() < 1e-18);
    }
    println!("Welch CSD, delay {tau} s: worst phase error {worst_phase:.3} rad, |Sxy|/Sxx − 1 ≤ {worst_mag:.3}");
}

#[test]
fn welch_is_deterministic_and_checks_input() {
    let x = white_noise(4096, 1.0, 3);
    assert_eq!(welch_psd(&x, 10.0, 256).unwrap(), welch_psd(&x, 10.0, 256).unwrap());
    assert_eq!(welch_psd(&x, 10.0, 300), Err(SignalError::SegmentLength { len: 300 }));
    assert_eq!(welch_psd(&x, 10.0, 2), Err(SignalError::SegmentLength { len: 2 }));
    assert_eq!(welch_psd(&x[..100], 10.0, 128), Err(SignalError::TooShort { samples: 100, segment: 128 }));
    assert!(matches!(welch_psd(&x, 0.0, 256), Err(SignalError::SampleRate { .. })));
    assert!(matches!(welch_psd(&x, f64::NAN, 256), Err(SignalError::SampleRate { .. })));
    assert_eq!(welch_csd(&x, &x[1..], 10.0, 256), Err(SignalError::LengthMismatch { x: 4096, y: 4095 }));
    // Periodic Hann: zero at 0, one at N/2, Σw² = 3N/8.
    let w = hann(64);
    assert_eq!(w[0], 0.0);
    assert!((w[32] - 1.0).abs() < 1e-15);
    assert!((w.iter().map(|v| v * v).sum::<f64>() - 24.0).abs() < 1e-12);
}
