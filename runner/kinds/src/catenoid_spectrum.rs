//! `catenoid_spectrum`: the spectrum of the discrete Jacobi operator on the discrete minimal
//! catenoid of Thm 107 (k meridians, `rings` rings, boundary rings at z = ±height, waist r = 1),
//! against the smooth catenoid portion y ∈ [−height, height] of Lemma 150 (thesis §6.2, §6.5): the
//! index, the lowest normal eigenvalues with their (m, j) partners and multiplicities, errors and the
//! observed order against the mesh with half as many meridians and ring intervals.

use std::time::Instant;

use geom::linalg::join;
use geom::spectra::{catenoid_eigenvalues, critical_catenoid_height, CatenoidMode};
use geom::surfaces::{discrete_catenoid, DiscreteCatenoidParams};
use geom::Surface;

use crate::spectrum_export::{spectrum_exports, Export};
use crate::spectrum_options::{self, Operator, SolveRequest, Solver, SpectrumRun};
use polycmc_engine::kind::{ExperimentKind, KindError, PointContext, PointOutput, Rejection, Row, TableDoc};
use polycmc_engine::{choice, params};

choice! {
    /// Study label of a catenoid spectrum point, echoed for plot filters.
    pub enum Study {
        /// The thesis' mesh sizes.
        Thesis = "thesis",
        /// A refinement sequence at fixed height.
        Convergence = "convergence",
        /// Heights around the critical height of the index jump.
        Critical = "critical",
        /// A refinement sequence of the full 3n operator (certified slicing).
        FullOperator = "full_operator",
        /// The certified index alone at a large mesh.
        Index = "index",
    }
}

params! {
    /// Parameters of the `catenoid_spectrum` kind.
    pub struct CatenoidSpectrumParams {
        /// Meridians k ≥ 3 (θ = 2π/k).
        meridians: usize = 14,
        /// Rings including the two boundary rings (≥ 3).
        rings: usize = 11,
        /// Boundary rings at z = ±height.
        height: f64 = 1.91,
        /// Number of normal eigenvalues reported (with multiplicity).
        modes: usize = 8,
        /// Operator: full (3n × 3n, the thesis' S⁻¹Q) or normal (n × n normal variations).
        operator: Operator = Operator::Full,
        /// Solver: dense, sparse (shift-invert at `sigma`), certified (spectrum slicing above `sigma`
        /// with inertia counts) or auto (dense up to 2400 unknowns).
        solver: Solver = Solver::Auto,
        /// Only the certified index #{λ < −index_epsilon} from one LBLᵀ (no eigensolve).
        index_only: bool = false,
        /// ε of the certified index #{λ < −ε} (above the spread of the tangential eigenvalues at 0).
        index_epsilon: f64 = 1e-3,
        /// Shift of the sparse path.
        sigma: f64 = -1.0,
        /// Eigenpairs requested from the sparse path (0: `modes` + 4; with the full operator and the
        /// certified solver, 0 means the index's eigenvalues, the window [sigma, −index_epsilon)).
        count: usize = 0,
        /// Also solve the mesh with k/2 meridians and (rings − 1)/2 intervals for observed orders.
        observed_order: bool = false,
        /// Study label, echoed for plot filters (e.g. convergence, critical).
        study: Study = Study::Convergence,
        /// Data files: any of "mesh" (PLY with eigenvector fields), "eigenvectors" (.npy), "matrices" (Q, S as .mtx).
        export: Vec<Export> = Vec::new(),
    }
}

/// The catenoid spectrum kind.
pub struct CatenoidSpectrum;

/// Smooth eigenvalues expanded by multiplicity (m ≥ 1 twice), ascending.
fn smooth_modes(height: f64, count: usize) -> Result<Vec<CatenoidMode>, KindError> {
    let per_m = count.div_ceil(2) + 1;
    let max_m = count.div_ceil(2) + 1;
    let modes = catenoid_eigenvalues(-height, height, max_m, per_m)?;
    let mut expanded: Vec<CatenoidMode> = modes.iter().flat_map(|m| std::iter::repeat_n(*m, m.multiplicity)).collect();
    expanded.truncate(count);
    Ok(expanded)
}

/// The discrete catenoid with `meridians` meridians and `rings` rings at the point's height.
fn catenoid(p: &CatenoidSpectrumParams, meridians: usize, rings: usize) -> Result<Surface, KindError> {
    Ok(discrete_catenoid(&DiscreteCatenoidParams::symmetric(meridians, rings, p.height, 1.0)?)?)
}

/// Eigenpairs requested from the sparse and certified paths: `count`, or by default `modes` + 4 —
/// except the full operator's certified path, whose default (0) is the index's window [σ, −ε):
/// above −ε its tangential eigenvalues fill [0, ∞) densely and nothing is isolated (§6.5).
fn pair_count(p: &CatenoidSpectrumParams) -> usize {
    match p.count {
        0 if p.operator == Operator::Full && p.solver == Solver::Certified => 0,
        0 => p.modes + 4,
        count => count,
    }
}

/// The spectrum of one mesh, its normal eigenvalues (normal fraction ≥ ½) and certified counts.
fn solve(p: &CatenoidSpectrumParams, surface: &Surface) -> Result<SpectrumRun, KindError> {
    let request = SolveRequest {
        operator: p.operator,
        solver: p.solver,
        sigma: p.sigma,
        count: pair_count(p),
        index_only: p.index_only,
        index_epsilon: p.index_epsilon,
    };
    spectrum_options::solve_spectrum(surface, &request)
}

impl ExperimentKind for CatenoidSpectrum {
    type Params = CatenoidSpectrumParams;
    const NAME: &'static str = "catenoid_spectrum";
    const DOC: &'static str = "Index and lowest normal eigenvalues of S⁻¹Q on the discrete minimal catenoid (Thm 107) \
        against the smooth catenoid portion's Sturm–Liouville spectrum (Lemma 150), thesis §6.2, §6.5";
    fn tables() -> Vec<TableDoc> {
        vec![
            spectrum_options::certified(TableDoc::new(
                "spectrum",
                &[
                    ("mode", "", "rank among the normal eigenvalues, from 0"),
                    ("h", "", "angular mesh size 2π / meridians"),
                    ("index", "", "position in the whole computed spectrum"),
                    ("m", "", "angular wave number of the smooth mode"),
                    ("j", "", "radial mode number of the smooth mode"),
                    ("multiplicity", "", "multiplicity of the smooth eigenvalue (2 for m > 0)"),
                    ("lambda", "", "discrete eigenvalue of the Jacobi operator"),
                    ("smooth", "", "smooth Sturm–Liouville eigenvalue (Chebyshev collocation)"),
                    ("smooth_shooting", "", "the same eigenvalue by shooting (independent check)"),
                    ("error", "", "lambda − smooth"),
                    ("abs_error", "", "|lambda − smooth|"),
                    ("rel_error", "", "(lambda − smooth) / |smooth|"),
                    ("normal_fraction", "", "normal share of the eigenvector"),
                    ("order", "", "observed convergence order against the coarser mesh (if computed)"),
                ],
            )),
            spectrum_options::certified(TableDoc::new(
                "summary",
                &[
                    ("interior_vertices", "", "interior vertices"),
                    ("dim", "", "dimension of the operator"),
                    ("computed", "", "eigenpairs computed"),
                    ("negative", "", "negative eigenvalues"),
                    ("index", "", "negative normal eigenvalues (the index, Thm 107)"),
                    ("smooth_index", "", "negative smooth eigenvalues"),
                    ("lambda0", "", "lowest normal eigenvalue"),
                    ("smooth_lambda0", "", "lowest smooth eigenvalue"),
                    ("height_over_critical", "", "height / height of the critical catenoid (Y·tanh Y = 1)"),
                    ("seconds", "s", "wall time of the point"),
                ],
            )),
            TableDoc::new(
                "lambda0",
                &[
                    ("source", "", "where the value comes from (discrete, smooth, thesis)"),
                    ("lambda0", "", "lowest eigenvalue"),
                ],
            ),
        ]
    }

    fn validate(p: &CatenoidSpectrumParams) -> Result<(), Rejection> {
        if p.meridians < 3 {
            return Err(Rejection::new("meridians", "must be ≥ 3"));
        }
        if p.rings < 3 {
            return Err(Rejection::new("rings", "must be ≥ 3 (at least one interior ring)"));
        }
        if p.observed_order && (p.meridians < 6 || p.rings < 5) {
            return Err(Rejection::new("observed_order", "needs meridians ≥ 6 and rings ≥ 5 for the coarse mesh"));
        }
        if !(p.height > 0.0 && p.height.is_finite()) {
            return Err(Rejection::new("height", "must be finite and > 0"));
        }
        if p.modes == 0 || !p.sigma.is_finite() {
            return Err(Rejection::new("modes", "modes must be ≥ 1 and sigma finite"));
        }
        if !(p.index_epsilon > 0.0 && p.index_epsilon.is_finite()) {
            return Err(Rejection::new("index_epsilon", "must be finite and > 0"));
        }
        if p.index_only && p.observed_order {
            return Err(Rejection::new("index_only", "has no eigenvalues for an observed order"));
        }
        Ok(())
    }

    fn run(p: &CatenoidSpectrumParams, _ctx: &PointContext) -> Result<PointOutput, KindError> {
        // The mesh's solve, and the coarse mesh's with the smooth reference, are independent: two
        // cores when the point runs outside a rayon worker (an isolated point), the same values
        // either way.
        let (fine, (coarse, smooth)) = join(
            || {
                let start = Instant::now();
                let surface = catenoid(p, p.meridians, p.rings)?;
                let run = solve(p, &surface)?;
                Ok::<_, KindError>((surface, run, start.elapsed().as_secs_f64()))
            },
            || {
                let coarse = p
                    .observed_order
                    .then(|| {
                        Ok::<_, KindError>(solve(p, &catenoid(p, p.meridians / 2, (p.rings - 1) / 2 + 1)?)?.normal)
                    })
                    .transpose();
                (coarse, smooth_modes(p.height, p.modes))
            },
        );
        let (surface, run, seconds) = fine?;
        let normal = &run.normal;
        let smooth = smooth?;
        let coarse = coarse?;
        let ratio = p.meridians as f64 / (p.meridians / 2) as f64;
        let mut out = PointOutput::default();
        for (k, mode) in smooth.iter().enumerate() {
            let Some(&(global, lambda, fraction)) = normal.get(k) else { break };
            let error = lambda - mode.lambda;
            let mut row = Row::new()
                .count("mode", k)
                .float("h", std::f64::consts::TAU / p.meridians as f64)
                .count("index", global)
                .count("m", mode.m)
                .count("j", mode.j)
                .count("multiplicity", mode.multiplicity)
                .float("lambda", lambda)
                .float("smooth", mode.lambda)
                .float("smooth_shooting", mode.lambda_shooting)
                .float("error", error)
                .float("abs_error", error.abs())
                .float("rel_error", error / mode.lambda.abs())
                .float("normal_fraction", fraction);
            if let Some(&(_, lc, _)) = coarse.as_ref().and_then(|c| c.get(k)) {
                row = row.float("order", ((lc - mode.lambda).abs() / error.abs()).ln() / ratio.ln());
            }
            out.push("spectrum", spectrum_options::certify_position(row, &run));
        }
        let lambda0 = normal.first().map(|n| n.1).unwrap_or(f64::NAN);
        let smooth0 = smooth.first().map(|m| m.lambda).unwrap_or(f64::NAN);
        let mut summary = spectrum_options::run_summary_row(&run, |r| r)
            .count("smooth_index", smooth.iter().filter(|m| m.lambda < 0.0).count());
        if !p.index_only {
            summary = summary.float("lambda0", lambda0);
        }
        let summary = summary
            .float("smooth_lambda0", smooth0)
            .float("height_over_critical", p.height / critical_catenoid_height())
            .float("seconds", seconds);
        out.push("summary", summary);
        if p.index_only {
            return Ok(out);
        }
        for (source, value) in [("discrete", lambda0), ("smooth", smooth0)] {
            out.push("lambda0", Row::new().text("source", source).float("lambda0", value));
        }
        out.artefacts.extend(spectrum_exports(&surface, &p.export, &run, p.modes, p.sigma, p.modes + 4)?);
        Ok(out)
    }

    /// Two phases: the discrete eigensolve (meridians × (rings − 2) interior vertices, ×3 for the
    /// full operator, on the solver's path) and the smooth reference — per angular number
    /// m ≤ ⌈modes/2⌉ + 1 a dense Chebyshev collocation of P = 60 + 12L(1 + L/2) + 4(⌈modes/2⌉ + 1)
    /// points (L = 2·height; see `geom::spectra::catenoid_eigenvalues`): the differentiation
    /// matrix, its square, the operator and the nonsymmetric eigensolver's Hessenberg and Schur
    /// workspaces, ~6 P² f64 at once, ~25 P³ flops each.
    fn estimate(p: &CatenoidSpectrumParams) -> polycmc_engine::kind::Estimate {
        let per_vertex = if p.operator == Operator::Full { 3.0 } else { 1.0 };
        let dim = per_vertex * p.meridians as f64 * (p.rings as f64 - 2.0).max(1.0);
        let (bytes, work) = if p.operator == Operator::Full && p.solver == Solver::Certified && !p.index_only {
            // The coarse mesh's solve runs beside the mesh's (one quarter of the unknowns).
            let coarse = if p.observed_order { 0.25 * dim } else { 0.0 };
            let work = crate::estimates::catenoid_full_certified_work(dim)
                + crate::estimates::catenoid_full_certified_work(coarse);
            (crate::estimates::catenoid_full_certified(dim + coarse), work)
        } else if p.index_only || p.solver == Solver::Certified {
            (crate::estimates::sparse_eigen(dim), crate::estimates::sparse_eigen_work(dim))
        } else {
            crate::estimates::eigen(dim, p.solver == Solver::Dense)
        };
        let discrete = polycmc_engine::kind::Estimate::new(bytes, work, &["meridians", "rings"]);
        let per_m = (p.modes as f64 / 2.0).ceil() + 1.0;
        let l = 2.0 * p.height.abs();
        let points = 60.0 + 12.0 * l * (1.0 + 0.5 * l) + 4.0 * per_m;
        let smooth = polycmc_engine::kind::Estimate::new(
            crate::estimates::BASE + 6.0 * 8.0 * points * points,
            (per_m + 1.0) * 25.0 * points.powi(3),
            &["modes", "height"],
        );
        discrete.then(smooth)
    }
}
