//! Output files are never lost, mixed or half-written: an output that is an input is refused,
//! output directories are replaced whole (with a manifest), files are replaced atomically
//! keeping their mode (and what is not a regular file is refused), temporaries go on signals
//! and after kills, and an interrupted sweep is completed with `--resume`.
#![cfg(test)]
#![allow(missing_docs)]

mod common;
mod output_checks;

use common::{SMALL_SWEEP, ok, scratch, stderr, trackride};
use output_checks::{check_manifest, entries, temporaries};
use std::os::unix::fs::PermissionsExt;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// Runs trackride, asserts exit code 2 and returns stderr.
fn refused(args: &[&str]) -> String {
    let out = trackride(args);
    assert_eq!(out.status.code(), Some(2), "{args:?}: {}", stderr(&out));
    stderr(&out)
}

fn vehicle_file(dir: &Path, name: &str) -> PathBuf {
    let path = dir.join(name);
    std::fs::write(&path, ok(&["vehicle", "show", "m113a2"])).unwrap();
    path
}

const TINY_SWEEP: [&str; 11] = [
    "sweep",
    "--model",
    "II",
    "--vary",
    "hull.mass_kg=9000:10000:2",
    "--speeds",
    "5",
    "--metrics",
    "total_w",
    "--linearization",
    "linear",
];

fn transient_args(out: &Path) -> Vec<String> {
    ["transient", "--vehicle", "m113a1", "--model", "I", "--obstacle", "semicircle", "--height", "0.1"]
        .iter()
        .map(|a| a.to_string())
        .chain(["--speed-kmh", "15", "--output-interval", "0.005", "--out", s(out)].iter().map(|a| a.to_string()))
        .collect()
}

fn run_strings(args: &[String]) -> std::process::Output {
    trackride(&args.iter().map(String::as_str).collect::<Vec<_>>())
}

#[test]
fn sweep_over_its_vehicle_file_is_refused() {
    let dir = scratch("input_as_output");
    let vehicle = vehicle_file(&dir, "v.toml");
    let original = std::fs::read(&vehicle).unwrap();
    // sweep --out the vehicle file, or a hard link to it.
    let e = refused(&[&TINY_SWEEP[..], &["--vehicle", s(&vehicle), "--out", s(&vehicle)]].concat());
    assert!(e.contains("v.toml") && e.contains("input"), "{e}");
    let link = dir.join("link.csv");
    std::fs::hard_link(&vehicle, &link).unwrap();
    let e = refused(&[&TINY_SWEEP[..], &["--vehicle", s(&vehicle), "--out", s(&link)]].concat());
    assert!(e.contains("link.csv") && e.contains("v.toml") && e.contains("hard link"), "{e}");
    assert_eq!(std::fs::read(&vehicle).unwrap(), original);
}

#[test]
fn terrain_synth_over_its_spectrum_is_refused() {
    let dir = scratch("input_as_output_synth");
    // terrain synth over its spectrum file.
    let spectrum = dir.join("spectrum.csv");
    std::fs::copy(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../trackride/tests/data/terrain_user_spectrum.csv"),
        &spectrum,
    )
    .unwrap();
    let before = std::fs::read(&spectrum).unwrap();
    let e = refused(&["terrain", "synth", s(&spectrum), "--length", "60", "--out", s(&spectrum)]);
    assert!(e.contains("spectrum.csv"), "{e}");
    assert_eq!(std::fs::read(&spectrum).unwrap(), before);
}

#[test]
fn transient_over_its_profile_or_vehicle_is_refused() {
    let dir = scratch("input_as_output_transient");
    let vehicle = vehicle_file(&dir, "v.toml");
    // transient --out its profile, or a directory holding its vehicle.
    let profile = dir.join("bump.csv");
    std::fs::write(&profile, "distance_m,height_m\n0,0\n1,0.05\n2,0\n").unwrap();
    let args = ["transient", "--vehicle", "m113a1", "--model", "I", "--profile", s(&profile), "--speed-kmh", "10"];
    let e = refused(&[&args[..], &["--out", s(&profile)]].concat());
    assert!(e.contains("bump.csv") && e.contains("input"), "{e}");
    assert_eq!(std::fs::read_to_string(&profile).unwrap(), "distance_m,height_m\n0,0\n1,0.05\n2,0\n");
    let e = refused(&[
        "transient",
        "--vehicle",
        s(&vehicle),
        "--model",
        "I",
        "--obstacle",
        "semicircle",
        "--height",
        "0.1",
        "--speed-kmh",
        "10",
        "--out",
        s(&dir),
    ]);
    assert!(e.contains("holds the input") && e.contains("v.toml"), "{e}");
    assert!(vehicle.exists());
}

#[test]
fn plots_studies_shards_and_resume_files_are_inputs_too() {
    let dir = scratch("input_as_output_other");
    // --plot over the vehicle file.
    let plot_vehicle = vehicle_file(&dir, "vehicle.svg");
    let e = refused(&["modes", "--vehicle", s(&plot_vehicle), "--model", "I", "--plot", s(&plot_vehicle)]);
    assert!(e.contains("vehicle.svg"), "{e}");
    // sweep-study over its study file, sweep-merge over a shard, --out over the --resume file.
    let study = dir.join("study.toml");
    std::fs::write(
        &study,
        "name = \"t\"\nvehicle = \"m113a2\"\nmodel = \"II\"\nmetrics = [\"pitch_hz\"]\nspeeds_kmh = [5.0]\n\n[[vary]]\nfield = \"hull.mass_kg\"\nfrom = 9000.0\nto = 10000.0\ncount = 2\n",
    )
    .unwrap();
    let study_text = std::fs::read_to_string(&study).unwrap();
    let e = refused(&["sweep-study", s(&study), "--out", s(&study)]);
    assert!(e.contains("study.toml"), "{e}");
    assert_eq!(std::fs::read_to_string(&study).unwrap(), study_text);
    let shard = dir.join("shard.csv");
    ok(&[&TINY_SWEEP[..], &["--vehicle", "m113a2", "--out", s(&shard)]].concat());
    let shard_text = std::fs::read(&shard).unwrap();
    let e = refused(&["sweep-merge", s(&shard), "--out", s(&shard)]);
    assert!(e.contains("shard.csv"), "{e}");
    let e = refused(&[&TINY_SWEEP[..], &["--vehicle", "m113a2", "--resume", s(&shard), "--out", s(&shard)]].concat());
    assert!(e.contains("shard.csv") && e.contains("input"), "{e}");
    assert_eq!(std::fs::read(&shard).unwrap(), shard_text);
}

#[test]
fn a_transient_directory_is_replaced_whole_with_a_manifest() {
    let dir = scratch("transient_dir");
    let out = dir.join("run");
    let args = transient_args(&out);
    assert!(run_strings(&args).status.success());
    assert_eq!(check_manifest(&out), ["summary.json", "transient.csv"]);
    // A second run writing only the summary: the first run's transient.csv is gone.
    let mut json_only = args.clone();
    json_only.extend(["--format".into(), "json".into()]);
    assert!(run_strings(&json_only).status.success());
    assert_eq!(entries(&out), ["manifest.json", "summary.json"]);
    assert_eq!(check_manifest(&out), ["summary.json"]);
    assert!(temporaries(&dir).is_empty(), "{:?}", entries(&dir));
    // A file trackride did not write is never deleted: the run is refused.
    std::fs::write(out.join("notes.txt"), "mine").unwrap();
    let e = stderr(&run_strings(&args));
    assert!(e.contains("notes.txt") && e.contains("did not write"), "{e}");
    assert_eq!(std::fs::read_to_string(out.join("notes.txt")).unwrap(), "mine");
    assert_eq!(run_strings(&args).status.code(), Some(2));
    // Nor is a directory without a manifest replaced, unless it is empty.
    let foreign = dir.join("foreign");
    std::fs::create_dir(&foreign).unwrap();
    std::fs::write(foreign.join("data.csv"), "1\n").unwrap();
    let e = stderr(&run_strings(&transient_args(&foreign)));
    assert!(e.contains("no trackride manifest"), "{e}");
    assert_eq!(entries(&foreign), ["data.csv"]);
    let empty = dir.join("empty");
    std::fs::create_dir(&empty).unwrap();
    assert!(run_strings(&transient_args(&empty)).status.success());
    check_manifest(&empty);
}

#[test]
fn long_legal_names_work() {
    let dir = scratch("long_names");
    let synth = |out: &Path| trackride(&["terrain", "synth", "pasture", "--length", "60", "--out", s(out)]);
    // Legal names up to NAME_MAX (255 bytes): 250 and 255 ASCII characters, and 125 two-byte
    // characters (250 bytes). A fixed suffix on the temporary name made the longest too long.
    for (k, stem) in ["a".repeat(246), "a".repeat(251), "é".repeat(123)].into_iter().enumerate() {
        let long = dir.join(format!("{stem}.csv"));
        let out = synth(&long);
        assert!(out.status.success(), "name {k}: {}", stderr(&out));
        assert!(std::fs::read_to_string(&long).unwrap().contains("distance_m,height_m"));
        let long_sweep = dir.join(format!("{}.csv", stem.replace('a', "b").replace('é', "è")));
        ok(&[&TINY_SWEEP[..], &["--vehicle", "m113a2", "--out", s(&long_sweep)]].concat());
        assert!(std::fs::read_to_string(&long_sweep).unwrap().starts_with("# trackride sweep"));
    }
    assert_eq!(entries(&dir).len(), 6, "{:?}", entries(&dir));
}

#[test]
fn a_replaced_file_keeps_its_mode() {
    let dir = scratch("modes");
    let synth = |out: &Path| trackride(&["terrain", "synth", "pasture", "--length", "60", "--out", s(out)]);
    // The mode of a replaced file is kept.
    let private = dir.join("private.csv");
    std::fs::write(&private, "old").unwrap();
    std::fs::set_permissions(&private, std::fs::Permissions::from_mode(0o600)).unwrap();
    assert!(synth(&private).status.success());
    assert_eq!(std::fs::metadata(&private).unwrap().permissions().mode() & 0o7777, 0o600);
    assert!(std::fs::read_to_string(&private).unwrap().contains("distance_m"));
    let private_sweep = dir.join("private_sweep.csv");
    std::fs::write(&private_sweep, "old").unwrap();
    std::fs::set_permissions(&private_sweep, std::fs::Permissions::from_mode(0o600)).unwrap();
    ok(&[&TINY_SWEEP[..], &["--vehicle", "m113a2", "--out", s(&private_sweep)]].concat());
    assert_eq!(std::fs::metadata(&private_sweep).unwrap().permissions().mode() & 0o7777, 0o600);
}

#[test]
fn a_target_that_is_not_a_regular_file_is_refused() {
    let dir = scratch("kinds");
    let synth = |out: &Path| trackride(&["terrain", "synth", "pasture", "--length", "60", "--out", s(out)]);
    let private = dir.join("private.csv");
    std::fs::write(&private, "old").unwrap();
    // A symbolic link is not replaced by a regular file (nor written through): refused.
    let link = dir.join("link.csv");
    std::os::unix::fs::symlink(&private, &link).unwrap();
    let before = std::fs::read(&private).unwrap();
    let out = synth(&link);
    assert_eq!(out.status.code(), Some(2));
    assert!(stderr(&out).contains("link.csv") && stderr(&out).contains("symbolic link"), "{}", stderr(&out));
    assert!(std::fs::symlink_metadata(&link).unwrap().file_type().is_symlink());
    assert_eq!(std::fs::read(&private).unwrap(), before);
    let out = trackride(&[&TINY_SWEEP[..], &["--vehicle", "m113a2", "--out", s(&link)]].concat());
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    // A FIFO: refused, not opened (which would block) nor replaced.
    let fifo = dir.join("fifo.csv");
    assert!(Command::new("mkfifo").arg(&fifo).status().unwrap().success());
    let out = synth(&fifo);
    assert_eq!(out.status.code(), Some(2));
    assert!(stderr(&out).contains("FIFO"), "{}", stderr(&out));
    use std::os::unix::fs::FileTypeExt;
    assert!(std::fs::symlink_metadata(&fifo).unwrap().file_type().is_fifo());
    assert!(temporaries(&dir).is_empty(), "{:?}", entries(&dir));
}

#[test]
fn stale_temporaries_of_killed_runs_are_swept_up() {
    let dir = scratch("stale");
    // Left by processes that no longer exist (pid_max is at most 2^22).
    let stale_file = dir.join(".profile.csv.trackride.99999999.0.tmp");
    let stale_dir = dir.join(".run.trackride.99999998.3.tmp");
    std::fs::write(&stale_file, "half").unwrap();
    std::fs::create_dir_all(stale_dir.join("figures")).unwrap();
    // Not of the pattern: kept.
    let other = dir.join(".profile.csv.tmp");
    std::fs::write(&other, "mine").unwrap();
    ok(&["terrain", "synth", "pasture", "--length", "60", "--out", s(&dir.join("profile.csv"))]);
    assert!(!stale_file.exists() && !stale_dir.exists(), "{:?}", entries(&dir));
    assert!(other.exists());
    // Beside an output directory too.
    let stale_dir = dir.join(".run.trackride.99999997.0.tmp");
    std::fs::create_dir_all(&stale_dir).unwrap();
    assert!(run_strings(&transient_args(&dir.join("run"))).status.success());
    assert!(!stale_dir.exists(), "{:?}", entries(&dir));
}

#[test]
fn a_signal_removes_the_temporaries() {
    let dir = scratch("signal");
    let out = dir.join("report");
    let mut child = Command::new(env!("CARGO_BIN_EXE_trackride"))
        .args(["reproduce", "--out", s(&out)])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    // Wait until the run has made its temporary directory.
    let started = Instant::now();
    while temporaries(&dir).is_empty() && started.elapsed() < Duration::from_secs(20) {
        std::thread::sleep(Duration::from_millis(20));
    }
    assert!(!temporaries(&dir).is_empty(), "no temporary directory seen");
    std::thread::sleep(Duration::from_millis(300));
    assert!(Command::new("kill").args(["-TERM", &child.id().to_string()]).status().unwrap().success());
    let status = child.wait().unwrap();
    assert_eq!(status.code(), Some(143), "{status:?}");
    assert!(entries(&dir).is_empty(), "{:?}", entries(&dir));
}

/// A sweep slow enough to interrupt (40 cases, each with a transient run).
fn slow_sweep(out: &Path) -> Vec<String> {
    [
        "sweep",
        "--vehicle",
        "m113a2",
        "--model",
        "IV",
        "--vary",
        "shock_absorbers[1].c1_ns_per_m=30000:60000:10",
        "--terrains",
        "pasture",
        "--speeds",
        "5:20:5",
        "--metrics",
        "total_w,peak_driver_acc",
        "--out",
        s(out),
    ]
    .iter()
    .map(|a| a.to_string())
    .collect()
}

#[test]
fn a_resumed_sweep_equals_an_uninterrupted_one() {
    let dir = scratch("resume");
    let whole = dir.join("whole.csv");
    ok(&[&SMALL_SWEEP[..], &["--out", s(&whole)]].concat());
    let full = std::fs::read(&whole).unwrap();
    let text = String::from_utf8(full.clone()).unwrap();
    let head = text.split_inclusive('\n').take(2).map(str::len).sum::<usize>();
    // Interrupted before or inside the head, after it, after some rows, inside a row: each
    // completed in place.
    for (k, cut) in [0, 20, head, head + 100, text.len() / 2, text.len() - 3, text.len()].into_iter().enumerate() {
        let out = dir.join(format!("r{k}.csv"));
        let partial = dir.join(format!("r{k}.csv.partial"));
        std::fs::write(&partial, &full[..cut]).unwrap();
        // Without --resume the partial file is not overwritten.
        let e = refused(&[&SMALL_SWEEP[..], &["--out", s(&out)]].concat());
        assert!(e.contains("--resume") && e.contains(".partial"), "{e}");
        ok(&[&SMALL_SWEEP[..], &["--out", s(&out), "--resume", s(&partial)]].concat());
        assert!(std::fs::read(&out).unwrap() == full, "cut at {cut}: resumed result differs");
        assert!(!partial.exists());
    }
    // From another file holding a prefix (which stays).
    let prefix = dir.join("prefix.csv");
    std::fs::write(&prefix, &full[..text.len() / 3]).unwrap();
    let out = dir.join("from_prefix.csv");
    ok(&[&SMALL_SWEEP[..], &["--out", s(&out), "--resume", s(&prefix)]].concat());
    assert!(std::fs::read(&out).unwrap() == full);
    assert!(prefix.exists());
    // Not this sweep's file, or a Parquet output: refused.
    let mut other = SMALL_SWEEP.to_vec();
    other[12] = "5:25:5";
    let e = refused(&[&other[..], &["--out", s(&dir.join("o.csv")), "--resume", s(&prefix)]].concat());
    assert!(e.contains("another sweep"), "{e}");
    let e = refused(&[&SMALL_SWEEP[..], &["--out", s(&dir.join("o.parquet")), "--resume", s(&prefix)]].concat());
    assert!(e.contains("needs a CSV"), "{e}");
    assert!(temporaries(&dir).is_empty(), "{:?}", entries(&dir));
}

#[test]
fn a_killed_sweep_keeps_its_completed_cases_for_resume() {
    let dir = scratch("resume_kill");
    let whole = dir.join("whole.csv");
    assert!(run_strings(&slow_sweep(&whole)).status.success());
    let full = std::fs::read(&whole).unwrap();
    let out = dir.join("killed.csv");
    let partial = dir.join("killed.csv.partial");
    let args = slow_sweep(&out);
    let mut child = Command::new(env!("CARGO_BIN_EXE_trackride"))
        .args(&args)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    // Killed once a few cases are on disk.
    let started = Instant::now();
    // Rows: the lines after the identity line, the run line and the header.
    let rows = || std::fs::read_to_string(&partial).map_or(0, |t| t.matches('\n').count().saturating_sub(3));
    while rows() < 3 && started.elapsed() < Duration::from_secs(60) {
        std::thread::sleep(Duration::from_millis(10));
    }
    child.kill().unwrap();
    child.wait().unwrap();
    let kept = rows();
    assert!((3..40).contains(&kept), "{kept} rows kept");
    assert!(!out.exists());
    let mut resume = args.clone();
    resume.extend(["--resume".into(), s(&partial).into()]);
    let done = run_strings(&resume);
    assert!(done.status.success(), "{}", stderr(&done));
    assert!(stderr(&done).contains(&format!("{kept} completed cases kept")), "{}", stderr(&done));
    assert!(std::fs::read(&out).unwrap() == full, "resumed result differs from the uninterrupted one");
    assert_eq!(entries(&dir), ["killed.csv", "whole.csv"]);
}
