//! The sweep engine: every combination (or a Latin hypercube sample) of parameter values ×
//! terrains × speeds, evaluated in parallel, deterministically, and splittable into shards
//! for a cluster job array.
//!
//! Cases are numbered 0 … N−1 in a fixed order (configurations outermost, then parameter
//! points, contact models, terrains and speeds); shard i of k runs the cases with number ≡ i (mod k), so shards are disjoint,
//! cover every case, and each case's result does not depend on the shard or the thread count.
//! A case that fails (invalid parameters, a diverging run) records its error and the sweep
//! goes on.

use super::StudyError;
use crate::modal::{self, ModeLabel};
use crate::model::forces::ForceLaws;
use crate::model::{LinearDamping, ModelKind, RideModel};
use crate::numeric::parallel::*;
use crate::numeric::rng::SplitMix64;
use crate::parse::ParseError;
use crate::random_response::RandomOptions;
use crate::ride::iso2631::{Weighting, WeightingFilter, vibration_dose_value};
use crate::ride::quality::ride_quality;
use crate::speed::Speed;
use crate::terrain::Terrain;
use crate::terrain::contact::ContactModel;
use crate::terrain::spectrum::TerrainSpectrum;
use crate::transient::TransientOptions;
use crate::transient::crossing::cross_obstacle;
use crate::vehicle::Override;
use crate::vehicle::Vehicle;
use serde::Serialize;
use std::collections::BTreeMap;
use std::ops::ControlFlow;
use std::str::FromStr;
use std::sync::atomic::{AtomicBool, Ordering};

/// One varied field: `field` from `from` to `to` in `count` values (linear).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Variation {
    /// Override path, e.g. `stations[*].trailing_arm.k_theta_nm_per_rad`.
    pub field: String,
    /// First value.
    pub from: f64,
    /// Last value.
    pub to: f64,
    /// Number of evenly spaced values from `from` to `to` (grid design); 0 for a range given
    /// without a count (`FIELD=FROM:TO`, which only a Latin hypercube takes).
    pub count: usize,
}

/// Largest count a variation may have: more is almost surely a step written where the count
/// belongs (`--vary` takes FROM:TO:COUNT, unlike the START:STOP:STEP of `--speeds`).
pub const VARIATION_COUNT_MAX: usize = 1_000;

impl FromStr for Variation {
    type Err = crate::Error;
    /// Parses `FIELD=FROM:TO:COUNT` (COUNT evenly spaced values, both ends included; a count,
    /// not a step, unlike the START:STOP:STEP of `--speeds` and `--grid`) or `FIELD=FROM:TO`
    /// (a range for a Latin hypercube, whose sample count is the design's).
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let malformed = |message: String| ParseError::new("variation", s, message);
        let (field, range) =
            s.split_once('=').ok_or_else(|| malformed(format!("`{s}`: expected FIELD=FROM:TO:COUNT")))?;
        let parts: Vec<&str> = range.split(':').map(str::trim).collect();
        let bad = |why: &str| {
            malformed(format!(
                "`{s}`: {why}; expected FIELD=FROM:TO:COUNT (COUNT values from FROM to TO, e.g. 20000:60000:5 for 20, 30, 40, 50, 60 kN s/m) or FIELD=FROM:TO with --lhs"
            ))
        };
        if !(2..=3).contains(&parts.len()) {
            return Err(bad("not two or three numbers separated by `:`").into());
        }
        let number = |t: &str, what: &str| match t.parse::<f64>() {
            Ok(x) if x.is_finite() => Ok(x),
            _ => Err(bad(&format!("{what} `{t}` is not a finite number"))),
        };
        let (from, to) = (number(parts[0], "FROM")?, number(parts[1], "TO")?);
        let count = match parts.get(2) {
            None => 0,
            Some(t) => match t.parse::<usize>() {
                Ok(0) => return Err(bad("COUNT must be at least 1").into()),
                Ok(n) if n > VARIATION_COUNT_MAX => {
                    return Err(bad(&format!(
                        "COUNT {n} is more than {VARIATION_COUNT_MAX} values: was a step meant? (--vary takes a count, --speeds and --grid a step)"
                    ))
                    .into());
                }
                Ok(n) => n,
                Err(_) => {
                    return Err(
                        bad(&format!("COUNT `{t}` is not a whole number of values (a count, not a step)")).into()
                    );
                }
            },
        };
        Override::number(field.trim(), from)?;
        Ok(Variation { field: field.trim().to_string(), from, to, count })
    }
}

impl Sweep {
    /// Checks that the variations' counts fit the design: every variation of a grid has a
    /// count; a Latin hypercube takes its ranges only (a count there would be ignored).
    pub fn check_design(&self) -> Result<(), StudyError> {
        for v in &self.variations {
            let (field, from, to) = (v.field.clone(), v.from, v.to);
            match (self.design, v.count) {
                (Design::Grid, 0) => return Err(StudyError::GridNeedsCount { field, from, to }),
                (Design::LatinHypercube { samples, .. }, count) if count > 0 => {
                    return Err(StudyError::HypercubeTakesRange { field, from, to, count, samples });
                }
                _ => {}
            }
        }
        Ok(())
    }
}

/// How parameter points are chosen.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub enum Design {
    /// Every combination of the variations' values.
    Grid,
    /// `samples` points of a Latin hypercube over the variations' ranges.
    LatinHypercube {
        /// Number of points.
        samples: usize,
        /// Seed.
        seed: u64,
    },
}

/// The axis of a band's absorbed power ([`Metric::Band`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum BandAxis {
    /// Vertical.
    Vertical,
    /// Fore-aft.
    Horizontal,
    /// Vertical plus fore-aft (eq 5.7).
    Total,
}

impl BandAxis {
    /// The axis's word in column names.
    pub fn name(self) -> &'static str {
        match self {
            BandAxis::Vertical => "vertical",
            BandAxis::Horizontal => "horizontal",
            BandAxis::Total => "total",
        }
    }
}

/// What each case reports. The absorbed powers `TotalW`, `VerticalW` and `HorizontalW` cover
/// every bin, 0.1 Hz to the random options' `max_hz`; `Total10HzW` covers 0.1–10 Hz (the
/// thesis's ride-quality band, that of the 6 W criterion); `Band` any band. The ride metrics
/// (the absorbed powers and `IsoVertical`) read a case's contact model in the frequency domain
/// (point, or the envelope's power gain); under the track model they have no value (the band
/// has no frequency-domain form), while the crossing metrics run it in the time domain.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub enum Metric {
    /// Total absorbed power at the driver's seat over 0.1 Hz to `max_hz`, W.
    TotalW,
    /// Vertical absorbed power over 0.1 Hz to `max_hz`, W.
    VerticalW,
    /// Fore-aft absorbed power over 0.1 Hz to `max_hz`, W.
    HorizontalW,
    /// Total absorbed power over 0.1–10 Hz, W (needs `max_hz` ≥ 10).
    Total10HzW,
    /// Absorbed power of one axis over a band of bin centres, W (within the bins); named
    /// `{axis}_{low}_{high}hz_w` as the band columns of `trackride ride`, e.g. `total_4_8hz_w`.
    Band {
        /// The axis.
        axis: BandAxis,
        /// Lowest bin centre included, Hz.
        low_hz: f64,
        /// Highest bin centre included, Hz.
        high_hz: f64,
    },
    /// ISO 2631-1 Wk-weighted rms vertical acceleration, m/s².
    IsoVertical,
    /// Undamped pitch frequency, Hz.
    PitchHz,
    /// Undamped bounce frequency, Hz.
    BounceHz,
    /// Peak driver vertical acceleration over the 20.32 cm semicircle at the case's speed, m/s²
    /// (with the case's contact model and the random options' contact length).
    PeakDriverAcc,
    /// ISO 2631-1 vibration dose value (W_k) of the driver's vertical acceleration over the same
    /// crossing, m/s^1.75 (the standard's measure for shocks).
    DriverVdv,
    /// Low-frequency (≤ 6 Hz) peak of the in-phase hull bounce transmissibility (the thesis's
    /// §4.6.3 measure), on the thesis's 0.1 Hz grid, treated as the sweep's [`PeakTreatment`].
    BouncePeak,
    /// Low-frequency peak of the pitch transmissibility a_1 φ/y0, treated likewise.
    PitchPeak,
    /// High-frequency (≥ 9 Hz) peak of the hull bounce transmissibility, treated likewise.
    BouncePeakHigh,
    /// Shock-limited speed over a half-round of this height, km/h
    /// ([`crate::mobility::shock`]: 2.5 g after the 30 Hz low-pass, unilateral contact, the
    /// case's contact model and the random options' contact length, scan 2–60 km/h); named
    /// `shock_limited_speed_{height}m_kmh`, e.g. `shock_limited_speed_0.3048m_kmh`. No value
    /// where the limit is not reached up to 60 km/h or already at 2 km/h. The case's speed
    /// does not enter.
    ShockLimitedSpeed {
        /// The half-round's height, m.
        height_m: f64,
    },
    /// Ride-limited speed over the case's terrain, km/h ([`crate::ride::limit`]: 6 W over
    /// 0.1–10 Hz, the random options and the case's contact model, scan 2–60 km/h). No value
    /// where the limit is not reached up to 60 km/h or already at 2 km/h. The case's speed does
    /// not enter.
    RideLimitedSpeed,
}

impl Metric {
    /// Column name.
    pub fn name(self) -> String {
        let fixed = match self {
            Metric::Band { axis, low_hz, high_hz } => return format!("{}_{low_hz}_{high_hz}hz_w", axis.name()),
            Metric::ShockLimitedSpeed { height_m } => return format!("shock_limited_speed_{height_m}m_kmh"),
            Metric::RideLimitedSpeed => "ride_limited_speed_kmh",
            Metric::TotalW => "total_w",
            Metric::VerticalW => "vertical_w",
            Metric::HorizontalW => "horizontal_w",
            Metric::Total10HzW => "total_10hz_w",
            Metric::IsoVertical => "iso_vertical_wk_m_s2",
            Metric::PitchHz => "pitch_hz",
            Metric::BounceHz => "bounce_hz",
            Metric::PeakDriverAcc => "peak_driver_acc_m_s2",
            Metric::DriverVdv => "driver_vdv_m_s1_75",
            Metric::BouncePeak => "bounce_peak_low",
            Metric::PitchPeak => "pitch_peak_low",
            Metric::BouncePeakHigh => "bounce_peak_high",
        };
        fixed.to_string()
    }

    /// The three band metrics (vertical, fore-aft, total) of the band `low_hz`..`high_hz` (bin
    /// centres, Hz).
    pub fn band(low_hz: f64, high_hz: f64) -> [Metric; 3] {
        [BandAxis::Vertical, BandAxis::Horizontal, BandAxis::Total].map(|axis| Metric::Band { axis, low_hz, high_hz })
    }

    /// The absorbed-power band of a ride metric, Hz (bin centres), for random options with
    /// bins up to `max_hz`; `None` for the others.
    pub fn band_hz(self, max_hz: f64) -> Option<(f64, f64)> {
        match self {
            Metric::TotalW | Metric::VerticalW | Metric::HorizontalW => Some((0.1, max_hz)),
            Metric::Total10HzW => Some((0.1, 10.0)),
            Metric::Band { low_hz, high_hz, .. } => Some((low_hz, high_hz)),
            _ => None,
        }
    }
}

/// Parses a band metric's name `{axis}_{low}_{high}hz_w` (Hz).
fn parse_band_metric(s: &str) -> Option<Metric> {
    let rest = s.strip_suffix("hz_w")?;
    let mut parts = rest.splitn(3, '_');
    let axis = match parts.next()? {
        "vertical" => BandAxis::Vertical,
        "horizontal" => BandAxis::Horizontal,
        "total" => BandAxis::Total,
        _ => return None,
    };
    let low_hz: f64 = parts.next()?.parse().ok()?;
    let high_hz: f64 = parts.next()?.parse().ok()?;
    (low_hz.is_finite() && high_hz.is_finite() && low_hz > 0.0 && high_hz > low_hz).then_some(Metric::Band {
        axis,
        low_hz,
        high_hz,
    })
}

/// Parses a shock-limited-speed metric's name `shock_limited_speed_{height}m_kmh` (m).
fn parse_shock_metric(s: &str) -> Option<Metric> {
    let height_m: f64 = s.strip_prefix("shock_limited_speed_")?.strip_suffix("m_kmh")?.parse().ok()?;
    (height_m.is_finite() && height_m > 0.0).then_some(Metric::ShockLimitedSpeed { height_m })
}

/// The speed-limit metrics' scan, km/h: 2 to 60 by 2.
fn limit_scan_kmh() -> Vec<f64> {
    (1..=30).map(|k| 2.0 * k as f64).collect()
}

/// A limited speed as a metric's value: none where the limit is not reached within the scan or
/// already reached at its lowest speed (km/h).
fn limited_speed(speed_kmh: Option<f64>, above_at_lowest: bool) -> Option<f64> {
    speed_kmh.filter(|_| !above_at_lowest)
}

/// The thesis's transient over the 20.32 cm semicircle at `speed_kmh` with the road wheels
/// reading it by `contact` (and averaging it over `contact_length_m`, m): the driver's peak
/// vertical acceleration (m/s²) and, if `with_vdv`, the VDV of its W_k-weighted history
/// (m/s^1.75; NaN otherwise).
fn semicircle_crossing(
    model: &RideModel,
    speed_kmh: f64,
    (contact, contact_length_m): (ContactModel, f64),
    with_vdv: bool,
) -> crate::Result<(f64, f64)> {
    let options = TransientOptions {
        laws: ForceLaws::thesis(),
        contact_model: contact,
        contact_length_m,
        ..TransientOptions::default()
    };
    let terrain = Terrain::Semicircle { height_m: 0.2032 };
    let (run, r) = cross_obstacle(model, &terrain, Speed::from_kmh(speed_kmh), &options)?;
    if !with_vdv {
        return Ok((r.driver_vertical.peak, f64::NAN));
    }
    let vertical = run
        .channel("driver_vertical_acc_m_s2")
        .ok_or(StudyError::MissingRecord { channel: "driver vertical acceleration" })?;
    let fs = 1.0 / options.output_interval_s;
    let weighted = WeightingFilter::new(Weighting::Wk, fs)?.apply(&vertical.values);
    Ok((r.driver_vertical.peak, vibration_dose_value(&weighted, fs)?))
}

impl FromStr for Metric {
    type Err = ParseError;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let all = [
            Metric::TotalW,
            Metric::VerticalW,
            Metric::HorizontalW,
            Metric::Total10HzW,
            Metric::IsoVertical,
            Metric::PitchHz,
            Metric::BounceHz,
            Metric::PeakDriverAcc,
            Metric::DriverVdv,
            Metric::BouncePeak,
            Metric::PitchPeak,
            Metric::BouncePeakHigh,
            Metric::RideLimitedSpeed,
        ];
        let alias = match s {
            "peak_driver_acc" => "peak_driver_acc_m_s2",
            "driver_vdv" => "driver_vdv_m_s1_75",
            "iso_vertical" => "iso_vertical_wk_m_s2",
            other => other,
        };
        all.into_iter()
            .find(|m| m.name() == alias)
            .or_else(|| parse_band_metric(alias))
            .or_else(|| parse_shock_metric(alias))
            .ok_or_else(|| {
            ParseError::new("metric", s, format!(
                "unknown metric `{s}`: use {}, a band's {{vertical,horizontal,total}}_LO_HIhz_w (e.g. total_4_8hz_w), or shock_limited_speed_Hm_kmh (H the half-round's height in m, e.g. shock_limited_speed_0.3048m_kmh)",
                all.iter().map(|m| m.name()).collect::<Vec<_>>().join(", ")
            ))
        })
    }
}

/// A named set of overrides: one discrete design alternative (e.g. the thesis's shock-absorber
/// configurations I–V of §4.6.3).
#[derive(Debug, Clone, PartialEq)]
pub struct Configuration {
    /// Name shown in the results.
    pub name: String,
    /// The overrides that make it.
    pub overrides: Vec<Override>,
}

/// A sweep definition.
#[derive(Debug, Clone)]
pub struct Sweep {
    /// Discrete alternatives, each combined with every parameter point (none: the base vehicle).
    pub configurations: Vec<Configuration>,
    /// Base vehicle.
    pub vehicle: Vehicle,
    /// Model.
    pub model: ModelKind,
    /// Varied fields.
    pub variations: Vec<Variation>,
    /// Point design.
    pub design: Design,
    /// Terrain names (spectra), for the ride metrics.
    pub terrains: Vec<String>,
    /// Speeds, km/h.
    pub speeds: Vec<f64>,
    /// Metrics.
    pub metrics: Vec<Metric>,
    /// Random-response options of the ride metrics (their contact length also that of the
    /// crossing metrics; their contact model is each case's).
    pub random: RandomOptions,
    /// Contact models, a dimension of the sweep (after the parameter points): each case reads
    /// the terrain by one, the crossing metrics in the time domain, the ride metrics by its
    /// frequency-domain form (point, envelope; the track's band has none: no value). The
    /// modes and the in-phase transmissibility peaks do not depend on it (a flat ground moved
    /// as a whole). Empty: point contact, and no `contact_model` column in the results.
    pub contact_models: Vec<ContactModel>,
    /// How the transmissibility-peak metrics treat the suspension.
    pub peaks: PeakTreatment,
}

/// How the transmissibility-peak metrics (`bounce_peak_low`, `pitch_peak_low`,
/// `bounce_peak_high`) treat the suspension's nonlinearities.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum PeakTreatment {
    /// Local equivalent linearization at the default options: piecewise-linear shock absorbers
    /// and Coulomb friction, bump stops off (the setting of Tables 4.10/4.11, §4.6.1).
    #[default]
    Linearized,
    /// Linear, each shock absorber at its nominal damping C̄1, no Coulomb friction or bump
    /// stops: the setting §4.6.3 states for its parametric studies ("nonlinearities due to
    /// Coulomb friction and bump stops are neglected", damping "the nominal values determined
    /// from the force-velocity characteristics").
    Nominal,
}

impl PeakTreatment {
    /// Name in study files and on the command line.
    pub fn name(self) -> &'static str {
        match self {
            PeakTreatment::Linearized => "linearized",
            PeakTreatment::Nominal => "nominal",
        }
    }
}

impl std::fmt::Display for PeakTreatment {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for PeakTreatment {
    type Err = ParseError;
    fn from_str(s: &str) -> Result<Self, ParseError> {
        [PeakTreatment::Linearized, PeakTreatment::Nominal].into_iter().find(|t| t.name() == s).ok_or_else(|| {
            ParseError::new("peaks", s, format!("peaks `{s}`: unknown peak treatment, use linearized or nominal"))
        })
    }
}

/// One case: its number, parameter values, terrain and speed.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Case {
    /// Case number, 0-based.
    pub index: usize,
    /// Configuration name (`base` without configurations).
    pub configuration: String,
    /// Value of each variation.
    pub values: Vec<f64>,
    /// How the road wheels read the terrain.
    pub contact_model: ContactModel,
    /// Terrain name.
    pub terrain: String,
    /// Speed, km/h.
    pub speed_kmh: f64,
}

/// The outcome of one case.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CaseResult {
    /// The case.
    pub case: Case,
    /// Metric values, in the order of `Sweep::metrics`, or the error that stopped the case.
    /// A value is `None` where the metric does not exist for the case (a transmissibility
    /// window without a local maximum: no peak); every `Some` value is finite.
    #[serde(serialize_with = "error_message")]
    pub outcome: Result<Vec<Option<f64>>, crate::Error>,
}

impl Sweep {
    /// The parameter points of the design.
    pub fn points(&self) -> Vec<Vec<f64>> {
        let value = |v: &Variation, k: usize, n: usize| {
            if n <= 1 { v.from } else { v.from + (v.to - v.from) * k as f64 / (n - 1) as f64 }
        };
        match self.design {
            Design::Grid => {
                let mut points = vec![Vec::new()];
                for v in &self.variations {
                    points = points
                        .into_iter()
                        .flat_map(|p| (0..v.count).map(move |k| [p.clone(), vec![value(v, k, v.count)]].concat()))
                        .collect();
                }
                points
            }
            Design::LatinHypercube { samples, seed } => {
                let mut rng = SplitMix64::new(seed);
                let columns: Vec<Vec<f64>> = self
                    .variations
                    .iter()
                    .map(|v| {
                        let mut strata: Vec<usize> = (0..samples).collect();
                        for i in (1..samples).rev() {
                            strata.swap(i, (rng.next_u64() % (i as u64 + 1)) as usize);
                        }
                        strata
                            .iter()
                            .map(|&s| v.from + (v.to - v.from) * (s as f64 + rng.next_f64()) / samples as f64)
                            .collect()
                    })
                    .collect();
                (0..samples).map(|i| columns.iter().map(|c| c[i]).collect()).collect()
            }
        }
    }

    /// The contact models of the cases: [`Sweep::contact_models`], or point contact alone.
    pub fn case_contact_models(&self) -> Vec<ContactModel> {
        if self.contact_models.is_empty() { vec![ContactModel::Point] } else { self.contact_models.clone() }
    }

    /// Every case, numbered: configurations outermost, then parameter points, contact models,
    /// terrains, speeds.
    pub fn cases(&self) -> Vec<Case> {
        let terrains = if self.terrains.is_empty() { vec![String::from("-")] } else { self.terrains.clone() };
        let configurations: Vec<String> = if self.configurations.is_empty() {
            vec!["base".into()]
        } else {
            self.configurations.iter().map(|c| c.name.clone()).collect()
        };
        let contact_models = self.case_contact_models();
        let mut out = Vec::new();
        for configuration in &configurations {
            for values in self.points() {
                for &contact_model in &contact_models {
                    for t in &terrains {
                        for &v in &self.speeds {
                            out.push(Case {
                                index: out.len(),
                                configuration: configuration.clone(),
                                values: values.clone(),
                                contact_model,
                                terrain: t.clone(),
                                speed_kmh: v,
                            });
                        }
                    }
                }
            }
        }
        out
    }

    /// Runs the cases of shard `shard` of `shards` (0-based; all when `shards` is 1) in
    /// parallel, calling `done()` after each.
    pub fn run(&self, shard: usize, shards: usize, done: &(dyn Fn() + Sync)) -> Vec<CaseResult> {
        let cases: Vec<Case> = self.cases().into_iter().filter(|c| c.index % shards.max(1) == shard).collect();
        cases
            .into_par_iter()
            .map(|case| {
                let outcome = self.evaluate(&case);
                done();
                CaseResult { case, outcome }
            })
            .collect()
    }

    /// Runs the cases numbered `indices` (each below [`Sweep::cases`]' count) in parallel: their
    /// results in the order of `indices`, each that of [`Sweep::run`] (a case's result does not
    /// depend on which others run with it). A distributed run (a Dask cluster) hands each
    /// worker a list of numbers.
    pub fn run_cases(&self, indices: &[usize]) -> Result<Vec<CaseResult>, StudyError> {
        let all = self.cases();
        let picked: Vec<Case> = indices
            .iter()
            .map(|&i| all.get(i).cloned().ok_or(StudyError::NoSuchCase { index: i, cases: all.len() }))
            .collect::<Result<_, _>>()?;
        Ok(self.run_given(picked))
    }

    /// Runs `cases` (of [`Sweep::cases`]) in parallel: their results in their order.
    pub fn run_given(&self, cases: Vec<Case>) -> Vec<CaseResult> {
        cases
            .into_par_iter()
            .map(|case| {
                let outcome = self.evaluate(&case);
                CaseResult { case, outcome }
            })
            .collect()
    }

    /// Runs the cases of shard `shard` of `shards` (as [`Sweep::run`]) after the first `skip`
    /// of them, in parallel, and hands each result to `emit`, on the calling thread, in case
    /// order: a case completed before an earlier one waits until that one is emitted. Cases are
    /// started in case order, so few wait. When `emit` returns [`ControlFlow::Break`], no
    /// further case is started and no further result is emitted. The results are those of
    /// [`Sweep::run`], whatever the thread count.
    pub fn run_in_order(
        &self,
        shard: usize,
        shards: usize,
        skip: usize,
        emit: &mut dyn FnMut(CaseResult) -> ControlFlow<()>,
    ) {
        let cases: Vec<Case> =
            self.cases().into_iter().filter(|c| c.index % shards.max(1) == shard).skip(skip).collect();
        let stop = AtomicBool::new(false);
        let (sender, receiver) = std::sync::mpsc::channel::<(usize, CaseResult)>();
        std::thread::scope(|scope| {
            let stop = &stop;
            scope.spawn(move || {
                // `par_bridge` takes the cases in order from the iterator as threads free up.
                cases.into_iter().enumerate().par_bridge().for_each_with(sender, |sender, (k, case)| {
                    if stop.load(Ordering::Relaxed) {
                        return;
                    }
                    let outcome = self.evaluate(&case);
                    let _ = sender.send((k, CaseResult { case, outcome }));
                });
            });
            let mut waiting = BTreeMap::new();
            let mut next = 0;
            for (k, result) in receiver {
                if stop.load(Ordering::Relaxed) {
                    continue;
                }
                waiting.insert(k, result);
                while let Some(result) = waiting.remove(&next) {
                    next += 1;
                    if emit(result).is_break() {
                        stop.store(true, Ordering::Relaxed);
                        break;
                    }
                }
            }
        });
    }

    fn evaluate(&self, case: &Case) -> crate::Result<Vec<Option<f64>>> {
        Speed::from_kmh(case.speed_kmh).checked().map_err(|e| StudyError::Speed { reason: e.reason() })?;
        let fixed: Vec<Override> = self
            .configurations
            .iter()
            .find(|c| c.name == case.configuration)
            .map(|c| c.overrides.clone())
            .unwrap_or_default();
        let varied: Vec<Override> = self
            .variations
            .iter()
            .zip(&case.values)
            .map(|(v, x)| Override::number(&v.field, *x))
            .collect::<Result<_, _>>()?;
        let overrides: Vec<Override> = fixed.into_iter().chain(varied).collect();
        let vehicle = self.vehicle.with_overrides(&overrides)?;
        let model = RideModel::new(&vehicle, self.model)?;
        let max_hz = self.random.max_hz;
        let needs_ride = self.metrics.iter().any(|m| m.band_hz(max_hz).is_some() || *m == Metric::IsoVertical);
        // Bands: [0] 0.1 Hz to max_hz (the widest), then each ride metric's own, checked
        // against the bins (a band beyond them would silently sum fewer bins).
        let mut bands = vec![(0.1, max_hz)];
        for m in &self.metrics {
            if let Some((lo, hi)) = m.band_hz(max_hz) {
                if lo < self.random.step_hz - 1e-9 || hi > max_hz + 1e-9 {
                    return Err(StudyError::MetricBand {
                        metric: m.name(),
                        low_hz: lo,
                        high_hz: hi,
                        step_hz: self.random.step_hz,
                        max_hz,
                    }
                    .into());
                }
                bands.push((lo, hi));
            }
        }
        // The track's band has no frequency-domain form: its ride metrics have no value.
        let quality = if needs_ride && case.contact_model != ContactModel::Track {
            let spectrum = TerrainSpectrum::named(&case.terrain)?;
            let random = RandomOptions { contact_model: case.contact_model, ..self.random };
            Some(ride_quality(&model, &spectrum, Speed::from_kmh(case.speed_kmh), &random, &bands)?)
        } else {
            None
        };
        let band_power = |m: &Metric| {
            let (lo, hi) = m.band_hz(max_hz)?;
            quality.as_ref()?.bands.iter().find(|b| b.low_hz == lo && b.high_hz == hi)
        };
        let needs_modes = self.metrics.iter().any(|m| matches!(m, Metric::PitchHz | Metric::BounceHz));
        let modes =
            if needs_modes { Some(modal::undamped_modes(&model.linear(LinearDamping::Undamped))?) } else { None };
        let needs_peaks =
            self.metrics.iter().any(|m| matches!(m, Metric::BouncePeak | Metric::PitchPeak | Metric::BouncePeakHigh));
        let peaks = if needs_peaks { Some(transmissibility_peaks(&model, self.peaks)?) } else { None };
        let peak = |k: usize| peaks.as_ref().and_then(|p: &[Option<f64>; 3]| p[k]);
        let needs_crossing = self.metrics.iter().any(|m| matches!(m, Metric::PeakDriverAcc | Metric::DriverVdv));
        let with_vdv = self.metrics.contains(&Metric::DriverVdv);
        let contact = (case.contact_model, self.random.contact_length_m);
        let crossing =
            if needs_crossing { Some(semicircle_crossing(&model, case.speed_kmh, contact, with_vdv)?) } else { None };
        let limits = self.speed_limits(&model, case)?;
        let frequency = |label: ModeLabel| {
            modes.as_ref().and_then(|ms| ms.iter().find(|m| m.label == label)).map(|m| m.undamped_hz)
        };
        let values: Vec<Option<f64>> = self
            .metrics
            .iter()
            .map(|m| match m {
                Metric::TotalW => quality.as_ref().map(|q| q.total_w),
                Metric::VerticalW => quality.as_ref().map(|q| q.vertical_w),
                Metric::HorizontalW => quality.as_ref().map(|q| q.horizontal_w),
                Metric::Total10HzW => band_power(m).map(|b| b.total_w),
                Metric::Band { axis, .. } => band_power(m).map(|b| match axis {
                    BandAxis::Vertical => b.vertical_w,
                    BandAxis::Horizontal => b.horizontal_w,
                    BandAxis::Total => b.total_w,
                }),
                Metric::IsoVertical => quality.as_ref().map(|q| q.iso_vertical_wk_m_s2),
                Metric::PitchHz => frequency(ModeLabel::Pitch),
                Metric::BounceHz => frequency(ModeLabel::Bounce),
                Metric::PeakDriverAcc => crossing.map(|c| c.0),
                Metric::DriverVdv => crossing.map(|c| c.1),
                Metric::BouncePeak => peak(0),
                Metric::PitchPeak => peak(1),
                Metric::BouncePeakHigh => peak(2),
                Metric::ShockLimitedSpeed { height_m } => {
                    limits.iter().find(|(h, _)| *h == Some(*height_m)).and_then(|(_, v)| *v)
                }
                Metric::RideLimitedSpeed => limits.iter().find(|(h, _)| h.is_none()).and_then(|(_, v)| *v),
            })
            .collect();
        // A value that is not finite is a failed computation, never a result.
        for (m, v) in self.metrics.iter().zip(&values) {
            if let Some(x) = v.filter(|x| !x.is_finite()) {
                return Err(StudyError::NotFinite { metric: m.name(), value: x }.into());
            }
        }
        Ok(values)
    }
}

impl Sweep {
    /// The speed-limit metrics of `case` on `model`: (half-round height m, or `None` for the
    /// ride-limited speed; the limited speed km/h, if any).
    fn speed_limits(&self, model: &RideModel, case: &Case) -> crate::Result<Vec<(Option<f64>, Option<f64>)>> {
        let mut out = Vec::new();
        let heights: Vec<f64> = self
            .metrics
            .iter()
            .filter_map(|m| match m {
                Metric::ShockLimitedSpeed { height_m } => Some(*height_m),
                _ => None,
            })
            .collect();
        if !heights.is_empty() {
            use crate::mobility::shock::{ShockOptions, shock_limited_speed};
            let base = ShockOptions::default();
            let options = ShockOptions {
                speeds_kmh: limit_scan_kmh(),
                transient: TransientOptions {
                    contact_model: case.contact_model,
                    contact_length_m: self.random.contact_length_m,
                    ..base.transient
                },
                ..base
            };
            for h in heights {
                let limit = shock_limited_speed(model, &Terrain::Semicircle { height_m: h }, &options)?;
                out.push((Some(h), limited_speed(limit.speed_kmh, limit.above_at_lowest)));
            }
        }
        if self.metrics.contains(&Metric::RideLimitedSpeed) && case.contact_model != ContactModel::Track {
            use crate::ride::limit::{DEFAULT_BAND_HZ, DEFAULT_LIMIT_W, PowerLimit, ride_limited_speed};
            let spectrum = TerrainSpectrum::named(&case.terrain)?;
            let random = RandomOptions { contact_model: case.contact_model, ..self.random };
            let criterion = PowerLimit { limit_w: DEFAULT_LIMIT_W, band_hz: DEFAULT_BAND_HZ };
            let limit = ride_limited_speed(model, &spectrum, &random, &criterion, &limit_scan_kmh())?;
            out.push((None, limited_speed(limit.speed_kmh, limit.above_at_lowest)));
        }
        Ok(out)
    }
}

/// [low bounce, low pitch, high bounce] peaks of the in-phase transmissibility (hull bounce
/// y/y0 and pitch a_1 φ/y0, dimensionless) on the thesis's 0.1 Hz grid, under `treatment`;
/// `None` where the window holds no local maximum. The values of the metrics
/// [`Metric::BouncePeak`], [`Metric::PitchPeak`] and [`Metric::BouncePeakHigh`].
pub fn transmissibility_peaks(model: &RideModel, treatment: PeakTreatment) -> crate::Result<[Option<f64>; 3]> {
    use crate::frequency::linearize::{LinearizationOptions, Linearizer};
    use crate::frequency::{self, InputPattern};
    use crate::model::OutputKind;
    let grid = frequency::thesis_grid();
    let responses: Vec<Vec<frequency::C64>> = match treatment {
        PeakTreatment::Linearized => Linearizer::new(model, LinearizationOptions::default())?
            .over(&grid, InputPattern::InPhase)?
            .into_iter()
            .map(|p| p.response)
            .collect(),
        PeakTreatment::Nominal => {
            let linear = model.linear(LinearDamping::Nominal);
            grid.iter().map(|&f| frequency::in_phase_response(&linear, f)).collect::<Result<_, _>>()?
        }
    };
    let curve = |kind: OutputKind| -> crate::Result<Vec<f64>> {
        let row = model.output_row(kind)?;
        Ok(responses.iter().map(|r| frequency::output(&row, r).norm()).collect())
    };
    let (bounce, pitch) = (curve(OutputKind::HullBounce)?, curve(OutputKind::PitchAtFirstStation)?);
    let (bl, bh) = frequency::low_high_peaks(&grid, &bounce);
    let (pl, _) = frequency::low_high_peaks(&grid, &pitch);
    let value = |p: Option<frequency::Peak>| p.map(|p| p.value);
    Ok([value(bl), value(pl), value(bh)])
}

/// Serializes a case's outcome: its values, or its error's message.
fn error_message<S: serde::Serializer>(
    outcome: &Result<Vec<Option<f64>>, crate::Error>,
    serializer: S,
) -> Result<S::Ok, S::Error> {
    match outcome {
        Ok(values) => serializer.serialize_newtype_variant("outcome", 0, "Ok", values),
        Err(e) => serializer.serialize_newtype_variant("outcome", 1, "Err", &e.to_string()),
    }
}

/// One of `count` shards of a sweep's cases: those whose case number modulo `count` is `index`
/// (a cluster job array runs one shard per task). Parsed from `i/N` with `i` from 1.
///
/// ```
/// use trackride::study::sweep::Shard;
/// let shard: Shard = "2/8".parse().unwrap();
/// assert_eq!((shard.index, shard.count), (1, 8));
/// assert!("0/8".parse::<Shard>().is_err());
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    /// The shard's index, from 0.
    pub index: usize,
    /// Number of shards, at least 1.
    pub count: usize,
}

impl Shard {
    /// The whole sweep as one shard.
    pub const WHOLE: Shard = Shard { index: 0, count: 1 };
}

impl FromStr for Shard {
    type Err = ParseError;

    fn from_str(s: &str) -> Result<Self, ParseError> {
        let parsed = s
            .split_once('/')
            .and_then(|(i, n)| Some((i.trim().parse::<usize>().ok()?, n.trim().parse::<usize>().ok()?)));
        match parsed {
            Some((i, n)) if n >= 1 && (1..=n).contains(&i) => Ok(Shard { index: i - 1, count: n }),
            _ => Err(ParseError::new("shard", s, format!("`{s}`: expected i/N with 1 <= i <= N"))),
        }
    }
}
