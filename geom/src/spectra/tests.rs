//! Thesis §6.5 reproductions and cross-checks between the dense, sparse and normal-only paths.
//!
//! The square: [0, π]² (the thesis' "0 ≤ x ≤ π, 0 ≤ y ≤ π", so μ_{m,n} = m² + n²) with an n × n
//! grid cut lower-left to upper-right. The discrete values 2.022, 5.094, 5.148, … are reproduced
//! to all printed digits (the P1 eigenvalues lie above m² + n², and ll_ur breaks the x ↔ y
//! degeneracy of (1, 2)/(2, 1) into 5.094 and 5.148).
//!
//! The catenoid: k = 14 meridians, 11 rings, boundary rings at z = ±1.91, r = 1 (vertices on
//! x = cosh(a z), Thm 107) gives 126 interior vertices and exactly one negative eigenvalue
//! λ₀ = −0.5353, within 0.4 % of the smooth −0.5375 of y ∈ [−1.91, 1.91]. The thesis prints
//! −0.542 for its discrete catenoid; no variant we tried reproduces that third digit: the other
//! diagonal (−0.5353), alternating diagonals (−0.5364), boundary at a·z = ±1.91 (−0.5313), or
//! k = 9 with 16 rings (−0.5895). Matching −0.542 with this construction needs the boundary at
//! z ≈ ±2.0, where the smooth value is itself ≈ −0.548, so the thesis' discrete surface was most
//! likely built with different (unstated) parameters. We therefore test the thesis' two-digit
//! claim (≈ −0.54, a single negative eigenvalue) and closeness to the smooth value, not −0.542.

use std::f64::consts::PI;

use super::*;
use crate::linalg::LanczosOptions;
use crate::surfaces::{discrete_catenoid, rectangle_grid, DiagonalPattern, DiscreteCatenoidParams};

fn thesis_square() -> JacobiOperator {
    let s = rectangle_grid(PI, PI, 15, 15, DiagonalPattern::LowerLeftUpperRight).unwrap();
    JacobiOperator::new(&s, 0.0).unwrap()
}

fn thesis_catenoid() -> JacobiOperator {
    let c = discrete_catenoid(&DiscreteCatenoidParams::symmetric(14, 11, 1.91, 1.0).unwrap()).unwrap();
    JacobiOperator::new(&c, 0.0).unwrap()
}

/// Thesis §6.5, n = 15: 588 eigenvalues, λ₀..λ₃₉₁ = 0 with tangential eigenvectors, λ₃₉₂.. = 2.022,
/// 5.094, 5.148, 8.347, 10.434, 10.445 with normal eigenvectors. Tolerances: |λ| < 1e-9 for "zero"
/// (rounding of a 588 × 588 solve is ~1e-13); ±5e-4 for the thesis' 3-decimal rounding; normal
/// fraction 1 − 1e-10 / 1e-10 because a flat mesh decouples normal and tangential exactly.
#[test]
fn square_n15_reproduces_thesis() {
    let op = thesis_square();
    assert_eq!(op.dim(), 588);
    let e = op.dense_spectrum().unwrap();
    let nf = op.normal_fractions(&e);
    assert_eq!(e.values.iter().filter(|v| v.abs() < 1e-9).count(), 392);
    assert!(e.values.iter().all(|&v| v > -1e-9), "no negative eigenvalue");
    for j in 0..392 {
        assert!(e.values[j].abs() < 1e-9 && nf[j] < 1e-10, "λ_{j} = {} nf {}", e.values[j], nf[j]);
    }
    let thesis = [2.022, 5.094, 5.148, 8.347, 10.434, 10.445];
    for (i, &t) in thesis.iter().enumerate() {
        let j = 392 + i;
        assert!((e.values[j] - t).abs() < 5e-4, "λ_{j} = {} vs thesis {t}", e.values[j]);
        assert!(nf[j] > 1.0 - 1e-10);
    }
    assert_eq!(index_of(&e.values, &nf, 1e-9), 0);
}

/// On the flat square the normal-only pencil is the P1 Dirichlet problem itself, so its spectrum
/// equals the nonzero third of the full spectrum (1e-10), and the sparse shift-invert path on it
/// agrees with the dense path (1e-10).
#[test]
fn square_normal_operator_equals_normal_spectrum() {
    let op = thesis_square();
    let full = op.dense_spectrum().unwrap();
    let normal = NormalJacobiOperator::from_full(&op);
    assert_eq!(normal.dim(), 196);
    let dense = normal.dense_spectrum().unwrap();
    for (a, b) in dense.values.iter().zip(&full.values[392..]) {
        assert!((a - b).abs() < 1e-10 * b, "{a} vs {b}");
    }
    let sparse = normal.spectrum_near(0.0, 8, &LanczosOptions::default()).unwrap();
    for (a, b) in sparse.values.iter().zip(&dense.values) {
        assert!((a - b).abs() < 1e-10 * b, "{a} vs {b}");
    }
}

/// Thesis §6.5 catenoid: 126 interior vertices, a 378 × 378 operator, exactly one negative
/// eigenvalue, normal, ≈ −0.54; within 3e-3 of the smooth λ₀ = −0.5375 (O(h²) discretization error
/// at this resolution; see the module comment about the thesis' −0.542).
#[test]
fn catenoid_thesis_case_has_index_one() {
    let op = thesis_catenoid();
    assert_eq!(op.dim(), 378);
    let e = op.dense_spectrum().unwrap();
    let nf = op.normal_fractions(&e);
    assert_eq!(e.values.iter().filter(|&&v| v < 0.0).count(), 1);
    assert_eq!(index_of(&e.values, &nf, 1e-9), 1);
    assert!(nf[0] > 0.99, "λ₀'s eigenvector is normal: {}", nf[0]);
    assert!((e.values[0] - (-0.54)).abs() < 0.01, "λ₀ = {}", e.values[0]);
    let smooth = catenoid_eigenvalues(-1.91, 1.91, 0, 1).unwrap()[0].lambda;
    assert!((e.values[0] - smooth).abs() < 3e-3, "λ₀ = {} vs smooth {smooth}", e.values[0]);
}

/// Dense and sparse paths agree on the full 3n × 3n catenoid operator: the 10 eigenpairs nearest
/// σ = −1 (λ₀ and the lowest tangential cluster) to 1e-9 relative (Lanczos tolerance 1e-12 on
/// 1/(λ − σ)), with S-residuals ‖Qx − λSx‖ small.
#[test]
fn catenoid_dense_and_sparse_agree() {
    let op = thesis_catenoid();
    let dense = op.dense_spectrum().unwrap();
    let sparse = op.spectrum_near(-1.0, 10, &LanczosOptions::default()).unwrap();
    for (a, b) in sparse.values.iter().zip(&dense.values) {
        assert!((a - b).abs() < 1e-9 * (1.0 + b.abs()), "{a} vs {b}");
    }
    let normal = NormalJacobiOperator::from_full(&op);
    let nd = normal.dense_spectrum().unwrap();
    let ns = normal.spectrum_near(-1.0, 5, &LanczosOptions::default()).unwrap();
    for (a, b) in ns.values.iter().zip(&nd.values) {
        assert!((a - b).abs() < 1e-9 * (1.0 + b.abs()), "normal-only {a} vs {b}");
    }
    // Rayleigh–Ritz on the normal subspace: λ₀(normal) ≥ λ₀(full), and it stays negative.
    assert!(nd.values[0] >= dense.values[0] - 1e-12 && nd.values[0] < 0.0);
}
