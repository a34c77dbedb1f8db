//! The command line's one error type and its one table of exit codes.
//!
//! | code | meaning |
//! |---|---|
//! | 0 | done: the command did what it was asked (a walk walked every step asked of it) |
//! | 1 | the run could not finish, or a check it makes failed (the files it wrote are named) |
//! | 2 | a usage error: a bad option, value, file or combination; nothing was written |
//! | 3 | a walk ran and wrote its files, but did not walk every step: the robot fell or a physical check failed, and `summary.json`'s `failure` says which |

use std::path::PathBuf;
use std::process::ExitCode;

use clap::CommandFactory;
use clap::error::ErrorKind;
use experiments::config::ConfigError;
use experiments::error::RunError;
use experiments::urdf::UrdfError;
use plant::Failure;

use crate::Cli;

/// Why a command did not end with code 0.
#[derive(Debug, thiserror::Error)]
pub enum CliError {
    /// What the user asked for cannot run (exit code 2).
    #[error(transparent)]
    Usage(#[from] UsageError),
    /// The run could not finish (exit code 1, or 2 when [`RunError::is_usage`]).
    #[error(transparent)]
    Run(#[from] RunError),
    /// The run finished but a check it makes failed (exit code 1).
    #[error("{0}")]
    Check(CheckFailed),
    /// The walk ran and wrote its files, but did not walk (exit code 3).
    #[error("did not walk: {0}")]
    Fell(Failure),
    /// The standing run ran and wrote its files, but the robot did not stand (exit code 3).
    #[error("did not stand: {0}")]
    DidNotStand(Failure),
    /// The stopping run ran and wrote its files, but a check failed: the walk, the stopping
    /// landing or the standing after it (exit code 3).
    #[error("did not stop: {0}")]
    DidNotStop(Failure),
}

/// A value, file or combination a command cannot run with, found after clap's own parsing.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum UsageError {
    /// A configuration file.
    #[error(transparent)]
    Config(#[from] ConfigError),
    /// A URDF that could not be read.
    #[error("--urdf {path}: {source}")]
    UrdfRead {
        /// The file.
        path: PathBuf,
        /// What the system said.
        source: std::io::Error,
    },
    /// A URDF that is not this robot.
    #[error("--urdf {path}: {source}")]
    Urdf {
        /// The file.
        path: PathBuf,
        /// What is wrong with it.
        source: UrdfError,
    },
    /// Two values that do not go together.
    #[error("{options}: {reason}")]
    Combination {
        /// The options, as typed.
        options: String,
        /// Why not.
        reason: String,
    },
    /// An option whose value the library refused.
    #[error("{option}: {source}")]
    Option {
        /// The option.
        option: &'static str,
        /// The library's reason.
        source: RunError,
    },
}

/// A check that a finished run makes of its own result.
#[derive(Debug, thiserror::Error)]
pub enum CheckFailed {
    /// The firmware's torques differ from the host's.
    #[error("the firmware's torques differ from the host's by {deviation:e} N·m (limit {limit:e})")]
    FirmwareDiffers {
        /// The largest difference, N·m.
        deviation: f64,
        /// What is allowed, N·m.
        limit: f64,
    },
    /// Requests to `model --query` that were answered with an error.
    #[error("{errors} request(s) answered with an error (each error is on its answer's line)")]
    BadQueries {
        /// How many.
        errors: usize,
    },
}

impl CliError {
    /// The code the process exits with.
    #[must_use]
    pub fn exit_code(&self) -> u8 {
        match self {
            Self::Usage(_) => 2,
            Self::Run(e) if e.is_usage() => 2,
            Self::Run(_) | Self::Check(_) => 1,
            Self::Fell(_) | Self::DidNotStand(_) | Self::DidNotStop(_) => 3,
        }
    }
}

/// How a command ends: success, or its error printed and its exit code. A usage error is
/// printed as clap prints its own, with the subcommand's usage line.
pub fn exit(command: &str, result: Result<(), CliError>) -> ExitCode {
    let error = match result {
        Ok(()) => return ExitCode::SUCCESS,
        Err(error) => error,
    };
    match &error {
        CliError::Usage(_) | CliError::Run(_) if error.exit_code() == 2 => {
            let mut cli = Cli::command();
            cli.build();
            let message = error.to_string();
            match cli.find_subcommand_mut(command) {
                Some(sub) => sub.error(ErrorKind::ValueValidation, message).exit(),
                None => cli.error(ErrorKind::ValueValidation, message).exit(),
            }
        }
        CliError::Fell(failure) => {
            eprintln!("host-sim {command}: did not walk: {failure}");
        }
        CliError::DidNotStand(failure) => {
            eprintln!("host-sim {command}: did not stand: {failure}");
        }
        CliError::DidNotStop(failure) => {
            eprintln!("host-sim {command}: did not stop: {failure}");
        }
        _ => eprintln!("host-sim {command}: {error}"),
    }
    ExitCode::from(error.exit_code())
}
