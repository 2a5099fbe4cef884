//! Sweeps defined by study files (the CLI's `sweep-study`): the cases run here or anywhere
//! (`run` takes a list of case numbers, so a Dask cluster can partition them), and the table
//! of their results, the CLI's result file byte for byte.

use crate::convert::{Arrays, to_python};
use crate::errors;
use pyo3::prelude::*;
use std::path::{Path, PathBuf};
use trackride::model::LinkageReading;
use trackride::study::definition::StudyFile;
use trackride::study::results::{FileFormat, Identity, SweepTable};
use trackride::study::sweep::{Case, Sweep};
use trackride_report::run_info::{RunInfo, VERSION};
use trackride_report::sweep_writer::{case_row, result_columns};

/// A sweep ready to run: its cases, fingerprint and the run line of its result file.
#[pyclass(frozen, name = "Sweep", module = "trackride._native")]
pub struct PySweep {
    sweep: Sweep,
    /// The study file's text, its name as given and the directory its relative vehicle path is
    /// taken from (what pickling carries).
    text: String,
    file: String,
    dir: String,
    spec: String,
    run_line: String,
    cases: Vec<Case>,
}

impl PySweep {
    fn build(py: Python<'_>, text: &str, file: &str, dir: &str) -> PyResult<PySweep> {
        let library = |e: trackride::Error| errors::library(py, e);
        let study = StudyFile::from_toml_str(text, file).map_err(|e| library(e.into()))?.relative_to(Path::new(dir));
        let sweep = study.sweep().map_err(library)?;
        let mut warnings = sweep.validate().map_err(|e| library(e.into()))?;
        warnings.extend(sweep.check_fields_read().map_err(library)?);
        crate::args::warn(py, "", warnings)?;
        let spec =
            sweep.fingerprint("sweep-study", VERSION, &[], LinkageReading::Physical).map_err(|e| library(e.into()))?;
        let run_line = RunInfo::for_study(file, &study, &sweep).line();
        let cases = sweep.cases();
        Ok(PySweep { sweep, text: text.into(), file: file.into(), dir: dir.into(), spec, run_line, cases })
    }

    /// The CSV result of shard `shard` (index, count) from the case records: every case of the
    /// shard exactly once.
    fn table(&self, py: Python<'_>, records: Vec<Record>, (shard, shards): (usize, usize)) -> PyResult<SweepTable> {
        let mut slot: Vec<Option<Record>> = (0..self.cases.len()).map(|_| None).collect();
        for r in records {
            let index = r.0;
            if index >= self.cases.len() || index % shards != shard {
                return Err(errors::bad_input(
                    py,
                    "records",
                    format!("case {index} is not a case of shard {}/{shards}", shard + 1),
                ));
            }
            if slot[index].replace(r).is_some() {
                return Err(errors::bad_input(py, "records", format!("case {index} appears more than once")));
            }
        }
        let mine: Vec<usize> = (0..self.cases.len()).filter(|i| i % shards == shard).collect();
        let missing: Vec<usize> = mine.iter().copied().filter(|&i| slot[i].is_none()).collect();
        if !missing.is_empty() {
            let shown: Vec<String> = missing.iter().take(10).map(|i| i.to_string()).collect();
            return Err(errors::bad_input(
                py,
                "records",
                format!(
                    "{} cases of the shard have no result (cases {}{})",
                    missing.len(),
                    shown.join(", "),
                    if missing.len() > 10 { ", ..." } else { "" }
                ),
            ));
        }
        let columns = result_columns(&self.sweep).map_err(|e| errors::report(py, e))?;
        let rows = mine
            .iter()
            .enumerate()
            .map(|(k, &i)| {
                let Record(_, values, error) = slot[i].take().unwrap_or(Record(i, None, Some(String::new())));
                let outcome = match (&values, error) {
                    (Some(v), None) => Ok(v.as_slice()),
                    (_, Some(message)) => Err(message),
                    (None, None) => Err("no result".to_string()),
                };
                // Lines: identity, run, header, then the rows.
                case_row(&self.sweep, &self.cases[i], outcome, k + 4)
            })
            .collect();
        let identity = Identity { cases: self.cases.len(), shards, shard: shard + 1, spec: self.spec.clone() };
        Ok(SweepTable { identity, columns, rows, source: FileFormat::Csv, run: Some(self.run_line.clone()) })
    }
}

/// One case's outcome: its number, the metrics' values (`None` where a metric has no value)
/// or the message of its error.
#[derive(Debug, Clone, FromPyObject, IntoPyObject)]
pub struct Record(usize, Option<Vec<Option<f64>>>, Option<String>);

/// A shard argument (index from 1, count), or the whole sweep.
fn shard(py: Python<'_>, shard: Option<(usize, usize)>) -> PyResult<(usize, usize)> {
    match shard {
        None => Ok((0, 1)),
        Some((i, n)) if n >= 1 && (1..=n).contains(&i) => Ok((i - 1, n)),
        Some((i, n)) => Err(errors::bad_input(py, "shard", format!("shard {i}/{n}: need 1 <= i <= N"))),
    }
}

#[pymethods]
impl PySweep {
    /// Number of cases of the whole sweep.
    #[getter]
    fn case_count(&self) -> usize {
        self.cases.len()
    }

    /// The result's column names: case, configuration, the varied fields, terrain, speed_kmh,
    /// the metrics, error.
    #[getter]
    fn columns(&self, py: Python<'_>) -> PyResult<Vec<String>> {
        Ok(result_columns(&self.sweep).map_err(|e| errors::report(py, e))?.into_iter().map(|(n, _)| n).collect())
    }

    /// The fingerprint of the sweep's definition (what its result files carry).
    #[getter]
    fn spec(&self) -> String {
        self.spec.clone()
    }

    /// Every case: number, configuration, the varied fields' values, terrain, speed (km/h).
    fn cases(&self, py: Python<'_>) -> PyResult<PyObject> {
        to_python(py, &self.cases, Arrays::Lists)
    }

    /// The case numbers of shard `shard` = (i, N), i from 1 (all cases without one).
    #[pyo3(signature = (shard = None))]
    fn shard_cases(&self, py: Python<'_>, shard: Option<(usize, usize)>) -> PyResult<Vec<usize>> {
        let (i, n) = crate::sweep::shard(py, shard)?;
        Ok((0..self.cases.len()).filter(|k| k % n == i).collect())
    }

    /// Runs the cases numbered `indices` (all without them) in parallel, the GIL released,
    /// Python's signals checked between groups of cases: one record (number, values or None,
    /// error message or None) per case, in the order of `indices`.
    #[pyo3(signature = (indices = None))]
    fn run(&self, py: Python<'_>, indices: Option<Vec<usize>>) -> PyResult<Vec<Record>> {
        let indices = indices.unwrap_or_else(|| (0..self.cases.len()).collect());
        let group = 8 * rayon::current_num_threads().max(1);
        let mut records = Vec::with_capacity(indices.len());
        for part in indices.chunks(group) {
            py.check_signals()?;
            let results = py.allow_threads(|| self.sweep.run_cases(part));
            for r in results.map_err(|e| errors::library(py, e.into()))? {
                records.push(match r.outcome {
                    Ok(values) => Record(r.case.index, Some(values), None),
                    Err(e) => Record(r.case.index, None, Some(e.to_string())),
                });
            }
        }
        Ok(records)
    }

    /// The result file's text (`trackride sweep-study --out FILE.csv [--shard i/N]`, byte for
    /// byte) from the records of every case of the shard, each exactly once.
    #[pyo3(signature = (records, shard = None))]
    fn csv(&self, py: Python<'_>, records: Vec<Record>, shard: Option<(usize, usize)>) -> PyResult<String> {
        let shard = crate::sweep::shard(py, shard)?;
        Ok(self.table(py, records, shard)?.to_csv())
    }

    /// Writes the result file `path` (complete or not at all; never over the study or vehicle
    /// file) from the records, as `csv` gives it.
    #[pyo3(signature = (records, path, shard = None))]
    fn write_csv(
        &self,
        py: Python<'_>,
        records: Vec<Record>,
        path: PathBuf,
        shard: Option<(usize, usize)>,
    ) -> PyResult<()> {
        let text = self.csv(py, records, shard)?;
        trackride_report::inputs::register(&Path::new(&self.dir).join(&self.file));
        trackride_report::inputs::register_name(&self.sweep.vehicle.name);
        trackride_report::inputs::check_file(&path).map_err(|e| errors::report(py, e))?;
        trackride_report::output::write_atomic(&path, &text).map_err(|e| errors::report(py, e))
    }

    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, (String, String, String))> {
        let me = slf.get();
        Ok((slf.getattr("_restore")?, (me.text.clone(), me.file.clone(), me.dir.clone())))
    }

    /// Rebuilds a pickled sweep (its vehicle and terrain files must be readable where it is).
    #[staticmethod]
    fn _restore(py: Python<'_>, text: &str, file: &str, dir: &str) -> PyResult<Self> {
        PySweep::build(py, text, file, dir)
    }

    fn __repr__(&self) -> String {
        format!("Sweep('{}', {} cases)", self.file, self.cases.len())
    }
}

/// The sweep of a study file (`trackride sweep-study FILE`): a relative vehicle path is taken
/// relative to the file's directory.
#[pyfunction]
pub fn study_from_file(py: Python<'_>, path: PathBuf) -> PyResult<PySweep> {
    let file = path.display().to_string();
    let text = trackride::io::read_capped_text(&path, trackride::io::STUDY_TOML_CAP_BYTES, "a study file")
        .map_err(|e| errors::argument(py, "path", e))?;
    let dir = path.parent().map(|d| d.display().to_string()).unwrap_or_default();
    PySweep::build(py, &text, &file, &dir)
}

/// The sweep of a study file's text, named `name`; a relative vehicle path is taken relative to
/// `directory`.
#[pyfunction]
#[pyo3(signature = (text, name = "<string>", directory = ""))]
pub fn study_from_text(py: Python<'_>, text: &str, name: &str, directory: &str) -> PyResult<PySweep> {
    PySweep::build(py, text, name, directory)
}
