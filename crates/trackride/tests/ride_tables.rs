//! Thesis Tables 5.2–5.5: average absorbed power at the driver's seat, 15 km/h, judged by
//! `trackride::thesis::tables_5_2_to_5_5` (tolerance and known-deviation classes there).
#![cfg(test)]
#![allow(missing_docs)]

use trackride::model::{LinearDamping, ModelKind, RideModel};
use trackride::random_response::{RandomLinearization, RandomOptions};
use trackride::ride::quality::ride_quality;
use trackride::speed::Speed;
use trackride::terrain::spectrum::TerrainSpectrum;
use trackride::thesis::{self, AbsorbedPowerValues, Verdict};
use trackride::vehicle::Vehicle;

/// (table, entry, relative error) of every entry under reading `k` of `values`.
fn errors(values: &[AbsorbedPowerValues], k: usize) -> Vec<(String, String, f64)> {
    values.iter().map(|v| (v.table.clone(), v.entry.clone(), v.error(k).unwrap())).collect()
}

/// Prints the distribution per table; returns the medians of |error| of Tables 5.2–5.5.
fn summary(label: &str, e: &[(String, String, f64)]) -> Vec<f64> {
    let mut medians = Vec::new();
    for table in ["5.2", "5.3", "5.4", "5.5"] {
        let mut a: Vec<f64> = e.iter().filter(|x| x.0 == table).map(|x| x.2.abs()).collect();
        a.sort_by(f64::total_cmp);
        let signed: Vec<f64> = e.iter().filter(|x| x.0 == table).map(|x| x.2).collect();
        let mean = signed.iter().sum::<f64>() / signed.len() as f64;
        eprintln!(
            "{label} Table {table}: median {:.1} %, 90th {:.1} %, max {:.1} %, mean signed {:+.1} %",
            100.0 * a[a.len() / 2],
            100.0 * a[a.len() * 9 / 10],
            100.0 * a[a.len() - 1],
            100.0 * mean
        );
        medians.push(a[a.len() / 2]);
    }
    medians
}

/// Tables 5.2–5.5, all 192 entries, with the harmonic reading of the random-input
/// linearization (`RandomLinearization::Harmonic`: local coefficients per 0.1 Hz bin for the
/// moving vehicle's input at a fixed amplitude of 1 inch; not fitted to Chapter 5: 0.0254 m is
/// the thesis-era unit harmonic amplitude, and Table 4.10's fit, 0.0267 m, gives medians 25.7 /
/// 8.0 / 9.1 / 6.3 % instead). Measured: medians 21.9 / 6.0 / 9.3 / 3.3 % (Tables 5.2 / 5.3 /
/// 5.4 / 5.5), 123 of 192 within tolerance. Held: the medians (to a point or two); no entry
/// outside (every entry beyond the tolerance in a class of `known_deviations_absorbed_power.csv`
/// and inside its band); every class holding at least one entry; and every entry of the tracked
/// models (II, IV) on the three rough terrains below 10 Hz within tolerance, but for the A1 in
/// Model IV (14-16 % high with the physical damper lever: a listed class).
#[test]
fn tables_5_2_to_5_5_harmonic_reading() {
    let t = thesis::tables_5_2_to_5_5().unwrap();
    assert_eq!(t.options, thesis::absorbed_power_options());
    assert_eq!(t.entries.len(), 192);
    let e: Vec<(String, String, f64)> =
        t.entries.iter().map(|x| (x.table.clone(), x.comparison.entry.clone(), x.comparison.error.unwrap())).collect();
    let medians = summary("harmonic 0.0254 m", &e);
    for (table, median, bound) in
        [("5.2", medians[0], 0.24), ("5.3", medians[1], 0.07), ("5.4", medians[2], 0.11), ("5.5", medians[3], 0.04)]
    {
        assert!(median <= bound, "Table {table}: median {:.1} %", 100.0 * median);
    }
    let outside: Vec<String> = t
        .entries
        .iter()
        .filter(|x| x.comparison.verdict == Verdict::Outside)
        .map(|x| format!("Table {} {}: {:+.1} %", x.table, x.comparison.entry, 100.0 * x.comparison.error.unwrap()))
        .collect();
    assert!(outside.is_empty(), "beyond tolerance and in no known-deviation class: {outside:#?}");
    for x in t.entries.iter().filter(|x| x.is_tracked_on_rough_terrain()) {
        let a1_iv = x.comparison.entry.starts_with("IV m113a1 ");
        assert!(
            x.comparison.verdict == Verdict::Within || a1_iv,
            "Table {} {}: {:+.1} %",
            x.table,
            x.comparison.entry,
            100.0 * x.comparison.error.unwrap()
        );
    }
    for class in &t.classes {
        let held = t.entries.iter().filter(|x| x.comparison.reason.as_deref() == Some(class.reason.as_str())).count();
        assert!(held > 0, "known-deviation class `{}` ({}) holds no entry beyond tolerance", class.entry, class.reason);
    }
    let (within, known, _) = t.counts();
    eprintln!("harmonic 0.0254 m: {within} within tolerance, {known} known deviations, of {}", t.entries.len());
}

/// The distribution of errors for the other readings, for the record (printed), and a pin of
/// the linear reading: Model I's ≤ 10 Hz results on the three rough terrains lie 3.8–10.9 %
/// above the thesis (docs/thesis-reading.md#statistical-reading; an independent linear Model I
/// was +1…+27 % high there).
#[test]
fn tables_5_2_to_5_5_other_readings() {
    let readings = [
        RandomLinearization::Linear(LinearDamping::Nominal),
        RandomLinearization::Thesis,
        RandomLinearization::Statistical,
    ];
    let options = readings.map(|linearization| RandomOptions { linearization, ..RandomOptions::default() });
    let values = thesis::absorbed_power_values(&options).unwrap();
    let e = errors(&values, 0);
    summary("linear nominal", &e);
    for (table, label, err) in &e {
        let rough = ["pasture", "plowed-field", "mvee-random"].iter().any(|t| label.contains(t));
        if table == "5.2" && rough && label.ends_with(" 10") {
            assert!(*err > 0.0 && *err < 0.12, "{label}: {:+.1} %", 100.0 * err);
        }
    }
    // The medians the README and the report quote (measured 30.6 / 26.5 / 64.2 / 58.8 % and
    // 47.3 / 37.2 / 48.2 / 45.1 %, physical damper lever), held to 2 points.
    for (k, quoted) in [(1, [0.306, 0.265, 0.642, 0.588]), (2, [0.473, 0.372, 0.482, 0.451])] {
        let lin = readings[k];
        let medians = summary(&format!("{lin:?}"), &errors(&values, k));
        for (m, q) in medians.iter().zip(quoted) {
            assert!((m - q).abs() < 0.02, "{lin:?}: median {m} against the quoted {q}");
        }
    }
}

/// With the nonlinearities off, absorbed power is proportional to the roughness coefficient:
/// scaling a terrain scales the power exactly, and plowed field / pasture = 6.5 / 3.0 (same
/// waviness 1.6, coefficients 6.5e-4 and 3.0e-4 of Table 3.2).
#[test]
fn linear_absorbed_power_scales_with_roughness() {
    let linear = RandomOptions {
        linearization: RandomLinearization::Linear(LinearDamping::Nominal),
        ..RandomOptions::default()
    };
    for kind in [ModelKind::I, ModelKind::IV] {
        let m = RideModel::new(&Vehicle::load("m113a2").unwrap(), kind).unwrap();
        let pasture = TerrainSpectrum::named("pasture").unwrap();
        let plowed = TerrainSpectrum::named("plowed-field").unwrap();
        let p = ride_quality(&m, &pasture, Speed::from_kmh(15.0), &linear, &[(0.1, 20.0)]).unwrap();
        let q = ride_quality(&m, &plowed, Speed::from_kmh(15.0), &linear, &[(0.1, 20.0)]).unwrap();
        let s =
            ride_quality(&m, &pasture.scaled(2.5).unwrap(), Speed::from_kmh(15.0), &linear, &[(0.1, 20.0)]).unwrap();
        assert!((q.total_w / p.total_w - 6.5 / 3.0).abs() < 1e-9, "Model {kind}: {}", q.total_w / p.total_w);
        assert!((s.total_w / p.total_w - 2.5).abs() < 1e-9, "Model {kind}: {}", s.total_w / p.total_w);
        assert!(
            (s.vertical_w / p.vertical_w - 2.5).abs() < 1e-9 && (s.horizontal_w / p.horizontal_w - 2.5).abs() < 1e-9
        );
    }
}

/// A single-degree-of-freedom case against its closed-form random response: a symmetric
/// two-station vehicle on rigid tires with nearly massless wheels is a base-excited oscillator in
/// bounce (pitch decouples); the driver above the c.g. feels only bounce. Its acceleration PSD is
/// |H(ω)|² ω⁴ |(1 + e^{−jωτ})/2|² S(f) with H = (k + jωc)/(k − ω²m + jωc), τ = wheelbase / V.
#[test]
fn single_degree_of_freedom_closed_form() {
    use trackride::terrain::spectrum::TerrainSpectrum;
    let toml = r#"
name = "sdof"
[hull]
mass_kg = 2000.0
pitch_inertia_kg_m2 = 3000.0
[driver]
a_m = 0.0
b_m = 0.0
[[stations]]
wheel_mass_kg = 1e-3
tire_stiffness_n_per_m = 1e12
[stations.idealized]
a_m = 1.5
stiffness_n_per_m = 50000.0
[[stations]]
wheel_mass_kg = 1e-3
tire_stiffness_n_per_m = 1e12
[stations.idealized]
a_m = -1.5
stiffness_n_per_m = 50000.0
[[shock_absorbers]]
stations = [1, 2]
c1_ns_per_m = 2000.0
c2_ns_per_m = 2000.0
c3_ns_per_m = 2000.0
c4_ns_per_m = 2000.0
vp1_m_per_s = 1.0
vp2_m_per_s = -1.0
"#;
    let v = Vehicle::from_toml_str(toml, "sdof.toml").unwrap();
    let m = RideModel::new(&v, ModelKind::I).unwrap();
    let terrain = TerrainSpectrum::named("pasture").unwrap();
    let speed = 20.0 / 3.6;
    let o = RandomOptions {
        linearization: RandomLinearization::Linear(LinearDamping::Nominal),
        ..RandomOptions::default()
    };
    let q = ride_quality(&m, &terrain, Speed::from_kmh(20.0), &o, &[(0.1, 20.0)]).unwrap();
    // Closed form, whole vehicle: k = 4 × 50 kN/m (two stations, two sides), c = 4 × 2 kN s/m.
    let (mass, k, c, tau) = (2000.0_f64, 4.0 * 50000.0, 4.0 * 2000.0, 3.0 / speed);
    let mut power = 0.0;
    let mut variance = 0.0;
    for j in 1..=200 {
        let f = 0.1 * j as f64;
        let w = std::f64::consts::TAU * f;
        let h = trackride::numeric::linalg::C64::new(k, w * c)
            / trackride::numeric::linalg::C64::new(k - w * w * mass, w * c);
        let filter = (trackride::numeric::linalg::C64::new(1.0, 0.0)
            + trackride::numeric::linalg::C64::from_polar(1.0, -w * tau))
            * 0.5;
        let sa = h.norm_sqr() * filter.norm_sqr() * w.powi(4) * terrain.temporal_psd(f, speed);
        power +=
            trackride::ride::absorbed_power::coefficient(trackride::ride::absorbed_power::Axis::Vertical, f) * sa * 0.1;
        variance += sa * 0.1;
    }
    assert!((q.vertical_w - power).abs() / power < 1e-6, "{} vs {power}", q.vertical_w);
    assert!((q.rms_vertical_m_s2 - variance.sqrt()).abs() / variance.sqrt() < 1e-6);
    assert!(q.horizontal_w.abs() < 1e-12 * q.vertical_w);
}
