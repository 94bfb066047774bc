//! Dirichlet energy (Thm 54 / eq. 5.4) and balancing condition (eq. 3.8 / Thm 125).

use glam::DVec4;

use super::vector::Vector;
use crate::error::Result;
use crate::geometry::{AmbientPoint, IntrinsicGeometry};
use crate::mesh::SurfaceMesh;

/// Edge weights w_e = ½(cot α_e + cot β_e) of the domain N (angles measured in its ambient
/// space, ℝ³ or ℝ⁴; one cot on boundary edges), indexed by edge.
pub fn domain_weights<P: AmbientPoint>(mesh: &SurfaceMesh, domain: &[P]) -> Result<Vec<f64>> {
    let g = IntrinsicGeometry::from_positions(mesh, domain)?;
    Ok((0..mesh.edge_count()).map(|e| g.cotan_weight(mesh, e)).collect())
}

/// E_D(F) = ¼ Σ_edges (cot α + cot β) |F(p) − F(q)|² = ½ Σ_e w_e |F(p) − F(q)|² (5.4).
pub fn dirichlet_energy<V: Vector>(mesh: &SurfaceMesh, weights: &[f64], image: &[V]) -> f64 {
    (0..mesh.edge_count())
        .map(|e| {
            let [p, q] = mesh.edge_vertices(e);
            0.5 * weights[e] * (image[p] - image[q]).norm_squared()
        })
        .sum()
}

/// ∂E_D/∂F(p) = Σ_{q ~ p} w_pq (F(p) − F(q)) at every vertex (eq. 3.8; the ℝ⁴ gradient for S³).
pub fn euclidean_gradient<V: Vector>(mesh: &SurfaceMesh, weights: &[f64], image: &[V]) -> Vec<V> {
    let mut g = vec![V::ZERO; mesh.vertex_count()];
    for e in 0..mesh.edge_count() {
        let [p, q] = mesh.edge_vertices(e);
        let d = (image[p] - image[q]) * weights[e];
        g[p] += d;
        g[q] += d * -1.0;
    }
    g
}

/// The balancing vector of (5.7), ½ Σ_i (cot α_i + cot β_i) π_P(Q_i − P) = Σ_i w_i π_P(Q_i), at
/// every vertex (zero at interior vertices of a harmonic map).
pub fn balancing_residuals_s3(mesh: &SurfaceMesh, weights: &[f64], image: &[DVec4]) -> Vec<DVec4> {
    euclidean_gradient(mesh, weights, image).into_iter().zip(image).map(|(g, &p)| -(g - g.dot(p) * p)).collect()
}
