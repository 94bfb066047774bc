//! The string-option validator kept until every option is a typed enum (issue 8); range and
//! requirement checks are the engine's [`polycmc_engine::kind::in_range`] and
//! [`polycmc_engine::kind::require`].

pub use polycmc_engine::kind::{in_range, require, Rejection};

/// `value` must be one of `allowed`.
pub fn one_of(key: &str, value: &str, allowed: &[&str]) -> Result<(), Rejection> {
    if allowed.contains(&value) {
        Ok(())
    } else {
        Err(Rejection::new(key, format!("unknown {key} `{value}`; expected one of {}", allowed.join(", "))))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn messages_name_the_key() {
        assert_eq!(one_of("mode", "x", &["a", "b"]).unwrap_err().reason, "unknown mode `x`; expected one of a, b");
        assert!(in_range("t", f64::NAN, 0.0..=1.0).is_err());
        assert_eq!(in_range("n", 9, 1..=8).unwrap_err(), Rejection::new("n", "9 is outside 1..=8"));
        assert!(require(true, "k", "").is_ok());
    }
}
