//! The HTML report of a run (`polycmc report FILE`, `polycmc run --report`): per experiment
//! `<out>/<name>/index.html` with the description, the parameter table linking each point's
//! folder, every plot and every image artefact, every table (CSV download + paginated HTML),
//! the `[[expect]]` outcomes with their reasons, the baseline status as `check` computes it, and
//! the provenance from `manifest.json`; for a file with `include`, an index page of its
//! experiments at `<out>/<file stem>/index.html`. Every page is self-contained: inline CSS and
//! script, images and links by relative path, nothing from the network.
//!
//! The report reads only what the run wrote (tables, `points.csv`, `expectations.csv`,
//! `manifest.json`, the point folders) plus the experiment file and the baselines, so it can be
//! regenerated at any time without running anything.

pub(crate) mod html;
mod viewer;

use std::path::{Path, PathBuf};

use crate::app::Dirs;
use crate::baseline;
use crate::config::Experiment;
use crate::error::{Error, Result};
use crate::output::table::{read_csv, Table};
use crate::output::write_atomic;
use html::{data_table, esc, html_table, page, url};

pub use html::PAGE_ROWS;

/// Writes the report of every experiment of `file` (as loaded into `exps`); returns the page to
/// open (the index for an aggregate file, else the experiment's page).
pub fn write(file: &Path, exps: &[Experiment], dirs: &Dirs) -> Result<PathBuf> {
    let mut pages = Vec::new();
    for e in exps {
        pages.push(write_experiment(e, dirs)?);
    }
    let aggregate = std::fs::read_to_string(file)
        .ok()
        .and_then(|t| t.parse::<toml::Table>().ok())
        .is_some_and(|t| t.contains_key("include"));
    if !aggregate {
        return pages.pop().ok_or_else(|| Error::Other("no experiment to report".into()));
    }
    let stem = file.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_else(|| "index".into());
    let parent = match exps.first() {
        Some(e) => dirs.out_dir(e).parent().map(Path::to_path_buf).unwrap_or_default(),
        None => return Err(Error::Other("no experiment to report".into())),
    };
    let path = parent.join(&stem).join("index.html");
    let rows: Vec<Vec<String>> = exps
        .iter()
        .map(|e| {
            let s = summary(&dirs.out_dir(e));
            vec![
                format!("<a href=\"../{}/index.html\">{}</a>", url(&e.name), esc(&e.name)),
                esc(e.kind.name()),
                e.points.len().to_string(),
                s,
                esc(e.raw.description.as_deref().unwrap_or("")),
            ]
        })
        .collect();
    let cols = ["experiment", "kind", "points", "status", "description"].map(String::from);
    let body = format!(
        "<h1>{}</h1><p>{} experiments from <code>{}</code>.</p>{}",
        esc(&stem),
        exps.len(),
        esc(&file.display().to_string()),
        html_table(&cols, &rows)
    );
    write_atomic(&path, page(&stem, &body).as_bytes())?;
    Ok(path)
}

/// One line per experiment for the index: points ok/failed and expectations held.
fn summary(out: &Path) -> String {
    let Ok(points) = read_csv(&out.join("points.csv")) else { return "not run".into() };
    let st = points.column("status");
    let failed = points.rows.iter().filter(|r| st.is_some_and(|c| r[c] == "failed")).count();
    let exp = read_csv(&out.join("expectations.csv")).ok();
    let bad = exp.as_ref().map_or(0, |t| t.rows.iter().filter(|r| r.get(1).is_some_and(|v| v != "true")).count());
    let n = exp.map_or(0, |t| t.rows.len());
    let cls = if failed + bad > 0 { "fail" } else { "ok" };
    format!(
        "<span class=\"{cls}\">{} points, {failed} failed; {}/{n} expectations hold</span>",
        points.rows.len(),
        n - bad
    )
}

/// Writes `<out>/<name>/index.html` and a listing page in every point folder.
pub fn write_experiment(e: &Experiment, dirs: &Dirs) -> Result<PathBuf> {
    let out = dirs.out_dir(e);
    let points = read_csv(&out.join("points.csv"))
        .map_err(|_| Error::Other(format!("{}: no results in {} — run the experiment first", e.name, out.display())))?;
    let mut body = format!("<h1>{}</h1>", esc(&e.name));
    body.push_str(&format!(
        "<p>Kind <code>{}</code> — {}</p>",
        esc(e.kind.name()),
        esc(e.raw.description.as_deref().unwrap_or("(no description)"))
    ));
    body.push_str(&points_section(&out, &points)?);
    body.push_str(&images_section(e, &out, &points));
    body.push_str(&viewer::section(&out, &points));
    let tables = result_tables(&out)?;
    body.push_str(&tables_section(&tables));
    body.push_str(&expectations_section(e, &out));
    body.push_str(&baseline_section(e, dirs, &tables));
    body.push_str(&provenance_section(&out));
    let path = out.join("index.html");
    write_atomic(&path, page(&e.name, &body).as_bytes())?;
    Ok(path)
}

/// The parameter table: one row per point, its folder linked (to a listing page written there).
fn points_section(out: &Path, points: &Table) -> Result<String> {
    let folder = points.column("folder");
    let mut rows = Vec::new();
    for r in &points.rows {
        let mut cells: Vec<String> = r.iter().map(|c| esc(c)).collect();
        if let Some(c) = folder {
            let files = folder_files(&out.join(&r[c]));
            if !files.is_empty() {
                write_listing(&out.join(&r[c]), &r[c], &files)?;
                cells[c] = format!("<a href=\"{}/index.html\">{}</a>", url(&r[c]), esc(&r[c]));
            }
        }
        rows.push(cells);
    }
    Ok(format!("<h2>Points</h2><p><a href=\"points.csv\">points.csv</a></p>{}", html_table(&points.columns, &rows)))
}

/// Artefact files of a point folder, sorted (the report's own listing page excluded).
fn folder_files(dir: &Path) -> Vec<String> {
    let Ok(rd) = std::fs::read_dir(dir) else { return Vec::new() };
    let mut v: Vec<String> = rd
        .filter_map(|e| e.ok())
        .filter(|e| e.path().is_file())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n != "index.html" && !n.starts_with('.'))
        .collect();
    v.sort();
    v
}

fn write_listing(dir: &Path, folder: &str, files: &[String]) -> Result<()> {
    let mut body = format!("<h1>{}</h1><p><a href=\"../index.html\">back to the experiment</a></p><ul>", esc(folder));
    for f in files {
        body.push_str(&format!("<li><a href=\"{}\">{}</a></li>", url(f), esc(f)));
    }
    body.push_str("</ul>");
    for f in files.iter().filter(|f| f.ends_with(".png")) {
        body.push_str(&format!(
            "<figure><img src=\"{}\" alt=\"{}\"><figcaption>{}</figcaption></figure>",
            url(f),
            esc(f),
            esc(f)
        ));
    }
    write_atomic(&dir.join("index.html"), page(folder, &body).as_bytes())
}

/// Plots (PNG with the SVG linked) and every PNG artefact of every point, captioned by file name.
fn images_section(e: &Experiment, out: &Path, points: &Table) -> String {
    let mut s = String::new();
    for p in e.raw.plots.iter().filter(|p| out.join(format!("{}.png", p.name)).is_file()) {
        s.push_str(&format!(
            "<figure><img src=\"{0}.png\" alt=\"{1}\"><figcaption>{1} (<a href=\"{0}.svg\">SVG</a>)</figcaption></figure>",
            url(&p.name),
            esc(&p.name)
        ));
    }
    let mut figures = String::new();
    if let Some(c) = points.column("folder") {
        for r in &points.rows {
            for f in folder_files(&out.join(&r[c])).iter().filter(|f| f.ends_with(".png")) {
                let rel = format!("{}/{f}", r[c]);
                figures.push_str(&format!(
                    "<figure><img src=\"{}\" alt=\"{}\" loading=\"lazy\"><figcaption>{}</figcaption></figure>",
                    url(&rel),
                    esc(&rel),
                    esc(&rel)
                ));
            }
        }
    }
    let mut h = String::new();
    if !s.is_empty() {
        h.push_str(&format!("<h2>Plots</h2>{s}"));
    }
    if !figures.is_empty() {
        h.push_str(&format!("<h2>Figures</h2>{figures}"));
    }
    h
}

/// The result tables in `out` (every CSV but the run's own indexes), by name.
fn result_tables(out: &Path) -> Result<Vec<Table>> {
    let mut names: Vec<PathBuf> = std::fs::read_dir(out)
        .map_err(|e| Error::io(out, e))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "csv"))
        .filter(|p| p.file_stem().is_some_and(|s| s != "points" && s != "expectations"))
        .collect();
    names.sort();
    names.iter().map(|p| read_csv(p)).collect()
}

fn tables_section(tables: &[Table]) -> String {
    let mut s = String::from("<h2>Tables</h2>");
    for t in tables {
        s.push_str(&format!(
            "<h3>{0}</h3><p><a href=\"{1}.csv\">{0}.csv</a> — {2} rows</p>{3}",
            esc(&t.name),
            url(&t.name),
            t.rows.len(),
            data_table(t)
        ));
    }
    s
}

fn expectations_section(e: &Experiment, out: &Path) -> String {
    let Ok(t) = read_csv(&out.join("expectations.csv")) else { return String::new() };
    if t.rows.is_empty() {
        return "<h2>Expectations</h2><p>none declared</p>".into();
    }
    let rows: Vec<Vec<String>> = t
        .rows
        .iter()
        .map(|r| {
            let k: usize = r[0].parse().unwrap_or(usize::MAX);
            let ok = r.get(1).is_some_and(|v| v == "true");
            let reason = e.raw.expect.get(k).and_then(|x| x.reason.as_deref()).unwrap_or("");
            vec![
                esc(&r[0]),
                format!(
                    "<span class=\"{}\">{}</span>",
                    if ok { "ok" } else { "fail" },
                    if ok { "pass" } else { "FAIL" }
                ),
                esc(r.get(2).map_or("", |s| s.as_str())),
                esc(reason),
            ]
        })
        .collect();
    let cols = ["expect", "result", "detail", "reason"].map(String::from);
    format!("<h2>Expectations</h2>{}", html_table(&cols, &rows))
}

fn baseline_section(e: &Experiment, dirs: &Dirs, tables: &[Table]) -> String {
    let dir = dirs.baseline_dir(e);
    let status = if !dir.is_dir() {
        "<p>No baseline (<code>polycmc bless</code> writes one).</p>".to_string()
    } else {
        // Timings are wall time, never part of a baseline (see `app::split_timings`).
        let compared: Vec<Table> = tables.iter().filter(|t| t.name != crate::app::TIMINGS_TABLE).cloned().collect();
        let diffs = baseline::compare(&compared, &dir, &e.raw.checks);
        if diffs.is_empty() {
            format!(
                "<p class=\"ok\">All compared tables match the baseline in <code>{}</code>.</p>",
                esc(&dir.display().to_string())
            )
        } else {
            let mut s = format!("<p class=\"fail\">{} difference(s) from the baseline:</p><ul>", diffs.len());
            for d in diffs.iter().take(50) {
                s.push_str(&format!("<li><code>{}</code>: {}</li>", esc(&d.table), esc(&d.message)));
            }
            s + "</ul>"
        }
    };
    format!("<h2>Baseline check</h2>{status}")
}

fn provenance_section(out: &Path) -> String {
    let Some(m) = std::fs::read_to_string(out.join("manifest.json"))
        .ok()
        .and_then(|t| serde_json::from_str::<serde_json::Value>(&t).ok())
    else {
        return "<h2>Provenance</h2><p>no manifest.json</p>".into();
    };
    let keys = [
        "file",
        "git_commit",
        "git_dirty",
        "polycmc_version",
        "rustc_version",
        "code_version",
        "threads",
        "started",
        "finished",
    ];
    let rows: Vec<Vec<String>> = keys
        .iter()
        .map(|k| {
            let v = match &m[*k] {
                serde_json::Value::String(s) => s.clone(),
                serde_json::Value::Null => "unknown".into(),
                other => other.to_string(),
            };
            vec![esc(k), esc(&v)]
        })
        .collect();
    let cols = ["", "value"].map(String::from);
    format!("<h2>Provenance</h2><p>From <a href=\"manifest.json\">manifest.json</a>.</p>{}", html_table(&cols, &rows))
}
