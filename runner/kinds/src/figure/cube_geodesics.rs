//! Figures 2.4, 2.5 and 2.8: straightest geodesics (thesis §2.2–2.4) through the vertices of
//! voxel surfaces with subdivided unit faces, with a row of the `data` table for every number a
//! picture shows:
//!
//! - 2.4: a pencil of parallel straightest geodesics through a spherical vertex (a convex corner
//!   of an L-shaped union of three unit cubes, θ = 3π/2) and a hyperbolic one (its inner corner,
//!   θ = 5π/2). Checked: θ against the exact cone angles and θ_l − θ_r = 0 at the vertex (Def. 34)
//!   from the trace's own vertex event.
//! - 2.5: at the spherical vertex the straightest geodesic a → p → b is not shortest (Lemma
//!   37.2): the two straight lines of the unfolded cone on either side, shot from a at the angle
//!   the law of cosines gives for the curve angle β = θ/2 at p, reach b with length
//!   √(r_a² + r_b² − 2 r_a r_b cos β) < r_a + r_b. At the hyperbolic vertex every outbound
//!   direction with θ_l, θ_r ∈ [π, θ − π] continues as a shortest curve (Lemma 37.3); the middle
//!   one is the straightest.
//! - 2.8: vectors parallel-translated along two straightest geodesics γ₁, γ₂ passing on either
//!   side of a cube corner and along a closed geodesic polygon δ around it (Def. 45, Lemma 46:
//!   along a straightest geodesic the vector is constant in the trace's developed plane), drawn
//!   as arrows of one length on the faces at each curve's start, cube-edge crossings and end, in
//!   the colour of their curve, with a key. Checked:
//!   the vector's rotation around δ against the enclosed curvature K = π/2 (Lemma 47), and
//!   geom's holonomy defect 2πχ − K.

use std::f64::consts::{FRAC_PI_2, PI, TAU};

use glam::{DVec2, DVec3, IVec3};

use geom::geodesics::{
    chart_to_ambient, holonomy, straightest_geodesic, Direction, FaceCharts, GeodesicPolygon, GeodesicTrace,
    SurfacePoint, TangentVector, TraceEvent,
};
use geom::mesh::VertexId;
use geom::surfaces::{cube, voxel_surface};
use geom::Surface;

use super::common::{
    check, line, locate, marked_panel, nearest_vertex, panel, panel_size, render_mesh, BACKGROUND, GRID, SHORTEST,
    STRAIGHTEST,
};
use super::diagrams::{category_key, Diagram};
use polycmc_engine::kind::{in_range, KindError, PointOutput, Rejection};
use polycmc_engine::params;
use polycmc_render::{compose, Image, Panel, Polyline, Scene};

params! {
    /// Parameters of Figs. 2.4, 2.5 and 2.8.
    pub struct CubeGeodesics {
        /// Panel width and height in pixels.
        size: u32 = 920,
        /// Print scale: the figure is drawn at least 1800 · `scale` pixels wide, its panels grown
        /// from `size` as needed.
        scale: f64 = 1.0,
        /// Subdivision of each unit cube face.
        subdivision: usize = 4,
    }
}

impl CubeGeodesics {
    pub(super) fn validate(&self) -> Result<(), Rejection> {
        panel_size(self.size)?;
        in_range("subdivision", self.subdivision, 1..=32)
    }
}

/// The L-shaped union of three unit cubes with its convex corner p = (2, 0, 1) (θ = 3π/2) and
/// its inner corner q = (1, 1, 1) (θ = 5π/2).
struct LShape {
    surface: Surface,
    s: FaceCharts,
    spherical: VertexId,
    hyperbolic: VertexId,
}

impl LShape {
    fn new(p: &CubeGeodesics) -> Result<LShape, KindError> {
        let surface = voxel_surface(&[IVec3::ZERO, IVec3::X, IVec3::Y], p.subdivision)?;
        let s = FaceCharts::new(&surface)?;
        let at = |q: DVec3| nearest_vertex(&surface, q);
        let (spherical, hyperbolic) = (at(DVec3::new(2.0, 0.0, 1.0)), at(DVec3::ONE));
        Ok(LShape { surface, s, spherical, hyperbolic })
    }
}

/// Start of a straightest geodesic aimed at vertex v from v + r·u (u a unit vector in the plane
/// of a face at v: the approach lies in that face).
fn aimed_at(s: &FaceCharts, v: VertexId, u: DVec3, r: f64) -> Result<TangentVector, KindError> {
    let x = s.positions[v] + r * u;
    let point = locate(s, x).ok_or_else(|| KindError(format!("no face contains the start point {x}")))?;
    Ok(TangentVector::from_ambient(s, point, -u))
}

/// A straightest geodesic through a vertex: its start (aimed at the vertex), the trace, and its
/// curve angles (θ_l, θ_r, back angle coordinate) at the vertex.
type Through = (TangentVector, GeodesicTrace, (f64, f64, f64));

/// The curve angles (θ_l, θ_r) of a trace at its passage through v (None if it missed v).
fn curve_angles(s: &FaceCharts, tr: &GeodesicTrace, v: VertexId) -> Option<(f64, f64, f64)> {
    tr.events.iter().find_map(|e| match *e {
        TraceEvent::ThroughVertex { vertex, back_angle, out_angle, .. } if vertex == v => {
            let theta = s.total_angle(v);
            let left = (out_angle - back_angle).rem_euclid(theta);
            Some((left, theta - left, back_angle))
        }
        _ => None,
    })
}

/// The straightest geodesic from distance r before v through v to distance r behind it, with its
/// curve angles at v.
fn through(s: &FaceCharts, v: VertexId, u: DVec3, r: f64) -> Result<Through, KindError> {
    let a = aimed_at(s, v, u, r)?;
    let tr = straightest_geodesic(s, &a, 2.0 * r)?;
    let angles =
        curve_angles(s, &tr, v).ok_or_else(|| KindError(format!("the geodesic aimed at vertex {v} missed it")))?;
    Ok((a, tr, angles))
}

/// Chart direction `d` of a face point turned by `angle`.
fn turned(t: &TangentVector, angle: f64) -> TangentVector {
    match t.direction {
        Direction::Face { face, dir } => {
            TangentVector { direction: Direction::Face { face, dir: DVec2::from_angle(angle).rotate(dir) }, ..*t }
        }
        Direction::Vertex { angle: a } => TangentVector { direction: Direction::Vertex { angle: a + angle }, ..*t },
    }
}

/// Unit direction in the top face (z = 1) at angle ψ from the x-axis, pointing from the vertex to
/// the start of the inbound geodesic (ψ away from the mesh edges and diagonals).
fn inbound(psi_deg: f64) -> DVec3 {
    let psi = psi_deg.to_radians();
    DVec3::new(psi.cos(), psi.sin(), 0.0)
}
/// Spherical vertex (2, 0, 1): approach over the top face from 145° (the face lies at 90°–180°).
const FROM_SPHERICAL: f64 = 145.0;
/// Hyperbolic vertex (1, 1, 1): approach over the top face of the cube at the origin, from 215°.
const FROM_HYPERBOLIC: f64 = 215.0;
/// Distance of the start from the vertex.
const REACH: f64 = 0.6;

/// Figure 2.4: pencils of parallel straightest geodesics through a spherical and a hyperbolic vertex.
pub(super) fn through_vertices(p: &CubeGeodesics, out: &mut PointOutput) -> Result<Image, KindError> {
    let l = LShape::new(p)?;
    let s = &l.s;
    let mesh = render_mesh(&l.surface);
    let mut panels = Vec::new();
    for (k, (v, from, exact, name, view)) in [
        (l.spherical, FROM_SPHERICAL, 1.5 * PI, "spherical vertex, θ = 3π/2", (-45.0, 35.0)),
        (l.hyperbolic, FROM_HYPERBOLIC, 2.5 * PI, "hyperbolic vertex, θ = 5π/2", (45.0, 35.0)),
    ]
    .into_iter()
    .enumerate()
    {
        let (a, tr, (left, right, _)) = through(s, v, inbound(from), REACH)?;
        check(
            out,
            k,
            "vertex_angle",
            s.total_angle(v),
            exact,
            "cone angle: three (five) right angles of the unit cubes",
        );
        check(out, k, "left_minus_right_angle", left - right, 0.0, "Def. 34: equal curve angles at the vertex");
        let mut curves = vec![line(s, &tr, STRAIGHTEST)];
        for j in [-3i32, -2, -1, 1, 2, 3] {
            let side = FRAC_PI_2 * f64::from(j.signum());
            let offset = straightest_geodesic(s, &turned(&a, side), 0.1 * f64::from(j.abs()))?;
            let (face, q, e) = offset.end_chart;
            let start = TangentVector {
                point: SurfacePoint::from_chart(s, face, q),
                direction: Direction::Face { face, dir: DVec2::from_angle(-side).rotate(e) },
            };
            curves.push(line(s, &straightest_geodesic(s, &start, 2.0 * REACH)?, SHORTEST));
        }
        let focus: Vec<DVec3> = curves.iter().flat_map(|c| c.points.iter().copied()).collect();
        let scene = Scene::new(&mesh).wireframe(GRID).curves(&curves);
        panels.push(panel(p.size, &scene, &focus, view, name.to_string()));
    }
    Ok(compose(&panels, 2, Some("Figure 2.4: straightest geodesics through vertices"), None, BACKGROUND))
}

/// Figure 2.5: straightest vs shortest at a spherical vertex (two shorter curves exist) and the
/// family of shortest continuations at a hyperbolic vertex.
pub(super) fn shortest_at_vertices(p: &CubeGeodesics, out: &mut PointOutput) -> Result<Image, KindError> {
    let l = LShape::new(p)?;
    let s = &l.s;
    let mesh = render_mesh(&l.surface);
    // Spherical vertex: the straightest a → p → b and the two straight lines of the unfolded cone.
    let (a, tr, (left, _, _)) = through(s, l.spherical, inbound(FROM_SPHERICAL), REACH)?;
    let b = tr.end_ambient(s);
    let beta = left; // = θ/2 on both sides
    let length = (2.0 * REACH * REACH * (1.0 - beta.cos())).sqrt();
    let turn = (REACH * beta.sin()).atan2(REACH - REACH * beta.cos());
    let mut curves = vec![line(s, &tr, STRAIGHTEST)];
    for (k, sign) in [(0, 1.0), (1, -1.0)] {
        let short = straightest_geodesic(s, &turned(&a, sign * turn), length)?;
        let side = if k == 0 { "left" } else { "right" };
        check(
            out,
            0,
            &format!("shortest_{side}_miss"),
            short.end_ambient(s).distance(b),
            0.0,
            "law of cosines in the unfolded cone (Lemma 37.2)",
        );
        check(
            out,
            0,
            &format!("shortest_{side}_vertices_passed"),
            short.vertices_passed as f64,
            0.0,
            "the shorter curve avoids the vertex",
        );
        curves.push(line(s, &short, SHORTEST));
    }
    check(
        out,
        0,
        "shortest_over_straightest",
        length / tr.length,
        (0.5 * beta).sin(),
        "2r sin(β/2) / 2r with β = 3π/4",
    );
    let focus: Vec<DVec3> = curves.iter().flat_map(|c| c.points.iter().copied()).collect();
    let path = tr.ambient_points(s);
    let marks = [(path[0], "a"), (s.positions[l.spherical], "p"), (b, "b")];
    let mut panels = vec![marked_panel(
        p.size,
        &Scene::new(&mesh).wireframe(GRID).curves(&curves),
        &focus,
        (-45.0, 35.0),
        "spherical p: a → p → b is not shortest".into(),
        &marks,
    )];

    // Hyperbolic vertex: outbound directions back + π + k(θ − 2π)/4, k = 0 … 4.
    let q = l.hyperbolic;
    let theta = s.total_angle(q);
    let (_, tr, (_, _, back)) = through(s, q, inbound(FROM_HYPERBOLIC), REACH)?;
    let inbound: Vec<DVec3> = tr
        .ambient_points(s)
        .into_iter()
        .take_while(|x| x.distance(s.positions[q]) > 1e-12)
        .chain([s.positions[q]])
        .collect();
    let mut curves = vec![Polyline::new(inbound, STRAIGHTEST)];
    let (mut smallest, mut middle) = (f64::INFINITY, f64::NAN);
    for k in 0..5 {
        let out_angle = back + PI + k as f64 * (theta - TAU) / 4.0;
        let left = (out_angle - back).rem_euclid(theta);
        smallest = smallest.min(left.min(theta - left));
        let start = TangentVector {
            point: SurfacePoint::Vertex(q),
            direction: Direction::Vertex { angle: out_angle.rem_euclid(theta) },
        };
        let cont = straightest_geodesic(s, &start, REACH)?;
        if k == 2 {
            middle = left - 0.5 * theta;
        }
        curves.push(line(s, &cont, if k == 2 { STRAIGHTEST } else { SHORTEST }));
    }
    check(out, 1, "family_smallest_curve_angle", smallest, PI, "Lemma 37.3: θ_l, θ_r ∈ [π, θ − π], the extremes at π");
    check(
        out,
        1,
        "middle_member_minus_straightest",
        middle,
        0.0,
        "Lemma 37.3: only the middle member is straightest (θ_l = θ/2)",
    );
    let focus: Vec<DVec3> = curves.iter().flat_map(|c| c.points.iter().copied()).collect();
    panels.push(marked_panel(
        p.size,
        &Scene::new(&mesh).wireframe(GRID).curves(&curves),
        &focus,
        (45.0, 35.0),
        "hyperbolic q: many shortest continuations".into(),
        &[(s.positions[q], "q")],
    ));
    Ok(compose(&panels, 2, Some("Figure 2.5: shortest geodesics at vertices"), None, BACKGROUND))
}

// ── Figure 2.8 ──

/// The curves' colours of Fig. 2.8 (with their arrows): γ₁ crimson, γ₂ blue, δ amber.
const GAMMA_1: [f32; 3] = STRAIGHTEST;
const GAMMA_2: [f32; 3] = SHORTEST;
const DELTA: [f32; 3] = [0.85, 0.5, 0.05];

/// Arrows of a vector parallel-translated along a straightest trace (Lemma 46: constant in the
/// developed plane) at its start, where it crosses onto another plane of the cube (a cube edge)
/// and at its end; `w` is the vector in the chart of the trace's first face. Pushes (base,
/// vector, face normal) to `arrows` and returns the vector at the end (end face's chart).
fn translated_arrows(s: &FaceCharts, tr: &GeodesicTrace, w: DVec2, arrows: &mut Vec<[DVec3; 3]>) -> DVec2 {
    let Some(first) = tr.segments.first() else { return w };
    let w_dev = first.rot.rotate(w);
    let unrotate = |rot: DVec2| DVec2::new(rot.x, -rot.y).rotate(w_dev);
    let normal = |face: usize| {
        let [i, j, k] = s.mesh.face(face).map(|v| s.positions[v]);
        (j - i).cross(k - i).normalize()
    };
    let mut plane: Option<DVec3> = None;
    for seg in &tr.segments {
        let n = normal(seg.face);
        // Faces of one cube side share their normal to rounding; 1e-9 tells the sides apart.
        if plane.is_none_or(|m| m.distance(n) > 1e-9) {
            arrows.push([s.ambient(seg.face, seg.a), chart_to_ambient(s, seg.face, unrotate(seg.rot)), n]);
            plane = Some(n);
        }
    }
    if let Some(seg) = tr.segments.last() {
        arrows.push([s.ambient(seg.face, seg.b), chart_to_ambient(s, seg.face, unrotate(seg.rot)), normal(seg.face)]);
    }
    tr.segments.last().map_or(w, |seg| unrotate(seg.rot))
}

/// An arrow of world length `length` along `vector` at `base`, lying in the plane normal to
/// `normal` (lifted off it by 0.2 % of the length so the surface does not hide it): its shaft
/// and a head of two strokes at ±25°.
fn arrow_on_face([base, vector, normal]: [DVec3; 3], length: f64, colour: [f32; 3]) -> [Polyline; 2] {
    let lift = normal * 2e-3 * length;
    let d = vector.normalize_or_zero();
    let side = normal.cross(d);
    let (a, tip) = (base + lift, base + lift + d * length);
    let (c, sn) = (25f64.to_radians().cos(), 25f64.to_radians().sin());
    let head = |sign: f64| tip - 0.3 * length * (d * c + side * sn * sign);
    [
        Polyline { width: 2.5, ..Polyline::new(vec![a, tip], colour) },
        Polyline { width: 2.5, ..Polyline::new(vec![head(1.0), tip, head(-1.0)], colour) },
    ]
}

/// `w` in the chart of face `from` expressed in the chart of `to` (the same face, or a neighbour
/// across a shared edge: unfolding).
fn chart_vector_in(s: &FaceCharts, from: usize, w: DVec2, to: usize) -> Result<DVec2, KindError> {
    if from == to {
        return Ok(w);
    }
    (0..3)
        .map(|i| s.mesh.face_halfedge(from, i))
        .find_map(|h| s.mesh.twin(h).filter(|&t| s.mesh.he_face(t) == to).map(|t| s.unfold_direction(h, t, w)))
        .ok_or_else(|| KindError(format!("polygon corner between non-adjacent faces {from} and {to}")))
}

/// Figure 2.8: parallel translation along γ₁, γ₂ (straightest, on either side of a cube corner)
/// and along a closed geodesic polygon δ around it.
pub(super) fn parallel_translation(p: &CubeGeodesics, out: &mut PointOutput) -> Result<Image, KindError> {
    let surface = cube(2.0, p.subdivision)?;
    let s = FaceCharts::new(&surface)?;
    let corner = nearest_vertex(&surface, DVec3::ONE);
    let mut arrows: Vec<(Vec<[DVec3; 3]>, [f32; 3])> = Vec::new();
    let start = aimed_at(&s, corner, inbound(235.0), 1.0)?;
    let mut curves = Vec::new();
    for (k, side) in [0.3, -0.3].into_iter().enumerate() {
        let t = turned(&start, side);
        let Direction::Face { dir, .. } = t.direction else { unreachable!() };
        let tr = straightest_geodesic(&s, &t, 2.0)?;
        let w = DVec2::from_angle(1.2).rotate(dir) * 0.8;
        let colour = if k == 0 { GAMMA_1 } else { GAMMA_2 };
        let mut at = Vec::new();
        translated_arrows(&s, &tr, w, &mut at);
        arrows.push((at, colour));
        curves.push(line(&s, &tr, colour));
    }
    // δ: a geodesic pentagon around the corner (Ω to its left contains only the corner).
    let corners = GeodesicPolygon::ring_corners(&s, corner, 0.55, 5, false)?;
    let poly = GeodesicPolygon::through(&s, &corners)?;
    let Direction::Face { dir: d0, .. } = poly.side_starts[0].direction else {
        return Err(KindError("a polygon corner lies on a vertex".into()));
    };
    let w0 = DVec2::from_angle(1.0).rotate(d0) * 0.8;
    let mut w = w0;
    let mut at = Vec::new();
    for (i, side) in poly.sides.iter().enumerate() {
        let end = translated_arrows(&s, side, w, &mut at);
        let Direction::Face { face: next, .. } = poly.side_starts[(i + 1) % poly.sides.len()].direction else {
            return Err(KindError("a polygon corner lies on a vertex".into()));
        };
        w = chart_vector_in(&s, side.end_chart.0, end, next)?;
        curves.push(Polyline { width: 1.5, ..line(&s, side, DELTA) });
    }
    arrows.push((at, DELTA));
    let rotation = w0.perp_dot(w).atan2(w0.dot(w));
    let k = s.angle_excess(corner);
    check(out, 2, "corner_curvature", k, FRAC_PI_2, "cube corner: K = 2π − 3π/2");
    check(
        out,
        2,
        "vector_rotation_around_delta",
        rotation,
        FRAC_PI_2,
        "Lemma 47: the vector turns by the enclosed K = π/2",
    );
    let defect = holonomy(&s, &poly, 0.3)?.defect();
    check(out, 2, "holonomy_defect", defect, TAU - FRAC_PI_2, "Lemma 47: α(ℓ) − α(0) = 2πχ(Ω) − K, χ = 1");
    let mesh = render_mesh(&surface);
    // Arrows of one length, 0.3 (the polygon's ring radius is 0.55, the cube's edge 2): short
    // beside the curves and on the faces they start on.
    for (at, colour) in &arrows {
        curves.extend(at.iter().flat_map(|a| arrow_on_face(*a, 0.3, *colour)));
    }
    let focus: Vec<DVec3> = curves.iter().flat_map(|c| c.points.iter().copied()).collect();
    let scene = Scene::new(&mesh).wireframe(GRID).curves(&curves);
    let key = [(GAMMA_1, "γ_1 (straightest)"), (GAMMA_2, "γ_2 (straightest)"), (DELTA, "δ (geodesic polygon)")];
    let panels = [
        panel(p.size, &scene, &focus, (45.0, 35.0), "seen from above the corner".into()),
        Panel { image: unfolded_net(&curves).top_view(p.size, &[]), caption: "the faces unfolded".into() },
        category_key(&key, p.size),
    ];
    Ok(compose(&panels, 3, Some("Figure 2.8: parallel translation along γ_1, γ_2 and δ"), None, BACKGROUND))
}

/// The side of the cube [−1, 1]³ a point lies on: (axis, sign) of its largest coordinate.
fn cube_side(m: DVec3) -> (usize, f64) {
    let a = m.abs();
    let axis = if a.x >= a.y && a.x >= a.z {
        0
    } else if a.y >= a.z {
        1
    } else {
        2
    };
    (axis, m[axis].signum())
}

/// The point q of cube side `side` in the plane of the net: the top side as [−1, 1]², the four
/// sides folded down about its edges, the bottom beyond the +x side.
fn net_point(side: (usize, f64), q: DVec3) -> DVec3 {
    let (u, v) = match side {
        (2, s) if s > 0.0 => (q.x, q.y),
        (0, s) if s > 0.0 => (2.0 - q.z, q.y),
        (0, _) => (q.z - 2.0, q.y),
        (1, s) if s > 0.0 => (q.x, 2.0 - q.z),
        (1, _) => (q.x, q.z - 2.0),
        _ => (4.0 - q.x, q.y),
    };
    DVec3::new(u, v, 0.0)
}

/// The net of the cube sides the `curves` pass near the corner (1, 1, 1) (each segment unfolded
/// with the side of its midpoint, so a curve across an edge between two folded-down sides jumps
/// the gap of angle K = π/2 the corner leaves), with the sides' outlines.
fn unfolded_net(curves: &[Polyline]) -> Diagram {
    let mut d = Diagram::default();
    let mut sides = Vec::new();
    for c in curves {
        for w in c.points.windows(2) {
            let side = cube_side(0.5 * (w[0] + w[1]));
            if !sides.contains(&side) {
                sides.push(side);
            }
            d.lines.push((net_point(side, w[0]), net_point(side, w[1]), c.colour, c.width));
        }
    }
    for &side in &sides {
        // The side's corners: the net images of its square's corners.
        let (a, _) = side;
        let corner = |i: f64, j: f64| {
            let mut q = DVec3::splat(side.1);
            q[(a + 1) % 3] = i;
            q[(a + 2) % 3] = j;
            net_point(side, q)
        };
        // Clipped to the window of half width 1.4 around the corner's image (1, 1), where the
        // curves run (the polygon's radius is 0.55, the geodesics' length 2 from 1.0 away).
        let clip = |q: DVec3| q.clamp(DVec3::new(-0.4, -0.4, 0.0), DVec3::new(2.4, 2.4, 0.0));
        let c = [corner(-1.0, -1.0), corner(1.0, -1.0), corner(1.0, 1.0), corner(-1.0, 1.0)].map(clip);
        d.triangles.push(([c[0], c[1], c[2]], SIDE));
        d.triangles.push(([c[0], c[2], c[3]], SIDE));
        for k in 0..4 {
            d.lines.push((c[k], c[(k + 1) % 4], [0.3, 0.3, 0.33], 1.0));
        }
        // The side's name outside the net, under it (above it for the side folded up in the
        // picture, +y), clear of the curves around the corner's image (1, 1).
        let (lo, hi) = (c[0].min(c[2]), c[0].max(c[2]));
        let below = !matches!(side, (1, s) if s > 0.0);
        let v = if below { lo.y - 0.25 } else { hi.y + 0.25 };
        d.labels.push((DVec3::new(0.5 * (lo.x + hi.x), v, 0.0), side_name(side)));
    }
    d
}

/// The name of a cube side in the net: its plane (the top is z = 1).
fn side_name((axis, sign): (usize, f64)) -> String {
    let plane = format!("{} = {}", ["x", "y", "z"][axis], if sign > 0.0 { "1" } else { "−1" });
    match (axis, sign > 0.0) {
        (2, true) => format!("top, {plane}"),
        (2, false) => format!("bottom, {plane}"),
        _ => format!("side {plane}"),
    }
}

/// The cube's sides in the net.
const SIDE: [f32; 3] = [0.9, 0.91, 0.93];
