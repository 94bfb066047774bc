//! The normal-variation pencil (Q_N, S_N) assembled face by face, without the 3n × 3n operator
//! (same definition as [`NormalJacobiOperator::from_full`]): for a face T with corners p_i, p_j
//! and unit vertex normals N_i, N_j,
//!
//! ```text
//! Q_N[i, j] += N_iᵀ (∂²area T/∂p_i∂p_j − H ∂²vol T/∂p_i∂p_j) N_j      (Prop. 153/154 blocks)
//! S_N[i, j] += (area T/6 if i = j else area T/12) · ⟨N_i, N_j⟩        (Lemma 156, S = M ⊗ I₃)
//! ```
//!
//! so memory is that of the n × n pencil (9 scalar triplets per face each), not 81 per face.

use super::normal_operator::NormalJacobiOperator;
use crate::error::{GeomError, Result};
use crate::geometry::IntrinsicGeometry;
use crate::geometry::{face_points, vertex_normals_angle_weighted};
use crate::linalg::Triplet;
use crate::mesh::Surface;
use crate::operators::{triangle_area_hessian, triangle_volume_hessian, InteriorVertices};

/// Q_N and S_N of `surface` with constant mean curvature `mean_curvature` (0: minimal).
pub fn assemble_normal_operator(surface: &Surface, mean_curvature: f64) -> Result<NormalJacobiOperator> {
    if !mean_curvature.is_finite() {
        return Err(GeomError::InvalidParameter {
            name: "mean_curvature",
            value: mean_curvature.to_string(),
            reason: "must be finite".into(),
        });
    }
    let mesh = &surface.mesh;
    let interior = InteriorVertices::of(mesh);
    if interior.is_empty() {
        return Err(GeomError::InvalidParameter {
            name: "surface",
            value: format!("{} vertices", mesh.vertex_count()),
            reason: "has no interior vertex, so there is no permissible variation".into(),
        });
    }
    let geometry = IntrinsicGeometry::from_positions(mesh, &surface.positions)?;
    let all_normals = vertex_normals_angle_weighted(mesh, &surface.positions);
    let mut q: Vec<Triplet> = Vec::with_capacity(9 * mesh.face_count());
    let mut s: Vec<Triplet> = Vec::with_capacity(9 * mesh.face_count());
    for f in 0..mesh.face_count() {
        let verts = mesh.face(f);
        let pts = face_points(mesh, &surface.positions, f);
        let area_blocks = triangle_area_hessian(pts);
        let volume_blocks = (mean_curvature != 0.0).then(|| triangle_volume_hessian(pts));
        let area = geometry.face_areas[f];
        for (i, &vi) in verts.iter().enumerate() {
            let Some(ri) = interior.index[vi] else { continue };
            let ni = all_normals[vi];
            for (j, &vj) in verts.iter().enumerate() {
                let Some(cj) = interior.index[vj] else { continue };
                let nj = all_normals[vj];
                let mut block = area_blocks[i][j];
                if let Some(v) = &volume_blocks {
                    block -= mean_curvature * v[i][j];
                }
                q.push((ri, cj, ni.dot(block * nj)));
                s.push((ri, cj, if i == j { area / 6.0 } else { area / 12.0 } * ni.dot(nj)));
            }
        }
    }
    let normals = interior.vertices.iter().map(|&v| all_normals[v]).collect();
    Ok(NormalJacobiOperator { interior, q, s, normals })
}
