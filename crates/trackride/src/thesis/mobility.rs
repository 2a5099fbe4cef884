//! Beyond the thesis: the mobility survey of the reproduction report (issue 14;
//! docs/mobility.md) — both speed-limit curves of an off-road mobility model for the three
//! presets, Models II and IV. Ride-limited: the speed at which the total absorbed power at the
//! driver's seat over 0.1–10 Hz reaches 6 W over pasture with its roughness coefficient scaled
//! by [`MOBILITY_ROUGHNESS_SCALES`] (statistical linearization). Shock-limited: the speed at
//! which the driver's peak vertical acceleration over each half-round of
//! [`MOBILITY_HEIGHTS_M`], after a zero-phase 30 Hz low-pass, reaches 2.5 g (all
//! nonlinearities, unilateral contact). Rolling wheels (the envelope contact model) for both;
//! speeds [`mobility_speeds_kmh`].

use super::error::Computing;
use super::{ThesisError, VEHICLES};
use crate::mobility::shock::{ShockLimit, ShockOptions, shock_limit_curve};
use crate::model::{ModelKind, RideModel};
use crate::numeric::parallel::*;
use crate::random_response::{RandomLinearization, RandomOptions};
use crate::ride::limit::{DEFAULT_BAND_HZ, DEFAULT_LIMIT_W, PowerLimit, RoughnessPoint, ride_limit_curve};
use crate::terrain::Terrain;
use crate::terrain::contact::ContactModel;
use crate::terrain::spectrum::TerrainSpectrum;
use crate::vehicle::Vehicle;

/// Factors on pasture's roughness coefficient of the ride-limited curve.
pub const MOBILITY_ROUGHNESS_SCALES: [f64; 3] = [0.5, 1.0, 2.0];

/// Heights of the shock-limited curve's half-rounds, m: 6, 8, 12 and 16 inches.
pub const MOBILITY_HEIGHTS_M: [f64; 4] = [0.1524, 0.2032, 0.3048, 0.4064];

/// The speeds scanned, km/h: 6 to 60 by 6 (each crossing then located by bisection).
pub fn mobility_speeds_kmh() -> Vec<f64> {
    (1..=10).map(|k| 6.0 * k as f64).collect()
}

/// Both curves of one preset and model.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct MobilityCurves {
    /// Preset name.
    pub vehicle: &'static str,
    /// Model (II or IV).
    pub model: ModelKind,
    /// The ride-limited speed at each roughness scale.
    pub ride: Vec<RoughnessPoint>,
    /// The shock-limited speed over each half-round.
    pub shocks: Vec<ShockLimit>,
}

/// The survey's (preset, model) pairs, in the report's order.
fn pairs() -> Vec<(&'static str, ModelKind)> {
    VEHICLES.into_iter().flat_map(|v| [ModelKind::II, ModelKind::IV].map(move |m| (v, m))).collect()
}

/// How many (preset, model) pairs [`mobility_survey`] computes (for a progress display).
pub fn mobility_pair_count() -> usize {
    pairs().len()
}

/// Both curves for every preset with Models II and IV, in parallel; `done` is called after each
/// pair.
pub fn mobility_survey(done: &(dyn Fn() + Sync)) -> Result<Vec<MobilityCurves>, ThesisError> {
    let speeds = mobility_speeds_kmh();
    let pasture = TerrainSpectrum::named("pasture").computing("pasture")?;
    let random = RandomOptions {
        linearization: RandomLinearization::Statistical,
        contact_model: ContactModel::Envelope,
        ..RandomOptions::default()
    };
    let shock = ShockOptions { speeds_kmh: speeds.clone(), ..ShockOptions::default() };
    let obstacles: Vec<Terrain> = MOBILITY_HEIGHTS_M.iter().map(|&h| Terrain::Semicircle { height_m: h }).collect();
    let criterion = PowerLimit { limit_w: DEFAULT_LIMIT_W, band_hz: DEFAULT_BAND_HZ };
    pairs()
        .par_iter()
        .map(|&(vehicle, model)| {
            let label = format!("{vehicle} Model {model} mobility");
            let m = RideModel::new(&Vehicle::load(vehicle).computing(&label)?, model).computing(&label)?;
            let ride = ride_limit_curve(&m, &pasture, &random, &criterion, &speeds, &MOBILITY_ROUGHNESS_SCALES)
                .computing(&label)?;
            let shocks = shock_limit_curve(&m, &obstacles, &shock).computing(&label)?;
            done();
            Ok(MobilityCurves { vehicle, model, ride, shocks })
        })
        .collect::<Vec<_>>()
        .into_iter()
        .collect()
}
