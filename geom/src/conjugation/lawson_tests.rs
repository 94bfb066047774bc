use std::f64::consts::FRAC_PI_2;

use glam::DVec3;

use super::*;
use crate::harmonic::{pinkall_polthier_s3, HarmonicOptions};
use crate::s3::{clifford_quadrilateral, lawson_quadrilateral, octant_triangle, SphericalContour};

fn conjugated(patch: &ContourPatch, steps: usize) -> (SphericalConjugate, Vec<ArcPlane>) {
    let pp = pinkall_polthier_s3(&patch.mesh, &patch.constraints, &patch.positions, steps, HarmonicOptions::default())
        .unwrap();
    let c = conjugate_s3(&patch.mesh, &pp.weights, &pp.image).unwrap();
    let planes = arc_planes(patch, &c).unwrap();
    (c, planes)
}

fn flux_h(mesh: PlanarPolygonMesh, contour: &SphericalContour, steps: usize) -> FluxMeanCurvature {
    let patch = ContourPatch::place(&mesh, contour).unwrap();
    let (c, planes) = conjugated(&patch, steps);
    flux_mean_curvature(&patch, &c, &planes).unwrap()
}

/// The flux formula ∮ν = 2H∫N on conjugates with known H = 1 (Lemma 117): the great-S² octant
/// (conjugate: the unit-sphere octant, Cor. 139) and the Clifford rectangle (a cylinder of
/// radius ½). The estimate converges to 1 under refinement (error ratio > 2.5 per halving of h),
/// and the octant's rim lengths tend to π/2 (Remark 142).
#[test]
fn flux_mean_curvature_of_known_conjugates_tends_to_one() {
    let octant = octant_triangle().unwrap();
    let e: Vec<FluxMeanCurvature> =
        [4, 8, 16].iter().map(|&n| flux_h(triangle_polygon_mesh(n).unwrap(), &octant, 1)).collect();
    for k in 0..2 {
        let (a, b) = ((e[k].mean_curvature - 1.0).abs(), (e[k + 1].mean_curvature - 1.0).abs());
        assert!(a / b > 2.5, "octant: {a} → {b}");
    }
    assert!((e[2].mean_curvature - 1.0).abs() < 0.02, "{}", e[2].mean_curvature);
    assert!(e[2].arc_lengths.iter().all(|l| (l - FRAC_PI_2).abs() < 0.02), "{:?}", e[2].arc_lengths);
    let clifford = clifford_quadrilateral(0.6, 0.6).unwrap();
    let c: Vec<f64> = [4, 8]
        .iter()
        .map(|&n| (flux_h(quadrilateral_polygon_mesh(n).unwrap(), &clifford, 5).mean_curvature - 1.0).abs())
        .collect();
    assert!(c[1] < 0.02 && c[0] / c[1] > 2.5, "Clifford: {c:?}");
}

/// Three vertical mirrors at 60° bounding an equilateral triangle of side s generate the
/// hexagonal grid: 6 images of the centroid within 0.6 s of a vertex (the hexagon around it),
/// 24 within 1.6 s (the hexagon of side 2: 6·2² triangles; the next centroids are at 2.08 s), all
/// congruent copies; flipped copies have det −1.
#[test]
fn three_mirrors_at_sixty_degrees_tile_the_hexagonal_grid() {
    let r = 0.7; // inradius
    let s = 2.0 * 3f64.sqrt() * r;
    let normals = [90.0f64, 210.0, 330.0].map(|a| DVec3::new(a.to_radians().cos(), a.to_radians().sin(), 0.0));
    let mirrors: Vec<(DVec3, f64)> = normals.iter().map(|&n| (n, r)).collect();
    let centroid = DVec3::new(0.0, 0.0, 0.3);
    let vertex = DVec3::new(0.0, -2.0 * r, 0.3); // lines 2 and 3 meet below the centroid
    assert!((vertex.dot(normals[1]) - r).abs() < 1e-15 && (vertex.dot(normals[2]) - r).abs() < 1e-15);
    let hexagon = mirror_tiles(&mirrors, centroid, vertex, 0.6 * s, 100).unwrap();
    assert_eq!(hexagon.len(), 6);
    let big = mirror_tiles(&mirrors, centroid, vertex, 1.6 * s, 100).unwrap();
    assert_eq!(big.len(), 24);
    let odd = big.iter().filter(|g| g.linear.determinant() < 0.0).count();
    assert_eq!(odd, 12);
    for g in &big {
        let d = (g.apply(centroid) - vertex).length();
        let z = g.apply(centroid).z;
        assert!((z - 0.3).abs() < 1e-15 && d <= 1.6 * s);
    }
    assert!(mirror_tiles(&mirrors, centroid, vertex, 10.0 * s, 50).is_err(), "window cap is an error");
    assert!(mirror_tiles(&[(DVec3::new(2.0, 0.0, 0.0), 1.0)], centroid, vertex, 1.0, 10).is_err());
}

/// The Lawson ξ₂,₂ conjugate (Fig. 5.5): planar arcs (Thm 141 (3)), flux H → 1 at second order
/// (n = 4 → 8 → 16 error ratios ≈ 4) and rim lengths → π/2 (Remark 142; all contour arcs are π/2).
#[test]
fn lawson_conjugate_has_unit_flux_mean_curvature() {
    let lawson = lawson_quadrilateral().unwrap();
    let e: Vec<FluxMeanCurvature> =
        [4, 8, 16].iter().map(|&n| flux_h(quadrilateral_polygon_mesh(n).unwrap(), &lawson, 10)).collect();
    assert!(e.iter().all(|x| x.arc_lengths.iter().all(|l| (l - FRAC_PI_2).abs() < 0.012)), "Remark 142");
    let err: Vec<f64> = e.iter().map(|x| (x.mean_curvature - 1.0).abs()).collect();
    // measured 4.5e-2, 8.7e-3, 2.0e-3: ratios 5.2 and 4.3
    assert!(err[2] < 2.5e-3 && err[0] / err[1] > 3.5 && err[1] / err[2] > 3.5, "{err:?}");
    // the flux is parallel to the vector area (both horizontal: the mirrors are vertical)
    let (f, a) = (e[2].conormal_flux, e[2].vector_area);
    assert!(f.cross(a).length() < 1e-9 * f.length() * a.length(), "{f} ∦ {a}");
}
