//! Synthesized random profiles: the Welch estimate of the profile's PSD matches the target
//! spectrum over a band, the rms elevation matches ∫Φ dΩ, results are seeded and deterministic.
#![cfg(test)]

use trackride::numeric::rng::SplitMix64;
use trackride::signal::welch_psd;
use trackride::terrain::spectrum::{PowerLawSpectrum, TerrainSpectrum};
use trackride::terrain::synthesis::{SynthesisError, SynthesisOptions, synthesize, synthesize_profile};

const SPACING: f64 = 0.05; // m: Nyquist 10 cycles/m
const LENGTH: f64 = 1600.0; // m: 32 001 points, synthesis period 32 768 · 0.05 = 1638.4 m
const SEGMENT: usize = 1024; // Welch resolution 1/(1024 · 0.05) = 0.0195 cycles/m
const SEEDS: [u64; 4] = [1, 2, 3, 4];

fn options(seed: u64, band: Option<(f64, f64)>) -> SynthesisOptions {
    SynthesisOptions { length: LENGTH, spacing: SPACING, seed, band }
}

fn sample_variance(h: &[f64]) -> f64 {
    let mean = h.iter().sum::<f64>() / h.len() as f64;
    h.iter().map(|v| (v - mean) * (v - mean)).sum::<f64>() / h.len() as f64
}

#[test]
fn splitmix64_reference_values() {
    // First outputs of SplitMix64 seeded with 0 (Vigna's reference implementation).
    let mut rng = SplitMix64::new(0);
    assert_eq!(rng.next_u64(), 0xE220_A839_7B1D_CDAF);
    assert_eq!(rng.next_u64(), 0x6E78_9E6A_A1B9_65F4);
    assert_eq!(rng.next_u64(), 0x06C4_5D18_8009_454F);
    let mut rng = SplitMix64::new(99);
    let n = 200_000;
    let u: Vec<f64> = (0..n).map(|_| rng.next_f64()).collect();
    assert!(u.iter().all(|&v| (0.0..1.0).contains(&v)));
    let mean = u.iter().sum::<f64>() / n as f64;
    assert!((mean - 0.5).abs() < 0.003, "{mean}");
    assert!((sample_variance(&u) - 1.0 / 12.0).abs() < 0.001);
    let g: Vec<f64> = (0..n).map(|_| rng.next_gaussian()).collect();
    assert!((g.iter().sum::<f64>() / n as f64).abs() < 0.01);
    assert!((sample_variance(&g) - 1.0).abs() < 0.01);
}

/// Welch estimate / target, summed over octave bands in [lo, hi], averaged over seeds.
fn octave_ratios(spectrum: &TerrainSpectrum, lo: f64, hi: f64) -> (Vec<(f64, f64)>, f64, f64) {
    let mut est_sum = Vec::new();
    let mut target_sum = Vec::new();
    let mut edges = vec![lo];
    while edges[edges.len() - 1] * 2.0 < hi {
        let next = edges[edges.len() - 1] * 2.0;
        edges.push(next);
    }
    edges.push(hi);
    let mut slopes = Vec::new();
    for &seed in &SEEDS {
        let synth = synthesize(spectrum, &options(seed, None)).unwrap();
        let psd = welch_psd(&synth.heights(), 1.0 / SPACING, SEGMENT).unwrap();
        let mut est = vec![0.0; edges.len() - 1];
        let mut tgt = vec![0.0; edges.len() - 1];
        let (mut sx, mut sy, mut sxx, mut sxy, mut m) = (0.0, 0.0, 0.0, 0.0, 0.0);
        for (f, p) in psd.frequencies.iter().zip(&psd.density) {
            if *f < lo || *f > hi {
                continue;
            }
            let b = edges.windows(2).position(|w| *f >= w[0] && *f <= w[1]).unwrap();
            est[b] += p;
            tgt[b] += spectrum.psd(*f);
            let (x, y) = (f.ln(), p.ln());
            sx += x;
            sy += y;
            sxx += x * x;
            sxy += x * y;
            m += 1.0;
        }
        slopes.push((m * sxy - sx * sy) / (m * sxx - sx * sx));
        est_sum.push(est);
        target_sum.push(tgt);
    }
    let nb = edges.len() - 1;
    let ratios: Vec<(f64, f64)> = (0..nb)
        .map(|b| {
            let e: f64 = est_sum.iter().map(|v| v[b]).sum();
            let t: f64 = target_sum.iter().map(|v| v[b]).sum();
            (edges[b], e / t)
        })
        .collect();
    let total = est_sum.iter().flatten().sum::<f64>() / target_sum.iter().flatten().sum::<f64>();
    let slope = slopes.iter().sum::<f64>() / slopes.len() as f64;
    (ratios, total, slope)
}

#[test]
fn welch_estimate_matches_target_spectrum() {
    // (name, band lo, band hi, waviness over the band for the slope check)
    let cases = [
        ("mvee-random", 0.2, 5.0, Some(2.27)),
        ("pasture", 0.2, 5.0, Some(1.6)),
        ("iso-8608-d", 0.2, 5.0, Some(2.0)),
        ("belgian-pave", 0.3, 5.0, Some(1.29)),
        ("belgian-pave-continuous", 0.3, 5.0, Some(1.29)),
    ];
    for (name, lo, hi, w) in cases {
        let spectrum = TerrainSpectrum::named(name).unwrap();
        let (ratios, total, slope) = octave_ratios(&spectrum, lo, hi);
        let text: Vec<String> = ratios.iter().map(|(f, r)| format!("{f:.2}:{r:.3}")).collect();
        println!("{name}: Welch/target over [{lo}, {hi}] = {total:.4}; octaves {}; slope {slope:.3}", text.join(" "));
        for (f, r) in &ratios {
            assert!((r - 1.0).abs() < 0.08, "{name}: octave from {f} cycles/m, Welch/target = {r}");
        }
        assert!((total - 1.0).abs() < 0.03, "{name}: Welch/target over the band = {total}");
        if let Some(w) = w {
            assert!((slope + w).abs() < 0.08, "{name}: log-log slope {slope}, expected {}", -w);
        }
    }
}

#[test]
fn steep_pave_band_is_reproduced() {
    // The printed pavé's band 2 (w2 = 5.664, 0.0656–0.207 cycles/m) with a longer record for
    // resolution: 2^17 · 0.05 m, Welch segments of 8192 samples (0.0024 cycles/m).
    let spectrum = TerrainSpectrum::named("belgian-pave").unwrap();
    let mut est = 0.0;
    let mut tgt = 0.0;
    for seed in SEEDS {
        let opts = SynthesisOptions { length: ((1 << 17) - 1) as f64 * SPACING, spacing: SPACING, seed, band: None };
        let synth = synthesize(&spectrum, &opts).unwrap();
        let psd = welch_psd(&synth.heights(), 1.0 / SPACING, 8192).unwrap();
        for (f, p) in psd.frequencies.iter().zip(&psd.density) {
            if *f >= 0.08 && *f <= 0.19 {
                est += p;
                tgt += spectrum.psd(*f);
            }
        }
    }
    let r = est / tgt;
    println!("belgian-pave band 2 (0.08–0.19 cycles/m): Welch/target = {r:.4}");
    assert!((r - 1.0).abs() < 0.08, "Welch/target = {r}");
}

#[test]
fn rms_elevation_matches_spectrum() {
    for name in ["mvee-random", "pasture", "belgian-pave", "iso-8608-c"] {
        let spectrum = TerrainSpectrum::named(name).unwrap();
        // One full period (L = (2^15 − 1) Δx): the mean square is Σ a_k²/2 = ∫Φ dΩ exactly.
        let opts = SynthesisOptions { length: 32767.0 * SPACING, spacing: SPACING, seed: 11, band: Some((0.01, 8.0)) };
        let synth = synthesize(&spectrum, &opts).unwrap();
        assert_eq!(synth.points.len(), 32768);
        assert_eq!(synth.band, (0.01, 8.0));
        let target = spectrum.variance(0.01, 8.0);
        assert!(((synth.variance - target) / target).abs() < 1e-12, "{name}");
        let mean_square = synth.heights().iter().map(|h| h * h).sum::<f64>() / 32768.0;
        assert!(((mean_square - target) / target).abs() < 1e-9, "{name}: {mean_square:e} vs {target:e}");
        // L = 1600 m (97.7 % of the period), band 0.05–5 cycles/m: within 2 % for every seed.
        let target = spectrum.rms_elevation(0.05, 5.0);
        let mut worst: f64 = 0.0;
        for seed in SEEDS {
            let synth = synthesize(&spectrum, &options(seed, Some((0.05, 5.0)))).unwrap();
            let rms = sample_variance(&synth.heights()).sqrt();
            worst = worst.max((rms / target - 1.0).abs());
        }
        println!("{name}: rms over 0.05–5 cycles/m target {target:.5} m, worst seed deviation {worst:.4}");
        assert!(worst < 0.02, "{name}: rms off by {worst}");
    }
}

#[test]
fn seeded_and_deterministic() {
    let spectrum = TerrainSpectrum::named("plowed-field").unwrap();
    let a = synthesize(&spectrum, &options(5, None)).unwrap();
    let b = synthesize(&spectrum, &options(5, None)).unwrap();
    assert_eq!(a, b);
    let c = synthesize(&spectrum, &options(6, None)).unwrap();
    assert_ne!(a.points, c.points);
    assert_eq!(a.points.len(), 32001);
    assert_eq!(a.points[32000].0, 1600.0);
    assert!((a.period - 1638.4).abs() < 1e-9);
    assert!((a.frequency_step - 1.0 / 1638.4).abs() < 1e-15);
    assert!((a.band.0 - 0.5 / 1638.4).abs() < 1e-15 && (a.band.1 - (16384.0 - 0.5) / 1638.4).abs() < 1e-12);
    // As a Profile: heights re-referenced to the first point, linear in between.
    let profile = synthesize_profile(&spectrum, &options(5, None)).unwrap();
    let h0 = a.points[0].1;
    for &(x, h) in a.points.iter().step_by(997) {
        assert!((profile.height(x) - (h - h0)).abs() < 1e-12);
    }
    let mid = 0.5 * (a.points[10].0 + a.points[11].0);
    assert!((profile.height(mid) - (0.5 * (a.points[10].1 + a.points[11].1) - h0)).abs() < 1e-12);
    // Scaling the spectrum by 4 doubles the heights of the same seed.
    let d = synthesize(&spectrum.scaled(4.0).unwrap(), &options(5, None)).unwrap();
    for (p, q) in a.points.iter().zip(&d.points).step_by(1009) {
        assert!((q.1 - 2.0 * p.1).abs() < 1e-12 * (1.0 + p.1.abs()));
    }
}

#[test]
fn bad_options_are_reported() {
    let spectrum = TerrainSpectrum::named("pasture").unwrap();
    let run = |length, spacing, band| synthesize(&spectrum, &SynthesisOptions { length, spacing, seed: 0, band });
    assert!(matches!(run(100.0, 0.0, None), Err(SynthesisError::Parameter { field: "spacing", .. })));
    assert!(matches!(run(100.0, f64::NAN, None), Err(SynthesisError::Parameter { field: "spacing", .. })));
    assert!(matches!(run(0.01, 0.05, None), Err(SynthesisError::Parameter { field: "length", .. })));
    assert!(matches!(run(1e12, 0.05, None), Err(SynthesisError::Parameter { field: "length", .. })));
    assert!(matches!(run(100.0, 0.05, Some((0.0, 1.0))), Err(SynthesisError::Parameter { .. })));
    assert!(matches!(run(100.0, 0.05, Some((2.0, 1.0))), Err(SynthesisError::Parameter { .. })));
    // Above Nyquist (10 cycles/m at 0.05 m): nothing left after clipping.
    let err = run(100.0, 0.05, Some((20.0, 30.0))).unwrap_err();
    assert!(err.to_string().contains("resolvable"), "{err}");
    // A band partly above Nyquist is clipped to it.
    let ok = run(100.0, 0.05, Some((1.0, 30.0))).unwrap();
    assert!(ok.band.1 < 10.0 && ok.band.0 == 1.0);
    // Power that overflows is refused, not turned into NaN heights.
    let huge = TerrainSpectrum::PowerLaw(PowerLawSpectrum::single(1.0, 1e308, 3.0).unwrap());
    let err = synthesize(&huge, &SynthesisOptions { length: 100.0, spacing: 0.05, seed: 0, band: None }).unwrap_err();
    assert!(matches!(err, SynthesisError::InfinitePower { .. }), "{err:?}");
}
