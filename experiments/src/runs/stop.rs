//! `stop`: from walking to standing. The shipped gait walks a given number of steps on the
//! plant's state (the walking CLF-CBF-QP), the landing that ends the last of them is the
//! plant's stopping landing ([`SimulationSettings::stop_at_landing`]: both feet held by the
//! impact, six constraints, both impulses checked), and from that landing on the standing
//! controller holds both feet, its posture set-point a minimum-jerk trajectory
//! ([`Settle`]) from the outputs and rates the landing left to the balanced posture on
//! the feet where they landed, for the settling time, then held; the
//! run goes on for the standing time once the hip is at rest. Every QP, walking and standing,
//! is also solved by Clarabel.
//!
//! The old stance foot's impulse counts with the load it carries over the ground's impact
//! duration ([`StopSettings::impact_duration`], [`SimulationSettings::impact_duration`]); on
//! the default ground the shipped gait's landing holds. If the stopping landing is not
//! physical (the plant names why: on a rigid ground, `impact_duration` 0, the old stance
//! foot's impulse is negative, [`plant::FailureKind::StopTrailingFootLifts`]), the run says so
//! and, separately, measures what the standing controller would do from the state that landing
//! would have left ([`StopSummary::if_the_landing_held`]): the same takeover and trajectory in
//! [`HybridSimulator::run_standing`] from the six-constraint impact's state, so the second
//! half of the stop is measured even where its first half is not physical.
//!
//! Owns the run, what it measures and its files (`summary.json`, `stop_cop.svg`: both centres
//! of pressure against their soles; `stop_hip.svg`: the hip's speed and the posture's outputs
//! against their reference).

use controller::biped::{BipedModel, BipedState, ContactWrench, Kinematics, Torques};
use controller::standing::{
    PostureReference, Settle, StandingController, StandingParameters, StandingReport,
    StandingStatus,
};
use controller::walking::initial::initial_condition;
use controller::walking::layout::variable;
use controller::walking::{
    TickObserver, TickStatus, WalkingController, WalkingParameters, WalkingQp, WalkingSolution,
};
use plant::double_support::both_feet_impact;
use plant::{FootHold, HybridSimulator, Outcome, SimulationSettings, Trajectory};
use qp_oracle::{self as oracle, OracleStatus};
use serde::Serialize;

use super::stand::{
    BothFeetCop, ClarabelAgreement, DoubleSupportExtremes, PerFoot, PostureValues, Verdict,
    cop_margin, standing_status_index,
};
use crate::error::RunError;
use crate::output::{RunFiles, pretty_json};
use crate::plot::{Panel, Series, colors, panel_grid};

/// The hip speed below which the robot counts as at rest, m/s.
pub const REST_SPEED: f64 = 1e-3;

/// What a stopping run does.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StopSettings {
    /// Steps walked; the landing that ends the last is the stop.
    pub steps: usize,
    /// The posture trajectory's duration from the landing to the balanced posture, s (the
    /// shortest).
    pub settling_time: f64,
    /// The largest mean deceleration of the hip it plans, m/s² (it lasts at least the hip's
    /// rate over this, `Settle::new`).
    pub settling_deceleration: f64,
    /// How long to stand once the hip is at rest, s.
    pub stand_time: f64,
    /// The walking controller.
    pub walking: WalkingParameters,
    /// The standing controller (its posture is replaced at the landing).
    pub standing: StandingParameters,
    /// Solve every QP with Clarabel too.
    pub cross_check: bool,
    /// The ground's impact duration, s ([`SimulationSettings::impact_duration`]): the load
    /// the old stance foot carries into the stopping landing counts over it.
    pub impact_duration: f64,
}

impl StopSettings {
    /// Three steps of the shipped gait, the third's landing the stop: 0.5 s to settle (the
    /// shortest of `scripts/stop-settling-search`'s grid at which neither centre of pressure
    /// comes within twice the QP's margin of its sole's end), 2 s standing, every QP
    /// cross-checked, the plant's default ground ([`plant::IMPACT_DURATION`]); the standing
    /// QP's μ_k 0.7, the start's: of `scripts/stop-friction-search`'s 0.8, 0.75, 0.7 and 0.65
    /// (`docs/stop/friction_search.txt`), the largest at which the most speed gaits stop (12
    /// of 13, 0.08–0.30 m/s; at 0.8 and 0.75 the old stance foot slips after the landing from
    /// 0.30 and 0.32 m/s, 11 of 13).
    pub fn for_model(model: &BipedModel) -> Result<Self, RunError> {
        let mut standing = StandingParameters::for_model(model)?;
        standing.contact.friction = 0.7;
        Ok(Self {
            steps: 3,
            settling_time: 0.5,
            settling_deceleration: 0.5,
            stand_time: 2.0,
            walking: WalkingParameters::refit(),
            standing,
            cross_check: true,
            impact_duration: plant::IMPACT_DURATION,
        })
    }
}

/// The first of `samples` (in time order) after which the hip's speed stays below `speed`
/// ([`REST_SPEED`] on the plant's state), s (`None`: the hip is still moving at the last).
pub(crate) fn rest_time(model: &BipedModel, samples: &[&plant::Sample], speed: f64) -> Option<f64> {
    samples
        .iter()
        .rposition(|s| hip_speed(model, &s.state) >= speed)
        .map_or(Some(0), |i| (i + 1 < samples.len()).then_some(i + 1))
        .and_then(|i| samples.get(i))
        .map(|s| s.t)
}

/// The standing half of a stop: the controller, the trajectory from the takeover, and what
/// each tick did. [`crate::mujoco::serve_standing`] runs the same half on MuJoCo's state.
pub struct Standing {
    controller: StandingController,
    parameters: StandingParameters,
    settling_time: f64,
    settling_deceleration: f64,
    cross_check: bool,
    /// The trajectory from the takeover.
    trajectory: Option<Settle>,
    reports: Vec<(f64, StandingReport, PostureReference)>,
    clarabel: ClarabelAgreement,
    /// Each cross-checked tick's time and verdict ([`ClarabelAgreement::check`]).
    verdicts: Vec<(f64, Verdict)>,
}

impl Standing {
    /// The standing controller of `settings`, before its takeover.
    pub fn new(model: &BipedModel, settings: &StopSettings) -> Result<Self, RunError> {
        Ok(Self {
            controller: StandingController::new(*model, settings.standing)?,
            parameters: settings.standing,
            settling_time: settings.settling_time,
            settling_deceleration: settings.settling_deceleration,
            cross_check: settings.cross_check,
            trajectory: None,
            reports: Vec::new(),
            clarabel: ClarabelAgreement::default(),
            verdicts: Vec::new(),
        })
    }

    /// One tick at `t` in `x` (both feet down): at the first, the trajectory from the
    /// outputs and rates of `x` to the balanced posture on its feet, that target refined a
    /// Newton step a tick as the robot loop's (`Settle::refine`).
    pub fn tick(&mut self, model: &BipedModel, t: f64, x: &BipedState) -> Torques {
        let settle = self.trajectory.get_or_insert_with(|| {
            Settle::new(
                model,
                t,
                x,
                self.parameters.posture,
                self.settling_time,
                self.settling_deceleration,
            )
        });
        settle.refine(model, t);
        let reference = settle.reference(t);
        let report = match self.controller.set_reference(&reference) {
            Ok(()) => self.controller.update(x),
            // A reference the controller refuses (not finite): the last torques, held.
            Err(_) => {
                let mut held = self.controller.update(x);
                held.status = StandingStatus::Held(controller::standing::StandingFault::NotSetUp);
                held
            }
        };
        if self.cross_check && !matches!(report.status, StandingStatus::Held(_)) {
            let verdict = self.clarabel.check(self.controller.last_problem(), &report);
            self.verdicts.push((t, verdict));
        }
        self.reports.push((t, report, reference));
        report.torques
    }

    /// The ticks it ran up to `until`, s: solved, solved without torque bounds, held; and
    /// qp-lite against Clarabel on them.
    #[must_use]
    pub fn counts(&self, until: f64) -> ([usize; 3], ClarabelAgreement) {
        let mut counts = [0; 3];
        for (_, report, _) in self.reports.iter().filter(|r| r.0 <= until) {
            counts[standing_status_index(report.status)] += 1;
        }
        let mut clarabel = ClarabelAgreement::default();
        for (_, verdict) in self.verdicts.iter().filter(|v| v.0 <= until) {
            clarabel.count(verdict);
        }
        (counts, clarabel)
    }

    /// The last tick's time, report and reference.
    #[must_use]
    pub fn last(&self) -> Option<&(f64, StandingReport, PostureReference)> {
        self.reports.last()
    }
}

/// Where a walking tick counts by its status: 0 solved, 1 solved without the barriers, 2
/// held.
pub(crate) fn walking_status_index(status: TickStatus) -> usize {
    match status {
        TickStatus::Solved => 0,
        TickStatus::SolvedWithoutBarriers(_) => 1,
        _ => 2,
    }
}

/// qp-lite against Clarabel on the walking QPs, as the walk counts it
/// ([`crate::runs::walk`]'s cross-check: Clarabel at its reference tolerances, at its
/// default ones where those do not certify).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct WalkingAgreement {
    /// QPs qp-lite solved and Clarabel was given.
    pub compared: usize,
    /// Of those, QPs Clarabel called infeasible.
    pub status_disagreements: usize,
    /// Of those, QPs Clarabel reached no verdict on at either tolerance.
    pub no_verdict: usize,
    /// QPs whose ū differ by more than the walk's agreement threshold (1e-6, relative).
    pub over_agreement_threshold: usize,
    /// The largest relative difference of ū.
    pub worst_x: f64,
}

/// Every walking QP solved again by Clarabel.
#[derive(Default)]
pub(crate) struct WalkingOracle {
    pub(crate) enabled: bool,
    pub(crate) agreement: WalkingAgreement,
}

impl TickObserver for WalkingOracle {
    fn qp_solved(&mut self, problem: &WalkingQp, solution: &WalkingSolution) {
        if !self.enabled || !solution.status.is_solved() {
            return;
        }
        // The walk's cross-check's own solve (the stale-torque rows left out when inert).
        let mut reference = crate::runs::walk::cross_check::solve_reference(problem, true);
        if reference.status == OracleStatus::Failed {
            reference = crate::runs::walk::cross_check::solve_reference(problem, false);
        }
        let a = &mut self.agreement;
        a.compared += 1;
        match reference.status {
            OracleStatus::Solved => {
                let inputs = variable::INPUTS;
                let d =
                    oracle::relative_difference(&solution.x[inputs.clone()], &reference.x[inputs]);
                a.worst_x = a.worst_x.max(d);
                if d > crate::runs::walk::cross_check::AGREEMENT {
                    a.over_agreement_threshold += 1;
                }
            }
            OracleStatus::Infeasible => a.status_disagreements += 1,
            OracleStatus::Failed => a.no_verdict += 1,
        }
    }
}

/// The stopping landing as the plant computed it (or would have).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct LandingRecord {
    /// When, s.
    pub t_s: f64,
    /// The landing foot's impulse (x, z, moment at its ankle), N·s.
    pub landing_impulse_ns: [f64; 3],
    /// The old stance foot's impulse, N·s.
    pub trailing_impulse_ns: [f64; 3],
    /// Each impulse's centre of pressure ahead of its ankle, m (landing, old stance).
    pub impulse_cop_m: [f64; 2],
    /// Each impulse's |Λx|/Λz (landing, old stance).
    pub impulse_friction_ratio: [f64; 2],
    /// Kinetic energy just before and just after, J.
    pub kinetic_energy_j: [f64; 2],
    /// The hip's speed just before and just after, m/s.
    pub hip_speed_mps: [f64; 2],
    /// The swing foot's velocity at touchdown (x, z at its ankle, m/s; angle, rad/s).
    pub touchdown_velocity: [f64; 3],
    /// The vertical velocity of the old stance foot's heel and toe after the walking impact
    /// at the same touchdown (that foot free), m/s: positive, it lifts.
    pub walking_impact_heel_toe_velocity_mps: [f64; 2],
    /// The ground's impact duration t_impact the plant counted, s.
    pub impact_duration_s: f64,
    /// The ground's wrench on the old stance foot just before the landing (F^fx, F^fz, F^my
    /// at its ankle; N, N·m), when the plant made the landing.
    pub trailing_load: Option<[f64; 3]>,
    /// The old stance foot's impulse with its load over the impact, Λ + F·t_impact, N·s,
    /// its centre of pressure ahead of the ankle (m) and |x|/z: what the plant checks.
    pub trailing_with_load_ns: Option<[f64; 3]>,
    /// m.
    pub trailing_with_load_cop_m: Option<f64>,
    /// |Λx + F^fx t| / (Λz + F^fz t).
    pub trailing_with_load_friction_ratio: Option<f64>,
}

/// The standing half's figures.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct StandingPhase {
    /// `completed`, or the failure's name.
    pub outcome: String,
    /// The failure, in words.
    pub failure: Option<String>,
    /// The posture outputs at the takeover (the first standing tick).
    pub takeover_posture: PostureValues,
    /// The posture the trajectory ends in.
    pub posture: PostureValues,
    /// The trajectory's duration, s.
    pub settling_time_s: f64,
    /// From the landing to the first tick after which the hip's speed stays below 1 mm/s,
    /// s (`None`: not reached).
    pub time_to_rest_s: Option<f64>,
    /// Standing time after that, s.
    pub stood_at_rest_s: Option<f64>,
    /// The hip's largest speed after rest, m/s.
    pub hip_speed_after_rest_mps: Option<f64>,
    /// The plant's centres of pressure: the smallest distance from their sole's nearer end,
    /// m, per foot (the coordinates' stance foot, the other).
    pub worst_cop_margin_m: PerFoot,
    /// The largest |F^fx|/F^fz per foot.
    pub max_friction_ratio: PerFoot,
    /// The smallest F^fz per foot, N.
    pub min_normal_force_n: PerFoot,
    /// The largest |y − y_d| of the posture over the run and at its end.
    pub tracking_error_max: PostureValues,
    /// At the end.
    pub tracking_error_end: PostureValues,
    /// The largest |u_j|, N·m.
    pub max_torque_nm: f64,
    /// Ticks by status and the most QP iterations.
    pub qp: super::stand::QpCounts,
    /// qp-lite against Clarabel.
    pub clarabel: Option<ClarabelAgreement>,
}

/// The walking half's figures.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct WalkingPhase {
    /// Steps completed before the stop's landing (which ends the next one).
    pub steps: usize,
    /// From the start to the stopping landing (or the failure), s.
    pub duration_s: f64,
    /// The stance foot's centre of pressure, smallest distance from the sole's ends, m.
    pub worst_cop_margin_m: f64,
    /// The largest |F^fx|/F^fz in single support.
    pub max_friction_ratio: f64,
    /// The smallest F^fz, N.
    pub min_normal_force_n: f64,
    /// F^fz at the last tick before the stopping landing (or the end), N: the load the old
    /// stance foot carries into it.
    pub last_normal_force_n: f64,
    /// The walking landings (before the stop): largest |Λx|/Λz, smallest impulse CoP margin
    /// (m).
    pub impact_friction_ratio: f64,
    /// m.
    pub impact_cop_margin_m: f64,
    /// Ticks solved, solved without barriers, held; the most QP iterations.
    pub ticks: [usize; 3],
    /// The most iterations of a tick.
    pub max_iterations: u32,
    /// qp-lite against Clarabel.
    pub clarabel: Option<WalkingAgreement>,
}

/// What a stopping run measured.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct StopSummary {
    /// `completed`, or the failure's name.
    pub outcome: String,
    /// The failure, in words.
    pub failure: Option<String>,
    /// The sole, m ahead of the ankle.
    pub sole_m: [f64; 2],
    /// The walking half.
    pub walking: WalkingPhase,
    /// The stopping landing, when the plant made it.
    pub stop_landing: Option<LandingRecord>,
    /// The standing half, when the landing held.
    pub standing: Option<StandingPhase>,
    /// When the stopping landing was not physical: the landing the six-constraint impact
    /// would have made, and the standing half from the state it would have left, run
    /// standing on its own.
    pub if_the_landing_held: Option<(LandingRecord, StandingPhase)>,
}

/// A stopping run.
pub struct StopRun {
    /// What it ran.
    pub settings: StopSettings,
    /// The plant's record (walk, landing and, if it held, standing).
    pub trajectory: Trajectory,
    /// The standing run from the six-constraint state, when the landing was not physical.
    pub counterfactual: Option<Trajectory>,
    /// The standing ticks (time, report, reference) of whichever ran.
    pub standing_ticks: Vec<(f64, StandingReport, PostureReference)>,
    /// What it measured.
    pub summary: StopSummary,
}

pub(crate) fn hip_speed(model: &BipedModel, x: &BipedState) -> f64 {
    let hip = model.hip_motion(&Kinematics::new(&x.q, &x.qd));
    (hip.jacobian * x.qd).norm()
}

/// The six-constraint landing at `before` (the swing foot at the guard).
pub(crate) fn landing_record(
    model: &BipedModel,
    t: f64,
    before: &BipedState,
    trailing_load: Option<[f64; 3]>,
    impact_duration: f64,
) -> Result<(LandingRecord, BipedState), RunError> {
    let k = Kinematics::new(&before.q, &before.qd);
    let both = both_feet_impact(model, &k, FootHold::Flat)?;
    let foot = model.parameters().foot;
    let landing = ContactWrench::from_constraint_order(&both.landing);
    let trailing = ContactWrench::from_constraint_order(&both.trailing);
    let after = BipedState {
        q: both.q,
        qd: both.qd,
    };
    let cop = |w: &ContactWrench| w.center_of_pressure(foot.ankle_height).unwrap_or(f64::NAN);
    let ratio = |w: &ContactWrench| w.horizontal.abs() / w.vertical;
    let velocity = model.swing_foot(&k).jacobian * before.qd;
    let single = model.impact(&k)?;
    let walking_impact_heel_toe_velocity_mps = model
        .swing_heel_toe(&Kinematics::new(&single.q, &single.qd))
        .map(|point| point.velocity(&single.qd).y);
    let with_load = trailing_load.map(|f| ContactWrench {
        horizontal: trailing.horizontal + f[0] * impact_duration,
        vertical: trailing.vertical + f[1] * impact_duration,
        moment: trailing.moment + f[2] * impact_duration,
    });
    Ok((
        LandingRecord {
            t_s: t,
            landing_impulse_ns: [both.landing.x, both.landing.y, both.landing.z],
            trailing_impulse_ns: [both.trailing.x, both.trailing.y, both.trailing.z],
            impulse_cop_m: [cop(&landing), cop(&trailing)],
            impulse_friction_ratio: [ratio(&landing), ratio(&trailing)],
            kinetic_energy_j: [
                model.kinetic_energy(&k),
                model.kinetic_energy(&Kinematics::new(&before.q, &both.velocity_after)),
            ],
            hip_speed_mps: [hip_speed(model, before), hip_speed(model, &after)],
            touchdown_velocity: [velocity.x, velocity.y, velocity.z],
            walking_impact_heel_toe_velocity_mps,
            impact_duration_s: impact_duration,
            trailing_load,
            trailing_with_load_ns: with_load.map(|w| [w.horizontal, w.vertical, w.moment]),
            trailing_with_load_cop_m: with_load.map(|w| cop(&w)),
            trailing_with_load_friction_ratio: with_load.map(|w| ratio(&w)),
        },
        after,
    ))
}

/// Walks, stops and stands `model` as `settings` say.
pub fn run(model: &BipedModel, settings: &StopSettings) -> Result<StopRun, RunError> {
    controller::ParameterError::require(
        "steps",
        settings.steps as f64,
        settings.steps >= 1,
        ">= 1",
    )?;
    controller::ParameterError::require_positive("settling_time", settings.settling_time)?;
    controller::ParameterError::require_positive(
        "settling_deceleration",
        settings.settling_deceleration,
    )?;
    controller::ParameterError::require_positive("stand_time", settings.stand_time)?;
    let gait = &settings.walking.gait;
    let start = initial_condition(model, gait)?;
    let walk_time = settings.steps as f64 * 2.0 * gait.step_time + 0.5;
    let duration = walk_time + settings.settling_time + settings.stand_time + 0.5;
    let mut plant_settings = SimulationSettings::for_model(model, duration);
    plant_settings.stop_at_landing = Some(settings.steps);
    plant_settings.impact_duration = settings.impact_duration;
    let simulator = HybridSimulator::new(*model, plant_settings)?;
    let mut walking = WalkingController::new(*model, settings.walking)?;
    let mut oracle = WalkingOracle {
        enabled: settings.cross_check,
        ..WalkingOracle::default()
    };
    let mut walking_ticks = [0_usize; 3];
    let mut walking_iterations = 0_u32;
    let mut standing = Standing::new(model, settings)?;
    let initial = BipedState {
        q: start.q,
        qd: start.qd,
    };
    let steps = settings.steps as u32;
    let trajectory = simulator.run_controlled(initial, |t, x, context, _, _| {
        if context.step >= steps {
            return standing.tick(model, t, x);
        }
        let report = walking.update_observed(x, context, &mut oracle);
        walking_ticks[walking_status_index(report.status)] += 1;
        walking_iterations = walking_iterations.max(report.qp_iterations);
        report.torques
    });
    let foot = model.parameters().foot;
    let stop_impact = trajectory.impacts.get(settings.steps - 1).copied();
    let walk_end = stop_impact.map_or(trajectory.end_time, |i| i.t);
    let walking_phase = walking_phase(
        model,
        settings,
        &trajectory,
        walk_end,
        walking_ticks,
        walking_iterations,
        oracle.agreement,
    );
    let (outcome, failure) = match &trajectory.outcome {
        Outcome::Completed => ("completed".to_owned(), None),
        Outcome::Failed(f) => (f.kind.name().to_owned(), Some(f.to_string())),
    };
    let mut summary = StopSummary {
        outcome,
        failure,
        sole_m: [-foot.heel, foot.toe],
        walking: walking_phase,
        stop_landing: None,
        standing: None,
        if_the_landing_held: None,
    };
    let mut counterfactual = None;
    if let Some(impact) = stop_impact {
        summary.stop_landing = Some(
            landing_record(
                model,
                impact.t,
                &impact.before,
                impact.trailing_load,
                settings.impact_duration,
            )?
            .0,
        );
        summary.standing = Some(standing_phase(
            model,
            settings,
            &trajectory,
            impact.t,
            &standing,
        ));
    } else if let Outcome::Failed(f) = trajectory.outcome
        && f.step + 1 == settings.steps
    {
        // The stop's landing failed: find the state at its guard (the same walk to its
        // last step, the landing the regular one) and stand from the six-constraint state.
        let mut regular = SimulationSettings::for_model(model, walk_time);
        regular.max_steps = Some(settings.steps);
        let regular = HybridSimulator::new(*model, regular)?;
        let mut walking = WalkingController::new(*model, settings.walking)?;
        let walked = regular.run_controlled(initial, |_, x, context, _, _| {
            walking.update(x, context).torques
        });
        if let Some(impact) = walked.impacts.get(settings.steps - 1) {
            let (record, after) = landing_record(
                model,
                impact.t,
                &impact.before,
                None,
                settings.impact_duration,
            )?;
            let mut alone = SimulationSettings::for_model(
                model,
                settings.settling_time + settings.stand_time + 0.5,
            );
            alone.max_steps = None;
            let alone = HybridSimulator::new(*model, alone)?;
            let mut standing_alone = Standing::new(model, settings)?;
            let shifted = impact.t;
            let stood = alone.run_standing_controlled(after, |t, x, _, _, _| {
                standing_alone.tick(model, shifted + t, x)
            });
            let shifted_trajectory = shift(stood, shifted);
            let phase = standing_phase(
                model,
                settings,
                &shifted_trajectory,
                shifted,
                &standing_alone,
            );
            summary.if_the_landing_held = Some((record, phase));
            standing = standing_alone;
            counterfactual = Some(shifted_trajectory);
        }
    }
    Ok(StopRun {
        settings: *settings,
        trajectory,
        counterfactual,
        standing_ticks: standing.reports,
        summary,
    })
}

/// `trajectory` with its times moved by `by` s.
fn shift(mut trajectory: Trajectory, by: f64) -> Trajectory {
    for s in &mut trajectory.samples {
        s.t += by;
    }
    trajectory.end_time += by;
    if let Outcome::Failed(f) = &mut trajectory.outcome {
        f.t += by;
    }
    trajectory
}

fn walking_phase(
    model: &BipedModel,
    settings: &StopSettings,
    trajectory: &Trajectory,
    end: f64,
    ticks: [usize; 3],
    max_iterations: u32,
    clarabel: WalkingAgreement,
) -> WalkingPhase {
    let foot = model.parameters().foot;
    let mut phase = WalkingPhase {
        steps: trajectory.impacts.len().min(settings.steps - 1),
        duration_s: end,
        worst_cop_margin_m: f64::INFINITY,
        max_friction_ratio: 0.0,
        min_normal_force_n: f64::INFINITY,
        last_normal_force_n: f64::NAN,
        impact_friction_ratio: 0.0,
        impact_cop_margin_m: f64::INFINITY,
        ticks,
        max_iterations,
        clarabel: settings.cross_check.then_some(clarabel),
    };
    for s in trajectory.samples.iter().filter(|s| s.t < end) {
        phase.worst_cop_margin_m = phase.worst_cop_margin_m.min(cop_margin(&s.wrench, &foot));
        phase.max_friction_ratio = phase
            .max_friction_ratio
            .max(s.wrench.horizontal.abs() / s.wrench.vertical);
        phase.min_normal_force_n = phase.min_normal_force_n.min(s.wrench.vertical);
        phase.last_normal_force_n = s.wrench.vertical;
    }
    for i in trajectory
        .impacts
        .iter()
        .take(settings.steps.saturating_sub(1))
    {
        let w = ContactWrench {
            horizontal: i.impulse[0],
            vertical: i.impulse[1],
            moment: i.impulse[2],
        };
        phase.impact_friction_ratio = phase
            .impact_friction_ratio
            .max(w.horizontal.abs() / w.vertical);
        phase.impact_cop_margin_m = phase.impact_cop_margin_m.min(cop_margin(&w, &foot));
    }
    phase
}

fn standing_phase(
    model: &BipedModel,
    settings: &StopSettings,
    trajectory: &Trajectory,
    landing: f64,
    standing: &Standing,
) -> StandingPhase {
    let foot = model.parameters().foot;
    let samples: Vec<_> = trajectory
        .samples
        .iter()
        .filter(|s| s.t >= landing)
        .collect();
    let DoubleSupportExtremes {
        cop: worst,
        friction,
        normal,
        max_torque,
    } = DoubleSupportExtremes::over(samples.iter().copied(), &foot);
    let rest = rest_time(model, &samples, REST_SPEED);
    let after_rest = rest.map(|t0| {
        samples
            .iter()
            .filter(|s| s.t >= t0)
            .map(|s| hip_speed(model, &s.state))
            .fold(0.0_f64, f64::max)
    });
    let mut qp = super::stand::QpCounts::default();
    let mut error_max = [0.0_f64; 3];
    for (_, report, _) in &standing.reports {
        match report.status {
            StandingStatus::Solved => qp.solved += 1,
            StandingStatus::SolvedWithoutTorqueBounds(_) => qp.without_torque_bounds += 1,
            _ => qp.held += 1,
        }
        qp.max_iterations = qp.max_iterations.max(report.qp_iterations);
        for (w, e) in error_max.iter_mut().zip(report.posture_error) {
            *w = w.max(e.abs());
        }
    }
    let end_error = standing
        .reports
        .last()
        .map_or([f64::NAN; 3], |(_, r, _)| r.posture_error.map(f64::abs));
    let (outcome, failure) = match &trajectory.outcome {
        Outcome::Completed => ("completed".to_owned(), None),
        Outcome::Failed(f) => (f.kind.name().to_owned(), Some(f.to_string())),
    };
    let posture = standing
        .trajectory
        .map_or([f64::NAN; 3], |s| s.target().outputs());
    let takeover = standing
        .reports
        .first()
        .map_or([f64::NAN; 3], |(_, r, _)| r.outputs);
    StandingPhase {
        outcome,
        failure,
        takeover_posture: PostureValues::from_array(takeover),
        posture: PostureValues::from_array(posture),
        settling_time_s: settings.settling_time,
        time_to_rest_s: rest.map(|t| t - landing),
        stood_at_rest_s: rest.map(|t| trajectory.end_time - t),
        hip_speed_after_rest_mps: after_rest,
        worst_cop_margin_m: worst,
        max_friction_ratio: friction,
        min_normal_force_n: normal,
        tracking_error_max: PostureValues::from_array(error_max),
        tracking_error_end: PostureValues::from_array(end_error),
        max_torque_nm: max_torque,
        qp,
        clarabel: settings.cross_check.then_some(standing.clarabel),
    }
}

impl StopRun {
    /// Writes `summary.json`, `stop_cop.svg` and `stop_hip.svg` into `files`; returns their
    /// names.
    pub fn write(&self, model: &BipedModel, files: &mut RunFiles) -> Result<Vec<String>, RunError> {
        let foot = model.parameters().foot;
        let samples: Vec<_> = self
            .trajectory
            .samples
            .iter()
            .chain(self.counterfactual.iter().flat_map(|c| c.samples.iter()))
            .collect();
        let end = samples.last().map_or(0.0, |s| s.t);
        let cop = BothFeetCop::new(samples.iter().copied(), &foot, end, None, None);
        let line = |y: f64| [(0.0, y), (end, y)];
        let counterfactual = if self.counterfactual.is_some() {
            " (after the landing: from the state the six-constraint landing would leave)"
        } else {
            ""
        };
        let cop_svg = panel_grid(
            &format!("Stopping: the centres of pressure on their soles{counterfactual}"),
            &cop.panels([
                "stance foot of the coordinates",
                "the other foot, while the ground holds it",
            ]),
            1,
        )?;
        let speed: Vec<(f64, f64)> = samples
            .iter()
            .map(|s| (s.t, hip_speed(model, &s.state)))
            .collect();
        let rest = line(REST_SPEED);
        let ahead: Vec<(f64, f64)> = self
            .standing_ticks
            .iter()
            .map(|(t, r, _)| (*t, r.outputs[0]))
            .collect();
        let ahead_reference: Vec<(f64, f64)> = self
            .standing_ticks
            .iter()
            .map(|(t, _, r)| (*t, r.value.hip_ahead))
            .collect();
        let hip_svg = panel_grid(
            &format!("Stopping: the hip comes to rest{counterfactual}"),
            &[
                Panel {
                    title: "hip speed".to_owned(),
                    x_label: "t (s)",
                    y_label: "|v_hip| (m/s)",
                    series: vec![
                        Series::solid("hip speed", &speed, colors::ACTUAL),
                        Series::dashed("1 mm/s", &rest, colors::BOUND),
                    ],
                },
                Panel {
                    title: "hip ahead of the ankles' midpoint, standing".to_owned(),
                    x_label: "t (s)",
                    y_label: "m",
                    series: vec![
                        Series::solid("the plant's", &ahead, colors::ACTUAL),
                        Series::dashed(
                            "the minimum-jerk reference",
                            &ahead_reference,
                            colors::DESIRED,
                        ),
                    ],
                },
            ],
            1,
        )?;
        let out = [
            (
                "summary.json".to_owned(),
                pretty_json("the summary", &self.summary)?,
            ),
            ("stop_cop.svg".to_owned(), cop_svg),
            ("stop_hip.svg".to_owned(), hip_svg),
        ];
        Ok(files.write_texts(out)?)
    }
}
