//! Anderson acceleration of a fixed-point iteration on positive coefficients (the equivalent
//! linearization's c = g(c)).

use super::linalg::Matrix;

/// Depth of the Anderson acceleration.
pub(crate) const ANDERSON_DEPTH: usize = 4;

/// Anderson acceleration of the fixed point c = g(c) (type II, small depth), in log space (the
/// coefficients span decades and must stay positive). Coulomb friction makes the plain iteration
/// nearly neutral (its equivalent coefficient grows as the motion it damps shrinks), so the
/// plain and the relaxed iterations converge slowly or oscillate; the accelerated step
/// extrapolates from the last few residuals.
#[derive(Debug)]
pub(crate) struct Anderson {
    depth: usize,
    xs: Vec<Vec<f64>>,
    fs: Vec<Vec<f64>>,
}

impl Anderson {
    pub(crate) fn new(depth: usize) -> Self {
        Anderson { depth, xs: Vec::new(), fs: Vec::new() }
    }

    /// Next iterate from the current `x` and `g = g(x)`; `relaxation` damps the step.
    pub(crate) fn next(&mut self, x: &[f64], g: &[f64], relaxation: f64) -> Vec<f64> {
        let lx: Vec<f64> = x.iter().map(|v| v.max(1e-9).ln()).collect();
        let lg: Vec<f64> = g.iter().map(|v| v.max(1e-9).ln()).collect();
        let f: Vec<f64> = lg.iter().zip(&lx).map(|(a, b)| a - b).collect();
        self.xs.push(lx.clone());
        self.fs.push(f.clone());
        if self.xs.len() > self.depth + 1 {
            self.xs.remove(0);
            self.fs.remove(0);
        }
        let k = self.xs.len() - 1;
        let beta = relaxation.clamp(0.05, 1.0);
        let mut step: Vec<f64> = lx.iter().zip(&f).map(|(x, f)| x + beta * f).collect();
        if k > 0 {
            // Least squares ΔF γ ≈ f (normal equations, k ≤ depth).
            let diff =
                |v: &[Vec<f64>], j: usize| -> Vec<f64> { v[j + 1].iter().zip(&v[j]).map(|(a, b)| a - b).collect() };
            let df: Vec<Vec<f64>> = (0..k).map(|j| diff(&self.fs, j)).collect();
            let dx: Vec<Vec<f64>> = (0..k).map(|j| diff(&self.xs, j)).collect();
            let mut a = Matrix::zeros(k, k);
            let mut rhs = vec![0.0; k];
            for i in 0..k {
                rhs[i] = crate::numeric::linalg::dot(&df[i], &f);
                for j in 0..k {
                    a[(i, j)] = crate::numeric::linalg::dot(&df[i], &df[j]);
                }
                a[(i, i)] = a[(i, i)] * (1.0 + 1e-10) + 1e-300;
            }
            if let Some(gamma) = crate::numeric::linalg::solve(&a, &rhs) {
                for (i, s) in step.iter_mut().enumerate() {
                    *s -= (0..k).map(|j| gamma[j] * (dx[j][i] + beta * df[j][i])).sum::<f64>();
                }
            }
        }
        // A target of exactly zero (a bump stop out of contact, an element without damping) is a
        // fixed point of its own: keep it exactly, rather than the log-space floor.
        step.iter().zip(g).map(|(v, target)| if *target == 0.0 { 0.0 } else { v.clamp(-30.0, 40.0).exp() }).collect()
    }
}
