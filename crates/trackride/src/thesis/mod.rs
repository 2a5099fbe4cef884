//! The thesis's published results next to trackride's, as data: the reference tables
//! (embedded), the tolerances, the known deviations with their reasons, and one comparison
//! function per table. The tests assert these comparisons and `trackride reproduce` renders
//! them, so both judge by the same rules.
//!
//! A comparison's [`Verdict`] is `Within` its tolerance, a `KnownDeviation` (beyond it, but
//! in a listed class of `tests/data/known_deviations_transmissibility.csv` whose reason and
//! error band it fits), or `Outside` (beyond it for no known reason).
//!
//! Where two readings of the thesis are possible (the shock-absorber linkage of Models
//! III/IV, [`LinkageReading`]), every table is computed under both, and the verdicts use the
//! reading that reproduces that table best (the lower median |error|); the statistics of the
//! other are kept beside them. A reading chosen this way describes the published numbers, not
//! the physics.

mod deviations;
mod frequencies;
pub mod tables;
mod transmissibility;

pub use deviations::{DeviationClass, deviation_classes};
pub use frequencies::{table_4_5a, table_4_5b};
pub use transmissibility::{PEAK_TABLES, PeakTable, peak_comparisons, peak_table, peak_tables};

use crate::model::LinkageReading;
use serde::Serialize;

/// How a published number compares with trackride's.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Verdict {
    /// Within the tolerance.
    Within,
    /// Beyond the tolerance, in a known-deviation class (with its reason).
    KnownDeviation,
    /// Beyond the tolerance for no known reason.
    Outside,
}

impl Verdict {
    /// `within`, `known deviation` or `OUTSIDE`.
    pub fn as_str(self) -> &'static str {
        match self {
            Verdict::Within => "within",
            Verdict::KnownDeviation => "known deviation",
            Verdict::Outside => "OUTSIDE",
        }
    }
}

/// One published number against trackride's.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Comparison {
    /// The entry, e.g. `III m113a1 c=5000 hull_pitch low` (the label the known-deviation
    /// classes match).
    pub entry: String,
    /// The published value (transmissibility, or a frequency in Hz for Tables 4.5a/b); `None`
    /// where the thesis prints "overdamped".
    pub published: Option<f64>,
    /// trackride's value; `None` where there is none (no peak in the window, overdamped).
    pub computed: Option<f64>,
    /// Relative error (computed − published)/published, where both exist.
    pub error: Option<f64>,
    /// Published peak frequency, Hz (transmissibility tables).
    pub published_hz: Option<f64>,
    /// trackride's peak frequency, Hz.
    pub computed_hz: Option<f64>,
    /// The tolerance, in words (e.g. `10 %, 0.1 Hz`).
    pub tolerance: String,
    /// The verdict.
    pub verdict: Verdict,
    /// The known-deviation reason, for a known deviation.
    pub reason: Option<String>,
}

/// Error statistics of one table under one reading.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Statistics {
    /// The reading (e.g. `physical`).
    pub reading: String,
    /// Entries with an error.
    pub count: usize,
    /// Entries within their tolerance under this reading.
    pub within: usize,
    /// Median |relative error|.
    pub median_abs_error: f64,
    /// Largest |relative error|.
    pub max_abs_error: f64,
    /// Per group of entries (e.g. `hull_bounce low`): (group, count, median, max |error|).
    pub groups: Vec<(String, usize, f64, f64)>,
}

/// A whole published table against trackride.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TableComparison {
    /// Thesis table number, e.g. `4.8`.
    pub table: &'static str,
    /// Title.
    pub title: String,
    /// The reading the verdicts use.
    pub reading: String,
    /// How the table was read and computed (the data file's notes and the method).
    pub notes: Vec<String>,
    /// One comparison per published entry.
    pub entries: Vec<Comparison>,
    /// Statistics under every reading computed, the verdicts' first.
    pub statistics: Vec<Statistics>,
}

impl TableComparison {
    /// (within, known deviation, outside) counts.
    pub fn counts(&self) -> (usize, usize, usize) {
        let n = |v: Verdict| self.entries.iter().filter(|e| e.verdict == v).count();
        (n(Verdict::Within), n(Verdict::KnownDeviation), n(Verdict::Outside))
    }
}

/// The readings of the linkage the tables are computed under, the physical one first.
pub const LINKAGE_READINGS: [LinkageReading; 2] = [LinkageReading::Physical, LinkageReading::Thesis];

/// Statistics of `entries` (errors where present), grouped by `group(entry)`.
pub fn statistics(reading: &str, entries: &[Comparison], group: &dyn Fn(&Comparison) -> String) -> Statistics {
    let summary = |errors: &mut Vec<f64>| {
        errors.sort_by(f64::total_cmp);
        let median = if errors.is_empty() { f64::NAN } else { errors[errors.len() / 2] };
        (errors.len(), median, errors.last().copied().unwrap_or(f64::NAN))
    };
    let mut all: Vec<f64> = entries.iter().filter_map(|e| e.error.map(f64::abs)).collect();
    let (count, median_abs_error, max_abs_error) = summary(&mut all);
    let mut names: Vec<String> = entries.iter().map(group).collect();
    names.sort();
    names.dedup();
    let groups = names
        .into_iter()
        .map(|name| {
            let mut errors: Vec<f64> =
                entries.iter().filter(|e| group(e) == name).filter_map(|e| e.error.map(f64::abs)).collect();
            let (n, median, max) = summary(&mut errors);
            (name, n, median, max)
        })
        .collect();
    let within = entries.iter().filter(|e| e.verdict == Verdict::Within).count();
    Statistics { reading: reading.to_string(), count, within, median_abs_error, max_abs_error, groups }
}

/// The verdict of an entry beyond or within tolerance: within, or a known deviation if a
/// class of `table` matches the entry and holds its error, else outside.
pub(crate) fn judge(table: &str, entry: &str, error: Option<f64>, within: bool) -> (Verdict, Option<String>) {
    if within {
        return (Verdict::Within, None);
    }
    match deviation_classes().into_iter().find(|c| c.matches(table, entry) && c.holds(error)) {
        Some(c) => (Verdict::KnownDeviation, Some(c.reason)),
        None => (Verdict::Outside, None),
    }
}

/// Every published table trackride compares, in thesis order: 4.5a, 4.5b, 4.6–4.11, 4.17.
pub fn all_tables() -> Result<Vec<TableComparison>, String> {
    let mut out = vec![table_4_5a()?, table_4_5b()?];
    out.extend(peak_tables()?);
    Ok(out)
}
