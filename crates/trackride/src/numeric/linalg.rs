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

/// Solves the k×k system A x = b held in the leading block of stack arrays (k ≤ N), in place:
/// `b` becomes x; `false` where [`solve`] gives `None` (A singular, or x not finite). It does
/// nalgebra's LU with partial pivoting operation for operation, in the same order (pivot: the
/// first largest |a| of the column; multipliers by the pivot's reciprocal; rows updated as
/// y − u·l; forward substitution with a unit diagonal; back substitution dividing by the
/// pivots), so its x is [`solve`]'s bit for bit, without the heap matrices (the Anderson
/// accelerator's 4×4 least squares at every step of every linearization).
pub fn solve_in_place<const N: usize>(a: &mut [[f64; N]; N], b: &mut [f64; N], k: usize) -> bool {
    assert!(k <= N, "a system of order {k} in arrays of {N}");
    let mut swaps = [(0_usize, 0_usize); N];
    let mut swap_count = 0;
    for i in 0..k {
        let mut pivot = i;
        for r in i + 1..k {
            if a[r][i].abs() > a[pivot][i].abs() {
                pivot = r;
            }
        }
        let diagonal = a[pivot][i];
        if diagonal == 0.0 {
            // A zero column: nalgebra leaves it, and the back substitution reports it.
            continue;
        }
        if pivot != i {
            swaps[swap_count] = (i, pivot);
            swap_count += 1;
            a.swap(i, pivot);
        }
        let inverse = 1.0 / diagonal;
        for row in &mut a[i + 1..k] {
            row[i] *= inverse;
        }
        for c in i + 1..k {
            let u = a[i][c];
            for row in &mut a[i + 1..k] {
                row[c] -= u * row[i];
            }
        }
    }
    for &(i, j) in &swaps[..swap_count] {
        b.swap(i, j);
    }
    for i in 0..k.saturating_sub(1) {
        let coefficient = b[i];
        for r in i + 1..k {
            b[r] -= coefficient * a[r][i];
        }
    }
    for i in (0..k).rev() {
        if a[i][i] == 0.0 {
            return false;
        }
        let x = b[i] / a[i][i];
        b[i] = x;
        for r in 0..i {
            b[r] -= x * a[r][i];
        }
    }
    b[..k].iter().all(|v| v.is_finite())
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::numeric::rng::SplitMix64;

    /// Entries with the special cases of pivoting: zeros, ties in magnitude and widely scaled
    /// values.
    fn entry(rng: &mut SplitMix64) -> f64 {
        let u = rng.next_f64();
        match rng.next_u64() % 8 {
            0 => 0.0,
            1 => 1.0,
            2 => -1.0,
            3 => (u - 0.5) * 1e12,
            _ => u - 0.5,
        }
    }

    #[test]
    fn the_stack_solve_is_nalgebras_bit_for_bit() {
        let mut rng = SplitMix64::new(7);
        let (mut solved, mut singular) = (0, 0);
        for trial in 0..4000 {
            let k = 1 + trial % 6;
            let mut a = [[0.0; 6]; 6];
            let mut b = [0.0; 6];
            for (row, bi) in a.iter_mut().zip(&mut b).take(k) {
                for x in &mut row[..k] {
                    *x = entry(&mut rng);
                }
                *bi = entry(&mut rng);
            }
            match trial % 7 {
                // A zero column: singular.
                0 => (0..k).for_each(|i| a[i][trial % k] = 0.0),
                // Two equal rows: singular, or nearly so after rounding.
                1 if k > 1 => a[k - 1] = a[0],
                _ => {}
            }
            let reference = solve(&Matrix::from_fn(k, k, |i, j| a[i][j]), &b[..k]);
            let ok = solve_in_place(&mut a, &mut b, k);
            match reference {
                Some(x) => {
                    assert!(ok, "trial {trial}: nalgebra solved it, the stack solve did not");
                    assert!(x.iter().zip(&b).all(|(p, q)| p.to_bits() == q.to_bits()), "trial {trial}: {x:?} vs {b:?}");
                    solved += 1;
                }
                None => {
                    assert!(!ok, "trial {trial}: nalgebra found it singular, the stack solve gave {b:?}");
                    singular += 1;
                }
            }
        }
        // Both outcomes exercised.
        assert!(solved > 1000 && singular > 500, "solved {solved}, singular {singular}");
    }
}
