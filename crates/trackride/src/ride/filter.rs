//! Analogue and digital filters for the time-domain ride criteria: cascades of second-order
//! sections, the bilinear transform with prewarping, and the roots of real polynomials.
//!
//! # Analogue filters
//! An [`AnalogFilter`] is a gain times a product of sections
//! H_i(s) = (b₀ + b₁s + b₂s²)/(a₀ + a₁s + a₂s²), s = jω in rad/s. Sections of first order have
//! b₂ = a₂ = 0.
//!
//! # Bilinear transform
//! Each section is mapped to a digital biquad by s = κ (1 − z⁻¹)/(1 + z⁻¹). With κ = 2/T
//! (T = 1/f_s) this is the plain (Tustin) transform; it maps the analogue frequency ω_a to the
//! digital ω_d with ω_a = κ tan(ω_d T/2), so the digital response at ω_d equals the analogue one
//! at ω_a. Prewarping at ω_p sets κ = ω_p / tan(ω_p T/2) and makes the two agree exactly at
//! ω_p (and at 0); elsewhere the digital response is the analogue one on a warped frequency
//! axis, ω_a/ω_d − 1 ≈ (ω_d² − ω_p²)T²/12. [`Prewarp::PerSection`] prewarps every section at its
//! own pole frequency √(a₀/a₂) (a₀/a₁ for first order): each corner and resonance then sits
//! exactly where the analogue one does, but a section with a zero at s = 0 has its
//! low-frequency gain scaled by (ω_pT/2)/tan(ω_pT/2), so it suits band-limiting sections whose
//! corners lie far below f_s (ISO 2631-1) better than filters with zeros at the origin near
//! their poles (absorbed power). The mapping is stable for any stable analogue section (the
//! left half plane maps into the unit disc) and keeps the gain at 0 Hz exactly (unless that
//! gain is 0).
//!
//! A first-order section maps to a first-order digital section (b₂ = a₂ = 0), so no pole at
//! z = −1 is ever created.

use super::RideError;
use crate::numeric::linalg::C64;
use std::f64::consts::TAU;

/// One analogue section H(s) = (b₀ + b₁s + b₂s²)/(a₀ + a₁s + a₂s²), s in rad/s; coefficients
/// in ascending powers of s. First-order sections have b₂ = a₂ = 0.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AnalogSection {
    /// Numerator b₀, b₁, b₂.
    pub num: [f64; 3],
    /// Denominator a₀, a₁, a₂.
    pub den: [f64; 3],
}

impl AnalogSection {
    /// H(s) of this section at complex s (rad/s).
    pub fn response(&self, s: C64) -> C64 {
        poly3(&self.num, s) / poly3(&self.den, s)
    }

    /// Pole (natural) angular frequency, rad/s: √(a₀/a₂) for a second-order denominator,
    /// |a₀/a₁| for a first-order one; `None` for a constant denominator or a pole at s = 0.
    pub fn pole_frequency(&self) -> Option<f64> {
        let [a0, a1, a2] = self.den;
        let w = if a2 != 0.0 {
            (a0 / a2).abs().sqrt()
        } else if a1 != 0.0 {
            (a0 / a1).abs()
        } else {
            return None;
        };
        (w > 0.0 && w.is_finite()).then_some(w)
    }

    fn is_first_order(&self) -> bool {
        self.num[2] == 0.0 && self.den[2] == 0.0
    }
}

fn poly3(c: &[f64; 3], s: C64) -> C64 {
    (s * c[2] + c[1]) * s + c[0]
}

/// A cascade of analogue sections times a gain: H(s) = gain · Π H_i(s).
#[derive(Debug, Clone, PartialEq)]
pub struct AnalogFilter {
    /// Overall gain (units of the filter: output per input).
    pub gain: f64,
    /// The sections.
    pub sections: Vec<AnalogSection>,
}

impl AnalogFilter {
    /// H(jω) at `frequency_hz` (ω = 2πf).
    pub fn response(&self, frequency_hz: f64) -> C64 {
        let s = C64::new(0.0, TAU * frequency_hz);
        self.sections.iter().fold(C64::new(self.gain, 0.0), |h, sec| h * sec.response(s))
    }

    /// A real filter from its zeros and poles (rad/s) and a gain multiplying
    /// Π(s − z_i)/Π(s − p_k). Complex roots must come in conjugate pairs (roots whose imaginary
    /// part is below 10⁻⁹ of their modulus count as real). Each pole pair (or pair of real
    /// poles) becomes a second-order section, a last odd real pole a first-order one; zeros are
    /// distributed so that every section is proper. Errors if there are more zeros than poles.
    pub fn from_zeros_poles(zeros: &[C64], poles: &[C64], gain: f64) -> Result<Self, RideError> {
        if zeros.len() > poles.len() {
            return Err(RideError::Improper { zeros: zeros.len(), poles: poles.len() });
        }
        let mut zero_factors = real_factors(zeros);
        let pole_factors = real_factors(poles);
        // Second-order zero factors first, then first-order ones.
        zero_factors.sort_by_key(|f| std::cmp::Reverse(degree(f)));
        let mut sections: Vec<AnalogSection> =
            pole_factors.iter().map(|den| AnalogSection { num: [1.0, 0.0, 0.0], den: *den }).collect();
        let mut free: Vec<usize> = (0..sections.len()).map(|i| 2 - usize::from(sections[i].den[2] == 0.0)).collect();
        for zf in zero_factors {
            let d = degree(&zf);
            // The section with the most free order that can take this factor.
            let Some(i) = (0..sections.len()).filter(|&i| free[i] >= d).max_by_key(|&i| (free[i], usize::MAX - i))
            else {
                return Err(RideError::Improper { zeros: zeros.len(), poles: poles.len() });
            };
            sections[i].num = mul_factors(&sections[i].num, &zf);
            free[i] -= d;
        }
        Ok(AnalogFilter { gain, sections })
    }
}

fn degree(f: &[f64; 3]) -> usize {
    if f[2] != 0.0 {
        2
    } else if f[1] != 0.0 {
        1
    } else {
        0
    }
}

fn mul_factors(a: &[f64; 3], b: &[f64; 3]) -> [f64; 3] {
    // Degrees are tracked by the caller so the product never exceeds 2.
    [a[0] * b[0], a[0] * b[1] + a[1] * b[0], a[0] * b[2] + a[1] * b[1] + a[2] * b[0]]
}

/// Groups roots into real monic factors (s − r) or s² − 2Re(r)s + |r|² (ascending coefficients);
/// pairs of real roots are combined into quadratics.
fn real_factors(roots: &[C64]) -> Vec<[f64; 3]> {
    let is_real = |r: &C64| r.im.abs() <= 1e-9 * r.norm().max(f64::MIN_POSITIVE);
    let mut factors = Vec::new();
    for r in roots.iter().filter(|r| !is_real(r) && r.im > 0.0) {
        factors.push([r.norm_sqr(), -2.0 * r.re, 1.0]);
    }
    let reals: Vec<f64> = roots.iter().filter(|r| is_real(r)).map(|r| r.re).collect();
    for pair in reals.chunks(2) {
        match pair {
            [a, b] => factors.push([a * b, -(a + b), 1.0]),
            [a] => factors.push([-a, 1.0, 0.0]),
            _ => {}
        }
    }
    factors
}

/// How the bilinear transform chooses κ in s = κ (1 − z⁻¹)/(1 + z⁻¹).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Prewarp {
    /// κ = 2/T (plain Tustin transform).
    None,
    /// κ = ω_p / tan(ω_p T/2) for every section, exact at this frequency (Hz).
    AtFrequency(f64),
    /// Each section prewarped at its own pole frequency (see [`AnalogSection::pole_frequency`]);
    /// sections without one use κ = 2/T.
    PerSection,
}

/// A digital biquad y_n = b₀x_n + b₁x_{n−1} + b₂x_{n−2} − a₁y_{n−1} − a₂y_{n−2} (a₀ = 1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Biquad {
    /// Numerator b₀, b₁, b₂ (coefficients of z⁰, z⁻¹, z⁻²).
    pub b: [f64; 3],
    /// Denominator 1, a₁, a₂.
    pub a: [f64; 3],
}

impl Biquad {
    fn response(&self, z_inv: C64) -> C64 {
        poly3(&self.b, z_inv) / poly3(&self.a, z_inv)
    }
}

/// A cascade of digital biquads times a gain, running at `sample_rate_hz`.
#[derive(Debug, Clone, PartialEq)]
pub struct DigitalFilter {
    sample_rate_hz: f64,
    gain: f64,
    sections: Vec<Biquad>,
}

impl DigitalFilter {
    /// The bilinear transform of `analog` at `sample_rate_hz` (see the module doc).
    /// Errors if the sample rate is not positive or a prewarp frequency is not below Nyquist.
    pub fn bilinear(analog: &AnalogFilter, sample_rate_hz: f64, prewarp: Prewarp) -> Result<Self, RideError> {
        if !(sample_rate_hz.is_finite() && sample_rate_hz > 0.0) {
            return Err(RideError::SampleRate { value: sample_rate_hz });
        }
        let t = 1.0 / sample_rate_hz;
        let nyquist_hz = 0.5 * sample_rate_hz;
        let kappa_at = |w: f64| -> Result<f64, RideError> {
            let frequency_hz = w / TAU;
            if frequency_hz.is_nan() || frequency_hz >= nyquist_hz {
                return Err(RideError::AboveNyquist { frequency_hz, nyquist_hz });
            }
            Ok(w / (0.5 * w * t).tan())
        };
        let global = match prewarp {
            Prewarp::None | Prewarp::PerSection => 2.0 / t,
            Prewarp::AtFrequency(f) if f > 0.0 && f.is_finite() => kappa_at(TAU * f)?,
            Prewarp::AtFrequency(f) => {
                return Err(RideError::AboveNyquist { frequency_hz: f, nyquist_hz });
            }
        };
        let mut gain = analog.gain;
        let mut sections = Vec::with_capacity(analog.sections.len());
        for sec in &analog.sections {
            let kappa = match (prewarp, sec.pole_frequency()) {
                (Prewarp::PerSection, Some(w)) => kappa_at(w)?,
                _ => global,
            };
            let (b, a) = if sec.is_first_order() {
                let m = |c: &[f64; 3]| [c[0] + c[1] * kappa, c[0] - c[1] * kappa, 0.0];
                (m(&sec.num), m(&sec.den))
            } else {
                let k2 = kappa * kappa;
                let m = |c: &[f64; 3]| {
                    [c[0] + c[1] * kappa + c[2] * k2, 2.0 * (c[0] - c[2] * k2), c[0] - c[1] * kappa + c[2] * k2]
                };
                (m(&sec.num), m(&sec.den))
            };
            // Normalize a₀ = 1 and move b's scale into the gain (b₀ may be 0 for a zero at z = 1).
            let scale = b.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
            let scale = if scale > 0.0 { scale } else { 1.0 };
            gain *= scale / a[0];
            sections.push(Biquad { b: [b[0] / scale, b[1] / scale, b[2] / scale], a: [1.0, a[1] / a[0], a[2] / a[0]] });
        }
        Ok(DigitalFilter { sample_rate_hz, gain, sections })
    }

    /// Sample rate, Hz.
    pub fn sample_rate_hz(&self) -> f64 {
        self.sample_rate_hz
    }

    /// The biquads (the overall gain is separate, see [`DigitalFilter::gain`]).
    pub fn sections(&self) -> &[Biquad] {
        &self.sections
    }

    /// Overall gain multiplying the biquads.
    pub fn gain(&self) -> f64 {
        self.gain
    }

    /// Frequency response H(e^{jωT}) at `frequency_hz`.
    pub fn response(&self, frequency_hz: f64) -> C64 {
        let theta = -TAU * frequency_hz / self.sample_rate_hz;
        let z_inv = C64::new(theta.cos(), theta.sin());
        self.sections.iter().fold(C64::new(self.gain, 0.0), |h, s| h * s.response(z_inv))
    }

    /// Filters a record starting from rest (zero initial state), transposed direct form II in
    /// each section. Output has the input's length and units times the filter's.
    pub fn apply(&self, input: &[f64]) -> Vec<f64> {
        let mut y: Vec<f64> = input.iter().map(|x| x * self.gain).collect();
        for s in &self.sections {
            let (mut w1, mut w2) = (0.0, 0.0);
            for v in y.iter_mut() {
                let x = *v;
                let out = s.b[0] * x + w1;
                w1 = s.b[1] * x - s.a[1] * out + w2;
                w2 = s.b[2] * x - s.a[2] * out;
                *v = out;
            }
        }
        y
    }
}
