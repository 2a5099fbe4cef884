//! Overrides of a field the selected model never reads are refused (a sweep over one would be
//! silently flat). The rules (`trackride::model::read_fields::unread_reason`) are checked against
//! what the analyses actually do: every numeric field of the A1 is perturbed in turn, for each
//! model, and the response (modes, linear and linearized frequency response of every output, a
//! nonlinear transient over a semicircle and a block) must change exactly when the rules say the
//! model reads the field.
#![cfg(test)]

use trackride::frequency::linearize::{BumpStopTreatment, LinearizationOptions, Linearizer, amplitude};
use trackride::frequency::{self, InputPattern};
use trackride::modal;
use trackride::model::read_fields::unread_reason;
use trackride::model::{LinearDamping, LinkageReading, ModelKind, RideModel};
use trackride::terrain::Terrain;
use trackride::transient::excitation::Excitation;
use trackride::transient::{Record, TransientOptions, simulate};
use trackride::vehicle::Override;
use trackride::vehicle::Vehicle;

/// Every float leaf of the description as an override path (1-based indices) and its value.
fn leaves(v: &toml::Value, path: String, out: &mut Vec<(String, f64)>) {
    match v {
        toml::Value::Float(x) => out.push((path, *x)),
        toml::Value::Table(t) => {
            for (k, child) in t {
                let p = if path.is_empty() { k.clone() } else { format!("{path}.{k}") };
                leaves(child, p, out);
            }
        }
        toml::Value::Array(items) => {
            for (i, child) in items.iter().enumerate() {
                leaves(child, format!("{path}[{}]", i + 1), out);
            }
        }
        _ => {}
    }
}

/// What the analyses make of a model: modes, |H| of every output at three frequencies
/// (linear and locally linearized with bump stops), and peak and rms of the hull and driver
/// accelerations over semicircles of 0.3 m at 20 km/h and 0.2032 m at 15 km/h.
fn response(m: &RideModel) -> Vec<f64> {
    let mut out = Vec::new();
    for mode in modal::modes(&m.linear(LinearDamping::Nominal)).unwrap() {
        out.push(mode.undamped_hz);
        out.push(mode.damped.unwrap().damped_hz.unwrap_or(-1.0));
    }
    let n = m.station_count();
    let lin = m.linear(LinearDamping::Nominal);
    let rows: Vec<Vec<f64>> = m.output_maps().into_iter().map(|o| o.row).collect();
    let grid = [1.3, 4.0, 11.7];
    let options = LinearizationOptions {
        bump_stops: BumpStopTreatment::DescribingFunction,
        amplitude_m: 0.08,
        ..LinearizationOptions::default()
    };
    let u = |f: f64| frequency::input_vector(InputPattern::InPhase, &vec![0.0; n], f);
    let linearized = Linearizer::new(m, options).unwrap().over(&grid, InputPattern::InPhase).unwrap();
    for (f, p) in grid.iter().zip(&linearized) {
        let q = frequency::coordinate_response(&lin, *f, &u(*f)).unwrap();
        for row in &rows {
            out.push(frequency::output(row, &q).norm());
            out.push(amplitude(row, p));
        }
    }
    let t = TransientOptions {
        duration_s: 2.5,
        record: Record::Accelerations,
        output_interval_s: 5e-3,
        ..TransientOptions::default()
    };
    // The high obstacle reaches the bump stops; over the lower one the trailing track segment
    // engages in every tracked model (over the high one wheel 5 of Model II lifts off first).
    for (height, speed_kmh) in [(0.3, 20.0), (0.2032, 15.0)] {
        let run =
            Excitation::drive(Terrain::Semicircle { height_m: height }, speed_kmh / 3.6, &m.contact_points(), 1.0);
        for c in simulate(m, &run, &t).unwrap().summary() {
            out.extend([c.peak, c.rms]);
        }
    }
    out
}

/// A perturbed copy of `base` with `path` changed (by 7 %, or 0.3 % where 7 % makes the
/// description invalid, e.g. an overhang angle that must match its components); `None` if
/// neither is a valid vehicle.
fn perturbed(base: &Vehicle, path: &str, value: f64) -> Option<(Override, Vehicle)> {
    [1.07, 1.003, 0.997].iter().find_map(|f| {
        let o = Override::number(path, if value == 0.0 { 0.01 * f } else { f * value }).unwrap();
        base.with_overrides(std::slice::from_ref(&o)).ok().map(|v| (o, v))
    })
}

/// Compares the rules with the response for every float field of `base` matching `filter`,
/// every model; returns the mismatches and the number of fields the rules call unread.
fn check(base: &Vehicle, filter: &dyn Fn(&str) -> bool) -> (Vec<String>, usize, Vec<String>) {
    let mut fields = Vec::new();
    leaves(&toml::Value::try_from(base).unwrap(), String::new(), &mut fields);
    let (mut mismatches, mut unread_seen, mut skipped) = (Vec::new(), 0, Vec::new());
    for kind in ModelKind::ALL {
        let reference = response(&RideModel::new(base, kind).unwrap());
        for (path, value) in fields.iter().filter(|(p, _)| filter(p)) {
            let Some((o, changed)) = perturbed(base, path, *value) else {
                skipped.push(format!("Model {kind} {path}"));
                continue;
            };
            let model = RideModel::new(&changed, kind).unwrap();
            let unread = unread_reason(&o, base, kind, LinkageReading::Physical).is_some();
            unread_seen += usize::from(unread);
            let same = response(&model) == reference;
            if same != unread {
                mismatches.push(format!(
                    "Model {kind} {path}: rules say {}, the response {}",
                    if unread { "unread" } else { "read" },
                    if same { "is unchanged" } else { "changes" }
                ));
            }
        }
    }
    (mismatches, unread_seen, skipped)
}

#[test]
fn the_unread_rules_match_what_the_analyses_read() {
    let (mismatches, unread_seen, skipped) = check(&Vehicle::load("m113a1").unwrap(), &|_| true);
    assert!(unread_seen > 50, "{unread_seen}");
    assert!(skipped.is_empty(), "fields not perturbed: {skipped:?}");
    assert!(mismatches.is_empty(), "{}", mismatches.join("\n"));
}

/// The same with the derived values omitted (β0 from the mounts, the segments' clearances and
/// inclinations from the wheel positions): the fields they follow from are then read.
#[test]
fn the_unread_rules_follow_the_derived_values() {
    let mut v = Vehicle::load("m113a1").unwrap();
    for s in &mut v.stations {
        if let Some(m) = s.trailing_arm.as_mut().and_then(|a| a.damper_mount.as_mut()) {
            m.beta0_rad = None;
        }
    }
    let t = v.track.as_mut().unwrap();
    for seg in [&mut t.leading, &mut t.trailing] {
        seg.clearance_m = None;
        seg.inclination_rad = None;
    }
    let relevant = |p: &str| p.starts_with("track.") || p.contains("wheel_diameter_m") || p.contains("damper_mount");
    let (mismatches, unread_seen, skipped) = check(&v, &relevant);
    assert!(unread_seen > 10, "{unread_seen}");
    assert!(skipped.is_empty(), "fields not perturbed: {skipped:?}");
    assert!(mismatches.is_empty(), "{}", mismatches.join("\n"));
}
