//! Anderson acceleration of a fixed-point iteration on positive coefficients (the equivalent
//! linearization's c = g(c)).

use super::linalg::{dot, solve_in_place};
use std::collections::VecDeque;

/// Depth of the Anderson acceleration.
pub(crate) const ANDERSON_DEPTH: usize = 4;

/// Largest depth an [`Anderson`] accepts (its least squares is solved on the stack).
const MAX_DEPTH: usize = 8;

/// Anderson acceleration of the fixed point c = g(c) (type II, small depth), in log space (the
/// coefficients span decades and must stay positive). Coulomb friction makes the plain iteration
/// nearly neutral (its equivalent coefficient grows as the motion it damps shrinks), so the
/// plain and the relaxed iterations converge slowly or oscillate; the accelerated step
/// extrapolates from the last few residuals.
///
/// The history is kept as the differences between consecutive iterates (ΔX_j = x_{j+1} − x_j,
/// ΔF_j = f_{j+1} − f_j, oldest first) with their Gram matrix ΔF_iᵀ ΔF_j: each call forms one
/// new difference and one new row of the matrix, rather than every difference and every dot
/// product again (the same numbers, so the same iterates).
#[derive(Debug)]
pub(crate) struct Anderson {
    depth: usize,
    /// The newest iterate's log coefficients and residual; `None` before the first call.
    last: Option<(Vec<f64>, Vec<f64>)>,
    /// (ΔX_j, ΔF_j) of the last `depth` steps, oldest first.
    differences: VecDeque<(Vec<f64>, Vec<f64>)>,
    /// gram[i][j] = ΔF_i · ΔF_j (summed over the coefficients in order), for `differences`
    /// (the leading block; the rest unused).
    gram: [[f64; MAX_DEPTH]; MAX_DEPTH],
}

impl Anderson {
    pub(crate) fn new(depth: usize) -> Self {
        assert!(depth <= MAX_DEPTH, "an Anderson depth of {depth}, at most {MAX_DEPTH}");
        Anderson { depth, last: None, differences: VecDeque::with_capacity(depth), gram: [[0.0; MAX_DEPTH]; MAX_DEPTH] }
    }

    /// Next iterate from the current `x` and `g = g(x)`; `relaxation` damps the step.
    pub(crate) fn next(&mut self, x: &[f64], g: &[f64], relaxation: f64) -> Vec<f64> {
        let lx: Vec<f64> = x.iter().map(|v| v.max(1e-9).ln()).collect();
        let f: Vec<f64> = g.iter().zip(&lx).map(|(v, lxi)| v.max(1e-9).ln() - lxi).collect();
        if let Some((previous_x, previous_f)) = self.last.take() {
            self.remember(previous_x, previous_f, &lx, &f);
        }
        let k = self.differences.len();
        let beta = relaxation.clamp(0.05, 1.0);
        let mut step: Vec<f64> = lx.iter().zip(&f).map(|(x, f)| x + beta * f).collect();
        if k > 0 {
            // Least squares ΔF γ ≈ f (normal equations, k ≤ depth), on the stack.
            let mut a = self.gram;
            let mut gamma = [0.0; MAX_DEPTH];
            for (i, (_, df)) in self.differences.iter().enumerate() {
                gamma[i] = dot(df, &f);
                a[i][i] = a[i][i] * (1.0 + 1e-10) + 1e-300;
            }
            if solve_in_place(&mut a, &mut gamma, k) {
                for (m, s) in step.iter_mut().enumerate() {
                    *s -= self
                        .differences
                        .iter()
                        .zip(&gamma)
                        .map(|((dx, df), gj)| gj * (dx[m] + beta * df[m]))
                        .sum::<f64>();
                }
            }
        }
        // A target of exactly zero (a bump stop out of contact, an element without damping) is a
        // fixed point of its own: keep it exactly, rather than the log-space floor.
        for (v, target) in step.iter_mut().zip(g) {
            *v = if *target == 0.0 { 0.0 } else { v.clamp(-30.0, 40.0).exp() };
        }
        self.last = Some((lx, f));
        step
    }

    /// Adds the difference from the previous iterate (`previous_x`, `previous_f`, whose storage
    /// it takes) to the new one (`lx`, `f`), dropping the oldest beyond the depth, and the new
    /// row of the Gram matrix.
    fn remember(&mut self, mut previous_x: Vec<f64>, mut previous_f: Vec<f64>, lx: &[f64], f: &[f64]) {
        if self.depth == 0 {
            return;
        }
        if self.differences.len() == self.depth {
            self.differences.pop_front();
            // The oldest difference's row and column leave the matrix.
            let depth = self.depth;
            self.gram[..depth].rotate_left(1);
            for row in &mut self.gram[..depth] {
                row[..depth].rotate_left(1);
            }
        }
        for (d, new) in previous_x.iter_mut().zip(lx) {
            *d = new - *d;
        }
        for (d, new) in previous_f.iter_mut().zip(f) {
            *d = new - *d;
        }
        self.differences.push_back((previous_x, previous_f));
        let k = self.differences.len() - 1;
        let newest = &self.differences[k].1;
        for (i, (_, df)) in self.differences.iter().enumerate() {
            // ΔF_i · ΔF_k: products commute, so one sum serves both halves of the matrix.
            let product = dot(df, newest);
            self.gram[i][k] = product;
            self.gram[k][i] = product;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::numeric::linalg::Matrix;

    /// The accelerator as first written (every difference and dot product formed again at each
    /// call), kept as the reference the incremental one must reproduce bit for bit.
    struct Recomputing {
        depth: usize,
        xs: Vec<Vec<f64>>,
        fs: Vec<Vec<f64>>,
    }

    impl Recomputing {
        fn next(&mut self, x: &[f64], g: &[f64], relaxation: f64) -> Vec<f64> {
            if self.xs.len() > self.depth {
                self.xs.remove(0);
                self.fs.remove(0);
            }
            let lx: Vec<f64> = x.iter().map(|v| v.max(1e-9).ln()).collect();
            let f: Vec<f64> = g.iter().zip(&lx).map(|(v, lxi)| v.max(1e-9).ln() - lxi).collect();
            self.xs.push(lx);
            self.fs.push(f);
            let (xs, fs) = (&self.xs, &self.fs);
            let (lx, f) = (&xs[xs.len() - 1], &fs[fs.len() - 1]);
            let k = xs.len() - 1;
            let beta = relaxation.clamp(0.05, 1.0);
            let mut step: Vec<f64> = lx.iter().zip(f).map(|(x, f)| x + beta * f).collect();
            let diff = |v: &[Vec<f64>], j: usize, m: usize| v[j + 1][m] - v[j][m];
            let dot = |v: &[Vec<f64>], i: usize, w: &dyn Fn(usize) -> f64| -> f64 {
                v[i + 1].iter().zip(&v[i]).enumerate().map(|(m, (a, b))| (a - b) * w(m)).sum()
            };
            if k > 0 {
                let mut a = Matrix::zeros(k, k);
                let mut rhs = vec![0.0; k];
                for i in 0..k {
                    rhs[i] = dot(fs, i, &|m| f[m]);
                    for j in 0..k {
                        a[(i, j)] = dot(fs, i, &|m| diff(fs, j, m));
                    }
                    a[(i, i)] = a[(i, i)] * (1.0 + 1e-10) + 1e-300;
                }
                if let Some(gamma) = crate::numeric::linalg::solve(&a, &rhs) {
                    for (m, s) in step.iter_mut().enumerate() {
                        *s -= (0..k).map(|j| gamma[j] * (diff(xs, j, m) + beta * diff(fs, j, m))).sum::<f64>();
                    }
                }
            }
            for (v, target) in step.iter_mut().zip(g) {
                *v = if *target == 0.0 { 0.0 } else { v.clamp(-30.0, 40.0).exp() };
            }
            step
        }
    }

    /// A contraction with a coupled, nonlinear map and one coefficient pinned at zero, like the
    /// linearization's (a bump stop out of contact).
    fn g(x: &[f64]) -> Vec<f64> {
        let n = x.len();
        (0..n)
            .map(|i| if i == 3 { 0.0 } else { 1e3 * (1.0 + i as f64) / (1.0 + 0.3 * (x[(i + 1) % n] / 1e3).sqrt()) })
            .collect()
    }

    #[test]
    fn the_incremental_history_gives_the_recomputed_iterates() {
        for depth in [0, 1, 2, ANDERSON_DEPTH, 6] {
            for relaxation in [1.0, 0.6] {
                let mut fast = Anderson::new(depth);
                let mut reference = Recomputing { depth, xs: Vec::new(), fs: Vec::new() };
                let (mut x, mut y) = (vec![50.0; 12], vec![50.0; 12]);
                for step in 0..25 {
                    let (gx, gy) = (g(&x), g(&y));
                    x = fast.next(&x, &gx, relaxation);
                    y = reference.next(&y, &gy, relaxation);
                    let same = x.iter().zip(&y).all(|(a, b)| a.to_bits() == b.to_bits());
                    assert!(same, "depth {depth}, relaxation {relaxation}, step {step}: {x:?} against {y:?}");
                }
                let residual = x.iter().zip(g(&x)).fold(0.0_f64, |m, (a, b)| m.max((a - b).abs() / b.abs().max(1.0)));
                assert!(depth == 0 || residual < 1e-9, "depth {depth}: not converged, residual {residual}");
            }
        }
    }
}
