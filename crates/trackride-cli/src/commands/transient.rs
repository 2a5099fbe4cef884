//! `trackride transient`: nonlinear time-domain run over an obstacle or a profile.

use super::laws::LawArgs;
use crate::commands::{ModelArgs, json};
use crate::fail::{CliError, CliResult};
use crate::output::{Format, TextTable, print, sig, write_atomic};
use crate::plot::{Axis, Chart, Series};
use std::path::PathBuf;
use trackride::model::forces::Contact;
use trackride::ride::record::{AxisEvaluation, SeatEvaluation, evaluate_seat};
use trackride::terrain::{Profile, Terrain};
use trackride::transient::excitation::Excitation;
use trackride::transient::integrate::Method;
use trackride::transient::study::{LEAD_IN_M, crossing_duration};
use trackride::transient::{TransientError, TransientOptions, TransientResult, channel_names, simulate_observed};

/// `--obstacle`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum ObstacleKind {
    /// Semicircle of radius = height (eq 4.22).
    Semicircle,
    /// Block of height and length (eq 4.30).
    Block,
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
    #[arg(long)]
    pub height: Option<f64>,
    /// Block length along the path, m.
    #[arg(long)]
    pub length: Option<f64>,
    /// Terrain profile CSV (distance_m,height_m), instead of an obstacle.
    #[arg(long)]
    pub profile: Option<PathBuf>,
    /// Vehicle speed, km/h.
    #[arg(long)]
    pub speed_kmh: f64,
    /// Simulated time, s (default: until the vehicle has crossed the terrain, plus 3 s).
    #[arg(long)]
    pub duration: Option<f64>,
    /// Integrator.
    #[arg(long, value_enum, default_value = "adaptive")]
    pub integrator: IntegratorKind,
    /// RK4 step, s.
    #[arg(long, default_value_t = 1e-4)]
    pub dt: f64,
    /// Adaptive relative tolerance.
    #[arg(long, default_value_t = 1e-6)]
    pub rtol: f64,
    /// Adaptive absolute tolerance (m, rad, m/s, rad/s).
    #[arg(long, default_value_t = 1e-9)]
    pub atol: f64,
    /// Interval of the recorded samples, s.
    #[arg(long, default_value_t = 1e-3)]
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
    /// Which file to write: csv (channels), json (summary); both if not given.
    #[arg(long, value_enum)]
    pub format: Option<Format>,
    /// Also draw the driver's vertical and the hull c.g. bounce accelerations against time to FILE.png or FILE.svg (800×500).
    #[arg(long, value_name = "FILE")]
    pub plot: Option<PathBuf>,
}

fn bad(message: impl Into<String>) -> CliError {
    CliError::BadInput(message.into())
}

fn terrain(args: &Args) -> Result<Terrain, CliError> {
    let positive = |name: &str, v: Option<f64>| match v {
        Some(x) if x.is_finite() && x > 0.0 => Ok(x),
        Some(x) => Err(bad(format!("--{name} must be positive, got {x} m"))),
        None => Err(bad(format!("--{name} is required for this obstacle"))),
    };
    match (args.obstacle, &args.profile) {
        (Some(ObstacleKind::Semicircle), _) => Ok(Terrain::Semicircle { height_m: positive("height", args.height)? }),
        (Some(ObstacleKind::Block), _) => Ok(Terrain::Block {
            height_m: positive("height", args.height)?,
            length_m: positive("length", args.length)?,
        }),
        (None, Some(path)) => Profile::from_file(path).map(Terrain::Profile).map_err(|e| bad(e.to_string())),
        (None, None) => {
            Err(bad("give --obstacle semicircle|block with --height (and --length), or --profile FILE.csv"))
        }
    }
}

/// Runs `transient`.
pub fn run(args: &Args) -> CliResult {
    let vehicle = crate::commands::load_vehicle(&args.target.vehicle, &args.target.sets)?;
    let model = crate::warn::build_model(&vehicle, args.target.model)?;
    let terrain = terrain(args)?;
    if let Some(path) = &args.plot {
        crate::plot::file_kind(path)?;
    }
    let speed = args.speed_kmh / 3.6;
    if !(speed.is_finite() && speed > 0.0) {
        return Err(bad(format!("invalid speed: --speed-kmh must be positive, got {} km/h", args.speed_kmh)));
    }
    let laws = args.laws.laws(Contact::Unilateral).map_err(bad)?;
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
        ..TransientOptions::default()
    };
    let known = channel_names(&model, options.record);
    if let Some(name) = args.channels.iter().find(|n| !known.contains(n)) {
        return Err(bad(format!("--channels: unknown channel `{name}`; channels are: {}", known.join(", "))));
    }
    let excitation = Excitation::drive(terrain, speed, &model.contact_points(), LEAD_IN_M);
    let bar = indicatif::ProgressBar::hidden();
    bar.set_length(1000);
    let started = std::time::Instant::now();
    let mut shown = false;
    let mut show = |t: f64| {
        // Only runs longer than a second get a bar (drawn on stderr, and only on a terminal).
        if !shown && started.elapsed().as_secs_f64() > 1.0 {
            bar.set_draw_target(indicatif::ProgressDrawTarget::stderr());
            shown = true;
        }
        bar.set_position((1000.0 * t / duration_s) as u64);
    };
    let initial = vec![0.0; 2 * model.dof()];
    let result = simulate_observed(&model, &excitation, &options, &initial, &mut show);
    bar.finish_and_clear();
    let result = result.map_err(|e| match e {
        TransientError::Diverged { .. } | TransientError::StepTooSmall { .. } => CliError::Failure(e.to_string()),
        _ => bad(e.to_string()),
    })?;
    std::fs::create_dir_all(&args.out)
        .map_err(|e| CliError::Failure(format!("cannot create {}: {e}", args.out.display())))?;
    if args.format != Some(Format::Json) {
        write_atomic(&args.out.join("transient.csv"), &channels_csv(&result, &args.channels)?)?;
    }
    let seat = seat_evaluation(&result, args.output_interval);
    let summary = serde_json::json!({
        "vehicle": vehicle.name,
        "model": args.target.model.as_str(),
        "speed_kmh": args.speed_kmh,
        "options": options,
        "integrator_stats": result.stats,
        "channels": result.summary(),
        "driver_seat": match &seat { Ok(e) => serde_json::json!(e), Err(reason) => serde_json::json!({"unavailable": reason}) },
    });
    if args.format != Some(Format::Csv) {
        write_atomic(&args.out.join("summary.json"), &json(&summary)?)?;
    }
    if let Some(path) = &args.plot {
        let title = format!("{} Model {}, {} km/h", vehicle.name, args.target.model, args.speed_kmh);
        acceleration_chart(&title, &result).write(path)?;
    }
    print(&format!("{}{}", key_table(&result).to_text(), seat_text(&seat)))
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
