//! What the two spectrum kinds (`square_spectrum`, `catenoid_spectrum`) share: the operator and
//! solver choices as TOML enums mapped to geom's typed choices, and the summary row of a computed
//! spectrum (thesis §6.5).
//!
//! The `certified` solver and the `index_only` option map to one geom [`SpectrumRequest`] of a
//! [`JacobiPencil`] (whose policy — index reuse, window fallback — lives in geom): every
//! count (the index #{λ < −ε}, the position of the first eigenvalue of the window, the number of
//! eigenvalues in it) is read off the inertia of one sparse LBLᵀ (Sylvester's law), and each such
//! count is printed with a boolean `…_certified` column beside it (the columns appear only on points
//! that took that path; dense and sparse points have no inertia evidence).

use geom::linalg::{EigenvalueCount, SliceOptions};
use geom::spectra::{
    compute_spectrum, index_of, ComputedSpectrum, Eigenpairs, JacobiPencil, LowerEnd, OperatorChoice, SolverChoice,
    SpectrumRequest, WindowCounts,
};
use geom::Surface;

use polycmc_engine::choice;
use polycmc_engine::kind::{ColumnDoc, KindError, Row, TableDoc};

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
        /// Shift-invert around the kind's shift: the pairs nearest it — by block Krylov–Schur
        /// from one factorization when the shift lies below the spectrum, else Lanczos.
        Sparse = "sparse",
        /// Spectrum slicing with certified inertia counts (block Krylov–Schur above the shift).
        Certified = "certified",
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
            Solver::Sparse | Solver::Certified => SolverChoice::Sparse { sigma, count },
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

/// The inertia evidence of a point solved by the certified path (or with `index_only`).
#[derive(Debug, Clone, Copy)]
pub struct CertifiedCounts {
    /// #{λ < −ε}: the index, from one LBLᵀ of Q + εS.
    pub index: EigenvalueCount,
    /// #{λ < lo} and #{λ < hi} of the computed window (None with `index_only`).
    pub window: Option<WindowCounts>,
}

/// A solved point: the spectrum, its normal eigenvalues and, on the certified path, the counts.
#[derive(Debug, Clone)]
pub struct SpectrumRun {
    /// Computed eigenvalues (a window of the spectrum on the sparse and certified paths).
    pub spectrum: ComputedSpectrum,
    /// Normal eigenvalues (position in the whole spectrum when certified).
    pub normal: Vec<NormalEigenvalue>,
    /// Certified counts (certified solver or `index_only`).
    pub counts: Option<CertifiedCounts>,
    /// Position in the whole spectrum of `spectrum.values[0]` (#{λ < lo} when certified, else 0).
    pub offset: usize,
    /// The operator the spectrum (and its eigenvectors) belongs to.
    pub operator: Operator,
}

/// How a point is solved: the solver with its shift and pair count, and the certified index options.
#[derive(Debug, Clone, Copy)]
pub struct SolveRequest {
    /// Operator.
    pub operator: Operator,
    /// Solver.
    pub solver: Solver,
    /// Shift (sparse) or lower end lo of the certified window.
    pub sigma: f64,
    /// Pairs requested (sparse, certified); 0 on the certified path: every eigenpair of the
    /// index's window [σ, −ε) (the full operator's certifiable default: above −ε its tangential
    /// eigenvalues are not isolated).
    pub count: usize,
    /// Only the certified index: one LBLᵀ, no eigensolve.
    pub index_only: bool,
    /// ε of the index #{λ < −ε}.
    pub index_epsilon: f64,
}

impl SolveRequest {
    /// geom's request of the certified path: the index #{λ < −ε} and (unless `index_only`) the
    /// lowest `count` eigenpairs above σ (count 0: the window [σ, −ε)), with geom's index reuse
    /// and window fallback.
    pub fn certified(&self) -> SpectrumRequest {
        let eigenpairs = if self.index_only {
            Eigenpairs::None
        } else if self.count == 0 {
            Eigenpairs::Window { lo: self.sigma, hi: -self.index_epsilon }
        } else {
            Eigenpairs::Lowest { lo: LowerEnd::At(self.sigma), count: self.count }
        };
        SpectrumRequest {
            eigenpairs,
            index_epsilon: Some(self.index_epsilon),
            certify: true,
            options: SliceOptions::default(),
        }
    }
}

/// Solves a minimal surface (H = 0) as `request` says.
pub fn solve_spectrum(surface: &Surface, request: &SolveRequest) -> Result<SpectrumRun, KindError> {
    if request.solver != Solver::Certified && !request.index_only {
        let (spectrum, normal) =
            normal_spectrum(surface, 0.0, request.operator, request.solver, request.sigma, request.count)?;
        return Ok(SpectrumRun { spectrum, normal, counts: None, offset: 0, operator: request.operator });
    }
    let pencil = JacobiPencil::new(surface, 0.0, request.operator.into())?;
    let solution = pencil.solve(&request.certified())?;
    let offset = solution.offset();
    let index = solution.index.ok_or_else(|| KindError("the certified request computes the index".into()))?;
    let counts = Some(CertifiedCounts { index, window: solution.window });
    let spectrum = ComputedSpectrum {
        dim: solution.dim,
        interior_vertices: solution.interior_vertices,
        values: solution.values,
        normal_fractions: solution.normal_fractions,
        vectors: solution.vectors,
    };
    let normal = spectrum.normal_modes().into_iter().map(|(i, l, f)| (offset + i, l, f)).collect();
    Ok(SpectrumRun { spectrum, normal, counts, offset, operator: request.operator })
}

/// [`summary_row`], or on the certified path: `negative` and `index` both the certified count
/// #{λ < −ε} with `index_certified`, then `below_window` = #{λ < lo}, `window_count` =
/// #{lo ≤ λ < hi} (= `computed` when certified) and `count_certified`.
pub fn run_summary_row(run: &SpectrumRun, extra: impl FnOnce(Row) -> Row) -> Row {
    let Some(counts) = &run.counts else { return summary_row(&run.spectrum, extra) };
    let s = &run.spectrum;
    let row = Row::new()
        .count("interior_vertices", s.interior_vertices)
        .count("dim", s.dim)
        .count("computed", s.values.len());
    let mut row = extra(row)
        .count("negative", counts.index.below)
        .count("index", counts.index.below)
        .bool("index_certified", counts.index.certified);
    if let Some(w) = counts.window {
        row = row
            .count("below_window", w.lower.below)
            .count("window_count", w.upper.below.saturating_sub(w.lower.below))
            .bool("count_certified", w.certified);
    }
    row
}

/// Adds `count_certified` to a spectrum row of a certified point (its `index` is a certified position).
pub fn certify_position(row: Row, run: &SpectrumRun) -> Row {
    match run.counts.and_then(|c| c.window) {
        Some(w) => row.bool("count_certified", w.certified),
        None => row,
    }
}

/// Adds the inertia-count columns that certified points write (see [`run_summary_row`]) to a
/// spectrum kind's `spectrum` or `summary` table declaration.
pub fn certified(mut table: TableDoc) -> TableDoc {
    let extra: &[(&'static str, &'static str)] = if table.name == "summary" {
        &[
            ("index_certified", "whether the index count is certified by inertia (certified solver, index_only)"),
            ("below_window", "certified count of eigenvalues below the computed window"),
            ("window_count", "certified count of eigenvalues in the computed window"),
            ("count_certified", "whether both window counts are certified by inertia"),
        ]
    } else {
        &[("count_certified", "whether the row's position is certified by inertia counts")]
    };
    table.columns.extend(extra.iter().map(|&(name, doc)| ColumnDoc { name, unit: "", doc }));
    table
}
