//! Gait initiation's double-support half: from standing still in a posture to the walking
//! gait's first configuration, moving at the gait's rates, with the rear foot unloaded.
//!
//! Owns the plan ([`Initiation`]: the ready posture, the trajectories to it and from it to
//! the gait's start, the rear foot's falling load limit, the handover rule) and its tick on
//! a [`StandingCore`]. Does not own the standing QP ([`super`]), what happens after the
//! handover (the walking controller's first step, latched where the handover leaves the
//! robot), nor the counting and cross-checking a host does around each tick.
//!
//! # The plan
//!
//! | from `begin` | set-point | rear foot |
//! |---|---|---|
//! | before `begin` | the posture stood in | pressed (its least normal force) |
//! | `begin` … + `ready_time` | the hip, rest to rest, back to the ready posture: 0.4 v T behind the gait's start (v the gait's hip speed there, T `initiation_time`), where a quintic to the gait's start and speed moves the hip only forward | pressed |
//! | … + `initiation_time` | the three outputs along quintics from the ready posture at rest to the gait's start ([`GaitStart`]) at its rates | load limit falling from its load at the phase's start to `handover_load` (a quintic, rest to rest) |
//! | the end | handover: the walking controller takes over, its first step latched there, and its first torques lift the rear foot | — |
//!
//! `handover_load = None` lets the limit fall to zero and leaves the handover to the plant's
//! lift-off (or to `lift_off_load`): the old rule, kept for the experiments that measured it
//! (`docs/standing.md`).

use super::StandingCore;
use super::posture::{POSTURE_OUTPUTS, Posture, PostureMotion};
use super::report::StandingReport;
use super::trajectory::{MinimumJerk, posture_reference};
use crate::ParameterError;
use crate::biped::{BipedModel, BipedState, Kinematics};
use crate::walking::Gait;
use crate::walking::TickWorkspace;
use crate::walking::initial::{InitialConditionError, initial_condition};

/// The gait's start as the posture outputs see it: their values and rates at the gait's
/// first configuration q₀ (moving at its initial rates, the feet's own motion left out).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GaitStart {
    /// q₀ with its rates.
    pub state: BipedState,
    /// The posture outputs at q₀.
    pub value: [f64; POSTURE_OUTPUTS],
    /// Their rates there.
    pub rate: [f64; POSTURE_OUTPUTS],
}

impl GaitStart {
    /// All zero: a placeholder for storage not yet set up.
    #[cfg(feature = "standing")]
    pub(crate) const UNSET: Self = Self {
        state: BipedState::ZERO,
        value: [0.0; POSTURE_OUTPUTS],
        rate: [0.0; POSTURE_OUTPUTS],
    };

    /// The start of `gait` on `model` (its initial condition, by Newton's method).
    #[inline(never)]
    pub fn new(model: &BipedModel, gait: &Gait) -> Result<Self, InitialConditionError> {
        let q0 = initial_condition(model, gait)?;
        let state = BipedState { q: q0.q, qd: q0.qd };
        Ok(Self {
            state,
            value: PostureMotion::new(model, &Kinematics::at_rest(&q0.q))
                .value
                .into(),
            rate: posture_rates(model, &state),
        })
    }
}

/// The posture rates of a state, the feet's own motion left out (as in double support): the
/// held foot's horizontal rate counts half, as the midpoint of the ankles moves with it.
#[must_use]
pub fn posture_rates(model: &BipedModel, x: &BipedState) -> [f64; POSTURE_OUTPUTS] {
    let k = Kinematics::new(&x.q, &x.qd);
    let motion = PostureMotion::new(model, &k);
    let mut rate = motion.rate(&x.qd);
    let held = model.swing_foot(&k);
    rate.x += 0.5 * (held.jacobian.row(0) * x.qd)[0];
    rate.into()
}

/// How long each phase takes and when the walking controller takes over.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InitiationSettings {
    /// The hip back to the ready posture, rest to rest, s.
    pub ready_time: f64,
    /// The trajectory from the ready posture to the gait's start, and the unloading, s.
    pub initiation_time: f64,
    /// Hand over at the end of the trajectory, the rear foot's load limit having fallen to
    /// this, N (`None`: to zero, the handover the plant's lift-off or `lift_off_load`'s).
    pub handover_load: Option<f64>,
    /// Also hand over once the standing QP's rear-foot load is below this, N.
    pub lift_off_load: Option<f64>,
}

impl InitiationSettings {
    /// Checks every value's range; the error names the field.
    pub fn validate(&self) -> Result<(), ParameterError> {
        ParameterError::require_positive("initiation_time", self.initiation_time)?;
        ParameterError::require_positive("ready_time", self.ready_time)?;
        if let Some(load) = self.handover_load {
            ParameterError::require_non_negative("handover_load", load)?;
        }
        if let Some(load) = self.lift_off_load {
            ParameterError::require_non_negative("lift_off_load", load)?;
        }
        Ok(())
    }
}

/// What one initiation tick did.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InitiationTick {
    /// The standing controller's report.
    pub report: StandingReport,
    /// Whether the controller accepted this tick's set-point (a refused one leaves the last).
    pub reference_accepted: bool,
    /// Whether the walking controller takes over from the next tick.
    pub handed_over: bool,
}

/// One start's plan and where it is ([`super::initiation`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Initiation {
    /// The posture stood in before the ready phase, the ready posture, and the gait's
    /// start's posture values.
    hold: Posture,
    ready: Posture,
    target: [f64; POSTURE_OUTPUTS],
    prepare: MinimumJerk,
    jerk: [MinimumJerk; POSTURE_OUTPUTS],
    /// When the hip starts back to the ready posture, and when the initiation starts, s.
    t_ready: f64,
    t_start: f64,
    initiation_time: f64,
    /// The rear foot's load when the unloading began, and on the last tick, N.
    unloading_from: Option<f64>,
    last_held_load: f64,
    end_load: f64,
    hand_over_at_end: bool,
    lift_off_load: Option<f64>,
}

impl Initiation {
    /// The start from standing still in `hold` to `start`, its ready phase beginning at
    /// `begin` s (on the clock of the ticks' `t`).
    pub fn new(
        start: &GaitStart,
        hold: Posture,
        begin: f64,
        settings: &InitiationSettings,
    ) -> Result<Self, ParameterError> {
        settings.validate()?;
        ParameterError::require_finite("begin", begin)?;
        let t = settings.initiation_time;
        let ready = Posture {
            hip_ahead: start.value[0] - 0.4 * start.rate[0] * t,
            ..hold
        };
        let from = ready.outputs();
        Ok(Self {
            hold,
            ready,
            target: start.value,
            prepare: MinimumJerk::new(hold.hip_ahead, 0.0, ready.hip_ahead, settings.ready_time),
            jerk: core::array::from_fn(|i| {
                MinimumJerk::between(from[i], 0.0, start.value[i], start.rate[i], t)
            }),
            t_ready: begin,
            t_start: begin + settings.ready_time,
            initiation_time: t,
            unloading_from: None,
            last_held_load: f64::NAN,
            end_load: settings.handover_load.unwrap_or(0.0),
            hand_over_at_end: settings.handover_load.is_some(),
            lift_off_load: settings.lift_off_load,
        })
    }

    /// When the initiation (the trajectory to the gait's start) begins, s.
    #[must_use]
    pub fn initiation_start(&self) -> f64 {
        self.t_start
    }

    /// The posture stood in before the ready phase.
    #[must_use]
    pub fn hold(&self) -> Posture {
        self.hold
    }

    /// The ready posture the hip moves back to.
    #[must_use]
    pub fn ready(&self) -> Posture {
        self.ready
    }

    /// The posture outputs' values at the gait's start, where the trajectory ends.
    #[must_use]
    pub fn target(&self) -> [f64; POSTURE_OUTPUTS] {
        self.target
    }

    /// The rear foot's load when the unloading began, N (`None` before it began).
    #[must_use]
    pub fn unloading_from(&self) -> Option<f64> {
        self.unloading_from
    }

    /// The standing QP's rear-foot load on the last tick that reported one, N (NaN before).
    #[must_use]
    pub fn last_held_load(&self) -> f64 {
        self.last_held_load
    }

    /// One tick at `t` in `x` (both feet down, the front foot the coordinates' stance foot)
    /// on `controller`, its QP in `qp`: the set-point and rear-foot limit of the plan at `t`,
    /// then the QP.
    pub fn tick(
        &mut self,
        controller: &mut StandingCore,
        qp: TickWorkspace<'_>,
        t: f64,
        x: &BipedState,
    ) -> InitiationTick {
        let elapsed = t - self.t_start;
        let set = if t < self.t_ready {
            controller.set_posture(self.hold)
        } else if elapsed < 0.0 {
            let [y, v, a] = self.prepare.at(t - self.t_ready);
            controller.set_reference(&super::PostureReference {
                value: Posture {
                    hip_ahead: y,
                    ..self.hold
                },
                rate: [v, 0.0, 0.0],
                acceleration: [a, 0.0, 0.0],
            })
        } else {
            let from_load = *self
                .unloading_from
                .get_or_insert(self.last_held_load.max(0.0));
            let reference = posture_reference(&self.jerk, elapsed);
            let fraction =
                MinimumJerk::new(1.0, 0.0, 0.0, self.initiation_time).at(elapsed)[0].max(0.0);
            let limit = self.end_load + (from_load - self.end_load).max(0.0) * fraction;
            controller
                .set_reference(&reference)
                .and_then(|()| controller.set_held_foot_limit(Some(limit)))
        };
        let report = controller.update(qp, x);
        if let Some(w) = report.held_wrench {
            self.last_held_load = w[1];
        }
        let handed_over = elapsed >= 0.0
            && ((self.hand_over_at_end && elapsed >= self.initiation_time - 0.5e-3)
                || self.lift_off_load.is_some_and(|l| self.last_held_load < l));
        InitiationTick {
            report,
            reference_accepted: set.is_ok(),
            handed_over,
        }
    }
}
