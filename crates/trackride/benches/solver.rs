//! Criterion benchmark: the frequency response at one frequency, (K − ω²M + jωC) q = K_f u,
//! solved by the stack solver of `frequency::coordinate_response` (systems of order ≤ 16) and
//! by the general LU of `numeric::linalg::solve_complex` (what `response_matrix` uses), each
//! with the building of its matrix. Orders 7 (the M113 A1, Model IV), 12 and 16 (in-plane
//! models of 10 and 14 road wheels), and 20 (18 wheels: above the stack solver's capacity,
//! where `coordinate_response` itself takes the general path with one column per wheel).
#![allow(missing_docs, clippy::expect_used)]

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use trackride::frequency::{self, C64, InputPattern};
use trackride::model::{LinearDamping, LinearModel, ModelKind, RideModel};
use trackride::numeric::linalg::{self, CMatrix, Matrix};
use trackride::vehicle::Vehicle;

/// A Model I-like system of `n` road wheels under a pitching, bouncing hull: suspension springs
/// (damped at the first two and the last station) between hull and wheels, tyres to the ground.
fn wheel_chain(n: usize) -> LinearModel {
    let dof = n + 2;
    let (spring, tyre, damper) = (1.0e5, 1.0e6, 1.5e4);
    let mut mass = Matrix::zeros(dof, dof);
    let (mut stiffness, mut damping) = (Matrix::zeros(dof, dof), Matrix::zeros(dof, dof));
    let mut input = Matrix::zeros(dof, n);
    (mass[(0, 0)], mass[(1, 1)]) = (11_000.0, 30_000.0);
    for k in 0..n {
        let position = 1.35 - 2.7 * k as f64 / (n - 1) as f64;
        // Suspension deflection y_h − a_k φ − y_wk = g·q.
        let mut g = vec![0.0; dof];
        (g[0], g[1], g[k + 2]) = (1.0, -position, -1.0);
        let damped = k < 2 || k == n - 1;
        for i in 0..dof {
            for j in 0..dof {
                stiffness[(i, j)] += spring * g[i] * g[j];
                if damped {
                    damping[(i, j)] += damper * g[i] * g[j];
                }
            }
        }
        mass[(k + 2, k + 2)] = 120.0;
        stiffness[(k + 2, k + 2)] += tyre;
        input[(k + 2, k)] = tyre;
    }
    LinearModel { mass, damping, stiffness, input }
}

/// The general path for one input pattern: dynamic stiffness, K_f u, complex LU.
fn general(model: &LinearModel, frequency_hz: f64, u: &[C64]) -> CMatrix {
    let a = frequency::dynamic_stiffness(model, frequency_hz);
    let n = model.mass.nrows();
    let b = CMatrix::from_fn(n, 1, |i, _| u.iter().enumerate().map(|(k, uk)| uk * model.input[(i, k)]).sum());
    linalg::solve_complex(&a, &b).expect("solvable")
}

fn bench_solver(c: &mut Criterion) {
    let m113 = RideModel::new(&Vehicle::load("m113a1").expect("preset"), ModelKind::IV).expect("model");
    let models = [
        ("order 7, M113 A1 Model IV", m113.linear(LinearDamping::Nominal)),
        ("order 12, 10 wheels", wheel_chain(10)),
        ("order 16, 14 wheels", wheel_chain(14)),
        ("order 20, 18 wheels", wheel_chain(18)),
    ];
    let frequency_hz = 3.0;
    for (name, model) in &models {
        let u = frequency::input_vector(InputPattern::InPhase, &vec![0.0; model.input.ncols()], frequency_hz);
        // Both paths solve the same system.
        let stack = frequency::coordinate_response(model, frequency_hz, &u).expect("solvable");
        let lu = general(model, frequency_hz, &u);
        let scale = stack.iter().fold(0.0_f64, |m, z| m.max(z.norm()));
        assert!(stack.iter().zip(lu.iter()).all(|(a, b)| (a - b).norm() <= 1e-9 * scale), "{name}");
        let mut group = c.benchmark_group(format!("frequency response, {name}"));
        group.bench_function("coordinate_response", |b| {
            b.iter(|| frequency::coordinate_response(black_box(model), frequency_hz, &u).expect("solvable"))
        });
        group.bench_function("dynamic_stiffness + solve_complex", |b| {
            b.iter(|| general(black_box(model), frequency_hz, &u))
        });
        group.finish();
    }
}

criterion_group!(benches, bench_solver);
criterion_main!(benches);
