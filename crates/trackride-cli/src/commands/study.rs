//! `trackride sweep`, `sweep-merge`, `ride-limit`, `monte-carlo`, `synth`: design studies
//! and the checks of the random-terrain chain.

use crate::commands::{Grid, ModelArgs, json, parse_grid};
use crate::fail::{CliError, CliResult};
use crate::output::{Format, TextTable, print, sig, table_with_run, write_atomic};
use crate::sweep_file::{Cell, FileFormat, Identity, Kind, Row, SweepTable};
use std::collections::BTreeMap;
use std::path::PathBuf;
use trackride::frequency::linearize::LinearizationOptions;
use trackride::model::LinkageReading;
use trackride::random_response::RandomOptions;
use trackride::ride::limit::{DEFAULT_LIMIT_W, PowerLimit, ride_limit_curve};
use trackride::ride::monte_carlo::{MonteCarlo, MonteCarloOptions, time_domain_power_monitored};
use trackride::ride::quality::ride_quality;
use trackride::study::sweep::{Design, Metric, Sweep, Variation};
use trackride::terrain::synthesis::{SynthesisOptions, synthesize};
use trackride_report::run_info::RunInfo;
use trackride_report::sweep_writer::{SweepOutput, SweepWriter};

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
    let spec =
        sweep.fingerprint("sweep", trackride_report::run_info::VERSION, &args.target.sets, LinkageReading::Physical)?;
    let run = args.target.run_info("sweep", &vehicle.name).with_sweep(&sweep);
    run_and_write(&sweep, &spec, &run, (shard, shards), &args.output)
}

/// Prints each of a sweep's warnings on stderr.
fn warn_all(warnings: Vec<String>) {
    for w in warnings {
        eprintln!("warning: {w}");
    }
}

/// Runs shard `(i, n)` of `sweep` (fingerprint `spec`, what was run `run`) into its result file
/// (see [`trackride_report::sweep_writer`]), after warning of fields no case reads.
fn run_and_write(sweep: &Sweep, spec: &str, run: &RunInfo, shard: (usize, usize), out: &SweepOutputArgs) -> CliResult {
    warn_all(sweep.check_fields_read()?);
    crate::warn::model_if_built(&sweep.vehicle, sweep.model);
    let output = SweepOutput { path: out.out.clone(), resume: out.resume.clone(), plain: out.plain_csv };
    let writer = SweepWriter::prepare(sweep, spec, run.line(), shard, output)?;
    if let Some(file) = &out.resume {
        eprintln!("resuming: {} completed cases kept from {}", writer.resumed_cases(), file.display());
    }
    let done = writer.run()?;
    crate::output::note(&format!(
        "{} of {} cases (shard {}/{}) in {:.2} s ({:.1} cases/s), {} failed; written to {}\n",
        done.cases,
        done.total,
        shard.0 + 1,
        shard.1,
        done.elapsed_s,
        done.ran as f64 / done.elapsed_s.max(1e-9),
        done.failed,
        out.out.display()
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
    let spec = sweep.fingerprint("sweep-study", trackride_report::run_info::VERSION, &[], LinkageReading::Physical)?;
    let model = (sweep.model, LinkageReading::Physical);
    let run = RunInfo::for_model("sweep-study", &study.vehicle, &sweep.vehicle.name, model, &[])
        .with("study", format!("{file} ({})", study.name))
        .with_sweep(&sweep);
    run_and_write(&sweep, &spec, &run, (shard, shards), &args.output)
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
    #[arg(long, default_value = trackride::ride::limit::DEFAULT_SPEEDS_KMH, allow_hyphen_values = true, value_parser = parse_grid)]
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

/// The names a figure's title gives.
fn labels<'a>(model: &'a str, terrain: &'a str, vehicle: &'a str) -> trackride_report::charts::Labels<'a> {
    trackride_report::charts::Labels { vehicle, model, terrain }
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
    let run = args
        .target
        .run_info("ride-limit", &vehicle.name)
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
                    v["note"] = serde_json::json!(p.limit.note(args.limit_w));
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
                    p.limit.windows_text(),
                    p.limit.note(args.limit_w),
                ]);
            }
            print(&table_with_run(args.format, &run, &t))
        }
    };
    printed?;
    // The plot after the table: a roughness range without any crossing still prints its table.
    match &args.plot {
        Some(path) => Ok(trackride_report::charts::limit_chart(
            &curve,
            &labels(args.target.model.as_str(), &args.terrain, &vehicle.name),
            args.band,
            args.limit_w,
        )?
        .with_footer(run.line())
        .write(path)?),
        None => Ok(()),
    }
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
    let mut shown = trackride_report::progress::RunProgress::new("monte-carlo");
    let td = time_domain_power_monitored(&model, &spectrum, args.speed_kmh, &base, &options, &mut |p| shown.update(p));
    shown.finish();
    let td = td.map_err(failure)?;
    let run = args
        .target
        .run_info("monte-carlo", &vehicle.name)
        .with("terrain", &args.terrain)
        .with("speed", format!("{} km/h", args.speed_kmh))
        .with("synthesized profile", format!("{} m, seed {}", args.length, args.seed))
        .with("time domain", "all nonlinearities, the frictions the linearization includes");
    let mut rows = Vec::new();
    for choice in [LinearizationChoice::Statistical, LinearizationChoice::Harmonic, LinearizationChoice::Thesis] {
        let o = random_options(choice, None)?;
        let fd = ride_quality(&model, &spectrum, args.speed_kmh, &o, &[(0.1, base.max_hz)]).map_err(failure)?;
        if let (Some(path), LinearizationChoice::Statistical) = (&args.plot, choice) {
            trackride_report::charts::density_chart(
                &fd,
                &td,
                &labels(args.target.model.as_str(), &args.terrain, &vehicle.name),
                args.speed_kmh,
                o.step_hz,
            )
            .with_footer(run.line())
            .write(path)?;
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
