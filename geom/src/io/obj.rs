//! Wavefront OBJ through `tobj`: parsed from a string, validated into a [`Surface`].
//!
//! Vertices are identified by their **position index** alone: `f 1//1 3//1 5//1` and `f 1 3 5`
//! describe the same triangle, whatever normals or texture coordinates the corners carry (a
//! flat-shaded mesh repeats every position with one normal per face; splitting by the
//! (position, normal) pair would cut the surface into separate triangles). A face with fewer than
//! three corners is an error naming its line, never silently dropped. Indices are global across
//! objects and groups (OBJ's own rule), so `o`/`g`/`usemtl` statements — after which `tobj` would
//! start a new model with its own vertex numbering, duplicating shared vertices — are dropped
//! before parsing: all objects form one surface.

use std::io::BufReader;

use glam::DVec3;

use crate::error::{GeomError, Result};
use crate::mesh::Surface;

/// Parses OBJ text into one triangle surface (all objects merged). Faces must be triangles; the
/// connectivity is validated like any other mesh (manifold, oriented, no degenerate faces).
pub fn parse_obj(text: &str) -> Result<Surface> {
    reject_short_faces(text)?;
    // `single_index: false`: `mesh.indices` index positions; normals and texture coordinates
    // have their own index arrays, which this reader ignores.
    let options =
        tobj::LoadOptions { single_index: false, triangulate: false, ignore_points: true, ignore_lines: true };
    let single: String = text
        .lines()
        .filter(|l| !matches!(l.split_whitespace().next(), Some("o" | "g" | "usemtl" | "mtllib" | "s")))
        .flat_map(|l| [l, "\n"])
        .collect();
    let mut reader = BufReader::new(single.as_bytes());
    let (models, _) = tobj::load_obj_buf(&mut reader, &options, |_| Ok(Default::default()))
        .map_err(|e| GeomError::Parse(format!("OBJ: {e}")))?;
    let mut positions = Vec::new();
    let mut faces = Vec::new();
    let mut face_index = 0;
    for model in &models {
        let m = &model.mesh;
        let offset = positions.len();
        positions.extend(m.positions.chunks_exact(3).map(|c| DVec3::new(c[0], c[1], c[2])));
        let arities: Vec<usize> = if m.face_arities.is_empty() {
            vec![3; m.indices.len() / 3]
        } else {
            m.face_arities.iter().map(|&a| a as usize).collect()
        };
        let mut start = 0;
        for arity in arities {
            if arity != 3 {
                return Err(GeomError::NotTriangle { face: face_index, corners: arity });
            }
            let idx = &m.indices[start..start + 3];
            faces.push([0, 1, 2].map(|i| offset + idx[i] as usize));
            start += 3;
            face_index += 1;
        }
    }
    if faces.is_empty() {
        return Err(GeomError::Parse("OBJ: no faces".into()));
    }
    if let Some(i) = positions.iter().position(|p| !p.is_finite()) {
        return Err(GeomError::NonFinite { what: "OBJ vertex positions", index: i });
    }
    Surface::new(positions, faces)
}

/// `tobj` files an `f` statement with one or two corners as a point or a line, which the loader
/// then drops; such a face is an error here (`f 1 4` would otherwise open a hole).
fn reject_short_faces(text: &str) -> Result<()> {
    let mut face = 0;
    for (line, statement) in text.lines().enumerate() {
        let mut words = statement.split_whitespace();
        if words.next() != Some("f") {
            continue;
        }
        let corners = words.take_while(|w| !w.starts_with('#')).count();
        if corners < 3 {
            return Err(GeomError::Parse(format!(
                "OBJ line {}: face {face} has {corners} corner(s); a face needs at least 3",
                line + 1
            )));
        }
        face += 1;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Regular octahedron: 6 vertices, 12 edges, 8 faces, χ = 2 (Euler's formula for a sphere).
    const POSITIONS: &str = "v 1 0 0\nv -1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nv 0 0 -1\n";
    const FACES: [[usize; 3]; 8] =
        [[1, 3, 5], [3, 2, 5], [2, 4, 5], [4, 1, 5], [3, 1, 6], [2, 3, 6], [4, 2, 6], [1, 4, 6]];

    fn octahedron(corner: impl Fn(usize, usize) -> String) -> String {
        let mut s = POSITIONS.to_string();
        for f in 0..8 {
            s.push_str(&format!("vn 0 0 {}\nvt 0.{f} 0.5\n", f + 1));
        }
        for (f, face) in FACES.iter().enumerate() {
            let c: Vec<String> = face.iter().map(|&v| corner(v, f + 1)).collect();
            s.push_str(&format!("f {}\n", c.join(" ")));
        }
        s
    }

    #[test]
    fn normals_and_texcoords_do_not_split_vertices() {
        for corner in [
            (|v: usize, _| format!("{v}")) as fn(usize, usize) -> String,
            |v, f| format!("{v}//{f}"),
            |v, f| format!("{v}/{f}/{f}"),
            |v, f| format!("{v}/{f}"),
        ] {
            let s = parse_obj(&octahedron(corner)).unwrap();
            assert_eq!((s.positions.len(), s.mesh.face_count()), (6, 8), "flat-shaded octahedron keeps 6 vertices");
            assert_eq!(s.mesh.euler_characteristic(), 2);
        }
    }

    #[test]
    fn objects_and_groups_share_the_global_vertex_numbering() {
        let mut text = POSITIONS.to_string();
        for (f, face) in FACES.iter().enumerate() {
            text.push_str(&format!("o part{f}\ng g{f}\nusemtl m{f}\nf {} {} {}\n", face[0], face[1], face[2]));
        }
        let s = parse_obj(&text).unwrap();
        assert_eq!((s.positions.len(), s.mesh.euler_characteristic()), (6, 2));
    }

    #[test]
    fn faces_with_fewer_than_three_corners_are_errors() {
        for bad in ["f 1 4", "f 2", "f 1 4 # third corner commented out 5"] {
            let text = format!("{}{bad}\n", octahedron(|v, _| v.to_string()));
            let e = parse_obj(&text).unwrap_err().to_string();
            assert!(e.contains("line 31") && e.contains("face 8"), "{bad}: {e}");
        }
    }
}
