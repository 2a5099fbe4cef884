//! Fig 4.18: the local equivalent linearization of Model IV against direct integration of the
//! nonlinear model. Under an in-phase harmonic input at every wheel, the linearized
//! transmissibility (the fixed point of eqs 4.39–4.47 at the input amplitude) is compared with
//! the steady-state fundamental amplitude of the nonlinear model integrated in time, with the
//! same nonlinearities in both (piecewise dampers, regularized Coulomb friction, bilateral
//! contact, bump stops off).

use super::error::Computing;
use super::{ThesisError, VEHICLES};
use crate::frequency::linearize::{LinearizationOptions, Linearizer};
use crate::frequency::{self, InputPattern};
use crate::model::forces::{Contact, DamperLaw, ForceLaws, FrictionLaw};
use crate::model::{ModelKind, OutputKind, RideModel};
use crate::numeric::parallel::*;
use crate::transient::harmonic::{HarmonicOptions, HarmonicPoint, steady_state};
use crate::vehicle::Vehicle;
use serde::Serialize;

/// The outputs compared: hull bounce, pitch at the first station (a_1 φ_h), the first road
/// wheel and the first arm's rotation.
pub const FIG_4_18_OUTPUTS: [OutputKind; 4] =
    [OutputKind::HullBounce, OutputKind::PitchAtFirstStation, OutputKind::WheelBounce(1), OutputKind::ArmRotation(1)];

/// The bounds the linearized hull bounce and pitch (the outputs of Fig 4.18) hold for every
/// preset over the check's grid, as fractions: (median, largest) |relative error| against the
/// direct integration. The thesis reports small errors near the bounce and pitch resonances;
/// measured here: medians below 1 %, largest errors 3.6 % (bounce) and 7.2 % (pitch) for the
/// A1 and up to 13.4 % for the A2 and A1 1/2, between the hull and wheel resonances where the
/// dampers pass their break velocity for part of each cycle.
pub const FIG_4_18_BOUNDS: (f64, f64) = (0.01, 0.14);

/// The check's grid: 0.5–20 Hz by 0.5 Hz.
const GRID_HZ: (f64, f64, f64) = (0.5, 20.0, 0.5);

/// The error of one output of one preset over the grid.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LinearizationCheckRow {
    /// Preset name.
    pub vehicle: String,
    /// The output.
    pub output: OutputKind,
    /// Median |relative error| of the linearized transmissibility (a fraction).
    pub median_error: f64,
    /// Largest |relative error| (a fraction).
    pub max_error: f64,
    /// Frequency of the largest error, Hz.
    pub frequency_of_max_hz: f64,
    /// Frequencies compared.
    pub points: usize,
    /// Frequencies at which the direct integration settled to a steady state.
    pub settled: usize,
}

impl LinearizationCheckRow {
    /// Whether the row holds [`FIG_4_18_BOUNDS`]; `None` for an output Fig 4.18 does not show
    /// (the wheel, the arm).
    pub fn within_bounds(&self) -> Option<bool> {
        matches!(self.output, OutputKind::HullBounce | OutputKind::PitchAtFirstStation)
            .then(|| self.median_error < FIG_4_18_BOUNDS.0 && self.max_error < FIG_4_18_BOUNDS.1)
    }
}

/// The two transmissibility curves of one output of one preset.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LinearizationCheckCurve {
    /// Preset name.
    pub vehicle: String,
    /// The output.
    pub output: OutputKind,
    /// (frequency Hz, linearized transmissibility, the output's unit per m of input).
    pub linearized: Vec<(f64, f64)>,
    /// (frequency Hz, steady-state fundamental amplitude of the direct integration per m of
    /// input).
    pub direct: Vec<(f64, f64)>,
}

/// The Fig 4.18 check of every preset in Model IV.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LinearizationCheck {
    /// The linearization's options (its amplitude, m, is the input amplitude of both).
    pub options: LinearizationOptions,
    /// The force laws of the direct integration.
    pub laws: ForceLaws,
    /// The frequencies compared, Hz.
    pub grid_hz: Vec<f64>,
    /// Per preset (in [`VEHICLES`] order) and output (in [`FIG_4_18_OUTPUTS`] order).
    pub rows: Vec<LinearizationCheckRow>,
    /// The curves, in the order of the rows.
    pub curves: Vec<LinearizationCheckCurve>,
}

/// The force laws of the check: the nonlinearities the linearization treats, bump stops off.
fn laws(options: &LinearizationOptions) -> ForceLaws {
    ForceLaws {
        dampers: DamperLaw::Piecewise,
        friction: FrictionLaw::Regularized { band_m_per_s: options.friction_band_m_per_s },
        bump_stops: false,
        contact: Contact::Bilateral,
        track_segments: false,
    }
}

/// Fig 4.18 for the three presets, Model IV, at the default linearization options.
pub fn linearization_check() -> Result<LinearizationCheck, ThesisError> {
    let options = LinearizationOptions::default();
    let grid = frequency::grid_points(GRID_HZ.0, GRID_HZ.1, GRID_HZ.2);
    let per_vehicle = VEHICLES
        .par_iter()
        .map(|vehicle| check_vehicle(vehicle, &options, &grid))
        .collect::<Vec<_>>()
        .into_iter()
        .collect::<Result<Vec<_>, ThesisError>>()?;
    let (mut rows, mut curves) = (Vec::new(), Vec::new());
    for (r, c) in per_vehicle {
        rows.extend(r);
        curves.extend(c);
    }
    Ok(LinearizationCheck { options, laws: laws(&options), grid_hz: grid, rows, curves })
}

/// The rows and curves of one preset.
fn check_vehicle(
    vehicle: &str,
    options: &LinearizationOptions,
    grid: &[f64],
) -> Result<(Vec<LinearizationCheckRow>, Vec<LinearizationCheckCurve>), ThesisError> {
    let case = format!("{vehicle} Model IV");
    let m = RideModel::new(&Vehicle::load(vehicle).computing(&case)?, ModelKind::IV).computing(&case)?;
    let outputs: Vec<Vec<f64>> =
        FIG_4_18_OUTPUTS.iter().map(|k| m.output_row(*k)).collect::<Result<_, _>>().computing(&case)?;
    let harmonic =
        HarmonicOptions { amplitude_m: options.amplitude_m, laws: laws(options), ..HarmonicOptions::default() };
    let direct = steady_state(&m, &outputs, grid, &harmonic).computing(&case)?;
    let lin = Linearizer::new(&m, *options).computing(&case)?;
    let n = m.station_count();
    let points: Vec<_> = grid
        .iter()
        .map(|&f| lin.at(f, &frequency::input_vector(InputPattern::InPhase, &vec![0.0; n], f)))
        .collect::<Result<_, _>>()
        .computing(&case)?;
    let (mut rows, mut curves) = (Vec::new(), Vec::new());
    for (j, (output, row)) in FIG_4_18_OUTPUTS.iter().zip(&outputs).enumerate() {
        let linearized: Vec<f64> = points.iter().map(|p| frequency::output(row, &p.response).norm()).collect();
        rows.push(error_row(vehicle, *output, &direct, &linearized, j, options.amplitude_m));
        curves.push(LinearizationCheckCurve {
            vehicle: vehicle.to_string(),
            output: *output,
            linearized: grid.iter().copied().zip(linearized.iter().copied()).collect(),
            direct: direct.iter().map(|d| (d.frequency_hz, d.amplitude[j] / options.amplitude_m)).collect(),
        });
    }
    Ok((rows, curves))
}

/// The error statistics of output `j`: the linearized transmissibility against the direct
/// integration's amplitude per unit input `amplitude_m`.
fn error_row(
    vehicle: &str,
    output: OutputKind,
    direct: &[HarmonicPoint],
    linearized: &[f64],
    j: usize,
    amplitude_m: f64,
) -> LinearizationCheckRow {
    let mut errors: Vec<(f64, f64)> = direct
        .iter()
        .zip(linearized)
        .map(|(d, lin)| {
            let a = d.amplitude[j] / amplitude_m;
            ((lin - a).abs() / a, d.frequency_hz)
        })
        .collect();
    errors.sort_by(|a, b| a.0.total_cmp(&b.0));
    let (max_error, frequency_of_max_hz) = errors.last().copied().unwrap_or((f64::NAN, f64::NAN));
    LinearizationCheckRow {
        vehicle: vehicle.to_string(),
        output,
        median_error: errors.get(errors.len() / 2).map_or(f64::NAN, |e| e.0),
        max_error,
        frequency_of_max_hz,
        points: linearized.len(),
        settled: direct.iter().filter(|d| d.settled).count(),
    }
}
