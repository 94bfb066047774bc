use std::f64::consts::{FRAC_PI_2, FRAC_PI_3, PI};

use glam::{DVec3, DVec4};

use super::quaternion::{exp_imag, from_imag, ONE};
use super::*;

/// Quaternion identities: i j = k, j k = i, k i = j, i² = −1, and |exp v| = 1.
#[test]
fn hamilton_product_identities() {
    let (i, j, k) = (from_imag(DVec3::X), from_imag(DVec3::Y), from_imag(DVec3::Z));
    assert_eq!(qmul(i, j), k);
    assert_eq!(qmul(j, k), i);
    assert_eq!(qmul(k, i), j);
    assert_eq!(qmul(i, i), -ONE);
    let e = exp_imag(DVec3::new(0.3, -1.2, 0.7));
    assert!((e.length() - 1.0).abs() < 1e-15);
    assert!((qmul(e, qconj(e)) - ONE).length() < 1e-15);
}

/// The O,C-TO contour closes to < 1e-14 on both branches, with the corner angles of Remark 115 (module doc of `contour`), and
/// tends to the Euclidean polygon (√2 l1, (1−t) l1, √2 l1) as l1 → 0 (relative deviation O(l1)).
#[test]
fn octo_contour_closes_on_both_branches() {
    for branch in [Branch::Plus, Branch::Minus] {
        for &(l1, t) in &[(0.3, 0.2), (0.4, 0.1), (0.05, 0.5)] {
            let c = close_octo_contour(l1, t, branch).unwrap();
            assert!(c.closing_residual() < 1e-14, "{branch:?} {l1} {t}: {}", c.closing_residual());
            for (a, b) in c.corner_angles().iter().zip(OCTO_ANGLES) {
                assert!((a - b).abs() < 1e-14);
            }
        }
        let l1 = 1e-3;
        let c = close_octo_contour(l1, 0.2, branch).unwrap();
        let l = c.lengths();
        let e = [l1, 0.2 * l1, 2f64.sqrt() * l1, 0.8 * l1, 2f64.sqrt() * l1];
        for k in 0..5 {
            // deviation from the Euclidean polygon is O(l1²) relative to l1, so < 10·l1 relative
            assert!((l[k] - e[k]).abs() < 10.0 * l1 * l1, "{k}: {} vs {}", l[k], e[k]);
        }
    }
}

/// Bad parameters give typed errors, not panics.
#[test]
fn bad_octo_parameters_are_rejected() {
    assert!(close_octo_contour(-0.1, 0.2, Branch::Plus).is_err());
    assert!(close_octo_contour(0.3, 1.5, Branch::Plus).is_err());
    assert!(close_octo_contour(f64::NAN, 0.2, Branch::Plus).is_err());
    assert!(close_octo_contour(3.0, 0.2, Branch::Plus).is_err());
}

/// The test contours are closed, have the stated angles, and the Clifford one lies on the torus.
#[test]
fn known_contours_have_their_angles() {
    let o = octant_triangle().unwrap();
    assert!(o.closing_residual() < 1e-15);
    assert!(o.corner_angles().iter().all(|a| (a - FRAC_PI_2).abs() < 1e-15));
    assert!(o.lengths().iter().all(|l| (l - FRAC_PI_2).abs() < 1e-15));
    let c = clifford_quadrilateral(0.5, 0.7).unwrap();
    assert!(c.closing_residual() < 1e-15);
    assert!(c.corner_angles().iter().all(|a| (a - FRAC_PI_2).abs() < 1e-14));
    for arc in &c.arcs {
        for s in [0.0f64, 0.3, 0.5] {
            let p: DVec4 = arc.point(s.min(arc.length));
            let z1 = p.w * p.w + p.x * p.x;
            assert!((z1 - 0.5).abs() < 1e-15);
        }
    }
    assert!((c.arcs[3].direction + DVec3::Z).length() < 1e-15);
    let l = lawson_quadrilateral().unwrap();
    assert!(l.closing_residual() < 1e-15);
    assert!(l.corner_angles().iter().all(|a| (a - FRAC_PI_3).abs() < 1e-14));
    assert!(l.lengths().iter().all(|x| (x - FRAC_PI_2).abs() < 1e-15));
    let _ = PI;
}
