//! The robustness suite: seeded, property-based mutations of vehicle files, terrain-profile and
//! spectrum CSVs and numeric flags (and `--set` overrides), each run through the executable.
//! Whatever the input, every run must end in one of three ways, within [`TIME_LIMIT`]:
//!
//! - exit 0 with finite results (no NaN or infinity in what it wrote);
//! - exit 2 (bad input) with a message naming the field, the flag, the file or the line;
//! - exit 1 (a failed computation) with a message giving the cause;
//!
//! never a panic, and no input file is modified (nor anything added beside it).
//!
//! The number of cases per family is `TRACKRIDE_ROBUSTNESS_CASES` (default 100, the seeded
//! subset CI runs); `TRACKRIDE_ROBUSTNESS_SEED` changes the seed. `scripts/robustness.sh` runs
//! the full suite (2,500 per family, 10,000 in all).
#![cfg(test)]
#![allow(missing_docs)]

mod common;

use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestCaseError, TestRng, TestRunner};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::{Duration, Instant};

/// The longest any single run may take (debug-free test profile, a loaded 2-core machine).
const TIME_LIMIT: Duration = Duration::from_secs(60);

/// Cases per family.
fn cases() -> u32 {
    std::env::var("TRACKRIDE_ROBUSTNESS_CASES").ok().and_then(|s| s.parse().ok()).unwrap_or(100)
}

/// A deterministic runner for the family `family` (its own seed, so families are independent).
fn runner(family: u8) -> TestRunner {
    let base: u64 = std::env::var("TRACKRIDE_ROBUSTNESS_SEED").ok().and_then(|s| s.parse().ok()).unwrap_or(2026);
    let mut seed = [0u8; 32];
    seed[..8].copy_from_slice(&base.to_le_bytes());
    seed[8] = family;
    let config = Config { cases: cases(), failure_persistence: None, max_shrink_iters: 16, ..Config::default() };
    TestRunner::new_with_rng(config, TestRng::from_seed(RngAlgorithm::ChaCha, &seed))
}

/// What one run did.
struct Run {
    code: Option<i32>,
    stdout: String,
    stderr: String,
    elapsed: Duration,
}

/// A fresh scratch directory per case.
fn case_dir(family: &str) -> PathBuf {
    static NEXT: AtomicUsize = AtomicUsize::new(0);
    let n = NEXT.fetch_add(1, Ordering::Relaxed);
    let dir = std::env::temp_dir().join(format!("trackride-robust-{}-{family}-{n}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(dir.join("in")).unwrap();
    dir
}

/// Runs the executable with `args`, killing it at [`TIME_LIMIT`].
fn run(args: &[String], dir: &Path) -> Run {
    let (out, err) = (dir.join("stdout"), dir.join("stderr"));
    let mut child = Command::new(env!("CARGO_BIN_EXE_trackride"))
        .args(args)
        .stdin(Stdio::null())
        .stdout(std::fs::File::create(&out).unwrap())
        .stderr(std::fs::File::create(&err).unwrap())
        .spawn()
        .expect("run trackride");
    let started = Instant::now();
    let code = loop {
        if let Some(status) = child.try_wait().unwrap() {
            break status.code();
        }
        if started.elapsed() > TIME_LIMIT {
            let _ = child.kill();
            let _ = child.wait();
            break None;
        }
        std::thread::sleep(Duration::from_millis(5));
    };
    let read = |p: &Path| String::from_utf8_lossy(&std::fs::read(p).unwrap()).into_owned();
    Run { code, stdout: read(&out), stderr: read(&err), elapsed: started.elapsed() }
}

/// Every file under `dir` with its bytes.
fn snapshot(dir: &Path) -> BTreeMap<PathBuf, Vec<u8>> {
    let mut files = BTreeMap::new();
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        files.insert(path.clone(), std::fs::read(&path).unwrap_or_default());
    }
    files
}

/// The first word of `text` that is a non-finite number.
fn non_finite(text: &str) -> Option<String> {
    const WORDS: [&str; 8] = ["nan", "-nan", "+nan", "inf", "-inf", "+inf", "infinity", "-infinity"];
    text.split(|c: char| !(c.is_alphanumeric() || matches!(c, '.' | '+' | '-' | '_')))
        .find(|w| WORDS.iter().any(|n| w.eq_ignore_ascii_case(n)))
        .map(str::to_string)
}

/// Runs `args` with the inputs in `dir/in` and checks the three-way outcome; `names` holds the
/// words of which an exit-2 message must contain at least one (a field, flag, file or "line").
fn check(dir: &Path, args: &[String], names: &[String]) -> Result<(), TestCaseError> {
    let inputs = dir.join("in");
    let before = snapshot(&inputs);
    let r = run(args, dir);
    if r.elapsed > Duration::from_secs(5) {
        eprintln!("slow: {:.1} s: trackride {}", r.elapsed.as_secs_f64(), args.join(" "));
    }
    let context =
        || format!("trackride {}\nexit {:?} after {:?}\nstderr: {}", args.join(" "), r.code, r.elapsed, r.stderr);
    prop_assert!(r.code.is_some(), "did not finish within {:?} (or was killed by a signal): {}", TIME_LIMIT, context());
    prop_assert!(!r.stderr.contains("panicked") && !r.stderr.contains("RUST_BACKTRACE"), "a panic: {}", context());
    prop_assert!(snapshot(&inputs) == before, "an input was modified or a file added beside it: {}", context());
    match r.code {
        Some(0) => {
            prop_assert!(
                non_finite(&r.stdout).is_none(),
                "exit 0 with a non-finite result: {}\n{}",
                context(),
                r.stdout
            );
            for file in written(dir) {
                let text = String::from_utf8_lossy(&std::fs::read(&file).unwrap()).into_owned();
                prop_assert!(
                    non_finite(&text).is_none(),
                    "{} holds a non-finite number: {}",
                    file.display(),
                    context()
                );
            }
        }
        Some(2) => {
            prop_assert!(
                r.stderr.starts_with("error: ") || r.stderr.contains("\nerror: "),
                "exit 2 without an error line: {}",
                context()
            );
            let lower = r.stderr.to_lowercase();
            prop_assert!(
                names.iter().any(|n| lower.contains(&n.to_lowercase())),
                "exit 2 without naming any of {names:?}: {}",
                context()
            );
        }
        Some(1) => {
            let message = r.stderr.lines().find(|l| l.starts_with("error: ")).unwrap_or("");
            prop_assert!(message.split_whitespace().count() >= 5, "exit 1 without a cause: {}", context());
        }
        other => prop_assert!(false, "exit code {other:?}: {}", context()),
    }
    Ok(())
}

/// The files a run wrote under `dir/out`.
fn written(dir: &Path) -> Vec<PathBuf> {
    let out = dir.join("out");
    match std::fs::read_dir(&out) {
        Ok(entries) => entries.filter_map(|e| e.ok()).map(|e| e.path()).filter(|p| p.is_file()).collect(),
        Err(_) if out.is_file() => vec![out],
        Err(_) => Vec::new(),
    }
}

/// Values that a number in a file or on a command line may be replaced by.
fn literal() -> impl Strategy<Value = String> {
    let fixed = prop::sample::select(vec![
        "0",
        "-0",
        "-1",
        "-5",
        "1e308",
        "-1e308",
        "1e-308",
        "5e-324",
        "1e999",
        "-1e999",
        "nan",
        "NaN",
        "inf",
        "-inf",
        "infinity",
        "1e300",
        "1e-300",
        "0.5",
        "5",
        "1e6",
        "1e-9",
        "",
        "abc",
        "5km",
        "0x10",
        "1,5",
        "1.2.3",
        "0.0O",
        "\u{feff}1",
        "+",
        "-",
        "1e",
        "١",
    ])
    .prop_map(str::to_string);
    let power =
        (-330i32..330, any::<bool>()).prop_map(|(e, negative)| format!("{}1e{e}", if negative { "-" } else { "" }));
    prop_oneof![4 => fixed, 2 => power, 1 => any::<f64>().prop_map(|x| format!("{x}"))]
}

/// An edit of a text file.
#[derive(Debug, Clone)]
enum Edit {
    /// Replace the value of the `line`-th `key = number` line (or CSV cell) by a literal.
    Value {
        line: usize,
        cell: usize,
        value: String,
    },
    /// Multiply that value by a factor.
    Scale {
        line: usize,
        cell: usize,
        factor: f64,
    },
    DeleteLine(usize),
    DuplicateLine(usize),
    SwapLines(usize, usize),
    /// Cut the file after this share (per mille) of its bytes.
    Truncate(u16),
    /// Insert text at this share (per mille) of the file.
    Insert(u16, String),
    /// A byte-order mark, CRLF line ends or a trailing blank line.
    Bom,
    Crlf,
    /// Misspell the key (or header cell) of a line.
    Misspell(usize),
}

fn edit() -> impl Strategy<Value = Edit> {
    let index = 0usize..400;
    prop_oneof![
        6 => (index.clone(), 0usize..4, literal()).prop_map(|(line, cell, value)| Edit::Value { line, cell, value }),
        3 => (index.clone(), 0usize..4, prop::sample::select(vec![-1.0, 0.0, 1e-12, 1e-6, 1e-3, 10.0, 1e3, 1e6, 1e12, 1e300]))
            .prop_map(|(line, cell, factor)| Edit::Scale { line, cell, factor }),
        1 => index.clone().prop_map(Edit::DeleteLine),
        1 => index.clone().prop_map(Edit::DuplicateLine),
        1 => (index.clone(), index.clone()).prop_map(|(a, b)| Edit::SwapLines(a, b)),
        1 => (0u16..1000).prop_map(Edit::Truncate),
        1 => (0u16..1000, prop::sample::select(vec!["\n", "[", "]", "=", "\"", ",", "#", "\0", "[[stations]]\n", "x = 1\n", ",,,\n", "\u{ff}"]))
            .prop_map(|(at, s)| Edit::Insert(at, s.to_string())),
        1 => Just(Edit::Bom),
        1 => Just(Edit::Crlf),
        1 => index.prop_map(Edit::Misspell),
    ]
}

/// The `line`-th line (modulo) among those holding a number, the span of its `cell`-th number
/// and the key of the line (the TOML key or the CSV column header).
fn number_span(text: &str, line: usize, cell: usize) -> Option<(usize, usize, String)> {
    let mut offset = 0;
    let mut candidates = Vec::new();
    for l in text.split_inclusive('\n') {
        let spans = number_spans(l);
        if !spans.is_empty() {
            let key = l.split('=').next().unwrap_or("").trim().to_string();
            candidates.push((offset, spans, key));
        }
        offset += l.len();
    }
    if candidates.is_empty() {
        return None;
    }
    let (start, spans, key) = &candidates[line % candidates.len()];
    let (a, b) = spans[cell % spans.len()];
    let key = if key.contains(',') { header_cell(text, cell % spans.len()) } else { key.clone() };
    Some((start + a, start + b, key))
}

/// The spans of the numbers of one line (digits with sign, point and exponent), skipping keys.
fn number_spans(line: &str) -> Vec<(usize, usize)> {
    let value_start = line.find('=').map_or(0, |i| i + 1);
    let comment = line.find('#').unwrap_or(line.len());
    let bytes = line.as_bytes();
    let mut spans = Vec::new();
    let mut i = value_start;
    while i < comment {
        let starts = bytes[i].is_ascii_digit()
            || (matches!(bytes[i], b'-' | b'+') && bytes.get(i + 1).is_some_and(u8::is_ascii_digit));
        let inside_word = i > 0 && (bytes[i - 1].is_ascii_alphanumeric() || bytes[i - 1] == b'_');
        if starts && !inside_word {
            let mut j = i + 1;
            while j < comment && (bytes[j].is_ascii_digit() || matches!(bytes[j], b'.' | b'e' | b'E' | b'-' | b'+')) {
                j += 1;
            }
            spans.push((i, j));
            i = j;
        } else {
            i += 1;
        }
    }
    spans
}

/// The `k`-th cell of the first line of a CSV (its header), or "line" if it has none.
fn header_cell(text: &str, k: usize) -> String {
    text.lines().next().and_then(|h| h.split(',').nth(k)).map_or("line".into(), |c| c.trim().to_string())
}

/// `text` with `edit` applied, and the names an error about it may give (besides the file).
fn apply(text: &str, edit: &Edit) -> (String, Vec<String>) {
    let lines: Vec<&str> = text.split_inclusive('\n').collect();
    let line_edit =
        matches!(edit, Edit::DeleteLine(_) | Edit::DuplicateLine(_) | Edit::SwapLines(..) | Edit::Misspell(_));
    if lines.is_empty() && line_edit {
        return (text.to_string(), Vec::new());
    }
    let pick = |i: usize| i % lines.len().max(1);
    let key_of = |l: &str| l.split(['=', ',']).next().unwrap_or("").trim().trim_matches(['[', ']']).to_string();
    let at = |share: u16| {
        let mut i = text.len() * share as usize / 1000;
        while !text.is_char_boundary(i) {
            i -= 1;
        }
        i
    };
    match edit {
        Edit::Value { line, cell, value } => match number_span(text, *line, *cell) {
            Some((a, b, key)) => (format!("{}{value}{}", &text[..a], &text[b..]), vec![key]),
            None => (text.to_string(), Vec::new()),
        },
        Edit::Scale { line, cell, factor } => match number_span(text, *line, *cell) {
            Some((a, b, key)) => {
                let scaled = text[a..b].parse::<f64>().map_or(text[a..b].to_string(), |x| format!("{:?}", x * factor));
                (format!("{}{scaled}{}", &text[..a], &text[b..]), vec![key])
            }
            None => (text.to_string(), Vec::new()),
        },
        Edit::DeleteLine(i) => {
            let i = pick(*i);
            let key = key_of(lines[i]);
            (lines.iter().enumerate().filter(|(k, _)| *k != i).map(|(_, l)| *l).collect(), vec![key])
        }
        Edit::DuplicateLine(i) => {
            let i = pick(*i);
            let mut out: Vec<&str> = lines.clone();
            out.insert(i, lines[i]);
            (out.concat(), vec![key_of(lines[i])])
        }
        Edit::SwapLines(a, b) => {
            let mut out = lines.clone();
            let (a, b) = (pick(*a), pick(*b));
            out.swap(a, b);
            (out.concat(), vec![key_of(lines[a]), key_of(lines[b])])
        }
        Edit::Truncate(share) => (text[..at(*share)].to_string(), Vec::new()),
        Edit::Insert(share, s) => {
            let i = at(*share);
            (format!("{}{s}{}", &text[..i], &text[i..]), Vec::new())
        }
        Edit::Bom => (format!("\u{feff}{text}"), Vec::new()),
        Edit::Crlf => (text.replace('\n', "\r\n"), Vec::new()),
        Edit::Misspell(i) => {
            let i = pick(*i);
            let key = key_of(lines[i]);
            if key.is_empty() {
                return (text.to_string(), Vec::new());
            }
            let pos = lines[..i].concat().len() + lines[i].find(&key).unwrap_or(0);
            (format!("{}{key}x{}", &text[..pos], &text[pos + key.len()..]), vec![key])
        }
    }
}

/// What an exit-2 message about the file `file` (whose clean form is `clean`) may name: the
/// file, a line, a key or table of the clean form (a missing field is named by its key), and
/// `names` (the keys the edits touched).
fn file_names(file: &str, clean: &str, names: Vec<String>) -> Vec<String> {
    let mut all: Vec<String> = names.into_iter().filter(|n| !n.is_empty()).collect();
    all.extend([file.to_string(), "line".into()]);
    for line in clean.lines() {
        let key = line.split(['=', ',', '#']).next().unwrap_or("").trim().trim_matches(['[', ']']);
        if key.len() >= 3 && !key.starts_with(|c: char| c.is_ascii_digit()) && !all.iter().any(|k| k == key) {
            all.push(key.to_string());
        }
    }
    all
}

fn s(v: &[&str]) -> Vec<String> {
    v.iter().map(|x| x.to_string()).collect()
}

const MODELS: [&str; 4] = ["I", "II", "III", "IV"];

/// The commands a vehicle file is run through (the transient one rarely: it is the slowest).
fn vehicle_command(k: usize, vehicle: &str, model: &str, out: &str) -> Vec<String> {
    match k % 20 {
        0..=3 => s(&["vehicle", "check", vehicle]),
        4..=7 => s(&["modes", "--vehicle", vehicle, "--model", model]),
        8..=10 => s(&["frf", "--vehicle", vehicle, "--model", model, "--format", "csv"]),
        11..=13 => s(&["peaks", "--vehicle", vehicle, "--model", model]),
        14..=17 => s(&["ride", "--vehicle", vehicle, "--model", model, "--terrain", "pasture", "--format", "csv"]),
        _ => s(&[
            "transient",
            "--vehicle",
            vehicle,
            "--model",
            model,
            "--obstacle",
            "semicircle",
            "--height",
            "0.1",
            "--speed-kmh",
            "10",
            "--duration",
            "3",
            "--format",
            "csv",
            "--out",
            out,
        ]),
    }
}

/// Mutated vehicle files (one to three edits of a preset) through every analysis.
#[test]
fn mutated_vehicle_files() {
    let presets = trackride::vehicle::PRESETS;
    let strategy = (0..presets.len(), prop::collection::vec(edit(), 1..=3), 0usize..20, 0usize..4);
    runner(1)
        .run(&strategy, |(p, edits, command, model)| {
            let dir = case_dir("vehicle");
            let mut text = presets[p].toml.to_string();
            let mut names = Vec::new();
            for e in &edits {
                let (t, n) = apply(&text, e);
                text = t;
                names.extend(n);
            }
            let file = dir.join("in").join("v.toml");
            std::fs::write(&file, &text).unwrap();
            let out = dir.join("out");
            let args = vehicle_command(command, file.to_str().unwrap(), MODELS[model], out.to_str().unwrap());
            let result = check(&dir, &args, &file_names("v.toml", presets[p].toml, names));
            let _ = std::fs::remove_dir_all(&dir);
            result
        })
        .unwrap();
}

/// A small terrain profile: a 0.1 m ramp between flats.
const PROFILE: &str = "distance_m,height_m\n0,0\n4,0\n4.5,0.05\n5,0.1\n5.5,0.1\n6,0\n10,0\n";

/// Mutated terrain profiles through a transient run.
#[test]
fn mutated_profiles() {
    let strategy = (prop::collection::vec(edit(), 1..=3), 0usize..4, prop::sample::select(vec![1.0, 10.0, 40.0]));
    runner(2)
        .run(&strategy, |(edits, model, speed)| {
            let dir = case_dir("profile");
            let mut text = PROFILE.to_string();
            let mut names = Vec::new();
            for e in &edits {
                let (t, n) = apply(&text, e);
                text = t;
                names.extend(n);
            }
            let file = dir.join("in").join("p.csv");
            std::fs::write(&file, &text).unwrap();
            let out = dir.join("out");
            let args = s(&[
                "transient",
                "--vehicle",
                "m113a1",
                "--model",
                MODELS[model],
                "--profile",
                file.to_str().unwrap(),
                "--speed-kmh",
                &speed.to_string(),
                "--format",
                "csv",
                "--out",
                out.to_str().unwrap(),
            ]);
            let result = check(&dir, &args, &file_names("p.csv", PROFILE, names));
            let _ = std::fs::remove_dir_all(&dir);
            result
        })
        .unwrap();
}

/// Mutated roughness spectra (the pasture table written as a file) through `ride` and `psd`.
#[test]
fn mutated_spectra() {
    let clean = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../trackride/tests/data/damaged/spectra/bom.csv"
    ))
    .unwrap()
    .trim_start_matches('\u{feff}')
    .to_string();
    let strategy = (prop::collection::vec(edit(), 1..=3), 0usize..4, any::<bool>());
    runner(3)
        .run(&strategy, |(edits, model, psd)| {
            let dir = case_dir("spectrum");
            let mut text = clean.clone();
            let mut names = Vec::new();
            for e in &edits {
                let (t, n) = apply(&text, e);
                text = t;
                names.extend(n);
            }
            let file = dir.join("in").join("s.csv");
            std::fs::write(&file, &text).unwrap();
            let command = if psd { "psd" } else { "ride" };
            let args = s(&[
                command,
                "--vehicle",
                "m113a1",
                "--model",
                MODELS[model],
                "--terrain",
                file.to_str().unwrap(),
                "--format",
                "csv",
            ]);
            let result = check(&dir, &args, &file_names("s.csv", &clean, names));
            let _ = std::fs::remove_dir_all(&dir);
            result
        })
        .unwrap();
}

/// A command and the numeric flag (or `--set` field) replaced in it.
struct FlagCase {
    base: &'static [&'static str],
    flag: &'static str,
}

const TRANSIENT: &[&str] =
    &["transient", "--vehicle", "m113a1", "--model", "I", "--obstacle", "semicircle", "--format", "csv"];
const RIDE: &[&str] = &["ride", "--vehicle", "m113a1", "--model", "IV", "--terrain", "pasture", "--format", "csv"];
const FRF: &[&str] = &["frf", "--vehicle", "m113a1", "--model", "IV", "--format", "csv"];

const FLAGS: &[FlagCase] = &[
    FlagCase { base: &["modes", "--vehicle", "m113a1", "--model", "I"], flag: "--damping" },
    FlagCase { base: FRF, flag: "--speed-kmh" },
    FlagCase { base: FRF, flag: "--amplitude" },
    FlagCase { base: FRF, flag: "--friction-band" },
    FlagCase { base: FRF, flag: "--damping" },
    FlagCase { base: &["peaks", "--vehicle", "m113a2", "--model", "III"], flag: "--amplitude" },
    FlagCase { base: RIDE, flag: "--speed-kmh" },
    FlagCase { base: RIDE, flag: "--roughness-scale" },
    FlagCase { base: RIDE, flag: "--amplitude-m" },
    FlagCase { base: RIDE, flag: "--friction-band" },
    FlagCase { base: RIDE, flag: "--max-hz" },
    FlagCase {
        base: &["psd", "--vehicle", "m113a1", "--model", "II", "--terrain", "plowed-field", "--format", "csv"],
        flag: "--speed-kmh",
    },
    FlagCase {
        base: &["harmonic", "--vehicle", "m113a1", "--model", "I", "--freqs", "2", "--format", "csv"],
        flag: "--amplitude",
    },
    FlagCase {
        base: &["harmonic", "--vehicle", "m113a1", "--model", "I", "--freqs", "2", "--format", "csv"],
        flag: "--tolerance",
    },
    FlagCase {
        base: &["harmonic", "--vehicle", "m113a1", "--model", "I", "--amplitude", "0.01", "--format", "csv"],
        flag: "--freqs",
    },
    FlagCase { base: TRANSIENT, flag: "--height" },
    FlagCase { base: TRANSIENT, flag: "--speed-kmh" },
    FlagCase { base: TRANSIENT, flag: "--duration" },
    FlagCase { base: TRANSIENT, flag: "--rtol" },
    FlagCase { base: TRANSIENT, flag: "--atol" },
    FlagCase { base: TRANSIENT, flag: "--output-interval" },
    FlagCase { base: TRANSIENT, flag: "--friction-band" },
    FlagCase { base: TRANSIENT, flag: "--max-seconds" },
    FlagCase {
        base: &[
            "transient",
            "--vehicle",
            "m113a1",
            "--model",
            "I",
            "--obstacle",
            "semicircle",
            "--integrator",
            "rk4",
            "--format",
            "csv",
        ],
        flag: "--dt",
    },
    FlagCase { base: &["modes", "--vehicle", "m113a1", "--model", "IV"], flag: "--set" },
    FlagCase { base: RIDE, flag: "--set" },
    FlagCase { base: FRF, flag: "--set" },
];

/// Fields a `--set` sets (with a mutated value).
const SET_FIELDS: &[&str] = &[
    "hull.mass_kg",
    "hull.pitch_inertia_kg_m2",
    "hull.track_share_kg",
    "stations[*].wheel_mass_kg",
    "stations[1].tire_stiffness_n_per_m",
    "stations[2].x_m",
    "stations[1].trailing_arm.b_t_m",
    "stations[*].linkage_friction_n",
    "shock_absorbers[1].c1_ns_per_m",
    "shock_absorbers[1].friction_n",
    "shock_absorbers[1].vp1_m_per_s",
    "track.inter_wheel_stiffness_n_per_m",
    "track.tension_n",
    "stations[9].wheel_mass_kg",
    "hull.no_such_field",
];

/// The ways a message may name the flag `--name-unit`: itself, `name-unit`, `name unit`,
/// `name_unit`, ` dt ` for `--dt` and the first word `name` of a longer one.
fn flag_aliases(flag: &str) -> Vec<String> {
    let stem = flag.trim_start_matches('-');
    let mut names = vec![flag.to_string(), stem.replace('-', " "), stem.replace('-', "_")];
    let first = stem.split('-').next().unwrap_or(stem);
    names.push(if first.len() >= 4 { first.to_string() } else { format!(" {first} ") });
    names
}

/// Extreme, malformed and negative values of numeric flags and `--set` overrides.
#[test]
fn extreme_flag_values() {
    let strategy = (0..FLAGS.len(), literal(), 0..SET_FIELDS.len(), any::<bool>());
    runner(4)
        .run(&strategy, |(k, value, field, joined)| {
            let dir = case_dir("flag");
            let case = &FLAGS[k];
            let out = dir.join("out");
            let mut args = s(case.base);
            let value = if case.flag == "--set" { format!("{}={value}", SET_FIELDS[field]) } else { value };
            // `--flag=value` and `--flag value` (a value starting with `-` must still be read).
            if joined {
                args.push(format!("{}={value}", case.flag));
            } else {
                args.extend([case.flag.to_string(), value.clone()]);
            }
            if case.base[0] == "transient" {
                args.extend(s(&["--out", out.to_str().unwrap()]));
                for (flag, default) in [("--duration", "3"), ("--height", "0.1"), ("--speed-kmh", "10")] {
                    if case.flag != flag {
                        args.extend(s(&[flag, default]));
                    }
                }
            }
            let mut names = flag_aliases(case.flag);
            if case.flag == "--set" {
                names.push(SET_FIELDS[field].split('.').next_back().unwrap().to_string());
            }
            let result = check(&dir, &args, &names);
            let _ = std::fs::remove_dir_all(&dir);
            result
        })
        .unwrap();
}
