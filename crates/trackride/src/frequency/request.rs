//! The frequency-response workflow: outputs of a linear or locally linearized model over a
//! grid of frequencies, for one input pattern at the road wheels (the thesis's
//! transmissibilities, §4.6.2, and their linearized counterparts, §4.6.1), with the options
//! checked before any work and a result ready to serialize.
//!
//! ```
//! use trackride::frequency::request::{FrequencyGrid, FrequencyRequest};
//! use trackride::model::{ModelKind, OutputKind, RideModel};
//! use trackride::vehicle::Vehicle;
//! let model = RideModel::new(&Vehicle::load("m113a1").unwrap(), ModelKind::I).unwrap();
//! let request = FrequencyRequest {
//!     outputs: vec![OutputKind::HullBounce],
//!     grid: FrequencyGrid::Frequencies(vec![1.0, 1.7, 3.0]),
//!     ..FrequencyRequest::default()
//! };
//! let response = request.run(&model).unwrap();
//! assert_eq!(response.frequencies_hz, [1.0, 1.7, 3.0]);
//! assert!(response.outputs[0].magnitude[1] > 1.0); // near the bounce resonance
//! ```

use super::linearize::{LinearizationError, LinearizationOptions, LinearizedPoint, Linearizer};
use super::{C64, InputPattern, SolveError, coordinate_responses, input_vector, low_high_peaks, output};
use crate::model::{LinearDamping, LinearModel, OutputKind, RideModel};
use crate::numbers::compact;
use crate::numeric::parallel::*;
use crate::speed::Speed;
use crate::terrain::contact::ContactModel;
use serde::{Serialize, Serializer};
use std::fmt;
use std::str::FromStr;

/// Most frequencies a request computes unless it raises [`FrequencyRequest::max_frequencies`]
/// (with the local linearization measured at 3.2 s on 2 cores and 78 MB for 100 000; 1 000 000
/// took 724 MB).
pub const DEFAULT_MAX_FREQUENCIES: usize = 100_000;

/// Most frequencies any grid may hold.
pub const MAX_FREQUENCIES: usize = 1_000_000;

/// Computing time per frequency of a linearized response of two outputs, s (measured).
const SECONDS_PER_FREQUENCY: f64 = 6.4e-5;

/// The outputs of the thesis's transmissibilities, the default of every frequency-domain and
/// harmonic request: hull bounce and pitch at the first station.
pub const TRANSMISSIBILITY_OUTPUTS: [OutputKind; 2] = [OutputKind::HullBounce, OutputKind::PitchAtFirstStation];

/// Memory per frequency of a linearized response of two outputs, bytes (measured).
const BYTES_PER_FREQUENCY: f64 = 750.0;

/// The road-wheel input of a request, before its speed is known: `in-phase`, `wheel:K` or
/// `moving` (parsed with [`FromStr`], written back with [`fmt::Display`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Input {
    /// The same input under every wheel, in phase ([`InputPattern::InPhase`]).
    InPhase,
    /// Input under one wheel only, 1-based station ([`InputPattern::Wheel`]).
    Wheel(usize),
    /// The moving vehicle's delayed inputs at [`FrequencyRequest::speed`]
    /// ([`InputPattern::Moving`]).
    Moving,
}

impl FromStr for Input {
    type Err = InputParseError;

    fn from_str(text: &str) -> Result<Self, Self::Err> {
        match text {
            "in-phase" => Ok(Input::InPhase),
            "moving" => Ok(Input::Moving),
            _ => match text.strip_prefix("wheel:").and_then(|k| k.parse::<usize>().ok()) {
                Some(k) => Ok(Input::Wheel(k)),
                None => Err(InputParseError { text: text.to_string() }),
            },
        }
    }
}

impl fmt::Display for Input {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Input::InPhase => f.write_str("in-phase"),
            Input::Wheel(k) => write!(f, "wheel:{k}"),
            Input::Moving => f.write_str("moving"),
        }
    }
}

/// A text that names no [`Input`].
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("input `{text}`: use in-phase, wheel:K or moving")]
pub struct InputParseError {
    /// The text given.
    pub text: String,
}

/// The frequencies of a request, Hz.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum FrequencyGrid {
    /// The thesis's 0.1 to 20 Hz by 0.1 Hz ([`super::thesis_grid`]).
    Thesis,
    /// These frequencies, Hz (each positive).
    Frequencies(Vec<f64>),
    /// `count` logarithmically spaced frequencies from `start_hz` to `stop_hz`
    /// ([`super::log_grid`]): 0 < start < stop, 2 ≤ count ≤ [`MAX_FREQUENCIES`].
    Log {
        /// First frequency, Hz.
        start_hz: f64,
        /// Last frequency, Hz.
        stop_hz: f64,
        /// Number of frequencies.
        count: usize,
    },
}

impl FrequencyGrid {
    /// Whether the grid is logarithmic (for a plot's axis).
    pub fn is_log(&self) -> bool {
        matches!(self, FrequencyGrid::Log { .. })
    }

    /// The frequencies, Hz, each checked to be positive and finite.
    pub fn frequencies(&self) -> Result<Vec<f64>, FrequencyRequestError> {
        let grid = match self {
            FrequencyGrid::Thesis => super::thesis_grid(),
            FrequencyGrid::Frequencies(f) => f.clone(),
            &FrequencyGrid::Log { start_hz, stop_hz, count } => super::log_grid(start_hz, stop_hz, count)
                .map_err(|_| FrequencyRequestError::LogGrid { start_hz, stop_hz, count })?,
        };
        match grid.iter().find(|f| !(f.is_finite() && **f > 0.0)) {
            Some(&frequency_hz) => Err(FrequencyRequestError::Frequency { frequency_hz }),
            None => Ok(grid),
        }
    }
}

/// How the model is made linear.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Treatment {
    /// The linear model with this damping (no friction, no bump stops).
    Linear(LinearDamping),
    /// The local equivalent linearization of the shock absorbers, friction and bump stops
    /// (eqs 4.35–4.54) at each frequency.
    Linearized(LinearizationOptions),
}

/// A frequency-response computation: what to compute, checked by [`FrequencyRequest::run`]
/// before any work.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FrequencyRequest {
    /// The outputs, each per metre of input.
    pub outputs: Vec<OutputKind>,
    /// The frequencies.
    pub grid: FrequencyGrid,
    /// The road-wheel input.
    pub input: Input,
    /// The vehicle's speed, for [`Input::Moving`] (ignored otherwise).
    pub speed: Option<Speed>,
    /// Linear model or local linearization.
    pub treatment: Treatment,
    /// Most frequencies computed: a larger grid is refused
    /// ([`FrequencyRequestError::TooManyFrequencies`]) with an estimate of its cost.
    pub max_frequencies: usize,
    /// How the road wheels read the terrain under [`Input::Moving`], whose ground is a
    /// sinusoidal profile of wavelength V/f: point contact reads it as it is; the envelope by
    /// its first harmonic ([`crate::terrain::envelope_spectrum::envelope_sinusoid_gain`], at
    /// the linearization's amplitude; 1 for the linear model, its small-amplitude limit); the
    /// track's band has no frequency-domain form and is refused. The in-phase and one-wheel
    /// inputs move the ground under a wheel as a whole, which every contact model reads alike.
    pub contact_model: ContactModel,
    /// Contact length over which each road wheel's input is averaged under [`Input::Moving`],
    /// m (0: none): the profile's amplitude is multiplied by sinc(π f L/V). No effect on the
    /// in-phase and one-wheel inputs (a ground moved as a whole).
    pub contact_length_m: f64,
}

impl Default for FrequencyRequest {
    /// The thesis's transmissibilities: hull bounce and pitch at the first station, in-phase
    /// input, the thesis grid, nominal linear damping, at most [`DEFAULT_MAX_FREQUENCIES`].
    fn default() -> Self {
        FrequencyRequest {
            outputs: TRANSMISSIBILITY_OUTPUTS.to_vec(),
            grid: FrequencyGrid::Thesis,
            input: Input::InPhase,
            speed: None,
            treatment: Treatment::Linear(LinearDamping::Nominal),
            max_frequencies: DEFAULT_MAX_FREQUENCIES,
            contact_model: ContactModel::Point,
            contact_length_m: 0.0,
        }
    }
}

/// Why a frequency response could not be computed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FrequencyRequestError {
    /// The model has no such output (a station that does not exist, an arm output of an
    /// idealized model).
    #[error(transparent)]
    Output(#[from] crate::model::OutputError),
    /// A frequency that is not positive and finite.
    #[error("frequencies must be positive, got {} Hz", compact(*.frequency_hz))]
    Frequency {
        /// The frequency, Hz.
        frequency_hz: f64,
    },
    /// A logarithmic grid whose ends are not 0 < start < stop or whose count is not 2 to
    /// [`MAX_FREQUENCIES`].
    #[error("log grid {}:{}:{count}: need 0 < start < stop and a whole count from 2 to 1000000", compact(*.start_hz), compact(*.stop_hz))]
    LogGrid {
        /// First frequency, Hz.
        start_hz: f64,
        /// Last frequency, Hz.
        stop_hz: f64,
        /// Number of frequencies.
        count: usize,
    },
    /// More frequencies than [`FrequencyRequest::max_frequencies`].
    #[error(
        "the grid has {count} frequencies, more than the {cap} allowed: estimated {:.0} s on {threads} threads and {:.0} MB",
        .estimated_s, .estimated_mb
    )]
    TooManyFrequencies {
        /// Frequencies of the grid.
        count: usize,
        /// The request's cap.
        cap: usize,
        /// Estimated computing time on `threads` threads, s.
        estimated_s: f64,
        /// Estimated memory, MB.
        estimated_mb: f64,
        /// Threads of the estimate.
        threads: usize,
    },
    /// [`Input::Moving`] without a positive speed.
    #[error("the moving input needs a positive speed")]
    MovingWithoutSpeed {
        /// The speed given, if any.
        speed: Option<Speed>,
    },
    /// The track contact model under the moving input, which has no frequency-domain form.
    #[error("the track contact model under the moving input: {}", crate::random_response::TRACK_WITHOUT_SPECTRUM)]
    TrackContact,
    /// A contact length outside 0..[`crate::transient::MAX_CONTACT_LENGTH_M`], m.
    #[error("the contact length must be between 0 and {} m, got {} m", compact(crate::transient::MAX_CONTACT_LENGTH_M), compact(*.length_m))]
    ContactLength {
        /// The length given, m.
        length_m: f64,
    },
    /// A rolling contact model without every wheel's diameter, or of wheels of several.
    #[error("the envelope contact model: {reason}")]
    WheelDiameter {
        /// Why.
        reason: String,
    },
    /// [`Input::Wheel`] of a station the model does not have.
    #[error("input wheel:{wheel}: stations are 1 to {stations}")]
    NoSuchWheel {
        /// The station asked for (1-based).
        wheel: usize,
        /// The model's stations.
        stations: usize,
    },
    /// Linearization options that cannot be used.
    #[error(transparent)]
    Linearization(#[from] LinearizationError),
    /// A matrix of the linear model holds a non-finite entry: a damping coefficient (N·s/m)
    /// or a vehicle value beyond the floating-point range.
    #[error("the {matrix} matrix of the model is not finite (a value beyond the floating-point range)")]
    NonFiniteMatrix {
        /// `mass`, `damping`, `stiffness` or `input`.
        matrix: &'static str,
        /// The damping asked for.
        damping: LinearDamping,
    },
    /// The dynamic stiffness cannot be solved at a frequency.
    #[error(transparent)]
    Solve(#[from] SolveError),
    /// A computed response is not finite: a failed solve, never reported as a number.
    #[error("the response `{output}` is not finite at {} Hz: the solve failed (an extreme parameter?)", compact(*.frequency_hz))]
    NonFiniteResponse {
        /// The output.
        output: OutputKind,
        /// The frequency, Hz.
        frequency_hz: f64,
    },
}

/// The linear model of `model` with `damping`, refused when one of its matrices holds a
/// non-finite entry ([`FrequencyRequestError::NonFiniteMatrix`]: a damping coefficient in
/// N·s/m, or a vehicle value so large that the matrices overflow the floating-point range).
pub fn finite_linear_model(model: &RideModel, damping: LinearDamping) -> Result<LinearModel, FrequencyRequestError> {
    let lin = model.linear(damping);
    let bad = |m: &crate::numeric::linalg::Matrix| m.iter().any(|x| !x.is_finite());
    let matrices =
        [("damping", &lin.damping), ("mass", &lin.mass), ("stiffness", &lin.stiffness), ("input", &lin.input)];
    match matrices.iter().find(|(_, m)| bad(m)) {
        Some((matrix, _)) => Err(FrequencyRequestError::NonFiniteMatrix { matrix, damping }),
        None => Ok(lin),
    }
}

/// Why a frequency-domain analysis (linear when `linearized` is false, else locally or
/// statistically linearized) reads the vehicle field `field` (the last key of an override)
/// otherwise than the time domain does, or `None` if it reads it as given: the linear model
/// takes the shock absorbers' C̄1 = (C1 + C3)/2 only and no friction; the linearized ones C̄1,
/// C̄2 = (C2 + C4)/2 and the break velocity vp1, never vp2 (eq 4.37).
pub fn frequency_domain_reading(field: &str, linearized: bool) -> Option<&'static str> {
    match (field, linearized) {
        ("vp2_m_per_s", _) => Some(
            "the compression break velocity vp2 is not used: the frequency domain takes the symmetric averages of eq 4.37 with vp1",
        ),
        ("c1_ns_per_m" | "c3_ns_per_m", _) => {
            Some("C1 and C3 enter only through their average C1bar = (C1 + C3)/2 (eq 4.37): the asymmetry is lost")
        }
        ("c2_ns_per_m" | "c4_ns_per_m", true) => {
            Some("C2 and C4 enter only through their average C2bar = (C2 + C4)/2 (eq 4.37)")
        }
        ("c2_ns_per_m" | "c4_ns_per_m" | "vp1_m_per_s", false) => {
            Some("the linear model uses the low-velocity slope C1bar only")
        }
        ("friction_n" | "linkage_friction_n", false) => Some("the linear model has no Coulomb friction"),
        _ => None,
    }
}

impl FrequencyRequest {
    /// The output rows of `model` ([`RideModel::output_row`]).
    fn rows(&self, model: &RideModel) -> Result<Vec<Vec<f64>>, FrequencyRequestError> {
        self.outputs.iter().map(|&k| model.output_row(k).map_err(FrequencyRequestError::from)).collect()
    }

    /// The grid's frequencies, Hz, within [`FrequencyRequest::max_frequencies`].
    pub fn frequencies(&self) -> Result<Vec<f64>, FrequencyRequestError> {
        let grid = self.grid.frequencies()?;
        check_count(grid.len(), self.max_frequencies, SECONDS_PER_FREQUENCY, BYTES_PER_FREQUENCY)?;
        Ok(grid)
    }

    /// The input pattern at the wheels of `model`.
    fn pattern(&self, model: &RideModel) -> Result<InputPattern, FrequencyRequestError> {
        match self.input {
            Input::InPhase => Ok(InputPattern::InPhase),
            Input::Wheel(k) if k == 0 || k > model.station_count() => {
                Err(FrequencyRequestError::NoSuchWheel { wheel: k, stations: model.station_count() })
            }
            Input::Wheel(k) => Ok(InputPattern::Wheel(k)),
            Input::Moving => match self.speed.map(Speed::m_per_s) {
                Some(v) if v.is_finite() && v > 0.0 => Ok(InputPattern::Moving { speed_m_per_s: v }),
                _ => Err(FrequencyRequestError::MovingWithoutSpeed { speed: self.speed }),
            },
        }
    }

    /// Computes every output's response over the grid: checks the outputs, the grid, the
    /// input and the treatment first, then solves each frequency (the linearization in
    /// parallel over frequencies); a response that is not finite is refused.
    pub fn run(&self, model: &RideModel) -> Result<FrequencyResponse, FrequencyRequestError> {
        let rows = self.rows(model)?;
        let grid = self.frequencies()?;
        let pattern = self.pattern(model)?;
        let wheels: Vec<f64> = model.contact_points()[..model.station_count()].to_vec();
        let u = |f: f64| input_vector(pattern, &wheels, f);
        let gain = self.profile_gain(model, pattern)?;
        let (responses, linearization): (Vec<Vec<C64>>, Option<Vec<LinearizationState>>) = match self.treatment {
            Treatment::Linearized(options) if let Some(gain) = &gain => {
                // Linearized for the amplitude the wheels see, the response per metre of profile.
                let lin = Linearizer::new(model, options)?;
                let points: Vec<_> = grid
                    .par_iter()
                    .map(|&f| {
                        let g = gain.at(f, options.amplitude_m);
                        let mut point = lin.at_amplitude(f, &u(f), (options.amplitude_m * g.abs()).max(1e-12))?;
                        point.response.iter_mut().for_each(|z| *z *= g);
                        Ok(point)
                    })
                    .collect::<Vec<Result<_, SolveError>>>()
                    .into_iter()
                    .collect::<Result<_, _>>()?;
                let (responses, states) = points.into_iter().map(LinearizationState::split).unzip();
                (responses, Some(states))
            }
            Treatment::Linearized(options) => {
                let points = Linearizer::new(model, options)?.over(&grid, pattern)?;
                let (responses, states) = points.into_iter().map(LinearizationState::split).unzip();
                (responses, Some(states))
            }
            Treatment::Linear(damping) => {
                let lin = finite_linear_model(model, damping)?;
                // The linear model at its small-amplitude limit: the envelope reads the profile.
                let solved = coordinate_responses(&lin, &grid, u)?
                    .into_iter()
                    .zip(&grid)
                    .map(|(q, &f)| {
                        let g = gain.as_ref().map_or(1.0, |gain| gain.at(f, 0.0));
                        q.into_iter().map(|z| z * g).collect()
                    })
                    .collect();
                (solved, None)
            }
        };
        let outputs: Vec<OutputResponse> = self
            .outputs
            .iter()
            .zip(&rows)
            .map(|(&kind, row)| OutputResponse::new(kind, responses.iter().map(|q| output(row, q)).collect()))
            .collect();
        for o in &outputs {
            if let Some(i) = o.response.iter().position(|z| !(z.re.is_finite() && z.im.is_finite())) {
                return Err(FrequencyRequestError::NonFiniteResponse { output: o.output, frequency_hz: grid[i] });
            }
        }
        let converged = match &linearization {
            Some(states) => states.iter().map(|s| s.converged).collect(),
            None => vec![true; grid.len()],
        };
        Ok(FrequencyResponse { frequencies_hz: grid, converged, outputs, linearization })
    }
}

/// How the moving input's wheels read a sinusoidal profile of wavelength V/f: its amplitude
/// averaged over the contact length and enveloped by rigid wheels of one radius.
struct ProfileGain {
    speed_m_per_s: f64,
    length_m: f64,
    radius_m: f64,
}

impl ProfileGain {
    /// The wheels' input per metre of profile at `f_hz` (Hz) for a profile of amplitude
    /// `amplitude_m` (m): sinc(π f L/V) (negative past its first zero: a phase of π) times the
    /// envelope's describing gain.
    fn at(&self, f_hz: f64, amplitude_m: f64) -> f64 {
        let v = self.speed_m_per_s;
        let averaged = crate::terrain::contact::contact_length_amplitude(f_hz, v, self.length_m);
        averaged * crate::terrain::envelope_spectrum::envelope_sinusoid_gain(amplitude_m, v / f_hz, self.radius_m)
    }
}

impl FrequencyRequest {
    /// The gain from the profile to the wheels' input under the moving input, as the contact
    /// model and length read it; `None` where the contact reads the input as it is (point
    /// contact without a contact length, the in-phase and one-wheel inputs).
    fn profile_gain(
        &self,
        model: &RideModel,
        pattern: InputPattern,
    ) -> Result<Option<ProfileGain>, FrequencyRequestError> {
        if !crate::transient::valid_contact_length(self.contact_length_m) {
            return Err(FrequencyRequestError::ContactLength { length_m: self.contact_length_m });
        }
        let InputPattern::Moving { speed_m_per_s } = pattern else { return Ok(None) };
        let radius_m = match self.contact_model {
            ContactModel::Track => return Err(FrequencyRequestError::TrackContact),
            ContactModel::Envelope => crate::random_response::common_wheel_radius(model)
                .map_err(|reason| FrequencyRequestError::WheelDiameter { reason })?,
            ContactModel::Point if self.contact_length_m == 0.0 => return Ok(None),
            ContactModel::Point => 0.0,
        };
        Ok(Some(ProfileGain { speed_m_per_s, length_m: self.contact_length_m, radius_m }))
    }
}

/// Refuses `count` frequencies beyond `cap`, with an estimate of the work (`seconds_each` of
/// computing per frequency, spread over the threads) and memory (`bytes_each`).
pub(crate) fn check_count(
    count: usize,
    cap: usize,
    seconds_each: f64,
    bytes_each: f64,
) -> Result<(), FrequencyRequestError> {
    if count <= cap {
        return Ok(());
    }
    let threads = crate::numeric::parallel::current_num_threads().max(1);
    Err(FrequencyRequestError::TooManyFrequencies {
        count,
        cap,
        estimated_s: count as f64 * seconds_each / threads as f64,
        estimated_mb: count as f64 * bytes_each / 1e6,
        threads,
    })
}

/// Writes a value by its `Display` (an [`OutputKind`] as `hull-bounce`).
pub(crate) fn display<T: fmt::Display, S: Serializer>(value: &T, serializer: S) -> Result<S::Ok, S::Error> {
    serializer.collect_str(value)
}

/// Writes each value by its `Display`.
pub(crate) fn display_each<T: fmt::Display, S: Serializer>(values: &[T], serializer: S) -> Result<S::Ok, S::Error> {
    serializer.collect_seq(values.iter().map(|v| v.to_string()))
}

/// The state of the local linearization at one frequency (a [`LinearizedPoint`] without its
/// response).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LinearizationState {
    /// Frequency, Hz.
    pub frequency_hz: f64,
    /// Whether the iteration converged.
    pub converged: bool,
    /// Iterations used.
    pub iterations: usize,
    /// Equivalent damping of each shock absorber (per side, N·s/m), front to rear.
    pub damper_coefficients: Vec<f64>,
    /// Whether each shock absorber's velocity amplitude exceeds its break velocity.
    pub beyond_break: Vec<bool>,
    /// Whether each bump stop's amplitude reaches its clearance.
    pub bump_contact: Vec<bool>,
}

impl LinearizationState {
    /// The coordinate response of `p` and its state.
    fn split(p: LinearizedPoint) -> (Vec<C64>, Self) {
        let state = LinearizationState {
            frequency_hz: p.frequency_hz,
            converged: p.converged,
            iterations: p.iterations,
            damper_coefficients: p.damper_coefficients,
            beyond_break: p.beyond_break,
            bump_contact: p.bump_contact,
        };
        (p.response, state)
    }
}

/// One output's response per metre of input over the grid.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct OutputResponse {
    /// The output (written as its name, e.g. `hull-bounce`).
    #[serde(serialize_with = "display")]
    pub output: OutputKind,
    /// Unit of the response per metre of input: `m` (m/m) or `rad` (rad/m).
    pub unit_per_m: &'static str,
    /// Complex response at each frequency (written as `re` and `im`).
    #[serde(skip)]
    pub response: Vec<C64>,
    /// Real parts of the response.
    pub re: Vec<f64>,
    /// Imaginary parts of the response.
    pub im: Vec<f64>,
    /// |response| (the transmissibility for the in-phase input).
    pub magnitude: Vec<f64>,
    /// Phase of the response, degrees.
    pub phase_deg: Vec<f64>,
}

impl OutputResponse {
    fn new(output: OutputKind, response: Vec<C64>) -> Self {
        OutputResponse {
            output,
            unit_per_m: output.unit(),
            re: response.iter().map(|z| z.re).collect(),
            im: response.iter().map(|z| z.im).collect(),
            magnitude: response.iter().map(|z| z.norm()).collect(),
            phase_deg: response.iter().map(|z| z.arg().to_degrees()).collect(),
            response,
        }
    }
}

/// The result of a [`FrequencyRequest`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FrequencyResponse {
    /// The frequencies, Hz.
    #[serde(rename = "frequency_hz")]
    pub frequencies_hz: Vec<f64>,
    /// Whether the linearization converged at each frequency (all true when linear).
    pub converged: Vec<bool>,
    /// Each output's response.
    pub outputs: Vec<OutputResponse>,
    /// The linearization's state at each frequency (`None` for the linear model).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub linearization: Option<Vec<LinearizationState>>,
}

/// Which of the thesis's two peak windows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum PeakWindow {
    /// At most [`super::LOW_BAND_TOP_HZ`]: the hull modes.
    Low,
    /// At least [`super::HIGH_BAND_BOTTOM_HZ`]: the road-wheel modes.
    High,
}

impl fmt::Display for PeakWindow {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            PeakWindow::Low => "low",
            PeakWindow::High => "high",
        })
    }
}

/// The largest local maximum of an output's magnitude in one window, `None` where the
/// window holds none (never the curve's value at the window's edge).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TransmissibilityPeak {
    /// The output.
    #[serde(serialize_with = "display")]
    pub output: OutputKind,
    /// The window.
    pub peak: PeakWindow,
    /// The magnitude at the peak (per metre of input).
    pub transmissibility: Option<f64>,
    /// The frequency of the peak, Hz.
    pub frequency_hz: Option<f64>,
}

impl FrequencyResponse {
    /// The thesis's low (≤ 6 Hz) and high (≥ 9 Hz) peaks of each output's magnitude
    /// ([`super::low_high_peaks`]), low then high for each output in turn.
    pub fn peaks(&self) -> Vec<TransmissibilityPeak> {
        self.outputs
            .iter()
            .flat_map(|o| {
                let (low, high) = low_high_peaks(&self.frequencies_hz, &o.magnitude);
                [(PeakWindow::Low, low), (PeakWindow::High, high)].map(|(peak, p)| TransmissibilityPeak {
                    output: o.output,
                    peak,
                    transmissibility: p.map(|p| p.value),
                    frequency_hz: p.map(|p| p.frequency_hz),
                })
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::ModelKind;
    use crate::vehicle::Vehicle;

    fn model_i() -> RideModel {
        RideModel::new(&Vehicle::load("m113a1").unwrap(), ModelKind::I).unwrap()
    }

    #[test]
    fn inputs_read_back_as_written() {
        for text in ["in-phase", "wheel:3", "moving"] {
            assert_eq!(text.parse::<Input>().unwrap().to_string(), text);
        }
        assert_eq!("wheel:x".parse::<Input>(), Err(InputParseError { text: "wheel:x".into() }));
    }

    #[test]
    fn the_request_refuses_what_it_cannot_compute_before_any_work() {
        let model = model_i();
        let run = |r: FrequencyRequest| r.run(&model).unwrap_err();
        let base = FrequencyRequest::default();
        let wheel = run(FrequencyRequest { input: Input::Wheel(6), ..base.clone() });
        assert_eq!(wheel, FrequencyRequestError::NoSuchWheel { wheel: 6, stations: 5 });
        let moving = run(FrequencyRequest { input: Input::Moving, ..base.clone() });
        assert_eq!(moving, FrequencyRequestError::MovingWithoutSpeed { speed: None });
        let grid = run(FrequencyRequest { grid: FrequencyGrid::Frequencies(vec![1.0, -2.0]), ..base.clone() });
        assert_eq!(grid, FrequencyRequestError::Frequency { frequency_hz: -2.0 });
        let log = run(FrequencyRequest {
            grid: FrequencyGrid::Log { start_hz: 2.0, stop_hz: 1.0, count: 5 },
            ..base.clone()
        });
        assert!(matches!(log, FrequencyRequestError::LogGrid { .. }), "{log:?}");
        let many = run(FrequencyRequest { max_frequencies: 10, ..base.clone() });
        assert!(matches!(many, FrequencyRequestError::TooManyFrequencies { count: 200, cap: 10, .. }), "{many:?}");
        let arm = run(FrequencyRequest { outputs: vec![OutputKind::ArmRotation(1)], ..base.clone() });
        assert!(
            matches!(
                arm,
                FrequencyRequestError::Output(crate::model::OutputError::LinkageOnly {
                    output: OutputKind::ArmRotation(1)
                })
            ),
            "{arm:?}"
        );
        let narrow = LinearizationOptions { friction_band_m_per_s: 1e-12, ..LinearizationOptions::default() };
        let band = run(FrequencyRequest { treatment: Treatment::Linearized(narrow), ..base.clone() });
        assert_eq!(
            band,
            FrequencyRequestError::Linearization(LinearizationError::FrictionBand { band_m_per_s: 1e-12 })
        );
        let huge = run(FrequencyRequest { treatment: Treatment::Linear(LinearDamping::Constant(1e308)), ..base });
        assert!(matches!(huge, FrequencyRequestError::NonFiniteMatrix { matrix: "damping", .. }), "{huge:?}");
    }

    #[test]
    fn the_moving_input_tends_to_the_in_phase_input_at_low_frequency() {
        // The wheelbase delays (a_1 − a_k)/V shift the phases by ω times them: nothing as ω → 0.
        let model = model_i();
        let at = |input, speed| {
            let request =
                FrequencyRequest { input, speed, grid: FrequencyGrid::Frequencies(vec![1e-4]), ..Default::default() };
            request.run(&model).unwrap().outputs[0].magnitude[0]
        };
        let moving = at(Input::Moving, Some(Speed::from_kmh(20.0)));
        let in_phase = at(Input::InPhase, None);
        assert!((moving - in_phase).abs() < 1e-5 * in_phase, "{moving} vs {in_phase}");
    }

    #[test]
    fn peaks_follow_the_outputs_low_then_high() {
        let response = FrequencyRequest::default().run(&model_i()).unwrap();
        let peaks = response.peaks();
        let order: Vec<(OutputKind, PeakWindow)> = peaks.iter().map(|p| (p.output, p.peak)).collect();
        use OutputKind::{HullBounce, PitchAtFirstStation};
        let expected = [(HullBounce, PeakWindow::Low), (HullBounce, PeakWindow::High)];
        assert_eq!(order[..2], expected);
        assert_eq!(order[2].0, PitchAtFirstStation);
        assert!(peaks[0].frequency_hz.is_some_and(|f| f <= super::super::LOW_BAND_TOP_HZ));
    }
}
