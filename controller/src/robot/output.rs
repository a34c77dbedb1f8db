//! What one tick of the robot loop hands back: the motor torques, a [`RobotStatus`] (the
//! fault → status → output table of [`super`]), and the [`RobotDiagnostics`] of what the loop
//! knew. Owns these types and their names; the loop that fills them is [`super::RobotLoop`].

use core::fmt;

use super::contact::{FootReading, Touchdown};
use super::motors::{Leg, MotorTorques};
use super::sensors::FrameError;
use super::supervisor::{LimitActivity, SafetyCause, SupervisorState};
use crate::walking::{TickReport, TickStatus};

/// Why a tick had no frame to act on.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum FrameProblem {
    /// None arrived.
    Missing,
    /// One arrived and was rejected.
    Rejected(FrameError),
}

impl fmt::Display for FrameProblem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Missing => f.write_str("no frame"),
            Self::Rejected(e) => write!(f, "frame rejected: {e}"),
        }
    }
}

/// What a tick did (the fault → status → output table of the module documentation).
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum RobotStatus {
    /// The loop is not set up: zero torque.
    NotSetUp,
    /// No valid frame since set-up or reset: zero torque.
    Waiting,
    /// The walking controller ran; its status.
    Walking(TickStatus),
    /// Walking, but no frame to act on: the last torques held.
    Held(FrameProblem),
    /// Both feet down (settling, standing or initiating: the supervisor's state says
    /// which): the standing controller ran; its status.
    #[cfg(feature = "standing")]
    Standing(crate::standing::StandingStatus),
    /// Damping, and why.
    SafeDamping(SafetyCause),
    /// Motors off, and why.
    MotorsOff(SafetyCause),
}

impl RobotStatus {
    /// A stable name, for logs and tables.
    #[must_use]
    pub const fn name(&self) -> &'static str {
        match self {
            Self::NotSetUp => "not_set_up",
            Self::Waiting => "waiting",
            Self::Walking(_) => "walking",
            Self::Held(_) => "held",
            #[cfg(feature = "standing")]
            Self::Standing(_) => "standing",
            Self::SafeDamping(_) => "safe_damping",
            Self::MotorsOff(_) => "motors_off",
        }
    }
}

impl fmt::Display for RobotStatus {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NotSetUp => f.write_str("not set up"),
            Self::Waiting => f.write_str("waiting for the first valid frame"),
            Self::Walking(TickStatus::Held(fault)) => {
                write!(f, "walking, the controller holds: {fault}")
            }
            Self::Walking(status) => write!(f, "walking ({})", status.name()),
            Self::Held(problem) => write!(f, "walking, torques held: {problem}"),
            #[cfg(feature = "standing")]
            Self::Standing(status) => write!(f, "both feet down ({})", status.name()),
            Self::SafeDamping(cause) => write!(f, "safe damping: {cause}"),
            Self::MotorsOff(cause) => write!(f, "motors off: {cause}"),
        }
    }
}

/// The report of the controller that ran on a tick, if one did: one or the other, so a
/// tick's output holds one report's storage, not both (it is on every tick's stack).
#[derive(Clone, Copy, Debug, PartialEq)]
// One storage for the variants is the point (no heap to box the larger one in; with the
// host's features the walking report grows past the lint's threshold).
#[allow(clippy::large_enum_variant)]
pub enum ControllerReport {
    /// Neither ran.
    None,
    /// The walking controller's.
    Walking(TickReport),
    /// The standing controller's.
    #[cfg(feature = "standing")]
    Standing(crate::standing::StandingReport),
}

/// What the loop knew on one tick.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RobotDiagnostics {
    /// The report of the controller that ran, if one did ([`Self::walking`],
    /// [`Self::standing`]).
    pub controller: ControllerReport,
    /// The supervisor's state after the tick.
    pub supervisor: SupervisorState,
    /// Why the tick had no frame, if it had none.
    pub frame: Option<FrameProblem>,
    /// The stance leg.
    pub stance: Leg,
    /// Steps completed since the walk started (0 during the first).
    pub step: u32,
    /// τ of the step, s (NaN when the controller did not run).
    pub tau: f64,
    /// The joint angles, rad, per motor (the last valid frame's).
    pub angles: MotorTorques,
    /// The joint rates, rad/s, per motor: estimated (or measured).
    pub rates: MotorTorques,
    /// Each foot's contact (left, right).
    pub contact: [FootReading; 2],
    /// The touchdown detected on this tick, if any.
    pub touchdown: Option<Touchdown>,
    /// The last landing's height above the previous stance sole, m (none before the first
    /// touchdown).
    pub last_landing_height: Option<f64>,
    /// The stance ankle's position (x, z), m, by odometry from the walk's start (x = 0, sole
    /// at z = 0).
    pub stance_ankle: [f64; 2],
    /// The torso's pitch, rad (NaN when not computed this tick).
    pub torso_pitch: f64,
    /// The stance foot's roll, rad, with an IMU.
    pub stance_foot_roll: Option<f64>,
    /// The hip above the stance sole, m (NaN when not computed this tick).
    pub hip_height: f64,
    /// The swing sole above the stance sole, m, in the labelling before any touchdown on
    /// this tick (NaN when not computed this tick).
    pub swing_height: f64,
    /// Which limits acted on which motors.
    pub limits: LimitActivity,
    /// Consecutive ticks held or without barriers.
    pub hold_run: u32,
    /// Consecutive ticks without a valid frame.
    pub ticks_without_frame: u32,
}

impl RobotDiagnostics {
    /// The walking controller's report, when it ran.
    #[must_use]
    pub fn walking(&self) -> Option<&TickReport> {
        match &self.controller {
            ControllerReport::Walking(report) => Some(report),
            _ => None,
        }
    }

    /// The standing controller's report, when it ran.
    #[cfg(feature = "standing")]
    #[must_use]
    pub fn standing(&self) -> Option<&crate::standing::StandingReport> {
        match &self.controller {
            ControllerReport::Standing(report) => Some(report),
            _ => None,
        }
    }
}

/// One tick's result.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RobotOutput {
    /// The motor torques, N·m, in [`Motor::ALL`](super::Motor::ALL)'s order. Always finite.
    pub torques: MotorTorques,
    /// What the tick did.
    pub status: RobotStatus,
    /// What it knew.
    pub diagnostics: RobotDiagnostics,
}
