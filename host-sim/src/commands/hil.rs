//! `hil`: the walk with the firmware in QEMU computing every tick.

use std::path::PathBuf;

use clap::Args;
use controller::biped::BipedModel;
use experiments::error::RunError;
use experiments::output::OutputDir;
use experiments::runs::day::DaySettings;
use experiments::runs::hil::{self, HilConfig, link};
use experiments::runs::walk::Interface;
use experiments::runs::walk::speed::{SpeedChange, SpeedCommand, SpeedSchedule};

use crate::args::{ConfigArgs, OutArgs, StepsArgs};
use crate::commands::walk::{fell, report};
use crate::commands::{walk_settings, wrote};
use crate::error::{CheckFailed, CliError, UsageError};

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
    /// The day instead of the walk, through the robot loop alone (`day --robot-loop`'s: stand
    /// 2 s, start, walk the steps, stop at the last landing, stand 2 s once at rest) on the
    /// firmware's one gait; needs an image built with the feature `standing` (default ELF:
    /// firmware/target/standing/thumbv7em-none-eabihf/release/firmware), whose loop carries
    /// out the stand and walk commands. Writes the day's files.
    #[arg(long)]
    day: bool,
}

/// The day with the firmware in the loop (`hil --day`).
fn run_day(args: &HilArgs) -> Result<(), CliError> {
    let walk = walk_settings(&args.files)?;
    hil::check_configuration(&walk).map_err(RunError::from)?;
    let Interface::Robot(robot) = walk.interface else {
        return Err(UsageError::Combination {
            options: "hil --day with robot.interface = \"privileged\"".into(),
            reason: "the firmware is the robot loop".into(),
        }
        .into());
    };
    let model = BipedModel::new(walk.model).map_err(RunError::from)?;
    // The firmware's one gait, as a one-gait speed command (nothing to switch).
    let speed = walk.controller.gait.v_hip;
    let schedule = SpeedSchedule {
        changes: vec![SpeedChange {
            from_step: 0,
            speed,
        }],
    };
    let command = SpeedCommand::new(vec![(speed, walk.controller)], schedule, 1).map_err(|e| {
        UsageError::Combination {
            options: "hil --day".into(),
            reason: e.to_string(),
        }
    })?;
    let steps = args.steps.steps.unwrap_or(6);
    let mut settings = DaySettings::new(&model, command, walk.controller, steps)?;
    settings.cross_check = !args.no_clarabel;
    let mut link = HilConfig::new(args.elf.clone().unwrap_or_else(hil::default_standing_elf));
    link.qemu.clone_from(&args.qemu);
    let dir = OutputDir::check(&args.out.or_default("hil-day")).map_err(RunError::from)?;
    link::install_interrupt_handler().map_err(RunError::from)?;
    let started = std::time::Instant::now();
    let (run, c) = hil::run_day(&model, &settings, &robot, &link)?;
    let elapsed = started.elapsed().as_secs_f64();
    let mut files = dir.open().map_err(RunError::from)?;
    run.write(&model, &mut files)?;
    let written = files.finish().map_err(RunError::from)?;
    let s = &run.summary;
    println!(
        "the day with the firmware in the loop ({elapsed:.1} s wall): {}; {} of {} steps landed",
        s.failure.as_deref().unwrap_or("completed"),
        s.steps[1],
        s.steps[0]
    );
    let check = compared(&c);
    wrote(&written, dir.path());
    check?;
    match run.trajectory.outcome {
        plant::Outcome::Failed(failure) => Err(CliError::Fell(failure)),
        plant::Outcome::Completed => Ok(()),
    }
}

/// Runs the walk with the firmware in the loop.
pub fn run(args: &HilArgs) -> Result<(), CliError> {
    if args.day {
        return run_day(args);
    }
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
    let check = compared(c);
    wrote(&written, dir.path());
    check?;
    fell(&run.walk)
}

/// Prints the firmware against the host and its costs; an error if a torque differs by more
/// than [`hil::TORQUE_AGREEMENT`].
fn compared(c: &hil::Comparison) -> Result<(), CliError> {
    println!(
        "{} ticks computed by the firmware, {} bit-identical to the host's; largest |u_firmware - u_host| = {:e} N·m; frames rejected by the firmware {}, replies rejected by the host {}",
        c.ticks,
        c.bit_identical_ticks,
        c.max_torque_deviation,
        c.frames_rejected,
        c.replies_rejected
    );
    print!("{}", hil::cost_table(c));
    if let Some(ram) = c.ram {
        println!(
            "firmware RAM: {} B static + {} B of stack at its deepest (painted, of a {} B region) = {} B",
            ram.static_bytes,
            ram.stack_bytes,
            ram.stack_region_bytes,
            ram.total()
        );
    }
    if c.max_torque_deviation > hil::TORQUE_AGREEMENT || !c.max_torque_deviation.is_finite() {
        return Err(CliError::Check(CheckFailed::FirmwareDiffers {
            deviation: c.max_torque_deviation,
            limit: hil::TORQUE_AGREEMENT,
        }));
    }
    Ok(())
}
