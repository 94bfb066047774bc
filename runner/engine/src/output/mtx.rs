//! MatrixMarket coordinate format (`%%MatrixMarket matrix coordinate real general|symmetric`):
//! a size line `rows cols nnz`, then `i j value` per entry, 1-based, values in shortest
//! round-trip form. Entries are written in the given order; for `symmetric` only the lower
//! triangle (i ≥ j) may be given, as the format requires.

use crate::canonical::format_float;

/// Encodes a sparse matrix (0-based entries).
pub fn encode_mtx(
    rows: usize,
    cols: usize,
    entries: &[(usize, usize, f64)],
    symmetric: bool,
) -> Result<String, String> {
    if symmetric && rows != cols {
        return Err(format!("a symmetric matrix must be square, not {rows}×{cols}"));
    }
    let mut s = format!(
        "%%MatrixMarket matrix coordinate real {}\n% written by polycmc\n{rows} {cols} {}\n",
        if symmetric { "symmetric" } else { "general" },
        entries.len()
    );
    for &(i, j, v) in entries {
        if i >= rows || j >= cols {
            return Err(format!("entry ({i}, {j}) outside the {rows}×{cols} matrix"));
        }
        if symmetric && i < j {
            return Err(format!("entry ({i}, {j}) above the diagonal of a symmetric matrix"));
        }
        s.push_str(&format!("{} {} {}\n", i + 1, j + 1, format_float(v)));
    }
    Ok(s)
}
