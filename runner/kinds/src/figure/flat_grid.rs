//! Figures 2.1 and 2.15: distance circles from the centre vertex of the flat ll_ur grid on
//! [−1, 1]² (thesis §2.2, §2.5.2), with a row of the `data` table for every number a picture shows:
//!
//! - 2.1: combinatorial distance circles (Dijkstra in the edge graph) beside the geodesic flow
//!   δ_t(φ) = γ_φ(t) (eq. 2.18) of straightest geodesics from the centre of the flat ll_ur grid.
//!   Checked: Dijkstra against the closed form of the grid's edge metric, its anisotropy (√2 on
//!   the anti-diagonal, 1 on the axes), the geodesic circles' radius (exact: straight lines on a
//!   flat surface, Lemma 37.1) and perimeter (the inscribed regular N-gon).
//! - 2.15: distance circles σ(t_j), t_j = 0.1 j ≤ 0.8, from the centre of the flat grid of 2.1
//!   with the direction of movement v_{i,j} of every particle drawn as an arrow (right), and one
//!   step t → t + Δt of eq. 2.19 (left): the segments of length Δt from each particle of σ(t)
//!   along v to σ(t + Δt). Checked (exact on a flat surface, Lemma 37.1: straightest geodesics
//!   are straight lines): every particle at distance t_j from the source, every direction radial.

use std::f64::consts::{PI, SQRT_2, TAU};

use glam::DVec3;

use geom::geodesics::{
    chart_to_ambient, edge_graph_distances, straightest_geodesic, FaceCharts, SurfacePoint, TangentVector,
};
use geom::mesh::VertexId;
use geom::surfaces::{rectangle_grid, DiagonalPattern};
use geom::waves::DistanceCircles;
use geom::Surface;

use super::common::{
    check, even_grid, line, panel, panel_size, render_mesh, Grid, BACKGROUND, FLOW, GRID, SHORTEST, STRAIGHTEST,
};
use crate::wave_textures::wave_params;
use polycmc_engine::kind::{in_range, KindError, PointOutput, Rejection};
use polycmc_engine::params;
use polycmc_render::{compose, Arrows, ColourMap, Image, Mesh, Polyline, ScalarField, Scene, Values};

params! {
    /// Parameters of Fig. 2.1.
    pub struct FlatGridCircles {
        /// Panel width and height in pixels.
        size: u32 = 920,
        /// Print scale: the figure is drawn at least 1800 · `scale` pixels wide, its panels grown
        /// from `size` as needed.
        scale: f64 = 1.0,
        /// Squares per side of the flat grid (2.1, 2.15) and of [−1, 1]² (7.2); rings of the
        /// annulus and the unit disk (7.3, 7.6). Even: the source of 2.1 and 2.15 is the centre vertex.
        grid: usize = 16,
        /// Distance circles drawn.
        circles: usize = 5,
        /// Straightest geodesics per geodesic circle.
        rays: usize = 96,
    }
}

impl FlatGridCircles {
    pub(super) fn validate(&self) -> Result<(), Rejection> {
        panel_size(self.size)?;
        even_grid(self.grid)?;
        in_range("circles", self.circles, 1..=50)?;
        in_range("rays", self.rays, 8..=4096)
    }
}

/// The flat n × n ll_ur grid on [−1, 1]², its charts and its centre vertex.
fn flat_grid(n: usize) -> Result<(Surface, FaceCharts, VertexId), KindError> {
    let surface = rectangle_grid(2.0, 2.0, n, n, DiagonalPattern::LowerLeftUpperRight)?;
    let s = FaceCharts::new(&surface)?;
    Ok((surface, s, (n / 2) * (n + 1) + n / 2))
}

/// Figure 2.1: Dijkstra circles (left) and straightest-geodesic circles (right) on the flat grid.
pub(super) fn distance_circles(p: &FlatGridCircles, out: &mut PointOutput) -> Result<Image, KindError> {
    let (n, side) = (p.grid, 2.0);
    let (surface, s, c) = flat_grid(n)?;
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
            p.size,
            &Scene::new(&mesh).scalar(&fd).wireframe(GRID).curves(&combinatorial),
            &mesh.positions,
            top,
            "Dijkstra (edge graph)".into(),
        ),
        panel(
            p.size,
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

// ── Figure 2.15 ──

/// Figure 2.15: distance circles with their directions of movement on the flat grid, and one
/// step of eq. 2.19.
pub(super) fn circles_with_directions(p: &Grid, out: &mut PointOutput) -> Result<Image, KindError> {
    let (surface, s, c) = flat_grid(p.grid)?;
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
        panel(p.size, &Scene::new(&mesh).wireframe(GRID).curves(&left), &near, top, "σ(t) → σ(t + Δt)".into()),
        panel(
            p.size,
            &Scene::new(&mesh).wireframe(GRID).curves(&fronts).arrows(&arr),
            &near,
            top,
            "σ(t_j) and v".into(),
        ),
    ];
    Ok(compose(&panels, 2, Some("Figure 2.15: distance circles"), None, BACKGROUND))
}
