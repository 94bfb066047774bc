//! Process isolation of a point: an allocation failure fails that point alone.
//!
//! On stable Rust an out-of-memory allocation aborts the process (`handle_alloc_error`), so it
//! cannot be caught in process. A point whose estimated memory exceeds
//! [`Isolation::above_bytes`] (every point with `--isolate`) therefore runs in a child `polycmc`
//! (the hidden subcommand `__point`): the child re-loads the experiment file with the same
//! overrides and limits, runs the one point, stores its record in the output directory's cache
//! exactly as an in-process run would (so tables are byte-identical), and prints one JSON
//! status line. The parent reads the record back from the cache. A child that dies — SIGABRT
//! after "memory allocation of N bytes failed", SIGKILL from the kernel — fails its point with a
//! message naming the signal and the estimate; the other points go on and are written.
//!
//! The child limits its own address space with `setrlimit(RLIMIT_AS)` (libc) to the run's
//! `--max-memory` plus [`ADDRESS_SPACE_SLACK`] (the program's own mappings, thread stacks and
//! malloc arenas, which count as address space but are mostly never touched), so a runaway point
//! gets a failed allocation instead of the kernel's OOM killer taking the machine. Small points
//! keep running in process: isolation costs a process start and a re-load per point (a few ms).

use std::path::Path;
use std::process::{Command, Stdio};

use serde::{Deserialize, Serialize};

use crate::config::limits::human_bytes;
use crate::config::{Experiment, Limits, ResolvedPoint};

/// Which points run in a child process, and its limits.
#[derive(Debug, Clone, Copy)]
pub struct Isolation {
    /// Every point in a child (`--isolate`).
    pub all: bool,
    /// Points whose estimated memory exceeds this many bytes run in a child.
    pub above_bytes: f64,
    /// The run's limits: the child loads with the same limits, and its address space is
    /// `limits.max_memory` + [`ADDRESS_SPACE_SLACK`].
    pub limits: Limits,
}

/// Points estimated above this run in a child by default (bytes).
pub const ISOLATE_ABOVE: f64 = (1u64 << 30) as f64;

/// Address space a child gets beyond `--max-memory` (bytes): mappings that count as address
/// space without being resident (binary, thread stacks, one 64 MiB malloc arena per thread).
pub const ADDRESS_SPACE_SLACK: f64 = (1u64 << 30) as f64;

impl Default for Isolation {
    fn default() -> Self {
        Isolation { all: false, above_bytes: ISOLATE_ABOVE, limits: Limits::default() }
    }
}

impl Isolation {
    /// Whether point `p` runs in a child process.
    pub fn applies(&self, p: &ResolvedPoint) -> bool {
        self.all || p.estimate.bytes > self.above_bytes
    }
    /// The child's address-space limit (bytes).
    pub fn address_space(&self) -> u64 {
        (self.limits.max_memory + ADDRESS_SPACE_SLACK).min(u64::MAX as f64) as u64
    }
}

/// What a child prints on its last stdout line.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct ChildReport {
    /// The kind's failure message, `None` on success (the record is then in the cache).
    pub error: Option<String>,
    /// Wall time of the computation.
    pub seconds: f64,
}

/// Runs point `p` of `exp` in a child `polycmc __point`; `Ok(seconds)` once its record is in
/// `out`'s cache, `Err((message, seconds))` if the kind failed or the child died.
pub fn run_in_child(exp: &Experiment, out: &Path, p: &ResolvedPoint, iso: &Isolation) -> Result<f64, (String, f64)> {
    let exe = std::env::current_exe().map_err(|e| (format!("cannot find own executable: {e}"), 0.0))?;
    let mut cmd = Command::new(exe);
    cmd.arg("__point").arg(&exp.file).arg("--name").arg(&exp.name).arg("--index").arg(p.index.to_string());
    cmd.arg("--out").arg(out);
    for o in &exp.overrides {
        cmd.arg("--set").arg(o);
    }
    cmd.arg("--max-memory").arg(format!("{}", iso.limits.max_memory));
    cmd.arg("--max-work").arg(format!("{:e}", iso.limits.max_work));
    cmd.arg("--address-space").arg(iso.address_space().to_string());
    cmd.stdin(Stdio::null()).stdout(Stdio::piped()).stderr(Stdio::piped());
    own_group_dying_with_parent(&mut cmd);
    let start = std::time::Instant::now();
    let child = cmd.spawn().map_err(|e| (format!("cannot start the child process: {e}"), 0.0))?;
    let _registered = super::stop::register(child.id() as i32);
    let output = child.wait_with_output().map_err(|e| (format!("waiting for the child process: {e}"), 0.0))?;
    let elapsed = start.elapsed().as_secs_f64();
    let stdout = String::from_utf8_lossy(&output.stdout);
    if let Some(report) = stdout.lines().last().and_then(|l| serde_json::from_str::<ChildReport>(l).ok()) {
        return match report.error {
            None => Ok(report.seconds),
            Some(e) => Err((e, report.seconds)),
        };
    }
    let stderr = String::from_utf8_lossy(&output.stderr);
    Err((death_message(p, iso, output.status, &stderr), elapsed))
}

/// Makes the child the leader of its own process group (so the parent's stop can kill it and
/// whatever it started with one `kill(-pgid)`, and Ctrl-C at a terminal reaches the parent
/// alone), has the kernel kill it when the parent dies (`PR_SET_PDEATHSIG`), and has it ignore
/// SIGTERM and SIGINT: the parent decides when a child stops (see [`super::stop`]).
fn own_group_dying_with_parent(cmd: &mut Command) {
    use std::os::unix::process::CommandExt;
    // SAFETY: getpid before the fork; in the child only async-signal-safe calls (prctl, signal,
    // getppid, _exit) run between fork and exec.
    let parent = unsafe { libc::getpid() };
    cmd.process_group(0);
    unsafe {
        cmd.pre_exec(move || {
            libc::prctl(libc::PR_SET_PDEATHSIG, libc::SIGKILL);
            libc::signal(libc::SIGTERM, libc::SIG_IGN);
            libc::signal(libc::SIGINT, libc::SIG_IGN);
            if libc::getppid() != parent {
                libc::_exit(1);
            }
            Ok(())
        });
    }
}

/// Why a child ended without a report: the signal or exit code, out of memory if the allocator
/// said so, and the point's estimate against the child's limit.
fn death_message(p: &ResolvedPoint, iso: &Isolation, status: std::process::ExitStatus, stderr: &str) -> String {
    use std::os::unix::process::ExitStatusExt;
    let oom = stderr.contains("memory allocation of") || status.signal() == Some(9);
    let how = match status.signal() {
        Some(s) => format!("aborted (signal {s}{})", signal_name(s)),
        None => format!("exited with status {} without a result", status.code().unwrap_or(-1)),
    };
    let cause = if oom { ": out of memory" } else { "" };
    let lines = || stderr.lines().map(str::trim).filter(|l| !l.is_empty() && !l.starts_with("note:"));
    let last = lines().find(|l| l.contains("memory allocation of")).or_else(|| lines().next_back()).unwrap_or("");
    let said = if last.is_empty() { String::new() } else { format!("; it said: {last}") };
    format!(
        "point {} {how}{cause} (estimate {}, child address-space limit {}){said}",
        p.index,
        human_bytes(p.estimate.bytes),
        human_bytes(iso.address_space() as f64)
    )
}

fn signal_name(s: i32) -> &'static str {
    match s {
        6 => ", SIGABRT",
        9 => ", SIGKILL",
        11 => ", SIGSEGV",
        _ => "",
    }
}

/// Limits this process's address space to `bytes` (`setrlimit(RLIMIT_AS)`).
/// Only the soft limit changes, never above the hard limit.
pub fn limit_address_space(bytes: u64) -> std::io::Result<()> {
    let mut limit = libc::rlimit { rlim_cur: 0, rlim_max: 0 };
    // SAFETY: getrlimit writes into the struct we own; setrlimit reads it and changes only this
    // process's limits.
    let rc = unsafe {
        if libc::getrlimit(libc::RLIMIT_AS, &mut limit) != 0 {
            return Err(std::io::Error::last_os_error());
        }
        limit.rlim_cur = (bytes as libc::rlim_t).min(limit.rlim_max);
        libc::setrlimit(libc::RLIMIT_AS, &limit)
    };
    if rc == 0 {
        Ok(())
    } else {
        Err(std::io::Error::last_os_error())
    }
}
