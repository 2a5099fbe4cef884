//! `trackride sweep-study`: a study file (`studies/*.toml`) run as a sweep.

use super::sweep::{SweepOutputArgs, run_and_write, warn_all};
use crate::fail::{CliResult, bad};
use std::path::PathBuf;
use trackride::model::LinkageReading;
use trackride::study::sweep::Shard;
use trackride_report::run_info::RunInfo;

/// Options of `trackride sweep-study`.
#[derive(Debug, Clone, clap::Args)]
pub struct StudyArgs {
    /// Study file (see `studies/`).
    pub study: PathBuf,
    /// Run shard i of N (i from 1).
    #[arg(long)]
    pub shard: Option<Shard>,
    #[command(flatten)]
    pub output: SweepOutputArgs,
}

/// Runs `sweep-study`: a sweep defined by a study file.
pub fn run_study(args: &StudyArgs) -> CliResult {
    let file = args.study.display().to_string();
    let text = trackride::io::read_capped_text(&args.study, trackride::io::STUDY_TOML_CAP_BYTES, "a study file")
        .map_err(|e| bad(format!("cannot read study file {file}: {e}")))?;
    crate::inputs::register(&args.study);
    // A relative vehicle path is relative to the study file, not to the working directory.
    let study = trackride::study::definition::StudyFile::from_toml_str(&text, &file)?
        .relative_to(args.study.parent().unwrap_or(std::path::Path::new("")));
    for name in std::iter::once(&study.vehicle).chain(&study.terrains) {
        crate::inputs::register_name(name);
    }
    let sweep = study.sweep().map_err(|e| bad(format!("{file}: {e}")))?;
    crate::warn::vehicle(&sweep.vehicle);
    let Shard { index: shard, count: shards } = args.shard.unwrap_or(Shard::WHOLE);
    sweep.check_size(shards, rayon::current_num_threads(), args.output.force)?;
    warn_all(sweep.validate().map_err(|e| bad(format!("{file}: {e}")))?);
    // The fingerprint covers what the study file and the files it names say, not their text:
    // the vehicle's description, the terrains' spectra, every option.
    let spec = sweep.fingerprint("sweep-study", trackride_report::run_info::VERSION, &[], LinkageReading::Physical)?;
    let run = RunInfo::for_study(&file, &study, &sweep);
    run_and_write(&sweep, &spec, &run, (shard, shards), &args.output)
}
