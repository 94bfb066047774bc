//! Discrete minimal and CMC surfaces with *every* interior vertex free (Def. 90 / 113: the full
//! gradient ∇area − H∇vol vanishes, tangential components included) by Levenberg–Marquardt on
//! ‖G‖², G(x) = ∇area − H∇vol at the interior vertices:
//!
//! ```text
//! (Q² + μ I) δ = −Q G,     Q = Q^a − H Q^V (Prop. 153/154, the Hessian of area − H·vol: dG = Q),
//! ```
//!
//! with μ in units of the mean diagonal of Q², accepting x + δ when ‖G‖ decreases (then
//! μ ← μ/4, down to 1e-12; else μ ← 4μ and retry).
//!
//! Why this works where plain Newton Q δ = −G does not (see `newton.rs`): Q has the tangential
//! cluster of small eigenvalues of both signs (§6.5), so pure Newton steps are huge along those
//! directions and the line search stalls. The damped normal equations never divide by a small
//! eigenvalue q of Q: along its eigenvector the step is −q g/(q² + μ), bounded by |g|/(2√μ), and
//! for μ → 0 near the solution the iteration becomes Newton again (Q² is nonsingular when Q is),
//! so convergence is quadratic at the end. Started from the normal-gauge critical point
//! ([`super::normal_gauge_critical_point`], which removes the large normal residual cheaply), the
//! trinoid portion ρ = 0.3 on 6 grid intervals converges to max|G| = 3e-13 in 15 steps, the
//! vertices sliding tangentially by up to 0.08 (about half an edge).

use glam::DVec3;

use super::cmc_fit::bounding_diameter;
use crate::error::{GeomError, Result};
use crate::linalg::{SparseCholesky, SparseMatrix, Triplet};
use crate::mesh::Surface;
use crate::operators::{area_gradient, second_variation_triplets, volume_gradient, InteriorVertices};

/// The fully critical surface and the residual history.
#[derive(Debug, Clone)]
pub struct FullCriticalPoint {
    /// The surface (boundary unchanged).
    pub surface: Surface,
    /// max_p |∇_p area − H∇_p vol| before the first and after every accepted step.
    pub residuals: Vec<f64>,
    /// Largest vertex displacement from the start.
    pub max_displacement: f64,
    /// The length scale the tolerance refers to (bounding-box diameter of the start).
    pub scale: f64,
}

/// Levenberg–Marquardt for ∇area = `mean_curvature`·∇vol at every interior vertex, from
/// `start`: stops when max_p |G_p| ≤ tolerance × scale. Errors: non-finite H, no interior vertex,
/// no convergence within `max_steps` accepted steps or μ beyond 1e6 × mean diag(Q²) (stalled).
pub fn full_critical_point(
    start: &Surface,
    mean_curvature: f64,
    options: &super::NewtonOptions,
) -> Result<FullCriticalPoint> {
    let interior = super::newton::checked_free_vertices(start, mean_curvature, options)?;
    let scale = bounding_diameter(&start.positions);
    let gradient = |s: &Surface| full_gradient(s, &interior, mean_curvature);
    let mut surface = start.clone();
    let mut g = gradient(&surface);
    let mut residuals = vec![max_norm(&g)];
    let mut mu = 1e-3;
    while *residuals.last().unwrap() > options.tolerance * scale {
        if residuals.len() > options.max_steps {
            return Err(not_converged(&residuals, options.max_steps));
        }
        let q = second_variation_triplets(&surface.mesh, &surface.positions, &interior, mean_curvature);
        let rows = summed_rows(3 * interior.len(), &q);
        let squared = square(&rows);
        let rhs: Vec<f64> = multiply(&rows, &g).iter().map(|x| -x).collect();
        // μ is relative to the mean diagonal of Q² (its eigenvalue scale).
        let unit = squared.iter().filter(|t| t.0 == t.1).map(|t| t.2).sum::<f64>() / g.len() as f64;
        loop {
            if mu > 1e6 {
                return Err(not_converged(&residuals, options.max_steps));
            }
            let mut t = squared.clone();
            t.extend((0..g.len()).map(|i| (i, i, mu * unit)));
            let mut delta = rhs.clone();
            // Q² + μI is SPD in exact arithmetic; a failed factorization (rounding, μ tiny) is
            // treated like a rejected step.
            let Ok(factor) = SparseCholesky::factor(&SparseMatrix::from_triplets(g.len(), &t)?) else {
                mu *= 4.0;
                continue;
            };
            factor.solve_in_place(&mut delta);
            let trial = displaced(&surface, &interior, &delta);
            let tg = gradient(&trial);
            if norm(&tg) < norm(&g) {
                (surface, g) = (trial, tg);
                mu = (mu / 4.0).max(1e-12);
                break;
            }
            mu *= 4.0;
        }
        residuals.push(max_norm(&g));
    }
    let max_displacement =
        surface.positions.iter().zip(&start.positions).map(|(a, b)| (*a - *b).length()).fold(0.0, f64::max);
    Ok(FullCriticalPoint { surface, residuals, max_displacement, scale })
}

fn not_converged(residuals: &[f64], max_steps: usize) -> GeomError {
    GeomError::NotConverged {
        method: "Levenberg–Marquardt on ∇area",
        detail: format!(
            "max|G| {:.3e} after {} steps (limit {max_steps})",
            residuals.last().unwrap(),
            residuals.len() - 1
        ),
    }
}

/// G = ∇area − H∇vol at the interior vertices, flattened (3k + c).
pub(super) fn full_gradient(s: &Surface, interior: &InteriorVertices, h: f64) -> Vec<f64> {
    let a = area_gradient(&s.mesh, &s.positions);
    let v = if h == 0.0 { Vec::new() } else { volume_gradient(&s.mesh, &s.positions) };
    interior.vertices.iter().flat_map(|&p| (if h == 0.0 { a[p] } else { a[p] - h * v[p] }).to_array()).collect()
}

pub(super) fn displaced(s: &Surface, interior: &InteriorVertices, delta: &[f64]) -> Surface {
    let mut t = s.clone();
    for (k, &v) in interior.vertices.iter().enumerate() {
        t.positions[v] += DVec3::new(delta[3 * k], delta[3 * k + 1], delta[3 * k + 2]);
    }
    t
}

/// Rows of the matrix given by `triplets` (duplicates summed, column order).
fn summed_rows(n: usize, triplets: &[Triplet]) -> Vec<Vec<(usize, f64)>> {
    let mut rows: Vec<Vec<(usize, f64)>> = vec![Vec::new(); n];
    for &(i, j, w) in triplets {
        rows[i].push((j, w));
    }
    for row in &mut rows {
        row.sort_by_key(|e| e.0);
        row.dedup_by(|b, a| {
            if a.0 == b.0 {
                a.1 += b.1;
                true
            } else {
                false
            }
        });
    }
    rows
}

/// Q² of a symmetric Q (row i of Q² = Σ_k Q_ik · row k), as triplets.
fn square(rows: &[Vec<(usize, f64)>]) -> Vec<Triplet> {
    let mut acc = vec![0.0; rows.len()];
    let mut seen = vec![false; rows.len()];
    let mut touched = Vec::new();
    let mut out = Vec::new();
    for (i, row) in rows.iter().enumerate() {
        for &(k, a) in row {
            for &(j, b) in &rows[k] {
                if !seen[j] {
                    seen[j] = true;
                    touched.push(j);
                }
                acc[j] += a * b;
            }
        }
        touched.sort_unstable();
        for &j in &touched {
            out.push((i, j, acc[j]));
            (acc[j], seen[j]) = (0.0, false);
        }
        touched.clear();
    }
    out
}

fn multiply(rows: &[Vec<(usize, f64)>], x: &[f64]) -> Vec<f64> {
    rows.iter().map(|row| row.iter().map(|&(j, w)| w * x[j]).sum()).collect()
}

pub(super) fn norm(v: &[f64]) -> f64 {
    v.iter().map(|x| x * x).sum::<f64>().sqrt()
}

/// max over vertices of |G_p| (the 3-vectors of the flattened G).
pub(super) fn max_norm(g: &[f64]) -> f64 {
    g.chunks(3).map(|c| (c[0] * c[0] + c[1] * c[1] + c[2] * c[2]).sqrt()).fold(0.0, f64::max)
}
