//! `trackride frf`, `trackride peaks`, `trackride validate-linearization`: frequency response
//! of the linear(ized) models (thesis §4.2.2, §4.6).

use crate::commands::{Grid, ModelArgs, Number, damping_label, json, parse_damping, parse_grid, progress};
use crate::fail::{CliError, CliResult};
use crate::output::{Format, TextTable, print, sig, table_with_run};
use crate::plot::{Axis, Chart, Series, Style};
use crate::run_info::RunInfo;
use trackride::frequency::linearize::{BumpStopTreatment, LinearizationOptions, Linearizer};
use trackride::frequency::{self, C64, InputPattern};
use trackride::model::forces::{Contact, DamperLaw, ForceLaws, FrictionLaw};
use trackride::model::{LinearDamping, OutputKind, RideModel};
use trackride::transient::harmonic::{HarmonicOptions, steady_state_with_progress};

/// `--bump-stops` of the linearization.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum BumpChoice {
    /// Ignored (the reading that reproduces Tables 4.10/4.11/4.17).
    Off,
    /// The thesis's binary contact factor.
    Binary,
    /// Describing-function stiffness of a spring with clearance.
    Describing,
}

/// Options shared by the frequency-domain commands.
#[derive(Debug, Clone, clap::Args)]
pub struct FrequencyArgs {
    /// Vehicle, model and overrides.
    #[command(flatten)]
    pub target: ModelArgs,
    /// Outputs (comma-separated): hull-bounce, pitch-at-first-station, hull-pitch, wheel-K,
    /// arm-rotation-K, driver-vertical, ...
    #[arg(long, value_delimiter = ',', default_value = "hull-bounce,pitch-at-first-station")]
    pub outputs: Vec<String>,
    /// Input: in-phase (all wheels), wheel:K (one wheel), moving (delays at --speed-kmh).
    #[arg(long, default_value = "in-phase")]
    pub input: String,
    /// Speed for `--input moving`, km/h (0.01 <= V <= 1000).
    #[arg(long, allow_hyphen_values = true, value_parser = Number::speed())]
    pub speed_kmh: Option<f64>,
    /// Frequencies, Hz: start:stop:step or a list (default: the thesis's 0.1:20:0.1).
    #[arg(long, allow_hyphen_values = true, value_parser = parse_grid)]
    pub grid: Option<Grid>,
    /// Logarithmic grid start:stop:count instead of --grid.
    #[arg(long, allow_hyphen_values = true, conflicts_with = "grid")]
    pub log_grid: Option<String>,
    /// Linear damping when not linearizing: nominal, none, or a constant N·s/m.
    #[arg(long, default_value = "nominal", allow_hyphen_values = true, value_parser = parse_damping)]
    pub damping: LinearDamping,
    /// Linearize the shock absorbers, friction and bump stops locally (eqs 4.35–4.54).
    #[arg(long)]
    pub linearize: bool,
    /// Harmonic input amplitude for the linearization, m.
    #[arg(long, default_value_t = 0.0267, allow_hyphen_values = true, value_parser = Number::positive("m"))]
    pub amplitude: f64,
    /// Friction velocity band v_f of the linearization, m/s.
    #[arg(long, default_value_t = 0.01, allow_hyphen_values = true, value_parser = Number::positive("m/s"))]
    pub friction_band: f64,
    /// Leave out Coulomb friction in the linearization.
    #[arg(long)]
    pub no_friction: bool,
    /// Bump stops in the linearization.
    #[arg(long, value_enum, default_value = "off")]
    pub bump_stops: BumpChoice,
    /// Output format.
    #[arg(long, value_enum, default_value = "table")]
    pub format: Format,
    /// Also draw each output's magnitude against frequency to FILE.png or FILE.svg (800×500).
    #[arg(long, value_name = "FILE")]
    pub plot: Option<std::path::PathBuf>,
    /// Allow a grid beyond the caps: 100,000 frequencies (2,000 for validate-linearization),
    /// up to 1,000,000.
    #[arg(long)]
    pub force: bool,
}

/// Most frequencies `frf` and `peaks` compute without `--force` (with `--linearize` measured at
/// 3.2 s on 2 cores and 78 MB for 100 000; 1 000 000 took 724 MB).
pub const GRID_POINTS_WITHOUT_FORCE: usize = 100_000;

/// Most frequencies `validate-linearization` integrates without `--force` (each a nonlinear
/// steady state of up to 60 s simulated: about 0.16 s of computing).
pub const VALIDATE_POINTS_WITHOUT_FORCE: usize = 2_000;

/// Refuses a grid of `points` frequencies beyond `cap` unless `--force`, with an estimate of
/// the work (`seconds_per_point` of computing) and of the memory (`bytes_per_point`).
fn check_grid_size(points: usize, cap: usize, force: bool, seconds_per_point: f64, bytes_per_point: f64) -> CliResult {
    if force || points <= cap {
        return Ok(());
    }
    let threads = rayon::current_num_threads().max(1) as f64;
    Err(bad(format!(
        "the grid has {} frequencies, more than the {} computed without --force: estimated {:.0} s on {threads} threads and {:.0} MB; use a coarser grid, or give --force",
        trackride::transient::stiffness::count(points),
        trackride::transient::stiffness::count(cap),
        points as f64 * seconds_per_point / threads,
        points as f64 * bytes_per_point / 1e6
    )))
}

/// One computed curve per output.
pub struct Curves {
    /// Vehicle name.
    pub vehicle: String,
    /// Frequencies, Hz.
    pub frequencies: Vec<f64>,
    /// Output names.
    pub outputs: Vec<OutputKind>,
    /// Complex response per output per frequency (per metre of input).
    pub values: Vec<Vec<C64>>,
    /// Whether the linearization converged at each frequency (all true when linear).
    pub converged: Vec<bool>,
}

fn bad(m: impl Into<String>) -> CliError {
    CliError::BadInput(m.into())
}

impl FrequencyArgs {
    fn grid(&self) -> Result<Vec<f64>, CliError> {
        let grid = match (&self.grid, &self.log_grid) {
            (Some(g), _) => g.0.clone(),
            (None, Some(spec)) => {
                let v: Vec<f64> = spec
                    .split(':')
                    .map(|p| p.trim().parse::<f64>())
                    .collect::<Result<_, _>>()
                    .map_err(|_| bad(format!("--log-grid `{spec}`: expected start:stop:count")))?;
                if v.len() != 3
                    || !(v[0] > 0.0 && v[1] > v[0] && v[1].is_finite())
                    || !(2.0..=1e6).contains(&v[2])
                    || v[2].fract() != 0.0
                {
                    return Err(bad(format!(
                        "--log-grid `{spec}`: need 0 < start < stop and a whole count from 2 to 1000000"
                    )));
                }
                frequency::log_grid(v[0], v[1], v[2] as usize)
            }
            (None, None) => frequency::thesis_grid(),
        };
        if let Some(f) = grid.iter().find(|f| !(f.is_finite() && **f > 0.0)) {
            return Err(bad(format!("frequencies must be positive, got {} Hz", trackride::numbers::compact(*f))));
        }
        Ok(grid)
    }

    fn pattern(&self) -> Result<InputPattern, CliError> {
        match self.input.as_str() {
            "in-phase" => Ok(InputPattern::InPhase),
            "moving" => match self.speed_kmh {
                Some(v) if v.is_finite() && v > 0.0 => Ok(InputPattern::Moving { speed_m_per_s: v / 3.6 }),
                _ => Err(bad("--input moving needs a positive --speed-kmh")),
            },
            other => match other.strip_prefix("wheel:").and_then(|k| k.parse::<usize>().ok()) {
                Some(k) => Ok(InputPattern::Wheel(k)),
                None => Err(bad(format!("--input `{other}`: use in-phase, wheel:K or moving"))),
            },
        }
    }

    /// The linearization options these arguments ask for.
    pub fn linearization(&self) -> Result<LinearizationOptions, CliError> {
        if !(self.amplitude.is_finite() && self.amplitude > 0.0) {
            return Err(bad(format!(
                "--amplitude must be positive, got {} m",
                trackride::numbers::compact(self.amplitude)
            )));
        }
        super::check_linearized_friction_band(self.friction_band)?;
        Ok(LinearizationOptions {
            amplitude_m: self.amplitude,
            friction_band_m_per_s: self.friction_band,
            damper_friction: !self.no_friction,
            linkage_friction: !self.no_friction,
            bump_stops: match self.bump_stops {
                BumpChoice::Off => BumpStopTreatment::Off,
                BumpChoice::Binary => BumpStopTreatment::Binary,
                BumpChoice::Describing => BumpStopTreatment::DescribingFunction,
            },
            ..LinearizationOptions::default()
        })
    }

    /// Builds the model and computes every output's response over the grid.
    pub fn curves(&self) -> Result<(RideModel, Curves), CliError> {
        let vehicle = self.target.load_vehicle()?;
        self.target.warn_frequency_domain(self.linearize);
        let model = self.target.build(&vehicle)?;
        let outputs: Vec<OutputKind> =
            self.outputs.iter().map(|s| s.parse()).collect::<Result<_, _>>().map_err(CliError::from)?;
        let rows: Vec<Vec<f64>> =
            outputs.iter().map(|k| model.output_row(*k)).collect::<Result<_, _>>().map_err(CliError::from)?;
        let grid = self.grid()?;
        // Measured with --linearize (2 outputs): 64 µs of computing and 0.75 kB per frequency.
        check_grid_size(grid.len(), GRID_POINTS_WITHOUT_FORCE, self.force, 6.4e-5, 750.0)?;
        let pattern = self.pattern()?;
        if let InputPattern::Wheel(k) = pattern
            && (k == 0 || k > model.station_count())
        {
            return Err(bad(format!("--input wheel:{k}: stations are 1 to {}", model.station_count())));
        }
        let wheels: Vec<f64> = model.contact_points()[..model.station_count()].to_vec();
        let u = |f: f64| frequency::input_vector(pattern, &wheels, f);
        let (responses, converged): (Vec<Vec<C64>>, Vec<bool>) = if self.linearize {
            let lin = Linearizer::new(&model, self.linearization()?);
            lin.over(&grid, &u)?.into_iter().map(|p| (p.response, p.converged)).unzip()
        } else {
            let lin = crate::commands::linear_model(&model, self.damping)?;
            let solved: Vec<Vec<C64>> =
                grid.iter().map(|&f| frequency::coordinate_response(&lin, f, &u(f))).collect::<Result<_, _>>()?;
            let n = solved.len();
            (solved, vec![true; n])
        };
        let values: Vec<Vec<C64>> =
            rows.iter().map(|row| responses.iter().map(|q| frequency::output(row, q)).collect()).collect();
        // A result that is not finite is a failed solve, never printed as a number.
        for (k, v) in outputs.iter().zip(&values) {
            if let Some(i) = v.iter().position(|z| !(z.re.is_finite() && z.im.is_finite())) {
                return Err(CliError::Failure(format!(
                    "the response `{k}` is not finite at {} Hz: the solve failed (an extreme parameter?)",
                    trackride::numbers::compact(grid[i])
                )));
            }
        }
        Ok((model, Curves { vehicle: vehicle.name.clone(), frequencies: grid, outputs, values, converged }))
    }

    /// Refuses a `--plot` file name that is not .png or .svg, before any work.
    fn check_plot(&self) -> Result<(), CliError> {
        self.plot.as_deref().map_or(Ok(()), |p| crate::plot::file_kind(p).map(|_| ()))
    }

    /// Draws the magnitude of every curve to `--plot`, if given.
    fn plot_curves(&self, c: &Curves, command: &str) -> Result<(), CliError> {
        let Some(path) = &self.plot else { return Ok(()) };
        let series = c
            .outputs
            .iter()
            .zip(&c.values)
            .enumerate()
            .map(|(j, (k, v))| {
                let points = c.frequencies.iter().zip(v).map(|(f, z)| (*f, z.norm())).collect();
                Series::line(format!("{k} ({}/m)", k.unit()), points, j)
            })
            .collect();
        let title = format!("{} Model {}: {} input, {}", c.vehicle, self.target.model, self.input, self.describe());
        Chart::new(title, self.frequency_axis(), Axis::linear_from_zero("magnitude per metre of input"), series)
            .with_footer(self.run_info(command, &c.vehicle).line())
            .write(path)
    }

    fn frequency_axis(&self) -> Axis {
        if self.log_grid.is_some() { Axis::log("frequency (Hz)") } else { Axis::linear("frequency (Hz)") }
    }

    /// What `command` ran with these arguments, for the outputs' headers.
    fn run_info(&self, command: &str, vehicle: &str) -> RunInfo {
        let run = RunInfo::for_model(command, &self.target, vehicle).with("input", &self.input);
        let run = match self.speed_kmh {
            Some(v) if self.input == "moving" => run.with("speed", format!("{v} km/h")),
            _ => run,
        };
        let run = run.with("treatment", self.describe());
        if self.linearize {
            run.with("bump stops", format!("{:?}", self.bump_stops).to_lowercase()).with(
                "friction",
                if self.no_friction { "off".to_string() } else { format!("band {} m/s", self.friction_band) },
            )
        } else {
            run
        }
    }

    fn describe(&self) -> String {
        if self.linearize {
            format!("locally linearized, amplitude {} m", self.amplitude)
        } else {
            format!("linear, damping {}", damping_label(self.damping))
        }
    }
}

/// Runs `frf`.
pub fn run_frf(args: &FrequencyArgs) -> CliResult {
    args.check_plot()?;
    let (_, c) = args.curves()?;
    args.plot_curves(&c, "frf")?;
    let run = args.run_info("frf", &c.vehicle);
    match args.format {
        Format::Json => {
            let outputs: Vec<serde_json::Value> = c
                .outputs
                .iter()
                .zip(&c.values)
                .map(|(k, v)| {
                    serde_json::json!({
                        "output": k.to_string(),
                        "unit_per_m": k.unit(),
                        "magnitude": v.iter().map(|z| z.norm()).collect::<Vec<_>>(),
                        "phase_deg": v.iter().map(|z| z.arg().to_degrees()).collect::<Vec<_>>(),
                    })
                })
                .collect();
            let doc = serde_json::json!({
                "run": run.json(),
                "vehicle": c.vehicle, "model": args.target.model.as_str(), "input": args.input, "analysis": args.describe(),
                "frequency_hz": c.frequencies, "converged": c.converged, "outputs": outputs,
            });
            print(&json(&doc)?)
        }
        Format::Table | Format::Csv => {
            let mut header = vec!["frequency_hz".to_string()];
            for k in &c.outputs {
                header.push(format!("{k}_magnitude"));
                header.push(format!("{k}_phase_deg"));
            }
            header.push("converged".into());
            let mut t = TextTable { header, rows: Vec::new() };
            for (i, f) in c.frequencies.iter().enumerate() {
                let mut row = vec![sig(*f, 4)];
                for v in &c.values {
                    row.push(sig(v[i].norm(), 5));
                    row.push(format!("{:.1}", v[i].arg().to_degrees()));
                }
                row.push(c.converged[i].to_string());
                t.push(row);
            }
            print(&table_with_run(args.format, &run, &t))
        }
    }
}

/// Runs `peaks`: the thesis's low (≤ 6 Hz) and high (≥ 9 Hz) peaks of each output.
pub fn run_peaks(args: &FrequencyArgs) -> CliResult {
    args.check_plot()?;
    let (_, c) = args.curves()?;
    args.plot_curves(&c, "peaks")?;
    let run = args.run_info("peaks", &c.vehicle);
    let mut t = TextTable::new(&["output", "peak", "transmissibility", "frequency_hz"]);
    let mut doc = Vec::new();
    for (k, v) in c.outputs.iter().zip(&c.values) {
        let mags: Vec<f64> = v.iter().map(|z| z.norm()).collect();
        let (low, high) = frequency::low_high_peaks(&c.frequencies, &mags);
        // A window without a local maximum is reported as "no peak" (`-`, JSON null), never as
        // the curve's value at the window's edge.
        for (label, p) in [("low", low), ("high", high)] {
            let (value, hz) = (p.map(|p| p.value), p.map(|p| p.frequency_hz));
            let cell = |x: Option<f64>, digits| x.map_or_else(|| "-".to_string(), |x| sig(x, digits));
            t.push(vec![k.to_string(), label.into(), cell(value, 4), cell(hz, 3)]);
            doc.push(serde_json::json!({"output": k.to_string(), "peak": label, "transmissibility": value, "frequency_hz": hz}));
        }
    }
    match args.format {
        Format::Json => print(&json(
            &serde_json::json!({"run": run.json(), "vehicle": c.vehicle, "model": args.target.model.as_str(), "analysis": args.describe(), "peaks": doc}),
        )?),
        _ => print(&table_with_run(args.format, &run, &t)),
    }
}

/// Runs `validate-linearization`: the linearized transmissibility next to the steady-state
/// amplitude of the nonlinear model under the same harmonic input (the thesis's Fig 4.18).
pub fn run_validate(args: &FrequencyArgs) -> CliResult {
    args.check_plot()?;
    let mut lin_args = args.clone();
    lin_args.linearize = true;
    lin_args.input = "in-phase".into();
    let grid = match &args.grid {
        Some(g) => g.0.clone(),
        None => frequency::linear_grid(0.5, 20.0, 0.5),
    };
    check_grid_size(grid.len(), VALIDATE_POINTS_WITHOUT_FORCE, args.force, 0.16, 2000.0)?;
    lin_args.grid = Some(Grid(grid.clone()));
    let (model, c) = lin_args.curves()?;
    let options = lin_args.linearization()?;
    let rows: Vec<Vec<f64>> =
        c.outputs.iter().map(|k| model.output_row(*k)).collect::<Result<_, _>>().map_err(CliError::from)?;
    let laws = ForceLaws {
        dampers: DamperLaw::Piecewise,
        friction: if options.damper_friction {
            FrictionLaw::Regularized { band_m_per_s: options.friction_band_m_per_s }
        } else {
            FrictionLaw::Off
        },
        bump_stops: options.bump_stops != BumpStopTreatment::Off,
        contact: Contact::Bilateral,
        track_segments: false,
    };
    let h = HarmonicOptions { amplitude_m: options.amplitude_m, laws, ..HarmonicOptions::default() };
    let bar = progress(grid.len() as u64, "direct integration");
    let points = steady_state_with_progress(&model, &rows, &grid, &h, &|| bar.inc(1)).map_err(CliError::from)?;
    bar.finish_and_clear();
    let run = lin_args.run_info("validate-linearization", &c.vehicle);
    let mut header = vec!["frequency_hz".to_string()];
    for k in &c.outputs {
        header.extend([format!("{k}_linearized"), format!("{k}_direct"), format!("{k}_error_pct")]);
    }
    header.push("settled".into());
    let mut t = TextTable { header, rows: Vec::new() };
    let mut errors: Vec<Vec<f64>> = vec![Vec::new(); c.outputs.len()];
    for (i, p) in points.iter().enumerate() {
        let mut row = vec![sig(p.frequency_hz, 4)];
        for (j, v) in c.values.iter().enumerate() {
            let lin = v[i].norm();
            let direct = p.amplitude[j] / options.amplitude_m;
            if direct > 0.0 {
                let err = (lin - direct) / direct;
                errors[j].push(err.abs());
                row.extend([sig(lin, 5), sig(direct, 5), format!("{:+.2}", 100.0 * err)]);
            } else {
                row.extend([sig(lin, 5), sig(direct, 5), "-".into()]);
            }
        }
        row.push(p.settled.to_string());
        t.push(row);
    }
    if let Some(path) = &args.plot {
        let mut series = Vec::new();
        for (j, (k, v)) in c.outputs.iter().zip(&c.values).enumerate() {
            let lin = c.frequencies.iter().zip(v).map(|(f, z)| (*f, z.norm())).collect();
            let direct = points.iter().map(|p| (p.frequency_hz, p.amplitude[j] / options.amplitude_m)).collect();
            series.push(Series::line(format!("{k} linearized"), lin, j));
            series.push(Series::line(format!("{k} direct"), direct, j).styled(Style::Markers));
        }
        let title = format!(
            "{} Model {}: linearized vs direct integration, {} m",
            c.vehicle, args.target.model, options.amplitude_m
        );
        Chart::new(
            title,
            Axis::linear("frequency (Hz)"),
            Axis::linear_from_zero("magnitude per metre of input"),
            series,
        )
        .with_footer(run.line())
        .write(path)?;
    }
    let mut summary = String::new();
    for (k, e) in c.outputs.iter().zip(&mut errors).filter(|(_, e)| !e.is_empty()) {
        e.sort_by(f64::total_cmp);
        summary.push_str(&format!(
            "{k}: median |error| {:.2} %, max {:.2} %\n",
            100.0 * e[e.len() / 2],
            100.0 * e[e.len() - 1]
        ));
    }
    match args.format {
        Format::Csv => print(&table_with_run(Format::Csv, &run, &t)),
        Format::Json => print(&json(
            &serde_json::json!({"run": run.json(), "vehicle": c.vehicle, "model": args.target.model.as_str(), "amplitude_m": options.amplitude_m, "table": t.rows, "columns": t.header, "summary": summary}),
        )?),
        Format::Table => print(&format!("{}{}", table_with_run(Format::Table, &run, &t), summary)),
    }
}
