//! One module per command.

pub mod frf;
pub mod harmonic;
pub mod laws;
pub mod modes;
pub mod reproduce;
pub mod ride;
pub mod study;
pub mod transient;
pub mod vehicle;

use crate::fail::CliError;
use trackride::model::{LinearDamping, ModelKind};

/// Parses `--model`.
pub fn parse_model(s: &str) -> Result<ModelKind, String> {
    s.parse().map_err(|e: trackride::model::ModelError| e.to_string())
}

/// Parses `--damping`: `nominal` (C̄1 of each shock absorber, eq 4.37), `none`, or a constant
/// coefficient in N·s/m at every damped station.
pub fn parse_damping(s: &str) -> Result<LinearDamping, String> {
    match s {
        "nominal" => Ok(LinearDamping::Nominal),
        "none" | "0" => Ok(LinearDamping::Undamped),
        _ => match s.parse::<f64>() {
            Ok(c) if c.is_finite() && c >= 0.0 => Ok(LinearDamping::Constant(c)),
            _ => Err(format!("`{s}` is not `nominal`, `none` or a non-negative damping coefficient in N·s/m")),
        },
    }
}

/// Describes the damping choice for output.
pub fn damping_label(d: LinearDamping) -> String {
    match d {
        LinearDamping::Nominal => "nominal (C1bar = (C1+C3)/2 of each shock absorber)".into(),
        LinearDamping::Constant(c) => format!("constant {c} N s/m at the damped stations"),
        LinearDamping::Undamped => "none".into(),
    }
}

/// Turns a serialization failure into a CLI failure.
pub fn json<T: serde::Serialize>(value: &T) -> Result<String, CliError> {
    serde_json::to_string_pretty(value)
        .map(|s| s + "\n")
        .map_err(|e| CliError::Failure(format!("cannot encode JSON: {e}")))
}

/// A list of values from `start:stop:step` or `a,b,c`.
#[derive(Debug, Clone, PartialEq)]
pub struct Grid(pub Vec<f64>);

/// Parses a grid `start:stop:step` (inclusive of `stop` within round-off) or a comma list.
pub fn parse_grid(s: &str) -> Result<Grid, String> {
    parse_values(s).map(Grid)
}

fn parse_values(s: &str) -> Result<Vec<f64>, String> {
    let bad = || format!("`{s}` is not a grid start:stop:step or a list a,b,c of numbers");
    let parts: Vec<&str> = s.split(':').collect();
    if parts.len() == 3 {
        let v: Vec<f64> = parts.iter().map(|p| p.trim().parse::<f64>()).collect::<Result<_, _>>().map_err(|_| bad())?;
        let (start, stop, step) = (v[0], v[1], v[2]);
        if !(start.is_finite() && stop.is_finite() && step.is_finite() && step > 0.0 && stop >= start) {
            return Err(format!("grid `{s}`: need finite start <= stop and step > 0"));
        }
        let count = ((stop - start) / step + 1e-9).floor() as usize + 1;
        if count > 1_000_000 {
            return Err(format!("grid `{s}` has more than a million points"));
        }
        return Ok((0..count).map(|k| start + k as f64 * step).collect());
    }
    s.split(',').map(|p| p.trim().parse::<f64>().map_err(|_| bad())).collect()
}

/// A progress bar on stderr (drawn only when stderr is a terminal).
pub fn progress(len: u64, what: &str) -> indicatif::ProgressBar {
    let bar = indicatif::ProgressBar::new(len);
    if let Ok(style) = indicatif::ProgressStyle::with_template("{msg} [{bar:30}] {pos}/{len} eta {eta}") {
        bar.set_style(style);
    }
    bar.set_message(what.to_string());
    bar
}

/// Parses `--set FIELD=VALUE`.
pub fn parse_override(s: &str) -> Result<trackride::study::Override, String> {
    s.parse().map_err(|e: trackride::study::OverrideError| e.to_string())
}

/// Loads a vehicle (preset or file) and applies the `--set` overrides.
pub fn load_vehicle(name: &str, sets: &[trackride::study::Override]) -> Result<trackride::vehicle::Vehicle, CliError> {
    let vehicle = trackride::vehicle::Vehicle::load(name)?;
    let vehicle = if sets.is_empty() {
        vehicle
    } else {
        vehicle.with_overrides(sets).map_err(|e| CliError::BadInput(e.to_string()))?
    };
    crate::warn::vehicle(&vehicle);
    Ok(vehicle)
}

/// The vehicle, model and `--set` overrides every analysis command takes.
#[derive(Debug, Clone, clap::Args)]
pub struct ModelArgs {
    /// Preset name or path of a vehicle TOML file.
    #[arg(long)]
    pub vehicle: String,
    /// Model: I, II, III or IV (or 1..4).
    #[arg(long, value_parser = parse_model)]
    pub model: ModelKind,
    /// Override a field of the vehicle description (repeatable), e.g.
    /// `stations[*].trailing_arm.k_theta_nm_per_rad=9000` or `shock_absorbers[1].stations=[1,2,4,5]`.
    #[arg(long = "set", value_parser = parse_override)]
    pub sets: Vec<trackride::study::Override>,
}
