//! `trackride.terrain`: the terrain roughness spectra (thesis §3, Table 3.2; ISO 8608) and
//! profiles synthesized from them.

use crate::convert::{Arrays, Document, to_python};
use crate::errors;
use pyo3::prelude::*;
use trackride::terrain::spectrum::{NAMES, TerrainSpectrum};
use trackride::terrain::synthesis::{SynthesisOptions, synthesize as synthesize_profile};

/// A terrain roughness spectrum: a built-in one by name or a tabulated one from a CSV file of
/// (spatial frequency cycles/m, PSD m³), its roughness scaled.
#[pyclass(frozen, name = "Spectrum", module = "trackride._native")]
pub struct PySpectrum {
    /// The spectrum.
    pub spectrum: TerrainSpectrum,
    /// Its name or path, as given.
    pub name: String,
    /// Factor on the roughness coefficient.
    pub scale: f64,
}

impl PySpectrum {
    /// The spectrum named `name` (built-in or CSV path) with its roughness scaled by `scale`,
    /// its warnings emitted.
    pub fn load(py: Python<'_>, name: &str, scale: f64) -> PyResult<PySpectrum> {
        let loaded = TerrainSpectrum::load(name).map_err(|e| errors::argument(py, "terrain", e))?;
        let spectrum = if scale == 1.0 {
            loaded
        } else {
            loaded.scaled(scale).map_err(|e| errors::argument(py, "roughness_scale", e))?
        };
        crate::args::warn(py, &format!("terrain `{name}`: "), spectrum.warnings().iter().map(|w| w.to_string()))?;
        Ok(PySpectrum { spectrum, name: name.to_string(), scale })
    }
}

/// A terrain argument: a name or path, or a `Spectrum`.
#[derive(FromPyObject)]
pub enum TerrainArg<'py> {
    /// A `Spectrum`.
    Spectrum(Bound<'py, PySpectrum>),
    /// A built-in name or a CSV path.
    Name(String),
}

impl TerrainArg<'_> {
    /// The spectrum, scaled by `scale` (a `Spectrum`'s own scale times it), and its name.
    pub fn load(&self, py: Python<'_>, scale: f64) -> PyResult<(TerrainSpectrum, String)> {
        match self {
            TerrainArg::Name(name) => Ok((PySpectrum::load(py, name, scale)?.spectrum, name.clone())),
            TerrainArg::Spectrum(s) => {
                let s = s.get();
                let spectrum = if scale == 1.0 {
                    s.spectrum.clone()
                } else {
                    s.spectrum.scaled(scale).map_err(|e| errors::argument(py, "roughness_scale", e))?
                };
                Ok((spectrum, s.name.clone()))
            }
        }
    }
}

#[pymethods]
impl PySpectrum {
    /// The spectrum's PSD at spatial frequencies `frequencies` (cycles/m), m³ (m²/(cycle/m)).
    fn psd(&self, py: Python<'_>, frequencies: Vec<f64>) -> PyResult<PyObject> {
        if let Some(f) = frequencies.iter().find(|f| !(f.is_finite() && **f > 0.0)) {
            return Err(errors::bad_input(py, "frequencies", format!("spatial frequencies must be positive, got {f}")));
        }
        let values: Vec<f64> = frequencies.iter().map(|f| self.spectrum.psd(*f)).collect();
        to_python(py, &values, Arrays::Numpy)
    }

    /// rms elevation over `low`..`high` cycles/m (default 0.05–5), m.
    #[pyo3(signature = (low = 0.05, high = 5.0))]
    fn rms_elevation(&self, py: Python<'_>, low: f64, high: f64) -> PyResult<f64> {
        if !(low.is_finite() && high.is_finite() && low > 0.0 && high > low) {
            return Err(errors::bad_input(py, "low", format!("need 0 < low < high, got {low}..{high} cycles/m")));
        }
        Ok(self.spectrum.rms_elevation(low, high))
    }

    /// The name or path given.
    #[getter]
    fn name(&self) -> String {
        self.name.clone()
    }

    /// Factor on the roughness coefficient.
    #[getter]
    fn scale(&self) -> f64 {
        self.scale
    }

    fn __repr__(&self) -> String {
        format!("Spectrum('{}', scale={})", self.name, self.scale)
    }
}

/// The names of the built-in terrain spectra.
#[pyfunction]
pub fn terrain_names() -> Vec<&'static str> {
    NAMES.to_vec()
}

/// A terrain spectrum by built-in name or CSV path, its roughness coefficient multiplied by
/// `roughness_scale`.
#[pyfunction]
#[pyo3(signature = (name, roughness_scale = 1.0))]
pub fn spectrum(py: Python<'_>, name: &str, roughness_scale: f64) -> PyResult<PySpectrum> {
    PySpectrum::load(py, name, roughness_scale)
}

/// A random profile synthesized from a spectrum (as `trackride terrain synth`): distances
/// (m) and heights (m), the band synthesized (cycles/m) and its variance (m²).
#[pyfunction]
#[pyo3(signature = (terrain, *, length = 500.0, spacing = 0.05, seed = 1, band = None))]
pub fn synthesize(
    py: Python<'_>,
    terrain: TerrainArg<'_>,
    length: f64,
    spacing: f64,
    seed: u64,
    band: Option<(f64, f64)>,
) -> PyResult<PyObject> {
    let (spectrum, name) = terrain.load(py, 1.0)?;
    let options = SynthesisOptions { length, spacing, seed, band };
    let made = py.allow_threads(|| synthesize_profile(&spectrum, &options));
    let made = made.map_err(|e| errors::library(py, e.into()))?;
    let (distance, height): (Vec<f64>, Vec<f64>) = made.points.iter().copied().unzip();
    Ok(Document::new(py)
        .with("terrain", &name)?
        .with("seed", &seed)?
        .with("length_m", &length)?
        .with("spacing_m", &spacing)?
        .with("distance_m", &distance)?
        .with("height_m", &height)?
        .with("band_cycles_per_m", &made.band)?
        .with("variance_m2", &made.variance)?
        .with("period_m", &made.period)?
        .finish())
}
