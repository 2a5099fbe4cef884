//! Terrain profiles read from CSV (`distance_m,height_m`): a damaged first row is an error, not
//! a header; a byte-order mark, CRLF and quoted cells are read; units, other separators and a
//! profile file larger than its cap are refused with the reason.
#![cfg(test)]

use trackride::terrain::{Profile, ProfileError};

/// A 0.3 m ramp: flat to 1 m, up to 0.3 m at 1.5 m, level to 10 m.
const RAMP: &str = "0,0.0\n1,0.0\n1.5,0.3\n10,0.3\n";

fn reason(text: &str) -> (usize, String) {
    match Profile::from_csv_str(text, "p.csv") {
        Err(ProfileError::Invalid { line, reason, .. }) => (line, reason),
        other => panic!("{text:?}: unexpected {other:?}"),
    }
}

/// The ramp's first row with a letter O (`0,0.0O`) was taken for a header and skipped, and
/// with the ramp's points re-referenced to the next one the ramp became flat ground: now it is
/// refused at line 1, naming the cell. With a BOM the first row is kept.
#[test]
fn a_damaged_first_row_is_not_a_header() {
    let (line, why) = reason(&RAMP.replacen("0,0.0", "0,0.0O", 1));
    assert_eq!(line, 1);
    assert!(why.starts_with("height_m (cell 2) `0.0O` is not a number"), "{why}");
    // A ramp whose first point is the foot of the slope: losing it makes the ground flat.
    let slope = "0,0\n2,0.3\n10,0.3\n";
    for text in [slope.to_string(), format!("\u{feff}{slope}"), format!("\u{feff}distance_m,height_m\n{slope}")] {
        let p = Profile::from_csv_str(&text, "bom.csv").unwrap();
        assert_eq!(p.distances(), [0.0, 2.0, 10.0], "{text:?}");
        assert_eq!(p.height(5.0), 0.3, "{text:?}");
    }
}

/// CRLF line ends and quoted numbers are read as the plain file; a unit suffix, a semicolon or
/// a tab between the cells is refused with the reason, at its line.
#[test]
fn crlf_quotes_units_and_separators() {
    let want = Profile::from_csv_str(RAMP, "ramp.csv").unwrap();
    assert_eq!(Profile::from_csv_str(&RAMP.replace('\n', "\r\n"), "crlf.csv").unwrap(), want);
    let quoted: String = RAMP.lines().map(|l| format!("\"{}\"\n", l.replace(',', "\",\""))).collect();
    assert_eq!(Profile::from_csv_str(&format!("\"distance_m\",\"height_m\"\n{quoted}"), "q.csv").unwrap(), want);
    let units: String = RAMP.lines().map(|l| format!("{} m\n", l.replace(',', " m,"))).collect();
    let (line, why) = reason(&units);
    assert_eq!(line, 1);
    assert!(why.contains("`0 m`: units are not allowed in cells: the columns are in m"), "{why}");
    let (line, why) = reason(&format!("distance_m;height_m\n{}", RAMP.replace(',', ";")));
    assert_eq!(line, 1);
    assert!(why.contains("not a semicolon"), "{why}");
    assert!(reason(&RAMP.replace(',', "\t")).1.contains("not a tab"));
    let e = Profile::from_csv_str("distance_m,height_m\n", "h.csv").unwrap_err().to_string();
    assert_eq!(e, "h.csv: a profile needs at least two points (distance_m,height_m), got 0");
}

/// A profile file larger than the 64 MiB cap is refused naming the file and the cap, without
/// reading it all; a device is refused as not a regular file.
#[test]
fn a_profile_beyond_its_cap_is_refused() {
    let dir = std::env::temp_dir().join(format!("trackride-profile-cap-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let big = dir.join("big.csv");
    let file = std::fs::File::create(&big).unwrap();
    file.set_len(trackride::io::PROFILE_CSV_CAP_BYTES + 1).unwrap(); // sparse: no disk used
    let e = Profile::from_file(&big).unwrap_err().to_string();
    assert!(e.contains("big.csv") && e.contains("larger than 64 MiB, the cap on a profile CSV"), "{e}");
    std::fs::remove_dir_all(&dir).unwrap();
    if std::path::Path::new("/dev/zero").exists() {
        let e = Profile::from_file(std::path::Path::new("/dev/zero")).unwrap_err().to_string();
        assert!(e.starts_with("cannot read profile /dev/zero: not a regular file"), "{e}");
    }
}
