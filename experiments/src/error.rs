//! The errors of host-sim's runs and commands, each naming what it concerns (a parameter,
//! a path, a figure) so the command line can print it as it is.

use std::io;
use std::path::PathBuf;

use controller::{ParameterError, SetupError};

/// Why a run or a command could not finish.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum RunError {
    /// A parameter or setting is out of range.
    #[error(transparent)]
    Parameter(#[from] ParameterError),
    /// A controller could not be built.
    #[error(transparent)]
    Setup(#[from] SetupError),
    /// The output path exists and is not a directory.
    #[error("output directory {path}: it exists and is not a directory")]
    NotADirectory {
        /// The path given.
        path: PathBuf,
    },
    /// A file or directory could not be created or written.
    #[error("cannot write {path}: {source}")]
    Write {
        /// The file or directory.
        path: PathBuf,
        /// What the system said.
        source: io::Error,
    },
    /// An analysis found no answer (a fixed point, a fit).
    #[error("{what}: {message}")]
    Analysis {
        /// Which analysis.
        what: &'static str,
        /// Why.
        message: String,
    },
    /// A file could not be read.
    #[error("cannot read {path}: {source}")]
    Read {
        /// The file.
        path: PathBuf,
        /// What the system said.
        source: io::Error,
    },
    /// The host-in-the-loop run could not start or continue (QEMU, the firmware ELF, the
    /// link, or a configuration the firmware does not run): the message says which.
    #[error("{0}")]
    Hil(String),
    /// A figure could not be drawn.
    #[error("figure \"{title}\": {message}")]
    Plot {
        /// Its title.
        title: String,
        /// What went wrong.
        message: String,
    },
}
