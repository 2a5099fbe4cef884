//! `modes`, `frf`, `peaks`, `validate_linearization`: the linear(ized) models in the
//! frequency domain (thesis §4.2.2, §4.6).

use crate::args::{DampingArg, GridArg, Target, outputs_or_default};
use crate::convert::{Arrays, Document, to_python};
use crate::errors;
use crate::vehicle::PyVehicle;
use pyo3::prelude::*;
use trackride::frequency::linearize::{BumpStopTreatment, LinearizationOptions};
use trackride::frequency::request::{
    DEFAULT_MAX_FREQUENCIES, FrequencyGrid, FrequencyRequest, FrequencyResponse, MAX_FREQUENCIES, Treatment,
    finite_linear_model,
};
use trackride::transient::request::{DEFAULT_MAX_CHECK_FREQUENCIES, LinearizationCheck};
use trackride_report::records::ModeRecord;

/// The document of `modes`: the coordinates and each mode (as the CLI's JSON has them).
#[derive(serde::Serialize)]
struct ModesDocument {
    vehicle: String,
    model: String,
    damping: String,
    coordinates: Vec<String>,
    modes: Vec<ModeRecord>,
}

/// Undamped and damped natural frequencies and mode shapes of the linear model with
/// `damping` (`"nominal"`, `"none"` or N·s/m).
#[pyfunction]
#[pyo3(signature = (vehicle, *, model, damping = DampingArg::nominal(), linkage_reading = "physical"))]
pub fn modes(
    py: Python<'_>,
    vehicle: &Bound<'_, PyVehicle>,
    model: &str,
    damping: DampingArg,
    linkage_reading: &str,
) -> PyResult<PyObject> {
    let target = Target::build(py, vehicle.get(), model, linkage_reading, Some(false))?;
    let damping = damping.read(py)?;
    let modes = py
        .allow_threads(|| -> trackride::Result<_> {
            let linear = finite_linear_model(&target.model, damping)?;
            Ok(trackride::modal::modes(&linear)?)
        })
        .map_err(|e| errors::library(py, e))?;
    let document = ModesDocument {
        vehicle: target.name.clone(),
        model: target.kind.to_string(),
        damping: damping.label(),
        coordinates: target.model.coordinate_names(),
        modes: modes.iter().map(ModeRecord::from).collect(),
    };
    to_python(py, &document, Arrays::Numpy)
}

/// Mean seconds per call of `modes`' Rust work alone (the overrides' check, the model, the
/// linear model, the eigen-analysis; no argument reading, no conversion), over `repeat` calls:
/// the baseline of the overhead measurement (`bench/overhead.py`).
#[pyfunction]
#[pyo3(signature = (vehicle, model, repeat = 1000))]
pub fn _rust_modes_seconds(
    py: Python<'_>,
    vehicle: &Bound<'_, PyVehicle>,
    model: &str,
    repeat: usize,
) -> PyResult<f64> {
    let v = vehicle.get();
    let kind = crate::args::model_kind(py, model)?;
    let reading = trackride::model::LinkageReading::Physical;
    let started = std::time::Instant::now();
    for _ in 0..repeat.max(1) {
        let work = || -> trackride::Result<usize> {
            trackride::model::read_fields::check_read_by(v.overrides(), v.base(), kind, reading)?;
            let model = trackride::model::RideModel::with_linkage_reading(&v.vehicle, kind, reading)?;
            let linear = finite_linear_model(&model, trackride::model::LinearDamping::Nominal)?;
            Ok(std::hint::black_box(trackride::modal::modes(&linear)?).len())
        };
        work().map_err(|e| errors::library(py, e))?;
    }
    Ok(started.elapsed().as_secs_f64() / repeat.max(1) as f64)
}

/// A logarithmic grid: `"start:stop:count"` or (start, stop, count).
#[derive(Debug, Clone, FromPyObject)]
pub enum LogGridArg {
    /// `start:stop:count`.
    Text(String),
    /// (start Hz, stop Hz, count).
    Values(f64, f64, usize),
}

/// The options of the frequency-domain functions, read.
struct FrequencyOptions {
    request: FrequencyRequest,
    linearized: bool,
}

/// The local linearization's options of the arguments `amplitude` (m), `friction_band` (m/s),
/// `no_friction` and `bump_stops` (as the CLI's flags of those names).
fn linearization_options(
    py: Python<'_>,
    amplitude: f64,
    friction_band: f64,
    no_friction: bool,
    bump_stops: &str,
) -> PyResult<LinearizationOptions> {
    let bump_stops = match bump_stops {
        "off" => BumpStopTreatment::Off,
        "binary" => BumpStopTreatment::Binary,
        "describing" => BumpStopTreatment::DescribingFunction,
        other => {
            return Err(errors::bad_input(
                py,
                "bump_stops",
                format!("bump_stops `{other}`: use off, binary, describing"),
            ));
        }
    };
    Ok(LinearizationOptions {
        amplitude_m: amplitude,
        friction_band_m_per_s: friction_band,
        damper_friction: !no_friction,
        linkage_friction: !no_friction,
        bump_stops,
        ..LinearizationOptions::default()
    })
}

/// The request of `frf` and `peaks`: the local linearization when `linearization` is given,
/// the linear model with `damping` otherwise.
#[allow(clippy::too_many_arguments)]
fn frequency_options(
    py: Python<'_>,
    outputs: Vec<trackride::model::OutputKind>,
    input: &str,
    speed_kmh: Option<f64>,
    grid: Option<GridArg>,
    log_grid: Option<LogGridArg>,
    damping: DampingArg,
    linearization: Option<LinearizationOptions>,
    (contact_model, contact_length_m): (&str, f64),
    force: bool,
) -> PyResult<FrequencyOptions> {
    let contact_model = contact_model.parse().map_err(|e| errors::argument(py, "contact_model", e))?;
    let grid = match (grid, log_grid) {
        (Some(_), Some(_)) => return Err(errors::bad_input(py, "log_grid", "give grid or log_grid, not both")),
        (Some(g), None) => FrequencyGrid::Frequencies(g.read(py, "grid")?),
        (None, Some(LogGridArg::Values(start_hz, stop_hz, count))) => FrequencyGrid::Log { start_hz, stop_hz, count },
        (None, Some(LogGridArg::Text(t))) => {
            let parts: Vec<f64> = t.split(':').map(|p| p.trim().parse().unwrap_or(f64::NAN)).collect();
            match parts[..] {
                [start_hz, stop_hz, count] if count.fract() == 0.0 && (2.0..=1e6).contains(&count) => {
                    FrequencyGrid::Log { start_hz, stop_hz, count: count as usize }
                }
                _ => {
                    return Err(errors::bad_input(
                        py,
                        "log_grid",
                        format!("log_grid `{t}`: need 0 < start < stop and a whole count from 2 to 1000000"),
                    ));
                }
            }
        }
        (None, None) => FrequencyGrid::Thesis,
    };
    let linearized = linearization.is_some();
    let treatment = match linearization {
        Some(options) => Treatment::Linearized(options),
        None => Treatment::Linear(damping.read(py)?),
    };
    let request = FrequencyRequest {
        outputs,
        grid,
        input: input.parse().map_err(|e| errors::argument(py, "input", trackride::Error::Input(e)))?,
        speed: speed_kmh.map(|v| crate::args::speed(py, "speed_kmh", v)).transpose()?,
        treatment,
        max_frequencies: if force { MAX_FREQUENCIES } else { DEFAULT_MAX_FREQUENCIES },
        contact_model,
        contact_length_m,
    };
    Ok(FrequencyOptions { request, linearized })
}

/// Runs a frequency request on the vehicle's model.
fn response(
    py: Python<'_>,
    vehicle: &PyVehicle,
    model: &str,
    linkage_reading: &str,
    options: &FrequencyOptions,
) -> PyResult<(Target, FrequencyResponse)> {
    let contact = options.request.contact_model;
    let target = Target::build_with_contact(py, vehicle, model, linkage_reading, Some(options.linearized), contact)?;
    let response = py.allow_threads(|| options.request.run(&target.model));
    let response = response.map_err(|e| errors::library(py, e.into()))?;
    Ok((target, response))
}

/// Frequency response of the linear or locally linearized model: each output's complex
/// response per metre of input (re, im, magnitude, phase in degrees) over the grid.
#[pyfunction]
#[pyo3(signature = (vehicle, *, model, outputs = None, input = "in-phase", speed_kmh = None, grid = None,
    log_grid = None, damping = DampingArg::nominal(), linearize = false, amplitude = 0.0267, friction_band = 0.01,
    no_friction = false, bump_stops = "off", contact_model = "point", contact_length = 0.0,
    linkage_reading = "physical", force = false))]
#[allow(clippy::too_many_arguments)]
pub fn frf(
    py: Python<'_>,
    vehicle: &Bound<'_, PyVehicle>,
    model: &str,
    outputs: Option<&Bound<'_, PyAny>>,
    input: &str,
    speed_kmh: Option<f64>,
    grid: Option<GridArg>,
    log_grid: Option<LogGridArg>,
    damping: DampingArg,
    linearize: bool,
    amplitude: f64,
    friction_band: f64,
    no_friction: bool,
    bump_stops: &str,
    contact_model: &str,
    contact_length: f64,
    linkage_reading: &str,
    force: bool,
) -> PyResult<PyObject> {
    let outputs = outputs_or_default(py, outputs)?;
    // Read (and checked) whether used or not, as the CLI's flags are.
    let linearization = linearization_options(py, amplitude, friction_band, no_friction, bump_stops)?;
    let linearization = linearize.then_some(linearization);
    let contact = (contact_model, contact_length);
    let options =
        frequency_options(py, outputs, input, speed_kmh, grid, log_grid, damping, linearization, contact, force)?;
    let (target, response) = response(py, vehicle.get(), model, linkage_reading, &options)?;
    Ok(Document::new(py)
        .with("vehicle", &target.name)?
        .with("model", &target.kind)?
        .with("input", input)?
        .with("response", &response)?
        .finish())
}

/// The thesis's low (≤ 6 Hz) and high (≥ 9 Hz) transmissibility peaks of each output: the
/// largest local maximum in each window, `None` where the window holds none.
#[pyfunction]
#[pyo3(signature = (vehicle, *, model, outputs = None, input = "in-phase", speed_kmh = None, grid = None,
    log_grid = None, damping = DampingArg::nominal(), linearize = false, amplitude = 0.0267, friction_band = 0.01,
    no_friction = false, bump_stops = "off", contact_model = "point", contact_length = 0.0,
    linkage_reading = "physical", force = false))]
#[allow(clippy::too_many_arguments)]
pub fn peaks(
    py: Python<'_>,
    vehicle: &Bound<'_, PyVehicle>,
    model: &str,
    outputs: Option<&Bound<'_, PyAny>>,
    input: &str,
    speed_kmh: Option<f64>,
    grid: Option<GridArg>,
    log_grid: Option<LogGridArg>,
    damping: DampingArg,
    linearize: bool,
    amplitude: f64,
    friction_band: f64,
    no_friction: bool,
    bump_stops: &str,
    contact_model: &str,
    contact_length: f64,
    linkage_reading: &str,
    force: bool,
) -> PyResult<PyObject> {
    let outputs = outputs_or_default(py, outputs)?;
    // Read (and checked) whether used or not, as the CLI's flags are.
    let linearization = linearization_options(py, amplitude, friction_band, no_friction, bump_stops)?;
    let linearization = linearize.then_some(linearization);
    let contact = (contact_model, contact_length);
    let options =
        frequency_options(py, outputs, input, speed_kmh, grid, log_grid, damping, linearization, contact, force)?;
    let (target, response) = response(py, vehicle.get(), model, linkage_reading, &options)?;
    Ok(Document::new(py)
        .with("vehicle", &target.name)?
        .with("model", &target.kind)?
        .with("peaks", &response.peaks())?
        .finish())
}

/// The locally linearized transmissibility against the steady-state fundamental amplitude of
/// the nonlinear model by direct integration, at each frequency (the thesis's Fig 4.18).
#[pyfunction]
#[pyo3(signature = (vehicle, *, model, outputs = None, grid = None, amplitude = 0.0267, friction_band = 0.01,
    no_friction = false, bump_stops = "off", linkage_reading = "physical", force = false))]
#[allow(clippy::too_many_arguments)]
pub fn validate_linearization(
    py: Python<'_>,
    vehicle: &Bound<'_, PyVehicle>,
    model: &str,
    outputs: Option<&Bound<'_, PyAny>>,
    grid: Option<GridArg>,
    amplitude: f64,
    friction_band: f64,
    no_friction: bool,
    bump_stops: &str,
    linkage_reading: &str,
    force: bool,
) -> PyResult<PyObject> {
    let outputs = outputs_or_default(py, outputs)?;
    let linearization = linearization_options(py, amplitude, friction_band, no_friction, bump_stops)?;
    let frequencies_hz = match grid {
        Some(g) => g.read(py, "grid")?,
        None => trackride::frequency::response_grid(),
    };
    let check = LinearizationCheck {
        outputs,
        frequencies_hz,
        options: linearization,
        max_frequencies: if force { MAX_FREQUENCIES } else { DEFAULT_MAX_CHECK_FREQUENCIES },
    };
    let target = Target::build(py, vehicle.get(), model, linkage_reading, Some(true))?;
    let comparison = py.allow_threads(|| check.run(&target.model, &|| {}));
    let comparison = comparison.map_err(|e| errors::library(py, e.into()))?;
    Ok(Document::new(py)
        .with("vehicle", &target.name)?
        .with("model", &target.kind)?
        .with("comparison", &comparison)?
        .finish())
}
