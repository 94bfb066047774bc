//! A small deterministic offscreen renderer for figures: triangle rasterization with a z-buffer,
//! a pinhole camera (eye, target, up, vertical field of view), per-fragment colours from a
//! callback (face, barycentric coordinates) — so per-vertex colours, per-face colours and texture
//! lookups all fit — with flat or two-sided Lambert shading, into an RGBA8 buffer that becomes an
//! [`Artefact::Png`]. Supersampling (k × k samples per pixel) smooths edges.

mod colormap;
mod rasterizer;

pub use colormap::{categorical, diverging, viridis};
pub use rasterizer::{render, Camera, RenderOptions, Shading};

use crate::kind::Artefact;

/// An RGBA8 image as a PNG artefact.
pub fn png(name: &str, width: u32, height: u32, rgba: Vec<u8>) -> Artefact {
    Artefact::Png { name: name.to_string(), width, height, rgba }
}

/// Linear interpolation of per-vertex colours: the callback for [`render`] that colours face f at
/// barycentric b by Σ bᵢ c[faces[f][i]].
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
