//! The robot-facing loop: everything between the robot's sensors and its motors.
//!
//! Owns the tick a firmware runs at the control rate: a [`SensorFrame`] in (encoder counts,
//! contact loads, optionally measured rates and the torso's pitch, in the motors' fixed
//! labelling); six motor torques, a [`RobotStatus`] and [`RobotDiagnostics`] out. Inside:
//! the frame's checks and angles ([`sensors`]), the joint rates ([`estimator`]), the stance
//! leg, the step count, the step latch q⁺ and the stance foot's odometry (this module, with
//! [`contact`]'s touchdown detection), the [`WalkingController`] on the state so built, and
//! the safety supervisor and torque limits ([`supervisor`]). The motors ↔ coordinates map is
//! [`motors`]'s, every parameter of the loop [`parameters`]'s.
//!
//! Does not own the walking controller's mathematics (the QP, the CLFs and CBFs are
//! [`crate::walking`]'s), the model ([`crate::biped`]), the transport of frames (the
//! firmware's), or the motors' drivers.
//!
//! # One tick
//!
//! [`RobotLoop::tick`] is called once per control period with the frame that arrived, or
//! `None` when none did (a firmware timer calls it every period; a frame-driven server calls
//! it per frame and with `None` on a timeout): frame → checks → angles → estimator → step
//! logic (touchdown, relabelling, q⁺, odometry, the impact map on the rate estimate) →
//! [`BipedState`] and [`StepContext`] → [`WalkingController::update`] → supervisor (fall and
//! hold checks) → torque limits → motor torques. It never panics and never returns a
//! non-finite torque.
//!
//! The state it builds: the stance foot flat (θ_sf = 0) with its ankle at the odometry's
//! (p_x, p_z), which starts at x = 0 with the sole at z = 0 and at each touchdown moves to
//! where the kinematics put the landing ankle (with the feature `told-delay` and
//! `touchdown.carry_pitch`, θ_sf too is the odometry's: the landing foot's pitch, where the
//! model's impact map leaves it); the joints from the encoders, mapped by the
//! stance leg; their rates estimated (or measured), the stance foot's zero.
//!
//! # The supervisor
//!
//! | from | event | to | status |
//! |---|---|---|---|
//! | Starting | no valid frame | Starting | [`RobotStatus::Waiting`] |
//! | Starting | a valid frame: stance leg, q⁺, step 0, estimator started | Walking | [`RobotStatus::Walking`] |
//! | Walking | a fall: \|pitch\| > `pitch_limit`; hip < `min_hip_height` above the stance sole; \|stance foot roll\| > `roll_limit` (IMU) | SafeDamping{cause} | [`RobotStatus::SafeDamping`] |
//! | Walking | `hold_time` of consecutive ticks held or without barriers | SafeDamping{SustainedHold} | [`RobotStatus::SafeDamping`] |
//! | Walking | a frame missing or rejected | Walking | [`RobotStatus::Held`] |
//! | Walking, SafeDamping | `watchdog_time` without a valid frame | MotorsOff{Watchdog} | [`RobotStatus::MotorsOff`] |
//! | SafeDamping | `ramp_time` elapsed | MotorsOff{cause} | [`RobotStatus::MotorsOff`] |
//! | any | [`RobotLoop::reset`] | Starting | — |
//!
//! The torso's pitch is the IMU's when the frame has one, else the joints' with the stance
//! foot flat (φ_tor = θ_sa + θ_sk + θ_sh); the stance foot's roll, θ_sf = pitch − (θ_sa +
//! θ_sk + θ_sh), needs the IMU. The watchdog does not run while starting (the torques are
//! zero there, and a loop may wait for its first frame as long as it takes).
//!
//! # Faults and outputs
//!
//! | fault | status | torques |
//! |---|---|---|
//! | not set up | [`RobotStatus::NotSetUp`] | zero |
//! | no valid frame yet | [`RobotStatus::Waiting`] | zero (rate-limited from the last output) |
//! | — | [`RobotStatus::Walking`]`(`[`TickStatus::Solved`]`)` | the controller's, limited |
//! | the controller's fallback QP | [`RobotStatus::Walking`]`(`[`TickStatus::SolvedWithoutBarriers`]`)` | the controller's, limited |
//! | the controller holds | [`RobotStatus::Walking`]`(`[`TickStatus::Held`]`)` | the loop's last output (the torques the motors have) |
//! | no frame this tick | [`RobotStatus::Held`]`(`[`FrameProblem::Missing`]`)` | the last output |
//! | a frame not finite, a count out of range, rates missing, an old sequence | [`RobotStatus::Held`]`(`[`FrameProblem::Rejected`]`)` | the last output; the next valid frame recovers |
//! | a fall or a sustained hold | [`RobotStatus::SafeDamping`] | −K_d q̇ ramped to zero, limited |
//! | the ramp's end, the watchdog | [`RobotStatus::MotorsOff`] | zero, until [`RobotLoop::reset`] |
//!
//! Saturation (|u| ≤ `max_torque`) and the rate limit (|Δu| ≤ `max_rate` × period) apply to
//! every torque that leaves the loop except the zero of MotorsOff (off is off: it is reached
//! at the ramp's end, where the damping is already zero, or from the watchdog, where there
//! is nothing left to control with); [`RobotDiagnostics::limits`] says which motors they
//! acted on.
//!
//! # Touchdown
//!
//! On the tick a touchdown is detected ([`contact`]: a rising edge of the swing foot's
//! load, the weight leaving the stance foot, or the kinematics when a sensor is unhealthy):
//! the landing's height (the swing sole above the stance sole) is measured; the new stance
//! ankle's odometry is the old one plus the kinematics' offset to the swing ankle; the
//! estimated rates go through the model's impact map
//! ([`crate::biped::BipedModel::impact`] on the estimated pre-impact state, with the last
//! tick's D⁻¹ when it has one: *Cost* below; relabelled: a
//! projection, orthogonal in the kinetic-energy metric, onto the velocities that hold the
//! landing foot still, so a rate estimate that has already seen part of the impact is
//! projected, not jumped twice); the legs are relabelled; q⁺ is the relabelled
//! configuration at detection; the step count rises. The same tick then runs the
//! controller for the new stance: the new stance's torques start at the first sample that
//! detects it. Between the impact and that sample (a contact sees it up to a period late)
//! the motors keep the old stance's torques.
//!
//! # Cost
//!
//! Measured with callgrind on the host (x86-64, the firmware's `opt-level = 2` and fat
//! LTO) over 4000 ticks of the closed-loop walk: an ordinary tick adds about 3,200
//! instructions to the walking controller's 61,000 (the kinematics snapshot, seven sines
//! and cosines, is a quarter of it; the rate estimate 180; the swing foot's pose and rate,
//! the hip, the phase, the contact logic, the supervisor, the limits and the diagnostics
//! the rest); a touchdown adds the impact map, 10,600 (a 9×9 mass matrix and its Cholesky
//! factor, a 9×3 solve, a 3×3 Cholesky), once per step. Scaled by the controller's own
//! ratio of Cortex-M7 to host instructions (82,000 / 61,000), about 4,300 and 14,000 on
//! the target. The impact map cannot reuse the same tick's mass matrix (the tick's is the
//! new stance's, in the other labelling), but it reuses the previous tick's: on a contact
//! edge (sampled at the impact) when the previous tick ran the walking controller on the
//! old stance, its D⁻¹
//! ([`WalkingController::modelled_inverse_inertia`]) is that of a configuration one
//! period's motion from the one at detection, and the impact is one 9×9 by 9×3 product and
//! the 3×3 impulse ([`crate::biped::BipedModel::impact_with_inverse_inertia`]): on the
//! Cortex-M7, along the 20-step HIL walk, the loop's part of a touchdown sample went from
//! 18,000 instructions to 8,600 (an ordinary tick's: 4,280), and the walk stays within its
//! physical checks. Otherwise (a kinematic or weight-transfer detection, which may come
//! after the impact; the first walking tick; after a held or damped tick or a predicted
//! impact) the full impact map runs. (Reused on the kinematic detections too, the walk
//! with the left foot's sensors dead slipped at step 18; limited so, it walks 20 of 20.)

pub mod contact;
pub mod estimator;
#[cfg(feature = "motor-lag")]
pub mod lag;
pub mod modes;
pub mod motors;
pub mod output;
pub mod parameters;
pub mod sensors;
pub mod supervisor;
mod walking_tick;

use nalgebra::ArrayStorage;

use crate::SetupError;
use crate::biped::{
    BipedParameters, BipedState, Coordinates, DOF, Impact, JOINTS, Kinematics, StepContext, index,
};
use crate::walking::tracking::StateTime;
use crate::walking::{
    Part, SolvedClfs, TickObserver, TickReport, TickStatus, WalkingController, WalkingParameters,
};

pub use contact::{
    ContactMonitor, FootReading, SensorHealth, SwingFoot, Touchdown, TouchdownParameters,
    TouchdownSource,
};
pub use estimator::{EstimatorKind, EstimatorParameters, FilterGains, ModelGains, RateEstimator};
#[cfg(feature = "standing")]
pub use modes::ModeParameters;
pub use modes::{CommandError, RobotCommand};
pub use motors::{Leg, LegJoint, MOTORS, Motor, MotorTorques, to_joints, to_motors};
pub use output::{ControllerReport, FrameProblem, RobotDiagnostics, RobotOutput, RobotStatus};
pub use parameters::{RobotParameters, StartRates};
pub use sensors::{
    ContactSensing, Direction, FootContact, FrameError, FrameField, Imu, RateSource, Reading,
    SensorConfig, SensorFrame,
};
pub use supervisor::{
    LimitActivity, Posture, SafetyCause, Supervisor, SupervisorParameters, SupervisorState,
    TorqueLimits,
};

#[cfg(feature = "told-delay")]
/// The longest told actuation delay, in frames, for which the rate estimator predicts with
/// the torques in force over the coming period (the ones computed that many frames before;
/// feature `told-delay`); beyond it a delayed loop's estimator runs on its α–β gains.
pub const MAX_DELAYED_PREDICTIONS: usize = 2;

const ZERO_COORDINATES: Coordinates =
    Coordinates::from_array_storage(ArrayStorage([[0.0; DOF]; 1]));

/// The robot loop: the walking controller and everything around it that a robot needs.
///
/// Built like [`WalkingController`]: [`RobotLoop::new`] returns one by value (about 20 KiB);
/// [`RobotLoop::UNSET`] (all zero, so a `static` of it lies in `.bss`) and
/// [`RobotLoop::set_up`] build it where it lies.
#[derive(Clone, Debug)]
pub struct RobotLoop {
    controller: WalkingController,
    parameters: RobotParameters,
    period: f64,
    estimator: RateEstimator,
    contact: ContactMonitor,
    supervisor: Supervisor,
    stance: Leg,
    step: u32,
    start_configuration: Coordinates,
    started_at: f64,
    ankle: [f64; 2],
    /// θ_sf: the landing foot's pitch with `touchdown.carry_pitch`, else 0.
    #[cfg(feature = "told-delay")]
    foot_pitch: f64,
    landing_height: f64,
    landed: bool,
    ticks: u64,
    last_sequence: u32,
    last_time: f64,
    has_sequence: bool,
    angles: MotorTorques,
    rates: MotorTorques,
    last_output: MotorTorques,
    prediction: MotorTorques,
    has_prediction: bool,
    /// With a told actuation delay of d frames (at most [`MAX_DELAYED_PREDICTIONS`]), the
    /// predictions of the last frames' torques, the newest last: the torques in force over
    /// the coming period are the ones computed d frames ago, and so is their prediction.
    #[cfg(feature = "told-delay")]
    delayed: [Option<MotorTorques>; MAX_DELAYED_PREDICTIONS],
    state: BipedState,
    /// The rate estimate started on the gait at this frame (not yet updated by it).
    started_on_gait: bool,
    /// The tick (`ticks`) that last ran the walking controller, if any since the restart:
    /// a touchdown on the next tick reuses that tick's D⁻¹ for the impact map.
    modelled_at: u64,
    has_model: bool,
    ready: bool,
    /// What the operator asks for.
    command: RobotCommand,
    /// The double-support modes, once set up.
    #[cfg(feature = "standing")]
    modes: modes::Modes,
    /// The motors' lag as the loop is told it, and its estimate of their torques
    /// ([`RobotLoop::set_motor_time_constant`]).
    #[cfg(feature = "motor-lag")]
    lag: Option<lag::MotorLagModel>,
}

impl RobotLoop {
    /// Not set up: every field zero, every tick [`RobotStatus::NotSetUp`] with zero
    /// torques. All of its bytes are zero (every enum in it at a variant whose discriminant
    /// and fields are zero), so a `static` initialised with it lies in `.bss`, and
    /// [`RobotLoop::set_up`] then builds the loop in place.
    pub const UNSET: Self = Self {
        controller: WalkingController::UNSET,
        parameters: RobotParameters::UNSET,
        period: 0.0,
        estimator: RateEstimator::UNSET,
        contact: ContactMonitor::UNSET,
        supervisor: Supervisor::UNSET,
        stance: Leg::Left,
        step: 0,
        start_configuration: ZERO_COORDINATES,
        started_at: 0.0,
        ankle: [0.0; 2],
        #[cfg(feature = "told-delay")]
        foot_pitch: 0.0,
        landing_height: 0.0,
        landed: false,
        ticks: 0,
        modelled_at: 0,
        has_model: false,
        last_sequence: 0,
        last_time: 0.0,
        has_sequence: false,
        angles: [0.0; MOTORS],
        rates: [0.0; MOTORS],
        last_output: [0.0; MOTORS],
        prediction: [0.0; MOTORS],
        has_prediction: false,
        #[cfg(feature = "told-delay")]
        delayed: [None; MAX_DELAYED_PREDICTIONS],
        state: BipedState {
            q: ZERO_COORDINATES,
            qd: ZERO_COORDINATES,
        },
        started_on_gait: false,
        ready: false,
        command: RobotCommand::Walk,
        #[cfg(feature = "standing")]
        modes: modes::Modes::UNSET,
        #[cfg(feature = "motor-lag")]
        lag: None,
    };

    /// The loop for the model `model`, the walking controller's `walking` and the robot's
    /// `robot` parameters, by value.
    pub fn new(
        model: &BipedParameters,
        walking: &WalkingParameters,
        robot: &RobotParameters,
    ) -> Result<Self, SetupError> {
        let mut robot_loop = Self::UNSET;
        robot_loop.set_up(model, walking, robot)?;
        Ok(robot_loop)
    }

    /// Builds the loop where `self` lies (the walking controller in place, see
    /// [`WalkingController::set_up`]), starting: the first valid frame starts the walk. On
    /// an error `self` is left not set up.
    pub fn set_up(
        &mut self,
        model: &BipedParameters,
        walking: &WalkingParameters,
        robot: &RobotParameters,
    ) -> Result<(), SetupError> {
        self.set_up_with(robot, |controller| controller.set_up(model, walking))
    }

    /// [`RobotLoop::set_up`] with the walking controller's CAREs solved ahead of time
    /// ([`WalkingController::set_up_solved`]): how the firmware, whose build solved them,
    /// fills its static at boot.
    pub fn set_up_solved(
        &mut self,
        model: &BipedParameters,
        walking: &WalkingParameters,
        robot: &RobotParameters,
        solved: &SolvedClfs,
    ) -> Result<(), SetupError> {
        self.set_up_with(robot, |controller| {
            controller.set_up_solved(model, walking, solved)
        })
    }

    fn set_up_with(
        &mut self,
        robot: &RobotParameters,
        set_up_controller: impl FnOnce(&mut WalkingController) -> Result<(), SetupError>,
    ) -> Result<(), SetupError> {
        self.ready = false;
        robot.validate()?;
        let period = 1.0 / robot.rate;
        self.estimator = RateEstimator::new(&robot.estimator, &robot.sensors, period)?;
        self.contact = ContactMonitor::new(&robot.touchdown, robot.sensors.contact, robot.rate)?;
        self.supervisor = Supervisor::new(&robot.supervisor, robot.rate)?;
        set_up_controller(&mut self.controller)?;
        self.parameters = *robot;
        self.period = period;
        self.ticks = 0;
        self.last_output = [0.0; MOTORS];
        #[cfg(feature = "motor-lag")]
        {
            self.lag = None;
        }
        self.restart();
        self.ready = true;
        Ok(())
    }

    /// Tells the loop its motors are first-order lags with time constant `time_constant`
    /// (s; 0: none, the default), the motors at rest now (feature `motor-lag`; after a set-up,
    /// which forgets it). The loop then estimates the torques the motors have from its own
    /// commands, gives the walking QP the torques the coming period can deliver under the
    /// limits and the torque bound as its torque bounds, and sends the command that delivers
    /// the QP's torques ([`lag`]). A time constant that is negative or not finite is an
    /// error, and the setting is left as it was.
    #[cfg(feature = "motor-lag")]
    pub fn set_motor_time_constant(&mut self, time_constant: f64) -> Result<(), SetupError> {
        crate::ParameterError::require_non_negative(
            "controller.motor_time_constant",
            time_constant,
        )?;
        self.lag = if time_constant == 0.0 {
            None
        } else {
            Some(lag::MotorLagModel::new(time_constant, self.period)?)
        };
        Ok(())
    }

    /// The motors' lag as the loop is told it, with its torque estimate (feature `motor-lag`).
    #[cfg(feature = "motor-lag")]
    #[must_use]
    pub fn motor_lag(&self) -> Option<&lag::MotorLagModel> {
        self.lag.as_ref()
    }

    /// The walking QP's torque bounds for this tick under the told lag: from the estimated
    /// torques, what the commands within the limits (±`max_torque`, the torque bound, and
    /// `max_rate` from the last output) deliver over the coming period, in the present
    /// stance's labelling.
    #[cfg(feature = "motor-lag")]
    fn tell_torque_interval(&mut self) {
        let Some(lag) = &self.lag else {
            return;
        };
        let limits = &self.parameters.limits;
        let bound = self
            .controller
            .parameters()
            .torque_limit
            .unwrap_or(f64::INFINITY);
        let mut lower = [0.0; MOTORS];
        let mut upper = [0.0; MOTORS];
        for i in 0..MOTORS {
            let (Some(max), Some(rate), Some(last), Some(lo), Some(hi)) = (
                limits.max_torque.get(i),
                limits.max_rate.get(i),
                self.last_output.get(i),
                lower.get_mut(i),
                upper.get_mut(i),
            ) else {
                continue;
            };
            let reach = max.min(bound);
            let step = rate * self.period;
            *hi = reach.min(last + step);
            *lo = (-reach).max(last - step).min(*hi);
        }
        let [lower, upper] = lag.reachable(&lower, &upper);
        self.controller
            .set_torque_interval(Some(crate::walking::TorqueInterval {
                lower: to_joints(&lower, self.stance),
                upper: to_joints(&upper, self.stance),
                present: to_joints(lag.torques(), self.stance),
            }));
    }

    /// Back to starting: the step logic and the estimator start again at the next valid
    /// frame (stance leg, q⁺, step 0, odometry at the origin), which may carry any sequence
    /// number (a sensor board that restarted counts from zero again). The way out of
    /// [`SupervisorState::SafeDamping`] and [`SupervisorState::MotorsOff`].
    pub fn reset(&mut self) {
        self.restart();
    }

    fn restart(&mut self) {
        self.supervisor.reset();
        self.has_sequence = false;
        self.estimator.reset();
        self.stance = self.parameters.touchdown.initial_stance;
        self.step = 0;
        self.started_at = 0.0;
        self.ankle = [0.0; 2];
        #[cfg(feature = "told-delay")]
        {
            self.foot_pitch = 0.0;
        }
        self.landed = false;
        self.landing_height = 0.0;
        self.has_prediction = false;
        #[cfg(feature = "told-delay")]
        self.forget_delayed();
        self.has_model = false;
        self.rates = [0.0; MOTORS];
    }

    /// The parameters in use.
    #[must_use]
    pub fn parameters(&self) -> &RobotParameters {
        &self.parameters
    }

    /// The walking controller inside.
    #[must_use]
    pub fn controller(&self) -> &WalkingController {
        &self.controller
    }

    /// The walking controller inside, to schedule a gait switch
    /// ([`WalkingController::switch_gait_at`]; the host's commanded speed, feature
    /// `gait-switch`).
    #[cfg(feature = "gait-switch")]
    pub fn controller_mut(&mut self) -> &mut WalkingController {
        &mut self.controller
    }

    /// Asks the loop to walk or to stand from the next tick on (the modes' table,
    /// [`modes`]); standing needs the standing controller ([`CommandError`]).
    pub fn command(&mut self, command: RobotCommand) -> Result<(), CommandError> {
        #[cfg(feature = "standing")]
        let can_stand = self.modes.active().is_some();
        #[cfg(not(feature = "standing"))]
        let can_stand = false;
        if command == RobotCommand::Stand && !can_stand {
            return Err(CommandError::NoStandingController);
        }
        self.command = command;
        Ok(())
    }

    /// What the loop was last commanded.
    #[must_use]
    pub fn commanded(&self) -> RobotCommand {
        self.command
    }

    /// The rate estimator.
    #[must_use]
    pub fn estimator(&self) -> &RateEstimator {
        &self.estimator
    }

    /// The supervisor's state.
    #[must_use]
    pub fn supervisor_state(&self) -> SupervisorState {
        self.supervisor.state()
    }

    /// The state the walking controller was last given.
    #[must_use]
    pub fn state(&self) -> &BipedState {
        &self.state
    }

    /// The step context it was last given.
    #[must_use]
    pub fn step_context(&self) -> StepContext {
        StepContext {
            step: self.step,
            started_at: self.started_at,
            start_configuration: self.start_configuration,
        }
    }

    /// One control tick with the frame that arrived in this period, if any.
    pub fn tick(&mut self, frame: Option<&SensorFrame>) -> RobotOutput {
        self.tick_observed(frame, &mut ())
    }

    /// One control tick, its walking controller watched by `observer` (the host's Clarabel
    /// cross-check, the firmware's per-part instruction counts). The loop's own work is
    /// [`Part::Robot`]: entered at the start and again when the walking controller returns.
    // Out of line: a caller that converts the output (the firmware's reply) then keeps only
    // the output on the stack beside this tick's frame.
    #[inline(never)]
    #[cfg_attr(not(feature = "motor-lag"), allow(clippy::let_and_return))]
    pub fn tick_observed(
        &mut self,
        frame: Option<&SensorFrame>,
        observer: &mut dyn TickObserver,
    ) -> RobotOutput {
        observer.enter(Part::Robot);
        if !self.ready {
            return RobotOutput {
                torques: [0.0; MOTORS],
                status: RobotStatus::NotSetUp,
                diagnostics: self.diagnostics(None),
            };
        }
        self.ticks = self.ticks.wrapping_add(1);
        let last = self.has_sequence.then_some(self.last_sequence);
        let last_time = self.has_sequence.then_some(self.last_time);
        let reading = match frame {
            None => Err(FrameProblem::Missing),
            Some(frame) => self
                .parameters
                .sensors
                .read(frame, last, last_time)
                .map_err(FrameProblem::Rejected),
        };
        // Time since the last valid frame, for the estimator: the frames' own clock (a
        // contact interrupt comes less than a period after the last tick).
        let elapsed = match (&reading, last_time) {
            (Ok(r), Some(last)) => r.time - last,
            _ => self.period,
        };
        if let Ok(r) = &reading {
            self.last_sequence = r.sequence;
            self.last_time = r.time;
            self.has_sequence = true;
            self.angles = r.angles;
        }
        self.supervisor.frame(reading.is_ok());
        #[cfg(feature = "motor-lag")]
        if let Some(lag) = &mut self.lag {
            match &reading {
                Ok(r) => lag.advance(r.time),
                Err(_) => lag.advance_by(self.period),
            }
        }
        // Matched by reference: one reading in the frame, not a copy for each arm.
        let output = match (self.supervisor.state(), &reading) {
            (SupervisorState::MotorsOff { cause }, reading) => {
                self.motors_off(cause, reading.as_ref(), elapsed)
            }
            (SupervisorState::Starting, Err(problem)) => self.waiting(*problem),
            #[cfg(feature = "standing")]
            (SupervisorState::Starting, Ok(r)) if self.command == RobotCommand::Stand => {
                self.begin_standing(r)
            }
            (SupervisorState::Starting, Ok(r)) => {
                self.start(r);
                self.walk(r, self.period, observer)
            }
            (SupervisorState::Walking, Ok(r)) => self.walk(r, elapsed, observer),
            #[cfg(feature = "standing")]
            (
                SupervisorState::Settling | SupervisorState::Standing | SupervisorState::Initiating,
                Ok(r),
            ) => self.double_support(r, elapsed),
            // Without the standing controller nothing enters these states.
            #[cfg(not(feature = "standing"))]
            (
                SupervisorState::Settling | SupervisorState::Standing | SupervisorState::Initiating,
                Ok(_),
            ) => self.held_tick(FrameProblem::Missing),
            (
                SupervisorState::Walking
                | SupervisorState::Settling
                | SupervisorState::Standing
                | SupervisorState::Initiating,
                Err(problem),
            ) => self.held_tick(*problem),
            (SupervisorState::SafeDamping { .. }, reading) => {
                self.safe_damping(reading.as_ref(), elapsed)
            }
        };
        // The estimate follows what leaves the loop (feature `motor-lag`).
        #[cfg(feature = "motor-lag")]
        if let Some(lag) = &mut self.lag {
            lag.commanded(&output.torques);
        }
        output
    }

    // The ticks on which the robot does not walk, each out of line, so that the walking
    // tick's frame (on the stack's deepest chain) holds none of their outputs.

    /// A MotorsOff tick.
    #[inline(never)]
    fn motors_off(
        &mut self,
        cause: SafetyCause,
        reading: Result<&Reading, &FrameProblem>,
        elapsed: f64,
    ) -> RobotOutput {
        if let Ok(r) = reading {
            // Only for the diagnostics: the rates stay current.
            self.rates = self.rates_from(r, elapsed, false);
        }
        self.last_output = [0.0; MOTORS];
        let mut d = self.diagnostics(reading.err().copied());
        d.limits = LimitActivity::NONE;
        RobotOutput {
            torques: [0.0; MOTORS],
            status: RobotStatus::MotorsOff(cause),
            diagnostics: d,
        }
    }

    /// Starting, without a valid frame.
    #[inline(never)]
    fn waiting(&mut self, problem: FrameProblem) -> RobotOutput {
        let (torques, limits) = self.limit(&[0.0; MOTORS]);
        let mut d = self.diagnostics(Some(problem));
        d.limits = limits;
        RobotOutput {
            torques,
            status: RobotStatus::Waiting,
            diagnostics: d,
        }
    }

    /// Walking, without a valid frame: the last output held.
    #[inline(never)]
    fn held_tick(&mut self, problem: FrameProblem) -> RobotOutput {
        let held = self.last_output;
        let (torques, limits) = self.limit(&held);
        self.has_prediction = false;
        #[cfg(feature = "told-delay")]
        self.forget_delayed();
        let mut d = self.diagnostics(Some(problem));
        d.limits = limits;
        RobotOutput {
            torques,
            status: RobotStatus::Held(problem),
            diagnostics: d,
        }
    }

    /// A SafeDamping tick.
    #[inline(never)]
    fn safe_damping(
        &mut self,
        reading: Result<&Reading, &FrameProblem>,
        elapsed: f64,
    ) -> RobotOutput {
        if let Ok(r) = reading {
            self.rates = self.rates_from(r, elapsed, false);
        }
        self.damp(reading.err().copied())
    }

    /// The walk's first frame: the stance leg from the contacts, step 0, the odometry at
    /// the origin, q⁺ this configuration.
    fn start(&mut self, r: &Reading) {
        self.supervisor.start();
        self.estimator.reset();
        self.stance = self.contact.start(&r.contact);
        self.step = 0;
        self.started_at = self.time();
        let ankle_height = self.controller.model().parameters().foot.ankle_height;
        self.ankle = [0.0, ankle_height];
        #[cfg(feature = "told-delay")]
        {
            self.foot_pitch = 0.0;
        }
        self.landed = false;
        self.has_prediction = false;
        #[cfg(feature = "told-delay")]
        self.forget_delayed();
        self.start_configuration = self.configuration(&r.angles);
        if self.parameters.start_rates == StartRates::OnGait
            && let Some(qd) = crate::walking::initial::gait_rates(
                self.controller.outputs(),
                &self.controller.parameters().gait,
                0.0,
            )
        {
            let joints = crate::biped::Joint::ALL.map(|j| qd[j.coordinate()]);
            let rates = to_motors(&joints, self.stance);
            self.estimator.start(&r.angles, &rates);
            self.rates = rates;
            self.started_on_gait = true;
        }
    }

    fn time(&self) -> f64 {
        sensors::u64_to_f64(self.ticks) * self.period
    }

    /// q for `angles` in the present stance, the stance foot flat at the odometry's ankle.
    fn configuration(&self, angles: &MotorTorques) -> Coordinates {
        let [sa, sk, sh, nsh, nsk, nsa] = to_joints(angles, self.stance);
        let [px, pz] = self.ankle;
        #[cfg(feature = "told-delay")]
        let pitch = self.foot_pitch;
        #[cfg(not(feature = "told-delay"))]
        let pitch = 0.0;
        Coordinates::from([px, pz, pitch, sa, sk, sh, nsh, nsk, nsa])
    }

    /// q̇ for `rates` in the present stance, the stance foot still.
    fn velocity(&self, rates: &MotorTorques) -> Coordinates {
        let [sa, sk, sh, nsh, nsk, nsa] = to_joints(rates, self.stance);
        Coordinates::from([0.0, 0.0, 0.0, sa, sk, sh, nsh, nsk, nsa])
    }

    /// The rates for reading `r`: measured, or the estimator's (told the controller's
    /// predicted accelerations when `predict`).
    fn rates_from(&mut self, r: &Reading, elapsed: f64, predict: bool) -> MotorTorques {
        if core::mem::take(&mut self.started_on_gait) && r.measured_rates.is_none() {
            // The frame the track started at: its rates are the gait's.
            return self.rates;
        }
        let prediction = (predict && self.has_prediction).then_some(&self.prediction);
        let rates = match r.measured_rates {
            Some(measured) => measured,
            None => self.estimator.update(&r.angles, elapsed, prediction),
        };
        self.has_prediction = false;
        rates
    }

    /// The joint angles the controller plans with: the model-based estimator's track (the
    /// counts filtered with the model's accelerations, without lag: at 1024 counts a quantum
    /// is 6 mrad, and the hip's position and with it the phase τ would move in 5 mm stairs),
    /// else the counts' own (the α–β track lags by its unmodelled accelerations; measured
    /// rates come with no track). The fall checks read the counts' own angles.
    fn angles_for(&self, r: &Reading) -> MotorTorques {
        if r.measured_rates.is_none() && self.estimator.kind() == EstimatorKind::ModelBased {
            *self.estimator.angles()
        } else {
            r.angles
        }
    }

    /// With a told actuation delay of d ≥ 1 frames and `estimator.delayed_prediction`,
    /// replaces the prediction just set for
    /// this frame's torques (none when they are not the controller's) by the one for the
    /// torques computed d frames ago: those are the motors' over the coming period (none
    /// beyond [`MAX_DELAYED_PREDICTIONS`] frames: the α–β gains then). Without a delay the
    /// prediction stays as it is.
    #[cfg(feature = "told-delay")]
    fn delay_prediction(&mut self) {
        let delay = self.controller.parameters().actuation_delay * self.parameters.rate;
        if delay < 0.5 || !self.parameters.estimator.delayed_prediction {
            return;
        }
        let fresh = self.has_prediction.then_some(self.prediction);
        // The entry d frames old, then the newest pushed in.
        let old = MAX_DELAYED_PREDICTIONS
            .checked_sub(libm::round(delay) as usize)
            .and_then(|i| self.delayed.get(i).copied().flatten());
        self.delayed.rotate_left(1);
        if let Some(newest) = self.delayed.last_mut() {
            *newest = fresh;
        }
        match old {
            Some(p) => self.prediction = p,
            None => self.has_prediction = false,
        }
    }

    /// No delayed prediction from the frames before (a reset, a touchdown's relabelling,
    /// held or damped torques).
    #[cfg(feature = "told-delay")]
    fn forget_delayed(&mut self) {
        self.delayed = [None; MAX_DELAYED_PREDICTIONS];
    }

    /// A SafeDamping tick (or its end).
    fn damp(&mut self, problem: Option<FrameProblem>) -> RobotOutput {
        self.has_prediction = false;
        #[cfg(feature = "told-delay")]
        self.forget_delayed();
        match self.supervisor.damping(&self.rates) {
            Some(wanted) => {
                let (torques, limits) = self.limit(&wanted);
                let mut d = self.diagnostics(problem);
                d.limits = limits;
                let status = match self.supervisor.state() {
                    SupervisorState::SafeDamping { cause } => RobotStatus::SafeDamping(cause),
                    _ => RobotStatus::Waiting,
                };
                RobotOutput {
                    torques,
                    status,
                    diagnostics: d,
                }
            }
            None => {
                self.last_output = [0.0; MOTORS];
                let status = match self.supervisor.state() {
                    SupervisorState::MotorsOff { cause } => RobotStatus::MotorsOff(cause),
                    _ => RobotStatus::Waiting,
                };
                RobotOutput {
                    torques: [0.0; MOTORS],
                    status,
                    diagnostics: self.diagnostics(problem),
                }
            }
        }
    }

    /// `wanted` through the limits from the last output; the result becomes the last
    /// output.
    fn limit(&mut self, wanted: &MotorTorques) -> (MotorTorques, LimitActivity) {
        let (out, activity) = self
            .parameters
            .limits
            .apply(wanted, &self.last_output, self.period);
        self.last_output = out;
        (out, activity)
    }

    /// The diagnostics every tick reports; the walking tick fills in the rest.
    // Out of line: each kind of tick calls it, and inlined it took 1 KiB of the image.
    #[inline(never)]
    fn diagnostics(&self, frame: Option<FrameProblem>) -> RobotDiagnostics {
        RobotDiagnostics {
            controller: ControllerReport::None,
            supervisor: self.supervisor.state(),
            frame,
            stance: self.stance,
            step: self.step,
            tau: f64::NAN,
            angles: self.angles,
            rates: self.rates,
            contact: self.contact.readings(),
            touchdown: None,
            last_landing_height: self.landed.then_some(self.landing_height),
            stance_ankle: self.ankle,
            torso_pitch: f64::NAN,
            stance_foot_roll: None,
            hip_height: f64::NAN,
            swing_height: f64::NAN,
            limits: LimitActivity::NONE,
            hold_run: self.supervisor.hold_run(),
            ticks_without_frame: self.supervisor.ticks_without_frame(),
        }
    }
}
