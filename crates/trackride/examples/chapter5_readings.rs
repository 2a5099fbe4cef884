//! The exploration of Tables 5.2–5.5: computes the 192 entries for a reading of the random-input
//! linearization chosen by environment variables and prints the distribution of errors per
//! table, band, axis and terrain (V=1: every entry).
//!
//! `LIN=linear|thesis` (thesis: local coefficients per bin, the default); `AMP=bin` (eq 4.59,
//! √(SΔf)), `fixed` (a constant), `rms` (the terrain's total rms), `cum`, `tail`, `prop` (a
//! proportional band BW·f), times `AMPK`; `PAT=moving|inphase` (the input the coefficients are
//! computed for; the response is always the moving vehicle's); `VF` friction band m/s, `SW=1`
//! eq 4.51's switch, `BUMP=off|bin|df`, `PW`, `DF`, `LF` (0/1: piecewise dampers, damper and
//! linkage friction); `PAVE` the pave reading; `KMH` speed.
//!
//! `AMP=fixed AMPK=0.0254 cargo run --release -p trackride --example chapter5_readings` is the
//! harmonic reading the library offers as `RandomLinearization::Harmonic`.
#![allow(missing_docs)]
use rayon::prelude::*;
use std::collections::HashMap;
use trackride::frequency::linearize::{BumpStopTreatment, LinearizationOptions, Linearizer};
use trackride::frequency::{self, C64, InputPattern};
use trackride::model::{LinearDamping, ModelKind, OutputKind, RideModel};
use trackride::ride::UniformPsd;
use trackride::ride::absorbed_power::{Axis, average_power};
use trackride::terrain::spectrum::TerrainSpectrum;
use trackride::vehicle::Vehicle;

/// Any error of the library (Send + Sync: the cases run on rayon's threads).
type Result<T> = std::result::Result<T, Box<dyn std::error::Error + Send + Sync>>;

fn env(k: &str, d: &str) -> String {
    std::env::var(k).unwrap_or_else(|_| d.to_string())
}
fn envf(k: &str, d: f64) -> f64 {
    std::env::var(k).ok().and_then(|s| s.parse().ok()).unwrap_or(d)
}

fn powers(model: &RideModel, terrain: &TerrainSpectrum, v: f64) -> Result<[f64; 4]> {
    let step = 0.1;
    let fmax = envf("FMAX", 20.0);
    let freqs = frequency::linear_grid(step, fmax, step)?;
    let s: Vec<f64> = freqs.iter().map(|&f| terrain.temporal_psd(f, v)).collect();
    let wheels: Vec<f64> = model.contact_points()[..model.station_count()].to_vec();
    let amp = env("AMP", "bin");
    let k = envf("AMPK", 1.0);
    let total: f64 = s.iter().sum::<f64>() * step;
    let mut cum = Vec::new();
    let mut acc = 0.0;
    for x in &s {
        acc += x * step;
        cum.push(acc);
    }
    let lin_mode = env("LIN", "thesis");
    let opts = LinearizationOptions {
        friction_band_m_per_s: envf("VF", 0.01),
        thesis_friction_switch: env("SW", "0") == "1",
        piecewise_dampers: env("PW", "1") == "1",
        damper_friction: env("DF", "1") == "1",
        linkage_friction: env("LF", "1") == "1",
        bump_stops: match env("BUMP", "off").as_str() {
            "bin" => BumpStopTreatment::Binary,
            "df" => BumpStopTreatment::DescribingFunction,
            _ => BumpStopTreatment::Off,
        },
        ..LinearizationOptions::default()
    };
    let lin = Linearizer::new(model, opts)?;
    let linear = model.linear(LinearDamping::Nominal);
    let inphase = env("PAT", "moving") == "inphase";
    let q: Vec<Vec<C64>> = freqs
        .iter()
        .enumerate()
        .map(|(j, &f)| -> Result<Vec<C64>> {
            let um = frequency::input_vector(InputPattern::Moving { speed_m_per_s: v }, &wheels, f);
            if lin_mode == "linear" {
                return Ok(frequency::coordinate_response(&linear, f, &um)?);
            }
            let ul = if inphase { frequency::input_vector(InputPattern::InPhase, &wheels, f) } else { um.clone() };
            let a = match amp.as_str() {
                "bin" => (s[j] * step).sqrt(),
                "rms" => total.sqrt(),
                "cum" => cum[j].sqrt(),
                "fixed" => 1.0,
                "tail" => (total - cum[j] + s[j] * step).sqrt(),
                "prop" => (s[j] * f * envf("BW", 0.2316)).sqrt(),
                "ptail" => (f.powf(envf("PEXP", 0.0))).min(1e9),
                _ => panic!("AMP"),
            } * k;
            Ok(lin.at_amplitude_for(f, &ul, &um, a.max(1e-12))?.response)
        })
        .collect::<Result<_>>()?;
    let rv = model.output_row(OutputKind::DriverVertical)?;
    let rh = model.output_row(OutputKind::DriverLongitudinal)?;
    let psd = |row: &[f64]| -> Vec<f64> {
        q.iter()
            .zip(&s)
            .zip(&freqs)
            .map(|((q, s), f)| frequency::output(row, q).norm_sqr() * s * (std::f64::consts::TAU * f).powi(4))
            .collect()
    };
    let (pv, ph) = (psd(&rv), psd(&rh));
    let (uv, uh) = (UniformPsd::new(0.1, step, &pv)?, UniformPsd::new(0.1, step, &ph)?);
    Ok([
        average_power(Axis::Vertical, &uv, 0.1, 10.0)?.total_w,
        average_power(Axis::Vertical, &uv, 0.1, fmax)?.total_w,
        average_power(Axis::Horizontal, &uh, 0.1, 10.0)?.total_w,
        average_power(Axis::Horizontal, &uh, 0.1, fmax)?.total_w,
    ])
}

fn main() -> Result<()> {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/tables_5_2_to_5_5_absorbed_power.csv"
    ))?;
    let mut lines = text.lines().filter(|l| !l.starts_with('#') && !l.trim().is_empty());
    let header: Vec<&str> = lines.next().ok_or("the table is empty")?.split(',').collect();
    let rows: Vec<HashMap<&str, &str>> = lines.map(|l| header.iter().copied().zip(l.split(',')).collect()).collect();
    let mut keys: Vec<(String, String, String)> =
        rows.iter().map(|r| (r["model"].to_string(), r["vehicle"].to_string(), r["terrain"].to_string())).collect();
    keys.sort();
    keys.dedup();
    let speed = envf("KMH", 15.0) / 3.6;
    let results: HashMap<(String, String, String), [f64; 4]> = keys
        .par_iter()
        .map(|k| -> Result<_> {
            let veh = Vehicle::load(&k.1)?;
            let m = RideModel::new(&veh, k.0.parse::<ModelKind>()?)?;
            let name = if k.2 == "belgian-pave" { env("PAVE", "belgian-pave") } else { k.2.clone() };
            let t = TerrainSpectrum::named(&name)?;
            Ok((k.clone(), powers(&m, &t, speed)?))
        })
        .collect::<Result<_>>()?;
    let mut by: HashMap<String, Vec<f64>> = HashMap::new();
    let verbose = env("V", "0") == "1";
    for r in &rows {
        let k = (r["model"].to_string(), r["vehicle"].to_string(), r["terrain"].to_string());
        let p = results[&k];
        let idx = match (r["axis"], r["band_upper_hz"]) {
            ("vertical", "10") => 0,
            ("vertical", _) => 1,
            (_, "10") => 2,
            _ => 3,
        };
        let published: f64 = r["absorbed_power_w"].parse()?;
        let e = (p[idx] - published) / published * 100.0;
        if verbose {
            println!(
                "{} {} {} {} {} {:.4} {:.4} {:+.1}",
                r["table"], k.1, k.2, r["axis"], r["band_upper_hz"], published, p[idx], e
            );
        }
        by.entry(format!("T{}", r["table"])).or_default().push(e);
        by.entry(format!("{}-{}", r["axis"].chars().next().unwrap_or('?'), r["band_upper_hz"])).or_default().push(e);
        by.entry(k.2.clone()).or_default().push(e);
        by.entry("ALL".into()).or_default().push(e);
    }
    let mut names: Vec<_> = by.keys().cloned().collect();
    names.sort();
    for n in names {
        let v = &by[&n];
        let mut a: Vec<f64> = v.iter().map(|x| x.abs()).collect();
        a.sort_by(f64::total_cmp);
        let mut s = v.clone();
        s.sort_by(f64::total_cmp);
        println!(
            "{n:14} med|e| {:6.1} p90 {:6.1} max {:7.1}  signed med {:+6.1}",
            a[a.len() / 2],
            a[a.len() * 9 / 10],
            a[a.len() - 1],
            s[s.len() / 2]
        );
    }
    Ok(())
}
