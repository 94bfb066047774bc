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
//! regenerated at any time without running anything. The run's own files are read through the
//! same typed readers the run writes them with, by column name: a file whose columns are not
//! the ones expected is an error naming the file and the column, never a shifted page.

pub(crate) mod html;
mod viewer;

use std::path::{Path, PathBuf};

use crate::app::Dirs;
use crate::baseline;
use crate::config::Experiment;
use crate::error::{Error, Result};
use crate::output::expectations::{read_expectations, ExpectOutcome};
use crate::output::manifest::{Manifest, MANIFEST_JSON};
use crate::output::points::{PointOutcome, PointsFile, POINTS_CSV};
use crate::output::table::{read_csv, Table};
use crate::output::write_atomic;
use html::{data_table, esc, html_table, page, url};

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
            Ok(vec![
                format!("<a href=\"../{}/index.html\">{}</a>", url(&e.name), esc(&e.name)),
                esc(e.kind.name()),
                e.points.len().to_string(),
                summary(e, &dirs.out_dir(e))?,
                esc(e.raw.description.as_deref().unwrap_or("")),
            ])
        })
        .collect::<Result<_>>()?;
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

/// Names of the parameters `e` sweeps: the columns of its `points.csv` after the fixed ones.
fn swept(e: &Experiment) -> Vec<String> {
    e.points.columns().to_vec()
}

/// How many of `list` hold, as `H/N expectations hold` (N those that apply), with the number
/// that overrides made not applicable.
fn held(list: &[ExpectOutcome]) -> String {
    let applicable: Vec<&ExpectOutcome> = list.iter().filter(|x| x.applicable).collect();
    let held = applicable.iter().filter(|x| x.ok).count();
    let na = list.len() - applicable.len();
    let na = if na > 0 { format!(", {na} n/a under the overrides") } else { String::new() };
    format!("{held}/{} expectations hold{na}", applicable.len())
}

/// One line per experiment for the index: points run and failed, expectations held; red when a
/// point or an expectation failed.
fn summary(e: &Experiment, out: &Path) -> Result<String> {
    let Some(points) = PointsFile::read(out, &swept(e))? else { return Ok("not run".into()) };
    let failed = points.lines.iter().filter(|l| l.status == PointOutcome::Failed).count();
    let expectations = read_expectations(out)?.unwrap_or_default();
    let bad = expectations.iter().filter(|x| !x.ok).count();
    let cls = if failed + bad > 0 { "fail" } else { "ok" };
    Ok(format!("<span class=\"{cls}\">{} points, {failed} failed; {}</span>", points.lines.len(), held(&expectations)))
}

/// Writes `<out>/<name>/index.html` and a listing page in every point folder.
pub fn write_experiment(e: &Experiment, dirs: &Dirs) -> Result<PathBuf> {
    let out = dirs.out_dir(e);
    let points = PointsFile::read(&out, &swept(e))?
        .ok_or_else(|| Error::Other(format!("{}: no results in {} — run the experiment first", e.name, out.display())))?
        .to_table();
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
    body.push_str(&expectations_section(e, &out)?);
    body.push_str(&baseline_section(e, dirs, &tables));
    body.push_str(&provenance_section(&out)?);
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
    Ok(format!("<h2>Points</h2><p><a href=\"{POINTS_CSV}\">{POINTS_CSV}</a></p>{}", html_table(&points.columns, &rows)))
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

/// The `[[expect]]` outcomes: how many hold, then one line per expectation and matched row with
/// its point, verdict, comparison and the file's `reason`.
fn expectations_section(e: &Experiment, out: &Path) -> Result<String> {
    let Some(list) = read_expectations(out)? else { return Ok(String::new()) };
    if list.is_empty() {
        return Ok("<h2>Expectations</h2><p>none declared</p>".into());
    }
    let cls = if list.iter().all(|x| x.ok) { "ok" } else { "fail" };
    let rows: Vec<Vec<String>> = list
        .iter()
        .map(|x| {
            let reason = e.raw.expect.get(x.index).and_then(|s| s.reason.as_deref()).unwrap_or("");
            let (cls, verdict) = match (x.applicable, x.ok) {
                (false, _) => ("na", "n/a"),
                (true, true) => ("ok", "pass"),
                (true, false) => ("fail", "FAIL"),
            };
            vec![
                x.index.to_string(),
                esc(x.point.as_deref().unwrap_or("")),
                format!("<span class=\"{cls}\">{verdict}</span>"),
                esc(&x.message),
                esc(reason),
            ]
        })
        .collect();
    let cols = ["expect", "point", "result", "detail", "reason"].map(String::from);
    Ok(format!("<h2>Expectations</h2><p class=\"{cls}\">{}</p>{}", held(&list), html_table(&cols, &rows)))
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

fn provenance_section(out: &Path) -> Result<String> {
    let path = out.join(MANIFEST_JSON);
    if !path.is_file() {
        return Ok(format!("<h2>Provenance</h2><p>no {MANIFEST_JSON}</p>"));
    }
    let m = Manifest::read(&path)?;
    let or_unknown = |v: Option<String>| v.unwrap_or_else(|| "unknown".into());
    let facts = [
        ("file", m.file),
        ("git_commit", m.git_commit),
        ("git_dirty", or_unknown(m.git_dirty.map(|d| d.to_string()))),
        ("polycmc_version", m.polycmc_version),
        ("rustc_version", m.rustc_version),
        ("code_version", m.code_version),
        ("threads", m.threads.to_string()),
        ("started", m.started),
        ("finished", m.finished),
    ];
    let rows: Vec<Vec<String>> = facts.iter().map(|(k, v)| vec![esc(k), esc(v)]).collect();
    let cols = ["", "value"].map(String::from);
    Ok(format!(
        "<h2>Provenance</h2><p>From <a href=\"{MANIFEST_JSON}\">{MANIFEST_JSON}</a>.</p>{}",
        html_table(&cols, &rows)
    ))
}
