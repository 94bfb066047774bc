//! Costa portions (§6.5, Fig. 6.9): the planar reference on the torus domain and the discrete
//! surfaces found by normal-gauge Newton.
//!
//! **Forced multiplicities.** The portion is invariant under D₄ = ⟨r, s⟩ (r: z ↦ iz, s: z ↦ z̄;
//! see [`crate::surfaces::costa_portion`]), acting on normal functions by u ↦ ε(σ) u∘σ⁻¹ with
//! the sign ε of N(σz) = ε M_σ N(z); the Jacobi operator (of the smooth and of the exactly
//! symmetric discrete surface) commutes with it. D₄ has four 1-dimensional irreducible
//! representations and one of dimension 2; the centre r² (z ↦ −z, the half-turn about the
//! x₃-axis, ε = +1) lies in the commutator subgroup {1, r²}, so it acts by +1 in every
//! 1-dimensional one and by −1 in the 2-dimensional one. Hence: an eigenvalue whose eigenfunction
//! is odd under the half-turn, u(−z) = −u(z), is (at least) double; one with an even eigenfunction is
//! generically simple. Measured: the index-5 spectrum is λ₀ (even), λ₁ = λ₂ (odd), λ₃, λ₄ (even),
//! and the next pair λ₆ = λ₇ is odd again.
//!
//! **Measured** (planar reference, Richardson of 4/8 intervals): μ₀ changes sign at ρ ≈ 0.206
//! (+0.100 at 0.21, −0.153 at 0.20), the double μ₁ = μ₂ at ρ ≈ 0.134 (+0.280 at 0.15, −0.080 at
//! 0.13), and the two simple μ₃, μ₄ almost together at ρ ≈ 0.079 and 0.078 (+0.0118, +0.0078 at
//! 0.08; −0.144, −0.033 at 0.07): the index runs 0, 1, 3, 5 and never takes the values 2 and 4.
//! μ₅ → 0⁺ as ρ → 0 (0.0227, 0.0079, 0.0048 at ρ = 0.06, 0.04, 0.02), the complete surface's
//! index 5. At ρ = 0.05 the discrete surface on 8 intervals has λ = −1.397, −0.630 (×2), −0.332,
//! −0.028, +0.108 (planar on 8: −1.494, −0.704 (×2), −0.360, −0.088, +0.026).

use super::*;
use crate::minimal::{normal_gauge_critical_point, NewtonOptions};
use crate::surfaces::{costa_portion, CostaSymmetry, WeierstrassData};

fn planar(rho: f64, m: usize, count: usize) -> Vec<f64> {
    let p = costa_portion(rho, m).unwrap();
    planar_jacobi_spectrum_torus(WeierstrassData::Costa, &p.domain, count).unwrap()
}

/// Richardson b + (b − a)/3 of the P1 values on m and 2m (O(h²)).
fn richardson(rho: f64, m: usize, count: usize) -> Vec<f64> {
    let (a, b) = (planar(rho, m, count), planar(rho, 2 * m, count));
    a.iter().zip(&b).map(|(a, b)| b + (b - a) / 3.0).collect()
}

/// The normal-gauge Newton critical point of the portion (residual ≤ 1e-12 × scale asserted),
/// its lowest `count` normal eigenpairs, and the half-turn parity ⟨φ, φ∘σ⟩_S/⟨φ, φ⟩_S ∈ {±1}
/// of each eigenvector (σ: z ↦ −z, ε = +1).
fn discrete(rho: f64, m: usize, count: usize) -> (crate::mesh::Surface, Vec<f64>, Vec<f64>) {
    let p = costa_portion(rho, m).unwrap();
    let c = normal_gauge_critical_point(&p.surface, 0.0, &NewtonOptions::default()).unwrap();
    assert!(*c.residuals.last().unwrap() <= 1e-12 * c.scale && c.residuals.len() <= 8, "{:?}", c.residuals);
    let op = NormalJacobiOperator::new(&c.surface, 0.0).unwrap();
    let pairs = op.spectrum_near(-30.0, count, &crate::linalg::LanczosOptions::default()).unwrap();
    let turn = p.vertex_permutation(CostaSymmetry { quarter_turns: 2, conjugate: false });
    let parity = pairs
        .vectors
        .iter()
        .map(|x| {
            let (mut dot, mut norm) = (0.0, 0.0);
            for (k, &v) in op.interior.vertices.iter().enumerate() {
                let image = op.interior.index[turn[v]].expect("the half-turn maps interior to interior");
                dot += x[k] * x[image];
                norm += x[k] * x[k];
            }
            dot / norm
        })
        .collect();
    (c.surface, pairs.values, parity)
}

/// ρ = 0.15 (index 1). The planar reference on the torus domain converges under refinement
/// (self-convergence orders from 4/8/16, in [1.3, 2.1]; measured 1.41 for μ₀, 1.87 μ₁, 1.81 μ₃,
/// rising to 1.68, 1.94, 1.92 at 8/16/32 and 1.88, 1.98, 1.97 at 16/32/64 — pre-asymptotic on
/// coarse levels, from the core rather than the ends: grading the mesh towards the ends makes it
/// worse, [`crate::surfaces::costa_portion`]'s **Measured**), the 2-dimensional
/// representation forces μ₁ = μ₂ and μ₆ = μ₇ (1e-10 relative; measured ~1e-14), and the discrete
/// minimal surfaces on 8 and 16 intervals converge to the planar 8/16 Richardson values at the
/// same rate: orders in [1.6, 2.3] for the lowest six (measured 1.78, 1.84, 1.84, 1.84, 1.80,
/// 1.98; errors at 16: 0.027, 0.025, …), the independent check of both the torus P1 code and the
/// discrete surface (they share no code beyond the Weierstrass data).
#[test]
fn planar_and_discrete_spectra_converge_together() {
    let (a, b, c) = (planar(0.15, 4, 8), planar(0.15, 8, 8), planar(0.15, 16, 8));
    for k in 0..6 {
        let order = ((a[k] - b[k]) / (b[k] - c[k])).log2();
        assert!((1.3..=2.1).contains(&order), "μ{k}: {order}: {a:?} {b:?} {c:?}");
    }
    for v in [&a, &b, &c] {
        for (i, j) in [(1, 2), (6, 7)] {
            assert!((v[i] - v[j]).abs() < 1e-10 * v[i].abs(), "{v:?}");
        }
        assert_eq!(v.iter().filter(|&&x| x < 0.0).count(), 1, "{v:?}");
    }
    let reference: Vec<f64> = b.iter().zip(&c).map(|(b, c)| c + (c - b) / 3.0).collect();
    let (_, d8, _) = discrete(0.15, 8, 6);
    let (_, d16, _) = discrete(0.15, 16, 6);
    for k in 0..6 {
        let order = ((d8[k] - reference[k]) / (d16[k] - reference[k])).abs().log2();
        assert!((1.6..=2.3).contains(&order), "λ{k}: {order}: {} {} vs {}", d8[k], d16[k], reference[k]);
        assert!((d16[k] - reference[k]).abs() < 0.04, "λ{k}: {} vs {}", d16[k], reference[k]);
    }
}

/// Where the negative eigenvalues appear as the portion grows (planar 4/8 Richardson, whose
/// error is ≲ 1e-2 here; crossings in the module doc): index 0 at ρ = 0.21, 1 at 0.2 (μ₀ = 0
/// near ρ ≈ 0.206), 3 at 0.13 (the double μ₁ = μ₂ crosses near 0.134), 5 at 0.07 (the simple μ₃
/// and μ₄ cross together near 0.079) and still 5 at 0.03, where μ₅ ∈ (0, 0.02) (→ 0⁺ as ρ → 0:
/// the complete surface has index 5; measured 0.0227, 0.0079, 0.0048 at 0.06, 0.04, 0.02).
#[test]
fn index_grows_to_five_with_the_portion() {
    for (rho, index) in [(0.21, 0), (0.2, 1), (0.13, 3), (0.07, 5), (0.03, 5)] {
        let r = richardson(rho, 4, 7);
        assert_eq!(r.iter().filter(|&&l| l < 0.0).count(), index, "ρ = {rho}: {r:?}");
        if rho == 0.03 {
            assert!(r[5] > 0.0 && r[5] < 0.02, "{r:?}");
        }
    }
}
/// The discrete minimal Costa portion ρ = 0.05 (normal-gauge Newton, residual ≤ 1e-12 × scale):
/// certified index 5 (one LBLᵀ inertia count of the normal pencil), λ₁ = λ₂ and λ₆ = λ₇ to 1e-10
/// relative with half-turn-odd eigenvectors (parity −1 to 1e-8; measured to 3e-15), the simple
/// λ₀, λ₃, λ₄, λ₅ even (+1): the multiplicities the symmetry forces (module doc).
#[test]
fn discrete_costa_has_index_five_and_forced_pairs() {
    let (surface, d, parity) = discrete(0.05, 8, 8);
    let index = JacobiPencil::new(&surface, 0.0, OperatorChoice::Normal).unwrap().index(1e-9).unwrap();
    assert!(index.certified && index.below == 5, "{index:?}");
    for (i, j) in [(1, 2), (6, 7)] {
        assert!((d[i] - d[j]).abs() < 1e-10 * d[i].abs(), "{d:?}");
        assert!((parity[i] + 1.0).abs() < 1e-8 && (parity[j] + 1.0).abs() < 1e-8, "{parity:?}");
    }
    for k in [0, 3, 4, 5] {
        assert!((parity[k] - 1.0).abs() < 1e-8, "{parity:?}");
    }
    assert!(d[4] < 0.0 && d[5] > 0.0, "{d:?}");
}
