//! Content-addressed point records (stored by [`super::store`]).
//!
//! **Key.** A point's key hashes what determines its result: the kind (name and output version),
//! its canonical parameters, the contents of its input files, the record format, and the code
//! version — the hash of the result-determining *source* computed at build time
//! ([`crate::catalogue::Catalogue::with_source_hash`]), so that rebuilding the same source (another
//! profile, a touched file, `cargo test` relinking the binary) hits, and any source change misses.
//! The executable's own hash is provenance in the manifest, not part of the key (it is the
//! fallback code version only for a catalogue built without a source hash).
//!
//! **Records.** Every f64 cell round-trips bit-exactly: floats are stored as text, the shortest
//! round-trip decimal (`0.1`, `-0.0`, `5e-324`, `1e308`), `inf`/`-inf`, `NaN` for the canonical
//! quiet NaN and `NaN:<16 hex digits>` for any other NaN bit pattern (JSON has no NaN or ∞, and
//! `serde_json` would write them as `null`). Each record carries a blake3 checksum of its content
//! and key; a record that does not parse, does not verify or belongs to another key is ignored
//! with a warning naming the file, and the point is recomputed.

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use serde::{Deserialize, Serialize};

use crate::canonical::canonical_string;
use crate::canonical::format_float;
use crate::config::{Experiment, ResolvedPoint};
use crate::kind::{Row, Value};
use crate::output::table::parse_number;

/// Version of the record layout below (part of the key: a new layout recomputes).
const RECORD_FORMAT: u32 = 2;

/// What is stored per finished point (tables only; artefacts are files next to it).
#[derive(Debug, Clone, PartialEq)]
pub struct PointRecord {
    /// The cache key.
    pub key: String,
    /// Point id.
    pub point_id: String,
    /// Wall time of the computation in seconds.
    pub seconds: f64,
    /// The tables the point produced.
    pub tables: Vec<(String, Vec<Row>)>,
    /// Artefact files written, relative to the experiment's output directory.
    pub artefact_files: Vec<String>,
}

/// Hash of the running executable (provenance for the manifest).
pub fn executable_hash() -> &'static str {
    static V: OnceLock<String> = OnceLock::new();
    V.get_or_init(|| {
        let exe = std::env::current_exe().ok().and_then(|p| std::fs::read(p).ok());
        match exe {
            Some(bytes) => blake3::hash(&bytes).to_hex()[..16].to_string(),
            None => format!("v{}", env!("CARGO_PKG_VERSION")),
        }
    })
}

/// The code version of the cache keys of `exp`: its catalogue's source hash, else the hash of the
/// executable.
pub fn code_version(exp: &Experiment) -> &str {
    exp.source_hash.unwrap_or_else(executable_hash)
}

/// Cache key of a point: kind name and version, canonical parameters, code version, record format
/// and the contents of the kind's input files (a missing file hashes as such; the run then
/// reports it).
pub fn point_key(exp: &Experiment, p: &ResolvedPoint) -> String {
    let mut h = blake3::Hasher::new();
    let format = RECORD_FORMAT.to_string();
    let version = exp.kind.version().to_string();
    for part in [exp.kind.name(), &version, &canonical_string(&p.canonical), code_version(exp), &format] {
        h.update(part.as_bytes());
        h.update(b"\0");
    }
    for (_, bytes) in exp.read_inputs(p) {
        match bytes {
            Ok(bytes) => h.update(blake3::hash(&bytes).as_bytes()),
            Err(_) => h.update(b"missing"),
        };
    }
    h.finalize().to_hex()[..32].to_string()
}

/// Directory of the records of one experiment output directory (see [`super::store`]).
pub fn cache_dir(out: &Path) -> PathBuf {
    out.join(".cache")
}

/// The JSON form of a record.
#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct Stored {
    format: u32,
    key: String,
    point_id: String,
    seconds: String,
    tables: Vec<(String, Vec<StoredRow>)>,
    artefact_files: Vec<String>,
    /// blake3 of this record serialized with an empty checksum.
    checksum: String,
}

/// A row as stored: named cells.
type StoredRow = Vec<(String, Cell)>;

/// One cell, tagged so that text never reads back as a number.
#[derive(Serialize, Deserialize)]
enum Cell {
    #[serde(rename = "i")]
    Int(i64),
    #[serde(rename = "f")]
    Float(String),
    #[serde(rename = "t")]
    Text(String),
    #[serde(rename = "b")]
    Bool(bool),
}

/// The bytes of a record (JSON with its checksum).
pub(super) fn encode(rec: &PointRecord) -> serde_json::Result<Vec<u8>> {
    let tables = rec
        .tables
        .iter()
        .map(|(name, rows)| {
            let rows = rows.iter().map(|r| r.0.iter().map(|(c, v)| (c.clone(), to_cell(v))).collect()).collect();
            (name.clone(), rows)
        })
        .collect();
    let mut stored = Stored {
        format: RECORD_FORMAT,
        key: rec.key.clone(),
        point_id: rec.point_id.clone(),
        seconds: float_text(rec.seconds),
        tables,
        artefact_files: rec.artefact_files.clone(),
        checksum: String::new(),
    };
    stored.checksum = checksum(&stored)?;
    serde_json::to_vec(&stored)
}

/// A record of `key` from its bytes, its checksum verified.
pub(super) fn decode(bytes: &[u8], key: &str) -> std::result::Result<PointRecord, String> {
    let mut stored = parse(bytes)?;
    let written = std::mem::take(&mut stored.checksum);
    if checksum(&stored).map_err(|e| e.to_string())? != written {
        return Err("its checksum does not match its content (edited or corrupt)".into());
    }
    from_stored(stored, key)
}

/// A record of `key` from the payload of a segment frame, whose own checksum (of these very
/// bytes and the key) has been verified.
pub(super) fn decode_framed(bytes: &[u8], key: &str) -> std::result::Result<PointRecord, String> {
    from_stored(parse(bytes)?, key)
}

/// What a cache check needs of a record: its time and its artefact files.
pub(super) struct Summary {
    /// Wall time of the computation in seconds.
    pub seconds: f64,
    /// Artefact files written, relative to the experiment's output directory.
    pub artefact_files: Vec<String>,
}

/// A record's fields but its tables, which are skipped unread (they are decoded once, when the
/// tables are written).
#[derive(Deserialize)]
struct StoredSummary<'a> {
    format: u32,
    key: &'a str,
    seconds: &'a str,
    artefact_files: Vec<String>,
}

/// The [`Summary`] of the record of `key` from the payload of a segment frame, whose own checksum
/// has been verified.
pub(super) fn summary_framed(bytes: &[u8], key: &str) -> std::result::Result<Summary, String> {
    let s: StoredSummary = serde_json::from_slice(bytes).map_err(|e| format!("not a point record ({e})"))?;
    if s.format != RECORD_FORMAT || s.key != key {
        return Err(format!("it holds key {} (format {}), not {key}", s.key, s.format));
    }
    let seconds = parse_float_text(s.seconds).ok_or_else(|| format!("`{}` is not a float", s.seconds))?;
    Ok(Summary { seconds, artefact_files: s.artefact_files })
}

/// The [`Summary`] of a record file of the one-file-per-record layout (decoded whole: its
/// checksum covers every field).
pub(super) fn summary(bytes: &[u8], key: &str) -> std::result::Result<Summary, String> {
    decode(bytes, key).map(|r| Summary { seconds: r.seconds, artefact_files: r.artefact_files })
}

fn parse(bytes: &[u8]) -> std::result::Result<Stored, String> {
    serde_json::from_slice(bytes).map_err(|e| format!("not a point record ({e})"))
}

fn from_stored(stored: Stored, key: &str) -> std::result::Result<PointRecord, String> {
    if stored.format != RECORD_FORMAT || stored.key != key {
        return Err(format!("it holds key {} (format {}), not {key}", stored.key, stored.format));
    }
    let float = |s: &str| parse_float_text(s).ok_or_else(|| format!("`{s}` is not a float"));
    let mut tables = Vec::with_capacity(stored.tables.len());
    for (name, rows) in stored.tables {
        let mut out = Vec::with_capacity(rows.len());
        for row in rows {
            let cells = row
                .into_iter()
                .map(|(c, v)| {
                    let value = match v {
                        Cell::Int(i) => Value::Int(i),
                        Cell::Float(s) => Value::Float(float(&s)?),
                        Cell::Text(s) => Value::Text(s),
                        Cell::Bool(b) => Value::Bool(b),
                    };
                    Ok((c, value))
                })
                .collect::<std::result::Result<_, String>>()?;
            out.push(Row(cells));
        }
        tables.push((name, out));
    }
    Ok(PointRecord {
        key: stored.key,
        point_id: stored.point_id,
        seconds: float(&stored.seconds)?,
        tables,
        artefact_files: stored.artefact_files,
    })
}

fn checksum(s: &Stored) -> serde_json::Result<String> {
    Ok(blake3::hash(&serde_json::to_vec(s)?).to_hex()[..32].to_string())
}

fn to_cell(v: &Value) -> Cell {
    match v {
        Value::Int(i) => Cell::Int(*i),
        Value::Float(x) => Cell::Float(float_text(*x)),
        Value::Text(s) => Cell::Text(s.clone()),
        Value::Bool(b) => Cell::Bool(*b),
    }
}

/// Bit-exact text of an f64: [`format_float`], except that a NaN other than the canonical quiet
/// NaN is written with its bits.
fn float_text(x: f64) -> String {
    if x.is_nan() && x.to_bits() != f64::NAN.to_bits() {
        format!("NaN:{:016x}", x.to_bits())
    } else {
        format_float(x)
    }
}

fn parse_float_text(s: &str) -> Option<f64> {
    match s.strip_prefix("NaN:") {
        Some(bits) => u64::from_str_radix(bits, 16).ok().map(f64::from_bits).filter(|x| x.is_nan()),
        None => parse_number(s),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every class of f64 (NaN with any payload and sign, ±∞, ±0, subnormals, extremes) comes
    /// back with the same bits.
    #[test]
    fn records_round_trip_every_float_bit_exactly() {
        let values = [
            f64::NAN,
            -f64::NAN,
            f64::from_bits(0x7ff0_0000_0000_0001),
            f64::from_bits(0xfff8_0000_dead_beef),
            f64::INFINITY,
            f64::NEG_INFINITY,
            0.0,
            -0.0,
            5e-324,
            -2.225_073_858_507_201e-308,
            f64::MIN_POSITIVE,
            1e308,
            f64::MAX,
            0.1,
            1.0 / 3.0,
        ];
        let mut row = Row::new();
        for (i, v) in values.iter().enumerate() {
            row = row.float(&format!("c{i}"), *v);
        }
        row = row.int("n", i64::MIN).text("s", "NaN").bool("b", true);
        let rec = PointRecord {
            key: "k".into(),
            point_id: "p".into(),
            seconds: 0.25,
            tables: vec![("t".into(), vec![row])],
            artefact_files: vec![],
        };
        let back = decode(&encode(&rec).unwrap(), "k").unwrap();
        let cells = &back.tables[0].1[0].0;
        for (i, v) in values.iter().enumerate() {
            match &cells[i].1 {
                Value::Float(x) => assert_eq!(x.to_bits(), v.to_bits(), "cell {i}"),
                other => panic!("cell {i} came back as {other:?}"),
            }
        }
        assert_eq!(cells[values.len()].1, Value::Int(i64::MIN));
        assert_eq!(cells[values.len() + 1].1, Value::Text("NaN".into()), "text stays text");
        assert_eq!(back.seconds, 0.25);
    }

    #[test]
    fn edited_or_foreign_records_are_rejected() {
        let rec = PointRecord {
            key: "k".into(),
            point_id: "p".into(),
            seconds: 1.0,
            tables: vec![("t".into(), vec![Row::new().float("x", 2.5)])],
            artefact_files: vec![],
        };
        let text = String::from_utf8(encode(&rec).unwrap()).unwrap();
        assert!(decode(text.as_bytes(), "k").is_ok());
        let edited = text.replace("2.5", "2.6");
        assert!(decode(edited.as_bytes(), "k").unwrap_err().contains("checksum"));
        assert!(decode(text.as_bytes(), "other").unwrap_err().contains("not other"));
        assert!(decode(b"{", "k").unwrap_err().contains("not a point record"));
    }
}
