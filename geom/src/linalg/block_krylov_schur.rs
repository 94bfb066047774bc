//! Block Krylov–Schur (thick-restart block Lanczos) for the algebraically largest eigenvalues ν of
//! an operator B that is self-adjoint in the S inner product ⟨x, y⟩_S = xᵀ S y — here the
//! shift-invert operator B = (Q − σS)⁻¹ S, whose largest ν = 1/(λ − σ) are the eigenvalues λ of
//! Q x = λ S x just above σ (thesis Def. 159).
//!
//! The basis V (S-orthonormal, p columns added per step) satisfies the Krylov–Schur relation
//! B V = V H + W E with H = Vᵀ S B V symmetric, W the next S-orthonormal block and E its p × len
//! coupling. A step computes X = B V_last for the whole last block at once (one multi-right-hand-side
//! solve), removes its S-components along V (block classical Gram–Schmidt, two passes, matrix
//! products), and S-orthonormalizes it into W R by Cholesky QR (or, for a nearly dependent
//! block, modified Gram–Schmidt, where a vanishing column is replaced by a random one, with a
//! zero column in R). When V is full, the Ritz pairs (θ, V y) of H have
//! residual ‖B V y − θ V y‖_S = ‖E y‖₂ exactly; the kept Ritz vectors become the new V, H = diag θ
//! and E ← E Y (Stewart's Krylov–Schur restart). A block of p ≥ the multiplicity finds every copy
//! of a multiple eigenvalue (a single vector sequence only sees one vector per eigenspace).
//!
//! The basis keeps its S-images S V beside V (updated by the same linear combinations, restarts
//! included), so B V_last = F⁻¹ (S V_last) needs no S-product and the Gram–Schmidt coefficients
//! are plain dot products (S V)ᵀ X. The step is memory-bound (the factor and the basis are read
//! from memory, ≈ 5–10 GB/s on one core here), so it is shaped to read little: one block solve
//! (the factor is read twice whatever the block width), Gram–Schmidt in two passes of which only
//! the second reads S V and V in full (the first is over the few columns B V_last couples to in
//! exact arithmetic, see [`Basis::orthogonalize_block`]), and one block S-product (S read once
//! for the block). The passes, the restart and the S-product run as two fixed halves, on two
//! cores when the caller is not a rayon worker ([`super::halves`]; results independent of the
//! thread count). A column whose norm drops below [`RECOMPUTE_BELOW`] in the in-block modified
//! Gram–Schmidt gets its S-image recomputed.
//!
//! Every Ritz value θ with residual ρ has an eigenvalue of B in [θ − ρ, θ + ρ] (B is S-self-adjoint).

use faer::linalg::matmul::matmul;
use faer::{Accum, Mat, MatMut, MatRef, Par};

use super::halves::{join, row_halves, tall_inner, tall_update};
use super::krylov::{dot, start_vector, symmetric_eigen, RitzOrder, ThickRestart};
use crate::error::{GeomError, Result};

/// Controls of the block Krylov–Schur iteration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BlockKrylovOptions {
    /// Block size p (≥ the largest multiplicity expected; the catenoid's m ≥ 1 modes are double).
    /// Default 4: a block solve reads the factor once for all its columns (on the bench's
    /// 10⁵-unknown factor a 4-column solve costs 1.3–1.7 × a 1-column one, a 2-column one 1.15–1.5 ×), so
    /// for the 20 lowest normal modes block 4 takes 32 steps of 4 columns instead of 45 of 2 and
    /// is 10–20 % faster in the same run, though it applies B to 128 columns instead of 90.
    pub block: usize,
    /// Basis size before a restart (0: max(2·want + 4p, want + 40), a multiple of p).
    pub max_dim: usize,
    /// Convergence: ‖E y‖ ≤ tolerance · |θ|.
    pub tolerance: f64,
    /// Maximum number of restarts.
    pub max_restarts: usize,
    /// Seed of the deterministic start block.
    pub seed: u64,
    /// Solve each block as two column halves, on two threads when the caller is not a rayon
    /// worker (one after the other inside a pool, see `halves`). Faer's solve of 2 + 2 columns
    /// differs in the last bits from one of 4, so the results depend on this option (never on
    /// the thread count). It pays only with an idle second core (the bench's 10⁵-unknown
    /// factor: a 4-column solve 23–29 ms as 2 + 2 columns on two cores, 29–31 ms in one) and
    /// costs a second read of the factor per block otherwise, so it is off by default: the
    /// runner's sweep points already fill the cores.
    pub split_solves: bool,
}

impl Default for BlockKrylovOptions {
    fn default() -> Self {
        BlockKrylovOptions {
            block: 4,
            max_dim: 0,
            tolerance: 1e-11,
            max_restarts: 200,
            seed: 0x2545_F491_4F6C_DD1D,
            split_solves: false,
        }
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
    /// Columns B was applied to (solves with the shifted factor, one per column of every block).
    pub applications: usize,
}

/// The operator B = F⁻¹ S: `solve(y)` overwrites the block y by F⁻¹ y and `s_mul(x, y)` sets the
/// block y = S x (both column-major with columns of length n). B is applied to a basis block as
/// F⁻¹ (S V) with the stored S-image S V, so a step costs one block solve and one block S-product.
pub(crate) struct SelfAdjointOperator<'a> {
    pub n: usize,
    pub solve: &'a dyn Fn(&mut [f64]),
    pub s_mul: &'a dyn Fn(&[f64], &mut [f64]),
}

/// Relative residual to which the `rough` pairs after the wanted ones are converged (they only
/// place the upper end of a window in a gap of the spectrum, see the slicing module).
pub(crate) const ROUGH_TOLERANCE: f64 = 1e-8;

/// Which Ritz pairs are wanted: the `accurate` largest to the options' tolerance, then `rough`
/// more to [`ROUGH_TOLERANCE`] (or the tolerance, if looser) — except those within the relative
/// distance `cluster` of the last accurate one, which are held to the tolerance too (a window's
/// end never splits a cluster, so they are returned with it).
///
/// `separation`: a certified upper bound α on every eigenvalue of B other than the single wanted
/// one (`accurate = 1`, `rough = 0`), e.g. from two inertia counts. Then only the eigenvalue is
/// converged, by the Kato–Temple bound ν − θ ≤ ρ²/(θ − α) (for the largest eigenvalue ν and a
/// Ritz value θ > α + ρ with residual ρ): it stops when ρ²/(θ − α) ≤ tolerance · θ, i.e. at a
/// residual ≈ √tolerance, and the Ritz vector is accurate only to ρ/(θ − α).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Wanted {
    pub accurate: usize,
    pub rough: usize,
    pub cluster: f64,
    pub separation: Option<f64>,
}

impl Wanted {
    /// `count` pairs, all to the tolerance.
    pub(crate) fn accurate(count: usize) -> Self {
        Wanted { accurate: count, rough: 0, cluster: 0.0, separation: None }
    }
}

/// The Kato–Temple bound ρ²/(θ − α) on ν − θ for the largest eigenvalue ν of B when every other
/// eigenvalue is ≤ α; `None` unless θ − α > ρ.
pub(crate) fn kato_temple(theta: f64, rho: f64, alpha: f64) -> Option<f64> {
    let d = theta - alpha;
    (d > rho).then(|| rho * rho / d)
}

/// The `accurate + rough` algebraically largest eigenpairs of B, converged as [`Wanted`] says.
pub(crate) fn largest_eigenpairs(
    op: &SelfAdjointOperator,
    wanted: Wanted,
    options: &BlockKrylovOptions,
) -> Result<RitzPairs> {
    let want = wanted.accurate + wanted.rough;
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
    let restart = ThickRestart { order: RitzOrder::LargestAlgebraic, wanted: want, max_dim: m };
    let mut basis = Basis { n, v: vec![0.0; n * m], sv: vec![0.0; n * m], len: 0 };
    let mut h = Mat::<f64>::zeros(m, m);
    // Pending block W, its S-image SW and its coupling E (p × len).
    let mut w = start_vector(n * p, options.seed);
    let mut sw = vec![0.0; n * p];
    (op.s_mul)(&w, &mut sw);
    let mut r = Mat::<f64>::zeros(p, p);
    basis.orthonormalize_block(&mut w, &mut sw, &mut r, op, options.seed);
    let mut e = Mat::<f64>::zeros(p, m);
    let mut x = vec![0.0; n * p];
    let mut sx = vec![0.0; n * p];
    let mut applications = 0;
    for _restart in 0..=options.max_restarts {
        while basis.len + p <= m {
            let last = basis.len;
            basis.v[n * last..n * (last + p)].copy_from_slice(&w);
            basis.sv[n * last..n * (last + p)].copy_from_slice(&sw);
            for i in 0..p {
                for j in 0..last {
                    h[(last + i, j)] = e[(i, j)];
                    h[(j, last + i)] = e[(i, j)];
                }
            }
            basis.len += p;
            // The columns B W couples to in exact arithmetic: Vᵀ S B W = Eᵀ, and W itself.
            let local: Vec<usize> =
                (0..last).filter(|&j| (0..p).any(|i| e[(i, j)] != 0.0)).chain(last..last + p).collect();
            x.copy_from_slice(&basis.sv[n * last..n * (last + p)]);
            (op.solve)(&mut x);
            applications += p;
            let c = basis.orthogonalize_block(&mut x, &mut sx, op, &local);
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
            basis.orthonormalize_block(&mut x, &mut sx, &mut r, op, options.seed.wrapping_add(basis.len as u64));
            std::mem::swap(&mut w, &mut x);
            std::mem::swap(&mut sw, &mut sx);
            e.fill(0.0);
            for i in 0..p {
                for j in 0..p {
                    e[(i, last + j)] = r[(i, j)];
                }
            }
            // Early exit: a Rayleigh–Ritz check after every block (len × len, cheap next to a solve).
            if basis.len >= want + p && rayleigh_ritz(&h, &e, basis.len, wanted, &restart, options.tolerance)?.converged
            {
                break;
            }
        }
        let len = basis.len;
        let RayleighRitz { theta, y, order, residuals, ey, converged } =
            rayleigh_ritz(&h, &e, len, wanted, &restart, options.tolerance)?;
        let residual = |i: usize| residuals[i];
        let keep = if converged { want } else { restart.keep(len) };
        let chosen = &order[..keep];
        let mut ys = Mat::<f64>::zeros(len, keep);
        for (c, &i) in chosen.iter().enumerate() {
            ys.col_mut(c).copy_from(y.col(i));
        }
        if converged {
            let ritz = basis.times(&basis.v, &ys);
            return Ok(RitzPairs {
                nu: chosen.iter().map(|&i| theta[i]).collect(),
                residual: chosen.iter().map(|&i| residual(i)).collect(),
                vectors: ritz,
                applications,
            });
        }
        basis.restart(&ys);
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

fn rayleigh_ritz(
    h: &Mat<f64>,
    e: &Mat<f64>,
    len: usize,
    wanted: Wanted,
    restart: &ThickRestart,
    tolerance: f64,
) -> Result<RayleighRitz> {
    let p = e.nrows();
    let (theta, y) = symmetric_eigen(h.as_ref().submatrix(0, 0, len, len))?;
    // Descending θ (ties by index, deterministic).
    let order = restart.rank(&theta);
    let mut ey = Mat::<f64>::zeros(p, len);
    matmul(ey.as_mut(), Accum::Replace, e.as_ref().subcols(0, len), y.as_ref(), 1.0, Par::Seq);
    let residuals: Vec<f64> = (0..len).map(|i| (0..p).map(|r| ey[(r, i)] * ey[(r, i)]).sum::<f64>().sqrt()).collect();
    let rough = tolerance.max(ROUGH_TOLERANCE);
    let last_accurate = order.get(wanted.accurate.min(len).saturating_sub(1)).map_or(0.0, |&i| theta[i]);
    let converged = order.iter().take((wanted.accurate + wanted.rough).min(len)).enumerate().all(|(rank, &i)| {
        let clustered = (theta[i] - last_accurate).abs() <= wanted.cluster * last_accurate.abs();
        let tol = if rank < wanted.accurate || clustered { tolerance } else { rough };
        match wanted.separation {
            Some(alpha) if wanted.accurate == 1 && wanted.rough == 0 => {
                kato_temple(theta[i], residuals[i], alpha).is_some_and(|d| d <= tol * theta[i].abs())
            }
            _ => residuals[i] <= tol * theta[i].abs(),
        }
    });
    Ok(RayleighRitz { theta, y, order, residuals, ey, converged })
}

/// The first `len` columns of `v` (n × capacity, column-major) are S-orthonormal; `sv` holds
/// their S-images S V (kept in step by the same linear combinations, so no S-product is repeated).
struct Basis {
    n: usize,
    v: Vec<f64>,
    sv: Vec<f64>,
    len: usize,
}

/// Relative norm left after Gram–Schmidt below which the linearly updated S-image of a column is
/// recomputed by an S-product (its rounding error grows like u · (norm before)/(norm after)).
const RECOMPUTE_BELOW: f64 = 1e-3;

impl Basis {
    fn view<'a>(&self, data: &'a [f64]) -> MatRef<'a, f64> {
        MatRef::from_column_major_slice(&data[..self.n * self.len], self.n, self.len)
    }

    /// `data` (V or S V) times Y as a column-major n × ncols(Y) block.
    fn times(&self, data: &[f64], y: &Mat<f64>) -> Vec<f64> {
        let mut out = vec![0.0; self.n * y.ncols()];
        let out_mat = MatMut::from_column_major_slice_mut(&mut out, self.n, y.ncols());
        tall_update(out_mat, Accum::Replace, self.view(data), y.as_ref(), 1.0);
        out
    }

    /// V ← V Y and S V ← (S V) Y in place (len × keep Y: the kept Ritz vectors), by chunks of
    /// rows (a chunk's new rows depend only on its old rows), so no n × keep copy is allocated;
    /// the two row halves run in parallel when the caller is not a rayon worker ([`super::halves`]).
    fn restart(&mut self, y: &Mat<f64>) {
        const ROWS: usize = 2048;
        let (n, len, keep) = (self.n, self.len, y.ncols());
        for data in [&mut self.v, &mut self.sv] {
            let all = MatMut::from_column_major_slice_mut(&mut data[..n * len], n, len);
            row_halves(all, |mut half, _| {
                let mut chunk = Mat::<f64>::zeros(ROWS, keep);
                let h = half.nrows();
                for start in (0..h).step_by(ROWS) {
                    let rows = ROWS.min(h - start);
                    let old = half.as_ref().subrows(start, rows);
                    matmul(chunk.as_mut().subrows_mut(0, rows), Accum::Replace, old, y.as_ref(), 1.0, Par::Seq);
                    half.as_mut()
                        .subrows_mut(start, rows)
                        .subcols_mut(0, keep)
                        .copy_from(chunk.as_ref().subrows(0, rows));
                }
            });
        }
        self.len = keep;
    }

    /// X ← X − V C with C = Vᵀ S X = (S V)ᵀ X (the stored S-images: no S-product before a pass),
    /// by classical Gram–Schmidt in two passes, the first over the `local` columns only:
    /// CGS2 ("twice is enough", Parlett, *The Symmetric Eigenvalue Problem*, §6-9) whose first
    /// pass skips the columns X has no component along in exact arithmetic. In B V = V H + W E,
    /// Vᵀ S (B W) = (B V)ᵀ S W = Eᵀ, so X = B W couples only to the columns where E ≠ 0 and to W;
    /// along every other column its component is rounding (below 1e-14 of ‖x‖ on the bench's
    /// catenoid, most below 1e-15). The second, full pass removes those and the first pass's own
    /// rounding, as in CGS2. It is repeated (Kahan–Parlett) when it removed more than half of a
    /// column's squared norm — the local columns missed a large component, e.g. of a fresh random
    /// vector (`local` empty) — using ‖x − V c‖²_S = ‖x‖²_S − ‖c‖² for S-orthonormal V, with the
    /// norm after the pass from the fresh S X. A step thus reads S V and V once in full (plus the
    /// few local columns) and makes one block S-product, instead of twice each. Sets SX = S X and
    /// returns the summed C.
    fn orthogonalize_block(
        &self,
        x: &mut [f64],
        sx: &mut [f64],
        op: &SelfAdjointOperator,
        local: &[usize],
    ) -> Mat<f64> {
        let (n, k) = (self.n, x.len() / self.n);
        let mut c = Mat::<f64>::zeros(self.len, k);
        for run in runs(local) {
            self.project_out(x, &mut c, run);
        }
        for _pass in 0..2 {
            let mut c2 = Mat::<f64>::zeros(self.len, k);
            self.project_out(x, &mut c2, 0..self.len);
            c += &c2;
            (op.s_mul)(x, sx);
            let cancelled = (0..k).any(|q| {
                let after = dot(&x[n * q..n * (q + 1)], &sx[n * q..n * (q + 1)]);
                let removed = (0..self.len).map(|j| c2[(j, q)] * c2[(j, q)]).sum::<f64>();
                !(after >= 0.5 * (after + removed))
            });
            if !cancelled {
                break;
            }
        }
        c
    }

    /// One classical pass over the columns `cols` of V: C[cols] = (S V[cols])ᵀ X, X ← X − V[cols] C[cols].
    fn project_out(&self, x: &mut [f64], c: &mut Mat<f64>, cols: std::ops::Range<usize>) {
        let (n, k) = (self.n, x.len() / self.n);
        if cols.is_empty() {
            return;
        }
        let (start, width) = (cols.start, cols.len());
        let sv = MatRef::from_column_major_slice(&self.sv[n * start..n * cols.end], n, width);
        let v = MatRef::from_column_major_slice(&self.v[n * start..n * cols.end], n, width);
        tall_inner(c.as_mut().subrows_mut(start, width), sv, MatRef::from_column_major_slice(x, n, k));
        let x_mat = MatMut::from_column_major_slice_mut(x, n, k);
        tall_update(x_mat, Accum::Add, v, c.as_ref().subrows(start, width), -1.0);
    }

    /// S-orthonormalizes the block `x` (already ⟂_S V, with S-image `sx`) in place by modified
    /// Gram–Schmidt, twice per column, so that x_in = x_out R, updating `sx` alongside; a column
    /// that vanishes (relative 1e-10) is replaced by a random vector ⟂_S V and the previous
    /// columns, with a zero column in R.
    fn orthonormalize_block(
        &self,
        x: &mut [f64],
        sx: &mut [f64],
        r: &mut Mat<f64>,
        op: &SelfAdjointOperator,
        seed: u64,
    ) {
        let (n, k) = (self.n, x.len() / self.n);
        if cholesky_qr(x, sx, r, n, op) {
            return;
        }
        r.fill(0.0);
        for c in 0..k {
            let mut replaced = false;
            for attempt in 0..3 {
                let (done, rest) = x.split_at_mut(n * c);
                let (s_done, s_rest) = sx.split_at_mut(n * c);
                let (col, s_col) = (&mut rest[..n], &mut s_rest[..n]);
                let before = dot(col, s_col).max(0.0).sqrt();
                for _ in 0..2 {
                    for q in 0..c {
                        let (qc, sqc) = (&done[n * q..n * (q + 1)], &s_done[n * q..n * (q + 1)]);
                        let coef = dot(sqc, col);
                        col.iter_mut().zip(qc).for_each(|(a, b)| *a -= coef * b);
                        s_col.iter_mut().zip(sqc).for_each(|(a, b)| *a -= coef * b);
                        if !replaced {
                            r[(q, c)] += coef;
                        }
                    }
                }
                let mut norm = dot(col, s_col).max(0.0).sqrt();
                if norm < RECOMPUTE_BELOW * before {
                    (op.s_mul)(col, s_col);
                    norm = dot(col, s_col).max(0.0).sqrt();
                }
                if norm > 1e-10 * before && norm > 0.0 && norm.is_finite() {
                    col.iter_mut().for_each(|a| *a /= norm);
                    s_col.iter_mut().for_each(|a| *a /= norm);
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
                let mut fresh = start_vector(n, seed.wrapping_mul(31).wrapping_add((c + 7 * attempt) as u64));
                let mut s_fresh = vec![0.0; n];
                self.orthogonalize_block(&mut fresh, &mut s_fresh, op, &[]);
                col.copy_from_slice(&fresh);
                s_col.copy_from_slice(&s_fresh);
            }
        }
    }
}

/// Largest condition number of the Gram matrix G = Xᵀ S X for which the block is orthonormalized
/// by Cholesky QR; worse-conditioned blocks (nearly dependent columns) go to modified
/// Gram–Schmidt, which replaces a vanishing column. One pass leaves an S-orthogonality error
/// ≈ u·cond(G), a second pass brings it to rounding (CholQR2: Yamamoto, Nakatsukasa, Yanagisawa,
/// Fukaya 2015, stable for cond(X) = √cond(G) ≲ u^(-1/2)).
const CHOLQR_MAX_CONDITION: f64 = 1e10;

/// Condition of G up to which one Cholesky QR pass is enough: its orthogonality error
/// ≈ u·cond(G) ≤ 2e-14, the level a second pass would leave anyway.
const CHOLQR_ONE_PASS: f64 = 1e2;

/// Above this condition of G the S-image updated by R⁻¹ (error ≈ u·cond(R) = u·√cond(G)) is
/// recomputed by an S-product, as [`RECOMPUTE_BELOW`] does for a single column (1e-3 ↔ 1e6).
const CHOLQR_RECOMPUTE_ABOVE: f64 = 1e6;

/// S-orthonormalizes the block X (⟂_S V already, with S-image SX) as X = X' R by Cholesky QR
/// (G = Xᵀ S X = RᵀR, X ← X R⁻¹, SX ← SX R⁻¹), twice unless G is within [`CHOLQR_ONE_PASS`] of
/// the identity's condition: one read of the block per pass instead of k² column operations.
/// `false` (nothing changed) when G is too ill-conditioned for it.
fn cholesky_qr(x: &mut [f64], sx: &mut [f64], r: &mut Mat<f64>, n: usize, op: &SelfAdjointOperator) -> bool {
    let k = x.len() / n;
    let g = gram(x, sx, n);
    let Ok((eig, _)) = symmetric_eigen(g.as_ref()) else { return false };
    let (lo, hi) = eig.iter().fold((f64::INFINITY, 0.0f64), |(lo, hi), &e| (lo.min(e), hi.max(e)));
    if !(lo > 0.0 && hi.is_finite() && hi <= CHOLQR_MAX_CONDITION * lo) {
        return false;
    }
    let Some(r1) = upper_cholesky(&g) else { return false };
    join(|| right_solve_upper(x, n, &r1), || right_solve_upper(sx, n, &r1));
    if hi <= CHOLQR_ONE_PASS * lo {
        r.copy_from(&r1);
        return true;
    }
    if hi > CHOLQR_RECOMPUTE_ABOVE * lo {
        (op.s_mul)(x, sx);
    }
    let Some(r2) = upper_cholesky(&gram(x, sx, n)) else { return false };
    join(|| right_solve_upper(x, n, &r2), || right_solve_upper(sx, n, &r2));
    debug_assert_eq!(r.nrows(), k);
    matmul(r.as_mut(), Accum::Replace, r2.as_ref(), r1.as_ref(), 1.0, Par::Seq);
    true
}

/// G = Xᵀ (S X) for a block (n × k, column-major) and its S-image, symmetrized.
fn gram(x: &[f64], sx: &[f64], n: usize) -> Mat<f64> {
    let k = x.len() / n;
    let mut g = Mat::<f64>::zeros(k, k);
    let (xm, sxm) = (MatRef::from_column_major_slice(x, n, k), MatRef::from_column_major_slice(sx, n, k));
    tall_inner(g.as_mut(), xm, sxm);
    for i in 0..k {
        for j in 0..i {
            let avg = 0.5 * (g[(i, j)] + g[(j, i)]);
            g[(i, j)] = avg;
            g[(j, i)] = avg;
        }
    }
    g
}

/// The upper-triangular R with G = RᵀR (G symmetric positive definite, small), or `None`.
fn upper_cholesky(g: &Mat<f64>) -> Option<Mat<f64>> {
    let k = g.nrows();
    let mut r = Mat::<f64>::zeros(k, k);
    for j in 0..k {
        for i in 0..=j {
            let s = g[(i, j)] - (0..i).map(|l| r[(l, i)] * r[(l, j)]).sum::<f64>();
            if i == j {
                if !(s > 0.0) {
                    return None;
                }
                r[(j, j)] = s.sqrt();
            } else {
                r[(i, j)] = s / r[(i, i)];
            }
        }
    }
    Some(r)
}

/// X ← X R⁻¹ in place for a column-major block X (n × k) and upper-triangular R (X = X' R:
/// x'_c = (x_c − Σ_{l<c} r_lc x'_l) / r_cc), by chunks of rows that stay in cache.
fn right_solve_upper(x: &mut [f64], n: usize, r: &Mat<f64>) {
    const ROWS: usize = 1024;
    let k = r.nrows();
    for start in (0..n).step_by(ROWS) {
        let end = (start + ROWS).min(n);
        for c in 0..k {
            let (done, rest) = x.split_at_mut(c * n);
            let col = &mut rest[start..end];
            for l in 0..c {
                let rl = r[(l, c)];
                col.iter_mut().zip(&done[l * n + start..l * n + end]).for_each(|(a, b)| *a -= rl * b);
            }
            let rc = r[(c, c)];
            col.iter_mut().for_each(|a| *a /= rc);
        }
    }
}

/// Maximal runs of consecutive indices of an ascending list, as ranges.
fn runs(cols: &[usize]) -> Vec<std::ops::Range<usize>> {
    let mut out: Vec<std::ops::Range<usize>> = Vec::new();
    for &j in cols {
        match out.last_mut() {
            Some(r) if r.end == j => r.end = j + 1,
            _ => out.push(j..j + 1),
        }
    }
    out
}
