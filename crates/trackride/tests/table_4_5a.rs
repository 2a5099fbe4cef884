//! Thesis Table 4.5a: undamped natural frequencies of Models I–IV for the three M113 presets,
//! judged by `trackride::thesis::table_4_5a` (tolerances 0.1 % for Models I/II, 0.5 % for
//! III/IV; the III/IV pitch gap and the Model III A1 bounce typo are listed there).
//! Measured: Models I/II ≤ 0.02 %, III/IV wheel and bounce ≤ 0.08 %, III/IV pitch −1.56 to
//! −1.78 % (known deviation, cause not found).
#![cfg(test)]

mod common;

use common::{num, read_table};
use trackride::modal::{self, ModeLabel};
use trackride::model::{LinearDamping, ModelKind, RideModel};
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

/// The published value of the typo entry is read as the digit swap; the swap matters.
#[test]
fn the_digit_swap_is_read_and_needed() {
    let table = thesis::table_4_5a().unwrap();
    let typo = table.entries.iter().find(|e| e.entry == "III m113a1 mode-2 bounce").unwrap();
    assert_eq!(typo.published, Some(1.7057));
    assert!(typo.tolerance.contains("printed 1.757"), "{}", typo.tolerance);
    assert_eq!(typo.verdict, Verdict::Within);
    let computed = typo.computed.unwrap();
    assert!(((computed - 1.7570) / 1.7570).abs() > 0.02, "as printed it would be far off");
}

/// The mode in each row is the kind the thesis names (pitch, bounce, a wheel mode).
#[test]
fn each_row_is_the_mode_the_thesis_names() {
    for row in read_table("table_4_5a_undamped_frequencies.csv") {
        let v = Vehicle::load(&row["vehicle"]).unwrap();
        let kind: ModelKind = row["model"].parse().unwrap();
        let m = RideModel::new(&v, kind).unwrap();
        let modes = modal::undamped_modes(&m.linear(LinearDamping::Undamped)).unwrap();
        let index = num(&row, "mode") as usize;
        let label = &modes[index - 1].label;
        let ok = match row["dominant"].as_str() {
            "pitch" => *label == ModeLabel::Pitch,
            "bounce" => *label == ModeLabel::Bounce,
            _ => label.is_wheel(),
        };
        assert!(ok, "{} {} mode {index}: {label} vs {}", row["model"], row["vehicle"], row["dominant"]);
    }
}
