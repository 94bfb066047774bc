//! Costa's genus-1 minimal surface (thesis §6.5, Fig. 6.9) on the unit square torus ℂ/(ℤ + iℤ):
//! Weierstrass data f = ℘, g = A/℘′ with A = 2√(2π) e₁ (e₁ = ℘(½); ℘ of the square lattice,
//! [`super::weierstrass_p`]), ends at 0 (planar) and ½, i/2 (catenoidal).
//!
//! **Closed form** (derived here; it also shows why A closes the periods). With g₃ = 0,
//! e₂ = 0, e₃ = −e₁ and g₂ = 4e₁², ℘′² = 4℘(℘² − e₁²), so f g² = A²/(4(℘² − e₁²)) and
//! 1/(℘² − e₁²) = (1/(2e₁))(1/(℘ − e₁) − 1/(℘ + e₁)). The half-period addition theorem
//! ℘(z + ½) = e₁ + 2e₁²/(℘(z) − e₁), ℘(z + i/2) = −e₁ + 2e₁²/(℘(z) + e₁) and ζ′ = −℘ give
//!
//! ```text
//! ∫ dz/(℘² − e₁²) = (ζ(z + i/2) − ζ(z + ½) − 2e₁z) / (4e₁³),
//! X₁ = Re[ −½ζ(z) + (A²/(32e₁³)) (ζ(z + ½) − ζ(z + i/2) + 2e₁z) ],
//! X₂ = Re[ −(i/2)ζ(z) − i(A²/(32e₁³)) (ζ(z + ½) − ζ(z + i/2) + 2e₁z) ],
//! X₃ = Re ∫ A℘/℘′ = (A/(8e₁)) ln|(℘ − e₁)/(℘ + e₁)|   (d/dz ln((℘ − e₁)/(℘ + e₁)) = 8e₁℘/℘′).
//! ```
//!
//! Under z ↦ z + 1 (z ↦ z + i) ζ gains π (−iπ) and ζ(z + ½) − ζ(z + i/2) is unchanged, so with
//! κ = A²/(8e₁²) the real periods are: X₁ gains ½(κ − π) (resp. Re(i(π + κ)/2) = 0), X₂ gains
//! Re(−i(π + κ)/2) = 0 (resp. ½(κ − π)). They vanish exactly for κ = π, i.e. A² = 8πe₁²,
//! A = 2√(2π) e₁ (then A²/(32e₁³) = π/(4e₁)). ζ is single valued and the logarithm enters
//! through its modulus, so X is well defined on the torus minus the ends.

use std::f64::consts::PI;

use glam::DVec3;
use nalgebra::Complex;

use super::weierstrass_p::{weierstrass_p, weierstrass_zeta};

type C = Complex<f64>;

/// e₁ = ℘(½) of the unit square lattice (= Γ(¼)⁴/(8π)).
pub(crate) fn costa_e1() -> f64 {
    weierstrass_p(C::new(0.5, 0.0)).0.re
}

/// The constant A = 2√(2π) e₁ of g = A/℘′.
pub(crate) fn costa_a() -> f64 {
    2.0 * (2.0 * PI).sqrt() * costa_e1()
}

/// X(z) of Costa's surface in closed form (module doc), X₁, X₂ up to an additive constant.
pub(crate) fn costa_point(z: C) -> DVec3 {
    let e1 = costa_e1();
    let i = C::new(0.0, 1.0);
    let (half, ihalf) = (C::new(0.5, 0.0), C::new(0.0, 0.5));
    let zeta = weierstrass_zeta(z);
    let diff = weierstrass_zeta(z + half) - weierstrass_zeta(z + ihalf);
    let k = PI / (2.0 * e1);
    let x1 = 0.5 * (-zeta + PI * z + k * diff).re;
    let x2 = 0.5 * (-i * zeta - i * PI * z - i * k * diff).re;
    let p = weierstrass_p(z).0;
    let x3 = costa_a() / (8.0 * e1) * ((p - e1) / (p + e1)).norm().ln();
    DVec3::new(x1, x2, x3)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::surfaces::WeierstrassData;

    /// The closed form is a primitive of Re Φ (central differences, ε = 1e-5: truncation
    /// ~ε²|X‴| ≲ 1e-7 here), is doubly periodic to 1e-11 (the period closing of A), and the
    /// quadrature of Φ around both cycles of the torus (z = t + 0.3i and 0.3 + it, t ∈ [0, 1], away
    /// from the ends; 64 × 8 Gauss–Legendre, spectrally accurate) has real part < 1e-10, while
    /// with A·1.05 the first component's period is ½(κ − π) = ½π(1.05² − 1) ≈ 0.16 ≠ 0.
    #[test]
    fn closed_form_is_a_doubly_periodic_primitive() {
        let data = WeierstrassData::Costa;
        for z in [C::new(0.13, 0.29), C::new(-0.31, 0.17), C::new(0.27, -0.38)] {
            let eps = 1e-5;
            let du = (costa_point(z + eps) - costa_point(z - eps)) / (2.0 * eps);
            let phi = data.form(z);
            let expect = DVec3::new(phi[0].re, phi[1].re, phi[2].re);
            assert!((du - expect).length() < 1e-6 * (1.0 + expect.length()), "{z}: {du} vs {expect}");
            for shift in [C::new(1.0, 0.0), C::new(0.0, 1.0)] {
                assert!((costa_point(z + shift) - costa_point(z)).length() < 1e-11, "{z} {shift}");
            }
        }
        let cycle = |start: C, dir: C, scale: f64| -> DVec3 {
            let mut sum = [C::new(0.0, 0.0); 3];
            let panels = 64;
            for k in 0..panels {
                for (x, w) in super::super::weierstrass::GAUSS_LEGENDRE_8 {
                    let t = (k as f64 + 0.5 + 0.5 * x) / panels as f64;
                    let z = start + dir * t;
                    let (p, dp) = weierstrass_p(z);
                    let g = scale * costa_a() / dp;
                    let one = C::new(1.0, 0.0);
                    let phi = [0.5 * p * (one - g * g), C::new(0.0, 0.5) * p * (one + g * g), p * g];
                    for c in 0..3 {
                        sum[c] += phi[c] * dir * (0.5 * w / panels as f64);
                    }
                }
            }
            DVec3::new(sum[0].re, sum[1].re, sum[2].re)
        };
        for (start, dir) in [(C::new(0.0, 0.3), C::new(1.0, 0.0)), (C::new(0.3, 0.0), C::new(0.0, 1.0))] {
            assert!(cycle(start, dir, 1.0).length() < 1e-10, "{}", cycle(start, dir, 1.0));
        }
        let off = cycle(C::new(0.0, 0.3), C::new(1.0, 0.0), 1.05);
        assert!((off.x.abs() - 0.5 * PI * (1.05f64.powi(2) - 1.0)).abs() < 1e-8, "{off}");
    }
}
