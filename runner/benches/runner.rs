//! Runner benchmark (`cargo bench -p polycmc --bench runner`):
//! 1. per-point overhead of the runner with a trivial kind, against the baseline "the same kind
//!    called directly in a loop" (target: < 1 ms per point);
//! 2. parallel speedup of a CPU-bound kind on all cores against `--jobs 1` (target ≥ 0.9 × cores).

use std::path::PathBuf;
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

fn main() {
    let cores = std::thread::available_parallelism().map(|n| n.get()).unwrap_or(1);
    // 1. Overhead: 2000 trivial points, one thread, versus direct calls of the same kind.
    let n = 2000;
    let text = format!("name = \"overhead\"\nkind = \"sleep\"\n[sweep]\nx = {{ linspace = [0.0, 1.0, {n}] }}\n");
    let runner = run(&text, "overhead", 1);
    let kind = polycmc_kinds::catalogue().find("sleep").unwrap();
    let t = Instant::now();
    for i in 0..n {
        let mut p = toml::Table::new();
        p.insert("x".into(), toml::Value::Float(i as f64 / n as f64));
        let c = kind.canonicalize(&p).unwrap();
        let ctx = polycmc_engine::kind::PointContext { index: i, ..Default::default() };
        std::hint::black_box(kind.run(&c, &ctx).unwrap());
    }
    let direct = t.elapsed().as_secs_f64();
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
}
