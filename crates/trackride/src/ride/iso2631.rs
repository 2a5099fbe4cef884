//! ISO 2631-1:1997 whole-body vibration: the frequency weightings W_k (vertical, z) and W_d
//! (horizontal, x and y) of Annex A, and the evaluation quantities of clause 6.
//!
//! # Weightings (Annex A)
//! Each weighting is the product of (s = j2πf, ω_i = 2πf_i, rad/s):
//! - band-limiting high-pass H_h = 1/(1 + √2 ω₁/s + (ω₁/s)²), f₁ = 0.4 Hz (Q₁ = 1/√2);
//! - band-limiting low-pass H_l = 1/(1 + √2 s/ω₂ + (s/ω₂)²), f₂ = 100 Hz (Q₂ = 1/√2);
//! - acceleration–velocity transition H_t = (1 + s/ω₃)/(1 + s/(Q₄ω₄) + (s/ω₄)²);
//! - upward step H_s = (1 + s/(Q₅ω₅) + (s/ω₅)²)/(1 + s/(Q₆ω₆) + (s/ω₆)²)·(ω₅/ω₆)² (W_k only).
//!
//! W_k: f₃ = f₄ = 12.5 Hz, Q₄ = 0.63, f₅ = 2.37 Hz, Q₅ = 0.91, f₆ = 3.35 Hz, Q₆ = 0.91.
//! W_d: f₃ = f₄ = 2.0 Hz, Q₄ = 0.63, no upward step. (The same parameters appear in ISO 8041.)
//!
//! The standard's Table 3 tabulates |W| (×1000) at the nominal one-third-octave frequencies;
//! `tests/data/iso2631_weighting_factors.csv` holds those values and the tests compare.
//!
//! # Evaluation (clause 6)
//! - weighted r.m.s. a_w = [∫ |W(f)|² S_a(f) df]^½ from a one-sided PSD
//!   ([`weighted_rms_from_psd`], the same bin sum as the absorbed power), or the r.m.s. of the
//!   weighted time history ([`WeightingFilter`], [`rms`]);
//! - crest factor = max|a_w(t)| / a_w ([`crest_factor`]); the basic (r.m.s.) method is deemed
//!   adequate for crest factors up to 9;
//! - fourth-power vibration dose value VDV = [∫₀^T a_w⁴(t) dt]^¼ in m/s^1.75
//!   ([`vibration_dose_value`]);
//! - vector sum of the axes a_v = (k_x² a_wx² + k_y² a_wy² + k_z² a_wz²)^½ ([`vector_sum`]) with
//!   k = 1, 1, 1 for comfort on a seat ([`SEATED_COMFORT_FACTORS`]) and 1.4, 1.4, 1 for health
//!   ([`SEATED_HEALTH_FACTORS`]).
//!
//! # Digital weighting
//! [`WeightingFilter`] is the bilinear transform of the four analogue sections, each prewarped at
//! its own corner frequency ([`super::filter`]). At 1 kHz sampling its gain is within 0.03 % of
//! |W| up to 10 Hz, 0.3 % at 31.5 Hz and 1.4 % at 80 Hz; use ≥ 2 kHz for 0.4 % at 80 Hz.

use super::absorbed_power::mean_after;
use super::filter::{AnalogFilter, AnalogSection, DigitalFilter, Prewarp};
use super::{RideError, UniformPsd};
use crate::numeric::linalg::C64;
use std::f64::consts::{SQRT_2, TAU};

/// The ISO 2631-1 principal weightings implemented here.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Weighting {
    /// W_k: vertical (z) vibration, seat surface, standing, recumbent (except head).
    Wk,
    /// W_d: horizontal (x, y) vibration, seat surface, standing, recumbent.
    Wd,
}

/// Upward-step parameters (ISO 2631-1 Annex A): f₅, Q₅, f₆, Q₆ (Hz, dimensionless).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct UpwardStep {
    /// f₅, Hz.
    pub f5_hz: f64,
    /// Q₅.
    pub q5: f64,
    /// f₆, Hz.
    pub f6_hz: f64,
    /// Q₆.
    pub q6: f64,
}

/// Parameters of a weighting (ISO 2631-1:1997 Annex A; frequencies in Hz).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WeightingParameters {
    /// High-pass corner f₁, Hz.
    pub f1_hz: f64,
    /// Low-pass corner f₂, Hz.
    pub f2_hz: f64,
    /// Quality factor of both band-limiting filters (1/√2).
    pub q_band: f64,
    /// Acceleration–velocity transition zero f₃, Hz.
    pub f3_hz: f64,
    /// Acceleration–velocity transition pole f₄, Hz.
    pub f4_hz: f64,
    /// Q₄.
    pub q4: f64,
    /// Upward step, if any.
    pub upward_step: Option<UpwardStep>,
}

/// Seat-surface factors k_x, k_y, k_z for comfort (ISO 2631-1 clause 8).
pub const SEATED_COMFORT_FACTORS: [f64; 3] = [1.0, 1.0, 1.0];
/// Seat-surface factors k_x, k_y, k_z for health (ISO 2631-1 clause 7).
pub const SEATED_HEALTH_FACTORS: [f64; 3] = [1.4, 1.4, 1.0];

impl Weighting {
    /// The Annex A parameters.
    pub fn parameters(self) -> WeightingParameters {
        let band = |f3_hz, f4_hz, q4, upward_step| WeightingParameters {
            f1_hz: 0.4,
            f2_hz: 100.0,
            q_band: std::f64::consts::FRAC_1_SQRT_2,
            f3_hz,
            f4_hz,
            q4,
            upward_step,
        };
        match self {
            Weighting::Wk => band(12.5, 12.5, 0.63, Some(UpwardStep { f5_hz: 2.37, q5: 0.91, f6_hz: 3.35, q6: 0.91 })),
            Weighting::Wd => band(2.0, 2.0, 0.63, None),
        }
    }

    /// The weighting as a cascade of analogue sections (high-pass, low-pass, transition,
    /// upward step), unit gain; input and output in m/s².
    pub fn analog(self) -> AnalogFilter {
        let p = self.parameters();
        let w1 = TAU * p.f1_hz;
        let w2 = TAU * p.f2_hz;
        let (w3, w4) = (TAU * p.f3_hz, TAU * p.f4_hz);
        let mut sections = vec![
            // s²/(s² + √2ω₁s + ω₁²)
            AnalogSection { num: [0.0, 0.0, 1.0], den: [w1 * w1, SQRT_2 * w1, 1.0] },
            // ω₂²/(s² + √2ω₂s + ω₂²)
            AnalogSection { num: [w2 * w2, 0.0, 0.0], den: [w2 * w2, SQRT_2 * w2, 1.0] },
            // (1 + s/ω₃)/(1 + s/(Q₄ω₄) + s²/ω₄²), times ω₄²/ω₄²
            AnalogSection { num: [w4 * w4, w4 * w4 / w3, 0.0], den: [w4 * w4, w4 / p.q4, 1.0] },
        ];
        if let Some(u) = p.upward_step {
            let (w5, w6) = (TAU * u.f5_hz, TAU * u.f6_hz);
            // (ω₅/ω₆)²·(1 + s/(Q₅ω₅) + s²/ω₅²)/(1 + s/(Q₆ω₆) + s²/ω₆²)
            //   = (ω₅² + ω₅s/Q₅ + s²)/(ω₆² + ω₆s/Q₆ + s²)
            sections.push(AnalogSection { num: [w5 * w5, w5 / u.q5, 1.0], den: [w6 * w6, w6 / u.q6, 1.0] });
        }
        AnalogFilter { gain: 1.0, sections }
    }

    /// Complex weighting H(j2πf) at `frequency_hz` (dimensionless).
    pub fn response(self, frequency_hz: f64) -> C64 {
        self.analog().response(frequency_hz)
    }

    /// |W(f)| at `frequency_hz` (dimensionless; Table 3 lists 1000·|W|).
    pub fn magnitude(self, frequency_hz: f64) -> f64 {
        self.response(frequency_hz).norm()
    }
}

/// Weighted r.m.s. acceleration from a one-sided acceleration PSD ((m/s²)²/Hz), m/s²:
/// a_w = [Σ_j |W(f_j)|² S_a(f_j) Δf]^½ over the bins with `low_hz` ≤ f_j ≤ `high_hz`
/// (inclusive, [`UniformPsd::bins_in`]); the rectangle-rule form of a_w² = ∫ |W|² S_a df.
pub fn weighted_rms_from_psd(
    weighting: Weighting,
    psd: &UniformPsd,
    low_hz: f64,
    high_hz: f64,
) -> Result<f64, RideError> {
    let analog = weighting.analog();
    let bins = psd.bins_in(low_hz, high_hz)?;
    let sum: f64 = bins.map(|j| analog.response(psd.frequency_hz(j)).norm_sqr() * psd.values()[j]).sum();
    Ok((sum * psd.step_hz()).sqrt())
}

/// A digital ISO 2631-1 weighting filter: acceleration (m/s²) in, weighted acceleration out.
#[derive(Debug, Clone, PartialEq)]
pub struct WeightingFilter {
    weighting: Weighting,
    filter: DigitalFilter,
}

impl WeightingFilter {
    /// Designs the filter at `sample_rate_hz` (bilinear transform, each section prewarped at its
    /// corner; the 100 Hz low-pass needs a rate above 200 Hz, and ≥ 1 kHz is advised).
    pub fn new(weighting: Weighting, sample_rate_hz: f64) -> Result<Self, RideError> {
        let filter = DigitalFilter::bilinear(&weighting.analog(), sample_rate_hz, Prewarp::PerSection)?;
        Ok(WeightingFilter { weighting, filter })
    }

    /// The weighting.
    pub fn weighting(&self) -> Weighting {
        self.weighting
    }

    /// The digital filter (for its response or coefficients).
    pub fn digital(&self) -> &DigitalFilter {
        &self.filter
    }

    /// The weighted acceleration a_w(t), m/s², starting from rest.
    pub fn apply(&self, acceleration: &[f64]) -> Vec<f64> {
        self.filter.apply(acceleration)
    }
}

/// Weighted r.m.s. of an acceleration record (m/s² at `sample_rate_hz`), m/s²: the r.m.s. of
/// the weighted history after discarding the first `discard_s` seconds (the high-pass at 0.4 Hz
/// settles with a time constant of 0.56 s; discard ≥ 5 s).
pub fn weighted_rms(
    weighting: Weighting,
    acceleration: &[f64],
    sample_rate_hz: f64,
    discard_s: f64,
) -> Result<f64, RideError> {
    let aw = WeightingFilter::new(weighting, sample_rate_hz)?.apply(acceleration);
    let squares: Vec<f64> = aw.iter().map(|a| a * a).collect();
    Ok(mean_after(&squares, discard_s, sample_rate_hz)?.sqrt())
}

/// R.m.s. value [(1/N) Σ x_n²]^½ of a record (units of x); 0 for an empty record.
pub fn rms(x: &[f64]) -> f64 {
    if x.is_empty() {
        return 0.0;
    }
    (x.iter().map(|v| v * v).sum::<f64>() / x.len() as f64).sqrt()
}

/// Crest factor max|x| / rms(x) (dimensionless); `None` if the r.m.s. is 0.
pub fn crest_factor(x: &[f64]) -> Option<f64> {
    let r = rms(x);
    (r > 0.0).then(|| x.iter().fold(0.0_f64, |m, v| m.max(v.abs())) / r)
}

/// Fourth-power vibration dose value VDV = [Σ a_w,n⁴ Δt]^¼ (rectangle rule for
/// [∫₀^T a_w⁴ dt]^¼), m/s^1.75, of a weighted acceleration record (m/s²) at `sample_rate_hz`.
pub fn vibration_dose_value(weighted_acceleration: &[f64], sample_rate_hz: f64) -> Result<f64, RideError> {
    if !(sample_rate_hz.is_finite() && sample_rate_hz > 0.0) {
        return Err(RideError::SampleRate { value: sample_rate_hz });
    }
    Ok((weighted_acceleration.iter().map(|a| a.powi(4)).sum::<f64>() / sample_rate_hz).powf(0.25))
}

/// Vector sum a_v = (Σ k_i² a_i²)^½ of per-axis weighted r.m.s. values `a` (m/s²) with factors
/// `k` (e.g. [`SEATED_COMFORT_FACTORS`] with a = [a_wx, a_wy, a_wz]), m/s².
pub fn vector_sum(k: [f64; 3], a: [f64; 3]) -> f64 {
    k.iter().zip(&a).map(|(k, a)| (k * a).powi(2)).sum::<f64>().sqrt()
}
