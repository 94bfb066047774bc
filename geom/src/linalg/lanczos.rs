//! Eigenpairs of Q x = λ S x nearest a shift σ by shift-invert Krylov–Schur (thick-restart)
//! Lanczos.
//!
//! The operator A = (Q − σS)⁻¹ S is self-adjoint in the S inner product ⟨x, y⟩_S = xᵀ S y, and
//! A x = ν x ⇔ Q x = (σ + 1/ν) S x, so the eigenvalues λ nearest σ are those of largest |ν|.
//! Lanczos builds an S-orthonormal Krylov basis V (twice-iterated Gram–Schmidt against the whole
//! basis) with A V_m = V_m T_m + β v_{m+1} e_mᵀ; the Ritz pairs (θ, V y) of T_m have residual
//! ‖A V y − θ V y‖_S = |β y_m|. On restart the `keep` best Ritz vectors and v_{m+1} become the new
//! basis, T becoming diag(θ) bordered by β y_m (Stewart's Krylov–Schur), and the iteration
//! continues from v_{m+1}. (Q − σS) is factored once: by sparse Cholesky when it is positive definite
//! (σ below the spectrum), else by sparse LU with partial pivoting. The restart, the projected
//! eigensolve and the start vector are the shared Krylov core's (`super::krylov`), ranked by |θ|.

use faer::linalg::matmul::matmul;
use faer::{Accum, Mat, MatMut, MatRef, Par};

use super::krylov::{dot, start_vector, symmetric_eigen, RitzOrder, ThickRestart};
use super::Triplet;
use super::{EigenPairs, ShiftedFactor, SparseMatrix};
use crate::error::{GeomError, Result};

/// Controls of [`shift_invert_eigen`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LanczosOptions {
    /// Krylov dimension m before a restart (0: max(2k + 20, 3k), capped at n).
    pub max_dim: usize,
    /// Relative residual tolerance: |β y_m| ≤ tol·|θ|.
    pub tolerance: f64,
    /// Maximum number of restarts.
    pub max_restarts: usize,
    /// Seed of the deterministic start vector.
    pub seed: u64,
    /// Maximum number of locking passes (≥ 1; see [`shift_invert_eigen`]).
    pub max_passes: usize,
}

impl Default for LanczosOptions {
    fn default() -> Self {
        LanczosOptions { max_dim: 0, tolerance: 1e-12, max_restarts: 300, seed: 0x9E37_79B9_7F4A_7C15, max_passes: 8 }
    }
}

/// S-orthonormal vectors stored as the first `len` columns of an n × capacity matrix, so that
/// projections are matrix–vector products (faer, sequential).
struct Columns {
    mat: Mat<f64>,
    len: usize,
}

impl Columns {
    fn new(n: usize, capacity: usize) -> Self {
        Columns { mat: Mat::zeros(n, capacity.max(1)), len: 0 }
    }
    fn push(&mut self, x: &[f64]) {
        if self.len == self.mat.ncols() {
            let mut grown = Mat::<f64>::zeros(self.mat.nrows(), 2 * self.mat.ncols());
            grown.subcols_mut(0, self.len).copy_from(self.mat.subcols(0, self.len));
            self.mat = grown;
        }
        for (i, &v) in x.iter().enumerate() {
            self.mat[(i, self.len)] = v;
        }
        self.len += 1;
    }
    fn col(&self, j: usize) -> Vec<f64> {
        (0..self.mat.nrows()).map(|i| self.mat[(i, j)]).collect()
    }
    /// Removes the S-components of `w` along the columns, twice (DGKS); `s_mul` gives S·w.
    /// Returns the accumulated coefficients.
    fn orthogonalize(&self, w: &mut [f64], s_mul: &dyn Fn(&[f64]) -> Vec<f64>) -> Vec<f64> {
        let n = w.len();
        let mut total = vec![0.0; self.len];
        if self.len == 0 {
            return total;
        }
        let basis = self.mat.subcols(0, self.len);
        for _pass in 0..2 {
            let sw = s_mul(w);
            let mut c = Mat::<f64>::zeros(self.len, 1);
            matmul(
                c.as_mut(),
                Accum::Replace,
                basis.transpose(),
                MatRef::from_column_major_slice(&sw, n, 1),
                1.0,
                Par::Seq,
            );
            matmul(MatMut::from_column_major_slice_mut(w, n, 1), Accum::Add, basis, c.as_ref(), -1.0, Par::Seq);
            for (t, i) in total.iter_mut().zip(0..self.len) {
                *t += c[(i, 0)];
            }
        }
        total
    }
}

/// The `k` eigenpairs of Q x = λ S x nearest `sigma` (Q symmetric, S SPD, both n × n), sorted by
/// increasing λ, with S-orthonormal vectors. σ must not be an eigenvalue.
///
/// A single Krylov sequence sees only one vector of each eigenspace, so a multiple eigenvalue can
/// be missed. After the first run the converged vectors are locked (deflated in the S inner
/// product) and the search is repeated from a new start vector in their S-complement; new pairs
/// nearer σ than the current k-th are merged in, until a pass finds none (at most
/// `options.max_passes` passes; a verification pass that does not converge ends the search).
///
/// When σ lies below the whole spectrum (Q − σS positive definite: its LLᵀ succeeds), the k
/// nearest are the k lowest above σ, and they are found instead by block Krylov–Schur (block 4,
/// so every copy of a double eigenvalue; one multi-column solve per step, no verification
/// passes) to the same relative residual `options.tolerance` — on the 26 544-unknown full
/// catenoid operator (112 × 81, λ₀ only) 1.2 s instead of 60 s. For a σ inside the spectrum
/// that LLᵀ attempt fails (at the first non-positive pivot) and is paid on top of the Lanczos
/// path's own factorization.
pub fn shift_invert_eigen(
    q: &[Triplet],
    s: &[Triplet],
    n: usize,
    sigma: f64,
    k: usize,
    options: &LanczosOptions,
) -> Result<EigenPairs> {
    if k == 0 || k > n {
        return Err(GeomError::InvalidParameter {
            name: "k",
            value: k.to_string(),
            reason: format!("must be in 1..={n} (the problem size)"),
        });
    }
    if !sigma.is_finite() {
        return Err(GeomError::InvalidParameter {
            name: "sigma",
            value: sigma.to_string(),
            reason: "must be finite".into(),
        });
    }
    if let Some(pairs) =
        super::spectrum_slicing::lowest_eigenpairs_below_spectrum(q, s, n, sigma, k, options.tolerance)?
    {
        return Ok(pairs);
    }
    let s_mat = SparseMatrix::from_triplets(n, s)?;
    let shifted: Vec<Triplet> = q.iter().copied().chain(s.iter().map(|&(i, j, v)| (i, j, -sigma * v))).collect();
    let factor = ShiftedFactor::factor(&SparseMatrix::from_triplets(n, &shifted)?)?;
    drop(shifted);
    let s_mul = |x: &[f64]| -> Vec<f64> {
        let mut y = vec![0.0; n];
        s_mat.mul_vec(x, &mut y);
        y
    };
    let apply = |x: &[f64]| -> Vec<f64> {
        let mut y = s_mul(x);
        factor.solve_in_place(&mut y);
        y
    };
    let dim = if options.max_dim == 0 { (2 * k + 20).max(3 * k) } else { options.max_dim.max(k + 2) };
    let mut locked = Columns::new(n, k + 8);
    let mut locked_theta: Vec<f64> = Vec::new();
    for pass in 0..options.max_passes.max(1) {
        let want = if pass == 0 { k } else { k.min(2) }.min(n - locked.len);
        if want == 0 {
            break;
        }
        let seed = options.seed.wrapping_add(pass as u64);
        let found = match krylov_schur(&apply, &s_mul, n, &locked, want, dim, options, seed) {
            Ok(found) => found,
            // Only the first pass must converge; a verification pass that cannot leaves the answer.
            Err(e) if pass == 0 => return Err(e),
            Err(_) => break,
        };
        let mut mags: Vec<f64> = locked_theta.iter().map(|t| t.abs()).collect();
        mags.sort_by(|a, b| b.total_cmp(a));
        let radius = if mags.len() >= k { mags[k - 1] } else { 0.0 };
        let mut added = false;
        for (theta, x) in found {
            if pass == 0 || theta.abs() > radius * (1.0 + 1e-12) {
                locked.push(&x);
                locked_theta.push(theta);
                added = true;
            }
        }
        if !added {
            break;
        }
    }
    let mut order: Vec<usize> = (0..locked_theta.len()).collect();
    order.sort_by(|&a, &b| locked_theta[b].abs().total_cmp(&locked_theta[a].abs()));
    order.truncate(k);
    let mut pairs: Vec<(f64, Vec<f64>)> =
        order.iter().map(|&i| (sigma + 1.0 / locked_theta[i], locked.col(i))).collect();
    pairs.sort_by(|a, b| a.0.total_cmp(&b.0));
    Ok(EigenPairs { values: pairs.iter().map(|p| p.0).collect(), vectors: pairs.into_iter().map(|p| p.1).collect() })
}

/// One Krylov–Schur run (Krylov dimension `dim`) in the S-complement of `locked`: the `k` Ritz
/// pairs (θ, x) of largest |θ|.
#[allow(clippy::too_many_arguments)]
fn krylov_schur(
    apply: &dyn Fn(&[f64]) -> Vec<f64>,
    s_mul: &dyn Fn(&[f64]) -> Vec<f64>,
    n: usize,
    locked: &Columns,
    k: usize,
    dim: usize,
    options: &LanczosOptions,
    seed: u64,
) -> Result<Vec<(f64, Vec<f64>)>> {
    let free = n - locked.len;
    let m = dim.max(k + 2).min(free);
    let k = k.min(m);
    if m < 2 {
        return Ok(Vec::new());
    }
    let restart = ThickRestart { order: RitzOrder::LargestMagnitude, wanted: k, max_dim: m };
    let keep = restart.keep(m);
    let s_norm = |x: &[f64]| -> f64 { dot(x, &s_mul(x)).max(0.0).sqrt() };

    // Deterministic start vector, deflated and S-normalized.
    let mut v0 = start_vector(n, seed);
    locked.orthogonalize(&mut v0, s_mul);
    let norm = s_norm(&v0);
    v0.iter_mut().for_each(|x| *x /= norm);
    let mut basis = Columns::new(n, m + 1);
    basis.push(&v0);
    // Projected matrix T (symmetric), dense m × m.
    let mut t = Mat::<f64>::zeros(m, m);

    for _restart in 0..=options.max_restarts {
        let mut beta = 0.0;
        while basis.len <= m {
            let j = basis.len - 1;
            let mut w = apply(&basis.col(j));
            locked.orthogonalize(&mut w, s_mul);
            let coef = basis.orthogonalize(&mut w, s_mul);
            for (i, &c) in coef.iter().enumerate().take(j + 1) {
                t[(i, j)] = c;
                t[(j, i)] = c;
            }
            beta = s_norm(&w);
            if beta == 0.0 || !beta.is_finite() {
                return Err(GeomError::NotConverged {
                    method: "shift-invert Lanczos",
                    detail: format!("Krylov space became invariant at dimension {} (β = {beta})", j + 1),
                });
            }
            w.iter_mut().for_each(|x| *x /= beta);
            basis.push(&w);
        }
        let (theta, y) = symmetric_eigen(t.as_ref())?;
        let order = restart.rank(&theta);
        let residual = |i: usize| (beta * y[(m - 1, i)]).abs();
        let converged = order[..k].iter().all(|&i| residual(i) <= options.tolerance * theta[i].abs());
        let chosen: Vec<usize> = if converged { order[..k].to_vec() } else { order[..keep].to_vec() };
        // Ritz vectors V_m Y[:, chosen] in one matrix product.
        let mut ys = Mat::<f64>::zeros(m, chosen.len());
        for (c, &i) in chosen.iter().enumerate() {
            for r in 0..m {
                ys[(r, c)] = y[(r, i)];
            }
        }
        let mut ritz = Mat::<f64>::zeros(n, chosen.len());
        matmul(ritz.as_mut(), Accum::Replace, basis.mat.subcols(0, m), ys.as_ref(), 1.0, Par::Seq);
        if converged {
            return Ok(chosen
                .iter()
                .enumerate()
                .map(|(c, &i)| (theta[i], (0..n).map(|r| ritz[(r, c)]).collect()))
                .collect());
        }
        let p = chosen.len();
        let last = basis.col(m);
        basis.mat.subcols_mut(0, p).copy_from(ritz.as_ref());
        basis.len = p;
        basis.push(&last);
        t = Mat::<f64>::zeros(m, m);
        for (a, &i) in chosen.iter().enumerate() {
            t[(a, a)] = theta[i];
            t[(a, p)] = beta * y[(m - 1, i)];
            t[(p, a)] = beta * y[(m - 1, i)];
        }
    }
    Err(GeomError::NotConverged {
        method: "shift-invert Lanczos",
        detail: format!("{k} eigenpairs after {} restarts (Krylov dimension {m})", options.max_restarts),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::linalg::{dense_from_triplets, generalized_eigen_dense};

    /// 1D P1 stiffness/mass pencil on [0, π] with n interior nodes (h = π/(n+1)): the exact
    /// discrete eigenvalues are (6/h²)(1 − cos jh)/(2 + cos jh). The 8 nearest σ = 10 must match
    /// them (and the dense solver) to 1e-10 relative.
    #[test]
    fn matches_exact_p1_pencil_and_dense() {
        let n = 300;
        let h = std::f64::consts::PI / (n + 1) as f64;
        let mut q = Vec::new();
        let mut s = Vec::new();
        for i in 0..n {
            q.push((i, i, 2.0 / h));
            s.push((i, i, 4.0 * h / 6.0));
            if i + 1 < n {
                q.extend([(i, i + 1, -1.0 / h), (i + 1, i, -1.0 / h)]);
                s.extend([(i, i + 1, h / 6.0), (i + 1, i, h / 6.0)]);
            }
        }
        let sigma = 10.0;
        let e = shift_invert_eigen(&q, &s, n, sigma, 8, &LanczosOptions::default()).unwrap();
        let mut exact: Vec<f64> =
            (1..=n).map(|j| 6.0 / (h * h) * (1.0 - (j as f64 * h).cos()) / (2.0 + (j as f64 * h).cos())).collect();
        exact.sort_by(|a, b| (a - sigma).abs().total_cmp(&(b - sigma).abs()));
        let mut nearest = exact[..8].to_vec();
        nearest.sort_by(f64::total_cmp);
        let dense = generalized_eigen_dense(&dense_from_triplets(n, &q), &dense_from_triplets(n, &s)).unwrap();
        for (a, b) in e.values.iter().zip(&nearest) {
            assert!((a - b).abs() < 1e-10 * b.abs(), "{a} vs {b}");
            let d = dense.values.iter().copied().min_by(|x, y| (x - a).abs().total_cmp(&(y - a).abs())).unwrap();
            assert!((a - d).abs() < 1e-10 * d.abs());
        }
        // σ below the spectrum (Q − σS positive definite): the block Krylov–Schur path. The 8
        // nearest are then the 8 lowest, to 1e-10 relative, with S-orthonormal vectors (1e-12).
        let below = shift_invert_eigen(&q, &s, n, -1.0, 8, &LanczosOptions::default()).unwrap();
        exact.sort_by(f64::total_cmp);
        assert_eq!(below.values.len(), 8);
        for (a, b) in below.values.iter().zip(&exact) {
            assert!((a - b).abs() < 1e-10 * b.abs(), "below the spectrum: {a} vs {b}");
        }
        let s_mat = SparseMatrix::from_triplets(n, &s).unwrap();
        let mut sx = vec![0.0; n];
        for (i, x) in below.vectors.iter().enumerate() {
            s_mat.mul_vec(x, &mut sx);
            for (j, y) in below.vectors.iter().enumerate() {
                let g = dot(y, &sx);
                assert!((g - f64::from(u8::from(i == j))).abs() < 1e-12, "⟨x{i}, x{j}⟩_S = {g}");
            }
        }
    }
}
