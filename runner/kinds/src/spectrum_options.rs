//! What the two spectrum kinds (`square_spectrum`, `catenoid_spectrum`) share: the operator and
//! solver choices as TOML enums mapped to geom's typed choices, and the summary row of a computed
//! spectrum (thesis §6.5).

use geom::spectra::{compute_spectrum, index_of, ComputedSpectrum, OperatorChoice, SolverChoice};
use geom::Surface;

use polycmc_engine::choice;
use polycmc_engine::kind::{KindError, Row};

/// A normal eigenvalue: (index in the computed spectrum, λ, normal fraction).
pub type NormalEigenvalue = (usize, f64, f64);

/// Eigenvalues with |λ| below this count as zero (or negative below −ZERO) in the summary rows.
pub const ZERO: f64 = 1e-9;

choice! {
    /// Which operator to diagonalize.
    pub enum Operator {
        /// S⁻¹Q on all variation fields (3n × 3n, the thesis' operator, Def. 159).
        Full = "full",
        /// The restriction to normal variation fields (n × n).
        Normal = "normal",
    }
}

choice! {
    /// Which eigensolver to use.
    pub enum Solver {
        /// Dense up to [`geom::spectra::AUTO_DENSE_LIMIT`] unknowns, sparse beyond.
        Auto = "auto",
        /// All eigenpairs by the dense generalized solver.
        Dense = "dense",
        /// Shift-invert Lanczos around the kind's shift.
        Sparse = "sparse",
    }
}

impl From<Operator> for OperatorChoice {
    fn from(o: Operator) -> Self {
        match o {
            Operator::Full => OperatorChoice::Full,
            Operator::Normal => OperatorChoice::Normal,
        }
    }
}

impl Solver {
    /// geom's solver for a problem with `unknowns` unknowns: the `count` pairs nearest `sigma` on
    /// the sparse path.
    pub fn resolve(self, unknowns: usize, sigma: f64, count: usize) -> SolverChoice {
        match self {
            Solver::Auto => SolverChoice::auto(unknowns, sigma, count),
            Solver::Dense => SolverChoice::Dense,
            Solver::Sparse => SolverChoice::Sparse { sigma, count },
        }
    }
}

/// The spectrum of `surface` (mean curvature `h` of Def. 113; 0 for minimal surfaces) and its
/// normal eigenvalues.
pub fn normal_spectrum(
    surface: &Surface,
    h: f64,
    operator: Operator,
    solver: Solver,
    sigma: f64,
    count: usize,
) -> Result<(ComputedSpectrum, Vec<NormalEigenvalue>), KindError> {
    let operator = OperatorChoice::from(operator);
    let solver = solver.resolve(operator.unknowns(surface), sigma, count);
    let spectrum = compute_spectrum(surface, h, operator, solver)?;
    let normal = spectrum.normal_modes();
    Ok((spectrum, normal))
}

/// The leading summary columns: interior vertices, dimension, computed pairs, then `extra`
/// columns, then the negative count and the index (normal eigenvalues < 0).
pub fn summary_row(spectrum: &ComputedSpectrum, extra: impl FnOnce(Row) -> Row) -> Row {
    let row = Row::new()
        .count("interior_vertices", spectrum.interior_vertices)
        .count("dim", spectrum.dim)
        .count("computed", spectrum.values.len());
    extra(row)
        .count("negative", spectrum.values.iter().filter(|&&v| v < -ZERO).count())
        .count("index", index_of(&spectrum.values, &spectrum.normal_fractions, ZERO))
}
