//! What a run was, written into every output: the table header line, a `#` comment line at the
//! top of CSV, a `run` object in JSON, a footer under plots, and the sweep files' identity.
//! It names the trackride version, the command, the vehicle (preset or file), the model and
//! linkage reading, every `--set` override, and the analysis's own settings (excitation, speed,
//! treatment of the nonlinearities, ...).

use crate::commands::ModelArgs;
use serde::Serialize;

/// The trackride version of this executable.
pub const VERSION: &str = env!("CARGO_PKG_VERSION");

/// What was run.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RunInfo {
    /// trackride version.
    pub trackride: &'static str,
    /// The subcommand, e.g. `modes`.
    pub command: String,
    /// The vehicle's name.
    pub vehicle: String,
    /// `preset` or the path of the vehicle file.
    pub vehicle_source: String,
    /// `I` … `IV`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub model: Option<String>,
    /// The linkage reading (Models III/IV).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub linkage_reading: Option<String>,
    /// Every `--set` override, `FIELD=VALUE`.
    pub overrides: Vec<String>,
    /// The analysis's settings, (name, value) in order.
    pub settings: Vec<(String, String)>,
}

/// `preset` for a built-in vehicle name, else the argument (a path).
pub fn vehicle_source(argument: &str) -> String {
    let looks_like_path = argument.contains(['/', '\\']) || argument.ends_with(".toml");
    if !looks_like_path && !std::path::Path::new(argument).is_file() && trackride::vehicle::preset(argument).is_some() {
        "preset".into()
    } else {
        argument.into()
    }
}

impl RunInfo {
    /// A run of `command` on the vehicle, model, linkage reading and overrides of `target`;
    /// `vehicle` is the loaded vehicle's name.
    pub fn for_model(command: &str, target: &ModelArgs, vehicle: &str) -> Self {
        RunInfo {
            trackride: VERSION,
            command: command.into(),
            vehicle: vehicle.into(),
            vehicle_source: vehicle_source(&target.vehicle),
            model: Some(target.model.to_string()),
            linkage_reading: target.model.linkage().then(|| target.linkage_reading.to_string()),
            overrides: target.sets.iter().map(|o| o.to_string()).collect(),
            settings: Vec::new(),
        }
    }

    /// The run with one more setting.
    pub fn with(mut self, name: &str, value: impl std::fmt::Display) -> Self {
        self.settings.push((name.into(), value.to_string()));
        self
    }

    /// One line: `trackride 0.1.0 modes | vehicle m113a1 (preset) | Model IV, physical linkage |
    /// damping: nominal | overrides: none`.
    pub fn line(&self) -> String {
        let mut parts = vec![format!("trackride {} {}", self.trackride, self.command)];
        let source = if self.vehicle_source == "preset" {
            "preset".to_string()
        } else {
            format!("file {}", self.vehicle_source)
        };
        parts.push(format!("vehicle {} ({source})", self.vehicle));
        if let Some(m) = &self.model {
            parts.push(match &self.linkage_reading {
                Some(r) => format!("Model {m}, {r} linkage"),
                None => format!("Model {m}"),
            });
        }
        parts.extend(self.settings.iter().map(|(k, v)| format!("{k}: {v}")));
        parts.push(if self.overrides.is_empty() {
            "overrides: none".into()
        } else {
            format!("overrides: {}", self.overrides.join(", "))
        });
        parts.join(" | ")
    }

    /// The `#` comment line that heads CSV output (read with `comment='#'` by pandas, `-C '#'`
    /// elsewhere).
    pub fn csv_comment(&self) -> String {
        format!("# {}\n", self.line().replace('\n', " "))
    }

    /// The `run` object of JSON output.
    pub fn json(&self) -> serde_json::Value {
        let settings: serde_json::Map<String, serde_json::Value> =
            self.settings.iter().map(|(k, v)| (k.clone(), serde_json::Value::String(v.clone()))).collect();
        let mut doc = serde_json::to_value(self).unwrap_or_default();
        if let Some(o) = doc.as_object_mut() {
            o.insert("settings".into(), serde_json::Value::Object(settings));
        }
        doc
    }
}
