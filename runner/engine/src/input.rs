//! Reading the files a run is given (experiment files, the meshes a kind declares in
//! `input_files`): regular files only, with a size limit, so that `/dev/zero`, a FIFO or a
//! directory is a clear error instead of a hang or an unbounded read.

use std::io::Read;
use std::path::Path;

/// Largest input file read (bytes): 1 GiB, far above any mesh the kinds can process in memory.
pub const MAX_INPUT_BYTES: u64 = 1 << 30;

/// Reads `path` if it is a regular file of at most [`MAX_INPUT_BYTES`].
pub fn read_regular(path: &Path) -> Result<Vec<u8>, String> {
    read_regular_limited(path, MAX_INPUT_BYTES)
}

/// Reads `path` if it is a regular file of at most `limit` bytes.
pub fn read_regular_limited(path: &Path, limit: u64) -> Result<Vec<u8>, String> {
    let shown = path.display();
    let meta = std::fs::metadata(path).map_err(|e| format!("cannot read `{shown}`: {e}"))?;
    if !meta.is_file() {
        return Err(format!("`{shown}` is not a regular file"));
    }
    if meta.len() > limit {
        return Err(format!("`{shown}` has {} bytes, more than the limit of {limit}", meta.len()));
    }
    let file = std::fs::File::open(path).map_err(|e| format!("cannot open `{shown}`: {e}"))?;
    let mut bytes = Vec::with_capacity(meta.len() as usize);
    file.take(limit + 1).read_to_end(&mut bytes).map_err(|e| format!("cannot read `{shown}`: {e}"))?;
    if bytes.len() as u64 > limit {
        return Err(format!("`{shown}` grew past the limit of {limit} bytes while being read"));
    }
    Ok(bytes)
}
