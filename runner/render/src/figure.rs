//! Several views in one image: panels (each an image with a caption below it) laid out in rows,
//! an optional title above and an optional colour bar on the right — the layout of the thesis'
//! multi-view figures.

use super::colorbar::{colour_bar, key_width, label_size};
use super::field::ScalarField;
use super::image::Image;
use super::rasterizer::{Camera, RenderOptions};
use super::scene::{draw_scene, Scene};
use super::text::{draw_mask, text_mask, TextMask};

const CAPTION_SIZE: u32 = 16;
const TITLE_SIZE: u32 = 20;
const GAP: u32 = 8;
const INK: [u8; 4] = [20, 20, 20, 255];
/// The least ink height of a caption as a fraction of the image width: 17 cm of print width
/// × 0.0115 ≈ 2 mm ≈ the cap height of 8 pt type (7 pt is the least a journal prints).
pub const PRINT_TEXT: f64 = 0.0115;

/// The ink box of a text a figure shows: pixels [x, x + width) × [y, y + height) of the image.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TextBox {
    /// The text (markup as written).
    pub text: String,
    /// Left column.
    pub x: i64,
    /// Top row.
    pub y: i64,
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
}

impl TextBox {
    /// The box of `mask` (text `text`) drawn with its top-left corner at (x, y); `None` for blank text.
    fn of(text: &str, mask: &TextMask, x: i64, y: i64) -> Option<TextBox> {
        let (ix, iy, width, height) = mask.ink()?;
        Some(TextBox { text: text.to_string(), x: x + ix as i64, y: y + iy as i64, width, height })
    }
    /// Whether the two boxes share a pixel.
    pub fn overlaps(&self, o: &TextBox) -> bool {
        self.x < o.x + o.width as i64
            && o.x < self.x + self.width as i64
            && self.y < o.y + o.height as i64
            && o.y < self.y + self.height as i64
    }
    /// Whether the box lies inside a `width × height` image.
    pub fn inside(&self, width: u32, height: u32) -> bool {
        self.x >= 0
            && self.y >= 0
            && self.x + self.width as i64 <= width as i64
            && self.y + self.height as i64 <= height as i64
    }
}

thread_local! {
    /// The text boxes of the last [`compose`] on this thread while [`text_boxes`] records.
    static BOXES: std::cell::RefCell<Option<Vec<TextBox>>> = const { std::cell::RefCell::new(None) };
}

/// Runs `f` and returns, with its result, the boxes of the texts (title, captions, colour-bar
/// labels) of the last image [`compose`] made inside it, in that image's pixels.
pub fn text_boxes<T>(f: impl FnOnce() -> T) -> (T, Vec<TextBox>) {
    let outer = BOXES.with(|b| b.replace(Some(Vec::new())));
    let value = f();
    let boxes = BOXES.with(|b| b.replace(outer)).unwrap_or_default();
    (value, boxes)
}

/// Records the boxes of one composed image (replacing those of an earlier one).
fn record(boxes: Vec<TextBox>) {
    BOXES.with(|b| {
        if let Some(r) = b.borrow_mut().as_mut() {
            *r = boxes;
        }
    });
}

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

/// Type and spacing of a composed figure, grown with its panels: captions at least 16 px and
/// 2.6 % of the panels' total height (≥ 2.2 % of the whole image with title and captions), the
/// title 1.25 × that, gaps half a caption.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Layout {
    /// Caption font size (pixels).
    pub caption: u32,
    /// Title font size (pixels).
    pub title: u32,
    /// Gap between panels and around the image (pixels).
    pub gap: u32,
}

impl Layout {
    /// The layout of `rows` rows of panels `panel_height` pixels high.
    pub fn for_panels(rows: usize, panel_height: u32) -> Layout {
        Layout::with_caption(CAPTION_SIZE.max((0.026 * (rows as u32 * panel_height) as f64).round() as u32))
    }
    /// The layout of captions `caption` pixels high.
    fn with_caption(caption: u32) -> Layout {
        Layout { caption, title: TITLE_SIZE.max(caption * 5 / 4), gap: GAP.max(caption / 2) }
    }
}

/// The captions prefixed by the letters "(a) ", "(b) ", … of the captioned panels when more
/// than one panel has a caption (an uncaptioned one, e.g. an empty cell, keeps none).
fn lettered(panels: &[Panel]) -> Vec<String> {
    let captioned = panels.iter().filter(|p| !p.caption.is_empty()).count();
    let mut k = 0u8;
    panels
        .iter()
        .map(|p| {
            if p.caption.is_empty() || captioned < 2 || k >= 26 {
                return p.caption.clone();
            }
            k += 1;
            format!("({}) {}", (b'a' + k - 1) as char, p.caption)
        })
        .collect()
}

/// Lays `panels` out `columns` per row (each cropped to its non-background pixels with a 4 %
/// margin, each cell as large as the largest panel or caption,
/// captions — lettered (a), (b), … — centred below), with `title` above and `bar` (a scalar
/// field's key) at the right.
pub fn compose(
    panels: &[Panel],
    columns: usize,
    title: Option<&str>,
    bar: Option<&ScalarField>,
    background: [u8; 4],
) -> Image {
    let columns = columns.clamp(1, panels.len().max(1));
    let rows = panels.len().div_ceil(columns);
    // Each picture cropped to its object with a margin of 4 % of its size.
    let cropped: Vec<Panel> = panels
        .iter()
        .map(|p| Panel {
            image: p.image.crop_to_content(background, p.image.width.max(p.image.height) / 25),
            caption: p.caption.clone(),
        })
        .collect();
    let panels = &cropped[..];
    let ih = panels.iter().map(|p| p.image.height).max().unwrap_or(1);
    let captions = lettered(panels);
    let pw = panels.iter().map(|p| p.image.width).max().unwrap_or(1);
    let bar_w = |gap: u32| bar.map_or(0, |f| key_width(f, rows as u32 * (ih + gap)) + gap);
    // The caption size grows until the captions' ink is PRINT_TEXT of the panels' width (a wide
    // one-row strip printed at a column's width would shrink its type below legibility); each
    // step sets the size for the width the previous one made. Captions wider than their panels
    // widen the image with the type, so the steps are bounded (the layout test flags a figure
    // that needs more columns of text than fit).
    let mut l = Layout::for_panels(rows, ih);
    let (mut masks, mut cw);
    let mut step = 0;
    loop {
        let gap = l.gap;
        masks = captions.iter().map(|c| (!c.is_empty()).then(|| text_mask(c, l.caption))).collect::<Vec<_>>();
        // Cells as wide as the widest panel or caption (a caption wider than its picture would
        // run into its neighbour's).
        let caption_w = |m: &Option<TextMask>| m.as_ref().map_or(0, |m: &TextMask| m.width + gap);
        cw = panels.iter().zip(&masks).map(|(p, m)| p.image.width.max(caption_w(m))).max().unwrap_or(1);
        let width = gap + columns as u32 * (cw + gap) + bar_w(gap);
        let ink = masks.iter().flatten().map(|m| m.ink().map_or(0, |i| i.3)).min().unwrap_or(u32::MAX);
        let needed = PRINT_TEXT * width as f64;
        if ink as f64 >= needed || ink == 0 || step == 8 {
            break;
        }
        // Grown no wider than the panels: a caption wider than its picture widens the image with
        // the type and never reaches the fraction (such a figure needs fewer columns).
        let text_w = masks.iter().flatten().map(|m| m.width + gap).max().unwrap_or(1);
        let fit = (l.caption as f64 * pw as f64 / text_w as f64).floor() as u32;
        let size = ((l.caption as f64 * needed / ink as f64).ceil() as u32).max(l.caption + 1).min(fit);
        if size <= l.caption {
            break;
        }
        l = Layout::with_caption(size);
        step += 1;
    }
    let gap = l.gap;
    // Captions share one baseline per row: room for the tallest ascent and descent.
    let ascent = masks.iter().flatten().map(|m| m.baseline).max().unwrap_or(0);
    let descent = masks.iter().flatten().map(|m| m.height - m.baseline).max().unwrap_or(0);
    let cap_h = if ascent + descent > 0 { ascent + descent + gap / 4 } else { 0 };
    let ch = ih + cap_h;
    let title_mask = title.map(|t| text_mask(t, l.title));
    let title_h = title_mask.as_ref().map_or(0, |m| m.height + gap);
    let bar_h = rows as u32 * (ch + gap) - gap;
    let bar_w = bar.map_or(0, |f| key_width(f, bar_h) + gap);
    // A title wider than the panels widens the image (the panels stay at the left) instead of
    // being cut off at both sides.
    let title_w = title_mask.as_ref().map_or(0, |m| m.width + 2 * gap);
    let panels_w = gap + columns as u32 * (cw + gap);
    let width = (panels_w + bar_w).max(title_w);
    let height = gap + title_h + rows as u32 * (ch + gap);
    let mut img = Image::new(width, height, background);
    let mut boxes = Vec::new();
    if let (Some(m), Some(t)) = (&title_mask, title) {
        // Centred over the panels when it fits there, else over the whole image.
        let centre = if title_w <= panels_w { panels_w / 2 } else { width / 2 };
        let x = centre as i64 - m.width as i64 / 2;
        draw_mask(&mut img, x, gap as i64, m, INK);
        boxes.extend(TextBox::of(t, m, x, gap as i64));
    }
    for (k, ((p, m), text)) in panels.iter().zip(&masks).zip(&captions).enumerate() {
        let (r, c) = (k / columns, k % columns);
        let x = (gap + c as u32 * (cw + gap)) as i64;
        let y = (gap + title_h + r as u32 * (ch + gap)) as i64;
        img.draw(&p.image, x + (cw - p.image.width) as i64 / 2, y + (ih - p.image.height) as i64 / 2);
        if let Some(m) = m {
            let top = y + ih as i64 + gap as i64 / 4 + (ascent - m.baseline) as i64;
            let left = x + cw as i64 / 2 - m.width as i64 / 2;
            draw_mask(&mut img, left, top, m, INK);
            boxes.extend(TextBox::of(text, m, left, top));
        }
    }
    if let Some(f) = bar {
        let b = colour_bar(f, bar_h, background);
        let (bx, by) = ((width - b.image.width - gap) as i64, (gap + title_h) as i64);
        img.draw(&b.image, bx, by);
        let size = label_size(bar_h);
        boxes.extend(b.labels.iter().filter_map(|(s, x, y)| TextBox::of(s, &text_mask(s, size), bx + x, by + y)));
    }
    record(boxes);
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
