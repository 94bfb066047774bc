//! Running points: a rayon pool of `--jobs` threads, cache look-up, failure isolation (errors and
//! panics become per-point failures), and progress reporting.

pub mod cache;
pub mod lock;
mod progress;

use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::Path;
use std::time::Instant;

use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use crate::config::{Experiment, ResolvedPoint};
use crate::error::{Error, Result};
use crate::kind::PointContext;
use crate::output::artefacts;
use cache::PointRecord;

/// How to run.
#[derive(Debug, Clone)]
pub struct RunOptions {
    /// Worker threads (≥ 1).
    pub jobs: usize,
    /// Recompute cached points.
    pub force: bool,
    /// Run only the points with `index % n == i`.
    pub shard: Option<(usize, usize)>,
    /// Suppress progress output (otherwise a bar on a terminal, periodic lines elsewhere).
    pub quiet: bool,
}

/// How a point ended, written as `ok`, `cached` or `failed` in manifest.json.
#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum PointOutcome {
    /// Computed in this run.
    Ok,
    /// Loaded from the cache.
    Cached,
    /// The kind returned an error or panicked, or its results could not be written.
    Failed,
}

impl PointOutcome {
    /// The spelling used in manifest.json and points.csv.
    pub fn as_str(self) -> &'static str {
        match self {
            PointOutcome::Ok => "ok",
            PointOutcome::Cached => "cached",
            PointOutcome::Failed => "failed",
        }
    }
}

/// Status of one point after a run.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct PointStatus {
    /// Sweep index.
    pub index: usize,
    /// Point id.
    pub id: String,
    /// Cache key.
    pub key: String,
    /// How the point ended.
    pub status: PointOutcome,
    /// Failure message.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub message: Option<String>,
    /// Wall time of the computation (of the original run, for cached points).
    pub seconds: f64,
}

/// A finished point's record with its sweep index.
pub type IndexedRecord = (usize, PointRecord);

/// Whether point `index` belongs to shard `(i, n)`: round-robin, so every shard gets a mix of
/// cheap and expensive points of a sweep ordered by size.
pub fn in_shard(index: usize, shard: Option<(usize, usize)>) -> bool {
    shard.is_none_or(|(i, n)| index % n == i)
}

/// Runs the selected points of `exp` into `out`; returns per-point statuses (in sweep order) and
/// the records of the points that succeeded.
pub fn run_points(exp: &Experiment, out: &Path, opts: &RunOptions) -> Result<(Vec<PointStatus>, Vec<IndexedRecord>)> {
    let selected: Vec<&ResolvedPoint> = exp.points.iter().filter(|p| in_shard(p.index, opts.shard)).collect();
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(opts.jobs)
        .build()
        .map_err(|e| Error::Other(format!("thread pool: {e}")))?;
    let progress = progress::Progress::new(&exp.name, selected.len(), opts.quiet);
    let results: Vec<(PointStatus, Option<PointRecord>)> = pool.install(|| {
        selected
            .par_iter()
            .map(|p| {
                let r = run_point(exp, out, p, opts.force);
                progress.tick(r.0.status == PointOutcome::Failed);
                r
            })
            .collect()
    });
    progress.finish();
    let mut statuses = Vec::with_capacity(results.len());
    let mut records = Vec::new();
    for (s, r) in results {
        if let Some(r) = r {
            records.push((s.index, r));
        }
        statuses.push(s);
    }
    Ok((statuses, records))
}

fn run_point(exp: &Experiment, out: &Path, p: &ResolvedPoint, force: bool) -> (PointStatus, Option<PointRecord>) {
    let key = cache::point_key(exp, p);
    let status = |s: PointOutcome, message: Option<String>, seconds: f64| PointStatus {
        index: p.index,
        id: p.id.clone(),
        key: key.clone(),
        status: s,
        message,
        seconds,
    };
    if !force {
        if let Some(rec) = cache::load(out, &key) {
            return (status(PointOutcome::Cached, None, rec.seconds), Some(rec));
        }
    }
    let ctx = PointContext { point_id: p.id.clone(), index: p.index, inputs: crate::input::read_inputs(exp, p) };
    let start = Instant::now();
    let outcome = catch_unwind(AssertUnwindSafe(|| exp.kind.run(&p.canonical, &ctx)));
    let seconds = start.elapsed().as_secs_f64();
    let output = match outcome {
        Ok(Ok(o)) => o,
        Ok(Err(e)) => return (status(PointOutcome::Failed, Some(e.0), seconds), None),
        Err(panic) => {
            return (status(PointOutcome::Failed, Some(format!("panic: {}", panic_message(&panic))), seconds), None)
        }
    };
    match persist(out, p, exp.points.len(), &key, seconds, output) {
        Ok(rec) => (status(PointOutcome::Ok, None, seconds), Some(rec)),
        Err(e) => (status(PointOutcome::Failed, Some(format!("writing results: {e}")), seconds), None),
    }
}

fn persist(
    out: &Path,
    p: &ResolvedPoint,
    total: usize,
    key: &str,
    seconds: f64,
    output: crate::kind::PointOutput,
) -> Result<PointRecord> {
    let mut files = Vec::new();
    let folder = crate::output::points::point_folder(p, total);
    for a in &output.artefacts {
        for f in artefacts::write(&out.join(&folder), a)? {
            files.push(format!("{folder}/{f}"));
        }
    }
    let rec = PointRecord {
        key: key.to_string(),
        point_id: p.id.clone(),
        seconds,
        tables: output.tables,
        artefact_files: files,
    };
    cache::store(out, &rec)?;
    Ok(rec)
}

fn panic_message(p: &Box<dyn std::any::Any + Send>) -> String {
    p.downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| p.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic payload".into())
}
