//! `walk`: the main job.

use clap::Args;
use experiments::error::RunError;
use experiments::output::OutputDir;
use experiments::runs::sweep::{self, Job};
use experiments::runs::walk::speed::{
    self, SHIPPED_SPEEDS, ScheduleError, SpeedCommand, SpeedSchedule,
};
use experiments::runs::walk::{self, WalkRun, WalkSettings};
use plant::Outcome;
use std::path::{Path, PathBuf};

use crate::args::{self, ConfigArgs, OutArgs, StepsArgs};
use crate::commands::{plural, walk_settings, wrote};
use crate::error::{CliError, UsageError};

/// The walk's options.
#[derive(Args)]
pub struct WalkArgs {
    #[command(flatten)]
    out: OutArgs,
    #[command(flatten)]
    files: ConfigArgs,
    #[command(flatten)]
    steps: StepsArgs,
    /// Run the CLF-QP (4.33) without CBF1–CBF5 from the same start.
    #[arg(long)]
    no_cbf: bool,
    /// Skip the per-QP Clarabel cross-check.
    #[arg(long)]
    no_clarabel: bool,
    /// Walk one run of the robustness sweep instead, named by its key in runs.jsonl
    /// (`condition|controller|bound|run`, e.g. `push_4Ns|clf-cbf-qp|30Nm|7`): the same
    /// draws, plant and controller as `sweep` with the same seed and configuration, with
    /// every figure and the per-tick CSV; summary.json records the key and the draws.
    #[arg(long, value_name = "KEY", value_parser = args::sweep_run, conflicts_with = "no_cbf")]
    sweep_run: Option<Job>,
    /// Walk a speed schedule: SPEED@STEP,SPEED@STEP,… (e.g. 0.10@0,0.32@10,0.08@20: 0.10 m/s
    /// from step 0, 0.32 m/s from step 10, 0.08 m/s from step 20), each SPEED one of the
    /// shipped speed gaits' (0.08 to 0.32 m/s, 0.02 apart), the first STEP 0, the steps
    /// increasing and within the walk's. The walk starts on the first speed's gait and moves
    /// one neighbouring gait towards the command at an impact, at most once every
    /// --steps-per-change steps; writes speed_command.json and speed_command.svg too.
    #[arg(long, value_name = "SCHEDULE", value_parser = speed_schedule, conflicts_with_all = ["gait", "sweep_run", "no_cbf"])]
    speed_schedule: Option<SpeedSchedule>,
    /// With --speed-schedule: the directory of the speed gaits (speed-V.toml).
    #[arg(
        long,
        value_name = "DIR",
        default_value = "gaits",
        requires = "speed_schedule"
    )]
    speed_gaits: PathBuf,
    /// With --speed-schedule: steps on a gait before the next change, in 1..=10.
    #[arg(long, value_name = "N", default_value_t = DEFAULT_STEPS_PER_CHANGE, value_parser = clap::value_parser!(u32).range(1..=10), requires = "speed_schedule")]
    steps_per_change: u32,
    /// With --speed-schedule: how long, as a fraction of the new gait's step time, the
    /// desired outputs blend from where the old gait's impact left them into the new gait's
    /// at a switch (0: they jump), in 0..=1.
    #[arg(long, value_name = "F", default_value_t = speed::DEFAULT_TRANSITION, value_parser = args::fraction, requires = "speed_schedule")]
    switch_transition: f64,
    /// The sweep's seed, for --sweep-run, in 0..=18446744073709551615.
    #[arg(long, default_value_t = 1, value_parser = args::seed, requires = "sweep_run", allow_negative_numbers = true)]
    seed: u64,
}

/// The default of --steps-per-change.
pub const DEFAULT_STEPS_PER_CHANGE: u32 = 1;

/// A speed schedule's syntax and speeds (the shipped gaits'); the steps against the walk's
/// are checked once the steps are known.
fn speed_schedule(value: &str) -> Result<SpeedSchedule, ScheduleError> {
    SpeedSchedule::parse(value, &SHIPPED_SPEEDS)
}

/// The walk's settings for a speed schedule: the first speed's gait file under the
/// configuration, every other scheduled gait loaded the same way.
pub fn commanded_settings(
    files: &ConfigArgs,
    schedule: &SpeedSchedule,
    gaits: &Path,
    steps_per_change: u32,
    steps: Option<usize>,
) -> Result<WalkSettings, CliError> {
    let usage = |reason: String| {
        CliError::Usage(UsageError::Combination {
            options: "--speed-schedule".into(),
            reason,
        })
    };
    let load = |speed: f64| {
        let path = gaits.join(speed::gait_file_name(speed));
        if !path.is_file() {
            return Err(usage(format!(
                "no gait file {} for {speed:.2} m/s (--speed-gaits)",
                path.display()
            )));
        }
        let mut with_gait = files.clone();
        with_gait.gait = Some(path);
        walk_settings(&with_gait)
    };
    let first = schedule.changes.first().map_or(f64::NAN, |c| c.speed);
    let mut settings = load(first)?;
    if let Some(steps) = steps {
        settings.steps = steps;
    }
    if let Some(beyond) = schedule
        .changes
        .iter()
        .find(|c| c.from_step as usize >= settings.steps)
    {
        return Err(usage(
            ScheduleError::BeyondWalk {
                step: beyond.from_step,
                steps: settings.steps,
            }
            .to_string(),
        ));
    }
    // Every gait between the slowest and the fastest commanded speed: the walk passes each.
    let lo = schedule
        .changes
        .iter()
        .map(|c| c.speed)
        .fold(f64::INFINITY, f64::min);
    let hi = schedule
        .changes
        .iter()
        .map(|c| c.speed)
        .fold(f64::NEG_INFINITY, f64::max);
    let mut gaits_used = Vec::new();
    for &speed in SHIPPED_SPEEDS
        .iter()
        .filter(|&&v| v >= lo - 1e-4 && v <= hi + 1e-4)
    {
        gaits_used.push((speed, load(speed)?.controller));
    }
    let command = SpeedCommand::new(gaits_used, schedule.clone(), steps_per_change)
        .map_err(|e| usage(e.to_string()))?;
    settings.controller = command.first_parameters(&settings.controller);
    settings.name = format!("speed-command-{}", schedule.text());
    settings.speed_command = Some(command);
    Ok(settings)
}

/// Runs the walk.
pub fn run(args: &WalkArgs) -> Result<(), CliError> {
    let mut settings = match &args.speed_schedule {
        Some(schedule) => commanded_settings(
            &args.files,
            schedule,
            &args.speed_gaits,
            args.steps_per_change,
            args.steps.steps,
        )?,
        None => walk_settings(&args.files)?,
    };
    if let Some(command) = &mut settings.speed_command {
        command.transition = args.switch_transition;
    }
    if args.no_cbf {
        settings = settings.without_barriers();
    }
    if let Some(steps) = args.steps.steps {
        settings.steps = steps;
    }
    settings.cross_check = !args.no_clarabel;
    settings.progress = true;
    if let Some(job) = &args.sweep_run {
        settings = sweep::replay(&settings, job, args.seed);
        settings.check().map_err(|source| UsageError::Option {
            option: "--sweep-run",
            source,
        })?;
    }
    let out = args.out.or_default("walk");
    let run = walk_into(&settings, &out)?;
    fell(&run)
}

/// Walks `settings`, writes every file into `out` and prints what happened.
pub fn walk_into(settings: &WalkSettings, out: &std::path::Path) -> Result<WalkRun, CliError> {
    let dir = OutputDir::check(out).map_err(RunError::from)?;
    let started = std::time::Instant::now();
    let run = walk::run(settings)?;
    let elapsed = started.elapsed().as_secs_f64();
    let mut files = dir.open().map_err(RunError::from)?;
    run.write(&mut files, true)?;
    let written = files.finish().map_err(RunError::from)?;
    report(&run, &format!("({elapsed:.1} s wall)"));
    wrote(&written, dir.path());
    Ok(run)
}

/// The walk's two lines: how far it went, and whether every check held.
pub fn report(run: &WalkRun, tail: &str) {
    let s = &run.summary;
    println!(
        "{} ({}): {} of {} in {:.3} s simulated {tail}",
        s.name,
        s.controller,
        s.steps_completed,
        plural(s.steps_requested, "step"),
        s.duration_s
    );
    if let Some(stop) = s.robot.as_ref().and_then(|r| r.safety_stop.as_ref()) {
        println!(
            "the supervisor stopped the walk at {:.3} s: {}",
            stop.t_s, stop.description
        );
    }
    match run.trajectory.outcome {
        Outcome::Failed(failure) => println!("failure: {failure}"),
        Outcome::Completed => {
            println!("no failure: every physical check held on every tick and impact");
        }
    }
}

/// Exit code 3 for a walk that fell.
pub fn fell(run: &WalkRun) -> Result<(), CliError> {
    match run.trajectory.outcome {
        Outcome::Failed(failure) => Err(CliError::Fell(failure)),
        Outcome::Completed => Ok(()),
    }
}
