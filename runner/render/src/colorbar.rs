//! The colour key of a scalar field: a vertical gradient with the range's ends and the "nice"
//! values between them (multiples of 1, 2, 2.5 or 5 × 10ᵏ, as many as fit) written beside it at
//! their heights with a tick mark each, and the field's name above.

use super::field::ScalarField;
use super::image::{rgba8, Image};
use super::text::{draw_text, text_mask};

/// Width of a colour-bar image of the smallest label size.
pub const BAR_WIDTH: u32 = 120;
const LABEL_SIZE: u32 = 14;

/// Label size of a colour bar `height` pixels high: 14 px, or 3 % of the height when larger.
pub(crate) fn label_size(height: u32) -> u32 {
    LABEL_SIZE.max((0.03 * height as f64).round() as u32)
}

/// Width of the colour bar `height` pixels high ([`BAR_WIDTH`] grown with its labels).
pub fn bar_width(height: u32) -> u32 {
    BAR_WIDTH * label_size(height) / LABEL_SIZE
}

/// Width of the key of `field` `height` pixels high: [`bar_width`], or wider for the names of
/// its categories and its label.
pub(crate) fn key_width(field: &ScalarField, height: u32) -> u32 {
    let size = label_size(height);
    let k = |v: u32| v * size / LABEL_SIZE;
    let names = field.categories.iter().map(|(n, _)| k(32) + size / 2 + text_mask(n, size).width + k(4));
    let label = text_mask(&field.label, size).width + 8;
    names.fold(bar_width(height).max(label), u32::max)
}

/// A rendered colour bar and where its parts are.
#[derive(Debug, Clone, PartialEq)]
pub struct ColourBar {
    /// The image (`BAR_WIDTH` × the requested height).
    pub image: Image,
    /// Gradient rectangle (x0, y0, x1, y1), inclusive–exclusive; the top row is the range's
    /// upper end.
    pub bar: (u32, u32, u32, u32),
    /// Each label's text and top-left corner.
    pub labels: Vec<(String, i64, i64)>,
}

/// Compact text of a range end: four significant digits, trailing zeros dropped, exponent form
/// outside [10⁻³, 10⁴) — e.g. `0`, `-1.25`, `3.5`, `1.235e-5`.
pub fn range_label(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return if v.is_nan() {
            "NaN".into()
        } else if v.is_infinite() {
            format!("{v}")
        } else {
            "0".into()
        };
    }
    let a = v.abs();
    if (1e-3..1e4).contains(&a) {
        let decimals = (3 - a.log10().floor() as i32).max(0) as usize;
        let s = format!("{v:.decimals$}");
        if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            s
        }
    } else {
        let s = format!("{v:.3e}");
        let (m, e) = s.split_once('e').unwrap_or((&s, "0"));
        let m = if m.contains('.') { m.trim_end_matches('0').trim_end_matches('.') } else { m };
        format!("{m}e{e}")
    }
}

/// The multiples of a "nice" step (1, 2, 2.5 or 5 × 10ᵏ, the smallest with at most `most` of them
/// in the range) strictly inside (lo, hi), ascending; none for an empty or non-finite range.
pub fn nice_ticks(lo: f64, hi: f64, most: usize) -> Vec<f64> {
    let span = hi - lo;
    if !(span.is_finite() && span > 0.0) || most == 0 {
        return Vec::new();
    }
    let raw = span / most as f64;
    let decade = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 2.5, 5.0, 10.0].iter().map(|m| m * decade).find(|&s| s >= raw).unwrap_or(10.0 * decade);
    let first = (lo / step).floor() as i64 + 1;
    // k·step with an integer k: 0 stays exactly 0.
    (first..).map(|k| k as f64 * step).take_while(|&v| v < hi).filter(|&v| v > lo).collect()
}

/// A colour bar of `height` pixels for `field`, on `background`.
pub fn colour_bar(field: &ScalarField, height: u32, background: [u8; 4]) -> ColourBar {
    let size = label_size(height);
    let k = |v: u32| v * size / LABEL_SIZE;
    let mut img = Image::new(key_width(field, height), height, background);
    let ink = [20, 20, 20, 255];
    let name_h = text_mask(&field.label, size).height as i64;
    let (x0, x1) = (k(12), k(32));
    let y0 = (name_h + k(16) as i64).min(height as i64 / 3) as u32;
    let y1 = height.saturating_sub(k(16)).max(y0 + 2);
    if !field.categories.is_empty() {
        return discrete_key(&field.label, &field.categories, img, size, (x0, x1), y0, y1);
    }
    if field.discrete && field.range.1 >= field.range.0 && field.range.1 - field.range.0 <= 32.0 {
        let (lo, hi) = field.range;
        let entries: Vec<(String, [f32; 3])> = (lo.ceil() as i64..=hi.floor() as i64)
            .rev()
            .map(|v| (v.to_string(), field.map.at(if hi > lo { (v as f64 - lo) / (hi - lo) } else { 0.0 })))
            .collect();
        return discrete_key(&field.label, &entries, img, size, (x0, x1), y0, y1);
    }
    for y in y0..y1 {
        let t = 1.0 - (y - y0) as f64 / (y1 - 1 - y0).max(1) as f64;
        img.fill_rect(x0 as i64, y as i64, x1 - x0, 1, rgba8(field.map.at(t)));
    }
    let (lo, hi) = field.range;
    // The row of value v: hi on the top row y0, lo on the bottom row y1 − 1.
    let row = |v: f64| y0 as i64 + ((hi - v) / (hi - lo) * (y1 - 1 - y0) as f64).round() as i64;
    // At most one tick per three label heights; a tick whose label would come closer than
    // LABEL_SIZE + 2 pixels to an end's label is left out.
    let room = (y1 - y0) as i64 / (3 * size as i64);
    let gap = size as i64 + 2;
    let mut marks = vec![(hi, y0 as i64)];
    let inner: Vec<(f64, i64)> =
        nice_ticks(lo, hi, room.max(0) as usize).into_iter().rev().map(|v| (v, row(v))).collect();
    marks.extend(inner.into_iter().filter(|&(_, y)| y - y0 as i64 >= gap && y1 as i64 - 1 - y >= gap));
    if lo < hi {
        marks.push((lo, y1 as i64 - 1));
    }
    let mut labels = vec![(field.label.clone(), 4, 2)];
    // From a label's top to the middle of its digits (half their 0.73-size height above the baseline).
    let half = text_mask("0", size).baseline as i64 - (0.365 * size as f64).round() as i64;
    for &(v, y) in &marks {
        img.fill_rect(x1 as i64, y, k(4), 1.max(k(1)), ink);
        labels.push((range_label(v), (x1 + k(6)) as i64, y - half));
    }
    for (s, x, y) in &labels {
        draw_text(&mut img, *x, *y, s, size, ink);
    }
    ColourBar { image: img, bar: (x0, y0, x1, y1), labels }
}

/// A key of swatches: one per entry, top to bottom, in its colour with its name beside it (the
/// integers of a discrete field from the largest, or named categories).
fn discrete_key(
    label: &str,
    entries: &[(String, [f32; 3])],
    mut img: Image,
    size: u32,
    (x0, x1): (u32, u32),
    y0: u32,
    y1: u32,
) -> ColourBar {
    let ink = [20, 20, 20, 255];
    let step = ((y1 - y0) / entries.len().max(1) as u32).min(2 * size);
    let mut labels = vec![(label.to_string(), 4, 2)];
    for (i, (name, colour)) in entries.iter().enumerate() {
        let y = y0 + i as u32 * step;
        img.fill_rect(x0 as i64, y as i64, x1 - x0, step * 4 / 5, rgba8(*colour));
        let top =
            y as i64 + (step * 2 / 5) as i64 - text_mask("0", size).baseline as i64 + (0.365 * size as f64) as i64;
        labels.push((name.clone(), (x1 + size / 2) as i64, top));
    }
    for (s, x, y) in &labels {
        draw_text(&mut img, *x, *y, s, size, ink);
    }
    ColourBar { image: img, bar: (x0, y0, x1, y0 + step * entries.len() as u32), labels }
}
