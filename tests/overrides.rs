//! Overrides on the files we ship: pinning any sweep axis to one of its own values keeps every
//! plot, `[[expect]]` and check valid, the pinned key keeps its column, an expectation the
//! override leaves without rows is reported "n/a" with its reason, and a plot without rows is
//! skipped with one warning line.

mod common;

use std::fs;
use std::path::{Path, PathBuf};

use common::{polycmc, project_root, OutputText, Sandbox};

/// Every experiment file under `dir` (aggregates, which only `include`, left out).
fn experiment_files(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    for entry in fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            out.extend(experiment_files(&path));
        } else if path.extension().is_some_and(|e| e == "toml") {
            let table: toml::Table = fs::read_to_string(&path).unwrap().parse().unwrap();
            if !table.contains_key("include") {
                out.push(path);
            }
        }
    }
    out.sort();
    out
}

/// The first value of a sweep axis as written (`[a, …]`, `{ range = [a, …] }`, …).
fn first_value(axis: &toml::Value) -> toml::Value {
    match axis {
        toml::Value::Array(a) => a[0].clone(),
        toml::Value::Table(t) => first_value(t.values().next().unwrap()),
        other => other.clone(),
    }
}

/// `KEY=VALUE` for every axis of a file: plain axes, zip columns, keys of point sets.
fn pins(file: &Path) -> Vec<String> {
    let table: toml::Table = fs::read_to_string(file).unwrap().parse().unwrap();
    let Some(sweep) = table.get("sweep").and_then(toml::Value::as_table) else { return Vec::new() };
    let mut out: Vec<(String, toml::Value)> = Vec::new();
    for (key, axis) in sweep {
        let groups = axis.as_array().filter(|_| key == "zip" || key == "points");
        match groups {
            Some(groups) => {
                for g in groups.iter().filter_map(toml::Value::as_table) {
                    for (k, v) in g {
                        if !out.iter().any(|(o, _)| o == k) {
                            let v = if key == "zip" { first_value(v) } else { v.clone() };
                            out.push((k.clone(), v));
                        }
                    }
                }
            }
            None => out.push((key.clone(), first_value(axis))),
        }
    }
    out.into_iter().map(|(k, v)| format!("{k}={v}")).collect()
}

fn header(csv: &Path) -> String {
    fs::read_to_string(csv).unwrap().lines().next().unwrap().to_string()
}

/// `validate FILE --set AXIS=<its first value>` for every shipped file and every axis.
#[test]
fn every_shipped_file_takes_every_pin() {
    let mut tried = 0;
    let mut rejected = Vec::new();
    for file in experiment_files(&project_root().join("experiments")) {
        for pin in pins(&file) {
            let v = polycmc(&["validate", file.to_str().unwrap(), "--set", &pin]);
            tried += 1;
            if !v.status.success() {
                rejected.push(format!("{} --set {pin}: {}", file.display(), v.stderr_text().trim()));
            }
        }
    }
    assert!(tried > 150, "only {tried} pins found");
    assert!(rejected.is_empty(), "{} of {tried} pins rejected:\n{}", rejected.len(), rejected.join("\n"));
}

/// `run` on every CI file with every axis pinned: exit 0, the pinned key still a column, no
/// expectation failing (the rows that remain are the unpinned run's rows).
#[test]
fn every_ci_file_runs_with_every_pin() {
    let sb = Sandbox::new("pins");
    let out = sb.path("out");
    let mut tried = 0;
    for file in experiment_files(&project_root().join("experiments/ci")) {
        let name =
            fs::read_to_string(&file).unwrap().parse::<toml::Table>().unwrap()["name"].as_str().unwrap().to_string();
        for pin in pins(&file) {
            let r = polycmc(&["run", file.to_str().unwrap(), "--quiet", "--out", out.to_str().unwrap(), "--set", &pin]);
            assert!(
                r.status.success(),
                "{} --set {pin}: exit {:?}\n{}",
                file.display(),
                r.status.code(),
                r.stderr_text()
            );
            let key = pin.split('=').next().unwrap();
            let dir = out.join(&name);
            let tables: Vec<PathBuf> = fs::read_dir(&dir)
                .unwrap()
                .map(|e| e.unwrap().path())
                .filter(|p| p.extension().is_some_and(|e| e == "csv"))
                .filter(|p| !["expectations", "points", "timings"].contains(&p.file_stem().unwrap().to_str().unwrap()))
                .collect();
            for t in tables {
                let cols: Vec<String> = header(&t).split(',').map(String::from).collect();
                assert!(
                    cols.iter().any(|c| c == key),
                    "{} --set {pin}: {} lost column `{key}`",
                    file.display(),
                    t.display()
                );
            }
            tried += 1;
        }
    }
    assert!(tried > 40, "only {tried} pins run");
}

const SQUARE: &str = "name = \"sq\"\nkind = \"square_spectrum\"\n[params]\nx0 = 3.141592653589793\ny0 = 3.141592653589793\n\
modes = 2\nobserved_order = false\n[sweep]\npattern = [\"ll_ur\", \"alternating\"]\nn = [6, 8]\n[derived]\nh = \"x0 / n\"\n\
[[plots]]\nname = \"fine\"\ntable = \"spectrum\"\nx = \"h\"\ny = \"lambda\"\nwhere = { n = 8 }\n\
[[expect]]\ntable = \"spectrum\"\nwhere = { n = 8, pattern = \"ll_ur\", mode = 0 }\ncolumn = \"lambda\"\nvalue = 2.0\nabs = 0.2\n\
reason = \"smooth m² + n² = 2\"\n";

/// A pinned axis keeps its column and the column order; an expectation left without rows is
/// "n/a" with the override named; a plot left without rows is skipped with one warning.
#[test]
fn a_pin_keeps_columns_and_marks_what_no_longer_applies() {
    let sb = Sandbox::new("pin_na");
    let file = sb.write("experiments/sq.toml", SQUARE);
    let out = sb.path("out");
    let full = polycmc(&["run", file.to_str().unwrap(), "--quiet", "--out", out.to_str().unwrap()]);
    assert!(full.status.success(), "{}", full.stderr_text());
    let columns = header(&out.join("sq/spectrum.csv"));
    assert!(columns.starts_with("point,pattern,n,h,"), "{columns}");

    let pinned = polycmc(&[
        "run",
        file.to_str().unwrap(),
        "--quiet",
        "--out",
        out.to_str().unwrap(),
        "--set",
        "n=6",
        "--report",
    ]);
    assert!(pinned.status.success(), "exit {:?}: {}", pinned.status.code(), pinned.stderr_text());
    assert_eq!(header(&out.join("sq/spectrum.csv")), columns, "the column order stays");
    let rows = fs::read_to_string(out.join("sq/spectrum.csv")).unwrap();
    assert!(rows.lines().skip(1).all(|l| l.split(',').nth(2) == Some("6")), "{rows}");
    let expectations = fs::read_to_string(out.join("sq/expectations.csv")).unwrap();
    let line = expectations.lines().nth(1).unwrap();
    assert!(line.contains(",n/a,") && line.contains("--set n=6"), "{expectations}");
    let page = fs::read_to_string(out.join("sq/index.html")).unwrap();
    assert!(page.contains("<span class=\"na\">n/a</span>"), "the report marks it n/a");
    assert!(page.contains("0/0 expectations hold, 1 n/a under the overrides"), "the report counts it apart");
    assert!(page.contains("--set n=6") && !page.contains(">FAIL<"), "with its reason, and nothing fails");
    let stderr = pinned.stderr_text();
    let skipped: Vec<&str> = stderr.lines().filter(|l| l.contains("plot `fine` skipped")).collect();
    assert_eq!(skipped.len(), 1, "{stderr}");
    assert!(skipped[0].contains("where {\"n\"=8}"), "{}", skipped[0]);
}

/// Overriding a fixed parameter recomputes the `[derived]` values that read it; pinning a
/// derived value makes it a constant and keeps its column.
#[test]
fn a_fixed_parameter_and_a_derived_value_take_overrides() {
    let sb = Sandbox::new("pin_derived");
    // The file without its plot and expectation: x0 = 2 is another rectangle.
    let file = sb.write("experiments/sq.toml", SQUARE.split("[[plots]]").next().unwrap());
    let h_column = |set: &str| {
        let out = sb.path(&format!("out-{set}"));
        let r = polycmc(&["run", file.to_str().unwrap(), "--quiet", "--out", out.to_str().unwrap(), "--set", set]);
        assert!(r.status.success(), "--set {set}: {}", r.stderr_text());
        let text = fs::read_to_string(out.join("sq/summary.csv")).unwrap();
        let cols: Vec<&str> = text.lines().next().unwrap().split(',').collect();
        let at = cols.iter().position(|c| *c == "h").expect("h column");
        text.lines().skip(1).map(|l| l.split(',').nth(at).unwrap().to_string()).collect::<Vec<_>>()
    };
    // h = x0 / n over pattern × n = (ll_ur, alternating) × (6, 8).
    assert_eq!(h_column("x0=2.0"), ["0.3333333333333333", "0.25", "0.3333333333333333", "0.25"]);
    assert_eq!(h_column("h=0.5"), ["0.5"; 4]);
    let bad = polycmc(&["validate", file.to_str().unwrap(), "--set", "h=\"wide\""]);
    assert!(!bad.status.success());
    assert!(bad.stderr_text().contains("`h` is derived"), "{}", bad.stderr_text());
    let unknown = polycmc(&["validate", file.to_str().unwrap(), "--set", "nn=3"]);
    assert!(!unknown.status.success());
    assert!(unknown.stderr_text().contains("nn"), "{}", unknown.stderr_text());
}
