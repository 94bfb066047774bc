//! Result tables: rows of all points assembled in sweep order, written as CSV with a stable
//! column order (`point`, then the swept and derived parameters, then the kind's columns in
//! order of first appearance).

use std::path::Path;

use crate::canonical::{cell_text, format_float};
use crate::config::ResolvedPoint;
use crate::error::{Error, Result};
use crate::kind::{PointOutput, Value};
use crate::output::write_atomic;

/// A table of text cells (the CSV content).
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    /// Table name (file stem).
    pub name: String,
    /// Header.
    pub columns: Vec<String>,
    /// Rows, each with one cell per column ("" where a row lacks the column).
    pub rows: Vec<Vec<String>>,
}

impl Table {
    /// Index of a column.
    pub fn column(&self, name: &str) -> Option<usize> {
        self.columns.iter().position(|c| c == name)
    }
    /// Numeric value of a cell, if it parses.
    pub fn number(&self, row: usize, col: usize) -> Option<f64> {
        parse_number(&self.rows[row][col])
    }
}

/// Parses a cell written by [`format_float`] or as an integer.
pub fn parse_number(s: &str) -> Option<f64> {
    match s {
        "NaN" => Some(f64::NAN),
        "inf" => Some(f64::INFINITY),
        "-inf" => Some(f64::NEG_INFINITY),
        _ => s.parse().ok(),
    }
}

/// Text of a kind's cell.
pub fn value_text(v: &Value) -> String {
    match v {
        Value::Int(i) => i.to_string(),
        Value::Float(x) => format_float(*x),
        Value::Text(s) => s.clone(),
        Value::Bool(b) => b.to_string(),
    }
}

/// Assembles every table from the points that succeeded, in sweep order. The result depends only
/// on the set of (point, output) pairs, so sharded and resumed runs give identical tables.
pub fn assemble(points: &[(&ResolvedPoint, &PointOutput)]) -> Vec<Table> {
    let mut tables: Vec<Table> = Vec::new();
    let mut sorted: Vec<_> = points.to_vec();
    sorted.sort_by_key(|(p, _)| p.index);
    for (point, output) in sorted {
        for (name, rows) in &output.tables {
            let t = match tables.iter().position(|t| &t.name == name) {
                Some(i) => &mut tables[i],
                None => {
                    tables.push(Table { name: name.clone(), columns: Vec::new(), rows: Vec::new() });
                    tables.last_mut().expect("just pushed")
                }
            };
            for row in rows {
                let mut cells: Vec<(String, String)> = vec![("point".into(), point.index.to_string())];
                cells.extend(point.varying.iter().map(|(k, v)| (k.clone(), cell_text(v))));
                for (k, v) in &row.0 {
                    match cells.iter_mut().find(|(c, _)| c == k) {
                        Some(cell) => cell.1 = value_text(v),
                        None => cells.push((k.clone(), value_text(v))),
                    }
                }
                push_row(t, cells);
            }
        }
    }
    tables
}

fn push_row(t: &mut Table, cells: Vec<(String, String)>) {
    for (k, _) in &cells {
        if !t.columns.contains(k) {
            t.columns.push(k.clone());
            for r in &mut t.rows {
                r.push(String::new());
            }
        }
    }
    let mut row = vec![String::new(); t.columns.len()];
    for (k, v) in cells {
        let i = t.column(&k).expect("column registered");
        row[i] = v;
    }
    t.rows.push(row);
}

/// CSV bytes of a table (one header, `\n` line ends, minimal quoting).
pub fn to_csv(t: &Table) -> Vec<u8> {
    let mut w = csv::WriterBuilder::new().terminator(csv::Terminator::Any(b'\n')).from_writer(Vec::new());
    w.write_record(&t.columns).expect("in-memory write");
    for r in &t.rows {
        w.write_record(r).expect("in-memory write");
    }
    w.into_inner().expect("in-memory flush")
}

/// Writes `<dir>/<name>.csv` atomically.
pub fn write_csv(dir: &Path, t: &Table) -> Result<()> {
    write_atomic(&dir.join(format!("{}.csv", t.name)), &to_csv(t))
}

/// Reads a CSV table written by [`write_csv`].
pub fn read_csv(path: &Path) -> Result<Table> {
    let mut r = csv::ReaderBuilder::new().from_path(path).map_err(|e| Error::io(path, e))?;
    let columns = r.headers().map_err(|e| Error::io(path, e))?.iter().map(String::from).collect();
    let rows = r
        .records()
        .map(|rec| rec.map(|rec| rec.iter().map(String::from).collect()))
        .collect::<std::result::Result<Vec<Vec<String>>, _>>()
        .map_err(|e| Error::io(path, e))?;
    let name = path.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
    Ok(Table { name, columns, rows })
}

/// Reads a CSV file the run itself writes (`points.csv`, `expectations.csv`) by header name: its
/// columns must be exactly `expected`, in any order — a missing or an unknown column is an
/// error naming the file and the column, so that a column added by the writer can never shift
/// what a reader takes from a row. Returns the rows with their cells in `expected`'s order.
pub fn read_by_header(path: &Path, expected: &[String]) -> Result<Vec<Vec<String>>> {
    let t = read_csv(path)?;
    let bad = |m: String| Error::Io { path: path.to_path_buf(), message: m };
    if let Some(c) = t.columns.iter().find(|c| !expected.contains(c)) {
        return Err(bad(format!("unknown column `{c}` (expected the columns {})", expected.join(", "))));
    }
    let at: Vec<usize> = expected
        .iter()
        .map(|c| t.column(c).ok_or_else(|| bad(format!("missing column `{c}`"))))
        .collect::<Result<_>>()?;
    Ok(t.rows.iter().map(|r| at.iter().map(|&i| r[i].clone()).collect()).collect())
}

/// A cell of a run file parsed as `T`, or an error naming the file, the line and the column.
pub fn parse_cell<T: std::str::FromStr>(path: &Path, line: usize, column: &str, cell: &str) -> Result<T> {
    cell.parse().map_err(|_| Error::Io {
        path: path.to_path_buf(),
        message: format!("line {line}, column `{column}`: cannot read `{cell}`"),
    })
}
