//! The discrete Jacobi operator L_h = S⁻¹Q of a discrete CMC surface (thesis Def. 157), acting on
//! variation fields v ∈ ℝ³ⁿ over the n interior vertices: Q = Q^a − H·Q^V (Prop. 153/154) and S
//! the P1 mass matrix ⊗ I₃ (Lemma 156). Its spectrum (Def. 159) is that of Q x = λ S x.

use glam::DVec3;

use super::diagnostics::normal_fraction;
use crate::error::{GeomError, Result};
use crate::geometry::vertex_normals_angle_weighted;
use crate::geometry::IntrinsicGeometry;
use crate::linalg::Triplet;
use crate::linalg::{dense_from_triplets, generalized_eigen_dense, shift_invert_eigen, EigenPairs, LanczosOptions};
use crate::mesh::Surface;
use crate::operators::{mass_matrix_triplets, second_variation_triplets, InteriorVertices};

/// Q and S of a surface over its interior vertices, with the vertex normals used by diagnostics.
#[derive(Debug, Clone)]
pub struct JacobiOperator {
    /// Interior (free) vertices; unknowns 3k..3k+3 belong to `interior.vertices[k]`.
    pub interior: InteriorVertices,
    /// Q = Q^a − H Q^V as triplets (3n × 3n).
    pub q: Vec<Triplet>,
    /// S = M ⊗ I₃ as triplets (3n × 3n).
    pub s: Vec<Triplet>,
    /// Angle-weighted unit vertex normals of the interior vertices (the area gradient vanishes on
    /// minimal surfaces, so it cannot serve as a normal there).
    pub normals: Vec<DVec3>,
}

impl JacobiOperator {
    /// Assembles Q and S for `surface` with constant mean curvature `mean_curvature` (0 for
    /// minimal surfaces) in the normalization ∇area = H ∇vol.
    pub fn new(surface: &Surface, mean_curvature: f64) -> Result<Self> {
        if !mean_curvature.is_finite() {
            return Err(GeomError::InvalidParameter {
                name: "mean_curvature",
                value: mean_curvature.to_string(),
                reason: "must be finite".into(),
            });
        }
        let geometry = IntrinsicGeometry::from_positions(&surface.mesh, &surface.positions)?;
        let interior = InteriorVertices::of(&surface.mesh);
        if interior.is_empty() {
            return Err(GeomError::InvalidParameter {
                name: "surface",
                value: format!("{} vertices", surface.mesh.vertex_count()),
                reason: "has no interior vertex, so there is no permissible variation".into(),
            });
        }
        let q = second_variation_triplets(&surface.mesh, &surface.positions, &interior, mean_curvature);
        let s = mass_matrix_triplets(&surface.mesh, &geometry, &interior);
        let all_normals = vertex_normals_angle_weighted(&surface.mesh, &surface.positions);
        let normals = interior.vertices.iter().map(|&v| all_normals[v]).collect();
        Ok(JacobiOperator { interior, q, s, normals })
    }

    /// Dimension 3n.
    pub fn dim(&self) -> usize {
        3 * self.interior.len()
    }

    /// All 3n eigenpairs (dense path).
    pub fn dense_spectrum(&self) -> Result<EigenPairs> {
        let n = self.dim();
        generalized_eigen_dense(&dense_from_triplets(n, &self.q), &dense_from_triplets(n, &self.s))
    }

    /// The `k` eigenpairs nearest `sigma` (sparse shift-invert path).
    pub fn spectrum_near(&self, sigma: f64, k: usize, options: &LanczosOptions) -> Result<EigenPairs> {
        shift_invert_eigen(&self.q, &self.s, self.dim(), sigma, k, options)
    }

    /// Normal fraction of each eigenvector of `pairs`.
    pub fn normal_fractions(&self, pairs: &EigenPairs) -> Vec<f64> {
        pairs.vectors.iter().map(|v| normal_fraction(v, &self.normals)).collect()
    }
}
