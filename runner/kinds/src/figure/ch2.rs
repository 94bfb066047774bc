//! Figures 2.1, 2.4, 2.5, 2.8, 2.9, 2.10, 2.11, 2.13, 2.14, 2.15, 2.16 and 2.17: straightest geodesics (thesis §2.2–2.4) drawn on the
//! surface, with a row of the `data` table for every number a picture shows:
//!
//! - 2.1: combinatorial distance circles (Dijkstra in the edge graph) beside the geodesic flow
//!   δ_t(φ) = γ_φ(t) (eq. 2.18) of straightest geodesics from the centre of the flat ll_ur grid.
//!   Checked: Dijkstra against the closed form of the grid's edge metric, its anisotropy (√2 on
//!   the anti-diagonal, 1 on the axes), the geodesic circles' radius (exact: straight lines on a
//!   flat surface, Lemma 37.1) and perimeter (the inscribed regular N-gon).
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
//!   along a straightest geodesic the vector is constant in the trace's developed plane). Checked:
//!   the vector's rotation around δ against the enclosed curvature K = π/2 (Lemma 47), and
//!   geom's holonomy defect 2πχ − K.
//! - 2.9: the geodesic Euler method (Alg. 48, step h) and the geodesic Runge–Kutta method
//!   (Alg. 49, step 4h) on the rotation field Z × x of an icosphere from latitude 30°, over one
//!   revolution, beside the smooth flow line. Drawn are the straightest step segments δ(h, y_i,
//!   v_i) themselves (their ends are the integrators' points, checked to 1e-12); the data are the
//!   end-point errors at h and h/2 and the observed orders.
//! - 2.10: a point wave from a vertex of the top circle of the torus R = 3, r = 1 (n tube
//!   segments, 3n axial; fronts every 0.05 up to T = 4, texel 0.08), drawn from below as one
//!   animation frame of the interfering sheets and as stack heights. Checked: the first self-hit
//!   of the front against the half length n·sin(π/n)·r of the polygonal meridian (→ πr; the
//!   meridian through the source is a straightest geodesic along edges by the mesh's mirror
//!   symmetry in y = 0), at the bottom point z = −r, y = 0 where the halves over the outside and
//!   the inside of the tube meet. Behind it the bottom circle is covered by two layers. Not
//!   reproduced: the swallow's tail itself — up to T = 4 the wave reports no conjugate point (the
//!   fold of the thesis' picture lies further on) and there is no closed-form reference for it.
//! - 2.11: a point wave from the top-face centre of the cube of edge 2
//!   (§2.5, the `wave_textures` computation: distance circles with branching at the corners, the
//!   branched texture map), drawn as the interfering sheets of one animation frame and as the
//!   stack height of each texel. Checked: four branchings (the top corners, K = π/2 > threshold)
//!   at t = √2 (their distance from the source), and the three-sheet area against the
//!   `wave_textures` reference 4 · (K/2)(T − √2)² = π(T − √2)²: behind each corner the front
//!   splits in two layers and the corner emits a third (Fig. 2.13), and the thrice-covered region
//!   is a sector of angle K = π/2 and radius T − √2. Third panel, the thesis' zoom: the k × k
//!   grid squares of each face at the corner (1, 1, 1) with their triangles outlined and every
//!   triangle's texel grid. Checked: 6k² triangles; the window's base texels against its area
//!   (a lattice count of every triangle's own texel grid, with many centres exactly on triangle
//!   edges where rounding decides: 288 for 300 here) and between the open and the closed triangles' texel centres
//!   counted row by row (`lattice_count`); texel edges of length δ on the surface.
//! - 2.13: the wave of 2.11 zoomed at the corner (1, 1, 1): behind it the front splits in two
//!   layers and the corner emits a third. Checked: that corner's branch time √2 and curvature
//!   π/2, and the three-layer area of the texels of the faces in the quadrant x, y > 0 against
//!   the wedge (K/2)(T − √2)² = (π/4)(T − √2)² behind this corner alone. The swallow's tail of
//!   the front's shape (the thesis' line drawing) is not drawn, only its layers.
//! - 2.14: the wave of 2.11 at the corner (1, 1, 1) as fronts (source sheet blue, corner sheets
//!   crimson) and as texels coloured by stack height (viridis, colour bar 0 … 3). Checked against
//!   the exact sheets by unfolding (`cube_sheets`: the source's sheet straight across a top edge,
//!   around a corner via the neighbouring side face, and the corner's own sheet; derivation of the
//!   three layers from θ = 3π/2 there): every particle at its exact distance, the heights 1 and 3
//!   at two points, every texel off the region borders at the exact height, the height-3 texels
//!   filling the exact sectors, and the source sheets' area πT² (exp_p is an isometry on flat
//!   faces, Def. 50).
//! - 2.16: the cube wave branching at its corners (conjugate points of the polyhedral surface)
//!   with one base texel behind (1, 1, 1) marked, and that texel's stack of abstract texels drawn
//!   as labelled squares. Checked: three entries; each t̄ against the exact distance of its sheet
//!   at the texel centre m (`cube_sheets`), within δ/√2 since every hit lies in the texel and
//!   distances are 1-Lipschitz; the source sheets' ᾱ difference against the angle between the
//!   two unfolded images of m, the corner sheet's ᾱ against the direction of m in the cone at c.
//! - 2.15: distance circles σ(t_j), t_j = 0.1 j ≤ 0.8, from the centre of the flat grid of 2.1
//!   with the direction of movement v_{i,j} of every particle drawn as an arrow (right), and one
//!   step t → t + Δt of eq. 2.19 (left): the segments of length Δt from each particle of σ(t)
//!   along v to σ(t + Δt). Checked (exact on a flat surface, Lemma 37.1: straightest geodesics
//!   are straight lines): every particle at distance t_j from the source, every direction radial.
//! - 2.17: the evolution of distance circles σ(t_j) (§2.5.2, eq. 2.19: every particle moves
//!   along its straightest geodesic by Δt, the front refined and coarsened) on the voxel pretzel
//!   (genus 2, source the centre of the top face between the holes) and on the torus R = 3, r = 1
//!   (source a vertex of the top circle, as in 2.10), every fourth front drawn. Checked: the
//!   pretzel front's length at t = 0.45 against the flat circle 2πt (the disk stays inside the
//!   flat top face, the holes' rims are at distance 1/2), the torus front's length at t = 0.25
//!   (no vertex but the source within the disk) against the cone circle θ_p·t, θ_p the source's
//!   total angle (both up to the chord error: chords of length ≤ s on a circle of radius t are
//!   shorter than the arcs by a relative (s/t)²/24 at most); Gauss–Bonnet Σ K = 2πχ (−4π on the pretzel, 0 on the torus, exact for any polyhedral
//!   surface); and the torus front's first self-hit at the half polygonal meridian n·sin(π/n)·r
//!   (→ πr, as in 2.10).

use std::f64::consts::{FRAC_PI_2, PI, SQRT_2, TAU};

use glam::{DVec2, DVec3, IVec3};

use geom::geodesics::{
    chart_to_ambient, edge_graph_distances, geodesic_euler, geodesic_runge_kutta, geodesic_runge_kutta_velocity,
    holonomy, straightest_geodesic, Direction, FaceCharts, GeodesicPolygon, GeodesicTrace, IntegratorStep,
    ProjectedField, SurfacePoint, TangentField, TangentVector, TraceEvent,
};
use geom::mesh::VertexId;
use geom::surfaces::{cube, icosphere, rectangle_grid, voxel_surface, DiagonalPattern};
use geom::Surface;

use super::{check, options, render_mesh, Figure, FigureParams, BACKGROUND};
use crate::surfaces::NamedSurface;
use crate::wave_textures::{stack_height_colour, wave_frame_colour, wave_params};
use geom::waves::{build_wave_texture, BranchedTexture, DistanceCircles, TextureAtlas};
use polycmc_engine::kind::{KindError, PointOutput};
use polycmc_render::{
    compose, draw_scene, draw_text, render, rgba8, Arrows, Camera, ColourMap, Image, Mesh, Panel, Polyline,
    ScalarField, Scene, Values, Wireframe,
};

/// Straightest geodesics drawn in crimson, shortest / comparison curves in blue.
const STRAIGHTEST: [f32; 3] = [0.8, 0.1, 0.2];
const SHORTEST: [f32; 3] = [0.1, 0.3, 0.85];
const FLOW: [f32; 3] = [0.35, 0.35, 0.35];
const SURFACE_GREY: [f32; 3] = [0.7, 0.72, 0.76];
const GRID: Wireframe = Wireframe { colour: [0.55, 0.57, 0.62], width: 0.5 };

/// Draws figure 2.1, 2.4, 2.5, 2.8, 2.9, 2.10, 2.11, 2.13, 2.14, 2.15, 2.16 or 2.17.
pub(super) fn draw(p: &FigureParams, out: &mut PointOutput) -> Result<Image, KindError> {
    match p.figure {
        Figure::Fig2_1 => distance_circles(p, out),
        Figure::Fig2_4 => through_vertices(p, out),
        Figure::Fig2_5 => shortest_at_vertices(p, out),
        Figure::Fig2_8 => parallel_translation(p, out),
        Figure::Fig2_9 => euler_and_runge_kutta(p, out),
        Figure::Fig2_10 => torus_wave(p, out),
        Figure::Fig2_13 => corner_layers(p, out),
        Figure::Fig2_14 => corner_stacks(p, out),
        Figure::Fig2_16 => texel_stack(p, out),
        Figure::Fig2_15 => circles_with_directions(p, out),
        Figure::Fig2_17 => circle_evolution(p, out),
        _ => cube_wave(p, out),
    }
}

/// The panel of `scene` seen from (azimuth, elevation), framed on `focus`.
fn panel(p: &FigureParams, scene: &Scene, focus: &[DVec3], view: (f64, f64), caption: String) -> Panel {
    let camera = Camera::orbit(focus, view.0, view.1, 3.9, 30.0);
    Panel { image: draw_scene(scene, &camera, &options(p)), caption }
}

/// The vertex nearest to q.
fn nearest_vertex(surface: &Surface, q: DVec3) -> VertexId {
    let d = |v: &usize| surface.positions[*v].distance(q);
    (0..surface.positions.len()).min_by(|a, b| d(a).total_cmp(&d(b))).unwrap_or(0)
}

/// A polyline through the recorded points of a trace.
fn line(s: &FaceCharts, tr: &GeodesicTrace, colour: [f32; 3]) -> Polyline {
    Polyline::new(tr.ambient_points(s), colour)
}

// ── Figure 2.1 ──

/// Figure 2.1: Dijkstra circles (left) and straightest-geodesic circles (right) on the flat grid.
fn distance_circles(p: &FigureParams, out: &mut PointOutput) -> Result<Image, KindError> {
    let (n, side) = (p.grid, 2.0);
    let surface = rectangle_grid(side, side, n, n, DiagonalPattern::LowerLeftUpperRight)?;
    let s = FaceCharts::new(&surface)?;
    let c = (n / 2) * (n + 1) + n / 2;
    let centre = surface.positions[c];
    let dijkstra = edge_graph_distances(&s, c)?;
    grid_metric_checks(out, &surface, centre, side / n as f64, &dijkstra);

    let radii: Vec<f64> = (1..=p.circles).map(|k| 0.9 * 0.5 * side * k as f64 / p.circles as f64).collect();
    let mesh = render_mesh(&surface);
    let mut combinatorial = Vec::new();
    for &r in &radii {
        combinatorial.extend(level_set(&mesh, &dijkstra, r, STRAIGHTEST));
    }
    let (mut geodesic, mut radius_error, mut perimeter) = (Vec::new(), 0.0f64, 0.0);
    for &r in &radii {
        let mut ends = Vec::with_capacity(p.rays);
        for k in 0..p.rays {
            let start = TangentVector::at_vertex_normalized(&s, c, TAU * k as f64 / p.rays as f64);
            let q = straightest_geodesic(&s, &start, r)?.end_ambient(&s);
            radius_error = radius_error.max((q.distance(centre) - r).abs());
            ends.push(q);
        }
        perimeter = (0..ends.len()).map(|i| ends[i].distance(ends[(i + 1) % ends.len()])).sum();
        geodesic.push(Polyline { closed: true, ..Polyline::new(ends, SHORTEST) });
    }
    for k in 0..16 {
        let start = TangentVector::at_vertex_normalized(&s, c, TAU * (k as f64 + 0.5) / 16.0);
        geodesic.push(Polyline {
            width: 1.0,
            ..line(&s, &straightest_geodesic(&s, &start, radii[radii.len() - 1])?, FLOW)
        });
    }
    let r = radii[radii.len() - 1];
    let rays = p.rays as f64;
    check(
        out,
        1,
        "geodesic_radius_error",
        radius_error,
        0.0,
        "flat grid: straightest geodesics are straight (Lemma 37.1)",
    );
    let polygon = 2.0 * rays * r * (PI / rays).sin();
    check(out, 1, "geodesic_circle_perimeter", perimeter, polygon, "perimeter 2Nr sin(π/N) of the inscribed N-gon");

    let max = dijkstra.iter().fold(0.0f64, |a, &b| a.max(b));
    let euclid: Vec<f64> = surface.positions.iter().map(|q| q.distance(centre)).collect();
    let field =
        |v: &[f64]| ScalarField::new(Values::Vertex(v.to_vec()), ColourMap::Viridis, "distance").with_range(0.0, max);
    let (fd, fe) = (field(&dijkstra), field(&euclid));
    let top = (-90.0, 90.0);
    let panels = [
        panel(
            p,
            &Scene::new(&mesh).scalar(&fd).wireframe(GRID).curves(&combinatorial),
            &mesh.positions,
            top,
            "Dijkstra (edge graph)".into(),
        ),
        panel(
            p,
            &Scene::new(&mesh).scalar(&fe).wireframe(GRID).curves(&geodesic),
            &mesh.positions,
            top,
            "straightest geodesics".into(),
        ),
    ];
    Ok(compose(&panels, 2, Some("Figure 2.1: distance circles, Dijkstra vs geodesic flow"), Some(&fd), BACKGROUND))
}

/// Rows of 2.1's left panel: Dijkstra against the closed form of the grid metric and its
/// anisotropy relative to the Euclidean distance.
fn grid_metric_checks(out: &mut PointOutput, surface: &Surface, centre: DVec3, h: f64, d: &[f64]) {
    let (mut err, mut hi, mut lo) = (0.0f64, 0.0f64, f64::INFINITY);
    for (q, &dv) in surface.positions.iter().zip(d) {
        let (a, b) = (((q.x - centre.x) / h).round(), ((q.y - centre.y) / h).round());
        let exact = if a * b >= 0.0 {
            h * (SQRT_2 * a.abs().min(b.abs()) + (a.abs() - b.abs()).abs())
        } else {
            h * (a.abs() + b.abs())
        };
        err = err.max((dv - exact).abs());
        let e = q.distance(centre);
        if e > 0.0 {
            (hi, lo) = (hi.max(dv / e), lo.min(dv / e));
        }
    }
    let src = "closed form of the ll_ur grid's edge metric (geom::geodesics::edge_graph_distances)";
    check(out, 0, "dijkstra_minus_grid_metric", err, 0.0, src);
    check(
        out,
        0,
        "dijkstra_over_euclid_max",
        hi,
        SQRT_2,
        "grid metric: (|a| + |b|)/√(a² + b²) = √2 on the anti-diagonal",
    );
    check(out, 0, "dijkstra_over_euclid_min", lo, 1.0, "grid metric = Euclid along the axes and the diagonal");
}

/// The level set {f = level} of a piecewise linear vertex function as 2-point polylines
/// (marching triangles; a vertex with f = level counts as above).
fn level_set(mesh: &Mesh, f: &[f64], level: f64, colour: [f32; 3]) -> Vec<Polyline> {
    let mut out = Vec::new();
    for face in &mesh.faces {
        let mut pts = Vec::new();
        for k in 0..3 {
            let (i, j) = (face[k], face[(k + 1) % 3]);
            if (f[i] >= level) != (f[j] >= level) {
                let t = (level - f[i]) / (f[j] - f[i]);
                pts.push(mesh.positions[i].lerp(mesh.positions[j], t));
            }
        }
        if pts.len() == 2 {
            out.push(Polyline::new(pts, colour));
        }
    }
    out
}

// ── Figures 2.4 and 2.5 ──

/// The L-shaped union of three unit cubes with its convex corner p = (2, 0, 1) (θ = 3π/2) and
/// its inner corner q = (1, 1, 1) (θ = 5π/2).
struct LShape {
    surface: Surface,
    s: FaceCharts,
    spherical: VertexId,
    hyperbolic: VertexId,
}

impl LShape {
    fn new(p: &FigureParams) -> Result<LShape, KindError> {
        let surface = voxel_surface(&[IVec3::ZERO, IVec3::X, IVec3::Y], p.subdivision)?;
        let s = FaceCharts::new(&surface)?;
        let at = |q: DVec3| nearest_vertex(&surface, q);
        let (spherical, hyperbolic) = (at(DVec3::new(2.0, 0.0, 1.0)), at(DVec3::ONE));
        Ok(LShape { surface, s, spherical, hyperbolic })
    }
}

/// The face point at ambient position x (on the face plane to 1e-12, barycentric ≥ −1e-12).
fn locate(s: &FaceCharts, x: DVec3) -> Option<SurfacePoint> {
    (0..s.mesh.face_count()).find_map(|f| {
        let [a, b, c] = s.mesh.face(f).map(|v| s.positions[v]);
        let n = (b - a).cross(c - a);
        let area = n.length();
        if ((x - a).dot(n) / area).abs() > 1e-12 {
            return None;
        }
        let bary = [(b - x).cross(c - x), (c - x).cross(a - x), (a - x).cross(b - x)].map(|w| w.dot(n) / (area * area));
        bary.iter().all(|&w| w >= -1e-12).then_some(SurfacePoint::Face { face: f, bary })
    })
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
fn through_vertices(p: &FigureParams, out: &mut PointOutput) -> Result<Image, KindError> {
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
        panels.push(panel(p, &scene, &focus, view, name.to_string()));
    }
    Ok(compose(&panels, 2, Some("Figure 2.4: straightest geodesics through vertices"), None, BACKGROUND))
}

/// Figure 2.5: straightest vs shortest at a spherical vertex (two shorter curves exist) and the
/// family of shortest continuations at a hyperbolic vertex.
fn shortest_at_vertices(p: &FigureParams, out: &mut PointOutput) -> Result<Image, KindError> {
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
    let mut panels = vec![panel(
        p,
        &Scene::new(&mesh).wireframe(GRID).curves(&curves),
        &focus,
        (-45.0, 35.0),
        "spherical p: a → p → b is not shortest".into(),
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
    panels.push(panel(
        p,
        &Scene::new(&mesh).wireframe(GRID).curves(&curves),
        &focus,
        (45.0, 35.0),
        "hyperbolic q: many shortest continuations".into(),
    ));
    Ok(compose(&panels, 2, Some("Figure 2.5: shortest geodesics at vertices"), None, BACKGROUND))
}

// ── Figure 2.8 ──

/// Arrows of a vector parallel-translated along a straightest trace (Lemma 46: constant in the
/// developed plane), sampled every `spacing`; `w` is the vector in the chart of the trace's first
/// face. Returns the arrows (base, vector, normal) and the vector at the end (end face's chart).
fn translated_arrows(
    s: &FaceCharts,
    tr: &GeodesicTrace,
    w: DVec2,
    spacing: f64,
    arrows: &mut [Vec<DVec3>; 3],
) -> DVec2 {
    let Some(first) = tr.segments.first() else { return w };
    let w_dev = first.rot.rotate(w);
    let unrotate = |rot: DVec2| DVec2::new(rot.x, -rot.y).rotate(w_dev);
    let mut next = 0.0;
    for seg in &tr.segments {
        let len = seg.a.distance(seg.b);
        while next < seg.s0 + len {
            let x = seg.a + (next - seg.s0) / len * (seg.b - seg.a);
            let [i, j, k] = s.mesh.face(seg.face).map(|v| s.positions[v]);
            arrows[0].push(s.ambient(seg.face, x));
            arrows[1].push(chart_to_ambient(s, seg.face, unrotate(seg.rot)));
            arrows[2].push((j - i).cross(k - i).normalize());
            next += spacing;
        }
    }
    tr.segments.last().map_or(w, |seg| unrotate(seg.rot))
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
fn parallel_translation(p: &FigureParams, out: &mut PointOutput) -> Result<Image, KindError> {
    let surface = cube(2.0, p.subdivision)?;
    let s = FaceCharts::new(&surface)?;
    let corner = nearest_vertex(&surface, DVec3::ONE);
    let spacing = 0.16;
    let mut arrows: [Vec<DVec3>; 3] = Default::default();
    let start = aimed_at(&s, corner, inbound(235.0), 1.0)?;
    let mut curves = Vec::new();
    for (k, side) in [0.3, -0.3].into_iter().enumerate() {
        let t = turned(&start, side);
        let Direction::Face { dir, .. } = t.direction else { unreachable!() };
        let tr = straightest_geodesic(&s, &t, 2.0)?;
        let w = DVec2::from_angle(1.2).rotate(dir) * 0.8;
        translated_arrows(&s, &tr, w, spacing, &mut arrows);
        curves.push(line(&s, &tr, if k == 0 { STRAIGHTEST } else { SHORTEST }));
    }
    // δ: a geodesic pentagon around the corner (Ω to its left contains only the corner).
    let corners = GeodesicPolygon::ring_corners(&s, corner, 0.55, 5, false)?;
    let poly = GeodesicPolygon::through(&s, &corners)?;
    let Direction::Face { dir: d0, .. } = poly.side_starts[0].direction else {
        return Err(KindError("a polygon corner lies on a vertex".into()));
    };
    let w0 = DVec2::from_angle(1.0).rotate(d0) * 0.8;
    let mut w = w0;
    for (i, side) in poly.sides.iter().enumerate() {
        let end = translated_arrows(&s, side, w, spacing, &mut arrows);
        let Direction::Face { face: next, .. } = poly.side_starts[(i + 1) % poly.sides.len()].direction else {
            return Err(KindError("a polygon corner lies on a vertex".into()));
        };
        w = chart_vector_in(&s, side.end_chart.0, end, next)?;
        curves.push(Polyline { width: 1.5, ..line(&s, side, FLOW) });
    }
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
    let [base, vector, normal] = arrows;
    let arr = Arrows::new(base, vector, normal, 2.0);
    let scene = Scene::new(&mesh).wireframe(GRID).curves(&curves).arrows(&arr);
    let focus: Vec<DVec3> = curves.iter().flat_map(|c| c.points.iter().copied()).collect();
    let panels = [
        panel(p, &scene, &focus, (45.0, 35.0), "γ1 (red), γ2 (blue), δ (grey)".into()),
        panel(p, &scene, &focus, (20.0, 15.0), "the same from the side".into()),
    ];
    Ok(compose(&panels, 2, Some("Figure 2.8: parallel translation along γ1, γ2 and δ"), None, BACKGROUND))
}

// ── Figure 2.9 ──

/// The straightest step segment δ(h, y, v) of an integrator and its end point.
fn step_segment(s: &FaceCharts, y: IntegratorStep, v: DVec2, h: f64) -> Result<GeodesicTrace, KindError> {
    let start = TangentVector {
        point: SurfacePoint::from_chart(s, y.face, y.p),
        direction: Direction::Face { face: y.face, dir: v.normalize() },
    };
    Ok(straightest_geodesic(s, &start, h * v.length())?)
}

/// Figure 2.9: geodesic Euler (step h) and Runge–Kutta (step 4h) on the rotation field of an
/// icosphere, with the smooth flow line.
fn euler_and_runge_kutta(p: &FigureParams, out: &mut PointOutput) -> Result<Image, KindError> {
    let surface = icosphere(1.0, p.sphere_level)?;
    let s = FaceCharts::new(&surface)?;
    let field = ProjectedField(|x: DVec3| DVec3::Z.cross(x));
    let lat = 30f64.to_radians();
    let p0 = DVec3::new(lat.cos(), 0.0, lat.sin());
    let face = s.nearest_face_centroid(p0).unwrap_or(0);
    let y0 = IntegratorStep { face, p: s.chart_point(face, [1.0 / 3.0; 3]) };
    let start = y0.ambient(&s).normalize();
    let error = |ys: &[IntegratorStep]| ys.last().map_or(0.0, |y| y.ambient(&s).normalize().distance(start));
    let n = p.steps;
    let h = TAU / n as f64;
    let euler = geodesic_euler(&s, &field, y0, h, n)?;
    let rk = geodesic_runge_kutta(&s, &field, y0, 4.0 * h, n / 4)?;
    check(out, 0, "euler_error", error(&euler), 0.0, "|y_n − y_0|: the smooth flow line is closed");
    check(out, 1, "rk4_error", error(&rk), 0.0, "|y_n − y_0|: the smooth flow line is closed");
    check(
        out,
        1,
        "rk4_over_euler_error",
        error(&rk) / error(&euler),
        0.0,
        "Fig. 2.9: RK4 at 4h is closer to the flow than Euler at h",
    );
    // Observed orders log2(e(h)/e(h/2)): Euler from 8n to 16n steps per revolution; RK4 from the
    // figure's n/4 to n/2 steps. At more RK4 steps the error stalls at the distance between the
    // polyhedral and the smooth flow line (level 3: order 0.08 from n to 2n; level 5: 2.4).
    let order = |e1: f64, e2: f64| (e1 / e2).log2();
    let e8 = error(&geodesic_euler(&s, &field, y0, h / 8.0, 8 * n)?);
    let e16 = error(&geodesic_euler(&s, &field, y0, h / 16.0, 16 * n)?);
    check(out, 0, "euler_order", order(e8, e16), 1.0, "Alg. 48 is first order (observed, 8n → 16n steps)");
    let r2 = error(&geodesic_runge_kutta(&s, &field, y0, 2.0 * h, n / 2)?);
    check(out, 1, "rk4_order", order(error(&rk), r2), 4.0, "classical order 4 (observed, n/4 → n/2 steps)");

    let (mut euler_line, mut rk_line, mut miss) = (Vec::new(), Vec::new(), 0.0f64);
    for (ys, step, line_out, is_rk) in [(&euler, h, &mut euler_line, false), (&rk, 4.0 * h, &mut rk_line, true)] {
        for w in ys.windows(2) {
            let v = if is_rk {
                geodesic_runge_kutta_velocity(&s, &field, w[0], step)?
            } else {
                field.at(&s, w[0].face, w[0].p)
            };
            let seg = step_segment(&s, w[0], v, step)?;
            miss = miss.max(seg.end_ambient(&s).distance(w[1].ambient(&s)));
            line_out.extend(seg.ambient_points(&s));
        }
    }
    check(out, 2, "drawn_segment_end_miss", miss, 0.0, "the drawn step segments end at the integrators' points");
    let flow: Vec<DVec3> = (0..256)
        .map(|k| {
            let t = TAU * k as f64 / 256.0;
            DVec3::new(lat.cos() * t.cos(), lat.cos() * t.sin(), lat.sin())
        })
        .collect();
    let curves = [
        Polyline { width: 1.0, closed: true, ..Polyline::new(flow, FLOW) },
        Polyline::new(euler_line, SHORTEST),
        Polyline::new(rk_line, STRAIGHTEST),
    ];
    let mesh = render_mesh(&surface);
    let scene = Scene::new(&mesh).wireframe(GRID).curves(&curves);
    let panels = [
        panel(p, &scene, &mesh.positions, (-30.0, 35.0), format!("Euler h = 2π/{n} (blue), RK4 4h (red)")),
        panel(p, &scene, &mesh.positions, (150.0, 30.0), "the back; grey: the flow line".into()),
    ];
    Ok(compose(&panels, 2, Some("Figure 2.9: geodesic Euler vs Runge–Kutta"), None, BACKGROUND))
}

// ── Figure 2.10 ──

/// Figure 2.10: the point wave from a vertex of the top circle of the torus R = 3, r = 1: the
/// two halves of the front running over the outside and the inside of the tube meet on the
/// bottom circle, and the front folds in swallow's tails; drawn as interfering texture layers
/// (one animation frame) and as stack heights.
fn torus_wave(p: &FigureParams, out: &mut PointOutput) -> Result<Image, KindError> {
    let n = p.torus_resolution;
    let surface = NamedSurface::Torus.build(n)?;
    let s = FaceCharts::new(&surface)?;
    let source = nearest_vertex(&surface, DVec3::new(3.0, 0.0, 1.0));
    let (dt, t_max, texel) = (0.05, p.torus_t_max, 0.08);
    let params = wave_params(dt, t_max, 32, 0.5 * texel, 1.0, 2.0 * dt);
    let mut wave = DistanceCircles::new(&s, SurfacePoint::Vertex(source), params)?;
    let tex = build_wave_texture(&s, &mut wave, TextureAtlas::new(&s, texel, 512)?)?;
    let hit = wave.first_self_hit.unwrap_or(f64::NAN);
    let at = wave.first_self_hit_point.unwrap_or(DVec3::splat(f64::NAN));
    // The meridian through the source is a straightest geodesic along edges (mirror symmetry of
    // the mesh in the plane y = 0): each half of the polygonal tube circle has length n·sin(π/n)·r.
    check(
        out,
        0,
        "first_self_hit_time",
        hit,
        n as f64 * (PI / n as f64).sin(),
        "the two halves of the polygonal meridian, n·sin(π/n)·r (→ πr)",
    );
    check(out, 0, "first_self_hit_z", at.z, -1.0, "the halves meet on the bottom circle z = −r");
    check(out, 0, "first_self_hit_y", at.y, 0.0, "in the meridian plane of the source");
    let camera = Camera::orbit(&surface.positions, 20.0, -45.0, 3.2, 40.0);
    let captions = ["interfering layers", "from below: blue 1, orange 2 layers"];
    let panels = wave_panels(p, &surface, &s, &tex, 0.5, &camera, captions);
    Ok(compose(&panels, 2, Some("Figure 2.10: point wave on the torus"), None, BACKGROUND))
}

// ── Figure 2.11 ──

/// The point wave of Figs. 2.11/2.13 from the top-face centre of the cube of edge 2, fronts every
/// 0.1 up to `wave_t_max`, its branched texture at texel `wave_texel`.
struct CubeWave {
    surface: Surface,
    s: FaceCharts,
    wave: DistanceCircles,
    tex: BranchedTexture,
}

impl CubeWave {
    /// The cube, its charts and the wave at t = 0.
    fn start(p: &FigureParams) -> Result<(Surface, FaceCharts, DistanceCircles), KindError> {
        let surface = NamedSurface::Cube.build(p.wave_resolution)?;
        let s = FaceCharts::new(&surface)?;
        let source = nearest_vertex(&surface, DVec3::Z);
        let dt = 0.1;
        let params = wave_params(dt, p.wave_t_max, 32, 0.5 * p.wave_texel, 0.5, 2.0 * dt);
        let wave = DistanceCircles::new(&s, SurfacePoint::Vertex(source), params)?;
        Ok((surface, s, wave))
    }

    fn new(p: &FigureParams) -> Result<CubeWave, KindError> {
        let (surface, s, mut wave) = CubeWave::start(p)?;
        let tex = build_wave_texture(&s, &mut wave, TextureAtlas::new(&s, p.wave_texel, 512)?)?;
        Ok(CubeWave { surface, s, wave, tex })
    }
}

/// The two panels of a wave figure seen by `camera`: one animation frame of the interfering
/// sheets (wavelength λ) and the stack heights.
fn wave_panels(
    p: &FigureParams,
    surface: &Surface,
    s: &FaceCharts,
    tex: &BranchedTexture,
    wavelength: f64,
    camera: &Camera,
    captions: [&str; 2],
) -> [Panel; 2] {
    let heights = tex.stack_heights();
    let frame = tex.wave_frame(0.0, wavelength);
    let opts = options(p);
    let (w, h) = (opts.width, opts.height);
    let (positions, faces) = (&surface.positions, surface.mesh.faces());
    let image = |rgba| Image { width: w, height: h, rgba };
    let waves = render(positions, faces, camera, &opts, |f, b| wave_frame_colour(s, tex, &heights, &frame, f, b));
    let stacks = render(positions, faces, camera, &opts, |f, b| stack_height_colour(s, tex, &heights, f, b));
    [
        Panel { image: image(waves), caption: captions[0].into() },
        Panel { image: image(stacks), caption: captions[1].into() },
    ]
}

/// Figure 2.11: the point wave from the top-face centre of the cube branching at its corners,
/// as interfering texture layers (one animation frame) and as stack heights (Fig. 2.14, right).
fn cube_wave(p: &FigureParams, out: &mut PointOutput) -> Result<Image, KindError> {
    let cw = CubeWave::new(p)?;
    let t_max = p.wave_t_max;
    let first = cw.wave.branches.iter().map(|b| b.time).fold(f64::NAN, f64::min);
    check(
        out,
        0,
        "branch_events",
        cw.wave.branches.len() as f64,
        4.0,
        "the four top corners (K = π/2 > 0.5) branch the wave",
    );
    check(out, 0, "first_branch_time", first, SQRT_2, "the top corners lie at distance √2 from the top-face centre");
    let areas = cw.tex.area_by_height();
    let three = areas.get(3).copied().unwrap_or(0.0);
    check(
        out,
        1,
        "three_sheet_area",
        three,
        PI * (t_max - SQRT_2).powi(2),
        "§2.5.3: 4 · (K/2)(T − √2)² = π(T − √2)² behind the corners",
    );
    let camera = Camera::orbit(&cw.surface.positions, 35.0, 30.0, 3.2, 40.0);
    let captions = ["interfering layers", "layers: blue 1, orange 2, red 3"];
    let [waves, stacks] = wave_panels(p, &cw.surface, &cw.s, &cw.tex, 0.25, &camera, captions);
    let zoom = texel_zoom(p, &cw, out);
    Ok(compose(&[waves, stacks, zoom], 3, Some("Figure 2.11: point wave on the cube"), None, BACKGROUND))
}

/// The zoom of Fig. 2.11: the k × k squares (k = max(1, n/4)) of each face at the corner
/// (1, 1, 1), their triangles outlined and the texel grid of every triangle drawn over the stack
/// heights. Data: the window's triangles (6k²), its base texels against an independent row-by-row
/// count of the texel centres in each closed triangle, and the texels' edge lengths on the surface
/// (δ: the atlas is isometric, §2.5).
fn texel_zoom(p: &FigureParams, cw: &CubeWave, out: &mut PointOutput) -> Panel {
    let n = p.wave_resolution;
    let k = (n / 4).max(1);
    let side = 2.0 * k as f64 / n as f64;
    let inside = |x: DVec3| (x - DVec3::ONE).abs().max_element() < side + 1e-9;
    let faces: Vec<usize> = (0..cw.s.mesh.face_count())
        .filter(|&f| inside(cw.s.mesh.face(f).map(|v| cw.surface.positions[v]).iter().sum::<DVec3>() / 3.0))
        .collect();
    check(out, 2, "zoom_triangles", faces.len() as f64, (6 * k * k) as f64, "3 faces × k² squares × 2 triangles");
    let atlas = &cw.tex.atlas;
    let owned = |f: usize| atlas.owner.iter().filter(|&&o| o == f as u32).count();
    let texels: usize = faces.iter().map(|&f| owned(f)).sum();
    let count = |tie: f64| -> usize {
        faces.iter().map(|&f| lattice_count(cw.s.chart(f), &atlas.rects[f], atlas.delta, tie)).sum()
    };
    // Texel centres exactly on a triangle's edge are ties of the atlas' barycentric test, decided
    // by rounding.
    let (open, closed) = (count(1e-9), count(-1e-9));
    let window_area = 3.0 * side * side;
    let what = format!("window area 3(2k/n)²/δ²; {} texel centres lie on triangle edges", closed - open);
    check(out, 2, "zoom_texels", texels as f64, window_area / atlas.delta.powi(2), &what);
    let outside = open.saturating_sub(texels) + texels.saturating_sub(closed);
    check(
        out,
        2,
        "zoom_texels_outside_lattice_bounds",
        outside as f64,
        0.0,
        "between the open and the closed triangles' texel centres, counted row by row",
    );
    let mut edge_error = 0.0f64;
    for &f in &faces {
        let r = &atlas.rects[f];
        for (i, j) in (0..r.w).flat_map(|i| (0..r.h).map(move |j| (i, j))) {
            let at = |a: u32, b: u32| cw.s.ambient(f, r.min + DVec2::new(a as f64, b as f64) * atlas.delta);
            let (o, x, y) = (at(i, j), at(i + 1, j), at(i, j + 1));
            edge_error = edge_error.max((o.distance(x) - atlas.delta).abs()).max((o.distance(y) - atlas.delta).abs());
        }
    }
    check(out, 2, "zoom_texel_edge_error", edge_error, 0.0, "isometric face charts: a texel is a δ × δ square");
    let heights = cw.tex.stack_heights();
    let window: Vec<DVec3> = cw.surface.positions.iter().copied().filter(|&x| inside(x)).collect();
    let camera = Camera::orbit(&window, 45.0, 35.0, 2.4, 40.0);
    let opts = options(p);
    let rgba = render(&cw.surface.positions, cw.surface.mesh.faces(), &camera, &opts, |f, b| {
        if b.iter().fold(1.0f64, |a, &c| a.min(c)) < 0.02 {
            return [0.1, 0.1, 0.12];
        }
        let c = stack_height_colour(&cw.s, &cw.tex, &heights, f, b);
        let g = (cw.s.chart_point(f, b) - atlas.rects[f].min) / atlas.delta;
        let line = |v: f64| v.fract().min(1.0 - v.fract()) < 0.06;
        if line(g.x) || line(g.y) {
            c.map(|v| 0.6 * v)
        } else {
            c
        }
    });
    Panel { image: Image { width: opts.width, height: opts.height, rgba }, caption: "zoom: triangles, texels".into() }
}

/// The texel centres min + (i + ½, j + ½)δ of `rect` inside the chart triangle `c`, counted row
/// by row from the triangle's x-extent on each row (independent of the atlas' barycentric
/// test); each row's extent shrunk by `shrink` texels at both ends (> 0: the open triangle, < 0:
/// the closed one, to a tolerance far below δ and far above the rounding of the extents).
fn lattice_count(c: &[DVec2; 3], rect: &geom::waves::ChartRect, delta: f64, shrink: f64) -> usize {
    let mut count = 0;
    for j in 0..rect.h {
        let y = rect.min.y + (j as f64 + 0.5) * delta;
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for e in 0..3 {
            let (a, b) = (c[e], c[(e + 1) % 3]);
            if a.y != b.y && (a.y - y) * (b.y - y) <= 0.0 {
                let x = a.x + (y - a.y) / (b.y - a.y) * (b.x - a.x);
                (lo, hi) = (lo.min(x), hi.max(x));
            }
        }
        let first = ((lo - rect.min.x) / delta - 0.5 + shrink).ceil().max(0.0);
        let last = ((hi - rect.min.x) / delta - 0.5 - shrink).floor().min(f64::from(rect.w) - 1.0);
        if lo <= hi && last >= first {
            count += (last - first) as usize + 1;
        }
    }
    count
}

// ── Figure 2.13 ──

/// Figure 2.13: the same wave zoomed at the corner (1, 1, 1): behind it the front splits in two
/// layers and the corner emits a third; the three-layer wedge of this corner alone.
fn corner_layers(p: &FigureParams, out: &mut PointOutput) -> Result<Image, KindError> {
    let cw = CubeWave::new(p)?;
    let corner = nearest_vertex(&cw.surface, DVec3::ONE);
    let time = cw.wave.branches.iter().find(|b| b.vertex == corner).map_or(f64::NAN, |b| b.time);
    check(out, 0, "corner_branch_time", time, SQRT_2, "the corner (1, 1, 1) lies at distance √2 from (0, 0, 1)");
    // Texels of the faces in the quadrant x, y > 0 (the side faces x = 1, y = 1 near the corner).
    let atlas = &cw.tex.atlas;
    let d2 = atlas.delta * atlas.delta;
    let quadrant = |f: u32| {
        let c = cw.s.mesh.face(f as usize).map(|v| cw.surface.positions[v]).iter().sum::<DVec3>() / 3.0;
        c.x > 0.0 && c.y > 0.0
    };
    let three: f64 = (atlas.owner.iter().zip(&cw.tex.stacks))
        .filter(|&(&f, st)| f != u32::MAX && st.len() == 3 && quadrant(f))
        .map(|_| d2)
        .sum();
    let k = cw.s.angle_excess(corner);
    check(out, 0, "corner_curvature", k, FRAC_PI_2, "cube corner: K = 2π − 3π/2");
    check(
        out,
        1,
        "corner_three_sheet_area",
        three,
        0.5 * FRAC_PI_2 * (p.wave_t_max - SQRT_2).powi(2),
        "§2.5.3: the wedge of angle K = π/2, radius T − √2 behind one corner: (K/2)(T − √2)²",
    );
    let near: Vec<DVec3> = cw.surface.positions.iter().copied().filter(|x| x.distance(DVec3::ONE) < 1.2).collect();
    let camera = Camera::orbit(&near, 45.0, 25.0, 4.5, 40.0);
    let captions = ["behind the corner (1, 1, 1)", "blue 1, orange 2, red 3 layers"];
    let panels = wave_panels(p, &cw.surface, &cw.s, &cw.tex, 0.25, &camera, captions);
    Ok(compose(&panels, 2, Some("Figure 2.13: three layers behind a cube vertex"), None, BACKGROUND))
}

// ── Figure 2.17 ──

/// A wave's fronts every `every` steps as polylines (split at torn links), with the front length
/// (Σ of unbroken chords, `FrontStats::length`) at the step whose time is nearest `t_check`.
fn front_curves(
    s: &FaceCharts,
    wave: &mut DistanceCircles,
    every: usize,
    t_check: f64,
    colour: [f32; 3],
) -> Result<(Vec<Polyline>, f64), KindError> {
    let mut curves = Vec::new();
    for j in 1..=wave.params.steps {
        wave.step(s, |_| {})?;
        if j % every != 0 {
            continue;
        }
        let n = wave.front.len();
        let Some(cut) = wave.front.iter().position(|q| q.link_broken) else {
            let points = wave.front.iter().map(|q| q.x).collect();
            curves.push(Polyline { width: 1.0, closed: true, ..Polyline::new(points, colour) });
            continue;
        };
        let mut piece = Vec::new();
        for k in 1..=n {
            let q = wave.front[(cut + k) % n];
            piece.push(q.x);
            if q.link_broken {
                curves.push(Polyline { width: 1.0, ..Polyline::new(std::mem::take(&mut piece), colour) });
            }
        }
    }
    let at = |st: &&geom::waves::FrontStats| (st.t - t_check).abs();
    let length = wave.stats.iter().min_by(|a, b| at(a).total_cmp(&at(b))).map_or(f64::NAN, |st| st.length);
    Ok((curves, length))
}

/// Figure 2.17: distance circles under the geodesic flow on the voxel pretzel and the torus.
fn circle_evolution(p: &FigureParams, out: &mut PointOutput) -> Result<Image, KindError> {
    let dt = 0.05;
    let pretzel = NamedSurface::Pretzel.build(2 * p.pretzel)?;
    let sp = FaceCharts::new(&pretzel)?;
    let source = nearest_vertex(&pretzel, DVec3::new(0.0, 0.0, 0.5));
    let params = wave_params(dt, 2.4, 32, 0.04, 0.5, 2.0 * dt);
    let mut wave = DistanceCircles::new(&sp, SurfacePoint::Vertex(source), params)?;
    let (pc, lp) = front_curves(&sp, &mut wave, 4, 0.45, STRAIGHTEST)?;
    check(
        out,
        0,
        "pretzel_front_length_t0.45",
        lp,
        TAU * 0.45,
        "flat disk of radius 0.45 < 1/2 (the holes' rims): 2πt",
    );
    let kp: f64 = (0..pretzel.positions.len()).map(|v| sp.angle_excess(v)).sum();
    check(out, 0, "pretzel_total_curvature", kp, -2.0 * TAU, "Gauss–Bonnet: 2πχ, χ = −2 (genus 2)");

    let n = p.torus_resolution;
    let torus = NamedSurface::Torus.build(n)?;
    let st = FaceCharts::new(&torus)?;
    let source = nearest_vertex(&torus, DVec3::new(3.0, 0.0, 1.0));
    let params = wave_params(dt, 4.0, 32, 0.04, 1.0, 2.0 * dt);
    let mut wave = DistanceCircles::new(&st, SurfacePoint::Vertex(source), params)?;
    let (tc, lt) = front_curves(&st, &mut wave, 4, 0.25, SHORTEST)?;
    let theta = st.total_angle(source);
    check(out, 1, "torus_front_length_t0.25", lt, theta * 0.25, "cone circle θ_p·t (no other vertex within t)");
    let kt: f64 = (0..torus.positions.len()).map(|v| st.angle_excess(v)).sum();
    check(out, 1, "torus_total_curvature", kt, 0.0, "Gauss–Bonnet: 2πχ, χ = 0");
    check(
        out,
        1,
        "torus_first_self_hit_time",
        wave.first_self_hit.unwrap_or(f64::NAN),
        n as f64 * (PI / n as f64).sin(),
        "the two halves of the polygonal meridian, n·sin(π/n)·r (→ πr)",
    );

    let (mp, mt) = (render_mesh(&pretzel), render_mesh(&torus));
    let panels = [
        panel(p, &Scene::new(&mp).curves(&pc), &mp.positions, (-60.0, 50.0), "pretzel, Δt = 0.2".into()),
        panel(p, &Scene::new(&mt).curves(&tc), &mt.positions, (-60.0, 45.0), "torus, Δt = 0.2".into()),
    ];
    Ok(compose(&panels, 2, Some("Figure 2.17: distance circles"), None, BACKGROUND))
}

// ── Figure 2.15 ──

/// Figure 2.15: distance circles with their directions of movement on the flat grid, and one
/// step of eq. 2.19.
fn circles_with_directions(p: &FigureParams, out: &mut PointOutput) -> Result<Image, KindError> {
    let n = p.grid;
    let surface = rectangle_grid(2.0, 2.0, n, n, DiagonalPattern::LowerLeftUpperRight)?;
    let s = FaceCharts::new(&surface)?;
    let c = (n / 2) * (n + 1) + n / 2;
    let centre = surface.positions[c];
    let dt = 0.1;
    let mut wave = DistanceCircles::new(&s, SurfacePoint::Vertex(c), wave_params(dt, 0.8, 16, 0.15, 0.5, 2.0 * dt))?;
    let (mut fronts, mut step, mut arrows) = (Vec::new(), Vec::new(), [Vec::new(), Vec::new(), Vec::new()]);
    let (mut radius_error, mut radial_error) = (0.0f64, 0.0f64);
    for j in 1..=wave.params.steps {
        wave.step(&s, |_| {})?;
        for q in &wave.front {
            let dir = chart_to_ambient(&s, q.face, q.d);
            radius_error = radius_error.max((q.x.distance(centre) - wave.t).abs());
            radial_error = radial_error.max(dir.distance((q.x - centre).normalize()));
            arrows[0].push(q.x);
            arrows[1].push(0.06 * dir);
            arrows[2].push(DVec3::Z);
            if j == 4 {
                step.push(Polyline { width: 1.0, ..Polyline::new(vec![q.x, q.x + dt * dir], FLOW) });
            }
        }
        let points = wave.front.iter().map(|q| q.x).collect();
        let colour = if j == 4 || j == 5 { STRAIGHTEST } else { SHORTEST };
        fronts.push(Polyline { width: 1.0, closed: true, ..Polyline::new(points, colour) });
    }
    check(out, 0, "particle_radius_error", radius_error, 0.0, "flat grid: σ(t_j) lies on the circle of radius t_j");
    check(out, 0, "direction_radial_error", radial_error, 0.0, "flat grid: v_{i,j} is the radial unit vector");
    let mesh = render_mesh(&surface);
    let [base, vector, normal] = arrows;
    let arr = Arrows::new(base, vector, normal, 2.0);
    let mut left: Vec<Polyline> = fronts[3..5].to_vec();
    left.extend(step);
    let top = (-90.0, 90.0);
    let near: Vec<DVec3> = mesh.positions.iter().copied().filter(|x| x.distance(centre) < 0.6).collect();
    let panels = [
        panel(p, &Scene::new(&mesh).wireframe(GRID).curves(&left), &near, top, "σ(t) → σ(t + Δt)".into()),
        panel(p, &Scene::new(&mesh).wireframe(GRID).curves(&fronts).arrows(&arr), &near, top, "σ(t_j) and v".into()),
    ];
    Ok(compose(&panels, 2, Some("Figure 2.15: distance circles"), None, BACKGROUND))
}

// ── Figures 2.14, 2.16 and the zoom of 2.11: the exact sheets of the cube wave ──

/// A sheet of the cube wave of Figs. 2.11–2.16 (source p = (0, 0, 1), the top-face centre of the
/// cube of edge 2) over a point of the top or a side face.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Sheet {
    /// The source's sheet over the top face and straight across a top edge onto a side face.
    Direct,
    /// The source's sheet around the top corner on side σ = ±1 of a side face: it crossed the
    /// neighbouring side face first.
    Around(i8),
    /// The sheet the top corner on side σ emits when the wave reaches it at t = √2 (Fig. 2.13).
    Corner(i8),
}

/// Every sheet over the cube point q (top or side face; `None` on the bottom face) with its exact
/// distance from p, by unfolding (the faces are flat, straightest geodesics are straight lines in
/// the unfolded faces, Lemma 37.1). On the side face with outward normal n, write s = ⟨q, Z × n⟩,
/// z = q_z ∈ [−1, 1]:
/// - Direct: unfolded across the top edge q ↦ (2 − z, s) from p, d = |(2 − z, s)|;
/// - Around(σ): unfolded across the top edge of the neighbour face σ(Z × n) and then across the
///   vertical edge, q ↦ (2 − σs, 2 − z); the straight line from p stays inside the top face and
///   the neighbour until it reaches the vertical edge iff z ≤ σs, d = |(2 − σs, 2 − z)|;
/// - Corner(σ): the corner c_σ = n + σ Z × n + Z has θ = 3π/2. A geodesic passing c on one side
///   leaves it at curve angle π (Def. 34) from the back direction, one on the other side at
///   θ − π: the two source-sheet continuations overlap in the wedge of angle 2π − θ = K = π/2
///   between these rays (its half on this face is z ≤ σs again, bisected by the vertical edge),
///   and the corner's own sheet fills the same wedge, d = √2 + |q − c|. Behind the corner the
///   height is 2 + 1 = 3, elsewhere 1.
///
/// Exact for T ≤ 2√2: then the Around sheets stay in their half-faces (2(2 − |s|)² ≤ T²) and the
/// bottom face (distance ≥ 3) is not reached. The wedge test z ≤ σs has a slack of 1e-6: the
/// wave's limiting geodesics run along the wedge lines to ~1e-9 (its `min_angle`).
fn cube_sheets(q: DVec3) -> Option<Vec<(Sheet, f64)>> {
    const ON: f64 = 1e-9;
    const WEDGE: f64 = 1e-6;
    if q.z > 1.0 - ON {
        return Some(vec![(Sheet::Direct, q.x.hypot(q.y))]);
    }
    if q.z < -1.0 + ON {
        return None;
    }
    let n = if q.x.abs() >= q.y.abs() { DVec3::X * q.x.signum() } else { DVec3::Y * q.y.signum() };
    let u = DVec3::Z.cross(n);
    let (s, z) = (q.dot(u), q.z);
    let mut sheets = vec![(Sheet::Direct, (2.0 - z).hypot(s))];
    for sigma in [1i8, -1] {
        let ss = f64::from(sigma) * s;
        if z <= ss + WEDGE {
            let c = n + f64::from(sigma) * u + DVec3::Z;
            sheets.push((Sheet::Around(sigma), (2.0 - ss).hypot(2.0 - z)));
            sheets.push((Sheet::Corner(sigma), SQRT_2 + q.distance(c)));
        }
    }
    Some(sheets)
}

/// The wave of `p` within the range where `cube_sheets` is exact (T ≤ 2√2).
fn exact_sheets_wave(p: &FigureParams) -> Result<CubeWave, KindError> {
    if p.wave_t_max > 2.0 * SQRT_2 {
        let t = p.wave_t_max;
        return Err(KindError(format!("figures 2.14 and 2.16 need wave_t_max ≤ 2√2 (their exact sheets), not {t}")));
    }
    CubeWave::new(p)
}

/// Smallest distance of q from a boundary between regions of different exact height at time T
/// (the circles d = T of every sheet, the wedge lines z = ±s of side faces), or 0 within `near`
/// of a top corner.
fn height_boundary_distance(q: DVec3, t: f64, near: f64) -> f64 {
    let Some(sheets) = cube_sheets(q) else { return 0.0 };
    let corner = DVec3::new(q.x.signum(), q.y.signum(), 1.0);
    if q.distance(corner) <= near {
        return 0.0;
    }
    let circles = sheets.iter().map(|&(_, d)| (d - t).abs()).fold(f64::INFINITY, f64::min);
    if q.z > 1.0 - 1e-9 {
        return circles;
    }
    let s = if q.x.abs() >= q.y.abs() { q.y } else { q.x };
    circles.min((q.z - s.abs()).abs() / SQRT_2)
}

/// The exact stack height at q at time T: the sheets that reached q.
fn exact_height(q: DVec3, t: f64) -> Option<usize> {
    cube_sheets(q).map(|sh| sh.iter().filter(|&&(_, d)| d <= t).count())
}

/// Ambient centre of texel k (owned by a face).
fn texel_centre(s: &FaceCharts, tex: &BranchedTexture, k: usize) -> Option<DVec3> {
    let atlas = &tex.atlas;
    let f = atlas.owner[k];
    if f == u32::MAX {
        return None;
    }
    let r = &atlas.rects[f as usize];
    let (i, j) = ((k as u32 % atlas.width - r.x0) as f64, (k as u32 / atlas.width - r.y0) as f64);
    Some(s.ambient(f as usize, r.min + DVec2::new(i + 0.5, j + 0.5) * atlas.delta))
}

/// Texel containing the ambient point x (of a face of the cube).
fn texel_at(s: &FaceCharts, tex: &BranchedTexture, x: DVec3) -> Option<usize> {
    match locate(s, x)? {
        SurfacePoint::Face { face, bary } => Some(tex.atlas.texel(face, s.chart_point(face, bary))),
        _ => None,
    }
}

/// Largest |t − d| over the particles of one sheet type of a front at time t, d the exact
/// distance of the nearest-matching sheet of that type (`cube_sheets`); 0 if none.
fn front_distance_error(front: &[geom::waves::Particle], t: f64, corner: bool) -> f64 {
    let mut worst = 0.0f64;
    for q in front.iter().filter(|q| (q.origin > 0) == corner) {
        let Some(sheets) = cube_sheets(q.x) else { continue };
        let of_type = |sh: &Sheet| matches!(sh, Sheet::Corner(_)) == corner;
        let err =
            sheets.iter().filter(|(sh, _)| of_type(sh)).map(|&(_, d)| (d - t).abs()).fold(f64::INFINITY, f64::min);
        worst = worst.max(err);
    }
    worst
}

/// A front as polylines split at torn links and where it passes from the source's sheet (blue)
/// to a corner's sheet (crimson).
fn sheet_polylines(front: &[geom::waves::Particle]) -> Vec<Polyline> {
    let n = front.len();
    let mut out = Vec::new();
    let mut piece: Vec<DVec3> = Vec::new();
    let mut corner = false;
    let mut flush = |piece: &mut Vec<DVec3>, corner: bool| {
        if piece.len() > 1 {
            let colour = if corner { STRAIGHTEST } else { SHORTEST };
            out.push(Polyline { width: 1.0, ..Polyline::new(std::mem::take(piece), colour) });
        }
        piece.clear();
    };
    for k in 0..=n {
        let q = &front[k % n];
        let prev = &front[(k + n - 1) % n];
        let joined = k > 0 && !prev.link_broken && (prev.origin > 0) == (q.origin > 0);
        if !joined {
            flush(&mut piece, corner);
            corner = q.origin > 0;
        }
        piece.push(q.x);
    }
    flush(&mut piece, corner);
    out
}

/// The fronts of a fresh cube wave every `every` steps as polylines, with the largest deviation
/// of a source-sheet and of a corner-sheet particle from its exact distance over all steps.
fn cube_fronts(p: &FigureParams, every: usize) -> Result<(Vec<Polyline>, f64, f64), KindError> {
    let (_, s, mut wave) = CubeWave::start(p)?;
    let (mut curves, mut source_err, mut corner_err) = (Vec::new(), 0.0f64, 0.0f64);
    for j in 1..=wave.params.steps {
        wave.step(&s, |_| {})?;
        source_err = source_err.max(front_distance_error(&wave.front, wave.t, false));
        corner_err = corner_err.max(front_distance_error(&wave.front, wave.t, true));
        if j % every == 0 {
            curves.extend(sheet_polylines(&wave.front));
        }
    }
    Ok((curves, source_err, corner_err))
}

/// The cube's points near the corner (1, 1, 1) (the framing of the corner zooms).
fn near_corner(surface: &Surface, radius: f64) -> Vec<DVec3> {
    surface.positions.iter().copied().filter(|x| x.distance(DVec3::ONE) < radius).collect()
}

/// Number of base texels of each stack height.
fn heights_histogram(heights: &[u32], owner: &[u32]) -> Vec<usize> {
    let mut counts = Vec::new();
    for (&h, _) in heights.iter().zip(owner).filter(|&(_, &o)| o != u32::MAX) {
        if counts.len() <= h as usize {
            counts.resize(h as usize + 1, 0);
        }
        counts[h as usize] += 1;
    }
    counts
}

/// The stack height of every texel as a viridis colour over [0, max height] and that key.
fn height_key(tex: &BranchedTexture) -> (Vec<u32>, ScalarField) {
    let heights = tex.stack_heights();
    let top = heights.iter().copied().max().unwrap_or(0).max(3);
    let key =
        ScalarField::new(Values::Face(Vec::new()), ColourMap::Viridis, "stack height").with_range(0.0, top.into());
    (heights, key)
}

/// Figure 2.14: the wave at the corner (1, 1, 1) as fronts (left) and the stack height of every
/// texel with its integer colour key (right).
fn corner_stacks(p: &FigureParams, out: &mut PointOutput) -> Result<Image, KindError> {
    let cw = exact_sheets_wave(p)?;
    let t = p.wave_t_max;
    let (fronts, source_err, corner_err) = cube_fronts(p, 2)?;
    check(
        out,
        0,
        "source_front_distance_error",
        source_err,
        0.0,
        "unfolded distance |(2 − z, s)| or |(2 − |s|, 2 − z)|",
    );
    check(out, 0, "corner_front_distance_error", corner_err, 0.0, "√2 + |x − c|: the corner's circle of radius t − √2");
    let (heights, key) = height_key(&cw.tex);
    let atlas = &cw.tex.atlas;
    let height_at = |x: DVec3| texel_at(&cw.s, &cw.tex, x).map_or(f64::NAN, |k| f64::from(heights[k]));
    // Points inside triangles (the mesh lines are at multiples of 1/4).
    let off = DVec3::new(1.0, 0.06, 0.43);
    let behind = DVec3::new(1.0, 0.93, 1.0 - 0.5 * (t - SQRT_2));
    check(out, 1, "stack_height_off_shadow", height_at(off), 1.0, "one sheet outside the corners' wedges");
    check(
        out,
        1,
        "stack_height_behind_corner",
        height_at(behind),
        3.0,
        "θ = 3π/2: the continuations on both sides overlap in the wedge K = π/2 (2), plus the corner's sheet (1)",
    );
    let (mut compared, mut mismatched, mut sector, mut three_in_sector) = (0usize, 0usize, 0usize, 0usize);
    let (mut sources, mut sum) = (0usize, 0usize);
    // Near a corner the two continuations' images are √2ρ apart (ρ the distance from the corner):
    // within ~2.4δ their (α, t) fall inside the merge radius 2δ of the texel criterion and they
    // share one abstract texel; such texels are left out of the comparison.
    let near = 3.0 * atlas.delta;
    for (k, stack) in cw.tex.stacks.iter().enumerate() {
        let Some(x) = texel_centre(&cw.s, &cw.tex, k) else { continue };
        sources += stack.iter().filter(|a| a.origin == 0).count();
        sum += stack.len();
        let Some(h) = exact_height(x, t) else { continue };
        if h == 3 {
            sector += 1;
            three_in_sector += usize::from(stack.len() == 3);
        }
        // A texel whose square (half diagonal δ/√2) lies inside one region of constant height.
        if height_boundary_distance(x, t, near) > atlas.delta / SQRT_2 {
            compared += 1;
            mismatched += usize::from(stack.len() != h);
        }
    }
    let what = format!("exact heights by unfolding at the {compared} texels farther than δ/√2 from region borders");
    check(out, 1, "height_mismatches", mismatched as f64, 0.0, &what);
    check(
        out,
        1,
        "three_sheet_fraction_of_sector",
        three_in_sector as f64 / sector as f64,
        1.0,
        "texels of height 3 among the texels centred in the exact sectors (√2 + |x − c| ≤ T)",
    );
    // Texel counts as areas: the share of all base texels times the cube's area 24 (the atlas'
    // texels cover each triangle only up to its lattice error, 4 % short in total).
    let base = atlas.base_texel_count() as f64;
    check(
        out,
        1,
        "source_sheet_area",
        24.0 * sources as f64 / base,
        PI * t * t,
        "exp_p maps the disk of radius T isometrically onto the source's sheets: πT²",
    );
    let by_height: usize = heights_histogram(&heights, &atlas.owner).iter().enumerate().map(|(h, n)| h * n).sum();
    check(out, 1, "heights_identity", sum as f64, by_height as f64, "Σ_texels height = Σ_h h·#(texels of height h)");
    let opts = options(p);
    let camera = Camera::orbit(&near_corner(&cw.surface, 1.2), 45.0, 25.0, 4.0, 40.0);
    let mesh = render_mesh(&cw.surface);
    let left = draw_scene(&Scene::new(&mesh).curves(&fronts), &camera, &opts);
    let rgba = render(&cw.surface.positions, cw.surface.mesh.faces(), &camera, &opts, |f, b| {
        key.map.at(key.t(f64::from(heights[atlas.texel(f, cw.s.chart_point(f, b))])))
    });
    let panels = [
        Panel { image: left, caption: "fronts".into() },
        Panel { image: Image { width: opts.width, height: opts.height, rgba }, caption: "stack heights".into() },
    ];
    Ok(compose(&panels, 2, Some("Figure 2.14: layers at a vertex"), Some(&key), BACKGROUND))
}

/// Figure 2.16: the cube wave branching at the corner (1, 1, 1), a conjugate point (left: fronts,
/// the base texel marked), and that base texel's stack of abstract texels (α, t) (right).
fn texel_stack(p: &FigureParams, out: &mut PointOutput) -> Result<Image, KindError> {
    let cw = exact_sheets_wave(p)?;
    let delta = cw.tex.atlas.delta;
    // Behind the corner c = (1, 1, 1) on the face x = 1, inside a triangle, 0.25 from the wedge
    // line and 0.72 from c: covered by all three sheets.
    let q = DVec3::new(1.0, 0.7, 0.35);
    let missing = || KindError(format!("no base texel at {q}"));
    let k = texel_at(&cw.s, &cw.tex, q).ok_or_else(missing)?;
    let m = texel_centre(&cw.s, &cw.tex, k).ok_or_else(missing)?;
    let stack = cw.tex.stacks[k].clone();
    check(out, 1, "stack_entries", stack.len() as f64, 3.0, "behind the corner: two source continuations + its sheet");
    let sheets = cube_sheets(m).unwrap_or_default();
    let exact = |want: fn(&Sheet) -> bool| sheets.iter().find(|(sh, _)| want(sh)).map_or(f64::NAN, |&(_, d)| d);
    let (direct, around, corner) =
        (exact(|sh| *sh == Sheet::Direct), exact(|sh| *sh == Sheet::Around(1)), exact(|sh| *sh == Sheet::Corner(1)));
    // Each hit of the texel lies in its square, within δ/√2 of its centre m; distances are
    // 1-Lipschitz, so every mean t̄ is within δ/√2 of the exact distance at m.
    let nearest = |d: f64, corner_sheet: bool| {
        let of_sheet = stack.iter().filter(|a| (a.origin > 0) == corner_sheet);
        of_sheet.min_by(|a, b| (a.t - d).abs().total_cmp(&(b.t - d).abs())).copied()
    };
    let (e_direct, e_around, e_corner) = (nearest(direct, false), nearest(around, false), nearest(corner, true));
    let t_of = |e: Option<geom::waves::AbstractTexel>| e.map_or(f64::NAN, |a| a.t);
    check(
        out,
        1,
        "t_direct",
        t_of(e_direct),
        direct,
        "|(2 − z, s)| at the texel centre (straight across the top edge)",
    );
    check(out, 1, "t_around", t_of(e_around), around, "|(2 − s, 2 − z)| at the texel centre (via the face y = 1)");
    check(out, 1, "t_corner", t_of(e_corner), corner, "√2 + |m − c| (the corner's sheet)");
    // α of the source's sheets: the initial directions at p, i.e. the directions of the unfolded
    // images (2 − z)X + sY and (2 − s)X + (2 − z)Y of m in the top face (counter-clockwise from Z).
    let (dx, ax) = (DVec2::new(2.0 - m.z, m.y), DVec2::new(2.0 - m.y, 2.0 - m.z));
    let turn = |a: f64| (a + PI).rem_euclid(TAU) - PI;
    let alpha_of = |e: Option<geom::waves::AbstractTexel>| e.map_or(f64::NAN, |a| a.alpha);
    check(
        out,
        1,
        "alpha_around_minus_direct",
        turn(alpha_of(e_around) - alpha_of(e_direct)),
        dx.angle_to(ax),
        "angle between the two unfolded images of the texel centre seen from p",
    );
    // α of the corner's sheet: the angle coordinate at c. From the back direction (towards p,
    // bisecting the top face's corner) the faces x = 1 and y = 1 follow counter-clockwise, seen
    // from outside, over [π/4, 3π/4] and [3π/4, 5π/4]: m at angle β from the vertical edge −Z
    // in the face x = 1 lies at 3π/4 − β.
    let c = DVec3::ONE;
    let beta = (-DVec3::Z).angle_between(m - c);
    let from_back = e_corner
        .and_then(|e| cw.wave.branches.iter().find(|b| b.origin == e.origin).map(|b| (e, b)))
        .map_or(f64::NAN, |(e, b)| (e.alpha - b.back).rem_euclid(cw.s.total_angle(b.vertex)));
    check(out, 1, "alpha_corner_from_back", from_back, 0.75 * PI - beta, "3π/4 − β in the cone of angle 3π/2 at c");
    let (mut curves, source_err, corner_err) = cube_fronts(p, 2)?;
    let what = "every drawn particle at its sheet's exact distance (as fig. 2.14)";
    check(out, 0, "front_distance_error", source_err.max(corner_err), 0.0, what);
    let r = 1.5 * delta;
    let marker = [DVec3::new(0.0, -r, -r), DVec3::new(0.0, r, -r), DVec3::new(0.0, r, r), DVec3::new(0.0, -r, r)];
    curves.push(Polyline { width: 2.5, closed: true, ..Polyline::new(marker.map(|d| m + d).to_vec(), [0.0; 3]) });
    let mesh = render_mesh(&cw.surface);
    let camera = Camera::orbit(&cw.surface.positions, 35.0, 30.0, 3.2, 40.0);
    let left = draw_scene(&Scene::new(&mesh).curves(&curves), &camera, &options(p));
    let panels = [
        Panel { image: left, caption: "branching at a corner".into() },
        Panel { image: stack_picture(p.size, &stack), caption: "one texel's stack".into() },
    ];
    Ok(compose(&panels, 2, Some("Figure 2.16: a stack of texels"), None, BACKGROUND))
}

/// The stack of abstract texels over one base texel as squares stacked over the (grey) base
/// texel, bottom to top in the order the wave reached them, each labelled with its (ᾱ, t̄);
/// the source's sheets blue, a corner's sheet crimson.
fn stack_picture(size: u32, stack: &[geom::waves::AbstractTexel]) -> Image {
    let mut img = Image::new(size, size, BACKGROUND);
    let a = size / 6;
    let (x0, label) = (size as i64 / 16, (size / 16).max(9));
    let text_x = x0 + a as i64 + 2 * stack.len() as i64 + 8;
    let step = a as i64 * 5 / 4;
    let base_y = size as i64 - step - size as i64 / 16;
    let ink = [20, 20, 20, 255];
    img.fill_rect(x0, base_y, a, a, rgba8(SURFACE_GREY));
    draw_text(&mut img, text_x, base_y + a as i64 / 4, "base texel", label, ink);
    for (i, e) in stack.iter().enumerate() {
        let y = base_y - (i as i64 + 1) * step;
        let colour = if e.origin > 0 { STRAIGHTEST } else { SHORTEST };
        img.fill_rect(x0 + (i as i64 + 1) * 2, y, a, a, rgba8(colour));
        let text = format!("({:.3}, {:.3})", e.alpha, e.t);
        draw_text(&mut img, text_x, y + a as i64 / 4, &text, label, ink);
    }
    draw_text(&mut img, x0, size as i64 / 24, "(α, t) per layer", label, ink);
    img
}
