//! Sweep expansion: `[sweep]` axes and `[derived]` expressions → an ordered list of points.
//!
//! Axes, in file order: each plain key is one axis (a list, or a `linspace`/`range`/`geomspace`
//! generator); each `[[sweep.zip]]` group is one axis whose keys vary together; `[[sweep.points]]`
//! is one axis of explicit parameter sets. The points are the cartesian product of the axes with
//! the **last axis varying fastest** (nested loops in file order). A file without `[sweep]` has
//! one point. Each point's id hashes the kind and its canonical parameters, so it is stable when
//! other points are added or reordered.

pub mod expr;
mod generators;

use std::collections::HashMap;

pub use generators::{axis_values, AxisValues};

/// Upper bound on the number of points of one file (a typo guard, and a bound on the work of
/// validating every point at load; a validated point is held as 24 bytes, see
/// `config::Points`).
pub const MAX_POINTS: usize = 1_000_000;

/// A sweep problem: the dotted key it concerns and why.
pub type SweepError = (String, String);

/// One axis: keys that vary together, and their values.
#[derive(Debug, Clone, PartialEq)]
pub struct Axis {
    /// Where it is written: `sweep.n`, `sweep.zip[0]` or `sweep.points`.
    pub origin: String,
    /// Keys this axis assigns (column order of the output).
    pub keys: Vec<String>,
    /// The values.
    pub values: AxisSource,
}

/// Values of an axis.
#[derive(Debug, Clone, PartialEq)]
pub enum AxisSource {
    /// One column per key, all of the same length (a plain axis or a zip group).
    Columns(Vec<AxisValues>),
    /// `[[sweep.points]]`: explicit parameter sets; a set may omit keys.
    Points(Vec<toml::Table>),
}

impl Axis {
    /// Number of values.
    pub fn len(&self) -> usize {
        match &self.values {
            AxisSource::Columns(c) => c[0].len(),
            AxisSource::Points(p) => p.len(),
        }
    }
    /// Whether the axis has no values (never, once parsed).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
    /// Value of key `k` (index into `keys`) at position `i`; `None` where a point set omits it.
    fn value(&self, k: usize, i: usize) -> Option<toml::Value> {
        match &self.values {
            AxisSource::Columns(c) => Some(c[k].get(i)),
            AxisSource::Points(p) => p[i].get(&self.keys[k]).cloned(),
        }
    }
}

/// The parsed sweep: axes plus derived expressions.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct SweepSpec {
    /// Axes in file order.
    pub axes: Vec<Axis>,
    /// `[derived]` name = expression, in file order.
    pub derived: Vec<(String, String)>,
}

/// One expanded point, before the kind canonicalizes it.
#[derive(Debug, Clone, PartialEq)]
pub struct Point {
    /// Position in the expansion order.
    pub index: usize,
    /// Fixed, swept and derived parameters merged (derived values only if they are parameters).
    pub params: toml::Table,
    /// Swept and derived keys with their values, in column order.
    pub varying: Vec<(String, toml::Value)>,
}

/// Parses `[sweep]` and `[derived]`.
pub fn parse(sweep: &toml::Table, derived: &toml::Table) -> Result<SweepSpec, SweepError> {
    let mut axes = Vec::new();
    for (key, value) in sweep {
        match key.as_str() {
            "zip" => axes.extend(parse_zip(value)?),
            "points" => axes.push(parse_points(value)?),
            _ => {
                let origin = format!("sweep.{key}");
                let values = axis_values(value).map_err(|m| (origin.clone(), m))?;
                axes.push(Axis { origin, keys: vec![key.clone()], values: AxisSource::Columns(vec![values]) });
            }
        }
    }
    let mut seen = HashMap::new();
    for axis in &axes {
        for k in &axis.keys {
            if let Some(first) = seen.insert(k.clone(), axis.origin.clone()) {
                return Err((
                    key_path(axis, k),
                    format!("`{k}` is swept by more than one axis (`{first}` and `{}`)", axis.origin),
                ));
            }
        }
    }
    let derived = derived
        .iter()
        .map(|(k, v)| match v {
            toml::Value::String(s) => Ok((k.clone(), s.clone())),
            other => {
                Err((format!("derived.{k}"), format!("expected an expression string, found {}", other.type_str())))
            }
        })
        .collect::<Result<Vec<_>, _>>()?;
    Ok(SweepSpec { axes, derived })
}

/// Dotted path of key `k` of an axis as written in the file.
pub fn key_path(axis: &Axis, k: &str) -> String {
    match &axis.values {
        AxisSource::Columns(c) if c.len() == 1 && axis.origin == format!("sweep.{k}") => axis.origin.clone(),
        AxisSource::Columns(_) => format!("{}.{k}", axis.origin),
        AxisSource::Points(p) => {
            let i = p.iter().position(|t| t.contains_key(k)).unwrap_or(0);
            format!("sweep.points[{i}].{k}")
        }
    }
}

fn parse_zip(value: &toml::Value) -> Result<Vec<Axis>, SweepError> {
    let groups =
        value.as_array().ok_or(("sweep.zip".to_string(), "expected an array of tables `[[sweep.zip]]`".to_string()))?;
    groups
        .iter()
        .enumerate()
        .map(|(g, group)| {
            let path = format!("sweep.zip[{g}]");
            let table = group.as_table().ok_or((path.clone(), "expected a table".to_string()))?;
            if table.is_empty() {
                return Err((path, "empty zip group".to_string()));
            }
            let mut columns = Vec::new();
            for (k, v) in table {
                columns.push((k.clone(), axis_values(v).map_err(|m| (format!("{path}.{k}"), m))?));
            }
            let len = columns[0].1.len();
            if let Some((k, c)) = columns.iter().find(|(_, c)| c.len() != len) {
                return Err((
                    format!("{path}.{k}"),
                    format!(
                        "zipped axes must have equal lengths: `{}` has {len} values, `{k}` has {}",
                        columns[0].0,
                        c.len()
                    ),
                ));
            }
            let (keys, values) = columns.into_iter().unzip();
            Ok(Axis { origin: path, keys, values: AxisSource::Columns(values) })
        })
        .collect()
}

fn parse_points(value: &toml::Value) -> Result<Axis, SweepError> {
    let list = value
        .as_array()
        .filter(|a| !a.is_empty())
        .ok_or(("sweep.points".to_string(), "expected a non-empty array of tables `[[sweep.points]]`".to_string()))?;
    let mut keys: Vec<String> = Vec::new();
    let mut sets = Vec::new();
    for (i, p) in list.iter().enumerate() {
        let t = p.as_table().ok_or((format!("sweep.points[{i}]"), "expected a table".to_string()))?;
        for k in t.keys() {
            if !keys.contains(k) {
                keys.push(k.clone());
            }
        }
        sets.push(t.clone());
    }
    Ok(Axis { origin: "sweep.points".into(), keys, values: AxisSource::Points(sets) })
}

/// Number of points, from the axis lengths alone (nothing is expanded). Errors above
/// [`MAX_POINTS`], with the exact count and the axes' lengths.
pub fn count(spec: &SweepSpec) -> Result<usize, SweepError> {
    let total = spec.axes.iter().try_fold(1u128, |acc, a| acc.checked_mul(a.len() as u128));
    match total {
        Some(n) if n <= MAX_POINTS as u128 => Ok(n as usize),
        _ => {
            let shown = total.map(|n| n.to_string()).unwrap_or_else(|| "more than 2^128".into());
            let axes: Vec<String> = spec.axes.iter().map(|a| format!("{} ({})", a.origin, a.len())).collect();
            Err((
                "sweep".to_string(),
                format!("the sweep has {shown} points ({}); the limit is {MAX_POINTS}", axes.join(" × ")),
            ))
        }
    }
}

/// Expands the sweep over the fixed parameters, one point at a time (a caller that stops at
/// the first bad point never builds the others). `is_param` says which derived names are kind
/// parameters; the other derived values are table columns only. Errors before the first point:
/// a key both fixed and swept, too many points.
pub fn points<'a>(
    spec: &'a SweepSpec,
    fixed: &'a toml::Table,
    is_param: &'a dyn Fn(&str) -> bool,
) -> Result<impl Iterator<Item = Result<Point, SweepError>> + 'a, SweepError> {
    for axis in &spec.axes {
        if let Some(k) = axis.keys.iter().find(|k| fixed.contains_key(*k)) {
            return Err((key_path(axis, k), format!("`{k}` is both fixed in [params] and swept")));
        }
    }
    let total = count(spec)?;
    Ok((0..total).map(move |index| point_at(spec, fixed, is_param, index)))
}

/// All points, every derived value a parameter (tests and small sweeps).
#[cfg(test)]
pub fn expand(spec: &SweepSpec, fixed: &toml::Table) -> Result<Vec<Point>, SweepError> {
    points(spec, fixed, &|_| true)?.collect()
}

/// The point at `index` of the product (last axis fastest).
pub(crate) fn point_at(
    spec: &SweepSpec,
    fixed: &toml::Table,
    is_param: &dyn Fn(&str) -> bool,
    index: usize,
) -> Result<Point, SweepError> {
    let mut picks = vec![0; spec.axes.len()];
    let mut rest = index;
    for (a, axis) in spec.axes.iter().enumerate().rev() {
        picks[a] = rest % axis.len();
        rest /= axis.len();
    }
    let mut params = fixed.clone();
    let mut varying = Vec::new();
    for (axis, &pick) in spec.axes.iter().zip(&picks) {
        for (k, key) in axis.keys.iter().enumerate() {
            // Explicit point sets may omit a key: it then takes its fixed value or the default.
            match axis.value(k, pick) {
                Some(v) => {
                    params.insert(key.clone(), v.clone());
                    varying.push((key.clone(), v));
                }
                None => varying.push((key.clone(), toml::Value::String(String::new()))),
            }
        }
    }
    let mut vars: HashMap<String, f64> =
        params.iter().filter_map(|(k, v)| numeric(v).map(|x| (k.clone(), x))).collect();
    for (name, src) in &spec.derived {
        if params.contains_key(name) || varying.iter().any(|(k, _)| k == name) {
            return Err((
                format!("derived.{name}"),
                format!("`{name}` is already a parameter; derived values must have new names"),
            ));
        }
        let x = expr::evaluate(src, &vars).map_err(|m| (format!("derived.{name}"), m))?;
        if !x.is_finite() {
            return Err((format!("derived.{name}"), format!("`{src}` evaluates to {x} at point {index}")));
        }
        let v = integral(x).map(toml::Value::Integer).unwrap_or(toml::Value::Float(x));
        vars.insert(name.clone(), x);
        if is_param(name) {
            params.insert(name.clone(), v.clone());
        }
        varying.push((name.clone(), v));
    }
    Ok(Point { index, params, varying })
}
/// Numeric value of a TOML integer or float.
pub fn numeric(v: &toml::Value) -> Option<f64> {
    match v {
        toml::Value::Integer(i) => Some(*i as f64),
        toml::Value::Float(x) => Some(*x),
        _ => None,
    }
}

/// An exactly integral float within ±2⁵³ as an integer (derived counts like `2*n+1`).
fn integral(x: f64) -> Option<i64> {
    (x.fract() == 0.0 && x.abs() < 9.007_199_254_740_992e15).then_some(x as i64)
}

#[cfg(test)]
mod tests;
