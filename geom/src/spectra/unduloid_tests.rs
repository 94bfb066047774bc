//! The Jacobi operator with the H-term on discrete unduloids (thesis §5.1 Delaunay surfaces)
//! against the smooth unduloid: the second surface with a known spectrum after the cylinder.
//!
//! Setup: the smooth unduloid (n, B) sampled on k sectors × round(2τk/2π) rings over the portion
//! t ∈ [−τ, τ] of the conformal meridian, moved to a discrete CMC surface with the same
//! boundary by normal-gauge Newton at the smooth H = 2/(n + B) (Def. 113), and the normal-only
//! pencil of Q = Q^a − H Q^V (Prop. 153/154; normal modes only, see `cylinder_tests`) against
//! the Sturm–Liouville spectrum of −Δ − |A|² per angular mode ([`unduloid_eigenvalues`]).

use std::f64::consts::TAU;

use super::*;
use crate::mesh::Surface;
use crate::minimal::{normal_gauge_critical_point, NewtonOptions};
use crate::surfaces::Unduloid;

/// The discrete CMC portion at k sectors and its H.
fn discrete_unduloid(u: &Unduloid, tau: f64, k: usize) -> Surface {
    let rings = (2.0 * tau * k as f64 / TAU).round() as usize;
    let start = u.sample(-tau, tau, k, rings).unwrap();
    normal_gauge_critical_point(&start, u.mean_curvature(), &NewtonOptions::default()).unwrap().surface
}

/// The lowest `count` eigenvalues of the normal pencil.
fn normal_values(s: &Surface, h: f64, count: usize) -> Vec<f64> {
    let mut v = NormalJacobiOperator::new(s, h).unwrap().dense_spectrum().unwrap().values;
    v.truncate(count);
    v
}

/// The smooth reference list, multiplicity expanded.
fn reference(u: &Unduloid, tau: f64, count: usize) -> Vec<f64> {
    let modes = unduloid_eigenvalues(u, -tau, tau, 4, 4, false).unwrap();
    modes.iter().flat_map(|m| std::iter::repeat_n(m.lambda, m.multiplicity)).take(count).collect()
}

/// n/B = 0.5, 0.8 of a period: the six lowest normal eigenvalues converge to the smooth ones
/// at O(h²). Measured errors k = 16 / 32: 2.79e-2 / 6.98e-3 (λ₀ = −0.7993), 4.54e-2 / 1.21e-2
/// (m = 1, double), 5.09e-2 / 1.28e-2 (j = 2, m = 0), 1.76e-1 / 4.64e-2 (m = 2, double, λ = 2.37):
/// orders 1.90–2.00. Asserted: orders in [1.7, 2.5], k = 32 errors below 3 % of max(1, |λ|), the
/// double modes (m ≥ 1) double to 1e-9 (the mesh has the k-fold symmetry), index 1 as smooth.
#[test]
fn discrete_unduloid_spectrum_converges_at_second_order() {
    let u = Unduloid::new(0.5, 1.0).unwrap();
    let tau = 0.4 * u.period();
    let exact = reference(&u, tau, 6);
    let h = u.mean_curvature();
    let v16 = normal_values(&discrete_unduloid(&u, tau, 16), h, 6);
    let v32 = normal_values(&discrete_unduloid(&u, tau, 32), h, 6);
    for i in 0..6 {
        let (e16, e32) = ((v16[i] - exact[i]).abs(), (v32[i] - exact[i]).abs());
        let order = (e16 / e32).log2();
        assert!((1.7..=2.5).contains(&order), "mode {i}: errors {e16} {e32}, order {order}");
        assert!(e32 < 0.03 * exact[i].abs().max(1.0), "mode {i}: λ = {} vs {}", v32[i], exact[i]);
    }
    for pair in [(1, 2), (4, 5)] {
        assert!((v32[pair.0] - v32[pair.1]).abs() < 1e-9, "double mode {pair:?}: {v32:?}");
    }
    assert!(exact[0] < 0.0 && exact[1] > 0.0 && v32[0] < 0.0 && v32[1] > 0.0);
}

/// Neck = bulge = a is the cylinder: the Sturm–Liouville reference gives (πj/L)² + (m² − 1)/a²,
/// L = 2τa, to 1e-9, and the same discrete pipeline (sample, Newton at H = 1/a, normal pencil)
/// converges to it at O(h²): measured errors k = 16 / 32: 0.0673 / 0.0170 (j=1, m=0), 0.0388 /
/// 0.0116 (m = 1), 0.101 / 0.0258 (j = 2): orders 1.74–1.98; bounds: orders in [1.6, 2.3] and the
/// k = 32 errors below 1.2 × the measured ones.
#[test]
fn equal_radii_unduloid_is_the_cmc_cylinder() {
    let a = 1.0;
    let u = Unduloid::new(a, a).unwrap();
    let tau = 0.5 * 5.0 * std::f64::consts::PI / 4.0;
    let exact = cylinder_eigenvalue_list(a, 2.0 * tau * a, 4).unwrap();
    let smooth = reference(&u, tau, 4);
    for (s, e) in smooth.iter().zip(&exact) {
        assert!((s - e).abs() < 1e-9, "{smooth:?} vs {exact:?}");
    }
    let v16 = normal_values(&discrete_unduloid(&u, tau, 16), 1.0 / a, 4);
    let v32 = normal_values(&discrete_unduloid(&u, tau, 32), 1.0 / a, 4);
    for (i, bound) in [(0usize, 0.021), (1, 0.014), (3, 0.031)] {
        let (e16, e32) = ((v16[i] - exact[i]).abs(), (v32[i] - exact[i]).abs());
        let order = (e16 / e32).log2();
        assert!((1.6..=2.3).contains(&order), "mode {i}: errors {e16} {e32}, order {order}");
        assert!(e32 < bound, "mode {i}: λ = {} vs {}", v32[i], exact[i]);
    }
}
