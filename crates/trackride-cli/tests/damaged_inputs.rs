//! The damaged-input corpus (`tests/data/damaged/`): every damaged profile through `transient
//! --profile`, every damaged spectrum through `terrain show` and `ride --terrain`. Each run ends
//! within a time bound, never panics (exit 101), prints no NaN or infinity, leaves its input
//! unchanged, and either succeeds with finite results or exits 2 with a message naming the file
//! and the line (or the column) at fault. Then wrong files (a device, a FIFO, files beyond their
//! size cap) for every input kind.
#![cfg(test)]
#![allow(missing_docs)]

mod common;

use common::scratch;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// Time bound of one run.
const LIMIT: Duration = Duration::from_secs(20);

/// The corpus directory `kind` (`profiles`, `spectra`).
fn corpus(kind: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../trackride/tests/data/damaged").join(kind)
}

/// What a run must give.
#[derive(Debug, Clone, Copy)]
enum Want {
    /// Exit 0 with finite results.
    Ok,
    /// Exit 0 with a warning containing this text.
    Warns(&'static str),
    /// Exit 2, the message at `FILE:LINE:` (or `FILE:` for `None`) and containing this text.
    Refused(Option<usize>, &'static str),
}

use Want::{Ok, Refused, Warns};

/// One finished run: exit code, stdout, stderr.
struct Run {
    code: Option<i32>,
    stdout: String,
    stderr: String,
}

/// Runs the executable with `args`, killing it (and failing) beyond `limit`. Output goes to
/// files, so that a full pipe cannot stall the run.
fn run_within(args: &[&str], limit: Duration) -> Run {
    let dir =
        scratch(&format!("run-{}", args.join("_").replace(['/', '.', ' '], "")).chars().take(60).collect::<String>());
    let (out, err) = (dir.join("stdout"), dir.join("stderr"));
    let mut child = Command::new(env!("CARGO_BIN_EXE_trackride"))
        .args(args)
        .stdin(Stdio::null())
        .stdout(std::fs::File::create(&out).unwrap())
        .stderr(std::fs::File::create(&err).unwrap())
        .spawn()
        .expect("run trackride");
    let started = Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().unwrap() {
            break status;
        }
        if started.elapsed() > limit {
            let _ = child.kill();
            let _ = child.wait();
            panic!("trackride {args:?} did not finish within {limit:?}");
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    let read = |p: &Path| String::from_utf8_lossy(&std::fs::read(p).unwrap()).into_owned();
    let run = Run { code: status.code(), stdout: read(&out), stderr: read(&err) };
    let _ = std::fs::remove_dir_all(&dir);
    run
}

/// The words of `text` that are a NaN or an infinity.
fn non_finite_words(text: &str) -> Vec<String> {
    text.split(|c: char| c.is_whitespace() || matches!(c, ',' | ':' | ';' | '(' | ')' | '[' | ']' | '"' | '='))
        .filter(|w| w.parse::<f64>().is_ok_and(|v| !v.is_finite()))
        .map(str::to_string)
        .collect()
}

/// Runs `args` on `file` and checks the run against `want`; returns the run.
fn check(file: &Path, args: &[&str], want: Want) -> Run {
    let before = std::fs::read(file).unwrap();
    let run = run_within(args, LIMIT);
    let shown = format!("trackride {args:?} (want {want:?}): exit {:?}\n{}{}", run.code, run.stdout, run.stderr);
    assert_eq!(std::fs::read(file).unwrap(), before, "the input changed: {shown}");
    assert_ne!(run.code, Some(101), "panic: {shown}");
    let bad = non_finite_words(&format!("{}\n{}", run.stdout, run.stderr));
    assert!(bad.is_empty(), "non-finite numbers {bad:?} printed: {shown}");
    let path = file.to_str().unwrap();
    match want {
        Ok | Warns(_) => {
            assert_eq!(run.code, Some(0), "{shown}");
            assert!(!run.stdout.trim().is_empty(), "{shown}");
            match want {
                Warns(text) => assert!(run.stderr.contains("warning: ") && run.stderr.contains(text), "{shown}"),
                _ => assert!(!run.stderr.contains("error"), "{shown}"),
            }
        }
        Refused(line, text) => {
            assert_eq!(run.code, Some(2), "{shown}");
            let place = match line {
                Some(l) => format!("{path}:{l}: "),
                None => format!("{path}: "),
            };
            assert!(run.stderr.contains(&place), "the message does not name `{place}`: {shown}");
            assert!(run.stderr.contains(text), "the message does not say `{text}`: {shown}");
            assert!(run.stdout.is_empty(), "{shown}");
        }
    }
    run
}

/// Every file of a corpus directory is listed in `cases` and in its README, and is small.
fn covers_the_corpus(kind: &str, cases: &[(&str, Want)]) {
    let dir = corpus(kind);
    let readme = std::fs::read_to_string(dir.join("README.md")).unwrap();
    let mut files: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .filter(|n| n != "README.md")
        .collect();
    files.sort();
    let mut listed: Vec<String> = cases.iter().map(|(f, _)| f.to_string()).collect();
    listed.sort();
    assert_eq!(files, listed, "{kind}: the test's cases and the corpus differ");
    for f in &files {
        assert!(readme.contains(&format!("- `{f}`: ")), "{kind}/README.md does not describe {f}");
        assert!(std::fs::metadata(dir.join(f)).unwrap().len() <= 2048, "{kind}/{f} is over 2 KB");
    }
}

/// The damaged profiles and what `transient --profile` must make of each.
const PROFILES: [(&str, Want); 18] = [
    ("bom.csv", Ok),
    ("bom_no_header.csv", Ok),
    ("crlf.csv", Ok),
    ("quoted.csv", Ok),
    ("letter_o.csv", Refused(Some(1), "height_m (cell 2) `0.0O` is not a number")),
    ("letter_o_later.csv", Refused(Some(4), "height_m (cell 2) `O.3` is not a number")),
    ("unit_suffix.csv", Refused(Some(2), "units are not allowed in cells: the columns are in m")),
    ("empty.csv", Refused(None, "a profile needs at least two points (distance_m,height_m), got 0")),
    ("header_only.csv", Refused(None, "a profile needs at least two points (distance_m,height_m), got 0")),
    ("one_row.csv", Refused(None, "a profile needs at least two points (distance_m,height_m), got 1")),
    ("non_increasing.csv", Refused(Some(4), "distances must increase: 1 after 1")),
    ("nan.csv", Refused(Some(3), "height_m (cell 2) `NaN` is not finite")),
    ("inf.csv", Refused(Some(4), "distance_m (cell 1) `inf` is not finite")),
    ("overflow.csv", Refused(Some(4), "height_m (cell 2) `1e999` is not finite")),
    ("ragged.csv", Refused(Some(3), "got 3 cells in `1,0.0,7`")),
    ("tabs.csv", Refused(Some(1), "separate the cells with a comma, not a tab")),
    ("semicolons.csv", Refused(Some(1), "separate the cells with a comma, not a semicolon")),
    ("second_header.csv", Refused(Some(2), "looks like a header, which only the first line may be")),
];

#[test]
fn damaged_profiles() {
    covers_the_corpus("profiles", &PROFILES);
    let out = scratch("profiles");
    let transient = |file: &Path, want: Want| {
        let out = out.to_str().unwrap();
        let args = ["transient", "--vehicle", "m113a1", "--model", "IV", "--speed-kmh", "15", "--out", out];
        let mut args = args.to_vec();
        args.extend(["--profile", file.to_str().unwrap()]);
        check(file, &args, want)
    };
    // The same ramp, written cleanly: the accepted damaged forms must ride exactly as it does.
    let clean = scratch("clean-profile").join("clean.csv");
    std::fs::write(&clean, "distance_m,height_m\n0,0.0\n1,0.0\n1.5,0.3\n10,0.3\n").unwrap();
    let driver = |run: &Run| run.stdout.lines().find(|l| l.contains("driver_vertical_acc_m_s2")).map(str::to_string);
    let reference = driver(&transient(&clean, Ok)).expect("driver line");
    for (name, want) in PROFILES {
        let run = transient(&corpus("profiles").join(name), want);
        if let Ok = want {
            assert_eq!(
                driver(&run).as_deref(),
                Some(reference.as_str()),
                "{name} rides differently from the clean ramp"
            );
        }
    }
}

/// The damaged spectra and what `terrain show` and `ride --terrain` must make of each (`ride`
/// as `terrain show` where `None`).
const SPECTRA: [(&str, Want, Option<Want>); 21] = [
    ("bom.csv", Ok, None),
    ("bom_no_header.csv", Ok, None),
    ("crlf.csv", Ok, None),
    ("quoted.csv", Ok, None),
    ("letter_o.csv", Refused(Some(1), "psd_m3 (cell 2) `O.475467957738` is not a number"), None),
    ("letter_o_later.csv", Refused(Some(5), "spatial_frequency_cpm (cell 1) `O.158489319246` is not a number"), None),
    ("unit_suffix.csv", Refused(Some(2), "units are not allowed in cells: the columns are in cycles/m and m³"), None),
    ("empty.csv", Refused(None, "a spectrum needs at least two points (spatial_frequency_cpm,psd_m3), got 0"), None),
    (
        "header_only.csv",
        Refused(None, "a spectrum needs at least two points (spatial_frequency_cpm,psd_m3), got 0"),
        None,
    ),
    ("one_row.csv", Refused(None, "a spectrum needs at least two points (spatial_frequency_cpm,psd_m3), got 1"), None),
    ("non_increasing.csv", Refused(Some(6), "spatial frequencies must increase"), None),
    ("nan.csv", Refused(Some(5), "psd_m3 (cell 2) `NaN` is not finite"), None),
    ("inf.csv", Refused(Some(5), "psd_m3 (cell 2) `inf` is not finite"), None),
    ("overflow.csv", Refused(Some(5), "spatial_frequency_cpm (cell 1) `1e999` is not finite"), None),
    ("ragged.csv", Refused(Some(5), "got 3 cells"), None),
    ("tabs.csv", Refused(Some(1), "separate the cells with a comma, not a tab"), None),
    ("semicolons.csv", Refused(Some(1), "separate the cells with a comma, not a semicolon"), None),
    ("negative_psd.csv", Refused(Some(5), "PSD must be positive"), None),
    ("zero_frequency.csv", Refused(Some(2), "spatial frequency must be positive"), None),
    (
        "outside_band.csv",
        Ok,
        Some(Refused(None, "entirely outside the 0.024–4.8 cycles/m that the analysed 0.1–20 Hz need at 15 km/h")),
    ),
    ("partly_outside.csv", Ok, Some(Warns("so only 0.3–4.1 Hz (20 % of the bins) get terrain input"))),
];

#[test]
fn damaged_spectra() {
    let cases: Vec<(&str, Want)> = SPECTRA.iter().map(|(f, w, _)| (*f, *w)).collect();
    covers_the_corpus("spectra", &cases);
    let mut reference: Option<(String, String)> = None;
    for (name, show, ride) in SPECTRA {
        let file = corpus("spectra").join(name);
        let path = file.to_str().unwrap();
        let ride = ride.unwrap_or(show);
        let shown = check(&file, &["terrain", "show", path], show);
        let rode = check(
            &file,
            &[
                "ride",
                "--vehicle",
                "m113a1",
                "--model",
                "IV",
                "--terrain",
                path,
                "--speed-kmh",
                "15",
                "--format",
                "csv",
            ],
            ride,
        );
        if matches!(ride, Ok | Warns(_)) {
            // A finite, positive absorbed power in every column.
            let table = common::without_run(&rode.stdout);
            let row: Vec<&str> = table.lines().nth(1).expect("a result row").split(',').collect();
            let numbers: Vec<f64> = row.iter().filter_map(|c| c.parse::<f64>().ok()).collect();
            assert!(numbers.len() >= 9 && numbers.iter().all(|v| v.is_finite() && *v > 0.0), "{name}: {row:?}");
        }
        // The accepted damaged forms of the pasture table read exactly as its clean form (bom.csv).
        if matches!((show, ride), (Ok, Ok)) {
            let got = (common::without_run(&shown.stdout), common::without_run(&rode.stdout));
            match &reference {
                None => reference = Some(got),
                Some(r) => assert_eq!(&got, r, "{name} reads differently from bom.csv"),
            }
        }
    }
}

/// Runs `args` and expects exit 2 with `text` in the message, within 10 s.
fn refused_fast(args: &[&str], text: &str) {
    let run = run_within(args, Duration::from_secs(10));
    assert_eq!(run.code, Some(2), "trackride {args:?}: {}", run.stderr);
    assert!(run.stderr.contains(text), "trackride {args:?}: `{text}` not in {}", run.stderr);
}

/// The arguments that read `file` as each input kind, and the name of that kind in the errors.
fn readers(file: &str, out: &str) -> Vec<(Vec<String>, &'static str)> {
    let s = |v: &[&str]| v.iter().map(|x| x.to_string()).collect::<Vec<_>>();
    vec![
        (s(&["vehicle", "check", file]), "cannot read vehicle file"),
        (s(&["sweep-study", file, "--out", out]), "cannot read study file"),
        (
            s(&[
                "transient",
                "--vehicle",
                "m113a1",
                "--model",
                "IV",
                "--speed-kmh",
                "15",
                "--profile",
                file,
                "--out",
                out,
            ]),
            "cannot read profile",
        ),
        (s(&["ride", "--vehicle", "m113a1", "--model", "IV", "--terrain", file]), "cannot read spectrum"),
        (s(&["sweep-merge", file, "--out", out]), "cannot read"),
    ]
}

/// A device or a FIFO given as any input is refused at once, without reading (a FIFO would
/// block, `/dev/zero` would fill the memory).
#[test]
fn devices_and_fifos_are_refused() {
    let dir = scratch("fifo");
    let out = dir.join("out.csv");
    let mut files = vec![PathBuf::from("/dev/zero")];
    let fifo = dir.join("fifo.csv");
    if Command::new("mkfifo").arg(&fifo).status().is_ok_and(|s| s.success()) {
        files.push(fifo);
    }
    for file in files.iter().filter(|f| f.exists()) {
        for (args, what) in readers(file.to_str().unwrap(), out.to_str().unwrap()) {
            let args: Vec<&str> = args.iter().map(String::as_str).collect();
            refused_fast(&args, &format!("{what} {}: not a regular file", file.display()));
        }
    }
}

/// A file one byte beyond its kind's cap is refused naming the file and the cap (sparse files:
/// nothing is written to disk).
#[test]
fn files_beyond_their_cap_are_refused() {
    use trackride::io::{
        PROFILE_CSV_CAP_BYTES, SPECTRUM_CSV_CAP_BYTES, STUDY_TOML_CAP_BYTES, SWEEP_RESULT_CAP_BYTES,
        VEHICLE_TOML_CAP_BYTES,
    };
    let dir = scratch("caps");
    let out = dir.join("out.csv");
    let caps = [
        (VEHICLE_TOML_CAP_BYTES, "1 MiB, the cap on a vehicle file"),
        (STUDY_TOML_CAP_BYTES, "1 MiB, the cap on a study file"),
        (PROFILE_CSV_CAP_BYTES, "64 MiB, the cap on a profile CSV"),
        (SPECTRUM_CSV_CAP_BYTES, "64 MiB, the cap on a spectrum CSV"),
        (SWEEP_RESULT_CAP_BYTES, "1 GiB, the cap on a sweep result file"),
    ];
    for (k, (cap, text)) in caps.into_iter().enumerate() {
        let big = dir.join(format!("big{k}.{}", if k < 2 { "toml" } else { "csv" }));
        std::fs::File::create(&big).unwrap().set_len(cap + 1).unwrap();
        let (args, what) = readers(big.to_str().unwrap(), out.to_str().unwrap()).swap_remove(k);
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        refused_fast(&args, &format!("{what} {}: larger than {text}", big.display()));
        // At the cap the file is read (and refused for its content, not its size).
        std::fs::File::create(&big).unwrap().set_len(cap.min(1 << 20)).unwrap();
        let run = run_within(&args, LIMIT);
        assert!(!run.stderr.contains("larger than"), "{args:?}: {}", run.stderr);
        assert_ne!(run.code, Some(101), "{args:?}: {}", run.stderr);
        std::fs::remove_file(&big).unwrap();
    }
}
