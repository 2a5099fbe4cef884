//! The types and functions of the usual workflows, for `use trackride::prelude::*`: a vehicle
//! and its model, modes, frequency, random-terrain and transient requests, terrain spectra,
//! speeds, grids and the error type.
//!
//! ```
//! use trackride::prelude::*;
//! let vehicle = Vehicle::load_with("m113a1", &[])?;
//! let model = RideModel::new(&vehicle, ModelKind::IV)?;
//! let modes = modal::modes(&model.linear(LinearDamping::Nominal))?;
//! assert_eq!(modes[0].label.to_string(), "pitch");
//! # Ok::<(), trackride::Error>(())
//! ```

pub use crate::frequency::request::{FrequencyGrid, FrequencyRequest, FrequencyResponse, Input, Treatment};
pub use crate::grid::Grid;
pub use crate::modal::{self, Mode};
pub use crate::model::{LinearDamping, LinkageReading, ModelKind, OutputKind, RideModel};
pub use crate::random_response::{RandomLinearization, RandomOptions};
pub use crate::ride::request::{RideReport, RideRequest, SpectraRequest};
pub use crate::speed::Speed;
pub use crate::study::sweep::{Shard, Sweep};
pub use crate::terrain::spectrum::TerrainSpectrum;
pub use crate::transient::request::{HarmonicRequest, LinearizationCheck, TransientReport, TransientRequest};
pub use crate::vehicle::{Override, Vehicle};
pub use crate::{Error, Result};
