//! The Pinkall–Polthier iteration (Alg. 98; §5.3 in S³): M_{i+1} := F_i(M_i) with F_i: M_i → M
//! the discrete harmonic map for the metric of M_i. The last map F_n: M_n → M_{n+1} is kept so
//! that conjugation uses an exactly harmonic map (Alg. 104, Remark 145).
//!
//! Logged per step: area(M_i) = E_D(id_{M_i}), E_D(F_i), area(M_{i+1}), the conformal energy
//! E_C(F_i) = E_D(F_i) − area(M_{i+1}) ≥ 0 (the sign convention of the proof of Prop. 99; Def. 96
//! writes the difference the other way round), and the max balancing residual of F_i.

use glam::{DVec3, DVec4};

use super::constraint::{EuclideanConstraint, S3Constraint};
use super::energy::domain_weights;
use super::solver::{harmonic_map_euclidean, harmonic_map_s3, HarmonicOptions, HarmonicSolve};
use super::vector::Vector;
use crate::error::Result;
use crate::geometry::{AmbientPoint, IntrinsicGeometry};
use crate::mesh::SurfaceMesh;

/// One step of the iteration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepLog {
    /// Step index i (1-based: the map F_{i−1}: M_{i−1} → M_i).
    pub step: usize,
    /// area(M_{i−1}) (the domain).
    pub domain_area: f64,
    /// E_D(F_{i−1}).
    pub dirichlet_energy: f64,
    /// area(M_i) (the image).
    pub image_area: f64,
    /// E_D − image area.
    pub conformal_energy: f64,
    /// Largest constrained gradient norm of the harmonic map.
    pub max_balancing_residual: f64,
    /// Newton iterations of this harmonic-map solve.
    pub newton_iterations: usize,
}

/// Result of the iteration: the last harmonic map F_n: `domain` → `image`, and the log.
#[derive(Debug, Clone)]
pub struct PinkallPolthier<V> {
    /// M_n, the domain of the last harmonic map.
    pub domain: Vec<V>,
    /// M_{n+1} = F_n(M_n).
    pub image: Vec<V>,
    /// Edge weights of the domain M_n used by F_n.
    pub weights: Vec<f64>,
    /// One entry per step.
    pub log: Vec<StepLog>,
}

fn run<V: Vector + AmbientPoint>(
    mesh: &SurfaceMesh,
    initial: &[V],
    steps: usize,
    solve: impl Fn(&[f64], &[V]) -> Result<HarmonicSolve<V>>,
) -> Result<PinkallPolthier<V>> {
    crate::error::require_at_least("steps", steps, 1)?;
    let mut domain = initial.to_vec();
    let mut log = Vec::with_capacity(steps);
    let mut domain_area = IntrinsicGeometry::from_positions(mesh, &domain)?.total_area();
    loop {
        let weights = domain_weights(mesh, &domain)?;
        let sol = solve(&weights, &domain)?;
        let image_area = IntrinsicGeometry::from_positions(mesh, &sol.image)?.total_area();
        log.push(StepLog {
            step: log.len() + 1,
            domain_area,
            dirichlet_energy: sol.energy,
            image_area,
            conformal_energy: sol.energy - image_area,
            max_balancing_residual: sol.max_gradient,
            newton_iterations: sol.newton_iterations,
        });
        if log.len() == steps {
            return Ok(PinkallPolthier { domain, image: sol.image, weights, log });
        }
        domain = sol.image;
        domain_area = image_area;
    }
}

/// `steps` harmonic maps in S³ starting from M_0 = `initial`, each solved from the identity.
pub fn pinkall_polthier_s3(
    mesh: &SurfaceMesh,
    constraints: &[S3Constraint],
    initial: &[DVec4],
    steps: usize,
    options: HarmonicOptions,
) -> Result<PinkallPolthier<DVec4>> {
    run(mesh, initial, steps, |w, start| harmonic_map_s3(mesh, w, constraints, start, options))
}

/// `steps` harmonic maps in ℝ³ (Alg. 98) with affine boundary constraints.
pub fn pinkall_polthier_euclidean(
    mesh: &SurfaceMesh,
    constraints: &[EuclideanConstraint],
    initial: &[DVec3],
    steps: usize,
    options: HarmonicOptions,
) -> Result<PinkallPolthier<DVec3>> {
    run(mesh, initial, steps, |w, start| harmonic_map_euclidean(mesh, w, constraints, start, options))
}
