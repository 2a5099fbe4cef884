//! The `kill -9` acceptance test (ignored by default; `scripts/kill_test.sh` runs it with the
//! release binary): `reproduce --out`, `transient --out` and `sweep --out` are killed with
//! SIGKILL at seeded random moments (half of them near the end of the run, where the output is
//! replaced) over an existing complete output, and after each kill the
//! output must be the complete old one, the complete new one, or absent (directories: exactly
//! the files of their manifest with its sizes and SHA-256; sweep files: byte for byte one of
//! the two sweeps run, identity line and row count included). A killed sweep's partial file must
//! be a prefix of the complete result, and `--resume` of it must give that result byte for byte.
//! Temporaries a kill leaves must be swept up by later runs: none is left after a final run.
//!
//! Environment: `TRACKRIDE_BIN` (default `target/release/trackride`), `KILL_TRIALS` (per
//! command, default 50), `KILL_SEED` (default 1), `KILL_COMMANDS` (default
//! `reproduce,transient,sweep`).
#![cfg(test)]
#![allow(missing_docs)]

mod output_checks;

use output_checks::{entries, manifest_files, temporaries};
use std::os::unix::fs::MetadataExt;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

fn binary() -> PathBuf {
    std::env::var_os("TRACKRIDE_BIN")
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("../../target/release/trackride"))
}

fn env_number(name: &str, default: u64) -> u64 {
    std::env::var(name).ok().and_then(|v| v.parse().ok()).unwrap_or(default)
}

/// The delay before the kill of trial `trial` for runs taking up to `full`: uniform over
/// 0..1.25 `full` for even trials, over 0.8..1.25 `full` (the end of the run, where the output
/// is replaced) for odd ones.
fn delay(trial: usize, full: Duration, rng: &mut Rng) -> Duration {
    let u = rng.next_f64();
    full.mul_f64(if trial.is_multiple_of(2) { 1.25 * u } else { 0.8 + 0.45 * u })
}

/// SplitMix64, for reproducible delays.
struct Rng(u64);

impl Rng {
    fn next_f64(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9e3779b97f4a7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58476d1ce4e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d049bb133111eb);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// Runs to completion; asserts success; returns the wall time.
fn complete(args: &[String]) -> Duration {
    let started = Instant::now();
    let out = Command::new(binary()).args(args).output().unwrap();
    assert!(out.status.success(), "{args:?}: {}", String::from_utf8_lossy(&out.stderr));
    started.elapsed()
}

/// Starts `args`, kills it with SIGKILL after `delay`; true if it had finished by then.
fn kill_after(args: &[String], delay: Duration) -> bool {
    let mut child = Command::new(binary()).args(args).stdout(Stdio::null()).stderr(Stdio::null()).spawn().unwrap();
    let started = Instant::now();
    while started.elapsed() < delay {
        if child.try_wait().unwrap().is_some() {
            return true;
        }
        std::thread::sleep(Duration::from_millis(2).min(delay.saturating_sub(started.elapsed())));
    }
    let finished = child.try_wait().unwrap().is_some();
    let _ = child.kill();
    child.wait().unwrap();
    finished
}

/// What a trial found.
#[derive(Default, Debug)]
struct Tally {
    trials: usize,
    finished_before_kill: usize,
    old: usize,
    new: usize,
    absent: usize,
    temporaries_after_kill: usize,
    partial_files: usize,
    resumed_identical: usize,
}

impl Tally {
    fn line(&self, name: &str) -> String {
        format!(
            "{name:>9}: {} trials ({} finished before the kill): complete old {}, complete new {}, absent {}, bad 0; \
             kills leaving temporaries {}; partial files {}, resumed identical {}",
            self.trials,
            self.finished_before_kill,
            self.old,
            self.new,
            self.absent,
            self.temporaries_after_kill,
            self.partial_files,
            self.resumed_identical
        )
    }
}

fn identity(path: &Path) -> Option<(u64, u64)> {
    std::fs::symlink_metadata(path).ok().map(|m| (m.dev(), m.ino()))
}

fn strings(a: &[&str]) -> Vec<String> {
    a.iter().map(|s| s.to_string()).collect()
}

/// Kill trials of a command writing a directory; `variants` are alternated.
fn directory_trials(base: &Path, name: &str, variants: &[Vec<String>], trials: u64, rng: &mut Rng) -> Tally {
    let out = base.join(name);
    let with_out = |k: usize| {
        let mut a = variants[k % variants.len()].clone();
        a.extend(["--out".into(), out.to_str().unwrap().into()]);
        a
    };
    // The longer of a first run and one over its output.
    let full = complete(&with_out(0)).max(complete(&with_out(1)));
    manifest_files(&out).unwrap();
    let mut tally = Tally::default();
    for trial in 0..trials as usize {
        if !out.exists() {
            complete(&with_out(trial + 1));
        }
        let before = identity(&out);
        let delay = delay(trial, full, rng);
        tally.trials += 1;
        tally.finished_before_kill += usize::from(kill_after(&with_out(trial), delay));
        if !out.exists() {
            tally.absent += 1;
        } else {
            if let Err(problem) = manifest_files(&out) {
                panic!("{name} trial {trial} (kill after {delay:?}): incomplete output: {problem}");
            }
            if identity(&out) == before { tally.old += 1 } else { tally.new += 1 }
        }
        tally.temporaries_after_kill += usize::from(!temporaries(base).is_empty());
    }
    // A complete run sweeps up what the kills left.
    complete(&with_out(0));
    manifest_files(&out).unwrap();
    assert!(temporaries(base).is_empty(), "{name}: temporaries left: {:?}", entries(base));
    assert_eq!(entries(base), [name], "{name}: stray files");
    tally
}

fn sweep_args(speeds: &str, out: &Path) -> Vec<String> {
    let mut a = strings(&[
        "sweep",
        "--vehicle",
        "m113a2",
        "--model",
        "IV",
        "--vary",
        "shock_absorbers[1].c1_ns_per_m=30000:60000:12",
        "--terrains",
        "pasture",
        "--speeds",
        speeds,
        "--metrics",
        "total_w,peak_driver_acc",
    ]);
    a.extend(["--out".into(), out.to_str().unwrap().into()]);
    a
}

fn sweep_trials(base: &Path, trials: u64, rng: &mut Rng) -> Tally {
    // The two sweeps alternated, and their complete results.
    let speeds = ["5:20:5", "10:25:5"];
    let reference: Vec<Vec<u8>> = speeds
        .iter()
        .map(|v| {
            let path = base.join(format!("reference {v}.csv").replace(':', "_"));
            complete(&sweep_args(v, &path));
            let data = std::fs::read(&path).unwrap();
            std::fs::remove_file(&path).unwrap();
            data
        })
        .collect();
    for r in &reference {
        let text = String::from_utf8_lossy(r);
        let cases: usize = text
            .lines()
            .next()
            .unwrap()
            .split_whitespace()
            .find_map(|w| w.strip_prefix("cases="))
            .unwrap()
            .parse()
            .unwrap();
        assert_eq!(text.lines().count(), cases + 4, "identity line, run line, header, rows and end line");
    }
    let out = base.join("sweep.csv");
    let partial = base.join("sweep.csv.partial");
    let full = complete(&sweep_args(speeds[1], &out)).max(complete(&sweep_args(speeds[0], &out)));
    let mut tally = Tally::default();
    for trial in 0..trials as usize {
        let k = trial % 2;
        let before = identity(&out);
        let delay = delay(trial, full, rng);
        tally.trials += 1;
        tally.finished_before_kill += usize::from(kill_after(&sweep_args(speeds[k], &out), delay));
        match std::fs::read(&out) {
            Err(_) => tally.absent += 1,
            Ok(data) => {
                let which = reference.iter().position(|r| *r == data);
                assert!(
                    which.is_some(),
                    "sweep trial {trial} (kill after {delay:?}): output is neither sweep's result"
                );
                // A replacement is a rename: a new inode.
                if identity(&out) == before { tally.old += 1 } else { tally.new += 1 }
            }
        }
        tally.temporaries_after_kill += usize::from(!temporaries(base).is_empty());
        if let Ok(data) = std::fs::read(&partial) {
            tally.partial_files += 1;
            // The completed cases, in order: a prefix of the result (the last line may be cut).
            assert!(reference[k].starts_with(&data), "sweep trial {trial}: the partial file is not a prefix");
            let mut resume = sweep_args(speeds[k], &out);
            resume.extend(["--resume".into(), partial.to_str().unwrap().into()]);
            complete(&resume);
            assert!(std::fs::read(&out).unwrap() == reference[k], "sweep trial {trial}: resumed result differs");
            tally.resumed_identical += 1;
            assert!(!partial.exists());
        }
    }
    complete(&sweep_args(speeds[0], &out));
    assert!(temporaries(base).is_empty(), "sweep: temporaries left: {:?}", entries(base));
    assert_eq!(entries(base), ["sweep.csv"], "sweep: stray files");
    tally
}

#[test]
#[ignore = "minutes long; run by scripts/kill_test.sh with the release binary"]
fn kill_9_leaves_old_new_or_nothing() {
    assert!(binary().exists(), "no binary {} (cargo build --release -p trackride-cli)", binary().display());
    let trials = env_number("KILL_TRIALS", 50);
    let mut rng = Rng(env_number("KILL_SEED", 1));
    let commands = std::env::var("KILL_COMMANDS").unwrap_or_else(|_| "reproduce,transient,sweep".into());
    let root = std::env::temp_dir().join(format!("trackride-kill-test-{}", std::process::id()));
    let mut lines = Vec::new();
    for command in commands.split(',') {
        let base = root.join(command);
        let _ = std::fs::remove_dir_all(&base);
        std::fs::create_dir_all(&base).unwrap();
        let tally = match command {
            "reproduce" => directory_trials(&base, "report", &[strings(&["reproduce"])], trials, &mut rng),
            "transient" => {
                let run = |speed: &str, extra: &[&str]| {
                    let mut a = strings(&["transient", "--vehicle", "m113a1", "--model", "IV", "--obstacle"]);
                    a.extend(strings(&["semicircle", "--height", "0.2032", "--speed-kmh", speed]));
                    a.extend(strings(extra));
                    a
                };
                let variants = [run("15", &[]), run("20", &["--format", "json"])];
                directory_trials(&base, "run", &variants, trials, &mut rng)
            }
            "sweep" => sweep_trials(&base, trials, &mut rng),
            other => panic!("unknown command {other} in KILL_COMMANDS"),
        };
        let line = tally.line(command);
        println!("{line}");
        lines.push(line);
    }
    let _ = std::fs::remove_dir_all(&root);
    println!("kill -9 acceptance (seed {}, {} trials per command):", env_number("KILL_SEED", 1), trials);
    for l in lines {
        println!("  {l}");
    }
}
