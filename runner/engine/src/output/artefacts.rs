//! Writing a point's artefacts: PNG (image crate), OpenEXR (exr crate, f32 channels), meshes as
//! OBJ and PLY, meshes with fields as binary PLY, dense arrays as NumPy `.npy`, sparse matrices
//! as MatrixMarket, and text.

use std::path::{Path, PathBuf};

use crate::error::{Error, Result};
use crate::kind::Artefact;
use crate::output::mtx::encode_mtx;
use crate::output::npy::encode_npy;
use crate::output::ply::encode_ply_fields;
use crate::output::write_atomic;

/// Writes one artefact under `dir`; returns the file names written (relative to `dir`).
pub fn write(dir: &Path, a: &Artefact) -> Result<Vec<String>> {
    match a {
        Artefact::Png { name, width, height, rgba } => {
            let file = with_ext(name, "png");
            write_atomic(
                &dir.join(&file),
                &encode_png(*width, *height, rgba).map_err(|m| Error::io(&dir.join(&file), m))?,
            )?;
            Ok(vec![file])
        }
        Artefact::Exr { name, width, height, channels } => {
            let file = with_ext(name, "exr");
            let bytes = encode_exr(*width, *height, channels).map_err(|m| Error::io(&dir.join(&file), m))?;
            write_atomic(&dir.join(&file), &bytes)?;
            Ok(vec![file])
        }
        Artefact::Mesh { name, positions, faces } => {
            let (obj, ply) = (with_ext(name, "obj"), with_ext(name, "ply"));
            write_atomic(&dir.join(&obj), encode_obj(positions, faces).as_bytes())?;
            write_atomic(&dir.join(&ply), encode_ply(positions, faces).as_bytes())?;
            Ok(vec![obj, ply])
        }
        Artefact::Text { name, contents } => {
            write_atomic(&dir.join(name), contents.as_bytes())?;
            Ok(vec![name.clone()])
        }
        Artefact::FieldMesh { name, positions, faces, scalars, vectors } => {
            let file = with_ext(name, "ply");
            let bytes =
                encode_ply_fields(positions, faces, scalars, vectors).map_err(|m| Error::io(&dir.join(&file), m))?;
            write_atomic(&dir.join(&file), &bytes)?;
            Ok(vec![file])
        }
        Artefact::Array { name, shape, data } => {
            let file = with_ext(name, "npy");
            let bytes = encode_npy(shape, data).map_err(|m| Error::io(&dir.join(&file), m))?;
            write_atomic(&dir.join(&file), &bytes)?;
            Ok(vec![file])
        }
        Artefact::Sparse { name, rows, cols, entries, symmetric } => {
            let file = with_ext(name, "mtx");
            let text = encode_mtx(*rows, *cols, entries, *symmetric).map_err(|m| Error::io(&dir.join(&file), m))?;
            write_atomic(&dir.join(&file), text.as_bytes())?;
            Ok(vec![file])
        }
    }
}

fn with_ext(name: &str, ext: &str) -> String {
    let p = PathBuf::from(name);
    if p.extension().is_some_and(|e| e == ext) {
        name.to_string()
    } else {
        format!("{name}.{ext}")
    }
}

/// PNG bytes of an RGBA8 image.
pub fn encode_png(width: u32, height: u32, rgba: &[u8]) -> std::result::Result<Vec<u8>, String> {
    if rgba.len() != 4 * width as usize * height as usize {
        return Err(format!("PNG buffer has {} bytes, expected 4·{width}·{height}", rgba.len()));
    }
    let mut out = std::io::Cursor::new(Vec::new());
    image::write_buffer_with_format(
        &mut out,
        rgba,
        width,
        height,
        image::ColorType::Rgba8,
        image::ImageOutputFormat::Png,
    )
    .map_err(|e| e.to_string())?;
    Ok(out.into_inner())
}

fn encode_exr(width: u32, height: u32, channels: &[(String, Vec<f32>)]) -> std::result::Result<Vec<u8>, String> {
    use exr::prelude::*;
    let n = width as usize * height as usize;
    if channels.is_empty() {
        return Err("EXR artefact without channels".into());
    }
    if let Some((c, _)) = channels.iter().find(|(_, d)| d.len() != n) {
        return Err(format!("EXR channel `{c}` does not have {width}·{height} samples"));
    }
    let list: SmallVec<[AnyChannel<FlatSamples>; 4]> =
        channels.iter().map(|(name, data)| AnyChannel::new(name.as_str(), FlatSamples::F32(data.clone()))).collect();
    let layer = Layer::new(
        (width as usize, height as usize),
        LayerAttributes::named("main"),
        Encoding::SMALL_LOSSLESS,
        AnyChannels::sort(list),
    );
    let mut out = std::io::Cursor::new(Vec::new());
    Image::from_layer(layer).write().non_parallel().to_buffered(&mut out).map_err(|e| e.to_string())?;
    Ok(out.into_inner())
}

/// Wavefront OBJ: positions with shortest round-trip precision, 1-based faces.
fn encode_obj(positions: &[[f64; 3]], faces: &[[usize; 3]]) -> String {
    let mut s = String::with_capacity(40 * (positions.len() + faces.len()));
    for p in positions {
        s.push_str(&format!("v {} {} {}\n", p[0], p[1], p[2]));
    }
    for f in faces {
        s.push_str(&format!("f {} {} {}\n", f[0] + 1, f[1] + 1, f[2] + 1));
    }
    s
}

fn encode_ply(positions: &[[f64; 3]], faces: &[[usize; 3]]) -> String {
    let mut s = format!(
        "ply\nformat ascii 1.0\nelement vertex {}\nproperty double x\nproperty double y\nproperty double z\nelement face {}\nproperty list uchar int vertex_indices\nend_header\n",
        positions.len(),
        faces.len()
    );
    for p in positions {
        s.push_str(&format!("{} {} {}\n", p[0], p[1], p[2]));
    }
    for f in faces {
        s.push_str(&format!("3 {} {} {}\n", f[0], f[1], f[2]));
    }
    s
}
