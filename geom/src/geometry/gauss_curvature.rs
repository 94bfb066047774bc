//! Discrete Gauss curvature as vertex angle excess (thesis Def. 19) and the simplicial
//! Gauss–Bonnet theorem (Thm 20, and Thm 42 with the boundary as the curve).

use std::f64::consts::{PI, TAU};

use crate::geometry::IntrinsicGeometry;
use crate::mesh::SurfaceMesh;

/// K(p) = 2π − θ(p) at interior vertices (Def. 19); 0 at boundary vertices, whose angle enters
/// Gauss–Bonnet through the boundary's geodesic curvature instead (see [`boundary_turning_angles`]).
pub fn gauss_curvature(mesh: &SurfaceMesh, geometry: &IntrinsicGeometry) -> Vec<f64> {
    let theta = geometry.vertex_angle_sums(mesh);
    (0..mesh.vertex_count()).map(|v| if mesh.is_boundary_vertex(v) { 0.0 } else { TAU - theta[v] }).collect()
}

/// Geodesic curvature π − θ(p) of the boundary polygon at each boundary vertex (Def. 38 with the
/// surface on the left); 0 at interior vertices.
pub fn boundary_turning_angles(mesh: &SurfaceMesh, geometry: &IntrinsicGeometry) -> Vec<f64> {
    let theta = geometry.vertex_angle_sums(mesh);
    (0..mesh.vertex_count()).map(|v| if mesh.is_boundary_vertex(v) { PI - theta[v] } else { 0.0 }).collect()
}

/// Terms of the discrete Gauss–Bonnet identity Σ_int K + Σ_∂ (π − θ) = 2πχ.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GaussBonnet {
    /// Σ K(p) over interior vertices.
    pub total_curvature: f64,
    /// Σ (π − θ(p)) over boundary vertices.
    pub boundary_turning: f64,
    /// 2π χ.
    pub two_pi_chi: f64,
}

impl GaussBonnet {
    /// Evaluates both sides; the terms are summed in vertex order with compensated summation so
    /// that the residual reflects the geometry, not the summation order.
    pub fn evaluate(mesh: &SurfaceMesh, geometry: &IntrinsicGeometry) -> Self {
        GaussBonnet {
            total_curvature: kahan_sum(&gauss_curvature(mesh, geometry)),
            boundary_turning: kahan_sum(&boundary_turning_angles(mesh, geometry)),
            two_pi_chi: TAU * mesh.euler_characteristic() as f64,
        }
    }
    /// Σ K + Σ (π − θ) − 2πχ.
    pub fn residual(&self) -> f64 {
        self.total_curvature + self.boundary_turning - self.two_pi_chi
    }
}

/// Compensated (Kahan–Babuška) sum.
pub(crate) fn kahan_sum(values: &[f64]) -> f64 {
    let (mut sum, mut comp) = (0.0f64, 0.0f64);
    for &x in values {
        let t = sum + x;
        comp += if sum.abs() >= x.abs() { (sum - t) + x } else { (x - t) + sum };
        sum = t;
    }
    sum + comp
}
