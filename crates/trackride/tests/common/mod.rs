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
