//! Dense generalized symmetric eigenproblem Q x = λ S x (thesis Def. 159: the spectrum of S⁻¹Q).
//!
//! With S = L Lᵀ (Cholesky), Q x = λ S x ⇔ C y = λ y for C = L⁻¹ Q L⁻ᵀ and x = L⁻ᵀ y; C is
//! symmetric, so its eigenvalues are real and the x are S-orthonormal.

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::cholesky::llt::factor::{cholesky_in_place, cholesky_in_place_scratch};
use faer::linalg::triangular_solve::{solve_lower_triangular_in_place, solve_upper_triangular_in_place};
use faer::{Mat, Par};

use super::krylov::symmetric_eigen_named;
use super::EigenPairs;
use super::Triplet;
use crate::error::{GeomError, Result};

/// Dense n × n matrix from triplets (duplicates summed).
pub fn dense_from_triplets(n: usize, triplets: &[Triplet]) -> Mat<f64> {
    let mut m = Mat::<f64>::zeros(n, n);
    for &(i, j, v) in triplets {
        m[(i, j)] += v;
    }
    m
}

/// All eigenpairs of Q x = λ S x for symmetric `q` and symmetric positive definite `s`.
pub fn generalized_eigen_dense(q: &Mat<f64>, s: &Mat<f64>) -> Result<EigenPairs> {
    let n = q.nrows();
    if q.ncols() != n || s.nrows() != n || s.ncols() != n {
        return Err(GeomError::LinearAlgebra(format!(
            "shape mismatch: Q is {}×{}, S is {}×{}",
            q.nrows(),
            q.ncols(),
            s.nrows(),
            s.ncols()
        )));
    }
    let par = Par::Seq;
    let mut l = s.clone();
    let mut buf = MemBuffer::new(cholesky_in_place_scratch::<f64>(n, par, Default::default()));
    cholesky_in_place(l.as_mut(), Default::default(), par, MemStack::new(&mut buf), Default::default())
        .map_err(|e| GeomError::LinearAlgebra(format!("mass matrix S is not positive definite: {e:?}")))?;
    // Only the lower triangle of `l` holds L; clear the rest.
    for j in 0..n {
        for i in 0..j {
            l[(i, j)] = 0.0;
        }
    }
    // C = L⁻¹ Q L⁻ᵀ: solve L W = Q, then L Cᵀ = Wᵀ (C is symmetric).
    let mut w = q.clone();
    solve_lower_triangular_in_place(l.as_ref(), w.as_mut(), par);
    let mut c = w.transpose().to_owned();
    solve_lower_triangular_in_place(l.as_ref(), c.as_mut(), par);
    for j in 0..n {
        for i in 0..j {
            let avg = 0.5 * (c[(i, j)] + c[(j, i)]);
            c[(i, j)] = avg;
            c[(j, i)] = avg;
        }
    }
    let (vals, mut y) = symmetric_eigen_named(c.as_ref(), "symmetric eigensolver")?;
    solve_upper_triangular_in_place(l.transpose(), y.as_mut(), par);
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&a, &b| vals[a].total_cmp(&vals[b]));
    Ok(EigenPairs {
        values: order.iter().map(|&i| vals[i]).collect(),
        vectors: order.iter().map(|&i| (0..n).map(|r| y[(r, i)]).collect()).collect(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Q = tridiag(−1, 2, −1), S = I: λ_j = 2 − 2 cos(jπ/(n+1)) exactly; with S = 2I the values
    /// halve. Rounding of a 40×40 symmetric eigensolver: 1e-13.
    #[test]
    fn tridiagonal_exact_spectrum() {
        let n = 40;
        let mut t = Vec::new();
        for i in 0..n {
            t.push((i, i, 2.0));
            if i + 1 < n {
                t.push((i, i + 1, -1.0));
                t.push((i + 1, i, -1.0));
            }
        }
        let q = dense_from_triplets(n, &t);
        let s = dense_from_triplets(n, &(0..n).map(|i| (i, i, 2.0)).collect::<Vec<_>>());
        let e = generalized_eigen_dense(&q, &s).unwrap();
        for (j, &v) in e.values.iter().enumerate() {
            let exact = (2.0 - 2.0 * ((j + 1) as f64 * std::f64::consts::PI / (n + 1) as f64).cos()) / 2.0;
            assert!((v - exact).abs() < 1e-13, "{j}: {v} vs {exact}");
        }
        // S-orthonormality: xᵀ S x = 2|x|² = 1.
        let norm2: f64 = e.vectors[3].iter().map(|x| 2.0 * x * x).sum();
        assert!((norm2 - 1.0).abs() < 1e-12);
    }

    /// A non-SPD mass matrix is reported, not a panic.
    #[test]
    fn indefinite_mass_is_an_error() {
        let q = dense_from_triplets(2, &[(0, 0, 1.0), (1, 1, 1.0)]);
        let s = dense_from_triplets(2, &[(0, 0, 1.0), (1, 1, -1.0)]);
        assert!(matches!(generalized_eigen_dense(&q, &s), Err(GeomError::LinearAlgebra(_))));
    }
}
