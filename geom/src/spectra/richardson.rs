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
//!
//! **Zeros of an extrapolated eigenvalue** ([`extrapolated_root`]; the critical cut-offs of the
//! trinoid and Costa portions, where a reference eigenvalue μ_k(ρ) changes sign and the index
//! grows). Brent's bracketing method (secant and inverse quadratic steps safeguarded by
//! bisection) on ρ ↦ T(ρ), each evaluation a Romberg value over the same levels. T is a smooth
//! function of ρ when the meshes are smooth maps of ρ, and it differs from μ_k by an error e(ρ)
//! of the size of its estimate, so the zero ρ̂ of T differs from the zero ρ* of μ_k by
//!
//! ```text
//! |ρ̂ − ρ*| ≈ |e(ρ̂)| / |μ_k′(ρ̂)|   (first order in e; the slope is the secant through the two
//!                                   evaluations nearest ρ̂)
//! ```
//!
//! to which the bracket's own width (the root-finder's tolerance) is added.

use crate::conjugation::brent_root;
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

/// A zero ρ̂ of an extrapolated value T(ρ) with its error estimate (module doc).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ExtrapolatedRoot {
    /// ρ̂.
    pub root: f64,
    /// propagated + tolerance: the estimate of |ρ̂ − ρ*|.
    pub error_estimate: f64,
    /// |e(ρ̂)| / |T′(ρ̂)|: the extrapolation error carried through the root.
    pub propagated_error: f64,
    /// The Romberg error estimate |e| of T at the evaluation nearest ρ̂.
    pub value_error: f64,
    /// T′(ρ̂) by the secant through the two evaluations nearest ρ̂.
    pub slope: f64,
    /// Observed order of the raw levels at the evaluation nearest ρ̂.
    pub observed_order: f64,
    /// Width of the final bracket (the root-finder's tolerance).
    pub tolerance: f64,
    /// Evaluations of T (each a Romberg extrapolation over every level).
    pub evaluations: usize,
}

/// The zero of `value(ρ)` (a Romberg extrapolation at each ρ) in `bracket`, where it changes sign,
/// by Brent's method to a bracket of width `tolerance`, with the error of the extrapolation
/// propagated through it (module doc). Errors: a bracket without sign change, no convergence within
/// `max_evaluations`, or an error of `value`.
pub fn extrapolated_root(
    mut value: impl FnMut(f64) -> Result<Extrapolated>,
    bracket: [f64; 2],
    tolerance: f64,
    max_evaluations: usize,
) -> Result<ExtrapolatedRoot> {
    let mut evaluated: Vec<(f64, Extrapolated)> = Vec::new();
    let found = brent_root(
        |x| {
            let e = value(x)?;
            evaluated.push((x, e));
            Ok(e.value)
        },
        bracket[0],
        bracket[1],
        tolerance,
        max_evaluations,
    )?;
    let root = found.x;
    evaluated.sort_by(|a, b| (a.0 - root).abs().total_cmp(&(b.0 - root).abs()));
    let (x0, nearest) = evaluated[0];
    // The second point of the secant: the nearest one that is not a rounding-level neighbour
    // (the last Brent steps are `tolerance` apart, where the eigenvalues' own solver tolerance
    // would dominate the difference quotient).
    let spread = 1e-3 * (bracket[1] - bracket[0]).abs();
    let &(x1, other) = evaluated[1..].iter().find(|(x, _)| (x - x0).abs() >= spread).unwrap_or(&evaluated[1]);
    let slope = (other.value - nearest.value) / (x1 - x0);
    let propagated_error = nearest.error_estimate / slope.abs();
    Ok(ExtrapolatedRoot {
        root,
        error_estimate: propagated_error + tolerance,
        propagated_error,
        value_error: nearest.error_estimate,
        slope,
        observed_order: nearest.observed_order,
        tolerance,
        evaluations: found.evaluations,
    })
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

    /// A family T_h(ρ) = (ρ − 0.3)(1 + ρ) + 3ρh² − 5h⁴ + 40h⁶ (the h-expansion of a P1 eigenvalue
    /// whose limit vanishes at ρ* = 0.3): four levels remove h², h⁴, h⁶ exactly, so the root is ρ*
    /// to the bracket tolerance and the secant slope is T′(0.3) = 1.3 (to the secant's spread);
    /// with three levels the h⁶ remainder shifts the root, and the propagated estimate (the h⁴
    /// correction over |T′|, larger than the remainder) bounds the shift.
    #[test]
    fn root_of_an_extrapolated_value_carries_its_error() {
        let level =
            |rho: f64, h: f64| (rho - 0.3) * (1.0 + rho) + 3.0 * rho * h * h - 5.0 * h.powi(4) + 40.0 * h.powi(6);
        let at = |levels: usize| {
            move |rho: f64| {
                let v: Vec<f64> = (0..levels).map(|i| level(rho, 0.2 * 0.5f64.powi(i as i32))).collect();
                richardson_extrapolation(&v)
            }
        };
        let exact = extrapolated_root(at(4), [0.2, 0.4], 1e-10, 40).unwrap();
        assert!((exact.root - 0.3).abs() < 1e-9, "{exact:?}");
        // The secant's second point is the nearest evaluation ≥ 1e-3 of the bracket away (here
        // 0.0077), so the slope is T′(0.3) = 1.3 up to T″·d = 2d: a few per cent, enough for an
        // error estimate.
        assert!((exact.slope - 1.3).abs() < 0.05, "T′(0.3) = 1.3: {exact:?}");
        let three = extrapolated_root(at(3), [0.2, 0.4], 1e-10, 40).unwrap();
        assert!((three.root - 0.3).abs() <= three.error_estimate, "{three:?}");
        assert!(three.propagated_error > 1e-6, "the h⁴ remainder is seen: {three:?}");
        assert!(extrapolated_root(at(3), [0.35, 0.4], 1e-10, 40).is_err(), "no sign change");
    }
}
