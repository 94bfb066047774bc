//! Axis values: explicit lists and the `linspace`, `range`, `geomspace` generators.

/// Generated axes are capped to catch typos like `range = [0, 1e9, 1]`.
const MAX_AXIS: usize = 1_000_000;

/// Values of one axis: a non-empty array, or an inline table with exactly one of
/// `values = [...]`, `linspace = [a, b, n]` (n ≥ 1 points, both ends included),
/// `range = [start, stop, step]` (stop excluded; integers if all three are), or
/// `geomspace = [a, b, n]` (a, b > 0, both ends included).
pub fn axis_values(value: &toml::Value) -> Result<Vec<toml::Value>, String> {
    match value {
        toml::Value::Array(a) if a.is_empty() => Err("empty list: a sweep axis needs at least one value".into()),
        toml::Value::Array(a) => Ok(a.clone()),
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

fn linspace(args: &toml::Value) -> Result<Vec<toml::Value>, String> {
    let [a, b, n] = three_numbers(args, "linspace")?;
    spaced(a, b, count(n, "linspace")?, |t| a + (b - a) * t)
}

fn geomspace(args: &toml::Value) -> Result<Vec<toml::Value>, String> {
    let [a, b, n] = three_numbers(args, "geomspace")?;
    if !(a > 0.0 && b > 0.0) {
        return Err(format!("`geomspace` needs positive ends, got [{a}, {b}]"));
    }
    spaced(a, b, count(n, "geomspace")?, |t| a * (b / a).powf(t))
}

/// `n` values `at(i / (n−1))`, with both ends exactly `a` and `b`.
fn spaced(a: f64, b: f64, n: usize, at: impl Fn(f64) -> f64) -> Result<Vec<toml::Value>, String> {
    Ok((0..n)
        .map(|i| {
            let x = if i == 0 {
                a
            } else if i == n - 1 {
                b
            } else {
                at(i as f64 / (n - 1) as f64)
            };
            toml::Value::Float(x)
        })
        .collect())
}

fn range(args: &toml::Value) -> Result<Vec<toml::Value>, String> {
    let a = args.as_array().filter(|a| a.len() == 3).ok_or("`range` takes three numbers [start, stop, step]")?;
    if let [toml::Value::Integer(s), toml::Value::Integer(e), toml::Value::Integer(st)] = a.as_slice() {
        if *st == 0 {
            return Err("`range` step must not be zero".into());
        }
        let n = if (*st > 0 && e > s) || (*st < 0 && e < s) { ((e - s).abs() + st.abs() - 1) / st.abs() } else { 0 };
        if n == 0 || n as usize > MAX_AXIS {
            return Err(format!("`range` [{s}, {e}, {st}] has {n} values; it needs 1..={MAX_AXIS}"));
        }
        return Ok((0..n).map(|i| toml::Value::Integer(s + i * st)).collect());
    }
    let [s, e, st] = three_numbers(args, "range")?;
    if st == 0.0 {
        return Err("`range` step must not be zero".into());
    }
    let n = ((e - s) / st).ceil();
    let n = count(n, "range")?;
    Ok((0..n).map(|i| toml::Value::Float(s + i as f64 * st)).collect())
}
