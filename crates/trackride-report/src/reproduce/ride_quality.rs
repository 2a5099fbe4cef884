//! Chapter 5 of the thesis in `trackride reproduce`: ride quality at the driver's seat over the
//! thesis's random terrains. Tables 5.2–5.5 (absorbed power at 15 km/h, with bar charts of
//! thesis against trackride), absorbed power against speed (the quantities of Tables 5.6–5.13
//! and Figs 5.5–5.13, for all four models) and the ride-limited speed (6 W), also against the
//! terrain's roughness. The two readings of the random response are kept apart and every
//! section names its own: Tables 5.2–5.5, compared with the published values by
//! [`thesis::tables_5_2_to_5_5`], use the harmonic reading of
//! [`thesis::absorbed_power_options`] (the one closest to those tables); the results without a
//! published value (absorbed power against speed, the ride-limited speed) use the physical,
//! statistical reading of [`physical_options`], the default of `trackride ride` and
//! `trackride ride-limit`, so that they are what those commands print.

use super::{ABSORBED_POWER_ID, Placed, Section, VEHICLES, failure, models_for, pct};
use crate::Error;
use crate::html::Figure;
use crate::output::{TextTable, sig};
use crate::plot::{Axis, BarSeries, Chart, Series, Style};
use rayon::prelude::*;
use std::collections::HashMap;
use trackride::model::ModelKind;
use trackride::random_response::{RandomLinearization, RandomOptions};
use trackride::ride::limit::{DEFAULT_LIMIT_W, PowerLimit, RoughnessPoint, ride_limit_curve};
use trackride::ride::quality::{BandPower, ride_quality};
use trackride::speed::Speed;
use trackride::terrain::spectrum::TerrainSpectrum;
use trackride::thesis::{self, ABSORBED_POWER_TOLERANCE, AbsorbedPowerComparison, Verdict};

/// Section id of absorbed power against speed.
pub(super) const VS_SPEED_ID: &str = "absorbed_power_vs_speed";
/// Section id of the ride-limited speed.
pub(super) const LIMIT_ID: &str = "ride_limited_speed";

/// The thesis's four random terrains (Table 3.2), in the order of its tables.
const TERRAINS: [&str; 4] = ["belgian-pave", "pasture", "plowed-field", "mvee-random"];
/// The band of Tables 5.6–5.13 and of the ride-limited speed, Hz.
const BAND_HZ: (f64, f64) = (0.1, 10.0);
/// The speeds of Tables 5.6–5.13, km/h.
const SPEEDS_KMH: [f64; 8] = [5.0, 10.0, 15.0, 20.0, 25.0, 30.0, 35.0, 40.0];

/// The speed sweep of the ride-limited speed, km/h: that of `trackride ride-limit` by default,
/// so that the report's speeds and windows are the command's.
fn limit_speeds() -> Result<Vec<f64>, Error> {
    trackride::ride::limit::DEFAULT_SPEEDS_KMH
        .parse::<trackride::grid::Grid>()
        .map(|g| g.0)
        .map_err(|e| Error::Failed(e.to_string()))
}
/// The terrain whose roughness is scaled for the ride-limited speed against roughness.
const ROUGHNESS_TERRAIN: &str = "pasture";

/// The options of the results without a published thesis value: the physical reading (the
/// statistical linearization, which agrees with direct integration of the nonlinear model to
/// 2 %), with the bins and element options of [`thesis::absorbed_power_options`]: the options
/// of `trackride ride` and `trackride ride-limit` by default.
fn physical_options() -> RandomOptions {
    RandomOptions { linearization: RandomLinearization::Statistical, ..thesis::absorbed_power_options() }
}

/// The label of a section's reading, for titles and first notes.
fn reading_label(o: &RandomOptions) -> &'static str {
    match o.linearization {
        RandomLinearization::Statistical => "statistical reading",
        RandomLinearization::Harmonic { .. } => "harmonic reading",
        RandomLinearization::Thesis => "thesis's eq 4.59 reading",
        RandomLinearization::Linear(_) => "linear model",
    }
}

/// The options of absorbed power in [`BAND_HZ`] only: [`physical_options`], with the bins
/// ending at the band's top where that changes no value in the band. The per-bin readings (the
/// harmonic and the thesis's, the linear model) compute each bin independently of the others;
/// the statistical reading's coefficients depend on the whole spectrum, so it keeps every bin,
/// as does any other reading.
fn band_options() -> RandomOptions {
    let o = physical_options();
    match o.linearization {
        RandomLinearization::Thesis | RandomLinearization::Harmonic { .. } | RandomLinearization::Linear(_) => {
            RandomOptions { max_hz: BAND_HZ.1.min(o.max_hz), ..o }
        }
        _ => o,
    }
}

/// The options of the ride-limited speed (whose criterion sums [`BAND_HZ`]): those of
/// [`band_options`], the bins ending at the band's top where that changes no value in it.
fn limit_options() -> RandomOptions {
    band_options()
}

/// One sentence on how the random response is computed with `o`, for the notes.
pub(super) fn reading(o: &RandomOptions) -> String {
    let how = match o.linearization {
        RandomLinearization::Thesis => {
            "the thesis's reading of eq 4.59 (local equivalent coefficients per bin for the bin-rms input amplitude)"
                .to_string()
        }
        RandomLinearization::Harmonic { amplitude_m } => format!(
            "the harmonic reading (local equivalent coefficients per bin for the moving vehicle's input of fixed amplitude {amplitude_m} m)"
        ),
        RandomLinearization::Linear(d) => format!("the linear model with {d:?} damping"),
        // The statistical reading, and any the library adds.
        other => {
            if other == RandomLinearization::Statistical {
                "statistical (Gaussian equivalent) linearization from the total rms response".to_string()
            } else {
                format!("the {other:?} linearization")
            }
        }
    };
    format!(
        "{how}, {} Hz bins up to {} Hz, friction band {} m/s, bump stops {}",
        o.step_hz,
        o.max_hz,
        o.elements.friction_band_m_per_s,
        format!("{:?}", o.elements.bump_stops).to_lowercase()
    )
}

/// A built-in terrain spectrum by name.
fn terrain(name: &str) -> Result<TerrainSpectrum, Error> {
    TerrainSpectrum::named(name).map_err(|e| Error::Failed(e.to_string()))
}

/// The thesis's figure and tables of the absorbed power of `model` against speed, for the
/// captions.
fn thesis_reference(model: ModelKind) -> &'static str {
    match model {
        ModelKind::III => " (cf. Fig 5.5 and Tables 5.6-5.9)",
        ModelKind::IV => " (cf. Fig 5.13 and Tables 5.10-5.13)",
        ModelKind::I | ModelKind::II => " (the thesis shows Models III and IV only)",
    }
}

/// (table, model, vehicle, terrain) → (thesis, trackride) vertical absorbed power 0.1–10 Hz, W.
type VerticalValues<'a> = HashMap<(&'a str, &'a str, &'a str, &'a str), (f64, f64)>;

/// Tables 5.2–5.5 as the library judged them ([`thesis::tables_5_2_to_5_5`]): absorbed power at
/// the driver's seat at 15 km/h, and one bar chart per model of the vertical 0.1–10 Hz values,
/// thesis against trackride.
pub(super) fn absorbed_power_tables() -> Result<(Section, Vec<Placed>), Error> {
    let t = thesis::tables_5_2_to_5_5().map_err(failure)?;
    let mut table = TextTable::new(&[
        "table",
        "model",
        "vehicle",
        "terrain",
        "axis",
        "band_hz",
        "thesis_w",
        "trackride_w",
        "error_pct",
        "linear_w",
        "linear_error_pct",
        "statistical_w",
        "statistical_error_pct",
        "status",
    ]);
    let mut vertical: VerticalValues = HashMap::new();
    for e in &t.entries {
        let c = &e.comparison;
        // `IV m113a2 pasture vertical 10`
        let [model, vehicle, terrain, axis, band] = c.entry.split_whitespace().collect::<Vec<_>>()[..] else {
            return Err(Error::Failed(format!("Tables 5.2-5.5: unexpected entry `{}`", c.entry)));
        };
        let (Some(published), Some(ours)) = (c.published, c.computed) else {
            return Err(Error::Failed(format!("Tables 5.2-5.5: `{}` has no value", c.entry)));
        };
        if axis == "vertical" && band == "10" {
            vertical.insert((e.table.as_str(), model, vehicle, terrain), (published, ours));
        }
        let relative = |w: f64| pct((w - published) / published);
        table.push(vec![
            e.table.clone(),
            model.into(),
            vehicle.into(),
            terrain.into(),
            axis.into(),
            format!("0.1-{band}"),
            published.to_string(),
            sig(ours, 4),
            relative(ours),
            sig(e.linear_w, 4),
            relative(e.linear_w),
            sig(e.statistical_w, 4),
            relative(e.statistical_w),
            c.verdict.as_str().into(),
        ]);
    }
    let section = Section {
        id: ABSORBED_POWER_ID,
        title: format!("Tables 5.2-5.5: absorbed power at the driver's seat, 15 km/h ({})", reading_label(&t.options)),
        notes: absorbed_power_notes(&t),
        table,
        statuses: t.entries.iter().map(|e| e.comparison.verdict).collect(),
    };
    Ok((section, vertical_bars(&vertical)))
}

/// The notes of Tables 5.2–5.5: the readings, the data file's notes, the tolerance and the
/// known-deviation classes, and the counts within tolerance.
fn absorbed_power_notes(t: &AbsorbedPowerComparison) -> Vec<String> {
    let mut notes = vec![format!(
        "Reading: the {} (trackride_w), chosen because it reproduces these published tables best; the statistical_w column is the physical, statistical reading (the default of trackride ride, used by the sections without published values below) and linear_w the linear model.",
        reading_label(&t.options)
    )];
    notes.extend(t.notes.iter().cloned());
    notes.push(format!(
        "trackride: {}; 'linear' is the linear model with nominal damping; 'statistical' the Gaussian equivalent linearization from the total rms response (the reading that agrees with direct integration over a synthesized terrain, 2 % for the A1 Model IV on pasture, where the thesis's own value is 30 % higher). Tolerance {:.0} %, as in the tests; known deviations are the classes of tests/data/known_deviations_absorbed_power.csv:",
        reading(&t.options),
        100.0 * ABSORBED_POWER_TOLERANCE
    ));
    for class in &t.classes {
        // `models vehicles terrains axes bands`, each a `|` list or `*`.
        let fields: Vec<&str> = class.entry.split_whitespace().collect();
        let field = |k: usize| fields.get(k).copied().unwrap_or("*");
        let (lo, hi) = class.error_band_pct;
        notes.push(format!(
            "Known deviation (models {}, vehicles {}, terrains {}, {} axis, band to {} Hz; errors {lo} to {hi} %): {}",
            field(0),
            field(1),
            field(2),
            field(3),
            field(4),
            class.reason
        ));
    }
    let within = t.entries.iter().filter(|e| e.comparison.verdict == Verdict::Within).count();
    let tracked: Vec<bool> = t
        .entries
        .iter()
        .filter(|e| e.is_tracked_on_rough_terrain())
        .map(|e| e.comparison.verdict == Verdict::Within)
        .collect();
    notes.push(format!(
        "Within {:.0} %: {within} of {} entries; those of the tracked models (II, IV) on the rough terrains (pasture, plowed field, MVEE) below 10 Hz: {} of {}.",
        100.0 * ABSORBED_POWER_TOLERANCE,
        t.entries.len(),
        tracked.iter().filter(|w| **w).count(),
        tracked.len()
    ));
    notes.push("Eq 4.59 as printed (per-bin rms amplitudes, sub-millimetre) gives medians of 31 / 27 / 59 / 54 %: friction's equivalent damping then dominates. The harmonic reading's fixed amplitude is a finding about the published numbers (see the count of the tracked models above), not a derivation of eq 4.59.".into());
    notes
}

/// One grouped bar chart per table (model) of Tables 5.2–5.5: per terrain, the vertical
/// absorbed power 0.1–10 Hz of each preset, the thesis's (light) beside trackride's (solid).
fn vertical_bars(values: &VerticalValues) -> Vec<Placed> {
    let mut tables: Vec<(&str, &str)> = values.keys().map(|(t, m, _, _)| (*t, *m)).collect();
    tables.sort_unstable();
    tables.dedup();
    tables
        .into_iter()
        .map(|(table_no, model)| {
            let mut bars = Vec::new();
            for (k, vehicle) in VEHICLES.iter().enumerate() {
                let pick = |thesis: bool| -> Vec<f64> {
                    TERRAINS
                        .iter()
                        .map(|t| values.get(&(table_no, model, vehicle, t)).map_or(f64::NAN, |v| if thesis { v.0 } else { v.1 }))
                        .collect()
                };
                bars.push(BarSeries { label: format!("{vehicle} thesis"), values: pick(true), colour: k, light: true });
                bars.push(BarSeries { label: format!("{vehicle} trackride"), values: pick(false), colour: k, light: false });
            }
            let chart = Chart::grouped_bars(
                format!("Model {model}: vertical absorbed power 0.1-10 Hz at 15 km/h (Table {table_no})"),
                "terrain",
                TERRAINS.iter().map(|t| t.to_string()).collect(),
                Axis::log("vertical absorbed power, 0.1-10 Hz (W)"),
                bars,
            );
            let figure = Figure {
                id: format!("absorbed_power_bars_model_{}", model.to_ascii_lowercase()),
                caption: format!("Vertical absorbed power at the driver's seat (0.1-10 Hz) at 15 km/h of the three presets in Model {model} on each terrain: the thesis's Table {table_no} (light bars) beside trackride's values (solid bars in the same colour), log scale."),
                chart,
            };
            (ABSORBED_POWER_ID, figure)
        })
        .collect()
}

/// One case of absorbed power against speed.
struct SpeedCase {
    model: ModelKind,
    vehicle: &'static str,
    terrain: &'static str,
    speed_kmh: f64,
    power: BandPower,
}

/// Absorbed power 0.1–10 Hz of every model × preset × terrain × speed, in that order.
fn speed_cases() -> Result<Vec<SpeedCase>, Error> {
    let options = band_options();
    let mut jobs = Vec::new();
    for model in ModelKind::ALL {
        for vehicle in VEHICLES {
            for terrain_name in TERRAINS {
                jobs.extend(SPEEDS_KMH.iter().map(|&speed_kmh| (model, vehicle, terrain_name, speed_kmh)));
            }
        }
    }
    jobs.into_par_iter()
        .map(|(model, vehicle, terrain_name, speed_kmh)| {
            let m = models_for(vehicle, model)?;
            let failed =
                |e: String| Error::Failed(format!("{vehicle} Model {model} {terrain_name} {speed_kmh} km/h: {e}"));
            let q = ride_quality(&m, &terrain(terrain_name)?, Speed::from_kmh(speed_kmh), &options, &[BAND_HZ])
                .map_err(|e| failed(e.to_string()))?;
            let power = q.bands.into_iter().next().ok_or_else(|| failed("no band".into()))?;
            Ok(SpeedCase { model, vehicle, terrain: terrain_name, speed_kmh, power })
        })
        .collect()
}

/// Absorbed power at the driver's seat against speed for all models, presets and terrains
/// (the quantities of Tables 5.6–5.13, not transcribed here), with one figure of
/// the total per model × preset.
pub(super) fn absorbed_power_vs_speed() -> Result<(Section, Vec<Placed>), Error> {
    let cases = speed_cases()?;
    let mut table =
        TextTable::new(&["model", "vehicle", "terrain", "speed_kmh", "vertical_w", "horizontal_w", "total_w"]);
    for c in &cases {
        table.push(vec![
            c.model.to_string(),
            c.vehicle.into(),
            c.terrain.into(),
            sig(c.speed_kmh, 3),
            sig(c.power.vertical_w, 4),
            sig(c.power.horizontal_w, 4),
            sig(c.power.total_w, 4),
        ]);
    }
    let mut figures = Vec::new();
    for model in ModelKind::ALL {
        for vehicle in VEHICLES {
            figures.push((VS_SPEED_ID, speed_figure(&cases, model, vehicle)));
        }
    }
    let notes = vec![
        format!(
            "Reading: the {}, the physical one (it agrees with direct integration of the nonlinear model over a synthesized terrain to 2 %) and the default of trackride ride: these values have no published counterpart here, so they are not computed with the harmonic reading that Tables 5.2-5.5 are compared in. `trackride ride --vehicle V --model M --terrain T --speeds 5:40:5` prints them (total_10hz_w).",
            reading_label(&band_options())
        ),
        "Absorbed power at the driver's seat over 0.1-10 Hz (vertical, fore-aft and their sum, eq 5.7) of every model and preset on the thesis's four terrains from 5 to 40 km/h: the quantities of the thesis's Tables 5.6-5.9 (Model III) and 5.10-5.13 (Model IV) and Figs 5.5-5.13.".into(),
        "The thesis's values of those tables are not part of this repository's reference data (docs/thesis-reading.md#tables-not-transcribed), so only trackride's values are shown, without verdicts.".into(),
        format!("Random response: {}.", reading(&band_options())),
    ];
    let section = Section {
        id: VS_SPEED_ID,
        title: format!(
            "Tables 5.6-5.13: absorbed power at the driver's seat against speed, 0.1-10 Hz ({})",
            reading_label(&band_options())
        ),
        notes,
        table,
        statuses: Vec::new(),
    };
    Ok((section, figures))
}

/// Total absorbed power against speed of one model and preset, a series per terrain.
fn speed_figure(cases: &[SpeedCase], model: ModelKind, vehicle: &str) -> Figure {
    let series = TERRAINS
        .iter()
        .enumerate()
        .map(|(k, terrain_name)| {
            let points = cases
                .iter()
                .filter(|c| c.model == model && c.vehicle == vehicle && c.terrain == *terrain_name)
                .map(|c| (c.speed_kmh, c.power.total_w))
                .collect();
            Series::line(*terrain_name, points, k)
        })
        .flat_map(|s| [s.clone(), Series { label: String::new(), ..s.styled(Style::Markers) }])
        .collect();
    Figure {
        id: format!("absorbed_power_vs_speed_{vehicle}_model_{}", model.as_str().to_ascii_lowercase()),
        caption: format!(
            "Total absorbed power (vertical + fore-aft, 0.1-10 Hz) at the driver's seat of the {vehicle}, Model {model}, against speed on the thesis's four terrains{}, log scale; {}.",
            thesis_reference(model),
            reading_label(&band_options())
        ),
        chart: Chart::new(
            format!(
                "{vehicle} Model {model}: total absorbed power at the driver's seat, 0.1-10 Hz ({})",
                reading_label(&band_options())
            ),
            Axis::linear("speed (km/h)"),
            Axis::log("total absorbed power (W)"),
            series,
        ),
    }
}

/// One ride-limited-speed case: model, preset, terrain and roughness scale, with its result.
struct LimitCase {
    model: ModelKind,
    vehicle: &'static str,
    terrain: &'static str,
    point: RoughnessPoint,
}

/// The roughness scales of the curve against roughness: 0.02 to 0.78, geometric (16 points,
/// 28 % apart, 13 % in rms elevation); scale 1 is the main table's row.
fn roughness_scales() -> Vec<f64> {
    (0..16).map(|k| 0.02 * 50f64.powf(k as f64 / 16.0)).collect()
}

/// The ride-limited speed of every model × preset × terrain (roughness scale 1), then Model IV
/// of each preset on the scaled [`ROUGHNESS_TERRAIN`].
fn limit_cases() -> Result<Vec<LimitCase>, Error> {
    let mut jobs = Vec::new();
    for model in ModelKind::ALL {
        for vehicle in VEHICLES {
            jobs.extend(TERRAINS.iter().map(|t| (model, vehicle, *t, 1.0)));
        }
    }
    for vehicle in VEHICLES {
        jobs.extend(roughness_scales().into_iter().map(|s| (ModelKind::IV, vehicle, ROUGHNESS_TERRAIN, s)));
    }
    let options = limit_options();
    let speeds = limit_speeds()?;
    jobs.into_par_iter()
        .map(|(model, vehicle, terrain_name, scale)| {
            let m = models_for(vehicle, model)?;
            let failed = |e: String| Error::Failed(format!("{vehicle} Model {model} {terrain_name} x{scale}: {e}"));
            let curve = ride_limit_curve(
                &m,
                &terrain(terrain_name)?,
                &options,
                &PowerLimit { limit_w: DEFAULT_LIMIT_W, band_hz: BAND_HZ },
                &speeds,
                &[scale],
            )
            .map_err(|e| failed(e.to_string()))?;
            let point = curve.into_iter().next().ok_or_else(|| failed("no point".into()))?;
            Ok(LimitCase { model, vehicle, terrain: terrain_name, point })
        })
        .collect()
}

/// The ride-limited speed of a case for the figure, km/h: `None` when the power is above the
/// limit already at the lowest speed or stays below it up to the highest.
fn limited_speed(point: &RoughnessPoint) -> Option<f64> {
    if point.limit.above_at_lowest { None } else { point.limit.speed_kmh }
}

/// The ride-limited speed (6 W total, 0.1–10 Hz) of every model, preset and terrain, and its
/// curve against roughness for Model IV on the scaled pasture.
pub(super) fn ride_limited_speed() -> Result<(Section, Vec<Placed>), Error> {
    let speeds = limit_speeds()?;
    let cases = limit_cases()?;
    let mut notes = limit_notes(&cases, &speeds);
    let figure = roughness_figure(&cases, &speeds);
    if figure.is_none() {
        notes.push(format!("No scaled {ROUGHNESS_TERRAIN} reaches the limit within the speed range: no figure."));
    }
    let section = Section {
        id: LIMIT_ID,
        title: format!(
            "Ride-limited speed ({DEFAULT_LIMIT_W} W absorbed power, 0.1-10 Hz, {})",
            reading_label(&limit_options())
        ),
        notes,
        table: limit_table(&cases, &speeds),
        statuses: Vec::new(),
    };
    Ok((section, figure.map(|f| (LIMIT_ID, f)).into_iter().collect()))
}

/// The table of the ride-limited speeds, as `trackride ride-limit` prints them (the speed, every
/// window over the limit and the note), with the power at both ends of the sweep.
fn limit_table(cases: &[LimitCase], speeds: &[f64]) -> TextTable {
    let (lowest, highest) = (speeds[0], speeds[speeds.len() - 1]);
    let mut table = TextTable { header: Vec::new(), rows: Vec::new() };
    table.header = [
        "model",
        "vehicle",
        "terrain",
        "roughness_scale",
        "rms_elevation_cm",
        "ride_limited_speed_kmh",
        "windows_above_limit_kmh",
    ]
    .map(String::from)
    .to_vec();
    table.header.extend([format!("total_w_at_{lowest}_kmh"), format!("total_w_at_{highest}_kmh"), "result".into()]);
    for c in cases {
        let limit = &c.point.limit;
        let power_at = |v: f64| limit.sweep.iter().find(|(s, _)| *s == v).map_or("-".into(), |(_, p)| sig(*p, 4));
        let result = limit.note(DEFAULT_LIMIT_W);
        table.push(vec![
            c.model.to_string(),
            c.vehicle.into(),
            c.terrain.into(),
            sig(c.point.scale, 3),
            sig(100.0 * c.point.rms_elevation_m, 3),
            limit.speed_kmh.map_or("-".into(), |v| format!("{v:.2}")),
            limit.windows_text(),
            power_at(lowest),
            power_at(highest),
            result,
        ]);
    }
    table
}

/// The notes of the ride-limited-speed section, with the counts of the cases at roughness 1.
fn limit_notes(cases: &[LimitCase], speeds: &[f64]) -> Vec<String> {
    let (lowest, highest) = (speeds[0], speeds[speeds.len() - 1]);
    let step = speeds.get(1).map_or(0.0, |v| v - lowest);
    let scales = roughness_scales();
    let main: Vec<&LimitCase> = cases.iter().filter(|c| c.point.scale == 1.0).collect();
    let count = |f: &dyn Fn(&LimitCase) -> bool| main.iter().filter(|c| f(c)).count();
    let reached = count(&|c| c.point.limit.speed_kmh.is_some());
    let at_lowest = count(&|c| c.point.limit.above_at_lowest);
    let several = count(&|c| c.point.limit.windows.len() > 1);
    let falls_back = count(&|c| c.point.limit.windows.iter().any(|w| !w.to_highest));
    vec![
        format!(
            "Reading: the {}, the physical one and the default of trackride ride-limit; the thesis publishes no ride-limited speed, so the harmonic reading of Tables 5.2-5.5 is not used here. Each row is what `trackride ride-limit --vehicle V --model M --terrain T [--roughness-scales S]` prints.",
            reading_label(&limit_options())
        ),
        format!("The ride-limited speed: the lowest speed at which the total absorbed power at the driver's seat (vertical + fore-aft, 0.1-10 Hz) reaches {DEFAULT_LIMIT_W} W, found by trackride's ride-limit (its default sweep {lowest}-{highest} km/h by {step} km/h, then bisection to 0.01 km/h), for every model, preset and terrain (roughness scale 1), then for Model IV of each preset on the {ROUGHNESS_TERRAIN} with its roughness coefficient scaled by {:.2}-{:.2} (rms elevation over 0.05-5 cycles/m).", scales[0], scales[scales.len() - 1]),
        format!("windows_above_limit_kmh lists every speed window of the sweep in which the power is at or above {DEFAULT_LIMIT_W} W ('<=' open at {lowest} km/h, '>=' still open at {highest} km/h); a power that falls back below the limit and crosses it again has several. A window narrower than the sweep's {step} km/h spacing can be missed."),
        format!(
            "Of the {} cases at roughness scale 1: {reached} reach {DEFAULT_LIMIT_W} W within the sweep ({at_lowest} of them already at {lowest} km/h, where the ride-limited speed is the sweep's lowest speed: the vehicle is limited at or below it), {} do not reach it up to {highest} km/h; {falls_back} fall back below the limit at a higher speed, {several} of them with more than one window above it.",
            main.len(),
            main.len() - reached
        ),
        "The thesis cites the six-watt limit in its review (Hoogterp [7], Chapter 1) but computes no ride-limited speed; only trackride's values are shown.".into(),
        format!("Random response: {}.", reading(&limit_options())),
    ]
}

/// Ride-limited speed against rms elevation, Model IV on the scaled pasture, a series per
/// preset; `None` if no point reaches the limit within the sweep.
fn roughness_figure(cases: &[LimitCase], speeds: &[f64]) -> Option<Figure> {
    let series: Vec<Series> = VEHICLES
        .iter()
        .enumerate()
        .map(|(k, vehicle)| {
            let mut points: Vec<(f64, f64)> = cases
                .iter()
                .filter(|c| c.model == ModelKind::IV && c.vehicle == *vehicle && c.terrain == ROUGHNESS_TERRAIN)
                .filter_map(|c| limited_speed(&c.point).map(|v| (100.0 * c.point.rms_elevation_m, v)))
                .collect();
            points.sort_by(|a, b| a.0.total_cmp(&b.0));
            // The A2 and the A1 1/2 nearly coincide (thesis 6.2.2 (f)): dash the last preset.
            let line = Series::line(*vehicle, points, k);
            if k == VEHICLES.len() - 1 { line.styled(Style::Dashed) } else { line }
        })
        .flat_map(|s| [s.clone(), Series { label: String::new(), ..s.styled(Style::Markers) }])
        .collect();
    if series.iter().all(|s| s.points.is_empty()) {
        return None;
    }
    Some(Figure {
        id: "ride_limited_speed_vs_roughness".into(),
        caption: format!(
            "Ride-limited speed ({DEFAULT_LIMIT_W} W total absorbed power, 0.1-10 Hz, {}) of the three presets in Model IV against the rms elevation of the {ROUGHNESS_TERRAIN} spectrum scaled in roughness; roughnesses at which the limit is exceeded already at {} km/h or not reached by {} km/h are left out.",
            reading_label(&limit_options()),
            speeds[0],
            speeds[speeds.len() - 1]
        ),
        chart: Chart::new(
            format!(
                "Model IV on scaled {ROUGHNESS_TERRAIN}: ride-limited speed ({DEFAULT_LIMIT_W} W, {})",
                reading_label(&limit_options())
            ),
            Axis::linear("rms elevation, 0.05-5 cycles/m (cm)"),
            Axis::linear_from_zero("ride-limited speed (km/h)"),
            series,
        ),
    })
}

/// The Chapter-5 sections with their figures, computed side by side: Tables 5.2–5.5,
/// absorbed power against speed and the ride-limited speed.
pub(super) fn sections() -> Result<Vec<(Section, Vec<Placed>)>, Error> {
    let (tables, (speed, limit)) =
        rayon::join(absorbed_power_tables, || rayon::join(absorbed_power_vs_speed, ride_limited_speed));
    Ok(vec![tables?, speed?, limit?])
}
