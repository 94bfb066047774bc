//! End-to-end test of `polycmc slurm` against a real single-node SLURM (slurmctld + slurmd on
//! localhost, started by .ci/start-slurm). The test is `#[ignore]`d so that a machine without
//! SLURM reports it as ignored in the test summary (not as passed); `.ci/run` starts SLURM and
//! runs it with `-- --ignored`, where a missing SLURM is a failure.

mod common;

use std::fs;
use std::process::Command;
use std::time::{Duration, Instant};

use common::{polycmc, OutputText, Sandbox};

fn slurm_available() -> bool {
    Command::new("sinfo").arg("-h").output().is_ok_and(|o| o.status.success() && !o.stdout.is_empty())
}

#[test]
#[ignore = "needs a running SLURM: .ci/run starts one (.ci/start-slurm) and runs this test with -- --ignored"]
fn array_job_and_dependent_merge_reproduce_the_unsharded_run() {
    assert!(slurm_available(), "SLURM (sinfo) is not available: start it with .ci/start-slurm");
    let sb = Sandbox::new("slurm");
    let text =
        "name = \"arr\"\nkind = \"sleep\"\n[params]\nwork = 1000\nfail_at = 7.0\n[sweep]\nx = { range = [0, 7, 1] }\n";
    let file = sb.write("experiments/arr.toml", &text.replace("range = [0, 7, 1]", "linspace = [0.0, 6.0, 7]"));
    let f = file.to_str().unwrap();
    let full = sb.path("full");
    assert!(polycmc(&["run", f, "--out", full.to_str().unwrap(), "-q"]).status.success());

    let out = sb.path("cluster");
    let gen = polycmc(&["slurm", f, "--array", "3", "--out", out.to_str().unwrap()]);
    assert!(gen.status.success(), "{}", gen.stderr_text());
    let submit = gen.stdout_text().trim().to_string();
    let task = fs::read_to_string(out.join("arr/slurm/task.sh")).unwrap();
    assert!(task.contains("#SBATCH --array=0-2") && task.contains("--shard \"${SLURM_ARRAY_TASK_ID}/3\""));
    // SIGTERM 25 + 5 s before the time limit reaches the runner (exec'd by the batch shell).
    assert!(task.contains("#SBATCH --signal=B:TERM@30") && task.contains("#SBATCH --requeue"), "{task}");
    assert!(task.contains("exec ") && task.contains("--grace 25"), "{task}");
    let sub = Command::new("bash").arg(&submit).output().unwrap();
    assert!(sub.status.success(), "{}", String::from_utf8_lossy(&sub.stderr));
    let ids = String::from_utf8_lossy(&sub.stdout).to_string();
    let merge_id = ids.split("merge=").nth(1).unwrap().trim().to_string();

    let start = Instant::now();
    let merged_csv = out.join("arr/values.csv");
    loop {
        let q = Command::new("squeue").args(["-h", "-j", &merge_id]).output().unwrap();
        if String::from_utf8_lossy(&q.stdout).trim().is_empty() && merged_csv.exists() {
            break;
        }
        assert!(start.elapsed() < Duration::from_secs(240), "SLURM jobs did not finish in 240 s ({ids})");
        std::thread::sleep(Duration::from_millis(500));
    }
    assert_eq!(fs::read(&merged_csv).unwrap(), fs::read(full.join("arr/values.csv")).unwrap());
    // Per-task status comes from the runner's own shard manifests.
    for i in 0..3 {
        let m: serde_json::Value =
            serde_json::from_str(&fs::read_to_string(out.join(format!("arr/manifest.shard-{i}-of-3.json"))).unwrap())
                .unwrap();
        assert_eq!(m["shard"], serde_json::json!([i, 3]));
        assert!(m["points"].as_array().unwrap().iter().all(|p| p["index"].as_u64().unwrap() % 3 == i as u64));
    }
    let log = fs::read_to_string(out.join("arr/slurm/merge.log")).unwrap_or_default();
    assert!(log.contains("merged 7 points"), "merge log: {log}");
}

/// Waits until `squeue` no longer lists job `id` (or `limit` passes).
fn wait_gone(id: &str, limit: Duration) {
    let start = Instant::now();
    loop {
        let q = Command::new("squeue").args(["-h", "-j", id]).output().unwrap();
        if String::from_utf8_lossy(&q.stdout).trim().is_empty() {
            return;
        }
        assert!(start.elapsed() < limit, "SLURM job {id} still queued after {limit:?}");
        std::thread::sleep(Duration::from_millis(300));
    }
}

#[test]
#[ignore = "needs a running SLURM: .ci/run starts one (.ci/start-slurm) and runs this test with -- --ignored"]
fn a_task_signalled_mid_sweep_then_completed_merges_to_the_uninterrupted_tables() {
    assert!(slurm_available(), "SLURM (sinfo) is not available: start it with .ci/start-slurm");
    let sb = Sandbox::new("slurm-preempt");
    let text = "name = \"pre\"\nkind = \"sleep\"\n[params]\nmillis = 400\n[sweep]\nx = { linspace = [0.0, 1.0, 30] }\n";
    let file = sb.write("experiments/pre.toml", text);
    let f = file.to_str().unwrap();
    let full = sb.path("full");
    assert!(polycmc(&["run", f, "--out", full.to_str().unwrap(), "-q"]).status.success());

    let out = sb.path("cluster");
    let gen = polycmc(&["slurm", f, "--array", "2", "--out", out.to_str().unwrap(), "--grace", "5"]);
    assert!(gen.status.success(), "{}", gen.stderr_text());
    let dir = out.join("pre/slurm");
    // The array alone first: task 0 is signalled mid-sweep, as a preemption or time limit does.
    let sub =
        Command::new("sbatch").args(["--parsable", "--chdir"]).arg(&dir).arg(dir.join("task.sh")).output().unwrap();
    assert!(sub.status.success(), "{}", String::from_utf8_lossy(&sub.stderr));
    let array = String::from_utf8_lossy(&sub.stdout).trim().to_string();
    let shard0 = out.join("pre/manifest.shard-0-of-2.json");
    let progress = out.join("pre/.progress.json");
    let start = Instant::now();
    // Both tasks (one CPU each on the two-CPU node) run at the same pace and share the progress
    // file: 3 points done by either means task 0 is mid-sweep.
    let done = || {
        let v: Option<serde_json::Value> =
            fs::read_to_string(&progress).ok().and_then(|t| serde_json::from_str(&t).ok());
        v.and_then(|v| v["done"].as_u64()).unwrap_or(0)
    };
    while done() < 3 {
        assert!(start.elapsed() < Duration::from_secs(120), "the tasks never got 3 points done");
        std::thread::sleep(Duration::from_millis(50));
    }
    let sig = Command::new("scancel").args(["--signal=TERM", "--batch", &format!("{array}_0")]).status().unwrap();
    assert!(sig.success());
    wait_gone(&array, Duration::from_secs(120));
    let m: serde_json::Value = serde_json::from_str(&fs::read_to_string(&shard0).unwrap()).unwrap();
    let statuses: Vec<&str> = m["points"].as_array().unwrap().iter().map(|p| p["status"].as_str().unwrap()).collect();
    assert!(statuses.contains(&"interrupted") && statuses.contains(&"ok"), "{statuses:?}");
    let early = polycmc(&["merge", f, "--out", out.to_str().unwrap()]);
    assert!(!early.status.success(), "merge refuses while points are missing");

    // Completing the array (a resubmission, as SLURM's requeue does) computes only the rest.
    let sub = Command::new("bash").arg(dir.join("submit.sh")).output().unwrap();
    assert!(sub.status.success(), "{}", String::from_utf8_lossy(&sub.stderr));
    let ids = String::from_utf8_lossy(&sub.stdout).to_string();
    let merge_id = ids.split("merge=").nth(1).unwrap().trim().to_string();
    wait_gone(&merge_id, Duration::from_secs(240));
    let m: serde_json::Value = serde_json::from_str(&fs::read_to_string(&shard0).unwrap()).unwrap();
    let cached = m["points"].as_array().unwrap().iter().filter(|p| p["status"] == "cached").count();
    assert_eq!(cached, statuses.iter().filter(|s| **s == "ok").count(), "the finished points are reused");
    assert_eq!(fs::read(out.join("pre/values.csv")).unwrap(), fs::read(full.join("pre/values.csv")).unwrap());
}
