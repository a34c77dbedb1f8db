//! `start`: gait initiation, from standing to a walking gait (the shipped one by default).

use std::path::{Path, PathBuf};

use clap::Args;
use controller::biped::BipedModel;
use experiments::error::RunError;
use experiments::output::OutputDir;
use experiments::runs::start::{self, StartRun, StartSettings};
use plant::Outcome;

use crate::args::{self, OutArgs};
use crate::commands::{gait_model, wrote};
use crate::error::CliError;

/// The gait-initiation run's options.
#[derive(Args)]
pub struct StartArgs {
    #[command(flatten)]
    out: OutArgs,
    /// The walking gait: a gait file (e.g. gaits/speed-0.10.toml), its model and walking
    /// controller (default: the shipped gait, gaits/refit.toml's).
    #[arg(long, value_name = "FILE")]
    gait: Option<PathBuf>,
    /// Steps to walk after the lift-off, in [1, 100].
    #[arg(long, value_name = "N", default_value_t = 6, value_parser = clap::value_parser!(u32).range(1..=100))]
    steps: u32,
    /// The trajectory from rest to the gait's start, s in (0, 10].
    #[arg(long, value_name = "SECONDS", default_value_t = 0.7, value_parser = seconds, allow_negative_numbers = true)]
    initiation_time: f64,
    /// Moving the hip back to the ready posture after standing, s in (0, 10].
    #[arg(long, value_name = "SECONDS", default_value_t = 0.5, value_parser = seconds, allow_negative_numbers = true)]
    ready_time: f64,
    /// Standing at rest before the start, s in (0, 10].
    #[arg(long, value_name = "SECONDS", default_value_t = 0.5, value_parser = seconds, allow_negative_numbers = true)]
    stand_time: f64,
    /// The standing QP's friction coefficient μ_k, in (0, 0.8] (the plant's ground is 0.8).
    #[arg(long, value_name = "MU", default_value_t = 0.7, value_parser = args::friction)]
    standing_friction: f64,
    /// Hand over to the walking controller when the rear foot's load falls below N.
    #[arg(long, value_name = "N")]
    lift_off_load: Option<f64>,
    /// The first step's output transition, a fraction of the step time.
    #[arg(long, value_name = "F", default_value_t = 0.0)]
    first_step_transition: f64,
    /// Hand over at the end of the initiation (the posture at the gait's q0), the rear foot's
    /// load limit fallen to N rather than to zero (default: 10 N, scripts/start-handover-search and
    /// scripts/start-handover-mujoco).
    #[arg(long, value_name = "N")]
    handover_load: Option<f64>,
    /// The old rule instead: the rear foot's load limit falls to zero and the plant's
    /// lift-off (or --lift-off-load) hands over.
    #[arg(long, conflicts_with = "handover_load")]
    plant_lift_off: bool,
    /// The first step's τ from q0's hip position rather than the handover's.
    #[arg(long)]
    phase_from_q0: bool,
    /// The first step on this gait file's gait (the initiation ending at its q0), switching
    /// to --gait's at the first landing (the speed command's switch).
    #[arg(long, value_name = "FILE")]
    first_gait: Option<PathBuf>,
    /// With --first-gait: the switch's output transition, a fraction of the step time.
    #[arg(long, value_name = "F", default_value_t = experiments::runs::walk::speed::DEFAULT_TRANSITION)]
    first_gait_transition: f64,
    /// Skip the per-QP Clarabel cross-check.
    #[arg(long)]
    no_clarabel: bool,
}

/// A phase's duration: (0, 10] s.
fn seconds(value: &str) -> Result<f64, args::ValueError> {
    args::number_in(value, 0.0, 10.0, " s")
}

/// Runs the start and writes its files.
pub fn run(args: &StartArgs) -> Result<(), CliError> {
    let (model, walking) = gait_model(args.gait.as_deref())?;
    let mut settings = StartSettings::for_model(&model)?;
    if let Some(walking) = walking {
        settings.walking = walking;
    }
    settings.steps = args.steps as usize;
    settings.initiation_time = args.initiation_time;
    settings.stand_time = args.stand_time;
    settings.ready_time = args.ready_time;
    settings.standing.contact.friction = args.standing_friction;
    settings.cross_check = !args.no_clarabel;
    settings.lift_off_load = args.lift_off_load;
    settings.first_step_transition = args.first_step_transition;
    if args.handover_load.is_some() {
        settings.handover_load = args.handover_load;
    } else if args.plant_lift_off || args.lift_off_load.is_some() {
        settings.handover_load = None;
    }
    settings.phase_from_q0 = args.phase_from_q0;
    settings.first_gait_transition = args.first_gait_transition;
    if let Some(path) = &args.first_gait {
        let (first_model, first) = gait_model(Some(path))?;
        if first_model.parameters() != model.parameters() {
            return Err(CliError::from(RunError::from(
                controller::ParameterError::require(
                    "first_gait",
                    0.0,
                    false,
                    "the same model as --gait's",
                )
                .unwrap_err(),
            )));
        }
        settings.first_gait = first;
    }
    let run = write(&model, &settings, &args.out.or_default("start"))?;
    match run.trajectory.outcome {
        Outcome::Failed(failure) => Err(CliError::Fell(failure)),
        Outcome::Completed => Ok(()),
    }
}

/// Runs the start as `settings` say, writes its files into `out` and prints what it measured.
pub fn write(
    model: &BipedModel,
    settings: &StartSettings,
    out: &Path,
) -> Result<StartRun, CliError> {
    let dir = OutputDir::check(out).map_err(RunError::from)?;
    let run = start::run(model, settings)?;
    let mut files = dir.open().map_err(RunError::from)?;
    run.write(model, &mut files)?;
    let written = files.finish().map_err(RunError::from)?;
    let s = &run.summary;
    println!(
        "{}; rear foot lifted off at {}, hip at {:.4} m/s (the gait's start {:.4} m/s); {} steps walked",
        s.failure.as_deref().unwrap_or("completed"),
        s.lift_off_s
            .map_or("never".to_owned(), |t| format!("{t:.3} s")),
        s.hip_speed_mps[0],
        s.hip_speed_mps[1],
        s.steps.len()
    );
    for (i, step) in s.steps.iter().enumerate() {
        println!(
            "  step {}: {:.3} s, {:.4} m, from the limit cycle {:.2e} rad, {:.2e} rad/s (the \
             shipped walk's from q0: {:.2e} rad, {:.2e} rad/s)",
            i + 1,
            step.duration_s,
            step.length_m,
            step.joint_error_rad,
            step.rate_error_radps,
            s.shipped_walk_errors.get(i).map_or(f64::NAN, |e| e[0]),
            s.shipped_walk_errors.get(i).map_or(f64::NAN, |e| e[1]),
        );
    }
    wrote(&written, dir.path());
    Ok(run)
}
