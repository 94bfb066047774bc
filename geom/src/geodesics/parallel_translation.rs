//! Parallel translation of tangent vectors along polygons (thesis Def. 45, Lemma 46) and the
//! holonomy around closed polygons (Lemma 47).
//!
//! Along a straightest geodesic the normalized angle between the vector and the tangent γ' is
//! constant (Lemma 46): across an edge this is the Euclidean transport of the unfolded face pair,
//! through a vertex the normalized angle to γ' is kept. At a corner of a face point the vector
//! does not move (its chart vector stays), while at a vertex corner its normalized angle to γ'
//! grows by κ_g (eq. 2.11). Around a closed polygon bounding Ω the normalized angle to γ' grows by
//!   α(ℓ) − α(0) = 2πχ(Ω) − Σ_{p ∈ Ω̄} K(p)           (Lemma 47),
//! i.e. the vector turns by Σ K − 2πχ relative to its start.

use std::f64::consts::TAU;

use glam::DVec2;

use super::geodesic_curvature::chart_direction_in;
use super::{Direction, FaceCharts, GeodesicPolygon, GeodesicTrace, SurfacePoint};
use crate::error::Result;

/// Signed angle from `a` to `b` in (−π, π].
pub(crate) fn signed_angle(a: DVec2, b: DVec2) -> f64 {
    a.perp_dot(b).atan2(a.dot(b))
}

/// Parallel translation of a chart vector `w` given at the start of a straightest trace whose
/// start direction (same chart) is `d0`, to the end of the trace (Lemma 46): the end vector keeps
/// its length and its angle to the tangent. Returned in the chart of the trace's end face.
pub fn translate_along_straightest(trace: &GeodesicTrace, d0: DVec2, w: DVec2) -> DVec2 {
    let (_, _, d_end) = trace.end_chart;
    let rel = signed_angle(d0, w);
    w.length() * DVec2::from_angle(rel).rotate(d_end.normalize())
}

/// Result of translating a vector once around a closed geodesic polygon.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Holonomy {
    /// Normalized angle α(0) between the start vector and γ'(0) (from v to γ').
    pub alpha_start: f64,
    /// α(ℓ) after the full loop, continued without reduction mod 2π.
    pub alpha_end: f64,
}

impl Holonomy {
    /// α(ℓ) − α(0) (Lemma 47).
    pub fn defect(&self) -> f64 {
        self.alpha_end - self.alpha_start
    }
}

/// Translates the vector v₀ with normalized angle α(v₀, γ'(0)) = `alpha0` at corner 0 once around
/// the polygon (Def. 45) and returns the normalized angles at start and end. Along sides the vector is carried by Lemma 46, at face
/// corners it stays fixed in its chart (the defect is measured from the chart vectors, not from
/// κ_g), at vertex corners its normalized angle to γ' grows by κ_g (eq. 2.11).
pub fn holonomy(s: &FaceCharts, poly: &GeodesicPolygon, alpha0: f64) -> Result<Holonomy> {
    let n = poly.sides.len();
    // α = normalized angle from the vector to the current tangent; accumulate continuously.
    let mut alpha = alpha0;
    for i in 0..n {
        let side = &poly.sides[i];
        // Along side i: α constant (Lemma 46). At its end, corner i+1 turns the tangent.
        let j = (i + 1) % n;
        let corner = &poly.corners[j];
        match corner.point {
            SurfacePoint::Vertex(_) => alpha += corner.kappa_g,
            _ => {
                // The vector w at the corner in the end chart of side i; it stays fixed while the
                // tangent turns from d_in to d_out. Track α through the chart vectors.
                let (f_in, _, d_in) = side.end_chart;
                let w = DVec2::from_angle(-alpha).rotate(d_in);
                let Direction::Face { face: f_out, dir: d_out } = poly.side_starts[j].direction else { unreachable!() };
                let w_out = chart_direction_in(s, f_in, w, f_out)?;
                let d_in_out = chart_direction_in(s, f_in, d_in, f_out)?;
                // Turning of the tangent, taken in (−π, π) (a corner never turns by ±π exactly).
                let turn = signed_angle(d_in_out, d_out);
                let new_alpha = signed_angle(w_out, d_out);
                // Continue α without jumps of 2π: α_new ≡ new_alpha (mod 2π), α_new ≈ α + turn.
                let target = alpha + turn;
                alpha = new_alpha + TAU * ((target - new_alpha) / TAU).round();
            }
        }
    }
    Ok(Holonomy { alpha_start: alpha0, alpha_end: alpha })
}
