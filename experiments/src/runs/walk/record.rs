//! What the walk keeps of each control tick, and the controller wrappers that keep it: the
//! state the walking controller was given, its context, its report and Clarabel's
//! comparison, and on a robot the loop's frame and output.
//!
//! Owns [`TickLog`] and the recorders, one per interface; does not own what is made of the
//! records (the summary, the CSV, the figures).

use controller::biped::{BipedState, StepContext, TorqueController, Torques};
use controller::robot::{MotorTorques, RobotLoop, RobotOutput, SensorFrame};
use controller::walking::{TickReport, WalkingController, WalkingQp};
use indicatif::ProgressBar;
use plant::MotorController;

use super::cross_check::{ClarabelObserver, OracleCheck};
use super::speed::Switcher;

/// One control tick of the walk.
#[derive(Clone, Debug)]
pub struct TickLog {
    /// Time, s.
    pub t: f64,
    /// Steps completed.
    pub step: u32,
    /// The state the walking controller was given (on a robot, the loop's estimate).
    pub state: BipedState,
    /// The step context it was given.
    pub context: StepContext,
    /// What it returned, when it ran.
    pub report: Option<TickReport>,
    /// On a robot: the frame the loop read and what it did.
    pub robot: Option<RobotTick>,
    /// Clarabel on each QP solved this tick (empty without the cross-check).
    pub checks: Vec<OracleCheck>,
}

/// One tick of the robot loop.
#[derive(Clone, Copy, Debug)]
pub struct RobotTick {
    /// What the hardware read.
    pub frame: SensorFrame,
    /// The loop's torques, status and diagnostics.
    pub output: RobotOutput,
}

impl TickLog {
    /// The torques the controller gave the motors, in the coordinates' labelling of the
    /// state it was given.
    #[must_use]
    pub fn torques(&self) -> Option<Torques> {
        match (&self.robot, &self.report) {
            (Some(r), _) => Some(Torques::from(controller::robot::to_joints(
                &r.output.torques,
                r.output.diagnostics.stance,
            ))),
            (None, Some(report)) => Some(report.torques),
            (None, None) => None,
        }
    }
}

/// The controller, recording every tick; `apply` turns each tick's record into the torques
/// the plant gets.
pub(super) struct Recorder<A> {
    pub(super) switcher: Option<Switcher>,
    pub(super) controller: WalkingController,
    pub(super) cross_check: bool,
    pub(super) ticks: Vec<TickLog>,
    pub(super) qps: Option<Vec<WalkingQp>>,
    pub(super) progress: Option<ProgressBar>,
    pub(super) apply: A,
}

impl<A: FnMut(&mut TickLog) -> Torques> TorqueController for Recorder<A> {
    fn torques(&mut self, t: f64, state: &BipedState, step: &StepContext) -> Torques {
        let mut observer = ClarabelObserver {
            cross_check: self.cross_check,
            checks: Vec::new(),
            recorded: self.qps.take(),
        };
        let report = self.controller.update_observed(state, step, &mut observer);
        if let Some(switcher) = &mut self.switcher {
            switcher.after_tick(step.step, &mut self.controller);
        }
        self.qps = observer.recorded;
        if let Some(bar) = &self.progress {
            bar.set_position(u64::from(step.step));
        }
        self.ticks.push(TickLog {
            t,
            step: step.step,
            state: *state,
            context: *step,
            report: Some(report),
            robot: None,
            checks: observer.checks,
        });
        match self.ticks.last_mut() {
            Some(log) => (self.apply)(log),
            None => report.torques,
        }
    }
}

/// The robot loop, recording every tick; `apply` turns each tick's record into the torques
/// the motors get (the loop's own, or the firmware's in the host-in-the-loop run).
pub(super) struct RobotRecorder<A> {
    pub(super) switcher: Option<Switcher>,
    pub(super) robot: Box<RobotLoop>,
    pub(super) cross_check: bool,
    pub(super) ticks: Vec<TickLog>,
    pub(super) qps: Option<Vec<WalkingQp>>,
    pub(super) progress: Option<ProgressBar>,
    pub(super) apply: A,
}

impl<A: FnMut(&mut TickLog) -> MotorTorques> MotorController for RobotRecorder<A> {
    fn motor_torques(&mut self, t: f64, frame: &SensorFrame) -> MotorTorques {
        let mut observer = ClarabelObserver {
            cross_check: self.cross_check,
            checks: Vec::new(),
            recorded: self.qps.take(),
        };
        let output = self.robot.tick_observed(Some(frame), &mut observer);
        if let Some(switcher) = &mut self.switcher {
            switcher.after_tick(output.diagnostics.step, self.robot.controller_mut());
        }
        self.qps = observer.recorded;
        let d = &output.diagnostics;
        if let Some(bar) = &self.progress {
            bar.set_position(u64::from(d.step));
        }
        self.ticks.push(TickLog {
            t,
            step: d.step,
            state: *self.robot.state(),
            context: self.robot.step_context(),
            report: d.walking().copied(),
            robot: Some(RobotTick {
                frame: *frame,
                output,
            }),
            checks: observer.checks,
        });
        match self.ticks.last_mut() {
            Some(log) => (self.apply)(log),
            None => output.torques,
        }
    }
}
