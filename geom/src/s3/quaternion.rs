//! Quaternion algebra on `DVec4` = x i + y j + z k + w (Hamilton product), the model of S³ in §5.2.

use glam::{DVec3, DVec4};

/// The identity element 1 ∈ S³.
pub(crate) const ONE: DVec4 = DVec4::new(0.0, 0.0, 0.0, 1.0);

/// Hamilton product a·b = (a_w b_w − a⃗·b⃗) + a_w b⃗ + b_w a⃗ + a⃗ × b⃗.
pub(crate) fn qmul(a: DVec4, b: DVec4) -> DVec4 {
    let (av, bv) = (a.truncate(), b.truncate());
    (a.w * bv + b.w * av + av.cross(bv)).extend(a.w * b.w - av.dot(bv))
}

/// Conjugate q̄ = w − q⃗; the inverse of a unit quaternion.
pub(crate) fn qconj(q: DVec4) -> DVec4 {
    DVec4::new(-q.x, -q.y, -q.z, q.w)
}

/// Imaginary part Im q ∈ ℝ³ (the identification T_1 S³ ≅ Im ℍ ≅ ℝ³ of Lemma 117).
pub(crate) fn im(q: DVec4) -> DVec3 {
    q.truncate()
}

/// The purely imaginary quaternion with imaginary part `v`.
pub(crate) fn from_imag(v: DVec3) -> DVec4 {
    v.extend(0.0)
}

/// Exponential map of the Lie algebra: exp(v) = cos|v| + (v/|v|) sin|v|, a unit quaternion.
pub(crate) fn exp_imag(v: DVec3) -> DVec4 {
    let theta = v.length();
    if theta < 1e-300 {
        return ONE;
    }
    // sin(θ)/θ evaluated directly; θ is never tiny enough here for cancellation to matter.
    (v * (theta.sin() / theta)).extend(theta.cos())
}
