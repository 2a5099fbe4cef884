//! The one place that touches the linear-algebra crate (nalgebra). The systems are small
//! (N = 2 + n, typically 7), so dense methods are used throughout.

use nalgebra::{Complex, DMatrix, DVector, SymmetricEigen};

/// Dense real matrix.
pub type Matrix = DMatrix<f64>;
/// Complex number.
pub type C64 = Complex<f64>;
/// Dense complex matrix.
pub type CMatrix = DMatrix<C64>;

/// Dot product of two equally long slices.
pub fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// Solves A x = b by LU with partial pivoting; `None` if A is singular.
pub fn solve(a: &Matrix, b: &[f64]) -> Option<Vec<f64>> {
    let x = a.clone().lu().solve(&DVector::from_column_slice(b))?;
    x.iter().all(|v| v.is_finite()).then(|| x.iter().copied().collect())
}

/// Largest |A − Aᵀ| relative to the largest |A|.
pub fn asymmetry(a: &Matrix) -> f64 {
    let scale = a.amax().max(f64::MIN_POSITIVE);
    (a - a.transpose()).amax() / scale
}

/// Whether a symmetric matrix is positive definite (Cholesky succeeds).
pub fn is_positive_definite(a: &Matrix) -> bool {
    a.clone().cholesky().is_some()
}

/// Generalized symmetric eigenproblem K ψ = ω² M ψ with M positive definite.
///
/// Reduced to a standard symmetric problem with the Cholesky factor M = L Lᵀ:
/// (L⁻¹ K L⁻ᵀ) z = ω² z, ψ = L⁻ᵀ z. Returns eigenvalues ascending and M-orthonormal
/// eigenvectors (columns), or `None` if M is not positive definite.
pub fn symmetric_generalized_eigen(k: &Matrix, m: &Matrix) -> Option<(Vec<f64>, Vec<Vec<f64>>)> {
    let l = m.clone().cholesky()?.l();
    let l_inv = l.clone().try_inverse()?;
    let a = &l_inv * k * l_inv.transpose();
    let a = (&a + a.transpose()) * 0.5;
    let eig = SymmetricEigen::try_new(a, 1e-14, 10_000)?;
    let mut order: Vec<usize> = (0..eig.eigenvalues.len()).collect();
    order.sort_by(|&i, &j| eig.eigenvalues[i].total_cmp(&eig.eigenvalues[j]));
    let back = l_inv.transpose();
    let values = order.iter().map(|&i| eig.eigenvalues[i]).collect();
    let vectors = order.iter().map(|&i| (&back * eig.eigenvectors.column(i)).iter().copied().collect()).collect();
    Some((values, vectors))
}

/// Eigenvalues of a general real matrix (real Schur form); `None` if the QR iteration fails.
pub fn general_eigenvalues(a: &Matrix) -> Option<Vec<C64>> {
    let schur = nalgebra::Schur::try_new(a.clone(), 1e-15, 100_000)?;
    Some(schur.complex_eigenvalues().iter().copied().collect())
}

/// An eigenvector of `a` for the eigenvalue `lambda`, by inverse iteration with a slightly
/// perturbed shift (normalized to unit 2-norm).
pub fn eigenvector(a: &Matrix, lambda: C64) -> Option<Vec<C64>> {
    let n = a.nrows();
    let shift = lambda + C64::new(1e-9 * lambda.norm().max(1.0), 1e-9 * lambda.norm().max(1.0));
    let shifted =
        CMatrix::from_fn(n, n, |i, j| C64::new(a[(i, j)], 0.0) - if i == j { shift } else { C64::new(0.0, 0.0) });
    let lu = shifted.lu();
    let mut v = DVector::from_element(n, C64::new(1.0, 0.3));
    for _ in 0..3 {
        let w = lu.solve(&v)?;
        let norm = w.norm();
        if !norm.is_finite() || norm == 0.0 {
            return None;
        }
        v = w / C64::new(norm, 0.0);
    }
    Some(v.iter().copied().collect())
}

/// An orthonormal basis (`dimension` vectors) of the invariant subspace of `a` for a cluster
/// of (nearly) equal eigenvalues near `lambda`: the right singular vectors of A − λI for its
/// `dimension` smallest singular values. Unlike repeated inverse iteration, which returns the
/// same vector for every copy of a repeated eigenvalue, it spans the whole eigenspace; `None`
/// if the SVD fails.
pub fn eigenspace(a: &Matrix, lambda: C64, dimension: usize) -> Option<Vec<Vec<C64>>> {
    let n = a.nrows();
    let shifted =
        CMatrix::from_fn(n, n, |i, j| C64::new(a[(i, j)], 0.0) - if i == j { lambda } else { C64::new(0.0, 0.0) });
    let svd = nalgebra::SVD::try_new(shifted, false, true, 1e-15, 10_000)?;
    let v_t = svd.v_t?;
    let mut order: Vec<usize> = (0..svd.singular_values.len()).collect();
    order.sort_by(|&i, &j| svd.singular_values[i].total_cmp(&svd.singular_values[j]));
    Some(order.iter().take(dimension).map(|&k| v_t.row(k).iter().map(|x| x.conj()).collect()).collect())
}

/// Solves the complex system A X = B (B with several columns); `None` if A is singular.
pub fn solve_complex(a: &CMatrix, b: &CMatrix) -> Option<CMatrix> {
    a.clone().lu().solve(b)
}
