//! Errors of reading and validating a vehicle description.

use super::source_map;
use serde::de::DeserializeOwned;
use thiserror::Error;

/// Why a vehicle description could not be used. Every variant names the file.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum VehicleError {
    /// The file could not be read.
    #[error("cannot read vehicle file {file}: {message}")]
    Io {
        /// File name.
        file: String,
        /// Operating-system message.
        message: String,
    },
    /// The file is not valid TOML or does not fit the schema (unknown or missing field, wrong type).
    #[error("{file}{}: {message}", line_suffix(*line))]
    Syntax {
        /// File name.
        file: String,
        /// 1-based line, where the parser knows it.
        line: Option<usize>,
        /// Parser message, including the field.
        message: String,
    },
    /// A value is impossible or inconsistent.
    #[error("{file}{}: field `{field}`: {reason}", line_suffix(*line))]
    Invalid {
        /// File name.
        file: String,
        /// Field path, e.g. `stations[2].trailing_arm.k_theta_nm_per_rad` (stations 1-based).
        field: String,
        /// 1-based line of the field (or of its table when the field is missing).
        line: Option<usize>,
        /// What is wrong.
        reason: String,
    },
    /// Neither an existing file nor a preset name.
    #[error("unknown vehicle `{name}`: not a vehicle file and not a preset (presets: {presets})")]
    UnknownVehicle {
        /// The name given.
        name: String,
        /// Comma-separated preset names.
        presets: String,
    },
}

fn line_suffix(line: Option<usize>) -> String {
    line.map(|l| format!(":{l}")).unwrap_or_default()
}

/// Fields that exist only on a trailing-arm suspension, for a helpful message when one is put
/// on an idealized station (and vice versa).
const TRAILING_ARM_ONLY: &[&str] =
    &["a_t_m", "b_t_m", "arm_length_m", "theta0_rad", "k_theta_nm_per_rad", "damper_mount", "idealized_bump_stop"];
const IDEALIZED_ONLY: &[&str] = &["a_m", "stiffness_n_per_m"];

/// Deserializes the text of a vehicle file, tracking the field path so that a schema error
/// (wrong type, missing or unknown field) names its field.
pub(crate) fn deserialize<T: DeserializeOwned>(text: &str, file: &str) -> Result<T, VehicleError> {
    let de = toml::Deserializer::parse(text).map_err(|e| VehicleError::from_toml(e, None, text, file))?;
    serde_path_to_error::deserialize(de).map_err(|e| {
        // The path of an unknown field ends with that field: name its table instead.
        let unknown = e.inner().message().trim_start().starts_with("unknown field");
        let depth = e.path().iter().count().saturating_sub(usize::from(unknown));
        let path = source_map::render_tracked(e.path().iter().take(depth));
        VehicleError::from_toml(e.into_inner(), Some(&path), text, file)
    })
}

impl VehicleError {
    /// A parser error (`path` is `None`) or a schema error at `path` (e.g. `stations[2].wheel_mass_kg`,
    /// or the table of a missing or unknown field; empty at the root).
    fn from_toml(err: toml::de::Error, path: Option<&str>, text: &str, file: &str) -> Self {
        let line = err.span().map(|s| source_map::line_of_offset(text, s.start));
        let mut message = compact_floats(err.message().trim());
        match path {
            Some(path) => {
                if let Some(field) = unknown_field_name(&message) {
                    if path.ends_with(".idealized") && TRAILING_ARM_ONLY.contains(&field) {
                        message.push_str(
                            " (this field belongs to a `trailing_arm` suspension; a station has either an `idealized` or a `trailing_arm` suspension)",
                        );
                    } else if path.ends_with(".trailing_arm") && IDEALIZED_ONLY.contains(&field) {
                        message.push_str(" (this field belongs to an `idealized` suspension)");
                    }
                }
                let of_table = message.starts_with("missing field") || message.starts_with("unknown field");
                if !path.is_empty() {
                    message = format!("{} `{path}`: {message}", if of_table { "table" } else { "field" });
                }
            }
            None if message == "duplicate key" => {
                if let Some((key, table)) = err.span().and_then(|s| source_map::duplicate_key_at(text, s)) {
                    message = match table.filter(|t| !t.is_empty()) {
                        Some(table) => format!("duplicate key `{key}` in table `{table}`"),
                        None => format!("duplicate key `{key}`"),
                    };
                }
            }
            None => {}
        }
        VehicleError::Syntax { file: file.to_string(), line, message }
    }

    /// The field path of an `Invalid` error, if it is one.
    pub fn field(&self) -> Option<&str> {
        match self {
            VehicleError::Invalid { field, .. } => Some(field),
            _ => None,
        }
    }

    /// The 1-based line the error points at, if known.
    pub fn line(&self) -> Option<usize> {
        match self {
            VehicleError::Syntax { line, .. } | VehicleError::Invalid { line, .. } => *line,
            _ => None,
        }
    }
}

fn unknown_field_name(message: &str) -> Option<&str> {
    let rest = message.split("unknown field `").nth(1)?;
    rest.split('`').next()
}

/// Rewrites the floats the parser echoes (`floating point `1e308``) with [`compact`], keeping
/// a decimal point so that `1.0` still reads as a float.
fn compact_floats(message: &str) -> String {
    const TAG: &str = "floating point `";
    let mut out = String::new();
    let mut rest = message;
    while let Some(at) = rest.find(TAG) {
        out.push_str(&rest[..at + TAG.len()]);
        rest = &rest[at + TAG.len()..];
        let end = rest.find('`').unwrap_or(rest.len());
        match rest[..end].parse::<f64>() {
            Ok(x) => {
                let shown = compact(x);
                let plain = x.is_finite() && !shown.contains(['.', 'e']);
                out.push_str(&shown);
                if plain {
                    out.push_str(".0");
                }
            }
            Err(_) => out.push_str(&rest[..end]),
        }
        rest = &rest[end..];
    }
    out.push_str(rest);
    out
}

pub(crate) use crate::numbers::{compact, fixed};

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn compact_numbers() {
        for (x, shown) in [
            (1e308, "1e308"),
            (-1e308, "-1e308"),
            (f64::MAX, "1.79769e308"),
            (5e-324, "4.94066e-324"),
            (0.401, "0.401"),
            (8351.0, "8351"),
            (-400000.0, "-400000"),
            (999999.0, "999999"),
            (999999.7, "1e6"),
            (1234567.0, "1.23457e6"),
            (-1.234567e-5, "-1.23457e-5"),
            (0.0001234567, "0.000123457"),
            (0.7237, "0.7237"),
            (23.0, "23"),
            (0.0, "0"),
            (-2000.0, "-2000"),
            (f64::NAN, "NaN"),
            (f64::INFINITY, "inf"),
            (f64::NEG_INFINITY, "-inf"),
        ] {
            assert_eq!(compact(x), shown, "{x:e}");
        }
    }

    #[test]
    fn fixed_numbers() {
        assert_eq!(fixed(0.0, 4), "0.0000");
        assert_eq!(fixed(-1.0, 4), "-1.0000");
        assert_eq!(fixed(0.72371, 4), "0.7237");
        assert_eq!(fixed(99.5, 4), "99.5000");
        assert_eq!(fixed(1234.5678, 4), "1234.57");
        assert_eq!(fixed(-1e308, 4), "-1e308");
        assert_eq!(fixed(f64::NAN, 4), "NaN");
    }

    #[test]
    fn floats_echoed_by_the_parser_are_compact() {
        let long = format!("invalid type: floating point `{}.0`, expected usize", "1".to_string() + &"0".repeat(308));
        assert_eq!(compact_floats(&long), "invalid type: floating point `1e308`, expected usize");
        assert_eq!(compact_floats("floating point `2.0`, then `x`"), "floating point `2.0`, then `x`");
        assert_eq!(compact_floats("floating point `0.125`"), "floating point `0.125`");
        assert_eq!(compact_floats("floating point `NaN`"), "floating point `NaN`");
        assert_eq!(compact_floats("no float here"), "no float here");
    }
}
