//! Enneper's surface X(w), |w| < r (classical scale, f = 2, g = w): the planar reference spectrum
//! and the spectrum of discrete surfaces found by normal-gauge Newton (§6.5, Fig. 6.7).
//!
//! Measured (ring disk, base 8): planar P1 μ₀ at r = 1 for 8 / 16 / 32 / 64 rings: 2.285e-2,
//! 5.085e-3, 1.195e-3, 2.917e-4 (→ 0, ratios 4.49, 4.25, 4.10); at r = 1.2: −0.73637, −0.75184,
//! −0.75523, −0.75601 (Richardson −0.75627) and the double μ₁ = 2.80142, 2.73987, 2.72515,
//! 2.72151 (Richardson 2.72030). Discrete surfaces (normal-only operator on the gauge-critical
//! surface): r = 1.2, 8 / 16 rings: μ₀ = −0.68447 / −0.73990, μ₁ = 2.87973 / 2.75897 (errors
//! against the Richardson values 0.0718 / 0.0164 and 0.159 / 0.0387: order 2.1 and 2.0).

use super::*;
use crate::minimal::{normal_gauge_critical_point, CmcFit, NewtonOptions};
use crate::surfaces::{weierstrass_surface, ParameterDomain, WeierstrassData};

fn planar(r: f64, rings: usize, count: usize) -> Vec<f64> {
    planar_jacobi_spectrum(WeierstrassData::Enneper, &ParameterDomain::disk(r, rings, 8).unwrap(), count).unwrap()
}

/// r = 1 is exactly critical: the Jacobi field ⟨N, e₃⟩ = (|w|² − 1)/(|w|² + 1) vanishes on
/// |w| = 1, so μ₀(1) = 0. The P1 values 2.3e-2, 5.1e-3, 1.2e-3 (8 / 16 / 32 rings) decrease at
/// observed order log₂ ∈ [1.9, 2.3] (measured 2.17, 2.09) and are below 1.5e-3 at 32 rings
/// (1.1 × the measured 1.195e-3). Index 0 for r = 0.8 (μ₀ > 0.5), 1 for r = 1.2 (μ₀ < −0.7 < 0 <
/// μ₁); μ₁ is double (the mesh keeps the symmetry w ↦ iw), equal to 1e-9 relative.
#[test]
fn enneper_planar_reference_is_critical_at_unit_radius() {
    let mu: Vec<f64> = [8, 16, 32].iter().map(|&n| planar(1.0, n, 1)[0]).collect();
    for pair in mu.windows(2) {
        let order = (pair[0] / pair[1]).log2();
        assert!((1.9..=2.3).contains(&order), "{mu:?}");
    }
    assert!(mu.iter().all(|&m| m > 0.0) && mu[2] < 1.5e-3, "{mu:?}");
    assert!(planar(0.8, 16, 1)[0] > 0.5);
    let over = planar(1.2, 16, 3);
    assert!(over[0] < -0.7 && over[1] > 0.0, "{over:?}");
    assert!((over[1] - over[2]).abs() < 1e-9 * over[1], "{over:?}");
}

/// Normal-gauge Newton on the sampled Enneper disk: quadratic convergence to
/// max|⟨N⁰, ∇area⟩| ≤ 1e-12 × scale (measured 6e-16 after 3 steps at r = 1.2), the boundary
/// untouched, displacements of the order of the sampling error (< 1e-2 of a diameter ~ 3), and
/// the index of the result is 0 for r = 0.8 and 1 for r = 1.2 (normal-only operator; the
/// full 3n operator at a gauge-critical surface has tangential modes far below 0, as expected of
/// a Hessian away from a tangential critical point, so its normal modes are read via the
/// normal-only pencil).
#[test]
fn normal_gauge_newton_finds_stable_and_unstable_enneper() {
    for (r, index) in [(0.8, 0), (1.2, 1)] {
        let s = weierstrass_surface(WeierstrassData::Enneper, &ParameterDomain::disk(r, 8, 8).unwrap()).unwrap();
        let c = normal_gauge_critical_point(&s, 0.0, &NewtonOptions::default()).unwrap();
        let res = &c.residuals;
        assert!(*res.last().unwrap() <= 1e-12 * c.scale && res.len() <= 6, "{res:?}");
        // Quadratic: each residual at most 10·(previous)²/first, until the rounding floor (~1e-15).
        for w in res.windows(2).filter(|w| w[1] > 1e-14) {
            assert!(w[1] < 10.0 * w[0] * w[0] / res[0], "{res:?}");
        }
        for v in 0..s.mesh.vertex_count() {
            let moved = (s.positions[v] - c.surface.positions[v]).length();
            assert!(if s.mesh.is_boundary_vertex(v) { moved == 0.0 } else { moved < 1e-2 });
        }
        let fit = CmcFit::of(&c.surface).unwrap();
        assert!(fit.max_area_gradient < 1e-2 && c.tangential_residual < 1e-2, "{fit:?}");
        let normal = NormalJacobiOperator::new(&c.surface, 0.0).unwrap().dense_spectrum().unwrap();
        assert_eq!(index_of(&normal.values, &vec![1.0; normal.values.len()], 1e-9), index, "r {r}");
    }
}

/// The discrete spectrum converges to the planar reference at O(h²): r = 1.2, 8 and 16 rings,
/// against the Richardson extrapolation of the planar 32/64-ring values (its own error ~1e-4, from
/// the measured 4.1 ratio, 20× below the 16-ring discrete error). Observed orders of μ₀ and the
/// double μ₁ in [1.8, 2.4]; 16-ring errors below 0.02 and 0.045 (1.2 × measured).
#[test]
fn discrete_enneper_converges_to_planar_reference() {
    let (p32, p64) = (planar(1.2, 32, 2), planar(1.2, 64, 2));
    let reference: Vec<f64> = p32.iter().zip(&p64).map(|(a, b)| b + (b - a) / 3.0).collect();
    let discrete = |rings: usize| {
        let s = weierstrass_surface(WeierstrassData::Enneper, &ParameterDomain::disk(1.2, rings, 8).unwrap()).unwrap();
        let c = normal_gauge_critical_point(&s, 0.0, &NewtonOptions::default()).unwrap();
        NormalJacobiOperator::new(&c.surface, 0.0).unwrap().dense_spectrum().unwrap().values
    };
    let (d8, d16) = (discrete(8), discrete(16));
    for (i, bound) in [(0usize, 0.02), (1, 0.045)] {
        let (e8, e16) = ((d8[i] - reference[i]).abs(), (d16[i] - reference[i]).abs());
        let order = (e8 / e16).log2();
        assert!((1.8..=2.4).contains(&order), "μ{i}: {} {} vs {}", d8[i], d16[i], reference[i]);
        assert!(e16 < bound, "μ{i}: {} vs {}", d16[i], reference[i]);
    }
}

/// Bad input is a typed error: non-finite H, a surface without interior vertex, an n-noid with
/// n < 2, an end (w = 1 for the trinoid) on the domain, more eigenvalues than unknowns.
#[test]
fn gallery_inputs_are_validated() {
    let s = weierstrass_surface(WeierstrassData::Enneper, &ParameterDomain::disk(0.5, 2, 6).unwrap()).unwrap();
    assert!(normal_gauge_critical_point(&s, f64::NAN, &NewtonOptions::default()).is_err());
    let single = crate::mesh::Surface::new(s.positions[..3].to_vec(), vec![[0, 1, 2]]).unwrap();
    assert!(normal_gauge_critical_point(&single, 0.0, &NewtonOptions::default()).is_err());
    assert!(CmcFit::of(&single).is_err());
    let unit = ParameterDomain::disk(1.0, 2, 6).unwrap();
    assert!(weierstrass_surface(WeierstrassData::JorgeMeeks { ends: 1 }, &unit).is_err());
    assert!(weierstrass_surface(WeierstrassData::JorgeMeeks { ends: 3 }, &unit).is_err());
    assert!(planar_jacobi_spectrum(WeierstrassData::JorgeMeeks { ends: 3 }, &unit, 1).is_err());
    assert!(planar_jacobi_spectrum(WeierstrassData::Enneper, &unit, 100).is_err());
}
