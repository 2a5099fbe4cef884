//! Ride quality at the driver's seat (thesis Chapter 5): absorbed power, ISO 2631-1 weighting and
//! other criteria.
//!
//! - [`absorbed_power`]: the Lee–Pradko absorbed-power method the thesis uses to rate ride
//!   (§5.2–5.3, eqs 5.6–5.10 with the corrected numerator of eq 5.10), from a one-sided
//!   acceleration PSD or from an acceleration time history.
//! - [`iso2631`]: the frequency weightings W_k (vertical) and W_d (horizontal) of
//!   ISO 2631-1:1997 Annex A, weighted r.m.s. from a PSD or a time history, vibration dose
//!   value, crest factor and the vector sum of several axes.
//! - [`iso2631_5`]: repeated shocks rated for health by ISO 2631-5:2018 (spinal response,
//!   acceleration dose, daily compressive stress, Annex C risk).
//! - [`criteria`]: the older criteria the thesis reviews in §5.2: Dieckmann's K (eq 5.1),
//!   Janeway's limit (eq 5.2) and the German k-factor (eqs 5.3–5.5, Table 5.1).
//! - [`filter`]: the small analogue/digital filter kit both time-domain methods share
//!   (second-order sections, bilinear transform with prewarping, polynomial roots).
//! - [`quality`]: absorbed power and weighted rms at the driver's seat over random terrain;
//!   [`limit`]: the ride-limited speed; [`record`]: the seat evaluation of a time history;
//!   [`request`]: the ride-quality and response-spectra requests of the workflows.
//!
//! Units: SI throughout (m, s, m/s², W); frequencies f in Hz, angular frequencies ω = 2πf in
//! rad/s. A one-sided PSD S(f) has units (m/s²)²/Hz and ∫₀^∞ S df is the mean square.
//!
//! ```
//! use trackride::ride::{UniformPsd, absorbed_power::{self, Axis}, iso2631::{self, Weighting}};
//! // A flat vertical acceleration PSD of 0.01 (m/s²)²/Hz on the thesis's 0.1 Hz grid.
//! let values = vec![0.01; 200];
//! let psd = UniformPsd::new(0.1, 0.1, &values).unwrap();
//! let p = absorbed_power::average_power(Axis::Vertical, &psd, 0.1, 10.0).unwrap();
//! assert_eq!(p.contributions_w.len(), 100); // 0.1 … 10 Hz inclusive
//! assert!(p.total_w > 0.0 && p.total_w < 0.01 * 63.55 / 4.0); // below the white-noise sum rule
//! let aw = iso2631::weighted_rms_from_psd(Weighting::Wk, &psd, 0.5, 20.0).unwrap();
//! assert!((iso2631::Weighting::Wk.magnitude(5.0) - 1.039).abs() < 5e-4); // ISO 2631-1 Table 3
//! assert!(aw > 0.0);
//! ```

pub mod absorbed_power;
pub mod criteria;
pub mod filter;
pub mod iso2631;
pub mod iso2631_5;
pub mod limit;
pub mod quality;
pub mod record;
pub mod request;

use std::ops::RangeInclusive;
use thiserror::Error;

/// Why a ride-quality quantity could not be computed.
#[derive(Debug, Clone, Copy, PartialEq, Error)]
pub enum RideError {
    /// A spectrum grid needs a finite start ≥ 0 and a positive finite step.
    #[error("spectrum grid needs start >= 0 and step > 0 (finite), got start {} Hz, step {} Hz", crate::numbers::compact(*.start_hz), crate::numbers::compact(*.step_hz))]
    SpectrumGrid {
        /// First frequency of the grid, Hz.
        start_hz: f64,
        /// Grid step, Hz.
        step_hz: f64,
    },
    /// A PSD value is negative or not finite.
    #[error("PSD value {} at bin {index} is negative or not finite", crate::numbers::compact(*.value))]
    SpectrumValue {
        /// Bin index.
        index: usize,
        /// The value.
        value: f64,
    },
    /// The frequency band is empty, reversed or not finite.
    #[error("frequency band [{}, {}] Hz is empty or invalid", crate::numbers::compact(*.low_hz), crate::numbers::compact(*.high_hz))]
    Band {
        /// Lower edge, Hz.
        low_hz: f64,
        /// Upper edge, Hz.
        high_hz: f64,
    },
    /// No grid frequency lies inside the band.
    #[error("no spectrum bin lies in [{}, {}] Hz", crate::numbers::compact(*.low_hz), crate::numbers::compact(*.high_hz))]
    EmptyBand {
        /// Lower edge, Hz.
        low_hz: f64,
        /// Upper edge, Hz.
        high_hz: f64,
    },
    /// The sample rate is not positive and finite.
    #[error("sample rate must be positive and finite, got {} Hz", crate::numbers::compact(*.value))]
    SampleRate {
        /// The value given, Hz.
        value: f64,
    },
    /// A frequency that the bilinear transform must preserve lies at or above the Nyquist
    /// frequency.
    #[error("frequency {} Hz is at or above the Nyquist frequency {} Hz", crate::numbers::compact(*.frequency_hz), crate::numbers::compact(*.nyquist_hz))]
    AboveNyquist {
        /// The frequency, Hz.
        frequency_hz: f64,
        /// Half the sample rate, Hz.
        nyquist_hz: f64,
    },
    /// Too few samples remain after the discarded start-up transient.
    #[error("{samples} samples with {discarded} discarded as start-up transient leave nothing to average")]
    TooShort {
        /// Samples in the record.
        samples: usize,
        /// Samples discarded at the start.
        discarded: usize,
    },
    /// The discarded start-up time is negative or not finite.
    #[error("discarded start-up time must be >= 0 and finite, got {} s", crate::numbers::compact(*.value))]
    DiscardTime {
        /// The value given, s.
        value: f64,
    },
    /// A sample rate the ISO 2631-5 spinal response does not take.
    #[error("ISO 2631-5 needs a sample rate of at least 160 Hz (its 80 Hz band) and at most 10 kHz, got {} Hz", crate::numbers::compact(*.value))]
    SpineSampleRate {
        /// The value given, Hz.
        value: f64,
    },
    /// An empty record, or a sample that is not finite, for ISO 2631-5.
    #[error("ISO 2631-5: the record is empty or its sample {index} is not finite")]
    SpineRecord {
        /// The first such sample (0 for an empty record).
        index: usize,
    },
    /// An ISO 2631-5 result beyond the floating-point range: the dose goes as the sixth power of
    /// the response peaks (beyond about 1e51 m/s² it overflows) and the daily dose as the
    /// sixth root of the repeats.
    #[error(
        "ISO 2631-5: the {what} is not a finite number (largest response peak {} m/s², {} repetitions of the record a day): an acceleration or an exposure beyond the floating-point range",
        crate::numbers::compact(*.peak_m_s2), crate::numbers::compact(*.repeats)
    )]
    SpineOverflow {
        /// Which result: `acceleration dose`, `daily dose`, `daily compressive stress` or `risk factor`.
        what: &'static str,
        /// The record's largest spinal response peak, m/s².
        peak_m_s2: f64,
        /// Repetitions of the record a day.
        repeats: f64,
    },
    /// A shock-exposure scenario's field that is not positive and finite (ISO 2631-5).
    #[error("shock exposure: {field} must be positive and finite, got {}", crate::numbers::compact(*.value))]
    Exposure {
        /// The field.
        field: &'static str,
        /// The value given.
        value: f64,
    },
    /// The exposure runs past the age at which ISO 2631-5's ultimate strength of the spine
    /// falls to its static stress.
    #[error("shock exposure: the spine's ultimate strength falls to its static stress by age {} (ISO 2631-5 Formula C.4): start younger or shorten the years", crate::numbers::compact(*.age_years))]
    SpineStrength {
        /// The last age of the exposure, years.
        age_years: f64,
    },
    /// An analogue filter has more zeros than poles and cannot be realized.
    #[error("improper analogue filter: {zeros} zeros, {poles} poles")]
    Improper {
        /// Number of zeros.
        zeros: usize,
        /// Number of poles.
        poles: usize,
    },
    /// The roots of a filter's polynomial could not be computed (a coefficient out of the
    /// floating-point range, or the eigenvalue iteration of its companion matrix did not converge).
    #[error("the roots of a filter polynomial of degree {degree} could not be computed")]
    Roots {
        /// Degree of the polynomial (trailing zero coefficients included).
        degree: usize,
    },
}

/// A one-sided power spectral density sampled on a uniform frequency grid,
/// f_j = `start_hz` + j·`step_hz`, j = 0 … n−1; values in unit²/Hz (for an acceleration,
/// (m/s²)²/Hz). Each value stands for the band of width Δf = `step_hz` around f_j (thesis eqs
/// 5.8–5.9: the rms in the band is √(S(f_j)·Δf)).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct UniformPsd<'a> {
    start_hz: f64,
    step_hz: f64,
    values: &'a [f64],
}

impl<'a> UniformPsd<'a> {
    /// Checks the grid (start ≥ 0, step > 0, finite) and the values (finite, ≥ 0).
    pub fn new(start_hz: f64, step_hz: f64, values: &'a [f64]) -> Result<Self, RideError> {
        if !(start_hz.is_finite() && start_hz >= 0.0 && step_hz.is_finite() && step_hz > 0.0) {
            return Err(RideError::SpectrumGrid { start_hz, step_hz });
        }
        if let Some((index, &value)) = values.iter().enumerate().find(|(_, v)| !(v.is_finite() && **v >= 0.0)) {
            return Err(RideError::SpectrumValue { index, value });
        }
        Ok(UniformPsd { start_hz, step_hz, values })
    }

    /// First grid frequency, Hz.
    pub fn start_hz(&self) -> f64 {
        self.start_hz
    }

    /// Grid step Δf, Hz.
    pub fn step_hz(&self) -> f64 {
        self.step_hz
    }

    /// PSD values, unit²/Hz.
    pub fn values(&self) -> &'a [f64] {
        self.values
    }

    /// Frequency of bin `j`, Hz.
    pub fn frequency_hz(&self, j: usize) -> f64 {
        self.start_hz + j as f64 * self.step_hz
    }

    /// Indices of the bins with `low_hz` ≤ f_j ≤ `high_hz`, both edges inclusive (a bin whose
    /// frequency lies within 10⁻⁶·Δf of an edge counts as inside, so that a 0.1 Hz grid built by
    /// accumulation still includes 10 Hz in [0.1, 10]).
    pub fn bins_in(&self, low_hz: f64, high_hz: f64) -> Result<RangeInclusive<usize>, RideError> {
        if !(low_hz.is_finite() && high_hz.is_finite() && low_hz <= high_hz) {
            return Err(RideError::Band { low_hz, high_hz });
        }
        let empty = RideError::EmptyBand { low_hz, high_hz };
        if self.values.is_empty() {
            return Err(empty);
        }
        let eps = 1e-6;
        let first = ((low_hz - self.start_hz) / self.step_hz - eps).ceil().max(0.0);
        let last = ((high_hz - self.start_hz) / self.step_hz + eps).floor().min((self.values.len() - 1) as f64);
        if last < 0.0 || first > last {
            return Err(empty);
        }
        Ok(first as usize..=last as usize)
    }
}

/// Acceleration PSD from a displacement PSD at the same frequency: S_a(f) = ω⁴ S_d(f) with
/// ω = 2πf (thesis eqs 5.8–5.9, the ω_j⁴ Δ_d(ω_j) integrand). `displacement_psd` in m²/Hz,
/// result in (m/s²)²/Hz.
pub fn acceleration_psd_from_displacement(displacement_psd: f64, frequency_hz: f64) -> f64 {
    let w = std::f64::consts::TAU * frequency_hz;
    w.powi(4) * displacement_psd
}
