//! Graceful stop: SIGTERM/SIGINT mid-sweep stops starting points, lets running ones finish
//! within `--grace`, kills isolated children, records what finished, exits 128 + signal; a rerun
//! computes only the rest and gives the tables of an uninterrupted run.

mod common;

use std::path::Path;
use std::process::{Child, Command};
use std::time::{Duration, Instant};

use common::{polycmc, OutputText, Sandbox, BIN};

fn start(file: &Path, out: &Path, extra: &[&str]) -> Child {
    Command::new(BIN)
        .args(["run", file.to_str().unwrap(), "--out", out.to_str().unwrap(), "-q"])
        .args(extra)
        .spawn()
        .unwrap()
}

fn signal(child: &Child, sig: &str) {
    assert!(Command::new("kill").args([sig, &child.id().to_string()]).status().unwrap().success());
}

/// Waits until `.progress.json` of `dir` counts at least `n` finished points.
fn wait_for_done(dir: &Path, n: u64) {
    let deadline = Instant::now() + Duration::from_secs(30);
    loop {
        let done = std::fs::read_to_string(dir.join(".progress.json"))
            .ok()
            .and_then(|t| serde_json::from_str::<serde_json::Value>(&t).ok())
            .and_then(|v| v["done"].as_u64());
        if done.is_some_and(|d| d >= n) {
            return;
        }
        assert!(Instant::now() < deadline, "the run never reached {n} points");
        std::thread::sleep(Duration::from_millis(20));
    }
}

/// Waits for `child` at most `limit`; its exit code and the time it took.
fn wait_at_most(child: &mut Child, limit: Duration) -> (Option<i32>, Duration) {
    let start = Instant::now();
    loop {
        if let Some(s) = child.try_wait().unwrap() {
            return (s.code(), start.elapsed());
        }
        if start.elapsed() > limit {
            let _ = child.kill();
            panic!("the run did not exit within {limit:?}");
        }
        std::thread::sleep(Duration::from_millis(10));
    }
}

/// Point statuses in manifest.json, in sweep order.
fn statuses(manifest: &Path) -> Vec<String> {
    let m: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(manifest).unwrap()).unwrap();
    m["points"].as_array().unwrap().iter().map(|p| p["status"].as_str().unwrap().to_string()).collect()
}

fn count(v: &[String], s: &str) -> usize {
    v.iter().filter(|x| *x == s).count()
}

/// Processes whose command line names `needle` (isolated children of a run into that folder).
fn processes_naming(needle: &str) -> Vec<String> {
    let mut found = Vec::new();
    for e in std::fs::read_dir("/proc").unwrap().flatten() {
        if let Ok(cmd) = std::fs::read(e.path().join("cmdline")) {
            let cmd = String::from_utf8_lossy(&cmd).replace('\0', " ");
            if cmd.contains("__point") && cmd.contains(needle) {
                found.push(format!("{}: {cmd}", e.file_name().to_string_lossy()));
            }
        }
    }
    found
}

const SWEEP: &str =
    "name = \"s\"\nkind = \"sleep\"\n[params]\nmillis = 150\n[sweep]\nx = { linspace = [0.0, 1.0, 24] }\n";

#[test]
fn sigterm_mid_sweep_records_what_finished_and_a_rerun_computes_the_rest() {
    let sb = Sandbox::new("stop-term");
    let f = sb.write("experiments/s.toml", SWEEP);
    let (out, reference) = (sb.path("out"), sb.path("ref"));
    let dir = out.join("s");
    let mut run = start(&f, &out, &["-j", "2"]);
    wait_for_done(&dir, 4);
    signal(&run, "-TERM");
    // Running points (150 ms each) finish well inside the default grace; no new point starts.
    let (code, took) = wait_at_most(&mut run, Duration::from_secs(10));
    assert_eq!(code, Some(143), "128 + SIGTERM");
    assert!(took < Duration::from_secs(2), "running points finish, none starts: {took:?}");
    let first = statuses(&dir.join("manifest.json"));
    let (ok, interrupted) = (count(&first, "ok"), count(&first, "interrupted"));
    assert!(ok >= 4 && interrupted > 0 && ok + interrupted == 24, "{first:?}");
    let csv = std::fs::read_to_string(dir.join("values.csv")).unwrap();
    assert_eq!(csv.lines().count(), 1 + ok, "one row per finished point:\n{csv}");
    let points_csv = std::fs::read_to_string(dir.join("points.csv")).unwrap();
    assert_eq!(points_csv.matches(",interrupted").count(), interrupted, "{points_csv}");

    let rerun = polycmc(&["run", f.to_str().unwrap(), "--out", out.to_str().unwrap(), "-q", "-j", "2"]);
    assert!(rerun.status.success(), "{}", rerun.stderr_text());
    let second = statuses(&dir.join("manifest.json"));
    assert_eq!((count(&second, "cached"), count(&second, "ok")), (ok, interrupted), "{second:?}");
    for (a, b) in first.iter().zip(&second) {
        assert_eq!(a == "ok", b == "cached", "a point finished before the stop is reused, the rest computed");
    }
    let whole = polycmc(&["run", f.to_str().unwrap(), "--out", reference.to_str().unwrap(), "-q", "-j", "1"]);
    assert!(whole.status.success(), "{}", whole.stderr_text());
    assert_eq!(
        std::fs::read(dir.join("values.csv")).unwrap(),
        std::fs::read(reference.join("s/values.csv")).unwrap(),
        "interrupted + resumed gives the uninterrupted table byte for byte"
    );
}

const LONG: &str = "name = \"l\"\nkind = \"sleep\"\n[params]\nmillis = 30000\n[sweep]\nx = [1.0, 2.0, 3.0, 4.0]\n";

#[test]
fn isolated_children_are_killed_after_the_grace_period_and_leave_no_orphan() {
    let sb = Sandbox::new("stop-grace");
    let f = sb.write("experiments/l.toml", LONG);
    let out = sb.path("out");
    let dir = out.join("l");
    let mut run = start(&f, &out, &["-j", "2", "--isolate", "--grace", "1"]);
    let deadline = Instant::now() + Duration::from_secs(20);
    while processes_naming(out.to_str().unwrap()).len() < 2 {
        assert!(Instant::now() < deadline, "the isolated children never started");
        std::thread::sleep(Duration::from_millis(20));
    }
    signal(&run, "-TERM");
    let (code, took) = wait_at_most(&mut run, Duration::from_secs(10));
    assert_eq!(code, Some(143));
    assert!(took >= Duration::from_secs(1) && took < Duration::from_secs(4), "grace 1 s, then killed: {took:?}");
    assert_eq!(statuses(&dir.join("manifest.json")), vec!["interrupted"; 4]);
    std::thread::sleep(Duration::from_secs(2));
    assert_eq!(processes_naming(out.to_str().unwrap()), Vec::<String>::new(), "no orphan two seconds later");
}

#[test]
fn a_second_signal_stops_at_once() {
    let sb = Sandbox::new("stop-twice");
    let f = sb.write("experiments/l.toml", LONG);
    let out = sb.path("out");
    for isolate in [false, true] {
        let extra: &[&str] = if isolate { &["--isolate", "--grace", "60"] } else { &["--grace", "60"] };
        let mut run = start(&f, &out, extra);
        let deadline = Instant::now() + Duration::from_secs(20);
        while !(out.join("l/.progress.json").exists()
            && (!isolate || !processes_naming(out.to_str().unwrap()).is_empty()))
        {
            assert!(Instant::now() < deadline, "the run never started");
            std::thread::sleep(Duration::from_millis(20));
        }
        signal(&run, "-INT");
        std::thread::sleep(Duration::from_millis(300));
        assert!(run.try_wait().unwrap().is_none(), "the first signal waits for the running point (grace 60 s)");
        signal(&run, "-INT");
        let (code, took) = wait_at_most(&mut run, Duration::from_secs(5));
        assert_eq!(code, Some(130), "128 + SIGINT");
        assert!(took < Duration::from_secs(1), "{took:?}");
        std::thread::sleep(Duration::from_secs(2));
        assert_eq!(processes_naming(out.to_str().unwrap()), Vec::<String>::new(), "no orphan");
    }
}
