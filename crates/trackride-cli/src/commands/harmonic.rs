//! `trackride harmonic`: steady-state amplitudes of the nonlinear model under a simultaneous
//! harmonic input at all wheels, over a list of frequencies (the thesis's Fig 4.18 method).

use super::laws::LawArgs;
use crate::commands::{Grid, ModelArgs, Number, json, parse_grid, progress};
use crate::fail::{CliError, CliResult};
use crate::output::{Format, TextTable, print, sig, table_with_run};
use crate::plot::{Axis, Chart, Series};
use crate::run_info::RunInfo;
use trackride::model::OutputKind;
use trackride::model::forces::Contact;
use trackride::ride::criteria::{SinusoidalComfort, sinusoidal_comfort};
use trackride::transient::TransientError;
use trackride::transient::harmonic::{HarmonicOptions, steady_state_with_progress};

/// Options of `trackride harmonic`.
#[derive(clap::Args)]
pub struct Args {
    /// Vehicle, model and overrides.
    #[command(flatten)]
    pub target: ModelArgs,
    /// Input amplitude at every wheel, m.
    #[arg(long, default_value_t = 0.01, allow_hyphen_values = true, value_parser = Number::positive("m"))]
    pub amplitude: f64,
    /// Frequencies, Hz: start:stop:step or a list.
    #[arg(long, default_value = "0.5:20:0.5", allow_hyphen_values = true, value_parser = parse_grid)]
    pub freqs: Grid,
    /// Outputs (comma-separated), e.g. hull-bounce,pitch-at-first-station,wheel-1,arm-rotation-1.
    #[arg(long, value_delimiter = ',', default_value = "hull-bounce,pitch-at-first-station")]
    pub outputs: Vec<String>,
    /// Relative change between blocks of cycles that counts as steady.
    #[arg(long, default_value_t = 1e-4, allow_hyphen_values = true, value_parser = Number::positive(""))]
    pub tolerance: f64,
    /// Longest simulated time per frequency, s.
    #[arg(long, default_value_t = 60.0, allow_hyphen_values = true, value_parser = Number::positive("s"))]
    pub max_duration: f64,
    /// Nonlinearities (default contact: bilateral, the thesis's assumption).
    #[command(flatten)]
    pub laws: LawArgs,
    /// Also rate the driver's vertical vibration at each frequency by the sinusoidal criteria of
    /// thesis §5.2 (from its fundamental amplitude): Dieckmann's K (0–200 Hz), Janeway's value
    /// over his recommended limit (1–60 Hz; above 1 exceeds it) and the VDI 2057 k-factor with
    /// its Table 5.1 step. The driver's displacement joins the outputs that must settle, so
    /// `settled` and the simulated time may differ from a run without `--comfort`.
    #[arg(long)]
    pub comfort: bool,
    /// Output format.
    #[arg(long, value_enum, default_value = "table")]
    pub format: Format,
    /// Also draw each output's amplitude ratio against frequency to FILE.png or FILE.svg (800×500).
    #[arg(long, value_name = "FILE")]
    pub plot: Option<std::path::PathBuf>,
}

/// Runs `harmonic`.
pub fn run(args: &Args) -> CliResult {
    let vehicle = args.target.load_vehicle()?;
    let model = args.target.build(&vehicle)?;
    let kinds: Vec<OutputKind> =
        args.outputs.iter().map(|s| s.parse::<OutputKind>()).collect::<Result<_, _>>().map_err(CliError::from)?;
    let mut rows: Vec<Vec<f64>> =
        kinds.iter().map(|k| model.output_row(*k)).collect::<Result<_, _>>().map_err(CliError::from)?;
    if args.comfort {
        // The driver's vertical displacement, integrated alongside (last row).
        rows.push(model.output_row(OutputKind::DriverVertical)?);
    }
    let laws = args.laws.laws(Contact::Bilateral).map_err(CliError::BadInput)?;
    if let Some(path) = &args.plot {
        crate::plot::file_kind(path)?;
    }
    if let Some(f) = args.freqs.0.iter().find(|f| !(f.is_finite() && **f > 0.0)) {
        return Err(CliError::BadInput(format!(
            "--freqs: frequencies must be positive, got {} Hz",
            trackride::numbers::compact(*f)
        )));
    }
    let options = HarmonicOptions {
        amplitude_m: args.amplitude,
        laws,
        tolerance: args.tolerance,
        max_duration_s: args.max_duration,
        ..HarmonicOptions::default()
    };
    let run = RunInfo::for_model("harmonic", &args.target, &vehicle.name)
        .with("input", format!("harmonic, amplitude {} m at every wheel, in phase", args.amplitude))
        .with("treatment", laws);
    let bar = progress(args.freqs.0.len() as u64, "harmonic");
    let points = steady_state_with_progress(&model, &rows, &args.freqs.0, &options, &|| bar.inc(1));
    bar.finish_and_clear();
    // A failed solve (too stiff to finish, diverged) exits with 1, a refused option with 2.
    let points = points.map_err(|e| match e {
        TransientError::Invalid { option: "frequency", reason } => CliError::BadInput(format!("--freqs: {reason}")),
        other => CliError::from(other),
    })?;
    let comfort: Vec<SinusoidalComfort> = if args.comfort {
        points.iter().map(|p| sinusoidal_comfort(p.amplitude[kinds.len()], p.frequency_hz)).collect()
    } else {
        Vec::new()
    };
    if let Some(path) = &args.plot {
        let series = kinds
            .iter()
            .enumerate()
            .map(|(j, k)| {
                let points = points.iter().map(|p| (p.frequency_hz, p.amplitude[j] / args.amplitude)).collect();
                Series::line(format!("{k} ({}/m)", k.unit()), points, j)
            })
            .collect();
        Chart::new(
            format!("{} Model {}: nonlinear steady state, input {} m", vehicle.name, args.target.model, args.amplitude),
            Axis::linear("frequency (Hz)"),
            Axis::linear_from_zero("amplitude per input amplitude"),
            series,
        )
        .with_footer(run.line())
        .write(path)?;
    }
    match args.format {
        Format::Json => {
            let mut doc = serde_json::json!({
                "run": run.json(),
                "vehicle": vehicle.name,
                "model": args.target.model.as_str(),
                "amplitude_m": args.amplitude,
                // The amplitudes of "points" follow these outputs (driver-vertical last with --comfort).
                "outputs": kinds
                    .iter()
                    .map(|k| k.to_string())
                    .chain(args.comfort.then(|| OutputKind::DriverVertical.to_string()))
                    .collect::<Vec<_>>(),
                "points": points,
            });
            if args.comfort {
                doc["driver_vertical_comfort"] =
                    serde_json::to_value(&comfort).map_err(|e| CliError::Failure(e.to_string()))?;
            }
            print(&json(&doc)?)
        }
        Format::Table | Format::Csv => {
            let mut header = vec!["frequency_hz".to_string()];
            for k in &kinds {
                header.push(format!("{k}_amplitude_{}", k.unit()));
                header.push(format!("{k}_ratio"));
            }
            if args.comfort {
                for h in ["driver_amplitude_m", "dieckmann_k", "janeway_ratio", "k_factor", "k_step"] {
                    header.push(h.into());
                }
            }
            header.push("settled".into());
            let mut t = TextTable { header, rows: Vec::new() };
            for (i, p) in points.iter().enumerate() {
                let mut row = vec![sig(p.frequency_hz, 4)];
                for a in &p.amplitude[..kinds.len()] {
                    row.push(sig(*a, 5));
                    row.push(sig(a / args.amplitude, 5));
                }
                if let Some(c) = comfort.get(i) {
                    let optional = |v: Option<f64>| v.map_or("-".to_string(), |v| sig(v, 4));
                    row.push(sig(c.peak_displacement_m, 4));
                    row.push(optional(c.dieckmann_k));
                    row.push(optional(c.janeway_ratio));
                    row.push(sig(c.k_factor, 4));
                    row.push(c.k_step.to_string());
                }
                row.push(p.settled.to_string());
                t.push(row);
            }
            print(&table_with_run(args.format, &run, &t))
        }
    }
}
