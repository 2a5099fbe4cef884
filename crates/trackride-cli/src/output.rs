//! Output formats and the printing of results.

use crate::fail::CliError;
use std::io::Write;
pub use trackride_report::output::{TextTable, sig, write_atomic};

/// `--format` of commands that print results.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    /// Aligned text table for reading.
    Table,
    /// Comma-separated values with a header line.
    Csv,
    /// JSON document.
    Json,
}

/// A table as text (`run`'s line above it) or CSV (`run` as a `#` comment line above it).
pub fn table_with_run(format: Format, run: &trackride_report::run_info::RunInfo, table: &TextTable) -> String {
    match format {
        Format::Csv => run.csv_comment() + &table.to_csv(),
        _ => format!("{}\n{}", run.line(), table.to_text()),
    }
}

/// Prints to stdout, turning a closed pipe or other write error into a failure. Refuses (exit 1)
/// a text holding a non-finite number ([`trackride_report::output::refuse_non_finite`]): the last line of defence, after
/// every analysis's own checks, against printing a failed solve as a result.
pub fn print(text: &str) -> Result<(), CliError> {
    trackride_report::output::refuse_non_finite(text)?;
    let mut out = std::io::stdout().lock();
    out.write_all(text.as_bytes())
        .and_then(|_| out.flush())
        .map_err(|e| CliError::Failure(format!("cannot write to stdout: {e}")))
}

/// Writes a message (not data: where results were written, counts) to stderr.
pub fn note(text: &str) -> Result<(), CliError> {
    let mut err = std::io::stderr().lock();
    err.write_all(text.as_bytes())
        .and_then(|_| err.flush())
        .map_err(|e| CliError::Failure(format!("cannot write to stderr: {e}")))
}
