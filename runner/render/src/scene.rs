//! One view of a surface: the mesh coloured by a base colour or a scalar field, then the
//! wireframe, the curves (geodesics, contours, flow lines) and the arrow glyphs drawn over it with
//! the z-buffer (see [`super::rasterizer`]).

use glam::DVec3;

use super::field::{Arrows, ScalarField};
use super::image::Image;
use super::mesh::Mesh;
use super::rasterizer::{Camera, Canvas, RenderOptions};

/// Relative depth tolerance for lines on the surface: lines within 0.2 % of the surface depth
/// count as on it (far above the rounding of 1/z interpolation, far below the depth differences
/// of overlapping sheets at figure scale).
const LINE_BIAS: f64 = 2e-3;

/// Edge outlines.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Wireframe {
    /// Line colour.
    pub colour: [f32; 3],
    /// Width in output pixels.
    pub width: f64,
}

impl Default for Wireframe {
    fn default() -> Self {
        Wireframe { colour: [0.15, 0.15, 0.2], width: 1.0 }
    }
}

/// A polyline in space (a geodesic, a contour, a flow line), drawn over the surface with the
/// z-buffer: hidden where the surface is in front of it.
#[derive(Debug, Clone, PartialEq)]
pub struct Polyline {
    /// Its points, in order.
    pub points: Vec<DVec3>,
    /// Line colour.
    pub colour: [f32; 3],
    /// Width in output pixels.
    pub width: f64,
    /// Whether the last point connects back to the first.
    pub closed: bool,
}

impl Polyline {
    /// An open polyline through `points`, 2 px wide.
    pub fn new(points: Vec<DVec3>, colour: [f32; 3]) -> Polyline {
        Polyline { points, colour, width: 2.0, closed: false }
    }

    /// Its segments, the closing one included when `closed`.
    fn segments(&self) -> impl Iterator<Item = (DVec3, DVec3)> + '_ {
        let n = self.points.len();
        let count = if self.closed && n > 2 { n } else { n.saturating_sub(1) };
        (0..count).map(move |i| (self.points[i], self.points[(i + 1) % n]))
    }
}

/// What to draw.
#[derive(Debug, Clone, Copy)]
pub struct Scene<'a> {
    /// The surface.
    pub mesh: &'a Mesh,
    /// Colour where no scalar field is given.
    pub colour: [f32; 3],
    /// Scalar field colouring the surface.
    pub scalar: Option<&'a ScalarField>,
    /// Arrow glyphs.
    pub arrows: Option<&'a Arrows>,
    /// Edge outlines.
    pub wireframe: Option<Wireframe>,
    /// Curves drawn over the surface.
    pub curves: &'a [Polyline],
}

impl<'a> Scene<'a> {
    /// A light grey surface with nothing on it.
    pub fn new(mesh: &'a Mesh) -> Scene<'a> {
        Scene { mesh, colour: [0.82, 0.84, 0.88], scalar: None, arrows: None, wireframe: None, curves: &[] }
    }
    /// With a scalar field.
    pub fn scalar(mut self, s: &'a ScalarField) -> Self {
        self.scalar = Some(s);
        self
    }
    /// With arrows.
    pub fn arrows(mut self, a: &'a Arrows) -> Self {
        self.arrows = Some(a);
        self
    }
    /// With edge outlines.
    pub fn wireframe(mut self, w: Wireframe) -> Self {
        self.wireframe = Some(w);
        self
    }
    /// With curves over the surface.
    pub fn curves(mut self, curves: &'a [Polyline]) -> Self {
        self.curves = curves;
        self
    }
}

/// Renders `scene` through `camera`.
pub fn draw_scene(scene: &Scene, camera: &Camera, opts: &RenderOptions) -> Image {
    let mut c = Canvas::new(camera, opts);
    let mesh = scene.mesh;
    match scene.scalar {
        Some(s) => c.triangles(&mesh.positions, &mesh.faces, |f, b| s.colour(mesh, f, b)),
        None => c.triangles(&mesh.positions, &mesh.faces, |_, _| scene.colour),
    }
    if let Some(w) = scene.wireframe {
        for [i, j] in mesh.edges() {
            c.segment(mesh.positions[i], mesh.positions[j], w.colour, w.width, LINE_BIAS);
        }
    }
    for curve in scene.curves {
        for (a, b) in curve.segments() {
            c.segment(a, b, curve.colour, curve.width, LINE_BIAS);
        }
    }
    if let Some(a) = scene.arrows {
        draw_arrows(&mut c, a);
    }
    c.finish()
}

fn draw_arrows(c: &mut Canvas, a: &Arrows) {
    let longest = a.vector.iter().map(|v| v.length()).filter(|l| l.is_finite()).fold(0.0, f64::max) * a.scale;
    for i in 0..a.base.len() {
        let (t, n) = a.parts(i);
        for (part, colour) in [(t, a.tangent_colour), (n, a.normal_colour)] {
            let v = part * a.scale;
            if v.is_finite() && v.length() > 0.01 * longest {
                arrow(c, a.base[i], v, colour, a.width);
            }
        }
    }
}

/// Shaft base → base + v and a head of two barbs (30 % of the length, ±27°) in the plane of the
/// shaft and the screen-facing side vector.
fn arrow(c: &mut Canvas, base: DVec3, v: DVec3, colour: [f32; 3], width: f64) {
    let tip = base + v;
    c.segment(base, tip, colour, width, LINE_BIAS);
    let d = v.normalize_or_zero();
    let mut side = d.cross(c.view_dir(tip)).normalize_or_zero();
    if side == DVec3::ZERO {
        side = d.any_orthonormal_vector();
    }
    let len = v.length();
    for s in [1.0, -1.0] {
        c.segment(tip, tip - 0.3 * len * d + s * 0.15 * len * side, colour, width, LINE_BIAS);
    }
}
