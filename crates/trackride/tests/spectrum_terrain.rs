//! Terrain spectra: Table 3.2 values, the Belgian pavé readings of eq 3.2 and their
//! discontinuities, closed-form band variance against numeric quadrature, spatial → temporal
//! conversion (eqs 3.3–3.5), ISO 8608 classes, scaling, named lookup and CSV spectra.
#![cfg(test)]

mod common;

use common::{data_path, num, read_table};
use trackride::speed::Speed;
use trackride::terrain::spectrum::{
    IsoClass, NAMES, PaveReading, PowerLawBand, PowerLawSpectrum, SpectrumError, TerrainSpectrum,
};

fn bands(s: &TerrainSpectrum) -> &[PowerLawBand] {
    match s {
        TerrainSpectrum::PowerLaw(p) => p.bands(),
        TerrainSpectrum::Tabulated(_) => panic!("expected a power law"),
    }
}

fn rel(a: f64, b: f64) -> f64 {
    ((a - b) / b).abs()
}

/// Composite Simpson in ln Ω over [a, b] (a > 0), split at `breaks` so no panel straddles a jump.
fn quad(f: &dyn Fn(f64) -> f64, a: f64, b: f64, breaks: &[f64]) -> f64 {
    let mut edges = vec![a];
    edges.extend(breaks.iter().copied().filter(|&x| x > a && x < b));
    edges.push(b);
    let mut total = 0.0;
    for w in edges.windows(2) {
        let (u0, u1) = (w[0].ln(), w[1].ln());
        let n = 4000;
        let h = (u1 - u0) / n as f64;
        let g = |u: f64| f(u.exp()) * u.exp();
        // Evaluate just inside the ends so a jump at an edge takes the value of this piece.
        let eps = 1e-6 * h;
        let mut s = g(u0 + eps) + g(u1 - eps);
        for i in 1..n {
            s += g(u0 + i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 };
        }
        total += s * h / 3.0;
    }
    total
}

fn breaks_of(s: &TerrainSpectrum) -> Vec<f64> {
    match s {
        TerrainSpectrum::PowerLaw(p) => p.bands().iter().skip(1).map(|b| b.start).collect(),
        TerrainSpectrum::Tabulated(t) => t.points().iter().map(|p| p.0).collect(),
    }
}

#[test]
fn named_spectra_carry_table_3_2_values() {
    let rows = read_table("terrain_table_3_2_roughness.csv");
    assert_eq!(rows.len(), 6);
    for row in &rows {
        let s = TerrainSpectrum::named(&row["terrain"]).unwrap();
        let k: usize = row["band"].parse().unwrap();
        let b = bands(&s)[k - 1];
        let name = &row["terrain"];
        assert_eq!(b.start, num(row, "start_cpm"), "{name} band {k} start");
        assert_eq!(b.reference, num(row, "reference_cpm"), "{name} band {k} reference");
        assert_eq!(b.coefficient, num(row, "coefficient_m3"), "{name} band {k} coefficient");
        assert_eq!(b.waviness, num(row, "waviness"), "{name} band {k} waviness");
    }
    for name in ["belgian-pave", "pasture", "plowed-field", "mvee-random"] {
        let n = rows.iter().filter(|r| r["terrain"] == name).count();
        assert_eq!(bands(&TerrainSpectrum::named(name).unwrap()).len(), n, "{name} band count");
    }
    // Eq 3.1 at Ω0 = 1 cycle/m gives the roughness coefficient.
    assert_eq!(TerrainSpectrum::named("pasture").unwrap().psd(1.0), 3.0e-4);
    assert!(rel(TerrainSpectrum::named("mvee-random").unwrap().psd(0.1), 3.1622e-4 * 10f64.powf(2.27)) < 1e-12);
}

#[test]
fn pave_discontinuity_as_printed_and_continuous() {
    let (o1, o2) = (0.0656, 0.207);
    let printed = TerrainSpectrum::belgian_pave(PaveReading::AsPrinted);
    let d = printed.discontinuities();
    assert_eq!(d.len(), 2);
    // At Ω01 band 2 (w1 = 0 below) starts from the same 7.113e-4: continuous as printed.
    assert_eq!(d[0].at, o1);
    assert!(rel(d[0].below, 7.113e-4) < 1e-12 && rel(d[0].above, 7.113e-4) < 1e-12);
    // At Ω02 band 2 has fallen to 7.113e-4·(0.207/0.0656)^−5.664 = 1.06e-6, band 3 starts at 1.295e-4.
    assert_eq!(d[1].at, o2);
    let expected_below = 7.113e-4 * (o2 / o1).powf(-5.664);
    assert!(rel(d[1].below, expected_below) < 1e-12);
    assert!(rel(d[1].below, 1.06e-6) < 0.005, "band 2 at Ω02: {:e}", d[1].below);
    assert_eq!(d[1].above, 1.295e-4);
    assert!((d[1].ratio() - 122.2).abs() < 0.5, "as-printed jump ×{}", d[1].ratio());
    // Evaluated either side of Ω02.
    assert!(rel(printed.psd(o2), expected_below) < 1e-12);
    assert!(rel(printed.psd(o2 * (1.0 + 1e-12)), 1.295e-4) < 1e-9);

    let continuous = TerrainSpectrum::belgian_pave(PaveReading::Continuous);
    for d in continuous.discontinuities() {
        assert!((d.ratio() - 1.0).abs() < 1e-12, "continuous reading jumps ×{} at {}", d.ratio(), d.at);
    }
    assert!(rel(continuous.psd(o2 * (1.0 + 1e-12)), expected_below) < 1e-9);
    // Above Ω02 the two readings keep w3 = 1.29 and differ by the jump factor.
    assert!(rel(printed.psd(1.0) / continuous.psd(1.0), d[1].ratio()) < 1e-12);
    // The generic joined builder gives the same spectrum.
    let joined = PowerLawSpectrum::joined(o1, 7.113e-4, 0.0, &[(o1, 5.664), (o2, 1.290)]).unwrap();
    for om in [0.01, 0.0656, 0.1, 0.207, 0.3, 2.0] {
        assert!(rel(joined.psd(om), continuous.psd(om)) < 1e-12, "Ω = {om}");
    }

    let anchored = TerrainSpectrum::belgian_pave(PaveReading::TableAnchored);
    for d in anchored.discontinuities() {
        assert!((d.ratio() - 1.0).abs() < 1e-12, "anchored reading jumps ×{} at {}", d.ratio(), d.at);
    }
    let w2 = bands(&anchored)[1].waviness;
    assert!((w2 - 1.482).abs() < 0.001, "anchored w2 = {w2}");
    assert!(rel(anchored.psd(o2), 1.295e-4) < 1e-12);
    println!(
        "pavé at Ω02 = {o2}: as printed {:.4e} → {:.4e} (×{:.1}); continuous {:.4e}; anchored w2 = {w2:.4}",
        d[1].below,
        d[1].above,
        d[1].ratio(),
        continuous.psd(o2)
    );
}

#[test]
fn band_variance_closed_form_matches_quadrature() {
    let bands = [(0.01, 10.0), (0.05, 0.1), (0.0656, 0.207), (0.03, 0.5), (0.2, 0.21), (1.0, 1.0001), (0.5, 50.0)];
    for name in NAMES {
        let s = TerrainSpectrum::named(name).unwrap();
        let br = breaks_of(&s);
        for &(a, b) in &bands {
            let closed = s.variance(a, b);
            let numeric = quad(&|om| s.psd(om), a, b, &br);
            assert!(rel(closed, numeric) < 1e-9, "{name} [{a}, {b}]: closed {closed:e}, quadrature {numeric:e}");
            assert!(rel(s.rms_elevation(a, b), closed.sqrt()) < 1e-15);
        }
        // Additivity over a split band.
        let whole = s.variance(0.02, 3.0);
        assert!(rel(s.variance(0.02, 0.15) + s.variance(0.15, 3.0), whole) < 1e-12, "{name}");
        assert_eq!(s.variance(1.0, 0.5), 0.0, "{name}: empty band");
    }
    // w = 1 exactly (log case) and w within 1e-9 of 1 (expm1 branch).
    for w in [1.0, 1.0 + 1e-9, 1.0 - 1e-9, 0.5, 3.0] {
        let s = TerrainSpectrum::PowerLaw(PowerLawSpectrum::single(0.3, 2e-5, w).unwrap());
        let closed = s.variance(0.01, 7.0);
        let numeric = quad(&|om| s.psd(om), 0.01, 7.0, &[]);
        assert!(rel(closed, numeric) < 1e-9, "w = {w}: {closed:e} vs {numeric:e}");
    }
}

#[test]
fn band_variance_limits() {
    // Pavé's first band is flat (w1 = 0): ∫_0^Ω01 = 7.113e-4 · 0.0656.
    let pave = TerrainSpectrum::named("belgian-pave").unwrap();
    assert!(rel(pave.variance(0.0, 0.0656), 7.113e-4 * 0.0656) < 1e-12);
    // w3 = 1.29 > 1 converges to ∞: ∫_Ω02^∞ = Φ02 Ω02/(w3 − 1).
    assert!(rel(pave.variance(0.207, f64::INFINITY), 1.295e-4 * 0.207 / 0.29) < 1e-12);
    // MVEE (w = 2.27) diverges at Ω → 0; pasture (w = 1.6 > 1) too.
    assert_eq!(TerrainSpectrum::named("mvee-random").unwrap().variance(0.0, 1.0), f64::INFINITY);
    assert_eq!(TerrainSpectrum::named("pasture").unwrap().psd(0.0), f64::INFINITY);
    assert_eq!(TerrainSpectrum::named("pasture").unwrap().psd(-1.0), 0.0);
    // A worked value: MVEE rms elevation over wavelengths 1–100 m (0.01–1 cycles/m).
    let mvee = TerrainSpectrum::named("mvee-random").unwrap();
    let expected = (3.1622e-4 / 1.27 * (0.01f64.powf(-1.27) - 1.0)).sqrt();
    assert!(rel(mvee.rms_elevation(0.01, 1.0), expected) < 1e-12);
    println!("MVEE rms elevation over 0.01–1 cycles/m: {:.4} m", mvee.rms_elevation(0.01, 1.0));
}

#[test]
fn spatial_to_temporal_eqs_3_3_to_3_5() {
    let v = 15.0 / 3.6; // 15 km/h, m/s
    for name in NAMES {
        let s = TerrainSpectrum::named(name).unwrap();
        for f in [0.1, 0.5, 1.0, 4.7, 10.0, 20.0] {
            let temporal = s.temporal_psd(f, v);
            assert!(rel(temporal, s.psd(f / v) / v) < 1e-15, "{name} at {f} Hz");
            let accel = s.temporal_acceleration_psd(f, v);
            assert!(rel(accel, (2.0 * std::f64::consts::PI * f).powi(4) * temporal) < 1e-12, "{name} at {f} Hz");
        }
        // Variance is preserved: ∫ S df over [f1, f2] = ∫ Φ dΩ over [f1/V, f2/V].
        let br: Vec<f64> = breaks_of(&s).iter().map(|b| b * v).collect();
        let temporal = quad(&|f| s.temporal_psd(f, v), 0.1, 20.0, &br);
        assert!(rel(temporal, s.variance(0.1 / v, 20.0 / v)) < 1e-9, "{name}");
        assert_eq!(s.temporal_acceleration_psd(0.0, v), 0.0);
    }
    let pave = TerrainSpectrum::named("belgian-pave").unwrap();
    // The printed band 2 (Ω01 … Ω02) spans 0.27–0.86 Hz at 15 km/h (docs/thesis-reading.md#pave-bands).
    assert!((0.0656 * v - 0.273).abs() < 0.001 && (0.207 * v - 0.8625).abs() < 0.001);
    assert!(pave.temporal_psd(1.0, 0.0).is_nan());
    assert!(pave.temporal_psd(1.0, -3.0).is_nan());
}

#[test]
fn iso_8608_classes() {
    let expected = [1.0, 4.0, 16.0, 64.0, 256.0, 1024.0, 4096.0, 16384.0];
    for (class, g) in IsoClass::ALL.iter().zip(expected) {
        assert!(rel(class.coefficient(), g * 1e-6) < 1e-15, "{class:?}");
        let name = format!("iso-8608-{}", class.letter());
        let s = TerrainSpectrum::named(&name).unwrap();
        assert_eq!(s, TerrainSpectrum::iso_8608(*class));
        assert!(rel(s.psd(0.1), g * 1e-6) < 1e-15, "{name} at n0");
        // w = 2: a decade up in n is 1/100 in Gd.
        assert!(rel(s.psd(1.0), g * 1e-8) < 1e-12, "{name} at 1 cycle/m");
    }
    assert_eq!(IsoClass::H.letter(), 'h');
}

#[test]
fn scaled_multiplies_roughness_coefficients() {
    for name in NAMES {
        let s = TerrainSpectrum::named(name).unwrap();
        let s4 = s.scaled(4.0).unwrap();
        for om in [0.03, 0.1, 0.5, 2.0] {
            assert!(rel(s4.psd(om), 4.0 * s.psd(om)) < 1e-14, "{name} at {om}");
        }
        assert!(rel(s4.rms_elevation(0.05, 5.0), 2.0 * s.rms_elevation(0.05, 5.0)) < 1e-14, "{name}");
        // Scaling keeps the discontinuity ratios.
        for (a, b) in s.discontinuities().iter().zip(s4.discontinuities()) {
            assert!(rel(a.ratio(), b.ratio()) < 1e-12);
        }
        assert_eq!(s.scaled(0.0).unwrap().variance(0.05, 5.0), 0.0);
    }
    let pasture = TerrainSpectrum::named("pasture").unwrap();
    for bad in [-1.0, f64::NAN, f64::INFINITY] {
        assert!(matches!(pasture.scaled(bad), Err(SpectrumError::Parameter { .. })), "factor {bad}");
    }
}

#[test]
fn lookup_by_name() {
    assert_eq!(TerrainSpectrum::named("Pasture").unwrap(), TerrainSpectrum::named("pasture").unwrap());
    assert_eq!(
        TerrainSpectrum::named("belgian-pave").unwrap(),
        TerrainSpectrum::belgian_pave(PaveReading::AsPrinted),
        "the plain name is eq 3.2 as printed"
    );
    for name in NAMES {
        assert!(TerrainSpectrum::named(name).is_ok(), "{name}");
    }
    let err = TerrainSpectrum::named("gravel-road").unwrap_err();
    match &err {
        SpectrumError::UnknownName { name, known } => {
            assert_eq!(name, "gravel-road");
            for n in NAMES {
                assert!(known.contains(n), "{n} missing from {known}");
            }
        }
        other => panic!("unexpected {other:?}"),
    }
    let msg = err.to_string();
    assert!(msg.contains("gravel-road") && msg.contains("mvee-random"), "{msg}");
    assert!(TerrainSpectrum::named("iso-8608-i").is_err());
}

#[test]
fn user_spectrum_from_csv() {
    let path = data_path("terrain_user_spectrum.csv");
    let s = TerrainSpectrum::from_file(&path).unwrap();
    let pasture = TerrainSpectrum::named("pasture").unwrap();
    // Log-log interpolation of power-law samples is the power law itself.
    for om in [0.01, 0.0123, 0.05, 0.3, 1.0, 4.4, 9.99, 10.0] {
        assert!(rel(s.psd(om), pasture.psd(om)) < 1e-10, "Ω = {om}: {:e} vs {:e}", s.psd(om), pasture.psd(om));
    }
    assert_eq!(s.psd(0.009), 0.0);
    assert_eq!(s.psd(10.5), 0.0);
    // Closed-form variance (segment by segment) against quadrature and against the power law.
    let br = breaks_of(&s);
    for (a, b) in [(0.01, 10.0), (0.02, 0.7), (0.005, 20.0)] {
        let closed = s.variance(a, b);
        let numeric = quad(&|om| s.psd(om), a, b, &br);
        assert!(rel(closed, numeric) < 1e-9, "[{a}, {b}]: {closed:e} vs {numeric:e}");
        let exact = pasture.variance(a.max(0.01), b.min(10.0));
        assert!(rel(closed, exact) < 1e-9, "[{a}, {b}]: {closed:e} vs {exact:e}");
    }
    let doubled = s.scaled(2.0).unwrap();
    assert!(rel(doubled.psd(0.3), 2.0 * s.psd(0.3)) < 1e-14);
    assert!(s.discontinuities().is_empty());
}

#[test]
fn bad_csv_spectra_name_file_and_line() {
    let path = data_path("terrain_bad_spectrum.csv");
    let err = TerrainSpectrum::from_file(&path).unwrap_err();
    match &err {
        SpectrumError::Invalid { file, line, reason } => {
            assert!(file.ends_with("terrain_bad_spectrum.csv"), "{file}");
            assert_eq!(*line, 6);
            assert!(reason.contains("increase"), "{reason}");
        }
        other => panic!("unexpected {other:?}"),
    }
    assert!(err.to_string().contains("terrain_bad_spectrum.csv:6:"), "{err}");

    let cases: [(&str, usize, &str); 5] = [
        ("f,p\n0.1,1e-3\n0.2,abc\n", 3, "two numbers"),
        ("0.1,1e-3\n0.2,1e-4,5\n", 2, "two numbers"),
        ("# c\n0.1,1e-3\n\n0.2,0\n", 4, "positive"),
        ("0.0,1e-3\n0.2,1e-4\n", 1, "positive"),
        ("0.1,1e-3\n0.2,inf\n", 2, "finite"),
    ];
    for (text, want_line, want) in cases {
        match TerrainSpectrum::from_csv_str(text, "user.csv") {
            Err(SpectrumError::Invalid { file, line, reason }) => {
                assert_eq!(file, "user.csv");
                assert_eq!(line, want_line, "{text:?}: {reason}");
                assert!(reason.contains(want), "{text:?}: {reason}");
            }
            other => panic!("{text:?}: unexpected {other:?}"),
        }
    }
    assert!(matches!(
        TerrainSpectrum::from_csv_str("f,p\n0.1,1e-3\n", "one.csv"),
        Err(SpectrumError::TooShort { count: 1, .. })
    ));
    let missing = TerrainSpectrum::from_file(std::path::Path::new("/nonexistent/terrain.csv")).unwrap_err();
    assert!(matches!(&missing, SpectrumError::Io { file, .. } if file.contains("nonexistent/terrain.csv")));
}

#[test]
fn power_law_validation() {
    let band = |start, reference, coefficient, waviness| PowerLawBand { start, reference, coefficient, waviness };
    let cases = [
        (vec![], "bands"),
        (vec![band(0.1, 1.0, 1e-4, 2.0)], "bands[0].start"),
        (vec![band(0.0, 0.0, 1e-4, 2.0)], "bands[0].reference"),
        (vec![band(0.0, 1.0, -1e-4, 2.0)], "bands[0].coefficient"),
        (vec![band(0.0, 1.0, 1e-4, f64::NAN)], "bands[0].waviness"),
        (vec![band(0.0, 1.0, 1e-4, 2.0), band(0.0, 1.0, 1e-4, 2.0)], "bands[1].start"),
    ];
    for (bands, want) in cases {
        match PowerLawSpectrum::new(bands) {
            Err(SpectrumError::Parameter { field, .. }) => assert_eq!(field, want),
            other => panic!("{want}: unexpected {other:?}"),
        }
    }
}

/// The user spectrum of tests/data without its comment lines: header, then the points.
fn user_spectrum_text() -> String {
    let text = std::fs::read_to_string(data_path("terrain_user_spectrum.csv")).unwrap();
    text.lines().filter(|l| !l.starts_with('#')).map(|l| format!("{l}\n")).collect()
}

/// A damaged first data row (a letter O for a zero) is an error naming its line and cell, not
/// a header skipped (which lost the lowest point: 6.97 W instead of 8.95 W). A byte-order mark,
/// CRLF line ends and quoted cells read the same spectrum; a unit in a cell says so.
#[test]
fn damaged_first_row_is_refused_not_skipped() {
    let clean = user_spectrum_text();
    let body = clean.split_once('\n').unwrap().1; // the points without the header
    let damaged = body.replacen("0.01,0.4", "0.01,O.4", 1);
    assert_ne!(damaged, body);
    match TerrainSpectrum::from_csv_str(&damaged, "o.csv") {
        Err(SpectrumError::Invalid { file, line, reason }) => {
            assert_eq!((file.as_str(), line), ("o.csv", 1));
            assert!(reason.starts_with("psd_m3 (cell 2) `O.475467957738` is not a number"), "{reason}");
        }
        other => panic!("unexpected {other:?}"),
    }
    let want = TerrainSpectrum::from_csv_str(&clean, "clean.csv").unwrap();
    assert_eq!(TerrainSpectrum::from_csv_str(body, "no_header.csv").unwrap(), want);
    assert_eq!(TerrainSpectrum::from_csv_str(&format!("\u{feff}{body}"), "bom.csv").unwrap(), want);
    assert_eq!(TerrainSpectrum::from_csv_str(&format!("\u{feff}{clean}"), "bom.csv").unwrap(), want);
    assert_eq!(TerrainSpectrum::from_csv_str(&clean.replace('\n', "\r\n"), "crlf.csv").unwrap(), want);
    let quoted: String = clean.lines().map(|l| format!("\"{}\"\n", l.replace(',', "\",\""))).collect();
    assert_eq!(TerrainSpectrum::from_csv_str(&quoted, "quoted.csv").unwrap(), want);
    let units: String = body.lines().map(|l| format!("{} m^3\n", l)).collect();
    let err = TerrainSpectrum::from_csv_str(&units, "units.csv").unwrap_err().to_string();
    assert!(
        err.starts_with("units.csv:1: psd_m3 (cell 2) `0.475467957738 m^3`: units are not allowed in cells: the columns are in cycles/m and m³"),
        "{err}"
    );
}

/// A tabulated spectrum entirely outside the spatial band the analysed bins need at a speed
/// (f = V n) is refused with both ranges, instead of giving 0 W; one that covers part of it
/// gives a warning with the overlap; a power law or a covering table gives neither.
#[test]
fn a_spectrum_outside_the_analysed_band_is_refused() {
    use trackride::model::{LinearDamping, ModelKind, RideModel};
    use trackride::plausibility::WarningKind;
    use trackride::random_response::{
        RandomError, RandomLinearization, RandomOptions, random_response, spectrum_coverage,
    };
    use trackride::ride::quality::{QualityError, ride_quality};
    let model = RideModel::new(&trackride::vehicle::Vehicle::load("m113a1").unwrap(), ModelKind::IV).unwrap();
    let options = RandomOptions {
        linearization: RandomLinearization::Linear(LinearDamping::Nominal),
        ..RandomOptions::default()
    };
    let v = 15.0 / 3.6;
    let outside = TerrainSpectrum::from_csv_str("100,1e-8\n1000,1e-10\n", "far.csv").unwrap();
    match random_response(&model, &outside, Speed::from_m_per_s(v), &options) {
        Err(RandomError::OutsideSpectrum(c)) => {
            assert_eq!(c.table_cpm, (100.0, 1000.0));
            assert!(rel(c.needed_cpm.0, 0.1 / v) < 1e-12 && rel(c.needed_cpm.1, 20.0 / v) < 1e-12, "{c:?}");
            assert_eq!(c.covered_hz, None);
            let text = RandomError::OutsideSpectrum(c).to_string();
            assert!(text.contains("100–1000 cycles/m") && text.contains("0.024–4.8 cycles/m"), "{text}");
            assert!(text.contains("0.1–20 Hz") && text.contains("15 km/h"), "{text}");
        }
        other => panic!("unexpected {:?}", other.map(|r| r.input_psd.iter().sum::<f64>())),
    }
    assert!(matches!(
        ride_quality(&model, &outside, Speed::from_kmh(15.0), &options, &[(0.1, 10.0)]),
        Err(QualityError::Random(RandomError::OutsideSpectrum(_)))
    ));
    assert!(outside.coverage_warnings(&[v], &options).is_empty(), "refused, not warned");

    // 0.06–1.1 cycles/m: at 15 km/h the bins 0.3–4.5 Hz get input.
    let part = TerrainSpectrum::from_csv_str("0.06,0.027\n1.1,2.6e-4\n", "part.csv").unwrap();
    let c = spectrum_coverage(&part, v, &options).unwrap();
    let (from, to) = c.covered_hz.unwrap();
    assert!(rel(from, 0.3) < 1e-9 && rel(to, 4.5) < 1e-9, "{c:?}");
    assert!(!c.is_complete() && c.covered_share > 0.2 && c.covered_share < 0.25, "{c:?}");
    assert!(ride_quality(&model, &part, Speed::from_kmh(15.0), &options, &[(0.1, 10.0)]).unwrap().total_w > 0.0);
    let found = part.coverage_warnings(&[v, 2.0 * v], &options);
    assert_eq!(found.len(), 1, "{found:?}");
    assert_eq!((found[0].kind, found[0].field.as_str()), (WarningKind::SpectrumCoverage, "spatial_frequency_cpm"));
    assert!(
        found[0].message.contains("0.06–1.1 cycles/m") && found[0].message.contains("(and at 1 other speed)"),
        "{}",
        found[0]
    );

    let user = TerrainSpectrum::from_file(&data_path("terrain_user_spectrum.csv")).unwrap();
    assert!(spectrum_coverage(&user, v, &options).unwrap().is_complete());
    assert!(user.coverage_warnings(&[v], &options).is_empty());
    assert!(spectrum_coverage(&TerrainSpectrum::named("pasture").unwrap(), v, &options).is_none());
}
