//! `trackride sweep`, `sweep-merge`, `ride-limit`, `monte-carlo`, `synth`: design studies
//! and the checks of the random-terrain chain.

use crate::commands::{Grid, ModelArgs, json, parse_grid, progress};
use crate::fail::{CliError, CliResult};
use crate::output::{Format, TextTable, print, sig, table_with_run, write_atomic};
use crate::plot::{Axis, Chart, Series, Style};
use crate::run_info::RunInfo;
use crate::sweep_file::{Cell, FileFormat, Identity, Kind, Row, SweepTable, column_kinds};
use std::collections::BTreeMap;
use std::path::PathBuf;
use trackride::frequency::linearize::LinearizationOptions;
use trackride::model::LinkageReading;
use trackride::random_response::RandomLinearization;
use trackride::random_response::RandomOptions;
use trackride::ride::limit::{DEFAULT_LIMIT_W, LimitWindow, PowerLimit, RideLimit, RoughnessPoint, ride_limit_curve};
use trackride::ride::monte_carlo::{MonteCarlo, MonteCarloOptions, TimeDomainPower, time_domain_power_monitored};
use trackride::ride::quality::{RideQuality, ride_quality};
use trackride::study::sweep::{Design, Metric, Sweep, Variation};
use trackride::terrain::synthesis::{SynthesisOptions, synthesize};

use super::ride::{LinearizationChoice, terrain};

fn bad(m: impl Into<String>) -> CliError {
    CliError::BadInput(m.into())
}

fn random_options(choice: LinearizationChoice, amplitude_m: Option<f64>) -> Result<RandomOptions, CliError> {
    Ok(RandomOptions {
        linearization: choice.reading(amplitude_m)?,
        elements: LinearizationOptions::default(),
        ..RandomOptions::default()
    })
}

/// Where and how `sweep` and `sweep-study` write their result.
#[derive(Debug, Clone, clap::Args)]
pub struct SweepOutputArgs {
    /// Output file: CSV, or Parquet for a `.parquet` name (needs the `parquet` feature). A CSV
    /// is written as the cases complete, to `OUT.partial`, renamed to OUT at the end.
    #[arg(long)]
    pub out: PathBuf,
    /// Complete the partial file of an interrupted run (`OUT.partial`, or any prefix of a CSV
    /// result of the same sweep and shard): its rows are kept and the remaining cases run; the
    /// result is that of an uninterrupted run, byte for byte. Needs a CSV output.
    #[arg(long, value_name = "FILE")]
    pub resume: Option<PathBuf>,
    /// Run a sweep beyond the caps: more than 1,000,000 cases or an estimated 24 hours of
    /// computing (up to 10,000,000 cases).
    #[arg(long)]
    pub force: bool,
    /// Write OUT as a plain CSV (the header and the rows only, for any CSV reader) and the
    /// identity, run line and SHA-256 to the sidecar OUT.meta.json, which `sweep-merge` reads
    /// with it.
    #[arg(long)]
    pub plain_csv: bool,
}

/// Options of `trackride sweep`.
#[derive(Debug, Clone, clap::Args)]
pub struct SweepArgs {
    /// Vehicle, model and fixed overrides.
    #[command(flatten)]
    pub target: ModelArgs,
    /// A varied field FIELD=FROM:TO:COUNT (repeatable): COUNT evenly spaced values, both ends
    /// included (a count, unlike the START:STOP:STEP of --speeds), e.g.
    /// `shock_absorbers[1].c1_ns_per_m=20000:60000:5`; with --lhs the range only, FROM:TO.
    #[arg(long = "vary", required = true)]
    pub vary: Vec<Variation>,
    /// Latin hypercube of this many points instead of the full grid.
    #[arg(long, allow_hyphen_values = true)]
    pub lhs: Option<usize>,
    /// Seed of the Latin hypercube.
    #[arg(long, default_value_t = 1, allow_hyphen_values = true)]
    pub seed: u64,
    /// Terrains (comma-separated built-in names).
    #[arg(long, value_delimiter = ',', default_value = "pasture")]
    pub terrains: Vec<String>,
    /// Speeds, km/h (start:stop:step or a list).
    #[arg(long, default_value = "15", allow_hyphen_values = true, value_parser = parse_grid)]
    pub speeds: Grid,
    /// Metrics (comma-separated): total_w, vertical_w, horizontal_w (absorbed power 0.1 Hz to
    /// --max-hz), total_10hz_w (0.1-10 Hz, the band of the 6 W criterion), iso_vertical_wk_m_s2,
    /// pitch_hz, bounce_hz, peak_driver_acc, driver_vdv (over the 20.32 cm semicircle),
    /// bounce_peak_low, pitch_peak_low, bounce_peak_high (linearized transmissibility).
    #[arg(long, value_delimiter = ',', default_value = "total_w,vertical_w")]
    pub metrics: Vec<Metric>,
    /// Highest frequency bin of the ride metrics, Hz (bins of 0.1 Hz from 0.1 Hz): total_w,
    /// vertical_w, horizontal_w and iso_vertical_wk_m_s2 cover 0.1 Hz to it.
    #[arg(long, default_value_t = 20.0, allow_hyphen_values = true, value_parser = super::Number::positive("Hz"))]
    pub max_hz: f64,
    /// Absorbed-power band LO:HI in Hz (bin centres, repeatable), e.g. `--band 4:8`: adds the
    /// columns vertical_LO_HIhz_w, horizontal_LO_HIhz_w and total_LO_HIhz_w after the metrics,
    /// as `ride --band` does.
    #[arg(long = "band", value_name = "LO:HI", allow_hyphen_values = true, value_parser = super::ride::parse_band)]
    pub bands: Vec<(f64, f64)>,
    /// Random-response linearization of the ride metrics.
    #[arg(long, value_enum, default_value = "statistical")]
    pub linearization: LinearizationChoice,
    /// Input amplitude of `--linearization harmonic`, m [default: 0.0254].
    #[arg(long, allow_hyphen_values = true, value_parser = super::Number::positive("m"))]
    pub amplitude_m: Option<f64>,
    /// Run shard i of N (i from 1), e.g. `--shard 2/8`, for a cluster job array.
    #[arg(long)]
    pub shard: Option<String>,
    #[command(flatten)]
    pub output: SweepOutputArgs,
}

/// The settings of a sweep's run line: varied fields and design, configurations, terrains,
/// speeds, metrics, the treatment of the nonlinearities and the bins.
fn sweep_run(run: RunInfo, sweep: &Sweep) -> RunInfo {
    let values = |v: &[f64]| {
        let shown: Vec<String> = v.iter().map(|x| format!("{x}")).collect();
        if shown.len() <= 12 {
            shown.join(", ")
        } else {
            format!("{}, {}, ..., {} ({} values)", shown[0], shown[1], shown[shown.len() - 1], shown.len())
        }
    };
    let varied: Vec<String> =
        sweep.variations.iter().map(|v| format!("{}={}:{}:{}", v.field, v.from, v.to, v.count)).collect();
    let design = match sweep.design {
        Design::Grid => "grid".to_string(),
        Design::LatinHypercube { samples, seed } => format!("Latin hypercube, {samples} samples, seed {seed}"),
    };
    let mut run =
        run.with("varied", if varied.is_empty() { "none".into() } else { varied.join(", ") }).with("design", design);
    if !sweep.configurations.is_empty() {
        let each: Vec<String> = sweep
            .configurations
            .iter()
            .map(|c| {
                let set: Vec<String> = c.overrides.iter().map(|o| o.to_string()).collect();
                format!("{}: {}", c.name, if set.is_empty() { "no overrides".to_string() } else { set.join(", ") })
            })
            .collect();
        run = run.with("configurations", each.join("; "));
    }
    let band = sweep.random.elements.friction_band_m_per_s;
    let reading = match sweep.random.linearization {
        RandomLinearization::Statistical => format!("statistical linearization, friction band {band} m/s"),
        RandomLinearization::Harmonic { amplitude_m } => {
            format!("harmonic linearization, amplitude {amplitude_m} m, friction band {band} m/s")
        }
        RandomLinearization::Thesis => format!("thesis linearization (eq 4.59 as printed), friction band {band} m/s"),
        RandomLinearization::Linear(_) => "linear model, nominal damping (no friction, no bump stops)".to_string(),
    };
    let any = |f: fn(&Metric) -> bool| sweep.metrics.iter().any(f);
    let max_hz = sweep.random.max_hz;
    let mut treatment = Vec::new();
    if sweep.metrics.iter().any(|m| m.band_hz(max_hz).is_some() || *m == Metric::IsoVertical) {
        treatment.push(format!("ride metrics: {reading}"));
    }
    if any(|m| matches!(m, Metric::PitchHz | Metric::BounceHz)) {
        treatment.push("modes: linear model, undamped".to_string());
    }
    if any(|m| matches!(m, Metric::BouncePeak | Metric::PitchPeak | Metric::BouncePeakHigh)) {
        treatment.push("transmissibility peaks: locally linearized, in-phase input".to_string());
    }
    if any(|m| matches!(m, Metric::PeakDriverAcc | Metric::DriverVdv)) {
        treatment.push("obstacle metrics: all nonlinearities, the thesis's laws (20.32 cm semicircle)".to_string());
    }
    let metrics: Vec<String> = sweep.metrics.iter().map(|m| m.name()).collect();
    run.with("terrains", if sweep.terrains.is_empty() { "none".into() } else { sweep.terrains.join(", ") })
        .with("speeds", format!("{} km/h", values(&sweep.speeds)))
        .with("metrics", metrics.join(", "))
        .with("nonlinearities", treatment.join("; "))
        .with("bins", format!("{} Hz, {}-{max_hz} Hz", sweep.random.step_hz, sweep.random.step_hz))
}

fn parse_shard(s: Option<&str>) -> Result<(usize, usize), CliError> {
    let Some(s) = s else { return Ok((0, 1)) };
    let parsed =
        s.split_once('/').and_then(|(i, n)| Some((i.trim().parse::<usize>().ok()?, n.trim().parse::<usize>().ok()?)));
    match parsed {
        Some((i, n)) if n >= 1 && (1..=n).contains(&i) => Ok((i - 1, n)),
        _ => Err(bad(format!("--shard `{s}`: expected i/N with 1 <= i <= N"))),
    }
}

/// Runs `sweep`.
pub fn run_sweep(args: &SweepArgs) -> CliResult {
    if args.target.model.linkage() && args.target.linkage_reading != LinkageReading::Physical {
        return Err(bad(format!(
            "--linkage-reading {}: a sweep's cases use the physical linkage reading only; run the thesis reading case by case with `ride`, `frf` or `transient`",
            args.target.linkage_reading
        )));
    }
    let vehicle = args.target.load_vehicle()?;
    for t in &args.terrains {
        terrain(t, 1.0)?;
    }
    if let Some(v) = args.speeds.0.iter().find(|v| !(v.is_finite() && **v > 0.0)) {
        return Err(bad(format!("speeds must be positive, got {v} km/h")));
    }
    let (shard, shards) = parse_shard(args.shard.as_deref())?;
    super::ride::check_max_hz(args.max_hz)?;
    super::ride::check_bands(&args.bands, args.max_hz)?;
    let metric_bands: Vec<(f64, f64)> = args
        .metrics
        .iter()
        .filter(|m| matches!(m, Metric::Band { .. }))
        .filter_map(|m| m.band_hz(args.max_hz))
        .collect();
    super::ride::check_bands(&metric_bands, args.max_hz)?;
    let mut metrics = args.metrics.clone();
    metrics.extend(args.bands.iter().flat_map(|(lo, hi)| Metric::band(*lo, *hi)));
    let design = match args.lhs {
        Some(0) => return Err(bad("--lhs needs at least 1 sample")),
        Some(samples) => Design::LatinHypercube { samples, seed: args.seed },
        None => Design::Grid,
    };
    let sweep = Sweep {
        configurations: Vec::new(),
        vehicle: vehicle.clone(),
        model: args.target.model,
        variations: args.vary.clone(),
        design,
        terrains: args.terrains.clone(),
        speeds: args.speeds.0.clone(),
        metrics,
        random: RandomOptions { max_hz: args.max_hz, ..random_options(args.linearization, args.amplitude_m)? },
    };
    sweep.check_size(shards, rayon::current_num_threads(), args.output.force)?;
    warn_all(sweep.validate()?);
    let spec = sweep.fingerprint("sweep", crate::run_info::VERSION, &args.target.sets, LinkageReading::Physical)?;
    let run = sweep_run(RunInfo::for_model("sweep", &args.target, &vehicle.name), &sweep);
    let out = Output { path: &args.output.out, resume: args.output.resume.as_deref(), plain: args.output.plain_csv };
    run_and_write(&sweep, &spec, &run, (shard, shards), out)
}

/// Prints each of a sweep's warnings on stderr.
fn warn_all(warnings: Vec<String>) {
    for w in warnings {
        eprintln!("warning: {w}");
    }
}

/// Where a sweep writes: `--out`, `--resume`, `--plain-csv`.
struct Output<'a> {
    path: &'a std::path::Path,
    resume: Option<&'a std::path::Path>,
    plain: bool,
}

/// Runs shard `(i, n)` of `sweep` (fingerprint `spec`, what was run `run`) and writes its
/// result file (CSV: first line the case count, shard and fingerprint, second the run line,
/// last the end line; a plain CSV with them in its sidecar; or Parquet, with them in the
/// metadata). A CSV is streamed as the cases complete and can be completed after an
/// interruption with `--resume` (see [`crate::sweep_stream`]); a Parquet file is written at the
/// end.
fn run_and_write(
    sweep: &Sweep,
    spec: &str,
    run: &RunInfo,
    (shard, shards): (usize, usize),
    Output { path: out, resume, plain }: Output<'_>,
) -> CliResult {
    let parquet = out.extension().is_some_and(|e| e.eq_ignore_ascii_case("parquet"));
    if resume.is_some() && parquet {
        return Err(bad(format!(
            "--resume needs a CSV output: {} is written as Parquet at the end only, so an interrupted run keeps nothing to resume",
            out.display()
        )));
    }
    if plain && parquet {
        return Err(bad(format!("--plain-csv needs a CSV output, not {}", out.display())));
    }
    let format = FileFormat::for_output(out)?;
    let total = sweep.case_count()?;
    warn_all(sweep.check_fields_read()?);
    crate::warn::model_if_built(&sweep.vehicle, sweep.model);
    let mut names = vec!["case".to_string(), "configuration".to_string()];
    names.extend(sweep.variations.iter().map(|v| v.field.clone()));
    names.extend(["terrain".to_string(), "speed_kmh".to_string()]);
    names.extend(sweep.metrics.iter().map(|m| m.name().to_string()));
    names.push("error".into());
    let kinds = column_kinds(&names).ok_or_else(|| CliError::Failure(format!("unexpected sweep columns {names:?}")))?;
    let identity = Identity { cases: total, shards, shard: shard + 1, spec: spec.to_string() };
    let columns = names.into_iter().zip(kinds).collect::<Vec<(String, Kind)>>();
    // Refused before any work: an output that is an input, or not a regular file.
    if let Some(file) = resume {
        crate::inputs::register(file);
    }
    crate::inputs::check_file(out)?;
    crate::output::replaceable(out)?;
    if plain {
        crate::sweep_file::check_plain_output(out)?;
    }
    let mut form = crate::sweep_stream::CsvForm::new(identity.clone(), run.line(), columns.clone());
    let resumed = match resume {
        Some(file) => crate::sweep_stream::read_resume(file, &mut form, (0..total).filter(|i| i % shards == shard))?,
        None => crate::sweep_stream::Resumed::default(),
    };
    if let Some(file) = resume {
        eprintln!("resuming: {} completed cases kept from {}", resumed.rows, file.display());
    }
    let mine = (0..total).filter(|i| i % shards == shard).count();
    let to_row = |r: &trackride::study::sweep::CaseResult, at: usize| {
        let mut cells = vec![Cell::Index(r.case.index), Cell::Text(r.case.configuration.clone())];
        cells.extend(r.case.values.iter().map(|v| Cell::Number(*v)));
        cells.extend([Cell::Text(r.case.terrain.clone()), Cell::Number(r.case.speed_kmh)]);
        match &r.outcome {
            Ok(values) => {
                // A metric without a value (no peak in its window) is an empty cell.
                cells.extend(values.iter().map(|v| v.map_or(Cell::Empty, Cell::Number)));
                cells.push(Cell::Empty);
            }
            Err(e) => {
                cells.extend(sweep.metrics.iter().map(|_| Cell::Empty));
                cells.push(Cell::Text(e.to_string()));
            }
        }
        Row { at, cells }
    };
    let mut stream = match format {
        FileFormat::Csv | FileFormat::PlainCsv => Some(crate::sweep_stream::Stream::create(out, &form, &resumed)?),
        FileFormat::Parquet => None,
    };
    let bar = progress(mine as u64, "sweep");
    bar.inc(resumed.rows as u64);
    let started = std::time::Instant::now();
    let (mut count, mut failed) = (resumed.rows, resumed.failed);
    let mut rows = Vec::new();
    let mut error: Option<CliError> = None;
    sweep.run_in_order(shard, shards, resumed.rows, &mut |r| {
        // Lines: identity, run, header, then the rows.
        let row = to_row(&r, count + 4);
        failed += usize::from(r.outcome.is_err());
        count += 1;
        bar.inc(1);
        let written = match &mut stream {
            Some(stream) => form.row(row).and_then(|text| {
                stream.push(&text).map_err(|e| {
                    CliError::Failure(format!("cannot write {}: {e}; {}", stream.partial().display(), stream.note()))
                })
            }),
            None => {
                rows.push(row);
                Ok(())
            }
        };
        match written {
            Ok(()) => std::ops::ControlFlow::Continue(()),
            Err(e) => {
                error = Some(e);
                std::ops::ControlFlow::Break(())
            }
        }
    });
    bar.finish_and_clear();
    if let Some(e) = error {
        return Err(e);
    }
    let elapsed = started.elapsed().as_secs_f64();
    match stream {
        Some(stream) => stream.finish(out, plain)?,
        None => {
            let table = SweepTable { identity, columns, rows, source: FileFormat::Csv, run: Some(run.line()) };
            crate::sweep_file::write(out, &table, format)?;
        }
    }
    let ran = count - resumed.rows;
    crate::output::note(&format!(
        "{} of {total} cases (shard {}/{shards}) in {elapsed:.2} s ({:.1} cases/s), {failed} failed; written to {}\n",
        count,
        shard + 1,
        ran as f64 / elapsed.max(1e-9),
        out.display()
    ))
}

/// Options of `trackride sweep-study`.
#[derive(Debug, Clone, clap::Args)]
pub struct StudyArgs {
    /// Study file (see `studies/`).
    pub study: PathBuf,
    /// Run shard i of N (i from 1).
    #[arg(long)]
    pub shard: Option<String>,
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
    let (shard, shards) = parse_shard(args.shard.as_deref())?;
    sweep.check_size(shards, rayon::current_num_threads(), args.output.force)?;
    warn_all(sweep.validate().map_err(|e| bad(format!("{file}: {e}")))?);
    // The fingerprint covers what the study file and the files it names say, not their text:
    // the vehicle's description, the terrains' spectra, every option.
    let spec = sweep.fingerprint("sweep-study", crate::run_info::VERSION, &[], LinkageReading::Physical)?;
    let run = RunInfo {
        trackride: crate::run_info::VERSION,
        command: "sweep-study".into(),
        vehicle: sweep.vehicle.name.clone(),
        vehicle_source: crate::run_info::vehicle_source(&study.vehicle),
        model: Some(sweep.model.to_string()),
        linkage_reading: sweep.model.linkage().then(|| LinkageReading::Physical.to_string()),
        overrides: Vec::new(),
        settings: vec![("study".into(), format!("{file} ({})", study.name))],
    };
    let run = sweep_run(run, &sweep);
    let out = Output { path: &args.output.out, resume: args.output.resume.as_deref(), plain: args.output.plain_csv };
    run_and_write(&sweep, &spec, &run, (shard, shards), out)
}

/// Options of `trackride sweep-merge`.
#[derive(Debug, Clone, clap::Args)]
pub struct MergeArgs {
    /// Shard files written by `sweep --shard i/N`, CSV or Parquet (recognized by their content).
    #[arg(required = true)]
    pub files: Vec<PathBuf>,
    /// Merged file: CSV, or Parquet for a `.parquet` name (needs the `parquet` feature).
    #[arg(long)]
    pub out: PathBuf,
    /// Write OUT as a plain CSV (the header and the rows only) and the identity, run line and
    /// SHA-256 to the sidecar OUT.meta.json.
    #[arg(long)]
    pub plain_csv: bool,
}

/// Runs `sweep-merge`: joins shard files, checking that they belong to one sweep and that no
/// case is missing or duplicated.
pub fn run_merge(args: &MergeArgs) -> CliResult {
    let format = match FileFormat::for_output(&args.out)? {
        FileFormat::Parquet if args.plain_csv => {
            return Err(bad(format!("--plain-csv needs a CSV output, not {}", args.out.display())));
        }
        _ if args.plain_csv => {
            crate::sweep_file::check_plain_output(&args.out)?;
            FileFormat::PlainCsv
        }
        f => f,
    };
    let mut run: Option<String> = None;
    let mut spec: Option<(String, usize)> = None;
    let mut columns: Option<Vec<(String, Kind)>> = None;
    let mut rows: BTreeMap<usize, Row> = BTreeMap::new();
    for file in &args.files {
        let table = crate::sweep_file::read(file)?;
        let (fp, cases) = (table.identity.spec.clone(), table.identity.cases);
        match &spec {
            Some((f, c)) if *f != fp || *c != cases => {
                return Err(bad(format!("{}: belongs to another sweep (spec {fp}, {cases} cases)", file.display())));
            }
            _ => spec = Some((fp, cases)),
        }
        if columns.as_ref().is_some_and(|c| *c != table.columns) {
            return Err(bad(format!("{}: columns differ from the other files", file.display())));
        }
        columns = Some(table.columns);
        // The run line of the first file that has one (the shards' differ at most in how they
        // name the same files).
        run = run.or(table.run);
        let source = table.source;
        for row in table.rows {
            let Some(&Cell::Index(index)) = row.cells.first() else {
                return Err(bad(format!("{}: no case number", source.place(file, row.at))));
            };
            if index >= cases {
                return Err(bad(format!(
                    "{}: case {index} is beyond the sweep's {cases} cases",
                    source.place(file, row.at)
                )));
            }
            if rows.insert(index, row).is_some() {
                return Err(bad(format!("case {index} appears twice (again in {})", file.display())));
            }
        }
    }
    let (fp, cases) = spec.ok_or_else(|| bad("no input files"))?;
    let missing: Vec<usize> = (0..cases).filter(|i| !rows.contains_key(i)).collect();
    if !missing.is_empty() {
        let shown: Vec<String> = missing.iter().take(10).map(|i| i.to_string()).collect();
        return Err(bad(format!(
            "{} of {cases} cases are missing (e.g. {}): a shard file is absent",
            missing.len(),
            shown.join(", ")
        )));
    }
    let merged = SweepTable {
        identity: Identity { cases, shards: 1, shard: 1, spec: fp },
        columns: columns.unwrap_or_default(),
        rows: rows.into_values().collect(),
        source: FileFormat::Csv,
        run,
    };
    crate::sweep_file::write(&args.out, &merged, format)?;
    crate::output::note(&format!("merged {cases} cases from {} files into {}\n", args.files.len(), args.out.display()))
}

/// Options of `trackride ride-limit`.
#[derive(Debug, Clone, clap::Args)]
pub struct LimitArgs {
    /// Vehicle, model and overrides.
    #[command(flatten)]
    pub target: ModelArgs,
    /// Terrain name or CSV.
    #[arg(long)]
    pub terrain: String,
    /// Absorbed-power limit, W.
    #[arg(long, default_value_t = DEFAULT_LIMIT_W, allow_hyphen_values = true, value_parser = super::Number::positive("W"))]
    pub limit_w: f64,
    /// Band LO:HI (Hz) of the total absorbed power held against the limit.
    #[arg(long, default_value = "0.1:10", allow_hyphen_values = true, value_parser = super::ride::parse_band)]
    pub band: (f64, f64),
    /// Speeds of the sweep that brackets the crossings, km/h (a window over the limit narrower
    /// than their spacing can be missed).
    #[arg(long, default_value = DEFAULT_LIMIT_SPEEDS, allow_hyphen_values = true, value_parser = parse_grid)]
    pub speeds: Grid,
    /// Factors on the roughness coefficient (the ride-limited-speed curve against roughness).
    #[arg(long, default_value = "1", allow_hyphen_values = true, value_parser = parse_grid)]
    pub roughness_scales: Grid,
    /// Random-response linearization.
    #[arg(long, value_enum, default_value = "statistical")]
    pub linearization: LinearizationChoice,
    /// Input amplitude of `--linearization harmonic`, m [default: 0.0254].
    #[arg(long, allow_hyphen_values = true, value_parser = super::Number::positive("m"))]
    pub amplitude_m: Option<f64>,
    /// Output format.
    #[arg(long, value_enum, default_value = "table")]
    pub format: Format,
    /// Also plot (FILE.png or FILE.svg): with one roughness scale, total absorbed power
    /// against speed with the limit and each speed window over it; with several, the
    /// ride-limited speed against rms elevation, with the other window edges marked.
    #[arg(long)]
    pub plot: Option<PathBuf>,
}

/// The speed sweep of `ride-limit` by default, km/h (start:stop:step).
pub const DEFAULT_LIMIT_SPEEDS: &str = "2:60:2";

/// The speed windows of `limit` over the limit, km/h, as text: `from to to` each, `;` between
/// them; `<=` marks a window already open at the lowest speed of the sweep, `>=` one still open
/// at the highest; `-` for none.
pub fn windows_text(limit: &RideLimit) -> String {
    let one = |w: &LimitWindow| {
        let from = if w.from_lowest { format!("<={:.2}", w.from_kmh) } else { format!("{:.2}", w.from_kmh) };
        let to = if w.to_highest { format!(">={:.2}", w.to_kmh) } else { format!("{:.2}", w.to_kmh) };
        format!("{from} to {to}")
    };
    if limit.windows.is_empty() { "-".into() } else { limit.windows.iter().map(one).collect::<Vec<_>>().join("; ") }
}

/// One sentence on `limit` against `limit_w` (W): where the limit is first reached (or that it
/// is not reached up to the highest speed of the sweep, or already exceeded at its lowest), and
/// where the power falls back below it.
pub fn limit_note(limit: &RideLimit, limit_w: f64) -> String {
    // Sweep speeds as given (2, 60), not padded.
    let speed = |v: f64| format!("{v}");
    let highest = speed(limit.sweep.last().map_or(f64::NAN, |p| p.0));
    let Some(first) = limit.windows.first() else {
        return format!("{limit_w} W not reached up to {highest} km/h");
    };
    let start = if limit.above_at_lowest {
        format!("above {limit_w} W already at {} km/h", speed(first.from_kmh))
    } else {
        format!("reaches {limit_w} W at {:.2} km/h", first.from_kmh)
    };
    let gaps: Vec<String> =
        limit.windows.windows(2).map(|w| format!("{:.2} to {:.2}", w[0].to_kmh, w[1].from_kmh)).collect();
    let rest = if !gaps.is_empty() {
        format!(
            "above it in {} speed windows, back below it from {} km/h",
            limit.windows.len(),
            gaps.join(" and from ")
        )
    } else if first.to_highest {
        format!("above it up to {highest} km/h")
    } else {
        format!("back below it from {:.2} km/h up to {highest} km/h", first.to_kmh)
    };
    format!("{start}; {rest}")
}

/// Runs `ride-limit`.
pub fn run_limit(args: &LimitArgs) -> CliResult {
    if let Some(path) = &args.plot {
        crate::plot::file_kind(path)?;
    }
    let vehicle = args.target.load_vehicle()?;
    args.target.warn_frequency_domain(args.linearization != LinearizationChoice::Linear);
    let model = args.target.build(&vehicle)?;
    let spectrum = terrain(&args.terrain, 1.0)?;
    if !(args.limit_w.is_finite() && args.limit_w > 0.0) {
        return Err(bad(format!("--limit-w must be positive, got {} W", trackride::numbers::compact(args.limit_w))));
    }
    let options = random_options(args.linearization, args.amplitude_m)?;
    if args.band.0 < options.step_hz - 1e-9 || args.band.1 > options.max_hz + 1e-9 {
        let c = trackride::numbers::compact;
        return Err(bad(format!(
            "--band {}:{} lies outside the computed bins {}..{} Hz",
            c(args.band.0),
            c(args.band.1),
            c(options.step_hz),
            c(options.max_hz)
        )));
    }
    let mut speeds = args.speeds.0.clone();
    speeds.sort_by(f64::total_cmp);
    if speeds.is_empty() {
        return Err(bad("--speeds: give at least one speed"));
    }
    super::check_speeds("--speeds", &speeds)?;
    super::ride::check_coverage(&args.terrain, &spectrum, &speeds, &options)?;
    let curve = ride_limit_curve(
        &model,
        &spectrum,
        &options,
        &PowerLimit { limit_w: args.limit_w, band_hz: args.band },
        &speeds,
        &args.roughness_scales.0,
    )?;
    let run = RunInfo::for_model("ride-limit", &args.target, &vehicle.name)
        .with("terrain", &args.terrain)
        .with("roughness scales", args.roughness_scales.0.iter().map(|s| sig(*s, 3)).collect::<Vec<_>>().join(", "))
        .with("speeds", format!("{} km/h", args.speeds.0.iter().map(|v| sig(*v, 4)).collect::<Vec<_>>().join(", ")))
        .with("limit", format!("{} W, {}-{} Hz", args.limit_w, args.band.0, args.band.1))
        .with("nonlinearities", format!("{:?} linearization", args.linearization).to_lowercase());
    let printed = match args.format {
        Format::Json => {
            // Each point as the library writes it, with the sentence of the table's note and,
            // where the limit is never reached, the highest speed it is not reached up to.
            let points: Vec<serde_json::Value> = curve
                .iter()
                .map(|p| {
                    let mut v = serde_json::to_value(p).map_err(|e| CliError::Failure(e.to_string()))?;
                    let highest = p.limit.sweep.last().map(|s| s.0).filter(|_| p.limit.windows.is_empty());
                    v["not_reached_up_to_kmh"] = serde_json::json!(highest);
                    v["note"] = serde_json::json!(limit_note(&p.limit, args.limit_w));
                    Ok(v)
                })
                .collect::<Result<_, CliError>>()?;
            print(&json(
                &serde_json::json!({"run": run.json(), "vehicle": vehicle.name, "model": args.target.model.as_str(), "terrain": args.terrain, "limit_w": args.limit_w, "band_hz": args.band, "curve": points}),
            )?)
        }
        _ => {
            let mut t = TextTable::new(&[
                "roughness_scale",
                "rms_elevation_m",
                "ride_limited_speed_kmh",
                "windows_above_limit_kmh",
                "note",
            ]);
            for p in &curve {
                t.push(vec![
                    sig(p.scale, 3),
                    sig(p.rms_elevation_m, 4),
                    p.limit.speed_kmh.map_or("-".into(), |v| format!("{v:.2}")),
                    windows_text(&p.limit),
                    limit_note(&p.limit, args.limit_w),
                ]);
            }
            print(&table_with_run(args.format, &run, &t))
        }
    };
    printed?;
    // The plot after the table: a roughness range without any crossing still prints its table.
    match &args.plot {
        Some(path) => limit_chart(&curve, args, &vehicle.name)?.with_footer(run.line()).write(path),
        None => Ok(()),
    }
}

/// The `ride-limit` plot: for one roughness, the swept total absorbed power against speed, the
/// limit (dashed), every speed window over it (a segment on the limit line) and the first
/// crossing; for several, the ride-limited speed against rms elevation with the other window
/// edges as markers (roughnesses without a crossing inside the sweep left out: over the limit
/// already at its lowest speed, or below it at every speed).
fn limit_chart(curve: &[RoughnessPoint], args: &LimitArgs, vehicle: &str) -> Result<Chart, CliError> {
    let model = args.target.model.as_str();
    let band = format!("{}-{} Hz", args.band.0, args.band.1);
    let terrain = |p: &RoughnessPoint| {
        if p.scale == 1.0 { args.terrain.clone() } else { format!("{} × {}", args.terrain, p.scale) }
    };
    if let [point] = curve {
        let sweep = &point.limit.sweep;
        let speeds = || sweep.iter().map(|p| p.0);
        let (lo, hi) = (speeds().fold(f64::INFINITY, f64::min), speeds().fold(0.0_f64, f64::max));
        let mut series = vec![
            Series::line(format!("total absorbed power, {band}"), sweep.clone(), 0),
            Series::line(format!("limit {} W", args.limit_w), vec![(lo, args.limit_w), (hi, args.limit_w)], 1)
                .styled(Style::Dashed),
        ];
        // Each window over the limit as a segment on the limit line, its ends marked.
        for (k, w) in point.limit.windows.iter().enumerate() {
            let n = point.limit.windows.len();
            let label = if k == 0 {
                format!("at or above the limit ({n} speed window{})", if n == 1 { "" } else { "s" })
            } else {
                String::new()
            };
            let ends = vec![(w.from_kmh, args.limit_w), (w.to_kmh, args.limit_w)];
            series.push(Series::line(label, ends.clone(), 3));
            series.push(Series::line(String::new(), ends, 3).styled(Style::Markers));
        }
        if let Some(v) = point.limit.speed_kmh {
            series.push(
                Series::line(format!("ride-limited {v:.1} km/h"), vec![(v, args.limit_w)], 2).styled(Style::Markers),
            );
        }
        return Ok(Chart::new(
            format!("{vehicle}, Model {model}, {}: absorbed power against speed", terrain(point)),
            Axis::linear_from_zero("speed (km/h)"),
            Axis::linear_from_zero("total absorbed power (W)"),
            series,
        ));
    }
    let mut points: Vec<(f64, f64)> = curve
        .iter()
        .filter(|p| !p.limit.above_at_lowest)
        .filter_map(|p| Some((100.0 * p.rms_elevation_m, p.limit.speed_kmh?)))
        .collect();
    if points.is_empty() {
        return Err(bad(
            "--plot: no roughness scale has a ride-limited speed inside the speed sweep (see the table); widen --speeds or change --roughness-scales",
        ));
    }
    points.sort_by(|a, b| a.0.total_cmp(&b.0));
    let line = Series::line("ride-limited speed", points.clone(), 0);
    let mut series = vec![line, Series::line("computed points", points, 0).styled(Style::Markers)];
    // The other edges of the windows over the limit: where the power falls back below it, and
    // where it reaches it again.
    let edges = |pick: fn(&[LimitWindow]) -> Vec<f64>| -> Vec<(f64, f64)> {
        let mut e: Vec<(f64, f64)> = curve
            .iter()
            .filter(|p| !p.limit.above_at_lowest)
            .flat_map(|p| pick(&p.limit.windows).into_iter().map(move |v| (100.0 * p.rms_elevation_m, v)))
            .collect();
        e.sort_by(|a, b| a.0.total_cmp(&b.0));
        e
    };
    let below = edges(|ws| ws.iter().filter(|w| !w.to_highest).map(|w| w.to_kmh).collect());
    let again = edges(|ws| ws.iter().skip(1).map(|w| w.from_kmh).collect());
    if !below.is_empty() {
        series.push(Series::line("back below the limit", below, 1).styled(Style::Markers));
    }
    if !again.is_empty() {
        series.push(Series::line("over the limit again", again, 3).styled(Style::Markers));
    }
    Ok(Chart::new(
        format!("{vehicle}, Model {model}, scaled {}: ride-limited speed ({} W, {band})", args.terrain, args.limit_w),
        Axis::linear("rms elevation, 0.05-5 cycles/m (cm)"),
        Axis::linear_from_zero("ride-limited speed (km/h)"),
        series,
    ))
}

/// Options of `trackride monte-carlo`.
#[derive(Debug, Clone, clap::Args)]
pub struct MonteCarloArgs {
    /// Vehicle, model and overrides.
    #[command(flatten)]
    pub target: ModelArgs,
    /// Terrain name or CSV.
    #[arg(long)]
    pub terrain: String,
    /// Speed, km/h (0.01 <= V <= 1000).
    #[arg(long, default_value_t = 15.0, allow_hyphen_values = true, value_parser = super::Number::speed())]
    pub speed_kmh: f64,
    /// Length of the synthesized terrain, m.
    #[arg(long, default_value_t = 1500.0, allow_hyphen_values = true, value_parser = super::Number::positive("m"))]
    pub length: f64,
    /// Seed of the synthesis.
    #[arg(long, default_value_t = 1, allow_hyphen_values = true)]
    pub seed: u64,
    /// Output format.
    #[arg(long, value_enum, default_value = "table")]
    pub format: Format,
    /// Also plot (FILE.png or FILE.svg) the absorbed-power density at the driver's seat against
    /// frequency: the time domain's (Welch) beside the statistical frequency domain's.
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// Stop the time-domain run with an error after this many seconds of computing (default:
    /// no limit; a run that cannot finish stops anyway, see README "Run limits").
    #[arg(long, value_name = "SECONDS", allow_hyphen_values = true, value_parser = super::Number::positive("s"))]
    pub max_seconds: Option<f64>,
}

/// Runs `monte-carlo`: the frequency-domain absorbed power for both linearization readings
/// against the nonlinear time domain over a synthesized terrain.
pub fn run_monte_carlo(args: &MonteCarloArgs) -> CliResult {
    if let Some(path) = &args.plot {
        crate::plot::file_kind(path)?;
    }
    let vehicle = args.target.load_vehicle()?;
    let model = args.target.build(&vehicle)?;
    let spectrum = terrain(&args.terrain, 1.0)?;
    if !(args.speed_kmh.is_finite() && args.speed_kmh > 0.0 && args.length.is_finite() && args.length > 50.0) {
        return Err(bad("--speed-kmh must be positive and --length more than 50 m"));
    }
    if let Some(s) = args.max_seconds.filter(|s| !(s.is_finite() && *s > 0.0)) {
        return Err(bad(format!("--max-seconds must be positive, got {} s", trackride::numbers::compact(s))));
    }
    let limits = trackride::transient::integrate::Limits {
        max_wall_s: args.max_seconds,
        ..trackride::transient::integrate::Limits::default()
    };
    let options = MonteCarloOptions { length_m: args.length, seed: args.seed, limits, ..MonteCarloOptions::default() };
    let failure = CliError::from;
    // One time-domain run serves both readings (its element set does not depend on them).
    let base = random_options(LinearizationChoice::Statistical, None)?;
    super::ride::check_coverage(&args.terrain, &spectrum, &[args.speed_kmh], &base)?;
    // A bar on a terminal, periodic lines otherwise (see `RunProgress`).
    let mut shown = super::RunProgress::new("monte-carlo");
    let td = time_domain_power_monitored(&model, &spectrum, args.speed_kmh, &base, &options, &mut |p| shown.update(p));
    shown.finish();
    let td = td.map_err(failure)?;
    let run = RunInfo::for_model("monte-carlo", &args.target, &vehicle.name)
        .with("terrain", &args.terrain)
        .with("speed", format!("{} km/h", args.speed_kmh))
        .with("synthesized profile", format!("{} m, seed {}", args.length, args.seed))
        .with("time domain", "all nonlinearities, the frictions the linearization includes");
    let mut rows = Vec::new();
    for choice in [LinearizationChoice::Statistical, LinearizationChoice::Harmonic, LinearizationChoice::Thesis] {
        let o = random_options(choice, None)?;
        let fd = ride_quality(&model, &spectrum, args.speed_kmh, &o, &[(0.1, base.max_hz)]).map_err(failure)?;
        if let (Some(path), LinearizationChoice::Statistical) = (&args.plot, choice) {
            density_chart(&fd, &td, args, &vehicle.name, o.step_hz).with_footer(run.line()).write(path)?;
        }
        let r = MonteCarlo::combine(&fd, &td);
        rows.push((format!("{choice:?}").to_lowercase(), r));
    }
    match args.format {
        Format::Json => print(&json(
            &serde_json::json!({"run": run.json(), "vehicle": vehicle.name, "model": args.target.model.as_str(), "terrain": args.terrain, "speed_kmh": args.speed_kmh, "readings": rows.iter().map(|(k, r)| serde_json::json!({"linearization": k, "result": r})).collect::<Vec<_>>()}),
        )?),
        _ => {
            let mut t = TextTable::new(&[
                "linearization",
                "frequency_domain_w",
                "time_domain_w",
                "difference_pct",
                "time_domain_welch_w",
                "standard_error_pct",
                "simulated_s",
                "wk_frequency_m_s2",
                "wk_time_m_s2",
            ]);
            for (k, r) in &rows {
                t.push(vec![
                    k.clone(),
                    sig(r.frequency_domain_w, 4),
                    sig(r.time_domain_w, 4),
                    format!("{:+.1}", 100.0 * (r.frequency_domain_w - r.time_domain_w) / r.time_domain_w),
                    sig(r.time_domain_welch_w, 4),
                    format!("{:.1}", 100.0 * r.relative_standard_error),
                    format!("{:.0}", r.simulated_s),
                    sig(r.frequency_domain_wk_m_s2, 4),
                    sig(r.time_domain_wk_m_s2, 4),
                ]);
            }
            print(&table_with_run(args.format, &run, &t))
        }
    }
}

/// The `monte-carlo` plot: absorbed-power density against frequency, vertical and fore-aft,
/// from the time domain's Welch spectra (solid) and, drawn over them, the frequency domain's
/// bins (dashed, in other colours).
fn density_chart(fd: &RideQuality, td: &TimeDomainPower, args: &MonteCarloArgs, vehicle: &str, bin_hz: f64) -> Chart {
    let d = &td.density;
    let welch = |v: &[f64]| d.frequencies_hz.iter().copied().zip(v.iter().copied()).collect();
    let bins = |v: &[f64]| fd.frequencies_hz.iter().zip(v).map(|(f, w)| (*f, w / bin_hz)).collect();
    Chart::new(
        format!(
            "{vehicle}, Model {}, {} at {} km/h: where the power is",
            args.target.model.as_str(),
            args.terrain,
            args.speed_kmh
        ),
        Axis::linear("frequency (Hz)"),
        Axis::log("absorbed power density (W/Hz)"),
        vec![
            Series::line("vertical, time domain", welch(&d.vertical_w_per_hz), 0),
            Series::line("fore-aft, time domain", welch(&d.horizontal_w_per_hz), 1),
            Series::line("vertical, statistical", bins(&fd.vertical_contributions_w), 2).styled(Style::Dashed),
            Series::line("fore-aft, statistical", bins(&fd.horizontal_contributions_w), 3).styled(Style::Dashed),
        ],
    )
}

/// Options of `trackride terrain synth`.
#[derive(Debug, Clone, clap::Args)]
pub struct SynthArgs {
    /// Terrain name or CSV.
    pub terrain: String,
    /// Length, m.
    #[arg(long, default_value_t = 500.0, allow_hyphen_values = true, value_parser = super::Number::positive("m"))]
    pub length: f64,
    /// Point spacing, m.
    #[arg(long, default_value_t = 0.05, allow_hyphen_values = true, value_parser = super::Number::positive("m"))]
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
        crate::run_info::VERSION,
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
