//! Text for figures (titles, captions, labels, colour-bar keys), laid out and rasterized here
//! with ab_glyph from the embedded DejaVu Sans, so the pixels are the same on every machine.
//!
//! A string is a small markup:
//! - `_x` / `_{…}` sets `x` / `…` as a subscript, `^x` / `^{…}` as a superscript (70 % size, the
//!   baseline 0.18 / 0.36 of the size below / above); groups nest;
//! - `\name` is a Greek letter or maths symbol by its TeX name (`\lambda` → λ, `\nabla` → ∇,
//!   `\partial` → ∂, `\times` → ×, …; see [`symbol`]); an unknown name is drawn as written;
//! - `\_`, `\^`, `\{`, `\}`, `\\` are the characters themselves; any other character (Unicode
//!   Greek included) is drawn as is.
//!
//! Every glyph is drawn whole: the mask is the union of the line box (font ascent to descent,
//! raised and lowered by the scripts) and every glyph's ink box, with a one-pixel margin, and the
//! glyphs' coverage (ab_glyph's exact-area rasterization of the outline) is accumulated into it.
//! The mask is then composited in any colour onto any (also transparent) image.

use std::sync::OnceLock;

use ab_glyph::{Font, FontRef, Glyph, GlyphId, PxScale, ScaleFont};

use super::image::Image;

/// Size of a sub- or superscript relative to its parent.
const SCRIPT_SCALE: f32 = 0.7;
/// Baseline shift of a subscript (down) and superscript (up) in units of the parent size.
const SUB_SHIFT: f32 = 0.18;
const SUP_SHIFT: f32 = 0.36;

/// A coverage mask of rendered text: `width × height` values in 0..=255.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TextMask {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// Row of the baseline of the main (unscripted) text.
    pub baseline: u32,
    /// Coverage per pixel, rows top to bottom.
    pub coverage: Vec<u8>,
}

impl TextMask {
    /// The box of the inked pixels (coverage > 0) as (x, y, width, height) in the mask; `None`
    /// for blank text.
    pub fn ink(&self) -> Option<(u32, u32, u32, u32)> {
        let (mut x0, mut y0, mut x1, mut y1) = (u32::MAX, u32::MAX, 0, 0);
        for (y, row) in self.coverage.chunks_exact(self.width.max(1) as usize).enumerate() {
            let Some(first) = row.iter().position(|&c| c > 0) else { continue };
            let last = row.iter().rposition(|&c| c > 0).unwrap_or(first);
            (x0, x1, y0, y1) = (x0.min(first as u32), x1.max(last as u32), y0.min(y as u32), y as u32);
        }
        (y0 != u32::MAX).then(|| (x0, y0, x1 + 1 - x0, y1 + 1 - y0))
    }
}

/// The embedded DejaVu Sans (regular).
pub(crate) fn font() -> &'static FontRef<'static> {
    static FONT: OnceLock<FontRef<'static>> = OnceLock::new();
    // The embedded font is a valid TrueType file: parsing it cannot fail.
    FONT.get_or_init(|| FontRef::try_from_slice(dejavu::sans::regular()).expect("embedded DejaVu Sans parses"))
}

/// The character of a TeX-style symbol name (`lambda` → λ), if known.
pub fn symbol(name: &str) -> Option<char> {
    const TABLE: &[(&str, char)] = &[
        ("alpha", 'α'),
        ("beta", 'β'),
        ("gamma", 'γ'),
        ("delta", 'δ'),
        ("epsilon", 'ε'),
        ("zeta", 'ζ'),
        ("eta", 'η'),
        ("theta", 'θ'),
        ("kappa", 'κ'),
        ("lambda", 'λ'),
        ("mu", 'μ'),
        ("nu", 'ν'),
        ("xi", 'ξ'),
        ("pi", 'π'),
        ("rho", 'ρ'),
        ("sigma", 'σ'),
        ("tau", 'τ'),
        ("phi", 'φ'),
        ("chi", 'χ'),
        ("psi", 'ψ'),
        ("omega", 'ω'),
        ("Gamma", 'Γ'),
        ("Delta", 'Δ'),
        ("Theta", 'Θ'),
        ("Lambda", 'Λ'),
        ("Xi", 'Ξ'),
        ("Pi", 'Π'),
        ("Sigma", 'Σ'),
        ("Phi", 'Φ'),
        ("Psi", 'Ψ'),
        ("Omega", 'Ω'),
        ("nabla", '∇'),
        ("partial", '∂'),
        ("times", '×'),
        ("cdot", '·'),
        ("pm", '±'),
        ("le", '≤'),
        ("ge", '≥'),
        ("ne", '≠'),
        ("approx", '≈'),
        ("infty", '∞'),
        ("subset", '⊂'),
        ("in", '∈'),
        ("to", '→'),
        ("prime", '′'),
        ("sqrt", '√'),
    ];
    TABLE.iter().find(|(n, _)| *n == name).map(|&(_, c)| c)
}

/// One glyph placed by the layout: its character, size and pen position (x, baseline y) in
/// pixels relative to the start of the main baseline (y down).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Placed {
    id: GlyphId,
    size: f32,
    x: f32,
    y: f32,
}

/// Lays out the markup `text` at `size` pixels: the placed glyphs and the pen's end x.
fn layout(text: &str, size: f32) -> (Vec<Placed>, f32) {
    let f = font();
    let mut out = Vec::new();
    let mut pen = 0.0f32;
    let mut prev: Option<(GlyphId, f32)> = None;
    parse(text, size, &mut |c, size, y| put(f, c, size, y, &mut out, &mut pen, &mut prev));
    (out, pen)
}

/// A run of the markup's characters at one size and baseline: `scale` times the base size,
/// its baseline `shift` base sizes below the main one (negative: above).
#[derive(Debug, Clone, PartialEq)]
pub struct TextRun {
    /// The characters (symbols resolved).
    pub text: String,
    /// Size relative to the base size.
    pub scale: f32,
    /// Baseline shift in base sizes, down.
    pub shift: f32,
}

/// The markup `text` as runs of one size and baseline each, for drawing it with another text
/// engine (plots, SVG).
pub fn markup_runs(text: &str) -> Vec<TextRun> {
    let mut runs: Vec<TextRun> = Vec::new();
    parse(text, 1.0, &mut |c, scale, shift| match runs.last_mut() {
        Some(r) if r.scale == scale && r.shift == shift => r.text.push(c),
        _ => runs.push(TextRun { text: c.to_string(), scale, shift }),
    });
    runs
}

/// Parses the markup `text` at `size`, passing each character with its size and baseline y
/// (down) to `emit`.
fn parse(text: &str, size: f32, emit: &mut dyn FnMut(char, f32, f32)) {
    let chars: Vec<char> = text.chars().collect();
    parse_group(&chars, &mut 0, size, 0.0, false, emit);
}

/// Parses the characters from `*i` to the end of `chars` (or to the `}` closing this group when
/// `in_group`) at `size` on the baseline `y`.
fn parse_group(chars: &[char], i: &mut usize, size: f32, y: f32, in_group: bool, emit: &mut dyn FnMut(char, f32, f32)) {
    while *i < chars.len() {
        let c = chars[*i];
        *i += 1;
        match c {
            '}' if in_group => return,
            '_' | '^' if *i < chars.len() => {
                let (s, dy) = if c == '_' { (SUB_SHIFT, 1.0) } else { (SUP_SHIFT, -1.0) };
                let (small, base) = (size * SCRIPT_SCALE, y + dy * s * size);
                if chars[*i] == '{' {
                    *i += 1;
                    parse_group(chars, i, small, base, true, emit);
                } else {
                    let one = [chars[*i]];
                    *i += 1;
                    parse_group(&one, &mut 0, small, base, false, emit);
                }
            }
            '\\' if *i < chars.len() => {
                let start = *i;
                while *i < chars.len() && chars[*i].is_ascii_alphabetic() {
                    *i += 1;
                }
                if *i == start {
                    // An escaped character: `\_`, `\{`, `\\`, …
                    *i += 1;
                    emit(chars[start], size, y);
                } else {
                    let name: String = chars[start..*i].iter().collect();
                    match symbol(&name) {
                        Some(s) => emit(s, size, y),
                        None => "\\".chars().chain(name.chars()).for_each(|c| emit(c, size, y)),
                    }
                }
            }
            c => emit(c, size, y),
        }
    }
}

/// Places character `c` at the pen (kerned against the previous glyph of the same size).
fn put(
    f: &FontRef<'static>,
    c: char,
    size: f32,
    y: f32,
    out: &mut Vec<Placed>,
    pen: &mut f32,
    prev: &mut Option<(GlyphId, f32)>,
) {
    let scaled = f.as_scaled(PxScale::from(size));
    let id = f.glyph_id(c);
    if let Some((p, s)) = *prev {
        if s == size {
            *pen += scaled.kern(p, id);
        }
    }
    out.push(Placed { id, size, x: *pen, y });
    *pen += scaled.h_advance(id);
    *prev = Some((id, size));
}

/// Renders the markup `text` at font size `size` (pixels) into a mask holding every glyph whole.
pub fn text_mask(text: &str, size: u32) -> TextMask {
    let f = font();
    let size = size.max(1) as f32;
    let (placed, end) = layout(text, size);
    let scaled = f.as_scaled(PxScale::from(size));
    // The line box: ascent above and descent below the main baseline, extended by the scripts'.
    let (mut top, mut bottom, mut left, mut right) = (-scaled.ascent(), -scaled.descent(), 0.0f32, end);
    let outlines: Vec<_> = placed
        .iter()
        .filter_map(|p| {
            let g: Glyph = p.id.with_scale_and_position(PxScale::from(p.size), ab_glyph::point(p.x, p.y));
            let s = f.as_scaled(PxScale::from(p.size));
            top = top.min(p.y - s.ascent());
            bottom = bottom.max(p.y - s.descent());
            f.outline_glyph(g)
        })
        .collect();
    for o in &outlines {
        let b = o.px_bounds();
        (top, bottom, left, right) = (top.min(b.min.y), bottom.max(b.max.y), left.min(b.min.x), right.max(b.max.x));
    }
    // One pixel of margin on every side; the origin of the layout lands at (ox, oy).
    let (ox, oy) = (1 - left.floor() as i64, 1 - top.floor() as i64);
    let width = (ox + right.ceil() as i64 + 1).max(1) as u32;
    let height = (oy + bottom.ceil() as i64 + 1).max(1) as u32;
    let mut acc = vec![0.0f32; (width * height) as usize];
    for o in &outlines {
        let b = o.px_bounds();
        let (bx, by) = (ox + b.min.x as i64, oy + b.min.y as i64);
        o.draw(|x, y, c| {
            let (px, py) = (bx + x as i64, by + y as i64);
            if (0..width as i64).contains(&px) && (0..height as i64).contains(&py) {
                acc[(py as u32 * width + px as u32) as usize] += c;
            }
        });
    }
    let coverage = acc.iter().map(|&c| (c.clamp(0.0, 1.0) * 255.0).round() as u8).collect();
    TextMask { width, height, baseline: oy as u32, coverage }
}

/// Draws `text` with its top-left corner at (x, y) in `colour`.
pub fn draw_text(img: &mut Image, x: i64, y: i64, text: &str, size: u32, colour: [u8; 4]) {
    let m = text_mask(text, size);
    draw_mask(img, x, y, &m, colour);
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
