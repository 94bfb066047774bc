use super::*;

fn table(src: &str) -> toml::Table {
    toml::from_str(src).unwrap()
}

#[test]
fn product_zip_and_derived() {
    let sweep = table("a = [1, 2]\nb = { linspace = [0.0, 1.0, 3] }\n[[zip]]\nk = [3, 4]\nr = ['x', 'y']\n");
    let derived = table("c = 'a * 10 + k'\n");
    let spec = parse(&sweep, &derived).unwrap();
    let fixed = table("f = 0.5");
    let pts = expand(&spec, &fixed).unwrap();
    assert_eq!(pts.len(), 2 * 3 * 2);
    // Last axis (the zip group) fastest, then b, then a.
    let v = |p: &Point, k: &str| p.params[k].clone();
    assert_eq!(v(&pts[0], "a"), toml::Value::Integer(1));
    assert_eq!(v(&pts[1], "k"), toml::Value::Integer(4));
    assert_eq!(v(&pts[1], "r"), toml::Value::String("y".into()));
    assert_eq!(v(&pts[2], "b"), toml::Value::Float(0.5));
    assert_eq!(v(&pts[11], "a"), toml::Value::Integer(2));
    assert_eq!(v(&pts[11], "c"), toml::Value::Integer(24));
    assert_eq!(v(&pts[11], "f"), toml::Value::Float(0.5));
    let cols: Vec<_> = pts[0].varying.iter().map(|(k, _)| k.as_str()).collect();
    assert_eq!(cols, ["a", "b", "k", "r", "c"]);
}

#[test]
fn generators() {
    let g = |s: &str| axis_values(&table(&format!("x = {s}"))["x"].clone()).map(|a| a.to_vec());
    assert_eq!(g("{ range = [0, 10, 3] }").unwrap(), [0, 3, 6, 9].map(toml::Value::Integer).to_vec());
    assert_eq!(g("{ range = [5, 0, -2] }").unwrap(), [5, 3, 1].map(toml::Value::Integer).to_vec());
    let f = g("{ geomspace = [1.0, 1000.0, 4] }").unwrap();
    let xs: Vec<f64> = f.iter().map(|v| v.as_float().unwrap()).collect();
    assert!((xs[1] - 10.0).abs() < 1e-12 && (xs[2] - 100.0).abs() < 1e-12 && xs[3] == 1000.0);
    assert!(g("[]").unwrap_err().contains("empty"));
    assert!(g("{ linspace = [0, 1, 0] }").is_err());
    assert!(g("{ range = [0, 10, 0] }").is_err());
    assert!(g("{ bogus = [1] }").unwrap_err().contains("unknown generator"));
    assert!(g("3").unwrap_err().contains("[params]"));
}

#[test]
fn conflicts_are_errors() {
    let spec = parse(&table("n = [1, 2]"), &toml::Table::new()).unwrap();
    let err = expand(&spec, &table("n = 3")).unwrap_err();
    assert_eq!(err.0, "sweep.n");
    let err = parse(&table("n = [1]\n[[zip]]\nn = [2]"), &toml::Table::new()).unwrap_err();
    assert!(err.1.contains("more than one axis"));
    let err = parse(&table("[[zip]]\na = [1, 2]\nb = [1]"), &toml::Table::new()).unwrap_err();
    assert_eq!(err.0, "sweep.zip[0].b");
}

#[test]
fn no_sweep_is_one_point() {
    let pts = expand(&SweepSpec::default(), &table("n = 3")).unwrap();
    assert_eq!(pts.len(), 1);
    assert!(pts[0].varying.is_empty());
}

#[test]
fn integer_ranges_count_exactly_without_overflow() {
    let g = |s: &str| axis_values(&table(&format!("x = {s}"))["x"].clone()).map(|a| a.to_vec());
    // span 2⁶⁴ − 1, step 2⁶² → ⌈(2⁶⁴ − 1)/2⁶²⌉ = 4 values.
    let v = g("{ range = [-9223372036854775808, 9223372036854775807, 4611686018427387904] }").unwrap();
    let ints: Vec<i64> = v.iter().map(|x| x.as_integer().unwrap()).collect();
    assert_eq!(ints, [i64::MIN, -(1 << 62), 0, 1 << 62]);
    let v = g("{ range = [9223372036854775807, -9223372036854775808, -9223372036854775807] }").unwrap();
    assert_eq!(v.len(), 3, "⌈(2⁶⁴ − 1)/(2⁶³ − 1)⌉ = 3");
    assert!(g("{ range = [0, 9223372036854775807, 1] }").unwrap_err().contains("9223372036854775807 values"));
}

#[test]
fn points_are_counted_before_expansion() {
    let spec =
        parse(&table("a = { range = [0, 1000000, 1] }\nb = { linspace = [0.0, 1.0, 1000000] }"), &toml::Table::new())
            .unwrap();
    let e = count(&spec).unwrap_err();
    assert!(e.1.contains("1000000000000 points"), "{}", e.1);
    let spec = parse(&table("a = [1, 2]\n[[zip]]\nb = [1, 2, 3]\nc = [4, 5, 6]"), &toml::Table::new()).unwrap();
    assert_eq!(count(&spec), Ok(6));
}

#[test]
fn derived_columns_need_not_be_parameters() {
    let spec = parse(&table("n = [2, 4]"), &table("h = 'x0 / n'\nhh = 'h * h'")).unwrap();
    let fixed = table("x0 = 1.0");
    let pts: Vec<Point> = points(&spec, &fixed, &|k| k != "h" && k != "hh").unwrap().collect::<Result<_, _>>().unwrap();
    assert!(!pts[1].params.contains_key("h") && !pts[1].params.contains_key("hh"));
    assert_eq!(pts[1].varying[1], ("h".to_string(), toml::Value::Float(0.25)));
    assert_eq!(pts[1].varying[2], ("hh".to_string(), toml::Value::Float(0.0625)));
}
