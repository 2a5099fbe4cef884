//! Criterion benchmark: absorbed power for one vehicle, model, terrain and speed (each
//! linearization reading), and a 16-speed sweep.
#![allow(missing_docs, clippy::expect_used)]

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use trackride::model::{LinearDamping, ModelKind, RideModel};
use trackride::random_response::{RandomLinearization, RandomOptions};
use trackride::ride::quality::ride_quality;
use trackride::speed::Speed;
use trackride::terrain::spectrum::TerrainSpectrum;
use trackride::vehicle::Vehicle;

fn bench_ride(c: &mut Criterion) {
    let model = RideModel::new(&Vehicle::load("m113a1").expect("preset"), ModelKind::IV).expect("model");
    let pasture = TerrainSpectrum::named("pasture").expect("terrain");
    let bands = [(0.1, 10.0), (0.1, 20.0)];
    for (name, lin) in [
        ("linear", RandomLinearization::Linear(LinearDamping::Nominal)),
        ("thesis eq 4.59", RandomLinearization::Thesis),
        (
            "harmonic 0.0254 m",
            RandomLinearization::Harmonic { amplitude_m: trackride::random_response::HARMONIC_AMPLITUDE_M },
        ),
        ("statistical", RandomLinearization::Statistical),
    ] {
        let o = RandomOptions { linearization: lin, ..RandomOptions::default() };
        c.bench_function(&format!("absorbed power, A1 Model IV pasture 15 km/h, {name}"), |b| {
            b.iter(|| ride_quality(black_box(&model), &pasture, Speed::from_kmh(15.0), &o, &bands).expect("ride"))
        });
    }
    let o = RandomOptions { linearization: RandomLinearization::Statistical, ..RandomOptions::default() };
    c.bench_function("16-speed sweep 2.5-40 km/h, statistical", |b| {
        b.iter(|| {
            (1..=16)
                .map(|k| {
                    ride_quality(&model, &pasture, Speed::from_kmh(2.5 * k as f64), &o, &bands).expect("ride").total_w
                })
                .sum::<f64>()
        })
    });
}

criterion_group!(benches, bench_ride);
criterion_main!(benches);
