//! Helpers shared by the integration tests: the binary, a scratch directory per test, the
//! project root.
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The `polycmc` binary built for these tests.
pub const BIN: &str = env!("CARGO_BIN_EXE_polycmc");

/// The repository root (tests run from runner/).
pub fn project_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap().to_path_buf()
}

/// Runs `polycmc` with `args`.
pub fn polycmc(args: &[&str]) -> Output {
    Command::new(BIN).args(args).output().expect("polycmc runs")
}

/// Text accessors for process output.
pub trait OutputText {
    fn stdout_text(&self) -> String;
    fn stderr_text(&self) -> String;
}

impl OutputText for Output {
    fn stdout_text(&self) -> String {
        String::from_utf8_lossy(&self.stdout).into_owned()
    }
    fn stderr_text(&self) -> String {
        String::from_utf8_lossy(&self.stderr).into_owned()
    }
}

/// A fresh scratch directory under the system temp dir, removed on drop.
pub struct Sandbox {
    root: PathBuf,
}

impl Sandbox {
    pub fn new(name: &str) -> Self {
        let root = std::env::temp_dir().join(format!("polycmc-test-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&root);
        std::fs::create_dir_all(&root).unwrap();
        Sandbox { root }
    }
    pub fn path(&self, rel: &str) -> PathBuf {
        self.root.join(rel)
    }
    pub fn write(&self, rel: &str, text: &str) -> PathBuf {
        let p = self.path(rel);
        std::fs::create_dir_all(p.parent().unwrap()).unwrap();
        std::fs::write(&p, text).unwrap();
        p
    }
}

impl Drop for Sandbox {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.root);
    }
}

/// One row of a figure `data.csv`, by column name.
pub type FigureRow = std::collections::BTreeMap<String, String>;

/// Runs `experiments/ci/figures.toml` into `sb/out` and returns the experiment folder and all rows
/// of its long `data` table (`source`, the only free-text column, is last, so `splitn` keeps it whole).
pub fn run_ci_figures(sb: &Sandbox, out: &str) -> (PathBuf, Vec<FigureRow>) {
    let file = project_root().join("experiments/ci/figures.toml");
    let out = sb.path(out);
    let r = polycmc(&["run", file.to_str().unwrap(), "--out", out.to_str().unwrap(), "-q"]);
    assert!(r.status.success(), "{}", r.stderr_text());
    let dir = out.join("ci_figures");
    let csv = std::fs::read_to_string(dir.join("data.csv")).unwrap();
    let mut lines = csv.lines();
    let header: Vec<String> = lines.next().unwrap().split(',').map(String::from).collect();
    assert_eq!(header.last().map(String::as_str), Some("source"), "source is the only free-text column, last");
    let rows = lines.map(|l| header.iter().cloned().zip(l.splitn(header.len(), ',').map(String::from)).collect());
    (dir, rows.collect())
}

/// The bytes of `fig-<figure>.png` in the point folder of `figure` under an experiment folder.
pub fn figure_png(dir: &Path, figure: &str) -> Vec<u8> {
    let folder = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .find(|p| p.file_name().unwrap().to_string_lossy().ends_with(&format!("-figure={figure}")))
        .unwrap();
    std::fs::read(folder.join(format!("fig-{figure}.png"))).unwrap()
}

/// The records of a CSV file as maps from header name to cell, parsed here from RFC 4180
/// (fields separated by `,`, quoted with `"` where they hold `,`, `"` or a line end, `""` for a
/// quote), independently of the engine's reader.
pub fn csv_records(path: &Path) -> Vec<std::collections::BTreeMap<String, String>> {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut rows: Vec<Vec<String>> = Vec::new();
    let (mut row, mut cell, mut quoted, mut chars) = (Vec::new(), String::new(), false, text.chars().peekable());
    while let Some(c) = chars.next() {
        match (c, quoted) {
            ('"', true) if chars.peek() == Some(&'"') => {
                chars.next();
                cell.push('"');
            }
            ('"', _) => quoted = !quoted,
            (',', false) => row.push(std::mem::take(&mut cell)),
            ('\n', false) => {
                row.push(std::mem::take(&mut cell));
                rows.push(std::mem::take(&mut row));
            }
            (c, _) => cell.push(c),
        }
    }
    assert!(!quoted && cell.is_empty() && row.is_empty(), "{}: no final line end", path.display());
    let header = rows.remove(0);
    rows.into_iter()
        .map(|r| {
            assert_eq!(
                r.len(),
                header.len(),
                "{}: a row of {} cells under {} columns",
                path.display(),
                r.len(),
                header.len()
            );
            header.iter().cloned().zip(r).collect()
        })
        .collect()
}

/// The headless Chromium of the browser tests (`POLYCMC_CHROMIUM`, default /usr/bin/chromium).
pub fn chromium() -> Option<PathBuf> {
    let p =
        std::env::var_os("POLYCMC_CHROMIUM").map(PathBuf::from).unwrap_or_else(|| PathBuf::from("/usr/bin/chromium"));
    p.is_file().then_some(p)
}

/// Runs headless Chromium with a fresh `profile`, the flags a closed network needs, `flags` and
/// `args`; returns (stdout, stderr).
pub fn run_chromium(exe: &Path, flags: &[&str], profile: &Path, args: &[String]) -> (String, String) {
    let out = Command::new(exe)
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--disable-quic",
            "--no-first-run",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
            "--enable-logging=stderr",
            "--v=0",
        ])
        .args(flags)
        .arg(format!("--user-data-dir={}", profile.display()))
        .args(args)
        .output()
        .expect("chromium starts");
    assert!(out.status.success(), "chromium failed: {}", out.stderr_text());
    (out.stdout_text(), out.stderr_text())
}

/// experiments/ci/figures.toml with the sweep and the `[[expect]]` blocks of `figures` only (at
/// least `min_expects` of them), written to the sandbox as `name`.
pub fn restricted_ci_figures(sb: &Sandbox, figures: &[&str], min_expects: usize, name: &str) -> PathBuf {
    let text = std::fs::read_to_string(project_root().join("experiments/ci/figures.toml")).unwrap();
    let mut blocks = text.split("\n[[expect]]");
    let head = blocks.next().unwrap();
    let start = head.find("figure = [").expect("the sweep over figures");
    let end = start + head[start..].find("\n]").unwrap() + 2;
    let list = figures.iter().map(|f| format!("\"{f}\"")).collect::<Vec<_>>().join(", ");
    let mut out = format!("{}figure = [{list}]{}", &head[..start], &head[end..]);
    let mine: Vec<&str> = blocks.filter(|b| figures.iter().any(|f| b.contains(&format!("figure = \"{f}\"")))).collect();
    assert!(mine.len() >= min_expects, "{} expectations of these figures", mine.len());
    for b in mine {
        out.push_str("\n[[expect]]");
        out.push_str(b);
    }
    sb.write(name, &out)
}

/// The whole records of the segment files (`records-NNN.seg`) in a `.cache` directory, read by
/// the documented frame layout (`PCR1`, payload length u32 LE, key, checksum, payload): each as
/// (segment file, byte offset of its frame, payload). A torn tail ends a segment's list.
pub fn segment_records(cache: &Path) -> Vec<(PathBuf, usize, Vec<u8>)> {
    let mut files: Vec<PathBuf> =
        std::fs::read_dir(cache).map(|d| d.flatten().map(|e| e.path()).collect()).unwrap_or_default();
    files.retain(|p| p.extension().is_some_and(|e| e == "seg"));
    files.sort();
    let mut out = Vec::new();
    for f in files {
        let bytes = std::fs::read(&f).unwrap_or_default();
        let mut at = 0;
        while at + 40 <= bytes.len() && &bytes[at..at + 4] == b"PCR1" {
            let len = u32::from_le_bytes(bytes[at + 4..at + 8].try_into().unwrap()) as usize;
            if at + 40 + len > bytes.len() {
                break;
            }
            out.push((f.clone(), at, bytes[at + 40..at + 40 + len].to_vec()));
            at += 40 + len;
        }
    }
    out
}

/// Runs experiment `file` into the sandbox folder `out` with `threads` threads and returns the
/// output folder of experiment `name`; every expectation holds (exit status 0).
pub fn run_all_expectations_hold(sb: &Sandbox, file: &Path, out: &str, threads: &str, name: &str) -> PathBuf {
    let out = sb.path(out);
    let r = polycmc(&["run", file.to_str().unwrap(), "--out", out.to_str().unwrap(), "-q", "-j", threads]);
    assert!(r.status.success(), "{}\n{}", r.stdout_text(), r.stderr_text());
    out.join(name)
}

/// (figure, panel, quantity, value, reference) of every row of a figure run's data.csv.
pub fn figure_data(dir: &Path) -> Vec<(String, usize, String, f64, f64)> {
    csv_records(&dir.join("data.csv"))
        .into_iter()
        .map(|r| {
            let f = |c: &str| r[c].parse::<f64>().unwrap();
            (r["figure"].clone(), r["panel"].parse().unwrap(), r["quantity"].clone(), f("value"), f("reference"))
        })
        .collect()
}

/// (value, reference) of the row of `rows` ([`figure_data`]) for `figure`, `panel` and `quantity`.
pub fn figure_row(
    rows: &[(String, usize, String, f64, f64)],
    figure: &str,
    panel: usize,
    quantity: &str,
) -> (f64, f64) {
    let r = rows.iter().find(|r| r.0 == figure && r.1 == panel && r.2 == quantity);
    let r = r.unwrap_or_else(|| panic!("{figure} panel {panel} {quantity} missing"));
    (r.3, r.4)
}

/// Pixels of a decoded PNG within 2 of `rgb` in every channel (flat fills and key swatches).
pub fn pixels_of(png: &[u8], rgb: [f32; 3]) -> usize {
    let img = image::load_from_memory(png).unwrap().to_rgba8();
    let want = rgb.map(|c| (c * 255.0).round() as i32);
    img.pixels().filter(|p| (0..3).all(|k| (p.0[k] as i32 - want[k]).abs() <= 2)).count()
}
