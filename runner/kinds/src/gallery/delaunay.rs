//! `gallery` surfaces of Delaunay type (thesis §5.1, Fig. 5.2):
//!
//! - `alternating_cylinder`: the second example of Fig. 5.2 (radii a and b alternating with the
//!   parity of j + ℓ, b solved by geom so that Def. 113 holds with one H at both vertex types),
//!   k sectors, ring spacing e = L/rings with rings ≈ L·k/(2πa) (square quads). It converges to
//!   the smooth cylinder of radius a (b → a, H → 1/a at O(1/k²)), so its spectrum of
//!   Q = Q^a − H Q^V (Prop. 153/154) is compared with −Δ − 1/a², λ = (πj/L)² + (m² − 1)/a².
//!   The surface is exactly discrete CMC (no Newton): H is the solved constant, checked against
//!   the least-squares fit over every interior vertex.
//! - `unduloid`: the smooth unduloid of bulge radius B = `radius` and neck radius n = `neck`
//!   (geom::surfaces::Unduloid, closed form in the conformal meridian parameter t), the portion
//!   t ∈ [−τ, τ], τ = `periods`·T/2 (T the conformal period; bulge at t = 0), sampled on k
//!   sectors × round(2τk/2π) rings (square quads in the conformal metric), then made discrete CMC
//!   with the same boundary and the smooth H = 2/(n + B) of Def. 113 held fixed: normal-gauge
//!   Newton, and with `relaxation = "full"` Levenberg–Marquardt with every vertex free
//!   (∇area = H∇vol to 1e-12·scale). Reference: the Sturm–Liouville spectrum of −Δ − |A|² per
//!   angular mode m with Dirichlet ends (geom::spectra::unduloid_eigenvalues by Chebyshev
//!   collocation; geom's tests check it against shooting and the cylinder). An integer
//!   `periods` puts both ends at necks or bulges, where the axial translation's Jacobi field
//!   ⟨e_z, N⟩ (odd in t, vanishing where r′ = 0) is a Dirichlet zero mode: the index is not
//!   defined and the reference's λ = ±1e-13 would count at random, so such portions are rejected.

use std::f64::consts::TAU;

use geom::minimal::CmcFit;
use geom::spectra::unduloid_eigenvalues;
use geom::surfaces::{AlternatingCylinder, Unduloid};

use super::cylinder::{cylinder_length, cylinder_references, cylinder_vertices, square_rings, validate_cylinder};
use super::{critical_point, expanded, GalleryStudy, GallerySurface, Prepared, Reference, Relaxation};
use crate::spectrum_options::{Operator, Solver};
use polycmc_engine::kind::{require, KindError, Rejection};
use polycmc_engine::params;

params! {
    /// Parameters of `surface = "alternating_cylinder"`.
    pub struct AlternatingCylinderParams {
        /// Sectors k (≥ 4, even; a multiple of 4 with observed_order).
        resolution: usize = 16,
        /// Radius a of the vertices with j + ℓ even.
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
        /// Write the lowest `modes` normal eigenvectors as the field mesh `modes`.
        export_modes: bool = false,
        /// Study label.
        study: GalleryStudy = GalleryStudy::Convergence,
    }
}

params! {
    /// Parameters of `surface = "unduloid"`.
    pub struct UnduloidParams {
        /// Sectors k (≥ 4).
        resolution: usize = 16,
        /// Bulge radius B.
        radius: f64 = 1.2,
        /// Neck radius n (≤ radius, the bulge radius B; n = B is the cylinder).
        neck: f64 = 0.5,
        /// Portion t ∈ [−τ, τ] of the conformal meridian, τ = periods·T/2 (bulge at 0).
        periods: f64 = 0.8,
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
        /// normal_gauge, or full (then Levenberg–Marquardt with every vertex free).
        relaxation: Relaxation = Relaxation::NormalGauge,
        /// Write the discrete surface as a mesh artefact `surface` (OBJ + PLY).
        export_mesh: bool = false,
        /// Write the lowest `modes` normal eigenvectors as the field mesh `modes`.
        export_modes: bool = false,
        /// Study label.
        study: GalleryStudy = GalleryStudy::Convergence,
    }
}

impl GallerySurface for AlternatingCylinderParams {
    shared_settings!();

    fn prepare(&self, resolution: usize) -> Result<Prepared, KindError> {
        let length = cylinder_length(self.length);
        let rings = square_rings(self.radius, length, resolution);
        let c = AlternatingCylinder::solve(self.radius, length / rings as f64, resolution)?;
        let surface = c.surface(rings)?;
        // The fit over all interior vertices is independent of the two-vertex solve.
        let h = CmcFit::of(&surface)?.mean_curvature;
        Ok(Prepared { surface, h, expected_h: c.mean_curvature, newton_steps: 0, tangential_residual: 0.0 })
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
        validate_cylinder(self.radius, self.length)?;
        require(
            self.resolution.is_multiple_of(2) && (!self.observed_order || self.resolution.is_multiple_of(4)),
            "resolution",
            "alternating_cylinder needs an even number of sectors (and of the half resolution with observed_order)",
        )
    }
}

impl UnduloidParams {
    /// The smooth unduloid and its portion [−τ, τ].
    fn portion(&self) -> Result<(Unduloid, f64), KindError> {
        let u = Unduloid::new(self.neck, self.radius)?;
        let tau = 0.5 * self.periods * u.period();
        Ok((u, tau))
    }
}

/// Rings of the portion at k sectors: conformal step ≈ 2π/k.
fn unduloid_rings(tau: f64, k: usize) -> usize {
    ((2.0 * tau * k as f64 / TAU).round() as usize).max(2)
}

impl GallerySurface for UnduloidParams {
    shared_settings!();

    /// Sample, normal-gauge Newton at the smooth H, optionally Levenberg–Marquardt with all
    /// vertices free.
    fn prepare(&self, k: usize) -> Result<Prepared, KindError> {
        let (u, tau) = self.portion()?;
        let start = u.sample(-tau, tau, k, unduloid_rings(tau, k))?;
        // Measured: 24 accepted full steps at k = 16, 80 at k = 32 (the vertices slide along the
        // meridian through the slow tangential cluster); 300 leaves room.
        critical_point(&start, u.mean_curvature(), self.relaxation, 300)
    }

    /// The lowest `modes` eigenvalues of the smooth unduloid portion (multiplicity expanded),
    /// labelled by (j, m) with j = 1 the ground state of each angular mode (as for the cylinder).
    fn references(&self) -> Result<Vec<Reference>, KindError> {
        let (u, tau) = self.portion()?;
        // m ≤ modes/2 + 1 and j ≤ modes/2 + 1 contain the lowest `modes` (each m ≥ 1 counts twice,
        // λ grows in both j and m).
        let reach = self.modes / 2 + 2;
        let smooth = unduloid_eigenvalues(&u, -tau, tau, reach, reach, false)?;
        Ok(expanded(smooth.iter().map(|m| (format!("j={},m={}", m.j + 1, m.m), m.lambda, m.multiplicity)), self.modes))
    }

    /// 2πB/k.
    fn mesh_size(&self, resolution: usize) -> f64 {
        TAU * self.radius / resolution as f64
    }

    fn min_resolution(&self) -> (usize, &'static str) {
        (4, "sectors")
    }

    /// Interior vertices of the grid (0 if the parameters are bad).
    fn vertices(&self) -> f64 {
        self.portion().map_or(0.0, |(_, tau)| (self.resolution * unduloid_rings(tau, self.resolution)) as f64)
    }

    fn validate(&self) -> Result<(), Rejection> {
        require(self.radius > 0.0 && self.radius.is_finite(), "radius", "must be finite and > 0")?;
        require(
            self.neck > 0.0 && self.neck <= self.radius && self.neck >= 1e-3 * self.radius,
            "neck",
            "unduloid: need 1e-3·radius ≤ neck ≤ radius (radius is the bulge; neck = radius is the cylinder)",
        )?;
        require(
            self.periods > 0.0 && self.periods <= 4.0,
            "periods",
            "unduloid: portion length in conformal periods, in (0, 4]",
        )?;
        require(
            (self.periods - self.periods.round()).abs() > 1e-3,
            "periods",
            "unduloid: an integer number of periods ends at necks/bulges, where the translation ⟨e_z, N⟩ is a zero mode",
        )
    }

    fn relaxation(&self) -> Relaxation {
        self.relaxation
    }
}
