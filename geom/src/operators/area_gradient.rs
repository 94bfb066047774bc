//! Discrete area and its gradient (thesis §4.2, eq. 4.3): area M_h = Σ_T area T and
//! ∇_p area M_h = ½ Σ_{T=(p,q,r) ∈ star p} J(r − q), with J the rotation by π/2 in the oriented
//! plane of T, i.e. J e = N_T × e.

use glam::DVec3;

use crate::geometry::{face_area_vector, face_points};
use crate::mesh::SurfaceMesh;

/// Total Euclidean area Σ_T ½ |(q − p) × (r − p)|.
pub fn area(mesh: &SurfaceMesh, positions: &[DVec3]) -> f64 {
    (0..mesh.face_count()).map(|f| face_area_vector(mesh, positions, f).length()).sum()
}

/// Gradient of the area with respect to every vertex (eq. 4.3), including boundary vertices:
/// each triangle contributes ½ N_T × (r − q) at its corner p (the height direction of T towards p,
/// with length ½|r − q|). Degenerate triangles (zero area, no normal) contribute nothing.
pub fn area_gradient(mesh: &SurfaceMesh, positions: &[DVec3]) -> Vec<DVec3> {
    let mut grad = vec![DVec3::ZERO; mesh.vertex_count()];
    for f in 0..mesh.face_count() {
        let pts = face_points(mesh, positions, f);
        let normal = (pts[1] - pts[0]).cross(pts[2] - pts[0]).normalize_or_zero();
        for (i, &v) in mesh.face(f).iter().enumerate() {
            let opposite = pts[(i + 2) % 3] - pts[(i + 1) % 3];
            grad[v] += 0.5 * normal.cross(opposite);
        }
    }
    grad
}

/// Eq. 4.3's residual made scale-free, per vertex: |∇_p area| / Σ_{T∋p} ½|edge of T opposite p|,
/// the length of the sum over the total length of its terms (≤ 1; 0 where the star is minimal).
pub fn relative_area_gradient(mesh: &SurfaceMesh, positions: &[DVec3]) -> Vec<f64> {
    let grad = area_gradient(mesh, positions);
    let mut scale = vec![0.0; mesh.vertex_count()];
    for f in 0..mesh.face_count() {
        let pts = face_points(mesh, positions, f);
        for (i, &v) in mesh.face(f).iter().enumerate() {
            scale[v] += 0.5 * (pts[(i + 2) % 3] - pts[(i + 1) % 3]).length();
        }
    }
    grad.iter().zip(scale).map(|(g, s)| g.length() / s).collect()
}

/// The largest [`relative_area_gradient`] over interior vertices: 0 up to rounding for a discrete
/// minimal surface (§4.2: ∇_p area = 0 at every interior vertex).
pub fn max_relative_area_gradient(mesh: &SurfaceMesh, positions: &[DVec3]) -> f64 {
    let rel = relative_area_gradient(mesh, positions);
    (0..mesh.vertex_count()).filter(|&v| !mesh.is_boundary_vertex(v)).map(|v| rel[v]).fold(0.0, f64::max)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::surfaces::{icosphere, rectangle_grid, DiagonalPattern};

    /// Central differences of `area` reproduce eq. 4.3 on a non-planar random mesh; the
    /// truncation error is O(ε²)·|∇²area| ≈ 1e-10 for ε = 1e-5, so 1e-8 is a safe bound.
    #[test]
    fn area_gradient_matches_finite_differences() {
        let mut s = icosphere(1.0, 1).unwrap();
        let mut seed = 7u64;
        for p in s.positions.iter_mut() {
            *p += 0.1 * crate::operators::test_support::random_vec(&mut seed);
        }
        let g = area_gradient(&s.mesh, &s.positions);
        let eps = 1e-5;
        for v in [0, 5, 17] {
            for c in 0..3 {
                let fd = crate::operators::test_support::central_difference_scalar(&s.positions, v, c, eps, |p| {
                    area(&s.mesh, p)
                });
                assert!((fd - g[v][c]).abs() < 1e-8, "v {v} c {c}: fd {fd} vs {}", g[v][c]);
            }
        }
    }

    /// A flat grid is critical for area at interior vertices (exact zero up to rounding) and its
    /// area is x0·y0.
    #[test]
    fn planar_grid_is_critical() {
        let s = rectangle_grid(2.0, 3.0, 5, 4, DiagonalPattern::Alternating).unwrap();
        assert!((area(&s.mesh, &s.positions) - 6.0).abs() < 1e-13);
        let g = area_gradient(&s.mesh, &s.positions);
        for v in 0..s.mesh.vertex_count() {
            if !s.mesh.is_boundary_vertex(v) {
                assert!(g[v].length() < 1e-14);
            }
        }
    }
}
