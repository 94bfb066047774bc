//! The discrete CMC cylinder with alternating radii (thesis §5.1, second example of Fig. 5.2).
//!
//! Vertices p_{j,ℓ} = (r cos(2πj/k), r sin(2πj/k), eℓ) with r = a when j + ℓ is even and r = b
//! when j + ℓ is odd; the quad (j,ℓ),(j+1,ℓ),(j+1,ℓ+1),(j,ℓ+1) is cut along (j,ℓ)–(j+1,ℓ+1) if
//! j + ℓ is even and along (j,ℓ+1)–(j+1,ℓ) if odd. Every diagonal joins two even vertices, so
//! even vertices have valence 8 and odd vertices valence 4: the two vertex types differ.
//!
//! By the reflection symmetries in the planes through the axis and through p (and ℓ ↦ −ℓ about p),
//! ∇_p area and ∇_p vol are both radial, so Def. 113 reduces to one scalar per vertex type,
//! H_even(b) = ⟨a_p, V_p⟩/|V_p|² at an even vertex and H_odd(b) at an odd one. The thesis states
//! (intermediate value argument) that some b makes them equal; we find it by bracketing a sign
//! change of H_even − H_odd in b ∈ [a/2, 2a] and bisecting to machine precision.
//!
//! Note (derived, not in the thesis' text): the parity pattern must close around the axis, so k
//! has to be **even** (the thesis says only k ≥ 3); odd k is rejected.

use std::f64::consts::TAU;

use glam::DVec3;

use crate::error::{require_at_least, require_positive, GeomError, Result};
use crate::mesh::Surface;
use crate::operators::{area_gradient, volume_gradient};

/// Parameters of the alternating-radii cylinder (thesis §5.1, Fig. 5.2 second surface).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AlternatingCylinder {
    /// Radius a of the vertices with j + ℓ even.
    pub a: f64,
    /// Radius b of the vertices with j + ℓ odd (solved so that H is equal at both types).
    pub b: f64,
    /// Vertical spacing e.
    pub e: f64,
    /// Number k of sectors (even).
    pub k: usize,
    /// The common constant H of Def. 113 (κ₁ + κ₂ normalization, outward normal).
    pub mean_curvature: f64,
}

impl AlternatingCylinder {
    /// Solves for b (given a, e, k) so that ∇area = H ∇vol holds with one H at every vertex.
    pub fn solve(a: f64, e: f64, k: usize) -> Result<Self> {
        require_positive("a", a)?;
        require_positive("e", e)?;
        require_at_least("k", k, 4)?;
        if !k.is_multiple_of(2) {
            return Err(GeomError::InvalidParameter {
                name: "k",
                value: k.to_string(),
                reason: "must be even (the radius parity j + ℓ must close around the axis)".into(),
            });
        }
        let gap = |b: f64| {
            let (he, ho) = vertex_type_curvatures(a, b, e, k);
            he - ho
        };
        let (lo, hi) = bracket(&gap, a).ok_or_else(|| GeomError::InvalidParameter {
            name: "e",
            value: e.to_string(),
            reason: format!("no b in [a/2, 2a] equalizes H at both vertex types (a = {a}, k = {k})"),
        })?;
        let b = bisect(&gap, lo, hi);
        let (he, ho) = vertex_type_curvatures(a, b, e, k);
        Ok(AlternatingCylinder { a, b, e, k, mean_curvature: 0.5 * (he + ho) })
    }

    /// The surface with `rings` rows of quads (ℓ = 0..=rings); two boundary circles.
    pub fn surface(&self, rings: usize) -> Result<Surface> {
        require_at_least("rings", rings, 1)?;
        alternating_grid(self.a, self.b, self.e, self.k, rings)
    }
}

/// Mesh of §5.1's second example, vertex (j, ℓ) at index ℓ·k + j; outward normals.
fn alternating_grid(a: f64, b: f64, e: f64, k: usize, rings: usize) -> Result<Surface> {
    let positions = (0..=rings)
        .flat_map(|l| (0..k).map(move |j| (j, l)))
        .map(|(j, l)| {
            let r = if (j + l) % 2 == 0 { a } else { b };
            let t = TAU * j as f64 / k as f64;
            DVec3::new(r * t.cos(), r * t.sin(), e * l as f64)
        })
        .collect();
    let id = |j: usize, l: usize| l * k + j % k;
    let mut faces = Vec::with_capacity(2 * k * rings);
    for l in 0..rings {
        for j in 0..k {
            let (p, q, r, s) = (id(j, l), id(j + 1, l), id(j + 1, l + 1), id(j, l + 1));
            if (j + l) % 2 == 0 {
                faces.extend([[p, q, r], [p, r, s]]);
            } else {
                faces.extend([[p, q, s], [q, r, s]]);
            }
        }
    }
    Surface::new(positions, faces)
}

/// (H_even, H_odd): ⟨a_p, V_p⟩/|V_p|² at the interior vertices (0, 1) and (1, 1) of a two-ring
/// piece (their stars are complete there, so these are the values on the infinite cylinder).
fn vertex_type_curvatures(a: f64, b: f64, e: f64, k: usize) -> (f64, f64) {
    let Ok(s) = alternating_grid(a, b, e, k, 2) else { return (f64::NAN, f64::NAN) };
    let ag = area_gradient(&s.mesh, &s.positions);
    let vg = volume_gradient(&s.mesh, &s.positions);
    let h = |p: usize| ag[p].dot(vg[p]) / vg[p].length_squared();
    // (j, ℓ) = (1, 1) has j + ℓ even; (0, 1) is odd.
    (h(k + 1), h(k))
}

/// Sub-interval of [a/2, 2a] where `f` changes sign, the one closest to b = a.
fn bracket(f: &dyn Fn(f64) -> f64, a: f64) -> Option<(f64, f64)> {
    const STEPS: i32 = 64;
    let at = |i: i32| a * 2f64.powf(i as f64 / STEPS as f64);
    let sign_change = |x: f64, y: f64| f(x).is_finite() && f(y).is_finite() && f(x) * f(y) <= 0.0;
    (0..STEPS).find_map(|i| [(at(i), at(i + 1)), (at(-i - 1), at(-i))].into_iter().find(|&(x, y)| sign_change(x, y)))
}

/// Bisection of a sign change of `f` on [lo, hi] down to adjacent floating-point numbers.
fn bisect(f: &dyn Fn(f64) -> f64, mut lo: f64, mut hi: f64) -> f64 {
    let f_lo = f(lo);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if f(mid) * f_lo > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::minimal::CmcFit;

    /// Def. 113 holds at every interior vertex with the solved b: the residual is rounding only
    /// (1e-12 of the length scale; the gradients are sums of O(10) products of O(scale) numbers).
    #[test]
    fn solved_cylinder_is_discrete_cmc() {
        for &(a, e, k) in &[(1.0, 0.5, 8), (2.0, 0.3, 12), (1.0, 1.0, 6)] {
            let c = AlternatingCylinder::solve(a, e, k).unwrap();
            let s = c.surface(5).unwrap();
            let fit = CmcFit::of(&s).unwrap();
            let res = CmcFit::residual_for(&s, c.mean_curvature);
            assert!(res <= 1e-12 * fit.scale, "a={a} e={e} k={k} b={} res={res}", c.b);
            assert!((fit.mean_curvature - c.mean_curvature).abs() <= 1e-12 / a);
            // The unequal-radius shape matters: b = a leaves a residual far above rounding.
            let flat = AlternatingCylinder { b: a, ..c }.surface(5).unwrap();
            assert!(CmcFit::residual_for(&flat, c.mean_curvature) > 1e-6 * fit.scale);
        }
    }

    /// Smooth limit: as k grows and e shrinks, b → a and H → 1/a (the smooth cylinder, κ₁+κ₂ = 1/a).
    /// Errors are O(1/k² + e²); the bounds shrink with the refinement.
    #[test]
    fn refines_to_smooth_cylinder() {
        let a = 1.5;
        let mut prev = f64::INFINITY;
        for &(k, e) in &[(8, 0.4), (16, 0.2), (32, 0.1), (64, 0.05)] {
            let c = AlternatingCylinder::solve(a, e, k).unwrap();
            let err = ((c.b - a) / a).abs().max((c.mean_curvature * a - 1.0).abs());
            assert!(err < 0.6 * prev, "k={k} e={e} b={} H={} err={err}", c.b, c.mean_curvature);
            prev = err;
        }
        assert!(prev < 5e-3, "finest error {prev}");
    }

    #[test]
    fn odd_k_is_rejected() {
        assert!(AlternatingCylinder::solve(1.0, 0.5, 7).is_err());
        assert!(AlternatingCylinder::solve(-1.0, 0.5, 8).is_err());
    }
}
