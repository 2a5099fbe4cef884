//! `trackride transient`: nonlinear time-domain run over an obstacle or a profile.

use super::laws::LawArgs;
use crate::commands::{ModelArgs, Number, RunProgress, json};
use crate::fail::{CliError, CliResult};
use crate::output::{TextTable, print, sig, write_atomic};
use crate::plot::{Axis, Chart, Series};
use crate::run_info::RunInfo;
use std::path::PathBuf;
use trackride::model::RideModel;
use trackride::model::forces::Contact;
use trackride::ride::record::{AxisEvaluation, SeatEvaluation, evaluate_seat};
use trackride::terrain::{Profile, Terrain};
use trackride::transient::crossing::{LEAD_IN_M, crossing_duration};
use trackride::transient::excitation::Excitation;
use trackride::transient::integrate::Limits;
use trackride::transient::integrate::Method;
use trackride::transient::stiffness::{count, short};
use trackride::transient::{MAX_SAMPLES, TransientOptions, TransientResult, channel_names, simulate_monitored};

/// `--obstacle`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum ObstacleKind {
    /// Semicircle of radius = height (eq 4.22).
    Semicircle,
    /// Block of height and length (eq 4.30).
    Block,
}

/// `transient --format`: which of the two files to write.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum RecordFiles {
    /// The channels, `transient.csv`.
    Csv,
    /// The summary, `summary.json`.
    Json,
}

/// `--integrator`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum IntegratorKind {
    /// Fixed-step classical Runge–Kutta (the thesis's method), step --dt.
    Rk4,
    /// Dormand–Prince 5(4) with error control (--rtol) and kink location.
    Adaptive,
}

/// Options of `trackride transient`.
#[derive(clap::Args)]
pub struct Args {
    /// Vehicle, model and overrides.
    #[command(flatten)]
    pub target: ModelArgs,
    /// Discrete obstacle (needs --height; a block also --length).
    #[arg(long, value_enum, conflicts_with = "profile")]
    pub obstacle: Option<ObstacleKind>,
    /// Obstacle height, m.
    #[arg(long, allow_hyphen_values = true, value_parser = Number::positive("m"))]
    pub height: Option<f64>,
    /// Block length along the path, m.
    #[arg(long, allow_hyphen_values = true, value_parser = Number::positive("m"))]
    pub length: Option<f64>,
    /// Terrain profile CSV (distance_m,height_m), instead of an obstacle.
    #[arg(long)]
    pub profile: Option<PathBuf>,
    /// Vehicle speed, km/h (0.01 <= V <= 1000).
    #[arg(long, allow_hyphen_values = true, value_parser = Number::speed())]
    pub speed_kmh: f64,
    /// Simulated time, s (default: until the vehicle has crossed the terrain, plus 3 s).
    #[arg(long, allow_hyphen_values = true, value_parser = Number::positive("s"))]
    pub duration: Option<f64>,
    /// Integrator.
    #[arg(long, value_enum, default_value = "adaptive")]
    pub integrator: IntegratorKind,
    /// RK4 step, s.
    #[arg(long, default_value_t = 1e-4, allow_hyphen_values = true, value_parser = Number::positive("s"))]
    pub dt: f64,
    /// Adaptive relative tolerance.
    #[arg(long, default_value_t = 1e-6, allow_hyphen_values = true, value_parser = Number::positive(""))]
    pub rtol: f64,
    /// Adaptive absolute tolerance (m, rad, m/s, rad/s).
    #[arg(long, default_value_t = 1e-9, allow_hyphen_values = true, value_parser = Number::positive(""))]
    pub atol: f64,
    /// Interval of the recorded samples, s.
    #[arg(long, default_value_t = 1e-3, allow_hyphen_values = true, value_parser = Number::positive("s"))]
    pub output_interval: f64,
    /// Channels to write to the CSV (comma-separated names; default all).
    #[arg(long, value_delimiter = ',')]
    pub channels: Vec<String>,
    /// Nonlinearities.
    #[command(flatten)]
    pub laws: LawArgs,
    /// Directory for `transient.csv` and `summary.json`.
    #[arg(long)]
    pub out: PathBuf,
    /// Which file to write: csv (the channels, `transient.csv`) or json (the summary,
    /// `summary.json`); both if not given. (The key table is always printed.)
    #[arg(long, value_enum)]
    pub format: Option<RecordFiles>,
    /// Also draw the driver's vertical and the hull c.g. bounce accelerations against time to FILE.png or FILE.svg (800×500).
    #[arg(long, value_name = "FILE")]
    pub plot: Option<PathBuf>,
    /// Stop the integration with an error after this many seconds of computing (default: no
    /// limit; a run that cannot finish stops anyway, see README "Run limits").
    #[arg(long, value_name = "SECONDS", allow_hyphen_values = true, value_parser = Number::positive("s"))]
    pub max_seconds: Option<f64>,
    /// Allow a record of more than 1,000,000 samples per channel (up to 5,000,000).
    #[arg(long)]
    pub force: bool,
}

/// Most samples per channel `transient` records without `--force` (1000 s at the default 1 ms:
/// about 0.5 GB in memory and 1 GB of CSV for every channel of Model IV).
pub const RECORD_SAMPLES_WITHOUT_FORCE: f64 = 1e6;

/// Refuses a record beyond [`RECORD_SAMPLES_WITHOUT_FORCE`] samples (unless `force`) or the
/// library's [`MAX_SAMPLES`], naming what makes it long: the duration (given, or the crossing
/// time at the speed) and the output interval.
fn check_record(args: &Args, model: &RideModel, terrain: &Terrain, channels: usize, duration_s: f64) -> CliResult {
    let samples = duration_s / args.output_interval;
    let cap = if args.force { MAX_SAMPLES } else { RECORD_SAMPLES_WITHOUT_FORCE };
    if samples <= cap {
        return Ok(());
    }
    let written = if args.channels.is_empty() { channels } else { args.channels.len() };
    let cause = match args.duration {
        Some(_) => format!("the duration is --duration {} s", short(duration_s)),
        None => {
            let points = model.contact_points();
            let front = points.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            let rear = points.iter().copied().fold(f64::INFINITY, f64::min);
            format!(
                "the duration {} s is the crossing time (1 m lead-in + {} m between the foremost and rearmost contact points + {} m of terrain{}) / {} m/s (--speed-kmh {}) + 3 s to settle",
                short(duration_s),
                short(front - rear),
                short(terrain.end() - terrain.start()),
                args.profile.as_ref().map_or(String::new(), |p| format!(", the length of {}", p.display())),
                short(args.speed_kmh / 3.6),
                args.speed_kmh
            )
        }
    };
    let remedy = match args.duration {
        Some(_) => "set a shorter --duration or a longer --output-interval",
        None => "raise --speed-kmh, shorten the terrain, set a shorter --duration or a longer --output-interval",
    };
    let allowed = if args.force {
        format!("more than the {} a record may hold", count(MAX_SAMPLES as usize))
    } else {
        format!(
            "more than the {} allowed without --force (which allows {})",
            count(RECORD_SAMPLES_WITHOUT_FORCE as usize),
            count(MAX_SAMPLES as usize)
        )
    };
    Err(bad(format!(
        "the record would hold {} samples per channel ({written} channels: about {} GB in memory and {} GB of CSV), {allowed}: {cause}, sampled every {} s (--output-interval); {remedy}",
        short(samples),
        short(samples * channels as f64 * 8.0 / 1e9),
        short(samples * (written + 1) as f64 * 16.0 / 1e9),
        short(args.output_interval)
    )))
}

fn bad(message: impl Into<String>) -> CliError {
    CliError::BadInput(message.into())
}

fn terrain(args: &Args) -> Result<Terrain, CliError> {
    let positive = |name: &str, v: Option<f64>| match v {
        Some(x) if x.is_finite() && x > 0.0 => Ok(x),
        Some(x) => Err(bad(format!("--{name} must be positive, got {} m", trackride::numbers::compact(x)))),
        None => Err(bad(format!("--{name} is required for this obstacle"))),
    };
    match (args.obstacle, &args.profile) {
        (Some(ObstacleKind::Semicircle), _) => Ok(Terrain::Semicircle { height_m: positive("height", args.height)? }),
        (Some(ObstacleKind::Block), _) => Ok(Terrain::Block {
            height_m: positive("height", args.height)?,
            length_m: positive("length", args.length)?,
        }),
        (None, Some(path)) => {
            crate::inputs::register(path);
            Profile::from_file(path).map(Terrain::Profile).map_err(|e| bad(e.to_string()))
        }
        (None, None) => {
            Err(bad("give --obstacle semicircle|block with --height (and --length), or --profile FILE.csv"))
        }
    }
}

/// Runs `transient`.
pub fn run(args: &Args) -> CliResult {
    let vehicle = args.target.load_vehicle()?;
    let model = args.target.build(&vehicle)?;
    let terrain = terrain(args)?;
    if let Some(path) = &args.plot {
        crate::plot::file_kind(path)?;
    }
    // Written in a temporary directory, swapped in complete (see `crate::output_dir`).
    let out = crate::output_dir::OutputDir::begin(&args.out)?;
    let speed = args.speed_kmh / 3.6;
    if !(speed.is_finite() && speed > 0.0) {
        return Err(bad(format!(
            "--speed-kmh must be positive, got {} km/h",
            trackride::numbers::compact(args.speed_kmh)
        )));
    }
    let laws = args.laws.laws(Contact::Unilateral).map_err(bad)?;
    if let Some(s) = args.max_seconds.filter(|s| !(s.is_finite() && *s > 0.0)) {
        return Err(bad(format!("--max-seconds must be positive, got {} s", trackride::numbers::compact(s))));
    }
    let method = match args.integrator {
        IntegratorKind::Rk4 => Method::Rk4 { dt: args.dt },
        IntegratorKind::Adaptive => Method::Adaptive { rtol: args.rtol, atol: args.atol, max_step: 0.01, events: true },
    };
    let duration_s = args.duration.unwrap_or_else(|| crossing_duration(&model, &terrain, speed, 3.0));
    let options = TransientOptions {
        duration_s,
        method,
        output_interval_s: args.output_interval,
        laws,
        limits: Limits { max_wall_s: args.max_seconds, ..Limits::default() },
        ..TransientOptions::default()
    };
    let known = channel_names(&model, options.record);
    if let Some(name) = args.channels.iter().find(|n| !known.contains(n)) {
        return Err(bad(format!("--channels: unknown channel `{name}`; channels are: {}", known.join(", "))));
    }
    if args.output_interval.is_finite() && args.output_interval > 0.0 && duration_s.is_finite() {
        check_record(args, &model, &terrain, known.len(), duration_s)?;
    }
    let run = run_info(args, &vehicle.name, &options);
    let excitation = Excitation::drive(terrain, speed, &model.contact_points(), LEAD_IN_M);
    // A bar on a terminal, periodic lines otherwise (see `RunProgress`).
    let mut shown = RunProgress::new("transient");
    let initial = vec![0.0; 2 * model.dof()];
    let result = simulate_monitored(&model, &excitation, &options, &initial, &mut |p| shown.update(p));
    shown.finish();
    let result = result.map_err(CliError::from)?;
    if args.format != Some(RecordFiles::Json) {
        write_atomic(
            &out.path().join("transient.csv"),
            &(run.csv_comment() + &channels_csv(&result, &args.channels)?),
        )?;
    }
    let seat = seat_evaluation(&result, args.output_interval);
    let summary = serde_json::json!({
        "run": run.json(),
        "vehicle": vehicle.name,
        "model": args.target.model.as_str(),
        "speed_kmh": args.speed_kmh,
        "options": options,
        "integrator_stats": result.stats,
        "channels": result.summary(),
        "driver_seat": match &seat { Ok(e) => serde_json::json!(e), Err(reason) => serde_json::json!({"unavailable": reason}) },
    });
    if args.format != Some(RecordFiles::Csv) {
        write_atomic(&out.path().join("summary.json"), &json(&summary)?)?;
    }
    out.commit()?;
    if let Some(path) = &args.plot {
        let title = format!("{} Model {}, {} km/h", vehicle.name, args.target.model, args.speed_kmh);
        acceleration_chart(&title, &result).with_footer(run.line()).write(path)?;
    }
    print(&format!("{}\n{}{}", run.line(), key_table(&result).to_text(), seat_text(&seat)))
}

/// What the run was: the excitation (obstacle or profile), speed, force laws and integrator.
fn run_info(args: &Args, vehicle: &str, options: &TransientOptions) -> RunInfo {
    let excitation = match (args.obstacle, &args.profile) {
        (Some(ObstacleKind::Semicircle), _) => format!("semicircle, height {} m", args.height.unwrap_or(f64::NAN)),
        (Some(ObstacleKind::Block), _) => {
            format!("block, height {} m, length {} m", args.height.unwrap_or(f64::NAN), args.length.unwrap_or(f64::NAN))
        }
        (None, Some(path)) => format!("profile {}", path.display()),
        (None, None) => "flat".into(),
    };
    let integrator = match options.method {
        Method::Rk4 { dt } => format!("RK4, dt {dt} s"),
        Method::Adaptive { rtol, atol, .. } => format!("adaptive Dormand-Prince 5(4), rtol {rtol:e}, atol {atol:e}"),
    };
    RunInfo::for_model("transient", &args.target, vehicle)
        .with("excitation", excitation)
        .with("speed", format!("{} km/h", args.speed_kmh))
        .with("treatment", options.laws)
        .with("integrator", integrator)
        .with("duration", format!("{} s, sampled every {} s", sig(options.duration_s, 4), options.output_interval_s))
}

/// ISO 2631-1 and absorbed power at the driver's seat from the recorded accelerations, or why
/// not (a sampling rate the weighting filters cannot take).
fn seat_evaluation(result: &TransientResult, interval_s: f64) -> Result<SeatEvaluation, String> {
    let values = |name: &str| result.channel(name).map(|c| c.values.as_slice()).ok_or(format!("no channel {name}"));
    let (v, h) = (values("driver_vertical_acc_m_s2")?, values("driver_longitudinal_acc_m_s2")?);
    evaluate_seat(v, h, 1.0 / interval_s).map_err(|e| format!("{e} (sampling at 1/--output-interval)"))
}

/// The seat evaluation as lines under the key table.
fn seat_text(seat: &Result<SeatEvaluation, String>) -> String {
    match seat {
        Err(reason) => format!("driver's seat (ISO 2631-1): not evaluated: {reason}\n"),
        Ok(e) => {
            let line = |name: &str, w: &str, a: &AxisEvaluation| {
                format!(
                    "driver's seat {name} ({w}): a_w {} m/s2, peak {} m/s2, crest factor {}, VDV {} m/s^1.75, absorbed power {} W\n",
                    sig(a.weighted_rms_m_s2, 4),
                    sig(a.weighted_peak_m_s2, 4),
                    a.crest_factor.map_or("-".into(), |c| sig(c, 3)),
                    sig(a.vdv_m_s1_75, 4),
                    sig(a.absorbed_power_w, 4),
                )
            };
            format!(
                "{}{}(over the {} s record; above a crest factor of 9 ISO 2631-1 rates by the VDV)\n",
                line("vertical", "Wk", &e.vertical),
                line("fore-aft", "Wd", &e.fore_aft),
                sig(e.duration_s, 4)
            )
        }
    }
}

/// The driver's vertical acceleration and the hull c.g. bounce acceleration against time.
pub fn acceleration_chart(title: &str, result: &TransientResult) -> Chart {
    let series = [("driver_vertical_acc_m_s2", "driver vertical"), ("y_h_acc_m_s2", "hull c.g. bounce")]
        .iter()
        .enumerate()
        .filter_map(|(k, (name, label))| {
            result
                .channel(name)
                .map(|c| Series::line(*label, result.time.iter().copied().zip(c.values.iter().copied()).collect(), k))
        })
        .collect();
    Chart::new(title, Axis::linear("time (s)"), Axis::linear("acceleration (m/s², positive down)"), series)
}

fn channels_csv(result: &TransientResult, wanted: &[String]) -> Result<String, CliError> {
    let chosen: Vec<&trackride::transient::Channel> = if wanted.is_empty() {
        result.channels.iter().collect()
    } else {
        wanted
            .iter()
            .map(|name| {
                result.channel(name).ok_or_else(|| {
                    let names: Vec<&str> = result.channels.iter().map(|c| c.name.as_str()).collect();
                    bad(format!("unknown channel `{name}`; channels are: {}", names.join(", ")))
                })
            })
            .collect::<Result<_, _>>()?
    };
    let mut out = String::from("time_s");
    for c in &chosen {
        out.push(',');
        out.push_str(&c.name);
    }
    out.push('\n');
    for (k, t) in result.time.iter().enumerate() {
        out.push_str(&format!("{t:.6}"));
        for c in &chosen {
            out.push_str(&format!(",{:.9e}", c.values[k]));
        }
        out.push('\n');
    }
    Ok(out)
}

fn key_table(result: &TransientResult) -> TextTable {
    let mut t = TextTable::new(&["channel", "unit", "peak", "time_of_peak_s", "rms"]);
    let keys = ["y_h_acc_m_s2", "phi_h_acc_rad_s2", "driver_vertical_acc_m_s2", "driver_longitudinal_acc_m_s2"];
    for s in result.summary().iter().filter(|s| keys.contains(&s.name.as_str())) {
        t.push(vec![s.name.clone(), s.unit.into(), sig(s.peak, 5), sig(s.time_of_peak_s, 4), sig(s.rms, 4)]);
    }
    t
}
