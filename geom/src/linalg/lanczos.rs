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
//! (σ below the spectrum), else by sparse LU with partial pivoting.

use faer::diag::Diag;
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::evd::{self_adjoint_evd, self_adjoint_evd_scratch, ComputeEigenvectors};
use faer::{Mat, Par};

use super::{EigenPairs, ShiftedFactor, SparseMatrix};
use crate::error::{GeomError, Result};
use crate::operators::Triplet;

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

/// Dot product in fixed summation order.
fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// All eigenpairs of a small symmetric matrix, ascending.
fn small_symmetric_eigen(t: &Mat<f64>) -> Result<(Vec<f64>, Mat<f64>)> {
    let m = t.nrows();
    let par = Par::Seq;
    let mut s = Diag::<f64>::zeros(m);
    let mut u = Mat::<f64>::zeros(m, m);
    let mut buf = MemBuffer::new(self_adjoint_evd_scratch::<f64>(m, ComputeEigenvectors::Yes, par, Default::default()));
    self_adjoint_evd(t.as_ref(), s.as_mut(), Some(u.as_mut()), par, MemStack::new(&mut buf), Default::default())
        .map_err(|e| GeomError::LinearAlgebra(format!("projected eigenproblem: {e:?}")))?;
    Ok(((0..m).map(|i| s[i]).collect(), u))
}

/// The Krylov basis with the S-images of its vectors (so S inner products cost one dot).
struct Basis {
    v: Vec<Vec<f64>>,
    sv: Vec<Vec<f64>>,
}

/// Removes the S-components of `w` along the locked (converged, S-orthonormal) vectors, twice.
fn deflate(w: &mut [f64], locked: &[(f64, Vec<f64>, Vec<f64>)]) {
    for _pass in 0..2 {
        for (_, v, sv) in locked {
            let c = dot(w, sv);
            w.iter_mut().zip(v).for_each(|(x, y)| *x -= c * y);
        }
    }
}

impl Basis {
    /// Orthogonalizes `w` against the basis twice (DGKS), returning the coefficients.
    fn orthogonalize(&self, w: &mut [f64]) -> Vec<f64> {
        let mut coef = vec![0.0; self.v.len()];
        for _pass in 0..2 {
            for (i, (v, sv)) in self.v.iter().zip(&self.sv).enumerate() {
                let c = dot(w, sv);
                coef[i] += c;
                w.iter_mut().zip(v).for_each(|(x, y)| *x -= c * y);
            }
        }
        coef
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
    let s_mat = SparseMatrix::from_triplets(n, s)?;
    let shifted: Vec<Triplet> = q.iter().copied().chain(s.iter().map(|&(i, j, v)| (i, j, -sigma * v))).collect();
    let lu = ShiftedFactor::factor(&SparseMatrix::from_triplets(n, &shifted)?)?;
    let apply = |sx: &[f64]| -> Vec<f64> {
        let mut y = sx.to_vec();
        lu.solve_in_place(&mut y);
        y
    };
    let s_mul = |x: &[f64]| -> Vec<f64> {
        let mut y = vec![0.0; n];
        s_mat.mul_vec(x, &mut y);
        y
    };
    // Locked pairs (θ, x, S x), θ = 1/(λ − σ).
    let mut locked: Vec<(f64, Vec<f64>, Vec<f64>)> = Vec::new();
    for pass in 0..options.max_passes.max(1) {
        let free = n - locked.len();
        let want = if pass == 0 { k } else { k.min(2) }.min(free);
        if want == 0 {
            break;
        }
        let dim = if options.max_dim == 0 { (2 * k + 20).max(3 * k) } else { options.max_dim.max(k + 2) };
        let run = krylov_schur(&apply, &s_mul, n, &locked, want, dim, options, options.seed.wrapping_add(pass as u64));
        // A later (verification) pass that cannot converge leaves the first pass' converged pairs
        // as the answer; only the first pass must converge.
        let found = match run {
            Ok(found) => found,
            Err(e) if pass == 0 => return Err(e),
            Err(_) => break,
        };
        // Current k-th largest |θ| among the locked ones (the acceptance radius).
        let mut mags: Vec<f64> = locked.iter().map(|p| p.0.abs()).collect();
        mags.sort_by(|a, b| b.total_cmp(a));
        let radius = if mags.len() >= k { mags[k - 1] } else { 0.0 };
        let mut added = false;
        for (theta, x) in found {
            if pass == 0 || theta.abs() > radius * (1.0 + 1e-12) {
                let sx = s_mul(&x);
                locked.push((theta, x, sx));
                added = true;
            }
        }
        if !added {
            break;
        }
    }
    locked.sort_by(|a, b| b.0.abs().total_cmp(&a.0.abs()));
    locked.truncate(k);
    let mut pairs: Vec<(f64, Vec<f64>)> = locked.into_iter().map(|(t, x, _)| (sigma + 1.0 / t, x)).collect();
    pairs.sort_by(|a, b| a.0.total_cmp(&b.0));
    Ok(EigenPairs { values: pairs.iter().map(|p| p.0).collect(), vectors: pairs.into_iter().map(|p| p.1).collect() })
}

/// One Krylov–Schur run (Krylov dimension `dim`) in the S-complement of `locked`: the `k` Ritz
/// pairs (θ, x) of largest |θ|.
fn krylov_schur(
    apply: &dyn Fn(&[f64]) -> Vec<f64>,
    s_mul: &dyn Fn(&[f64]) -> Vec<f64>,
    n: usize,
    locked: &[(f64, Vec<f64>, Vec<f64>)],
    k: usize,
    dim: usize,
    options: &LanczosOptions,
    seed: u64,
) -> Result<Vec<(f64, Vec<f64>)>> {
    let free = n - locked.len();
    let m = dim.max(k + 2).min(free);
    let k = k.min(m);
    if m < 2 {
        return Ok(Vec::new());
    }
    let keep = (k + (m - k) / 2).min(m - 1).max(k.min(m - 1));
    // Deterministic start vector (xorshift), S-normalized.
    let mut state = seed | 1;
    let mut v0: Vec<f64> = (0..n)
        .map(|_| {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        })
        .collect();
    deflate(&mut v0, locked);
    let sv0 = s_mul(&v0);
    let norm = dot(&v0, &sv0).sqrt();
    v0.iter_mut().for_each(|x| *x /= norm);
    let mut basis = Basis { v: vec![v0], sv: vec![sv0.iter().map(|x| x / norm).collect()] };
    // Projected matrix T (symmetric), stored dense m × m.
    let mut t = Mat::<f64>::zeros(m, m);

    for _restart in 0..=options.max_restarts {
        // Extend the basis to m + 1 vectors; `basis.v.len() - 1` is the next column to compute.
        let mut beta = 0.0;
        while basis.v.len() <= m {
            let j = basis.v.len() - 1;
            let mut w = apply(&basis.sv[j]);
            deflate(&mut w, locked);
            let coef = basis.orthogonalize(&mut w);
            for (i, &c) in coef.iter().enumerate().take(m) {
                if i <= j {
                    t[(i, j)] = c;
                    t[(j, i)] = c;
                }
            }
            let sw = s_mul(&w);
            beta = dot(&w, &sw).max(0.0).sqrt();
            if beta == 0.0 || !beta.is_finite() {
                return Err(GeomError::NotConverged {
                    method: "shift-invert Lanczos",
                    detail: format!("Krylov space became invariant at dimension {} (β = {beta})", j + 1),
                });
            }
            basis.v.push(w.iter().map(|x| x / beta).collect());
            basis.sv.push(sw.iter().map(|x| x / beta).collect());
        }
        let (theta, y) = small_symmetric_eigen(&t)?;
        // Ritz values ordered by |θ| descending (nearest σ first).
        let mut order: Vec<usize> = (0..m).collect();
        order.sort_by(|&a, &b| theta[b].abs().total_cmp(&theta[a].abs()));
        let residual = |i: usize| (beta * y[(m - 1, i)]).abs();
        let converged = order[..k].iter().all(|&i| residual(i) <= options.tolerance * theta[i].abs());
        let chosen: Vec<usize> = if converged { order[..k].to_vec() } else { order[..keep].to_vec() };
        // New basis vectors V y_i (and their S-images).
        let combine = |vecs: &Vec<Vec<f64>>, i: usize| -> Vec<f64> {
            let mut out = vec![0.0; n];
            for (r, v) in vecs.iter().take(m).enumerate() {
                let c = y[(r, i)];
                out.iter_mut().zip(v).for_each(|(o, x)| *o += c * x);
            }
            out
        };
        let ritz: Vec<Vec<f64>> = chosen.iter().map(|&i| combine(&basis.v, i)).collect();
        if converged {
            return Ok(chosen.iter().zip(ritz).map(|(&i, x)| (theta[i], x)).collect());
        }
        let ritz_s: Vec<Vec<f64>> = chosen.iter().map(|&i| combine(&basis.sv, i)).collect();
        let last = basis.v.pop().expect("basis has m + 1 vectors");
        let last_s = basis.sv.pop().expect("basis has m + 1 vectors");
        basis = Basis { v: ritz, sv: ritz_s };
        basis.v.push(last);
        basis.sv.push(last_s);
        t = Mat::<f64>::zeros(m, m);
        let p = chosen.len();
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
    }
}
