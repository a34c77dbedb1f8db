//! `qp-check`: qp-lite against Clarabel on a seeded sequence of AMBER2-shaped problems, cold
//! and warm-started, with qp-lite's own KKT residuals. Exit code 0 when every problem agrees
//! within [`testkit::qp_check::AGREEMENT`], 1 when one does not, 2 for a bad value.
//!
//! `cargo run --release -p testkit --bin qp-check -- --problems 1000 --seed 2024`

use std::process::ExitCode;

use clap::Parser;

/// qp-lite against Clarabel along a slowly varying sequence of AMBER2-shaped QPs.
#[derive(Parser)]
#[command(name = "qp-check")]
struct Args {
    /// Number of problems in the sequence, in 1..=1000000.
    #[arg(long, value_name = "COUNT", default_value_t = 1000,
          value_parser = clap::value_parser!(u32).range(1..=1_000_000))]
    problems: u32,
    /// Seed of the problem generator, any u64.
    #[arg(long, default_value_t = 2024)]
    seed: u64,
}

fn main() -> ExitCode {
    let args = Args::parse();
    let summary = testkit::qp_check::run(args.problems as usize, args.seed);
    println!("{summary}");
    if summary.all_agree() {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    }
}
