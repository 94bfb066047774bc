//! Loading: text → `RawFile` (spanned errors) → overrides → sweep → canonical points.

use std::path::{Path, PathBuf};

use super::model::RawFile;
use super::spans::SpanIndex;
use crate::catalogue::{Catalogue, DynKind};
use crate::error::{Error, Result};
use crate::sweep;

/// One `--set key=value`.
#[derive(Debug, Clone, PartialEq)]
pub struct Override {
    /// Dotted path (`params.n`, `sweep.n`, `name`) or a bare parameter name (`n`).
    pub path: String,
    /// Parsed TOML value (a bare word is a string).
    pub value: toml::Value,
}

/// Parses `key=value`; the value is TOML (`3`, `2.5`, `[1, 2]`, `"x"`) or else a plain string.
pub fn parse_override(s: &str) -> Result<Override> {
    let (k, v) = s.split_once('=').ok_or_else(|| Error::Usage(format!("--set `{s}`: expected key=value")))?;
    let key = k.trim();
    if key.is_empty() || key.split('.').any(str::is_empty) {
        return Err(Error::Usage(format!("--set `{s}`: empty key segment")));
    }
    let value = toml::from_str::<toml::Table>(&format!("v = {}", v.trim()))
        .ok()
        .and_then(|mut t| t.remove("v"))
        .unwrap_or_else(|| toml::Value::String(v.trim().to_string()));
    Ok(Override { path: key.to_string(), value })
}

/// A point after the kind has validated and canonicalized it.
#[derive(Debug, Clone, PartialEq)]
pub struct ResolvedPoint {
    /// Position in the sweep.
    pub index: usize,
    /// Stable id: first 16 hex digits of blake3(kind, canonical parameters).
    pub id: String,
    /// Parameters with defaults filled in, as the kind serializes them.
    pub canonical: toml::Table,
    /// Swept and derived values in column order.
    pub varying: Vec<(String, toml::Value)>,
}

/// A fully loaded single experiment.
pub struct Experiment {
    /// The file it came from.
    pub file: PathBuf,
    /// Project root: the parent of the `experiments/` directory holding the file (else the cwd).
    pub root: PathBuf,
    /// Name (output directory).
    pub name: String,
    /// The kind.
    pub kind: &'static dyn DynKind,
    /// The file after overrides.
    pub raw: RawFile,
    /// Expanded, validated points.
    pub points: Vec<ResolvedPoint>,
    /// The catalogue's source hash (the cache's code version; see [`Catalogue::with_source_hash`]).
    pub source_hash: Option<&'static str>,
}

impl Experiment {
    /// Directory of the experiment file.
    pub fn base_dir(&self) -> PathBuf {
        self.file.parent().map(Path::to_path_buf).unwrap_or_else(|| PathBuf::from("."))
    }
}

/// Loads `path` (following `include`s) into the experiments it defines, in order.
pub fn load(catalogue: &Catalogue, path: &Path, overrides: &[Override]) -> Result<Vec<Experiment>> {
    let mut out = Vec::new();
    load_into(catalogue, path, overrides, &mut Vec::new(), &mut out)?;
    let mut names = std::collections::HashSet::new();
    for e in &out {
        if !names.insert(e.name.clone()) {
            return Err(Error::config(
                &e.file,
                None,
                Some("name".into()),
                format!("experiment name `{}` is used twice in this run", e.name),
            ));
        }
    }
    Ok(out)
}

fn load_into(
    catalogue: &Catalogue,
    path: &Path,
    overrides: &[Override],
    stack: &mut Vec<PathBuf>,
    out: &mut Vec<Experiment>,
) -> Result<()> {
    let canonical = path.canonicalize().map_err(|e| Error::io(path, e))?;
    if stack.contains(&canonical) {
        return Err(Error::config(path, None, Some("include".into()), "include cycle"));
    }
    let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
    let spans = SpanIndex::new(&text);
    let raw = parse_raw(path, &text, &spans, overrides)?;
    if let Some(includes) = &raw.include {
        if raw.kind.is_some() || !raw.params.is_empty() || !raw.sweep.is_empty() {
            return Err(Error::config(
                path,
                spans.line_col("include"),
                Some("include".into()),
                "a file with `include` may not also define kind, params or sweep",
            ));
        }
        stack.push(canonical);
        let dir = path.parent().unwrap_or(Path::new("."));
        for inc in includes {
            load_into(catalogue, &dir.join(inc), overrides, stack, out)?;
        }
        stack.pop();
        return Ok(());
    }
    out.push(resolve(catalogue, path, raw, &spans)?);
    Ok(())
}

/// Strict typed parse; with overrides the typed parse runs on the overridden table and errors
/// that the file alone does not have are attributed to `--set`.
fn parse_raw(path: &Path, text: &str, spans: &SpanIndex, overrides: &[Override]) -> Result<RawFile> {
    let spanned_error = |e: toml::de::Error| {
        let lc = e.span().map(|s| spans.offset_to_line_col(s.start));
        Error::config(path, lc, None, e.message().trim().to_string())
    };
    let from_file: RawFile = toml::from_str(text).map_err(spanned_error)?;
    if overrides.is_empty() {
        return Ok(from_file);
    }
    let mut table: toml::Table = toml::from_str(text).map_err(spanned_error)?;
    for o in overrides {
        apply_override(&mut table, o);
    }
    toml::Value::Table(table).try_into().map_err(|e: toml::de::Error| {
        Error::config(path, None, None, format!("after --set overrides: {}", e.message().trim()))
    })
}

/// A bare `n=…` fixes parameter `n` (and removes a plain sweep axis of that name); a dotted path
/// sets exactly that key.
fn apply_override(table: &mut toml::Table, o: &Override) {
    const TOP: [&str; 10] =
        ["name", "kind", "description", "include", "params", "sweep", "derived", "plots", "checks", "expect"];
    let mut segments: Vec<&str> = o.path.split('.').collect();
    if segments.len() == 1 && !TOP.contains(&segments[0]) {
        if let Some(toml::Value::Table(s)) = table.get_mut("sweep") {
            s.remove(segments[0]);
        }
        segments.insert(0, "params");
    }
    let (last, parents) = segments.split_last().expect("non-empty path");
    let mut t = table;
    for seg in parents {
        let entry = t.entry(seg.to_string()).or_insert_with(|| toml::Value::Table(Default::default()));
        if !entry.is_table() {
            *entry = toml::Value::Table(Default::default());
        }
        t = entry.as_table_mut().expect("just made a table");
    }
    t.insert(last.to_string(), o.value.clone());
}

fn resolve(catalogue: &Catalogue, path: &Path, raw: RawFile, spans: &SpanIndex) -> Result<Experiment> {
    let err = |key: &str, msg: String| Error::config(path, spans.line_col(key), Some(key.to_string()), msg);
    let kind_name =
        raw.kind.clone().ok_or_else(|| err("kind", "missing `kind` (or `include` for an aggregate file)".into()))?;
    let kind = catalogue.find(&kind_name).ok_or_else(|| {
        let names: Vec<_> = catalogue.iter().map(|k| k.name()).collect();
        err("kind", format!("unknown kind `{kind_name}`; known kinds: {}", names.join(", ")))
    })?;
    let name = raw.name.clone().ok_or_else(|| err("name", "missing `name`".into()))?;
    if name.is_empty() || !name.chars().all(|c| c.is_ascii_alphanumeric() || "_-.".contains(c)) || name.starts_with('.')
    {
        return Err(err("name", format!("`{name}` is not a valid directory name (use letters, digits, _ - .)")));
    }
    let spec = sweep::parse(&raw.sweep, &raw.derived).map_err(|(k, m)| err(&k, m))?;
    let points = sweep::expand(&spec, &raw.params).map_err(|(k, m)| err(&k, m))?;
    let mut resolved = Vec::with_capacity(points.len());
    for p in points {
        let canonical = kind.canonicalize(&p.params).map_err(|e| {
            let key = e.key.as_deref().map(|k| param_location(spans, k)).unwrap_or_else(|| "params".to_string());
            let at = if p.varying.is_empty() { String::new() } else { format!(" (at sweep point {})", p.index) };
            Error::config(path, spans.line_col(&key), Some(key.clone()), format!("{}{at}", e.reason))
        })?;
        let id = point_id(kind.name(), &canonical);
        resolved.push(ResolvedPoint { index: p.index, id, canonical, varying: p.varying });
    }
    let root = project_root(path);
    validate_outputs(path, &raw, spans)?;
    super::columns::check(path, &raw, spans, kind, &resolved)?;
    Ok(Experiment {
        file: path.to_path_buf(),
        root,
        name,
        kind,
        raw,
        points: resolved,
        source_hash: catalogue.source_hash(),
    })
}

/// Where a parameter key is written in the file: params, a sweep axis, a zip group or derived.
fn param_location(spans: &SpanIndex, key: &str) -> String {
    let mut candidates = vec![format!("params.{key}"), format!("sweep.{key}"), format!("derived.{key}")];
    candidates.extend((0..64).map(|i| format!("sweep.zip[{i}].{key}")));
    candidates.into_iter().find(|c| spans.line_col(c).is_some()).unwrap_or_else(|| format!("params.{key}"))
}

/// Stable point id from the kind name and the canonical parameters (keys sorted).
pub fn point_id(kind: &str, canonical: &toml::Table) -> String {
    let mut h = blake3::Hasher::new();
    h.update(kind.as_bytes());
    h.update(b"\0");
    h.update(crate::canonical::canonical_string(canonical).as_bytes());
    h.finalize().to_hex()[..16].to_string()
}

fn project_root(path: &Path) -> PathBuf {
    let abs = std::path::absolute(path).unwrap_or_else(|_| path.to_path_buf());
    abs.ancestors()
        .find(|a| a.file_name().is_some_and(|n| n == "experiments"))
        .and_then(|e| e.parent())
        .map(Path::to_path_buf)
        .unwrap_or_else(|| std::env::current_dir().unwrap_or_else(|_| PathBuf::from(".")))
}

/// Plots, checks and expectations must refer to sensible things; tables and columns are only
/// known after running, so those are checked then.
fn validate_outputs(path: &Path, raw: &RawFile, spans: &SpanIndex) -> Result<()> {
    let mut names = std::collections::HashSet::new();
    for (i, p) in raw.plots.iter().enumerate() {
        let key = format!("plots[{i}]");
        if p.name.is_empty() || !p.name.chars().all(|c| c.is_ascii_alphanumeric() || "_-".contains(c)) {
            return Err(Error::config(
                path,
                spans.line_col(&format!("{key}.name")),
                Some(format!("{key}.name")),
                "plot names must be non-empty and use letters, digits, _ or -",
            ));
        }
        if !names.insert(&p.name) {
            return Err(Error::config(
                path,
                spans.line_col(&key),
                Some(format!("{key}.name")),
                format!("plot name `{}` is used twice", p.name),
            ));
        }
    }
    for (c, t) in raw.checks.columns.iter().map(|(c, t)| (c.as_str(), t)).chain([("default", &raw.checks.default)]) {
        if !(t.abs >= 0.0 && t.rel >= 0.0) {
            let key = format!("checks.columns.{c}");
            return Err(Error::config(path, spans.line_col(&key), Some(key), "tolerances must be ≥ 0"));
        }
    }
    for (i, e) in raw.expect.iter().enumerate() {
        if !(e.abs >= 0.0 && e.rel >= 0.0) {
            let key = format!("expect[{i}]");
            return Err(Error::config(path, spans.line_col(&key), Some(key), "tolerances must be ≥ 0"));
        }
    }
    Ok(())
}
