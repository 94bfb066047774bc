//! Integration tests of the `polycmc` binary on real experiment files: sweep expansion,
//! overrides, strict parsing, caching and resume, failure isolation, determinism, sharding,
//! baselines, and the committed CI baselines themselves.

mod common;

use std::fs;
use std::path::Path;
use std::process::Command;
use std::time::{Duration, Instant};

use common::{polycmc, project_root, OutputText, Sandbox};

const SWEEP: &str = r#"
name = "demo"
kind = "sleep"
description = "runner test"

[params]
work = 10

[sweep]
x = [1.0, 2.0, 3.0]

[[sweep.zip]]
fail_at = [-1.0, -2.0]
millis = [0, 1]

[derived]
panic_at = "x * 100"
"#;

#[test]
fn show_expands_product_zip_and_derived_in_documented_order() {
    let sb = Sandbox::new("show");
    let file = sb.write("experiments/demo.toml", SWEEP);
    let out = polycmc(&["show", file.to_str().unwrap()]);
    assert!(out.status.success(), "{}", out.stderr_text());
    let stdout = out.stdout_text();
    let lines: Vec<&str> = stdout.lines().skip(1).collect();
    assert_eq!(lines.len(), 6, "3 values × 2 zipped pairs");
    // Last axis (the zip group) fastest: points 0 and 1 share x = 1.
    assert!(lines[0].contains("\"x\"=1.0") && lines[0].contains("\"millis\"=0"));
    assert!(lines[1].contains("\"x\"=1.0") && lines[1].contains("\"millis\"=1"));
    assert!(lines[5].contains("\"x\"=3.0") && lines[5].contains("\"panic_at\"=300.0"));
    // Ids are stable: the same point in a different sweep has the same id.
    let id_of = |l: &str| l.split_whitespace().nth(1).unwrap().to_string();
    let file2 = sb.write("experiments/demo2.toml", &SWEEP.replace("x = [1.0, 2.0, 3.0]", "x = [3.0]"));
    let out2 = polycmc(&["show", file2.to_str().unwrap()]);
    let last = out2.stdout_text().lines().nth(2).unwrap().to_string();
    assert_eq!(id_of(&last), id_of(lines[5]));
    let v = polycmc(&["validate", file.to_str().unwrap()]);
    assert!(v.stdout_text().contains("ok: 6 points"), "{}", v.stdout_text());
}

#[test]
fn overrides_replace_fixed_and_swept_values() {
    let sb = Sandbox::new("set");
    let file = sb.write("experiments/demo.toml", SWEEP);
    let f = file.to_str().unwrap();
    let bare = polycmc(&["validate", f, "--set", "x=7.5"]);
    assert!(bare.stdout_text().contains("ok: 2 points"), "a bare key fixes a swept parameter: {}", bare.stdout_text());
    let sweep = polycmc(&["show", f, "--set", "sweep.x=[4.0, 5.0, 6.0, 7.0]", "--set", "params.work=3"]);
    let text = sweep.stdout_text();
    assert_eq!(text.lines().filter(|l| !l.starts_with("# --set")).count(), 1 + 8);
    assert!(text.contains("\"work\"=3") && text.contains("\"x\"=7.0"));
    let bad = polycmc(&["validate", f, "--set", "nonsense"]);
    assert_eq!(bad.status.code(), Some(1));
    assert!(bad.stderr_text().contains("expected key=value"));
}

#[test]
fn strict_parsing_names_file_line_column_and_key() {
    let sb = Sandbox::new("strict");
    let cases = [
        ("unknown_top", "name = \"a\"\nkind = \"sleep\"\ncolour = 3\n", "3:1", "unknown field `colour`"),
        ("unknown_param", "name = \"a\"\nkind = \"sleep\"\n[params]\nx = 1.0\nwrok = 3\n", "5:1", "key `params.wrok`"),
        ("wrong_type", "name = \"a\"\nkind = \"sleep\"\n[sweep]\nx = [1.0, \"two\"]\n", "4:1", "key `sweep.x`"),
        ("empty_sweep", "name = \"a\"\nkind = \"sleep\"\n[sweep]\nx = []\n", "4:1", "empty list"),
        ("unknown_kind", "name = \"a\"\nkind = \"slep\"\n", "2:1", "unknown kind `slep`"),
        ("syntax", "name = \"a\nkind = 1\n", "1:", "invalid basic string"),
        (
            "rejected",
            "name = \"a\"\nkind = \"topology\"\n[params]\nsurface = \"klein\"\n",
            "4:1",
            "unknown variant `klein`, expected one of `square`",
        ),
        (
            "zip_lengths",
            "name = \"a\"\nkind = \"sleep\"\n[[sweep.zip]]\nx = [1.0]\nwork = [1, 2]\n",
            "5:1",
            "equal lengths",
        ),
        ("bad_derived", "name = \"a\"\nkind = \"sleep\"\n[derived]\nx = \"y + 1\"\n", "4:1", "unknown name `y`"),
    ];
    for (name, text, at, msg) in cases {
        let file = sb.write(&format!("experiments/{name}.toml"), text);
        let out = polycmc(&["run", file.to_str().unwrap(), "--out", sb.path("out").to_str().unwrap()]);
        let err = out.stderr_text();
        assert_eq!(out.status.code(), Some(1), "{name}: {err}");
        assert!(err.contains(&format!("{name}.toml:{at}")), "{name}: position missing in: {err}");
        assert!(err.contains(msg), "{name}: `{msg}` missing in: {err}");
        assert!(!sb.path("out").join("a").exists(), "{name}: nothing may be written before validation passes");
    }
}

#[test]
fn cache_hits_force_and_resume_after_kill() {
    let sb = Sandbox::new("cache");
    let text =
        "name = \"slow\"\nkind = \"sleep\"\n[params]\nmillis = 150\n[sweep]\nx = { linspace = [0.0, 1.0, 12] }\n";
    let file = sb.write("experiments/slow.toml", text);
    let (f, out) = (file.to_str().unwrap().to_string(), sb.path("out").to_str().unwrap().to_string());
    // Kill a one-thread run part-way: finished points survive.
    let mut child = Command::new(common::BIN).args(["run", &f, "--out", &out, "--jobs", "1", "-q"]).spawn().unwrap();
    let start = Instant::now();
    let cache = sb.path("out/slow/.cache");
    while common::segment_records(&cache).len() < 3 && start.elapsed() < Duration::from_secs(20) {
        std::thread::sleep(Duration::from_millis(20));
    }
    child.kill().unwrap();
    child.wait().unwrap();
    let finished = common::segment_records(&cache).len();
    assert!((3..12).contains(&finished), "killed mid-run: {finished} records");
    assert!(
        fs::read_dir(&cache).unwrap().all(|e| e.unwrap().file_name().to_string_lossy().ends_with(".seg")),
        "the records are in segment files"
    );
    let resumed = polycmc(&["run", &f, "--out", &out, "--jobs", "2", "-q"]);
    assert!(resumed.status.success());
    let m = manifest(&sb.path("out/slow/manifest.json"));
    let cached = m["points"].as_array().unwrap().iter().filter(|p| p["status"] == "cached").count();
    assert!(cached >= finished, "resume reused {cached} of {finished} finished points");
    let resumed_csv = read_text(sb.path("out/slow/values.csv")).unwrap();
    let fresh = polycmc(&["run", &f, "--out", sb.path("fresh").to_str().unwrap(), "-q"]);
    assert!(fresh.status.success());
    assert_eq!(
        resumed_csv,
        read_text(sb.path("fresh/slow/values.csv")).unwrap(),
        "resumed and fresh runs give identical CSV"
    );
    // Everything cached now; --force recomputes everything.
    polycmc(&["run", &f, "--out", &out, "-q"]);
    let m = manifest(&sb.path("out/slow/manifest.json"));
    assert!(m["points"].as_array().unwrap().iter().all(|p| p["status"] == "cached"));
    polycmc(&["run", &f, "--out", &out, "-q", "--force", "--set", "millis=0"]);
    let m = manifest(&sb.path("out/slow/manifest.json"));
    assert!(m["points"].as_array().unwrap().iter().all(|p| p["status"] == "ok"));
    assert_eq!(m["threads"].as_u64().unwrap() as usize, std::thread::available_parallelism().unwrap().get());
    assert!(m["git_commit"].is_string() && m["rustc_version"].as_str().unwrap().starts_with("rustc"));
}

#[test]
fn failing_and_panicking_points_are_isolated() {
    let sb = Sandbox::new("fail");
    let text =
        "name = \"f\"\nkind = \"sleep\"\n[params]\nfail_at = 2.0\npanic_at = 3.0\n[sweep]\nx = [1.0, 2.0, 3.0, 4.0]\n";
    let file = sb.write("experiments/f.toml", text);
    let out = polycmc(&["run", file.to_str().unwrap(), "--out", sb.path("out").to_str().unwrap(), "-q"]);
    assert_eq!(out.status.code(), Some(2), "exit status 2 when points fail");
    let err = out.stderr_text();
    assert!(
        err.contains("failing on purpose at x = 2") && err.contains("panic: panicking on purpose at x = 3"),
        "{err}"
    );
    let csv = fs::read_to_string(sb.path("out/f/values.csv")).unwrap();
    let xs: Vec<&str> = csv.lines().skip(1).map(|l| l.split(',').nth(1).unwrap()).collect();
    assert_eq!(xs, ["1.0", "4.0"], "the other points still finish");
    let m = manifest(&sb.path("out/f/manifest.json"));
    let st: Vec<&str> = m["points"].as_array().unwrap().iter().map(|p| p["status"].as_str().unwrap()).collect();
    assert_eq!(st, ["ok", "failed", "failed", "ok"]);
}

#[test]
fn obj_errors_name_the_offending_element() {
    let sb = Sandbox::new("obj");
    let data = project_root().join("experiments/data");
    let directory = sb.path("a_directory.obj");
    std::fs::create_dir_all(&directory).unwrap();
    // Exit 2: the point fails (the file is read when the point runs); exit 1: rejected when the
    // file is loaded, before any point (the extension names no mesh format).
    for (path, code, msg) in [
        (data.join("bad_nonmanifold.obj"), 2, "non-manifold edge (0, 1): it belongs to 3 faces"),
        (data.join("bad_quad.obj"), 2, "face 0 has 4 corners"),
        (data.join("missing.obj"), 2, "missing.obj`: No such file or directory"),
        (directory, 2, "is not a regular file"),
        (data.join("."), 1, "unknown mesh format (expected a .obj or .ply file)"),
    ] {
        let text = format!(
            "name = \"o\"\nkind = \"topology\"\n[params]\nsurface = \"obj\"\npath = {:?}\n",
            path.to_str().unwrap()
        );
        let file = sb.write("experiments/o.toml", &text);
        let out = polycmc(&["run", file.to_str().unwrap(), "--out", sb.path("out").to_str().unwrap(), "-q"]);
        assert_eq!(out.status.code(), Some(code), "{path:?}: {}", out.stderr_text());
        assert!(out.stderr_text().contains(msg), "{path:?}: {}", out.stderr_text());
    }
}

/// Every table (timings aside) is byte-identical for 1, 2 and 3 threads — also for the spectrum
/// kinds, whose solvers split their passes into halves and whose smooth references call faer
/// (which once followed the pool's size).
#[test]
fn csv_is_identical_for_any_thread_count() {
    let sb = Sandbox::new("jobs");
    for (file, name) in [
        ("topology", "ci_topology"),
        ("catenoid_spectrum", "ci_catenoid_spectrum"),
        ("catenoid_certified", "ci_catenoid_certified"),
    ] {
        let path = project_root().join(format!("experiments/ci/{file}.toml"));
        let mut runs = Vec::new();
        for jobs in ["1", "2", "3"] {
            let out = sb.path(&format!("{file}-{jobs}"));
            let r = polycmc(&["run", path.to_str().unwrap(), "--out", out.to_str().unwrap(), "--jobs", jobs, "-q"]);
            assert!(r.status.success(), "{}", r.stderr_text());
            runs.push(tables_except_timings(&out.join(name)));
        }
        assert!(runs[0].len() >= 2, "{file}: {:?}", runs[0].keys());
        assert!(runs.windows(2).all(|w| w[0] == w[1]), "{file}: tables differ between thread counts");
    }
}

/// Every CSV of an output directory but `timings.csv`, by file name.
fn tables_except_timings(dir: &std::path::Path) -> std::collections::BTreeMap<String, String> {
    std::fs::read_dir(dir)
        .unwrap()
        .filter_map(|e| {
            let path = e.ok()?.path();
            let name = path.file_name()?.to_str()?.to_string();
            (name.ends_with(".csv") && name != "timings.csv").then(|| (name, read_text(&path).unwrap()))
        })
        .collect()
}

#[test]
fn shards_merge_into_the_unsharded_tables() {
    let sb = Sandbox::new("shard");
    let file = project_root().join("experiments/ci/topology.toml");
    let f = file.to_str().unwrap();
    let full = sb.path("full");
    assert!(polycmc(&["run", f, "--out", full.to_str().unwrap(), "-q"]).status.success());
    let mut froms = Vec::new();
    for i in 0..3 {
        let dir = sb.path(&format!("shard{i}"));
        let r = polycmc(&["run", f, "--out", dir.to_str().unwrap(), "--shard", &format!("{i}/3"), "-q"]);
        assert!(r.status.success(), "{}", r.stderr_text());
        assert!(!dir.join("ci_topology/topology.csv").exists(), "a shard writes no partial table");
        froms.extend(["--from".to_string(), dir.to_str().unwrap().to_string()]);
    }
    let merged = sb.path("merged");
    let incomplete =
        polycmc(&["merge", f, "--out", merged.to_str().unwrap(), "--from", sb.path("shard0").to_str().unwrap()]);
    assert_eq!(incomplete.status.code(), Some(1));
    assert!(incomplete.stderr_text().contains("have no result"));
    let mut args = vec!["merge", f, "--out", merged.to_str().unwrap()];
    args.extend(froms.iter().map(String::as_str));
    let r = polycmc(&args);
    assert!(r.status.success(), "{}", r.stderr_text());
    assert_eq!(
        read_text(full.join("ci_topology/topology.csv")).unwrap(),
        read_text(merged.join("ci_topology/topology.csv")).unwrap()
    );
    // points.csv and manifest.json as after an unsharded run (status `cached`: loaded, not computed).
    let points = |dir: &std::path::Path| read_text(dir.join("ci_topology/points.csv")).unwrap();
    let (full_points, merged_points) = (points(&full), points(&merged));
    assert_eq!(full_points.replace(",ok,", ",cached,"), merged_points);
    assert_eq!(merged_points.lines().count(), full_points.lines().count());
    let manifest: serde_json::Value =
        serde_json::from_str(&read_text(merged.join("ci_topology/manifest.json")).unwrap()).unwrap();
    assert_eq!(manifest["points"].as_array().unwrap().len(), full_points.lines().count() - 1);
    let report = polycmc(&["report", f, "--out", merged.to_str().unwrap()]);
    assert!(report.status.success(), "{}", report.stderr_text());
    let html = read_text(merged.join("ci_topology/index.html")).unwrap();
    let folder = merged_points.lines().nth(1).unwrap().split(',').nth(2).unwrap();
    assert!(html.contains(folder), "the report after a merge lists the points' folders");
    let bad = polycmc(&["run", f, "--shard", "3/3"]);
    assert_eq!(bad.status.code(), Some(1));
}

#[test]
fn bless_then_check_round_trip_and_readable_diffs() {
    let sb = Sandbox::new("bless");
    let text = "name = \"b\"\nkind = \"sleep\"\n[sweep]\nx = [0.5, 1.5]\n[checks]\ncolumns.x2 = { abs = 1e-6 }\n";
    let file = sb.write("experiments/b.toml", text);
    let f = file.to_str().unwrap();
    let base = sb.path("results/baselines");
    let missing = polycmc(&["check", f, "-q"]);
    assert_eq!(missing.status.code(), Some(3));
    assert!(missing.stderr_text().contains("no baseline"));
    assert!(!base.join("b").exists(), "check never writes baselines");
    assert!(polycmc(&["bless", f, "-q"]).status.success());
    let ok = polycmc(&["check", f, "-q"]);
    assert!(ok.status.success(), "{}", ok.stderr_text());
    let csv = base.join("b/values.csv");
    let original = fs::read_to_string(&csv).unwrap();
    fs::write(&csv, original.replace("0.25", "0.2500000001")).unwrap();
    assert!(polycmc(&["check", f, "-q"]).status.success(), "within the declared abs tolerance 1e-6");
    fs::write(&csv, original.replace("0.25", "0.26")).unwrap();
    let bad = polycmc(&["check", f, "-q"]);
    assert_eq!(bad.status.code(), Some(3));
    assert!(bad.stderr_text().contains("row 0, column `x2`: 0.25 vs baseline 0.26"), "{}", bad.stderr_text());
    fs::write(&csv, original.replace("point,", "index,")).unwrap();
    assert!(polycmc(&["check", f, "-q"]).stderr_text().contains("column `point` is new"));
}

#[test]
fn expectations_fail_the_run_with_the_reference() {
    let sb = Sandbox::new("expect");
    let text = "name = \"e\"\nkind = \"sleep\"\n[params]\nx = 3.0\n[[expect]]\ntable = \"values\"\ncolumn = \"x2\"\nvalue = 9.5\nabs = 0.1\nreason = \"made up\"\n";
    let file = sb.write("experiments/e.toml", text);
    let out = polycmc(&["run", file.to_str().unwrap(), "-q"]);
    assert_eq!(out.status.code(), Some(3));
    assert!(out.stderr_text().contains("values.x2: 9.0 vs reference 9.5"), "{}", out.stderr_text());
}

#[test]
fn list_documents_every_kind_from_its_parameter_struct() {
    let out = polycmc(&["list"]);
    let text = out.stdout_text();
    assert!(text.contains("topology") && text.contains("resolution") && text.contains("integer ≥ 0"));
    assert!(text.contains("Random perturbation amplitude"), "field docs come from the params! struct");
}

/// The CI guard: every CI experiment reproduces its committed baseline and its references.
#[test]
fn committed_ci_baselines_hold() {
    let sb = Sandbox::new("ci");
    let file = project_root().join("experiments/ci/all.toml");
    let out = polycmc(&["check", file.to_str().unwrap(), "--out", sb.path("out").to_str().unwrap(), "-q"]);
    assert!(out.status.success(), "stdout:\n{}\nstderr:\n{}", out.stdout_text(), out.stderr_text());
}

/// Every `experiments/ci/*.toml` is reachable from `all.toml`, and every thesis experiment
/// file validates.
#[test]
fn experiment_files_are_complete_and_valid() {
    let root = project_root();
    let all = fs::read_to_string(root.join("experiments/ci/all.toml")).unwrap();
    for e in fs::read_dir(root.join("experiments/ci")).unwrap() {
        let name = e.unwrap().file_name().to_string_lossy().into_owned();
        if name.ends_with(".toml") && name != "all.toml" {
            assert!(all.contains(&format!("\"{name}\"")), "experiments/ci/{name} is not in ci/all.toml");
        }
    }
    let v = polycmc(&["validate", root.join("experiments/thesis.toml").to_str().unwrap()]);
    assert!(v.status.success(), "{}", v.stderr_text());
}

fn manifest(path: &Path) -> serde_json::Value {
    serde_json::from_str(&fs::read_to_string(path).unwrap()).unwrap()
}

fn read_text(path: impl AsRef<Path>) -> std::io::Result<String> {
    fs::read_to_string(path)
}
