//! `trackride frf`, `trackride peaks`, `trackride validate-linearization`: frequency response
//! of the linear(ized) models (thesis §4.2.2, §4.6).

use crate::commands::{Grid, ModelArgs, Number, damping_label, json, parse_damping};
use crate::fail::{CliError, CliResult, bad};
use crate::output::{Format, TextTable, print, sig, table_with_run};
use serde::Serialize;
use trackride::frequency;
use trackride::frequency::linearize::{BumpStopTreatment, LinearizationOptions};
use trackride::frequency::request::FrequencyRequestError as E;
use trackride::frequency::request::{
    DEFAULT_MAX_FREQUENCIES, FrequencyGrid, FrequencyRequest, FrequencyResponse, MAX_FREQUENCIES, TransmissibilityPeak,
    Treatment,
};
use trackride::model::{LinearDamping, OutputKind};
use trackride::speed::Speed;
use trackride::transient::request::{
    DEFAULT_MAX_CHECK_FREQUENCIES, HarmonicRequestError, LinearizationCheck, LinearizationComparison,
};
use trackride_report::progress::progress;
use trackride_report::records;
use trackride_report::run_info::RunInfo;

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
    #[arg(long, allow_hyphen_values = true)]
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
    /// How the road wheels read the moving input's sinusoidal profile (wavelength V/f):
    /// `point`, or `envelope` (rigid wheels of `wheel_diameter_m`, by the first harmonic of
    /// their envelope at --amplitude with --linearize; the identity for the linear model).
    /// `track` has no frequency-domain form and is refused. The in-phase and one-wheel inputs
    /// move the ground as a whole, which every contact model reads alike.
    #[arg(long, default_value = "point")]
    pub contact_model: trackride::terrain::contact::ContactModel,
    /// Contact length over which each road wheel's input is averaged under the moving input,
    /// m (0: none): the profile's amplitude times sinc(π f L/V).
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true, value_parser = Number::non_negative("m"))]
    pub contact_length: f64,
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

/// The message of a refused or failed frequency response; `log_grid` is the `--log-grid` given.
fn frequency_error(e: E, log_grid: Option<&str>) -> CliError {
    use trackride::frequency::linearize::LinearizationError as L;
    use trackride::transient::stiffness::count;
    match e {
        E::Output(reason) => reason.into(),
        E::LogGrid { .. } => log_grid_error(log_grid.unwrap_or_default()),
        E::TooManyFrequencies { count: points, cap, estimated_s, estimated_mb, threads } => bad(format!(
            "the grid has {} frequencies, more than the {} computed without --force: estimated {estimated_s:.0} s on {threads} threads and {estimated_mb:.0} MB; use a coarser grid, or give --force",
            count(points),
            count(cap),
        )),
        E::MovingWithoutSpeed { .. } => bad("--input moving needs a positive --speed-kmh"),
        E::TrackContact => {
            bad(format!("--contact-model track: {}", trackride::random_response::TRACK_WITHOUT_SPECTRUM))
        }
        E::ContactLength { .. } | E::WheelDiameter { .. } => bad(e.to_string()),
        E::NoSuchWheel { wheel, stations } => bad(format!("--input wheel:{wheel}: stations are 1 to {stations}")),
        E::Linearization(l @ L::Amplitude { .. }) => bad(format!("--amplitude {}", l.reason())),
        E::Linearization(l @ L::FrictionBand { .. }) => bad(format!("--friction-band {}", l.reason())),
        E::NonFiniteMatrix { matrix, damping } => super::non_finite_matrix(matrix, damping),
        E::Solve(s) => s.into(),
        E::NonFiniteResponse { .. } => CliError::Failure(e.to_string()),
        E::Frequency { .. } | E::Linearization(_) => bad(e.to_string()),
    }
}

fn log_grid_error(spec: &str) -> CliError {
    bad(format!("--log-grid `{spec}`: need 0 < start < stop and a whole count from 2 to 1000000"))
}

impl FrequencyArgs {
    fn grid(&self) -> Result<FrequencyGrid, CliError> {
        let Some(spec) = &self.log_grid else {
            return Ok(self.grid.as_ref().map_or(FrequencyGrid::Thesis, |g| FrequencyGrid::Frequencies(g.0.clone())));
        };
        let v: Vec<f64> = spec
            .split(':')
            .map(|p| p.trim().parse::<f64>())
            .collect::<Result<_, _>>()
            .map_err(|_| bad(format!("--log-grid `{spec}`: expected start:stop:count")))?;
        match v[..] {
            [start_hz, stop_hz, count] if count.fract() == 0.0 && (2.0..=1e6).contains(&count) => {
                Ok(FrequencyGrid::Log { start_hz, stop_hz, count: count as usize })
            }
            _ => Err(log_grid_error(spec)),
        }
    }

    /// The linearization options these arguments ask for (checked by the library).
    pub fn linearization(&self) -> LinearizationOptions {
        LinearizationOptions {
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
        }
    }

    fn outputs(&self) -> Result<Vec<OutputKind>, CliError> {
        self.outputs.iter().map(|s| s.parse()).collect::<Result<_, _>>().map_err(CliError::from)
    }

    /// The library's request of these arguments.
    fn request(&self) -> Result<FrequencyRequest, CliError> {
        Ok(FrequencyRequest {
            outputs: self.outputs()?,
            grid: self.grid()?,
            input: self.input.parse().map_err(|e| bad(format!("--{e}")))?,
            speed: self.speed_kmh.map(Speed::from_kmh),
            treatment: if self.linearize {
                Treatment::Linearized(self.linearization())
            } else {
                Treatment::Linear(self.damping)
            },
            max_frequencies: if self.force { MAX_FREQUENCIES } else { DEFAULT_MAX_FREQUENCIES },
            contact_model: self.contact_model,
            contact_length_m: self.contact_length,
        })
    }

    /// Loads the vehicle, builds the model and computes every output's response over the grid:
    /// the vehicle's name and the response.
    fn curves(&self) -> Result<(String, FrequencyResponse), CliError> {
        let vehicle = self.target.load_vehicle_for(self.contact_model)?;
        self.target.warn_frequency_domain(self.linearize);
        let model = self.target.build(&vehicle)?;
        let response = self.request()?.run(&model).map_err(|e| frequency_error(e, self.log_grid.as_deref()))?;
        Ok((vehicle.name, response))
    }

    /// Refuses a `--plot` file name that is not .png or .svg, before any work.
    fn check_plot(&self) -> Result<(), CliError> {
        self.plot.as_deref().map_or(Ok(()), |p| Ok(crate::plot::file_kind(p).map(|_| ())?))
    }

    /// Draws the magnitude of every output to `--plot`, if given.
    fn plot_curves(&self, vehicle: &str, response: &FrequencyResponse, command: &str) -> Result<(), CliError> {
        let Some(path) = &self.plot else { return Ok(()) };
        let title = format!("{vehicle} Model {}: {} input, {}", self.target.model, self.input, self.describe());
        let chart = trackride_report::charts::response_chart(title, response, self.log_grid.is_some());
        Ok(chart.with_footer(self.run_info(command, vehicle).line()).write(path)?)
    }

    /// What `command` ran with these arguments, for the outputs' headers.
    fn run_info(&self, command: &str, vehicle: &str) -> RunInfo {
        let run = self.target.run_info(command, vehicle).with("input", &self.input);
        let run = match self.speed_kmh {
            Some(v) if self.input == "moving" => run.with("speed", format!("{v} km/h")),
            _ => run,
        };
        let run = run.with("treatment", self.describe());
        let run = match self.contact_model {
            trackride::terrain::contact::ContactModel::Point => run,
            other => run.with("wheel contact", other.label()),
        };
        let run = if self.contact_length > 0.0 {
            run.with("contact length", format!("{} m", self.contact_length))
        } else {
            run
        };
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

/// The JSON document of `frf`: what was run and the library's response.
#[derive(Serialize)]
struct FrfJson<'a> {
    run: serde_json::Value,
    vehicle: &'a str,
    model: &'a str,
    input: &'a str,
    analysis: String,
    #[serde(flatten)]
    response: &'a FrequencyResponse,
}

/// Runs `frf`.
pub fn run_frf(args: &FrequencyArgs) -> CliResult {
    args.check_plot()?;
    let (vehicle, response) = args.curves()?;
    args.plot_curves(&vehicle, &response, "frf")?;
    let run = args.run_info("frf", &vehicle);
    match args.format {
        Format::Json => print(&json(&FrfJson {
            run: run.json(),
            vehicle: &vehicle,
            model: args.target.model.as_str(),
            input: &args.input,
            analysis: args.describe(),
            response: &response,
        })?),
        Format::Table | Format::Csv => {
            let mut header = vec!["frequency_hz".to_string()];
            for o in &response.outputs {
                header.extend([format!("{}_magnitude", o.output), format!("{}_phase_deg", o.output)]);
            }
            header.push("converged".into());
            let mut t = TextTable { header, rows: Vec::new() };
            for (i, f) in response.frequencies_hz.iter().enumerate() {
                let mut row = vec![sig(*f, 4)];
                for o in &response.outputs {
                    row.extend([sig(o.magnitude[i], 5), format!("{:.1}", o.phase_deg[i])]);
                }
                row.push(response.converged[i].to_string());
                t.push(row);
            }
            print(&table_with_run(args.format, &run, &t))
        }
    }
}

/// The JSON document of `peaks`.
#[derive(Serialize)]
struct PeaksJson<'a> {
    run: serde_json::Value,
    vehicle: &'a str,
    model: &'a str,
    analysis: String,
    peaks: Vec<TransmissibilityPeak>,
}

/// Runs `peaks`: the thesis's low (≤ 6 Hz) and high (≥ 9 Hz) peaks of each output; a window
/// without a local maximum is reported as "no peak" (`-`, JSON null), never as the curve's
/// value at the window's edge.
pub fn run_peaks(args: &FrequencyArgs) -> CliResult {
    args.check_plot()?;
    let (vehicle, response) = args.curves()?;
    args.plot_curves(&vehicle, &response, "peaks")?;
    let run = args.run_info("peaks", &vehicle);
    let peaks = response.peaks();
    match args.format {
        Format::Json => print(&json(&PeaksJson {
            run: run.json(),
            vehicle: &vehicle,
            model: args.target.model.as_str(),
            analysis: args.describe(),
            peaks,
        })?),
        _ => {
            let mut t = TextTable::new(&["output", "peak", "transmissibility", "frequency_hz"]);
            let cell = |x: Option<f64>, digits| x.map_or_else(|| "-".to_string(), |x| sig(x, digits));
            for p in &peaks {
                t.push(vec![
                    p.output.to_string(),
                    p.peak.to_string(),
                    cell(p.transmissibility, 4),
                    cell(p.frequency_hz, 3),
                ]);
            }
            print(&table_with_run(args.format, &run, &t))
        }
    }
}

/// The JSON document of `validate-linearization`.
#[derive(Serialize)]
struct ValidateJson<'a> {
    run: serde_json::Value,
    vehicle: &'a str,
    model: &'a str,
    #[serde(flatten)]
    comparison: &'a LinearizationComparison,
    summary: String,
}

/// Runs `validate-linearization`: the linearized transmissibility next to the steady-state
/// amplitude of the nonlinear model under the same harmonic input (the thesis's Fig 4.18).
pub fn run_validate(args: &FrequencyArgs) -> CliResult {
    args.check_plot()?;
    let mut lin_args = args.clone();
    lin_args.linearize = true;
    lin_args.input = "in-phase".into();
    let vehicle = args.target.load_vehicle()?;
    args.target.warn_frequency_domain(true);
    let model = args.target.build(&vehicle)?;
    let check = LinearizationCheck {
        outputs: args.outputs()?,
        frequencies_hz: args.grid.as_ref().map_or_else(frequency::response_grid, |g| g.0.clone()),
        options: args.linearization(),
        max_frequencies: if args.force { MAX_FREQUENCIES } else { DEFAULT_MAX_CHECK_FREQUENCIES },
    };
    let bar = progress(check.frequencies_hz.len() as u64, "direct integration");
    let comparison = check.run(&model, &|| bar.inc(1));
    bar.finish_and_clear();
    let comparison = comparison.map_err(|e| match e {
        HarmonicRequestError::Output(reason) => reason.into(),
        HarmonicRequestError::Frequencies(e) => frequency_error(e, None),
        HarmonicRequestError::Transient(e) => e.into(),
        HarmonicRequestError::Frequency { .. } => bad(e.to_string()),
    })?;
    let run = lin_args.run_info("validate-linearization", &vehicle.name);
    let t = records::linearization_check_table(&comparison);
    if let Some(path) = &args.plot {
        let model = args.target.model.as_str();
        let chart = trackride_report::charts::linearization_check_chart(&vehicle.name, model, &comparison);
        chart.with_footer(run.line()).write(path)?;
    }
    let summary = records::linearization_check_summary(&comparison);
    match args.format {
        Format::Csv => print(&table_with_run(Format::Csv, &run, &t)),
        Format::Json => print(&json(&ValidateJson {
            run: run.json(),
            vehicle: &vehicle.name,
            model: args.target.model.as_str(),
            comparison: &comparison,
            summary,
        })?),
        Format::Table => print(&format!("{}{}", table_with_run(Format::Table, &run, &t), summary)),
    }
}
