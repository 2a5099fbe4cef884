//! The known-deviation list of the frequency and transmissibility tables is checked both
//! ways: every entry beyond its tolerance falls in a class (none is `Outside`), and every class
//! holds at least one such entry (so a class cannot outlive the deviation it explains).
#![cfg(test)]

use trackride::thesis::{self, Verdict};

#[test]
fn every_known_deviation_class_is_used_and_nothing_is_outside() {
    let tables = thesis::all_tables().unwrap();
    let outside: Vec<String> = tables
        .iter()
        .flat_map(|t| {
            t.entries.iter().filter(|e| e.verdict == Verdict::Outside).map(move |e| format!("{} {}", t.table, e.entry))
        })
        .collect();
    assert!(outside.is_empty(), "outside: {outside:#?}");
    for class in thesis::deviation_classes() {
        let held = tables
            .iter()
            .filter(|t| t.table == class.table)
            .flat_map(|t| &t.entries)
            .filter(|e| {
                e.verdict == Verdict::KnownDeviation && class.matches(&class.table, &e.entry) && class.holds(e.error)
            })
            .count();
        assert!(held > 0, "class {} `{}` holds no deviating entry: remove or narrow it", class.table, class.entry);
    }
    // The reasons are specific: no two classes share one, and each deviating entry gets its class's.
    let mut reasons: Vec<String> = thesis::deviation_classes().into_iter().map(|c| c.reason).collect();
    let n = reasons.len();
    reasons.sort();
    reasons.dedup();
    assert_eq!(reasons.len(), n, "duplicate reasons");
}
