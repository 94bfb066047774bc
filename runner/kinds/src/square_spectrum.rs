//! `square_spectrum`: the spectrum of the discrete Jacobi operator S⁻¹Q on the flat rectangle
//! [0, x0] × [0, y0] (thesis §6.5, "Spectrum of the Flat Minimal Square") against the smooth
//! Dirichlet spectrum λ_{m,n} = m²π²/x0² + n²π²/y0² (§6.2), with the observed convergence order
//! of every mode from this grid and one with half as many squares per side.

use std::time::Instant;

use geom::spectra::{rectangle_eigenvalues, OperatorChoice, RectangleMode, AUTO_DENSE_LIMIT};
use geom::surfaces::{rectangle_grid, DiagonalPattern};
use geom::Surface;

use crate::spectrum_export::{spectrum_exports, Export};
use crate::spectrum_options::{self, Operator, SolveRequest, Solver, SpectrumRun, ZERO};
use polycmc_engine::kind::{ExperimentKind, KindError, PointContext, PointOutput, Rejection, Row, TableDoc};
use polycmc_engine::{choice, params};

choice! {
    /// How each grid square is cut into triangles (geom's [`DiagonalPattern`]).
    pub enum Pattern {
        /// Every square cut from lower left to upper right (the thesis' choice).
        LlUr = "ll_ur",
        /// Diagonals alternate in a checkerboard pattern.
        Alternating = "alternating",
        /// Four triangles around a centre vertex per square.
        UnionJack = "union_jack",
    }
}

impl From<Pattern> for DiagonalPattern {
    fn from(p: Pattern) -> Self {
        match p {
            Pattern::LlUr => DiagonalPattern::LowerLeftUpperRight,
            Pattern::Alternating => DiagonalPattern::Alternating,
            Pattern::UnionJack => DiagonalPattern::UnionJack,
        }
    }
}

params! {
    /// Parameters of the `square_spectrum` kind.
    pub struct SquareSpectrumParams {
        /// Side along x (the thesis' square is [0, π]²).
        x0: f64 = std::f64::consts::PI,
        /// Side along y.
        y0: f64 = std::f64::consts::PI,
        /// Grid squares along each side.
        n: usize = 15,
        /// Diagonal pattern: ll_ur (thesis), alternating, union_jack.
        pattern: Pattern = Pattern::LlUr,
        /// Number of normal eigenvalues reported (and compared with the smooth ones).
        modes: usize = 10,
        /// Operator: full (3n × 3n, the thesis' S⁻¹Q) or normal (n × n normal variations).
        operator: Operator = Operator::Full,
        /// Solver: dense (all eigenpairs), sparse (shift-invert, σ = 0), certified (spectrum slicing
        /// above σ = index_epsilon, above the exactly-zero tangential eigenvalues, with inertia counts)
        /// or auto (dense up to 2400 unknowns; beyond, certified for the full operator, sparse for the normal one).
        solver: Solver = Solver::Auto,
        /// Only the certified index #{λ < −index_epsilon} from one LBLᵀ (no eigensolve).
        index_only: bool = false,
        /// ε of the certified index #{λ < −ε} and of the certified window's lower end +ε.
        index_epsilon: f64 = 1e-3,
        /// Also compute the grid with ⌊n/2⌋ squares per side for the observed order of each mode.
        observed_order: bool = true,
        /// Emit the whole spectrum (table `full_spectrum`), dense path only.
        full_spectrum: bool = false,
        /// Data files: any of "mesh" (PLY with eigenvector fields), "eigenvectors" (.npy), "matrices" (Q, S as .mtx).
        export: Vec<Export> = Vec::new(),
    }
}

/// The square spectrum kind.
pub struct SquareSpectrum;

/// Runs one grid: the computed spectrum, its normal eigenvalues (normal fraction ≥ ½, ascending)
/// and certified counts. The certified window starts at +ε: the flat square's tangential
/// eigenvalues are exactly 0 (§6.5), so #{λ < ε} is the certified number of zero eigenvalues.
fn normal_spectrum(p: &SquareSpectrumParams, surface: &Surface) -> Result<SpectrumRun, KindError> {
    let solver = solver_for(p, OperatorChoice::from(p.operator).unknowns(surface));
    let sigma = if solver == Solver::Certified { p.index_epsilon } else { 0.0 };
    let request = SolveRequest {
        operator: p.operator,
        solver,
        sigma,
        count: p.modes,
        index_only: p.index_only,
        index_epsilon: p.index_epsilon,
    };
    spectrum_options::solve_spectrum(surface, &request)
}

/// The solver a grid with `unknowns` unknowns takes: `auto` beyond the dense limit on the full
/// operator is the certified one — σ = 0 of the sparse path sits on the 2n exactly-zero
/// tangential eigenvalues (§6.5), where shift-invert breaks down; the certified window starts at
/// +ε above them.
fn solver_for(p: &SquareSpectrumParams, unknowns: usize) -> Solver {
    match (p.solver, p.operator) {
        (Solver::Auto, Operator::Full) if unknowns > AUTO_DENSE_LIMIT => Solver::Certified,
        (solver, _) => solver,
    }
}

/// The grid with `n` squares per side.
fn grid(p: &SquareSpectrumParams, n: usize) -> Result<Surface, KindError> {
    Ok(rectangle_grid(p.x0, p.y0, n, n, p.pattern.into())?)
}

impl ExperimentKind for SquareSpectrum {
    type Params = SquareSpectrumParams;
    const NAME: &'static str = "square_spectrum";
    const DOC: &'static str = "Spectrum of the discrete Jacobi operator S⁻¹Q on the flat rectangle with a diagonal \
        pattern against m²π²/x0² + n²π²/y0², with normal fractions and observed orders (thesis §6.2, §6.5)";
    fn tables() -> Vec<TableDoc> {
        vec![
            spectrum_options::certified(TableDoc::new(
                "spectrum",
                &[
                    ("mode", "", "rank among the normal eigenvalues, from 0"),
                    ("h", "length", "mesh size x0 / n"),
                    ("index", "", "position in the whole computed spectrum"),
                    ("mx", "", "smooth mode number along x"),
                    ("my", "", "smooth mode number along y"),
                    ("lambda", "1/length²", "discrete eigenvalue of S⁻¹Q"),
                    ("smooth", "1/length²", "smooth Dirichlet eigenvalue m²π²/x0² + n²π²/y0² (§6.2)"),
                    ("rel_error", "", "|lambda − smooth| / smooth"),
                    ("normal_fraction", "", "share of the eigenvector's S-norm in the normal direction"),
                    ("order", "", "observed convergence order against the grid with ⌊n/2⌋ (if computed)"),
                ],
            )),
            spectrum_options::certified(TableDoc::new(
                "summary",
                &[
                    ("interior_vertices", "", "interior vertices of the grid"),
                    ("dim", "", "dimension of the operator"),
                    ("computed", "", "eigenpairs computed"),
                    ("zero", "", "eigenvalues |λ| below the zero threshold"),
                    ("zero_tangential", "", "zero eigenvalues with tangential eigenvectors"),
                    ("negative", "", "negative eigenvalues"),
                    ("index", "", "negative normal eigenvalues (the index)"),
                    ("seconds", "s", "wall time of the point"),
                ],
            )),
            TableDoc::new(
                "full_spectrum",
                &[
                    ("index", "", "position in the spectrum"),
                    ("lambda", "1/length²", "eigenvalue"),
                    ("normal_fraction", "", "normal share of the eigenvector"),
                ],
            ),
        ]
    }

    fn validate(p: &SquareSpectrumParams) -> Result<(), Rejection> {
        if p.n < 2 || (p.observed_order && p.n < 4) {
            return Err(Rejection::new("n", "needs ≥ 2 squares per side (≥ 4 with observed_order)"));
        }
        if !(p.x0 > 0.0 && p.y0 > 0.0 && p.x0.is_finite() && p.y0.is_finite()) {
            return Err(Rejection::new("x0", "x0 and y0 must be finite and > 0"));
        }
        if p.modes == 0 {
            return Err(Rejection::new("modes", "must be ≥ 1"));
        }
        if !(p.index_epsilon > 0.0 && p.index_epsilon.is_finite()) {
            return Err(Rejection::new("index_epsilon", "must be finite and > 0"));
        }
        if p.index_only && p.observed_order {
            return Err(Rejection::new("index_only", "has no eigenvalues for an observed order"));
        }
        Ok(())
    }

    fn run(p: &SquareSpectrumParams, _ctx: &PointContext) -> Result<PointOutput, KindError> {
        let start = Instant::now();
        let surface = grid(p, p.n)?;
        let run = normal_spectrum(p, &surface)?;
        let (spectrum, normal) = (&run.spectrum, &run.normal);
        let seconds = start.elapsed().as_secs_f64();
        let smooth: Vec<RectangleMode> = rectangle_eigenvalues(p.x0, p.y0, p.modes)?;
        let coarse_n = p.n / 2;
        let coarse = if p.observed_order { Some(normal_spectrum(p, &grid(p, coarse_n)?)?.normal) } else { None };
        let mut out = PointOutput::default();
        for (k, mode) in smooth.iter().enumerate() {
            let Some(&(global, lambda, fraction)) = normal.get(k) else { break };
            let error = (lambda - mode.lambda) / mode.lambda;
            let order = coarse.as_ref().and_then(|c| c.get(k)).map(|&(_, lc, _)| {
                let ec = ((lc - mode.lambda) / mode.lambda).abs();
                (ec / error.abs()).ln() / (p.n as f64 / coarse_n as f64).ln()
            });
            let mut row = Row::new()
                .count("mode", k)
                .float("h", p.x0 / p.n as f64)
                .count("index", global)
                .count("mx", mode.m)
                .count("my", mode.n)
                .float("lambda", lambda)
                .float("smooth", mode.lambda)
                .float("rel_error", error)
                .float("normal_fraction", fraction);
            if let Some(o) = order {
                row = row.float("order", o);
            }
            out.push("spectrum", spectrum_options::certify_position(row, &run));
        }
        let zero = spectrum.values.iter().filter(|v| v.abs() < ZERO).count();
        let zero_tangential =
            spectrum.values.iter().zip(&spectrum.normal_fractions).filter(|(v, &f)| v.abs() < ZERO && f < ZERO).count();
        // Certified points: the zero eigenvalues lie below the window, counted by `below_window`.
        let summary = spectrum_options::run_summary_row(&run, |r| {
            if run.counts.is_some() {
                r
            } else {
                r.count("zero", zero).count("zero_tangential", zero_tangential)
            }
        });
        out.push("summary", summary.float("seconds", seconds));
        if p.full_spectrum {
            for (i, (&l, &f)) in spectrum.values.iter().zip(&spectrum.normal_fractions).enumerate() {
                out.push("full_spectrum", Row::new().count("index", i).float("lambda", l).float("normal_fraction", f));
            }
        }
        out.artefacts.extend(spectrum_exports(&surface, &p.export, &run, p.modes, 0.0, 3 * p.modes)?);
        Ok(out)
    }

    /// The eigensolve of the (n−1)² interior vertices (×3 for the full operator) on the path the
    /// solver takes ([`crate::estimates::eigen`]; `index_only` and `certified` factor sparsely),
    /// then the ⌊n/2⌋ grid for observed orders (smaller, after the first).
    fn estimate(p: &SquareSpectrumParams) -> polycmc_engine::kind::Estimate {
        let per_vertex = if p.operator == Operator::Full { 3.0 } else { 1.0 };
        let dim = per_vertex * ((p.n as f64) - 1.0).powi(2);
        let (bytes, work) = if p.index_only || solver_for(p, dim as usize) == Solver::Certified {
            (crate::estimates::sparse_eigen(dim), crate::estimates::sparse_eigen_work(dim))
        } else {
            crate::estimates::eigen(dim, p.solver == Solver::Dense || p.full_spectrum)
        };
        let bytes = bytes.max(crate::estimates::mesh(2.0 * (p.n as f64).powi(2)));
        polycmc_engine::kind::Estimate::new(bytes, 1.25 * work, &["n"])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn params(text: &str) -> SquareSpectrumParams {
        toml::from_str(text).expect("valid parameters")
    }

    /// n = 32 on the full operator (2 883 unknowns, past the dense limit) with `auto`: the 2n
    /// tangential eigenvalues are exactly 0, so the automatic choice takes the certified window
    /// above +ε, not shift-invert at σ = 0 on them. On a flat mesh the normal third of S⁻¹Q is
    /// exactly the normal-only operator (§6.5), so the lowest 10 normal eigenvalues equal the
    /// normal operator's dense ones (961 unknowns) to 1e-9 relative (Krylov tolerance 1e-11 on
    /// ν), and 2·961 eigenvalues (the tangential zeros) lie below the window.
    #[test]
    fn auto_full_square_beyond_dense_limit_solves() {
        let full = params("n = 32\noperator = \"full\"\nobserved_order = false");
        let surface = grid(&full, 32).unwrap();
        let run = normal_spectrum(&full, &surface).unwrap();
        let normal = params("n = 32\noperator = \"normal\"\nsolver = \"dense\"\nobserved_order = false");
        let reference = normal_spectrum(&normal, &surface).unwrap();
        assert_eq!(run.counts.and_then(|c| c.window).map(|w| w.lower.below), Some(2 * 31 * 31));
        assert!(run.normal.len() >= 10);
        for (k, (&(_, got, fraction), &(_, exact, _))) in run.normal.iter().zip(&reference.normal).take(10).enumerate()
        {
            assert!((got - exact).abs() <= 1e-9 * exact, "mode {k}: {got} vs {exact}");
            assert!(fraction > 1.0 - 1e-9, "mode {k}: normal fraction {fraction}");
        }
    }
}
