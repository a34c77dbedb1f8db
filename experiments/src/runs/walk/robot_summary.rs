//! What `summary.json` says of the robot loop (its `robot` block): how each tick went, how
//! well the loop estimated the joint rates (against the plant's true rates), when it saw
//! each touchdown (against the plant's impact), what it measured of each landing, and what
//! its supervisor and limits did.
//!
//! Owns that block's schema and its computation from the plant's and the loop's records;
//! the loop itself is `controller::robot`.

use controller::biped::{BipedModel, Joint, Kinematics, index};
use controller::robot::{
    Leg, MOTORS, MotorTorques, RobotStatus, SupervisorState, TouchdownSource, to_motors,
};
use plant::Trajectory;
use serde::Serialize;

use super::record::TickLog;
use super::{INITIAL_STANCE, RobotInterface};

/// One value per motor, by the motors' names.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct MotorValues {
    /// Left hip.
    pub left_hip: f64,
    /// Left knee.
    pub left_knee: f64,
    /// Left ankle.
    pub left_ankle: f64,
    /// Right hip.
    pub right_hip: f64,
    /// Right knee.
    pub right_knee: f64,
    /// Right ankle.
    pub right_ankle: f64,
}

impl MotorValues {
    fn new(v: MotorTorques) -> Self {
        let [
            left_hip,
            left_knee,
            left_ankle,
            right_hip,
            right_knee,
            right_ankle,
        ] = v;
        Self {
            left_hip,
            left_knee,
            left_ankle,
            right_hip,
            right_knee,
            right_ankle,
        }
    }
}

/// Ticks by what the loop did.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize)]
pub struct LoopStatuses {
    /// Waiting for a first valid frame.
    pub waiting: usize,
    /// The walking controller ran.
    pub walking: usize,
    /// No frame to act on: the last torques held.
    pub held: usize,
    /// Damping after a fall or a sustained hold.
    pub safe_damping: usize,
    /// Motors off.
    pub motors_off: usize,
    /// Not set up, or a status this summary does not know.
    pub other: usize,
}

/// The rate estimate against the plant's true joint rates, over every tick the loop
/// estimated on.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct RateErrors {
    /// The estimator (`model_based`, `alpha_beta`, `finite_difference`, or `measured`).
    pub estimator: &'static str,
    /// The ticks compared (the loop walking, with a plant sample to compare with): the
    /// figures below are over these, so a walk that fell early has few.
    pub ticks_compared: usize,
    /// Root-mean-square error per motor, rad/s.
    pub rms_rad_per_s: MotorValues,
    /// Largest error per motor, rad/s.
    pub max_rad_per_s: MotorValues,
    /// Root-mean-square error over every motor and tick, rad/s.
    pub rms_all_rad_per_s: f64,
    /// Largest error over every motor and tick, rad/s.
    pub max_all_rad_per_s: f64,
    /// The same root-mean-square, leaving out the ticks from each impact to 20 ms after it
    /// (where the truth jumps), rad/s.
    pub rms_between_impacts_rad_per_s: f64,
}

/// One impact of the plant and the loop's touchdown for it.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct TouchdownRecord {
    /// The step the impact ended (0 first).
    pub step: usize,
    /// The plant's impact, s.
    pub impact_s: f64,
    /// The tick the loop detected it, s.
    pub detected_s: f64,
    /// Detection after the impact, in control periods (the first tick after an impact
    /// inside a period is less than one; negative: declared before it, as a kinematic
    /// touchdown may be). The detection nearest the impact (within half the time to the
    /// impacts either side) is its.
    pub delay_ticks: f64,
    /// How the loop saw it: `contact`, `kinematic`, `weight_transfer`.
    pub source: &'static str,
    /// The landing's height above the previous stance sole, as the loop measured it, m.
    pub measured_height_m: f64,
    /// The same, from the plant's impact state, m.
    pub true_height_m: f64,
}

/// The robot loop over the walk.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RobotSummary {
    /// Encoder counts per joint revolution (the first motor's; all are the same unless a
    /// configuration says otherwise).
    pub encoder_counts_per_revolution: u32,
    /// Ticks by what the loop did.
    pub statuses: LoopStatuses,
    /// Ticks whose frame the loop rejected.
    pub frames_rejected: usize,
    /// How well the joint rates were estimated.
    pub rate_error: RateErrors,
    /// One per plant impact, with the loop's detection (impacts it did not detect before the
    /// next one, or the end, are in `missed_touchdowns`).
    pub touchdowns: Vec<TouchdownRecord>,
    /// The largest |delay| of a detected touchdown, control periods (null with none).
    pub max_touchdown_delay_ticks: Option<f64>,
    /// Impacts the loop did not detect.
    pub missed_touchdowns: usize,
    /// Touchdowns the loop declared without an impact to go with them.
    pub spurious_touchdowns: usize,
    /// The supervisor's state at the end (`walking`, `safe_damping`, `motors_off`, …).
    pub supervisor_at_end: &'static str,
    /// The first time the supervisor stopped the walk, and why (null if it never did).
    pub safety_stop: Option<SafetyStop>,
    /// Ticks on which the saturation acted on some motor.
    pub saturated_ticks: usize,
    /// Ticks on which the rate limit acted on some motor.
    pub rate_limited_ticks: usize,
}

/// The tick on which the supervisor left walking for safe damping.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SafetyStop {
    /// s.
    pub t_s: f64,
    /// The cause's stable name (`torso_pitch`, `hip_height`, `foot_roll`, `sustained_hold`,
    /// `watchdog`).
    pub cause: &'static str,
    /// The cause with its measured value.
    pub description: String,
}

/// The touchdown source's stable name.
#[must_use]
pub fn source_name(source: TouchdownSource) -> &'static str {
    match source {
        TouchdownSource::Contact => "contact",
        TouchdownSource::Kinematic => "kinematic",
        TouchdownSource::WeightTransfer => "weight_transfer",
    }
}

/// The plant's stance leg during step `step`.
fn plant_stance(step: usize) -> Leg {
    if step.is_multiple_of(2) {
        INITIAL_STANCE
    } else {
        INITIAL_STANCE.other()
    }
}

/// The `robot` block, when the walk ran the robot loop.
pub(super) fn summarise(
    robot: &RobotInterface,
    model: &BipedModel,
    trajectory: &Trajectory,
    ticks: &[TickLog],
    rate: f64,
) -> RobotSummary {
    let mut statuses = LoopStatuses::default();
    let mut frames_rejected = 0;
    let (mut saturated_ticks, mut rate_limited_ticks) = (0, 0);
    for tick in ticks {
        let Some(r) = &tick.robot else { continue };
        match r.output.status {
            RobotStatus::Waiting => statuses.waiting += 1,
            RobotStatus::Walking(_) => statuses.walking += 1,
            RobotStatus::Held(problem) => {
                statuses.held += 1;
                if matches!(problem, controller::robot::FrameProblem::Rejected(_)) {
                    frames_rejected += 1;
                }
            }
            RobotStatus::SafeDamping(_) => statuses.safe_damping += 1,
            RobotStatus::MotorsOff(_) => statuses.motors_off += 1,
            _ => statuses.other += 1,
        }
        let limits = r.output.diagnostics.limits;
        saturated_ticks += usize::from(limits.saturated != 0);
        rate_limited_ticks += usize::from(limits.rate_limited != 0);
    }
    let supervisor_at_end = ticks
        .iter()
        .rev()
        .find_map(|t| t.robot.map(|r| r.output.diagnostics.supervisor))
        .unwrap_or(SupervisorState::Starting)
        .name();
    let safety_stop = ticks
        .iter()
        .find_map(|t| match t.robot?.output.diagnostics.supervisor {
            SupervisorState::SafeDamping { cause } => Some(SafetyStop {
                t_s: t.t,
                cause: cause.name(),
                description: cause.to_string(),
            }),
            _ => None,
        });
    let (touchdowns, missed, spurious) = touchdowns(model, trajectory, ticks, rate);
    RobotSummary {
        encoder_counts_per_revolution: robot.parameters.sensors.counts_per_revolution[0],
        statuses,
        frames_rejected,
        rate_error: rate_errors(robot, trajectory, ticks, rate),
        max_touchdown_delay_ticks: touchdowns
            .iter()
            .map(|t| t.delay_ticks.abs())
            .reduce(f64::max),
        touchdowns,
        missed_touchdowns: missed,
        spurious_touchdowns: spurious,
        supervisor_at_end,
        safety_stop,
        saturated_ticks,
        rate_limited_ticks,
    }
}

fn rate_errors(
    robot: &RobotInterface,
    trajectory: &Trajectory,
    ticks: &[TickLog],
    rate: f64,
) -> RateErrors {
    let estimator = match robot.parameters.sensors.rates {
        controller::robot::RateSource::Measured => "measured",
        controller::robot::RateSource::Estimated => robot.parameters.estimator.kind.name(),
    };
    let impacts: Vec<f64> = trajectory.impacts.iter().map(|i| i.t).collect();
    let settling = 0.02_f64.max(2.0 / rate);
    let mut sum = [0.0; MOTORS];
    let mut max = [0.0_f64; MOTORS];
    let (mut n, mut between_sum, mut between_n) = (0usize, 0.0, 0usize);
    for (tick, sample) in ticks.iter().zip(&trajectory.samples) {
        let Some(r) = &tick.robot else { continue };
        if !matches!(r.output.status, RobotStatus::Walking(_)) {
            continue;
        }
        let joints = Joint::ALL.map(|j| sample.state.qd[j.coordinate()]);
        let truth = to_motors(&joints, plant_stance(sample.step));
        let near_impact = impacts
            .iter()
            .any(|&t| sample.t >= t - 1e-12 && sample.t < t + settling);
        n += 1;
        for (m, (est, true_rate)) in r.output.diagnostics.rates.iter().zip(truth).enumerate() {
            let e = est - true_rate;
            sum[m] += e * e;
            max[m] = max[m].max(e.abs());
            if !near_impact {
                between_sum += e * e;
            }
        }
        if !near_impact {
            between_n += MOTORS;
        }
    }
    let rms = |s: f64, count: usize| {
        if count == 0 {
            f64::NAN
        } else {
            (s / count as f64).sqrt()
        }
    };
    RateErrors {
        estimator,
        ticks_compared: n,
        rms_rad_per_s: MotorValues::new(sum.map(|s| rms(s, n))),
        max_rad_per_s: MotorValues::new(max),
        rms_all_rad_per_s: rms(sum.iter().sum(), n * MOTORS),
        max_all_rad_per_s: max.iter().copied().fold(0.0, f64::max),
        rms_between_impacts_rad_per_s: rms(between_sum, between_n),
    }
}

/// Each plant impact with the first detection after it (and before the next impact), the
/// impacts with none, and the detections matched to no impact.
fn touchdowns(
    model: &BipedModel,
    trajectory: &Trajectory,
    ticks: &[TickLog],
    rate: f64,
) -> (Vec<TouchdownRecord>, usize, usize) {
    let ankle = model.parameters().foot.ankle_height;
    let detections: Vec<(f64, controller::robot::Touchdown)> = ticks
        .iter()
        .filter_map(|t| {
            t.robot
                .and_then(|r| r.output.diagnostics.touchdown)
                .map(|d| (t.t, d))
        })
        .collect();
    let mut used = vec![false; detections.len()];
    let mut records = Vec::new();
    let mut missed = 0;
    // A detection belongs to the impact nearest it: a contact sees an impact after it, a
    // kinematic touchdown (the sole's crossing predicted within the coming period) may be
    // declared before it.
    let midpoint = |k: usize| {
        let (a, b) = (&trajectory.impacts[k - 1], &trajectory.impacts[k]);
        0.5 * (a.t + b.t)
    };
    for (k, impact) in trajectory.impacts.iter().enumerate() {
        let from = if k == 0 {
            f64::NEG_INFINITY
        } else {
            midpoint(k)
        };
        let until = if k + 1 < trajectory.impacts.len() {
            midpoint(k + 1)
        } else {
            f64::INFINITY
        };
        let found = detections
            .iter()
            .enumerate()
            .find(|(i, (t, _))| !used[*i] && *t >= from && *t < until);
        let Some((i, (t, detection))) = found else {
            // A walk that stops at its last step's impact ends before the loop's next frame.
            let ended_there = k + 1 == trajectory.impacts.len() && trajectory.end_time <= impact.t;
            if !ended_there {
                missed += 1;
            }
            continue;
        };
        used[i] = true;
        let before = Kinematics::at_rest(&impact.before.q);
        let stance_sole = impact.before.q[index::PZ] - ankle;
        records.push(TouchdownRecord {
            step: k,
            impact_s: impact.t,
            detected_s: *t,
            delay_ticks: (t - impact.t) * rate,
            source: source_name(detection.source),
            measured_height_m: detection.height,
            true_height_m: model.swing_height(&before).value - stance_sole,
        });
    }
    let spurious = used.iter().filter(|u| !**u).count();
    (records, missed, spurious)
}
