//! Block Krylov–Schur (thick-restart block Lanczos) for the algebraically largest eigenvalues ν of
//! an operator B that is self-adjoint in the S inner product ⟨x, y⟩_S = xᵀ S y — here the
//! shift-invert operator B = (Q − σS)⁻¹ S, whose largest ν = 1/(λ − σ) are the eigenvalues λ of
//! Q x = λ S x just above σ (thesis Def. 159).
//!
//! The basis V (S-orthonormal, p columns added per step) satisfies the Krylov–Schur relation
//! B V = V H + W E with H = Vᵀ S B V symmetric, W the next S-orthonormal block and E its p × len
//! coupling. A step computes X = B V_last for the whole last block at once (one multi-right-hand-side
//! solve), removes its S-components along V twice (block classical Gram–Schmidt, matrix products),
//! and S-orthonormalizes it by modified Gram–Schmidt into W R (a rank-deficient column is replaced
//! by a random one, with a zero column in R). When V is full, the Ritz pairs (θ, V y) of H have
//! residual ‖B V y − θ V y‖_S = ‖E y‖₂ exactly; the kept Ritz vectors become the new V, H = diag θ
//! and E ← E Y (Stewart's Krylov–Schur restart). A block of p ≥ the multiplicity finds every copy
//! of a multiple eigenvalue (a single vector sequence only sees one vector per eigenspace).
//!
//! Every Ritz value θ with residual ρ has an eigenvalue of B in [θ − ρ, θ + ρ] (B is S-self-adjoint).

use faer::diag::Diag;
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::evd::{self_adjoint_evd, self_adjoint_evd_scratch, ComputeEigenvectors};
use faer::linalg::matmul::matmul;
use faer::{Accum, Mat, MatMut, MatRef, Par};

use super::inertia::deterministic_vector;
use crate::error::{GeomError, Result};

/// Controls of the block Krylov–Schur iteration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BlockKrylovOptions {
    /// Block size p (≥ the largest multiplicity expected; the catenoid's m ≥ 1 modes are double).
    pub block: usize,
    /// Basis size before a restart (0: max(2·want + 4p, want + 40), a multiple of p).
    pub max_dim: usize,
    /// Convergence: ‖E y‖ ≤ tolerance · |θ|.
    pub tolerance: f64,
    /// Maximum number of restarts.
    pub max_restarts: usize,
    /// Seed of the deterministic start block.
    pub seed: u64,
}

impl Default for BlockKrylovOptions {
    fn default() -> Self {
        BlockKrylovOptions { block: 2, max_dim: 0, tolerance: 1e-11, max_restarts: 200, seed: 0x2545_F491_4F6C_DD1D }
    }
}

/// Converged Ritz pairs of B, ν descending.
#[derive(Debug, Clone)]
pub(crate) struct RitzPairs {
    /// Ritz values θ (descending).
    pub nu: Vec<f64>,
    /// Residuals ‖B x − θ x‖_S.
    pub residual: Vec<f64>,
    /// S-orthonormal Ritz vectors, column-major n × len.
    pub vectors: Vec<f64>,
}

/// The operator: `apply(x, y)` sets the block y = B x and `s_mul(x, y)` the block y = S x (both
/// column-major with columns of length n).
pub(crate) struct SelfAdjointOperator<'a> {
    pub n: usize,
    pub apply: &'a dyn Fn(&[f64], &mut [f64]),
    pub s_mul: &'a dyn Fn(&[f64], &mut [f64]),
}

/// The `want` algebraically largest eigenpairs of B, all converged.
pub(crate) fn largest_eigenpairs(
    op: &SelfAdjointOperator,
    want: usize,
    options: &BlockKrylovOptions,
) -> Result<RitzPairs> {
    let n = op.n;
    let p = options.block.max(1);
    let auto = (2 * want + 4 * p).max(want + 40);
    let requested = if options.max_dim == 0 { auto } else { options.max_dim };
    let m = (requested.div_ceil(p) * p).min((n / p).saturating_sub(1) * p);
    if want == 0 || m < want + p {
        return Err(GeomError::InvalidParameter {
            name: "want",
            value: want.to_string(),
            reason: format!("block Krylov–Schur with block {p} needs n = {n} ≫ want; use the dense solver"),
        });
    }
    let mut basis = Basis { n, v: vec![0.0; n * m], len: 0 };
    let mut h = Mat::<f64>::zeros(m, m);
    // Pending block W and its coupling E (p × len).
    let mut w = deterministic_vector(n * p, options.seed);
    let mut r = Mat::<f64>::zeros(p, p);
    basis.orthonormalize_block(&mut w, &mut r, op, options.seed);
    let mut e = Mat::<f64>::zeros(p, m);
    let mut x = vec![0.0; n * p];
    for _restart in 0..=options.max_restarts {
        while basis.len + p <= m {
            let last = basis.len;
            basis.v[n * last..n * (last + p)].copy_from_slice(&w);
            for i in 0..p {
                for j in 0..last {
                    h[(last + i, j)] = e[(i, j)];
                    h[(j, last + i)] = e[(i, j)];
                }
            }
            basis.len += p;
            (op.apply)(&basis.v[n * last..n * (last + p)], &mut x);
            let c = basis.orthogonalize_block(&mut x, op);
            for i in 0..basis.len {
                for j in 0..p {
                    h[(i, last + j)] = c[(i, j)];
                    if i < last {
                        h[(last + j, i)] = c[(i, j)];
                    }
                }
            }
            // Symmetrize the diagonal block (C's own block is symmetric only to rounding).
            for i in 0..p {
                for j in 0..i {
                    let avg = 0.5 * (h[(last + i, last + j)] + h[(last + j, last + i)]);
                    h[(last + i, last + j)] = avg;
                    h[(last + j, last + i)] = avg;
                }
            }
            basis.orthonormalize_block(&mut x, &mut r, op, options.seed.wrapping_add(basis.len as u64));
            std::mem::swap(&mut w, &mut x);
            e.fill(0.0);
            for i in 0..p {
                for j in 0..p {
                    e[(i, last + j)] = r[(i, j)];
                }
            }
            // Early exit: a Rayleigh–Ritz check after every block (len × len, cheap next to a solve).
            if basis.len >= want + p && rayleigh_ritz(&h, &e, basis.len, want, options.tolerance)?.converged {
                break;
            }
        }
        let len = basis.len;
        let RayleighRitz { theta, y, order, residuals, ey, converged } =
            rayleigh_ritz(&h, &e, len, want, options.tolerance)?;
        let residual = |i: usize| residuals[i];
        let keep = if converged { want } else { (want + (m - want) / 2).min(len - 1).max(want) };
        let chosen = &order[..keep];
        let mut ys = Mat::<f64>::zeros(len, keep);
        for (c, &i) in chosen.iter().enumerate() {
            ys.col_mut(c).copy_from(y.col(i));
        }
        let ritz = basis.times(&ys);
        if converged {
            return Ok(RitzPairs {
                nu: chosen.iter().map(|&i| theta[i]).collect(),
                residual: chosen.iter().map(|&i| residual(i)).collect(),
                vectors: ritz,
            });
        }
        basis.v[..n * keep].copy_from_slice(&ritz);
        basis.len = keep;
        h.fill(0.0);
        let mut e_new = Mat::<f64>::zeros(p, m);
        for (c, &i) in chosen.iter().enumerate() {
            h[(c, c)] = theta[i];
            for r in 0..p {
                e_new[(r, c)] = ey[(r, i)];
            }
        }
        e = e_new;
    }
    Err(GeomError::NotConverged {
        method: "block Krylov–Schur",
        detail: format!("{want} eigenpairs after {} restarts (basis {m}, block {p})", options.max_restarts),
    })
}

/// Ritz pairs of the first `len` columns: θ, Y, the order by descending θ, residuals ‖E y‖.
struct RayleighRitz {
    theta: Vec<f64>,
    y: Mat<f64>,
    order: Vec<usize>,
    residuals: Vec<f64>,
    /// E Y: the coupling of the Ritz vectors to the next block.
    ey: Mat<f64>,
    converged: bool,
}

fn rayleigh_ritz(h: &Mat<f64>, e: &Mat<f64>, len: usize, want: usize, tolerance: f64) -> Result<RayleighRitz> {
    let p = e.nrows();
    let (theta, y) = symmetric_eigen(h.as_ref().submatrix(0, 0, len, len))?;
    // Descending θ (ties by index, deterministic).
    let mut order: Vec<usize> = (0..len).collect();
    order.sort_by(|&a, &b| theta[b].total_cmp(&theta[a]).then(a.cmp(&b)));
    let mut ey = Mat::<f64>::zeros(p, len);
    matmul(ey.as_mut(), Accum::Replace, e.as_ref().subcols(0, len), y.as_ref(), 1.0, Par::Seq);
    let residuals: Vec<f64> = (0..len).map(|i| (0..p).map(|r| ey[(r, i)] * ey[(r, i)]).sum::<f64>().sqrt()).collect();
    let converged = order[..want.min(len)].iter().all(|&i| residuals[i] <= tolerance * theta[i].abs());
    Ok(RayleighRitz { theta, y, order, residuals, ey, converged })
}

/// The first `len` columns of `v` (n × capacity, column-major) are S-orthonormal.
struct Basis {
    n: usize,
    v: Vec<f64>,
    len: usize,
}

impl Basis {
    fn view(&self) -> MatRef<'_, f64> {
        MatRef::from_column_major_slice(&self.v[..self.n * self.len], self.n, self.len)
    }

    /// V Y as a column-major n × ncols(Y) block.
    fn times(&self, y: &Mat<f64>) -> Vec<f64> {
        let mut out = vec![0.0; self.n * y.ncols()];
        let out_mat = MatMut::from_column_major_slice_mut(&mut out, self.n, y.ncols());
        matmul(out_mat, Accum::Replace, self.view(), y.as_ref(), 1.0, Par::Seq);
        out
    }

    /// X ← X − V C twice with C = Vᵀ S X (block classical Gram–Schmidt); returns the summed C.
    fn orthogonalize_block(&self, x: &mut [f64], op: &SelfAdjointOperator) -> Mat<f64> {
        let (n, k) = (self.n, x.len() / self.n);
        let mut total = Mat::<f64>::zeros(self.len, k);
        let mut sx = vec![0.0; x.len()];
        for _ in 0..2 {
            (op.s_mul)(x, &mut sx);
            let mut c = Mat::<f64>::zeros(self.len, k);
            matmul(
                c.as_mut(),
                Accum::Replace,
                self.view().transpose(),
                MatRef::from_column_major_slice(&sx, n, k),
                1.0,
                Par::Seq,
            );
            matmul(MatMut::from_column_major_slice_mut(x, n, k), Accum::Add, self.view(), c.as_ref(), -1.0, Par::Seq);
            total += &c;
        }
        total
    }

    /// S-orthonormalizes the block `x` (already ⟂_S V) in place by modified Gram–Schmidt, twice
    /// per column, so that x_in = x_out R; a column that vanishes (relative 1e-10) is replaced by a
    /// random vector ⟂_S V and the previous columns, with a zero column in R.
    fn orthonormalize_block(&self, x: &mut [f64], r: &mut Mat<f64>, op: &SelfAdjointOperator, seed: u64) {
        let (n, k) = (self.n, x.len() / self.n);
        r.fill(0.0);
        let mut sx = vec![0.0; n];
        let s_dot = |a: &[f64], b: &[f64], sb: &mut [f64]| -> f64 {
            (op.s_mul)(b, sb);
            a.iter().zip(sb.iter()).map(|(u, v)| u * v).sum()
        };
        for c in 0..k {
            let mut replaced = false;
            for attempt in 0..3 {
                let (done, rest) = x.split_at_mut(n * c);
                let col = &mut rest[..n];
                let before = s_dot(col, col, &mut sx).max(0.0).sqrt();
                for _ in 0..2 {
                    for q in 0..c {
                        let qc = &done[n * q..n * (q + 1)];
                        let coef = s_dot(qc, col, &mut sx);
                        col.iter_mut().zip(qc).for_each(|(a, b)| *a -= coef * b);
                        if !replaced {
                            r[(q, c)] += coef;
                        }
                    }
                }
                let norm = s_dot(col, col, &mut sx).max(0.0).sqrt();
                if norm > 1e-10 * before && norm > 0.0 && norm.is_finite() {
                    col.iter_mut().for_each(|a| *a /= norm);
                    if !replaced {
                        r[(c, c)] = norm;
                    }
                    break;
                }
                // Rank deficiency: a fresh random direction ⟂_S V, coupling zero.
                replaced = true;
                for q in 0..c {
                    r[(q, c)] = 0.0;
                }
                let mut fresh = deterministic_vector(n, seed.wrapping_mul(31).wrapping_add((c + 7 * attempt) as u64));
                self.orthogonalize_block(&mut fresh, op);
                col.copy_from_slice(&fresh);
            }
        }
    }
}

/// All eigenpairs of a small symmetric matrix.
fn symmetric_eigen(t: MatRef<'_, f64>) -> Result<(Vec<f64>, Mat<f64>)> {
    let m = t.nrows();
    let par = Par::Seq;
    let mut s = Diag::<f64>::zeros(m);
    let mut u = Mat::<f64>::zeros(m, m);
    let mut buf = MemBuffer::new(self_adjoint_evd_scratch::<f64>(m, ComputeEigenvectors::Yes, par, Default::default()));
    self_adjoint_evd(t, s.as_mut(), Some(u.as_mut()), par, MemStack::new(&mut buf), Default::default())
        .map_err(|e| GeomError::LinearAlgebra(format!("projected eigenproblem: {e:?}")))?;
    Ok(((0..m).map(|i| s[i]).collect(), u))
}
