//! The walking run, the project's main job: the [`WalkingController`] on the hybrid
//! simulator from the thesis's initial condition, every QP also solved by Clarabel, and the
//! run written out as `summary.json`, a per-tick CSV and the thesis's figures (5.1 outputs,
//! 5.2 torques, 5.3 outputs inside their CBF boundaries) plus the centre of pressure
//! against the sole's edges and the relaxations.
//!
//! Owns the run's settings, the per-tick record, the per-step figures and the summary. The
//! walk counts only if the simulator's physical checks held on every tick and impact; the
//! summary's `failure` says which did not.

use std::fmt::Write as _;

use controller::biped::{
    BipedModel, BipedParameters, BipedState, Coordinates, JOINTS, Kinematics, StepContext,
    TorqueController, Torques, index, output,
};
use controller::walking::initial::{InitialCondition, initial_condition};
use controller::walking::layout::{Barrier, variable};
use controller::walking::{
    ControlMode, Fault, TickObserver, TickReport, TickStatus, WalkingController, WalkingParameters,
    WalkingQp, WalkingSolution,
};
use indicatif::{ProgressBar, ProgressStyle};
use qp_oracle::relative_difference;
use serde::Serialize;
use serde_json::{Value, json};

use crate::config::Config;
use crate::error::RunError;
use crate::output::OutputDir;
use crate::plot::{Panel, Series, colors, line_plot, panel_grid};
use plant::{
    ControlClock, GroundStep, HybridSimulator, Outcome, Push, Sensed, Sensing, SimulationSettings,
    Trajectory,
};
use qp_oracle::{self as oracle, OracleStatus};

/// A parameter that differs from the thesis, and why.
#[derive(Clone, Debug, Serialize)]
pub struct Change {
    /// Its name.
    pub name: String,
    /// The thesis's value (or "not given").
    pub thesis: String,
    /// The value used.
    pub used: String,
    /// Why.
    pub why: String,
}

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
    /// What differs from the thesis, and why.
    pub changed_from_thesis: Vec<Change>,
    /// How the plant and the sensors differ from what the controller assumes (nothing, by
    /// default; the robustness sweep sets it).
    pub perturbation: Perturbation,
    /// The state to start from instead of the gait's initial condition (stance foot flat at
    /// the origin), e.g. one off the limit cycle.
    pub start: Option<BipedState>,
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
    /// A step up or down of the ground.
    pub ground_step: Option<GroundStep>,
}

impl Perturbation {
    /// The world exactly as the controller assumes it.
    pub const NONE: Self = Self {
        plant_model: None,
        sensing: Sensing::PERFECT,
        push: None,
        ground_step: None,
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
            changed_from_thesis: thesis_changes(&controller),
            perturbation: Perturbation::NONE,
            start: None,
        }
    }

    /// The settings a configuration file describes (validated), with the cross-check on and
    /// the changes from the thesis worked out by comparing it with the thesis's own file.
    pub fn from_config(config: &Config) -> Result<Self, controller::SetupError> {
        let (controller, model, clock) = config.build()?;
        let mut changed_from_thesis = thesis_changes(&controller);
        changed_from_thesis.extend(differences(&Config::thesis(), config));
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
            changed_from_thesis,
            perturbation: Perturbation::NONE,
            start: None,
        })
    }

    /// The README's main job: the compiled-in default configuration.
    #[must_use]
    pub fn main_job() -> Self {
        // The compiled-in configuration is validated by the config tests.
        Self::from_config(&Config::default()).unwrap_or_else(|_| Self::thesis())
    }

    /// The same settings with the CBFs dropped: the CLF-QP (4.33) from the same start.
    #[must_use]
    pub fn without_barriers(mut self) -> Self {
        self.controller.mode = ControlMode::ClfQp;
        self.name.push_str("-no-cbf");
        self
    }

    /// Longest simulated time: three nominal steps per step asked for, and a second.
    #[must_use]
    pub fn duration(&self) -> f64 {
        self.steps as f64 * 3.0 * self.controller.gait.step_time + 1.0
    }
}

/// Every field of `config` whose value differs from `thesis`, as "section.key".
fn differences(thesis: &Config, config: &Config) -> Vec<Change> {
    let (Ok(toml::Value::Table(a)), Ok(toml::Value::Table(b))) =
        (toml::Value::try_from(thesis), toml::Value::try_from(config))
    else {
        return Vec::new();
    };
    let mut changes = Vec::new();
    for (section, values) in &b {
        let (Some(toml::Value::Table(theirs)), toml::Value::Table(ours)) = (a.get(section), values)
        else {
            continue;
        };
        for (key, value) in ours {
            if theirs.get(key) != Some(value) {
                changes.push(Change {
                    name: format!("{section}.{key}"),
                    thesis: theirs.get(key).map_or("-".into(), ToString::to_string),
                    used: value.to_string(),
                    why: "set by the configuration file (see its header)".into(),
                });
            }
        }
    }
    changes
}

/// What differs from the thesis in the thesis rung itself: the values it does not give and
/// the two it gives but cannot be used as printed.
#[must_use]
pub fn thesis_changes(p: &WalkingParameters) -> Vec<Change> {
    vec![
        Change {
            name: "model".into(),
            thesis: "AMBER2 (masses, lengths, inertias not published)".into(),
            used: "AMBER3 flat-foot data (KennethChao/Amber3_FlatFeet)".into(),
            why: "AMBER2's numbers are not public; AMBER3 has its joint layout".into(),
        },
        Change {
            name: "q0, qdot0".into(),
            thesis: "(0.2707, 0.1569, -0.3525, 0.2056, 0.3370, -0.4675)".into(),
            used: "recomputed by the thesis's procedure (section 5)".into(),
            why: "the printed q0 leaves this model's swing foot 4.3 mm under the ground".into(),
        },
        Change {
            name: "contact.friction (mu_k)".into(),
            thesis: "1000".into(),
            used: format!("{}", p.contact.friction),
            why: "1000 switches friction off; 0.8 is the plant's ground".into(),
        },
        Change {
            name: "barriers.v_max".into(),
            thesis: "not given".into(),
            used: format!("{} m/s (1.5 v_hip)", p.barriers.v_max),
            why: "CBF1 needs a bound; half as fast again as the desired speed".into(),
        },
        Change {
            name: "clf.epsilon, clf.state_weight (Q)".into(),
            thesis: "not given".into(),
            used: format!(
                "epsilon = {}, Q = {:?} I",
                p.clf.res_clf.epsilon, p.clf.state_weight
            ),
            why: "RES-CLF defaults of the CLF literature (Ames et al. 2014)".into(),
        },
        Change {
            name: "contact.cop_margin".into(),
            thesis: "strict inequality".into(),
            used: format!("{} m", p.contact.cop_margin),
            why: "strict inequalities become <= with a stated margin".into(),
        },
        Change {
            name: "contact.min_normal_force".into(),
            thesis: "not given (the friction rows allow F^fz = 0)".into(),
            used: format!(
                "{} N, checked on each solved QP",
                p.contact.min_normal_force
            ),
            why: "F^fz = 0 is the stance foot lifting off: the tick holds instead".into(),
        },
    ]
}

/// The Clarabel comparison of one QP solve.
#[derive(Clone, Debug, PartialEq)]
pub struct QpCheck {
    /// ‖ū_qp-lite − ū_Clarabel‖∞/(1 + ‖ū_Clarabel‖∞) when both solved.
    pub deviation: Option<f64>,
    /// Whether both reported the same verdict (solved, or infeasible); `None` when Clarabel
    /// reached no verdict at either tolerance (e.g. `InsufficientProgress`), so there is
    /// nothing to agree with.
    pub statuses_agree: Option<bool>,
    /// Clarabel at its 1e-13 reference tolerances did not certify, and the comparison is
    /// with its default 1e-8 tolerances.
    pub reference_failed: bool,
    /// The QP and both answers, kept when the two disagree (in status, or by more than
    /// [`AGREEMENT`] in ū) so that each exception can be examined.
    pub exception: Option<Box<QpException>>,
}

/// How closely qp-lite's ū must agree with Clarabel's (relative, ∞-norm).
pub const AGREEMENT: f64 = 1e-6;

/// A QP on which qp-lite and Clarabel disagree, with what each said.
#[derive(Clone, Debug, PartialEq)]
pub struct QpException {
    /// The problem.
    pub problem: WalkingQp,
    /// qp-lite's status and x.
    pub qp_lite: (qp_lite::Status, Vec<f64>),
    /// qp-lite's worst relative KKT residual at its x.
    pub qp_lite_kkt: f64,
    /// qp-lite's objective.
    pub qp_lite_objective: f64,
    /// Clarabel's status and x.
    pub clarabel: (String, Vec<f64>),
    /// Clarabel's objective.
    pub clarabel_objective: f64,
}

/// Solves every QP the controller solves with Clarabel too, and keeps them if asked.
#[derive(Default)]
struct ClarabelObserver {
    cross_check: bool,
    checks: Vec<QpCheck>,
    recorded: Option<Vec<WalkingQp>>,
}

impl TickObserver for ClarabelObserver {
    fn qp_solved(&mut self, problem: &WalkingQp, solution: &WalkingSolution) {
        if let Some(recorded) = &mut self.recorded {
            recorded.push(*problem);
        }
        if !self.cross_check {
            return;
        }
        let mut reference = oracle::solve(problem, oracle::reference_settings());
        let mut reference_failed = false;
        if reference.status == OracleStatus::Failed {
            reference_failed = true;
            reference = oracle::solve(problem, oracle::default_settings());
        }
        let ours_solved = solution.status.is_solved();
        let deviation = (ours_solved && reference.status == OracleStatus::Solved).then(|| {
            let inputs = variable::INPUTS;
            relative_difference(&solution.x[inputs.clone()], &reference.x[inputs])
        });
        let statuses_agree = match reference.status {
            OracleStatus::Solved => Some(ours_solved),
            OracleStatus::Infeasible => {
                Some(matches!(solution.status, qp_lite::Status::Infeasible(_)))
            }
            OracleStatus::Failed => None,
        };
        let exception = (statuses_agree != Some(true) || deviation.is_some_and(|d| d > AGREEMENT))
            .then(|| {
                let kkt = qp_lite::KktResiduals::evaluate(
                    problem,
                    &solution.x,
                    &solution.eq_multipliers,
                    &solution.ineq_multipliers,
                );
                Box::new(QpException {
                    problem: *problem,
                    qp_lite: (solution.status, solution.x.to_vec()),
                    qp_lite_kkt: kkt.worst(),
                    qp_lite_objective: solution.objective,
                    clarabel: (format!("{:?}", reference.raw_status), reference.x.clone()),
                    clarabel_objective: reference.objective,
                })
            });
        self.checks.push(QpCheck {
            deviation,
            statuses_agree,
            reference_failed,
            exception,
        });
    }
}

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
    pub checks: Vec<QpCheck>,
}

/// The controller, recording every tick; `apply` turns each tick's record into the torques
/// the plant gets.
struct Recorder<A> {
    controller: WalkingController,
    cross_check: bool,
    ticks: Vec<TickLog>,
    qps: Option<Vec<WalkingQp>>,
    progress: Option<ProgressBar>,
    apply: A,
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

/// One step's figures.
#[derive(Clone, Debug, Serialize)]
pub struct StepSummary {
    /// Step number (0 first).
    pub step: usize,
    /// From its start to its impact, s.
    pub duration_s: f64,
    /// Swing ankle ahead of the stance ankle at the impact, m.
    pub length_m: f64,
    /// length / duration, m/s.
    pub speed_mps: f64,
    /// Smallest and largest centre of pressure, m ahead of the ankle.
    pub cop_min_m: f64,
    /// See `cop_min_m`.
    pub cop_max_m: f64,
    /// Smallest F^fz, N.
    pub min_normal_force_n: f64,
    /// Largest |F^fx|/F^fz.
    pub max_friction_ratio: f64,
    /// |Λx|/Λz of the impact impulse.
    pub impact_friction_ratio: f64,
    /// Λz, N·s.
    pub impact_normal_impulse: f64,
    /// Lowest point of the swing sole above the ground between 10 % and 90 % of the step, m.
    pub min_swing_clearance_m: f64,
    /// Largest |u_j| per joint (θ_sa … θ_nsa), N·m.
    pub peak_torque_nm: [f64; JOINTS],
}

/// The figures of a whole walk, as written to `summary.json`.
#[derive(Clone, Debug, Serialize)]
pub struct WalkSummary {
    /// The configuration's name.
    pub name: String,
    /// "CLF-CBF-QP" or "CLF-QP".
    pub controller: &'static str,
    /// Steps asked for.
    pub steps_requested: usize,
    /// Impacts reached.
    pub steps_completed: usize,
    /// Simulated time, s.
    pub duration_s: f64,
    /// null, or the failure the physics named.
    pub failure: Option<Value>,
    /// Smallest h − k of each CBF over the run (negative: its safe set was left).
    pub min_cbf_margin: Value,
    /// Largest relative difference in ū between qp-lite and Clarabel over every QP.
    pub max_qp_deviation_vs_clarabel: Option<f64>,
    /// What the Clarabel comparison covered.
    pub clarabel: Value,
    /// Most active-set changes in one tick.
    pub max_qp_iterations: u32,
    /// Ticks whose CLF-CBF-QP was not solved (the barriers then gave way, or neither QP
    /// solved and the torques were held).
    pub infeasible_ticks: usize,
    /// Ticks by status.
    pub tick_statuses: Value,
    /// Ticks on which each barrier's row was in the QP (enforced).
    pub cbf_active_ticks: Value,
    /// Ticks on which each barrier's row was binding (in the solution's active set).
    pub cbf_binding_ticks: Value,
    /// Largest relaxation δ₁, δ₂, δ₃.
    pub max_relaxation: [f64; 3],
    /// The six joint angles of q0, θ_sa … θ_nsa.
    pub q0: [f64; JOINTS],
    /// The six joint rates of q̇0.
    pub qdot0: [f64; JOINTS],
    /// Every value used.
    pub parameters: Value,
    /// What differs from the thesis, and why.
    pub changed_from_thesis: Vec<Change>,
    /// One entry per completed step.
    pub steps: Vec<StepSummary>,
    /// What a run adds to the walk's own figures (the host-in-the-loop run's comparison
    /// with the host); empty for `walk`, and then absent from `summary.json`.
    #[serde(flatten)]
    pub extra: serde_json::Map<String, Value>,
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
    run_with(settings, |log| log.report.torques)
}

/// Runs the walk with the plant's torques chosen by `apply` from each tick's record, as the
/// host's controller made it (and `apply` may amend the record): [`run`] applies the host
/// controller's own torques; the host-in-the-loop run (`runs::hil`) sends the tick to the
/// firmware and applies the firmware's.
pub fn run_with(
    settings: &WalkSettings,
    apply: impl FnMut(&mut TickLog) -> Torques,
) -> Result<WalkRun, RunError> {
    let model = BipedModel::new(settings.model)?;
    let controller = WalkingController::new(model, settings.controller)?;
    let initial = initial_condition(&model, &settings.controller.gait).map_err(|e| {
        RunError::Parameter(controller::ParameterError {
            name: "gait",
            value: f64::NAN,
            requirement: match e {
                controller::walking::initial::InitialConditionError::Singular => {
                    "an initial condition (the thesis's procedure met a singular Jacobian)"
                }
                _ => "an initial condition (the thesis's procedure did not converge)",
            },
        })
    })?;
    let perturbation = &settings.perturbation;
    let plant = match perturbation.plant_model {
        Some(parameters) => BipedModel::new(parameters)?,
        None => model,
    };
    let mut simulation = SimulationSettings::for_model(&plant, settings.duration());
    simulation.clock = settings.clock;
    simulation.max_steps = Some(settings.steps);
    simulation.resample_at_impact = settings.resample_at_impact;
    simulation.push = perturbation.push;
    simulation.ground_step = perturbation.ground_step;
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
    let recorder = Recorder {
        controller,
        cross_check: settings.cross_check,
        ticks: Vec::new(),
        qps: settings.record_qps.then(Vec::new),
        progress,
        apply,
    };
    let mut sensed = Sensed::new(recorder, perturbation.sensing);
    let start = settings.start.unwrap_or(BipedState {
        q: initial.q,
        qd: initial.qd,
    });
    let trajectory = simulator.run(&mut sensed, start);
    let recorder = sensed.into_inner();
    if let Some(bar) = &recorder.progress {
        bar.set_position(trajectory.impacts.len() as u64);
        bar.finish();
    }
    // The summary's q0 and q̇0 are where the walk started.
    let started = InitialCondition {
        q: start.q,
        qd: start.qd,
        ..initial
    };
    let summary = summarise(settings, &model, &started, &trajectory, &recorder.ticks);
    Ok(WalkRun {
        settings: settings.clone(),
        model,
        initial,
        trajectory,
        ticks: recorder.ticks,
        qps: recorder.qps.unwrap_or_default(),
        summary,
    })
}

fn joints(q: &Coordinates) -> [f64; JOINTS] {
    core::array::from_fn(|i| q[index::JOINT_START + i])
}

fn parameters_json(settings: &WalkSettings) -> Value {
    let p = &settings.controller;
    let m = &settings.model;
    let gait = &p.gait;
    let alpha = |i: usize| gait.outputs[i].alpha.to_vec();
    json!({
        "model": {
            "name": "AMBER3 flat-foot data (stand-in for AMBER2)",
            "foot": { "mass": m.foot.mass, "toe": m.foot.toe, "heel": m.foot.heel,
                      "ankle_height": m.foot.ankle_height, "com_forward": m.foot.com_forward,
                      "com_below_ankle": m.foot.com_below_ankle, "inertia": m.foot.inertia },
            "calf": { "mass": m.calf.mass, "length": m.calf.length,
                      "com_from_lower_joint": m.calf.com_from_lower_joint, "inertia": m.calf.inertia },
            "thigh": { "mass": m.thigh.mass, "length": m.thigh.length,
                       "com_from_lower_joint": m.thigh.com_from_lower_joint, "inertia": m.thigh.inertia },
            "torso": { "mass": m.torso.mass, "com_above_hip": m.torso.com_above_hip,
                       "inertia": m.torso.inertia },
            "gravity": m.gravity,
        },
        "gait": {
            "v_hip": gait.v_hip, "step_time": gait.step_time,
            "alpha_sk": alpha(0), "alpha_nsk": alpha(1), "alpha_nsl": alpha(2),
            "alpha_tor": alpha(3), "alpha_nsf": alpha(4),
        },
        "boundaries": { "lower_abcd": p.boundaries.lower.to_vec(),
                        "upper_abc": p.boundaries.upper.to_vec() },
        "barriers": { "v_max": p.barriers.v_max,
                      "gamma_vmax_fl_fu_sk_nsl": p.barriers.gamma.to_vec(),
                      "c_nsl": p.barriers.c_nsl, "k_nsl": p.barriers.k_nsl },
        "clf": { "epsilon": p.clf.res_clf.epsilon, "rate": p.clf.res_clf.rate,
                 "state_weight_q": p.clf.state_weight.to_vec(),
                 "relaxation_weight_p": p.clf.relaxation_weight.to_vec() },
        "contact": { "mu_k": p.contact.friction, "cop_margin": p.contact.cop_margin, "min_normal_force": p.contact.min_normal_force },
        "torque_limit": p.torque_limit,
        "actuation_delay": p.actuation_delay,
        "mode": p.mode.label(),
        "qp": { "max_iterations": p.qp.max_iterations,
                "feasibility_tolerance": p.qp.feasibility_tolerance },
        "simulation": { "control_rate_hz": settings.clock.rate, "rk4_substeps": settings.clock.substeps,
                        "steps": settings.steps, "plant_friction": 0.8,
                        "resample_at_impact": settings.resample_at_impact },
    })
}

fn summarise(
    settings: &WalkSettings,
    model: &BipedModel,
    initial: &InitialCondition,
    trajectory: &Trajectory,
    ticks: &[TickLog],
) -> WalkSummary {
    let foot = model.parameters().foot;
    let mut steps = Vec::new();
    let mut step_start = 0.0;
    for (k, impact) in trajectory.impacts.iter().enumerate() {
        let samples: Vec<_> = trajectory.samples.iter().filter(|s| s.step == k).collect();
        let duration = impact.t - step_start;
        let before = Kinematics::new(&impact.before.q, &impact.before.qd);
        let length = model.swing_foot_ahead(&before).value;
        let cops: Vec<f64> = samples
            .iter()
            .filter_map(|s| s.wrench.center_of_pressure(foot.ankle_height))
            .collect();
        let clearance = samples
            .iter()
            .filter(|s| {
                let phase = (s.t - step_start) / duration;
                (0.1..=0.9).contains(&phase)
            })
            .map(|s| {
                let sk = model.skeleton(&Kinematics::at_rest(&s.state.q));
                sk.swing_foot.heel.y.min(sk.swing_foot.toe.y)
            })
            .fold(f64::INFINITY, f64::min);
        let [lx, lz, _] = impact.impulse;
        steps.push(StepSummary {
            step: k,
            duration_s: duration,
            length_m: length,
            speed_mps: length / duration,
            cop_min_m: cops.iter().copied().fold(f64::INFINITY, f64::min),
            cop_max_m: cops.iter().copied().fold(f64::NEG_INFINITY, f64::max),
            min_normal_force_n: samples
                .iter()
                .map(|s| s.wrench.vertical)
                .fold(f64::INFINITY, f64::min),
            max_friction_ratio: samples
                .iter()
                .map(|s| s.wrench.horizontal.abs() / s.wrench.vertical)
                .fold(0.0, f64::max),
            impact_friction_ratio: lx.abs() / lz,
            impact_normal_impulse: lz,
            min_swing_clearance_m: clearance,
            peak_torque_nm: core::array::from_fn(|j| {
                samples
                    .iter()
                    .map(|s| s.torques[j].abs())
                    .fold(0.0, f64::max)
            }),
        });
        step_start = impact.t;
    }
    let failure = match trajectory.outcome {
        Outcome::Completed => None,
        Outcome::Failed(f) => Some(json!({
            "kind": f.kind.name(),
            "t_s": f.t,
            "step": f.step,
            "description": f.kind.to_string(),
        })),
    };
    let mut margins = serde_json::Map::new();
    let mut active = serde_json::Map::new();
    let mut binding = serde_json::Map::new();
    for barrier in Barrier::ALL {
        let i = barrier as usize;
        let smallest = ticks
            .iter()
            .map(|t| t.report.barriers[i].margin)
            .filter(|m| m.is_finite())
            .fold(f64::INFINITY, f64::min);
        margins.insert(barrier.name().into(), json!(smallest));
        let count = ticks
            .iter()
            .filter(|t| t.report.barriers[i].enforced)
            .count();
        active.insert(barrier.name().into(), json!(count));
        let binding_count = ticks
            .iter()
            .filter(|t| t.report.barriers[i].binding)
            .count();
        binding.insert(barrier.name().into(), json!(binding_count));
    }
    let checks: Vec<&QpCheck> = ticks.iter().flat_map(|t| &t.checks).collect();
    let max_deviation = settings.cross_check.then(|| {
        checks
            .iter()
            .filter_map(|c| c.deviation)
            .fold(0.0, f64::max)
    });
    let status_count = |name: &str| {
        ticks
            .iter()
            .filter(|t| t.report.status.name() == name)
            .count()
    };
    let mut held_by_fault = serde_json::Map::new();
    for tick in ticks {
        if let TickStatus::Held(fault) = tick.report.status {
            let count = held_by_fault.entry(fault.name()).or_insert(json!(0));
            *count = json!(count.as_u64().unwrap_or(0) + 1);
        }
    }
    let max_relaxation = core::array::from_fn(|i| {
        ticks
            .iter()
            .filter_map(|t| t.report.relaxations.map(|d| d[i]))
            .fold(0.0, f64::max)
    });
    WalkSummary {
        name: settings.name.clone(),
        controller: settings.controller.mode.label(),
        steps_requested: settings.steps,
        steps_completed: trajectory.impacts.len(),
        duration_s: trajectory.end_time,
        failure,
        min_cbf_margin: Value::Object(margins),
        max_qp_deviation_vs_clarabel: max_deviation,
        clarabel: if settings.cross_check {
            json!({
                "qps_solved_by_qp_lite_and_checked": checks.len(),
                "compared": checks.iter().filter(|c| c.deviation.is_some()).count(),
                "status_disagreements": checks.iter().filter(|c| c.statuses_agree == Some(false)).count(),
                "reference_unsolved_at_both_tolerances": checks.iter().filter(|c| c.statuses_agree.is_none()).count(),
                "reference_failed_compared_at_default_tolerance":
                    checks.iter().filter(|c| c.reference_failed).count(),
                "over_1e-6": checks.iter().filter(|c| c.deviation.is_some_and(|d| d > AGREEMENT)).count(),
            })
        } else {
            json!("not checked (--no-clarabel)")
        },
        max_qp_iterations: ticks
            .iter()
            .map(|t| t.report.qp_iterations)
            .max()
            .unwrap_or(0),
        infeasible_ticks: ticks
            .iter()
            .filter(|t| {
                matches!(
                    t.report.status,
                    TickStatus::SolvedWithoutBarriers(_) | TickStatus::Held(Fault::Qp(_))
                )
            })
            .count(),
        tick_statuses: json!({
            "solved": status_count("solved"),
            "solved_without_barriers": status_count("solved_without_barriers"),
            "held": status_count("held"),
            "held_by_fault": held_by_fault,
        }),
        cbf_active_ticks: Value::Object(active),
        cbf_binding_ticks: Value::Object(binding),
        max_relaxation,
        q0: joints(&initial.q),
        qdot0: joints(&initial.qd),
        parameters: parameters_json(settings),
        changed_from_thesis: settings.changed_from_thesis.clone(),
        steps,
        extra: serde_json::Map::new(),
    }
}

impl WalkRun {
    /// The per-tick CSV: a comment header naming the configuration, then one row per tick.
    #[must_use]
    pub fn csv(&self) -> String {
        let mut out = String::new();
        let _ = writeln!(out, "# host-sim walk, configuration {}", self.summary.name);
        let _ = writeln!(
            out,
            "# parameters: {}",
            serde_json::to_string(&self.summary.parameters).unwrap_or_default()
        );
        let mut header = vec!["t".to_owned(), "step".to_owned()];
        let names = ["px", "pz", "sf", "sa", "sk", "sh", "nsh", "nsk", "nsa"];
        header.extend(names.iter().map(|n| format!("q_{n}")));
        header.extend(names.iter().map(|n| format!("qd_{n}")));
        header.extend(names[3..].iter().map(|n| format!("u_{n}")));
        header.extend(["f_x", "f_z", "m_y"].map(String::from));
        header.extend(["plant_f_x", "plant_f_z", "plant_m_y", "cop"].map(String::from));
        for b in Barrier::ALL {
            header.push(format!("{}_h", b.name()));
            header.push(format!("{}_b", b.name()));
        }
        header.extend(["delta1", "delta2", "delta3", "v1", "v2", "v3", "tau"].map(String::from));
        header.extend(
            ["status", "qp_status", "qp_iterations", "clarabel_deviation"].map(String::from),
        );
        let _ = writeln!(out, "{}", header.join(","));
        let foot = self.model.parameters().foot;
        for (i, tick) in self.ticks.iter().enumerate() {
            let r = &tick.report;
            let mut row: Vec<String> = vec![format!("{}", tick.t), tick.step.to_string()];
            row.extend(tick.state.q.iter().map(|v| format!("{v:e}")));
            row.extend(tick.state.qd.iter().map(|v| format!("{v:e}")));
            row.extend(r.torques.iter().map(|v| format!("{v:e}")));
            let opt = |v: Option<f64>| v.map_or(String::new(), |v| format!("{v:e}"));
            let wrench = r.wrench.map_or([None; 3], |w| w.map(Some));
            row.extend(wrench.map(opt));
            match self.trajectory.samples.get(i) {
                Some(s) => {
                    row.extend(s.wrench.constraint_order().iter().map(|v| format!("{v:e}")));
                    row.push(opt(s.wrench.center_of_pressure(foot.ankle_height)));
                }
                None => row.extend(std::iter::repeat_n(String::new(), 4)),
            }
            for b in &r.barriers {
                row.push(format!("{:e}", b.margin));
                row.push(opt(b.value));
            }
            let relaxations = r.relaxations.map_or([None; 3], |d| d.map(Some));
            row.extend(relaxations.map(opt));
            row.extend(r.clf_values.iter().map(|v| format!("{v:e}")));
            row.push(format!("{:e}", r.tau));
            row.push(r.status.name().to_owned());
            row.push(format!("{:?}", r.qp_status).replace(',', ";"));
            row.push(r.qp_iterations.to_string());
            row.push(opt(tick
                .checks
                .iter()
                .filter_map(|c| c.deviation)
                .reduce(f64::max)));
            let _ = writeln!(out, "{}", row.join(","));
        }
        out
    }

    /// Writes `summary.json` and the figures into `dir` and, if `full`, `walk.csv` and
    /// (when there are any) `qp_exceptions.json`; returns the names.
    pub fn write(&self, dir: &OutputDir, full: bool) -> Result<Vec<String>, RunError> {
        let mut written = Vec::new();
        let json = serde_json::to_string_pretty(&self.summary).map_err(|e| RunError::Plot {
            title: "summary.json".into(),
            message: e.to_string(),
        })?;
        dir.write("summary.json", format!("{json}\n").as_bytes())?;
        written.push("summary.json".to_owned());
        if full {
            dir.write("walk.csv", self.csv().as_bytes())?;
            written.push("walk.csv".to_owned());
        }
        let exceptions = self.qp_exceptions();
        if full && !exceptions.is_empty() {
            let text = serde_json::to_string_pretty(&exceptions).unwrap_or_default();
            dir.write("qp_exceptions.json", format!("{text}\n").as_bytes())?;
            written.push("qp_exceptions.json".to_owned());
        }
        for (name, svg) in self.figures()? {
            dir.write(&name, svg.as_bytes())?;
            written.push(name);
        }
        Ok(written)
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

    fn figures(&self) -> Result<Vec<(String, String)>, RunError> {
        let tag = format!(
            "{} ({}, {} of {} steps)",
            self.summary.name,
            self.summary.controller,
            self.summary.steps_completed,
            self.summary.steps_requested
        );
        // At most ~600 points per curve: as fine as a 600-pixel panel, and the SVGs stay
        // small enough to commit.
        let stride = self.ticks.len().div_ceil(600).max(1);
        let ticks: Vec<&TickLog> = self.ticks.iter().step_by(stride).collect();
        let series = |f: &dyn Fn(&TickLog) -> f64| -> Vec<(f64, f64)> {
            ticks.iter().map(|t| (t.t, f(t))).collect()
        };
        let mut figures = Vec::new();

        // Fig. 5.1: desired (dashed) and actual outputs.
        let names = ["θ_sk", "θ_nsk", "δm_nsl", "θ_tor", "θ_nsf"];
        let actual: Vec<Vec<(f64, f64)>> = (0..5)
            .map(|i| series(&|t| t.report.outputs[output::STANCE_KNEE + i]))
            .collect();
        let desired: Vec<Vec<(f64, f64)>> =
            (0..5).map(|i| series(&|t| t.report.desired[i])).collect();
        let outputs = controller::biped::WalkingOutputs::new(&self.model);
        let hip_velocity = series(&|t| outputs.rates(&t.state.qd)[output::HIP_POSITION]);
        let v_hip = self.settings.controller.gait.v_hip;
        let v_line = series(&|_| v_hip);
        let mut panels = vec![Panel {
            title: "hip velocity δṗ_hip (m/s)".into(),
            x_label: "t (s)",
            y_label: "m/s",
            series: vec![
                Series::solid("actual", &hip_velocity, colors::ACTUAL),
                Series::dashed("v_hip", &v_line, colors::DESIRED),
            ],
        }];
        for i in 0..5 {
            panels.push(Panel {
                title: format!("{} (rad)", names[i]),
                x_label: "t (s)",
                y_label: "rad",
                series: vec![
                    Series::solid("actual", &actual[i], colors::ACTUAL),
                    Series::dashed("desired", &desired[i], colors::DESIRED),
                ],
            });
        }
        figures.push((
            "walk_outputs.svg".into(),
            panel_grid(
                &format!("Fig. 5.1: desired and actual outputs — {tag}"),
                &panels,
                2,
            )?,
        ));

        // Fig. 5.2: torques.
        let joints = ["sa", "sk", "sh", "nsh", "nsk", "nsa"];
        let torques: Vec<Vec<(f64, f64)>> =
            (0..6).map(|j| series(&|t| t.report.torques[j])).collect();
        let torque_series: Vec<Series> = torques
            .iter()
            .zip(joints)
            .zip(colors::CYCLE)
            .map(|((points, name), color)| Series::solid(name, points, color))
            .collect();
        figures.push((
            "walk_torques.svg".into(),
            line_plot(
                &format!("Fig. 5.2: joint torques — {tag}"),
                "t (s)",
                "N·m",
                &torque_series,
            )?,
        ));

        // Fig. 5.3: the constrained outputs inside their boundaries.
        let boundaries = self.settings.controller.boundaries;
        let barrier = &self.settings.controller.barriers;
        let foot_path: Vec<(f64, f64)> = ticks
            .iter()
            .map(|t| {
                let k = Kinematics::at_rest(&t.state.q);
                (
                    self.model.swing_foot_ahead(&k).value,
                    self.model.swing_height(&k).value,
                )
            })
            .collect();
        let x_range = foot_path
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
                (lo.min(p.0), hi.max(p.0))
            });
        let xs: Vec<f64> = (0..=200)
            .map(|i| x_range.0 + (x_range.1 - x_range.0) * f64::from(i) / 200.0)
            .collect();
        let lower: Vec<(f64, f64)> = xs.iter().map(|&x| (x, boundaries.lower(x)[0])).collect();
        let upper: Vec<(f64, f64)> = xs.iter().map(|&x| (x, boundaries.upper(x)[0])).collect();
        let knee = series(&|t| t.report.outputs[output::STANCE_KNEE]);
        let zero = series(&|_| 0.0);
        let slope = series(&|t| t.report.outputs[output::SWING_SLOPE]);
        let slope_bound = series(&|t| {
            1.0 / (1.0 + barrier.c_nsl * t.report.tau) + barrier.k_nsl + t.report.desired[2]
        });
        let v_max = series(&|_| barrier.v_max);
        let panels = vec![
            Panel {
                title: "CBF2, CBF3: swing sole height h_R against f_l, f_u".into(),
                x_label: "x_foot (m)",
                y_label: "m",
                series: vec![
                    Series::solid("h_R", &foot_path, colors::ACTUAL),
                    Series::dashed("f_l", &lower, colors::BOUND),
                    Series::dashed("f_u", &upper, colors::DESIRED),
                ],
            },
            Panel {
                title: "CBF1: hip velocity ≤ V_max".into(),
                x_label: "t (s)",
                y_label: "m/s",
                series: vec![
                    Series::solid("δṗ_hip", &hip_velocity, colors::ACTUAL),
                    Series::dashed("V_max", &v_max, colors::BOUND),
                ],
            },
            Panel {
                title: "CBF4: stance knee θ_sk ≥ 0".into(),
                x_label: "t (s)",
                y_label: "rad",
                series: vec![
                    Series::solid("θ_sk", &knee, colors::ACTUAL),
                    Series::dashed("0", &zero, colors::BOUND),
                ],
            },
            Panel {
                title: "CBF5: swing slope below its bound".into(),
                x_label: "t (s)",
                y_label: "rad",
                series: vec![
                    Series::solid("δm_nsl", &slope, colors::ACTUAL),
                    Series::dashed("bound", &slope_bound, colors::BOUND),
                ],
            },
        ];
        figures.push((
            "walk_barriers.svg".into(),
            panel_grid(
                &format!("Fig. 5.3: outputs inside their CBF boundaries — {tag}"),
                &panels,
                2,
            )?,
        ));

        // Centre of pressure against the sole, and the relaxations.
        let foot = self.model.parameters().foot;
        let cop: Vec<(f64, f64)> = self
            .trajectory
            .samples
            .iter()
            .step_by(stride)
            .map(|s| {
                (
                    s.t,
                    s.wrench
                        .center_of_pressure(foot.ankle_height)
                        .unwrap_or(f64::NAN),
                )
            })
            .collect();
        let toe = series(&|_| foot.toe);
        let heel = series(&|_| -foot.heel);
        let delta: Vec<Vec<(f64, f64)>> = (0..3)
            .map(|i| {
                series(&|t| {
                    t.report
                        .relaxations
                        .map_or(f64::NAN, |d| (d[i].abs() + 1e-12).log10())
                })
            })
            .collect();
        let panels = vec![
            Panel {
                title: "centre of pressure (plant), m ahead of the ankle".into(),
                x_label: "t (s)",
                y_label: "m",
                series: vec![
                    Series::solid("CoP", &cop, colors::ACTUAL),
                    Series::dashed("toe", &toe, colors::BOUND),
                    Series::dashed("heel", &heel, colors::BOUND),
                ],
            },
            Panel {
                title: "CLF relaxations log10(|δ| + 1e-12)".into(),
                x_label: "t (s)",
                y_label: "log10",
                series: vec![
                    Series::solid("δ1", &delta[0], colors::CYCLE[0]),
                    Series::solid("δ2", &delta[1], colors::CYCLE[1]),
                    Series::solid("δ3", &delta[2], colors::CYCLE[2]),
                ],
            },
        ];
        figures.push((
            "walk_phase_portraits.svg".into(),
            super::gait_figures::phase_portraits(self)?,
        ));
        if self.summary.steps_completed > 0 {
            figures.push((
                "walk_gait_tiles.svg".into(),
                super::gait_figures::gait_tiles(self, None, 9)?,
            ));
        }
        figures.push((
            "walk_animation.svg".into(),
            super::gait_figures::animation(self, &self.settings.controller.boundaries, 20.0)?,
        ));
        figures.push((
            "walk_contact.svg".into(),
            panel_grid(
                &format!("Centre of pressure and relaxations — {tag}"),
                &panels,
                1,
            )?,
        ));
        Ok(figures)
    }
}
