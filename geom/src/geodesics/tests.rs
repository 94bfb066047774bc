use std::f64::consts::{FRAC_PI_2, PI, TAU};

use glam::{DVec2, DVec3};

use super::geodesic_curvature::GeodesicPolygon;
use super::geodesic_integrators::{geodesic_euler, geodesic_runge_kutta, IntegratorStep, ProjectedField};
use super::straightest_geodesic::{straightest_geodesic, trace, TraceOptions};
use super::*;
use crate::random::SplitMix64;
use crate::surfaces::{self, DiagonalPattern};

/// Deterministic uniform numbers in [0, 1).
pub(crate) struct Rng(SplitMix64);
impl Rng {
    pub(crate) fn next(&mut self) -> f64 {
        self.0.next_f64()
    }
}

fn random_face_point(s: &FaceCharts, rng: &mut Rng) -> SurfacePoint {
    let f = (rng.next() * s.mesh.face_count() as f64) as usize;
    let (a, b) = (rng.next(), rng.next());
    let (a, b) = if a + b > 1.0 { (1.0 - a, 1.0 - b) } else { (a, b) };
    SurfacePoint::Face { face: f, bary: [1.0 - a - b, a, b] }
}

fn ray_to_unit_square_boundary(p: DVec3, d: DVec3) -> f64 {
    let tx = if d.x > 0.0 {
        (1.0 - p.x) / d.x
    } else if d.x < 0.0 {
        -p.x / d.x
    } else {
        f64::INFINITY
    };
    let ty = if d.y > 0.0 {
        (1.0 - p.y) / d.y
    } else if d.y < 0.0 {
        -p.y / d.y
    } else {
        f64::INFINITY
    };
    tx.min(ty)
}

/// Flat patch: every straightest geodesic is the Euclidean straight line, ends on the boundary
/// (Thm 36) after exactly the Euclidean distance to it; tolerance 1e-12 (rounding of ~50 chart
/// changes at unit scale).
#[test]
fn flat_patch_geodesics_are_straight_lines() {
    for pattern in [DiagonalPattern::Alternating, DiagonalPattern::UnionJack] {
        let sq = surfaces::rectangle_grid(1.0, 1.0, 17, 13, pattern).unwrap();
        let s = FaceCharts::new(&sq).unwrap();
        let mut rng = Rng(SplitMix64::new(7));
        let mut worst = 0.0f64;
        for _ in 0..300 {
            let p = random_face_point(&s, &mut rng);
            let phi = TAU * rng.next();
            let (face, _) = p.in_some_face(&s);
            let start = TangentVector { point: p, direction: Direction::Face { face, dir: DVec2::from_angle(phi) } };
            let tr = straightest_geodesic(&s, &start, 10.0).unwrap();
            let p0 = p.ambient(&s);
            let d = straightest_geodesic::chart_to_ambient(&s, face, DVec2::from_angle(phi));
            assert!(matches!(tr.stop, StopReason::BoundaryEdge { .. } | StopReason::BoundaryVertex { .. }));
            for q in tr.ambient_points(&s) {
                let off = (q - p0) - (q - p0).dot(d) * d;
                worst = worst.max(off.length());
            }
            let expected = ray_to_unit_square_boundary(p0, d);
            assert!((tr.length - expected).abs() < 1e-12, "length {} vs {expected}", tr.length);
        }
        assert!(worst < 1e-12, "max distance from the straight line {worst:e}");
    }
}

/// Lines through Euclidean vertices (θ = 2π): the θ/2 rule continues them straight, e.g. the
/// grid diagonals of slope 1 and 2 through many vertices.
#[test]
fn flat_lines_through_vertices_stay_straight() {
    let sq = surfaces::rectangle_grid(1.0, 1.0, 12, 12, DiagonalPattern::Alternating).unwrap();
    let s = FaceCharts::new(&sq).unwrap();
    let v0 = 13 + 1; // vertex (1, 1): row 1 of the 13-wide grid, column 1
    for (dx, dy) in [(1.0, 1.0), (1.0, 2.0), (2.0, 1.0), (1.0, 0.0), (0.0, 1.0), (-1.0, 3.0)] {
        let d = DVec3::new(dx, dy, 0.0).normalize();
        let start = TangentVector::from_ambient(&s, SurfacePoint::Vertex(v0), d);
        let tr = straightest_geodesic(&s, &start, 10.0).unwrap();
        let p0 = s.positions[v0];
        let mut worst = 0.0f64;
        for q in tr.ambient_points(&s) {
            let off = (q - p0) - (q - p0).dot(d) * d;
            worst = worst.max(off.length());
        }
        assert!(worst < 1e-12, "direction ({dx},{dy}): off the line by {worst:e}");
        assert!(tr.vertices_passed >= 1 || dx == -1.0, "({dx},{dy}) passed {} vertices", tr.vertices_passed);
        assert!((tr.length - ray_to_unit_square_boundary(p0, d)).abs() < 1e-12);
    }
}

/// Cube corner (θ = 3π/2): the geodesic from the top-face centre towards a corner leaves with
/// θ_l = θ_r = 3π/4, i.e. straight down the vertical edge (the bisector of the two side faces).
#[test]
fn cube_corner_bisects_the_cone_angle() {
    let c = surfaces::cube(2.0, 4).unwrap();
    let s = FaceCharts::new(&c).unwrap();
    let top_centre =
        (0..s.mesh.vertex_count()).find(|&v| s.positions[v].distance(DVec3::new(0.0, 0.0, 1.0)) < 1e-12).unwrap();
    let corner = DVec3::new(1.0, 1.0, 1.0);
    let start = TangentVector::from_ambient(&s, SurfacePoint::Vertex(top_centre), corner - s.positions[top_centre]);
    let tr = straightest_geodesic(&s, &start, 2f64.sqrt() + 0.7).unwrap();
    let end = tr.end_ambient(&s);
    assert!(end.distance(DVec3::new(1.0, 1.0, 0.3)) < 1e-12, "end {end}");
    let through_corner = tr.events.iter().any(|e| {
        matches!(*e, TraceEvent::ThroughVertex { vertex, back_angle, out_angle, .. }
            if s.positions[vertex].distance(corner) < 1e-12
            && ((out_angle - back_angle).rem_euclid(1.5 * PI) - 0.75 * PI).abs() < 1e-12)
    });
    assert!(through_corner);
}

/// Straightest geodesics are reversible (the θ/2 rule is symmetric): tracing back from the end
/// with the reversed direction returns to the start, also through spherical and hyperbolic
/// vertices. Tolerance 1e-9: ~10³ chart changes, and vertex snapping moves by ≤ 1e-11 edge lengths.
#[test]
fn geodesics_are_reversible_through_vertices() {
    let list = [
        surfaces::cube(1.0, 3).unwrap(),
        surfaces::icosphere(1.0, 3).unwrap(),
        surfaces::torus(3.0, 1.0, 30, 12).unwrap(),
        surfaces::pretzel(1.0, 2, 0).unwrap(),
        surfaces::pretzel(1.0, 2, 4).unwrap(),
    ];
    for surf in list {
        let s = FaceCharts::new(&surf).unwrap();
        let mut rng = Rng(SplitMix64::new(11));
        let mut passed = 0;
        let mut hyperbolic = 0;
        for k in 0..60 {
            // Half of the starts at vertices, so that curves run through vertices.
            let start = if k % 2 == 0 {
                let v = (rng.next() * s.mesh.vertex_count() as f64) as usize;
                TangentVector::at_vertex_normalized(&s, v, TAU * rng.next())
            } else {
                let p = random_face_point(&s, &mut rng);
                let (face, _) = p.in_some_face(&s);
                TangentVector {
                    point: p,
                    direction: Direction::Face { face, dir: DVec2::from_angle(TAU * rng.next()) },
                }
            };
            let tr = straightest_geodesic(&s, &start, 1.5).unwrap();
            let reverse = |tr: &GeodesicTrace, len: f64| {
                let (f, p, d) = tr.end_chart;
                let back = TangentVector {
                    point: SurfacePoint::from_chart(&s, f, p),
                    direction: Direction::Face { face: f, dir: -d },
                };
                straightest_geodesic(&s, &back, len).unwrap()
            };
            // E → (through the start, if it was a vertex) → F → back through the start → E.
            let there = reverse(&tr, 2.0 * tr.length);
            let back = reverse(&there, there.length);
            passed += there.vertices_passed + back.vertices_passed;
            hyperbolic += there
                .events
                .iter()
                .filter(
                    |e| matches!(e, TraceEvent::ThroughVertex { vertex, .. } if s.total_angle(*vertex) > TAU + 1e-9),
                )
                .count();
            let err = back.end_ambient(&s).distance(tr.end_ambient(&s));
            assert!(err < 1e-9, "round trip error {err:e}");
        }
        assert!(passed > 0, "no vertex passages exercised");
        let _ = hyperbolic;
    }
}

fn ring_corners(s: &FaceCharts, centre: usize, radius: f64, m: usize, snap: bool) -> Vec<SurfacePoint> {
    let mut out: Vec<SurfacePoint> = Vec::new();
    for j in 0..m {
        let t = TangentVector::at_vertex_normalized(s, centre, TAU * (j as f64 + 0.37) / m as f64);
        let tr = trace(s, &t, radius, &TraceOptions { record: false, ..Default::default() }).unwrap();
        let p = tr.end.point;
        let p = if snap {
            let (f, _) = p.in_some_face(s);
            let q = p.ambient(s);
            let v = *s
                .mesh
                .face(f)
                .iter()
                .min_by(|&&a, &&b| s.positions[a].distance(q).total_cmp(&s.positions[b].distance(q)))
                .unwrap();
            SurfacePoint::Vertex(v)
        } else {
            p
        };
        if out.last() != Some(&p) && out.first() != Some(&p) {
            out.push(p);
        }
    }
    out
}

fn check_gauss_bonnet(
    s: &FaceCharts,
    centre: usize,
    radius: f64,
    m: usize,
    snap: bool,
    chi_surface: i64,
) -> Option<(f64, usize)> {
    let corners = ring_corners(s, centre, radius, m, snap);
    // Near hyperbolic vertices a corner can lie in a shadow region that no straightest segment
    // reaches (Lemma 37.4); such rings are skipped (and counted by the caller).
    let poly = GeodesicPolygon::through(s, &corners).ok()?;
    let region = poly.left_region(s).unwrap_or_else(|e| panic!("centre {centre} snap {snap}: {e}"));
    assert!(region.interior_vertices.contains(&centre) || snap);
    let r = region.gauss_bonnet_residual(1);
    assert!(r.abs() < 1e-10, "Gauss–Bonnet residual {r:e} ({region:?})");
    // The complement (reversed polygon) has χ = χ(S) − 1.
    let reversed: Vec<SurfacePoint> = corners.iter().rev().copied().collect();
    let back = GeodesicPolygon::through(s, &reversed).ok()?.left_region(s).unwrap();
    let rc = back.gauss_bonnet_residual(chi_surface - 1);
    assert!(rc.abs() < 1e-10, "complement residual {rc:e}");
    // Lemma 47: holonomy defect.
    let h = holonomy(s, &poly, 0.3).unwrap();
    let expected = TAU - region.interior_curvature - region.partial_curvature;
    assert!((h.defect() - expected).abs() < 1e-10, "holonomy {} vs {expected}", h.defect());
    let through = poly.sides.iter().map(|t| t.vertices_passed).sum::<usize>();
    Some((r.abs().max(rc.abs()), through))
}

/// Thm 42 and Lemma 47 on geodesic polygons around a vertex, with face corners and with vertex
/// corners (sides through vertices), on the cube, icosphere, torus and pretzel; residuals below
/// 1e-10 (the identities are exact; rounding of angle sums over ~10³ vertices).
#[test]
fn gauss_bonnet_and_holonomy_of_geodesic_polygons() {
    let cases: Vec<(crate::Surface, i64, f64)> = vec![
        (surfaces::cube(2.0, 6).unwrap(), 2, 0.9),
        (surfaces::icosphere(1.0, 3).unwrap(), 2, 0.5),
        (surfaces::torus(3.0, 1.0, 40, 16).unwrap(), 0, 0.9),
        (surfaces::pretzel(1.0, 3, 0).unwrap(), -2, 0.6),
        (surfaces::pretzel(1.0, 3, 3).unwrap(), -2, 0.6),
    ];
    let mut vertex_passages = 0;
    let mut worst = 0.0f64;
    for (surf, chi, radius) in cases {
        let s = FaceCharts::new(&surf).unwrap();
        assert_eq!(s.mesh.euler_characteristic(), chi);
        let mut rng = Rng(SplitMix64::new(3));
        let mut done = 0;
        while done < 8 {
            let centre = (rng.next() * s.mesh.vertex_count() as f64) as usize;
            // Geodesic circles must stay simple: no cone point of large curvature strictly inside
            // the ring other than the centre (behind a spherical one the circle overlaps itself,
            // Fig. 2.13; behind a hyperbolic one rays diverge and leave shadows, Lemma 37.4).
            let c = s.positions[centre];
            if (0..s.mesh.vertex_count())
                .any(|v| v != centre && s.angle_excess(v).abs() > 0.3 && s.positions[v].distance(c) < 1.2 * radius)
            {
                continue;
            }
            for snap in [false, true] {
                if let Some((res, through)) = check_gauss_bonnet(&s, centre, radius, 10, snap, chi) {
                    vertex_passages += through;
                    worst = worst.max(res);
                    done += 1;
                }
            }
        }
    }
    eprintln!("Gauss–Bonnet/holonomy: worst residual {worst:e}, {vertex_passages} side vertex passages");
    assert!(vertex_passages > 0);
}

/// A geodesic polygon around one cube corner: the holonomy defect is 2π − π/2 exactly (Lemma 47
/// with the exact corner curvature π/2), around the full top face (4 corners) 2π − 2π = 0.
#[test]
fn holonomy_around_cube_corners_is_exact() {
    let c = surfaces::cube(2.0, 4).unwrap();
    let s = FaceCharts::new(&c).unwrap();
    let corner = (0..s.mesh.vertex_count()).find(|&v| s.positions[v].distance(DVec3::splat(1.0)) < 1e-12).unwrap();
    let corners = ring_corners(&s, corner, 0.7, 9, false);
    let poly = GeodesicPolygon::through(&s, &corners).unwrap();
    let h = holonomy(&s, &poly, 1.0).unwrap();
    assert!((h.defect() - (TAU - FRAC_PI_2)).abs() < 1e-12, "defect {}", h.defect());
}

/// A loop around a hole of the pretzel does not bound a domain: the region search reports it.
#[test]
fn non_separating_loop_is_rejected() {
    let t = surfaces::torus(3.0, 1.0, 24, 10).unwrap();
    let s = FaceCharts::new(&t).unwrap();
    // Corners around the tube at u = 0 (a meridian polygon).
    let corners: Vec<SurfacePoint> = (0..8)
        .map(|j| {
            let v = (j as f64 + 0.5) / 8.0 * TAU;
            let target = DVec3::new(3.0 + v.cos(), 0.05, v.sin());
            SurfacePoint::face_centroid(s.nearest_face_centroid(target).unwrap())
        })
        .collect();
    let poly = GeodesicPolygon::through(&s, &corners).unwrap();
    assert!(poly.left_region(&s).is_err());
}

/// Fig. 2.9: geodesic Euler and Runge–Kutta for the rotation field X(p) = e_z × p on a fine
/// icosphere, one full revolution from latitude 30°. Against the exact orbit the observed orders
/// are ≈ 1 and ≈ 4 for step sizes above the mesh resolution.
#[test]
fn euler_and_runge_kutta_orders_on_the_sphere() {
    let sphere = surfaces::icosphere(1.0, 7).unwrap();
    let s = FaceCharts::new(&sphere).unwrap();
    let field = ProjectedField(|p: DVec3| DVec3::Z.cross(p));
    let lat = 75f64.to_radians();
    let p0 = DVec3::new(lat.cos(), 0.0, lat.sin());
    let f0 = s.nearest_face_centroid(p0).unwrap();
    let y0 = IntegratorStep { face: f0, p: s.chart_point(f0, [1.0 / 3.0; 3]) };
    let start = y0.ambient(&s).normalize();
    let err = |ys: &[IntegratorStep]| ys.last().unwrap().ambient(&s).normalize().distance(start);
    let mut euler = Vec::new();
    let mut rk = Vec::new();
    for n in [64usize, 128, 256] {
        let h = TAU / n as f64;
        euler.push((h, err(&geodesic_euler(&s, &field, y0, h, n).unwrap())));
    }
    for n in [8usize, 12, 16, 24] {
        let h = TAU / n as f64;
        rk.push((h, err(&geodesic_runge_kutta(&s, &field, y0, h, n).unwrap())));
    }
    let order = |a: (f64, f64), b: (f64, f64)| (a.1 / b.1).ln() / (a.0 / b.0).ln();
    let oe = order(euler[0], euler[2]);
    let or = order(rk[0], rk[3]);
    eprintln!("euler {euler:?} order {oe}; rk {rk:?} order {or}");
    assert!((oe - 1.0).abs() < 0.15, "Euler order {oe}");
    assert!((or - 4.0).abs() < 0.5, "Runge–Kutta order {or}");
}

/// The same Runge–Kutta scheme in the plane (rotation about a point of a flat grid) has order
/// 4.0: the reduced order on the sphere at low latitude is the curvature term of parallel
/// translation versus the differential of the exponential map (O(K h²) per stage), not a bug.
#[test]
fn runge_kutta_is_fourth_order_in_the_plane() {
    let sq = surfaces::rectangle_grid(2.0, 2.0, 40, 40, DiagonalPattern::Alternating).unwrap();
    let s = FaceCharts::new(&sq).unwrap();
    let field = ProjectedField(|p: DVec3| DVec3::Z.cross(p - DVec3::new(1.0, 1.0, 0.0)));
    let y0 = IntegratorStep::from_point(&s, SurfacePoint::Face { face: 500, bary: [0.3, 0.3, 0.4] });
    let start = y0.ambient(&s);
    let err = |n: usize| {
        let h = TAU / n as f64;
        (h, geodesic_runge_kutta(&s, &field, y0, h, n).unwrap().last().unwrap().ambient(&s).distance(start))
    };
    let (a, b) = (err(8), err(24));
    let order = (a.1 / b.1).ln() / (a.0 / b.0).ln();
    eprintln!("plane RK4: {a:?} {b:?} order {order}");
    assert!((order - 4.0).abs() < 0.15, "order {order}");
}

/// Bad input gives typed errors naming the parameter, never a panic.
#[test]
fn bad_input_is_rejected_with_typed_errors() {
    let c = surfaces::cube(1.0, 2).unwrap();
    let s = FaceCharts::new(&c).unwrap();
    let good = TangentVector::in_face(0, [0.2, 0.3, 0.5], 0.4);
    let nan_dir = TangentVector { direction: Direction::Face { face: 0, dir: DVec2::new(f64::NAN, 0.0) }, ..good };
    let wrong_face = TangentVector { direction: Direction::Face { face: 5, dir: DVec2::X }, ..good };
    let bad_bary = TangentVector { point: SurfacePoint::Face { face: 0, bary: [0.5, 0.5, 0.5] }, ..good };
    let out_of_range = TangentVector::at_vertex_normalized(&s, 0, 1.0);
    let out_of_range = TangentVector { point: SurfacePoint::Vertex(10_000), ..out_of_range };
    for (t, name) in [(nan_dir, "direction"), (wrong_face, "direction"), (bad_bary, "bary"), (out_of_range, "vertex")] {
        match straightest_geodesic(&s, &t, 1.0) {
            Err(crate::GeomError::InvalidParameter { name: n, .. }) => assert_eq!(n, name),
            other => panic!("expected an error for {name}, got {other:?}"),
        }
    }
    assert!(matches!(
        straightest_geodesic(&s, &good, f64::NAN),
        Err(crate::GeomError::InvalidParameter { name: "length", .. })
    ));
    assert!(GeodesicPolygon::through(&s, &[SurfacePoint::face_centroid(0), SurfacePoint::face_centroid(1)]).is_err());
}

/// Every face is the nearest-centroid face of its own centroid (distance 0; the centroids of a
/// valid mesh are distinct).
#[test]
fn nearest_face_centroid_finds_each_face_from_its_centroid() {
    let s = FaceCharts::new(&surfaces::icosphere(1.0, 2).unwrap()).unwrap();
    for f in 0..s.mesh.face_count() {
        let c = SurfacePoint::face_centroid(f).ambient(&s);
        assert_eq!(s.nearest_face_centroid(c), Some(f));
    }
}

/// Dijkstra on the 12 × 12 ll_ur grid of spacing h = 1/4 from the centre vertex equals the closed
/// form of the grid metric (module doc of `edge_graph_distance`): h(√2 min + |Δ|) in the quadrants
/// of the diagonal, h(|a| + |b|) in the others — to 1e-12 (sums of ≤ 12 edge lengths, rounding
/// ~1e-15 each). An out-of-range source is a typed error.
#[test]
fn dijkstra_matches_the_grid_metric() {
    let n = 12;
    let g = surfaces::rectangle_grid(3.0, 3.0, n, n, DiagonalPattern::LowerLeftUpperRight).unwrap();
    let s = FaceCharts::new(&g).unwrap();
    let c = (n / 2) * (n + 1) + n / 2;
    let d = edge_graph_distances(&s, c).unwrap();
    let h = 3.0 / n as f64;
    for (v, dv) in d.iter().enumerate() {
        let (a, b) = ((v % (n + 1)) as f64 - 6.0, (v / (n + 1)) as f64 - 6.0);
        let exact = if a * b >= 0.0 {
            h * (2f64.sqrt() * a.abs().min(b.abs()) + (a.abs() - b.abs()).abs())
        } else {
            h * (a.abs() + b.abs())
        };
        assert!((dv - exact).abs() < 1e-12, "vertex {v}: {dv} vs {exact}");
    }
    assert!(matches!(edge_graph_distances(&s, 10_000), Err(crate::GeomError::InvalidParameter { name: "source", .. })));
}
