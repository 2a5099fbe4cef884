//! # trackride-report
//!
//! What trackride's results look like on disk and on screen, for the command-line program and
//! any other front end alike:
//!
//! - [`reproduce`]: the comparison with the thesis (every table and figure of
//!   [`trackride::thesis`]) written as a report directory: Markdown, HTML, one CSV per table and
//!   the figures as SVG (and PNG);
//! - [`plot`]: line and bar charts as SVG or PNG, with an embedded font (no system fonts);
//!   [`html`]: the self-contained HTML page of a report;
//! - [`output`]: text tables (aligned text, CSV, Markdown) and files written completely or not
//!   at all; [`output_dir`]: output directories swapped in complete with a manifest;
//!   [`inputs`]: the run's input files, which no output may replace; [`temp`]: the temporary
//!   files of the writers, removed on a signal;
//! - [`sweep_writer`]: a sweep's shard run into its result file ([`sweep_file`]), streamed
//!   and resumable ([`sweep_stream`]);
//! - [`records`]: a transient run's record as CSV and its summary as text;
//! - [`run_info`]: what a run was, written into every output;
//! - [`progress`]: progress on stderr.
//!
//! Errors are [`Error`]: `Refused` for an output the caller asked for that may not be written
//! (bad input), `Failed` for everything else.

pub mod charts;
pub mod html;
pub mod inputs;
pub mod output;
pub mod output_dir;
pub mod plot;
pub mod progress;
pub mod records;
pub mod reproduce;
pub mod run_info;
pub mod sweep_file;
pub mod sweep_stream;
pub mod sweep_writer;
pub mod temp;

/// A failure to write or render an output.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// The caller's request may not be carried out: an output path that is an input of the
    /// run, a symbolic link or not trackride's directory, a figure name of an unknown kind.
    #[error("{0}")]
    Refused(String),
    /// Rendering or writing failed (an I/O error, a chart that cannot be drawn, a computation
    /// of the report that failed).
    #[error("{0}")]
    Failed(String),
    /// A computation of trackride failed (its error unchanged).
    #[error(transparent)]
    Trackride(#[from] trackride::Error),
}

/// Result of this crate.
pub type Result<T, E = Error> = std::result::Result<T, E>;

/// `value` as pretty-printed JSON with a final newline.
pub fn json<T: serde::Serialize>(value: &T) -> Result<String> {
    serde_json::to_string_pretty(value).map(|s| s + "\n").map_err(|e| Error::Failed(format!("cannot encode JSON: {e}")))
}
