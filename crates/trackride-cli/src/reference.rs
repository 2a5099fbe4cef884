//! The thesis's published tables (the workspace's `tests/data/*.csv`, embedded), for the
//! side-by-side report. Nothing here is used to compute a result.

use std::collections::HashMap;

/// One published table.
pub struct ReferenceTable {
    /// File name in `tests/data/`.
    pub file: &'static str,
    /// CSV text with `#` comment lines.
    pub text: &'static str,
}

macro_rules! table {
    ($file:literal) => {
        ReferenceTable {
            file: $file,
            text: include_str!(concat!(env!("CARGO_MANIFEST_DIR"), "/../../tests/data/", $file)),
        }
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
/// trackride's known deviations from the transmissibility tables, with reasons.
pub const KNOWN_DEVIATIONS: ReferenceTable = table!("known_deviations_transmissibility.csv");
/// trackride's known-deviation classes of Tables 5.2–5.5, with reasons.
pub const KNOWN_DEVIATIONS_ABSORBED_POWER: ReferenceTable = table!("known_deviations_absorbed_power.csv");

impl ReferenceTable {
    /// The comment lines (without `#`), which cite the table and say how it was read.
    pub fn notes(&self) -> Vec<&'static str> {
        self.text.lines().filter_map(|l| l.strip_prefix('#')).map(str::trim).collect()
    }

    /// The data rows as column → cell maps.
    pub fn rows(&self) -> Vec<HashMap<&'static str, &'static str>> {
        let mut lines = self.text.lines().filter(|l| !l.starts_with('#') && !l.trim().is_empty());
        let header: Vec<&str> = lines.next().map(|h| h.split(',').collect()).unwrap_or_default();
        lines.map(|l| header.iter().copied().zip(l.split(',')).collect()).collect()
    }
}
