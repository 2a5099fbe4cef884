//! Tables 4.5a (undamped natural frequencies) and 4.5b (damped natural frequencies of the A2,
//! a reading of the scrambled table).

use super::error::Computing;
use super::tables::{ReferenceTable, TABLE_4_5A, TABLE_4_5B};
use super::transmissibility::reading_note;
use super::{
    Comparison, DeviationClass, LINKAGE_READINGS, Statistics, TableComparison, ThesisError, deviation_classes, judge,
    statistics,
};
use crate::modal;
use crate::model::{LinearDamping, LinkageReading, ModelKind, RideModel};
use crate::vehicle::Vehicle;
use std::collections::HashMap;

/// Table 4.5a's Model III A1 bounce, printed 1.7570: read as the digit swap 1.7057
/// (docs/thesis-reading.md#digit-swap).
pub const TABLE_4_5A_TYPO: (&str, &str, usize, f64) = ("III", "m113a1", 2, 1.7057);

/// The model `kind` (a cell of `t`) of the preset `vehicle` under `reading`.
fn model(t: &ReferenceTable, vehicle: &str, kind: &str, reading: LinkageReading) -> Result<RideModel, ThesisError> {
    let kind: ModelKind =
        kind.parse().map_err(|_| ThesisError::BadCell { file: t.file, column: "model".into(), value: kind.into() })?;
    let v = Vehicle::load(vehicle).computing(vehicle)?;
    RideModel::with_linkage_reading(&v, kind, reading).computing(&format!("{vehicle} Model {kind}"))
}

/// A cell of `t` that is a 1-based index.
fn index(t: &ReferenceTable, row: &super::tables::Row, column: &str) -> Result<usize, ThesisError> {
    let cell = t.cell(row, column)?;
    cell.parse().ok().filter(|k| *k >= 1).ok_or_else(|| ThesisError::BadCell {
        file: t.file,
        column: column.into(),
        value: cell.into(),
    })
}

/// `model dominant` of an entry label (`III m113a1 mode-1 pitch` → `III pitch`).
fn model_and_dominant(c: &Comparison) -> String {
    let tokens: Vec<&str> = c.entry.split_whitespace().collect();
    format!("{} {}", tokens[0], tokens[tokens.len() - 1])
}

/// Relative tolerance of a Table 4.5a entry of `model`: 0.1 % (Models I/II), 0.5 % (III/IV).
fn tolerance_4_5a(model: &str) -> f64 {
    if matches!(model, "III" | "IV") { 5e-3 } else { 1e-3 }
}

/// Table 4.5a: 84 undamped frequencies, Models I–IV, three vehicles. Tolerances 0.1 %
/// (Models I/II) and 0.5 % (III/IV). Undamped modes do not depend on the damper's linkage
/// reading.
pub fn table_4_5a() -> Result<TableComparison, ThesisError> {
    let t = TABLE_4_5A;
    let classes = deviation_classes()?;
    let mut cache: HashMap<(String, String), Vec<modal::Mode>> = HashMap::new();
    let mut entries = Vec::new();
    for row in t.rows() {
        let (kind, vehicle, dominant) = (t.cell(&row, "model")?, t.cell(&row, "vehicle")?, t.cell(&row, "dominant")?);
        let index = index(&t, &row, "mode")?;
        let key = (kind.to_string(), vehicle.to_string());
        if !cache.contains_key(&key) {
            let m = model(&t, vehicle, kind, LinkageReading::Physical)?;
            let modes = modal::undamped_modes(&m.linear(LinearDamping::Undamped))
                .computing(&format!("{vehicle} Model {kind} undamped modes"))?;
            cache.insert(key.clone(), modes);
        }
        let computed = cache[&key].get(index - 1).map(|m| m.undamped_hz);
        let printed = t.number(&row, "frequency_hz")?;
        let published = if (kind, vehicle, index) == (TABLE_4_5A_TYPO.0, TABLE_4_5A_TYPO.1, TABLE_4_5A_TYPO.2) {
            TABLE_4_5A_TYPO.3
        } else {
            printed
        };
        let tolerance = tolerance_4_5a(kind);
        let error = computed.map(|c| (c - published) / published);
        let entry = format!("{kind} {vehicle} mode-{index} {dominant}");
        let (verdict, reason) = judge(&classes, "4.5a", &entry, error, error.is_some_and(|e| e.abs() <= tolerance));
        let typo = if published != printed { format!(" (printed {printed}, read {published})") } else { String::new() };
        entries.push(Comparison {
            entry,
            published: Some(published),
            computed,
            error,
            published_hz: None,
            computed_hz: None,
            tolerance: format!("{} %{typo}", 100.0 * tolerance),
            verdict,
            reason,
        });
    }
    let mut notes: Vec<String> = t.notes().iter().map(|s| s.to_string()).collect();
    notes.push("Undamped modes do not depend on the reading of the shock-absorber linkage.".into());
    let statistics = vec![statistics("physical", &entries, &model_and_dominant)];
    Ok(TableComparison {
        table: "4.5a",
        title: "Table 4.5a: undamped natural frequencies".into(),
        reading: "physical".into(),
        notes,
        entries,
        statistics,
    })
}

/// Relative tolerance of a Table 4.5b entry (the column's damping decides the case).
fn tolerance_4_5b(model: &str, heavy: bool) -> f64 {
    match (model, heavy) {
        ("I" | "II", true) | ("II", false) => 5e-3,
        ("III" | "IV", true) => 2e-2,
        _ => 1.5e-2,
    }
}

fn comparisons_4_5b(classes: &[DeviationClass], reading: LinkageReading) -> Result<Vec<Comparison>, ThesisError> {
    let t = TABLE_4_5B;
    let mut cache: HashMap<(String, String), Vec<Option<f64>>> = HashMap::new();
    let mut entries = Vec::new();
    for row in t.rows() {
        let (kind, damping, vehicle) =
            (t.cell(&row, "model")?, t.cell(&row, "damping_ns_per_m")?, t.cell(&row, "vehicle")?);
        let c = t.number(&row, "damping_ns_per_m")?;
        let key = (kind.to_string(), damping.to_string());
        if !cache.contains_key(&key) {
            let m = model(&t, vehicle, kind, reading)?;
            let modes = modal::modes(&m.linear(LinearDamping::Constant(c)))
                .computing(&format!("{vehicle} Model {kind} c={damping} damped modes"))?;
            cache.insert(key.clone(), modal::damped_frequencies_in_table_order(&modes));
        }
        let index = index(&t, &row, "row")?;
        let computed = cache[&key].get(index - 1).copied().flatten();
        let published = match t.cell(&row, "frequency_hz")? {
            "overdamped" => None,
            _ => Some(t.number(&row, "frequency_hz")?),
        };
        let tolerance = tolerance_4_5b(kind, c > 20_000.0);
        let error = published.zip(computed).map(|(p, c)| (c - p) / p);
        let within = match (published, computed) {
            (None, None) => true,
            _ => error.is_some_and(|e| e.abs() <= tolerance),
        };
        let entry = format!("{kind} {vehicle} c={damping} row-{index} {}", t.cell(&row, "dominant")?);
        let (verdict, reason) = judge(classes, "4.5b", &entry, error, within);
        entries.push(Comparison {
            entry,
            published,
            computed,
            error,
            published_hz: None,
            computed_hz: None,
            tolerance: format!("{} %", 100.0 * tolerance),
            verdict,
            reason,
        });
    }
    Ok(entries)
}

/// Table 4.5b (the A2's damped frequencies, heavy C = 47387.5 and light C = 5835.5 N·s/m per
/// model), under both linkage readings; verdicts by the one with the lower median |error|.
/// Wheel rows are compared as a set sorted by descending frequency; "overdamped" must match.
pub fn table_4_5b() -> Result<TableComparison, ThesisError> {
    let classes = deviation_classes()?;
    let mut results: Vec<(LinkageReading, Vec<Comparison>, Statistics)> = LINKAGE_READINGS
        .iter()
        .map(|&r| {
            let c = comparisons_4_5b(&classes, r)?;
            let s = statistics(r.as_str(), &c, &model_and_dominant);
            Ok((r, c, s))
        })
        .collect::<Result<_, ThesisError>>()?;
    results.sort_by(|a, b| a.2.median_abs_error.total_cmp(&b.2.median_abs_error));
    let reading = results[0].0;
    let statistics = results.iter().map(|r| r.2.clone()).collect();
    let mut notes: Vec<String> = TABLE_4_5B.notes().iter().map(|s| s.to_string()).collect();
    notes.push(reading_note(reading));
    Ok(TableComparison {
        table: "4.5b",
        title: "Table 4.5b: damped natural frequencies, M113 A2 (reading of a scrambled table)".into(),
        reading: reading.as_str().into(),
        notes,
        entries: results.swap_remove(0).1,
        statistics,
    })
}
