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
        // The history keeps the last depth + 1 iterates: the oldest one's storage takes the new.
        let (mut lx, mut f) = if self.xs.len() > self.depth {
            (self.xs.remove(0), self.fs.remove(0))
        } else {
            (Vec::with_capacity(x.len()), Vec::with_capacity(x.len()))
        };
        lx.clear();
        lx.extend(x.iter().map(|v| v.max(1e-9).ln()));
        f.clear();
        f.extend(g.iter().zip(&lx).map(|(v, lxi)| v.max(1e-9).ln() - lxi));
        self.xs.push(lx);
        self.fs.push(f);
        let (xs, fs) = (&self.xs, &self.fs);
        let (lx, f) = (&xs[xs.len() - 1], &fs[fs.len() - 1]);
        let k = xs.len() - 1;
        let beta = relaxation.clamp(0.05, 1.0);
        let mut step: Vec<f64> = lx.iter().zip(f).map(|(x, f)| x + beta * f).collect();
        if k > 0 {
            // Least squares ΔF γ ≈ f (normal equations, k ≤ depth), with the differences
            // ΔF_j = f_{j+1} − f_j and ΔX_j = x_{j+1} − x_j formed where they are used.
            let diff = |v: &[Vec<f64>], j: usize, m: usize| v[j + 1][m] - v[j][m];
            let mut a = Matrix::zeros(k, k);
            let mut rhs = vec![0.0; k];
            for i in 0..k {
                rhs[i] = dot_with_difference(fs, i, |m| f[m]);
                for j in 0..k {
                    a[(i, j)] = dot_with_difference(fs, i, |m| diff(fs, j, m));
                }
                a[(i, i)] = a[(i, i)] * (1.0 + 1e-10) + 1e-300;
            }
            if let Some(gamma) = crate::numeric::linalg::solve(&a, &rhs) {
                for (m, s) in step.iter_mut().enumerate() {
                    *s -= (0..k).map(|j| gamma[j] * (diff(xs, j, m) + beta * diff(fs, j, m))).sum::<f64>();
                }
            }
        }
        // A target of exactly zero (a bump stop out of contact, an element without damping) is a
        // fixed point of its own: keep it exactly, rather than the log-space floor.
        for (v, target) in step.iter_mut().zip(g) {
            *v = if *target == 0.0 { 0.0 } else { v.clamp(-30.0, 40.0).exp() };
        }
        step
    }
}

/// Σ_m (v_{i+1}[m] − v_i[m]) w(m): the dot product of the history's i-th difference with w.
fn dot_with_difference(v: &[Vec<f64>], i: usize, w: impl Fn(usize) -> f64) -> f64 {
    v[i + 1].iter().zip(&v[i]).enumerate().map(|(m, (a, b))| (a - b) * w(m)).sum()
}
