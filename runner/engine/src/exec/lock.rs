//! The output directory's lock, checked before the first point is computed.
//!
//! A run takes an advisory lock (`flock`) on `<out>/.lock`: exclusive for a full run or a merge,
//! shared for a shard run (the shards of one SLURM array write disjoint records and run side by
//! side). A second full run on the same directory is refused with the holder's pid, host and
//! start time, which the holder writes into the lock file. Staleness cannot happen: the kernel
//! releases the lock of a process that dies, even by `kill -9`, so a leftover `.lock` of a dead
//! run holds nothing and is simply taken over.
//!
//! Before the first point the directory is also checked for writability (a probe file in it and
//! in `.cache`), `.cache` must be a directory, and an exclusive holder removes the temporary files
//! (`.NAME.PID.N.tmp`) that a killed or failed run left behind.

use std::fs::{File, OpenOptions, TryLockError};
use std::io::{Read, Seek, Write};
use std::path::Path;

use crate::error::{Error, Result};
use crate::output::{is_temporary, write_atomic};

/// A held lock; released when dropped (or when the process ends).
#[derive(Debug)]
pub struct OutputLock {
    _file: File,
}

/// Locks `out` (creating it) and checks that a run can write there. `shared` for shard runs.
pub fn acquire(out: &Path, shared: bool) -> Result<OutputLock> {
    std::fs::create_dir_all(out).map_err(|e| Error::io(out, format!("cannot create the output directory: {e}")))?;
    let path = out.join(".lock");
    let mut file = OpenOptions::new()
        .read(true)
        .write(true)
        .create(true)
        .truncate(false)
        .open(&path)
        .map_err(|e| Error::io(&path, format!("cannot open the output lock (is the directory writable?): {e}")))?;
    let taken = if shared { file.try_lock_shared() } else { file.try_lock() };
    match taken {
        Ok(()) => {}
        Err(TryLockError::WouldBlock) => {
            let mut holder = String::new();
            let _ = file.read_to_string(&mut holder);
            let holder = if holder.trim().is_empty() { "shard runs".to_string() } else { holder.trim().to_string() };
            return Err(Error::Other(format!(
                "{} is in use by another polycmc run ({holder}); wait for it to finish (lock: {})",
                out.display(),
                path.display()
            )));
        }
        // A file system without locks (some network mounts): run unlocked rather than not at all.
        Err(TryLockError::Error(e)) => {
            eprintln!("warning: cannot lock {}: {e}; running without a lock", path.display())
        }
    }
    if !shared {
        let me = format!(
            "pid {} on {}, started {}\n",
            std::process::id(),
            host_name(),
            crate::output::manifest::now_rfc3339()
        );
        let _ = file.set_len(0).and_then(|()| file.rewind()).and_then(|()| file.write_all(me.as_bytes()));
        remove_temporaries(out, 0);
    }
    check_writable(out)?;
    Ok(OutputLock { _file: file })
}

/// `out` and `out/.cache` accept files; `.cache` is a directory.
fn check_writable(out: &Path) -> Result<()> {
    let cache = crate::exec::cache::cache_dir(out);
    if cache.exists() && !cache.is_dir() {
        return Err(Error::io(&cache, "exists but is not a directory (the point records go there); remove it"));
    }
    for dir in [out, &cache] {
        let probe = dir.join(format!(".write-probe.{}", std::process::id()));
        write_atomic(&probe, b"").map_err(|e| Error::Other(format!("{} is not writable: {e}", dir.display())))?;
        let _ = std::fs::remove_file(&probe);
    }
    Ok(())
}

/// Removes temporary files under `dir` (the output directory, its `.cache` and point directories).
fn remove_temporaries(dir: &Path, depth: usize) {
    let Ok(entries) = std::fs::read_dir(dir) else { return };
    for entry in entries.flatten() {
        let Ok(kind) = entry.file_type() else { continue };
        let name = entry.file_name();
        if kind.is_file() && is_temporary(&name.to_string_lossy()) {
            let _ = std::fs::remove_file(entry.path());
        } else if kind.is_dir() && depth < 3 {
            remove_temporaries(&entry.path(), depth + 1);
        }
    }
}

fn host_name() -> String {
    std::fs::read_to_string("/proc/sys/kernel/hostname")
        .or_else(|_| std::fs::read_to_string("/etc/hostname"))
        .map(|h| h.trim().to_string())
        .ok()
        .filter(|h| !h.is_empty())
        .or_else(|| std::env::var("HOSTNAME").ok())
        .unwrap_or_else(|| "unknown host".into())
}
