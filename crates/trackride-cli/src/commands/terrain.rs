//! `trackride terrain list|show|synth`: the terrain spectra.

use super::random_args::*;
use crate::commands::Grid;
use crate::fail::{CliError, CliResult, bad};
use crate::output::{TextTable, print, sig};
use trackride::terrain::spectrum::{NAMES, TerrainSpectrum};

/// `terrain` actions.
#[derive(clap::Subcommand)]
pub enum TerrainAction {
    /// The built-in terrain spectra.
    List,
    /// Synthesize a random profile with the spectrum (CSV for `transient --profile`).
    Synth(super::synth::SynthArgs),
    /// A spectrum on a grid of spatial frequencies, with its rms elevation.
    Show {
        /// Name or CSV path.
        terrain: String,
        /// Spatial frequencies, cycles/m (start:stop:step or a list).
        #[arg(long, default_value = "0.05,0.1,0.2,0.5,1,2,5", allow_hyphen_values = true)]
        frequencies: Grid,
        /// Also plot the spectrum, log-log over the range of the frequencies (FILE.png or
        /// FILE.svg), with the listed frequencies marked.
        #[arg(long)]
        plot: Option<std::path::PathBuf>,
    },
}

/// Runs a `terrain` action.
pub fn run_terrain(action: &TerrainAction) -> CliResult {
    match action {
        TerrainAction::List => {
            let mut t = TextTable::new(&["name", "rms_elevation_m_0.05_to_5_cycles_per_m"]);
            for name in NAMES {
                let s = TerrainSpectrum::named(name).map_err(|e| CliError::Failure(e.to_string()))?;
                t.push(vec![name.to_string(), sig(s.rms_elevation(0.05, 5.0), 4)]);
            }
            print(&t.to_text())
        }
        TerrainAction::Synth(args) => super::synth::run_synth(args),
        TerrainAction::Show { terrain: name, frequencies, plot } => {
            if let Some(path) = plot {
                crate::plot::file_kind(path)?;
            }
            let s = terrain(name, 1.0)?;
            if let Some(f) = frequencies.0.iter().find(|f| !(f.is_finite() && **f > 0.0)) {
                return Err(bad(format!(
                    "spatial frequencies must be positive, got {} cycles/m",
                    trackride::numbers::compact(*f)
                )));
            }
            if let Some(path) = plot {
                trackride_report::charts::spectrum_chart(name, &s, &frequencies.0)?.write(path)?;
            }
            let mut t = TextTable::new(&["spatial_frequency_cycles_per_m", "psd_m3"]);
            for f in &frequencies.0 {
                t.push(vec![sig(*f, 4), sig(s.psd(*f), 4)]);
            }
            print(&format!(
                "{}rms elevation over 0.05-5 cycles/m: {} m\n",
                t.to_text(),
                sig(s.rms_elevation(0.05, 5.0), 4)
            ))
        }
    }
}
