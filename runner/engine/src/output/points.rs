//! Human-readable point folders and the `points.csv` index that maps them to point ids.
//!
//! A point's artefacts go to `<out>/<folder>/` with folder = zero-padded sweep index followed by
//! `-key=value` for each swept (varying) parameter that has a value at this point, e.g. `003-surface=cube-source_on=vertex`.
//! Characters other than ASCII letters, digits and `._+-=` become `_`; the name is cut at
//! [`MAX_FOLDER_LEN`] bytes. The index prefix alone makes folders unique within a sweep.

use std::path::Path;

use crate::canonical::cell_text;
use crate::config::{Experiment, ResolvedPoint};
use crate::error::Result;
use crate::exec::PointStatus;
use crate::output::table::{to_csv, Table};
use crate::output::write_atomic;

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

/// Writes `<out>/points.csv`: index, id, folder, status and the swept values of every point run.
pub fn write_points_csv(exp: &Experiment, out: &Path, statuses: &[PointStatus]) -> Result<()> {
    let mut columns: Vec<String> = ["point", "id", "folder", "status"].map(String::from).to_vec();
    if let Some(p) = exp.points.first() {
        columns.extend(p.varying.iter().map(|(k, _)| k.clone()));
    }
    let rows = statuses
        .iter()
        .map(|s| {
            let p = &exp.points[s.index];
            let mut r = vec![
                s.index.to_string(),
                s.id.clone(),
                point_folder(p, exp.points.len()),
                s.status.as_str().to_string(),
            ];
            r.extend(p.varying.iter().map(|(_, v)| cell_text(v)));
            r
        })
        .collect();
    let t = Table { name: "points".into(), columns, rows };
    write_atomic(&out.join("points.csv"), &to_csv(&t))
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
}
