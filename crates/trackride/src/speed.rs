//! The vehicle's forward speed V at the boundary of the workflows.
//!
//! Inside, every analysis works in m/s (the terrain's temporal spectrum Φ(f/V)/V, eq 3.4; the
//! wheelbase delays (a_1 − a_k)/V, eqs 3.6–3.9; the path position V t of the time domain). The
//! thesis and its users quote speeds in km/h (Tables 5.2–5.5 at 5 to 60 km/h). A [`Speed`]
//! keeps the number in the unit it was given in and converts once, when an analysis asks for
//! the other unit: a speed given as 15 km/h is 15/3.6 m/s and reads back as exactly 15 km/h,
//! where a round trip through an `f64` in m/s would give 15.000000000000002.
//!
//! ```
//! use trackride::speed::Speed;
//! let v = Speed::from_kmh(15.0);
//! assert_eq!(v.m_per_s(), 15.0 / 3.6);
//! assert_eq!(v.kmh(), 15.0);
//! assert_eq!(Speed::from_m_per_s(10.0).kmh(), 36.0);
//! assert!(Speed::from_kmh(-5.0).checked().is_err());
//! ```

use crate::numbers::compact;
use serde::{Deserialize, Serialize};

/// Kilometres per hour in one metre per second.
pub const KMH_PER_M_PER_S: f64 = 3.6;

/// Highest speed any analysis takes, km/h: every speed V must satisfy V ≤ this (a ground
/// vehicle's speed; far beyond, the terrain's temporal spectrum Φ(f/V)/V leaves the
/// floating-point range).
pub const MAX_SPEED_KMH: f64 = 1000.0;

/// Lowest speed any analysis takes, km/h (far below, Φ(f/V)/V leaves the floating-point range
/// and a terrain's wavelengths stretch beyond any tabulated spectrum).
pub const MIN_SPEED_KMH: f64 = 0.01;

/// Checks a speed in km/h: finite, at least [`MIN_SPEED_KMH`] and at most [`MAX_SPEED_KMH`];
/// the reason otherwise (e.g. "must be positive, got -5 km/h").
pub(crate) fn check_speed_kmh(speed_kmh: f64) -> Result<(), String> {
    if !speed_kmh.is_finite() {
        Err(format!("must be a finite number, got {} km/h", compact(speed_kmh)))
    } else if speed_kmh <= 0.0 {
        Err(format!("must be positive, got {} km/h", compact(speed_kmh)))
    } else if speed_kmh < MIN_SPEED_KMH {
        Err(format!("must be at least {} km/h, got {} km/h", compact(MIN_SPEED_KMH), compact(speed_kmh)))
    } else if speed_kmh > MAX_SPEED_KMH {
        Err(format!(
            "must be at most {} km/h ({} <= V <= {} km/h), got {} km/h",
            compact(MAX_SPEED_KMH),
            compact(MIN_SPEED_KMH),
            compact(MAX_SPEED_KMH),
            compact(speed_kmh)
        ))
    } else {
        Ok(())
    }
}

/// A forward speed, held in the unit it was given in.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Speed {
    /// Metres per second.
    MPerS(f64),
    /// Kilometres per hour.
    Kmh(f64),
}

impl Speed {
    /// A speed of `v` m/s.
    pub const fn from_m_per_s(v: f64) -> Self {
        Speed::MPerS(v)
    }

    /// A speed of `v` km/h.
    pub const fn from_kmh(v: f64) -> Self {
        Speed::Kmh(v)
    }

    /// The speed in m/s (a speed given in km/h divided by 3.6).
    pub fn m_per_s(self) -> f64 {
        match self {
            Speed::MPerS(v) => v,
            Speed::Kmh(v) => v / KMH_PER_M_PER_S,
        }
    }

    /// The speed in km/h (a speed given in m/s times 3.6).
    pub fn kmh(self) -> f64 {
        match self {
            Speed::MPerS(v) => v * KMH_PER_M_PER_S,
            Speed::Kmh(v) => v,
        }
    }

    /// The speed, if it is one every analysis takes: finite and within
    /// [`MIN_SPEED_KMH`]..=[`MAX_SPEED_KMH`] km/h ([`SpeedError`] otherwise).
    pub fn checked(self) -> Result<Self, SpeedError> {
        match check_speed_kmh(self.kmh()) {
            Ok(()) => Ok(self),
            Err(_) => Err(SpeedError { speed: self }),
        }
    }
}

impl std::fmt::Display for Speed {
    /// `15 km/h` or `4.2 m/s`, the number as given.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Speed::MPerS(v) => write!(f, "{v} m/s"),
            Speed::Kmh(v) => write!(f, "{v} km/h"),
        }
    }
}

/// A speed no analysis takes: not finite, not positive, or outside
/// [`MIN_SPEED_KMH`]..=[`MAX_SPEED_KMH`] km/h.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
#[error("the speed {}", self.reason())]
pub struct SpeedError {
    /// The speed refused.
    pub speed: Speed,
}

impl SpeedError {
    /// Why, as a predicate on the speed: e.g. "must be positive, got -5 km/h".
    pub fn reason(&self) -> String {
        check_speed_kmh(self.speed.kmh()).err().unwrap_or_default()
    }
}
