//! Thesis Table 4.5a: undamped natural frequencies of Models I–IV for the three M113 presets,
//! judged by `trackride::thesis::table_4_5a` (tolerances 0.1 % for Models I/II, 0.5 % for
//! III/IV; the III/IV pitch gap and the Model III A1 bounce typo are listed there).
//! Measured: Models I/II ≤ 0.02 %, III/IV wheel and bounce ≤ 0.08 %, III/IV pitch −1.56 to
//! −1.78 % (known deviation, cause not found).
#![cfg(test)]

use trackride::modal::{self, ModeLabel};
use trackride::model::{LinearDamping, ModelKind, RideModel};
use trackride::thesis::tables::TABLE_4_5A;
use trackride::thesis::{self, Verdict};
use trackride::vehicle::Vehicle;

#[test]
fn all_84_undamped_frequencies() {
    let table = thesis::table_4_5a().unwrap();
    assert_eq!(table.entries.len(), 84);
    let outside: Vec<String> = table
        .entries
        .iter()
        .filter(|e| e.verdict == Verdict::Outside)
        .map(|e| format!("{}: {:?} vs {:?} ({:?})", e.entry, e.computed, e.published, e.error))
        .collect();
    assert!(outside.is_empty(), "{}", outside.join("\n"));
    let (within, known, _) = table.counts();
    assert_eq!((within, known), (78, 6), "only the six III/IV pitch entries deviate");
    let idealized = |g: &&(String, usize, f64, f64)| g.0.starts_with("I ") || g.0.starts_with("II ");
    let worst = table.statistics[0].groups.iter().filter(idealized).fold(0.0_f64, |m, g| m.max(g.3));
    assert!(worst < 2e-4, "Models I/II worst |error| {worst}");
}

/// The published value of the typo entry (`thesis::TABLE_4_5A_TYPO`) is read as the digit
/// swap, and only that entry's; the swap matters.
#[test]
fn the_digit_swap_is_read_and_needed() {
    let (model, vehicle, mode, read) = thesis::TABLE_4_5A_TYPO;
    let label = format!("{model} {vehicle} mode-{mode} ");
    let table = thesis::table_4_5a().unwrap();
    let typo = table.entries.iter().find(|e| e.entry.starts_with(&label)).unwrap();
    let row = TABLE_4_5A
        .rows()
        .into_iter()
        .find(|r| r["model"] == model && r["vehicle"] == vehicle && r["mode"] == mode.to_string())
        .unwrap();
    let printed = TABLE_4_5A.number(&row, "frequency_hz").unwrap();
    assert_eq!(typo.published, Some(read));
    assert!(typo.tolerance.contains(&format!("(printed {printed}, read {read})")), "{}", typo.tolerance);
    assert_eq!(typo.verdict, Verdict::Within);
    let computed = typo.computed.unwrap();
    assert!(((computed - printed) / printed).abs() > 0.02, "as printed it would be far off");
    let read_entries = table.entries.iter().filter(|e| e.tolerance.contains("printed")).count();
    assert_eq!(read_entries, 1, "the swap is read for one entry only");
}

/// The mode in each row is the kind the thesis names (pitch, bounce, a wheel mode).
#[test]
fn each_row_is_the_mode_the_thesis_names() {
    for row in TABLE_4_5A.rows() {
        let v = Vehicle::load(&row["vehicle"]).unwrap();
        let kind: ModelKind = row["model"].parse().unwrap();
        let m = RideModel::new(&v, kind).unwrap();
        let modes = modal::undamped_modes(&m.linear(LinearDamping::Undamped)).unwrap();
        let index: usize = row["mode"].parse().unwrap();
        let label = &modes[index - 1].label;
        let ok = match row["dominant"].as_str() {
            "pitch" => *label == ModeLabel::Pitch,
            "bounce" => *label == ModeLabel::Bounce,
            _ => label.is_wheel(),
        };
        assert!(ok, "{} {} mode {index}: {label} vs {}", row["model"], row["vehicle"], row["dominant"]);
    }
}
