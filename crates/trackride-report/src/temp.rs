//! Temporary files and directories of the writers: unique names beside their targets, removal
//! on SIGINT/SIGTERM/SIGHUP, and the sweeping up of those a killed run (`kill -9`, where no
//! handler runs) left behind.
//!
//! A temporary entry is named `.{prefix}.trackride.{pid}.{counter}.tmp` in the directory of its
//! target: `prefix` is the target's file name, cut so that the whole name stays within
//! [`NAME_MAX`] bytes; `pid` is the process that made it. An entry of that pattern whose process
//! no longer exists (no `/proc/{pid}`) is left over by a killed run: the first writer of this
//! process in that directory removes it ([`sweep_stale`]).
//!
//! The paths in use are registered ([`register`]); the signal handler ([`install_handler`])
//! removes them, prints the registered notes and exits with 128 + the signal (130 SIGINT, 143
//! SIGTERM, 129 SIGHUP). A writer that must not be interrupted between two steps (the renames of
//! a directory swap) holds [`Guard`] across them: the handler waits for it.

use std::collections::HashSet;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Mutex, MutexGuard, OnceLock};

/// Longest file name (bytes) of the usual Linux file systems.
pub const NAME_MAX: usize = 255;

/// The marker word of temporary names.
const MARKER: &str = "trackride";

/// Longest prefix (bytes) kept in a temporary name: room is left for the marker, a pid, a
/// counter and the dots.
const PREFIX_MAX: usize = 100;

/// What the signal handler acts on.
#[derive(Default)]
struct Registry {
    /// Temporary files and directories to remove.
    paths: Vec<PathBuf>,
    /// Lines to print on stderr when interrupted (e.g. where partial results are kept).
    notes: Vec<String>,
}

fn registry() -> MutexGuard<'static, Registry> {
    static REGISTRY: Mutex<Registry> = Mutex::new(Registry { paths: Vec::new(), notes: Vec::new() });
    REGISTRY.lock().unwrap_or_else(|poisoned| poisoned.into_inner())
}

/// Holds off the signal handler while alive (see the module documentation).
pub struct Guard(MutexGuard<'static, Registry>);

impl Guard {
    /// Waits until the handler is not running, then holds it off.
    pub fn hold() -> Guard {
        Guard(registry())
    }

    /// Registers `path` for removal on a signal, under this guard.
    pub fn register(&mut self, path: &Path) {
        self.0.paths.push(path.to_path_buf());
    }

    /// Forgets `path`, under this guard.
    pub fn unregister(&mut self, path: &Path) {
        self.0.paths.retain(|p| p != path);
    }
}

/// Registers `path` (file or directory) for removal on SIGINT/SIGTERM/SIGHUP.
pub fn register(path: &Path) {
    Guard::hold().register(path);
}

/// Forgets `path` (it was renamed into place or removed).
pub fn unregister(path: &Path) {
    Guard::hold().unregister(path);
}

/// Registers a line printed on stderr if the run is interrupted by a signal.
pub fn note_on_signal(note: String) {
    registry().notes.push(note);
}

/// Forgets every line registered by [`note_on_signal`] equal to `note`.
pub fn forget_note(note: &str) {
    registry().notes.retain(|n| n != note);
}

/// Installs the handler of SIGINT, SIGTERM and SIGHUP: remove the registered temporaries,
/// print the registered notes, exit with 128 + the signal. Without it (if it cannot be
/// installed) a signal still ends the process, leaving temporaries for [`sweep_stale`].
pub fn install_handler() {
    use signal_hook::consts::{SIGHUP, SIGINT, SIGTERM};
    let Ok(mut signals) = signal_hook::iterator::Signals::new([SIGINT, SIGTERM, SIGHUP]) else { return };
    let spawned = std::thread::Builder::new().name("signals".into()).spawn(move || {
        if let Some(signal) = signals.forever().next() {
            let registry = registry();
            for path in registry.paths.iter().rev() {
                remove_entry(path);
            }
            for note in &registry.notes {
                eprintln!("{note}");
            }
            // Exit while still holding the registry: no writer starts a rename after this.
            std::process::exit(128 + signal);
        }
    });
    drop(spawned);
}

/// Removes a file, or a directory with its content; silently if it is absent.
fn remove_entry(path: &Path) {
    match std::fs::symlink_metadata(path) {
        Ok(m) if m.is_dir() => drop(std::fs::remove_dir_all(path)),
        Ok(_) => drop(std::fs::remove_file(path)),
        Err(_) => {}
    }
}

/// A unique temporary name in the directory of `target` (see the module documentation).
pub fn sibling(target: &Path) -> PathBuf {
    static COUNTER: AtomicU64 = AtomicU64::new(0);
    let n = COUNTER.fetch_add(1, Ordering::Relaxed);
    let name = target.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    let name = format!(".{}.{MARKER}.{}.{n}.tmp", truncate(&name, PREFIX_MAX), std::process::id());
    target.with_file_name(name)
}

/// The longest prefix of `s` of at most `max` bytes that ends on a character boundary.
pub fn truncate(s: &str, max: usize) -> &str {
    let mut end = s.len().min(max);
    while !s.is_char_boundary(end) {
        end -= 1;
    }
    &s[..end]
}

/// The pid in a temporary name of the pattern, or `None` for any other name.
fn temporary_pid(name: &str) -> Option<u32> {
    let rest = name.strip_prefix('.')?.strip_suffix(".tmp")?;
    let mut parts = rest.rsplitn(4, '.');
    let counter = parts.next()?;
    let pid = parts.next()?;
    let marker = parts.next()?;
    parts.next()?;
    (marker == MARKER && counter.bytes().all(|b| b.is_ascii_digit()) && !counter.is_empty())
        .then(|| pid.parse().ok())
        .flatten()
}

/// Whether process `pid` may be running. Without `/proc` every process may be.
fn alive(pid: u32) -> bool {
    !Path::new("/proc/self").exists() || Path::new("/proc").join(pid.to_string()).exists()
}

/// Removes the temporaries of the pattern in `dir` whose process is gone (left by a killed
/// run), once per directory and process. Errors are ignored: a leftover is only clutter.
pub fn sweep_stale(dir: &Path) {
    static SWEPT: OnceLock<Mutex<HashSet<PathBuf>>> = OnceLock::new();
    let dir = if dir.as_os_str().is_empty() { Path::new(".") } else { dir };
    let key = dir.canonicalize().unwrap_or_else(|_| dir.to_path_buf());
    {
        let mut swept = SWEPT.get_or_init(Default::default).lock().unwrap_or_else(|p| p.into_inner());
        if !swept.insert(key) {
            return;
        }
    }
    let Ok(entries) = std::fs::read_dir(dir) else { return };
    let me = std::process::id();
    for entry in entries.flatten() {
        let name = entry.file_name();
        let Some(pid) = name.to_str().and_then(temporary_pid) else { continue };
        if pid != me && !alive(pid) {
            remove_entry(&entry.path());
        }
    }
}

/// Whether `name` is a temporary name of the pattern (made by any process).
#[cfg(test)]
pub fn is_temporary(name: &str) -> bool {
    temporary_pid(name).is_some()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_unique_short_and_recognized() {
        let long = "é".repeat(125); // 250 bytes
        let target = Path::new("dir").join(&long);
        let (a, b) = (sibling(&target), sibling(&target));
        assert_ne!(a, b);
        let name = a.file_name().unwrap().to_str().unwrap();
        assert!(name.len() <= NAME_MAX, "{} bytes", name.len());
        assert_eq!(a.parent(), Some(Path::new("dir")));
        assert_eq!(temporary_pid(name), Some(std::process::id()));
        assert!(is_temporary(sibling(Path::new("a.b.c")).file_name().unwrap().to_str().unwrap()));
        for other in [".x.tmp", "x.trackride.1.2.tmp", ".x.trackride.p.2.tmp", ".x.other.1.2.tmp", ".trackride.1.2.tmp"]
        {
            assert!(!is_temporary(other), "{other}");
        }
    }

    #[test]
    fn stale_temporaries_of_dead_processes_are_swept() {
        let dir = std::env::temp_dir().join(format!("trackride-temp-sweep-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        // pid_max is at most 2^22 on Linux: this process cannot exist.
        let dead = dir.join(".r.csv.trackride.99999999.0.tmp");
        let dead_dir = dir.join(".report.trackride.99999999.1.tmp");
        let mine = sibling(&dir.join("r.csv"));
        let foreign = dir.join(".r.csv.99999999.0.tmp");
        std::fs::write(&dead, "x").unwrap();
        std::fs::create_dir_all(dead_dir.join("figures")).unwrap();
        std::fs::write(&mine, "x").unwrap();
        std::fs::write(&foreign, "x").unwrap();
        sweep_stale(&dir);
        assert!(!dead.exists() && !dead_dir.exists());
        assert!(mine.exists() && foreign.exists());
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
