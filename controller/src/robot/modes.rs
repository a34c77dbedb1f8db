//! The robot loop's modes beyond walking — settling, standing and gait initiation, all with
//! both feet down — and the commands that move it between them.
//!
//! Owns [`RobotCommand`] (what the operator asks for: walk or stand), [`CommandError`], and
//! with the feature `standing` the double-support half of the loop: `ModeParameters`, the
//! standing controller inside the loop, and the transitions below. Does not own the
//! standing QP (`crate::standing`), the plans it tracks (`standing::Settle`,
//! `standing::Initiation`), nor the walk ([`super`]).
//!
//! # Modes
//!
//! | from | event | to |
//! |---|---|---|
//! | Starting | a valid frame, commanded to walk | Walking (on the gait, mid-stride: the loop switched on into a walking robot) |
//! | Starting | a valid frame, commanded to stand | Settling (the front foot the stance, the rates at rest) |
//! | Settling | the settle's trajectory ended | Standing |
//! | Standing | commanded to walk | Initiating |
//! | Initiating | commanded to stand | Settling (from where it is, the rear foot pressed again) |
//! | Initiating | the plan's handover | Walking (step 0 latched there) |
//! | Walking | commanded to stand: the next touchdown | Settling (from the landing) |
//! | any of these | a fall, a sustained hold, the watchdog | SafeDamping, MotorsOff (the supervisor's) |
//!
//! In the double-support modes the state is built as in a walk (the stance foot flat at the
//! odometry's ankle, the joints from the encoders, the rates estimated), the stance foot the
//! front one; the other foot is the standing QP's held foot. Every tick runs the standing
//! QP, and its status is the tick's (`RobotStatus::Standing`); a held standing tick
//! counts toward the supervisor's sustained hold as a walking one does.

use core::fmt;

/// What the loop is asked to do.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum RobotCommand {
    /// Walk: from the first frame, on the gait (the loop's only mode without the standing
    /// controller); from standing, by gait initiation.
    #[default]
    Walk,
    /// Stand: from the first frame, settle into the balanced posture on the feet as they
    /// are; walking, stop at the next landing and settle there; initiating, settle back.
    Stand,
}

impl RobotCommand {
    /// A stable name, for logs and tables.
    #[must_use]
    pub const fn name(&self) -> &'static str {
        match self {
            Self::Walk => "walk",
            Self::Stand => "stand",
        }
    }
}

/// Why a command was refused.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CommandError {
    /// The loop has no standing controller: built without the feature `standing`, or its
    /// double-support modes not set up (`RobotLoop::set_up_modes`).
    NoStandingController,
}

impl fmt::Display for CommandError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NoStandingController => f.write_str(
                "this loop has no standing controller (built without `standing`, or its modes not set up)",
            ),
        }
    }
}

#[cfg(feature = "standing")]
pub use double_support::ModeParameters;
#[cfg(feature = "standing")]
pub(crate) use double_support::Modes;

#[cfg(feature = "standing")]
mod double_support {
    use super::RobotCommand;
    use crate::biped::{BipedModel, BipedState, Kinematics, index};
    use crate::robot::ControllerReport;
    use crate::robot::contact::Touchdown;
    use crate::robot::motors::{Leg, MOTORS, to_joints, to_motors};
    use crate::robot::sensors::Reading;
    use crate::robot::supervisor::{Posture, SupervisorState};
    use crate::robot::{RobotLoop, RobotOutput, RobotStatus};
    use crate::standing::{
        GaitStart, Initiation, InitiationSettings, PostureError, Settle, SolvedStandingClf,
        StandingCore, StandingFault, StandingParameters, StandingReport, StandingStatus,
    };
    use crate::walking::{Gait, TickWorkspace};
    use crate::{ParameterError, SetupError};

    /// The double-support modes' parameters.
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct ModeParameters {
        /// The standing controller (its posture the one stood in: the hip height and torso
        /// angle every settle goes to).
        pub standing: StandingParameters,
        /// Gait initiation's timing and handover.
        pub initiation: InitiationSettings,
        /// A settle's trajectory to the balanced posture, s (the shortest).
        pub settling_time: f64,
        /// The largest mean deceleration of the hip a settle plans, m/s²: a settle lasts at
        /// least the hip's rate over it (`standing::Settle::new`).
        pub settling_deceleration: f64,
    }

    impl ModeParameters {
        /// All zero (not valid): the storage of modes not set up.
        pub(crate) const UNSET: Self = Self {
            standing: StandingParameters::UNSET,
            initiation: InitiationSettings {
                ready_time: 0.0,
                initiation_time: 0.0,
                handover_load: None,
                lift_off_load: None,
            },
            settling_time: 0.0,
            settling_deceleration: 0.0,
        };

        /// The host's start and stop (`host-sim start`, `stop`, `day`): the standing
        /// controller of [`StandingParameters::for_gait`] with μ_k 0.7 (the start's and the
        /// stop's searches, `docs/start/search.txt`, `docs/stop/friction_search.txt`), the
        /// ready posture in 0.5 s, the initiation in 0.7 s handing over at 10 N
        /// (`docs/start/handover-mujoco.txt`), and 0.5 s to settle
        /// (`docs/stop/settling_search.txt`), longer from a hip faster than 0.5 m/s² × 0.5 s
        /// (`docs/stop/speeds_search.txt`).
        // Out of line, as the set-up's steps below: each step's temporaries take the boot's
        // stack in turn, not all at once.
        #[inline(never)]
        pub fn for_gait(model: &BipedModel, gait: &Gait) -> Result<Self, PostureError> {
            let mut standing = StandingParameters::for_gait(model, gait)?;
            standing.contact.friction = 0.7;
            Ok(Self {
                standing,
                initiation: InitiationSettings {
                    ready_time: 0.5,
                    initiation_time: 0.7,
                    handover_load: Some(10.0),
                    lift_off_load: None,
                },
                settling_time: 0.5,
                settling_deceleration: 0.5,
            })
        }

        /// Checks every value's range for `model`; the error names the field.
        pub fn validate(&self, model: &BipedModel) -> Result<(), ParameterError> {
            self.standing.validate(model)?;
            self.initiation.validate()?;
            ParameterError::require_positive("settling_time", self.settling_time)?;
            ParameterError::require_positive("settling_deceleration", self.settling_deceleration)
        }
    }

    /// The standing controller in the loop and where its plans are.
    ///
    /// Every byte of [`Modes::UNSET`] is zero, so the loop's `static` stays in `.bss`: a flag
    /// says whether the modes are set up, and the trajectory's tag is explicit, where an
    /// `Option` would encode its `None` in a niche (a `bool`'s spare values) with non-zero
    /// bytes, and put the whole static, 40 KB, in `.data` (its initial image in flash;
    /// `.ci/firmware` checks the standing image for it too).
    #[derive(Clone, Debug)]
    pub(crate) struct Modes {
        controller: StandingCore,
        parameters: ModeParameters,
        start: GaitStart,
        /// The settle's trajectory or the initiation's plan being carried out.
        trajectory: Trajectory,
        /// A settle was asked for on the last tick (which held the posture as measured):
        /// this tick plans its trajectory.
        settle_next: bool,
        /// Whether [`Modes::new`] built these (the loop has double-support modes).
        set_up: bool,
    }

    /// What the modes carry out: a settle (settling and standing: the trajectory from the
    /// mode's start, once the first settle has set it) or a plan (initiating), never both —
    /// a plan starts from a settle's target, a settle replaces a plan — so they share one
    /// storage (312 B of the loop's static).
    #[derive(Clone, Debug)]
    #[repr(u8)]
    enum Trajectory {
        /// Neither yet (or a settle asked for, planned on the next tick).
        None = 0,
        Settle(Settle) = 1,
        Plan(Initiation) = 2,
    }

    impl Modes {
        /// No modes: all zero.
        pub(crate) const UNSET: Self = Self {
            controller: StandingCore::UNSET,
            parameters: ModeParameters::UNSET,
            start: GaitStart::UNSET,
            trajectory: Trajectory::None,
            settle_next: false,
            set_up: false,
        };

        /// The modes, if set up.
        pub(crate) fn active(&self) -> Option<&Self> {
            if self.set_up { Some(self) } else { None }
        }

        /// The modes, if set up, to change.
        pub(crate) fn active_mut(&mut self) -> Option<&mut Self> {
            if self.set_up { Some(self) } else { None }
        }

        /// Sets the modes up in place (the loop's static: built and moved in, they were a
        /// 16 KB frame on the boot's stack). Everything that can fail is checked before
        /// anything is written, so on an error the modes are as they were.
        pub(crate) fn set_up(
            &mut self,
            model: &BipedModel,
            gait: &Gait,
            parameters: &ModeParameters,
            solved: Option<&SolvedStandingClf>,
        ) -> Result<(), SetupError> {
            parameters.validate(model)?;
            let start = GaitStart::new(model, gait).map_err(SetupError::InitialCondition)?;
            self.controller
                .set_up(model, &parameters.standing, solved)?;
            self.parameters = *parameters;
            self.start = start;
            self.trajectory = Trajectory::None;
            self.settle_next = false;
            self.set_up = true;
            Ok(())
        }

        /// The standing controller (its last QP, for a host's cross-check).
        pub(crate) fn controller(&self) -> &StandingCore {
            &self.controller
        }

        /// A settle from here (the rear foot pressed again): this tick holds the posture as
        /// measured, and the next plans the trajectory from its state (a stopping landing's
        /// tick holds the impact map and the first standing QP, with no room for more).
        fn settle_from(&mut self) {
            self.trajectory = Trajectory::None;
            self.settle_next = true;
            self.controller.hold_as_measured();
            // Only a negative limit is refused, and `None` is none.
            let _ = self.controller.set_held_foot_limit(None);
        }
    }

    impl RobotLoop {
        /// Gives the loop its double-support modes (stand, start, stop) with `parameters`,
        /// the gait initiation entering the walking controller's gait. Until this is called
        /// [`RobotLoop::command`] refuses [`RobotCommand::Stand`].
        pub fn set_up_modes(&mut self, parameters: &ModeParameters) -> Result<(), SetupError> {
            self.set_up_modes_with(parameters, None)
        }

        /// [`RobotLoop::set_up_modes`] with the standing CLF's CARE already solved
        /// ([`SolvedStandingClf::solve`] for these parameters): the same modes bit for bit,
        /// without the CARE solver in the image (how a firmware with the standing controller
        /// sets them up at boot).
        pub fn set_up_modes_solved(
            &mut self,
            parameters: &ModeParameters,
            solved: &SolvedStandingClf,
        ) -> Result<(), SetupError> {
            self.set_up_modes_with(parameters, Some(solved))
        }

        fn set_up_modes_with(
            &mut self,
            parameters: &ModeParameters,
            solved: Option<&SolvedStandingClf>,
        ) -> Result<(), SetupError> {
            let walking = self.controller.parameters();
            // The standing QP is solved by the walking controller's solver.
            ParameterError::require(
                "standing.qp",
                f64::from(parameters.standing.qp.max_iterations),
                parameters.standing.qp == walking.qp,
                "the walking controller's qp settings (the loop's one solver serves both)",
            )?;
            let model = self.controller.model();
            self.modes.set_up(model, &walking.gait, parameters, solved)
        }

        /// The standing controller, once the modes are set up (its QP is the walking
        /// controller's storage: [`RobotLoop::controller`]'s `last_problem` after a standing
        /// tick).
        #[must_use]
        pub fn standing_controller(&self) -> Option<&StandingCore> {
            self.modes.active().map(Modes::controller)
        }

        /// A first frame commanded to stand: the front foot the stance, step 0, the
        /// odometry at the origin, the rates at rest, settling.
        pub(in crate::robot) fn begin_standing(&mut self, r: &Reading) -> RobotOutput {
            self.begin_standing_state(r);
            self.double_support(r, self.period)
        }

        /// [`Self::begin_standing`]'s state. Out of line: its kinematics take the stack
        /// before the standing tick, not under it.
        #[inline(never)]
        fn begin_standing_state(&mut self, r: &Reading) {
            self.supervisor.enter(SupervisorState::Settling);
            self.estimator.reset();
            self.estimator.start(&r.angles, &[0.0; MOTORS]);
            self.rates = [0.0; MOTORS];
            self.started_on_gait = false;
            let ankle_height = self.controller.model().parameters().foot.ankle_height;
            self.ankle = [0.0, ankle_height];
            #[cfg(feature = "told-delay")]
            {
                self.foot_pitch = 0.0;
                self.forget_delayed();
            }
            self.step = 0;
            self.landed = false;
            self.has_prediction = false;
            // The stance foot is the front one: the other is behind it in this labelling.
            self.stance = Leg::Left;
            let q = self.configuration(&r.angles);
            let held = self.controller.model().swing_foot(&Kinematics::at_rest(&q));
            if held.pose.x > q[index::PX] {
                self.stance = Leg::Right;
            }
            self.contact.restart(&r.contact);
            if let Some(modes) = self.modes.active_mut() {
                modes.settle_from();
            }
        }

        /// A walking touchdown while commanded to stand: the landing holds both feet, this
        /// tick holds the posture the touchdown left (`self.state`) as measured, and the
        /// settle starts from the next tick's state.
        pub(in crate::robot) fn stop_at_landing(
            &mut self,
            r: &Reading,
            touchdown: Option<Touchdown>,
        ) -> RobotOutput {
            self.supervisor.enter(SupervisorState::Settling);
            if let Some(modes) = self.modes.active_mut() {
                modes.settle_from();
            }
            self.contact.restart(&r.contact);
            self.double_support_tick(r, touchdown)
        }

        /// A double-support tick on a valid reading: the rates, the state, then the mode's
        /// standing tick.
        pub(in crate::robot) fn double_support(
            &mut self,
            r: &Reading,
            elapsed: f64,
        ) -> RobotOutput {
            self.rates = self.rates_from(r, elapsed, true);
            self.state = BipedState {
                q: self.configuration(&self.angles_for(r)),
                qd: self.velocity(&self.rates),
            };
            self.contact.restart(&r.contact);
            self.double_support_tick(r, None)
        }

        /// The mode's transition and its standing QP on `self.state`, then the fall checks,
        /// the limits and the diagnostics (with the `touchdown` this tick saw, if any).
        fn double_support_tick(
            &mut self,
            r: &Reading,
            touchdown: Option<Touchdown>,
        ) -> RobotOutput {
            let now = self.time();
            let state = self.state;
            let command = self.command;
            let mode = self.supervisor.state();
            let Some(modes) = self.modes.active_mut() else {
                return self.damp(None);
            };
            // The standing QP is solved in the walking controller's storage: one solver and
            // one problem in the image for both.
            let qp = self.controller.lend();
            let mut handed_over = false;
            // Every arm's report is a call's: one report in this frame, on the stack under
            // the standing QP's tick.
            let report: StandingReport = match mode {
                SupervisorState::Initiating if command == RobotCommand::Stand => {
                    modes.settle_from();
                    self.supervisor.enter(SupervisorState::Settling);
                    settle_tick(modes, qp, now, &state)
                }
                SupervisorState::Initiating => {
                    initiating_tick(modes, qp, now, &state, &mut handed_over)
                }
                SupervisorState::Standing if command == RobotCommand::Walk => {
                    if begin_plan(modes, now) {
                        self.supervisor.enter(SupervisorState::Initiating);
                        initiating_tick(modes, qp, now, &state, &mut handed_over)
                    } else {
                        settle_tick(modes, qp, now, &state)
                    }
                }
                _ => settle_tick(modes, qp, now, &state),
            };
            let ended =
                matches!(&modes.trajectory, Trajectory::Settle(settle) if settle.ended(now));
            if mode == SupervisorState::Settling && ended {
                self.supervisor.enter(SupervisorState::Standing);
            }
            let mut output = self.after_standing(r, &report, handed_over);
            output.diagnostics.touchdown = touchdown;
            output
        }

        /// The standing tick after its QP: the fall checks, the limits, the prediction, the
        /// handover to the walk, the diagnostics. Out of line: its diagnostics take the stack
        /// after the QP's tick has returned, not beside it.
        #[inline(never)]
        fn after_standing(
            &mut self,
            r: &Reading,
            report: &StandingReport,
            handed_over: bool,
        ) -> RobotOutput {
            let [sa, sk, sh, ..] = to_joints(&r.angles, self.stance);
            let chain = sa + sk + sh;
            let (pitch, roll) = match r.imu {
                Some(imu) => (imu.pitch, Some(imu.pitch - chain)),
                None => (chain, None),
            };
            let hip_height = {
                let p = self.controller.model().parameters();
                p.foot.ankle_height
                    + p.calf.length * libm::cos(sa)
                    + p.thigh.length * libm::cos(sa + sk)
            };
            let posture = Posture {
                pitch,
                hip_height,
                roll,
            };
            let solved = !matches!(report.status, StandingStatus::Held(_));
            if self.supervisor.check_solved(&posture, solved).is_some() {
                return self.damp(None);
            }
            let wanted = if solved {
                let joints: [f64; 6] = report.torques.into();
                to_motors(&joints, self.stance)
            } else {
                self.last_output
            };
            let (torques, limits) = self.limit(&wanted);
            match report.predicted_accelerations {
                Some(a) if solved && !limits.any() => {
                    let mut joints = [0.0; 6];
                    for (slot, value) in joints.iter_mut().zip(a.iter().skip(index::JOINT_START)) {
                        *slot = *value;
                    }
                    self.prediction = to_motors(&joints, self.stance);
                    self.has_prediction = true;
                }
                _ => self.has_prediction = false,
            }
            if handed_over {
                // The walk's first step starts here: the next tick is a walking one.
                self.supervisor.enter(SupervisorState::Walking);
                self.step = 0;
                self.started_at = self.time();
                self.start_configuration = self.state.q;
                self.has_model = false;
                if let Some(modes) = self.modes.active_mut() {
                    modes.trajectory = Trajectory::None;
                    let _ = modes.controller.set_held_foot_limit(None);
                }
            }
            let mut d = self.diagnostics(None);
            d.controller = ControllerReport::Standing(*report);
            d.torso_pitch = pitch;
            d.stance_foot_roll = roll;
            d.hip_height = hip_height;
            d.limits = limits;
            RobotOutput {
                torques,
                status: RobotStatus::Standing(report.status),
                diagnostics: d,
            }
        }
    }

    /// The settle's target refined a step, its set-point at `now`, and the standing QP on
    /// `x`.
    #[inline(never)]
    fn settle_tick(
        modes: &mut Modes,
        qp: TickWorkspace<'_>,
        now: f64,
        x: &BipedState,
    ) -> StandingReport {
        if modes.settle_next && !modes.controller.holds_as_measured() {
            begin_settle(modes, qp.model, now, x);
            modes.settle_next = false;
        }
        let accepted = match &mut modes.trajectory {
            Trajectory::Settle(settle) => {
                settle.refine(qp.model, now);
                modes
                    .controller
                    .set_reference(&settle.reference(now))
                    .is_ok()
            }
            _ => true,
        };
        let mut report = modes.controller.update(qp, x);
        if !accepted {
            report.status = StandingStatus::Held(StandingFault::NotSetUp);
        }
        report
    }

    /// The settle from `x` at `now`, in the modes' trajectory. Out of line: the settle is
    /// built on its own frame's stack, beside the standing tick's, not under it.
    #[inline(never)]
    fn begin_settle(modes: &mut Modes, model: &BipedModel, now: f64, x: &BipedState) {
        let p = &modes.parameters;
        modes.trajectory = Trajectory::Settle(Settle::new(
            model,
            now,
            x,
            p.standing.posture,
            p.settling_time,
            p.settling_deceleration,
        ));
    }

    /// The initiation's plan from the settle's target (or the standing posture), beginning
    /// at `now`, in the modes' trajectory; false, leaving the trajectory, if the plan is
    /// refused. Out of line, as `begin_settle`.
    #[inline(never)]
    fn begin_plan(modes: &mut Modes, now: f64) -> bool {
        let hold = match &modes.trajectory {
            Trajectory::Settle(settle) => settle.target(),
            _ => modes.parameters.standing.posture,
        };
        match Initiation::new(&modes.start, hold, now, &modes.parameters.initiation) {
            Ok(plan) => {
                modes.trajectory = Trajectory::Plan(plan);
                true
            }
            Err(_) => false,
        }
    }

    /// The plan's tick at `now` on `x`, if a plan is running (else the settle's): the
    /// report (held if its set-point was refused), `handed_over` set if it handed over.
    fn initiating_tick(
        modes: &mut Modes,
        qp: TickWorkspace<'_>,
        now: f64,
        x: &BipedState,
        handed_over: &mut bool,
    ) -> StandingReport {
        match &mut modes.trajectory {
            Trajectory::Plan(plan) => {
                plan_tick(plan, &mut modes.controller, qp, now, x, handed_over)
            }
            _ => settle_tick(modes, qp, now, x),
        }
    }

    /// The running plan's tick. Out of line, as `settle_tick`: the double-support tick's
    /// frame then holds one report, not each arm's.
    #[inline(never)]
    fn plan_tick(
        plan: &mut Initiation,
        controller: &mut StandingCore,
        qp: TickWorkspace<'_>,
        now: f64,
        x: &BipedState,
        handed_over: &mut bool,
    ) -> StandingReport {
        let tick = plan.tick(controller, qp, now, x);
        let mut report = tick.report;
        if !tick.reference_accepted {
            report.status = StandingStatus::Held(StandingFault::NotSetUp);
        }
        *handed_over = tick.handed_over;
        report
    }
}
