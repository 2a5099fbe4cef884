//! The thesis's shock-absorber inclination study (§4.6.3, Table 4.13 setting), Model IV: low
//! bounce and pitch peaks and the high bounce peak of the in-phase transmissibility for the
//! thesis's three β0 per vehicle, and their ratios to the nominal, under both linkage readings
//! and both peak treatments (`nominal`, the §4.6.3 setting the study files use, and
//! `linearized`). `cargo run --release -p trackride --example inclination`.
#![allow(missing_docs)]

use trackride::model::{LinkageReading, ModelKind, RideModel};
use trackride::study::sweep::{PeakTreatment, transmissibility_peaks};
use trackride::vehicle::Override;
use trackride::vehicle::Vehicle;

type Result<T> = std::result::Result<T, Box<dyn std::error::Error>>;

fn peaks(v: &Vehicle, reading: LinkageReading, treatment: PeakTreatment) -> Result<[f64; 3]> {
    let m = RideModel::with_linkage_reading(v, ModelKind::IV, reading)?;
    Ok(transmissibility_peaks(&m, treatment)?.map(|p| p.unwrap_or(f64::NAN)))
}

fn main() -> Result<()> {
    let cases =
        [("m113a1", [0.619, 0.698, 0.782]), ("m113a2", [0.486, 0.524, 0.572]), ("m113a1half", [0.486, 0.524, 0.572])];
    for treatment in [PeakTreatment::Nominal, PeakTreatment::Linearized] {
        for reading in [LinkageReading::Physical, LinkageReading::Thesis] {
            for (name, betas) in cases {
                let base = Vehicle::load(name)?;
                let at = |beta: f64| -> Result<[f64; 3]> {
                    let o = Override::number("stations[*].trailing_arm.damper_mount.beta0_rad", beta)?;
                    peaks(&base.with_overrides(&[o])?, reading, treatment)
                };
                let all = betas.iter().map(|b| at(*b)).collect::<Result<Vec<[f64; 3]>>>()?;
                let nominal = all[1];
                for (b, p) in betas.iter().zip(&all) {
                    let shown: Vec<String> =
                        (0..3).map(|k| format!("{:.4} ({:.3})", p[k], p[k] / nominal[k])).collect();
                    println!(
                        "{treatment:>10} {reading:>8} {name:>10} beta0 {b:.3}: bounce low {}, pitch low {}, bounce high {}",
                        shown[0], shown[1], shown[2]
                    );
                }
            }
        }
    }
    Ok(())
}
