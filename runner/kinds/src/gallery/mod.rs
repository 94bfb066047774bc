//! `gallery`: spectra of the Jacobi operator on discrete minimal and CMC surfaces found
//! numerically (thesis §5.1, §6.5), each against an independent smooth reference. One file per
//! surface family, each a typed parameter block with only the keys it uses and an
//! implementation of `GallerySurface`:
//!
//! - `cylinder.rs`: the discrete CMC cylinder of §5.1 against the smooth cylinder −Δ − 1/a².
//! - `enneper.rs`: Enneper's disk |w| < r against the planar reference on the parameter disk.
//! - `trinoid.rs`: the symmetric Jorge–Meeks trinoid portion against the planar reference on the
//!   doubled parameter domain.
//! - `delaunay.rs`: §5.1's alternating-radius cylinder (Fig. 5.2) and the discrete unduloid.
//! - `costa.rs`: the symmetric Costa portion against the planar reference on the torus domain.
//! - `modes.rs`: the eigenvector export (`export_modes`) shared by all of them.
//!
//! Every point solves the normal spectrum of Q = Q^a − H Q^V (Prop. 153/154) on the discrete
//! surface, counts its index by the inertia of one factorization and compares the lowest `modes`
//! eigenvalues with the surface's reference; observed orders compare with the mesh of half the
//! resolution. Adding a surface is one new file (its `params!` block and its `GallerySurface`)
//! plus its line in [`GalleryParams`] and its arm in `GalleryParams::surface`.

use std::time::Instant;

use geom::linalg::LanczosOptions;
use geom::minimal::{
    full_critical_point, normal_gauge_critical_point, relax_to_critical_point, CmcFit, NewtonOptions, RelaxationOptions,
};
use geom::spectra::{
    extrapolated_root, richardson_extrapolation, Extrapolated, JacobiPencil, NormalJacobiOperator, OperatorChoice,
};
use geom::Surface;

use crate::spectrum_options::{self, NormalEigenvalue, Operator, Solver, ZERO};
use polycmc_engine::kind::{
    in_range, require, Artefact, ExperimentKind, KindError, PointContext, PointOutput, Rejection, Row, TableDoc,
};
use polycmc_engine::{choice, variants};

/// `fn settings`: the keys every surface takes, read from a block that declares them under the
/// same names (every block of this module).
macro_rules! shared_settings {
    () => {
        fn settings(&self) -> super::Settings {
            super::Settings {
                resolution: self.resolution,
                modes: self.modes,
                operator: self.operator,
                solver: self.solver,
                sigma: self.sigma,
                observed_order: self.observed_order,
                export_mesh: self.export_mesh,
                export_modes: self.export_modes,
            }
        }
    };
}

mod costa;
mod cylinder;
mod delaunay;
mod enneper;
mod modes;
mod trinoid;

pub use costa::CostaParams;
pub use cylinder::CylinderParams;
pub use delaunay::{AlternatingCylinderParams, UnduloidParams};
pub use enneper::EnneperParams;
pub use trinoid::TrinoidParams;

variants! {
    /// Which surface of the gallery; each takes only its own keys (named in parentheses below).
    pub enum GalleryParams : "surface" = "enneper" {
        /// The discrete CMC cylinder of §5.1 (radius a, length L).
        Cylinder = "cylinder" (CylinderParams),
        /// Enneper's disk |w| < r, normal-gauge Newton critical point.
        Enneper = "enneper" (EnneperParams),
        /// The symmetric Jorge–Meeks trinoid portion, normal-gauge Newton critical point.
        Trinoid = "trinoid" (TrinoidParams),
        /// §5.1's second example: radii a, b alternating with j + ℓ (b solved, Def. 113 exact).
        AlternatingCylinder = "alternating_cylinder" (AlternatingCylinderParams),
        /// A discrete unduloid (Delaunay surface): smooth sample made discrete CMC at fixed H.
        Unduloid = "unduloid" (UnduloidParams),
        /// The symmetric Costa portion, normal-gauge Newton critical point.
        Costa = "costa" (CostaParams),
    }
}

impl GalleryParams {
    /// The chosen block as the surface it describes.
    fn surface(&self) -> &dyn GallerySurface {
        match self {
            GalleryParams::Cylinder(p) => p,
            GalleryParams::Enneper(p) => p,
            GalleryParams::Trinoid(p) => p,
            GalleryParams::AlternatingCylinder(p) => p,
            GalleryParams::Unduloid(p) => p,
            GalleryParams::Costa(p) => p,
        }
    }
}

/// The discrete surface of a gallery block at its resolution, made critical as the gallery's
/// points make it (H = 0 on the minimal surfaces), and its reference eigenvalues μ₀, μ₁, …
/// (the eigenvector figures 6.7–6.9 draw this surface's modes against these references).
pub(crate) fn critical_surface_and_reference(p: &GalleryParams) -> Result<(Surface, f64, Vec<f64>), KindError> {
    let surface = p.surface();
    let prepared = surface.prepare(surface.settings().resolution)?;
    let reference = surface.references()?.into_iter().map(|r| r.lambda).collect();
    Ok((prepared.surface, prepared.h, reference))
}

choice! {
    /// How a sampled surface is made critical.
    pub enum Relaxation {
        /// Newton in the normal gauge (critical for normal variations; a tangential residual
        /// of the sampling error's size remains).
        NormalGauge = "normal_gauge",
        /// Then every vertex free, to max|∇area − H∇vol| ≤ 1e-12 × scale: minimal surfaces by
        /// Newton with a tangential shift (geom::minimal::relax_to_critical_point), CMC surfaces by
        /// Levenberg–Marquardt.
        Full = "full",
    }
}

choice! {
    /// Study label, echoed for plot filters.
    pub enum GalleryStudy {
        /// A refinement sequence at fixed geometry.
        Convergence = "convergence",
        /// Enneper radii across the critical radius r = 1.
        Critical = "critical",
        /// Trinoid or Costa cut-off radii: where each negative eigenvalue appears.
        Cutoff = "cutoff",
        /// The planar reference extrapolated over ≥ 3 levels (the `reference` table).
        Reference = "reference",
        /// A critical cut-off: the zero in ρ of an extrapolated reference eigenvalue (the
        /// `crossing` table).
        Crossing = "crossing",
        /// The trinoid's choices (cut-off, mass, operator, resolution) against the thesis'
        /// eigenvalues (the `thesis` table).
        Thesis = "thesis",
    }
}

/// The keys every surface of the gallery takes (each block declares them; `polycmc list` shows
/// the first block's doc of a shared key, so the cylinder's docs speak for every surface).
#[derive(Debug, Clone, Copy)]
struct Settings {
    resolution: usize,
    modes: usize,
    operator: Operator,
    solver: Solver,
    sigma: f64,
    observed_order: bool,
    export_mesh: bool,
    export_modes: bool,
}

/// One surface of the gallery: its discrete surface, the independent smooth reference, its mesh
/// size and eigenproblem size, and the checks of its own keys.
trait GallerySurface {
    /// The keys every surface takes (`shared_settings!()`).
    fn settings(&self) -> Settings;
    /// The discrete surface at `resolution` (the point's, or half of it for observed orders).
    fn prepare(&self, resolution: usize) -> Result<Prepared, KindError>;
    /// The lowest `modes` reference eigenvalues with their labels.
    fn references(&self) -> Result<Vec<Reference>, KindError>;
    /// The reference eigenvalues of the portion with cut-off `cutoff` (the trinoid's and Costa's;
    /// the surfaces without a cut-off ignore it).
    fn references_at(&self, _cutoff: f64) -> Result<Vec<Reference>, KindError> {
        self.references()
    }
    /// The crossing search of the point (study "crossing"), if any.
    fn crossing(&self) -> Option<Crossing> {
        None
    }
    /// The thesis' eigenvalues of this surface when the point compares with them (the
    /// `thesis` table).
    fn thesis_eigenvalues(&self) -> Option<&'static [f64]> {
        None
    }
    /// Mesh size h of the discrete surface at `resolution`.
    fn mesh_size(&self, resolution: usize) -> f64;
    /// The least `resolution` and its unit ("sectors", "rings", …).
    fn min_resolution(&self) -> (usize, &'static str);
    /// Vertices of the discrete surface at the point's resolution (work estimate).
    fn vertices(&self) -> f64;
    /// Vertices of the planar reference solve (work estimate; 0 without one).
    fn reference_vertices(&self) -> f64 {
        0.0
    }
    /// The checks of the surface's own keys (the shared ones are checked by the kind).
    fn validate(&self) -> Result<(), Rejection>;
    /// How the sampled surface is made critical (the full 3n pencil's index is read on a minimal
    /// surface with relaxation = full).
    fn relaxation(&self) -> Relaxation {
        Relaxation::NormalGauge
    }
    /// Levels of the planar reference's Richardson extrapolation (2: the two-level b + (b − a)/3;
    /// ≥ 3: Romberg with error estimates, reported in the `reference` table).
    fn reference_levels(&self) -> usize {
        2
    }
    /// Whether a symmetry forces the double eigenvalue λ₁ = λ₂ (trinoid's 3-fold, Costa's D₄):
    /// the rows then carry `over_lambda0` and `double_split`.
    fn double_eigenvalue(&self) -> bool {
        false
    }
}

/// The gallery kind.
pub struct Gallery;

/// A critical cut-off search: the zero of the reference eigenvalue of rank `mode` in `bracket`.
#[derive(Debug, Clone, Copy)]
struct Crossing {
    mode: usize,
    bracket: [f64; 2],
}

/// Bracket width of the crossing search (in ρ): two orders below the propagated extrapolation
/// errors measured (≥ 1e-7), so the root-finder's own error does not show in the estimate.
const CROSSING_TOLERANCE: f64 = 1e-9;

/// Evaluations of the crossing search (Brent needs 6–9 on these smooth, nearly linear μ_k(ρ)).
const CROSSING_EVALUATIONS: usize = 30;

/// The keys of a crossing search: the mode among the `modes` computed, Romberg over ≥ 3 levels,
/// the bracket inside (0, `max_cutoff`).
fn crossing_ok(
    crossing: Option<usize>,
    bracket: Option<[f64; 2]>,
    max_cutoff: f64,
    levels: usize,
    modes: usize,
) -> Result<(), Rejection> {
    let (Some(mode), Some([lo, hi])) = (crossing, bracket) else { return Ok(()) };
    require(mode < modes, "crossing", "must be below `modes` (the rank of a computed reference eigenvalue)")?;
    require(levels >= 3, "reference_levels", "a crossing needs ≥ 3 levels (its error estimate is Romberg's)")?;
    require(
        lo > 0.0 && hi < max_cutoff && lo < hi,
        "crossing_width",
        &format!("the bracket cutoff ± crossing_width must be a non-empty interval inside (0, {max_cutoff:.4}) "),
    )
}

/// The lowest `count` eigenvalues of the normal pencil of `s` with the lumped mass (S_N replaced
/// by the diagonal of ⅓ of each vertex star's area, the row sums of the P1 mass matrix), by
/// shift-invert at `sigma` (below the spectrum), ascending.
fn lumped_normal_eigenvalues(s: &Prepared, sigma: f64, count: usize) -> Result<Vec<f64>, KindError> {
    let mut pencil = NormalJacobiOperator::new(&s.surface, s.h)?;
    let mut lumped = vec![0.0; pencil.dim()];
    for face in s.surface.mesh.faces() {
        let [a, b, c] = face.map(|v| s.surface.positions[v]);
        let third = (b - a).cross(c - a).length() / 6.0;
        for &v in face {
            if let Some(k) = pencil.interior.index[v] {
                lumped[k] += third;
            }
        }
    }
    pencil.s = lumped.into_iter().enumerate().map(|(k, m)| (k, k, m)).collect();
    let mut values = pencil.spectrum_near(sigma, count, &LanczosOptions::default())?.values;
    values.sort_by(f64::total_cmp);
    Ok(values)
}

/// The `thesis` rows: per mode the thesis' value, the point's (consistent mass), the lumped and
/// the reference eigenvalue, each as λ_k/|λ₀| (scale-free) and scaled by thesis₀/λ₀ (the surface
/// enlarged by √(λ₀/thesis₀), which matches λ₀: eigenvalues of −Δ − |A|² scale like 1/length²);
/// with `full` (a fully relaxed minimal surface) also the full 3n operator's normal eigenvalues.
fn thesis_rows(thesis: &[f64], consistent: &[f64], lumped: &[f64], reference: &[f64], full: &[f64]) -> Vec<Row> {
    let t0 = thesis[0];
    let (c0, l0, r0) = (consistent[0], lumped[0], reference[0]);
    (0..thesis.len().min(consistent.len()).min(lumped.len()).min(reference.len()))
        .map(|k| {
            let row = Row::new()
                .count("mode", k)
                .float("thesis", thesis[k])
                .float("thesis_ratio", thesis[k] / t0.abs())
                .float("ratio", consistent[k] / c0.abs())
                .float("lumped_ratio", lumped[k] / l0.abs())
                .float("reference_ratio", reference[k] / r0.abs())
                .float("lambda", consistent[k])
                .float("lumped", lumped[k])
                .float("reference", reference[k])
                .float("scale", (c0 / t0).sqrt())
                .float("scaled_lambda", consistent[k] * t0 / c0)
                .float("scaled_lumped", lumped[k] * t0 / l0)
                .float("scaled_reference", reference[k] * t0 / r0);
            match (full.first(), full.get(k)) {
                (Some(f0), Some(f)) => row.float("full_ratio", f / f0.abs()).float("full", *f),
                _ => row,
            }
        })
        .collect()
}

/// The root of the extrapolated reference eigenvalue of rank `c.mode` in ρ, as a `crossing` row.
fn crossing_row(surface: &dyn GallerySurface, c: Crossing) -> Result<Row, KindError> {
    let start = Instant::now();
    let value = |rho: f64| -> geom::Result<Extrapolated> {
        let reference = surface.references_at(rho).map_err(|e| geom::GeomError::InvalidParameter {
            name: "cutoff",
            value: rho.to_string(),
            reason: e.to_string(),
        })?;
        let r = reference.get(c.mode).ok_or(geom::GeomError::InvalidParameter {
            name: "crossing",
            value: c.mode.to_string(),
            reason: "no reference eigenvalue of this rank".into(),
        })?;
        let (error_estimate, observed_order) = r.estimate.unwrap_or((f64::NAN, f64::NAN));
        Ok(Extrapolated { value: r.lambda, error_estimate, observed_order })
    };
    let root = extrapolated_root(value, c.bracket, CROSSING_TOLERANCE, CROSSING_EVALUATIONS)?;
    Ok(Row::new()
        .count("mode", c.mode)
        .count("levels", surface.reference_levels())
        .float("root", root.root)
        .float("error_estimate", root.error_estimate)
        .float("propagated_error", root.propagated_error)
        .float("value_error", root.value_error)
        .float("slope", root.slope)
        .float("observed_order", root.observed_order)
        .float("tolerance", root.tolerance)
        .count("evaluations", root.evaluations)
        .float("seconds", start.elapsed().as_secs_f64()))
}

/// A discrete surface of the gallery with the constant H it is critical for.
struct Prepared {
    surface: Surface,
    h: f64,
    /// The H the construction predicts (Def. 113; 0 for minimal surfaces).
    expected_h: f64,
    newton_steps: usize,
    tangential_residual: f64,
}

/// A reference eigenvalue with its label (and, extrapolated over ≥ 3 levels, its error estimate
/// and the observed order of the raw levels).
#[derive(Clone)]
struct Reference {
    label: String,
    lambda: f64,
    estimate: Option<(f64, f64)>,
}

/// The first `count` of the (label, λ, multiplicity) modes, each repeated by its multiplicity.
fn expanded(modes: impl Iterator<Item = (String, f64, usize)>, count: usize) -> Vec<Reference> {
    let mut list: Vec<Reference> = modes
        .flat_map(|(label, lambda, multiplicity)| {
            std::iter::repeat_n(Reference { label, lambda, estimate: None }, multiplicity)
        })
        .collect();
    list.truncate(count);
    list
}

/// Richardson extrapolation of the planar P1 reference on `rings`/2^(levels−1), …, `rings`
/// intervals, labelled `mu0`, `mu1`, …: with two levels b + (b − a)/3 (P1 eigenvalues converge
/// at O(h²), measured ratios 4.1–4.5); with ≥ 3 Romberg over every level with its error
/// estimate (geom::spectra::richardson_extrapolation).
fn richardson(
    rings: usize,
    levels: usize,
    planar: impl Fn(usize) -> Result<Vec<f64>, KindError>,
) -> Result<Vec<Reference>, KindError> {
    let solves: Vec<Vec<f64>> = (0..levels).rev().map(|k| planar(rings >> k)).collect::<Result<_, _>>()?;
    let count = solves.iter().map(Vec::len).min().unwrap_or(0);
    (0..count)
        .map(|i| {
            let label = format!("mu{i}");
            if let [a, b] = solves.as_slice() {
                return Ok(Reference { label, lambda: b[i] + (b[i] - a[i]) / 3.0, estimate: None });
            }
            let e = richardson_extrapolation(&solves.iter().map(|s| s[i]).collect::<Vec<_>>())?;
            Ok(Reference { label, lambda: e.value, estimate: Some((e.error_estimate, e.observed_order)) })
        })
        .collect()
}

/// `reference_rings` of a planar reference (Richardson needs the coarsest solve on
/// rings/2^(levels−1) ≥ 2 intervals, the finest divisible by 2^(levels−1)).
fn reference_rings_ok(rings: usize, levels: usize) -> Result<(), Rejection> {
    require(rings >= 8, "reference_rings", "must be ≥ 8 (the coarse reference has half as many)")?;
    in_range("reference_levels", levels, 2..=6)?;
    let step = 1usize << (levels - 1);
    require(
        rings.is_multiple_of(step) && rings / step >= 2,
        "reference_levels",
        "the coarsest level reference_rings/2^(reference_levels − 1) must be a whole number ≥ 2",
    )
}

/// `start` made critical for area at the fixed constant `h` (Def. 113; 0: minimal): normal-gauge
/// Newton, then with relaxation = full every vertex free to max|∇area − H∇vol| ≤ 1e-12 × scale:
/// on a minimal surface by tangentially shifted Newton (its tangential block is a minimization
/// there, geom::minimal::relax_to_critical_point), with H ≠ 0 — where the tangential block is
/// indefinite — by Levenberg–Marquardt (absolute tolerance 1e-12) in at most `full_steps` steps.
fn critical_point(start: &Surface, h: f64, relaxation: Relaxation, full_steps: usize) -> Result<Prepared, KindError> {
    let c = normal_gauge_critical_point(start, h, &NewtonOptions::default())?;
    let mut prepared = Prepared {
        surface: c.surface,
        h,
        expected_h: h,
        newton_steps: c.residuals.len() - 1,
        tangential_residual: c.tangential_residual,
    };
    if relaxation == Relaxation::Full && h == 0.0 {
        let r = relax_to_critical_point(&prepared.surface, h, &RelaxationOptions::default())?;
        prepared.newton_steps += r.residuals.len() - 1;
        prepared.tangential_residual = *r.residuals.last().unwrap_or(&0.0);
        prepared.surface = r.surface;
    } else if relaxation == Relaxation::Full {
        let f = full_critical_point(&prepared.surface, h, &NewtonOptions { tolerance: 1e-12, max_steps: full_steps })?;
        prepared.newton_steps += f.residuals.len() - 1;
        prepared.tangential_residual = *f.residuals.last().unwrap_or(&0.0);
        prepared.surface = f.surface;
    }
    Ok(prepared)
}

fn normal_modes(set: &Settings, s: &Prepared) -> Result<(usize, usize, Vec<NormalEigenvalue>), KindError> {
    normal_modes_of(set, s, set.operator)
}

fn normal_modes_of(
    set: &Settings,
    s: &Prepared,
    operator: Operator,
) -> Result<(usize, usize, Vec<NormalEigenvalue>), KindError> {
    let count = set.modes + 4;
    let (spectrum, normal) =
        spectrum_options::normal_spectrum(&s.surface, s.h, operator, set.solver, set.sigma, count)?;
    Ok((spectrum.interior_vertices, spectrum.dim, normal))
}

/// The normal-only operator's lowest `count` eigenvalues beside the full 3n operator's normal
/// modes (λ, normal fraction) at one fully critical minimal surface, both by shift-invert at
/// `sigma` (only the negative modes are compared, and a dense 3n solve would dominate the point).
///
/// Below the tangential cluster — positive semidefinite at a critical point — the k-th normal
/// mode of the full pencil is its k-th eigenvalue, so min-max against the normal-only pencil
/// (its restriction to the fields φN) gives λ_k(full) ≤ λ_k(normal); positive modes interleave
/// with the O(h²) tangential cluster and are not matched by rank, so `count` is the index.
fn full_and_normal(set: &Settings, s: &Prepared, count: usize) -> Result<Vec<(f64, f64, f64)>, KindError> {
    let sparse = Settings { solver: Solver::Sparse, ..*set };
    let normal = normal_modes_of(&sparse, s, Operator::Normal)?.2;
    let full = normal_modes_of(&sparse, s, Operator::Full)?.2;
    Ok(normal.iter().zip(&full).take(count).map(|(n, f)| (n.1, f.1, f.2)).collect())
}

impl ExperimentKind for Gallery {
    type Params = GalleryParams;
    const NAME: &'static str = "gallery";
    const DOC: &'static str = "Normal spectrum of Q = Q^a − H Q^V on the discrete CMC cylinder (§5.1) against \
        (πj/L)² + (m² − 1)/a², and on Enneper's disk found by normal-gauge Newton against the planar \
        reference Λ⁻²(−Δ₀ − V), with index and observed orders (thesis §6.5)";

    fn tables() -> Vec<TableDoc> {
        vec![
            TableDoc::new(
                "spectrum",
                &[
                    ("mode", "", "rank among the normal eigenvalues, from 0"),
                    ("label", "", "smooth mode the eigenvalue is compared with"),
                    ("h", "", "mesh size of the point"),
                    ("position", "", "position in the whole computed spectrum"),
                    ("lambda", "", "discrete normal eigenvalue"),
                    ("reference", "", "independent reference (exact cylinder spectrum or planar P1 reference)"),
                    ("error", "", "lambda − reference"),
                    ("abs_error", "", "|lambda − reference|"),
                    ("normal_fraction", "", "normal share of the eigenvector"),
                    ("order", "", "observed order against the mesh at half resolution (if computed)"),
                    ("over_lambda0", "", "trinoid, costa: lambda / |lambda0| (scale-free, compares with the thesis)"),
                ],
            ),
            TableDoc::new(
                "summary",
                &[
                    ("seconds", "s", "wall time of the point (moved to timings.csv)"),
                    ("interior_vertices", "", "interior vertices"),
                    ("dim", "", "dimension of the operator"),
                    ("mean_curvature", "", "H of Def. 113 used in Q = Q^a − H Q^V (κ₁ + κ₂)"),
                    ("expected_mean_curvature", "", "H the construction predicts"),
                    ("residual", "", "max |∇area − H ∇vol| over interior vertices"),
                    ("residual_over_scale", "", "residual / (mean edge length)"),
                    ("newton_steps", "", "Newton (+ Levenberg–Marquardt with relaxation = full) steps (0 if none)"),
                    ("tangential_residual", "", "tangential part of the area gradient left by the normal gauge (relaxation = full: the final max|∇area|)"),
                    ("index", "", "negative normal eigenvalues among those computed"),
                    ("certified_index", "", "index from the inertia of one LBLᵀ factorization (normal pencil; full 3n with relaxation = full)"),
                    ("index_certified", "", "whether that inertia count is certified"),
                    ("reference_index", "", "index of the reference problem"),
                    ("lambda0", "", "lowest normal eigenvalue"),
                    ("reference_lambda0", "", "lowest reference eigenvalue"),
                    ("double_split", "", "trinoid, costa: |λ₂ − λ₁| / |λ₁| of normal modes 1, 2 (0 by the 3-fold / D4 symmetry)"),
                    ("normal_certified_index", "", "relaxation = full on a minimal surface: the normal-only pencil's certified index"),
                    ("normal_index_certified", "", "whether that inertia count is certified"),
                ],
            ),
            TableDoc::new(
                "full_operator",
                &[
                    ("mode", "", "rank among the negative normal eigenvalues (the full 3n pencil's certified index), from 0"),
                    ("lambda_normal", "", "eigenvalue of the normal-only operator (n × n)"),
                    ("lambda_full", "", "normal eigenvalue of the full 3n operator at the fully critical surface"),
                    ("normal_fraction", "", "normal share of the full operator's eigenvector"),
                    ("gap", "", "lambda_normal − lambda_full (≥ 0 by min-max: the normal pencil is a restriction)"),
                    ("relative_gap", "", "gap / |lambda_normal|"),
                    ("gap_order", "", "log₂ of the gap on the half-resolution mesh over the gap (with observed_order)"),
                ],
            ),
            TableDoc::new(
                "reference",
                &[
                    ("label", "", "reference mode mu0, mu1, …"),
                    ("levels", "", "meshes of the Romberg extrapolation (reference_rings / 2^k, k < levels)"),
                    ("value", "", "extrapolated planar reference eigenvalue"),
                    ("error_estimate", "", "|last Romberg correction|"),
                    ("observed_order", "", "log₂ ratio of the differences of the three finest raw levels"),
                ],
            ),
            TableDoc::new(
                "crossing",
                &[
                    ("seconds", "s", "wall time of the search (moved to timings.csv)"),
                    ("mode", "", "rank k of the reference eigenvalue μ_k whose zero in ρ is sought"),
                    ("levels", "", "meshes of the Romberg extrapolation at each evaluation"),
                    ("root", "", "critical cut-off ρ̂: μ_k(ρ̂) = 0 for the extrapolated μ_k"),
                    ("error_estimate", "", "propagated_error + tolerance: the estimate of |ρ̂ − ρ*|"),
                    ("propagated_error", "", "value_error / |slope|: the extrapolation error carried through the root"),
                    ("value_error", "", "Romberg error estimate of μ_k at the evaluation nearest ρ̂"),
                    ("slope", "", "dμ_k/dρ at ρ̂ (secant through the two nearest evaluations)"),
                    ("observed_order", "", "observed order of the raw levels at ρ̂"),
                    ("tolerance", "", "width of Brent's final bracket"),
                    ("evaluations", "", "extrapolated reference solves of the search"),
                ],
            ),
            TableDoc::new(
                "thesis",
                &[
                    ("mode", "", "rank k of the normal eigenvalue, from 0"),
                    ("thesis", "", "the thesis' value (trinoid, §6.5: −3.79, −1.31, −1.31, 0.014)"),
                    ("thesis_ratio", "", "thesis / |thesis₀| (scale-free)"),
                    ("ratio", "", "lambda / |lambda₀| (scale-free)"),
                    ("lumped_ratio", "", "lumped / |lumped₀|"),
                    ("reference_ratio", "", "reference / |reference₀|"),
                    ("lambda", "", "normal eigenvalue of the point's operator (consistent mass, Lemma 156)"),
                    ("lumped", "", "normal-pencil eigenvalue with lumped mass (⅓ star area on the diagonal)"),
                    ("reference", "", "planar reference eigenvalue"),
                    ("scale", "", "√(lambda₀/thesis₀): the enlargement of the surface that matches λ₀"),
                    ("scaled_lambda", "", "lambda · thesis₀/lambda₀ (the surface enlarged by `scale`)"),
                    ("scaled_lumped", "", "lumped · thesis₀/lumped₀"),
                    ("scaled_reference", "", "reference · thesis₀/reference₀"),
                    ("full_ratio", "", "relaxation = full: the full 3n operator's normal eigenvalue / |its λ₀|"),
                    ("full", "", "relaxation = full: the full 3n operator's normal eigenvalue"),
                ],
            ),
            TableDoc::new("lambda0", &[("source", "", "discrete or reference"), ("lambda0", "", "lowest eigenvalue")]),
        ]
    }

    fn validate(p: &GalleryParams) -> Result<(), Rejection> {
        let surface = p.surface();
        let set = surface.settings();
        let (min, unit) = surface.min_resolution();
        require(set.resolution >= min, "resolution", &format!("{} needs ≥ {min} {unit}", p.tag()))?;
        require(
            !set.observed_order || set.resolution >= 2 * min,
            "observed_order",
            "needs a resolution of at least twice the minimum for the coarse mesh",
        )?;
        in_range("modes", set.modes, 1..=200)?;
        require(set.sigma.is_finite(), "sigma", "must be finite")?;
        surface.validate()
    }

    fn run(p: &GalleryParams, _ctx: &PointContext) -> Result<PointOutput, KindError> {
        let start = Instant::now();
        let surface = p.surface();
        let set = surface.settings();
        if let Some(c) = surface.crossing() {
            let mut out = PointOutput::default();
            out.push("crossing", crossing_row(surface, c)?);
            return Ok(out);
        }
        let s = surface.prepare(set.resolution)?;
        let (interior, dim, normal) = normal_modes(&set, &s)?;
        let coarse_surface = if set.observed_order { Some(surface.prepare(set.resolution / 2)?) } else { None };
        let coarse = coarse_surface.as_ref().map(|c| normal_modes(&set, c)).transpose()?.map(|c| c.2);
        // The full 3n pencil only on minimal surfaces: with H ≠ 0 its tangential cluster has
        // negative eigenvalues of no smooth meaning (geom's cylinder tests), so CMC surfaces count
        // normal modes.
        let full = surface.relaxation() == Relaxation::Full && s.h == 0.0;
        let pencil = if full { OperatorChoice::Full } else { OperatorChoice::Normal };
        let index = JacobiPencil::new(&s.surface, s.h, pencil)?.index(ZERO)?;
        let normal_index =
            if full { Some(JacobiPencil::new(&s.surface, s.h, OperatorChoice::Normal)?.index(ZERO)?) } else { None };
        let comparison = if full { full_and_normal(&set, &s, index.below)? } else { Vec::new() };
        let coarse_comparison = match (&coarse_surface, full) {
            (Some(c), true) => full_and_normal(&set, c, index.below)?,
            _ => Vec::new(),
        };
        let fit = CmcFit::of(&s.surface)?;
        let residual = CmcFit::residual_for(&s.surface, s.h);
        let reference = surface.references()?;
        let seconds = start.elapsed().as_secs_f64();
        let mut out = PointOutput::default();
        if set.export_modes {
            out.artefact(modes::normal_mode_mesh(&s.surface, s.h, set.modes, set.sigma)?);
        }
        if set.export_mesh {
            out.artefact(Artefact::Mesh {
                name: "surface".into(),
                positions: s.surface.positions.iter().map(|x| x.to_array()).collect(),
                faces: s.surface.mesh.faces().to_vec(),
            });
        }
        for (k, r) in reference.iter().enumerate() {
            let Some(&(position, lambda, fraction)) = normal.get(k) else { break };
            let error = lambda - r.lambda;
            let mut row = Row::new()
                .count("mode", k)
                .text("label", r.label.clone())
                .float("h", surface.mesh_size(set.resolution))
                .count("position", position)
                .float("lambda", lambda)
                .float("reference", r.lambda)
                .float("error", error)
                .float("abs_error", error.abs())
                .float("normal_fraction", fraction);
            if let Some(&(_, lc, _)) = coarse.as_ref().and_then(|c| c.get(k)) {
                row = row.float("order", ((lc - r.lambda).abs() / error.abs()).log2());
            }
            if let Some(first) = normal.first().filter(|_| surface.double_eigenvalue()) {
                row = row.float("over_lambda0", lambda / first.1.abs());
            }
            out.push("spectrum", row);
        }
        let lambda0 = normal.first().map_or(f64::NAN, |n| n.1);
        let reference0 = reference.first().map_or(f64::NAN, |r| r.lambda);
        let mut summary = Row::new()
            .count("interior_vertices", interior)
            .count("dim", dim)
            .float("mean_curvature", s.h)
            .float("expected_mean_curvature", s.expected_h)
            .float("residual", residual)
            .float("residual_over_scale", residual / fit.scale)
            .count("newton_steps", s.newton_steps)
            .float("tangential_residual", s.tangential_residual)
            .count("index", normal.iter().filter(|n| n.1 < -ZERO).count())
            .count("certified_index", index.below)
            .bool("index_certified", index.certified)
            .count("reference_index", reference.iter().filter(|r| r.lambda < 0.0).count())
            .float("lambda0", lambda0)
            .float("reference_lambda0", reference0)
            .float("seconds", seconds);
        if let (true, Some(a), Some(b)) = (surface.double_eigenvalue(), normal.get(1), normal.get(2)) {
            summary = summary.float("double_split", (b.1 - a.1).abs() / a.1.abs());
        }
        if let Some(n) = normal_index {
            summary = summary.count("normal_certified_index", n.below).bool("normal_index_certified", n.certified);
        }
        out.push("summary", summary);
        for (k, &(lambda_normal, lambda_full, fraction)) in comparison.iter().enumerate() {
            let gap = lambda_normal - lambda_full;
            let mut row = Row::new()
                .count("mode", k)
                .float("lambda_normal", lambda_normal)
                .float("lambda_full", lambda_full)
                .float("normal_fraction", fraction)
                .float("gap", gap)
                .float("relative_gap", gap / lambda_normal.abs());
            if let Some(&(cn, cf, _)) = coarse_comparison.get(k) {
                row = row.float("gap_order", ((cn - cf) / gap).abs().log2());
            }
            out.push("full_operator", row);
        }
        for r in reference.iter() {
            let Some((error_estimate, order)) = r.estimate else { continue };
            let row = Row::new()
                .text("label", r.label.clone())
                .count("levels", surface.reference_levels())
                .float("value", r.lambda)
                .float("error_estimate", error_estimate)
                .float("observed_order", order);
            out.push("reference", row);
        }
        if let Some(thesis) = surface.thesis_eigenvalues() {
            let consistent: Vec<f64> = normal.iter().map(|n| n.1).collect();
            let lumped = lumped_normal_eigenvalues(&s, set.sigma, thesis.len())?;
            let planar: Vec<f64> = reference.iter().map(|r| r.lambda).collect();
            let full_modes = if full { normal_modes_of(&set, &s, Operator::Full)?.2 } else { Vec::new() };
            let full_values: Vec<f64> = full_modes.iter().map(|n| n.1).collect();
            for row in thesis_rows(thesis, &consistent, &lumped, &planar, &full_values) {
                out.push("thesis", row);
            }
        }
        for (source, value) in [("discrete", lambda0), ("reference", reference0)] {
            out.push("lambda0", Row::new().text("source", source).float("lambda0", value));
        }
        Ok(out)
    }

    /// The eigensolve on the path the solver takes over the surface's vertices (×3 for the full
    /// operator), plus the planar reference's sparse solve where the surface has one.
    fn estimate(p: &GalleryParams) -> polycmc_engine::kind::Estimate {
        let surface = p.surface();
        let set = surface.settings();
        let per_vertex = if set.operator == Operator::Full { 3.0 } else { 1.0 };
        let (bytes, work) = crate::estimates::eigen(per_vertex * surface.vertices(), set.solver == Solver::Dense);
        let reference = surface.reference_vertices();
        if reference == 0.0 {
            return polycmc_engine::kind::Estimate::new(bytes, work, &["resolution"]);
        }
        let bytes = bytes.max(crate::estimates::sparse_eigen(reference));
        let work = work + crate::estimates::sparse_eigen_work(reference);
        polycmc_engine::kind::Estimate::new(bytes, work, &["resolution", "reference_rings"])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn params(text: &str) -> Result<GalleryParams, String> {
        toml::from_str(text).map_err(|e| e.message().to_string())
    }

    /// The key a bad point is rejected for (by the typed parse or by `validate`), `None` if it passes.
    fn rejected_key(text: &str) -> Option<String> {
        Gallery::validate(&params(text).unwrap()).err().and_then(|r| r.key)
    }

    /// A key of another surface is an error naming the surfaces that take it; a key of no
    /// surface is serde's own unknown-field error.
    #[test]
    fn an_inert_key_names_the_surfaces_that_take_it() {
        let e = params("surface = \"enneper\"\nneck = 0.3").unwrap_err();
        assert_eq!(e, "unknown field `neck`: surface = \"enneper\" does not take it; surface = \"unduloid\" takes it");
        let e = params("surface = \"cylinder\"\ncutoff = 0.3").unwrap_err();
        assert!(e.contains("surface = \"trinoid\", surface = \"costa\" take it"), "{e}");
        let e = params("surface = \"costa\"\nradius = 1.0").unwrap_err();
        assert!(e.contains("\"cylinder\"") && e.contains("\"enneper\"") && e.contains("\"unduloid\""), "{e}");
        assert!(!e.contains("\"trinoid\""), "{e}");
        assert!(params("surface = \"trinoid\"\nwidth = 1").unwrap_err().starts_with("unknown field `width`, expected"));
    }

    /// The defaults are the ones each surface's numbers were computed with (the blocks share
    /// resolution 16, 6 modes, σ = −1, 64 reference rings, radius 1.2, cut-off 0.3).
    #[test]
    fn each_block_has_the_gallery_defaults() {
        let GalleryParams::Enneper(e) = params("").unwrap() else { panic!("enneper is the default surface") };
        assert_eq!((e.resolution, e.radius, e.modes, e.sigma, e.reference_rings), (16, 1.2, 6, -1.0, 64));
        let GalleryParams::Unduloid(u) = params("surface = \"unduloid\"").unwrap() else { panic!() };
        assert_eq!((u.radius, u.neck, u.periods, u.relaxation), (1.2, 0.5, 0.8, Relaxation::NormalGauge));
        let GalleryParams::Costa(c) = params("surface = \"costa\"").unwrap() else { panic!() };
        assert_eq!((c.cutoff, c.reference_rings, c.reference_levels), (0.05, 64, 2));
    }

    /// Each bad parameter is rejected naming its key; good ones pass.
    #[test]
    fn parameters_are_validated() {
        let key = |t: &str| rejected_key(t);
        assert_eq!(key("surface = \"cylinder\"\nresolution = 3").as_deref(), Some("resolution"));
        assert_eq!(
            key("surface = \"enneper\"\nresolution = 2\nobserved_order = true").as_deref(),
            Some("observed_order")
        );
        assert_eq!(key("surface = \"enneper\"\nradius = -1.0").as_deref(), Some("radius"));
        assert_eq!(key("surface = \"cylinder\"\nlength = -1.0").as_deref(), Some("length"));
        assert_eq!(key("surface = \"trinoid\"\ncutoff = 1.8").as_deref(), Some("cutoff"));
        assert_eq!(key("surface = \"costa\"\ncutoff = 0.3").as_deref(), Some("cutoff"));
        assert_eq!(key("surface = \"costa\"\ncutoff = 0.1\nreference_rings = 4").as_deref(), Some("reference_rings"));
        assert_eq!(key("surface = \"trinoid\"\nmodes = 0").as_deref(), Some("modes"));
        assert_eq!(
            key("surface = \"alternating_cylinder\"\nresolution = 10\nobserved_order = true").as_deref(),
            Some("resolution")
        );
        assert_eq!(key("surface = \"alternating_cylinder\"\nresolution = 9").as_deref(), Some("resolution"));
        assert_eq!(key("surface = \"unduloid\"\nneck = 1.5\nradius = 1.0").as_deref(), Some("neck"));
        assert_eq!(key("surface = \"unduloid\"\nperiods = 1.0").as_deref(), Some("periods"));
        assert_eq!(key("surface = \"unduloid\"\nperiods = 0.0").as_deref(), Some("periods"));
        assert_eq!(key("surface = \"unduloid\"\nperiods = 0.8\nneck = 0.5"), None);
        assert_eq!(key("surface = \"alternating_cylinder\"\nresolution = 16\nobserved_order = true"), None);
        assert_eq!(key("surface = \"costa\"\ncutoff = 0.1"), None);
        assert_eq!(key("surface = \"trinoid\"\nrelaxation = \"full\""), None);
        // Romberg levels: the coarsest mesh reference_rings/2^(levels − 1) must be whole and ≥ 2.
        let levels = |rings: usize, levels: usize| {
            key(&format!("surface = \"costa\"\ncutoff = 0.1\nreference_rings = {rings}\nreference_levels = {levels}"))
        };
        assert_eq!(levels(16, 4), None);
        assert_eq!(levels(16, 5).as_deref(), Some("reference_levels"));
        assert_eq!(levels(20, 4).as_deref(), Some("reference_levels"));
        assert_eq!(levels(24, 4), None);
        assert_eq!(levels(64, 7).as_deref(), Some("reference_levels"));
        assert_eq!(levels(64, 1).as_deref(), Some("reference_levels"));
        // A crossing search: a computed rank, Romberg over ≥ 3 levels, the bracket inside (0, ρ_max).
        let crossing = |extra: &str| {
            key(&format!("surface = \"trinoid\"\ncutoff = 0.4\nreference_rings = 16\nmodes = 3\n{extra}"))
        };
        assert_eq!(crossing("crossing = 1\nreference_levels = 3"), None);
        assert_eq!(crossing("crossing = 1").as_deref(), Some("reference_levels"));
        assert_eq!(crossing("crossing = 3\nreference_levels = 3").as_deref(), Some("crossing"));
        assert_eq!(
            crossing("crossing = 1\nreference_levels = 3\ncrossing_width = 0.5").as_deref(),
            Some("crossing_width")
        );
        assert_eq!(
            crossing("crossing = 1\nreference_levels = 3\ncrossing_width = -0.01").as_deref(),
            Some("crossing_width")
        );
    }
}
