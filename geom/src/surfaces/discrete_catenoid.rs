//! The explicit discrete minimal catenoid C(θ, δ, r, z₀) of Polthier–Rossman (thesis Thm 107) and
//! its variant C₁(θ, z₀) with vertices on x = cosh z (Cor. 109).
//!
//! θ = 2π/k, meridian vertices (x_j, 0, z_j) with z_j = z₀ + jδ and x_j = r·cosh(a z_j / r), where
//! a = (r/δ)·arccosh(1 + δ²/(r²(1 + cos θ))); ring j is rotated copies (x_j cos iθ, x_j sin iθ, z_j).
//! Each planar isosceles trapezoid is cut by one diagonal (Remark 146: either diagonal keeps the
//! surface minimal). Lemma 105 requires 2 x_n x_{n−1} > δ̂² with δ̂² = δ²/(1 + cos θ) for every pair
//! of consecutive rings; parameters violating it are rejected.

use std::f64::consts::TAU;

use glam::DVec3;

use crate::error::{require_at_least, require_positive, GeomError, Result};
use crate::mesh::Surface;

/// Parameters of Thm 107's catenoid portion with `rings` horizontal vertex rings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DiscreteCatenoidParams {
    /// Number of meridians k ≥ 3 (dihedral angle θ = 2π/k).
    pub meridians: usize,
    /// Constant vertical spacing δ > 0 of the rings.
    pub delta: f64,
    /// Waist radius r > 0 of the interpolated cosh curve.
    pub waist: f64,
    /// Height z₀ of the lowest ring.
    pub z0: f64,
    /// Number of rings ≥ 2 (rings − 2 interior rings).
    pub rings: usize,
}

impl DiscreteCatenoidParams {
    /// The portion symmetric about z = 0 with boundary rings at z = ±`height` and `rings` rings:
    /// δ = 2·height/(rings − 1), z₀ = −height.
    pub fn symmetric(meridians: usize, rings: usize, height: f64, waist: f64) -> Result<Self> {
        require_at_least("rings", rings, 2)?;
        require_positive("height", height)?;
        Ok(DiscreteCatenoidParams { meridians, delta: 2.0 * height / (rings - 1) as f64, waist, z0: -height, rings })
    }

    /// Cor. 109's C₁(θ, z₀): r = 1 and δ chosen so that a = 1, i.e. the positive root of
    /// (1 + cos θ)(cosh δ − 1) = δ², so the vertices lie on the smooth catenoid x = cosh z.
    pub fn on_unit_catenoid(meridians: usize, rings: usize, z0: f64) -> Result<Self> {
        require_at_least("meridians", meridians, 3)?;
        let delta = unit_catenoid_spacing(TAU / meridians as f64)?;
        Ok(DiscreteCatenoidParams { meridians, delta, waist: 1.0, z0, rings })
    }

    /// Dihedral angle θ = 2π/k.
    pub fn theta(&self) -> f64 {
        TAU / self.meridians as f64
    }

    /// The meridian's z-scale a = (r/δ) arccosh(1 + δ²/(r²(1 + cos θ))) (Thm 107 item 2).
    pub fn a(&self) -> f64 {
        let r = self.waist;
        r / self.delta * (1.0 + self.delta * self.delta / (r * r * (1.0 + self.theta().cos()))).acosh()
    }

    /// Ring heights z_j and radii x_j = r cosh(a z_j / r).
    pub fn meridian(&self) -> Vec<(f64, f64)> {
        let (r, a) = (self.waist, self.a());
        (0..self.rings)
            .map(|j| {
                let z = self.z0 + j as f64 * self.delta;
                (r * (a * z / r).cosh(), z)
            })
            .collect()
    }

    /// Checks k ≥ 3, δ, r > 0, finite z₀, rings ≥ 2 and Lemma 105's 2 x_n x_{n−1} > δ̂².
    pub fn validate(&self) -> Result<()> {
        require_at_least("meridians", self.meridians, 3)?;
        require_positive("delta", self.delta)?;
        require_positive("waist", self.waist)?;
        require_at_least("rings", self.rings, 2)?;
        if !self.z0.is_finite() {
            return Err(GeomError::InvalidParameter {
                name: "z0",
                value: self.z0.to_string(),
                reason: "must be finite".into(),
            });
        }
        let delta_hat_sq = self.delta * self.delta / (1.0 + self.theta().cos());
        for (n, pair) in self.meridian().windows(2).enumerate() {
            let lhs = 2.0 * pair[0].0 * pair[1].0;
            if lhs.partial_cmp(&delta_hat_sq) != Some(std::cmp::Ordering::Greater) || !lhs.is_finite() {
                return Err(GeomError::InvalidParameter {
                    name: "delta",
                    value: self.delta.to_string(),
                    reason: format!(
                        "Lemma 105 requires 2·x_n·x_(n-1) > δ²/(1+cos θ) for consecutive rings, but rings {n} and {} \
                         give {lhs} ≤ {delta_hat_sq}",
                        n + 1
                    ),
                });
            }
        }
        Ok(())
    }
}

/// The positive root δ of (1 + cos θ)(cosh δ − 1) = δ² (Cor. 109), by bisection on
/// g(δ) = (1 + cos θ)(cosh δ − 1) − δ², which is negative near 0⁺ and positive for large δ.
pub fn unit_catenoid_spacing(theta: f64) -> Result<f64> {
    require_positive("theta", theta)?;
    let c = 1.0 + theta.cos();
    if theta >= std::f64::consts::PI {
        return Err(GeomError::InvalidParameter {
            name: "theta",
            value: theta.to_string(),
            reason: "must be < π (k ≥ 3 meridians)".into(),
        });
    }
    let g = |d: f64| c * (d.cosh() - 1.0) - d * d;
    let (mut lo, mut hi) = (1e-3 * theta.min(1.0), 1.0);
    while g(hi) <= 0.0 {
        hi *= 2.0;
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if g(mid) > 0.0 {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    Ok(0.5 * (lo + hi))
}

/// The discrete minimal catenoid portion of Thm 107: vertex (i, j) (meridian i, ring j) has index
/// j·k + i; quad (i,j),(i+1,j),(i+1,j+1),(i,j+1) is cut along its (i,j)–(i+1,j+1) diagonal.
/// Faces are oriented so that the normal points away from the axis.
pub fn discrete_catenoid(params: &DiscreteCatenoidParams) -> Result<Surface> {
    params.validate()?;
    catenoid_from_meridian(params.meridians, &params.meridian())
}

/// The catenoid grown ring by ring from two initial rings (x₀, z₀), (x₁, z₁) with z₁ > z₀ by the
/// recursion of eq. 4.17, x_{n+1} = ((x_{n−1} + 2x_n)δ̂² + 2x_n³)/(2x_n x_{n−1} − δ̂²),
/// z_{n+1} = z_n + δ. Lemma 105: a minimal star exists iff 2 x_n x_{n−1} > δ̂² (checked for every
/// step; by the proof of Thm 107 it propagates from the first pair).
pub fn discrete_catenoid_from_rings(
    meridians: usize,
    first: (f64, f64),
    second: (f64, f64),
    rings: usize,
) -> Result<Surface> {
    require_at_least("meridians", meridians, 3)?;
    require_at_least("rings", rings, 2)?;
    require_positive("x0", first.0)?;
    require_positive("x1", second.0)?;
    let delta = second.1 - first.1;
    require_positive("z1 - z0", delta)?;
    let delta_hat_sq = delta * delta / (1.0 + (TAU / meridians as f64).cos());
    let mut meridian = vec![first, second];
    while meridian.len() < rings {
        let (xp, _) = meridian[meridian.len() - 2];
        let (xn, zn) = meridian[meridian.len() - 1];
        let denominator = 2.0 * xn * xp - delta_hat_sq;
        if denominator.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
            return Err(GeomError::InvalidParameter {
                name: "x0",
                value: first.0.to_string(),
                reason: format!(
                    "Lemma 105 requires 2·x_n·x_(n-1) > δ²/(1+cos θ) for consecutive rings, but ring {} gives \
                     2·{xn}·{xp} ≤ {delta_hat_sq}",
                    meridian.len() - 1
                ),
            });
        }
        meridian.push((((xp + 2.0 * xn) * delta_hat_sq + 2.0 * xn * xn * xn) / denominator, zn + delta));
    }
    meridian.truncate(rings);
    catenoid_from_meridian(meridians, &meridian)
}

/// Rotates the meridian polygon (x_j, 0, z_j) by multiples of 2π/k and triangulates the trapezoids.
fn catenoid_from_meridian(k: usize, meridian: &[(f64, f64)]) -> Result<Surface> {
    let theta = TAU / k as f64;
    let positions: Vec<DVec3> = meridian
        .iter()
        .flat_map(|&(x, z)| {
            (0..k).map(move |i| DVec3::new(x * (i as f64 * theta).cos(), x * (i as f64 * theta).sin(), z))
        })
        .collect();
    let id = |i: usize, j: usize| j * k + i % k;
    let mut faces = Vec::with_capacity(2 * k * (meridian.len() - 1));
    for j in 0..meridian.len() - 1 {
        for i in 0..k {
            let (a, b, c, d) = (id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
            faces.extend([[a, b, c], [a, c, d]]);
        }
    }
    Surface::new(positions, faces)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::operators::max_relative_area_gradient;

    /// Largest |∇_p area| over interior vertices relative to the local scale Σ_{T∋p} ½|r − q| (the
    /// size of the terms that cancel).
    fn max_relative_gradient(s: &Surface) -> f64 {
        max_relative_area_gradient(&s.mesh, &s.positions)
    }

    /// Thm 107: every interior vertex is critical for area, |∇area| < 1e-12·(local scale), for a
    /// range of (k, δ, r, z₀) including the thesis case, asymmetric portions and coarse meshes.
    #[test]
    fn discrete_catenoids_are_minimal() {
        let cases = [
            DiscreteCatenoidParams::symmetric(14, 11, 1.91, 1.0).unwrap(),
            DiscreteCatenoidParams { meridians: 3, delta: 0.4, waist: 1.0, z0: -0.7, rings: 6 },
            DiscreteCatenoidParams { meridians: 5, delta: 0.9, waist: 2.5, z0: 0.3, rings: 7 },
            DiscreteCatenoidParams { meridians: 40, delta: 0.05, waist: 0.3, z0: -0.6, rings: 30 },
            DiscreteCatenoidParams::on_unit_catenoid(8, 5, -0.2).unwrap(),
        ];
        for p in cases {
            let s = discrete_catenoid(&p).unwrap();
            let rel = max_relative_gradient(&s);
            assert!(rel < 1e-12, "{p:?}: max |∇area|/scale = {rel}");
            assert_eq!(s.mesh.boundary_component_count(), 2);
        }
    }

    /// The thesis case has 9 × 14 = 126 interior vertices (§6.5).
    #[test]
    fn thesis_catenoid_has_126_interior_vertices() {
        let s = discrete_catenoid(&DiscreteCatenoidParams::symmetric(14, 11, 1.91, 1.0).unwrap()).unwrap();
        let interior = (0..s.mesh.vertex_count()).filter(|&v| !s.mesh.is_boundary_vertex(v)).count();
        assert_eq!(interior, 126);
    }

    /// Cor. 109: the spacing makes a = 1 (to rounding) and the vertices lie on x = cosh z; Cor. 110:
    /// a → √(2/(1 + cos θ)) as δ → 0 (difference O(δ²): 1e-6 at δ = 1e-3).
    #[test]
    fn unit_catenoid_and_small_delta_limit() {
        let p = DiscreteCatenoidParams::on_unit_catenoid(10, 5, 0.1).unwrap();
        assert!((p.a() - 1.0).abs() < 1e-12, "a = {}", p.a());
        for (x, z) in p.meridian() {
            assert!((x - z.cosh()).abs() < 1e-12);
        }
        let q = DiscreteCatenoidParams { meridians: 12, delta: 1e-3, waist: 1.0, z0: 0.0, rings: 3 };
        let limit = (2.0 / (1.0 + q.theta().cos())).sqrt();
        assert!((q.a() - limit).abs() < 1e-6);
    }

    /// Lemma 105's condition is enforced by the ring-by-ring construction with a message naming it;
    /// k < 3, δ ≤ 0 and NaN are rejected by the parametric one.
    #[test]
    fn invalid_parameters_are_rejected() {
        // x₀ = x₁ = 0.1, δ = 1, k = 3: 2·0.01 = 0.02 ≤ δ̂² = 1/(1 + cos 120°) = 2.
        let err = discrete_catenoid_from_rings(3, (0.1, 0.0), (0.1, 1.0), 4).unwrap_err();
        assert!(err.to_string().contains("Lemma 105"), "{err}");
        let ok = DiscreteCatenoidParams { meridians: 6, delta: 0.2, waist: 1.0, z0: -0.4, rings: 5 };
        let k2 = DiscreteCatenoidParams { meridians: 2, ..ok };
        assert!(matches!(discrete_catenoid(&k2), Err(GeomError::InvalidParameter { name: "meridians", .. })));
        let d0 = DiscreteCatenoidParams { delta: -1.0, ..ok };
        assert!(matches!(discrete_catenoid(&d0), Err(GeomError::InvalidParameter { name: "delta", .. })));
        let nan = DiscreteCatenoidParams { z0: f64::NAN, ..ok };
        assert!(discrete_catenoid(&nan).is_err());
    }

    /// Thm 107's proof: the recursion 4.17 started from two consecutive cosh-curve rings reproduces
    /// x_j = r cosh(a z_j / r) (relative 1e-12 after 12 steps; the recursion is mildly unstable, so
    /// rounding grows like the solution's growth factor), and the result is minimal.
    #[test]
    fn recursion_reproduces_cosh_meridian() {
        let p = DiscreteCatenoidParams { meridians: 9, delta: 0.3, waist: 0.8, z0: -1.7, rings: 14 };
        let m = p.meridian();
        let s = discrete_catenoid_from_rings(9, m[0], m[1], 14).unwrap();
        for (j, &(x, z)) in m.iter().enumerate() {
            let v = s.positions[9 * j];
            assert!((v.x - x).abs() < 1e-12 * x && (v.z - z).abs() < 1e-12, "ring {j}: {} vs {x}", v.x);
        }
        assert!(max_relative_gradient(&s) < 1e-12);
    }
}
