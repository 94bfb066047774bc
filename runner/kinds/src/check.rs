//! Small validators for `ExperimentKind::validate`: each returns the `(key, reason)` rejection
//! the runner turns into a `file:line:col: key …` error.

use std::fmt::Display;
use std::ops::RangeInclusive;

/// A rejected parameter: its key and why.
pub type Rejection = (String, String);

/// `value` must be one of `allowed`.
pub fn one_of(key: &str, value: &str, allowed: &[&str]) -> Result<(), Rejection> {
    if allowed.contains(&value) {
        Ok(())
    } else {
        Err((key.to_string(), format!("unknown {key} `{value}`; expected one of {}", allowed.join(", "))))
    }
}

/// `value` must lie in `range` (NaN never does).
pub fn in_range<T: PartialOrd + Display>(key: &str, value: T, range: RangeInclusive<T>) -> Result<(), Rejection> {
    if range.contains(&value) {
        Ok(())
    } else {
        Err((key.to_string(), format!("{value} is outside {}..={}", range.start(), range.end())))
    }
}

/// `ok` must hold; otherwise reject `key` with `reason`.
pub fn require(ok: bool, key: &str, reason: &str) -> Result<(), Rejection> {
    if ok {
        Ok(())
    } else {
        Err((key.to_string(), reason.to_string()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn messages_name_the_key() {
        assert_eq!(one_of("mode", "x", &["a", "b"]).unwrap_err().1, "unknown mode `x`; expected one of a, b");
        assert!(in_range("t", f64::NAN, 0.0..=1.0).is_err());
        assert_eq!(in_range("n", 9, 1..=8).unwrap_err(), ("n".to_string(), "9 is outside 1..=8".to_string()));
        assert!(require(true, "k", "").is_ok());
    }
}
