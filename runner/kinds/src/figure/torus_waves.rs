//! Figures 2.10 and 2.17: point waves and distance circles (thesis §2.5) on the torus R = 3,
//! r = 1 and the voxel pretzel, with a row of the `data` table for every number a picture shows:
//!
//! - 2.10: a point wave from a vertex of the top circle of the torus R = 3, r = 1 (n tube
//!   segments, 3n axial; fronts every 0.05 up to T = 4, texel 0.08), drawn from below as one
//!   animation frame of the interfering sheets and as stack heights. Checked: the first self-hit
//!   of the front against the half length n·sin(π/n)·r of the polygonal meridian (→ πr; the
//!   meridian through the source is a straightest geodesic along edges by the mesh's mirror
//!   symmetry in y = 0), at the bottom point z = −r, y = 0 where the halves over the outside and
//!   the inside of the tube meet. Behind it the bottom circle is covered by two layers. Not
//!   reproduced: the swallow's tail itself — up to T = 4 the wave reports no conjugate point (the
//!   fold of the thesis' picture lies further on) and there is no closed-form reference for it.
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

use glam::DVec3;

use geom::geodesics::{FaceCharts, SurfacePoint};
use geom::waves::{build_wave_texture, DistanceCircles, TextureAtlas};

use super::common::{
    check, nearest_vertex, panel, panel_size, render_mesh, wave_panels, BACKGROUND, SHORTEST, STRAIGHTEST,
};
use crate::named_meshes::NamedSurface;
use crate::wave_textures::wave_params;
use polycmc_engine::kind::{in_range, KindError, PointOutput, Rejection};
use polycmc_engine::params;
use polycmc_render::{compose, Camera, Image, Polyline, Scene};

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
        torus_t_max: f64 = 4.0,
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

/// Figure 2.10: the point wave from a vertex of the top circle of the torus R = 3, r = 1: the
/// two halves of the front running over the outside and the inside of the tube meet on the
/// bottom circle, and the front folds in swallow's tails; drawn as interfering texture layers
/// (one animation frame) and as stack heights.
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
    let camera = Camera::orbit(&surface.positions, 20.0, -45.0, 3.2, 40.0);
    let captions = ["interfering layers", "from below: blue 1, orange 2 layers"];
    let panels = wave_panels(p.size, &surface, &s, &tex, 0.5, &camera, captions);
    Ok(compose(&panels, 2, Some("Figure 2.10: point wave on the torus"), None, BACKGROUND))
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
