//! Jacobi's dn and zeta functions of a real modulus k ∈ [0, 1), for the closed-form Delaunay
//! meridian ([`super::unduloid`]).
//!
//! Complete integrals by the arithmetic–geometric mean (Abramowitz–Stegun 17.6.1–17.6.4):
//! a₀ = 1, b₀ = k′ = √(1 − k²), c₀ = k, a_{n+1} = (a_n + b_n)/2, b_{n+1} = √(a_n b_n),
//! c_{n+1} = (a_n − b_n)/2, then K = π/(2 a_∞) and E = K (1 − Σ_n 2^{n−1} c_n²).
//! With the nome q = exp(−π K′/K) (K′ = K(k′)), the Fourier series (A–S 16.23.3, 17.4.38)
//!
//! ```text
//! dn(u) = π/(2K) + (2π/K) Σ_{n≥1} qⁿ/(1 + q²ⁿ) cos(nπu/K),
//! Z(u)  =          (2π/K) Σ_{n≥1} qⁿ/(1 − q²ⁿ) sin(nπu/K),
//! ```
//!
//! converge geometrically (q ≤ 0.33 for k′ ≥ 0.05); Z is Jacobi's zeta function, the periodic
//! part of E(am u) = Z(u) + (E/K)·u (A–S 17.4.28), so ∫₀ᵘ dn² = Z(u) + (E/K)·u.

use std::f64::consts::PI;

/// K(k), E(k) and the nome q of the modulus `k` ∈ [0, 1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct EllipticModulus {
    /// Complete integral of the first kind K(k).
    pub k_complete: f64,
    /// Complete integral of the second kind E(k).
    pub e_complete: f64,
    /// Nome q = exp(−π K(k′)/K(k)).
    pub nome: f64,
}

/// (K, E) by the AGM (A–S 17.6).
fn complete_integrals(k: f64) -> (f64, f64) {
    let (mut a, mut b, mut c) = (1.0f64, (1.0 - k * k).max(0.0).sqrt(), k);
    let (mut sum, mut weight) = (0.5 * c * c, 0.5);
    for _ in 0..64 {
        if c.abs() <= 1e-17 * a {
            break;
        }
        // c_{n+1} = (a_n − b_n)/2 = c_n²/(4a_{n+1}) (c_n² = a_n² − b_n²), without the cancellation.
        let next = 0.5 * (a + b);
        (a, b, c) = (next, (a * b).sqrt(), c * c / (4.0 * next));
        weight *= 2.0;
        sum += weight * c * c;
    }
    let k_complete = PI / (2.0 * a);
    (k_complete, k_complete * (1.0 - sum))
}

impl EllipticModulus {
    /// The constants of modulus `k` (callers guarantee 0 ≤ k < 1).
    pub fn new(k: f64) -> Self {
        let (k_complete, e_complete) = complete_integrals(k);
        // K′ = K(k′) is infinite at k = 0 (AGM(1, 0) = 0), and then q = exp(−∞) = 0.
        let (k_prime, _) = complete_integrals((1.0 - k * k).max(0.0).sqrt());
        EllipticModulus { k_complete, e_complete, nome: (-PI * k_prime / k_complete).exp() }
    }

    /// Σ_{n≥1} qⁿ c_n(u) f(nπu/K) until the terms drop below 1e-18 (relative to 1).
    fn series(&self, u: f64, coefficient: impl Fn(f64) -> f64, f: impl Fn(f64) -> f64) -> f64 {
        let q = self.nome;
        let (mut qn, mut sum) = (q, 0.0);
        for n in 1..400 {
            if qn < 1e-18 {
                break;
            }
            sum += coefficient(qn) * f(n as f64 * PI * u / self.k_complete);
            qn *= q;
        }
        sum
    }

    /// Jacobi's dn(u, k).
    pub fn dn(&self, u: f64) -> f64 {
        let k = self.k_complete;
        PI / (2.0 * k) + 2.0 * PI / k * self.series(u, |qn| qn / (1.0 + qn * qn), f64::cos)
    }

    /// ∫₀ᵘ dn²(s, k) ds = E(am u, k) = Z(u) + (E/K)·u.
    pub fn dn_squared_integral(&self, u: f64) -> f64 {
        let k = self.k_complete;
        2.0 * PI / k * self.series(u, |qn| qn / (1.0 - qn * qn), f64::sin) + self.e_complete / k * u
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Known values: K(0) = E(0) = π/2; K(1/√2) = Γ(1/4)²/(4√π) = 1.8540746773013719,
    /// E(1/√2) = 1.3506438810476755 (A–S table 17.1); Legendre's relation
    /// E K′ + E′ K − K K′ = π/2 at k = 0.6 (rounding: 1e-14).
    #[test]
    fn complete_integrals_match_tables_and_legendre() {
        let zero = EllipticModulus::new(0.0);
        assert!((zero.k_complete - PI / 2.0).abs() < 1e-15 && (zero.e_complete - PI / 2.0).abs() < 1e-15);
        assert_eq!(zero.nome, 0.0);
        let half = EllipticModulus::new(0.5f64.sqrt());
        assert!((half.k_complete - 1.854_074_677_301_371_9).abs() < 1e-14);
        assert!((half.e_complete - 1.350_643_881_047_675_5).abs() < 1e-14);
        let (a, b) = (EllipticModulus::new(0.6), EllipticModulus::new(0.8));
        let legendre = a.e_complete * b.k_complete + b.e_complete * a.k_complete - a.k_complete * b.k_complete;
        assert!((legendre - PI / 2.0).abs() < 1e-14, "{legendre}");
    }

    /// dn(0) = 1, dn(K) = k′, period 2K; the ODE (dn′)² = (1 − dn²)(dn² − k′²) by a central
    /// difference of step 1e-4 (error ~1e-8·|dn‴|); d/du of the dn² integral equals dn² (same
    /// difference, 1e-8) — both series checked against the defining differential equations.
    #[test]
    fn dn_and_its_square_integral_satisfy_their_equations() {
        for &k in &[0.3, 0.9, 0.995] {
            let m = EllipticModulus::new(k);
            let kp2 = 1.0 - k * k;
            assert!((m.dn(0.0) - 1.0).abs() < 1e-14, "k {k}");
            assert!((m.dn(m.k_complete) - kp2.sqrt()).abs() < 1e-14, "k {k}");
            assert!((m.dn(0.37 + 2.0 * m.k_complete) - m.dn(0.37)).abs() < 1e-14);
            let h = 1e-4;
            for i in 0..20 {
                let u = -2.0 + 0.41 * i as f64;
                let d = m.dn(u);
                let slope = (m.dn(u + h) - m.dn(u - h)) / (2.0 * h);
                let rhs = (1.0 - d * d) * (d * d - kp2);
                assert!((slope * slope - rhs).abs() < 1e-8, "k {k} u {u}: {} vs {rhs}", slope * slope);
                let dz = (m.dn_squared_integral(u + h) - m.dn_squared_integral(u - h)) / (2.0 * h);
                assert!((dz - d * d).abs() < 1e-8, "k {k} u {u}: {dz} vs {}", d * d);
            }
            // E(am K) = E(π/2) = E(k).
            assert!((m.dn_squared_integral(m.k_complete) - m.e_complete).abs() < 1e-14);
        }
    }
}
