//! Running points: a rayon pool of `--jobs` threads, cache look-up, failure isolation (errors and
//! panics become per-point failures; big points run in a child process, see [`isolate`], so an
//! allocation failure fails its point alone), and progress reporting.

pub mod cache;
pub mod isolate;
pub mod lock;
mod progress;
pub mod stop;
pub mod store;
pub use progress::PROGRESS_FILE;

use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::Path;
use std::sync::{mpsc, OnceLock};
use std::time::{Duration, Instant};

use rayon::prelude::*;

use crate::config::{Experiment, ResolvedPoint};
use crate::error::{Error, Result};
use crate::kind::PointContext;
use crate::output::artefacts;
use crate::output::points::{point_folder, PointOutcome, PointStatus};
use cache::PointRecord;
use store::Store;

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
    /// Which points run in a child process.
    pub isolation: isolate::Isolation,
    /// After a stop request (SIGTERM, SIGINT), how long running points may go on.
    pub grace: Duration,
}

impl Default for RunOptions {
    /// One thread, cached points reused, all points, progress shown, default isolation.
    fn default() -> Self {
        RunOptions {
            jobs: 1,
            force: false,
            shard: None,
            quiet: false,
            isolation: isolate::Isolation::default(),
            grace: Duration::from_secs_f64(stop::DEFAULT_GRACE),
        }
    }
}

/// Whether point `index` belongs to shard `(i, n)`: round-robin, so every shard gets a mix of
/// cheap and expensive points of a sweep ordered by size.
pub fn in_shard(index: usize, shard: Option<(usize, usize)>) -> bool {
    shard.is_none_or(|(i, n)| index % n == i)
}

/// What became of the selected points, in sweep order (the records of those that succeeded are
/// in the store).
pub type PointsResult = Vec<PointStatus>;

/// Runs the selected points of `exp` into `out`'s record `store`; returns per-point statuses (in
/// sweep order).
///
/// After a stop request (see [`stop`]) no point starts; once `opts.grace` has passed, isolated
/// children are killed, and if points computing in this process are still running, `abandon`
/// receives what finished (the rest `interrupted`) and the process exits with the stop's status
/// without waiting for them.
pub fn run_points(
    exp: &Experiment,
    out: &Path,
    store: &Store,
    opts: &RunOptions,
    abandon: &dyn Fn(PointsResult),
) -> Result<PointsResult> {
    let selected: Vec<usize> = (0..exp.points.len()).filter(|&i| in_shard(i, opts.shard)).collect();
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(opts.jobs)
        .build()
        .map_err(|e| Error::Other(format!("thread pool: {e}")))?;
    let progress = progress::Progress::new(&exp.name, selected.len(), opts.quiet).with_file(out);
    let slots: Vec<OnceLock<PointStatus>> = selected.iter().map(|_| OnceLock::new()).collect();
    let (done_tx, done_rx) = mpsc::channel::<()>();
    std::thread::scope(|scope| {
        scope.spawn(|| {
            pool.install(|| {
                selected.par_iter().zip(&slots).for_each(|(&index, slot)| {
                    let r = run_point(exp, out, store, index, opts);
                    progress.tick(r.status == PointOutcome::Failed);
                    let _ = slot.set(r);
                })
            });
            let _ = done_tx.send(());
        });
        watch_for_stop(&done_rx, opts.grace, || {
            progress.finish();
            let finished =
                selected.iter().zip(&slots).map(|(&i, s)| s.get().cloned().unwrap_or_else(|| interrupted(exp, i)));
            abandon(finished.collect());
        });
    });
    progress.finish();
    // Converted in place: the statuses of 10⁶ points are held once.
    Ok(slots
        .into_iter()
        .enumerate()
        .map(|(j, s)| s.into_inner().unwrap_or_else(|| interrupted(exp, selected[j])))
        .collect())
}

/// Waits for the workers' end (`done`); after a stop request and `grace`, kills the isolated
/// children, gives their points a second to come back, and if the workers are still busy calls
/// `abandon` and exits with the stop's status.
fn watch_for_stop(done: &mpsc::Receiver<()>, grace: Duration, abandon: impl FnOnce()) {
    let mut asked: Option<Instant> = None;
    loop {
        match done.recv_timeout(Duration::from_millis(100)) {
            Err(mpsc::RecvTimeoutError::Timeout) => {}
            _ => return,
        }
        let Some(sig) = stop::requested() else { continue };
        if asked.get_or_insert_with(Instant::now).elapsed() < grace {
            continue;
        }
        stop::expire();
        if done.recv_timeout(Duration::from_secs(1)).is_ok() {
            return;
        }
        abandon();
        std::process::exit(i32::from(stop::exit_status(sig)));
    }
}

/// The status of point `index`, which the stop request kept from starting or finishing.
fn interrupted(exp: &Experiment, index: usize) -> PointStatus {
    let p = exp.points.get(index).expect("a selected point");
    PointStatus::new(&p, &cache::point_key(exp, &p), PointOutcome::Interrupted, None, 0.0)
}

fn run_point(exp: &Experiment, out: &Path, store: &Store, index: usize, opts: &RunOptions) -> PointStatus {
    let p = exp.points.get(index).expect("a selected point");
    let p = &p;
    let key = cache::point_key(exp, p);
    let status =
        |s: PointOutcome, message: Option<String>, seconds: f64| PointStatus::new(p, &key, s, message, seconds);
    if !opts.force {
        if let Some(seconds) = store.seconds_of(&key) {
            return status(PointOutcome::Cached, None, seconds);
        }
    }
    if stop::requested().is_some() {
        return status(PointOutcome::Interrupted, None, 0.0);
    }
    if opts.isolation.applies(p) {
        return match isolate::run_in_child(exp, out, p, &opts.isolation) {
            Err((_, seconds)) if stop::requested().is_some() => status(PointOutcome::Interrupted, None, seconds),
            Ok(seconds) => {
                store.catch_up();
                match store.get(&key) {
                    Some(_) => status(PointOutcome::Ok, None, seconds),
                    None => status(PointOutcome::Failed, Some("the child process stored no record".into()), seconds),
                }
            }
            Err((message, seconds)) => status(PointOutcome::Failed, Some(message), seconds),
        };
    }
    match compute_and_store(exp, out, store, p, &key) {
        Ok(seconds) => status(PointOutcome::Ok, None, seconds),
        Err((message, seconds)) => status(PointOutcome::Failed, Some(message), seconds),
    }
}

/// Runs point `p` in this process and stores its record: the computation's wall time, or the
/// failure message (kind error, panic, write error) and the time.
fn compute_and_store(
    exp: &Experiment,
    out: &Path,
    store: &Store,
    p: &ResolvedPoint,
    key: &str,
) -> std::result::Result<f64, (String, f64)> {
    let ctx = PointContext { point_id: p.id.clone(), index: p.index, inputs: exp.read_inputs(p) };
    let start = Instant::now();
    let outcome = catch_unwind(AssertUnwindSafe(|| exp.kind.run(&p.canonical, &ctx)));
    let seconds = start.elapsed().as_secs_f64();
    let output = match outcome {
        Ok(Ok(o)) => o,
        Ok(Err(e)) => return Err((e.0, seconds)),
        Err(panic) => return Err((format!("panic: {}", panic_message(&panic)), seconds)),
    };
    match persist(out, store, p, exp.points.len(), key, seconds, output) {
        Ok(()) => Ok(seconds),
        Err(e) => Err((format!("writing results: {e}"), seconds)),
    }
}

/// The child side of [`isolate::run_in_child`]: computes point `index` of `exp` into `out`'s
/// cache and returns the report the child prints.
pub fn run_child_point(exp: &Experiment, out: &Path, index: usize) -> Result<isolate::ChildReport> {
    let p = exp.points.get(index).ok_or_else(|| {
        Error::Usage(format!("{}: there is no point {index} ({} points)", exp.name, exp.points.len()))
    })?;
    let key = cache::point_key(exp, &p);
    let store = Store::open_for_append(out);
    Ok(match compute_and_store(exp, out, &store, &p, &key) {
        Ok(seconds) => isolate::ChildReport { error: None, seconds },
        Err((message, seconds)) => isolate::ChildReport { error: Some(message), seconds },
    })
}

fn persist(
    out: &Path,
    store: &Store,
    p: &ResolvedPoint,
    total: usize,
    key: &str,
    seconds: f64,
    output: crate::kind::PointOutput,
) -> Result<()> {
    let mut files = Vec::new();
    let folder = point_folder(p, total);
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
    store.put(&rec)
}

fn panic_message(p: &Box<dyn std::any::Any + Send>) -> String {
    p.downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| p.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic payload".into())
}
