//! Baselines and references: `check` compares tables with `results/baselines/<name>/` under
//! the file's tolerances; `bless` writes them (only when asked); `[[expect]]` entries compare
//! cells with independent reference values on every run.

use std::path::Path;

use crate::canonical::cell_text;
use crate::config::model::{ChecksSpec, ExpectSpec, Tolerance};
use crate::error::Result;
use crate::output::expectations::ExpectOutcome;
use crate::output::table::{parse_number, read_csv, write_csv, Table};

/// One cell (or structural) difference.
#[derive(Debug, Clone, PartialEq)]
pub struct Difference {
    /// Table.
    pub table: String,
    /// Readable description.
    pub message: String,
}

/// Compares `tables` with the baseline directory; returns all differences.
pub fn compare(tables: &[Table], dir: &Path, checks: &ChecksSpec) -> Vec<Difference> {
    let mut diffs = Vec::new();
    let selected: Vec<&Table> =
        tables.iter().filter(|t| checks.tables.is_empty() || checks.tables.contains(&t.name)).collect();
    for want in &checks.tables {
        if !tables.iter().any(|t| &t.name == want) {
            diffs.push(Difference {
                table: want.clone(),
                message: "listed in checks.tables but not produced by this run".into(),
            });
        }
    }
    for t in selected {
        let path = dir.join(format!("{}.csv", t.name));
        match read_csv(&path) {
            Ok(base) => diffs.extend(compare_table(t, &base, checks)),
            Err(_) => diffs.push(Difference {
                table: t.name.clone(),
                message: format!("no baseline at {} (run `polycmc bless` to create it)", path.display()),
            }),
        }
    }
    diffs
}

fn compare_table(new: &Table, base: &Table, checks: &ChecksSpec) -> Vec<Difference> {
    let d = |m: String| Difference { table: new.name.clone(), message: m };
    let compared: Vec<&String> = base.columns.iter().filter(|c| !checks.ignore.contains(c)).collect();
    let mut out = Vec::new();
    for c in &compared {
        if new.column(c).is_none() {
            out.push(d(format!("column `{c}` is in the baseline but missing now")));
        }
    }
    for c in &new.columns {
        if base.column(c).is_none() && !checks.ignore.contains(c) {
            out.push(d(format!("column `{c}` is new (not in the baseline)")));
        }
    }
    if new.rows.len() != base.rows.len() {
        out.push(d(format!("{} rows now, {} in the baseline", new.rows.len(), base.rows.len())));
    }
    for (r, (nr, br)) in new.rows.iter().zip(&base.rows).enumerate() {
        for c in &compared {
            let (Some(ni), Some(bi)) = (new.column(c), base.column(c)) else { continue };
            let tol = checks.columns.get(*c).copied().unwrap_or(checks.default);
            if let Some(m) = compare_cell(&nr[ni], &br[bi], tol) {
                out.push(d(format!("row {r}, column `{c}`: {m}")));
            }
        }
    }
    out
}

/// Integers, strings and booleans must match exactly; floats within `tol`.
fn compare_cell(new: &str, base: &str, tol: Tolerance) -> Option<String> {
    if new == base {
        return None;
    }
    let is_int = |s: &str| !s.is_empty() && s.trim_start_matches('-').chars().all(|c| c.is_ascii_digit());
    match (parse_number(new), parse_number(base)) {
        (Some(a), Some(b)) if !(is_int(new) && is_int(base)) => {
            if tol.accepts(a, b) {
                None
            } else {
                Some(format!(
                    "{new} vs baseline {base} (|Δ| = {:.3e} > abs {:e} + rel {:e}·|baseline|)",
                    (a - b).abs(),
                    tol.abs,
                    tol.rel
                ))
            }
        }
        _ => Some(format!("`{new}` vs baseline `{base}` (exact match required)")),
    }
}

/// Writes every table as the new baseline.
pub fn bless(tables: &[Table], dir: &Path) -> Result<()> {
    for t in tables {
        write_csv(dir, t)?;
    }
    Ok(())
}

/// Evaluates every expectation on every row it selects. `overrides` are the run's `--set`
/// arguments: an expectation whose `where` selects no row under them does not apply (reported
/// with the reason); without overrides a `where` that selects nothing is a failure.
pub fn evaluate_expectations(tables: &[Table], expects: &[ExpectSpec], overrides: &[String]) -> Vec<ExpectOutcome> {
    let mut out = Vec::new();
    for (i, e) in expects.iter().enumerate() {
        let fail =
            |m: String| ExpectOutcome { index: i, row: None, point: None, ok: false, applicable: true, message: m };
        let under = || overrides.iter().map(|o| format!("--set {o}")).collect::<Vec<_>>().join(" ");
        let not_applicable = |why: String| ExpectOutcome {
            index: i,
            row: None,
            point: None,
            ok: true,
            applicable: false,
            message: format!("expect[{i}]: not applicable: {why} under {}", under()),
        };
        // What the points did not write: a failure of the file as it stands, but only "not
        // applicable" when overrides removed the points that write it.
        let missing = |failure: String, what: String| match overrides.is_empty() {
            true => fail(format!("expect[{i}]: {failure}")),
            false => not_applicable(format!("no point under the overrides wrote {what}")),
        };
        let Some(t) = tables.iter().find(|t| t.name == e.table) else {
            out.push(missing(format!("no table `{}`", e.table), format!("table `{}`", e.table)));
            continue;
        };
        let Some(c) = t.column(&e.column) else {
            let what = format!("column `{}` of table `{}`", e.column, e.table);
            out.push(missing(format!("table `{}` has no column `{}`", e.table, e.column), what));
            continue;
        };
        let filters: Option<Vec<(usize, String)>> =
            e.filter.iter().map(|(k, v)| t.column(k).map(|c| (c, cell_text(v)))).collect();
        let Some(filters) = filters else {
            let failure = format!("a `where` column is not in table `{}`", e.table);
            out.push(missing(failure, format!("every `where` column of table `{}`", e.table)));
            continue;
        };
        let rows: Vec<usize> =
            (0..t.rows.len()).filter(|&r| filters.iter().all(|(c, v)| &t.rows[r][*c] == v)).collect();
        if rows.is_empty() && !overrides.is_empty() {
            let filter = cell_text(&toml::Value::Table(e.filter.clone()));
            out.push(not_applicable(format!("no row of `{}` matches where {filter}", e.table)));
        } else if rows.is_empty() {
            out.push(fail(format!("expect[{i}]: no row of `{}` matches {:?}", e.table, e.filter)));
        }
        for r in rows {
            let mut outcome = check_expect(i, e, &t.rows[r][c]);
            outcome.row = Some(r);
            outcome.point = t.column("point").map(|p| t.rows[r][p].clone());
            out.push(outcome);
        }
    }
    out
}

fn check_expect(i: usize, e: &ExpectSpec, cell: &str) -> ExpectOutcome {
    let reason = e.reason.as_deref().map(|r| format!(" [{r}]")).unwrap_or_default();
    let filter = if e.filter.is_empty() {
        String::new()
    } else {
        format!(" where {}", cell_text(&toml::Value::Table(e.filter.clone())))
    };
    let what = format!("{}.{}{filter}", e.table, e.column);
    let ok = match (crate::sweep::numeric(&e.value), parse_number(cell)) {
        (Some(want), Some(got)) => Tolerance { abs: e.abs, rel: e.rel }.accepts(got, want),
        _ => cell_text(&e.value) == cell,
    };
    let message =
        format!("{what}: {cell} vs reference {} (abs {:e}, rel {:e}){reason}", cell_text(&e.value), e.abs, e.rel);
    ExpectOutcome { index: i, row: None, point: None, ok, applicable: true, message }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cell_comparison_rules() {
        let tol = Tolerance { abs: 1e-9, rel: 0.0 };
        assert_eq!(compare_cell("1.0", "1.0000000001", tol), None);
        assert!(compare_cell("1.0", "1.1", tol).is_some());
        assert!(compare_cell("3", "4", Tolerance { abs: 10.0, rel: 0.0 }).is_some(), "integers are exact");
        assert!(compare_cell("a", "b", tol).is_some());
        assert_eq!(compare_cell("NaN", "NaN", tol), None);
    }
}
