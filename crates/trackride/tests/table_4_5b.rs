//! Thesis Table 4.5b (damped natural frequencies of the M113 A2), as far as the scrambled
//! table can be read (see the comment lines of `tests/data/table_4_5b_damped_frequencies_reading.csv`),
//! judged by `trackride::thesis::table_4_5b`: tolerances 0.5 % (Models I/II heavy, II light),
//! 1.5 % (I, III, IV light), 2 % (III, IV heavy); "overdamped" must match.
//!
//! Measured (physical linkage reading): 53 of 56 within; Models III/IV pitch −1.5 to −1.8 %
//! (the Table 4.5a pitch gap) and Model IV heavy pitch +3.65 % are listed deviations.
#![cfg(test)]

use trackride::thesis::{self, Verdict};

#[test]
fn damped_frequencies_of_the_a2() {
    let table = thesis::table_4_5b().unwrap();
    assert_eq!(table.entries.len(), 56);
    let outside: Vec<String> = table
        .entries
        .iter()
        .filter(|e| e.verdict == Verdict::Outside)
        .map(|e| format!("{}: {:?} vs {:?} ({:?})", e.entry, e.computed, e.published, e.error))
        .collect();
    assert!(outside.is_empty(), "{}", outside.join("\n"));
    // Every "overdamped" the thesis prints is overdamped here too, and only those.
    let overdamped = table.entries.iter().filter(|e| e.published.is_none()).count();
    assert_eq!(overdamped, 12, "three overdamped wheel modes in each heavy column");
    assert!(table.entries.iter().filter(|e| e.published.is_none()).all(|e| e.computed.is_none()));
    assert_eq!(table.counts(), (53, 3, 0));
}
