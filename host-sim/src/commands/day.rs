//! `day`: stand, start, walk a speed schedule, stop, stand — one run of the plant.

use std::path::{Path, PathBuf};

use clap::Args;
use controller::biped::BipedModel;
use experiments::error::RunError;
use experiments::output::OutputDir;
use experiments::runs::day::{self, DayRun, DaySettings};
use experiments::runs::walk::speed::{SHIPPED_SPEEDS, ScheduleError, SpeedSchedule};
use experiments::runs::walk::{Interface, RobotInterface};
use plant::Outcome;

use crate::args::{ConfigArgs, OutArgs};
use crate::commands::walk::commanded_settings;
use crate::commands::wrote;
use crate::error::{CliError, UsageError};

/// The day's schedule, issue 21's: 10 steps at 0.10 m/s, 10 at the fastest gait, 0.32, and
/// 10 at 0.08, each command one neighbouring gait a step from the last (10 and 11 steps of
/// switching between).
pub const DAY_SCHEDULE: &str = "0.10@0,0.32@10,0.08@30";

/// Its steps: the last ten on 0.08 m/s, the landing of the last the stop.
pub const DAY_STEPS: u32 = 51;

/// The day's options.
#[derive(Args)]
pub struct DayArgs {
    #[command(flatten)]
    out: OutArgs,
    /// The speed schedule, `V@STEP,…` (m/s from the step that begins after STEP landings);
    /// the first entry's gait is the one the start enters.
    #[arg(long, value_name = "SCHEDULE", default_value = DAY_SCHEDULE, value_parser = schedule)]
    speed_schedule: SpeedSchedule,
    /// Steps to walk, in [1, 200]; the landing that ends the last is the stop.
    #[arg(long, value_name = "N", default_value_t = DAY_STEPS, value_parser = clap::value_parser!(u32).range(1..=200))]
    steps: u32,
    /// The directory of the speed gaits (speed-V.toml).
    #[arg(long, value_name = "DIR", default_value = "gaits")]
    speed_gaits: PathBuf,
    /// A configuration file over every gait (e.g. configs/torque_limit_30.toml: the walking
    /// QP's 30 N·m bound); its `controller.torque_limit` also bounds the standing QPs.
    #[arg(long, value_name = "FILE")]
    config: Option<PathBuf>,
    /// Skip the per-QP Clarabel cross-check.
    #[arg(long)]
    no_clarabel: bool,
    /// Through the robot loop alone: the loop reads the plant's sensors (the configuration's
    /// `[robot]` and `[sensors]`) and is told only "stand", "walk" and "stand" again; its own
    /// modes do the rest (docs/robot_loop.md). Without it, the controllers get the plant's
    /// state.
    #[arg(long)]
    robot_loop: bool,
}

/// A speed schedule over the shipped gaits.
pub fn schedule(value: &str) -> Result<SpeedSchedule, ScheduleError> {
    SpeedSchedule::parse(value, &SHIPPED_SPEEDS)
}

/// Runs the day and writes its files.
pub fn run(args: &DayArgs) -> Result<(), CliError> {
    let files = ConfigArgs {
        config: args.config.clone(),
        ..ConfigArgs::default()
    };
    let (model, mut settings, interface) =
        settings(&files, &args.speed_schedule, args.steps, &args.speed_gaits)?;
    settings.cross_check = !args.no_clarabel;
    let robot = if args.robot_loop {
        match interface {
            Interface::Robot(robot) => Some(robot),
            Interface::Privileged => {
                return Err(UsageError::Combination {
                    options: "--robot-loop with robot.interface = \"privileged\"".into(),
                    reason: "the robot loop reads sensors".into(),
                }
                .into());
            }
        }
    } else {
        None
    };
    let run = write(
        &model,
        &settings,
        robot.as_ref(),
        &args.out.or_default("day"),
    )?;
    match run.trajectory.outcome {
        Outcome::Failed(failure) => Err(CliError::Fell(failure)),
        Outcome::Completed => Ok(()),
    }
}

/// The day of `schedule` over `steps` steps on the speed gaits in `gaits` with `files` over
/// each, every QP cross-checked; `figures` runs the default one. The walking QP's torque
/// bound, if any, bounds the standing QPs too.
pub fn settings(
    files: &ConfigArgs,
    schedule: &SpeedSchedule,
    steps: u32,
    gaits: &Path,
) -> Result<(BipedModel, DaySettings, Interface), CliError> {
    let walk = commanded_settings(files, schedule, gaits, 1, Some(steps as usize))?;
    let model = BipedModel::new(walk.model).map_err(RunError::from)?;
    // `commanded_settings` always sets the command; without one the day has no gaits.
    let command = walk.speed_command.ok_or_else(|| {
        CliError::Usage(UsageError::Combination {
            options: "--speed-schedule".into(),
            reason: "no speed command was built".into(),
        })
    })?;
    let mut settings = DaySettings::new(&model, command, walk.controller, steps as usize)?;
    settings.start_standing.torque_limit = walk.controller.torque_limit;
    settings.stop_standing.torque_limit = walk.controller.torque_limit;
    Ok((model, settings, walk.interface))
}

/// Runs the day as `settings` say, writes its files into `out` and prints its phases.
pub fn write(
    model: &BipedModel,
    settings: &DaySettings,
    robot: Option<&RobotInterface>,
    out: &Path,
) -> Result<DayRun, CliError> {
    let dir = OutputDir::check(out).map_err(RunError::from)?;
    let run = match robot {
        Some(robot) => day::run_robot_loop(model, settings, robot)?,
        None => day::run(model, settings)?,
    };
    let mut files = dir.open().map_err(RunError::from)?;
    run.write(model, &mut files)?;
    let written = files.finish().map_err(RunError::from)?;
    let s = &run.summary;
    println!(
        "{}; {} of {} steps landed",
        s.failure.as_deref().unwrap_or("completed"),
        s.steps[1],
        s.steps[0]
    );
    for p in &s.phases {
        println!(
            "  {:<26} {:7.3}–{:7.3} s ({:6.3} s), {:2} steps, hip {:.4} m/s{}; CoP margin {:.1} mm, friction ratio {:.3}",
            p.what,
            p.from_s,
            p.to_s,
            p.duration_s,
            p.steps,
            p.mean_speed_mps,
            p.speed_on_gait_mps
                .map_or(String::new(), |v| format!(", {v:.4} m/s on the gait")),
            1e3 * p
                .checks
                .stance_cop_margin_m
                .min(p.checks.other_cop_margin_m.unwrap_or(f64::INFINITY)),
            p.checks
                .stance_friction_ratio
                .max(p.checks.other_friction_ratio.unwrap_or(0.0)),
        );
    }
    wrote(&written, dir.path());
    Ok(run)
}
