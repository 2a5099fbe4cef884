//! Studies: sweeps over parameters and speeds, and design-study files.

pub mod definition;
pub mod sweep;

use crate::numbers::compact;
use thiserror::Error;

/// Why a sweep or study is impossible, or why one of its cases failed for a reason of the
/// study's own (the analyses' errors are reported as theirs, in [`crate::Error`]).
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum StudyError {
    /// A study file is not valid TOML or does not fit the study schema.
    #[error("{file}: {message}")]
    File {
        /// The file.
        file: String,
        /// The parser's message.
        message: String,
    },
    /// An unknown linearization reading of a study file.
    #[error("linearization `{name}`: use statistical, harmonic, thesis or linear")]
    Linearization {
        /// The name given.
        name: String,
    },
    /// The highest frequency of a study file is outside 1..1000 Hz.
    #[error("max_hz must lie in 1..1000 Hz, got {}", compact(*.max_hz))]
    MaxFrequency {
        /// The value given, Hz.
        max_hz: f64,
    },
    /// A variation of a grid design without a count.
    #[error("--vary {field}={from}:{to}: a grid needs FROM:TO:COUNT (or give --lhs N)")]
    GridNeedsCount {
        /// The override path.
        field: String,
        /// First value.
        from: f64,
        /// Last value.
        to: f64,
    },
    /// A variation of a Latin hypercube with a count (which the design would ignore).
    #[error(
        "--vary {field}={from}:{to}:{count}: with a Latin hypercube ({samples} samples) give the range only, FROM:TO; a count would be ignored"
    )]
    HypercubeTakesRange {
        /// The override path.
        field: String,
        /// First value.
        from: f64,
        /// Last value.
        to: f64,
        /// The count given.
        count: usize,
        /// The design's sample count.
        samples: usize,
    },
    /// A case's speed is impossible.
    #[error("speed: {reason}")]
    Speed {
        /// Why.
        reason: String,
    },
    /// A ride metric's band lies outside the response's frequency bins.
    #[error("metric {metric} needs the band {low_hz}..{high_hz} Hz within the bins {step_hz}..{max_hz} Hz")]
    MetricBand {
        /// The metric's name.
        metric: String,
        /// The band's lower edge, Hz.
        low_hz: f64,
        /// The band's upper edge, Hz.
        high_hz: f64,
        /// The bins' step (and first bin), Hz.
        step_hz: f64,
        /// The highest bin, Hz.
        max_hz: f64,
    },
    /// A metric came out non-finite: a failed computation, never a result.
    #[error("metric {metric} is not finite ({value})")]
    NotFinite {
        /// The metric's name.
        metric: String,
        /// The value.
        value: f64,
    },
    /// A record the metric needs was not produced by the run.
    #[error("no {channel} recorded")]
    MissingRecord {
        /// What is missing.
        channel: &'static str,
    },
}
