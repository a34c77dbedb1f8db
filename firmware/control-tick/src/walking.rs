//! The walking controller behind the firmware's tick interface: the wire's [`State`] turned
//! into the controller's measured state and step latch, and its report turned into the
//! reply's status and diagnostics. The [`Probe`] is the controller's observer itself: it is
//! told each [`Part`](crate::Part) as the controller begins it.
//!
//! Owns only that translation; the controller is `controller::walking::WalkingController`,
//! the same code the host simulation runs.

use controller::SetupError;
use controller::biped::{BipedModel, BipedParameters, BipedState, Coordinates, StepContext};
use controller::walking::{Fault, TickReport, TickStatus, WalkingController, WalkingParameters};

use crate::{ControlStatus, Diagnostics, Probe, QpStatus, State, TickController, TickOutput};

/// [`WalkingController`] as a [`TickController`].
#[derive(Clone, Debug)]
pub struct Walking {
    controller: WalkingController,
}

impl Walking {
    /// Not set up: all zero, so a `static` holding it lies in `.bss`; every tick holds
    /// until [`Walking::set_up_firmware`] (see `WalkingController::UNSET`).
    pub const UNSET: Self = Self {
        controller: WalkingController::UNSET,
    };

    /// The controller the firmware runs: the default model and the default walking
    /// parameters, the host's main job's too.
    pub fn firmware() -> Result<Self, SetupError> {
        let mut walking = Self::UNSET;
        walking.set_up_firmware()?;
        Ok(walking)
    }

    /// Sets `self` up in place as [`Walking::firmware`] builds it, with no copy of the
    /// controller on the stack: how the firmware fills its static at boot.
    pub fn set_up_firmware(&mut self) -> Result<(), SetupError> {
        self.controller
            .set_up(&BipedParameters::default(), &WalkingParameters::default())
    }

    /// Builds the controller (validating `parameters`, solving the CAREs).
    pub fn new(model: BipedModel, parameters: WalkingParameters) -> Result<Self, SetupError> {
        Ok(Self {
            controller: WalkingController::new(model, parameters)?,
        })
    }

    /// The controller.
    #[must_use]
    pub fn controller(&self) -> &WalkingController {
        &self.controller
    }
}

/// The reply's status for a tick's.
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

/// The reply's diagnostics for a tick's report: the QP's wrench and relaxations (NaN when no
/// QP was solved), every barrier's margin h − k, the iterations and the QP's status.
#[must_use]
pub fn diagnostics(report: &TickReport) -> Diagnostics {
    let solved = !matches!(report.status, TickStatus::Held(_));
    Diagnostics {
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

impl TickController for Walking {
    fn tick<P: Probe>(&mut self, state: &State, probe: &mut P) -> TickOutput {
        let measured = BipedState {
            q: Coordinates::from(state.q),
            qd: Coordinates::from(state.qd),
        };
        let step = StepContext {
            step: state.step,
            started_at: 0.0,
            start_configuration: Coordinates::from(state.q_plus),
        };
        let report = self.controller.update_observed(&measured, &step, probe);
        TickOutput {
            torques: report.torques.into(),
            status: control_status(&report.status),
            diagnostics: diagnostics(&report),
        }
    }
}
