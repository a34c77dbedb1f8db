//! `mujoco-figures`: the MuJoCo walk's figures, drawn from the directory `mujoco/walk.py`
//! wrote (its walk.csv and summary.json) with the plotting code `walk`'s figures use.

use std::path::PathBuf;

use clap::Args;
use experiments::error::RunError;
use experiments::mujoco::figures;
use experiments::output;

use crate::args::ConfigArgs;
use crate::commands::wrote;
use crate::error::CliError;

/// The run's directory, and the configuration it walked.
#[derive(Args)]
pub struct MujocoFiguresArgs {
    /// The directory `mujoco/walk.py --out DIR` wrote: the figures are read from its
    /// walk.csv and summary.json and written beside them (nothing else there is touched).
    #[arg(long, value_name = "DIR")]
    run: PathBuf,
    /// The configuration the run walked (for the sole's ends), as given to walk.py.
    #[command(flatten)]
    files: ConfigArgs,
}

/// Reads the run, draws its figures, writes them into its directory.
pub fn run(args: &MujocoFiguresArgs) -> Result<(), CliError> {
    let (config, _) = args.files.load()?;
    let foot = config.biped_parameters().foot;
    let (frames, summary) = figures::read_run(&args.run).map_err(RunError::from)?;
    let drawn = figures::figures(&frames, &summary, &foot).map_err(RunError::from)?;
    for (name, _) in &drawn {
        output::check_file(&args.run.join(name)).map_err(RunError::from)?;
    }
    let mut names = Vec::with_capacity(drawn.len());
    for (name, svg) in &drawn {
        output::write_file(&args.run.join(name), svg.as_bytes()).map_err(RunError::from)?;
        names.push(name.clone());
    }
    wrote(&names, &args.run);
    Ok(())
}
