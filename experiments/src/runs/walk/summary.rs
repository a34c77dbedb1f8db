//! The walk's figures as `summary.json` writes them: per step (length, period, centre of
//! pressure, forces, impact, clearance, peak torques) and over the run (barrier margins and
//! activity, relaxations, the Clarabel comparison, tick statuses), with every parameter used
//! and what differs from the thesis.
//!
//! Owns the summary's schema and how it is computed from the plant's and the controller's
//! records.

use controller::biped::{BipedModel, Coordinates, JOINTS, Kinematics, index};
use controller::walking::initial::InitialCondition;
use controller::walking::layout::Barrier;
use controller::walking::{Fault, TickStatus, WalkingParameters};
use plant::{Outcome, Trajectory};
use serde::Serialize;
use serde_json::{Value, json};

use super::WalkSettings;
use super::cross_check::{AGREEMENT, OracleCheck};
use super::record::TickLog;
use crate::config::Config;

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

/// Every field of `config` whose value differs from `thesis`, as "section.key".
pub(super) fn differences(thesis: &Config, config: &Config) -> Vec<Change> {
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

pub(super) fn summarise(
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
    let checks: Vec<&OracleCheck> = ticks.iter().flat_map(|t| &t.checks).collect();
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
        extra: settings
            .sweep_run
            .as_ref()
            .and_then(|run| serde_json::to_value(run).ok())
            .map(|run| serde_json::Map::from_iter([("sweep_run".to_owned(), run)]))
            .unwrap_or_default(),
    }
}
