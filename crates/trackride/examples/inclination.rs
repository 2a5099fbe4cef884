//! The thesis's shock-absorber inclination study (§4.6.3, Table 4.13 setting), Model IV, under
//! both linkage readings: low bounce and pitch peaks and the high bounce peak of the locally
//! linearized in-phase transmissibility for the thesis's three β0 per vehicle, and their ratios
//! to the nominal. `cargo run --release -p trackride --example inclination`.
#![allow(missing_docs)]

use trackride::frequency::linearize::{LinearizationOptions, Linearizer, amplitude};
use trackride::frequency::{self, InputPattern};
use trackride::model::{LinkageReading, ModelKind, OutputKind, RideModel};
use trackride::vehicle::Override;
use trackride::vehicle::Vehicle;

type Result<T> = std::result::Result<T, Box<dyn std::error::Error>>;

fn peaks(v: &Vehicle, reading: LinkageReading) -> Result<[f64; 3]> {
    let m = RideModel::with_linkage_reading(v, ModelKind::IV, reading)?;
    let grid = frequency::thesis_grid();
    let points = Linearizer::new(&m, LinearizationOptions::default()).over(&grid, InputPattern::InPhase)?;
    let curve = |k| -> Result<Vec<f64>> {
        let row = m.output_row(k)?;
        Ok(points.iter().map(|p| amplitude(&row, p)).collect())
    };
    let (bounce, pitch) = (curve(OutputKind::HullBounce)?, curve(OutputKind::PitchAtFirstStation)?);
    let (bl, bh) = frequency::low_high_peaks(&grid, &bounce);
    let (pl, _) = frequency::low_high_peaks(&grid, &pitch);
    Ok([bl, pl, bh].map(|p| p.map_or(f64::NAN, |p| p.value)))
}

fn main() -> Result<()> {
    let cases =
        [("m113a1", [0.619, 0.698, 0.782]), ("m113a2", [0.486, 0.524, 0.572]), ("m113a1half", [0.486, 0.524, 0.572])];
    for reading in [LinkageReading::Physical, LinkageReading::Thesis] {
        for (name, betas) in cases {
            let base = Vehicle::load(name)?;
            let at = |beta: f64| -> Result<[f64; 3]> {
                let o = Override::number("stations[*].trailing_arm.damper_mount.beta0_rad", beta)?;
                peaks(&base.with_overrides(&[o])?, reading)
            };
            let all = betas.iter().map(|b| at(*b)).collect::<Result<Vec<[f64; 3]>>>()?;
            let nominal = all[1];
            for (b, p) in betas.iter().zip(&all) {
                println!(
                    "{reading:>8} {name:>10} beta0 {b:.3}: bounce low {:.4} ({:.3}), pitch low {:.4} ({:.3}), bounce high {:.4} ({:.3})",
                    p[0],
                    p[0] / nominal[0],
                    p[1],
                    p[1] / nominal[1],
                    p[2],
                    p[2] / nominal[2]
                );
            }
        }
    }
    Ok(())
}
