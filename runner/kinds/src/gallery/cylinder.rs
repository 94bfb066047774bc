//! `gallery` surface `cylinder`: the discrete CMC cylinder of thesis §5.1 (Fig. 5.2, first
//! surface). k sectors of radius a, length L (0: the thesis' 5π/4) cut into rings ≈ L·k/(2πa)
//! square quads; it is exactly discrete CMC with Def. 113's H = 1/(a cos(π/k)), fitted over the
//! interior vertices and compared with that prediction.
//!
//! Reference: the Jacobi operator Q = Q^a − H Q^V (Prop. 153/154) converges to the smooth
//! cylinder's −Δ − 1/a² with Dirichlet ends, whose eigenfunctions sin(πjz/L)·e^{imθ} give
//! λ = (πj/L)² + (m² − 1)/a² (j ≥ 1, m ≥ 0; m ≥ 1 twice). Normal modes only: with H ≠ 0 the full
//! operator's tangential cluster reaches below λ₀ (geom's cylinder tests).

use std::f64::consts::{PI, TAU};

use geom::minimal::CmcFit;
use geom::spectra::cylinder_eigenvalues;
use geom::surfaces::cylinder;

use super::{expanded, GalleryStudy, GallerySurface, Prepared, Reference};
use crate::spectrum_options::{Operator, Solver};
use polycmc_engine::kind::{require, KindError, Rejection};
use polycmc_engine::params;

params! {
    /// Parameters of `surface = "cylinder"`.
    pub struct CylinderParams {
        /// Mesh resolution: sectors k of cylinder, alternating_cylinder and unduloid (≥ 4), rings
        /// of Enneper's disk (≥ 2), grid intervals per patch side of trinoid (12·res² triangles
        /// per sheet) and costa (≥ 2).
        resolution: usize = 16,
        /// Cylinder radius a (unduloid: bulge radius B; Enneper: parameter-disk radius r).
        radius: f64 = 1.2,
        /// Cylinder length L (0: the thesis' 5π/4).
        length: f64 = 0.0,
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
        /// Write the discrete surface as a mesh artefact `surface` (OBJ + PLY).
        export_mesh: bool = false,
        /// Write the lowest `modes` normal eigenvectors φ_k (normal-only operator, S-normalized)
        /// as the field mesh `modes` (PLY: scalars phi_k, vectors phi_k·N).
        export_modes: bool = false,
        /// Study label.
        study: GalleryStudy = GalleryStudy::Convergence,
    }
}

/// The length L of a cylinder (`length`, 0: the thesis' 5π/4).
pub(super) fn cylinder_length(length: f64) -> f64 {
    if length > 0.0 {
        length
    } else {
        5.0 * PI / 4.0
    }
}

/// Ring intervals of a cylinder of radius a and length L with k sectors: the nearest integer to
/// L/(2πa/k) (square quads).
pub(super) fn square_rings(radius: f64, length: f64, k: usize) -> usize {
    ((length * k as f64 / (TAU * radius)).round() as usize).max(1)
}

/// The lowest `modes` eigenvalues of −Δ − 1/a² on the cylinder of radius a, length L, Dirichlet
/// ends, labelled by (j, m), multiplicity expanded.
pub(super) fn cylinder_references(radius: f64, length: f64, modes: usize) -> Result<Vec<Reference>, KindError> {
    let smooth = cylinder_eigenvalues(radius, length, modes)?;
    Ok(expanded(smooth.iter().map(|m| (format!("j={},m={}", m.j, m.m), m.lambda, m.multiplicity)), modes))
}

/// Vertices of a k-sector cylinder grid (work estimate).
pub(super) fn cylinder_vertices(radius: f64, length: f64, k: usize) -> f64 {
    let k = k as f64;
    k * (k * length / (2.0 * PI * radius)).max(1.0)
}

/// `radius` and `length` of a cylinder.
pub(super) fn validate_cylinder(radius: f64, length: f64) -> Result<(), Rejection> {
    require(radius > 0.0 && radius.is_finite(), "radius", "must be finite and > 0")?;
    require(length >= 0.0 && length.is_finite(), "length", "must be finite and ≥ 0 (0: 5π/4)")
}

impl GallerySurface for CylinderParams {
    shared_settings!();

    fn prepare(&self, resolution: usize) -> Result<Prepared, KindError> {
        let length = cylinder_length(self.length);
        let surface = cylinder(self.radius, length, resolution, square_rings(self.radius, length, resolution))?;
        let h = CmcFit::of(&surface)?.mean_curvature;
        let expected_h = 1.0 / (self.radius * (PI / resolution as f64).cos());
        Ok(Prepared { surface, h, expected_h, newton_steps: 0, tangential_residual: 0.0 })
    }

    fn references(&self) -> Result<Vec<Reference>, KindError> {
        cylinder_references(self.radius, cylinder_length(self.length), self.modes)
    }

    /// 2πa/k.
    fn mesh_size(&self, resolution: usize) -> f64 {
        TAU * self.radius / resolution as f64
    }

    fn min_resolution(&self) -> (usize, &'static str) {
        (4, "sectors")
    }

    fn vertices(&self) -> f64 {
        cylinder_vertices(self.radius, cylinder_length(self.length), self.resolution)
    }

    fn validate(&self) -> Result<(), Rejection> {
        validate_cylinder(self.radius, self.length)
    }
}
