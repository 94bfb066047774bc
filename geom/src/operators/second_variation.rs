//! Second variation of area and volume (thesis §6.3): the Hessians Q^a (Prop. 153) and Q^V
//! (Prop. 154) over the interior vertices, and Q = Q^a − H·Q^V, each a symmetric 3n × 3n matrix
//! with ⟨v⃗, Q v⃗⟩ = area''(0) for permissible variations (Lemma 152).
//!
//! Both are assembled triangle by triangle. For T = (p₀, p₁, p₂) with opposite edges
//! e_i = p_{i+2} − p_{i+1}, area A, unit normal N and P = I − N Nᵀ, the area gradient is
//! ∇_{p_i} A = ½ N × e_i (eq. 4.3) and, since dN = P Σ_j (e_j × dp_j)/(2A),
//!
//! ```text
//! ∂²A/∂p_i∂p_j = −[e_i]ₓ P [e_j]ₓ /(4A) + ½ [N]ₓ (δ_{j,i+2} − δ_{j,i+1}) I,
//! ```
//!
//! with [a]ₓ b = a × b. The diagonal block reduces to |e_i|²/(4A) N Nᵀ, Prop. 153's Q_ii, and the
//! off-diagonal blocks sum to Prop. 153's Q_ij over the two triangles of an edge (checked against
//! finite differences of the area gradient in the tests). For the volume ⅙ det(p₀, p₁, p₂) the
//! blocks are ∂²V/∂p₀∂p₁ = −[p₂]ₓ/6 (cyclically), their transposes, and zero diagonal blocks;
//! summed over the two triangles of an edge this is Prop. 154's skew matrix ⅙[r₂ − r₁]ₓ-type entry.

use glam::{DMat3, DVec3};

use super::interior_vertices::InteriorVertices;
use crate::geometry::face_points;
use crate::linalg::Triplet;
use crate::mesh::SurfaceMesh;

/// The cross-product matrix [a]ₓ with [a]ₓ b = a × b.
pub(crate) fn cross_matrix(a: DVec3) -> DMat3 {
    DMat3::from_cols(DVec3::new(0.0, a.z, -a.y), DVec3::new(-a.z, 0.0, a.x), DVec3::new(a.y, -a.x, 0.0))
}

/// The 3 × 3 blocks ∂²area T/∂p_i∂p_j of one triangle (indexed [i][j] by corner).
pub(crate) fn triangle_area_hessian(pts: [DVec3; 3]) -> [[DMat3; 3]; 3] {
    let n = (pts[1] - pts[0]).cross(pts[2] - pts[0]);
    let area = 0.5 * n.length();
    let normal = n / n.length();
    let projector = DMat3::IDENTITY - DMat3::from_cols(normal * normal.x, normal * normal.y, normal * normal.z);
    let e: [DMat3; 3] = std::array::from_fn(|i| cross_matrix(pts[(i + 2) % 3] - pts[(i + 1) % 3]));
    let half_rot = 0.5 * cross_matrix(normal);
    std::array::from_fn(|i| {
        std::array::from_fn(|j| {
            let bending = -(e[i] * projector * e[j]) / (4.0 * area);
            let stretch = if j == (i + 2) % 3 {
                half_rot
            } else if j == (i + 1) % 3 {
                -half_rot
            } else {
                DMat3::ZERO
            };
            bending + stretch
        })
    })
}

/// The 3 × 3 blocks ∂²vol T/∂p_i∂p_j of one triangle, vol T = ⅙⟨p₀, p₁ × p₂⟩.
pub(crate) fn triangle_volume_hessian(pts: [DVec3; 3]) -> [[DMat3; 3]; 3] {
    std::array::from_fn(|i| {
        std::array::from_fn(|j| {
            if j == (i + 1) % 3 {
                -cross_matrix(pts[(i + 2) % 3]) / 6.0
            } else if j == (i + 2) % 3 {
                cross_matrix(pts[(i + 1) % 3]) / 6.0
            } else {
                DMat3::ZERO
            }
        })
    })
}

/// Sums per-triangle blocks over all faces into triplets of the interior 3n × 3n matrix, scaled by
/// `scale`; blocks touching a boundary vertex are dropped (v_p = 0 there).
fn assemble(
    mesh: &SurfaceMesh,
    positions: &[DVec3],
    interior: &InteriorVertices,
    scale: f64,
    blocks: impl Fn([DVec3; 3]) -> [[DMat3; 3]; 3],
    out: &mut Vec<Triplet>,
) {
    for f in 0..mesh.face_count() {
        let verts = mesh.face(f);
        let b = blocks(face_points(mesh, positions, f));
        for (i, &vi) in verts.iter().enumerate() {
            let Some(ri) = interior.index[vi] else { continue };
            for (j, &vj) in verts.iter().enumerate() {
                let Some(cj) = interior.index[vj] else { continue };
                push_block(out, ri, cj, scale * b[i][j]);
            }
        }
    }
}

/// Appends the 9 entries of `block` at block position (bi, bj).
pub(crate) fn push_block(out: &mut Vec<Triplet>, bi: usize, bj: usize, block: DMat3) {
    for c in 0..3 {
        let col = block.col(c);
        for r in 0..3 {
            if col[r] != 0.0 {
                out.push((3 * bi + r, 3 * bj + c, col[r]));
            }
        }
    }
}

/// Q^a (Prop. 153) as triplets (duplicates to be summed) over the interior vertices.
pub fn area_hessian_triplets(mesh: &SurfaceMesh, positions: &[DVec3], interior: &InteriorVertices) -> Vec<Triplet> {
    let mut out = Vec::with_capacity(mesh.face_count() * 81);
    assemble(mesh, positions, interior, 1.0, triangle_area_hessian, &mut out);
    out
}

/// Q^V (Prop. 154) as triplets over the interior vertices.
pub fn volume_hessian_triplets(mesh: &SurfaceMesh, positions: &[DVec3], interior: &InteriorVertices) -> Vec<Triplet> {
    let mut out = Vec::with_capacity(mesh.face_count() * 36);
    assemble(mesh, positions, interior, 1.0, triangle_volume_hessian, &mut out);
    out
}

/// Q = Q^a − H·Q^V (§6.3) as triplets; H is the constant mean curvature in the thesis'
/// normalization ∇area = H ∇vol (Def. 113), 0 for minimal surfaces (then Q^V is not assembled).
pub fn second_variation_triplets(
    mesh: &SurfaceMesh,
    positions: &[DVec3],
    interior: &InteriorVertices,
    mean_curvature: f64,
) -> Vec<Triplet> {
    let mut out = area_hessian_triplets(mesh, positions, interior);
    if mean_curvature != 0.0 {
        assemble(mesh, positions, interior, -mean_curvature, triangle_volume_hessian, &mut out);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::operators::test_support::{central_difference_vectors, random_vec, triplets_to_dense};
    use crate::operators::{area_gradient, volume_gradient};
    use crate::surfaces::{rectangle_grid, DiagonalPattern};

    /// A randomly perturbed, non-planar grid with interior vertices of several valences.
    fn perturbed_grid() -> crate::mesh::Surface {
        let mut s = rectangle_grid(1.0, 1.0, 4, 4, DiagonalPattern::Alternating).unwrap();
        let mut seed = 12345u64;
        for p in s.positions.iter_mut() {
            *p += 0.06 * random_vec(&mut seed);
        }
        s
    }

    /// Every column of Q^a equals the central difference of the analytic area gradient (eq. 4.3)
    /// restricted to interior vertices. With ε = 1e-6 the truncation error is ε²·|∇³area| ≈ 1e-10
    /// (edge lengths ~0.25, |∇³area| ~ 1/h ~ 10²·) and the rounding error ≈ 1e-16/ε = 1e-10, so the
    /// agreement bound is 1e-7 relative to the largest entry (~1).
    #[test]
    fn area_hessian_matches_finite_differences_of_gradient() {
        let s = perturbed_grid();
        let interior = InteriorVertices::of(&s.mesh);
        let n = 3 * interior.len();
        let q = triplets_to_dense(n, &area_hessian_triplets(&s.mesh, &s.positions, &interior));
        let scale = q.iter().fold(0.0f64, |m, &x| m.max(x.abs()));
        let eps = 1e-6;
        for (k, &v) in interior.vertices.iter().enumerate() {
            for c in 0..3 {
                let d = central_difference_vectors(&s.positions, v, c, eps, |p| area_gradient(&s.mesh, p));
                for (l, &w) in interior.vertices.iter().enumerate() {
                    for r in 0..3 {
                        let fd = d[w][r];
                        let exact = q[(3 * l + r) * n + 3 * k + c];
                        assert!((fd - exact).abs() < 1e-7 * scale, "({l},{r}) vs ({k},{c}): {fd} {exact}");
                    }
                }
            }
        }
    }

    /// Q^a is symmetric to rounding, and its diagonal blocks are Prop. 153's closed form
    /// Q_ii = ¼ Σ_T |r − q|²/area T · N_T N_Tᵀ.
    #[test]
    fn area_hessian_symmetric_with_proposition_153_diagonal() {
        let s = perturbed_grid();
        let interior = InteriorVertices::of(&s.mesh);
        let n = 3 * interior.len();
        let q = triplets_to_dense(n, &area_hessian_triplets(&s.mesh, &s.positions, &interior));
        for i in 0..n {
            for j in 0..n {
                assert!((q[i * n + j] - q[j * n + i]).abs() < 1e-13);
            }
        }
        for (k, &v) in interior.vertices.iter().enumerate() {
            let mut block = DMat3::ZERO;
            for f in 0..s.mesh.face_count() {
                let vs = s.mesh.face(f);
                let Some(i) = vs.iter().position(|&x| x == v) else { continue };
                let pts = face_points(&s.mesh, &s.positions, f);
                let nn = (pts[1] - pts[0]).cross(pts[2] - pts[0]);
                let area = 0.5 * nn.length();
                let nu = nn / nn.length();
                let e = pts[(i + 2) % 3] - pts[(i + 1) % 3];
                block += e.length_squared() / (4.0 * area) * DMat3::from_cols(nu * nu.x, nu * nu.y, nu * nu.z);
            }
            for r in 0..3 {
                for c in 0..3 {
                    assert!((q[(3 * k + r) * n + 3 * k + c] - block.col(c)[r]).abs() < 1e-12);
                }
            }
        }
    }

    /// Q^V equals central differences of the volume gradient (eq. 4.5); the volume gradient is
    /// quadratic in the positions, so central differences are exact up to rounding (≈1e-16/ε).
    #[test]
    fn volume_hessian_matches_finite_differences_of_gradient() {
        let s = perturbed_grid();
        let interior = InteriorVertices::of(&s.mesh);
        let n = 3 * interior.len();
        let q = triplets_to_dense(n, &volume_hessian_triplets(&s.mesh, &s.positions, &interior));
        let eps = 1e-4;
        for (k, &v) in interior.vertices.iter().enumerate() {
            for c in 0..3 {
                let d = central_difference_vectors(&s.positions, v, c, eps, |p| volume_gradient(&s.mesh, p));
                for (l, &w) in interior.vertices.iter().enumerate() {
                    for r in 0..3 {
                        let fd = d[w][r];
                        assert!((fd - q[(3 * l + r) * n + 3 * k + c]).abs() < 1e-11);
                    }
                }
            }
        }
        // Prop. 154: Q_ii^V = 0.
        for k in 0..interior.len() {
            for r in 0..3 {
                for c in 0..3 {
                    assert_eq!(q[(3 * k + r) * n + 3 * k + c], 0.0);
                }
            }
        }
    }
}
