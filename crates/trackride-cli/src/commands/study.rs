//! `trackride sweep`, `sweep-merge`, `ride-limit`, `monte-carlo`, `synth`: design studies
//! and the checks of the random-terrain chain.

use crate::commands::{Grid, ModelArgs, json, load_vehicle, parse_grid, progress};
use crate::fail::{CliError, CliResult};
use crate::output::{Format, TextTable, print, sig, write_atomic};
use crate::plot::{Axis, Chart, Series, Style};
use crate::sweep_file::{Cell, FileFormat, Identity, Kind, Row, SweepTable, column_kinds};
use std::collections::BTreeMap;
use std::path::PathBuf;
use trackride::frequency::linearize::LinearizationOptions;
use trackride::random::RandomOptions;
use trackride::ride::limit::{DEFAULT_LIMIT_W, LimitWindow, PowerLimit, RideLimit, RoughnessPoint, ride_limit_curve};
use trackride::ride::monte_carlo::{MonteCarlo, MonteCarloOptions, TimeDomainPower, time_domain_power};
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

/// Options of `trackride sweep`.
#[derive(Debug, Clone, clap::Args)]
pub struct SweepArgs {
    /// Vehicle, model and fixed overrides.
    #[command(flatten)]
    pub target: ModelArgs,
    /// A varied field FIELD=from:to:count (repeatable), e.g. `shock_absorbers[1].c1_ns_per_m=20000:60000:5`.
    #[arg(long = "vary", required = true)]
    pub vary: Vec<Variation>,
    /// Latin hypercube of this many points instead of the full grid.
    #[arg(long)]
    pub lhs: Option<usize>,
    /// Seed of the Latin hypercube.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Terrains (comma-separated built-in names).
    #[arg(long, value_delimiter = ',', default_value = "pasture")]
    pub terrains: Vec<String>,
    /// Speeds, km/h (start:stop:step or a list).
    #[arg(long, default_value = "15", value_parser = parse_grid)]
    pub speeds: Grid,
    /// Metrics (comma-separated): total_w, vertical_w, horizontal_w (absorbed power 0.1 Hz to
    /// --max-hz), total_10hz_w (0.1-10 Hz, the band of the 6 W criterion), iso_vertical_wk_m_s2,
    /// pitch_hz, bounce_hz, peak_driver_acc, driver_vdv (over the 20.32 cm semicircle),
    /// bounce_peak_low, pitch_peak_low, bounce_peak_high (linearized transmissibility).
    #[arg(long, value_delimiter = ',', default_value = "total_w,vertical_w")]
    pub metrics: Vec<Metric>,
    /// Highest frequency bin of the ride metrics, Hz (bins of 0.1 Hz from 0.1 Hz): total_w,
    /// vertical_w, horizontal_w and iso_vertical_wk_m_s2 cover 0.1 Hz to it.
    #[arg(long, default_value_t = 20.0)]
    pub max_hz: f64,
    /// Absorbed-power band LO:HI in Hz (bin centres, repeatable), e.g. `--band 4:8`: adds the
    /// columns vertical_LO_HIhz_w, horizontal_LO_HIhz_w and total_LO_HIhz_w after the metrics,
    /// as `ride --band` does.
    #[arg(long = "band", value_name = "LO:HI", value_parser = super::ride::parse_band)]
    pub bands: Vec<(f64, f64)>,
    /// Random-response linearization of the ride metrics.
    #[arg(long, value_enum, default_value = "statistical")]
    pub linearization: LinearizationChoice,
    /// Input amplitude of `--linearization harmonic`, m [default: 0.0254].
    #[arg(long)]
    pub amplitude_m: Option<f64>,
    /// Run shard i of N (i from 1), e.g. `--shard 2/8`, for a cluster job array.
    #[arg(long)]
    pub shard: Option<String>,
    /// Output file: CSV, or Parquet for a `.parquet` name (needs the `parquet` feature).
    #[arg(long)]
    pub out: PathBuf,
}

/// FNV-1a hash of the sweep definition, so that shards of different sweeps are not merged.
fn fingerprint(text: &str) -> String {
    let mut h: u64 = 0xcbf29ce484222325;
    for b in text.bytes() {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x100000001b3);
    }
    format!("{h:016x}")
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
    let vehicle = load_vehicle(&args.target.vehicle, &args.target.sets)?;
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
    let spec = format!(
        "{} {} {:?} {:?} {:?} {:?} {:?} {:?} {:?}",
        vehicle.name,
        args.target.model,
        args.target.sets,
        sweep.variations,
        design,
        sweep.terrains,
        sweep.speeds,
        sweep.metrics,
        sweep.random
    );
    run_and_write(&sweep, &spec, (shard, shards), &args.out)
}

/// Counts the cases without building them; refuses more than a million.
fn case_count(sweep: &Sweep) -> Result<usize, CliError> {
    let points = match sweep.design {
        Design::Grid => sweep.variations.iter().try_fold(1usize, |n, v| n.checked_mul(v.count)),
        Design::LatinHypercube { samples, .. } => Some(samples),
    };
    points
        .and_then(|p| p.checked_mul(sweep.configurations.len().max(1)))
        .and_then(|p| p.checked_mul(sweep.terrains.len().max(1)))
        .and_then(|p| p.checked_mul(sweep.speeds.len()))
        .filter(|n| *n <= 1_000_000)
        .ok_or_else(|| bad("the sweep has more than a million cases; reduce it or run it as several sweeps"))
}

/// Runs shard `(i, n)` of `sweep` and writes its result file (CSV, first line: case count and
/// fingerprint; or Parquet, with them in the metadata).
fn run_and_write(sweep: &Sweep, spec: &str, (shard, shards): (usize, usize), out: &std::path::Path) -> CliResult {
    let format = FileFormat::for_output(out)?;
    let total = case_count(sweep)?;
    crate::warn::model_if_built(&sweep.vehicle, sweep.model);
    let mine = (0..total).filter(|i| i % shards == shard).count();
    let bar = progress(mine as u64, "sweep");
    let started = std::time::Instant::now();
    let results = sweep.run(shard, shards, &|| bar.inc(1));
    bar.finish_and_clear();
    let elapsed = started.elapsed().as_secs_f64();
    let mut names = vec!["case".to_string(), "configuration".to_string()];
    names.extend(sweep.variations.iter().map(|v| v.field.clone()));
    names.extend(["terrain".to_string(), "speed_kmh".to_string()]);
    names.extend(sweep.metrics.iter().map(|m| m.name().to_string()));
    names.push("error".into());
    let kinds = column_kinds(&names).ok_or_else(|| CliError::Failure(format!("unexpected sweep columns {names:?}")))?;
    let mut rows = Vec::with_capacity(results.len());
    for r in &results {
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
                cells.push(Cell::Text(e.clone()));
            }
        }
        rows.push(Row { at: rows.len() + 3, cells });
    }
    let table = SweepTable {
        identity: Identity { cases: total, shards, shard: shard + 1, spec: fingerprint(spec) },
        columns: names.into_iter().zip(kinds).collect::<Vec<(String, Kind)>>(),
        rows,
        source: FileFormat::Csv,
    };
    crate::sweep_file::write(out, &table, format)?;
    let failed = results.iter().filter(|r| r.outcome.is_err()).count();
    print(&format!(
        "{} of {total} cases (shard {}/{shards}) in {elapsed:.2} s ({:.1} cases/s), {failed} failed; written to {}\n",
        results.len(),
        shard + 1,
        results.len() as f64 / elapsed.max(1e-9),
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
    /// Output file: CSV, or Parquet for a `.parquet` name (needs the `parquet` feature).
    #[arg(long)]
    pub out: PathBuf,
}

/// Runs `sweep-study`: a sweep defined by a study file.
pub fn run_study(args: &StudyArgs) -> CliResult {
    let file = args.study.display().to_string();
    let text = std::fs::read_to_string(&args.study).map_err(|e| bad(format!("cannot read study file {file}: {e}")))?;
    let study = trackride::study::definition::StudyFile::from_toml_str(&text, &file).map_err(bad)?;
    let sweep = study.sweep().map_err(|e| bad(format!("{file}: {e}")))?;
    crate::warn::vehicle(&sweep.vehicle);
    run_and_write(&sweep, &text, parse_shard(args.shard.as_deref())?, &args.out)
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
}

/// Runs `sweep-merge`: joins shard files, checking that they belong to one sweep and that no
/// case is missing or duplicated.
pub fn run_merge(args: &MergeArgs) -> CliResult {
    let format = FileFormat::for_output(&args.out)?;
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
    };
    crate::sweep_file::write(&args.out, &merged, format)?;
    print(&format!("merged {cases} cases from {} files into {}\n", args.files.len(), args.out.display()))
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
    #[arg(long, default_value_t = DEFAULT_LIMIT_W)]
    pub limit_w: f64,
    /// Band LO:HI (Hz) of the total absorbed power held against the limit.
    #[arg(long, default_value = "0.1:10", value_parser = super::ride::parse_band)]
    pub band: (f64, f64),
    /// Speeds of the sweep that brackets the crossings, km/h (a window over the limit narrower
    /// than their spacing can be missed).
    #[arg(long, default_value = DEFAULT_LIMIT_SPEEDS, value_parser = parse_grid)]
    pub speeds: Grid,
    /// Factors on the roughness coefficient (the ride-limited-speed curve against roughness).
    #[arg(long, default_value = "1", value_parser = parse_grid)]
    pub roughness_scales: Grid,
    /// Random-response linearization.
    #[arg(long, value_enum, default_value = "statistical")]
    pub linearization: LinearizationChoice,
    /// Input amplitude of `--linearization harmonic`, m [default: 0.0254].
    #[arg(long)]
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
    let vehicle = load_vehicle(&args.target.vehicle, &args.target.sets)?;
    let model = crate::warn::build_model(&vehicle, args.target.model)?;
    let spectrum = terrain(&args.terrain, 1.0)?;
    if !(args.limit_w.is_finite() && args.limit_w > 0.0) {
        return Err(bad(format!("--limit-w must be positive, got {}", args.limit_w)));
    }
    let options = random_options(args.linearization, args.amplitude_m)?;
    if args.band.0 < options.step_hz - 1e-9 || args.band.1 > options.max_hz + 1e-9 {
        return Err(bad(format!(
            "--band {}:{} lies outside the computed bins {}..{} Hz",
            args.band.0, args.band.1, options.step_hz, options.max_hz
        )));
    }
    let mut speeds = args.speeds.0.clone();
    speeds.sort_by(f64::total_cmp);
    if speeds.first().is_none_or(|v| *v <= 0.0) {
        return Err(bad("speeds must be positive"));
    }
    let curve = ride_limit_curve(
        &model,
        &spectrum,
        &options,
        &PowerLimit { limit_w: args.limit_w, band_hz: args.band },
        &speeds,
        &args.roughness_scales.0,
    )
    .map_err(|e| bad(e.to_string()))?;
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
                &serde_json::json!({"vehicle": vehicle.name, "model": args.target.model.as_str(), "terrain": args.terrain, "limit_w": args.limit_w, "band_hz": args.band, "curve": points}),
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
            print(&if args.format == Format::Csv { t.to_csv() } else { t.to_text() })
        }
    };
    printed?;
    // The plot after the table: a roughness range without any crossing still prints its table.
    match &args.plot {
        Some(path) => limit_chart(&curve, args, &vehicle.name)?.write(path),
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
    /// Speed, km/h.
    #[arg(long, default_value_t = 15.0)]
    pub speed_kmh: f64,
    /// Length of the synthesized terrain, m.
    #[arg(long, default_value_t = 1500.0)]
    pub length: f64,
    /// Seed of the synthesis.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Output format.
    #[arg(long, value_enum, default_value = "table")]
    pub format: Format,
    /// Also plot (FILE.png or FILE.svg) the absorbed-power density at the driver's seat against
    /// frequency: the time domain's (Welch) beside the statistical frequency domain's.
    #[arg(long)]
    pub plot: Option<PathBuf>,
}

/// Runs `monte-carlo`: the frequency-domain absorbed power for both linearization readings
/// against the nonlinear time domain over a synthesized terrain.
pub fn run_monte_carlo(args: &MonteCarloArgs) -> CliResult {
    if let Some(path) = &args.plot {
        crate::plot::file_kind(path)?;
    }
    let vehicle = load_vehicle(&args.target.vehicle, &args.target.sets)?;
    let model = crate::warn::build_model(&vehicle, args.target.model)?;
    let spectrum = terrain(&args.terrain, 1.0)?;
    if !(args.speed_kmh.is_finite() && args.speed_kmh > 0.0 && args.length.is_finite() && args.length > 50.0) {
        return Err(bad("--speed-kmh must be positive and --length more than 50 m"));
    }
    let options = MonteCarloOptions { length_m: args.length, seed: args.seed, ..MonteCarloOptions::default() };
    let failure = |e: trackride::ride::quality::QualityError| CliError::Failure(e.to_string());
    // One time-domain run serves both readings (its element set does not depend on them).
    let base = random_options(LinearizationChoice::Statistical, None)?;
    let td = time_domain_power(&model, &spectrum, args.speed_kmh, &base, &options).map_err(failure)?;
    let mut rows = Vec::new();
    for choice in [LinearizationChoice::Statistical, LinearizationChoice::Harmonic, LinearizationChoice::Thesis] {
        let o = random_options(choice, None)?;
        let fd = ride_quality(&model, &spectrum, args.speed_kmh, &o, &[(0.1, base.max_hz)]).map_err(failure)?;
        if let (Some(path), LinearizationChoice::Statistical) = (&args.plot, choice) {
            density_chart(&fd, &td, args, &vehicle.name, o.step_hz).write(path)?;
        }
        let r = MonteCarlo::combine(&fd, &td);
        rows.push((format!("{choice:?}").to_lowercase(), r));
    }
    match args.format {
        Format::Json => print(&json(
            &serde_json::json!({"vehicle": vehicle.name, "model": args.target.model.as_str(), "terrain": args.terrain, "speed_kmh": args.speed_kmh, "readings": rows.iter().map(|(k, r)| serde_json::json!({"linearization": k, "result": r})).collect::<Vec<_>>()}),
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
            print(&if args.format == Format::Csv { t.to_csv() } else { t.to_text() })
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
    #[arg(long, default_value_t = 500.0)]
    pub length: f64,
    /// Point spacing, m.
    #[arg(long, default_value_t = 0.05)]
    pub spacing: f64,
    /// Seed.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Spatial band kept, cycles/m, `low:high` (default: the spectrum over the FFT's range).
    #[arg(long)]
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
        "# synthesized from {} (seed {}), variance {:.6e} m^2\ndistance_m,height_m\n",
        args.terrain, args.seed, s.variance
    );
    for (x, h) in &s.points {
        text.push_str(&format!("{x:.4},{h:.6e}\n"));
    }
    write_atomic(&args.out, &text)?;
    print(&format!("{} points, rms {:.4} m, written to {}\n", s.points.len(), s.variance.sqrt(), args.out.display()))
}
