//! `walk`: the main job.

use clap::Args;
use experiments::error::RunError;
use experiments::output::OutputDir;
use experiments::runs::sweep::{self, Job};
use experiments::runs::walk::{self, WalkRun, WalkSettings};
use plant::Outcome;

use crate::args::{self, ConfigArgs, OutArgs, StepsArgs};
use crate::commands::{plural, walk_settings, wrote};
use crate::error::{CliError, UsageError};

/// The walk's options.
#[derive(Args)]
pub struct WalkArgs {
    #[command(flatten)]
    out: OutArgs,
    #[command(flatten)]
    files: ConfigArgs,
    #[command(flatten)]
    steps: StepsArgs,
    /// Run the CLF-QP (4.33) without CBF1–CBF5 from the same start.
    #[arg(long)]
    no_cbf: bool,
    /// Skip the per-QP Clarabel cross-check.
    #[arg(long)]
    no_clarabel: bool,
    /// Walk one run of the robustness sweep instead, named by its key in runs.jsonl
    /// (`condition|controller|bound|run`, e.g. `push_4Ns|clf-cbf-qp|30Nm|7`): the same
    /// draws, plant and controller as `sweep` with the same seed and configuration, with
    /// every figure and the per-tick CSV; summary.json records the key and the draws.
    #[arg(long, value_name = "KEY", value_parser = args::sweep_run, conflicts_with = "no_cbf")]
    sweep_run: Option<Job>,
    /// The sweep's seed, for --sweep-run, in 0..=18446744073709551615.
    #[arg(long, default_value_t = 1, value_parser = args::seed, requires = "sweep_run", allow_negative_numbers = true)]
    seed: u64,
}

/// Runs the walk.
pub fn run(args: &WalkArgs) -> Result<(), CliError> {
    let mut settings = walk_settings(&args.files)?;
    if args.no_cbf {
        settings = settings.without_barriers();
    }
    if let Some(steps) = args.steps.steps {
        settings.steps = steps;
    }
    settings.cross_check = !args.no_clarabel;
    settings.progress = true;
    if let Some(job) = &args.sweep_run {
        settings = sweep::replay(&settings, job, args.seed);
        settings.check().map_err(|source| UsageError::Option {
            option: "--sweep-run",
            source,
        })?;
    }
    let out = args.out.or_default("walk");
    let run = walk_into(&settings, &out)?;
    fell(&run)
}

/// Walks `settings`, writes every file into `out` and prints what happened.
pub fn walk_into(settings: &WalkSettings, out: &std::path::Path) -> Result<WalkRun, CliError> {
    let dir = OutputDir::check(out).map_err(RunError::from)?;
    let started = std::time::Instant::now();
    let run = walk::run(settings)?;
    let elapsed = started.elapsed().as_secs_f64();
    let mut files = dir.open().map_err(RunError::from)?;
    run.write(&mut files, true)?;
    let written = files.finish().map_err(RunError::from)?;
    report(&run, &format!("({elapsed:.1} s wall)"));
    wrote(&written, dir.path());
    Ok(run)
}

/// The walk's two lines: how far it went, and whether every check held.
pub fn report(run: &WalkRun, tail: &str) {
    let s = &run.summary;
    println!(
        "{} ({}): {} of {} in {:.3} s simulated {tail}",
        s.name,
        s.controller,
        s.steps_completed,
        plural(s.steps_requested, "step"),
        s.duration_s
    );
    if let Some(stop) = s.robot.as_ref().and_then(|r| r.safety_stop.as_ref()) {
        println!(
            "the supervisor stopped the walk at {:.3} s: {}",
            stop.t_s, stop.description
        );
    }
    match run.trajectory.outcome {
        Outcome::Failed(failure) => println!("failure: {failure}"),
        Outcome::Completed => {
            println!("no failure: every physical check held on every tick and impact");
        }
    }
}

/// Exit code 3 for a walk that fell.
pub fn fell(run: &WalkRun) -> Result<(), CliError> {
    match run.trajectory.outcome {
        Outcome::Failed(failure) => Err(CliError::Fell(failure)),
        Outcome::Completed => Ok(()),
    }
}
