//! The thesis's Tables 5.2–5.5 and their known-deviation classes (the workspace's
//! `tests/data/*.csv`, embedded), for the side-by-side report. The frequency and
//! transmissibility tables are compared in the library (`trackride::thesis`).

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
            text: include_str!(concat!(env!("CARGO_MANIFEST_DIR"), "/../trackride/tests/data/", $file)),
        }
    };
}

/// Tables 5.2–5.5: absorbed power at the driver's seat.
pub const TABLES_5_2_TO_5_5: ReferenceTable = table!("tables_5_2_to_5_5_absorbed_power.csv");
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
