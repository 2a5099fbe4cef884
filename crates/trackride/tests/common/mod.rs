//! Helpers shared by the integration tests: reading the thesis tables in `tests/data/`.
#![allow(dead_code, missing_docs)]

use std::collections::HashMap;
use std::path::PathBuf;

/// Path of a file in the workspace's `tests/data/`.
pub fn data_path(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data").join(name)
}

/// Rows of a CSV table with `#` comment lines, as header → value maps.
pub fn read_table(name: &str) -> Vec<HashMap<String, String>> {
    let text = std::fs::read_to_string(data_path(name)).unwrap_or_else(|e| panic!("cannot read {name}: {e}"));
    let mut lines = text.lines().filter(|l| !l.trim_start().starts_with('#') && !l.trim().is_empty());
    let header: Vec<String> = lines.next().expect("header").split(',').map(|s| s.trim().to_string()).collect();
    lines.map(|l| header.iter().cloned().zip(l.split(',').map(|s| s.trim().to_string())).collect()).collect()
}

pub fn num(row: &HashMap<String, String>, key: &str) -> f64 {
    row[key].parse().unwrap_or_else(|_| panic!("column {key} is not a number: {}", row[key]))
}

pub fn rel_err(computed: f64, published: f64) -> f64 {
    (computed - published) / published
}

/// (table, entry label) pairs of `known_deviations_transmissibility.csv`.
pub fn known_deviations() -> Vec<(String, String)> {
    read_table("known_deviations_transmissibility.csv")
        .into_iter()
        .map(|r| (r["table"].clone(), r["entry"].clone()))
        .collect()
}

/// A known-deviation class of Tables 5.2–5.5 (`known_deviations_absorbed_power.csv`).
pub struct DeviationClass {
    /// Allowed models, vehicles, terrains, axes, bands (`*` = any).
    pub fields: [Vec<String>; 5],
    /// Band of the errors beyond the tolerance, as fractions.
    pub range: (f64, f64),
    /// Why.
    pub reason: String,
}

impl DeviationClass {
    /// Whether `label` ("model vehicle terrain axis band") falls in the class.
    pub fn holds(&self, label: &str) -> bool {
        let parts: Vec<&str> = label.split_whitespace().collect();
        parts.len() == 5
            && self.fields.iter().zip(&parts).all(|(allowed, part)| allowed.iter().any(|a| a == "*" || a == part))
    }
}

/// The known-deviation classes of Tables 5.2–5.5.
pub fn absorbed_power_deviation_classes() -> Vec<DeviationClass> {
    read_table("known_deviations_absorbed_power.csv")
        .into_iter()
        .map(|r| {
            let list = |k: &str| r[k].split('|').map(str::to_string).collect::<Vec<_>>();
            DeviationClass {
                fields: [list("models"), list("vehicles"), list("terrains"), list("axes"), list("bands")],
                range: (num(&r, "min_pct") / 100.0, num(&r, "max_pct") / 100.0),
                reason: r["reason"].clone(),
            }
        })
        .collect()
}
