//! Figure 2.12 (thesis §2.5, Def. 50): the exponential map exp_p(r e^{iφ}) = γ_φ(r) of the
//! straightest geodesics γ_φ leaving a point p in all directions (Thm 36), on the L-shaped union
//! of three unit cubes (subdivided faces) with its spherical corner s = (2, 0, 1) (θ = 3π/2) and
//! its hyperbolic inner corner h = (1, 1, 1) (θ = 5π/2):
//!
//! - (a) p a face point of the top face on the circle over the diameter s–h, so that the
//!   directions to s and to h are 90° apart: the fan φ_k = φ_s + 2πk/M contains the two rays
//!   through s (k = 0) and through h (k = M/4);
//! - (b) p = h itself: the fan at the normalized angles α_k = 2π(k + ½)/M (Def. 43), i.e. the
//!   Euclidean angle coordinates φ_k = θ α_k / 2π that split the total angle θ = 5π/2 evenly.
//!
//! Drawn: the rays in crimson (the two through s and h thicker), the distance circles
//! δ_r(φ) = γ_φ(r) of eq. 2.18 at r = t/4, t/2, 3t/4, t in blue (a front polyline is broken
//! where two neighbouring rays end far apart, behind a vertex).
//!
//! `data` rows, per panel: `ray_length` (max over rays |length − t|, against 0: the trace runs
//! exactly the arclength asked, exp_p maps radial lines isometrically), `angle_split` (max over
//! k of |φ_{k+1} − φ_k − θ/M| in the source's angle coordinate, against 0), `source_angle` (θ at
//! the source from the face charts against the exact 2π, 5π/2), `kappa_g` (max |κ_g| = |(2π/θ)
//! (θ/2 − θ_l)| over every vertex any ray passes, θ_l from the trace's vertex event, against 0:
//! Lemma 40), `developed_straightness` (max angle between a segment's direction in the trace's
//! developed plane and the first one's, against 0: equal angles across edges, Def. 34),
//! `flat_circle` (max | |γ_φ(r₀) − p| − r₀ | at a radius r₀ inside the flat neighbourhood of p,
//! against 0: exp_p is the Euclidean polar map there); panel 0 also `through_spherical` and
//! `through_hyperbolic` (vertices passed by the rays aimed at s and h, against 1), and the
//! geodesic triangle Δ with corners p and the ends of the rays k = ±M/24 around s:
//! `gauss_bonnet` (Σ K(Δ°) + Σ (β/θ)K + Σ κ_g against 2π, Thm 42) and `lemma_44`
//! (α₁ + α₂ + α₃ − π of its normalized corner angles against ∫_Δ K with the partial curvature
//! of its boundary vertices, eq. 2.9).

use std::f64::consts::{PI, TAU};

use glam::{DVec3, IVec3};

use geom::geodesics::{
    normalized_corner_angles, trace, Direction, FaceCharts, GeodesicPolygon, GeodesicTrace, TangentVector, TraceEvent,
    TraceOptions,
};
use geom::surfaces::voxel_surface;

use super::common::{check, line, locate, marked_panel, nearest_vertex, panel_size, render_mesh, BACKGROUND, GRID};
use super::common::{SHORTEST, STRAIGHTEST};
use super::geodesic_curvature::passed_vertex_kappa;
use polycmc_engine::kind::{in_range, KindError, PointOutput, Rejection};
use polycmc_engine::params;
use polycmc_render::{compose, Image, Mesh, Panel, Polyline, Scene};

params! {
    /// Parameters of Fig. 2.12.
    pub struct ExponentialMap {
        /// Panel width and height in pixels.
        size: u32 = 900,
        /// Print scale: the figure is drawn at least 1800 · `scale` pixels wide, its panels grown
        /// from `size` as needed.
        scale: f64 = 1.0,
        /// Subdivision of each unit cube face.
        subdivision: usize = 4,
        /// Rays M of each fan (a multiple of 24: the rays through s and h are members).
        rays: usize = 72,
        /// Length t of every ray.
        length: f64 = 1.3,
    }
}

impl ExponentialMap {
    pub(super) fn validate(&self) -> Result<(), Rejection> {
        panel_size(self.size)?;
        in_range("subdivision", self.subdivision, 1..=16)?;
        in_range("rays", self.rays, 24..=720)?;
        if !self.rays.is_multiple_of(24) {
            return Err(Rejection::new("rays", "must be a multiple of 24 (the rays through s and h are in the fan)"));
        }
        if !(self.length > 0.9 && self.length <= 2.5) {
            return Err(Rejection::new("length", "must lie in (0.9, 2.5] (past both corners, on the L-shape)"));
        }
        Ok(())
    }
}

/// Source of panel (a): on the circle over the diameter s–h (centre (1.5, 0.5), radius 1/√2)
/// at 200°, off the mesh lines for every subdivision up to 16.
fn face_source() -> DVec3 {
    let psi = 200f64.to_radians();
    DVec3::new(1.5 + psi.cos() / 2f64.sqrt(), 0.5 + psi.sin() / 2f64.sqrt(), 1.0)
}

/// One traced fan with its rows.
struct Fan {
    traces: Vec<GeodesicTrace>,
    starts: Vec<TangentVector>,
}

/// The rows every fan has: lengths, the angle split, κ_g at vertices, developed straightness.
fn fan_rows(s: &FaceCharts, fan: &Fan, t: f64, theta: f64, panel: usize, out: &mut PointOutput) {
    let length = fan.traces.iter().map(|tr| (tr.length - t).abs()).fold(0.0, f64::max);
    check(out, panel, "ray_length", length, 0.0, "Def. 50: γ_φ(r) at distance r along the ray (arclength t)");
    let m = fan.starts.len();
    let coordinate = |k: usize| angle_coordinate(&fan.starts[k % m]);
    let split = (0..m)
        .map(|k| ((coordinate(k + 1) - coordinate(k)).rem_euclid(theta) - theta / m as f64).abs())
        .fold(0.0, f64::max);
    check(out, panel, "angle_split", split, 0.0, "the total angle θ split into M equal angles");
    let mut kappa: f64 = 0.0;
    let mut straight: f64 = 0.0;
    for tr in &fan.traces {
        kappa = kappa.max(passed_vertex_kappa(s, tr));
        let dir = |k: usize| {
            let g = &tr.segments[k];
            g.develop(g.b) - g.develop(g.a)
        };
        let first = dir(0);
        for k in 1..tr.segments.len() {
            let d = dir(k);
            if d.length() > 1e-9 {
                straight = straight.max(first.perp_dot(d).atan2(first.dot(d)).abs());
            }
        }
    }
    check(out, panel, "kappa_g", kappa, 0.0, "Lemma 40: κ_g = (2π/θ)(θ/2 − θ_l) = 0 at every vertex passed");
    check(out, panel, "developed_straightness", straight, 0.0, "Def. 34: equal angles across edges (a line unfolded)");
}

/// The source's angle coordinate of a start direction: φ at a vertex, the chart angle in a face.
fn angle_coordinate(t: &TangentVector) -> f64 {
    match t.direction {
        Direction::Vertex { angle } => angle,
        Direction::Face { dir, .. } => dir.y.atan2(dir.x),
    }
}

/// Traces every start for `t`.
fn traced(s: &FaceCharts, starts: Vec<TangentVector>, t: f64) -> Result<Fan, KindError> {
    let traces = starts.iter().map(|a| trace(s, a, t, &TraceOptions::default())).collect::<Result<Vec<_>, _>>()?;
    Ok(Fan { traces, starts })
}

/// The distance circles δ_r at r = t/4 … t: polylines through γ_φ(r), broken where neighbours
/// end more than four ray spacings apart.
fn distance_circles(s: &FaceCharts, fan: &Fan, t: f64) -> Result<Vec<Polyline>, KindError> {
    let opts = TraceOptions { record: false, ..Default::default() };
    let m = fan.starts.len();
    let mut out = Vec::new();
    for j in 1..=4 {
        let r = t * j as f64 / 4.0;
        let ends: Vec<DVec3> =
            fan.starts.iter().map(|a| trace(s, a, r, &opts).map(|tr| tr.end_ambient(s))).collect::<Result<_, _>>()?;
        let gap = 4.0 * TAU * r / m as f64;
        let mut piece: Vec<DVec3> = Vec::new();
        for k in 0..=m {
            let q = ends[k % m];
            if piece.last().is_some_and(|l: &DVec3| l.distance(q) > gap) {
                out.push(Polyline { width: 2.0, ..Polyline::new(std::mem::take(&mut piece), SHORTEST) });
            }
            piece.push(q);
        }
        if piece.len() > 1 {
            out.push(Polyline { width: 2.0, ..Polyline::new(piece, SHORTEST) });
        }
    }
    Ok(out)
}

/// The rays (the `thick` ones wider) and the circles of a fan.
fn fan_curves(s: &FaceCharts, fan: &Fan, thick: &[usize], t: f64) -> Result<Vec<Polyline>, KindError> {
    let mut curves: Vec<Polyline> = fan
        .traces
        .iter()
        .enumerate()
        .map(|(k, tr)| Polyline { width: if thick.contains(&k) { 4.0 } else { 1.5 }, ..line(s, tr, STRAIGHTEST) })
        .collect();
    curves.extend(distance_circles(s, fan, t)?);
    Ok(curves)
}

/// Panel (a): the fan from a face point through s and h, and the geodesic triangle around s.
fn face_fan(
    p: &ExponentialMap,
    s: &FaceCharts,
    mesh: &Mesh,
    [sv, hv]: [usize; 2],
    out: &mut PointOutput,
) -> Result<Panel, KindError> {
    let x = face_source();
    let point = locate(s, x).ok_or_else(|| KindError(format!("no face contains the source {x}")))?;
    let m = p.rays;
    let phi_s = (s.positions[sv] - x).truncate();
    let phi_s = phi_s.y.atan2(phi_s.x);
    let starts: Vec<TangentVector> = (0..m)
        .map(|k| {
            let phi = phi_s + TAU * k as f64 / m as f64;
            TangentVector::from_ambient(s, point, DVec3::new(phi.cos(), phi.sin(), 0.0))
        })
        .collect();
    let fan = traced(s, starts, p.length)?;
    fan_rows(s, &fan, p.length, TAU, 0, out);
    check(out, 0, "source_angle", point.total_angle(s), TAU, "a face point is Euclidean: θ = 2π (Def. 17)");
    let passed = |k: usize, v: usize| {
        let hit =
            fan.traces[k].events.iter().any(|e| matches!(*e, TraceEvent::ThroughVertex { vertex, .. } if vertex == v));
        f64::from(u8::from(hit))
    };
    check(out, 0, "through_spherical", passed(0, sv), 1.0, "φ_0 aims at s = (2, 0, 1)");
    check(out, 0, "through_hyperbolic", passed(m / 4, hv), 1.0, "φ_{M/4} = φ_0 + π/2 aims at h = (1, 1, 1) (Thales)");
    // The flat neighbourhood of p: the top face, nearest boundary edge y = 0 at distance p.y.
    let r0 = 0.8 * x.y;
    let opts = TraceOptions { record: false, ..Default::default() };
    let mut flat: f64 = 0.0;
    for a in &fan.starts {
        flat = flat.max((trace(s, a, r0, &opts)?.end_ambient(s).distance(x) - r0).abs());
    }
    check(out, 0, "flat_circle", flat, 0.0, "exp_p is the Euclidean polar map inside the flat top face");
    // Δ: p and the ends of the rays ±15° around s, counter-clockwise.
    let (k1, k2) = (m - m / 24, m / 24);
    let corners = [point, fan.traces[k1].end.point, fan.traces[k2].end.point];
    let tri = GeodesicPolygon::through(s, &corners)?;
    let region = tri.left_region(s)?;
    check(out, 0, "gauss_bonnet", region.total(), TAU, "Thm 42 on the geodesic triangle Δ: 2πχ(Δ) = 2π");
    let alpha: f64 = normalized_corner_angles(&tri).iter().sum();
    let k_delta = region.interior_curvature + region.partial_curvature;
    check(out, 0, "lemma_44", alpha - PI, k_delta, "Lemma 44: α_1 + α_2 + α_3 − π = ∫_Δ K (partial K on ∂Δ)");
    let curves = fan_curves(s, &fan, &[0, m / 4], p.length)?;
    let scene = Scene::new(mesh).wireframe(GRID).curves(&curves);
    let focus: Vec<DVec3> = curves.iter().flat_map(|c| c.points.iter().copied()).collect();
    let marks = [(x, "p"), (s.positions[sv], "s"), (s.positions[hv], "h")];
    let caption = format!("from a face point p, M = {m}: through s (θ = 3π/2) and h (θ = 5π/2)");
    Ok(marked_panel(p.size, &scene, &focus, (-60.0, 50.0), caption, &marks))
}

/// Panel (b): the fan from the hyperbolic vertex h, its angle θ split evenly.
fn vertex_fan(
    p: &ExponentialMap,
    s: &FaceCharts,
    mesh: &Mesh,
    hv: usize,
    out: &mut PointOutput,
) -> Result<Panel, KindError> {
    let m = p.rays;
    let starts: Vec<TangentVector> =
        (0..m).map(|k| TangentVector::at_vertex_normalized(s, hv, TAU * (k as f64 + 0.5) / m as f64)).collect();
    let fan = traced(s, starts, p.length)?;
    let theta = s.total_angle(hv);
    fan_rows(s, &fan, p.length, theta, 1, out);
    check(out, 1, "source_angle", theta, 2.5 * PI, "cone angle at h: five right angles of the unit cubes");
    // Every ray stays in one unit square at h for r ≤ 1: |γ_φ(r) − h| = r.
    let r0 = 0.9;
    let opts = TraceOptions { record: false, ..Default::default() };
    let mut flat: f64 = 0.0;
    for a in &fan.starts {
        flat = flat.max((trace(s, a, r0, &opts)?.end_ambient(s).distance(s.positions[hv]) - r0).abs());
    }
    check(out, 1, "flat_circle", flat, 0.0, "each unit square at h is flat: |γ_φ(r) − h| = r for r ≤ 1");
    let curves = fan_curves(s, &fan, &[], p.length)?;
    let scene = Scene::new(mesh).wireframe(GRID).curves(&curves);
    let focus: Vec<DVec3> = curves.iter().flat_map(|c| c.points.iter().copied()).collect();
    let marks = [(s.positions[hv], "h")];
    let caption = format!("from h itself: θ = 5π/2 split into M = {m} equal angles");
    Ok(marked_panel(p.size, &scene, &focus, (45.0, 40.0), caption, &marks))
}

/// Figure 2.12.
pub(super) fn exponential_map(p: &ExponentialMap, out: &mut PointOutput) -> Result<Image, KindError> {
    let surface = voxel_surface(&[IVec3::ZERO, IVec3::X, IVec3::Y], p.subdivision)?;
    let s = FaceCharts::new(&surface)?;
    let (sv, hv) = (nearest_vertex(&surface, DVec3::new(2.0, 0.0, 1.0)), nearest_vertex(&surface, DVec3::ONE));
    let mesh = render_mesh(&surface);
    let a = face_fan(p, &s, &mesh, [sv, hv], out)?;
    let b = vertex_fan(p, &s, &mesh, hv, out)?;
    let title = format!(
        "Figure 2.12: exponential map exp_{{p}}(r e^{{iφ}}) = γ_{{φ}}(r); crimson: rays γ_{{φ}}, t = {}; \
         blue: distance circles r = t/4, t/2, 3t/4, t",
        p.length
    );
    Ok(compose(&[a, b], 2, Some(&title), None, BACKGROUND))
}
