//! Response to random terrain (thesis §3.3.2, §4.7): the input cross-spectral matrix of the road
//! wheels and the response spectra of the linear(ized) models.
//!
//! The vehicle drives at speed V over one terrain profile: wheel k sees the first wheel's
//! profile delayed by τ_k = (a_1 − a_k)/V, so the input cross-spectral matrix (eqs 3.6–3.9) is
//! S_jk(f) = S(f) e^{−jω(τ_j − τ_k)}, with S(f) = Φ(f/V)/V the one-sided temporal PSD of the
//! profile (eqs 3.3–3.5). It has rank one, so the response PSD of any output r·q (eq 4.55–4.58)
//! is |r·H(jω)u(ω)|² S(f) with u_k = e^{−jωτ_k}; accelerations multiply by ω⁴ (eq 4.57).
//!
//! The nonlinear models are linearized for the random input in one of three readings:
//! - [`RandomLinearization::Thesis`], eq 4.59 as printed: at each frequency f_j the local
//!   coefficients of §4.6.1 are computed for a harmonic input whose amplitude is the rms of the
//!   input spectrum in the bin around f_j, √(S(f_j)Δf). The amplitudes are sub-millimetre, the
//!   friction's equivalent damping F/v_f dominates and the absorbed power of Tables 5.2–5.5 comes
//!   out 27–59 % high (table medians).
//! - [`RandomLinearization::Harmonic`]: the same local coefficients per bin, for the moving
//!   vehicle's harmonic input at a fixed amplitude y0 (the transmissibility linearization of
//!   §4.6 applied to the wheelbase-delayed input). With y0 = 1 in this reproduces Tables 5.2–5.5
//!   best of the readings tried (medians 22 / 6 / 9 / 3 %, the tracked models on the rough
//!   terrains within 10 % below 10 Hz); eq 4.59's "rms value of the terrain roughness" cannot be read to give
//!   such an amplitude for every terrain, so this is a finding about the published numbers,
//!   not a derivation.
//! - [`RandomLinearization::Statistical`]: the Gaussian equivalent linearization, every
//!   element's coefficient E[F v]/E[v²] for the total rms of its relative velocity over the
//!   whole band, iterated to convergence. The physically consistent reading: it agrees with
//!   direct integration over a synthesized terrain (Monte Carlo) to 2 %.

use crate::frequency::linearize::{LinearizationOptions, Linearizer};
use crate::frequency::{self, C64, InputPattern};
use crate::model::{LinearDamping, RideModel};
use crate::terrain::spectrum::TerrainSpectrum;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

/// Default amplitude of [`RandomLinearization::Harmonic`], m: 1 inch, the unit harmonic input of
/// the thesis era (not fitted to Chapter 5; Table 4.10's fitted 0.0267 m does a little worse).
pub const HARMONIC_AMPLITUDE_M: f64 = 0.0254;

/// How the nonlinearities are treated under random input.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum RandomLinearization {
    /// The linear model with this damping (no friction, no bump stops).
    Linear(LinearDamping),
    /// Eq 4.59 as printed: local coefficients per frequency for the band-rms amplitude.
    Thesis,
    /// Local coefficients per frequency for the moving vehicle's harmonic input of a fixed
    /// amplitude.
    Harmonic {
        /// Input amplitude y0 at the wheels, m (the thesis-era unit: 0.0254 m).
        amplitude_m: f64,
    },
    /// Gaussian equivalent linearization from the total rms response.
    Statistical,
}

/// Options of a random-response computation.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RandomOptions {
    /// Width of the frequency bins, Hz (the thesis's 0.1 Hz).
    pub step_hz: f64,
    /// Highest bin centre, Hz; bins run from `step_hz` to here.
    pub max_hz: f64,
    /// Treatment of the nonlinearities.
    pub linearization: RandomLinearization,
    /// Element options of the linearization (friction band, frictions, bump stops, iteration).
    pub elements: LinearizationOptions,
}

impl Default for RandomOptions {
    /// 0.1 Hz bins to 20 Hz, the thesis's reading, default element options.
    fn default() -> Self {
        RandomOptions {
            step_hz: 0.1,
            max_hz: 20.0,
            linearization: RandomLinearization::Thesis,
            elements: LinearizationOptions::default(),
        }
    }
}

/// Coordinate responses to a random terrain at one speed.
#[derive(Debug, Clone, PartialEq)]
pub struct RandomResponse {
    /// Bin centres, Hz.
    pub frequencies: Vec<f64>,
    /// Bin width, Hz.
    pub step_hz: f64,
    /// One-sided temporal PSD of the terrain under a wheel, m²/Hz.
    pub input_psd: Vec<f64>,
    /// Response of the coordinates per unit input (with the wheelbase delays) at each bin.
    pub responses: Vec<Vec<C64>>,
    /// Whether the linearization converged (per bin for the thesis reading).
    pub converged: Vec<bool>,
    /// Shock absorbers whose velocity passes the break velocity (any bin, or the rms for the
    /// statistical reading), front to rear.
    pub beyond_break: Vec<bool>,
    /// Bump stops in contact (any bin, or 3σ beyond the clearance for the statistical reading).
    pub bump_contact: Vec<bool>,
}

impl RandomResponse {
    /// Displacement PSD of the output `row`, unit²/Hz at each bin.
    pub fn displacement_psd(&self, row: &[f64]) -> Vec<f64> {
        self.responses.iter().zip(&self.input_psd).map(|(q, s)| frequency::output(row, q).norm_sqr() * s).collect()
    }

    /// Acceleration PSD of the output `row`: ω⁴ times the displacement PSD (eq 4.57).
    pub fn acceleration_psd(&self, row: &[f64]) -> Vec<f64> {
        self.displacement_psd(row)
            .iter()
            .zip(&self.frequencies)
            .map(|(s, f)| s * (std::f64::consts::TAU * f).powi(4))
            .collect()
    }
}

/// Why a random response could not be computed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RandomError {
    /// An option is impossible.
    #[error("invalid {option}: {reason}")]
    Invalid {
        /// Option.
        option: &'static str,
        /// Why.
        reason: String,
    },
}

/// The response of `model` driving over `spectrum` at `speed_m_per_s`.
pub fn random_response(
    model: &RideModel,
    spectrum: &TerrainSpectrum,
    speed_m_per_s: f64,
    options: &RandomOptions,
) -> Result<RandomResponse, RandomError> {
    if !(speed_m_per_s.is_finite() && speed_m_per_s > 0.0) {
        return Err(RandomError::Invalid {
            option: "speed",
            reason: format!("must be positive, got {} km/h", speed_m_per_s * 3.6),
        });
    }
    if let RandomLinearization::Harmonic { amplitude_m } = options.linearization
        && !(amplitude_m.is_finite() && amplitude_m > 0.0)
    {
        return Err(RandomError::Invalid {
            option: "harmonic amplitude",
            reason: format!("must be positive, got {amplitude_m} m"),
        });
    }
    if !(options.step_hz > 0.0 && options.max_hz >= options.step_hz && options.max_hz / options.step_hz < 1e6) {
        return Err(RandomError::Invalid {
            option: "frequency bins",
            reason: format!("step {} Hz up to {} Hz", options.step_hz, options.max_hz),
        });
    }
    let frequencies = frequency::linear_grid(options.step_hz, options.max_hz, options.step_hz);
    let input_psd: Vec<f64> = frequencies.iter().map(|&f| spectrum.temporal_psd(f, speed_m_per_s)).collect();
    let wheels: Vec<f64> = model.contact_points()[..model.station_count()].to_vec();
    let pattern = |f: f64| frequency::input_vector(InputPattern::Moving { speed_m_per_s }, &wheels, f);
    let mut out = RandomResponse {
        frequencies: frequencies.clone(),
        step_hz: options.step_hz,
        input_psd: input_psd.clone(),
        responses: Vec::new(),
        converged: Vec::new(),
        beyond_break: Vec::new(),
        bump_contact: Vec::new(),
    };
    match options.linearization {
        RandomLinearization::Linear(damping) => {
            let lin = model.linear(damping);
            out.responses = frequencies
                .iter()
                .map(|&f| {
                    frequency::coordinate_response(&lin, f, &pattern(f))
                        .unwrap_or_else(|| vec![C64::new(0.0, 0.0); model.dof()])
                })
                .collect();
            out.converged = vec![true; frequencies.len()];
        }
        RandomLinearization::Thesis | RandomLinearization::Harmonic { .. } => {
            let amplitude = |s: f64| match options.linearization {
                RandomLinearization::Harmonic { amplitude_m } => amplitude_m,
                _ => (s * options.step_hz).sqrt().max(1e-12),
            };
            let lin = Linearizer::new(model, options.elements);
            let points: Vec<_> = frequencies
                .par_iter()
                .zip(&input_psd)
                .map(|(&f, s)| lin.at_amplitude(f, &pattern(f), amplitude(*s)))
                .collect();
            let any = |pick: fn(&crate::frequency::linearize::LinearizedPoint) -> &Vec<bool>| -> Vec<bool> {
                let len = points.first().map_or(0, |p| pick(p).len());
                (0..len).map(|k| points.iter().any(|p| pick(p)[k])).collect()
            };
            out.beyond_break = any(|p| &p.beyond_break);
            out.bump_contact = any(|p| &p.bump_contact);
            out.converged = points.iter().map(|p| p.converged).collect();
            out.responses = points.into_iter().map(|p| p.response).collect();
        }
        RandomLinearization::Statistical => {
            let lin = Linearizer::new(model, options.elements);
            let result = lin.statistical(&frequencies, options.step_hz, &input_psd, &pattern);
            out.converged = vec![result.converged; frequencies.len()];
            out.beyond_break = result.beyond_break;
            out.bump_contact = result.bump_contact;
            out.responses = result.responses;
        }
    }
    Ok(out)
}
