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
