//! The thesis's transient cases (§4.5.3–4.5.4, Figs 4.5–4.14): every preset and model over
//! the four obstacles at 15 and 25 km/h, all nonlinearities with the thesis's bilateral
//! contact; and its conclusions on them (§6.2.2 (a)–(f)), each checked on every pair of cases
//! it speaks of.

use super::error::Computing;
use super::{ThesisError, VEHICLES};
use crate::model::forces::ForceLaws;
use crate::model::{ModelKind, RideModel};
use crate::numeric::parallel::*;
use crate::ride::absorbed_power::Axis;
use crate::ride::iso2631::Weighting;
use crate::ride::iso2631_5::{ShockExposure, SpinalEvaluation, evaluate_spine};
use crate::ride::record::{AxisEvaluation, evaluate_axis};
use crate::speed::Speed;
use crate::terrain::Terrain;
use crate::terrain::contact::ContactModel;
use crate::transient::crossing::{ObstacleResponse, cross_obstacle, thesis_obstacles};
use crate::transient::{TransientOptions, TransientResult};
use crate::vehicle::Vehicle;
use serde::Serialize;

/// The speeds of the thesis's obstacle crossings, km/h.
pub const TRANSIENT_SPEEDS_KMH: [f64; 2] = [15.0, 25.0];

/// How close two peaks must be for the thesis's "respond almost identically" (§6.2.2 (f)):
/// relative difference below this fraction (10 %).
pub const SAME_RESPONSE_TOLERANCE: f64 = 0.10;

/// How far apart two peaks must be for one to be larger (or smaller) than the other, as a
/// fraction of the larger: a closer pair is a tie. The default integrator's peaks lie within
/// 0.021 % of a reference at rtol 1e-10 over the 96 crossings (docs/performance.md), so a
/// closer pair cannot be told apart; two of the pairs of §6.2.2 (a) are exact ties (over the
/// 12.7 cm block the peak is the step's own, the same at 15 and 25 km/h), which rounding
/// alone would otherwise decide.
pub const TIE_TOLERANCE: f64 = 2.5e-4;

/// Names one transient case.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TransientCaseKey<'a> {
    /// Preset name.
    pub vehicle: &'a str,
    /// Model.
    pub model: ModelKind,
    /// Obstacle name, as [`thesis_obstacles`] names it (e.g. `semicircle 0.2032 m`).
    pub obstacle: &'a str,
    /// Speed, km/h.
    pub speed_kmh: f64,
}

/// One obstacle crossing.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TransientCase {
    /// Preset name.
    pub vehicle: &'static str,
    /// Model.
    pub model: ModelKind,
    /// Obstacle name.
    pub obstacle: String,
    /// Speed, km/h.
    pub speed_kmh: f64,
    /// Peak and rms accelerations (from 1 m before the obstacle until 3 s after the last
    /// contact point has left it).
    pub response: ObstacleResponse,
    /// ISO 2631-1 evaluation of the driver's W_k-weighted vertical acceleration over the
    /// record.
    pub seat: AxisEvaluation,
    /// ISO 2631-5 rating of the driver's vertical acceleration over the record, for the
    /// default [`ShockExposure`] (one crossing a day).
    pub spine: SpinalEvaluation,
}

impl TransientCase {
    /// Whether this is the case `key` names.
    pub fn is(&self, key: &TransientCaseKey) -> bool {
        self.vehicle == key.vehicle
            && self.model == key.model
            && self.obstacle == key.obstacle
            && self.speed_kmh == key.speed_kmh
    }
}

/// The transient cases, with the record of the one asked for.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TransientCases {
    /// The simulation options (the thesis's force laws; the duration is each crossing's own).
    pub options: TransientOptions,
    /// Preset × model × obstacle × speed, in that order.
    pub cases: Vec<TransientCase>,
    /// The recorded channels of the case asked for, if it is one of them.
    pub history: Option<TransientResult>,
}

/// The jobs of [`transient_cases`]: (vehicle, model, obstacle name, obstacle, speed km/h).
fn jobs() -> Vec<(&'static str, ModelKind, String, Terrain, f64)> {
    let mut jobs = Vec::new();
    for vehicle in VEHICLES {
        for model in ModelKind::ALL {
            jobs.extend(crossings().map(|(name, terrain, speed_kmh)| (vehicle, model, name, terrain, speed_kmh)));
        }
    }
    jobs
}

/// The thesis's crossings: each obstacle (named as [`thesis_obstacles`] names it) at each of
/// [`TRANSIENT_SPEEDS_KMH`] (km/h).
fn crossings() -> impl Iterator<Item = (String, Terrain, f64)> {
    thesis_obstacles().into_iter().flat_map(|(name, terrain)| {
        TRANSIENT_SPEEDS_KMH.into_iter().map(move |speed_kmh| (name.clone(), terrain.clone(), speed_kmh))
    })
}

/// How many cases [`transient_cases`] runs (for a progress display).
pub fn transient_case_count() -> usize {
    jobs().len()
}

/// Every thesis transient case, run in parallel with all nonlinearities and bilateral contact
/// ([`ForceLaws::thesis`]); `done` is called after each case. The record of the case `history`
/// names is kept.
pub fn transient_cases(
    history: Option<&TransientCaseKey>,
    done: &(dyn Fn() + Sync),
) -> Result<TransientCases, ThesisError> {
    let options = TransientOptions { laws: ForceLaws::thesis(), ..TransientOptions::default() };
    let runs = jobs()
        .into_par_iter()
        .map(|(vehicle, model, obstacle, terrain, speed_kmh)| {
            let label = format!("{vehicle} Model {model} {obstacle}");
            let (case, result) = run_case((vehicle, model, obstacle, speed_kmh), &terrain, &options, &label)?;
            done();
            let keep = history.is_some_and(|k| case.is(k));
            Ok((case, keep.then_some(result)))
        })
        .collect::<Vec<_>>()
        .into_iter()
        .collect::<Result<Vec<_>, ThesisError>>()?;
    let mut kept = None;
    let mut cases = Vec::with_capacity(runs.len());
    for (case, record) in runs {
        kept = kept.or(record);
        cases.push(case);
    }
    Ok(TransientCases { options, cases, history: kept })
}

/// Runs one crossing of (vehicle, model, obstacle, speed km/h) over `terrain` with `options`:
/// the case with its response and the driver's seat evaluation, and the record; `label` names
/// it in errors.
fn run_case(
    (vehicle, model, obstacle, speed_kmh): (&'static str, ModelKind, String, f64),
    terrain: &Terrain,
    options: &TransientOptions,
    label: &str,
) -> Result<(TransientCase, TransientResult), ThesisError> {
    let m = RideModel::new(&Vehicle::load(vehicle).computing(label)?, model).computing(label)?;
    let (result, response) = cross_obstacle(&m, terrain, Speed::from_kmh(speed_kmh), options).computing(label)?;
    let driver = result
        .channel("driver_vertical_acc_m_s2")
        .ok_or_else(|| ThesisError::Missing { case: label.to_string(), what: "no driver channel" })?;
    let fs = 1.0 / options.output_interval_s;
    let seat = evaluate_axis(Weighting::Wk, Axis::Vertical, &driver.values, fs).computing(label)?;
    let spine = evaluate_spine(&driver.values, fs, &ShockExposure::default()).computing(label)?;
    Ok((TransientCase { vehicle, model, obstacle, speed_kmh, response, seat, spine }, result))
}

/// One of the thesis's transient cases under a contact model other than point contact.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ContactCase {
    /// How the running gear read the terrain.
    pub contact_model: ContactModel,
    /// The case and its response.
    pub case: TransientCase,
}

/// The M113 A1's transient cases rerun with the rolling contact models (issue 13): the
/// envelope with every model, the track with the tracked ones (II, IV); the thesis's force
/// laws and bilateral contact as [`transient_cases`]. The A1 alone: the other presets differ
/// from it in the suspension only.
fn contact_jobs() -> Vec<(ContactModel, ModelKind, String, Terrain, f64)> {
    let mut jobs = Vec::new();
    for contact in [ContactModel::Envelope, ContactModel::Track] {
        for model in ModelKind::ALL.into_iter().filter(|m| contact != ContactModel::Track || m.tracked()) {
            jobs.extend(crossings().map(|(name, terrain, speed_kmh)| (contact, model, name, terrain, speed_kmh)));
        }
    }
    jobs
}

/// How many cases [`contact_model_cases`] runs (for a progress display).
pub fn contact_model_case_count() -> usize {
    contact_jobs().len()
}

/// The M113 A1's transient cases under the envelope (every model) and track (Models II, IV)
/// contact models, in parallel; `done` is called after each case.
pub fn contact_model_cases(done: &(dyn Fn() + Sync)) -> Result<Vec<ContactCase>, ThesisError> {
    let vehicle = "m113a1";
    contact_jobs()
        .into_par_iter()
        .map(|(contact_model, model, obstacle, terrain, speed_kmh)| {
            let label = format!("{vehicle} Model {model} {obstacle}, {contact_model} contact");
            let options = TransientOptions { laws: ForceLaws::thesis(), contact_model, ..TransientOptions::default() };
            let (case, _) = run_case((vehicle, model, obstacle, speed_kmh), &terrain, &options, &label)?;
            done();
            Ok(ContactCase { contact_model, case })
        })
        .collect::<Vec<_>>()
        .into_iter()
        .collect()
}

/// What a claim expects of each pair (first, second).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub enum Expectation {
    /// The first is larger (by more than [`TIE_TOLERANCE`]).
    FirstLarger,
    /// The first is smaller (by more than [`TIE_TOLERANCE`]).
    FirstSmaller,
    /// The two differ by less than this fraction of the second.
    WithinRelative(f64),
}

impl Expectation {
    /// Whether the pair (a, b) meets the expectation.
    pub fn holds(self, a: f64, b: f64) -> bool {
        match self {
            Expectation::FirstLarger => a - b > TIE_TOLERANCE * a.abs().max(b.abs()),
            Expectation::FirstSmaller => b - a > TIE_TOLERANCE * a.abs().max(b.abs()),
            Expectation::WithinRelative(tolerance) => ((a - b) / b).abs() < tolerance,
        }
    }
}

/// One pair of cases a claim speaks of, with the two values compared.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FindingPair {
    /// The pair, e.g. `m113a1 II vs I semicircle 0.2032 m 25`.
    pub label: String,
    /// The first case's value (its unit: m/s² or rad/s²).
    pub first: f64,
    /// The second case's value.
    pub second: f64,
}

/// How far a claim holds over its pairs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum FindingVerdict {
    /// In every pair.
    Holds,
    /// In more than half of them.
    MostlyHolds,
    /// In half or fewer.
    DoesNotHold,
}

impl FindingVerdict {
    /// `holds`, `mostly holds` or `does not hold`.
    pub fn as_str(self) -> &'static str {
        match self {
            FindingVerdict::Holds => "holds",
            FindingVerdict::MostlyHolds => "mostly holds",
            FindingVerdict::DoesNotHold => "does not hold",
        }
    }
}

/// One of the thesis's conclusions checked on the cases.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Finding {
    /// The conclusion's letter in §6.2.2, e.g. `(d) pitch`.
    pub id: String,
    /// The claim, in words.
    pub claim: String,
    /// What it expects of each pair.
    pub expectation: Expectation,
    /// Every pair of cases it speaks of.
    pub pairs: Vec<FindingPair>,
    /// The pairs in which it holds.
    pub holds_in: usize,
    /// The verdict over the pairs.
    pub verdict: FindingVerdict,
}

impl Finding {
    fn new(id: &str, claim: &str, expectation: Expectation, pairs: Vec<FindingPair>) -> Finding {
        let holds_in = pairs.iter().filter(|p| expectation.holds(p.first, p.second)).count();
        let verdict = if holds_in == pairs.len() {
            FindingVerdict::Holds
        } else if 2 * holds_in > pairs.len() {
            FindingVerdict::MostlyHolds
        } else {
            FindingVerdict::DoesNotHold
        };
        Finding { id: id.into(), claim: claim.into(), expectation, pairs, holds_in, verdict }
    }

    /// The first pair in which the claim does not hold.
    pub fn first_counter_example(&self) -> Option<&FindingPair> {
        self.pairs.iter().find(|p| !self.expectation.holds(p.first, p.second))
    }
}

/// A case as (vehicle, model, obstacle, speed km/h), for pairing.
type Key<'a> = (&'a str, ModelKind, &'a str, f64);

/// The cases by key, for pairing.
struct Lookup<'a>(&'a [TransientCase]);

impl Lookup<'_> {
    fn get(&self, (vehicle, model, obstacle, speed_kmh): Key) -> Option<ObstacleResponse> {
        let key = TransientCaseKey { vehicle, model, obstacle, speed_kmh };
        self.0.iter().find(|c| c.is(&key)).map(|c| c.response)
    }

    /// The pair (first, second) of `value` for two cases, if both exist.
    fn pair(&self, label: String, first: Key, second: Key, value: fn(&ObstacleResponse) -> f64) -> Option<FindingPair> {
        let (a, b) = (self.get(first)?, self.get(second)?);
        Some(FindingPair { label, first: value(&a), second: value(&b) })
    }
}

fn driver_vertical(r: &ObstacleResponse) -> f64 {
    r.driver_vertical.peak
}

fn hull_bounce(r: &ObstacleResponse) -> f64 {
    r.hull_bounce.peak
}

fn hull_pitch(r: &ObstacleResponse) -> f64 {
    r.hull_pitch.peak
}

/// The thesis's conclusions on transients (§6.2.2 (a)–(f)) checked against `cases`, each on
/// every pair of cases it speaks of (the obstacles in [`thesis_obstacles`] order: the two
/// semicircles, then the two blocks, smaller first).
pub fn transient_findings(cases: &[TransientCase]) -> Vec<Finding> {
    let look = Lookup(cases);
    let names: Vec<String> = thesis_obstacles().into_iter().map(|(n, _)| n).collect();
    let obstacles: Vec<&str> = names.iter().map(String::as_str).collect();
    let mut findings = speed_findings(&look, &obstacles);
    findings.push(size_finding(&look, &obstacles));
    findings.push(track_finding(&look, &obstacles));
    findings.extend(linkage_findings(&look, &obstacles));
    findings.extend(vehicle_findings(&look, &obstacles));
    findings.push(same_response_finding(&look, &obstacles));
    findings
}

/// (a): a higher speed gives a larger peak driver vertical acceleration, over the
/// semicircles and over the blocks.
fn speed_findings(look: &Lookup, obstacles: &[&str]) -> Vec<Finding> {
    [("semicircles", "semicircle"), ("blocks", "block")]
        .iter()
        .map(|(label, kind)| {
            let mut pairs = Vec::new();
            for v in VEHICLES {
                for m in ModelKind::ALL {
                    for &o in obstacles.iter().filter(|o| o.starts_with(kind)) {
                        pairs.extend(look.pair(
                            format!("{v} {m} {o}"),
                            (v, m, o, 25.0),
                            (v, m, o, 15.0),
                            driver_vertical,
                        ));
                    }
                }
            }
            Finding::new(
                &format!("(a) {label}"),
                &format!(
                    "higher speed (25 vs 15 km/h) gives a larger peak driver vertical acceleration over the {label}"
                ),
                Expectation::FirstLarger,
                pairs,
            )
        })
        .collect()
}

/// (b): larger obstacles give a larger peak driver vertical acceleration.
fn size_finding(look: &Lookup, obstacles: &[&str]) -> Finding {
    let mut pairs = Vec::new();
    for v in VEHICLES {
        for m in ModelKind::ALL {
            for s in TRANSIENT_SPEEDS_KMH {
                for (big, small) in [(obstacles[1], obstacles[0]), (obstacles[3], obstacles[2])] {
                    let label = format!("{v} {m} {big} vs {small} at {s}");
                    pairs.extend(look.pair(label, (v, m, big, s), (v, m, small, s), driver_vertical));
                }
            }
        }
    }
    Finding::new(
        "(b)",
        "larger obstacles give a larger peak driver vertical acceleration",
        Expectation::FirstLarger,
        pairs,
    )
}

/// (c): the track lowers the peak hull bounce acceleration.
fn track_finding(look: &Lookup, obstacles: &[&str]) -> Finding {
    let mut pairs = Vec::new();
    for v in VEHICLES {
        for (tracked, wheeled) in [(ModelKind::II, ModelKind::I), (ModelKind::IV, ModelKind::III)] {
            for &o in obstacles {
                for s in TRANSIENT_SPEEDS_KMH {
                    let label = format!("{v} {tracked} vs {wheeled} {o} {s}");
                    pairs.extend(look.pair(label, (v, tracked, o, s), (v, wheeled, o, s), hull_bounce));
                }
            }
        }
    }
    Finding::new(
        "(c)",
        "the track lowers the peak hull bounce acceleration (II vs I, IV vs III)",
        Expectation::FirstSmaller,
        pairs,
    )
}

/// (d): the linkage suspension lowers the peak hull bounce over the larger semicircle; the
/// tracked linkage model pitches more than the idealized one.
fn linkage_findings(look: &Lookup, obstacles: &[&str]) -> [Finding; 2] {
    let (mut bounce, mut pitch) = (Vec::new(), Vec::new());
    for v in VEHICLES {
        for s in TRANSIENT_SPEEDS_KMH {
            let o = obstacles[1];
            let label = format!("{v} III vs I {o} {s}");
            bounce.extend(look.pair(label, (v, ModelKind::III, o, s), (v, ModelKind::I, o, s), hull_bounce));
            for &o in obstacles {
                let label = format!("{v} IV vs II {o} {s}");
                pitch.extend(look.pair(label, (v, ModelKind::IV, o, s), (v, ModelKind::II, o, s), hull_pitch));
            }
        }
    }
    [
        Finding::new(
            "(d) bounce",
            "linkage suspension lowers the peak hull bounce over the larger semicircle (III vs I)",
            Expectation::FirstSmaller,
            bounce,
        ),
        Finding::new(
            "(d) pitch",
            "the tracked linkage model has larger peak pitch than the idealized one (IV vs II)",
            Expectation::FirstLarger,
            pitch,
        ),
    ]
}

/// (e): the wheeled A2 and A1 1/2 bounce less and the wheeled A1 pitches less than the
/// others (Model I); the tracked idealized A1 bounces and pitches less (Model II).
fn vehicle_findings(look: &Lookup, obstacles: &[&str]) -> [Finding; 3] {
    let (mut bounce, mut pitch, mut tracked) = (Vec::new(), Vec::new(), Vec::new());
    let (i, ii) = (ModelKind::I, ModelKind::II);
    for &o in obstacles {
        for s in TRANSIENT_SPEEDS_KMH {
            for other in ["m113a2", "m113a1half"] {
                let (a1, x) = (("m113a1", i, o, s), (other, i, o, s));
                bounce.extend(look.pair(format!("{other} vs m113a1, I, {o} {s}"), x, a1, hull_bounce));
                pitch.extend(look.pair(format!("m113a1 vs {other}, I, {o} {s}"), a1, x, hull_pitch));
                let (a1, x) = (("m113a1", ii, o, s), (other, ii, o, s));
                tracked.extend(look.pair(format!("m113a1 vs {other}, II bounce, {o} {s}"), a1, x, hull_bounce));
                tracked.extend(look.pair(format!("m113a1 vs {other}, II pitch, {o} {s}"), a1, x, hull_pitch));
            }
        }
    }
    [
        Finding::new(
            "(e) bounce",
            "wheeled A2 and A1 1/2 have lower peak hull bounce than the A1 (Model I)",
            Expectation::FirstSmaller,
            bounce,
        ),
        Finding::new(
            "(e) pitch",
            "the wheeled A1 has lower peak pitch than the A2 and A1 1/2 (Model I)",
            Expectation::FirstSmaller,
            pitch,
        ),
        Finding::new(
            "(e) tracked",
            "the tracked idealized A1 has lower peak bounce and pitch than the A2 and A1 1/2 (Model II)",
            Expectation::FirstSmaller,
            tracked,
        ),
    ]
}

/// (f): the A1 1/2 and the A2 respond almost identically.
fn same_response_finding(look: &Lookup, obstacles: &[&str]) -> Finding {
    let mut pairs = Vec::new();
    for m in ModelKind::ALL {
        for &o in obstacles {
            for s in TRANSIENT_SPEEDS_KMH {
                let label = format!("A1 1/2 vs A2, {m} {o} {s}");
                pairs.extend(look.pair(label, ("m113a1half", m, o, s), ("m113a2", m, o, s), driver_vertical));
            }
        }
    }
    Finding::new(
        "(f)",
        &format!(
            "the A1 1/2 and A2 respond almost identically (peak driver vertical within {:.0} %)",
            100.0 * SAME_RESPONSE_TOLERANCE
        ),
        Expectation::WithinRelative(SAME_RESPONSE_TOLERANCE),
        pairs,
    )
}
