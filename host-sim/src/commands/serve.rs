//! `serve`: the firmware's frame server with the host's build of the robot loop (its
//! double-support modes too: the stand and walk commands), over standard input and output.

use std::io;
use std::path::PathBuf;

use clap::Args;
use controller::robot::{ModeParameters, RobotLoop};
use experiments::error::RunError;
use experiments::mujoco;
use experiments::runs::walk::Interface;
use experiments::runs::walk::speed::SpeedSchedule;

use crate::args::ConfigArgs;
use crate::commands::day::schedule;
use crate::commands::walk::commanded_settings;
use crate::commands::walk_settings;
use crate::error::{CliError, UsageError};

/// The server's options.
#[derive(Args)]
pub struct ServeArgs {
    #[command(flatten)]
    files: ConfigArgs,
    /// Walk a speed schedule, as `walk --speed-schedule` (SPEED@STEP,…, the steps counted from
    /// the walk's start): the loop starts on the first speed's gait (its gait initiation
    /// enters that one) and switches at impacts, one neighbouring shipped gait a step.
    #[arg(long, value_name = "SCHEDULE", value_parser = schedule)]
    speed_schedule: Option<SpeedSchedule>,
    /// With --speed-schedule: the directory of the speed gaits (speed-V.toml).
    #[arg(
        long,
        value_name = "DIR",
        default_value = "gaits",
        requires = "speed_schedule"
    )]
    speed_gaits: PathBuf,
    /// With --speed-schedule: how many steps the plan covers (the last gait holds after).
    #[arg(long, value_name = "N", default_value_t = 200, requires = "speed_schedule",
          value_parser = clap::value_parser!(u32).range(1..=10_000))]
    steps: u32,
}

/// Serves until standard input ends.
pub fn run(args: &ServeArgs) -> Result<(), CliError> {
    let settings = match &args.speed_schedule {
        Some(schedule) => commanded_settings(
            &args.files,
            schedule,
            &args.speed_gaits,
            1,
            Some(args.steps as usize),
        )?,
        None => walk_settings(&args.files)?,
    };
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
    let speed = settings
        .speed_command
        .as_ref()
        .map(|command| (command, args.steps as usize));
    let served = mujoco::serve(
        io::stdin().lock(),
        io::stdout().lock(),
        &mut robot_loop,
        speed,
    )
    .map_err(|source| RunError::Read {
        path: "<standard input>".into(),
        source,
    })?;
    eprintln!(
        "host-sim serve: {} replies, {} frames rejected",
        served.replies, served.rejected
    );
    Ok(())
}
