//! The commanded speed (issue 21): a walk told a speed schedule moves between the shipped
//! speed gaits (`gaits/speed-V.toml`, 0.02 m/s apart) by switching the walking controller's
//! gait at an impact, one neighbouring gait at a time.
//!
//! A schedule is `V@STEP,V@STEP,…` ([`SpeedSchedule::parse`]): from step STEP (the step that
//! begins after STEP landings; the first entry's STEP is 0) the command is V m/s. The gait in
//! use on a step ([`SpeedCommand::plan`]) starts at the first command and moves one neighbour
//! towards the command in force, at most once every `steps_per_change` steps. What a switch
//! changes is what differs between the gait files: the desired outputs (α, v_hip, τ's step
//! time), f_l and f_u, V_max and the γ ([`GaitParts`]); every other parameter of the walk is
//! the first gait's, and [`SpeedCommand::new`] refuses gaits that differ in anything else.
//! The switch itself is the controller's (`WalkingController::switch_gait_at`, feature
//! `gait-switch`): on the first tick of the new step, the tick that sees the impact.
//!
//! Owns the schedule, the plan, the switching during the walk and what is measured of it
//! (`speed_command.json`, `speed_command.svg`); does not own the walk or its checks.

use std::fmt;

use controller::biped::output;
use controller::walking::barriers::WalkingBarriers;
use controller::walking::{BarrierParameters, BoundaryFunctions, Gait, WalkingParameters};
use controller::walking::{TickStatus, WalkingController};
use serde::Serialize;

use super::WalkRun;
use crate::plot::{PlotError, Series, colors, line_plot};

/// The speeds of the shipped speed gaits, m/s (`gaits/speed-V.toml`, V with two decimals).
pub const SHIPPED_SPEEDS: [f64; 13] = [
    0.08, 0.10, 0.12, 0.14, 0.16, 0.18, 0.20, 0.22, 0.24, 0.26, 0.28, 0.30, 0.32,
];

/// The file name of the shipped gait for `speed`: `speed-0.10.toml`.
#[must_use]
pub fn gait_file_name(speed: f64) -> String {
    format!("speed-{speed:.2}.toml")
}

/// What a gait switch changes: the parts of the walking parameters that differ between the
/// speed gaits.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GaitParts {
    /// The desired outputs (α, v_hip, the step time).
    pub gait: Gait,
    /// f_l and f_u.
    pub boundaries: BoundaryFunctions,
    /// V_max and the γ (c_nsl and k_nsl too).
    pub barriers: BarrierParameters,
}

impl GaitParts {
    /// The parts of `parameters`.
    #[must_use]
    pub fn of(parameters: &WalkingParameters) -> Self {
        Self {
            gait: parameters.gait,
            boundaries: parameters.boundaries,
            barriers: parameters.barriers,
        }
    }

    /// `parameters` with these parts.
    #[must_use]
    pub fn in_(&self, parameters: &WalkingParameters) -> WalkingParameters {
        WalkingParameters {
            gait: self.gait,
            boundaries: self.boundaries,
            barriers: self.barriers,
            ..*parameters
        }
    }
}

/// From step `from_step` on, the command is `speed`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct SpeedChange {
    /// The step (landings before it) from which the command holds.
    pub from_step: u32,
    /// m/s.
    pub speed: f64,
}

/// A speed schedule: the commands in the order of their steps, the first at step 0.
#[derive(Clone, Debug, PartialEq)]
pub struct SpeedSchedule {
    /// At least one; steps strictly increasing from 0.
    pub changes: Vec<SpeedChange>,
}

/// Why a speed schedule or its gaits were refused.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum ScheduleError {
    /// Nothing in it.
    Empty,
    /// An entry is not `SPEED@STEP`.
    Entry {
        /// The entry as written.
        entry: String,
    },
    /// A speed is not a finite number.
    Speed {
        /// The entry as written.
        entry: String,
    },
    /// A step is not an integer in [0, 4294967295].
    Step {
        /// The entry as written.
        entry: String,
    },
    /// A speed with no gait.
    UnknownSpeed {
        /// m/s, as written.
        speed: f64,
        /// The speeds there are gaits for, m/s.
        known: Vec<f64>,
    },
    /// The first entry is not at step 0.
    FirstNotAtZero {
        /// Its step.
        step: u32,
    },
    /// A step not after the one before it.
    NotIncreasing {
        /// The step before.
        previous: u32,
        /// This step.
        step: u32,
    },
    /// A step at or beyond the walk's last.
    BeyondWalk {
        /// The entry's step.
        step: u32,
        /// Steps the walk walks.
        steps: usize,
    },
    /// Fewer than one step between gait changes.
    StepsPerChange,
    /// A gait whose parameters, besides what a switch changes, differ from the first's.
    GaitDiffers {
        /// m/s.
        speed: f64,
        /// What differs (a walking-parameters section).
        what: &'static str,
    },
    /// A gait the controller refuses (its parameters or its barriers).
    GaitInvalid {
        /// m/s.
        speed: f64,
        /// Why.
        reason: String,
    },
}

impl fmt::Display for ScheduleError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Empty => write!(f, "the speed schedule is empty (SPEED@STEP,SPEED@STEP,…)"),
            Self::Entry { entry } => {
                write!(
                    f,
                    "`{entry}` is not SPEED@STEP (e.g. 0.10@0: 0.10 m/s from step 0)"
                )
            }
            Self::Speed { entry } => write!(f, "`{entry}`: the speed is not a finite number"),
            Self::Step { entry } => write!(
                f,
                "`{entry}`: the step is not an integer in [0, 4294967295]"
            ),
            Self::UnknownSpeed { speed, known } => {
                let known: Vec<String> = known.iter().map(|v| format!("{v:.2}")).collect();
                write!(
                    f,
                    "no gait for {speed} m/s (there are gaits for {} m/s)",
                    known.join(", ")
                )
            }
            Self::FirstNotAtZero { step } => write!(
                f,
                "the first speed is from step {step}; it must be from step 0 (the walk's start)"
            ),
            Self::NotIncreasing { previous, step } => write!(
                f,
                "step {step} after step {previous}: the steps must increase strictly"
            ),
            Self::BeyondWalk { step, steps } => write!(
                f,
                "step {step} is not within the walk's {steps} steps (0 to {})",
                steps.saturating_sub(1)
            ),
            Self::StepsPerChange => write!(f, "the steps per gait change must be at least 1"),
            Self::GaitDiffers { speed, what } => write!(
                f,
                "the gait for {speed:.2} m/s differs from the first in its {what} (a switch \
                 changes only the gait, the boundaries and the barriers)"
            ),
            Self::GaitInvalid { speed, reason } => {
                write!(f, "the gait for {speed:.2} m/s is refused: {reason}")
            }
        }
    }
}

impl std::error::Error for ScheduleError {}

/// Two speeds name the same gait if they agree to 0.1 mm/s (they are written with two
/// decimals).
fn same_speed(a: f64, b: f64) -> bool {
    (a - b).abs() < 1e-4
}

impl SpeedSchedule {
    /// Parses `SPEED@STEP,SPEED@STEP,…` (spaces allowed around each part): each SPEED one of
    /// `speeds`, the first STEP 0, the steps strictly increasing.
    pub fn parse(text: &str, speeds: &[f64]) -> Result<Self, ScheduleError> {
        let mut changes: Vec<SpeedChange> = Vec::new();
        for entry in text.split(',').map(str::trim) {
            if entry.is_empty() && text.trim().is_empty() {
                return Err(ScheduleError::Empty);
            }
            let (speed, step) = entry.split_once('@').ok_or_else(|| ScheduleError::Entry {
                entry: entry.to_owned(),
            })?;
            let speed: f64 = speed
                .trim()
                .parse()
                .ok()
                .filter(|v: &f64| v.is_finite())
                .ok_or_else(|| ScheduleError::Speed {
                    entry: entry.to_owned(),
                })?;
            let step: u32 = step.trim().parse().map_err(|_| ScheduleError::Step {
                entry: entry.to_owned(),
            })?;
            let Some(&known) = speeds.iter().find(|&&v| same_speed(v, speed)) else {
                return Err(ScheduleError::UnknownSpeed {
                    speed,
                    known: speeds.to_vec(),
                });
            };
            match changes.last() {
                None if step != 0 => return Err(ScheduleError::FirstNotAtZero { step }),
                Some(last) if step <= last.from_step => {
                    return Err(ScheduleError::NotIncreasing {
                        previous: last.from_step,
                        step,
                    });
                }
                _ => {}
            }
            changes.push(SpeedChange {
                from_step: step,
                speed: known,
            });
        }
        if changes.is_empty() {
            return Err(ScheduleError::Empty);
        }
        Ok(Self { changes })
    }

    /// The command on step `step`, m/s.
    #[must_use]
    pub fn command_at(&self, step: u32) -> f64 {
        self.changes
            .iter()
            .rev()
            .find(|c| c.from_step <= step)
            .or(self.changes.first())
            .map_or(f64::NAN, |c| c.speed)
    }

    /// The schedule as [`SpeedSchedule::parse`] reads it.
    #[must_use]
    pub fn text(&self) -> String {
        let entries: Vec<String> = self
            .changes
            .iter()
            .map(|c| format!("{:.2}@{}", c.speed, c.from_step))
            .collect();
        entries.join(",")
    }
}

/// A speed command: the gaits it may use, the schedule, and how often the gait may change.
#[derive(Clone, Debug, PartialEq)]
pub struct SpeedCommand {
    /// The gaits' speeds, increasing, m/s; neighbours are adjacent entries.
    pub speeds: Vec<f64>,
    /// Each speed's gait.
    pub gaits: Vec<GaitParts>,
    /// The commands.
    pub schedule: SpeedSchedule,
    /// At least this many steps on a gait before the next change (1: a neighbour per step).
    pub steps_per_change: u32,
    /// How long the desired outputs blend from where the old gait's impact left them into
    /// the new gait's, as a fraction of the new gait's step time (0: they jump;
    /// `WalkingController::switch_gait_at`). [`SpeedCommand::new`] sets
    /// [`DEFAULT_TRANSITION`].
    pub transition: f64,
}

/// The default of [`SpeedCommand::transition`]: 0.6 of the new gait's step.
/// `scripts/switch-transition-search` (docs/speed_gaits/command/transition_search.txt) walked
/// every neighbouring switch and the schedule 0.10 → 0.32 → 0.08 m/s at 0, 0.25, 0.4, 0.5,
/// 0.6, 0.75 and 1: all of them walk at 0.5 and 0.6 only; of the two, 0.6 left the schedule
/// fewer steps on the QP's centre-of-pressure row and smaller CLF relaxations.
pub const DEFAULT_TRANSITION: f64 = 0.6;

impl SpeedCommand {
    /// The command for `schedule` over the gaits `gaits` (speed, walking parameters), checked:
    /// every gait valid for the controller, each differing from the first only in what a
    /// switch changes, every commanded speed among them, `steps_per_change` ≥ 1.
    pub fn new(
        mut gaits: Vec<(f64, WalkingParameters)>,
        schedule: SpeedSchedule,
        steps_per_change: u32,
    ) -> Result<Self, ScheduleError> {
        if steps_per_change == 0 {
            return Err(ScheduleError::StepsPerChange);
        }
        gaits.sort_by(|a, b| a.0.total_cmp(&b.0));
        let Some((_, first)) = gaits.first() else {
            return Err(ScheduleError::Empty);
        };
        let speeds: Vec<f64> = gaits.iter().map(|g| g.0).collect();
        for change in &schedule.changes {
            if !speeds.iter().any(|&v| same_speed(v, change.speed)) {
                return Err(ScheduleError::UnknownSpeed {
                    speed: change.speed,
                    known: speeds,
                });
            }
        }
        for (speed, p) in &gaits {
            let speed = *speed;
            let differs = |what| Err(ScheduleError::GaitDiffers { speed, what });
            if p.clf != first.clf {
                return differs("CLFs");
            }
            if p.contact != first.contact {
                return differs("contact parameters");
            }
            if p.domain != first.domain {
                return differs("domain");
            }
            if p.torque_limit != first.torque_limit || p.actuation_delay != first.actuation_delay {
                return differs("torque limit or actuation delay");
            }
            if p.mode != first.mode || p.qp != first.qp {
                return differs("mode or QP settings");
            }
            let invalid = |reason: String| ScheduleError::GaitInvalid { speed, reason };
            p.validate().map_err(|e| invalid(e.to_string()))?;
            WalkingBarriers::new(&p.barriers, &p.boundaries).map_err(|e| invalid(e.to_string()))?;
        }
        Ok(Self {
            speeds,
            gaits: gaits.iter().map(|(_, p)| GaitParts::of(p)).collect(),
            schedule,
            steps_per_change,
            transition: DEFAULT_TRANSITION,
        })
    }

    fn index_of(&self, speed: f64) -> usize {
        self.speeds
            .iter()
            .position(|&v| same_speed(v, speed))
            .unwrap_or(0)
    }

    /// The gait (an index into `speeds`) in use on each of steps 0 to `steps` − 1: the first
    /// command's on step 0; on each later step one neighbour nearer the command in force if
    /// the gait has been in use `steps_per_change` steps, else the same.
    #[must_use]
    pub fn plan(&self, steps: usize) -> Vec<usize> {
        let mut plan = Vec::with_capacity(steps);
        let mut gait = self.index_of(self.schedule.command_at(0));
        let mut since = 0u32;
        for step in 0..steps {
            let wanted = self.index_of(self.schedule.command_at(step as u32));
            if step > 0 && gait != wanted && since >= self.steps_per_change {
                gait = if wanted > gait { gait + 1 } else { gait - 1 };
                since = 0;
            }
            plan.push(gait);
            since += 1;
        }
        plan
    }

    /// The first gait's parameters: `base` with its parts.
    #[must_use]
    pub fn first_parameters(&self, base: &WalkingParameters) -> WalkingParameters {
        let first = self.index_of(self.schedule.command_at(0));
        self.gaits.get(first).map_or(*base, |g| g.in_(base))
    }

    /// The longest nominal step of the gaits, s.
    #[must_use]
    pub fn longest_step(&self) -> f64 {
        self.gaits
            .iter()
            .map(|g| g.gait.step_time)
            .fold(0.0, f64::max)
    }
}

/// Switches the walking controller's gait as the plan says, one step ahead.
#[derive(Clone, Debug)]
pub(crate) struct Switcher {
    plan: Vec<usize>,
    gaits: Vec<GaitParts>,
    transition: f64,
    scheduled: Option<u32>,
}

impl Switcher {
    pub(crate) fn new(command: &SpeedCommand, steps: usize) -> Self {
        Self {
            plan: command.plan(steps + 1),
            gaits: command.gaits.clone(),
            transition: command.transition,
            scheduled: None,
        }
    }

    /// After a tick on step `step`: schedules the next step's gait if it is another.
    pub(crate) fn after_tick(&mut self, step: u32, controller: &mut WalkingController) {
        let next = step + 1;
        let (Some(&now), Some(&then)) =
            (self.plan.get(step as usize), self.plan.get(next as usize))
        else {
            return;
        };
        if now == then || self.scheduled == Some(next) {
            return;
        }
        if let Some(g) = self.gaits.get(then) {
            // Every gait was validated by `SpeedCommand::new`, so the switch is accepted.
            if controller
                .switch_gait_at(next, &g.gait, &g.boundaries, &g.barriers, self.transition)
                .is_ok()
            {
                self.scheduled = Some(next);
            }
        }
    }
}

/// One step of a commanded walk.
#[derive(Clone, Debug, Serialize)]
pub struct CommandedStep {
    /// Step number (0 first).
    pub step: usize,
    /// The command in force, m/s.
    pub commanded_mps: f64,
    /// The speed of the gait in use, m/s (its file's name).
    pub gait_mps: f64,
    /// Whether the gait changed at this step's start.
    pub switched: bool,
    /// The step's length over its duration, m/s (the summary's `speed_mps`).
    pub speed_mps: f64,
    /// The largest |y₂ − y_{d,2}| of the five outputs on the step's first tick, rad.
    pub output_error_first_tick_rad: f64,
    /// The largest over the step, rad.
    pub max_output_error_rad: f64,
    /// The largest CLF relaxation |δ| over the step.
    pub max_relaxation: f64,
    /// Ticks of the step not solved with the barriers (fallback or held).
    pub ticks_not_solved: usize,
    /// The centre of pressure's smallest distance to the heel or the toe, m.
    pub cop_margin_m: f64,
}

/// A gait switch: where gait A's post-impact state lies for gait B.
#[derive(Clone, Debug, Serialize)]
pub struct Switch {
    /// The step it starts.
    pub step: usize,
    /// From this gait, m/s.
    pub from_mps: f64,
    /// To this one, m/s.
    pub to_mps: f64,
    /// The largest |y₂ − y_{d,2}| of the five outputs on the step's first tick, y_{d,2} the
    /// new gait's own (without the transition's correction), rad.
    pub output_error_rad: f64,
    /// V of CLF1–CLF3 on that tick.
    pub clf_values: [f64; 3],
    /// Whether the step was completed.
    pub completed: bool,
}

/// A command change and the steps it took.
#[derive(Clone, Debug, Serialize)]
pub struct CommandedChange {
    /// The step from which the command holds.
    pub from_step: u32,
    /// The gait in use before it, m/s.
    pub from_mps: f64,
    /// The command, m/s.
    pub to_mps: f64,
    /// The first step on the commanded gait, if reached.
    pub gait_reached_step: Option<usize>,
    /// The first step from which, until the next change or the walk's end, every step's
    /// speed is within [`SETTLED`] of the command, if any.
    pub settled_step: Option<usize>,
    /// `settled_step − from_step + 1`: the steps the change took, that one included.
    pub steps_taken: Option<usize>,
}

/// A step's speed within this of its command counts as settled, m/s (the gaits' own walks
/// are within 2.5 mm/s of their speeds: docs/speed_gaits.md).
pub const SETTLED: f64 = 0.005;

/// `speed_command.json`.
#[derive(Clone, Debug, Serialize)]
pub struct CommandSummary {
    /// The schedule as given.
    pub schedule: String,
    /// Steps on a gait before the next change.
    pub steps_per_change: u32,
    /// The switches' transition, a fraction of the new gait's step time.
    pub transition: f64,
    /// The gaits' speeds, m/s.
    pub speeds_mps: Vec<f64>,
    /// Each completed step.
    pub steps: Vec<CommandedStep>,
    /// Each gait switch the walk reached, the step it failed in too.
    pub switches: Vec<Switch>,
    /// Each change of the command after the first.
    pub changes: Vec<CommandedChange>,
    /// The largest |speed − command| over the steps settled after each change, m/s.
    pub max_settled_speed_error_mps: Option<f64>,
}

impl WalkRun {
    /// What the walk measured of its speed command, if it had one.
    #[must_use]
    pub fn command_summary(&self) -> Option<CommandSummary> {
        let command = self.settings.speed_command.as_ref()?;
        let plan = command.plan(self.summary.steps.len());
        let foot = self.model.parameters().foot;
        let gait_speed = |i: usize| command.speeds.get(i).copied().unwrap_or(f64::NAN);
        let steps: Vec<CommandedStep> = self
            .summary
            .steps
            .iter()
            .enumerate()
            .map(|(k, s)| {
                let ticks: Vec<_> = self.ticks.iter().filter(|t| t.step as usize == k).collect();
                let error = |r: &controller::walking::TickReport| {
                    (0..5)
                        .map(|i| (r.outputs[output::STANCE_KNEE + i] - r.desired[i]).abs())
                        .fold(0.0, f64::max)
                };
                let first = ticks
                    .iter()
                    .find_map(|t| t.report.as_ref())
                    .map_or(f64::NAN, error);
                let max_error = ticks
                    .iter()
                    .filter_map(|t| t.report.as_ref())
                    .map(error)
                    .fold(0.0, f64::max);
                let max_relaxation = ticks
                    .iter()
                    .filter_map(|t| t.report.as_ref().and_then(|r| r.relaxations))
                    .flat_map(|d| d.map(f64::abs))
                    .fold(0.0, f64::max);
                let ticks_not_solved = ticks
                    .iter()
                    .filter(|t| {
                        !matches!(
                            t.report.as_ref().map(|r| r.status),
                            Some(TickStatus::Solved)
                        )
                    })
                    .count();
                let gait = plan.get(k).copied().unwrap_or(0);
                CommandedStep {
                    step: k,
                    commanded_mps: command.schedule.command_at(k as u32),
                    gait_mps: gait_speed(gait),
                    switched: k > 0 && plan.get(k - 1) != plan.get(k),
                    speed_mps: s.speed_mps,
                    output_error_first_tick_rad: first,
                    max_output_error_rad: max_error,
                    max_relaxation,
                    ticks_not_solved,
                    cop_margin_m: (s.cop_min_m + foot.heel).min(foot.toe - s.cop_max_m),
                }
            })
            .collect();
        let last_step = self.ticks.last().map_or(0, |t| t.step as usize);
        let full_plan = command.plan(last_step + 1);
        let switches = (1..=last_step)
            .filter(|&k| full_plan.get(k - 1) != full_plan.get(k))
            .map(|k| {
                let first = self
                    .ticks
                    .iter()
                    .filter(|t| t.step as usize == k)
                    .find_map(|t| t.report.as_ref());
                let to = full_plan.get(k).copied().unwrap_or(0);
                let new_gait = command.gaits.get(to).map(|g| g.gait);
                Switch {
                    step: k,
                    from_mps: gait_speed(full_plan.get(k - 1).copied().unwrap_or(0)),
                    to_mps: gait_speed(to),
                    output_error_rad: first.zip(new_gait).map_or(f64::NAN, |(r, gait)| {
                        let desired = gait.desired(r.tau).value;
                        (0..5)
                            .map(|i| (r.outputs[output::STANCE_KNEE + i] - desired[i]).abs())
                            .fold(0.0, f64::max)
                    }),
                    clf_values: first.map_or([f64::NAN; 3], |r| r.clf_values),
                    completed: k < steps.len(),
                }
            })
            .collect();
        let changes_in = &command.schedule.changes;
        let mut changes = Vec::new();
        let mut settled_errors = Vec::new();
        for (i, change) in changes_in.iter().enumerate().skip(1) {
            let start = change.from_step as usize;
            let end = changes_in
                .get(i + 1)
                .map_or(steps.len(), |c| (c.from_step as usize).min(steps.len()));
            let window = steps.get(start..end).unwrap_or(&[]);
            let reached = window
                .iter()
                .find(|s| same_speed(s.gait_mps, change.speed))
                .map(|s| s.step);
            // The first step from which every step to the window's end is within SETTLED.
            let mut settled = None;
            for s in window.iter().rev() {
                if (s.speed_mps - change.speed).abs() <= SETTLED {
                    settled = Some(s.step);
                } else {
                    break;
                }
            }
            if let Some(k) = settled {
                settled_errors.extend(
                    steps
                        .get(k..end)
                        .unwrap_or(&[])
                        .iter()
                        .map(|s| (s.speed_mps - change.speed).abs()),
                );
            }
            changes.push(CommandedChange {
                from_step: change.from_step,
                from_mps: plan
                    .get(start.saturating_sub(1))
                    .map_or(f64::NAN, |&g| gait_speed(g)),
                to_mps: change.speed,
                gait_reached_step: reached,
                settled_step: settled,
                steps_taken: settled.map(|k| k - start + 1),
            });
        }
        Some(CommandSummary {
            schedule: command.schedule.text(),
            steps_per_change: command.steps_per_change,
            transition: command.transition,
            speeds_mps: command.speeds.clone(),
            steps,
            switches,
            changes,
            max_settled_speed_error_mps: (!settled_errors.is_empty())
                .then(|| settled_errors.iter().copied().fold(0.0, f64::max)),
        })
    }

    /// `speed_command.svg`: each step's speed against its command and the gait in use.
    pub(super) fn command_figure(summary: &CommandSummary) -> Result<String, PlotError> {
        let steps = &summary.steps;
        let stairs = |f: &dyn Fn(&CommandedStep) -> f64| -> Vec<(f64, f64)> {
            steps
                .iter()
                .flat_map(|s| [(s.step as f64, f(s)), (s.step as f64 + 1.0, f(s))])
                .collect()
        };
        let command = stairs(&|s| s.commanded_mps);
        let gait = stairs(&|s| s.gait_mps);
        let speed: Vec<(f64, f64)> = steps
            .iter()
            .map(|s| (s.step as f64 + 0.5, s.speed_mps))
            .collect();
        line_plot(
            &format!(
                "speed per step against its command ({}, a gait change at most every {} step{})",
                summary.schedule,
                summary.steps_per_change,
                if summary.steps_per_change == 1 {
                    ""
                } else {
                    "s"
                }
            ),
            "step",
            "m/s",
            &[
                Series::dashed("command", &command, colors::DESIRED),
                Series::solid("gait in use", &gait, colors::BOUND),
                Series::points("step length / duration", &speed, colors::ACTUAL),
            ],
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_schedule_parses_and_bad_ones_are_named() {
        let s = SpeedSchedule::parse("0.10@0, 0.32@10,0.08@20", &SHIPPED_SPEEDS).unwrap();
        assert_eq!(s.changes.len(), 3);
        assert_eq!(s.command_at(9), 0.10);
        assert_eq!(s.command_at(10), 0.32);
        assert_eq!(s.command_at(25), 0.08);
        assert_eq!(s.text(), "0.10@0,0.32@10,0.08@20");
        let err = |t: &str| SpeedSchedule::parse(t, &SHIPPED_SPEEDS).unwrap_err();
        assert!(matches!(err(""), ScheduleError::Empty));
        assert!(matches!(err("0.11@0"), ScheduleError::UnknownSpeed { .. }));
        assert!(matches!(err("NaN@0"), ScheduleError::Speed { .. }));
        assert!(matches!(
            err("0.10@1"),
            ScheduleError::FirstNotAtZero { step: 1 }
        ));
        assert!(matches!(
            err("0.10@0,0.12@5,0.14@5"),
            ScheduleError::NotIncreasing {
                previous: 5,
                step: 5
            }
        ));
        assert!(matches!(err("0.10@-1"), ScheduleError::Step { .. }));
        assert!(matches!(err("0.10"), ScheduleError::Entry { .. }));
    }
}
