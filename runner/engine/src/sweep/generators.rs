//! Axis values: explicit lists and the `linspace`, `range`, `geomspace` generators.

/// Generated axes are capped to catch typos like `range = [0, 1e9, 1]`.
const MAX_AXIS: usize = 1_000_000;

/// The values of one axis, generated on demand: a generated axis of 10⁶ values costs a few
/// bytes until a point asks for its value.
#[derive(Debug, Clone, PartialEq)]
pub enum AxisValues {
    /// An explicit list.
    List(Vec<toml::Value>),
    /// `n` floats from `a` to `b`, both ends exact, at `a + (b − a)·t`.
    Linspace { a: f64, b: f64, n: usize },
    /// `n` floats from `a` to `b`, both ends exact, at `a·(b/a)^t`.
    Geomspace { a: f64, b: f64, n: usize },
    /// `n` integers `start + i·step`.
    IntRange { start: i64, step: i64, n: usize },
    /// `n` floats `start + i·step`.
    FloatRange { start: f64, step: f64, n: usize },
}

impl AxisValues {
    /// Number of values.
    pub fn len(&self) -> usize {
        match self {
            AxisValues::List(v) => v.len(),
            AxisValues::Linspace { n, .. }
            | AxisValues::Geomspace { n, .. }
            | AxisValues::IntRange { n, .. }
            | AxisValues::FloatRange { n, .. } => *n,
        }
    }
    /// Whether the axis has no values (never, once parsed).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
    /// Value `i` (`i < len`).
    pub fn get(&self, i: usize) -> toml::Value {
        match *self {
            AxisValues::List(ref v) => v[i].clone(),
            AxisValues::Linspace { a, b, n } => toml::Value::Float(spaced(a, b, n, i, |t| a + (b - a) * t)),
            AxisValues::Geomspace { a, b, n } => toml::Value::Float(spaced(a, b, n, i, |t| a * (b / a).powf(t))),
            // Every value lies between start and stop, so it fits an i64.
            AxisValues::IntRange { start, step, .. } => {
                toml::Value::Integer((start as i128 + i as i128 * step as i128) as i64)
            }
            AxisValues::FloatRange { start, step, .. } => toml::Value::Float(start + i as f64 * step),
        }
    }
    /// All values (tests and small axes).
    pub fn to_vec(&self) -> Vec<toml::Value> {
        (0..self.len()).map(|i| self.get(i)).collect()
    }
}

/// Values of one axis: a non-empty array, or an inline table with exactly one of
/// `values = [...]`, `linspace = [a, b, n]` (n ≥ 1 points, both ends included),
/// `range = [start, stop, step]` (stop excluded; integers if all three are), or
/// `geomspace = [a, b, n]` (a, b > 0, both ends included).
pub fn axis_values(value: &toml::Value) -> Result<AxisValues, String> {
    match value {
        toml::Value::Array(a) if a.is_empty() => Err("empty list: a sweep axis needs at least one value".into()),
        toml::Value::Array(a) => Ok(AxisValues::List(a.clone())),
        toml::Value::Table(t) if t.len() == 1 => {
            let (name, args) = t.iter().next().expect("one entry");
            match name.as_str() {
                "values" => axis_values(args),
                "linspace" => linspace(args),
                "range" => range(args),
                "geomspace" => geomspace(args),
                other => Err(format!("unknown generator `{other}` (expected values, linspace, range or geomspace)")),
            }
        }
        toml::Value::Table(_) => {
            Err("a generator table needs exactly one of values, linspace, range, geomspace".into())
        }
        other => Err(format!(
            "expected a list of values or a generator table, found a {} (to fix a value, put it in [params])",
            other.type_str()
        )),
    }
}

fn three_numbers(args: &toml::Value, what: &str) -> Result<[f64; 3], String> {
    let a = args.as_array().filter(|a| a.len() == 3).ok_or(format!("`{what}` takes three numbers [a, b, n]"))?;
    let mut out = [0.0; 3];
    for (o, v) in out.iter_mut().zip(a) {
        *o = super::numeric(v).filter(|x| x.is_finite()).ok_or(format!("`{what}` arguments must be finite numbers"))?;
    }
    Ok(out)
}

fn count(n: f64, what: &str) -> Result<usize, String> {
    if n >= 1.0 && n.fract() == 0.0 && n <= MAX_AXIS as f64 {
        Ok(n as usize)
    } else {
        Err(format!("`{what}` count must be an integer in 1..={MAX_AXIS}, got {n}"))
    }
}

fn linspace(args: &toml::Value) -> Result<AxisValues, String> {
    let [a, b, n] = three_numbers(args, "linspace")?;
    Ok(AxisValues::Linspace { a, b, n: count(n, "linspace")? })
}

fn geomspace(args: &toml::Value) -> Result<AxisValues, String> {
    let [a, b, n] = three_numbers(args, "geomspace")?;
    if !(a > 0.0 && b > 0.0) {
        return Err(format!("`geomspace` needs positive ends, got [{a}, {b}]"));
    }
    Ok(AxisValues::Geomspace { a, b, n: count(n, "geomspace")? })
}

/// Value `i` of `n` at `at(i / (n−1))`, with both ends exactly `a` and `b`.
fn spaced(a: f64, b: f64, n: usize, i: usize, at: impl Fn(f64) -> f64) -> f64 {
    if i == 0 {
        a
    } else if i == n - 1 {
        b
    } else {
        at(i as f64 / (n - 1) as f64)
    }
}

fn range(args: &toml::Value) -> Result<AxisValues, String> {
    let a = args.as_array().filter(|a| a.len() == 3).ok_or("`range` takes three numbers [start, stop, step]")?;
    if let [toml::Value::Integer(s), toml::Value::Integer(e), toml::Value::Integer(st)] = a.as_slice() {
        let n = integer_range_len(*s, *e, *st)?;
        if n == 0 || n > MAX_AXIS as u128 {
            return Err(format!("`range` [{s}, {e}, {st}] has {n} values; it needs 1..={MAX_AXIS}"));
        }
        return Ok(AxisValues::IntRange { start: *s, step: *st, n: n as usize });
    }
    let [s, e, st] = three_numbers(args, "range")?;
    if st == 0.0 {
        return Err("`range` step must not be zero".into());
    }
    let n = ((e - s) / st).ceil();
    Ok(AxisValues::FloatRange { start: s, step: st, n: count(n, "range")? })
}

/// Exact number of values of the integer range `[s, e)` with step `st`: ⌈(e − s)/st⌉ when the step
/// points from s towards e, else 0. Computed in i128/u128, where no i64 input can overflow.
pub(crate) fn integer_range_len(s: i64, e: i64, st: i64) -> Result<u128, String> {
    if st == 0 {
        return Err("`range` step must not be zero".into());
    }
    let (span, step) = (e as i128 - s as i128, st as i128);
    if span == 0 || (span > 0) != (step > 0) {
        return Ok(0);
    }
    Ok(span.unsigned_abs().div_ceil(step.unsigned_abs()))
}
