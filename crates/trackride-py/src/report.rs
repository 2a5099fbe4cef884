//! `reproduce`: the thesis comparison written as a report directory.

use crate::errors;
use pyo3::prelude::*;
use std::path::PathBuf;
use trackride_report::reproduce::{ReportOptions, write_report};

/// Recomputes the thesis's results next to its published values and writes the report
/// (report.md, index.html, the tables as CSV, the figures) into `out_dir` (complete or not at
/// all). Returns the report's text and where it went.
#[pyfunction]
#[pyo3(signature = (out_dir, *, png_figures = false))]
pub fn reproduce(py: Python<'_>, out_dir: PathBuf, png_figures: bool) -> PyResult<PyObject> {
    let options = ReportOptions { out: out_dir, png_figures };
    let report = py.allow_threads(|| write_report(&options)).map_err(|e| errors::report(py, e))?;
    Ok(crate::convert::Document::new(py)
        .with("text", &report.text)?
        .with("markdown", &report.markdown)?
        .with("html", &report.html)?
        .with("figures", &report.figures)?
        .with("figures_dir", &report.figures_dir)?
        .finish())
}
