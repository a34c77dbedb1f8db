//! `day`: a walking robot's day in one run of the plant. It stands at rest in the balanced
//! posture, starts ([`Initiation`]: the rear foot unloaded while the posture moves to the
//! first gait's start, then lifted), walks a speed schedule (the speed gaits, switched at
//! impacts one neighbour at a time as [`SpeedCommand`] plans), stops (the landing that ends
//! the last step holds both feet; [`Standing`] brings the posture to rest over them) and
//! stands. Every tick runs on the plant's state, every transition is the plant's (lift-off,
//! impacts, the stopping landing), and every QP is also solved by Clarabel if asked.
//!
//! Owns the sequencing of the day's modes, what it measures per phase (duration, speed, the
//! worst margin of every contact check, the QPs' statuses) and its files: `summary.json`,
//! `day_speed.svg` (the hip's speed against the command, the gait in use), `day_cop.svg` (each
//! foot's centre of pressure on its sole), `day_modes.svg` (the mode timeline) and
//! `day_animation.svg`.

mod robot_loop;

pub use robot_loop::{LoopTick, run_robot_loop, run_robot_loop_with};

use controller::biped::{BipedModel, BipedState, ContactWrench, StepContext, index};
use controller::robot::{
    ModeParameters, MotorTorques, RobotCommand, RobotLoop, RobotOutput, RobotStatus, SensorFrame,
    SupervisorState,
};
use controller::standing::InitiationSettings;
use controller::standing::StandingParameters;
use controller::walking::{WalkingController, WalkingParameters};
use plant::{
    HybridSimulator, MotorController, Outcome, SimulationSettings, Support, Trajectory, Wired,
};
use serde::Serialize;

use super::stand::{ClarabelAgreement, Verdict, cop_margin, standing_status_index};
use super::start::{Initiation, StartSettings};
use super::stop::{
    LandingRecord, REST_SPEED, Standing, StopSettings, WalkingAgreement, WalkingOracle, hip_speed,
    landing_record, rest_time, walking_status_index,
};
use super::walk::robot::{self, Drawing};
use super::walk::speed::{SpeedCommand, Switcher};
use super::walk::{INITIAL_STANCE, RobotInterface};
use crate::error::RunError;
use crate::output::{RunFiles, pretty_json};
use crate::plot::{Panel, Series, colors, panel_grid};

/// What a day does.
#[derive(Clone, Debug, PartialEq)]
pub struct DaySettings {
    /// Standing at rest before the start, s.
    pub stand_time: f64,
    /// The start's move to the ready posture and its initiation, s ([`StartSettings`]).
    pub ready_time: f64,
    /// s.
    pub initiation_time: f64,
    /// The standing controller of the start (its μ_k is [`StartSettings::for_model`]'s).
    pub start_standing: StandingParameters,
    /// The rear foot's load at the start's handover, N ([`StartSettings::handover_load`]).
    pub handover_load: Option<f64>,
    /// The gaits and the schedule; the first step's gait is the one the start enters.
    pub command: SpeedCommand,
    /// The walking controller: the first gait's parameters (the others switch in).
    pub walking: WalkingParameters,
    /// Steps walked; the landing that ends the last is the stop.
    pub steps: usize,
    /// The stop's posture trajectory to rest over the feet, s ([`StopSettings`]).
    pub settling_time: f64,
    /// The largest mean hip deceleration the stop's trajectory plans, m/s² ([`StopSettings`]).
    pub settling_deceleration: f64,
    /// The standing controller of the stop.
    pub stop_standing: StandingParameters,
    /// How long to stand once at rest after the stop, s.
    pub final_stand_time: f64,
    /// The ground's impact duration, s ([`SimulationSettings::impact_duration`]).
    pub impact_duration: f64,
    /// Solve every QP with Clarabel too.
    pub cross_check: bool,
    /// The hip's speed below which the robot is at rest, m/s: [`REST_SPEED`] on the plant's
    /// state; through the robot loop [`LOOP_REST_SPEED`].
    pub rest_speed: f64,
}

/// The robot loop's rest, m/s: on rates estimated from 4096-count encoders the standing QP
/// holds the hip in a limit cycle of about ±0.1 mm with peaks of 5–7 mm/s
/// (`tests/tests/robot_modes.rs`), so the plant-state 1 mm/s is never reached.
pub const LOOP_REST_SPEED: f64 = 0.01;

impl DaySettings {
    /// The day of `command` over `steps` steps, walking with `walking` (the first gait's
    /// parameters): 2 s standing before and after, the start's and the stop's own defaults
    /// ([`StartSettings::for_model`], [`StopSettings::for_model`]), every QP cross-checked.
    pub fn new(
        model: &BipedModel,
        command: SpeedCommand,
        walking: WalkingParameters,
        steps: usize,
    ) -> Result<Self, RunError> {
        let start = StartSettings::for_model(model)?;
        let stop = StopSettings::for_model(model)?;
        Ok(Self {
            stand_time: 2.0,
            ready_time: start.ready_time,
            initiation_time: start.initiation_time,
            start_standing: start.standing,
            handover_load: start.handover_load,
            command,
            walking,
            steps,
            settling_time: stop.settling_time,
            settling_deceleration: stop.settling_deceleration,
            stop_standing: stop.standing,
            final_stand_time: 2.0,
            impact_duration: stop.impact_duration,
            cross_check: true,
            rest_speed: REST_SPEED,
        })
    }

    /// Checks the day's own values (the start's and the stop's are checked where they are
    /// used); the error names the field.
    pub fn validate(&self) -> Result<(), controller::ParameterError> {
        controller::ParameterError::require("steps", self.steps as f64, self.steps >= 1, ">= 1")?;
        controller::ParameterError::require_positive("final_stand_time", self.final_stand_time)
    }

    fn start_settings(&self) -> StartSettings {
        StartSettings {
            stand_time: self.stand_time,
            ready_time: self.ready_time,
            initiation_time: self.initiation_time,
            steps: self.steps,
            walking: self.walking,
            standing: self.start_standing,
            lift_off_load: None,
            first_step_transition: 0.0,
            handover_load: self.handover_load,
            phase_from_q0: false,
            first_gait: None,
            first_gait_transition: 0.0,
            cross_check: self.cross_check,
        }
    }

    fn stop_settings(&self) -> StopSettings {
        StopSettings {
            steps: self.steps,
            settling_time: self.settling_time,
            settling_deceleration: self.settling_deceleration,
            stand_time: self.final_stand_time,
            walking: self.walking,
            standing: self.stop_standing,
            cross_check: self.cross_check,
            impact_duration: self.impact_duration,
        }
    }
}

/// The robot's mode: what the controller in charge is doing.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Mode {
    /// Both feet down, holding a posture at rest.
    Standing,
    /// Both feet down, moving to the first gait's start while the rear foot unloads.
    Starting,
    /// The walking controller, from the rear foot's lift-off to the stopping landing.
    Walking,
    /// Both feet down after the stopping landing, until the hip is at rest.
    Stopping,
}

impl Mode {
    /// Its level in the mode timeline.
    fn level(self) -> f64 {
        match self {
            Self::Standing => 0.0,
            Self::Starting => 1.0,
            Self::Walking => 2.0,
            Self::Stopping => 3.0,
        }
    }
}

/// The worst of every contact check over a phase (the plant checked each at every tick and
/// sub-step; these are the margins it had).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct PhaseChecks {
    /// The stance foot's centre of pressure: the smallest distance to its sole's end, m.
    pub stance_cop_margin_m: f64,
    /// The other foot's, while it bears more than 1 N (double support), m; `None` if never.
    pub other_cop_margin_m: Option<f64>,
    /// The largest |F^fx|/F^fz of the stance foot, and of the other foot bearing > 1 N.
    pub stance_friction_ratio: f64,
    /// As above, the other foot.
    pub other_friction_ratio: Option<f64>,
    /// The smallest normal force of the stance foot, N.
    pub stance_min_normal_force_n: f64,
    /// The largest |u| of a motor, N·m.
    pub max_torque_nm: f64,
    /// The landings in the phase (walking impacts; the stopping landing is its own record).
    pub landings: usize,
    /// Their largest |Λx|/Λz, smallest centre-of-pressure margin (m) and smallest Λz (N·s).
    pub landing_friction_ratio: Option<f64>,
    /// m.
    pub landing_cop_margin_m: Option<f64>,
    /// N·s.
    pub landing_min_normal_impulse_ns: Option<f64>,
    /// Ticks: solved; solved by the fallback (walking: without barriers; standing: without
    /// torque bounds); held.
    pub ticks: [usize; 3],
}

/// One phase of the day.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct DayPhase {
    /// The mode.
    pub mode: Mode,
    /// What it was: "stand", "start into 0.14 m/s", "walk, command 0.10 m/s", "stop".
    pub what: String,
    /// From, to and duration, s.
    pub from_s: f64,
    /// s.
    pub to_s: f64,
    /// s.
    pub duration_s: f64,
    /// Steps that began in it.
    pub steps: usize,
    /// The command in force, m/s (walking phases).
    pub commanded_mps: Option<f64>,
    /// The hip's mean speed: its distance over the duration, m/s.
    pub mean_speed_mps: f64,
    /// The mean of its steps' speeds (length over duration) once on the commanded gait,
    /// m/s, and the first such step.
    pub speed_on_gait_mps: Option<f64>,
    /// The first step on the commanded gait.
    pub gait_reached_step: Option<usize>,
    /// The worst margins.
    pub checks: PhaseChecks,
}

/// One step of the day.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct DayStep {
    /// Its number (0 first).
    pub step: usize,
    /// The command in force, and the gait in use, m/s.
    pub commanded_mps: f64,
    /// m/s.
    pub gait_mps: f64,
    /// When it began and ended, s (from the lift-off; to its landing).
    pub from_s: f64,
    /// s.
    pub to_s: f64,
    /// Its length over its duration, m/s.
    pub speed_mps: f64,
}

/// What the day measured.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct DaySummary {
    /// `completed`, or the failure's name.
    pub outcome: String,
    /// The failure, in words.
    pub failure: Option<String>,
    /// The schedule, as `V@STEP,…`.
    pub schedule: String,
    /// Steps planned and landed (the stopping landing included).
    pub steps: [usize; 2],
    /// The plant's ground friction coefficient and the sole's extent behind and ahead of
    /// the ankle, m: the limits the checks' margins are measured against.
    pub ground_friction: f64,
    /// m.
    pub sole_m: [f64; 2],
    /// The walking controller's first tick (the rear foot lifts off in it), the stopping
    /// landing, and the hip at rest after it, s.
    pub walk_start_s: Option<f64>,
    /// s.
    pub stop_landing_s: Option<f64>,
    /// s.
    pub at_rest_s: Option<f64>,
    /// The largest hip speed from then to the run's end, m/s.
    pub hip_speed_after_rest_mps: Option<f64>,
    /// The phases in order.
    pub phases: Vec<DayPhase>,
    /// The worst over the whole day.
    pub worst: PhaseChecks,
    /// The stopping landing as the plant checked it.
    pub stop_landing: Option<LandingRecord>,
    /// Every step.
    pub step_speeds: Vec<DayStep>,
    /// qp-lite against Clarabel: the walking QPs, the start's standing QPs, the stop's.
    pub walking_clarabel: Option<WalkingAgreement>,
    /// The start's.
    pub start_clarabel: Option<ClarabelAgreement>,
    /// The stop's.
    pub stop_clarabel: Option<ClarabelAgreement>,
    /// How the controllers were fed, when not the plant's state: `robot loop` (sensor frames;
    /// [`run_robot_loop`]).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub interface: Option<String>,
}

/// A day's run.
pub struct DayRun {
    /// What it ran.
    pub settings: DaySettings,
    /// The plant's record.
    pub trajectory: Trajectory,
    /// Each tick's mode and status (0 solved, 1 fallback, 2 held).
    pub ticks: Vec<(f64, Mode, u8)>,
    /// What it measured.
    pub summary: DaySummary,
}

/// Runs the day of `settings` on `model`.
pub fn run(model: &BipedModel, settings: &DaySettings) -> Result<DayRun, RunError> {
    settings.validate()?;
    let start = settings.start_settings();
    let stop = settings.stop_settings();
    let mut initiation = Initiation::new(model, &start)?;
    let plan = settings.command.plan(settings.steps);
    let duration = day_duration(settings, &plan);
    let mut plant_settings = SimulationSettings::for_model(model, duration);
    plant_settings.stop_at_landing = Some(settings.steps);
    plant_settings.impact_duration = settings.impact_duration;
    let simulator = HybridSimulator::new(*model, plant_settings)?;
    let mut walking = WalkingController::new(*model, settings.walking)?;
    let mut switcher = Switcher::new(&settings.command, settings.steps);
    let mut oracle = WalkingOracle {
        enabled: settings.cross_check,
        ..WalkingOracle::default()
    };
    let mut standing = Standing::new(model, &stop)?;
    let mut first_step: Option<StepContext> = None;
    let mut ticks = Vec::new();
    let t_ready = settings.stand_time;
    let steps = settings.steps as u32;
    let trajectory = simulator.run_from_double_support_controlled(
        initiation.initial_state(),
        |t, x, context, support, _| {
            if context.step >= steps {
                let u = standing.tick(model, t, x);
                let status = standing
                    .last()
                    .map_or(2, |(_, r, _)| standing_status_index(r.status) as u8);
                ticks.push((t, Mode::Stopping, status));
                return u;
            }
            if support != Support::Single && first_step.is_none() {
                let u = initiation.tick(t, x);
                if initiation.handed_over() {
                    first_step = Some(StepContext {
                        step: 0,
                        started_at: t,
                        start_configuration: x.q,
                    });
                }
                let status = initiation.last_status() as u8;
                let mode = if t < t_ready {
                    Mode::Standing
                } else {
                    Mode::Starting
                };
                ticks.push((t, mode, status));
                return u;
            }
            // Walking: the first step latched at the lift-off, then the plant's steps.
            let step = if context.step == 0 {
                *first_step.get_or_insert(StepContext {
                    step: 0,
                    started_at: t,
                    start_configuration: x.q,
                })
            } else {
                *context
            };
            let report = walking.update_observed(x, &step, &mut oracle);
            switcher.after_tick(step.step, &mut walking);
            ticks.push((t, Mode::Walking, walking_status_index(report.status) as u8));
            report.torques
        },
    );
    let (walking, start) = (oracle.agreement, initiation.ticks().2);
    finish(
        model,
        settings,
        &plan,
        trajectory,
        ticks,
        |end| Agreements {
            walking,
            start,
            stop: standing.counts(end).1,
        },
        None,
    )
}

/// The plant's duration for the day of `settings` over `plan`: the start, the steps a fifth
/// longer than planned at most (the start's first, the switches': the default day's ran 1.5 %
/// over), the settle, the final stand and a second; the run is cut at its end.
fn day_duration(settings: &DaySettings, plan: &[usize]) -> f64 {
    let walking_time: f64 = plan
        .iter()
        .map(|&g| settings.command.gaits[g].gait.step_time)
        .sum();
    settings.stand_time
        + settings.ready_time
        + settings.initiation_time
        + 1.2 * walking_time
        + settings.settling_time
        + settings.final_stand_time
        + 1.0
}

/// The day cut at its end (`final_stand_time` after the hip came to rest: the plant ran for
/// the longest the steps could take, and what it recorded after that end is not the day's)
/// and summarised.
fn finish(
    model: &BipedModel,
    settings: &DaySettings,
    plan: &[usize],
    mut trajectory: Trajectory,
    mut ticks: Vec<(f64, Mode, u8)>,
    agreements: impl FnOnce(f64) -> Agreements,
    interface: Option<String>,
) -> Result<DayRun, RunError> {
    if let (Outcome::Completed, Some(landing)) = (
        trajectory.outcome,
        trajectory.impacts.get(settings.steps - 1).map(|i| i.t),
    ) && let Some(rest) = rest_from(model, &trajectory, landing, settings.rest_speed)
    {
        let end = rest + settings.final_stand_time;
        if end < trajectory.end_time {
            trajectory.samples.retain(|s| s.t <= end);
            ticks.retain(|(t, _, _)| *t <= end);
            trajectory.end_time = end;
        }
    }
    let agreements = agreements(trajectory.end_time);
    let mut summary = summarise(
        model,
        settings,
        plan,
        &trajectory,
        &ticks,
        // The walk begins on its first tick (the handover tick before it is the start's).
        ticks
            .iter()
            .find(|(_, mode, _)| *mode == Mode::Walking)
            .map(|(t, _, _)| *t),
        agreements,
    )?;
    summary.interface = interface;
    Ok(DayRun {
        settings: settings.clone(),
        trajectory,
        ticks,
        summary,
    })
}

struct Agreements {
    walking: WalkingAgreement,
    start: ClarabelAgreement,
    stop: ClarabelAgreement,
}

/// The worst margins over the samples of [from, to) and the walking impacts in it.
fn checks(
    model: &BipedModel,
    trajectory: &Trajectory,
    ticks: &[(f64, Mode, u8)],
    [from, to]: [f64; 2],
    stop_landing: Option<f64>,
) -> PhaseChecks {
    let foot = model.parameters().foot;
    let mut c = PhaseChecks {
        stance_cop_margin_m: f64::INFINITY,
        other_cop_margin_m: None,
        stance_friction_ratio: 0.0,
        other_friction_ratio: None,
        stance_min_normal_force_n: f64::INFINITY,
        max_torque_nm: 0.0,
        landings: 0,
        landing_friction_ratio: None,
        landing_cop_margin_m: None,
        landing_min_normal_impulse_ns: None,
        ticks: [0; 3],
    };
    let ratio = |w: &ContactWrench| w.horizontal.abs() / w.vertical;
    let min = |a: Option<f64>, b: f64| Some(a.map_or(b, |a| a.min(b)));
    let max = |a: Option<f64>, b: f64| Some(a.map_or(b, |a| a.max(b)));
    for s in trajectory
        .samples
        .iter()
        .filter(|s| s.t >= from && s.t < to)
    {
        c.stance_cop_margin_m = c.stance_cop_margin_m.min(cop_margin(&s.wrench, &foot));
        c.stance_friction_ratio = c.stance_friction_ratio.max(ratio(&s.wrench));
        c.stance_min_normal_force_n = c.stance_min_normal_force_n.min(s.wrench.vertical);
        c.max_torque_nm = c.max_torque_nm.max(s.torques.amax());
        // A foot's centre of pressure means something only while it bears weight.
        if let Some(w) = s.held_foot_wrench.filter(|w| w.vertical > 1.0) {
            c.other_cop_margin_m = min(c.other_cop_margin_m, cop_margin(&w, &foot));
            c.other_friction_ratio = max(c.other_friction_ratio, ratio(&w));
        }
    }
    for i in trajectory
        .impacts
        .iter()
        .filter(|i| i.t >= from && i.t < to && Some(i.t) != stop_landing)
    {
        let w = ContactWrench {
            horizontal: i.impulse[0],
            vertical: i.impulse[1],
            moment: i.impulse[2],
        };
        c.landings += 1;
        c.landing_friction_ratio = max(c.landing_friction_ratio, ratio(&w));
        c.landing_cop_margin_m = min(c.landing_cop_margin_m, cop_margin(&w, &foot));
        c.landing_min_normal_impulse_ns = min(c.landing_min_normal_impulse_ns, w.vertical);
    }
    for (_, _, status) in ticks.iter().filter(|(t, _, _)| *t >= from && *t < to) {
        c.ticks[usize::from(*status)] += 1;
    }
    c
}

/// The first sample from `from` on after which the hip's speed stays below the rest speed.
fn rest_from(model: &BipedModel, trajectory: &Trajectory, from: f64, speed: f64) -> Option<f64> {
    let after: Vec<_> = trajectory.samples.iter().filter(|s| s.t >= from).collect();
    rest_time(model, &after, speed)
}

/// The hip's horizontal position, m.
fn hip_x(model: &BipedModel, s: &plant::Sample) -> f64 {
    model
        .hip_motion(&controller::biped::Kinematics::at_rest(&s.state.q))
        .position
        .x
}

#[allow(clippy::too_many_lines)]
fn summarise(
    model: &BipedModel,
    settings: &DaySettings,
    plan: &[usize],
    trajectory: &Trajectory,
    ticks: &[(f64, Mode, u8)],
    lift_off: Option<f64>,
    agreements: Agreements,
) -> Result<DaySummary, RunError> {
    let foot = model.parameters().foot;
    let command = &settings.command;
    let end = trajectory.end_time;
    let stop_impact = trajectory.impacts.get(settings.steps - 1).copied();
    let stop_landing = stop_impact.map(|i| i.t);
    let after_landing: Vec<_> = stop_landing.map_or(Vec::new(), |t0| {
        trajectory.samples.iter().filter(|s| s.t >= t0).collect()
    });
    let at_rest = stop_landing.and_then(|t0| rest_from(model, trajectory, t0, settings.rest_speed));
    let hip_speed_after_rest = at_rest.map(|t0| {
        after_landing
            .iter()
            .filter(|s| s.t >= t0)
            .map(|s| hip_speed(model, &s.state))
            .fold(0.0_f64, f64::max)
    });
    // The steps: from the lift-off, each to its landing.
    let mut step_speeds = Vec::new();
    let mut begun = lift_off.unwrap_or(f64::NAN);
    for (n, impact) in trajectory.impacts.iter().enumerate() {
        let gait = plan.get(n).copied().unwrap_or(0);
        step_speeds.push(DayStep {
            step: n,
            commanded_mps: command.schedule.command_at(n as u32),
            gait_mps: command.speeds[gait],
            from_s: begun,
            to_s: impact.t,
            speed_mps: (impact.before.q[index::PX] - impact.after.q[index::PX]).abs()
                / (impact.t - begun),
        });
        begun = impact.t;
    }
    let sample_at = |t: f64| trajectory.samples.iter().find(|s| s.t >= t);
    let mean_speed = |from: f64, to: f64| match (sample_at(from), sample_at(to)) {
        (Some(a), Some(b)) if b.t > a.t => (hip_x(model, b) - hip_x(model, a)).abs() / (b.t - a.t),
        (Some(a), None) => trajectory.samples.last().map_or(0.0, |b| {
            (hip_x(model, b) - hip_x(model, a)).abs() / (b.t - a.t).max(f64::MIN_POSITIVE)
        }),
        _ => 0.0,
    };
    let phase = |mode, what: String, from: f64, to: f64| DayPhase {
        mode,
        what,
        from_s: from,
        to_s: to,
        duration_s: to - from,
        steps: 0,
        commanded_mps: None,
        mean_speed_mps: mean_speed(from, to),
        speed_on_gait_mps: None,
        gait_reached_step: None,
        // Half-open windows, the last one closed: every tick in one phase.
        checks: checks(
            model,
            trajectory,
            ticks,
            [from, if to >= end { f64::INFINITY } else { to }],
            stop_landing,
        ),
    };
    let mut phases = Vec::new();
    let t_ready = settings.stand_time.min(end);
    phases.push(phase(Mode::Standing, "stand".into(), 0.0, t_ready));
    let walk_from = lift_off.unwrap_or(end);
    let first_gait = command.speeds[plan.first().copied().unwrap_or(0)];
    if end > t_ready {
        phases.push(phase(
            Mode::Starting,
            format!("start into {first_gait:.2} m/s"),
            t_ready,
            walk_from,
        ));
    }
    // The walking phases: one per command, from its first step's start to the next's.
    let walk_to = stop_landing.unwrap_or(end);
    let changes = &command.schedule.changes;
    for (k, change) in changes.iter().enumerate() {
        let first = change.from_step as usize;
        let last = changes
            .get(k + 1)
            .map_or(settings.steps, |c| c.from_step as usize);
        let Some(from) = step_speeds.get(first).map(|s| s.from_s).or_else(|| {
            // The step the walk failed in.
            (first == step_speeds.len()).then_some(begun)
        }) else {
            break;
        };
        let to = step_speeds
            .get(last.saturating_sub(1))
            .filter(|_| last <= step_speeds.len())
            .map_or(walk_to, |s| s.to_s);
        let mut p = phase(
            Mode::Walking,
            format!("walk, command {:.2} m/s", change.speed),
            from,
            to,
        );
        p.steps = step_speeds.len().min(last).saturating_sub(first);
        p.commanded_mps = Some(change.speed);
        let on_gait: Vec<_> = step_speeds
            [first.min(step_speeds.len())..last.min(step_speeds.len())]
            .iter()
            .filter(|s| (s.gait_mps - change.speed).abs() < 1e-9)
            .collect();
        p.gait_reached_step = on_gait.first().map(|s| s.step);
        p.speed_on_gait_mps = (!on_gait.is_empty())
            .then(|| on_gait.iter().map(|s| s.speed_mps).sum::<f64>() / on_gait.len() as f64);
        phases.push(p);
    }
    if let Some(landing) = stop_landing {
        let rest = at_rest.unwrap_or(end);
        phases.push(phase(Mode::Stopping, "stop".into(), landing, rest));
        if at_rest.is_some() {
            phases.push(phase(Mode::Standing, "stand".into(), rest, end));
        }
    }
    let stop_record = match stop_impact {
        Some(i) => Some(
            landing_record(
                model,
                i.t,
                &i.before,
                i.trailing_load,
                settings.impact_duration,
            )?
            .0,
        ),
        None => None,
    };
    let (outcome, failure) = match &trajectory.outcome {
        Outcome::Completed => ("completed".to_owned(), None),
        Outcome::Failed(f) => (f.kind.name().to_owned(), Some(f.to_string())),
    };
    let cross = settings.cross_check;
    Ok(DaySummary {
        outcome,
        failure,
        schedule: command.schedule.text(),
        steps: [settings.steps, trajectory.impacts.len()],
        ground_friction: SimulationSettings::for_model(model, 1.0).friction,
        sole_m: [-foot.heel, foot.toe],
        walk_start_s: lift_off,
        stop_landing_s: stop_landing,
        at_rest_s: at_rest,
        hip_speed_after_rest_mps: hip_speed_after_rest,
        phases,
        worst: checks(model, trajectory, ticks, [0.0, f64::INFINITY], stop_landing),
        stop_landing: stop_record,
        step_speeds,
        walking_clarabel: cross.then_some(agreements.walking),
        start_clarabel: cross.then_some(agreements.start),
        stop_clarabel: cross.then_some(agreements.stop),
        interface: None,
    })
}

impl DayRun {
    /// Writes `summary.json`, `day_speed.svg`, `day_cop.svg`, `day_modes.svg` and
    /// `day_animation.svg` into `files`; returns their names.
    pub fn write(&self, model: &BipedModel, files: &mut RunFiles) -> Result<Vec<String>, RunError> {
        let foot = model.parameters().foot;
        let samples = &self.trajectory.samples;
        let s = &self.summary;
        // The command and the gait in use as step functions of time, over the walk.
        let mut command = Vec::new();
        let mut gait = Vec::new();
        for step in &s.step_speeds {
            command.extend([
                (step.from_s, step.commanded_mps),
                (step.to_s, step.commanded_mps),
            ]);
            gait.extend([(step.from_s, step.gait_mps), (step.to_s, step.gait_mps)]);
        }
        // A point every 10 ms: the figures stay small and a tick's detail is in the summary.
        let every = 10;
        let speed: Vec<(f64, f64)> = samples
            .iter()
            .step_by(every)
            .map(|x| (x.t, hip_speed(model, &x.state)))
            .collect();
        let per_step: Vec<(f64, f64)> = s
            .step_speeds
            .iter()
            .map(|x| (0.5 * (x.from_s + x.to_s), x.speed_mps))
            .collect();
        let speed_svg = panel_grid(
            "The day: the hip's speed against the commanded speed",
            &[Panel {
                title: "speed (dots: each step's length over its duration)".to_owned(),
                x_label: "t (s)",
                y_label: "m/s",
                series: vec![
                    Series::solid("hip speed", &speed, colors::ACTUAL),
                    Series::points("step speed", &per_step, colors::SECOND),
                    Series::dashed("command", &command, colors::DESIRED),
                    Series::dashed("gait in use", &gait, colors::BOUND),
                ],
            }],
            1,
        )?;
        // Each physical foot's centre of pressure: the stance foot of even steps is the one
        // the day started with in front.
        let mut cops = [Vec::new(), Vec::new()];
        for x in samples.iter().step_by(every) {
            let front = x.step % 2;
            let cop = |w: &ContactWrench| w.center_of_pressure(foot.ankle_height);
            cops[front].push((x.t, cop(&x.wrench).unwrap_or(f64::NAN)));
            let other = x
                .held_foot_wrench
                .filter(|w| w.vertical > 1.0)
                .and_then(|w| cop(&w));
            cops[1 - front].push((x.t, other.unwrap_or(f64::NAN)));
        }
        let sole = |y: f64| vec![(0.0, y), (samples.last().map_or(0.0, |x| x.t), y)];
        let (heel, toe) = (sole(-foot.heel), sole(foot.toe));
        // Each stretch of contact its own curve, so that a foot in the air is a gap.
        let stretches: Vec<Vec<&[(f64, f64)]>> = cops
            .iter()
            .map(|points| {
                points
                    .split(|p| !p.1.is_finite())
                    .filter(|s| !s.is_empty())
                    .collect()
            })
            .collect();
        let cop_panels: Vec<Panel> = [
            "the foot in front at the start",
            "the rear foot at the start",
        ]
        .iter()
        .zip(&stretches)
        .map(|(name, stretches)| {
            let mut series: Vec<Series> = stretches
                .iter()
                .enumerate()
                .map(|(i, points)| {
                    Series::solid(
                        if i == 0 { "centre of pressure" } else { "" },
                        points,
                        colors::ACTUAL,
                    )
                })
                .collect();
            series.push(Series::dashed("heel and toe", &heel, colors::BOUND));
            series.push(Series::dashed("", &toe, colors::BOUND));
            Panel {
                title: format!("{name}: centre of pressure ahead of the ankle (bearing > 1 N)"),
                x_label: "t (s)",
                y_label: "m",
                series,
            }
        })
        .collect();
        let cop_svg = panel_grid(
            "The day: each foot's centre of pressure on its sole",
            &cop_panels,
            1,
        )?;
        let modes: Vec<(f64, f64)> = s
            .phases
            .iter()
            .flat_map(|p| [(p.from_s, p.mode.level()), (p.to_s, p.mode.level())])
            .collect();
        let modes_svg = panel_grid(
            "The day: the mode timeline",
            &[Panel {
                title: "mode: 0 standing, 1 starting, 2 walking, 3 stopping".to_owned(),
                x_label: "t (s)",
                y_label: "mode",
                series: vec![Series::solid("mode", &modes, colors::ACTUAL)],
            }],
            1,
        )?;
        let drawing = Drawing {
            model,
            samples,
            name: "The day",
            steps_completed: self.trajectory.impacts.len(),
        };
        let animation = robot::animation(&drawing, &self.settings.walking.boundaries, 10.0)?;
        let out = [
            ("summary.json".to_owned(), pretty_json("the summary", s)?),
            ("day_speed.svg".to_owned(), speed_svg),
            ("day_cop.svg".to_owned(), cop_svg),
            ("day_modes.svg".to_owned(), modes_svg),
            ("day_animation.svg".to_owned(), animation),
        ];
        Ok(files.write_texts(out)?)
    }
}
