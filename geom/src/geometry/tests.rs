use std::f64::consts::{FRAC_PI_2, PI, TAU};

use glam::DVec3;

use super::embedded::{face_normals, vertex_normals_angle_weighted};
use super::*;
use crate::surfaces::{self, DiagonalPattern};

#[test]
fn angles_of_a_right_triangle() {
    let a = intrinsic::corner_angles_from_lengths([3.0, 5.0, 4.0]);
    // Sides: 0→1 = 3, 1→2 = 5, 2→0 = 4; the right angle is at corner 0 (opposite the side 5).
    assert!((a[0] - FRAC_PI_2).abs() < 1e-15);
    assert!((a.iter().sum::<f64>() - PI).abs() < 1e-15);
    assert!((intrinsic::triangle_area_from_lengths([3.0, 5.0, 4.0]) - 6.0).abs() < 1e-15);
}

#[test]
fn cotan_weights_of_the_unit_square_grid() {
    // In the ll_ur grid every diagonal sees two right angles (weight 0) and every axis edge one or
    // two 45° angles (weight ½ per adjacent triangle).
    let s = surfaces::rectangle_grid(1.0, 1.0, 1, 1, DiagonalPattern::LowerLeftUpperRight).unwrap();
    let g = IntrinsicGeometry::from_positions(&s.mesh, &s.positions).unwrap();
    for e in 0..s.mesh.edge_count() {
        let w = g.cotan_weight(&s.mesh, e);
        let expect = if s.mesh.is_boundary_edge(e) { 0.5 } else { 0.0 };
        assert!((w - expect).abs() < 1e-15, "edge {e}: {w}");
    }
}

#[test]
fn rejects_non_metric_lengths() {
    let s = surfaces::rectangle_grid(1.0, 1.0, 1, 1, DiagonalPattern::LowerLeftUpperRight).unwrap();
    let mut l = edge_lengths(&s.mesh, &s.positions).unwrap();
    l[0] = 10.0;
    assert!(matches!(IntrinsicGeometry::from_lengths(&s.mesh, l), Err(crate::GeomError::TriangleInequality { .. })));
    let mut p = s.positions.clone();
    p[1].x = f64::NAN;
    assert!(matches!(edge_lengths(&s.mesh, &p), Err(crate::GeomError::NonFinite { .. })));
}

/// Thm 20 / Thm 42: Σ K + Σ_∂(π − θ) = 2πχ holds to rounding on every generated surface, and the
/// cube's corners carry exactly π/2 each.
#[test]
fn gauss_bonnet_on_generated_surfaces() {
    let list = vec![
        surfaces::disk(1.0, 9, 4).unwrap(),
        surfaces::cylinder(1.0, 2.0, 8, 4).unwrap(),
        surfaces::catenoid_annulus(1.0, 1.2, 9, 5).unwrap(),
        surfaces::icosphere(2.0, 3).unwrap(),
        surfaces::torus(3.0, 1.0, 24, 11).unwrap(),
        surfaces::pretzel(1.0, 3, 5).unwrap(),
    ];
    for s in list {
        let g = IntrinsicGeometry::from_positions(&s.mesh, &s.positions).unwrap();
        let gb = GaussBonnet::evaluate(&s.mesh, &g);
        assert!(gb.residual().abs() < 1e-12, "{gb:?}");
    }
    let c = surfaces::cube(1.0, 4).unwrap();
    let g = IntrinsicGeometry::from_positions(&c.mesh, &c.positions).unwrap();
    let k = gauss_curvature(&c.mesh, &g);
    let corners = k.iter().filter(|&&x| (x - FRAC_PI_2).abs() < 1e-13).count();
    let flat = k.iter().filter(|&&x| x.abs() < 1e-13).count();
    assert_eq!((corners, flat), (8, c.mesh.vertex_count() - 8));
    assert!((k.iter().sum::<f64>() - 2.0 * TAU).abs() < 1e-12);
}

#[test]
fn closed_surfaces_are_outward_oriented() {
    // Outward orientation: Σ area·⟨N, centroid⟩ = 3·volume > 0 for star-shaped surfaces.
    for s in [
        surfaces::icosphere(1.0, 1).unwrap(),
        surfaces::cube(1.0, 2).unwrap(),
        surfaces::torus(2.0, 0.5, 10, 6).unwrap(),
    ] {
        let n = face_normals(&s.mesh, &s.positions);
        let signed: f64 = (0..s.mesh.face_count())
            .map(|f| {
                let [a, b, c] = embedded::face_points(&s.mesh, &s.positions, f);
                a.dot(b.cross(c)) / 6.0
            })
            .sum();
        assert!(signed > 0.0 && n.iter().all(|v| (v.length() - 1.0).abs() < 1e-12));
    }
    let s = surfaces::icosphere(1.0, 2).unwrap();
    let vn = vertex_normals_angle_weighted(&s.mesh, &s.positions);
    assert!(vn.iter().zip(&s.positions).all(|(n, p)| n.dot(*p) > 0.99));
    let _ = DVec3::ZERO;
}
