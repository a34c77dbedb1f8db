//! The robot loop behind the firmware's tick interface: the configuration the firmware
//! compiles in, and the loop's output turned into the reply's fields. The [`Probe`] is the
//! loop's observer itself: it is told each [`Part`](crate::Part) as the loop and its walking
//! controller begin it.
//!
//! Owns only that: the loop is `controller::robot::RobotLoop`, the same code the host
//! simulation runs, and the reply's layout is [`crate::protocol`]'s.

use controller::SetupError;
use controller::biped::BipedParameters;
use controller::clf::ClfError;
use controller::robot::{
    FrameError, FrameProblem, RobotLoop, RobotOutput, RobotParameters, RobotStatus, SensorFrame,
};
use controller::walking::{Fault, SolvedClfs, TickReport, TickStatus, WalkingParameters};

use crate::protocol::{
    ControlStatus, Diagnostics, FootState, FrameCheck, LoopDiagnostics, LoopStatus, QpStatus,
    TickOutput,
};
use crate::{CommandError, Probe, RobotCommand, TickController};

/// What the firmware runs: the model, the walking controller's parameters and the robot
/// loop's. Compiled in; a host that compares its own loop with the firmware's runs these.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Configuration {
    /// The model.
    pub model: BipedParameters,
    /// The walking controller.
    pub walking: WalkingParameters,
    /// The robot loop around it.
    pub robot: RobotParameters,
}

impl Configuration {
    /// The firmware's: every part's default (`BipedParameters::default()`,
    /// `WalkingParameters::default()`, `RobotParameters::default()`), the host's main job's
    /// too. A `const fn`, so that the firmware keeps it in a `static` (flash) rather than
    /// building it on the boot's stack.
    #[must_use]
    pub const fn firmware() -> Self {
        Self {
            model: BipedParameters::amber3_flat_foot(),
            walking: WalkingParameters::refit(),
            robot: RobotParameters::DEFAULT,
        }
    }

    /// Sets `robot` up in place with this configuration (the walking controller and its
    /// solver built where they lie, no copy of the loop on the stack): how the firmware fills
    /// its static at boot.
    pub fn set_up(&self, robot: &mut RobotLoop) -> Result<(), SetupError> {
        robot.set_up(&self.model, &self.walking, &self.robot)
    }

    /// The walking controller's three CARE solutions for this configuration: what the
    /// firmware's build script solves on the host, so that the image needs no CARE solver.
    pub fn solve_clfs(&self) -> Result<SolvedClfs, ClfError> {
        let clf = &self.walking.clf;
        SolvedClfs::solve(&clf.res_clf, clf.state_weight)
    }

    /// [`Configuration::set_up`] with the CAREs already solved ([`Configuration::solve_clfs`]),
    /// the same loop bit for bit: how the firmware fills its static at boot.
    pub fn set_up_solved(
        &self,
        robot: &mut RobotLoop,
        solved: &SolvedClfs,
    ) -> Result<(), SetupError> {
        robot.set_up_solved(&self.model, &self.walking, &self.robot, solved)
    }
}

/// The reply's code for a walking tick's status.
#[must_use]
pub fn control_status(status: &TickStatus) -> ControlStatus {
    match status {
        TickStatus::Solved => ControlStatus::Solved,
        TickStatus::SolvedWithoutBarriers(_) => ControlStatus::Fallback,
        TickStatus::Held(Fault::NonFiniteState) => ControlStatus::InvalidState,
        TickStatus::Held(Fault::OutsideDomain(_) | Fault::PhaseOutOfRange { .. }) => {
            ControlStatus::OutsideDomain
        }
        TickStatus::Held(Fault::Wrench(_)) => ControlStatus::UngroundedWrench,
        // Held for any other reason, and any status the controller adds later.
        _ => ControlStatus::Held,
    }
}

/// The reply's walking diagnostics for a tick's report (or [`Diagnostics::not_run`]): the
/// QP's wrench and relaxations (NaN when no QP was solved), every barrier's margin h − k, the
/// iterations and the QP's status.
#[must_use]
pub fn diagnostics(report: Option<&TickReport>) -> Diagnostics {
    let Some(report) = report else {
        return Diagnostics::not_run();
    };
    let solved = !matches!(report.status, TickStatus::Held(_));
    Diagnostics {
        tick: control_status(&report.status),
        wrench: report.wrench.unwrap_or([f64::NAN; 3]),
        barriers: report.barriers.map(|b| b.margin),
        clf_relaxations: report.relaxations.unwrap_or([f64::NAN; 3]),
        qp_iterations: report.qp_iterations,
        qp_status: if solved || report.qp_iterations > 0 {
            QpStatus::from(report.qp_status)
        } else {
            QpStatus::NotRun
        },
    }
}

/// The reply's status code for a loop's status.
#[must_use]
pub fn loop_status(status: &RobotStatus) -> LoopStatus {
    match status {
        RobotStatus::Waiting => LoopStatus::Waiting,
        RobotStatus::Walking(_) => LoopStatus::Walking,
        RobotStatus::Held(_) => LoopStatus::Held,
        RobotStatus::SafeDamping(_) => LoopStatus::SafeDamping,
        RobotStatus::MotorsOff(_) => LoopStatus::MotorsOff,
        #[cfg(feature = "standing")]
        RobotStatus::Standing(_) => LoopStatus::Standing,
        // NotSetUp, and any status the loop adds later: nothing it computed.
        _ => LoopStatus::NotSetUp,
    }
}

/// The reply's code for why a tick had no frame.
#[must_use]
pub fn frame_check(problem: Option<&FrameProblem>) -> FrameCheck {
    match problem {
        None => FrameCheck::Accepted,
        Some(FrameProblem::Missing) => FrameCheck::Missing,
        Some(FrameProblem::Rejected(e)) => match e {
            FrameError::NonFinite { .. } => FrameCheck::NonFinite,
            FrameError::CountOutOfRange { .. } => FrameCheck::CountOutOfRange,
            FrameError::MissingRates => FrameCheck::MissingRates,
            FrameError::NotNewer { .. } => FrameCheck::NotNewer,
            // TimeNotLater, and any check the loop adds later.
            _ => FrameCheck::TimeNotLater,
        },
    }
}

/// The reply's controller diagnostics for a standing tick's report, in the walking ones'
/// fields: `tick` solved, fallback (solved without the torque bounds) or held; the stance
/// foot's wrench; no barriers (NaN); the posture CLF's relaxation first, then NaN; the
/// iterations and the QP's status.
#[cfg(feature = "standing")]
#[must_use]
pub fn standing_diagnostics(report: &controller::standing::StandingReport) -> Diagnostics {
    use controller::standing::StandingStatus;
    let solved = !matches!(report.status, StandingStatus::Held(_));
    Diagnostics {
        tick: match report.status {
            StandingStatus::Solved => ControlStatus::Solved,
            StandingStatus::SolvedWithoutTorqueBounds(_) => ControlStatus::Fallback,
            // Held, and any status the controller adds later.
            _ => ControlStatus::Held,
        },
        wrench: report.stance_wrench.unwrap_or([f64::NAN; 3]),
        barriers: [f64::NAN; 5],
        clf_relaxations: [report.relaxation.unwrap_or(f64::NAN), f64::NAN, f64::NAN],
        qp_iterations: report.qp_iterations,
        qp_status: if solved || report.qp_iterations > 0 {
            QpStatus::from(report.qp_status)
        } else {
            QpStatus::NotRun
        },
    }
}

/// The reply's output for a loop's tick.
#[must_use]
pub fn tick_output(output: &RobotOutput) -> TickOutput {
    let d = &output.diagnostics;
    #[cfg(feature = "standing")]
    let walking = match d.standing() {
        Some(report) => standing_diagnostics(report),
        None => diagnostics(d.walking()),
    };
    #[cfg(not(feature = "standing"))]
    let walking = diagnostics(d.walking());
    TickOutput {
        torques: output.torques,
        status: loop_status(&output.status),
        walking,
        robot: LoopDiagnostics {
            stance: d.stance,
            step: d.step,
            tau: d.tau,
            supervisor: d.supervisor,
            frame: frame_check(d.frame.as_ref()),
            touchdown: d.touchdown.map(|t| t.source),
            feet: d.contact.map(|c| FootState {
                loaded: c.loaded,
                health: c.health,
            }),
            limits: d.limits,
            rates: d.rates,
        },
    }
}

impl TickController for RobotLoop {
    fn tick<P: Probe>(&mut self, frame: Option<&SensorFrame>, probe: &mut P) -> TickOutput {
        tick_output(&self.tick_observed(frame, probe))
    }

    fn reset(&mut self) {
        RobotLoop::reset(self);
    }

    fn command(&mut self, command: RobotCommand) -> Result<(), CommandError> {
        RobotLoop::command(self, command)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::NoProbe;
    use controller::robot::{Leg, SupervisorState};

    fn firmware() -> std::boxed::Box<RobotLoop> {
        let mut robot = std::boxed::Box::new(RobotLoop::UNSET);
        Configuration::firmware().set_up(&mut robot).unwrap();
        robot
    }

    #[test]
    fn the_loop_set_up_from_solved_clfs_is_the_loop_set_up() {
        let configuration = Configuration::firmware();
        let solved = configuration.solve_clfs().unwrap();
        let mut from_solved = std::boxed::Box::new(RobotLoop::UNSET);
        configuration
            .set_up_solved(&mut from_solved, &solved)
            .unwrap();
        // Debug prints every f64 to the digits that round-trip: equal text, equal state.
        assert_eq!(format!("{:?}", *from_solved), format!("{:?}", *firmware()));
    }

    #[test]
    fn a_loop_not_set_up_replies_not_set_up_with_zero_torque() {
        let mut robot = std::boxed::Box::new(RobotLoop::UNSET);
        let out = TickController::tick(&mut *robot, None, &mut NoProbe);
        assert_eq!(out.status, LoopStatus::NotSetUp);
        assert_eq!(out.torques, [0.0; 6]);
        assert_eq!(out.walking.tick, ControlStatus::NotRun);
    }

    #[test]
    fn a_missing_frame_while_starting_waits_and_the_reset_command_resets() {
        let mut robot = firmware();
        let out = TickController::tick(&mut *robot, None, &mut NoProbe);
        assert_eq!(out.status, LoopStatus::Waiting);
        assert_eq!(out.robot.frame, FrameCheck::Missing);
        assert_eq!(out.robot.supervisor, SupervisorState::Starting);
        assert_eq!(out.robot.stance, Leg::Left);
        assert_eq!(out.walking.qp_status, QpStatus::NotRun);
        assert!(out.walking.wrench.iter().all(|v| v.is_nan()));
        TickController::reset(&mut *robot);
        assert_eq!(robot.supervisor_state(), SupervisorState::Starting);
    }

    #[test]
    fn every_frame_problem_has_its_code() {
        use controller::robot::{FrameField, Motor};
        let cases = [
            (None, FrameCheck::Accepted),
            (Some(FrameProblem::Missing), FrameCheck::Missing),
            (
                Some(FrameProblem::Rejected(FrameError::NonFinite {
                    field: FrameField::Time,
                })),
                FrameCheck::NonFinite,
            ),
            (
                Some(FrameProblem::Rejected(FrameError::CountOutOfRange {
                    motor: Motor::LeftKnee,
                    counts: 9000,
                })),
                FrameCheck::CountOutOfRange,
            ),
            (
                Some(FrameProblem::Rejected(FrameError::MissingRates)),
                FrameCheck::MissingRates,
            ),
            (
                Some(FrameProblem::Rejected(FrameError::NotNewer {
                    sequence: 3,
                    last: 4,
                })),
                FrameCheck::NotNewer,
            ),
            (
                Some(FrameProblem::Rejected(FrameError::TimeNotLater {
                    time: 1.0,
                    last: 2.0,
                })),
                FrameCheck::TimeNotLater,
            ),
        ];
        for (problem, code) in cases {
            assert_eq!(frame_check(problem.as_ref()), code, "{problem:?}");
        }
    }
}
