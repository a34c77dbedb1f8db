//! `serve`: the firmware's frame server with the host's build of the robot loop (its
//! double-support modes too: the stand and walk commands), over standard input and output.

use std::io;

use clap::Args;
use controller::robot::{ModeParameters, RobotLoop};
use experiments::error::RunError;
use experiments::mujoco;
use experiments::runs::walk::Interface;

use crate::args::ConfigArgs;
use crate::commands::walk_settings;
use crate::error::{CliError, UsageError};

/// The server's options.
#[derive(Args)]
pub struct ServeArgs {
    #[command(flatten)]
    files: ConfigArgs,
}

/// Serves until standard input ends.
pub fn run(args: &ServeArgs) -> Result<(), CliError> {
    let settings = walk_settings(&args.files)?;
    let Interface::Robot(robot) = settings.interface else {
        return Err(UsageError::Combination {
            options: "serve with robot.interface = \"privileged\"".into(),
            reason: "the server runs the robot loop, on sensor frames".into(),
        }
        .into());
    };
    let mut robot_loop = Box::new(RobotLoop::UNSET);
    robot_loop
        .set_up(&settings.model, &settings.controller, &robot.parameters)
        .map_err(RunError::from)?;
    // The double-support modes (the stand and walk commands), the host's start and stop.
    let model = controller::biped::BipedModel::new(settings.model).map_err(RunError::from)?;
    let modes =
        ModeParameters::for_gait(&model, &settings.controller.gait).map_err(RunError::from)?;
    robot_loop.set_up_modes(&modes).map_err(RunError::from)?;
    eprintln!(
        "host-sim serve: the robot loop of {} on standard input's frames",
        settings.name
    );
    let served = mujoco::serve(io::stdin().lock(), io::stdout().lock(), &mut robot_loop).map_err(
        |source| RunError::Read {
            path: "<standard input>".into(),
            source,
        },
    )?;
    eprintln!(
        "host-sim serve: {} replies, {} frames rejected",
        served.replies, served.rejected
    );
    Ok(())
}
