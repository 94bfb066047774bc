//! `gallery` surface `costa`: the symmetric portion of Costa's genus-1 surface (thesis §6.5,
//! Fig. 6.9) — the square torus minus three parameter disks of radius `cutoff` around the ends
//! 0, ½, i/2 (geom::surfaces::costa_portion, D₄-symmetric mesh with `resolution` intervals per
//! patch side), moved to a discrete minimal surface by normal-gauge Newton in gallery.rs, against
//! the planar reference Λ⁻²(−Δ₀ − V) on the same torus domain
//! (geom::spectra::planar_jacobi_spectrum_torus). The double eigenvalues λ₁ = λ₂ (half-turn-odd
//! eigenfunctions, the 2-dimensional representation of D₄) are reported as `double_split`.

use geom::spectra::planar_jacobi_spectrum_torus;
use geom::surfaces::{costa_portion, WeierstrassData};
use geom::Surface;

use polycmc_engine::kind::KindError;

/// The sampled portion (before Newton).
pub(crate) fn start_surface(cutoff: f64, resolution: usize) -> Result<Surface, KindError> {
    Ok(costa_portion(cutoff, resolution)?.surface)
}

/// Mesh size 1/resolution (parameter units; the fundamental pentagon's sides carry 2·resolution
/// intervals).
pub(crate) fn mesh_size(resolution: usize) -> f64 {
    1.0 / resolution as f64
}

/// Richardson b + (b − a)/3 of the planar P1 torus reference on rings/2 and rings intervals.
pub(crate) fn reference_values(cutoff: f64, rings: usize, modes: usize) -> Result<Vec<f64>, KindError> {
    let planar = |m: usize| -> Result<Vec<f64>, KindError> {
        Ok(planar_jacobi_spectrum_torus(WeierstrassData::Costa, &costa_portion(cutoff, m)?.domain, modes)?)
    };
    let (coarse, fine) = (planar(rings / 2)?, planar(rings)?);
    Ok(coarse.iter().zip(&fine).map(|(a, b)| b + (b - a) / 3.0).collect())
}

/// Whether the cut-off radius is admissible: the disks around 0 and ½ are disjoint for ρ < ¼.
pub(crate) fn cutoff_ok(cutoff: f64) -> bool {
    cutoff > 0.0 && cutoff < 0.25
}

/// Vertices of the portion: 8 copies of 5 patches of (resolution + 1)² nodes, welded (≈ 40·res²).
pub(crate) fn vertices(resolution: usize) -> f64 {
    40.0 * (resolution as f64 + 1.0).powi(2)
}
