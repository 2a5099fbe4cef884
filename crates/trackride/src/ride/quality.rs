//! Ride quality of a vehicle over a random terrain at the driver's seat: absorbed power
//! vertical and fore-aft (thesis Chapter 5) per band, and ISO 2631-1 weighted rms.

use super::absorbed_power::{AbsorbedPower, Axis, average_power};
use super::iso2631::{Weighting, weighted_rms_from_psd};
use super::{RideError, UniformPsd};
use crate::model::{OutputKind, RideModel};
use crate::random_response::{RandomError, RandomOptions, RandomResponse, random_response};
use crate::speed::Speed;
use crate::terrain::spectrum::TerrainSpectrum;
use serde::Serialize;

/// Absorbed power in one frequency band.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BandPower {
    /// Lowest bin centre included, Hz.
    pub low_hz: f64,
    /// Highest bin centre included, Hz.
    pub high_hz: f64,
    /// Vertical absorbed power, W.
    pub vertical_w: f64,
    /// Fore-aft absorbed power, W.
    pub horizontal_w: f64,
    /// Their sum (eq 5.7), W.
    pub total_w: f64,
}

/// Ride quality at the driver's seat.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RideQuality {
    /// Speed, km/h.
    pub speed_kmh: f64,
    /// Vertical absorbed power over the widest band, W.
    pub vertical_w: f64,
    /// Fore-aft absorbed power over the widest band, W.
    pub horizontal_w: f64,
    /// Total absorbed power over the widest band, W.
    pub total_w: f64,
    /// Every requested band.
    pub bands: Vec<BandPower>,
    /// ISO 2631-1 Wk-weighted rms vertical acceleration at the seat over the bins, m/s².
    pub iso_vertical_wk_m_s2: f64,
    /// ISO 2631-1 Wd-weighted rms fore-aft acceleration at the seat over the bins, m/s².
    pub iso_horizontal_wd_m_s2: f64,
    /// Unweighted rms vertical and fore-aft accelerations at the seat, m/s².
    pub rms_vertical_m_s2: f64,
    /// Unweighted rms fore-aft acceleration, m/s².
    pub rms_horizontal_m_s2: f64,
    /// Bin centres, Hz.
    pub frequencies_hz: Vec<f64>,
    /// Vertical absorbed power per bin (widest band), W.
    pub vertical_contributions_w: Vec<f64>,
    /// Fore-aft absorbed power per bin (widest band), W.
    pub horizontal_contributions_w: Vec<f64>,
    /// Shock absorbers beyond their break velocity.
    pub beyond_break: Vec<bool>,
    /// Bump stops in contact.
    pub bump_contact: Vec<bool>,
    /// Whether the linearization converged at every bin.
    pub converged: bool,
}

/// Why ride quality could not be computed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum QualityError {
    /// The response.
    #[error(transparent)]
    Random(#[from] RandomError),
    /// The spectra.
    #[error(transparent)]
    Ride(#[from] RideError),
    /// The terrain could not be scaled or synthesized.
    #[error("terrain: {0}")]
    Terrain(String),
    /// A result is not a finite number: refused rather than reported.
    #[error("the {what} is not a finite number ({}): the response or the terrain input overflowed", crate::numbers::compact(*.value))]
    NonFinite {
        /// Which result (e.g. "total absorbed power, W").
        what: &'static str,
        /// Its value.
        value: f64,
    },
}

/// Driver's vertical and fore-aft acceleration PSDs, (m/s²)²/Hz (eqs 4.33–4.34, 4.57).
pub fn driver_acceleration_psds(model: &RideModel, response: &RandomResponse) -> (Vec<f64>, Vec<f64>) {
    let vertical = model.output_row(OutputKind::DriverVertical).unwrap_or_default();
    let horizontal = model.output_row(OutputKind::DriverLongitudinal).unwrap_or_default();
    (response.acceleration_psd(&vertical), response.acceleration_psd(&horizontal))
}

/// Ride quality of `model` over `spectrum` at `speed`, with absorbed power in each of `bands`
/// ((low, high) bin centres in Hz; the thesis's are (0.1, 10) and (0.1, 20)).
///
/// ```
/// use trackride::model::{ModelKind, RideModel};
/// use trackride::random_response::{RandomLinearization, RandomOptions};
/// use trackride::ride::quality::ride_quality;
/// use trackride::{speed::Speed, terrain::spectrum::TerrainSpectrum, vehicle::Vehicle};
/// let model = RideModel::new(&Vehicle::load("m113a1")?, ModelKind::IV)?;
/// let statistical = RandomLinearization::Statistical;
/// let options = RandomOptions { linearization: statistical, ..RandomOptions::default() };
/// let pasture = TerrainSpectrum::named("pasture")?;
/// let q = ride_quality(&model, &pasture, Speed::from_kmh(15.0), &options, &[(0.1, 10.0)])?;
/// let band = &q.bands[0];
/// assert!((band.total_w - (band.vertical_w + band.horizontal_w)).abs() < 1e-12); // eq 5.7
/// assert!((band.total_w - 8.76).abs() < 0.01); // W, at the 6 W criterion's band
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn ride_quality(
    model: &RideModel,
    spectrum: &TerrainSpectrum,
    speed: Speed,
    options: &RandomOptions,
    bands: &[(f64, f64)],
) -> Result<RideQuality, QualityError> {
    let response = random_response(model, spectrum, speed, options)?;
    let (sv, sh) = driver_acceleration_psds(model, &response);
    let step = response.step_hz;
    let start = response.frequencies[0];
    let (pv, ph) = (UniformPsd::new(start, step, &sv)?, UniformPsd::new(start, step, &sh)?);
    // Each band's bins first: a band the grid cannot give is the error, as it always was.
    let band_bins = bands.iter().map(|&(lo, hi)| pv.bins_in(lo, hi)).collect::<Result<Vec<_>, _>>()?;
    let (lo, hi) = (start, *response.frequencies.last().unwrap_or(&start));
    let (widest_lo, widest_hi) =
        bands.iter().copied().fold((f64::INFINITY, 0.0_f64), |(a, b), (l, h)| (a.min(l), b.max(h)));
    let (wl, wh) = if bands.is_empty() { (lo, hi) } else { (widest_lo, widest_hi) };
    let all_v = average_power(Axis::Vertical, &pv, wl, wh)?;
    let all_h = average_power(Axis::Horizontal, &ph, wl, wh)?;
    // A band's power is the sum of its bins' contributions, which the widest band (holding every
    // band's bins) has computed already: the same terms summed in the same order.
    let widest_first = *pv.bins_in(wl, wh)?.start();
    let band_sum = |all: &AbsorbedPower, bins: &std::ops::RangeInclusive<usize>| -> f64 {
        all.contributions_w[bins.start() - widest_first..=bins.end() - widest_first].iter().sum()
    };
    let out_bands = bands
        .iter()
        .zip(&band_bins)
        .map(|(&(lo, hi), bins)| {
            let (v, h) = (band_sum(&all_v, bins), band_sum(&all_h, bins));
            BandPower { low_hz: lo, high_hz: hi, vertical_w: v, horizontal_w: h, total_w: v + h }
        })
        .collect();
    let rms = |s: &[f64]| (s.iter().sum::<f64>() * step).sqrt();
    let quality = RideQuality {
        speed_kmh: speed.kmh(),
        vertical_w: all_v.total_w,
        horizontal_w: all_h.total_w,
        total_w: all_v.total_w + all_h.total_w,
        bands: out_bands,
        iso_vertical_wk_m_s2: weighted_rms_from_psd(Weighting::Wk, &pv, lo, hi)?,
        iso_horizontal_wd_m_s2: weighted_rms_from_psd(Weighting::Wd, &ph, lo, hi)?,
        rms_vertical_m_s2: rms(&sv),
        rms_horizontal_m_s2: rms(&sh),
        frequencies_hz: all_v.frequencies_hz,
        vertical_contributions_w: all_v.contributions_w,
        horizontal_contributions_w: all_h.contributions_w,
        beyond_break: response.beyond_break,
        bump_contact: response.bump_contact,
        converged: response.converged.iter().all(|c| *c),
    };
    check_finite(&quality)?;
    Ok(quality)
}

/// Refuses a ride quality with a non-finite number ([`QualityError::NonFinite`]).
fn check_finite(q: &RideQuality) -> Result<(), QualityError> {
    let bands = q.bands.iter().flat_map(|b| {
        [("band absorbed power (vertical), W", b.vertical_w), ("band absorbed power (fore-aft), W", b.horizontal_w)]
    });
    let per_bin = q.vertical_contributions_w.iter().chain(&q.horizontal_contributions_w);
    let scalars = [
        ("vertical absorbed power, W", q.vertical_w),
        ("fore-aft absorbed power, W", q.horizontal_w),
        ("ISO 2631-1 Wk-weighted rms vertical acceleration, m/s²", q.iso_vertical_wk_m_s2),
        ("ISO 2631-1 Wd-weighted rms fore-aft acceleration, m/s²", q.iso_horizontal_wd_m_s2),
        ("rms vertical acceleration, m/s²", q.rms_vertical_m_s2),
        ("rms fore-aft acceleration, m/s²", q.rms_horizontal_m_s2),
    ];
    let bins = per_bin.map(|v| ("absorbed power of a bin, W", *v));
    match scalars.into_iter().chain(bands).chain(bins).find(|(_, v)| !v.is_finite()) {
        Some((what, value)) => Err(QualityError::NonFinite { what, value }),
        None => Ok(()),
    }
}
