//! Criterion benchmark: the FFT behind the Welch spectra and the terrain synthesis, at the sizes
//! `monte-carlo` uses (Welch segments of 2^14 samples; a synthesized profile of 2^15 points).
#![allow(missing_docs, clippy::expect_used)]

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use trackride::numeric::linalg::C64;
use trackride::numeric::rng::SplitMix64;
use trackride::signal;
use trackride::terrain::spectrum::TerrainSpectrum;
use trackride::terrain::synthesis::{SynthesisOptions, synthesize};

fn bench_signal(c: &mut Criterion) {
    let mut rng = SplitMix64::new(7);
    let record: Vec<f64> = (0..1 << 20).map(|_| rng.next_f64() - 0.5).collect();
    let segment: Vec<C64> = record[..1 << 14].iter().map(|&x| C64::new(x, 0.0)).collect();
    c.bench_function("fft 2^14 complex", |b| {
        b.iter(|| {
            let mut data = segment.clone();
            signal::fft(black_box(&mut data)).expect("power of two");
            data
        })
    });
    c.bench_function("welch_psd 2^20 samples, segments 2^14", |b| {
        b.iter(|| signal::welch_psd(black_box(&record), 1000.0, 1 << 14).expect("welch"))
    });
    let pasture = TerrainSpectrum::named("pasture").expect("terrain");
    let options = SynthesisOptions { length: 1638.35, spacing: 0.05, seed: 1, band: None };
    c.bench_function("synthesize pasture, 2^15 points (inverse FFT)", |b| {
        b.iter(|| synthesize(black_box(&pasture), &options).expect("synthesis"))
    });
}

criterion_group!(benches, bench_signal);
criterion_main!(benches);
