//! Figures 2.11 and 2.13: the point wave from the top-face centre of the cube of edge 2 and its
//! branched texture map (thesis §2.5), with a row of the `data` table for every number a picture
//! shows; `cube_sheets` draws the same wave's 2.14 and 2.16.
//!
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

use std::f64::consts::{FRAC_PI_2, PI, SQRT_2};

use glam::{DVec2, DVec3};

use geom::geodesics::{FaceCharts, SurfacePoint};
use geom::waves::{build_wave_texture, BranchedTexture, DistanceCircles, TextureAtlas};
use geom::Surface;

use super::common::{check, nearest_vertex, options, panel_size, wave_panels, BACKGROUND};
use crate::named_meshes::NamedSurface;
use crate::wave_textures::{stack_height_colour, wave_params};
use polycmc_engine::kind::{in_range, KindError, PointOutput, Rejection};
use polycmc_engine::params;
use polycmc_render::{compose, render, Camera, Image, Panel};

params! {
    /// Parameters of Figs. 2.11, 2.13, 2.14 and 2.16.
    pub struct PointWave {
        /// Panel width and height in pixels.
        size: u32 = 920,
        /// Print scale: the figure is drawn at least 1800 · `scale` pixels wide, its panels grown
        /// from `size` as needed.
        scale: f64 = 1.0,
        /// Resolution of the named cube surface of the point wave.
        wave_resolution: usize = 8,
        /// Base texel size of the branched texture map.
        wave_texel: f64 = 0.05,
        /// Radius of the last front of the point wave.
        wave_t_max: f64 = 2.8,
    }
}

impl PointWave {
    pub(super) fn validate(&self) -> Result<(), Rejection> {
        panel_size(self.size)?;
        in_range("wave_resolution", self.wave_resolution, 1..=32)?;
        if !(self.wave_texel >= 0.005 && self.wave_texel <= 0.5) {
            return Err(Rejection::new("wave_texel", "must lie in [0.005, 0.5]"));
        }
        if !(self.wave_t_max > 1.5 && self.wave_t_max <= 3.5) {
            return Err(Rejection::new(
                "wave_t_max",
                "must lie in (1.5, 3.5]: past the corners, before the fronts meet",
            ));
        }
        Ok(())
    }
}

/// The point wave of Figs. 2.11/2.13 from the top-face centre of the cube of edge 2, fronts every
/// 0.1 up to `wave_t_max`, its branched texture at texel `wave_texel`.
pub(super) struct CubeWave {
    pub(super) surface: Surface,
    pub(super) s: FaceCharts,
    pub(super) wave: DistanceCircles,
    pub(super) tex: BranchedTexture,
}

impl CubeWave {
    /// The cube, its charts and the wave at t = 0.
    pub(super) fn start(p: &PointWave) -> Result<(Surface, FaceCharts, DistanceCircles), KindError> {
        let surface = NamedSurface::Cube.build(p.wave_resolution)?;
        let s = FaceCharts::new(&surface)?;
        let source = nearest_vertex(&surface, DVec3::Z);
        let dt = 0.1;
        let params = wave_params(dt, p.wave_t_max, 32, 0.5 * p.wave_texel, 0.5, 2.0 * dt);
        let wave = DistanceCircles::new(&s, SurfacePoint::Vertex(source), params)?;
        Ok((surface, s, wave))
    }

    pub(super) fn new(p: &PointWave) -> Result<CubeWave, KindError> {
        let (surface, s, mut wave) = CubeWave::start(p)?;
        let tex = build_wave_texture(&s, &mut wave, TextureAtlas::new(&s, p.wave_texel, 512)?)?;
        Ok(CubeWave { surface, s, wave, tex })
    }
}

/// Figure 2.11: the point wave from the top-face centre of the cube branching at its corners,
/// as interfering texture layers (one animation frame) and as stack heights (Fig. 2.14, right).
pub(super) fn cube_wave(p: &PointWave, out: &mut PointOutput) -> Result<Image, KindError> {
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
    let [waves, stacks] = wave_panels(p.size, &cw.surface, &cw.s, &cw.tex, 0.25, &camera, captions);
    let zoom = texel_zoom(p, &cw, out);
    Ok(compose(&[waves, stacks, zoom], 3, Some("Figure 2.11: point wave on the cube"), None, BACKGROUND))
}

/// The zoom of Fig. 2.11: the k × k squares (k = max(1, n/4)) of each face at the corner
/// (1, 1, 1), their triangles outlined and the texel grid of every triangle drawn over the stack
/// heights. Data: the window's triangles (6k²), its base texels against an independent row-by-row
/// count of the texel centres in each closed triangle, and the texels' edge lengths on the surface
/// (δ: the atlas is isometric, §2.5).
fn texel_zoom(p: &PointWave, cw: &CubeWave, out: &mut PointOutput) -> Panel {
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
    let opts = options(p.size);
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
pub(super) fn corner_layers(p: &PointWave, out: &mut PointOutput) -> Result<Image, KindError> {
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
    let panels = wave_panels(p.size, &cw.surface, &cw.s, &cw.tex, 0.25, &camera, captions);
    Ok(compose(&panels, 2, Some("Figure 2.13: three layers behind a cube vertex"), None, BACKGROUND))
}
