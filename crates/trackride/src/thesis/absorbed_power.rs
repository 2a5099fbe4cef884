//! Tables 5.2–5.5: the average absorbed power at the driver's seat (vertical and fore-aft,
//! eq 5.7) of the nominal presets on the thesis's four random terrains at 15 km/h, summed over
//! 0.1–10 Hz and 0.1–20 Hz, one table per model.
//!
//! The verdicts use the harmonic reading of the random-input linearization
//! ([`absorbed_power_options`]): local equivalent coefficients per 0.1 Hz bin for the moving
//! vehicle's input of a fixed amplitude ([`HARMONIC_AMPLITUDE_M`], 1 inch), the reading that
//! reproduces these tables best. It is a finding about the published numbers, not a derivation
//! of eq 4.59; the physical, statistical reading and the linear model are computed beside it.

use super::deviations::{ABSORBED_POWER_TABLES, DeviationClass, absorbed_power_deviation_classes};
use super::error::Computing;
use super::tables::{Row, TABLES_5_2_TO_5_5};
use super::{Comparison, ThesisError, Verdict, judge};
use crate::model::{LinearDamping, ModelKind, RideModel};
use crate::numeric::parallel::*;
use crate::random_response::{HARMONIC_AMPLITUDE_M, RandomLinearization, RandomOptions};
use crate::ride::quality::{BandPower, RideQuality, ride_quality};
use crate::speed::Speed;
use crate::terrain::spectrum::TerrainSpectrum;
use crate::vehicle::Vehicle;
use serde::Serialize;
use std::collections::HashMap;

/// Relative tolerance of an entry of Tables 5.2–5.5 (a fraction: 10 %).
pub const ABSORBED_POWER_TOLERANCE: f64 = 0.10;

/// The speed of Tables 5.2–5.5, km/h.
pub const ABSORBED_POWER_SPEED_KMH: f64 = 15.0;

/// The bands the tables sum, Hz (lowest and highest bin centre): 0.1–10 and 0.1–20 Hz, the
/// `band_upper_hz` column of the data file.
pub const ABSORBED_POWER_BANDS_HZ: [(f64, f64); 2] = [(0.1, 10.0), (0.1, 20.0)];

/// The random-response options the verdicts of Tables 5.2–5.5 use: the harmonic reading at
/// [`HARMONIC_AMPLITUDE_M`] (the one closest to those tables), with the default 0.1 Hz bins to
/// 20 Hz and the default element options.
pub fn absorbed_power_options() -> RandomOptions {
    RandomOptions {
        linearization: RandomLinearization::Harmonic { amplitude_m: HARMONIC_AMPLITUDE_M },
        ..RandomOptions::default()
    }
}

/// One published entry of Tables 5.2–5.5 with trackride's values under several readings.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct AbsorbedPowerValues {
    /// Thesis table, `5.2` to `5.5`.
    pub table: String,
    /// The entry, `model vehicle terrain axis band` (the band's upper edge in Hz), e.g.
    /// `IV m113a2 pasture vertical 10`: the label the known-deviation classes match.
    pub entry: String,
    /// The published absorbed power, W.
    pub published_w: f64,
    /// trackride's absorbed power under each of the readings asked for, in their order, W.
    pub computed_w: Vec<f64>,
}

impl AbsorbedPowerValues {
    /// Relative error (computed − published)/published of reading `k`.
    pub fn error(&self, k: usize) -> Option<f64> {
        self.computed_w.get(k).map(|c| (c - self.published_w) / self.published_w)
    }
}

/// A case of the tables: (model, vehicle, terrain) cells.
type Case = (String, String, String);

/// One published row, read: its case, axis, band index and value.
struct Entry {
    table: String,
    case: Case,
    axis: String,
    band_upper: String,
    band: usize,
    published_w: f64,
}

impl Entry {
    fn read(row: &Row) -> Result<Entry, ThesisError> {
        let t = TABLES_5_2_TO_5_5;
        let cell = |k: &str| t.cell(row, k).map(str::to_string);
        let bad = |column: &str, value: &str| ThesisError::BadCell {
            file: t.file,
            column: column.into(),
            value: value.into(),
        };
        let band_upper = cell("band_upper_hz")?;
        let upper = t.number(row, "band_upper_hz")?;
        let band = ABSORBED_POWER_BANDS_HZ
            .iter()
            .position(|b| b.1 == upper)
            .ok_or_else(|| bad("band_upper_hz", &band_upper))?;
        let axis = cell("axis")?;
        if !matches!(axis.as_str(), "vertical" | "horizontal") {
            return Err(bad("axis", &axis));
        }
        Ok(Entry {
            table: cell("table")?,
            case: (cell("model")?, cell("vehicle")?, cell("terrain")?),
            axis,
            band_upper,
            band,
            published_w: t.number(row, "absorbed_power_w")?,
        })
    }

    fn label(&self) -> String {
        let (model, vehicle, terrain) = &self.case;
        format!("{model} {vehicle} {terrain} {} {}", self.axis, self.band_upper)
    }

    /// This entry's value in `q`, W.
    fn pick(&self, q: &RideQuality) -> Option<f64> {
        let b: &BandPower = q.bands.get(self.band)?;
        Some(if self.axis == "vertical" { b.vertical_w } else { b.horizontal_w })
    }
}

/// Ride quality of one case at [`ABSORBED_POWER_SPEED_KMH`] in [`ABSORBED_POWER_BANDS_HZ`],
/// under each of `readings`.
fn case_quality((model, vehicle, terrain): &Case, readings: &[RandomOptions]) -> Result<Vec<RideQuality>, ThesisError> {
    let name = format!("{vehicle} Model {model} {terrain}");
    let kind: ModelKind = model.parse().map_err(|_| ThesisError::BadCell {
        file: TABLES_5_2_TO_5_5.file,
        column: "model".into(),
        value: model.clone(),
    })?;
    let m = RideModel::new(&Vehicle::load(vehicle).computing(&name)?, kind).computing(&name)?;
    let spectrum = TerrainSpectrum::named(terrain).computing(&name)?;
    readings
        .iter()
        .map(|o| {
            ride_quality(&m, &spectrum, Speed::from_kmh(ABSORBED_POWER_SPEED_KMH), o, &ABSORBED_POWER_BANDS_HZ)
                .computing(&name)
        })
        .collect()
}

/// Every published entry of Tables 5.2–5.5, in file order, with trackride's values under each
/// of `readings` (the cases run in parallel, each case's readings in turn).
pub fn absorbed_power_values(readings: &[RandomOptions]) -> Result<Vec<AbsorbedPowerValues>, ThesisError> {
    let entries = TABLES_5_2_TO_5_5.rows().iter().map(Entry::read).collect::<Result<Vec<_>, _>>()?;
    let mut cases: Vec<&Case> = entries.iter().map(|e| &e.case).collect();
    cases.sort_unstable();
    cases.dedup();
    let computed: HashMap<&Case, Vec<RideQuality>> = cases
        .par_iter()
        .map(|&c| Ok((c, case_quality(c, readings)?)))
        .collect::<Vec<_>>()
        .into_iter()
        .collect::<Result<_, ThesisError>>()?;
    entries
        .iter()
        .map(|e| {
            let missing = || ThesisError::Missing { case: e.label(), what: "no value for the entry's band" };
            let computed_w = computed
                .get(&e.case)
                .ok_or_else(missing)?
                .iter()
                .map(|q| e.pick(q).ok_or_else(missing))
                .collect::<Result<_, _>>()?;
            Ok(AbsorbedPowerValues { table: e.table.clone(), entry: e.label(), published_w: e.published_w, computed_w })
        })
        .collect()
}

/// One published entry of Tables 5.2–5.5 judged.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct AbsorbedPowerEntry {
    /// Thesis table, `5.2` to `5.5`.
    pub table: String,
    /// The comparison with the verdict's reading ([`absorbed_power_options`]); values in W.
    pub comparison: Comparison,
    /// trackride's value with the linear model (nominal damping), W.
    pub linear_w: f64,
    /// trackride's value with the statistical (Gaussian equivalent) linearization, the
    /// physical reading, W.
    pub statistical_w: f64,
}

impl AbsorbedPowerEntry {
    /// Whether the entry is one of the tracked models (II, IV) on a rough terrain (pasture,
    /// plowed field, MVEE course) below 10 Hz: the entries the harmonic reading reproduces best.
    pub fn is_tracked_on_rough_terrain(&self) -> bool {
        let tokens: Vec<&str> = self.comparison.entry.split_whitespace().collect();
        matches!(tokens.as_slice(), ["II" | "IV", _, terrain, _, "10"] if *terrain != "belgian-pave")
    }
}

/// Tables 5.2–5.5 against trackride.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct AbsorbedPowerComparison {
    /// The random-response options of the verdicts ([`absorbed_power_options`]).
    pub options: RandomOptions,
    /// The data file's notes (how the tables were read).
    pub notes: Vec<String>,
    /// The known-deviation classes, in file order.
    pub classes: Vec<DeviationClass>,
    /// One per published entry, in file order.
    pub entries: Vec<AbsorbedPowerEntry>,
}

impl AbsorbedPowerComparison {
    /// (within, known deviation, outside) counts.
    pub fn counts(&self) -> (usize, usize, usize) {
        let n = |v: Verdict| self.entries.iter().filter(|e| e.comparison.verdict == v).count();
        (n(Verdict::Within), n(Verdict::KnownDeviation), n(Verdict::Outside))
    }
}

/// Tables 5.2–5.5 (192 entries) against trackride: the verdicts by [`absorbed_power_options`]
/// within [`ABSORBED_POWER_TOLERANCE`] or in a class of `known_deviations_absorbed_power.csv`,
/// with the linear model's and the statistical reading's values beside them.
pub fn tables_5_2_to_5_5() -> Result<AbsorbedPowerComparison, ThesisError> {
    let options = absorbed_power_options();
    let linear = RandomOptions { linearization: RandomLinearization::Linear(LinearDamping::Nominal), ..options };
    let statistical = RandomOptions { linearization: RandomLinearization::Statistical, ..options };
    let classes = absorbed_power_deviation_classes()?;
    let entries = absorbed_power_values(&[options, linear, statistical])?
        .into_iter()
        .map(|v| {
            let error = v.error(0);
            let within = error.is_some_and(|e| e.abs() <= ABSORBED_POWER_TOLERANCE);
            let (verdict, reason) = judge(&classes, ABSORBED_POWER_TABLES, &v.entry, error, within);
            let value = |k: usize| v.computed_w.get(k).copied().unwrap_or(f64::NAN);
            AbsorbedPowerEntry {
                comparison: Comparison {
                    entry: v.entry.clone(),
                    published: Some(v.published_w),
                    computed: v.computed_w.first().copied(),
                    error,
                    published_hz: None,
                    computed_hz: None,
                    tolerance: format!("{} %", 100.0 * ABSORBED_POWER_TOLERANCE),
                    verdict,
                    reason,
                },
                linear_w: value(1),
                statistical_w: value(2),
                table: v.table,
            }
        })
        .collect();
    Ok(AbsorbedPowerComparison {
        options,
        notes: TABLES_5_2_TO_5_5.notes().iter().map(|s| s.to_string()).collect(),
        classes,
        entries,
    })
}
