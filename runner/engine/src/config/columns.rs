//! Column names checked before any work: every table and column that a plot, an `[[expect]]` or
//! `[checks]` names must be one the kind declares ([`crate::kind::ExperimentKind::tables`]) or
//! one the engine adds to every table (`point`, the swept and derived parameters). A kind that
//! declares nothing is checked only after the run.

use std::path::Path;

use super::model::RawFile;
use super::spans::SpanIndex;
use crate::catalogue::DynKind;
use crate::error::{Error, Result};
use crate::kind::TableDoc;

/// The tables of an experiment as validation sees them.
struct Known {
    tables: Vec<TableDoc>,
    /// Columns every table has: `point`, then the swept and derived names.
    common: Vec<String>,
}

impl Known {
    fn table(&self, name: &str) -> std::result::Result<&TableDoc, String> {
        self.tables.iter().find(|t| t.name == name).ok_or_else(|| {
            let names: Vec<&str> = self.tables.iter().map(|t| t.name).collect();
            format!("no table `{name}` (this kind writes: {})", names.join(", "))
        })
    }
    fn has(&self, t: &TableDoc, column: &str) -> bool {
        self.common.iter().any(|c| c == column) || t.columns.iter().any(|c| c.name == column)
    }
    fn column(&self, t: &TableDoc, column: &str) -> std::result::Result<(), String> {
        if self.has(t, column) {
            return Ok(());
        }
        let mut all: Vec<&str> = self.common.iter().map(String::as_str).collect();
        all.extend(t.columns.iter().map(|c| c.name).filter(|c| !self.common.iter().any(|k| k == c)));
        Err(format!("table `{}` has no column `{column}` (columns: {})", t.name, all.join(", ")))
    }
    fn in_any_table(&self, column: &str) -> std::result::Result<(), String> {
        if self.tables.iter().any(|t| self.has(t, column)) {
            Ok(())
        } else {
            Err(format!("no table of this kind has a column `{column}` (see `polycmc list KIND`)"))
        }
    }
}

/// Checks the column names of plots, expectations and checks of one experiment.
pub(crate) fn check(path: &Path, raw: &RawFile, spans: &SpanIndex, kind: &dyn DynKind, swept: &[String]) -> Result<()> {
    check_plot_shapes(path, raw, spans)?;
    let tables = kind.tables();
    if tables.is_empty() {
        return Ok(());
    }
    let mut common = vec!["point".to_string()];
    for k in swept {
        if !common.contains(k) {
            common.push(k.clone());
        }
    }
    let known = Known { tables, common };
    let fail = |key: String, m: String| Error::config(path, spans.line_col(&key), Some(key), m);
    for (i, p) in raw.plots.iter().enumerate() {
        let at = |f: &str| format!("plots[{i}].{f}");
        let t = known.table(&p.table).map_err(|m| fail(at("table"), m))?;
        known.column(t, &p.x).map_err(|m| fail(at("x"), m))?;
        known.column(t, &p.y).map_err(|m| fail(at("y"), m))?;
        for (j, s) in p.series_columns().iter().enumerate() {
            let key = if p.series_is_list() { format!("plots[{i}].series[{j}]") } else { at("series") };
            known.column(t, s).map_err(|m| fail(key, m))?;
        }
        if let Some(c) = &p.color {
            known.column(t, c).map_err(|m| fail(at("color"), m))?;
        }
        for k in p.filter.keys() {
            known.column(t, k).map_err(|m| fail(format!("plots[{i}].where.{k}"), m))?;
        }
        for (j, r) in p.reference.iter().enumerate() {
            if let Some(c) = &r.column {
                known.column(t, c).map_err(|m| fail(format!("plots[{i}].reference[{j}].column"), m))?;
            }
        }
    }
    for (i, e) in raw.expect.iter().enumerate() {
        let t = known.table(&e.table).map_err(|m| fail(format!("expect[{i}].table"), m))?;
        known.column(t, &e.column).map_err(|m| fail(format!("expect[{i}].column"), m))?;
        for k in e.filter.keys() {
            known.column(t, k).map_err(|m| fail(format!("expect[{i}].where.{k}"), m))?;
        }
    }
    for (j, t) in raw.checks.tables.iter().enumerate() {
        known.table(t).map_err(|m| fail(format!("checks.tables[{j}]"), m))?;
    }
    for c in raw.checks.columns.keys() {
        known.in_any_table(c).map_err(|m| fail(format!("checks.columns.{c}"), m))?;
    }
    for (j, c) in raw.checks.ignore.iter().enumerate() {
        known.in_any_table(c).map_err(|m| fail(format!("checks.ignore[{j}]"), m))?;
    }
    Ok(())
}

/// Axis ranges and reference lines that can be drawn.
fn check_plot_shapes(path: &Path, raw: &RawFile, spans: &SpanIndex) -> Result<()> {
    let fail = |key: String, m: &str| Error::config(path, spans.line_col(&key), Some(key), m);
    for (i, p) in raw.plots.iter().enumerate() {
        for (axis, range, log) in [("x", p.x_range, p.x_log), ("y", p.y_range, p.y_log)] {
            if let Some([a, b]) = range {
                if !(a.is_finite() && b.is_finite() && a < b) || (log && !(a > 0.0)) {
                    let why = if log { "needs finite 0 < min < max on a log axis" } else { "needs finite min < max" };
                    return Err(fail(format!("plots[{i}].{axis}_range"), why));
                }
            }
        }
        for (j, r) in p.reference.iter().enumerate() {
            let key = format!("plots[{i}].reference[{j}]");
            if r.kinds_given() != 1 {
                return Err(fail(key, "a reference needs exactly one of `y`, `x`, `column`, `slope`"));
            }
            if r.slope.is_some() && !(p.x_log && p.y_log) {
                return Err(fail(key, "a slope triangle needs x_log = true and y_log = true"));
            }
        }
    }
    Ok(())
}

/// Columns a point produced that its kind does not declare (a declaration out of date), as
/// `table.column` names; empty for undeclared kinds.
pub fn undeclared(kind: &dyn DynKind, produced: &[(String, Vec<crate::kind::Row>)]) -> Vec<String> {
    let tables = kind.tables();
    if tables.is_empty() {
        return Vec::new();
    }
    let mut out = Vec::new();
    for (name, rows) in produced {
        let Some(t) = tables.iter().find(|t| t.name == name) else {
            out.push(format!("{name} (table)"));
            continue;
        };
        for row in rows {
            for (c, _) in &row.0 {
                let entry = format!("{name}.{c}");
                if !t.columns.iter().any(|d| d.name == c) && !out.contains(&entry) {
                    out.push(entry);
                }
            }
        }
    }
    out
}
