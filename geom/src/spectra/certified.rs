//! Certified spectra and index of the discrete Jacobi operator S⁻¹Q (thesis Def. 157/159, §6.5)
//! for meshes beyond the dense solver: eigenvalue counts by Sylvester's law of inertia (one sparse
//! LBLᵀ of Q − σS each, [`crate::linalg::SymmetricPencil::count_below`]) and eigenpairs by spectrum
//! slicing ([`crate::linalg::lowest_eigenpairs_above`]).
//!
//! The index (number of negative eigenvalues) is #{λ < −ε} from the single factorization of
//! Q + εS: no eigensolve. ε > 0 separates it from the zero/near-zero eigenvalues (the full
//! operator's tangential cluster, the zero mode at a critical catenoid); the count is certified
//! only when no eigenvalue lies within rounding of −ε.

use glam::DVec3;

use super::compute::OperatorChoice;
use super::diagnostics::normal_fraction;
use super::jacobi_operator::JacobiOperator;
use super::normal_assembly::assemble_normal_operator;
use crate::error::{GeomError, Result};
use crate::linalg::{
    eigenpairs_below_count, eigenpairs_in_window, lowest_eigenpairs_above, CertifiedEigenPairs, EigenvalueCount,
    SliceOptions, SymmetricPencil,
};
use crate::mesh::Surface;

/// The pencil (Q, S) of the chosen operator with the data the diagnostics need.
#[derive(Debug)]
pub struct JacobiPencil {
    /// Q and S on one pattern, with the symbolic factorization shared by all shifts.
    pub pencil: SymmetricPencil,
    /// Which operator.
    pub operator: OperatorChoice,
    /// Number of interior vertices n (the dimension is 3n or n).
    pub interior_vertices: usize,
    /// Unit vertex normals of the interior vertices (for normal fractions of full eigenvectors).
    pub normals: Vec<DVec3>,
}

impl JacobiPencil {
    /// Assembles the operator of `surface` (mean curvature `h`); the normal-only one without
    /// forming the 3n × 3n operator, and the triplets are dropped once the pencil is built.
    pub fn new(surface: &Surface, h: f64, operator: OperatorChoice) -> Result<Self> {
        let (q, s, n, normals, interior_vertices) = match operator {
            OperatorChoice::Full => {
                let op = JacobiOperator::new(surface, h)?;
                (op.q, op.s, 3 * op.interior.len(), op.normals, op.interior.len())
            }
            OperatorChoice::Normal => {
                let op = assemble_normal_operator(surface, h)?;
                (op.q, op.s, op.interior.len(), op.normals, op.interior.len())
            }
        };
        let pencil = SymmetricPencil::from_triplets(n, &q, &s)?;
        Ok(JacobiPencil { pencil, operator, interior_vertices, normals })
    }

    /// Normal fraction of an eigenvector (1 for the normal-only operator).
    pub fn normal_fraction(&self, x: &[f64]) -> f64 {
        match self.operator {
            OperatorChoice::Full => normal_fraction(x, &self.normals),
            OperatorChoice::Normal => 1.0,
        }
    }

    /// The index #{λ < −ε} from one LBLᵀ of Q + εS (certified or flagged).
    pub fn index(&self, epsilon: f64) -> Result<EigenvalueCount> {
        if !(epsilon >= 0.0 && epsilon.is_finite()) {
            return Err(GeomError::InvalidParameter {
                name: "epsilon",
                value: epsilon.to_string(),
                reason: "must be finite and ≥ 0".into(),
            });
        }
        Ok(self.pencil.count_below(-epsilon)?.0)
    }

    /// The lowest eigenpairs with λ ≥ lo (at least `count`), certified by two counts.
    pub fn lowest_above(&self, lo: f64, count: usize, options: &SliceOptions) -> Result<CertifiedSpectrum> {
        Ok(self.spectrum(lowest_eigenpairs_above(&self.pencil, lo, count, options)?))
    }

    /// All eigenpairs with lo ≤ λ < hi, certified by two counts.
    pub fn window(&self, lo: f64, hi: f64, options: &SliceOptions) -> Result<CertifiedSpectrum> {
        Ok(self.spectrum(eigenpairs_in_window(&self.pencil, lo, hi, options)?))
    }

    /// All eigenpairs with lo ≤ λ < upper.shift for a count `upper` already taken (e.g. the index
    /// from [`JacobiPencil::index`]): λ₀ and the index from two factorizations in all.
    pub fn window_below_count(
        &self,
        lo: f64,
        upper: EigenvalueCount,
        options: &SliceOptions,
    ) -> Result<CertifiedSpectrum> {
        Ok(self.spectrum(eigenpairs_below_count(&self.pencil, lo, upper, options)?))
    }

    pub(super) fn spectrum(&self, c: CertifiedEigenPairs) -> CertifiedSpectrum {
        let normal_fractions = c.pairs.vectors.iter().map(|x| self.normal_fraction(x)).collect();
        CertifiedSpectrum {
            dim: self.pencil.dim(),
            interior_vertices: self.interior_vertices,
            values: c.pairs.values,
            error_bounds: c.error_bounds,
            normal_fractions,
            vectors: c.pairs.vectors,
            lower: c.lower,
            upper: c.upper,
            certified: c.certified,
        }
    }
}

/// Eigenpairs of a window [lower.shift, upper.shift) with their evidence.
#[derive(Debug, Clone, PartialEq)]
pub struct CertifiedSpectrum {
    /// Operator dimension (3n or n).
    pub dim: usize,
    /// Interior vertices n.
    pub interior_vertices: usize,
    /// Eigenvalues ascending: every eigenvalue of the window when `certified`.
    pub values: Vec<f64>,
    /// Residual bound on each |λ − true eigenvalue|.
    pub error_bounds: Vec<f64>,
    /// Normal fraction of each eigenvector.
    pub normal_fractions: Vec<f64>,
    /// S-orthonormal eigenvectors (same order as `values`).
    pub vectors: Vec<Vec<f64>>,
    /// #{λ < lower.shift}.
    pub lower: EigenvalueCount,
    /// #{λ < upper.shift}.
    pub upper: EigenvalueCount,
    /// Both counts certified and `values` holds exactly upper.below − lower.below eigenvalues.
    pub certified: bool,
}

/// The index #{λ < −ε} of `surface`'s Jacobi operator from one factorization (see module doc).
pub fn certified_index(surface: &Surface, h: f64, operator: OperatorChoice, epsilon: f64) -> Result<EigenvalueCount> {
    JacobiPencil::new(surface, h, operator)?.index(epsilon)
}
