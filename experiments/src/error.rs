//! What can stop a run before it finishes, by name and with its typed cause, so the command
//! line can print it and map it to its exit code without reading text.
//!
//! Owns [`RunError`], the one error every run returns. Each run's own error (the fit's,
//! the limit cycle's, the host-in-the-loop link's, the sweep's, a configuration file's, the
//! output directory's) is a `#[from]` source kept whole, never flattened into a string.

use std::io;
use std::path::PathBuf;

use controller::standing::PostureError;
use controller::walking::initial::InitialConditionError;
use controller::{ParameterError, SetupError};

use crate::config::ConfigError;
use crate::mujoco::figures::RunFilesError;
use crate::output::OutputError;
use crate::plot::PlotError;
use crate::runs::fit_gait::FitError;
use crate::runs::hil::{ConfigurationMismatch, HilError};
use crate::runs::poincare::PoincareError;
use crate::runs::sweep::SweepError;
use crate::urdf::UrdfError;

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
    /// The gait has no initial condition by the thesis's procedure.
    #[error("the gait's initial condition (thesis section 5): {0}")]
    InitialCondition(#[from] InitialConditionError),
    /// A configuration file could not be used.
    #[error(transparent)]
    Config(#[from] ConfigError),
    /// A URDF could not be used.
    #[error(transparent)]
    Urdf(#[from] UrdfError),
    /// The output directory or file could not take the run's files.
    #[error(transparent)]
    Output(#[from] OutputError),
    /// A file could not be read.
    #[error("cannot read {path}: {source}")]
    Read {
        /// The file.
        path: PathBuf,
        /// What the system said.
        source: io::Error,
    },
    /// A record could not be turned into JSON.
    #[error("cannot write {what} as JSON: {source}")]
    Serialise {
        /// What was being written.
        what: &'static str,
        /// What serde said.
        source: serde_json::Error,
    },
    /// A figure could not be drawn.
    #[error(transparent)]
    Plot(#[from] PlotError),
    /// A MuJoCo run's walk.csv or summary.json that cannot be read (a usage error).
    #[error(transparent)]
    MujocoRun(#[from] RunFilesError),
    /// The gait refit found no gait, or its result does not verify.
    #[error(transparent)]
    Fit(#[from] FitError),
    /// The limit cycle's analysis found no fixed point.
    #[error(transparent)]
    Poincare(#[from] PoincareError),
    /// The host-in-the-loop link (QEMU, the firmware ELF, the frames) failed.
    #[error(transparent)]
    Hil(#[from] HilError),
    /// A configuration the firmware does not run was given to the host-in-the-loop run.
    #[error(transparent)]
    FirmwareConfiguration(#[from] ConfigurationMismatch),
    /// A sweep's records or parts do not belong together.
    #[error(transparent)]
    Sweep(#[from] SweepError),
    /// The standing controller's posture could not be found (its default, from the gait).
    #[error("the standing posture: {0}")]
    Standing(#[from] PostureError),
    /// The model's dynamics could not be evaluated (a stop's landing impact).
    #[error("the model's dynamics: {0}")]
    Dynamics(#[from] controller::biped::DynamicsError),
}

impl RunError {
    /// Whether the error is about what the user asked for (a value, a file, a combination)
    /// rather than about the run itself: the command line reports it as a usage error.
    #[must_use]
    pub fn is_usage(&self) -> bool {
        match self {
            Self::Parameter(_)
            | Self::Setup(_)
            | Self::InitialCondition(_)
            | Self::Config(_)
            | Self::Urdf(_)
            | Self::FirmwareConfiguration(_)
            | Self::MujocoRun(_) => true,
            Self::Output(e) => e.is_usage(),
            Self::Sweep(e) => e.is_usage(),
            _ => false,
        }
    }
}
