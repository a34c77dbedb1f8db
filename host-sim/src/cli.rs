//! Parsers for the command line's values: each accepts exactly its documented range and
//! otherwise says which range, so a bad value is a usage error (exit code 2) before
//! anything runs or is written.

use std::path::PathBuf;

use controller::walking::ControlMode;
use experiments::runs::sweep::{Condition, Job};

/// Why a command-line value was refused: what it had to be.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum ValueError {
    /// Not a number (or not an integer) at all.
    #[error("expected {expected}")]
    Unparsable {
        /// The accepted range, in words.
        expected: String,
    },
    /// A number outside the accepted range.
    #[error("must be {expected}")]
    OutOfRange {
        /// The accepted range, in words.
        expected: String,
    },
    /// An output directory that cannot be one.
    #[error("{reason}")]
    NotADirectory {
        /// Why.
        reason: &'static str,
    },
}

/// A finite number in `(low, high]`.
fn number_in(value: &str, low: f64, high: f64, unit: &str) -> Result<f64, ValueError> {
    let expected = format!("a finite number in ({low}, {high}]{unit}");
    let Ok(parsed) = value.trim().parse::<f64>() else {
        return Err(ValueError::Unparsable { expected });
    };
    if parsed.is_finite() && parsed > low && parsed <= high {
        Ok(parsed)
    } else {
        Err(ValueError::OutOfRange { expected })
    }
}

/// Simulated time: (0, 3600] s.
pub fn duration(value: &str) -> Result<f64, ValueError> {
    number_in(value, 0.0, 3600.0, " s")
}

/// Control rate: (0, 100000] Hz.
pub fn rate(value: &str) -> Result<f64, ValueError> {
    number_in(value, 0.0, 1e5, " Hz")
}

/// A CBF gain γ: (0, 1e6].
pub fn gamma(value: &str) -> Result<f64, ValueError> {
    number_in(value, 0.0, 1e6, "")
}

/// A finite-difference step: (0, 0.01].
pub fn fd_step(value: &str) -> Result<f64, ValueError> {
    number_in(value, 0.0, 0.01, "")
}

/// An output directory: any path that is not an existing file.
pub fn output_dir(value: &str) -> Result<PathBuf, ValueError> {
    let path = PathBuf::from(value);
    if value.is_empty() {
        Err(ValueError::NotADirectory {
            reason: "must be a directory path",
        })
    } else if path.exists() && !path.is_dir() {
        Err(ValueError::NotADirectory {
            reason: "exists and is not a directory; give a directory (created if missing)",
        })
    } else {
        Ok(path)
    }
}

/// A count in `1..=high`.
pub fn count(value: &str, high: usize) -> Result<usize, ValueError> {
    let expected = format!("an integer in 1..={high}");
    let Ok(parsed) = value.trim().parse::<usize>() else {
        return Err(ValueError::Unparsable { expected });
    };
    if (1..=high).contains(&parsed) {
        Ok(parsed)
    } else {
        Err(ValueError::OutOfRange { expected })
    }
}

/// A shard `i/n` of a sweep: n in 1..=100000 and i in 0..n.
pub fn shard(value: &str) -> Result<(usize, usize), ValueError> {
    let expected = || "i/n with n in 1..=100000 and i in 0..n (e.g. 0/4)".to_owned();
    let (i, n) = value.split_once('/').ok_or(ValueError::Unparsable {
        expected: expected(),
    })?;
    let (Ok(i), Ok(n)) = (i.trim().parse::<usize>(), n.trim().parse::<usize>()) else {
        return Err(ValueError::Unparsable {
            expected: expected(),
        });
    };
    if (1..=100_000).contains(&n) && i < n {
        Ok((i, n))
    } else {
        Err(ValueError::OutOfRange {
            expected: expected(),
        })
    }
}

/// A standard sweep condition by its table name (e.g. `delay_1_tick`).
pub fn condition(value: &str) -> Result<Condition, ValueError> {
    Condition::from_name(value.trim()).ok_or_else(|| ValueError::Unparsable {
        expected: format!(
            "one of {}",
            Condition::standard()
                .iter()
                .map(Condition::name)
                .collect::<Vec<_>>()
                .join(", ")
        ),
    })
}

/// A controller by its name: `clf-cbf-qp` or `clf-qp`.
pub fn controller(value: &str) -> Result<ControlMode, ValueError> {
    ControlMode::from_name(value.trim()).ok_or_else(|| ValueError::Unparsable {
        expected: "clf-cbf-qp or clf-qp".into(),
    })
}

/// A sweep run by its record key (see [`Job::from_key`]).
pub fn sweep_run(value: &str) -> Result<Job, ValueError> {
    Job::from_key(value).map_err(|e| ValueError::Unparsable {
        expected: e.to_string(),
    })
}

/// A torque bound: (0, 1000] N·m.
pub fn torque(value: &str) -> Result<f64, ValueError> {
    number_in(value, 0.0, 1000.0, " N·m")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_are_enforced_and_named() {
        assert_eq!(duration("20"), Ok(20.0));
        for bad in ["inf", "NaN", "-1", "0", "1e9", "x"] {
            let message = duration(bad).unwrap_err().to_string();
            assert!(message.contains("(0, 3600] s"), "{bad}: {message}");
        }
        assert!(rate("1e12").unwrap_err().to_string().contains("100000"));
        assert!(gamma("0").is_err() && gamma("10").is_ok());
        assert!(count("0", 10).is_err() && count("10", 10) == Ok(10));
        assert_eq!(shard("1/4"), Ok((1, 4)));
        assert_eq!(
            condition("delay_1_tick"),
            Ok(Condition::Delay {
                ticks: 1,
                known: false
            })
        );
        let message = condition("delay").unwrap_err().to_string();
        assert!(message.contains("push_2Ns"), "{message}");
        assert!(controller("clf-qp") == Ok(ControlMode::ClfQp) && controller("qp").is_err());
        let job = sweep_run("push_4Ns|clf-cbf-qp|30Nm|7").unwrap();
        assert_eq!(job.key(), "push_4Ns|clf-cbf-qp|30Nm|7");
        assert_eq!(
            sweep_run("nominal|clf-qp|none|0").unwrap().torque_limit,
            None
        );
        for (bad, expected) in [
            ("push_4Ns|clf-cbf-qp|30Nm", "condition|controller|bound|run"),
            ("push_5Ns|clf-cbf-qp|30Nm|7", "push_2Ns"),
            ("push_4Ns|pid|30Nm|7", "clf-cbf-qp or clf-qp"),
            ("push_4Ns|clf-qp|0Nm|7", "(0, 1000]"),
            ("push_4Ns|clf-qp|none|-1", "0..100000"),
        ] {
            let message = sweep_run(bad).unwrap_err().to_string();
            assert!(message.contains(expected), "{bad}: {message}");
        }
        for bad in ["4/4", "0/0", "1", "a/b", "-1/3"] {
            assert!(shard(bad).unwrap_err().to_string().contains("i/n"), "{bad}");
        }
    }
}
