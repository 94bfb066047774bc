//! Geodesic polygons in S³ from Lie-algebra directions and lengths, and the closing solve of the
//! O,C-TO pentagon (thesis §5.5–5.6, Remark 115, Fig. 5.8–5.9).
//!
//! Arc k is γ_k(s) = p_k·exp(s v_k), p_{k+1} = γ_k(l_k). The left-translated tangent is v_k all
//! along the arc, so the interior angle at the corner between arcs k and k+1 is π − ∠(v_k, v_{k+1})
//! (left multiplication is an isometry of ℝ⁴). The contour closes iff ∏_k exp(l_k v_k) = 1.
//!
//! The O,C-TO pentagon (derived here; the thesis defers its data to its reference [86]): the
//! fundamental patch lies in the 1/48 orthoscheme of the cube [−1,1]³ with corners O = 0 (cube
//! centre), F = (0,−1,0), E = (0,−1,−1), V = (1,−1,−1); its five arcs lie in the mirror planes
//! a1: x = 0, a2: y = −1 (handle top), a3: x + z = 0, a4: y = −1 (outer arc), a5: y = z. By
//! Remark 115 the contour angles are the dihedral angles of adjacent planes (π/2 except π/4 at
//! (a4,a5)), and since the conjugate of an arc with left-translated velocity v is a symmetry line
//! in a plane with normal v (Thm 141), the Lie direction of arc k is the normal d_k of its mirror
//! plane, up to one sign σ = ±1 for the whole contour (the two sides of the CMC family, Fig. 5.11).
//! Gauss–Bonnet: a geodesic pentagon with these angles has ∫K = −3π/4, and 48 copies give
//! −36π = 4π(1 − g), genus 10. With l1 and the handle ratio t = l2/l1 fixed, closing is 3 real
//! equations in (l3, l4, l5), solved by Newton from the Euclidean-limit polygon
//! (√2 l1, (1 − t) l1, √2 l1).

use std::f64::consts::{FRAC_1_SQRT_2, PI};

use glam::{DMat3, DVec3, DVec4};

use super::great_circle::GreatCircleArc;
use super::quaternion::{exp_imag, from_imag, im, qmul, ONE};
use crate::error::{require_positive, GeomError, Result};

/// A closed (or to-be-closed) chain of great-circle arcs.
#[derive(Debug, Clone, PartialEq)]
pub struct SphericalContour {
    /// Arcs in order; arc k starts where arc k−1 ends.
    pub arcs: Vec<GreatCircleArc>,
}

impl SphericalContour {
    /// Chains arcs from `start` with the given unit Lie directions and lengths.
    pub fn from_lie_directions(start: DVec4, directions: &[DVec3], lengths: &[f64]) -> Result<Self> {
        if directions.len() != lengths.len() || directions.len() < 3 {
            return Err(GeomError::InvalidParameter {
                name: "directions",
                value: directions.len().to_string(),
                reason: format!("need ≥ 3 directions and as many lengths (got {} lengths)", lengths.len()),
            });
        }
        let mut arcs = Vec::with_capacity(directions.len());
        let mut p = start;
        for (k, (&v, &l)) in directions.iter().zip(lengths).enumerate() {
            if !(l.is_finite() && l > 0.0 && l < PI) {
                return Err(GeomError::InvalidParameter {
                    name: "arc length",
                    value: format!("l{} = {l}", k + 1),
                    reason: "every arc length must lie in (0, π)".into(),
                });
            }
            if (v.length() - 1.0).abs() > 1e-12 {
                return Err(GeomError::InvalidParameter {
                    name: "direction",
                    value: format!("v{} = {v}", k + 1),
                    reason: "Lie directions must be unit imaginary quaternions".into(),
                });
            }
            let arc = GreatCircleArc { start: p, direction: v, length: l };
            p = arc.end();
            arcs.push(arc);
        }
        Ok(SphericalContour { arcs })
    }

    /// Chains arcs through the given corners (consecutive corners joined by the shorter great
    /// arc; the last corner joins the first).
    pub fn from_corners(corners: &[DVec4]) -> Result<Self> {
        let n = corners.len();
        let mut arcs = Vec::with_capacity(n);
        for k in 0..n {
            let (p, q) = (corners[k], corners[(k + 1) % n]);
            let rel = qmul(super::qconj(p), q); // p⁻¹q = cos l + v sin l
            let s = im(rel);
            let length = s.length().atan2(rel.w);
            if !(length > 1e-14 && length < PI - 1e-12) {
                return Err(GeomError::InvalidParameter {
                    name: "corners",
                    value: format!("corner {k} → {}", (k + 1) % n),
                    reason: format!("consecutive corners must be distinct and not antipodal (distance {length})"),
                });
            }
            arcs.push(GreatCircleArc { start: p, direction: s.normalize(), length });
        }
        Ok(SphericalContour { arcs })
    }

    /// Corner k = start of arc k.
    pub fn corners(&self) -> Vec<DVec4> {
        self.arcs.iter().map(|a| a.start).collect()
    }

    /// Interior angle at corner k (between arc k−1 arriving and arc k leaving): π − ∠(v_{k−1}, v_k).
    pub fn corner_angles(&self) -> Vec<f64> {
        let n = self.arcs.len();
        (0..n).map(|k| PI - self.arcs[(k + n - 1) % n].direction.angle_between(self.arcs[k].direction)).collect()
    }

    /// max over k of |end(arc k) − start(arc k+1)| (ℝ⁴ norm); zero for an exactly closed contour.
    pub fn closing_residual(&self) -> f64 {
        let n = self.arcs.len();
        (0..n).map(|k| (self.arcs[k].end() - self.arcs[(k + 1) % n].start).length()).fold(0.0, f64::max)
    }

    /// Total length Σ l_k.
    pub fn lengths(&self) -> Vec<f64> {
        self.arcs.iter().map(|a| a.length).collect()
    }
}

/// Interior angles of the O,C-TO pentagon at corners 1..5 (corner k starts arc k): (a5,a1) π/2,
/// (a1,a2) π/2, (a2,a3) π/2, (a3,a4) π/2, (a4,a5) π/4 (Remark 115: the dihedral angles of the mirror planes).
pub const OCTO_ANGLES: [f64; 5] = [PI / 2.0, PI / 2.0, PI / 2.0, PI / 2.0, PI / 4.0];

/// Side of the CMC family (Fig. 5.11): the Lie directions are v_k = σ d_k with σ = +1 or −1.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Branch {
    /// σ = +1.
    Plus,
    /// σ = −1.
    Minus,
}

impl Branch {
    /// The sign σ.
    pub fn sign(self) -> f64 {
        match self {
            Branch::Plus => 1.0,
            Branch::Minus => -1.0,
        }
    }
}

/// The mirror normals d1 = i, d2 = j, d3 = −(i+k)/√2, d4 = j, d5 = (−j+k)/√2 of the planes
/// x = 0, y = −1, x + z = 0, y = −1, y = z times σ (see the module doc).
pub fn octo_directions(branch: Branch) -> [DVec3; 5] {
    let s = branch.sign();
    [
        DVec3::X,
        DVec3::Y,
        DVec3::new(-FRAC_1_SQRT_2, 0.0, -FRAC_1_SQRT_2),
        DVec3::Y,
        DVec3::new(0.0, -FRAC_1_SQRT_2, FRAC_1_SQRT_2),
    ]
    .map(|d| s * d)
}

/// Product ∏_k exp(l_k v_k) and the Jacobian of its imaginary part with respect to l3, l4, l5:
/// ∂/∂l_k ∏ = p_{k+1}·v_k·B_k with p_{k+1} the prefix product through k and B_k the suffix after k.
fn holonomy_and_jacobian(dirs: &[DVec3; 5], l: &[f64; 5]) -> (DVec4, DMat3) {
    let factors: Vec<DVec4> = (0..5).map(|k| exp_imag(l[k] * dirs[k])).collect();
    let mut prefix = [ONE; 6];
    for k in 0..5 {
        prefix[k + 1] = qmul(prefix[k], factors[k]);
    }
    let mut suffix = [ONE; 6];
    for k in (0..5).rev() {
        suffix[k] = qmul(factors[k], suffix[k + 1]);
    }
    let col = |k: usize| im(qmul(qmul(prefix[k + 1], from_imag(dirs[k])), suffix[k + 1]));
    (prefix[5], DMat3::from_cols(col(2), col(3), col(4)))
}

/// Newton solve for (l3, l4, l5) closing the O,C-TO pentagon at given l1 and l2 = t·l1 from the
/// guess `x`; returns the lengths and the iteration count. Residual: |∏ exp(l_k v_k) − 1|.
fn newton_close(dirs: &[DVec3; 5], l1: f64, l2: f64, mut x: DVec3) -> Result<([f64; 5], usize)> {
    const TOL: f64 = 2e-16; // ≈ one ulp of 1: the holonomy is then 1 to rounding
    for it in 0..40 {
        let l = [l1, l2, x.x, x.y, x.z];
        let (q, jac) = holonomy_and_jacobian(dirs, &l);
        let residual = (q - ONE).length();
        if residual <= TOL || (it > 0 && residual < 1e-15 && q.w > 0.0) {
            return Ok((l, it));
        }
        let det = jac.determinant();
        if !(det.abs() > 1e-14) {
            return Err(GeomError::NotConverged {
                method: "contour closing Newton",
                detail: format!("singular Jacobian (det = {det:e}) at l = {l:?}"),
            });
        }
        x -= jac.inverse() * im(q);
    }
    Err(GeomError::NotConverged {
        method: "contour closing Newton",
        detail: format!("no convergence in 40 iterations for l1 = {l1}, l2 = {l2} (last guess {x})"),
    })
}

/// The closed O,C-TO contour with l1 given, l2 = t·l1, and (l3, l4, l5) from the closing condition
/// ∏ exp(l_k σ d_k) = 1, solved by Newton with continuation in l1 from the Euclidean polygon
/// (√2 l1, (1−t) l1, √2 l1) so the solution stays on the branch connected to it.
///
/// Errors: non-positive or non-finite l1, t ∉ (0, 1), non-convergence, a solution with a
/// length outside (0, π), a continuation step whose lengths jump by more than 25 % (a jump to
/// another solution), or a closing residual ≥ 1e-14.
pub fn close_octo_contour(l1: f64, t: f64, branch: Branch) -> Result<SphericalContour> {
    require_positive("l1", l1)?;
    if !(t.is_finite() && t > 0.0 && t < 1.0) {
        return Err(GeomError::InvalidParameter {
            name: "t",
            value: t.to_string(),
            reason: "the handle ratio t = l2/l1 must lie in (0, 1) (l4 = (1−t)·l1 in the Euclidean limit)".into(),
        });
    }
    let dirs = octo_directions(branch);
    let steps = (l1 / 0.05).ceil().max(1.0) as usize;
    let euclidean = DVec3::new(2f64.sqrt(), 1.0 - t, 2f64.sqrt());
    let mut previous: Option<(f64, DVec3)> = None;
    let mut lengths = [0.0; 5];
    for s in 1..=steps {
        let l1s = l1 * s as f64 / steps as f64;
        let predicted = match previous {
            None => euclidean * l1s,
            Some((l1p, xp)) => xp * (l1s / l1p),
        };
        let (l, _) = newton_close(&dirs, l1s, t * l1s, predicted)?;
        let new = DVec3::new(l[2], l[3], l[4]);
        if (new - predicted).length() > 0.25 * predicted.length() {
            return Err(GeomError::InvalidParameter {
                name: "l1",
                value: l1.to_string(),
                reason: format!(
                    "the closing solution jumped to another branch at l1 = {l1s} (lengths {:?}, predicted {predicted})",
                    &l[2..]
                ),
            });
        }
        if l.iter().any(|&v| !(v > 0.0 && v < PI)) {
            return Err(GeomError::InvalidParameter {
                name: "l1",
                value: l1.to_string(),
                reason: format!("the closed contour has an arc length outside (0, π): {l:?} (t = {t})"),
            });
        }
        previous = Some((l1s, new));
        lengths = l;
    }
    let contour = SphericalContour::from_lie_directions(ONE, &dirs, &lengths)?;
    let residual = contour.closing_residual();
    if !(residual < 1e-14) {
        return Err(GeomError::NotConverged {
            method: "contour closing Newton",
            detail: format!("closing residual {residual:e} ≥ 1e-14 for l1 = {l1}, t = {t}"),
        });
    }
    Ok(contour)
}
