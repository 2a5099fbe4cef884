//! ISO 2631-5:2018 (repeated shocks): the spinal response against the standard's Annex D
//! realization and against closed forms, the dose and the Annex C assessment against its
//! worked example, and the scaling laws the daily dose must obey.
#![cfg(test)]

mod common;

use common::{num, read_table};
use std::f64::consts::{PI, TAU};
use trackride::numeric::linalg::C64;
use trackride::ride::RideError;
use trackride::ride::iso2631_5::{
    DailyExposure, ShockExposure, Subject, acceleration_dose, evaluate_spine, injury_probability, positive_peaks,
    risk_factor, spinal_response, transfer,
};

/// Test names carry the `ride` prefix so that `cargo test --tests ride` selects them.
mod ride {
    use super::*;

    fn subject(name: &str) -> Subject {
        name.parse().unwrap()
    }

    /// The Annex C worked example (tests/data/iso2631_5_annex_c.csv): five 40 m/s² response
    /// peaks a day, from age 20 for 20 years of 120 days, for both of the standard's subjects.
    #[test]
    fn iso2631_5_reproduces_the_annex_c_worked_example() {
        let dose = acceleration_dose(&[40.0; 5]);
        for row in read_table("iso2631_5_annex_c.csv") {
            let who = subject(&row["subject"]);
            let exposure = ShockExposure { subject: who, ..ShockExposure::default() };
            let stress = who.stress_per_dose_mpa() * dose;
            let r = risk_factor(stress, &exposure);
            let computed = match row["quantity"].as_str() {
                "daily_dose_m_s2" => dose,
                "daily_stress_mpa" => stress,
                "risk_factor" => r,
                "injury_probability" => injury_probability(r, who),
                q => panic!("unknown quantity {q}"),
            };
            let (published, tolerance) = (num(&row, "value"), num(&row, "tolerance"));
            println!("{} {who}: {computed:.4} (printed {published})", row["quantity"]);
            assert!((computed - published).abs() <= tolerance, "{} {who}: {computed} vs {published}", row["quantity"]);
        }
    }

    /// Table C.2's risk levels are Table C.1's Weibull law at 10 %, 50 % and 90 % (to the two
    /// decimals printed).
    #[test]
    fn iso2631_5_risk_levels_are_the_weibull_quantiles() {
        for who in [Subject::Male, Subject::Female] {
            for (level, p) in who.risk_levels().into_iter().zip([0.1, 0.5, 0.9]) {
                let computed = injury_probability(level, who);
                assert!((computed - p).abs() < 0.01, "{who}: P({level}) = {computed}, table {p}");
            }
        }
    }

    /// |H(f)| of Formula 1 against the standard's own 256 Hz digital filter of Annex D
    /// (tests/data/iso2631_5_annex_d.csv), within the ±0.04 (to 40 Hz) and ±0.08 (to 80 Hz)
    /// Clause 5.2 allows it: the zero and pole constants are the ones that filter realizes.
    #[test]
    fn iso2631_5_transfer_function_matches_annex_d() {
        let rows = read_table("iso2631_5_annex_d.csv");
        let (b, a): (Vec<f64>, Vec<f64>) = rows.iter().map(|r| (num(r, "b"), num(r, "a"))).unzip();
        let digital = |f: f64| {
            let z = |k: usize| C64::from_polar(1.0, -TAU * f * k as f64 / 256.0);
            let poly = |c: &[f64]| c.iter().enumerate().map(|(k, &v)| z(k) * v).sum::<C64>();
            (poly(&b) / poly(&a)).norm()
        };
        let mut worst = 0.0_f64;
        for i in 1..=160 {
            let f = 0.5 * i as f64;
            let gap = (transfer(f).norm() - digital(f)).abs();
            worst = worst.max(gap);
            // Clause 5.2 allows 0.04 (to 40 Hz) and 0.08 (to 80 Hz); the constants reproduce
            // the Annex D filter far closer (0.0016): held to 0.005, so a misprinted constant
            // fails.
            assert!(gap <= 0.005, "{f} Hz: |H| {} against Annex D {}", transfer(f).norm(), digital(f));
        }
        println!("largest |H| - |Annex D| over 0.5-80 Hz: {worst:.4}");
        assert!((transfer(0.0).norm() - 1.0).abs() < 1e-15, "unity at 0 Hz");
        // The spine's resonance: the 31 rad/s (4.9 Hz) pole pair, ζ 0.21, lifted by the zero.
        let (f_peak, peak) = (1..400)
            .map(|i| (0.05 * i as f64, transfer(0.05 * i as f64).norm()))
            .fold((0.0, 0.0), |m, p| if p.1 > m.1 { p } else { m });
        assert!((4.0..5.5).contains(&f_peak) && peak > 1.5, "resonance {peak} at {f_peak} Hz");
    }

    /// A sinusoid comes out of the spinal response multiplied by |H| (steady state, away from
    /// the record's ends), and a constant passes unchanged.
    #[test]
    fn iso2631_5_spinal_response_is_the_transfer_function() {
        let fs = 1000.0;
        for f in [1.0, 4.5, 12.0, 40.0] {
            let x: Vec<f64> = (0..20_000).map(|n| (TAU * f * n as f64 / fs).sin()).collect();
            let y = spinal_response(&x, fs).unwrap();
            let steady = &y[5_000..15_000];
            let amplitude = steady.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
            let expected = transfer(f).norm();
            assert!((amplitude - expected).abs() < 2e-3 * expected, "{f} Hz: {amplitude} vs |H| {expected}");
        }
        let y = spinal_response(&[0.7; 8_000], fs).unwrap();
        assert!((y[4_000] - 0.7).abs() < 1e-9, "a constant: {}", y[4_000]);
        assert!(matches!(spinal_response(&[0.0; 10], 100.0), Err(RideError::SpineSampleRate { .. })));
        assert!(matches!(spinal_response(&[0.0, f64::NAN], fs), Err(RideError::SpineRecord { index: 1 })));
    }

    /// The response is causal and has the phase of the standard's own Annex D filter: an
    /// impulse's response is zero before it, and the response to a half-sine shock at 256 Hz
    /// is that of the Annex D difference equation to 0.5 % of its peak (measured 0.1 %).
    #[test]
    fn iso2631_5_spinal_response_is_causal_with_the_annex_d_phase() {
        let fs = 256.0;
        let mut impulse = vec![0.0; 2048];
        impulse[1000] = 1.0;
        let y = spinal_response(&impulse, fs).unwrap();
        let largest = y.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
        let before = y[..995].iter().fold(0.0_f64, |m, v| m.max(v.abs()));
        assert!(before < 1e-3 * largest, "{before} before the impulse against {largest}");
        let rows = read_table("iso2631_5_annex_d.csv");
        let (b, a): (Vec<f64>, Vec<f64>) = rows.iter().map(|r| (num(r, "b"), num(r, "a"))).unzip();
        let shock: Vec<f64> = (0..2048)
            .map(|n| if (500..526).contains(&n) { 10.0 * (PI * (n - 500) as f64 / 26.0).sin() } else { 0.0 })
            .collect();
        let mut filtered = vec![0.0; shock.len()];
        for n in 0..shock.len() {
            let fir: f64 = (0..b.len()).filter(|&k| k <= n).map(|k| b[k] * shock[n - k]).sum();
            let iir: f64 = (1..a.len()).filter(|&k| k <= n).map(|k| a[k] * filtered[n - k]).sum();
            filtered[n] = fir - iir;
        }
        let response = spinal_response(&shock, fs).unwrap();
        let peak = filtered.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
        let worst = response.iter().zip(&filtered).fold(0.0_f64, |m, (r, d)| m.max((r - d).abs()));
        println!("half-sine shock: Formula 1 against Annex D, worst {worst:.4} of a {peak:.3} m/s² peak");
        assert!(worst < 5e-3 * peak, "{worst} against a peak of {peak}");
    }

    /// Peaks are the maxima of the positive runs between zero crossings; negative runs count
    /// nothing.
    #[test]
    fn iso2631_5_peaks_are_the_positive_half_waves() {
        assert_eq!(positive_peaks(&[0.0, 1.0, 3.0, 2.0, -1.0, -4.0, 5.0, 1.0]), vec![3.0, 5.0]);
        assert_eq!(positive_peaks(&[-1.0, -2.0, 0.0]), Vec::<f64>::new());
        assert!((acceleration_dose(&[2.0]) - 2.14).abs() < 1e-12);
    }

    /// A half-sine shock of the seat, upward (compressing the spine) at 1 kHz, K times a day:
    /// the daily dose grows as K^(1/6) (Formula 4), and so does R; the daily exposure the
    /// evaluation gives for each risk level, fed back, gives that level's R.
    #[test]
    fn iso2631_5_daily_dose_scales_with_the_sixth_root_of_the_repeats() {
        let fs = 1000.0;
        // 20 m/s² up over 50 ms, in trackride's sign (positive down).
        let shock: Vec<f64> =
            (0..3_000).map(|n| if n < 50 { -20.0 * (PI * n as f64 / 50.0).sin() } else { 0.0 }).collect();
        let once = evaluate_spine(&shock, fs, &ShockExposure::default()).unwrap();
        let exposure = ShockExposure { daily: DailyExposure::Events(64.0), ..ShockExposure::default() };
        let many = evaluate_spine(&shock, fs, &exposure).unwrap();
        assert!((many.daily_dose_m_s2 / once.daily_dose_m_s2 - 2.0).abs() < 1e-12);
        assert!((many.risk_factor / once.risk_factor - 2.0).abs() < 1e-12);
        assert_eq!(many.acceleration_dose_m_s2, once.acceleration_dose_m_s2);
        for (k, level) in Subject::Male.risk_levels().into_iter().enumerate() {
            let daily = once.daily_exposure_for_risk[k].unwrap();
            let at = evaluate_spine(&shock, fs, &ShockExposure { daily, ..ShockExposure::default() }).unwrap();
            assert!((at.risk_factor - level).abs() < 1e-9, "{daily:?}: R {} for {level}", at.risk_factor);
        }
        // The same shock downward (the seat dropping away) compresses less.
        let drop: Vec<f64> = shock.iter().map(|a| -a).collect();
        let down = evaluate_spine(&drop, fs, &ShockExposure::default()).unwrap();
        assert!(down.acceleration_dose_m_s2 < 0.8 * once.acceleration_dose_m_s2);
        // Sampled at 20 kHz the record is averaged down to 10 kHz first: the same dose.
        let fine: Vec<f64> =
            (0..60_000).map(|n| if n < 1_000 { -20.0 * (PI * n as f64 / 1_000.0).sin() } else { 0.0 }).collect();
        let at_20_khz = evaluate_spine(&fine, 20_000.0, &ShockExposure::default()).unwrap();
        let ratio = at_20_khz.acceleration_dose_m_s2 / once.acceleration_dose_m_s2;
        assert!((ratio - 1.0).abs() < 2e-3, "20 kHz against 1 kHz: {ratio}");
        // A record sampling eight hours of driving: D_zd scales by (t_d/t_m)^(1/6).
        let day = ShockExposure { daily: DailyExposure::EIGHT_HOURS, ..ShockExposure::default() };
        let driving = evaluate_spine(&shock, fs, &day).unwrap();
        let expected = once.acceleration_dose_m_s2 * (28_800.0_f64 / 3.0).powf(1.0 / 6.0);
        assert!((driving.daily_dose_m_s2 / expected - 1.0).abs() < 1e-12);
    }

    /// Scenarios that cannot be rated are refused, naming the field.
    #[test]
    fn iso2631_5_refuses_impossible_scenarios() {
        let still = [0.0; 2_000];
        let bad = |e: ShockExposure| evaluate_spine(&still, 1000.0, &e).unwrap_err().to_string();
        let base = ShockExposure::default();
        assert!(bad(ShockExposure { years: 0, ..base }).contains("years"));
        assert!(bad(ShockExposure { days_per_year: -1.0, ..base }).contains("days_per_year"));
        assert!(bad(ShockExposure { daily: DailyExposure::Events(f64::NAN), ..base }).contains("events_per_day"));
        assert!(bad(ShockExposure { start_age_years: 90.0, years: 40, ..base }).contains("ultimate strength"));
        assert!(evaluate_spine(&[], 1000.0, &base).unwrap_err().to_string().contains("empty"));
        let rest = evaluate_spine(&still, 1000.0, &base).unwrap();
        assert_eq!((rest.response_peaks, rest.risk_factor), (0, 0.0));
        assert_eq!(rest.daily_exposure_for_risk, [None; 3]);
    }

    /// A result beyond the floating-point range is an error, not an infinite or NaN rating: the
    /// dose goes as the sixth power of the peaks (1e60 m/s² overflows it), and a daily exposure of
    /// f64::MAX seconds makes the repeats infinite (0 × ∞ in the daily dose of a still record).
    #[test]
    fn a_rating_beyond_the_floating_point_range_is_an_error() {
        let huge = evaluate_spine(&[1e60, 0.0, 0.0, 0.0], 1000.0, &ShockExposure::default()).unwrap_err();
        assert!(matches!(huge, RideError::SpineOverflow { what: "acceleration dose", .. }), "{huge}");
        assert!(huge.to_string().contains("beyond the floating-point range"), "{huge}");
        let forever = ShockExposure { daily: DailyExposure::Seconds(f64::MAX), ..ShockExposure::default() };
        let e = evaluate_spine(&[0.0, 0.0], 1000.0, &forever).unwrap_err();
        assert!(matches!(e, RideError::SpineOverflow { what: "daily dose", .. }), "{e}");
        // An ordinary record still rates.
        let bump: Vec<f64> = (0..2000).map(|i| if (500..520).contains(&i) { -30.0 } else { 0.0 }).collect();
        assert!(evaluate_spine(&bump, 1000.0, &ShockExposure::default()).unwrap().risk_factor > 0.0);
    }
}
