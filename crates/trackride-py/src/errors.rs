//! Errors as Python exceptions, the classes of `trackride._errors`: `InputError` (also a
//! `ValueError`) for refused input, `ComputationError` (also a `RuntimeError`) for a
//! computation that failed, `OutputError` (also an `OSError`) for an output refused or not
//! written; all `TrackrideError`s carrying the library error's `kind` and, where known, the
//! `file`, `line` and `field` it points at.

use pyo3::prelude::*;
use pyo3::types::PyDict;
use trackride::vehicle::{LoadError, OverrideError, VehicleError};

/// Where an error points.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Location {
    /// File (a vehicle or study file, as named).
    pub file: Option<String>,
    /// 1-based line in it.
    pub line: Option<usize>,
    /// Field path or argument name.
    pub field: Option<String>,
}

/// An instance of `trackride._errors.<class>` with `message` and its attributes, as a PyErr
/// (or the error of creating it).
fn exception(py: Python<'_>, class: &str, message: &str, kind: &str, at: Location) -> PyErr {
    let made = || -> PyResult<PyErr> {
        let class = py.import("trackride._errors")?.getattr(class)?;
        let attributes = PyDict::new(py);
        attributes.set_item("kind", kind)?;
        attributes.set_item("file", at.file)?;
        attributes.set_item("line", at.line)?;
        attributes.set_item("field", at.field)?;
        Ok(PyErr::from_value(class.call((message,), Some(&attributes))?))
    };
    made().unwrap_or_else(|e| e)
}

/// The exception of a library error: `InputError` when it is the caller's input
/// ([`trackride::Error::is_bad_input`]), `ComputationError` otherwise.
pub fn library(py: Python<'_>, e: trackride::Error) -> PyErr {
    let class = if e.is_bad_input() { "InputError" } else { "ComputationError" };
    exception(py, class, &e.to_string(), &variant(&e), location(&e))
}

/// The exception of a library error about the argument `argument` (its name in the call).
pub fn argument(py: Python<'_>, argument: &str, e: impl Into<trackride::Error>) -> PyErr {
    let e = e.into();
    let mut at = location(&e);
    // A description's own field (of a vehicle or an override) stays; otherwise the argument.
    let names_a_field =
        matches!(e, trackride::Error::Vehicle(_) | trackride::Error::Override(_) | trackride::Error::Load(_));
    if !(names_a_field && at.field.is_some()) {
        at.field = Some(argument.to_string());
    }
    exception(py, "InputError", &e.to_string(), &variant(&e), at)
}

/// An `InputError` of the binding itself about `argument`.
pub fn bad_input(py: Python<'_>, argument: &str, message: impl Into<String>) -> PyErr {
    let at = Location { field: Some(argument.to_string()), ..Location::default() };
    exception(py, "InputError", &message.into(), "Argument", at)
}

/// A `ComputationError` of the binding itself.
pub fn failed(py: Python<'_>, message: impl Into<String>) -> PyErr {
    exception(py, "ComputationError", &message.into(), "Failed", Location::default())
}

/// The exception of an error of the output layer (`trackride_report`).
pub fn report(py: Python<'_>, e: trackride_report::Error) -> PyErr {
    match e {
        trackride_report::Error::Refused(m) => exception(py, "OutputError", &m, "Refused", Location::default()),
        trackride_report::Error::Failed(m) => exception(py, "OutputError", &m, "Failed", Location::default()),
        trackride_report::Error::Trackride(e) => library(py, e),
        other => exception(py, "OutputError", &other.to_string(), "Output", Location::default()),
    }
}

/// The library error's variant (`Vehicle`, `FrequencyRequest`, ...).
fn variant(e: &trackride::Error) -> String {
    let debug = format!("{e:?}");
    debug.split(|c: char| !c.is_alphanumeric()).next().unwrap_or_default().to_string()
}

/// The file, line and field a library error names.
fn location(e: &trackride::Error) -> Location {
    use trackride::Error as E;
    match e {
        E::Vehicle(v) | E::Load(LoadError::Vehicle(v)) => of_vehicle(v),
        E::Override(o) | E::Load(LoadError::Override(o)) => of_override(o),
        E::Parse(p) => Location { field: Some(p.what.to_string()), ..Location::default() },
        E::Study(trackride::study::StudyError::File { file, .. }) => {
            Location { file: Some(file.clone()), ..Location::default() }
        }
        _ => Location::default(),
    }
}

fn of_vehicle(v: &VehicleError) -> Location {
    let file = match v {
        VehicleError::Io { file, .. } | VehicleError::Syntax { file, .. } | VehicleError::Invalid { file, .. } => {
            Some(file.clone())
        }
        VehicleError::UnknownVehicle { .. } => None,
    };
    Location { file, line: v.line(), field: v.field().map(str::to_string) }
}

fn of_override(o: &OverrideError) -> Location {
    match o {
        OverrideError::Invalid { path, source } => {
            let mut at = of_vehicle(source);
            at.field = at.field.or_else(|| Some(path.clone()));
            at
        }
        OverrideError::UnknownField { path, .. }
        | OverrideError::IndexOutOfRange { path, .. }
        | OverrideError::NotRead { path, .. } => Location { field: Some(path.clone()), ..Location::default() },
        _ => Location::default(),
    }
}
