//! Quickstart: a vehicle, its modes, its frequency response and its ride quality.
//! `cargo run --example quickstart -p trackride`. The README's section "Using trackride from
//! Rust" shows this file below this header (a test checks that the two are the same).

use trackride::frequency::{self, InputPattern};
use trackride::modal;
use trackride::model::{LinearDamping, ModelKind, OutputKind, RideModel};
use trackride::random_response::{RandomLinearization, RandomOptions};
use trackride::ride::quality::ride_quality;
use trackride::speed::Speed;
use trackride::terrain::spectrum::TerrainSpectrum;
use trackride::vehicle::Vehicle;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    // A preset (or the path of a vehicle file), built as Model IV about its static equilibrium.
    let vehicle = Vehicle::load("m113a1")?;
    let model = RideModel::new(&vehicle, ModelKind::IV)?;

    // Free vibration of the linear model with the nominal damping.
    let linear = model.linear(LinearDamping::Nominal);
    for mode in modal::modes(&linear)? {
        let damping = match mode.damped.and_then(|d| d.damping_ratio) {
            Some(ratio) => format!("damping ratio {ratio:.3}"),
            None => "overdamped".to_string(),
        };
        println!("{:<28} {:6.3} Hz undamped, {damping}", mode.label.to_string(), mode.undamped_hz);
    }

    // Hull bounce per metre of ground input under every wheel in phase (transmissibility).
    let bounce = model.output_row(OutputKind::HullBounce)?;
    let wheels = model.contact_points()[..model.station_count()].to_vec();
    for frequency_hz in [0.5, 1.0, 1.5, 2.0, 5.0, 10.0] {
        let input = frequency::input_vector(InputPattern::InPhase, &wheels, frequency_hz);
        let response = frequency::coordinate_response(&linear, frequency_hz, &input)?;
        println!("{frequency_hz:5.1} Hz: bounce {:.3} m/m", frequency::output(&bounce, &response).norm());
    }

    // Average absorbed power at the driver's seat over pasture at 15 km/h, the dampers and
    // frictions linearized statistically (the default of `trackride ride`).
    let pasture = TerrainSpectrum::named("pasture")?;
    let options = RandomOptions { linearization: RandomLinearization::Statistical, ..RandomOptions::default() };
    let quality = ride_quality(&model, &pasture, Speed::from_kmh(15.0), &options, &[(0.1, 10.0)])?;
    let band = &quality.bands[0];
    println!(
        "pasture, 15 km/h, 0.1-10 Hz: {:.2} W vertical + {:.2} W fore-aft = {:.2} W absorbed power",
        band.vertical_w, band.horizontal_w, band.total_w
    );
    Ok(())
}
