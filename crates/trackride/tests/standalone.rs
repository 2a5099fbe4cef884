//! The repository stands alone: no text file cites material its users do not have (the
//! development notes and the converted copy of the thesis kept outside the repository). Cite
//! `docs/thesis-reading.md` (with a section anchor) or the thesis by section, equation and
//! table number instead.
#![cfg(test)]

use std::path::{Path, PathBuf};

/// The strings that give such a citation away, built from pieces so this file does not trip
/// the check itself.
const NEEDLES: [&str; 3] = [concat!("READING", "_NOTES"), concat!("shared", "/reference"), concat!("..", "/shared")];

/// What the walk covers, relative to the workspace root.
const ROOTS: [&str; 7] = ["crates", "docs", "vehicles", "tests", "studies", "examples", "README.md"];

/// Directories never entered.
const SKIP_DIRS: [&str; 2] = ["target", ".git"];

fn walk(path: &Path, files: &mut Vec<PathBuf>) {
    if path.is_dir() {
        let name = path.file_name().and_then(|n| n.to_str()).unwrap_or("");
        if SKIP_DIRS.contains(&name) {
            return;
        }
        let mut entries: Vec<PathBuf> = std::fs::read_dir(path)
            .unwrap_or_else(|e| panic!("cannot list {}: {e}", path.display()))
            .map(|e| e.expect("directory entry").path())
            .collect();
        entries.sort();
        for entry in entries {
            walk(&entry, files);
        }
    } else if path.is_file() {
        files.push(path.to_path_buf());
    }
}

#[test]
fn no_file_cites_material_outside_the_repository() {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..");
    let mut files = Vec::new();
    for r in ROOTS {
        let p = root.join(r);
        if p.exists() {
            walk(&p, &mut files);
        }
    }
    assert!(files.len() > 20, "the walk found only {} files under {}", files.len(), root.display());
    let mut hits = Vec::new();
    let mut text_files = 0;
    for file in &files {
        let Ok(bytes) = std::fs::read(file) else { continue };
        // Text files only: binary files (images, fonts) hold no citations.
        let Ok(text) = String::from_utf8(bytes) else { continue };
        if text.contains('\0') {
            continue;
        }
        text_files += 1;
        for (n, line) in text.lines().enumerate() {
            if NEEDLES.iter().any(|needle| line.contains(needle)) {
                let rel = file.strip_prefix(&root).unwrap_or(file);
                hits.push(format!("{}:{}: {}", rel.display(), n + 1, line.trim()));
            }
        }
    }
    assert!(text_files > 20, "only {text_files} text files read");
    assert!(
        hits.is_empty(),
        "{} line(s) cite files outside the repository; cite docs/thesis-reading.md or the thesis by section/equation/table instead:\n{}",
        hits.len(),
        hits.join("\n")
    );
}
