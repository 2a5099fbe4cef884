//! Accuracy study of the transient integrator's settings (issue 15): the thesis's 96 obstacle
//! crossings (3 presets × 4 models × 4 obstacles × 15 and 25 km/h; the thesis's force laws,
//! bilateral contact, 1 ms record) run with a reference setting (adaptive, rtol 1e-10,
//! atol 1e-11, kinks located, every sample a step end) and with candidate settings; for each
//! candidate the largest relative deviation from the reference of the peaks and rms of the hull
//! bounce, hull pitch and driver accelerations, and of the driver's W_k-weighted rms and VDV,
//! with the work (steps, right-hand sides) and the wall time on this machine.
//! `cargo run --release -p trackride --example transient_accuracy [-- rtol ...]`.
#![allow(missing_docs)]

use rayon::prelude::*;
use std::time::Instant;
use trackride::model::forces::ForceLaws;
use trackride::model::{ModelKind, RideModel};
use trackride::ride::absorbed_power::Axis;
use trackride::ride::iso2631::Weighting;
use trackride::ride::record::evaluate_axis;
use trackride::speed::Speed;
use trackride::thesis::VEHICLES;
use trackride::transient::crossing::{cross_obstacle, thesis_obstacles};
use trackride::transient::integrate::Method;
use trackride::transient::{TransientOptions, TransientResult};
use trackride::vehicle::Vehicle;

type Result<T> = std::result::Result<T, Box<dyn std::error::Error + Send + Sync>>;

/// The metrics compared: (name, value) of one crossing.
fn metrics(result: &TransientResult) -> Result<Vec<(String, f64)>> {
    let mut out = Vec::new();
    for s in result.summary() {
        if ["y_h_acc_m_s2", "phi_h_acc_rad_s2", "driver_vertical_acc_m_s2", "driver_longitudinal_acc_m_s2"]
            .contains(&s.name.as_str())
        {
            out.push((format!("{} peak", s.name), s.peak));
            out.push((format!("{} rms", s.name), s.rms));
        }
    }
    let driver = result.channel("driver_vertical_acc_m_s2").ok_or("no driver channel")?;
    let fs = 1.0 / (result.time[1] - result.time[0]);
    let seat = evaluate_axis(Weighting::Wk, Axis::Vertical, &driver.values, fs)?;
    out.push(("driver Wk rms".into(), seat.weighted_rms_m_s2));
    out.push(("driver VDV".into(), seat.vdv_m_s1_75));
    Ok(out)
}

type Case = (&'static str, ModelKind, trackride::terrain::Terrain, String, f64);

fn cases() -> Vec<Case> {
    let mut out = Vec::new();
    for v in VEHICLES {
        for m in ModelKind::ALL {
            for (name, terrain) in thesis_obstacles() {
                for kmh in [15.0, 25.0] {
                    out.push((v, m, terrain.clone(), name.clone(), kmh));
                }
            }
        }
    }
    out
}

/// One crossing's metrics and work.
struct Run {
    metrics: Vec<(String, f64)>,
    /// Steps attempted (accepted and rejected).
    steps: usize,
    rhs: usize,
}

/// Runs every case with `options`.
fn run_all(options: &TransientOptions) -> Result<Vec<Run>> {
    cases()
        .par_iter()
        .map(|(v, m, terrain, _, kmh)| {
            let model = RideModel::new(&Vehicle::load(v)?, *m)?;
            let (result, _) = cross_obstacle(&model, terrain, Speed::from_kmh(*kmh), options)?;
            let steps = result.stats.steps + result.stats.rejected;
            Ok(Run { metrics: metrics(&result)?, steps, rhs: result.stats.rhs_evaluations })
        })
        .collect()
}

fn adaptive(rtol: f64, atol: f64, events: bool) -> Method {
    Method::Adaptive { rtol, atol, max_step: 0.01, events }
}

fn main() -> Result<()> {
    let base = TransientOptions { laws: ForceLaws::thesis(), ..TransientOptions::default() };
    let reference = run_all(&TransientOptions { method: adaptive(1e-10, 1e-11, true), dense_output: false, ..base })?;
    let rtols: Vec<f64> = std::env::args().skip(1).map(|a| a.parse()).collect::<std::result::Result<_, _>>()?;
    let rtols = if rtols.is_empty() { vec![1e-6, 1e-5, 1e-4] } else { rtols };
    let labels = cases();
    println!(
        "setting | worst metric | max dev % | case | median dev % | max dev % of peaks / rms / Wk rms / VDV | steps | rhs | wall s"
    );
    for rtol in rtols {
        for (events, dense) in [(true, false), (true, true), (false, true)] {
            let options = TransientOptions { method: adaptive(rtol, 1e-3 * rtol, events), dense_output: dense, ..base };
            let start = Instant::now();
            let runs = run_all(&options)?;
            let wall = start.elapsed().as_secs_f64();
            let mut devs = Vec::new();
            let mut worst = (0.0, String::new(), String::new());
            // The largest deviation of each kind of metric: peaks, rms, W_k rms, VDV.
            let mut by_kind = [0.0_f64; 4];
            for (k, (got, want)) in runs.iter().zip(&reference).enumerate() {
                for ((name, g), (_, w)) in got.metrics.iter().zip(&want.metrics) {
                    let d = ((g - w) / w).abs();
                    devs.push(d);
                    let kind = ["peak", " rms", "Wk rms", "VDV"].iter().rposition(|k| name.ends_with(k)).unwrap_or(0);
                    by_kind[kind] = by_kind[kind].max(d);
                    if d > worst.0 {
                        let (v, m, _, o, kmh) = &labels[k];
                        worst = (d, name.clone(), format!("{v} {m} {o} {kmh}"));
                    }
                }
            }
            devs.sort_by(f64::total_cmp);
            let steps: usize = runs.iter().map(|r| r.steps).sum();
            let rhs: usize = runs.iter().map(|r| r.rhs).sum();
            println!(
                "rtol {rtol:e} events {events} dense {dense} | {} | {:.4} | {} | {:.5} | {:.4} / {:.4} / {:.4} / {:.4} | {steps} | {rhs} | {wall:.2}",
                worst.1,
                100.0 * worst.0,
                worst.2,
                100.0 * devs[devs.len() / 2],
                100.0 * by_kind[0],
                100.0 * by_kind[1],
                100.0 * by_kind[2],
                100.0 * by_kind[3],
            );
        }
    }
    Ok(())
}
