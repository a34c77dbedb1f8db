//! The option groups several commands share, declared once, and the parsers of the command
//! line's values: each accepts exactly its documented range and otherwise says which, so a
//! bad value is a usage error (exit code 2) before anything runs or is written.

use std::path::{Path, PathBuf};

use clap::Args;
use controller::walking::ControlMode;
use experiments::config::{Config, Provenance};
use experiments::runs::sweep::{Condition, Job};
use experiments::urdf;

use crate::error::{CliError, UsageError};

/// `--gait`, `--config` and `--urdf`: what the run walks, over the compiled-in defaults.
#[derive(Args, Clone, Debug, Default)]
pub struct ConfigArgs {
    /// A gait file (TOML, as `config --print-default` writes; e.g. gaits/thesis.toml) over
    /// the compiled-in defaults.
    #[arg(long, value_name = "FILE")]
    pub gait: Option<PathBuf>,
    /// A configuration file over the gait: any value of the controller, the model or the
    /// simulation; TOML, or a run's summary.json (its `parameters` block, to walk that run
    /// again).
    #[arg(long, value_name = "FILE")]
    pub config: Option<PathBuf>,
    /// The robot from a URDF (a 7-link planar biped, as `model --export-urdf` writes),
    /// replacing the configuration's model and name.
    #[arg(long, value_name = "FILE")]
    pub urdf: Option<PathBuf>,
}

impl ConfigArgs {
    /// The compiled-in configuration with the gait, the configuration and the URDF read over
    /// it in that order, and where each part came from. A bad file is a usage error.
    pub fn load(&self) -> Result<(Config, Provenance), CliError> {
        let mut config = Config::default();
        let mut provenance = Provenance::compiled_in();
        for path in [&self.gait, &self.config].into_iter().flatten() {
            let loaded = Config::load(path, &config).map_err(UsageError::Config)?;
            provenance.layer(path, &config, &loaded);
            provenance.files.push(path.clone());
            config = loaded;
        }
        if let Some(path) = &self.urdf {
            let text = std::fs::read_to_string(path).map_err(|source| UsageError::UrdfRead {
                path: path.clone(),
                source,
            })?;
            let robot = urdf::from_urdf(&text, config.model.gravity).map_err(|source| {
                UsageError::Urdf {
                    path: path.clone(),
                    source,
                }
            })?;
            let mut with_robot = config.clone();
            with_robot.model = (&robot.parameters).into();
            with_robot.name = robot.name;
            provenance.layer(path, &config, &with_robot);
            provenance.urdf = Some(path.clone());
            config = with_robot;
        }
        Ok((config, provenance))
    }
}

/// `--out`: the directory a run writes into.
#[derive(Args, Clone, Debug)]
pub struct OutArgs {
    /// Output directory (created if missing; default out/COMMAND). A finished run leaves in
    /// it only its own files (what an earlier run wrote there and this one did not is
    /// removed; other files are never touched), and two runs cannot write into it at once.
    #[arg(long, value_name = "DIR", value_parser = output_dir)]
    pub out: Option<PathBuf>,
}

impl OutArgs {
    /// The directory given, or `out/<command>`.
    #[must_use]
    pub fn or_default(&self, command: &str) -> PathBuf {
        self.out
            .clone()
            .unwrap_or_else(|| Path::new("out").join(command))
    }
}

/// `--steps`: how many steps a walk asks for.
#[derive(Args, Clone, Copy, Debug)]
pub struct StepsArgs {
    /// Steps to walk, in 1..=1000 (default: the configuration's `simulation.steps`, 20 in
    /// the compiled-in one).
    #[arg(long, value_name = "COUNT", value_parser = |v: &str| count(v, 1000), allow_negative_numbers = true)]
    pub steps: Option<usize>,
}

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

/// A standing QP's friction coefficient μ_k: (0, 0.8] (the plant's ground is 0.8).
pub fn friction(value: &str) -> Result<f64, ValueError> {
    number_in(value, 0.0, 0.8, "")
}

/// A finite number in `(low, high]`, with its unit in the message.
pub fn number_in(value: &str, low: f64, high: f64, unit: &str) -> Result<f64, ValueError> {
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

/// A finite number in `[low, high]`, with its unit in the message.
pub fn number_within(value: &str, low: f64, high: f64, unit: &str) -> Result<f64, ValueError> {
    let expected = format!("a finite number in [{low}, {high}]{unit}");
    let Ok(parsed) = value.trim().parse::<f64>() else {
        return Err(ValueError::Unparsable { expected });
    };
    if parsed.is_finite() && parsed >= low && parsed <= high {
        Ok(parsed)
    } else {
        Err(ValueError::OutOfRange { expected })
    }
}

/// A number as a person would type it back: plain when short, in exponent form when plain
/// would be long (1e-300, not three hundred zeros).
#[must_use]
pub fn show(x: f64) -> String {
    let plain = format!("{x}");
    if plain.len() > 12 {
        format!("{x:e}")
    } else {
        plain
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

/// A torque bound: (0, 1000] N·m.
pub fn torque(value: &str) -> Result<f64, ValueError> {
    number_in(value, 0.0, 1000.0, " N·m")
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
    let Ok(parsed) = value.trim().parse::<i128>() else {
        return Err(ValueError::Unparsable { expected });
    };
    match usize::try_from(parsed) {
        Ok(n) if (1..=high).contains(&n) => Ok(n),
        _ => Err(ValueError::OutOfRange { expected }),
    }
}

/// A seed: any integer in 0..=18446744073709551615.
pub fn seed(value: &str) -> Result<u64, ValueError> {
    let expected = || "an integer in 0..=18446744073709551615".to_owned();
    match value.trim().parse::<i128>() {
        Ok(n) => u64::try_from(n).map_err(|_| ValueError::OutOfRange {
            expected: expected(),
        }),
        Err(_) => Err(ValueError::Unparsable {
            expected: expected(),
        }),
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

/// A standard sweep condition by its key (e.g. `delay_1_tick`).
pub fn condition(value: &str) -> Result<Condition, ValueError> {
    Condition::from_name(value.trim()).ok_or_else(|| ValueError::Unparsable {
        expected: format!("one of {}", condition_keys()),
    })
}

/// The standard and named-only conditions' keys, comma-separated, for messages and `--help`.
#[must_use]
pub fn condition_keys() -> String {
    Condition::standard()
        .iter()
        .chain(&Condition::named_only())
        .map(Condition::name)
        .collect::<Vec<_>>()
        .join(", ")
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

/// A list of fractions in [0, 1], comma-separated, naming the bad element.
pub fn fraction(value: &str) -> Result<f64, ValueError> {
    number_within(value, 0.0, 1.0, "")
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
        for bad in ["-1", "99999999999999999999999", "2.5"] {
            assert!(
                count(bad, 10).unwrap_err().to_string().contains("1..=10"),
                "{bad}"
            );
        }
        assert!(
            seed("-1")
                .unwrap_err()
                .to_string()
                .contains("0..=18446744073709551615")
        );
        assert_eq!(seed("18446744073709551615"), Ok(u64::MAX));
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
        assert!(fraction("2").unwrap_err().to_string().contains("[0, 1]"));
    }
}
