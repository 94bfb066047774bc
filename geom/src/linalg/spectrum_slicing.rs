//! Certified eigenpairs of Q x = λ S x in a window [lo, hi) by spectrum slicing (thesis Def. 159;
//! used for §6.5's spectra at sizes where the dense solver is out of reach).
//!
//! Two factorizations give the counts #{λ < lo} and #{λ < hi} (Sylvester, [`super::inertia`]),
//! so the window holds exactly `want` = difference eigenvalues. At lo an LLᵀ is tried first (lo is
//! usually below the spectrum); its count 0 is then checked from the search's own first solves
//! (their residuals probe the backward error, their amplification ‖x‖/‖b‖ the gap), not by a
//! check of its own. [`lowest_eigenpairs_uncertified`] skips both counts (what `eigsh` computes). The Krylov search runs on
//! B = (Q − lo·S)⁻¹ S — the shift is placed just below the targets, so the wanted eigenvalues are
//! the `want` algebraically largest ν = 1/(λ − lo) and everything below `lo` (e.g. the tangential
//! cluster of the full operator, with large *negative* ν) is never wanted — by block Krylov–Schur
//! ([`super::block_krylov_schur`]), and it stops when exactly `want` Ritz pairs have converged
//! inside the window: no verification passes. The result is *certified* when both counts are
//! certified and the converged pairs inside the window are exactly `want`.
//!
//! For the lowest k eigenpairs above lo, the search asks for k + block + 2 Ritz pairs; the extra
//! ones only place hi in a gap after the k-th (the count at hi then certifies it), so they converge
//! to a relative residual of 1e-8, not the tolerance — except those clustered with the k-th, which
//! are returned with it.
//!
//! Values only ([`SliceOptions::values_only`]): when the two certified counts say the window holds
//! exactly one eigenvalue λ, every other eigenvalue has ν = 1/(λ' − lo) ≤ α = 1/(hi − lo) (or
//! ν < 0 below lo), so the Kato–Temple inequality bounds the largest ν by θ ≤ ν ≤ θ + ρ²/(θ − α):
//! the eigenvalue converges quadratically in the residual and the search stops at ρ ≈ √tolerance
//! (about half the solves for λ₀ of the full operator); the reported bound is then
//! 1/θ − 1/(θ + ρ²/(θ − α)).
//!
//! Error bound: a converged Ritz pair (θ, x) with residual ρ = ‖Bx − θx‖_S < θ has an eigenvalue
//! ν ∈ [θ − ρ, θ + ρ], i.e. an eigenvalue λ ∈ [lo + 1/(θ + ρ), lo + 1/(θ − ρ)]; the bound reported
//! is the larger distance of λ = lo + 1/θ to these ends, 1/(θ − ρ) − 1/θ = ρ / (θ(θ − ρ)) (the
//! right-hand form: the left one cancels to exactly 0 once ρ/θ² falls below an ulp of 1/θ). ρ is
//! the residual ‖Bx − θx‖_S recomputed from the returned vector (one block solve for all pairs),
//! or the Krylov estimate ‖E y‖ if larger: that estimate is exact only in exact arithmetic and
//! falls far below the rounding floor of the computed vector once the Ritz pair has converged.

use super::block_krylov_schur::{
    kato_temple, largest_eigenpairs, BlockKrylovOptions, RitzPairs, SelfAdjointOperator, Wanted,
};
use super::halves::join;
use super::inertia::{EigenvalueCount, ShiftedLblt, SymmetricPencil, CHECK_BLOCK, CHECK_STEPS};
use super::krylov::dot;
use super::EigenPairs;
use crate::error::{GeomError, Result};

/// Controls of the sliced solvers.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SliceOptions {
    /// The block Krylov–Schur controls (block size, tolerance, …).
    pub krylov: BlockKrylovOptions,
    /// Largest number of eigenvalues one window may hold (larger windows are an error: slice them).
    pub max_window: usize,
    /// Relative separation below which neighbouring Ritz values count as one cluster when the
    /// upper end of a window is placed (`hi` never splits a cluster).
    pub cluster_tolerance: f64,
    /// Only the eigenvalues are wanted: a certified window holding exactly one eigenvalue (e.g.
    /// λ₀ below the index shift) stops on the Kato–Temple bound (module doc), at a residual
    /// ≈ √tolerance instead of the tolerance; its vector is then accurate only to that residual
    /// over the gap. No effect on other windows.
    pub values_only: bool,
}

impl Default for SliceOptions {
    fn default() -> Self {
        SliceOptions {
            krylov: BlockKrylovOptions::default(),
            max_window: 200,
            cluster_tolerance: 1e-6,
            values_only: false,
        }
    }
}

/// Eigenpairs in [lo, hi) with the two counts that certify their number.
#[derive(Debug, Clone)]
pub struct CertifiedEigenPairs {
    /// Eigenvalues ascending, S-orthonormal vectors.
    pub pairs: EigenPairs,
    /// A posteriori bound on |λᵢ − (nearest true eigenvalue)| from the Ritz residual.
    pub error_bounds: Vec<f64>,
    /// #{λ < lo}.
    pub lower: EigenvalueCount,
    /// #{λ < hi}.
    pub upper: EigenvalueCount,
    /// Both counts certified and `pairs` holds exactly upper.below − lower.below eigenpairs.
    pub certified: bool,
    /// Columns the shift-invert operator was applied to (one solve with the factor at lo each;
    /// the counts' checks not included).
    pub applications: usize,
}

impl CertifiedEigenPairs {
    /// The window [lo, hi).
    pub fn window(&self) -> (f64, f64) {
        (self.lower.shift, self.upper.shift)
    }
}

/// All eigenpairs with lo ≤ λ < hi (at most `options.max_window` of them).
pub fn eigenpairs_in_window(
    pencil: &SymmetricPencil,
    lo: f64,
    hi: f64,
    options: &SliceOptions,
) -> Result<CertifiedEigenPairs> {
    if !(lo.is_finite() && hi.is_finite() && lo < hi) {
        return Err(GeomError::InvalidParameter {
            name: "window",
            value: format!("[{lo}, {hi})"),
            reason: "needs finite lo < hi".into(),
        });
    }
    let (upper, factor) = pencil.count_below(hi)?;
    drop(factor);
    eigenpairs_below_count(pencil, lo, upper, options)
}

/// All eigenpairs with lo ≤ λ < upper.shift for an already computed count `upper` at the upper
/// end (e.g. the index #{λ < −ε}): one factorization (at lo) instead of two.
pub fn eigenpairs_below_count(
    pencil: &SymmetricPencil,
    lo: f64,
    upper: EigenvalueCount,
    options: &SliceOptions,
) -> Result<CertifiedEigenPairs> {
    if !(lo.is_finite() && lo < upper.shift) {
        return Err(GeomError::InvalidParameter {
            name: "window",
            value: format!("[{lo}, {})", upper.shift),
            reason: "needs finite lo < hi".into(),
        });
    }
    eigenpairs_below_count_from(pencil, reliable_lower_count(pencil, lo)?, upper, options)
}

/// [`eigenpairs_below_count`] with the count and factor at lo already computed by
/// [`reliable_lower_count`].
pub(crate) fn eigenpairs_below_count_from<'p>(
    pencil: &'p SymmetricPencil,
    (lower, factor): (EigenvalueCount, ShiftedLblt<'p>),
    upper: EigenvalueCount,
    options: &SliceOptions,
) -> Result<CertifiedEigenPairs> {
    let mut w = solve_counted_window(pencil, &factor, lower, upper, options)?;
    w.lower = certify_lower(&factor, w.lower)?;
    Ok(w)
}

/// The lowest eigenpairs with λ ≥ lo: at least `k` of them, more when the k-th belongs to a cluster
/// (the upper end of the certified window is placed in the first gap after the k-th Ritz value).
pub fn lowest_eigenpairs_above(
    pencil: &SymmetricPencil,
    lo: f64,
    k: usize,
    options: &SliceOptions,
) -> Result<CertifiedEigenPairs> {
    check_count(k, options)?;
    lowest_eigenpairs_above_from(pencil, reliable_lower_count(pencil, lo)?, k, options)
}

/// [`lowest_eigenpairs_above`] with the count and factor at lo already computed by
/// [`reliable_lower_count`] (`k` checked by [`check_count`]).
pub(crate) fn lowest_eigenpairs_above_from<'p>(
    pencil: &'p SymmetricPencil,
    (lower, factor): (EigenvalueCount, ShiftedLblt<'p>),
    k: usize,
    options: &SliceOptions,
) -> Result<CertifiedEigenPairs> {
    let lo = lower.shift;
    let extra = options.krylov.block.max(1) + 2;
    let wanted = Wanted { accurate: k, rough: extra, cluster: options.cluster_tolerance, separation: None };
    let ritz = search(pencil, &factor, wanted, &options.krylov)?;
    let lower = certify_lower(&factor, lower)?;
    let values = ritz_eigenvalues(&ritz, factor.shift());
    // First gap after the k-th value; hi at its midpoint.
    let gap_after = (k..values.len()).find(|&j| {
        let (a, b) = (values[j - 1], values[j]);
        b - a > options.cluster_tolerance * (b.abs().max(b - lo))
    });
    let Some(j) = gap_after else {
        let hi = values.last().copied().unwrap_or(lo) * (1.0 + 1e-9) + 1e-12;
        drop(factor);
        return eigenpairs_in_window(pencil, lo, hi, options);
    };
    let hi = 0.5 * (values[j - 1] + values[j]);
    // The count at hi (a second factorization) and the explicit residuals (a block solve with
    // the factor at lo) are independent: they run on two cores (unless called from a rayon
    // worker, see the halves module).
    let (found, counted) = join(
        || finish(pencil, &factor, wanted, ritz, options.krylov.split_solves),
        || {
            pencil.count_below(hi).map(|(upper, f_hi)| {
                drop(f_hi);
                upper
            })
        },
    );
    let upper = counted?;
    if upper.below >= lower.below && upper.below - lower.below == j {
        let certified = lower.certified && upper.certified;
        let applications = found.applications;
        let (pairs, error_bounds) = truncate(found.pairs, found.error_bounds, j);
        return Ok(CertifiedEigenPairs { pairs, error_bounds, lower, upper, certified, applications });
    }
    // The first search missed part of a multiple eigenvalue: search the counted window again.
    let mut again = solve_counted_window(pencil, &factor, lower, upper, options)?;
    again.applications += found.applications;
    Ok(again)
}

/// The `k` lowest eigenpairs with λ ≥ lo from one factorization and no count: what ARPACK's
/// shift-invert `eigsh(k, sigma = lo)` computes. Q − lo·S is factored once (LLᵀ when it is
/// positive definite, else LBLᵀ) and block Krylov–Schur converges the k largest ν = 1/(λ − lo)
/// to the tolerance; nothing is checked by inertia, so — unlike [`lowest_eigenpairs_above`] — no
/// count proves that no eigenvalue in [lo, λ_k] was missed (a copy of a multiple eigenvalue beyond
/// the block size, or an eigenvalue below lo when Q − lo·S is indefinite). The error bounds are
/// those of the certified variant (explicit residuals). The certified variant costs one more
/// factorization (the count at the window's end), both counts' checks and the few extra Ritz
/// pairs that place the window's end in a gap.
pub fn lowest_eigenpairs_uncertified(
    pencil: &SymmetricPencil,
    lo: f64,
    k: usize,
    options: &SliceOptions,
) -> Result<ApproximateEigenPairs> {
    check_count(k, options)?;
    let factor = match pencil.factor_spd_at(lo)? {
        Some(f) => f,
        None => pencil.factor_at(lo)?,
    };
    let found = shift_invert(pencil, &factor, Wanted::accurate(k), &options.krylov)?;
    let len = found.pairs.values.len().min(k);
    let (pairs, error_bounds) = truncate(found.pairs, found.error_bounds, len);
    Ok(ApproximateEigenPairs { pairs, error_bounds, applications: found.applications })
}

/// The `k` lowest eigenpairs above `lo` when Q − lo·S is positive definite (lo below the whole
/// spectrum, so they are also the `k` nearest lo), by block Krylov–Schur from one LLᵀ, to the
/// relative residual `tolerance`; `None` when Q − lo·S is not positive definite, or the problem
/// is too small for a block Krylov basis (n not ≫ k).
pub(crate) fn lowest_eigenpairs_below_spectrum(
    q: &[super::Triplet],
    s: &[super::Triplet],
    n: usize,
    lo: f64,
    k: usize,
    tolerance: f64,
) -> Result<Option<EigenPairs>> {
    let pencil = SymmetricPencil::from_triplets(n, q, s)?;
    let Some(factor) = pencil.factor_spd_at(lo)? else { return Ok(None) };
    let mut options = SliceOptions::default().krylov;
    options.tolerance = tolerance;
    match shift_invert(&pencil, &factor, Wanted::accurate(k), &options) {
        Ok(found) => {
            let len = found.pairs.values.len().min(k);
            Ok(Some(truncate(found.pairs, found.error_bounds, len).0))
        }
        Err(GeomError::InvalidParameter { name: "want", .. }) => Ok(None),
        Err(e) => Err(e),
    }
}

/// Eigenpairs without certified counts (from [`lowest_eigenpairs_uncertified`]).
#[derive(Debug, Clone)]
pub struct ApproximateEigenPairs {
    /// Eigenvalues ascending, S-orthonormal vectors.
    pub pairs: EigenPairs,
    /// A posteriori bound on |λᵢ − (nearest true eigenvalue)| from the Ritz residual.
    pub error_bounds: Vec<f64>,
    /// Columns the shift-invert operator was applied to.
    pub applications: usize,
}

/// k must be in 1..=max_window.
pub(crate) fn check_count(k: usize, options: &SliceOptions) -> Result<()> {
    if k == 0 || k > options.max_window {
        return Err(GeomError::InvalidParameter {
            name: "k",
            value: k.to_string(),
            reason: format!("must be in 1..={} (SliceOptions::max_window)", options.max_window),
        });
    }
    Ok(())
}

/// The count and factor at the shift-invert shift lo; an uncertain count there means lo is within
/// rounding of an eigenvalue (or the factorization lost accuracy), so shift-invert at lo is
/// meaningless: an error that asks to move lo.
/// LLᵀ is tried first: the lower end is usually below the spectrum. When it succeeds its count
/// (0) is returned provisionally and checked by [`certify_lower`] after the search, from the
/// search's own first solves (the check's evidence without the check's solves).
pub(crate) fn reliable_lower_count(pencil: &SymmetricPencil, lo: f64) -> Result<(EigenvalueCount, ShiftedLblt<'_>)> {
    if let Some(factor) = pencil.factor_spd_at(lo)? {
        factor.probe_solves(CHECK_BLOCK * CHECK_STEPS);
        let provisional =
            EigenvalueCount { shift: lo, below: 0, certified: true, backward_error: f64::NAN, gap: f64::NAN };
        return Ok((provisional, factor));
    }
    let (lower, factor) = pencil.count_below(lo)?;
    check_lower(lower)?;
    Ok((lower, factor))
}

/// The checked count at lo after the search (see [`reliable_lower_count`]).
fn certify_lower(factor: &ShiftedLblt, provisional: EigenvalueCount) -> Result<EigenvalueCount> {
    let Some(lower) = factor.count_from_solves()? else { return Ok(provisional) };
    check_lower(lower)?;
    Ok(lower)
}

fn check_lower(lower: EigenvalueCount) -> Result<()> {
    let lo = lower.shift;
    if !lower.certified {
        return Err(GeomError::LinearAlgebra(format!(
            "the count below lo = {lo} is not certified (estimated gap {:.1e} vs backward error {:.1e}): lo is \
             (numerically) an eigenvalue or Q − lo·S factors unstably; move lo",
            lower.gap, lower.backward_error
        )));
    }
    Ok(())
}

fn truncate(mut pairs: EigenPairs, mut bounds: Vec<f64>, len: usize) -> (EigenPairs, Vec<f64>) {
    pairs.values.truncate(len);
    pairs.vectors.truncate(len);
    bounds.truncate(len);
    (pairs, bounds)
}

/// The `want` = upper − lower eigenpairs above lo with the factor at lo; retries with a doubled block
/// (and a new start block) when a search returns pairs outside the window.
fn solve_counted_window(
    pencil: &SymmetricPencil,
    factor: &ShiftedLblt,
    lower: EigenvalueCount,
    upper: EigenvalueCount,
    options: &SliceOptions,
) -> Result<CertifiedEigenPairs> {
    let hi = upper.shift;
    let counts_ok = lower.certified && upper.certified && upper.below >= lower.below;
    let want = upper.below.saturating_sub(lower.below);
    if want > options.max_window {
        return Err(GeomError::InvalidParameter {
            name: "window",
            value: format!("[{}, {hi})", lower.shift),
            reason: format!("holds {want} eigenvalues, more than max_window = {}; slice it", options.max_window),
        });
    }
    if want == 0 {
        let empty = EigenPairs { values: Vec::new(), vectors: Vec::new() };
        return Ok(CertifiedEigenPairs {
            pairs: empty,
            error_bounds: Vec::new(),
            lower,
            upper,
            certified: counts_ok,
            applications: 0,
        });
    }
    // No multiplicity in the window exceeds its count: a block wider than `want` only costs solves.
    let mut krylov = options.krylov;
    krylov.block = krylov.block.min(want);
    let mut last = None;
    let mut applications = 0;
    // A certified window with one eigenvalue: every other positive ν = 1/(λ − lo) has λ ≥ hi.
    let mut wanted = Wanted::accurate(want);
    if options.values_only && counts_ok && want == 1 {
        wanted.separation = Some(1.0 / (hi - lower.shift));
    }
    for _attempt in 0..3 {
        let found = shift_invert(pencil, factor, wanted, &krylov)?;
        applications += found.applications;
        let inside = found.pairs.values.iter().filter(|&&v| v < hi).count();
        if inside == want {
            return Ok(CertifiedEigenPairs {
                pairs: found.pairs,
                error_bounds: found.error_bounds,
                lower,
                upper,
                certified: counts_ok,
                applications,
            });
        }
        last = Some(found);
        krylov.block = 2 * krylov.block.max(1);
        krylov.seed = krylov.seed.wrapping_mul(6364136223846793005).wrapping_add(1);
    }
    let found = last.expect("three attempts ran");
    let inside = found.pairs.values.iter().filter(|&&v| v < hi).count();
    let (pairs, error_bounds) = truncate(found.pairs, found.error_bounds, inside);
    Ok(CertifiedEigenPairs { pairs, error_bounds, lower, upper, certified: false, applications })
}

struct Found {
    pairs: EigenPairs,
    error_bounds: Vec<f64>,
    applications: usize,
}

/// The wanted eigenpairs just above the factor's shift (largest ν of (Q − σS)⁻¹S), ascending λ.
fn shift_invert(
    pencil: &SymmetricPencil,
    factor: &ShiftedLblt,
    wanted: Wanted,
    options: &BlockKrylovOptions,
) -> Result<Found> {
    let ritz = search(pencil, factor, wanted, options)?;
    Ok(finish(pencil, factor, wanted, ritz, options.split_solves))
}

/// The Krylov search of [`shift_invert`]: converged Ritz pairs of B = (Q − σS)⁻¹ S.
fn search(
    pencil: &SymmetricPencil,
    factor: &ShiftedLblt,
    wanted: Wanted,
    options: &BlockKrylovOptions,
) -> Result<RitzPairs> {
    let n = pencil.dim();
    let solve = |y: &mut [f64]| factor.solve_in_place_with(y, options.split_solves);
    let s_mul = |x: &[f64], y: &mut [f64]| pencil.s_mul(x, y);
    let op = SelfAdjointOperator { n, solve: &solve, s_mul: &s_mul };
    largest_eigenpairs(&op, wanted, options)
}

/// λ = σ + 1/θ of the Ritz values with θ > 0 (ν ≤ 0 means λ ≤ σ: not above the shift), ascending.
fn ritz_eigenvalues(ritz: &RitzPairs, sigma: f64) -> Vec<f64> {
    let mut values: Vec<f64> = ritz.nu.iter().filter(|&&t| t > 0.0).map(|&t| sigma + 1.0 / t).collect();
    values.sort_by(f64::total_cmp);
    values
}

/// The eigenpairs of a search with their error bounds (explicit residuals: one block solve).
fn finish(pencil: &SymmetricPencil, factor: &ShiftedLblt, wanted: Wanted, ritz: RitzPairs, split: bool) -> Found {
    let n = pencil.dim();
    // B = (Q − σS)⁻¹ S on the whole block of Ritz vectors: one block solve.
    let apply = |x: &[f64], y: &mut [f64]| {
        pencil.s_mul(x, y);
        factor.solve_in_place_with(y, split);
    };
    let explicit = explicit_residuals(pencil, &apply, &ritz.nu, &ritz.vectors);
    let sigma = factor.shift();
    let mut out: Vec<(f64, f64, Vec<f64>)> = Vec::with_capacity(ritz.nu.len());
    for (c, ((&theta, &krylov_rho), &explicit_rho)) in ritz.nu.iter().zip(&ritz.residual).zip(&explicit).enumerate() {
        if theta <= 0.0 {
            // ν ≤ 0 means λ ≤ σ: fewer than `want` eigenvalues above σ were reachable.
            continue;
        }
        let rho = krylov_rho.max(explicit_rho);
        let kato = wanted.separation.and_then(|alpha| kato_temple(theta, rho, alpha));
        let bound = match kato {
            // ν ∈ [θ, θ + δ], λ = σ + 1/ν: |λ − (σ + 1/θ)| ≤ 1/θ − 1/(θ + δ).
            Some(delta) => delta / (theta * (theta + delta)),
            None if theta > rho => rho / (theta * (theta - rho)),
            None => f64::INFINITY,
        };
        out.push((sigma + 1.0 / theta, bound, ritz.vectors[n * c..n * (c + 1)].to_vec()));
    }
    out.sort_by(|a, b| a.0.total_cmp(&b.0));
    let error_bounds = out.iter().map(|o| o.1).collect();
    let values = out.iter().map(|o| o.0).collect();
    let vectors = out.into_iter().map(|o| o.2).collect();
    Found { pairs: EigenPairs { values, vectors }, error_bounds, applications: ritz.applications }
}

/// ‖B x_c − θ_c x_c‖_S for every Ritz pair (column-major vectors), B applied to the whole block.
fn explicit_residuals(
    pencil: &SymmetricPencil,
    apply: &dyn Fn(&[f64], &mut [f64]),
    theta: &[f64],
    vectors: &[f64],
) -> Vec<f64> {
    let n = pencil.dim();
    let mut r = vec![0.0; vectors.len()];
    apply(vectors, &mut r);
    for (c, &t) in theta.iter().enumerate() {
        for i in n * c..n * (c + 1) {
            r[i] -= t * vectors[i];
        }
    }
    let mut sr = vec![0.0; r.len()];
    pencil.s_mul(&r, &mut sr);
    (0..theta.len()).map(|c| dot(&r[n * c..n * (c + 1)], &sr[n * c..n * (c + 1)]).max(0.0).sqrt()).collect()
}
