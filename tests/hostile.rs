//! Hostile input, faults and concurrency, and the rules of `--set` overrides and `[derived]`
//! values, through the release binary.

mod common;

use std::fs;
use std::process::Command;
use std::time::{Duration, Instant};

use common::{polycmc, OutputText, Sandbox};

const ZIPPED: &str = r#"
name = "demo"
kind = "sleep"

[params]
work = 10

[sweep]
x = [1.0, 2.0, 3.0]

[[sweep.zip]]
fail_at = [-1.0, -2.0]
millis = [0, 1]
"#;

fn lines_of(out: &std::process::Output) -> Vec<String> {
    out.stdout_text().lines().filter(|l| !l.starts_with('#')).map(String::from).collect()
}

#[test]
fn integer_range_across_the_whole_i64_line_has_exactly_four_points() {
    let sb = Sandbox::new("hostile-range");
    let f = sb.write(
        "experiments/r.toml",
        "name = \"r\"\nkind = \"sleep\"\n[sweep]\nx = { range = [-9223372036854775808, 9223372036854775807, 4611686018427387904] }\n",
    );
    let out = polycmc(&["show", f.to_str().unwrap()]);
    assert!(out.status.success(), "{}", out.stderr_text());
    // ⌈(2⁶⁴ − 1) / 2⁶²⌉ = 4 values: −2⁶³, −2⁶², 0, 2⁶² (as f64 for the float parameter x).
    let lines = lines_of(&out);
    assert_eq!(lines.len(), 4, "{lines:?}");
    assert!(lines[0].contains("\"x\"=-9.223372036854776e18") && lines[3].contains("\"x\"=4.611686018427388e18"));
}

#[test]
fn huge_sweeps_are_counted_not_expanded() {
    let sb = Sandbox::new("hostile-count");
    let f = sb.write(
        "experiments/big.toml",
        "name = \"big\"\nkind = \"sleep\"\n[sweep]\nx = { linspace = [0.0, 1.0, 1000000] }\nwork = { range = [0, 1000000, 1] }\n",
    );
    let start = Instant::now();
    let out = polycmc(&["validate", f.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(1));
    let err = out.stderr_text();
    assert!(err.contains("1000000000000 points") && err.contains("limit is 1000000"), "{err}");
    assert!(err.contains("big.toml:3:2: key `sweep`"), "the error has a position: {err}");
    // Counting 10¹² points from two axes is instant; expanding them was not.
    assert!(start.elapsed() < Duration::from_secs(5), "{:?}", start.elapsed());
    // A typo at the first point of a 10⁶-point sweep is reported without building the others.
    let typo = sb.write(
        "experiments/typo.toml",
        "name = \"typo\"\nkind = \"sleep\"\n[params]\nwrok = 1\n[sweep]\nx = { linspace = [0.0, 1.0, 1000000] }\n",
    );
    let start = Instant::now();
    let out = polycmc(&["validate", typo.to_str().unwrap()]);
    assert!(out.stderr_text().contains("typo.toml:4:1: key `params.wrok`"), "{}", out.stderr_text());
    assert!(start.elapsed() < Duration::from_secs(2), "{:?}", start.elapsed());
}

#[test]
fn deeply_nested_derived_expression_is_an_error_not_a_stack_overflow() {
    let sb = Sandbox::new("hostile-nest");
    for expr in ["(".repeat(50_000) + "x" + &")".repeat(50_000), "-".repeat(50_000) + "x"] {
        let f = sb.write(
            "experiments/n.toml",
            &format!("name = \"n\"\nkind = \"sleep\"\n[derived]\npanic_at = \"{expr}\"\n"),
        );
        let out = polycmc(&["validate", f.to_str().unwrap()]);
        assert_eq!(out.status.code(), Some(1), "{}", out.stderr_text());
        assert!(out.stderr_text().contains("n.toml:4:1: key `derived.panic_at`: expression nested more than 200"));
    }
}

#[test]
fn flat_shaded_obj_keeps_its_vertices_and_short_faces_are_errors() {
    let sb = Sandbox::new("hostile-obj");
    let mut obj = String::from("v 1 0 0\nv -1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nv 0 0 -1\n");
    let faces = [[1, 3, 5], [3, 2, 5], [2, 4, 5], [4, 1, 5], [3, 1, 6], [2, 3, 6], [4, 2, 6], [1, 4, 6]];
    for (i, f) in faces.iter().enumerate() {
        obj.push_str(&format!("vn 0 0 1\nf {}//{i1} {}//{i1} {}//{i1}\n", f[0], f[1], f[2], i1 = i + 1));
    }
    sb.write("experiments/flat.obj", &obj);
    sb.write("experiments/short.obj", &format!("{obj}f 1 4\n"));
    let f = sb.write(
        "experiments/t.toml",
        "name = \"t\"\nkind = \"topology\"\n[params]\nsurface = \"obj\"\n[sweep]\npath = [\"flat.obj\", \"short.obj\"]\n",
    );
    let out_dir = sb.path("out");
    let out = polycmc(&["run", f.to_str().unwrap(), "--out", out_dir.to_str().unwrap(), "-q"]);
    assert_eq!(out.status.code(), Some(2), "the short-face point fails alone: {}", out.stderr_text());
    assert!(out.stderr_text().contains("face 8 has 2 corner(s)"), "{}", out.stderr_text());
    let csv = fs::read_to_string(out_dir.join("t/topology.csv")).unwrap();
    let (header, row) = (csv.lines().next().unwrap(), csv.lines().nth(1).unwrap());
    let cell = |name: &str| {
        let i = header.split(',').position(|c| c == name).unwrap();
        row.split(',').nth(i).unwrap().to_string()
    };
    // Octahedron: v = 6, e = 12, f = 8, χ = 2 (sphere), whatever normals the corners carry.
    assert_eq!([cell("v"), cell("e"), cell("f"), cell("chi")], ["6", "12", "8", "2"], "{csv}");
}

#[test]
fn cube_resolution_that_overflows_is_rejected() {
    let sb = Sandbox::new("hostile-cube");
    let f = sb.write(
        "experiments/c.toml",
        "name = \"c\"\nkind = \"topology\"\n[params]\nsurface = \"cube\"\nresolution = 4294967296\n",
    );
    let out = polycmc(&["run", f.to_str().unwrap(), "--out", sb.path("out").to_str().unwrap(), "-q"]);
    // Rejected by validation before any work (the named-surface registry bounds the resolution),
    // where it once gave v = e = f = 0 with exit 0.
    assert_eq!(out.status.code(), Some(1), "{}", out.stderr_text());
    let err = out.stderr_text();
    assert!(err.contains("c.toml:5:1: key `params.resolution`: must be in 1..="), "{err}");
}

#[test]
fn a_second_run_on_the_same_output_is_refused_with_the_holder() {
    let sb = Sandbox::new("hostile-lock");
    let f = sb.write("experiments/l.toml", "name = \"l\"\nkind = \"sleep\"\n[params]\nmillis = 1500\n");
    let out = sb.path("out");
    let args = ["run", f.to_str().unwrap(), "--out", out.to_str().unwrap(), "-q"];
    let mut first = Command::new(common::BIN).args(args).spawn().unwrap();
    let lock = out.join("l/.lock");
    let deadline = Instant::now() + Duration::from_secs(10);
    while !fs::read_to_string(&lock).is_ok_and(|s| s.contains("pid")) {
        assert!(Instant::now() < deadline, "first run never took the lock");
        std::thread::sleep(Duration::from_millis(20));
    }
    let second = polycmc(&args);
    assert_eq!(second.status.code(), Some(1));
    let err = second.stderr_text();
    assert!(err.contains("in use by another polycmc run") && err.contains(&format!("pid {}", first.id())), "{err}");
    assert!(first.wait().unwrap().success());
    // The lock dies with its holder: a lock file left behind (here by the finished run, as by a
    // killed one) does not block the next run, which finds the point cached.
    assert!(lock.exists());
    let third = polycmc(&args);
    assert!(third.status.success(), "{}", third.stderr_text());
}

#[test]
fn unusable_output_directories_fail_before_the_first_point() {
    let sb = Sandbox::new("hostile-out");
    let f = sb.write("experiments/u.toml", "name = \"u\"\nkind = \"sleep\"\n[sweep]\nx = [1.0, 2.0, 3.0]\n");
    let file = sb.write("a_file", "");
    let out = polycmc(&["run", f.to_str().unwrap(), "--out", file.to_str().unwrap(), "-q"]);
    assert_eq!(out.status.code(), Some(1));
    assert!(out.stderr_text().contains("cannot create the output directory"), "{}", out.stderr_text());
    assert!(!out.stderr_text().contains("writing results"), "reported before any point: {}", out.stderr_text());
    let out_dir = sb.path("out");
    sb.write("out/u/.cache", "not a directory");
    let out = polycmc(&["run", f.to_str().unwrap(), "--out", out_dir.to_str().unwrap(), "-q"]);
    assert_eq!(out.status.code(), Some(1));
    assert!(out.stderr_text().contains(".cache: exists but is not a directory"), "{}", out.stderr_text());
}

#[test]
fn temporary_files_of_a_failed_run_are_removed_at_the_next_start() {
    let sb = Sandbox::new("hostile-tmp");
    let f = sb.write("experiments/p.toml", "name = \"p\"\nkind = \"sleep\"\n");
    let left = [
        sb.write("out/p/.values.csv.4242.0.tmp", "partial"),
        sb.write("out/p/.cache/.abc.json.4242.1.tmp", "{"),
        sb.write("out/p/plots/.x.png.4242.2.tmp", "\u{89}PNG partial"),
    ];
    let out = polycmc(&["run", f.to_str().unwrap(), "--out", sb.path("out").to_str().unwrap(), "-q"]);
    assert!(out.status.success(), "{}", out.stderr_text());
    for l in &left {
        assert!(!l.exists(), "{} survived", l.display());
    }
    assert!(sb.path("out/p/values.csv").is_file());
}

#[test]
fn timings_leave_the_tables_so_csv_is_identical_across_runs_and_threads() {
    let sb = Sandbox::new("hostile-timings");
    let f = sb.write(
        "experiments/s.toml",
        "name = \"s\"\nkind = \"square_spectrum\"\n[params]\nx0 = 3.141592653589793\ny0 = 3.141592653589793\nmodes = 3\n[sweep]\nn = [4, 6, 8]\n",
    );
    let run = |jobs: &str, out: &str| {
        let o = polycmc(&["run", f.to_str().unwrap(), "--out", sb.path(out).to_str().unwrap(), "-q", "--jobs", jobs]);
        assert!(o.status.success(), "{}", o.stderr_text());
        sb.path(out).join("s")
    };
    let (a, b) = (run("1", "a"), run("2", "b"));
    let timings = fs::read_to_string(a.join("timings.csv")).unwrap();
    assert!(timings.starts_with("table,point,seconds\n") && timings.lines().count() > 3, "{timings}");
    for entry in fs::read_dir(&a).unwrap().flatten() {
        let name = entry.file_name().to_string_lossy().into_owned();
        if name.ends_with(".csv") && name != "timings.csv" {
            let text = fs::read_to_string(entry.path()).unwrap();
            assert!(!text.lines().next().unwrap().split(',').any(|c| c == "seconds"), "{name}: {text}");
            assert_eq!(text, fs::read_to_string(b.join(&name)).unwrap(), "{name} differs between --jobs 1 and 2");
        }
    }
}

#[test]
fn slurm_scripts_refuse_control_characters_and_malformed_sbatch_values() {
    let sb = Sandbox::new("hostile-slurm");
    let f = sb.write("experiments/a.toml", "name = \"a\"\nkind = \"sleep\"\n[sweep]\nx = [1.0, 2.0]\n");
    let fs_ = f.to_str().unwrap();
    let evil_out = sb.path("out\ntouch /tmp/pwned");
    let cases: [(&[&str], &str); 5] = [
        (&["--out", evil_out.to_str().unwrap()], "--out"),
        (&["--partition", "debug\ntouch /tmp/pwned"], "--partition"),
        (&["--partition", "debug --wrap=x"], "--partition"),
        (&["--time", "1:00:00\ntouch /tmp/pwned"], "--time"),
        (&["--time", "1 hour"], "--time"),
    ];
    for (extra, what) in cases {
        let mut args = vec!["slurm", fs_, "--array", "2"];
        args.extend_from_slice(extra);
        let out = polycmc(&args);
        assert_eq!(out.status.code(), Some(1), "{extra:?}: {}", out.stdout_text());
        assert!(out.stderr_text().contains(what), "{extra:?}: {}", out.stderr_text());
    }
    assert!(!sb.path("out\ntouch /tmp/pwned/a/slurm/task.sh").exists());
    // A project directory whose name holds a newline (no flag involved).
    let g = sb.write("evil\nproject/experiments/a.toml", "name = \"a\"\nkind = \"sleep\"\n");
    let out = polycmc(&["slurm", g.to_str().unwrap(), "--array", "2"]);
    assert_eq!(out.status.code(), Some(1));
    assert!(out.stderr_text().contains("control character"), "{}", out.stderr_text());
    // Legal but awkward values give scripts that bash parses, one statement per line as written.
    let odd = sb.path("out dir $(x) 'q`");
    let out = polycmc(&[
        "slurm",
        fs_,
        "--array",
        "2",
        "--out",
        odd.to_str().unwrap(),
        "--partition",
        "a,b-1",
        "--time",
        "2-12:30",
    ]);
    assert!(out.status.success(), "{}", out.stderr_text());
    for s in ["task.sh", "merge.sh", "submit.sh"] {
        let path = odd.join("a/slurm").join(s);
        let check = Command::new("bash").arg("-n").arg(&path).output().unwrap();
        assert!(check.status.success(), "{s}: {}", String::from_utf8_lossy(&check.stderr));
        let text = fs::read_to_string(&path).unwrap();
        assert_eq!(text.lines().filter(|l| l.starts_with("exec ")).count(), usize::from(s != "submit.sh"), "{text}");
    }
}

#[test]
fn every_rejection_names_file_position_and_key() {
    let sb = Sandbox::new("hostile-errors");
    let cases = [
        // A type error inside a table: the key, not only the position.
        (
            "type",
            "name = \"a\"\nkind = \"sleep\"\n[[plots]]\nname = \"p\"\ntable = \"values\"\nx = 7\ny = \"x\"\n",
            "type.toml:6:5: key `plots[0].x`",
        ),
        // A parameter inside [[sweep.points]] is reported where it is written.
        (
            "points",
            "name = \"a\"\nkind = \"sleep\"\n[[sweep.points]]\nx = 1.0\n[[sweep.points]]\nx = 2.0\nwork = -3\n",
            "points.toml:7:1: key `sweep.points[1].work`",
        ),
        // A required key the file omits is reported at its table or at `kind`.
        ("nokind", "name = \"a\"\n[params]\nx = 1.0\n", "nokind.toml:1:1: key `kind`"),
        (
            "include",
            "include = [\"ok.toml\", \"missing.toml\"]\n",
            "include.toml:1:23: key `include[1]`: cannot read included file",
        ),
        ("cycle", "include = [\"cycle.toml\"]\n", "cycle.toml:1:12: key `include[0]`: include cycle"),
    ];
    sb.write("experiments/ok.toml", "name = \"ok\"\nkind = \"sleep\"\n");
    for (name, text, expected) in cases {
        let f = sb.write(&format!("experiments/{name}.toml"), text);
        let out = polycmc(&["validate", f.to_str().unwrap()]);
        assert_eq!(out.status.code(), Some(1), "{name}");
        assert!(out.stderr_text().contains(expected), "{name}: {}", out.stderr_text());
    }
    let f = sb.path("experiments/utf8.toml");
    fs::write(&f, b"name = \"a\"\nkind = \"sleep\"\n# caf\xe9\n").unwrap();
    let out = polycmc(&["validate", f.to_str().unwrap()]);
    assert!(out.stderr_text().contains("utf8.toml:3:6: invalid UTF-8 (byte 0xe9)"), "{}", out.stderr_text());
}

#[test]
fn overrides_fix_or_replace_zipped_keys_and_point_sets() {
    let sb = Sandbox::new("hostile-zip");
    let f = sb.write("experiments/demo.toml", ZIPPED);
    let f = f.to_str().unwrap();
    let show = |sets: &[&str]| {
        let mut args = vec!["show", f];
        for s in sets {
            args.extend(["--set", s]);
        }
        polycmc(&args)
    };
    // Fixing one key of a zip group: the group's other key still varies (3 × 2 points).
    let fixed = show(&["millis=7"]);
    assert!(fixed.status.success(), "{}", fixed.stderr_text());
    let lines = lines_of(&fixed);
    assert_eq!(lines.len(), 6);
    assert!(lines.iter().all(|l| l.contains("\"millis\"=7")) && lines[1].contains("\"fail_at\"=-2.0"));
    // Replacing a zipped column with as many values.
    let col = lines_of(&show(&["sweep.millis=[5, 6]"]));
    assert!(col[0].contains("\"millis\"=5") && col[1].contains("\"millis\"=6"), "{col:?}");
    // A different length: the error names the argument and shows the working syntax.
    let bad = show(&["sweep.millis=[1, 2, 3]"]);
    assert_eq!(bad.status.code(), Some(1));
    let err = bad.stderr_text();
    assert!(
        err.contains("--set `sweep.millis=[1, 2, 3]`")
            && err.contains("--set 'sweep.zip[0]={ fail_at = […], millis = […] }'"),
        "{err}"
    );
    assert!(err.contains("demo.toml: key `sweep.millis`: --set"), "no file position for an override's error: {err}");
    // Replacing the whole group.
    let group = show(&["sweep.zip[0]={ fail_at = [-5.0], millis = [2] }"]);
    assert_eq!(lines_of(&group).len(), 3, "{}", group.stderr_text());
    // A bad value names its --set argument.
    let typed = show(&["millis=\"slow\""]);
    assert!(typed.stderr_text().contains("--set `millis=\"slow\"`"), "{}", typed.stderr_text());
    // [[sweep.points]]: fix a key everywhere, change one set, or be told how.
    let pts = sb.write(
        "experiments/pts.toml",
        "name = \"pts\"\nkind = \"sleep\"\n[[sweep.points]]\nx = 1.0\nwork = 1\n[[sweep.points]]\nx = 2.0\nwork = 2\n",
    );
    let p = pts.to_str().unwrap();
    let one = polycmc(&["show", p, "--set", "sweep.points[1].work=9"]);
    assert!(lines_of(&one)[1].contains("\"work\"=9"), "{}", one.stderr_text());
    let all = polycmc(&["show", p, "--set", "work=4"]);
    assert!(lines_of(&all).iter().all(|l| l.contains("\"work\"=4")), "{}", all.stderr_text());
    let how = polycmc(&["show", p, "--set", "sweep.work=[1, 2]"]);
    assert!(how.stderr_text().contains("--set 'sweep.points[0].work=…'"), "{}", how.stderr_text());
}

#[test]
fn derived_columns_need_not_be_kind_parameters() {
    let sb = Sandbox::new("hostile-derived");
    // The README's example: h = x0 / n is a column for plots, not a square_spectrum parameter.
    let f = sb.write(
        "experiments/sq.toml",
        "name = \"sq\"\nkind = \"square_spectrum\"\n[params]\nx0 = 3.141592653589793\ny0 = 3.141592653589793\nmodes = 2\n[sweep]\nn = [4, 8]\n[derived]\nh = \"x0 / n\"\n",
    );
    let out = polycmc(&["run", f.to_str().unwrap(), "--out", sb.path("out").to_str().unwrap(), "-q"]);
    assert!(out.status.success(), "{}", out.stderr_text());
    let csv = fs::read_dir(sb.path("out/sq"))
        .unwrap()
        .flatten()
        .find(|e| e.file_name() == "summary.csv" || e.file_name() == "spectrum.csv");
    let text = fs::read_to_string(csv.expect("a table").path()).unwrap();
    let header: Vec<&str> = text.lines().next().unwrap().split(',').collect();
    let (hi, ni) = (header.iter().position(|c| *c == "h").unwrap(), header.iter().position(|c| *c == "n").unwrap());
    for row in text.lines().skip(1) {
        let cells: Vec<&str> = row.split(',').collect();
        let (h, n): (f64, f64) = (cells[hi].parse().unwrap(), cells[ni].parse().unwrap());
        assert_eq!(h, std::f64::consts::PI / n, "h = x0 / n exactly (one IEEE division)");
    }
}

#[test]
fn overrides_can_target_one_experiment_of_an_aggregate() {
    let sb = Sandbox::new("hostile-aggregate");
    sb.write("experiments/a.toml", "name = \"a\"\nkind = \"sleep\"\n[params]\nwork = 1\n");
    sb.write("experiments/b.toml", "name = \"b\"\nkind = \"sleep\"\n[params]\nwork = 1\n");
    let all = sb.write("experiments/all.toml", "include = [\"a.toml\", \"b.toml\"]\n");
    let f = all.to_str().unwrap();
    let one = polycmc(&["show", f, "--set", "a.work=5"]);
    let text = one.stdout_text();
    assert!(one.status.success(), "{}", one.stderr_text());
    let (a, b) = text.split_once("# b ").unwrap();
    assert!(a.contains("\"work\"=5") && b.contains("\"work\"=1"), "{text}");
    let every = polycmc(&["show", f, "--set", "work=3"]).stdout_text();
    assert!(
        every.contains("# --set work=3 (applies to every included file") && every.matches("\"work\"=3").count() == 2,
        "{every}"
    );
    let unknown = polycmc(&["show", f, "--set", "c.work=5"]);
    assert_eq!(unknown.status.code(), Some(1));
    assert!(unknown.stderr_text().contains("experiments: a, b"), "{}", unknown.stderr_text());
}

// ---- Resource limits: sizes that would pass validation and then kill the run ----

/// `validate` of a one-point experiment `kind` with `params` (TOML lines) and extra arguments.
fn validate_point(sb: &Sandbox, kind: &str, params: &str, extra: &[&str]) -> std::process::Output {
    let f = sb.write("experiments/big.toml", &format!("name = \"big\"\nkind = \"{kind}\"\n[params]\n{params}\n"));
    let mut args = vec!["validate", f.to_str().unwrap()];
    args.extend_from_slice(extra);
    polycmc(&args)
}

/// Rejected before any work (`validate` is instant), with file:line:col, the dotted key of the
/// driving parameter, its value, the estimate, the limit and the flag; accepted once the flag
/// raises the limit (validate only — these points are never run).
fn assert_rejected_then_accepted(kind: &str, params: &str, expected: &[&str], raise: &[&str]) {
    static CASE: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    let case = CASE.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let sb = Sandbox::new(&format!("hostile-limit-{case}"));
    let start = Instant::now();
    let out = validate_point(&sb, kind, params, &[]);
    let err = out.stderr_text();
    assert_eq!(out.status.code(), Some(1), "{kind} {params}: {err}");
    for e in expected {
        assert!(err.contains(e), "{kind} {params}: `{e}` missing from: {err}");
    }
    assert!(start.elapsed() < Duration::from_secs(5), "rejected before any work: {:?}", start.elapsed());
    let ok = validate_point(&sb, kind, params, raise);
    assert!(ok.status.success(), "{kind} {params} with {raise:?}: {}", ok.stderr_text());
}

#[test]
fn oversized_topology_points_are_rejected_naming_the_estimate() {
    // v = 6n² + 2, f = 12n² for the cube: at n = 3000, 1.08·10⁸ faces × 250 B ≈ 25 GiB, above
    // half of a 24 GiB machine (the limit in force on any machine with < 50 GiB).
    let need = ["big.toml:5:1: key `params.resolution`", "resolution = 3000", "estimated peak memory", "--max-memory"];
    let raise = ["--max-memory", "64G", "--max-work", "2e12"];
    assert_rejected_then_accepted("topology", "surface = \"cube\"\nresolution = 3000", &need, &raise);
    // resolution = 10⁹ never reaches the estimate: the registry's range rejects it.
    let sb = Sandbox::new("hostile-limit-1e9");
    let out = validate_point(&sb, "topology", "surface = \"cube\"\nresolution = 1000000000", &["--max-memory", "1T"]);
    assert!(out.stderr_text().contains("must be in 1..=4096 for cube"), "{}", out.stderr_text());
}

#[test]
fn oversized_spectrum_points_are_rejected_naming_the_estimate() {
    let raise = ["--max-memory", "1e18", "--max-work", "1e30"];
    let need = ["key `params.n`", "n = 100000", "estimated peak memory"];
    assert_rejected_then_accepted("square_spectrum", "n = 100000", &need, &raise);
    // The smooth reference's Chebyshev collocation (geom::spectra::catenoid_eigenvalues):
    // P = 60 + 12L(1 + L/2) + 4(⌈modes/2⌉ + 1) points, L = 2·height, ~6 P² f64 at once.
    let collocation = |modes: f64, height: f64| {
        let (per_m, l) = ((modes / 2.0).ceil() + 1.0, 2.0 * height);
        let p = 60.0 + 12.0 * l * (1.0 + 0.5 * l) + 4.0 * per_m;
        (64.0 * 1048576.0 + 48.0 * p * p) / 1073741824.0
    };
    let gib = format!("estimated peak memory {:.3} GiB", collocation(10000.0, 1.91));
    let need = ["key `params.modes`", "modes = 10000", gib.as_str()];
    assert_rejected_then_accepted("catenoid_spectrum", "modes = 10000", &need, &raise);
    let gib = format!("estimated peak memory {:.3} GiB", collocation(8.0, 50.0));
    let need = ["key `params.modes`", "height = 50.0", gib.as_str()];
    assert_rejected_then_accepted("catenoid_spectrum", "height = 50.0", &need, &raise);
    let need = ["key `params.resolution`", "resolution = 4096", "estimated peak memory"];
    assert_rejected_then_accepted("hodge", "resolution = 4096", &need, &raise);
}

/// A figure's print `scale` has no upper range: its estimate (the measured draw grown by the
/// image's width, 1800 · scale pixels) stops scale = 1000 (2.1 ≈ 992 times wider, ~90 TiB).
#[test]
fn oversized_figures_are_rejected_naming_the_estimate() {
    let raise = ["--max-memory", "1e18", "--max-work", "1e30"];
    let need = ["big.toml:5:1: key `params.scale`", "scale = 1000.0", "estimated peak memory", "--max-memory"];
    assert_rejected_then_accepted("figure", "figure = \"2.1\"\nscale = 1000.0", &need, &raise);
}

/// O,C-TO's `triangles` has no upper range, so only its estimate
/// (mesh + one sparse factor of the harmonic-map step) stops 10⁸ triangles: ≥ 200 B per face alone
/// is 18.6 GiB, above half of this 24 GiB machine.
#[test]
fn oversized_conjugation_points_are_rejected_naming_the_estimate() {
    let raise = ["--max-memory", "1e18", "--max-work", "1e30"];
    let need = ["key `params.triangles`", "triangles = 100000000", "estimated peak memory"];
    assert_rejected_then_accepted("octo_period", "triangles = 100000000", &need, &raise);
}

#[test]
fn points_that_would_run_for_minutes_are_rejected_naming_the_work_estimate() {
    // Calibrated work models (ns of one core, runner/kinds/src/estimates.rs): 10⁶ polygons on
    // the cube n = 6 ≈ 7.5·10¹¹, 8 polygons of 10⁶ corners ≈ 5.2·10¹¹ (measured rates: 0.42 ms
    // per polygon, 58 µs per corner), the 2:1 torus at n = 3000 (3.6·10⁷ faces at 7.2 µs
    // measured per face) ≈ 3.6·10¹¹: all above the default 2·10¹¹.
    let raise = ["--max-work", "1e12"];
    for (kind, params, key) in [
        ("geodesics", "polygons = 1000000", "polygons"),
        ("geodesics", "corners = 1000000", "corners"),
        ("topology", "resolution = 3000", "resolution"),
    ] {
        let need = [format!("key `params.{key}`"), params.to_string()];
        let need = [need[0].as_str(), need[1].as_str(), "estimated work", "exceeds the limit 2.000e11", "--max-work"];
        assert_rejected_then_accepted(kind, params, &need, &raise);
    }
    // 250 ns · r³ · (steps + 4) for the S³ cases: 2.1·10¹³ at r = 256 and 5000 steps (measured
    // 19.9 s for one step at r = 256), naming both drivers.
    let params = "case = \"lawson\"\nresolution = 256\nsteps = 5000";
    let need = ["key `params.resolution`", "from resolution = 256, steps = 5000", "estimated work 2.099e13"];
    assert_rejected_then_accepted("conjugation", params, &need, &["--max-work", "1e14"]);
}

/// A hierarchy that would stop at its leaf cap after the work is refused at validate: ~10.5/tol
/// triangles (measured 9.8–10.2/tol) exceed the 2·10⁶ leaves at tol = 10⁻⁶; the message names
/// the least tolerance that fits.
#[test]
fn hierarchies_beyond_the_leaf_cap_are_refused_before_refining() {
    let sb = Sandbox::new("hostile-hierarchy-cap");
    let out = validate_point(&sb, "hierarchy", "tolerance = 1e-6", &[]);
    let err = out.stderr_text();
    assert_eq!(out.status.code(), Some(1), "{err}");
    for need in ["key `params.tolerance`", "needs ≈ 1.0e7 triangles", "use tolerance ≥ 5.2e-6"] {
        assert!(err.contains(need), "`{need}` missing from: {err}");
    }
    let ok = validate_point(&sb, "hierarchy", "tolerance = 6e-6", &[]);
    assert!(ok.status.success(), "{}", ok.stderr_text());
}

/// A user's mesh: the estimate reads its vertex count from the file (80 000 vertices), so the
/// full 3n operator (1700 ns·V^1.75 ≈ 6.5·10¹¹, measured 50.6 s at 2·10⁴ vertices) is refused
/// naming the mesh, while the normal operator (150 ns·V^1.5 ≈ 3.4·10⁹) passes.
#[test]
fn a_large_user_mesh_is_estimated_from_its_vertex_count() {
    let sb = Sandbox::new("hostile-mesh-estimate");
    let (m, r) = (400usize, 200usize);
    let mut obj = String::with_capacity(40 * m * r);
    for j in 0..r {
        for i in 0..m {
            let t = std::f64::consts::TAU * i as f64 / m as f64;
            let z = -0.5 + j as f64 / (r - 1) as f64;
            obj.push_str(&format!("v {:.6} {:.6} {z:.6}\n", z.cosh() * t.cos(), z.cosh() * t.sin()));
        }
    }
    for j in 0..r - 1 {
        for i in 0..m {
            let (a, b) = (j * m + i + 1, j * m + (i + 1) % m + 1);
            obj.push_str(&format!("f {a} {b} {}\nf {a} {} {}\n", b + m, b + m, a + m));
        }
    }
    sb.write("experiments/cat.obj", &obj);
    let start = Instant::now();
    let out = validate_point(&sb, "mesh_spectrum", "mesh = \"cat.obj\"\noperator = \"full\"", &[]);
    let err = out.stderr_text();
    assert_eq!(out.status.code(), Some(1), "{err}");
    for need in ["key `params.mesh`", "estimated work", "exceeds the limit 2.000e11", "--max-work"] {
        assert!(err.contains(need), "`{need}` missing from: {err}");
    }
    assert!(start.elapsed() < Duration::from_secs(5), "refused before any work: {:?}", start.elapsed());
    let ok = validate_point(&sb, "mesh_spectrum", "mesh = \"cat.obj\"\noperator = \"normal\"", &[]);
    assert!(ok.status.success(), "{}", ok.stderr_text());
}

#[test]
fn oversized_wave_points_are_rejected_naming_the_estimate() {
    let raise = ["--max-memory", "1e18", "--max-work", "1e30"];
    let need = ["key `params.initial_particles`", "initial_particles = 100000000", "estimated peak memory"];
    assert_rejected_then_accepted("wave_textures", "initial_particles = 100000000", &need, &raise);
    // 2·10⁶ particles (geom's cap) inserted one by one into the front: ~4·(2·10⁶)² moves.
    let need = [
        "key `params.spacing`",
        "from spacing = 0.000000000001",
        "estimated work",
        "exceeds the limit 2.000e11",
        "--max-work",
    ];
    assert_rejected_then_accepted("wave_textures", "spacing = 1e-12", &need, &raise);
}

#[test]
fn limits_are_flags_of_every_loading_command_and_reach_slurm_scripts() {
    let sb = Sandbox::new("hostile-limit-flags");
    let f = sb.write("experiments/s.toml", "name = \"s\"\nkind = \"sleep\"\n[params]\nestimate_bytes = 2e9\n");
    let f = f.to_str().unwrap();
    let out_dir = sb.path("out");
    for args in [vec!["validate", f], vec!["show", f], vec!["run", f, "--out", out_dir.to_str().unwrap()]] {
        let cmd = args[0];
        let out = polycmc(&[args.as_slice(), &["--max-memory", "1G"]].concat());
        let err = out.stderr_text();
        assert!(err.contains("estimated peak memory 1.863 GiB") && err.contains("limit 1.000 GiB"), "{cmd}: {err}");
    }
    let bad = polycmc(&["validate", f, "--max-memory", "8X"]);
    assert!(bad.stderr_text().contains("--max-memory `8X`: unknown unit"), "{}", bad.stderr_text());
    let out = polycmc(&["slurm", f, "--array", "2", "--max-memory", "3G", "--out", sb.path("out").to_str().unwrap()]);
    assert!(out.status.success(), "{}", out.stderr_text());
    let task = fs::read_to_string(sb.path("out/s/slurm/task.sh")).unwrap();
    assert!(task.contains(" '--max-memory' '3G'") || task.contains(" --max-memory 3G"), "{task}");
}

/// The sweep x = 1, 2, 3 of the sleep kind; `extra` adds parameters.
fn three_points(sb: &Sandbox, extra: &str) -> String {
    let text = format!("name = \"iso\"\nkind = \"sleep\"\n[params]\n{extra}\n[sweep]\nx = [1.0, 2.0, 3.0]\n");
    sb.write("experiments/iso.toml", &text).to_str().unwrap().to_string()
}

#[test]
fn an_allocation_failure_fails_its_point_alone() {
    // x = 2 allocates 8 GiB, which its estimate does not announce; each point runs in a child
    // whose address space is limited to --max-memory + 1 GiB = 1.25 GiB, so that allocation
    // fails (SIGABRT from the allocator) instead of exhausting the machine.
    let sb = Sandbox::new("hostile-oom");
    let f = three_points(&sb, "allocate = 8589934592\nallocate_at = 2.0");
    let out_dir = sb.path("out");
    let out = polycmc(&["run", &f, "--isolate", "--max-memory", "256M", "--out", out_dir.to_str().unwrap(), "-q"]);
    let err = out.stderr_text();
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains("point 1 aborted (signal 6, SIGABRT): out of memory"), "{err}");
    assert!(err.contains("child address-space limit 1.250 GiB"), "{err}");
    let values = fs::read_to_string(out_dir.join("iso/values.csv")).unwrap();
    assert!(err.contains("it said: memory allocation of 8589934592 bytes failed"), "{err}");
    let xs: Vec<&str> = values.lines().skip(1).map(|l| l.split(',').nth(1).unwrap()).collect();
    assert_eq!(xs, ["1.0", "3.0"], "the good points are written: {values}");
}

#[test]
fn points_estimated_above_a_gibibyte_are_isolated_by_default() {
    // estimate_bytes = 1.5 GiB > 1 GiB: isolated without --isolate; the child's limit is
    // 2 GiB + 1 GiB, and x = 2 asks for 16 GiB.
    let sb = Sandbox::new("hostile-oom-default");
    let f = three_points(&sb, "estimate_bytes = 1610612736.0\nallocate = 17179869184\nallocate_at = 2.0");
    let out_dir = sb.path("out");
    let out = polycmc(&["run", &f, "--max-memory", "2G", "--out", out_dir.to_str().unwrap(), "-q"]);
    let err = out.stderr_text();
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains("point 1 aborted (signal 6, SIGABRT): out of memory (estimate 1.500 GiB"), "{err}");
    assert_eq!(fs::read_to_string(out_dir.join("iso/values.csv")).unwrap().lines().count(), 3);
}

#[test]
fn isolated_points_write_byte_identical_tables() {
    let sb = Sandbox::new("hostile-iso-identical");
    let f = three_points(&sb, "work = 1000");
    let run = |dir: &str, isolate: bool| {
        let out_dir = sb.path(dir);
        let mut args = vec!["run", f.as_str(), "--out", out_dir.to_str().unwrap(), "-q"];
        if isolate {
            args.push("--isolate");
        }
        let out = polycmc(&args);
        assert!(out.status.success(), "{}", out.stderr_text());
        fs::read(out_dir.join("iso/values.csv")).unwrap()
    };
    assert_eq!(run("in-process", false), run("isolated", true));
}
