//! Intrinsic ODE integrators on polyhedral surfaces: the geodesic Euler method (thesis Alg. 48)
//! and the 4th-order geodesic Runge–Kutta method (Alg. 49).
//!
//! Euler:  y_{i+1} = δ(h, y_i, v(y_i)), where δ(t, p, v) is the straightest geodesic through p
//! with initial velocity v evaluated at t (arclength t·|v|).
//! Runge–Kutta: y_{i+1} = δ(h, y_i, v_i) with
//!   v¹ = v(y_i),  v² = π_{δ₁} v(δ₁(h/2)),  v³ = π_{δ₂} v(δ₂(h/2)),  v⁴ = π_{δ₃} v(δ₃(h)),
//!   v_i = (v¹ + 2v² + 2v³ + v⁴)/6,
//! where δ_j = δ(·, y_i, v^j) and π_δ is parallel translation back along δ to δ(0) (Lemma 46:
//! keep the length and the angle to the geodesic's tangent).
//!
//! Observed orders (tests and `experiments/geodesics.toml`): Euler 1; Runge–Kutta 4.0 in the
//! plane and ≈ 3.8–3.9 on the sphere near the pole, but ≈ 3 at latitude 30°. Translating the
//! stage vectors back by parallel translation instead of by the inverse differential of the
//! exponential map costs a relative O(K r²) per stage (Jacobi fields: sin(√K r)/(√K r) − 1), which
//! is O(h³) in the stages and limits the global order to 3 on curved surfaces once that term
//! dominates the classical O(h⁴) term. The thesis states the method without an order claim.

use glam::{DVec2, DVec3};

use super::parallel_translation::signed_angle;
use super::straightest_geodesic::{trace, TraceOptions};
use super::{Direction, FaceCharts, StopReason, SurfacePoint, TangentVector};
use crate::error::{require_positive, GeomError, Result};
use crate::mesh::FaceId;

/// A polyhedral tangent vector field: the field vector at a chart point of a face, in that chart.
pub trait TangentField {
    /// v(p) for the point `p` of the chart of `face`.
    fn at(&self, s: &FaceCharts, face: FaceId, p: DVec2) -> DVec2;
}

/// An ambient vector field X: ℝ³ → ℝ³ made polyhedral by evaluating it at the surface point and
/// projecting it onto the face plane (the preprocessing step mentioned after Alg. 48).
pub struct ProjectedField<F: Fn(DVec3) -> DVec3>(pub F);

impl<F: Fn(DVec3) -> DVec3> TangentField for ProjectedField<F> {
    fn at(&self, s: &FaceCharts, face: FaceId, p: DVec2) -> DVec2 {
        let x = s.ambient(face, p);
        super::straightest_geodesic::ambient_to_chart(s, face, (self.0)(x))
    }
}

/// A point of an integral curve: face and chart point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IntegratorStep {
    /// Face containing the point.
    pub face: FaceId,
    /// Chart coordinates.
    pub p: DVec2,
}

impl IntegratorStep {
    /// From a surface point.
    pub fn from_point(s: &FaceCharts, point: SurfacePoint) -> IntegratorStep {
        let (face, p) = point.in_some_face(s);
        IntegratorStep { face, p }
    }
    /// In ℝ³.
    pub fn ambient(&self, s: &FaceCharts) -> DVec3 {
        s.ambient(self.face, self.p)
    }
}

/// δ(t, y, v): follows the straightest geodesic from y with velocity v (a chart vector of y's
/// face) for parameter t; returns the end point, the unit tangents at start and end and the end
/// face's chart.
fn shoot(s: &FaceCharts, y: IntegratorStep, v: DVec2, t: f64) -> Result<(IntegratorStep, DVec2, DVec2)> {
    let speed = v.length();
    if speed == 0.0 || t == 0.0 {
        return Ok((y, DVec2::X, DVec2::X));
    }
    let start = TangentVector {
        point: SurfacePoint::from_chart(s, y.face, y.p),
        direction: Direction::Face { face: y.face, dir: v / speed },
    };
    let opts = TraceOptions { record: false, ..TraceOptions::default() };
    let tr = trace(s, &start, t * speed, &opts)?;
    if tr.stop != StopReason::LengthReached {
        return Err(GeomError::NotConverged {
            method: "geodesic integrator",
            detail: format!("the integral curve left the surface ({:?})", tr.stop),
        });
    }
    let (face, p, d) = tr.end_chart;
    Ok((IntegratorStep { face, p }, v / speed, d))
}

/// One geodesic Euler step (Alg. 48, eq. 2.12).
pub fn geodesic_euler_step(
    s: &FaceCharts,
    field: &impl TangentField,
    y: IntegratorStep,
    h: f64,
) -> Result<IntegratorStep> {
    let v = field.at(s, y.face, y.p);
    Ok(shoot(s, y, v, h)?.0)
}

/// π_δ v(δ(t)): the field at the end of δ(·, y, v) translated back to y (Lemma 46).
fn translated_back(s: &FaceCharts, field: &impl TangentField, y: IntegratorStep, v: DVec2, t: f64) -> Result<DVec2> {
    let (end, d0, d1) = shoot(s, y, v, t)?;
    let w = field.at(s, end.face, end.p);
    Ok(w.length() * DVec2::from_angle(signed_angle(d1, w)).rotate(d0))
}

/// The velocity v_i = (v¹ + 2v² + 2v³ + v⁴)/6 of one geodesic Runge–Kutta step from y (eqs.
/// 2.15–2.16), a chart vector of y's face: the step is the straightest geodesic δ(h, y, v_i).
pub fn geodesic_runge_kutta_velocity(
    s: &FaceCharts,
    field: &impl TangentField,
    y: IntegratorStep,
    h: f64,
) -> Result<DVec2> {
    let v1 = field.at(s, y.face, y.p);
    let v2 = translated_back(s, field, y, v1, 0.5 * h)?;
    let v3 = translated_back(s, field, y, v2, 0.5 * h)?;
    let v4 = translated_back(s, field, y, v3, h)?;
    Ok((v1 + 2.0 * v2 + 2.0 * v3 + v4) / 6.0)
}

/// One geodesic Runge–Kutta step (Alg. 49, eqs. 2.14–2.16).
pub fn geodesic_runge_kutta_step(
    s: &FaceCharts,
    field: &impl TangentField,
    y: IntegratorStep,
    h: f64,
) -> Result<IntegratorStep> {
    let v = geodesic_runge_kutta_velocity(s, field, y, h)?;
    Ok(shoot(s, y, v, h)?.0)
}

fn integrate(
    s: &FaceCharts,
    y0: IntegratorStep,
    h: f64,
    steps: usize,
    mut step: impl FnMut(IntegratorStep) -> Result<IntegratorStep>,
) -> Result<Vec<IntegratorStep>> {
    require_positive("step_size", h)?;
    let _ = s;
    let mut out = Vec::with_capacity(steps + 1);
    out.push(y0);
    let mut y = y0;
    for _ in 0..steps {
        y = step(y)?;
        out.push(y);
    }
    Ok(out)
}

/// `steps` geodesic Euler steps of size h from y₀; returns all points y₀ … y_steps.
pub fn geodesic_euler(
    s: &FaceCharts,
    field: &impl TangentField,
    y0: IntegratorStep,
    h: f64,
    steps: usize,
) -> Result<Vec<IntegratorStep>> {
    integrate(s, y0, h, steps, |y| geodesic_euler_step(s, field, y, h))
}

/// `steps` geodesic Runge–Kutta steps of size h from y₀; returns all points.
pub fn geodesic_runge_kutta(
    s: &FaceCharts,
    field: &impl TangentField,
    y0: IntegratorStep,
    h: f64,
    steps: usize,
) -> Result<Vec<IntegratorStep>> {
    integrate(s, y0, h, steps, |y| geodesic_runge_kutta_step(s, field, y, h))
}
