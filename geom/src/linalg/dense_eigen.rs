//! Dense generalized symmetric eigenproblem Q x = λ S x (thesis Def. 159: the spectrum of S⁻¹Q).
//!
//! With S = L Lᵀ (Cholesky), Q x = λ S x ⇔ C y = λ y for C = L⁻¹ Q L⁻ᵀ and x = L⁻ᵀ y; C is
//! symmetric, so its eigenvalues are real and the x are S-orthonormal.
//!
//! From [`DENSE_SPLIT_MIN`] unknowns every step (Cholesky, the reduction to C, the
//! tridiagonalization, divide and conquer, the back-transforms) runs on [`DENSE_SPLIT`] parallel
//! parts, and C's lower triangle is formed by the blocked symmetric reduction
//! ([`reduce_symmetric`], n³ flops); below it every step is sequential and C is formed by two
//! full triangular solves (2n³ flops), which keeps the small problems' rounding as it is. faer
//! partitions its kernels by the part count it is given, not by the threads that run them, so the
//! result is the same to the bit whatever the rayon pool's size (one thread runs the parts in turn).

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::cholesky::llt::factor::{cholesky_in_place, cholesky_in_place_scratch};
use faer::linalg::matmul::matmul;
use faer::linalg::matmul::triangular::{self, BlockStructure};
use faer::linalg::triangular_solve::{solve_lower_triangular_in_place, solve_upper_triangular_in_place};
use faer::prelude::{Reborrow, ReborrowMut};
use faer::{Accum, Mat, MatMut, MatRef, Par};
use std::time::Instant;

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

/// Columns per step of [`reduce_symmetric`] (LAPACK's dsygst takes 64; faer's rank-k updates
/// run closer to their peak with wider panels).
const REDUCTION_BLOCK: usize = 128;

/// How C = L⁻¹ Q L⁻ᵀ is formed and on how many parts the kernels run.
#[derive(Clone, Copy)]
enum Kernels {
    /// Sequential kernels, C by two full triangular solves (the small problems).
    Sequential,
    /// [`DENSE_SPLIT`] parts, C by [`reduce_symmetric`].
    Split,
}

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
    generalized_eigen_dense_stages(q, s).map(|(pairs, _)| pairs)
}

/// Wall seconds of [`generalized_eigen_dense`]'s stages: the Cholesky of S, the reduction to
/// C = L⁻¹QL⁻ᵀ, C's symmetric eigendecomposition (tridiagonalization, divide and conquer and the
/// Householder back-transform) and the back-substitution x = L⁻ᵀy.
#[derive(Clone, Copy, Debug, Default)]
pub struct DenseStageSeconds {
    pub cholesky: f64,
    pub reduction: f64,
    pub symmetric_evd: f64,
    pub back_substitution: f64,
}

/// [`generalized_eigen_dense`] with the wall time of each stage.
pub fn generalized_eigen_dense_stages(q: &Mat<f64>, s: &Mat<f64>) -> Result<(EigenPairs, DenseStageSeconds)> {
    let kernels = if q.nrows() >= DENSE_SPLIT_MIN { Kernels::Split } else { Kernels::Sequential };
    generalized_eigen_dense_on(q, s, kernels)
}

/// [`generalized_eigen_dense_stages`] with the given kernels.
fn generalized_eigen_dense_on(q: &Mat<f64>, s: &Mat<f64>, kernels: Kernels) -> Result<(EigenPairs, DenseStageSeconds)> {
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
    let par = match kernels {
        Kernels::Sequential => Par::Seq,
        Kernels::Split => Par::rayon(DENSE_SPLIT),
    };
    let mut clock = Instant::now();
    let mut lap = || std::mem::replace(&mut clock, Instant::now()).elapsed().as_secs_f64();
    let l = cholesky_lower(s, par)?;
    let cholesky = lap();
    let c = match kernels {
        Kernels::Sequential => reduce_by_two_solves(q.clone(), l.as_ref(), par),
        Kernels::Split => {
            let mut c = q.clone();
            reduce_symmetric(c.as_mut(), l.as_ref(), par);
            c
        }
    };
    let reduction = lap();
    let mut vals = Diag::<f64>::zeros(n);
    let mut y = Mat::<f64>::zeros(n, n);
    let mut buf = MemBuffer::new(self_adjoint_evd_scratch::<f64>(n, ComputeEigenvectors::Yes, par, Default::default()));
    // Only C's lower triangle is read.
    self_adjoint_evd(c.as_ref(), vals.as_mut(), Some(y.as_mut()), par, MemStack::new(&mut buf), Default::default())
        .map_err(|e| GeomError::LinearAlgebra(format!("symmetric eigensolver: {e:?}")))?;
    let symmetric_evd = lap();
    solve_upper_triangular_in_place(l.transpose(), y.as_mut(), par);
    let back_substitution = lap();
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&a, &b| vals[a].total_cmp(&vals[b]));
    let pairs = EigenPairs {
        values: order.iter().map(|&i| vals[i]).collect(),
        vectors: order.iter().map(|&i| (0..n).map(|r| y[(r, i)]).collect()).collect(),
    };
    Ok((pairs, DenseStageSeconds { cholesky, reduction, symmetric_evd, back_substitution }))
}

/// The Cholesky factor L of S = L Lᵀ, zero above the diagonal.
fn cholesky_lower(s: &Mat<f64>, par: Par) -> Result<Mat<f64>> {
    let n = s.nrows();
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
    Ok(l)
}

/// C = L⁻¹ A L⁻ᵀ by two full triangular solves: L W = A, then L Cᵀ = Wᵀ; the two triangles of C
/// are averaged, so C is symmetric to the bit.
fn reduce_by_two_solves(w: Mat<f64>, l: MatRef<'_, f64>, par: Par) -> Mat<f64> {
    let n = w.nrows();
    let mut w = w;
    solve_lower_triangular_in_place(l, w.as_mut(), par);
    let mut c = w.transpose().to_owned();
    solve_lower_triangular_in_place(l, c.as_mut(), par);
    for j in 0..n {
        for i in 0..j {
            let avg = 0.5 * (c[(i, j)] + c[(j, i)]);
            c[(i, j)] = avg;
            c[(j, i)] = avg;
        }
    }
    c
}

/// C = L⁻¹ A L⁻ᵀ on the lower triangle of symmetric `a`, in place, by block columns of
/// [`REDUCTION_BLOCK`] (LAPACK's dsygst, lower, itype 1). With A = [A₁₁ A₂₁ᵀ; A₂₁ A₂₂] and
/// L = [L₁₁ 0; L₂₁ L₂₂], C₁₁ = L₁₁⁻¹A₁₁L₁₁⁻ᵀ and, for Y = A₂₁L₁₁⁻ᵀ − ½L₂₁C₁₁,
/// C₂₁ = L₂₂⁻¹(Y − ½L₂₁C₁₁) and C₂₂ = L₂₂⁻¹(A₂₂ − YL₂₁ᵀ − L₂₁Yᵀ)L₂₂⁻ᵀ: the trailing block is the
/// same problem one block smaller. Each step updates only lower triangles (the rank-2k update
/// uses C's symmetry), n³ flops in all against the two full solves' 2n³. The upper triangle of
/// `a` is left as it was.
fn reduce_symmetric(a: MatMut<'_, f64>, l: MatRef<'_, f64>, par: Par) {
    let n = a.nrows();
    let mut a = a;
    let mut k = 0;
    while k < n {
        let kb = REDUCTION_BLOCK.min(n - k);
        let (a11, _, mut a21, mut a22) = a.rb_mut().submatrix_mut(k, k, n - k, n - k).split_at_mut(kb, kb);
        let (l11, _, l21, l22) = l.submatrix(k, k, n - k, n - k).split_at(kb, kb);
        // C₁₁ on a kb × kb copy (both triangles, for the products below).
        let c11 = reduce_by_two_solves(symmetric_from_lower(a11.rb()), l11, Par::Seq);
        let mut a11 = a11;
        a11.copy_from_triangular_lower(&c11);
        if kb < n - k {
            // A₂₁ L₁₁⁻ᵀ: L₁₁ Yᵀ = A₂₁ᵀ.
            solve_lower_triangular_in_place(l11, a21.rb_mut().transpose_mut(), par);
            matmul(a21.rb_mut(), Accum::Add, l21, &c11, -0.5, par);
            for (x, y) in [(a21.rb(), l21), (l21, a21.rb())] {
                triangular::matmul(
                    a22.rb_mut(),
                    BlockStructure::TriangularLower,
                    Accum::Add,
                    x,
                    BlockStructure::Rectangular,
                    y.transpose(),
                    BlockStructure::Rectangular,
                    -1.0,
                    par,
                );
            }
            matmul(a21.rb_mut(), Accum::Add, l21, &c11, -0.5, par);
            solve_lower_triangular_in_place(l22, a21.rb_mut(), par);
        }
        k += kb;
    }
}

/// The symmetric matrix whose lower triangle is that of `a`.
fn symmetric_from_lower(a: MatRef<'_, f64>) -> Mat<f64> {
    Mat::from_fn(a.nrows(), a.ncols(), |i, j| if i >= j { a[(i, j)] } else { a[(j, i)] })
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

    /// A banded test pencil of size n: Q symmetric with distinct diagonal entries and two
    /// off-diagonal bands, S the 1D linear-element mass matrix tridiag(1, 4, 1)/6 (SPD, condition ≤ 3).
    fn banded_pencil(n: usize) -> (Mat<f64>, Mat<f64>) {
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
        (dense_from_triplets(n, &q), dense_from_triplets(n, &s))
    }

    /// The blocked symmetric reduction satisfies its definition L C Lᵀ = Q to rounding: n = 400
    /// is three full blocks of [`REDUCTION_BLOCK`] and a partial one; with ‖L‖, ‖L⁻¹‖ ≤ √3 the
    /// rounding is ≈ n ε ‖Q‖ (≈ 1e-13 ‖Q‖), checked at 1e-12 ‖Q‖. It agrees with the two full
    /// solves to the same tolerance, and leaves the upper triangle untouched.
    #[test]
    fn symmetric_reduction_is_l_inverse_q_l_inverse_transposed() {
        let n = 400;
        let (q, s) = banded_pencil(n);
        let l = cholesky_lower(&s, Par::Seq).unwrap();
        let mut c = q.clone();
        reduce_symmetric(c.as_mut(), l.as_ref(), Par::rayon(DENSE_SPLIT));
        let c_upper_untouched = (0..n).all(|j| (0..j).all(|i| c[(i, j)] == q[(i, j)]));
        assert!(c_upper_untouched, "the upper triangle was written");
        let c = symmetric_from_lower(c.as_ref());
        let back = &l * &c * l.transpose();
        let scale = q.norm_max();
        assert!((&back - &q).norm_max() <= 1e-12 * scale, "‖LCLᵀ − Q‖ = {:e}", (&back - &q).norm_max());
        let two = reduce_by_two_solves(q.clone(), l.as_ref(), Par::Seq);
        assert!((&two - &c).norm_max() <= 1e-12 * scale, "vs two solves: {:e}", (&two - &c).norm_max());
    }

    /// The parts are fixed, so the pool's size does not change a bit: on [`DENSE_SPLIT`] parts
    /// (the blocked symmetric reduction included: n = 400 spans four of its blocks) a 1-thread and
    /// a 3-thread pool give identical pairs. n = 400 is above faer's sequential cutoff of the
    /// tridiagonalization (rem²/2 < 192·256, i.e. below 313 rows), so the split kernels run. The
    /// pairs are also checked against the pencil itself: ‖Qx − λSx‖ ≤ 1e-11 (‖Q‖ + |λ|‖S‖)‖x‖,
    /// rounding of n = 400 accumulated over the reduction (n ε ≈ 1e-13, with margin), and their
    /// values against the sequential path's (same pencil, other rounding): 1e-12 (|λ| + ‖Q‖).
    #[test]
    fn same_bits_on_any_pool() {
        let n = 400;
        let (q, s) = banded_pencil(n);
        let on_pool = |threads: usize| {
            let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
            pool.install(|| generalized_eigen_dense_on(&q, &s, Kernels::Split).unwrap().0)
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
        let sequential = generalized_eigen_dense_on(&q, &s, Kernels::Sequential).unwrap().0;
        for (a, b) in one.values.iter().zip(&sequential.values) {
            assert!((a - b).abs() <= 1e-12 * (a.abs() + q.norm_max()), "{a} vs {b}");
        }
    }
}
