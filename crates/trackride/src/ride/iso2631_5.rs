//! Repeated shocks rated for health by ISO 2631-5:2018 ("Method for evaluation of vibration
//! containing multiple shocks"): the spinal response to the seat's vertical acceleration
//! (Clause 5.2), its acceleration dose (Clause 5.3) and the Annex C assessment of the risk to
//! the lumbar vertebral end-plates.
//!
//! - **Spinal response** (Formulae 1–2): A_z(t) = F⁻¹[H(ω) F[a_z(t)]], with the seat-to-spine
//!   transfer function of one complex zero pair over six complex pole pairs,
//!   H(s) = (1 + 2ζ₀ s/ω₀ + (s/ω₀)²) / Π_k (1 + 2ζ_k s/ω_k + (s/ω_k)²), unity at 0 Hz
//!   ([`ZERO`], [`POLES`]). a_z is positive upward (ISO's z axis, buttocks to head), so a
//!   positive A_z compresses the spine; trackride's vertical accelerations are positive
//!   downward and enter with their sign reversed. They are about static equilibrium (gravity
//!   excluded): the conditioned, zero-DC input the standard asks for.
//! - **Acceleration dose** (Formula 3): D_z = 1.07 (Σ_i A_z,i⁶)^(1/6) over the positive peaks
//!   of A_z, each the largest value between two consecutive zero crossings.
//! - **Daily dose** (Formula 4): D_zd = D_z (t_d/t_m)^(1/6), t_m the record's length and t_d
//!   the daily exposure; for a record of one event (an obstacle crossing) t_d/t_m is the number
//!   of such events a day ([`DailyExposure`]).
//! - **Annex C**: the daily compressive stress S_d = m_z D_zd (Formula C.1; m_z = 0.029 MPa per
//!   m/s² for the standard's 82 kg male, 0.025 for its 64 kg female); over n years of N exposure
//!   days from age b, R = [Σ_{i=0}^{n−1} (S_d N^(1/6) / (S_u,i − S_stat))⁶]^(1/6) (Formula C.3)
//!   with the ageing spine's ultimate strength S_u,i = 6.75 − S_age (b + i) MPa (Formula C.4)
//!   and the static stress S_stat = 9.81 m_z; the probability of an injury
//!   P = 1 − exp(−(R/α)^β) (Formula C.5, Table C.1), and the R of 10 %, 50 % and 90 % risk
//!   (Table C.2). The 2018 edition sets no exposure limit: the risk bands are its assessment.
//!
//! The 2018 edition is vertical only (its Clause 4 neglects the fore-aft and lateral
//! contributions); the withdrawn 2004 edition's horizontal model and its neural-network
//! vertical model are not implemented. The constants were checked against the standard's own
//! second realization of H, the 256 Hz digital filter of Annex D (`tests/data/iso2631_5_annex_d.csv`,
//! magnitude within the ±0.04 to 40 Hz it allows), and its Annex C worked example
//! (`crates/trackride/tests/ride_iso2631_5.rs`).

use super::RideError;
use crate::numeric::linalg::C64;
use crate::signal::{fft, ifft};
use serde::Serialize;

/// The transfer function's zero pair (ω₀ rad/s, ζ₀), Formula 1.
pub const ZERO: (f64, f64) = (34.0, 0.35);

/// The transfer function's six pole pairs (ω_k rad/s, ζ_k), Formula 1.
pub const POLES: [(f64, f64); 6] =
    [(31.0, 0.21), (230.0, 0.88), (260.0, 0.80), (320.0, 0.40), (380.0, 0.75), (420.0, 0.65)];

/// The spine's amplitude factor of the dose, Formula 3.
pub const DOSE_FACTOR: f64 = 1.07;

/// The lowest sample rate taken, Hz: the standard's 80 Hz measurement band below Nyquist.
pub const MIN_SAMPLE_RATE_HZ: f64 = 160.0;

/// The highest rate the spinal response is computed at, Hz: a record sampled faster is
/// averaged over groups of samples down to at most this (a moving average of 0.1 ms passes
/// 80 Hz at 0.99989: the standard's band is unchanged) before its transform.
pub const MAX_SAMPLE_RATE_HZ: f64 = 10_000.0;

/// Peaks of the response below this fraction of its largest are the transform's rounding (a
/// record at rest reads ±1e-14 of its shocks), not compressions: they are not counted.
const PEAK_FLOOR: f64 = 1e-9;

/// Zeros appended to a record before its transform, s: the slowest pole (31 rad/s, ζ 0.21)
/// decays by e^(−13) in that time, so the response of the record's end does not wrap onto its
/// start.
const PAD_S: f64 = 2.0;

/// The standard gravity of the static stress, m/s² (Annex C).
const GRAVITY_M_S2: f64 = 9.81;

/// The Annex C subjects: their stress conversion, ageing, and injury statistics.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Subject {
    /// The standard's 82 kg male.
    #[default]
    Male,
    /// The standard's 64 kg female.
    Female,
}

impl Subject {
    /// m_z, the stress conversion of the dose, MPa per m/s² (Formula C.2).
    pub fn stress_per_dose_mpa(self) -> f64 {
        match self {
            Subject::Male => 0.029,
            Subject::Female => 0.025,
        }
    }

    /// S_age, the yearly loss of the spine's ultimate strength, MPa/year (Formula C.4).
    pub fn strength_loss_mpa_per_year(self) -> f64 {
        match self {
            Subject::Male => 0.052,
            Subject::Female => 0.039,
        }
    }

    /// (α, β) of the Weibull injury probability (Table C.1).
    pub fn weibull(self) -> (f64, f64) {
        match self {
            Subject::Male => (1.613, 2.799),
            Subject::Female => (0.959, 3.709),
        }
    }

    /// The R of 10 %, 50 % and 90 % risk of an injury (Table C.2).
    pub fn risk_levels(self) -> [f64; 3] {
        match self {
            Subject::Male => [0.72, 1.42, 2.17],
            Subject::Female => [0.52, 0.87, 1.20],
        }
    }
}

impl std::str::FromStr for Subject {
    type Err = crate::ParseError;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "male" => Ok(Subject::Male),
            "female" => Ok(Subject::Female),
            _ => Err(crate::ParseError::new("subject", s, format!("subject `{s}`: use male or female"))),
        }
    }
}

impl std::fmt::Display for Subject {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Subject::Male => "male",
            Subject::Female => "female",
        })
    }
}

/// How much of the record a day holds (t_d/t_m of Formula 4).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum DailyExposure {
    /// The record is one event (an obstacle crossing), repeated this many times a day.
    Events(f64),
    /// The record is a sample of this many seconds of driving a day.
    Seconds(f64),
}

impl DailyExposure {
    /// The eight-hour day of ISO 2631-1's A(8), s.
    pub const EIGHT_HOURS: DailyExposure = DailyExposure::Seconds(8.0 * 3600.0);

    /// t_d/t_m for a record of `record_s` seconds.
    pub fn repeats(self, record_s: f64) -> f64 {
        match self {
            DailyExposure::Events(n) => n,
            DailyExposure::Seconds(s) => s / record_s,
        }
    }

    /// The same kind of exposure with `repeats` (t_d/t_m) of a record of `record_s` seconds.
    fn with_repeats(self, repeats: f64, record_s: f64) -> Self {
        match self {
            DailyExposure::Events(_) => DailyExposure::Events(repeats),
            DailyExposure::Seconds(_) => DailyExposure::Seconds(repeats * record_s),
        }
    }
}

/// Who is exposed, for how long: the Annex C scenario. The default is the standard's worked
/// example (a male exposed from age 20 for 20 years of 120 days) with one event a day.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ShockExposure {
    /// The daily exposure to the record.
    pub daily: DailyExposure,
    /// Exposure days a year, N.
    pub days_per_year: f64,
    /// Years of exposure, n.
    pub years: u32,
    /// Age at the start of the exposure, b, years.
    pub start_age_years: f64,
    /// The subject.
    pub subject: Subject,
}

impl Default for ShockExposure {
    fn default() -> Self {
        ShockExposure {
            daily: DailyExposure::Events(1.0),
            days_per_year: 120.0,
            years: 20,
            start_age_years: 20.0,
            subject: Subject::Male,
        }
    }
}

impl ShockExposure {
    /// Checks the scenario: positive finite counts, and a spine that keeps some strength over
    /// the whole exposure (S_u − S_stat > 0).
    pub fn check(&self) -> Result<(), RideError> {
        let (repeats, field) = match self.daily {
            DailyExposure::Events(n) => (n, "events_per_day"),
            DailyExposure::Seconds(s) => (s, "daily_exposure_s"),
        };
        for (field, value) in [(field, repeats), ("days_per_year", self.days_per_year)] {
            if !(value.is_finite() && value > 0.0) {
                return Err(RideError::Exposure { field, value });
            }
        }
        if self.years == 0 {
            return Err(RideError::Exposure { field: "years", value: 0.0 });
        }
        if !(self.start_age_years.is_finite() && self.start_age_years >= 0.0) {
            return Err(RideError::Exposure { field: "start_age_years", value: self.start_age_years });
        }
        let last_age = self.start_age_years + f64::from(self.years - 1);
        if strength_margin_mpa(self.subject, last_age) <= 0.0 {
            return Err(RideError::SpineStrength { age_years: last_age });
        }
        Ok(())
    }
}

/// H(j2πf), the seat-to-spine transfer function at `frequency_hz` (Formula 1).
pub fn transfer(frequency_hz: f64) -> C64 {
    let s = C64::new(0.0, 2.0 * std::f64::consts::PI * frequency_hz);
    let pair = |(w, z): (f64, f64)| C64::new(1.0, 0.0) + s * (2.0 * z / w) + (s / w) * (s / w);
    POLES.iter().fold(pair(ZERO), |h, &p| h / pair(p))
}

/// A_z(t), the spinal response (m/s², positive compressing) to the seat's upward acceleration
/// `upward` (m/s², zero at rest) sampled at `sample_rate_hz` (Formula 2).
/// Takes rates from [`MIN_SAMPLE_RATE_HZ`] to [`MAX_SAMPLE_RATE_HZ`] and finite samples.
pub fn spinal_response(upward: &[f64], sample_rate_hz: f64) -> Result<Vec<f64>, RideError> {
    if !(sample_rate_hz.is_finite() && (MIN_SAMPLE_RATE_HZ..=MAX_SAMPLE_RATE_HZ).contains(&sample_rate_hz)) {
        return Err(RideError::SpineSampleRate { value: sample_rate_hz });
    }
    if let Some(index) = upward.iter().position(|a| !a.is_finite()) {
        return Err(RideError::SpineRecord { index });
    }
    if upward.is_empty() {
        return Ok(Vec::new());
    }
    let n = (upward.len() + (PAD_S * sample_rate_hz).ceil() as usize).next_power_of_two();
    let mut data: Vec<C64> = upward.iter().map(|&a| C64::new(a, 0.0)).collect();
    data.resize(n, C64::new(0.0, 0.0));
    // n is a power of two: the transforms cannot refuse it.
    let power_of_two = |_| RideError::SpineSampleRate { value: sample_rate_hz };
    fft(&mut data).map_err(power_of_two)?;
    // Bins k and n − k are conjugate frequencies ±k f_s/n: H there is conjugate too, so the
    // response stays real (the Nyquist bin takes H's real part).
    for k in 0..=n / 2 {
        let h = transfer(k as f64 * sample_rate_hz / n as f64);
        if k == 0 || k == n / 2 {
            data[k] *= h.re;
        } else {
            data[k] *= h;
            data[n - k] *= h.conj();
        }
    }
    ifft(&mut data).map_err(power_of_two)?;
    Ok(data[..upward.len()].iter().map(|c| c.re).collect())
}

/// The positive peaks of a response: the largest value of each run of positive samples (a run
/// is bounded by zero crossings, or by the record's ends), m/s².
pub fn positive_peaks(response: &[f64]) -> Vec<f64> {
    let mut peaks = Vec::new();
    let mut run: Option<f64> = None;
    for &a in response {
        if a > 0.0 {
            run = Some(run.map_or(a, |m| m.max(a)));
        } else if let Some(m) = run.take() {
            peaks.push(m);
        }
    }
    peaks.extend(run);
    peaks
}

/// D_z = 1.07 (Σ A_i⁶)^(1/6) of the peaks (m/s²), Formula 3.
pub fn acceleration_dose(peaks: &[f64]) -> f64 {
    DOSE_FACTOR * peaks.iter().map(|a| a.powi(6)).sum::<f64>().powf(1.0 / 6.0)
}

/// S_u,i − S_stat, the spine's strength left above its static stress at `age_years`, MPa
/// (Formula C.4 and Annex C's S_stat).
fn strength_margin_mpa(subject: Subject, age_years: f64) -> f64 {
    6.75 - subject.strength_loss_mpa_per_year() * age_years - GRAVITY_M_S2 * subject.stress_per_dose_mpa()
}

/// R of the daily compressive stress `daily_stress_mpa` (S_d) over the scenario's years
/// (Formula C.3); the scenario must pass [`ShockExposure::check`].
pub fn risk_factor(daily_stress_mpa: f64, exposure: &ShockExposure) -> f64 {
    let yearly = daily_stress_mpa * exposure.days_per_year.powf(1.0 / 6.0);
    let sum: f64 = (0..exposure.years)
        .map(|i| (yearly / strength_margin_mpa(exposure.subject, exposure.start_age_years + f64::from(i))).powi(6))
        .sum();
    sum.powf(1.0 / 6.0)
}

/// P = 1 − exp(−(R/α)^β), the probability of an injury at risk factor `r` (Formula C.5).
pub fn injury_probability(r: f64, subject: Subject) -> f64 {
    let (alpha, beta) = subject.weibull();
    1.0 - (-(r.max(0.0) / alpha).powf(beta)).exp()
}

/// The ISO 2631-5 rating of one vertical seat acceleration record.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SpinalEvaluation {
    /// The scenario rated.
    pub exposure: ShockExposure,
    /// Positive peaks of the spinal response counted in the dose.
    pub response_peaks: usize,
    /// The largest spinal response, m/s² (compressing).
    pub peak_response_m_s2: f64,
    /// D_z over the record, m/s².
    pub acceleration_dose_m_s2: f64,
    /// D_zd of the scenario's day, m/s².
    pub daily_dose_m_s2: f64,
    /// S_d = m_z D_zd, the daily compressive stress, MPa.
    pub daily_stress_mpa: f64,
    /// R over the scenario's years.
    pub risk_factor: f64,
    /// P(R), the probability of an injury, 0–1.
    pub injury_probability: f64,
    /// The daily exposure at which R reaches the 10 %, 50 % and 90 % risk levels (in the
    /// scenario's kind: events a day, or seconds a day); `None` for a record without a
    /// compressing response.
    pub daily_exposure_for_risk: [Option<DailyExposure>; 3],
}

impl SpinalEvaluation {
    /// Which Table C.2 band R falls in: "below 10 %", "10-50 %", "50-90 %" or "above 90 %".
    pub fn risk_band(&self) -> &'static str {
        let [r10, r50, r90] = self.exposure.subject.risk_levels();
        match self.risk_factor {
            r if r < r10 => "below 10 %",
            r if r < r50 => "10-50 %",
            r if r < r90 => "50-90 %",
            _ => "above 90 %",
        }
    }
}

/// Rates the seat's vertical acceleration `downward` (m/s², trackride's sign: positive down,
/// about static equilibrium) sampled at `sample_rate_hz` (at least [`MIN_SAMPLE_RATE_HZ`];
/// above [`MAX_SAMPLE_RATE_HZ`] averaged down to it) for `exposure`.
pub fn evaluate_spine(
    downward: &[f64],
    sample_rate_hz: f64,
    exposure: &ShockExposure,
) -> Result<SpinalEvaluation, RideError> {
    exposure.check()?;
    if downward.is_empty() {
        return Err(RideError::SpineRecord { index: 0 });
    }
    let group = if sample_rate_hz > MAX_SAMPLE_RATE_HZ { (sample_rate_hz / MAX_SAMPLE_RATE_HZ).ceil() } else { 1.0 };
    let upward: Vec<f64> = downward.chunks(group as usize).map(|c| -c.iter().sum::<f64>() / c.len() as f64).collect();
    let response = spinal_response(&upward, sample_rate_hz / group)?;
    let largest = response.iter().fold(0.0_f64, |m, a| m.max(a.abs()));
    let mut peaks = positive_peaks(&response);
    peaks.retain(|&p| p > PEAK_FLOOR * largest);
    let record_s = downward.len() as f64 / sample_rate_hz;
    let repeats = exposure.daily.repeats(record_s);
    let dose = acceleration_dose(&peaks);
    let daily_dose = dose * repeats.powf(1.0 / 6.0);
    let daily_stress = exposure.subject.stress_per_dose_mpa() * daily_dose;
    let r = risk_factor(daily_stress, exposure);
    let results = [
        ("acceleration dose", dose),
        ("daily dose", daily_dose),
        ("daily compressive stress", daily_stress),
        ("risk factor", r),
    ];
    if let Some(&(what, _)) = results.iter().find(|(_, v)| !v.is_finite()) {
        return Err(RideError::SpineOverflow { what, peak_m_s2: largest, repeats });
    }
    // R grows as the sixth root of the repeats: the repeats of level R_p are (R_p/R)⁶ times these.
    let for_risk = exposure
        .subject
        .risk_levels()
        .map(|level| (r > 0.0).then(|| exposure.daily.with_repeats(repeats * (level / r).powi(6), record_s)));
    Ok(SpinalEvaluation {
        exposure: *exposure,
        response_peaks: peaks.len(),
        peak_response_m_s2: peaks.iter().fold(0.0_f64, |m, &a| m.max(a)),
        acceleration_dose_m_s2: dose,
        daily_dose_m_s2: daily_dose,
        daily_stress_mpa: daily_stress,
        risk_factor: r,
        injury_probability: injury_probability(r, exposure.subject),
        daily_exposure_for_risk: for_risk,
    })
}
