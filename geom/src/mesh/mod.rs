//! Mesh connectivity: half-edge incidence, validation and combinatorial topology, and the
//! [`Surface`] pairing a validated mesh with vertex positions in ℝ³.

mod connectivity;
mod surface;
mod topology;

pub use connectivity::{EdgeId, FaceId, HalfedgeId, Outgoing, SurfaceMesh, VertexId};
pub use surface::Surface;

#[cfg(test)]
mod tests;
