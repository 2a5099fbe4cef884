//! Terrain under the vehicle's path: discrete obstacles (thesis §3.2, §4.5.1–4.5.2) and
//! measured or designed profiles. Heights are in metres, positive **up**, as functions of the
//! distance s along the path (m); the ground is flat (height 0) away from an obstacle.

mod profile;

pub use profile::{Profile, ProfileError};

use serde::{Deserialize, Serialize};

/// A terrain the vehicle drives over.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum Terrain {
    /// Flat ground.
    Flat,
    /// Semicircle obstacle of height h0 (its radius), centred at s = 0 (eq 4.22):
    /// h(s) = √(h0² − s²) for |s| ≤ h0.
    Semicircle {
        /// Height (= radius) h0, m.
        height_m: f64,
    },
    /// Block obstacle of height h_B over |s| ≤ L_B/2 (eqs 4.27–4.30).
    Block {
        /// Height h_B, m.
        height_m: f64,
        /// Length L_B along the path, m.
        length_m: f64,
    },
    /// Piecewise-linear profile (heights relative to its first point).
    Profile(Profile),
}

impl Terrain {
    /// Height of the ground at distance `s` along the path, m (up positive).
    pub fn height(&self, s: f64) -> f64 {
        match self {
            Terrain::Flat => 0.0,
            Terrain::Semicircle { height_m: h } => {
                if s.abs() <= *h {
                    (h * h - s * s).max(0.0).sqrt()
                } else {
                    0.0
                }
            }
            Terrain::Block { height_m, length_m } => {
                if s.abs() <= 0.5 * length_m {
                    *height_m
                } else {
                    0.0
                }
            }
            Terrain::Profile(p) => p.height(s),
        }
    }

    /// Distances where the height or its slope jumps (obstacle edges, profile vertices): an
    /// adaptive integrator lands on the times a contact point passes them.
    pub fn breakpoints(&self) -> Vec<f64> {
        match self {
            Terrain::Flat => Vec::new(),
            Terrain::Semicircle { height_m } => vec![-height_m, *height_m],
            Terrain::Block { length_m, .. } => vec![-0.5 * length_m, 0.5 * length_m],
            Terrain::Profile(p) => p.distances().to_vec(),
        }
    }

    /// Where the terrain departs from flat ground: the first breakpoint, m (0 for flat).
    pub fn start(&self) -> f64 {
        self.breakpoints().first().copied().unwrap_or(0.0)
    }

    /// Where the terrain ends: the last breakpoint, m (0 for flat).
    pub fn end(&self) -> f64 {
        self.breakpoints().last().copied().unwrap_or(0.0)
    }
}

pub mod spectrum;
pub mod synthesis;

/// A row of a two-column CSV: the two numbers and the row's 1-based line.
pub(crate) type CsvRow = ((f64, f64), usize);

/// The rows of a two-column numeric CSV text (profiles, tabulated spectra): blank lines and `#`
/// comment lines are skipped, and so is one non-numeric two-cell line before the first row (a
/// header). Each row comes with its 1-based line; a row is kept if `accept` holds for it. The
/// first line that is neither: `Err((line, text))`.
pub(crate) fn two_columns(text: &str, accept: impl Fn(f64, f64) -> bool) -> Result<Vec<CsvRow>, (usize, String)> {
    let mut rows = Vec::new();
    for (i, raw) in text.lines().enumerate() {
        let line = raw.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let cells: Vec<&str> = line.split(',').map(str::trim).collect();
        let parsed: Option<Vec<f64>> = cells.iter().map(|c| c.parse::<f64>().ok()).collect();
        match parsed {
            Some(v) if v.len() == 2 && accept(v[0], v[1]) => rows.push(((v[0], v[1]), i + 1)),
            None if rows.is_empty() && cells.len() == 2 => continue, // header
            _ => return Err((i + 1, line.to_string())),
        }
    }
    Ok(rows)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Header, comments and blank lines are skipped with their line numbers kept; a second
    /// header, a one-column line or a rejected row is the error, with its line.
    #[test]
    fn two_column_rows_keep_their_lines() {
        let text = "# comment\ndistance_m,height_m\n\n0,0\n1.5, 0.25\n";
        assert_eq!(two_columns(text, |_, _| true), Ok(vec![((0.0, 0.0), 4), ((1.5, 0.25), 5)]));
        assert_eq!(two_columns("0,0\nx,y\n", |_, _| true), Err((2, "x,y".into())));
        assert_eq!(two_columns("0,0\n1\n", |_, _| true), Err((2, "1".into())));
        assert_eq!(two_columns("0,0\n1,inf\n", |a, b| a.is_finite() && b.is_finite()), Err((2, "1,inf".into())));
        let err = Profile::from_csv_str("0,0\n1,inf\n", "p.csv").map(|_| ()).map_err(|e| e.to_string());
        assert_eq!(err, Err("p.csv:2: expected two finite numbers `distance_m,height_m`, got `1,inf`".into()));
    }
}
