//! `example`: the thesis's section 2.5 example (Fig. 2.1).

use std::path::Path;

use clap::Args;
use controller::example::ExampleParameters;
use experiments::error::RunError;
use experiments::output::{OutputDir, RunFiles};
use experiments::runs::section_2_5::{self, ExampleRunSettings};
use plant::ControlClock;

use crate::args::{self, OutArgs};
use crate::commands::wrote;
use crate::error::{CliError, UsageError};

/// The example's options.
#[derive(Args)]
pub struct ExampleArgs {
    #[command(flatten)]
    out: OutArgs,
    /// Simulated time, s, in (0, 3600]; duration × rate is at least 1 and at most 2e7 ticks.
    #[arg(long, value_name = "SECONDS", default_value_t = 20.0, value_parser = args::duration, allow_negative_numbers = true)]
    duration: f64,
    /// Control rate, Hz, in (0, 100000] (zero-order hold between ticks).
    #[arg(long, value_name = "HZ", default_value_t = 1000.0, value_parser = args::rate, allow_negative_numbers = true)]
    rate: f64,
    /// γ of both barriers, in (0, 1e6] (thesis Table 2.1: 1).
    #[arg(long, value_name = "GAMMA", default_value_t = 1.0, value_parser = args::gamma, allow_negative_numbers = true)]
    gamma: f64,
    /// Run the same CLF without the two barriers, for comparison.
    #[arg(long)]
    no_cbf: bool,
    /// Skip the per-tick Clarabel cross-check.
    #[arg(long)]
    no_clarabel: bool,
}

/// Runs the example.
pub fn run(args: &ExampleArgs) -> Result<(), CliError> {
    let settings = ExampleRunSettings {
        duration: args.duration,
        clock: ControlClock {
            rate: args.rate,
            ..ControlClock::DEFAULT
        },
        cross_check: !args.no_clarabel,
        parameters: ExampleParameters {
            barriers: !args.no_cbf,
            gamma_lower: args.gamma,
            gamma_upper: args.gamma,
            ..ExampleParameters::default()
        },
        ..ExampleRunSettings::default()
    };
    if let Err(e) = settings.validate() {
        return Err(UsageError::Combination {
            options: format!(
                "--duration {} at --rate {} Hz",
                args::show(args.duration),
                args::show(args.rate)
            ),
            reason: e.requirement.into(),
        }
        .into());
    }
    write(&settings, &args.out.or_default("example"), true)
}

/// Runs `settings` and writes its files (with the CSV if `with_csv`) into `out`.
pub fn write(settings: &ExampleRunSettings, out: &Path, with_csv: bool) -> Result<(), CliError> {
    let dir = OutputDir::check(out).map_err(RunError::from)?;
    let mut files = dir.open().map_err(RunError::from)?;
    write_into(settings, &mut files, with_csv)?;
    let written = files.finish().map_err(RunError::from)?;
    wrote(&written, dir.path());
    Ok(())
}

/// Runs `settings`, writes its files into `files` and prints its summary.
pub fn write_into(
    settings: &ExampleRunSettings,
    files: &mut RunFiles,
    with_csv: bool,
) -> Result<(), CliError> {
    let run = section_2_5::run(settings)?;
    run.write(files, with_csv)?;
    println!("{}", run.summary);
    Ok(())
}
