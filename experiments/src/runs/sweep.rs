//! The walking robustness sweep: seeded Monte Carlo over what the controller does not know
//! (the plant's masses and inertias, encoder quantisation and noise, delay, a push on the
//! torso, a step in the ground) and a torque bound, each run with the CLF-CBF-QP and the
//! CLF-QP from the same draws, so the two columns differ only by the barriers.
//!
//! Owns the conditions, the jobs and the record of one run; the table is `sweep/table.rs`'s. A run is one
//! [`super::walk::run`] with a [`Perturbation`]. Runs are independent: they go in parallel
//! over the cores, each appended to `runs.jsonl` as it finishes, so a sweep that stops can
//! be resumed (finished jobs are skipped), split with `--shard i/n` across machines, and its
//! parts combined by [`merge`].

use std::collections::BTreeMap;
use std::fs;
use std::io::Write as _;
use std::path::PathBuf;
use std::sync::Mutex;

use controller::biped::BipedParameters;
use controller::walking::ControlMode;
use indicatif::{ProgressBar, ProgressStyle};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use super::walk::{self, Perturbation, WalkSettings};
use crate::error::RunError;
use crate::output::{OutputDir, OutputError};
use plant::{Ground, Outcome, Push, Sensing};

mod records;
mod replay;
mod table;

use records::encode;
pub use records::{Records, SweepError, SweepIdentity, read_records};
pub use replay::{SweepRun, replay, replay_key};
use table::write_table;
pub use table::{TableRow, table};

/// The record file inside a sweep directory, one JSON object per finished run.
pub const RUNS_FILE: &str = "runs.jsonl";

/// Where the named-only conditions' streams start, past the standard conditions'
/// ([`Condition::named_only`]).
const NAMED_ONLY_STREAMS: usize = 1000;

/// How long a push lasts, s: a shove, short against a step of 0.84 s.
const PUSH_DURATION: f64 = 0.1;

/// One way the world differs from the controller's model.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Condition {
    /// Nothing differs.
    Nominal,
    /// Each of the plant's link masses and inertias scaled by its own factor drawn from
    /// [1 − spread, 1 + spread].
    ModelError {
        /// e.g. 0.1 for ±10 %.
        spread: f64,
    },
    /// Joint angles rounded to an encoder count, plus Gaussian noise on angles and rates.
    Sensing {
        /// Counts per revolution.
        counts: u32,
        /// σ on each joint angle, rad.
        angle_noise: f64,
        /// σ on each joint rate, rad/s.
        rate_noise: f64,
    },
    /// Torques applied this many ticks after the state they were computed from.
    Delay {
        /// Ticks.
        ticks: usize,
        /// The controller is told the delay (its `actuation_delay`), so it plans across an
        /// impact that falls within it.
        known: bool,
    },
    /// A horizontal force on the torso for 0.1 s, at a random phase of a random step
    /// (2..18), forward or backward at random.
    Push {
        /// Impulse, N·s.
        impulse: f64,
    },
    /// The ground ahead changes height at a random step (2..18) and stays there.
    Ground {
        /// Height change, m.
        height: f64,
    },
    /// Rough ground: from the third landing on, every landing's height uniform in
    /// ±`amplitude`, independent landing to landing.
    UnevenGround {
        /// m.
        amplitude: f64,
    },
    /// The torques arrive `ticks` after their state, and the controller is told `told`.
    MisjudgedDelay {
        /// The actual delay, ticks.
        ticks: usize,
        /// The controller's `actuation_delay`, ticks.
        told: usize,
    },
    /// Each of the plant's link lengths (calf, thigh) and centre-of-mass positions (calf,
    /// thigh, torso; the foot's forward and below the ankle) scaled by its own factor drawn
    /// from [1 − spread, 1 + spread]; the soles' geometry is the model's.
    Geometry {
        /// e.g. 0.05 for ±5 %.
        spread: f64,
    },
    /// The floor's friction coefficient is not the one the controller's μ_k assumes.
    Friction {
        /// The floor's μ.
        coefficient: f64,
    },
    /// The motors follow their torque commands as first-order lags.
    MotorLag {
        /// Time constant, s.
        time_constant: f64,
        /// The robot loop is told the time constant (`controller.motor_time_constant`).
        known: bool,
    },
}

impl Condition {
    /// The conditions of the README's robustness table.
    #[must_use]
    pub fn standard() -> Vec<Self> {
        vec![
            Self::Nominal,
            Self::ModelError { spread: 0.1 },
            Self::ModelError { spread: 0.2 },
            Self::Sensing {
                counts: 4096,
                angle_noise: 0.0,
                rate_noise: 0.01,
            },
            Self::Sensing {
                counts: 1024,
                angle_noise: 1e-3,
                rate_noise: 0.05,
            },
            Self::Delay {
                ticks: 1,
                known: false,
            },
            Self::Delay {
                ticks: 2,
                known: false,
            },
            Self::Push { impulse: 2.0 },
            Self::Push { impulse: 4.0 },
            Self::Push { impulse: 8.0 },
            Self::Ground { height: 0.01 },
            Self::Ground { height: -0.01 },
            // Last, so that the conditions before keep their streams of draws.
            Self::Delay {
                ticks: 1,
                known: true,
            },
            Self::Delay {
                ticks: 2,
                known: true,
            },
            // The robustness issue's rows, after those (same reason).
            Self::Ground { height: 0.02 },
            Self::Ground { height: -0.02 },
            Self::UnevenGround { amplitude: 0.01 },
            Self::MisjudgedDelay { ticks: 2, told: 1 },
            Self::Geometry { spread: 0.05 },
            Self::Friction { coefficient: 0.5 },
            Self::MotorLag {
                time_constant: 0.005,
                known: false,
            },
        ]
    }

    /// Conditions a sweep runs only when they are named (`--conditions`), so the whole
    /// sweep's table stays the standard conditions': the motor lag told to the robot loop
    /// (`controller.motor_time_constant`, host feature `motor-lag`). Their draws follow the
    /// standard conditions' streams, in this order.
    #[must_use]
    pub fn named_only() -> Vec<Self> {
        vec![Self::MotorLag {
            time_constant: 0.005,
            known: true,
        }]
    }

    /// The standard or named-only condition called `name` ([`Self::name`]), if there is
    /// one.
    #[must_use]
    pub fn from_name(name: &str) -> Option<Self> {
        Self::standard()
            .into_iter()
            .chain(Self::named_only())
            .find(|c| c.name() == name)
    }

    /// A stable name for tables and records.
    #[must_use]
    pub fn name(&self) -> String {
        match self {
            Self::Nominal => "nominal".into(),
            Self::ModelError { spread } => format!("mass_inertia_pm{:.0}pct", spread * 100.0),
            Self::Sensing {
                counts,
                angle_noise,
                rate_noise,
            } => format!("encoder_{counts}_noise_{angle_noise:e}_{rate_noise:e}"),
            Self::Delay { ticks, known } => {
                format!("delay_{ticks}_tick{}", if *known { "_known" } else { "" })
            }
            Self::Push { impulse } => format!("push_{impulse}Ns"),
            Self::Ground { height } => format!("ground_{:+.0}mm", height * 1000.0),
            Self::UnevenGround { amplitude } => {
                format!("uneven_ground_pm{:.0}mm", amplitude * 1000.0)
            }
            Self::MisjudgedDelay { ticks, told } => format!("delay_{ticks}_tick_told_{told}"),
            Self::Geometry { spread } => format!("lengths_com_pm{:.0}pct", spread * 100.0),
            Self::Friction { coefficient } => format!("floor_mu_{coefficient}"),
            Self::MotorLag {
                time_constant,
                known,
            } => format!(
                "motor_lag_{:.0}ms{}",
                time_constant * 1000.0,
                if *known { "_known" } else { "" }
            ),
        }
    }

    /// What it does, in words, for the table.
    #[must_use]
    pub fn description(&self) -> String {
        match self {
            Self::Nominal => "no perturbation".into(),
            Self::ModelError { spread } => {
                format!("plant masses and inertias ±{:.0} %", spread * 100.0)
            }
            Self::Sensing {
                counts,
                angle_noise,
                rate_noise,
            } => {
                format!("encoders {counts}/rev, σ_q = {angle_noise} rad, σ_q̇ = {rate_noise} rad/s")
            }
            Self::Delay { ticks, known } => format!(
                "{ticks} {} of delay, {}",
                if *ticks == 1 { "tick" } else { "ticks" },
                if *known {
                    "the controller told"
                } else {
                    "unknown to the controller"
                }
            ),
            Self::Push { impulse } => format!("±{impulse} N·s on the torso over 0.1 s"),
            Self::Ground { height } => format!("ground {:+.0} mm at a step", height * 1000.0),
            Self::UnevenGround { amplitude } => format!(
                "every landing's height uniform in ±{:.0} mm",
                amplitude * 1000.0
            ),
            Self::MisjudgedDelay { ticks, told } => {
                format!("{ticks} ticks of delay, the controller told {told}")
            }
            Self::Geometry { spread } => format!(
                "plant link lengths and centre-of-mass positions ±{:.0} %",
                spread * 100.0
            ),
            Self::Friction { coefficient } => {
                format!("floor μ = {coefficient} (the controller assumes 0.8)")
            }
            Self::MotorLag {
                time_constant,
                known,
            } => format!(
                "motors a first-order lag, τ = {:.0} ms{}",
                time_constant * 1000.0,
                if *known { ", the loop told" } else { "" }
            ),
        }
    }

    /// This condition's perturbation for run `draws` (already seeded for the run).
    fn perturbation(
        &self,
        nominal: &BipedParameters,
        step_time: f64,
        rng: &mut ChaCha8Rng,
        seed: u64,
    ) -> (Perturbation, Draws) {
        let mut perturbation = Perturbation::NONE;
        let mut draws = Draws::default();
        match *self {
            Self::Nominal => {}
            Self::ModelError { spread } => {
                let mut plant = *nominal;
                let factors: [f64; 8] = scale_factors(spread, rng);
                plant.foot.mass *= factors[0];
                plant.foot.inertia *= factors[1];
                plant.calf.mass *= factors[2];
                plant.calf.inertia *= factors[3];
                plant.thigh.mass *= factors[4];
                plant.thigh.inertia *= factors[5];
                plant.torso.mass *= factors[6];
                plant.torso.inertia *= factors[7];
                draws.mass_inertia_factors = Some(factors);
                perturbation.plant_model = Some(plant);
            }
            Self::Sensing {
                counts,
                angle_noise,
                rate_noise,
            } => {
                perturbation.sensing = Sensing {
                    encoder_counts: Some(counts),
                    angle_noise,
                    rate_noise,
                    delay_ticks: 0,
                    seed,
                };
            }
            Self::Delay { ticks, .. } | Self::MisjudgedDelay { ticks, .. } => {
                perturbation.sensing = Sensing {
                    delay_ticks: ticks,
                    ..Sensing::PERFECT
                };
            }
            Self::Push { impulse } => {
                let step = rng.random_range(2..18u32);
                let phase: f64 = rng.random();
                let sign = if rng.random::<bool>() { 1.0 } else { -1.0 };
                let start = (f64::from(step) + phase) * step_time;
                perturbation.push = Some(Push {
                    start,
                    duration: PUSH_DURATION,
                    force: sign * impulse / PUSH_DURATION,
                });
                draws.event_step = Some(step);
                draws.push_start = Some(start);
                draws.push_impulse = Some(sign * impulse);
            }
            Self::Ground { height } => {
                let step = rng.random_range(2..18u32);
                perturbation.ground = Some(Ground::Step { step, height });
                draws.event_step = Some(step);
            }
            Self::UnevenGround { amplitude } => {
                perturbation.ground = Some(Ground::Uneven {
                    from_step: 2,
                    amplitude,
                    seed,
                });
            }
            Self::Geometry { spread } => {
                let mut plant = *nominal;
                let factors: [f64; 7] = scale_factors(spread, rng);
                plant.calf.length *= factors[0];
                plant.thigh.length *= factors[1];
                plant.calf.com_from_lower_joint *= factors[2];
                plant.thigh.com_from_lower_joint *= factors[3];
                plant.torso.com_above_hip *= factors[4];
                plant.foot.com_forward *= factors[5];
                plant.foot.com_below_ankle *= factors[6];
                draws.geometry_factors = Some(factors);
                perturbation.plant_model = Some(plant);
            }
            Self::Friction { coefficient } => perturbation.ground_friction = Some(coefficient),
            Self::MotorLag { time_constant, .. } => {
                perturbation.motor_time_constant = time_constant;
            }
        }
        (perturbation, draws)
    }
}

/// `N` factors drawn uniformly from [1 − spread, 1 + spread], in order (the model-error
/// rows' scalings of the plant's parameters).
fn scale_factors<const N: usize>(spread: f64, rng: &mut ChaCha8Rng) -> [f64; N] {
    core::array::from_fn(|_| 1.0 + spread * (2.0 * rng.random::<f64>() - 1.0))
}

/// What a run drew, kept in its record so any run can be repeated and read.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Draws {
    /// Plant factors: foot mass, foot inertia, calf mass, calf inertia, thigh mass, thigh
    /// inertia, torso mass, torso inertia.
    pub mass_inertia_factors: Option<[f64; 8]>,
    /// Plant factors: calf length, thigh length, the calf's, the thigh's and the torso's
    /// centre-of-mass positions, the foot's centre of mass forward of and below the ankle.
    pub geometry_factors: Option<[f64; 7]>,
    /// The step of the push or the ground change.
    pub event_step: Option<u32>,
    /// When the push starts, s.
    pub push_start: Option<f64>,
    /// Its signed impulse, N·s.
    pub push_impulse: Option<f64>,
}

/// One run to do.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Job {
    /// Position in the whole sweep (the shard key).
    pub index: usize,
    /// The perturbation.
    pub condition: Condition,
    /// The CLF-CBF-QP, or the CLF-QP on the same draws.
    pub mode: ControlMode,
    /// The torque bound, N·m, if any.
    pub torque_limit: Option<f64>,
    /// Which draw of the condition (the same for both controllers and both bounds).
    pub run: usize,
}

/// Why a text is not a sweep run's key: which part, and what it had to be.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("{part} `{given}`: expected {expected}")]
pub struct KeyError {
    /// The part of `condition|controller|bound|run` that is wrong (or "key").
    pub part: &'static str,
    /// What was given for it.
    pub given: String,
    /// What it had to be.
    pub expected: String,
}

impl Job {
    /// The run that `key` names, as [`Job::key`] writes it: `condition|controller|bound|run`
    /// (e.g. `push_4Ns|clf-cbf-qp|30Nm|7`; the bound `none` or in (0, 1000] N·m; the run
    /// in 0..100000). Its `index` is 0: a key does not say where the job sits in a sweep.
    pub fn from_key(key: &str) -> Result<Self, KeyError> {
        let wrong = |part, given: &str, expected: String| KeyError {
            part,
            given: given.to_owned(),
            expected,
        };
        let parts: Vec<&str> = key.trim().split('|').collect();
        let [condition, controller, bound, run] = parts[..] else {
            return Err(wrong(
                "key",
                key,
                "condition|controller|bound|run, a key of runs.jsonl (e.g. push_4Ns|clf-cbf-qp|30Nm|7)"
                    .into(),
            ));
        };
        let condition = Condition::from_name(condition).ok_or_else(|| {
            let names: Vec<String> = Condition::standard().iter().map(Condition::name).collect();
            wrong(
                "condition",
                condition,
                format!("one of {}", names.join(", ")),
            )
        })?;
        let mode = ControlMode::from_name(controller)
            .ok_or_else(|| wrong("controller", controller, "clf-cbf-qp or clf-qp".into()))?;
        let torque_limit = match bound {
            "none" => None,
            _ => Some(
                bound
                    .strip_suffix("Nm")
                    .and_then(|b| b.parse::<f64>().ok())
                    .filter(|b| *b > 0.0 && *b <= 1000.0)
                    .ok_or_else(|| {
                        wrong(
                            "bound",
                            bound,
                            "none or a bound in (0, 1000] N·m, e.g. 30Nm".into(),
                        )
                    })?,
            ),
        };
        let run = run
            .parse::<usize>()
            .ok()
            .filter(|r| *r < 100_000)
            .ok_or_else(|| wrong("run", run, "a run number in 0..100000".into()))?;
        Ok(Self {
            index: 0,
            condition,
            mode,
            torque_limit,
            run,
        })
    }

    /// The record key: what identifies the run across resumptions and shards.
    #[must_use]
    pub fn key(&self) -> String {
        format!(
            "{}|{}|{}|{}",
            self.condition.name(),
            self.mode.name(),
            bound_name(self.torque_limit),
            self.run
        )
    }
}

fn bound_name(limit: Option<f64>) -> String {
    limit.map_or_else(|| "none".into(), |l| format!("{l}Nm"))
}

/// A sweep: the base configuration and what varies.
#[derive(Clone, Debug)]
pub struct SweepSettings {
    /// The walk every run starts from (its controller, model and gait).
    pub base: WalkSettings,
    /// The conditions.
    pub conditions: Vec<Condition>,
    /// Runs per condition, controller and bound.
    pub runs: usize,
    /// The torque bounds to try (`None`: unbounded, as the thesis).
    pub torque_limits: Vec<Option<f64>>,
    /// The controllers to run.
    pub controllers: Vec<ControlMode>,
    /// The seed of every draw.
    pub seed: u64,
    /// Run only jobs whose index is `shard.0` modulo `shard.1`.
    pub shard: (usize, usize),
}

impl SweepSettings {
    /// What the sweep's records depend on (see [`SweepIdentity`]).
    #[must_use]
    pub fn identity(&self) -> SweepIdentity {
        SweepIdentity {
            seed: self.seed,
            steps: self.base.steps,
            torque_limits: self.torque_limits.clone(),
            configuration: self.base.config(),
            step_transition: self.base.step_transition,
        }
    }

    /// Every job of the sweep, in a fixed order, before sharding. A condition, bound or
    /// controller listed twice is run once.
    #[must_use]
    pub fn jobs(&self) -> Vec<Job> {
        let mut jobs = Vec::new();
        for (c, condition) in self.conditions.iter().enumerate() {
            if self.conditions[..c].contains(condition) {
                continue;
            }
            for (b, &torque_limit) in self.torque_limits.iter().enumerate() {
                if self.torque_limits[..b].contains(&torque_limit) {
                    continue;
                }
                for (m, &mode) in self.controllers.iter().enumerate() {
                    if self.controllers[..m].contains(&mode) {
                        continue;
                    }
                    for run in 0..self.runs {
                        jobs.push(Job {
                            index: jobs.len(),
                            condition: *condition,
                            mode,
                            torque_limit,
                            run,
                        });
                    }
                }
            }
        }
        jobs
    }

    /// The walk of `job`, and what it drew. The draws depend on the seed, the condition and
    /// the run only, so both controllers and both bounds meet the same world; a standard
    /// condition's stream is its place in [`Condition::standard`], so a sweep of some of
    /// them draws what the whole sweep draws (any other condition's follows those).
    #[must_use]
    pub fn walk_settings(&self, job: &Job) -> (WalkSettings, Draws) {
        // A named-only condition's stream lies past any sweep's own conditions', so that
        // those keep theirs.
        let standard = Condition::standard();
        let stream = standard
            .iter()
            .position(|c| *c == job.condition)
            .or_else(|| {
                Condition::named_only()
                    .iter()
                    .position(|c| *c == job.condition)
                    .map(|i| standard.len() + NAMED_ONLY_STREAMS + i)
            })
            .or_else(|| {
                self.conditions
                    .iter()
                    .position(|c| *c == job.condition)
                    .map(|i| standard.len() + i)
            })
            .unwrap_or(0) as u64;
        let run_seed = self
            .seed
            .wrapping_mul(1_000_003)
            .wrapping_add(stream * 100_003 + job.run as u64);
        let mut rng = ChaCha8Rng::seed_from_u64(run_seed);
        let mut settings = self.base.clone();
        let (perturbation, draws) = job.condition.perturbation(
            &settings.model,
            settings.controller.gait.step_time,
            &mut rng,
            run_seed,
        );
        settings.perturbation = perturbation;
        let told = match job.condition {
            Condition::Delay { ticks, known: true } => Some(ticks),
            Condition::MisjudgedDelay { told, .. } => Some(told),
            _ => None,
        };
        if let Some(told) = told {
            settings.controller.actuation_delay = told as f64 / settings.clock.rate;
        }
        if let Condition::MotorLag {
            time_constant,
            known: true,
        } = job.condition
        {
            settings.motor_time_constant = time_constant;
        }
        settings.controller.torque_limit = job.torque_limit;
        settings.cross_check = false;
        settings.progress = false;
        settings.record_qps = false;
        if job.mode == ControlMode::ClfQp {
            settings = settings.without_barriers();
        }
        (settings, draws)
    }
}

/// The record of one finished run.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RunRecord {
    /// [`Job::key`].
    pub key: String,
    /// [`Condition::name`].
    pub condition: String,
    /// "clf-cbf-qp" or "clf-qp".
    pub controller: String,
    /// "none" or the bound.
    pub torque_bound: String,
    /// The draw.
    pub run: usize,
    /// Steps asked for.
    pub steps_requested: usize,
    /// Steps completed.
    pub steps_completed: usize,
    /// The failure's kind, if the run failed ("setup" if the walk could not start).
    pub failure: Option<String>,
    /// When it failed, s.
    pub failure_time: Option<f64>,
    /// The smallest margin of each CBF over the run (NaN when never evaluated), m or rad.
    pub min_cbf_margin: BTreeMap<String, f64>,
    /// Ticks on which each CBF's row was binding in the QP's solution (records written
    /// before the count existed read as none).
    #[serde(default)]
    pub cbf_binding_ticks: BTreeMap<String, usize>,
    /// Ticks whose CLF-CBF-QP was not solved.
    pub infeasible_ticks: usize,
    /// Ticks that held the last torques.
    pub held_ticks: usize,
    /// The stale-torque rows' ticks, when they are on (not written otherwise).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stale_rows: Option<walk::summary::StaleRowTicks>,
    /// What the run drew.
    pub draws: Draws,
}

impl RunRecord {
    /// Whether the run walked every step asked of it.
    #[must_use]
    pub fn completed(&self) -> bool {
        self.failure.is_none() && self.steps_completed >= self.steps_requested
    }
}

fn run_job(settings: &SweepSettings, job: &Job) -> RunRecord {
    let (walk_settings, draws) = settings.walk_settings(job);
    let mut record = RunRecord {
        key: job.key(),
        condition: job.condition.name(),
        controller: job.mode.name().into(),
        torque_bound: bound_name(job.torque_limit),
        run: job.run,
        steps_requested: walk_settings.steps,
        steps_completed: 0,
        failure: None,
        failure_time: None,
        min_cbf_margin: BTreeMap::new(),
        cbf_binding_ticks: BTreeMap::new(),
        infeasible_ticks: 0,
        held_ticks: 0,
        stale_rows: None,
        draws,
    };
    match walk::run(&walk_settings) {
        Ok(run) => {
            let s = &run.summary;
            record.steps_completed = s.steps_completed;
            if let Outcome::Failed(failure) = &run.trajectory.outcome {
                record.failure = Some(failure.kind.name().into());
                record.failure_time = Some(failure.t);
            }
            for (barrier, margin) in s.min_cbf_margin.by_barrier() {
                record
                    .min_cbf_margin
                    .insert(barrier.name().into(), margin.unwrap_or(f64::NAN));
            }
            for (barrier, ticks) in s.cbf_binding_ticks.by_barrier() {
                record
                    .cbf_binding_ticks
                    .insert(barrier.name().into(), ticks);
            }
            record.infeasible_ticks = s.infeasible_ticks;
            record.stale_rows = s.stale_rows;
            record.held_ticks = run
                .ticks
                .iter()
                .filter(|t| {
                    t.report.as_ref().is_some_and(|r| {
                        matches!(r.status, controller::walking::TickStatus::Held(_))
                    })
                })
                .count();
        }
        // A draw the controller refuses (e.g. a torque bound below the posture's need) is a
        // run that did not walk, recorded as such.
        Err(e) => {
            record.failure = Some(format!("setup: {e}"));
        }
    }
    record
}

/// The file that says which sweep a directory's records belong to.
pub const IDENTITY_FILE: &str = "sweep.json";

/// What a sweep did.
#[derive(Clone, Debug, Default)]
pub struct SweepReport {
    /// Jobs run now.
    pub ran: usize,
    /// Jobs in this shard.
    pub total: usize,
    /// Lines of `runs.jsonl` that were not records (see [`Records::skipped_lines`]).
    pub skipped_lines: Vec<usize>,
    /// Files written.
    pub written: Vec<String>,
}

/// Runs the sweep's pending jobs (its shard, minus what `dir` already holds for the same
/// sweep), appending each record to `dir/runs.jsonl` as it finishes; then writes the table
/// and figure of everything `dir` holds. A directory that holds another sweep's records is
/// refused, naming what differs, before anything runs or is written.
pub fn run(
    settings: &SweepSettings,
    dir: &OutputDir,
    progress: bool,
) -> Result<SweepReport, RunError> {
    let identity = settings.identity();
    let path = dir.path().join(RUNS_FILE);
    match SweepIdentity::read(dir.path())? {
        Some(theirs) => {
            let fields = theirs.differences(&identity);
            if !fields.is_empty() {
                return Err(SweepError::Mismatch {
                    dir: dir.path().to_owned(),
                    fields,
                }
                .into());
            }
        }
        None if path.exists() => {
            return Err(SweepError::NoIdentity {
                dir: dir.path().to_owned(),
            }
            .into());
        }
        None => {}
    }
    let mut files = dir.open()?;
    files.write(IDENTITY_FILE, &identity_json(&identity)?)?;
    let (shard, shards) = settings.shard;
    let done = read_records(&path)?;
    let mine: Vec<Job> = settings
        .jobs()
        .into_iter()
        .filter(|job| job.index % shards == shard)
        .collect();
    let pending: Vec<Job> = mine
        .iter()
        .filter(|job| !done.by_key.contains_key(&job.key()))
        .copied()
        .collect();
    let mut file = fs::OpenOptions::new()
        .create(true)
        .append(true)
        .open(&path)
        .map_err(|source| OutputError::Write {
            path: path.clone(),
            source,
        })?;
    files.note(RUNS_FILE);
    // A line cut off by an interruption is skipped when read; end it, so the next record
    // starts a line of its own.
    let ends_cleanly = fs::read(&path)
        .map(|bytes| bytes.last().is_none_or(|&b| b == b'\n'))
        .unwrap_or(true);
    if !ends_cleanly {
        file.write_all(b"\n").map_err(|source| OutputError::Write {
            path: path.clone(),
            source,
        })?;
    }
    let writer = Mutex::new(file);
    let progress = progress.then(|| Progress::new(pending.len()));
    let written: Result<(), RunError> = pending.par_iter().try_for_each(|job| {
        let record = run_job(settings, job);
        let mut line = encode(&record)?;
        line.push('\n');
        // One whole line per write, under the lock, so an interrupted sweep loses at most
        // the runs in flight.
        let mut file = writer.lock().map_err(|_| SweepError::WriterPoisoned)?;
        file.write_all(line.as_bytes())
            .and_then(|()| file.flush())
            .map_err(|source| OutputError::Write {
                path: path.clone(),
                source,
            })?;
        if let Some(progress) = &progress {
            progress.advance();
        }
        Ok(())
    });
    if let Some(progress) = progress {
        progress.finish();
    }
    written?;
    let records = read_records(&path)?;
    write_table(&mut files, &records.by_key, &settings.conditions)?;
    Ok(SweepReport {
        ran: pending.len(),
        total: mine.len(),
        skipped_lines: records.skipped_lines,
        written: files.finish()?,
    })
}

fn identity_json(identity: &SweepIdentity) -> Result<Vec<u8>, RunError> {
    let mut text =
        serde_json::to_string_pretty(identity).map_err(|source| RunError::Serialise {
            what: "the sweep's identity",
            source,
        })?;
    text.push('\n');
    Ok(text.into_bytes())
}

/// The progress of a sweep on stderr: a bar on a terminal; elsewhere (a CI log) a line at
/// every tenth of the runs, so a long sweep is never silent.
struct Progress {
    bar: Option<ProgressBar>,
    total: usize,
    done: std::sync::atomic::AtomicUsize,
    started: std::time::Instant,
}

impl Progress {
    fn new(total: usize) -> Self {
        use std::io::IsTerminal as _;
        let bar = std::io::stderr().is_terminal().then(|| {
            let bar = ProgressBar::new(total as u64);
            bar.set_style(
                ProgressStyle::with_template(
                    "sweep [{bar:30}] {pos}/{len} runs ({elapsed}, ~{eta} left)",
                )
                .unwrap_or_else(|_| ProgressStyle::default_bar()),
            );
            bar
        });
        Self {
            bar,
            total,
            done: std::sync::atomic::AtomicUsize::new(0),
            started: std::time::Instant::now(),
        }
    }

    fn advance(&self) {
        let done = self.done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
        match &self.bar {
            Some(bar) => bar.inc(1),
            None => {
                let tenth = self.total.div_ceil(10).max(1);
                if done.is_multiple_of(tenth) || done == self.total {
                    eprintln!(
                        "sweep: {done}/{} runs ({:.0} s)",
                        self.total,
                        self.started.elapsed().as_secs_f64()
                    );
                }
            }
        }
    }

    fn finish(self) {
        if let Some(bar) = self.bar {
            bar.finish_and_clear();
        }
    }
}

/// What a merge did.
#[derive(Clone, Debug, Default)]
pub struct MergeReport {
    /// Runs in the merged directory.
    pub runs: usize,
    /// Per part, the lines of its `runs.jsonl` that were not records.
    pub skipped_lines: Vec<(PathBuf, Vec<usize>)>,
    /// Files written.
    pub written: Vec<String>,
}

/// Combines the records of sweep directories `parts` (shards, or resumed pieces, all of one
/// sweep: their `sweep.json` must agree) into `dir` and writes its table and figure. A run in
/// several parts is kept once. Every part is checked before anything is written.
pub fn merge(parts: &[PathBuf], dir: &OutputDir) -> Result<MergeReport, RunError> {
    let mut identity: Option<(PathBuf, SweepIdentity)> = None;
    for part in parts {
        if !part.join(RUNS_FILE).is_file() {
            return Err(SweepError::NotASweep { part: part.clone() }.into());
        }
        let theirs = SweepIdentity::read(part)?
            .ok_or_else(|| SweepError::NoIdentity { dir: part.clone() })?;
        match &identity {
            None => identity = Some((part.clone(), theirs)),
            Some((first, ours)) => {
                let fields = ours.differences(&theirs);
                if !fields.is_empty() {
                    return Err(SweepError::PartsDiffer {
                        first: first.clone(),
                        part: part.clone(),
                        fields,
                    }
                    .into());
                }
            }
        }
    }
    let Some((_, identity)) = identity else {
        return Err(SweepError::NotASweep {
            part: PathBuf::new(),
        }
        .into());
    };
    let mut records = BTreeMap::new();
    let mut skipped_lines = Vec::new();
    for part in parts {
        let read = read_records(&part.join(RUNS_FILE))?;
        if !read.skipped_lines.is_empty() {
            skipped_lines.push((part.join(RUNS_FILE), read.skipped_lines));
        }
        records.extend(read.by_key);
    }
    let mut text = String::new();
    for record in records.values() {
        let line = encode(record)?;
        text.push_str(&line);
        text.push('\n');
    }
    let mut files = dir.open()?;
    files.write(IDENTITY_FILE, &identity_json(&identity)?)?;
    files.write(RUNS_FILE, text.as_bytes())?;
    write_table(&mut files, &records, &Condition::standard())?;
    Ok(MergeReport {
        runs: records.len(),
        skipped_lines,
        written: files.finish()?,
    })
}
