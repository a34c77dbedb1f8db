//! `stop`: walk, stop in double support, stand.

use std::path::{Path, PathBuf};

use clap::Args;
use controller::biped::BipedModel;
use experiments::error::RunError;
use experiments::output::OutputDir;
use experiments::runs::stop::{self, StopRun, StopSettings};
use plant::Outcome;

use crate::args::{self, OutArgs};
use crate::commands::{gait_model, wrote};
use crate::error::CliError;

/// The stopping run's options.
#[derive(Args)]
pub struct StopArgs {
    #[command(flatten)]
    out: OutArgs,
    /// The walking gait: a gait file (e.g. gaits/speed-0.10.toml), its model and walking
    /// controller (default: the shipped gait, gaits/refit.toml's).
    #[arg(long, value_name = "FILE")]
    gait: Option<PathBuf>,
    /// Steps of the gait to walk, in [1, 100]; the landing that ends the last is the
    /// stop.
    #[arg(long, value_name = "N", default_value_t = 3, value_parser = clap::value_parser!(u32).range(1..=100))]
    steps: u32,
    /// The posture trajectory's duration from the landing to the balanced posture, s in
    /// (0, 10].
    #[arg(long, value_name = "SECONDS", default_value_t = 0.5, value_parser = settle, allow_negative_numbers = true)]
    settling_time: f64,
    /// The largest mean deceleration of the hip the settle plans, m/s² in (0, 100]: it lasts
    /// at least the hip's rate at the landing over this.
    #[arg(long, value_name = "M_PER_S2", default_value_t = 0.5, value_parser = deceleration, allow_negative_numbers = true)]
    settling_deceleration: f64,
    /// How long to stand once the hip is at rest, s in (0, 3600].
    #[arg(long, value_name = "SECONDS", default_value_t = 2.0, value_parser = args::duration, allow_negative_numbers = true)]
    stand_time: f64,
    /// The standing QP's friction coefficient μ_k, in (0, 0.8] (the plant's ground is 0.8).
    #[arg(long, value_name = "MU", value_parser = args::friction)]
    standing_friction: Option<f64>,
    /// Skip the per-QP Clarabel cross-check.
    #[arg(long)]
    no_clarabel: bool,
}

/// A settling deceleration: (0, 100] m/s².
fn deceleration(value: &str) -> Result<f64, args::ValueError> {
    args::number_in(value, 0.0, 100.0, " m/s²")
}

/// A settling time: (0, 10] s.
fn settle(value: &str) -> Result<f64, args::ValueError> {
    args::number_in(value, 0.0, 10.0, " s")
}

/// Runs the stop and writes its files.
pub fn run(args: &StopArgs) -> Result<(), CliError> {
    let (model, walking) = gait_model(args.gait.as_deref())?;
    let mut settings = StopSettings::for_model(&model)?;
    if let Some(walking) = walking {
        settings.walking = walking;
    }
    settings.steps = args.steps as usize;
    settings.settling_time = args.settling_time;
    settings.settling_deceleration = args.settling_deceleration;
    settings.stand_time = args.stand_time;
    settings.cross_check = !args.no_clarabel;
    if let Some(mu) = args.standing_friction {
        settings.standing.contact.friction = mu;
    }
    let run = write(&model, &settings, &args.out.or_default("stop"))?;
    match run.trajectory.outcome {
        Outcome::Failed(failure) => Err(CliError::DidNotStop(failure)),
        Outcome::Completed => Ok(()),
    }
}

/// Runs the stop as `settings` say, writes its files into `out` and prints what it measured.
pub fn write(model: &BipedModel, settings: &StopSettings, out: &Path) -> Result<StopRun, CliError> {
    let dir = OutputDir::check(out).map_err(RunError::from)?;
    let run = stop::run(model, settings)?;
    let mut files = dir.open().map_err(RunError::from)?;
    run.write(model, &mut files)?;
    let written = files.finish().map_err(RunError::from)?;
    let s = &run.summary;
    println!(
        "walked {} steps in {:.3} s, the landing of step {} the stop: {}",
        s.walking.steps,
        s.walking.duration_s,
        settings.steps,
        s.failure.as_deref().unwrap_or("completed")
    );
    let standing = s
        .standing
        .as_ref()
        .or(s.if_the_landing_held.as_ref().map(|(_, p)| p));
    if let Some(p) = standing {
        let which = if s.standing.is_some() {
            "standing"
        } else {
            "from the state the six-constraint landing would leave, standing"
        };
        println!(
            "{which}: {}; hip at rest (< 1 mm/s) {} after the landing, then stood {}; worst \
             centre-of-pressure margin {:.4} / {:.4} m",
            p.failure.as_deref().unwrap_or("completed"),
            p.time_to_rest_s
                .map_or("never".to_owned(), |t| format!("{t:.3} s")),
            p.stood_at_rest_s
                .map_or("-".to_owned(), |t| format!("{t:.3} s")),
            p.worst_cop_margin_m.stance,
            p.worst_cop_margin_m.held,
        );
    }
    wrote(&written, dir.path());
    Ok(run)
}
