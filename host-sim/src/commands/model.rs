//! `model`: the configuration's robot as URDF.

use std::path::PathBuf;

use clap::Args;
use experiments::error::RunError;
use experiments::output;
use experiments::urdf;

use crate::args::ConfigArgs;
use crate::error::CliError;

/// The model's options.
#[derive(Args)]
pub struct ModelArgs {
    /// Where to write the URDF (a regular file, or a link to one; never a device).
    #[arg(long, value_name = "FILE")]
    export_urdf: PathBuf,
    #[command(flatten)]
    files: ConfigArgs,
}

/// Writes the URDF.
pub fn run(args: &ModelArgs) -> Result<(), CliError> {
    let (config, _) = args.files.load()?;
    output::check_file(&args.export_urdf).map_err(RunError::from)?;
    let text = urdf::to_urdf(&config.biped_parameters(), &config.name);
    output::write_file(&args.export_urdf, text.as_bytes()).map_err(RunError::from)?;
    println!("wrote {}", args.export_urdf.display());
    Ok(())
}
