//! Thesis Tables 4.10, 4.11 and 4.17: transmissibility peaks of the locally linearized
//! nonlinear models (piecewise shock absorbers, Coulomb friction, bump stops per reading).
#![cfg(test)]
#![allow(missing_docs)]

mod common;

use common::{num, read_table, rel_err};
use std::collections::HashMap;
use trackride::frequency::linearize::{LinearizationOptions, Linearizer, amplitude};
use trackride::frequency::{self, InputPattern};
use trackride::model::{ModelKind, OutputKind, RideModel};
use trackride::thesis::{PEAK_TABLES, Verdict};
use trackride::vehicle::Override;
use trackride::vehicle::Vehicle;

/// (response, low|high) → (peak value, peak frequency).
type Peaks = HashMap<(String, String), (f64, f64)>;

/// Low/high peaks (value, frequency) of hull bounce and pitch for one configuration.
fn peaks(model: &str, vehicle: &str, c1: Option<f64>, c2: Option<f64>, options: &LinearizationOptions) -> Peaks {
    let mut v = Vehicle::load(vehicle).unwrap();
    if let (Some(c1), Some(c2)) = (c1, c2) {
        let sets: Vec<Override> = [("c1_ns_per_m", c1), ("c3_ns_per_m", c1), ("c2_ns_per_m", c2), ("c4_ns_per_m", c2)]
            .iter()
            .map(|(k, x)| Override::number(&format!("shock_absorbers[*].{k}"), *x).unwrap())
            .collect();
        v = v.with_overrides(&sets).unwrap();
    }
    let kind: ModelKind = model.parse().unwrap();
    let m = RideModel::new(&v, kind).unwrap();
    let lin = Linearizer::new(&m, *options).unwrap();
    let grid = frequency::thesis_grid();
    let points = lin.over(&grid, InputPattern::InPhase).unwrap();
    let mut out = HashMap::new();
    for (name, kind) in [("hull_bounce", OutputKind::HullBounce), ("hull_pitch", OutputKind::PitchAtFirstStation)] {
        let row = m.output_row(kind).unwrap();
        let values: Vec<f64> = points.iter().map(|p| amplitude(&row, p)).collect();
        let (low, high) = frequency::low_high_peaks(&grid, &values);
        for (label, p) in [("low", low), ("high", high)] {
            let p = p.unwrap();
            out.insert((name.to_string(), label.to_string()), (p.value, p.frequency_hz));
        }
    }
    out
}

/// (label, relative error, frequency difference) for every row of a table.
fn errors(file: &str, options: &LinearizationOptions) -> Vec<(String, f64, f64)> {
    let rows = read_table(file);
    let mut cache: HashMap<String, Peaks> = HashMap::new();
    rows.iter()
        .map(|r| {
            let (c1, c2) = (
                r.get("c1_ns_per_m").map(|_| num(r, "c1_ns_per_m")),
                r.get("c2_ns_per_m").map(|_| num(r, "c2_ns_per_m")),
            );
            let damping = match (c1, c2) {
                (Some(a), Some(b)) => format!(" c1={a} c2={b}"),
                _ => " nominal".to_string(),
            };
            let key = format!("{} {}{damping}", r["model"], r["vehicle"]);
            let p = cache.entry(key.clone()).or_insert_with(|| peaks(&r["model"], &r["vehicle"], c1, c2, options));
            let peak = r.get("peak").cloned().unwrap_or_else(|| "low".into());
            let (v, f) = p[&(r["response"].clone(), peak.clone())];
            (
                format!("{key} {} {peak}", r["response"]),
                rel_err(v, num(r, "transmissibility")),
                f - num(r, "frequency_hz"),
            )
        })
        .collect()
}

fn median_abs(e: &[(String, f64, f64)]) -> f64 {
    let mut a: Vec<f64> = e.iter().map(|x| x.1.abs()).collect();
    a.sort_by(f64::total_cmp);
    a[a.len() / 2]
}

/// The harmonic input amplitude is not stated in the thesis: fit it on Table 4.10 (Model II,
/// untouched by the linkage-model pitch question) by the median error, then hold it.
fn fitted_amplitude() -> f64 {
    static FIT: std::sync::OnceLock<f64> = std::sync::OnceLock::new();
    *FIT.get_or_init(fit_amplitude)
}

fn fit_amplitude() -> f64 {
    let median_at = |y0: f64| {
        let o = LinearizationOptions { amplitude_m: y0, ..LinearizationOptions::default() };
        median_abs(&errors("table_4_10_nonlinear_damping_model_II.csv", &o))
    };
    let coarse =
        (0..=12).map(|k| 0.020 + 0.001 * k as f64).min_by(|a, b| median_at(*a).total_cmp(&median_at(*b))).unwrap();
    (-5..=5).map(|k| coarse + 0.0001 * k as f64).min_by(|a, b| median_at(*a).total_cmp(&median_at(*b))).unwrap()
}

#[test]
fn amplitude_fit_and_friction_band() {
    let y0 = fitted_amplitude();
    eprintln!("fitted y0 = {y0:.4} m");
    assert!((0.0255..=0.0275).contains(&y0), "fitted amplitude {y0}");
    // The friction band v_f makes no difference to the table (the velocity amplitudes exceed it).
    let base = LinearizationOptions { amplitude_m: y0, ..LinearizationOptions::default() };
    let reference = errors("table_4_10_nonlinear_damping_model_II.csv", &base);
    for band in [0.001, 0.005, 0.02, 0.05] {
        let e = errors(
            "table_4_10_nonlinear_damping_model_II.csv",
            &LinearizationOptions { friction_band_m_per_s: band, ..base },
        );
        let worst = e.iter().zip(&reference).map(|(a, b)| (a.1 - b.1).abs()).fold(0.0, f64::max);
        eprintln!("v_f = {band}: largest change of a relative error {worst:.2e}");
        assert!(worst < 1e-3, "v_f = {band} changes the table by {worst}");
    }
}

/// Tables 4.10, 4.11, 4.17 at the default linearization options, judged by
/// `trackride::thesis::peak_table` (every entry within 5 % and its frequency within 0.2 Hz,
/// or in a known-deviation class); the default amplitude is the one fitted here on Table 4.10.
#[test]
fn tables_4_10_4_11_4_17_at_the_fitted_amplitude() {
    assert!((fitted_amplitude() - LinearizationOptions::default().amplitude_m).abs() < 1e-9, "default amplitude");
    let mut failures = Vec::new();
    for id in ["4.10", "4.11", "4.17"] {
        let spec = PEAK_TABLES.iter().find(|s| s.table == id).unwrap();
        let t = trackride::thesis::peak_table(spec).unwrap();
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
        failures.extend(
            t.entries
                .iter()
                .filter(|e| e.verdict == Verdict::Outside)
                .map(|e| format!("Table {id} {}: {:?}", e.entry, e.error)),
        );
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
