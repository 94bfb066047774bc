//! A user's mesh file as a surface: the format is chosen by the extension (`.obj` through tobj,
//! `.ply` ASCII or binary through ply-rs-bw; see `geom::io`), and every parse error names the file.

use geom::Surface;

use polycmc_engine::kind::{KindError, PointContext};

/// The mesh formats a kind reads.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MeshFormat {
    /// Wavefront OBJ.
    Obj,
    /// Stanford PLY.
    Ply,
}

impl MeshFormat {
    /// The format of `path` by its extension (case-insensitive), or why there is none.
    pub fn of(path: &str) -> Result<MeshFormat, String> {
        let ext = std::path::Path::new(path).extension().and_then(|e| e.to_str()).map(str::to_ascii_lowercase);
        match ext.as_deref() {
            Some("obj") => Ok(MeshFormat::Obj),
            Some("ply") => Ok(MeshFormat::Ply),
            _ => Err(format!("`{path}`: unknown mesh format (expected a .obj or .ply file)")),
        }
    }
}

/// The number of vertices a mesh file declares, read without parsing it: the `element vertex N`
/// line of a PLY header, or the count of `v` lines of an OBJ; `None` if the bytes say neither.
pub fn vertex_count_hint(format: MeshFormat, bytes: &[u8]) -> Option<usize> {
    match format {
        MeshFormat::Obj => {
            Some(bytes.split(|&b| b == b'\n').filter(|l| l.starts_with(b"v ") || l.starts_with(b"v\t")).count())
        }
        MeshFormat::Ply => {
            let header_end = bytes.windows(10).position(|w| w == b"end_header")?;
            let header = std::str::from_utf8(&bytes[..header_end]).ok()?;
            header.lines().find_map(|l| l.trim().strip_prefix("element vertex ")?.trim().parse().ok())
        }
    }
}

/// Parses input file `path` of the point (declared in the kind's `input_files`).
pub fn read_surface(ctx: &PointContext, path: &str) -> Result<Surface, KindError> {
    let format = MeshFormat::of(path).map_err(KindError)?;
    let parsed = match format {
        MeshFormat::Obj => geom::io::parse_obj(ctx.input_text(path)?),
        MeshFormat::Ply => geom::io::parse_ply(ctx.input(path)?),
    };
    parsed.map_err(|e| KindError(format!("{format} `{path}`: {e}")))
}

impl std::fmt::Display for MeshFormat {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            MeshFormat::Obj => "OBJ",
            MeshFormat::Ply => "PLY",
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The hint counts what the parser reads: the vertices of an OBJ and a PLY header.
    #[test]
    fn vertex_count_hint_matches_the_parsed_mesh() {
        let obj = "# a square\nv 0 0 0\nv 1 0 0\nv\t1 1 0\nv 0 1 0\nvn 0 0 1\nf 1 2 3\nf 1 3 4\n";
        let parsed = geom::io::parse_obj(obj).expect("a valid OBJ");
        assert_eq!(vertex_count_hint(MeshFormat::Obj, obj.as_bytes()), Some(parsed.mesh.vertex_count()));
        let ply = b"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nend_header\n0\n1\n2\n";
        assert_eq!(vertex_count_hint(MeshFormat::Ply, ply), Some(3));
        assert_eq!(vertex_count_hint(MeshFormat::Ply, b"not a ply"), None);
    }
}
