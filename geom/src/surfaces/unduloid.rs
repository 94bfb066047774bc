//! The smooth unduloid (Delaunay surface) with neck radius n and bulge radius B, 0 < n ≤ B, in
//! closed form in its conformal meridian parameter t, and its sampling on a rotational grid (the
//! smooth references of the discrete Delaunay surfaces of thesis §5.1, Fig. 5.2).
//!
//! **Derivation.** Meridian (r(s), z(s)) by arc length, unit tangent (cos β, sin β), outward
//! normal (sin β, −cos β) rotated about the z-axis. The principal curvatures are κ_m = β′
//! (meridian) and κ_p = sin β / r (parallels), and constant geometric mean curvature
//! H_g = ½(κ_m + κ_p) gives the first integral
//!
//! ```text
//! (r sin β)′ = cos β sin β + r cos β β′ = 2H_g r r′ = (H_g r²)′   ⇒   r sin β − H_g r² = c.
//! ```
//!
//! At the neck and at the bulge the meridian is vertical (sin β = 1), so n and B are the roots
//! of H_g r² − r + c: H_g = 1/(n + B), c = nB/(n + B). In the conformal parameter t (dt = ds/r,
//! metric r²(dt² + dθ²)) we have r_t = r cos β and z_t = r sin β = H_g r² + c, hence with ρ = r²
//!
//! ```text
//! ρ_t² = 4ρ(ρ − (H_g ρ + c)²) = 4H_g² ρ (ρ − n²)(B² − ρ)
//! ```
//!
//! (the quadratic (H_g ρ + c)² − ρ vanishes at ρ = n², B²). Its solution with ρ(0) = B² is
//! ρ = B² dn²(ωt, k) with k² = 1 − n²/B² and ω = H_g B = B/(n + B): using dn′ = −k² sn cn,
//! ρ − n² = (B² − n²) cn², B² − ρ = (B² − n²) sn², ρ_t² = 4ω²(B² − n²)² sn² cn² dn² equals the
//! right-hand side exactly when ω² = H_g² B². So
//!
//! ```text
//! r(t) = B dn(ωt, k),     z(t) = ∫₀ᵗ (H_g r² + c) = B·E(am ωt, k) + nωt,
//! ```
//!
//! bulge at t = 0, necks at t = ±K/ω, conformal period T = 2K(k)/ω. The squared second
//! fundamental form is |A|² = κ_m² + κ_p² with κ_p = H_g + c/r², κ_m = 2H_g − κ_p = H_g − c/r²:
//! |A|² = 2H_g² + 2c²/r⁴. The cylinder of radius a is n = B = a (k = 0, r ≡ a, z = at, |A|² = 1/a²).
//! Def. 113's constant (∇area = H ∇vol) is H = 2H_g = 2/(n + B).

use std::f64::consts::TAU;

use glam::DVec3;

use super::elliptic::EllipticModulus;
use super::revolution::periodic_grid;
use crate::error::{require_at_least, GeomError, Result};
use crate::mesh::Surface;

/// The unduloid with neck radius n and bulge radius B, bulge at t = 0, axis = z-axis.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Unduloid {
    neck: f64,
    bulge: f64,
    modulus: EllipticModulus,
}

impl Unduloid {
    /// The unduloid of neck radius `neck` and bulge radius `bulge`, 0 < neck ≤ bulge (neck = bulge
    /// is the cylinder). Ratios neck/bulge below 1e-3 (nearly a chain of spheres) are rejected:
    /// the nome of the series approaches 1 there.
    pub fn new(neck: f64, bulge: f64) -> Result<Self> {
        let ok = neck.is_finite() && bulge.is_finite() && neck > 0.0 && neck <= bulge && neck >= 1e-3 * bulge;
        if !ok {
            return Err(GeomError::InvalidParameter {
                name: "neck",
                value: format!("neck {neck}, bulge {bulge}"),
                reason: "need 1e-3·bulge ≤ neck ≤ bulge, both finite and > 0".into(),
            });
        }
        let k = (1.0 - (neck / bulge).powi(2)).max(0.0).sqrt();
        Ok(Unduloid { neck, bulge, modulus: EllipticModulus::new(k) })
    }

    /// Neck radius n.
    pub fn neck(&self) -> f64 {
        self.neck
    }

    /// Bulge radius B.
    pub fn bulge(&self) -> f64 {
        self.bulge
    }

    /// Def. 113's constant H = κ₁ + κ₂ = 2/(n + B) (outward normal).
    pub fn mean_curvature(&self) -> f64 {
        2.0 / (self.neck + self.bulge)
    }

    /// ω = B/(n + B): r(t) = B dn(ωt).
    fn frequency(&self) -> f64 {
        self.bulge / (self.neck + self.bulge)
    }

    /// Conformal period T = 2K(k)/ω (bulge to bulge).
    pub fn period(&self) -> f64 {
        2.0 * self.modulus.k_complete / self.frequency()
    }

    /// Radius r(t) = B dn(ωt, k).
    pub fn radius(&self, t: f64) -> f64 {
        self.bulge * self.modulus.dn(self.frequency() * t)
    }

    /// Height z(t) = B E(am ωt, k) + nωt (z(0) = 0 at the bulge).
    pub fn height(&self, t: f64) -> f64 {
        let w = self.frequency();
        self.bulge * self.modulus.dn_squared_integral(w * t) + self.neck * w * t
    }

    /// |A|² = κ₁² + κ₂² = 2H_g² + 2c²/r⁴ at t (H_g = 1/(n + B), c = nB/(n + B)).
    pub fn squared_second_fundamental_form(&self, t: f64) -> f64 {
        let s = self.neck + self.bulge;
        let c = self.neck * self.bulge / s;
        2.0 / (s * s) + 2.0 * (c / self.radius(t).powi(2)).powi(2)
    }

    /// The portion t ∈ [t0, t1] sampled at (r(t) cos θ, r(t) sin θ, z(t)) on the grid of `sectors`
    /// angles θ = 2πj/k and `rings` equal steps in t (the conformal parameter: square quads when
    /// (t1 − t0)/rings = 2π/k), quads split along (j,ℓ)–(j+1,ℓ+1); outward normals.
    pub fn sample(&self, t0: f64, t1: f64, sectors: usize, rings: usize) -> Result<Surface> {
        if !(t0.is_finite() && t1.is_finite() && t1 > t0) {
            return Err(GeomError::InvalidParameter {
                name: "interval",
                value: format!("[{t0}, {t1}]"),
                reason: "must be finite with t0 < t1".into(),
            });
        }
        require_at_least("sectors", sectors, 3)?;
        require_at_least("rings", rings, 1)?;
        periodic_grid(sectors, rings, false, |u, v| {
            let t = t0 + (t1 - t0) * v;
            let r = self.radius(t);
            DVec3::new(r * (TAU * u).cos(), r * (TAU * u).sin(), self.height(t))
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::minimal::CmcFit;

    /// The closed form solves the Delaunay equations: by central differences (step 1e-4, error
    /// ~1e-8) r_t² + (z_t)² = r² (t is conformal: |X_t| = |X_θ| = r), z_t = H_g r² + c (first
    /// integral) and 2H_g = κ_m + κ_p with κ_p = z_t/r² … computed from the curve itself:
    /// κ_m = (r_t z_tt − z_t r_tt)/|X_t|³ (the curvature of the meridian), κ_p = z_t/(r |X_t|).
    #[test]
    fn closed_form_meridian_has_constant_mean_curvature() {
        for &(n, b) in &[(0.3, 1.0), (0.8, 1.2), (1.0, 1.0)] {
            let u = Unduloid::new(n, b).unwrap();
            let hg = 1.0 / (n + b);
            let h = 1e-4;
            for i in 0..16 {
                let t = -3.0 + 0.43 * i as f64;
                let (r, z) = (u.radius(t), u.height(t));
                let rt = (u.radius(t + h) - u.radius(t - h)) / (2.0 * h);
                let zt = (u.height(t + h) - u.height(t - h)) / (2.0 * h);
                let rtt = (u.radius(t + h) - 2.0 * r + u.radius(t - h)) / (h * h);
                let ztt = (u.height(t + h) - 2.0 * z + u.height(t - h)) / (h * h);
                let speed = (rt * rt + zt * zt).sqrt();
                assert!((speed - r).abs() < 1e-8, "n {n} t {t}: |X_t| {speed} vs r {r}");
                assert!((zt - (hg * r * r + n * b * hg)).abs() < 1e-8, "first integral at t {t}");
                let kappa_m = (rt * ztt - zt * rtt) / speed.powi(3);
                let kappa_p = zt / (r * speed);
                // Second differences of step 1e-4 carry ~1e-8/h² · rounding ≈ 1e-6 error.
                assert!((kappa_m + kappa_p - 2.0 * hg).abs() < 1e-5, "n {n} t {t}: {}", kappa_m + kappa_p);
                let a2 = kappa_m * kappa_m + kappa_p * kappa_p;
                assert!((a2 - u.squared_second_fundamental_form(t)).abs() < 1e-5, "|A|² at t {t}");
            }
            // Neck and bulge: r(0) = B, r(T/2) = n, period T.
            let t = u.period();
            assert!((u.radius(0.0) - b).abs() < 1e-14 && (u.radius(0.5 * t) - n).abs() < 1e-13);
            assert!((u.radius(0.3 + t) - u.radius(0.3)).abs() < 1e-13);
        }
    }

    /// n = B = a is the cylinder: r ≡ a, z = a t, |A|² = 1/a², H = 1/a (exact up to rounding).
    #[test]
    fn equal_radii_give_the_cylinder() {
        let u = Unduloid::new(1.5, 1.5).unwrap();
        for i in 0..10 {
            let t = -2.0 + 0.5 * i as f64;
            assert!((u.radius(t) - 1.5).abs() < 1e-15);
            assert!((u.height(t) - 1.5 * t).abs() < 1e-14);
            assert!((u.squared_second_fundamental_form(t) - 1.0 / 2.25).abs() < 1e-15);
        }
        assert!((u.mean_curvature() - 1.0 / 1.5).abs() < 1e-15);
    }

    /// The sampled surface approximates a CMC surface: the Def. 113 fit over its interior vertices
    /// tends to 2/(n + B) at O(h²) (errors shrink ×≈4 per halving, bound 3.3–5).
    #[test]
    fn sampled_surface_has_the_smooth_mean_curvature_in_the_limit() {
        let u = Unduloid::new(0.5, 1.0).unwrap();
        let (t0, t1) = (-0.4 * u.period(), 0.4 * u.period());
        let err = |k: usize| {
            let rings = ((t1 - t0) * k as f64 / TAU).round() as usize;
            let fit = CmcFit::of(&u.sample(t0, t1, k, rings).unwrap()).unwrap();
            (fit.mean_curvature - u.mean_curvature()).abs()
        };
        let (e1, e2) = (err(16), err(32));
        assert!((3.3..5.0).contains(&(e1 / e2)), "errors {e1} {e2}");
    }

    #[test]
    fn bad_radii_are_rejected() {
        assert!(Unduloid::new(1.2, 1.0).is_err());
        assert!(Unduloid::new(0.0, 1.0).is_err());
        assert!(Unduloid::new(f64::NAN, 1.0).is_err());
        assert!(Unduloid::new(0.5, 1.0).unwrap().sample(1.0, 1.0, 8, 4).is_err());
    }
}
