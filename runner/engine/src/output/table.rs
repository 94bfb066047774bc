//! Result tables: rows of all points assembled in sweep order, written as CSV with a stable
//! column order (`point`, then the swept and derived parameters, then the kind's columns in
//! order of first appearance).

use std::path::Path;

use crate::canonical::{cell_text, format_float};
use crate::config::ResolvedPoint;
use crate::error::{Error, Result};
#[cfg(test)]
use crate::kind::PointOutput;
use crate::kind::Value;
use crate::output::{write_atomic, AtomicFile};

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

/// A row's cells in the order their columns are registered: `point`, the swept and derived values,
/// then the kind's cells (a kind's cell of a swept name replaces the swept value in place).
fn row_cells(point: &ResolvedPoint, row: &crate::kind::Row) -> Vec<(String, String)> {
    let mut cells: Vec<(String, String)> = vec![("point".into(), point.index.to_string())];
    cells.extend(point.varying.iter().map(|(k, v)| (k.clone(), cell_text(v))));
    for (k, v) in &row.0 {
        match cells.iter_mut().find(|(c, _)| c == k) {
            Some(cell) => cell.1 = value_text(v),
            None => cells.push((k.clone(), value_text(v))),
        }
    }
    cells
}

/// Assembles every table from the points that succeeded, in sweep order, in memory: the
/// reference [`TableStream`] is tested against.
#[cfg(test)]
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
                push_row(t, row_cells(point, row));
            }
        }
    }
    tables
}

#[cfg(test)]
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

/// Columns that time the computation instead of describing its result.
pub const TIMING_COLUMNS: [&str; 1] = ["seconds"];

/// Name of the table (and CSV) the timing columns move to; never compared with a baseline.
pub const TIMINGS_TABLE: &str = "timings";

/// The tables of a run written as the points' rows arrive in sweep order, each row on disk at
/// once (memory holds the column names, not the rows). The bytes are those of [`assemble`]d tables
/// written by [`write_csv`], with the timing columns moved to the `timings` table
/// (`table, point, seconds` per row of every table that has a timing column).
///
/// A table's rows go to a temporary body file with the columns known so far; columns a later row
/// adds are appended (as in [`assemble`]), and the earlier rows are padded with empty cells when
/// the table is finished. [`TableStream::finish`] writes each `<name>.csv` atomically.
pub struct TableStream {
    dir: std::path::PathBuf,
    tables: Vec<StreamedTable>,
}

struct StreamedTable {
    name: String,
    columns: Vec<String>,
    body: csv::Writer<AtomicFile>,
    /// Whether a column was added after the first row was written (the body then needs padding).
    grown: bool,
    rows: u64,
    /// The columns the kind wrote (not the point's and swept ones), in order of appearance.
    written: Vec<String>,
    /// The timing cells of every row (`point`, `seconds`), and whether any row had one.
    timings: csv::Writer<AtomicFile>,
    timed: bool,
}

fn csv_writer<W: std::io::Write>(w: W) -> csv::Writer<W> {
    csv::WriterBuilder::new().terminator(csv::Terminator::Any(b'\n')).flexible(true).from_writer(w)
}

impl TableStream {
    /// A stream of tables into `dir`.
    pub fn new(dir: &Path) -> TableStream {
        TableStream { dir: dir.to_path_buf(), tables: Vec::new() }
    }

    /// Appends the rows point `point` wrote.
    pub fn push(&mut self, point: &ResolvedPoint, tables: &[(String, Vec<crate::kind::Row>)]) -> Result<()> {
        for (name, rows) in tables {
            let t = match self.tables.iter().position(|t| &t.name == name) {
                Some(i) => &mut self.tables[i],
                None => {
                    let scratch = |what: &str| AtomicFile::create(&self.dir.join(format!("{name}.{what}")));
                    self.tables.push(StreamedTable {
                        name: name.clone(),
                        columns: Vec::new(),
                        body: csv_writer(scratch("rows")?),
                        grown: false,
                        rows: 0,
                        written: Vec::new(),
                        timings: csv_writer(scratch("timings")?),
                        timed: false,
                    });
                    self.tables.last_mut().expect("just pushed")
                }
            };
            for row in rows {
                for (k, _) in &row.0 {
                    if !t.written.contains(k) {
                        t.written.push(k.clone());
                    }
                }
                t.push(row_cells(point, row))?;
            }
        }
        Ok(())
    }

    /// Each table with one row holding every column the kind wrote in it (for
    /// `config::columns::undeclared`).
    pub fn written(&self) -> Vec<(String, Vec<crate::kind::Row>)> {
        let row = |cols: &[String]| crate::kind::Row(cols.iter().map(|c| (c.clone(), Value::Int(0))).collect());
        self.tables.iter().map(|t| (t.name.clone(), vec![row(&t.written)])).collect()
    }

    /// Writes every table (and `timings` if a table has a timing column); returns the names of
    /// the result tables in order of first appearance.
    pub fn finish(self) -> Result<Vec<String>> {
        use std::io::Write;
        let mut names = Vec::new();
        let mut timing_bodies = Vec::new();
        for t in self.tables {
            let body = t.body.into_inner().map_err(|e| Error::Other(format!("table `{}`: {e}", t.name)))?;
            let path = self.dir.join(format!("{}.csv", t.name));
            let body_path = body.into_temporary()?;
            let written = write_with_header(&path, &t.columns, &body_path, t.grown);
            let _ = std::fs::remove_file(&body_path);
            written?;
            let timings = t.timings.into_inner().map_err(|e| Error::Other(format!("table `{}`: {e}", t.name)))?;
            if t.timed {
                timing_bodies.push(timings.into_temporary()?);
            }
            names.push(t.name);
        }
        if !timing_bodies.is_empty() {
            let path = self.dir.join(format!("{TIMINGS_TABLE}.csv"));
            let header: Vec<String> = ["table", "point"].into_iter().chain(TIMING_COLUMNS).map(String::from).collect();
            let mut file = AtomicFile::create(&path)?;
            file.write_all(&record_bytes(&header)).map_err(|e| file.fail(e))?;
            for b in &timing_bodies {
                let copied = std::fs::File::open(b).and_then(|mut f| std::io::copy(&mut f, &mut file));
                let _ = std::fs::remove_file(b);
                copied.map_err(|e| Error::io(&path, e))?;
            }
            file.commit()?;
        }
        Ok(names)
    }
}

/// The CSV bytes of one record (as [`to_csv`] writes it).
fn record_bytes(cells: &[String]) -> Vec<u8> {
    let mut w = csv_writer(Vec::new());
    w.write_record(cells).expect("in-memory write");
    w.into_inner().expect("in-memory flush")
}

/// Writes `path`: the header `columns`, then the rows of the CSV file `body`, each padded with
/// empty cells to the header's length if `pad` (rows written before a column was added).
fn write_with_header(path: &Path, columns: &[String], body: &Path, pad: bool) -> Result<()> {
    use std::io::Write;
    let mut file = AtomicFile::create(path)?;
    file.write_all(&record_bytes(columns)).map_err(|e| file.fail(e))?;
    if pad {
        let mut w = csv_writer(file);
        let copied = (|| -> std::result::Result<(), csv::Error> {
            let mut r = csv::ReaderBuilder::new().has_headers(false).flexible(true).from_path(body)?;
            let mut rec = csv::StringRecord::new();
            while r.read_record(&mut rec)? {
                let missing = columns.len().saturating_sub(rec.len());
                w.write_record(rec.iter().chain(std::iter::repeat_n("", missing)))?;
            }
            Ok(())
        })();
        copied.map_err(|e| Error::io(path, e))?;
        file = w.into_inner().map_err(|e| Error::io(path, e.into_error()))?;
    } else {
        let copied = std::fs::File::open(body).and_then(|mut f| std::io::copy(&mut f, &mut file));
        copied.map_err(|e| Error::io(path, e))?;
    }
    file.commit()
}

impl StreamedTable {
    /// Writes one row given as (column, text) cells in the order [`assemble`] registers them.
    fn push(&mut self, cells: Vec<(String, String)>) -> Result<()> {
        let mut timing = None;
        for (k, _) in &cells {
            if TIMING_COLUMNS.contains(&k.as_str()) {
                continue;
            }
            if !self.columns.contains(k) {
                self.columns.push(k.clone());
                self.grown |= self.rows > 0;
            }
        }
        let mut row = vec![String::new(); self.columns.len()];
        let mut point = String::new();
        for (k, v) in cells {
            if TIMING_COLUMNS.contains(&k.as_str()) {
                timing = Some(v);
                continue;
            }
            if k == "point" {
                point.clone_from(&v);
            }
            let i = self.columns.iter().position(|c| *c == k).expect("column registered");
            row[i] = v;
        }
        let bad = |e: csv::Error| Error::Other(format!("table `{}`: {e}", self.name));
        self.body.write_record(&row).map_err(bad)?;
        self.timed |= timing.is_some();
        self.timings.write_record([self.name.as_str(), &point, timing.as_deref().unwrap_or("")]).map_err(bad)?;
        self.rows += 1;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kind::Row;

    /// The timing columns moved out of in-memory tables: the reference of the stream's timings.
    fn split_timings(mut tables: Vec<Table>) -> (Vec<Table>, Option<Table>) {
        let mut timings =
            Table { name: TIMINGS_TABLE.into(), columns: vec!["table".into(), "point".into()], rows: Vec::new() };
        for t in &mut tables {
            for name in TIMING_COLUMNS {
                let Some(c) = t.column(name) else { continue };
                if !timings.columns.iter().any(|x| x == name) {
                    timings.columns.push(name.to_string());
                }
                let point = t.column("point");
                for row in &mut t.rows {
                    let p = point.map(|p| row[p].clone()).unwrap_or_default();
                    timings.rows.push(vec![t.name.clone(), p, row.remove(c)]);
                }
                t.columns.remove(c);
            }
        }
        let any = !timings.rows.is_empty();
        (tables, any.then_some(timings))
    }

    fn point(index: usize, n: i64) -> ResolvedPoint {
        ResolvedPoint {
            index,
            id: format!("id{index}"),
            canonical: toml::Table::new(),
            varying: vec![("n".into(), toml::Value::Integer(n))],
            estimate: crate::kind::Estimate::small(),
        }
    }

    /// Streamed tables are byte for byte the in-memory assembly written by `to_csv`: columns
    /// added by later rows (earlier rows padded), a row key overriding a swept one, timing
    /// columns moved to `timings` (rows before the first timed one included), quoting, a table
    /// some points do not write.
    #[test]
    fn streamed_tables_are_the_assembled_ones() {
        let out = |i: usize| {
            let mut o = PointOutput::default();
            let mut r = Row::new().float("x", i as f64 * 0.1).text("s", "a,\"b\"\nc");
            if i >= 2 {
                r = r.int("late", i as i64);
            }
            if i % 2 == 1 {
                r = r.float("seconds", 0.25 * i as f64);
            }
            if i == 3 {
                r = r.int("n", 99);
            }
            o.push("values", r.clone());
            o.push("values", Row::new().float("x", -0.0));
            if i > 0 {
                o.push("other", Row::new().bool("b", i.is_multiple_of(2)));
            }
            o
        };
        let points: Vec<ResolvedPoint> = (0..5).map(|i| point(i, 10 + i as i64)).collect();
        let outputs: Vec<PointOutput> = (0..5).map(out).collect();
        let pairs: Vec<(&ResolvedPoint, &PointOutput)> = points.iter().zip(&outputs).collect();
        let (tables, timings) = split_timings(assemble(&pairs));
        let dir = std::env::temp_dir().join(format!("polycmc-stream-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        let mut stream = TableStream::new(&dir);
        for (p, o) in &pairs {
            stream.push(p, &o.tables).unwrap();
        }
        let names = stream.finish().unwrap();
        assert_eq!(names, ["values", "other"]);
        for t in tables.iter().chain(&timings) {
            let written = std::fs::read(dir.join(format!("{}.csv", t.name))).unwrap();
            assert_eq!(String::from_utf8(written).unwrap(), String::from_utf8(to_csv(t)).unwrap(), "{}", t.name);
        }
        assert!(timings.is_some());
        let left: Vec<_> = std::fs::read_dir(&dir).unwrap().map(|e| e.unwrap().file_name()).collect();
        assert_eq!(left.len(), 3, "no scratch file left: {left:?}");
        let _ = std::fs::remove_dir_all(&dir);
    }
}
