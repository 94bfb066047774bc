//! A lone point uses the idle cores with the results of a one-core run: the 112 × 81 catenoid's
//! full operator (certified λ₀, its index and the observed order against 56 × 41) run in a child
//! process (`--isolate`, where the solver's independent parts run side by side) on one and on two
//! rayon threads, and in process on one worker, gives byte-identical tables.

mod common;

use std::path::Path;
use std::process::Command;

use common::{OutputText, Sandbox, BIN};

const POINT: &str = r#"
name = "lone"
kind = "catenoid_spectrum"
[params]
study = "full_operator"
meridians = 112
rings = 81
height = 1.91
operator = "full"
solver = "certified"
modes = 1
count = 1
observed_order = true
"#;

const TABLES: [&str; 3] = ["summary.csv", "spectrum.csv", "lambda0.csv"];

/// The tables of `file` run into `out` with `RAYON_NUM_THREADS = threads` and `extra` flags.
fn tables(file: &Path, out: &Path, threads: usize, extra: &[&str]) -> Vec<String> {
    let o = Command::new(BIN)
        .args(["run", file.to_str().unwrap(), "--out", out.to_str().unwrap(), "-q", "--force"])
        .args(extra)
        .env("RAYON_NUM_THREADS", threads.to_string())
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", o.stderr_text());
    TABLES.iter().map(|t| std::fs::read_to_string(out.join("lone").join(t)).unwrap()).collect()
}

#[test]
fn lone_point_tables_do_not_depend_on_the_thread_count() {
    let sb = Sandbox::new("lone-point");
    let file = sb.write("lone.toml", POINT);
    let one = tables(&file, &sb.path("one"), 1, &["--isolate"]);
    let two = tables(&file, &sb.path("two"), 2, &["--isolate"]);
    let in_process = tables(&file, &sb.path("in"), 2, &["--jobs", "1"]);
    for ((t, a), (b, c)) in TABLES.iter().zip(&one).zip(two.iter().zip(&in_process)) {
        assert_eq!(a, b, "{t}: one thread vs two");
        assert_eq!(a, c, "{t}: isolated vs in process");
    }
    // The numbers themselves: index 1 (Lemma 150: height 1.91 > Y* = 1.19967864) and λ₀ near the
    // smooth −0.53746 (Fig. 6.5), O(h²) away: |λ_h − λ| < 1e-4 at h = 2π/112.
    let summary = &one[0];
    let header: Vec<&str> = summary.lines().next().unwrap().split(',').collect();
    let row: Vec<&str> = summary.lines().nth(1).unwrap().split(',').collect();
    let col = |name: &str| row[header.iter().position(|h| *h == name).unwrap()];
    assert_eq!(col("index"), "1");
    assert_eq!(col("index_certified"), "true");
    let (lambda0, smooth) = (col("lambda0").parse::<f64>().unwrap(), col("smooth_lambda0").parse::<f64>().unwrap());
    assert!((smooth + 0.53746).abs() < 1e-5, "smooth λ₀ {smooth}");
    assert!((lambda0 - smooth).abs() < 1e-4, "λ₀ {lambda0} vs smooth {smooth}");
}
