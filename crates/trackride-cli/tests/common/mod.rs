//! Helpers shared by the integration tests of the `trackride` executable.
#![allow(dead_code, missing_docs)]

use std::path::PathBuf;
use std::process::{Command, Output};

/// Runs the executable with `args`.
pub fn trackride(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_trackride")).args(args).output().expect("run trackride")
}

pub fn stdout(out: &Output) -> String {
    String::from_utf8_lossy(&out.stdout).into_owned()
}

pub fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

/// Runs the executable, asserts success and returns its standard output.
pub fn ok(args: &[&str]) -> String {
    let out = trackride(args);
    assert!(out.status.success(), "trackride {args:?} failed: {}", stderr(&out));
    stdout(&out)
}

/// An empty scratch directory, unique to this test binary, process and `name`.
pub fn scratch(name: &str) -> PathBuf {
    let dir =
        std::env::temp_dir().join(format!("trackride-{}-{}-{name}", env!("CARGO_CRATE_NAME"), std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// A small sweep (without `--shard` and `--out`): 2 × 2 parameter values, 2 terrains, 4 speeds
/// (32 cases), linear model.
pub const SMALL_SWEEP: [&str; 17] = [
    "sweep",
    "--vehicle",
    "m113a2",
    "--model",
    "II",
    "--vary",
    "shock_absorbers[1].c1_ns_per_m=30000:60000:2",
    "--vary",
    "track.inter_wheel_stiffness_n_per_m=40000:90000:2",
    "--terrains",
    "pasture,plowed-field",
    "--speeds",
    "5:20:5",
    "--metrics",
    "total_w,pitch_hz",
    "--linearization",
    "linear",
];

/// `text` without the line that says what was run (`trackride 0.1.0 …` above a table,
/// `# trackride 0.1.0 …` above CSV), which every output starts with.
pub fn without_run(text: &str) -> String {
    let mut lines = text.lines().peekable();
    if lines.peek().is_some_and(|l| l.starts_with("trackride ") || l.starts_with("# trackride ")) {
        lines.next();
    }
    lines.map(|l| format!("{l}\n")).collect()
}
