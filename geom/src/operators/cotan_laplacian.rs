//! The cotangent stiffness matrix (thesis eq. 3.6 / Thm 56): for the Dirichlet energy of a
//! piecewise linear function, E(f) = ½ Σ_edges ½(cot α + cot β) |f(p) − f(q)|² = ½ fᵀ L f, with
//! L_pq = −½(cot α + cot β) and L_pp = −Σ_q L_pq.

use crate::geometry::IntrinsicGeometry;
use crate::linalg::Triplet;
use crate::mesh::SurfaceMesh;

/// Cotan stiffness L over all vertices as triplets, one diagonal entry per vertex first (in vertex
/// order) and then two symmetric off-diagonal entries per edge (in edge order).
pub fn cotan_stiffness_triplets(mesh: &SurfaceMesh, geometry: &IntrinsicGeometry) -> Vec<Triplet> {
    let mut diagonal = vec![0.0; mesh.vertex_count()];
    let mut off = Vec::with_capacity(2 * mesh.edge_count());
    for e in 0..mesh.edge_count() {
        let [p, q] = mesh.edge_vertices(e);
        let w = geometry.cotan_weight(mesh, e);
        diagonal[p] += w;
        diagonal[q] += w;
        off.push((p, q, -w));
        off.push((q, p, -w));
    }
    diagonal.into_iter().enumerate().map(|(v, d)| (v, v, d)).chain(off).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::surfaces::{rectangle_grid, DiagonalPattern};

    /// L annihilates constants and reproduces the Dirichlet energy of a linear function,
    /// E(x) = ½ ∫ |∇x|² = ½ area, exactly.
    #[test]
    fn stiffness_of_linear_functions() {
        let s = rectangle_grid(2.0, 1.0, 4, 3, DiagonalPattern::Alternating).unwrap();
        let g = IntrinsicGeometry::from_positions(&s.mesh, &s.positions).unwrap();
        let t = cotan_stiffness_triplets(&s.mesh, &g);
        let apply = |f: &dyn Fn(usize) -> f64| {
            let mut y = vec![0.0; s.mesh.vertex_count()];
            for &(i, j, w) in &t {
                y[i] += w * f(j);
            }
            y
        };
        assert!(apply(&|_| 1.0).iter().all(|v| v.abs() < 1e-14));
        let x = |v: usize| s.positions[v].x;
        let lx = apply(&x);
        let energy: f64 = 0.5 * (0..s.mesh.vertex_count()).map(|v| x(v) * lx[v]).sum::<f64>();
        assert!((energy - 0.5 * 2.0).abs() < 1e-13);
    }
}
