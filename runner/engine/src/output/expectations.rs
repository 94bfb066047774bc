//! `expectations.csv`: one line per `[[expect]]` and matched row — which expectation, the row's
//! `point`, the row in the table, whether it holds and the comparison. Written by every run,
//! check and merge, read by the report, both through [`ExpectOutcome`] and by header name.

use std::path::Path;

use crate::error::Result;
use crate::output::table::{parse_cell, read_by_header, to_csv, Table};
use crate::output::write_atomic;

/// File name in an experiment's output directory.
pub const EXPECTATIONS_CSV: &str = "expectations.csv";

/// The `ok` cell of an expectation that does not apply.
const NOT_APPLICABLE: &str = "n/a";

/// The columns, in the order they are written.
const COLUMNS: [&str; 5] = ["expect", "point", "row", "ok", "detail"];

/// Result of one `[[expect]]` on one row: one line of `expectations.csv`.
#[derive(Debug, Clone, PartialEq)]
pub struct ExpectOutcome {
    /// Which expectation (0-based, in file order): column `expect`.
    pub index: usize,
    /// The matched row (0-based, in the table's CSV order), `None` if none matched: `row`.
    pub row: Option<usize>,
    /// That row's `point` (sweep index), if the table has one: `point`.
    pub point: Option<String>,
    /// Passed? (`true` for one that does not apply, which fails nothing.)
    pub ok: bool,
    /// Whether it applies: `false` when overrides left no row, column or table it reads. With
    /// `ok`, column `ok`: `true`, `false` or `n/a`.
    pub applicable: bool,
    /// Readable line: `detail`.
    pub message: String,
}

impl ExpectOutcome {
    /// The `ok` cell: `true`, `false`, or `n/a` for one that does not apply.
    pub fn verdict(&self) -> &'static str {
        match (self.applicable, self.ok) {
            (false, _) => NOT_APPLICABLE,
            (true, true) => "true",
            (true, false) => "false",
        }
    }
    /// The cells in [`COLUMNS`] order.
    fn cells(&self) -> Vec<String> {
        let opt = |v: Option<String>| v.unwrap_or_default();
        vec![
            self.index.to_string(),
            opt(self.point.clone()),
            opt(self.row.map(|r| r.to_string())),
            self.verdict().to_string(),
            self.message.clone(),
        ]
    }
}

/// Writes `<out>/expectations.csv`.
pub fn write_expectations(out: &Path, list: &[ExpectOutcome]) -> Result<()> {
    let t = Table {
        name: "expectations".into(),
        columns: COLUMNS.map(String::from).to_vec(),
        rows: list.iter().map(ExpectOutcome::cells).collect(),
    };
    write_atomic(&out.join(EXPECTATIONS_CSV), &to_csv(&t))
}

/// Reads `<out>/expectations.csv`; `None` when the run wrote none. A missing or unknown column,
/// or a cell that does not parse, is an error naming the file and the column.
pub fn read_expectations(out: &Path) -> Result<Option<Vec<ExpectOutcome>>> {
    let path = out.join(EXPECTATIONS_CSV);
    if !path.is_file() {
        return Ok(None);
    }
    let rows = read_by_header(&path, &COLUMNS.map(String::from))?;
    let mut list = Vec::with_capacity(rows.len());
    for (k, r) in rows.into_iter().enumerate() {
        let line = k + 2; // 1-based, after the header
        let [expect, point, row, ok, detail]: [String; 5] = r.try_into().expect("one cell per column");
        let optional = |s: String| (!s.is_empty()).then_some(s);
        let applicable = ok != NOT_APPLICABLE;
        list.push(ExpectOutcome {
            index: parse_cell(&path, line, COLUMNS[0], &expect)?,
            point: optional(point),
            row: optional(row).map(|r| parse_cell(&path, line, COLUMNS[2], &r)).transpose()?,
            ok: !applicable || parse_cell(&path, line, COLUMNS[3], &ok)?,
            applicable,
            message: detail,
        });
    }
    Ok(Some(list))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(name: &str) -> std::path::PathBuf {
        let d = std::env::temp_dir().join(format!("polycmc-expectations-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    #[test]
    fn reads_back_what_it_writes() {
        let d = scratch("roundtrip");
        let list = vec![
            ExpectOutcome {
                index: 0,
                row: Some(3),
                point: Some("7".into()),
                ok: true,
                applicable: true,
                message: "a, \"b\"".into(),
            },
            ExpectOutcome { index: 1, row: None, point: None, ok: false, applicable: true, message: "no row".into() },
        ];
        write_expectations(&d, &list).unwrap();
        let text = std::fs::read_to_string(d.join(EXPECTATIONS_CSV)).unwrap();
        assert_eq!(text, "expect,point,row,ok,detail\n0,7,3,true,\"a, \"\"b\"\"\"\n1,,,false,no row\n");
        assert_eq!(read_expectations(&d).unwrap(), Some(list));
        assert_eq!(read_expectations(&d.join("absent")).unwrap(), None);
        let na = ExpectOutcome { index: 2, row: None, point: None, ok: true, applicable: false, message: "n/a".into() };
        write_expectations(&d, std::slice::from_ref(&na)).unwrap();
        assert!(std::fs::read_to_string(d.join(EXPECTATIONS_CSV)).unwrap().ends_with("2,,,n/a,n/a\n"));
        assert_eq!(read_expectations(&d).unwrap(), Some(vec![na]));
        let _ = std::fs::remove_dir_all(&d);
    }

    /// Columns in another order are read by name; a missing or unknown column, or an `ok` that
    /// is no boolean, is an error naming the file and the column.
    #[test]
    fn columns_are_read_by_name() {
        let d = scratch("columns");
        let path = d.join(EXPECTATIONS_CSV);
        std::fs::write(&path, "ok,detail,row,point,expect\ntrue,fine,0,5,2\n").unwrap();
        let got = read_expectations(&d).unwrap().unwrap();
        assert_eq!(
            got[0],
            ExpectOutcome {
                index: 2,
                row: Some(0),
                point: Some("5".into()),
                ok: true,
                applicable: true,
                message: "fine".into()
            }
        );
        let error = |text: &str| {
            std::fs::write(&path, text).unwrap();
            read_expectations(&d).unwrap_err().to_string()
        };
        let e = error("expect,point,row,detail\n0,1,0,x\n");
        assert!(e.contains("expectations.csv") && e.contains("missing column `ok`"), "{e}");
        let e = error("expect,point,row,ok,detail,verdict\n0,1,0,true,x,yes\n");
        assert!(e.contains("expectations.csv") && e.contains("unknown column `verdict`"), "{e}");
        let e = error("expect,point,row,ok,detail\n0,1,0,1,x\n");
        assert!(e.contains("expectations.csv") && e.contains("line 2, column `ok`"), "{e}");
        let _ = std::fs::remove_dir_all(&d);
    }
}
