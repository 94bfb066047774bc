//! The point-record store: records packed into a few segment files; kill -9 at any moment, a
//! torn or corrupt tail, the one-file-per-record layout, shards + merge — each against the
//! tables of one uninterrupted run, byte for byte.

mod common;

use std::fs;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, Instant};

use common::{polycmc, segment_records, OutputText, Sandbox, BIN};

const SLOW: &str =
    "name = \"s\"\nkind = \"sleep\"\n[params]\nmillis = 40\n[sweep]\nx = { linspace = [0.0, 1.0, 40] }\n";

fn run(file: &Path, out: &Path, extra: &[&str]) -> std::process::Output {
    let mut args = vec!["run", file.to_str().unwrap(), "--out", out.to_str().unwrap(), "-q"];
    args.extend_from_slice(extra);
    let o = polycmc(&args);
    assert!(o.status.success(), "{}", o.stderr_text());
    o
}

fn statuses(dir: &Path) -> Vec<String> {
    let m: serde_json::Value = serde_json::from_str(&fs::read_to_string(dir.join("manifest.json")).unwrap()).unwrap();
    m["points"].as_array().unwrap().iter().map(|p| p["status"].as_str().unwrap().to_string()).collect()
}

fn count(v: &[String], s: &str) -> usize {
    v.iter().filter(|x| *x == s).count()
}

/// The result tables of a run directory by file name (not timings.csv, nor points.csv, whose
/// statuses say which points were cached).
fn tables(dir: &Path) -> Vec<(String, String)> {
    let mut v: Vec<(String, String)> = fs::read_dir(dir)
        .unwrap()
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|e| e == "csv"))
        .filter(|p| !p.ends_with("timings.csv") && !p.ends_with("points.csv"))
        .map(|p| (p.file_name().unwrap().to_string_lossy().into_owned(), fs::read_to_string(&p).unwrap()))
        .collect();
    v.sort();
    v
}

fn files_under(dir: &Path) -> usize {
    fs::read_dir(dir).unwrap().flatten().map(|e| if e.path().is_dir() { 1 + files_under(&e.path()) } else { 1 }).sum()
}

/// kill -9 at several moments mid-run; each rerun computes only the points without a record,
/// and the final tables are those of an uninterrupted run.
#[test]
fn kill_9_mid_run_then_resume_computes_only_the_rest() {
    let sb = Sandbox::new("store-kill");
    let f = sb.write("experiments/s.toml", SLOW);
    let (out, reference) = (sb.path("out"), sb.path("ref"));
    let cache = out.join("s/.cache");
    let mut stored = 0;
    for target in [5, 17] {
        let mut child = Command::new(BIN)
            .args(["run", f.to_str().unwrap(), "--out", out.to_str().unwrap(), "-q", "-j", "2"])
            .spawn()
            .unwrap();
        let start = Instant::now();
        while segment_records(&cache).len() < target && start.elapsed() < Duration::from_secs(30) {
            std::thread::sleep(Duration::from_millis(5));
        }
        child.kill().unwrap(); // SIGKILL
        child.wait().unwrap();
        let now = segment_records(&cache).len();
        assert!(now >= target && now < 40, "killed mid-run with {now} records");
        assert!(now >= stored, "records survive the kill");
        stored = now;
    }
    let resumed = run(&f, &out, &["-j", "2"]);
    let st = statuses(&out.join("s"));
    assert_eq!((count(&st, "cached"), count(&st, "ok")), (stored, 40 - stored), "{}", resumed.stderr_text());
    run(&f, &reference, &["-j", "1"]);
    assert_eq!(tables(&out.join("s")), tables(&reference.join("s")));
    assert_eq!(segment_records(&cache).len(), 40, "each point stored once");
}

/// Garbage appended to a segment (a frame cut short) and a record whose bytes were changed are
/// ignored with a warning naming the segment; only the changed record's point is recomputed.
#[test]
fn torn_and_corrupt_segment_records_are_ignored_with_a_warning() {
    let sb = Sandbox::new("store-torn");
    let f = sb.write("experiments/s.toml", &SLOW.replace("millis = 40", "millis = 0"));
    let out = sb.path("out");
    run(&f, &out, &[]);
    let before = tables(&out.join("s"));
    let records = segment_records(&out.join("s/.cache"));
    let (seg, _, _) = &records[0];
    let mut bytes = fs::read(seg).unwrap();
    let (_, at, payload) = &records[3];
    bytes[at + 40 + payload.len() / 2] ^= 0x20;
    bytes.extend_from_slice(b"PCR1\xff\x00\x00\x00partial");
    fs::write(seg, &bytes).unwrap();
    let again = run(&f, &out, &[]);
    let err = again.stderr_text();
    let name = seg.file_name().unwrap().to_str().unwrap();
    assert!(err.contains("checksum") && err.contains(name), "{err}");
    assert!(err.contains("cut short") && err.contains("killed"), "{err}");
    let st = statuses(&out.join("s"));
    assert_eq!((count(&st, "ok"), count(&st, "cached")), (1, 39), "{st:?}");
    let changed: serde_json::Value = serde_json::from_slice(payload).unwrap();
    let m: serde_json::Value = serde_json::from_str(&fs::read_to_string(out.join("s/manifest.json")).unwrap()).unwrap();
    let recomputed = m["points"].as_array().unwrap().iter().find(|p| p["status"] == "ok").unwrap();
    assert_eq!(recomputed["id"], changed["point_id"], "the changed record's point is the one recomputed");
    assert_eq!(tables(&out.join("s")), before);
    // The torn tail was cut off before the recomputed record was appended.
    let third = run(&f, &out, &[]);
    assert!(!third.stderr_text().contains("cut short"), "{}", third.stderr_text());
    assert_eq!(count(&statuses(&out.join("s")), "cached"), 40);
}

/// An output folder of the one-file-per-record layout (`.cache/<key>.json`, the payload of a
/// segment frame) is read: every point cached, the same tables; new records go to a segment.
#[test]
fn record_files_of_the_older_layout_are_reused() {
    let sb = Sandbox::new("store-legacy");
    let f = sb.write("experiments/s.toml", &SLOW.replace("millis = 40", "millis = 0"));
    let out = sb.path("out");
    run(&f, &out, &[]);
    let before = tables(&out.join("s"));
    let cache = out.join("s/.cache");
    for (seg, _, payload) in segment_records(&cache) {
        let v: serde_json::Value = serde_json::from_slice(&payload).unwrap();
        fs::write(cache.join(format!("{}.json", v["key"].as_str().unwrap())), &payload).unwrap();
        let _ = fs::remove_file(seg);
    }
    run(&f, &out, &["--set", "sweep.x={ linspace = [0.0, 1.0, 41] }"]);
    let st = statuses(&out.join("s"));
    assert!(count(&st, "cached") >= 2 && count(&st, "ok") > 0, "{st:?}");
    run(&f, &out, &[]);
    assert_eq!(count(&statuses(&out.join("s")), "cached"), 40);
    assert_eq!(tables(&out.join("s")), before);
    let segs: Vec<PathBuf> = fs::read_dir(&cache).unwrap().flatten().map(|e| e.path()).collect();
    assert_eq!(segs.iter().filter(|p| p.extension().is_some_and(|e| e == "seg")).count(), 1, "{segs:?}");
}

/// Shards run side by side into one directory and into separate ones; `merge` gives the tables
/// of an unsharded run byte for byte.
#[test]
fn shards_and_merge_give_the_unsharded_tables() {
    let sb = Sandbox::new("store-shards");
    let f = sb.write("experiments/s.toml", SLOW);
    let (same, reference) = (sb.path("same"), sb.path("ref"));
    run(&f, &reference, &[]);
    let shard = |i: usize, out: &Path| {
        Command::new(BIN)
            .args(["run", f.to_str().unwrap(), "--out", out.to_str().unwrap(), "-q", "--shard", &format!("{i}/3")])
            .spawn()
            .unwrap()
    };
    let mut running: Vec<_> = (0..3).map(|i| shard(i, &same)).collect();
    for c in &mut running {
        assert!(c.wait().unwrap().success());
    }
    let segs = fs::read_dir(same.join("s/.cache")).unwrap().count();
    assert!((1..=3).contains(&segs), "one segment per concurrent shard at most: {segs}");
    let merged = polycmc(&["merge", f.to_str().unwrap(), "--out", same.to_str().unwrap()]);
    assert!(merged.status.success(), "{}", merged.stderr_text());
    assert_eq!(tables(&same.join("s")), tables(&reference.join("s")));

    let dirs: Vec<PathBuf> = (0..3).map(|i| sb.path(&format!("shard{i}"))).collect();
    for (i, d) in dirs.iter().enumerate() {
        assert!(shard(i, d).wait().unwrap().success());
    }
    let target = sb.path("merged");
    let mut args =
        vec!["merge".to_string(), f.to_str().unwrap().into(), "--out".into(), target.to_str().unwrap().into()];
    for d in &dirs {
        args.extend(["--from".to_string(), d.to_str().unwrap().to_string()]);
    }
    let merged = polycmc(&args.iter().map(String::as_str).collect::<Vec<_>>());
    assert!(merged.status.success(), "{}", merged.stderr_text());
    assert_eq!(tables(&target.join("s")), tables(&reference.join("s")));
}

/// 5 000 points: one segment file of records, a handful of files in all, under 1 KB of records
/// per point.
#[test]
fn files_stay_few_for_thousands_of_points() {
    let sb = Sandbox::new("store-files");
    let f = sb
        .write("experiments/m.toml", "name = \"m\"\nkind = \"sleep\"\n[sweep]\nx = { linspace = [0.0, 1.0, 5000] }\n");
    let out = sb.path("out");
    run(&f, &out, &["-j", "2"]);
    let cache = out.join("m/.cache");
    let entries: Vec<PathBuf> = fs::read_dir(&cache).unwrap().flatten().map(|e| e.path()).collect();
    assert_eq!(entries.len(), 1, "{entries:?}");
    assert_eq!(segment_records(&cache).len(), 5000);
    let bytes = fs::metadata(&entries[0]).unwrap().len();
    assert!(bytes < 5000 * 1024, "{bytes} bytes of records");
    let files = files_under(&out.join("m"));
    assert!(files <= 10, "{files} files and directories");
    let again = run(&f, &out, &["-j", "2"]);
    assert!(again.stderr_text().is_empty(), "{}", again.stderr_text());
    assert_eq!(count(&statuses(&out.join("m")), "cached"), 5000);
}
