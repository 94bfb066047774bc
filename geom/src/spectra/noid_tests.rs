//! Jorge–Meeks n-noid portions (§6.5, Fig. 6.8): the doubled planar reference and the discrete
//! surfaces found by normal-gauge Newton.
//!
//! The n = 2 member is a catenoid (g = w, ends ±1; X₁ = ¼ ln(|w + 1|/|w − 1|), waist ¼): the
//! cut-off circles |w ∓ c| = ρ are the Apollonian circles of ±1 (c² − ρ² = 1), i.e. the
//! parallels y = ±y₁, y₁ = ln((1 + c − ρ)/(1 − c + ρ)), of the unit catenoid scaled by ¼, so its
//! spectrum is 16× the Sturm–Liouville spectrum of Lemma 150 on [−y₁, y₁] — an independent
//! reference for the whole pipeline (closed form, mesh, doubling, mixed conditions).
//!
//! Measured, trinoid planar reference (Richardson of 16/32 grid intervals): as ρ ↓ 0, λ₀ →
//! −22.786, λ₁ = λ₂ → −15.464 and λ₃ → 0⁺ (0.632, 0.129, 0.0172 at ρ = 0.1, 0.05, 0.02); λ₀
//! changes sign at ρ ≈ 0.487 (−1.054 at 0.48, +1.826 at 0.50) and the double λ₁ at ρ ≈ 0.405
//! (−0.653 at 0.40, +1.972 at 0.42): index 0, 1, 3 for ρ > 0.487, 0.405 < ρ < 0.487, ρ < 0.405.
//! λ₁/λ₀ decreases from 0.679 (ρ → 0) through the thesis' 1.31/3.79 = 0.346 at ρ ≈ 0.362, where
//! λ₃/|λ₀| = 0.76, far from the thesis' 0.014/3.79 = 0.0037 (reached only near ρ ≈ 0.04, where
//! λ₁/λ₀ = 0.679): no cut-off of this symmetric family reproduces the thesis' four values at
//! any scale.

use super::*;
use crate::minimal::{normal_gauge_critical_point, NewtonOptions};
use crate::surfaces::{noid_portion, WeierstrassData};

fn doubled(n: usize, rho: f64, m: usize, count: usize) -> Vec<f64> {
    let p = noid_portion(n, rho, m).unwrap();
    planar_jacobi_spectrum_doubled(WeierstrassData::JorgeMeeks { ends: n }, &p.lower, &p.mirror, count).unwrap()
}

/// Richardson b + (b − a)/3 of the P1 values on m and 2m intervals (O(h²)).
fn richardson(n: usize, rho: f64, m: usize, count: usize) -> Vec<f64> {
    let (a, b) = (doubled(n, rho, m, count), doubled(n, rho, 2 * m, count));
    a.iter().zip(&b).map(|(a, b)| b + (b - a) / 3.0).collect()
}

/// The Newton critical point of the portion (asserting its normal residual ≤ 1e-12 × scale)
/// and its lowest `count` normal eigenvalues.
fn discrete(n: usize, rho: f64, m: usize, count: usize) -> (crate::mesh::Surface, Vec<f64>) {
    let p = noid_portion(n, rho, m).unwrap();
    let c = normal_gauge_critical_point(&p.surface, 0.0, &NewtonOptions::default()).unwrap();
    assert!(*c.residuals.last().unwrap() <= 1e-12 * c.scale && c.residuals.len() <= 6, "{:?}", c.residuals);
    let solver = SolverChoice::Sparse { sigma: -30.0, count };
    let values = compute_spectrum(&c.surface, 0.0, OperatorChoice::Normal, solver).unwrap().values;
    (c.surface, values)
}

/// n = 2, ρ = 0.5: the doubled planar P1 spectrum converges to 16× the catenoid's Sturm–Liouville
/// values (m = 0, 1, 0, 1, 1 modes: −5.4637, 6.7579 (double), 31.006, 39.592 (double)) at
/// order 2 (measured λ₀ errors 0.0496, 0.0126, 0.0032 at 8/16/32: orders 1.98, 1.99), and the
/// Richardson value of 16/32 is within 3e-5 relative of every one of the six (measured ≤ 1.2e-5;
/// P1 error O(h⁴) after extrapolation).
#[test]
fn doubled_planar_reference_reproduces_the_catenoid() {
    let rho = 0.5f64;
    let c = (1.0 + rho * rho).sqrt();
    let y1 = ((1.0 + c - rho) / (1.0 - c + rho)).ln();
    let exact: Vec<f64> = catenoid_eigenvalues(-y1, y1, 2, 2)
        .unwrap()
        .iter()
        .flat_map(|m| std::iter::repeat_n(16.0 * m.lambda, m.multiplicity))
        .take(6)
        .collect();
    let (p8, p16, p32) = (doubled(2, rho, 8, 6), doubled(2, rho, 16, 6), doubled(2, rho, 32, 6));
    for pair in [(&p8, &p16), (&p16, &p32)] {
        let order = ((pair.0[0] - exact[0]) / (pair.1[0] - exact[0])).log2();
        assert!((1.9..=2.1).contains(&order), "{order}: {p8:?} {p16:?} {p32:?} vs {exact:?}");
    }
    for (k, e) in exact.iter().enumerate() {
        let r = p32[k] + (p32[k] - p16[k]) / 3.0;
        assert!((r - e).abs() < 3e-5 * e.abs(), "λ{k}: {r} vs {e}");
    }
}

/// n = 2, ρ = 0.5: the discrete catenoid portion found by Newton converges to the same
/// Sturm–Liouville values at O(h²): λ₀ = −4.8293, −5.3105 at 8/16 intervals (errors 0.634,
/// 0.153 against −5.4637: order 2.05); order in [1.8, 2.3].
#[test]
fn discrete_catenoid_portion_converges_to_sturm_liouville() {
    let rho = 0.5f64;
    let c = (1.0 + rho * rho).sqrt();
    let y1 = ((1.0 + c - rho) / (1.0 - c + rho)).ln();
    let exact = 16.0 * catenoid_eigenvalues(-y1, y1, 0, 1).unwrap()[0].lambda;
    let (e8, e16) = ((discrete(2, rho, 8, 2).1[0] - exact).abs(), (discrete(2, rho, 16, 2).1[0] - exact).abs());
    let order = (e8 / e16).log2();
    assert!((1.8..=2.3).contains(&order) && e16 < 0.2, "{e8} {e16}");
}

/// The trinoid portion ρ = 0.3: certified index 3 (one LBLᵀ inertia count of the normal pencil),
/// λ₁ = λ₂ to 1e-10 relative (measured 1e-14: the mesh has the exact 3-fold symmetry, whose
/// 2-dimensional real representations force the double eigenvalue), λ₃ > 0; the discrete λ₀ and
/// λ₁ converge to the planar reference at O(h²) (measured λ₀ = −17.884 / −18.47x at 8 / 16
/// against the Richardson −18.661; orders in [1.7, 2.4]).
#[test]
fn trinoid_has_index_three_and_double_second_eigenvalue() {
    let reference = richardson(3, 0.3, 16, 4);
    let (s8, d8) = discrete(3, 0.3, 8, 6);
    let (_, d16) = discrete(3, 0.3, 16, 6);
    let index = JacobiPencil::new(&s8, 0.0, OperatorChoice::Normal).unwrap().index(1e-9).unwrap();
    assert!(index.certified && index.below == 3, "{index:?}");
    for d in [&d8, &d16] {
        assert!((d[1] - d[2]).abs() < 1e-10 * d[1].abs() && d[2] < 0.0 && d[3] > 0.0, "{d:?}");
    }
    assert!((reference[1] - reference[2]).abs() < 1e-10 * reference[1].abs(), "{reference:?}");
    for k in [0, 1, 3] {
        let order = ((d8[k] - reference[k]) / (d16[k] - reference[k])).abs().log2();
        assert!((1.7..=2.4).contains(&order), "λ{k}: {} {} vs {}", d8[k], d16[k], reference[k]);
    }
}

/// Where the negative eigenvalues appear (planar reference, 8/16 Richardson, whose error at
/// these cut-offs is ~1e-2 against the 16/32 values quoted in the module doc): index 0 at
/// ρ = 0.55, 1 at ρ = 0.45, 3 at ρ = 0.35 and at ρ = 0.05, where λ₃ ∈ (0, 0.2) (→ 0 as ρ → 0;
/// 16/32 value 0.129).
#[test]
fn trinoid_index_grows_with_the_portion() {
    for (rho, index) in [(0.55, 0), (0.45, 1), (0.35, 3), (0.05, 3)] {
        let r = richardson(3, rho, 8, 4);
        assert_eq!(r.iter().filter(|&&l| l < 0.0).count(), index, "ρ = {rho}: {r:?}");
    }
    let r = richardson(3, 0.05, 8, 4);
    assert!(r[3] > 0.0 && r[3] < 0.2, "{r:?}");
}

/// Levenberg–Marquardt with every vertex free (geom::minimal::full_critical_point), started at
/// the normal-gauge critical point of the trinoid portion ρ = 0.3 on 6 intervals: converges to
/// max|∇area| ≤ 1e-12 × scale (the bar; measured 2.4e-15 after 22 steps; the normal
/// gauge alone leaves ~1e-3 × scale), the vertices sliding tangentially by ≤ 0.1 (measured
/// 0.084, half an edge), and on that fully critical surface the *full* 3n operator has
/// certified index 3 with λ₁ = λ₂ (1e-8 relative) and its tangential cluster ≥ 0 (lowest
/// measured +0.068). Not reached: on 12 intervals the same iteration is still at 1.4e-5 after
/// 60 steps (the tangential cluster flattens like h²), so the experiments use it on coarse meshes.
#[test]
fn full_newton_reaches_a_fully_critical_trinoid() {
    let p = noid_portion(3, 0.3, 6).unwrap();
    let opts = NewtonOptions { tolerance: 1e-12, max_steps: 40 };
    let c = normal_gauge_critical_point(&p.surface, 0.0, &opts).unwrap();
    let f = crate::minimal::full_critical_point(&c.surface, 0.0, &opts).unwrap();
    assert!(*f.residuals.last().unwrap() <= 1e-12 * f.scale && f.max_displacement < 0.1, "{:?}", f.residuals);
    let index = JacobiPencil::new(&f.surface, 0.0, OperatorChoice::Full).unwrap().index(1e-9).unwrap();
    assert!(index.certified && index.below == 3, "{index:?}");
    let solver = SolverChoice::Sparse { sigma: -30.0, count: 6 };
    let v = compute_spectrum(&f.surface, 0.0, OperatorChoice::Full, solver).unwrap().values;
    assert!((v[1] - v[2]).abs() < 1e-8 * v[1].abs() && v[3] > 0.0, "{v:?}");
}
