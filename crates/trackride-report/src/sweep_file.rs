//! Result files of `sweep`, `sweep-study` and `sweep-merge` on disk: the format is the
//! library's ([`trackride::study::results`]); here they are written completely or not at all,
//! never over an input, and read as inputs of the run.

use crate::Error;
use crate::output::write_atomic;
use std::path::Path;
pub use trackride::study::results::{
    Cell, END_PREFIX, FileFormat, Identity, Kind, ResultsError, Row, SweepTable, checked_spec, column_kinds, end_line,
    hex, meta_path, plain_meta, sha256_hex,
};

/// The command that builds a binary with Parquet support, for the error without it.
pub const PARQUET_BUILD: &str = "cargo build --release -p trackride-cli --features parquet";

impl From<ResultsError> for Error {
    /// A file that is not a sweep result (or was changed) is bad input, exit 2, as is a
    /// Parquet file without the feature (with the command that builds it); a failure to
    /// encode, exit 1.
    fn from(e: ResultsError) -> Self {
        match e {
            ResultsError::NoParquet { what } => Error::Refused(format!(
                "{what}: Parquet files need the `parquet` feature and this trackride was built without it; \
                 rebuild it with `{PARQUET_BUILD}` (or use a .csv file)"
            )),
            ResultsError::Encode { message } => Error::Failed(message),
            other => Error::Refused(other.to_string()),
        }
    }
}

/// Refuses (before any work) a plain-CSV output `out` whose sidecar name would be longer than a
/// file name may be, or whose sidecar is an input or not a regular file.
pub fn check_plain_output(out: &Path) -> Result<(), Error> {
    let meta = meta_path(out);
    let len = meta.file_name().map_or(0, |n| n.len());
    if len > crate::temp::NAME_MAX {
        return Err(Error::Refused(format!(
            "--plain-csv: the sidecar of {} would be named with {len} bytes, more than the {} a file name may have; shorten the name",
            out.display(),
            crate::temp::NAME_MAX
        )));
    }
    crate::inputs::check_file(&meta)?;
    crate::output::replaceable(&meta).map(|_| ())
}

/// Writes `table` to `path` completely or not at all, in `format` (see
/// [`FileFormat::for_output`]); a plain CSV's sidecar ([`meta_path`]) first, then the CSV.
pub fn write(path: &Path, table: &SweepTable, format: FileFormat) -> Result<(), Error> {
    match format {
        FileFormat::Csv => write_atomic(path, &table.to_csv()),
        FileFormat::Parquet => Ok(crate::output::write_atomic_bytes(path, &table.to_bytes(format)?)?),
        FileFormat::PlainCsv => {
            let data = table.plain_csv();
            let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
            let meta = plain_meta(
                &table.identity,
                table.run.as_deref(),
                table.rows.len(),
                &sha256_hex(data.as_bytes()),
                &name,
            );
            write_atomic(&meta_path(path), &meta)?;
            write_atomic(path, &data)
        }
    }
}

/// Reads a complete result file ([`trackride::study::results::read`]) as an input of the run
/// (with its sidecar, if it has one); warns that a file of an earlier version cannot be
/// checked.
pub fn read(path: &Path) -> Result<SweepTable, Error> {
    crate::inputs::register(path);
    let table = trackride::study::results::read(path)?;
    if table.source == FileFormat::PlainCsv {
        crate::inputs::register(&meta_path(path));
    }
    if !checked_spec(&table.identity.spec) {
        eprintln!(
            "warning: {}: written by an earlier trackride (a 16-digit fingerprint, no end line): it cannot be checked for edits, and its fingerprint covers the vehicle's name, not its content",
            path.display()
        );
    }
    Ok(table)
}
