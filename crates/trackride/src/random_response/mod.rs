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
//!   element's coefficient E\[F v\]/E\[v²\] for the total rms of its relative velocity over the
//!   whole band, iterated to convergence. The physically consistent reading: it agrees with
//!   direct integration over a synthesized terrain (Monte Carlo) to 2 %.

use crate::frequency::linearize::{LinearizationOptions, Linearizer, Start};
use crate::frequency::{self, C64, InputPattern};
use crate::model::{LinearDamping, RideModel};
use crate::numbers::compact;
use crate::speed::Speed;
use crate::terrain::contact::ContactModel;
use crate::terrain::spectrum::TerrainSpectrum;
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
    /// Contact length over which each road wheel's input is averaged, m (0: none): the input
    /// spectrum is filtered by sinc²(π f L/V) ([`crate::terrain::contact::contact_length_gain`]).
    pub contact_length_m: f64,
    /// How the road wheels read the terrain: point contact reads the terrain's spectrum; the
    /// envelope multiplies it by the rigid wheel's power gain
    /// ([`crate::terrain::envelope_spectrum`]); the track model's band has no frequency-domain
    /// form and is refused (run it in the time domain, [`crate::monte_carlo`]).
    #[serde(default)]
    pub contact_model: ContactModel,
}

impl Default for RandomOptions {
    /// 0.1 Hz bins to 20 Hz, the thesis's reading, default element options.
    fn default() -> Self {
        RandomOptions {
            step_hz: 0.1,
            max_hz: 20.0,
            linearization: RandomLinearization::Thesis,
            elements: LinearizationOptions::default(),
            contact_length_m: 0.0,
            contact_model: ContactModel::Point,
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
    /// A tabulated spectrum gives no terrain input in any analysed bin at this speed: its
    /// range lies entirely outside the spatial frequencies the bins need.
    #[error("{}", .0.outside_message())]
    OutsideSpectrum(SpectrumCoverage),
    /// The (linearized) frequency response cannot be solved at some bin: a failed solve,
    /// never replaced by a zero response.
    #[error(transparent)]
    Solve(#[from] crate::frequency::SolveError),
    /// Invalid linearization options ([`crate::frequency::linearize::LinearizationOptions::validate`]).
    #[error(transparent)]
    Linearization(#[from] crate::frequency::linearize::LinearizationError),
    /// A computed quantity is not a finite number (a spectrum or speed far beyond the
    /// physical range): refused rather than reported.
    #[error("the {what} at {} Hz is not a finite number ({}): {hint}", compact(*.frequency_hz), compact(*.value))]
    NonFinite {
        /// What (e.g. "terrain input PSD").
        what: &'static str,
        /// Bin centre, Hz.
        frequency_hz: f64,
        /// The value.
        value: f64,
        /// What to check.
        hint: &'static str,
    },
}

pub use crate::speed::{MAX_SPEED_KMH, MIN_SPEED_KMH};

/// Why the frequency domain refuses the track contact model.
pub const TRACK_WITHOUT_SPECTRUM: &str = "the band has no frequency-domain form (where it touches the terrain and \
     what it carries depend on the terrain's shape between the wheels and on the wheels' motion, not on the terrain's \
     spectrum under the wheels): run it over synthesized terrain in the time domain (monte-carlo --contact-model \
     track), or use the envelope here";

/// The power gain of the contact model on the wheels' input spectrum in each bin: 1 for point
/// contact; the rigid wheel's envelope gain for the envelope, for wheels of one diameter; an
/// error for the track model, whose band has no frequency-domain form.
fn envelope_gain(
    model: &RideModel,
    spectrum: &TerrainSpectrum,
    speed_m_per_s: f64,
    frequencies: &[f64],
    options: &RandomOptions,
) -> Result<Vec<f64>, RandomError> {
    let invalid = |reason: String| RandomError::Invalid { option: "contact model", reason };
    match options.contact_model {
        ContactModel::Point => Ok(vec![1.0; frequencies.len()]),
        ContactModel::Track => Err(invalid(TRACK_WITHOUT_SPECTRUM.into())),
        ContactModel::Envelope => {
            let radius_m = common_wheel_radius(model).map_err(invalid)?;
            crate::terrain::envelope_spectrum::envelope_power_gain(
                spectrum,
                radius_m,
                speed_m_per_s,
                frequencies,
                options.step_hz,
            )
            .map_err(|e| invalid(format!("the envelope's power gain: {e}")))
        }
    }
}

/// The road wheels' one radius (m): the frequency domain's envelope needs every station's
/// `wheel_diameter_m`, all alike (one envelope read at every wheel keeps the input of rank one).
pub(crate) fn common_wheel_radius(model: &RideModel) -> Result<f64, String> {
    let stations = &model.vehicle().stations;
    let mut diameters = stations.iter().enumerate().map(|(k, s)| {
        s.wheel_diameter_m.ok_or_else(|| {
            format!("the envelope needs each road wheel's diameter: stations[{}].wheel_diameter_m is not given", k + 1)
        })
    });
    let first = diameters.next().transpose()?.unwrap_or(0.0);
    for (k, d) in diameters.enumerate() {
        let d = d?;
        if (d - first).abs() > 1e-9 * first.abs().max(1.0) {
            return Err(format!(
                "the frequency domain's envelope needs road wheels of one diameter: stations[1].wheel_diameter_m = {} m, stations[{}].wheel_diameter_m = {} m (run them in the time domain: monte-carlo)",
                compact(first),
                k + 2,
                compact(d)
            ));
        }
    }
    Ok(0.5 * first)
}

/// Which of an analysis's frequency bins a tabulated spectrum gives terrain input to at one
/// speed V: the bin centre f (Hz) meets the spatial frequency n = f/V (cycles/m, eq 3.3), and a
/// table is zero outside its range.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SpectrumCoverage {
    /// Speed V, m/s.
    pub speed_m_per_s: f64,
    /// The analysed bins, lowest and highest centre, Hz.
    pub band_hz: (f64, f64),
    /// The spatial frequencies those bins need at this speed, f/V, cycles/m.
    pub needed_cpm: (f64, f64),
    /// The table's range, cycles/m.
    pub table_cpm: (f64, f64),
    /// The lowest and highest bin centre whose f/V lies in the table, Hz; `None` if none does.
    pub covered_hz: Option<(f64, f64)>,
    /// Share of the bins whose f/V lies in the table (0 to 1).
    pub covered_share: f64,
}

impl SpectrumCoverage {
    /// Whether every analysed bin lies in the table.
    pub fn is_complete(&self) -> bool {
        self.covered_share >= 1.0
    }

    /// The message of [`RandomError::OutsideSpectrum`].
    fn outside_message(&self) -> String {
        use crate::numbers::four_digits as num;
        format!(
            "the spectrum is tabulated over {}–{} cycles/m (spatial_frequency_cpm), entirely outside the {}–{} cycles/m \
             that the analysed {}–{} Hz need at {} km/h (n = f/V): it gives no terrain input (0 W). Extend the table \
             over that range, or check the unit of its frequencies (cycles/m, not rad/m or cycles/km)",
            num(self.table_cpm.0),
            num(self.table_cpm.1),
            num(self.needed_cpm.0),
            num(self.needed_cpm.1),
            num(self.band_hz.0),
            num(self.band_hz.1),
            num(Speed::from_m_per_s(self.speed_m_per_s).kmh())
        )
    }
}

/// The coverage of the bins of `options` (0.1 Hz steps from `step_hz` to `max_hz`) by
/// `spectrum` at `speed_m_per_s` (m/s); `None` for a power law, which covers every bin, or for
/// options or a speed [`random_response`] refuses.
pub fn spectrum_coverage(
    spectrum: &TerrainSpectrum,
    speed_m_per_s: f64,
    options: &RandomOptions,
) -> Option<SpectrumCoverage> {
    let (lo, hi) = spectrum.tabulated_range()?;
    let valid = speed_m_per_s.is_finite()
        && speed_m_per_s > 0.0
        && options.step_hz > 0.0
        && options.max_hz >= options.step_hz
        && options.max_hz / options.step_hz < 1e6;
    if !valid {
        return None;
    }
    let bins = frequency::grid_points(options.step_hz, options.max_hz, options.step_hz);
    let (first, last) = (*bins.first()?, *bins.last()?);
    let inside: Vec<f64> = bins.iter().copied().filter(|f| (lo..=hi).contains(&(f / speed_m_per_s))).collect();
    Some(SpectrumCoverage {
        speed_m_per_s,
        band_hz: (first, last),
        needed_cpm: (first / speed_m_per_s, last / speed_m_per_s),
        table_cpm: (lo, hi),
        covered_hz: inside.first().zip(inside.last()).map(|(a, b)| (*a, *b)),
        covered_share: inside.len() as f64 / bins.len() as f64,
    })
}

/// The response of `model` driving over `spectrum` at `speed`. A tabulated
/// spectrum that gives no input in any bin at this speed is refused
/// ([`RandomError::OutsideSpectrum`]); one that covers only some bins is computed as given (zero
/// outside the table), and [`TerrainSpectrum::coverage_warnings`] says so.
///
/// ```
/// use trackride::model::{LinearDamping, ModelKind, OutputKind, RideModel};
/// use trackride::random_response::{self, RandomLinearization, RandomOptions};
/// use trackride::{speed::Speed, terrain::spectrum::TerrainSpectrum, vehicle::Vehicle};
/// let model = RideModel::new(&Vehicle::load("m113a1")?, ModelKind::I)?;
/// let linear = RandomLinearization::Linear(LinearDamping::Nominal);
/// let options = RandomOptions { linearization: linear, ..RandomOptions::default() };
/// let pasture = TerrainSpectrum::named("pasture")?;
/// let response = random_response::random_response(&model, &pasture, Speed::from_kmh(15.0), &options)?;
/// assert_eq!(response.frequencies.len(), 200); // 0.1 Hz bins up to 20 Hz
/// // The driver's vertical acceleration PSD, (m/s²)²/Hz, one value per bin.
/// let psd = response.acceleration_psd(&model.output_row(OutputKind::DriverVertical)?);
/// assert!(psd.iter().all(|s| *s >= 0.0) && psd.iter().any(|s| *s > 0.0));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn random_response(
    model: &RideModel,
    spectrum: &TerrainSpectrum,
    speed: Speed,
    options: &RandomOptions,
) -> Result<RandomResponse, RandomError> {
    if let Err(e) = speed.checked() {
        return Err(RandomError::Invalid { option: "speed", reason: e.reason() });
    }
    let speed_m_per_s = speed.m_per_s();
    if let RandomLinearization::Harmonic { amplitude_m } = options.linearization
        && !(amplitude_m.is_finite() && amplitude_m > 0.0)
    {
        return Err(RandomError::Invalid {
            option: "harmonic amplitude",
            reason: format!("must be positive, got {} m", compact(amplitude_m)),
        });
    }
    if !crate::transient::valid_contact_length(options.contact_length_m) {
        return Err(RandomError::Invalid {
            option: "contact length",
            reason: format!(
                "must be between 0 and {} m, got {} m",
                compact(crate::transient::MAX_CONTACT_LENGTH_M),
                compact(options.contact_length_m)
            ),
        });
    }
    if !(options.step_hz > 0.0 && options.max_hz >= options.step_hz && options.max_hz / options.step_hz < 1e6) {
        return Err(RandomError::Invalid {
            option: "frequency bins",
            reason: format!("step {} Hz up to {} Hz", compact(options.step_hz), compact(options.max_hz)),
        });
    }
    if let Some(coverage) = spectrum_coverage(spectrum, speed_m_per_s, options)
        && coverage.covered_hz.is_none()
    {
        return Err(RandomError::OutsideSpectrum(coverage));
    }
    let frequencies = frequency::grid_points(options.step_hz, options.max_hz, options.step_hz);
    let gain = |f: f64| crate::terrain::contact::contact_length_gain(f, speed_m_per_s, options.contact_length_m);
    let envelope = envelope_gain(model, spectrum, speed_m_per_s, &frequencies, options)?;
    let input_psd: Vec<f64> = frequencies
        .iter()
        .zip(&envelope)
        .map(|(&f, g)| spectrum.temporal_psd(f, speed_m_per_s) * gain(f) * g)
        .collect();
    if let Some((f, s)) = frequencies.iter().zip(&input_psd).find(|(_, s)| !s.is_finite()) {
        return Err(RandomError::NonFinite {
            what: "terrain input PSD",
            frequency_hz: *f,
            value: *s,
            hint: "check the spectrum's values and the speed",
        });
    }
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
            out.responses = frequency::coordinate_responses(&lin, &frequencies, pattern)?;
            out.converged = vec![true; frequencies.len()];
        }
        RandomLinearization::Thesis | RandomLinearization::Harmonic { .. } => {
            let amplitude = |s: f64| match options.linearization {
                RandomLinearization::Harmonic { amplitude_m } => amplitude_m,
                _ => (s * options.step_hz).sqrt().max(1e-12),
            };
            let lin = Linearizer::new(model, options.elements)?;
            let start = match options.linearization {
                // One amplitude at every bin: neighbouring bins' fixed points are close, and
                // starting from them takes about half the iterations.
                RandomLinearization::Harmonic { .. } => Start::Neighbour,
                // Eq 4.59's amplitude falls by decades over the grid, and with Coulomb friction a
                // neighbour's fixed point can lead the iteration elsewhere (seen: responses 1e3
                // times the cold start's), so every bin starts cold.
                _ => Start::Cold,
            };
            let points = lin.over_bins(&frequencies, pattern, |k| amplitude(input_psd[k]), start)?;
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
            let lin = Linearizer::new(model, options.elements)?;
            let result =
                lin.statistical(&frequencies, options.step_hz, &input_psd, InputPattern::Moving { speed_m_per_s })?;
            out.converged = vec![result.converged; frequencies.len()];
            out.beyond_break = result.beyond_break;
            out.bump_contact = result.bump_contact;
            out.responses = result.responses;
        }
    }
    Ok(out)
}
