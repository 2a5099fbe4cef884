//! The rigid wheel's envelope in the frequency domain: its power gain on a terrain spectrum.
//!
//! The envelope e(x) of a wheel of radius r ([`super::contact::envelope_height`]) is not a
//! linear filter of the profile h(x): a wheel bridges a dip whatever its depth, and rides a
//! crest on an arc of its own radius. But every road wheel of one vehicle reads the same
//! envelope of the one profile, delayed by its wheelbase offset, so the wheels' input
//! cross-spectral matrix is S_ee(f) e^{−jω(τ_j − τ_k)}: of rank one, as for point contact, with
//! the envelope's PSD S_ee in place of the profile's S_hh. The response statistics of a
//! linear(ized) vehicle depend on its inputs through that matrix only, so the frequency domain
//! carries the envelope exactly once S_ee is known, for wheels of one radius. The thesis's
//! point contact reads S_hh (§3.3.2, eqs 3.6–3.9); this module gives the power gain
//! G(f) = S_ee(f)/S_hh(f) by which the frequency domain multiplies it.
//!
//! # Estimate
//! S_ee has no closed form for a Gaussian profile: it is estimated on one seeded realization
//! of the spectrum, synthesized over one full period ([`crate::terrain::synthesis`]) so that its
//! discrete Fourier lines are exact (no window, no leakage). The profile is extended
//! periodically by more than r at both ends, its envelope is computed exactly at each sample
//! (over the straight segments between samples), and G in each frequency bin is the ratio of
//! the envelope's power to the profile's over the Fourier lines in the bin:
//! G_j = Σ|E_k|² / Σ|H_k|². The realization is synthesized, as the Monte Carlo check's is, over
//! the spatial band of the bins at the speed (nothing shorter than V/f_max), with
//! [`ENVELOPE_GAIN_LINES_PER_BIN`] lines a bin at least, from its own seed
//! [`ENVELOPE_GAIN_SEED`] (not the Monte Carlo default), so the check compares two
//! realizations, not one with itself.
//!
//! G depends on the roughness's amplitude (like an equivalent linearization): it tends to 1 as
//! the amplitude falls, where the profile's curvature stays below 1/r and the wheel follows it,
//! and to 1 as r → 0; on rough ground it falls below 1 at the short wavelengths a wheel cannot
//! follow.

use super::spectrum::TerrainSpectrum;
use super::synthesis::{SynthesisError, SynthesisOptions, synthesize};

/// Seed of the realization the envelope's power gain is estimated on.
pub const ENVELOPE_GAIN_SEED: u64 = 0x0e4e_1095;

/// Least number of Fourier lines of the realization in each frequency bin.
pub const ENVELOPE_GAIN_LINES_PER_BIN: f64 = 32.0;

/// Least length of the realization, m.
pub const ENVELOPE_GAIN_MIN_LENGTH_M: f64 = 1000.0;

/// Most samples of the realization (2^22).
pub const ENVELOPE_GAIN_MAX_SAMPLES: usize = 1 << 22;

/// The power gain G = S_ee/S_hh of the envelope of a rigid wheel of radius `radius_m` (m) over
/// a profile of `spectrum` driven at `speed_m_per_s` (m/s), in each frequency bin of width
/// `step_hz` (Hz) centred at `frequencies_hz` (Hz, increasing): dimensionless, 1 for a radius of
/// zero (module docs). An error when the realization cannot be synthesized (a band outside
/// the spectrum, too many samples).
///
/// The last [`CACHED_GAINS`] gains computed in the process are kept and returned again for the
/// same arguments (to the bit): a study asks for one gain many times over (each model of a
/// vehicle, each vehicle with wheels of one size, at the speeds of one scan), and each costs a
/// realization of some 10⁵ samples. Gains over tables of more than [`CACHED_TABLE_POINTS`]
/// points are not kept (each kept gain holds its own copy of the spectrum).
pub fn envelope_power_gain(
    spectrum: &TerrainSpectrum,
    radius_m: f64,
    speed_m_per_s: f64,
    frequencies_hz: &[f64],
    step_hz: f64,
) -> Result<Vec<f64>, SynthesisError> {
    let compute = || compute_envelope_power_gain(spectrum, radius_m, speed_m_per_s, frequencies_hz, step_hz);
    let small = match spectrum {
        TerrainSpectrum::PowerLaw(_) => true,
        TerrainSpectrum::Tabulated(t) => t.len() <= CACHED_TABLE_POINTS,
    };
    // The trivial gains cost nothing: not worth a place.
    if !small || frequencies_hz.is_empty() || radius_m <= 0.0 {
        return compute();
    }
    let key = GainKey {
        scalars: [radius_m, speed_m_per_s, step_hz].map(f64::to_bits),
        frequencies: frequencies_hz.iter().map(|f| f.to_bits()).collect(),
        spectrum: spectrum.clone(),
    };
    if let Some(gain) = cached_gain(&key) {
        return Ok(gain.to_vec());
    }
    let gain = compute()?;
    keep_gain(key, &gain);
    Ok(gain)
}

/// How many gains [`envelope_power_gain`] keeps.
pub const CACHED_GAINS: usize = 256;

/// Largest tabulated spectrum (points) whose gains [`envelope_power_gain`] keeps.
pub const CACHED_TABLE_POINTS: usize = 4096;

/// Drops the gains [`envelope_power_gain`] keeps (their memory; or to time the computation
/// afresh).
pub fn forget_kept_gains() {
    gains().clear();
}

/// The arguments of one gain, the numbers by their bits; compared field by field in this order,
/// the cheap ones first.
#[derive(PartialEq)]
struct GainKey {
    scalars: [u64; 3],
    frequencies: Vec<u64>,
    spectrum: TerrainSpectrum,
}

type Gains = std::collections::VecDeque<(GainKey, std::sync::Arc<[f64]>)>;

/// The kept gains, oldest first.
static GAINS: std::sync::Mutex<Gains> = std::sync::Mutex::new(Gains::new());

fn gains() -> std::sync::MutexGuard<'static, Gains> {
    // A poisoned lock only means another thread panicked while holding it: the list is whole.
    GAINS.lock().unwrap_or_else(std::sync::PoisonError::into_inner)
}

fn cached_gain(key: &GainKey) -> Option<std::sync::Arc<[f64]>> {
    gains().iter().find(|(k, _)| k == key).map(|(_, g)| g.clone())
}

fn keep_gain(key: GainKey, gain: &[f64]) {
    let mut gains = gains();
    if gains.iter().any(|(k, _)| *k == key) {
        return;
    }
    if gains.len() == CACHED_GAINS {
        gains.pop_front();
    }
    gains.push_back((key, gain.into()));
}

/// [`envelope_power_gain`] computed afresh.
fn compute_envelope_power_gain(
    spectrum: &TerrainSpectrum,
    radius_m: f64,
    speed_m_per_s: f64,
    frequencies_hz: &[f64],
    step_hz: f64,
) -> Result<Vec<f64>, SynthesisError> {
    let (Some(&first), Some(&last)) = (frequencies_hz.first(), frequencies_hz.last()) else {
        return Ok(Vec::new());
    };
    if radius_m <= 0.0 {
        return Ok(vec![1.0; frequencies_hz.len()]);
    }
    for (field, value) in [("speed", speed_m_per_s), ("bin width", step_hz), ("wheel radius", radius_m)] {
        if !(value.is_finite() && value > 0.0) {
            return Err(SynthesisError::Parameter { field, value, reason: "must be positive and finite".into() });
        }
    }
    let v = speed_m_per_s;
    let (f_lo, f_hi) = ((first - 0.5 * step_hz).max(0.5 * step_hz), last + 0.5 * step_hz);
    let spacing = (v / (10.0 * f_hi)).min(0.05);
    let period = ENVELOPE_GAIN_MIN_LENGTH_M.max(ENVELOPE_GAIN_LINES_PER_BIN * v / step_hz);
    let samples = ((period / spacing).ceil() as usize).next_power_of_two();
    if samples > ENVELOPE_GAIN_MAX_SAMPLES {
        return Err(SynthesisError::Parameter {
            field: "envelope realization length",
            value: samples as f64 * spacing,
            reason: format!(
                "needs more than {ENVELOPE_GAIN_MAX_SAMPLES} samples for {ENVELOPE_GAIN_LINES_PER_BIN} lines a {step_hz} Hz bin at {v} m/s: widen the bins"
            ),
        });
    }
    let options = SynthesisOptions {
        length: (samples - 1) as f64 * spacing,
        spacing,
        seed: ENVELOPE_GAIN_SEED,
        band: Some((f_lo / v, f_hi / v)),
    };
    let realization = synthesize(spectrum, &options)?;
    let heights = realization.heights();
    let envelope = periodic_envelope(&heights, spacing, radius_m)?;
    let line_power = |x: &[f64]| -> Result<Vec<f64>, SynthesisError> {
        Ok(crate::signal::rfft(x)?.iter().map(|c| c.norm_sqr()).collect())
    };
    let (profile_power, envelope_power) = (line_power(&heights)?, line_power(&envelope)?);
    // Line k lies at the temporal frequency k V/P.
    let line_hz = v / (samples as f64 * spacing);
    Ok(frequencies_hz
        .iter()
        .map(|&f| {
            let lines = ((f - 0.5 * step_hz) / line_hz).ceil().max(1.0) as usize
                ..(((f + 0.5 * step_hz) / line_hz).ceil() as usize).min(profile_power.len());
            let (e, h): (f64, f64) =
                lines.map(|k| (envelope_power[k], profile_power[k])).fold((0.0, 0.0), |a, b| (a.0 + b.0, a.1 + b.1));
            if h > 0.0 { e / h } else { 1.0 }
        })
        .collect())
}

/// The describing gain of a rigid wheel's envelope on a sinusoidal profile: the first-harmonic
/// amplitude of the envelope of a wheel of radius `radius_m` (m) over h(x) = A cos(2π x/λ)
/// (A = `amplitude_m`, λ = `wavelength_m`, m), relative to A; dimensionless, 1 for a radius or
/// an amplitude of zero. The envelope is even, so the gain has no phase. It tends to 1 as the
/// amplitude falls: while the wheel follows the profile (curvature A k² below 1/r, k = 2π/λ)
/// its centre runs on the profile's parallel curve, whose first harmonic departs from A by the
/// order of (A k)² A k² r; it falls once the wheel bridges the troughs. Computed on 128 points of one wavelength, each envelope value the highest
/// of h(s) + √(r² − (s − x)²) over s on a grid of λ/512 (refined by a parabola) within the reach where another crest
/// could carry the wheel (|s − x| ≤ min(r, 2√(2Ar) + λ)).
pub fn envelope_sinusoid_gain(amplitude_m: f64, wavelength_m: f64, radius_m: f64) -> f64 {
    let (a, lambda, r) = (amplitude_m, wavelength_m, radius_m);
    if !(a > 0.0 && r > 0.0 && lambda > 0.0) {
        return 1.0;
    }
    let k = std::f64::consts::TAU / lambda;
    // A crest at a distance d carries the wheel only if the circle there is less than 2A
    // below its top: d²/(2r) < 2A.
    let reach = r.min(2.0 * (2.0 * a * r).sqrt() + lambda);
    let step = lambda / 512.0;
    let steps = (reach / step).ceil() as i64;
    let height = |x: f64, j: i64| {
        let d = (j as f64 * step).clamp(-r, r);
        a * (k * (x + d)).cos() + (r * r - d * d).sqrt()
    };
    // The highest grid point, refined by the parabola through it and its neighbours.
    let envelope = |x: f64| {
        let best = (-steps..=steps)
            .map(|j| (j, height(x, j)))
            .fold((0, f64::NEG_INFINITY), |b, p| if p.1 > b.1 { p } else { b });
        let (j, top) = best;
        let (left, right) = (height(x, j - 1), height(x, j + 1));
        let curvature = 2.0 * top - left - right;
        let refined =
            if j.abs() < steps && curvature > 0.0 { top + (right - left).powi(2) / (8.0 * curvature) } else { top };
        refined - r
    };
    const POINTS: usize = 128;
    let first_harmonic: f64 = (0..POINTS)
        .map(|i| {
            let x = i as f64 * lambda / POINTS as f64;
            envelope(x) * (k * x).cos()
        })
        .sum::<f64>()
        * 2.0
        / POINTS as f64;
    first_harmonic / a
}

/// The envelope (m) at each sample of one period of a periodic profile sampled every
/// `spacing` m, for a wheel of radius `radius_m`: exact over the straight segments between
/// the samples (`contact::segment_top`), the period extended by its own ends by more than the
/// radius each side.
///
/// The segments are searched outward from the wheel's centre, two at a time (one each side),
/// until none further out could beat the best found: the circle's height at a distance d is at
/// most r − d²/(2r) (√(1 − u) ≤ 1 − u/2), so once the highest sample within reach plus that
/// bound at the next segments' distance is below the best (with a rounding allowance of 1e-12
/// of the scale), the rest cannot win. The skipped segments cannot hold the maximum, so the
/// result is the full search's to the bit.
fn periodic_envelope(heights: &[f64], spacing: f64, radius_m: f64) -> Result<Vec<f64>, SynthesisError> {
    use super::contact::Segment;
    use crate::numeric::parallel::*;
    let (n, r) = (heights.len() as isize, radius_m);
    let margin = (r / spacing).ceil() as isize + 2;
    // Sample k of the extension is sample k − margin of the periodic profile.
    let h: Vec<f64> = (-margin..n + margin).map(|i| heights[i.rem_euclid(n) as usize]).collect();
    let at = |k: usize| ((k as isize - margin) as f64 * spacing, h[k]);
    // Segment k joins samples k and k + 1.
    let segments: Vec<Segment> = (0..h.len() - 1).map(|k| Segment::new((at(k), at(k + 1)), r)).collect();
    let within_reach = window_max(&h, margin as usize);
    let slack = 1e-12 * (r + h.iter().fold(0.0_f64, |a, b| a.max(b.abs())));
    // The d-th segments out from the centre (either side) have their nearest ends d spacings
    // from it, less the rounding of the positions; the most the circle adds there.
    let rounding = 1e-15 * h.len() as f64 * spacing;
    let m = margin as usize;
    let reach: Vec<f64> = (0..m)
        .map(|d| {
            let near = (d as f64 * spacing - rounding).max(0.0);
            (r - near * near * (0.5 / r)).max(0.0) + slack
        })
        .collect();
    let envelope = |i: isize| {
        let j = (i + margin) as usize;
        let x = at(j).0;
        let top = |k: usize| segments[k].top_or_below(r, x);
        // The two segments meeting at the centre's own sample.
        let mut best = top(j - 1).max(top(j));
        for (d, &reach) in reach.iter().enumerate().skip(1) {
            if within_reach[j] + reach <= best {
                break;
            }
            // Both evaluated outright: a test of each against its own bound mispredicts
            // more often than it saves a square root.
            best = best.max(top(j - 1 - d)).max(top(j + d));
        }
        best - r
    };
    Ok((0..n).into_par_iter().map(envelope).collect())
}

/// The largest of `values[j − half ..= j + half]` (clipped to the slice) at each j: one pass
/// with a queue of the candidates' indices, their values decreasing. The values must not be NaN
/// (the synthesized heights are finite).
fn window_max(values: &[f64], half: usize) -> Vec<f64> {
    let mut queue = std::collections::VecDeque::with_capacity(2 * half + 2);
    let mut out = Vec::with_capacity(values.len());
    let push = |queue: &mut std::collections::VecDeque<usize>, k: usize| {
        while queue.back().is_some_and(|&b| values[b] <= values[k]) {
            queue.pop_back();
        }
        queue.push_back(k);
    };
    for k in 0..half.min(values.len()) {
        push(&mut queue, k);
    }
    for j in 0..values.len() {
        if j + half < values.len() {
            push(&mut queue, j + half);
        }
        while queue.front().is_some_and(|&f| f + half < j) {
            queue.pop_front();
        }
        out.push(queue.front().map_or(f64::NEG_INFINITY, |&f| values[f]));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The envelope by the full search: every segment within the radius of every sample.
    fn full_envelope(heights: &[f64], spacing: f64, r: f64) -> Vec<f64> {
        let n = heights.len() as isize;
        let margin = (r / spacing).ceil() as isize + 2;
        let point = |k: isize| (k as f64 * spacing, heights[k.rem_euclid(n) as usize]);
        (0..n)
            .map(|i| {
                let x = i as f64 * spacing;
                (i - margin..i + margin)
                    .filter_map(|k| super::super::contact::segment_top((point(k), point(k + 1)), r, x))
                    .fold(f64::NEG_INFINITY, f64::max)
                    - r
            })
            .collect()
    }

    /// A kept gain is the gain computed afresh, and a new argument is not served a kept one.
    #[test]
    fn a_kept_gain_is_the_computed_one() {
        let bins = bins();
        let first = envelope_power_gain(&pasture(), 0.305, 4.0, &bins, 0.1).unwrap();
        let again = envelope_power_gain(&pasture(), 0.305, 4.0, &bins, 0.1).unwrap();
        let fresh = compute_envelope_power_gain(&pasture(), 0.305, 4.0, &bins, 0.1).unwrap();
        assert_eq!(first, fresh);
        assert_eq!(again, fresh);
        let other = envelope_power_gain(&pasture(), 0.305, 4.5, &bins, 0.1).unwrap();
        assert_eq!(other, compute_envelope_power_gain(&pasture(), 0.305, 4.5, &bins, 0.1).unwrap());
        assert_ne!(other, first);
        // A speed of zero is refused, not planned into an impossible realization.
        let stopped = envelope_power_gain(&pasture(), 0.305, 0.0, &bins, 0.1);
        assert!(matches!(stopped, Err(SynthesisError::Parameter { field: "speed", .. })), "{stopped:?}");
    }

    /// The pruned search gives the full search's envelope to the bit, on rough and smooth
    /// profiles, wheels larger and smaller than the sample spacing.
    #[test]
    fn the_pruned_envelope_is_the_full_search() {
        let mut rng = crate::numeric::rng::SplitMix64::new(7);
        for (scale, spacing, r) in [(0.05, 0.01, 0.305), (0.001, 0.02, 0.3), (0.3, 0.05, 0.2), (0.02, 0.5, 0.3)] {
            let mut walk = 0.0;
            let heights: Vec<f64> = (0..700)
                .map(|_| {
                    walk += scale * (rng.next_f64() - 0.5);
                    walk + 0.3 * scale * (rng.next_f64() - 0.5)
                })
                .collect();
            let pruned = periodic_envelope(&heights, spacing, r).unwrap();
            let full = full_envelope(&heights, spacing, r);
            assert!(
                pruned.iter().zip(&full).all(|(a, b)| a.to_bits() == b.to_bits()),
                "scale {scale} spacing {spacing}"
            );
        }
    }

    #[test]
    fn the_window_maximum_is_the_slice_maximum() {
        let values = [3.0, 1.0, 4.0, 1.0, 5.0, 9.0, 2.0, 6.0, 5.0, 3.0, 5.0];
        for half in 0..5 {
            let expected: Vec<f64> = (0..values.len())
                .map(|j| {
                    values[j.saturating_sub(half)..=(j + half).min(values.len() - 1)]
                        .iter()
                        .copied()
                        .fold(f64::NEG_INFINITY, f64::max)
                })
                .collect();
            assert_eq!(window_max(&values, half), expected, "half {half}");
        }
    }

    fn pasture() -> TerrainSpectrum {
        TerrainSpectrum::named("pasture").unwrap()
    }

    fn bins() -> Vec<f64> {
        (1..=200).map(|k| 0.1 * k as f64).collect()
    }

    /// A wheel of radius zero reads the profile: the gain is 1 in every bin.
    #[test]
    fn no_radius_no_gain() {
        let g = envelope_power_gain(&pasture(), 0.0, 4.0, &bins(), 0.1).unwrap();
        assert!(g.iter().all(|&x| x == 1.0));
    }

    /// The sinusoid's describing gain: 1 at small amplitude (A k² r = 0.01: 0.9999875, as a
    /// brute-force maximization on a grid of 5e-7 m gives), falling with the amplitude once the wheel bridges the
    /// troughs, and the same as the exact envelope over the sampled sinusoid as a profile (its
    /// straight segments, [`periodic_envelope`]) to 2e-3.
    #[test]
    fn the_sinusoid_gain_follows_the_curvature() {
        let r = 0.305;
        let lambda = 1.0;
        let small = 0.01 / (r * (std::f64::consts::TAU / lambda).powi(2));
        let g = envelope_sinusoid_gain(small, lambda, r);
        assert!((g - 0.9999875).abs() < 1e-7, "{g}");
        assert_eq!(envelope_sinusoid_gain(0.05, lambda, 0.0), 1.0);
        let gains: Vec<f64> = [0.01, 0.03, 0.1].iter().map(|&a| envelope_sinusoid_gain(a, 0.5, r)).collect();
        assert!(gains[0] > gains[1] && gains[1] > gains[2] && gains[2] > 0.0, "{gains:?}");
        for (a, lambda) in [(0.03, 0.5), (0.1, 0.5), (0.02, 0.2)] {
            let n = 2048;
            let heights: Vec<f64> = (0..n).map(|i| a * (std::f64::consts::TAU * i as f64 / n as f64).cos()).collect();
            let e = periodic_envelope(&heights, lambda / n as f64, r).unwrap();
            let exact: f64 =
                e.iter().enumerate().map(|(i, v)| v * (std::f64::consts::TAU * i as f64 / n as f64).cos()).sum::<f64>()
                    * 2.0
                    / n as f64
                    / a;
            let gain = envelope_sinusoid_gain(a, lambda, r);
            assert!((gain - exact).abs() < 2e-3, "A {a} λ {lambda}: {gain} against {exact}");
        }
    }

    /// At small amplitude the wheel follows the profile, and departs from it by the square of
    /// its slopes: a pasture scaled to 1e-4 of its amplitude has a gain within 1e-3 of 1, and
    /// ten times that amplitude departs ten times as far (a relative departure linear in the
    /// amplitude). The full pasture loses power at the short wavelengths.
    #[test]
    fn the_gain_tends_to_one_at_small_amplitude() {
        let departure = |amplitude: f64| {
            let scaled = pasture().scaled(amplitude * amplitude).unwrap();
            let g = envelope_power_gain(&scaled, 0.305, 15.0 / 3.6, &bins(), 0.1).unwrap();
            g.iter().map(|x| (x - 1.0).abs()).fold(0.0, f64::max)
        };
        let (small, ten_times) = (departure(1e-4), departure(1e-3));
        assert!(small < 1e-3, "worst |G − 1| = {small}");
        assert!((8.0..12.0).contains(&(ten_times / small)), "departures {small} and {ten_times}");
        let full = envelope_power_gain(&pasture(), 0.305, 15.0 / 3.6, &bins(), 0.1).unwrap();
        assert!(full[150..].iter().all(|&x| x < 0.9), "15–20 Hz gains {:?}", &full[150..]);
    }
}
