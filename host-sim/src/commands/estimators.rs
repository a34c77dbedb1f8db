//! `estimators`: the robot loop's rate estimators measured on the main job's walk.

use clap::Args;
use experiments::error::RunError;
use experiments::output::OutputDir;
use experiments::runs::estimators;

use crate::args::{ConfigArgs, OutArgs};
use crate::commands::{walk_settings, wrote};
use crate::error::CliError;

/// The table's options.
#[derive(Args)]
pub struct EstimatorsArgs {
    #[command(flatten)]
    out: OutArgs,
    #[command(flatten)]
    files: ConfigArgs,
}

/// Walks every estimator on every encoder and noise of the grid; writes DIR/table.csv.
pub fn run(args: &EstimatorsArgs) -> Result<(), CliError> {
    let settings = walk_settings(&args.files)?;
    let dir = OutputDir::check(&args.out.or_default("estimators")).map_err(RunError::from)?;
    let started = std::time::Instant::now();
    let rows = estimators::run(&settings)?;
    println!(
        "estimator          counts  noise (rad)  steps   RMS rate error (rad/s)  between impacts  max"
    );
    for r in &rows {
        println!(
            "{:<18} {:>6}  {:>11}  {:>2}/{:<2}  {:>22.4}  {:>15.4}  {:.3}{}",
            r.estimator,
            r.counts,
            r.angle_noise,
            r.steps_completed,
            r.steps_requested,
            r.rate_rms,
            r.rate_rms_between_impacts,
            r.rate_max,
            r.failure.map(|f| format!("  ({f})")).unwrap_or_default()
        );
    }
    let mut files = dir.open().map_err(RunError::from)?;
    files
        .write("table.csv", estimators::csv(&rows).as_bytes())
        .map_err(RunError::from)?;
    println!("({:.1} s)", started.elapsed().as_secs_f64());
    wrote(&files.finish().map_err(RunError::from)?, dir.path());
    Ok(())
}
