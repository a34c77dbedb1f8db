//! `host-sim`: the command-line front end of the host simulation.

use clap::{Parser, Subcommand};
use std::path::PathBuf;

use controller::example::ExampleParameters;
use host_sim::example_run::{self, ExampleRunSettings};
use host_sim::qp_check;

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
    /// Solve seeded AMBER2-shaped QPs (12 variables, 3 equalities, 24 inequalities) with
    /// qp-lite, cold and warm-started along a slowly varying sequence, and with Clarabel;
    /// print how closely they agree and qp-lite's own KKT residuals.
    QpCheck {
        /// Number of problems in the sequence.
        #[arg(long, default_value_t = 1000)]
        problems: usize,
        /// Seed of the problem generator.
        #[arg(long, default_value_t = 2024)]
        seed: u64,
    },
    /// Simulate the thesis's section 2.5 example (CLF tracking 0.5 sin t, CBFs keeping
    /// |x1| <= 0.4) at a fixed control rate; write example.csv, the three panels of
    /// Fig. 2.1 as SVG and a summary into DIR. Every QP is also solved by Clarabel.
    Example {
        /// Output directory (created if missing).
        #[arg(long, default_value = "out/example")]
        out: PathBuf,
        /// Simulated time, s.
        #[arg(long, default_value_t = 20.0)]
        duration: f64,
        /// Control rate, Hz (zero-order hold between ticks).
        #[arg(long, default_value_t = 1000.0)]
        rate: f64,
        /// γ of both barriers (thesis Table 2.1: 1).
        #[arg(long, default_value_t = 1.0)]
        gamma: f64,
        /// Run the same CLF without the two barriers, for comparison.
        #[arg(long)]
        no_cbf: bool,
        /// Skip the per-tick Clarabel cross-check.
        #[arg(long)]
        no_clarabel: bool,
    },
}

fn main() -> std::process::ExitCode {
    let cli = Cli::parse();
    match cli.command {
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
                control_rate: rate,
                cross_check: !no_clarabel,
                parameters: ExampleParameters {
                    barriers: !no_cbf,
                    gamma_lower: gamma,
                    gamma_upper: gamma,
                    ..ExampleParameters::default()
                },
                ..ExampleRunSettings::default()
            };
            match run_example(&settings, &out) {
                Ok(()) => std::process::ExitCode::SUCCESS,
                Err(e) => {
                    eprintln!("example: {e}");
                    std::process::ExitCode::FAILURE
                }
            }
        }
        Command::QpCheck { problems, seed } => {
            let summary = qp_check::run(problems, seed);
            println!("{summary}");
            if summary.all_agree() {
                std::process::ExitCode::SUCCESS
            } else {
                std::process::ExitCode::FAILURE
            }
        }
    }
}

fn run_example(
    settings: &ExampleRunSettings,
    out: &std::path::Path,
) -> Result<(), Box<dyn std::error::Error>> {
    std::fs::create_dir_all(out)?;
    let run = example_run::run(settings)?;
    let (csv, prefix) = if settings.parameters.barriers {
        ("example.csv", "example_")
    } else {
        ("example_no_cbf.csv", "example_no_cbf_")
    };
    run.write_csv(out, csv)?;
    run.write_plots(out, prefix, settings.parameters.bound)?;
    let summary = run.summary.to_string();
    std::fs::write(
        out.join(format!("{prefix}summary.txt")),
        format!("{summary}\n"),
    )?;
    println!("{summary}");
    println!("wrote {} and {prefix}*.svg in {}", csv, out.display());
    Ok(())
}
