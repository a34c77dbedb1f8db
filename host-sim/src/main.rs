//! `host-sim`: the command-line front end of the host simulation.

use clap::{Parser, Subcommand};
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
}

fn main() -> std::process::ExitCode {
    let cli = Cli::parse();
    match cli.command {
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
