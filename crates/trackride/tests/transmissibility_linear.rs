//! Thesis Tables 4.6–4.9: transmissibility peaks with constant damping (C1 = C2 = c at the
//! damped stations), no friction, no bump stops, unit in-phase input, 0.1 Hz grid from 0.1 Hz;
//! judged by `trackride::thesis::peak_table`.
#![cfg(test)]
#![allow(missing_docs)]

use trackride::thesis::{self, PEAK_TABLES, TableComparison, Verdict};

fn table(id: &str) -> TableComparison {
    let spec = PEAK_TABLES.iter().find(|s| s.table == id).unwrap();
    let t = thesis::peak_table(spec).unwrap();
    for s in &t.statistics {
        eprintln!(
            "Table {id}, {} reading: {} of {} within, median {:.2} %, max {:.2} %",
            s.reading,
            s.within,
            t.entries.len(),
            100.0 * s.median_abs_error,
            100.0 * s.max_abs_error
        );
    }
    t
}

fn outside(t: &TableComparison) -> Vec<String> {
    t.entries
        .iter()
        .filter(|e| e.verdict == Verdict::Outside)
        .map(|e| {
            format!("Table {} {}: {:?} vs {:?}, {:?} Hz", t.table, e.entry, e.computed, e.published, e.computed_hz)
        })
        .collect()
}

/// Models I and II: every entry within 1 % and at the published frequency (measured ≤ 0.35 %).
#[test]
fn tables_4_6_and_4_7_every_entry_within_1_percent() {
    for id in ["4.6", "4.7"] {
        let t = table(id);
        assert_eq!(t.counts(), (36, 0, 0), "Table {id}: {:?}", outside(&t));
    }
}

/// Tables 4.8/4.9 (Models III/IV): median within 5 %; every entry beyond 10 % or with its peak
/// more than one grid step (0.1 Hz) away is in a known-deviation class (the A1's pitch peaks
/// above all), none outside. Both linkage readings are computed; the physical one reproduces
/// both tables better and gives the verdicts.
#[test]
fn tables_4_8_and_4_9_linkage_models() {
    for id in ["4.8", "4.9"] {
        let t = table(id);
        assert!(outside(&t).is_empty(), "{:#?}", outside(&t));
        assert_eq!(t.statistics.len(), 2, "both readings computed");
        assert_eq!(t.reading, "physical");
        assert!(t.statistics[0].median_abs_error <= 0.05, "Table {id}: median {}", t.statistics[0].median_abs_error);
    }
}
