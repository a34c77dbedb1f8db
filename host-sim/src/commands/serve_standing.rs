//! `serve-standing`: the stop's standing half (`stop`'s takeover, posture trajectory and
//! standing CLF-QP) on states read from standard input, one JSON line each.

use std::io;

use clap::Args;
use controller::biped::{BipedModel, BipedParameters};
use experiments::error::RunError;
use experiments::mujoco;
use experiments::runs::stop::{Standing, StopSettings};

use crate::error::CliError;

/// The server's options.
#[derive(Args)]
pub struct ServeStandingArgs {
    /// The posture trajectory's duration from the takeover to the balanced posture, s in
    /// (0, 10] (as `stop --settling-time`).
    #[arg(long, value_name = "SECONDS", default_value_t = 0.5, value_parser = settle, allow_negative_numbers = true)]
    settling_time: f64,
}

/// A settling time: (0, 10] s.
fn settle(value: &str) -> Result<f64, crate::args::ValueError> {
    crate::args::number_in(value, 0.0, 10.0, " s")
}

/// Serves until standard input ends.
pub fn run(args: &ServeStandingArgs) -> Result<(), CliError> {
    let model = BipedModel::new(BipedParameters::default()).map_err(RunError::from)?;
    let mut settings = StopSettings::for_model(&model)?;
    settings.settling_time = args.settling_time;
    settings.cross_check = false;
    let mut standing = Standing::new(&model, &settings)?;
    eprintln!("host-sim serve-standing: the stop's standing half on standard input's states");
    let errors = mujoco::serve_standing(
        io::stdin().lock(),
        io::stdout().lock(),
        &model,
        &mut standing,
    )
    .map_err(|source| RunError::Read {
        path: "<standard input>".into(),
        source,
    })?;
    eprintln!("host-sim serve-standing: {errors} requests answered with an error");
    Ok(())
}
