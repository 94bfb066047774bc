//! Dense generalized symmetric eigenproblem Q x = λ S x (thesis Def. 159: the spectrum of S⁻¹Q).
//!
//! With S = L Lᵀ (Cholesky), Q x = λ S x ⇔ C y = λ y for C = L⁻¹ Q L⁻ᵀ and x = L⁻ᵀ y; C is
//! symmetric, so its eigenvalues are real and the x are S-orthonormal.
//!
//! From [`DENSE_SPLIT_MIN`] unknowns every step (Cholesky, the two triangular solves of the
//! reduction, the tridiagonalization, divide and conquer, the back-transforms) runs on
//! [`DENSE_SPLIT`] parallel parts; below it, sequentially. faer partitions its kernels by the part
//! count it is given, not by the threads that run them, so the result is the same to the bit
//! whatever the rayon pool's size (one thread runs the parts in turn).

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::cholesky::llt::factor::{cholesky_in_place, cholesky_in_place_scratch};
use faer::linalg::triangular_solve::{solve_lower_triangular_in_place, solve_upper_triangular_in_place};
use faer::{Mat, Par};

use faer::diag::Diag;
use faer::linalg::evd::{self_adjoint_evd, self_adjoint_evd_scratch, ComputeEigenvectors};

use super::EigenPairs;
use super::Triplet;
use crate::error::{GeomError, Result};

/// Parallel parts of every dense kernel: fixed, so that the bits do not depend on the machine.
const DENSE_SPLIT: usize = 2;

/// Smallest dimension solved on [`DENSE_SPLIT`] parts: below it the split gains little and the
/// sequential kernels keep the small problems' rounding as it is.
const DENSE_SPLIT_MIN: usize = 2048;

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
    let par = if q.nrows() >= DENSE_SPLIT_MIN { Par::rayon(DENSE_SPLIT) } else { Par::Seq };
    generalized_eigen_dense_on(q, s, par)
}

/// [`generalized_eigen_dense`] with faer's kernels on `par`.
fn generalized_eigen_dense_on(q: &Mat<f64>, s: &Mat<f64>, par: Par) -> Result<EigenPairs> {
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
    let mut vals = Diag::<f64>::zeros(n);
    let mut y = Mat::<f64>::zeros(n, n);
    let mut buf = MemBuffer::new(self_adjoint_evd_scratch::<f64>(n, ComputeEigenvectors::Yes, par, Default::default()));
    self_adjoint_evd(c.as_ref(), vals.as_mut(), Some(y.as_mut()), par, MemStack::new(&mut buf), Default::default())
        .map_err(|e| GeomError::LinearAlgebra(format!("symmetric eigensolver: {e:?}")))?;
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

    /// The parts are fixed, so the pool's size does not change a bit: on [`DENSE_SPLIT`] parts a
    /// 1-thread and a 3-thread pool give identical pairs. n = 400 is above faer's sequential cutoff of the
    /// tridiagonalization (rem²/2 < 192·256, i.e. below 313 rows), so the split kernels run. The
    /// pairs are also checked against the pencil itself: ‖Qx − λSx‖ ≤ 1e-11 (‖Q‖ + |λ|‖S‖)‖x‖,
    /// rounding of n = 400 accumulated over the reduction (n ε ≈ 1e-13, with margin).
    #[test]
    fn same_bits_on_any_pool() {
        let n = 400;
        let mut q = Vec::new();
        let mut s = Vec::new();
        for i in 0..n {
            q.push((i, i, 4.0 + (i % 7) as f64));
            s.push((i, i, 4.0 / 6.0));
            for (j, v) in [(i + 1, -1.0 - (i % 3) as f64 * 0.25), (i + 20, -0.5)] {
                if j < n {
                    q.extend([(i, j, v), (j, i, v)]);
                }
            }
            if i + 1 < n {
                s.extend([(i, i + 1, 1.0 / 6.0), (i + 1, i, 1.0 / 6.0)]);
            }
        }
        let (q, s) = (dense_from_triplets(n, &q), dense_from_triplets(n, &s));
        let on_pool = |threads: usize| {
            let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
            pool.install(|| generalized_eigen_dense_on(&q, &s, Par::rayon(DENSE_SPLIT)).unwrap())
        };
        let (one, three) = (on_pool(1), on_pool(3));
        let bits = |e: &EigenPairs| -> Vec<u64> {
            e.values.iter().chain(e.vectors.iter().flatten()).map(|x| x.to_bits()).collect()
        };
        assert!(bits(&one) == bits(&three), "the pool's size changed the result");
        let norm = |m: &Mat<f64>| m.norm_max() * n as f64;
        for (lambda, x) in one.values.iter().zip(&one.vectors) {
            let x = faer::ColRef::from_slice(x);
            let r = &q * x - (&s * x) * lambda;
            let scale = (norm(&q) + lambda.abs() * norm(&s)) * x.norm_l2();
            assert!(r.norm_l2() <= 1e-11 * scale, "λ = {lambda}: residual {:e} vs {scale:e}", r.norm_l2());
        }
    }
}
