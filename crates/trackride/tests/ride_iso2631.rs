//! ISO 2631-1:1997 frequency weightings W_k and W_d (Annex A) against the standard's Table 3,
//! the digital weighting filters against |W(f)|, and the evaluation quantities.
#![cfg(test)]

mod common;

use common::{data_path, read_table};
use std::f64::consts::TAU;
use trackride::ride::iso2631::{
    SEATED_COMFORT_FACTORS, SEATED_HEALTH_FACTORS, Weighting, WeightingFilter, crest_factor, rms, vector_sum,
    vibration_dose_value, weighted_rms, weighted_rms_from_psd,
};
use trackride::ride::{RideError, UniformPsd};

/// The value of one unit in the last printed digit of a table entry ("79.0" → 0.1, "1039" → 1).
fn last_digit_unit(text: &str) -> f64 {
    match text.split_once('.') {
        Some((_, decimals)) => 10f64.powi(-(decimals.len() as i32)),
        None => 1.0,
    }
}

/// Test names carry the `ride` prefix so that `cargo test --tests ride` selects them.
mod ride {
    use super::*;

    /// Table 3 of ISO 2631-1:1997 (tests/data/iso2631_weighting_factors.csv, 0.1–400 Hz) against
    /// 1000·|W(f)| of Annex A at the *nominal* band frequencies (the table was computed there: at
    /// 12.5 Hz the nominal frequency gives W_k = 902.3, the exact band centre 10^1.1 Hz 898.9,
    /// printed 902).
    ///
    /// Tolerance: one unit in the last printed digit (0.1 %–1 % for three significant figures,
    /// up to 3 % for the two-digit W_d entries 0.64 and 0.31). Correct rounding would allow half
    /// a unit; 71 of 73 compared entries meet that, W_k at 1.25 Hz (formula 484.55, printed 484)
    /// and 16 Hz (768.70, printed 768) do not: the standard rounds a few values down. Measured:
    /// worst 0.70 units, 0.61 % relative (W_d 400 Hz, 0.312 vs 0.31). The one exception is W_d at
    /// 10 Hz, printed 212 by every source while Annex A gives 201.7 (5 %; the neighbours 253 and
    /// 161 fit the formula to 0.1 %): a misprint in the standard, pinned here as such.
    #[test]
    fn weightings_reproduce_table_3() {
        let rows = read_table("iso2631_weighting_factors.csv");
        assert_eq!(rows.len(), 37, "0.1–400 Hz in one-third octaves");
        let mut worst_units: f64 = 0.0;
        let mut worst_rel: f64 = 0.0;
        let mut beyond_half = Vec::new();
        for row in &rows {
            let f: f64 = row["frequency_hz"].parse().unwrap();
            for (w, col) in [(Weighting::Wk, "wk_x1000"), (Weighting::Wd, "wd_x1000")] {
                let printed: f64 = row[col].parse().unwrap();
                let unit = last_digit_unit(&row[col]);
                let computed = 1000.0 * w.magnitude(f);
                let units = (computed - printed).abs() / unit;
                if w == Weighting::Wd && f == 10.0 {
                    assert_eq!(printed, 212.0);
                    assert!((computed - 201.7).abs() < 0.05, "W_d(10 Hz) = {computed}");
                    continue;
                }
                assert!(units <= 1.0 + 1e-9, "{w:?} at {f} Hz: computed {computed:.4}, Table 3 {printed}");
                if units > 0.5 + 1e-9 {
                    beyond_half.push(format!("{w:?} {f} Hz: {computed:.3} vs {printed}"));
                }
                worst_units = worst_units.max(units);
                worst_rel = worst_rel.max((computed / printed - 1.0).abs());
            }
        }
        eprintln!("Table 3: worst {worst_units:.3} units of the last digit, {:.3} % relative", 100.0 * worst_rel);
        eprintln!("entries beyond half a unit: {beyond_half:?}");
        assert_eq!(beyond_half, ["Wk 1.25 Hz: 484.549 vs 484", "Wk 16 Hz: 768.699 vs 768"]);
        assert!(worst_units < 0.75 && worst_rel < 7e-3);
    }

    /// The CSV cites its sources; check the header names them, so the provenance cannot be lost.
    #[test]
    fn table_3_file_names_its_sources() {
        let text = std::fs::read_to_string(data_path("iso2631_weighting_factors.csv")).unwrap();
        assert!(text.contains("ISO 2631-1:1997, Table 3") && text.contains("EvelynZhou/ACE"));
    }

    /// Closed forms of Annex A: W_k tends to the upward-step ratio (f₅/f₆)² times the transition
    /// and band limits, and the complex response is the product of the four sections.
    #[test]
    fn weighting_closed_forms() {
        // Direct evaluation of the Annex A formulas, independent of the section representation.
        let annex_a = |w: Weighting, f: f64| {
            let p = w.parameters();
            let s = trackride::numeric::linalg::C64::new(0.0, TAU * f);
            let one = trackride::numeric::linalg::C64::new(1.0, 0.0);
            let (w1, w2, w3, w4) = (TAU * p.f1_hz, TAU * p.f2_hz, TAU * p.f3_hz, TAU * p.f4_hz);
            let hh = one / (one + std::f64::consts::SQRT_2 * w1 / s + (w1 / s) * (w1 / s));
            let hl = one / (one + std::f64::consts::SQRT_2 * s / w2 + (s / w2) * (s / w2));
            let ht = (one + s / w3) / (one + s / (p.q4 * w4) + (s / w4) * (s / w4));
            let hs = p.upward_step.map_or(one, |u| {
                let (w5, w6) = (TAU * u.f5_hz, TAU * u.f6_hz);
                (one + s / (u.q5 * w5) + (s / w5) * (s / w5)) / (one + s / (u.q6 * w6) + (s / w6) * (s / w6))
                    * (w5 / w6).powi(2)
            });
            hh * hl * ht * hs
        };
        for w in [Weighting::Wk, Weighting::Wd] {
            for i in 0..=60 {
                let f = 0.05 * 1.2f64.powi(i);
                let (a, b) = (w.response(f), annex_a(w, f));
                assert!((a - b).norm() <= 1e-12 * b.norm(), "{w:?} {f} Hz: {a} vs {b}");
            }
        }
        let p = Weighting::Wk.parameters();
        assert_eq!((p.f1_hz, p.f2_hz, p.f3_hz, p.f4_hz, p.q4), (0.4, 100.0, 12.5, 12.5, 0.63));
        let u = p.upward_step.unwrap();
        assert_eq!((u.f5_hz, u.q5, u.f6_hz, u.q6), (2.37, 0.91, 3.35, 0.91));
        let p = Weighting::Wd.parameters();
        assert_eq!((p.f3_hz, p.f4_hz, p.q4, p.upward_step), (2.0, 2.0, 0.63, None));
        // Between the band limits and below the step, |W_k| → (f₅/f₆)² = 0.5005.
        assert!((Weighting::Wk.magnitude(1.0) / (2.37f64 / 3.35).powi(2) - 1.0).abs() < 0.04);
    }

    fn sine(amplitude: f64, frequency_hz: f64, sample_rate_hz: f64, seconds: f64) -> Vec<f64> {
        let n = (seconds * sample_rate_hz).round() as usize;
        (0..n).map(|i| amplitude * (TAU * frequency_hz * i as f64 / sample_rate_hz).sin()).collect()
    }

    /// Digital weighting against |W(f)| with sines: 2 kHz sampling, 10 s discarded (the 0.4 Hz
    /// high-pass settles with τ = 0.56 s), then 20 s (whole periods). Measured deviation of the
    /// output r.m.s. from |W|·A/√2: ≤ 0.02 % up to 16 Hz, 0.06 % at 31.5 Hz, 0.35 % at 80 Hz (the
    /// warping of the bilinear transform, ∝ (f/f_s)²). Tolerance 0.05 % + 0.6 %·(f/100 Hz)².
    #[test]
    fn digital_weighting_matches_the_analogue_with_sines() {
        let fs = 2000.0;
        let a = 0.9;
        for w in [Weighting::Wk, Weighting::Wd] {
            let filter = WeightingFilter::new(w, fs).unwrap();
            for f in [0.5, 1.0, 2.0, 4.0, 5.0, 8.0, 12.5, 16.0, 31.5, 63.0, 80.0] {
                let x = sine(a, f, fs, 30.0);
                let y = filter.apply(&x);
                let out = rms(&y[(10.0 * fs) as usize..]);
                let expected = w.magnitude(f) * a / 2f64.sqrt();
                let err = out / expected - 1.0;
                let tol = 5e-4 + 6e-3 * (f / 100.0).powi(2);
                assert!(err.abs() < tol, "{w:?} {f} Hz: rms {out} vs {expected} ({err:+.2e}, tol {tol:.1e})");
                // The same through the filter's own frequency response.
                let resp = filter.digital().response(f).norm() / w.magnitude(f) - 1.0;
                assert!((resp - err).abs() < 2e-4, "{w:?} {f} Hz: response {resp:+.2e}, sine {err:+.2e}");
            }
        }
    }

    /// Weighted r.m.s. from a PSD equals the time-domain value for a multisine whose PSD is known
    /// exactly (lines of amplitude A_i on a 0.1 Hz grid, S_i = A_i²/(2Δf)), 0.5–40 Hz, 1 kHz.
    /// Tolerance 0.1 % (filter accuracy at 1 kHz up to 40 Hz is 0.3 % in |W| but the weighted sum
    /// is dominated by 1–20 Hz); measured below 0.05 %.
    #[test]
    fn weighted_rms_from_psd_matches_the_time_domain() {
        let (fs, df) = (1000.0, 0.1);
        let lines: Vec<(f64, f64, f64)> =
            (5..=400).map(|i| (i as f64 * df, 0.02 * (1.0 + (i % 7) as f64), 0.37 * i as f64)).collect();
        let n = (30.0 * fs) as usize;
        let x: Vec<f64> = (0..n)
            .map(|k| {
                let t = k as f64 / fs;
                lines.iter().map(|(f, a, ph)| a * (TAU * f * t + ph).sin()).sum()
            })
            .collect();
        let values: Vec<f64> = lines.iter().map(|(_, a, _)| a * a / (2.0 * df)).collect();
        let psd = UniformPsd::new(0.5, df, &values).unwrap();
        for w in [Weighting::Wk, Weighting::Wd] {
            let from_psd = weighted_rms_from_psd(w, &psd, 0.5, 40.0).unwrap();
            let from_time = weighted_rms(w, &x, fs, 10.0).unwrap();
            let err = from_time / from_psd - 1.0;
            eprintln!("{w:?}: a_w from PSD {from_psd:.5}, from time history {from_time:.5} ({err:+.2e})");
            assert!(err.abs() < 1e-3, "{w:?}: {from_time} vs {from_psd}");
        }
    }

    /// Closed forms for a sinusoid of amplitude A over whole periods: rms A/√2, crest factor √2,
    /// VDV = A·(3T/8)^¼ (the mean of sin⁴ is 3/8); and the vector sum.
    #[test]
    fn evaluation_quantities_of_a_sine() {
        let (fs, f, a, t) = (1000.0, 5.0, 1.7, 12.0);
        let x = sine(a, f, fs, t);
        assert!((rms(&x) - a / 2f64.sqrt()).abs() < 1e-12);
        assert!((crest_factor(&x).unwrap() - 2f64.sqrt()).abs() < 1e-9);
        let vdv = vibration_dose_value(&x, fs).unwrap();
        assert!((vdv - a * (3.0 * t / 8.0).powf(0.25)).abs() < 1e-9, "VDV {vdv}");
        assert_eq!(crest_factor(&[0.0; 4]), None);
        assert_eq!(rms(&[]), 0.0);
        assert!((vector_sum(SEATED_COMFORT_FACTORS, [0.3, 0.4, 1.2]) - 1.3).abs() < 1e-12);
        assert!((vector_sum(SEATED_HEALTH_FACTORS, [1.0, 0.0, 0.0]) - 1.4).abs() < 1e-12);
    }

    /// The seat evaluation of records that start at rest: sines of 1.2 m/s² vertical at 4 Hz and
    /// 0.8 m/s² fore-aft at 1.5 Hz over 40 s (whole periods). Against closed forms: a_w = |W|A/√2,
    /// VDV = |W|A(3T/8)^¼, crest factor √2, absorbed power K(f)A²/2. The start-up of the filters
    /// from rest (the 0.4 Hz high-pass, τ = 0.56 s) is inside the record. Measured: rms −0.11 /
    /// −0.16 %, VDV −0.08 / −0.07 %, power −0.36 / −0.53 % (vertical / fore-aft), tolerance 1 %;
    /// crest factor +2.7 / +10.3 %: the abrupt start overshoots and sets the peak, most for W_d
    /// near its high-pass; tolerance 4 / 12 %.
    #[test]
    fn seat_evaluation_of_sines() {
        use trackride::ride::absorbed_power::{Axis, coefficient};
        use trackride::ride::record::evaluate_seat;
        let (fs, t) = (1000.0, 40.0);
        let (v, h) = (sine(1.2, 4.0, fs, t), sine(0.8, 1.5, fs, t));
        let e = evaluate_seat(&v, &h, fs).unwrap();
        assert!((e.duration_s - t).abs() < 1e-9);
        let close = |got: f64, want: f64, tol: f64, what: &str| {
            assert!((got / want - 1.0).abs() < tol, "{what}: {got} against {want}");
        };
        for (axis, w, a, f, x, crest_tol) in [
            (&e.vertical, Weighting::Wk, 1.2, 4.0, Axis::Vertical, 0.04),
            (&e.fore_aft, Weighting::Wd, 0.8, 1.5, Axis::Horizontal, 0.12),
        ] {
            let aw = w.magnitude(f) * a;
            close(axis.weighted_rms_m_s2, aw / 2f64.sqrt(), 0.01, "weighted rms");
            close(axis.vdv_m_s1_75, aw * (3.0 * t / 8.0).powf(0.25), 0.01, "VDV");
            close(axis.crest_factor.unwrap(), 2f64.sqrt(), crest_tol, "crest factor");
            close(axis.absorbed_power_w, coefficient(x, f) * a * a / 2.0, 0.01, "absorbed power");
        }
        assert!(evaluate_seat(&v, &h, 150.0).is_err(), "a rate the weighting cannot take");
        // At rest (or within rounding of it): no crest factor, nothing absorbed.
        let still = vec![1e-20; 2000];
        let e = evaluate_seat(&still, &still, fs).unwrap();
        assert_eq!((e.vertical.crest_factor, e.fore_aft.crest_factor), (None, None));
        assert!(e.vertical.vdv_m_s1_75 < 1e-15 && e.vertical.absorbed_power_w < 1e-30);
    }

    #[test]
    fn bad_inputs_are_reported() {
        assert_eq!(WeightingFilter::new(Weighting::Wk, -1.0).unwrap_err(), RideError::SampleRate { value: -1.0 });
        // The 100 Hz low-pass cannot be prewarped below 200 Hz sampling.
        assert!(matches!(WeightingFilter::new(Weighting::Wd, 150.0), Err(RideError::AboveNyquist { .. })));
        assert_eq!(vibration_dose_value(&[1.0], 0.0).unwrap_err(), RideError::SampleRate { value: 0.0 });
        assert!(matches!(weighted_rms(Weighting::Wk, &[0.0; 100], 1000.0, 1.0), Err(RideError::TooShort { .. })));
        let values = [1.0; 5];
        let psd = UniformPsd::new(1.0, 1.0, &values).unwrap();
        assert_eq!(
            weighted_rms_from_psd(Weighting::Wk, &psd, 10.0, 20.0).unwrap_err(),
            RideError::EmptyBand { low_hz: 10.0, high_hz: 20.0 }
        );
    }
}
