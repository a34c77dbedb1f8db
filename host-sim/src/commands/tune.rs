//! `tune`: rung 2, a seeded search over the barriers and boundaries of a gait.

use std::path::PathBuf;

use clap::Args;
use experiments::config::Config;
use experiments::error::RunError;
use experiments::output::OutputDir;
use experiments::runs::tune;

use crate::args::{self, OutArgs};
use crate::commands::{plural, wrote};
use crate::error::{CliError, UsageError};

/// The search's options.
#[derive(Args)]
pub struct TuneArgs {
    #[command(flatten)]
    out: OutArgs,
    /// The configuration whose gait is kept (default: the thesis's).
    #[arg(long, value_name = "FILE")]
    base: Option<PathBuf>,
    /// Number of trials, in 1..=100000.
    #[arg(long, value_name = "COUNT", default_value_t = 200, value_parser = |v: &str| args::count(v, 100_000), allow_negative_numbers = true)]
    trials: usize,
    /// Steps each trial walks at most, in 1..=1000.
    #[arg(long, value_name = "COUNT", default_value_t = 20, value_parser = |v: &str| args::count(v, 1000), allow_negative_numbers = true)]
    steps: usize,
    /// Seed of the search, in 0..=18446744073709551615.
    #[arg(long, default_value_t = 1, value_parser = args::seed, allow_negative_numbers = true)]
    seed: u64,
    /// Write only trial INDEX's configuration to DIR/trial_INDEX.toml, without searching:
    /// a row of trials.csv, or any other index (each index is its own draw of the seed's
    /// stream, whether or not --trials reached it).
    #[arg(long, value_name = "INDEX")]
    write_trial: Option<usize>,
}

/// Runs the search, or writes one trial.
pub fn run(args: &TuneArgs) -> Result<(), CliError> {
    let base = match &args.base {
        Some(path) => Config::load(path, &Config::thesis()).map_err(UsageError::Config)?,
        None => Config::thesis(),
    };
    let command = format!(
        "host-sim tune{} --trials {} --steps {} --seed {}",
        args.base
            .as_ref()
            .map(|p| format!(" --base {}", p.display()))
            .unwrap_or_default(),
        args.trials,
        args.steps,
        args.seed
    );
    let dir = OutputDir::check(&args.out.or_default("tune")).map_err(RunError::from)?;
    let space = tune::SearchSpace::default();
    if let Some(index) = args.write_trial {
        let config = tune::trial_config(&base, &space, args.steps, args.seed, index)?;
        let header = format!("Trial {index} of: {command}");
        let mut files = dir.open().map_err(RunError::from)?;
        files
            .write(
                &format!("trial_{index}.toml"),
                config.to_commented_toml(&header).as_bytes(),
            )
            .map_err(RunError::from)?;
        // One more trial's file beside the search's: nothing else is removed.
        wrote(files.written(), dir.path());
        return Ok(());
    }
    let started = std::time::Instant::now();
    let search = tune::run(&base, &space, args.trials, args.steps, args.seed, true)?;
    let elapsed = started.elapsed().as_secs_f64();
    let mut files = dir.open().map_err(RunError::from)?;
    files
        .write("trials.csv", search.csv().as_bytes())
        .map_err(RunError::from)?;
    let shown = search.trials.len().min(5);
    println!("best {shown} of {}:", plural(args.trials, "trial"));
    for t in search.trials.iter().take(shown) {
        println!(
            "trial {:>5}: {:>3} steps, {:7.3} s, {}",
            t.index, t.steps, t.time, t.failure
        );
    }
    if let Some(best) = search.trials.first() {
        let mut config = best.config.clone();
        config.name = format!("{}-retuned", base.name);
        config.simulation.steps = base.simulation.steps;
        let header = format!(
            "Rung 2: {}'s gait with its barrier parameters and boundary functions retuned.\n\
             Written by: {command}\n\
             Best of {} (trial {}): {} of {} steps, {:.3} s, failure: {}.\n\
             Search time {elapsed:.0} s on this machine.",
            base.name,
            plural(args.trials, "trial"),
            best.index,
            best.steps,
            args.steps,
            best.time,
            best.failure
        );
        files
            .write("best.toml", config.to_commented_toml(&header).as_bytes())
            .map_err(RunError::from)?;
    }
    let written = files.finish().map_err(RunError::from)?;
    println!("{} in {elapsed:.1} s", plural(args.trials, "trial"));
    wrote(&written, dir.path());
    Ok(())
}
