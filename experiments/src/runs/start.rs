//! `start`: gait initiation, from standing to the shipped gait. The robot stands at rest in
//! the default posture (both feet flat, the centre of mass over the middle of the support
//! polygon; [`HybridSimulator::run_from_double_support_controlled`]: both feet checked, the
//! rear foot free to lift off once unloaded), stands for a while, then the standing controller
//! moves its posture along a minimum-jerk trajectory from rest to the posture and rates of the
//! gait's first configuration q₀ (its initial condition, the double support the gait begins
//! each step in) while the rear foot's load limit falls to zero
//! ([`StandingController::set_held_foot_limit`]) to `handover_load` (10 N), so that the rear
//! foot is nearly unloaded as the hip reaches the gait's speed. At the end of that trajectory
//! (the posture at q₀'s, the hip at q₀'s position, so that the first step's τ is the gait's
//! own) the walking controller takes over, its first step latched there, and its torques
//! lift the rear foot at once; it walks. (`handover_load = None`: the old rule, the limit
//! falling to zero and the plant's lift-off handing over; the standing QP then holds the
//! rear foot on its friction edge as its load vanishes, and in the slow gaits the plant finds
//! it slipping.) A gait whose own torques at q₀ press a resting foot (0.08 m/s's) starts with
//! `first_gait` (the next faster gait's first step), and so does a gait faster than the
//! initiation can accelerate the hip to in double support (0.20-0.32 m/s: a slower gait's
//! first step, `scripts/start-stop-speeds`). Every QP is also solved by Clarabel.
//! `docs/start/handover-search.txt` has the search behind these.
//!
//! Owns the run, what it measures (each phase's checks, when the rear foot lifted off, and
//! each step's distance from the gait's periodic start) and its files: `summary.json`,
//! `start_cop.svg` (both centres of pressure against their soles) and `start_steps.svg` (the
//! hip's speed, the rear foot's load).

use controller::biped::{
    BipedModel, BipedState, ContactWrench, Coordinates, Kinematics, StepContext, Torques, index,
};
use controller::standing::posture::balanced_posture;
use controller::standing::{
    GaitStart, InitiationSettings, StandingController, StandingParameters, StandingReport,
    StandingStatus,
};
use controller::walking::initial::initial_condition;
use controller::walking::{WalkingController, WalkingParameters};
use plant::{HybridSimulator, Outcome, SimulationSettings, Support, Trajectory};

use serde::Serialize;

use super::stand::{
    BothFeetCop, ClarabelAgreement, PerFoot, PostureValues, cop_margin, standing_status_index,
};
use super::stop::{WalkingAgreement, WalkingOracle, hip_speed, walking_status_index};
use crate::error::RunError;
use crate::output::{RunFiles, pretty_json};
use crate::plot::{Panel, Series, colors, panel_grid};

/// What a gait-initiation run does.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StartSettings {
    /// Standing at rest before the start, s.
    pub stand_time: f64,
    /// Then moving the hip back, rest to rest, to the ready posture, s: the hip
    /// 0.4 v T behind the gait's start (v the gait's hip speed there, T the initiation
    /// time), where a quintic to the gait's start and speed moves the hip only forward.
    pub ready_time: f64,
    /// The trajectory from rest to the gait's start, and the rear foot's unloading, s.
    pub initiation_time: f64,
    /// Steps to walk after the lift-off.
    pub steps: usize,
    /// The walking controller.
    pub walking: WalkingParameters,
    /// The standing controller.
    pub standing: StandingParameters,
    /// Hand the robot to the walking controller once the standing QP's rear-foot load falls
    /// below this, N (`None`: when the plant lets that foot lift off).
    pub lift_off_load: Option<f64>,
    /// The walking controller's first step begun on the outputs of its first tick, for this
    /// fraction of the gait's step time (0: none).
    pub first_step_transition: f64,
    /// Hand over at the end of the initiation trajectory (the posture at q₀'s, the hip at
    /// q₀'s position), the rear foot's load limit having fallen to this load, N, rather than
    /// to zero (`None`: the limit falls to zero and the plant's lift-off hands over).
    pub handover_load: Option<f64>,
    /// The first step's τ measured from q₀'s hip position (the gait's own τ = 0) rather than
    /// from the configuration at the handover.
    pub phase_from_q0: bool,
    /// The first step walked on this controller's gait (the initiation's target its q₀), the
    /// walk switching to `walking`'s gait at the first landing
    /// (`WalkingController::switch_gait_at`, the speed command's switch) with the desired
    /// outputs blending over `first_gait_transition` of its step time (`None`: every step on
    /// `walking`'s gait).
    pub first_gait: Option<WalkingParameters>,
    /// See `first_gait`.
    pub first_gait_transition: f64,
    /// Solve every QP with Clarabel too.
    pub cross_check: bool,
}

impl StartSettings {
    /// 0.5 s standing, 0.5 s to the ready posture, 0.7 s to the gait's start, six steps,
    /// every QP cross-checked; the standing QP's μ_k 0.7 rather than the plant's 0.8. Both
    /// from `scripts/start-search` (its output is `docs/start/search.txt`): the QP keeps the
    /// rear foot on the edge of its friction pyramid as its load falls, and with μ_k at the
    /// plant's μ the plant's wrench leaves the cone within a tick (by 1e-5 of the force) at
    /// three of the grid's seven initiation times; with 0.7 every time of the grid walks, and
    /// 0.7 s gives the front foot, which carries the walk, its largest centre-of-pressure
    /// margin.
    pub fn for_model(model: &BipedModel) -> Result<Self, RunError> {
        let mut standing = StandingParameters::for_model(model)?;
        standing.contact.friction = 0.7;
        Ok(Self {
            stand_time: 0.5,
            ready_time: 0.5,
            initiation_time: 0.7,
            steps: 6,
            walking: WalkingParameters::refit(),
            standing,
            lift_off_load: None,
            first_step_transition: 0.0,
            // Of 0.5-40 N, the least at which the start holds in both plants: in ours
            // (scripts/start-handover-search, docs/start/handover-search.txt) 0.08, 0.10 and
            // 0.12 m/s walk from 1 N (0.5 N: the rear foot slips in the unloading), and in
            // MuJoCo (scripts/start-handover-mujoco, docs/start/handover-mujoco.txt) the
            // start, 3 steps and the stop hold on both contacts from 10 N (below, the rear
            // foot's friction slack, (0.8 − μ_k) L, is less than the soft contact's: it
            // slides). Of those, 10 N also makes the torque jump at the handover least.
            handover_load: Some(10.0),
            phase_from_q0: false,
            first_gait: None,
            first_gait_transition: crate::runs::walk::speed::DEFAULT_TRANSITION,
            cross_check: true,
        })
    }
}

/// The double-support phases' figures.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct DoubleSupportPhase {
    /// Its duration, s (standing and initiation, to the lift-off).
    pub duration_s: f64,
    /// The worst centre-of-pressure margin of each foot, m (front: the stance foot of the
    /// coordinates; rear: the foot that lifts).
    pub worst_cop_margin_m: PerFoot,
    /// The largest |F^fx|/F^fz of each foot.
    pub max_friction_ratio: PerFoot,
    /// The rear foot's least friction slack μ F^fz − |F^fx| (μ the ground's), N, over every
    /// sample that holds it (at any load: what the plant's slip check measures).
    pub rear_friction_slack_n: f64,
    /// The smallest F^fz of the front foot, N, and the rear foot's load at the start of the
    /// unloading, N.
    pub normal_force_n: PerFoot,
    /// Ticks solved, solved without torque bounds, held; the most QP iterations.
    pub ticks: [usize; 3],
    /// The most QP iterations of a tick.
    pub max_iterations: u32,
    /// qp-lite against Clarabel.
    pub clarabel: Option<ClarabelAgreement>,
}

/// One walking step after the lift-off.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct StartStep {
    /// Its duration, s.
    pub duration_s: f64,
    /// Its length (the landing ankle ahead of the stance ankle), m.
    pub length_m: f64,
    /// The largest |q⁺ − q⁺*| over the joints after its landing, rad: the distance from the
    /// gait's limit cycle, q⁺* the shipped walk's state after its tenth landing from q₀.
    pub joint_error_rad: f64,
    /// The largest |q̇⁺ − q̇⁺*| over the joints after its landing, rad/s.
    pub rate_error_radps: f64,
    /// The stance foot's worst centre-of-pressure margin, m.
    pub worst_cop_margin_m: f64,
    /// The largest |F^fx|/F^fz.
    pub max_friction_ratio: f64,
    /// The landing impulse's |Λx|/Λz and centre-of-pressure margin (m).
    pub impact_friction_ratio: f64,
    /// m.
    pub impact_cop_margin_m: f64,
}

/// What a gait-initiation run measured.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct StartSummary {
    /// `completed`, or the failure's name.
    pub outcome: String,
    /// The failure, in words.
    pub failure: Option<String>,
    /// When the rear foot lifted off, s (`None`: it did not).
    pub lift_off_s: Option<f64>,
    /// The hip's speed at the lift-off, m/s, and the gait's at q₀.
    pub hip_speed_mps: [f64; 2],
    /// The posture the robot stood in, the ready posture, and the gait's start's.
    pub postures: [PostureValues; 3],
    /// Standing and initiation.
    pub double_support: DoubleSupportPhase,
    /// The steps walked after the lift-off.
    pub steps: Vec<StartStep>,
    /// For comparison, the shipped walk's own distance from the limit cycle after each of its
    /// landings from the gait's initial condition: [rad, rad/s] per step.
    pub shipped_walk_errors: Vec<[f64; 2]>,
    /// The walking ticks: solved, solved without barriers, held; the most iterations.
    pub walking_ticks: [usize; 3],
    /// The most QP iterations of a walking tick.
    pub walking_max_iterations: u32,
    /// qp-lite against Clarabel on the walking QPs.
    pub walking_clarabel: Option<WalkingAgreement>,
    /// The handover to the walking controller.
    pub handover: Option<Handover>,
}

/// The handover to the walking controller, at its first tick.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Handover {
    /// The standing QP's rear-foot load on its last tick, N.
    pub standing_rear_load_n: f64,
    /// The rear foot's wrench (F^fx, F^fz, F^my; N, N, N·m) were the plant to hold it flat
    /// under the walking controller's first torques: F^fz < 0 pulls it off the ground (the
    /// plant's lift-off), F^fz > 0 presses it.
    pub walking_rear_wrench: [f64; 3],
    /// max_j |u_j(first walking tick) − u_j(last standing tick)|, N·m.
    pub torque_jump_nm: f64,
}

/// A gait-initiation run.
pub struct StartRun {
    /// What it ran.
    pub settings: StartSettings,
    /// The plant's record.
    pub trajectory: Trajectory,
    /// What it measured.
    pub summary: StartSummary,
}

/// The double-support half of a start on the plant's state: the standing controller and the
/// initiation's plan ([`controller::standing::Initiation`]: standing in the balanced posture,
/// moving the hip back to the ready posture, then the trajectory to the gait's start while the
/// rear foot's load limit falls), every tick's standing QP counted, and cross-checked by
/// Clarabel if asked. [`crate::runs::day`] runs the same half.
pub struct Initiation {
    controller: StandingController,
    plan: controller::standing::Initiation,
    cross_check: bool,
    /// The state standing still in the balanced posture (both feet flat).
    initial: BipedState,
    handed_over: bool,
    /// The last tick's torques, its report, and where it counted (0 solved, 1 without
    /// torque bounds, 2 held or its set-point refused).
    last_torques: Torques,
    last_report: Option<StandingReport>,
    last_status: usize,
    counts: DoubleSupportCounts,
}

impl Initiation {
    /// The start of `settings` into its first step's gait (`first_gait`'s, else
    /// `walking`'s), from `t` = 0.
    pub fn new(model: &BipedModel, settings: &StartSettings) -> Result<Self, RunError> {
        controller::ParameterError::require_non_negative("stand_time", settings.stand_time)?;
        let initiation = InitiationSettings {
            ready_time: settings.ready_time,
            initiation_time: settings.initiation_time,
            handover_load: settings.handover_load,
            lift_off_load: settings.lift_off_load,
        };
        initiation.validate()?;
        let gait = &settings
            .first_gait
            .as_ref()
            .unwrap_or(&settings.walking)
            .gait;
        let start = GaitStart::new(model, gait)?;
        let balanced = balanced_posture(model, gait)?;
        Ok(Self {
            controller: StandingController::new(*model, settings.standing)?,
            plan: controller::standing::Initiation::new(
                &start,
                balanced.posture,
                settings.stand_time,
                &initiation,
            )?,
            cross_check: settings.cross_check,
            initial: BipedState {
                q: balanced.q,
                qd: Coordinates::zeros(),
            },
            handed_over: false,
            last_torques: Torques::zeros(),
            last_report: None,
            last_status: 2,
            counts: DoubleSupportCounts::default(),
        })
    }

    /// The last tick's report, if there was one.
    #[must_use]
    pub fn last_report(&self) -> Option<&StandingReport> {
        self.last_report.as_ref()
    }

    /// Where the last tick counted: 0 solved, 1 solved without torque bounds, 2 held (or its
    /// set-point refused).
    #[must_use]
    pub fn last_status(&self) -> usize {
        self.last_status
    }

    /// Whether the last tick handed the robot to the walking controller: the next tick
    /// walks (never, under the plant's lift-off rule: the plant's lift-off does).
    #[must_use]
    pub fn handed_over(&self) -> bool {
        self.handed_over
    }

    /// What the handover was, on the walking controller's first tick in `x` with `torques`.
    #[must_use]
    pub fn handover(&self, model: &BipedModel, x: &BipedState, torques: &Torques) -> Handover {
        let k = Kinematics::new(&x.q, &x.qd);
        let held = plant::double_support::both_feet_dynamics(
            model,
            &k,
            torques,
            None,
            plant::FootHold::Flat,
        )
        .map_or([f64::NAN; 3], |b| {
            [b.held.horizontal, b.held.vertical, b.held.moment]
        });
        Handover {
            standing_rear_load_n: self.plan.last_held_load(),
            walking_rear_wrench: held,
            torque_jump_nm: (torques - self.last_torques).amax(),
        }
    }

    /// The state the start begins in: at rest in the balanced posture.
    #[must_use]
    pub fn initial_state(&self) -> BipedState {
        self.initial
    }

    /// When the initiation (the trajectory to the gait's start) begins, s.
    #[must_use]
    pub fn initiation_start(&self) -> f64 {
        self.plan.initiation_start()
    }

    /// One tick at `t` in `x`, both feet down: the standing controller's torques.
    pub fn tick(&mut self, t: f64, x: &BipedState) -> Torques {
        let (core, qp) = self.controller.parts_mut();
        let tick = self.plan.tick(core, qp, t, x);
        let report = tick.report;
        let counts = &mut self.counts;
        let status = if tick.reference_accepted {
            standing_status_index(report.status)
        } else {
            2
        };
        counts.ticks[status] += 1;
        self.last_status = status;
        counts.max_iterations = counts.max_iterations.max(report.qp_iterations);
        self.handed_over = tick.handed_over;
        self.last_torques = report.torques;
        self.last_report = Some(report);
        if self.cross_check && !matches!(report.status, StandingStatus::Held(_)) {
            counts
                .clarabel
                .check(self.controller.last_problem(), &report);
        }
        report.torques
    }

    /// The ticks it ran: solved, solved without torque bounds, held; the most QP iterations;
    /// qp-lite against Clarabel.
    #[must_use]
    pub fn ticks(&self) -> ([usize; 3], u32, ClarabelAgreement) {
        (
            self.counts.ticks,
            self.counts.max_iterations,
            self.counts.clarabel,
        )
    }
}

/// Stands, starts and walks `model` as `settings` say.
pub fn run(model: &BipedModel, settings: &StartSettings) -> Result<StartRun, RunError> {
    let mut initiation = Initiation::new(model, settings)?;
    // The gait of the first step: the initiation ends at its q₀.
    let first = settings.first_gait.as_ref().unwrap_or(&settings.walking);
    let gait = &first.gait;
    let q0 = initial_condition(model, gait)?;
    let start_state = BipedState { q: q0.q, qd: q0.qd };
    let (cycle, shipped_errors) = periodic_start(model, settings)?;
    let duration = settings.stand_time
        + settings.ready_time
        + settings.initiation_time
        + settings.steps as f64 * 2.0 * gait.step_time
        + 0.5;
    let mut plant_settings = SimulationSettings::for_model(model, duration);
    plant_settings.max_steps = Some(settings.steps);
    let simulator = HybridSimulator::new(*model, plant_settings)?;
    let mut walking = WalkingController::new(*model, *first)?;
    // The first step on `first_gait`, switching to the gait at the first landing; or the
    // first step begun on the outputs of its first tick (an experiment).
    let p = &settings.walking;
    if settings.first_gait.is_some() {
        walking.switch_gait_at(
            1,
            &p.gait,
            &p.boundaries,
            &p.barriers,
            settings.first_gait_transition,
        )?;
    } else if settings.first_step_transition > 0.0 {
        walking.switch_gait_at(
            0,
            &p.gait,
            &p.boundaries,
            &p.barriers,
            settings.first_step_transition,
        )?;
    }
    let mut oracle = WalkingOracle {
        enabled: settings.cross_check,
        ..WalkingOracle::default()
    };
    let mut walking_ticks = [0_usize; 3];
    let mut walking_iterations = 0_u32;
    let mut first_step: Option<StepContext> = None;
    let mut handover = None;
    let first_configuration = |q: &Coordinates| if settings.phase_from_q0 { q0.q } else { *q };
    let trajectory = simulator.run_from_double_support_controlled(
        initiation.initial_state(),
        |t, x, context, support, _| {
            if support != Support::Single && first_step.is_none() {
                let u = initiation.tick(t, x);
                if initiation.handed_over() {
                    first_step = Some(StepContext {
                        step: 0,
                        started_at: t,
                        start_configuration: first_configuration(&x.q),
                    });
                }
                return u;
            }
            // Walking: the first step latched at the lift-off, then the plant's steps.
            let step = if context.step == 0 {
                *first_step.get_or_insert(StepContext {
                    step: 0,
                    started_at: t,
                    start_configuration: first_configuration(&x.q),
                })
            } else {
                *context
            };
            let report = walking.update_observed(x, &step, &mut oracle);
            handover.get_or_insert_with(|| initiation.handover(model, x, &report.torques));
            walking_ticks[walking_status_index(report.status)] += 1;
            walking_iterations = walking_iterations.max(report.qp_iterations);
            report.torques
        },
    );
    let lift_off = first_step.map(|s| s.started_at);
    let mut summary = summarise(
        model,
        settings,
        &trajectory,
        lift_off,
        &start_state,
        &cycle,
        &initiation,
        shipped_errors,
        (walking_ticks, walking_iterations, oracle.agreement),
    );
    summary.handover = handover;
    Ok(StartRun {
        settings: *settings,
        trajectory,
        summary,
    })
}

/// The limit cycle's state just after a landing: the shipped walk's (the walking controller
/// on the plant's state from the gait's initial condition) after its tenth.
fn periodic_start(
    model: &BipedModel,
    settings: &StartSettings,
) -> Result<(BipedState, Vec<[f64; 2]>), RunError> {
    let q0 = initial_condition(model, &settings.walking.gait)?;
    let mut plant =
        SimulationSettings::for_model(model, 10.0 * 2.0 * settings.walking.gait.step_time);
    plant.max_steps = Some(10);
    let simulator = HybridSimulator::new(*model, plant)?;
    let mut walking = WalkingController::new(*model, settings.walking)?;
    let walked = simulator
        .run_controlled(BipedState { q: q0.q, qd: q0.qd }, |_, x, context, _, _| {
            walking.update(x, context).torques
        });
    let cycle = walked
        .impacts
        .last()
        .map_or(BipedState { q: q0.q, qd: q0.qd }, |i| i.after);
    let errors = walked
        .impacts
        .iter()
        .take(settings.steps)
        .map(|i| distance(&i.after, &cycle))
        .collect();
    Ok((cycle, errors))
}

/// The largest joint-angle and joint-rate differences of two states, rad and rad/s.
fn distance(a: &BipedState, b: &BipedState) -> [f64; 2] {
    let joints = index::JOINT_START..controller::biped::DOF;
    [
        joints
            .clone()
            .map(|i| (a.q[i] - b.q[i]).abs())
            .fold(0.0, f64::max),
        joints
            .map(|i| (a.qd[i] - b.qd[i]).abs())
            .fold(0.0, f64::max),
    ]
}

#[derive(Default)]
struct DoubleSupportCounts {
    ticks: [usize; 3],
    max_iterations: u32,
    clarabel: ClarabelAgreement,
}

#[allow(clippy::too_many_arguments)]
fn summarise(
    model: &BipedModel,
    settings: &StartSettings,
    trajectory: &Trajectory,
    lift_off: Option<f64>,
    start: &BipedState,
    cycle: &BipedState,
    initiation: &Initiation,
    shipped_walk_errors: Vec<[f64; 2]>,
    (walking_ticks, walking_max_iterations, walking_clarabel): ([usize; 3], u32, WalkingAgreement),
) -> StartSummary {
    let foot = model.parameters().foot;
    let end_double = lift_off.unwrap_or(trajectory.end_time);
    let mut worst = PerFoot {
        stance: f64::INFINITY,
        held: f64::INFINITY,
    };
    let mut friction = PerFoot::default();
    let mut front_normal = f64::INFINITY;
    let mut slack = f64::INFINITY;
    let ground_friction = SimulationSettings::for_model(model, 1.0).friction;
    for s in trajectory.samples.iter().filter(|s| s.t < end_double) {
        worst.stance = worst.stance.min(cop_margin(&s.wrench, &foot));
        friction.stance = friction
            .stance
            .max(s.wrench.horizontal.abs() / s.wrench.vertical);
        front_normal = front_normal.min(s.wrench.vertical);
        if let Some(w) = s.held_foot_wrench {
            slack = slack.min(ground_friction * w.vertical - w.horizontal.abs());
        }
        // The rear foot's centre of pressure means something only while it bears weight.
        if let Some(w) = s.held_foot_wrench.filter(|w| w.vertical > 1.0) {
            worst.held = worst.held.min(cop_margin(&w, &foot));
            friction.held = friction.held.max(w.horizontal.abs() / w.vertical);
        }
    }
    let mut steps = Vec::new();
    let mut begun = lift_off.unwrap_or(f64::NAN);
    for impact in &trajectory.impacts {
        let samples = trajectory
            .samples
            .iter()
            .filter(|s| s.t >= begun && s.t < impact.t);
        let mut step = StartStep {
            duration_s: impact.t - begun,
            length_m: impact.after.q[index::PX] - impact.before.q[index::PX],
            joint_error_rad: distance(&impact.after, cycle)[0],
            rate_error_radps: distance(&impact.after, cycle)[1],
            worst_cop_margin_m: f64::INFINITY,
            max_friction_ratio: 0.0,
            impact_friction_ratio: impact.impulse[0].abs() / impact.impulse[1],
            impact_cop_margin_m: cop_margin(
                &ContactWrench {
                    horizontal: impact.impulse[0],
                    vertical: impact.impulse[1],
                    moment: impact.impulse[2],
                },
                &foot,
            ),
        };
        for s in samples {
            step.worst_cop_margin_m = step.worst_cop_margin_m.min(cop_margin(&s.wrench, &foot));
            step.max_friction_ratio = step
                .max_friction_ratio
                .max(s.wrench.horizontal.abs() / s.wrench.vertical);
        }
        steps.push(step);
        begun = impact.t;
    }
    let (outcome, failure) = match &trajectory.outcome {
        Outcome::Completed => ("completed".to_owned(), None),
        Outcome::Failed(f) => (f.kind.name().to_owned(), Some(f.to_string())),
    };
    let at_lift_off = lift_off
        .and_then(|t| trajectory.samples.iter().find(|s| s.t >= t))
        .map_or(f64::NAN, |s| hip_speed(model, &s.state));
    StartSummary {
        outcome,
        failure,
        lift_off_s: lift_off,
        hip_speed_mps: [at_lift_off, hip_speed(model, start)],
        postures: [
            PostureValues::from_array(initiation.plan.hold().outputs()),
            PostureValues::from_array(initiation.plan.ready().outputs()),
            PostureValues::from_array(initiation.plan.target()),
        ],
        double_support: DoubleSupportPhase {
            duration_s: end_double,
            worst_cop_margin_m: worst,
            max_friction_ratio: friction,
            rear_friction_slack_n: slack,
            normal_force_n: PerFoot {
                stance: front_normal,
                held: initiation.plan.unloading_from().unwrap_or(f64::NAN),
            },
            ticks: initiation.counts.ticks,
            max_iterations: initiation.counts.max_iterations,
            clarabel: settings.cross_check.then_some(initiation.counts.clarabel),
        },
        steps,
        shipped_walk_errors,
        walking_ticks,
        walking_max_iterations,
        walking_clarabel: settings.cross_check.then_some(walking_clarabel),
        handover: None,
    }
}

impl StartRun {
    /// Writes `summary.json`, `start_cop.svg` and `start_steps.svg` into `files`; returns
    /// their names.
    pub fn write(&self, model: &BipedModel, files: &mut RunFiles) -> Result<Vec<String>, RunError> {
        let foot = model.parameters().foot;
        let samples = &self.trajectory.samples;
        let end = samples.last().map_or(0.0, |s| s.t);
        let cop = BothFeetCop::new(samples, &foot, end, Some(1.0), None);
        let cop_svg = panel_grid(
            "Gait initiation: the centres of pressure on their soles",
            &cop.panels([
                "stance foot",
                "the other foot, while it bears weight (> 1 N)",
            ]),
            1,
        )?;
        let speed: Vec<(f64, f64)> = samples
            .iter()
            .map(|s| (s.t, hip_speed(model, &s.state)))
            .collect();
        let load: Vec<(f64, f64)> = samples
            .iter()
            .map(|s| (s.t, s.held_foot_wrench.map_or(0.0, |w| w.vertical)))
            .collect();
        let steps_svg = panel_grid(
            "Gait initiation: the hip's speed and the rear foot's load",
            &[
                Panel {
                    title: "hip speed".to_owned(),
                    x_label: "t (s)",
                    y_label: "|v_hip| (m/s)",
                    series: vec![Series::solid("hip speed", &speed, colors::ACTUAL)],
                },
                Panel {
                    title: "the other foot's normal force".to_owned(),
                    x_label: "t (s)",
                    y_label: "F^fz (N)",
                    series: vec![Series::solid("normal force", &load, colors::ACTUAL)],
                },
            ],
            1,
        )?;
        let out = [
            (
                "summary.json".to_owned(),
                pretty_json("the summary", &self.summary)?,
            ),
            ("start_cop.svg".to_owned(), cop_svg),
            ("start_steps.svg".to_owned(), steps_svg),
        ];
        Ok(files.write_texts(out)?)
    }
}
