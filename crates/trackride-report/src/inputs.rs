//! The input files of a run (vehicle files, profiles, terrain spectra, study files, shard and
//! `--resume` files), recorded as they are read, so that no output replaces one of them: an
//! output file that is an input (the same path after resolving links, or the same device and
//! inode: a hard link), or an output directory that is one or holds one, is refused (exit 2).

use crate::Error;
use std::os::unix::fs::MetadataExt;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// One input file.
struct Input {
    /// The path as given, for messages.
    shown: PathBuf,
    /// The path with links resolved.
    canonical: PathBuf,
    /// Device and inode.
    id: (u64, u64),
}

static INPUTS: Mutex<Vec<Input>> = Mutex::new(Vec::new());

fn inputs() -> std::sync::MutexGuard<'static, Vec<Input>> {
    INPUTS.lock().unwrap_or_else(|p| p.into_inner())
}

/// Records `path` as an input of the run if it names an existing file (nothing otherwise).
pub fn register(path: &Path) {
    let (Ok(meta), Ok(canonical)) = (std::fs::metadata(path), path.canonicalize()) else { return };
    if meta.is_dir() {
        return;
    }
    inputs().push(Input { shown: path.to_path_buf(), canonical, id: (meta.dev(), meta.ino()) });
}

/// Records `name` (a preset or terrain name, or a path) as an input if it names an existing
/// file.
pub fn register_name(name: &str) {
    register(Path::new(name));
}

/// Refuses to write the file `target` if it is an input of the run.
pub fn check_file(target: &Path) -> Result<(), Error> {
    let (Ok(meta), Ok(canonical)) = (std::fs::metadata(target), target.canonicalize()) else { return Ok(()) };
    let id = (meta.dev(), meta.ino());
    match inputs().iter().find(|i| i.canonical == canonical || i.id == id) {
        Some(input) => Err(Error::Refused(format!(
            "refusing to write {}: it is the input {}{}; choose another output path",
            target.display(),
            input.shown.display(),
            if input.canonical == canonical { "" } else { " (a hard link to the same file)" }
        ))),
        None => Ok(()),
    }
}

/// Refuses to replace the directory `dir` if it is an input of the run or holds one (the
/// replacement removes what it holds).
pub fn check_dir(dir: &Path) -> Result<(), Error> {
    let Ok(meta) = std::fs::symlink_metadata(dir) else { return Ok(()) };
    if !meta.is_dir() {
        return check_file(dir);
    }
    let Ok(canonical) = dir.canonicalize() else { return Ok(()) };
    let held = |input: &Input| {
        if input.canonical.starts_with(&canonical) {
            return Some(String::new());
        }
        let mut found = None;
        walk(dir, &mut |path, m| {
            if found.is_none() && (m.dev(), m.ino()) == input.id {
                found = Some(format!(" (as its hard link {})", path.display()));
            }
        });
        found
    };
    for input in inputs().iter() {
        if let Some(how) = held(input) {
            return Err(Error::Refused(format!(
                "refusing to replace the directory {}: it holds the input {}{how}, which the run would remove; choose another output directory",
                dir.display(),
                input.shown.display()
            )));
        }
    }
    Ok(())
}

/// Calls `f` on every file under `dir` (not following links), with its metadata.
pub fn walk(dir: &Path, f: &mut dyn FnMut(&Path, &std::fs::Metadata)) {
    let Ok(entries) = std::fs::read_dir(dir) else { return };
    for entry in entries.flatten() {
        let path = entry.path();
        let Ok(m) = std::fs::symlink_metadata(&path) else { continue };
        if m.is_dir() {
            walk(&path, f);
        } else {
            f(&path, &m);
        }
    }
}
