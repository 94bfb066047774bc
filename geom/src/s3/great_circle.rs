//! Great-circle arcs γ(s) = p·exp(s v) of S³ (§5.2: constant left-translated velocity γ⁻¹γ' = v).

use glam::{DVec3, DVec4};

use super::quaternion::{exp_imag, from_imag, qmul};

/// The arc s ∈ [0, length] ↦ start·exp(s·direction) with a unit imaginary Lie direction.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GreatCircleArc {
    /// Starting point p ∈ S³.
    pub start: DVec4,
    /// Unit Lie-algebra direction v = γ⁻¹γ' (the normal of the conjugate symmetry plane).
    pub direction: DVec3,
    /// Arc length ≥ 0.
    pub length: f64,
}

impl GreatCircleArc {
    /// Point at arc length s: p(cos s + v sin s).
    pub fn point(&self, s: f64) -> DVec4 {
        qmul(self.start, exp_imag(s * self.direction))
    }
    /// End point γ(length).
    pub fn end(&self) -> DVec4 {
        self.point(self.length)
    }
    /// Unit tangent γ'(s) = γ(s)·v.
    pub fn tangent(&self, s: f64) -> DVec4 {
        qmul(self.point(s), from_imag(self.direction))
    }
    /// Orthonormal basis (p, p·v) of the 2-plane of ℝ⁴ whose unit circle is the great circle.
    pub fn plane_basis(&self) -> [DVec4; 2] {
        [self.start, qmul(self.start, from_imag(self.direction))]
    }
    /// Arc parameter of a point q on the great circle, s = atan2(⟨q, p v⟩, ⟨q, p⟩) ∈ (−π, π].
    pub fn parameter_of(&self, q: DVec4) -> f64 {
        let [e0, e1] = self.plane_basis();
        q.dot(e1).atan2(q.dot(e0))
    }
    /// Distance of q from the 2-plane of the great circle (0 for points on the circle).
    pub fn distance_from_circle_plane(&self, q: DVec4) -> f64 {
        let [e0, e1] = self.plane_basis();
        (q - q.dot(e0) * e0 - q.dot(e1) * e1).length()
    }
}
