//! Bad vehicle descriptions: every file in `tests/data/bad_vehicles/` is rejected with a
//! specific error (variant, field path, line, file name, reason), unreadable paths and unknown
//! presets are reported as such, and random garbage in a real description never panics.
#![cfg(test)]

use std::panic::{self, AssertUnwindSafe};
use std::path::PathBuf;
use trackride::modal;
use trackride::model::{LinearDamping, ModelKind, RideModel};
use trackride::vehicle::{PRESETS, Vehicle, VehicleError, preset, preset_names};

fn bad_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data/bad_vehicles")
}

/// 1-based number of the `nth` (1-based) line of `text` containing `needle` (comment lines
/// skipped: each file starts with comments saying what is wrong with it).
fn nth_line_containing(text: &str, needle: &str, nth: usize) -> usize {
    text.lines()
        .enumerate()
        .filter(|(_, l)| !l.trim_start().starts_with('#') && l.contains(needle))
        .nth(nth - 1)
        .map(|(i, _)| i + 1)
        .unwrap_or_else(|| panic!("no occurrence {nth} of `{needle}`"))
}

/// 1-based number of the only non-comment line of `text` containing `needle`.
fn line_containing(text: &str, needle: &str) -> usize {
    let count = text.lines().filter(|l| !l.trim_start().starts_with('#') && l.contains(needle)).count();
    assert_eq!(count, 1, "`{needle}` is on {count} lines, expected exactly one");
    nth_line_containing(text, needle, 1)
}

/// Length of the longest run of digits in `s` (a huge value printed in full has hundreds).
fn longest_digit_run(s: &str) -> usize {
    s.split(|c: char| !c.is_ascii_digit()).map(str::len).max().unwrap_or(0)
}

/// A bad file, loaded with `Vehicle::from_file`, and the error it gave.
struct Bad {
    text: String,
    file: String,
    err: VehicleError,
}

fn bad(name: &str) -> Bad {
    let path = bad_dir().join(name);
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()));
    let err = match Vehicle::from_file(&path) {
        Ok(v) => panic!("{name} was accepted: {v:?}"),
        Err(e) => e,
    };
    Bad { text, file: path.display().to_string(), err }
}

impl Bad {
    fn line(&self, needle: &str) -> usize {
        line_containing(&self.text, needle)
    }

    fn nth_line(&self, needle: &str, nth: usize) -> usize {
        nth_line_containing(&self.text, needle, nth)
    }

    /// Asserts an `Invalid` error at `field` on `line` whose reason contains every phrase.
    fn invalid(&self, field: &str, line: usize, phrases: &[&str]) -> &Self {
        let VehicleError::Invalid { file, field: f, line: l, reason } = &self.err else {
            panic!("expected VehicleError::Invalid at `{field}`, got {:?}", self.err);
        };
        assert_eq!(file, &self.file);
        assert_eq!(f, field, "{}", self.err);
        assert_eq!(self.err.field(), Some(field));
        assert_eq!(*l, Some(line), "{}", self.err);
        assert_eq!(self.err.line(), Some(line));
        for phrase in phrases {
            assert!(reason.contains(phrase), "reason `{reason}` lacks `{phrase}`");
        }
        let shown = self.err.to_string();
        assert!(shown.starts_with(&format!("{}:{line}: ", self.file)), "{shown}");
        assert!(shown.contains(&format!("field `{field}`")), "{shown}");
        assert!(shown.contains(reason.as_str()), "{shown}");
        self
    }

    /// Asserts a `Syntax` error on `line` whose message contains every phrase.
    fn syntax(&self, line: usize, phrases: &[&str]) -> &Self {
        let VehicleError::Syntax { file, line: l, message } = &self.err else {
            panic!("expected VehicleError::Syntax, got {:?}", self.err);
        };
        assert_eq!(file, &self.file);
        assert_eq!(*l, Some(line), "{}", self.err);
        assert_eq!(self.err.line(), Some(line));
        assert_eq!(self.err.field(), None);
        for phrase in phrases {
            assert!(message.contains(phrase), "message `{message}` lacks `{phrase}`");
        }
        let shown = self.err.to_string();
        assert!(shown.starts_with(&format!("{}:{line}: ", self.file)), "{shown}");
        assert!(shown.contains(message.as_str()), "{shown}");
        self
    }

    /// Asserts that replacing the one occurrence of `from` by `to` makes the file valid, i.e.
    /// that the file is wrong for the tested reason only.
    fn fixed_by(&self, from: &str, to: &str) {
        assert_eq!(self.text.matches(from).count(), 1, "`{from}` must occur once");
        let fixed = self.text.replacen(from, to, 1);
        if let Err(e) = Vehicle::from_toml_str(&fixed, "fixed.toml") {
            panic!("still invalid after replacing `{from}` by `{to}`: {e}");
        }
    }
}

// ---------------------------------------------------------------- hull and driver

#[test]
fn negative_hull_mass() {
    let b = bad("hull_mass_negative.toml");
    b.invalid("hull.mass_kg", b.line("mass_kg = -2000.0"), &["must be positive", "-2000"]);
    b.fixed_by("mass_kg = -2000.0", "mass_kg = 2000.0");
}

#[test]
fn negative_track_share() {
    let b = bad("hull_track_share_negative.toml");
    b.invalid("hull.track_share_kg", b.line("track_share_kg = -200.0"), &["must not be negative", "-200"]);
    b.fixed_by("track_share_kg = -200.0", "track_share_kg = 200.0");
}

/// The earlier schema gave the tracked models' hull mass (with the tracks' share); it is
/// refused with the share to give instead, so no file silently keeps the old meaning.
#[test]
fn earlier_form_of_the_tracked_hull_mass() {
    let b = bad("hull_mass_tracked_earlier_form.toml");
    b.invalid("hull.mass_tracked_kg", b.line("mass_tracked_kg = 2200.0"), &["track_share_kg = 200", "earlier form"]);
    b.fixed_by("mass_tracked_kg = 2200.0", "track_share_kg = 200.0");
}

#[test]
fn zero_pitch_inertia() {
    let b = bad("hull_pitch_inertia_zero.toml");
    b.invalid("hull.pitch_inertia_kg_m2", b.line("pitch_inertia_kg_m2 = 0.0"), &["must be positive, got 0"]);
    b.fixed_by("pitch_inertia_kg_m2 = 0.0", "pitch_inertia_kg_m2 = 3000.0");
}

#[test]
fn track_without_track_share() {
    let b = bad("track_without_track_share.toml");
    // A missing field points at the table that should hold it.
    b.invalid("hull.track_share_kg", b.line("[hull]"), &["is required when the vehicle has a [track]"]);
    b.fixed_by("[hull]\n", "[hull]\ntrack_share_kg = 200.0\n");
}

#[test]
fn minus_infinite_driver_position() {
    let b = bad("driver_position_minus_inf.toml");
    b.invalid("driver.b_m", b.line("b_m = -inf"), &["must be a finite number", "-inf"]);
    b.fixed_by("b_m = -inf", "b_m = -0.3");
}

#[test]
fn blank_name() {
    let b = bad("empty_name.toml");
    b.invalid("name", b.line("name = \"  \""), &["must not be empty"]);
    b.fixed_by("name = \"  \"", "name = \"compact\"");
}

// ---------------------------------------------------------------- stations

#[test]
fn negative_tire_stiffness() {
    let b = bad("tire_stiffness_negative.toml");
    b.invalid(
        "stations[2].tire_stiffness_n_per_m",
        b.line("tire_stiffness_n_per_m = -400000.0"),
        &["must be positive", "-400000"],
    );
    b.fixed_by("= -400000.0", "= 400000.0");
}

#[test]
fn nan_value() {
    let b = bad("value_nan.toml");
    b.invalid("stations[3].idealized.stiffness_n_per_m", b.line("= nan"), &["must be a finite number", "NaN"]);
    b.fixed_by("= nan", "= 60000.0");
}

#[test]
fn infinite_value() {
    let b = bad("value_inf.toml");
    // Reported as not finite (not as "must be positive": +inf is positive).
    b.invalid("stations[2].wheel_mass_kg", b.line("wheel_mass_kg = inf"), &["must be a finite number, got inf"]);
    b.fixed_by("= inf", "= 50.0");
}

#[test]
fn nan_in_dotted_keys() {
    let b = bad("dotted_keys_nan.toml");
    b.invalid(
        "stations[2].idealized.stiffness_n_per_m",
        b.line("idealized.stiffness_n_per_m = nan"),
        &["must be a finite number"],
    );
    b.fixed_by("= nan", "= 60000.0");
}

#[test]
fn zero_tire_stiffness_in_inline_station_array() {
    let b = bad("stations_inline_array.toml");
    b.invalid(
        "stations[2].tire_stiffness_n_per_m",
        b.line("tire_stiffness_n_per_m = 0.0"),
        &["must be positive, got 0"],
    );
    b.fixed_by("tire_stiffness_n_per_m = 0.0", "tire_stiffness_n_per_m = 400000.0");
}

#[test]
fn negative_linkage_friction() {
    let b = bad("linkage_friction_negative.toml");
    b.invalid(
        "stations[1].linkage_friction_n",
        b.line("linkage_friction_n = -100.0"),
        &["must not be negative", "-100"],
    );
    b.fixed_by("linkage_friction_n = -100.0", "linkage_friction_n = 100.0");
}

#[test]
fn stations_out_of_order() {
    let b = bad("stations_out_of_order.toml");
    b.invalid(
        "stations[3].idealized.a_m",
        b.line("a_m = 0.0"),
        &["from front to rear", "the wheel of station 3 at 0.0000 m is not behind that of station 2 at -1.0000 m"],
    );
    b.fixed_by("a_m = 0.0", "a_m = -2.0");
}

#[test]
fn trailing_arm_stations_out_of_order() {
    let b = bad("stations_out_of_order_trailing_arm.toml");
    b.invalid(
        "stations[4].trailing_arm.a_t_m",
        b.line("a_t_m = 0.300"),
        &["from front to rear", "the wheel of station 4 at 0.0077 m is not behind that of station 3 at -0.0483 m"],
    );
    b.fixed_by("a_t_m = 0.300", "a_t_m = -0.423");
}

#[test]
fn stations_at_the_same_position() {
    let b = bad("stations_same_position.toml");
    b.invalid(
        "stations[2].trailing_arm.a_t_m",
        b.nth_line("a_t_m = 1.0", 2),
        &["the wheel of station 2 at 0.7237 m is not behind that of station 1 at 0.7237 m"],
    );
}

#[test]
fn mixed_stations_out_of_order() {
    let b = bad("stations_mixed_out_of_order.toml");
    b.invalid("stations[2].idealized.a_m", b.line("a_m = 0.8"), &["from front to rear"]);
}

#[test]
fn only_one_station() {
    let b = bad("only_one_station.toml");
    b.invalid("stations", b.line("[[stations]]"), &["at least 2 road-wheel stations, got 1"]);
}

#[test]
fn no_stations_at_all() {
    let b = bad("no_stations.toml");
    // A field missing at the root is reported at line 1.
    b.syntax(1, &["missing field `stations`"]);
}

#[test]
fn station_with_both_suspensions() {
    let b = bad("station_both_suspensions.toml");
    b.invalid(
        "stations[2]",
        b.nth_line("[[stations]]", 2),
        &["has both an `idealized` and a `trailing_arm` suspension"],
    );
}

#[test]
fn station_without_suspension() {
    let b = bad("station_no_suspension.toml");
    b.invalid("stations[2]", b.nth_line("[[stations]]", 2), &["has no suspension", "`idealized` or a `trailing_arm`"]);
}

#[test]
fn missing_trailing_arm_field() {
    let b = bad("missing_required_field.toml");
    // Points at the table lacking the field.
    b.syntax(
        b.nth_line("[stations.trailing_arm]", 1),
        &["table `stations[1].trailing_arm`: missing field `arm_length_m`"],
    );
}

#[test]
fn missing_trailing_arm_field_in_station_3() {
    let b = bad("missing_field_in_station_3.toml");
    // Names the table (1-based station) and points at its header.
    b.syntax(
        b.nth_line("[stations.trailing_arm]", 3),
        &["table `stations[3].trailing_arm`: missing field `k_theta_nm_per_rad`"],
    );
    b.fixed_by("a_t_m = -0.8\n", "a_t_m = -0.8\nk_theta_nm_per_rad = 8000.0\n");
}

#[test]
fn wrong_type_in_nested_damper_mount() {
    let b = bad("damper_mount_wrong_type.toml");
    b.syntax(
        b.line("beta0_rad = \"0.7\""),
        &["field `stations[2].trailing_arm.damper_mount.beta0_rad`: invalid type: string \"0.7\", expected f64"],
    );
    b.fixed_by("\"0.7\"", "0.7");
}

#[test]
fn wrong_type_in_inline_table() {
    let b = bad("inline_table_wrong_type.toml");
    b.syntax(
        b.line("clearance_rad = \"0.4 rad\""),
        &["field `stations[3].trailing_arm.bump_stop.clearance_rad`: invalid type: string \"0.4 rad\", expected f64"],
    );
    b.fixed_by("\"0.4 rad\"", "0.4");
}

// ---------------------------------------------------------------- trailing arms

#[test]
fn theta0_in_degrees() {
    let b = bad("theta0_in_degrees.toml");
    b.invalid(
        "stations[2].trailing_arm.theta0_rad",
        b.line("theta0_rad = 23.0"),
        &["must lie within ±80°", "got 23 rad", "angles are in radians"],
    );
    b.fixed_by("theta0_rad = 23.0", "theta0_rad = 0.401");
}

#[test]
fn huge_value_is_echoed_compactly() {
    let b = bad("theta0_huge.toml");
    b.invalid(
        "stations[2].trailing_arm.theta0_rad",
        b.line("theta0_rad = 1e308"),
        &["must lie within ±80° (±1.3963 rad), got 1e308 rad; angles are in radians"],
    );
    let shown = b.err.to_string();
    assert!(longest_digit_run(&shown) < 20, "{shown}");
    b.fixed_by("theta0_rad = 1e308", "theta0_rad = 0.4");
}

#[test]
fn zeta0_inconsistent_with_overhang() {
    let b = bad("zeta0_inconsistent.toml");
    b.invalid(
        "stations[1].trailing_arm.damper_mount.zeta0_rad",
        b.line("zeta0_rad = 0.724"),
        &["0.724 rad is inconsistent with atan2(s_p_m, s_l_m) = 0.6435 rad"],
    );
    b.fixed_by("zeta0_rad = 0.724", "zeta0_rad = 0.64");
}

#[test]
fn damped_trailing_arm_without_damper_mount() {
    let b = bad("damper_without_mount.toml");
    b.invalid(
        "stations[2].trailing_arm.damper_mount",
        b.nth_line("[stations.trailing_arm]", 2),
        &["is required", "shock_absorbers[1] is fitted at this trailing-arm station"],
    );
    b.fixed_by("stations = [1, 2]", "stations = [1]");
}

#[test]
fn negative_torsional_bump_stop_clearance_in_inline_table() {
    let b = bad("torsional_bump_stop_negative_clearance.toml");
    b.invalid(
        "stations[3].trailing_arm.bump_stop.clearance_rad",
        b.line("clearance_rad = -0.401"),
        &["must be positive, got -0.401"],
    );
    b.fixed_by("clearance_rad = -0.401", "clearance_rad = 0.401");
}

// ---------------------------------------------------------------- shock absorbers

#[test]
fn break_velocity_vp1_zero() {
    let b = bad("shock_vp1_zero.toml");
    b.invalid(
        "shock_absorbers[1].vp1_m_per_s",
        b.line("vp1_m_per_s = 0.0"),
        &["extension break velocity must be positive", "vp1 > 0 > vp2"],
    );
    b.fixed_by("vp1_m_per_s = 0.0", "vp1_m_per_s = 0.3");
}

#[test]
fn break_velocity_vp2_positive() {
    let b = bad("shock_vp2_positive.toml");
    b.invalid(
        "shock_absorbers[1].vp2_m_per_s",
        b.line("vp2_m_per_s = 0.25"),
        &["compression break velocity must be negative", "0.25"],
    );
    b.fixed_by("vp2_m_per_s = 0.25", "vp2_m_per_s = -0.25");
}

#[test]
fn break_velocity_vp2_zero() {
    let b = bad("shock_vp2_zero.toml");
    b.invalid(
        "shock_absorbers[1].vp2_m_per_s",
        b.line("vp2_m_per_s = 0.0"),
        &["compression break velocity must be negative"],
    );
    b.fixed_by("vp2_m_per_s = 0.0", "vp2_m_per_s = -0.3");
}

#[test]
fn shock_absorber_beyond_last_station() {
    let b = bad("shock_station_beyond_last.toml");
    b.invalid(
        "shock_absorbers[1].stations",
        b.line("stations = [1, 6]"),
        &["station 6 does not exist", "numbered 1 to 5"],
    );
    b.fixed_by("stations = [1, 6]", "stations = [1, 5]");
}

#[test]
fn shock_absorber_at_station_zero() {
    let b = bad("shock_station_zero.toml");
    b.invalid(
        "shock_absorbers[1].stations",
        b.line("stations = [0, 3]"),
        &["station 0 does not exist", "numbered 1 to 3"],
    );
    b.fixed_by("stations = [0, 3]", "stations = [1, 3]");
}

#[test]
fn negative_shock_absorber_station() {
    let b = bad("shock_station_negative.toml");
    b.syntax(b.line("stations = [-1, 3]"), &["field `shock_absorbers[1].stations[1]`: invalid value: integer `-1`"]);
}

#[test]
fn station_damped_by_two_shock_absorbers() {
    let b = bad("shock_station_twice.toml");
    b.invalid("shock_absorbers[2].stations", b.line("stations = [3]"), &["station 3 has more than one shock absorber"]);
    b.fixed_by("stations = [3]", "stations = [2]");
}

#[test]
fn station_listed_twice_by_one_shock_absorber() {
    let b = bad("shock_station_listed_twice.toml");
    b.invalid(
        "shock_absorbers[1].stations",
        b.line("stations = [1, 1]"),
        &["station 1 has more than one shock absorber"],
    );
    b.fixed_by("stations = [1, 1]", "stations = [1]");
}

#[test]
fn shock_absorber_without_station() {
    let b = bad("shock_no_stations.toml");
    b.invalid("shock_absorbers[1].stations", b.line("stations = []"), &["lists no station"]);
}

// ---------------------------------------------------------------- track

#[test]
fn front_guide_wheel_behind_first_station() {
    let b = bad("front_guide_wheel_behind_first_station.toml");
    b.invalid(
        "track.front_wheel.a_m",
        b.line("a_m = 0.8"),
        &["front guide wheel at 0.8 m must be ahead of the first road wheel (1.0000 m)"],
    );
    b.fixed_by("a_m = 0.8", "a_m = 1.5");
}

#[test]
fn rear_guide_wheel_ahead_of_last_road_wheel() {
    let b = bad("rear_guide_wheel_ahead_of_last_wheel.toml");
    b.invalid("track.rear_wheel.a_m", b.line("a_m = -1.2"), &["must be behind the last road wheel"]);
}

#[test]
fn unknown_guide_wheel_role() {
    let b = bad("guide_wheel_role_unknown.toml");
    b.syntax(
        b.line("role = \"roller\""),
        &["field `track.rear_wheel.role`: unknown variant `roller`", "`sprocket` or `idler`"],
    );
}

// ---------------------------------------------------------------- schema and syntax

#[test]
fn unknown_field_at_root() {
    let b = bad("unknown_field_root.toml");
    b.syntax(b.line("descripton ="), &["unknown field `descripton`", "`description`"]);
    b.fixed_by("descripton =", "description =");
}

#[test]
fn unknown_field_in_station() {
    let b = bad("unknown_field_station.toml");
    b.syntax(
        b.line("wheel_diamter_m"),
        &["table `stations[2]`: unknown field `wheel_diamter_m`", "`wheel_diameter_m`"],
    );
    b.fixed_by("wheel_diamter_m =", "wheel_diameter_m =");
}

#[test]
fn trailing_arm_field_in_idealized_suspension() {
    let b = bad("trailing_arm_field_in_idealized.toml");
    b.syntax(
        b.line("k_theta_nm_per_rad"),
        &[
            "table `stations[2].idealized`: unknown field `k_theta_nm_per_rad`",
            "belongs to a `trailing_arm` suspension",
        ],
    );
}

#[test]
fn idealized_field_in_trailing_arm() {
    let b = bad("idealized_field_in_trailing_arm.toml");
    b.syntax(
        b.line("stiffness_n_per_m = 60000.0"),
        &[
            "table `stations[2].trailing_arm`: unknown field `stiffness_n_per_m`",
            "belongs to an `idealized` suspension",
        ],
    );
}

#[test]
fn unknown_field_in_damper_mount() {
    let b = bad("damper_mount_a_m_typo.toml");
    b.syntax(b.line("a_m = 0.6"), &["table `stations[1].trailing_arm.damper_mount`: unknown field `a_m`", "`a_s_m`"]);
    b.fixed_by("a_m = 0.6", "a_s_m = 0.6");
}

#[test]
fn unknown_field_in_damper_mount_gets_no_misleading_hint() {
    let b = bad("damper_mount_a_m_typo.toml");
    assert!(!b.err.to_string().contains("idealized"), "{}", b.err);
}

#[test]
fn syntax_error() {
    let b = bad("syntax_error.toml");
    b.syntax(b.line("[driver"), &["unclosed table"]);
    b.fixed_by("[driver\n", "[driver]\n");
}

#[test]
fn duplicate_key() {
    let b = bad("duplicate_key.toml");
    b.syntax(b.line("mass_kg = 2100.0"), &["duplicate key `mass_kg` in table `hull`"]);
}

#[test]
fn duplicate_key_in_station() {
    let b = bad("duplicate_key_in_station.toml");
    b.syntax(b.line("theta0_rad = 0.45"), &["duplicate key `theta0_rad` in table `stations[2].trailing_arm`"]);
    b.fixed_by("theta0_rad = 0.45\n", "");
}

#[test]
fn empty_file() {
    let b = bad("empty.toml");
    assert!(b.text.is_empty());
    b.syntax(1, &["missing field `name`"]);
}

#[test]
fn string_where_a_number_is_expected() {
    let b = bad("wrong_type_string.toml");
    b.syntax(
        b.line("tire_stiffness_n_per_m = \"400000.0\""),
        &["field `stations[2].tire_stiffness_n_per_m`: invalid type: string \"400000.0\", expected f64"],
    );
    b.fixed_by("\"400000.0\"", "400000.0");
}

/// `toml` deserializes 18446744073709551615 (u64::MAX, above i64::MAX) into an f64 or usize
/// field, but `toml_edit::Document::parse`, used by `source_map::line_of_path`, rejects it
/// ("integer number overflowed"), so every `Invalid` error of such a text loses its line.
#[test]
fn huge_integer_elsewhere_keeps_the_line() {
    let b = bad("theta0_in_degrees.toml");
    let text = b.text.replacen("mass_kg = 2000.0", "mass_kg = 18446744073709551615", 1);
    let err = Vehicle::from_toml_str(&text, "huge.toml").unwrap_err();
    assert_eq!(err.field(), Some("stations[2].trailing_arm.theta0_rad"));
    assert_eq!(err.line(), Some(line_containing(&text, "theta0_rad = 23.0")), "{err:?}");
}

/// Parser and schema errors name the field (or the table of a missing, unknown or duplicate
/// key) however the table is written: dotted keys, inline tables, arrays; and huge values are
/// echoed compactly. Each case edits a valid description (`theta0_huge.toml` fixed).
#[test]
fn errors_name_the_field_in_dotted_keys_inline_tables_and_arrays() {
    let valid = bad("theta0_huge.toml").text.replacen("theta0_rad = 1e308", "theta0_rad = 0.4", 1);
    Vehicle::from_toml_str(&valid, "valid.toml").unwrap();
    let station_3_arm = "[stations.trailing_arm]\na_t_m = -0.8\nb_t_m = 0.5\narm_length_m = 0.3\ntheta0_rad = 0.4\n";
    let inline = "bump_stop = { clearance_rad = 0.4, stiffness_nm_per_rad = 150000.0 }";
    let station_3_arm_all = format!("{station_3_arm}k_theta_nm_per_rad = 8000.0\n{inline}\n");
    let station_3_dotted = format!(
        "trailing_arm.a_t_m = -0.8\ntrailing_arm.b_t_m = 0.5\ntrailing_arm.arm_length_m = 0.3\n\
         trailing_arm.theta0_rad = \"0.4\"\ntrailing_arm.k_theta_nm_per_rad = 8000.0\ntrailing_arm.{inline}\n"
    );
    // (replace, by, line of the error, expected text)
    let cases: &[(&str, &str, &str, &str)] = &[
        (
            inline,
            "bump_stop = { clearance_rad = 0.4 }",
            "bump_stop = { clearance_rad = 0.4 }",
            "table `stations[1].trailing_arm.bump_stop`: missing field `stiffness_nm_per_rad`",
        ),
        (
            inline,
            "bump_stop = { clearance_m = 0.4, stiffness_nm_per_rad = 150000.0 }",
            "clearance_m",
            "table `stations[1].trailing_arm.bump_stop`: unknown field `clearance_m`, expected `clearance_rad` or",
        ),
        (
            inline,
            "bump_stop = { clearance_rad = 0.4, clearance_rad = 0.5, stiffness_nm_per_rad = 150000.0 }",
            "clearance_rad = 0.5",
            "duplicate key `clearance_rad` in table `stations[1].trailing_arm.bump_stop`",
        ),
        (
            station_3_arm,
            "trailing_arm.a_t_m = -0.8\ntrailing_arm.b_t_m = 0.5\ntrailing_arm.arm_length_m = 0.3\ntrailing_arm.theta0_rad = \"0.4\"\n[stations.trailing_arm]\n",
            "[stations.trailing_arm]\nk_theta",
            "duplicate key `trailing_arm` in table `stations[3]`",
        ),
        (
            &station_3_arm_all,
            &station_3_dotted,
            "trailing_arm.theta0_rad",
            "field `stations[3].trailing_arm.theta0_rad`: invalid type: string \"0.4\", expected f64",
        ),
        ("[driver]\na_m = 0.5\n", "[driver]\na_m = 0.5\n[hull]\n", "[hull]\nb_m", "duplicate key `hull`"),
        (
            "stations = [1, 2]",
            "stations = [1, 1e308]",
            "stations = [1, 1e308]",
            "field `shock_absorbers[1].stations[2]`: invalid type: floating point `1e308`, expected usize",
        ),
        (
            "stations = [1, 2]",
            "stations = [1, 2.0]",
            "stations = [1, 2.0]",
            "field `shock_absorbers[1].stations[2]`: invalid type: floating point `2.0`, expected usize",
        ),
        (
            "a_t_m = 0.1",
            "a_t_m = 1e308",
            "a_t_m = 1e308",
            "field `stations[2].trailing_arm.a_t_m`: stations must be listed from front to rear (wheel centres decreasing): the wheel of station 2 at 1e308 m is not behind that of station 1 at 0.7237 m",
        ),
    ];
    for &(from, to, at, expected) in cases {
        assert!(valid.contains(from), "`{from}` not in the description");
        let text = valid.replacen(from, to, 1);
        let err = Vehicle::from_toml_str(&text, "mem.toml").unwrap_err();
        let shown = err.to_string();
        // `at` may span two lines (to tell a header from its twin): the error is on the first.
        let line = text[..text.find(at).unwrap_or_else(|| panic!("`{at}` not in the text"))].matches('\n').count() + 1;
        assert!(shown.starts_with(&format!("mem.toml:{line}: ")), "`{to}`: {shown}");
        assert!(shown.contains(expected), "`{to}`:\n{shown}\nlacks\n{expected}");
        assert!(longest_digit_run(&shown) < 20, "{shown}");
    }
}

/// The schema path does not depend on `toml_edit` (which rejects integers above i64::MAX).
#[test]
fn huge_integer_elsewhere_keeps_the_field_of_a_type_error() {
    let b = bad("damper_mount_wrong_type.toml");
    let text = b.text.replacen("mass_kg = 2000.0", "mass_kg = 18446744073709551615", 1);
    let err = Vehicle::from_toml_str(&text, "huge.toml").unwrap_err();
    let line = line_containing(&text, "beta0_rad = \"0.7\"");
    assert_eq!(err.line(), Some(line), "{err}");
    let shown = err.to_string();
    assert!(shown.contains("field `stations[2].trailing_arm.damper_mount.beta0_rad`: invalid type"), "{shown}");
}

#[test]
fn huge_integer_is_accepted_for_a_float_field() {
    // A value beyond i64 parses as a float; the huge-integer line test above depends on it.
    let b = bad("hull_mass_negative.toml");
    b.fixed_by("mass_kg = -2000.0", "mass_kg = 18446744073709551615");
}

#[test]
fn integers_are_accepted_for_floats() {
    let b = bad("hull_mass_negative.toml");
    b.fixed_by("mass_kg = -2000.0", "mass_kg = 2000");
}

/// Every file of the folder is rejected with a located error naming the file, and has a test
/// above (so a new file without one is noticed).
#[test]
fn every_bad_file_is_rejected_and_covered() {
    let this = include_str!("bad_input.rs");
    let mut names: Vec<String> = std::fs::read_dir(bad_dir())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".toml"))
        .collect();
    names.sort();
    assert!(names.len() >= 14, "{names:?}");
    for name in &names {
        assert!(this.contains(&format!("bad(\"{name}\")")), "{name} has no test");
        let b = bad(name);
        assert!(b.err.line().is_some(), "{name}: {:?}", b.err);
        assert!(b.err.to_string().contains(&b.file), "{name}: {}", b.err);
        assert!(matches!(b.err, VehicleError::Syntax { .. } | VehicleError::Invalid { .. }), "{name}: {:?}", b.err);
    }
}

// ---------------------------------------------------------------- paths and presets

#[test]
fn nonexistent_path_is_io() {
    let path = bad_dir().join("does_not_exist.toml");
    for err in [Vehicle::from_file(&path).unwrap_err(), Vehicle::load(path.to_str().unwrap()).unwrap_err()] {
        let VehicleError::Io { file, message } = &err else { panic!("expected Io, got {err:?}") };
        assert_eq!(file, &path.display().to_string());
        assert!(!message.is_empty());
        assert_eq!(err.line(), None);
        assert_eq!(err.field(), None);
        let shown = err.to_string();
        assert!(shown.contains("cannot read vehicle file") && shown.contains("does_not_exist.toml"), "{shown}");
    }
    // A name that looks like a path is read as a file, not looked up as a preset.
    assert!(matches!(Vehicle::load("no_such_vehicle.toml"), Err(VehicleError::Io { .. })));
    // A directory cannot be read as a file.
    assert!(matches!(Vehicle::load(bad_dir().to_str().unwrap()), Err(VehicleError::Io { .. })));
}

#[test]
fn unknown_preset_lists_the_presets() {
    let err = Vehicle::load("m113a9").unwrap_err();
    let VehicleError::UnknownVehicle { name, presets } = &err else { panic!("expected UnknownVehicle, got {err:?}") };
    assert_eq!(name, "m113a9");
    assert_eq!(presets, &preset_names().join(", "));
    let shown = err.to_string();
    assert!(shown.contains("unknown vehicle `m113a9`"), "{shown}");
    for p in ["m113a1", "m113a2", "m113a1half"] {
        assert!(presets.split(", ").any(|n| n == p), "{presets}");
        assert!(shown.contains(p), "{shown}");
    }
    assert!(preset("m113a9").is_none());
}

#[test]
fn load_of_a_bad_file_path_gives_its_error() {
    let path = bad_dir().join("theta0_in_degrees.toml");
    let err = Vehicle::load(path.to_str().unwrap()).unwrap_err();
    assert_eq!(err.field(), Some("stations[2].trailing_arm.theta0_rad"));
    assert!(err.to_string().contains("theta0_in_degrees.toml"));
}

#[test]
fn in_memory_validation_has_no_file_line() {
    let mut v = Vehicle::load("m113a1").unwrap();
    v.hull.mass_kg = -1.0;
    let err = v.validate().unwrap_err();
    assert_eq!(err.field(), Some("hull.mass_kg"));
    assert_eq!(err.line(), None);
    assert!(err.to_string().contains("must be positive"));
}

// ---------------------------------------------------------------- garbage never panics

/// Knuth's MMIX linear congruential generator (fixed seed: the test is reproducible).
struct Lcg(u64);

impl Lcg {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1_442_695_040_888_963_407);
        self.0 >> 33
    }

    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }

    /// Uniform in [0, 1).
    fn unit(&mut self) -> f64 {
        self.next() as f64 / (1u64 << 31) as f64
    }
}

/// Byte ranges of the numeric literals of a TOML text (values, inline-table values, array
/// elements), skipping strings and comments.
fn numeric_spans(text: &str) -> Vec<std::ops::Range<usize>> {
    let mut spans = Vec::new();
    let mut offset = 0;
    for line in text.split_inclusive('\n') {
        let bytes = line.as_bytes();
        let mut in_string = false;
        let mut i = 0;
        while i < bytes.len() {
            let c = bytes[i];
            if c == b'"' {
                in_string = !in_string;
            } else if !in_string && c == b'#' {
                break;
            } else if !in_string
                && (c.is_ascii_digit() || c == b'-' || c == b'+')
                && (i == 0 || b" \t=[,{".contains(&bytes[i - 1]))
            {
                let start = i;
                while i < bytes.len() && (bytes[i].is_ascii_digit() || b".eE+-_".contains(&bytes[i])) {
                    i += 1;
                }
                if line[start..i].replace('_', "").parse::<f64>().is_ok() {
                    spans.push(offset + start..offset + i);
                }
                continue;
            }
            i += 1;
        }
        offset += line.len();
    }
    spans
}

const GARBAGE: &[&str] = &[
    "0",
    "0.0",
    "-0.0",
    "-1.0",
    "-1",
    "1",
    "7",
    "1e300",
    "-1e300",
    "1e-300",
    "1.7976931348623157e308",
    "5e-324",
    "nan",
    "+nan",
    "-nan",
    "inf",
    "+inf",
    "-inf",
    "\"12.5\"",
    "\"\"",
    "true",
    "[]",
    "{}",
    "[1.0]",
    "18446744073709551615",
    "99999999999999999999",
    "-9223372036854775808",
    "1.",
    ".5",
    "1e",
    "",
    "0x1F",
    "1__0",
    "1979-05-27",
    "=",
    "]",
    "[",
    "}",
];

/// A replacement for the numeric literal `original`: half the time the value scaled by a
/// random factor of 10⁻⁶…10⁶ (and sometimes negated), which often still parses, else garbage.
fn mutation(rng: &mut Lcg, original: &str) -> String {
    if rng.below(2) == 0 {
        let x: f64 = original.replace('_', "").parse().unwrap();
        let factor = 10f64.powi(rng.below(13) as i32 - 6) * (0.5 + rng.unit());
        let sign = if rng.below(5) == 0 { -1.0 } else { 1.0 };
        format!("{:?}", sign * x * factor)
    } else {
        GARBAGE[rng.below(GARBAGE.len())].to_string()
    }
}

fn catch<T>(f: impl FnOnce() -> T) -> Result<T, String> {
    panic::catch_unwind(AssertUnwindSafe(f)).map_err(|p| {
        p.downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| p.downcast_ref::<String>().cloned())
            .unwrap_or_default()
    })
}

#[test]
fn mutated_presets_never_panic() {
    let mut rng = Lcg(0x5EED_1234_ABCD_0001);
    let mut failures: Vec<String> = Vec::new();
    let (mut parsed, mut built, mut trials) = (0usize, 0usize, 0usize);
    for (preset, count) in PRESETS.iter().zip([2000, 500, 500]) {
        let base = preset.toml;
        let spans = numeric_spans(base);
        assert!(spans.len() > 100, "{}: only {} numbers found", preset.name, spans.len());
        for _ in 0..count {
            trials += 1;
            let mut picks: Vec<usize> = (0..1 + rng.below(3)).map(|_| rng.below(spans.len())).collect();
            picks.sort_unstable();
            picks.dedup();
            let mut text = base.to_string();
            let mut what = Vec::new();
            for &k in picks.iter().rev() {
                let span = spans[k].clone();
                let new = mutation(&mut rng, &base[span.clone()]);
                let line = base[..span.start].matches('\n').count() + 1;
                what.push(format!("line {line}: `{}` -> `{new}`", &base[span.clone()]));
                text.replace_range(span, &new);
            }
            let what = format!("{} [{}]", preset.name, what.join("; "));
            let vehicle = match catch(|| Vehicle::from_toml_str(&text, "mutant.toml")) {
                Err(p) => {
                    failures.push(format!("{what}: from_toml_str panicked: {p}"));
                    continue;
                }
                Ok(Err(e)) => {
                    let shown = e.to_string();
                    // Known bug (see huge_integer_elsewhere_keeps_the_line): an integer above
                    // i64::MAX anywhere in the text loses the line of every Invalid error.
                    let line_lost_to_huge_integer = text.contains("18446744073709551615");
                    if shown.trim().is_empty()
                        || !shown.contains("mutant.toml")
                        // Floats are shown with 6 digits; integers (20 digits at most) as given.
                        || longest_digit_run(&shown) > 20
                        || (e.line().is_none() && !line_lost_to_huge_integer)
                    {
                        failures.push(format!("{what}: poor error {e:?}"));
                    }
                    continue;
                }
                Ok(Ok(v)) => v,
            };
            parsed += 1;
            for kind in ModelKind::ALL {
                match catch(|| RideModel::new(&vehicle, kind)) {
                    Err(p) => failures.push(format!("{what}: RideModel::new(Model {kind}) panicked: {p}")),
                    Ok(Err(e)) => {
                        if e.to_string().trim().is_empty() {
                            failures.push(format!("{what}: Model {kind}: empty error"));
                        }
                    }
                    Ok(Ok(model)) => {
                        built += 1;
                        if let Err(p) = catch(|| modal::undamped_modes(&model.linear(LinearDamping::Nominal))) {
                            failures.push(format!("{what}: Model {kind}: linear/undamped_modes panicked: {p}"));
                        }
                    }
                }
            }
        }
    }
    assert!(
        failures.is_empty(),
        "{} of {trials} mutants failed:\n{}",
        failures.len(),
        failures[..failures.len().min(20)].join("\n")
    );
    // The loop must reach the model builder, not only the parser.
    assert!(parsed * 10 >= trials, "only {parsed} of {trials} mutants parsed");
    assert!(built >= parsed, "only {built} models built from {parsed} vehicles");
}
