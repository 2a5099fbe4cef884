//! Lists of values given as text: frequencies, speeds, amplitudes, scales.

use crate::ParseError;
use crate::frequency::GridError;
use std::str::FromStr;

/// A list of values from `start:stop:step` (inclusive of `stop` within round-off, at most a
/// million points) or `a,b,c`, each finite.
#[derive(Debug, Clone, PartialEq)]
pub struct Grid(pub Vec<f64>);

impl FromStr for Grid {
    type Err = ParseError;

    fn from_str(s: &str) -> Result<Self, ParseError> {
        let bad =
            || ParseError::new("grid", s, format!("`{s}` is not a grid start:stop:step or a list a,b,c of numbers"));
        let parts: Vec<&str> = s.split(':').collect();
        if let [start, stop, step] = parts[..] {
            let number = |p: &str| p.trim().parse::<f64>().map_err(|_| bad());
            let (start, stop, step) = (number(start)?, number(stop)?, number(step)?);
            // The library's checked grid, with messages in the grid's own terms (a grid also
            // holds speeds, heights and scales, not only frequencies).
            return crate::frequency::linear_grid(start, stop, step).map(Grid).map_err(|e| {
                let reason = match e {
                    GridError::TooMany { .. } => format!("grid `{s}` has more than a million points"),
                    _ => format!("grid `{s}`: need finite start <= stop and step > 0"),
                };
                ParseError::new("grid", s, reason)
            });
        }
        let values: Vec<f64> =
            s.split(',').map(|p| p.trim().parse::<f64>().map_err(|_| bad())).collect::<Result<_, _>>()?;
        match values.iter().find(|v| !v.is_finite()) {
            Some(v) => Err(ParseError::new(
                "grid",
                s,
                format!("`{s}`: {} is not a finite number", crate::numbers::compact(*v)),
            )),
            None => Ok(Grid(values)),
        }
    }
}

impl Grid {
    /// The values.
    pub fn values(&self) -> &[f64] {
        &self.0
    }
}
