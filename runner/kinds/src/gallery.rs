//! `gallery`: spectra of the Jacobi operator on discrete minimal and CMC surfaces found
//! numerically (thesis §5.1, §6.5), each against an independent smooth reference:
//!
//! - `cylinder`: the discrete CMC cylinder of §5.1 (k sectors, square quads, H of Def. 113 fitted,
//!   = 1/(a cos(π/k))) and Q = Q^a − H Q^V (Prop. 153/154) against the smooth cylinder
//!   −Δ − 1/a² with Dirichlet ends, λ = (πj/L)² + (m² − 1)/a² (normal modes only: with H ≠ 0
//!   the full operator's tangential cluster reaches below λ₀, see geom's cylinder tests).
//! - `enneper`: Enneper's disk |w| < r (classical scale) moved to a discrete minimal surface by
//!   normal-gauge Newton, against the planar reference Λ⁻²(−Δ₀ − V) on the parameter disk
//!   (Richardson extrapolation of two fine P1 solutions). r = 1 is exactly critical.
//! - `trinoid`: the symmetric Jorge–Meeks trinoid portion (geom::surfaces::noid_portion, ends cut
//!   off by circles orthogonal to |w| = 1 of radius `cutoff`), normal-gauge Newton, against the
//!   planar reference on the doubled parameter domain (Neumann ∪ Dirichlet on the mirror arcs),
//!   with the split of the double eigenvalue λ₁ = λ₂ forced by the 3-fold symmetry.
//! - `alternating_cylinder`: §5.1's second example (Fig. 5.2), against the smooth cylinder of
//!   radius a; `unduloid`: a discrete Delaunay surface against the smooth unduloid's
//!   Sturm–Liouville spectrum per angular mode (both in `gallery_delaunay.rs`).
//! - `costa`: the symmetric Costa portion (torus minus three parameter disks of radius `cutoff`;
//!   see gallery_costa.rs), normal-gauge Newton, against the planar reference on the torus domain.
//!
//! Observed orders compare with the mesh of half the resolution.

use std::f64::consts::{PI, TAU};
use std::time::Instant;

use geom::minimal::{full_critical_point, normal_gauge_critical_point, CmcFit, NewtonOptions};
use geom::spectra::{
    cylinder_eigenvalues, planar_jacobi_spectrum, planar_jacobi_spectrum_doubled, JacobiPencil, OperatorChoice,
};
use geom::surfaces::{cylinder, noid_portion, weierstrass_surface, ParameterDomain, WeierstrassData};
use geom::Surface;

use crate::spectrum_options::{self, NormalEigenvalue, Operator, Solver, ZERO};
use polycmc_engine::kind::{
    in_range, require, Artefact, ExperimentKind, KindError, PointContext, PointOutput, Rejection, Row, TableDoc,
};
use polycmc_engine::{choice, params};

/// §5.1's Delaunay-type surfaces (a child module: it fills `Prepared` and reads the parameters).
#[path = "gallery_delaunay.rs"]
mod delaunay;

choice! {
    /// Which surface of the gallery.
    pub enum GallerySurface {
        /// The discrete CMC cylinder of §5.1 (radius a, length L).
        Cylinder = "cylinder",
        /// Enneper's disk |w| < r, normal-gauge Newton critical point.
        Enneper = "enneper",
        /// The symmetric Jorge–Meeks trinoid portion, normal-gauge Newton critical point.
        Trinoid = "trinoid",
        /// §5.1's second example: radii a, b alternating with j + ℓ (b solved, Def. 113 exact).
        AlternatingCylinder = "alternating_cylinder",
        /// A discrete unduloid (Delaunay surface): smooth sample made discrete CMC at fixed H.
        Unduloid = "unduloid",
        /// The symmetric Costa portion (gallery_costa.rs), normal-gauge Newton critical point.
        Costa = "costa",
    }
}

choice! {
    /// How the sampled Weierstrass surface is made critical.
    pub enum Relaxation {
        /// Newton in the normal gauge (critical for normal variations; a tangential residual
        /// of the sampling error's size remains).
        NormalGauge = "normal_gauge",
        /// Then Levenberg–Marquardt with every vertex free, to max|∇area| ≤ 1e-12 × scale.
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
        /// Trinoid cut-off radii: where each negative eigenvalue appears.
        Cutoff = "cutoff",
    }
}

params! {
    /// Parameters of the `gallery` kind.
    pub struct GalleryParams {
        /// cylinder or enneper.
        surface: GallerySurface = GallerySurface::Enneper,
        /// Cylinder: sectors k (≥ 4, even with observed_order). Enneper: rings of the disk.
        /// Trinoid: grid intervals per side of the fundamental region (12·res² triangles per sheet).
        resolution: usize = 16,
        /// Cylinder radius a (unduloid: bulge radius B), or the Enneper parameter-disk radius r.
        radius: f64 = 1.2,
        /// Cylinder length L (0: the thesis' 5π/4).
        length: f64 = 0.0,
        /// Unduloid: neck radius n (≤ radius, the bulge radius B; n = B is the cylinder).
        neck: f64 = 0.5,
        /// Unduloid: portion t ∈ [−τ, τ] of the conformal meridian, τ = periods·T/2 (bulge at 0).
        periods: f64 = 0.8,
        /// Trinoid: radius ρ of the cut-off circles |w − cω_k| = ρ, c = √(1 + ρ²), ρ < √3.
        cutoff: f64 = 0.3,
        /// Number of normal eigenvalues reported.
        modes: usize = 6,
        /// Operator: normal (n × n) or full (3n × 3n, its normal modes are read).
        operator: Operator = Operator::Normal,
        /// Solver: auto, dense or sparse (shift-invert at `sigma`).
        solver: Solver = Solver::Auto,
        /// Shift of the sparse path.
        sigma: f64 = -1.0,
        /// Also solve the mesh of half the resolution for observed orders.
        observed_order: bool = false,
        /// Planar reference: Richardson of the P1 solutions on reference_rings/2 and
        /// reference_rings rings (Enneper: ring disk, base 8; trinoid: grid intervals).
        reference_rings: usize = 64,
        /// Enneper/trinoid: normal_gauge, or full (every vertex free; the certified index is
        /// then that of the full 3n operator, which is at a critical point).
        relaxation: Relaxation = Relaxation::NormalGauge,
        /// Write the discrete surface as a mesh artefact `surface` (OBJ + PLY).
        export_mesh: bool = false,
        /// Write the lowest `modes` normal eigenvectors φ_k (normal-only operator, S-normalized)
        /// as the field mesh `modes` (PLY: scalars phi_k, vectors phi_k·N).
        export_modes: bool = false,
        /// Study label.
        study: GalleryStudy = GalleryStudy::Convergence,
    }
}

/// The gallery kind.
pub struct Gallery;

/// A discrete surface of the gallery with the constant H it is critical for.
struct Prepared {
    surface: Surface,
    h: f64,
    /// Def. 113's H of the discrete cylinder by §5.1 (1/(a cos(π/k))); 0 for minimal surfaces.
    expected_h: f64,
    newton_steps: usize,
    tangential_residual: f64,
}

/// A reference eigenvalue with its label.
#[derive(Clone)]
struct Reference {
    label: String,
    lambda: f64,
}

fn length(p: &GalleryParams) -> f64 {
    if p.length > 0.0 {
        p.length
    } else {
        5.0 * PI / 4.0
    }
}

/// Ring intervals of the cylinder with k sectors: the nearest integer to L/(2πa/k) (square quads).
fn cylinder_rings(p: &GalleryParams, k: usize) -> usize {
    ((length(p) * k as f64 / (TAU * p.radius)).round() as usize).max(1)
}

fn prepare(p: &GalleryParams, resolution: usize) -> Result<Prepared, KindError> {
    match p.surface {
        GallerySurface::Cylinder => {
            let surface = cylinder(p.radius, length(p), resolution, cylinder_rings(p, resolution))?;
            let h = CmcFit::of(&surface)?.mean_curvature;
            let expected_h = 1.0 / (p.radius * (PI / resolution as f64).cos());
            Ok(Prepared { surface, h, expected_h, newton_steps: 0, tangential_residual: 0.0 })
        }
        GallerySurface::AlternatingCylinder | GallerySurface::Unduloid => delaunay::prepare(p, resolution),
        GallerySurface::Enneper | GallerySurface::Trinoid | GallerySurface::Costa => {
            let start = match p.surface {
                GallerySurface::Enneper => {
                    weierstrass_surface(WeierstrassData::Enneper, &ParameterDomain::disk(p.radius, resolution, 8)?)?
                }
                GallerySurface::Costa => crate::gallery_costa::start_surface(p.cutoff, resolution)?,
                _ => noid_portion(3, p.cutoff, resolution)?.surface,
            };
            let c = normal_gauge_critical_point(&start, 0.0, &NewtonOptions::default())?;
            let mut prepared = Prepared {
                surface: c.surface,
                h: 0.0,
                expected_h: 0.0,
                newton_steps: c.residuals.len() - 1,
                tangential_residual: c.tangential_residual,
            };
            if p.relaxation == Relaxation::Full {
                let f =
                    full_critical_point(&prepared.surface, 0.0, &NewtonOptions { tolerance: 1e-12, max_steps: 80 })?;
                prepared.newton_steps += f.residuals.len() - 1;
                prepared.tangential_residual = *f.residuals.last().unwrap_or(&0.0);
                prepared.surface = f.surface;
            }
            Ok(prepared)
        }
    }
}

/// Mesh size: cylinder 2πa/k, Enneper r/rings, trinoid 1/resolution (parameter units: the
/// fundamental region's straight side has length 1).
fn mesh_size(p: &GalleryParams, resolution: usize) -> f64 {
    match p.surface {
        GallerySurface::Cylinder | GallerySurface::AlternatingCylinder | GallerySurface::Unduloid => {
            TAU * p.radius / resolution as f64
        }
        GallerySurface::Enneper => p.radius / resolution as f64,
        GallerySurface::Trinoid => 1.0 / resolution as f64,
        GallerySurface::Costa => crate::gallery_costa::mesh_size(resolution),
    }
}

fn references(p: &GalleryParams) -> Result<Vec<Reference>, KindError> {
    match p.surface {
        GallerySurface::Cylinder | GallerySurface::AlternatingCylinder => {
            let modes = cylinder_eigenvalues(p.radius, length(p), p.modes)?;
            let mut list: Vec<Reference> = modes
                .iter()
                .flat_map(|m| {
                    std::iter::repeat_n(
                        Reference { label: format!("j={},m={}", m.j, m.m), lambda: m.lambda },
                        m.multiplicity,
                    )
                })
                .collect();
            list.truncate(p.modes);
            Ok(list)
        }
        GallerySurface::Unduloid => delaunay::unduloid_references(p),
        GallerySurface::Costa => Ok(crate::gallery_costa::reference_values(p.cutoff, p.reference_rings, p.modes)?
            .into_iter()
            .enumerate()
            .map(|(i, lambda)| Reference { label: format!("mu{i}"), lambda })
            .collect()),
        GallerySurface::Enneper | GallerySurface::Trinoid => {
            let planar = |rings: usize| -> Result<Vec<f64>, KindError> {
                if p.surface == GallerySurface::Enneper {
                    let disk = ParameterDomain::disk(p.radius, rings, 8)?;
                    return Ok(planar_jacobi_spectrum(WeierstrassData::Enneper, &disk, p.modes)?);
                }
                let portion = noid_portion(3, p.cutoff, rings)?;
                let data = WeierstrassData::JorgeMeeks { ends: 3 };
                Ok(planar_jacobi_spectrum_doubled(data, &portion.lower, &portion.mirror, p.modes)?)
            };
            let (coarse, fine) = (planar(p.reference_rings / 2)?, planar(p.reference_rings)?);
            // P1 eigenvalues converge at O(h²) (measured ratios 4.1–4.5): Richardson b + (b − a)/3.
            Ok(coarse
                .iter()
                .zip(&fine)
                .enumerate()
                .map(|(i, (a, b))| Reference { label: format!("mu{i}"), lambda: b + (b - a) / 3.0 })
                .collect())
        }
    }
}

fn normal_modes(p: &GalleryParams, s: &Prepared) -> Result<(usize, usize, Vec<NormalEigenvalue>), KindError> {
    let count = p.modes + 4;
    let (spectrum, normal) = spectrum_options::normal_spectrum(&s.surface, s.h, p.operator, p.solver, p.sigma, count)?;
    Ok((spectrum.interior_vertices, spectrum.dim, normal))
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
                ],
            ),
            TableDoc::new("lambda0", &[("source", "", "discrete or reference"), ("lambda0", "", "lowest eigenvalue")]),
        ]
    }

    fn validate(p: &GalleryParams) -> Result<(), Rejection> {
        let cylindrical = matches!(
            p.surface,
            GallerySurface::Cylinder | GallerySurface::AlternatingCylinder | GallerySurface::Unduloid
        );
        let min_resolution = if cylindrical { 4 } else { 2 };
        require(p.resolution >= min_resolution, "resolution", "cylinder needs ≥ 4 sectors, Enneper ≥ 2 rings")?;
        require(
            !p.observed_order || p.resolution >= 2 * min_resolution,
            "observed_order",
            "needs a resolution of at least twice the minimum for the coarse mesh",
        )?;
        require(p.radius > 0.0 && p.radius.is_finite(), "radius", "must be finite and > 0")?;
        require(p.length >= 0.0 && p.length.is_finite(), "length", "must be finite and ≥ 0 (0: 5π/4)")?;
        in_range("modes", p.modes, 1..=200)?;
        require(p.sigma.is_finite(), "sigma", "must be finite")?;
        require(
            p.surface != GallerySurface::Trinoid || (p.cutoff > 0.0 && p.cutoff < 3f64.sqrt()),
            "cutoff",
            "must be in (0, √3) (the cut-off disks of the trinoid overlap beyond tan(π/3))",
        )?;
        require(
            p.surface != GallerySurface::Costa || crate::gallery_costa::cutoff_ok(p.cutoff),
            "cutoff",
            "must be in (0, ¼) (Costa: the parameter disks around 0 and ½ overlap beyond)",
        )?;
        require(
            cylindrical || p.reference_rings >= 8,
            "reference_rings",
            "must be ≥ 8 (the coarse reference has half as many)",
        )?;
        delaunay::validate(p)
    }

    fn run(p: &GalleryParams, _ctx: &PointContext) -> Result<PointOutput, KindError> {
        let start = Instant::now();
        let s = prepare(p, p.resolution)?;
        let (interior, dim, normal) = normal_modes(p, &s)?;
        let coarse = if p.observed_order {
            let c = prepare(p, p.resolution / 2)?;
            Some(normal_modes(p, &c)?.2)
        } else {
            None
        };
        // The full 3n pencil only on minimal surfaces: with H ≠ 0 its tangential cluster has
        // negative eigenvalues of no smooth meaning (geom's cylinder tests), so CMC surfaces count
        // normal modes.
        let full = p.relaxation == Relaxation::Full && s.h == 0.0;
        let pencil = if full { OperatorChoice::Full } else { OperatorChoice::Normal };
        let index = JacobiPencil::new(&s.surface, s.h, pencil)?.index(ZERO)?;
        let fit = CmcFit::of(&s.surface)?;
        let residual = CmcFit::residual_for(&s.surface, s.h);
        let reference = references(p)?;
        let seconds = start.elapsed().as_secs_f64();
        let mut out = PointOutput::default();
        if p.export_modes {
            out.artefact(crate::gallery_modes::normal_mode_mesh(&s.surface, s.h, p.modes, p.sigma)?);
        }
        if p.export_mesh {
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
                .float("h", mesh_size(p, p.resolution))
                .count("position", position)
                .float("lambda", lambda)
                .float("reference", r.lambda)
                .float("error", error)
                .float("abs_error", error.abs())
                .float("normal_fraction", fraction);
            if let Some(&(_, lc, _)) = coarse.as_ref().and_then(|c| c.get(k)) {
                row = row.float("order", ((lc - r.lambda).abs() / error.abs()).log2());
            }
            if let (GallerySurface::Trinoid | GallerySurface::Costa, Some(first)) = (p.surface, normal.first()) {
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
        if let (GallerySurface::Trinoid | GallerySurface::Costa, Some(a), Some(b)) =
            (p.surface, normal.get(1), normal.get(2))
        {
            summary = summary.float("double_split", (b.1 - a.1).abs() / a.1.abs());
        }
        out.push("summary", summary);
        for (source, value) in [("discrete", lambda0), ("reference", reference0)] {
            out.push("lambda0", Row::new().text("source", source).float("lambda0", value));
        }
        Ok(out)
    }

    /// The eigensolve on the path the solver takes: cylinder k sectors × k·L/(2πa) rings,
    /// Enneper ~4·rings² vertices, trinoid ~12·(intervals + 1)² (×3 for the full operator); plus the Enneper planar reference
    /// (a sparse solve on ~4·reference_rings² vertices).
    fn estimate(p: &GalleryParams) -> polycmc_engine::kind::Estimate {
        let k = p.resolution as f64;
        let vertices = match p.surface {
            GallerySurface::Cylinder | GallerySurface::AlternatingCylinder => {
                k * (k * length(p) / (2.0 * PI * p.radius)).max(1.0)
            }
            GallerySurface::Enneper => 4.0 * k * k,
            // 2n Coons patches of k × k intervals, doubled across the mirror (n = 3).
            GallerySurface::Trinoid => 12.0 * (k + 1.0) * (k + 1.0),
            GallerySurface::Unduloid => delaunay::unduloid_vertices(p),
            GallerySurface::Costa => crate::gallery_costa::vertices(p.resolution),
        };
        let per_vertex = if p.operator == Operator::Full { 3.0 } else { 1.0 };
        let (bytes, work) = crate::estimates::eigen(per_vertex * vertices, p.solver == Solver::Dense);
        let reference = 4.0 * (p.reference_rings as f64).powi(2);
        let bytes = bytes.max(crate::estimates::sparse_eigen(reference));
        let work = work + crate::estimates::sparse_eigen_work(reference);
        polycmc_engine::kind::Estimate::new(bytes, work, &["resolution", "reference_rings"])
    }
}
