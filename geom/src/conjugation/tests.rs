use std::f64::consts::PI;

use glam::{DMat3, DVec3, DVec4};

use super::*;
use crate::harmonic::{
    balancing_residuals_s3, domain_weights, euclidean_gradient, pinkall_polthier_euclidean, pinkall_polthier_s3,
    EuclideanConstraint, HarmonicOptions,
};
use crate::mesh::Surface;
use crate::s3::{clifford_quadrilateral, lawson_quadrilateral, octant_triangle, Branch};
use crate::surfaces::{catenoid_annulus, icosahedron, octahedron, rectangle_grid, tetrahedron, DiagonalPattern};

fn on_s3(s: &Surface) -> Vec<DVec4> {
    s.positions.iter().map(|p| p.extend(0.0)).collect()
}

/// Cor. 139: the Platonic solids on the great S² are discrete minimal in S³ (balancing residual 0)
/// and conjugate to the dual solids: octahedron → cube of edge 1/√3 (circumradius ½, axis
/// aligned), tetrahedron → tetrahedron of edge 2√6/9 (circumradius 1/3), icosahedron →
/// dodecahedron of edge 2/√15 (circumradius φ/√5). Exact to rounding (1e-15).
#[test]
fn platonic_solids_conjugate_to_their_duals() {
    let phi = (1.0 + 5f64.sqrt()) / 2.0;
    let cases = [
        (octahedron().unwrap(), 1.0 / 3f64.sqrt(), 0.5, 8),
        (tetrahedron().unwrap(), 2.0 * 6f64.sqrt() / 9.0, 1.0 / 3.0, 4),
        (icosahedron().unwrap(), 2.0 / 15f64.sqrt(), phi / 5f64.sqrt(), 20),
    ];
    for (s, edge, radius, n) in cases {
        let x = on_s3(&s);
        let w = domain_weights(&s.mesh, &x).unwrap();
        let res = balancing_residuals_s3(&s.mesh, &w, &x);
        assert!(res.iter().all(|r| r.length() < 1e-15));
        let c = conjugate_s3(&s.mesh, &w, &x).unwrap();
        assert_eq!(c.face_points.len(), n);
        assert!(c.closedness.iter().all(|&r| r < 1e-15));
        assert!(c.integration_mismatch < 1e-15);
        for h in 0..s.mesh.halfedge_count() {
            let t = s.mesh.twin(h).unwrap();
            let d = (c.face_points[h / 3] - c.face_points[t / 3]).length();
            assert!((d - edge).abs() < 1e-15, "dual edge {d} vs {edge}");
        }
        let centre = c.face_points.iter().fold(DVec3::ZERO, |a, &b| a + b) / n as f64;
        for p in &c.face_points {
            assert!(((*p - centre).length() - radius).abs() < 1e-15);
        }
        if n == 8 {
            for p in &c.face_points {
                let d = (*p - centre).abs();
                assert!((d - DVec3::splat(0.5 / 3f64.sqrt())).abs().max_element() < 1e-15, "cube corner {d}");
            }
        }
    }
}

/// Thm 137: the closedness defect of the dual cell of every interior vertex equals the norm of
/// the balancing vector (5.7) — for any map, harmonic or not (here a perturbed Clifford patch).
#[test]
fn spherical_closedness_equals_balancing_residual() {
    let patch =
        ContourPatch::place(&quadrilateral_polygon_mesh(5).unwrap(), &clifford_quadrilateral(0.5, 0.6).unwrap())
            .unwrap();
    let w = domain_weights(&patch.mesh, &patch.positions).unwrap();
    let image: Vec<DVec4> = patch
        .positions
        .iter()
        .enumerate()
        .map(|(v, p)| (*p + 0.03 * DVec4::new((v as f64).sin(), (2.0 * v as f64).cos(), 0.5, -0.2)).normalize())
        .collect();
    let c = conjugate_s3(&patch.mesh, &w, &image).unwrap();
    let res = balancing_residuals_s3(&patch.mesh, &w, &image);
    let mut largest: f64 = 0.0;
    for v in 0..patch.mesh.vertex_count() {
        if !patch.mesh.is_boundary_vertex(v) {
            assert!((c.closedness[v] - res[v].length()).abs() < 1e-15, "{} vs {}", c.closedness[v], res[v].length());
            largest = largest.max(res[v].length());
        }
    }
    assert!(largest > 1e-3, "the perturbation must make the map non-harmonic");
}

/// Euclidean: closedness of id* around every interior vertex equals |Σ w (p − q)| (Lemma 94) on
/// a non-minimal surface (the smooth catenoid sampled on a grid is not discrete minimal).
#[test]
fn euclidean_closedness_equals_balancing_residual() {
    let s = catenoid_annulus(1.0, 0.8, 12, 5).unwrap();
    let c = conjugate_conforming(&s.mesh, &s.positions).unwrap();
    let w = domain_weights(&s.mesh, &s.positions).unwrap();
    let g = euclidean_gradient(&s.mesh, &w, &s.positions);
    for v in 0..s.mesh.vertex_count() {
        if !s.mesh.is_boundary_vertex(v) {
            assert!((c.closedness[v] - g[v].length()).abs() < 1e-14, "{} vs {}", c.closedness[v], g[v].length());
        }
    }
}

/// Thm 103.5 on a flat (hence exactly minimal) mesh: M** = −M up to translation, to rounding;
/// and Thm 103.4: conjugate triangles are congruent to and parallel with the original ones.
#[test]
fn conjugating_a_flat_mesh_twice_gives_minus_m() {
    let s = rectangle_grid(1.5, 1.0, 7, 5, DiagonalPattern::Alternating).unwrap();
    let star = conjugate_conforming(&s.mesh, &s.positions).unwrap();
    assert!(star.integration_mismatch < 1e-14);
    let star2 = conjugate_nonconforming(&s.mesh, &star.corners).unwrap();
    let shift = star2.positions[0] + s.positions[0];
    let err = s.positions.iter().zip(&star2.positions).map(|(p, q)| (*q + *p - shift).length()).fold(0.0, f64::max);
    assert!(err < 1e-14, "M** + M not constant: {err}");
}

/// The discrete minimal half-catenoid (Pinkall–Polthier iteration in ℝ³, 600 steps: balancing
/// residual ≈ 1e-9) conjugates to a non-conforming half-helicoid: closedness = balancing at every
/// interior vertex, triangles congruent to and parallel with the catenoid's (Thm 103.4), M** = −M
/// (Thm 103.5), and the conjugate of each planar meridian is a straight line normal to its plane
/// (Thm 100.4: the conjugate midpoints of its edges differ by multiples of e_y), all to a small
/// multiple of the residual.
#[test]
fn discrete_catenoid_conjugates_to_a_helicoid() {
    let (s, cons) = super::half_catenoid(0.8, 12, 6).unwrap();
    let pp = pinkall_polthier_euclidean(&s.mesh, &cons, &s.positions, 600, HarmonicOptions::default()).unwrap();
    let m = &pp.image;
    let w = domain_weights(&s.mesh, m).unwrap();
    let g = euclidean_gradient(&s.mesh, &w, m);
    let residual = (0..m.len())
        .filter(|&v| cons[v] != EuclideanConstraint::Fixed)
        .map(|v| {
            if cons[v] == EuclideanConstraint::Free {
                g[v].length()
            } else {
                (g[v] - g[v].dot(DVec3::Y) * DVec3::Y).length()
            }
        })
        .fold(0.0, f64::max);
    assert!(residual < 1e-8, "catenoid not minimal: {residual}");
    let tol = 100.0 * residual;
    let star = conjugate_conforming(&s.mesh, m).unwrap();
    assert!(star.integration_mismatch < tol);
    for (v, &c) in star.closedness.iter().enumerate() {
        assert!((c - if s.mesh.is_boundary_vertex(v) { 0.0 } else { g[v].length() }).abs() < 1e-14);
    }
    for f in 0..s.mesh.face_count() {
        let p = s.mesh.face(f).map(|v| m[v]);
        let q = star.corners[f];
        for i in 0..3 {
            let (a, b) = ((p[(i + 1) % 3] - p[i]).length(), (q[(i + 1) % 3] - q[i]).length());
            assert!((a - b).abs() < tol, "face {f}: side {a} vs {b}");
        }
        let n = (p[1] - p[0]).cross(p[2] - p[0]).normalize();
        let n_star = (q[1] - q[0]).cross(q[2] - q[0]).normalize();
        assert!((n - n_star).length() < tol, "face {f} not parallel");
    }
    let star2 = conjugate_nonconforming(&s.mesh, &star.corners).unwrap();
    let shift = star2.positions[0] + m[0];
    let err = m.iter().zip(&star2.positions).map(|(p, q)| (*q + *p - shift).length()).fold(0.0, f64::max);
    assert!(err < tol, "M** + M not constant: {err}");
    for meridian_x in [1.0f64, -1.0] {
        let pts: Vec<DVec3> = (0..s.mesh.edge_count())
            .filter(|&e| {
                let [a, b] = s.mesh.edge_vertices(e);
                s.mesh.is_boundary_edge(e)
                    && [a, b].iter().all(|&v| {
                        cons[v] != EuclideanConstraint::Free && m[v].y.abs() < 1e-9 && m[v].x * meridian_x > 0.0
                    })
            })
            .map(|e| star.midpoints[e])
            .collect();
        assert!(pts.len() >= 5, "{}", pts.len());
        for p in &pts {
            let d = *p - pts[0];
            assert!((d - d.dot(DVec3::Y) * DVec3::Y).length() < tol, "meridian conjugate not a line ∥ e_y: {d}");
        }
    }
}

fn octant_radius_error(n: usize) -> (f64, f64) {
    let patch = ContourPatch::place(&triangle_polygon_mesh(n).unwrap(), &octant_triangle().unwrap()).unwrap();
    let pp =
        pinkall_polthier_s3(&patch.mesh, &patch.constraints, &patch.positions, 1, HarmonicOptions::default()).unwrap();
    let c = conjugate_s3(&patch.mesh, &pp.weights, &pp.image).unwrap();
    let pl = arc_planes(&patch, &c).unwrap();
    let m = DMat3::from_cols(pl[0].normal, pl[1].normal, pl[2].normal).transpose();
    let o = m.inverse() * DVec3::new(pl[0].height, pl[1].height, pl[2].height);
    let err = c.face_points.iter().map(|p| (*p - o).length() - 1.0).sum::<f64>() / c.face_points.len() as f64;
    (err.abs(), pl.iter().map(|p| p.spread).fold(0.0, f64::max))
}

/// The octant of the great S² conjugates to an octant of the unit sphere: the boundary planes are
/// exact (spread ≤ 1e-13) and the mean radius error about their common point shrinks like h²
/// (ratio 4 per halving; measured 3.79, 3.95, 3.99 for n = 4 → 32).
#[test]
fn octant_conjugates_to_unit_sphere_octant() {
    let e: Vec<(f64, f64)> = [4, 8, 16].iter().map(|&n| octant_radius_error(n)).collect();
    for &(_, spread) in &e {
        assert!(spread < 1e-13);
    }
    assert!(e[0].0 < 0.06 && e[2].0 < 0.004, "{e:?}");
    for k in 0..2 {
        let ratio = e[k].0 / e[k + 1].0;
        assert!((3.6..4.4).contains(&ratio), "ratio {ratio}");
    }
}

fn clifford_radius(n: usize) -> (f64, f64) {
    let patch =
        ContourPatch::place(&quadrilateral_polygon_mesh(n).unwrap(), &clifford_quadrilateral(0.6, 0.6).unwrap())
            .unwrap();
    let pp =
        pinkall_polthier_s3(&patch.mesh, &patch.constraints, &patch.positions, 5, HarmonicOptions::default()).unwrap();
    let c = conjugate_s3(&patch.mesh, &pp.weights, &pp.image).unwrap();
    let pl = arc_planes(&patch, &c).unwrap();
    let axis = pl[1].normal.cross(pl[3].normal).normalize();
    let m = DMat3::from_cols(pl[1].normal, pl[3].normal, axis).transpose();
    let o = m.inverse() * DVec3::new(pl[1].height, pl[3].height, 0.0);
    let r = c.face_points.iter().map(|p| (*p - o - (*p - o).dot(axis) * axis).length()).sum::<f64>()
        / c.face_points.len() as f64;
    (r, axis.cross(DVec3::X).length())
}

/// The Clifford-torus rectangle conjugates to a rectangle on a cylinder of radius ½ (H = 1) whose
/// axis is the Lie direction i of arcs 1 and 3; the radius error shrinks with refinement
/// (measured 2.5e-5, 1.9e-6 for n = 4, 8).
#[test]
fn clifford_rectangle_conjugates_to_cylinder_of_radius_half() {
    let (r4, a4) = clifford_radius(4);
    let (r8, a8) = clifford_radius(8);
    assert!(a4 < 1e-14 && a8 < 1e-14);
    assert!((r8 - 0.5).abs() < 1e-5 && (r8 - 0.5).abs() < 0.2 * (r4 - 0.5).abs(), "{r4} {r8}");
}

/// Lawson ξ₂,₂ quadrilateral (Fig. 5.5): the conjugate arcs lie exactly in their mirror planes,
/// the planes of arcs 1, 2, 3 meet at 120° (hexagonal symmetry), and arcs 2 and 4 are coplanar
/// (h2 = h4: same normal, same height) to rounding.
#[test]
fn lawson_quadrilateral_conjugates_to_hexagonal_planes() {
    let patch = ContourPatch::place(&quadrilateral_polygon_mesh(8).unwrap(), &lawson_quadrilateral().unwrap()).unwrap();
    let pp =
        pinkall_polthier_s3(&patch.mesh, &patch.constraints, &patch.positions, 10, HarmonicOptions::default()).unwrap();
    let c = conjugate_s3(&patch.mesh, &pp.weights, &pp.image).unwrap();
    let pl = arc_planes(&patch, &c).unwrap();
    assert!(pl.iter().all(|p| p.spread < 1e-12));
    for (i, j) in [(0, 1), (1, 2), (2, 0)] {
        assert!((pl[i].normal.angle_between(pl[j].normal) - 2.0 * PI / 3.0).abs() < 1e-14);
    }
    assert!((pl[1].normal - pl[3].normal).length() < 1e-15);
    assert!((pl[1].height - pl[3].height).abs() < 1e-12, "{} vs {}", pl[1].height, pl[3].height);
}

/// Small O,C-TO contours (l1 = 0.03, 105 triangles, 10 steps): the period-free handle ratio t* of
/// both branches is near the minimal surface's ≈ 0.208 (public data on Schoen's minimal O,C-TO,
/// K. Brakke's `octoadj`: t ≈ 0.208, a ≈ 1.634·l1 at the period-free point; measured 0.2015 and 0.2172, the
/// O(l1) splitting of the two branches), and a/l1 near 1.634 (measured 1.639, 1.658). Every
/// evaluation also passes the Thm 141 plane and corner-angle checks inside `evaluate_octo`.
#[test]
fn small_octo_contours_approach_the_minimal_handle_ratio() {
    let mut ts = Vec::new();
    for branch in [Branch::Plus, Branch::Minus] {
        let setup = OctoSetup::new(0.03, branch, 105, 10).unwrap();
        let family = OctoFamily { t0: 0.05, t1: 0.45 };
        let root = solve_octo_root(&setup, family, 1e-10).unwrap();
        let (t, period) = (root.evaluation.t, root.evaluation.period);
        assert!(period.period.abs() < 1e-9, "τ* = {}: period {}", root.tau, period.period);
        assert_eq!(t, family.t(root.tau), "the evaluation is the one at τ*");
        assert!((t - 0.208).abs() < 0.015, "{branch:?}: t* = {t}");
        assert!((period.half_size / 0.03 - 1.634).abs() < 0.04, "{branch:?}: a/l1 = {}", period.half_size / 0.03);
        ts.push(t);
    }
    // the branches lie on either side of the minimal value
    assert!(ts[0] < 0.208 && ts[1] > 0.208, "{ts:?}");
}

/// 48-fold reflection of a patch in the planes of arcs 1, 3, 5: the octahedral group B3.
#[test]
fn octo_reflection_group_has_order_48() {
    let d = crate::s3::octo_directions(Branch::Plus);
    let g = reflection_group(&[d[0], d[2], d[4]], 200).unwrap();
    assert_eq!(g.len(), 48);
}

/// The written O,C-TO patch (drawn through the edge points) has no saw-tooth rim: its boundary is
/// one closed polygon through the conjugate boundary points X*(m_e) and the five corner points only
/// — no cell centre — and each of them lies in its arc plane(s) to 1e-9
/// (`OctoSetup::plane_tolerance`, Thm 141 (3)); corner points lie on both planes of their corner.
#[test]
fn octo_patch_boundary_is_the_conjugate_boundary_polygon() {
    let setup = OctoSetup::new(0.3, Branch::Plus, 31, 5).unwrap();
    let e = evaluate_octo(&setup, 0.11).unwrap();
    let (pos, faces) = octo_patch_mesh(&e).unwrap();
    let mesh = &e.patch.mesh;
    let ne = mesh.edge_count();
    let nb = (0..ne).filter(|&k| mesh.is_boundary_edge(k)).count();
    let mut count = std::collections::BTreeMap::new();
    for f in &faces {
        for i in 0..3 {
            let (a, b) = (f[i], f[(i + 1) % 3]);
            *count.entry((a.min(b), a.max(b))).or_insert(0) += 1;
        }
    }
    let rim: Vec<(usize, usize)> = count.iter().filter(|(_, &c)| c == 1).map(|(&e, _)| e).collect();
    assert_eq!(rim.len(), nb + 5, "one rim edge per boundary point and per corner point");
    let mut on_rim: Vec<usize> = rim.iter().flat_map(|&(a, b)| [a, b]).collect();
    on_rim.sort_unstable();
    on_rim.dedup();
    let expected: Vec<usize> = (0..ne).filter(|&k| mesh.is_boundary_edge(k)).chain(ne..ne + 5).collect();
    assert_eq!(on_rim, expected, "rim = boundary edge points and corner points");
    for k in (0..ne).filter(|&k| mesh.is_boundary_edge(k)) {
        assert_eq!(Some(pos[k]), e.conjugate.boundary_points[k], "edge {k}: X*(m_e) is the boundary point");
    }
    let dist = |x: DVec3, k: usize| (x.dot(e.planes[k].normal) - e.planes[k].height).abs();
    for &v in &on_rim {
        let mut d: Vec<f64> = (0..5).map(|k| dist(pos[v], k)).collect();
        d.sort_by(f64::total_cmp);
        let planes_needed = if v < ne { 1 } else { 2 };
        assert!(d[planes_needed - 1] < 1e-9, "rim vertex {v}: plane distances {d:?}");
    }
}

/// Cor. 139 through the edge points: the octahedron's conjugate cube (edge 1/√3, centre 0) has its
/// edge points at the cube's edge midpoints (equal angles: X*(m_e) halves the dual edge), at
/// distance (1/√3)/√2 = 1/√6 from the centre; the midpoint surface is the cuboctahedron — 8
/// triangles of edge (1/√3)/√2 = 1/√6 and 6 planar squares (the vertex polygons) of the same edge,
/// each with its centre in the square's plane. Exact up to rounding (1e-14).
#[test]
fn octahedron_midpoint_surface_is_a_cuboctahedron() {
    let s = octahedron().unwrap();
    let x = on_s3(&s);
    let w = domain_weights(&s.mesh, &x).unwrap();
    let c = conjugate_s3(&s.mesh, &w, &x).unwrap();
    let centre = c.face_points.iter().fold(DVec3::ZERO, |a, &b| a + b) / c.face_points.len() as f64;
    let points = c.edge_points(&s.mesh, &x, &x).unwrap();
    assert_eq!(points.len(), 12);
    for (k, p) in points.iter().enumerate() {
        let [a, b] = {
            let h = s.mesh.edge_halfedge(k);
            [c.face_points[s.mesh.he_face(h)], c.face_points[s.mesh.he_face(s.mesh.twin(h).unwrap())]]
        };
        assert!((*p - 0.5 * (a + b)).length() < 1e-14, "edge {k}: not the dual edge's midpoint");
        assert!(((*p - centre).length() - 1.0 / 6f64.sqrt()).abs() < 1e-14);
    }
    let none = |_: usize, _: DVec3, _: DVec3| None;
    let (pos, faces) = SphericalConjugate::midpoint_surface(&s.mesh, &points, &none);
    assert_eq!((pos.len(), faces.len()), (12 + 6, 8 + 6 * 4));
    for f in &faces {
        let [a, b, cc] = f.map(|v| pos[v]);
        let n = (b - a).cross(cc - a);
        assert!(n.length() > 1e-3, "degenerate face {f:?}");
        // outward orientation, consistently for triangles and squares
        assert!(n.dot((a + b + cc) / 3.0 - centre) > 0.0 || n.dot(centre - (a + b + cc) / 3.0) > 0.0);
    }
    let orient: Vec<f64> = faces
        .iter()
        .map(|f| {
            let [a, b, cc] = f.map(|v| pos[v]);
            (b - a).cross(cc - a).dot((a + b + cc) / 3.0 - centre).signum()
        })
        .collect();
    assert!(orient.iter().all(|&o| o == orient[0]), "faces not consistently oriented");
    for f in &faces[..8] {
        for i in 0..3 {
            assert!(((pos[f[i]] - pos[f[(i + 1) % 3]]).length() - 1.0 / 6f64.sqrt()).abs() < 1e-14);
        }
    }
    for v in 12..18 {
        let square: Vec<DVec3> = faces.iter().filter(|f| f[0] == v).map(|f| pos[f[1]]).collect();
        assert_eq!(square.len(), 4);
        let n = (square[1] - square[0]).cross(square[2] - square[0]).normalize();
        for q in square.iter().chain([&pos[v]]) {
            assert!((*q - square[0]).dot(n).abs() < 1e-14, "vertex polygon {v} not planar");
        }
    }
}

/// The O,C-TO drawings at the period-free point (l1 = 0.3, branch +, 5 steps, t ∈ [0.05, 0.35])
/// for the thesis' 7/31/105/291 triangles. Drawn through the edge points X*(m_e), no rim vertex has
/// a neighbour beyond a plane that holds it and nothing lies beyond any of the five arc planes by
/// more than 1e-9 a (`OctoSetup::plane_tolerance`; measured ≤ 3e-13 a, the period residual). The
/// dual cells through the face points X*(T) fold (measured 7/4/10/18 rim vertices) and reach
/// beyond the planes exactly as far as the face points do (measured 0.70/0.14/0.18/0.19 a): the
/// fold is the dual graph's (negative cot weights at obtuse angles), not the drawing's rim.
#[test]
fn octo_edge_point_drawing_stays_inside_its_planes() {
    for n in THESIS_PENTAGON_SIZES {
        let setup = OctoSetup::new(0.3, Branch::Plus, n, 5).unwrap();
        let e = solve_octo_root(&setup, OctoFamily { t0: 0.05, t1: 0.35 }, 1e-10).unwrap().evaluation;
        let a = e.period.half_size;
        let max = |v: &[f64]| v.iter().copied().fold(0.0, f64::max);
        let (mp, mf) = octo_patch_mesh(&e).unwrap();
        let drawn = plane_sides(&mp, &mf, &e.planes, 1e-9);
        assert_eq!(drawn.rim_folds, 0, "{n} triangles: {drawn:?}");
        assert!(drawn.rim_points > 0 && max(&drawn.beyond) < 1e-9 * a, "{n} triangles: {drawn:?}");
        let (dp, df) = conjugate_patch_mesh(&e.patch, &e.conjugate, &e.planes);
        let dual = plane_sides(&dp, &df, &e.planes, 1e-9);
        let face_points = plane_sides(&e.conjugate.face_points, &[], &e.planes, 1e-9);
        assert!(dual.rim_folds > 0 && max(&dual.beyond) > 0.01 * a, "{n} triangles: {dual:?}");
        assert!((max(&dual.beyond) - max(&face_points.beyond)).abs() < 1e-12, "{n} triangles");
    }
}
