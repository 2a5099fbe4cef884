//! Signal processing for spectra estimated from sampled histories (time or distance): the FFT
//! (rustfft's scalar planner) and Welch estimates of one-sided auto- and cross-spectral densities.
//!
//! Samples may be taken in time (sample rate in samples/s, frequencies in Hz, PSD in unit²/Hz) or
//! along a path (samples/m, cycles/m, unit²/(cycle/m)); the formulas are the same.
//!
//! # Welch estimate
//! The record is cut into segments of N samples (N a power of two) overlapping by N/2; each
//! segment has its mean removed, is multiplied by the periodic Hann window
//! w_n = ½(1 − cos(2πn/N)), and transformed, X_k = Σ_n w_n x_n e^(−j2πkn/N). The one-sided
//! density at f_k = k f_s/N, k = 0 … N/2, is the average over segments of
//!
//! P_k = c_k |X_k|² / (f_s Σ_n w_n²),  c_0 = c_(N/2) = 1, c_k = 2 otherwise,
//!
//! so that Σ_k P_k Δf (Δf = f_s/N) equals the mean of Σ_n (w_n x_n)²/Σ_n w_n², i.e. the variance
//! of a stationary record (Parseval). The cross-spectral density uses conj(X_k) Y_k in place of
//! |X_k|²: for y(t) = x(t − τ) it is P_xx(f) e^(−j2πfτ), the form of thesis eq 3.7.
//!
//! All results are deterministic (no threads, fixed operation order, and rustfft's scalar planner:
//! no SIMD whose availability would change the rounding from one machine to another).

use crate::numeric::linalg::C64;
use rustfft::{Fft, FftDirection, FftPlannerScalar};
use std::sync::Arc;
use thiserror::Error;

/// Why a transform or spectral estimate could not be computed.
#[derive(Debug, Clone, Copy, PartialEq, Error)]
pub enum SignalError {
    /// The FFT length is not a power of two.
    #[error("FFT length {len} is not a power of two")]
    NotPowerOfTwo {
        /// The length given.
        len: usize,
    },
    /// The Welch segment length is not a power of two of at least 4.
    #[error("Welch segment length must be a power of two of at least 4, got {len}")]
    SegmentLength {
        /// The length given.
        len: usize,
    },
    /// The record is shorter than one segment.
    #[error("a Welch estimate with segments of {segment} samples needs at least {segment} samples, got {samples}")]
    TooShort {
        /// Samples in the record.
        samples: usize,
        /// Segment length.
        segment: usize,
    },
    /// The sample rate is not positive and finite.
    #[error("sample rate must be positive and finite, got {}", crate::numbers::compact(*.value))]
    SampleRate {
        /// The value given.
        value: f64,
    },
    /// Two records of a cross-spectrum differ in length.
    #[error("records differ in length: {x} and {y} samples")]
    LengthMismatch {
        /// Samples in x.
        x: usize,
        /// Samples in y.
        y: usize,
    },
}

/// In-place forward FFT, X_k = Σ_n x_n e^(−j2πkn/N) (unscaled); N must be a power of two.
pub fn fft(data: &mut [C64]) -> Result<(), SignalError> {
    plan(data.len(), FftDirection::Forward)?.process(data);
    Ok(())
}

/// In-place inverse FFT, x_n = (1/N) Σ_k X_k e^(+j2πkn/N), so that `ifft(fft(x)) = x`.
pub fn ifft(data: &mut [C64]) -> Result<(), SignalError> {
    plan(data.len(), FftDirection::Inverse)?.process(data);
    let scale = 1.0 / data.len() as f64;
    for z in data.iter_mut() {
        *z *= scale;
    }
    Ok(())
}

/// FFT of a real record (length a power of two): the bins k = 0 … N/2 (the others are their
/// conjugates).
pub fn rfft(x: &[f64]) -> Result<Vec<C64>, SignalError> {
    let mut data: Vec<C64> = x.iter().map(|&v| C64::new(v, 0.0)).collect();
    fft(&mut data)?;
    data.truncate(x.len() / 2 + 1);
    Ok(data)
}

/// The transform of length `n` (a power of two) in `direction`, planned by rustfft's scalar
/// planner: no SIMD, so the rounding, and the result, are the same on every machine. Plans up
/// to [`CACHED_PLAN_LEN`] are kept for the process's life (planning computes the twiddle
/// factors, one sine and cosine per sample: as long as the transform itself), larger ones are
/// planned afresh (their twiddles would hold 16 bytes a sample). A kept plan is the plan a fresh
/// planner makes, so the results are the same either way.
fn plan(n: usize, direction: FftDirection) -> Result<Arc<dyn Fft<f64>>, SignalError> {
    type Plans = std::collections::HashMap<(usize, bool), Arc<dyn Fft<f64>>>;
    static PLANS: std::sync::LazyLock<std::sync::Mutex<Plans>> = std::sync::LazyLock::new(Default::default);
    if !n.is_power_of_two() {
        return Err(SignalError::NotPowerOfTwo { len: n });
    }
    let fresh = || FftPlannerScalar::new().plan_fft(n, direction);
    if n > CACHED_PLAN_LEN {
        return Ok(fresh());
    }
    let key = (n, direction == FftDirection::Forward);
    // A poisoned lock only means another thread panicked while holding it: the map is still whole.
    let mut plans = PLANS.lock().unwrap_or_else(std::sync::PoisonError::into_inner);
    Ok(plans.entry(key).or_insert_with(fresh).clone())
}

/// Longest transform whose plan [`plan`] keeps (2^18 samples: up to 4 MB of twiddle factors; all
/// the kept lengths and both directions together hold at most about 16 MB).
const CACHED_PLAN_LEN: usize = 1 << 18;

/// The periodic Hann window of length n: w_k = ½(1 − cos(2πk/n)).
pub fn hann(n: usize) -> Vec<f64> {
    (0..n).map(|k| 0.5 * (1.0 - (2.0 * std::f64::consts::PI * k as f64 / n as f64).cos())).collect()
}

/// A one-sided power spectral density estimate.
#[derive(Debug, Clone, PartialEq)]
pub struct Psd {
    /// Bin frequencies k·Δf, k = 0 … N/2 (Hz, or cycles/m for samples along a path).
    pub frequencies: Vec<f64>,
    /// One-sided density at each bin, unit² per frequency unit.
    pub density: Vec<f64>,
    /// Bin spacing Δf = f_s/N.
    pub resolution: f64,
    /// Number of averaged segments.
    pub segments: usize,
}

impl Psd {
    /// ∫ PSD df over all bins, Σ_k P_k Δf (unit²): the record's variance.
    pub fn variance(&self) -> f64 {
        self.density.iter().sum::<f64>() * self.resolution
    }

    /// Σ P_k Δf over the bins with lo ≤ f_k ≤ hi (unit²).
    pub fn band_power(&self, lo: f64, hi: f64) -> f64 {
        self.frequencies.iter().zip(&self.density).filter(|(f, _)| **f >= lo && **f <= hi).map(|(_, p)| p).sum::<f64>()
            * self.resolution
    }
}

/// A one-sided cross-spectral density estimate S_xy (conj(X)·Y convention).
#[derive(Debug, Clone, PartialEq)]
pub struct Csd {
    /// Bin frequencies k·Δf, k = 0 … N/2.
    pub frequencies: Vec<f64>,
    /// One-sided cross density at each bin, unit_x·unit_y per frequency unit.
    pub density: Vec<C64>,
    /// Bin spacing Δf = f_s/N.
    pub resolution: f64,
    /// Number of averaged segments.
    pub segments: usize,
}

/// Welch one-sided PSD of `x` sampled at `sample_rate` (samples per s or per m), with Hann
/// segments of `segment_len` samples (a power of two ≥ 4) overlapping by half (module docs).
pub fn welch_psd(x: &[f64], sample_rate: f64, segment_len: usize) -> Result<Psd, SignalError> {
    let (frequencies, density, resolution, segments) = welch(x, None, sample_rate, segment_len)?;
    Ok(Psd { frequencies, density: density.iter().map(|z| z.re).collect(), resolution, segments })
}

/// Welch one-sided cross-spectral density S_xy of two equally long records (as
/// [`welch_psd`]; S_xx equals the PSD).
pub fn welch_csd(x: &[f64], y: &[f64], sample_rate: f64, segment_len: usize) -> Result<Csd, SignalError> {
    if x.len() != y.len() {
        return Err(SignalError::LengthMismatch { x: x.len(), y: y.len() });
    }
    let (frequencies, density, resolution, segments) = welch(x, Some(y), sample_rate, segment_len)?;
    Ok(Csd { frequencies, density, resolution, segments })
}

type WelchParts = (Vec<f64>, Vec<C64>, f64, usize);

fn welch(x: &[f64], y: Option<&[f64]>, sample_rate: f64, n: usize) -> Result<WelchParts, SignalError> {
    if !(sample_rate.is_finite() && sample_rate > 0.0) {
        return Err(SignalError::SampleRate { value: sample_rate });
    }
    if n < 4 || !n.is_power_of_two() {
        return Err(SignalError::SegmentLength { len: n });
    }
    if x.len() < n {
        return Err(SignalError::TooShort { samples: x.len(), segment: n });
    }
    let window = hann(n);
    let u: f64 = window.iter().map(|w| w * w).sum();
    let step = n / 2;
    let segments = (x.len() - n) / step + 1;
    let bins = n / 2 + 1;
    let mut acc = vec![C64::new(0.0, 0.0); bins];
    let transform = plan(n, FftDirection::Forward)?;
    let mut scratch = vec![C64::new(0.0, 0.0); transform.get_inplace_scratch_len()];
    let mut windowed = |rec: &[f64]| -> Vec<C64> {
        let mean = rec.iter().sum::<f64>() / n as f64;
        let mut data: Vec<C64> = rec.iter().zip(&window).map(|(v, w)| C64::new((v - mean) * w, 0.0)).collect();
        transform.process_with_scratch(&mut data, &mut scratch);
        data
    };
    for s in 0..segments {
        let range = s * step..s * step + n;
        let xs = windowed(&x[range.clone()]);
        let ys = match y {
            Some(y) => windowed(&y[range]),
            None => xs.clone(),
        };
        for k in 0..bins {
            acc[k] += xs[k].conj() * ys[k];
        }
    }
    let scale = 1.0 / (sample_rate * u * segments as f64);
    let density = acc
        .iter()
        .enumerate()
        .map(|(k, z)| if k == 0 || k == n / 2 { *z * scale } else { *z * (2.0 * scale) })
        .collect();
    let resolution = sample_rate / n as f64;
    let frequencies = (0..bins).map(|k| k as f64 * resolution).collect();
    Ok((frequencies, density, resolution, segments))
}
