//! The errors every constructor in the crate shares: a parameter outside its range, and the
//! set-up failures that can follow from one (solver settings, a CLF without a CARE solution).
//!
//! Per-tick faults are not here: each controller reports them in its own status type, next
//! to the safe output it returns instead.

use core::fmt;

use qp_lite::SettingsError;

use crate::clf::ClfError;
use crate::walking::initial::InitialConditionError;

/// A parameter outside the range the mathematics allows, found at construction.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParameterError {
    /// The parameter's name as it appears in the settings struct.
    pub name: &'static str,
    /// The offending value.
    pub value: f64,
    /// What it has to be.
    pub requirement: &'static str,
}

impl ParameterError {
    // The checks are out of line: a validation is a run of them (about 150 in the
    // firmware's set-up), and inlined, their tests and errors took 2.8 KiB more of the image.
    /// `Ok` if `value` is finite and strictly positive.
    #[inline(never)]
    pub fn require_positive(name: &'static str, value: f64) -> Result<(), Self> {
        Self::require(
            name,
            value,
            value.is_finite() && value > 0.0,
            "finite and > 0",
        )
    }

    /// `Ok` if `value` is finite and not negative.
    #[inline(never)]
    pub fn require_non_negative(name: &'static str, value: f64) -> Result<(), Self> {
        Self::require(
            name,
            value,
            value.is_finite() && value >= 0.0,
            "finite and >= 0",
        )
    }

    /// `Ok` if `value` is finite.
    #[inline(never)]
    pub fn require_finite(name: &'static str, value: f64) -> Result<(), Self> {
        Self::require(name, value, value.is_finite(), "finite")
    }

    /// `Ok` if `holds`, else the error with `requirement`.
    #[inline(never)]
    pub fn require(
        name: &'static str,
        value: f64,
        holds: bool,
        requirement: &'static str,
    ) -> Result<(), Self> {
        if holds {
            Ok(())
        } else {
            Err(Self {
                name,
                value,
                requirement,
            })
        }
    }
}

impl fmt::Display for ParameterError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "parameter `{}` = ", self.name)?;
        // Plain when that is short, the exponent form for a huge or tiny value (1e308, not
        // three hundred digits).
        let size = self.value.abs();
        if size != 0.0 && size.is_finite() && !(1e-4..1e9).contains(&size) {
            write!(f, "{:e}", self.value)?;
        } else {
            write!(f, "{}", self.value)?;
        }
        write!(f, " must be {}", self.requirement)
    }
}

impl core::error::Error for ParameterError {}

/// Why a controller could not be built.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum SetupError {
    /// A parameter is out of range.
    Parameter(ParameterError),
    /// The QP solver's settings are out of range.
    QpSettings(SettingsError),
    /// A control Lyapunov function could not be built.
    Clf(ClfError),
    /// The gait has no initial condition (needed to check the torque bound against it).
    InitialCondition(InitialConditionError),
    /// `torque_limit` is below what holding the gait's first posture q₀ still against
    /// gravity needs: the QP could not even stand.
    TorqueLimitBelowGravity {
        /// The bound, N·m.
        limit: f64,
        /// The largest static torque at q₀, N·m.
        needed: f64,
        /// The joint that needs it (0 = θ_sa … 5 = θ_nsa).
        joint: usize,
    },
}

impl fmt::Display for SetupError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Parameter(e) => write!(f, "{e}"),
            Self::QpSettings(e) => write!(f, "QP solver settings: {e}"),
            Self::Clf(e) => write!(f, "control Lyapunov function: {e}"),
            Self::InitialCondition(e) => write!(f, "the gait's initial condition: {e}"),
            Self::TorqueLimitBelowGravity {
                limit,
                needed,
                joint,
            } => write!(
                f,
                "parameter `torque_limit` = {limit} N·m is below the {needed:.3} N·m that joint \
                 {joint} needs to hold the gait's first posture against gravity"
            ),
        }
    }
}

impl core::error::Error for SetupError {
    fn source(&self) -> Option<&(dyn core::error::Error + 'static)> {
        match self {
            Self::Parameter(e) => Some(e),
            Self::QpSettings(e) => Some(e),
            Self::Clf(e) => Some(e),
            Self::InitialCondition(e) => Some(e),
            Self::TorqueLimitBelowGravity { .. } => None,
        }
    }
}

impl From<ParameterError> for SetupError {
    fn from(e: ParameterError) -> Self {
        Self::Parameter(e)
    }
}

impl From<SettingsError> for SetupError {
    fn from(e: SettingsError) -> Self {
        Self::QpSettings(e)
    }
}

impl From<ClfError> for SetupError {
    fn from(e: ClfError) -> Self {
        match e {
            ClfError::Parameter(p) => Self::Parameter(p),
            other => Self::Clf(other),
        }
    }
}
