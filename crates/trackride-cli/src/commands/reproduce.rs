//! `trackride reproduce --out DIR`: the thesis comparison as a report directory (rendered by
//! [`trackride_report::reproduce`]).

use crate::fail::CliResult;
use crate::output::print;
use std::path::PathBuf;
use trackride_report::reproduce::{ReportOptions, write_report};

/// Options of `trackride reproduce`.
#[derive(clap::Args)]
pub struct Args {
    /// Directory to write the report into (created if missing).
    #[arg(long)]
    pub out: PathBuf,
    /// Also write each figure as PNG (800×500) beside its SVG in DIR/figures/.
    #[arg(long)]
    pub png_figures: bool,
}

/// Runs `reproduce`.
pub fn run(args: &Args) -> CliResult {
    let report = write_report(&ReportOptions { out: args.out.clone(), png_figures: args.png_figures })?;
    print(&report.text)?;
    print(&format!(
        "report written to {} and {} ({} figures in {})\n",
        report.markdown.display(),
        report.html.display(),
        report.figures,
        report.figures_dir.display()
    ))
}
