//! Plausibility warnings (`trackride::plausibility`) and the refusals of the static state: the
//! presets and built-in spectra give none; unit mistakes (tonnes, mm, cm³) and a hull too heavy
//! for its bump-stop travel are named with their field; a negative or non-finite static state
//! is refused.
#![cfg(test)]

mod common;

use trackride::model::{ModelError, ModelKind, RideModel};
use trackride::plausibility::{Warning, WarningKind};
use trackride::terrain::spectrum::{NAMES, TerrainSpectrum};
use trackride::vehicle::{PRESETS, Vehicle};

fn a1() -> Vehicle {
    Vehicle::load("m113a1").unwrap()
}

fn of_kind(warnings: &[Warning], kind: WarningKind) -> Vec<&Warning> {
    warnings.iter().filter(|w| w.kind == kind).collect()
}

#[test]
fn presets_and_built_in_spectra_give_no_warning() {
    for p in PRESETS {
        let v = Vehicle::load(p.name).unwrap();
        assert!(v.warnings().is_empty(), "{}: {:?}", p.name, v.warnings());
        for kind in ModelKind::ALL {
            let m = RideModel::new(&v, kind).unwrap();
            assert!(m.warnings().is_empty(), "{} Model {kind}: {:?}", p.name, m.warnings());
        }
    }
    for name in NAMES {
        let s = TerrainSpectrum::named(name).unwrap();
        assert!(s.warnings().is_empty(), "{name}: {:?}", s.warnings());
    }
    let user = TerrainSpectrum::from_file(&common::data_path("terrain_user_spectrum.csv")).unwrap();
    assert!(user.warnings().is_empty(), "{:?}", user.warnings());
}

/// A 30 t hull on the A1 suspension: the clearance is measured from static equilibrium, so the
/// model still builds with the full clearance, but the static deflection exceeds it — a
/// warning in the translational form for Models I/II and the torsional one for III/IV, naming
/// the station, the static value and the clearance.
#[test]
fn a_hull_too_heavy_for_its_bump_travel_is_named_in_both_forms() {
    let mut v = a1();
    v.hull.mass_kg = 30_000.0;
    assert!(v.warnings().is_empty(), "30 t is a plausible mass: {:?}", v.warnings());
    for kind in ModelKind::ALL {
        let m = RideModel::new(&v, kind).unwrap();
        let found = m.warnings();
        let stops = of_kind(&found, WarningKind::BumpStopClearance);
        assert_eq!(stops.len(), 1, "Model {kind}: one warning for all stations: {found:?}");
        let w = stops[0];
        assert_eq!(w.model, Some(kind));
        // The front station sinks most (the c.g. is ahead of the wheelbase centre).
        assert_eq!(w.station, Some(1), "{w:?}");
        let deflection = m.statics().suspension_deflection_m[0];
        if kind.linkage() {
            let twist = m.statics().arm_deflection_rad[0].unwrap();
            assert!(twist > 0.401, "{twist}");
            assert_eq!(w.field, "stations[1].trailing_arm.bump_stop.clearance_rad");
            assert!(
                w.message.contains(&format!("static arm twist (from the unloaded torsion bar) {twist:.4} rad")),
                "{w}"
            );
            assert!(w.message.contains("clearance 0.401 rad"), "{w}");
        } else {
            assert!(deflection > 0.1254, "{deflection}");
            assert_eq!(w.field, "stations[1].trailing_arm.idealized_bump_stop.clearance_m");
            assert!(w.message.contains(&format!("{deflection:.4} m")), "{w}");
            assert!(w.message.contains("clearance 0.1254 m"), "{w}");
        }
        assert!(w.message.contains("and so do stations 2, 3, 4, 5"), "{w}");
        assert!(w.to_string().starts_with(&format!("Model {kind}: station 1: ")), "{w}");
    }
}

#[test]
fn a_mass_in_tonnes_is_named() {
    let mut v = a1();
    v.hull.mass_kg = 8.351;
    let own = v.warnings();
    let mass = of_kind(&own, WarningKind::HullMass);
    assert_eq!(mass.len(), 1, "{own:?}");
    assert_eq!(mass[0].field, "hull.mass_kg");
    assert!(mass[0].message.contains("tonnes instead of kg"), "{}", mass[0]);
    // The model runs (a warning refuses nothing), with a hull bounce far above 3 Hz.
    let m = RideModel::new(&v, ModelKind::I).unwrap();
    let found = m.warnings();
    let hull = of_kind(&found, WarningKind::HullFrequency);
    assert_eq!(hull.len(), 1, "{found:?}");
    assert!(hull[0].message.contains("hull.mass_kg = 8.351 kg (given in tonnes instead of kg"), "{}", hull[0]);
    assert_eq!(of_kind(&found, WarningKind::StaticDeflection).len(), 1, "one for all stations: {found:?}");
    // The tracked models add the tracks' share (518 kg) to the same hull mass: Model II warns
    // too, naming hull.mass_kg and the model's total.
    let tracked = RideModel::new(&v, ModelKind::II).unwrap().warnings();
    let hull = of_kind(&tracked, WarningKind::HullFrequency);
    assert_eq!(hull.len(), 1, "{tracked:?}");
    assert!(
        hull[0].message.contains("hull.mass_kg = 8.351 kg (the model's hull with the tracks' share: 526.4 kg)"),
        "{}",
        hull[0]
    );
}

#[test]
fn lengths_in_mm_are_named() {
    let mut v = a1();
    v.track = None; // no guide wheels to keep ahead of the first road wheel
    v.stations[0].trailing_arm.as_mut().unwrap().a_t_m = 1577.0;
    v.driver.b_m = -356.0;
    v.validate().unwrap();
    let found = v.warnings();
    let lengths = of_kind(&found, WarningKind::Length);
    let fields: Vec<&str> = lengths.iter().map(|w| w.field.as_str()).collect();
    assert_eq!(fields, ["driver.b_m", "stations[1].trailing_arm.a_t_m"], "{found:?}");
    assert_eq!(lengths[1].station, Some(1));
    assert!(
        lengths[1].message.contains("= 1577 m") && lengths[1].message.contains("mm instead of m"),
        "{}",
        lengths[1]
    );
}

#[test]
fn a_spectrum_in_cubic_centimetres_is_named() {
    let text = std::fs::read_to_string(common::data_path("terrain_user_spectrum.csv")).unwrap();
    let scaled: String = text
        .lines()
        .map(|l| match l.split_once(',').map(|(f, p)| (f, p.parse::<f64>())) {
            Some((f, Ok(p))) => format!("{f},{}\n", p * 1e6),
            _ => format!("{l}\n"),
        })
        .collect();
    let s = TerrainSpectrum::from_csv_str(&scaled, "cm3.csv").unwrap();
    let found = s.warnings();
    assert_eq!(found.len(), 1, "{found:?}");
    assert_eq!(found[0].kind, WarningKind::TerrainRoughness);
    assert_eq!(found[0].field, "psd_m3");
    assert!(found[0].message.contains("cm³"), "{}", found[0]);
    // rms elevation of metres: 1000 times the pasture's 5.3 cm.
    let rms = s.rms_elevation(0.05, 5.0);
    assert!((rms / TerrainSpectrum::named("pasture").unwrap().rms_elevation(0.05, 5.0) - 1000.0).abs() < 1.0);
    assert!(found[0].message.contains(&format!("{rms:.2} m")), "{}", found[0]);
}

/// A stiffness beyond the floating-point range (2 × 1e308 overflows for both sides) is refused
/// naming its field, not reported as a wheel pulled down by the ground with a NaN load.
#[test]
fn a_non_finite_static_state_is_refused_naming_the_field() {
    let mut v = a1();
    for s in &mut v.stations {
        s.tire_stiffness_n_per_m = 1e308;
    }
    for kind in ModelKind::ALL {
        let err = RideModel::new(&v, kind).unwrap_err();
        assert!(matches!(err, ModelError::Statics { .. }), "{err}");
        let text = err.to_string();
        assert!(text.contains("stations[1].tire_stiffness_n_per_m = 1e308 N/m"), "{text}");
        assert!(text.contains("not a finite number") && !text.contains("NaN"), "{text}");
    }
}

/// With the c.g. ahead of every wheel the rear springs would have to hold the hull down and the
/// ground pull the rear wheels down: refused, naming the station and its load.
#[test]
fn a_negative_static_wheel_load_is_refused() {
    let mut v = a1();
    v.track = None;
    for s in &mut v.stations {
        s.trailing_arm.as_mut().unwrap().a_t_m -= 2.5;
    }
    for kind in [ModelKind::I, ModelKind::III] {
        let text = RideModel::new(&v, kind).unwrap_err().to_string();
        assert!(
            text.contains("no physical static equilibrium: station 4 (stations[4]) carries a static load of -"),
            "{text}"
        );
    }
}

/// Geometry that contradicts itself is named: a hull mount moved off the damper's line, an
/// idler moved without its segment's values. Omitted values are derived from the positions
/// and then agree with the thesis's tables (Tables 4.3/4.4, the A1).
#[test]
fn self_contradicting_geometry_warns_and_omitted_values_are_derived() {
    use trackride::vehicle::geometry::{SegmentEnd, implied_beta0, implied_segment};
    let mut v = a1();
    v.stations[0].trailing_arm.as_mut().unwrap().damper_mount.as_mut().unwrap().a_s_m = 2.5;
    let w = v.warnings();
    let geometry = of_kind(&w, WarningKind::Geometry);
    assert_eq!(geometry.len(), 1, "{w:?}");
    assert_eq!(geometry[0].field, "stations[1].trailing_arm.damper_mount.beta0_rad");
    assert!(geometry[0].message.contains("omit beta0_rad"), "{}", geometry[0]);

    let mut v = a1();
    v.track.as_mut().unwrap().rear_wheel.a_m = -2.6;
    let w = v.warnings();
    let fields: Vec<&str> = of_kind(&w, WarningKind::Geometry).iter().map(|w| w.field.as_str()).collect();
    assert_eq!(fields, ["track.trailing.length_m", "track.trailing.inclination_rad"], "{w:?}");

    // Derived values: β0 of the A1's mounts 39.2° (Table 4.3: 40°); trailing segment length
    // 0.656 m, inclination 0.206 rad, clearance 0.0695 m (Table 4.4: 0.655, 0.209, 0.0696).
    let v = a1();
    let arm = v.stations[0].trailing_arm.as_ref().unwrap();
    let beta = implied_beta0(arm, arm.damper_mount.as_ref().unwrap());
    assert!((beta.to_degrees() - 39.19).abs() < 0.01, "{}", beta.to_degrees());
    let mut bare = a1();
    let t = bare.track.as_mut().unwrap();
    t.trailing = trackride::vehicle::TrackSegment {
        length_m: None,
        inclination_rad: None,
        clearance_m: None,
        ..t.trailing.clone()
    };
    let g = implied_segment(&bare, SegmentEnd::Trailing).unwrap();
    assert!((g.length_m - 0.6557).abs() < 1e-3 && (g.inclination_rad.unwrap() - 0.2062).abs() < 1e-3, "{g:?}");
    let d = bare.segment_clearance(SegmentEnd::Trailing).unwrap();
    assert!((d - 0.0696).abs() / 0.0696 < 0.05, "{d}");
    assert!(bare.warnings().is_empty(), "{:?}", bare.warnings());
    RideModel::new(&bare, ModelKind::IV).unwrap();
}
