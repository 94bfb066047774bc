//! The box family of Dirichlet problems against its exact properties: planar mirror sides (Thm
//! 100.4) and, at the Petrie hexagon t = 1, a closing gap that vanishes at O(h²).

use super::*;

#[test]
fn box_family_sides_are_planar_and_the_cube_gap_vanishes_at_second_order() {
    // Sliding side vertices make every side's conjugate midpoints coplanar (rounding).
    let coarse = BoxFamily::new(31, 100).unwrap();
    let m = box_member(&coarse, 0.7).unwrap();
    assert!(m.plane_width() < 1e-12, "{}", m.plane_width());
    // t = 1: the 3-fold symmetry of the smooth problem makes C = A; the meshes' gaps shrink with
    // h² ∝ 1/N (N = 31 → 105: factor 3.4; measured 0.0021 → 0.00066 at 100 steps).
    let fine = BoxFamily::new(105, 100).unwrap();
    let (g31, g105) = (box_member(&coarse, 1.0).unwrap().closing_gap(), box_member(&fine, 1.0).unwrap().closing_gap());
    assert!(g105.abs() < 1e-3 && g31.abs() / g105.abs() > 2.5, "{g31} {g105}");
    // Away from t = 1 the member does not close: the gap is far beyond the mesh error.
    assert!(box_member(&coarse, 1.6).unwrap().closing_gap() < -0.1);
    assert!(box_member(&coarse, 0.8).unwrap().closing_gap() > 0.01);
    // The Brent root lies within the mesh error of 1 and closes the gap.
    let (root, at) = cube_member(&coarse, 0.85, 1.2, 1e-8).unwrap();
    assert!((root.x - 1.0).abs() < 0.04 && at.closing_gap().abs() < 1e-6, "{}", root.x);
}
