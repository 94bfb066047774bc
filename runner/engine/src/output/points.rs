//! What is recorded of each point: its status after a run ([`PointStatus`], in `manifest.json`
//! and `points.csv`), its human-readable folder, and the `points.csv` index that maps folders to
//! point ids.
//!
//! A point's artefacts go to `<out>/<folder>/` with folder = zero-padded sweep index followed by
//! `-key=value` for each swept (varying) parameter that has a value at this point, e.g. `003-surface=cube-source_on=vertex`.
//! Characters other than ASCII letters, digits and `._+-=` become `_`; the name is cut at
//! [`MAX_FOLDER_LEN`] bytes. The index prefix alone makes folders unique within a sweep.

use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::canonical::cell_text;
use crate::config::{Experiment, ResolvedPoint};
use crate::error::{Error, Result};
#[cfg(test)]
use crate::output::table::to_csv;
use crate::output::table::{parse_cell, read_by_header, Table};
#[cfg(test)]
use crate::output::write_atomic;
use crate::output::AtomicFile;

/// How a point ended, written as `ok`, `cached`, `failed` or `interrupted` in manifest.json.
#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum PointOutcome {
    /// Computed in this run.
    Ok,
    /// Loaded from the cache.
    Cached,
    /// The kind returned an error or panicked, or its results could not be written.
    Failed,
    /// Not started, or killed at the end of the grace period, because the run was asked to stop
    /// (SIGTERM, SIGINT); a rerun computes it.
    Interrupted,
}

impl PointOutcome {
    /// The spelling used in manifest.json and points.csv.
    pub fn as_str(self) -> &'static str {
        match self {
            PointOutcome::Ok => "ok",
            PointOutcome::Cached => "cached",
            PointOutcome::Failed => "failed",
            PointOutcome::Interrupted => "interrupted",
        }
    }
}

impl std::str::FromStr for PointOutcome {
    type Err = ();
    /// Reads the spelling of [`PointOutcome::as_str`].
    fn from_str(s: &str) -> std::result::Result<PointOutcome, ()> {
        [PointOutcome::Ok, PointOutcome::Cached, PointOutcome::Failed, PointOutcome::Interrupted]
            .into_iter()
            .find(|o| o.as_str() == s)
            .ok_or(())
    }
}

/// Status of one point after a run (72 bytes: a run of 10⁶ points holds them all).
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct PointStatus {
    /// Sweep index.
    pub index: usize,
    /// Point id.
    pub id: Hex<8>,
    /// Cache key.
    pub key: Hex<16>,
    /// How the point ended.
    pub status: PointOutcome,
    /// Failure message.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub message: Option<String>,
    /// Wall time of the computation (of the original run, for cached points).
    pub seconds: f64,
}

impl PointStatus {
    /// The status of point `p`, cache key `key` (32 hex digits).
    pub fn new(p: &ResolvedPoint, key: &str, status: PointOutcome, message: Option<String>, seconds: f64) -> Self {
        let (id, key) = (hex(&p.id), hex(key));
        PointStatus { index: p.index, id, key, status, message, seconds }
    }
}

/// The bytes of `s`, an id or key this program made.
fn hex<const N: usize>(s: &str) -> Hex<N> {
    s.parse().unwrap_or_else(|e| panic!("{e}"))
}

/// `N` bytes written as `2N` lowercase hex digits (point ids and cache keys), held as bytes.
#[derive(Clone, Copy, PartialEq, Eq, Hash)]
pub struct Hex<const N: usize>(pub [u8; N]);

impl<const N: usize> std::fmt::Display for Hex<N> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        const DIGITS: &[u8; 16] = b"0123456789abcdef";
        let mut text = [0u8; 64];
        for (i, b) in self.0.iter().take(32).enumerate() {
            text[2 * i] = DIGITS[usize::from(b >> 4)];
            text[2 * i + 1] = DIGITS[usize::from(b & 15)];
        }
        f.write_str(std::str::from_utf8(&text[..2 * N.min(32)]).expect("hex digits are ASCII"))
    }
}

impl<const N: usize> std::fmt::Debug for Hex<N> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{self}")
    }
}

impl<const N: usize> std::str::FromStr for Hex<N> {
    type Err = String;
    /// Reads exactly `2N` hex digits.
    fn from_str(s: &str) -> std::result::Result<Self, String> {
        let bad = || format!("`{s}` is not {} hex digits", 2 * N);
        if s.len() != 2 * N || !s.is_ascii() {
            return Err(bad());
        }
        let mut out = [0u8; N];
        for (i, b) in out.iter_mut().enumerate() {
            *b = u8::from_str_radix(&s[2 * i..2 * i + 2], 16).map_err(|_| bad())?;
        }
        Ok(Hex(out))
    }
}

impl<const N: usize> Serialize for Hex<N> {
    fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        s.collect_str(self)
    }
}

impl<'de, const N: usize> Deserialize<'de> for Hex<N> {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
        let s = <std::borrow::Cow<'de, str>>::deserialize(d)?;
        s.parse().map_err(serde::de::Error::custom)
    }
}

/// Longest folder name (bytes), well inside every file system's 255.
pub const MAX_FOLDER_LEN: usize = 96;

/// Folder name of point `p` of a sweep of `total` points.
pub fn point_folder(p: &ResolvedPoint, total: usize) -> String {
    let width = total.saturating_sub(1).to_string().len().max(3);
    let mut s = format!("{:0width$}", p.index);
    for (k, v) in p.varying.iter().filter(|(_, v)| !cell_text(v).is_empty()) {
        s.push('-');
        s.push_str(&sanitize(k));
        s.push('=');
        s.push_str(&sanitize(&cell_text(v)));
    }
    if s.len() > MAX_FOLDER_LEN {
        s.truncate(MAX_FOLDER_LEN); // ASCII only after sanitize: any byte index is a char boundary.
    }
    s
}

fn sanitize(s: &str) -> String {
    s.chars().map(|c| if c.is_ascii_alphanumeric() || "._+-=".contains(c) { c } else { '_' }).collect()
}

/// File name in an experiment's output directory.
pub const POINTS_CSV: &str = "points.csv";

/// The columns before the swept parameters, in the order they are written.
const FIXED_COLUMNS: [&str; 4] = ["point", "id", "folder", "status"];

/// One line of `points.csv`.
#[derive(Debug, Clone, PartialEq)]
pub struct PointLine {
    /// Sweep index: column `point`.
    pub point: usize,
    /// Point id: `id`.
    pub id: String,
    /// Artefact folder (see [`point_folder`]): `folder`.
    pub folder: String,
    /// How the point ended: `status`.
    pub status: PointOutcome,
    /// The swept parameters' values, in [`PointsFile::swept`] order.
    pub values: Vec<String>,
}

/// `points.csv`: index, id, folder and status of every point run, then its swept values.
#[derive(Debug, Clone, PartialEq)]
pub struct PointsFile {
    /// Names of the swept (varying) parameters, the columns after the fixed ones.
    pub swept: Vec<String>,
    /// One line per point, in sweep order.
    pub lines: Vec<PointLine>,
}

impl PointsFile {
    /// The header: the fixed columns, then the swept parameters.
    pub fn columns(swept: &[String]) -> Vec<String> {
        FIXED_COLUMNS.iter().map(|c| c.to_string()).chain(swept.iter().cloned()).collect()
    }

    /// As a table of text cells, in the file's column order.
    pub fn to_table(&self) -> Table {
        let rows = self
            .lines
            .iter()
            .map(|l| {
                let fixed = [l.point.to_string(), l.id.clone(), l.folder.clone(), l.status.as_str().to_string()];
                fixed.into_iter().chain(l.values.iter().cloned()).collect()
            })
            .collect();
        Table { name: "points".into(), columns: PointsFile::columns(&self.swept), rows }
    }

    /// Writes `<out>/points.csv`.
    #[cfg(test)]
    pub fn write(&self, out: &Path) -> Result<()> {
        write_atomic(&out.join(POINTS_CSV), &to_csv(&self.to_table()))
    }

    /// Writes `<out>/points.csv` of experiment `exp` after the points in `statuses` ran, one line
    /// at a time.
    pub fn write_statuses(exp: &Experiment, statuses: &[PointStatus], out: &Path) -> Result<()> {
        let path = out.join(POINTS_CSV);
        let swept = exp.points.columns();
        let mut w =
            csv::WriterBuilder::new().terminator(csv::Terminator::Any(b'\n')).from_writer(AtomicFile::create(&path)?);
        let bad = |e: csv::Error| Error::io(&path, e);
        w.write_record(PointsFile::columns(swept)).map_err(bad)?;
        for s in statuses {
            let p = exp.points.get(s.index).expect("a point of this experiment");
            let fixed =
                [s.index.to_string(), s.id.to_string(), point_folder(&p, exp.points.len()), s.status.as_str().into()];
            w.write_record(fixed.into_iter().chain(p.varying.iter().map(|(_, v)| cell_text(v)))).map_err(bad)?;
        }
        w.into_inner().map_err(|e| Error::io(&path, e.into_error()))?.commit()
    }

    /// Reads `<out>/points.csv` of an experiment sweeping the parameters `swept`; `None` when the
    /// experiment has not run. A missing or unknown column, or a cell that does not parse, is an
    /// error naming the file and the column.
    pub fn read(out: &Path, swept: &[String]) -> Result<Option<PointsFile>> {
        let path = out.join(POINTS_CSV);
        if !path.is_file() {
            return Ok(None);
        }
        let rows = read_by_header(&path, &PointsFile::columns(swept))?;
        let mut lines = Vec::with_capacity(rows.len());
        for (k, mut r) in rows.into_iter().enumerate() {
            let line = k + 2; // 1-based, after the header
            let values = r.split_off(FIXED_COLUMNS.len());
            let [point, id, folder, status]: [String; 4] = r.try_into().expect("one cell per column");
            lines.push(PointLine {
                point: parse_cell(&path, line, FIXED_COLUMNS[0], &point)?,
                id,
                folder,
                status: parse_cell(&path, line, FIXED_COLUMNS[3], &status)?,
                values,
            });
        }
        Ok(Some(PointsFile { swept: swept.to_vec(), lines }))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn point(index: usize, varying: &[(&str, toml::Value)]) -> ResolvedPoint {
        ResolvedPoint {
            index,
            id: "abc".into(),
            canonical: toml::Table::new(),
            varying: varying.iter().map(|(k, v)| (k.to_string(), v.clone())).collect(),
            estimate: crate::kind::Estimate::small(),
        }
    }

    #[test]
    fn folders_read_like_the_sweep() {
        let p = point(3, &[("surface", "cube".into()), ("source_on", "vertex".into())]);
        assert_eq!(point_folder(&p, 12), "003-surface=cube-source_on=vertex");
        assert_eq!(point_folder(&point(7, &[("n", 15.into()), ("h", 0.5.into())]), 1500), "0007-n=15-h=0.5");
        let odd = point(0, &[("path", "a b/c:ä".into())]);
        assert_eq!(point_folder(&odd, 1), "000-path=a_b_c__");
        let long = point(1, &[("name", "x".repeat(300).into())]);
        assert_eq!(point_folder(&long, 2).len(), MAX_FOLDER_LEN);
    }

    /// points.csv is read by column name; a swept parameter the experiment does not sweep, or
    /// a fixed column gone, is an error naming the file and the column.
    #[test]
    fn points_csv_reads_back_by_name() {
        let d = std::env::temp_dir().join(format!("polycmc-points-{}", std::process::id()));
        std::fs::create_dir_all(&d).unwrap();
        let line = |point, status, n: &str| PointLine {
            point,
            id: format!("id{point}"),
            folder: format!("00{point}-n={n}"),
            status,
            values: vec![n.to_string()],
        };
        let f = PointsFile {
            swept: vec!["n".into()],
            lines: vec![line(0, PointOutcome::Ok, "3"), line(1, PointOutcome::Failed, "5")],
        };
        f.write(&d).unwrap();
        let text = std::fs::read_to_string(d.join(POINTS_CSV)).unwrap();
        assert_eq!(text, "point,id,folder,status,n\n0,id0,000-n=3,ok,3\n1,id1,001-n=5,failed,5\n");
        assert_eq!(PointsFile::read(&d, &f.swept).unwrap(), Some(f.clone()));
        let e = PointsFile::read(&d, &["m".to_string()]).unwrap_err().to_string();
        assert!(e.contains("points.csv") && e.contains("unknown column `n`"), "{e}");
        std::fs::write(d.join(POINTS_CSV), "n,folder,point,id\n3,a,0,x\n").unwrap();
        let e = PointsFile::read(&d, &f.swept).unwrap_err().to_string();
        assert!(e.contains("points.csv") && e.contains("missing column `status`"), "{e}");
        std::fs::write(d.join(POINTS_CSV), "status,n,folder,point,id\nlost,3,a,0,x\n").unwrap();
        let e = PointsFile::read(&d, &f.swept).unwrap_err().to_string();
        assert!(e.contains("line 2, column `status`"), "{e}");
        let _ = std::fs::remove_dir_all(&d);
    }
}
