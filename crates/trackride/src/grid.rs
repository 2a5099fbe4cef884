//! Lists of values given as text: frequencies, speeds, amplitudes, scales.

use crate::ParseError;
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
            if !(start.is_finite() && stop.is_finite() && step.is_finite() && step > 0.0 && stop >= start) {
                return Err(ParseError::new("grid", s, format!("grid `{s}`: need finite start <= stop and step > 0")));
            }
            // The cast saturates at usize::MAX, so the count must not wrap adding one.
            if (((stop - start) / step + 1e-9).floor() as usize).saturating_add(1) > 1_000_000 {
                return Err(ParseError::new("grid", s, format!("grid `{s}` has more than a million points")));
            }
            return Ok(Grid(crate::frequency::grid_points(start, stop, step)));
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
