//! Discrete mean curvature vector (thesis Def. 82): H⃗(p) := ∇_p area M_h, which at an interior
//! vertex equals the cotangent formula of Lemma 81, ½ Σ_j (cot α_j + cot β_j)(p − q_j).

use glam::DVec3;

use crate::geometry::IntrinsicGeometry;
use crate::mesh::SurfaceMesh;

pub use super::area_gradient::area_gradient as mean_curvature_vector;

/// Lemma 81's cotangent form ½ Σ_edges (cot α + cot β)(p − q) at every vertex. It equals
/// [`mean_curvature_vector`] at interior vertices; at boundary vertices it omits the boundary-edge
/// terms that eq. 4.3 contains, so only interior values are meaningful.
pub fn mean_curvature_cotan(mesh: &SurfaceMesh, geometry: &IntrinsicGeometry, positions: &[DVec3]) -> Vec<DVec3> {
    let mut h = vec![DVec3::ZERO; mesh.vertex_count()];
    for e in 0..mesh.edge_count() {
        let [p, q] = mesh.edge_vertices(e);
        let w = geometry.cotan_weight(mesh, e);
        h[p] += w * (positions[p] - positions[q]);
        h[q] += w * (positions[q] - positions[p]);
    }
    h
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::surfaces::torus;

    /// Lemma 81 is an identity: both formulas agree to rounding at every interior vertex of a
    /// curved closed mesh (relative 1e-13 of the one-ring size).
    #[test]
    fn cotan_formula_equals_area_gradient() {
        let s = torus(2.0, 0.7, 12, 9).unwrap();
        let g = IntrinsicGeometry::from_positions(&s.mesh, &s.positions).unwrap();
        let a = mean_curvature_vector(&s.mesh, &s.positions);
        let b = mean_curvature_cotan(&s.mesh, &g, &s.positions);
        for v in 0..s.mesh.vertex_count() {
            assert!((a[v] - b[v]).length() < 1e-13 * (1.0 + a[v].length()), "vertex {v}");
        }
    }
}
