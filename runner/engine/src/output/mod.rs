//! Everything that leaves the runner: CSV tables, artefact files, plots, manifests — all written
//! atomically (temporary file in the same directory, then rename).

pub mod artefacts;
pub mod expectations;
pub mod manifest;
pub mod mtx;
pub mod npy;
pub mod plot;
pub mod ply;
pub mod points;
pub mod table;

use std::path::Path;
use std::sync::atomic::{AtomicU64, Ordering};

use crate::error::{Error, Result};

/// Whether a file name is one of [`write_atomic`]'s temporary files (`.NAME.PID.N.tmp`).
pub fn is_temporary(name: &str) -> bool {
    name.starts_with('.') && name.ends_with(".tmp")
}

/// Writes `bytes` to `path` atomically: a reader sees the old file or the new one, never a part.
/// On failure (a full disk) the temporary file is removed; one left by a killed process is
/// removed by the next run (see `exec::lock`).
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    static COUNTER: AtomicU64 = AtomicU64::new(0);
    let dir = path.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
    std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
    let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    let tmp = dir.join(format!(".{name}.{}.{}.tmp", std::process::id(), COUNTER.fetch_add(1, Ordering::Relaxed)));
    if let Err(e) = std::fs::write(&tmp, bytes) {
        let _ = std::fs::remove_file(&tmp);
        return Err(Error::io(&tmp, e));
    }
    std::fs::rename(&tmp, path).map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        Error::io(path, e)
    })
}
