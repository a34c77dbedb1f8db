//! `hil`: the walk with the firmware in QEMU computing every tick.

use std::path::PathBuf;

use clap::Args;
use experiments::error::RunError;
use experiments::output::OutputDir;
use experiments::runs::hil::{self, HilConfig, link};

use crate::args::{ConfigArgs, OutArgs, StepsArgs};
use crate::commands::walk::{fell, report};
use crate::commands::{walk_settings, wrote};
use crate::error::{CheckFailed, CliError};

/// The host-in-the-loop run's options.
#[derive(Args)]
pub struct HilArgs {
    #[command(flatten)]
    out: OutArgs,
    #[command(flatten)]
    files: ConfigArgs,
    #[command(flatten)]
    steps: StepsArgs,
    /// Skip the per-QP Clarabel cross-check of the host's controller.
    #[arg(long)]
    no_clarabel: bool,
    /// The firmware ELF (default: firmware/target/thumbv7em-none-eabihf/release/firmware in
    /// the checkout that holds the current directory, else in the one host-sim was built
    /// from).
    #[arg(long, value_name = "FILE")]
    elf: Option<PathBuf>,
    /// The QEMU binary.
    #[arg(long, value_name = "FILE", default_value = "qemu-system-arm")]
    qemu: PathBuf,
}

/// Runs the walk with the firmware in the loop.
pub fn run(args: &HilArgs) -> Result<(), CliError> {
    let mut walk = walk_settings(&args.files)?;
    if let Some(steps) = args.steps.steps {
        walk.steps = steps;
    }
    walk.cross_check = !args.no_clarabel;
    walk.progress = true;
    hil::check_configuration(&walk).map_err(RunError::from)?;
    let mut link = HilConfig::new(args.elf.clone().unwrap_or_else(hil::default_elf));
    link.qemu.clone_from(&args.qemu);
    let dir = OutputDir::check(&args.out.or_default("hil")).map_err(RunError::from)?;
    link::install_interrupt_handler().map_err(RunError::from)?;
    let started = std::time::Instant::now();
    let run = hil::run(&hil::HilSettings { walk, link })?;
    let elapsed = started.elapsed().as_secs_f64();
    let mut files = dir.open().map_err(RunError::from)?;
    run.walk.write(&mut files, true)?;
    let written = files.finish().map_err(RunError::from)?;
    let c = &run.comparison;
    report(
        &run.walk,
        &format!("with the firmware in the loop ({elapsed:.1} s wall)"),
    );
    println!(
        "{} ticks computed by the firmware, {} bit-identical to the host's; largest |u_firmware - u_host| = {:e} N·m; frames rejected by the firmware {}, replies rejected by the host {}",
        c.ticks,
        c.bit_identical_ticks,
        c.max_torque_deviation,
        c.frames_rejected,
        c.replies_rejected
    );
    print!("{}", hil::cost_table(c));
    wrote(&written, dir.path());
    if c.max_torque_deviation > hil::TORQUE_AGREEMENT || !c.max_torque_deviation.is_finite() {
        return Err(CliError::Check(CheckFailed::FirmwareDiffers {
            deviation: c.max_torque_deviation,
            limit: hil::TORQUE_AGREEMENT,
        }));
    }
    fell(&run.walk)
}
