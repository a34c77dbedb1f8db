//! The walking run, the project's main job: the [`WalkingController`] on the hybrid
//! simulator from the gait's initial condition, every QP also solved by Clarabel, and the
//! run written out as `summary.json`, a per-tick CSV and the figures.
//!
//! Owns the run's settings and the run itself. The walk counts only if the plant's physical
//! checks held on every tick and impact; the summary's `failure` says which did not.
//!
//! - [`cross_check`] solves every QP with Clarabel too;
//! - [`record`] keeps each tick;
//! - [`summary`] makes `summary.json`;
//! - [`csv`] makes `walk.csv`;
//! - [`figures`] draws the thesis's Fig. 5.1–5.3 and the centre of pressure;
//! - [`robot`] draws the robot from the plant's record (Fig. 5.4, 5.5, the animation);
//! - [`robot_summary`] makes `summary.json`'s account of the robot loop;
//! - [`speed`] switches the gait as a speed command says, and measures it.

pub mod cross_check;
pub mod csv;
pub mod figures;
pub mod record;
pub mod robot;
pub mod robot_summary;
pub mod speed;
pub mod summary;

use controller::ParameterError;
use controller::biped::{BipedModel, BipedParameters, BipedState, Torques};
use controller::robot::{Leg, MOTORS, MotorTorques, RobotLoop, RobotParameters};
use controller::walking::initial::{InitialCondition, initial_condition};
use controller::walking::{
    ControlMode, LandingApproach, StaleRows, WalkingController, WalkingParameters, WalkingQp,
};
use indicatif::{ProgressBar, ProgressStyle};
use plant::{
    ControlClock, Ground, HybridSimulator, Push, Sensed, Sensing, SensorModel, SimulationSettings,
    Trajectory, Wired,
};
use serde_json::{Value, json};

use crate::config::{Config, GROUND_FRICTION, Provenance, RobotSection, SensorsSection};
use crate::error::RunError;
use crate::output::{RunFiles, pretty_json};
use crate::runs::sweep::SweepRun;
use record::{Recorder, RobotRecorder};

pub use cross_check::{AGREEMENT, OracleCheck, QpException};
pub use record::{RobotTick, TickLog};
pub use summary::{StepSummary, WalkSummary};

/// How to run a walk.
#[derive(Clone, Debug)]
pub struct WalkSettings {
    /// A name for the configuration (recorded in every output).
    pub name: String,
    /// Steps to walk.
    pub steps: usize,
    /// Control rate and integration sub-steps.
    pub clock: ControlClock,
    /// The model, for the plant and the controller alike.
    pub model: BipedParameters,
    /// The controller.
    pub controller: WalkingParameters,
    /// Solve every QP with Clarabel too.
    pub cross_check: bool,
    /// Show a progress bar on stderr.
    pub progress: bool,
    /// Keep every QP the controller solves (for benchmarks on real walking QPs).
    pub record_qps: bool,
    /// Sample the controller again at each touchdown.
    pub resample_at_impact: bool,
    /// The friction coefficient of the plant's ground (the controller's μ_k is its own).
    pub ground_friction: f64,
    /// How the plant and the sensors differ from what the controller assumes (nothing, by
    /// default; the robustness sweep sets it).
    pub perturbation: Perturbation,
    /// The state to start from instead of the gait's initial condition (stance foot flat at
    /// the origin), e.g. one off the limit cycle.
    pub start: Option<BipedState>,
    /// Where the configuration came from (recorded in the summary).
    pub provenance: Provenance,
    /// The sweep run this walk repeats, if it is one ([`crate::runs::sweep::replay`]).
    pub sweep_run: Option<SweepRun>,
    /// What the controller is given each tick.
    pub interface: Interface,
    /// A speed schedule to follow by switching between gaits ([`speed`]); `controller` is
    /// then the first commanded gait's.
    pub speed_command: Option<speed::SpeedCommand>,
    /// Every step after the first starts with the desired outputs on the outputs the impact
    /// left, blending into the gait's over this fraction of its step time (0: none;
    /// `WalkingController::set_step_transition`, host only).
    pub step_transition: f64,
    /// The stale-torque rows (`WalkingController::set_stale_rows`, host only; off by
    /// default): the configuration's `controller.stale_horizon` and
    /// `controller.stale_min_normal_force`.
    pub stale_rows: StaleRows,
    /// The fractions (stance leg, swing leg) of the robot loop's measured model error fed
    /// forward into the QP (`WalkingController::set_model_error_feedforward`, host only; 0:
    /// off, the default): the configuration's `controller.model_error_feedforward_stance`
    /// and `controller.model_error_feedforward`. On the privileged interface
    /// there is no estimate, so nothing is fed forward.
    pub model_error_feedforward: [f64; 2],
    /// β of the fed-forward error's filter (`controller.model_error_smoothing`; 1: none).
    pub model_error_smoothing: f64,
    /// The landing approach (`WalkingController::set_landing_approach`, host only; off by
    /// default): the configuration's `controller.approach_*`.
    pub landing_approach: LandingApproach,
    /// The motors' time constant the robot loop is told, s (`RobotLoop::set_motor_time_constant`,
    /// host only; 0: none, the default): the configuration's `controller.motor_time_constant`.
    pub motor_time_constant: f64,
    /// The told lag's impact horizon, s (`WalkingController::set_lag_horizon`, host only; 0:
    /// none): the configuration's `controller.motor_lag_horizon`.
    pub motor_lag_horizon: f64,
    /// The told lag's change weight (`WalkingController::set_lag_change_weight`, host only;
    /// 0: none): the configuration's `controller.motor_lag_change_weight`.
    pub motor_lag_change_weight: f64,
}

/// What the controller is given each tick.
// A setting, made once per walk: its size does not matter, and being `Copy` does.
#[allow(clippy::large_enum_variant)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Interface {
    /// The robot loop ([`RobotLoop`]) on the plant's sensor readings, its torques to the
    /// motors: what a robot runs.
    Robot(RobotInterface),
    /// The plant's own state, step and step latch handed to the walking controller: the
    /// oracle the robot loop is checked against.
    Privileged,
}

/// The robot loop's parameters and the sensors it reads.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RobotInterface {
    /// The loop.
    pub parameters: RobotParameters,
    /// The plant's sensors (their configuration the hardware the loop is told of, unless a
    /// perturbation says otherwise).
    pub sensors: SensorModel,
}

impl RobotInterface {
    /// The same with a sensing perturbation's encoders, angle noise, delay and seed: the
    /// robot's hardware is that, and the loop is configured for its encoders and noise (its
    /// rates come from the counts, so a rate noise does not apply). The delay it is not told
    /// of (a told delay is the controller's `actuation_delay`).
    #[must_use]
    pub fn perturbed(&self, sensing: &Sensing) -> Self {
        let mut robot = *self;
        if sensing.is_perfect() {
            return robot;
        }
        if let Some(counts) = sensing.encoder_counts {
            robot.parameters.sensors.counts_per_revolution = [counts; MOTORS];
            robot.sensors.config.counts_per_revolution = [counts; MOTORS];
        }
        robot.sensors.angle_noise = sensing.angle_noise;
        robot.parameters.estimator.angle_noise = sensing.angle_noise;
        robot.sensors.delay_ticks = sensing.delay_ticks;
        robot.sensors.seed = sensing.seed;
        robot
    }

    /// The loop's defaults at `clock`'s rate, reading exact sensors of its own configuration.
    #[must_use]
    pub fn default_at(clock: &ControlClock) -> Self {
        let parameters = RobotParameters {
            rate: clock.rate,
            ..RobotParameters::default()
        };
        Self {
            parameters,
            sensors: SensorModel::exact(parameters.sensors),
        }
    }
}

/// Everything by which the simulated world departs from the controller's model of it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Perturbation {
    /// The plant's own parameters (model error); the controller keeps `WalkSettings::model`.
    pub plant_model: Option<BipedParameters>,
    /// Quantisation, noise and delay between plant and controller.
    pub sensing: Sensing,
    /// A push on the torso.
    pub push: Option<Push>,
    /// A step up or down of the ground, or rough ground.
    pub ground: Option<Ground>,
    /// The floor's friction coefficient, if not the walk's `ground_friction` (which the
    /// controller's μ_k was chosen for).
    pub ground_friction: Option<f64>,
    /// Time constant of the motors' torque, s (0: they follow their commands at once). The
    /// robot interface's motors only: a walk on the privileged interface refuses it.
    pub motor_time_constant: f64,
}

impl Perturbation {
    /// The world exactly as the controller assumes it.
    pub const NONE: Self = Self {
        plant_model: None,
        sensing: Sensing::PERFECT,
        push: None,
        ground: None,
        ground_friction: None,
        motor_time_constant: 0.0,
    };
}

impl Default for Perturbation {
    fn default() -> Self {
        Self::NONE
    }
}

impl WalkSettings {
    /// The thesis's controller exactly as far as it is specified (rung 1): the human gait,
    /// Table 5.1, and the documented choices for what it leaves out.
    #[must_use]
    pub fn thesis() -> Self {
        let controller = WalkingParameters::thesis();
        Self {
            name: "thesis".into(),
            steps: 20,
            clock: ControlClock::DEFAULT,
            model: BipedParameters::amber3_flat_foot(),
            controller,
            cross_check: true,
            progress: false,
            record_qps: false,
            resample_at_impact: true,
            ground_friction: GROUND_FRICTION,
            perturbation: Perturbation::NONE,
            start: None,
            provenance: Provenance::compiled_in(),
            sweep_run: None,
            interface: Interface::Robot(RobotInterface::default_at(&ControlClock::DEFAULT)),
            speed_command: None,
            step_transition: 0.0,
            stale_rows: StaleRows::OFF,
            model_error_feedforward: [0.0; 2],
            model_error_smoothing: 1.0,
            landing_approach: LandingApproach::OFF,
            motor_time_constant: 0.0,
            motor_lag_horizon: 0.0,
            motor_lag_change_weight: 0.0,
        }
    }

    /// The settings a configuration describes (validated), with the cross-check on and the
    /// changes from the thesis worked out by comparing it with the thesis's own file;
    /// `provenance` says where it came from.
    pub fn from_config(
        config: &Config,
        provenance: Provenance,
    ) -> Result<Self, controller::SetupError> {
        let (controller, model, clock) = config.build()?;
        Ok(Self {
            name: config.name.clone(),
            steps: config.simulation.steps,
            clock,
            model,
            controller,
            cross_check: true,
            progress: false,
            record_qps: false,
            resample_at_impact: config.simulation.resample_at_impact,
            ground_friction: config.simulation.ground_friction,
            perturbation: Perturbation::NONE,
            start: None,
            provenance,
            sweep_run: None,
            interface: config.interface(),
            speed_command: None,
            step_transition: 0.0,
            stale_rows: config.stale_rows(),
            model_error_feedforward: config.model_error_feedforward(),
            model_error_smoothing: config.controller.model_error_smoothing,
            landing_approach: config.landing_approach(),
            motor_time_constant: config.controller.motor_time_constant,
            motor_lag_horizon: config.controller.motor_lag_horizon,
            motor_lag_change_weight: config.controller.motor_lag_change_weight,
        })
    }

    /// The README's main job: the compiled-in default configuration.
    #[must_use]
    pub fn main_job() -> Self {
        // The compiled-in configuration is validated by the config tests.
        Self::from_config(&Config::default(), Provenance::compiled_in())
            .unwrap_or_else(|_| Self::thesis())
    }

    /// The same settings with the CBFs dropped: the CLF-QP (4.33) from the same start.
    #[must_use]
    pub fn without_barriers(mut self) -> Self {
        self.controller.mode = ControlMode::ClfQp;
        self.name.push_str("-no-cbf");
        self
    }

    /// These settings as a configuration file writes them: passed back with `--config`, the
    /// file walks this walk (the perturbation and the start are not part of it).
    #[must_use]
    pub fn config(&self) -> Config {
        let mut config = Config::from_parts(
            &self.name,
            &self.controller,
            &self.model,
            self.steps,
            &self.clock,
        );
        config.simulation.resample_at_impact = self.resample_at_impact;
        config.simulation.ground_friction = self.ground_friction;
        config.set_stale_rows(&self.stale_rows);
        [
            config.controller.model_error_feedforward_stance,
            config.controller.model_error_feedforward,
        ] = self.model_error_feedforward;
        config.controller.model_error_smoothing = self.model_error_smoothing;
        config.set_landing_approach(&self.landing_approach);
        config.controller.motor_time_constant = self.motor_time_constant;
        config.controller.motor_lag_horizon = self.motor_lag_horizon;
        config.controller.motor_lag_change_weight = self.motor_lag_change_weight;
        match &self.interface {
            Interface::Robot(robot) => {
                config.robot = RobotSection::of(&robot.parameters, true);
                config.sensors = SensorsSection::of(&robot.sensors);
            }
            Interface::Privileged => {
                config.robot.interface = crate::config::robot::InterfaceName::Privileged;
            }
        }
        config
    }

    /// Checks that these settings can be walked: the controller can be built for them (its
    /// parameters, the torque bound against the gait's first posture), the gait has an
    /// initial condition, and the plant accepts its settings. What [`run`] would refuse at
    /// its start, found without running.
    pub fn check(&self) -> Result<(), RunError> {
        let model = BipedModel::new(self.model)?;
        WalkingController::new(model, self.controller)?;
        initial_condition(&model, &self.controller.gait)?;
        if let Some(plant) = self.perturbation.plant_model {
            BipedModel::new(plant)?;
        }
        self.clock.ticks_in(self.duration())?;
        Ok(())
    }

    /// Longest simulated time: three nominal steps per step asked for, and a second.
    #[must_use]
    pub fn duration(&self) -> f64 {
        let step_time = self
            .speed_command
            .as_ref()
            .map_or(0.0, speed::SpeedCommand::longest_step)
            .max(self.controller.gait.step_time);
        self.steps as f64 * 3.0 * step_time + 1.0
    }
}

/// A finished walk.
pub struct WalkRun {
    /// The settings.
    pub settings: WalkSettings,
    /// The model.
    pub model: BipedModel,
    /// Where it started.
    pub initial: InitialCondition,
    /// The plant's record.
    pub trajectory: Trajectory,
    /// The controller's record, one per tick.
    pub ticks: Vec<TickLog>,
    /// Every QP solved, in order, when [`WalkSettings::record_qps`] was set.
    pub qps: Vec<WalkingQp>,
    /// The figures.
    pub summary: WalkSummary,
}

/// Runs the walk.
pub fn run(settings: &WalkSettings) -> Result<WalkRun, RunError> {
    run_with(settings, |log| {
        log.robot
            .as_ref()
            .map_or([0.0; MOTORS], |r| r.output.torques)
    })
}

/// Runs the walk with the motors' torques chosen by `apply` from each tick's record, as the
/// host's robot loop made it (and `apply` may amend the record): [`run`] applies the host
/// loop's own torques. On the privileged interface the walking controller's torques are
/// applied and `apply` is not called.
pub fn run_with(
    settings: &WalkSettings,
    apply: impl FnMut(&mut TickLog) -> MotorTorques,
) -> Result<WalkRun, RunError> {
    run_either(settings, apply, |log: &mut TickLog| {
        log.report.map_or(Torques::zeros(), |r| r.torques)
    })
}

/// Runs the walk on the privileged interface with the plant's torques chosen by `apply`
/// from each tick's record (the host-in-the-loop run sends the plant's state to the
/// firmware and applies the firmware's).
pub fn run_privileged_with(
    settings: &WalkSettings,
    apply: impl FnMut(&mut TickLog) -> Torques,
) -> Result<WalkRun, RunError> {
    let settings = WalkSettings {
        interface: Interface::Privileged,
        ..settings.clone()
    };
    run_either(&settings, |_: &mut TickLog| [0.0; MOTORS], apply)
}

fn run_either(
    settings: &WalkSettings,
    apply: impl FnMut(&mut TickLog) -> MotorTorques,
    apply_privileged: impl FnMut(&mut TickLog) -> Torques,
) -> Result<WalkRun, RunError> {
    let model = BipedModel::new(settings.model)?;
    let initial = initial_condition(&model, &settings.controller.gait)?;
    let perturbation = &settings.perturbation;
    let plant = match perturbation.plant_model {
        Some(parameters) => BipedModel::new(parameters)?,
        None => model,
    };
    let mut simulation = SimulationSettings::for_model(&plant, settings.duration());
    simulation.clock = settings.clock;
    simulation.friction = perturbation
        .ground_friction
        .unwrap_or(settings.ground_friction);
    simulation.max_steps = Some(settings.steps);
    simulation.push = perturbation.push;
    simulation.ground = perturbation.ground;
    // On a robot, sampling again at the impact is the contact sensing's interrupt: the
    // firmware reads a frame and runs a tick at the landing's edge as well as on its clock.
    simulation.resample_at_impact = settings.resample_at_impact;
    let simulator = HybridSimulator::new(plant, simulation)?;
    let progress = settings.progress.then(|| {
        let bar = ProgressBar::new(settings.steps as u64);
        bar.set_style(
            ProgressStyle::with_template("{msg} [{bar:30}] step {pos}/{len} ({elapsed})")
                .unwrap_or_else(|_| ProgressStyle::default_bar()),
        );
        bar.set_message(settings.name.clone());
        bar
    });
    // The robot starts where its own dynamics put it after an impact on the gait: with the
    // plant's model when it differs (with other link lengths the nominal start would have
    // the trailing foot in or above the ground), which the controller does not know.
    let on_plant = match perturbation.plant_model {
        Some(_) => initial_condition(&plant, &settings.controller.gait)?,
        None => initial,
    };
    let start = settings.start.unwrap_or(BipedState {
        q: on_plant.q,
        qd: on_plant.qd,
    });
    let qps = settings.record_qps.then(Vec::new);
    let (trajectory, ticks, qps, progress) = match settings.interface {
        Interface::Robot(robot) => {
            let mut robot = robot.perturbed(&perturbation.sensing);
            robot.sensors.motor_time_constant = perturbation.motor_time_constant;
            let mut robot_loop = Box::new(RobotLoop::UNSET);
            robot_loop.set_up(&settings.model, &settings.controller, &robot.parameters)?;
            robot_loop
                .controller_mut()
                .set_step_transition(settings.step_transition)?;
            robot_loop
                .controller_mut()
                .set_stale_rows(settings.stale_rows)?;
            robot_loop.controller_mut().set_model_error_feedforward(
                settings.model_error_feedforward,
                settings.model_error_smoothing,
            )?;
            robot_loop
                .controller_mut()
                .set_landing_approach(settings.landing_approach)?;
            robot_loop.set_motor_time_constant(settings.motor_time_constant)?;
            robot_loop
                .controller_mut()
                .set_lag_horizon(settings.motor_lag_horizon)?;
            robot_loop
                .controller_mut()
                .set_lag_change_weight(settings.motor_lag_change_weight)?;
            let recorder = RobotRecorder {
                switcher: settings
                    .speed_command
                    .as_ref()
                    .map(|c| speed::Switcher::new(c, settings.steps)),
                robot: robot_loop,
                cross_check: settings.cross_check,
                ticks: Vec::new(),
                qps,
                progress,
                apply,
            };
            let wired = Wired::new(&simulator, recorder, robot.sensors, INITIAL_STANCE);
            let (trajectory, wired) = wired.run(start);
            let r = wired.into_controller();
            (trajectory, r.ticks, r.qps, r.progress)
        }
        Interface::Privileged => {
            if settings.motor_time_constant != 0.0 {
                return Err(ParameterError {
                    name: "controller.motor_time_constant",
                    value: settings.motor_time_constant,
                    requirement: "0 on the privileged interface (the motors' lag is told to \
                                  the robot loop)",
                }
                .into());
            }
            if perturbation.motor_time_constant != 0.0 {
                return Err(ParameterError {
                    name: "perturbation.motor_time_constant",
                    value: perturbation.motor_time_constant,
                    requirement: "0 on the privileged interface (the motors' lag is the robot \
                                  interface's wiring)",
                }
                .into());
            }
            let recorder = Recorder {
                switcher: settings
                    .speed_command
                    .as_ref()
                    .map(|c| speed::Switcher::new(c, settings.steps)),
                controller: {
                    let mut c = WalkingController::new(model, settings.controller)?;
                    c.set_step_transition(settings.step_transition)?;
                    c.set_stale_rows(settings.stale_rows)?;
                    c.set_landing_approach(settings.landing_approach)?;
                    c
                },
                cross_check: settings.cross_check,
                ticks: Vec::new(),
                qps,
                progress,
                apply: apply_privileged,
            };
            let mut sensed = Sensed::new(recorder, perturbation.sensing);
            let trajectory = simulator.run(&mut sensed, start);
            let r = sensed.into_inner();
            (trajectory, r.ticks, r.qps, r.progress)
        }
    };
    if let Some(bar) = &progress {
        bar.set_position(trajectory.impacts.len() as u64);
        bar.finish_and_clear();
    }
    // The summary's q0 and q̇0 are where the walk started.
    let started = InitialCondition {
        q: start.q,
        qd: start.qd,
        ..initial
    };
    let summary = summary::summarise(settings, &model, &started, &trajectory, &ticks);
    Ok(WalkRun {
        settings: settings.clone(),
        model,
        initial,
        trajectory,
        ticks,
        qps: qps.unwrap_or_default(),
        summary,
    })
}

/// The leg the plant's walk starts on (the plant's stance/swing labelling says nothing of
/// which leg is which; this names it).
pub const INITIAL_STANCE: Leg = Leg::Left;

impl WalkRun {
    /// Writes `summary.json` and the figures into `files` and, if `full`, `walk.csv` and
    /// (when there are any) `qp_exceptions.json`; returns the names. Everything is made
    /// before the first file is written, so a run that cannot draw a figure writes nothing.
    pub fn write(&self, files: &mut RunFiles, full: bool) -> Result<Vec<String>, RunError> {
        let mut out: Vec<(String, String)> = vec![(
            "summary.json".into(),
            pretty_json("summary.json", &self.summary)?,
        )];
        if full {
            out.push(("walk.csv".into(), self.csv()));
            let exceptions = self.qp_exceptions();
            if !exceptions.is_empty() {
                out.push((
                    "qp_exceptions.json".into(),
                    pretty_json("qp_exceptions.json", &exceptions)?,
                ));
            }
        }
        out.extend(self.figures()?);
        if let Some(command) = self.command_summary() {
            out.push((
                "speed_command.json".into(),
                pretty_json("speed_command.json", &command)?,
            ));
            out.push(("speed_command.svg".into(), Self::command_figure(&command)?));
        }
        Ok(files.write_texts(out)?)
    }

    /// Every QP on which qp-lite and Clarabel disagreed, with the data to examine it.
    #[must_use]
    pub fn qp_exceptions(&self) -> Vec<Value> {
        let mut out = Vec::new();
        for tick in &self.ticks {
            for check in &tick.checks {
                let Some(e) = &check.exception else { continue };
                let p = &e.problem;
                out.push(json!({
                    "t_s": tick.t,
                    "step": tick.step,
                    "deviation": check.deviation,
                    "statuses_agree": check.statuses_agree,
                    "qp_lite_status": format!("{:?}", e.qp_lite.0),
                    "qp_lite_x": e.qp_lite.1,
                    "qp_lite_kkt_residual": e.qp_lite_kkt,
                    "qp_lite_objective": e.qp_lite_objective,
                    "clarabel_status": e.clarabel.0,
                    "clarabel_x": e.clarabel.1,
                    "clarabel_objective": e.clarabel_objective,
                    "problem": {
                        "hessian": p.hessian.iter().map(|r| r.to_vec()).collect::<Vec<_>>(),
                        "linear": p.linear.to_vec(),
                        "eq_matrix": p.eq_matrix.iter().map(|r| r.to_vec()).collect::<Vec<_>>(),
                        "eq_rhs": p.eq_rhs.to_vec(),
                        "ineq_matrix": p.ineq_matrix.iter().map(|r| r.to_vec()).collect::<Vec<_>>(),
                        "ineq_rhs": p.ineq_rhs.to_vec(),
                    },
                }));
            }
        }
        out
    }
}
