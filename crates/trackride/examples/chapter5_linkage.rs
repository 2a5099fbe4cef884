//! Tables 5.4/5.5 (Models III/IV) under both linkage readings, harmonic reading at 1 inch.
#![allow(missing_docs)]
use trackride::model::{LinkageReading, ModelKind, RideModel};
use trackride::random_response::{RandomLinearization, RandomOptions};
use trackride::ride::quality::ride_quality;
use trackride::speed::Speed;
use trackride::terrain::spectrum::TerrainSpectrum;
use trackride::thesis::tables::TABLES_5_2_TO_5_5;
use trackride::vehicle::Vehicle;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let o = RandomOptions {
        linearization: RandomLinearization::Harmonic { amplitude_m: trackride::random_response::HARMONIC_AMPLITUDE_M },
        ..RandomOptions::default()
    };
    for reading in [LinkageReading::Physical, LinkageReading::Thesis] {
        for table in ["5.4", "5.5"] {
            let mut errs = Vec::new();
            for r in TABLES_5_2_TO_5_5.rows().iter().filter(|r| r["table"] == table) {
                let m = RideModel::with_linkage_reading(
                    &Vehicle::load(&r["vehicle"])?,
                    r["model"].parse::<ModelKind>()?,
                    reading,
                )?;
                let t = TerrainSpectrum::named(&r["terrain"])?;
                let hi = if r["band_upper_hz"] == "10" { 10.0 } else { 20.0 };
                let q = ride_quality(&m, &t, Speed::from_kmh(15.0), &o, &[(0.1, hi)])?;
                let ours = if r["axis"] == "vertical" { q.bands[0].vertical_w } else { q.bands[0].horizontal_w };
                let e = ours / TABLES_5_2_TO_5_5.number(r, "absorbed_power_w")? - 1.0;
                if std::env::args().any(|a| a == "-v") {
                    println!(
                        "{reading} {table} {} {} {} {} {}: {:+.1} %",
                        r["model"],
                        r["vehicle"],
                        r["terrain"],
                        r["axis"],
                        r["band_upper_hz"],
                        100.0 * e
                    );
                }
                errs.push(e.abs());
            }
            errs.sort_by(f64::total_cmp);
            let within = errs.iter().filter(|e| **e <= 0.1).count();
            println!(
                "{reading} Table {table}: median {:.1} %, max {:.1} %, {within} of {} within 10 %",
                100.0 * errs[errs.len() / 2],
                100.0 * errs[errs.len() - 1],
                errs.len()
            );
        }
    }
    Ok(())
}
