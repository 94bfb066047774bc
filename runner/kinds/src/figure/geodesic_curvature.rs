//! Figure 2.6 (thesis §2.3, Def. 38): the discrete geodesic curvature of a curve γ at a vertex p
//! is the normalized angle between γ and the straightest geodesic δ that continues γ's incoming
//! direction through p, κ_g = (2π/θ)(θ/2 − β) with β the curve angle of γ on the side of its
//! domain. On the polyhedral torus R = 3, r = 1 (n_u × n_v quads cut by diagonals, vertices on
//! the smooth torus) γ is the parallel of mesh vertices at v = 60° (its sides are mesh edges,
//! straight in their faces), its domain the band 0 < v < 60° down to the outer equator; δ leaves
//! the vertex p of γ at u = 0 with θ_l = θ_r = θ/2 (crimson).
//!
//! `data` rows (panel 0): `normalized_angle` (the normalized angle (2π/θ)∠(δ, γ) at p of
//! Def. 43, from the angle coordinates, against κ_g(p) of eq. 2.5 with β summed from the ambient
//! corner angles of the band's faces at p), `delta_kappa_g` (max |κ_g| of δ over every vertex it
//! passes, against 0: Lemma 40), `annulus_gauss_bonnet` (Σ K over the band's interior vertices +
//! Σ (β/θ)K + Σ κ_g over both boundary parallels, against 2πχ(annulus) = 0: Thm 42),
//! `kappa_g_density` (κ_g(p) over the length ½(|p − p₋| + |p₊ − p|) of γ at p, against the smooth
//! parallel's −sin v/(R + r cos v), the sign for the band below), `ring_total` (Σ κ_g over γ,
//! against the smooth −2π sin v), and `ring_total_fine` (the same on the mesh refined four times).

use std::f64::consts::TAU;

use glam::DVec3;

use geom::geodesics::{
    normalized_angle_between, trace, Direction, FaceCharts, GeodesicTrace, SurfacePoint, TangentVector, TraceEvent,
};
use geom::surfaces::torus;
use geom::Surface;

use super::common::{check, line, marked_panel, panel_size, render_mesh, BACKGROUND, GRID, SHORTEST, STRAIGHTEST};
use polycmc_engine::kind::{in_range, KindError, PointOutput, Rejection};
use polycmc_engine::params;
use polycmc_render::{compose, Image, Polyline, Scene};

params! {
    /// Parameters of Fig. 2.6.
    pub struct CurveCurvature {
        /// Panel width and height in pixels.
        size: u32 = 1000,
        /// Print scale: the figure is drawn at least 1800 · `scale` pixels wide, its panels grown
        /// from `size` as needed.
        scale: f64 = 1.0,
        /// Tube segments n_v of the torus R = 3, r = 1 (3 n_v segments around the axis); a
        /// multiple of 6, so that the parallel v = 60° is a ring of vertices.
        segments: usize = 12,
        /// Length of the straightest geodesic δ.
        length: f64 = 4.0,
    }
}

impl CurveCurvature {
    pub(super) fn validate(&self) -> Result<(), Rejection> {
        panel_size(self.size)?;
        in_range("segments", self.segments, 6..=60)?;
        if !self.segments.is_multiple_of(6) {
            return Err(Rejection::new("segments", "must be a multiple of 6 (the parallel v = 60° is a vertex ring)"));
        }
        if !(self.length > 0.0 && self.length <= 20.0) {
            return Err(Rejection::new("length", "must lie in (0, 20]"));
        }
        Ok(())
    }
}

const R: f64 = 3.0;
const LATITUDE_DEG: f64 = 60.0;

/// Tube angle v ∈ (−π, π] of a point of the torus.
fn tube_angle(x: DVec3) -> f64 {
    x.z.atan2(x.truncate().length() - R)
}

/// The ring of vertices at tube angle v, in the order of increasing azimuth u.
fn ring(surface: &Surface, v: f64) -> Vec<usize> {
    let mut out: Vec<usize> =
        (0..surface.positions.len()).filter(|&i| (tube_angle(surface.positions[i]) - v).abs() < 1e-9).collect();
    let u = |i: &usize| surface.positions[*i].y.atan2(surface.positions[*i].x).rem_euclid(TAU);
    out.sort_by(|a, b| u(a).total_cmp(&u(b)));
    out
}

/// (θ, β) at vertex p from the ambient corner angles: β sums the faces whose centroid lies in the
/// band 0 < v < v₁.
fn band_angles(surface: &Surface, p: usize, v1: f64) -> (f64, f64) {
    let (mut theta, mut beta) = (0.0, 0.0);
    for f in surface.mesh.faces() {
        let Some(i) = f.iter().position(|&w| w == p) else { continue };
        let [a, b, c] = [f[i], f[(i + 1) % 3], f[(i + 2) % 3]].map(|w| surface.positions[w]);
        let angle = (b - a).normalize().dot((c - a).normalize()).clamp(-1.0, 1.0).acos();
        theta += angle;
        let v = tube_angle((a + b + c) / 3.0);
        if v > 0.0 && v < v1 {
            beta += angle;
        }
    }
    (theta, beta)
}

/// κ_g = (2π/θ)(θ/2 − β) (eq. 2.5).
fn kappa(theta: f64, beta: f64) -> f64 {
    TAU / theta * (0.5 * theta - beta)
}

/// max |κ_g| over the vertices a trace passes, β = θ_l from its vertex events (Lemma 40: 0 for a
/// straightest geodesic).
pub(super) fn passed_vertex_kappa(s: &FaceCharts, tr: &GeodesicTrace) -> f64 {
    let mut k: f64 = 0.0;
    for e in &tr.events {
        if let TraceEvent::ThroughVertex { vertex, back_angle, out_angle, .. } = *e {
            let th = s.total_angle(vertex);
            k = k.max(kappa(th, (out_angle - back_angle).rem_euclid(th)).abs());
        }
    }
    k
}

/// Σ κ_g over the parallel at v₁ (domain: the band below) on the torus with `segments`.
fn ring_total(segments: usize) -> Result<f64, KindError> {
    let surface = torus(R, 1.0, 3 * segments, segments)?;
    let v1 = LATITUDE_DEG.to_radians();
    Ok(ring(&surface, v1)
        .iter()
        .map(|&p| {
            let (theta, beta) = band_angles(&surface, p, v1);
            kappa(theta, beta)
        })
        .sum())
}

/// Figure 2.6.
pub(super) fn curve_curvature(p: &CurveCurvature, out: &mut PointOutput) -> Result<Image, KindError> {
    let surface = torus(R, 1.0, 3 * p.segments, p.segments)?;
    let s = FaceCharts::new(&surface)?;
    let v1 = LATITUDE_DEG.to_radians();
    let gamma = ring(&surface, v1);
    let equator = ring(&surface, 0.0);
    let n = gamma.len();
    if n < 3 || equator.len() != n {
        return Err(KindError(format!("the parallels v = 60° and 0 have {n} and {} vertices", equator.len())));
    }
    let (pv, prev, next) = (gamma[0], gamma[n - 1], gamma[1]);
    let half = |from: usize, to: usize| s.fan(from).find(|&h| s.mesh.head(h) == to);
    let (Some(h_back), Some(h_out)) = (half(pv, prev), half(pv, next)) else {
        return Err(KindError("the parallel's neighbours are not joined by edges".into()));
    };
    let theta = s.total_angle(pv);
    let (phi_back, phi_gamma) = (s.halfedge_angle(h_back), s.halfedge_angle(h_out));
    let phi_delta = (phi_back + 0.5 * theta).rem_euclid(theta);
    let (theta_ambient, beta) = band_angles(&surface, pv, v1);
    let kappa_p = kappa(theta_ambient, beta);
    // The band lies counter-clockwise from γ's outgoing direction when β is that sector's angle.
    let ccw = (phi_back - phi_gamma).rem_euclid(theta);
    let side = if (ccw - beta).abs() < 1e-9 { 1.0 } else { -1.0 };
    let angle = side * normalized_angle_between(theta, phi_delta, phi_gamma);
    check(out, 0, "normalized_angle", angle, kappa_p, "Def. 38 = Def. 43: κ_g(p) is the normalized angle ∠(δ, γ)");
    let start = TangentVector { point: SurfacePoint::Vertex(pv), direction: Direction::Vertex { angle: phi_delta } };
    let delta = trace(&s, &start, p.length, &Default::default())?;
    let k_delta = passed_vertex_kappa(&s, &delta);
    check(out, 0, "delta_kappa_g", k_delta, 0.0, "Lemma 40: δ is straightest, κ_g = 0 at every vertex it passes");
    // Thm 42 on the band 0 < v < 60° (an annulus): both parallels with their inner angles.
    let interior: f64 = (0..surface.positions.len())
        .filter(|&i| {
            let v = tube_angle(surface.positions[i]);
            v > 1e-9 && v < v1 - 1e-9
        })
        .map(|i| s.angle_excess(i))
        .sum();
    let mut boundary = 0.0;
    let mut total_gamma = 0.0;
    for &q in &gamma {
        let (th, b) = band_angles(&surface, q, v1);
        boundary += b / th * (TAU - th) + kappa(th, b);
        total_gamma += kappa(th, b);
    }
    for &q in &equator {
        // The band lies above the equator: β sums the faces with 0 < v < v₁ as for γ.
        let (th, b) = band_angles(&surface, q, v1);
        boundary += b / th * (TAU - th) + kappa(th, b);
    }
    check(out, 0, "annulus_gauss_bonnet", interior + boundary, 0.0, "Thm 42 on the band, an annulus: 2πχ = 0");
    let x = |i: usize| surface.positions[i];
    let ell = 0.5 * (x(pv).distance(x(prev)) + x(next).distance(x(pv)));
    let smooth = -v1.sin() / (R + v1.cos());
    check(out, 0, "kappa_g_density", kappa_p / ell, smooth, "smooth parallel: κ_g = −sin v/(R + r cos v)");
    check(out, 0, "ring_total", total_gamma, -TAU * v1.sin(), "smooth parallel: ∮κ_g ds = −2π sin v");
    check(out, 0, "ring_total_fine", ring_total(4 * p.segments)?, -TAU * v1.sin(), "the same, mesh refined 4×");

    let mesh = render_mesh(&surface);
    let mut ring_points: Vec<DVec3> = gamma.iter().map(|&i| x(i)).collect();
    ring_points.push(x(gamma[0]));
    let curves = vec![
        Polyline { width: 3.0, ..Polyline::new(ring_points, SHORTEST) },
        Polyline { width: 3.0, ..line(&s, &delta, STRAIGHTEST) },
    ];
    let scene = Scene::new(&mesh).wireframe(GRID).curves(&curves);
    let focus: Vec<DVec3> = surface.positions.iter().copied().filter(|q| q.distance(x(pv)) < 2.2).collect();
    let label = format!("p: κ_{{g}} = {kappa_p:.4}");
    let marks = [(x(pv), label.as_str())];
    let close = marked_panel(
        p.size,
        &scene,
        &focus,
        (-20.0, 60.0),
        format!("at p: θ = {theta:.4}, β = {beta:.4}, κ_{{g}}(γ) = {kappa_p:.4}, κ_{{g}}(δ) = 0"),
        &marks,
    );
    let whole: Vec<DVec3> = surface.positions.clone();
    let far = marked_panel(
        p.size,
        &scene,
        &whole,
        (-30.0, 50.0),
        format!("Σ_{{γ}} κ_{{g}} = {total_gamma:.4}, smooth −2π sin 60° = {:.4}", -TAU * v1.sin()),
        &[(x(pv), "p")],
    );
    let title = "Figure 2.6: κ_{g} of γ (blue, the parallel v = 60°) is the normalized angle to the straightest \
                 geodesic δ (crimson)";
    Ok(compose(&[close, far], 2, Some(title), None, BACKGROUND))
}
