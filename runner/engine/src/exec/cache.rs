//! Content-addressed point records. A point's key hashes the kind (name and output version), its
//! canonical parameters and the code version (a hash of the running executable), so any change
//! to any of them recomputes the point, and nothing else does.

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use serde::{Deserialize, Serialize};

use crate::canonical::canonical_string;
use crate::config::{Experiment, ResolvedPoint};
use crate::error::{Error, Result};
use crate::kind::{PointOutput, Row};
use crate::output::write_atomic;

/// What is stored per finished point (tables only; artefacts are files next to it).
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct PointRecord {
    /// The cache key.
    pub key: String,
    /// Point id.
    pub point_id: String,
    /// Wall time of the computation in seconds.
    pub seconds: f64,
    /// The tables the point produced.
    pub tables: Vec<(String, Vec<Row>)>,
    /// Artefact files written, relative to the experiment's output directory.
    pub artefact_files: Vec<String>,
}

impl PointRecord {
    /// The tabular part as a [`PointOutput`].
    pub fn output(&self) -> PointOutput {
        PointOutput { tables: self.tables.clone(), artefacts: Vec::new() }
    }
}

/// Hash of the running executable: the code version of every cache key.
pub fn code_version() -> &'static str {
    static V: OnceLock<String> = OnceLock::new();
    V.get_or_init(|| {
        let exe = std::env::current_exe().ok().and_then(|p| std::fs::read(p).ok());
        match exe {
            Some(bytes) => blake3::hash(&bytes).to_hex()[..16].to_string(),
            None => format!("v{}", env!("CARGO_PKG_VERSION")),
        }
    })
}

/// Cache key of a point: kind name and version, canonical parameters, code version, and the
/// contents of the kind's input files (a missing file hashes as such; the run then reports it).
pub fn point_key(exp: &Experiment, p: &ResolvedPoint) -> String {
    let mut h = blake3::Hasher::new();
    for part in [exp.kind.name(), &exp.kind.version().to_string(), &canonical_string(&p.canonical), code_version()] {
        h.update(part.as_bytes());
        h.update(b"\0");
    }
    for (_, bytes) in crate::input::read_inputs(exp, p) {
        match bytes {
            Ok(bytes) => h.update(blake3::hash(&bytes).as_bytes()),
            Err(_) => h.update(b"missing"),
        };
    }
    h.finalize().to_hex()[..32].to_string()
}

/// Directory of the records of one experiment output directory.
pub fn cache_dir(out: &Path) -> PathBuf {
    out.join(".cache")
}

/// Loads a record whose artefact files all still exist.
pub fn load(out: &Path, key: &str) -> Option<PointRecord> {
    let text = std::fs::read_to_string(cache_dir(out).join(format!("{key}.json"))).ok()?;
    let rec: PointRecord = serde_json::from_str(&text).ok()?;
    (rec.key == key && rec.artefact_files.iter().all(|f| out.join(f).is_file())).then_some(rec)
}

/// Stores a record atomically.
pub fn store(out: &Path, rec: &PointRecord) -> Result<()> {
    let path = cache_dir(out).join(format!("{}.json", rec.key));
    let json = serde_json::to_vec(rec).map_err(|e| Error::io(&path, e))?;
    write_atomic(&path, &json)
}
