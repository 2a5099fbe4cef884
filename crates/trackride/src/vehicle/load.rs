//! Loading a vehicle by preset name or file path with `FIELD=VALUE` overrides: the first step
//! of every workflow.

use super::{Override, OverrideError, Vehicle, VehicleError};

/// Why a vehicle could not be loaded with its overrides: the description (unreadable, invalid,
/// unknown name) or an override (unknown field, out-of-range index, an invalid result, or a
/// field the chosen model never reads). The message is that of the wrapped error.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum LoadError {
    /// The description itself.
    #[error(transparent)]
    Vehicle(#[from] VehicleError),
    /// One of the overrides.
    #[error(transparent)]
    Override(#[from] OverrideError),
}

impl Vehicle {
    /// Loads a preset by name or a vehicle file ([`Vehicle::load`]) and applies `overrides` in
    /// order ([`Vehicle::with_overrides`]; none leaves the description as loaded).
    ///
    /// ```
    /// use trackride::vehicle::{Override, Vehicle};
    /// let heavier: Override = "hull.mass_kg=9000".parse().unwrap();
    /// let vehicle = Vehicle::load_with("m113a1", &[heavier]).unwrap();
    /// assert_eq!(vehicle.hull.mass_kg, 9000.0);
    /// let err = Vehicle::load_with("no-such-vehicle", &[]).unwrap_err();
    /// assert!(err.to_string().starts_with("unknown vehicle `no-such-vehicle`"));
    /// ```
    pub fn load_with(name_or_path: &str, overrides: &[Override]) -> Result<Vehicle, LoadError> {
        let vehicle = Vehicle::load(name_or_path)?;
        if overrides.is_empty() { Ok(vehicle) } else { Ok(vehicle.with_overrides(overrides)?) }
    }
}
