//! Switching the walking controller's gait at a step (the host's commanded speed, feature
//! `gait-switch`): the switch to make, the desired outputs' transition on its step, and the
//! controller's calls that set them up. Left out of the firmware.

use super::barriers::WalkingBarriers;
use super::desired::{self, Gait};
use super::tracking::OutputErrors;
use super::{BarrierParameters, BoundaryFunctions, WalkingController};
use crate::SetupError;
use crate::biped::{BipedState, StepContext};

/// The correction of a switch's step: `pending` (its duration in τ) until the step's first
/// solved state is seen, then `active` for the rest of step `step`.
#[derive(Clone, Copy, Debug)]
pub(super) struct SwitchTransition {
    pub(super) step: u32,
    pub(super) pending: Option<f64>,
    pub(super) active: Option<desired::OutputTransition>,
}

impl SwitchTransition {
    pub(super) const NONE: Self = Self {
        step: 0,
        pending: None,
        active: None,
    };
}

/// A gait the controller switches to on the first tick of step `from_step` or later: the
/// parts of [`WalkingParameters`] a gait file carries that differ between gaits (the desired
/// outputs, f_l and f_u, the barriers' V_max and γ), with the barriers built from them.
#[derive(Clone, Copy, Debug)]
pub(super) struct GaitSwitch {
    pub(super) from_step: u32,
    /// The transition's duration as a fraction of `gait`'s step time (0: none).
    pub(super) transition: f64,
    pub(super) gait: Gait,
    pub(super) boundaries: BoundaryFunctions,
    pub(super) barrier_parameters: BarrierParameters,
    pub(super) barriers: WalkingBarriers,
}

impl WalkingController {
    /// Switches the gait (the desired outputs `gait`, f_l and f_u `boundaries`, V_max and the
    /// γ of `barriers`) on the first tick whose step count is `from_step` or more: at the
    /// impact that starts that step, the tick that first sees it. Every other parameter, the
    /// CLFs, the warm start and the counters stay. Validated now (the parameters the
    /// controller would then have, and the barriers built from them); on an error nothing
    /// changes. A second call replaces a switch not yet made. The host's commanded speed
    /// (feature `gait-switch`), not the firmware's.
    ///
    /// `transition`, a fraction of the new gait's step time (0 for none; not negative, and
    /// finite): for that long in τ, the new step's desired outputs carry an
    /// [`desired::OutputTransition`] matching the outputs and their rates at the step's first tick
    /// (`SetupError::Parameter` for another value).
    pub fn switch_gait_at(
        &mut self,
        from_step: u32,
        gait: &Gait,
        boundaries: &BoundaryFunctions,
        barriers: &BarrierParameters,
        transition: f64,
    ) -> Result<(), SetupError> {
        crate::ParameterError::require_non_negative("switch.transition", transition)?;
        let mut next = self.parameters;
        next.gait = *gait;
        next.boundaries = *boundaries;
        next.barriers = *barriers;
        next.validate()?;
        let built = WalkingBarriers::new(barriers, boundaries)?;
        self.switch = Some(GaitSwitch {
            from_step,
            transition,
            gait: *gait,
            boundaries: *boundaries,
            barrier_parameters: *barriers,
            barriers: built,
        });
        Ok(())
    }

    /// Starts every step after the first with an [`desired::OutputTransition`] of `fraction` of the
    /// gait's step time (0 for none, the default; not negative, and finite): the desired
    /// outputs begin each step on the outputs and rates the impact left, as a switch's step
    /// does. A switch's own transition takes precedence on its step. Host only (feature
    /// `gait-switch`): a robustness experiment, not the firmware's.
    pub fn set_step_transition(&mut self, fraction: f64) -> Result<(), SetupError> {
        crate::ParameterError::require_non_negative("step_transition", fraction)?;
        self.step_transition = fraction;
        Ok(())
    }

    /// The step from which a switch not yet made takes effect, if one is pending.
    #[must_use]
    pub fn pending_switch(&self) -> Option<u32> {
        self.switch.as_ref().map(|s| s.from_step)
    }

    /// The correction of the desired outputs for this tick of step `step`: made on the
    /// transition step's first tick that models its own state (not a predicted impact's),
    /// from that tick's uncorrected errors, then kept for that step; none on other steps.
    pub(super) fn switch_transition(
        &mut self,
        step: &StepContext,
        after_impact: bool,
        state: &BipedState,
    ) -> desired::OutputTransition {
        let t = &mut self.transition;
        if t.step != step.step {
            return desired::OutputTransition::NONE;
        }
        if let Some(duration) = t.pending
            && !after_impact
        {
            let plain = OutputErrors::new(
                &self.outputs,
                &self.parameters.gait,
                &state.q,
                &state.qd,
                &step.start_configuration,
            );
            t.pending = None;
            t.active = Some(desired::OutputTransition::matching(
                plain.time.tau,
                duration,
                plain.time.rate,
                &plain.y2,
                &plain.y2_rate,
                plain.y1,
            ));
        }
        t.active.unwrap_or(desired::OutputTransition::NONE)
    }
}
