//! Loading: text → `RawFile` (spanned errors) → overrides → sweep → canonical points.

use std::path::{Path, PathBuf};

use super::limits::{human_bytes, Limits};
use super::model::RawFile;
use super::spans::SpanIndex;
use crate::catalogue::{Catalogue, DynKind};
use crate::error::{Error, Result};
use crate::input::{read_regular, read_regular_limited};
use crate::kind::Estimate;
use crate::sweep;

use super::points::{self, Compact};
use super::Points;

/// One `--set key=value`.
#[derive(Debug, Clone, PartialEq)]
pub struct Override {
    /// The argument as given (`n=25`), for error messages.
    pub arg: String,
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
    Ok(Override { arg: s.to_string(), path: key.to_string(), value })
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
    /// The kind's estimate of the point's memory and work (within the load's [`Limits`]).
    pub estimate: Estimate,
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
    /// The validated points, each rebuilt from its sweep index when asked for.
    pub points: Points,
    /// The catalogue's source hash (the cache's code version; see [`Catalogue::with_source_hash`]).
    pub source_hash: Option<&'static str>,
    /// The `--set` arguments applied to this experiment, as given (a `NAME.` target prefix
    /// included).
    pub overrides: Vec<String>,
}

impl Experiment {
    /// Directory of the experiment file.
    pub fn base_dir(&self) -> PathBuf {
        self.file.parent().map(Path::to_path_buf).unwrap_or_else(|| PathBuf::from("."))
    }

    /// The declared input files of point `p` (relative to the experiment file), each with its
    /// bytes or the reason it could not be read.
    pub fn read_inputs(&self, p: &ResolvedPoint) -> Vec<(String, std::result::Result<Vec<u8>, String>)> {
        let base = self.base_dir();
        self.kind.input_files(&p.canonical).into_iter().map(|f| (f.clone(), read_regular(&base.join(&f)))).collect()
    }
}

/// Loads `path` (following `include`s) into the experiments it defines, in order.
///
/// An override `NAME.KEY=VALUE` whose first segment is not a top-level key applies only to the
/// experiment named `NAME` (`square.n=25`, `square.sweep.n=[15, 30]`); every other override
/// applies to every experiment of the run.
pub fn load(catalogue: &Catalogue, path: &Path, overrides: &[Override]) -> Result<Vec<Experiment>> {
    load_limited(catalogue, path, overrides, &Limits::default())
}

/// [`load`], rejecting every point whose estimate exceeds `limits` (naming the file, the point,
/// the parameters that drive the estimate with their position, the estimate and the limit).
pub fn load_limited(
    catalogue: &Catalogue,
    path: &Path,
    overrides: &[Override],
    limits: &Limits,
) -> Result<Vec<Experiment>> {
    let mut out = Vec::new();
    let mut ctx = LoadContext { catalogue, overrides, limits, stack: Vec::new() };
    load_into(&mut ctx, path, &mut out)?;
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
    for o in overrides.iter().filter(|o| targets_one(o)) {
        if !out.iter().any(|e| e.overrides.contains(&o.arg)) {
            let known: Vec<&str> = out.iter().map(|e| e.name.as_str()).collect();
            return Err(Error::Usage(format!(
                "--set `{}`: `{}` is neither a top-level key nor an experiment of this run (experiments: {}); \
                 use params.KEY=…, sweep.KEY=…, a bare parameter KEY=…, or NAME.KEY=… for one experiment",
                o.arg,
                o.path.split('.').next().unwrap_or(""),
                known.join(", ")
            )));
        }
    }
    Ok(out)
}

/// The top-level keys of an experiment file.
const TOP: [&str; 10] =
    ["name", "kind", "description", "include", "params", "sweep", "derived", "plots", "checks", "expect"];

/// Whether an override names one experiment (`NAME.KEY=…`).
fn targets_one(o: &Override) -> bool {
    let first = o.path.split(['.', '[']).next().unwrap_or("");
    o.path.contains('.') && !TOP.contains(&first)
}

/// The overrides that apply to the experiment named `name`, with a `name.` prefix removed.
fn overrides_for(name: Option<&str>, overrides: &[Override]) -> Vec<Override> {
    overrides
        .iter()
        .filter_map(|o| {
            if !targets_one(o) {
                return Some(o.clone());
            }
            let rest = o.path.strip_prefix(name?)?.strip_prefix('.')?;
            Some(Override { path: rest.to_string(), ..o.clone() })
        })
        .collect()
}

/// What every file of one load shares.
struct LoadContext<'a> {
    catalogue: &'a Catalogue,
    overrides: &'a [Override],
    limits: &'a Limits,
    /// The files being included (for cycles).
    stack: Vec<PathBuf>,
}

fn load_into(ctx: &mut LoadContext, path: &Path, out: &mut Vec<Experiment>) -> Result<()> {
    let overrides = ctx.overrides;
    let canonical = path.canonicalize().map_err(|e| Error::io(path, e))?;
    let text = read_text(path)?;
    let spans = SpanIndex::new(&text);
    let plain = toml::from_str::<toml::Table>(&text).ok();
    let name = plain.as_ref().and_then(|t| t.get("name")?.as_str().map(String::from));
    // An aggregate file passes the overrides on to the files it includes.
    let aggregate = plain.as_ref().is_some_and(|t| t.contains_key("include"));
    let mine = if aggregate { Vec::new() } else { overrides_for(name.as_deref(), overrides) };
    let raw = parse_raw(path, &text, &spans, &mine)?;
    if let Some(includes) = &raw.include {
        if raw.kind.is_some() || !raw.params.is_empty() || !raw.sweep.is_empty() {
            return Err(Error::config(
                path,
                spans.line_col("include"),
                Some("include".into()),
                "a file with `include` may not also define kind, params or sweep",
            ));
        }
        ctx.stack.push(canonical);
        let dir = path.parent().unwrap_or(Path::new("."));
        for (i, inc) in includes.iter().enumerate() {
            let key = format!("include[{i}]");
            let at = |message: String| Error::config(path, spans.locate(&key, "include"), Some(key.clone()), message);
            let target = dir.join(inc);
            let resolved = target
                .canonicalize()
                .map_err(|e| at(format!("cannot read included file `{}`: {e}", target.display())))?;
            if let Some(first) = ctx.stack.iter().position(|p| *p == resolved) {
                let chain: Vec<String> = ctx.stack[first..].iter().map(|p| p.display().to_string()).collect();
                return Err(at(format!("include cycle: {} → {}", chain.join(" → "), resolved.display())));
            }
            if !resolved.is_file() {
                return Err(at(format!("included `{}` is not a regular file", target.display())));
            }
            load_into(ctx, &target, out)?;
        }
        ctx.stack.pop();
        return Ok(());
    }
    let mut exp = resolve(ctx.catalogue, ctx.limits, path, raw, &spans, &mine)?;
    exp.overrides = mine.iter().map(|o| o.arg.clone()).collect();
    out.push(exp);
    Ok(())
}

/// Largest experiment file read (bytes): far above any hand-written file.
pub const MAX_FILE_BYTES: u64 = 16 << 20;

/// Reads an experiment file: a regular file of at most [`MAX_FILE_BYTES`], valid UTF-8 (an
/// invalid byte is reported with its line and column).
fn read_text(path: &Path) -> Result<String> {
    let bytes =
        read_regular_limited(path, MAX_FILE_BYTES).map_err(|m| Error::Io { path: path.to_path_buf(), message: m })?;
    String::from_utf8(bytes).map_err(|e| {
        let good = e.utf8_error().valid_up_to();
        let text = String::from_utf8_lossy(&e.as_bytes()[..good]).into_owned();
        let lc = SpanIndex::new(&text).offset_to_line_col(good);
        Error::config(path, Some(lc), None, format!("invalid UTF-8 (byte 0x{:02x})", e.as_bytes()[good]))
    })
}

/// Strict typed parse; with overrides the typed parse runs on the overridden table and an error
/// that the file alone does not have names the `--set` argument that caused it.
fn parse_raw(path: &Path, text: &str, spans: &SpanIndex, overrides: &[Override]) -> Result<RawFile> {
    let spanned_error = |e: toml::de::Error| {
        let offset = e.span().map(|s| s.start);
        let lc = offset.map(|o| spans.offset_to_line_col(o));
        let key = offset.and_then(|o| spans.path_at(o)).map(String::from);
        Error::config(path, lc, key, e.message().trim().to_string())
    };
    let from_file: RawFile = toml::from_str(text).map_err(spanned_error)?;
    if overrides.is_empty() {
        return Ok(from_file);
    }
    let mut table: toml::Table = toml::from_str(text).map_err(spanned_error)?;
    for o in overrides {
        apply_override(&mut table, o).map_err(|m| override_error(path, o, m))?;
        let typed: std::result::Result<RawFile, _> = toml::Value::Table(table.clone()).try_into();
        if let Err(e) = typed {
            return Err(override_error(path, o, e.message().trim().to_string()));
        }
    }
    Ok(toml::Value::Table(table).try_into().expect("checked after the last override"))
}

fn override_error(path: &Path, o: &Override, message: String) -> Error {
    Error::config(path, None, Some(o.path.clone()), format!("--set `{}`: {message}", o.arg))
}

/// Applies one override to the file's table.
///
/// - `KEY=V` (a bare parameter) pins `KEY` to `V` where it is written, so that it keeps its
///   column and the table keeps its column order: a plain axis becomes the one-value axis `[V]`;
///   in a `[[sweep.zip]]` group the rows whose `KEY` equals `V` are kept (every row takes `V`
///   when none does, the other keys still varying together); of the `[[sweep.points]]` sets
///   those whose `KEY` equals `V` are kept (every set takes `V` when none does); a `[derived]`
///   `KEY` becomes the constant expression `V`. A key written nowhere is fixed in `params`.
/// - `sweep.KEY=VALUES` sweeps `KEY` (removing a fixed `params.KEY`); if `KEY` is in a zip group
///   it replaces that column (same length as the group's other columns).
/// - Any other dotted path sets exactly that key; `[i]` selects an array element:
///   `sweep.zip[0].k=[1, 2]`, `sweep.points[1].n=30`, `sweep.zip[0]={ n = [1], k = [2] }`.
fn apply_override(table: &mut toml::Table, o: &Override) -> std::result::Result<(), String> {
    let segments: Vec<&str> = o.path.split('.').collect();
    if let [key] = segments.as_slice() {
        if !TOP.contains(key) {
            if pin_swept(table, key, &o.value)? || pin_derived(table, key, &o.value)? {
                return Ok(());
            }
            return set_path(table, &["params", key], o.value.clone());
        }
    }
    if let ["sweep", key] = segments.as_slice() {
        if !["zip", "points"].contains(key) {
            if let Some(toml::Value::Table(p)) = table.get_mut("params") {
                p.remove(*key);
            }
            if let Some(g) = zip_group_of(table, key) {
                return replace_zip_column(table, g, key, o);
            }
            if points_mention(table, key) {
                return Err(format!(
                    "`{key}` is set by [[sweep.points]]; replace the list: --set 'sweep.points=[{{ {key} = …, … }}, …]', \
                     one set: --set 'sweep.points[0].{key}=…', or fix it everywhere: --set '{key}=…'"
                ));
            }
        }
    }
    set_path(table, &segments, o.value.clone())
}

/// Pins a swept `key` to `value` in place (see [`apply_override`]); `false` if it is not swept.
fn pin_swept(table: &mut toml::Table, key: &str, value: &toml::Value) -> std::result::Result<bool, String> {
    let Some(toml::Value::Table(sweep)) = table.get_mut("sweep") else { return Ok(false) };
    let mut pinned = false;
    if sweep.contains_key(key) {
        sweep.insert(key.to_string(), toml::Value::Array(vec![value.clone()]));
        pinned = true;
    }
    if let Some(toml::Value::Array(groups)) = sweep.get_mut("zip") {
        for g in groups.iter_mut().filter_map(toml::Value::as_table_mut) {
            if let Some(column) = g.get(key) {
                let cells = sweep::axis_values(column)?.to_vec();
                keep_rows(g, key, &cells, value)?;
                pinned = true;
            }
        }
    }
    if let Some(toml::Value::Array(sets)) = sweep.get_mut("points") {
        if sets.iter().any(|t| t.get(key).is_some()) {
            let matching = |t: &toml::Value| t.get(key).is_some_and(|v| same_value(v, value));
            if sets.iter().any(matching) {
                sets.retain(|t| t.get(key).is_none_or(|v| same_value(v, value)));
            }
            for t in sets.iter_mut().filter_map(toml::Value::as_table_mut) {
                t.insert(key.to_string(), value.clone());
            }
            pinned = true;
        }
    }
    Ok(pinned)
}

/// Keeps the rows of zip group `g` whose `key` equals `value`; every row takes `value` if none does.
fn keep_rows(
    g: &mut toml::Table,
    key: &str,
    cells: &[toml::Value],
    value: &toml::Value,
) -> std::result::Result<(), String> {
    let rows: Vec<usize> = (0..cells.len()).filter(|&r| same_value(&cells[r], value)).collect();
    if rows.is_empty() {
        g.insert(key.to_string(), toml::Value::Array(vec![value.clone(); cells.len()]));
        return Ok(());
    }
    for (_, column) in g.iter_mut() {
        let all = sweep::axis_values(column)?.to_vec();
        *column = toml::Value::Array(rows.iter().filter_map(|&r| all.get(r).cloned()).collect());
    }
    Ok(())
}

/// A `[derived]` `key` becomes the constant `value`; `false` if `key` is not derived.
fn pin_derived(table: &mut toml::Table, key: &str, value: &toml::Value) -> std::result::Result<bool, String> {
    let Some(toml::Value::Table(d)) = table.get_mut("derived") else { return Ok(false) };
    if !d.contains_key(key) {
        return Ok(false);
    }
    let constant = match value {
        toml::Value::Integer(i) => i.to_string(),
        toml::Value::Float(x) if x.is_finite() => crate::canonical::format_float(*x),
        other => return Err(format!("`{key}` is derived, so it takes a finite number, not {}", other.type_str())),
    };
    d.insert(key.to_string(), toml::Value::String(constant));
    Ok(true)
}

/// Equal as sweep values: numbers by value (`25` and `25.0` agree), anything else exactly.
fn same_value(a: &toml::Value, b: &toml::Value) -> bool {
    match (sweep::numeric(a), sweep::numeric(b)) {
        (Some(x), Some(y)) => x == y,
        _ => a == b,
    }
}

fn zip_group_of(table: &toml::Table, key: &str) -> Option<usize> {
    table.get("sweep")?.get("zip")?.as_array()?.iter().position(|g| g.get(key).is_some())
}

fn points_mention(table: &toml::Table, key: &str) -> bool {
    let points = table.get("sweep").and_then(|s| s.get("points")).and_then(toml::Value::as_array);
    points.is_some_and(|p| p.iter().any(|t| t.get(key).is_some()))
}

/// `sweep.KEY=VALUES` for a zipped key: replaces its column if the lengths agree.
fn replace_zip_column(table: &mut toml::Table, g: usize, key: &str, o: &Override) -> std::result::Result<(), String> {
    let group = table["sweep"]["zip"][g].as_table().expect("zip group is a table").clone();
    let new_len = sweep::axis_values(&o.value)?.len();
    let others: Vec<(String, usize)> = group
        .iter()
        .filter(|(k, _)| k.as_str() != key)
        .filter_map(|(k, v)| Some((k.clone(), sweep::axis_values(v).ok()?.len())))
        .collect();
    if let Some((other, len)) = others.iter().find(|(_, len)| *len != new_len) {
        let keys: Vec<String> = group.keys().map(|k| format!("{k} = […]")).collect();
        return Err(format!(
            "`{key}` is zipped with `{other}` ({len} values) in [[sweep.zip]] group {g}, and {new_len} values were given; \
             give {len} values, replace the whole group: --set 'sweep.zip[{g}]={{ {} }}', \
             or fix it: --set '{key}=…'",
            keys.join(", ")
        ));
    }
    set_path(table, &["sweep", &format!("zip[{g}]"), key], o.value.clone())
}

/// Sets the value at a dotted path; `name[i]` steps into element `i` of an existing array.
fn set_path(table: &mut toml::Table, segments: &[&str], value: toml::Value) -> std::result::Result<(), String> {
    let (last, parents) = segments.split_last().expect("non-empty path");
    let mut t = table;
    for seg in parents {
        let slot = step(t, seg)?;
        if !slot.is_table() {
            *slot = toml::Value::Table(Default::default());
        }
        t = slot.as_table_mut().expect("just made a table");
    }
    match last.split_once('[') {
        None => {
            t.insert(last.to_string(), value);
        }
        Some(_) => *step(t, last)? = value,
    }
    Ok(())
}

/// The slot `seg` (`key` or `key[i]`) of a table, creating a missing plain key.
fn step<'t>(t: &'t mut toml::Table, seg: &str) -> std::result::Result<&'t mut toml::Value, String> {
    let Some((name, index)) = seg.split_once('[') else {
        return Ok(t.entry(seg.to_string()).or_insert_with(|| toml::Value::Table(Default::default())));
    };
    let i: usize = index.strip_suffix(']').and_then(|i| i.parse().ok()).ok_or(format!("bad index in `{seg}`"))?;
    let array = t.get_mut(name).and_then(toml::Value::as_array_mut).ok_or(format!("`{name}` is not an array"))?;
    let len = array.len();
    array.get_mut(i).ok_or(format!("`{name}` has {len} element(s); there is no [{i}]"))
}

fn resolve(
    catalogue: &Catalogue,
    limits: &Limits,
    path: &Path,
    raw: RawFile,
    spans: &SpanIndex,
    overrides: &[Override],
) -> Result<Experiment> {
    let err = |key: &str, msg: String| match overridden(overrides, key) {
        Some(o) => override_error(path, o, msg),
        None => Error::config(path, spans.locate(key, "kind"), Some(key.to_string()), msg),
    };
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
    let param_names = points::kind_params(kind);
    let is_param = |k: &str| param_names.contains(&k);
    // Every point is expanded, validated and hashed here; only its id and estimate are kept.
    let mut kept = Vec::with_capacity(sweep::count(&spec).map_err(|(k, m)| err(&k, m))?);
    for p in sweep::points(&spec, &raw.params, &is_param).map_err(|(k, m)| err(&k, m))? {
        let p = p.map_err(|(k, m)| err(&k, m))?;
        let at = if p.varying.is_empty() { String::new() } else { format!(" (at sweep point {})", p.index) };
        let (canonical, estimate) = kind.canonicalize_estimated(&p.params).map_err(|e| {
            let key = e.key.as_deref().map(|k| param_location(&spec, spans, k, p.index)).unwrap_or("params".into());
            err(&key, format!("{}{at}", e.reason))
        })?;
        let estimate = with_inputs(kind, path, &canonical, estimate);
        if let Some(why) = over_limit(&estimate, limits, &canonical) {
            let keys: Vec<String> = estimate.drivers.iter().map(|k| param_location(&spec, spans, k, p.index)).collect();
            let key = keys.first().cloned().unwrap_or_else(|| "params".into());
            let more = keys.iter().skip(1).map(|k| format!(", {k}{}", position(spans, k))).collect::<String>();
            return Err(err(&key, format!("sweep point {}: {why}{more}", p.index)));
        }
        kept.push(Compact::new(&point_id(kind.name(), &canonical), &estimate));
    }
    let points = Points::new(kind, spec, raw.params.clone(), kept);
    let root = project_root(path);
    validate_outputs(path, &raw, spans)?;
    super::columns::check(path, &raw, spans, kind, points.columns())?;
    Ok(Experiment {
        file: path.to_path_buf(),
        root,
        name,
        kind,
        raw,
        points,
        source_hash: catalogue.source_hash(),
        overrides: Vec::new(),
    })
}

/// The point's estimate given the contents of its declared input files (relative to the
/// experiment file `path`). If one cannot be read, the parameters' estimate stands; the read
/// error is reported when the point reads its inputs.
fn with_inputs(kind: &dyn DynKind, path: &Path, canonical: &toml::Table, estimate: Estimate) -> Estimate {
    let files = kind.input_files(canonical);
    if files.is_empty() {
        return estimate;
    }
    let base = path.parent().unwrap_or_else(|| Path::new("."));
    let Ok(contents) = files.iter().map(|f| read_regular(&base.join(f))).collect::<std::result::Result<Vec<_>, _>>()
    else {
        return estimate;
    };
    let views: Vec<&[u8]> = contents.iter().map(Vec::as_slice).collect();
    kind.estimate_with_inputs(canonical, &views).unwrap_or(estimate)
}

/// Why `e` exceeds `limits` (naming the estimate, the limit, the flag and the driving parameters
/// with their values), or `None` if it is within them.
fn over_limit(e: &Estimate, limits: &Limits, canonical: &toml::Table) -> Option<String> {
    if e.bytes <= limits.max_memory && e.work <= limits.max_work {
        return None;
    }
    let drivers: Vec<String> =
        e.drivers.iter().map(|k| canonical.get(*k).map_or(k.to_string(), |v| format!("{k} = {v}"))).collect();
    let from = if drivers.is_empty() { String::new() } else { format!(" (from {})", drivers.join(", ")) };
    if !(e.bytes <= limits.max_memory) {
        return Some(format!(
            "estimated peak memory {}{from} exceeds the limit {} (raise it with --max-memory)",
            human_bytes(e.bytes),
            human_bytes(limits.max_memory)
        ));
    }
    if !(e.work <= limits.max_work) {
        return Some(format!(
            "estimated work {:.3e} operations{from} exceeds the limit {:.3e} (raise it with --max-work)",
            e.work, limits.max_work
        ));
    }
    None
}

/// ` (line:col)` of a dotted key, if the file has it.
fn position(spans: &SpanIndex, key: &str) -> String {
    spans.line_col(key).map_or(String::new(), |(l, c)| format!(" (at {l}:{c})"))
}

/// The override that set `key` (a dotted path of the overridden file), if any.
fn overridden<'o>(overrides: &'o [Override], key: &str) -> Option<&'o Override> {
    let bare = |o: &Override| (!o.path.contains('.')).then(|| format!("params.{}", o.path));
    overrides.iter().rev().find(|o| {
        let p = bare(o).unwrap_or_else(|| o.path.clone());
        key == p
            || key.starts_with(&format!("{p}."))
            || key.starts_with(&format!("{p}["))
            || (!o.path.contains('.') && key.rsplit('.').next() == Some(o.path.as_str()))
    })
}

/// Where a parameter key is written in the file: the sweep axis that sets it at point `index`,
/// `derived`, or `params`.
fn param_location(spec: &sweep::SweepSpec, spans: &SpanIndex, key: &str, index: usize) -> String {
    if let Some(axis) = spec.axes.iter().find(|a| a.keys.iter().any(|k| k == key)) {
        if let sweep::AxisSource::Points(sets) = &axis.values {
            // The point set this point took: index → pick of this axis (last axis fastest).
            let after: usize =
                spec.axes.iter().skip_while(|a| !std::ptr::eq(*a, axis)).skip(1).map(|a| a.len()).product();
            let pick = (index / after.max(1)) % sets.len();
            let written = format!("sweep.points[{pick}].{key}");
            if spans.line_col(&written).is_some() {
                return written;
            }
            return format!("sweep.points[{pick}]");
        }
        return sweep::key_path(axis, key);
    }
    if spec.derived.iter().any(|(k, _)| k == key) {
        return format!("derived.{key}");
    }
    format!("params.{key}")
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
