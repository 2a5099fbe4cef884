//! Prints trackride's comparison with the thesis's frequency and transmissibility tables:
//! per table the error statistics under each reading of the shock-absorber linkage, and every
//! entry beyond its tolerance. `cargo run --release -p trackride --example thesis_tables`.

use trackride::model::LinkageReading;
use trackride::thesis::{self, Verdict};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    if std::env::args().any(|a| a == "--thesis-reading") {
        for spec in thesis::PEAK_TABLES.iter().filter(|s| ["4.8", "4.9", "4.11", "4.17"].contains(&s.table)) {
            for e in thesis::peak_comparisons(spec, LinkageReading::Thesis)? {
                let err = e.error.map_or("-".into(), |x| format!("{:+.2} %", 100.0 * x));
                println!("thesis reading {} | {} | {err} | {:?}", spec.table, e.entry, e.verdict);
            }
        }
        return Ok(());
    }
    for t in thesis::all_tables()? {
        let (within, known, outside) = t.counts();
        println!(
            "Table {} ({} entries): verdicts by the {} reading: {within} within, {known} known, {outside} outside",
            t.table,
            t.entries.len(),
            t.reading
        );
        for s in &t.statistics {
            println!(
                "  {:>8}: {} of {} within, median {:.2} %, max {:.2} %",
                s.reading,
                s.within,
                t.entries.len(),
                100.0 * s.median_abs_error,
                100.0 * s.max_abs_error
            );
            for (g, n, med, max) in &s.groups {
                println!("      {g:<22} {n:>3}  median {:>6.2} %  max {:>6.2} %", 100.0 * med, 100.0 * max);
            }
        }
        for e in t.entries.iter().filter(|e| e.verdict != Verdict::Within) {
            let df = e.computed_hz.zip(e.published_hz).map(|(c, p)| c - p);
            println!(
                "    {:?} {} | {} | err {} | df {}",
                e.verdict,
                t.table,
                e.entry,
                e.error.map_or("-".into(), |x| format!("{:+.2} %", 100.0 * x)),
                df.map_or("-".into(), |d| format!("{d:+.1} Hz"))
            );
        }
    }
    Ok(())
}
