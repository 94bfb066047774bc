//! An RGBA8 image with alpha-over compositing (Porter–Duff "over", straight alpha), the canvas
//! figures are assembled on.

/// RGBA8 pixels, rows top to bottom.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Image {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// `4·width·height` bytes.
    pub rgba: Vec<u8>,
}

impl Image {
    /// A `width × height` image filled with `background`.
    pub fn new(width: u32, height: u32, background: [u8; 4]) -> Image {
        Image { width, height, rgba: background.repeat(width as usize * height as usize) }
    }

    /// The pixel at (x, y).
    pub fn pixel(&self, x: u32, y: u32) -> [u8; 4] {
        let k = 4 * (y as usize * self.width as usize + x as usize);
        [self.rgba[k], self.rgba[k + 1], self.rgba[k + 2], self.rgba[k + 3]]
    }

    /// Composites `colour` with coverage `alpha` ∈ [0, 1] over the pixel at (x, y) (ignored
    /// outside the image).
    pub fn blend(&mut self, x: i64, y: i64, colour: [u8; 4], alpha: f32) {
        if x < 0 || y < 0 || x >= self.width as i64 || y >= self.height as i64 {
            return;
        }
        let k = 4 * (y as usize * self.width as usize + x as usize);
        let a = alpha.clamp(0.0, 1.0) * colour[3] as f32 / 255.0;
        if a <= 0.0 {
            return;
        }
        let da = self.rgba[k + 3] as f32 / 255.0;
        let oa = a + da * (1.0 - a);
        for c in 0..3 {
            let v = (colour[c] as f32 * a + self.rgba[k + c] as f32 * da * (1.0 - a)) / oa;
            self.rgba[k + c] = quantize(v);
        }
        self.rgba[k + 3] = quantize(oa * 255.0);
    }

    /// Composites `src` over this image with its top-left corner at (x, y): opaque source pixels
    /// are copied, transparent ones skipped (what [`Image::blend`] gives them, without its
    /// arithmetic), the others blended.
    pub fn draw(&mut self, src: &Image, x: i64, y: i64) {
        for sy in 0..src.height {
            let ty = y + sy as i64;
            if ty < 0 || ty >= self.height as i64 {
                continue;
            }
            for sx in 0..src.width {
                let tx = x + sx as i64;
                if tx < 0 || tx >= self.width as i64 {
                    continue;
                }
                let p = src.pixel(sx, sy);
                match p[3] {
                    0 => {}
                    255 => {
                        let k = 4 * (ty as usize * self.width as usize + tx as usize);
                        self.rgba[k..k + 4].copy_from_slice(&p);
                    }
                    a => self.blend(tx, ty, [p[0], p[1], p[2], 255], a as f32 / 255.0),
                }
            }
        }
    }

    /// Fills the rectangle [x, x + w) × [y, y + h) with `colour` (composited).
    pub fn fill_rect(&mut self, x: i64, y: i64, w: u32, h: u32, colour: [u8; 4]) {
        for yy in y..y + h as i64 {
            for xx in x..x + w as i64 {
                self.blend(xx, yy, colour, 1.0);
            }
        }
    }

    /// Number of pixels whose RGB is within `tol` (per channel) of `rgb` and that are opaque.
    pub fn count_colour(&self, rgb: [u8; 3], tol: u8) -> usize {
        self.rgba.chunks_exact(4).filter(|p| p[3] == 255 && (0..3).all(|c| p[c].abs_diff(rgb[c]) <= tol)).count()
    }

    /// The sub-image [x, x + w) × [y, y + h) (clipped to the image).
    pub fn crop(&self, x: u32, y: u32, w: u32, h: u32) -> Image {
        let (x, y) = (x.min(self.width), y.min(self.height));
        let (w, h) = (w.min(self.width - x), h.min(self.height - y));
        let mut rgba = Vec::with_capacity(4 * (w * h) as usize);
        for row in y..y + h {
            let k = 4 * (row * self.width + x) as usize;
            rgba.extend_from_slice(&self.rgba[k..k + 4 * w as usize]);
        }
        Image { width: w, height: h, rgba }
    }

    /// Cropped to the bounding box of the pixels that differ from `background`, grown by
    /// `margin` pixels on each side (within the image); a single background pixel if every
    /// pixel is background (an empty cell takes no room).
    pub fn crop_to_content(&self, background: [u8; 4], margin: u32) -> Image {
        // One pass over the rows: the first and last differing pixel of each.
        let (mut left, mut right, mut top, mut bottom) = (u32::MAX, 0, u32::MAX, 0);
        for (y, row) in self.rgba.chunks_exact(4 * self.width.max(1) as usize).enumerate() {
            let differs = |p: &[u8]| p != background;
            let Some(first) = row.chunks_exact(4).position(differs) else { continue };
            let last = row.chunks_exact(4).rposition(differs).unwrap_or(first);
            (left, right) = (left.min(first as u32), right.max(last as u32));
            (top, bottom) = (top.min(y as u32), y as u32);
        }
        if top == u32::MAX {
            return Image::new(1, 1, background);
        }
        let (x0, y0) = (left.saturating_sub(margin), top.saturating_sub(margin));
        self.crop(x0, y0, right + margin + 1 - x0, bottom + margin + 1 - y0)
    }

    /// As a PNG image named `name`.
    pub fn into_png(self, name: &str) -> Png {
        Png { name: name.to_string(), width: self.width, height: self.height, rgba: self.rgba }
    }
}

/// A finished figure: RGBA8 pixels with the file name (without `.png`) they are written under.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Png {
    /// File name without extension.
    pub name: String,
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// `4·width·height` bytes, rows top to bottom.
    pub rgba: Vec<u8>,
}

/// `v` rounded half away from zero and clamped to 0..=255, as `v.round().clamp(0.0, 255.0)`
/// gives it (NaN to 0), without the library call: for 0 ≤ v < 256 the fraction v − ⌊v⌋ is
/// exact in f32 (Sterbenz), so comparing it with ½ rounds exactly as `round` does.
pub(crate) fn quantize(v: f32) -> u8 {
    if v.is_nan() || v <= 0.0 {
        return 0;
    }
    if v >= 255.0 {
        return 255;
    }
    let i = v as u32;
    (i + (v - i as f32 >= 0.5) as u32) as u8
}

/// An RGB colour in [0, 1] as opaque RGBA8.
pub fn rgba8(c: [f32; 3]) -> [u8; 4] {
    let q = |v: f32| (v * 255.0).round().clamp(0.0, 255.0) as u8;
    [q(c[0]), q(c[1]), q(c[2]), 255]
}
