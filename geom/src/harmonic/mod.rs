//! Discrete harmonic maps F: N → M between meshes of the same connectivity (thesis §3.2, §5.3):
//! the Dirichlet energy (5.4) with cot weights from the domain N, the balancing condition (5.7),
//! boundary constraints of Def. 55/124, a Riemannian Newton–CG solver on (S³)ⁿ (Remark 131) and a
//! linear solver in ℝ³, and the Pinkall–Polthier iteration (Alg. 98, §5.3).

mod cg;
mod constraint;
mod energy;
mod iteration;
mod solver;
mod vector;

pub use constraint::{EuclideanConstraint, S3Constraint};
pub use energy::{balancing_residuals_s3, dirichlet_energy, domain_weights, euclidean_gradient};
pub use iteration::{pinkall_polthier_euclidean, pinkall_polthier_s3, PinkallPolthier, StepLog};
pub use solver::{harmonic_map_euclidean, harmonic_map_s3, HarmonicOptions, HarmonicSolve};
pub use vector::Vector;

#[cfg(test)]
mod tests;
