//! Figure 2.9: geodesic integrators (thesis §2.4) on the icosphere, with a row of the `data`
//! table for every number the picture shows:
//!
//! - 2.9: the geodesic Euler method (Alg. 48, step h) and the geodesic Runge–Kutta method
//!   (Alg. 49, step 4h) on the rotation field Z × x of an icosphere from latitude 30°, over one
//!   revolution, beside the smooth flow line (thin), seen from the front and the back, with a
//!   log-scale plot of each point's distance from the flow line against t/h and a key. Drawn
//!   are the straightest step segments δ(h, y_i, v_i) themselves (their ends are the
//!   integrators' points, checked to 1e-12); the data are the end-point errors at h and h/2, the
//!   observed orders, and the final distances from the flow line, Euler's against geodesic Euler
//!   on the smooth sphere.

use std::f64::consts::TAU;

use glam::{DVec2, DVec3};

use geom::geodesics::{
    geodesic_euler, geodesic_runge_kutta, geodesic_runge_kutta_velocity, straightest_geodesic, Direction, FaceCharts,
    GeodesicTrace, IntegratorStep, ProjectedField, SurfacePoint, TangentField, TangentVector,
};
use geom::surfaces::icosphere;

use super::common::{check, panel, panel_size, render_mesh, BACKGROUND, FLOW, GRID, SHORTEST, STRAIGHTEST};
use super::diagrams::{category_key, Diagram};
use polycmc_engine::kind::{in_range, KindError, PointOutput, Rejection};
use polycmc_engine::params;
use polycmc_render::{compose, Image, Panel, Polyline, Scene};

params! {
    /// Parameters of Fig. 2.9.
    pub struct Integrators {
        /// Panel width and height in pixels.
        size: u32 = 920,
        /// Print scale: the figure is drawn at least 1800 · `scale` pixels wide, its panels grown
        /// from `size` as needed.
        scale: f64 = 1.0,
        /// Geodesic Euler steps per revolution; Runge–Kutta takes a quarter of them.
        steps: usize = 16,
        /// Subdivision level of the icosphere.
        sphere_level: usize = 3,
    }
}

impl Integrators {
    pub(super) fn validate(&self) -> Result<(), Rejection> {
        panel_size(self.size)?;
        in_range("steps", self.steps, 8..=4096)?;
        if !self.steps.is_multiple_of(4) {
            return Err(Rejection::new("steps", "must be a multiple of 4 (Runge–Kutta takes steps/4 of 4h)"));
        }
        in_range("sphere_level", self.sphere_level, 1..=6)
    }
}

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
pub(super) fn euler_and_runge_kutta(p: &Integrators, out: &mut PointOutput) -> Result<Image, KindError> {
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

    // Distance of each integrator point (projected to the sphere) from the smooth flow line, the
    // latitude circle through the start: |asin ẑ − asin ẑ₀| on the unit sphere.
    let circle = |ys: &[IntegratorStep]| -> Vec<f64> {
        ys.iter().map(|y| (y.ambient(&s).normalize().z.asin() - start.z.asin()).abs()).collect()
    };
    let (euler_dist, rk_dist) = (circle(&euler), circle(&rk));
    let smooth = smooth_euler_circle_distance(start.z.asin(), h, n);
    // Level 3: the faces lie up to 1 − cos(edge/2) ≈ 4e-3 inside the sphere and their normals
    // are 4° off the radial ones, so the polyhedral Euler walk departs from the smooth one.
    check(
        out,
        0,
        "euler_circle_distance",
        euler_dist[n],
        smooth,
        "geodesic Euler on the smooth sphere: sin φ_{k+1} = sin φ_k cos(h cos φ_k)",
    );
    check(out, 1, "rk4_circle_distance", rk_dist[n / 4], 0.0, "the smooth flow line (latitude circle of y_0)");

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
    let flow_lat = start.z.asin();
    let flow: Vec<DVec3> = (0..256)
        .map(|k| {
            let t = TAU * k as f64 / 256.0;
            DVec3::new(flow_lat.cos() * t.cos(), flow_lat.cos() * t.sin(), flow_lat.sin())
        })
        .collect();
    let curves = [
        Polyline { width: 1.0, closed: true, ..Polyline::new(flow, FLOW) },
        Polyline { width: 3.0, ..Polyline::new(euler_line, EULER) },
        Polyline { width: 3.0, ..Polyline::new(rk_line, RUNGE_KUTTA) },
    ];
    let mesh = render_mesh(&surface);
    let scene = Scene::new(&mesh).wireframe(GRID).curves(&curves);
    let euler_t: Vec<f64> = (0..=n).map(|k| k as f64).collect();
    let rk_t: Vec<f64> = (0..=n / 4).map(|k| 4.0 * k as f64).collect();
    let plot = error_plot(n, &[(&euler_t, &euler_dist, EULER), (&rk_t, &rk_dist, RUNGE_KUTTA)]);
    let panels = [
        panel(p.size, &scene, &mesh.positions, (-30.0, 35.0), format!("the front, h = 2\\pi/{n}")),
        panel(p.size, &scene, &mesh.positions, (150.0, 30.0), "the back".into()),
        Panel { image: plot.top_view(p.size, &[]), caption: "distance from the flow line vs t/h".into() },
        category_key(
            &[
                (EULER, "geodesic Euler, step h"),
                (RUNGE_KUTTA, "geodesic Runge–Kutta, step 4h"),
                (FLOW, "smooth flow line"),
            ],
            p.size,
        ),
    ];
    Ok(compose(&panels, 2, Some("Figure 2.9: geodesic Euler vs Runge–Kutta"), None, BACKGROUND))
}

/// Euler's curve colour (blue) and Runge–Kutta's (crimson).
const EULER: [f32; 3] = SHORTEST;
const RUNGE_KUTTA: [f32; 3] = STRAIGHTEST;

/// The distance from the start circle (latitude φ₀) after `n` geodesic Euler steps of `h` on
/// the smooth unit sphere for the rotation field Z × x: a step leaves latitude φ eastward along
/// a great circle of length h cos φ, and sin φ' = sin φ cos(h cos φ) on it.
fn smooth_euler_circle_distance(lat0: f64, h: f64, n: usize) -> f64 {
    let lat = (0..n).fold(lat0, |lat, _| (lat.sin() * (h * lat.cos()).cos()).asin());
    (lat - lat0).abs()
}

/// A log-scale plot of the distances `d` against the times `t` (in units of h, 0 ..= n) of
/// each curve, in its colour, with decade ticks; points at distance 0 (the start) are left out.
fn error_plot(n: usize, curves: &[(&[f64], &[f64], [f32; 3])]) -> Diagram {
    const INK: [f32; 3] = [0.08, 0.08, 0.08];
    let positive = || curves.iter().flat_map(|c| c.1.iter().copied()).filter(|d| *d > 1e-12);
    let lo = positive().fold(f64::INFINITY, f64::min).log10().floor().max(-12.0);
    let hi = positive().fold(1e-12, f64::max).log10().ceil().max(lo + 1.0);
    let (w, ht) = (1.0, 0.8);
    let at = |t: f64, d: f64| DVec3::new(w * t / n as f64, ht * (d.log10() - lo) / (hi - lo), 0.0);
    let mut g = Diagram::default();
    g.lines.push((DVec3::ZERO, DVec3::new(w, 0.0, 0.0), INK, 1.0));
    g.lines.push((DVec3::ZERO, DVec3::new(0.0, ht, 0.0), INK, 1.0));
    for e in lo as i64..=hi as i64 {
        let y = ht * (e as f64 - lo) / (hi - lo);
        g.lines.push((DVec3::new(-0.02, y, 0.0), DVec3::new(0.0, y, 0.0), INK, 1.0));
        g.lines.push((DVec3::new(0.0, y, 0.0), DVec3::new(w, y, 0.0), [0.85, 0.85, 0.87], 0.5));
        g.labels.push((DVec3::new(-0.12, y, 0.0), format!("10^{{{}}}", e.to_string().replace('-', "−"))));
    }
    for k in 0..=4 {
        let x = w * k as f64 / 4.0;
        g.lines.push((DVec3::new(x, -0.02, 0.0), DVec3::new(x, 0.0, 0.0), INK, 1.0));
        g.labels.push((DVec3::new(x, -0.075, 0.0), format!("{}", k * n / 4)));
    }
    g.labels.push((DVec3::new(0.5 * w, -0.17, 0.0), "t/h".into()));
    for &(t, d, colour) in curves {
        let pts: Vec<DVec3> = t.iter().zip(d).filter(|(_, d)| **d > 1e-12).map(|(t, d)| at(*t, *d)).collect();
        for q in pts.windows(2) {
            g.lines.push((q[0], q[1], colour, 2.0));
        }
        g.dots.extend(pts.iter().map(|q| (*q, colour)));
    }
    g
}
