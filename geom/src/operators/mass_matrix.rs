//! The P1 mass matrix S of the L² inner product on S_h (thesis Lemma 156):
//! ∫_T ψ_p² = area T/6 and ∫_T ψ_p ψ_q = area T/12, so S_jj = Σ_{T∋p_j} area T/6 · I₃ and
//! S_ij = Σ_{T∋p_i,p_j} area T/12 · I₃, restricted to interior vertices.

use super::interior_vertices::InteriorVertices;
use crate::geometry::IntrinsicGeometry;
use crate::linalg::Triplet;
use crate::mesh::SurfaceMesh;

/// Scalar n × n mass matrix M over the interior vertices (the S of Lemma 156 is M ⊗ I₃).
pub fn scalar_mass_triplets(
    mesh: &SurfaceMesh,
    geometry: &IntrinsicGeometry,
    interior: &InteriorVertices,
) -> Vec<Triplet> {
    let mut out = Vec::with_capacity(9 * mesh.face_count());
    for f in 0..mesh.face_count() {
        let area = geometry.face_areas[f];
        let verts = mesh.face(f);
        for &vi in &verts {
            let Some(i) = interior.index[vi] else { continue };
            for &vj in &verts {
                let Some(j) = interior.index[vj] else { continue };
                out.push((i, j, if i == j { area / 6.0 } else { area / 12.0 }));
            }
        }
    }
    out
}

/// The 3n × 3n mass matrix S = M ⊗ I₃ of Lemma 156, unknown 3k + c for coordinate c of vertex k.
pub fn mass_matrix_triplets(
    mesh: &SurfaceMesh,
    geometry: &IntrinsicGeometry,
    interior: &InteriorVertices,
) -> Vec<Triplet> {
    scalar_mass_triplets(mesh, geometry, interior)
        .into_iter()
        .flat_map(|(i, j, w)| (0..3).map(move |c| (3 * i + c, 3 * j + c, w)))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::operators::test_support::triplets_to_dense;
    use crate::surfaces::icosphere;

    /// On a closed mesh every vertex is interior and 1ᵀ M 1 = ∫ 1 = total area (exact identity).
    #[test]
    fn mass_of_constants_is_area() {
        let s = icosphere(1.0, 2).unwrap();
        let g = IntrinsicGeometry::from_positions(&s.mesh, &s.positions).unwrap();
        let interior = InteriorVertices::of(&s.mesh);
        let n = interior.len();
        let m = triplets_to_dense(n, &scalar_mass_triplets(&s.mesh, &g, &interior));
        let total: f64 = m.iter().sum();
        assert!((total - g.total_area()).abs() < 1e-12 * g.total_area());
        let s3 = triplets_to_dense(3 * n, &mass_matrix_triplets(&s.mesh, &g, &interior));
        assert!((s3.iter().sum::<f64>() - 3.0 * g.total_area()).abs() < 1e-11);
    }
}
