//! `wave_textures`: point waves on polyhedral surfaces as discrete distance circles and branched
//! texture maps (thesis §2.5, Figs. 2.10, 2.11/2.14, 2.13, 2.17): per-front statistics, the
//! injectivity radius (first self-hit) and the first conjugate point of the source, the
//! stack-height atlas (EXR + PNG), animation frames w = Σ_sheets cos(2π(t̄ − τ)/λ) (EXR + PNG),
//! and rendered views of the textured surface.

use std::f64::consts::{PI, TAU};
use std::time::Instant;

use geom::geodesics::{FaceCharts, SurfacePoint};
use geom::waves::build_wave_texture;
use geom::waves::{BranchedTexture, DistanceCircles, TextureAtlas, WaveParams};
use glam::DVec3;

use crate::named_meshes::NamedSurface;
use polycmc_engine::kind::{Artefact, ExperimentKind, KindError, PointContext, PointOutput, Rejection, Row, TableDoc};
use polycmc_engine::{choice, params};

choice! {
    /// Where the source of the wave sits.
    pub enum SourceOn {
        /// The interior mesh vertex nearest the source point.
        Vertex = "vertex",
        /// The centroid of the face nearest the source point.
        Face = "face",
    }
}
use polycmc_render::{self as render, Camera, RenderOptions, Shading};

params! {
    /// Parameters of the `wave_textures` kind.
    pub struct WaveTexturesParams {
        /// Surface: a named surface (see the table at the end of `polycmc list`).
        surface: NamedSurface = NamedSurface::Cube,
        /// Resolution n of the named surface (its sizes as functions of n: `polycmc list`).
        resolution: usize = 8,
        /// Source: the mesh vertex (source_on = "vertex") or face (source_on = "face", its
        /// centroid) nearest to (source_x, source_y, source_z).
        source_on: SourceOn = SourceOn::Vertex,
        /// Source point x.
        source_x: f64 = 0.0,
        /// Source point y.
        source_y: f64 = 0.0,
        /// Source point z.
        source_z: f64 = 1.0,
        /// Time step Δt between fronts.
        dt: f64 = 0.05,
        /// Final time (steps = ⌈t_max/Δt⌉).
        t_max: f64 = 2.8,
        /// Initial number of particles.
        initial_particles: usize = 32,
        /// Largest distance between neighbouring particles (0: half a texel, as the texture needs).
        spacing: f64 = 0.0,
        /// Vertex curvature K above which the front branches at a straddled vertex (§2.5.2).
        branch_curvature: f64 = 0.5,
        /// Self-hit distance (0: 2Δt).
        hit_distance: f64 = 0.0,
        /// Base texel size δ (world units).
        texel: f64 = 0.025,
        /// Atlas width in texels.
        atlas_width: u32 = 1024,
        /// Number of animation frames (phases τ = k λ / frames).
        frames: usize = 4,
        /// Wave length λ of the animation.
        wavelength: f64 = 0.25,
        /// Rendered image size in pixels (square); 0 disables rendering.
        image_size: u32 = 512,
        /// Camera azimuth around the z-axis in degrees.
        view_azimuth_deg: f64 = 35.0,
        /// Camera elevation in degrees.
        view_elevation_deg: f64 = 30.0,
        /// Camera distance in units of the bounding-sphere radius.
        view_distance: f64 = 3.2,
        /// Vertical field of view in degrees.
        fov_deg: f64 = 40.0,
    }
}

/// The wave_textures kind.
pub struct WaveTextures;

impl ExperimentKind for WaveTextures {
    type Params = WaveTexturesParams;
    const NAME: &'static str = "wave_textures";
    const DOC: &'static str = "Point waves (thesis §2.5): discrete distance circles with exact refinement and \
        branching at vertices, front statistics, injectivity radius and first conjugate point; branched texture map \
        (stacks of (α, t) texels over an isometric atlas of texel size δ), animation frames and rendered views \
        (Figs. 2.10, 2.11/2.14, 2.13, 2.17)";
    fn tables() -> Vec<TableDoc> {
        vec![
            TableDoc::new(
                "fronts",
                &[
                    ("front", "", "front number"),
                    ("t", "length", "geodesic distance of the front from the source"),
                    ("particles", "", "particles on the front"),
                    ("length", "length", "front length"),
                    ("reference_length", "length", "smooth length (2πt, 2πR sin(t/R)); NaN where unknown"),
                    ("branch_events", "", "branchings so far"),
                    ("broken_links", "", "broken neighbour links"),
                    ("min_stretch", "", "smallest front stretch (sign change: conjugate point)"),
                ],
            ),
            TableDoc::new(
                "source",
                &[
                    ("source_kind", "", "vertex or face"),
                    ("source_id", "", "index of the source vertex or face"),
                    ("source_px", "length", "source position"),
                    ("source_py", "length", "source position"),
                    ("source_pz", "length", "source position"),
                    ("fronts", "", "fronts traced"),
                    ("max_particles", "", "most particles on one front"),
                    ("branch_events", "", "branchings behind cone points"),
                    ("first_branch_time", "length", "distance of the first branching"),
                    ("injectivity_radius", "length", "distance of the first self-hit of the front"),
                    ("self_hit_x", "length", "position of the first self-hit"),
                    ("self_hit_y", "length", "position of the first self-hit"),
                    ("self_hit_z", "length", "position of the first self-hit"),
                    ("first_conjugate", "length", "distance of the first conjugate point"),
                    ("atlas_width", "texel", "texture atlas width"),
                    ("atlas_height", "texel", "texture atlas height"),
                    ("base_texels", "", "texels of the surface in the atlas"),
                    ("area_h0", "length²", "area covered by no sheet"),
                    ("area_h1", "length²", "area covered by one sheet"),
                    ("area_h2", "length²", "area covered by two sheets"),
                    ("area_h3", "length²", "area covered by three sheets"),
                    ("area_h4_or_more", "length²", "area covered by four or more sheets"),
                    ("max_height", "", "most sheets over one texel"),
                    (
                        "wedge_area_cube",
                        "length²",
                        "π(T − √2)²: three-sheet area behind the cube corners (§2.5.3); NaN otherwise",
                    ),
                    ("seconds", "s", "wall time of the point"),
                ],
            ),
        ]
    }

    fn validate(p: &WaveTexturesParams) -> Result<(), Rejection> {
        p.surface.check(p.resolution)?;
        for (k, v) in [("source_x", p.source_x), ("source_y", p.source_y), ("source_z", p.source_z)] {
            if !v.is_finite() {
                return Err(Rejection::new(k, "must be finite"));
            }
        }
        let positive = [("dt", p.dt), ("t_max", p.t_max), ("texel", p.texel), ("wavelength", p.wavelength)];
        for (k, v) in positive {
            if !(v.is_finite() && v > 0.0) {
                return Err(Rejection::new(k, "must be a finite number > 0"));
            }
        }
        if p.t_max / p.dt > 100_000.0 {
            return Err(Rejection::new("dt", "more than 10⁵ steps"));
        }
        if !(p.spacing >= 0.0 && p.hit_distance >= 0.0) {
            return Err(Rejection::new("spacing", "spacing and hit_distance must be ≥ 0"));
        }
        if p.initial_particles < 3 {
            return Err(Rejection::new("initial_particles", "must be at least 3"));
        }
        if !(64..=16384).contains(&p.atlas_width) {
            return Err(Rejection::new("atlas_width", "must be in 64..=16384"));
        }
        if p.image_size > 4096 {
            return Err(Rejection::new("image_size", "must be at most 4096"));
        }
        if !(p.view_distance > 1.0 && p.fov_deg > 1.0 && p.fov_deg < 170.0) {
            return Err(Rejection::new("view_distance", "view_distance must be > 1 and fov_deg in (1, 170)"));
        }
        Ok(())
    }

    fn run(p: &WaveTexturesParams, _ctx: &PointContext) -> Result<PointOutput, KindError> {
        let surface = p.surface.build(p.resolution)?;
        let s = FaceCharts::new(&surface)?;
        let source = locate_source(&s, p);
        let spacing = if p.spacing > 0.0 { p.spacing } else { 0.5 * p.texel };
        let hit = if p.hit_distance > 0.0 { p.hit_distance } else { 2.0 * p.dt };
        let params = wave_params(p.dt, p.t_max, p.initial_particles, spacing, p.branch_curvature, hit);
        let clock = Instant::now();
        let mut wave = DistanceCircles::new(&s, source, params)?;
        let atlas = TextureAtlas::new(&s, p.texel, p.atlas_width)?;
        let tex = build_wave_texture(&s, &mut wave, atlas)?;
        let seconds = clock.elapsed().as_secs_f64();

        let mut out = PointOutput::default();
        front_rows(p, &wave, &mut out);
        source_row(p, &s, source, &wave, &tex, seconds, &mut out);
        atlas_artefacts(p, &tex, &mut out);
        if p.image_size > 0 {
            render_views(p, &surface, &s, &tex, &mut out);
        }
        Ok(out)
    }

    /// Particles: the front holds up to P = max(initial_particles, L / spacing) particles, L ≤
    /// 2π·t_max·4 the longest front (a circle of radius t_max, with room for the folds of branched
    /// fronts), capped at geom's 2·10⁶ only once refinement starts. Fitted to three measured runs
    /// (one thread, CPU time and VmHWM; see the test below): the traced fronts keep ~30 bytes and
    /// cost ~400 ns per particle and step; inserting the R = min(L / spacing, 2·10⁶) refined
    /// particles one by one into the front vector moves ~R²/2 words (4.8 ns per R²); the atlas
    /// costs 80 ns per texel and frame and holds two f32 RGBA images of atlas_width²; plus the
    /// mesh and the rendered views.
    fn estimate(p: &WaveTexturesParams) -> polycmc_engine::kind::Estimate {
        let faces = p.surface.size(p.resolution).1 as f64;
        let spacing = if p.spacing > 0.0 { p.spacing } else { 0.5 * p.texel };
        let steps = (p.t_max / p.dt).ceil();
        let refined = (8.0 * std::f64::consts::PI * p.t_max / spacing).min(2e6);
        let particles = (p.initial_particles as f64).max(refined);
        let texels = (p.atlas_width as f64).powi(2);
        let fronts = 30.0 * particles * steps;
        let bytes = crate::estimates::mesh(faces) + fronts + 32.0 * texels + 64.0 * (p.image_size as f64).powi(2);
        let work = 6e7
            + 2000.0 * faces
            + 400.0 * particles * steps
            + 4.8 * refined * refined
            + 80.0 * texels * (1.0 + p.frames as f64);
        let mut drivers = vec!["initial_particles"];
        if refined > p.initial_particles as f64 {
            drivers = vec!["spacing"];
        }
        if crate::estimates::mesh(faces) > fronts {
            drivers.insert(0, "resolution");
        }
        polycmc_engine::kind::Estimate { bytes, work, drivers }
    }
}

/// The wave's parameters: fronts every `dt` up to `t_max`, particles at most `spacing` apart
/// (and at least a fifth of it), branching at vertices with K > `branch_curvature`.
pub(crate) fn wave_params(
    dt: f64,
    t_max: f64,
    initial_particles: usize,
    spacing: f64,
    branch_curvature: f64,
    hit_distance: f64,
) -> WaveParams {
    WaveParams {
        dt,
        steps: (t_max / dt).ceil() as usize,
        initial_particles,
        max_spacing: spacing,
        min_spacing: 0.2 * spacing,
        min_angle: 1e-9,
        branch_curvature,
        max_particles: 2_000_000,
        hit_distance,
    }
}

/// Colour of face f at barycentric b by the stack height of its texel (categorical, Fig. 2.14).
pub(crate) fn stack_height_colour(
    s: &FaceCharts,
    tex: &BranchedTexture,
    heights: &[u32],
    f: usize,
    b: [f64; 3],
) -> [f32; 3] {
    render::categorical(heights[tex.atlas.texel(f, s.chart_point(f, b))])
}

/// Colour of face f at barycentric b by an animation frame (the interfering sheets' sum, blue–
/// white–red), grey where no sheet covers the texel.
pub(crate) fn wave_frame_colour(
    s: &FaceCharts,
    tex: &BranchedTexture,
    heights: &[u32],
    frame: &[f32],
    f: usize,
    b: [f64; 3],
) -> [f32; 3] {
    let k = tex.atlas.texel(f, s.chart_point(f, b));
    if heights[k] == 0 {
        [0.8, 0.8, 0.8]
    } else {
        render::diverging(0.5 + frame[k] as f64 / 6.0)
    }
}

fn locate_source(s: &FaceCharts, p: &WaveTexturesParams) -> SurfacePoint {
    let q = DVec3::new(p.source_x, p.source_y, p.source_z);
    if p.source_on == SourceOn::Vertex {
        let v = (0..s.mesh.vertex_count())
            .filter(|&v| !s.is_boundary_vertex(v))
            .min_by(|&a, &b| s.positions[a].distance(q).total_cmp(&s.positions[b].distance(q)))
            .unwrap_or(0);
        SurfacePoint::Vertex(v)
    } else {
        SurfacePoint::face_centroid(s.nearest_face_centroid(q).unwrap_or(0))
    }
}

/// Exact reference front lengths where they are known: 2πt on the flat square, 2π sin t on the
/// unit sphere (NaN elsewhere).
fn reference_length(surface: NamedSurface, t: f64) -> f64 {
    match surface {
        NamedSurface::Square => TAU * t,
        NamedSurface::Icosphere if t <= PI => TAU * t.sin(),
        _ => f64::NAN,
    }
}

fn front_rows(p: &WaveTexturesParams, wave: &DistanceCircles, out: &mut PointOutput) {
    for (j, st) in wave.stats.iter().enumerate() {
        out.push(
            "fronts",
            Row::new()
                .count("front", j)
                .float("t", st.t)
                .count("particles", st.particles)
                .float("length", st.length)
                .float("reference_length", reference_length(p.surface, st.t))
                .count("branch_events", st.branch_events)
                .count("broken_links", st.broken_links)
                .float("min_stretch", st.min_stretch),
        );
    }
}

fn source_row(
    p: &WaveTexturesParams,
    s: &FaceCharts,
    source: SurfacePoint,
    wave: &DistanceCircles,
    tex: &BranchedTexture,
    seconds: f64,
    out: &mut PointOutput,
) {
    let x = source.ambient(s);
    let areas = tex.area_by_height();
    let area = |h: usize| areas.get(h).copied().unwrap_or(0.0);
    let hit = wave.first_self_hit_point.unwrap_or(DVec3::splat(f64::NAN));
    let max_particles = wave.stats.iter().map(|st| st.particles).max().unwrap_or(0);
    let (kind, id) = match source {
        SurfacePoint::Vertex(v) => ("vertex", v),
        SurfacePoint::Face { face, .. } => ("face", face),
        SurfacePoint::Edge { halfedge, .. } => ("edge", halfedge),
    };
    out.push(
        "source",
        Row::new()
            .text("source_kind", kind)
            .count("source_id", id)
            .float("source_px", x.x)
            .float("source_py", x.y)
            .float("source_pz", x.z)
            .count("fronts", wave.stats.len())
            .count("max_particles", max_particles)
            .count("branch_events", wave.branches.len())
            .float("first_branch_time", wave.branches.iter().map(|b| b.time).fold(f64::NAN, f64::min))
            .float("injectivity_radius", wave.first_self_hit.unwrap_or(f64::NAN))
            .float("self_hit_x", hit.x)
            .float("self_hit_y", hit.y)
            .float("self_hit_z", hit.z)
            .float("first_conjugate", wave.first_conjugate.unwrap_or(f64::NAN))
            .int("atlas_width", i64::from(tex.atlas.width))
            .int("atlas_height", i64::from(tex.atlas.height))
            .count("base_texels", tex.atlas.base_texel_count())
            .float("area_h0", area(0))
            .float("area_h1", area(1))
            .float("area_h2", area(2))
            .float("area_h3", area(3))
            .float("area_h4_or_more", areas.iter().skip(4).fold(0.0, |a, b| a + b))
            .count("max_height", areas.len().saturating_sub(1))
            .float(
                "wedge_area_cube",
                if p.surface == NamedSurface::Cube { PI * (p.t_max - 2f64.sqrt()).powi(2) } else { f64::NAN },
            )
            .float("seconds", seconds),
    );
}

fn atlas_artefacts(p: &WaveTexturesParams, tex: &BranchedTexture, out: &mut PointOutput) {
    let (w, h) = (tex.atlas.width, tex.atlas.height);
    let heights = tex.stack_heights();
    out.artefact(Artefact::Exr {
        name: "stack_heights".into(),
        width: w,
        height: h,
        channels: vec![("height".into(), heights.iter().map(|&x| x as f32).collect())],
    });
    let rgba = |c: [f32; 3], pad: bool| {
        if pad {
            [255, 255, 255, 255]
        } else {
            [c[0], c[1], c[2]]
                .map(|v| (v * 255.0).round().clamp(0.0, 255.0) as u8)
                .into_iter()
                .chain([255])
                .collect::<Vec<u8>>()
                .try_into()
                .unwrap()
        }
    };
    let img: Vec<u8> =
        heights.iter().zip(&tex.atlas.owner).flat_map(|(&k, &o)| rgba(render::categorical(k), o == u32::MAX)).collect();
    out.artefact(render::png("stack_heights", w, h, img));
    for k in 0..p.frames {
        let tau = p.wavelength * k as f64 / p.frames as f64;
        let frame = tex.wave_frame(tau, p.wavelength);
        let name = format!("wave_{k:03}");
        let img: Vec<u8> = frame
            .iter()
            .zip(&tex.atlas.owner)
            .flat_map(|(&v, &o)| rgba(render::diverging(0.5 + v as f64 / 6.0), o == u32::MAX))
            .collect();
        out.artefact(Artefact::Exr { name: name.clone(), width: w, height: h, channels: vec![("wave".into(), frame)] });
        out.artefact(render::png(&name, w, h, img));
    }
}

fn render_views(
    p: &WaveTexturesParams,
    surface: &geom::Surface,
    s: &FaceCharts,
    tex: &BranchedTexture,
    out: &mut PointOutput,
) {
    let camera =
        Camera::orbit(&surface.positions, p.view_azimuth_deg, p.view_elevation_deg, p.view_distance, p.fov_deg);
    let opts = RenderOptions {
        width: p.image_size,
        height: p.image_size,
        shading: Shading::Lambert { ambient: 0.45 },
        ..RenderOptions::default()
    };
    let faces = surface.mesh.faces();
    let texel = |f: usize, b: [f64; 3]| tex.atlas.texel(f, s.chart_point(f, b));
    let heights = tex.stack_heights();
    let img =
        render::render(&surface.positions, faces, &camera, &opts, |f, b| stack_height_colour(s, tex, &heights, f, b));
    out.artefact(render::png("view_stack_heights", p.image_size, p.image_size, img));
    let frame = tex.wave_frame(0.0, p.wavelength);
    let img = render::render(&surface.positions, faces, &camera, &opts, |f, b| {
        wave_frame_colour(s, tex, &heights, &frame, f, b)
    });
    out.artefact(render::png("view_wave_000", p.image_size, p.image_size, img));
    // Fig. 2.13/2.15: the distance circles t̄ ∈ λℤ of every sheet, coloured by the sheet's branch
    // level (source sheet blue, corner sheets orange, …), over the stack-height shading.
    let img = render::render(&surface.positions, faces, &camera, &opts, |f, b| {
        let k = texel(f, b);
        let stack = &tex.stacks[k];
        let on = stack.iter().find(|a| {
            let r = (a.t / p.wavelength).fract();
            r.min(1.0 - r) * p.wavelength < 0.75 * p.texel
        });
        match on {
            Some(a) => render::categorical(1 + (a.origin > 0) as u32),
            None => {
                let c = render::categorical(heights[k]);
                [0.55 + 0.45 * c[0], 0.55 + 0.45 * c[1], 0.55 + 0.45 * c[2]]
            }
        }
    });
    out.artefact(render::png("view_fronts", p.image_size, p.image_size, img));
}

#[cfg(test)]
mod tests {
    use super::*;
    use polycmc_engine::kind::ExperimentKind;

    /// The estimate lies above the CPU time and VmHWM of three measured one-thread runs
    /// (`/usr/bin/time -f "%U %M"`, release build), by less than 2×: the defaults; dt = 0.01 with
    /// texel 0.005; cube resolution 32, dt = 0.01 to t_max = 5, texel 0.002, atlas 2048, 8 frames.
    #[test]
    fn estimate_brackets_measured_runs() {
        let cases = [
            ("defaults", "", 0.64, 114136.0),
            ("fine", "dt = 0.01\ntexel = 0.005", 6.19, 303020.0),
            (
                "big",
                "resolution = 32\ndt = 0.01\nt_max = 5.0\ntexel = 0.002\natlas_width = 2048\nframes = 8",
                78.4,
                1561440.0,
            ),
        ];
        for (what, text, seconds, kib) in cases {
            let p: WaveTexturesParams = toml::from_str(text).expect("valid parameters");
            let e = WaveTextures::estimate(&p);
            let (work, memory) = (e.work / (seconds * 1e9), e.bytes / (kib * 1024.0));
            assert!((1.0..2.0).contains(&work), "{what}: work model / measured = {work:.2}");
            assert!((1.0..2.0).contains(&memory), "{what}: memory model / measured = {memory:.2}");
        }
    }
}
