//! Discrete vector fields and their Hodge–Helmholtz decomposition (thesis ch. 7), and conjugate
//! harmonic functions in S_h / S*_h (thesis §3.4), which use the same two function spaces.
//!
//! A discrete vector field ξ ∈ Λ¹_h is one constant tangent vector per triangle (§7.1). Scalar
//! potentials live in S_h (piecewise linear, vertex values). `J` rotates a tangent vector of a
//! triangle by +π/2 about its unit normal, `J v = N × v` (the Hodge star on 1-forms, Def. 173).

mod conjugate_harmonic;
mod critical_points;
mod decomposition;
mod differential;
mod face_field;
mod zero_boundary_decomposition;

pub use conjugate_harmonic::{conjugate_harmonic, dirichlet_energy, harmonic_extension, Conjugate, FunctionSpace};
pub use critical_points::{critical_points, CriticalKind, CriticalPoint};
pub use decomposition::{hodge_decomposition, CoexactSpace, HodgeDecomposition};
pub use differential::{divergence, divergence_at_edges, rotation, rotation_at_edges};
pub use face_field::{cogradient, face_inner_product, gradient, tangential_part, FaceField};
pub use zero_boundary_decomposition::hodge_decomposition_zero_boundary;

#[cfg(test)]
mod tests;
