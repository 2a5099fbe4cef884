//! Piecewise-linear terrain profiles read from CSV (distance, height).

use serde::{Deserialize, Serialize};
use thiserror::Error;

/// Why a profile could not be read.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ProfileError {
    /// The file could not be read.
    #[error("cannot read profile {file}: {message}")]
    Io {
        /// File name.
        file: String,
        /// System message.
        message: String,
    },
    /// A line is not two finite numbers, or distances do not increase.
    #[error("{file}:{line}: {reason}")]
    Invalid {
        /// File name.
        file: String,
        /// 1-based line.
        line: usize,
        /// What is wrong.
        reason: String,
    },
    /// Fewer than two points.
    #[error("{file}: a profile needs at least two points (distance_m,height_m), got {count}")]
    TooShort {
        /// File name.
        file: String,
        /// Points found.
        count: usize,
    },
}

/// Ground heights at increasing distances, linear in between, held at the end values outside.
/// Heights are stored relative to the first point, so the vehicle starts on level ground.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Profile {
    distances: Vec<f64>,
    heights: Vec<f64>,
}

impl Profile {
    /// A profile from points (distance m, height m); distances must increase strictly.
    pub fn new(points: &[(f64, f64)], file: &str) -> Result<Self, ProfileError> {
        if points.len() < 2 {
            return Err(ProfileError::TooShort { file: file.into(), count: points.len() });
        }
        let base = points[0].1;
        for (i, w) in points.windows(2).enumerate() {
            if w[1].0 <= w[0].0 {
                return Err(ProfileError::Invalid {
                    file: file.into(),
                    line: i + 2,
                    reason: format!("distances must increase: {} after {}", w[1].0, w[0].0),
                });
            }
        }
        Ok(Profile {
            distances: points.iter().map(|p| p.0).collect(),
            heights: points.iter().map(|p| p.1 - base).collect(),
        })
    }

    /// Parses CSV text: two columns `distance_m,height_m`; an optional header line and `#`
    /// comment lines are skipped.
    pub fn from_csv_str(text: &str, file: &str) -> Result<Self, ProfileError> {
        let rows = super::two_columns(text, |d, h| d.is_finite() && h.is_finite()).map_err(|(line, text)| {
            ProfileError::Invalid {
                file: file.into(),
                line,
                reason: format!("expected two finite numbers `distance_m,height_m`, got `{text}`"),
            }
        })?;
        let points: Vec<(f64, f64)> = rows.into_iter().map(|(point, _)| point).collect();
        Self::new(&points, file)
    }

    /// Reads a CSV profile file.
    pub fn from_file(path: &std::path::Path) -> Result<Self, ProfileError> {
        let file = path.display().to_string();
        let text = std::fs::read_to_string(path)
            .map_err(|e| ProfileError::Io { file: file.clone(), message: e.to_string() })?;
        Self::from_csv_str(&text, &file)
    }

    /// Height at distance `s`, m.
    pub fn height(&self, s: f64) -> f64 {
        let d = &self.distances;
        if s <= d[0] {
            return self.heights[0];
        }
        if s >= d[d.len() - 1] {
            return self.heights[d.len() - 1];
        }
        let k = d.partition_point(|&x| x <= s) - 1;
        let f = (s - d[k]) / (d[k + 1] - d[k]);
        self.heights[k] + f * (self.heights[k + 1] - self.heights[k])
    }

    /// The vertex distances, m.
    pub fn distances(&self) -> &[f64] {
        &self.distances
    }
}
