//! `trackride.Vehicle`: a vehicle description (a preset, a file or a TOML text) with the
//! overrides applied to it, as the CLI's `--vehicle` and `--set` give one.

use crate::convert::{Arrays, to_python};
use crate::errors;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString, PyTuple};
use std::path::PathBuf;
use std::sync::Mutex;
use trackride::model::{LinkageReading, ModelKind, RideModel};
use trackride::vehicle::{Override, Vehicle};

/// Where a vehicle description came from.
#[derive(Debug, Clone, PartialEq)]
enum Origin {
    /// A built-in preset, by name.
    Preset(String),
    /// A vehicle file, by the path given.
    File(String),
    /// A TOML text, named `name` in messages.
    Text { text: String, name: String },
}

/// The model a set of warnings belongs to.
type ModelKey = (ModelKind, LinkageReading);

/// What pickling carries: the origin's kind and texts, and the overrides.
type Pickled = (String, String, String, Vec<String>);

/// A vehicle description with overrides (immutable: `with_overrides` returns a new one).
#[pyclass(frozen, name = "Vehicle", module = "trackride._native")]
pub struct PyVehicle {
    origin: Origin,
    /// The description as loaded.
    base: Vehicle,
    /// The overrides applied, in order.
    overrides: Vec<Override>,
    /// The description with the overrides applied.
    pub vehicle: Vehicle,
    /// The model-level warnings of each model built so far (they depend on the description
    /// and the model only, and take longer than the eigen-analysis to find).
    warnings: Mutex<Vec<(ModelKey, Vec<String>)>>,
}

impl PyVehicle {
    fn loaded(py: Python<'_>, origin: Origin) -> PyResult<Self> {
        let base = match &origin {
            Origin::Preset(name) | Origin::File(name) => Vehicle::load(name),
            Origin::Text { text, name } => Vehicle::from_toml_str(text, name),
        }
        .map_err(|e| errors::library(py, e.into()))?;
        let prefix = format!("vehicle `{}`: ", base.name);
        crate::args::warn(py, &prefix, base.warnings().iter().map(|w| w.to_string()))?;
        Ok(PyVehicle { origin, vehicle: base.clone(), base, overrides: Vec::new(), warnings: Mutex::default() })
    }

    /// The vehicle as the CLI's `--vehicle` names it: the preset's name, the file's path, or
    /// the text's name.
    pub fn argument(&self) -> &str {
        match &self.origin {
            Origin::Preset(name) | Origin::File(name) => name,
            Origin::Text { name, .. } => name,
        }
    }

    /// The description as loaded, before the overrides.
    pub fn base(&self) -> &Vehicle {
        &self.base
    }

    /// The model-level warnings of `model` (of `kind`, `reading`), found once per model.
    pub fn model_warnings(&self, kind: ModelKind, reading: LinkageReading, model: &RideModel) -> Vec<String> {
        let Ok(mut known) = self.warnings.lock() else {
            return model.warnings().iter().map(|w| w.to_string()).collect();
        };
        if let Some((_, w)) = known.iter().find(|(k, _)| *k == (kind, reading)) {
            return w.clone();
        }
        let found: Vec<String> = model.warnings().iter().map(|w| w.to_string()).collect();
        known.push(((kind, reading), found.clone()));
        found
    }

    /// The overrides, in order (the CLI's `--set`s).
    pub fn overrides(&self) -> &[Override] {
        &self.overrides
    }
}

/// One override's value as the text of `FIELD=VALUE`: numbers in their shortest exact form,
/// booleans as TOML's, lists as TOML arrays, texts as given.
fn value_text(value: &Bound<'_, PyAny>) -> PyResult<String> {
    if value.downcast::<PyBool>().is_ok() {
        return Ok(if value.extract::<bool>()? { "true" } else { "false" }.into());
    }
    // Python's and numpy's numbers by value (numpy's repr is `np.float64(9000.0)`): the
    // shortest text that reads back as the same number.
    if value.downcast::<PyInt>().is_ok() {
        return Ok(value.extract::<i128>()?.to_string());
    }
    if value.downcast::<PyFloat>().is_ok() {
        return Ok(format!("{:?}", value.extract::<f64>()?));
    }
    if value.hasattr("__index__")? {
        return Ok(value.call_method0("__index__")?.extract::<i128>()?.to_string());
    }
    if let Ok(s) = value.downcast::<PyString>() {
        return Ok(s.to_string());
    }
    if value.downcast::<PyList>().is_ok() || value.downcast::<PyTuple>().is_ok() {
        let items: Vec<String> = value.try_iter()?.map(|item| value_text(&item?)).collect::<PyResult<_>>()?;
        return Ok(format!("[{}]", items.join(", ")));
    }
    // Other numbers (numpy's float32, Decimal, ...).
    Ok(format!("{:?}", value.call_method0("__float__")?.extract::<f64>()?))
}

/// The overrides of a mapping {field: value} or a sequence of `"FIELD=VALUE"` texts.
fn parse_overrides(py: Python<'_>, overrides: &Bound<'_, PyAny>) -> PyResult<Vec<Override>> {
    let texts: Vec<String> = if let Ok(map) = overrides.downcast::<PyDict>() {
        map.iter()
            .map(|(k, v)| Ok(format!("{}={}", k.extract::<String>()?, value_text(&v)?)))
            .collect::<PyResult<_>>()?
    } else if overrides.downcast::<PyString>().is_ok() {
        vec![overrides.extract::<String>()?]
    } else {
        overrides.try_iter()?.map(|t| t?.extract::<String>()).collect::<PyResult<_>>()?
    };
    texts.iter().map(|t| t.parse::<Override>().map_err(|e| errors::argument(py, "overrides", e))).collect()
}

#[pymethods]
impl PyVehicle {
    /// A built-in preset by name (`trackride.presets()`).
    #[staticmethod]
    fn preset(py: Python<'_>, name: &str) -> PyResult<Self> {
        if trackride::vehicle::preset(name).is_none() {
            let known = trackride::vehicle::preset_names().join(", ");
            return Err(errors::bad_input(py, "name", format!("unknown preset `{name}` (presets: {known})")));
        }
        PyVehicle::loaded(py, Origin::Preset(name.to_string()))
    }

    /// A vehicle file (TOML), or a preset by name when no such file exists (as `--vehicle`).
    #[staticmethod]
    fn load(py: Python<'_>, path: PathBuf) -> PyResult<Self> {
        let shown = path.to_string_lossy().to_string();
        let is_preset = trackride::vehicle::preset(&shown).is_some() && !path.exists();
        PyVehicle::loaded(py, if is_preset { Origin::Preset(shown) } else { Origin::File(shown) })
    }

    /// A vehicle description in TOML text; `name` names it in messages.
    #[staticmethod]
    #[pyo3(signature = (text, name = "<string>"))]
    fn from_toml(py: Python<'_>, text: &str, name: &str) -> PyResult<Self> {
        PyVehicle::loaded(py, Origin::Text { text: text.to_string(), name: name.to_string() })
    }

    /// The vehicle with more overrides: a mapping {field: value} or `"FIELD=VALUE"` texts, e.g.
    /// `{"stations[*].trailing_arm.k_theta_nm_per_rad": 9000}` (fields as in vehicle files,
    /// stations and absorbers 1-based, `[*]` every element).
    fn with_overrides(&self, py: Python<'_>, overrides: &Bound<'_, PyAny>) -> PyResult<Self> {
        let more = parse_overrides(py, overrides)?;
        let vehicle = self.vehicle.with_overrides(&more).map_err(|e| errors::library(py, e.into()))?;
        let mut all = self.overrides.clone();
        all.extend(more);
        Ok(PyVehicle {
            origin: self.origin.clone(),
            base: self.base.clone(),
            overrides: all,
            vehicle,
            warnings: Mutex::default(),
        })
    }

    /// The description (overrides applied) as TOML text, loadable with `from_toml`.
    fn to_toml(&self, py: Python<'_>) -> PyResult<String> {
        toml::to_string(&self.vehicle).map_err(|e| errors::failed(py, format!("cannot write the vehicle: {e}")))
    }

    /// The description's fields (overrides applied) as a dict, units in the field names.
    fn to_dict(&self, py: Python<'_>) -> PyResult<PyObject> {
        to_python(py, &self.vehicle, Arrays::Lists)
    }

    /// The vehicle's name.
    #[getter]
    fn name(&self) -> String {
        self.vehicle.name.clone()
    }

    /// `"preset"`, the file's path, or the text's name.
    #[getter]
    fn source(&self) -> String {
        match &self.origin {
            Origin::Preset(_) => "preset".into(),
            Origin::File(path) => path.clone(),
            Origin::Text { name, .. } => name.clone(),
        }
    }

    /// The overrides applied, as `FIELD=VALUE` texts.
    #[getter(overrides)]
    fn override_texts(&self) -> Vec<String> {
        self.overrides.iter().map(|o| o.to_string()).collect()
    }

    /// Number of road-wheel stations.
    #[getter]
    fn stations(&self) -> usize {
        self.vehicle.station_count()
    }

    /// The description's plausibility warnings (the models' own come with each analysis).
    fn warnings(&self) -> Vec<String> {
        self.vehicle.warnings().iter().map(|w| w.to_string()).collect()
    }

    fn __repr__(&self) -> String {
        let set =
            if self.overrides.is_empty() { String::new() } else { format!(", {} overrides", self.overrides.len()) };
        format!("Vehicle('{}', source='{}'{set})", self.vehicle.name, self.source())
    }

    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other.downcast::<PyVehicle>().is_ok_and(|o| o.get().vehicle == self.vehicle)
    }

    /// Pickling (for Dask and multiprocessing): the origin and the overrides, loaded again
    /// where unpickled (a file must be readable there).
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, Pickled)> {
        let me = slf.get();
        let (kind, a, b) = match &me.origin {
            Origin::Preset(name) => ("preset", name.clone(), String::new()),
            Origin::File(path) => ("file", path.clone(), String::new()),
            Origin::Text { text, name } => ("text", text.clone(), name.clone()),
        };
        let restore = slf.getattr("_restore")?;
        Ok((restore, (kind.to_string(), a, b, me.override_texts())))
    }

    /// Rebuilds a pickled vehicle.
    #[staticmethod]
    fn _restore(py: Python<'_>, kind: &str, a: String, b: String, overrides: Vec<String>) -> PyResult<Self> {
        let origin = match kind {
            "preset" => Origin::Preset(a),
            "file" => Origin::File(a),
            _ => Origin::Text { text: a, name: b },
        };
        let loaded = PyVehicle::loaded(py, origin)?;
        if overrides.is_empty() {
            return Ok(loaded);
        }
        let list = PyList::new(py, overrides)?;
        loaded.with_overrides(py, list.as_any())
    }
}

/// The names of the built-in vehicle presets.
#[pyfunction]
pub fn presets() -> Vec<&'static str> {
    trackride::vehicle::preset_names()
}
