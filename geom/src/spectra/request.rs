//! What a caller asks of a Jacobi pencil's spectrum (thesis Def. 159, §6.5) and the policy that
//! answers it: [`JacobiPencil::solve`] of a [`SpectrumRequest`].
//!
//! A request names the eigenpairs ([`Eigenpairs`]: none, the lowest `count` above a lower end, or a
//! window [lo, hi)), the index #{λ < −ε} (Def. 159's index: the number of negative eigenvalues,
//! ε > 0 separating it from the zero/near-zero ones, e.g. the full operator's tangential cluster)
//! and whether the eigenpairs are certified by inertia counts (Sylvester's law, one sparse LBLᵀ
//! per count; `crate::linalg::SymmetricPencil::count_below`). The policy:
//!
//! - **Index reuse.** With an index and the lowest eigenpairs above lo < −ε, the window
//!   [lo, −ε) is solved first from the index's count (λ₀ and the index from two factorizations
//!   in all); when it holds fewer than `count` eigenvalues the lowest `count` above lo are
//!   searched instead (window fallback), their window's end placed in a gap after the count-th;
//!   a window [lo, −ε) is answered from the index's count alone (no count at its upper end).
//! - **Nothing isolated above −ε.** Before the window fallback on the full operator, one count at
//!   +ε measures the tangential cluster [−ε, ε); when it holds two or more eigenvalues the
//!   request fails at once with an error naming `count` and what can be asked for (the
//!   index's eigenvalues), instead of a search into the cluster that exhausts its restarts.
//! - **Lower end below the spectrum.** [`LowerEnd::BelowSpectrum`] counts at lo = −1, −4, −16, …
//!   (at most [`BELOW_SPECTRUM_TRIES`] shifts) until #{λ < lo} = 0, then searches above it.
//! - **Uncertified.** `certify = false` asks for the lowest pairs from one factorization at lo
//!   and no count (`crate::linalg::lowest_eigenpairs_uncertified`, what ARPACK's shift-invert
//!   `eigsh` computes); only [`Eigenpairs::Lowest`] can be uncertified.

use super::certified::{CertifiedSpectrum, JacobiPencil};
use super::compute::OperatorChoice;
use crate::error::{GeomError, Result};
use crate::linalg::halves::join;
use crate::linalg::sparse::PARALLEL_FACTOR_MIN;
use crate::linalg::spectrum_slicing::{
    check_count, eigenpairs_below_count_from, lowest_eigenpairs_above_from, reliable_lower_count,
};
use crate::linalg::{lowest_eigenpairs_uncertified, EigenvalueCount, ShiftedLblt, SliceOptions};

/// Shifts [`LowerEnd::BelowSpectrum`] tries (−1 · 4ᵏ, k < 40: down to about −3·10²³).
pub const BELOW_SPECTRUM_TRIES: usize = 40;

/// Where the lowest eigenpairs of a request start.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum LowerEnd {
    /// λ ≥ lo (lo must not be an eigenvalue: an uncertain count there is an error).
    At(f64),
    /// Below the whole spectrum, found by counting (module doc).
    BelowSpectrum,
}

/// Which eigenpairs a request wants.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Eigenpairs {
    /// None: the index alone (one factorization, no eigensolve).
    None,
    /// The lowest `count` with λ ≥ lo; certified, more when the count-th belongs to a cluster.
    Lowest {
        /// Lower end lo.
        lo: LowerEnd,
        /// Eigenpairs wanted (≥ 1).
        count: usize,
    },
    /// Every eigenpair with lo ≤ λ < hi (certified only).
    Window {
        /// Lower end.
        lo: f64,
        /// Upper end (> lo).
        hi: f64,
    },
}

/// A request to [`JacobiPencil::solve`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpectrumRequest {
    /// The eigenpairs wanted.
    pub eigenpairs: Eigenpairs,
    /// ε ≥ 0 of the index #{λ < −ε}, or `None` for no index.
    pub index_epsilon: Option<f64>,
    /// Certify the eigenpairs' window by two inertia counts (else one factorization, no count).
    pub certify: bool,
    /// Controls of the sliced eigensolver.
    pub options: SliceOptions,
}

impl SpectrumRequest {
    /// The certified index #{λ < −ε} alone.
    pub fn index(epsilon: f64) -> Self {
        SpectrumRequest {
            eigenpairs: Eigenpairs::None,
            index_epsilon: Some(epsilon),
            certify: true,
            options: SliceOptions::default(),
        }
    }

    /// The certified lowest `count` eigenpairs above `lo`, without the index.
    pub fn lowest(lo: LowerEnd, count: usize) -> Self {
        SpectrumRequest {
            eigenpairs: Eigenpairs::Lowest { lo, count },
            index_epsilon: None,
            certify: true,
            options: SliceOptions::default(),
        }
    }

    /// The certified eigenpairs of [lo, hi), without the index.
    pub fn window(lo: f64, hi: f64) -> Self {
        SpectrumRequest { eigenpairs: Eigenpairs::Window { lo, hi }, ..Self::lowest(LowerEnd::BelowSpectrum, 1) }
    }

    /// The same request with the index #{λ < −ε} as well.
    pub fn with_index(self, epsilon: f64) -> Self {
        SpectrumRequest { index_epsilon: Some(epsilon), ..self }
    }

    /// The same request without the inertia counts of the eigenpairs' window.
    pub fn uncertified(self) -> Self {
        SpectrumRequest { certify: false, ..self }
    }

    /// Typed errors for a request that cannot be answered.
    fn check(&self) -> Result<()> {
        let invalid =
            |name, value: String, reason: &str| Err(GeomError::InvalidParameter { name, value, reason: reason.into() });
        if let Some(e) = self.index_epsilon {
            if !(e >= 0.0 && e.is_finite()) {
                return invalid("epsilon", e.to_string(), "must be finite and ≥ 0");
            }
        }
        match self.eigenpairs {
            Eigenpairs::None if self.index_epsilon.is_none() => {
                invalid("eigenpairs", "none".into(), "a request without eigenpairs needs the index")
            }
            Eigenpairs::Lowest { count: 0, .. } => invalid("count", "0".into(), "must be ≥ 1"),
            Eigenpairs::Lowest { lo: LowerEnd::At(lo), .. } if !lo.is_finite() => {
                invalid("lo", lo.to_string(), "must be finite")
            }
            Eigenpairs::Window { lo, hi } if !(lo.is_finite() && hi.is_finite() && lo < hi) => {
                invalid("window", format!("[{lo}, {hi})"), "needs finite lo < hi")
            }
            Eigenpairs::Window { .. } if !self.certify => {
                invalid("certify", "false".into(), "a window is found by its two counts: it is always certified")
            }
            _ => Ok(()),
        }
    }
}

/// The answer to a [`SpectrumRequest`].
#[derive(Debug, Clone, PartialEq)]
pub struct SpectrumSolution {
    /// Operator dimension (3n or n).
    pub dim: usize,
    /// Interior vertices n.
    pub interior_vertices: usize,
    /// The index count #{λ < −ε} (when asked for).
    pub index: Option<EigenvalueCount>,
    /// Eigenvalues ascending (empty for [`Eigenpairs::None`]).
    pub values: Vec<f64>,
    /// Residual bound on each |λ − true eigenvalue|.
    pub error_bounds: Vec<f64>,
    /// Normal fraction of each eigenvector (1 for the normal-only operator).
    pub normal_fractions: Vec<f64>,
    /// S-orthonormal eigenvectors (same order as `values`).
    pub vectors: Vec<Vec<f64>>,
    /// The counts of the eigenpairs' window (certified requests with eigenpairs).
    pub window: Option<WindowCounts>,
}

/// The inertia counts of a solved window [lower.shift, upper.shift).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WindowCounts {
    /// #{λ < lo}.
    pub lower: EigenvalueCount,
    /// #{λ < hi}.
    pub upper: EigenvalueCount,
    /// Both counts certified and the values are exactly upper.below − lower.below eigenvalues.
    pub certified: bool,
}

impl SpectrumSolution {
    /// #{λ < lo}: the position in the whole spectrum of the first value (0 when uncounted).
    pub fn offset(&self) -> usize {
        self.window.map_or(0, |w| w.lower.below)
    }
}

impl JacobiPencil {
    /// Answers `request` by the policy of the module doc (thesis §6.5: the index and the lowest
    /// eigenvalues of Def. 159's spectrum at sizes beyond the dense solver).
    pub fn solve(&self, request: &SpectrumRequest) -> Result<SpectrumSolution> {
        request.check()?;
        let (index, mut at_lo) = self.index_and_lower_end(request)?;
        let options = &request.options;
        let certified = match request.eigenpairs {
            Eigenpairs::None => None,
            // Index reuse: a window ending at −ε is counted at its upper end by the index.
            Eigenpairs::Window { lo, hi } => Some(match index {
                Some(upper) if upper.shift == hi => self.window_below_count(lo, upper, options)?,
                _ => self.window(lo, hi, options)?,
            }),
            Eigenpairs::Lowest { lo, count } => {
                let lo = match lo {
                    LowerEnd::At(lo) => lo,
                    LowerEnd::BelowSpectrum => self.lower_bound()?,
                };
                let count = count.min(self.pencil.dim());
                if !request.certify {
                    return self.uncertified(index, lo, count, options);
                }
                // Index reuse: the window [lo, −ε) from the index's count, if it holds `count`
                // (it holds at most index.below eigenvalues: fewer than `count` is known unsolved).
                let below_index = match (index, request.index_epsilon) {
                    (Some(upper), Some(e)) if lo < -e && upper.below >= count => {
                        let lower = self.lower_end(at_lo.take(), lo)?;
                        let w = eigenpairs_below_count_from(&self.pencil, lower, upper, options)?;
                        Some(self.spectrum(w)).filter(|w| w.values.len() >= count)
                    }
                    _ => None,
                };
                Some(match below_index {
                    Some(w) => w,
                    None => {
                        if let (Some(upper), Some(e)) = (index, request.index_epsilon) {
                            if lo < -e {
                                self.check_isolated_above_index(upper, e, count)?;
                            }
                        }
                        check_count(count, options)?;
                        let lower = self.lower_end(at_lo, lo)?;
                        let found = lowest_eigenpairs_above_from(&self.pencil, lower, count, options);
                        self.spectrum(found.map_err(|err| name_count(err, count))?)
                    }
                })
            }
        };
        Ok(self.solution(index, certified))
    }

    /// The index #{λ < −ε} (when asked for) and, for certified lowest eigenpairs above a given
    /// lo, the count and factor at lo: two independent factorizations, run by `join` (on two
    /// cores outside a rayon worker, one after the other inside one; the same values either way).
    /// Factors above `PARALLEL_FACTOR_MIN` entries are not held two at once: each is computed on
    /// two cores by itself (`linalg::sparse::factor_par`), and the factor at lo later.
    #[allow(clippy::type_complexity)]
    fn index_and_lower_end(
        &self,
        request: &SpectrumRequest,
    ) -> Result<(Option<EigenvalueCount>, Option<Result<(EigenvalueCount, ShiftedLblt<'_>)>>)> {
        let index = || request.index_epsilon.map(|e| self.index(e)).transpose();
        match request.eigenpairs {
            Eigenpairs::Lowest { lo: LowerEnd::At(lo), .. }
                if request.certify
                    && request.index_epsilon.is_some()
                    && self.pencil.factor_nnz() <= PARALLEL_FACTOR_MIN =>
            {
                let (index, lower) = join(index, || reliable_lower_count(&self.pencil, lo));
                Ok((index?, Some(lower)))
            }
            _ => Ok((index()?, None)),
        }
    }

    /// The count and factor at lo: `computed` by [`Self::index_and_lower_end`], else now.
    fn lower_end<'p>(
        &'p self,
        computed: Option<Result<(EigenvalueCount, ShiftedLblt<'p>)>>,
        lo: f64,
    ) -> Result<(EigenvalueCount, ShiftedLblt<'p>)> {
        computed.unwrap_or_else(|| reliable_lower_count(&self.pencil, lo))
    }

    /// The full operator's tangential eigenvalues accumulate at 0 (thesis §6.5: they fill
    /// [0, ∞) densely under refinement), so the lowest `count` above lo, past the index's
    /// window [lo, −ε), are searched only when [−ε, ε) holds at most one eigenvalue: one count
    /// at +ε decides it before any search (at 56 × 41 the catenoid's [−10⁻³, 10⁻³) holds 16 and a
    /// search for 4 of them exhausts its 200 restarts). The normal operator has no such cluster.
    fn check_isolated_above_index(&self, index: EigenvalueCount, epsilon: f64, count: usize) -> Result<()> {
        if self.operator != OperatorChoice::Full {
            return Ok(());
        }
        let (above, factor) = self.pencil.count_below(epsilon)?;
        drop(factor);
        let cluster = above.below.saturating_sub(index.below);
        if cluster < 2 {
            return Ok(());
        }
        Err(GeomError::InvalidParameter {
            name: "count",
            value: count.to_string(),
            reason: format!(
                "the index's window [lo, −ε) holds at most {} eigenvalue(s) and [−ε, ε) = [{:e}, {epsilon:e}) \
                 holds {cluster} (the tangential cluster): the eigenvalues above −ε are not isolated; ask for \
                 count ≤ {} (or leave count at its default: the index's eigenvalues), or use the normal operator",
                index.below,
                -epsilon,
                index.below.max(1),
            ),
        })
    }

    /// A lower end below the spectrum: the first of −1, −4, −16, … with #{λ < lo} = 0.
    fn lower_bound(&self) -> Result<f64> {
        let mut lo = -1.0;
        for _ in 0..BELOW_SPECTRUM_TRIES {
            if self.pencil.count_below(lo)?.0.below == 0 {
                return Ok(lo);
            }
            lo *= 4.0;
        }
        Err(GeomError::NotConverged {
            method: "lower bound of the spectrum",
            detail: format!("eigenvalues below every shift tried, down to {:e}", lo / 4.0),
        })
    }

    fn uncertified(
        &self,
        index: Option<EigenvalueCount>,
        lo: f64,
        count: usize,
        options: &SliceOptions,
    ) -> Result<SpectrumSolution> {
        let found = lowest_eigenpairs_uncertified(&self.pencil, lo, count, options)?;
        Ok(SpectrumSolution {
            dim: self.pencil.dim(),
            interior_vertices: self.interior_vertices,
            index,
            normal_fractions: found.pairs.vectors.iter().map(|x| self.normal_fraction(x)).collect(),
            values: found.pairs.values,
            vectors: found.pairs.vectors,
            error_bounds: found.error_bounds,
            window: None,
        })
    }

    fn solution(&self, index: Option<EigenvalueCount>, window: Option<CertifiedSpectrum>) -> SpectrumSolution {
        let Some(w) = window else {
            return SpectrumSolution {
                dim: self.pencil.dim(),
                interior_vertices: self.interior_vertices,
                index,
                values: Vec::new(),
                error_bounds: Vec::new(),
                normal_fractions: Vec::new(),
                vectors: Vec::new(),
                window: None,
            };
        };
        SpectrumSolution {
            dim: w.dim,
            interior_vertices: w.interior_vertices,
            index,
            values: w.values,
            error_bounds: w.error_bounds,
            normal_fractions: w.normal_fractions,
            vectors: w.vectors,
            window: Some(WindowCounts { lower: w.lower, upper: w.upper, certified: w.certified }),
        }
    }
}

/// A search for the lowest `count` that did not converge, with what can be asked instead.
fn name_count(err: GeomError, count: usize) -> GeomError {
    match err {
        GeomError::NotConverged { method, detail } => GeomError::NotConverged {
            method,
            detail: format!(
                "{detail} (searching the lowest count = {count} eigenpairs; ask for fewer, or for a window whose \
                 ends lie in gaps of the spectrum)"
            ),
        },
        e => e,
    }
}
