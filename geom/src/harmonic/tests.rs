use glam::{DVec3, DVec4};

use super::*;
use crate::conjugation::{quadrilateral_polygon_mesh, ContourPatch};
use crate::s3::clifford_quadrilateral;
use crate::surfaces::{rectangle_grid, DiagonalPattern};

/// Example 60: on a planar domain linear maps are discrete harmonic, so the Dirichlet solution
/// with linear boundary values is that linear map (to the CG tolerance); E_D = ½∫|∇u|² exactly.
#[test]
fn euclidean_harmonic_map_reproduces_linear_maps() {
    let s = rectangle_grid(2.0, 1.0, 8, 5, DiagonalPattern::Alternating).unwrap();
    let lin = |p: DVec3| DVec3::new(p.x + 2.0 * p.y, -p.y, 0.5 * p.x);
    let w = domain_weights(&s.mesh, &s.positions).unwrap();
    let boundary: Vec<bool> = (0..s.mesh.vertex_count()).map(|v| s.mesh.is_boundary_vertex(v)).collect();
    let cons: Vec<EuclideanConstraint> =
        boundary.iter().map(|&b| if b { EuclideanConstraint::Fixed } else { EuclideanConstraint::Free }).collect();
    let init: Vec<DVec3> =
        s.positions.iter().zip(&boundary).map(|(&p, &b)| if b { lin(p) } else { DVec3::new(0.3, 0.1, -2.0) }).collect();
    let sol = harmonic_map_euclidean(&s.mesh, &w, &cons, &init, HarmonicOptions::default()).unwrap();
    let err = s.positions.iter().zip(&sol.image).map(|(&p, &q)| (lin(p) - q).length()).fold(0.0, f64::max);
    assert!(err < 1e-12, "linear reproduction error {err}");
    // |∇u|² = |(1,0,.5)|² + |(2,-1,0)|² = 1.25 + 5 on area 2 → E_D = ½·6.25·2.
    assert!((sol.energy - 6.25).abs() < 1e-12, "{}", sol.energy);
}

/// A sliding (line/plane) boundary: the plane-constrained harmonic map of a grid whose boundary
/// may slide in z = 0 stays the flat grid when started flat and tilted inside the plane only.
#[test]
fn sliding_constraints_keep_vertices_on_their_sets() {
    let s = rectangle_grid(1.0, 1.0, 6, 6, DiagonalPattern::LowerLeftUpperRight).unwrap();
    let w = domain_weights(&s.mesh, &s.positions).unwrap();
    let cons: Vec<EuclideanConstraint> = (0..s.mesh.vertex_count())
        .map(|v| {
            let p = s.positions[v];
            if (p.x == 0.0 || p.x == 1.0) && (p.y == 0.0 || p.y == 1.0) {
                EuclideanConstraint::Fixed
            } else if p.y == 0.0 || p.y == 1.0 {
                EuclideanConstraint::Line(DVec3::X)
            } else if p.x == 0.0 || p.x == 1.0 {
                EuclideanConstraint::Line(DVec3::Y)
            } else {
                EuclideanConstraint::Free
            }
        })
        .collect();
    let init: Vec<DVec3> = s
        .positions
        .iter()
        .zip(&cons)
        .map(|(&p, c)| match c {
            EuclideanConstraint::Fixed => p,
            EuclideanConstraint::Line(d) => p + *d * (0.02 * (7.0 * (p.x + p.y)).sin()),
            _ => p + DVec3::new(0.01 * (7.0 * p.y).sin(), 0.02 * p.x, 0.03 * (p.x * p.y)),
        })
        .collect();
    let sol = harmonic_map_euclidean(&s.mesh, &w, &cons, &init, HarmonicOptions::default()).unwrap();
    // the unique minimizer with sliding sides is the identity of the square
    let err = s.positions.iter().zip(&sol.image).map(|(&p, &q)| (p - q).length()).fold(0.0, f64::max);
    assert!(err < 1e-11, "{err}");
}

/// Harmonic maps into S³ (Clifford quadrilateral, sliding boundary): the solver reaches its
/// gradient tolerance, vertices stay on S³ and on their great circles, the result satisfies the
/// balancing condition (5.7) at interior vertices, and the Pinkall–Polthier sequence obeys
/// Prop. 99: area(M_i) ≥ E_D(F_i) ≥ area(M_{i+1}).
#[test]
fn s3_harmonic_maps_and_pinkall_polthier_monotonicity() {
    let contour = clifford_quadrilateral(0.6, 0.5).unwrap();
    let patch = ContourPatch::place(&quadrilateral_polygon_mesh(6).unwrap(), &contour).unwrap();
    let opts = HarmonicOptions::default();
    let pp = pinkall_polthier_s3(&patch.mesh, &patch.constraints, &patch.positions, 5, opts).unwrap();
    for log in &pp.log {
        assert!(log.max_balancing_residual <= opts.gradient_tolerance);
        // rounding slack 1e-13 on quantities of size ~0.3
        assert!(log.domain_area + 1e-13 >= log.dirichlet_energy, "{log:?}");
        assert!(log.dirichlet_energy + 1e-13 >= log.image_area, "{log:?}");
        assert!(log.conformal_energy >= -1e-13);
    }
    let res = balancing_residuals_s3(&patch.mesh, &pp.weights, &pp.image);
    for v in 0..patch.mesh.vertex_count() {
        assert!((pp.image[v].length() - 1.0).abs() < 1e-14);
        if !patch.mesh.is_boundary_vertex(v) {
            assert!(res[v].length() <= 1e-13, "vertex {v}: {}", res[v].length());
        }
        if let S3Constraint::GreatCircle([a, b]) = patch.constraints[v] {
            let p: DVec4 = pp.image[v];
            assert!((p - p.dot(a) * a - p.dot(b) * b).length() < 1e-14);
        }
    }
    patch.check_boundary_order(&pp.image).unwrap();
}

/// Def. 124 (2): interior vertices restricted to the great sphere S³ ∩ {w = 0} give the same
/// harmonic map as free interior vertices when the boundary lies in that sphere (the free
/// minimizer is symmetric under w ↦ −w), and they stay exactly in it.
#[test]
fn great_sphere_constraint_matches_the_symmetric_free_solution() {
    use crate::conjugation::triangle_polygon_mesh;
    use crate::s3::octant_triangle;
    let patch = ContourPatch::place(&triangle_polygon_mesh(6).unwrap(), &octant_triangle().unwrap()).unwrap();
    let w = domain_weights(&patch.mesh, &patch.positions).unwrap();
    // perturb the interior inside the great S² (w = 0)
    let start: Vec<DVec4> = patch
        .positions
        .iter()
        .zip(&patch.constraints)
        .enumerate()
        .map(|(v, (&p, c))| match c {
            S3Constraint::Free => (p + 0.05 * DVec4::new((v as f64).sin(), (v as f64).cos(), 0.3, 0.0)).normalize(),
            _ => p,
        })
        .collect();
    let sphere: Vec<S3Constraint> = patch
        .constraints
        .iter()
        .map(|c| if *c == S3Constraint::Free { S3Constraint::GreatSphere(DVec4::W) } else { *c })
        .collect();
    let a = harmonic_map_s3(&patch.mesh, &w, &sphere, &start, HarmonicOptions::default()).unwrap();
    let b = harmonic_map_s3(&patch.mesh, &w, &patch.constraints, &start, HarmonicOptions::default()).unwrap();
    let diff = a.image.iter().zip(&b.image).map(|(p, q)| (*p - *q).length()).fold(0.0, f64::max);
    assert!(diff < 1e-12, "{diff}");
    assert!(a.image.iter().all(|p| p.w.abs() < 1e-16));
}
