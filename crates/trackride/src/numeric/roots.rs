//! Roots and values of real polynomials (the ISO 2631 and absorbed-power filters' factors).

use super::linalg::{self, C64, Matrix};

/// Newton steps on the original polynomial after the eigenvalue solve.
const POLISHING_STEPS: usize = 3;

/// Roots of the real polynomial Σ c_k x^k (coefficients in ascending powers; trailing zeros are
/// ignored): deg − (number of leading zero coefficients) roots plus that many exact zeros, empty
/// for a constant. Complex roots come in exactly conjugate pairs, in the order of the eigenvalue
/// solver (deterministic). `None` if a coefficient is not finite, the scaled polynomial leaves
/// the floating-point range, or the eigenvalue iteration does not converge.
///
/// The roots are the eigenvalues of the companion matrix of the polynomial scaled to unit
/// geometric-mean root modulus (x = σ y, so that coefficients spanning many decades do not
/// swamp the small ones), each then polished by three Newton steps on the original polynomial.
///
/// ```
/// use trackride::numeric::roots::polynomial_roots;
/// // x² + 2x + 5 = (x + 1 − 2j)(x + 1 + 2j)
/// let roots = polynomial_roots(&[5.0, 2.0, 1.0]).unwrap();
/// assert_eq!(roots.len(), 2);
/// assert!(roots.iter().all(|r| (r.re + 1.0).abs() < 1e-12 && (r.im.abs() - 2.0).abs() < 1e-12));
/// ```
pub fn polynomial_roots(coefficients: &[f64]) -> Option<Vec<C64>> {
    if !coefficients.iter().all(|c| c.is_finite()) {
        return None;
    }
    let Some(degree) = coefficients.iter().rposition(|c| *c != 0.0) else {
        return Some(Vec::new());
    };
    let c = &coefficients[..=degree];
    let zeros_at_origin = c.iter().take_while(|v| **v == 0.0).count();
    let mut roots = vec![C64::new(0.0, 0.0); zeros_at_origin];
    let c = &c[zeros_at_origin..];
    let n = c.len() - 1;
    if n == 0 {
        return Some(roots);
    }
    let sigma = (c[0] / c[n]).abs().powf(1.0 / n as f64);
    let companion = companion_matrix(c, sigma)?;
    let original: Vec<C64> = c.iter().map(|v| C64::new(*v, 0.0)).collect();
    for y in linalg::general_eigenvalues(&companion)? {
        let mut x = y * sigma;
        for _ in 0..POLISHING_STEPS {
            let (p, dp) = horner(&original, x);
            let step = p / dp;
            if step.is_finite() && p.norm() > 0.0 {
                x -= step;
            }
        }
        roots.push(x);
    }
    Some(roots)
}

/// The companion matrix of the monic polynomial q(y) = p(σy) / (c_n σⁿ) = yⁿ + Σ a_k y^k:
/// ones on the subdiagonal and −a_0 … −a_(n−1) down the last column, so that its
/// characteristic polynomial is q. `None` if the scaling leaves the floating-point range.
fn companion_matrix(c: &[f64], sigma: f64) -> Option<Matrix> {
    let n = c.len() - 1;
    let a: Vec<f64> = (0..n).map(|k| c[k] / c[n] * sigma.powi(k as i32 - n as i32)).collect();
    if !a.iter().all(|v| v.is_finite()) {
        return None;
    }
    Some(Matrix::from_fn(n, n, |i, j| {
        if j == n - 1 {
            -a[i]
        } else if i == j + 1 {
            1.0
        } else {
            0.0
        }
    }))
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
