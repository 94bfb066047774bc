use std::f64::consts::PI;

use glam::{DVec3, DVec4};

use super::*;
use crate::conjugation::{quadrilateral_polygon_mesh, ContourPatch};

/// Lawson's quadrilateral of ξ_{m,k}: P1 = 1, Q1 = j, P2 = e^{iπ/(k+1)}, Q2 = j·e^{iπ/(m+1)}
/// (module doc of `reflection`; `lawson_quadrilateral` is m = k = 2).
fn lawson(m: usize, k: usize) -> SphericalContour {
    let e = |n: usize| DVec4::new((PI / (n + 1) as f64).sin(), 0.0, 0.0, (PI / (n + 1) as f64).cos());
    let j = DVec4::Y;
    let q2 = qmul(j, e(m));
    SphericalContour::from_corners(&[DVec4::W, j, e(k), q2]).unwrap()
}

/// The half-turn's matrix and quaternion forms agree, it is an orientation-preserving involution
/// of ℝ⁴ fixing its great circle pointwise and negating the normal plane (rounding, 1e-15).
#[test]
fn half_turn_fixes_its_great_circle_and_negates_the_normal_plane() {
    let contours = [lawson_quadrilateral().unwrap(), close_octo_contour(0.3, 0.2, Branch::Plus).unwrap()];
    for arc in contours.iter().flat_map(|c| c.arcs.clone()) {
        let r = great_circle_half_turn(&arc);
        assert!((r * r).abs_diff_eq(glam::DMat4::IDENTITY, 1e-15));
        assert!((r.determinant() - 1.0).abs() < 1e-14);
        for s in [0.0, 0.4, arc.length, 2.5] {
            let x = arc.point(s);
            assert!((r * x - x).length() < 1e-15);
        }
        let [e0, e1] = arc.plane_basis();
        for x in [DVec4::new(0.3, -0.5, 0.8, 0.1), DVec4::new(-1.0, 0.2, 0.0, 0.7)] {
            let x = x.normalize();
            assert!((great_circle_half_turn_quaternion(&arc, x) - r * x).length() < 1e-15);
            let normal = x - x.dot(e0) * e0 - x.dot(e1) * e1;
            assert!((r * normal + normal).length() < 1e-15);
        }
    }
}

/// Lawson's count: the half-turns about the four arcs of the ξ_{m,k} quadrilateral generate a
/// group of order N = 2(m+1)(k+1) (one element per quadrilateral; 18 for ξ₂,₂, the caption of
/// Fig. 5.5), half of them of odd word length; the reflected coarse patch is a closed, oriented
/// surface with χ = 2 − 2mk (genus mk) and V = N(n−1)² + 2N(n−1) + 2(m+1) + 2(k+1) vertices for
/// an n × n grid (interior, side and corner vertices), welded to rounding.
#[test]
fn lawson_quadrilaterals_reflect_to_closed_surfaces_of_genus_mk() {
    let n = 3;
    for (m, k) in [(1, 1), (2, 1), (2, 2), (3, 2)] {
        let contour = lawson(m, k);
        let g = half_turn_group(&contour.arcs, 100).unwrap();
        let order = 2 * (m + 1) * (k + 1);
        assert_eq!(g.elements.len(), order, "ξ_{m},{k}");
        assert_eq!(g.odd.iter().filter(|&&o| o).count(), order / 2);
        let patch = ContourPatch::place(&quadrilateral_polygon_mesh(n).unwrap(), &contour).unwrap();
        let closed = reflect_patch_s3(&patch.mesh, &patch.positions, &g, 1e-10).unwrap();
        assert!(closed.weld_gap < 1e-15, "{}", closed.weld_gap);
        assert_eq!(closed.mesh.boundary_component_count(), 0);
        assert_eq!(closed.mesh.euler_characteristic(), 2 - 2 * (m * k) as i64);
        assert_eq!(closed.mesh.genus(), (m * k) as i64);
        assert_eq!(closed.mesh.vertex_count(), order * (n - 1) * (n - 1) + 2 * order * (n - 1) + 2 * (m + k + 2));
        assert!(closed.positions.iter().all(|x| (x.length() - 1.0).abs() < 1e-15));
    }
    assert!(half_turn_group(&lawson(2, 2).arcs, 17).is_err(), "order cap is an error");
    let _ = DVec3::ZERO;
}

/// Bad input: a position list of the wrong length is a typed error.
#[test]
fn reflect_patch_s3_rejects_mismatched_positions() {
    let contour = lawson(2, 2);
    let g = half_turn_group(&contour.arcs, 100).unwrap();
    let patch = ContourPatch::place(&quadrilateral_polygon_mesh(2).unwrap(), &contour).unwrap();
    assert!(reflect_patch_s3(&patch.mesh, &patch.positions[1..], &g, 1e-10).is_err());
}
