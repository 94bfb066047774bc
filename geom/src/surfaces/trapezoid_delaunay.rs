//! The discrete Delaunay surface of isosceles trapezoids with a face vertex (thesis §5.1, the
//! third example of Fig. 5.2).
//!
//! Ring vertices p_{j,ℓ} = (r cos(2πj/k), r sin(2πj/k), eℓ) with r = a for ℓ even and r = b for
//! ℓ odd; each trapezoid (j,ℓ),(j+1,ℓ),(j+1,ℓ+1),(j,ℓ+1) gets a face vertex
//! c_{j,ℓ} = (ρ cos θ, ρ sin θ, e(ℓ + ½) ± δ), θ = 2π(j + ½)/k (+δ when the a-ring is the lower
//! edge, −δ when it is the upper one), joined to its four corners (four triangles per face).
//!
//! Symmetries (rotation by 2π/k, reflection in the meridian planes through the vertices and
//! through the face centres, reflection in the horizontal planes of the rings) leave three
//! vertex types: ∇area and ∇vol are radial at the ring vertices and lie in the meridian plane at
//! the face vertices. Def. 113 with one H is therefore four scalar equations — radial at an
//! a-vertex, radial at a b-vertex, radial and axial at a face vertex — and the thesis' "placing
//! the vertices numerically as symmetric as possible" is their solution. Given a ≠ b and k the
//! unknowns are (e, ρ, δ, H): with e prescribed the only nearby solution is the cylinder b = a
//! (at b = a every e works, so the equations are singular there — rejected). As for the smooth
//! unduloid, fixing the radii fixes the period (derived here, not in the thesis). Newton's
//! method with a central-difference Jacobian (step 1e-7·a) from the smooth guess e = π(a + b)/2
//! (half the cylinder wavelength 2πa), ρ = (a + b)/2, δ = 0, H = 2/(a + b); the residuals are
//! exact, so the Jacobian's O(1e-9) error only slows the last digits.
//!
//! Measured (a = 1, b = 0.7, k = 12): e = 2.746998, ρ = 0.960175, δ = −0.924900, H = 1.196582,
//! max|∇area − H∇vol| = 3e-15; the smooth unduloid with these radii has half period 2.649 and
//! H = 1.176 (two rings per period do not refine the meridian, so this is no convergence).
//! k = 24 does not converge from the smooth guess (NotConverged).

use std::f64::consts::{PI, TAU};

use glam::{DMat4, DVec3, DVec4};

use crate::error::{require_at_least, require_positive, GeomError, Result};
use crate::mesh::Surface;
use crate::operators::{area_gradient, volume_gradient};

/// The solved surface: radii a, b, sectors k, spacing e, face vertices (ρ, δ) and H.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrapezoidDelaunay {
    /// Radius of the even rings.
    pub a: f64,
    /// Radius of the odd rings.
    pub b: f64,
    /// Sectors k.
    pub k: usize,
    /// Ring spacing e (solved).
    pub e: f64,
    /// Radius ρ of the face vertices (solved).
    pub rho: f64,
    /// Axial offset δ of the face vertices from the trapezoid's mid-height, towards the b-ring
    /// when positive (solved).
    pub delta: f64,
    /// The common H of Def. 113 (κ₁ + κ₂ normalization, outward normal; solved).
    pub mean_curvature: f64,
}

impl TrapezoidDelaunay {
    /// Solves (e, ρ, δ, H) for radii `a` ≠ `b` and `k` ≥ 3 sectors.
    pub fn solve(a: f64, b: f64, k: usize) -> Result<Self> {
        require_positive("a", a)?;
        require_positive("b", b)?;
        require_at_least("k", k, 3)?;
        if (a - b).abs() <= 1e-6 * a.max(b) {
            return Err(GeomError::InvalidParameter {
                name: "b",
                value: b.to_string(),
                reason: "must differ from a (at b = a every spacing e gives a cylinder: singular)".into(),
            });
        }
        let mut x = DVec4::new(PI * (a + b) / 2.0, (a + b) / 2.0, 0.0, 2.0 / (a + b));
        let f = |x: DVec4| symmetric_residual(a, b, k, x);
        let mut fx = f(x);
        for _ in 0..100 {
            if fx.abs().max_element() <= 1e-14 * a.max(b) {
                let [e, rho, delta, mean_curvature] = x.to_array();
                return Ok(TrapezoidDelaunay { a, b, k, e, rho, delta, mean_curvature });
            }
            let step = 1e-7 * a.max(b);
            let columns: Vec<DVec4> = (0..4)
                .map(|i| {
                    let d = DVec4::from_array(std::array::from_fn(|c| if c == i { step } else { 0.0 }));
                    (f(x + d) - f(x - d)) / (2.0 * step)
                })
                .collect();
            let jacobian = DMat4::from_cols(columns[0], columns[1], columns[2], columns[3]);
            let dx = -(jacobian.inverse() * fx);
            let mut s = 1.0;
            while s > 1e-4 && !(f(x + s * dx).abs().max_element() < fx.abs().max_element()) {
                s *= 0.5;
            }
            x += s * dx;
            fx = f(x);
        }
        Err(GeomError::NotConverged {
            method: "trapezoid Delaunay Newton",
            detail: format!("max residual {:.3e} after 100 steps (a = {a}, b = {b}, k = {k})", fx.abs().max_element()),
        })
    }

    /// The surface with `rings` rows of trapezoids (ℓ = 0..=rings); two boundary circles.
    pub fn surface(&self, rings: usize) -> Result<Surface> {
        require_at_least("rings", rings, 1)?;
        trapezoid_grid(self.a, self.b, self.k, rings, DVec4::new(self.e, self.rho, self.delta, self.mean_curvature))
    }
}

/// Mesh of the third example: ring vertex (j, ℓ) at ℓ·k + j, then the face vertices.
fn trapezoid_grid(a: f64, b: f64, k: usize, rings: usize, x: DVec4) -> Result<Surface> {
    let (e, rho, delta) = (x.x, x.y, x.z);
    let ring = |j: usize, l: usize| {
        let r = if l.is_multiple_of(2) { a } else { b };
        let t = TAU * j as f64 / k as f64;
        DVec3::new(r * t.cos(), r * t.sin(), e * l as f64)
    };
    let centre = |j: usize, l: usize| {
        let t = TAU * (j as f64 + 0.5) / k as f64;
        let dz = if l.is_multiple_of(2) { delta } else { -delta };
        DVec3::new(rho * t.cos(), rho * t.sin(), e * (l as f64 + 0.5) + dz)
    };
    let mut positions: Vec<DVec3> =
        (0..=rings).flat_map(|l| (0..k).map(move |j| (j, l))).map(|(j, l)| ring(j, l)).collect();
    let id = |j: usize, l: usize| l * k + j % k;
    let mut faces = Vec::with_capacity(4 * k * rings);
    for l in 0..rings {
        for j in 0..k {
            let c = positions.len();
            positions.push(centre(j, l));
            let (p, q, r, s) = (id(j, l), id(j + 1, l), id(j + 1, l + 1), id(j, l + 1));
            faces.extend([[p, q, c], [q, r, c], [r, s, c], [s, p, c]]);
        }
    }
    Surface::new(positions, faces)
}

/// The four symmetry-reduced Def. 113 equations at x = (e, ρ, δ, H) on a four-ring piece (whose
/// rings 1–3 and their face vertices have complete stars): the radial component of
/// G = ∇area − H∇vol at the a-vertex (0, 2) and the b-vertex (0, 1), and the radial and axial
/// components at the face vertex of the trapezoid (0, 2).
fn symmetric_residual(a: f64, b: f64, k: usize, x: DVec4) -> DVec4 {
    let Ok(s) = trapezoid_grid(a, b, k, 4, x) else { return DVec4::splat(f64::NAN) };
    let area = area_gradient(&s.mesh, &s.positions);
    let vol = volume_gradient(&s.mesh, &s.positions);
    let g = |v: usize| area[v] - x.w * vol[v];
    let face = 5 * k + 2 * k; // face vertices follow the 5k ring vertices, k per row of trapezoids
    let t = PI / k as f64;
    let radial = DVec3::new(t.cos(), t.sin(), 0.0);
    DVec4::new(g(2 * k).x, g(k).x, g(face).dot(radial), g(face).z)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::minimal::CmcFit;

    /// Def. 113 holds with the solved H at every interior vertex of a six-ring piece (not only the
    /// three vertices the solve looked at): residual ≤ 1e-12·scale, the least-squares H over all
    /// interior vertices equals the solved one to 1e-12; and the solution is not the cylinder
    /// (δ ≠ 0, and a 1 % change of e leaves a residual > 1e-6·scale).
    #[test]
    fn solved_trapezoid_surface_is_discrete_cmc() {
        for &(a, b, k) in &[(1.0, 0.7, 12), (1.0, 0.7, 8), (1.0, 0.5, 12), (1.0, 0.9, 16)] {
            let c = TrapezoidDelaunay::solve(a, b, k).unwrap();
            let s = c.surface(6).unwrap();
            let fit = CmcFit::of(&s).unwrap();
            let res = CmcFit::residual_for(&s, c.mean_curvature);
            assert!(res <= 1e-12 * fit.scale, "{c:?}: residual {res}");
            assert!((fit.mean_curvature - c.mean_curvature).abs() <= 1e-12, "{c:?}: fit {}", fit.mean_curvature);
            assert!(c.delta.abs() > 0.1 * c.e, "{c:?}");
            let off = TrapezoidDelaunay { e: 1.01 * c.e, ..c }.surface(6).unwrap();
            assert!(CmcFit::residual_for(&off, c.mean_curvature) > 1e-6 * fit.scale);
        }
        // The measured case of the module doc.
        let c = TrapezoidDelaunay::solve(1.0, 0.7, 12).unwrap();
        assert!((c.e - 2.746998).abs() < 1e-6 && (c.mean_curvature - 1.196582).abs() < 1e-6, "{c:?}");
    }

    /// Swapping a and b is the shift ℓ ↦ ℓ + 1 of the same surface: e, ρ, H agree and δ changes
    /// sign (to 1e-12: two independent Newton solves).
    #[test]
    fn swapping_the_radii_shifts_the_surface_by_one_ring() {
        let (p, q) = (TrapezoidDelaunay::solve(1.0, 0.7, 12).unwrap(), TrapezoidDelaunay::solve(0.7, 1.0, 12).unwrap());
        assert!((p.e - q.e).abs() < 1e-12 && (p.rho - q.rho).abs() < 1e-12, "{p:?} {q:?}");
        assert!((p.delta + q.delta).abs() < 1e-12 && (p.mean_curvature - q.mean_curvature).abs() < 1e-12);
    }

    /// Near the smooth unduloid with the same neck and bulge (a plausibility bound, not a limit):
    /// e within 6 % of its half period and H within 3 % of 2/(n + B) (measured 3.7 %, 1.7 %).
    #[test]
    fn close_to_the_smooth_unduloid_of_the_same_radii() {
        let c = TrapezoidDelaunay::solve(1.0, 0.7, 12).unwrap();
        let u = super::super::Unduloid::new(0.7, 1.0).unwrap();
        let half = u.height(0.5 * u.period());
        assert!((c.e / half - 1.0).abs() < 0.06, "e {} vs {half}", c.e);
        assert!((c.mean_curvature / u.mean_curvature() - 1.0).abs() < 0.03);
    }

    #[test]
    fn degenerate_input_is_rejected() {
        assert!(TrapezoidDelaunay::solve(1.0, 1.0, 12).is_err());
        assert!(TrapezoidDelaunay::solve(-1.0, 0.5, 12).is_err());
        assert!(TrapezoidDelaunay::solve(1.0, 0.5, 2).is_err());
    }
}
