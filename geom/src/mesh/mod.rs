//! Mesh connectivity: half-edge incidence, validation and combinatorial topology. No geometry.

mod connectivity;
mod topology;

pub use connectivity::{EdgeId, FaceId, HalfedgeId, Outgoing, SurfaceMesh, VertexId};

#[cfg(test)]
mod tests;
