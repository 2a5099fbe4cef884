//! Studies: sweeps over parameters and speeds, and design-study files.

pub mod definition;
pub mod sweep;
