//! Output directories (`reproduce --out`, `transient --out`) that are complete and from one
//! run, or absent.
//!
//! A run writes into a temporary sibling directory ([`OutputDir::begin`], a unique name in the
//! same parent, see [`crate::temp`]); [`OutputDir::commit`] writes `manifest.json` last (every
//! other file with its size and SHA-256, the command line and the trackride version), then swaps
//! the directory in by renames: the old directory to a unique backup name, the new one to the
//! target, the backup removed (on a failure of the second rename the old one is put back). A run
//! that fails or is interrupted by a signal removes its temporary directory; one killed with
//! `kill -9` leaves it, and the next writer in that parent sweeps it up.
//!
//! What is replaced must be trackride's: the target must be absent, empty, or a directory with
//! a trackride `manifest.json` that lists every file it holds, unchanged (size and SHA-256), so
//! that the files the new run does not write (stale ones of an earlier run) go and no file of
//! the user's is ever deleted. Anything else is refused (exit 2), as is a target that is an
//! input of the run or holds one, the current directory (or one holding it), a symbolic link or
//! a file.

use crate::Error;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// Name of the manifest in an output directory.
pub const MANIFEST: &str = "manifest.json";

/// The manifest of an output directory.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Manifest {
    /// Format version of the manifest (1); its presence marks the directory as trackride's.
    pub trackride_manifest: u32,
    /// Version of the trackride that wrote the directory.
    pub trackride_version: String,
    /// The command line of the run.
    pub command_line: Vec<String>,
    /// Every file of the directory but the manifest, by path.
    pub files: Vec<ManifestFile>,
}

/// One file listed in a [`Manifest`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ManifestFile {
    /// Path relative to the directory, `/`-separated.
    pub path: String,
    /// Size, bytes.
    pub size: u64,
    /// SHA-256 of the content, lower-case hex.
    pub sha256: String,
}

/// The SHA-256 of a file's content, lower-case hex.
pub fn sha256_file(path: &Path) -> std::io::Result<String> {
    use sha2::Digest;
    let mut hasher = sha2::Sha256::new();
    std::io::copy(&mut std::fs::File::open(path)?, &mut hasher)?;
    Ok(hasher.finalize().iter().map(|b| format!("{b:02x}")).collect())
}

fn bad(m: String) -> Error {
    Error::Refused(m)
}

/// The files under `dir` (not following links), as (`/`-separated relative path, path,
/// metadata), sorted by relative path.
fn files_under(dir: &Path) -> Vec<(String, PathBuf, std::fs::Metadata)> {
    let mut files = Vec::new();
    crate::inputs::walk(dir, &mut |path, meta| {
        let rel = path.strip_prefix(dir).unwrap_or(path);
        let rel = rel.components().map(|c| c.as_os_str().to_string_lossy()).collect::<Vec<_>>().join("/");
        files.push((rel, path.to_path_buf(), meta.clone()));
    });
    files.sort_by(|a, b| a.0.cmp(&b.0));
    files
}

/// Checks that the existing `place` (shown as `shown`) may be replaced (see the module
/// documentation); returns its permissions when it exists.
fn check_replaceable(place: &Path, shown: &Path) -> Result<Option<std::fs::Permissions>, Error> {
    let Ok(meta) = std::fs::symlink_metadata(place) else { return Ok(None) };
    let shown = shown.display();
    if meta.file_type().is_symlink() {
        return Err(bad(format!("refusing to replace {shown}: it is a symbolic link; give the directory itself")));
    }
    if !meta.is_dir() {
        return Err(bad(format!("refusing to replace {shown}: it exists and is not a directory")));
    }
    let files = files_under(place);
    if files.is_empty() {
        return Ok(Some(meta.permissions()));
    }
    let refuse_foreign = |why: &str| {
        bad(format!(
            "refusing to replace {shown}: {why}, and replacing it would delete its files; remove them or choose another output directory"
        ))
    };
    let text = match std::fs::read_to_string(place.join(MANIFEST)) {
        Ok(text) => text,
        Err(_) => {
            return Err(refuse_foreign(
                "it is not empty and holds no trackride manifest.json (it was not written by trackride)",
            ));
        }
    };
    let manifest: Manifest = serde_json::from_str(&text)
        .map_err(|_| refuse_foreign(&format!("its {MANIFEST} is not a trackride manifest")))?;
    let listed: BTreeMap<&str, &ManifestFile> = manifest.files.iter().map(|f| (f.path.as_str(), f)).collect();
    let mut foreign = Vec::new();
    let mut changed = Vec::new();
    for (rel, path, meta) in &files {
        if rel == MANIFEST {
            continue;
        }
        match listed.get(rel.as_str()) {
            None => foreign.push(rel.clone()),
            Some(f) => {
                let same = meta.is_file()
                    && meta.len() == f.size
                    && sha256_file(path).is_ok_and(|h| h.eq_ignore_ascii_case(&f.sha256));
                if !same {
                    changed.push(rel.clone());
                }
            }
        }
    }
    let list = |v: &[String]| {
        let mut s = v.iter().take(5).cloned().collect::<Vec<_>>().join(", ");
        if v.len() > 5 {
            s.push_str(&format!(" and {} more", v.len() - 5));
        }
        s
    };
    if !foreign.is_empty() {
        return Err(refuse_foreign(&format!("it holds files trackride did not write ({})", list(&foreign))));
    }
    if !changed.is_empty() {
        return Err(refuse_foreign(&format!("files trackride wrote there were changed since ({})", list(&changed))));
    }
    Ok(Some(meta.permissions()))
}

/// An output directory being written (see the module documentation).
#[derive(Debug)]
pub struct OutputDir {
    /// The target as given, for messages.
    shown: PathBuf,
    /// The target, absolute, links of the parent resolved.
    place: PathBuf,
    /// The temporary directory the run writes into.
    tmp: PathBuf,
    /// Whether the directory was swapped in.
    committed: bool,
}

impl OutputDir {
    /// Checks that `target` may be written (refusals exit with 2) and makes the temporary
    /// directory to write into (its parents are created).
    pub fn begin(target: &Path) -> Result<OutputDir, Error> {
        let shown = target.to_path_buf();
        crate::inputs::check_dir(target)?;
        let fail = |e: std::io::Error, what: &Path| Error::Failed(format!("cannot create {}: {e}", what.display()));
        let place = if std::fs::symlink_metadata(target).is_ok_and(|m| !m.file_type().is_symlink()) {
            target.canonicalize().map_err(|e| fail(e, target))?
        } else {
            let name = target
                .file_name()
                .ok_or_else(|| bad(format!("{}: not a directory name to write", target.display())))?;
            let parent = target.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
            std::fs::create_dir_all(parent).map_err(|e| fail(e, parent))?;
            parent.canonicalize().map_err(|e| fail(e, parent))?.join(name)
        };
        if std::env::current_dir().and_then(|d| d.canonicalize()).is_ok_and(|cwd| cwd.starts_with(&place)) {
            return Err(bad(format!(
                "refusing to replace {}: it is the current directory or holds it; choose another output directory",
                shown.display()
            )));
        }
        let parent = place.parent().ok_or_else(|| bad(format!("{}: not a directory to replace", shown.display())))?;
        check_replaceable(&place, &shown)?;
        crate::temp::sweep_stale(parent);
        let tmp = crate::temp::sibling(&place);
        crate::temp::register(&tmp);
        if let Err(e) = std::fs::create_dir(&tmp) {
            crate::temp::unregister(&tmp);
            return Err(fail(e, &tmp));
        }
        Ok(OutputDir { shown, place, tmp, committed: false })
    }

    /// The directory to write the files into (temporary until [`OutputDir::commit`]).
    pub fn path(&self) -> &Path {
        &self.tmp
    }

    /// Writes the manifest and swaps the directory in (see the module documentation).
    pub fn commit(mut self) -> Result<(), Error> {
        let shown = self.shown.clone();
        let failure = move |e: std::io::Error, what: &str| {
            Error::Failed(format!("cannot write {} ({what}): {e}", shown.display()))
        };
        let files = files_under(&self.tmp)
            .into_iter()
            .map(|(path, full, meta)| {
                Ok(ManifestFile { path, size: meta.len(), sha256: sha256_file(&full).map_err(|e| failure(e, "hash"))? })
            })
            .collect::<Result<Vec<_>, Error>>()?;
        let manifest = Manifest {
            trackride_manifest: 1,
            trackride_version: trackride::VERSION.to_string(),
            command_line: std::env::args_os().map(|a| a.to_string_lossy().into_owned()).collect(),
            files,
        };
        let text = crate::json(&manifest)?;
        let written = std::fs::File::create(self.tmp.join(MANIFEST)).and_then(|mut f| {
            std::io::Write::write_all(&mut f, text.as_bytes())?;
            f.sync_all()
        });
        written.map_err(|e| failure(e, MANIFEST))?;
        sync_dir(&self.tmp);
        // Checked again: the directory may have changed during the run.
        let permissions = check_replaceable(&self.place, &self.shown)?;
        if let Some(p) = permissions {
            std::fs::set_permissions(&self.tmp, p).map_err(|e| failure(e, "permissions"))?;
        }
        let backup = crate::temp::sibling(&self.place);
        {
            // No signal handler runs between the renames.
            let mut guard = crate::temp::Guard::hold();
            let had_old = match std::fs::rename(&self.place, &backup) {
                Ok(()) => true,
                Err(e) if e.kind() == std::io::ErrorKind::NotFound => false,
                Err(e) => return Err(failure(e, "moving the old directory aside")),
            };
            if let Err(e) = std::fs::rename(&self.tmp, &self.place) {
                if had_old {
                    let _ = std::fs::rename(&backup, &self.place);
                }
                return Err(failure(e, "moving the new directory in"));
            }
            guard.unregister(&self.tmp);
            self.committed = true;
            if had_old {
                guard.register(&backup);
            } else {
                return finish(&self.place);
            }
        }
        let removed = std::fs::remove_dir_all(&backup);
        crate::temp::unregister(&backup);
        removed.map_err(|e| failure(e, "removing the old directory"))?;
        finish(&self.place)
    }
}

/// Makes the renames in the parent of `place` durable.
fn finish(place: &Path) -> Result<(), Error> {
    if let Some(parent) = place.parent() {
        sync_dir(parent);
    }
    Ok(())
}

fn sync_dir(dir: &Path) {
    if let Ok(d) = std::fs::File::open(dir) {
        let _ = d.sync_all();
    }
}

impl Drop for OutputDir {
    fn drop(&mut self) {
        if !self.committed {
            let _ = std::fs::remove_dir_all(&self.tmp);
            crate::temp::unregister(&self.tmp);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(name: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("trackride-outdir-{}-{name}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        dir
    }

    fn entries(dir: &Path) -> Vec<String> {
        let mut v: Vec<String> =
            std::fs::read_dir(dir).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
        v.sort();
        v
    }

    #[test]
    fn swaps_in_a_complete_directory_and_drops_stale_files() {
        let base = scratch("swap");
        let target = base.join("out");
        let first = OutputDir::begin(&target).unwrap();
        std::fs::create_dir(first.path().join("figures")).unwrap();
        std::fs::write(first.path().join("figures/a.svg"), "<svg/>").unwrap();
        std::fs::write(first.path().join("old.csv"), "x\n").unwrap();
        assert!(!target.exists(), "nothing visible before the commit");
        first.commit().unwrap();
        let manifest: Manifest =
            serde_json::from_str(&std::fs::read_to_string(target.join(MANIFEST)).unwrap()).unwrap();
        let paths: Vec<&str> = manifest.files.iter().map(|f| f.path.as_str()).collect();
        assert_eq!(paths, ["figures/a.svg", "old.csv"]);
        assert_eq!(manifest.files[1].size, 2);
        assert_eq!(manifest.files[1].sha256, sha256_file(&target.join("old.csv")).unwrap());
        let second = OutputDir::begin(&target).unwrap();
        std::fs::write(second.path().join("new.csv"), "y\n").unwrap();
        second.commit().unwrap();
        assert_eq!(entries(&target), ["manifest.json", "new.csv"]);
        assert_eq!(entries(&base), ["out"], "no temporary or backup left");
        // Dropped without a commit: the old directory stays, the temporary one goes.
        let third = OutputDir::begin(&target).unwrap();
        std::fs::write(third.path().join("partial.csv"), "z\n").unwrap();
        drop(third);
        assert_eq!(entries(&base), ["out"]);
        assert_eq!(entries(&target), ["manifest.json", "new.csv"]);
        std::fs::remove_dir_all(&base).unwrap();
    }

    #[test]
    fn refuses_what_trackride_did_not_write() {
        let base = scratch("refuse");
        let target = base.join("out");
        std::fs::create_dir(&target).unwrap();
        std::fs::write(target.join("notes.txt"), "mine").unwrap();
        let e = OutputDir::begin(&target).unwrap_err().to_string();
        assert!(e.contains("no trackride manifest"), "{e}");
        std::fs::remove_file(target.join("notes.txt")).unwrap();
        let run = OutputDir::begin(&target).unwrap();
        std::fs::write(run.path().join("a.csv"), "1\n").unwrap();
        run.commit().unwrap();
        std::fs::write(target.join("notes.txt"), "mine").unwrap();
        let e = OutputDir::begin(&target).unwrap_err().to_string();
        assert!(e.contains("did not write (notes.txt)"), "{e}");
        std::fs::remove_file(target.join("notes.txt")).unwrap();
        std::fs::write(target.join("a.csv"), "edited\n").unwrap();
        let e = OutputDir::begin(&target).unwrap_err().to_string();
        assert!(e.contains("changed since (a.csv)"), "{e}");
        std::fs::write(base.join("file"), "").unwrap();
        let e = OutputDir::begin(&base.join("file")).unwrap_err().to_string();
        assert!(e.contains("not a directory"), "{e}");
        std::fs::remove_dir_all(&base).unwrap();
    }
}
