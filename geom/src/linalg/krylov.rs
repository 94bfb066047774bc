//! The pieces every Krylov eigensolver of this module shares (thesis §6.4–6.5's sparse spectra):
//! the small dense symmetric eigensolve of a projected matrix, the Euclidean dot product, the
//! deterministic start vector and the thick-restart policy.
//!
//! Two solvers use them: the block Krylov–Schur ([`super::block_krylov_schur`], the algebraically
//! largest ν of a shift-invert operator: every certified or below-the-spectrum search) and the
//! locked single-vector Krylov–Schur Lanczos ([`super::lanczos`], the largest |ν|: the pairs
//! nearest a shift σ *inside* the spectrum, where (Q − σS)⁻¹S has eigenvalues of both signs —
//! `solver = "sparse"` at σ = 0 on the square, whose tangential eigenvalues are exactly 0, the
//! gallery's mode export, the planar reference spectra). The restart of both is one
//! [`ThickRestart`], parameterized by which end of the Ritz values is wanted ([`RitzOrder`]).

use faer::diag::Diag;
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::evd::{self_adjoint_evd, self_adjoint_evd_scratch, ComputeEigenvectors};
use faer::{Mat, MatRef, Par};

use crate::error::{GeomError, Result};

/// Σ aᵢ bᵢ, summed left to right.
pub(crate) fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// Deterministic pseudo-random vector in [−½, ½)ⁿ (xorshift64 from `seed | 1`): the start vectors
/// and blocks of the Krylov searches and of the inertia check. (Not `crate::random`'s SplitMix64:
/// the searches' results depend on these exact numbers.)
pub(crate) fn start_vector(n: usize, seed: u64) -> Vec<f64> {
    let mut state = seed | 1;
    (0..n)
        .map(|_| {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        })
        .collect()
}

/// All eigenvalues (ascending, faer's order) of a small symmetric matrix and, when `vectors`, the
/// orthonormal eigenvectors as the columns of a matrix (faer, sequential). `what` names the
/// problem in the error.
fn self_adjoint(t: MatRef<'_, f64>, vectors: bool, what: &str) -> Result<(Vec<f64>, Option<Mat<f64>>)> {
    let m = t.nrows();
    let par = Par::Seq;
    let compute = if vectors { ComputeEigenvectors::Yes } else { ComputeEigenvectors::No };
    let mut s = Diag::<f64>::zeros(m);
    let mut u = vectors.then(|| Mat::<f64>::zeros(m, m));
    let mut buf = MemBuffer::new(self_adjoint_evd_scratch::<f64>(m, compute, par, Default::default()));
    self_adjoint_evd(t, s.as_mut(), u.as_mut().map(|u| u.as_mut()), par, MemStack::new(&mut buf), Default::default())
        .map_err(|e| GeomError::LinearAlgebra(format!("{what}: {e:?}")))?;
    Ok(((0..m).map(|i| s[i]).collect(), u))
}

/// All eigenpairs of a small symmetric (projected) matrix: values ascending, vectors as columns.
pub(crate) fn symmetric_eigen(t: MatRef<'_, f64>) -> Result<(Vec<f64>, Mat<f64>)> {
    symmetric_eigen_named(t, "projected eigenproblem")
}

/// [`symmetric_eigen`] with the problem's name for the error (the dense generalized solver's).
pub(crate) fn symmetric_eigen_named(t: MatRef<'_, f64>, what: &str) -> Result<(Vec<f64>, Mat<f64>)> {
    let (values, vectors) = self_adjoint(t, true, what)?;
    Ok((values, vectors.expect("vectors were computed")))
}

/// The eigenvalues alone of a small symmetric matrix (no eigenvectors computed).
pub(crate) fn symmetric_eigenvalues(t: MatRef<'_, f64>) -> Result<Vec<f64>> {
    Ok(self_adjoint(t, false, "projected eigenproblem")?.0)
}

/// Which end of the Ritz values a search wants, i.e. the order in which they are ranked.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum RitzOrder {
    /// Largest |θ| first: the eigenvalues λ = σ + 1/θ nearest σ on both sides (locked Lanczos).
    LargestMagnitude,
    /// Largest θ first: the eigenvalues just above σ (block Krylov–Schur).
    LargestAlgebraic,
}

/// Stewart's Krylov–Schur thick restart: when the basis is full and the `wanted` Ritz pairs have
/// not converged, the best Ritz vectors (in [`RitzOrder`]) are kept as the new basis.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct ThickRestart {
    /// Which end of the spectrum is wanted.
    pub order: RitzOrder,
    /// Ritz pairs wanted.
    pub wanted: usize,
    /// Basis size m at which the search restarts.
    pub max_dim: usize,
}

impl ThickRestart {
    /// Indices of θ ranked best first (a stable sort: ties keep their index order).
    pub(crate) fn rank(&self, theta: &[f64]) -> Vec<usize> {
        let mut order: Vec<usize> = (0..theta.len()).collect();
        match self.order {
            RitzOrder::LargestMagnitude => order.sort_by(|&a, &b| theta[b].abs().total_cmp(&theta[a].abs())),
            RitzOrder::LargestAlgebraic => order.sort_by(|&a, &b| theta[b].total_cmp(&theta[a]).then(a.cmp(&b))),
        }
        order
    }

    /// Ritz vectors kept at a restart of a basis of `len` ≥ 2 columns: the wanted ones plus half of
    /// the rest of the m − wanted, at most len − 1 (the next basis vector must fit) and at least
    /// min(wanted, len − 1).
    pub(crate) fn keep(&self, len: usize) -> usize {
        let (k, m) = (self.wanted, self.max_dim);
        (k + (m - k) / 2).min(len - 1).max(k.min(len - 1))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The tridiagonal matrix tridiag(−1, 2, −1) of order 12: eigenvalues 2 − 2 cos(jπ/13)
    /// exactly (rounding of a 12 × 12 eigensolve: 1e-14); with and without vectors the values
    /// agree, and T u = λ u for every pair.
    #[test]
    fn small_symmetric_eigen_matches_exact_tridiagonal() {
        let m = 12;
        let mut t = Mat::<f64>::zeros(m, m);
        for i in 0..m {
            t[(i, i)] = 2.0;
            if i + 1 < m {
                t[(i, i + 1)] = -1.0;
                t[(i + 1, i)] = -1.0;
            }
        }
        let (values, u) = symmetric_eigen(t.as_ref()).unwrap();
        let only = symmetric_eigenvalues(t.as_ref()).unwrap();
        for (j, (&v, &w)) in values.iter().zip(&only).enumerate() {
            let exact = 2.0 - 2.0 * ((j + 1) as f64 * std::f64::consts::PI / (m + 1) as f64).cos();
            assert!((v - exact).abs() < 1e-14 && (w - exact).abs() < 1e-14, "{j}: {v}, {w} vs {exact}");
            for r in 0..m {
                let tu: f64 = (0..m).map(|c| t[(r, c)] * u[(c, j)]).sum();
                assert!((tu - v * u[(r, j)]).abs() < 1e-14);
            }
        }
    }

    /// Ranking: by |θ| or by θ, ties in index order; the kept count follows the rule of
    /// [`ThickRestart::keep`] (wanted 4 of m = 20: 4 + 8 = 12; a full basis never keeps all).
    #[test]
    fn restart_policy_ranks_and_keeps() {
        let theta = [0.5, -3.0, 2.0, 2.0, -0.1];
        let by = |order| ThickRestart { order, wanted: 2, max_dim: 5 }.rank(&theta);
        assert_eq!(by(RitzOrder::LargestMagnitude), vec![1, 2, 3, 0, 4]);
        assert_eq!(by(RitzOrder::LargestAlgebraic), vec![2, 3, 0, 4, 1]);
        let policy = ThickRestart { order: RitzOrder::LargestAlgebraic, wanted: 4, max_dim: 20 };
        assert_eq!(policy.keep(20), 12);
        assert_eq!(policy.keep(9), 8);
        assert_eq!(ThickRestart { order: RitzOrder::LargestMagnitude, wanted: 5, max_dim: 5 }.keep(5), 4);
    }

    /// The start vector is the xorshift64 stream (13, 7, 17) scaled to [−½, ½): its first state
    /// from seed 1 is 1 ^ 1 << 13 = 8193, then 8193 ^ 8193 >> 7 = 8257, then 8257 ^ 8257 << 17.
    #[test]
    fn start_vector_is_xorshift64() {
        let mut s: u64 = 1;
        s ^= s << 13;
        assert_eq!(s, 8193);
        s ^= s >> 7;
        assert_eq!(s, 8257);
        s ^= s << 17;
        let v = start_vector(3, 0);
        assert_eq!(v[0], (s >> 11) as f64 / (1u64 << 53) as f64 - 0.5);
        assert!(v.iter().all(|x| (-0.5..0.5).contains(x)));
        assert_eq!(dot(&[1.0, 2.0, 3.0], &[4.0, 5.0, 6.0]), 32.0);
    }
}
