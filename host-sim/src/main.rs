//! `host-sim`: the command line of the AMBER2 host simulation. Every value is checked by
//! its parser before anything runs; the runs are the `experiments` library's. How a command
//! ends is one table of exit codes ([`error`]): 0 done, 1 the run failed, 2 a usage error
//! (nothing written), 3 the walk did not walk every step (its files written).

mod args;
mod commands;
mod error;

use std::process::ExitCode;

use clap::Parser;

/// Host-side tools for the AMBER2 CLF-CBF-QP controller.
#[derive(Parser)]
#[command(
    name = "host-sim",
    version,
    about = "Host-side tools for the AMBER2 CLF-CBF-QP controller",
    after_help = "Exit codes: 0 done (a walk walked every step); 1 the run could not finish or a check failed; 2 a usage error (nothing written); 3 a walk ran and wrote its files but did not walk every step (the robot fell or a physical check failed; summary.json's failure says which)."
)]
pub struct Cli {
    #[command(subcommand)]
    command: commands::Command,
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let name = cli.command.name();
    error::exit(name, cli.command.run())
}
