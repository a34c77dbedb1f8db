//! The AMBER2 walking controller (thesis sections 4 and 5): human-inspired outputs, three
//! RES-CLFs, the barriers CBF1–CBF5 and the CLF-CBF-QP (4.37), solved by qp-lite once per
//! control tick, warm-started from the previous tick's active set.
//!
//! One call per tick, [`WalkingController::update`]: measured state in; torques, a status
//! and the tick's diagnostics out. It never panics and never returns a non-finite torque:
//!
//! | fault | status | output |
//! |---|---|---|
//! | — | [`TickStatus::Solved`] | the QP's torques |
//! | the CLF-CBF-QP not solved (infeasible, iteration cap, numerical) | [`TickStatus::SolvedWithoutBarriers`] | the torques of the same QP with CBF1–CBF5 (and the torque bounds) removed: the contact constraints, which are physics, outrank the barriers |
//! | that fallback not solved either, a state that is not finite, dynamics that cannot be evaluated | [`TickStatus::Held`] | the last torques applied (zero before the first) |
//!
//! A barrier whose state is already outside its safe set has no finite condition: its
//! row is left out for that tick and [`BarrierReading::enforced`] says so.
//!
//! Torques are indexed by the labelling of the state they are for, so the same motors
//! change index when an impact swaps the legs: held torques are relabelled when the step
//! count changes. With a known actuation delay, a tick whose swing foot will touch down
//! before its torques arrive plans for the state just after that impact and returns those
//! torques in the current labelling (its diagnostics are that state's; the ticks that did
//! are counted in [`TickCounters::after_impact`]).
//!
//! Modules: [`layout`] (where every variable and row is), [`desired`] (y_H, the gait),
//! [`boundary`] (f_l, f_u), [`dynamics`] (q̈ in ū), [`tracking`] (output errors, CLFs),
//! [`barriers`] (CBF1–CBF5), [`assemble`] (the QP), [`parameters`], [`initial`] (the
//! thesis's initial condition), [`report`] (what a tick reports, its parts and their
//! observer); with the host's feature `stale-rows`, `stale` (rows for the torques left in
//! force just after an impact, `WalkingController::set_stale_rows`); with `model-error`,
//! `model_error` (the model's acceleration error fed forward,
//! `WalkingController::set_model_error_feedforward`); with `gait-switch`, `switch` (a gait
//! switched at a step, `WalkingController::switch_gait_at`).

#[cfg(feature = "landing-approach")]
pub mod approach;
pub mod assemble;
pub mod barriers;
pub mod boundary;
pub mod desired;
pub mod dynamics;
pub mod initial;
pub mod layout;
#[cfg(feature = "model-error")]
pub mod model_error;
pub mod parameters;
pub mod report;
mod setup;
#[cfg(feature = "stale-rows")]
pub mod stale;
#[cfg(feature = "gait-switch")]
mod switch;
#[cfg(feature = "motor-lag")]
pub mod torque_interval;
pub mod tracking;

use nalgebra::{ArrayStorage, SMatrix};
use qp_lite::{Settings, Status};

use crate::SetupError;
use crate::biped::{
    BipedModel, BipedParameters, BipedState, Coordinates, DOF, Domain, JOINTS, Kinematics, OUTPUTS,
    OutputVector, StepContext, TorqueController, Torques, WalkingOutputs, index, relabel_torques,
};
use crate::care::CareSettings;
use crate::clf::ResClfSettings;
use assemble::OutputDynamics;
use barriers::{BarrierRow, WalkingBarriers};
use desired::RELATIVE_DEGREE_TWO;
use dynamics::InputDynamics;
#[cfg(feature = "gait-switch")]
use switch::{GaitSwitch, SwitchTransition};
use tracking::{OutputErrors, StateTime, WalkingClfs};

#[cfg(feature = "landing-approach")]
pub use approach::LandingApproach;
pub use boundary::{BoundaryFunctions, BoundaryShape};
pub use desired::{CanonicalWalkingFunction, Gait, OutputTransition};
pub use layout::{
    Barrier, EQUALITIES, INEQUALITIES, VARIABLES, WalkingActiveSet, WalkingQp, WalkingSolution,
    WalkingSolver,
};
#[cfg(any(test, feature = "standing"))]
pub use layout::{TickStorage, TickWorkspace};
#[cfg(feature = "model-error")]
pub use model_error::ModelErrorFeedforward;
pub use parameters::{
    BarrierParameters, ClfParameters, ContactParameters, ControlMode, WalkingParameters,
};
pub use report::{
    BarrierReading, Fault, PHASE_RANGE, Part, TickCounters, TickObserver, TickReport, TickStatus,
    WrenchViolation,
};
#[cfg(feature = "stale-rows")]
pub use stale::{StaleCounters, StaleReading, StaleRows};
#[cfg(feature = "motor-lag")]
pub use torque_interval::TorqueInterval;
pub use tracking::SolvedClfs;

/// The walking controller: model, outputs, CLFs, barriers and solver, with the state it
/// carries between ticks (warm start, last torques, counters). The step latch q⁺ comes in
/// with every tick's [`StepContext`].
///
/// Two ways to build one: [`WalkingController::new`] returns it (about 18 KiB) by value;
/// [`WalkingController::UNSET`] and [`WalkingController::set_up`] build it where it already
/// lies, for a firmware that keeps it in a `static` and cannot afford a stack copy of it.
/// `new` is `UNSET` set up, so the two are the same controller.
#[derive(Clone, Debug)]
pub struct WalkingController {
    model: BipedModel,
    outputs: WalkingOutputs,
    parameters: WalkingParameters,
    clfs: WalkingClfs,
    barriers: WalkingBarriers,
    solver: WalkingSolver,
    problem: WalkingQp,
    /// The previous tick's active set, used when `warm` (a flag beside the set rather than an
    /// `Option`, whose `None` would not be all-zero bytes: see [`WalkingController::UNSET`]).
    warm_start: WalkingActiveSet,
    warm: bool,
    last_torques: Torques,
    /// The step count of the last tick, whose parity says which labelling `last_torques`
    /// are in.
    last_step: u32,
    counters: TickCounters,
    /// The last tick's q̈ in ū (its gain is D⁻¹, columns reordered), and for
    /// [`WalkingController::modelled_inverse_inertia`] which step it modelled.
    dynamics: InputDynamics,
    inertia: ModelledInertia,
    /// Set by a successful [`WalkingController::set_up`]; until then every tick holds.
    ready: bool,
    /// A gait to switch to at a step ([`WalkingController::switch_gait_at`]).
    #[cfg(feature = "gait-switch")]
    switch: Option<GaitSwitch>,
    /// The desired outputs' correction on the step a switch started (or every step, with
    /// `step_transition`).
    #[cfg(feature = "gait-switch")]
    transition: SwitchTransition,
    /// [`WalkingController::set_step_transition`]'s fraction (0: none).
    #[cfg(feature = "gait-switch")]
    step_transition: f64,
    /// [`WalkingController::set_stale_rows`]'s setting.
    #[cfg(feature = "stale-rows")]
    stale: StaleRows,
    /// The state just after the impact this tick's stale-torque rows are for, if they are on.
    #[cfg(feature = "stale-rows")]
    stale_after: Option<BipedState>,
    #[cfg(feature = "stale-rows")]
    stale_counters: StaleCounters,
    /// [`WalkingController::set_model_error_feedforward`]'s gain and the tick's d̂.
    #[cfg(feature = "model-error")]
    model_error: ModelErrorFeedforward,
    /// [`WalkingController::set_landing_approach`]'s setting.
    #[cfg(feature = "landing-approach")]
    approach: LandingApproach,
    /// Whether a tick of the present step has been past the approach's τ_a.
    #[cfg(feature = "landing-approach")]
    approach_reached: bool,
    /// Where the steps take their phase from (the approach's anchor).
    #[cfg(feature = "landing-approach")]
    anchor: approach::PhaseAnchor,
    /// The stance sole's levels CBF2 may measure from.
    #[cfg(feature = "landing-approach")]
    soles: approach::Soles,
    /// The next tick's torque bounds ([`WalkingController::set_torque_interval`]).
    #[cfg(feature = "motor-lag")]
    torque_interval: Option<TorqueInterval>,
    /// [`WalkingController::set_lag_horizon`]'s horizon, s (0: none).
    #[cfg(feature = "motor-lag")]
    lag_horizon: f64,
    /// [`WalkingController::set_lag_change_weight`]'s weight (0: none).
    #[cfg(feature = "motor-lag")]
    lag_change_weight: f64,
}

/// For which step (whose parity is the labelling it is in) the last tick's model, the
/// controller's `dynamics`, was computed. `valid` is false when the last tick did not reach
/// the model (it held before it, or failed there) or modelled a predicted impact's state.
#[derive(Clone, Copy, Debug, PartialEq)]
struct ModelledInertia {
    step: u32,
    valid: bool,
}

/// Every parameter zero (not valid): the placeholder of [`WalkingController::UNSET`].
pub(crate) const UNSET_PARAMETERS: WalkingParameters = WalkingParameters {
    gait: Gait {
        v_hip: 0.0,
        step_time: 0.0,
        outputs: [CanonicalWalkingFunction::ZERO; RELATIVE_DEGREE_TWO],
    },
    boundaries: BoundaryFunctions {
        lower: [0.0; 4],
        upper: [0.0; 3],
    },
    barriers: BarrierParameters {
        v_max: 0.0,
        gamma: [0.0; 5],
        c_nsl: 0.0,
        k_nsl: 0.0,
    },
    clf: ClfParameters {
        res_clf: ResClfSettings {
            epsilon: 0.0,
            rate: None,
            care: CareSettings {
                shift: None,
                tolerance: 0.0,
                max_iterations: 0,
            },
        },
        state_weight: [0.0; 3],
        relaxation_weight: [0.0; 3],
    },
    contact: ContactParameters {
        friction: 0.0,
        cop_margin: 0.0,
        min_normal_force: 0.0,
    },
    domain: Domain {
        penetration_tolerance: 0.0,
        knee_range: [0.0; 2],
    },
    torque_limit: None,
    actuation_delay: 0.0,
    mode: ControlMode::ClfCbfQp,
    qp: Settings {
        max_iterations: 0,
        feasibility_tolerance: 0.0,
        dependency_tolerance: 0.0,
        symmetry_tolerance: 0.0,
        equilibrate: false,
    },
};

impl WalkingController {
    /// A controller that is not set up: every field zero, every tick
    /// [`TickStatus::Held`]`(`[`Fault::NotSetUp`]`)` with zero torques, its accessors'
    /// values placeholders. All of its bytes are zero, so a `static` initialised with it
    /// lies in `.bss` (no flash) and [`WalkingController::set_up`] then builds the
    /// controller in place, field by field, with no copy of it on the stack.
    pub const UNSET: Self = Self {
        model: BipedModel::UNSET,
        outputs: WalkingOutputs::UNSET,
        parameters: UNSET_PARAMETERS,
        clfs: WalkingClfs::UNSET,
        barriers: WalkingBarriers::UNSET,
        solver: WalkingSolver::zeroed(),
        problem: WalkingQp::zeroed(),
        warm_start: WalkingActiveSet::empty(),
        warm: false,
        last_torques: Torques::from_array_storage(ArrayStorage([[0.0; JOINTS]; 1])),
        last_step: 0,
        counters: TickCounters {
            ticks: 0,
            solved: 0,
            without_barriers: 0,
            held: 0,
            after_impact: 0,
        },
        dynamics: InputDynamics::ZERO,
        inertia: ModelledInertia {
            step: 0,
            valid: false,
        },
        ready: false,
        #[cfg(feature = "gait-switch")]
        switch: None,
        #[cfg(feature = "gait-switch")]
        transition: SwitchTransition::NONE,
        #[cfg(feature = "gait-switch")]
        step_transition: 0.0,
        #[cfg(feature = "stale-rows")]
        stale: StaleRows::OFF,
        #[cfg(feature = "stale-rows")]
        stale_after: None,
        #[cfg(feature = "stale-rows")]
        stale_counters: StaleCounters {
            ticks: 0,
            binding: 0,
            dropped: 0,
        },
        #[cfg(feature = "model-error")]
        model_error: ModelErrorFeedforward::OFF,
        #[cfg(feature = "landing-approach")]
        approach: LandingApproach::OFF,
        #[cfg(feature = "landing-approach")]
        approach_reached: false,
        #[cfg(feature = "landing-approach")]
        anchor: approach::PhaseAnchor::NONE,
        #[cfg(feature = "landing-approach")]
        soles: approach::Soles::NONE,
        #[cfg(feature = "motor-lag")]
        torque_interval: None,
        #[cfg(feature = "motor-lag")]
        lag_horizon: 0.0,
        #[cfg(feature = "motor-lag")]
        lag_change_weight: 0.0,
    };

    /// The parameters in use.
    #[must_use]
    pub fn parameters(&self) -> &WalkingParameters {
        &self.parameters
    }

    /// The outputs the controller tracks, on its model.
    #[must_use]
    pub fn outputs(&self) -> &WalkingOutputs {
        &self.outputs
    }

    /// The model the controller plans with.
    #[must_use]
    pub fn model(&self) -> &BipedModel {
        &self.model
    }

    /// The QP of the last tick (the fallback's, if it ran), for cross-checking.
    #[must_use]
    pub fn last_problem(&self) -> &WalkingQp {
        &self.problem
    }

    /// The model, and the tick dynamics', the QP's solver's and problem's storage, to lend
    /// (the robot loop's standing ticks). The dynamics lent are rewritten, so no D⁻¹ of this
    /// controller's is modelled any more ([`Self::modelled_inverse_inertia`]).
    #[cfg(feature = "standing")]
    pub(crate) fn lend(&mut self) -> TickWorkspace<'_> {
        self.inertia.valid = false;
        TickWorkspace {
            model: &self.model,
            dynamics: &mut self.dynamics,
            solver: &mut self.solver,
            problem: &mut self.problem,
        }
    }

    /// D⁻¹(q) of the configuration the last tick modelled, if that tick reached its model
    /// and modelled step `step` (the state as the loop gave it: not a predicted impact's,
    /// which is the next step's). The robot loop's impact map at a touchdown uses it: the
    /// configuration at detection is, to a period's motion, the one the last tick modelled
    /// in the old stance's labelling, so the impact need not build and factor D again.
    #[must_use]
    pub fn modelled_inverse_inertia(&self, step: u32) -> Option<SMatrix<f64, DOF, DOF>> {
        (self.inertia.valid && self.inertia.step == step).then(|| {
            let mut inverse = SMatrix::zeros();
            self.dynamics.write_inverse_inertia(&mut inverse);
            inverse
        })
    }

    /// Tick counts by status.
    #[must_use]
    pub fn counters(&self) -> &TickCounters {
        &self.counters
    }

    /// Bounds on the next tick's torques (feature `motor-lag`), in place of ±`torque_limit`:
    /// the robot loop's reachable interval of lagging motors, in the labelling of the state
    /// the next tick is given. Used by that one tick only; `None`, or an interval that is
    /// not finite or not ordered, leaves the torque bounds the parameters'.
    #[cfg(feature = "motor-lag")]
    pub fn set_torque_interval(&mut self, interval: Option<TorqueInterval>) {
        self.torque_interval = interval.filter(TorqueInterval::is_valid);
    }

    /// For lagging motors (feature `motor-lag`): a tick whose swing sole, at its present
    /// rate of descent, reaches the stance sole's level within `horizon` (s, in [0, 0.1]; 0:
    /// never, the default) plans for the state just after that impact, as a told
    /// actuation delay's tick does, so that the torques the lag carries across the impact
    /// are already moving to the new step's. After a set-up, which forgets it.
    #[cfg(feature = "motor-lag")]
    pub fn set_lag_horizon(&mut self, horizon: f64) -> Result<(), SetupError> {
        crate::ParameterError::require(
            "controller.motor_lag_horizon",
            horizon,
            horizon.is_finite() && (0.0..=0.1).contains(&horizon),
            "in [0, 0.1] s",
        )?;
        self.lag_horizon = horizon;
        Ok(())
    }

    /// For lagging motors (feature `motor-lag`): on a tick told a torque interval, the cost
    /// gains w|u − u₀|², u₀ the motors' present torques (w ≥ 0, finite; 0: none, the
    /// default). A change of the delivered torque leaves the lagging motor's torque at the
    /// period's end past it by nearly as much again (the lag's inverse overshoots), so a
    /// tick that changes its torques fast commits the next ticks to them; the term damps
    /// that. After a set-up, which forgets it.
    #[cfg(feature = "motor-lag")]
    pub fn set_lag_change_weight(&mut self, weight: f64) -> Result<(), SetupError> {
        crate::ParameterError::require_non_negative("controller.motor_lag_change_weight", weight)?;
        self.lag_change_weight = weight;
        Ok(())
    }

    /// One control tick.
    pub fn update(&mut self, state: &BipedState, step: &StepContext) -> TickReport {
        self.update_observed(state, step, &mut ())
    }

    /// One control tick, watched by `observer`.
    pub fn update_observed(
        &mut self,
        state: &BipedState,
        step: &StepContext,
        observer: &mut dyn TickObserver,
    ) -> TickReport {
        observer.enter(Part::Model);
        self.counters.ticks += 1;
        self.follow_step(step);
        // The step after a landing made in the approach, its phase anchored (feature
        // `landing-approach`).
        #[cfg(feature = "landing-approach")]
        let anchored = self.anchored(step);
        #[cfg(feature = "landing-approach")]
        let step = anchored.as_ref().unwrap_or(step);
        let after_impact = self.impact_within_delay(state, step);
        // Lagging motors plan across an impact within their horizon (feature `motor-lag`).
        #[cfg(feature = "motor-lag")]
        let after_impact =
            after_impact.or_else(|| self.impact_within(state, step, self.lag_horizon));
        let (planned, planned_step) = match &after_impact {
            Some((after, next)) => (after, next),
            None => (state, step),
        };
        if after_impact.is_some() {
            self.counters.after_impact += 1;
        }
        #[cfg(feature = "stale-rows")]
        {
            self.stale_after = match after_impact {
                None => self
                    .impact_within(state, step, self.stale.horizon)
                    .map(|(after, _)| after),
                Some(_) => None,
            };
        }
        let report = self.compute(planned, planned_step, after_impact.is_some(), observer);
        // A told interval is this tick's only (feature `motor-lag`).
        #[cfg(feature = "motor-lag")]
        {
            self.torque_interval = None;
        }
        match report.status {
            TickStatus::Solved => self.counters.solved += 1,
            TickStatus::SolvedWithoutBarriers(_) => self.counters.without_barriers += 1,
            TickStatus::Held(_) => self.counters.held += 1,
        }
        self.last_torques = report.torques;
        report
    }

    /// Keeps `last_torques` on their motors across an impact: each swaps the legs once, so
    /// only the parity of the step count matters.
    fn follow_step(&mut self, step: &StepContext) {
        if (step.step ^ self.last_step) & 1 == 1 {
            self.last_torques = relabel_torques(&self.last_torques);
        }
        #[cfg(feature = "gait-switch")]
        if step.step != self.last_step && self.step_transition > 0.0 {
            self.transition = SwitchTransition {
                step: step.step,
                pending: Some(self.step_transition * self.parameters.gait.step_time),
                active: None,
            };
        }
        // A step after a landing made in the landing approach begins on the outputs the
        // impact left (feature `landing-approach`).
        #[cfg(feature = "landing-approach")]
        if step.step != self.last_step || !self.anchor.start_hip.is_finite() {
            let reached = core::mem::take(&mut self.approach_reached);
            let fraction = self.approach.transition;
            if reached && fraction > 0.0 {
                self.transition = SwitchTransition {
                    step: step.step,
                    pending: Some(fraction * self.parameters.gait.step_time),
                    active: None,
                };
            }
            self.follow_approach(step, reached);
        }
        self.last_step = step.step;
        #[cfg(feature = "gait-switch")]
        if let Some(switch) = self.switch
            && step.step >= switch.from_step
        {
            self.parameters.gait = switch.gait;
            self.parameters.boundaries = switch.boundaries;
            self.parameters.barriers = switch.barrier_parameters;
            self.barriers = switch.barriers;
            self.switch = None;
            self.transition = SwitchTransition {
                step: step.step,
                pending: Some(switch.transition * switch.gait.step_time),
                active: None,
            };
        }
    }

    /// With an actuation delay, the state just after the impact if the swing sole, at its
    /// present rate of descent, reaches the stance sole's level before this tick's torques
    /// arrive (the impact map applied now: the touchdown configuration is this one to the
    /// first order in the delay), with the next step's context. `None` without a delay, in
    /// the first half of the nominal step (where the foot has just lifted off, at zero
    /// height and perhaps falling by round-off), or when the impact map gives no downward
    /// impulse.
    // Out of line: the impact's temporaries then leave the stack before the tick's own.
    #[inline(never)]
    fn impact_within_delay(
        &self,
        state: &BipedState,
        step: &StepContext,
    ) -> Option<(BipedState, StepContext)> {
        self.impact_within(state, step, self.parameters.actuation_delay)
    }

    /// The impact prediction with `delay` for the actuation delay: the told delay's
    /// ([`Self::impact_within_delay`]) and the stale-torque rows' horizon's.
    // Always inlined: the firmware's one call site compiles as the function did before it
    // had a second.
    #[inline(always)]
    fn impact_within(
        &self,
        state: &BipedState,
        step: &StepContext,
        delay: f64,
    ) -> Option<(BipedState, StepContext)> {
        if !(self.ready && delay > 0.0) {
            return None;
        }
        let gait = &self.parameters.gait;
        let time = StateTime::new(
            &self.outputs,
            gait,
            &state.q,
            &state.qd,
            &step.start_configuration,
        );
        if time.tau < 0.5 * gait.step_time {
            return None;
        }
        let k = Kinematics::new(&state.q, &state.qd);
        let sole = self.model.swing_height(&k);
        let height = sole.value - self.stance_sole(&state.q);
        let rate = sole.rate(&state.qd);
        if !(rate < 0.0 && height + rate * delay <= 0.0) {
            return None;
        }
        let impact = self.model.impact(&k).ok()?;
        let next = StepContext {
            step: step.step.wrapping_add(1),
            started_at: step.started_at,
            start_configuration: impact.q,
        };
        let after = BipedState {
            q: impact.q,
            qd: impact.qd,
        };
        (impact.impulse.y > 0.0).then_some((after, next))
    }

    /// The stance sole's height in configuration `q`: the stance foot is flat on its ground
    /// (the model's single support), its sole the ankle height below the ankle. The swing
    /// sole is measured from it (the domain check, the impact prediction): the controller
    /// cannot see the ground ahead.
    fn stance_sole(&self, q: &Coordinates) -> f64 {
        q[index::PZ] - self.model.parameters().foot.ankle_height
    }

    // Out of line: six call sites, each of which would inline its 200 bytes.
    #[inline(never)]
    fn held(&self, fault: Fault) -> TickReport {
        let reading = BarrierReading {
            margin: f64::NAN,
            value: None,
            enforced: false,
            binding: false,
        };
        TickReport {
            torques: self.last_torques,
            status: TickStatus::Held(fault),
            wrench: None,
            relaxations: None,
            clf_values: [f64::NAN; 3],
            barriers: [reading; 5],
            tau: f64::NAN,
            outputs: OutputVector::from_element(f64::NAN),
            desired: [f64::NAN; RELATIVE_DEGREE_TWO],
            qp_status: match fault {
                Fault::Qp(status) => status,
                _ => Status::Solved,
            },
            qp_iterations: 0,
            predicted_accelerations: None,
            #[cfg(feature = "stale-rows")]
            stale: None,
            #[cfg(feature = "model-error")]
            model_error: Torques::zeros(),
        }
    }

    /// The tick for `state`; `after_impact`: `state` is the one after a predicted impact,
    /// and fresh torques go back to the labelling before it (held ones already are).
    // Out of line: the tick's temporaries (a few KiB of matrices) then occupy the stack
    // only during the tick, never on top of a caller's own (the firmware's boot-time
    // set-up, for one).
    #[inline(never)]
    fn compute(
        &mut self,
        state: &BipedState,
        step: &StepContext,
        after_impact: bool,
        observer: &mut dyn TickObserver,
    ) -> TickReport {
        self.inertia.valid = false;
        if !self.ready {
            return self.held(Fault::NotSetUp);
        }
        if !(state.is_finite() && step.start_configuration.iter().all(|v| v.is_finite())) {
            return self.held(Fault::NonFiniteState);
        }
        let k = Kinematics::new(&state.q, &state.qd);
        let swing_sole = self.model.swing_sole(&k);
        let stance_sole = self.stance_sole(&state.q);
        if let Err(violation) = self
            .parameters
            .domain
            .check(&state.q, &swing_sole, |_| stance_sole)
        {
            return self.held(Fault::OutsideDomain(violation));
        }
        if let Err(e) = self.dynamics.update(&self.model, &k) {
            return self.held(Fault::Dynamics(e));
        }
        #[cfg(feature = "model-error")]
        self.model_error.apply(&mut self.dynamics, !after_impact);
        if !after_impact {
            self.inertia.step = step.step;
            self.inertia.valid = true;
        }
        self.compute_with(state, step, after_impact, &k, observer)
    }

    /// The landing approach's correction of the desired outputs at τ (none without the
    /// feature `landing-approach`).
    #[cfg_attr(not(feature = "landing-approach"), allow(clippy::unused_self))]
    fn landing_correction(&self, tau: f64, desired: &mut desired::DesiredOutputs) {
        #[cfg(feature = "landing-approach")]
        self.approach.apply(&self.parameters.gait, tau, desired);
        #[cfg(not(feature = "landing-approach"))]
        let _ = (tau, desired);
    }

    /// The tick after the model: outputs, CLFs, CBFs, the QP and the report. Out of line,
    /// so that the model's temporaries (`InputDynamics::update`'s 9×9 matrices) and the QP
    /// solve's are never on the stack together.
    #[inline(never)]
    fn compute_with(
        &mut self,
        state: &BipedState,
        step: &StepContext,
        after_impact: bool,
        k: &Kinematics,
        observer: &mut dyn TickObserver,
    ) -> TickReport {
        observer.enter(Part::Outputs);
        #[cfg(feature = "gait-switch")]
        let transition = self.switch_transition(step, after_impact, state);
        #[cfg(not(feature = "gait-switch"))]
        let transition = desired::OutputTransition::NONE;
        // The landing approach corrects the desired outputs past its phase, after any
        // transition (feature `landing-approach`; without it the correction is none).
        let errors = OutputErrors::with_correction(
            &self.outputs,
            &self.parameters.gait,
            &transition,
            &state.q,
            &state.qd,
            &step.start_configuration,
            |tau, desired| self.landing_correction(tau, desired),
        );
        #[cfg(feature = "landing-approach")]
        if !after_impact && self.approach.active(&self.parameters.gait, errors.time.tau) {
            self.approach_reached = true;
        }
        let dynamics = &self.dynamics;
        let p = &self.parameters;
        let tau = errors.time.tau;
        let phase_range = PHASE_RANGE.map(|n| n * p.gait.step_time);
        if !(tau >= phase_range[0] && tau <= phase_range[1]) {
            return self.held(Fault::PhaseOutOfRange { tau });
        }
        let output_dynamics = OutputDynamics::new(&errors, dynamics);
        observer.enter(Part::Clfs);

        let conditions = match self.clfs.conditions(&errors) {
            Ok(c) => c,
            Err(e) => return self.held(Fault::Clf(e)),
        };
        observer.enter(Part::Cbfs);

        let signals = self
            .barriers
            .signals(&self.model, &self.outputs, &p.gait, k, &errors);
        // CBF2 and CBF3 from the stance sole's level (feature `landing-approach`).
        #[cfg(feature = "landing-approach")]
        let signals = if self.approach.sole_level && !after_impact {
            let sole = self.stance_sole(&state.q);
            let before = self.soles.update(step.step, sole);
            let lower = approach::lower_level(before, sole, self.approach.ledge);
            approach::from_stance_sole(signals, sole, lower)
        } else {
            signals
        };
        let p = &self.parameters;
        let with_barriers = p.mode == ControlMode::ClfCbfQp;
        let mut rows: [Option<BarrierRow>; 5] = [None; 5];
        let mut readings = [BarrierReading {
            margin: 0.0,
            value: None,
            enforced: false,
            binding: false,
        }; 5];
        for ((barrier, signal), (row, reading)) in Barrier::ALL
            .iter()
            .zip(&signals)
            .zip(rows.iter_mut().zip(readings.iter_mut()))
        {
            reading.margin = signal.margin;
            if let Ok(built) = self.barriers.row(*barrier, signal, dynamics) {
                reading.value = Some(built.value);
                if with_barriers {
                    *row = Some(built);
                    reading.enforced = true;
                }
            }
        }
        observer.enter(Part::QpAssembly);

        // The post-impact contact the stale-torque rows hold, when this tick has them (never
        // on a tick that already plans for the state after a predicted impact).
        #[cfg(feature = "stale-rows")]
        let stale_contact = match self.stale_after {
            Some(after) if !after_impact => stale::PostImpactContact::new(&self.model, &after).ok(),
            _ => None,
        };
        // And the landing's impulse under the tick's accelerations, when its rows are asked.
        #[cfg(feature = "stale-rows")]
        let stale_landing = match stale_contact {
            Some(_) if self.stale.impact_friction > 0.0 => {
                let sole = self.model.swing_height(k);
                let height = sole.value - self.stance_sole(&state.q);
                let rate = sole.rate(&state.qd);
                let time = if rate < 0.0 {
                    (-height / rate).clamp(0.0, self.stale.horizon)
                } else {
                    0.0
                };
                stale::LandingImpulse::new(&self.model, k, &self.dynamics, time).ok()
            }
            _ => None,
        };
        let problem = &mut self.problem;
        assemble::cost(problem, &output_dynamics, &p.clf.relaxation_weight);
        assemble::contact_equalities(problem, dynamics);
        assemble::clf_rows(problem, &conditions, &output_dynamics);
        assemble::torque_rows(problem, p.torque_limit);
        // The told reachable interval replaces the bound, in the planned state's labelling.
        #[cfg(feature = "motor-lag")]
        if let Some(interval) = self.torque_interval.take() {
            let interval = if after_impact {
                interval.relabelled()
            } else {
                interval
            };
            torque_interval::rows(problem, &interval);
            torque_interval::change_cost(problem, &interval, self.lag_change_weight);
        }
        assemble::contact_rows(problem, &p.contact, &self.model.parameters().foot);
        assemble::barrier_rows(problem, &rows);
        #[cfg(feature = "stale-rows")]
        stale::rows(
            problem,
            stale_contact.as_ref(),
            stale_landing.as_ref(),
            &p.contact,
            &self.stale,
            &self.model.parameters().foot,
        );
        observer.enter(Part::QpSolve);

        let warm_start = self.warm.then_some(&self.warm_start);
        let mut solution = layout::solve(&mut self.solver, &self.problem, warm_start);
        observer.qp_solved(&self.problem, &solution);
        let mut iterations = solution.iterations;
        let mut status = TickStatus::Solved;
        // The stale-torque rows are a prediction: a QP they make unsolvable is solved again
        // without them, barriers and bounds kept, before the fallback of the fault table.
        #[cfg(feature = "stale-rows")]
        let stale_dropped = stale_contact.is_some() && !solution.status.is_solved();
        #[cfg(feature = "stale-rows")]
        if stale_dropped {
            stale::rows(
                &mut self.problem,
                None,
                None,
                &self.parameters.contact,
                &self.stale,
                &self.model.parameters().foot,
            );
            solution = layout::solve(&mut self.solver, &self.problem, None);
            observer.qp_solved(&self.problem, &solution);
            iterations = iterations.saturating_add(solution.iterations);
        }
        // A solve stopped by the iteration cap leaves a dual-feasible active set on the way
        // to the optimum: the next tick starts from it, so a long solve is spread over ticks.
        let mut capped = None;
        if !solution.status.is_solved() {
            // The contact constraints are physics; the barriers and torque bounds are what
            // give way (see the module's fault table).
            let cause = solution.status;
            if cause == Status::MaxIterations {
                capped = Some(solution.active_set);
            }
            assemble::torque_rows(&mut self.problem, None);
            assemble::barrier_rows(&mut self.problem, &[None; 5]);
            for reading in &mut readings {
                reading.enforced = false;
            }
            solution = layout::solve(&mut self.solver, &self.problem, None);
            observer.qp_solved(&self.problem, &solution);
            iterations = iterations.saturating_add(solution.iterations);
            status = TickStatus::SolvedWithoutBarriers(cause);
        }
        observer.enter(Part::Finish);
        if !solution.status.is_solved() {
            match capped {
                Some(set) => {
                    self.warm_start = set;
                    self.warm = true;
                }
                None => self.warm = false,
            }
            let mut report = self.held(Fault::Qp(solution.status));
            report.qp_iterations = iterations;
            return report;
        }
        self.warm_start = capped.unwrap_or(solution.active_set);
        self.warm = true;
        for (reading, row) in readings.iter_mut().zip(layout::row::CBF) {
            reading.binding = reading.enforced && solution.active_set.contains(row);
        }

        let x = &solution.x;
        let torques = Torques::from_fn(|j, _| x.get(j).copied().unwrap_or(0.0));
        if !torques.iter().all(|u| u.is_finite()) {
            return self.held(Fault::Qp(solution.status));
        }
        #[cfg(feature = "stale-rows")]
        let stale = stale_contact.map(|contact| {
            let binding = !stale_dropped
                && layout::row::STALE
                    .clone()
                    .any(|r| solution.active_set.contains(r));
            let c = &mut self.stale_counters;
            c.ticks += 1;
            c.binding += u64::from(binding);
            c.dropped += u64::from(stale_dropped);
            let f = contact.wrench(&torques);
            let inputs = dynamics::InputRow::from_fn(|i, _| x.get(i).copied().unwrap_or(0.0));
            StaleReading {
                wrench: [f.x, f.y, f.z],
                landing: stale_landing.map(|l| {
                    let impulse = l.impulse(&inputs);
                    [impulse.x, impulse.y, impulse.z]
                }),
                binding,
                dropped: stale_dropped,
            }
        });
        let pick = |i: usize| x.get(i).copied().unwrap_or(f64::NAN);
        let [f0, f1, f2] = [
            layout::variable::FORCE_X,
            layout::variable::FORCE_Z,
            layout::variable::MOMENT,
        ]
        .map(pick);
        let wrench = [f0, f1, f2];
        // A wrench the ground cannot give keeps the whole report (what the QP asked for is
        // the diagnosis) but holds the last torques.
        let (torques, status) = match WrenchViolation::check(
            wrench,
            &self.parameters.contact,
            &self.model.parameters().foot,
        ) {
            Ok(()) if after_impact => (relabel_torques(&torques), status),
            Ok(()) => (torques, status),
            Err(violation) => (
                self.last_torques,
                TickStatus::Held(Fault::Wrench(violation)),
            ),
        };
        let relaxation_start = layout::variable::RELAXATIONS.start;
        let relaxations = [0, 1, 2].map(|i| pick(relaxation_start + i));
        // q̈ is affine in ū = (u, F) (dynamics.rs): once, for the returned torques.
        let inputs = dynamics::InputRow::from_fn(|i, _| pick(i));
        let qdd = dynamics.gain.fixed_rows::<JOINTS>(index::JOINT_START) * inputs
            + dynamics.drift.fixed_rows::<JOINTS>(index::JOINT_START);
        // The nominal model's prediction (what the estimator measures d̂ against).
        #[cfg(feature = "model-error")]
        let qdd = self.model_error.nominal(&qdd);
        let predicted_accelerations = match status {
            TickStatus::Held(_) => None,
            _ if after_impact => Some(relabel_torques(&qdd)),
            _ => Some(qdd),
        };
        TickReport {
            torques,
            status,
            wrench: Some(wrench),
            relaxations: Some(relaxations),
            clf_values: conditions.values(),
            barriers: readings,
            tau: errors.time.tau,
            outputs: errors.actual,
            desired: errors.desired.value,
            qp_status: solution.status,
            qp_iterations: iterations,
            predicted_accelerations,
            #[cfg(feature = "stale-rows")]
            stale,
            #[cfg(feature = "model-error")]
            model_error: match status {
                TickStatus::Held(_) => Torques::zeros(),
                _ if after_impact => Torques::zeros(),
                _ => *self.model_error.applied(),
            },
        }
    }
}

impl TorqueController for WalkingController {
    fn torques(&mut self, _t: f64, state: &BipedState, step: &StepContext) -> Torques {
        self.update(state, step).torques
    }
}

const _: () = assert!(OUTPUTS == RELATIVE_DEGREE_TWO + 1);
