//! PLY (Stanford polygon format, ASCII or binary) parsed from memory into a triangle surface:
//! the `vertex` element's `x`, `y`, `z` (any numeric type) and the `face` element's
//! `vertex_indices` (or `vertex_index`) lists. Other elements and properties (normals, colours,
//! per-vertex fields such as the ones polycmc itself writes) are ignored. Faces must be triangles;
//! the connectivity is validated like any other mesh (manifold, oriented, no degenerate faces).
//!
//! Parsing is `ply-rs-bw`'s, whose preallocation is capped, so a header announcing 10⁹ vertices
//! costs nothing before the payload runs out.

use glam::DVec3;
use ply_rs_bw::parser::Parser;
use ply_rs_bw::ply::{DefaultElement, Property};

use crate::error::{GeomError, Result};
use crate::mesh::Surface;

/// Parses PLY bytes into one triangle surface.
pub fn parse_ply(bytes: &[u8]) -> Result<Surface> {
    let mut source = bytes;
    let ply = Parser::<DefaultElement>::new()
        .read_ply(&mut source)
        .map_err(|e| GeomError::Parse(format!("PLY: {}", first_line(&e.to_string()))))?;
    let vertices = ply.payload.get("vertex").ok_or_else(|| GeomError::Parse("PLY: no `vertex` element".into()))?;
    let faces = ply.payload.get("face").ok_or_else(|| GeomError::Parse("PLY: no `face` element".into()))?;
    let positions = vertices.iter().enumerate().map(|(i, v)| position(i, v)).collect::<Result<Vec<_>>>()?;
    if let Some(i) = positions.iter().position(|p| !p.is_finite()) {
        return Err(GeomError::NonFinite { what: "PLY vertex positions", index: i });
    }
    let triangles =
        faces.iter().enumerate().map(|(f, e)| triangle(f, e, positions.len())).collect::<Result<Vec<_>>>()?;
    if triangles.is_empty() {
        return Err(GeomError::Parse("PLY: no faces".into()));
    }
    Surface::new(positions, triangles)
}

fn first_line(s: &str) -> &str {
    s.lines().next().unwrap_or(s)
}

/// (x, y, z) of vertex `i`.
fn position(i: usize, v: &DefaultElement) -> Result<DVec3> {
    let c = |name: &str| {
        v.get(name)
            .and_then(scalar)
            .ok_or_else(|| GeomError::Parse(format!("PLY: vertex {i} has no numeric property `{name}`")))
    };
    Ok(DVec3::new(c("x")?, c("y")?, c("z")?))
}

fn scalar(p: &Property) -> Option<f64> {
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

/// The corners of face `f`, checked against the vertex count.
fn triangle(f: usize, e: &DefaultElement, vertex_count: usize) -> Result<[usize; 3]> {
    let list = e
        .get("vertex_indices")
        .or_else(|| e.get("vertex_index"))
        .ok_or_else(|| GeomError::Parse(format!("PLY: face {f} has no `vertex_indices` list")))?;
    let corners: Vec<i64> = match list {
        Property::ListChar(v) => v.iter().map(|&x| x as i64).collect(),
        Property::ListUChar(v) => v.iter().map(|&x| x as i64).collect(),
        Property::ListShort(v) => v.iter().map(|&x| x as i64).collect(),
        Property::ListUShort(v) => v.iter().map(|&x| x as i64).collect(),
        Property::ListInt(v) => v.iter().map(|&x| x as i64).collect(),
        Property::ListUInt(v) => v.iter().map(|&x| x as i64).collect(),
        _ => return Err(GeomError::Parse(format!("PLY: face {f}: `vertex_indices` is not an integer list"))),
    };
    if corners.len() != 3 {
        return Err(GeomError::NotTriangle { face: f, corners: corners.len() });
    }
    let mut t = [0usize; 3];
    for (slot, &c) in t.iter_mut().zip(&corners) {
        if c < 0 || c as u64 >= vertex_count as u64 {
            return Err(GeomError::Parse(format!("PLY: face {f} refers to vertex {c} of {vertex_count}")));
        }
        *slot = c as usize;
    }
    Ok(t)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The regular octahedron (6 vertices, 8 faces, χ = 2 by Euler's formula) with extra
    /// properties that must be ignored.
    const OCTAHEDRON: &str = "ply\nformat ascii 1.0\ncomment test\nelement vertex 6\nproperty float x\n\
        property float y\nproperty double z\nproperty float phi_0\nelement face 8\n\
        property list uchar int vertex_indices\nend_header\n1 0 0 7\n-1 0 0 7\n0 1 0 7\n0 -1 0 7\n0 0 1 7\n\
        0 0 -1 7\n3 0 2 4\n3 2 1 4\n3 1 3 4\n3 3 0 4\n3 2 0 5\n3 1 2 5\n3 3 1 5\n3 0 3 5\n";

    #[test]
    fn ascii_octahedron() {
        let s = parse_ply(OCTAHEDRON.as_bytes()).unwrap();
        assert_eq!((s.positions.len(), s.mesh.face_count()), (6, 8));
        assert_eq!(s.mesh.euler_characteristic(), 2);
        assert_eq!(s.positions[1], DVec3::new(-1.0, 0.0, 0.0));
    }

    /// The same octahedron written in binary little-endian reads back to the same surface.
    #[test]
    fn binary_octahedron() {
        let ascii = parse_ply(OCTAHEDRON.as_bytes()).unwrap();
        let mut bytes = b"ply\nformat binary_little_endian 1.0\nelement vertex 6\nproperty double x\n\
            property double y\nproperty double z\nelement face 8\nproperty list uchar uint vertex_indices\nend_header\n"
            .to_vec();
        for p in &ascii.positions {
            for c in p.to_array() {
                bytes.extend(c.to_le_bytes());
            }
        }
        for f in ascii.mesh.faces() {
            bytes.push(3);
            for &v in f {
                bytes.extend((v as u32).to_le_bytes());
            }
        }
        let binary = parse_ply(&bytes).unwrap();
        assert_eq!(binary.positions, ascii.positions);
        assert_eq!(binary.mesh.faces(), ascii.mesh.faces());
    }

    #[test]
    fn hostile_files_are_errors() {
        let quad = OCTAHEDRON.replace("3 0 2 4\n", "4 0 2 4 1\n");
        assert!(matches!(parse_ply(quad.as_bytes()), Err(GeomError::NotTriangle { face: 0, corners: 4 })));
        let out_of_range = OCTAHEDRON.replace("3 0 2 4\n", "3 0 2 9\n");
        assert!(parse_ply(out_of_range.as_bytes()).unwrap_err().to_string().contains("vertex 9 of 6"));
        let nan = OCTAHEDRON.replace("1 0 0 7\n", "nan 0 0 7\n");
        assert!(parse_ply(nan.as_bytes()).is_err());
        let huge = OCTAHEDRON.replace("element vertex 6", "element vertex 1000000000");
        assert!(parse_ply(huge.as_bytes()).is_err(), "a header larger than its payload");
        assert!(parse_ply(b"solid stl\n").is_err());
        assert!(parse_ply(&OCTAHEDRON.as_bytes()[..120]).is_err(), "truncated");
    }
}
