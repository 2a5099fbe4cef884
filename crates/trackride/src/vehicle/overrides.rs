//! `FIELD=VALUE` overrides of a vehicle description, for sensitivity studies and sweeps.
//!
//! FIELD is a path into the description as written in its TOML file: keys separated by dots,
//! array elements selected by a 1-based `[k]` (stations and shock absorbers are numbered from
//! 1, as in the thesis) or by `[*]` (every element). VALUE is a TOML value: a number, a
//! boolean, a quoted string or an array. Examples:
//!
//! - `stations[*].trailing_arm.k_theta_nm_per_rad=9884` — every torsion bar;
//! - `stations[2].trailing_arm.damper_mount.beta0_rad=0.8` — one shock-absorber inclination;
//! - `shock_absorbers[1].c1_ns_per_m=30000`;
//! - `shock_absorbers[1].stations=[1,2,4,5]` — add a shock absorber at station 4 (the thesis's
//!   shock-absorber configurations, §4.6.3), `[1,5]` removes it again;
//! - `track.inter_wheel_stiffness_n_per_m=80000` — track tension (§4.6.3, §5.5.3).
//!
//! The changed description is validated as a whole, so an override can never produce an
//! impossible vehicle.

use super::{Vehicle, VehicleError};
use std::str::FromStr;
use thiserror::Error;

/// Why an override could not be applied.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum OverrideError {
    /// Not of the form FIELD=VALUE, or an unreadable path or value.
    #[error("override `{text}`: {reason}")]
    Syntax {
        /// The override as given.
        text: String,
        /// What is wrong.
        reason: String,
    },
    /// The path names a field that does not exist.
    #[error("override `{path}`: unknown field `{field}`{}", known_list(known))]
    UnknownField {
        /// The path.
        path: String,
        /// The first segment that does not exist.
        field: String,
        /// The fields that exist at that level.
        known: Vec<String>,
    },
    /// An index beyond the array.
    #[error("override `{path}`: `{field}` has {len} elements, numbered 1 to {len}; got [{index}]")]
    IndexOutOfRange {
        /// The path.
        path: String,
        /// The array.
        field: String,
        /// Its length.
        len: usize,
        /// The index given (1-based).
        index: usize,
    },
    /// The changed description is invalid.
    #[error("after override `{path}`: {source}")]
    Invalid {
        /// The path.
        path: String,
        /// The validation error.
        source: VehicleError,
    },
    /// The field is never read by the selected model: changing it would change nothing.
    #[error("override `{path}`: Model {model} does not read this field: {reason}")]
    NotRead {
        /// The path.
        path: String,
        /// The model (`I` … `IV`).
        model: String,
        /// Why, and which field the model reads instead.
        reason: String,
    },
}

fn known_list(known: &[String]) -> String {
    if known.is_empty() { String::new() } else { format!(" (fields here: {})", known.join(", ")) }
}

/// One step of a path.
#[derive(Debug, Clone, PartialEq)]
enum Step {
    Key(String),
    Index(usize),
    Every,
}

/// A parsed `FIELD=VALUE`.
#[derive(Debug, Clone, PartialEq)]
pub struct Override {
    /// The path as written.
    pub path: String,
    steps: Vec<Step>,
    value: toml::Value,
}

impl FromStr for Override {
    type Err = OverrideError;
    fn from_str(text: &str) -> Result<Self, Self::Err> {
        let syntax = |reason: &str| OverrideError::Syntax { text: text.to_string(), reason: reason.to_string() };
        let (path, value) = text.split_once('=').ok_or_else(|| syntax("expected FIELD=VALUE"))?;
        let (path, value) = (path.trim(), value.trim());
        let steps = parse_path(path).map_err(|r| syntax(&r))?;
        let value = parse_value(value).map_err(|r| syntax(&r))?;
        Ok(Override { path: path.to_string(), steps, value })
    }
}

impl Override {
    /// An override setting `path` to a number.
    pub fn number(path: &str, value: f64) -> Result<Self, OverrideError> {
        let steps = parse_path(path).map_err(|reason| OverrideError::Syntax { text: path.to_string(), reason })?;
        Ok(Override { path: path.to_string(), steps, value: toml::Value::Float(value) })
    }
}

fn parse_path(path: &str) -> Result<Vec<Step>, String> {
    let mut steps = Vec::new();
    for part in path.split('.') {
        let (name, rest) = match part.find('[') {
            Some(k) => (&part[..k], &part[k..]),
            None => (part, ""),
        };
        if name.is_empty() || !name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_') {
            return Err(format!("`{part}` is not a field name"));
        }
        steps.push(Step::Key(name.to_string()));
        let mut rest = rest;
        while let Some(inner) = rest.strip_prefix('[') {
            let close = inner.find(']').ok_or_else(|| format!("unclosed `[` in `{part}`"))?;
            let index = &inner[..close];
            steps.push(match index {
                "*" => Step::Every,
                n => match n.parse::<usize>() {
                    Ok(k) if k >= 1 => Step::Index(k),
                    _ => return Err(format!("`[{n}]` is not an index (1, 2, ... or *)")),
                },
            });
            rest = &inner[close + 1..];
        }
        if !rest.is_empty() {
            return Err(format!("unexpected `{rest}` in `{part}`"));
        }
    }
    Ok(steps)
}

fn parse_value(text: &str) -> Result<toml::Value, String> {
    if text.is_empty() {
        return Err("the value is empty".into());
    }
    let doc = format!("v = {text}");
    match toml::from_str::<toml::Table>(&doc) {
        Ok(mut t) => t.remove("v").ok_or_else(|| "no value".to_string()),
        // A bare word (e.g. `sprocket`) is taken as a string.
        Err(_) if text.chars().all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-') => {
            Ok(toml::Value::String(text.into()))
        }
        Err(_) => Err(format!("`{text}` is not a TOML value (number, true/false, \"string\", [array])")),
    }
}

impl std::fmt::Display for Override {
    /// `FIELD=VALUE`, the value as TOML; the alternate form (`{:#}`, for messages) writes a
    /// number with at most 6 significant digits (`c1_ns_per_m=1e308`, not 309 digits).
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match &self.value {
            toml::Value::Float(x) if f.alternate() => write!(f, "{}={}", self.path, crate::numbers::compact(*x)),
            value => write!(f, "{}={value}", self.path),
        }
    }
}

impl Override {
    /// The field names of the path, without the array selectors (`stations[2].trailing_arm.a_t_m`
    /// → `["stations", "trailing_arm", "a_t_m"]`).
    pub fn keys(&self) -> Vec<&str> {
        self.steps.iter().filter_map(|s| if let Step::Key(k) = s { Some(k.as_str()) } else { None }).collect()
    }

    /// The stations (0-based) the path selects under `stations` (all of `count` for `[*]`);
    /// empty if the path is not under `stations`.
    pub(crate) fn stations(&self, count: usize) -> Vec<usize> {
        match (self.steps.first(), self.steps.get(1)) {
            (Some(Step::Key(k)), Some(Step::Index(i))) if k == "stations" => vec![i - 1],
            (Some(Step::Key(k)), Some(Step::Every)) if k == "stations" => (0..count).collect(),
            _ => Vec::new(),
        }
    }
}

impl Vehicle {
    /// The vehicle with `overrides` applied in order, validated.
    pub fn with_overrides(&self, overrides: &[Override]) -> Result<Vehicle, OverrideError> {
        let mut current = self.clone();
        for o in overrides {
            let mut tree = toml::Value::try_from(&current)
                .map_err(|e| OverrideError::Syntax { text: o.path.clone(), reason: e.to_string() })?;
            set(&mut tree, &o.steps, &o.value, o, "")?;
            let changed: Vehicle = tree.try_into().map_err(|e: toml::de::Error| unknown_or_invalid(o, e))?;
            changed.validate().map_err(|source| OverrideError::Invalid { path: o.path.clone(), source })?;
            current = changed;
        }
        Ok(current)
    }
}

fn unknown_or_invalid(o: &Override, e: toml::de::Error) -> OverrideError {
    let message = e.message().to_string();
    match message.split("unknown field `").nth(1).and_then(|r| r.split('`').next()) {
        Some(field) => {
            let expected = message.split("expected ").nth(1).map(|r| r.trim().replace('`', "")).unwrap_or_default();
            let known = expected
                .trim_start_matches("one of ")
                .split(", ")
                .filter(|s| !s.is_empty())
                .map(String::from)
                .collect();
            OverrideError::UnknownField { path: o.path.clone(), field: field.to_string(), known }
        }
        None => OverrideError::Syntax { text: o.path.clone(), reason: message },
    }
}

fn set(
    node: &mut toml::Value,
    steps: &[Step],
    value: &toml::Value,
    o: &Override,
    at: &str,
) -> Result<(), OverrideError> {
    let Some((first, rest)) = steps.split_first() else {
        *node = value.clone();
        return Ok(());
    };
    match (first, node) {
        (Step::Key(k), toml::Value::Table(table)) => {
            if rest.is_empty() {
                // A new key is allowed: the schema check after the change rejects unknown ones.
                table.insert(k.clone(), value.clone());
                return Ok(());
            }
            match table.get_mut(k) {
                Some(child) => set(child, rest, value, o, k),
                None => Err(OverrideError::UnknownField {
                    path: o.path.clone(),
                    field: k.clone(),
                    known: table.keys().cloned().collect(),
                }),
            }
        }
        (Step::Index(i), toml::Value::Array(items)) => {
            let len = items.len();
            let child = items.get_mut(i - 1).ok_or(OverrideError::IndexOutOfRange {
                path: o.path.clone(),
                field: at.to_string(),
                len,
                index: *i,
            })?;
            set(child, rest, value, o, at)
        }
        (Step::Every, toml::Value::Array(items)) => {
            items.iter_mut().try_for_each(|child| set(child, rest, value, o, at))
        }
        (Step::Key(k), _) => {
            Err(OverrideError::UnknownField { path: o.path.clone(), field: k.clone(), known: Vec::new() })
        }
        (_, _) => Err(OverrideError::Syntax { text: o.path.clone(), reason: format!("`{at}` is not an array") }),
    }
}
