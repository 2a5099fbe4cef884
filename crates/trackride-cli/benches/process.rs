//! Criterion benchmark of whole `trackride` processes (issue 15): `reproduce --out DIR`, and a
//! sweep of 2000 linear cases (pasture and plowed field × 1000 values of the front shock
//! absorbers' C1, M113 A1, Model IV, total absorbed power) on 1 and on 2 threads
//! (`RAYON_NUM_THREADS`), whose ratio is the sweep's parallel efficiency.
#![allow(missing_docs, clippy::expect_used)]

use criterion::{Criterion, criterion_group, criterion_main};
use std::path::Path;
use std::process::Command;
use std::time::Duration;

/// Runs the built `trackride` with `args` on `threads` threads; panics unless it succeeds.
fn run(args: &[String], threads: usize) {
    let status = Command::new(env!("CARGO_BIN_EXE_trackride"))
        .args(args)
        .env("RAYON_NUM_THREADS", threads.to_string())
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .status()
        .expect("start trackride");
    assert!(status.success(), "trackride {args:?} failed");
}

fn sweep_args(out: &Path) -> Vec<String> {
    let fixed = [
        "sweep",
        "--vehicle",
        "m113a1",
        "--model",
        "IV",
        "--vary",
        "shock_absorbers[1].c1_ns_per_m=20000:60000:1000",
        "--terrains",
        "pasture,plowed-field",
        "--linearization",
        "linear",
        "--metrics",
        "total_w",
        "--out",
    ];
    fixed.into_iter().map(String::from).chain([out.display().to_string()]).collect()
}

fn bench_process(c: &mut Criterion) {
    let dir = std::env::temp_dir().join(format!("trackride-bench-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temporary directory");
    let mut group = c.benchmark_group("process");
    group.sample_size(10).warm_up_time(Duration::from_millis(100)).measurement_time(Duration::from_secs(5));
    let out = dir.join("sweep.csv");
    let sweep = sweep_args(&out);
    for threads in [1, 2] {
        group.bench_function(format!("sweep 2000 linear cases, {threads} thread(s)"), |b| {
            b.iter(|| {
                let _ = std::fs::remove_file(&out);
                run(&sweep, threads)
            })
        });
    }
    let report = ["reproduce".to_string(), "--out".into(), dir.join("report").display().to_string()];
    group.bench_function("reproduce --out DIR, 2 threads", |b| b.iter(|| run(&report, 2)));
    group.finish();
    let _ = std::fs::remove_dir_all(&dir);
}

criterion_group!(benches, bench_process);
criterion_main!(benches);
