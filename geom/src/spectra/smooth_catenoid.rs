//! Smooth reference: the Jacobi spectrum of the catenoid portion Φ(S¹ × [y0, y1]),
//! Φ(x, y) = (cos x cosh y, sin x cosh y, y), with Dirichlet boundary (thesis Lemma 150):
//! eigenfunctions sin(mx) f(y), cos(mx) f(y) with −f'' + (m² − 2 cosh⁻² y) f = λ cosh² y · f,
//! f(y0) = f(y1) = 0. Modes with m ≥ 1 have multiplicity 2.

use super::sturm_liouville::{chebyshev_eigenvalues, shooting_eigenvalues, SturmLiouville};
use crate::error::{GeomError, Result};

/// One eigenvalue of the smooth catenoid: angular number m, radial index j (j interior zeros).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CatenoidMode {
    /// Angular wave number m ≥ 0.
    pub m: usize,
    /// Radial index j ≥ 0.
    pub j: usize,
    /// Multiplicity (1 for m = 0, 2 otherwise).
    pub multiplicity: usize,
    /// Eigenvalue by Chebyshev collocation.
    pub lambda: f64,
    /// Eigenvalue by shooting (independent; agrees to ~1e-10).
    pub lambda_shooting: f64,
}

/// All modes with m ≤ `max_m` and j < `per_m`, sorted by λ (ties by (m, j)), both methods.
pub fn catenoid_eigenvalues(y0: f64, y1: f64, max_m: usize, per_m: usize) -> Result<Vec<CatenoidMode>> {
    if per_m == 0 {
        return Err(GeomError::InvalidParameter { name: "per_m", value: "0".into(), reason: "must be ≥ 1".into() });
    }
    let weight = |y: f64| y.cosh().powi(2);
    let mut modes = Vec::new();
    for m in 0..=max_m {
        let mm = (m * m) as f64;
        let potential = move |y: f64| mm - 2.0 / y.cosh().powi(2);
        let problem = SturmLiouville { a: y0, b: y1, potential: &potential, weight: &weight };
        // Collocation: resolution grows with the interval and the weight's range.
        let points = (60.0 + 12.0 * (y1 - y0) * (1.0 + 0.5 * (y1 - y0))) as usize + 4 * per_m;
        let cheb = chebyshev_eigenvalues(&problem, per_m, points)?;
        // RK4 steps: ω·h ≲ 0.01 for the highest requested mode (ω² ≈ λ·max w); Richardson
        // extrapolation then leaves ~(ωh)⁵ relative error.
        let steps = (300.0 * (y1 - y0) * y1.abs().max(y0.abs()).cosh()) as usize + 200 * per_m + 100 * m;
        let shot = shooting_eigenvalues(&problem, per_m, steps)?;
        for j in 0..per_m {
            modes.push(CatenoidMode {
                m,
                j,
                multiplicity: if m == 0 { 1 } else { 2 },
                lambda: cheb[j],
                lambda_shooting: shot[j],
            });
        }
    }
    modes.sort_by(|a, b| a.lambda.total_cmp(&b.lambda).then((a.m, a.j).cmp(&(b.m, b.j))));
    Ok(modes)
}

/// The height Y of the critical symmetric catenoid portion [−Y, Y]: the root of Y·tanh Y = 1
/// (where the m = 0 Jacobi field 1 − y tanh y, from scaling, vanishes on the boundary), by Newton.
pub fn critical_catenoid_height() -> f64 {
    let mut y = 1.2f64;
    for _ in 0..50 {
        let g = y * y.tanh() - 1.0;
        let dg = y.tanh() + y / y.cosh().powi(2);
        y -= g / dg;
    }
    y
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Collocation and shooting agree to 1e-9 for the thesis portion y ∈ [−1.91, 1.91]; the lowest
    /// eigenvalue is the thesis' −0.5375 (caption of Fig. 6.5: "λ ≈ −0.54"), and it is the only
    /// negative one.
    #[test]
    fn thesis_catenoid_reference() {
        let modes = catenoid_eigenvalues(-1.91, 1.91, 3, 3).unwrap();
        for m in &modes {
            assert!((m.lambda - m.lambda_shooting).abs() < 1e-9 * (1.0 + m.lambda.abs()), "{m:?}");
        }
        assert_eq!((modes[0].m, modes[0].j), (0, 0));
        assert!((modes[0].lambda - (-0.5375)).abs() < 5e-5, "λ0 = {}", modes[0].lambda);
        assert!(modes[1].lambda > 0.0);
    }

    /// The two methods agree to 1e-9 over the ranges the experiments use (m ≤ 5, j ≤ 4, heights up
    /// to 2.5, where the weight cosh² y reaches 38).
    #[test]
    fn methods_agree_on_experiment_ranges() {
        for y in [0.6, 2.5] {
            for m in catenoid_eigenvalues(-y, y, 5, 5).unwrap() {
                assert!((m.lambda - m.lambda_shooting).abs() < 1e-9 * (1.0 + m.lambda.abs()), "Y = {y}: {m:?}");
            }
        }
    }

    /// At the critical height the m = 0 ground state is exactly 0 (Jacobi field 1 − y tanh y); the
    /// m = 1 ground state of any symmetric portion is positive (its Jacobi field 1/cosh y… from
    /// translations does not vanish on the boundary). Y* = 1.19967864 (root of Y tanh Y = 1).
    #[test]
    fn critical_catenoid_has_zero_eigenvalue() {
        let y = critical_catenoid_height();
        assert!((y * y.tanh() - 1.0).abs() < 1e-15 && (y - 1.19967864).abs() < 1e-8);
        let modes = catenoid_eigenvalues(-y, y, 1, 1).unwrap();
        let m0 = modes.iter().find(|m| m.m == 0).unwrap();
        assert!(m0.lambda.abs() < 1e-10 && m0.lambda_shooting.abs() < 1e-9, "{m0:?}");
    }
}
