//! Several views in one image: panels (each an image with a caption below it) laid out in rows,
//! an optional title above and an optional colour bar on the right — the layout of the thesis'
//! multi-view figures.

use super::colorbar::{colour_bar, BAR_WIDTH};
use super::field::ScalarField;
use super::image::Image;
use super::rasterizer::{Camera, RenderOptions};
use super::scene::{draw_scene, Scene};
use super::text::{draw_text_centred, text_mask};

const CAPTION_SIZE: u32 = 16;
const TITLE_SIZE: u32 = 20;
const GAP: u32 = 8;
const INK: [u8; 4] = [20, 20, 20, 255];

/// An image with its caption.
#[derive(Debug, Clone, PartialEq)]
pub struct Panel {
    /// The picture.
    pub image: Image,
    /// Text under it (may be empty).
    pub caption: String,
}

/// A camera position around the surface (see [`Camera::orbit`]) and the caption of its panel.
#[derive(Debug, Clone, PartialEq)]
pub struct View {
    /// Azimuth in degrees.
    pub azimuth: f64,
    /// Elevation in degrees.
    pub elevation: f64,
    /// Eye distance in bounding radii (3.9 fits the bounding sphere into a 30° view).
    pub distance: f64,
    /// Vertical field of view in degrees.
    pub fov: f64,
    /// Caption.
    pub caption: String,
}

impl View {
    /// A view from (azimuth, elevation) at the default distance.
    pub fn new(azimuth: f64, elevation: f64, caption: &str) -> View {
        View { azimuth, elevation, distance: 3.9, fov: 30.0, caption: caption.to_string() }
    }
    /// The camera of this view of `positions`.
    pub fn camera(&self, positions: &[glam::DVec3]) -> Camera {
        Camera::orbit(positions, self.azimuth, self.elevation, self.distance, self.fov)
    }
}

/// Lays `panels` out `columns` per row (each cell as large as the largest panel or caption,
/// captions centred below), with `title` above and `bar` (a scalar field's key) at the right.
pub fn compose(
    panels: &[Panel],
    columns: usize,
    title: Option<&str>,
    bar: Option<&ScalarField>,
    background: [u8; 4],
) -> Image {
    let columns = columns.clamp(1, panels.len().max(1));
    let rows = panels.len().div_ceil(columns);
    // Cells as wide as the widest panel or caption (a caption wider than its picture would run
    // into its neighbour's).
    let caption_w = |p: &Panel| if p.caption.is_empty() { 0 } else { text_mask(&p.caption, CAPTION_SIZE).width + GAP };
    let cw = panels.iter().map(|p| p.image.width.max(caption_w(p))).max().unwrap_or(1);
    let ih = panels.iter().map(|p| p.image.height).max().unwrap_or(1);
    let cap_h = if panels.iter().any(|p| !p.caption.is_empty()) { text_mask("Ag", CAPTION_SIZE).height + 4 } else { 0 };
    let ch = ih + cap_h;
    let title_h = title.map_or(0, |t| text_mask(t, TITLE_SIZE).height + GAP);
    let bar_w = if bar.is_some() { BAR_WIDTH + GAP } else { 0 };
    // A title wider than the panels widens the image (the panels stay at the left) instead of
    // being cut off at both sides.
    let title_w = title.map_or(0, |t| text_mask(t, TITLE_SIZE).width + 2 * GAP);
    let panels_w = GAP + columns as u32 * (cw + GAP);
    let width = (panels_w + bar_w).max(title_w);
    let height = GAP + title_h + rows as u32 * (ch + GAP);
    let mut img = Image::new(width, height, background);
    if let Some(t) = title {
        // Centred over the panels when it fits there, else over the whole image.
        let centre = if title_w <= panels_w { panels_w / 2 } else { width / 2 };
        draw_text_centred(&mut img, centre as i64, GAP as i64, t, TITLE_SIZE, INK);
    }
    for (k, p) in panels.iter().enumerate() {
        let (r, c) = (k / columns, k % columns);
        let x = (GAP + c as u32 * (cw + GAP)) as i64;
        let y = (GAP + title_h + r as u32 * (ch + GAP)) as i64;
        img.draw(&p.image, x + (cw - p.image.width) as i64 / 2, y);
        if !p.caption.is_empty() {
            draw_text_centred(&mut img, x + cw as i64 / 2, y + ih as i64 + 2, &p.caption, CAPTION_SIZE, INK);
        }
    }
    if let Some(f) = bar {
        let b = colour_bar(f, rows as u32 * (ch + GAP) - GAP, background);
        img.draw(&b.image, (width - BAR_WIDTH - GAP) as i64, (GAP + title_h) as i64);
    }
    img
}

/// Renders `scene` from every view and composes the panels in one row, with the scene's scalar
/// field (if any) as the colour bar.
pub fn multi_view(scene: &Scene, views: &[View], opts: &RenderOptions, title: Option<&str>) -> Image {
    let panels: Vec<Panel> = views
        .iter()
        .map(|v| Panel { image: draw_scene(scene, &v.camera(&scene.mesh.positions), opts), caption: v.caption.clone() })
        .collect();
    compose(&panels, views.len(), title, scene.scalar, opts.background)
}
