//! Smooth reference: the Jacobi spectrum of an unduloid portion t ∈ [t0, t1] (conformal meridian
//! parameter of [`crate::surfaces::Unduloid`]) with Dirichlet ends, for the discrete Delaunay
//! surfaces of thesis §5.1.
//!
//! The Jacobi operator of a CMC surface is L = −Δ − |A|² (thesis eq. 6.1: 4H_g² − 2K = |A|²).
//! In conformal coordinates (t, θ) with metric r(t)²(dt² + dθ²), Δ = r⁻²(∂_t² + ∂_θ²), and by the
//! rotational symmetry (the argument of Lemma 150: ∂_θ commutes with L) the eigenfunctions are
//! {cos, sin}(mθ) f(t) with the regular Sturm–Liouville problem
//!
//! ```text
//! −f″ + (m² − r²|A|²) f = λ r² f,   f(t0) = f(t1) = 0,
//! ```
//!
//! with r²|A|² = 2H_g² r² + 2c²/r², H_g = 1/(n + B), c = nB/(n + B), solved by Chebyshev
//! collocation and independently by shooting (`sturm_liouville`). On the cylinder n = B = a this
//! is −f″ + (m² − 1) f = λ a² f on an interval of length L/a: λ = (πj/L)² + (m² − 1)/a².

use super::sturm_liouville::{chebyshev_eigenvalues, shooting_eigenvalues, SturmLiouville};
use crate::error::{GeomError, Result};
use crate::surfaces::Unduloid;

/// One eigenvalue of the smooth unduloid portion: angular number m, radial index j.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct UnduloidMode {
    /// Angular wave number m ≥ 0.
    pub m: usize,
    /// Radial index j ≥ 0 (j interior zeros of f).
    pub j: usize,
    /// 1 for m = 0, 2 otherwise.
    pub multiplicity: usize,
    /// Eigenvalue by Chebyshev collocation.
    pub lambda: f64,
    /// Eigenvalue by shooting (independent; `None` unless requested).
    pub lambda_shooting: Option<f64>,
}

/// All modes with m ≤ `max_m` and j < `per_m` of the portion [t0, t1], sorted by λ (ties by
/// (m, j)), by collocation and, with `shooting`, also by shooting (about 100× slower).
pub fn unduloid_eigenvalues(
    surface: &Unduloid,
    t0: f64,
    t1: f64,
    max_m: usize,
    per_m: usize,
    shooting: bool,
) -> Result<Vec<UnduloidMode>> {
    if per_m == 0 {
        return Err(GeomError::InvalidParameter { name: "per_m", value: "0".into(), reason: "must be ≥ 1".into() });
    }
    let weight = |t: f64| surface.radius(t).powi(2);
    let curvature = |t: f64| surface.radius(t).powi(2) * surface.squared_second_fundamental_form(t);
    // The coefficients vary on the scale of the period; collocation points and RK4 steps grow
    // with the number of periods and with the eigenvalue range (ω² ≈ λ·max w per unit t).
    let periods = (t1 - t0) / surface.period();
    let mut modes = Vec::new();
    for m in 0..=max_m {
        let mm = (m * m) as f64;
        let potential = move |t: f64| mm - curvature(t);
        let problem = SturmLiouville { a: t0, b: t1, potential: &potential, weight: &weight };
        let points = (60.0 + 40.0 * periods + 4.0 * (t1 - t0)) as usize + 4 * per_m;
        let cheb = chebyshev_eigenvalues(&problem, per_m, points)?;
        let steps = (600.0 * (t1 - t0)) as usize + 200 * per_m + 100 * m;
        let shot = if shooting { Some(shooting_eigenvalues(&problem, per_m, steps)?) } else { None };
        for j in 0..per_m {
            modes.push(UnduloidMode {
                m,
                j,
                multiplicity: if m == 0 { 1 } else { 2 },
                lambda: cheb[j],
                lambda_shooting: shot.as_ref().map(|s| s[j]),
            });
        }
    }
    modes.sort_by(|a, b| a.lambda.total_cmp(&b.lambda).then((a.m, a.j).cmp(&(b.m, b.j))));
    Ok(modes)
}

#[cfg(test)]
mod tests {
    use std::f64::consts::PI;

    use super::*;

    /// n = B = a: the cylinder's (πj/L)² + (m² − 1)/a² with L = a (t1 − t0), both methods (1e-9).
    #[test]
    fn equal_radii_reproduce_the_cylinder_spectrum() {
        let a = 1.3;
        let u = Unduloid::new(a, a).unwrap();
        let (t0, t1) = (-1.1, 1.9);
        let length = a * (t1 - t0);
        for mode in unduloid_eigenvalues(&u, t0, t1, 3, 3, true).unwrap() {
            let axial = PI * (mode.j + 1) as f64 / length;
            let exact = axial * axial + ((mode.m * mode.m) as f64 - 1.0) / (a * a);
            assert!((mode.lambda - exact).abs() < 1e-9, "{mode:?} vs {exact}");
            assert!((mode.lambda_shooting.unwrap() - exact).abs() < 1e-9, "{mode:?} vs {exact}");
        }
    }

    /// A genuine unduloid (n/B = 0.4, 0.8 of a period): collocation and shooting agree to 1e-9,
    /// and the axial translation's Jacobi field ⟨e_z, N⟩ = −r_t/r, which vanishes at the bulge and
    /// the necks, gives λ = 0 (m = 0) on the half period [0, T/2] (bulge to neck) — 1e-9.
    #[test]
    fn unduloid_reference_methods_agree_and_translation_is_a_zero_mode() {
        let u = Unduloid::new(0.4, 1.0).unwrap();
        let t = u.period();
        for mode in unduloid_eigenvalues(&u, -0.4 * t, 0.4 * t, 3, 3, true).unwrap() {
            let shot = mode.lambda_shooting.unwrap();
            assert!((mode.lambda - shot).abs() < 1e-9 * (1.0 + mode.lambda.abs()), "{mode:?}");
        }
        let half = unduloid_eigenvalues(&u, 0.0, 0.5 * t, 0, 1, true).unwrap();
        assert!(half[0].lambda.abs() < 1e-9 && half[0].lambda_shooting.unwrap().abs() < 1e-9, "{:?}", half[0]);
    }
}
