//! `stand`: the standing controller in the plant.

use std::path::Path;

use clap::Args;
use controller::biped::{BipedModel, BipedParameters};
use experiments::error::RunError;
use experiments::output::OutputDir;
use experiments::runs::stand::{self, StandRun, StandSettings};
use plant::Outcome;

use crate::args::{self, OutArgs};
use crate::commands::wrote;
use crate::error::CliError;

/// The standing run's options.
#[derive(Args)]
pub struct StandArgs {
    #[command(flatten)]
    out: OutArgs,
    /// Simulated time, s, in (0, 3600].
    #[arg(long, value_name = "SECONDS", default_value_t = 2.0, value_parser = args::duration, allow_negative_numbers = true)]
    duration: f64,
    /// A horizontal push on the torso, N·s in [-20, 20] (positive forward), at 0.5 s over
    /// 0.1 s (the robustness sweep's push; 4 N·s is 40 N).
    #[arg(long, value_name = "N·s", value_parser = push, allow_negative_numbers = true)]
    push: Option<f64>,
    /// Bound every torque in the QP, N·m in (0, 1000] (dropped on a tick it makes
    /// infeasible, which the summary counts).
    #[arg(long, value_name = "N·m", value_parser = args::torque)]
    torque_limit: Option<f64>,
    /// Skip the per-QP Clarabel cross-check.
    #[arg(long)]
    no_clarabel: bool,
}

/// A push's impulse: [-20, 20] N·s.
fn push(value: &str) -> Result<f64, args::ValueError> {
    args::number_within(value, -20.0, 20.0, " N·s")
}

/// Runs the standing simulation and writes its files.
pub fn run(args: &StandArgs) -> Result<(), CliError> {
    let model = BipedModel::new(BipedParameters::default()).map_err(RunError::from)?;
    let mut settings = StandSettings::for_model(&model)?;
    settings.duration = args.duration;
    settings.cross_check = !args.no_clarabel;
    settings.parameters.torque_limit = args.torque_limit;
    if let Some(impulse) = args.push {
        settings = settings.with_push(impulse);
    }
    let run = write(&model, &settings, &args.out.or_default("stand"))?;
    match run.trajectory.outcome {
        Outcome::Failed(failure) => Err(CliError::DidNotStand(failure)),
        Outcome::Completed => Ok(()),
    }
}

/// Stands `model` as `settings` say, writes the run's files into `out` and prints what it
/// measured.
pub fn write(
    model: &BipedModel,
    settings: &StandSettings,
    out: &Path,
) -> Result<StandRun, CliError> {
    let dir = OutputDir::check(out).map_err(RunError::from)?;
    let run = stand::run(model, settings)?;
    let mut files = dir.open().map_err(RunError::from)?;
    run.write(model, &mut files)?;
    let written = files.finish().map_err(RunError::from)?;
    let s = &run.summary;
    println!(
        "stood {:.3} s: {}; worst centre-of-pressure margin stance {:.4} m, held {:.4} m (sole \
         [{:+.4}, {:+.4}] m, the QP's margin {} m); largest posture error {:.2e} m, {:.2e} m, \
         {:.2e} rad, at the end {:.2e} m, {:.2e} m, {:.2e} rad; QP iterations at most {}",
        s.duration_s,
        s.outcome,
        s.worst_cop_margin_m.stance,
        s.worst_cop_margin_m.held,
        s.sole_m[0],
        s.sole_m[1],
        s.qp_cop_margin_m,
        s.posture_error_max.hip_ahead_m,
        s.posture_error_max.hip_height_m,
        s.posture_error_max.torso_rad,
        s.posture_error_end.hip_ahead_m,
        s.posture_error_end.hip_height_m,
        s.posture_error_end.torso_rad,
        s.qp.max_iterations,
    );
    if let Some(c) = &s.clarabel {
        println!(
            "qp-lite against Clarabel: {} QPs, {} status disagreements, {} without a verdict, \
             worst relative x difference {:.2e}",
            c.compared, c.status_disagreements, c.no_verdict, c.worst_x
        );
    }
    wrote(&written, dir.path());
    Ok(run)
}
