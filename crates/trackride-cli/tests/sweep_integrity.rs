//! Sweep result files can be trusted: shards merge only when they come from the same sweep
//! (the fingerprint covers the vehicle's content, not its name), a shard changed by hand is
//! refused naming the file and the line, every file says what was run, the plain-CSV form
//! reads with any CSV reader and merges, and a specification whose cases would all fail is
//! refused before any case runs.
#![cfg(test)]
#![allow(missing_docs)]

mod common;

use common::{SMALL_SWEEP, ok, scratch, stderr, trackride};
use std::path::{Path, PathBuf};
use std::process::Output;

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

fn run(args: &[String]) -> Output {
    trackride(&args.iter().map(String::as_str).collect::<Vec<_>>())
}

/// [`SMALL_SWEEP`] with `more` arguments (e.g. `--shard`, `--out`).
fn small(more: &[&str]) -> Vec<String> {
    SMALL_SWEEP.iter().chain(more).map(|a| a.to_string()).collect()
}

/// Runs `args`, expects exit 2 and returns stderr.
fn refused(args: &[String]) -> String {
    let out = run(args);
    assert_eq!(out.status.code(), Some(2), "{args:?}: {}", stderr(&out));
    assert!(!stderr(&out).contains("panicked"), "{}", stderr(&out));
    stderr(&out)
}

fn merge(inputs: &[&Path], out: &Path, more: &[&str]) -> Output {
    let mut args: Vec<String> = vec!["sweep-merge".into()];
    args.extend(inputs.iter().map(|p| s(p).to_string()));
    args.extend(["--out".to_string(), s(out).to_string()]);
    args.extend(more.iter().map(|a| a.to_string()));
    run(&args)
}

fn read(p: &Path) -> String {
    std::fs::read_to_string(p).unwrap()
}

/// The file names in `dir`, sorted.
fn names(dir: &Path) -> Vec<String> {
    let mut n: Vec<String> =
        std::fs::read_dir(dir).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
    n.sort();
    n
}

/// A sweep of the vehicle file `vehicle`: 2 masses × 2 speeds, Model II, linear.
fn vehicle_sweep(vehicle: &Path, shard: &str, out: &Path) -> Vec<String> {
    [
        "sweep",
        "--vehicle",
        s(vehicle),
        "--model",
        "II",
        "--vary",
        "hull.mass_kg=8000:9000:2",
        "--terrains",
        "pasture",
        "--speeds",
        "5,10",
        "--metrics",
        "total_w,pitch_hz",
        "--linearization",
        "linear",
        "--shard",
        shard,
        "--out",
        s(out),
    ]
    .iter()
    .map(|a| a.to_string())
    .collect()
}

#[test]
fn shards_of_an_edited_vehicle_of_the_same_name_do_not_merge() {
    let dir = scratch("same_name");
    let original = read(Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../../vehicles/m113a1.toml")));
    let (a, copy, edited) = (dir.join("a.toml"), dir.join("copy.toml"), dir.join("edited.toml"));
    std::fs::write(&a, &original).unwrap();
    std::fs::write(&copy, &original).unwrap();
    // The same name, another torsion-bar rate.
    let changed = original.replacen("k_theta_nm_per_rad = 9884.0", "k_theta_nm_per_rad = 12000.0", 5);
    assert_ne!(changed, original);
    assert!(changed.contains("name = \"m113a1\""));
    std::fs::write(&edited, changed).unwrap();
    let (p1, p2, q2) = (dir.join("p1.csv"), dir.join("p2.csv"), dir.join("q2.csv"));
    ok(&vehicle_sweep(&a, "1/2", &p1).iter().map(String::as_str).collect::<Vec<_>>());
    ok(&vehicle_sweep(&edited, "2/2", &p2).iter().map(String::as_str).collect::<Vec<_>>());
    ok(&vehicle_sweep(&copy, "2/2", &q2).iter().map(String::as_str).collect::<Vec<_>>());
    let merged = dir.join("merged.csv");
    let r = merge(&[&p1, &p2], &merged, &[]);
    assert_eq!(r.status.code(), Some(2), "{}", stderr(&r));
    assert!(stderr(&r).contains("p2.csv: belongs to another sweep"), "{}", stderr(&r));
    assert!(!merged.exists());
    // The same content under another path is the same sweep.
    let r = merge(&[&p1, &q2], &merged, &[]);
    assert!(r.status.success(), "{}", stderr(&r));

    // sweep-study: the vehicle file it names, or the study itself, changed between shards.
    let vehicle = dir.join("study_vehicle.toml");
    std::fs::write(&vehicle, &original).unwrap();
    let study = dir.join("study.toml");
    let text = format!(
        "name = \"mass\"\ndescription = \"hull mass\"\nvehicle = \"{}\"\nmodel = \"II\"\nmetrics = [\"total_w\"]\nterrains = [\"pasture\"]\nspeeds_kmh = [5.0, 10.0]\nlinearization = \"linear\"\n[[vary]]\nfield = \"hull.mass_kg\"\nfrom = 8000.0\nto = 9000.0\ncount = 2\n",
        s(&vehicle)
    );
    std::fs::write(&study, &text).unwrap();
    let shard = |k: &str, out: &Path| ok(&["sweep-study", s(&study), "--shard", k, "--out", s(out)]);
    let (t1, t2, u2, v2) = (dir.join("t1.csv"), dir.join("t2.csv"), dir.join("u2.csv"), dir.join("v2.csv"));
    shard("1/2", &t1);
    // Only the description changed: the same sweep.
    std::fs::write(&study, text.replace("hull mass", "the hull's mass")).unwrap();
    shard("2/2", &t2);
    assert!(merge(&[&t1, &t2], &merged, &[]).status.success());
    // The vehicle file edited, same name.
    std::fs::write(&vehicle, original.replacen("k_theta_nm_per_rad = 9884.0", "k_theta_nm_per_rad = 9000.0", 1))
        .unwrap();
    shard("2/2", &u2);
    let r = merge(&[&t1, &u2], &merged, &[]);
    assert_eq!(r.status.code(), Some(2), "{}", stderr(&r));
    assert!(stderr(&r).contains("belongs to another sweep"), "{}", stderr(&r));
    // The study's speeds edited (the same case count).
    std::fs::write(&vehicle, &original).unwrap();
    std::fs::write(&study, text.replace("[5.0, 10.0]", "[5.0, 12.0]")).unwrap();
    shard("2/2", &v2);
    let r = merge(&[&t1, &v2], &merged, &[]);
    assert_eq!(r.status.code(), Some(2), "{}", stderr(&r));
    assert!(stderr(&r).contains("belongs to another sweep"), "{}", stderr(&r));
}

/// The two shards of [`SMALL_SWEEP`] (16 cases each) in `dir`.
fn two_shards(dir: &Path, more: &[&str]) -> (PathBuf, PathBuf) {
    let (a, b) = (dir.join("s1.csv"), dir.join("s2.csv"));
    for (k, p) in [("1/2", &a), ("2/2", &b)] {
        let mut args = small(&["--shard", k, "--out", s(p)]);
        args.extend(more.iter().map(|a| a.to_string()));
        let r = run(&args);
        assert!(r.status.success(), "{}", stderr(&r));
    }
    (a, b)
}

/// Replaces cell `column` of line `line` (1-based) of `text`.
fn with_cell(text: &str, line: usize, column: usize, value: &str) -> String {
    let mut lines: Vec<String> = text.lines().map(String::from).collect();
    let mut cells: Vec<String> = lines[line - 1].split(',').map(String::from).collect();
    cells[column] = value.to_string();
    lines[line - 1] = cells.join(",");
    lines.join("\n") + "\n"
}

#[test]
fn hand_edited_shards_are_refused_naming_the_file_and_line() {
    let dir = scratch("edited");
    let (a, b) = two_shards(&dir, &[]);
    let merged = dir.join("merged.csv");
    assert!(merge(&[&a, &b], &merged, &[]).status.success());
    std::fs::remove_file(&merged).unwrap();
    let text = read(&a);
    let lines: Vec<&str> = text.lines().collect();
    // Identity, run line, header, 16 rows, end line.
    assert_eq!(lines.len(), 20, "{text}");
    assert!(lines[3].starts_with("0,base,") && lines[4].starts_with("2,base,"), "{text}");
    let header: Vec<&str> = lines[2].split(',').collect();
    let (c1, speed, total) = (2, 5, header.iter().position(|h| *h == "total_w").unwrap());
    let end = 20;
    let delete = |k: usize| {
        let mut l: Vec<&str> = lines.clone();
        l.remove(k - 1);
        l.join("\n") + "\n"
    };
    let duplicate = |k: usize| {
        let mut l: Vec<&str> = lines.clone();
        l.insert(k, lines[k - 1]);
        l.join("\n") + "\n"
    };
    let edited_metric = {
        let v: f64 = lines[4].split(',').nth(total).unwrap().parse().unwrap();
        format!("{:.9e}", v * 1.001)
    };
    let cases: Vec<(&str, String, String)> = vec![
        ("NaN", with_cell(&text, 4, total, "NaN"), "e.csv:4: column total_w: not a finite number".into()),
        ("inf", with_cell(&text, 5, total, "inf"), "e.csv:5: column total_w: not a finite number".into()),
        ("-inf", with_cell(&text, 6, total + 1, "-inf"), "e.csv:6: column pitch_hz: not a finite number".into()),
        ("1e999", with_cell(&text, 7, speed, "1e999"), "e.csv:7: column speed_kmh: not a finite number".into()),
        ("emptied metric", with_cell(&text, 5, total, ""), format!("e.csv:{end}: the content above the end line")),
        ("edited metric", with_cell(&text, 5, total, &edited_metric), format!("e.csv:{end}: the content above")),
        ("edited parameter", with_cell(&text, 5, c1, "30001"), format!("e.csv:{end}: the content above")),
        ("edited case number", with_cell(&text, 5, 0, "3"), "e.csv:5: case 3 where case 2 comes".into()),
        ("deleted row", delete(5), "e.csv:5: case 4 where case 2 comes".into()),
        ("duplicated row", duplicate(5), "e.csv:6: case 2 again".into()),
    ];
    let e = dir.join("e.csv");
    for (what, edited, says) in cases {
        assert_ne!(edited, text, "{what}");
        std::fs::write(&e, &edited).unwrap();
        let r = merge(&[&e, &b], &merged, &[]);
        assert_eq!(r.status.code(), Some(2), "{what}: {}", stderr(&r));
        assert!(stderr(&r).contains(&says), "{what}: `{says}` not in {}", stderr(&r));
        assert!(!merged.exists(), "{what}");
    }
    // Without its end line (a partial file, a cut copy): refused too.
    std::fs::write(&e, lines[..19].join("\n") + "\n").unwrap();
    let r = merge(&[&e, &b], &merged, &[]);
    assert_eq!(r.status.code(), Some(2), "{}", stderr(&r));
    assert!(stderr(&r).contains("e.csv: no end line"), "{}", stderr(&r));
    // The files as written still merge.
    assert!(merge(&[&a, &b], &merged, &[]).status.success());
    // An edited complete file is not completed into a valid one by --resume.
    std::fs::write(&e, with_cell(&text, 5, c1, "30001")).unwrap();
    let r = run(&small(&["--shard", "1/2", "--out", s(&dir.join("r.csv")), "--resume", s(&e)]));
    assert_eq!(r.status.code(), Some(2), "{}", stderr(&r));
    assert!(stderr(&r).contains("e.csv:20: the content above the end line does not match"), "{}", stderr(&r));
    assert!(!dir.join("r.csv").exists());
}

#[test]
fn sweep_files_say_what_was_run() {
    let dir = scratch("run_line");
    let whole = dir.join("whole.csv");
    let mut args = small(&["--set", "hull.mass_kg=9000", "--out", s(&whole)]);
    ok(&args.iter().map(String::as_str).collect::<Vec<_>>());
    let text = read(&whole);
    let run = text.lines().nth(1).unwrap();
    let version = env!("CARGO_PKG_VERSION");
    for part in [
        format!("# run: trackride {version} sweep | vehicle m113a2 (preset) | Model II |"),
        "varied: shock_absorbers[1].c1_ns_per_m=30000:60000:2, track.inter_wheel_stiffness_n_per_m=40000:90000:2"
            .into(),
        "design: grid".into(),
        "terrains: pasture, plowed-field".into(),
        "speeds: 5, 10, 15, 20 km/h".into(),
        "metrics: total_w, pitch_hz".into(),
        "nonlinearities: ride metrics: linear model, nominal damping".into(),
        "overrides: hull.mass_kg=9000".into(),
    ] {
        assert!(run.contains(&part), "`{part}` not in {run}");
    }
    assert!(text.lines().nth(2).unwrap().starts_with("case,configuration,"), "{text}");
    // Shards merge to the whole sweep's file, byte for byte, run line and end line included.
    args.truncate(args.len() - 2);
    for k in ["1/3", "2/3", "3/3"] {
        let out = dir.join(format!("s{}.csv", &k[..1]));
        let mut a = args.clone();
        a.extend(["--shard".into(), k.into(), "--out".into(), s(&out).into()]);
        assert_eq!(read(&out_after(&a, &out)).lines().nth(1), Some(run));
    }
    let merged = dir.join("merged.csv");
    let shards: Vec<PathBuf> = (1..=3).map(|k| dir.join(format!("s{k}.csv"))).collect();
    let r = merge(&shards.iter().map(PathBuf::as_path).collect::<Vec<_>>(), &merged, &[]);
    assert!(r.status.success(), "{}", stderr(&r));
    assert_eq!(read(&merged), text);
    // A vehicle file and a thesis linearization are named; a study names its file.
    let vehicle = dir.join("v.toml");
    std::fs::write(&vehicle, ok(&["vehicle", "show", "m113a2"])).unwrap();
    let other = dir.join("other.csv");
    let mut a = small(&["--out", s(&other)]);
    a[2] = s(&vehicle).into();
    let lin = a.iter().position(|x| x == "linear").unwrap();
    a[lin] = "statistical".into();
    ok(&a.iter().map(String::as_str).collect::<Vec<_>>());
    let line = read(&other).lines().nth(1).unwrap().to_string();
    assert!(line.contains(&format!("vehicle m113a2 (file {})", s(&vehicle))), "{line}");
    assert!(line.contains("ride metrics: statistical linearization, friction band 0.01 m/s"), "{line}");
    let study = concat!(env!("CARGO_MANIFEST_DIR"), "/../../studies/inclination_a1.toml");
    let out = dir.join("study.csv");
    ok(&["sweep-study", study, "--shard", "1/40", "--out", s(&out)]);
    let line = read(&out).lines().nth(1).unwrap().to_string();
    for part in ["sweep-study | vehicle m113a1 (preset) | Model IV, physical linkage", "study: ", "inclination_a1.toml"]
    {
        assert!(line.contains(part), "`{part}` not in {line}");
    }
    // The inclination study sets `peaks = "nominal"` (the setting of the thesis's §4.6.3).
    assert!(line.contains("transmissibility peaks: linear, nominal damping (no friction, no bump stops)"), "{line}");
    let damping = concat!(env!("CARGO_MANIFEST_DIR"), "/../../studies/damping_a1.toml");
    let out = dir.join("damping.csv");
    ok(&["sweep-study", damping, "--shard", "1/40", "--out", s(&out)]);
    let line = read(&out).lines().nth(1).unwrap().to_string();
    assert!(line.contains("transmissibility peaks: locally linearized"), "{line}");
}

/// Runs `args` (which write `out`) and returns `out`.
fn out_after(args: &[String], out: &Path) -> PathBuf {
    let r = run(args);
    assert!(r.status.success(), "{}", stderr(&r));
    out.to_path_buf()
}

/// Splits a CSV line (no quoted cells) into its cells.
fn cells(line: &str) -> Vec<&str> {
    line.split(',').collect()
}

#[test]
fn the_plain_form_reads_as_plain_csv_and_merges() {
    let dir = scratch("plain");
    let whole = dir.join("whole.csv");
    ok(&small(&["--out", s(&whole)]).iter().map(String::as_str).collect::<Vec<_>>());
    let plain_whole = dir.join("plain_whole.csv");
    ok(&small(&["--plain-csv", "--out", s(&plain_whole)]).iter().map(String::as_str).collect::<Vec<_>>());
    // A plain CSV: the header first, then one row per case, every line as wide as the header.
    let text = read(&plain_whole);
    let header = cells(text.lines().next().unwrap());
    assert_eq!(header[..3], ["case", "configuration", "shock_absorbers[1].c1_ns_per_m"], "{text}");
    assert_eq!(text.lines().count(), 33);
    for line in text.lines() {
        assert!(!line.starts_with('#'), "{line}");
        assert_eq!(cells(line).len(), header.len(), "{line}");
    }
    // The same header and rows as the commented form; the rest is in the sidecar.
    let commented = read(&whole);
    assert!(commented.contains(&text), "{commented}");
    let meta: serde_json::Value = serde_json::from_str(&read(&dir.join("plain_whole.csv.meta.json"))).unwrap();
    let identity = commented.lines().next().unwrap();
    assert!(identity.ends_with(&format!("spec={}", meta["sweep"]["spec"].as_str().unwrap())), "{meta}");
    assert_eq!(meta["rows"], 32);
    assert_eq!(meta["run"].as_str().map(|r| format!("# run: {r}")).as_deref(), commented.lines().nth(1));
    assert_eq!(names(&dir), ["plain_whole.csv", "plain_whole.csv.meta.json", "whole.csv"]);
    // Plain shards merge, to the commented form or to the plain one, as the whole sweep.
    let shards = dir.join("shards");
    std::fs::create_dir(&shards).unwrap();
    let (a, b) = two_shards(&shards, &["--plain-csv"]);
    assert!(read(&a).starts_with("case,configuration,"));
    let merged = dir.join("merged.csv");
    let r = merge(&[&a, &b], &merged, &[]);
    assert!(r.status.success(), "{}", stderr(&r));
    assert_eq!(read(&merged), commented);
    let merged_plain = dir.join("merged_plain.csv");
    let r = merge(&[&b, &a], &merged_plain, &["--plain-csv"]);
    assert!(r.status.success(), "{}", stderr(&r));
    assert_eq!(read(&merged_plain), text);
    let whole_meta = read(&dir.join("plain_whole.csv.meta.json"));
    assert_eq!(
        read(&dir.join("merged_plain.csv.meta.json")),
        whole_meta.replace("plain_whole.csv", "merged_plain.csv")
    );
    // An edited plain shard, or one without its sidecar, is refused.
    let edited = shards.join("edited.csv");
    std::fs::write(&edited, with_cell(&read(&a), 3, 2, "30001")).unwrap();
    std::fs::copy(shards.join("s1.csv.meta.json"), shards.join("edited.csv.meta.json")).unwrap();
    let r = merge(&[&edited, &b], &dir.join("x.csv"), &[]);
    assert_eq!(r.status.code(), Some(2), "{}", stderr(&r));
    assert!(stderr(&r).contains("edited.csv: its content does not match the SHA-256 in its sidecar"), "{}", stderr(&r));
    std::fs::remove_file(shards.join("edited.csv.meta.json")).unwrap();
    let r = merge(&[&edited, &b], &dir.join("x.csv"), &[]);
    assert_eq!(r.status.code(), Some(2), "{}", stderr(&r));
    assert!(stderr(&r).contains("edited.csv.meta.json, which is absent"), "{}", stderr(&r));
    assert!(!dir.join("x.csv").exists());
    // An interrupted plain run resumes from its partial file to the same plain result.
    let out = dir.join("resumed.csv");
    let partial = dir.join("resumed.csv.partial");
    std::fs::write(&partial, &commented.as_bytes()[..commented.len() / 2]).unwrap();
    let args = small(&["--plain-csv", "--out", s(&out), "--resume", s(&partial)]);
    ok(&args.iter().map(String::as_str).collect::<Vec<_>>());
    assert_eq!(read(&out), text);
    assert_eq!(
        read(&dir.join("resumed.csv.meta.json")),
        read(&dir.join("plain_whole.csv.meta.json")).replace("plain_whole.csv", "resumed.csv")
    );
    assert!(!partial.exists());
    // Parquet has no plain form.
    let e = refused(&small(&["--plain-csv", "--out", s(&dir.join("p.parquet"))]));
    assert!(e.contains("--plain-csv needs a CSV output"), "{e}");
}

/// A study file in `dir` with the base of a small ride study and `extra` TOML lines.
fn study(dir: &Path, name: &str, body: &str) -> PathBuf {
    let path = dir.join(format!("{name}.toml"));
    std::fs::write(
        &path,
        format!("name = \"{name}\"\nvehicle = \"m113a1\"\nmodel = \"II\"\nlinearization = \"linear\"\n{body}"),
    )
    .unwrap();
    path
}

#[test]
fn specifications_whose_cases_would_all_fail_are_refused_before_running() {
    let dir = scratch("validate");
    let out = dir.join("out.csv");
    let o = s(&out);
    let sweep = |vary: &str, more: &[&str]| {
        let mut a: Vec<String> = ["sweep", "--vehicle", "m113a1", "--model", "II", "--vary", vary, "--speeds", "5,10"]
            .iter()
            .map(|x| x.to_string())
            .collect();
        a.extend(["--metrics", "total_w", "--linearization", "linear", "--out", o].iter().map(|x| x.to_string()));
        a.extend(more.iter().map(|x| x.to_string()));
        a
    };
    let spectrum = concat!(env!("CARGO_MANIFEST_DIR"), "/../trackride/tests/data/terrain_user_spectrum.csv");
    let mut cases: Vec<(Vec<String>, &str)> = vec![
        (sweep("c=1:2:3", &[]), "varied field c = 1 does not apply to the base vehicle"),
        (sweep("shock_absorbers[7].c1_ns_per_m=1:2:2", &[]), "shock_absorbers[7].c1_ns_per_m"),
        (sweep("shock_absorbers[1].stations=1:2:2", &[]), "varied field shock_absorbers[1].stations"),
        (sweep("hull.mass_kg=8000:9000:2", &["--terrains", spectrum]), "a sweep takes the built-in terrain names"),
    ];
    cases.push((sweep("hull.mass_kg=-1:-1:1", &[]), "varied field hull.mass_kg = -1 on the base vehicle"));
    let mut thesis = sweep("hull.mass_kg=8000:9000:2", &["--linkage-reading", "thesis"]);
    thesis[4] = "IV".into();
    cases.push((thesis, "physical linkage reading only"));
    let mut studies = vec![
        (study(&dir, "typo", "metrics = [\"total_w\"]\nterrains = [\"pasture\"]\n[[configurations]]\nname = \"soft\"\nset = [\"stations[*].trailing_arm.k_theta_nm_per_radd=7500\"]\n"), "configuration `soft`"),
        (study(&dir, "vary_typo", "metrics = [\"total_w\"]\nterrains = [\"pasture\"]\n[[vary]]\nfield = \"hull.mass_kgg\"\nfrom = 8000.0\nto = 9000.0\ncount = 2\n"), "varied field hull.mass_kgg"),
        (study(&dir, "terrain", "metrics = [\"total_w\"]\nterrains = [\"pastur\"]\n"), "terrain `pastur`"),
        (study(&dir, "negative", "metrics = [\"total_w\"]\nterrains = [\"pasture\"]\nspeeds_kmh = [10.0, -5.0]\n"), "speed -5 km/h: speeds must be positive"),
        (study(&dir, "no_speeds", "metrics = [\"total_w\"]\nterrains = [\"pasture\"]\nspeeds_kmh = []\n"), "no speeds"),
        (study(&dir, "no_terrain", "metrics = [\"total_w\"]\n"), "metric total_w needs a terrain"),
        (study(&dir, "metric", "metrics = [\"total_ww\"]\nterrains = [\"pasture\"]\n"), "unknown metric `total_ww`"),
        (study(&dir, "band", "metrics = [\"total_10hz_w\"]\nterrains = [\"pasture\"]\nmax_hz = 5.0\n"), "metric total_10hz_w needs the band 0.1..10 Hz"),
        (study(&dir, "no_metrics", "metrics = []\n"), "no metrics"),
    ]
    .into_iter()
    .map(|(file, says)| (vec!["sweep-study".to_string(), s(&file).to_string(), "--out".into(), o.into()], says))
    .collect::<Vec<_>>();
    let mut all = cases;
    all.append(&mut studies);
    for (args, says) in &all {
        let e = refused(args);
        assert!(e.contains(says), "{args:?}: `{says}` not in {e}");
        assert!(!e.contains("cases (shard"), "{args:?} ran: {e}");
        assert!(!out.exists() && !dir.join("out.csv.partial").exists(), "{args:?} wrote its output");
    }
    // An impossible value inside a range is still recorded case by case, with a warning.
    let r = run(&sweep("hull.mass_kg=9000:-1:2", &[]));
    assert!(r.status.success(), "{}", stderr(&r));
    assert!(stderr(&r).contains("warning: varied field hull.mass_kg = -1"), "{}", stderr(&r));
    assert!(read(&out).lines().nth(5).unwrap().contains("must be positive"), "{}", read(&out));
}
