//! Nonlinear time-domain simulation (thesis §4.2.1, §4.5): direct integration of the
//! equations of motion of Models I–IV over obstacles, profiles or a harmonic input, with
//! accelerations at the hull c.g. and the driver's seat and the forces of every element.
//!
//! Channel conventions: coordinates as in [`crate::model`] (vertical positive **down**, pitch
//! nose-up); terrain heights positive up; element forces per side (one wheel unit), compression
//! positive, including the static preload where there is one.

mod band;
pub mod crossing;
pub mod excitation;
pub mod harmonic;
pub mod integrate;
pub mod request;
pub mod stiffness;

use crate::model::RideModel;
use crate::model::element::ElementKind;
use crate::model::forces::{ElementForces, ForceLaws, FrictionLaw, NonlinearModel};
use crate::numeric::linalg;
use crate::speed::Speed;
use crate::terrain::Terrain;
use crate::terrain::contact::{ContactModel, EnvelopeTable};
use excitation::Excitation;
use integrate::{Halt, Limits, Method, Monitor, OdeSystem, Schedule, Stats};
use serde::Serialize;
use std::borrow::Cow;
use stiffness::{Diagnosis, count, short};
use thiserror::Error;

/// Most samples per channel a simulation records (the record of every channel of Model IV is
/// then about 2.4 GB).
pub const MAX_SAMPLES: f64 = 5e6;

/// Longest contact length a wheel's input may be averaged over, m (a track shoe is 0.15 m, a
/// whole ground contact of an M113 track 2.7 m).
pub const MAX_CONTACT_LENGTH_M: f64 = 5.0;

/// Whether `length_m` is a contact length an analysis takes: finite, from 0 (none) to
/// [`MAX_CONTACT_LENGTH_M`], m.
pub fn valid_contact_length(length_m: f64) -> bool {
    length_m.is_finite() && (0.0..=MAX_CONTACT_LENGTH_M).contains(&length_m)
}

/// Options of a simulation.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TransientOptions {
    /// Simulated time, s.
    pub duration_s: f64,
    /// Integrator.
    pub method: Method,
    /// Interval of the recorded samples, s.
    pub output_interval_s: f64,
    /// Nonlinearities included.
    pub laws: ForceLaws,
    /// Which channels to record.
    pub record: Record,
    /// Caps on the integration's work and time (see [`Limits`]; the defaults never stop a
    /// run that can finish).
    pub limits: Limits,
    /// How the road wheels read the terrain (point contact by default, as the thesis).
    pub contact_model: ContactModel,
    /// Contact length over which each road wheel's input is averaged, m (0, the default:
    /// none; [`crate::terrain::contact::wheel_input`]).
    pub contact_length_m: f64,
    /// The adaptive integrator samples the record on its steps' dense output instead of
    /// landing on every output time ([`integrate::Schedule::dense`]; false by default: the
    /// samples are step ends). Over the thesis's 96 crossings the dense output takes 30 % fewer
    /// steps with peaks, rms and VDV as close to a 1e-10 reference as landing's (within
    /// 0.09 %), but its sampled record is pointwise some twenty times less accurate (the
    /// driver's acceleration record 2.9e-3 against 1.3e-4 relative rms error, Model I over the
    /// 20.32 cm semicircle; docs/performance.md#transient-accuracy): for summaries, not for
    /// exported histories.
    pub dense_output: bool,
}

/// Which channels a simulation records.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum Record {
    /// Every channel (coordinates, rates, accelerations, element forces, terrain).
    All,
    /// Only the hull c.g. and driver's accelerations (long runs over random terrain).
    Accelerations,
}

impl Default for TransientOptions {
    /// 6 s, adaptive (rtol 1e-6, atol 1e-9, events on), samples every 1 ms, all nonlinearities,
    /// the default [`Limits`].
    fn default() -> Self {
        TransientOptions {
            duration_s: 6.0,
            method: Method::Adaptive { rtol: 1e-6, atol: 1e-9, max_step: 0.01, events: true },
            output_interval_s: 1e-3,
            laws: ForceLaws::default(),
            record: Record::All,
            limits: Limits::default(),
            contact_model: ContactModel::Point,
            contact_length_m: 0.0,
            dense_output: false,
        }
    }
}

/// Why a simulation could not run or finish.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum TransientError {
    /// An option is impossible.
    #[error("invalid {option}: {reason}")]
    Invalid {
        /// Option name.
        option: &'static str,
        /// Why.
        reason: String,
    },
    /// The RK4 step is beyond its stability limit for this model.
    #[error(
        "RK4 step dt = {dt:.3e} s is too large: the stiffest state of this model (all bump stops and track segments engaged, steepest damper slopes) needs dt < {limit:.3e} s for stability"
    )]
    StepTooLarge {
        /// Requested step, s.
        dt: f64,
        /// Largest stable step, s.
        limit: f64,
    },
    /// The solution blew up.
    #[error("the simulation diverged at t = {time:.6} s (a state became non-finite or exceeded 1000 m or m/s)")]
    Diverged {
        /// Time, s.
        time: f64,
    },
    /// The adaptive step size collapsed below the minimum of [`Limits::min_step_relative`].
    #[error(
        "the adaptive step size collapsed below its minimum of {} s at t = {} s of {} s after {} steps ({}){diagnosis}",
        short(*min_step_s), time_text(*time), short(diagnosis.duration_s), count(*steps), step_note(*step_s)
    )]
    StepTooSmall {
        /// Time, s.
        time: f64,
        /// The step the error control asked for, s (NaN when its error estimate was not finite).
        step_s: f64,
        /// The minimum step, s.
        min_step_s: f64,
        /// Accepted steps until then.
        steps: usize,
        /// The stiffest element and what it needs.
        diagnosis: Box<Diagnosis>,
    },
    /// The adaptive integrator took more steps per simulated second than
    /// [`Limits::max_steps_per_second`]: it crawls, and would take hours.
    #[error(
        "the adaptive integrator stalled at t = {} s of {} s after {} steps: its last {} steps advanced the time by only {} s, more than the {} steps per simulated second allowed (the last {} by {} s, a mean step of {} s){diagnosis}",
        time_text(stall.time), short(diagnosis.duration_s), count(stall.steps), count(stall.window_steps),
        short(stall.window_s), count(stall.max_steps_per_second as usize), count(stall.recent_steps),
        short(stall.recent_s), short(stall.recent_s / stall.recent_steps as f64)
    )]
    TooManySteps {
        /// Where and how the integrator stalled (the integrator's [`Halt::TooManySteps`]).
        stall: integrate::Stall,
        /// The stiffest element and what it needs.
        diagnosis: Box<Diagnosis>,
    },
    /// The wall-clock limit [`Limits::max_wall_s`] was reached (the message names the stiffest
    /// element only if the model is stiff: see [`Diagnosis::if_stiff`]).
    #[error(
        "the run reached its wall-clock limit of {} s (--max-seconds) at t = {} s of {} s after {} steps{}",
        short(*limit_s), time_text(*time), short(diagnosis.duration_s), count(*steps), diagnosis.if_stiff()
    )]
    WallClock {
        /// Time, s.
        time: f64,
        /// Accepted steps until then.
        steps: usize,
        /// The limit, s.
        limit_s: f64,
        /// The stiffest element and what it needs.
        diagnosis: Box<Diagnosis>,
    },
    /// The caller's monitor stopped the run (a cancellation, e.g. Ctrl-C in Python).
    #[error("the run was interrupted at t = {} s after {} steps", time_text(*time), count(*steps))]
    Interrupted {
        /// Time, s.
        time: f64,
        /// Accepted steps until then.
        steps: usize,
    },
    /// A fixed-step run would need steps so short for stability that it could not finish
    /// (more than [`Limits::max_steps_per_second`]); refused before integrating.
    #[error(
        "the model needs integration steps below {} s to stay stable, {} steps per simulated second, more than the {} allowed{diagnosis}",
        short(*step_s), short(1.0 / step_s), count(*max_steps_per_second as usize)
    )]
    TooStiff {
        /// The step stability needs, s.
        step_s: f64,
        /// The limit, steps per simulated second.
        max_steps_per_second: f64,
        /// The stiffest element and what it needs.
        diagnosis: Box<Diagnosis>,
    },
}

impl TransientError {
    /// Whether the error is a failed solve (diverged or could not finish), not a refused input.
    pub fn is_failed_solve(&self) -> bool {
        !matches!(self, TransientError::Invalid { .. } | TransientError::StepTooLarge { .. })
    }
}

/// A time of the run, s: six decimals, or three significant digits below a millisecond.
fn time_text(t: f64) -> String {
    if t > 0.0 && t < 1e-3 { short(t) } else { format!("{t:.6}") }
}

fn step_note(step_s: f64) -> String {
    if step_s.is_finite() {
        format!("the error control asked for {} s", short(step_s))
    } else {
        "the error estimate was not finite".into()
    }
}

/// The cause of a run of `model` under `laws` over `duration_s` that could not finish (no step
/// known: see [`Diagnosis::step_taken_s`]).
pub fn diagnose(model: &RideModel, laws: &ForceLaws, duration_s: f64) -> Diagnosis {
    Diagnosis {
        duration_s,
        stiffest: stiffness::stiffest_element(model, laws),
        rk4_stable_step_s: rk4_stable_step(&NonlinearModel::new(model, *laws)),
        step_taken_s: None,
        ideal_friction: matches!(laws.friction, FrictionLaw::Ideal),
    }
}

/// The error of an integration of `model` under `laws` over `duration_s` that stopped with `halt`.
pub(crate) fn halt_error(halt: Halt, model: &RideModel, laws: &ForceLaws, duration_s: f64) -> TransientError {
    let diagnosis = |step: f64| {
        let step_taken_s = (step.is_finite() && step > 0.0).then_some(step);
        Box::new(Diagnosis { step_taken_s, ..diagnose(model, laws, duration_s) })
    };
    match halt {
        Halt::Diverged { time } => TransientError::Diverged { time },
        Halt::StepTooSmall { time, step_s, min_step_s, steps } => {
            TransientError::StepTooSmall { time, step_s, min_step_s, steps, diagnosis: diagnosis(step_s) }
        }
        Halt::TooManySteps(stall) => {
            let mean_step = stall.recent_s / stall.recent_steps as f64;
            TransientError::TooManySteps { stall, diagnosis: diagnosis(mean_step) }
        }
        Halt::Interrupted { time, steps } => TransientError::Interrupted { time, steps },
        Halt::WallClock { time, steps, limit_s, .. } => {
            TransientError::WallClock { time, steps, limit_s, diagnosis: diagnosis(f64::NAN) }
        }
    }
}

/// One recorded channel.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Channel {
    /// Name, e.g. `driver_vertical_acc_m_s2`.
    pub name: String,
    /// Unit.
    pub unit: &'static str,
    /// Samples, one per entry of `TransientResult::time`.
    pub values: Vec<f64>,
}

/// Peak and rms of a channel.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ChannelSummary {
    /// Channel name.
    pub name: String,
    /// Unit.
    pub unit: &'static str,
    /// Largest magnitude.
    pub peak: f64,
    /// Signed value at the peak.
    pub value_at_peak: f64,
    /// Time of the peak, s.
    pub time_of_peak_s: f64,
    /// Root mean square over the record.
    pub rms: f64,
}

/// A simulation's record.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TransientResult {
    /// Sample times, s.
    pub time: Vec<f64>,
    /// Channels, in a fixed order.
    pub channels: Vec<Channel>,
    /// Integrator counters.
    pub stats: Stats,
}

impl TransientResult {
    /// The channel called `name`.
    pub fn channel(&self, name: &str) -> Option<&Channel> {
        self.channels.iter().find(|c| c.name == name)
    }

    /// Peak, time of peak and rms of every channel.
    pub fn summary(&self) -> Vec<ChannelSummary> {
        self.channels
            .iter()
            .map(|c| {
                let (k, peak) = c
                    .values
                    .iter()
                    .enumerate()
                    .fold((0, 0.0_f64), |(bk, bp), (k, v)| if v.abs() > bp { (k, v.abs()) } else { (bk, bp) });
                let rms = (c.values.iter().map(|v| v * v).sum::<f64>() / c.values.len().max(1) as f64).sqrt();
                ChannelSummary {
                    name: c.name.clone(),
                    unit: c.unit,
                    peak,
                    value_at_peak: c.values.get(k).copied().unwrap_or(0.0),
                    time_of_peak_s: self.time.get(k).copied().unwrap_or(0.0),
                    rms,
                }
            })
            .collect()
    }
}

/// The equations of motion as a first-order system y = [q, q̇].
struct Motion<'a> {
    model: &'a NonlinearModel,
    excitation: &'a Excitation,
    wheels: usize,
    /// The track band (contact model `track` over a path), if any.
    band: Option<band::Band>,
    /// Each road wheel's tabulated envelope over a profile (`excitation` then reads the wheels
    /// at points and the tables replace them), if any.
    envelopes: Option<Vec<std::sync::Arc<EnvelopeTable>>>,
}

impl Motion<'_> {
    /// The terrain inputs at the contact points at time `t` (m, up positive).
    fn fill_heights(&self, t: f64, out: &mut [f64]) {
        let points = self.model.contact_points();
        self.excitation.heights(t, points, self.wheels, out);
        if let Some(tables) = &self.envelopes
            && let Some(s) = self.excitation.path_position(t)
        {
            for ((h, table), a) in out.iter_mut().zip(tables).zip(points) {
                *h = table.height(s + a);
            }
        }
    }

    /// `read` of the terrain inputs at time `t` (held on the stack: no allocation in the
    /// right-hand side and the switching functions).
    fn with_heights<R>(&self, t: f64, read: impl FnOnce(&[f64]) -> R) -> R {
        crate::model::forces::with_scratch(self.model.contact_points().len(), |heights| {
            self.fill_heights(t, heights);
            read(heights)
        })
    }

    /// Accelerations at time `t` (the band's forces with the elements'); returns the vertical
    /// force the terrain carries under the band's spans, N.
    fn accelerations(
        &self,
        t: f64,
        (q, qd): (&[f64], &[f64]),
        heights: &[f64],
        acc: &mut [f64],
        record: Option<&mut ElementForces>,
    ) -> f64 {
        let Some((band, s)) = self.band.as_ref().and_then(|b| Some((b, self.excitation.path_position(t)?))) else {
            self.model.accelerations(q, qd, heights, acc, record);
            return 0.0;
        };
        crate::model::forces::with_scratch(q.len(), |load| {
            let carried = band.add_forces(q, s, heights, load);
            self.model.accelerations_loaded(q, qd, heights, Some(load), acc, record);
            carried
        })
    }
}

impl OdeSystem for Motion<'_> {
    fn dim(&self) -> usize {
        2 * self.model.dof()
    }

    fn rhs(&self, t: f64, y: &[f64], dy: &mut [f64]) {
        let n = self.model.dof();
        dy[..n].copy_from_slice(&y[n..]);
        self.with_heights(t, |heights| {
            self.accelerations(t, y.split_at(n), heights, &mut dy[n..], None);
        });
    }

    fn switching(&self, t: f64, y: &[f64], out: &mut Vec<f64>) {
        let n = self.model.dof();
        self.with_heights(t, |heights| self.model.switching(&y[..n], &y[n..], heights, out));
    }

    fn switching_some(&self, t: f64, y: &[f64], which: &[usize], out: &mut Vec<f64>) {
        let n = self.model.dof();
        self.with_heights(t, |heights| self.model.switching_some(&y[..n], &y[n..], heights, which, out));
    }
}

/// Largest stable RK4 step for `model` under `laws`, s: 2.5 / ρ, with ρ the spectral radius of
/// the state matrix of the stiffest linear state (RK4's stability region reaches 2.78 on the
/// negative real axis and 2.83 on the imaginary axis).
pub fn rk4_stable_step(model: &NonlinearModel) -> f64 {
    let (k, c) = model.stiffest();
    let lin = crate::model::LinearModel {
        mass: model.mass().clone(),
        damping: c,
        stiffness: k,
        input: linalg::Matrix::zeros(model.dof(), 0),
    };
    let radius = crate::modal::state_matrix(&lin)
        .and_then(|a| linalg::general_eigenvalues(&a))
        .map(|ev| ev.iter().fold(0.0_f64, |m, l| m.max(l.norm())))
        .unwrap_or(f64::INFINITY);
    2.5 / radius
}

/// Simulates `model` under `excitation` from rest in static equilibrium.
///
/// ```
/// use trackride::model::{ModelKind, RideModel};
/// use trackride::terrain::Terrain;
/// use trackride::transient::{self, TransientOptions, excitation::Excitation};
/// use trackride::vehicle::Vehicle;
/// let model = RideModel::new(&Vehicle::load("m113a1")?, ModelKind::I)?;
/// // Over a 0.1 m semicircular bump at 10 km/h, the first wheel 1 m before it.
/// let bump = Terrain::Semicircle { height_m: 0.1 };
/// let excitation = Excitation::drive(bump, 10.0 / 3.6, &model.contact_points(), 1.0);
/// let options = TransientOptions { duration_s: 2.0, ..TransientOptions::default() };
/// let run = transient::simulate(&model, &excitation, &options)?;
/// let seat = run.channel("driver_vertical_acc_m_s2").expect("recorded");
/// assert_eq!(seat.values.len(), run.time.len());
/// assert!(seat.values.iter().any(|a| a.abs() > 0.1)); // m/s²: the bump is felt
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn simulate(
    model: &RideModel,
    excitation: &Excitation,
    options: &TransientOptions,
) -> Result<TransientResult, TransientError> {
    simulate_from(model, excitation, options, &vec![0.0; 2 * model.dof()])
}

/// Simulates from the state `initial` = [q, q̇] (coordinates from static equilibrium).
pub fn simulate_from(
    model: &RideModel,
    excitation: &Excitation,
    options: &TransientOptions,
    initial: &[f64],
) -> Result<TransientResult, TransientError> {
    simulate_observed(model, excitation, options, initial, &mut |_| {})
}

/// As [`simulate_from`], calling `progress(t)` with the simulated time at every recorded
/// sample (for a progress display).
pub fn simulate_observed(
    model: &RideModel,
    excitation: &Excitation,
    options: &TransientOptions,
    initial: &[f64],
    progress: &mut dyn FnMut(f64),
) -> Result<TransientResult, TransientError> {
    run(model, excitation, options, initial, progress, &mut integrate::unmonitored)
}

/// As [`simulate_from`], calling `monitor` with the [`integrate::Progress`] of the integration every
/// [`integrate::PROGRESS_EVERY`] steps (simulated time, steps, wall-clock time: for a progress
/// display; the library prints nothing).
pub fn simulate_monitored(
    model: &RideModel,
    excitation: &Excitation,
    options: &TransientOptions,
    initial: &[f64],
    monitor: &mut Monitor,
) -> Result<TransientResult, TransientError> {
    run(model, excitation, options, initial, &mut |_| {}, monitor)
}

/// The road wheels' radii (m, front to rear) for the envelope contact: half of each
/// station's `wheel_diameter_m`, which it needs.
fn wheel_radii(model: &RideModel) -> Result<Vec<f64>, TransientError> {
    let stations = &model.vehicle().stations;
    stations
        .iter()
        .enumerate()
        .map(|(k, s)| {
            s.wheel_diameter_m.map(|d| 0.5 * d).ok_or_else(|| TransientError::Invalid {
                option: "contact model",
                reason: format!(
                    "the envelope contact needs each road wheel's diameter: stations[{}].wheel_diameter_m is not given",
                    k + 1
                ),
            })
        })
        .collect()
}

/// The road wheels' envelope tables over a profile (one per distinct radius, shared), when
/// the wheels read it by their envelope without a contact length; `None` otherwise (point
/// contact, an obstacle's closed forms, a contact length's exact mean, a profile too long).
fn envelope_tables(excitation: &Excitation, contact_length_m: f64) -> Option<Vec<std::sync::Arc<EnvelopeTable>>> {
    let Excitation::Path { terrain, wheel_radii_m, .. } = excitation else { return None };
    if wheel_radii_m.is_empty() || contact_length_m > 0.0 {
        return None;
    }
    let mut built: Vec<(f64, std::sync::Arc<EnvelopeTable>)> = Vec::new();
    let mut tables = Vec::with_capacity(wheel_radii_m.len());
    for &r in wheel_radii_m {
        let table = match built.iter().find(|(radius, _)| *radius == r) {
            Some((_, table)) => table.clone(),
            None => {
                let table = std::sync::Arc::new(EnvelopeTable::new(terrain, r)?);
                built.push((r, table.clone()));
                table
            }
        };
        tables.push(table);
    }
    Some(tables)
}

/// The track band of the `track` contact model over a path (`None` for the other models and
/// for the harmonic input, which lifts every wheel together and leaves the band straight).
fn band_of(
    model: &RideModel,
    excitation: &Excitation,
    contact: ContactModel,
) -> Result<Option<band::Band>, TransientError> {
    let Excitation::Path { terrain, .. } = excitation else { return Ok(None) };
    if contact != ContactModel::Track {
        return Ok(None);
    }
    band::Band::new(model, terrain).map(Some).ok_or_else(|| no_track(model))
}

/// The error of the track contact model on a model without a track.
fn no_track(model: &RideModel) -> TransientError {
    TransientError::Invalid {
        option: "contact model",
        reason: format!(
            "the track contact model needs a tracked model (II or IV) of a vehicle with a [track] table; Model {} has no track",
            model.kind()
        ),
    }
}

/// Checks that `model` can read the terrain by `contact` averaged over `length_m` (m): a
/// contact length within 0..[`MAX_CONTACT_LENGTH_M`], every wheel's diameter for the rolling
/// models, a track for the track model.
pub(crate) fn check_contact(model: &RideModel, contact: ContactModel, length_m: f64) -> Result<(), TransientError> {
    if !valid_contact_length(length_m) {
        return Err(TransientError::Invalid {
            option: "contact length",
            reason: format!("must be between 0 and {MAX_CONTACT_LENGTH_M} m, got {length_m} m"),
        });
    }
    if contact.envelopes_wheels() {
        wheel_radii(model)?;
    }
    let tracked = model.kind().tracked() && model.vehicle().track.is_some();
    if contact == ContactModel::Track && !tracked {
        return Err(no_track(model));
    }
    Ok(())
}

fn run(
    model: &RideModel,
    excitation: &Excitation,
    options: &TransientOptions,
    initial: &[f64],
    progress: &mut dyn FnMut(f64),
    monitor: &mut Monitor,
) -> Result<TransientResult, TransientError> {
    check_options(excitation, options)?;
    check_contact(model, options.contact_model, options.contact_length_m)?;
    // The excitation as the contact model reads it: wheel radii for the rolling wheels, the
    // contact length; point contact without one reads the given excitation as it is.
    let excitation = if options.contact_model.envelopes_wheels() || options.contact_length_m > 0.0 {
        let radii = if options.contact_model.envelopes_wheels() { wheel_radii(model)? } else { Vec::new() };
        Cow::Owned(excitation.clone().with_wheel_radii(radii).with_contact_length(options.contact_length_m))
    } else {
        Cow::Borrowed(excitation)
    };
    let band = band_of(model, &excitation, options.contact_model)?;
    // The band's end spans replace the free segments' point springs (eqs 2.14–2.15).
    let laws = ForceLaws { track_segments: options.laws.track_segments && band.is_none(), ..options.laws };
    if initial.len() != 2 * model.dof() || initial.iter().any(|v| !v.is_finite()) {
        return Err(TransientError::Invalid {
            option: "initial state",
            reason: format!("needs {} finite values", 2 * model.dof()),
        });
    }
    let nonlinear = NonlinearModel::new(model, laws);
    if let Method::Rk4 { dt } = options.method {
        let limit = rk4_stable_step(&nonlinear);
        if dt > limit {
            return Err(TransientError::StepTooLarge { dt, limit });
        }
    }
    let stops = excitation.time_stops(nonlinear.contact_points(), model.station_count(), options.duration_s);
    let envelopes = envelope_tables(&excitation, options.contact_length_m);
    // With the tables in place the wheels' envelopes are read from them, not the excitation.
    let excitation = match envelopes {
        Some(_) => Cow::Owned(excitation.into_owned().with_wheel_radii(Vec::new())),
        None => excitation,
    };
    let excitation: &Excitation = &excitation;
    let motion = Motion { model: &nonlinear, excitation, wheels: model.station_count(), band, envelopes };
    let n = model.dof();
    let count = (options.duration_s / options.output_interval_s + 1e-9).floor() as usize + 1;
    let outputs: Vec<f64> = (0..count).map(|k| k as f64 * options.output_interval_s).collect();
    let probes = recorded_probes(model, options.record);
    // One vector per channel, each with room for every sample (`vec![v; k]` would clone `v`,
    // and a clone does not keep the capacity: the channels would grow by reallocation).
    let values = (0..probes.len()).map(|_| Vec::with_capacity(count)).collect();
    let mut recorder = Recorder { time: Vec::with_capacity(count), values };
    let mut forces = ElementForces::default();
    // Only the full record reads the terrain and the element forces; the accelerations are
    // the integrator's y' at the sample.
    let reads_forces = options.record == Record::All;
    let mut heights = vec![0.0; if reads_forces { nonlinear.contact_points().len() } else { 0 }];
    let mut acc = vec![0.0; n];
    let mut observe = |t: f64, y: &[f64], dy: &[f64]| {
        if reads_forces {
            motion.fill_heights(t, &mut heights);
            motion.accelerations(t, y.split_at(n), &heights, &mut acc, Some(&mut forces));
        }
        let sample = Sample { q: &y[..n], qd: &y[n..], qdd: &dy[n..], heights: &heights, forces: &forces };
        recorder.time.push(t);
        progress(t);
        for (values, probe) in recorder.values.iter_mut().zip(&probes) {
            values.push((probe.read)(&sample));
        }
    };
    let stats = integrate::integrate_limited(
        &motion,
        initial,
        options.duration_s,
        options.method,
        &Schedule { outputs: &outputs, stops: &stops, limit: 1e3, dense: options.dense_output },
        &options.limits,
        &mut observe,
        monitor,
    )
    .map_err(|h| halt_error(h, model, &options.laws, options.duration_s))?;
    let channels = probes
        .into_iter()
        .zip(recorder.values)
        .map(|(p, values)| Channel { name: p.name, unit: p.unit, values })
        .collect();
    Ok(TransientResult { time: recorder.time, channels, stats })
}

fn check_options(excitation: &Excitation, o: &TransientOptions) -> Result<(), TransientError> {
    // First: a crossing's duration is derived from the obstacle's extent, and a NaN or
    // negative one would otherwise be reported as the duration's fault.
    if let Excitation::Path { terrain, .. } = excitation {
        check_obstacle(terrain)?;
    }
    let bad = |option, reason: String| Err(TransientError::Invalid { option, reason });
    if !(o.duration_s.is_finite() && o.duration_s > 0.0) {
        return bad("duration", format!("must be positive, got {} s", o.duration_s));
    }
    if !(o.output_interval_s.is_finite() && o.output_interval_s > 0.0) {
        return bad("output interval", format!("must be positive, got {} s", o.output_interval_s));
    }
    if o.duration_s / o.output_interval_s > MAX_SAMPLES {
        return bad(
            "record",
            format!(
                "{} s of simulated time sampled every {} s is {} samples per channel, more than the {} a record may hold: shorten the duration or lengthen the output interval",
                short(o.duration_s),
                short(o.output_interval_s),
                short(o.duration_s / o.output_interval_s),
                count(MAX_SAMPLES as usize)
            ),
        );
    }
    match o.limits {
        Limits { min_step_relative, max_steps_per_second, window_steps, max_wall_s }
            if !(min_step_relative >= 0.0
                && max_steps_per_second > 0.0
                && window_steps > 0
                && max_wall_s.is_none_or(|w| w > 0.0)) =>
        {
            return bad(
                "limits",
                format!(
                    "need a minimum step >= 0, positive steps per second and window, and a positive wall-clock limit, got {:?}",
                    o.limits
                ),
            );
        }
        _ => {}
    }
    match o.method {
        Method::Rk4 { dt } if !(dt.is_finite() && dt > 0.0) => {
            return bad("dt", format!("must be positive, got {dt} s"));
        }
        Method::Rk4 { dt } if o.duration_s / dt > stiffness::RK4_MAX_STEPS => {
            return bad("dt", format!("{dt} s needs more than 1e8 steps"));
        }
        Method::Adaptive { rtol, atol, max_step, .. } => {
            if !(rtol.is_finite() && rtol > 0.0 && rtol < 1.0) {
                return bad("rtol", format!("must lie in (0, 1), got {rtol}"));
            }
            if !(atol.is_finite() && atol > 0.0) {
                return bad("atol", format!("must be positive, got {atol}"));
            }
            if !(max_step.is_finite() && max_step > 0.0) {
                return bad("max step", format!("must be positive, got {max_step} s"));
            }
        }
        _ => {}
    }
    match excitation {
        Excitation::Path { speed_m_per_s, .. } if !(speed_m_per_s.is_finite() && *speed_m_per_s > 0.0) => {
            bad("speed", format!("must be positive, got {} km/h", Speed::from_m_per_s(*speed_m_per_s).kmh()))
        }
        Excitation::Harmonic { amplitude_m, frequency_hz }
            if !(amplitude_m.is_finite() && frequency_hz.is_finite() && *frequency_hz > 0.0) =>
        {
            bad(
                "harmonic input",
                format!(
                    "amplitude {amplitude_m} m and frequency {frequency_hz} Hz must be finite, the frequency positive"
                ),
            )
        }
        _ => Ok(()),
    }
}

/// Refuses an obstacle the height function and the contact models do not take: a semicircle's
/// height is its radius, so one not positive (or NaN) would read as flat ground; a block of
/// zero height or length is flat ground too, and a negative block (a trench) is not a shape the
/// envelope and track contact models read (their breakpoints assume a bump).
fn check_obstacle(terrain: &Terrain) -> Result<(), TransientError> {
    let positive = |x: f64| x.is_finite() && x > 0.0;
    let bad = |reason: String| Err(TransientError::Invalid { option: "obstacle", reason });
    match *terrain {
        Terrain::Semicircle { height_m } if !positive(height_m) => {
            bad(format!("a semicircle's height must be positive, got {} m", crate::numbers::compact(height_m)))
        }
        Terrain::Block { height_m, length_m } if !(positive(height_m) && positive(length_m)) => bad(format!(
            "a block's height and length must be positive, got {} m high and {} m long",
            crate::numbers::compact(height_m),
            crate::numbers::compact(length_m)
        )),
        _ => Ok(()),
    }
}

struct Recorder {
    time: Vec<f64>,
    values: Vec<Vec<f64>>,
}

struct Sample<'a> {
    q: &'a [f64],
    qd: &'a [f64],
    qdd: &'a [f64],
    heights: &'a [f64],
    forces: &'a ElementForces,
}

type Reader = Box<dyn Fn(&Sample) -> f64>;

struct Probe {
    name: String,
    unit: &'static str,
    read: Reader,
}

fn probe(name: impl Into<String>, unit: &'static str, read: impl Fn(&Sample) -> f64 + 'static) -> Probe {
    Probe { name: name.into(), unit, read: Box::new(read) }
}

/// The probes a run records.
fn recorded_probes(model: &RideModel, record: Record) -> Vec<Probe> {
    let all = probes(model);
    match record {
        Record::All => all,
        Record::Accelerations => all
            .into_iter()
            .filter(|p| {
                ["y_h_acc_m_s2", "phi_h_acc_rad_s2", "driver_vertical_acc_m_s2", "driver_longitudinal_acc_m_s2"]
                    .contains(&p.name.as_str())
            })
            .collect(),
    }
}

/// Names of the channels a run of `model` with `record` writes, in order (known before the run,
/// so that a request for an unknown channel fails before integrating).
pub fn channel_names(model: &RideModel, record: Record) -> Vec<String> {
    recorded_probes(model, record).into_iter().map(|p| p.name).collect()
}

/// The recorded channels of `model`, in order.
fn probes(model: &RideModel) -> Vec<Probe> {
    let coords: Vec<(String, &'static str, &'static str, &'static str)> =
        std::iter::once(("y_h".to_string(), "m", "m/s", "m/s2"))
            .chain(std::iter::once(("phi_h".to_string(), "rad", "rad/s", "rad/s2")))
            .chain((1..=model.station_count()).map(|k| (format!("y_w{k}"), "m", "m/s", "m/s2")))
            .collect();
    let mut out = Vec::new();
    for (j, (name, u0, u1, u2)) in coords.into_iter().enumerate() {
        out.push(probe(format!("{name}_{}", unit_suffix(u0)), u0, move |s| s.q[j]));
        out.push(probe(format!("{name}_vel_{}", unit_suffix(u1)), u1, move |s| s.qd[j]));
        out.push(probe(format!("{name}_acc_{}", unit_suffix(u2)), u2, move |s| s.qdd[j]));
    }
    let (a_dr, b_dr) = (model.vehicle.driver.a_m, model.vehicle.driver.b_m);
    out.push(probe("driver_vertical_acc_m_s2", "m/s2", move |s| s.qdd[0] - a_dr * s.qdd[1]));
    out.push(probe("driver_longitudinal_acc_m_s2", "m/s2", move |s| b_dr * s.qdd[1]));
    let find = |station: usize, pick: fn(&ElementKind) -> bool| {
        model.elements.iter().position(|e| e.station == Some(station) && pick(&e.kind))
    };
    for i in 0..model.station_count() {
        let k = i + 1;
        let row = model.stations[i].suspension.deflection_row(model.dof(), i);
        out.push(probe(format!("stroke_{k}_m"), "m", move |s| linalg::dot(&row, s.q)));
        let per_side = |e: Option<usize>| move |s: &Sample| e.map_or(0.0, |e| 0.5 * s.forces.force[e]);
        let damper = find(i, |k| matches!(k, ElementKind::Damper { .. }));
        let linkage = find(i, |k| matches!(k, ElementKind::LinkageFriction { .. }));
        let bump = find(i, |k| matches!(k, ElementKind::BumpStop { .. }));
        let ground = find(i, |k| matches!(k, ElementKind::Ground { .. }));
        out.push(probe(format!("damper_force_{k}_n"), "N", per_side(damper)));
        out.push(probe(format!("friction_force_{k}_n"), "N", move |s| {
            0.5 * (damper.map_or(0.0, |e| s.forces.damper_friction[e]) + linkage.map_or(0.0, |e| s.forces.force[e]))
        }));
        out.push(probe(format!("bump_stop_force_{k}_n"), "N", per_side(bump)));
        out.push(probe(format!("bump_contact_{k}"), "1", move |s| {
            bump.map_or(0.0, |e| f64::from(u8::from(s.forces.force[e] != 0.0)))
        }));
        out.push(probe(format!("tire_force_{k}_n"), "N", per_side(ground)));
        out.push(probe(format!("wheel_contact_{k}"), "1", move |s| {
            ground.map_or(1.0, |e| f64::from(u8::from(s.forces.force[e] > 0.0)))
        }));
        out.push(probe(format!("terrain_{k}_m"), "m", move |s| s.heights[i]));
    }
    for (label, wheel) in [("leading", 0), ("trailing", model.station_count() - 1)] {
        let segment = model.elements.iter().enumerate().position(|(_, e)| {
            matches!(e.kind, ElementKind::TrackSegment { .. })
                && e.station == Some(wheel)
                && e.input == Some(model.station_count() + usize::from(label == "trailing"))
        });
        if let Some(e) = segment {
            out.push(probe(format!("track_{label}_force_n"), "N", move |s| 0.5 * s.forces.force[e]));
        }
    }
    out
}

fn unit_suffix(unit: &str) -> String {
    unit.replace('/', "_")
}
