//! The shock-limited speed: the speed at which the peak vertical acceleration at the driver's
//! seat over a discrete obstacle reaches a limit (2.5 g by default), the curve against obstacle
//! height that an off-road mobility model ingests beside the ride-limited speed against
//! roughness ([`crate::ride::limit`]).
//!
//! For each obstacle the vehicle crosses it by direct integration
//! ([`cross_obstacle_settling`], running on [`SHOCK_SETTLE_S`] after it) at each
//! speed of a coarse scan; the driver's vertical acceleration is low-pass filtered (zero phase:
//! a second-order Butterworth run forwards and backwards, −6 dB at the cut-off; 30 Hz by
//! default) and its largest magnitude is the peak. The peak need not grow with speed (a crossing
//! can excite the pitch mode at one speed and pass between the wheels' hops at another), so every
//! change between neighbouring scan speeds from below the limit to at-or-above it, or back, is
//! located by bisection on the speed ([`limit_windows`]) to [`SHOCK_TOLERANCE_KMH`]: each speed
//! window over the limit is reported, the first crossing is the shock-limited speed, and a limit
//! not reached over the scan is "not reached up to" its highest speed. A window narrower than the
//! scan's spacing between two speeds both below the limit is not seen.
//!
//! The peak is taken from the record's samples (every 1 ms by default, the transient's
//! `output_interval_s`). Where the input's slope jumps (a rigid wheel meeting a half-round) in
//! a model without compliance to smooth it, where the jump falls between samples moves the
//! filtered peak: by up to 3 % at 1 ms in the idealized single-degree-of-freedom test of
//! `tests/shock_limit.rs`, which samples at 0.1 ms. The M113 presets' curve is the same at
//! 0.1 ms as at 1 ms to 0.01 km/h (measured; 0.1 ms takes four times as long). The samples
//! come from the adaptive integrator's dense output ([`TransientOptions::dense_output`]): its
//! steps follow the error control instead of landing on every sample, twice as fast, and the
//! limits are those of landing to the bisection's tolerance (tested).

use crate::model::RideModel;
use crate::numbers::compact;
use crate::numeric::parallel::*;
use crate::ride::filter::{AnalogFilter, DigitalFilter, Prewarp};
use crate::ride::limit::{LimitWindow, limit_windows};
use crate::speed::Speed;
use crate::terrain::Terrain;
use crate::transient::crossing::cross_obstacle_settling;
use crate::transient::{TransientError, TransientOptions};
use serde::Serialize;

/// Standard gravity, m/s².
pub const STANDARD_GRAVITY_M_S2: f64 = 9.80665;

/// The customary limit of the shock-limited speed: 2.5 g peak vertical acceleration at the
/// driver's seat.
pub const DEFAULT_LIMIT_G: f64 = 2.5;

/// The customary low-pass cut-off of the driver's acceleration before the peak is taken, Hz.
pub const DEFAULT_LOW_PASS_HZ: f64 = 30.0;

/// The usual obstacles of a shock-limited-speed curve: half-rounds of 4 to 16 inches in steps
/// of 2 inches, as heights in metres.
pub const DEFAULT_HEIGHTS_M: [f64; 7] = [0.1016, 0.1524, 0.2032, 0.254, 0.3048, 0.3556, 0.4064];

/// The default coarse scan of speeds, km/h (START:STOP:STEP).
pub const DEFAULT_SPEEDS_KMH: &str = "2:60:2";

/// Time each crossing runs on after the rearmost contact point has left the obstacle, s: the
/// peak is over by then (the A1's and A2's curves over 8, 12 and 16 inch half-rounds are the
/// same as with the thesis transients' 3 s, in half the time).
pub const SHOCK_SETTLE_S: f64 = 1.0;

/// Width of the bracket at which the bisection on speed stops, km/h.
pub const SHOCK_TOLERANCE_KMH: f64 = 0.05;

/// What the shock-limited speed is computed with.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ShockOptions {
    /// The limit on the filtered peak vertical acceleration at the driver's seat, m/s².
    pub limit_m_s2: f64,
    /// Cut-off of the zero-phase low-pass filter applied before the peak is taken, Hz; `None`
    /// for the raw peak.
    pub low_pass_hz: Option<f64>,
    /// The coarse scan of speeds, km/h, increasing.
    pub speeds_kmh: Vec<f64>,
    /// The transient's options (laws, integrator, contact model; the duration is each
    /// crossing's own).
    pub transient: TransientOptions,
    /// Time each crossing runs on after the rearmost contact point has left the obstacle, s.
    pub settle_s: f64,
}

impl Default for ShockOptions {
    /// 2.5 g, 30 Hz, 2 to 60 km/h by 2 km/h, 1 s to settle, the thesis's laws with unilateral contact (a wheel
    /// may leave the ground over an obstacle), rigid wheels rolling on the obstacle (the
    /// envelope: point contact's input rises through a half-round's vertical tangent and
    /// spikes at walking speed), the default integrator, the accelerations recorded.
    fn default() -> Self {
        let laws = crate::model::forces::ForceLaws {
            contact: crate::model::forces::Contact::Unilateral,
            ..crate::model::forces::ForceLaws::thesis()
        };
        ShockOptions {
            limit_m_s2: DEFAULT_LIMIT_G * STANDARD_GRAVITY_M_S2,
            low_pass_hz: Some(DEFAULT_LOW_PASS_HZ),
            speeds_kmh: (1..=30).map(|k| 2.0 * k as f64).collect(),
            transient: TransientOptions {
                laws,
                record: crate::transient::Record::Accelerations,
                contact_model: crate::terrain::contact::ContactModel::Envelope,
                // Every crossing's 1 ms record on the dense output: the steps follow the
                // error control instead of landing on each sample (the limits as with
                // landing to 0.01 km/h, docs/mobility.md).
                dense_output: true,
                ..TransientOptions::default()
            },
            settle_s: SHOCK_SETTLE_S,
        }
    }
}

/// The shock-limited speed over one obstacle.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ShockLimit {
    /// The obstacle.
    pub obstacle: Terrain,
    /// Its height, m.
    pub height_m: f64,
    /// Speed where the filtered peak first reaches the limit (the start of the first window),
    /// km/h; `None` if it stays below the limit over the whole scan.
    pub speed_kmh: Option<f64>,
    /// Whether the peak is at or above the limit already at the lowest speed of the scan.
    pub above_at_lowest: bool,
    /// Every speed window in which the filtered peak is at or above the limit, in order.
    pub windows: Vec<LimitWindow>,
    /// The scan: (speed km/h, filtered peak m/s²).
    pub scan: Vec<(f64, f64)>,
}

impl ShockLimit {
    /// One sentence on this limit against `limit_m_s2` (m/s²): where it is first reached (or
    /// that it is not reached up to the scan's highest speed), and each window over it.
    pub fn note(&self, limit_m_s2: f64) -> String {
        let g = compact(limit_m_s2 / STANDARD_GRAVITY_M_S2);
        let highest = self.scan.last().map_or(f64::NAN, |p| p.0);
        let Some(first) = self.windows.first() else {
            return format!("{g} g not reached up to {} km/h", compact(highest));
        };
        let start = if self.above_at_lowest {
            format!("above {g} g already at {} km/h", compact(first.from_kmh))
        } else {
            format!("reaches {g} g at {:.2} km/h", first.from_kmh)
        };
        match self.windows.len() {
            1 if first.to_highest => format!("{start}; above it up to {} km/h", compact(highest)),
            1 => format!("{start}; back below it from {:.2} km/h", first.to_kmh),
            n => format!("{start}; above it in {n} speed windows"),
        }
    }
}

/// The height of an obstacle, m (a profile's highest point above its first).
pub fn obstacle_height(obstacle: &Terrain) -> f64 {
    match obstacle {
        Terrain::Flat => 0.0,
        Terrain::Semicircle { height_m } | Terrain::Block { height_m, .. } => *height_m,
        Terrain::Profile(p) => p.heights().iter().copied().fold(0.0, f64::max),
    }
}

/// `signal` (sampled at `sample_rate_hz`, Hz) through the zero-phase low-pass filter of
/// cut-off `cutoff_hz` (Hz): a second-order Butterworth run forwards and backwards (−6 dB at the
/// cut-off, no phase); the signal itself for `None`. An error for a cut-off that is not between
/// 0 and the Nyquist frequency.
pub fn low_pass(signal: &[f64], sample_rate_hz: f64, cutoff_hz: Option<f64>) -> Result<Vec<f64>, TransientError> {
    let Some(fc) = cutoff_hz else { return Ok(signal.to_vec()) };
    let invalid = |reason: String| TransientError::Invalid { option: "low-pass cut-off", reason };
    if !(fc.is_finite() && fc > 0.0 && fc < 0.5 * sample_rate_hz) {
        return Err(invalid(format!(
            "must lie between 0 and the Nyquist frequency {} Hz, got {} Hz",
            compact(0.5 * sample_rate_hz),
            compact(fc)
        )));
    }
    // Second-order Butterworth: poles ωc e^{±j3π/4}, unit gain at zero frequency.
    let wc = std::f64::consts::TAU * fc;
    let pole = crate::numeric::linalg::C64::from_polar(wc, 0.75 * std::f64::consts::PI);
    let analog =
        AnalogFilter::from_zeros_poles(&[], &[pole, pole.conj()], wc * wc).map_err(|e| invalid(e.to_string()))?;
    let filter = DigitalFilter::bilinear(&analog, sample_rate_hz, Prewarp::AtFrequency(fc))
        .map_err(|e| invalid(e.to_string()))?;
    let forward = filter.apply(signal);
    let mut backward: Vec<f64> = forward.into_iter().rev().collect();
    backward = filter.apply(&backward);
    backward.reverse();
    Ok(backward)
}

/// The filtered peak (largest magnitude, m/s²) of the driver's vertical acceleration when
/// `model` crosses `obstacle` at `speed_kmh` (km/h) with `options`.
pub fn filtered_peak(
    model: &RideModel,
    obstacle: &Terrain,
    speed_kmh: f64,
    options: &ShockOptions,
) -> Result<f64, TransientError> {
    let speed = Speed::from_kmh(speed_kmh);
    let (run, _) = cross_obstacle_settling(model, obstacle, speed, &options.transient, options.settle_s)?;
    let vertical = run.channel("driver_vertical_acc_m_s2").ok_or_else(|| TransientError::Invalid {
        option: "record",
        reason: "the run recorded no driver vertical acceleration".into(),
    })?;
    let filtered = low_pass(&vertical.values, 1.0 / options.transient.output_interval_s, options.low_pass_hz)?;
    let peak = filtered.iter().fold(0.0_f64, |m, a| m.max(a.abs()));
    if !peak.is_finite() {
        return Err(TransientError::Invalid {
            option: "peak",
            reason: format!("the filtered peak at {} km/h is not finite", compact(speed_kmh)),
        });
    }
    Ok(peak)
}

/// Checks the options before any crossing: a positive finite limit, a cut-off below the
/// Nyquist frequency, an increasing scan of valid speeds.
fn check(options: &ShockOptions) -> Result<(), TransientError> {
    let invalid = |option: &'static str, reason: String| Err(TransientError::Invalid { option, reason });
    if !(options.limit_m_s2.is_finite() && options.limit_m_s2 > 0.0) {
        return invalid("limit", format!("must be positive, got {} m/s²", compact(options.limit_m_s2)));
    }
    low_pass(&[0.0], 1.0 / options.transient.output_interval_s, options.low_pass_hz)?;
    if options.speeds_kmh.is_empty() {
        return invalid("speeds", "give at least one speed".into());
    }
    for v in &options.speeds_kmh {
        if let Err(e) = Speed::from_kmh(*v).checked() {
            return invalid("speeds", e.reason());
        }
    }
    if options.speeds_kmh.windows(2).any(|w| w[1] <= w[0]) {
        return invalid("speeds", "must increase".into());
    }
    Ok(())
}

/// The shock-limited speed of `model` over `obstacle` (module docs): the coarse scan in
/// parallel over its speeds, then each crossing of the limit by bisection.
pub fn shock_limited_speed(
    model: &RideModel,
    obstacle: &Terrain,
    options: &ShockOptions,
) -> Result<ShockLimit, TransientError> {
    check(options)?;
    let peak = |v: f64| filtered_peak(model, obstacle, v, options);
    // Collected first, so that the error is the lowest failed speed's, whatever the threads.
    let peaks: Vec<Result<f64, TransientError>> = options.speeds_kmh.par_iter().map(|&v| peak(v)).collect();
    let peaks: Vec<f64> = peaks.into_iter().collect::<Result<_, _>>()?;
    let scan: Vec<(f64, f64)> = options.speeds_kmh.iter().copied().zip(peaks).collect();
    let limit = options.limit_m_s2;
    let windows = limit_windows(&scan, limit, SHOCK_TOLERANCE_KMH, peak)?;
    Ok(ShockLimit {
        obstacle: obstacle.clone(),
        height_m: obstacle_height(obstacle),
        speed_kmh: windows.first().map(|w| w.from_kmh),
        above_at_lowest: scan.first().is_some_and(|(_, p)| *p >= limit),
        windows,
        scan,
    })
}

/// The shock-limited speed over each of `obstacles`, in parallel across them.
pub fn shock_limit_curve(
    model: &RideModel,
    obstacles: &[Terrain],
    options: &ShockOptions,
) -> Result<Vec<ShockLimit>, TransientError> {
    check(options)?;
    let limits: Vec<_> = obstacles.par_iter().map(|o| shock_limited_speed(model, o, options)).collect();
    limits.into_iter().collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The zero-phase filter passes a slow sine unchanged in phase, halves the amplitude at the
    /// cut-off (−6 dB: the second-order Butterworth's −3 dB twice) and removes a fast one.
    #[test]
    fn the_low_pass_is_zero_phase_and_minus_6_db_at_the_cut_off() {
        let fs = 1000.0;
        let sine = |f: f64| (0..4000).map(|k| (std::f64::consts::TAU * f * k as f64 / fs).sin()).collect::<Vec<_>>();
        let middle = |x: &[f64]| x[1000..3000].iter().fold(0.0_f64, |m, v| m.max(v.abs()));
        let slow = low_pass(&sine(2.0), fs, Some(30.0)).unwrap();
        let original = sine(2.0);
        assert!(slow[1000..3000].iter().zip(&original[1000..3000]).all(|(a, b)| (a - b).abs() < 1e-3));
        assert!((middle(&low_pass(&sine(30.0), fs, Some(30.0)).unwrap()) - 0.5).abs() < 0.01);
        assert!(middle(&low_pass(&sine(300.0), fs, Some(30.0)).unwrap()) < 0.02);
        assert!(low_pass(&sine(2.0), fs, Some(600.0)).is_err());
    }
}
