//! Smooth reference: the Dirichlet spectrum of −Δ on the rectangle [0, x0] × [0, y0] (thesis §6.2,
//! "Eigenvectors of L for Rectangles"): λ_{m,n} = m²π²/x0² + n²π²/y0², m, n ≥ 1.

use super::sturm_liouville::{chebyshev_eigenvalues, SturmLiouville};
use crate::error::{require_positive, Result};

/// One eigenvalue of the rectangle with its mode numbers.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RectangleMode {
    /// Half-waves along x.
    pub m: usize,
    /// Half-waves along y.
    pub n: usize,
    /// λ_{m,n}.
    pub lambda: f64,
}

/// The lowest `count` eigenvalues from the exact formula, ascending (ties by (m, n)).
pub fn rectangle_eigenvalues(x0: f64, y0: f64, count: usize) -> Result<Vec<RectangleMode>> {
    require_positive("x0", x0)?;
    require_positive("y0", y0)?;
    let pi2 = std::f64::consts::PI * std::f64::consts::PI;
    let reach = count + 1;
    let mut modes: Vec<RectangleMode> = (1..=reach)
        .flat_map(|m| (1..=reach).map(move |n| (m, n)))
        .map(|(m, n)| RectangleMode { m, n, lambda: pi2 * ((m * m) as f64 / (x0 * x0) + (n * n) as f64 / (y0 * y0)) })
        .collect();
    modes.sort_by(|a, b| a.lambda.total_cmp(&b.lambda).then((a.m, a.n).cmp(&(b.m, b.n))));
    modes.truncate(count);
    Ok(modes)
}

/// The same modes computed independently: separation of variables, each factor's 1D Dirichlet
/// spectrum −f'' = μ f by Chebyshev collocation, λ_{m,n} = μ_m(x0) + μ_n(y0).
pub fn rectangle_eigenvalues_numeric(x0: f64, y0: f64, count: usize) -> Result<Vec<RectangleMode>> {
    require_positive("x0", x0)?;
    require_positive("y0", y0)?;
    let zero = |_: f64| 0.0;
    let one = |_: f64| 1.0;
    let reach = count + 1;
    let points = (2 * reach + 40).max(48);
    let mx = chebyshev_eigenvalues(&SturmLiouville { a: 0.0, b: x0, potential: &zero, weight: &one }, reach, points)?;
    let my = chebyshev_eigenvalues(&SturmLiouville { a: 0.0, b: y0, potential: &zero, weight: &one }, reach, points)?;
    let mut modes: Vec<RectangleMode> = (1..=reach)
        .flat_map(|m| (1..=reach).map(move |n| (m, n)))
        .map(|(m, n)| RectangleMode { m, n, lambda: mx[m - 1] + my[n - 1] })
        .collect();
    modes.sort_by(|a, b| a.lambda.total_cmp(&b.lambda).then((a.m, a.n).cmp(&(b.m, b.n))));
    modes.truncate(count);
    Ok(modes)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Formula and collocation agree to 1e-9 on [0, π]² (λ = m² + n²) and a 2 × 1 rectangle.
    #[test]
    fn formula_and_collocation_agree() {
        for (x0, y0) in [(std::f64::consts::PI, std::f64::consts::PI), (2.0, 1.0)] {
            let a = rectangle_eigenvalues(x0, y0, 12).unwrap();
            let b = rectangle_eigenvalues_numeric(x0, y0, 12).unwrap();
            for (p, q) in a.iter().zip(&b) {
                assert!((p.lambda - q.lambda).abs() < 1e-9 * p.lambda, "{p:?} vs {q:?}");
            }
        }
        let sq = rectangle_eigenvalues(std::f64::consts::PI, std::f64::consts::PI, 6).unwrap();
        let expect = [(1, 1, 2.0), (1, 2, 5.0), (2, 1, 5.0), (2, 2, 8.0), (1, 3, 10.0), (3, 1, 10.0)];
        for (m, e) in sq.iter().zip(expect) {
            assert_eq!((m.m, m.n), (e.0, e.1));
            assert!((m.lambda - e.2).abs() < 1e-13);
        }
    }
}
