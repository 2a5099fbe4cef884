//! `trackride terrain synth`: a terrain profile synthesized from a spectrum.

use super::random_args::*;
use crate::commands::Number;
use crate::fail::{CliResult, bad};
use crate::output::write_atomic;
use std::path::PathBuf;
use trackride::terrain::synthesis::{SynthesisOptions, synthesize};

/// Options of `trackride terrain synth`.
#[derive(Debug, Clone, clap::Args)]
pub struct SynthArgs {
    /// Terrain name or CSV.
    pub terrain: String,
    /// Length, m.
    #[arg(long, default_value_t = 500.0, allow_hyphen_values = true, value_parser = Number::positive("m"))]
    pub length: f64,
    /// Point spacing, m.
    #[arg(long, default_value_t = 0.05, allow_hyphen_values = true, value_parser = Number::positive("m"))]
    pub spacing: f64,
    /// Seed.
    #[arg(long, default_value_t = 1, allow_hyphen_values = true)]
    pub seed: u64,
    /// Spatial band kept, cycles/m, `low:high` (default: the spectrum over the FFT's range).
    #[arg(long, allow_hyphen_values = true)]
    pub band: Option<String>,
    /// Output profile CSV (distance_m,height_m), usable with `transient --profile`.
    #[arg(long)]
    pub out: PathBuf,
}

/// Runs `terrain synth`.
pub fn run_synth(args: &SynthArgs) -> CliResult {
    let spectrum = terrain(&args.terrain, 1.0)?;
    let band = match &args.band {
        Some(b) => {
            let v: Vec<f64> = b
                .split(':')
                .map(|x| x.trim().parse::<f64>())
                .collect::<Result<_, _>>()
                .map_err(|_| bad(format!("--band `{b}`: expected low:high")))?;
            if v.len() != 2 {
                return Err(bad(format!("--band `{b}`: expected low:high")));
            }
            Some((v[0], v[1]))
        }
        None => None,
    };
    let s =
        synthesize(&spectrum, &SynthesisOptions { length: args.length, spacing: args.spacing, seed: args.seed, band })
            .map_err(|e| bad(e.to_string()))?;
    let mut text = format!(
        "# trackride {} terrain synth: from {} (seed {}), length {} m, spacing {} m, band {:.4}-{:.4} cycles/m, variance {:.6e} m^2\ndistance_m,height_m\n",
        trackride_report::run_info::VERSION,
        args.terrain,
        args.seed,
        args.length,
        args.spacing,
        s.band.0,
        s.band.1,
        s.variance
    );
    for (x, h) in &s.points {
        text.push_str(&format!("{x:.4},{h:.6e}\n"));
    }
    write_atomic(&args.out, &text)?;
    crate::output::note(&format!(
        "{} points, rms {:.4} m over the synthesized band {:.4}-{:.4} cycles/m (`terrain show` gives the rms over the spectrum's own range), written to {}\n",
        s.points.len(),
        s.variance.sqrt(),
        s.band.0,
        s.band.1,
        args.out.display()
    ))
}
