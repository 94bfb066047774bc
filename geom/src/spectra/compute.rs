//! One entry point for the experiment kinds: the spectrum of the full Jacobi operator (3n × 3n,
//! thesis Def. 159) or of its normal-only restriction (n × n), by the dense or the sparse path.

use super::jacobi_operator::JacobiOperator;
use super::normal_operator::NormalJacobiOperator;
use crate::error::Result;
use crate::linalg::{EigenPairs, LanczosOptions};
use crate::mesh::Surface;

/// Which operator to diagonalize.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum OperatorChoice {
    /// S⁻¹Q on all variation fields v ∈ ℝ³ⁿ (the thesis' operator).
    Full,
    /// The restriction to normal fields v_p = φ_p N_p.
    Normal,
}

impl OperatorChoice {
    /// Unknowns of the operator on a surface: 3 per interior vertex (Full) or 1 (Normal).
    pub fn unknowns(self, surface: &Surface) -> usize {
        let n = crate::operators::InteriorVertices::of(&surface.mesh).len();
        if self == OperatorChoice::Full {
            3 * n
        } else {
            n
        }
    }
}

/// Which eigensolver to use.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SolverChoice {
    /// All eigenpairs by the dense generalized solver.
    Dense,
    /// The `count` eigenpairs nearest `sigma` by [`crate::linalg::shift_invert_eigen`]: block
    /// Krylov–Schur from one LLᵀ of Q − σS when σ lies below the spectrum (the `count` lowest),
    /// else the locked Krylov–Schur Lanczos on (Q − σS)⁻¹S from one sparse LU. No inertia count:
    /// for certified eigenvalues and the index use [`super::JacobiPencil::solve`].
    Sparse {
        /// Shift σ.
        sigma: f64,
        /// Number of eigenpairs.
        count: usize,
    },
}

/// Largest problem the automatic choice solves densely (a dense 2400² generalized problem takes
/// about a second here; beyond that the sparse shift-invert path is faster).
pub const AUTO_DENSE_LIMIT: usize = 2400;

impl SolverChoice {
    /// Dense up to `AUTO_DENSE_LIMIT` unknowns, otherwise the `count` pairs nearest `sigma`.
    pub fn auto(unknowns: usize, sigma: f64, count: usize) -> Self {
        if unknowns <= AUTO_DENSE_LIMIT {
            SolverChoice::Dense
        } else {
            SolverChoice::Sparse { sigma, count }
        }
    }
}

/// Eigenvalues (ascending) with the normal fraction of each eigenvector.
#[derive(Debug, Clone, PartialEq)]
pub struct ComputedSpectrum {
    /// Operator dimension (3n or n).
    pub dim: usize,
    /// Number of interior vertices n.
    pub interior_vertices: usize,
    /// Eigenvalues, ascending.
    pub values: Vec<f64>,
    /// Normal fraction of each eigenvector (1 for the normal-only operator).
    pub normal_fractions: Vec<f64>,
    /// S-orthonormal eigenvectors (same order as `values`; 3n or n components).
    pub vectors: Vec<Vec<f64>>,
}

impl ComputedSpectrum {
    /// The eigenvalues whose eigenvectors are normal (fraction ≥ [`super::NORMAL_THRESHOLD`]), as
    /// (position in the spectrum, eigenvalue, normal fraction).
    pub fn normal_modes(&self) -> Vec<(usize, f64, f64)> {
        self.values
            .iter()
            .zip(&self.normal_fractions)
            .enumerate()
            .filter(|(_, (_, &f))| f >= super::NORMAL_THRESHOLD)
            .map(|(i, (&l, &f))| (i, l, f))
            .collect()
    }
}

/// Assembles the chosen operator of `surface` (mean curvature `h`) and solves it.
pub fn compute_spectrum(
    surface: &Surface,
    h: f64,
    operator: OperatorChoice,
    solver: SolverChoice,
) -> Result<ComputedSpectrum> {
    let options = LanczosOptions::default();
    match operator {
        OperatorChoice::Full => {
            let full = JacobiOperator::new(surface, h)?;
            let n = full.interior.len();
            let pairs = solve(full.dim(), solver, |s, c| full.spectrum_near(s, c, &options), || full.dense_spectrum())?;
            let normal_fractions = full.normal_fractions(&pairs);
            Ok(ComputedSpectrum {
                dim: full.dim(),
                interior_vertices: n,
                values: pairs.values,
                normal_fractions,
                vectors: pairs.vectors,
            })
        }
        OperatorChoice::Normal => {
            // Assembled face by face, never the 3n × 3n operator (equal to its projection).
            let normal = NormalJacobiOperator::new(surface, h)?;
            let n = normal.interior.len();
            let pairs =
                solve(normal.dim(), solver, |s, c| normal.spectrum_near(s, c, &options), || normal.dense_spectrum())?;
            let count = pairs.values.len();
            Ok(ComputedSpectrum {
                dim: normal.dim(),
                interior_vertices: n,
                values: pairs.values,
                normal_fractions: vec![1.0; count],
                vectors: pairs.vectors,
            })
        }
    }
}

/// Dispatches to the dense or the sparse path.
fn solve(
    dim: usize,
    solver: SolverChoice,
    sparse: impl Fn(f64, usize) -> Result<EigenPairs>,
    dense: impl Fn() -> Result<EigenPairs>,
) -> Result<EigenPairs> {
    match solver {
        SolverChoice::Dense => dense(),
        SolverChoice::Sparse { sigma, count } => sparse(sigma, count.min(dim)),
    }
}
