//! Newton's method for discrete minimal and CMC surfaces in a normal gauge: the critical points
//! of area − H·vol (Def. 90 / 113) among the surfaces x_p = x⁰_p + φ_p N⁰_p, boundary fixed, with
//! the directions N⁰_p (angle-weighted vertex normals of the start x⁰) frozen.
//!
//! The equations are F_p(φ) = ⟨N⁰_p, ∇_p area − H ∇_p vol⟩ = 0 at every interior vertex p, and the
//! Jacobian is the normal projection of the second-variation matrix, J_pq = N⁰_pᵀ Q_pq N⁰_q with
//! Q = Q^a − H·Q^V (Prop. 153/154), so each step solves J δφ = −F (sparse LU: J is indefinite
//! on unstable surfaces) with a backtracking line search on ‖F‖₂.
//!
//! Why this and not the alternatives (all three were tried on the Enneper disk):
//! - The Pinkall–Polthier iteration (Alg. 98) decreases area at every step (proof of Prop. 99), so
//!   it cannot converge to an unstable surface (Enneper r > 1, trinoid, Costa); even on the stable
//!   Enneper disk r = 0.8 (8 rings) it decreases max|∇area| only from 7.6e-3 to 3.7e-4 in 200
//!   steps while the vertices keep sliding tangentially.
//! - Full Newton on all 3n components of ∇area (Cor. 91): the tangential block of Q is nearly
//!   singular (and indefinite: the tangential cluster of §6.5 has eigenvalues ±1e-2 on Enneper),
//!   the Newton steps are of the size of the surface and the line search stalls; the discrete
//!   minimal surface with this connectivity, if it exists, is far from the smooth sample in the
//!   tangential directions.
//! - In the normal gauge the problem is the well-conditioned discretization of the minimal
//!   surface equation for a normal graph over the start (J ≈ the Jacobi operator −Δ − |A|² on
//!   normal fields, whose few negative eigenvalues do not hinder Newton), and it converges
//!   quadratically to |F| ≈ 1e-16.
//!
//! The result is critical for area under all normal-gauge variations (a constrained criticality,
//! like the boundary constraints of Def. 90), not under tangential vertex motions: its remaining
//! tangential area gradient ([`GaugeCriticalPoint::tangential_residual`]) is the sampling error of
//! the vertex distribution (O(h²) per unit area on a smooth sample).

use glam::DVec3;

use super::cmc_fit::{bounding_diameter, free_vertices};
use crate::error::{GeomError, Result};
use crate::geometry::vertex_normals_angle_weighted;
use crate::linalg::Triplet;
use crate::linalg::{ShiftedFactor, SparseMatrix};
use crate::mesh::Surface;
use crate::operators::{area_gradient, second_variation_triplets, volume_gradient, InteriorVertices};

/// Controls of [`normal_gauge_critical_point`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NewtonOptions {
    /// Stop when max_p |⟨N⁰_p, ∇_p area − H ∇_p vol⟩| ≤ tolerance × scale (scale = bounding-box
    /// diameter of the start).
    pub tolerance: f64,
    /// Maximum number of Newton steps.
    pub max_steps: usize,
}

impl Default for NewtonOptions {
    fn default() -> Self {
        NewtonOptions { tolerance: 1e-12, max_steps: 30 }
    }
}

/// The gauge-critical surface and its residuals.
#[derive(Debug, Clone)]
pub struct GaugeCriticalPoint {
    /// The surface x⁰ + φN⁰ (boundary unchanged).
    pub surface: Surface,
    /// The normal displacement φ per interior vertex (order of [`InteriorVertices`]).
    pub displacement: Vec<f64>,
    /// max_p |F_p| before the first and after every step.
    pub residuals: Vec<f64>,
    /// max_p |∇_p area − H∇_p vol − ⟨·, N⁰_p⟩N⁰_p| at the result (the part the gauge leaves).
    pub tangential_residual: f64,
    /// The length scale the tolerance refers to.
    pub scale: f64,
}

/// Newton's method in the normal gauge for ∇area = `mean_curvature`·∇vol (Def. 113's H; 0 for
/// minimal surfaces). Errors: invalid H or tolerance, no interior vertex, degenerate triangles,
/// or no convergence within `max_steps`.
pub fn normal_gauge_critical_point(
    start: &Surface,
    mean_curvature: f64,
    options: &NewtonOptions,
) -> Result<GaugeCriticalPoint> {
    let interior = checked_free_vertices(start, mean_curvature, options)?;
    let all_normals = vertex_normals_angle_weighted(&start.mesh, &start.positions);
    let gauge = Gauge {
        start,
        interior: &interior,
        normals: interior.vertices.iter().map(|&p| all_normals[p]).collect(),
        h: mean_curvature,
    };
    let scale = bounding_diameter(&start.positions);
    let target = options.tolerance * scale;
    let mut phi = vec![0.0; interior.len()];
    let (mut surface, mut f) = gauge.evaluate(&phi);
    let mut residuals = vec![max_abs(&f)];
    while *residuals.last().unwrap() > target {
        if residuals.len() > options.max_steps {
            return Err(GeomError::NotConverged {
                method: "normal-gauge Newton",
                detail: format!(
                    "residual {:.3e} > {:.3e} after {} steps",
                    residuals.last().unwrap(),
                    target,
                    options.max_steps
                ),
            });
        }
        let delta = gauge.newton_direction(&surface, &f)?;
        (phi, surface, f) = gauge.backtrack(&phi, &f, &delta)?;
        residuals.push(max_abs(&f));
    }
    let tangential_residual = gauge.tangential_residual(&surface);
    Ok(GaugeCriticalPoint { surface, displacement: phi, residuals, tangential_residual, scale })
}

/// The interior vertices of `start` after checking H (finite) and the tolerance (> 0).
pub(crate) fn checked_free_vertices(
    start: &Surface,
    mean_curvature: f64,
    options: &NewtonOptions,
) -> Result<InteriorVertices> {
    if !mean_curvature.is_finite() {
        return Err(GeomError::InvalidParameter {
            name: "mean_curvature",
            value: mean_curvature.to_string(),
            reason: "must be finite".into(),
        });
    }
    crate::error::require_positive("tolerance", options.tolerance)?;
    free_vertices(start)
}

struct Gauge<'a> {
    start: &'a Surface,
    interior: &'a InteriorVertices,
    normals: Vec<DVec3>,
    h: f64,
}

impl Gauge<'_> {
    /// The full gradient G_p = ∇_p area − H∇_p vol at the interior vertices.
    fn full_gradient(&self, s: &Surface) -> Vec<DVec3> {
        let a = area_gradient(&s.mesh, &s.positions);
        let v = volume_gradient(&s.mesh, &s.positions);
        self.interior.vertices.iter().map(|&p| a[p] - self.h * v[p]).collect()
    }

    /// x⁰ + φN⁰ and F(φ).
    fn evaluate(&self, phi: &[f64]) -> (Surface, Vec<f64>) {
        let mut s = self.start.clone();
        for (k, &p) in self.interior.vertices.iter().enumerate() {
            s.positions[p] += phi[k] * self.normals[k];
        }
        let f = self.full_gradient(&s).iter().zip(&self.normals).map(|(g, n)| g.dot(*n)).collect();
        (s, f)
    }

    /// δφ with J δφ = −F, J_pq = N⁰_pᵀ Q_pq N⁰_q at the current surface.
    fn newton_direction(&self, s: &Surface, f: &[f64]) -> Result<Vec<f64>> {
        let q = second_variation_triplets(&s.mesh, &s.positions, self.interior, self.h);
        let j: Vec<Triplet> = q
            .iter()
            .map(|&(i, c, w)| (i / 3, c / 3, self.normals[i / 3][i % 3] * w * self.normals[c / 3][c % 3]))
            .collect();
        let factor = ShiftedFactor::factor(&SparseMatrix::from_triplets(self.interior.len(), &j)?)?;
        let mut delta: Vec<f64> = f.iter().map(|x| -x).collect();
        factor.solve_in_place(&mut delta);
        if delta.iter().all(|x| x.is_finite()) {
            Ok(delta)
        } else {
            Err(GeomError::LinearAlgebra("normal-gauge Newton system is singular".into()))
        }
    }

    /// φ + αδ for the largest α ∈ {1, ½, …, 2⁻³⁰} with ‖F‖₂ decreasing by the factor (1 − 10⁻⁴α).
    fn backtrack(&self, phi: &[f64], f: &[f64], delta: &[f64]) -> Result<(Vec<f64>, Surface, Vec<f64>)> {
        let norm = |v: &[f64]| v.iter().map(|x| x * x).sum::<f64>().sqrt();
        let f0 = norm(f);
        let mut alpha = 1.0;
        for _ in 0..=30 {
            let trial: Vec<f64> = phi.iter().zip(delta).map(|(p, d)| p + alpha * d).collect();
            let (s, tf) = self.evaluate(&trial);
            if norm(&tf) < (1.0 - 1e-4 * alpha) * f0 {
                return Ok((trial, s, tf));
            }
            alpha *= 0.5;
        }
        Err(GeomError::NotConverged {
            method: "normal-gauge Newton line search", detail: format!("‖F‖ = {f0:.3e}")
        })
    }

    fn tangential_residual(&self, s: &Surface) -> f64 {
        self.full_gradient(s).iter().zip(&self.normals).map(|(g, n)| (*g - n * g.dot(*n)).length()).fold(0.0, f64::max)
    }
}

fn max_abs(v: &[f64]) -> f64 {
    v.iter().fold(0.0, |m, x| m.max(x.abs()))
}
