//! Steady-state response to a simultaneous harmonic input at all wheels (the thesis's Fig 4.18
//! method): run the nonlinear model at each frequency until the response repeats, and measure
//! the steady amplitude of chosen outputs.
//!
//! The run starts from the steady state of the linear model (nominal damping), so a linear
//! model is periodic from the first cycle and a nonlinear one settles much faster. It proceeds
//! in blocks of whole cycles; the amplitude of each output is the fundamental (first-harmonic)
//! amplitude over a block, and the run stops when two consecutive blocks agree to `tolerance`
//! (or at `max_duration_s`, reported as not settled).

use super::excitation::Excitation;
use super::integrate::{self, Halt, Limits, Method};
use super::stiffness::RK4_MAX_STEPS;
use super::{Motion, TransientError, diagnose, halt_error, rk4_stable_step};
use crate::frequency;
use crate::model::forces::{ForceLaws, NonlinearModel};
use crate::model::{LinearDamping, RideModel};
use crate::numeric::linalg;
use crate::numeric::parallel::*;
use crate::terrain::contact::ContactModel;
use serde::Serialize;

/// Options of a harmonic steady-state run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct HarmonicOptions {
    /// Input amplitude at every wheel, m.
    pub amplitude_m: f64,
    /// Nonlinearities included.
    pub laws: ForceLaws,
    /// Relative change of the amplitudes between consecutive blocks that counts as settled.
    pub tolerance: f64,
    /// Longest simulated time per frequency, s.
    pub max_duration_s: f64,
    /// Largest RK4 step, s (the step also divides the cycle into whole samples).
    pub max_step_s: f64,
    /// Caps on the work: a model whose stability needs a shorter step than `max_step_s` and
    /// more than [`Limits::max_steps_per_second`] steps is refused before integrating (it
    /// could not finish); the wall-clock limit applies to each frequency.
    pub limits: Limits,
    /// How the road wheels read the ground (checked: the rolling models need every wheel's
    /// `wheel_diameter_m`, the track a tracked model). The in-phase input moves the ground
    /// under every wheel as a whole: a rigid wheel on a flat ground, the mean over a contact
    /// patch of it and the taut band lying on it between the wheels all read exactly its
    /// motion, so every contact model gives point contact's response.
    pub contact_model: ContactModel,
    /// Contact length over which each road wheel's input is averaged, m (checked; the mean of
    /// a flat ground is its height, so no effect, as for `contact_model`).
    pub contact_length_m: f64,
}

impl Default for HarmonicOptions {
    /// 0.01 m, all nonlinearities with bilateral contact (the thesis's assumption), 1e-4, 60 s,
    /// 2e-4 s, the default [`Limits`].
    fn default() -> Self {
        HarmonicOptions {
            amplitude_m: 0.01,
            laws: ForceLaws::thesis(),
            tolerance: 1e-4,
            max_duration_s: 60.0,
            max_step_s: 2e-4,
            limits: Limits::default(),
            contact_model: ContactModel::Point,
            contact_length_m: 0.0,
        }
    }
}

/// Steady-state amplitudes at one frequency.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct HarmonicPoint {
    /// Input frequency, Hz.
    pub frequency_hz: f64,
    /// Fundamental amplitude of each output (its unit), over the last block.
    pub amplitude: Vec<f64>,
    /// Half the peak-to-peak excursion of each output over the last block.
    pub half_peak_to_peak: Vec<f64>,
    /// Whether consecutive blocks agreed to the tolerance.
    pub settled: bool,
    /// Simulated time, s.
    pub simulated_s: f64,
}

const SAMPLES_PER_CYCLE: usize = 64;

/// Steady-state amplitudes of the outputs `rows` (each a row over the coordinates, see
/// `RideModel::output_row`) at each frequency, in parallel over frequencies.
pub fn steady_state(
    model: &RideModel,
    rows: &[Vec<f64>],
    frequencies_hz: &[f64],
    options: &HarmonicOptions,
) -> Result<Vec<HarmonicPoint>, TransientError> {
    steady_state_with_progress(model, rows, frequencies_hz, options, &|| {})
}

/// As [`steady_state`], calling `done()` after each frequency (from worker threads).
pub fn steady_state_with_progress(
    model: &RideModel,
    rows: &[Vec<f64>],
    frequencies_hz: &[f64],
    options: &HarmonicOptions,
    done: &(dyn Fn() + Sync),
) -> Result<Vec<HarmonicPoint>, TransientError> {
    if !(options.amplitude_m.is_finite() && options.amplitude_m > 0.0) {
        return Err(TransientError::Invalid {
            option: "amplitude",
            reason: format!("must be positive, got {} m", options.amplitude_m),
        });
    }
    if !(options.tolerance.is_finite() && options.tolerance >= 0.0) {
        return Err(TransientError::Invalid {
            option: "tolerance",
            reason: format!("must be finite and not negative, got {}", options.tolerance),
        });
    }
    if !(options.max_duration_s.is_finite() && options.max_duration_s > 0.0 && options.max_duration_s <= 1e5) {
        return Err(TransientError::Invalid {
            option: "max duration",
            reason: format!("must lie in (0, 1e5] s, got {}", options.max_duration_s),
        });
    }
    if !(options.max_step_s.is_finite() && options.max_step_s > 0.0) {
        return Err(TransientError::Invalid {
            option: "max step",
            reason: format!("must be positive, got {} s", options.max_step_s),
        });
    }
    if let Some(f) = frequencies_hz.iter().find(|f| !(f.is_finite() && **f > 0.0)) {
        return Err(TransientError::Invalid { option: "frequency", reason: format!("must be positive, got {f} Hz") });
    }
    if let Some((k, row)) = rows.iter().enumerate().find(|(_, r)| r.len() != model.dof()) {
        return Err(TransientError::Invalid {
            option: "output rows",
            reason: format!("row {} has {} entries for the model's {} coordinates", k + 1, row.len(), model.dof()),
        });
    }
    super::check_contact(model, options.contact_model, options.contact_length_m)?;
    if let Some(f) = frequencies_hz.iter().find(|f| **f > MAX_FREQUENCY_HZ) {
        return Err(TransientError::Invalid {
            option: "frequency",
            reason: format!(
                "must be at most {} Hz (a block holds half a second of cycles, {} samples each), got {} Hz",
                crate::numbers::compact(MAX_FREQUENCY_HZ),
                SAMPLES_PER_CYCLE,
                crate::numbers::compact(*f)
            ),
        });
    }
    // The first block of whole cycles always runs: one longer than the allowed duration (a
    // frequency so low that two cycles take hours) would run unbounded.
    if let Some(f) = frequencies_hz.iter().find(|f| first_block_s(**f) > options.max_duration_s) {
        return Err(TransientError::Invalid {
            option: "frequency",
            reason: format!(
                "{} Hz: its first two cycles take {} s, more than the maximum duration {} s; give a higher \
                 frequency or a longer maximum duration",
                crate::numbers::compact(*f),
                crate::numbers::compact(first_block_s(*f)),
                crate::numbers::compact(options.max_duration_s)
            ),
        });
    }
    // The fixed steps of the first block of cycles, which always runs, within a transient RK4's
    // cap (a maximum step of 1e-9 s used to run for hours, with nothing to stop it).
    if let Some(f) = frequencies_hz.iter().find(|f| first_block_s(**f) / options.max_step_s > RK4_MAX_STEPS) {
        return Err(TransientError::Invalid {
            option: "max step",
            reason: format!(
                "{} s needs more than 1e8 steps for the first block of whole cycles at {} Hz ({} s)",
                crate::numbers::compact(options.max_step_s),
                crate::numbers::compact(*f),
                crate::numbers::compact(first_block_s(*f))
            ),
        });
    }
    let nonlinear = NonlinearModel::new(model, options.laws);
    let stable = rk4_stable_step(&nonlinear);
    // A step forced by stability (not asked for by `max_step_s`) so short that the run could not
    // finish: refused, naming the element that needs it.
    let forced = 0.9 * stable;
    if !(forced >= options.max_step_s || forced * options.limits.max_steps_per_second >= 1.0) {
        return Err(TransientError::TooStiff {
            step_s: forced,
            max_steps_per_second: options.limits.max_steps_per_second,
            diagnosis: Box::new(diagnose(model, &options.laws, options.max_duration_s)),
        });
    }
    let linear = model.linear(LinearDamping::Nominal);
    frequencies_hz
        .par_iter()
        .map(|&f| {
            let point = one_frequency(model, &nonlinear, &linear, rows, f, stable, options);
            done();
            point
        })
        .collect::<Vec<_>>()
        // The first failed frequency's error, whatever the order the threads finished in.
        .into_iter()
        .collect()
}

fn one_frequency(
    model: &RideModel,
    nonlinear: &NonlinearModel,
    linear: &crate::model::LinearModel,
    rows: &[Vec<f64>],
    frequency_hz: f64,
    stable_step: f64,
    options: &HarmonicOptions,
) -> Result<HarmonicPoint, TransientError> {
    let n = model.dof();
    let excitation = Excitation::Harmonic { amplitude_m: options.amplitude_m, frequency_hz };
    let motion = Motion {
        model: nonlinear,
        excitation: &excitation,
        wheels: model.station_count(),
        band: None,
        envelopes: None,
    };
    let period = 1.0 / frequency_hz;
    let sample = period / SAMPLES_PER_CYCLE as f64;
    let sub = (sample / options.max_step_s.min(0.9 * stable_step)).ceil().max(1.0);
    let dt = sample / sub;
    let cycles = block_cycles(frequency_hz);
    let block = cycles as f64 * period;
    let mut state = linear_steady_state(linear, options.amplitude_m, frequency_hz, n);
    let mut previous: Option<Vec<f64>> = None;
    let mut simulated = 0.0;
    loop {
        let Block { end, amplitude, half_pp } =
            run_block(&motion, &state, block, dt, sample, cycles, frequency_hz, rows, &options.limits)
                .map_err(|h| halt_error(h, model, &options.laws, block))?;
        simulated += block;
        state = end;
        let settled = previous.as_ref().is_some_and(|p| agree(p, &amplitude, options.tolerance));
        if settled || simulated + block > options.max_duration_s {
            return Ok(HarmonicPoint {
                frequency_hz,
                amplitude,
                half_peak_to_peak: half_pp,
                settled,
                simulated_s: simulated,
            });
        }
        previous = Some(amplitude);
    }
}

/// Highest frequency of a harmonic run, Hz: fifty times the thesis's 20 Hz, far beyond the
/// in-plane models' range (a block of half a second then holds 32,000 samples).
pub const MAX_FREQUENCY_HZ: f64 = 1000.0;

/// Whole cycles per block at `frequency_hz` (Hz): about half a second's worth, at least two.
fn block_cycles(frequency_hz: f64) -> usize {
    (0.5 * frequency_hz).ceil().max(2.0) as usize
}

/// Duration of the first block at `frequency_hz` (Hz), s.
fn first_block_s(frequency_hz: f64) -> f64 {
    block_cycles(frequency_hz) as f64 / frequency_hz
}

fn agree(a: &[f64], b: &[f64], tolerance: f64) -> bool {
    a.iter().zip(b).all(|(x, y)| (x - y).abs() <= tolerance * x.abs().max(y.abs()) + 1e-15)
}

/// Steady state of the linear model at t = 0 for ground heights A sin ωt under every wheel
/// (downward ground input y_0 = −A sin ωt = Im(−A e^{jωt})): q = Im(−A H·1 e^{jωt}).
fn linear_steady_state(linear: &crate::model::LinearModel, amplitude: f64, frequency_hz: f64, n: usize) -> Vec<f64> {
    let omega = std::f64::consts::TAU * frequency_hz;
    // Only the starting state of the integration: from rest where the linear model cannot be
    // solved (the integration, not this guess, gives the result).
    let h = frequency::in_phase_response(linear, frequency_hz).unwrap_or_else(|_| vec![linalg::C64::new(0.0, 0.0); n]);
    let mut y = vec![0.0; 2 * n];
    for j in 0..n {
        let z = h[j] * linalg::C64::new(-amplitude, 0.0);
        y[j] = z.im;
        y[n + j] = (z * linalg::C64::new(0.0, omega)).im;
    }
    y
}

/// Integrates one block of whole cycles from `state`; returns the end state and, per output,
/// the fundamental amplitude and half the peak-to-peak excursion over the block.
#[allow(clippy::too_many_arguments)]
fn run_block(
    motion: &Motion,
    state: &[f64],
    duration: f64,
    dt: f64,
    sample: f64,
    cycles: usize,
    frequency_hz: f64,
    rows: &[Vec<f64>],
    limits: &Limits,
) -> Result<Block, Halt> {
    let n = motion.model.dof();
    let count = cycles * SAMPLES_PER_CYCLE;
    let outputs: Vec<f64> = (0..=count).map(|k| k as f64 * sample).collect();
    let omega = std::f64::consts::TAU * frequency_hz;
    let mut sin_sum = vec![0.0; rows.len()];
    let mut cos_sum = vec![0.0; rows.len()];
    let mut low = vec![f64::INFINITY; rows.len()];
    let mut high = vec![f64::NEG_INFINITY; rows.len()];
    let mut end = state.to_vec();
    let mut observe = |t: f64, y: &[f64], _dy: &[f64]| {
        if t > duration - 0.5 * sample {
            end.copy_from_slice(y);
            return;
        }
        for (k, row) in rows.iter().enumerate() {
            let x = linalg::dot(row, &y[..n]);
            sin_sum[k] += x * (omega * t).sin();
            cos_sum[k] += x * (omega * t).cos();
            low[k] = low[k].min(x);
            high[k] = high[k].max(x);
        }
    };
    let schedule = integrate::Schedule { outputs: &outputs, stops: &[], limit: 1e3, dense: false };
    integrate::integrate_limited(
        motion,
        state,
        duration,
        Method::Rk4 { dt },
        &schedule,
        limits,
        &mut observe,
        &mut integrate::unmonitored,
    )?;
    let scale = 2.0 / count as f64;
    let amplitude = sin_sum.iter().zip(&cos_sum).map(|(s, c)| scale * s.hypot(*c)).collect();
    let half_pp = low.iter().zip(&high).map(|(l, h)| 0.5 * (h - l)).collect();
    Ok(Block { end, amplitude, half_pp })
}

/// What one block of cycles yields.
struct Block {
    end: Vec<f64>,
    amplitude: Vec<f64>,
    half_pp: Vec<f64>,
}
