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

    /// As [`Vehicle::load_with`], after `check` has accepted the overrides against the
    /// description as loaded (e.g. [`crate::model::read_fields::check_read_by`], which refuses
    /// a field the chosen model never reads).
    ///
    /// ```
    /// use trackride::model::{LinkageReading, ModelKind, read_fields::check_read_by};
    /// use trackride::vehicle::{Override, Vehicle};
    /// let track: Override = "track.pad_stiffness_n_per_m=1e6".parse().unwrap();
    /// let read_by_model_i = |base: &Vehicle, sets: &[Override]| {
    ///     check_read_by(sets, base, ModelKind::I, LinkageReading::Physical)
    /// };
    /// let err = Vehicle::load_checked("m113a1", &[track], read_by_model_i).unwrap_err();
    /// assert!(err.to_string().contains("Model I does not read this field"));
    /// ```
    pub fn load_checked(
        name_or_path: &str,
        overrides: &[Override],
        check: impl FnOnce(&Vehicle, &[Override]) -> Result<(), OverrideError>,
    ) -> Result<Vehicle, LoadError> {
        let vehicle = Vehicle::load(name_or_path)?;
        check(&vehicle, overrides)?;
        if overrides.is_empty() { Ok(vehicle) } else { Ok(vehicle.with_overrides(overrides)?) }
    }
}
