//! Wavefront OBJ through `tobj`: parsed from a string, validated into a [`Surface`].

use std::io::BufReader;

use glam::DVec3;

use crate::error::{GeomError, Result};
use crate::mesh::Surface;

/// Parses OBJ text into one triangle surface (all objects merged). Faces must be triangles; the
/// connectivity is validated like any other mesh (manifold, oriented, no degenerate faces).
pub fn parse_obj(text: &str) -> Result<Surface> {
    let options = tobj::LoadOptions { single_index: true, triangulate: false, ignore_points: true, ignore_lines: true };
    let mut reader = BufReader::new(text.as_bytes());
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
