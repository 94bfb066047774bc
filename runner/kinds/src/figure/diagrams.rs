//! Flat diagrams drawn from computed data (vertex stars unfolded into the plane, triangle
//! hierarchies over a planar domain): coloured triangles, segments, dots and labels seen
//! straight from above, and the key of category colours (one swatch and its name per category)
//! that such diagrams carry beside them.

use std::f64::consts::PI;

use glam::DVec3;

use super::common::options;
use polycmc_render::{draw_mask, text_mask, Camera, Canvas, Image, Panel, RenderOptions, Shading, View};

/// Depth tolerance of segments drawn on the triangles (that of the renderer's scene lines).
const LINE_BIAS: f64 = 2e-3;
const INK: [u8; 4] = [20, 20, 20, 255];

/// What a diagram shows, in world coordinates (z up; a flat diagram lies in z ≈ 0).
#[derive(Default)]
pub(super) struct Diagram {
    /// Filled triangles with their colours.
    pub triangles: Vec<([DVec3; 3], [f32; 3])>,
    /// Segments: ends, colour, width (pixels at a 320-pixel image).
    pub lines: Vec<(DVec3, DVec3, [f32; 3], f64)>,
    /// Dots: centre and colour (radius 1 % of the image).
    pub dots: Vec<(DVec3, [f32; 3])>,
    /// Labels (markup) centred at their points.
    pub labels: Vec<(DVec3, String)>,
}

impl Diagram {
    /// A triangle's edges as segments.
    pub(super) fn outline(&mut self, t: [DVec3; 3], colour: [f32; 3], width: f64) {
        for k in 0..3 {
            self.lines.push((t[k], t[(k + 1) % 3], colour, width));
        }
    }

    /// An annular band between radii r0 < r1 around `centre` from angle a0 to a1 (radians, in
    /// the plane z = centre.z + lift), as triangles of `colour`.
    pub(super) fn band(&mut self, centre: DVec3, (r0, r1): (f64, f64), (a0, a1): (f64, f64), colour: [f32; 3]) {
        let steps = ((a1 - a0).abs() / (PI / 48.0)).ceil().max(1.0) as usize;
        let at = |r: f64, a: f64| centre + DVec3::new(r * a.cos(), r * a.sin(), 0.0);
        for k in 0..steps {
            let (s, t) = (a0 + (a1 - a0) * k as f64 / steps as f64, a0 + (a1 - a0) * (k + 1) as f64 / steps as f64);
            self.triangles.push(([at(r0, s), at(r1, s), at(r1, t)], colour));
            self.triangles.push(([at(r0, s), at(r1, t), at(r0, t)], colour));
        }
    }

    /// The diagram in a `size`-pixel square seen straight from above, framed on its triangles,
    /// lines and labels and the points `frame`.
    pub(super) fn top_view(&self, size: u32, frame: &[DVec3]) -> Image {
        let mut pts: Vec<DVec3> = self.triangles.iter().flat_map(|(t, _)| *t).collect();
        pts.extend(self.lines.iter().flat_map(|l| [l.0, l.1]));
        pts.extend(frame);
        // Labels are centred at their points: frame them with room for half a label each side.
        let (lo, hi) = pts.iter().fold((DVec3::INFINITY, DVec3::NEG_INFINITY), |(a, b), &q| (a.min(q), b.max(q)));
        let room = 0.12 * (hi - lo).truncate().max_element();
        pts.extend(self.labels.iter().flat_map(|l| [l.0 - DVec3::X * room, l.0 + DVec3::X * room]));
        let camera = View { distance: 3.4, ..View::new(-90.0, 90.0, "") }.camera(&pts);
        let opts = RenderOptions { shading: Shading::Flat, ..options(size) };
        self.draw(&camera, &opts)
    }

    /// The diagram through `camera` with `opts`.
    pub(super) fn draw(&self, camera: &Camera, opts: &RenderOptions) -> Image {
        let mut c = Canvas::new(camera, opts);
        let positions: Vec<DVec3> = self.triangles.iter().flat_map(|(t, _)| *t).collect();
        let faces: Vec<[usize; 3]> = (0..self.triangles.len()).map(|k| [3 * k, 3 * k + 1, 3 * k + 2]).collect();
        c.triangles(&positions, &faces, |f, _| self.triangles[f].1);
        for &(a, b, colour, width) in &self.lines {
            c.segment(a, b, colour, width, LINE_BIAS);
        }
        let pixels: Vec<Option<(f64, f64)>> = self.dots.iter().map(|d| c.pixel_of(d.0)).collect();
        let labels: Vec<Option<(f64, f64)>> = self.labels.iter().map(|l| c.pixel_of(l.0)).collect();
        let mut img = c.finish();
        let unit = opts.width.min(opts.height) as f64;
        for (p, (_, colour)) in pixels.iter().zip(&self.dots) {
            if let Some((x, y)) = p {
                disc(&mut img, (*x, *y), (unit / 90.0).max(2.5), polycmc_render::rgba8(*colour));
            }
        }
        let size = label_size(opts.width.min(opts.height));
        for (p, (_, text)) in labels.iter().zip(&self.labels) {
            if let Some((x, y)) = p {
                let m = text_mask(text, size);
                draw_mask(&mut img, *x as i64 - m.width as i64 / 2, *y as i64 - m.height as i64 / 2, &m, INK);
            }
        }
        img
    }
}

/// Label type size in a `size`-pixel panel: 1/20 of it, at least 12 px.
pub(super) fn label_size(size: u32) -> u32 {
    (size / 20).max(12)
}

/// A filled disc of radius r (pixels) at (x, y).
fn disc(img: &mut Image, (x, y): (f64, f64), r: f64, colour: [u8; 4]) {
    let ri = r.ceil() as i64;
    for dy in -ri..=ri {
        for dx in -ri..=ri {
            if ((dx * dx + dy * dy) as f64) <= r * r {
                img.blend(x as i64 + dx, y as i64 + dy, colour, 1.0);
            }
        }
    }
}

/// The key of categories: per entry a swatch of its colour and its name (markup), one per line,
/// sized for panels of `size` pixels; a panel without caption (not lettered by `compose`).
pub(super) fn category_key(entries: &[([f32; 3], &str)], size: u32) -> Panel {
    let text = label_size(size);
    let masks: Vec<_> = entries.iter().map(|(_, name)| text_mask(name, text)).collect();
    let line = masks.iter().map(|m| m.height).max().unwrap_or(text) + text / 2;
    let swatch = text;
    let width = 2 * text + swatch + masks.iter().map(|m| m.width).max().unwrap_or(0);
    let height = line * entries.len() as u32 + text;
    let mut img = Image::new(width, height, super::common::BACKGROUND);
    for (k, ((colour, _), m)) in entries.iter().zip(&masks).enumerate() {
        let top = (text / 2 + k as u32 * line) as i64;
        let mid = top + line as i64 / 2;
        img.fill_rect(text as i64 / 2, mid - swatch as i64 / 2, swatch, swatch, polycmc_render::rgba8(*colour));
        draw_mask(&mut img, (text + swatch) as i64, mid - m.height as i64 / 2, m, INK);
    }
    Panel { image: img, caption: String::new() }
}

/// `angle` as a multiple of π in markup when it is one of kπ/8 (to 1e-9), else in radians.
pub(super) fn pi_fraction(angle: f64) -> String {
    let eighths = angle / (PI / 8.0);
    let k = eighths.round() as i64;
    if (eighths - k as f64).abs() > 1e-9 {
        return format!("{angle:.4}");
    }
    let g = gcd(k.unsigned_abs(), 8) as i64;
    let (num, den) = (k / g.max(1), 8 / g.max(1));
    let sign = if num < 0 { "−" } else { "" };
    let n = num.abs();
    match (n, den) {
        (0, _) => "0".into(),
        (1, 1) => format!("{sign}\\pi"),
        (_, 1) => format!("{sign}{n}\\pi"),
        (1, _) => format!("{sign}\\pi/{den}"),
        _ => format!("{sign}{n}\\pi/{den}"),
    }
}

fn gcd(a: u64, b: u64) -> u64 {
    if b == 0 {
        a
    } else {
        gcd(b, a % b)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pi_fractions_are_reduced() {
        assert_eq!(pi_fraction(1.5 * PI), "3\\pi/2");
        assert_eq!(pi_fraction(2.0 * PI), "2\\pi");
        assert_eq!(pi_fraction(PI / 4.0), "\\pi/4");
        assert_eq!(pi_fraction(-PI / 2.0), "−\\pi/2");
        assert_eq!(pi_fraction(0.0), "0");
        assert_eq!(pi_fraction(1.0), "1.0000");
    }
}
