//! Drawing helpers the figure families share: colours, render options, panels, the `data` row,
//! surface look-ups and the checks of the parameters every block has.

use glam::{DVec3, DVec4};
use serde::de::DeserializeOwned;
use serde::Serialize;

use geom::geodesics::{FaceCharts, GeodesicTrace, SurfacePoint};
use geom::mesh::VertexId;
use geom::waves::BranchedTexture;
use geom::Surface;

use crate::wave_textures::{stack_height_colour, wave_frame_colour};
use polycmc_engine::kind::{in_range, KindError, PointOutput, Rejection, Row};
use polycmc_engine::params;
use polycmc_render::{
    draw_mask, draw_scene, render, text_mask, Camera, Canvas, Image, Mesh, Panel, Polyline, RenderOptions, Scene,
    Wireframe,
};

pub(super) const BACKGROUND: [u8; 4] = [255, 255, 255, 255];
pub(super) const SURFACE: [f32; 3] = [0.78, 0.8, 0.84];
/// Straightest geodesics drawn in crimson, shortest / comparison curves in blue.
pub(super) const STRAIGHTEST: [f32; 3] = [0.8, 0.1, 0.2];
pub(super) const SHORTEST: [f32; 3] = [0.1, 0.3, 0.85];
pub(super) const FLOW: [f32; 3] = [0.35, 0.35, 0.35];
pub(super) const GRID: Wireframe = Wireframe { colour: [0.55, 0.57, 0.62], width: 0.5 };

/// One row of the `data` table: `quantity` of `panel` is `value`, against `reference` from `source`.
pub(super) fn check(out: &mut PointOutput, panel: usize, quantity: &str, value: f64, reference: f64, source: &str) {
    out.push(
        "data",
        Row::new()
            .count("panel", panel)
            .text("quantity", quantity)
            .float("value", value)
            .float("reference", reference)
            .float("error", (value - reference).abs())
            .text("source", source),
    );
}

/// Square panels of `size` pixels on the white background.
pub(super) fn options(size: u32) -> RenderOptions {
    RenderOptions { width: size, height: size, background: BACKGROUND, ..RenderOptions::default() }
}

pub(super) fn render_mesh(s: &Surface) -> Mesh {
    Mesh::new(s.positions.clone(), s.mesh.faces().to_vec())
}

/// The panel of `scene` seen from (azimuth, elevation), framed on `focus`.
pub(super) fn panel(size: u32, scene: &Scene, focus: &[DVec3], view: (f64, f64), caption: String) -> Panel {
    marked_panel(size, scene, focus, view, caption, &[])
}

/// [`panel`] with the points of `marks` named in the picture (see [`mark_points`]).
pub(super) fn marked_panel(
    size: u32,
    scene: &Scene,
    focus: &[DVec3],
    view: (f64, f64),
    caption: String,
    marks: &[(DVec3, &str)],
) -> Panel {
    let camera = Camera::orbit(focus, view.0, view.1, 3.9, 30.0);
    let opts = options(size);
    let mut image = draw_scene(scene, &camera, &opts);
    mark_points(&mut image, &camera, &opts, marks);
    Panel { image, caption }
}

/// A camera looking at the mesh along its area-weighted mean normal (the patch seen face on).
pub(super) fn facing(mesh: &Mesh) -> Camera {
    let n = mesh.face_normals().iter().zip(&mesh.faces).fold(DVec3::ZERO, |acc, (n, f)| {
        let p = &mesh.positions;
        acc + *n * 0.5 * (p[f[1]] - p[f[0]]).cross(p[f[2]] - p[f[0]]).length()
    });
    let n = n.normalize_or(DVec3::Z);
    let elevation = n.z.clamp(-1.0, 1.0).asin().to_degrees().clamp(-80.0, 80.0);
    Camera::orbit(&mesh.positions, n.y.atan2(n.x).to_degrees(), elevation, 3.9, 30.0)
}

/// Marks each point of `marks` in `img` (drawn by `camera` with `opts`) by a dark dot and its
/// name (markup, see `polycmc_render::text_mask`) at its upper right, sized with the image.
pub(super) fn mark_points(img: &mut Image, camera: &Camera, opts: &RenderOptions, marks: &[(DVec3, &str)]) {
    let canvas = Canvas::new(camera, opts);
    let unit = opts.width.min(opts.height) as f64;
    // Names a little larger than the captions (2.6 % of the panel): 3.5 % of the panel.
    let (r, size) = ((unit / 110.0).max(2.0), (unit / 28.0).round().max(12.0) as u32);
    for (q, name) in marks {
        let Some((x, y)) = canvas.pixel_of(*q) else { continue };
        let ri = r.ceil() as i64;
        for dy in -ri..=ri {
            for dx in -ri..=ri {
                if ((dx * dx + dy * dy) as f64) <= r * r {
                    img.blend(x as i64 + dx, y as i64 + dy, [20, 20, 20, 255], 1.0);
                }
            }
        }
        let m = text_mask(name, size);
        draw_mask(
            img,
            (x + 1.5 * r) as i64,
            (y - 1.5 * r) as i64 - m.height as i64 + m.height as i64 / 4,
            &m,
            [20, 20, 20, 255],
        );
    }
}

/// The vertex nearest to q.
pub(super) fn nearest_vertex(surface: &Surface, q: DVec3) -> VertexId {
    let d = |v: &usize| surface.positions[*v].distance(q);
    (0..surface.positions.len()).min_by(|a, b| d(a).total_cmp(&d(b))).unwrap_or(0)
}

/// A polyline through the recorded points of a trace.
pub(super) fn line(s: &FaceCharts, tr: &GeodesicTrace, colour: [f32; 3]) -> Polyline {
    Polyline::new(tr.ambient_points(s), colour)
}

/// The face point at ambient position x (on the face plane to 1e-12, barycentric ≥ −1e-12).
pub(super) fn locate(s: &FaceCharts, x: DVec3) -> Option<SurfacePoint> {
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

/// The two panels of a wave figure seen by `camera`: one animation frame of the interfering
/// sheets (wavelength λ) and the stack heights.
pub(super) fn wave_panels(
    size: u32,
    surface: &Surface,
    s: &FaceCharts,
    tex: &BranchedTexture,
    wavelength: f64,
    camera: &Camera,
    captions: [&str; 2],
) -> [Panel; 2] {
    let heights = tex.stack_heights();
    let frame = tex.wave_frame(0.0, wavelength);
    let opts = options(size);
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

/// Width in pixels a figure is drawn at least at `scale = 1`: 15 cm at 300 dpi, a page-wide
/// figure of a journal.
pub(super) const PRINT_WIDTH: f64 = 1800.0;

/// A figure's parameter table as TOML (tag and block fields).
fn table_of<P: Serialize>(p: &P) -> Result<toml::Table, String> {
    match toml::Value::try_from(p) {
        Ok(toml::Value::Table(t)) => Ok(t),
        Ok(_) => Err("a figure's parameters are not a table".into()),
        Err(e) => Err(e.to_string()),
    }
}

/// The block's `scale` (1 where a block has none).
fn scale_of(t: &toml::Table) -> f64 {
    t.get("scale").and_then(toml::Value::as_float).unwrap_or(1.0)
}

/// `scale`: the print scale, at least 0.01 (thumbnails); how large it may be is the figure
/// estimate's to say (`--max-memory`, `--max-work`).
pub(super) fn print_scale<P: Serialize>(p: &P) -> Result<(), Rejection> {
    let t = table_of(p).map_err(|e| Rejection::new("scale", e))?;
    in_range("scale", scale_of(&t), 0.01..=f64::MAX)
}

/// Draws the figure of `p` with `draw` at least [`PRINT_WIDTH`] · `scale` pixels wide: when the
/// image at the block's `size` is narrower (its panels are cropped to their objects), `size` is
/// grown and the figure drawn again. The width is close to affine in `size` (captions and the
/// minimal type and line sizes add a part that does not grow), so the first growth is by the
/// missing ratio and the next ones along the secant through the last two drawings, at most
/// five in all.
pub(super) fn at_print_width<P: Serialize + DeserializeOwned>(
    p: &P,
    draw: impl Fn(&P, &mut PointOutput) -> Result<Image, KindError>,
) -> Result<(PointOutput, Image), KindError> {
    let mut out = PointOutput::default();
    let mut image = draw(p, &mut out)?;
    let mut table = table_of(p).map_err(KindError)?;
    let target = (PRINT_WIDTH * scale_of(&table)).ceil() as u32;
    let mut size = table.get("size").and_then(toml::Value::as_integer).unwrap_or(0);
    let mut last: Option<(i64, u32)> = None;
    for _ in 0..5 {
        if image.width >= target || size <= 0 {
            break;
        }
        let (s, w) = (size as f64, image.width as f64);
        let wanted = match last {
            Some((s0, w0)) if image.width > w0 => s + (target as f64 - w) * (s - s0 as f64) / (w - w0 as f64),
            // A width that did not grow is set by text (a title wider than the panels): double.
            Some(_) => 2.0 * s,
            None => s * target as f64 / w,
        };
        last = Some((size, image.width));
        // 1 % over the estimate so that rounding does not leave the figure a pixel short.
        size = ((1.01 * wanted).ceil() as i64).max(size + 1);
        table.insert("size".into(), toml::Value::Integer(size));
        let q: P =
            toml::Value::Table(table.clone()).try_into().map_err(|e: toml::de::Error| KindError(e.to_string()))?;
        out = PointOutput::default();
        image = draw(&q, &mut out)?;
    }
    Ok((out, image))
}

/// `size`: panel width and height between 64 and 2048 pixels.
pub(super) fn panel_size(size: u32) -> Result<(), Rejection> {
    in_range("size", size, 64..=2048)
}

/// `grid`: 4 to 128 squares per side, even.
pub(super) fn even_grid(grid: usize) -> Result<(), Rejection> {
    in_range("grid", grid, 4..=128)?;
    if !grid.is_multiple_of(2) {
        return Err(Rejection::new("grid", "must be even (the source is the centre vertex)"));
    }
    Ok(())
}

params! {
    /// Parameters of Figs. 2.15, 7.2, 7.3 and 7.6.
    pub struct Grid {
        /// Panel width and height in pixels.
        size: u32 = 920,
        /// Print scale: the figure is drawn at least 1800 · `scale` pixels wide, its panels grown
        /// from `size` as needed.
        scale: f64 = 1.0,
        /// Squares per side of the flat grid (2.15) and of [−1, 1]² (7.2); rings of the annulus
        /// and the unit disk (7.3, 7.6). Even.
        grid: usize = 16,
    }
}

impl Grid {
    pub(super) fn validate(&self) -> Result<(), Rejection> {
        panel_size(self.size)?;
        even_grid(self.grid)
    }
}

params! {
    /// Parameters of the figures drawn from fixed data: Figs. 4.4, 4.5 and 8.2–8.5.
    pub struct PanelSize {
        /// Panel width and height in pixels.
        size: u32 = 920,
        /// Print scale: the figure is drawn at least 1800 · `scale` pixels wide, its panels grown
        /// from `size` as needed.
        scale: f64 = 1.0,
    }
}

impl PanelSize {
    pub(super) fn validate(&self) -> Result<(), Rejection> {
        panel_size(self.size)
    }
}

/// Stereographic projection S³ \ {−c} → ℝ³ from the antipode of the unit vector c (c ↦ 0).
pub(super) struct Stereographic {
    c: DVec4,
    basis: [DVec4; 3],
}

impl Stereographic {
    /// The projection from −c; the basis of c^⊥ is Gram–Schmidt on the unit vectors other than
    /// the one most aligned with c.
    pub(super) fn new(c: DVec4) -> Stereographic {
        let units = [DVec4::X, DVec4::Y, DVec4::Z, DVec4::W];
        let drop = (0..4).max_by(|&i, &j| c[i].abs().total_cmp(&c[j].abs())).unwrap_or(3);
        let mut basis: Vec<DVec4> = Vec::new();
        for e in units.iter().enumerate().filter(|(i, _)| *i != drop).map(|(_, e)| *e) {
            let v = basis.iter().fold(e - e.dot(c) * c, |v, b| v - v.dot(*b) * *b);
            basis.push(v.normalize());
        }
        Stereographic { c, basis: [basis[0], basis[1], basis[2]] }
    }
    pub(super) fn project(&self, x: DVec4) -> DVec3 {
        let s = 1.0 + x.dot(self.c);
        DVec3::new(x.dot(self.basis[0]), x.dot(self.basis[1]), x.dot(self.basis[2])) / s
    }
}

/// max over samples of the relative distance from the circle through the first, middle and last
/// sample, and of the distance from its plane (relative to its radius).
pub(super) fn circle_deviation(pts: &[DVec3]) -> f64 {
    let (a, b, c) = (pts[0], pts[pts.len() / 2], pts[pts.len() - 1]);
    let (u, v) = (b - a, c - a);
    let n = u.cross(v);
    // Circumcentre of a, b, c.
    let centre = a + (u.length_squared() * v.cross(n) + v.length_squared() * n.cross(u)) / (2.0 * n.length_squared());
    let r = (a - centre).length();
    let n = n.normalize();
    pts.iter().map(|p| (((*p - centre).length() - r).abs() / r).max((*p - centre).dot(n).abs() / r)).fold(0.0, f64::max)
}

/// Edges used by one face, as (smaller, larger) index pairs, sorted.
pub(super) fn open_edges(faces: &[[usize; 3]]) -> Vec<[usize; 2]> {
    let mut e: Vec<[usize; 2]> =
        faces.iter().flat_map(|&[a, b, c]| [[a, b], [b, c], [c, a]]).map(|[i, j]| [i.min(j), i.max(j)]).collect();
    e.sort_unstable();
    let mut open = Vec::new();
    let mut i = 0;
    while i < e.len() {
        let j = (i..e.len()).find(|&j| e[j] != e[i]).unwrap_or(e.len());
        if j - i == 1 {
            open.push(e[i]);
        }
        i = j;
    }
    open
}
