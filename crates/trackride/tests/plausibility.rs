//! Plausibility warnings (`trackride::plausibility`) and the refusals of the static state: the
//! presets and built-in spectra give none; unit mistakes (tonnes, mm, cm³) and a hull too heavy
//! for its bump-stop travel are named with their field; a negative or non-finite static state
//! is refused.
#![allow(clippy::unwrap_used, clippy::expect_used)]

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
    v.hull.mass_tracked_kg = Some(30_000.0);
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
        let deflection = m.statics.suspension_deflection_m[0];
        if kind.linkage() {
            let twist = m.statics.arm_deflection_rad[0].unwrap();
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
    // The tracked mass is still in kg: Model II has no hull-frequency warning.
    let tracked = RideModel::new(&v, ModelKind::II).unwrap().warnings();
    assert!(of_kind(&tracked, WarningKind::HullFrequency).is_empty(), "{tracked:?}");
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
        assert!(text.contains("no physical static equilibrium: station 4 carries a static load of -"), "{text}");
    }
}
