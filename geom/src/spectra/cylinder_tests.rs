//! The Jacobi operator with the H-term on the discrete CMC cylinder of §5.1 against the smooth
//! cylinder: the first test of Q = Q^a − H·Q^V (Prop. 153/154) on a surface with a known spectrum.
//!
//! Setup: radius a = 1, length L = 5π/4, k sectors and 5k/8 rings, so the quads are squares
//! (e = 2π/k) at every k. The vertices are the thesis' p_{j,ℓ} = (cos 2πj/k, sin 2πj/k, eℓ) with
//! the (j,ℓ)–(j+1,ℓ+1) diagonals, so the surface is exactly discrete CMC with
//! H = 1/cos(π/k) (§5.1). Smooth reference: −Δ − 1/a², λ = (πj/L)² + (m² − 1)/a² =
//! 0.64 j² + m² − 1: −0.36, 0.64 (×2), 1.56, 2.56 (×2), 3.64 (×2), …
//!
//! Measured (full 3n × 3n operator, normal modes): k = 8 / 16 / 32 give λ(j=1,m=0) = −0.4827 /
//! −0.3893 / −0.3672 (errors 0.123, 0.029, 0.0072: order 2.07, 2.01), λ(1,1) = 1.2385 / 0.7242 /
//! 0.6583, λ(2,0) = 1.4955 / 1.5937 / 1.5666, λ(2,1) = − / 2.8111 / 2.6175, λ(1,2) = 4.0037 /
//! 4.2079 / 3.7721 (orders 2.0–2.2 between k = 16 and 32).
//!
//! Two findings. (1) H must be the thesis' H of Def. 113 (κ₁ + κ₂ = 1/a), not the geometric mean
//! curvature 1/(2a): with H/2 the operator is −Δ − 1/(2a²) and the m = 0 mode moves to ≈ +0.14
//! (normal-only operator) — checked below. (2) With H ≠ 0 the tangential cluster is not near 0:
//! its lowest eigenvalues are −0.483 / −0.510 / −0.539 at k = 8 / 16 / 32, *below* the physical
//! λ₀ = −0.36, with eigenvectors of normal fraction < 0.5 that do not converge to any smooth
//! mode (the smooth Hessian vanishes on tangential fields at a critical point; these are
//! mesh-scale tangential oscillations on which Q^V's skew H-terms do not cancel). So on a CMC
//! surface the index must be counted over normal modes only ([`index_of`] does), never as the
//! number of negative eigenvalues of S⁻¹Q.

use std::f64::consts::PI;

use super::*;
use crate::mesh::Surface;
use crate::minimal::CmcFit;
use crate::surfaces::cylinder;

const LENGTH: f64 = 5.0 * PI / 4.0;

fn thesis_cylinder(k: usize) -> Surface {
    cylinder(1.0, LENGTH, k, 5 * k / 8).unwrap()
}

/// The normal-mode eigenvalues (normal fraction ≥ ½) of the full operator, ascending.
fn normal_mode_values(s: &Surface, h: f64, count: usize) -> (Vec<f64>, f64) {
    let op = JacobiOperator::new(s, h).unwrap();
    let e = op.dense_spectrum().unwrap();
    let nf = op.normal_fractions(&e);
    let normal =
        e.values.iter().zip(&nf).filter(|(_, &f)| f >= NORMAL_THRESHOLD).map(|(&l, _)| l).take(count).collect();
    (normal, e.values[0])
}

/// §5.1: the fitted constant of Def. 113 equals the thesis' H = 1/(a cos(π/k)) to rounding
/// (1e-13: sums of O(k) terms of size 1), and the residual |∇area − H∇vol| is rounding (1e-13) while ∇area itself is not small (> 1e-3: the surface is not minimal).
#[test]
fn discrete_cylinder_has_thesis_mean_curvature() {
    for k in [3usize, 8, 16, 32] {
        let fit = CmcFit::of(&cylinder(1.0, 2.0, k, 4).unwrap()).unwrap();
        let thesis = 1.0 / (PI / k as f64).cos();
        assert!((fit.mean_curvature - thesis).abs() < 1e-13, "k {k}: {} vs {thesis}", fit.mean_curvature);
        assert!(fit.max_residual < 1e-13 && fit.max_area_gradient > 1e-3, "{fit:?}");
    }
}

/// The normal modes of S⁻¹Q with the thesis' H converge to −Δ − 1/a² at O(h²): observed orders
/// log₂(err₁₆/err₃₂) in [1.8, 2.4] for the five lowest distinct modes (the asymptotic regime is
/// reached at k = 16 for these; k = 8 → 16 is pre-asymptotic for m ≥ 1), and the k = 32 errors
/// below 0.15 · (λ's mode size): |Δλ| ≤ 0.01 for (1,0), 0.025 for (1,1), 0.01 for (2,0), 0.07
/// for (2,1), 0.15 for (1,2), each ~1.1 × the measured error (the constants of C h²).
/// Multiplicity 2 of the m ≥ 1 modes is kept to 1e-9 (the mesh has the k-fold symmetry).
#[test]
fn cmc_cylinder_spectrum_converges_at_second_order() {
    let exact = cylinder_eigenvalue_list(1.0, LENGTH, 7).unwrap();
    // Positions in the normal-mode list of (1,0), (1,1), (2,0), (2,1), (1,2).
    let picks = [0usize, 1, 3, 4, 6];
    let bounds = [0.01, 0.025, 0.01, 0.07, 0.15];
    let (v16, _) =
        normal_mode_values(&thesis_cylinder(16), CmcFit::of(&thesis_cylinder(16)).unwrap().mean_curvature, 7);
    let s32 = thesis_cylinder(32);
    let (v32, lowest32) = normal_mode_values(&s32, CmcFit::of(&s32).unwrap().mean_curvature, 7);
    for (&i, &bound) in picks.iter().zip(&bounds) {
        let (e16, e32) = ((v16[i] - exact[i]).abs(), (v32[i] - exact[i]).abs());
        let order = (e16 / e32).log2();
        assert!((1.8..=2.4).contains(&order), "mode {i}: errors {e16} {e32}, order {order}");
        assert!(e32 < bound, "mode {i}: λ = {} vs {}", v32[i], exact[i]);
    }
    for pair in [(1, 2), (4, 5)] {
        assert!((v32[pair.0] - v32[pair.1]).abs() < 1e-9, "double mode {pair:?}: {v32:?}");
    }
    // Finding (2): the tangential cluster reaches below the physical λ₀ (−0.539 vs −0.367).
    assert!(lowest32 < v32[0] - 0.1, "lowest {lowest32} vs normal {}", v32[0]);
    assert_eq!(index_of(&[v32[0], v32[1]], &[1.0, 1.0], 1e-9), 1);
}

/// Finding (1): passing the geometric mean curvature 1/(2a) instead of Def. 113's 1/a gives the
/// operator −Δ − 1/(2a²), whose (1,0) mode is 0.64 − 0.5 = 0.14 > 0: the normal-only operator at
/// k = 32 gives 0.136 (vs −0.367 with the right H), i.e. the H-term has the scale of Def. 113.
#[test]
fn cmc_cylinder_needs_definition_113_normalization() {
    let s = thesis_cylinder(32);
    let h = CmcFit::of(&s).unwrap().mean_curvature;
    let right = NormalJacobiOperator::new(&s, h).unwrap().dense_spectrum().unwrap().values[0];
    let half = NormalJacobiOperator::new(&s, 0.5 * h).unwrap().dense_spectrum().unwrap().values[0];
    assert!((right - (-0.36)).abs() < 0.01, "{right}");
    assert!((half - 0.14).abs() < 0.01, "{half}");
}
