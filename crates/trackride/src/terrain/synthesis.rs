//! Synthesis of seeded random terrain profiles with a given spatial PSD.
//!
//! # Method: harmonic superposition with random phases, evaluated by inverse FFT
//! The profile is sampled at x_n = n Δx over a synthesis period P = N Δx, N the smallest power of
//! two (≥ 4) with P ≥ L + Δx, i.e. with at least as many samples as the profile has points (for
//! L = (N − 1) Δx the points are exactly one period). On the frequency grid Ω_k = k ΔΩ, ΔΩ = 1/P
//! (cycles/m), k = 1 … N/2 − 1, it is the sum of cosines
//!
//! z(x) = Σ_k a_k cos(2π Ω_k x + θ_k),  a_k = √(2 p_k),  p_k = ∫ Φ dΩ over bin k,
//!
//! with phases θ_k uniform on [0, 2π) from a seeded [`SplitMix64`], and bin k the interval
//! [Ω_k − ΔΩ/2, Ω_k + ΔΩ/2] clipped to the requested band. p_k is the exact bin integral of the
//! one-sided spectrum (closed form, [`TerrainSpectrum::variance`]); to first order it is the usual
//! Φ(Ω_k) ΔΩ, and it handles band breaks and steep power laws without a grid error. Bins are
//! drawn in order k = 1, 2, … so a seed always gives the same profile (the same bits for the same
//! build and platform). The sum is evaluated with one inverse FFT of length N.
//!
//! Amplitudes are deterministic, so over one full period the mean-square height is exactly
//! Σ_k a_k²/2 = ∫ Φ dΩ over the band; the points returned cover only [0, L] (at most one period),
//! so their sample variance differs slightly. The process is Gaussian only in the limit of many
//! components (central limit), which holds for the Welch bins of any realistic length.
//!
//! The Nyquist bin (k = N/2) and the mean (k = 0) carry no power, so the resolvable band is
//! [ΔΩ/2, (N/2 − ½) ΔΩ] ≈ [1/(2P), 1/(2Δx)]; a requested band is clipped to it.

use super::profile::{Profile, ProfileError};
use super::spectrum::TerrainSpectrum;
use crate::numeric::linalg::C64;
use crate::numeric::rng::SplitMix64;
use crate::signal::{self, SignalError};
use thiserror::Error;

/// Why a profile could not be synthesized.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SynthesisError {
    /// An option is out of range.
    #[error("invalid synthesis option {field} = {}: {reason}", crate::numbers::compact(*.value))]
    Parameter {
        /// Which option.
        field: &'static str,
        /// Its value.
        value: f64,
        /// What is wrong.
        reason: String,
    },
    /// The spectrum's power in a frequency bin is infinite or not a number.
    #[error("spectrum power over [{}, {}] cycles/m is not finite ({}); raise the band's lower edge", crate::numbers::compact(*.lo), crate::numbers::compact(*.hi), crate::numbers::compact(*.power))]
    InfinitePower {
        /// Bin lower edge, cycles/m.
        lo: f64,
        /// Bin upper edge, cycles/m.
        hi: f64,
        /// The power found, m².
        power: f64,
    },
    /// The transform failed (internal).
    #[error(transparent)]
    Signal(#[from] SignalError),
    /// The points do not form a profile (internal).
    #[error(transparent)]
    Profile(#[from] ProfileError),
}

/// Largest number of profile points (2^26; the synthesis period then has at most 2^26 samples,
/// 1 GiB of complex work space).
pub const MAX_SAMPLES: usize = 1 << 26;

/// What to synthesize.
#[derive(Debug, Clone, PartialEq)]
pub struct SynthesisOptions {
    /// Profile length L, m (points at 0, Δx, … up to L).
    pub length: f64,
    /// Point spacing Δx, m.
    pub spacing: f64,
    /// Seed of the phase generator.
    pub seed: u64,
    /// Spatial band [lo, hi] to synthesize, cycles/m, clipped to the resolvable band
    /// [1/(2P), 1/(2Δx)] (module docs); `None` for the whole resolvable band.
    pub band: Option<(f64, f64)>,
}

/// A synthesized profile and the parameters it was built with.
#[derive(Debug, Clone, PartialEq)]
pub struct SynthesizedProfile {
    /// Points (distance m, height m), distances n·Δx from 0 to at most L, heights of zero mean
    /// over one synthesis period.
    pub points: Vec<(f64, f64)>,
    /// Synthesis period P = N Δx, m.
    pub period: f64,
    /// Frequency step ΔΩ = 1/P, cycles/m.
    pub frequency_step: f64,
    /// The band actually synthesized (after clipping), cycles/m.
    pub band: (f64, f64),
    /// Target variance Σ p_k = ∫ Φ dΩ over `band`, m² (the mean square over one full period).
    pub variance: f64,
}

impl SynthesizedProfile {
    /// The points as a [`Profile`] named "synthesized" (heights re-referenced to the first point).
    pub fn to_profile(&self) -> Result<Profile, ProfileError> {
        Profile::new(&self.points, "synthesized")
    }

    /// The heights, m.
    pub fn heights(&self) -> Vec<f64> {
        self.points.iter().map(|p| p.1).collect()
    }
}

fn bad(field: &'static str, value: f64, reason: &str) -> SynthesisError {
    SynthesisError::Parameter { field, value, reason: reason.into() }
}

/// Synthesizes a seeded random profile whose one-sided spatial PSD is `spectrum` over the band
/// (method in the module docs).
pub fn synthesize(
    spectrum: &TerrainSpectrum,
    options: &SynthesisOptions,
) -> Result<SynthesizedProfile, SynthesisError> {
    let SynthesisOptions { length, spacing, seed, band } = *options;
    if !(spacing.is_finite() && spacing > 0.0) {
        return Err(bad("spacing", spacing, "must be positive and finite"));
    }
    if !(length.is_finite() && length >= spacing) {
        return Err(bad("length", length, "must be finite and at least one spacing"));
    }
    let steps = (length / spacing * (1.0 + 1e-12)).floor();
    if steps + 1.0 > MAX_SAMPLES as f64 {
        return Err(bad("length", length, &format!("needs more than {MAX_SAMPLES} samples at this spacing")));
    }
    let count = steps as usize + 1;
    let n = count.next_power_of_two().max(4);
    let period = n as f64 * spacing;
    let d_omega = 1.0 / period;
    let resolvable = (0.5 * d_omega, (n as f64 / 2.0 - 0.5) * d_omega);
    let (lo, hi) = match band {
        None => resolvable,
        Some((lo, hi)) => {
            if !(lo.is_finite() && lo > 0.0) {
                return Err(bad("band lower edge", lo, "must be positive and finite (cycles/m)"));
            }
            if hi.is_nan() || hi <= lo {
                return Err(bad("band upper edge", hi, "must exceed the lower edge"));
            }
            let clipped = (lo.max(resolvable.0), hi.min(resolvable.1));
            if clipped.1 <= clipped.0 {
                return Err(bad(
                    "band",
                    lo,
                    &format!(
                        "[{lo}, {hi}] cycles/m lies outside the resolvable band [{}, {}] of this length and spacing",
                        resolvable.0, resolvable.1
                    ),
                ));
            }
            clipped
        }
    };

    let mut rng = SplitMix64::new(seed);
    let mut z = vec![C64::new(0.0, 0.0); n];
    let mut variance = 0.0;
    for k in 1..n / 2 {
        let theta = 2.0 * std::f64::consts::PI * rng.next_f64();
        let centre = k as f64 * d_omega;
        let (a, b) = ((centre - 0.5 * d_omega).max(lo), (centre + 0.5 * d_omega).min(hi));
        if b <= a {
            continue;
        }
        let p = spectrum.variance(a, b);
        if !p.is_finite() {
            return Err(SynthesisError::InfinitePower { lo: a, hi: b, power: p });
        }
        variance += p;
        // a_k cos(2πkn/N + θ) = Z_k e^(j2πkn/N) + conj, Z_k = (a_k/2) e^(jθ).
        let half = 0.5 * (2.0 * p).sqrt();
        z[k] = C64::new(half * theta.cos(), half * theta.sin());
        z[n - k] = z[k].conj();
    }
    signal::ifft(&mut z)?;
    let points = (0..count).map(|i| (i as f64 * spacing, z[i].re * n as f64)).collect();
    Ok(SynthesizedProfile { points, period, frequency_step: d_omega, band: (lo, hi), variance })
}

/// [`synthesize`], returned as a [`Profile`] named "synthesized".
pub fn synthesize_profile(spectrum: &TerrainSpectrum, options: &SynthesisOptions) -> Result<Profile, SynthesisError> {
    Ok(synthesize(spectrum, options)?.to_profile()?)
}
