//! Interactive mesh viewers in the report: every OBJ/PLY mesh of a point folder is read here (so a
//! corrupt file is caught and reported in the page), decimated past [`MAX_FACES`], and embedded as
//! little-endian typed arrays in base64 inside `<script type="application/octet-stream">`, with
//! its layout in a JSON `<script>`; `assets/viewer.js` draws it with the vendored three.js (see
//! [`library`]). Pages work from `file://` (nothing fetched) and from `polycmc serve`.
//!
//! Binary layout, in this order, all 4-byte little-endian: positions f32[3n], faces u32[3f],
//! boundary edges u32[2b], each scalar f32[n], each vector f32[3n].

mod decimate;
mod library;
mod mesh;

use std::path::Path;

use base64::Engine as _;

use super::html::{esc, url};
use crate::output::table::Table;
use mesh::ViewMesh;

/// The most faces a viewer draws; a larger mesh is shown decimated with a link to the file.
pub const MAX_FACES: usize = 200_000;

/// The "Meshes" section of an experiment page: per point folder, a viewer per mesh artefact (a
/// `.ply` and an `.obj` of the same stem are one artefact, shown from the PLY), followed once by
/// the library. Empty when no point wrote a mesh.
pub fn section(out: &Path, points: &Table) -> String {
    let Some(c) = points.column("folder") else { return String::new() };
    let mut viewers = String::new();
    let mut k = 0;
    for r in &points.rows {
        let folder = &r[c];
        let files = super::folder_files(&out.join(folder));
        let meshes: Vec<&String> = files
            .iter()
            .filter(|f| f.ends_with(".ply") || (f.ends_with(".obj") && !files.contains(&f.replace(".obj", ".ply"))))
            .collect();
        if meshes.is_empty() {
            continue;
        }
        viewers.push_str(&format!("<h3 class=\"viewer-point\">{}</h3>", esc(folder)));
        for f in meshes {
            let stem = f.rsplit_once('.').map_or(f.as_str(), |(s, _)| s);
            let siblings: Vec<&String> = files
                .iter()
                .filter(|g| g.rsplit_once('.').is_some_and(|(s, e)| s == stem && (e == "ply" || e == "obj")))
                .collect();
            viewers.push_str(&viewer(k, out, folder, f, &siblings));
            k += 1;
        }
    }
    if k == 0 {
        return String::new();
    }
    format!(
        "<h2>Meshes</h2><p class=\"viewer-help\">Drag to rotate, wheel to zoom, right-drag (or shift-drag) to pan. \
Scalars colour the surface (a diverging map centred at 0 when a field takes both signs); vectors are drawn as arrows \
at most {ARROWS} per mesh, the longest {ARROW_FRACTION} of the bounding-box diagonal; “animate” moves the surface \
along a vector field, x + t·v with t oscillating (for <code>modes.ply</code> the normal variation x + t·φ N).</p>{VIEWER_STYLE}{viewers}{}",
        library::scripts()
    )
}

/// Arrow glyphs per viewer at most (vertices thinned by a stride), and the longest arrow's length
/// as a fraction of the bounding-box diagonal; read by viewer.js from the meta.
const ARROWS: usize = 400;
const ARROW_FRACTION: f32 = 0.08;

const VIEWER_STYLE: &str = "<style>.viewer{display:inline-block;vertical-align:top;margin:.5em;border:1px solid #ccc;padding:4px;font-size:.85em}\
.viewer canvas{display:block}.viewer-bar{display:flex;flex-wrap:wrap;gap:.4em;align-items:center;margin-top:4px}\
.viewer-title{font-weight:bold}.viewer-error{color:#b00;font-weight:bold;max-width:640px;white-space:normal}</style>";

/// One viewer: the mesh embedded, or the reason it cannot be shown.
fn viewer(k: usize, out: &Path, folder: &str, file: &str, siblings: &[&String]) -> String {
    let rel = format!("{folder}/{file}");
    let links: Vec<String> =
        siblings.iter().map(|s| format!("<a href=\"{}\">{}</a>", url(&format!("{folder}/{s}")), esc(s))).collect();
    let title = format!("<div class=\"viewer-title\">{} ({})</div>", esc(&rel), links.join(", "));
    let full = match mesh::read(&out.join(folder).join(file)) {
        Ok(m) => m,
        Err(e) => {
            return format!(
                "<div class=\"viewer\" id=\"viewer-{k}\" data-state=\"error\">{title}<p class=\"viewer-error\">cannot show {}: {}</p></div>",
                esc(&rel),
                esc(&e)
            )
        }
    };
    let decimated = decimate::decimate(&full, MAX_FACES);
    let note = decimated.as_ref().map_or(String::new(), |d| {
        format!(
            "<p class=\"viewer-note\">{} vertices, {} faces: shown decimated to {} vertices, {} faces (vertex clustering); \
the full mesh is <a href=\"{}\">{}</a>.</p>",
            full.positions.len(),
            full.faces.len(),
            d.positions.len(),
            d.faces.len(),
            url(&rel),
            esc(file)
        )
    });
    let shown = decimated.as_ref().unwrap_or(&full);
    let (meta, bytes) = embed(shown);
    let meta = serde_json::json!({
        "name": rel,
        "file_vertices": full.positions.len(),
        "file_faces": full.faces.len(),
        "max_arrows": ARROWS,
        "arrow_fraction": ARROW_FRACTION,
        "layout": meta,
    });
    format!(
        "<div class=\"viewer\" id=\"viewer-{k}\" data-state=\"pending\" data-file-vertices=\"{}\" data-file-faces=\"{}\">{title}{note}\
<script type=\"application/json\" class=\"viewer-meta\">{}</script>\
<script type=\"application/octet-stream\" class=\"viewer-data\">{}</script></div>\n",
        full.positions.len(),
        full.faces.len(),
        meta.to_string().replace("</", "<\\/"),
        base64::engine::general_purpose::STANDARD.encode(bytes)
    )
}

/// The binary arrays of `m` (see the module doc) and the JSON describing them: counts, names,
/// and each scalar's range and each vector's largest length (for the colour bar and the arrows).
fn embed(m: &ViewMesh) -> (serde_json::Value, Vec<u8>) {
    let boundary = decimate::boundary_edges(&m.faces);
    let mut b: Vec<u8> = Vec::with_capacity(4 * (3 * m.positions.len() + 3 * m.faces.len()));
    let f32s =
        |b: &mut Vec<u8>, xs: &mut dyn Iterator<Item = f32>| xs.for_each(|x| b.extend_from_slice(&x.to_le_bytes()));
    f32s(&mut b, &mut m.positions.iter().flatten().copied());
    m.faces.iter().flatten().chain(boundary.iter().flatten()).for_each(|i| b.extend_from_slice(&i.to_le_bytes()));
    let mut scalars = Vec::new();
    for (name, v) in &m.scalars {
        f32s(&mut b, &mut v.iter().copied());
        let (lo, hi) = v.iter().fold((f32::MAX, f32::MIN), |(lo, hi), &x| (lo.min(x), hi.max(x)));
        scalars.push(serde_json::json!({"name": name, "min": lo, "max": hi}));
    }
    let mut vectors = Vec::new();
    for (name, v) in &m.vectors {
        f32s(&mut b, &mut v.iter().flatten().copied());
        let longest = v.iter().map(|a| (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt()).fold(0.0f32, f32::max);
        vectors.push(serde_json::json!({"name": name, "max_length": longest}));
    }
    let meta = serde_json::json!({
        "vertices": m.positions.len(),
        "faces": m.faces.len(),
        "boundary_edges": boundary.len(),
        "scalars": scalars,
        "vectors": vectors,
    });
    (meta, b)
}
