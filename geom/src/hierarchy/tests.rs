//! Ch. 8 checks: conformity and topology of Rivara refinements, angle bounds, 4-1 vertices after
//! two uniform rounds (Fig. 8.3), exact level maps, and Thm 180's interpolation property.

use glam::DVec3;

use super::*;
use crate::geometry::IntrinsicGeometry;
use crate::surfaces::{self, DiagonalPattern};

fn midpoint(a: DVec3, b: DVec3) -> DVec3 {
    0.5 * (a + b)
}

fn on_sphere(a: DVec3, b: DVec3) -> DVec3 {
    (a + b).normalize()
}

fn lcg(seed: &mut u64) -> u64 {
    *seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
    *seed >> 33
}

fn min_angle(h: &TriangleHierarchy) -> f64 {
    let s = h.leaf_surface().unwrap();
    let g = IntrinsicGeometry::from_positions(&s.mesh, &s.positions).unwrap();
    g.corner_angles.iter().flatten().cloned().fold(f64::INFINITY, f64::min)
}

/// Random local refinements stay conforming, keep χ and the boundary, and (flat) keep the area.
#[test]
fn rivara_refinement_is_conforming_and_stable() {
    let base = surfaces::rectangle_grid(1.0, 0.7, 3, 2, DiagonalPattern::Alternating).unwrap();
    let mut h = TriangleHierarchy::from_surface(&base);
    let initial_min = min_angle(&h);
    let mut seed = 7;
    for _ in 0..12 {
        let leaves = h.leaves();
        let marked: Vec<_> = (0..3).map(|_| leaves[lcg(&mut seed) as usize % leaves.len()]).collect();
        h.refine(&marked, &mut midpoint).unwrap();
        assert!(h.is_conforming());
        let s = h.leaf_surface().unwrap();
        assert_eq!((s.mesh.euler_characteristic(), s.mesh.boundary_component_count()), (1, 1));
        let g = IntrinsicGeometry::from_positions(&s.mesh, &s.positions).unwrap();
        assert!((g.total_area() - 0.7).abs() < 1e-14);
    }
    assert!(h.leaves().len() > 60);
    // Rivara: angles stay ≥ half the smallest initial angle.
    assert!(min_angle(&h) >= 0.5 * initial_min - 1e-12, "{} vs {}", min_angle(&h), initial_min);
}

/// Newest-vertex bisection of right isosceles triangles only produces right isosceles triangles.
#[test]
fn right_isosceles_triangles_stay_similar() {
    let base = surfaces::rectangle_grid(1.0, 1.0, 1, 1, DiagonalPattern::LowerLeftUpperRight).unwrap();
    let mut h = TriangleHierarchy::from_surface(&base);
    let mut seed = 3;
    for _ in 0..10 {
        let leaves = h.leaves();
        h.refine(&[leaves[lcg(&mut seed) as usize % leaves.len()]], &mut midpoint).unwrap();
    }
    let s = h.leaf_surface().unwrap();
    let g = IntrinsicGeometry::from_positions(&s.mesh, &s.positions).unwrap();
    for a in g.corner_angles.iter().flatten() {
        let q = a / std::f64::consts::FRAC_PI_4;
        assert!((q - 1.0).abs() < 1e-12 || (q - 2.0).abs() < 1e-12, "angle {a}");
    }
}

/// Fig. 8.3: with a compatible marking (every refinement edge is the refinement edge of both its
/// triangles: the diagonals of a grid), two uniform bisection rounds insert exactly the edge
/// midpoints of a 4-1 split. (Ties of the longest edge, as on an icosahedron, are marked
/// incompatibly and the conforming closure refines further.)
#[test]
fn two_rounds_give_the_four_to_one_vertices() {
    let base = surfaces::rectangle_grid(3.0, 2.0, 3, 2, DiagonalPattern::LowerLeftUpperRight).unwrap();
    let mut h = TriangleHierarchy::from_surface(&base);
    h.refine_uniformly(&mut midpoint).unwrap();
    h.refine_uniformly(&mut midpoint).unwrap();
    assert!(h.is_conforming());
    assert_eq!(h.leaves().len(), 4 * base.mesh.face_count());
    assert_eq!(h.positions.len(), base.mesh.vertex_count() + base.mesh.edge_count());
    for e in 0..base.mesh.edge_count() {
        let [a, b] = base.mesh.edge_vertices(e);
        assert!(h.midpoint(a, b).is_some(), "edge ({a}, {b}) was bisected");
    }
}

/// §8.2: composing level maps gives each vertex's exact barycentric position in its root; with
/// midpoint placement the geometry agrees bit for bit (dyadic coordinates).
#[test]
fn level_maps_locate_vertices_in_their_roots() {
    let base = surfaces::rectangle_grid(2.0, 1.0, 2, 1, DiagonalPattern::Alternating).unwrap();
    let mut h = TriangleHierarchy::from_surface(&base);
    for _ in 0..4 {
        let leaves = h.leaves();
        h.refine(&leaves[..leaves.len() / 3], &mut midpoint).unwrap();
    }
    for n in h.leaves() {
        for (k, &v) in h.vertices(n).iter().enumerate() {
            let mut b = [0.0; 3];
            b[k] = 1.0;
            let (root, br) = h.barycentric_in_root(n, b);
            let rv = h.vertices(root);
            let p: DVec3 = (0..3).map(|i| br[i] * h.positions[rv[i]]).sum();
            assert_eq!(p, h.positions[v]);
        }
    }
}

/// Thm 180: two spheres refined in different regions interpolate on the union of their trees; at
/// weight (1, 0) the union has exactly the shape (area) of the first key, at (0, 1) of the
/// second, and it is conforming throughout.
#[test]
fn interpolation_reproduces_each_keyframe_on_the_union() {
    let base = surfaces::icosahedron().unwrap();
    let refine_near = |dir: DVec3, radius: f64| {
        let mut h = TriangleHierarchy::from_surface(&base);
        for _ in 0..6 {
            let marked: Vec<_> = h
                .leaves()
                .into_iter()
                .filter(|&n| h.vertices(n).iter().any(|&v| h.positions[v].dot(dir) > 0.6))
                .collect();
            h.refine(&marked, &mut |a, b| on_sphere(a, b) * radius).unwrap();
        }
        for p in &mut h.positions {
            *p = p.normalize() * radius;
        }
        h
    };
    let (h1, h2) = (refine_near(DVec3::Z, 1.0), refine_near(DVec3::X, 2.0));
    let area = |h: &TriangleHierarchy| {
        let s = h.leaf_surface().unwrap();
        IntrinsicGeometry::from_positions(&s.mesh, &s.positions).unwrap().total_area()
    };
    let u0 = interpolate(&[&h1, &h2], &[1.0, 0.0]).unwrap();
    let u1 = interpolate(&[&h1, &h2], &[0.0, 1.0]).unwrap();
    assert!(u0.is_conforming());
    assert!(u0.leaves().len() > h1.leaves().len().max(h2.leaves().len()));
    assert!(u0.leaves().len() <= h1.leaves().len() + h2.leaves().len());
    assert!((area(&u0) - area(&h1)).abs() < 1e-12 * area(&h1));
    assert!((area(&u1) - area(&h2)).abs() < 1e-12 * area(&h2));
    // Linear in the weights: the midpoint frame is the average of the two key frames' positions.
    let um = interpolate(&[&h1, &h2], &[0.5, 0.5]).unwrap();
    for v in 0..um.positions.len() {
        assert!((um.positions[v] - 0.5 * (u0.positions[v] + u1.positions[v])).length() < 1e-14);
    }
    // Bernstein weights sum to one and reproduce the end frames.
    let w = bernstein_weights(3, 0.3);
    assert!((w.iter().sum::<f64>() - 1.0).abs() < 1e-15 && bernstein_weights(3, 0.0)[0] == 1.0);
    let other = TriangleHierarchy::from_marked_roots(base.positions.clone(), &[[0, 1, 2]]);
    assert!(interpolate(&[&h1, &other], &[0.5, 0.5]).is_err());
}
