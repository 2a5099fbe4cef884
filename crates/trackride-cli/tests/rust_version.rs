//! The declared minimum Rust version is true: no package of the resolved dependency graph
//! (`cargo metadata`, every optional feature's included) declares a `rust-version` above the
//! workspace's. (It said 1.85 while nalgebra 0.35 needs 1.89.)
#![cfg(test)]
#![allow(missing_docs)]

use std::process::Command;

/// "1.89" or "1.89.0" as (1, 89, 0).
fn version(text: &str) -> (u64, u64, u64) {
    let mut parts = text.split('.').map(|p| p.parse::<u64>().unwrap());
    (parts.next().unwrap(), parts.next().unwrap_or(0), parts.next().unwrap_or(0))
}

#[test]
fn no_dependency_needs_a_newer_rust_than_declared() {
    let out = Command::new(env!("CARGO"))
        .args(["metadata", "--format-version", "1", "--manifest-path"])
        .arg(concat!(env!("CARGO_MANIFEST_DIR"), "/../../Cargo.toml"))
        .output()
        .expect("run cargo metadata");
    assert!(out.status.success(), "cargo metadata: {}", String::from_utf8_lossy(&out.stderr));
    let metadata: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let packages = metadata["packages"].as_array().unwrap();
    let declared = packages.iter().find(|p| p["name"] == "trackride").unwrap()["rust_version"].as_str().unwrap();
    let above: Vec<String> = packages
        .iter()
        .filter_map(|p| {
            let needs = p["rust_version"].as_str()?;
            (version(needs) > version(declared)).then(|| format!("{} {} needs {needs}", p["name"], p["version"]))
        })
        .collect();
    assert!(above.is_empty(), "the workspace declares rust-version {declared}, but: {above:?}");
}
