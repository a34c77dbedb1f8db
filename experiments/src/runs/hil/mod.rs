//! The host-in-the-loop walk: the walk of [`super::walk`] through the robot loop, with the
//! loop's every tick computed by the firmware on the emulated Cortex-M7. The host integrates
//! the plant with the project's one simulator ([`plant::HybridSimulator`], wired to the
//! robot's sensors by [`plant::Wired`]); every sample (each control tick, and each touchdown,
//! as a contact interrupt samples a robot's firmware) it sends the plant's sensor frame to
//! the firmware in QEMU ([`link::HilLink`]) and the motors get the torques of the reply.
//! Beside it the host runs its own `RobotLoop` on the same frames, so each tick's reply
//! (motor torques, status, both diagnostics) is compared with the host's bit for bit, and
//! each reply's per-part instruction counts (`control_tick::protocol::TickCost`, SysTick
//! under `-icount shift=0`) are collected, the touchdown ticks' apart.
//!
//! Owns the exchange per tick, the comparison with the host, the cost statistics and the
//! extra fields of `summary.json`. The summary, the CSV and the figures are the walk's own
//! ([`super::walk::run_with`]): one copy. Does not own QEMU's process ([`link`]) or the
//! wire format (`control_tick::protocol`).
//!
//! # The firmware's configuration
//!
//! The image runs the configuration compiled into it (`control_tick::Configuration::firmware`:
//! `BipedParameters::default()`, `WalkingParameters::default()`, `RobotParameters::default()`).
//! A walk whose model, controller or robot loop differs from it would compare two different
//! loops, so it is refused before QEMU starts, naming the fields (the loop's rate is the
//! walk's control rate); the simulation's other settings (steps, sub-steps, the plant's own
//! sensors) are the host's and may differ.

use std::fmt;
use std::path::{Path, PathBuf};

use control_tick::Configuration;
use control_tick::protocol::{Answer, TickCost};
use controller::biped::BipedParameters;
use controller::robot::{MotorTorques, RobotOutput, RobotParameters, SensorFrame};
use controller::walking::WalkingParameters;
use serde::Serialize;

use plant::ControlClock;

use crate::config::Config;
use crate::error::RunError;
use crate::runs::walk::{self, Interface, TickLog, WalkRun, WalkSettings};
pub use link::{HilConfig, HilError, HilLink, QEMU_INSTRUCTIONS_PER_COUNT};

pub mod link;

/// Torques of the firmware and of the host may differ by at most this, N·m, or the run
/// fails (after writing its files). In practice they agree bit for bit (the README says why).
pub const TORQUE_AGREEMENT: f64 = 1e-9;

/// How to run the host-in-the-loop walk.
#[derive(Clone, Debug)]
pub struct HilSettings {
    /// The walk: configuration, steps, clock, Clarabel cross-check.
    pub walk: WalkSettings,
    /// QEMU and the firmware ELF.
    pub link: HilConfig,
}

/// Where the walk's configuration differs from the firmware's compiled-in one.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ConfigurationMismatch {
    /// The fields, as the configuration file names them (`robot.…` for the robot loop's,
    /// which the file does not carry).
    pub fields: Vec<String>,
}

impl fmt::Display for ConfigurationMismatch {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "the firmware runs its compiled-in configuration (BipedParameters::default(), \
             WalkingParameters::default(), RobotParameters::default() at 1 kHz); this walk \
             differs in {}. Walk it with `host-sim walk`, or make it the default and rebuild \
             the firmware",
            self.fields.join(", ")
        )
    }
}

impl std::error::Error for ConfigurationMismatch {}

/// The firmware against the host over a whole walk.
#[derive(Clone, Debug, Default)]
pub struct Comparison {
    /// Ticks exchanged with the firmware (control ticks and touchdown samples).
    pub ticks: usize,
    /// Ticks whose reply (motor torques, loop status, walking and loop diagnostics) equals,
    /// bit for bit, what the host's loop computed for the same frame.
    pub bit_identical_ticks: usize,
    /// The largest |u_firmware − u_host| over every motor and tick, N·m.
    pub max_torque_deviation: f64,
    /// Frames the firmware rejected (its own count, from the last reply).
    pub frames_rejected: u32,
    /// Reply frames the host rejected.
    pub replies_rejected: u32,
    /// The cost of every tick the firmware computed, in reply order.
    pub costs: Vec<TickCost>,
    /// For each of `costs`, the host loop's supervisor state after that tick and whether it
    /// saw a touchdown: where the largest ticks are.
    pub tick_kinds: Vec<(controller::robot::SupervisorState, bool)>,
    /// The cost of each tick on which the loop detected a touchdown (the impact map and the
    /// new stance's first tick), in order.
    pub touchdown_costs: Vec<TickCost>,
    /// The firmware's RAM at the run's end: its static and the deepest its stack went.
    pub ram: Option<link::RamUse>,
}

/// Median and maximum of one quantity over the walk.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Spread {
    /// The middle value (the upper one of an even count).
    pub median: u64,
    /// The largest.
    pub max: u64,
}

/// Median and maximum of each part (in [`TickCost::PARTS`] order) and of the whole tick
/// (the last entry), in instructions: SysTick counts × [`QEMU_INSTRUCTIONS_PER_COUNT`].
/// `None` without ticks.
#[must_use]
pub fn spreads(costs: &[TickCost]) -> Option<[Spread; TickCost::PART_COUNT + 1]> {
    let per_tick = |f: &dyn Fn(&TickCost) -> u64| -> Option<Spread> {
        let mut v: Vec<u64> = costs.iter().map(f).collect();
        v.sort_unstable();
        let to_instructions = |c: u64| c * u64::from(QEMU_INSTRUCTIONS_PER_COUNT);
        Some(Spread {
            median: to_instructions(*v.get(v.len() / 2)?),
            max: to_instructions(*v.last()?),
        })
    };
    let mut out = [Spread { median: 0, max: 0 }; TickCost::PART_COUNT + 1];
    for (i, slot) in out.iter_mut().enumerate() {
        *slot = if i < TickCost::PART_COUNT {
            per_tick(&|c| u64::from(c.counts.get(i).copied().unwrap_or(0)))?
        } else {
            per_tick(&TickCost::total)?
        };
    }
    Some(out)
}

impl Comparison {
    /// [`spreads`] of every tick.
    #[must_use]
    pub fn instructions(&self) -> Option<[Spread; TickCost::PART_COUNT + 1]> {
        spreads(&self.costs)
    }

    /// [`spreads`] of the touchdown ticks.
    #[must_use]
    pub fn touchdown_instructions(&self) -> Option<[Spread; TickCost::PART_COUNT + 1]> {
        spreads(&self.touchdown_costs)
    }
}

/// A finished host-in-the-loop walk.
pub struct HilRun {
    /// The walk as the plant experienced it (the firmware's torques applied), with the
    /// comparison's fields in its summary.
    pub walk: WalkRun,
    /// The firmware against the host.
    pub comparison: Comparison,
}

/// Pushes `name` onto `fields` when `ours` and `theirs` differ.
fn differ<T: PartialEq>(fields: &mut Vec<String>, name: &str, ours: &T, theirs: &T) {
    if ours != theirs {
        fields.push(name.to_owned());
    }
}

/// The robot loop's fields by which `ours` differs from `theirs`, as `robot.part.field`.
fn robot_fields(ours: &RobotParameters, theirs: &RobotParameters) -> Vec<String> {
    let mut f = Vec::new();
    differ(&mut f, "robot.rate", &ours.rate, &theirs.rate);
    let (a, b) = (&ours.sensors, &theirs.sensors);
    differ(
        &mut f,
        "robot.sensors.counts_per_revolution",
        &a.counts_per_revolution,
        &b.counts_per_revolution,
    );
    differ(
        &mut f,
        "robot.sensors.zero_offset",
        &a.zero_offset,
        &b.zero_offset,
    );
    differ(
        &mut f,
        "robot.sensors.direction",
        &a.direction,
        &b.direction,
    );
    differ(&mut f, "robot.sensors.contact", &a.contact, &b.contact);
    differ(&mut f, "robot.sensors.rates", &a.rates, &b.rates);
    let (a, b) = (&ours.estimator, &theirs.estimator);
    differ(&mut f, "robot.estimator.kind", &a.kind, &b.kind);
    differ(
        &mut f,
        "robot.estimator.angle_noise",
        &a.angle_noise,
        &b.angle_noise,
    );
    differ(
        &mut f,
        "robot.estimator.acceleration_noise",
        &a.acceleration_noise,
        &b.acceleration_noise,
    );
    differ(
        &mut f,
        "robot.estimator.model_acceleration_noise",
        &a.model_acceleration_noise,
        &b.model_acceleration_noise,
    );
    differ(
        &mut f,
        "robot.estimator.model_error_drift",
        &a.model_error_drift,
        &b.model_error_drift,
    );
    let (a, b) = (&ours.touchdown, &theirs.touchdown);
    differ(
        &mut f,
        "robot.touchdown.phase_gate",
        &a.phase_gate,
        &b.phase_gate,
    );
    differ(
        &mut f,
        "robot.touchdown.landing_tolerance",
        &a.landing_tolerance,
        &b.landing_tolerance,
    );
    differ(
        &mut f,
        "robot.touchdown.stuck_clearance",
        &a.stuck_clearance,
        &b.stuck_clearance,
    );
    differ(
        &mut f,
        "robot.touchdown.stuck_time",
        &a.stuck_time,
        &b.stuck_time,
    );
    differ(
        &mut f,
        "robot.touchdown.level_tolerance",
        &a.level_tolerance,
        &b.level_tolerance,
    );
    differ(
        &mut f,
        "robot.touchdown.rest_band",
        &a.rest_band,
        &b.rest_band,
    );
    differ(
        &mut f,
        "robot.touchdown.rest_time",
        &a.rest_time,
        &b.rest_time,
    );
    differ(
        &mut f,
        "robot.touchdown.initial_stance",
        &a.initial_stance,
        &b.initial_stance,
    );
    let (a, b) = (&ours.supervisor, &theirs.supervisor);
    differ(
        &mut f,
        "robot.supervisor.pitch_limit",
        &a.pitch_limit,
        &b.pitch_limit,
    );
    differ(
        &mut f,
        "robot.supervisor.min_hip_height",
        &a.min_hip_height,
        &b.min_hip_height,
    );
    differ(
        &mut f,
        "robot.supervisor.roll_limit",
        &a.roll_limit,
        &b.roll_limit,
    );
    differ(
        &mut f,
        "robot.supervisor.hold_time",
        &a.hold_time,
        &b.hold_time,
    );
    differ(
        &mut f,
        "robot.supervisor.watchdog_time",
        &a.watchdog_time,
        &b.watchdog_time,
    );
    differ(&mut f, "robot.supervisor.damping", &a.damping, &b.damping);
    differ(
        &mut f,
        "robot.supervisor.ramp_time",
        &a.ramp_time,
        &b.ramp_time,
    );
    differ(
        &mut f,
        "robot.limits.max_torque",
        &ours.limits.max_torque,
        &theirs.limits.max_torque,
    );
    differ(
        &mut f,
        "robot.limits.max_rate",
        &ours.limits.max_rate,
        &theirs.limits.max_rate,
    );
    differ(
        &mut f,
        "robot.start_rates",
        &ours.start_rates,
        &theirs.start_rates,
    );
    if f.is_empty() && ours != theirs {
        // A field added to RobotParameters and not to this list: say so rather than
        // name nothing.
        f.push("robot (a field this check does not name)".into());
    }
    f
}

/// Refuses a walk whose model, controller or robot loop is not the firmware's.
pub fn check_configuration(settings: &WalkSettings) -> Result<(), ConfigurationMismatch> {
    let firmware = Configuration::firmware();
    let mut fields = Vec::new();
    if (settings.controller, settings.model) != (firmware.walking, firmware.model) {
        // Compare the file forms, which name every field; the simulation section is the
        // host's.
        let file = |p: &WalkingParameters, m: &BipedParameters| {
            toml::Value::try_from(Config::from_parts("", p, m, 1, &ControlClock::DEFAULT)).ok()
        };
        if let (Some(toml::Value::Table(ours)), Some(toml::Value::Table(theirs))) = (
            file(&settings.controller, &settings.model),
            file(&firmware.walking, &firmware.model),
        ) {
            for (section, values) in &ours {
                let (toml::Value::Table(values), Some(toml::Value::Table(other))) =
                    (values, theirs.get(section))
                else {
                    continue;
                };
                for (key, value) in values {
                    if other.get(key) != Some(value) {
                        fields.push(format!("{section}.{key}"));
                    }
                }
            }
        }
        if fields.is_empty() {
            // Differences the file form cannot show (its values round-trip, so only a
            // field the file does not carry): say so rather than name nothing.
            fields.push("a value the configuration file does not carry".into());
        }
    }
    match settings.interface {
        // The loop the host runs: its parameters as the walk's sensing makes them.
        Interface::Robot(robot) => fields.extend(robot_fields(
            &robot.perturbed(&settings.perturbation.sensing).parameters,
            &firmware.robot,
        )),
        Interface::Privileged => {
            fields.push("interface (privileged: the firmware runs the robot loop)".into())
        }
    }
    if fields.is_empty() {
        Ok(())
    } else {
        Err(ConfigurationMismatch { fields })
    }
}

/// Runs the walk with the firmware in the loop. QEMU is started here and is gone when this
/// returns, whichever way (the link is dropped on every path, Ctrl-C included once
/// [`link::install_interrupt_handler`] has run).
pub fn run(settings: &HilSettings) -> Result<HilRun, RunError> {
    check_configuration(&settings.walk)?;
    let link = HilLink::start(&settings.link)?;
    let mut exchange = Exchange {
        link,
        error: None,
        comparison: Comparison::default(),
    };
    let walk = walk::run_with(&settings.walk, |log| exchange.tick(log));
    if let Some(error) = exchange.error.take() {
        return Err(error.into());
    }
    let mut walk = walk?;
    exchange.comparison.replies_rejected = exchange.link.replies_rejected();
    exchange.comparison.ram = Some(exchange.link.ram_use(&settings.link.elf)?);
    exchange.link.shutdown()?;
    let comparison = exchange.comparison;
    walk.summary.hil = Some(summary_fields(&comparison, settings));
    Ok(HilRun { walk, comparison })
}

/// The day of `settings` through the robot loop ([`crate::runs::day::run_robot_loop`]) with
/// the firmware in the loop: each tick's command (when it changes) and sensor frame go to the
/// image in QEMU — one built with the feature `standing`, whose loop has the double-support
/// modes — and the motors get its torques; the host's loop beside it on the same commands and
/// frames, every reply compared bit for bit. The day walks the firmware's one gait (its
/// compiled-in configuration's; the speed schedule is the host's, whose gaits the image does
/// not carry).
pub fn run_day(
    model: &controller::biped::BipedModel,
    settings: &crate::runs::day::DaySettings,
    robot: &walk::RobotInterface,
    config: &HilConfig,
) -> Result<(crate::runs::day::DayRun, Comparison), RunError> {
    let link = HilLink::start(config)?;
    let mut exchange = Exchange {
        link,
        error: None,
        comparison: Comparison::default(),
    };
    let mut sent: Option<controller::robot::RobotCommand> = None;
    let day = crate::runs::day::run_robot_loop_with(model, settings, robot, |tick| {
        if sent != Some(tick.command) && exchange.error.is_none() {
            let command = match tick.command {
                controller::robot::RobotCommand::Walk => control_tick::protocol::Command::Walk,
                controller::robot::RobotCommand::Stand => control_tick::protocol::Command::Stand,
            };
            match exchange.link.command(command) {
                Ok((_, reply)) if reply.answers == Answer::Command => sent = Some(tick.command),
                Ok((_, reply)) => {
                    exchange.error = Some(HilError::CommandRefused {
                        answer: reply.answers,
                    });
                }
                Err(e) => exchange.error = Some(e),
            }
        }
        exchange.compare(tick.frame, tick.output)
    });
    if let Some(error) = exchange.error.take() {
        return Err(error.into());
    }
    let day = day?;
    exchange.comparison.replies_rejected = exchange.link.replies_rejected();
    exchange.comparison.ram = Some(exchange.link.ram_use(&config.elf)?);
    exchange.link.shutdown()?;
    Ok((day, exchange.comparison))
}

/// The link and what it has seen.
struct Exchange {
    link: HilLink,
    error: Option<HilError>,
    comparison: Comparison,
}

impl Exchange {
    /// Sends the tick's sensor frame, compares the reply with the host loop's output, and
    /// returns the firmware's motor torques (NaN after a link failure: the simulator then
    /// stops, naming a non-finite torque, and [`run`] reports the link's error instead).
    fn tick(&mut self, log: &mut TickLog) -> MotorTorques {
        let Some(host) = log.robot else {
            return [f64::NAN; controller::robot::MOTORS];
        };
        let torques = self.compare(&host.frame, &host.output);
        if let Some(robot) = &mut log.robot {
            // Where the firmware differs, the record takes the torques the motors got.
            robot.output.torques = torques;
        }
        torques
    }

    /// Sends `frame`, compares the reply with the host loop's `host` output, and returns the
    /// firmware's motor torques (NaN after a link failure: the simulator then stops, naming a
    /// non-finite torque, and the run reports the link's error instead).
    fn compare(&mut self, frame: &SensorFrame, host: &RobotOutput) -> MotorTorques {
        let failed = [f64::NAN; controller::robot::MOTORS];
        if self.error.is_some() {
            return failed;
        }
        let reply = match self.link.exchange(frame) {
            Ok((_, reply)) => reply,
            Err(e) => {
                self.error = Some(e);
                return failed;
            }
        };
        let c = &mut self.comparison;
        c.ticks += 1;
        c.frames_rejected = reply.rejected;
        if reply.answers == Answer::Frame {
            c.costs.push(reply.cost);
            c.tick_kinds.push((
                host.diagnostics.supervisor,
                host.diagnostics.touchdown.is_some(),
            ));
            if host.diagnostics.touchdown.is_some() {
                c.touchdown_costs.push(reply.cost);
            }
        }
        for (u_fw, u_host) in reply.output.torques.iter().zip(&host.torques) {
            c.max_torque_deviation = c.max_torque_deviation.max((u_fw - u_host).abs());
        }
        let expected = control_tick::tick_output(host);
        if reply.answers == Answer::Frame && reply.output.bits_eq(&expected) {
            c.bit_identical_ticks += 1;
        }
        reply.output.torques
    }
}

/// Instructions of one part of the tick over the walk.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct PartInstructions {
    /// Median over the ticks.
    pub median: u64,
    /// Largest.
    pub max: u64,
    /// The median at 480 MHz and one instruction per cycle, µs (an estimate).
    pub median_us_at_480mhz_estimate: f64,
    /// The largest, likewise, µs.
    pub max_us_at_480mhz_estimate: f64,
}

/// What `summary.json` records of the firmware against the host.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct HilSummary {
    /// The ELF run.
    pub elf: String,
    /// Where it ran.
    pub machine: &'static str,
    /// Ticks the firmware computed.
    pub ticks: usize,
    /// Ticks whose reply equals the host's bit for bit.
    pub bit_identical_ticks: usize,
    /// The largest |u_firmware − u_host|, N·m.
    pub max_torque_deviation_vs_host_nm: f64,
    /// Frames the firmware rejected.
    pub frames_rejected_by_firmware: u32,
    /// Replies the host rejected.
    pub replies_rejected_by_host: u32,
    /// Instructions per part of the tick, and for the whole tick (`tick`), by part name.
    pub instructions: std::collections::BTreeMap<String, PartInstructions>,
    /// Ticks on which the loop detected a touchdown.
    pub touchdown_ticks: usize,
    /// The same as `instructions`, over the touchdown ticks alone.
    pub touchdown_instructions: std::collections::BTreeMap<String, PartInstructions>,
    /// How the instructions were counted.
    pub instructions_note: &'static str,
    /// The firmware's RAM: its static and the deepest its stack went in the run (painted).
    pub ram: Option<link::RamUse>,
}

/// Each part's spread (and the whole tick's, as `tick`), by name, in instructions and µs.
fn by_part(
    spreads: Option<[Spread; TickCost::PART_COUNT + 1]>,
) -> std::collections::BTreeMap<String, PartInstructions> {
    let names = TickCost::PARTS.iter().copied().chain(["tick"]);
    names
        .zip(spreads.into_iter().flatten())
        .map(|(name, s)| {
            (
                name.to_owned(),
                PartInstructions {
                    median: s.median,
                    max: s.max,
                    median_us_at_480mhz_estimate: s.median as f64 / 480.0,
                    max_us_at_480mhz_estimate: s.max as f64 / 480.0,
                },
            )
        })
        .collect()
}

fn summary_fields(c: &Comparison, settings: &HilSettings) -> HilSummary {
    HilSummary {
        elf: settings.link.elf.display().to_string(),
        machine: "QEMU mps2-an500 (Cortex-M7), -icount shift=0",
        ticks: c.ticks,
        bit_identical_ticks: c.bit_identical_ticks,
        max_torque_deviation_vs_host_nm: c.max_torque_deviation,
        frames_rejected_by_firmware: c.frames_rejected,
        replies_rejected_by_host: c.replies_rejected,
        instructions: by_part(c.instructions()),
        touchdown_ticks: c.touchdown_costs.len(),
        touchdown_instructions: by_part(c.touchdown_instructions()),
        instructions_note: "SysTick counts x 40 under -icount shift=0 (resolution 40); µs at 480 MHz assume one instruction per cycle: an estimate",
        ram: c.ram,
    }
}

/// Where the documented build command puts the firmware ELF, relative to a checkout.
const ELF: &str = "firmware/target/thumbv7em-none-eabihf/release/firmware";
/// Where the image with the standing controller goes (`--target-dir target/standing`).
const STANDING_ELF: &str = "firmware/target/standing/thumbv7em-none-eabihf/release/firmware";

/// The ELF the documented build command produces: in the checkout that holds the current
/// directory (the nearest ancestor with `firmware/Cargo.toml`), else in the one this
/// program was built from.
#[must_use]
pub fn default_elf() -> PathBuf {
    checkout().join(ELF)
}

/// [`default_elf`]'s image built with the feature `standing` (its own target directory:
/// `(cd firmware && scripts/cargo build --release --features standing --target-dir
/// target/standing)`), for [`run_day`].
#[must_use]
pub fn default_standing_elf() -> PathBuf {
    checkout().join(STANDING_ELF)
}

/// The checkout that holds the current directory, else the one host-sim was built from.
fn checkout() -> PathBuf {
    std::env::current_dir()
        .ok()
        .and_then(|dir| {
            dir.ancestors()
                .find(|d| d.join("firmware/Cargo.toml").is_file())
                .map(Path::to_path_buf)
        })
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(".."))
}

/// What the per-part figures look like on the terminal: every tick's, and the touchdown
/// ticks'.
#[must_use]
pub fn cost_table(c: &Comparison) -> String {
    let Some(spreads) = c.instructions() else {
        return "no tick was computed by the firmware".into();
    };
    let mut out = String::from(
        "instructions per tick on the emulated Cortex-M7 (SysTick x 40, -icount shift=0; \
         µs at 480 MHz, one instruction per cycle, an estimate):\n",
    );
    let row = |out: &mut String, name: &str, s: &Spread| {
        out.push_str(&format!(
            "  {name:<12} median {:>7} ({:>6.1} µs)   max {:>7} ({:>6.1} µs)\n",
            s.median,
            s.median as f64 / 480.0,
            s.max,
            s.max as f64 / 480.0
        ));
    };
    let names = TickCost::PARTS.iter().copied().chain(["whole tick"]);
    for (name, s) in names.zip(&spreads) {
        row(&mut out, name, s);
    }
    if let Some(touchdowns) = c.touchdown_instructions() {
        out.push_str(&format!(
            "the {} touchdown ticks (the impact map and the new stance's first tick):\n",
            c.touchdown_costs.len()
        ));
        let names = TickCost::PARTS.iter().copied().chain(["whole tick"]);
        for (name, s) in names.zip(&touchdowns) {
            row(&mut out, name, s);
        }
    }
    out.push_str(&largest_ticks(c, 5));
    out
}

/// The `count` largest ticks: their instructions, their place in the run, and the host
/// loop's supervisor state after them (a touchdown marked).
fn largest_ticks(c: &Comparison, count: usize) -> String {
    let mut order: Vec<usize> = (0..c.costs.len()).collect();
    order.sort_by_key(|&i| std::cmp::Reverse(c.costs[i].total()));
    let instructions = |i: usize| c.costs[i].total() * u64::from(QEMU_INSTRUCTIONS_PER_COUNT);
    let mut out = format!(
        "the {} largest ticks:
",
        count.min(order.len())
    );
    for &i in order.iter().take(count) {
        let (state, touchdown) = c.tick_kinds.get(i).copied().unzip();
        out.push_str(&format!(
            "  {:>7} instructions, tick {i} of {}, then {}{}\n",
            instructions(i),
            c.costs.len(),
            state.map_or("?", |s| s.name()),
            if touchdown == Some(true) {
                ", a touchdown"
            } else {
                ""
            },
        ));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The main job is what the firmware runs: the comparison is of one loop.
    #[test]
    fn the_main_job_is_the_firmwares_configuration() {
        assert_eq!(check_configuration(&WalkSettings::main_job()), Ok(()));
    }

    #[test]
    fn another_controller_model_or_robot_loop_is_refused_by_field() {
        let mut settings = WalkSettings::main_job();
        settings.controller.barriers.gamma[1] += 1.0;
        settings.model.torso.mass *= 1.1;
        let e = check_configuration(&settings).unwrap_err();
        assert_eq!(e.fields, ["barriers.gamma_fl", "model.torso_mass"], "{e}");
        // The robot loop: its parameters, and those the walk's sensing gives it.
        let mut settings = WalkSettings::main_job();
        let Interface::Robot(robot) = &mut settings.interface else {
            panic!("the main job walks through the robot loop")
        };
        robot.parameters.supervisor.watchdog_time = 0.05;
        robot.parameters.limits.max_torque[2] = 50.0;
        settings.perturbation.sensing.encoder_counts = Some(1024);
        let e = check_configuration(&settings).unwrap_err();
        assert_eq!(
            e.fields,
            [
                "robot.sensors.counts_per_revolution",
                "robot.supervisor.watchdog_time",
                "robot.limits.max_torque"
            ],
            "{e}"
        );
        assert!(e.to_string().contains("RobotParameters::default()"), "{e}");
        // The control rate is the loop's.
        let mut settings = WalkSettings::main_job();
        settings.clock.rate = 500.0;
        settings.interface = Interface::Robot(walk::RobotInterface::default_at(&settings.clock));
        let e = check_configuration(&settings).unwrap_err();
        assert_eq!(e.fields, ["robot.rate"]);
        // The privileged interface is not what the firmware runs.
        let mut settings = WalkSettings::main_job();
        settings.interface = Interface::Privileged;
        assert!(check_configuration(&settings).is_err());
        // The rest of the simulation is the host's own.
        let mut settings = WalkSettings::main_job();
        settings.steps = 2;
        settings.clock.substeps += 5;
        assert_eq!(check_configuration(&settings), Ok(()));
    }

    #[test]
    fn the_firmwares_robot_parameters_are_the_main_jobs() {
        let Interface::Robot(robot) = WalkSettings::main_job().interface else {
            panic!("the main job walks through the robot loop")
        };
        assert_eq!(robot.parameters, Configuration::firmware().robot);
        assert!(robot_fields(&robot.parameters, &Configuration::firmware().robot).is_empty());
    }

    #[test]
    fn medians_and_maxima_are_in_instructions() {
        let tick = |model: u32| TickCost {
            counts: [model, 1, 1, 1, 1, 10, 0, 2],
        };
        let c = Comparison {
            costs: vec![tick(5), tick(7), tick(6)],
            touchdown_costs: vec![tick(9)],
            ..Comparison::default()
        };
        let s = c.instructions().unwrap();
        assert_eq!(
            s[0],
            Spread {
                median: 240,
                max: 280
            }
        );
        assert_eq!(
            s[5],
            Spread {
                median: 400,
                max: 400
            }
        );
        // Whole ticks: 21, 23 and 22 counts.
        assert_eq!(
            s[TickCost::PART_COUNT],
            Spread {
                median: 880,
                max: 920
            }
        );
        assert_eq!(c.touchdown_instructions().unwrap()[0].max, 360);
        assert!(Comparison::default().instructions().is_none());
        assert!(cost_table(&c).contains("the 1 touchdown ticks"));
    }
}
