//! `trackride ride`, `trackride psd`, `trackride terrain list|show`: response to random terrain
//! and ride quality at the driver's seat (thesis §4.7, Chapter 5).

use crate::commands::{Grid, ModelArgs, Number, json};
use crate::fail::{CliError, CliResult};
use crate::output::{Format, TextTable, print, sig, table_with_run};
use crate::plot::{Axis, Chart, Series};
use serde::Serialize;
use std::str::FromStr;
use trackride::frequency::linearize::LinearizationError;
use trackride::model::LinearDamping;
use trackride::random_response::request::{
    RandomRequestError, ResponseSpectra, RideAtSpeed, RideReport, RideRequest, SpectraRequest,
};
use trackride::random_response::{HARMONIC_AMPLITUDE_M, RandomError, RandomLinearization, RandomOptions};
use trackride::speed::Speed;
use trackride::terrain::spectrum::{NAMES, TerrainSpectrum};
use trackride_report::run_info::RunInfo;

/// `--linearization`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum LinearizationChoice {
    /// Gaussian equivalent linearization from the total rms response (agrees with direct
    /// integration over a synthesized terrain to 2 %).
    Statistical,
    /// Local coefficients per 0.1 Hz bin for the moving vehicle's harmonic input of a fixed
    /// amplitude (--amplitude-m, default 1 in): the reading closest to the thesis's Tables 5.2–5.5.
    Harmonic,
    /// Eq 4.59 as printed: local coefficients per 0.1 Hz bin for the band-rms amplitude.
    Thesis,
    /// The linear model with nominal damping (no friction, no bump stops).
    Linear,
}

impl LinearizationChoice {
    /// The library's reading; `amplitude_m` (m) is the harmonic reading's input amplitude
    /// (checked by the library) and is refused with the others.
    pub fn reading(self, amplitude_m: Option<f64>) -> Result<RandomLinearization, CliError> {
        match (self, amplitude_m) {
            (LinearizationChoice::Harmonic, a) => {
                Ok(RandomLinearization::Harmonic { amplitude_m: a.unwrap_or(HARMONIC_AMPLITUDE_M) })
            }
            (_, Some(_)) => Err(bad("--amplitude-m applies to --linearization harmonic only")),
            (LinearizationChoice::Statistical, None) => Ok(RandomLinearization::Statistical),
            (LinearizationChoice::Thesis, None) => Ok(RandomLinearization::Thesis),
            (LinearizationChoice::Linear, None) => Ok(RandomLinearization::Linear(LinearDamping::Nominal)),
        }
    }
}

/// Options shared by `ride` and `psd`.
#[derive(Debug, Clone, clap::Args)]
pub struct RandomArgs {
    /// Vehicle, model and overrides.
    #[command(flatten)]
    pub target: ModelArgs,
    /// Terrain: a built-in name (see `trackride terrain list`) or a CSV file of
    /// (spatial frequency cycles/m, PSD m^3).
    #[arg(long)]
    pub terrain: String,
    /// Multiply the terrain's roughness coefficient.
    #[arg(long, default_value_t = 1.0, allow_hyphen_values = true, value_parser = Number::non_negative(""))]
    pub roughness_scale: f64,
    /// Speed, km/h (0.01 <= V <= 1000).
    #[arg(long, default_value_t = 15.0, allow_hyphen_values = true, value_parser = Number::speed())]
    pub speed_kmh: f64,
    /// Speeds, km/h (start:stop:step or a list), instead of --speed-kmh.
    #[arg(long, allow_hyphen_values = true)]
    pub speeds: Option<Grid>,
    /// Treatment of the nonlinearities.
    #[arg(long, value_enum, default_value = "statistical")]
    pub linearization: LinearizationChoice,
    /// Input amplitude of `--linearization harmonic`, m [default: 0.0254].
    #[arg(long, allow_hyphen_values = true, value_parser = Number::positive("m"))]
    pub amplitude_m: Option<f64>,
    /// Friction velocity band of the linearization, m/s.
    #[arg(long, default_value_t = 0.01, allow_hyphen_values = true, value_parser = Number::positive("m/s"))]
    pub friction_band: f64,
    /// Highest frequency bin, Hz (bins of 0.1 Hz from 0.1 Hz).
    #[arg(long, default_value_t = 20.0, allow_hyphen_values = true, value_parser = Number::positive("Hz"))]
    pub max_hz: f64,
    /// Extra absorbed-power band LO:HI in Hz (bin centres, repeatable), reported after the
    /// thesis's 0.1–10 Hz and 0.1–max-hz bands, e.g. `--band 4:8`.
    #[arg(long = "band", value_name = "LO:HI", allow_hyphen_values = true)]
    pub bands: Vec<Band>,
    /// Output format.
    #[arg(long, value_enum, default_value = "table")]
    pub format: Format,
    /// Also draw to FILE.png or FILE.svg (800×500): `ride`, absorbed power against speed with
    /// --speeds, else each 0.1 Hz bin's contribution; `psd`, the acceleration spectra.
    #[arg(long, value_name = "FILE")]
    pub plot: Option<std::path::PathBuf>,
}

/// `--band LO:HI`: an absorbed-power band, bin centres in Hz, 0 < LO < HI.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Band {
    /// Lowest bin centre, Hz.
    pub low_hz: f64,
    /// Highest bin centre, Hz.
    pub high_hz: f64,
}

impl FromStr for Band {
    type Err = String;

    fn from_str(text: &str) -> Result<Self, String> {
        let (lo, hi) = text.split_once(':').ok_or_else(|| format!("expected LO:HI in Hz, got `{text}`"))?;
        let number = |s: &str| s.trim().parse::<f64>().map_err(|_| format!("`{s}` in `{text}` is not a number (Hz)"));
        let (low_hz, high_hz) = (number(lo)?, number(hi)?);
        if !(low_hz.is_finite() && high_hz.is_finite() && low_hz > 0.0 && high_hz > low_hz) {
            let c = trackride::numbers::compact;
            return Err(format!("the band needs 0 < LO < HI, got {}:{} Hz", c(low_hz), c(high_hz)));
        }
        Ok(Band { low_hz, high_hz })
    }
}

/// Parses `LO:HI` (Hz) of `--band` (the value parser of the study commands' bands).
pub fn parse_band(text: &str) -> Result<(f64, f64), String> {
    text.parse::<Band>().map(|b| (b.low_hz, b.high_hz))
}

fn bad(m: impl Into<String>) -> CliError {
    CliError::BadInput(m.into())
}

/// A terrain spectrum by name or CSV path ([`TerrainSpectrum::load`]), scaled, its warnings
/// printed.
pub fn terrain(name: &str, scale: f64) -> Result<TerrainSpectrum, CliError> {
    crate::inputs::register_name(name);
    let spectrum = TerrainSpectrum::load(name).map_err(|e| bad(e.to_string()))?;
    let spectrum = if (scale - 1.0).abs() > 0.0 {
        spectrum.scaled(scale).map_err(|e| bad(format!("--roughness-scale: {e}")))?
    } else {
        spectrum
    };
    crate::warn::spectrum(name, &spectrum);
    Ok(spectrum)
}

/// The message of a refused or failed random-terrain workflow: `speeds` names the flag of the
/// speeds, `terrain` the terrain given.
pub fn random_error(e: RandomRequestError, speeds: &str, terrain: &str) -> CliError {
    use RandomRequestError as E;
    let c = trackride::numbers::compact;
    match e {
        E::Linearization(l @ LinearizationError::FrictionBand { .. }) => bad(format!("--friction-band {}", l.reason())),
        E::MaxFrequency { .. } => bad(format!("--max-hz {}", e.reason())),
        E::HarmonicAmplitude { .. } => bad(format!("--amplitude-m {}", e.reason())),
        E::BandOutsideBins { low_hz, high_hz, .. } => {
            bad(format!("--band {}:{} {} (raise --max-hz?)", c(low_hz), c(high_hz), e.reason()))
        }
        E::BandWithoutBin { low_hz, high_hz, .. } => bad(format!("--band {}:{} {}", c(low_hz), c(high_hz), e.reason())),
        E::NoSpeed => bad(format!("{speeds}: give at least one speed")),
        E::Speed(s) => super::speed_error(speeds, &s),
        E::Random(r @ RandomError::OutsideSpectrum(_)) => bad(format!("terrain {terrain}: {r}")),
        E::Random(r) => r.into(),
        E::Quality(q) => q.into(),
        E::Output { reason, .. } => CliError::Failure(reason.to_string()),
        E::NonFiniteSpectrum { .. } => CliError::Failure(e.to_string()),
        E::Linearization(_) => bad(e.to_string()),
    }
}

/// Checks the tabulated spectrum `spectrum` (terrain `name`) against the bins of `options` at
/// each of `speeds_kmh` (km/h): bad input if at some speed no bin gets terrain input, a warning
/// on stderr if some bins fall outside it. Nothing for a power law.
pub fn check_coverage(
    name: &str,
    spectrum: &TerrainSpectrum,
    speeds_kmh: &[f64],
    options: &RandomOptions,
) -> Result<(), CliError> {
    let speeds: Vec<Speed> = speeds_kmh.iter().map(|v| Speed::from_kmh(*v)).collect();
    let warnings = trackride::random_response::request::check_coverage(spectrum, &speeds, options)
        .map_err(|e| random_error(e, "--speeds", name))?;
    crate::warn::print(&format!("terrain `{name}`: "), &warnings);
    Ok(())
}

/// Checks `--max-hz` (Hz): 10..1000, so that the 0.1–10 Hz band lies within the bins.
pub fn check_max_hz(max_hz: f64) -> Result<(), CliError> {
    trackride::random_response::request::check_max_hz(max_hz).map_err(|e| random_error(e, "", ""))
}

/// Checks each `--band` LO:HI (Hz) against the 0.1 Hz bins up to `max_hz` (Hz): within them,
/// and holding at least one bin centre.
pub fn check_bands(bands: &[(f64, f64)], max_hz: f64) -> Result<(), CliError> {
    let step = RandomOptions::default().step_hz;
    trackride::random_response::request::check_bands(bands, step, max_hz).map_err(|e| random_error(e, "", ""))
}

impl RandomArgs {
    /// The flag of the speeds.
    fn speeds_flag(&self) -> &'static str {
        if self.speeds.is_some() { "--speeds" } else { "--speed-kmh" }
    }

    fn error(&self, e: RandomRequestError) -> CliError {
        random_error(e, self.speeds_flag(), &self.terrain)
    }

    /// The library's ride request of these arguments.
    fn ride_request(&self) -> Result<RideRequest, CliError> {
        let speeds = self.speeds.as_ref().map_or_else(|| vec![self.speed_kmh], |g| g.0.clone());
        Ok(RideRequest {
            speeds: speeds.into_iter().map(Speed::from_kmh).collect(),
            max_hz: self.max_hz,
            bands: self.bands.iter().map(|b| (b.low_hz, b.high_hz)).collect(),
            linearization: self.linearization.reading(self.amplitude_m)?,
            friction_band_m_per_s: self.friction_band,
        })
    }

    /// The library's spectra request of these arguments (at `--speed-kmh`).
    fn spectra_request(&self) -> Result<SpectraRequest, CliError> {
        Ok(SpectraRequest {
            speed: Speed::from_kmh(self.speed_kmh),
            max_hz: self.max_hz,
            linearization: self.linearization.reading(self.amplitude_m)?,
            friction_band_m_per_s: self.friction_band,
            ..SpectraRequest::default()
        })
    }

    /// What `command` ran with these arguments, for the outputs' headers.
    fn run_info(&self, command: &str, vehicle: &str) -> RunInfo {
        let terrain = if self.roughness_scale == 1.0 {
            self.terrain.clone()
        } else {
            format!("{} × roughness {}", self.terrain, self.roughness_scale)
        };
        let speeds = match &self.speeds {
            Some(g) => {
                format!("{} km/h ({} speeds)", g.0.iter().map(|v| sig(*v, 4)).collect::<Vec<_>>().join(", "), g.0.len())
            }
            None => format!("{} km/h", self.speed_kmh),
        };
        let reading = match (self.linearization, self.amplitude_m) {
            (LinearizationChoice::Harmonic, a) => {
                format!("harmonic, amplitude {} m", a.unwrap_or(HARMONIC_AMPLITUDE_M))
            }
            (c, _) => format!("{c:?}").to_lowercase(),
        };
        self.target
            .run_info(command, vehicle)
            .with("terrain", terrain)
            .with("speed", speeds)
            .with("nonlinearities", format!("{reading} linearization, friction band {} m/s", self.friction_band))
            .with("bins", format!("0.1 Hz, 0.1-{} Hz", self.max_hz))
    }
}

/// The JSON document of `ride`: what was run and the library's report.
#[derive(Serialize)]
struct RideJson<'a> {
    run: serde_json::Value,
    vehicle: &'a str,
    model: &'a str,
    terrain: &'a str,
    #[serde(flatten)]
    report: &'a RideReport,
}

/// Runs `ride`: absorbed power (0.1–10 Hz and 0.1 Hz to `--max-hz` bands, and the `--band`s)
/// and ISO 2631-1 weighted rms (0.1 Hz to `--max-hz`) per speed; every output says which band
/// each number covers.
pub fn run_ride(args: &RandomArgs) -> CliResult {
    check_plot(args)?;
    let vehicle = args.target.load_vehicle()?;
    args.target.warn_frequency_domain(args.linearization != LinearizationChoice::Linear);
    let model = args.target.build(&vehicle)?;
    let spectrum = terrain(&args.terrain, args.roughness_scale)?;
    let request = args.ride_request()?;
    let warnings = request.check(&spectrum).map_err(|e| args.error(e))?;
    crate::warn::print(&format!("terrain `{}`: ", args.terrain), &warnings);
    let report = request.run(&model, &spectrum).map_err(|e| args.error(e))?;
    let run = args.run_info("ride", &vehicle.name);
    if let Some(path) = &args.plot {
        let what = format!("{} Model {}, {}", vehicle.name, args.target.model, args.terrain);
        trackride_report::charts::ride_chart(&what, &report.results, args.speeds.is_some())
            .with_footer(run.line())
            .write(path)?;
    }
    match args.format {
        Format::Json => print(&json(&RideJson {
            run: run.json(),
            vehicle: &vehicle.name,
            model: args.target.model.as_str(),
            terrain: &args.terrain,
            report: &report,
        })?),
        Format::Table | Format::Csv => {
            let t = ride_table(&report.results, &args.bands);
            if args.format == Format::Csv {
                print(&table_with_run(Format::Csv, &run, &t))
            } else {
                let head = format!(
                    "{}\nabsorbed power over bin centres: *_10hz_w 0.1-10 Hz, vertical_w/horizontal_w/total_w and the ISO rms 0.1-{} Hz{}\n",
                    run.line(),
                    args.max_hz,
                    if args.bands.is_empty() { "" } else { ", *_LO_HIhz_w LO-HI Hz" }
                );
                print(&(head + &t.to_text()))
            }
        }
    }
}

/// The table of `ride`: one row per speed, the `--band`s (`bands`) last.
fn ride_table(results: &[RideAtSpeed], bands: &[Band]) -> TextTable {
    let mut t = TextTable::new(&[
        "speed_kmh",
        "vertical_10hz_w",
        "horizontal_10hz_w",
        "total_10hz_w",
        "vertical_w",
        "horizontal_w",
        "total_w",
        "iso_wk_m_s2",
        "iso_wd_m_s2",
        "converged",
    ]);
    for b in bands {
        for axis in ["vertical", "horizontal", "total"] {
            t.header.push(format!("{axis}_{}_{}hz_w", b.low_hz, b.high_hz));
        }
    }
    for r in results {
        let q = &r.quality;
        let mut row = vec![
            sig(q.speed_kmh, 3),
            sig(r.vertical_10hz_w, 4),
            sig(r.horizontal_10hz_w, 4),
            sig(r.total_10hz_w, 4),
            sig(q.vertical_w, 4),
            sig(q.horizontal_w, 4),
            sig(q.total_w, 4),
            sig(q.iso_vertical_wk_m_s2, 4),
            sig(q.iso_horizontal_wd_m_s2, 4),
            q.converged.to_string(),
        ];
        for b in &q.bands[2..] {
            row.extend([sig(b.vertical_w, 4), sig(b.horizontal_w, 4), sig(b.total_w, 4)]);
        }
        t.push(row);
    }
    t
}

/// The JSON document of `psd`: what was run and the library's spectra.
#[derive(Serialize)]
struct PsdJson<'a> {
    run: serde_json::Value,
    vehicle: &'a str,
    model: &'a str,
    terrain: &'a str,
    speed_kmh: f64,
    #[serde(flatten)]
    spectra: &'a ResponseSpectra,
}

/// Runs `psd`: response spectra of the driver's accelerations and the hull coordinates.
pub fn run_psd(args: &RandomArgs) -> CliResult {
    check_plot(args)?;
    if !args.bands.is_empty() {
        return Err(bad("--band applies to `trackride ride` (absorbed power), not to `psd`"));
    }
    let vehicle = args.target.load_vehicle()?;
    args.target.warn_frequency_domain(args.linearization != LinearizationChoice::Linear);
    let model = args.target.build(&vehicle)?;
    let spectrum = terrain(&args.terrain, args.roughness_scale)?;
    let request = args.spectra_request()?;
    let error = |e| random_error(e, "--speed-kmh", &args.terrain);
    crate::warn::print(&format!("terrain `{}`: ", args.terrain), &request.check(&spectrum).map_err(error)?);
    let spectra = request.run(&model, &spectrum).map_err(error)?;
    let run = args.run_info("psd", &vehicle.name);
    if let Some(path) = &args.plot {
        let names = [
            "driver vertical (m/s²)²/Hz",
            "driver fore-aft (m/s²)²/Hz",
            "hull bounce (m/s²)²/Hz",
            "hull pitch (rad/s²)²/Hz",
        ];
        let series = names
            .iter()
            .zip(&spectra.outputs)
            .enumerate()
            .map(|(k, (name, o))| {
                let points = spectra.frequencies_hz.iter().copied().zip(o.acceleration_psd.iter().copied()).collect();
                Series::line(*name, points, k)
            })
            .collect();
        Chart::new(
            format!("{} Model {}, {} at {} km/h", vehicle.name, args.target.model, args.terrain, args.speed_kmh),
            Axis::linear("frequency (Hz)"),
            Axis::log("acceleration PSD"),
            series,
        )
        .with_footer(run.line())
        .write(path)?;
    }
    match args.format {
        Format::Json => print(&json(&PsdJson {
            run: run.json(),
            vehicle: &vehicle.name,
            model: args.target.model.as_str(),
            terrain: &args.terrain,
            speed_kmh: args.speed_kmh,
            spectra: &spectra,
        })?),
        _ => {
            let mut t = TextTable::new(&[
                "frequency_hz",
                "input_m2_hz",
                "driver_vertical_acc",
                "driver_longitudinal_acc",
                "hull_bounce_acc",
                "hull_pitch_acc",
            ]);
            for (j, f) in spectra.frequencies_hz.iter().enumerate() {
                let mut row = vec![sig(*f, 3), sig(spectra.input_psd_m2_per_hz[j], 4)];
                row.extend(spectra.outputs.iter().map(|o| sig(o.acceleration_psd[j], 4)));
                t.push(row);
            }
            print(&table_with_run(args.format, &run, &t))
        }
    }
}

fn check_plot(args: &RandomArgs) -> Result<(), CliError> {
    args.plot.as_deref().map_or(Ok(()), |p| Ok(crate::plot::file_kind(p).map(|_| ())?))
}

/// `terrain` actions.
#[derive(clap::Subcommand)]
pub enum TerrainAction {
    /// The built-in terrain spectra.
    List,
    /// Synthesize a random profile with the spectrum (CSV for `transient --profile`).
    Synth(crate::commands::study::SynthArgs),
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
        TerrainAction::Synth(args) => crate::commands::study::run_synth(args),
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
                trackride_report::charts::spectrum_chart(name, &s, &frequencies.0).write(path)?;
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
