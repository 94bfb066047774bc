//! Full relaxation of a discrete minimal (or CMC) surface: every interior vertex free, the whole
//! gradient G = ∇area − H∇vol (Def. 90 / 113, tangential components included) driven to zero,
//! at a saddle of any index, by Newton's method on G with a *tangential* Levenberg shift:
//!
//! ```text
//! (Q + μ D_T) δ = −G,     D_T = ⊕_p m_p (I − N_p N_pᵀ),
//! ```
//!
//! Q = Q^a − H Q^V (Prop. 153/154, dG = Q dx), m_p the lumped vertex area (⅓ of the star's area)
//! and N_p the angle-weighted vertex normal of the current surface, so μ D_T is μ times the
//! (lumped) L² metric restricted to tangential fields: in the pencil Q x = λ S x of Def. 159 it
//! moves the tangential eigenvalues up by ≈ μ and leaves the normal ones (the index) alone.
//!
//! **Why the shift acts on the tangential block only.** Write Q in the normal/tangential split
//! of ℝ³ⁿ. On a smooth sample of a minimal surface the normal block is the P1 Jacobi operator
//! −Δ − |A|² (eigenvalues O(1) × mass, a few negative: the index), while the tangential block is
//! the second variation of area under in-surface vertex motion, which moves no point of the
//! smooth surface off itself to first order: its eigenvalues are O(h²) × mass (exactly 0 on a
//! planar piece, thesis §6.5, the square's "two-thirds of the eigenvalues are 0"). At an exact
//! critical point of the full gradient, in-surface motion can only *increase* the area of the
//! inscribed-like polyhedron to second order, so the tangential block is positive semidefinite
//! there: the tangential problem is a minimization, the saddle is entirely normal. Away from the
//! critical point the tangential block carries gradient terms of the size of |G| (the
//! normal-gauge critical point keeps a tangential gradient ~h²), which can make it indefinite
//! and, being O(h²), it is easily dominated: a plain Newton step divides the tangential residual
//! by an O(h²) eigenvalue of either sign and overshoots by the size of the surface (what defeats
//! plain Newton, [`super::normal_gauge_critical_point`]'s doc). The shift μ D_T bounds every
//! tangential step by |G_T|/(m μ) and turns it into a gradient step when μ is large, while the
//! normal block is solved by Newton at every μ — the saddle is never damped. Levenberg–Marquardt on ‖G‖² ([`super::full_critical_point`])
//! damps *all* directions with Q² + μI: the normal block's eigenvalues are squared too, so its
//! steps along the O(h²) tangential directions need μ ≪ h⁴ before they are Newton-like.
//!
//! **Step control.** After normal-gauge Newton the surface lies on the manifold of normal-gauge
//! critical points, and the area restricted to it is a function of the tangential configuration
//! whose gradient is the tangential G: the remaining problem is a *minimization*. So a trial
//! x + δ, followed by normal-gauge Newton from it ([`super::normal_gauge_critical_point`],
//! 1–3 steps, which removes the normal residual the tangential motion creates), is accepted when
//! the area decreases or ‖G‖₂ halves (the latter for the last Newton steps, where area changes are
//! below rounding); then μ ← μ/8 (to 0, pure Newton, below 10⁻⁶), else μ ← max(8μ, 10⁻⁶). μ is in
//! units of u = tr Q / tr D_T. A failed factorization (singular Q + μD_T at μ = 0) or a failed
//! gauge re-solve counts as a rejected trial.
//!
//! **Measured** (release, from the sampled surfaces; residual max_p |G_p|): trinoid ρ = 0.3 on 6
//! and 8 intervals, 7 accepted steps each (8: 6.7e-4, 4.1e-4, 1.9e-4, 1.5e-4, 1.4e-5, 6.6e-7,
//! 1.1e-9, 3.9e-14; 0.7 s); Enneper r = 1.2 on 8 rings, 17 steps (3.7e-3 → 1.4e-12, 1.5 s; the
//! vertices slide by up to 0.32 on a diameter of 4.6), on 16 rings 66 steps (5.5e-4 → 3.5e-12,
//! 37 s, the area merit wandering at μ ≈ 1e-3 for ~50 steps before the Newton tail). Costa
//! ρ = 0.05 does not converge: on 4 intervals the iteration stalls at max|G| = 9.4e-3 after 200
//! factorizations, and on 2 every trial is rejected. At the relaxed trinoid the full operator's
//! certified index equals the normal one (3), so the tangential block adds no negative direction.
//!
//! **What stops Costa** (measured with the `mesh_spectrum` kind, operator full, on the gallery's
//! exported normal-gauge surfaces at ρ = 0.05): the full 3n pencil there has 52, 173 and 731
//! eigenvalues below −1e-9 on 2, 4 and 8 intervals (125, 573, 2429 interior vertices: ≈ 0.3 n),
//! down to −4.8, −20.1 and −38.1, with normal fractions ≤ 0.03 — tangential directions far
//! below the normal λ₀ ≈ −1.5 and growing under refinement; the trinoid ρ = 0.3 on 8 intervals
//! has exactly its 3 normal ones and a tangential cluster ≥ +0.013. So on Costa the tangential
//! block at the normal-gauge point is not a near-kernel but strongly indefinite (the portion's
//! triangles grow to a mean edge of 28.7 towards the planar end, where the normal gauge leaves
//! max|G| = 5.4e-3 at 8 intervals): the tangential problem is not a minimization there, the
//! shift μD_T must exceed |λ_min| of that block before a step is accepted, and the iteration
//! degenerates to shifted gradient steps that stall.
//!
//! **Two further attempts on Costa, measured** (ρ = 0.05; the studies `study_costa_*` in
//! `relaxation_tests.rs`, release):
//!
//! - *A start mesh graded by the surface metric* ([`crate::surfaces::EndGrading::Metric`], nodes
//!   at equal arc length across the cut-off circles, so the planar end's triangles are not
//!   stretched 10:1): on 2 intervals the full pencil at the normal-gauge point still has 44
//!   (p = 1) and 45 (p = ½) negative eigenvalues against 52 uniform, the tangential residual is
//!   0.58 and 0.31 (uniform 0.45), and the shifted Newton above stalls at max|G| = 1.41 and 2.41
//!   after 200 factorizations (uniform 2.21); on 4 intervals the p = 1 mesh defeats even the
//!   normal-gauge Newton (residual 0.20 after 30 steps). The indefiniteness is not a matter of
//!   the triangles' shape near the end.
//! - *Normal-gauge Newton alternated with tangential area minimization*: steepest descent along
//!   the lumped-mass-scaled tangential gradient G_T/m_p (the gradient of the area on the manifold
//!   of normal-gauge critical points), each trial followed by the normal-gauge re-solve and
//!   accepted when the area decreases and no face normal turns by more than 90° (the
//!   triangulation stays valid), the step grown ×1.5 after a success and cut ×¼ after a failure.
//!   On 2 intervals the area falls from 367.136 to 362.832 (−1.2%) while max|G| *rises* from 0.45
//!   to 1.04, and after 261 steps no trial down to a step of 1e-35 is accepted; on 4 intervals
//!   the area falls from 366.9691 to 366.7345 in 25 steps, max|G| from 3.3e-2 to 1.08e-2, and
//!   then no trial down to 1e-29 is accepted (the study does not separate the three reasons a
//!   trial fails: no decrease, a turning face, a failed gauge re-solve — on 4 intervals the
//!   normal λ₄ is near 0, index 4 against 5, where the gauge Newton is nearly singular). Either
//!   way the descent ends far from a critical point (1.08e-2 against the 1e-12 × scale ≈ 3e-11
//!   asked), with ≈ 0.3 n descending tangential directions left; a re-triangulation (edge
//!   flips, vertex removal) would change the mesh the gallery compares across resolutions.
//!
//! So Costa stays at the normal-gauge critical point, and its gallery rows carry the
//! normal-only operator.
//!
//! The result satisfies max_p |G_p| ≤ tolerance × scale (scale = bounding-box diameter).

use super::cmc_fit::bounding_diameter;
use super::full_newton::{displaced, full_gradient, max_norm, norm};
use super::newton::{checked_free_vertices, normal_gauge_critical_point, NewtonOptions};
use crate::error::{GeomError, Result};
use crate::geometry::vertex_normals_angle_weighted;
use crate::linalg::{ShiftedFactor, SparseMatrix, Triplet};
use crate::mesh::Surface;
use crate::operators::{second_variation_triplets, InteriorVertices};

/// Controls of [`relax_to_critical_point`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RelaxationOptions {
    /// Stop when max_p |∇_p area − H∇_p vol| ≤ tolerance × scale.
    pub tolerance: f64,
    /// Maximum number of factorizations (accepted and rejected full steps).
    pub max_steps: usize,
    /// Initial shift μ in units of tr Q / tr D_T.
    pub initial_shift: f64,
}

impl Default for RelaxationOptions {
    fn default() -> Self {
        RelaxationOptions { tolerance: 1e-12, max_steps: 200, initial_shift: 1e-2 }
    }
}

/// The fully critical surface and the convergence record.
#[derive(Debug, Clone)]
pub struct RelaxedSurface {
    /// The surface (boundary unchanged).
    pub surface: Surface,
    /// max_p |G_p| at the start and after every accepted full step (each followed by the
    /// normal-gauge Newton re-solve).
    pub residuals: Vec<f64>,
    /// Tangential shift μ/u of every accepted step.
    pub shifts: Vec<f64>,
    /// Factorizations of Q + μD_T, rejected trials included.
    pub factorizations: usize,
    /// Largest vertex displacement from the start.
    pub max_displacement: f64,
    /// The length scale the tolerance refers to (bounding-box diameter of the start).
    pub scale: f64,
}

/// Drives ∇area − `mean_curvature`·∇vol to zero at every interior vertex of `start` (module
/// doc). Errors: non-finite H, tolerance ≤ 0, no interior vertex, a degenerate triangle, or no
/// convergence within `max_steps` factorizations.
pub fn relax_to_critical_point(
    start: &Surface,
    mean_curvature: f64,
    options: &RelaxationOptions,
) -> Result<RelaxedSurface> {
    let gauge = NewtonOptions { tolerance: options.tolerance, max_steps: 30 };
    let interior = checked_free_vertices(start, mean_curvature, &gauge)?;
    let scale = bounding_diameter(&start.positions);
    let target = options.tolerance * scale;
    let h = mean_curvature;
    let mut surface = normal_gauge_critical_point(start, h, &gauge)?.surface;
    let mut g = full_gradient(&surface, &interior, h);
    let mut residuals = vec![max_norm(&g)];
    let mut shifts = Vec::new();
    let mut mu = options.initial_shift;
    let mut factorizations = 0;
    while *residuals.last().unwrap() > target {
        if factorizations >= options.max_steps {
            return Err(GeomError::NotConverged {
                method: "tangentially shifted Newton on ∇area",
                detail: format!("max|G| {:.3e} after {factorizations} factorizations", residuals.last().unwrap()),
            });
        }
        let system = ShiftedSystem::new(&surface, &interior, h);
        factorizations += 1;
        // A singular Q + μD_T (μ = 0 on a tangentially flat piece) is a rejected trial too.
        let trial = system
            .solve(mu, &g)
            .ok()
            .and_then(|delta| gauge_resolved(&displaced(&surface, &interior, &delta), h, &gauge));
        let accept = |t: &Surface| {
            let tg = norm(&full_gradient(t, &interior, h));
            area_of(t) < area_of(&surface) || tg < 0.5 * norm(&g)
        };
        match trial {
            Some(t) if accept(&t) => {
                surface = t;
                g = full_gradient(&surface, &interior, h);
                residuals.push(max_norm(&g));
                shifts.push(mu);
                mu = if mu < 1e-6 { 0.0 } else { mu / 8.0 };
            }
            _ => mu = (8.0 * mu).max(1e-6),
        }
    }
    let max_displacement =
        surface.positions.iter().zip(&start.positions).map(|(a, b)| (*a - *b).length()).fold(0.0, f64::max);
    Ok(RelaxedSurface { surface, residuals, shifts, factorizations, max_displacement, scale })
}

/// Normal-gauge Newton from `s` (None when it fails: the trial is rejected).
fn gauge_resolved(s: &Surface, h: f64, options: &NewtonOptions) -> Option<Surface> {
    normal_gauge_critical_point(s, h, options).ok().map(|c| c.surface)
}

/// Q and the tangential metric D_T at one surface.
struct ShiftedSystem {
    q: Vec<Triplet>,
    d: Vec<Triplet>,
    /// tr Q / tr D_T.
    unit: f64,
    n: usize,
}

impl ShiftedSystem {
    fn new(s: &Surface, interior: &InteriorVertices, h: f64) -> Self {
        let q = second_variation_triplets(&s.mesh, &s.positions, interior, h);
        let normals = vertex_normals_angle_weighted(&s.mesh, &s.positions);
        let mut mass = vec![0.0; interior.len()];
        for f in s.mesh.faces() {
            let [a, b, c] = f.map(|v| s.positions[v]);
            let third = (b - a).cross(c - a).length() / 6.0;
            for &v in f {
                if let Some(k) = interior.index[v] {
                    mass[k] += third;
                }
            }
        }
        let mut d = Vec::with_capacity(9 * interior.len());
        for (k, &v) in interior.vertices.iter().enumerate() {
            let n = normals[v];
            for r in 0..3 {
                for c in 0..3 {
                    let p = f64::from(u8::from(r == c)) - n[r] * n[c];
                    d.push((3 * k + r, 3 * k + c, mass[k] * p));
                }
            }
        }
        let trace = |t: &[Triplet]| t.iter().filter(|e| e.0 == e.1).map(|e| e.2).sum::<f64>();
        let unit = trace(&q) / trace(&d);
        ShiftedSystem { q, d, unit, n: 3 * interior.len() }
    }

    /// δ with (Q + μ u D_T) δ = −g.
    fn solve(&self, mu: f64, g: &[f64]) -> Result<Vec<f64>> {
        let mut t = self.q.clone();
        t.extend(self.d.iter().map(|&(i, j, w)| (i, j, mu * self.unit * w)));
        let factor = ShiftedFactor::factor(&SparseMatrix::from_triplets(self.n, &t)?)?;
        let mut delta: Vec<f64> = g.iter().map(|x| -x).collect();
        factor.solve_in_place(&mut delta);
        if delta.iter().all(|x| x.is_finite()) {
            Ok(delta)
        } else {
            Err(GeomError::LinearAlgebra("shifted Newton system Q + μD_T is singular".into()))
        }
    }
}

fn area_of(s: &Surface) -> f64 {
    crate::operators::area(&s.mesh, &s.positions)
}
