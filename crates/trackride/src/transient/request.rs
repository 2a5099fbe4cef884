//! The time-domain workflows: a run over an obstacle or a terrain profile (§4.5), the
//! steady-state amplitudes under a harmonic input at every wheel (the Fig 4.18 method), and
//! the check of the local linearization against them (§4.6), with the options checked before
//! any work and results ready to serialize.
//!
//! ```
//! use trackride::model::{ModelKind, RideModel};
//! use trackride::speed::Speed;
//! use trackride::terrain::Terrain;
//! use trackride::transient::request::TransientRequest;
//! use trackride::vehicle::Vehicle;
//! let model = RideModel::new(&Vehicle::load("m113a1").unwrap(), ModelKind::I).unwrap();
//! let request = TransientRequest {
//!     terrain: Terrain::Semicircle { height_m: 0.1 },
//!     speed: Speed::from_kmh(15.0),
//!     output_interval_s: 0.01,
//!     ..TransientRequest::default()
//! };
//! let report = request.run(&model, &mut trackride::transient::integrate::unmonitored).unwrap();
//! let bounce = report.channels.iter().find(|c| c.name == "y_h_acc_m_s2").unwrap();
//! assert!(bounce.peak > 5.0 && bounce.peak < 20.0); // m/s², over a 10 cm bump
//! ```

use super::crossing::{LEAD_IN_M, crossing_duration};
use super::excitation::Excitation;
use super::harmonic::{HarmonicOptions, HarmonicPoint, steady_state_with_progress};
use super::integrate::{Limits, Method};
use super::{Channel, ChannelSummary, MAX_SAMPLES, Record, TransientError, TransientOptions, TransientResult};
use super::{channel_names, simulate_monitored};
use crate::frequency::linearize::{BumpStopTreatment, LinearizationOptions};
use crate::frequency::request::{
    FrequencyGrid, FrequencyRequest, FrequencyRequestError, Input, TRANSMISSIBILITY_OUTPUTS, Treatment, check_count,
    display, display_each,
};
use crate::model::forces::{Contact, DamperLaw, ForceLaws, FrictionLaw};
use crate::model::{OutputKind, RideModel};
use crate::numbers::compact;
use crate::ride::criteria::{SinusoidalComfort, sinusoidal_comfort};
use crate::ride::iso2631_5::{DailyExposure, ShockExposure};
use crate::ride::record::{SeatEvaluation, evaluate_seat_exposed};
use crate::speed::{Speed, SpeedError};
use crate::terrain::Terrain;
use crate::terrain::contact::ContactModel;
use serde::Serialize;

/// Most samples per channel a [`TransientRequest`] records unless it raises
/// [`TransientRequest::max_samples`] (1000 s at the default 1 ms: about 0.5 GB in memory and
/// 1 GB of CSV for every channel of Model IV); [`MAX_SAMPLES`] is the most any record holds.
pub const DEFAULT_MAX_SAMPLES: f64 = 1e6;

/// Time simulated after the rearmost contact point has left the terrain, when a
/// [`TransientRequest`] has no duration, s.
pub const SETTLE_S: f64 = 3.0;

/// A drive over an obstacle or a profile at constant speed, from rest [`LEAD_IN_M`] before it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TransientRequest {
    /// The terrain.
    pub terrain: Terrain,
    /// The speed.
    pub speed: Speed,
    /// Simulated time, s; `None`: until the vehicle has crossed the terrain, plus [`SETTLE_S`].
    pub duration_s: Option<f64>,
    /// Integrator.
    pub method: Method,
    /// Interval of the recorded samples, s.
    pub output_interval_s: f64,
    /// Nonlinearities included.
    pub laws: ForceLaws,
    /// Caps on the integration's work and wall-clock time.
    pub limits: Limits,
    /// The channels wanted from the record ([`TransientReport::selected`]), each checked
    /// before the run; empty: every channel.
    pub channels: Vec<String>,
    /// Most samples per channel (at most [`MAX_SAMPLES`]); a longer record is refused before
    /// the run ([`TransientRequestError::RecordTooLong`]).
    pub max_samples: f64,
    /// How the road wheels read the terrain.
    pub contact_model: ContactModel,
    /// Contact length over which each road wheel's input is averaged, m (0: none).
    pub contact_length_m: f64,
    /// The ISO 2631-5 scenario the driver's spinal compression is rated for; `None`: the
    /// default [`ShockExposure`] with the terrain's daily exposure
    /// ([`TransientRequest::shock_exposure`]).
    pub shock_exposure: Option<ShockExposure>,
}

impl Default for TransientRequest {
    /// The thesis's 20.32 cm semicircle at 15 km/h until crossed, the default
    /// [`TransientOptions`] otherwise, every channel, at most [`DEFAULT_MAX_SAMPLES`].
    fn default() -> Self {
        let options = TransientOptions::default();
        TransientRequest {
            terrain: Terrain::Semicircle { height_m: 0.2032 },
            speed: Speed::from_kmh(15.0),
            duration_s: None,
            method: options.method,
            output_interval_s: options.output_interval_s,
            laws: options.laws,
            limits: options.limits,
            channels: Vec::new(),
            max_samples: DEFAULT_MAX_SAMPLES,
            contact_model: ContactModel::Point,
            contact_length_m: 0.0,
            shock_exposure: None,
        }
    }
}

/// Where the simulated time of a [`TransientRequest`] comes from.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum DurationSource {
    /// Given by the request.
    Given,
    /// The crossing: [`LEAD_IN_M`] plus the spread of the contact points plus the terrain's
    /// length, at the speed, plus [`SETTLE_S`].
    Crossing {
        /// Distance between the foremost and rearmost contact points, m.
        contact_span_m: f64,
        /// Length of the terrain, m.
        terrain_m: f64,
    },
}

/// Why a time-domain workflow could not run.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TransientRequestError {
    /// A speed no analysis takes.
    #[error(transparent)]
    Speed(#[from] SpeedError),
    /// A wall-clock limit that is not positive.
    #[error("the wall-clock limit must be positive, got {} s", compact(*.max_wall_s))]
    WallClockLimit {
        /// The limit given, s.
        max_wall_s: f64,
    },
    /// A channel the record does not have.
    #[error("unknown channel `{name}`; channels are: {}", .known.join(", "))]
    UnknownChannel {
        /// The channel asked for.
        name: String,
        /// The record's channels.
        known: Vec<String>,
    },
    /// A record longer than [`TransientRequest::max_samples`].
    #[error(
        "the record would hold {} samples per channel, more than the {} allowed: {} s sampled every {} s",
        compact(*.samples), compact(*.cap), compact(*.duration_s), compact(*.output_interval_s)
    )]
    RecordTooLong {
        /// Samples per channel.
        samples: f64,
        /// Channels recorded.
        channels: usize,
        /// Channels wanted ([`TransientRequest::channels`], or all).
        wanted: usize,
        /// The request's cap.
        cap: f64,
        /// Simulated time, s.
        duration_s: f64,
        /// Where it comes from.
        duration: DurationSource,
        /// Interval of the samples, s.
        output_interval_s: f64,
        /// The speed.
        speed: Speed,
    },
    /// The simulation refused its options or failed (diverged, could not finish).
    #[error(transparent)]
    Transient(#[from] TransientError),
    /// An ISO 2631-5 scenario that cannot be rated.
    #[error(transparent)]
    ShockExposure(#[from] crate::ride::RideError),
}

/// ISO 2631-1 and absorbed power at the driver's seat from the recorded accelerations, or why
/// they could not be evaluated (written as the evaluation, or as `{"unavailable": reason}`).
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(untagged)]
pub enum DriverSeat {
    /// The evaluation.
    Evaluated(Box<SeatEvaluation>),
    /// Why not (a sampling rate the weighting filters cannot take).
    Unavailable {
        /// The reason.
        unavailable: String,
    },
}

/// The result of a [`TransientRequest`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TransientReport {
    /// The options the simulation ran with (the duration resolved).
    pub options: TransientOptions,
    /// The record (not written when serialized: see [`TransientReport::selected`]).
    #[serde(skip)]
    pub record: TransientResult,
    /// Integrator counters.
    pub integrator_stats: super::integrate::Stats,
    /// Peak, time of peak and rms of every channel.
    pub channels: Vec<ChannelSummary>,
    /// The driver's seat.
    pub driver_seat: DriverSeat,
    /// The channels the request asked for (empty: all).
    #[serde(skip)]
    pub wanted: Vec<String>,
}

impl TransientReport {
    /// The channels the request asked for, in its order (every channel if it named none).
    pub fn selected(&self) -> Vec<&Channel> {
        if self.wanted.is_empty() {
            return self.record.channels.iter().collect();
        }
        self.wanted.iter().filter_map(|name| self.record.channel(name)).collect()
    }
}

impl TransientRequest {
    /// The ISO 2631-5 scenario: the one given, else the default [`ShockExposure`] with one
    /// crossing a day over an obstacle and [`DailyExposure::EIGHT_HOURS`] over a profile (the
    /// record a sample of the day's driving).
    pub fn shock_exposure(&self) -> ShockExposure {
        self.shock_exposure.unwrap_or_else(|| {
            let daily = match self.terrain {
                Terrain::Profile(_) => DailyExposure::EIGHT_HOURS,
                _ => DailyExposure::Events(1.0),
            };
            ShockExposure { daily, ..ShockExposure::default() }
        })
    }

    /// The simulated time for `model` (s) and where it comes from.
    pub fn duration(&self, model: &RideModel) -> (f64, DurationSource) {
        if let Some(d) = self.duration_s {
            return (d, DurationSource::Given);
        }
        let points = model.contact_points();
        let front = points.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let rear = points.iter().copied().fold(f64::INFINITY, f64::min);
        let source = DurationSource::Crossing {
            contact_span_m: front - rear,
            terrain_m: self.terrain.end() - self.terrain.start(),
        };
        (crossing_duration(model, &self.terrain, self.speed.m_per_s(), SETTLE_S), source)
    }

    /// The simulation's options for `model`, after checking the speed, the wall-clock limit,
    /// the channels wanted and the record's length.
    pub fn options(&self, model: &RideModel) -> Result<TransientOptions, TransientRequestError> {
        self.speed.checked()?;
        if let Some(max_wall_s) = self.limits.max_wall_s.filter(|s| !(s.is_finite() && *s > 0.0)) {
            return Err(TransientRequestError::WallClockLimit { max_wall_s });
        }
        self.shock_exposure().check()?;
        let (duration_s, duration) = self.duration(model);
        let options = TransientOptions {
            duration_s,
            method: self.method,
            output_interval_s: self.output_interval_s,
            laws: self.laws,
            limits: self.limits,
            record: Record::All,
            contact_model: self.contact_model,
            contact_length_m: self.contact_length_m,
            dense_output: false,
        };
        let known = channel_names(model, options.record);
        if let Some(name) = self.channels.iter().find(|n| !known.contains(n)) {
            return Err(TransientRequestError::UnknownChannel { name: name.clone(), known });
        }
        let interval = self.output_interval_s;
        let samples = duration_s / interval;
        let cap = self.max_samples.min(MAX_SAMPLES);
        if interval.is_finite() && interval > 0.0 && duration_s.is_finite() && samples > cap {
            let wanted = if self.channels.is_empty() { known.len() } else { self.channels.len() };
            return Err(TransientRequestError::RecordTooLong {
                samples,
                channels: known.len(),
                wanted,
                cap,
                duration_s,
                duration,
                output_interval_s: interval,
                speed: self.speed,
            });
        }
        Ok(options)
    }

    /// Drives `model` over the terrain from rest, calling `monitor` with the integration's
    /// [`Progress`](super::integrate::Progress) (a [`Break`](std::ops::ControlFlow::Break) interrupts it); the record, its summary and the driver's seat evaluation.
    pub fn run(
        &self,
        model: &RideModel,
        monitor: &mut crate::transient::integrate::Monitor,
    ) -> Result<TransientReport, TransientRequestError> {
        let options = self.options(model)?;
        let excitation =
            Excitation::drive(self.terrain.clone(), self.speed.m_per_s(), &model.contact_points(), LEAD_IN_M);
        let initial = vec![0.0; 2 * model.dof()];
        let record = simulate_monitored(model, &excitation, &options, &initial, monitor)?;
        let driver_seat = match seat_evaluation(&record, options.output_interval_s, &self.shock_exposure()) {
            Ok(e) => DriverSeat::Evaluated(Box::new(e)),
            Err(unavailable) => DriverSeat::Unavailable { unavailable },
        };
        Ok(TransientReport {
            options,
            integrator_stats: record.stats,
            channels: record.summary(),
            record,
            driver_seat,
            wanted: self.channels.clone(),
        })
    }
}

/// ISO 2631-1 and absorbed power at the driver's seat from the recorded accelerations sampled
/// every `interval_s` (s), or why not.
fn seat_evaluation(
    result: &TransientResult,
    interval_s: f64,
    exposure: &ShockExposure,
) -> Result<SeatEvaluation, String> {
    let values = |name: &str| result.channel(name).map(|c| c.values.as_slice()).ok_or(format!("no channel {name}"));
    let (v, h) = (values("driver_vertical_acc_m_s2")?, values("driver_longitudinal_acc_m_s2")?);
    evaluate_seat_exposed(v, h, 1.0 / interval_s, exposure).map_err(|e| e.to_string())
}

/// Why a harmonic workflow could not run.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum HarmonicRequestError {
    /// The model has no such output.
    #[error(transparent)]
    Output(#[from] crate::model::OutputError),
    /// A frequency that is not positive and finite.
    #[error("frequencies must be positive, got {} Hz", compact(*.frequency_hz))]
    Frequency {
        /// The frequency, Hz.
        frequency_hz: f64,
    },
    /// The linearized side of a [`LinearizationCheck`].
    #[error(transparent)]
    Frequencies(#[from] FrequencyRequestError),
    /// The integration refused its options or failed.
    #[error(transparent)]
    Transient(#[from] TransientError),
}

/// The rows of `outputs` in `model`.
fn rows(model: &RideModel, outputs: &[OutputKind]) -> Result<Vec<Vec<f64>>, HarmonicRequestError> {
    outputs.iter().map(|&output| model.output_row(output).map_err(HarmonicRequestError::from)).collect()
}

/// Steady-state amplitudes of the nonlinear model under h = A sin(2π f t) at every wheel, in
/// phase, at each frequency.
///
/// ```
/// use trackride::model::{ModelKind, OutputKind, RideModel};
/// use trackride::transient::request::HarmonicRequest;
/// use trackride::vehicle::Vehicle;
/// let model = RideModel::new(&Vehicle::load("m113a1").unwrap(), ModelKind::I).unwrap();
/// let request = HarmonicRequest {
///     outputs: vec![OutputKind::HullBounce],
///     frequencies_hz: vec![0.2],
///     ..HarmonicRequest::default()
/// };
/// let response = request.run(&model, &|| {}).unwrap();
/// let ratio = response.points[0].amplitude[0] / response.amplitude_m;
/// assert!((ratio - 1.0).abs() < 0.1); // far below the hull's resonance the hull follows the ground
/// ```
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct HarmonicRequest {
    /// The outputs.
    pub outputs: Vec<OutputKind>,
    /// The frequencies, Hz (each positive).
    pub frequencies_hz: Vec<f64>,
    /// Amplitude, force laws, settling tolerance and duration.
    pub options: HarmonicOptions,
    /// Also rate the driver's vertical vibration by the sinusoidal criteria of §5.2 (from its
    /// fundamental amplitude): its displacement then joins the outputs that must settle.
    pub comfort: bool,
}

impl Default for HarmonicRequest {
    /// Hull bounce and pitch at the first station, 0.5 to 20 Hz by 0.5 Hz, the default
    /// [`HarmonicOptions`], no comfort rating.
    fn default() -> Self {
        HarmonicRequest {
            outputs: TRANSMISSIBILITY_OUTPUTS.to_vec(),
            frequencies_hz: crate::frequency::response_grid(),
            options: HarmonicOptions::default(),
            comfort: false,
        }
    }
}

/// The result of a [`HarmonicRequest`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct HarmonicResponse {
    /// The input amplitude, m.
    pub amplitude_m: f64,
    /// The outputs the amplitudes of `points` follow (`driver-vertical` last with the
    /// comfort rating; written by name).
    #[serde(serialize_with = "display_each")]
    pub outputs: Vec<OutputKind>,
    /// The steady state at each frequency.
    pub points: Vec<HarmonicPoint>,
    /// The sinusoidal criteria of the driver's vertical vibration at each frequency.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub driver_vertical_comfort: Option<Vec<SinusoidalComfort>>,
}

impl HarmonicRequest {
    /// Integrates `model` at each frequency (in parallel, calling `done()` after each) until
    /// the amplitudes settle, after checking the outputs and the frequencies.
    pub fn run(&self, model: &RideModel, done: &(dyn Fn() + Sync)) -> Result<HarmonicResponse, HarmonicRequestError> {
        let mut outputs = self.outputs.clone();
        if self.comfort {
            outputs.push(OutputKind::DriverVertical);
        }
        let rows = rows(model, &outputs)?;
        if let Some(&frequency_hz) = self.frequencies_hz.iter().find(|f| !(f.is_finite() && **f > 0.0)) {
            return Err(HarmonicRequestError::Frequency { frequency_hz });
        }
        let points = steady_state_with_progress(model, &rows, &self.frequencies_hz, &self.options, done)?;
        let driver = self.outputs.len();
        let driver_vertical_comfort = self
            .comfort
            .then(|| points.iter().map(|p| sinusoidal_comfort(p.amplitude[driver], p.frequency_hz)).collect());
        Ok(HarmonicResponse { amplitude_m: self.options.amplitude_m, outputs, points, driver_vertical_comfort })
    }
}

/// Most frequencies a [`LinearizationCheck`] integrates unless it raises
/// [`LinearizationCheck::max_frequencies`] (each a nonlinear steady state of up to 60 s
/// simulated: about 0.16 s of computing).
pub const DEFAULT_MAX_CHECK_FREQUENCIES: usize = 2_000;

/// The locally linearized transmissibility next to the steady-state amplitude of the
/// nonlinear model under the same harmonic input at every wheel (the thesis's Fig 4.18): the
/// nonlinear model has the elements the linearization replaces (piecewise dampers, the
/// frictions it includes, the bump stops unless they are off), bilateral contact and no track
/// segments.
///
/// ```
/// use trackride::model::{ModelKind, RideModel};
/// use trackride::transient::request::LinearizationCheck;
/// use trackride::vehicle::Vehicle;
/// let model = RideModel::new(&Vehicle::load("m113a1").unwrap(), ModelKind::I).unwrap();
/// let check = LinearizationCheck { frequencies_hz: vec![1.5, 8.0], ..LinearizationCheck::default() };
/// let comparison = check.run(&model, &|| {}).unwrap();
/// let bounce = &comparison.outputs[0];
/// assert!(bounce.max_abs_error.unwrap() < 0.2); // within 20 % of the nonlinear model
/// ```
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LinearizationCheck {
    /// The outputs.
    pub outputs: Vec<OutputKind>,
    /// The frequencies, Hz.
    pub frequencies_hz: Vec<f64>,
    /// The linearization (its amplitude is the harmonic input's).
    pub options: LinearizationOptions,
    /// Most frequencies integrated.
    pub max_frequencies: usize,
}

impl Default for LinearizationCheck {
    /// Hull bounce and pitch at the first station, 0.5 to 20 Hz by 0.5 Hz, the default
    /// linearization, at most [`DEFAULT_MAX_CHECK_FREQUENCIES`].
    fn default() -> Self {
        LinearizationCheck {
            outputs: TRANSMISSIBILITY_OUTPUTS.to_vec(),
            frequencies_hz: crate::frequency::response_grid(),
            options: LinearizationOptions::default(),
            max_frequencies: DEFAULT_MAX_CHECK_FREQUENCIES,
        }
    }
}

/// One output of a [`LinearizationComparison`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ComparedOutput {
    /// The output.
    #[serde(serialize_with = "display")]
    pub output: OutputKind,
    /// Linearized magnitude per metre of input at each frequency.
    pub linearized: Vec<f64>,
    /// Steady-state fundamental amplitude of the nonlinear model per metre of input.
    pub direct: Vec<f64>,
    /// (linearized − direct)/direct, where the direct amplitude is positive.
    pub relative_error: Vec<Option<f64>>,
    /// Median |relative error| over the frequencies where it exists.
    pub median_abs_error: Option<f64>,
    /// Largest |relative error|.
    pub max_abs_error: Option<f64>,
}

/// The result of a [`LinearizationCheck`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LinearizationComparison {
    /// The harmonic input amplitude, m.
    pub amplitude_m: f64,
    /// The frequencies, Hz.
    pub frequencies_hz: Vec<f64>,
    /// Each output.
    pub outputs: Vec<ComparedOutput>,
    /// Whether the nonlinear run settled at each frequency.
    pub settled: Vec<bool>,
}

impl LinearizationCheck {
    /// The nonlinear model the linearization stands for.
    pub fn laws(&self) -> ForceLaws {
        ForceLaws {
            dampers: DamperLaw::Piecewise,
            friction: if self.options.damper_friction {
                FrictionLaw::Regularized { band_m_per_s: self.options.friction_band_m_per_s }
            } else {
                FrictionLaw::Off
            },
            bump_stops: self.options.bump_stops != BumpStopTreatment::Off,
            contact: Contact::Bilateral,
            track_segments: false,
        }
    }

    /// Linearizes `model` over the frequencies, then integrates it at each (in parallel,
    /// calling `done()` after each), after checking the number of frequencies and the
    /// linearized side's options.
    pub fn run(
        &self,
        model: &RideModel,
        done: &(dyn Fn() + Sync),
    ) -> Result<LinearizationComparison, HarmonicRequestError> {
        // Measured: 0.16 s of computing and 2 kB per frequency.
        check_count(self.frequencies_hz.len(), self.max_frequencies, 0.16, 2000.0)?;
        let linearized = FrequencyRequest {
            outputs: self.outputs.clone(),
            grid: FrequencyGrid::Frequencies(self.frequencies_hz.clone()),
            input: Input::InPhase,
            speed: None,
            treatment: Treatment::Linearized(self.options),
            max_frequencies: self.max_frequencies,
            ..FrequencyRequest::default()
        }
        .run(model)?;
        let rows = rows(model, &self.outputs)?;
        let harmonic =
            HarmonicOptions { amplitude_m: self.options.amplitude_m, laws: self.laws(), ..Default::default() };
        let points = steady_state_with_progress(model, &rows, &self.frequencies_hz, &harmonic, done)?;
        let outputs = linearized
            .outputs
            .iter()
            .enumerate()
            .map(|(j, o)| compare(o.output, &o.magnitude, points.iter().map(|p| p.amplitude[j] / harmonic.amplitude_m)))
            .collect();
        Ok(LinearizationComparison {
            amplitude_m: harmonic.amplitude_m,
            frequencies_hz: points.iter().map(|p| p.frequency_hz).collect(),
            outputs,
            settled: points.iter().map(|p| p.settled).collect(),
        })
    }
}

/// The linearized magnitudes of `output` against the direct amplitudes.
fn compare(output: OutputKind, linearized: &[f64], direct: impl Iterator<Item = f64>) -> ComparedOutput {
    let direct: Vec<f64> = direct.collect();
    let relative_error: Vec<Option<f64>> =
        linearized.iter().zip(&direct).map(|(lin, d)| (*d > 0.0).then(|| (lin - d) / d)).collect();
    let mut errors: Vec<f64> = relative_error.iter().flatten().map(|e| e.abs()).collect();
    errors.sort_by(f64::total_cmp);
    ComparedOutput {
        output,
        linearized: linearized.to_vec(),
        direct,
        relative_error,
        median_abs_error: errors.get(errors.len() / 2).copied(),
        max_abs_error: errors.last().copied(),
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
    fn a_record_too_long_is_refused_before_the_run_naming_its_cause() {
        let model = model_i();
        let slow = TransientRequest { speed: Speed::from_kmh(0.01), ..TransientRequest::default() };
        let err = slow.options(&model).unwrap_err();
        let TransientRequestError::RecordTooLong { samples, cap, duration, speed, .. } = err else { panic!("{err:?}") };
        assert!(samples > cap && cap == DEFAULT_MAX_SAMPLES, "{samples} {cap}");
        assert!(matches!(duration, DurationSource::Crossing { terrain_m, .. } if terrain_m > 0.0));
        assert_eq!(speed.kmh(), 0.01);
        let given = TransientRequest { duration_s: Some(2e4), ..TransientRequest::default() };
        assert!(matches!(
            given.options(&model),
            Err(TransientRequestError::RecordTooLong { duration: DurationSource::Given, .. })
        ));
    }

    #[test]
    fn unknown_channels_and_limits_are_refused() {
        let model = model_i();
        let nope = TransientRequest { channels: vec!["nope".into()], ..TransientRequest::default() };
        assert!(
            matches!(nope.options(&model), Err(TransientRequestError::UnknownChannel { name, .. }) if name == "nope")
        );
        let limits = Limits { max_wall_s: Some(0.0), ..Limits::default() };
        let unlimited = TransientRequest { limits, ..TransientRequest::default() };
        assert_eq!(unlimited.options(&model), Err(TransientRequestError::WallClockLimit { max_wall_s: 0.0 }));
    }

    #[test]
    fn the_linear_model_under_a_small_input_agrees_with_its_linearization() {
        // Without friction or bump stops the linearized dampers at a small amplitude stay on
        // their low-velocity slope: both sides are the linear model with nominal damping.
        let options = LinearizationOptions {
            amplitude_m: 1e-4,
            damper_friction: false,
            linkage_friction: false,
            ..LinearizationOptions::default()
        };
        let check = LinearizationCheck { frequencies_hz: vec![1.0, 2.0], options, ..LinearizationCheck::default() };
        let comparison = check.run(&model_i(), &|| {}).unwrap();
        for o in &comparison.outputs {
            assert!(o.max_abs_error.is_some_and(|e| e < 2e-3), "{o:?}");
        }
    }

    #[test]
    fn the_comfort_rating_adds_the_driver_as_the_last_output() {
        let request = HarmonicRequest {
            frequencies_hz: vec![2.0],
            options: HarmonicOptions { laws: ForceLaws::linear(), ..HarmonicOptions::default() },
            comfort: true,
            ..HarmonicRequest::default()
        };
        let response = request.run(&model_i(), &|| {}).unwrap();
        assert_eq!(response.outputs.last(), Some(&OutputKind::DriverVertical));
        assert_eq!(response.points[0].amplitude.len(), 3);
        assert_eq!(response.driver_vertical_comfort.map(|c| c.len()), Some(1));
        let bad = HarmonicRequest { frequencies_hz: vec![0.0], ..HarmonicRequest::default() };
        assert_eq!(bad.run(&model_i(), &|| {}), Err(HarmonicRequestError::Frequency { frequency_hz: 0.0 }));
    }
}
