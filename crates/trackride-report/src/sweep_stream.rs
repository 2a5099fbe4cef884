//! CSV results of `sweep` and `sweep-study` written as the cases complete, and `--resume`.
//!
//! The rows go, in case order, to the partial file `OUT.partial` beside `OUT` (for a name too
//! long for that suffix, a shortened name with a hash of the whole, see [`partial_path`]),
//! flushed at least every half second, so that an interrupted sweep keeps its completed cases;
//! the finished file gets its end line (`# trackride sweep end rows=N sha256=…`, the SHA-256 of
//! every byte above it, hashed as they are written) and is renamed to `OUT` (keeping the
//! permission bits of a file it replaces); with `--plain-csv`, the sidecar `OUT.meta.json` is
//! written and the header and rows copied to `OUT` instead. A
//! partial file is thus recognisable by its name: `OUT` itself is always a complete result (or
//! the previous one). On SIGINT/SIGTERM the partial file is kept and the command to complete it
//! printed: `--resume OUT.partial` (or any prefix of a result file of the same sweep and shard)
//! checks the file's identity line, run line and columns, keeps its complete rows (an end line
//! after them, of a file interrupted just before its rename, is dropped) and runs the remaining
//! cases; the result is byte for byte that of an uninterrupted run. A partial file that exists
//! when a run starts without `--resume` is refused (exit 2) rather than overwritten.

use crate::Error;
use crate::sweep_file::{Cell, END_PREFIX, Identity, Kind, Row, SweepTable};
use sha2::Digest;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

/// Longest time completed rows wait in memory before they are written to the partial file.
const FLUSH_EVERY: Duration = Duration::from_millis(500);

/// Suffix of partial files.
const PARTIAL: &str = ".partial";

fn bad(m: String) -> Error {
    Error::Refused(m)
}

/// The partial file of `out`: `OUT.partial`, or for a name too long for the suffix its first
/// 200 bytes, `~`, a hash of the whole name and `.partial`.
pub fn partial_path(out: &Path) -> PathBuf {
    let name = out.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    if name.len() + PARTIAL.len() <= crate::temp::NAME_MAX {
        return out.with_file_name(format!("{name}{PARTIAL}"));
    }
    let mut h: u64 = 0xcbf29ce484222325;
    for b in name.bytes() {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x100000001b3);
    }
    out.with_file_name(format!("{}~{h:016x}{PARTIAL}", crate::temp::truncate(&name, 200)))
}

/// The CSV form of a sweep's results, exactly as [`SweepTable::to_csv`] writes it: a head
/// (identity line, run line and column names) and one text per row; the end line is added by
/// [`Stream::finish`].
pub struct CsvForm {
    table: SweepTable,
    head: String,
    comments: usize,
}

impl CsvForm {
    /// The form of a table with `identity`, the run line `run` and `columns`.
    pub fn new(identity: Identity, run: String, columns: Vec<(String, Kind)>) -> CsvForm {
        let table = SweepTable {
            identity,
            columns,
            rows: Vec::new(),
            source: crate::sweep_file::FileFormat::Csv,
            run: Some(run),
        };
        let head = table.csv_body();
        let comments = head.len() - table.plain_csv().len();
        CsvForm { table, head, comments }
    }

    /// The identity line, the run line and the column names.
    pub fn head(&self) -> &str {
        &self.head
    }

    /// The text of one row (with its line break).
    pub fn row(&mut self, row: Row) -> Result<String, Error> {
        self.table.rows = vec![row];
        let text = self.table.csv_body();
        self.table.rows.clear();
        text.strip_prefix(&self.head)
            .map(str::to_string)
            .ok_or_else(|| Error::Failed("the CSV head of a sweep depends on its rows".into()))
    }
}

/// The completed rows kept from a `--resume` file.
#[derive(Debug, Default)]
pub struct Resumed {
    /// The file.
    pub file: Option<PathBuf>,
    /// Their text, as written.
    pub text: String,
    /// Their number.
    pub rows: usize,
    /// How many of them hold an error.
    pub failed: usize,
    /// Whether the file holds the whole head (it may be cut before its end: no rows kept).
    pub has_head: bool,
}

/// Reads `file` for `--resume`: its identity line and columns must be those of `form`, its
/// rows the first cases of `expected` (the shard's case numbers, in order) as this run writes
/// them. A cut last row is dropped (it is run again).
pub fn read_resume(file: &Path, form: &mut CsvForm, expected: impl Iterator<Item = usize>) -> Result<Resumed, Error> {
    let shown = file.display();
    let data = trackride::io::read_capped(file, trackride::io::SWEEP_RESULT_CAP_BYTES, "a sweep result file")
        .map_err(|e| bad(format!("cannot read --resume file {shown}: {e}")))?;
    if data.starts_with(b"PAR1") {
        return Err(bad(format!(
            "--resume {shown}: a Parquet file; --resume completes the CSV partial file (OUT.partial) of an interrupted sweep"
        )));
    }
    // A cut inside a multi-byte character: the text up to it.
    let text = match std::str::from_utf8(&data) {
        Ok(t) => t,
        Err(e) => std::str::from_utf8(&data[..e.valid_up_to()]).unwrap_or_default(),
    };
    let head = form.head().to_string();
    if head.starts_with(text) {
        // Interrupted before the first row (the head itself may be cut): nothing to keep.
        return Ok(Resumed { file: Some(file.to_path_buf()), ..Resumed::default() });
    }
    let Some(body) = text.strip_prefix(&head) else {
        let first_lines: String = text.split_inclusive('\n').take(3).collect();
        let why = match SweepTable::from_csv_prefix(&first_lines, file) {
            Ok(t) if t.identity != form.table.identity => {
                let (a, b) = (&t.identity, &form.table.identity);
                format!(
                    "it belongs to another sweep or shard (cases={} shard={}/{} spec={}; this run: cases={} shard={}/{} spec={})",
                    a.cases, a.shard, a.shards, a.spec, b.cases, b.shard, b.shards, b.spec
                )
            }
            Ok(t) if t.run != form.table.run => format!(
                "it was written by another command line for the same sweep (run line `{}`; this run: `{}`); resume with the command that wrote it",
                t.run.as_deref().unwrap_or("none"),
                form.table.run.as_deref().unwrap_or("none")
            ),
            Ok(_) => "its columns are not this sweep's".to_string(),
            Err(e) => e.to_string(),
        };
        return Err(bad(format!("--resume {shown}: {why}")));
    };
    // The complete lines; if the last of them ends inside a quoted cell, fewer. The end line
    // of a complete file (or of one interrupted before its rename) is dropped: it is written
    // again at the end.
    let mut end = body.rfind('\n').map_or(0, |i| i + 1);
    let last = body[..end.saturating_sub(1)].rfind('\n').map_or(0, |i| i + 1);
    if body[last..end].starts_with(END_PREFIX) {
        // A complete file: its rows are kept only if they are as its end line says.
        SweepTable::from_csv(&text[..head.len() + end], file).map_err(|e| bad(format!("--resume: {e}")))?;
        end = last;
    }
    let mut tries = 0;
    let table = loop {
        match SweepTable::from_csv_prefix(&format!("{head}{}", &body[..end]), file) {
            Ok(table) => break table,
            Err(_) if tries < 8 && end > 0 => {
                end = body[..end - 1].rfind('\n').map_or(0, |i| i + 1);
                tries += 1;
            }
            Err(e) => return Err(bad(format!("--resume: {e}"))),
        }
    };
    let body = &body[..end];
    let mut resumed = Resumed { file: Some(file.to_path_buf()), has_head: true, ..Resumed::default() };
    let mut expected = expected;
    for row in table.rows {
        let at = row.at;
        let index = match row.cells.first() {
            Some(Cell::Index(i)) => *i,
            _ => return Err(bad(format!("{shown}:{at}: no case number"))),
        };
        match expected.next() {
            Some(e) if e == index => {}
            Some(e) => {
                return Err(bad(format!(
                    "--resume {shown}:{at}: case {index} where this run's case {e} comes: not a partial result of this run"
                )));
            }
            None => return Err(bad(format!("--resume {shown}:{at}: more rows than the shard has cases"))),
        }
        resumed.failed += usize::from(matches!(row.cells.last(), Some(Cell::Text(_))));
        let text = form.row(row)?;
        if !body[resumed.text.len()..].starts_with(&text) {
            return Err(bad(format!(
                "--resume {shown}:{at}: the row is not as trackride writes it (edited?): not a partial result of this run"
            )));
        }
        resumed.text.push_str(&text);
        resumed.rows += 1;
    }
    Ok(resumed)
}

/// The partial file of a run being written.
pub struct Stream {
    writer: std::io::BufWriter<std::fs::File>,
    partial: PathBuf,
    last_flush: Instant,
    note: String,
    /// SHA-256 of every byte written (for the end line).
    all: sha2::Sha256,
    /// SHA-256 of the bytes after the identity and run lines (the plain CSV).
    data: sha2::Sha256,
    /// Rows written, those kept from the resumed file included.
    rows: usize,
    /// Length of the identity and run lines.
    comments: usize,
    /// The identity and run line (for the sidecar of a plain CSV).
    identity: Identity,
    run: Option<String>,
}

impl Stream {
    /// Starts the partial file of `out` with the head of `form` and the rows of `resumed`,
    /// appending in place when `resumed` was read from the partial file itself. Refuses a
    /// partial file that exists otherwise.
    pub fn create(out: &Path, form: &CsvForm, resumed: &Resumed) -> Result<Stream, Error> {
        let partial = partial_path(out);
        let fail = |e: std::io::Error| Error::Failed(format!("cannot write {}: {e}", partial.display()));
        let dir = partial.parent().filter(|d| !d.as_os_str().is_empty()).unwrap_or(Path::new("."));
        crate::temp::sweep_stale(dir);
        let in_place = resumed.file.as_deref().is_some_and(|f| same_file(f, &partial));
        let file = if in_place {
            let mut file = std::fs::OpenOptions::new().write(true).open(&partial).map_err(fail)?;
            if resumed.has_head {
                // Drop a cut last row; the rows kept are exactly the file's first bytes.
                file.set_len((form.head().len() + resumed.text.len()) as u64).map_err(fail)?;
                std::io::Seek::seek(&mut file, std::io::SeekFrom::End(0)).map_err(fail)?;
            } else {
                file.set_len(0).map_err(fail)?;
                file.write_all(form.head().as_bytes()).map_err(fail)?;
            }
            file
        } else {
            if std::fs::symlink_metadata(&partial).is_ok() {
                return Err(bad(format!(
                    "{} exists: the completed cases of an interrupted run writing {} (or of one still running); complete them with the same command and --resume {}, or remove the file",
                    partial.display(),
                    out.display(),
                    partial.display()
                )));
            }
            let mut file = std::fs::OpenOptions::new().write(true).create_new(true).open(&partial).map_err(fail)?;
            file.write_all(form.head().as_bytes())
                .and_then(|_| file.write_all(resumed.text.as_bytes()))
                .map_err(fail)?;
            file
        };
        let note = format!(
            "interrupted: the completed cases are kept in {}; complete them with the same command and --resume {}",
            partial.display(),
            partial.display()
        );
        crate::temp::note_on_signal(note.clone());
        let (mut all, mut data) = (sha2::Sha256::new(), sha2::Sha256::new());
        all.update(form.head());
        all.update(&resumed.text);
        data.update(&form.head()[form.comments..]);
        data.update(&resumed.text);
        Ok(Stream {
            writer: std::io::BufWriter::with_capacity(1 << 16, file),
            partial,
            last_flush: Instant::now(),
            note,
            all,
            data,
            rows: resumed.rows,
            comments: form.comments,
            identity: form.table.identity.clone(),
            run: form.table.run.clone(),
        })
    }

    /// The partial file.
    pub fn partial(&self) -> &Path {
        &self.partial
    }

    /// What to tell when the run stops before the end.
    pub fn note(&self) -> &str {
        &self.note
    }

    /// Appends one row's text, writing the rows held in memory every half second.
    pub fn push(&mut self, text: &str) -> std::io::Result<()> {
        self.writer.write_all(text.as_bytes())?;
        self.all.update(text);
        self.data.update(text);
        self.rows += 1;
        if self.last_flush.elapsed() >= FLUSH_EVERY {
            self.writer.flush()?;
            self.last_flush = Instant::now();
        }
        Ok(())
    }

    /// Completes the file with its end line and renames it to `out` (which keeps its permission
    /// bits); if `plain`, writes the sidecar [`crate::sweep_file::meta_path`] of `out`, copies
    /// the header and the rows to `out` and removes the partial file.
    pub fn finish(self, out: &Path, plain: bool) -> Result<(), Error> {
        let Stream { mut writer, partial, note, all, data, rows, comments, identity, run, .. } = self;
        let fail = |e: std::io::Error| Error::Failed(format!("cannot write {}: {e}", partial.display()));
        let end = crate::sweep_file::end_line(rows, &crate::sweep_file::hex(&all.finalize()));
        writer.write_all(end.as_bytes()).map_err(fail)?;
        let file = writer.into_inner().map_err(|e| fail(e.into_error()))?;
        let permissions = crate::output::replaceable(out)?;
        if let Some(p) = &permissions {
            file.set_permissions(p.clone()).map_err(fail)?;
        }
        file.sync_all().map_err(fail)?;
        if plain {
            let name = out.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
            let sha256 = crate::sweep_file::hex(&data.finalize());
            let meta = crate::sweep_file::plain_meta(&identity, run.as_deref(), rows, &sha256, &name);
            crate::output::write_atomic(&crate::sweep_file::meta_path(out), &meta)?;
            let length = file.metadata().map_err(fail)?.len() - (comments + end.len()) as u64;
            copy_range(&partial, comments as u64, length, out, permissions)?;
            std::fs::remove_file(&partial).map_err(fail)?;
        } else {
            std::fs::rename(&partial, out)
                .map_err(|e| Error::Failed(format!("cannot rename {} to {}: {e}", partial.display(), out.display())))?;
        }
        let dir = out.parent().filter(|d| !d.as_os_str().is_empty()).unwrap_or(Path::new("."));
        if let Ok(d) = std::fs::File::open(dir) {
            let _ = d.sync_all();
        }
        crate::temp::forget_note(&note);
        Ok(())
    }
}

/// Writes `length` bytes of `from` from `offset` to `to` completely or not at all (through a
/// temporary file renamed over it), with `permissions`.
fn copy_range(
    from: &Path,
    offset: u64,
    length: u64,
    to: &Path,
    permissions: Option<std::fs::Permissions>,
) -> Result<(), Error> {
    use std::io::{Read, Seek};
    let tmp = crate::temp::sibling(to);
    crate::temp::register(&tmp);
    let copied = std::fs::File::open(from).and_then(|mut source| {
        source.seek(std::io::SeekFrom::Start(offset))?;
        let mut target = std::fs::OpenOptions::new().write(true).create_new(true).open(&tmp)?;
        let n = std::io::copy(&mut source.take(length), &mut target)?;
        if n != length {
            return Err(std::io::Error::new(std::io::ErrorKind::UnexpectedEof, "the partial file was cut"));
        }
        if let Some(p) = permissions {
            target.set_permissions(p)?;
        }
        target.sync_all()?;
        std::fs::rename(&tmp, to)
    });
    if copied.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    crate::temp::unregister(&tmp);
    copied.map_err(|e| Error::Failed(format!("cannot write {}: {e}", to.display())))
}

/// Whether `a` and `b` are the same existing file.
fn same_file(a: &Path, b: &Path) -> bool {
    use std::os::unix::fs::MetadataExt;
    match (std::fs::metadata(a), std::fs::metadata(b)) {
        (Ok(x), Ok(y)) => (x.dev(), x.ino()) == (y.dev(), y.ino()),
        _ => false,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn partial_names_fit_name_max() {
        assert_eq!(partial_path(Path::new("d/r.csv")), Path::new("d/r.csv.partial"));
        let long = "r".repeat(250);
        let p = partial_path(Path::new(&long));
        let name = p.file_name().unwrap().to_str().unwrap();
        assert!(name.len() <= crate::temp::NAME_MAX && name.ends_with(".partial"), "{name}");
        assert_ne!(p, partial_path(Path::new(&"r".repeat(251))));
    }
}
