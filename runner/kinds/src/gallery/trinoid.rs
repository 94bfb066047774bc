//! `gallery` surface `trinoid`: the symmetric Jorge–Meeks trinoid portion (Weierstrass data
//! f = 1/(w³ − 1)², g = w²; thesis §6.5, Fig. 6.8). The sphere minus the disks bounded by the
//! circles |w − cω_k| = ρ (ρ = `cutoff`, c = √(1 + ρ²), orthogonal to |w| = 1 so that the mirror
//! w ↦ 1/w̄ keeps the portion), X in closed form (geom::surfaces::noid_portion), meshed by Coons
//! patches on the 12 copies of the fundamental region (exact 3-fold, mirror and reflection
//! symmetry), moved to a discrete minimal surface by normal-gauge Newton.
//!
//! Reference: the planar problem Λ⁻²(−Δ₀ − V), V = 8|g′|²/(1 + |g|²)², on the lower piece of the
//! parameter domain with Neumann ∪ Dirichlet conditions on the mirror arcs (the even and odd modes
//! of the doubled surface; geom::spectra::planar_jacobi_spectrum_doubled), Richardson of P1 on
//! reference_rings/2 and reference_rings grid intervals. The 3-fold symmetry forces the double
//! eigenvalue λ₁ = λ₂ (its split is reported as `double_split`).

use geom::spectra::planar_jacobi_spectrum_doubled;
use geom::surfaces::{noid_portion, WeierstrassData};

use super::{
    critical_point, crossing_ok, reference_rings_ok, richardson, Crossing, GalleryStudy, GallerySurface, Prepared,
    Reference, Relaxation,
};
use crate::spectrum_options::{Operator, Solver};
use polycmc_engine::kind::{require, KindError, Rejection};
use polycmc_engine::params;

params! {
    /// Parameters of `surface = "trinoid"`.
    pub struct TrinoidParams {
        /// Grid intervals per side of the fundamental region (≥ 2; 12·res² triangles per sheet).
        resolution: usize = 16,
        /// Radius ρ of the cut-off circles (trinoid: |w − cω_k| = ρ, c = √(1 + ρ²), ρ < √3;
        /// costa: parameter disks around the ends, ρ < ¼).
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
        /// reference_rings grid intervals.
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
        /// Also write the `thesis` table: the lowest four normal eigenvalues (the point's operator
        /// with the consistent mass of Lemma 156, and the normal pencil with lumped mass) beside
        /// the thesis' −3.79, −1.31, −1.31, 0.014 (§6.5), as ratios λ_k/|λ₀| and scaled to the
        /// thesis' λ₀.
        thesis_comparison: bool = false,
        /// Write the discrete surface as a mesh artefact `surface` (OBJ + PLY).
        export_mesh: bool = false,
        /// Write the lowest `modes` normal eigenvectors as the field mesh `modes`.
        export_modes: bool = false,
        /// Study label.
        study: GalleryStudy = GalleryStudy::Convergence,
    }
}

impl GallerySurface for TrinoidParams {
    shared_settings!();

    fn prepare(&self, resolution: usize) -> Result<Prepared, KindError> {
        critical_point(&noid_portion(3, self.cutoff, resolution)?.surface, 0.0, self.relaxation, 80)
    }

    fn references(&self) -> Result<Vec<Reference>, KindError> {
        self.references_at(self.cutoff)
    }

    fn references_at(&self, cutoff: f64) -> Result<Vec<Reference>, KindError> {
        richardson(self.reference_rings, self.reference_levels, |rings| {
            let portion = noid_portion(3, cutoff, rings)?;
            let data = WeierstrassData::JorgeMeeks { ends: 3 };
            Ok(planar_jacobi_spectrum_doubled(data, &portion.lower, &portion.mirror, self.modes)?)
        })
    }

    /// 1/resolution (parameter units: the fundamental region's straight side has length 1).
    fn mesh_size(&self, resolution: usize) -> f64 {
        1.0 / resolution as f64
    }

    fn min_resolution(&self) -> (usize, &'static str) {
        (2, "grid intervals")
    }

    /// 2n Coons patches of k × k intervals, doubled across the mirror (n = 3).
    fn vertices(&self) -> f64 {
        12.0 * (self.resolution as f64 + 1.0).powi(2)
    }

    fn reference_vertices(&self) -> f64 {
        4.0 * (self.reference_rings as f64).powi(2)
    }

    fn validate(&self) -> Result<(), Rejection> {
        require(
            self.cutoff > 0.0 && self.cutoff < 3f64.sqrt(),
            "cutoff",
            "must be in (0, √3) (the cut-off disks of the trinoid overlap beyond tan(π/3))",
        )?;
        reference_rings_ok(self.reference_rings, self.reference_levels)?;
        let bracket = self.crossing().map(|c| c.bracket);
        crossing_ok(self.crossing, bracket, 3f64.sqrt(), self.reference_levels, self.modes)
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

    fn thesis_eigenvalues(&self) -> Option<&'static [f64]> {
        self.thesis_comparison.then_some(&THESIS_EIGENVALUES[..])
    }
}

/// The first four eigenvalues of the thesis' discrete trinoid (§6.5, Fig. 6.8: "approximately
/// −3.79, −1.31, −1.31, 0.014").
const THESIS_EIGENVALUES: [f64; 4] = [-3.79, -1.31, -1.31, 0.014];
