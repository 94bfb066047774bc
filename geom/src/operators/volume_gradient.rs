//! Oriented volume of the cone over the origin and its gradient (thesis §4.2, eq. 4.5):
//! vol M_h = ⅙ Σ_{T=(p,q,r)} ⟨p, q × r⟩ and ∇_p vol M_h = ⅙ Σ_{T=(p,q,r) ∈ star p} q × r.

use glam::DVec3;

use crate::geometry::face_points;
use crate::mesh::SurfaceMesh;

/// Oriented volume ⅙ Σ_T ⟨p, q × r⟩.
pub fn volume(mesh: &SurfaceMesh, positions: &[DVec3]) -> f64 {
    (0..mesh.face_count())
        .map(|f| {
            let [p, q, r] = face_points(mesh, positions, f);
            p.dot(q.cross(r)) / 6.0
        })
        .sum()
}

/// Gradient of the oriented volume at every vertex (eq. 4.5): corner p of T = (p, q, r), taken in
/// the face's cyclic order, receives (q × r)/6.
pub fn volume_gradient(mesh: &SurfaceMesh, positions: &[DVec3]) -> Vec<DVec3> {
    let mut grad = vec![DVec3::ZERO; mesh.vertex_count()];
    for f in 0..mesh.face_count() {
        let pts = face_points(mesh, positions, f);
        for (i, &v) in mesh.face(f).iter().enumerate() {
            grad[v] += pts[(i + 1) % 3].cross(pts[(i + 2) % 3]) / 6.0;
        }
    }
    grad
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::surfaces::icosphere;

    /// The volume of an inscribed icosphere approaches 4π/3 from below; the gradient matches
    /// central differences (volume is cubic in the positions, so central differences are exact up to
    /// the O(ε²) term ε²·(1/6)·|third derivative| ≈ 1e-11 and rounding ≈ 1e-11).
    #[test]
    fn volume_gradient_matches_finite_differences() {
        let s = icosphere(1.0, 3).unwrap();
        let v = volume(&s.mesh, &s.positions);
        assert!(v < 4.0 * std::f64::consts::PI / 3.0 && v > 0.97 * 4.0 * std::f64::consts::PI / 3.0);
        let g = volume_gradient(&s.mesh, &s.positions);
        let eps = 1e-5;
        for vert in [0, 11, 40] {
            for c in 0..3 {
                let fd = crate::operators::test_support::central_difference_scalar(&s.positions, vert, c, eps, |p| {
                    volume(&s.mesh, p)
                });
                assert!((fd - g[vert][c]).abs() < 1e-9);
            }
        }
    }
}
