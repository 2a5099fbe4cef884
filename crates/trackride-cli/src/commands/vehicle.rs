//! `trackride vehicle list|show|check`.

use crate::commands::json;
use crate::fail::{CliError, CliResult};
use crate::output::{TextTable, print, sig};
use trackride::model::{ModelError, ModelKind, RideModel};
use trackride::vehicle::{PRESETS, Vehicle, preset};

/// What to do with vehicle descriptions.
#[derive(clap::Subcommand)]
pub enum Action {
    /// List the built-in vehicles.
    List,
    /// Print a complete vehicle description (presets with their table citations).
    Show {
        /// Preset name or path of a vehicle TOML file.
        vehicle: String,
        /// Output format.
        #[arg(long, value_enum, default_value = "toml")]
        format: ShowFormat,
    },
    /// Validate a vehicle file and summarize what it supports.
    Check {
        /// Path of a vehicle TOML file (or a preset name).
        vehicle: String,
    },
}

/// `vehicle show --format`.
#[derive(Debug, Clone, Copy, clap::ValueEnum)]
pub enum ShowFormat {
    /// TOML (a preset prints its annotated file).
    Toml,
    /// JSON.
    Json,
}

/// Runs a `vehicle` action.
pub fn run(action: Action) -> CliResult {
    match action {
        Action::List => list(),
        Action::Show { vehicle, format } => show(&vehicle, format),
        Action::Check { vehicle } => check(&vehicle),
    }
}

fn list() -> CliResult {
    let mut t = TextTable::new(&["name", "stations", "description"]);
    for p in PRESETS {
        let v = Vehicle::from_toml_str(p.toml, p.file)?;
        t.push(vec![p.name.into(), v.station_count().to_string(), v.description.clone()]);
    }
    print(&t.to_text())
}

fn show(name: &str, format: ShowFormat) -> CliResult {
    let vehicle = Vehicle::load(name)?;
    match format {
        ShowFormat::Toml => match preset(name).filter(|_| !std::path::Path::new(name).is_file()) {
            Some(p) => print(p.toml),
            None => {
                let text = toml::to_string_pretty(&vehicle)
                    .map_err(|e| CliError::Failure(format!("cannot encode TOML: {e}")))?;
                print(&text)
            }
        },
        ShowFormat::Json => print(&json(&vehicle)?),
    }
}

fn check(name: &str) -> CliResult {
    let vehicle = Vehicle::load(name)?;
    crate::warn::vehicle(&vehicle);
    let mut t = TextTable::new(&[
        "model",
        "status",
        "weight_n",
        "hull_sink_m",
        "hull_pitch_rad",
        "suspension_deflection_m",
        "arm_deflection_rad",
        "wheel_load_n",
    ]);
    // Every model's failure, and those that make the description unphysical (no static equilibrium).
    let (mut failures, mut unphysical, mut built) = (Vec::new(), Vec::new(), 0);
    for kind in ModelKind::ALL {
        match RideModel::new(&vehicle, kind) {
            Ok(m) => {
                built += 1;
                crate::warn::model(&m);
                let u = &m.statics().displacement;
                let list = |v: &[f64]| v.iter().map(|d| sig(*d, 4)).collect::<Vec<_>>().join(" ");
                let arms: Vec<String> =
                    m.statics().arm_deflection_rad.iter().map(|a| a.map_or("-".into(), |a| sig(a, 4))).collect();
                t.push(vec![
                    kind.to_string(),
                    "ok".into(),
                    sig(m.weight(), 6),
                    sig(u[0], 4),
                    sig(u[1], 4),
                    list(&m.statics().suspension_deflection_m),
                    arms.join(" "),
                    list(&m.statics().wheel_load_n),
                ]);
            }
            Err(e) => {
                t.push(vec![
                    kind.to_string(),
                    format!("unavailable: {e}"),
                    "-".into(),
                    "-".into(),
                    "-".into(),
                    "-".into(),
                    "-".into(),
                    "-".into(),
                ]);
                if matches!(e, ModelError::Statics { .. }) {
                    unphysical.push(kind.to_string());
                }
                failures.push(format!("Model {kind}: {e}"));
            }
        }
    }
    let verdict = if built == 0 {
        "the description parses, but no model can be built".to_string()
    } else if !unphysical.is_empty() {
        let (models, have) = if unphysical.len() == 1 { ("Model", "has") } else { ("Models", "have") };
        format!("the description parses, but {models} {} {have} no physical static equilibrium", unphysical.join(", "))
    } else {
        "valid".to_string()
    };
    let mut out = format!(
        "{}: {verdict}. {} stations, {} shock absorber position(s), {}.\n",
        vehicle.name,
        vehicle.station_count(),
        vehicle.shock_absorbers.iter().map(|s| s.stations.len()).sum::<usize>(),
        if vehicle.track.is_some() { "tracked" } else { "no track" }
    );
    out.push_str("Static equilibrium on flat ground (y and deflections positive downward/compression):\n");
    out.push_str(&t.to_text());
    print(&out)?;
    if built == 0 || !unphysical.is_empty() {
        return Err(CliError::BadInput(format!("`{name}`: {verdict}:\n  {}", failures.join("\n  "))));
    }
    Ok(())
}
