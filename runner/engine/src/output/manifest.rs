//! The run manifest: resolved configuration, code and machine facts, per-point status and times.

use std::path::Path;
use std::process::Command;
use std::time::{SystemTime, UNIX_EPOCH};

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::output::AtomicFile;

use crate::output::points::PointStatus;

/// File name of an unsharded run's (or a merge's) manifest.
pub const MANIFEST_JSON: &str = "manifest.json";

/// File name of shard `i` of `n`'s manifest.
pub fn shard_manifest_name(i: usize, n: usize) -> String {
    format!("manifest.shard-{i}-of-{n}.json")
}

/// Written as `manifest.json` (or `manifest.shard-I-of-N.json`) next to the tables; read back by
/// `merge` (the shards' failures) and `report` (provenance), where a missing or unknown key is an
/// error naming the file and the key.
///
/// `P` is the type of the point list: a `Vec` when read, any sequence when written (a run
/// writes its points one at a time, never holding them all).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Manifest<P = Vec<ManifestPoint>> {
    /// Experiment name.
    pub experiment: String,
    /// Kind and its output version.
    pub kind: String,
    /// Kind output version.
    pub kind_version: u32,
    /// Experiment file as given.
    pub file: String,
    /// The file after `--set` overrides, as TOML.
    pub resolved_config: String,
    /// `git rev-parse HEAD` of the project root, or "unknown".
    pub git_commit: String,
    /// Whether the work tree had uncommitted changes (None if unknown).
    pub git_dirty: Option<bool>,
    /// polycmc version.
    pub polycmc_version: String,
    /// rustc that built the binary.
    pub rustc_version: String,
    /// The cache's code version: the hash of the result-determining source (see
    /// [`crate::exec::cache`]), or of the executable when the catalogue has no source hash.
    pub code_version: String,
    /// Hash of the executable that ran (provenance only, not part of any cache key).
    pub executable_hash: String,
    /// Worker threads.
    pub threads: usize,
    /// Shard `[i, n]`, if sharded.
    pub shard: Option<[usize; 2]>,
    /// Start and end time, UTC, RFC 3339.
    pub started: String,
    /// End time.
    pub finished: String,
    /// Per-point status and wall time.
    pub points: P,
}

/// A point in the manifest: its status, id, cache key and time. Its canonical parameters are
/// those of its sweep index in `resolved_config` (`polycmc show` lists them); a manifest that
/// also lists them per point (`params`) is read as well.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ManifestPoint {
    /// Status.
    #[serde(flatten)]
    pub status: PointStatus,
    /// Canonical parameters, where the manifest lists them.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub params: Option<toml::Table>,
}

impl<P: Serialize> Manifest<P> {
    /// Writes the manifest as pretty-printed JSON, streamed to disk.
    pub fn write(&self, path: &Path) -> Result<()> {
        let mut w = AtomicFile::create(path)?;
        serde_json::to_writer_pretty(&mut w, self).map_err(|e| w.fail(e))?;
        w.commit()
    }
}

impl Manifest {
    /// Reads a manifest written by [`Manifest::write`].
    pub fn read(path: &Path) -> Result<Manifest> {
        let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
        serde_json::from_str(&text).map_err(|e| Error::io(path, e))
    }
}

/// Current commit and dirty flag of the repository containing `root`.
pub fn git_state(root: &Path) -> (String, Option<bool>) {
    let git =
        |args: &[&str]| Command::new("git").arg("-C").arg(root).args(args).output().ok().filter(|o| o.status.success());
    let commit = git(&["rev-parse", "HEAD"])
        .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string())
        .unwrap_or_else(|| "unknown".into());
    let dirty = git(&["status", "--porcelain"]).map(|o| !o.stdout.is_empty());
    (commit, dirty)
}

/// Now as RFC 3339 UTC (`2026-12-13T12:00:00Z`).
pub fn now_rfc3339() -> String {
    let secs = SystemTime::now().duration_since(UNIX_EPOCH).map(|d| d.as_secs() as i64).unwrap_or(0);
    let (days, rem) = (secs.div_euclid(86_400), secs.rem_euclid(86_400));
    let (y, m, d) = civil_from_days(days);
    format!("{y:04}-{m:02}-{d:02}T{:02}:{:02}:{:02}Z", rem / 3600, rem / 60 % 60, rem % 60)
}

/// Gregorian date of a day count since 1970-01-01 (H. Hinnant's algorithm).
fn civil_from_days(z: i64) -> (i64, u32, u32) {
    let z = z + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097);
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = (doy - (153 * mp + 2) / 5 + 1) as u32;
    let m = if mp < 10 { mp + 3 } else { mp - 9 } as u32;
    (yoe + era * 400 + i64::from(m <= 2), m, d)
}

#[cfg(test)]
mod tests {
    #[test]
    fn civil_dates() {
        assert_eq!(super::civil_from_days(0), (1970, 1, 1));
        assert_eq!(super::civil_from_days(20_800), (2026, 12, 13));
        assert_eq!(super::civil_from_days(11_016), (2000, 2, 29));
    }
}
