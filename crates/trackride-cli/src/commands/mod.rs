//! One module per command.

pub mod frf;
pub mod harmonic;
pub mod laws;
pub mod modes;
pub mod reproduce;
pub mod ride;
pub mod study;
pub mod transient;
pub mod vehicle;

use crate::fail::CliError;
use trackride::model::{LinearDamping, LinkageReading, ModelKind};

/// Parses `--model`.
pub fn parse_model(s: &str) -> Result<ModelKind, String> {
    s.parse().map_err(|e: trackride::model::ModelError| e.to_string())
}

/// Parses `--damping`: `nominal` (C̄1 of each shock absorber, eq 4.37), `none`, or a constant
/// coefficient in N·s/m at every damped station (finite, not negative).
pub fn parse_damping(s: &str) -> Result<LinearDamping, String> {
    match s {
        "nominal" => Ok(LinearDamping::Nominal),
        "none" | "0" => Ok(LinearDamping::Undamped),
        _ => match s.parse::<f64>() {
            Ok(c) if c.is_finite() && c >= 0.0 => Ok(LinearDamping::Constant(c)),
            Ok(c) if c.is_finite() => {
                Err(format!("a damping coefficient must not be negative, got {} N·s/m", trackride::numbers::compact(c)))
            }
            Ok(_) => {
                Err(format!("`{s}` is not a finite number: give `nominal`, `none` or a damping coefficient in N·s/m"))
            }
            Err(_) => Err(format!("`{s}` is not `nominal`, `none` or a non-negative damping coefficient in N·s/m")),
        },
    }
}

/// The range a numeric flag's value must lie in ([`Number`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Range {
    /// Finite and above zero.
    Positive,
    /// Finite and not below zero.
    NonNegative,
    /// A speed: [`trackride::random_response::MIN_SPEED_KMH`] ≤ V ≤ [`trackride::random_response::MAX_SPEED_KMH`] km/h.
    Speed,
}

/// The value parser of every numeric flag (`value_parser = Number::positive("m")`): a number
/// written as Rust reads it (`-5`, `1e-3`; with `allow_hyphen_values` a leading `-` is a value,
/// not a flag), refused (exit 2) when it is not a finite number (`nan`, `inf`, `-inf`, `1e999`)
/// or lies outside its [`Range`], with the flag and the unit named: "--speed-kmh must be
/// positive, got -5 km/h".
#[derive(Debug, Clone, Copy)]
pub struct Number {
    range: Range,
    unit: &'static str,
}

impl Number {
    /// A finite number above zero in `unit`.
    pub fn positive(unit: &'static str) -> Self {
        Number { range: Range::Positive, unit }
    }

    /// A finite number not below zero in `unit`.
    pub fn non_negative(unit: &'static str) -> Self {
        Number { range: Range::NonNegative, unit }
    }

    /// A speed in km/h, [`trackride::random_response::MIN_SPEED_KMH`] ≤ V ≤ [`trackride::random_response::MAX_SPEED_KMH`].
    pub fn speed() -> Self {
        Number { range: Range::Speed, unit: "km/h" }
    }

    /// Checks `text`, the value of `flag`: the number, or the message naming the flag.
    pub fn check(&self, flag: &str, text: &str) -> Result<f64, String> {
        use trackride::numbers::compact;
        let unit = if self.unit.is_empty() { String::new() } else { format!(" {}", self.unit) };
        let x: f64 =
            text.trim().parse().map_err(|_| format!("{flag}: `{text}` is not a number{}", in_unit(self.unit)))?;
        if !x.is_finite() {
            return Err(format!("{flag} must be a finite number{}, got `{text}`", in_unit(self.unit)));
        }
        let reason = match self.range {
            Range::Positive => (x <= 0.0).then(|| format!("must be positive, got {}{unit}", compact(x))),
            Range::NonNegative => (x < 0.0).then(|| format!("must not be negative, got {}{unit}", compact(x))),
            Range::Speed => trackride::random_response::check_speed_kmh(x).err(),
        };
        match reason {
            Some(r) => Err(format!("{flag} {r}")),
            None => Ok(x),
        }
    }
}

/// Narrowest friction band the frequency domain takes, m/s: its equivalent damping of a
/// Coulomb friction F is up to F/v_f, which beyond this leaves the range a solve can resolve
/// (1e-308 m/s made it infinite). The time domain takes narrower bands and stops, naming the
/// friction, when they stall the integration.
pub const MIN_LINEARIZED_FRICTION_BAND_M_PER_S: f64 = 1e-9;

/// Checks `--friction-band` (m/s) of a frequency-domain analysis: finite and at least
/// [`MIN_LINEARIZED_FRICTION_BAND_M_PER_S`] (bad input, exit 2, otherwise).
pub fn check_linearized_friction_band(band: f64) -> Result<(), CliError> {
    use trackride::numbers::compact;
    if band.is_finite() && band >= MIN_LINEARIZED_FRICTION_BAND_M_PER_S {
        return Ok(());
    }
    let why = if band.is_finite() && band > 0.0 {
        format!("at least {} m/s in the frequency domain", compact(MIN_LINEARIZED_FRICTION_BAND_M_PER_S))
    } else {
        "positive".to_string()
    };
    Err(CliError::BadInput(format!("--friction-band must be {why}, got {} m/s", compact(band))))
}

/// Checks every speed (km/h) of the flag `flag` (e.g. `--speeds`): finite, positive and at most
/// [`trackride::random_response::MAX_SPEED_KMH`] (bad input, exit 2, otherwise).
pub fn check_speeds(flag: &str, speeds: &[f64]) -> Result<(), CliError> {
    for &v in speeds {
        trackride::random_response::check_speed_kmh(v)
            .map_err(|r| CliError::BadInput(format!("{flag}: a speed {r}")))?;
    }
    Ok(())
}

/// ` (in m)` for a message, or nothing without a unit.
fn in_unit(unit: &str) -> String {
    if unit.is_empty() { String::new() } else { format!(" (in {unit})") }
}

impl clap::builder::TypedValueParser for Number {
    type Value = f64;

    fn parse_ref(
        &self,
        cmd: &clap::Command,
        arg: Option<&clap::Arg>,
        value: &std::ffi::OsStr,
    ) -> Result<f64, clap::Error> {
        let flag = arg.and_then(|a| a.get_long()).map_or_else(|| "the value".to_string(), |l| format!("--{l}"));
        let text = value.to_string_lossy();
        self.check(&flag, &text).map_err(|m| cmd.clone().error(clap::error::ErrorKind::ValueValidation, m))
    }
}

/// The linear model of `model` with `damping`, refused as bad input (exit 2) when one of its
/// matrices holds a non-finite entry: a `--damping` coefficient (N·s/m) or a vehicle value so
/// large that the matrices overflow the floating-point range.
pub fn linear_model(
    model: &trackride::model::RideModel,
    damping: LinearDamping,
) -> Result<trackride::model::LinearModel, CliError> {
    let lin = model.linear(damping);
    let bad = |m: &trackride::numeric::linalg::Matrix| m.iter().any(|x| !x.is_finite());
    if bad(&lin.damping) {
        return Err(CliError::BadInput(match damping {
            LinearDamping::Constant(c) => format!(
                "--damping {} N·s/m is beyond the floating-point range: the damping matrix it gives (both sides, \
                 times the damper levers squared) is not finite",
                trackride::numbers::compact(c)
            ),
            _ => "the damping matrix is not finite: a shock absorber's damping is beyond the floating-point range"
                .to_string(),
        }));
    }
    for (name, m) in [("mass", &lin.mass), ("stiffness", &lin.stiffness), ("input", &lin.input)] {
        if bad(m) {
            return Err(CliError::BadInput(format!(
                "the {name} matrix of the model is not finite: a vehicle value is beyond the floating-point range"
            )));
        }
    }
    Ok(lin)
}

/// Describes the damping choice for output.
pub fn damping_label(d: LinearDamping) -> String {
    match d {
        LinearDamping::Nominal => "nominal (C1bar = (C1+C3)/2 of each shock absorber)".into(),
        LinearDamping::Constant(c) => format!("constant {c} N s/m at the damped stations"),
        LinearDamping::Undamped => "none".into(),
    }
}

/// Turns a serialization failure into a CLI failure.
pub fn json<T: serde::Serialize>(value: &T) -> Result<String, CliError> {
    serde_json::to_string_pretty(value)
        .map(|s| s + "\n")
        .map_err(|e| CliError::Failure(format!("cannot encode JSON: {e}")))
}

/// A list of values from `start:stop:step` or `a,b,c`.
#[derive(Debug, Clone, PartialEq)]
pub struct Grid(pub Vec<f64>);

/// Parses a grid `start:stop:step` (inclusive of `stop` within round-off) or a comma list.
pub fn parse_grid(s: &str) -> Result<Grid, String> {
    parse_values(s).map(Grid)
}

fn parse_values(s: &str) -> Result<Vec<f64>, String> {
    let bad = || format!("`{s}` is not a grid start:stop:step or a list a,b,c of numbers");
    let parts: Vec<&str> = s.split(':').collect();
    if parts.len() == 3 {
        let v: Vec<f64> = parts.iter().map(|p| p.trim().parse::<f64>()).collect::<Result<_, _>>().map_err(|_| bad())?;
        let (start, stop, step) = (v[0], v[1], v[2]);
        if !(start.is_finite() && stop.is_finite() && step.is_finite() && step > 0.0 && stop >= start) {
            return Err(format!("grid `{s}`: need finite start <= stop and step > 0"));
        }
        let count = ((stop - start) / step + 1e-9).floor() as usize + 1;
        if count > 1_000_000 {
            return Err(format!("grid `{s}` has more than a million points"));
        }
        return Ok((0..count).map(|k| start + k as f64 * step).collect());
    }
    let values: Vec<f64> =
        s.split(',').map(|p| p.trim().parse::<f64>().map_err(|_| bad())).collect::<Result<_, _>>()?;
    match values.iter().find(|v| !v.is_finite()) {
        Some(v) => Err(format!("`{s}`: {} is not a finite number", trackride::numbers::compact(*v))),
        None => Ok(values),
    }
}

/// A progress bar on stderr (drawn only when stderr is a terminal).
pub fn progress(len: u64, what: &str) -> indicatif::ProgressBar {
    let bar = indicatif::ProgressBar::new(len);
    if let Ok(style) = indicatif::ProgressStyle::with_template("{msg} [{bar:30}] {pos}/{len} eta {eta}") {
        bar.set_style(style);
    }
    bar.set_message(what.to_string());
    bar
}

/// Seconds between two progress lines of a long run when stderr is not a terminal; the
/// environment variable `TRACKRIDE_PROGRESS_INTERVAL_S` changes it (for tests).
pub const PROGRESS_LINE_INTERVAL_S: f64 = 5.0;

/// Progress of one long integration on stderr: on a terminal the indicatif bar (after the
/// first second); otherwise a line every [`PROGRESS_LINE_INTERVAL_S`] seconds, e.g.
/// `transient: t = 2.31 of 6.00 s simulated, 1.2e6 steps, 12 s elapsed` (a run shorter than
/// that prints none). Feed it the library's [`trackride::transient::integrate::Progress`].
pub struct RunProgress {
    what: &'static str,
    terminal: bool,
    interval_s: f64,
    bar: indicatif::ProgressBar,
    shown: bool,
    next_line_s: f64,
}

impl RunProgress {
    /// Progress of the run called `what` (the line's prefix).
    pub fn new(what: &'static str) -> Self {
        use std::io::IsTerminal;
        let interval_s = std::env::var("TRACKRIDE_PROGRESS_INTERVAL_S")
            .ok()
            .and_then(|v| v.parse::<f64>().ok())
            .filter(|v| v.is_finite() && *v >= 0.0)
            .unwrap_or(PROGRESS_LINE_INTERVAL_S);
        let bar = indicatif::ProgressBar::hidden();
        bar.set_length(1000);
        RunProgress {
            what,
            terminal: std::io::stderr().is_terminal(),
            interval_s,
            bar,
            shown: false,
            next_line_s: interval_s,
        }
    }

    /// Reports `p`.
    pub fn update(&mut self, p: &trackride::transient::integrate::Progress) {
        if self.terminal {
            // Only runs longer than a second get a bar.
            if !self.shown && p.elapsed_s > 1.0 {
                self.bar.set_draw_target(indicatif::ProgressDrawTarget::stderr());
                self.shown = true;
            }
            self.bar.set_position((1000.0 * p.time_s / p.end_s.max(f64::MIN_POSITIVE)) as u64);
        } else if p.elapsed_s >= self.next_line_s {
            eprintln!(
                "{}: t = {:.2} of {:.2} s simulated, {} steps, {:.1} s elapsed",
                self.what,
                p.time_s,
                p.end_s,
                trackride::transient::stiffness::short(p.steps as f64),
                p.elapsed_s
            );
            while self.next_line_s <= p.elapsed_s {
                self.next_line_s += self.interval_s.max(1e-3);
            }
        }
    }

    /// Clears the bar.
    pub fn finish(&self) {
        self.bar.finish_and_clear();
    }
}

/// Parses `--set FIELD=VALUE`.
pub fn parse_override(s: &str) -> Result<trackride::vehicle::Override, String> {
    s.parse().map_err(|e: trackride::vehicle::OverrideError| e.to_string())
}

/// Loads a vehicle (preset or file) and applies the `--set` overrides.
pub fn load_vehicle(
    name: &str,
    sets: &[trackride::vehicle::Override],
) -> Result<trackride::vehicle::Vehicle, CliError> {
    crate::inputs::register_name(name);
    let vehicle = trackride::vehicle::Vehicle::load(name)?;
    let vehicle = if sets.is_empty() {
        vehicle
    } else {
        vehicle.with_overrides(sets).map_err(|e| CliError::BadInput(e.to_string()))?
    };
    crate::warn::vehicle(&vehicle);
    Ok(vehicle)
}

/// The vehicle, model and `--set` overrides every analysis command takes.
#[derive(Debug, Clone, clap::Args)]
pub struct ModelArgs {
    /// Preset name or path of a vehicle TOML file.
    #[arg(long)]
    pub vehicle: String,
    /// Model: I, II, III or IV (or 1..4).
    #[arg(long, value_parser = parse_model)]
    pub model: ModelKind,
    /// Override a field of the vehicle description (repeatable), e.g.
    /// `stations[*].trailing_arm.k_theta_nm_per_rad=9000` or `shock_absorbers[1].stations=[1,2,4,5]`.
    /// A field the model never reads is refused (naming the field it reads).
    #[arg(long = "set", value_parser = parse_override)]
    pub sets: Vec<trackride::vehicle::Override>,
    /// How the trailing arms' shock absorbers stroke (Models III/IV): `physical` (one lever about
    /// the torsion bar) or `thesis` (a reading of the thesis's published numbers, not physics:
    /// see docs/thesis-reading.md#damper-lever).
    #[arg(long, default_value = "physical", value_parser = parse_linkage_reading)]
    pub linkage_reading: LinkageReading,
}

/// Parses `--linkage-reading`.
pub fn parse_linkage_reading(s: &str) -> Result<LinkageReading, String> {
    s.parse().map_err(|e: trackride::ParseError| e.to_string())
}

impl ModelArgs {
    /// Loads the vehicle, refuses `--set` overrides of fields the model never reads, applies the
    /// others and prints the vehicle's warnings.
    pub fn load_vehicle(&self) -> Result<trackride::vehicle::Vehicle, CliError> {
        let base = trackride::vehicle::Vehicle::load(&self.vehicle)?;
        trackride::model::read_fields::check_read_by(&self.sets, &base, self.model, self.linkage_reading)
            .map_err(|e| CliError::BadInput(e.to_string()))?;
        load_vehicle(&self.vehicle, &self.sets)
    }

    /// Builds the model of `vehicle` with the chosen linkage reading and prints its warnings.
    pub fn build(&self, vehicle: &trackride::vehicle::Vehicle) -> Result<trackride::model::RideModel, CliError> {
        let built = trackride::model::RideModel::with_linkage_reading(vehicle, self.model, self.linkage_reading)?;
        crate::warn::model(&built);
        Ok(built)
    }

    /// Warns (stderr) about `--set` overrides that a frequency-domain analysis reads only
    /// through the symmetric averages of eq 4.37 or not at all: the linear model (modes, linear
    /// frequency response) takes C̄1 = (C1 + C3)/2 only; the locally linearized one (random
    /// response, `--linearize`) C̄1, C̄2 = (C2 + C4)/2 and the break velocity vp1, never vp2.
    pub fn warn_frequency_domain(&self, linearized: bool) {
        for o in &self.sets {
            let field = o.keys().last().copied().unwrap_or_default();
            let note = match (field, linearized) {
                ("vp2_m_per_s", _) => Some(
                    "the compression break velocity vp2 is not used: the frequency domain takes the symmetric averages of eq 4.37 with vp1",
                ),
                ("c1_ns_per_m" | "c3_ns_per_m", _) => Some(
                    "C1 and C3 enter only through their average C1bar = (C1 + C3)/2 (eq 4.37): the asymmetry is lost",
                ),
                ("c2_ns_per_m" | "c4_ns_per_m", true) => {
                    Some("C2 and C4 enter only through their average C2bar = (C2 + C4)/2 (eq 4.37)")
                }
                ("c2_ns_per_m" | "c4_ns_per_m" | "vp1_m_per_s", false) => {
                    Some("the linear model uses the low-velocity slope C1bar only")
                }
                ("friction_n" | "linkage_friction_n", false) => Some("the linear model has no Coulomb friction"),
                _ => None,
            };
            if let Some(note) = note {
                eprintln!("warning: --set {o:#}: {note}; the time domain (`transient`, `harmonic`) reads it as given");
            }
        }
    }
}
