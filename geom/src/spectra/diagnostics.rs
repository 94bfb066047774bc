//! Eigenvector diagnostics (thesis §6.5: "two-thirds of the eigenvectors are approximately tangent
//! to the surface"): the normal fraction of an ℝ³ⁿ variation field and the index.

use glam::DVec3;

/// An eigenvector counts as normal when at least this share of Σ|v_p|² is normal.
pub const NORMAL_THRESHOLD: f64 = 0.5;

/// Normal fraction Σ_p ⟨v_p, N_p⟩² / Σ_p |v_p|² of a variation field v ∈ ℝ³ⁿ (v_p = v[3p..3p+3])
/// with unit vertex normals N_p; 1 for purely normal, 0 for purely tangential fields (0 for v = 0).
pub fn normal_fraction(v: &[f64], normals: &[DVec3]) -> f64 {
    let mut normal = 0.0;
    let mut total = 0.0;
    for (p, n) in normals.iter().enumerate() {
        let vp = DVec3::new(v[3 * p], v[3 * p + 1], v[3 * p + 2]);
        normal += vp.dot(*n).powi(2);
        total += vp.length_squared();
    }
    if total > 0.0 {
        normal / total
    } else {
        0.0
    }
}

/// The index: the number of eigenvalues below −`tolerance` whose eigenvector is normal
/// (normal fraction ≥ [`NORMAL_THRESHOLD`]); tangential near-zero modes are not counted.
pub fn index_of(values: &[f64], normal_fractions: &[f64], tolerance: f64) -> usize {
    values.iter().zip(normal_fractions).filter(|(&l, &f)| l < -tolerance && f >= NORMAL_THRESHOLD).count()
}
