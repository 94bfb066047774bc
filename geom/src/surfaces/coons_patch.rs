//! The bilinearly blended Coons patch of four boundary curves in ℂ, sampled on an (m + 1)² grid:
//! the parameter meshes of the n-noid and Costa portions (§6.5).
//!
//! ```text
//! w(u, v) = (1 − v) b(u) + v t(u) + (1 − u) l(v) + u r(v)
//!         − [(1 − u)(1 − v) b(0) + u(1 − v) b(1) + (1 − u) v t(0) + u v t(1)],
//! ```
//!
//! with b(0) = l(0), b(1) = r(0), t(0) = l(1), t(1) = r(1). Nodes on the sides take the curve
//! values exactly (the blend reproduces them only up to rounding), so meshes sharing a side, or
//! mirrored across it, meet node for node.

use nalgebra::Complex;

type C = Complex<f64>;

/// The (m + 1)² nodes, row-major in (v, u): bottom b(u) (v = 0), right r(v) (u = 1), top t(u)
/// (v = 1), left l(v) (u = 0).
pub(crate) fn coons_grid(
    m: usize,
    bottom: impl Fn(f64) -> C,
    right: impl Fn(f64) -> C,
    top: impl Fn(f64) -> C,
    left: impl Fn(f64) -> C,
) -> Vec<C> {
    coons_grid_graded(m, [&|u| u, &|v| v], bottom, right, top, left)
}

/// [`coons_grid`] at the parameters (γ_u(i/m), γ_v(j/m)) of increasing maps γ of [0, 1] onto
/// itself (γ(0) = 0 and γ(1) = 1 exactly): a grid graded towards sides of the patch.
pub(crate) fn coons_grid_graded(
    m: usize,
    grading: [&dyn Fn(f64) -> f64; 2],
    bottom: impl Fn(f64) -> C,
    right: impl Fn(f64) -> C,
    top: impl Fn(f64) -> C,
    left: impl Fn(f64) -> C,
) -> Vec<C> {
    let (p00, p10, p01, p11) = (bottom(0.0), bottom(1.0), top(0.0), top(1.0));
    let mut points = Vec::with_capacity((m + 1) * (m + 1));
    for j in 0..=m {
        for i in 0..=m {
            let (u, v) = (grading[0](i as f64 / m as f64), grading[1](j as f64 / m as f64));
            let w = match (i, j) {
                (_, 0) => bottom(u),
                (_, _) if j == m => top(u),
                (0, _) => left(v),
                (_, _) if i == m => right(v),
                _ => {
                    (1.0 - v) * bottom(u) + v * top(u) + (1.0 - u) * left(v) + u * right(v)
                        - ((1.0 - u) * (1.0 - v) * p00 + u * (1.0 - v) * p10 + (1.0 - u) * v * p01 + u * v * p11)
                }
            };
            points.push(w);
        }
    }
    points
}
