//! Figures 2.10 and 2.17: point waves and distance circles (thesis §2.5) on the torus R = 3,
//! r = 1 and the voxel pretzel, with a row of the `data` table for every number a picture shows:
//!
//! - 2.10: a point wave from a vertex of the top circle of the torus R = 3, r = 1 (n tube
//!   segments, 3n axial; fronts every 0.05 up to T = 8, texel 0.08) at the time its front has
//!   folded into swallow's tails. The front σ(T) is drawn as the straightest geodesics of 4096
//!   initial angles traced to T, over one animation frame of the interfering texture layers, with
//!   the front of the smooth torus for comparison. The smooth reference integrates the geodesic
//!   equations of r²dθ² + (R + r cos θ)²dφ² with the Jacobi equation J'' + KJ = 0 (RK4): the
//!   first conjugate point of the top point lies at t = 7.12 near the bottom circle, behind it the
//!   front has two cusps on each side of the mirror plane y = 0. Checked: the discrete front's
//!   folds (reversals of its polyline averaged over ±0.2 rad of initial angle, which removes the
//!   kinks every polyhedral vertex puts into the front) against the smooth cusps by number of
//!   tails, mean azimuth and height, and their first appearance against the smooth first
//!   conjugate time; the first self-hit of the front against the half length n·sin(π/n)·r of the
//!   polygonal meridian (→ πr; the meridian through the source is a straightest geodesic along
//!   edges by the mesh's mirror symmetry in y = 0), at the bottom point z = −r, y = 0.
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

use std::f64::consts::{PI, TAU};

use glam::{DVec2, DVec3};

use geom::geodesics::{FaceCharts, SurfacePoint};
use geom::waves::{build_wave_texture, BranchedTexture, DistanceCircles, TextureAtlas};

use super::common::{
    check, nearest_vertex, options, panel, panel_size, render_mesh, BACKGROUND, SHORTEST, STRAIGHTEST,
};
use crate::named_meshes::NamedSurface;
use crate::wave_textures::{wave_frame_colour, wave_params};
use polycmc_engine::kind::{in_range, KindError, PointOutput, Rejection};
use polycmc_engine::params;
use polycmc_render::{compose, Camera, Canvas, Image, Panel, Polyline, Scene};

params! {
    /// Parameters of Fig. 2.10.
    pub struct TorusWave {
        /// Panel width and height in pixels.
        size: u32 = 920,
        /// Print scale: the figure is drawn at least 1800 · `scale` pixels wide, its panels grown
        /// from `size` as needed.
        scale: f64 = 1.0,
        /// Tube segments n of the torus R = 3, r = 1 (3n axial).
        torus_resolution: usize = 24,
        /// Radius of the last front of the torus wave.
        torus_t_max: f64 = 8.0,
    }
}

impl TorusWave {
    pub(super) fn validate(&self) -> Result<(), Rejection> {
        panel_size(self.size)?;
        in_range("torus_resolution", self.torus_resolution, 6..=96)?;
        if !(self.torus_t_max > 3.5 && self.torus_t_max <= 8.0) {
            return Err(Rejection::new("torus_t_max", "must lie in (3.5, 8]: past the self-hit at πr"));
        }
        Ok(())
    }
}

params! {
    /// Parameters of Fig. 2.17.
    pub struct CircleEvolution {
        /// Panel width and height in pixels.
        size: u32 = 920,
        /// Print scale: the figure is drawn at least 1800 · `scale` pixels wide, its panels grown
        /// from `size` as needed.
        scale: f64 = 1.0,
        /// Squares per unit edge of the pretzel (2.17 takes twice as many).
        pretzel: usize = 2,
        /// Tube segments n of the torus R = 3, r = 1 (3n axial).
        torus_resolution: usize = 24,
    }
}

impl CircleEvolution {
    pub(super) fn validate(&self) -> Result<(), Rejection> {
        panel_size(self.size)?;
        in_range("pretzel", self.pretzel, 1..=8)?;
        in_range("torus_resolution", self.torus_resolution, 6..=96)
    }
}

/// Figure 2.10: the point wave from a vertex of the top circle of the torus R = 3, r = 1 at the
/// time its front has folded into swallow's tails (behind the first conjugate point, near the
/// bottom circle): the front σ(T) drawn over the interfering texture layers, seen from below, and
/// a close-up of one swallow's tail over the stack heights.
pub(super) fn torus_wave(p: &TorusWave, out: &mut PointOutput) -> Result<Image, KindError> {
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

    // The swallow's tails of the smooth torus (cusps of its front at T, by the Jacobi field) and
    // the folds of the discrete front σ(T) (reversals of its smoothed polyline), compared by place.
    let front = exp_front(&s, &wave, t_max)?;
    let smooth = smooth_torus_front(t_max, FRONT_SAMPLES);
    let smooth_cusps: Vec<DVec3> = smooth_cusp_points(&smooth);
    let folds = fold_points(&front);
    let sides =
        |pts: &[DVec3]| [pts.iter().any(|x| x.y > 0.0), pts.iter().any(|x| x.y < 0.0)].iter().filter(|&&b| b).count();
    check(
        out,
        0,
        "tails",
        sides(&folds) as f64,
        sides(&smooth_cusps) as f64,
        "swallow's tails of the smooth front (one on each side of y = 0)",
    );
    let mean = |pts: &[DVec3], f: &dyn Fn(DVec3) -> f64| pts.iter().map(|&x| f(x)).sum::<f64>() / pts.len() as f64;
    let azimuth = |x: DVec3| x.y.atan2(x.x).abs();
    let what = format!("mean |φ| of the smooth front's cusps at t = {t_max}");
    check(out, 0, "tail_azimuth", mean(&folds, &azimuth), mean(&smooth_cusps, &azimuth), &what);
    let what = format!("mean z of the smooth front's cusps at t = {t_max}");
    check(out, 0, "tail_z", mean(&folds, &|x| x.z), mean(&smooth_cusps, &|x| x.z), &what);
    let onset = FOLD_TIMES
        .iter()
        .map(|&t| t.min(t_max))
        .find(|&t| exp_front(&s, &wave, t).is_ok_and(|f| !fold_points(&f).is_empty()));
    check(
        out,
        0,
        "fold_onset",
        onset.unwrap_or(f64::NAN),
        smooth_first_conjugate(t_max, FRONT_SAMPLES),
        "first zero of the Jacobi field on the smooth torus (first conjugate point)",
    );

    let curves = front_polylines(&front, 0.3, STRAIGHTEST, 2.0);
    let smooth_points: Vec<DVec3> = smooth.iter().map(|q| q.0).collect();
    let smooth_curves = front_polylines(&smooth_points, 0.3, SHORTEST, 0.8);
    let heights = tex.stack_heights();
    let frame = tex.wave_frame(0.0, 0.5);
    let opts = options(p.size);
    let draw = |camera: &Camera| {
        let mut c = Canvas::new(camera, &opts);
        c.triangles(&surface.positions, surface.mesh.faces(), |f, b| {
            filtered_wave_colour(&s, &tex, &heights, &frame, f, b)
        });
        for curve in smooth_curves.iter().chain(&curves) {
            for w in curve.points.windows(2) {
                c.segment(w[0], w[1], curve.colour, curve.width, 2e-3);
            }
        }
        c.finish()
    };
    // Straight from below (the camera under the surface looking up) and close under the tail at
    // y > 0, the torus' outward direction up in the picture.
    let below = Camera::orbit(&surface.positions, 0.0, -90.0, 3.2, 40.0);
    let tail: Vec<DVec3> = smooth_cusps.iter().copied().filter(|x| x.y > 0.0).collect();
    let centre = tail.iter().sum::<DVec3>() / tail.len().max(1) as f64;
    let outward = DVec3::new(centre.x, centre.y, 0.0).normalize_or(DVec3::X);
    let zoom = Camera { eye: centre - 2.8 * DVec3::Z, target: centre, up: outward, fov_deg: 40.0 };
    let panels = [
        Panel { image: draw(&below), caption: format!("from below: σ(t) at t = {t_max} over the interfering layers") },
        Panel { image: draw(&zoom), caption: "a swallow's tail: polyhedral (crimson), smooth torus (blue)".into() },
    ];
    Ok(compose(&panels, 2, Some("Figure 2.10: point wave on the torus"), None, BACKGROUND))
}

/// [`wave_frame_colour`] box-filtered over the texel: the mean of the frame over the 3 × 3 chart
/// points ±δ/2 around the fragment's (a texel's footprint; sheets whose paths missed single texels
/// would otherwise speckle the picture), grey where fewer than half of them are covered.
fn filtered_wave_colour(
    s: &FaceCharts,
    tex: &BranchedTexture,
    heights: &[u32],
    frame: &[f32],
    f: usize,
    b: [f64; 3],
) -> [f32; 3] {
    let p = s.chart_point(f, b);
    let d = 0.5 * tex.atlas.delta;
    let (mut sum, mut covered) = (0.0f64, 0);
    for i in -1..=1 {
        for j in -1..=1 {
            let k = tex.atlas.texel(f, p + DVec2::new(i as f64 * d, j as f64 * d));
            if heights[k] > 0 {
                sum += frame[k] as f64;
                covered += 1;
            }
        }
    }
    if covered < 5 {
        return wave_frame_colour(s, tex, heights, frame, f, b).map(|_| 0.8);
    }
    polycmc_render::diverging(0.5 + sum / covered as f64 / 6.0)
}

/// Initial angles sampled on a front.
const FRONT_SAMPLES: usize = 4096;

/// Half width, in samples, of the moving average over initial angles that smooths the discrete
/// front before its folds are sought: ±2π·128/4096 = ±0.2 rad. Each vertex of the polyhedral torus
/// is a conjugate point of the geodesics passing close to it (thesis §2.5.2), which kinks the
/// front on the scale of one edge; averaging over 0.4 rad of initial angle (at T = 8 about 1.5
/// edge lengths along the front away from the focus) leaves the global fold of the smooth torus.
const FOLD_WINDOW: usize = 128;

/// Times at which the discrete front is searched for its first fold.
const FOLD_TIMES: [f64; 7] = [6.5, 6.75, 7.0, 7.25, 7.5, 7.75, 8.0];

/// The discrete front σ(t): the particles at initial angles 2πk/N traced from the source to time
/// t (the straightest geodesics of eq. 2.19).
fn exp_front(s: &FaceCharts, wave: &DistanceCircles, t: f64) -> Result<Vec<DVec3>, KindError> {
    (0..FRONT_SAMPLES).map(|k| Ok(wave.retrace(s, 0, TAU * k as f64 / FRONT_SAMPLES as f64, t)?.x)).collect()
}

/// The folds of a discrete front: the points of its moving average over ±[`FOLD_WINDOW`]
/// samples where the polyline reverses (consecutive chords at an obtuse angle), i.e. cusps.
fn fold_points(front: &[DVec3]) -> Vec<DVec3> {
    let n = front.len();
    let w = FOLD_WINDOW;
    let mut sum: DVec3 = (0..=2 * w).map(|i| front[(n + i - w) % n]).sum();
    let mut smooth = Vec::with_capacity(n);
    for k in 0..n {
        smooth.push(sum / (2 * w + 1) as f64);
        sum += front[(k + w + 1) % n] - front[(k + n - w) % n];
    }
    (0..n)
        .filter(|&k| (smooth[(k + 1) % n] - smooth[k]).dot(smooth[(k + 2) % n] - smooth[(k + 1) % n]) < 0.0)
        .map(|k| smooth[(k + 1) % n])
        .collect()
}

/// The cusps of the smooth front: points where the Jacobi field changes sign between
/// neighbouring initial angles.
fn smooth_cusp_points(front: &[(DVec3, f64)]) -> Vec<DVec3> {
    let n = front.len();
    (0..n).filter(|&k| (front[k].1 > 0.0) != (front[(k + 1) % n].1 > 0.0)).map(|k| front[k].0).collect()
}

/// The front of the point wave from the top point (θ = π/2, φ = 0) of the smooth torus
/// x = ((R + r cos θ) cos φ, (R + r cos θ) sin φ, r sin θ), R = 3, r = 1, at time t, for N initial
/// angles α (θ'(0) = cos α, (R + r cos θ) φ'(0) = sin α): points and the Jacobi field J(t, α) of the
/// geodesic variation in α (J'' + K J = 0, J(0) = 0, J'(0) = 1, K = cos θ/(r(R + r cos θ))).
/// Geodesic equations of the metric r²dθ² + ρ²dφ², ρ = R + r cos θ: θ'' = −ρ sin θ φ'²/r,
/// φ'' = 2 r sin θ θ'φ'/ρ. RK4 with step 0.005 (error O(h⁴) ~ 1e-9 over t ≤ 8).
fn smooth_torus_front(t: f64, count: usize) -> Vec<(DVec3, f64)> {
    (0..count)
        .map(|k| {
            let y = smooth_geodesic(TAU * k as f64 / count as f64, t, |_| {});
            (torus_point(y[0], y[1]), y[4])
        })
        .collect()
}

/// First time over all initial angles at which J changes sign on the smooth torus (linear
/// interpolation between RK4 steps), up to `t_max`.
fn smooth_first_conjugate(t_max: f64, count: usize) -> f64 {
    let mut first = f64::INFINITY;
    for k in 0..count {
        let mut prev = (0.0, 0.0);
        let mut found = f64::INFINITY;
        smooth_geodesic(TAU * k as f64 / count as f64, t_max, |(t, j)| {
            if found.is_infinite() && t > 0.0 && prev.1 > 0.0 && j <= 0.0 {
                found = prev.0 + (t - prev.0) * prev.1 / (prev.1 - j);
            }
            prev = (t, j);
        });
        first = first.min(found);
    }
    first
}

const TORUS_R: f64 = 3.0;

fn torus_point(th: f64, ph: f64) -> DVec3 {
    let rho = TORUS_R + th.cos();
    DVec3::new(rho * ph.cos(), rho * ph.sin(), th.sin())
}

/// The state (θ, φ, θ', φ', J, J') of the unit-speed geodesic of initial angle α after time t
/// (see [`smooth_torus_front`]); `each` sees (time, J) after every step.
fn smooth_geodesic(alpha: f64, t: f64, mut each: impl FnMut((f64, f64))) -> [f64; 6] {
    let rhs = |y: [f64; 6]| {
        let rho = TORUS_R + y[0].cos();
        let (s, c) = y[0].sin_cos();
        [y[2], y[3], -rho * s * y[3] * y[3], 2.0 * s * y[2] * y[3] / rho, y[5], -c / rho * y[4]]
    };
    let add = |a: [f64; 6], b: [f64; 6], h: f64| std::array::from_fn::<f64, 6, _>(|i| a[i] + h * b[i]);
    let mut y = [PI / 2.0, 0.0, alpha.cos(), alpha.sin() / TORUS_R, 0.0, 1.0];
    let steps = (t / 0.005).ceil() as usize;
    let h = t / steps as f64;
    for i in 0..steps {
        let k1 = rhs(y);
        let k2 = rhs(add(y, k1, 0.5 * h));
        let k3 = rhs(add(y, k2, 0.5 * h));
        let k4 = rhs(add(y, k3, h));
        y = std::array::from_fn(|m| y[m] + h / 6.0 * (k1[m] + 2.0 * k2[m] + 2.0 * k3[m] + k4[m]));
        each(((i + 1) as f64 * h, y[4]));
    }
    y
}

/// The front as polylines, split where neighbours are farther apart than `gap` (geodesics that
/// passed a vertex on different sides).
fn front_polylines(front: &[DVec3], gap: f64, colour: [f32; 3], width: f64) -> Vec<Polyline> {
    let mut curves = Vec::new();
    let mut piece = Vec::new();
    for k in 0..=front.len() {
        let x = front[k % front.len()];
        if piece.last().is_some_and(|&l: &DVec3| l.distance(x) > gap) {
            curves.push(Polyline { width, ..Polyline::new(std::mem::take(&mut piece), colour) });
        }
        piece.push(x);
    }
    curves.push(Polyline { width, ..Polyline::new(piece, colour) });
    curves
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
pub(super) fn circle_evolution(p: &CircleEvolution, out: &mut PointOutput) -> Result<Image, KindError> {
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
        panel(p.size, &Scene::new(&mp).curves(&pc), &mp.positions, (-60.0, 50.0), "pretzel, Δt = 0.2".into()),
        panel(p.size, &Scene::new(&mt).curves(&tc), &mt.positions, (-60.0, 45.0), "torus, Δt = 0.2".into()),
    ];
    Ok(compose(&panels, 2, Some("Figure 2.17: distance circles"), None, BACKGROUND))
}
