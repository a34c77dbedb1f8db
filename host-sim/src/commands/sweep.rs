//! `sweep` and `sweep merge`: the robustness sweep.

use std::path::PathBuf;

use clap::{Args, Subcommand};
use controller::walking::ControlMode;
use experiments::error::RunError;
use experiments::output::OutputDir;
use experiments::runs::sweep::{self, Condition, SweepSettings};

use crate::args::{self, ConfigArgs, OutArgs, StepsArgs};
use crate::commands::{plural, walk_settings, wrote};
use crate::error::CliError;

/// The sweep's options.
#[derive(Args)]
pub struct SweepArgs {
    #[command(subcommand)]
    action: Option<SweepAction>,
    #[command(flatten)]
    out: OutArgs,
    #[command(flatten)]
    files: ConfigArgs,
    #[command(flatten)]
    steps: StepsArgs,
    /// Runs per condition, controller and bound, in 1..=100000.
    #[arg(long, value_name = "COUNT", default_value_t = 20, value_parser = |v: &str| args::count(v, 100_000), allow_negative_numbers = true)]
    runs: usize,
    /// Seed of every draw, in 0..=18446744073709551615.
    #[arg(long, default_value_t = 1, value_parser = args::seed, allow_negative_numbers = true)]
    seed: u64,
    /// Run only this part of the sweep: the jobs whose index is i modulo n, with i in 0..n
    /// (0-based: `--shard 0/2` and `--shard 1/2` make a whole sweep).
    #[arg(long, value_name = "I/N", default_value = "0/1", value_parser = args::shard)]
    shard: (usize, usize),
    /// The torque bound compared with none, N·m, in (0, 1000].
    #[arg(long, value_name = "NM", default_value_t = 30.0, value_parser = args::torque)]
    torque_limit: f64,
    #[arg(long, value_name = "KEY,…", value_delimiter = ',', value_parser = args::condition,
          help = format!("Only these conditions, by their keys (default: all of them; a key listed twice runs once): {}", args::condition_keys()))]
    conditions: Vec<Condition>,
    /// Only these controllers: clf-cbf-qp, clf-qp (default: both).
    #[arg(long, value_name = "NAME,…", value_delimiter = ',', value_parser = args::controller)]
    controllers: Vec<ControlMode>,
    /// Only without the torque bound.
    #[arg(long)]
    unbounded_only: bool,
    /// Start every step after the first with the desired outputs on the outputs the impact
    /// left, blending into the gait's over this fraction of its step time (0: none, the
    /// default), in 0..=1 (`walk --step-transition`).
    #[arg(long, value_name = "F", default_value_t = 0.0, value_parser = args::fraction)]
    step_transition: f64,
}

#[derive(Subcommand)]
enum SweepAction {
    /// Combine sweep directories (shards, or pieces of a resumed sweep, all of one sweep:
    /// the same seed, steps, bound and configuration) into DIR: one runs.jsonl without
    /// duplicates, and its table.csv and table.svg.
    Merge {
        /// Output directory (created if missing).
        #[arg(long, value_name = "DIR", value_parser = args::output_dir)]
        out: PathBuf,
        /// The sweep directories to combine.
        #[arg(required = true, value_name = "PART")]
        parts: Vec<PathBuf>,
    },
}

/// Runs the sweep, or merges parts of one.
pub fn run(args: &SweepArgs) -> Result<(), CliError> {
    if let Some(SweepAction::Merge { out, parts }) = &args.action {
        let dir = OutputDir::check(out).map_err(RunError::from)?;
        let merged = sweep::merge(parts, &dir)?;
        for (path, lines) in &merged.skipped_lines {
            warn_skipped(path, lines);
        }
        println!(
            "{} from {}",
            plural(merged.runs, "run"),
            plural(parts.len(), "part")
        );
        wrote(&merged.written, dir.path());
        return Ok(());
    }
    let mut base = walk_settings(&args.files)?;
    if let Some(steps) = args.steps.steps {
        base.steps = steps;
    }
    base.step_transition = args.step_transition;
    let settings = SweepSettings {
        base,
        conditions: if args.conditions.is_empty() {
            Condition::standard()
        } else {
            args.conditions.clone()
        },
        runs: args.runs,
        torque_limits: if args.unbounded_only {
            vec![None]
        } else {
            vec![None, Some(args.torque_limit)]
        },
        controllers: if args.controllers.is_empty() {
            ControlMode::ALL.to_vec()
        } else {
            args.controllers.clone()
        },
        seed: args.seed,
        shard: args.shard,
    };
    let dir = OutputDir::check(&args.out.or_default("sweep")).map_err(RunError::from)?;
    let started = std::time::Instant::now();
    let report = sweep::run(&settings, &dir, true)?;
    warn_skipped(&dir.path().join(sweep::RUNS_FILE), &report.skipped_lines);
    println!(
        "{} now ({} already done) of this shard's {} in {:.1} s",
        plural(report.ran, "run"),
        report.total - report.ran,
        report.total,
        started.elapsed().as_secs_f64(),
    );
    wrote(&report.written, dir.path());
    Ok(())
}

fn warn_skipped(path: &std::path::Path, lines: &[usize]) {
    for line in lines {
        eprintln!(
            "host-sim sweep: warning: {} line {line} is not a run record; skipped (its run is done again)",
            path.display()
        );
    }
}
