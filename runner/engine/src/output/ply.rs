//! PLY (binary little-endian 1.0) of a triangle mesh with per-vertex fields: `double x y z`, then
//! one `double` property per scalar and three (`name_x name_y name_z`) per vector, then faces as
//! `list uchar int vertex_indices`. This is the layout ParaView's vtkPLYReader, MeshLab and
//! Blender's importer read; extra vertex properties show up as point data in ParaView.

/// Encodes the mesh and fields; errors name the inconsistent input.
pub fn encode_ply_fields(
    positions: &[[f64; 3]],
    faces: &[[usize; 3]],
    scalars: &[(String, Vec<f64>)],
    vectors: &[(String, Vec<[f64; 3]>)],
) -> Result<Vec<u8>, String> {
    let n = positions.len();
    let mut names: Vec<String> = vec!["x".into(), "y".into(), "z".into()];
    for (s, v) in scalars {
        check_field(s, v.len(), n)?;
        names.push(s.clone());
    }
    for (s, v) in vectors {
        check_field(s, v.len(), n)?;
        names.extend(["x", "y", "z"].map(|c| format!("{s}_{c}")));
    }
    if let Some(dup) = names.iter().enumerate().find(|(i, a)| names[..*i].contains(a)) {
        return Err(format!("PLY property `{}` appears twice", dup.1));
    }
    if let Some(f) = faces.iter().find(|f| f.iter().any(|&v| v >= n || v > i32::MAX as usize)) {
        return Err(format!("face {f:?} refers to a vertex outside 0..{n}"));
    }
    let mut out = format!("ply\nformat binary_little_endian 1.0\ncomment polycmc\nelement vertex {n}\n");
    for p in &names {
        out.push_str(&format!("property double {p}\n"));
    }
    out.push_str(&format!("element face {}\nproperty list uchar int vertex_indices\nend_header\n", faces.len()));
    let mut bytes = out.into_bytes();
    for i in 0..n {
        let mut put = |x: f64| bytes.extend_from_slice(&x.to_le_bytes());
        positions[i].iter().for_each(|&x| put(x));
        scalars.iter().for_each(|(_, v)| put(v[i]));
        vectors.iter().for_each(|(_, v)| v[i].iter().for_each(|&x| put(x)));
    }
    for f in faces {
        bytes.push(3);
        for &v in f {
            bytes.extend_from_slice(&(v as i32).to_le_bytes());
        }
    }
    Ok(bytes)
}

/// A property name must be a non-empty token without whitespace; the field must cover every vertex.
fn check_field(name: &str, len: usize, n: usize) -> Result<(), String> {
    if name.is_empty() || name.chars().any(|c| c.is_whitespace() || c.is_control()) {
        return Err(format!("PLY property name `{name}` must be non-empty without whitespace"));
    }
    if len != n {
        return Err(format!("field `{name}` has {len} values for {n} vertices"));
    }
    Ok(())
}
