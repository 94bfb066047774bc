//! Spherical contours with known conjugates, the reference cases of the conjugation: the great-S²
//! octant (conjugate: an octant of the unit sphere, Cor. 139), a Clifford-torus rectangle
//! (conjugate: a rectangle on a cylinder of radius ½) and the Lawson ξ₂,₂ quadrilateral
//! (thesis Fig. 5.5).

use std::f64::consts::{FRAC_1_SQRT_2, FRAC_PI_3};

use glam::DVec4;

use super::contour::SphericalContour;
use super::quaternion::{exp_imag, from_imag, qmul};
use crate::error::{require_positive, GeomError, Result};

/// The octant i → j → k of the great S² = S³ ∩ Im ℍ: three arcs of length π/2, angles π/2.
pub fn octant_triangle() -> Result<SphericalContour> {
    SphericalContour::from_corners(&[DVec4::X, DVec4::Y, DVec4::Z])
}

/// Rectangle on the Clifford torus |z₁| = |z₂| = 1/√2 with corners p1 = (1+j)/√2,
/// p2 = p1·e^{a i}, p3 = e^{b i}·p1·e^{a i}, p4 = e^{b i}·p1. Arcs 1, 3 are right translates
/// (Lie direction ±i), arcs 2, 4 left translates (Lie direction ±p⁻¹ i p, = −k on arc 4); all
/// angles π/2. Needs 0 < a, b < π/2.
pub fn clifford_quadrilateral(a: f64, b: f64) -> Result<SphericalContour> {
    require_positive("a", a)?;
    require_positive("b", b)?;
    if a >= std::f64::consts::FRAC_PI_2 || b >= std::f64::consts::FRAC_PI_2 {
        return Err(GeomError::InvalidParameter {
            name: "a, b",
            value: format!("{a}, {b}"),
            reason: "side lengths must be < π/2".into(),
        });
    }
    let p1 = DVec4::new(0.0, FRAC_1_SQRT_2, 0.0, FRAC_1_SQRT_2);
    let ea = exp_imag(a * glam::DVec3::X);
    let eb = exp_imag(b * glam::DVec3::X);
    let p2 = qmul(p1, ea);
    let p3 = qmul(eb, p2);
    let p4 = qmul(eb, p1);
    SphericalContour::from_corners(&[p1, p2, p3, p4])
}

/// Lawson's ξ₂,₂ fundamental quadrilateral: P1 = 1 → Q1 = j → P2 = e^{iπ/3} → Q2 = j·e^{iπ/3},
/// P's on the great circle C1 = {z₂ = 0}, Q's on C2 = {z₁ = 0}; all arcs π/2, all angles π/3.
pub fn lawson_quadrilateral() -> Result<SphericalContour> {
    let e = exp_imag(FRAC_PI_3 * glam::DVec3::X);
    let p1 = super::quaternion::ONE;
    let q1 = from_imag(glam::DVec3::Y);
    let p2 = e;
    let q2 = qmul(q1, e);
    SphericalContour::from_corners(&[p1, q1, p2, q2])
}
