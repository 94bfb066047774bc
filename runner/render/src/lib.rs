//! # polycmc-render — the figures' offscreen rasterizer and compositor
//!
//! Purpose: turn triangle meshes and the fields on them into the thesis' figures as RGBA8 pixels,
//! identically on every machine, with no GPU, no window and no knowledge of geometry algorithms
//! or of the experiment engine. The experiment kinds (`polycmc-kinds`) build meshes from `geom`,
//! draw them here and hand the resulting [`Png`] to the engine, which writes it as a PNG
//! artefact; this crate depends on neither.
//!
//! A small deterministic offscreen renderer: triangle rasterization with a z-buffer, a pinhole
//! camera (eye, target, up, vertical field of view), per-fragment colours from a callback (face,
//! barycentric coordinates) — so per-vertex colours, per-face colours and texture lookups all
//! fit — with flat or two-sided Lambert shading, into an RGBA8 buffer. Supersampling (k × k
//! samples per pixel) smooths edges.
//!
//! On top of it, figures: [`Scene`] (a [`Mesh`] with a [`ScalarField`], [`Arrows`], a
//! [`Wireframe`] and [`Polyline`]s), [`multi_view`] / [`compose`] (several captioned views, a title and a
//! [`colour_bar`] in one image), symmetry copies ([`Mesh::replicate`], [`generate_group`]) and
//! non-conforming surfaces ([`Mesh::crouzeix_raviart`]). Text uses the embedded DejaVu Sans with a small markup for
//! sub- and superscripts and TeX-named symbols (see [`text_mask`]).
//! Everything is single-threaded f64/f32 arithmetic in a fixed order: the same input gives the
//! same bytes. A background with alpha 0 gives a transparent image.

mod colorbar;
mod colormap;
mod field;
mod figure;
mod font;
mod image;
mod mesh;
mod rasterizer;
mod scene;
mod text;

pub use colorbar::{bar_width, colour_bar, nice_ticks, range_label, ColourBar, BAR_WIDTH};
pub use colormap::{categorical, diverging, viridis};
pub use field::{Arrows, ColourMap, ScalarField, Values, NORMAL_COLOUR, TANGENT_COLOUR};
pub use figure::{compose, multi_view, text_boxes, Layout, Panel, TextBox, View};
pub use image::{rgba8, Image, Png};
pub use mesh::{generate_group, reflection, replicate_values, replicate_vectors, Mesh, SymmetryError};
pub use rasterizer::{render, Camera, Canvas, RenderOptions, Shading, LINE_REFERENCE};
pub use scene::{draw_scene, Polyline, Scene, Wireframe};
pub use text::{draw_mask, draw_text, markup_runs, symbol, text_mask, TextMask, TextRun};

pub use font::register_font;

/// RGBA8 pixels (`4·width·height` bytes, rows top to bottom) as a named PNG image.
pub fn png(name: &str, width: u32, height: u32, rgba: Vec<u8>) -> Png {
    Png { name: name.to_string(), width, height, rgba }
}

/// Linear interpolation of per-vertex colours: the callback for [`render`] that colours face f at
/// barycentric b by Σ bᵢ c\[faces\[f\]\[i\]\].
pub fn vertex_colours<'a>(
    faces: &'a [[usize; 3]],
    colours: &'a [[f32; 3]],
) -> impl Fn(usize, [f64; 3]) -> [f32; 3] + 'a {
    move |f, b| {
        let [i, j, k] = faces[f];
        let mut c = [0.0f32; 3];
        for ch in 0..3 {
            c[ch] = b[0] as f32 * colours[i][ch] + b[1] as f32 * colours[j][ch] + b[2] as f32 * colours[k][ch];
        }
        c
    }
}

#[cfg(test)]
mod tests;
