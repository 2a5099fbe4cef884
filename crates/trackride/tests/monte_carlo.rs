//! Monte Carlo check of the frequency-domain random response against nonlinear direct
//! integration over a synthesized terrain (Model IV, M113 A1, pasture, 15 km/h).
#![allow(clippy::unwrap_used, clippy::expect_used, missing_docs)]

use trackride::model::{ModelKind, RideModel};
use trackride::random::{RandomLinearization, RandomOptions};
use trackride::ride::monte_carlo::{MonteCarloOptions, time_domain_power};
use trackride::ride::quality::ride_quality;
use trackride::terrain::spectrum::TerrainSpectrum;
use trackride::vehicle::Vehicle;

#[test]
fn frequency_domain_against_direct_integration() {
    let m = RideModel::new(&Vehicle::load("m113a1").unwrap(), ModelKind::IV).unwrap();
    let pasture = TerrainSpectrum::named("pasture").unwrap();
    let base = RandomOptions::default();
    let td = time_domain_power(&m, &pasture, 15.0, &base, &MonteCarloOptions::default()).unwrap();
    let total = td.vertical_w + td.horizontal_w;
    eprintln!(
        "time domain over {:.0} s: vertical {:.3} W, fore-aft {:.3} W, total {total:.3} W (Welch {:.3} W), relative standard error {:.2} %",
        td.simulated_s,
        td.vertical_w,
        td.horizontal_w,
        td.welch_total_w,
        100.0 * td.relative_standard_error
    );
    assert!(td.relative_standard_error < 0.03, "scatter {}", td.relative_standard_error);
    assert!(((td.welch_total_w - total) / total).abs() < 0.05, "filter {total} vs Welch {}", td.welch_total_w);
    let mut best = f64::INFINITY;
    let harmonic = RandomLinearization::Harmonic { amplitude_m: trackride::random::HARMONIC_AMPLITUDE_M };
    for lin in [RandomLinearization::Thesis, harmonic, RandomLinearization::Statistical] {
        let fd =
            ride_quality(&m, &pasture, 15.0, &RandomOptions { linearization: lin, ..base }, &[(0.1, 20.0)]).unwrap();
        let err = (fd.total_w - total) / total;
        eprintln!(
            "{lin:?}: frequency domain {:.3} W (vertical {:.3}, fore-aft {:.3}): {:+.1} % against the time domain",
            fd.total_w,
            fd.vertical_w,
            fd.horizontal_w,
            100.0 * err
        );
        best = best.min(err.abs());
        if lin == RandomLinearization::Statistical {
            // Measured -1.9 %; held within twice the estimate's standard error plus 1 %.
            assert!(err.abs() < 2.0 * td.relative_standard_error + 0.01, "statistical {:+.1} %", 100.0 * err);
        }
    }
    assert!(best < 0.10, "best linearization reading is {:.1} % off", 100.0 * best);
}
