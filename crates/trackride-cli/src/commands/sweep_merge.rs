//! `trackride sweep-merge`: the shard files of one sweep merged into its result file.

use crate::fail::{CliResult, bad};
use crate::sweep_file::{Cell, FileFormat, Identity, Kind, Row, SweepTable};
use std::collections::BTreeMap;
use std::path::PathBuf;

/// Options of `trackride sweep-merge`.
#[derive(Debug, Clone, clap::Args)]
pub struct MergeArgs {
    /// Shard files written by `sweep --shard i/N`, CSV or Parquet (recognized by their content).
    #[arg(required = true)]
    pub files: Vec<PathBuf>,
    /// Merged file: CSV, or Parquet for a `.parquet` name (needs the `parquet` feature).
    #[arg(long)]
    pub out: PathBuf,
    /// Write OUT as a plain CSV (the header and the rows only) and the identity, run line and
    /// SHA-256 to the sidecar OUT.meta.json.
    #[arg(long)]
    pub plain_csv: bool,
}

/// Runs `sweep-merge`: joins shard files, checking that they belong to one sweep and that no
/// case is missing or duplicated.
pub fn run_merge(args: &MergeArgs) -> CliResult {
    let format = match FileFormat::for_output(&args.out)? {
        FileFormat::Parquet if args.plain_csv => {
            return Err(bad(format!("--plain-csv needs a CSV output, not {}", args.out.display())));
        }
        _ if args.plain_csv => {
            crate::sweep_file::check_plain_output(&args.out)?;
            FileFormat::PlainCsv
        }
        f => f,
    };
    let mut run: Option<String> = None;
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
        // The run line of the first file that has one (the shards' differ at most in how they
        // name the same files).
        run = run.or(table.run);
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
        run,
    };
    crate::sweep_file::write(&args.out, &merged, format)?;
    crate::output::note(&format!("merged {cases} cases from {} files into {}\n", args.files.len(), args.out.display()))
}
