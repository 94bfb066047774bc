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

use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};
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
    let mut w = AtomicFile::create(path)?;
    w.write_all(bytes).map_err(|e| w.fail(e))?;
    w.commit()
}

/// A temporary file next to `path` written piece by piece, then renamed onto `path`
/// ([`AtomicFile::commit`]); dropped uncommitted, it is removed.
pub struct AtomicFile {
    path: PathBuf,
    tmp: PathBuf,
    file: Option<BufWriter<File>>,
}

impl AtomicFile {
    /// Creates the temporary file (and `path`'s directory).
    pub fn create(path: &Path) -> Result<AtomicFile> {
        let tmp = temporary_next_to(path)?;
        let file = File::create(&tmp).map_err(|e| Error::io(&tmp, e))?;
        Ok(AtomicFile { path: path.to_path_buf(), tmp, file: Some(BufWriter::with_capacity(1 << 16, file)) })
    }

    /// The error of a failed write, naming the temporary file.
    pub fn fail(&self, e: impl std::fmt::Display) -> Error {
        Error::io(&self.tmp, e)
    }

    /// Flushes the file and keeps it under its temporary name, for the caller to read and remove
    /// (a scratch file; one left by a killed run is removed by the next, see `exec::lock`).
    pub fn into_temporary(mut self) -> Result<PathBuf> {
        let file = self.file.take().expect("not yet committed");
        file.into_inner().map_err(|e| Error::io(&self.tmp, e.into_error()))?;
        Ok(self.tmp.clone())
    }

    /// Flushes and renames the file onto its path.
    pub fn commit(mut self) -> Result<()> {
        let file = self.file.take().expect("not yet committed");
        let renamed = match file.into_inner() {
            Ok(_) => std::fs::rename(&self.tmp, &self.path).map_err(|e| Error::io(&self.path, e)),
            Err(e) => Err(Error::io(&self.tmp, e.into_error())),
        };
        if renamed.is_err() {
            let _ = std::fs::remove_file(&self.tmp);
        }
        renamed
    }
}

impl Write for AtomicFile {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        self.file.as_mut().expect("not yet committed").write(buf)
    }
    fn flush(&mut self) -> std::io::Result<()> {
        self.file.as_mut().expect("not yet committed").flush()
    }
}

impl Drop for AtomicFile {
    fn drop(&mut self) {
        if self.file.take().is_some() {
            let _ = std::fs::remove_file(&self.tmp);
        }
    }
}

/// A fresh temporary name (`.NAME.PID.N.tmp`) in `path`'s directory, which is created.
pub fn temporary_next_to(path: &Path) -> Result<PathBuf> {
    static COUNTER: AtomicU64 = AtomicU64::new(0);
    let dir = path.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
    std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
    let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    Ok(dir.join(format!(".{name}.{}.{}.tmp", std::process::id(), COUNTER.fetch_add(1, Ordering::Relaxed))))
}
