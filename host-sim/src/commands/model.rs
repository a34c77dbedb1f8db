//! `model`: the configuration's robot as URDF or MJCF, and the answers the MuJoCo harness
//! asks of the model (`--query`).

use std::io;
use std::path::PathBuf;

use clap::Args;
use controller::biped::BipedModel;
use controller::walking::initial::initial_condition;
use experiments::error::RunError;
use experiments::mujoco::Queries;
use experiments::output;
use experiments::runs::walk::{INITIAL_STANCE, Interface};
use experiments::{mjcf, urdf};

use crate::args::ConfigArgs;
use crate::error::{CheckFailed, CliError, UsageError};

/// The model's options.
#[derive(Args)]
#[command(group = clap::ArgGroup::new("what").required(true).multiple(true))]
pub struct ModelArgs {
    /// Where to write the URDF (a regular file, or a link to one; never a device).
    #[arg(long, value_name = "FILE", group = "what")]
    export_urdf: Option<PathBuf>,
    /// Where to write the MJCF for MuJoCo (torso as the root, the ground with the
    /// configuration's friction, MuJoCo's default contact; experiments/src/mjcf.rs documents
    /// the layout).
    #[arg(long, value_name = "FILE", group = "what")]
    export_mjcf: Option<PathBuf>,
    /// Answer one JSON request per line of standard input on standard output, until it ends:
    /// `{"dynamics": {"q": [9], "qd": [9]}}` (D(q) and H(q, q̇)), `{"counts": [6]}` (the
    /// encoders' counts at six joint angles, rad, per motor) or `{"walk": {}}` (the state
    /// `walk` starts from, the control rate, the steps, the sensors' configuration). A bad
    /// request is answered `{"error": "..."}`, and the exit code is then 1.
    #[arg(long, group = "what")]
    query: bool,
    #[command(flatten)]
    files: ConfigArgs,
}

/// Writes the files asked for, then answers the queries.
pub fn run(args: &ModelArgs) -> Result<(), CliError> {
    let (config, _) = args.files.load()?;
    let parameters = config.biped_parameters();
    let mut files = Vec::new();
    if let Some(path) = &args.export_urdf {
        files.push((path, urdf::to_urdf(&parameters, &config.name)));
    }
    if let Some(path) = &args.export_mjcf {
        let friction = config.simulation.ground_friction;
        files.push((path, mjcf::to_mjcf(&parameters, &config.name, friction)));
    }
    for (path, _) in &files {
        output::check_file(path).map_err(RunError::from)?;
    }
    for (path, text) in &files {
        output::write_file(path, text.as_bytes()).map_err(RunError::from)?;
        // Standard output is the queries' channel.
        eprintln!("wrote {}", path.display());
    }
    if !args.query {
        return Ok(());
    }
    let Interface::Robot(robot) = config.interface() else {
        return Err(UsageError::Combination {
            options: "--query with robot.interface = \"privileged\"".into(),
            reason: "the encoders' counts are the robot interface's".into(),
        }
        .into());
    };
    let (controller, model, _) = config.build().map_err(RunError::from)?;
    let model = BipedModel::new(model).map_err(RunError::from)?;
    let ic = initial_condition(&model, &controller.gait).map_err(RunError::from)?;
    let queries = Queries {
        model,
        sensors: robot.sensors.config,
        initial: (ic.q, ic.qd),
        initial_stance: INITIAL_STANCE,
        control_rate: config.simulation.control_rate,
        steps: config.simulation.steps,
        step_time: controller.gait.step_time,
    };
    let errors = queries
        .run(io::stdin().lock(), io::stdout().lock())
        .map_err(|source| RunError::Read {
            path: "<standard input>".into(),
            source,
        })?;
    if errors > 0 {
        return Err(CliError::Check(CheckFailed::BadQueries { errors }));
    }
    Ok(())
}
