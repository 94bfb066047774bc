//! Runner benchmark (`cargo bench -p polycmc --bench runner`):
//! 1. per-point overhead of the runner with a trivial kind, against the baseline "the same kind
//!    called directly in a loop" (target: < 1 ms per point);
//! 2. parallel speedup of a CPU-bound kind on all cores against `--jobs 1` (target ≥ 0.9 × cores);
//! 3. scale: `POLYCMC_BENCH_POINTS` (default 10⁶) trivial points through the `polycmc` binary with
//!    `--jobs 2` — runner overhead per point against the same kind called directly in a loop
//!    (target ≤ 100 µs), peak memory (target ≤ 300 MB), bytes on disk per point (≤ 1 KB), files
//!    (≤ 1000), the cached rerun (≤ 10 s), and `validate` alone (the memory of the loaded sweep).

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

use polycmc_engine::{Dirs, RunOptions};

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("polycmc-bench-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(d.join("experiments")).unwrap();
    d
}

fn run(text: &str, name: &str, jobs: usize) -> f64 {
    let dir = scratch(name);
    let file = dir.join("experiments/bench.toml");
    std::fs::write(&file, text).unwrap();
    let exps = polycmc_engine::load(&polycmc_kinds::catalogue(), &file, &[]).unwrap();
    let opts = RunOptions { jobs, force: true, shard: None, quiet: true, ..RunOptions::default() };
    let dirs = Dirs { out: Some(dir.join("out")), baselines: None };
    let t = Instant::now();
    let outcome = polycmc_engine::run(&exps[0], &dirs, &opts).unwrap();
    let secs = t.elapsed().as_secs_f64();
    assert_eq!(outcome.failed(), 0);
    let _ = std::fs::remove_dir_all(&dir);
    secs
}

/// Seconds to canonicalize and run `n` points of the `sleep` kind directly (the baseline).
fn direct_calls(n: usize) -> f64 {
    let kind = polycmc_kinds::catalogue().find("sleep").unwrap();
    let t = Instant::now();
    for i in 0..n {
        let mut p = toml::Table::new();
        p.insert("x".into(), toml::Value::Float(i as f64 / n as f64));
        let c = kind.canonicalize(&p).unwrap();
        let ctx = polycmc_engine::kind::PointContext { index: i, ..Default::default() };
        std::hint::black_box(kind.run(&c, &ctx).unwrap());
    }
    t.elapsed().as_secs_f64()
}

fn main() {
    let cores = std::thread::available_parallelism().map(|n| n.get()).unwrap_or(1);
    // 1. Overhead: 2000 trivial points, one thread, versus direct calls of the same kind.
    let n = 2000;
    let text = format!("name = \"overhead\"\nkind = \"sleep\"\n[sweep]\nx = {{ linspace = [0.0, 1.0, {n}] }}\n");
    let runner = run(&text, "overhead", 1);
    let direct = direct_calls(n);
    let per_point = (runner - direct) / n as f64;
    println!("overhead: {n} trivial points: runner {runner:.3} s, direct calls (baseline) {direct:.4} s");
    println!(
        "overhead: {:.1} µs per point (target < 1000 µs) — ratio runner/baseline = {:.1}",
        per_point * 1e6,
        runner / direct.max(1e-9)
    );

    // 2. Speedup: 4·cores CPU-bound points of ~50 ms each.
    let work = 4_000_000u64;
    let text = format!(
        "name = \"speedup\"\nkind = \"sleep\"\n[params]\nwork = {work}\n[sweep]\nx = {{ range = [0, {}, 1] }}\n",
        4 * cores
    );
    let serial = run(&text, "speedup1", 1);
    let parallel = run(&text, "speedupn", cores);
    let speedup = serial / parallel;
    println!(
        "speedup: {} CPU-bound points: --jobs 1 (baseline) {serial:.3} s, --jobs {cores} {parallel:.3} s",
        4 * cores
    );
    println!("speedup: {speedup:.2}× on {cores} cores = {:.2} × cores (target ≥ 0.9)", speedup / cores as f64);

    scale();
}

/// Wall time, CPU time (user + system) and peak resident memory (bytes) of `polycmc ARGS`.
// The child is reaped by `wait4` (which also gives its rusage), not by `Child::wait`.
#[allow(clippy::zombie_processes)]
fn measured(args: &[&str]) -> (f64, f64, f64) {
    let t = Instant::now();
    let child = Command::new(env!("CARGO_BIN_EXE_polycmc")).args(args).spawn().unwrap();
    let mut status = 0;
    // SAFETY: wait4 fills the status and the rusage we own, for the child we started.
    let mut usage: libc::rusage = unsafe { std::mem::zeroed() };
    let pid = unsafe { libc::wait4(child.id() as i32, &mut status, 0, &mut usage) };
    let wall = t.elapsed().as_secs_f64();
    assert!(pid > 0 && libc::WIFEXITED(status) && libc::WEXITSTATUS(status) == 0, "polycmc {args:?} failed");
    let secs = |t: libc::timeval| t.tv_sec as f64 + t.tv_usec as f64 * 1e-6;
    (wall, secs(usage.ru_utime) + secs(usage.ru_stime), usage.ru_maxrss as f64 * 1024.0)
}

/// Files (and directories) under `dir` and their bytes.
fn footprint(dir: &Path) -> (usize, u64) {
    let mut acc = (0, 0);
    for e in std::fs::read_dir(dir).unwrap().flatten() {
        let m = e.metadata().unwrap();
        if m.is_dir() {
            let (n, b) = footprint(&e.path());
            acc = (acc.0 + 1 + n, acc.1 + b);
        } else {
            acc = (acc.0 + 1, acc.1 + m.len());
        }
    }
    acc
}

fn scale() {
    let n: usize = std::env::var("POLYCMC_BENCH_POINTS").ok().and_then(|v| v.parse().ok()).unwrap_or(1_000_000);
    let dir = scratch("scale");
    let file = dir.join("experiments/scale.toml");
    std::fs::write(
        &file,
        format!("name = \"scale\"\nkind = \"sleep\"\n[sweep]\nx = {{ linspace = [0.0, 1.0, {n}] }}\n"),
    )
    .unwrap();
    let (f, out) = (file.to_str().unwrap(), dir.join("out"));
    let run = ["run", f, "--out", out.to_str().unwrap(), "--jobs", "2", "--quiet"];
    let (fresh, fresh_cpu, fresh_rss) = measured(&run);
    let (cached, cached_cpu, cached_rss) = measured(&run);
    let (load, load_cpu, load_rss) = measured(&["validate", f]);
    let (files, bytes) = footprint(&out.join("scale"));
    let direct = direct_calls(n);
    let mb = |b: f64| b / 1e6;
    println!("scale: {n} trivial points, --jobs 2; direct calls of the kind (baseline) {direct:.2} s");
    println!(
        "scale: fresh run {fresh:.1} s wall, {fresh_cpu:.1} s CPU: overhead {:.1} µs per point (target ≤ 100), ratio runner/baseline {:.1}",
        (fresh - direct) / n as f64 * 1e6,
        fresh / direct.max(1e-9)
    );
    println!("scale: peak memory {:.0} MB fresh, {:.0} MB cached (target ≤ 300 MB)", mb(fresh_rss), mb(cached_rss));
    println!("scale: cached rerun {cached:.1} s wall, {cached_cpu:.1} s CPU (target ≤ 10 s)");
    println!(
        "scale: validate alone (loading the sweep) {load:.1} s wall, {load_cpu:.1} s CPU, {:.0} MB peak",
        mb(load_rss)
    );
    println!(
        "scale: {files} files, {:.0} bytes per point on disk (targets ≤ 1000 files, ≤ 1000 bytes)",
        bytes as f64 / n as f64
    );
    let _ = std::fs::remove_dir_all(&dir);
}
