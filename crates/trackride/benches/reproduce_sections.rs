//! Criterion benchmark of the heavy sections of `trackride reproduce` (issue 15), each as the
//! library computes it (the report only formats them): the thesis's tables (Tables 4.5–4.17),
//! Tables 5.2–5.5, the Fig 4.18 linearization check, the 96 transient cases, the 48
//! contact-model cases and the mobility survey. Whole-process timings: the `process` bench of
//! `trackride-cli`.
#![allow(missing_docs, clippy::expect_used)]

use criterion::{Criterion, criterion_group, criterion_main};
use std::time::Duration;
use trackride::thesis;

fn bench_sections(c: &mut Criterion) {
    let mut group = c.benchmark_group("reproduce sections");
    group.sample_size(10).warm_up_time(Duration::from_millis(100)).measurement_time(Duration::from_secs(5));
    group.bench_function("thesis tables 4.5-4.17", |b| b.iter(|| thesis::all_tables().expect("tables")));
    group.bench_function("tables 5.2-5.5", |b| b.iter(|| thesis::tables_5_2_to_5_5().expect("tables")));
    group.bench_function("fig 4.18 linearization check", |b| b.iter(|| thesis::linearization_check().expect("check")));
    group.bench_function("96 transient cases", |b| b.iter(|| thesis::transient_cases(None, &|| {}).expect("cases")));
    group.bench_function("48 contact-model cases", |b| b.iter(|| thesis::contact_model_cases(&|| {}).expect("cases")));
    // Each iteration as a fresh process computes it: the envelope's power gains kept by the
    // previous one are dropped first.
    group.bench_function("mobility survey", |b| {
        b.iter(|| {
            trackride::terrain::envelope_spectrum::forget_kept_gains();
            thesis::mobility_survey(&|| {}).expect("survey")
        })
    });
    group.finish();
}

criterion_group!(benches, bench_sections);
criterion_main!(benches);
