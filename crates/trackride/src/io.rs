//! Reading user files with a size cap: every file trackride reads from a user (vehicle and
//! study TOML, profile and spectrum CSV, sweep result files) goes through [`read_capped`] or
//! [`read_capped_text`], so that a wrong path (`/dev/zero`, a FIFO, a huge log) is refused at
//! once instead of hanging or filling the memory.
//!
//! Each input kind has its cap, in bytes, far above any real file of that kind:
//!
//! | input                                  | cap                         |
//! |----------------------------------------|-----------------------------|
//! | vehicle description (TOML)             | [`VEHICLE_TOML_CAP_BYTES`] = 1 MiB |
//! | study file (TOML)                      | [`STUDY_TOML_CAP_BYTES`] = 1 MiB   |
//! | terrain profile (CSV)                  | [`PROFILE_CSV_CAP_BYTES`] = 64 MiB |
//! | tabulated terrain spectrum (CSV)       | [`SPECTRUM_CSV_CAP_BYTES`] = 64 MiB |
//! | sweep result file (CSV or Parquet)     | [`SWEEP_RESULT_CAP_BYTES`] = 1 GiB |
//!
//! Only regular files are read: a directory, FIFO, socket or device is refused before it is
//! opened (opening a FIFO would wait for a writer). A file is read with `Read::take(cap + 1)`,
//! so one that grows while it is read cannot pass the cap either.

use std::io::Read;
use std::path::Path;
use thiserror::Error;

/// Cap on a vehicle description (TOML), bytes: 1 MiB (the presets are about 10 KiB).
pub const VEHICLE_TOML_CAP_BYTES: u64 = 1 << 20;
/// Cap on a study file (TOML), bytes: 1 MiB (the thesis's studies are about 3 KiB).
pub const STUDY_TOML_CAP_BYTES: u64 = 1 << 20;
/// Cap on a terrain profile (CSV `distance_m,height_m`), bytes: 64 MiB (about 3 million
/// points, 300 km at 0.1 m spacing).
pub const PROFILE_CSV_CAP_BYTES: u64 = 64 << 20;
/// Cap on a tabulated terrain spectrum (CSV `spatial_frequency_cpm,psd_m3`), bytes: 64 MiB.
pub const SPECTRUM_CSV_CAP_BYTES: u64 = 64 << 20;
/// Cap on a sweep result file (CSV or Parquet), bytes: 1 GiB (a million cases, the most a
/// sweep runs, with a dozen metrics is about 200 MB of CSV).
pub const SWEEP_RESULT_CAP_BYTES: u64 = 1 << 30;

/// Why a user file could not be read. The message does not repeat the file name: the callers'
/// errors put it first (`cannot read profile FILE: …`).
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum ReadError {
    /// The operating system could not open or read it.
    #[error("{message}")]
    Io {
        /// System message.
        message: String,
    },
    /// A directory, FIFO, socket or device instead of a regular file.
    #[error("not a regular file ({kind}): give the path of a file")]
    NotRegular {
        /// What it is: `a directory` or `a FIFO, socket or device such as /dev/zero`.
        kind: &'static str,
    },
    /// Larger than the cap of its kind.
    #[error("larger than {}, the cap on {what} (is it the right file?)", size(*cap_bytes))]
    TooLarge {
        /// The input kind, e.g. `a profile CSV`.
        what: String,
        /// The cap, bytes.
        cap_bytes: u64,
    },
    /// Not UTF-8 text.
    #[error("not UTF-8 text (invalid byte at offset {offset}); save it as UTF-8")]
    NotText {
        /// Offset of the first invalid byte, bytes from the start.
        offset: usize,
    },
}

/// A size in bytes as KiB, MiB or GiB where it is a whole number of them.
fn size(bytes: u64) -> String {
    for (unit, shift) in [("GiB", 30), ("MiB", 20), ("KiB", 10)] {
        if bytes >= 1 << shift && bytes.is_multiple_of(1 << shift) {
            return format!("{} {unit}", bytes >> shift);
        }
    }
    format!("{bytes} bytes")
}

/// The bytes of the regular file `path`, refused if larger than `cap_bytes` (bytes); `what`
/// names the input kind in that error (e.g. `a profile CSV`).
pub fn read_capped(path: &Path, cap_bytes: u64, what: &str) -> Result<Vec<u8>, ReadError> {
    let io = |e: std::io::Error| ReadError::Io { message: e.to_string() };
    let too_large = || ReadError::TooLarge { what: what.to_string(), cap_bytes };
    let regular = |meta: &std::fs::Metadata| {
        if meta.is_file() {
            Ok(())
        } else if meta.is_dir() {
            Err(ReadError::NotRegular { kind: "a directory" })
        } else {
            Err(ReadError::NotRegular { kind: "a FIFO, socket or device such as /dev/zero" })
        }
    };
    // Checked before opening: opening a FIFO blocks until something writes to it.
    let meta = std::fs::metadata(path).map_err(io)?;
    regular(&meta)?;
    if meta.len() > cap_bytes {
        return Err(too_large());
    }
    let file = std::fs::File::open(path).map_err(io)?;
    regular(&file.metadata().map_err(io)?)?;
    let mut data = Vec::with_capacity(usize::try_from(meta.len()).unwrap_or(0));
    file.take(cap_bytes.saturating_add(1)).read_to_end(&mut data).map_err(io)?;
    if data.len() as u64 > cap_bytes {
        return Err(too_large());
    }
    Ok(data)
}

/// As [`read_capped`], as UTF-8 text without a leading byte-order mark (U+FEFF).
pub fn read_capped_text(path: &Path, cap_bytes: u64, what: &str) -> Result<String, ReadError> {
    let data = read_capped(path, cap_bytes, what)?;
    let mut text = String::from_utf8(data).map_err(|e| ReadError::NotText { offset: e.utf8_error().valid_up_to() })?;
    if text.starts_with('\u{feff}') {
        text.drain(..'\u{feff}'.len_utf8());
    }
    Ok(text)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(name: &str) -> std::path::PathBuf {
        let dir = std::env::temp_dir().join(format!("trackride-io-{}-{name}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        dir
    }

    /// A file at the cap is read, one byte more is refused with the cap in the message; a BOM
    /// is stripped; a directory and a device are refused without reading.
    #[test]
    fn caps_and_file_kinds() {
        let dir = scratch("caps");
        let at = dir.join("at.csv");
        std::fs::write(&at, "\u{feff}0,0\n1,1\n").unwrap();
        let len = std::fs::metadata(&at).unwrap().len();
        assert_eq!(read_capped_text(&at, len, "a profile CSV").unwrap(), "0,0\n1,1\n");
        let err = read_capped(&at, len - 1, "a profile CSV").unwrap_err();
        assert_eq!(err, ReadError::TooLarge { what: "a profile CSV".into(), cap_bytes: len - 1 });
        assert_eq!(
            err.to_string(),
            format!("larger than {} bytes, the cap on a profile CSV (is it the right file?)", len - 1)
        );
        assert!(
            ReadError::TooLarge { what: "a vehicle file".into(), cap_bytes: VEHICLE_TOML_CAP_BYTES }
                .to_string()
                .starts_with("larger than 1 MiB, the cap on a vehicle file")
        );
        assert!(matches!(read_capped(&dir, 10, "x"), Err(ReadError::NotRegular { kind: "a directory" })));
        if Path::new("/dev/zero").exists() {
            let e = read_capped(Path::new("/dev/zero"), PROFILE_CSV_CAP_BYTES, "a profile CSV").unwrap_err();
            assert!(e.to_string().contains("not a regular file"), "{e}");
        }
        let bad = dir.join("latin1.csv");
        std::fs::write(&bad, b"0,0\n1,\xe9\n").unwrap();
        assert_eq!(read_capped_text(&bad, 100, "x"), Err(ReadError::NotText { offset: 6 }));
        assert!(matches!(read_capped(&dir.join("missing"), 10, "x"), Err(ReadError::Io { .. })));
    }
}
