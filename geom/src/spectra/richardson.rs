//! Richardson extrapolation of eigenvalues computed on a sequence of meshes h, h/2, h/4, … (not
//! in the thesis; the reference spectra of §6.5's trinoid and Costa portions).
//!
//! P1 eigenvalues on a family of meshes that is one fixed smooth map of uniform grids have the
//! expansion λ_h = λ + c₂h² + c₄h⁴ + o(h⁴) (the error is the squared energy error of the
//! eigenfunction plus the O(h²) quadrature, both even in h for such families), so the Romberg
//! table
//!
//! ```text
//! T_{i,0} = λ_{h/2^i},   T_{i,k} = T_{i,k−1} + (T_{i,k−1} − T_{i−1,k−1}) / (4^k − 1)
//! ```
//!
//! eliminates h², h⁴, … in turn. With L levels the value is T_{L−1,L−1}; its error estimate is
//! the last correction |T_{L−1,L−1} − T_{L−1,L−2}| (the size of the term just eliminated, which
//! bounds the remainder when the table is in its asymptotic regime), and the observed order
//! log₂((λ_{L−3} − λ_{L−2})/(λ_{L−2} − λ_{L−1})) of the last three levels says whether it is
//! (≈ 2 when the leading term dominates).

use crate::error::{GeomError, Result};

/// An extrapolated value with the evidence for it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Extrapolated {
    /// T_{L−1,L−1}.
    pub value: f64,
    /// |T_{L−1,L−1} − T_{L−1,L−2}|.
    pub error_estimate: f64,
    /// Observed order of the raw values on the last three levels.
    pub observed_order: f64,
}

/// Romberg extrapolation (orders 2, 4, …) of `levels` = λ on h, h/2, h/4, … (at least three).
pub fn richardson_extrapolation(levels: &[f64]) -> Result<Extrapolated> {
    if levels.len() < 3 || levels.iter().any(|x| !x.is_finite()) {
        return Err(GeomError::InvalidParameter {
            name: "levels",
            value: format!("{levels:?}"),
            reason: "needs at least three finite values on meshes h, h/2, h/4, …".into(),
        });
    }
    let mut row = levels.to_vec();
    let mut previous_best = row[row.len() - 1];
    let mut best = previous_best;
    let mut factor = 1.0;
    for _ in 1..levels.len() {
        factor *= 4.0;
        row = row.windows(2).map(|w| w[1] + (w[1] - w[0]) / (factor - 1.0)).collect();
        previous_best = best;
        best = row[row.len() - 1];
    }
    let l = levels.len();
    let observed_order = ((levels[l - 3] - levels[l - 2]) / (levels[l - 2] - levels[l - 1])).abs().log2();
    Ok(Extrapolated { value: best, error_estimate: (best - previous_best).abs(), observed_order })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// λ_h = 1 + 3h² − 5h⁴ + 7h⁶ on h = 0.1, 0.05, 0.025, 0.0125: three eliminations remove every
    /// term (exact to rounding, 1e-14); with three levels the h⁶ remainder is left and is below
    /// the estimate (the h⁴ correction), and the observed order is 2 to 1e-2 (h⁴/h² ≈ 1e-2).
    #[test]
    fn romberg_removes_even_powers() {
        let f = |h: f64| 1.0 + 3.0 * h * h - 5.0 * h.powi(4) + 7.0 * h.powi(6);
        let levels: Vec<f64> = (0..4).map(|i| f(0.1 * 0.5f64.powi(i))).collect();
        let e = richardson_extrapolation(&levels).unwrap();
        assert!((e.value - 1.0).abs() < 1e-14, "{e:?}");
        let three = richardson_extrapolation(&levels[1..]).unwrap();
        assert!((three.value - 1.0).abs() <= three.error_estimate, "{three:?}");
        assert!((three.observed_order - 2.0).abs() < 1e-2, "{three:?}");
        assert!(richardson_extrapolation(&levels[..2]).is_err());
    }
}
