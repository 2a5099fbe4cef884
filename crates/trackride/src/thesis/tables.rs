//! The thesis's published tables, embedded from the workspace's `tests/data/*.csv` (each file
//! cites its table in its `#` comment lines), and trackride's known-deviation lists.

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
pub type Row = HashMap<&'static str, String>;

impl ReferenceTable {
    /// The comment lines (without `#`), which cite the table and say how it was read.
    pub fn notes(&self) -> Vec<&'static str> {
        self.text.lines().filter_map(|l| l.trim_start().strip_prefix('#')).map(str::trim).collect()
    }

    /// The data rows as column → cell maps. Cells may be quoted (`"a, b"`, `""` for a quote),
    /// so a reason may contain commas.
    pub fn rows(&self) -> Vec<Row> {
        let mut lines = self.text.lines().filter(|l| !l.trim_start().starts_with('#') && !l.trim().is_empty());
        let header: Vec<&'static str> = lines.next().map(|h| h.split(',').map(str::trim).collect()).unwrap_or_default();
        lines.map(|l| header.iter().copied().zip(split_csv_line(l)).collect()).collect()
    }

    /// A cell as a number, or an error naming the table, column and value.
    pub fn number(&self, row: &Row, column: &str) -> Result<f64, String> {
        let cell = row.get(column).ok_or_else(|| format!("{}: no column `{column}`", self.file))?;
        cell.trim().parse().map_err(|_| format!("{}: column `{column}`: `{cell}` is not a number", self.file))
    }
}

/// The cells of one CSV line: commas separate, double quotes enclose cells with commas, and a
/// doubled quote inside them is one quote. Cells are trimmed.
fn split_csv_line(line: &str) -> Vec<String> {
    let (mut cells, mut cell, mut quoted) = (Vec::new(), String::new(), false);
    let mut chars = line.chars().peekable();
    while let Some(c) = chars.next() {
        match (c, quoted) {
            ('"', true) if chars.peek() == Some(&'"') => {
                cell.push('"');
                chars.next();
            }
            ('"', _) => quoted = !quoted,
            (',', false) => cells.push(std::mem::take(&mut cell).trim().to_string()),
            (c, _) => cell.push(c),
        }
    }
    cells.push(cell.trim().to_string());
    cells
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quoted_cells_keep_their_commas() {
        assert_eq!(split_csv_line(r#"4.8,III,"a, (b), ""c""",x"#), ["4.8", "III", r#"a, (b), "c""#, "x"]);
        assert_eq!(split_csv_line("a, b ,"), ["a", "b", ""]);
    }

    #[test]
    fn every_table_has_rows_with_all_columns() {
        for t in
            [TABLE_4_5A, TABLE_4_5B, TABLE_4_6, TABLE_4_7, TABLE_4_8, TABLE_4_9, TABLE_4_10, TABLE_4_11, TABLE_4_17]
        {
            let rows = t.rows();
            assert!(!rows.is_empty(), "{}", t.file);
            let width = rows[0].len();
            assert!(rows.iter().all(|r| r.len() == width), "{}", t.file);
        }
    }
}
