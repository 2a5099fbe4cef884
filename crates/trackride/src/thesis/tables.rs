//! The thesis's published tables, embedded from the workspace's `tests/data/*.csv` (each file
//! cites its table in its `#` comment lines), and trackride's known-deviation lists.

use super::ThesisError;
use std::collections::HashMap;

/// One embedded CSV table.
#[derive(Debug, Clone, Copy)]
pub struct ReferenceTable {
    /// File name in `tests/data/`.
    pub file: &'static str,
    /// CSV text with `#` comment lines.
    pub text: &'static str,
}

macro_rules! table {
    ($file:literal) => {
        ReferenceTable { file: $file, text: include_str!(concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/", $file)) }
    };
}

/// Table 4.5a: undamped natural frequencies.
pub const TABLE_4_5A: ReferenceTable = table!("table_4_5a_undamped_frequencies.csv");
/// Table 4.5b (a reading of the scrambled table): damped natural frequencies of the A2.
pub const TABLE_4_5B: ReferenceTable = table!("table_4_5b_damped_frequencies_reading.csv");
/// Table 4.6: transmissibility peaks, Model I, constant damping.
pub const TABLE_4_6: ReferenceTable = table!("table_4_6_transmissibility_model_I.csv");
/// Table 4.7: Model II.
pub const TABLE_4_7: ReferenceTable = table!("table_4_7_transmissibility_model_II.csv");
/// Table 4.8: Model III.
pub const TABLE_4_8: ReferenceTable = table!("table_4_8_transmissibility_model_III.csv");
/// Table 4.9: Model IV.
pub const TABLE_4_9: ReferenceTable = table!("table_4_9_transmissibility_model_IV.csv");
/// Table 4.10: Model II, nonlinear damping, locally linearized.
pub const TABLE_4_10: ReferenceTable = table!("table_4_10_nonlinear_damping_model_II.csv");
/// Table 4.11: Model IV, nonlinear damping, locally linearized.
pub const TABLE_4_11: ReferenceTable = table!("table_4_11_nonlinear_damping_model_IV.csv");
/// Table 4.17: nominal vehicles, all nonlinearities linearized.
pub const TABLE_4_17: ReferenceTable = table!("table_4_17_nominal_peaks.csv");
/// Tables 5.2–5.5: absorbed power at the driver's seat.
pub const TABLES_5_2_TO_5_5: ReferenceTable = table!("tables_5_2_to_5_5_absorbed_power.csv");
/// trackride's known-deviation classes of the transmissibility tables, with reasons.
pub const KNOWN_DEVIATIONS_TRANSMISSIBILITY: ReferenceTable = table!("known_deviations_transmissibility.csv");
/// trackride's known-deviation classes of Tables 5.2–5.5, with reasons.
pub const KNOWN_DEVIATIONS_ABSORBED_POWER: ReferenceTable = table!("known_deviations_absorbed_power.csv");

/// A data row: column name → cell.
pub type Row = HashMap<String, String>;

impl ReferenceTable {
    /// The comment lines (without `#`), which cite the table and say how it was read.
    pub fn notes(&self) -> Vec<&'static str> {
        self.text.lines().filter_map(|l| l.trim_start().strip_prefix('#')).map(str::trim).collect()
    }

    /// The data rows as column → cell maps, read by the `csv` crate: `#` starts a comment
    /// line, cells are trimmed and may be quoted (`"a, b"`, `""` for a quote), so a reason may
    /// contain commas. The reader is flexible (a short row yields fewer cells, which the tests
    /// of the embedded tables catch) and reads text, so no record can fail to read.
    pub fn rows(&self) -> Vec<Row> {
        let mut reader = csv::ReaderBuilder::new()
            .comment(Some(b'#'))
            .trim(csv::Trim::All)
            .flexible(true)
            .from_reader(self.text.as_bytes());
        let header: Vec<String> = reader.headers().map(|h| h.iter().map(str::to_string).collect()).unwrap_or_default();
        reader
            .records()
            .filter_map(Result::ok)
            .map(|record| header.iter().cloned().zip(record.iter().map(str::to_string)).collect())
            .collect()
    }

    /// A cell as a number, or an error naming the table, column and value.
    pub fn number(&self, row: &Row, column: &str) -> Result<f64, ThesisError> {
        let cell = row
            .get(column)
            .ok_or_else(|| ThesisError::MissingColumn { file: self.file, column: column.to_string() })?;
        cell.parse().map_err(|_| ThesisError::NotANumber {
            file: self.file,
            column: column.to_string(),
            value: cell.clone(),
        })
    }

    /// A cell as text, or an error naming the table and column.
    pub fn cell<'r>(&self, row: &'r Row, column: &str) -> Result<&'r str, ThesisError> {
        row.get(column)
            .map(String::as_str)
            .ok_or_else(|| ThesisError::MissingColumn { file: self.file, column: column.to_string() })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn table(text: &'static str) -> ReferenceTable {
        ReferenceTable { file: "test.csv", text }
    }

    #[test]
    fn quoted_cells_keep_their_commas() {
        let rows = table("# a note, with a comma\ntable,model,reason,x\n4.8,III,\"a, (b), \"\"c\"\"\",x\n").rows();
        assert_eq!(rows.len(), 1);
        assert_eq!(rows[0]["table"], "4.8");
        assert_eq!(rows[0]["reason"], r#"a, (b), "c""#);
        assert_eq!(rows[0]["x"], "x");
        let rows = table("a,b,c\na, b ,\n\n").rows();
        assert_eq!(rows.len(), 1);
        assert_eq!([&rows[0]["a"], &rows[0]["b"], &rows[0]["c"]], ["a", "b", ""]);
        assert_eq!(table("# one\n  # two\nx\n1\n").notes(), ["one", "two"]);
    }

    #[test]
    fn numbers_and_their_errors() {
        let t = table("x,y\n1.5,abc\n");
        let row = &t.rows()[0];
        assert_eq!(t.number(row, "x").ok(), Some(1.5));
        assert!(
            matches!(t.number(row, "y"), Err(ThesisError::NotANumber { column, value, .. }) if column == "y" && value == "abc")
        );
        assert!(matches!(t.number(row, "z"), Err(ThesisError::MissingColumn { column, .. }) if column == "z"));
    }

    #[test]
    fn every_table_has_rows_with_all_columns() {
        for t in [
            TABLE_4_5A,
            TABLE_4_5B,
            TABLE_4_6,
            TABLE_4_7,
            TABLE_4_8,
            TABLE_4_9,
            TABLE_4_10,
            TABLE_4_11,
            TABLE_4_17,
            TABLES_5_2_TO_5_5,
            KNOWN_DEVIATIONS_TRANSMISSIBILITY,
            KNOWN_DEVIATIONS_ABSORBED_POWER,
        ] {
            let rows = t.rows();
            assert!(!rows.is_empty(), "{}", t.file);
            let width = rows[0].len();
            assert!(rows.iter().all(|r| r.len() == width), "{}", t.file);
            let lines = t.text.lines().filter(|l| !l.starts_with('#') && !l.trim().is_empty()).count();
            assert_eq!(rows.len() + 1, lines, "{}: every data line is a row", t.file);
        }
    }
}
