//! Discrete area and volume with their gradients, the cotan mean-curvature vector, and the sparse
//! operators of the second variation, as coordinate triplets (row, column, value).
//!
//! Index spaces: the area/volume gradients, the mean curvature and [`cotan_stiffness_triplets`]
//! are over all vertices; the mass matrices and the area/volume Hessians of the second variation
//! are over the interior vertices only ([`InteriorVertices`]: a permissible variation vanishes on
//! the boundary, thesis Def. 79), interior vertex k owning the unknowns 3k, 3k+1, 3k+2.

mod area_gradient;
mod cotan_laplacian;
mod interior_vertices;
mod mass_matrix;
mod mean_curvature;
mod second_variation;
#[cfg(test)]
pub(crate) mod test_support;
mod volume_gradient;

pub use area_gradient::{area, area_gradient, max_relative_area_gradient, relative_area_gradient};
pub use cotan_laplacian::cotan_stiffness_triplets;
pub use interior_vertices::InteriorVertices;
pub use mass_matrix::{mass_matrix_triplets, scalar_mass_triplets};
pub use mean_curvature::{mean_curvature_cotan, mean_curvature_vector};
pub use second_variation::{area_hessian_triplets, second_variation_triplets, volume_hessian_triplets};
pub(crate) use second_variation::{triangle_area_hessian, triangle_volume_hessian};
pub use volume_gradient::{volume, volume_gradient};
