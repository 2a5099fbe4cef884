//! Absorbed power (Lee and Pradko), thesis §5.2–5.3, eqs 5.6–5.10.
//!
//! # The body model
//! The seated body is represented by its driving-point **apparent mass** (force per unit
//! acceleration at the seat), a rational function of ω (rad/s) given by the polynomials
//! F₁ … F₄ of thesis §5.3 (from Lee and Pradko, ref. 61 of the thesis):
//!
//! G(jω) = M₀ (F₁ + jωF₂)/(F₃ + jωF₄),  M₀ = δ·K₀·K₁,
//!
//! where F_i are polynomials in ω². The constants convert the original English units:
//! δ = 10.764 ft²/m², K₁ = 1.356 J/(ft·lbf), so δK₁ = 14.59 kg/slug and K₀ = 4.354 slug is the
//! static mass: M₀ = G(0) = 63.55 kg (vertical; 63.54 kg horizontal with K₀ = 4.353).
//! It is not an impedance (force per velocity): it is the force per *acceleration*
//! (docs/thesis-reading.md#absorbed-power).
//!
//! # The absorbed-power coefficient (eq 5.10, corrected)
//! For a harmonic seat acceleration with rms phasor a, the velocity is v = a/(jω) and the
//! force F = G a; the mean absorbed power is Re(F v*) = −Im G(jω)/ω · |a|², so
//!
//! K(f) = −Im G(jω)/ω = M₀ (F₁F₄ − F₂F₃)/(F₃² + ω²F₄²)   [W/(m/s²)²],
//!
//! which is eq 5.10 with the printed numerator F₁F₂ − F₂F₃ corrected to F₁F₄ − F₂F₃
//! (docs/thesis-reading.md#absorbed-power-numerator). Checked properties (tests
//! `ride_absorbed_power.rs`): K(0) = 0 exactly (F₁F₄ = F₂F₃ = 0.105 at ω = 0, resp. 0.219);
//! K > 0 on 0.1–20 Hz; the vertical peak is
//! 2.399 W/(m/s²)² at 4.665 Hz (2.398 at the 4.7 Hz point of a 0.1 Hz grid), the horizontal
//! 6.915 at 1.472 Hz (6.910 at 1.5 Hz); and the sum rule ∫₀^∞ K df = M₀/4 (Kramers–Kronig for
//! a causal G with G(∞) = 0), i.e. white acceleration noise of one-sided PSD S₀ is absorbed at
//! S₀·M₀/4 = 15.89·S₀ W.
//!
//! # Average absorbed power (eqs 5.6–5.9)
//! P̄ = Σ_j K(f_j) ā_j², ā_j² = S_a(f_j)·Δf the mean square acceleration in the bin around f_j
//! (eqs 5.8–5.9 with ω⁴Δ_d = S_a). The thesis sums 0.1 Hz bins from 0.1 Hz to 10 or 20 Hz,
//! both ends included ([`average_power`]). The total of eq 5.7 is the sum of the vertical and
//! the horizontal (fore-aft) results.
//!
//! # Time domain
//! Because K(ω) is a ratio of polynomials in ω² that is ≥ 0, it has a spectral factor: a
//! stable, minimum-phase H(s) with |H(jω)|² = K(ω). Its poles are the roots of
//! F₃(−s²) + sF₄(−s²) (so |den(jω)|² = F₃² + ω²F₄², all in the left half plane for both
//! axes); its zeros are s = 0 and the left-half-plane square roots s = −√(−x_k) of the roots
//! x_k of (F₁F₄ − F₂F₃)/ω² as a polynomial in x = ω²; the gain matches K at 5 Hz. The
//! acceleration filtered by H gives a signal y(t) (units √W) whose mean square is the average
//! absorbed power: for a stationary input, E(y²) = ∫ |H|² S_a df = ∫ K S_a df. (y² is not the
//! instantaneous mechanical power F·v, which oscillates in sign, but has the same mean.) The
//! digital filter is the bilinear transform of H prewarped at the peak of K
//! ([`super::filter`]); at 1 kHz sampling |H_d|² matches K within 0.2 % (vertical) and 0.52 % (horizontal) over 0.1–20 Hz,
//! within 0.03 % below 5 Hz (measured in the tests). The deviation is the warping of the frequency axis:
//! δK/K ≈ (d ln K/d ln f)·(π²/3)(f² − f_p²)/f_s².

use super::filter::{AnalogFilter, DigitalFilter, Prewarp};
use super::{RideError, UniformPsd};
use crate::numeric::linalg::C64;
use std::f64::consts::TAU;

/// Direction of seat vibration.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Axis {
    /// Vertical (z) vibration of a seated person.
    Vertical,
    /// Horizontal fore-aft (x) vibration of a seated person.
    Horizontal,
}

/// The body model of thesis §5.3: apparent mass G(jω) = δK₀K₁ (F₁ + jωF₂)/(F₃ + jωF₄), with
/// F_i polynomials in x = ω² (ω in rad/s), coefficients in ascending powers of x.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BodyModel {
    /// F₁(x), dimensionless.
    pub f1: &'static [f64],
    /// F₂(x), s.
    pub f2: &'static [f64],
    /// F₃(x), dimensionless.
    pub f3: &'static [f64],
    /// F₄(x), s.
    pub f4: &'static [f64],
    /// K₀: static mass in slug.
    pub k0: f64,
    /// K₁ = 1.356 J/(ft·lbf).
    pub k1: f64,
    /// δ = 10.764 ft²/m².
    pub delta: f64,
}

/// Vertical body model (thesis §5.3, "For Vertical Vibrations").
pub const VERTICAL: BodyModel = BodyModel {
    f1: &[1.0, -0.446e-2, 0.176e-5, -0.102e-9],
    f2: &[0.105, -0.934e-4, 0.129e-7],
    f3: &[1.0, -0.55e-2, 0.377e-5, -0.454e-9],
    f4: &[0.105, -0.18e-3, 0.52e-7, -0.211e-11],
    k0: 4.354,
    k1: 1.356,
    delta: 10.764,
};

/// Horizontal (fore-aft) body model (thesis §5.3, "For Horizontal Vibrations").
pub const HORIZONTAL: BodyModel = BodyModel {
    f1: &[1.0],
    f2: &[0.219],
    f3: &[1.0, -0.0185],
    f4: &[0.219, -0.619e-3],
    k0: 4.353,
    k1: 1.356,
    delta: 10.764,
};

impl Axis {
    /// The body model of this axis.
    pub fn body(self) -> &'static BodyModel {
        match self {
            Axis::Vertical => &VERTICAL,
            Axis::Horizontal => &HORIZONTAL,
        }
    }
}

impl BodyModel {
    /// Static apparent mass M₀ = δK₀K₁ = G(0), kg.
    pub fn static_mass(&self) -> f64 {
        self.delta * self.k0 * self.k1
    }

    /// Apparent mass G(jω) at `frequency_hz`, kg (N per m/s²).
    pub fn apparent_mass(&self, frequency_hz: f64) -> C64 {
        let w = TAU * frequency_hz;
        let x = w * w;
        let p = crate::numeric::roots::polynomial_value;
        let num = C64::new(p(self.f1, x), w * p(self.f2, x));
        let den = C64::new(p(self.f3, x), w * p(self.f4, x));
        num / den * self.static_mass()
    }

    /// Absorbed-power coefficient K(f) = M₀ (F₁F₄ − F₂F₃)/(F₃² + ω²F₄²), W/(m/s²)², eq 5.10
    /// with the corrected numerator; multiplies a mean square acceleration (m/s²)².
    pub fn coefficient(&self, frequency_hz: f64) -> f64 {
        let w = TAU * frequency_hz;
        let x = w * w;
        let p = crate::numeric::roots::polynomial_value;
        let (f1, f2, f3, f4) = (p(self.f1, x), p(self.f2, x), p(self.f3, x), p(self.f4, x));
        self.static_mass() * (f1 * f4 - f2 * f3) / (f3 * f3 + x * f4 * f4)
    }

    /// Numerator F₁F₄ − F₂F₃ as a polynomial in x = ω² (ascending).
    fn numerator_polynomial(&self) -> Vec<f64> {
        let mut n = vec![0.0; (self.f1.len() + self.f4.len()).max(self.f2.len() + self.f3.len()) - 1];
        for (i, a) in self.f1.iter().enumerate() {
            for (j, b) in self.f4.iter().enumerate() {
                n[i + j] += a * b;
            }
        }
        for (i, a) in self.f2.iter().enumerate() {
            for (j, b) in self.f3.iter().enumerate() {
                n[i + j] -= a * b;
            }
        }
        n
    }

    /// The analogue spectral factor H(s) with |H(jω)|² = K(ω) (see the module doc), output in
    /// √W per m/s².
    pub fn spectral_factor(&self) -> Result<AnalogFilter, RideError> {
        // Denominator F₃(−s²) + s·F₄(−s²) in ascending powers of s.
        let in_s = |f: &[f64]| -> Vec<f64> {
            let mut out = vec![0.0; 2 * f.len()];
            for (k, a) in f.iter().enumerate() {
                out[2 * k] = if k % 2 == 0 { *a } else { -*a };
            }
            out
        };
        let mut den = in_s(self.f3);
        let f4s = in_s(self.f4);
        den.resize(den.len().max(f4s.len() + 1), 0.0);
        for (k, a) in f4s.iter().enumerate() {
            den[k + 1] += a;
        }
        let roots = |p: &[f64]| {
            crate::numeric::roots::polynomial_roots(p).ok_or(RideError::Roots { degree: p.len().saturating_sub(1) })
        };
        let poles: Vec<C64> = roots(&den)?.into_iter().map(|p| if p.re > 0.0 { -p.conj() } else { p }).collect();
        // Zeros: roots of the numerator in x = ω², mapped to s = −√(−x) (left half plane).
        // Its constant term F₁(0)F₄(0) − F₂(0)F₃(0) cancels (K(0) = 0); clear rounding residue.
        let mut num = self.numerator_polynomial();
        let cancelling = (self.f1[0] * self.f4[0]).abs().max((self.f2[0] * self.f3[0]).abs());
        if num[0].abs() <= 1e-12 * cancelling {
            num[0] = 0.0;
        }
        let zeros: Vec<C64> = roots(&num)?
            .into_iter()
            .flat_map(|x| {
                if x.norm() == 0.0 {
                    // x = 0 ⇔ s² = 0: one zero at s = 0 in the factor (the other in H(−s)).
                    vec![C64::new(0.0, 0.0)]
                } else {
                    vec![-(-x).sqrt()]
                }
            })
            .collect();
        let mut h = AnalogFilter::from_zeros_poles(&zeros, &poles, 1.0)?;
        let f_ref = 5.0;
        h.gain = (self.coefficient(f_ref).sqrt()) / h.response(f_ref).norm();
        Ok(h)
    }
}

/// Absorbed-power coefficient K(f) of `axis`, W/(m/s²)² (eq 5.10 corrected; see the module doc).
pub fn coefficient(axis: Axis, frequency_hz: f64) -> f64 {
    axis.body().coefficient(frequency_hz)
}

/// Apparent mass G(jω) of `axis` at `frequency_hz`, kg.
pub fn apparent_mass(axis: Axis, frequency_hz: f64) -> C64 {
    axis.body().apparent_mass(frequency_hz)
}

/// Average absorbed power of one axis from a PSD, with the contribution of each bin.
#[derive(Debug, Clone, PartialEq)]
pub struct AbsorbedPower {
    /// P̄ = Σ_j K(f_j) S_a(f_j) Δf, W (eq 5.6).
    pub total_w: f64,
    /// Frequencies f_j of the bins summed, Hz.
    pub frequencies_hz: Vec<f64>,
    /// K(f_j) S_a(f_j) Δf of each bin, W.
    pub contributions_w: Vec<f64>,
}

/// Average absorbed power (eqs 5.6–5.9) from a one-sided acceleration PSD in (m/s²)²/Hz:
/// P̄ = Σ_j K(f_j)·S_a(f_j)·Δf over the bins with `low_hz` ≤ f_j ≤ `high_hz` (both inclusive,
/// see [`UniformPsd::bins_in`]). The thesis uses a 0.1 Hz grid from 0.1 Hz and bands up to
/// 10 or 20 Hz.
pub fn average_power(axis: Axis, psd: &UniformPsd, low_hz: f64, high_hz: f64) -> Result<AbsorbedPower, RideError> {
    let bins = psd.bins_in(low_hz, high_hz)?;
    let body = axis.body();
    let df = psd.step_hz();
    let frequencies_hz: Vec<f64> = bins.clone().map(|j| psd.frequency_hz(j)).collect();
    let contributions_w: Vec<f64> =
        bins.zip(&frequencies_hz).map(|(j, &f)| body.coefficient(f) * psd.values()[j] * df).collect();
    Ok(AbsorbedPower { total_w: contributions_w.iter().sum(), frequencies_hz, contributions_w })
}

/// The absorbed-power filter of one axis as a digital filter: acceleration (m/s²) in, y (√W)
/// out, with mean(y²) the average absorbed power (see the module doc).
#[derive(Debug, Clone, PartialEq)]
pub struct AbsorbedPowerFilter {
    axis: Axis,
    filter: DigitalFilter,
}

impl AbsorbedPowerFilter {
    /// Designs the filter at `sample_rate_hz`: bilinear transform prewarped at the peak of K
    /// ([`AbsorbedPowerFilter::prewarp_hz`]), so that the digital response is the analogue one
    /// on a warped frequency axis, exact at 0 Hz and at the peak. Any rate above twice the
    /// prewarp frequency is accepted; ≥ 1 kHz is needed for 0.6 % accuracy up to 20 Hz.
    pub fn new(axis: Axis, sample_rate_hz: f64) -> Result<Self, RideError> {
        let analog = axis.body().spectral_factor()?;
        let prewarp = Prewarp::AtFrequency(Self::prewarp_hz(axis));
        Ok(AbsorbedPowerFilter { axis, filter: DigitalFilter::bilinear(&analog, sample_rate_hz, prewarp)? })
    }

    /// The prewarp frequency, Hz: the peak of K(f), 4.665 Hz vertical, 1.472 Hz horizontal.
    /// (Prewarping each section at its own pole frequency instead would scale the low-frequency
    /// slope of the section holding the zero at s = 0 and bias |H_d|² by −0.05 % at 0.1 Hz.)
    pub fn prewarp_hz(axis: Axis) -> f64 {
        match axis {
            Axis::Vertical => 4.665,
            Axis::Horizontal => 1.472,
        }
    }

    /// The axis.
    pub fn axis(&self) -> Axis {
        self.axis
    }

    /// The digital filter (for its response or coefficients).
    pub fn digital(&self) -> &DigitalFilter {
        &self.filter
    }

    /// y(t)² for an acceleration record (m/s²) sampled at the filter's rate, W; its mean over a
    /// stationary record is the average absorbed power. Starts from rest.
    pub fn power_signal(&self, acceleration: &[f64]) -> Vec<f64> {
        self.filter.apply(acceleration).into_iter().map(|y| y * y).collect()
    }

    /// Average absorbed power, W: mean of y² after discarding the first `discard_s` seconds
    /// (the filter's start-up transient; its slowest pole decays with a time constant of 0.06 s
    /// vertical, 0.11 s horizontal, so 2 s is ample).
    pub fn average_power(&self, acceleration: &[f64], discard_s: f64) -> Result<f64, RideError> {
        let p = self.power_signal(acceleration);
        mean_after(&p, discard_s, self.filter.sample_rate_hz())
    }
}

/// Mean of `values` after the first `discard_s` seconds at `sample_rate_hz`.
pub(crate) fn mean_after(values: &[f64], discard_s: f64, sample_rate_hz: f64) -> Result<f64, RideError> {
    if !(discard_s.is_finite() && discard_s >= 0.0) {
        return Err(RideError::DiscardTime { value: discard_s });
    }
    let discarded = (discard_s * sample_rate_hz).round() as usize;
    if discarded >= values.len() {
        return Err(RideError::TooShort { samples: values.len(), discarded });
    }
    let rest = &values[discarded..];
    Ok(rest.iter().sum::<f64>() / rest.len() as f64)
}

/// Average absorbed power of an acceleration record (m/s², sampled at `sample_rate_hz`), W:
/// [`AbsorbedPowerFilter::average_power`] of a freshly designed filter.
pub fn average_power_time_domain(
    axis: Axis,
    acceleration: &[f64],
    sample_rate_hz: f64,
    discard_s: f64,
) -> Result<f64, RideError> {
    AbsorbedPowerFilter::new(axis, sample_rate_hz)?.average_power(acceleration, discard_s)
}
