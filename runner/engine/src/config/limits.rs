//! Resource limits of a point: memory and work, checked against each kind's
//! [`crate::kind::Estimate`] when the experiment is loaded — so `validate`, `show`, `run`, `check`
//! and `bless` all reject an oversized point before any point runs.
//!
//! Default memory limit: half of this machine's RAM (`MemTotal` of /proc/meminfo), so one point
//! leaves room for the rest of the machine (other points, other users); 4 GiB where /proc/meminfo
//! cannot be read. Default work limit: 2·10¹¹ elementary operations — about three minutes on
//! one core (the kinds' work models count nanoseconds of one core, ≈ operations at the ~10⁹ per
//! second these kernels reach); the heaviest point of `experiments/thesis.toml` (1.1·10¹¹) is
//! below it. Both are raised or lowered with `--max-memory` and `--max-work`.

use crate::error::{Error, Result};

/// The limits one point must stay within.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Limits {
    /// Peak memory of one point (bytes).
    pub max_memory: f64,
    /// Elementary operations of one point.
    pub max_work: f64,
}

/// Default work limit (elementary operations).
pub const DEFAULT_MAX_WORK: f64 = 2e11;

/// Memory limit where /proc/meminfo cannot be read (bytes).
const FALLBACK_MEMORY: f64 = 4.0 * (1u64 << 30) as f64;

impl Default for Limits {
    /// Half of this machine's RAM and [`DEFAULT_MAX_WORK`].
    fn default() -> Self {
        let ram = machine_memory().map_or(2.0 * FALLBACK_MEMORY, |b| b as f64);
        Limits { max_memory: ram / 2.0, max_work: DEFAULT_MAX_WORK }
    }
}

impl Limits {
    /// The defaults with the given overrides (`--max-memory 8G`, `--max-work 1e14`).
    pub fn from_flags(max_memory: Option<&str>, max_work: Option<&str>) -> Result<Self> {
        let mut l = Limits::default();
        if let Some(m) = max_memory {
            l.max_memory = parse_bytes(m).map_err(|e| Error::Usage(format!("--max-memory `{m}`: {e}")))?;
        }
        if let Some(w) = max_work {
            l.max_work = parse_positive(w).map_err(|e| Error::Usage(format!("--max-work `{w}`: {e}")))?;
        }
        Ok(l)
    }
}

/// This machine's RAM in bytes: `MemTotal` of /proc/meminfo.
pub fn machine_memory() -> Option<u64> {
    let text = std::fs::read_to_string("/proc/meminfo").ok()?;
    let kb = text.lines().find_map(|l| l.strip_prefix("MemTotal:"))?.trim().strip_suffix("kB")?.trim();
    kb.parse::<u64>().ok()?.checked_mul(1024)
}

/// `8G`, `512M`, `1.5T`, `64K`, `1000000`, `1e12` (bytes); binary units (K = 1024). Finite and > 0.
pub fn parse_bytes(s: &str) -> std::result::Result<f64, String> {
    let t = s.trim();
    // The unit is the trailing run of letters, so `1e18` stays a number.
    let split = t.trim_end_matches(|c: char| c.is_ascii_alphabetic()).len();
    let (number, unit) = t.split_at(split);
    let scale = match unit.trim_end_matches(['B', 'b', 'i']).to_ascii_uppercase().as_str() {
        "" => 1u64,
        "K" => 1 << 10,
        "M" => 1 << 20,
        "G" => 1 << 30,
        "T" => 1 << 40,
        _ => return Err(format!("unknown unit `{unit}` (use K, M, G or T)")),
    };
    Ok(parse_positive(number)? * scale as f64)
}

fn parse_positive(s: &str) -> std::result::Result<f64, String> {
    let v: f64 = s.trim().parse().map_err(|_| "expected a number".to_string())?;
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err("must be a finite number > 0".into())
    }
}

/// Bytes for people: `1.5 GiB`, `312 MiB`, `2.3e10 GiB` (for hostile sizes).
pub fn human_bytes(b: f64) -> String {
    let units = [("TiB", 40), ("GiB", 30), ("MiB", 20), ("KiB", 10)];
    for (name, shift) in units {
        let scale = (1u64 << shift) as f64;
        if b >= scale {
            let v = b / scale;
            return if v >= 1e5 { format!("{v:.1e} {name}") } else { format!("{v:.3} {name}") };
        }
    }
    format!("{b:.0} B")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sizes_parse_with_binary_units() {
        assert_eq!(parse_bytes("8G"), Ok(8.0 * 1073741824.0));
        assert_eq!(parse_bytes("512M"), Ok(536870912.0));
        assert_eq!(parse_bytes("1.5GiB"), Ok(1.5 * 1073741824.0));
        assert_eq!(parse_bytes("1000"), Ok(1000.0));
        assert_eq!(parse_bytes("1e18"), Ok(1e18));
        assert!(parse_bytes("8X").is_err());
        assert!(parse_bytes("-1G").is_err());
        assert!(parse_bytes("nanG").is_err());
        assert_eq!(human_bytes(1.5 * 1073741824.0), "1.500 GiB");
    }

    /// The default is half of MemTotal, read independently here with awk-like parsing.
    #[test]
    fn default_memory_limit_is_half_the_ram() {
        let total = std::fs::read_to_string("/proc/meminfo").ok().and_then(|t| {
            let line = t.lines().find(|l| l.starts_with("MemTotal"))?.to_string();
            line.split_whitespace().nth(1)?.parse::<f64>().ok()
        });
        if let Some(kb) = total {
            assert_eq!(Limits::default().max_memory, kb * 1024.0 / 2.0);
        }
    }
}
