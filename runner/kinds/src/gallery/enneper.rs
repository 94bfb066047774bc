//! `gallery` surface `enneper`: Enneper's disk |w| < r in its classical scale (Weierstrass data
//! f = 2, g = w; thesis §6.5), sampled on the ring disk (base 8, keeps w ↦ iw) and moved to a
//! discrete minimal surface by normal-gauge Newton (geom::minimal; the area-descending Alg. 98
//! slides off the unstable r > 1 portions).
//!
//! Reference: on a minimal surface the Jacobi operator −Δ − |A|² is conformal to the planar
//! problem Λ⁻²(−Δ₀ − V) on the parameter disk, V = 8|g′|²/(1 + |g|²)² (the pulled-back
//! Gauss-map energy density, Λ² the conformal factor), Dirichlet on |w| = r; its eigenvalues are
//! the Richardson extrapolation of two fine P1 solutions (geom::spectra::planar_jacobi_spectrum).
//! r = 1 is exactly critical: the Jacobi field (1 − |w|²)/(1 + |w|²) of the vertical translation
//! vanishes on |w| = 1, so the index is 0 for r < 1 and 1 for 1 < r < √3.

use geom::spectra::planar_jacobi_spectrum;
use geom::surfaces::{weierstrass_surface, ParameterDomain, WeierstrassData};

use super::{
    critical_point, reference_rings_ok, richardson, GalleryStudy, GallerySurface, Prepared, Reference, Relaxation,
};
use crate::spectrum_options::{Operator, Solver};
use polycmc_engine::kind::{require, KindError, Rejection};
use polycmc_engine::params;

params! {
    /// Parameters of `surface = "enneper"`.
    pub struct EnneperParams {
        /// Rings of the parameter disk (≥ 2; the mesh has ~4·rings² vertices).
        resolution: usize = 16,
        /// Parameter-disk radius r (r = 1 is critical).
        radius: f64 = 1.2,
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
        /// reference_rings rings (Enneper: ring disk, base 8; trinoid, costa: grid intervals).
        reference_rings: usize = 64,
        /// normal_gauge, or full (every vertex free; on a minimal surface the certified index is
        /// then that of the full 3n operator, which is at a critical point).
        relaxation: Relaxation = Relaxation::NormalGauge,
        /// Write the discrete surface as a mesh artefact `surface` (OBJ + PLY).
        export_mesh: bool = false,
        /// Write the lowest `modes` normal eigenvectors as the field mesh `modes`.
        export_modes: bool = false,
        /// Study label.
        study: GalleryStudy = GalleryStudy::Convergence,
    }
}

impl GallerySurface for EnneperParams {
    shared_settings!();

    fn prepare(&self, resolution: usize) -> Result<Prepared, KindError> {
        let start = weierstrass_surface(WeierstrassData::Enneper, &ParameterDomain::disk(self.radius, resolution, 8)?)?;
        critical_point(&start, 0.0, self.relaxation, 80)
    }

    fn references(&self) -> Result<Vec<Reference>, KindError> {
        richardson(self.reference_rings, 2, |rings| {
            let disk = ParameterDomain::disk(self.radius, rings, 8)?;
            Ok(planar_jacobi_spectrum(WeierstrassData::Enneper, &disk, self.modes)?)
        })
    }

    /// r/rings (parameter units).
    fn mesh_size(&self, resolution: usize) -> f64 {
        self.radius / resolution as f64
    }

    fn min_resolution(&self) -> (usize, &'static str) {
        (2, "rings")
    }

    fn vertices(&self) -> f64 {
        4.0 * (self.resolution as f64).powi(2)
    }

    fn reference_vertices(&self) -> f64 {
        4.0 * (self.reference_rings as f64).powi(2)
    }

    fn validate(&self) -> Result<(), Rejection> {
        require(self.radius > 0.0 && self.radius.is_finite(), "radius", "must be finite and > 0")?;
        reference_rings_ok(self.reference_rings, 2)
    }

    fn relaxation(&self) -> Relaxation {
        self.relaxation
    }
}
