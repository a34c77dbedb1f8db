//! `config`: the compiled-in configuration as a commented file.

use clap::Args;
use experiments::config::Config;

use crate::error::CliError;

/// The command's one flag.
#[derive(Args)]
pub struct ConfigCommandArgs {
    /// Print the defaults (the only thing this command does; the flag says so).
    #[arg(long, required = true)]
    print_default: bool,
}

/// Prints the defaults.
pub fn run(_: &ConfigCommandArgs) -> Result<(), CliError> {
    print!(
        "{}",
        Config::default().to_commented_toml(
            "host-sim's compiled-in configuration (host-sim config --print-default).\n\
             Every field is optional: a file passed to `walk --config` keeps these\n\
             values for whatever it leaves out."
        )
    );
    Ok(())
}
