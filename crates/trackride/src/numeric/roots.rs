//! Roots and values of real polynomials (the ISO 2631 and absorbed-power filters' factors).

use super::linalg::C64;
use std::f64::consts::{PI, TAU};

/// Roots of the real polynomial Σ c_k x^k (coefficients in ascending powers; trailing zeros are
/// ignored). Aberth–Ehrlich iteration on the polynomial scaled to unit root magnitude, then
/// three Newton steps on the original polynomial. Returns deg − (number of leading zero
/// coefficients) roots plus that many exact zeros; empty for a constant.
pub fn polynomial_roots(coefficients: &[f64]) -> Vec<C64> {
    let mut c: Vec<f64> = coefficients.to_vec();
    while c.last() == Some(&0.0) {
        c.pop();
    }
    if c.len() < 2 {
        return Vec::new();
    }
    let zeros_at_origin = c.iter().take_while(|v| **v == 0.0).count();
    let c = &c[zeros_at_origin..];
    let n = c.len() - 1;
    let mut roots = vec![C64::new(0.0, 0.0); zeros_at_origin];
    if n == 0 {
        return roots;
    }
    // Scale x = σ y so that the roots have a geometric-mean modulus of 1.
    let sigma = (c[0] / c[n]).abs().powf(1.0 / n as f64);
    let scaled: Vec<C64> = c.iter().enumerate().map(|(k, v)| C64::new(v * sigma.powi(k as i32) / c[n], 0.0)).collect();
    let mut z: Vec<C64> =
        (0..n).map(|k| C64::from_polar(1.0, TAU * k as f64 / n as f64 + 0.4 + PI / (2.0 * n as f64))).collect();
    for _ in 0..500 {
        let mut max_step: f64 = 0.0;
        for i in 0..n {
            let (p, dp) = horner(&scaled, z[i]);
            if p.norm() == 0.0 {
                continue;
            }
            let ratio = p / dp;
            let sum: C64 = (0..n).filter(|&j| j != i).map(|j| C64::new(1.0, 0.0) / (z[i] - z[j])).sum();
            let step = ratio / (C64::new(1.0, 0.0) - ratio * sum);
            if step.is_finite() {
                z[i] -= step;
                max_step = max_step.max(step.norm() / z[i].norm().max(1.0));
            }
        }
        if max_step < 1e-15 {
            break;
        }
    }
    let original: Vec<C64> = c.iter().map(|v| C64::new(*v, 0.0)).collect();
    for zi in &mut z {
        let mut x = *zi * sigma;
        for _ in 0..3 {
            let (p, dp) = horner(&original, x);
            let step = p / dp;
            if step.is_finite() && p.norm() > 0.0 {
                x -= step;
            }
        }
        roots.push(x);
    }
    roots
}

/// p(x) and p'(x) by Horner's rule, coefficients ascending.
fn horner(c: &[C64], x: C64) -> (C64, C64) {
    let mut p = C64::new(0.0, 0.0);
    let mut dp = C64::new(0.0, 0.0);
    for v in c.iter().rev() {
        dp = dp * x + p;
        p = p * x + v;
    }
    (p, dp)
}

/// Evaluates the real polynomial Σ c_k x^k (ascending) at x.
pub fn polynomial_value(coefficients: &[f64], x: f64) -> f64 {
    coefficients.iter().rev().fold(0.0, |acc, c| acc * x + c)
}
