//! Piecewise constant tangent fields Λ¹_h and the gradient of piecewise linear functions (§7.1).

use glam::DVec3;

use crate::geometry::{face_area_vector, face_points};
use crate::mesh::SurfaceMesh;

/// One constant tangent vector per face.
pub type FaceField = Vec<DVec3>;

/// ∇u|_T = (1 / 2 area T) Σᵢ uᵢ J cᵢ with cᵢ the edge opposite to corner i, oriented
/// counter-clockwise (§7.1). Degenerate faces get the zero vector.
pub fn gradient(mesh: &SurfaceMesh, positions: &[DVec3], u: &[f64]) -> FaceField {
    (0..mesh.face_count())
        .map(|f| {
            let p = face_points(mesh, positions, f);
            let a2 = face_area_vector(mesh, positions, f) * 2.0;
            let n2 = a2.length_squared();
            if n2 == 0.0 {
                return DVec3::ZERO;
            }
            let tri = mesh.face(f);
            // J c / (2A) = (2A N) × c / (2A)² with 2A N = a2.
            (0..3).map(|i| u[tri[i]] * a2.cross(p[(i + 2) % 3] - p[(i + 1) % 3])).sum::<DVec3>() / n2
        })
        .collect()
}

/// The co-gradient J∇w = δ(wω) (Def. 174): the gradient rotated by +π/2 in each face.
pub fn cogradient(mesh: &SurfaceMesh, positions: &[DVec3], w: &[f64]) -> FaceField {
    let g = gradient(mesh, positions, w);
    (0..mesh.face_count()).map(|f| face_area_vector(mesh, positions, f).normalize_or_zero().cross(g[f])).collect()
}

/// The tangential part of an ambient field sampled per face, v − ⟨v, N⟩N.
pub fn tangential_part(mesh: &SurfaceMesh, positions: &[DVec3], field: &[DVec3]) -> FaceField {
    (0..mesh.face_count())
        .map(|f| {
            let n = face_area_vector(mesh, positions, f).normalize_or_zero();
            field[f] - field[f].dot(n) * n
        })
        .collect()
}

/// L² inner product ∫ ⟨a, b⟩ = Σ_T area T ⟨a_T, b_T⟩.
pub fn face_inner_product(mesh: &SurfaceMesh, positions: &[DVec3], a: &[DVec3], b: &[DVec3]) -> f64 {
    (0..mesh.face_count()).map(|f| face_area_vector(mesh, positions, f).length() * a[f].dot(b[f])).sum()
}
