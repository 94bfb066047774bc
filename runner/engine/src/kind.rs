//! The contract between the runner and an experiment kind.
//!
//! A kind turns one sweep point's typed parameters into rows and artefacts. It never touches the
//! file system (the engine reads the input files a kind declares and hands their bytes over in the
//! [`PointContext`]), never prints and never decides where output goes; the runner caches, writes,
//! plots and checks what it returns. Data flows one way: TOML → `Params` → geom → [`PointOutput`].
//!
//! ```text
//! params! {
//!     /// Parameters of the `topology` kind.
//!     pub struct TopologyParams {
//!         /// Surface family to generate.
//!         surface: String = "torus".to_string(),
//!         /// Subdivision level (required: no default).
//!         level: usize,
//!     }
//! }
//! pub struct Topology;
//! impl ExperimentKind for Topology {
//!     type Params = TopologyParams;
//!     const NAME: &'static str = "topology";
//!     const DOC: &'static str = "Euler characteristic, genus and Gauss–Bonnet residual (ch. 1.2, 1.4)";
//!     fn run(p: &TopologyParams, _ctx: &PointContext) -> Result<PointOutput, KindError> { … }
//! }
//! ```
//! and one line in `polycmc_kinds::catalogue`. A kind declares the tables and columns it writes
//! in [`ExperimentKind::tables`], so that `validate` checks column names before any work.

use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};

/// One cell of a result row.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum Value {
    /// Exact integer (compared exactly by `check`).
    Int(i64),
    /// f64, written with the shortest round-trip representation.
    Float(f64),
    /// Text (compared exactly by `check`).
    Text(String),
    /// Boolean (compared exactly by `check`).
    Bool(bool),
}

/// An ordered list of named cells; column order is the order of the calls that built it.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Row(pub Vec<(String, Value)>);

impl Row {
    /// An empty row.
    pub fn new() -> Self {
        Row(Vec::new())
    }
    /// Appends an integer cell.
    pub fn int(mut self, column: &str, v: i64) -> Self {
        self.0.push((column.to_string(), Value::Int(v)));
        self
    }
    /// Appends a count (a `usize`) as an integer cell. A count beyond `i64::MAX` (not reachable by
    /// an in-memory count on a 64-bit target, whose sizes stay below 2⁶³) is written exactly as
    /// text instead of being clipped or wrapped.
    pub fn count(mut self, column: &str, n: usize) -> Self {
        let v = i64::try_from(n).map_or_else(|_| Value::Text(n.to_string()), Value::Int);
        self.0.push((column.to_string(), v));
        self
    }
    /// Appends a float cell.
    pub fn float(mut self, column: &str, v: f64) -> Self {
        self.0.push((column.to_string(), Value::Float(v)));
        self
    }
    /// Appends a text cell.
    pub fn text(mut self, column: &str, v: impl Into<String>) -> Self {
        self.0.push((column.to_string(), Value::Text(v.into())));
        self
    }
    /// Appends a boolean cell.
    pub fn bool(mut self, column: &str, v: bool) -> Self {
        self.0.push((column.to_string(), Value::Bool(v)));
        self
    }
}

/// A non-tabular result of a point, written by the runner under the point's output directory.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum Artefact {
    /// 8-bit RGBA image written as PNG; `rgba.len() == 4·width·height`, rows top to bottom.
    Png { name: String, width: u32, height: u32, rgba: Vec<u8> },
    /// Float image written as OpenEXR (f32 per channel), rows top to bottom.
    Exr { name: String, width: u32, height: u32, channels: Vec<(String, Vec<f32>)> },
    /// Triangle mesh written as OBJ (and PLY).
    Mesh { name: String, positions: Vec<[f64; 3]>, faces: Vec<[usize; 3]> },
    /// Free text.
    Text { name: String, contents: String },
    /// Triangle mesh with per-vertex fields, written as binary PLY: scalar `s` as property `s`,
    /// vector `v` as properties `v_x v_y v_z` (ParaView, MeshLab and Blender read them).
    FieldMesh {
        name: String,
        positions: Vec<[f64; 3]>,
        faces: Vec<[usize; 3]>,
        scalars: Vec<(String, Vec<f64>)>,
        vectors: Vec<(String, Vec<[f64; 3]>)>,
    },
    /// Dense f64 array in C (row-major) order, written as NumPy `.npy`; `shape` multiplies to
    /// `data.len()`.
    Array { name: String, shape: Vec<usize>, data: Vec<f64> },
    /// Sparse `rows × cols` matrix, written as MatrixMarket coordinate `.mtx` (0-based entries
    /// here, 1-based in the file; `symmetric` keeps only the lower triangle i ≥ j).
    Sparse { name: String, rows: usize, cols: usize, entries: Vec<(usize, usize, f64)>, symmetric: bool },
}

impl From<polycmc_render::Png> for Artefact {
    /// A rendered figure, written as PNG.
    fn from(p: polycmc_render::Png) -> Artefact {
        Artefact::Png { name: p.name, width: p.width, height: p.height, rgba: p.rgba }
    }
}

/// Everything one sweep point produced.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct PointOutput {
    /// Rows per table name, in the order the kind pushed them.
    pub tables: Vec<(String, Vec<Row>)>,
    /// Images, meshes and other files.
    pub artefacts: Vec<Artefact>,
}

impl PointOutput {
    /// Appends `row` to `table`, creating the table on first use.
    pub fn push(&mut self, table: &str, row: Row) {
        match self.tables.iter_mut().find(|(t, _)| t == table) {
            Some((_, rows)) => rows.push(row),
            None => self.tables.push((table.to_string(), vec![row])),
        }
    }
    /// Adds an artefact (an [`Artefact`], or a rendered figure, [`polycmc_render::Png`]).
    pub fn artefact(&mut self, a: impl Into<Artefact>) {
        self.artefacts.push(a.into());
    }
}

/// What the runner tells a kind about the point it runs.
#[derive(Debug, Clone, Default)]
pub struct PointContext {
    /// Stable id of the point (hash of kind and canonical parameters).
    pub point_id: String,
    /// Position of the point in the expanded sweep.
    pub index: usize,
    /// The point's input files ([`ExperimentKind::input_files`]) as the engine read them: the
    /// name as the parameters give it, and its bytes or why it could not be read.
    pub inputs: Vec<(String, Result<Vec<u8>, String>)>,
}

impl PointContext {
    /// The bytes of input file `name` (one the kind declared in `input_files`).
    pub fn input(&self, name: &str) -> Result<&[u8], KindError> {
        match self.inputs.iter().find(|(n, _)| n == name) {
            Some((_, Ok(bytes))) => Ok(bytes),
            Some((_, Err(why))) => Err(KindError(format!("input file `{name}`: {why}"))),
            None => Err(KindError(format!("input file `{name}` was not declared by the kind"))),
        }
    }
    /// Input file `name` as UTF-8 text.
    pub fn input_text(&self, name: &str) -> Result<&str, KindError> {
        std::str::from_utf8(self.input(name)?).map_err(|e| KindError(format!("input file `{name}` is not UTF-8: {e}")))
    }
}

/// A point's failure: the message is recorded and the rest of the sweep goes on. Any error type
/// converts into it with `?` (its message is kept), so kinds use their library's typed errors.
#[derive(Debug, Clone, PartialEq)]
pub struct KindError(pub String);

impl std::fmt::Display for KindError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl<E: std::error::Error> From<E> for KindError {
    fn from(e: E) -> Self {
        KindError(e.to_string())
    }
}

/// A parameter a kind rejects before anything runs: the key (as written in the kind's parameters,
/// `None` when no single key is to blame) and why. The one rejection type of every kind's
/// [`ExperimentKind::validate`] and of the typed parse; the engine adds file, line:col and the
/// dotted key as written in the experiment file.
#[derive(Debug, Clone, PartialEq)]
pub struct Rejection {
    /// The offending parameter key, if it can be named.
    pub key: Option<String>,
    /// Human-readable reason.
    pub reason: String,
}

impl Rejection {
    /// Rejects `key` with `reason`.
    pub fn new(key: impl Into<String>, reason: impl Into<String>) -> Self {
        Rejection { key: Some(key.into()), reason: reason.into() }
    }
}

/// `ok` must hold; otherwise reject `key` with `reason`.
pub fn require(ok: bool, key: &str, reason: &str) -> Result<(), Rejection> {
    if ok {
        Ok(())
    } else {
        Err(Rejection::new(key, reason))
    }
}

/// `value` must lie in `range` (NaN never does).
pub fn in_range<T: PartialOrd + std::fmt::Display>(
    key: &str,
    value: T,
    range: std::ops::RangeInclusive<T>,
) -> Result<(), Rejection> {
    if range.contains(&value) {
        Ok(())
    } else {
        Err(Rejection::new(key, format!("{value} is outside {}..={}", range.start(), range.end())))
    }
}

/// Documentation of one parameter, generated by `params!` from the struct definition.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ParamDoc {
    /// TOML key.
    pub name: &'static str,
    /// Rust type as written in the struct.
    pub ty: &'static str,
    /// Default as a TOML literal (`"full"`, `8`, `3.141592653589793`, `[1, 2]`), `unset` for an
    /// optional parameter without a value, `None` if the parameter is required.
    pub default: Option<String>,
    /// The accepted values of an enum-typed parameter (as serde names them), empty otherwise.
    pub choices: Vec<String>,
    /// Doc comment.
    pub doc: String,
}

impl ParamDoc {
    /// The type in TOML terms: `integer ≥ 0`, `float`, `string`, `boolean`, `one of "a" | "b"`,
    /// `array of float`, `float, optional`.
    pub fn toml_type(&self) -> String {
        if !self.choices.is_empty() {
            let quoted: Vec<String> = self.choices.iter().map(|c| format!("{c:?}")).collect();
            return format!("one of {}", quoted.join(" | "));
        }
        toml_type_of(self.ty)
    }
}

/// The TOML reading of a Rust type as `stringify!` writes it.
fn toml_type_of(ty: &str) -> String {
    let ty = ty.replace(' ', "");
    let inner = |prefix: &str| ty.strip_prefix(prefix).and_then(|t| t.strip_suffix('>')).map(toml_type_of);
    if let Some(t) = inner("Option<") {
        return format!("{t}, optional");
    }
    if let Some(t) = inner("Vec<") {
        return format!("array of {t}");
    }
    if let Some((t, n)) = ty.strip_prefix('[').and_then(|t| t.strip_suffix(']')).and_then(|t| t.rsplit_once(';')) {
        return format!("array of {n} {}", toml_type_of(t));
    }
    match ty.as_str() {
        "usize" | "u8" | "u16" | "u32" | "u64" => "integer ≥ 0".into(),
        "isize" | "i8" | "i16" | "i32" | "i64" => "integer".into(),
        "f32" | "f64" => "float".into(),
        "bool" => "boolean".into(),
        "String" | "&str" => "string".into(),
        other => other.to_string(),
    }
}

/// A default value as a TOML literal (`unset` for `None`).
pub fn toml_literal<T: Serialize>(value: &T) -> String {
    match toml::Value::try_from(value) {
        Ok(v) => v.to_string(),
        Err(_) => "unset".into(),
    }
}

/// The variants serde accepts for a parameter, read from its error on a value no enum accepts
/// ("unknown variant `…`, expected `a` or `b`" / "expected one of `a`, `b`, `c`"); empty when the
/// error is not an unknown-variant error (the parameter is not enum-typed).
pub fn choices_from_error(message: &str) -> Vec<String> {
    let Some(rest) = message.split("unknown variant").nth(1) else { return Vec::new() };
    let Some(list) = rest.split_once("expected").map(|(_, l)| l) else { return Vec::new() };
    list.split('`').skip(1).step_by(2).map(String::from).collect()
}

/// One column of a table a kind writes: name, unit (`""` if dimensionless or a count) and
/// meaning.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ColumnDoc {
    /// Column name.
    pub name: &'static str,
    /// Unit, `""` for counts, ratios and text.
    pub unit: &'static str,
    /// What the column holds.
    pub doc: &'static str,
}

/// A table a kind writes and its columns (besides the engine's `point` and the swept and derived
/// parameters, which every table gets).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TableDoc {
    /// Table name (the CSV's file stem).
    pub name: &'static str,
    /// Its columns, in the order the kind writes them.
    pub columns: Vec<ColumnDoc>,
}

impl TableDoc {
    /// A table from `(name, unit, doc)` triples.
    pub fn new(name: &'static str, columns: &[(&'static str, &'static str, &'static str)]) -> Self {
        TableDoc { name, columns: columns.iter().map(|&(name, unit, doc)| ColumnDoc { name, unit, doc }).collect() }
    }
}

/// Typed parameters of a kind: deserializable with unknown keys rejected, and self-documenting.
pub trait Params: DeserializeOwned + Serialize + std::fmt::Debug + Send + Sync {
    /// One entry per field, in declaration order.
    fn docs() -> Vec<ParamDoc>;
    /// The first key of `table` whose value alone fails to deserialize (names the key of a type
    /// error, which serde's message does not).
    fn key_of_type_error(table: &toml::Table) -> Option<String>;
}

/// An experiment kind. Implement it, then register it in `polycmc_kinds::catalogue`.
pub trait ExperimentKind: Send + Sync + 'static {
    /// Typed parameters of one point.
    type Params: Params;
    /// Name used as `kind = "…"` in experiment files.
    const NAME: &'static str;
    /// One-paragraph description with the thesis section it reproduces.
    const DOC: &'static str;
    /// Bump when the meaning of the output changes without a code change visible to the cache.
    const VERSION: u32 = 1;
    /// Hidden from `polycmc list` (test-only kinds); `polycmc list NAME` still shows it.
    const HIDDEN: bool = false;
    /// The tables and columns the kind writes. Empty (the default) means undeclared: column
    /// names in plots, `[[expect]]` and `[checks]` are then checked only after the run.
    fn tables() -> Vec<TableDoc> {
        Vec::new()
    }
    /// Rejects impossible parameter combinations before anything runs.
    fn validate(_params: &Self::Params) -> Result<(), Rejection> {
        Ok(())
    }
    /// Input files (relative to the experiment file) whose contents are part of the cache key.
    fn input_files(_params: &Self::Params) -> Vec<String> {
        Vec::new()
    }
    /// Computes one point.
    fn run(params: &Self::Params, ctx: &PointContext) -> Result<PointOutput, KindError>;
    /// The point's peak memory and work, from its parameters alone (see [`Estimate`]); the
    /// default, [`Estimate::small`], means "far below any limit". `validate` and `run` reject a
    /// point above `--max-memory` / `--max-work` before any work.
    fn estimate(_params: &Self::Params) -> Estimate {
        Estimate::small()
    }
    /// The estimate of a point given the contents of its declared [`ExperimentKind::input_files`],
    /// in their order (a mesh whose vertex count drives the work); the default ignores them and
    /// returns [`ExperimentKind::estimate`].
    fn estimate_with_inputs(params: &Self::Params, _inputs: &[&[u8]]) -> Estimate {
        Self::estimate(params)
    }
}

/// What one point will cost, estimated from its parameters before it runs: peak resident memory
/// in bytes and work in elementary operations (flops, particle steps…), each with the parameters
/// that drive it (named in a rejection). Kinds derive both from what they allocate and loop
/// over, calibrated against measured peak RSS (VmHWM) so that the estimate is within a factor
/// ~2 and not below. Both are f64: a hostile parameter may ask for more than 2⁶⁴ bytes.
#[derive(Debug, Clone, PartialEq)]
pub struct Estimate {
    /// Peak resident memory (bytes).
    pub bytes: f64,
    /// Elementary operations.
    pub work: f64,
    /// The parameter keys the estimate grows with (as written in the kind's parameters).
    pub drivers: Vec<&'static str>,
}

impl Estimate {
    /// A point far below any limit (the default of a kind without an estimate).
    pub fn small() -> Self {
        Estimate { bytes: 0.0, work: 0.0, drivers: Vec::new() }
    }
    /// `bytes` of memory and `work` operations, driven by `drivers`.
    pub fn new(bytes: f64, work: f64, drivers: &[&'static str]) -> Self {
        Estimate { bytes, work, drivers: drivers.to_vec() }
    }
    /// Two phases of a point run one after the other: the larger memory (the first phase's
    /// buffers are freed) with the drivers of that phase, and the summed work.
    pub fn then(self, other: Estimate) -> Self {
        let work = self.work + other.work;
        let mut bigger = if other.bytes > self.bytes { other } else { self };
        bigger.work = work;
        bigger
    }
}

/// Declares a kind's parameter struct with serde (unknown keys rejected), defaults and docs.
///
/// Each field is `/// doc` `name: Type` optionally followed by `= default_expr`; a field without
/// a default is required.
#[macro_export]
macro_rules! params {
    (
        $(#[doc = $sdoc:expr])*
        pub struct $name:ident {
            $(
                $(#[doc = $fdoc:expr])*
                $field:ident : $ty:ty $(= $default:expr)?
            ),* $(,)?
        }
    ) => {
        $(#[doc = $sdoc])*
        #[derive(Debug, Clone, PartialEq, serde::Serialize)]
        pub struct $name {
            $(
                $(#[doc = $fdoc])*
                pub $field: $ty,
            )*
        }
        const _: () = {
            #[derive(serde::Deserialize)]
            #[serde(deny_unknown_fields)]
            struct Raw {
                $( $field: Option<$ty>, )*
            }
            impl<'de> serde::Deserialize<'de> for $name {
                fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
                    let raw = Raw::deserialize(d)?;
                    Ok($name {
                        $( $field: match raw.$field {
                            Some(v) => v,
                            None => $crate::__default_or_missing!(D, $field $(, $default)?),
                        }, )*
                    })
                }
            }
            impl $crate::kind::Params for $name {
                fn docs() -> Vec<$crate::kind::ParamDoc> {
                    vec![$(
                        $crate::kind::ParamDoc {
                            name: stringify!($field),
                            ty: stringify!($ty),
                            default: $crate::__default_doc!($ty $(, $default)?),
                            choices: {
                                let mut probe = toml::Table::new();
                                probe.insert(stringify!($field).into(), toml::Value::String("\u{1}".into()));
                                match toml::Value::Table(probe).try_into::<Raw>() {
                                    Ok(_) => Vec::new(),
                                    Err(e) => $crate::kind::choices_from_error(e.message()),
                                }
                            },
                            doc: [$($fdoc),*].iter().map(|s: &&str| s.trim()).collect::<Vec<_>>().join(" "),
                        },
                    )*]
                }
                fn key_of_type_error(table: &toml::Table) -> Option<String> {
                    table.iter().find_map(|(k, v)| {
                        let mut one = toml::Table::new();
                        one.insert(k.clone(), v.clone());
                        toml::Value::Table(one).try_into::<Raw>().err().map(|_| k.clone())
                    })
                }
            }
        };
    };
}

#[doc(hidden)]
#[macro_export]
macro_rules! __default_or_missing {
    ($d:ty, $field:ident, $default:expr) => {
        $default
    };
    ($d:ty, $field:ident) => {
        return Err(<<$d as serde::Deserializer<'de>>::Error as serde::de::Error>::missing_field(stringify!($field)))
    };
}

#[doc(hidden)]
#[macro_export]
macro_rules! __default_doc {
    ($ty:ty, $default:expr) => {{
        let value: $ty = $default;
        Some($crate::kind::toml_literal(&value))
    }};
    ($ty:ty) => {
        None
    };
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn types_read_as_toml() {
        for (ty, toml) in [
            ("usize", "integer ≥ 0"),
            ("i64", "integer"),
            ("f64", "float"),
            ("bool", "boolean"),
            ("String", "string"),
            ("Option<f64>", "float, optional"),
            ("Vec<usize>", "array of integer ≥ 0"),
            ("[f64; 3]", "array of 3 float"),
        ] {
            assert_eq!(toml_type_of(ty), toml, "{ty}");
        }
        assert_eq!(toml_literal(&"full".to_string()), "\"full\"");
        assert_eq!(toml_literal(&String::new()), "\"\"");
        assert_eq!(toml_literal(&std::f64::consts::PI), "3.141592653589793");
        assert_eq!(toml_literal(&2.0f64), "2.0");
        assert_eq!(toml_literal(&Option::<f64>::None), "unset");
        assert_eq!(toml_literal(&vec![1, 2]), "[1, 2]");
    }

    #[test]
    fn enum_choices_come_from_serde() {
        #[derive(Debug, Deserialize)]
        #[serde(rename_all = "lowercase")]
        #[allow(dead_code)]
        enum Mode {
            Full,
            Normal,
        }
        #[derive(Debug, Deserialize)]
        #[allow(dead_code)]
        struct P {
            mode: Mode,
        }
        let e = toml::from_str::<P>("mode = \"\\u0001\"").unwrap_err();
        assert_eq!(choices_from_error(e.message()), ["full", "normal"]);
        assert!(choices_from_error("invalid type: string, expected f64").is_empty());
        let three = "unknown variant `x`, expected one of `dense`, `sparse`, `auto`";
        assert_eq!(choices_from_error(three), ["dense", "sparse", "auto"]);
    }

    /// Counts keep their value: exact integers up to i64::MAX, exact text beyond (no clipping).
    #[test]
    fn counts_are_never_clipped() {
        let row = Row::new().count("a", 7).count("b", i64::MAX as usize).count("c", usize::MAX).int("d", -3);
        assert_eq!(row.0[0].1, Value::Int(7));
        assert_eq!(row.0[1].1, Value::Int(i64::MAX));
        assert_eq!(row.0[2].1, Value::Text(usize::MAX.to_string()));
        assert_eq!(row.0[3].1, Value::Int(-3));
    }
}
