//! Text tables (aligned text, CSV, Markdown), numbers with significant digits, and files written
//! completely or not at all, refusing non-finite numbers.

use crate::Error;
use std::io::Write;
use std::path::Path;

/// A simple table of strings: header and rows.
#[derive(Debug, Clone, Default)]
pub struct TextTable {
    /// Column names.
    pub header: Vec<String>,
    /// Rows, each as long as the header.
    pub rows: Vec<Vec<String>>,
}

impl TextTable {
    /// New table with the given column names.
    pub fn new(header: &[&str]) -> Self {
        TextTable { header: header.iter().map(|s| s.to_string()).collect(), rows: Vec::new() }
    }

    /// Appends a row.
    pub fn push(&mut self, row: Vec<String>) {
        self.rows.push(row);
    }

    /// Aligned plain text.
    pub fn to_text(&self) -> String {
        let widths: Vec<usize> = (0..self.header.len())
            .map(|c| {
                self.rows
                    .iter()
                    .map(|r| r[c].chars().count())
                    .chain([self.header[c].chars().count()])
                    .max()
                    .unwrap_or(0)
            })
            .collect();
        let line = |cells: &[String]| {
            cells
                .iter()
                .zip(&widths)
                .map(|(s, w)| format!("{s:>w$}"))
                .collect::<Vec<_>>()
                .join("  ")
                .trim_end()
                .to_string()
        };
        let mut out = line(&self.header);
        out.push('\n');
        for r in &self.rows {
            out.push_str(&line(r));
            out.push('\n');
        }
        out
    }

    /// CSV (cells containing commas or quotes are quoted).
    pub fn to_csv(&self) -> String {
        let quote = |s: &String| {
            if s.contains([',', '"', '\n']) { format!("\"{}\"", s.replace('"', "\"\"")) } else { s.clone() }
        };
        let mut out = self.header.iter().map(quote).collect::<Vec<_>>().join(",");
        out.push('\n');
        for r in &self.rows {
            out.push_str(&r.iter().map(quote).collect::<Vec<_>>().join(","));
            out.push('\n');
        }
        out
    }

    /// Markdown table.
    pub fn to_markdown(&self) -> String {
        let mut out = format!("| {} |\n|{}|\n", self.header.join(" | "), vec!["---"; self.header.len()].join("|"));
        for r in &self.rows {
            out.push_str(&format!("| {} |\n", r.join(" | ")));
        }
        out
    }
}

/// Writes a text file completely or not at all (see [`write_atomic_bytes`]). A CSV file (a
/// `.csv` name: the results' tables) holding a non-finite number is refused (exit 1,
/// [`refuse_non_finite`]).
pub fn write_atomic(path: &Path, text: &str) -> Result<(), Error> {
    if path.extension().is_some_and(|e| e.eq_ignore_ascii_case("csv")) {
        refuse_non_finite(text)?;
    }
    write_atomic_bytes(path, text.as_bytes())
}

/// Writes a file completely or not at all: the bytes go to a temporary file beside it (a unique
/// name within `NAME_MAX`, see [`crate::temp`], removed on a failure or a signal), which is then
/// renamed over the target. The target keeps its permission bits. Refused (exit 2): a target
/// that is an input of the run, or that exists and is not a regular file (a symbolic link, a
/// FIFO, a device, a socket, a directory).
pub fn write_atomic_bytes(path: &Path, contents: &[u8]) -> Result<(), Error> {
    crate::inputs::check_file(path)?;
    let permissions = replaceable(path)?;
    let fail = |e: std::io::Error| Error::Failed(format!("cannot write {}: {e}", path.display()));
    let dir = path.parent().filter(|d| !d.as_os_str().is_empty()).unwrap_or(Path::new("."));
    crate::temp::sweep_stale(dir);
    let tmp = crate::temp::sibling(path);
    crate::temp::register(&tmp);
    let written = std::fs::OpenOptions::new().write(true).create_new(true).open(&tmp).and_then(|mut file| {
        file.write_all(contents)?;
        if let Some(p) = permissions {
            file.set_permissions(p)?;
        }
        file.sync_all()?;
        std::fs::rename(&tmp, path)
    });
    if written.is_err() {
        let _ = std::fs::remove_file(&tmp);
    } else if let Ok(d) = std::fs::File::open(dir) {
        let _ = d.sync_all();
    }
    crate::temp::unregister(&tmp);
    written.map_err(fail)
}

/// Checks that `path` is absent or a regular file that may be replaced, and returns the
/// permissions of an existing one (to give its replacement). Refuses (exit 2) a symbolic link
/// (its target is not written through), a directory, a FIFO, a device or a socket.
pub fn replaceable(path: &Path) -> Result<Option<std::fs::Permissions>, Error> {
    use std::os::unix::fs::FileTypeExt;
    let Ok(meta) = std::fs::symlink_metadata(path) else { return Ok(None) };
    let kind = meta.file_type();
    let what = if kind.is_file() {
        return Ok(Some(meta.permissions()));
    } else if kind.is_symlink() {
        let to = std::fs::read_link(path).map(|t| format!(" to {}", t.display())).unwrap_or_default();
        format!("a symbolic link{to}; write to the file it points to, or remove the link")
    } else if kind.is_dir() {
        "a directory".to_string()
    } else if kind.is_fifo() {
        "a FIFO (named pipe)".to_string()
    } else if kind.is_block_device() || kind.is_char_device() {
        "a device".to_string()
    } else if kind.is_socket() {
        "a socket".to_string()
    } else {
        "not a regular file".to_string()
    };
    Err(Error::Refused(format!("refusing to replace {}: it is {what}", path.display())))
}

/// The words a non-finite `f64` prints as (`NaN`, `inf`, `-inf`, as Rust's `Display` writes
/// them, and their spellings in other tools), compared case-insensitively.
const NON_FINITE_WORDS: [&str; 8] = ["nan", "-nan", "+nan", "inf", "-inf", "+inf", "infinity", "-infinity"];

/// The first word of `text` that is a non-finite number (`NaN`, `inf`, `-inf`, …), with its
/// 1-based line; words are separated by anything but letters, digits, `.`, `+`, `-` and `_`, so
/// that a cell, a `key=value` or a `(value)` is one word, and `info` or `infinite` none.
pub fn non_finite_word(text: &str) -> Option<(usize, &str)> {
    text.lines().enumerate().find_map(|(i, line)| {
        line.split(|c: char| !(c.is_alphanumeric() || matches!(c, '.' | '+' | '-' | '_')))
            .find(|w| NON_FINITE_WORDS.iter().any(|n| w.eq_ignore_ascii_case(n)))
            .map(|w| (i + 1, w))
    })
}

/// Refuses (exit 1) a result text holding a non-finite number: no command writes NaN or inf as
/// a result (a missing value is a documented `-` or an empty cell).
pub fn refuse_non_finite(text: &str) -> Result<(), Error> {
    match non_finite_word(text) {
        Some((line, word)) => Err(Error::Failed(format!(
            "refusing to write a non-finite number (`{word}`, line {line} of the output) as a result: a computation \
             failed without reporting it; please report this with the command line"
        ))),
        None => Ok(()),
    }
}

/// Formats a number with `digits` significant digits; a non-finite `x` gives `NaN`, `inf` or
/// `-inf`, which the printers and the CSV writers refuse ([`refuse_non_finite`]).
pub fn sig(x: f64, digits: usize) -> String {
    if x == 0.0 || !x.is_finite() {
        return format!("{x}");
    }
    let magnitude = x.abs().log10().floor() as i32;
    let decimals = (digits as i32 - 1 - magnitude).max(0) as usize;
    format!("{x:.decimals$}")
}
