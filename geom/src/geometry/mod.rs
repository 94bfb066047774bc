//! Geometry layered over connectivity: intrinsic (edge lengths → angles, cotans, areas,
//! Gauss curvature) under embedded (positions → normals, area vectors).

pub mod embedded;
pub mod gauss_curvature;
pub mod intrinsic;
pub mod point;

pub use gauss_curvature::{gauss_curvature, GaussBonnet};
pub use intrinsic::{edge_lengths, IntrinsicGeometry};
pub use point::AmbientPoint;

#[cfg(test)]
mod tests;
