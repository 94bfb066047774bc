//! Minimizers of the Dirichlet energy under vertex constraints: a Riemannian Newton–CG method on
//! the product of the constraint manifolds S³ ∩ W_v (Remark 131: steps along spherical geodesics,
//! realized by the retraction x ↦ (x + η)/|x + η|), and the same Newton–CG for the affine
//! constraints in ℝ³, where one exact step solves the quadratic problem.
//!
//! Riemannian gradient at v: B_vᵀ G_v with G = ∂E/∂F and B_v an orthonormal tangent basis;
//! Riemannian Hessian: B_vᵀ[(Lη)_v − ⟨F_v, G_v⟩ η_v] (the Weingarten term of the unit sphere).

use glam::{DVec3, DVec4};

use super::cg::truncated_pcg;
use super::constraint::{EuclideanConstraint, S3Constraint};
use super::energy::{dirichlet_energy, euclidean_gradient};
use super::vector::Vector;
use crate::error::{GeomError, Result};
use crate::mesh::SurfaceMesh;

/// Stopping rule of the harmonic-map solvers.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HarmonicOptions {
    /// Stop when the largest per-vertex norm of the constrained gradient (the balancing residual
    /// (5.7) at interior vertices, its arc component at sliding ones) is ≤ this.
    pub gradient_tolerance: f64,
    /// Newton iterations before giving up with `NotConverged`.
    pub max_newton_iterations: usize,
}

impl Default for HarmonicOptions {
    fn default() -> Self {
        // 1e-13: a few hundred ulps of the typical gradient scale Σ w |ΔF| ~ 1 of unit-size meshes.
        HarmonicOptions { gradient_tolerance: 1e-13, max_newton_iterations: 60 }
    }
}

/// A discrete harmonic map (image positions) and how it was found.
#[derive(Debug, Clone, PartialEq)]
pub struct HarmonicSolve<V> {
    /// F(p) per vertex.
    pub image: Vec<V>,
    /// Dirichlet energy (5.4).
    pub energy: f64,
    /// max_v |constrained gradient at v|.
    pub max_gradient: f64,
    /// Newton iterations.
    pub newton_iterations: usize,
    /// Total inner CG iterations.
    pub cg_iterations: usize,
}

/// The constraint geometry the Newton–CG core needs.
trait ConstraintSpace<V: Vector>: Sync {
    fn basis(&self, v: usize, x: V) -> ([V; 3], usize);
    /// λ_v such that the Riemannian Hessian has the extra term −λ_v η_v (⟨x, G⟩ on S³, 0 in ℝ³).
    fn curvature(&self, x: V, g: V) -> f64;
    fn retract(&self, v: usize, x: V, eta: V) -> V;
}

struct Sphere<'a>(&'a [S3Constraint]);
impl ConstraintSpace<DVec4> for Sphere<'_> {
    fn basis(&self, v: usize, x: DVec4) -> ([DVec4; 3], usize) {
        self.0[v].tangent_basis(x)
    }
    fn curvature(&self, x: DVec4, g: DVec4) -> f64 {
        x.dot(g)
    }
    fn retract(&self, v: usize, x: DVec4, eta: DVec4) -> DVec4 {
        self.0[v].project_to_subspace(x + eta).normalize()
    }
}

struct Affine<'a>(&'a [EuclideanConstraint]);
impl ConstraintSpace<DVec3> for Affine<'_> {
    fn basis(&self, v: usize, _x: DVec3) -> ([DVec3; 3], usize) {
        self.0[v].basis()
    }
    fn curvature(&self, _x: DVec3, _g: DVec3) -> f64 {
        0.0
    }
    fn retract(&self, _v: usize, x: DVec3, eta: DVec3) -> DVec3 {
        x + eta
    }
}

/// Harmonic map into S³ with per-vertex constraints, starting from `initial` (on S³, each vertex
/// in its constraint set). Weights w_e = ½(cot α + cot β) come from the domain (see
/// [`super::domain_weights`]).
pub fn harmonic_map_s3(
    mesh: &SurfaceMesh,
    weights: &[f64],
    constraints: &[S3Constraint],
    initial: &[DVec4],
    options: HarmonicOptions,
) -> Result<HarmonicSolve<DVec4>> {
    check_inputs(mesh, weights, constraints.len(), initial)?;
    for (v, (&x, c)) in initial.iter().zip(constraints).enumerate() {
        if (x.length() - 1.0).abs() > 1e-12 || (c.project_to_subspace(x) - x).length() > 1e-12 {
            return Err(GeomError::InvalidParameter {
                name: "initial",
                value: format!("vertex {v} at {x}"),
                reason: "initial image vertices must lie on S³ and in their constraint set".into(),
            });
        }
    }
    newton_cg(mesh, weights, &Sphere(constraints), initial, options)
}

/// Harmonic map into ℝ³ with Dirichlet/line/plane constraints (Def. 55) through the initial
/// positions.
pub fn harmonic_map_euclidean(
    mesh: &SurfaceMesh,
    weights: &[f64],
    constraints: &[EuclideanConstraint],
    initial: &[DVec3],
    options: HarmonicOptions,
) -> Result<HarmonicSolve<DVec3>> {
    check_inputs(mesh, weights, constraints.len(), initial)?;
    newton_cg(mesh, weights, &Affine(constraints), initial, options)
}

fn check_inputs<V: Vector>(mesh: &SurfaceMesh, weights: &[f64], n_constraints: usize, initial: &[V]) -> Result<()> {
    let nv = mesh.vertex_count();
    if initial.len() != nv || n_constraints != nv || weights.len() != mesh.edge_count() {
        return Err(GeomError::InvalidParameter {
            name: "initial/constraints/weights",
            value: format!("{} / {} / {}", initial.len(), n_constraints, weights.len()),
            reason: format!(
                "need one position and constraint per vertex ({nv}) and one weight per edge ({})",
                mesh.edge_count()
            ),
        });
    }
    if let Some(e) = weights.iter().position(|w| !w.is_finite()) {
        return Err(GeomError::NonFinite { what: "edge weights", index: e });
    }
    if let Some(v) = initial.iter().position(|x| !x.dot(*x).is_finite()) {
        return Err(GeomError::NonFinite { what: "initial image", index: v });
    }
    Ok(())
}

/// Per-vertex tangent bases and the offsets of their coordinates in the reduced vector.
struct Reduced<V> {
    bases: Vec<([V; 3], usize)>,
    offsets: Vec<usize>,
    len: usize,
}

impl<V: Vector> Reduced<V> {
    fn new<S: ConstraintSpace<V>>(space: &S, x: &[V]) -> Self {
        let bases: Vec<([V; 3], usize)> = x.iter().enumerate().map(|(v, &p)| space.basis(v, p)).collect();
        let mut offsets = Vec::with_capacity(x.len());
        let mut len = 0;
        for b in &bases {
            offsets.push(len);
            len += b.1;
        }
        Reduced { bases, offsets, len }
    }
    fn restrict(&self, full: &[V]) -> Vec<f64> {
        let mut out = vec![0.0; self.len];
        for (v, (b, k)) in self.bases.iter().enumerate() {
            for i in 0..*k {
                out[self.offsets[v] + i] = b[i].dot(full[v]);
            }
        }
        out
    }
    fn extend(&self, reduced: &[f64]) -> Vec<V> {
        self.bases
            .iter()
            .enumerate()
            .map(|(v, (b, k))| {
                let mut s = V::ZERO;
                for i in 0..*k {
                    s += b[i] * reduced[self.offsets[v] + i];
                }
                s
            })
            .collect()
    }
    fn max_vertex_norm(&self, reduced: &[f64]) -> f64 {
        self.bases
            .iter()
            .enumerate()
            .map(|(v, (_, k))| (0..*k).map(|i| reduced[self.offsets[v] + i].powi(2)).sum::<f64>().sqrt())
            .fold(0.0, f64::max)
    }
}

fn newton_cg<V: Vector, S: ConstraintSpace<V>>(
    mesh: &SurfaceMesh,
    weights: &[f64],
    space: &S,
    initial: &[V],
    options: HarmonicOptions,
) -> Result<HarmonicSolve<V>> {
    let mut x = initial.to_vec();
    let mut energy = dirichlet_energy(mesh, weights, &x);
    let mut cg_total = 0;
    // Weighted vertex degree Σ_q w_vq, the diagonal of L.
    let mut degree = vec![0.0; mesh.vertex_count()];
    for e in 0..mesh.edge_count() {
        let [p, q] = mesh.edge_vertices(e);
        degree[p] += weights[e];
        degree[q] += weights[e];
    }
    for it in 0..=options.max_newton_iterations {
        let grad_full = euclidean_gradient(mesh, weights, &x);
        let red = Reduced::new(space, &x);
        let g = red.restrict(&grad_full);
        let max_g = red.max_vertex_norm(&g);
        if !max_g.is_finite() {
            return Err(GeomError::NonFinite { what: "harmonic-map gradient", index: it });
        }
        if max_g <= options.gradient_tolerance || red.len == 0 {
            return Ok(HarmonicSolve {
                image: x,
                energy,
                max_gradient: max_g,
                newton_iterations: it,
                cg_iterations: cg_total,
            });
        }
        if it == options.max_newton_iterations {
            break;
        }
        let lambda: Vec<f64> = x.iter().zip(&grad_full).map(|(&p, &gp)| space.curvature(p, gp)).collect();
        let apply = |xi: &[f64], out: &mut [f64]| {
            let eta = red.extend(xi);
            let mut y: Vec<V> = eta.iter().zip(&lambda).map(|(&e, &l)| e * -l).collect();
            for e in 0..mesh.edge_count() {
                let [p, q] = mesh.edge_vertices(e);
                let d = (eta[p] - eta[q]) * weights[e];
                y[p] += d;
                y[q] += d * -1.0;
            }
            out.copy_from_slice(&red.restrict(&y));
        };
        let mut inv_diag = vec![0.0; red.len];
        for (v, (_, k)) in red.bases.iter().enumerate() {
            let d = degree[v] - lambda[v];
            let d = if d > 1e-300 { d } else { degree[v].abs().max(1.0) };
            for i in 0..*k {
                inv_diag[red.offsets[v] + i] = 1.0 / d;
            }
        }
        let minus_g: Vec<f64> = g.iter().map(|v| -v).collect();
        let g_norm = g.iter().map(|v| v * v).sum::<f64>().sqrt();
        let forcing = (0.1f64).min(g_norm.sqrt()).max(1e-12);
        let sol = truncated_pcg(&apply, &minus_g, &inv_diag, forcing, 10 * red.len + 100);
        cg_total += sol.iterations;
        let direction = red.extend(&sol.x);
        let slope: f64 = sol.x.iter().zip(&g).map(|(d, g)| d * g).sum();
        let (new_x, new_energy) = line_search(mesh, weights, space, &x, &direction, energy, slope)?;
        x = new_x;
        energy = new_energy;
    }
    let red = Reduced::new(space, &x);
    let g = red.restrict(&euclidean_gradient(mesh, weights, &x));
    Err(GeomError::NotConverged {
        method: "harmonic-map Newton–CG",
        detail: format!(
            "gradient {:e} > tolerance {:e} after {} Newton steps",
            red.max_vertex_norm(&g),
            options.gradient_tolerance,
            options.max_newton_iterations
        ),
    })
}

/// Backtracking (Armijo) along the retraction; energies within rounding of the current one are
/// accepted so that the final quadratically convergent steps are not rejected for noise.
fn line_search<V: Vector, S: ConstraintSpace<V>>(
    mesh: &SurfaceMesh,
    weights: &[f64],
    space: &S,
    x: &[V],
    direction: &[V],
    energy: f64,
    slope: f64,
) -> Result<(Vec<V>, f64)> {
    let slack = 1e-13 * energy.abs().max(1e-300);
    let mut alpha = 1.0;
    for _ in 0..40 {
        let trial: Vec<V> =
            x.iter().zip(direction).enumerate().map(|(v, (&p, &d))| space.retract(v, p, d * alpha)).collect();
        let e = dirichlet_energy(mesh, weights, &trial);
        if e <= energy + 1e-4 * alpha * slope.min(0.0) + slack {
            return Ok((trial, e));
        }
        alpha *= 0.5;
    }
    Err(GeomError::NotConverged {
        method: "harmonic-map line search",
        detail: format!("no energy decrease along the Newton direction (energy {energy}, slope {slope:e})"),
    })
}
