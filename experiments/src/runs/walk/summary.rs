//! The walk's figures as `summary.json` writes them (the schema is `docs/summary.md`): per
//! step (length, period, centre of pressure, forces, impact, clearance, peak torques) and
//! over the run (barrier margins and activity, relaxations, the Clarabel comparison, tick
//! statuses), with every parameter used, where it came from, and what differs from the
//! thesis.
//!
//! Owns the summary's schema and how it is computed from the plant's and the controller's
//! records. Every field that has a unit says it in its name; every array of joints or
//! barriers is an object keyed by name; no field changes type between runs.

use controller::biped::{BipedModel, Coordinates, JOINTS, Joint, Kinematics};
use controller::walking::initial::InitialCondition;
use controller::walking::layout::Barrier;
use controller::walking::{Fault, TickStatus};
use plant::{Failure, Outcome, Trajectory};
use serde::Serialize;

use super::cross_check::{AGREEMENT, OracleCheck};
use super::record::TickLog;
use super::robot_summary::{self, RobotSummary};
use super::{Interface, WalkSettings};
use crate::config::{Config, Provenance};
use crate::runs::hil::HilSummary;
use crate::runs::sweep::SweepRun;
use crate::thesis::{self, Change};

/// The schema's name and version, the first field of every `summary.json`.
pub const SCHEMA: &str = "host-sim walk summary, version 3 (docs/summary.md)";

/// One value per joint, by the joints' keys.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct JointValues {
    /// Stance ankle.
    pub sa: f64,
    /// Stance knee.
    pub sk: f64,
    /// Stance hip.
    pub sh: f64,
    /// Swing hip.
    pub nsh: f64,
    /// Swing knee.
    pub nsk: f64,
    /// Swing ankle.
    pub nsa: f64,
}

impl JointValues {
    /// From values in θ_sa … θ_nsa order.
    #[must_use]
    pub fn new(v: [f64; JOINTS]) -> Self {
        let [sa, sk, sh, nsh, nsk, nsa] = v;
        Self {
            sa,
            sk,
            sh,
            nsh,
            nsk,
            nsa,
        }
    }

    /// In θ_sa … θ_nsa order.
    #[must_use]
    pub fn values(&self) -> [f64; JOINTS] {
        [self.sa, self.sk, self.sh, self.nsh, self.nsk, self.nsa]
    }

    /// The joints of the extended coordinates `q`.
    #[must_use]
    pub fn of(q: &Coordinates) -> Self {
        Self::new(Joint::ALL.map(|j| q[j.coordinate()]))
    }
}

/// Each barrier's smallest margin h − k over the run, in its own unit (negative: its safe
/// set was left; `null`: never evaluated).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct BarrierMargins {
    /// CBF1: V_max − δṗ_hip, m/s.
    pub cbf1_hip_velocity_mps: Option<f64>,
    /// CBF2: h_R − f_l, m.
    pub cbf2_foot_above_lower_m: Option<f64>,
    /// CBF3: f_u − h_R, m.
    pub cbf3_foot_below_upper_m: Option<f64>,
    /// CBF4: θ_sk, rad.
    pub cbf4_stance_knee_rad: Option<f64>,
    /// CBF5: the swing slope's bound − δm_nsl, rad.
    pub cbf5_swing_slope_rad: Option<f64>,
}

impl BarrierMargins {
    /// Each barrier with its margin, in row order.
    #[must_use]
    pub fn by_barrier(&self) -> [(Barrier, Option<f64>); 5] {
        [
            (Barrier::HipVelocity, self.cbf1_hip_velocity_mps),
            (Barrier::FootAboveLower, self.cbf2_foot_above_lower_m),
            (Barrier::FootBelowUpper, self.cbf3_foot_below_upper_m),
            (Barrier::StanceKnee, self.cbf4_stance_knee_rad),
            (Barrier::SwingSlope, self.cbf5_swing_slope_rad),
        ]
    }
}

/// A count of ticks per barrier.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize)]
pub struct BarrierTicks {
    /// CBF1.
    pub cbf1_hip_velocity: usize,
    /// CBF2.
    pub cbf2_foot_above_lower: usize,
    /// CBF3.
    pub cbf3_foot_below_upper: usize,
    /// CBF4.
    pub cbf4_stance_knee: usize,
    /// CBF5.
    pub cbf5_swing_slope: usize,
}

impl BarrierTicks {
    fn count(
        ticks: &[TickLog],
        counted: impl Fn(&controller::walking::BarrierReading) -> bool,
    ) -> Self {
        let n = |b: Barrier| {
            ticks
                .iter()
                .filter(|t| {
                    t.report
                        .as_ref()
                        .is_some_and(|r| counted(&r.barriers[b as usize]))
                })
                .count()
        };
        Self {
            cbf1_hip_velocity: n(Barrier::HipVelocity),
            cbf2_foot_above_lower: n(Barrier::FootAboveLower),
            cbf3_foot_below_upper: n(Barrier::FootBelowUpper),
            cbf4_stance_knee: n(Barrier::StanceKnee),
            cbf5_swing_slope: n(Barrier::SwingSlope),
        }
    }

    /// Each barrier with its count, in row order.
    #[must_use]
    pub fn by_barrier(&self) -> [(Barrier, usize); 5] {
        [
            (Barrier::HipVelocity, self.cbf1_hip_velocity),
            (Barrier::FootAboveLower, self.cbf2_foot_above_lower),
            (Barrier::FootBelowUpper, self.cbf3_foot_below_upper),
            (Barrier::StanceKnee, self.cbf4_stance_knee),
            (Barrier::SwingSlope, self.cbf5_swing_slope),
        ]
    }
}

/// The largest CLF relaxation of each CLF over the run (in the units of its V̇).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct Relaxations {
    /// δ₁, CLF1 (the hip velocity).
    pub delta1_hip_velocity: f64,
    /// δ₂, CLF2 (the four joint outputs).
    pub delta2_joint_outputs: f64,
    /// δ₃, CLF3 (the swing foot's angle).
    pub delta3_swing_foot_angle: f64,
}

/// What the Clarabel comparison covered. Always an object: `checked` is false (and every
/// count 0) with `--no-clarabel`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct ClarabelCoverage {
    /// Whether every QP was solved by Clarabel too.
    pub checked: bool,
    /// QPs solved by qp-lite and checked.
    pub qps_checked: usize,
    /// QPs both solved, so their ū were compared.
    pub compared: usize,
    /// QPs where one said solved and the other infeasible.
    pub status_disagreements: usize,
    /// QPs Clarabel reached no verdict on at either tolerance.
    pub reference_unsolved_at_both_tolerances: usize,
    /// QPs compared at Clarabel's default 1e-8 tolerances (its 1e-13 run did not certify).
    pub reference_failed_compared_at_default_tolerance: usize,
    /// QPs whose ū differ by more than the agreement threshold (1e-6, relative).
    pub over_agreement_threshold: usize,
    /// The largest ‖ū_qp-lite − ū_Clarabel‖∞/(1 + ‖ū_Clarabel‖∞) over the compared QPs.
    pub max_relative_difference_in_inputs: Option<f64>,
}

/// Ticks held by their fault.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize)]
pub struct HeldByFault {
    /// q or q̇ not finite.
    pub non_finite_state: usize,
    /// The model's dynamics could not be evaluated.
    pub dynamics: usize,
    /// A CLF could not be evaluated.
    pub clf: usize,
    /// Neither the QP nor its fallback was solved.
    pub qp_not_solved: usize,
    /// The state outside the model's domain.
    pub outside_domain: usize,
    /// The QP's wrench is one the ground cannot give.
    pub wrench: usize,
    /// τ outside its range (a stale step latch).
    pub phase_out_of_range: usize,
    /// The controller was not set up.
    pub not_set_up: usize,
    /// A fault this summary does not know by name.
    pub other: usize,
}

/// Ticks by how their torques were obtained.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize)]
pub struct TickStatuses {
    /// The QP of the controller's mode was solved.
    pub solved: usize,
    /// It was not, and the same QP without the barriers and torque bounds was.
    pub solved_without_barriers: usize,
    /// No torques were computed; the last ones were held.
    pub held: usize,
    /// The held ticks by fault.
    pub held_by_fault: HeldByFault,
    /// A status this summary does not know by name.
    pub other: usize,
    /// Ticks on which the walking controller did not run (the robot loop held a frame,
    /// damped, or had its motors off: see `robot.statuses`).
    pub controller_not_run: usize,
}

impl TickStatuses {
    fn count(ticks: &[TickLog]) -> Self {
        let mut counts = Self::default();
        for tick in ticks {
            let Some(report) = &tick.report else {
                counts.controller_not_run += 1;
                continue;
            };
            match report.status {
                TickStatus::Solved => counts.solved += 1,
                TickStatus::SolvedWithoutBarriers(_) => counts.solved_without_barriers += 1,
                TickStatus::Held(fault) => {
                    counts.held += 1;
                    let f = &mut counts.held_by_fault;
                    *match fault {
                        Fault::NonFiniteState => &mut f.non_finite_state,
                        Fault::Dynamics(_) => &mut f.dynamics,
                        Fault::Clf(_) => &mut f.clf,
                        Fault::Qp(_) => &mut f.qp_not_solved,
                        Fault::OutsideDomain(_) => &mut f.outside_domain,
                        Fault::Wrench(_) => &mut f.wrench,
                        Fault::PhaseOutOfRange { .. } => &mut f.phase_out_of_range,
                        Fault::NotSetUp => &mut f.not_set_up,
                        _ => &mut f.other,
                    } += 1;
                }
                _ => counts.other += 1,
            }
        }
        counts
    }
}

/// The physical check that failed.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct FailureRecord {
    /// The failure's stable name (`slipping`, `tipping`, …).
    pub kind: &'static str,
    /// When, s.
    pub t_s: f64,
    /// Steps completed before it.
    pub step: usize,
    /// What happened, with the numbers.
    pub description: String,
}

impl From<&Failure> for FailureRecord {
    fn from(f: &Failure) -> Self {
        Self {
            kind: f.kind.name(),
            t_s: f.t,
            step: f.step,
            description: f.kind.to_string(),
        }
    }
}

/// Where the configuration came from.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Sources {
    /// The files read over the compiled-in configuration, in order.
    pub files: Vec<String>,
    /// The URDF the model was read from, if any.
    pub urdf: Option<String>,
    /// The model, in words.
    pub model: String,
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
    /// Smallest centre of pressure, m ahead of the ankle.
    pub cop_min_m: f64,
    /// Largest centre of pressure, m ahead of the ankle.
    pub cop_max_m: f64,
    /// Smallest F^fz, N.
    pub min_normal_force_n: f64,
    /// Largest |F^fx|/F^fz.
    pub max_friction_ratio: f64,
    /// |Λx|/Λz of the impact impulse.
    pub impact_friction_ratio: f64,
    /// Λz, N·s.
    pub impact_normal_impulse_ns: f64,
    /// The impact impulse's centre of pressure on the new stance sole, m ahead of its ankle.
    pub impact_cop_m: f64,
    /// Lowest point of the swing sole above the ground between 10 % and 90 % of the step, m.
    pub min_swing_clearance_m: f64,
    /// Largest |u| per joint, N·m.
    pub peak_torque_nm: JointValues,
}

/// The figures of a whole walk, as written to `summary.json`.
#[derive(Clone, Debug, Serialize)]
pub struct WalkSummary {
    /// [`SCHEMA`].
    pub schema: &'static str,
    /// The configuration's name.
    pub name: String,
    /// "CLF-CBF-QP" or "CLF-QP".
    pub controller: &'static str,
    /// Every step asked for was walked and every physical check held.
    pub walked: bool,
    /// Steps asked for.
    pub steps_requested: usize,
    /// Impacts reached.
    pub steps_completed: usize,
    /// Simulated time, s.
    pub duration_s: f64,
    /// null, or the physical check that failed.
    pub failure: Option<FailureRecord>,
    /// Smallest h − k of each CBF.
    pub min_cbf_margin: BarrierMargins,
    /// Ticks on which each barrier's row was in the QP that produced the torques (with the
    /// barriers on, every tick whose barrier could be evaluated).
    pub cbf_enforced_ticks: BarrierTicks,
    /// Ticks on which each barrier's row was binding (in the solution's active set).
    pub cbf_binding_ticks: BarrierTicks,
    /// The Clarabel comparison.
    pub clarabel: ClarabelCoverage,
    /// Most active-set changes in one tick.
    pub max_qp_iterations: u32,
    /// Ticks whose CLF-CBF-QP was not solved (the barriers then gave way, or neither QP
    /// solved and the torques were held).
    pub infeasible_ticks: usize,
    /// Ticks by status.
    pub tick_statuses: TickStatuses,
    /// Largest relaxation of each CLF.
    pub max_relaxation: Relaxations,
    /// The joint angles the walk started from, rad.
    pub q0_rad: JointValues,
    /// The joint rates it started with, rad/s.
    pub qdot0_rad_per_s: JointValues,
    /// Every value used, as a configuration file writes it: this block (or the whole
    /// summary.json) passed as `walk --config` walks this walk again.
    pub parameters: Config,
    /// Where the configuration came from.
    pub sources: Sources,
    /// One row per parameter whose value is not the thesis's own.
    pub changed_from_thesis: Vec<Change>,
    /// One entry per completed step.
    pub steps: Vec<StepSummary>,
    /// The sweep run this walk repeats (`walk --sweep-run`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub sweep_run: Option<SweepRun>,
    /// The robot loop: its statuses, rate estimate, touchdowns and supervisor (null on the
    /// privileged interface, where the plant's own state is the controller's).
    pub robot: Option<RobotSummary>,
    /// The firmware against the host (`hil`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub hil: Option<HilSummary>,
    /// The stale-torque rows' ticks, when the rows are on (`controller.stale_horizon`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub stale_rows: Option<StaleRowTicks>,
}

/// What the stale-torque rows did over a walk.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, serde::Deserialize)]
pub struct StaleRowTicks {
    /// Ticks that had the rows in their QP.
    pub on: usize,
    /// Of those, ticks with one of them active in the solution.
    pub binding: usize,
    /// Of those, ticks whose QP with them was not solved, solved again without them.
    pub dropped: usize,
}

impl StaleRowTicks {
    pub(crate) fn count(ticks: &[TickLog]) -> Self {
        let mut counts = Self::default();
        for reading in ticks.iter().filter_map(|t| t.report.as_ref()?.stale) {
            counts.on += 1;
            counts.binding += usize::from(reading.binding);
            counts.dropped += usize::from(reading.dropped);
        }
        counts
    }
}

fn steps(model: &BipedModel, trajectory: &Trajectory) -> Vec<StepSummary> {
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
        let [lx, lz, lm] = impact.impulse;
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
            impact_normal_impulse_ns: lz,
            impact_cop_m: (lm - foot.ankle_height * lx) / lz,
            min_swing_clearance_m: clearance,
            peak_torque_nm: JointValues::new(core::array::from_fn(|j| {
                samples
                    .iter()
                    .map(|s| s.torques[j].abs())
                    .fold(0.0, f64::max)
            })),
        });
        step_start = impact.t;
    }
    steps
}

fn margins(ticks: &[TickLog]) -> BarrierMargins {
    let smallest = |b: Barrier| {
        ticks
            .iter()
            .filter_map(|t| t.report.as_ref().map(|r| r.barriers[b as usize].margin))
            .filter(|m| m.is_finite())
            .reduce(f64::min)
    };
    BarrierMargins {
        cbf1_hip_velocity_mps: smallest(Barrier::HipVelocity),
        cbf2_foot_above_lower_m: smallest(Barrier::FootAboveLower),
        cbf3_foot_below_upper_m: smallest(Barrier::FootBelowUpper),
        cbf4_stance_knee_rad: smallest(Barrier::StanceKnee),
        cbf5_swing_slope_rad: smallest(Barrier::SwingSlope),
    }
}

fn coverage(checked: bool, ticks: &[TickLog]) -> ClarabelCoverage {
    let checks: Vec<&OracleCheck> = ticks.iter().flat_map(|t| &t.checks).collect();
    let count = |f: &dyn Fn(&OracleCheck) -> bool| checks.iter().filter(|c| f(c)).count();
    ClarabelCoverage {
        checked,
        qps_checked: checks.len(),
        compared: count(&|c| c.deviation.is_some()),
        status_disagreements: count(&|c| c.statuses_agree == Some(false)),
        reference_unsolved_at_both_tolerances: count(&|c| c.statuses_agree.is_none()),
        reference_failed_compared_at_default_tolerance: count(&|c| c.reference_failed),
        over_agreement_threshold: count(&|c| c.deviation.is_some_and(|d| d > AGREEMENT)),
        max_relative_difference_in_inputs: checked
            .then(|| checks.iter().filter_map(|c| c.deviation).reduce(f64::max))
            .flatten(),
    }
}

pub(super) fn summarise(
    settings: &WalkSettings,
    model: &BipedModel,
    initial: &InitialCondition,
    trajectory: &Trajectory,
    ticks: &[TickLog],
) -> WalkSummary {
    let max_relaxation = |i: usize| {
        ticks
            .iter()
            .filter_map(|t| t.report.and_then(|r| r.relaxations).map(|d| d[i]))
            .fold(0.0, f64::max)
    };
    let config = settings.config();
    let failure = match &trajectory.outcome {
        Outcome::Completed => None,
        Outcome::Failed(f) => Some(FailureRecord::from(f)),
    };
    WalkSummary {
        schema: SCHEMA,
        name: settings.name.clone(),
        controller: settings.controller.mode.label(),
        walked: failure.is_none() && trajectory.impacts.len() >= settings.steps,
        steps_requested: settings.steps,
        steps_completed: trajectory.impacts.len(),
        duration_s: trajectory.end_time,
        failure,
        min_cbf_margin: margins(ticks),
        cbf_enforced_ticks: BarrierTicks::count(ticks, |b| b.enforced),
        cbf_binding_ticks: BarrierTicks::count(ticks, |b| b.binding),
        clarabel: coverage(settings.cross_check, ticks),
        max_qp_iterations: ticks
            .iter()
            .filter_map(|t| t.report.as_ref().map(|r| r.qp_iterations))
            .max()
            .unwrap_or(0),
        infeasible_ticks: ticks
            .iter()
            .filter(|t| {
                t.report.as_ref().is_some_and(|r| {
                    matches!(
                        r.status,
                        TickStatus::SolvedWithoutBarriers(_) | TickStatus::Held(Fault::Qp(_))
                    )
                })
            })
            .count(),
        tick_statuses: TickStatuses::count(ticks),
        max_relaxation: Relaxations {
            delta1_hip_velocity: max_relaxation(0),
            delta2_joint_outputs: max_relaxation(1),
            delta3_swing_foot_angle: max_relaxation(2),
        },
        q0_rad: JointValues::of(&initial.q),
        qdot0_rad_per_s: JointValues::of(&initial.qd),
        sources: sources(&settings.provenance, &config),
        changed_from_thesis: thesis::changes(
            &config,
            &settings.provenance,
            settings.start.is_none(),
        ),
        parameters: config,
        steps: steps(model, trajectory),
        sweep_run: settings.sweep_run.clone(),
        robot: match &settings.interface {
            Interface::Robot(robot) => Some(robot_summary::summarise(
                robot,
                model,
                trajectory,
                ticks,
                settings.clock.rate,
            )),
            Interface::Privileged => None,
        },
        hil: None,
        stale_rows: settings
            .stale_rows
            .is_on()
            .then(|| StaleRowTicks::count(ticks)),
    }
}

fn sources(provenance: &Provenance, config: &Config) -> Sources {
    Sources {
        files: provenance
            .files
            .iter()
            .map(|f| f.display().to_string())
            .collect(),
        urdf: provenance.urdf.as_ref().map(|u| u.display().to_string()),
        model: provenance.model_source(config),
    }
}
