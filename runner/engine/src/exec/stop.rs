//! Graceful stop on SIGTERM or SIGINT (what SLURM sends before it kills a preempted or timed-out
//! job, and Ctrl-C).
//!
//! The first signal asks the run to stop: no further point starts, running points may finish
//! within the grace period (`--grace`), then isolated children (each its own process group, see
//! [`super::isolate`]) are killed with SIGKILL, and the run writes its manifest (unstarted and
//! killed points `interrupted`) and the tables of the points that finished, and exits with
//! 128 + the signal number (143 for SIGTERM, 130 for SIGINT). A second signal kills the
//! children and exits at once with the same status; records already stored stay valid (they
//! are written atomically), nothing else is written.

use std::sync::atomic::{AtomicBool, AtomicI32, AtomicUsize, Ordering};

/// Signals received since [`install`].
static RECEIVED: AtomicUsize = AtomicUsize::new(0);
/// The first signal's number (0: none).
static FIRST: AtomicI32 = AtomicI32::new(0);
/// Process-group ids of the running isolated children (0: free slot).
static CHILDREN: [AtomicI32; MAX_CHILDREN] = [const { AtomicI32::new(0) }; MAX_CHILDREN];
/// Whether the grace period is over (children are then killed as they register).
static EXPIRED: AtomicBool = AtomicBool::new(false);
/// More children than this at once are not tracked (a run has at most `--jobs` of them).
const MAX_CHILDREN: usize = 1024;

/// Default grace period (seconds): inside SLURM's default KillWait of 30 s, the time between
/// the signal and SIGKILL.
pub const DEFAULT_GRACE: f64 = 25.0;

extern "C" fn on_signal(sig: libc::c_int) {
    // Only atomics, kill and _exit here: all async-signal-safe.
    if RECEIVED.fetch_add(1, Ordering::SeqCst) == 0 {
        FIRST.store(sig, Ordering::SeqCst);
        return;
    }
    kill_children();
    // SAFETY: _exit ends the process without running anything that is not async-signal-safe.
    unsafe { libc::_exit(128 + sig) }
}

/// Installs the SIGTERM and SIGINT handlers of a run (idempotent).
pub fn install() {
    let handler: extern "C" fn(libc::c_int) = on_signal;
    // SAFETY: the handler only touches atomics and calls kill/_exit (async-signal-safe); the
    // sigaction struct is zeroed and filled before use.
    unsafe {
        let mut action: libc::sigaction = std::mem::zeroed();
        action.sa_sigaction = handler as libc::sighandler_t;
        action.sa_flags = libc::SA_RESTART;
        libc::sigemptyset(&mut action.sa_mask);
        libc::sigaction(libc::SIGTERM, &action, std::ptr::null_mut());
        libc::sigaction(libc::SIGINT, &action, std::ptr::null_mut());
    }
}

/// The signal that asked the run to stop, if one did.
pub fn requested() -> Option<i32> {
    (RECEIVED.load(Ordering::SeqCst) > 0).then(|| FIRST.load(Ordering::SeqCst))
}

/// The exit status of a run stopped by signal `sig`: 128 + `sig`, as a shell reports a process
/// the signal killed.
pub fn exit_status(sig: i32) -> u8 {
    u8::try_from(128 + sig).unwrap_or(u8::MAX)
}

/// Ends the grace period: kills the running children, and any child that registers later.
pub fn expire() {
    EXPIRED.store(true, Ordering::SeqCst);
    kill_children();
}

/// Kills every registered child's process group with SIGKILL.
fn kill_children() {
    for slot in &CHILDREN {
        let pgid = slot.load(Ordering::SeqCst);
        if pgid > 0 {
            // SAFETY: kill only sends a signal; a negative pid names the child's own group.
            unsafe { libc::kill(-pgid, libc::SIGKILL) };
        }
    }
}

/// A running child's registration; unregisters on drop.
pub struct ChildGuard(Option<usize>);

/// Registers child process group `pgid` to be killed at the end of the grace period (at once
/// if it is over).
pub fn register(pgid: i32) -> ChildGuard {
    let slot = CHILDREN.iter().position(|s| s.compare_exchange(0, pgid, Ordering::SeqCst, Ordering::SeqCst).is_ok());
    if EXPIRED.load(Ordering::SeqCst) {
        // SAFETY: as in kill_children.
        unsafe { libc::kill(-pgid, libc::SIGKILL) };
    }
    ChildGuard(slot)
}

impl Drop for ChildGuard {
    fn drop(&mut self) {
        if let Some(i) = self.0 {
            CHILDREN[i].store(0, Ordering::SeqCst);
        }
    }
}
