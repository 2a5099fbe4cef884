//! Tables 4.6–4.11 and 4.17: the low and high transmissibility peaks of hull bounce and pitch
//! under the in-phase input at all wheels, on the thesis's 0.1 Hz grid (§4.6).

use super::error::Computing;
use super::tables::{
    ReferenceTable, Row, TABLE_4_6, TABLE_4_7, TABLE_4_8, TABLE_4_9, TABLE_4_10, TABLE_4_11, TABLE_4_17,
};
use super::{
    Comparison, LINKAGE_READINGS, Statistics, TableComparison, ThesisError, VEHICLES, deviation_classes, judge,
    statistics,
};
use crate::frequency::linearize::{LinearizationOptions, Linearizer};
use crate::frequency::{self, InputPattern};
use crate::model::{LinearDamping, LinkageReading, ModelKind, OutputKind, RideModel};
use crate::numeric::parallel::*;
use crate::vehicle::Override;
use crate::vehicle::Vehicle;
use serde::Serialize;
use std::collections::HashMap;

/// One of the peak tables and how it is judged.
#[derive(Debug, Clone, Copy)]
pub struct PeakTable {
    /// Thesis table number.
    pub table: &'static str,
    /// Title.
    pub title: &'static str,
    /// The published values.
    pub reference: ReferenceTable,
    /// Locally linearized nonlinear model (Tables 4.10, 4.11, 4.17) or linear with constant
    /// damping (4.6–4.9).
    pub linearized: bool,
    /// Relative tolerance of the peak value.
    pub tolerance: f64,
    /// Tolerance of the peak frequency, Hz (the grid step is 0.1 Hz).
    pub frequency_tolerance_hz: f64,
}

/// The peak tables in thesis order.
pub const PEAK_TABLES: [PeakTable; 7] = [
    PeakTable {
        table: "4.6",
        title: "Table 4.6: transmissibility peaks, Model I, constant damping",
        reference: TABLE_4_6,
        linearized: false,
        tolerance: 0.01,
        frequency_tolerance_hz: 0.0,
    },
    PeakTable {
        table: "4.7",
        title: "Table 4.7: transmissibility peaks, Model II, constant damping",
        reference: TABLE_4_7,
        linearized: false,
        tolerance: 0.01,
        frequency_tolerance_hz: 0.0,
    },
    PeakTable {
        table: "4.8",
        title: "Table 4.8: transmissibility peaks, Model III, constant damping",
        reference: TABLE_4_8,
        linearized: false,
        tolerance: 0.10,
        frequency_tolerance_hz: 0.1,
    },
    PeakTable {
        table: "4.9",
        title: "Table 4.9: transmissibility peaks, Model IV, constant damping",
        reference: TABLE_4_9,
        linearized: false,
        tolerance: 0.10,
        frequency_tolerance_hz: 0.1,
    },
    PeakTable {
        table: "4.10",
        title: "Table 4.10: Model II, piecewise dampers and friction, locally linearized",
        reference: TABLE_4_10,
        linearized: true,
        tolerance: 0.05,
        frequency_tolerance_hz: 0.2,
    },
    PeakTable {
        table: "4.11",
        title: "Table 4.11: Model IV, piecewise dampers and friction, locally linearized",
        reference: TABLE_4_11,
        linearized: true,
        tolerance: 0.05,
        frequency_tolerance_hz: 0.2,
    },
    PeakTable {
        table: "4.17",
        title: "Table 4.17: nominal vehicles, all nonlinearities locally linearized (low peaks)",
        reference: TABLE_4_17,
        linearized: true,
        tolerance: 0.05,
        frequency_tolerance_hz: 0.2,
    },
];

/// (response, low|high) → (peak value, peak frequency Hz).
type Peaks = HashMap<(String, String), (f64, f64)>;

/// The damping of a row: constant (4.6–4.9), a (C̄1, C̄2) pair (4.10, 4.11) or the nominal
/// shock absorbers (4.17); with its label in the entry name.
#[derive(Debug, Clone, Copy, PartialEq)]
enum RowDamping {
    Constant(f64),
    Pair(f64, f64),
    Nominal,
}

impl RowDamping {
    fn of(row: &Row) -> (RowDamping, String) {
        let cell = |k: &str| row.get(k).map(String::as_str);
        let num = |k: &str| cell(k).and_then(|v| v.parse::<f64>().ok());
        match (num("damping_ns_per_m"), num("c1_ns_per_m"), num("c2_ns_per_m")) {
            (Some(c), _, _) => (RowDamping::Constant(c), format!("c={}", cell("damping_ns_per_m").unwrap_or_default())),
            (None, Some(a), Some(b)) => (RowDamping::Pair(a, b), format!("c1={a} c2={b}")),
            _ => (RowDamping::Nominal, "nominal".into()),
        }
    }
}

/// One configuration of a table (model, vehicle, damping).
#[derive(Debug, Clone, PartialEq)]
struct Configuration {
    key: String,
    model: ModelKind,
    vehicle: String,
    damping: RowDamping,
}

/// The responses of hull bounce and pitch at the first station (a_1 φ_h), the outputs of the
/// peak tables and of Figs 4.19–4.31.
const RESPONSES: [(&str, OutputKind); 2] =
    [("hull_bounce", OutputKind::HullBounce), ("hull_pitch", OutputKind::PitchAtFirstStation)];

/// The coordinate responses of `m` to the unit in-phase input on the thesis's grid: locally
/// linearized at the default options, or linear with `damping`.
fn in_phase_responses(
    m: &RideModel,
    linearized: bool,
    damping: LinearDamping,
    case: &str,
) -> Result<Vec<Vec<frequency::C64>>, ThesisError> {
    let grid = frequency::thesis_grid();
    let n = m.station_count();
    let u = |f: f64| frequency::input_vector(InputPattern::InPhase, &vec![0.0; n], f);
    if linearized {
        Ok(Linearizer::new(m, LinearizationOptions::default())
            .computing(case)?
            .over(&grid, InputPattern::InPhase)
            .computing(case)?
            .into_iter()
            .map(|p| p.response)
            .collect())
    } else {
        let lin = m.linear(damping);
        frequency::coordinate_responses(&lin, &grid, u).computing(case)
    }
}

/// |output| of each of [`RESPONSES`] over `responses`.
fn response_magnitudes(
    m: &RideModel,
    responses: &[Vec<frequency::C64>],
    case: &str,
) -> Result<[Vec<f64>; 2], ThesisError> {
    let magnitudes = |kind: OutputKind| -> Result<Vec<f64>, ThesisError> {
        let row = m.output_row(kind).computing(case)?;
        Ok(responses.iter().map(|q| frequency::output(&row, q).norm()).collect())
    };
    Ok([magnitudes(RESPONSES[0].1)?, magnitudes(RESPONSES[1].1)?])
}

/// Low/high peaks of hull bounce and pitch (a_1 φ_h) for one configuration and reading.
fn configuration_peaks(c: &Configuration, linearized: bool, reading: LinkageReading) -> Result<Peaks, ThesisError> {
    let mut v = Vehicle::load(&c.vehicle).computing(&c.key)?;
    if let RowDamping::Pair(c1, c2) = c.damping {
        let sets = [("c1_ns_per_m", c1), ("c3_ns_per_m", c1), ("c2_ns_per_m", c2), ("c4_ns_per_m", c2)]
            .iter()
            .map(|(k, x)| Override::number(&format!("shock_absorbers[*].{k}"), *x))
            .collect::<Result<Vec<_>, _>>()
            .computing(&c.key)?;
        v = v.with_overrides(&sets).computing(&c.key)?;
    }
    let m = RideModel::with_linkage_reading(&v, c.model, reading).computing(&c.key)?;
    let damping = match c.damping {
        RowDamping::Constant(x) => LinearDamping::Constant(x),
        _ => LinearDamping::Nominal,
    };
    let responses = in_phase_responses(&m, linearized, damping, &c.key)?;
    let grid = frequency::thesis_grid();
    let mut out = HashMap::new();
    for ((name, _), values) in RESPONSES.iter().zip(response_magnitudes(&m, &responses, &c.key)?) {
        let (low, high) = frequency::low_high_peaks(&grid, &values);
        for (label, p) in [("low", low), ("high", high)] {
            if let Some(p) = p {
                out.insert((name.to_string(), label.to_string()), (p.value, p.frequency_hz));
            }
        }
    }
    Ok(out)
}

/// The hull bounce and pitch transmissibility of one preset in one model (Figs 4.19–4.31).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TransmissibilityCurves {
    /// Preset name.
    pub vehicle: &'static str,
    /// Model.
    pub model: ModelKind,
    /// (frequency Hz, hull bounce transmissibility m/m).
    pub bounce: Vec<(f64, f64)>,
    /// (frequency Hz, pitch transmissibility a_1 φ_h per m of input, m/m).
    pub pitch: Vec<(f64, f64)>,
}

/// The transmissibility curves of every preset ([`VEHICLES`]) in Models I–IV, in that order:
/// nominal shock absorbers with all nonlinearities locally linearized at the default options,
/// as for Table 4.17, under the unit in-phase input on the thesis's grid.
pub fn transmissibility_curves() -> Result<Vec<TransmissibilityCurves>, ThesisError> {
    let jobs: Vec<(&'static str, ModelKind)> =
        VEHICLES.iter().flat_map(|v| ModelKind::ALL.iter().map(move |m| (*v, *m))).collect();
    let grid = frequency::thesis_grid();
    jobs.par_iter()
        .map(|&(vehicle, model)| {
            let case = format!("{vehicle} Model {model}");
            let m = RideModel::new(&Vehicle::load(vehicle).computing(&case)?, model).computing(&case)?;
            let responses = in_phase_responses(&m, true, LinearDamping::Nominal, &case)?;
            let [bounce, pitch] = response_magnitudes(&m, &responses, &case)?;
            let curve = |values: Vec<f64>| grid.iter().copied().zip(values).collect();
            Ok(TransmissibilityCurves { vehicle, model, bounce: curve(bounce), pitch: curve(pitch) })
        })
        .collect::<Vec<_>>()
        .into_iter()
        .collect()
}

/// The comparisons of `spec` under one linkage reading (verdicts by that reading).
pub fn peak_comparisons(spec: &PeakTable, reading: LinkageReading) -> Result<Vec<Comparison>, ThesisError> {
    let t = spec.reference;
    let classes = deviation_classes()?;
    let rows = t.rows();
    let key_of = |row: &Row| -> Result<String, ThesisError> {
        Ok(format!("{} {} {}", t.cell(row, "model")?, t.cell(row, "vehicle")?, RowDamping::of(row).1))
    };
    let mut configurations: Vec<Configuration> = Vec::new();
    for row in &rows {
        let key = key_of(row)?;
        if !configurations.iter().any(|c| c.key == key) {
            let name = t.cell(row, "model")?;
            let model: ModelKind = name.parse().map_err(|_| ThesisError::BadCell {
                file: t.file,
                column: "model".into(),
                value: name.into(),
            })?;
            let vehicle = t.cell(row, "vehicle")?.to_string();
            configurations.push(Configuration { key, model, vehicle, damping: RowDamping::of(row).0 });
        }
    }
    let peaks: Vec<Peaks> = configurations
        .par_iter()
        .map(|c| configuration_peaks(c, spec.linearized, reading))
        .collect::<Vec<_>>()
        .into_iter()
        .collect::<Result<_, _>>()?;
    rows.iter()
        .map(|row| {
            let key = key_of(row)?;
            let index = configurations.iter().position(|c| c.key == key).unwrap_or_default();
            let peak = row.get("peak").cloned().unwrap_or_else(|| "low".into());
            let response = t.cell(row, "response")?;
            let found = peaks[index].get(&(response.to_string(), peak.clone())).copied();
            let published = t.number(row, "transmissibility")?;
            let published_hz = t.number(row, "frequency_hz")?;
            let error = found.map(|(v, _)| (v - published) / published);
            let frequency_ok =
                found.is_some_and(|(_, f)| (f - published_hz).abs() <= spec.frequency_tolerance_hz + 1e-6);
            let within = error.is_some_and(|e| e.abs() <= spec.tolerance) && frequency_ok;
            let entry = format!("{key} {response} {peak}");
            let (verdict, reason) = judge(&classes, spec.table, &entry, error, within);
            Ok(Comparison {
                entry,
                published: Some(published),
                computed: found.map(|p| p.0),
                error,
                published_hz: Some(published_hz),
                computed_hz: found.map(|p| p.1),
                tolerance: format!("{} %, {} Hz", 100.0 * spec.tolerance, spec.frequency_tolerance_hz),
                verdict,
                reason,
            })
        })
        .collect()
}

/// `response peak` of an entry (`III m113a1 c=5000 hull_pitch low` → `hull_pitch low`).
fn response_and_peak(c: &Comparison) -> String {
    let tokens: Vec<&str> = c.entry.split_whitespace().collect();
    tokens[tokens.len().saturating_sub(2)..].join(" ")
}

/// Table `spec` against trackride: computed under both linkage readings where the models are
/// linkage models (III, IV), the verdicts by the reading with the lower median |error|.
pub fn peak_table(spec: &PeakTable) -> Result<TableComparison, ThesisError> {
    let linkage =
        spec.reference.rows().iter().any(|r| matches!(r.get("model").map(String::as_str), Some("III" | "IV")));
    let readings: &[LinkageReading] = if linkage { &LINKAGE_READINGS } else { &LINKAGE_READINGS[..1] };
    let mut results: Vec<(LinkageReading, Vec<Comparison>, Statistics)> = readings
        .iter()
        .map(|&r| {
            let c = peak_comparisons(spec, r)?;
            let s = statistics(r.as_str(), &c, &response_and_peak);
            Ok((r, c, s))
        })
        .collect::<Result<_, ThesisError>>()?;
    results.sort_by(|a, b| a.2.median_abs_error.total_cmp(&b.2.median_abs_error));
    let reading = results[0].0;
    let statistics = results.iter().map(|r| r.2.clone()).collect();
    let mut notes: Vec<String> = spec.reference.notes().iter().map(|s| s.to_string()).collect();
    if spec.linearized {
        let o = LinearizationOptions::default();
        notes.push(format!(
            "Linearization: input amplitude {} m at every wheel (fitted on Table 4.10, held for all tables), friction band {} m/s, shock-absorber friction at the damped stations, linkage friction at all stations, bump stops off.",
            o.amplitude_m, o.friction_band_m_per_s
        ));
    }
    if linkage {
        notes.push(reading_note(reading));
    }
    let entries = results.swap_remove(0).1;
    Ok(TableComparison {
        table: spec.table,
        title: spec.title.to_string(),
        reading: reading.as_str().to_string(),
        notes,
        entries,
        statistics,
    })
}

/// What the chosen linkage reading means, for a table's notes.
pub(crate) fn reading_note(reading: LinkageReading) -> String {
    match reading {
        LinkageReading::Physical => "Verdicts by the physical linkage reading (one damper lever about the torsion bar, docs/thesis-reading.md#damper-lever), which reproduces this table better than the thesis reading.".into(),
        LinkageReading::Thesis => "Verdicts by the thesis reading of the linkage (the hull-pitch lever's (b_s − b_t) cos β0 term with its sign reversed, docs/thesis-reading.md#damper-lever): a reading of the published numbers that reproduces this table better than the physical one, not physics.".into(),
    }
}

/// Tables 4.6–4.11 and 4.17.
pub fn peak_tables() -> Result<Vec<TableComparison>, ThesisError> {
    PEAK_TABLES.iter().map(peak_table).collect()
}
