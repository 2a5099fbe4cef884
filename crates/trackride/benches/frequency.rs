//! Criterion benchmark: Model IV (M113 A1), locally linearized transmissibility on the thesis's
//! 200-point grid, and the linear FRF on the same grid.
#![allow(missing_docs, clippy::expect_used)]

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use trackride::frequency::linearize::{LinearizationOptions, Linearizer};
use trackride::frequency::{self, InputPattern};
use trackride::model::{LinearDamping, ModelKind, RideModel};
use trackride::vehicle::Vehicle;

fn bench_frequency(c: &mut Criterion) {
    let model = RideModel::new(&Vehicle::load("m113a1").expect("preset"), ModelKind::IV).expect("model");
    let grid = frequency::thesis_grid();
    let n = model.station_count();
    let u = |f: f64| frequency::input_vector(InputPattern::InPhase, &vec![0.0; n], f);
    let lin = Linearizer::new(&model, LinearizationOptions::default()).expect("default options");
    c.bench_function("Model IV linearized, 200 frequencies, one thread", |b| {
        b.iter(|| grid.iter().map(|&f| lin.at(black_box(f), &u(f))).collect::<Vec<_>>())
    });
    c.bench_function("Model IV linearized, 200 frequencies, rayon", |b| {
        b.iter(|| lin.over(black_box(&grid), InputPattern::InPhase))
    });
    let linear = model.linear(LinearDamping::Nominal);
    c.bench_function("Model IV linear FRF, 200 frequencies", |b| {
        b.iter(|| {
            grid.iter().map(|&f| frequency::coordinate_response(&linear, black_box(f), &u(f))).collect::<Vec<_>>()
        })
    });
}

criterion_group!(benches, bench_frequency);
criterion_main!(benches);
