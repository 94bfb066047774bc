//! Smooth reference: the Jacobi spectrum of the cylinder of radius a and length L with Dirichlet
//! ends (thesis §6.2, eq. 6.1 with H = 1/(2a), K = 0): L = −Δ − 4H² + 2K = −Δ − 1/a². Separation
//! of variables on [0, 2πa) × [0, L] gives eigenfunctions sin(πjz/L)·{cos, sin}(mθ) and
//!
//! ```text
//! λ_{j,m} = (πj/L)² + (m² − 1)/a²,   j ≥ 1, m ≥ 0,   multiplicity 1 (m = 0) or 2 (m ≥ 1).
//! ```
//!
//! Note on normalizations: here H is the geometric mean curvature ½(κ₁ + κ₂) = 1/(2a); the
//! discrete operator Q = Q^a − H·Q^V uses the thesis' H of Def. 113 (∇area = H ∇vol), which is
//! κ₁ + κ₂ = 1/a on this cylinder (and 1/(a cos(π/k)) on the inscribed discrete one, §5.1).

use crate::error::{require_positive, Result};

/// One eigenvalue of the smooth cylinder with its mode numbers.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CylinderMode {
    /// Half-waves along the axis, j ≥ 1.
    pub j: usize,
    /// Angular wave number, m ≥ 0.
    pub m: usize,
    /// 1 for m = 0, 2 otherwise.
    pub multiplicity: usize,
    /// λ_{j,m}.
    pub lambda: f64,
}

/// The lowest `count` distinct modes (each listed once with its multiplicity), ascending.
pub fn cylinder_eigenvalues(radius: f64, length: f64, count: usize) -> Result<Vec<CylinderMode>> {
    require_positive("radius", radius)?;
    require_positive("length", length)?;
    let reach = count + 1;
    let mut modes: Vec<CylinderMode> = (1..=reach)
        .flat_map(|j| (0..=reach).map(move |m| (j, m)))
        .map(|(j, m)| {
            let axial = std::f64::consts::PI * j as f64 / length;
            let lambda = axial * axial + ((m * m) as f64 - 1.0) / (radius * radius);
            CylinderMode { j, m, multiplicity: if m == 0 { 1 } else { 2 }, lambda }
        })
        .collect();
    modes.sort_by(|a, b| a.lambda.total_cmp(&b.lambda).then((a.j, a.m).cmp(&(b.j, b.m))));
    modes.truncate(count);
    Ok(modes)
}

/// The same list expanded by multiplicity (λ repeated), ascending: the first `count` eigenvalues.
pub fn cylinder_eigenvalue_list(radius: f64, length: f64, count: usize) -> Result<Vec<f64>> {
    let modes = cylinder_eigenvalues(radius, length, count)?;
    Ok(modes.iter().flat_map(|m| std::iter::repeat_n(m.lambda, m.multiplicity)).take(count).collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// a = 1, L = π: λ = j² + m² − 1, so the list starts 0 (j=1,m=0), 1, 1 (j=1,m=1), 3 (j=2,m=0),
    /// 4, 4 (j=1,m=2), 4, 4 (j=2,m=1) — exact in floating point up to π²/π² rounding (1e-14).
    #[test]
    fn unit_cylinder_of_length_pi() {
        let l = cylinder_eigenvalue_list(1.0, std::f64::consts::PI, 8).unwrap();
        for (got, want) in l.iter().zip([0.0, 1.0, 1.0, 3.0, 4.0, 4.0, 4.0, 4.0]) {
            assert!((got - want).abs() < 1e-14, "{l:?}");
        }
        assert!(cylinder_eigenvalues(0.0, 1.0, 3).is_err());
    }
}
