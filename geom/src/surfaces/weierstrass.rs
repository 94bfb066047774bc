//! Minimal surfaces from Weierstrass data (f, g) sampled on a triangulated parameter domain.
//!
//! The Weierstrass representation (not spelled out in the thesis, which uses these surfaces in
//! §6.5): for a holomorphic f and a meromorphic g on Ω ⊂ ℂ,
//!
//! ```text
//! X(w) = Re ∫_0^w ( ½ f (1 − g²), (i/2) f (1 + g²), f g ) dζ
//! ```
//!
//! is a conformal minimal immersion with metric ds² = Λ²|dw|², Λ = ½|f|(1 + |g|²), Gauss map
//! N = (2 Re g, 2 Im g, |g|² − 1)/(1 + |g|²) (stereographic), and Gauss curvature
//! K = −[4|g′| / (|f|(1 + |g|²)²)]². Its Jacobi operator L = −Δ + 2K (eq. 6.1, H = 0) is
//! therefore, in the parameter w,
//!
//! ```text
//! L = Λ⁻² ( −Δ₀ − V ),   V = 2|K|Λ² = 8|g′|² / (1 + |g|²)²,
//! ```
//!
//! which depends on g only (used by [`crate::spectra::planar_jacobi_spectrum`]).
//!
//! Data:
//! - Enneper: f = 2, g = w, in the classical scale X = (u − u³/3 + uv², −v + v³/3 − u²v, u² − v²),
//!   Λ = 1 + |w|². Closed form.
//! - Jorge–Meeks n-noid: f = 1/(wⁿ − 1)², g = w^{n−1}, ends at the n-th roots of unity. X in
//!   closed form (partial fractions, real residues: see [`crate::surfaces::noid_portion`]'s
//!   module), valid on the whole sphere minus the ends; [`WeierstrassData::integrate_form`]
//!   (Gauss–Legendre along [0, w]) is the independent check.
//! - Costa: f = ℘, g = A/℘′ on the square torus, X in closed form by ζ and ℘ (`costa.rs`).

use glam::DVec3;
use nalgebra::Complex;

use super::costa::costa_a;
use super::parameter_domain::ParameterDomain;
use super::weierstrass_p::{square_lattice_g2, weierstrass_p};
use crate::error::{GeomError, Result};
use crate::mesh::Surface;

type C = Complex<f64>;

/// Weierstrass data of a minimal surface.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WeierstrassData {
    /// f = 2, g = w (classical Enneper scale).
    Enneper,
    /// Jorge–Meeks n-noid f = 1/(wⁿ − 1)², g = w^{n−1}, with `ends` = n ≥ 2 (n = 2: catenoid).
    JorgeMeeks {
        /// Number of catenoidal ends n.
        ends: usize,
    },
    /// Costa's surface on the unit square torus: f = ℘, g = A/℘′, A = 2√(2π) ℘(½)
    /// (see `costa.rs`; z is taken modulo ℤ + iℤ).
    Costa,
}

impl WeierstrassData {
    /// Validates the data's parameters.
    pub fn validate(&self) -> Result<()> {
        if let WeierstrassData::JorgeMeeks { ends } = *self {
            crate::error::require_at_least("ends", ends, 2)?;
        }
        Ok(())
    }

    /// f(w).
    pub fn f(&self, w: C) -> C {
        match *self {
            WeierstrassData::Enneper => C::new(2.0, 0.0),
            WeierstrassData::JorgeMeeks { ends } => {
                let d = w.powu(ends as u32) - C::new(1.0, 0.0);
                (d * d).inv()
            }
            WeierstrassData::Costa => weierstrass_p(w).0,
        }
    }

    /// g(w), the stereographic Gauss map.
    pub fn g(&self, w: C) -> C {
        match *self {
            WeierstrassData::Enneper => w,
            WeierstrassData::JorgeMeeks { ends } => w.powu(ends as u32 - 1),
            WeierstrassData::Costa => costa_a() / weierstrass_p(w).1,
        }
    }

    /// g′(w).
    pub fn dg(&self, w: C) -> C {
        match *self {
            WeierstrassData::Enneper => C::new(1.0, 0.0),
            WeierstrassData::JorgeMeeks { ends: 2 } => C::new(1.0, 0.0),
            WeierstrassData::JorgeMeeks { ends } => (ends - 1) as f64 * w.powu(ends as u32 - 2),
            WeierstrassData::Costa => {
                // g′ = −A℘″/℘′², ℘″ = 6℘² − g₂/2.
                let (p, dp) = weierstrass_p(w);
                -costa_a() * (6.0 * p * p - 0.5 * square_lattice_g2()) / (dp * dp)
            }
        }
    }

    /// The holomorphic 1-form Φ(w) = (½ f (1 − g²), (i/2) f (1 + g²), f g).
    pub fn form(&self, w: C) -> [C; 3] {
        let (f, g) = (self.f(w), self.g(w));
        let one = C::new(1.0, 0.0);
        [0.5 * f * (one - g * g), C::new(0.0, 0.5) * f * (one + g * g), f * g]
    }

    /// Conformal factor Λ²(w) of the metric ds² = Λ²|dw|², Λ = ½|f|(1 + |g|²).
    pub fn conformal_factor(&self, w: C) -> f64 {
        let lambda = 0.5 * self.f(w).norm() * (1.0 + self.g(w).norm_sqr());
        lambda * lambda
    }

    /// The planar Jacobi potential V(w) = 8|g′|²/(1 + |g|²)² (L = Λ⁻²(−Δ₀ − V)).
    pub fn jacobi_potential(&self, w: C) -> f64 {
        8.0 * self.dg(w).norm_sqr() / (1.0 + self.g(w).norm_sqr()).powi(2)
    }

    /// Unit normal N(w) from the Gauss map (orientation of X_u × X_v).
    pub fn normal(&self, w: C) -> DVec3 {
        let g = self.g(w);
        let d = 1.0 + g.norm_sqr();
        DVec3::new(2.0 * g.re / d, 2.0 * g.im / d, (g.norm_sqr() - 1.0) / d)
    }

    /// X(w) = Re ∫_0^w Φ in closed form (Enneper: polynomial; n-noid: partial fractions).
    pub fn point(&self, w: C) -> DVec3 {
        match *self {
            WeierstrassData::Enneper => {
                let (u, v) = (w.re, w.im);
                DVec3::new(u - u * u * u / 3.0 + u * v * v, -v + v * v * v / 3.0 - u * u * v, u * u - v * v)
            }
            WeierstrassData::JorgeMeeks { ends } => super::noid::jorge_meeks_point(ends, w),
            WeierstrassData::Costa => super::costa::costa_point(w),
        }
    }

    /// Re ∫_0^w Φ by composite 8-point Gauss–Legendre on `panels` panels of the segment [0, w]
    /// (exact for polynomial Φ of degree ≤ 15; error ~ (|w|/(panels·d))^16 for a pole at distance
    /// d from the segment).
    pub fn integrate_form(&self, w: C, panels: usize) -> DVec3 {
        let mut sum = [C::new(0.0, 0.0); 3];
        let h = w / panels.max(1) as f64;
        for k in 0..panels.max(1) {
            let mid = h * (k as f64 + 0.5);
            for (x, wt) in GAUSS_LEGENDRE_8 {
                let z = mid + h * (0.5 * x);
                let phi = self.form(z);
                for c in 0..3 {
                    sum[c] += phi[c] * (0.5 * wt);
                }
            }
        }
        DVec3::new((sum[0] * h).re, (sum[1] * h).re, (sum[2] * h).re)
    }
}

/// Nodes and weights of 8-point Gauss–Legendre quadrature on [−1, 1].
pub(crate) const GAUSS_LEGENDRE_8: [(f64, f64); 8] = [
    (-0.960_289_856_497_536_2, 0.101_228_536_290_376_26),
    (-0.796_666_477_413_626_7, 0.222_381_034_453_374_47),
    (-0.525_532_409_916_329, 0.313_706_645_877_887_3),
    (-0.183_434_642_495_649_8, 0.362_683_783_378_362),
    (0.183_434_642_495_649_8, 0.362_683_783_378_362),
    (0.525_532_409_916_329, 0.313_706_645_877_887_3),
    (0.796_666_477_413_626_7, 0.222_381_034_453_374_47),
    (0.960_289_856_497_536_2, 0.101_228_536_290_376_26),
];

/// The surface X(Ω) with the connectivity of `domain` (vertices X(w_i)); an error if the data
/// has a pole (end) at a vertex or a vertex maps to a non-finite point.
pub fn weierstrass_surface(data: WeierstrassData, domain: &ParameterDomain) -> Result<Surface> {
    data.validate()?;
    if let Some(i) =
        domain.points.iter().position(|&w| data.form(w).iter().any(|c| !(c.re.is_finite() && c.im.is_finite())))
    {
        return Err(GeomError::NonFinite { what: "Weierstrass form (vertex at an end)", index: i });
    }
    let positions: Vec<DVec3> = domain.points.iter().map(|&w| data.point(w)).collect();
    if let Some(i) = positions.iter().position(|p| !p.is_finite()) {
        return Err(GeomError::NonFinite { what: "Weierstrass point (vertex at an end?)", index: i });
    }
    Surface::new(positions, domain.faces.clone())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The quadrature reproduces Enneper's closed form (Φ is a polynomial of degree 2: exact, so
    /// 1e-14 relative), and the catenoid n = 2 (f = 1/(w² − 1)², g = w) is conformal with the
    /// stated Λ: |X_u|² = |X_v|² = Λ², ⟨X_u, X_v⟩ = 0 by central differences (ε = 1e-5:
    /// truncation ~ε²·|X'''| ≈ 1e-9, so 1e-7 relative), and X_u × X_v ∥ N.
    #[test]
    fn representation_is_conformal_with_stated_metric() {
        let w = C::new(0.31, -0.42);
        let closed = WeierstrassData::Enneper.point(w);
        let quad = WeierstrassData::Enneper.integrate_form(w, 3);
        assert!((closed - quad).length() < 1e-14, "{closed} {quad}");
        for data in
            [WeierstrassData::Enneper, WeierstrassData::JorgeMeeks { ends: 2 }, WeierstrassData::JorgeMeeks { ends: 3 }]
        {
            let eps = 1e-5;
            let xu = (data.point(w + C::new(eps, 0.0)) - data.point(w - C::new(eps, 0.0))) / (2.0 * eps);
            let xv = (data.point(w + C::new(0.0, eps)) - data.point(w - C::new(0.0, eps))) / (2.0 * eps);
            let l2 = data.conformal_factor(w);
            assert!((xu.length_squared() - l2).abs() < 1e-7 * l2, "{data:?}: {} vs {l2}", xu.length_squared());
            assert!((xv.length_squared() - l2).abs() < 1e-7 * l2);
            assert!(xu.dot(xv).abs() < 1e-7 * l2);
            assert!((xu.cross(xv).normalize() - data.normal(w)).length() < 1e-7, "{data:?}");
        }
    }

    /// Gauss curvature from the normal: K = det(dN)/det(dX) by central differences equals −V/(2Λ²)
    /// (1e-6 relative: ε = 1e-5 truncation), checking the potential of the planar Jacobi operator
    /// (and, for Costa, g′ = −A℘″/℘′²).
    #[test]
    fn potential_is_twice_curvature_times_metric() {
        let w = C::new(0.2, 0.5);
        for data in [WeierstrassData::Enneper, WeierstrassData::JorgeMeeks { ends: 3 }, WeierstrassData::Costa] {
            let eps = 1e-5;
            let d = |f: &dyn Fn(C) -> DVec3, dz: C| (f(w + dz) - f(w - dz)) / (2.0 * eps);
            let nu = d(&|z| data.normal(z), C::new(eps, 0.0));
            let nv = d(&|z| data.normal(z), C::new(0.0, eps));
            let n = data.normal(w);
            let k_area = nu.cross(nv).dot(n) / data.conformal_factor(w);
            let expect = -data.jacobi_potential(w) / (2.0 * data.conformal_factor(w));
            assert!((k_area - expect).abs() < 1e-6 * expect.abs(), "{data:?}: {k_area} vs {expect}");
        }
    }
}
