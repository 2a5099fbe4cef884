//! Plausibility warnings (`trackride::plausibility`) on stderr, one `warning: ...` line each.
//! They never change the exit code. Vehicle-level warnings are printed where a vehicle is loaded
//! (`ModelArgs::load_vehicle`), model-level ones where a model is built (`ModelArgs::build`),
//! spectrum ones where a terrain spectrum is read (`commands::random_args::terrain`), and a
//! tabulated spectrum's coverage of the analysed bins where the speeds are known
//! (`commands::random_args::check_coverage`).

use trackride::model::{ModelKind, RideModel};
use trackride::plausibility::Warning;
use trackride::terrain::spectrum::TerrainSpectrum;
use trackride::vehicle::Vehicle;

/// Prints `warnings` to stderr, each after `warning: ` and `prefix`.
pub fn print(prefix: &str, warnings: &[Warning]) {
    for w in warnings {
        eprintln!("warning: {prefix}{w}");
    }
}

/// Prints the description-level warnings of `vehicle` ([`Vehicle::warnings`]).
pub fn vehicle(vehicle: &Vehicle) {
    print(&format!("vehicle `{}`: ", vehicle.name), &vehicle.warnings());
}

/// Prints the model-level warnings of `model` ([`RideModel::warnings`]).
pub fn model(model: &RideModel) {
    print(&format!("vehicle `{}`, ", model.vehicle().name), &model.warnings());
}

/// Prints the model-level warnings of `kind` for `vehicle` if the model can be built (a sweep's
/// base vehicle: its cases report their own failures).
pub fn model_if_built(vehicle: &Vehicle, kind: ModelKind) {
    if let Ok(built) = RideModel::new(vehicle, kind) {
        model(&built);
    }
}

/// Prints the warnings of the terrain spectrum `name` ([`TerrainSpectrum::warnings`]).
pub fn spectrum(name: &str, spectrum: &TerrainSpectrum) {
    print(&format!("terrain `{name}`: "), &spectrum.warnings());
}
