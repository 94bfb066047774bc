//! Sparse operators assembled from the intrinsic geometry, as coordinate triplets (row, column,
//! value) over all vertices; callers restrict to interior vertices or convert to a sparse format.

mod cotan_laplacian;

pub use cotan_laplacian::{cotan_stiffness_triplets, Triplet};
