//! Result files of `sweep`, `sweep-study` and `sweep-merge`: the table of one sweep (or of one
//! shard of it), written and read as CSV or, with the `parquet` feature, as Parquet.
//!
//! Both forms hold the same columns, `case`, `configuration`, the varied fields, `terrain`,
//! `speed_kmh`, the metrics and `error`, and the same identity: the sweep's case count and
//! fingerprint and the shard's `i/N`. CSV keeps the identity in its first line
//! (`# trackride sweep cases=… shards=… shard=… spec=…`), Parquet in the file's key-value
//! metadata (`trackride.sweep.cases`, `…shards`, `…shard`, `…spec`). The output format follows
//! the file name (`.parquet`, else CSV); an input's format is recognized from its content.

use crate::fail::CliError;
use crate::output::{TextTable, write_atomic};
use std::path::Path;

#[cfg(feature = "parquet")]
mod parquet_form;

/// The command that builds a binary with Parquet support, for the error without it.
pub const PARQUET_BUILD: &str = "cargo build --release -p trackride-cli --features parquet";

/// The first bytes (and last bytes) of every Parquet file.
const PARQUET_MAGIC: &[u8] = b"PAR1";

fn bad(m: impl Into<String>) -> CliError {
    CliError::BadInput(m.into())
}

/// A file format of sweep results.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FileFormat {
    /// Comma-separated values with the identity in a `#` first line.
    Csv,
    /// Apache Parquet with the identity in the key-value metadata (feature `parquet`).
    Parquet,
}

impl FileFormat {
    /// The format to write `path` in: Parquet for a `.parquet` name, else CSV. Fails, before
    /// any work is done, for a `.parquet` name in a binary built without the `parquet` feature.
    pub fn for_output(path: &Path) -> Result<FileFormat, CliError> {
        let parquet = path.extension().and_then(|e| e.to_str()).is_some_and(|e| e.eq_ignore_ascii_case("parquet"));
        if !parquet {
            return Ok(FileFormat::Csv);
        }
        if cfg!(feature = "parquet") {
            Ok(FileFormat::Parquet)
        } else {
            Err(without_parquet(&format!("cannot write {}", path.display())))
        }
    }
}

impl FileFormat {
    /// Where row `at` (see [`Row::at`]) of `file` in this format is, for messages.
    pub fn place(self, file: &Path, at: usize) -> String {
        match self {
            FileFormat::Csv => format!("{}:{at}", file.display()),
            FileFormat::Parquet => format!("{} (row {at})", file.display()),
        }
    }
}

/// The error of a Parquet file met by a binary built without the `parquet` feature.
fn without_parquet(what: &str) -> CliError {
    bad(format!(
        "{what}: Parquet files need the `parquet` feature and this trackride was built without it; \
         rebuild it with `{PARQUET_BUILD}` (or use a .csv file)"
    ))
}

/// What a column holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// The case number (integer, always present).
    Case,
    /// A name, the configuration or the terrain (text, always present).
    Label,
    /// A varied field's value or the speed (number, always present; CSV: shortest exact form).
    Parameter,
    /// A metric (number, absent when the case failed; CSV: 10 significant digits).
    Metric,
    /// The error of a failed case (text, absent when the case succeeded).
    Error,
}

/// One value of a result table.
#[derive(Debug, Clone, PartialEq)]
pub enum Cell {
    /// A case number.
    Index(usize),
    /// A number.
    Number(f64),
    /// A text.
    Text(String),
    /// No value (a metric of a failed case, the error of a successful one).
    Empty,
}

/// Which sweep a file belongs to, and which shard of it it holds.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Identity {
    /// Number of cases of the whole sweep.
    pub cases: usize,
    /// Number of shards the sweep was split into.
    pub shards: usize,
    /// This shard, from 1.
    pub shard: usize,
    /// Fingerprint of the sweep's definition.
    pub spec: String,
}

/// One row of a result table.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    /// Where the row is in its file: the line (CSV) or the row number from 1 (Parquet).
    pub at: usize,
    /// The cells, one per column.
    pub cells: Vec<Cell>,
}

/// The results of a sweep or of one shard of it.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepTable {
    /// Which sweep and shard.
    pub identity: Identity,
    /// Column names and kinds.
    pub columns: Vec<(String, Kind)>,
    /// The rows.
    pub rows: Vec<Row>,
    /// The format the table was read from (CSV for a table built in memory).
    pub source: FileFormat,
}

/// The kinds of the columns of a result file, from their names: `case`, `configuration`,
/// parameters…, `terrain`, `speed_kmh`, metrics…, `error`; `None` for another layout.
pub fn column_kinds(names: &[String]) -> Option<Vec<Kind>> {
    let n = names.len();
    if n < 5 || names[0] != "case" || names[1] != "configuration" || names[n - 1] != "error" {
        return None;
    }
    let terrain = (2..n - 2).find(|&i| names[i] == "terrain" && names[i + 1] == "speed_kmh")?;
    let mut kinds = vec![Kind::Case, Kind::Label];
    kinds.extend(std::iter::repeat_n(Kind::Parameter, terrain - 2));
    kinds.extend([Kind::Label, Kind::Parameter]);
    kinds.extend(std::iter::repeat_n(Kind::Metric, n - 1 - (terrain + 2)));
    kinds.push(Kind::Error);
    Some(kinds)
}

impl SweepTable {
    /// The CSV text: the identity line, the header and one line per row.
    pub fn to_csv(&self) -> String {
        let id = &self.identity;
        let mut text =
            format!("# trackride sweep cases={} shards={} shard={} spec={}\n", id.cases, id.shards, id.shard, id.spec);
        let mut table =
            TextTable { header: self.columns.iter().map(|(name, _)| name.clone()).collect(), rows: Vec::new() };
        for row in &self.rows {
            table.push(self.columns.iter().zip(&row.cells).map(|((_, kind), cell)| csv_cell(*kind, cell)).collect());
        }
        text.push_str(&table.to_csv());
        text
    }

    /// Parses the CSV text of a result file; `file` names it in messages.
    pub fn from_csv(text: &str, file: &Path) -> Result<SweepTable, CliError> {
        let first = text.lines().next().unwrap_or_default();
        let not_ours = || bad(format!("{}: not a trackride sweep file (first line `{first}`)", file.display()));
        let field = |key: &str| first.split_whitespace().find_map(|w| w.strip_prefix(key)).map(str::to_string);
        let number = |key: &str| field(key).and_then(|c| c.parse::<usize>().ok());
        let (Some(cases), Some(spec)) = (number("cases="), field("spec=")) else { return Err(not_ours()) };
        let identity =
            Identity { cases, shards: number("shards=").unwrap_or(1), shard: number("shard=").unwrap_or(1), spec };
        let body = text.split_once('\n').map_or("", |(_, rest)| rest);
        let mut records =
            csv_records(body, 2).map_err(|line| bad(format!("{}:{line}: unclosed quote", file.display())))?;
        if records.is_empty() {
            return Err(bad(format!("{}: no header line", file.display())));
        }
        let (_, names) = records.remove(0);
        let kinds = column_kinds(&names)
            .ok_or_else(|| bad(format!("{}:2: not the columns of a trackride sweep", file.display())))?;
        let mut rows = Vec::with_capacity(records.len());
        for (line, cells) in records {
            if cells.len() != names.len() {
                return Err(bad(format!("{}:{line}: {} cells, expected {}", file.display(), cells.len(), names.len())));
            }
            let cells = cells
                .into_iter()
                .zip(&kinds)
                .zip(&names)
                .map(|((cell, kind), name)| {
                    parse_cell(*kind, cell).ok_or_else(|| match kind {
                        Kind::Case => bad(format!("{}:{line}: no case number", file.display())),
                        _ => bad(format!("{}:{line}: column {name}: not a number", file.display())),
                    })
                })
                .collect::<Result<Vec<_>, _>>()?;
            rows.push(Row { at: line, cells });
        }
        Ok(SweepTable { identity, columns: names.into_iter().zip(kinds).collect(), rows, source: FileFormat::Csv })
    }

    /// The table as `format` bytes.
    pub fn to_bytes(&self, format: FileFormat) -> Result<Vec<u8>, CliError> {
        match format {
            FileFormat::Csv => Ok(self.to_csv().into_bytes()),
            #[cfg(feature = "parquet")]
            FileFormat::Parquet => parquet_form::to_parquet(self),
            #[cfg(not(feature = "parquet"))]
            FileFormat::Parquet => Err(without_parquet("cannot write Parquet")),
        }
    }
}

/// Writes `table` to `path` completely or not at all, in `format` (see
/// [`FileFormat::for_output`]).
pub fn write(path: &Path, table: &SweepTable, format: FileFormat) -> Result<(), CliError> {
    match format {
        FileFormat::Csv => write_atomic(path, &table.to_csv()),
        FileFormat::Parquet => crate::output::write_atomic_bytes(path, &table.to_bytes(format)?),
    }
}

/// Reads a result file, CSV or Parquet (recognized by its first bytes).
pub fn read(path: &Path) -> Result<SweepTable, CliError> {
    let data = std::fs::read(path).map_err(|e| bad(format!("cannot read {}: {e}", path.display())))?;
    if data.starts_with(PARQUET_MAGIC) {
        #[cfg(feature = "parquet")]
        return parquet_form::from_parquet(data, path);
        #[cfg(not(feature = "parquet"))]
        return Err(without_parquet(&format!("cannot read {}", path.display())));
    }
    let text = String::from_utf8(data)
        .map_err(|_| bad(format!("{}: not a trackride sweep file (neither UTF-8 CSV nor Parquet)", path.display())))?;
    SweepTable::from_csv(&text, path)
}

fn csv_cell(kind: Kind, cell: &Cell) -> String {
    match (kind, cell) {
        (_, Cell::Index(i)) => i.to_string(),
        (Kind::Metric, Cell::Number(v)) => format!("{v:.9e}"),
        (_, Cell::Number(v)) => format!("{v}"),
        (_, Cell::Text(s)) => s.clone(),
        (_, Cell::Empty) => String::new(),
    }
}

fn parse_cell(kind: Kind, text: String) -> Option<Cell> {
    match kind {
        Kind::Case => text.trim().parse().ok().map(Cell::Index),
        Kind::Label => Some(Cell::Text(text)),
        Kind::Parameter => text.trim().parse().ok().map(Cell::Number),
        Kind::Metric if text.is_empty() => Some(Cell::Empty),
        Kind::Metric => text.trim().parse().ok().map(Cell::Number),
        Kind::Error if text.is_empty() => Some(Cell::Empty),
        Kind::Error => Some(Cell::Text(text)),
    }
}

/// Splits CSV text (as written by [`TextTable::to_csv`]: cells with commas, quotes or line
/// breaks quoted, quotes doubled) into records, each with the line it starts on (the first at
/// `first_line`). Blank lines are skipped. On an unclosed quote, the line it opened on.
fn csv_records(text: &str, first_line: usize) -> Result<Vec<(usize, Vec<String>)>, usize> {
    let mut records = Vec::new();
    let mut line = first_line;
    let mut chars = text.chars().peekable();
    while chars.peek().is_some() {
        let start = line;
        let mut cells = Vec::new();
        let mut cell = String::new();
        let mut quoted = false;
        loop {
            match chars.next() {
                None if quoted => return Err(start),
                None => break,
                Some('"') if quoted => {
                    if chars.peek() == Some(&'"') {
                        chars.next();
                        cell.push('"');
                    } else {
                        quoted = false;
                    }
                }
                Some('"') if cell.is_empty() => quoted = true,
                Some(',') if !quoted => cells.push(std::mem::take(&mut cell)),
                Some('\n') if !quoted => {
                    line += 1;
                    break;
                }
                Some('\r') if !quoted && chars.peek() == Some(&'\n') => {}
                Some(c) => {
                    if c == '\n' {
                        line += 1;
                    }
                    cell.push(c);
                }
            }
        }
        cells.push(cell);
        if !(cells.len() == 1 && cells[0].is_empty()) {
            records.push((start, cells));
        }
    }
    Ok(records)
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used, clippy::expect_used)]
    use super::*;

    fn table() -> SweepTable {
        let names = ["case", "configuration", "hull.mass_kg", "terrain", "speed_kmh", "total_w", "error"];
        let columns: Vec<(String, Kind)> = {
            let names: Vec<String> = names.iter().map(|s| s.to_string()).collect();
            let kinds = column_kinds(&names).unwrap();
            names.into_iter().zip(kinds).collect()
        };
        let ok = |i: usize, w: f64| Row {
            at: 0,
            cells: vec![
                Cell::Index(i),
                Cell::Text(String::new()),
                Cell::Number(9000.5),
                Cell::Text("pasture".into()),
                Cell::Number(15.0),
                Cell::Number(w),
                Cell::Empty,
            ],
        };
        let failed = Row {
            at: 0,
            cells: vec![
                Cell::Index(2),
                Cell::Text("a, \"b\"".into()),
                Cell::Number(-1.0),
                Cell::Text("plowed-field".into()),
                Cell::Number(5.0),
                Cell::Empty,
                Cell::Text("hull.mass_kg must be positive,\nnot -1".into()),
            ],
        };
        SweepTable {
            identity: Identity { cases: 3, shards: 2, shard: 1, spec: "0123456789abcdef".into() },
            columns,
            rows: vec![ok(0, 1.0 / 3.0), ok(1, 2.5e-7), failed],
            source: FileFormat::Csv,
        }
    }

    #[test]
    fn column_layout() {
        let names = |s: &str| s.split(',').map(String::from).collect::<Vec<_>>();
        let kinds = column_kinds(&names("case,configuration,a,b,terrain,speed_kmh,total_w,pitch_hz,error")).unwrap();
        assert_eq!(
            kinds,
            [
                Kind::Case,
                Kind::Label,
                Kind::Parameter,
                Kind::Parameter,
                Kind::Label,
                Kind::Parameter,
                Kind::Metric,
                Kind::Metric,
                Kind::Error
            ]
        );
        assert!(column_kinds(&names("case,configuration,terrain,speed_kmh,error")).is_some());
        assert!(column_kinds(&names("case,configuration,speed_kmh,terrain,error")).is_none());
        assert!(column_kinds(&names("index,configuration,terrain,speed_kmh,error")).is_none());
    }

    #[test]
    fn csv_round_trip_keeps_text_and_quoted_cells() {
        let t = table();
        let text = t.to_csv();
        assert!(text.starts_with("# trackride sweep cases=3 shards=2 shard=1 spec=0123456789abcdef\n"), "{text}");
        assert!(text.contains("\n0,,9000.5,pasture,15,3.333333333e-1,\n"), "{text}");
        let back = SweepTable::from_csv(&text, Path::new("t.csv")).unwrap();
        assert_eq!(back.identity, t.identity);
        assert_eq!(back.columns, t.columns);
        assert_eq!(back.rows.iter().map(|r| r.at).collect::<Vec<_>>(), [3, 4, 5]);
        assert_eq!(back.to_csv(), text);
        assert_eq!(back.rows[2].cells, t.rows[2].cells);
    }

    #[test]
    fn csv_errors_name_the_line() {
        let head = "# trackride sweep cases=2 shards=1 shard=1 spec=ab\ncase,configuration,terrain,speed_kmh,error\n";
        let err =
            |body: &str| SweepTable::from_csv(&format!("{head}{body}"), Path::new("x.csv")).unwrap_err().to_string();
        assert!(err("0,,pasture,5,\nx,,pasture,5,\n").contains("x.csv:4: no case number"));
        assert!(err("0,,pasture,fast,\n").contains("x.csv:3: column speed_kmh: not a number"));
        assert!(err("0,,pasture\n").contains("x.csv:3: 3 cells, expected 5"));
        assert!(err("0,\"open,pasture,5,\n").contains("x.csv:3: unclosed quote"));
        let e = SweepTable::from_csv("case,configuration\n", Path::new("y.csv")).unwrap_err().to_string();
        assert!(e.contains("not a trackride sweep file"), "{e}");
    }

    #[test]
    fn output_format_follows_the_name() {
        assert_eq!(FileFormat::for_output(Path::new("r.csv")).unwrap(), FileFormat::Csv);
        assert_eq!(FileFormat::for_output(Path::new("r")).unwrap(), FileFormat::Csv);
        let parquet = FileFormat::for_output(Path::new("dir/r.PARQUET"));
        if cfg!(feature = "parquet") {
            assert_eq!(parquet.unwrap(), FileFormat::Parquet);
        } else {
            let e = parquet.unwrap_err().to_string();
            assert!(e.contains("without") && e.contains(PARQUET_BUILD), "{e}");
        }
    }

    #[cfg(feature = "parquet")]
    #[test]
    fn parquet_round_trip_is_exact() {
        let t = table();
        let bytes = t.to_bytes(FileFormat::Parquet).unwrap();
        assert!(bytes.starts_with(PARQUET_MAGIC) && bytes.ends_with(PARQUET_MAGIC));
        let back = parquet_form::from_parquet(bytes, Path::new("t.parquet")).unwrap();
        assert_eq!(back.source, FileFormat::Parquet);
        assert_eq!(back.identity, t.identity);
        assert_eq!(back.columns, t.columns);
        assert_eq!(back.rows.iter().map(|r| r.at).collect::<Vec<_>>(), [1, 2, 3]);
        // Full precision, empty cells and awkward text survive.
        assert_eq!(
            back.rows.iter().map(|r| &r.cells).collect::<Vec<_>>(),
            t.rows.iter().map(|r| &r.cells).collect::<Vec<_>>()
        );
        // A table without rows is a valid file too.
        let empty = SweepTable { rows: Vec::new(), ..t };
        let back = parquet_form::from_parquet(empty.to_bytes(FileFormat::Parquet).unwrap(), Path::new("e")).unwrap();
        assert!(back.rows.is_empty());
        assert_eq!(back.columns, empty.columns);
    }

    #[cfg(feature = "parquet")]
    #[test]
    fn damaged_parquet_is_refused() {
        let t = table();
        let mut bytes = t.to_bytes(FileFormat::Parquet).unwrap();
        let e = parquet_form::from_parquet(bytes[..bytes.len() - 9].to_vec(), Path::new("cut.parquet")).unwrap_err();
        assert!(e.to_string().contains("cut.parquet"), "{e}");
        bytes.truncate(4);
        assert!(parquet_form::from_parquet(bytes, Path::new("magic.parquet")).is_err());
    }
}
