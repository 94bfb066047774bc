//! Sparse operators assembled from the intrinsic geometry, as coordinate triplets (row, column,
//! value) over all vertices; callers restrict to interior vertices or convert to a sparse format.

mod area_gradient;
mod cotan_laplacian;
mod interior_dofs;
mod mass_matrix;
mod mean_curvature;
mod second_variation;
#[cfg(test)]
pub(crate) mod test_support;
mod volume_gradient;

pub use area_gradient::{area, area_gradient};
pub use cotan_laplacian::{cotan_stiffness_triplets, Triplet};
pub use interior_dofs::InteriorVertices;
pub use mass_matrix::{mass_matrix_triplets, scalar_mass_triplets};
pub use mean_curvature::{mean_curvature_cotan, mean_curvature_vector};
pub use second_variation::{
    area_hessian_triplets, cross_matrix, push_block, second_variation_triplets, triangle_area_hessian,
    triangle_volume_hessian, volume_hessian_triplets,
};
pub use volume_gradient::{volume, volume_gradient};
