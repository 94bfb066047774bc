//! The runner's use cases, shared by the CLI subcommands: run (optionally sharded), finalize
//! (tables, plots, expectations, manifest), check, bless, merge.

use std::path::{Path, PathBuf};

use crate::baseline::{self, Difference};
use crate::config::Experiment;
use crate::error::{Error, Result};
use crate::exec::store::Store;
use crate::exec::{self, cache, RunOptions};
use crate::output::expectations::{write_expectations, ExpectOutcome};
use crate::output::manifest::{self, Manifest};
use crate::output::points::{PointOutcome, PointStatus, PointsFile};
use crate::output::table::{self, Table, TableStream};
use crate::output::{plot, write_atomic};

/// Where outputs and baselines go.
#[derive(Debug, Clone, Default)]
pub struct Dirs {
    /// `--out`: parent of the per-experiment output directories (default `<root>/results/out`).
    pub out: Option<PathBuf>,
    /// `--baselines`: parent of the per-experiment baseline directories.
    pub baselines: Option<PathBuf>,
}

impl Dirs {
    /// Output directory of an experiment.
    pub fn out_dir(&self, exp: &Experiment) -> PathBuf {
        self.out.clone().unwrap_or_else(|| exp.root.join("results/out")).join(&exp.name)
    }
    /// Baseline directory of an experiment.
    pub fn baseline_dir(&self, exp: &Experiment) -> PathBuf {
        self.baselines.clone().unwrap_or_else(|| exp.root.join("results/baselines")).join(&exp.name)
    }
}

/// What happened to one experiment.
#[derive(Debug, Default)]
pub struct Outcome {
    /// Per-point statuses.
    pub statuses: Vec<PointStatus>,
    /// Names of the result tables written (none for shard runs).
    pub tables: Vec<String>,
    /// Expectation results.
    pub expectations: Vec<ExpectOutcome>,
    /// Problems drawing plots, and columns the kind wrote without declaring them.
    pub plot_errors: Vec<String>,
    /// The signal that stopped the run before all its points finished.
    pub interrupted: Option<i32>,
}

impl Outcome {
    /// Number of failed points.
    pub fn failed(&self) -> usize {
        self.statuses.iter().filter(|s| s.status == PointOutcome::Failed).count()
    }
    /// Number of failed expectations.
    pub fn failed_expectations(&self) -> usize {
        self.expectations.iter().filter(|e| !e.ok).count()
    }
}

/// Runs an experiment; unsharded runs are finalized, sharded ones only record their points. A run
/// stopped by SIGTERM/SIGINT (see [`exec::stop`]) records what finished the same way, with the
/// rest of its points `interrupted`, and says so in [`Outcome::interrupted`].
pub fn run(exp: &Experiment, dirs: &Dirs, opts: &RunOptions) -> Result<Outcome> {
    let out = dirs.out_dir(exp);
    let _lock = exec::lock::acquire(&out, opts.shard.is_some())?;
    let started = manifest::now_rfc3339();
    let store = Store::open(&out);
    let record = |statuses: exec::PointsResult| record_run(exp, &out, &store, opts, &started, statuses);
    let abandon = |result: exec::PointsResult| {
        eprintln!("{}: grace period over; writing what finished and leaving the running points", exp.name);
        if let Err(e) = record(result) {
            eprintln!("error: {e}");
        }
    };
    let result = exec::run_points(exp, &out, &store, opts, &abandon)?;
    record(result)
}

/// Writes the manifest (and for an unsharded run points.csv, tables, plots and expectations) of
/// a run's point results.
fn record_run(
    exp: &Experiment,
    out: &Path,
    store: &Store,
    opts: &RunOptions,
    started: &str,
    statuses: Vec<PointStatus>,
) -> Result<Outcome> {
    for s in statuses.iter().filter(|s| s.status == PointOutcome::Failed) {
        eprintln!("{}: point {} ({}) failed: {}", exp.name, s.index, s.id, s.message.as_deref().unwrap_or(""));
    }
    let interrupted = exec::stop::requested();
    if interrupted.is_some() {
        let n = statuses.iter().filter(|s| s.status == PointOutcome::Interrupted).count();
        eprintln!("{}: stopped by a signal: {n} of {} point(s) interrupted", exp.name, statuses.len());
    }
    let manifest_name = match opts.shard {
        Some((i, n)) => manifest::shard_manifest_name(i, n),
        None => manifest::MANIFEST_JSON.to_string(),
    };
    write_manifest(exp, &out.join(manifest_name), &statuses, opts, started)?;
    if opts.shard.is_some() {
        return Ok(Outcome { statuses, interrupted, ..Default::default() });
    }
    PointsFile::write_statuses(exp, &statuses, out)?;
    let mut outcome = finalize(exp, out, store, &statuses)?;
    outcome.statuses = statuses;
    outcome.interrupted = interrupted;
    Ok(outcome)
}

/// Writes tables, plots and the expectation report from the records in `store` of the points
/// that finished (`ok` or `cached` in `statuses`), streaming the rows to disk in sweep order.
pub fn finalize(exp: &Experiment, out: &Path, store: &Store, statuses: &[PointStatus]) -> Result<Outcome> {
    let mut stream = TableStream::new(out);
    let mut sorted: Vec<&PointStatus> =
        statuses.iter().filter(|s| matches!(s.status, PointOutcome::Ok | PointOutcome::Cached)).collect();
    sorted.sort_by_key(|s| s.index);
    for s in sorted {
        let rec = store.get(&s.key.to_string()).ok_or_else(|| {
            Error::Other(format!("{}: the record of point {} is gone from the cache", exp.name, s.index))
        })?;
        let p = exp.points.get(s.index).expect("a point of this experiment");
        stream.push(&p, &rec.tables)?;
    }
    let undeclared = crate::config::columns::undeclared(exp.kind, &stream.written());
    let names = stream.finish()?;
    let mut plot_errors = Vec::new();
    if !undeclared.is_empty() {
        let e = format!(
            "kind `{}` wrote what its tables() do not declare: {} (update the declaration)",
            exp.kind.name(),
            undeclared.join(", ")
        );
        eprintln!("{}: {e}", exp.name);
        plot_errors.push(e);
    }
    // Plots and expectations read the tables back; a sweep without them never holds its rows.
    let tables =
        if exp.raw.plots.is_empty() && exp.raw.expect.is_empty() { Vec::new() } else { read_tables(out, &names)? };
    for spec in &exp.raw.plots {
        let result = match tables.iter().find(|t| t.name == spec.table) {
            Some(t) if !plot::selects_rows(spec, t) => {
                let filter = crate::canonical::cell_text(&toml::Value::Table(spec.filter.clone()));
                eprintln!("{}: plot `{}` skipped: no row of `{}` matches where {filter}", exp.name, spec.name, t.name);
                Ok(())
            }
            Some(t) => plot::draw(out, spec, t),
            None if !exp.overrides.is_empty() => {
                eprintln!(
                    "{}: plot `{}` skipped: no point under the overrides wrote table `{}`",
                    exp.name, spec.name, spec.table
                );
                Ok(())
            }
            None => Err(Error::Other(format!("plot `{}`: no table `{}` was produced", spec.name, spec.table))),
        };
        if let Err(e) = result {
            eprintln!("{}: {e}", exp.name);
            plot_errors.push(e.to_string());
        }
    }
    let expectations = baseline::evaluate_expectations(&tables, &exp.raw.expect, &exp.overrides);
    write_expectations(out, &expectations)?;
    for e in expectations.iter().filter(|e| !e.ok) {
        eprintln!("{}: expectation failed: {}", exp.name, e.message);
    }
    for e in expectations.iter().filter(|e| !e.applicable) {
        eprintln!("{}: {}", exp.name, e.message);
    }
    Ok(Outcome { statuses: Vec::new(), tables: names, expectations, plot_errors, interrupted: None })
}

/// The result tables `names` as written into `out`.
fn read_tables(out: &Path, names: &[String]) -> Result<Vec<Table>> {
    names.iter().map(|n| table::read_csv(&out.join(format!("{n}.csv")))).collect()
}

/// Name of the table (and CSV) the timing columns move to; never compared with a baseline.
pub use crate::output::table::TIMINGS_TABLE;

fn write_manifest(
    exp: &Experiment,
    path: &Path,
    statuses: &[PointStatus],
    opts: &RunOptions,
    started: &str,
) -> Result<()> {
    let (git_commit, git_dirty) = manifest::git_state(&exp.root);
    let points = statuses;
    let m = Manifest {
        experiment: exp.name.clone(),
        kind: exp.kind.name().to_string(),
        kind_version: exp.kind.version(),
        file: exp.file.display().to_string(),
        resolved_config: toml::to_string(&exp.raw).unwrap_or_default(),
        git_commit,
        git_dirty,
        polycmc_version: env!("CARGO_PKG_VERSION").to_string(),
        rustc_version: env!("POLYCMC_RUSTC_VERSION").to_string(),
        code_version: cache::code_version(exp).to_string(),
        executable_hash: cache::executable_hash().to_string(),
        threads: opts.jobs,
        shard: opts.shard.map(|(i, n)| [i, n]),
        started: started.to_string(),
        finished: manifest::now_rfc3339(),
        points,
    };
    m.write(path)
}

/// Compares the outcome's tables with the baselines.
pub fn check(exp: &Experiment, dirs: &Dirs, outcome: &Outcome) -> Result<Vec<Difference>> {
    let tables = read_tables(&dirs.out_dir(exp), &outcome.tables)?;
    Ok(baseline::compare(&tables, &dirs.baseline_dir(exp), &exp.raw.checks))
}

/// Writes the outcome's tables as baselines.
pub fn bless(exp: &Experiment, dirs: &Dirs, outcome: &Outcome) -> Result<PathBuf> {
    let dir = dirs.baseline_dir(exp);
    let chosen: Vec<String> = outcome
        .tables
        .iter()
        .filter(|t| exp.raw.checks.tables.is_empty() || exp.raw.checks.tables.contains(t))
        .cloned()
        .collect();
    let selected = read_tables(&dirs.out_dir(exp), &chosen)?;
    baseline::bless(&selected, &dir)?;
    Ok(dir)
}

/// Assembles the tables of a sharded run from the point records in the output directory and in
/// any extra shard output directories (`from`, each the `--out` of a shard run).
pub fn merge(exp: &Experiment, dirs: &Dirs, from: &[PathBuf]) -> Result<Outcome> {
    let out = dirs.out_dir(exp);
    let _lock = exec::lock::acquire(&out, false)?;
    let started = manifest::now_rfc3339();
    let store = Store::open(&out);
    let shards: Vec<(PathBuf, Store)> = from
        .iter()
        .map(|d| d.join(&exp.name))
        .map(|d| {
            let s = Store::open(&d);
            (d, s)
        })
        .collect();
    let mut statuses = Vec::new();
    let mut missing = Vec::new();
    for p in exp.points.iter() {
        let key = cache::point_key(exp, &p);
        let found = store
            .seconds_of(&key)
            .or_else(|| shards.iter().find_map(|(d, s)| import(d, s, &out, &store, &key).map(|r| r.seconds)));
        match found {
            Some(seconds) => statuses.push(PointStatus::new(&p, &key, PointOutcome::Cached, None, seconds)),
            None => missing.push(p.index),
        }
    }
    if !missing.is_empty() {
        let failures = shard_failures(&out, from, &exp.name);
        return Err(Error::Other(format!(
            "{}: {} of {} points have no result (indices {:?}){}",
            exp.name,
            missing.len(),
            exp.points.len(),
            &missing[..missing.len().min(20)],
            failures
        )));
    }
    // The merged directory reads like an unsharded run's: manifest.json (points loaded from the
    // shards' records, hence `cached`) and points.csv, so `report` works after a sharded run.
    let opts = RunOptions { jobs: 1, quiet: true, ..RunOptions::default() };
    write_manifest(exp, &out.join(manifest::MANIFEST_JSON), &statuses, &opts, &started)?;
    PointsFile::write_statuses(exp, &statuses, &out)?;
    let mut outcome = finalize(exp, &out, &store, &statuses)?;
    outcome.statuses = statuses;
    Ok(outcome)
}

/// Copies a record and its artefacts from a shard's output directory (`shard_out`, its records
/// `shard`) into `out`'s `store`.
fn import(shard_out: &Path, shard: &Store, out: &Path, store: &Store, key: &str) -> Option<cache::PointRecord> {
    let rec = shard.get(key)?;
    for f in &rec.artefact_files {
        let bytes = std::fs::read(shard_out.join(f)).ok()?;
        write_atomic(&out.join(f), &bytes).ok()?;
    }
    store.put(&rec).ok()?;
    Some(rec)
}

/// Failure messages recorded in shard manifests, for the merge error (a manifest that cannot
/// be read is named as such).
fn shard_failures(out: &Path, from: &[PathBuf], name: &str) -> String {
    let mut lines = Vec::new();
    for dir in std::iter::once(out.to_path_buf()).chain(from.iter().map(|d| d.join(name))) {
        let Ok(entries) = std::fs::read_dir(&dir) else { continue };
        let mut files: Vec<PathBuf> = entries
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.file_name().is_some_and(|n| n.to_string_lossy().starts_with("manifest.shard-")))
            .collect();
        files.sort();
        for f in files {
            match Manifest::read(&f) {
                Ok(m) => lines.extend(m.points.iter().filter(|p| p.status.status == PointOutcome::Failed).map(|p| {
                    format!("\n  point {} failed: {}", p.status.index, p.status.message.as_deref().unwrap_or(""))
                })),
                Err(e) => lines.push(format!("\n  {e}")),
            }
        }
    }
    lines.concat()
}
