//! Text for figures (captions, colour-bar labels), rasterized with the embedded DejaVu Sans that
//! the plots use (plotters + ab_glyph), so the pixels are the same on every machine. A string is
//! drawn white on black into a scratch bitmap; its red channel is the coverage mask that is then
//! composited in any colour onto any (also transparent) image.

use plotters::prelude::*;

use super::image::Image;

/// A coverage mask of rendered text: `width × height` values in 0..=255.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TextMask {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// Coverage per pixel, rows top to bottom.
    pub coverage: Vec<u8>,
}

/// Renders `text` at font size `size` (pixels) into a mask just large enough to hold it.
pub fn text_mask(text: &str, size: u32) -> TextMask {
    crate::register_font();
    let style = ("sans-serif", size as f64).into_font().color(&WHITE);
    let (w, h) = {
        let mut probe = vec![0u8; 3];
        let area = BitMapBackend::with_buffer(&mut probe, (1, 1)).into_drawing_area();
        area.estimate_text_size(text, &style).unwrap_or((size * text.chars().count() as u32, size))
    };
    let (w, h) = (w.max(1) + 2, h.max(size) + size / 3 + 2);
    let mut rgb = vec![0u8; 3 * (w * h) as usize];
    {
        let area = BitMapBackend::with_buffer(&mut rgb, (w, h)).into_drawing_area();
        // A failed draw leaves the mask empty: text is decoration, never a reason to fail a figure.
        let _ = area.draw_text(text, &style, (1, 1));
        let _ = area.present();
    }
    TextMask { width: w, height: h, coverage: rgb.chunks_exact(3).map(|p| p[0]).collect() }
}

/// Draws `text` with its top-left corner at (x, y) in `colour`.
pub fn draw_text(img: &mut Image, x: i64, y: i64, text: &str, size: u32, colour: [u8; 4]) {
    let m = text_mask(text, size);
    draw_mask(img, x, y, &m, colour);
}

/// Draws `text` horizontally centred on `cx` with its top at `y`.
pub fn draw_text_centred(img: &mut Image, cx: i64, y: i64, text: &str, size: u32, colour: [u8; 4]) {
    let m = text_mask(text, size);
    draw_mask(img, cx - m.width as i64 / 2, y, &m, colour);
}

/// Composites a mask in `colour` at (x, y).
pub fn draw_mask(img: &mut Image, x: i64, y: i64, m: &TextMask, colour: [u8; 4]) {
    for my in 0..m.height {
        for mx in 0..m.width {
            let a = m.coverage[(my * m.width + mx) as usize];
            if a > 0 {
                img.blend(x + mx as i64, y + my as i64, colour, a as f32 / 255.0);
            }
        }
    }
}
