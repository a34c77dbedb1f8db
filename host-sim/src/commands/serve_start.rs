//! `serve-start`: the start's double-support half (standing, the ready posture, the
//! initiation with the rear foot unloading, to the handover) on states read from standard
//! input, one JSON line each.

use std::io;
use std::path::PathBuf;

use clap::Args;
use experiments::error::RunError;
use experiments::mujoco;
use experiments::runs::start::{Initiation, StartSettings};

use crate::commands::gait_model;
use crate::error::CliError;

/// The server's options.
#[derive(Args)]
pub struct ServeStartArgs {
    /// The walking gait to start into: a gait file (default: the shipped gait), as `start
    /// --gait`.
    #[arg(long, value_name = "FILE")]
    gait: Option<PathBuf>,
    /// Standing at rest before the start, s in (0, 10] (as `start --stand-time`).
    #[arg(long, value_name = "SECONDS", default_value_t = 0.5, value_parser = seconds, allow_negative_numbers = true)]
    stand_time: f64,
    /// The rear foot's load at the handover, N (as `start --handover-load`; default its 10 N).
    #[arg(long, value_name = "N")]
    handover_load: Option<f64>,
}

/// A phase's duration: (0, 10] s.
fn seconds(value: &str) -> Result<f64, crate::args::ValueError> {
    crate::args::number_in(value, 0.0, 10.0, " s")
}

/// Serves until standard input ends.
pub fn run(args: &ServeStartArgs) -> Result<(), CliError> {
    let (model, walking) = gait_model(args.gait.as_deref())?;
    let mut settings = StartSettings::for_model(&model)?;
    if let Some(walking) = walking {
        settings.walking = walking;
    }
    settings.stand_time = args.stand_time;
    if args.handover_load.is_some() {
        settings.handover_load = args.handover_load;
    }
    settings.cross_check = false;
    let mut initiation = Initiation::new(&model, &settings)?;
    eprintln!("host-sim serve-start: the start's double-support half on standard input's states");
    let errors = mujoco::serve_start(io::stdin().lock(), io::stdout().lock(), &mut initiation)
        .map_err(|source| RunError::Read {
            path: "<standard input>".into(),
            source,
        })?;
    eprintln!("host-sim serve-start: {errors} requests answered with an error");
    Ok(())
}
