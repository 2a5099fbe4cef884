//! Ride-limited speed (what mobility models such as NRMM compute): the speed at which the
//! driver's total absorbed power reaches a limit (6 W by convention), and its dependence on the
//! terrain's roughness.

use super::quality::{QualityError, ride_quality};
use crate::model::RideModel;
use crate::random::{RandomError, RandomOptions};
use crate::terrain::spectrum::TerrainSpectrum;
use serde::Serialize;

/// The customary absorbed-power limit for ride-limited speed, W.
pub const DEFAULT_LIMIT_W: f64 = 6.0;

/// The band of the ride-limit criterion by default, Hz: the thesis assesses ride quality by the
/// total absorbed power over 0.1–10 Hz (§5.4).
pub const DEFAULT_BAND_HZ: (f64, f64) = (0.1, 10.0);

/// The criterion: total (vertical + fore-aft) absorbed power over a band reaching a limit.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PowerLimit {
    /// Limit, W.
    pub limit_w: f64,
    /// Band of bin centres, Hz (within the bins of the random options).
    pub band_hz: (f64, f64),
}

impl Default for PowerLimit {
    /// 6 W over 0.1–10 Hz.
    fn default() -> Self {
        PowerLimit { limit_w: DEFAULT_LIMIT_W, band_hz: DEFAULT_BAND_HZ }
    }
}

/// Total absorbed power at the driver's seat over `band_hz` (bin centres, Hz), W.
pub fn total_power(
    model: &RideModel,
    spectrum: &TerrainSpectrum,
    speed_kmh: f64,
    options: &RandomOptions,
    band_hz: (f64, f64),
) -> Result<f64, QualityError> {
    Ok(ride_quality(model, spectrum, speed_kmh, options, &[band_hz])?.total_w)
}

/// Ride-limited speed.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RideLimit {
    /// Speed where the total absorbed power first reaches the limit, km/h; `None` if it stays
    /// below the limit over the whole sweep.
    pub speed_kmh: Option<f64>,
    /// Whether the power is already above the limit at the lowest speed of the sweep (the
    /// vehicle is ride-limited below it).
    pub above_at_lowest: bool,
    /// The sweep: (speed km/h, total absorbed power W).
    pub sweep: Vec<(f64, f64)>,
}

/// The lowest speed at which the total absorbed power over the criterion's band reaches its
/// limit: the sweep `speeds_kmh` (increasing) brackets the first crossing, then bisection on the
/// speed finds it to 0.01 km/h.
pub fn ride_limited_speed(
    model: &RideModel,
    spectrum: &TerrainSpectrum,
    options: &RandomOptions,
    criterion: &PowerLimit,
    speeds_kmh: &[f64],
) -> Result<RideLimit, QualityError> {
    let limit_w = criterion.limit_w;
    let (lo, hi) = criterion.band_hz;
    if !(limit_w.is_finite() && limit_w > 0.0 && lo < hi && lo >= options.step_hz - 1e-9 && hi <= options.max_hz + 1e-9)
    {
        return Err(QualityError::Random(RandomError::Invalid {
            option: "ride limit",
            reason: format!(
                "needs a positive limit and a band within the bins {}..{} Hz, got {limit_w} W over {lo}..{hi} Hz",
                options.step_hz, options.max_hz
            ),
        }));
    }
    let power = |v: f64| total_power(model, spectrum, v, options, criterion.band_hz);
    let mut sweep = Vec::with_capacity(speeds_kmh.len());
    for &v in speeds_kmh {
        sweep.push((v, power(v)?));
    }
    let above_at_lowest = sweep.first().is_some_and(|(_, p)| *p >= limit_w);
    // Power already at the limit at the lowest speed: that speed is the first reaching it, even
    // if the power dips below the limit and crosses again further up.
    let bracket = if above_at_lowest {
        None
    } else {
        sweep.windows(2).find(|w| w[0].1 < limit_w && w[1].1 >= limit_w).map(|w| (w[0].0, w[1].0))
    };
    let speed_kmh = match bracket {
        Some((mut lo, mut hi)) => {
            while hi - lo > 0.01 {
                let mid = 0.5 * (lo + hi);
                if power(mid)? >= limit_w {
                    hi = mid;
                } else {
                    lo = mid;
                }
            }
            Some(0.5 * (lo + hi))
        }
        None if above_at_lowest => sweep.first().map(|(v, _)| *v),
        None => None,
    };
    Ok(RideLimit { speed_kmh, above_at_lowest, sweep })
}

/// One point of the ride-limited-speed curve against roughness.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RoughnessPoint {
    /// Factor on the terrain's roughness coefficient.
    pub scale: f64,
    /// rms elevation of the scaled terrain over 0.05–5 cycles/m, m.
    pub rms_elevation_m: f64,
    /// The ride-limited speed.
    pub limit: RideLimit,
}

/// Ride-limited speed for each roughness scale of `spectrum`.
pub fn ride_limit_curve(
    model: &RideModel,
    spectrum: &TerrainSpectrum,
    options: &RandomOptions,
    criterion: &PowerLimit,
    speeds_kmh: &[f64],
    scales: &[f64],
) -> Result<Vec<RoughnessPoint>, QualityError> {
    scales
        .iter()
        .map(|&scale| {
            let scaled = spectrum.scaled(scale).map_err(|e| QualityError::Terrain(e.to_string()))?;
            Ok(RoughnessPoint {
                scale,
                rms_elevation_m: scaled.rms_elevation(0.05, 5.0),
                limit: ride_limited_speed(model, &scaled, options, criterion, speeds_kmh)?,
            })
        })
        .collect()
}
