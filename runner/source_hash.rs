//! The hash of the source that computes results: shared by the binary's build script (which
//! passes it to the engine as the cache's code version) and by the tests that check it.
//!
//! A rebuild of the same source — another profile, a touched but unchanged file, another target
//! directory — gives the same hash; any change of content (or a file added, removed or renamed)
//! under the hashed paths gives another one.

use std::path::{Path, PathBuf};

/// The paths, relative to the workspace root, whose contents determine a point's result: the
/// math library, the kinds, the renderer that draws their figures, the engine parts that turn
/// TOML into a kind's typed parameters and its output into rows, the manifests that select
/// features, and the locked dependency versions.
pub const RESULT_SOURCES: &[&str] = &[
    "Cargo.lock",
    "geom/Cargo.toml",
    "geom/src",
    "runner/kinds/Cargo.toml",
    "runner/kinds/src",
    "runner/render/Cargo.toml",
    "runner/render/src",
    "runner/engine/src/kind.rs",
    "runner/engine/src/catalogue.rs",
    "runner/engine/src/canonical.rs",
    "runner/engine/src/input.rs",
];

/// blake3 (first 32 hex digits) over every regular file under `entries` (files or directories,
/// relative to `root`), in sorted relative-path order, each as path, length and bytes. Hidden
/// files are skipped.
pub fn hash_sources(root: &Path, entries: &[&str]) -> std::io::Result<String> {
    let mut files = Vec::new();
    for e in entries {
        collect(&root.join(e), &mut files)?;
    }
    files.sort();
    files.dedup();
    let mut h = blake3::Hasher::new();
    for f in &files {
        let bytes = std::fs::read(f)?;
        let rel = f.strip_prefix(root).unwrap_or(f).to_string_lossy().replace('\\', "/");
        h.update(rel.as_bytes());
        h.update(b"\0");
        h.update(&(bytes.len() as u64).to_le_bytes());
        h.update(&bytes);
    }
    Ok(h.finalize().to_hex()[..32].to_string())
}

fn collect(path: &Path, files: &mut Vec<PathBuf>) -> std::io::Result<()> {
    let hidden = path.file_name().is_some_and(|n| n.to_string_lossy().starts_with('.'));
    let meta = std::fs::metadata(path)?;
    if hidden {
        return Ok(());
    }
    if meta.is_dir() {
        for entry in std::fs::read_dir(path)? {
            collect(&entry?.path(), files)?;
        }
    } else if meta.is_file() {
        files.push(path.to_path_buf());
    }
    Ok(())
}
