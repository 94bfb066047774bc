//! The Weierstrass ℘ function of the unit square lattice Λ = ℤ + iℤ (periods 1 and i), for the
//! Weierstrass data of the Costa surface (thesis §6.5, Fig. 6.9).
//!
//! ℘(z) = 1/z² + Σ_{λ ∈ Λ∖0} (1/(z − λ)² − 1/λ²) by Jacobi theta functions with nome
//! q = e^{iπτ} = e^{−π} (τ = i):
//!
//! ```text
//! ℘(z) = π² θ₂² θ₃² · θ₄(πz)² / θ₁(πz)² − (π²/3)(θ₂⁴ + θ₃⁴),      θ_k = θ_k(0),
//! ```
//!
//! with θ₁(x) = 2 Σ_{n≥0} (−1)ⁿ q^{(n+½)²} sin((2n+1)x), θ₄(x) = 1 + 2 Σ_{n≥1} (−1)ⁿ q^{n²} cos(2nx)
//! (and θ₂, θ₃ likewise), after reducing z to the cell |Re z|, |Im z| ≤ ½ (℘ is Λ-periodic), so
//! |Im πz| ≤ π/2 and the terms decay like e^{−π(n² − n)}: 8 terms reach rounding. ℘′ is the
//! derivative of the same formula. For the square lattice g₃ = 0 (Λ = iΛ gives ℘(iz) = −℘(z))
//! and g₂ = Γ(¼)⁸/(16π²) (the lemniscatic lattice of g₂ = 1 has real half-period
//! Γ(¼)²/(4√π); ℘ scales as t⁻²℘(z/t)), so ℘′² = 4℘³ − g₂℘ and the half-period values are
//! e₁ = ℘(½) = √g₂/2 = Γ(¼)⁴/(8π), e₂ = ℘((1 + i)/2) = 0, e₃ = ℘(i/2) = −e₁.
//!
//! The Weierstrass ζ (ζ′ = −℘, ζ(z) = 1/z + O(z³)) is ζ(z) = 2η₁z + π θ₁′(πz)/θ₁(πz) with
//! η₁ = ζ(½) = π/2: Legendre's relation η₁ω₃ − η₃ω₁ = iπ/2 with ω₁ = ½, ω₃ = i/2 and η₃ = −iη₁
//! (ζ(iz) = −iζ(z) on the square lattice). Quasi-periodicity ζ(z + 1) = ζ(z) + π,
//! ζ(z + i) = ζ(z) − iπ reduces z to the cell first.

use std::f64::consts::PI;

use nalgebra::Complex;

type C = Complex<f64>;

/// Nome e^{−π} of the square lattice.
const NOME: f64 = 0.043_213_918_263_772_25;
/// Theta-series terms kept (q^{(n² − n)} e^{...} < 1e-17 beyond).
const TERMS: i32 = 8;

/// ℘(z) and ℘′(z) of the unit square lattice (periods 1, i); ∞ at the lattice points.
pub fn weierstrass_p(z: C) -> (C, C) {
    let z = reduce(z);
    let x = PI * z;
    let (t1, dt1) = theta1(x);
    let (t4, dt4) = theta4(x);
    let (th2, th3) = theta_constants();
    let a = PI * PI * th2 * th2 * th3 * th3;
    let ratio = t4 / t1;
    let p = a * ratio * ratio - PI * PI / 3.0 * (th2.powi(4) + th3.powi(4));
    // d/dz (θ₄/θ₁)(πz) = π (θ₄′θ₁ − θ₄θ₁′)/θ₁².
    let dratio = PI * (dt4 * t1 - t4 * dt1) / (t1 * t1);
    (p, 2.0 * a * ratio * dratio)
}

/// The Weierstrass ζ of the unit square lattice (ζ′ = −℘); ∞ at the lattice points.
pub fn weierstrass_zeta(z: C) -> C {
    let (m, n) = (z.re.round(), z.im.round());
    let z0 = C::new(z.re - m, z.im - n);
    let (t1, dt1) = theta1(PI * z0);
    PI * z0 + PI * dt1 / t1 + C::new(PI * m, -PI * n)
}

/// The invariant g₂ = Γ(¼)⁸/(16π²) of the unit square lattice (g₃ = 0).
pub fn square_lattice_g2() -> f64 {
    let (th2, th3) = theta_constants();
    // Equivalent theta form: g₂ = (2/3)π⁴(θ₂⁸ + θ₃⁸ + θ₄⁸), θ₄ = θ₄(0).
    let th4 = theta4(C::new(0.0, 0.0)).0.re;
    2.0 / 3.0 * PI.powi(4) * (th2.powi(8) + th3.powi(8) + th4.powi(8))
}

/// z − (nearest lattice point), in the cell |Re|, |Im| ≤ ½.
fn reduce(z: C) -> C {
    C::new(z.re - z.re.round(), z.im - z.im.round())
}

/// θ₂(0), θ₃(0).
fn theta_constants() -> (f64, f64) {
    let (mut t2, mut t3) = (0.0, 1.0);
    for n in 0..TERMS {
        let h = n as f64 + 0.5;
        t2 += 2.0 * NOME.powf(h * h);
        if n > 0 {
            t3 += 2.0 * NOME.powi(n * n);
        }
    }
    (t2, t3)
}

/// θ₁(x) and θ₁′(x).
fn theta1(x: C) -> (C, C) {
    let (mut t, mut dt) = (C::new(0.0, 0.0), C::new(0.0, 0.0));
    for n in 0..TERMS {
        let k = (2 * n + 1) as f64;
        let h = n as f64 + 0.5;
        let c = 2.0 * if n % 2 == 0 { 1.0 } else { -1.0 } * NOME.powf(h * h);
        t += c * (k * x).sin();
        dt += c * k * (k * x).cos();
    }
    (t, dt)
}

/// θ₄(x) and θ₄′(x).
fn theta4(x: C) -> (C, C) {
    let (mut t, mut dt) = (C::new(1.0, 0.0), C::new(0.0, 0.0));
    for n in 1..TERMS {
        let k = (2 * n) as f64;
        let c = 2.0 * if n % 2 == 0 { 1.0 } else { -1.0 } * NOME.powi(n * n);
        t += c * (k * x).cos();
        dt -= c * k * (k * x).sin();
    }
    (t, dt)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Γ(¼) = 3.6256099082219083119… (to f64 precision).
    const GAMMA_QUARTER: f64 = 3.625_609_908_221_908;

    /// g₂ from the theta constants equals Γ(¼)⁸/(16π²) = 189.0727… (1e-13 relative: both are
    /// closed forms, rounding only), and e₁ = ℘(½) = Γ(¼)⁴/(8π) = 6.8751858…, ℘(i/2) = −e₁,
    /// ℘((1 + i)/2) = 0 (1e-12 absolute: ~10 roundings of values ~200).
    #[test]
    fn invariants_and_half_periods() {
        let g2 = square_lattice_g2();
        let exact = GAMMA_QUARTER.powi(8) / (16.0 * PI * PI);
        assert!((g2 - exact).abs() < 1e-13 * exact, "{g2} vs {exact}");
        let e1 = GAMMA_QUARTER.powi(4) / (8.0 * PI);
        let p = |z: C| weierstrass_p(z).0;
        assert!((p(C::new(0.5, 0.0)) - e1).norm() < 1e-12, "{}", p(C::new(0.5, 0.0)));
        assert!((p(C::new(0.0, 0.5)) + e1).norm() < 1e-12);
        assert!(p(C::new(0.5, 0.5)).norm() < 1e-12);
        // ℘′ vanishes at the half periods.
        for z in [C::new(0.5, 0.0), C::new(0.0, 0.5), C::new(0.5, 0.5)] {
            assert!(weierstrass_p(z).1.norm() < 1e-10, "{z}: {}", weierstrass_p(z).1);
        }
    }

    /// The differential equation ℘′² = 4℘³ − g₂℘ (g₃ = 0) at generic points (relative 1e-12 of
    /// the largest term), periodicity ℘(z + 1) = ℘(z + i) = ℘(z), evenness, ℘(iz) = −℘(z), and
    /// the Laurent expansion ℘(z) = z⁻² + (g₂/20) z² + (g₂²/1200) z⁶ + O(z¹⁰) at z = 0.05e^{0.3i}
    /// (next term ~g₂³ z¹⁰/ 10⁶ ≈ 1e-19).
    #[test]
    fn differential_equation_symmetries_and_laurent_series() {
        let g2 = square_lattice_g2();
        for z in [C::new(0.13, 0.29), C::new(-0.41, 0.07), C::new(0.33, -0.48), C::new(2.7, -1.2)] {
            let (p, dp) = weierstrass_p(z);
            let rhs = 4.0 * p * p * p - g2 * p;
            assert!((dp * dp - rhs).norm() < 1e-12 * (rhs.norm() + (g2 * p).norm()), "{z}");
            for shift in [C::new(1.0, 0.0), C::new(0.0, 1.0)] {
                assert!((weierstrass_p(z + shift).0 - p).norm() < 1e-12 * p.norm());
            }
            assert!((weierstrass_p(-z).0 - p).norm() < 1e-12 * p.norm());
            assert!((weierstrass_p(C::new(0.0, 1.0) * z).0 + p).norm() < 1e-12 * p.norm());
        }
        let z = C::from_polar(0.05, 0.3);
        let series = z.powi(-2) + g2 / 20.0 * z * z + g2 * g2 / 1200.0 * z.powi(6);
        let (p, dp) = weierstrass_p(z);
        assert!((p - series).norm() < 1e-10, "{p} vs {series}");
        let dseries = -2.0 * z.powi(-3) + g2 / 10.0 * z + g2 * g2 / 200.0 * z.powi(5);
        assert!((dp - dseries).norm() < 1e-8, "{dp} vs {dseries}");
    }

    /// ζ: ζ′ = −℘ by central differences (ε = 1e-5, truncation ε²|℘″|/6 ≲ 1e-8), ζ(½) = π/2,
    /// ζ(i/2) = −iπ/2 (the Legendre relation; 1e-13), oddness, and the Laurent expansion
    /// ζ(z) = 1/z − (g₂/60) z³ − (g₂²/8400) z⁷ at z = 0.05e^{0.3i} (next term ~1e-15).
    #[test]
    fn zeta_is_the_primitive_of_minus_p() {
        let eps = 1e-5;
        for z in [C::new(0.13, 0.29), C::new(-0.41, 0.07), C::new(1.33, -0.48)] {
            let dz = (weierstrass_zeta(z + eps) - weierstrass_zeta(z - eps)) / (2.0 * eps);
            let p = weierstrass_p(z).0;
            assert!((dz + p).norm() < 1e-7 * (1.0 + p.norm()), "{z}: {dz} vs {p}");
            assert!((weierstrass_zeta(-z) + weierstrass_zeta(z)).norm() < 1e-12);
        }
        assert!((weierstrass_zeta(C::new(0.5, 0.0)) - PI / 2.0).norm() < 1e-13);
        assert!((weierstrass_zeta(C::new(0.0, 0.5)) - C::new(0.0, -PI / 2.0)).norm() < 1e-13);
        let g2 = square_lattice_g2();
        let z = C::from_polar(0.05, 0.3);
        let series = z.inv() - g2 / 60.0 * z.powi(3) - g2 * g2 / 8400.0 * z.powi(7);
        assert!((weierstrass_zeta(z) - series).norm() < 1e-11, "{} vs {series}", weierstrass_zeta(z));
    }
}
