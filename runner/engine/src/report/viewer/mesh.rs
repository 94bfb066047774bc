//! A mesh artefact read back for display: positions, triangles, and the per-vertex properties a
//! point wrote — every other numeric `vertex` property of a PLY is a scalar, except that a triple
//! `name_x name_y name_z` is the vector `name` (the layout of `output::ply`). OBJ through tobj,
//! PLY (ASCII or binary) through ply-rs-bw. Every defect (truncation, a face outside the vertex
//! range, a non-finite coordinate, a polygon) is an error naming what is wrong, so the report
//! shows it instead of a broken viewer.

use std::path::Path;

use ply_rs_bw::parser::Parser;
use ply_rs_bw::ply::{DefaultElement, Property};

/// A triangle mesh with named per-vertex fields, in the single precision the GPU draws.
#[derive(Debug, Clone, PartialEq)]
pub struct ViewMesh {
    pub positions: Vec<[f32; 3]>,
    pub faces: Vec<[u32; 3]>,
    pub scalars: Vec<(String, Vec<f32>)>,
    pub vectors: Vec<(String, Vec<[f32; 3]>)>,
}

/// Reads `path` by its extension (`.ply` or `.obj`).
pub fn read(path: &Path) -> Result<ViewMesh, String> {
    let bytes = std::fs::read(path).map_err(|e| e.to_string())?;
    match path.extension().and_then(|e| e.to_str()) {
        Some("ply") => parse_ply(&bytes),
        Some("obj") => parse_obj(&bytes),
        _ => Err("not a .ply or .obj file".into()),
    }
}

/// PLY bytes: the `vertex` and `face` elements.
pub fn parse_ply(bytes: &[u8]) -> Result<ViewMesh, String> {
    let mut source = bytes;
    let ply = Parser::<DefaultElement>::new()
        .read_ply(&mut source)
        .map_err(|e| format!("PLY: {}", e.to_string().lines().next().unwrap_or("unreadable")))?;
    let vertex_def = ply.header.elements.get("vertex").ok_or("PLY: no `vertex` element")?;
    let names: Vec<String> = vertex_def.properties.keys().cloned().collect();
    let vertices = ply.payload.get("vertex").ok_or("PLY: no `vertex` element")?;
    let faces = ply.payload.get("face").ok_or("PLY: no `face` element")?;
    if vertices.len() != vertex_def.count {
        return Err(format!("PLY: {} of {} vertices present (truncated)", vertices.len(), vertex_def.count));
    }
    let column = |name: &str| -> Result<Vec<f32>, String> {
        vertices
            .iter()
            .enumerate()
            .map(|(i, v)| {
                v.get(name)
                    .and_then(number)
                    .map(|x| x as f32)
                    .ok_or_else(|| format!("PLY: vertex {i} has no numeric property `{name}`"))
            })
            .collect()
    };
    let (x, y, z) = (column("x")?, column("y")?, column("z")?);
    let positions: Vec<[f32; 3]> = (0..x.len()).map(|i| [x[i], y[i], z[i]]).collect();
    let (mut scalars, mut vectors) = (Vec::new(), Vec::new());
    let mut k = 0;
    while k < names.len() {
        let n = &names[k];
        if ["x", "y", "z"].contains(&n.as_str())
            || vertices.first().is_some_and(|v| v.get(n).and_then(number).is_none())
        {
            k += 1;
            continue;
        }
        if let Some(stem) = n.strip_suffix("_x").filter(|s| {
            names.get(k + 1).is_some_and(|m| *m == format!("{s}_y"))
                && names.get(k + 2).is_some_and(|m| *m == format!("{s}_z"))
        }) {
            let (a, b, c) = (column(n)?, column(&names[k + 1])?, column(&names[k + 2])?);
            vectors.push((stem.to_string(), (0..a.len()).map(|i| [a[i], b[i], c[i]]).collect()));
            k += 3;
        } else {
            scalars.push((n.clone(), column(n)?));
            k += 1;
        }
    }
    let triangles = faces.iter().enumerate().map(|(f, e)| ply_face(f, e)).collect::<Result<Vec<_>, _>>()?;
    assemble(positions, &triangles, scalars, vectors)
}

fn number(p: &Property) -> Option<f64> {
    Some(match *p {
        Property::Char(v) => v as f64,
        Property::UChar(v) => v as f64,
        Property::Short(v) => v as f64,
        Property::UShort(v) => v as f64,
        Property::Int(v) => v as f64,
        Property::UInt(v) => v as f64,
        Property::Float(v) => v as f64,
        Property::Double(v) => v,
        _ => return None,
    })
}

fn ply_face(f: usize, e: &DefaultElement) -> Result<[i64; 3], String> {
    let list = e
        .get("vertex_indices")
        .or_else(|| e.get("vertex_index"))
        .ok_or_else(|| format!("PLY: face {f} has no `vertex_indices` list"))?;
    let corners: Vec<i64> = match list {
        Property::ListChar(v) => v.iter().map(|&x| x as i64).collect(),
        Property::ListUChar(v) => v.iter().map(|&x| x as i64).collect(),
        Property::ListShort(v) => v.iter().map(|&x| x as i64).collect(),
        Property::ListUShort(v) => v.iter().map(|&x| x as i64).collect(),
        Property::ListInt(v) => v.iter().map(|&x| x as i64).collect(),
        Property::ListUInt(v) => v.iter().map(|&x| x as i64).collect(),
        _ => return Err(format!("PLY: face {f}: `vertex_indices` is not an integer list")),
    };
    <[i64; 3]>::try_from(corners.as_slice()).map_err(|_| format!("PLY: face {f} has {} corners, not 3", corners.len()))
}

/// Wavefront OBJ bytes: `v` and triangular `f` statements (one model or several, concatenated).
pub fn parse_obj(bytes: &[u8]) -> Result<ViewMesh, String> {
    let options =
        tobj::LoadOptions { single_index: false, triangulate: false, ignore_points: true, ignore_lines: true };
    let mut reader = std::io::BufReader::new(bytes);
    let (models, _) =
        tobj::load_obj_buf(&mut reader, &options, |_| Ok(Default::default())).map_err(|e| format!("OBJ: {e}"))?;
    let mut positions = Vec::new();
    let mut faces = Vec::new();
    for m in &models {
        let base = (positions.len()) as i64;
        if let Some(k) = m.mesh.face_arities.iter().position(|&a| a != 3) {
            return Err(format!("OBJ: face {k} has {} corners, not 3", m.mesh.face_arities[k]));
        }
        for p in m.mesh.positions.chunks(3) {
            positions.push([p[0] as f32, p[1] as f32, p[2] as f32]);
        }
        for f in m.mesh.indices.chunks(3) {
            faces.push([base + f[0] as i64, base + f[1] as i64, base + f[2] as i64]);
        }
    }
    assemble(positions, &faces, Vec::new(), Vec::new())
}

/// The mesh, once faces are in range, positions and fields finite and there is a face to draw.
fn assemble(
    positions: Vec<[f32; 3]>,
    faces: &[[i64; 3]],
    scalars: Vec<(String, Vec<f32>)>,
    vectors: Vec<(String, Vec<[f32; 3]>)>,
) -> Result<ViewMesh, String> {
    let m = ViewMesh { faces: checked_faces(faces, positions.len())?, positions, scalars, vectors };
    if m.faces.is_empty() {
        return Err("no faces".into());
    }
    if let Some(i) = m.positions.iter().position(|p| p.iter().any(|c| !c.is_finite())) {
        return Err(format!("vertex {i} has a non-finite coordinate"));
    }
    for (name, v) in &m.scalars {
        if v.iter().any(|x| !x.is_finite()) {
            return Err(format!("scalar `{name}` has a non-finite value"));
        }
    }
    for (name, v) in &m.vectors {
        if v.iter().flatten().any(|x| !x.is_finite()) {
            return Err(format!("vector `{name}` has a non-finite value"));
        }
    }
    Ok(m)
}

fn checked_faces(faces: &[[i64; 3]], n: usize) -> Result<Vec<[u32; 3]>, String> {
    faces
        .iter()
        .enumerate()
        .map(|(f, t)| {
            if let Some(&c) = t.iter().find(|&&c| c < 0 || c as u64 >= n as u64) {
                return Err(format!("face {f} refers to vertex {c} of {n}"));
            }
            Ok(t.map(|c| c as u32))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::output::ply::encode_ply_fields;

    fn tetrahedron() -> (Vec<[f64; 3]>, Vec<[usize; 3]>) {
        let p = vec![[1.0, 1.0, 1.0], [1.0, -1.0, -1.0], [-1.0, 1.0, -1.0], [-1.0, -1.0, 1.0]];
        (p, vec![[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 3, 2]])
    }

    /// The engine's own binary field PLY reads back: scalars by name, `v_x v_y v_z` as vector `v`.
    #[test]
    fn field_ply_round_trips() {
        let (p, f) = tetrahedron();
        let phi: Vec<f64> = (0..4).map(|i| i as f64 - 1.5).collect();
        let v: Vec<[f64; 3]> = p.iter().map(|q| [0.5 * q[0], 0.25 * q[1], -q[2]]).collect();
        let bytes =
            encode_ply_fields(&p, &f, &[("phi_0".into(), phi.clone())], &[("mode_0".into(), v.clone())]).unwrap();
        let m = parse_ply(&bytes).unwrap();
        assert_eq!(m.positions.len(), 4);
        assert_eq!(m.faces, vec![[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 3, 2]]);
        assert_eq!(m.scalars, vec![("phi_0".to_string(), phi.iter().map(|&x| x as f32).collect())]);
        assert_eq!(m.vectors.len(), 1);
        assert_eq!(m.vectors[0].0, "mode_0");
        assert_eq!(m.vectors[0].1[3], [-0.5, -0.25, -1.0]);
    }

    #[test]
    fn obj_reads_and_defects_are_errors() {
        let obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 2 4\n";
        let m = parse_obj(obj.as_bytes()).unwrap();
        assert_eq!((m.positions.len(), m.faces.len()), (4, 2));
        assert_eq!(m.faces[1], [0, 1, 3]);
        assert!(parse_obj(b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n").is_err());
        assert!(parse_obj(b"v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 4 3\n").unwrap_err().contains("4 corners"));
        let (p, f) = tetrahedron();
        let bytes = encode_ply_fields(&p, &f, &[], &[]).unwrap();
        let err = parse_ply(&bytes[..bytes.len() - 7]).unwrap_err();
        assert!(err.starts_with("PLY"), "truncated: {err}");
        assert!(parse_ply(b"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_header\n0\n").is_err());
        let mut bad = bytes.clone();
        let at = bad.len() - 4;
        bad[at..].copy_from_slice(&77i32.to_le_bytes());
        assert!(parse_ply(&bad).unwrap_err().contains("vertex 77 of 4"));
    }
}
