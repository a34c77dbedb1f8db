//! The robot loop's parameters: the control rate and each part's (sensors, rate estimator,
//! touchdown detection, supervisor, torque limits, the rates it starts from), their checks
//! and the project's defaults.

use super::{
    EstimatorParameters, SensorConfig, SupervisorParameters, TorqueLimits, TouchdownParameters,
};
use crate::ParameterError;

/// Every parameter of the robot loop (the walking controller's are
/// [`WalkingParameters`](crate::walking::WalkingParameters)).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RobotParameters {
    /// Control ticks per second, Hz: one [`RobotLoop::tick`](super::RobotLoop::tick) per period.
    pub rate: f64,
    /// The sensors.
    pub sensors: SensorConfig,
    /// The rate estimator.
    pub estimator: EstimatorParameters,
    /// Touchdown detection and the initial stance.
    pub touchdown: TouchdownParameters,
    /// The safety supervisor.
    pub supervisor: SupervisorParameters,
    /// Saturation and rate limit.
    pub limits: TorqueLimits,
    /// What the rate estimate starts from at the first frame.
    pub start_rates: StartRates,
}

/// What the rate estimate starts from at the walk's first frame (and after a reset): an
/// estimator cannot know rates from one frame, and a walking controller told the wrong ones
/// asks the ground for torques it cannot give within a few ticks.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum StartRates {
    /// At rest: a robot switched on standing still.
    AtRest,
    /// On the gait: the rates that put the hip at v_hip and every output on its desired
    /// rate at the first frame's posture ([`crate::walking::initial::gait_rates`] at τ = 0),
    /// for a loop switched on into a robot already walking its gait (every walk of this
    /// project starts on the gait's cycle).
    #[default]
    OnGait,
}

impl RobotParameters {
    /// [`Default::default`] as a constant, for a `static` (the firmware's configuration
    /// lies in flash, not on the stack at boot).
    pub const DEFAULT: Self = Self {
        rate: 1000.0,
        sensors: SensorConfig::DEFAULT,
        estimator: EstimatorParameters::DEFAULT,
        touchdown: TouchdownParameters::DEFAULT,
        supervisor: SupervisorParameters::DEFAULT,
        limits: TorqueLimits::DEFAULT,
        start_rates: StartRates::OnGait,
    };

    /// All zero (not valid).
    pub(crate) const UNSET: Self = Self {
        rate: 0.0,
        sensors: SensorConfig::UNSET,
        estimator: EstimatorParameters::UNSET,
        touchdown: TouchdownParameters::UNSET,
        supervisor: SupervisorParameters::UNSET,
        limits: TorqueLimits::UNSET,
        start_rates: StartRates::AtRest,
    };

    /// Checks every value's range; the error names the field.
    pub fn validate(&self) -> Result<(), ParameterError> {
        ParameterError::require(
            "rate",
            self.rate,
            self.rate.is_finite() && self.rate >= 1.0 && self.rate <= 1e6,
            "in [1, 1e6] Hz",
        )?;
        self.sensors.validate()?;
        self.estimator.validate()?;
        self.touchdown.validate()?;
        self.supervisor.validate()?;
        self.limits.validate()
    }
}

/// 1 kHz (the controller's rate, SPEC section 5) and each part's defaults: see
/// [`SensorConfig`], [`EstimatorParameters`], [`TouchdownParameters`],
/// [`SupervisorParameters`] and [`TorqueLimits`].
impl Default for RobotParameters {
    fn default() -> Self {
        Self::DEFAULT
    }
}
