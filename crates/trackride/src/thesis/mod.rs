//! The thesis's published results next to trackride's, as data: the reference tables
//! (embedded), the tolerances, the known deviations with their reasons, and one comparison
//! function per table or figure. The tests assert these comparisons and `trackride reproduce`
//! renders them, so both judge by the same rules, written once here.
//!
//! A comparison's [`Verdict`] is `Within` its tolerance, a `KnownDeviation` (beyond it, but
//! in a listed class of `tests/data/known_deviations_transmissibility.csv` or
//! `tests/data/known_deviations_absorbed_power.csv` whose reason and error band it fits), or
//! `Outside` (beyond it for no known reason).
//!
//! Where two readings of the thesis are possible (the shock-absorber linkage of Models
//! III/IV, [`LinkageReading`]), every table is computed under both, and the verdicts use the
//! reading that reproduces that table best (the lower median |error|); the statistics of the
//! other are kept beside them. A reading chosen this way describes the published numbers, not
//! the physics.
//!
//! - Tables 4.5a, 4.5b: [`table_4_5a`], [`table_4_5b`] (natural frequencies).
//! - Tables 4.6–4.11, 4.17: [`peak_tables`] (transmissibility peaks); Figs 4.19–4.31:
//!   [`transmissibility_curves`].
//! - Fig 4.18: [`linearization_check`] (local equivalent linearization against direct
//!   integration of the nonlinear model).
//! - Figs 4.5–4.14 and the conclusions of §6.2.2: [`transient_cases`], [`transient_findings`].
//! - Tables 5.2–5.5: [`tables_5_2_to_5_5`] (absorbed power at the driver's seat).

mod absorbed_power;
mod deviations;
mod error;
mod frequencies;
mod linearization_check;
mod mobility;
mod studies;
pub mod tables;
mod transients;
mod transmissibility;

pub use absorbed_power::{
    ABSORBED_POWER_BANDS_HZ, ABSORBED_POWER_SPEED_KMH, ABSORBED_POWER_TOLERANCE, AbsorbedPowerComparison,
    AbsorbedPowerEntry, AbsorbedPowerValues, absorbed_power_options, absorbed_power_values, tables_5_2_to_5_5,
};
pub use deviations::{
    ABSORBED_POWER_TABLES, DeviationClass, absorbed_power_deviation_classes, deviation_classes, known_deviation,
};
pub use error::ThesisError;
pub use frequencies::{TABLE_4_5A_TYPO, table_4_5a, table_4_5b};
pub use linearization_check::{
    FIG_4_18_BOUNDS, FIG_4_18_OUTPUTS, LinearizationCheck, LinearizationCheckCurve, LinearizationCheckRow,
    linearization_check,
};
pub use mobility::{
    MOBILITY_HEIGHTS_M, MOBILITY_ROUGHNESS_SCALES, MobilityCurves, mobility_pair_count, mobility_speeds_kmh,
    mobility_survey,
};
pub use studies::STUDIES;
pub use transients::{
    ContactCase, Expectation, Finding, FindingPair, FindingVerdict, SAME_RESPONSE_TOLERANCE, TIE_TOLERANCE,
    TRANSIENT_SPEEDS_KMH, TransientCase, TransientCaseKey, TransientCases, contact_model_case_count,
    contact_model_cases, transient_case_count, transient_cases, transient_findings,
};
pub use transmissibility::{
    PEAK_TABLES, PeakTable, TransmissibilityCurves, peak_comparisons, peak_table, peak_tables, transmissibility_curves,
};

/// The thesis's three M113 presets, in the order of its tables.
pub const VEHICLES: [&str; 3] = ["m113a1", "m113a2", "m113a1half"];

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
    /// The entry, e.g. `III m113a1 c=5000 hull_pitch low` or `IV m113a2 pasture vertical 10`
    /// (the label the known-deviation classes match).
    pub entry: String,
    /// The published value (transmissibility; a frequency in Hz for Tables 4.5a/b; an
    /// absorbed power in W for Tables 5.2–5.5); `None` where the thesis prints "overdamped".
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

/// The verdict of an entry beyond or within tolerance: within, or a known deviation if one
/// of `classes` matches the entry of `table` and holds its error, else outside.
pub(crate) fn judge(
    classes: &[DeviationClass],
    table: &str,
    entry: &str,
    error: Option<f64>,
    within: bool,
) -> (Verdict, Option<String>) {
    if within {
        return (Verdict::Within, None);
    }
    match known_deviation(classes, table, entry, error) {
        Some(c) => (Verdict::KnownDeviation, Some(c.reason.clone())),
        None => (Verdict::Outside, None),
    }
}

/// Every published table of frequencies and transmissibility peaks trackride compares, in
/// thesis order: 4.5a, 4.5b, 4.6–4.11, 4.17.
pub fn all_tables() -> Result<Vec<TableComparison>, ThesisError> {
    let mut out = vec![table_4_5a()?, table_4_5b()?];
    out.extend(peak_tables()?);
    Ok(out)
}
