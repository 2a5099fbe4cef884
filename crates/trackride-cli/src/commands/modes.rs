//! `trackride modes`: natural frequencies, damping and mode shapes.

use crate::commands::{ModelArgs, damping_label, json, parse_damping};
use crate::fail::CliResult;
use crate::output::{Format, TextTable, print, sig, table_with_run};
use serde::Serialize;
use trackride::modal;
use trackride::model::LinearDamping;
use trackride_report::records::ModeRecord;

/// Options of `trackride modes`.
#[derive(clap::Args)]
pub struct Args {
    /// Vehicle, model and overrides.
    #[command(flatten)]
    pub target: ModelArgs,
    /// Shock-absorber damping for the damped modes: `nominal`, `none` or a constant N·s/m.
    #[arg(long, default_value = "nominal", allow_hyphen_values = true, value_parser = parse_damping)]
    pub damping: LinearDamping,
    /// Output format.
    #[arg(long, value_enum, default_value = "table")]
    pub format: Format,
    /// Also draw the mode shapes to FILE.png or FILE.svg (800×500).
    #[arg(long, value_name = "FILE")]
    pub plot: Option<std::path::PathBuf>,
}

/// The stable JSON document of `modes` (documented in the README).
#[derive(Serialize)]
struct ModesJson<'a> {
    run: serde_json::Value,
    vehicle: &'a str,
    model: &'a str,
    damping: String,
    coordinates: Vec<String>,
    modes: Vec<ModeRecord>,
}

/// Runs `modes`.
pub fn run(args: &Args) -> CliResult {
    let vehicle = args.target.load_vehicle()?;
    args.target.warn_frequency_domain(false);
    let model = args.target.build(&vehicle)?;
    if let Some(path) = &args.plot {
        crate::plot::file_kind(path)?;
    }
    let modes = modal::modes(&crate::commands::linear_model(&model, args.damping)?)?;
    let run = args.target.run_info("modes", &vehicle.name).with("damping", damping_label(args.damping));
    if let Some(path) = &args.plot {
        trackride_report::charts::mode_chart(&vehicle.name, args.target.model, &model.coordinate_names(), &modes)
            .with_footer(run.line())
            .write(path)?;
    }
    match args.format {
        Format::Json => {
            let doc = ModesJson {
                run: run.json(),
                vehicle: &vehicle.name,
                model: args.target.model.as_str(),
                damping: damping_label(args.damping),
                coordinates: model.coordinate_names(),
                modes: modes.iter().map(ModeRecord::from).collect(),
            };
            print(&json(&doc)?)
        }
        Format::Table | Format::Csv => {
            let mut t =
                TextTable::new(&["index", "label", "undamped_hz", "damped_label", "damped_hz", "damping_ratio"]);
            for m in &modes {
                let j = ModeRecord::from(m);
                let damped = if j.overdamped {
                    "overdamped".to_string()
                } else {
                    j.damped_hz.map(|f| sig(f, 5)).unwrap_or("-".into())
                };
                t.push(vec![
                    j.index.to_string(),
                    j.label,
                    sig(j.undamped_hz, 5),
                    j.damped_label.unwrap_or("-".into()),
                    damped,
                    j.damping_ratio.map(|z| sig(z, 3)).unwrap_or("-".into()),
                ]);
            }
            print(&table_with_run(args.format, &run, &t))
        }
    }
}
