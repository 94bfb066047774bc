//! Eigenvalue counts of a symmetric pencil (Q, S), S SPD, by Sylvester's law of inertia (used for
//! the certified counts of thesis Def. 159's spectrum, §6.4–6.5).
//!
//! Q − σS = P L B Lᵀ Pᵀ with L unit lower triangular and B block diagonal (1 × 1 and 2 × 2 blocks)
//! is congruent to B, so by Sylvester the number of negative eigenvalues of Q − σS — which is the
//! number of eigenvalues λ < σ of Q x = λ S x, since S^{-1/2}(Q − σS)S^{-1/2} = S^{-1/2}QS^{-1/2} − σI
//! is congruent to Q − σS — is the number of negative eigenvalues of B: one per 1 × 1 block d < 0,
//! one per 2 × 2 block of negative determinant, two per 2 × 2 block of positive determinant and
//! negative trace.
//!
//! **Factorization.** faer 0.24's sparse `factorize_numeric_intranode_lblt` is used with a
//! *forced supernodal* symbolic structure (AMD ordering). Two facts from its source decide this:
//! (1) on a *simplicial* symbolic structure it silently falls back to LDLᵀ *without pivoting* and
//! discards the zero-pivot error, so a zero or tiny pivot gives inf/NaN or a wrong sign with no
//! report — never usable for inertia; (2) on a supernodal structure it runs Bunch–Kaufman
//! (partial + diagonal pivoting) *inside* each supernode but cannot delay a pivot to a later
//! supernode, so a tiny pivot at the end of a supernode is accepted and the element growth is not
//! bounded as in dense Bunch–Kaufman. The computed factors are therefore those of a nearby matrix
//! Â = A + E, with ‖E‖ small only when growth was modest, and the count is *checked*, not assumed.
//!
//! **Check (Weyl).** inertia(A) = inertia(Â) whenever ‖E‖₂ < min |μᵢ(Â)|, the smallest eigenvalue
//! modulus of the (standard) matrix Â. Both sides are estimated from a few block Lanczos steps on
//! Â⁻¹ in the Euclidean inner product ([`CHECK_STEPS`] blocks of [`CHECK_BLOCK`] columns: one
//! multi-column solve per step, which costs little more than a single one because the solve is
//! bound by reading the factor): every column computes x = Â⁻¹v for a unit v, and
//! ‖v − A x‖/‖x‖ = ‖E x‖/‖x‖ + O(u‖A‖) probes E in the directions Â⁻¹ amplifies, i.e. along the
//! eigenvectors of small |μ| that decide the count; the largest Ritz value θ of Â⁻¹ gives the
//! estimate 1/θ ≥ min|μ| (exact for the converged extreme Ritz value). The count is reported
//! *certified* when 1/θ > [`SAFETY`] · max(max probe, √n·u·‖A‖₁). This is an a-posteriori test
//! in floating point with estimated norms, not interval arithmetic: it turns a shift at (or within
//! rounding of) an eigenvalue, or a factorization with large growth, into an *uncertain* count,
//! and it does not claim more.
//!
//! **LDLᵀ shortcut.** Bunch–Kaufman costs ≈ 1.7 supernodal LLᵀ here (measured on the 3·10⁵-unknown
//! catenoid). [`SymmetricPencil::count_below`] therefore first factors Q − σS = L D Lᵀ *without*
//! pivoting (faer's supernodal LDLᵀ, the cost of an LLᵀ) and reads the inertia off D. Without
//! pivoting the element growth is unbounded, so this factor is only used when it passes the very
//! same Weyl check (its backward error is probed, not assumed); otherwise — or on a zero pivot — the
//! LBLᵀ is computed and checked as before. The count is that of a factor that passed the check.
//!
//! **SPD shortcut.** Where Q − σS is expected to be positive definite (σ below the spectrum, e.g.
//! the lower end of a window), [`SymmetricPencil::count_below_prefer_spd`] first tries a plain
//! supernodal LLᵀ on the same symbolic structure: when it succeeds the factored matrix is SPD
//! (inertia (0, 0, n), Cholesky's backward error is bounded without growth), it is cheaper than
//! LBLᵀ and its solves are too; when a pivot is not positive it falls back to LBLᵀ. The Weyl check
//! is the same for both.

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::perm::PermRef;
use faer::sparse::linalg::cholesky::{
    factorize_symbolic_cholesky, CholeskySymbolicParams, IntranodeLbltRef, LdltRef, LltRef, SymbolicCholesky,
    SymbolicCholeskyRaw, SymmetricOrdering,
};
use faer::sparse::linalg::SupernodalThreshold;
use faer::sparse::{SparseColMatRef, SymbolicSparseColMat, SymbolicSparseColMatRef};
use faer::{Conj, Mat, MatMut, Par, Side};

use super::halves::{column_halves, join};
use super::krylov::{dot, start_vector, symmetric_eigenvalues};
use super::nested_dissection::{inverse, nested_dissection};
use super::SparseMatrix;
use crate::error::{GeomError, Result};
use crate::linalg::Triplet;

/// Margin between the estimated gap min|μ(Â)| and the estimated backward error ‖E‖ required for a
/// certified count (covers the estimates being estimates: a probe underestimates ‖E‖ by at most the
/// factor by which its direction misses E's dominant singular vector, which rounding makes random).
pub const SAFETY: f64 = 100.0;

/// Block Lanczos steps on Â⁻¹ used by the check (each one block triangular solve of
/// [`CHECK_BLOCK`] columns and one block product with A).
pub const CHECK_STEPS: usize = 2;

/// Columns per block of the check: a solve with the large factor is memory-bound (it reads the
/// factor twice whatever the number of columns), so 2 solves of 4 columns cost far less than 8
/// single ones and probe E in as many directions.
pub const CHECK_BLOCK: usize = 4;

/// Numbers of negative, zero and positive eigenvalues of a symmetric matrix.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Inertia {
    /// Negative eigenvalues.
    pub negative: usize,
    /// Exactly zero pivots (a singular factor).
    pub zero: usize,
    /// Positive eigenvalues.
    pub positive: usize,
}

/// The number of eigenvalues of Q x = λ S x below a shift σ, with the evidence for it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EigenvalueCount {
    /// The shift σ.
    pub shift: f64,
    /// #{λ < σ} = negative eigenvalues of the computed factor of Q − σS.
    pub below: usize,
    /// True when the check of the module doc passed (and no pivot was zero).
    pub certified: bool,
    /// Estimated backward error ‖E‖ of the factorization (largest probe, floor included).
    pub backward_error: f64,
    /// Estimated smallest |μ| of Q − σS (standard eigenvalue; 0 when singular).
    pub gap: f64,
}

/// A numeric factorization without pivoting on a symbolic structure (`sparse::numeric_llt` or
/// `sparse::numeric_ldlt`): the factor values, or `None` on a bad pivot.
type NumericFactor = fn(&SymbolicCholesky<usize>, SparseColMatRef<'_, usize, f64>) -> Option<Vec<f64>>;

/// The pencil (Q, S) on the union of their sparsity patterns, with one symbolic LBLᵀ analysis
/// (fill-reducing ordering: [`FillOrdering`], supernodal) shared by every shift.
#[derive(Debug)]
pub struct SymmetricPencil {
    n: usize,
    pattern: SymbolicSparseColMat<usize>,
    q: Vec<f64>,
    s: Vec<f64>,
    /// S on its own pattern (for S-products: the full operator's S = M ⊗ I₃ has a ninth of the
    /// union pattern's entries; the nonzero terms are summed in the same order either way).
    s_own: SparseMatrix,
    symbolic: SymbolicCholesky<usize>,
    ordering: FillOrdering,
}

/// Fewest unknowns at which [`SymmetricPencil`] also tries METIS' nested dissection: below it the
/// factor is small (AMD: 0.81 M entries at 8 448 unknowns, METIS 7 % fewer), so the second
/// ordering and analysis buy little, and AMD alone keeps small problems' rounding fixed.
pub const NESTED_DISSECTION_MIN: usize = 20_000;

/// Which orderings [`SymmetricPencil::with_orderings`] analyses.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum OrderingsTried {
    /// AMD alone.
    Amd,
    /// Both; the smaller factor is kept.
    Both,
    /// Nested dissection alone.
    #[cfg_attr(not(test), allow(dead_code))]
    Dissection,
}

/// The fill-reducing ordering of a pencil's symbolic factorization: the one with fewer factor
/// entries, by the exact counts of both symbolic factorizations.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FillOrdering {
    /// Approximate minimum degree (faer's).
    Amd,
    /// METIS' multilevel nested dissection of the vertex graph (`nested_dissection`).
    NestedDissection,
}

impl SymmetricPencil {
    /// Q and S (n × n, symmetric, full storage) from triplets; S must be SPD for the counts to
    /// mean eigenvalues of S⁻¹Q (not checked here; the Cholesky of S in the dense solver is).
    pub fn from_triplets(n: usize, q: &[Triplet], s: &[Triplet]) -> Result<Self> {
        let tried = if n >= NESTED_DISSECTION_MIN { OrderingsTried::Both } else { OrderingsTried::Amd };
        Self::with_orderings(n, q, s, tried)
    }

    /// [`SymmetricPencil::from_triplets`] with the orderings `tried`.
    pub(crate) fn with_orderings(n: usize, q: &[Triplet], s: &[Triplet], tried: OrderingsTried) -> Result<Self> {
        if n == 0 {
            return Err(GeomError::InvalidParameter {
                name: "n",
                value: "0".into(),
                reason: "the pencil needs at least one unknown".into(),
            });
        }
        let (q, s) = join(|| SparseMatrix::from_triplets(n, q), || SparseMatrix::from_triplets(n, s));
        let (q, s) = (q?, s?);
        let (col_ptr, row_idx, qv, sv) = merge_patterns(&q, &s);
        let pattern = SymbolicSparseColMat::new_checked(n, n, col_ptr, None, row_idx);
        let params = CholeskySymbolicParams {
            supernodal_flop_ratio_threshold: SupernodalThreshold::FORCE_SUPERNODAL,
            ..Default::default()
        };
        let analyse = |ordering: SymmetricOrdering<'_, usize>| {
            factorize_symbolic_cholesky(pattern.as_ref(), Side::Lower, ordering, params)
                .map_err(|e| GeomError::LinearAlgebra(format!("symbolic LBLᵀ: {e:?}")))
        };
        // The two orderings and their symbolic factorizations are independent: two cores.
        let (amd, dissected) = join(
            || analyse(SymmetricOrdering::Amd),
            || {
                (tried != OrderingsTried::Amd).then(|| {
                    let forward = nested_dissection(n, pattern.col_ptr(), pattern.row_idx())?;
                    let inv = inverse(&forward);
                    analyse(SymmetricOrdering::Custom(faer::perm::PermRef::new_checked(&forward, &inv, n)))
                })
            },
        );
        let (mut symbolic, mut ordering) = (amd?, FillOrdering::Amd);
        if let Some(dissected) = dissected.transpose()? {
            if tried == OrderingsTried::Dissection || dissected.len_val() < symbolic.len_val() {
                (symbolic, ordering) = (dissected, FillOrdering::NestedDissection);
            }
        }
        Ok(SymmetricPencil { n, pattern, q: qv, s: sv, s_own: s, symbolic, ordering })
    }

    /// Dimension n.
    pub fn dim(&self) -> usize {
        self.n
    }

    /// Stored entries of the (union) pattern.
    pub fn nnz(&self) -> usize {
        self.q.len()
    }

    /// Stored entries of one LBLᵀ factor.
    pub fn factor_nnz(&self) -> usize {
        self.symbolic.len_val()
    }

    /// The fill-reducing ordering chosen.
    pub fn ordering(&self) -> FillOrdering {
        self.ordering
    }

    fn pattern(&self) -> SymbolicSparseColMatRef<'_, usize> {
        self.pattern.as_ref()
    }

    /// Values of Q − σS on the pattern.
    fn shifted_values(&self, sigma: f64) -> Vec<f64> {
        self.q.iter().zip(&self.s).map(|(q, s)| q - sigma * s).collect()
    }

    /// Y = M X for the symmetric M with values `vals` on the (symmetric) pattern, X with columns
    /// of length n (column-major): y_j = Σᵢ M_ij x_i over column j (a gather, Mᵀ = M), the
    /// pattern read once for the whole block (as [`SparseMatrix::mul_block_symmetric`]).
    fn mul(&self, vals: &[f64], x: &[f64], y: &mut [f64]) {
        super::sparse::gather_block(self.pattern.col_ptr(), self.pattern.row_idx(), vals, x, y);
    }

    /// Y = S X for a block X of columns (column-major, length n each); sequential, deterministic.
    pub fn s_mul(&self, x: &[f64], y: &mut [f64]) {
        self.s_own.mul_block_symmetric(x, y);
    }

    /// Y = Q X likewise.
    pub fn q_mul(&self, x: &[f64], y: &mut [f64]) {
        self.mul(&self.q, x, y);
    }

    /// LBLᵀ of Q − σS (no check; see [`SymmetricPencil::count_below`]).
    pub fn factor_at(&self, sigma: f64) -> Result<ShiftedLblt<'_>> {
        if !sigma.is_finite() {
            return Err(GeomError::InvalidParameter {
                name: "sigma",
                value: sigma.to_string(),
                reason: "must be finite".into(),
            });
        }
        let n = self.n;
        let vals = self.shifted_values(sigma);
        let a = SparseColMatRef::new(self.pattern(), &vals);
        let mut values = vec![0.0; self.symbolic.len_val()];
        let mut subdiag = vec![0.0; n];
        let mut fwd = vec![0usize; n];
        let mut inv = vec![0usize; n];
        let par = super::sparse::factor_par(&self.symbolic);
        let params = Default::default();
        let mut buf = MemBuffer::new(self.symbolic.factorize_numeric_intranode_lblt_scratch::<f64>(par, params));
        self.symbolic.factorize_numeric_intranode_lblt(
            &mut values,
            &mut subdiag,
            &mut fwd,
            &mut inv,
            a,
            Side::Lower,
            par,
            MemStack::new(&mut buf),
            params,
        );
        drop(vals);
        let kind = Kind::Lblt(Pivots { subdiag, fwd, inv });
        Ok(ShiftedLblt { pencil: self, sigma, values, kind, log: Default::default() })
    }

    /// The factor values of Q − σS by `numeric` with parallelism `par` (for the tests of
    /// `sparse::factor_par`).
    #[cfg(test)]
    pub(crate) fn numeric_with(&self, sigma: f64, numeric: super::sparse::NumericWith, par: Par) -> Option<Vec<f64>> {
        numeric(&self.symbolic, SparseColMatRef::new(self.pattern(), &self.shifted_values(sigma)), par)
    }

    /// LLᵀ of Q − σS, or `None` when a pivot is not positive (Q − σS numerically not SPD).
    pub fn factor_spd_at(&self, sigma: f64) -> Result<Option<ShiftedLblt<'_>>> {
        self.factor_unpivoted_at(sigma, super::sparse::numeric_llt, Kind::Llt)
    }

    /// LDLᵀ of Q − σS without pivoting (supernodal, as cheap as LLᵀ), or `None` on a zero pivot.
    /// Not backward stable for an indefinite matrix in general: use it only with the check
    /// ([`SymmetricPencil::count_below`] falls back to LBLᵀ when the check fails).
    pub fn factor_ldlt_at(&self, sigma: f64) -> Result<Option<ShiftedLblt<'_>>> {
        self.factor_unpivoted_at(sigma, super::sparse::numeric_ldlt, Kind::Ldlt)
    }

    /// Q − σS factored without pivoting by `numeric` (LLᵀ or LDLᵀ on the shared symbolic
    /// structure), or `None` when it meets a bad pivot; a non-finite σ goes to [`Self::factor_at`]
    /// for its typed error.
    fn factor_unpivoted_at(&self, sigma: f64, numeric: NumericFactor, kind: Kind) -> Result<Option<ShiftedLblt<'_>>> {
        if !sigma.is_finite() {
            return self.factor_at(sigma).map(Some);
        }
        let vals = self.shifted_values(sigma);
        let values = numeric(&self.symbolic, SparseColMatRef::new(self.pattern(), &vals));
        Ok(values.map(|values| ShiftedLblt { pencil: self, sigma, values, kind, log: Default::default() }))
    }

    /// Like [`SymmetricPencil::count_below`], trying LLᵀ first (see the module doc's SPD shortcut).
    pub fn count_below_prefer_spd(&self, sigma: f64) -> Result<(EigenvalueCount, ShiftedLblt<'_>)> {
        match self.factor_spd_at(sigma)? {
            Some(factor) => {
                let count = factor.checked_count()?;
                Ok((count, factor))
            }
            None => self.count_below(sigma),
        }
    }

    /// #{λ < σ} with the check of the module doc; also returns the factor (for shift-invert at σ).
    /// An LDLᵀ without pivoting is tried first (see the module doc's LDLᵀ shortcut); when it meets
    /// a zero or non-finite pivot or its count fails the check, the LBLᵀ is computed and checked.
    pub fn count_below(&self, sigma: f64) -> Result<(EigenvalueCount, ShiftedLblt<'_>)> {
        if let Some(factor) = self.factor_ldlt_at(sigma)? {
            if let Ok(count) = factor.checked_count() {
                if count.certified {
                    return Ok((count, factor));
                }
            }
        }
        self.count_below_lblt(sigma)
    }

    /// #{λ < σ} from the Bunch–Kaufman LBLᵀ and the check (no LDLᵀ attempt).
    pub fn count_below_lblt(&self, sigma: f64) -> Result<(EigenvalueCount, ShiftedLblt<'_>)> {
        let factor = self.factor_at(sigma)?;
        let count = factor.checked_count()?;
        Ok((count, factor))
    }
}

/// Union of the patterns of two CSC matrices (rows sorted in each column), with both value arrays
/// on it (0 where a matrix has no entry).
fn merge_patterns(q: &SparseMatrix, s: &SparseMatrix) -> (Vec<usize>, Vec<usize>, Vec<f64>, Vec<f64>) {
    let (a, b) = (q.faer().as_ref(), s.faer().as_ref());
    let n = q.dim();
    let mut col_ptr = Vec::with_capacity(n + 1);
    let cap = a.compute_nnz().max(b.compute_nnz());
    let (mut rows, mut qv, mut sv) = (Vec::with_capacity(cap), Vec::with_capacity(cap), Vec::with_capacity(cap));
    col_ptr.push(0);
    for j in 0..n {
        let (ra, va) = (a.row_idx_of_col_raw(j), a.val_of_col(j));
        let (rb, vb) = (b.row_idx_of_col_raw(j), b.val_of_col(j));
        let (mut x, mut y) = (0, 0);
        while x < ra.len() || y < rb.len() {
            let ia = ra.get(x).copied().unwrap_or(usize::MAX);
            let ib = rb.get(y).copied().unwrap_or(usize::MAX);
            let i = ia.min(ib);
            rows.push(i);
            qv.push(if ia == i { va[x] } else { 0.0 });
            sv.push(if ib == i { vb[y] } else { 0.0 });
            x += usize::from(ia == i);
            y += usize::from(ib == i);
        }
        col_ptr.push(rows.len());
    }
    (col_ptr, rows, qv, sv)
}

/// P L B Lᵀ Pᵀ of Q − σS (faer intranodal Bunch–Kaufman, supernodal), or its LLᵀ (B = I, no
/// pivoting) when it came from [`SymmetricPencil::factor_spd_at`].
#[derive(Debug)]
pub struct ShiftedLblt<'p> {
    pencil: &'p SymmetricPencil,
    sigma: f64,
    values: Vec<f64>,
    kind: Kind,
    /// Probes recorded by the solves themselves (see [`ShiftedLblt::probe_solves`]).
    log: std::sync::Mutex<SolveLog>,
}

/// Evidence for the check gathered from solves the caller does anyway: the largest
/// ‖b − A x‖/‖x‖ (backward-error probe) and the largest ‖x‖/‖b‖ (≤ ‖Â⁻¹‖ = 1/min|μ(Â)|).
#[derive(Debug, Default)]
struct SolveLog {
    /// [`ShiftedLblt::probe_solves`] was called.
    enabled: bool,
    /// Columns still to be probed.
    left: usize,
    /// Columns probed.
    probed: usize,
    eta: f64,
    inverse_norm: f64,
}

/// Which factorization the values hold.
#[derive(Debug)]
enum Kind {
    /// L Lᵀ (B = I).
    Llt,
    /// L D Lᵀ without pivoting (B = D diagonal, on L's diagonal).
    Ldlt,
    /// Bunch–Kaufman: B's subdiagonal and the intranodal pivoting permutation.
    Lblt(Pivots),
}

#[derive(Debug)]
struct Pivots {
    subdiag: Vec<f64>,
    fwd: Vec<usize>,
    inv: Vec<usize>,
}

impl ShiftedLblt<'_> {
    /// The shift σ.
    pub fn shift(&self) -> f64 {
        self.sigma
    }

    /// Inertia of B (= of the factored matrix P L B Lᵀ Pᵀ), or an error when a pivot is not finite.
    pub fn inertia(&self) -> Result<Inertia> {
        let no_subdiag = vec![0.0; self.pencil.n];
        let subdiag = match &self.kind {
            Kind::Llt => return Ok(Inertia { negative: 0, zero: 0, positive: self.pencil.n }),
            Kind::Ldlt => &no_subdiag,
            Kind::Lblt(pivots) => &pivots.subdiag,
        };
        let SymbolicCholeskyRaw::Supernodal(sym) = self.pencil.symbolic.raw() else {
            return Err(GeomError::LinearAlgebra("LBLᵀ needs a supernodal structure".into()));
        };
        let mut out = Inertia { negative: 0, zero: 0, positive: 0 };
        let mut add = |v: f64| match v.partial_cmp(&0.0) {
            Some(std::cmp::Ordering::Less) => out.negative += 1,
            Some(std::cmp::Ordering::Greater) => out.positive += 1,
            _ => out.zero += 1,
        };
        for s in 0..sym.n_supernodes() {
            let start = sym.supernode_begin()[s];
            let ncols = sym.supernode_end()[s] - start;
            let nrows = sym.nnz_per_super()[s] + ncols;
            let offset = sym.col_ptr_for_val()[s];
            let d = |j: usize| self.values[offset + j * nrows + j];
            let mut j = 0;
            while j < ncols {
                let e = subdiag[start + j];
                if !(d(j).is_finite() && e.is_finite()) {
                    return Err(GeomError::LinearAlgebra(format!(
                        "LBLᵀ of Q − σS (σ = {}) produced a non-finite pivot",
                        self.sigma
                    )));
                }
                if e == 0.0 {
                    add(d(j));
                    j += 1;
                } else {
                    // [a e; e c]: eigenvalues of the signs of the roots of t² − (a + c)t + (ac − e²).
                    let (a, c) = (d(j), d(j + 1));
                    let det = a * c - e * e;
                    if det < 0.0 {
                        add(-1.0);
                        add(1.0);
                    } else {
                        add(a + c);
                        add(if det > 0.0 { a + c } else { 0.0 });
                    }
                    j += 2;
                }
            }
        }
        Ok(out)
    }

    /// Makes the next `columns` solved columns double as the check's probes (each one product
    /// with Q and one with S on top of its solve), for [`ShiftedLblt::count_from_solves`].
    pub(crate) fn probe_solves(&self, columns: usize) {
        let mut log = self.log.lock().expect("solve log");
        *log = SolveLog { enabled: true, left: columns, ..Default::default() };
    }

    /// The count with the check of the module doc, its evidence taken from the probed solves of
    /// the caller (e.g. the shift-invert Krylov search, whose right-hand sides S v converge to
    /// the directions Â⁻¹ amplifies) instead of a Lanczos run of its own: backward error = the
    /// largest probe ‖b − A x‖/‖x‖ (floor included), gap = 1/max ‖x‖/‖b‖. With no probed
    /// column it is [`ShiftedLblt::checked_count`]; `None` when probing was never asked for.
    pub(crate) fn count_from_solves(&self) -> Result<Option<EigenvalueCount>> {
        let (enabled, probed, eta, inverse_norm) = {
            let log = self.log.lock().expect("solve log");
            (log.enabled, log.probed, log.eta, log.inverse_norm)
        };
        if !enabled {
            return Ok(None);
        }
        if probed == 0 {
            return self.checked_count().map(Some);
        }
        let inertia = self.inertia()?;
        let backward_error = eta.max(self.rounding_floor());
        let gap = if inverse_norm > 0.0 { 1.0 / inverse_norm } else { f64::INFINITY };
        let certified = inertia.zero == 0 && gap.is_finite() && gap > SAFETY * backward_error;
        Ok(Some(EigenvalueCount { shift: self.sigma, below: inertia.negative, certified, backward_error, gap }))
    }

    /// √n · u · ‖A‖₁: the backward error no probe can resolve.
    fn rounding_floor(&self) -> f64 {
        let p = self.pencil;
        let cp = p.pattern.col_ptr();
        let norm1 = (0..p.n)
            .map(|j| (cp[j]..cp[j + 1]).map(|k| (p.q[k] - self.sigma * p.s[k]).abs()).sum::<f64>())
            .fold(0.0, f64::max);
        (p.n as f64).sqrt() * f64::EPSILON * norm1
    }

    /// Records the probes of the solved columns `x` of right-hand sides `b`.
    fn record(&self, b: &[f64], x: &[f64]) {
        let n = self.pencil.n;
        let mut log = self.log.lock().expect("solve log");
        let probed = (x.len() / n).min(log.left);
        let (mut qx, mut sx) = (vec![0.0; n * probed], vec![0.0; n * probed]);
        self.pencil.q_mul(&x[..n * probed], &mut qx);
        self.pencil.s_mul(&x[..n * probed], &mut sx);
        let products = qx.chunks_exact(n).zip(sx.chunks_exact(n));
        for ((bc, xc), (qx, sx)) in b.chunks_exact(n).zip(x.chunks_exact(n)).zip(products) {
            let r = (0..n).map(|i| (bc[i] - (qx[i] - self.sigma * sx[i])).powi(2)).sum::<f64>().sqrt();
            let (xn, bn) = (dot(xc, xc).sqrt(), dot(bc, bc).sqrt());
            log.eta = log.eta.max(if xn > 0.0 { r / xn } else { f64::INFINITY });
            log.inverse_norm = log.inverse_norm.max(if bn > 0.0 { xn / bn } else { 0.0 });
            if !xn.is_finite() {
                log.inverse_norm = f64::INFINITY;
            }
            log.left -= 1;
            log.probed += 1;
        }
    }

    /// Solves (Q − σS) X = B in place for a block of columns (column-major, length n each).
    pub fn solve_in_place(&self, b: &mut [f64]) {
        self.solve_in_place_with(b, false);
    }

    /// [`ShiftedLblt::solve_in_place`], as two column halves when `split` (the Krylov option
    /// `split_solves`: on two cores outside a rayon pool; the results differ in the last bits).
    pub(crate) fn solve_in_place_with(&self, b: &mut [f64], split: bool) {
        let probing = self.log.lock().expect("solve log").left > 0;
        let rhs = probing.then(|| b.to_vec());
        if split {
            column_halves(b, self.pencil.n, |half| self.solve_unprobed(half));
        } else {
            self.solve_unprobed(b);
        }
        if let Some(rhs) = rhs {
            self.record(&rhs, b);
        }
    }

    fn solve_unprobed(&self, b: &mut [f64]) {
        let n = self.pencil.n;
        let k = b.len() / n;
        let symbolic = &self.pencil.symbolic;
        let par = Par::Seq;
        let mut buf = MemBuffer::new(symbolic.solve_in_place_scratch::<f64>(k, par));
        let rhs = MatMut::from_column_major_slice_mut(b, n, k);
        let stack = MemStack::new(&mut buf);
        match &self.kind {
            Kind::Lblt(p) => {
                let perm = PermRef::new_checked(&p.fwd, &p.inv, n);
                let lblt = IntranodeLbltRef::new(symbolic, &self.values, &p.subdiag, perm);
                lblt.solve_in_place_with_conj(Conj::No, rhs, par, stack);
            }
            Kind::Ldlt => LdltRef::new(symbolic, &self.values).solve_in_place_with_conj(Conj::No, rhs, par, stack),
            Kind::Llt => LltRef::new(symbolic, &self.values).solve_in_place_with_conj(Conj::No, rhs, par, stack),
        }
    }

    /// The count #{λ < σ} with the Weyl check of the module doc.
    pub fn checked_count(&self) -> Result<EigenvalueCount> {
        self.checked_count_with(CHECK_BLOCK, CHECK_STEPS)
    }

    /// [`ShiftedLblt::checked_count`] with a check of `steps` block Lanczos steps of `block`
    /// columns instead of the default `CHECK_STEPS` × `CHECK_BLOCK` (2 × 4) (e.g. to compare the
    /// estimates of a longer check).
    pub fn checked_count_with(&self, block: usize, steps: usize) -> Result<EigenvalueCount> {
        let inertia = self.inertia()?;
        let (backward_error, gap) = self.probe_with(block, steps)?;
        let certified = inertia.zero == 0 && gap.is_finite() && gap > SAFETY * backward_error;
        Ok(EigenvalueCount { shift: self.sigma, below: inertia.negative, certified, backward_error, gap })
    }

    /// (estimated ‖E‖, estimated min|μ(Â)|) from `steps` block Lanczos steps of `block` columns
    /// on Â⁻¹ (module doc): `steps` block solves probe E in `block · steps` directions and give a
    /// Krylov space of that dimension.
    fn probe_with(&self, block: usize, steps: usize) -> Result<(f64, f64)> {
        let p = self.pencil;
        let n = p.n;
        let vals = p.shifted_values(self.sigma);
        let mut eta = self.rounding_floor();
        let b = block.clamp(1, n);
        let steps = steps.max(1).min(n / b).max(1);
        let dim = b * steps;
        // Orthonormal basis columns; the first block random (orthonormalized like the later ones).
        let mut basis: Vec<Vec<f64>> = Vec::with_capacity(dim + b);
        let start = start_vector(n * b, 0x5DEE_CE66_D1CE_4E5B);
        let mut t = Mat::<f64>::zeros(dim + b, dim + b);
        let mut block_cols: Vec<Vec<f64>> = start.chunks_exact(n).map(<[f64]>::to_vec).collect();
        if !orthonormalize_new(&mut basis, &mut block_cols, &mut t, 0) {
            return Ok((eta, f64::INFINITY));
        }
        let mut used = 0;
        let (mut x, mut ax) = (vec![0.0; n * b], vec![0.0; n * b]);
        for step in 0..steps {
            let first = step * b;
            for (c, col) in x.chunks_exact_mut(n).enumerate() {
                col.copy_from_slice(&basis[first + c]);
            }
            self.solve_in_place(&mut x);
            p.mul(&vals, &x, &mut ax);
            for c in 0..b {
                let (xc, axc, v) = (&x[n * c..n * (c + 1)], &ax[n * c..n * (c + 1)], &basis[first + c]);
                let xnorm = dot(xc, xc).sqrt();
                if !xnorm.is_finite() {
                    return Ok((f64::INFINITY, 0.0));
                }
                let r = v.iter().zip(axc).map(|(a, b)| (a - b) * (a - b)).sum::<f64>().sqrt();
                eta = eta.max(r / xnorm);
            }
            used = first + b;
            if step + 1 == steps {
                // The last block's projection coefficients: T[i, first + c] = v_iᵀ x_c.
                for c in 0..b {
                    for i in 0..used {
                        t[(i, first + c)] = dot(&basis[i], &x[n * c..n * (c + 1)]);
                    }
                }
                break;
            }
            let mut cols: Vec<Vec<f64>> = x.chunks_exact(n).map(<[f64]>::to_vec).collect();
            // X ⟂ basis (twice), the coefficients fill T's columns of this block.
            for (c, col) in cols.iter_mut().enumerate() {
                for _ in 0..2 {
                    for (i, v) in basis.iter().enumerate() {
                        let coef = dot(v, col);
                        t[(i, first + c)] += coef;
                        col.iter_mut().zip(v).for_each(|(a, b)| *a -= coef * b);
                    }
                }
            }
            if !orthonormalize_new(&mut basis, &mut cols, &mut t, first) {
                break; // (numerically) invariant subspace: T is exact on it
            }
        }
        let mut ts = Mat::<f64>::zeros(used, used);
        for i in 0..used {
            for j in 0..used {
                ts[(i, j)] = 0.5 * (t[(i, j)] + t[(j, i)]);
            }
        }
        let theta = symmetric_eigenvalues(ts.as_ref())?.into_iter().map(f64::abs).fold(0.0, f64::max);
        Ok((eta, if theta > 0.0 { 1.0 / theta } else { f64::INFINITY }))
    }
}

/// Orthonormalizes `cols` (already ⟂ `basis`) among themselves by modified Gram–Schmidt (twice)
/// and appends them to `basis`; the coupling R (cols = new · R) goes to T[len + q, first + c].
/// False, with nothing appended, when a column vanishes (relative 1e-14): the space is invariant.
fn orthonormalize_new(basis: &mut Vec<Vec<f64>>, cols: &mut [Vec<f64>], t: &mut Mat<f64>, first: usize) -> bool {
    let len = basis.len();
    for c in 0..cols.len() {
        let before = dot(&cols[c], &cols[c]).sqrt();
        let (done, rest) = cols.split_at_mut(c);
        let col = &mut rest[0];
        for _ in 0..2 {
            for (q, v) in done.iter().enumerate() {
                let coef = dot(v, col);
                if len > 0 {
                    t[(len + q, first + c)] += coef;
                }
                col.iter_mut().zip(v).for_each(|(a, b)| *a -= coef * b);
            }
        }
        let norm = dot(col, col).sqrt();
        if !(norm > 1e-14 * before && norm.is_finite()) {
            return false;
        }
        col.iter_mut().for_each(|a| *a /= norm);
        if len > 0 {
            t[(len + c, first + c)] = norm;
        }
    }
    basis.extend(cols.iter().cloned());
    true
}
