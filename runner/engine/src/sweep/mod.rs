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

pub use generators::axis_values;

/// Upper bound on the number of points of one file (a typo guard, not a performance limit).
pub const MAX_POINTS: usize = 10_000_000;

/// A sweep problem: the dotted key it concerns and why.
pub type SweepError = (String, String);

/// One axis: a list of assignment sets.
#[derive(Debug, Clone, PartialEq)]
pub struct Axis {
    /// Keys this axis assigns (column order of the output).
    pub keys: Vec<String>,
    /// One entry per value of the axis: the assignments.
    pub values: Vec<Vec<(String, toml::Value)>>,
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
    /// Fixed, swept and derived parameters merged.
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
                let values = axis_values(value).map_err(|m| (format!("sweep.{key}"), m))?;
                axes.push(Axis {
                    keys: vec![key.clone()],
                    values: values.into_iter().map(|v| vec![(key.clone(), v)]).collect(),
                });
            }
        }
    }
    let mut seen = std::collections::HashSet::new();
    for axis in &axes {
        for k in &axis.keys {
            if !seen.insert(k.clone()) {
                return Err((format!("sweep.{k}"), format!("`{k}` is swept by more than one axis")));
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
            let values = (0..len).map(|i| columns.iter().map(|(k, c)| (k.clone(), c[i].clone())).collect()).collect();
            Ok(Axis { keys: columns.iter().map(|(k, _)| k.clone()).collect(), values })
        })
        .collect()
}

fn parse_points(value: &toml::Value) -> Result<Axis, SweepError> {
    let list = value
        .as_array()
        .filter(|a| !a.is_empty())
        .ok_or(("sweep.points".to_string(), "expected a non-empty array of tables `[[sweep.points]]`".to_string()))?;
    let mut keys: Vec<String> = Vec::new();
    let mut values = Vec::new();
    for (i, p) in list.iter().enumerate() {
        let t = p.as_table().ok_or((format!("sweep.points[{i}]"), "expected a table".to_string()))?;
        for k in t.keys() {
            if !keys.contains(k) {
                keys.push(k.clone());
            }
        }
        values.push(t.iter().map(|(k, v)| (k.clone(), v.clone())).collect());
    }
    Ok(Axis { keys, values })
}

/// Expands the sweep over the fixed parameters. Errors: a key both fixed and swept, too many
/// points, a derived expression that fails or shadows a parameter.
pub fn expand(spec: &SweepSpec, fixed: &toml::Table) -> Result<Vec<Point>, SweepError> {
    for axis in &spec.axes {
        if let Some(k) = axis.keys.iter().find(|k| fixed.contains_key(*k)) {
            return Err((format!("sweep.{k}"), format!("`{k}` is both fixed in [params] and swept")));
        }
    }
    let total =
        spec.axes.iter().try_fold(1usize, |acc, a| acc.checked_mul(a.values.len()).filter(|&n| n <= MAX_POINTS));
    let total = total.ok_or(("sweep".to_string(), format!("the sweep has more than {MAX_POINTS} points")))?;
    let mut points = Vec::with_capacity(total);
    for index in 0..total {
        points.push(point_at(spec, fixed, index)?);
    }
    Ok(points)
}

/// The point at `index` of the product (last axis fastest).
fn point_at(spec: &SweepSpec, fixed: &toml::Table, index: usize) -> Result<Point, SweepError> {
    let mut picks = vec![0; spec.axes.len()];
    let mut rest = index;
    for (a, axis) in spec.axes.iter().enumerate().rev() {
        picks[a] = rest % axis.values.len();
        rest /= axis.values.len();
    }
    let mut params = fixed.clone();
    let mut varying = Vec::new();
    for (axis, &pick) in spec.axes.iter().zip(&picks) {
        let assigned = &axis.values[pick];
        for key in &axis.keys {
            // Explicit point sets may omit a key: it then takes its fixed value or the default.
            if let Some((_, v)) = assigned.iter().find(|(k, _)| k == key) {
                params.insert(key.clone(), v.clone());
                varying.push((key.clone(), v.clone()));
            } else {
                varying.push((key.clone(), toml::Value::String(String::new())));
            }
        }
    }
    for (name, src) in &spec.derived {
        if params.contains_key(name) {
            return Err((
                format!("derived.{name}"),
                format!("`{name}` is already a parameter; derived values must have new names"),
            ));
        }
        let vars: HashMap<String, f64> =
            params.iter().filter_map(|(k, v)| numeric(v).map(|x| (k.clone(), x))).collect();
        let x = expr::evaluate(src, &vars).map_err(|m| (format!("derived.{name}"), m))?;
        if !x.is_finite() {
            return Err((format!("derived.{name}"), format!("`{src}` evaluates to {x} at point {index}")));
        }
        let v = integral(x).map(toml::Value::Integer).unwrap_or(toml::Value::Float(x));
        params.insert(name.clone(), v.clone());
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
