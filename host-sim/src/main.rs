//! `host-sim`: the command line of the host simulation. Every value is checked by
//! [`host_sim::cli`]'s parsers before anything runs; a bad one is a usage error (exit
//! code 2) and nothing is written. A run that fails afterwards exits with 1 and names what
//! failed.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use clap::error::ErrorKind;
use clap::{CommandFactory, Parser, Subcommand};

use controller::example::ExampleParameters;
use host_sim::cli;
use host_sim::error::RunError;
use host_sim::output::OutputDir;
use host_sim::qp_check;
use host_sim::runs::section_2_5::{self, ExampleRunSettings};
use host_sim::runs::walk::{self, WalkSettings};
use host_sim::sim::ControlClock;

#[derive(Parser)]
#[command(
    name = "host-sim",
    about = "Host-side tools for the AMBER2 CLF-CBF-QP controller"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Solve seeded AMBER2-shaped QPs with qp-lite, cold and warm-started along a slowly
    /// varying sequence, and with Clarabel; print how closely they agree and qp-lite's own
    /// KKT residuals.
    QpCheck {
        /// Number of problems in the sequence (1..=1000000).
        #[arg(long, value_name = "COUNT", default_value_t = 1000, value_parser = |v: &str| cli::count(v, 1_000_000))]
        problems: usize,
        /// Seed of the problem generator.
        #[arg(long, default_value_t = 2024)]
        seed: u64,
    },
    /// Simulate the thesis's section 2.5 example (CLF tracking 0.5 sin t, CBFs keeping
    /// |x1| <= 0.4) at a fixed control rate; write the CSV, the panels of Fig. 2.1 as SVG
    /// and a summary into DIR. Every QP is also solved by Clarabel.
    Example {
        /// Output directory (created if missing).
        #[arg(long, value_name = "DIR", default_value = "out/example", value_parser = cli::output_dir)]
        out: PathBuf,
        /// Simulated time, s, in (0, 3600].
        #[arg(long, value_name = "SECONDS", default_value_t = 20.0, value_parser = cli::duration, allow_negative_numbers = true)]
        duration: f64,
        /// Control rate, Hz, in (0, 100000] (zero-order hold between ticks); duration × rate
        /// is at most 2e7 ticks.
        #[arg(long, value_name = "HZ", default_value_t = 1000.0, value_parser = cli::rate, allow_negative_numbers = true)]
        rate: f64,
        /// γ of both barriers, in (0, 1e6] (thesis Table 2.1: 1).
        #[arg(long, value_name = "GAMMA", default_value_t = 1.0, value_parser = cli::gamma, allow_negative_numbers = true)]
        gamma: f64,
        /// Run the same CLF without the two barriers, for comparison.
        #[arg(long)]
        no_cbf: bool,
        /// Skip the per-tick Clarabel cross-check.
        #[arg(long)]
        no_clarabel: bool,
    },
    /// Walk the AMBER2 stand-in with the CLF-CBF-QP (4.37) from the thesis's initial
    /// condition: write summary.json, walk.csv and the figures (Fig. 5.1–5.3, centre of
    /// pressure, relaxations) into DIR. Every QP is also solved by Clarabel.
    Walk {
        /// Output directory (created if missing).
        #[arg(long, value_name = "DIR", default_value = "out/walk", value_parser = cli::output_dir)]
        out: PathBuf,
        /// Steps to walk, in 1..=1000.
        #[arg(long, value_name = "COUNT", default_value_t = 20, value_parser = |v: &str| cli::count(v, 1000))]
        steps: usize,
        /// Run the CLF-QP (4.33) without CBF1–CBF5 from the same start.
        #[arg(long)]
        no_cbf: bool,
        /// Skip the per-QP Clarabel cross-check.
        #[arg(long)]
        no_clarabel: bool,
    },
    /// Regenerate every figure committed under docs/figures (the section 2.5 runs with
    /// γ = 1, without barriers, and with γ = 10), summaries included, into DIR.
    Figures {
        /// Output directory (created if missing).
        #[arg(long, value_name = "DIR", default_value = "docs/figures", value_parser = cli::output_dir)]
        out: PathBuf,
    },
}

/// A usage error found after parsing (a combination of values): printed like clap's own,
/// exit code 2.
fn usage_error(message: impl std::fmt::Display) -> ! {
    Cli::command()
        .error(ErrorKind::ValueValidation, message)
        .exit()
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let (name, result) = match cli.command {
        Command::QpCheck { problems, seed } => {
            let summary = qp_check::run(problems, seed);
            println!("{summary}");
            return if summary.all_agree() {
                ExitCode::SUCCESS
            } else {
                ExitCode::FAILURE
            };
        }
        Command::Example {
            out,
            duration,
            rate,
            gamma,
            no_cbf,
            no_clarabel,
        } => {
            let settings = ExampleRunSettings {
                duration,
                clock: ControlClock {
                    rate,
                    ..ControlClock::DEFAULT
                },
                cross_check: !no_clarabel,
                parameters: ExampleParameters {
                    barriers: !no_cbf,
                    gamma_lower: gamma,
                    gamma_upper: gamma,
                    ..ExampleParameters::default()
                },
                ..ExampleRunSettings::default()
            };
            if let Err(e) = settings.validate() {
                usage_error(format!(
                    "--duration {duration} at --rate {rate} Hz: {}",
                    e.requirement
                ));
            }
            ("example", run_example(&settings, &out, true))
        }
        Command::Walk {
            out,
            steps,
            no_cbf,
            no_clarabel,
        } => {
            let mut settings = WalkSettings::thesis();
            if no_cbf {
                settings = settings.without_barriers();
            }
            settings.steps = steps;
            settings.cross_check = !no_clarabel;
            settings.progress = true;
            ("walk", run_walk(&settings, &out))
        }
        Command::Figures { out } => ("figures", figures(&out)),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("host-sim {name}: {e}");
            ExitCode::FAILURE
        }
    }
}

fn run_example(settings: &ExampleRunSettings, out: &Path, with_csv: bool) -> Result<(), RunError> {
    let dir = OutputDir::check(out)?;
    let run = section_2_5::run(settings)?;
    let written = run.write(&dir, with_csv)?;
    println!("{}", run.summary);
    println!("wrote {} in {}", written.join(", "), dir.path().display());
    Ok(())
}

fn run_walk(settings: &WalkSettings, out: &Path) -> Result<(), RunError> {
    let dir = OutputDir::check(out)?;
    let started = std::time::Instant::now();
    let run = walk::run(settings)?;
    let elapsed = started.elapsed().as_secs_f64();
    let written = run.write(&dir)?;
    let s = &run.summary;
    println!(
        "{} ({}): {} of {} steps in {:.3} s simulated ({elapsed:.1} s wall)",
        s.name, s.controller, s.steps_completed, s.steps_requested, s.duration_s
    );
    match &s.failure {
        Some(f) => println!("failure: {}", f["description"].as_str().unwrap_or("?")),
        None => println!("no failure: every physical check held on every tick and impact"),
    }
    println!("wrote {} in {}", written.join(", "), dir.path().display());
    Ok(())
}

/// The committed figures, each from the command a user would type: `example`,
/// `example --no-cbf`, `example --gamma 10` (into `gamma10/`).
fn figures(out: &Path) -> Result<(), RunError> {
    let base = ExampleRunSettings::default();
    let no_cbf = ExampleRunSettings {
        parameters: ExampleParameters {
            barriers: false,
            ..base.parameters
        },
        ..base
    };
    let gamma10 = ExampleRunSettings {
        parameters: ExampleParameters {
            gamma_lower: 10.0,
            gamma_upper: 10.0,
            ..base.parameters
        },
        ..base
    };
    run_example(&base, out, false)?;
    run_example(&no_cbf, out, false)?;
    run_example(&gamma10, &out.join("gamma10"), false)
}
