//! What the walk keeps of each control tick, and the controller wrapper that keeps it: the
//! state the controller was given, its context, its report and Clarabel's comparison.
//!
//! Owns [`TickLog`] and the recorder; does not own what is made of the records (the
//! summary, the CSV, the figures).

use controller::biped::{BipedState, StepContext, TorqueController, Torques};
use controller::walking::{TickReport, WalkingController, WalkingQp};
use indicatif::ProgressBar;

use super::cross_check::{ClarabelObserver, OracleCheck};

/// One control tick of the walk.
#[derive(Clone, Debug)]
pub struct TickLog {
    /// Time, s.
    pub t: f64,
    /// Steps completed.
    pub step: u32,
    /// The measured state.
    pub state: BipedState,
    /// The step context the controller was given.
    pub context: StepContext,
    /// What the controller returned.
    pub report: TickReport,
    /// Clarabel on each QP solved this tick (empty without the cross-check).
    pub checks: Vec<OracleCheck>,
}

/// The controller, recording every tick; `apply` turns each tick's record into the torques
/// the plant gets.
pub(super) struct Recorder<A> {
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
        self.qps = observer.recorded;
        if let Some(bar) = &self.progress {
            bar.set_position(u64::from(step.step));
        }
        self.ticks.push(TickLog {
            t,
            step: step.step,
            state: *state,
            context: *step,
            report,
            checks: observer.checks,
        });
        match self.ticks.last_mut() {
            Some(log) => (self.apply)(log),
            None => report.torques,
        }
    }
}
