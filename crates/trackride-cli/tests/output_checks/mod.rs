//! Checks of output files shared by `outputs.rs` and `kill_test.rs`.
#![allow(dead_code, missing_docs)]

use std::path::Path;

/// The names in `dir`, sorted.
pub fn entries(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> =
        std::fs::read_dir(dir).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
    v.sort();
    v
}

/// Names in `dir` that look like trackride temporaries (`.NAME.trackride.PID.N.tmp`).
pub fn temporaries(dir: &Path) -> Vec<String> {
    entries(dir)
        .into_iter()
        .filter(|n| n.starts_with('.') && n.contains(".trackride.") && n.ends_with(".tmp"))
        .collect()
}

/// SHA-256 of a file, lower-case hex.
pub fn sha256(path: &Path) -> String {
    use sha2::Digest;
    sha2::Sha256::digest(std::fs::read(path).unwrap()).iter().map(|b| format!("{b:02x}")).collect()
}

/// Checks that `dir` holds exactly the files its manifest lists, with their sizes and hashes;
/// returns the listed paths.
pub fn check_manifest(dir: &Path) -> Vec<String> {
    manifest_files(dir).unwrap_or_else(|problem| panic!("{}: {problem}", dir.display()))
}

/// The files the manifest of `dir` lists, if `dir` holds exactly them with their sizes and
/// hashes, else what is wrong.
pub fn manifest_files(dir: &Path) -> Result<Vec<String>, String> {
    let text = std::fs::read_to_string(dir.join("manifest.json")).map_err(|e| format!("no manifest: {e}"))?;
    let manifest: serde_json::Value = serde_json::from_str(&text).map_err(|e| format!("bad manifest: {e}"))?;
    if manifest["trackride_manifest"] != 1 || manifest["trackride_version"] != env!("CARGO_PKG_VERSION") {
        return Err(format!("not a manifest of this trackride: {text}"));
    }
    if manifest["command_line"].as_array().is_none_or(|a| a.len() < 3) {
        return Err("no command line".into());
    }
    let mut listed = Vec::new();
    for f in manifest["files"].as_array().ok_or("no files")? {
        let path = f["path"].as_str().ok_or("no path")?;
        let full = dir.join(path);
        let size = std::fs::metadata(&full).map_err(|e| format!("{path}: {e}"))?.len();
        if Some(size) != f["size"].as_u64() {
            return Err(format!("{path}: size {size}, manifest {}", f["size"]));
        }
        if f["sha256"].as_str() != Some(sha256(&full).as_str()) {
            return Err(format!("{path}: SHA-256 differs from the manifest"));
        }
        listed.push(path.to_string());
    }
    let mut present = Vec::new();
    fn walk(base: &Path, dir: &Path, out: &mut Vec<String>) {
        for e in std::fs::read_dir(dir).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                walk(base, &p, out);
            } else {
                out.push(p.strip_prefix(base).unwrap().to_str().unwrap().to_string());
            }
        }
    }
    walk(dir, dir, &mut present);
    present.retain(|p| p != "manifest.json");
    present.sort();
    let mut sorted = listed.clone();
    sorted.sort();
    if present != sorted {
        return Err(format!("files {present:?}, manifest {sorted:?}"));
    }
    Ok(listed)
}
