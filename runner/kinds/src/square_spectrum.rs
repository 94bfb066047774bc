//! `square_spectrum`: the spectrum of the discrete Jacobi operator S⁻¹Q on the flat rectangle
//! [0, x0] × [0, y0] (thesis §6.5, "Spectrum of the Flat Minimal Square") against the smooth
//! Dirichlet spectrum λ_{m,n} = m²π²/x0² + n²π²/y0² (§6.2), with the observed convergence order
//! of every mode from this grid and one with half as many squares per side.

use std::time::Instant;

use geom::spectra::{
    compute_spectrum, index_of, rectangle_eigenvalues, ComputedSpectrum, OperatorChoice, RectangleMode, SolverChoice,
};
use geom::surfaces::{rectangle_grid, DiagonalPattern};

use polycmc_engine::kind::{ExperimentKind, KindError, PointContext, PointOutput, Rejection, Row};
use polycmc_engine::params;

/// A normal eigenvalue: (index in the computed spectrum, λ, normal fraction).
type NormalEigenvalue = (usize, f64, f64);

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
        pattern: String = "ll_ur".to_string(),
        /// Number of normal eigenvalues reported (and compared with the smooth ones).
        modes: usize = 10,
        /// Operator: full (3n × 3n, the thesis' S⁻¹Q) or normal (n × n normal variations).
        operator: String = "full".to_string(),
        /// Solver: dense (all eigenpairs), sparse (shift-invert, σ = 0) or auto (dense up to 2400 unknowns).
        solver: String = "auto".to_string(),
        /// Also compute the grid with ⌊n/2⌋ squares per side for the observed order of each mode.
        observed_order: bool = true,
        /// Emit the whole spectrum (table `full_spectrum`), dense path only.
        full_spectrum: bool = false,
    }
}

/// The square spectrum kind.
pub struct SquareSpectrum;

fn pattern(name: &str) -> Option<DiagonalPattern> {
    match name {
        "ll_ur" => Some(DiagonalPattern::LowerLeftUpperRight),
        "alternating" => Some(DiagonalPattern::Alternating),
        "union_jack" => Some(DiagonalPattern::UnionJack),
        _ => None,
    }
}

/// Runs one grid: the computed spectrum and its normal eigenvalues (normal fraction ≥ ½, ascending).
fn normal_spectrum(p: &SquareSpectrumParams, n: usize) -> Result<(ComputedSpectrum, Vec<NormalEigenvalue>), KindError> {
    let pat = pattern(&p.pattern).ok_or_else(|| KindError(format!("unknown pattern {}", p.pattern)))?;
    let surface = rectangle_grid(p.x0, p.y0, n, n, pat)?;
    let operator = OperatorChoice::parse(&p.operator)?;
    let unknowns = operator.unknowns(&surface);
    let solver = SolverChoice::by_name(&p.solver, unknowns, 0.0, p.modes)?;
    let spectrum = compute_spectrum(&surface, 0.0, operator, solver)?;
    let normal = spectrum.normal_modes();
    Ok((spectrum, normal))
}

impl ExperimentKind for SquareSpectrum {
    type Params = SquareSpectrumParams;
    const NAME: &'static str = "square_spectrum";
    const DOC: &'static str = "Spectrum of the discrete Jacobi operator S⁻¹Q on the flat rectangle with a diagonal \
        pattern against m²π²/x0² + n²π²/y0², with normal fractions and observed orders (thesis §6.2, §6.5)";

    fn validate(p: &SquareSpectrumParams) -> Result<(), Rejection> {
        if pattern(&p.pattern).is_none() {
            return Err(Rejection::new(
                "pattern",
                format!("unknown `{}`; expected ll_ur, alternating or union_jack", p.pattern),
            ));
        }
        if OperatorChoice::parse(&p.operator).is_err() {
            return Err(Rejection::new("operator", "must be full or normal"));
        }
        if !["auto", "dense", "sparse"].contains(&p.solver.as_str()) {
            return Err(Rejection::new("solver", "must be auto, dense or sparse"));
        }
        if p.n < 2 || (p.observed_order && p.n < 4) {
            return Err(Rejection::new("n", "needs ≥ 2 squares per side (≥ 4 with observed_order)"));
        }
        if !(p.x0 > 0.0 && p.y0 > 0.0 && p.x0.is_finite() && p.y0.is_finite()) {
            return Err(Rejection::new("x0", "x0 and y0 must be finite and > 0"));
        }
        if p.modes == 0 {
            return Err(Rejection::new("modes", "must be ≥ 1"));
        }
        Ok(())
    }

    fn run(p: &SquareSpectrumParams, _ctx: &PointContext) -> Result<PointOutput, KindError> {
        let start = Instant::now();
        let (spectrum, normal) = normal_spectrum(p, p.n)?;
        let seconds = start.elapsed().as_secs_f64();
        let smooth: Vec<RectangleMode> = rectangle_eigenvalues(p.x0, p.y0, p.modes)?;
        let coarse_n = p.n / 2;
        let coarse = if p.observed_order { Some(normal_spectrum(p, coarse_n)?.1) } else { None };
        let mut out = PointOutput::default();
        for (k, mode) in smooth.iter().enumerate() {
            let Some(&(global, lambda, fraction)) = normal.get(k) else { break };
            let error = (lambda - mode.lambda) / mode.lambda;
            let order = coarse.as_ref().and_then(|c| c.get(k)).map(|&(_, lc, _)| {
                let ec = ((lc - mode.lambda) / mode.lambda).abs();
                (ec / error.abs()).ln() / (p.n as f64 / coarse_n as f64).ln()
            });
            let mut row = Row::new()
                .int("mode", k as i64)
                .float("h", p.x0 / p.n as f64)
                .int("index", global as i64)
                .int("mx", mode.m as i64)
                .int("my", mode.n as i64)
                .float("lambda", lambda)
                .float("smooth", mode.lambda)
                .float("rel_error", error)
                .float("normal_fraction", fraction);
            if let Some(o) = order {
                row = row.float("order", o);
            }
            out.push("spectrum", row);
        }
        let zero = spectrum.values.iter().filter(|v| v.abs() < 1e-9).count();
        let zero_tangential =
            spectrum.values.iter().zip(&spectrum.normal_fractions).filter(|(v, &f)| v.abs() < 1e-9 && f < 1e-9).count();
        out.push(
            "summary",
            Row::new()
                .int("interior_vertices", spectrum.interior_vertices as i64)
                .int("dim", spectrum.dim as i64)
                .int("computed", spectrum.values.len() as i64)
                .int("zero", zero as i64)
                .int("zero_tangential", zero_tangential as i64)
                .int("negative", spectrum.values.iter().filter(|&&v| v < -1e-9).count() as i64)
                .int("index", index_of(&spectrum.values, &spectrum.normal_fractions, 1e-9) as i64)
                .float("seconds", seconds),
        );
        if p.full_spectrum {
            for (i, (&l, &f)) in spectrum.values.iter().zip(&spectrum.normal_fractions).enumerate() {
                out.push(
                    "full_spectrum",
                    Row::new().int("index", i as i64).float("lambda", l).float("normal_fraction", f),
                );
            }
        }
        Ok(out)
    }
}
