//! `gallery` surface `costa`: the symmetric portion of Costa's genus-1 surface (Weierstrass data
//! f = ℘, g = A/℘′ on the unit square torus; thesis §6.5, Fig. 6.9) — the torus minus three
//! parameter disks of radius ρ = `cutoff` around the ends 0 (planar), ½ and i/2 (catenoidal)
//! (geom::surfaces::costa_portion: Coons patches on the fundamental pentagon and its 8 exact
//! images, a D₄-symmetric mesh with `resolution` intervals per patch side, X in closed form by ζ
//! and ℘), moved to a discrete minimal surface by normal-gauge Newton.
//!
//! Reference: the planar problem Λ⁻²(−Δ₀ − V), V = 8|g′|²/(1 + |g|²)², on the same torus domain
//! (P1 with the flat torus metric, Dirichlet on the three circles;
//! geom::spectra::planar_jacobi_spectrum_torus), Richardson of reference_rings/2 and
//! reference_rings intervals, or Romberg over `reference_levels` ≥ 3 meshes. On the uniform mesh
//! the levels reach their asymptotic O(h²) order only near 64 intervals (orders 1.91–1.98 over
//! 16/32/64 at ρ = 0.05), so gallery/costa.toml's reference study takes five levels 4…64; grading
//! the mesh towards the ends by the surface metric makes the orders worse
//! (geom::surfaces::costa_portion, **Measured**). The double eigenvalues λ₁ = λ₂
//! (half-turn-odd eigenfunctions, the 2-dimensional representation of D₄) are reported as
//! `double_split`.
//!
//! The surface stays at the normal-gauge critical point: full relaxation (`relaxation = "full"`)
//! does not converge on Costa — tangentially shifted Newton, metric-graded start meshes and
//! tangential area descent alternated with normal-gauge Newton were tried and measured
//! (geom::minimal::relaxation, module doc) — so the gallery's Costa rows carry the normal-only
//! operator.

use geom::spectra::planar_jacobi_spectrum_torus;
use geom::surfaces::{costa_portion, WeierstrassData};

use super::{
    critical_point, crossing_ok, reference_rings_ok, richardson, Crossing, GalleryStudy, GallerySurface, Prepared,
    Reference, Relaxation,
};
use crate::spectrum_options::{Operator, Solver};
use polycmc_engine::kind::{require, KindError, Rejection};
use polycmc_engine::params;

params! {
    /// Parameters of `surface = "costa"`.
    pub struct CostaParams {
        /// Grid intervals per patch side (≥ 2; the portion has ≈ 40·res² vertices).
        resolution: usize = 16,
        /// Radius ρ of the parameter disks cut out around the ends 0, ½, i/2 (ρ < ¼).
        cutoff: f64 = 0.05,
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
        /// reference_rings intervals.
        reference_rings: usize = 64,
        /// normal_gauge, or full (every vertex free; on a minimal surface the certified index is
        /// then that of the full 3n operator, which is at a critical point).
        relaxation: Relaxation = Relaxation::NormalGauge,
        /// Meshes of the planar reference's Richardson extrapolation: 2 (reference_rings/2 and
        /// reference_rings), or 3–6 (reference_rings/2^k, Romberg with error estimates in the
        /// `reference` table).
        reference_levels: usize = 2,
        /// Rank k of a reference eigenvalue μ_k whose zero in ρ is sought (study "crossing"):
        /// Brent's method on the Romberg-extrapolated μ_k(ρ) (reference_levels ≥ 3) over
        /// [cutoff − crossing_width, cutoff + crossing_width]; the point then writes only the
        /// `crossing` table (no discrete surface).
        crossing: Option<usize> = None,
        /// Half-width of the bracket of the crossing search around `cutoff`.
        crossing_width: f64 = 0.01,
        /// Write the discrete surface as a mesh artefact `surface` (OBJ + PLY).
        export_mesh: bool = false,
        /// Write the lowest `modes` normal eigenvectors as the field mesh `modes`.
        export_modes: bool = false,
        /// Study label.
        study: GalleryStudy = GalleryStudy::Convergence,
    }
}

impl GallerySurface for CostaParams {
    shared_settings!();

    fn prepare(&self, resolution: usize) -> Result<Prepared, KindError> {
        critical_point(&costa_portion(self.cutoff, resolution)?.surface, 0.0, self.relaxation, 80)
    }

    fn references(&self) -> Result<Vec<Reference>, KindError> {
        self.references_at(self.cutoff)
    }

    fn references_at(&self, cutoff: f64) -> Result<Vec<Reference>, KindError> {
        richardson(self.reference_rings, self.reference_levels, |m| {
            let domain = costa_portion(cutoff, m)?.domain;
            Ok(planar_jacobi_spectrum_torus(WeierstrassData::Costa, &domain, self.modes)?)
        })
    }

    /// 1/resolution (parameter units; the fundamental pentagon's sides carry 2·resolution
    /// intervals).
    fn mesh_size(&self, resolution: usize) -> f64 {
        1.0 / resolution as f64
    }

    fn min_resolution(&self) -> (usize, &'static str) {
        (2, "grid intervals")
    }

    /// 8 copies of 5 patches of (resolution + 1)² nodes, welded (≈ 40·res²).
    fn vertices(&self) -> f64 {
        40.0 * (self.resolution as f64 + 1.0).powi(2)
    }

    fn reference_vertices(&self) -> f64 {
        4.0 * (self.reference_rings as f64).powi(2)
    }

    fn validate(&self) -> Result<(), Rejection> {
        require(
            self.cutoff > 0.0 && self.cutoff < 0.25,
            "cutoff",
            "must be in (0, ¼) (Costa: the parameter disks around 0 and ½ overlap beyond)",
        )?;
        reference_rings_ok(self.reference_rings, self.reference_levels)?;
        let bracket = self.crossing().map(|c| c.bracket);
        crossing_ok(self.crossing, bracket, 0.25, self.reference_levels, self.modes)
    }

    fn relaxation(&self) -> Relaxation {
        self.relaxation
    }

    fn reference_levels(&self) -> usize {
        self.reference_levels
    }

    fn crossing(&self) -> Option<Crossing> {
        self.crossing.map(|mode| Crossing {
            mode,
            bracket: [self.cutoff - self.crossing_width, self.cutoff + self.crossing_width],
        })
    }

    fn double_eigenvalue(&self) -> bool {
        true
    }
}
