//! Parsers for the command line's values: each accepts exactly its documented range and
//! otherwise says which range, so a bad value is a usage error (exit code 2) before
//! anything runs or is written.

use std::path::PathBuf;

/// A finite number in `(low, high]`.
fn number_in(value: &str, low: f64, high: f64, unit: &str) -> Result<f64, String> {
    let range = format!("a finite number in ({low}, {high}]{unit}");
    let parsed: f64 = value
        .trim()
        .parse()
        .map_err(|_| format!("expected {range}"))?;
    if parsed.is_finite() && parsed > low && parsed <= high {
        Ok(parsed)
    } else {
        Err(format!("must be {range}"))
    }
}

/// Simulated time: (0, 3600] s.
pub fn duration(value: &str) -> Result<f64, String> {
    number_in(value, 0.0, 3600.0, " s")
}

/// Control rate: (0, 100000] Hz.
pub fn rate(value: &str) -> Result<f64, String> {
    number_in(value, 0.0, 1e5, " Hz")
}

/// A CBF gain γ: (0, 1e6].
pub fn gamma(value: &str) -> Result<f64, String> {
    number_in(value, 0.0, 1e6, "")
}

/// An output directory: any path that is not an existing file.
pub fn output_dir(value: &str) -> Result<PathBuf, String> {
    let path = PathBuf::from(value);
    if value.is_empty() {
        Err("must be a directory path".into())
    } else if path.exists() && !path.is_dir() {
        Err("exists and is not a directory; give a directory (created if missing)".into())
    } else {
        Ok(path)
    }
}

/// A count in `1..=high`.
pub fn count(value: &str, high: usize) -> Result<usize, String> {
    let range = format!("an integer in 1..={high}");
    let parsed: usize = value
        .trim()
        .parse()
        .map_err(|_| format!("expected {range}"))?;
    if (1..=high).contains(&parsed) {
        Ok(parsed)
    } else {
        Err(format!("must be {range}"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_are_enforced_and_named() {
        assert_eq!(duration("20"), Ok(20.0));
        for bad in ["inf", "NaN", "-1", "0", "1e9", "x"] {
            let message = duration(bad).unwrap_err();
            assert!(message.contains("(0, 3600] s"), "{bad}: {message}");
        }
        assert!(rate("1e12").unwrap_err().contains("100000"));
        assert!(gamma("0").is_err() && gamma("10").is_ok());
        assert!(count("0", 10).is_err() && count("10", 10) == Ok(10));
    }
}
