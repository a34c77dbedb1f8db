//! `poincare`: the walk as a limit cycle.

use clap::Args;
use experiments::error::RunError;
use experiments::output::{OutputDir, pretty_json};
use experiments::runs::poincare;

use crate::args::{self, ConfigArgs, OutArgs};
use crate::commands::{walk_settings, wrote};
use crate::error::CliError;

/// The limit cycle's options.
#[derive(Args)]
pub struct PoincareArgs {
    #[command(flatten)]
    out: OutArgs,
    #[command(flatten)]
    files: ConfigArgs,
    /// The first finite-difference step of the Jacobian, in (0, 0.01] (rad and rad/s, the
    /// section's units), halved until the eigenvalues settle.
    #[arg(long, value_name = "H", default_value_t = 1e-4, value_parser = args::fd_step)]
    step: f64,
}

/// Runs the analysis.
pub fn run(args: &PoincareArgs) -> Result<(), CliError> {
    let settings = walk_settings(&args.files)?;
    let dir = OutputDir::check(&args.out.or_default("poincare")).map_err(RunError::from)?;
    let started = std::time::Instant::now();
    let summary = poincare::analyse(&settings, args.step)?;
    print!("{}", summary.report());
    println!("({:.1} s)", started.elapsed().as_secs_f64());
    let json = pretty_json("summary.json", &summary)?;
    let mut files = dir.open().map_err(RunError::from)?;
    files
        .write("summary.json", json.as_bytes())
        .map_err(RunError::from)?;
    wrote(&files.finish().map_err(RunError::from)?, dir.path());
    Ok(())
}
