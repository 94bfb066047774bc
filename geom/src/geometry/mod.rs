//! Geometry layered over connectivity: intrinsic (edge lengths → angles, cotans, areas,
//! Gauss curvature) under embedded (positions → normals, area vectors).

mod embedded;
mod gauss_curvature;
mod intrinsic;
mod point;

pub(crate) use embedded::{face_area_vector, one_ring_centroid, vertex_normals_angle_weighted};
pub use embedded::{face_normals, face_points, vertex_normals_area_weighted};
pub(crate) use gauss_curvature::kahan_sum;
pub use gauss_curvature::{boundary_turning_angles, gauss_curvature, GaussBonnet};
pub use intrinsic::{edge_lengths, IntrinsicGeometry};
pub use point::AmbientPoint;

#[cfg(test)]
mod tests;
