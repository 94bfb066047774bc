//! Canonical text of values: floats in shortest round-trip form, TOML parameter tables with keys
//! sorted recursively. Used for point ids, cache keys and every table cell.

/// Canonical single-line rendering of a table.
pub fn canonical_string(t: &toml::Table) -> String {
    let mut s = String::new();
    write_table(&mut s, t);
    s
}

fn write_table(s: &mut String, t: &toml::Table) {
    let mut keys: Vec<&String> = t.keys().collect();
    keys.sort();
    s.push('{');
    for (i, k) in keys.into_iter().enumerate() {
        if i > 0 {
            s.push(',');
        }
        s.push_str(&format!("{k:?}="));
        write_value(s, &t[k]);
    }
    s.push('}');
}

fn write_value(s: &mut String, v: &toml::Value) {
    match v {
        toml::Value::String(x) => s.push_str(&format!("{x:?}")),
        toml::Value::Integer(i) => s.push_str(&i.to_string()),
        toml::Value::Float(x) => s.push_str(&format_float(*x)),
        toml::Value::Boolean(b) => s.push_str(if *b { "true" } else { "false" }),
        toml::Value::Datetime(d) => s.push_str(&d.to_string()),
        toml::Value::Array(a) => {
            s.push('[');
            for (i, x) in a.iter().enumerate() {
                if i > 0 {
                    s.push(',');
                }
                write_value(s, x);
            }
            s.push(']');
        }
        toml::Value::Table(t) => write_table(s, t),
    }
}

/// A TOML value as a table cell (strings unquoted, floats shortest round-trip).
pub fn cell_text(v: &toml::Value) -> String {
    match v {
        toml::Value::String(x) => x.clone(),
        other => {
            let mut s = String::new();
            write_value(&mut s, other);
            s
        }
    }
}

/// Shortest text that parses back to the same f64 (ryu), e.g. `0.1`, `1e-20`, `2.0`, `NaN`.
pub fn format_float(x: f64) -> String {
    if x.is_nan() {
        "NaN".into()
    } else if x.is_infinite() {
        if x > 0.0 {
            "inf".into()
        } else {
            "-inf".into()
        }
    } else {
        ryu::Buffer::new().format_finite(x).to_string()
    }
}
