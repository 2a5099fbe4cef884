//! The Slurm job-array recipe of the README (`examples/slurm/*.sbatch`), run as Slurm runs it:
//! the array's tasks one after the other with `SLURM_ARRAY_TASK_ID` and
//! `SLURM_ARRAY_TASK_COUNT` set, then the merge. The merged file must be, byte for byte, the one
//! the same script writes as a single task, and a run outside Slurm must refuse to start.
#![cfg(test)]
#![allow(missing_docs)]

mod common;

use common::scratch;
use std::path::{Path, PathBuf};
use std::process::Output;

fn script(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/slurm").join(name)
}

/// Runs `name` with bash in `dir`, the built executable as `TRACKRIDE`, and `env`.
fn run(name: &str, dir: &Path, env: &[(&str, String)]) -> Output {
    let mut command = std::process::Command::new("bash");
    command.arg(script(name)).current_dir(dir).env("TRACKRIDE", env!("CARGO_BIN_EXE_trackride"));
    command.env_remove("SLURM_ARRAY_TASK_ID").env_remove("SLURM_ARRAY_TASK_COUNT");
    command.envs(env.iter().map(|(k, v)| (*k, v.as_str()))).output().expect("run bash")
}

fn task(dir: &Path, out: &str, id: usize, count: usize) -> Output {
    let env = [
        ("SLURM_ARRAY_TASK_ID", id.to_string()),
        ("SLURM_ARRAY_TASK_COUNT", count.to_string()),
        ("TRACKRIDE_OUT", out.to_string()),
    ];
    run("sweep.sbatch", dir, &env)
}

fn assert_ok(out: &Output, what: &str) {
    assert!(out.status.success(), "{what}: {}", String::from_utf8_lossy(&out.stderr));
}

#[test]
fn the_job_array_merges_to_the_single_machine_file() {
    let dir = scratch("slurm");
    let tasks = 4;
    for id in 1..=tasks {
        assert_ok(&task(&dir, "array", id, tasks), &format!("task {id}"));
    }
    assert_ok(&run("merge.sbatch", &dir, &[("TRACKRIDE_OUT", "array".into())]), "merge");
    assert_ok(&task(&dir, "whole", 1, 1), "the single task");
    let merged = std::fs::read(dir.join("array/sweep.csv")).unwrap();
    let whole = std::fs::read(dir.join("whole/shard-1-of-1.csv")).unwrap();
    assert_eq!(merged, whole, "merged shards differ from the single-machine file");
    // 72 cases: identity, run and header lines, the rows, the end line.
    assert_eq!(String::from_utf8(merged).unwrap().lines().count(), 3 + 72 + 1);
}

#[test]
fn the_recipe_refuses_to_run_outside_slurm_or_without_shards() {
    let dir = scratch("slurm-refused");
    let out = run("sweep.sbatch", &dir, &[("TRACKRIDE_OUT", "array".into())]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("not a Slurm array task"), "{out:?}");
    assert!(!dir.join("array").exists());
    let out = run("merge.sbatch", &dir, &[("TRACKRIDE_OUT", "array".into())]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("no shard files"), "{out:?}");
    // A missing task is found by the merge (exit 2, naming what is missing).
    assert_ok(&task(&dir, "array", 1, 2), "task 1 of 2");
    let out = run("merge.sbatch", &dir, &[("TRACKRIDE_OUT", "array".into())]);
    assert_eq!(out.status.code(), Some(2), "{out:?}");
    assert!(String::from_utf8_lossy(&out.stderr).contains("missing"), "{out:?}");
}
