//! Progress: an indicatif bar on a terminal; plain lines at most every 10 s (and at the end)
//! otherwise, so CI logs stay readable.

use std::io::IsTerminal;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;
use std::time::{Duration, Instant};

use indicatif::{ProgressBar, ProgressStyle};

pub struct Progress {
    name: String,
    total: usize,
    done: AtomicUsize,
    failed: AtomicUsize,
    bar: Option<ProgressBar>,
    last_line: Mutex<Instant>,
    start: Instant,
    quiet: bool,
    /// Where the state is also written as JSON for `polycmc serve` (see [`PROGRESS_FILE`]).
    file: Option<(std::path::PathBuf, Mutex<Instant>)>,
}

/// The progress of a running experiment in its output directory: `{"experiment", "total", "done",
/// "failed", "finished"}`, rewritten at most twice a second and at the end.
pub const PROGRESS_FILE: &str = ".progress.json";

impl Progress {
    pub fn new(name: &str, total: usize, quiet: bool) -> Self {
        let bar = (!quiet && std::io::stderr().is_terminal()).then(|| {
            let b = ProgressBar::new(total as u64);
            b.set_style(
                ProgressStyle::with_template("{prefix} [{bar:30}] {pos}/{len} {msg} ETA {eta}")
                    .expect("valid template")
                    .progress_chars("=> "),
            );
            b.set_prefix(name.to_string());
            b
        });
        Progress {
            name: name.into(),
            total,
            done: AtomicUsize::new(0),
            failed: AtomicUsize::new(0),
            bar,
            last_line: Mutex::new(Instant::now()),
            start: Instant::now(),
            quiet,
            file: None,
        }
    }

    /// Also keep `out/.progress.json` up to date.
    pub fn with_file(mut self, out: &std::path::Path) -> Self {
        self.file = Some((out.join(PROGRESS_FILE), Mutex::new(Instant::now())));
        self.write_file(false);
        self
    }

    fn write_file(&self, finished: bool) {
        let Some((path, _)) = &self.file else { return };
        let state = serde_json::json!({
            "experiment": self.name,
            "total": self.total,
            "done": self.done.load(Ordering::Relaxed),
            "failed": self.failed.load(Ordering::Relaxed),
            "finished": finished,
        });
        // Progress is advisory: a failed write must not fail the run.
        let _ = crate::output::write_atomic(path, state.to_string().as_bytes());
    }

    pub fn tick(&self, failed: bool) {
        let done = self.done.fetch_add(1, Ordering::Relaxed) + 1;
        let nfail =
            if failed { self.failed.fetch_add(1, Ordering::Relaxed) + 1 } else { self.failed.load(Ordering::Relaxed) };
        if let Some((_, last)) = &self.file {
            let mut last = last.lock().expect("progress lock");
            if last.elapsed() >= Duration::from_millis(500) {
                *last = Instant::now();
                self.write_file(false);
            }
        }
        if let Some(b) = &self.bar {
            b.set_position(done as u64);
            b.set_message(format!("({nfail} failed)"));
        } else if !self.quiet {
            let mut last = self.last_line.lock().expect("progress lock");
            if last.elapsed() >= Duration::from_secs(10) {
                *last = Instant::now();
                let elapsed = self.start.elapsed().as_secs_f64();
                let eta = elapsed / done as f64 * (self.total - done) as f64;
                eprintln!("{}: {done}/{} points, {nfail} failed, ETA {eta:.0} s", self.name, self.total);
            }
        }
    }

    pub fn finish(&self) {
        self.write_file(true);
        if let Some(b) = &self.bar {
            b.finish_and_clear();
        }
        if !self.quiet {
            eprintln!(
                "{}: {}/{} points, {} failed, {:.1} s",
                self.name,
                self.done.load(Ordering::Relaxed),
                self.total,
                self.failed.load(Ordering::Relaxed),
                self.start.elapsed().as_secs_f64()
            );
        }
    }
}
