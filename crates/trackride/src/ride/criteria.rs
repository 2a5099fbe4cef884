//! The classical comfort criteria reviewed in thesis §5.2: Dieckmann's K (eq 5.1), Janeway's
//! recommended limit (eq 5.2) and the German k-factor of VDI 2057 (eqs 5.3–5.5, Table 5.1).
//! All are defined for sinusoidal vibration at one frequency; inputs here are SI (m, m/s, m/s²,
//! Hz) and converted to the units of each criterion inside.
//!
//! # Dieckmann (eq 5.1)
//! K = d f² (f ≤ 5 Hz), 5 d f (5–40 Hz), 200 d (40–200 Hz), d the peak displacement in mm.
//! The thesis prints the last break at 50 Hz, where 5df = 250d ≠ 200d (a 25 % jump); the
//! pieces meet at 5 Hz (25d) and, for the last one, only at 40 Hz (200d), which is used here.
//!
//! # Janeway (eq 5.2)
//! J = d f³/6 (1–6 Hz), d f² (6–20 Hz), 20 d f (20–60 Hz), d the peak displacement in inches;
//! the three pieces meet at 6 Hz (36d) and 20 Hz (400d). The thesis does not print the limit
//! value. Janeway's recommendation (1–6 Hz: d f³ = 2 in·Hz³, a peak jerk (2π)³·2 in/s³ =
//! 12.6 m/s³; 6–20 Hz: a peak acceleration of 0.33 m/s²; 20–60 Hz: a peak velocity of
//! 2.7 mm/s) is J = 1/3 in every range ([`JANEWAY_LIMIT`]): 12.6 m/s³ = (2π)³·6J in/s³ gives
//! J = 0.3333, and the same J reproduces the other two values. This reading is derived, not
//! printed in the thesis.
//!
//! # German k-factor (eqs 5.3–5.5)
//! k = χ₁ α/√(1 + (f/f₀)²) = χ₂ ν f/√(1 + (f/f₀)²) = χ₃ σ f²/√(1 + (f/f₀)²),
//! f₀ = 10 Hz, α the rms acceleration in m/s² (χ₁ = 18), ν the rms velocity in mm/s
//! (χ₂ = 0.112), σ the rms displacement in mm (χ₃ = 0.71). For a sinusoid α = 2πf ν/1000 =
//! (2πf)² σ/1000, so χ₂ = 2π·18/1000 = 0.1131 and χ₃ = (2π)²·18/1000 = 0.7106: the three
//! forms agree to the printed rounding (1.0 % and 0.1 %). Table 5.1 grades k from "not
//! noticeable" (A, k < 0.1) to J (k > 63); k ≤ 25 is the acceptance limit quoted for tractors.

/// Inches per metre.
const INCH: f64 = 0.0254;

/// Dieckmann's K (eq 5.1, dimensionless) for a peak displacement amplitude (m) at
/// `frequency_hz`; `None` outside 0–200 Hz. Breaks at 5 and 40 Hz (see the module doc).
pub fn dieckmann_k(peak_displacement_m: f64, frequency_hz: f64) -> Option<f64> {
    let d = peak_displacement_m * 1000.0;
    let f = frequency_hz;
    match f {
        _ if (0.0..=5.0).contains(&f) => Some(d * f * f),
        _ if f > 5.0 && f <= 40.0 => Some(5.0 * d * f),
        _ if f > 40.0 && f <= 200.0 => Some(200.0 * d),
        _ => None,
    }
}

/// Dieckmann's comfort zone for a K value (thesis §5.2, after eq 5.1).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DieckmannZone {
    /// K < 0.1: below the zones of the thesis.
    BelowRange,
    /// 0.1 ≤ K < 1: imperceptible to slightly uncomfortable.
    Imperceptible,
    /// 1 ≤ K < 10: slightly disagreeable to disagreeable, fatigue time of 1 hour.
    Disagreeable,
    /// 10 ≤ K ≤ 100: very to exceedingly disagreeable, fatigue time of 1 minute.
    VeryDisagreeable,
    /// K > 100: above the zones of the thesis.
    AboveRange,
}

impl DieckmannZone {
    /// The zone of a K value.
    pub fn of(k: f64) -> Self {
        match k {
            _ if k < 0.1 => DieckmannZone::BelowRange,
            _ if k < 1.0 => DieckmannZone::Imperceptible,
            _ if k < 10.0 => DieckmannZone::Disagreeable,
            _ if k <= 100.0 => DieckmannZone::VeryDisagreeable,
            _ => DieckmannZone::AboveRange,
        }
    }
}

/// Janeway's limit on J (eq 5.2 units, in·Hz²), derived in the module doc.
pub const JANEWAY_LIMIT: f64 = 1.0 / 3.0;

/// Janeway's J (eq 5.2, in·Hz²) for a vertical peak displacement amplitude (m) at
/// `frequency_hz`; `None` outside 1–60 Hz. J ≤ [`JANEWAY_LIMIT`] is within the recommendation.
pub fn janeway_value(peak_displacement_m: f64, frequency_hz: f64) -> Option<f64> {
    let d = peak_displacement_m / INCH;
    let f = frequency_hz;
    match f {
        _ if (1.0..=6.0).contains(&f) => Some(d * f.powi(3) / 6.0),
        _ if f > 6.0 && f <= 20.0 => Some(d * f * f),
        _ if f > 20.0 && f <= 60.0 => Some(20.0 * d * f),
        _ => None,
    }
}

/// Peak displacement (m) at Janeway's limit J = 1/3 at `frequency_hz`; `None` outside 1–60 Hz.
pub fn janeway_limit_displacement(frequency_hz: f64) -> Option<f64> {
    // J is linear in d: d_limit = d·J_limit/J(d) for any d.
    janeway_value(INCH, frequency_hz).map(|j| INCH * JANEWAY_LIMIT / j)
}

/// Peak acceleration (m/s²) of a sinusoid at Janeway's limit: (2πf)²·d_limit; `None` outside
/// 1–60 Hz. Constant (0.334 m/s²) from 6 to 20 Hz.
pub fn janeway_limit_acceleration(frequency_hz: f64) -> Option<f64> {
    let w = std::f64::consts::TAU * frequency_hz;
    janeway_limit_displacement(frequency_hz).map(|d| w * w * d)
}

const F0_HZ: f64 = 10.0;
const CHI1: f64 = 18.0;
const CHI2: f64 = 0.112;
const CHI3: f64 = 0.71;

fn k_denominator(frequency_hz: f64) -> f64 {
    (1.0 + (frequency_hz / F0_HZ).powi(2)).sqrt()
}

/// German k-factor from the rms acceleration (m/s²) at `frequency_hz`, eq 5.3.
pub fn k_factor_from_acceleration(rms_acceleration: f64, frequency_hz: f64) -> f64 {
    CHI1 * rms_acceleration / k_denominator(frequency_hz)
}

/// German k-factor from the rms velocity (m/s) at `frequency_hz`, eq 5.4 (ν in mm/s inside).
pub fn k_factor_from_velocity(rms_velocity: f64, frequency_hz: f64) -> f64 {
    CHI2 * rms_velocity * 1000.0 * frequency_hz / k_denominator(frequency_hz)
}

/// German k-factor from the rms displacement (m) at `frequency_hz`, eq 5.5 (σ in mm inside).
pub fn k_factor_from_displacement(rms_displacement: f64, frequency_hz: f64) -> f64 {
    CHI3 * rms_displacement * 1000.0 * frequency_hz * frequency_hz / k_denominator(frequency_hz)
}

/// The k-factor acceptance limit quoted in thesis §5.2 (agricultural tractors): k ≤ 25.
pub const K_FACTOR_ACCEPTABLE: f64 = 25.0;

/// Steps of perceived strength of the German k-factor, thesis Table 5.1 (there is no step I).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum KFactorStep {
    /// k < 0.1: not noticeable.
    A,
    /// 0.1 ≤ k < 0.25: just noticeable.
    B,
    /// 0.25 ≤ k < 0.63: noticeable.
    C,
    /// 0.63 ≤ k < 1.6: easily noticeable.
    D,
    /// 1.6 ≤ k < 4: strongly noticeable.
    E,
    /// 4 ≤ k < 10: very strongly noticeable.
    F,
    /// 10 ≤ k < 25 (description missing from the converted table).
    G,
    /// 25 ≤ k < 63 (description missing from the converted table).
    H,
    /// k ≥ 63 (description missing from the converted table).
    J,
}

impl KFactorStep {
    /// Lower edges of steps B … J (Table 5.1).
    pub const BOUNDARIES: [f64; 8] = [0.1, 0.25, 0.63, 1.6, 4.0, 10.0, 25.0, 63.0];

    /// The step of a k value.
    pub fn of(k: f64) -> Self {
        const STEPS: [KFactorStep; 9] = [
            KFactorStep::A,
            KFactorStep::B,
            KFactorStep::C,
            KFactorStep::D,
            KFactorStep::E,
            KFactorStep::F,
            KFactorStep::G,
            KFactorStep::H,
            KFactorStep::J,
        ];
        STEPS[Self::BOUNDARIES.iter().take_while(|b| k >= **b).count()]
    }

    /// The step's letter in Table 5.1.
    pub fn letter(self) -> char {
        match self {
            KFactorStep::A => 'A',
            KFactorStep::B => 'B',
            KFactorStep::C => 'C',
            KFactorStep::D => 'D',
            KFactorStep::E => 'E',
            KFactorStep::F => 'F',
            KFactorStep::G => 'G',
            KFactorStep::H => 'H',
            KFactorStep::J => 'J',
        }
    }

    /// Table 5.1's description of the effect, where the converted text has one.
    pub fn description(self) -> Option<&'static str> {
        match self {
            KFactorStep::A => Some("not noticeable"),
            KFactorStep::B => Some("just noticeable"),
            KFactorStep::C => Some("noticeable"),
            KFactorStep::D => Some("easily noticeable"),
            KFactorStep::E => Some("strongly noticeable"),
            KFactorStep::F => Some("very strongly noticeable"),
            KFactorStep::G | KFactorStep::H | KFactorStep::J => None,
        }
    }
}

/// The sinusoidal criteria of §5.2 for one vertical vibration at the seat: each is `None`
/// outside the frequency range its definition covers.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct SinusoidalComfort {
    /// Frequency, Hz.
    pub frequency_hz: f64,
    /// Peak (amplitude) of the displacement, m.
    pub peak_displacement_m: f64,
    /// Dieckmann's K (eq 5.1), 0–200 Hz.
    pub dieckmann_k: Option<f64>,
    /// Janeway's value over his recommended limit (eq 5.2 / [`JANEWAY_LIMIT`]), 1–60 Hz: above 1
    /// the vibration exceeds the recommendation.
    pub janeway_ratio: Option<f64>,
    /// VDI 2057 k-factor (eq 5.5, from the rms displacement A/√2).
    pub k_factor: f64,
    /// Its step of Table 5.1, `A` (not noticeable) to `J`.
    pub k_step: char,
}

/// [`SinusoidalComfort`] of a sinusoidal vertical displacement of amplitude
/// `peak_displacement_m` (m) at `frequency_hz` (Hz).
pub fn sinusoidal_comfort(peak_displacement_m: f64, frequency_hz: f64) -> SinusoidalComfort {
    let k_factor = k_factor_from_displacement(peak_displacement_m / std::f64::consts::SQRT_2, frequency_hz);
    let step = KFactorStep::of(k_factor);
    SinusoidalComfort {
        frequency_hz,
        peak_displacement_m,
        dieckmann_k: dieckmann_k(peak_displacement_m, frequency_hz),
        janeway_ratio: janeway_value(peak_displacement_m, frequency_hz).map(|j| j / JANEWAY_LIMIT),
        k_factor,
        k_step: step.letter(),
    }
}
