//! Result-file formats of `sweep` and `sweep-merge`: Parquet shards merged to Parquet or CSV
//! give the CSV sweep's values (feature `parquet`); without the feature, a `.parquet` output
//! is refused with a message saying how to build it, and nothing is written.
#![cfg(test)]
#![allow(missing_docs)]

mod common;

use common::{SMALL_SWEEP, scratch, stderr, trackride};
use std::path::Path;
use std::process::Output;

fn s(p: &Path) -> String {
    p.to_str().unwrap().to_string()
}

/// [`SMALL_SWEEP`] to `out`, optionally one shard of it.
fn sweep_args(out: &str, shard: Option<&str>) -> Vec<String> {
    let mut args: Vec<String> = SMALL_SWEEP.iter().map(|a| a.to_string()).collect();
    if let Some(shard) = shard {
        args.extend(["--shard".to_string(), shard.to_string()]);
    }
    args.extend(["--out".to_string(), out.to_string()]);
    args
}

fn run(args: &[String]) -> Output {
    trackride(&args.iter().map(String::as_str).collect::<Vec<_>>())
}

/// The directory holds exactly these file names (no partial or temporary file).
fn files_in(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> =
        std::fs::read_dir(dir).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
    names.sort();
    names
}

#[cfg(feature = "parquet")]
#[test]
fn parquet_shards_merge_to_the_csv_sweep() {
    let dir = scratch("parquet");
    let whole = dir.join("whole.csv");
    let r = run(&sweep_args(&s(&whole), None));
    assert!(r.status.success(), "{}", stderr(&r));
    let shards: Vec<String> = (1..=3).map(|i| s(&dir.join(format!("s{i}.parquet")))).collect();
    for (i, path) in shards.iter().enumerate() {
        let r = run(&sweep_args(path, Some(&format!("{}/3", i + 1))));
        assert!(r.status.success(), "{}", stderr(&r));
        let bytes = std::fs::read(path).unwrap();
        assert!(bytes.starts_with(b"PAR1") && bytes.ends_with(b"PAR1"), "{path} is not a Parquet file");
    }
    let merge = |inputs: &[&str], out: &Path| {
        let mut args = vec!["sweep-merge"];
        args.extend(inputs);
        let out = s(out);
        args.extend(["--out", &out]);
        trackride(&args)
    };
    let all: Vec<&str> = shards.iter().map(String::as_str).collect();
    // Parquet shards to CSV: the same file as the sweep written to CSV at once.
    let merged_csv = dir.join("merged.csv");
    let r = merge(&all, &merged_csv);
    assert!(r.status.success(), "{}", stderr(&r));
    let text = |p: &Path| std::fs::read_to_string(p).unwrap();
    let lines = |p: &Path| text(p).lines().map(String::from).collect::<Vec<_>>();
    // The rows: after the identity line, the run line and the header, without the end line.
    let sorted_body = |p: &Path| {
        let mut body: Vec<String> = lines(p).into_iter().skip(3).filter(|l| !l.starts_with('#')).collect();
        body.sort();
        body
    };
    assert_eq!(lines(&merged_csv)[..3], lines(&whole)[..3], "identity line, run line and header");
    assert_eq!(sorted_body(&merged_csv), sorted_body(&whole));
    assert_eq!(sorted_body(&whole).len(), 32);
    // Parquet shards to Parquet, read back through a one-file merge to CSV.
    let merged = dir.join("merged.parquet");
    let r = merge(&all, &merged);
    assert!(r.status.success(), "{}", stderr(&r));
    assert!(std::fs::read(&merged).unwrap().starts_with(b"PAR1"));
    let back = dir.join("back.csv");
    let r = merge(&[&s(&merged)], &back);
    assert!(r.status.success(), "{}", stderr(&r));
    assert_eq!(text(&back), text(&merged_csv));
    // CSV and Parquet shards of one sweep mix.
    let csv_shard = s(&dir.join("s2.csv"));
    let r = run(&sweep_args(&csv_shard, Some("2/3")));
    assert!(r.status.success(), "{}", stderr(&r));
    let mixed = dir.join("mixed.csv");
    let r = merge(&[&shards[0], &csv_shard, &shards[2]], &mixed);
    assert!(r.status.success(), "{}", stderr(&r));
    assert_eq!(text(&mixed), text(&merged_csv));
    // The checks of the CSV merge hold for Parquet shards, and a failed merge writes nothing.
    let before = files_in(&dir);
    let failed = dir.join("failed.parquet");
    let r = merge(&all[..2], &failed);
    assert_eq!(r.status.code(), Some(2));
    assert!(stderr(&r).contains("missing"), "{}", stderr(&r));
    let r = merge(&[all[0], all[0], all[1], all[2]], &failed);
    assert_eq!(r.status.code(), Some(2));
    assert!(stderr(&r).contains("twice"), "{}", stderr(&r));
    let other = s(&dir.join("other.parquet"));
    let mut args = sweep_args(&other, Some("1/3"));
    let speeds = args.iter().position(|a| a == "5:20:5").unwrap();
    args[speeds] = "5:15:5".into();
    let r = run(&args);
    assert!(r.status.success(), "{}", stderr(&r));
    let r = merge(&[all[0], &other], &failed);
    assert_eq!(r.status.code(), Some(2));
    assert!(stderr(&r).contains("another sweep"), "{}", stderr(&r));
    let mut expected = before;
    expected.push("other.parquet".into());
    expected.sort();
    assert_eq!(files_in(&dir), expected);
    // A damaged Parquet file is bad input, not a panic.
    let cut = dir.join("cut.parquet");
    let bytes = std::fs::read(&shards[0]).unwrap();
    std::fs::write(&cut, &bytes[..bytes.len() / 2]).unwrap();
    let r = merge(&[&s(&cut)], &dir.join("x.csv"));
    assert_eq!(r.status.code(), Some(2), "{}", stderr(&r));
    assert!(stderr(&r).contains("cut.parquet") && !stderr(&r).contains("panicked"), "{}", stderr(&r));
}

#[cfg(not(feature = "parquet"))]
#[test]
fn parquet_without_the_feature_is_a_clear_error() {
    let dir = scratch("no-parquet");
    let how = "cargo build --release -p trackride-cli --features parquet";
    let check = |r: &Output| {
        let e = stderr(r);
        assert_eq!(r.status.code(), Some(2), "{e}");
        assert!(e.contains("built without") && e.contains("`parquet` feature") && e.contains(how), "{e}");
        assert!(!e.contains("panicked"), "{e}");
    };
    // `sweep` refuses before running anything and writes no file.
    check(&run(&sweep_args(&s(&dir.join("results.parquet")), None)));
    assert!(files_in(&dir).is_empty(), "{:?}", files_in(&dir));
    // `sweep-merge` refuses a Parquet output and a Parquet input.
    let csv = dir.join("results.csv");
    let r = run(&sweep_args(&s(&csv), None));
    assert!(r.status.success(), "{}", stderr(&r));
    check(&trackride(&["sweep-merge", &s(&csv), "--out", &s(&dir.join("merged.parquet"))]));
    let fake = dir.join("shard.parquet");
    std::fs::write(&fake, b"PAR1 not really PAR1").unwrap();
    check(&trackride(&["sweep-merge", &s(&fake), "--out", &s(&dir.join("merged.csv"))]));
    assert_eq!(files_in(&dir), ["results.csv", "shard.parquet"]);
}
