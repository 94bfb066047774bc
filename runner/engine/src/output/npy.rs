//! NumPy `.npy` format version 1.0 for a dense f64 array: magic `\x93NUMPY`, version 1.0, a
//! little-endian u16 header length, the header dict `{'descr': '<f8', 'fortran_order': False,
//! 'shape': (…), }` padded with spaces and a newline so the data starts at a multiple of 64, then
//! the values in C order.

/// Encodes `data` with `shape` (their product must be `data.len()`; an empty shape is a scalar).
pub fn encode_npy(shape: &[usize], data: &[f64]) -> Result<Vec<u8>, String> {
    let count = shape.iter().try_fold(1usize, |a, &d| a.checked_mul(d)).ok_or("array shape overflows")?;
    if count != data.len() {
        return Err(format!("array shape {shape:?} holds {count} values, data has {}", data.len()));
    }
    let dims = match shape {
        [d] => format!("({d},)"),
        _ => format!("({})", shape.iter().map(|d| d.to_string()).collect::<Vec<_>>().join(", ")),
    };
    let mut header = format!("{{'descr': '<f8', 'fortran_order': False, 'shape': {dims}, }}");
    let unpadded = 10 + header.len() + 1;
    header.push_str(&" ".repeat(unpadded.next_multiple_of(64) - unpadded));
    header.push('\n');
    let len = u16::try_from(header.len()).map_err(|_| "npy header longer than 65535 bytes")?;
    let mut out = Vec::with_capacity(10 + header.len() + 8 * data.len());
    out.extend_from_slice(b"\x93NUMPY\x01\x00");
    out.extend_from_slice(&len.to_le_bytes());
    out.extend_from_slice(header.as_bytes());
    for x in data {
        out.extend_from_slice(&x.to_le_bytes());
    }
    Ok(out)
}
