//! The host-in-the-loop walk: the walk of [`super::walk`] with the torques computed by the
//! firmware on the emulated Cortex-M7. The host integrates the plant with the project's one
//! simulator ([`plant::HybridSimulator`]); every control tick it sends the measured state
//! to the firmware in QEMU as a frame ([`link::HilLink`]) and applies the torques of the
//! reply. Beside it the host runs its own `WalkingController` on the same states, so each
//! tick is compared with the host bit for bit, and each reply's per-part instruction counts
//! (`control_tick::protocol::TickCost`, SysTick under `-icount shift=0`) are collected.
//!
//! Owns the exchange per tick, the comparison with the host, the cost statistics and the
//! extra fields of `summary.json`. The summary, the CSV and the figures are the walk's own
//! ([`super::walk::run_with`]): one copy. Does not own QEMU's process ([`link`]) or the
//! wire format (`control_tick::protocol`).
//!
//! # The firmware's configuration
//!
//! The image runs the configuration compiled into it (`control_tick::Walking::firmware`:
//! `WalkingParameters::default()` on `BipedParameters::default()`). A configuration that
//! differs from it in the controller or the model would compare two different controllers,
//! so it is refused before QEMU starts, naming the fields; the simulation's own settings
//! (steps, control rate, sub-steps) are the host's and may differ.

use std::fmt;
use std::path::{Path, PathBuf};

use control_tick::protocol::{ControlStatus, Reply, State, TickCost};
use controller::biped::{BipedParameters, JOINTS, Torques};
use controller::walking::WalkingParameters;
use serde::Serialize;

use plant::ControlClock;

use crate::config::Config;
use crate::error::RunError;
use crate::runs::walk::{self, TickLog, WalkRun, WalkSettings};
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
    /// The fields, as the configuration file names them.
    pub fields: Vec<String>,
}

impl fmt::Display for ConfigurationMismatch {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "the firmware runs its compiled-in configuration (WalkingParameters::default() on \
             BipedParameters::default()); this one differs in {}. Walk it with `host-sim walk`, \
             or make it the default and rebuild the firmware",
            self.fields.join(", ")
        )
    }
}

impl std::error::Error for ConfigurationMismatch {}

/// The firmware against the host over a whole walk.
#[derive(Clone, Debug, Default)]
pub struct Comparison {
    /// Ticks exchanged with the firmware.
    pub ticks: usize,
    /// Ticks whose reply (torques, status, wrench, barrier margins, relaxations, iterations,
    /// QP status) equals, bit for bit, what the host's controller computed for the same state.
    pub bit_identical_ticks: usize,
    /// The largest |u_firmware − u_host| over every joint and tick, N·m.
    pub max_torque_deviation: f64,
    /// Frames the firmware rejected (its own count, from the last reply).
    pub frames_rejected: u32,
    /// Reply frames the host rejected.
    pub replies_rejected: u32,
    /// The cost of every tick the firmware computed, in reply order.
    pub costs: Vec<TickCost>,
}

/// Median and maximum of one quantity over the walk.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Spread {
    /// The middle value (the upper one of an even count).
    pub median: u64,
    /// The largest.
    pub max: u64,
}

impl Comparison {
    /// Instructions per part (in [`TickCost::PARTS`] order) and for the whole tick (the last
    /// entry): SysTick counts × [`QEMU_INSTRUCTIONS_PER_COUNT`]. `None` without ticks.
    #[must_use]
    pub fn instructions(&self) -> Option<[Spread; TickCost::PART_COUNT + 1]> {
        let per_tick = |f: &dyn Fn(&TickCost) -> u64| -> Option<Spread> {
            let mut v: Vec<u64> = self.costs.iter().map(f).collect();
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
}

/// A finished host-in-the-loop walk.
pub struct HilRun {
    /// The walk as the plant experienced it (the firmware's torques applied), with the
    /// comparison's fields in its summary.
    pub walk: WalkRun,
    /// The firmware against the host.
    pub comparison: Comparison,
}

/// Refuses a configuration whose controller or model is not the firmware's.
pub fn check_configuration(settings: &WalkSettings) -> Result<(), ConfigurationMismatch> {
    let firmware = (WalkingParameters::default(), BipedParameters::default());
    if (settings.controller, settings.model) == firmware {
        return Ok(());
    }
    // Compare the file forms, which name every field; the simulation section is the host's.
    let file = |p: &WalkingParameters, m: &BipedParameters| {
        toml::Value::try_from(Config::from_parts("", p, m, 1, &ControlClock::DEFAULT)).ok()
    };
    let mut fields = Vec::new();
    if let (Some(toml::Value::Table(ours)), Some(toml::Value::Table(theirs))) = (
        file(&settings.controller, &settings.model),
        file(&firmware.0, &firmware.1),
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
        // Differences the file form cannot show (its values round-trip, so only a field the
        // file does not carry): say so rather than name nothing.
        fields.push("a value the configuration file does not carry".into());
    }
    Err(ConfigurationMismatch { fields })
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
    let walk = walk::run_privileged_with(&settings.walk, |log| exchange.tick(log));
    if let Some(error) = exchange.error.take() {
        return Err(error.into());
    }
    let mut walk = walk?;
    exchange.comparison.replies_rejected = exchange.link.replies_rejected();
    exchange.link.shutdown()?;
    let comparison = exchange.comparison;
    walk.summary.hil = Some(summary_fields(&comparison, settings));
    Ok(HilRun { walk, comparison })
}

/// The link and what it has seen.
struct Exchange {
    link: HilLink,
    error: Option<HilError>,
    comparison: Comparison,
}

impl Exchange {
    /// Sends the tick's state, compares the reply with the host's record, and returns the
    /// firmware's torques (NaN after a link failure: the simulator then stops, naming a
    /// non-finite torque, and [`run`] reports the link's error instead).
    fn tick(&mut self, log: &mut TickLog) -> Torques {
        if self.error.is_some() {
            return Torques::from_element(f64::NAN);
        }
        let state = State {
            time: log.t,
            q: log.state.q.into(),
            qd: log.state.qd.into(),
            step: log.context.step,
            q_plus: log.context.start_configuration.into(),
        };
        let reply = match self.link.exchange(&state) {
            Ok((_, reply)) => reply,
            Err(e) => {
                self.error = Some(e);
                return Torques::from_element(f64::NAN);
            }
        };
        let c = &mut self.comparison;
        c.ticks += 1;
        c.frames_rejected = reply.rejected;
        if reply.status != ControlStatus::Rejected {
            c.costs.push(reply.cost);
        }
        let Some(host) = &log.report else {
            return Torques::from_element(f64::NAN);
        };
        for (u_fw, u_host) in reply.torques.iter().zip(host.torques.iter()) {
            c.max_torque_deviation = c.max_torque_deviation.max((u_fw - u_host).abs());
        }
        if bits(&reply) == host_bits(log) {
            c.bit_identical_ticks += 1;
        } else {
            amend(log, &reply);
        }
        Torques::from(reply.torques)
    }
}

/// Everything a reply carries from the controller, as bits.
fn bits(reply: &Reply) -> Vec<u64> {
    let d = &reply.diagnostics;
    let mut v: Vec<u64> = reply.torques.iter().map(|x| x.to_bits()).collect();
    for x in d.wrench.iter().chain(&d.barriers).chain(&d.clf_relaxations) {
        v.push(x.to_bits());
    }
    v.extend([
        u64::from(d.qp_iterations),
        d.qp_status as u64,
        reply.status as u64,
    ]);
    v
}

/// The same of the host's tick, built by the very functions the firmware builds its reply
/// with (`control_tick::diagnostics`, `control_tick::control_status`).
fn host_bits(log: &TickLog) -> Vec<u64> {
    let Some(report) = &log.report else {
        return Vec::new();
    };
    bits(&Reply {
        echo: 0,
        torques: report.torques.into(),
        status: control_tick::control_status(&report.status),
        diagnostics: control_tick::diagnostics(report),
        rejected: 0,
        last_rejection: None,
        cost: TickCost::NONE,
    })
}

/// A tick where the firmware differs from the host: the record takes the firmware's values
/// wherever the reply carries them, so the summary describes the walk that happened.
fn amend(log: &mut TickLog, reply: &Reply) {
    let Some(r) = &mut log.report else {
        return;
    };
    r.torques = Torques::from(reply.torques);
    let d = &reply.diagnostics;
    let computed = matches!(
        reply.status,
        ControlStatus::Solved | ControlStatus::Fallback
    );
    r.wrench = computed.then_some(d.wrench);
    r.relaxations = computed.then_some(d.clf_relaxations);
    for (reading, &margin) in r.barriers.iter_mut().zip(&d.barriers) {
        reading.margin = margin;
    }
    r.qp_iterations = d.qp_iterations;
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
    /// How the instructions were counted.
    pub instructions_note: &'static str,
}

fn summary_fields(c: &Comparison, settings: &HilSettings) -> HilSummary {
    let mut instructions = std::collections::BTreeMap::new();
    if let Some(spreads) = c.instructions() {
        let names = TickCost::PARTS.iter().copied().chain(["tick"]);
        for (name, s) in names.zip(spreads) {
            instructions.insert(
                name.to_owned(),
                PartInstructions {
                    median: s.median,
                    max: s.max,
                    median_us_at_480mhz_estimate: s.median as f64 / 480.0,
                    max_us_at_480mhz_estimate: s.max as f64 / 480.0,
                },
            );
        }
    }
    HilSummary {
        elf: settings.link.elf.display().to_string(),
        machine: "QEMU mps2-an500 (Cortex-M7), -icount shift=0",
        ticks: c.ticks,
        bit_identical_ticks: c.bit_identical_ticks,
        max_torque_deviation_vs_host_nm: c.max_torque_deviation,
        frames_rejected_by_firmware: c.frames_rejected,
        replies_rejected_by_host: c.replies_rejected,
        instructions,
        instructions_note: "SysTick counts x 40 under -icount shift=0 (resolution 40); µs at 480 MHz assume one instruction per cycle: an estimate",
    }
}

/// Where the documented build command puts the firmware ELF, relative to a checkout.
const ELF: &str = "firmware/target/thumbv7em-none-eabihf/release/firmware";

/// The ELF the documented build command produces: in the checkout that holds the current
/// directory (the nearest ancestor with `firmware/Cargo.toml`), else in the one this
/// program was built from.
#[must_use]
pub fn default_elf() -> PathBuf {
    let checkout = std::env::current_dir().ok().and_then(|dir| {
        dir.ancestors()
            .find(|d| d.join("firmware/Cargo.toml").is_file())
            .map(Path::to_path_buf)
    });
    checkout
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(".."))
        .join(ELF)
}

/// What the per-part figures look like on the terminal.
#[must_use]
pub fn cost_table(c: &Comparison) -> String {
    let Some(spreads) = c.instructions() else {
        return "no tick was computed by the firmware".into();
    };
    let mut out = String::from(
        "instructions per tick on the emulated Cortex-M7 (SysTick x 40, -icount shift=0; \
         µs at 480 MHz, one instruction per cycle, an estimate):\n",
    );
    let names = TickCost::PARTS.iter().copied().chain(["whole tick"]);
    for (name, s) in names.zip(spreads) {
        out.push_str(&format!(
            "  {name:<12} median {:>7} ({:>6.1} µs)   max {:>7} ({:>6.1} µs)\n",
            s.median,
            s.median as f64 / 480.0,
            s.max,
            s.max as f64 / 480.0
        ));
    }
    out
}

const _: () = assert!(JOINTS == control_tick::protocol::JOINTS);

#[cfg(test)]
mod tests {
    use super::*;

    /// The main job is what the firmware runs: the comparison is of one controller.
    #[test]
    fn the_main_job_is_the_firmwares_configuration() {
        assert_eq!(check_configuration(&WalkSettings::main_job()), Ok(()));
    }

    #[test]
    fn another_controller_or_model_is_refused_by_field() {
        let mut settings = WalkSettings::main_job();
        settings.controller.barriers.gamma[1] += 1.0;
        settings.model.torso.mass *= 1.1;
        let e = check_configuration(&settings).unwrap_err();
        assert_eq!(e.fields, ["barriers.gamma_fl", "model.torso_mass"], "{e}");
        // The simulation is the host's own.
        let mut settings = WalkSettings::main_job();
        settings.steps = 2;
        settings.clock.substeps += 5;
        assert_eq!(check_configuration(&settings), Ok(()));
    }

    #[test]
    fn medians_and_maxima_are_in_instructions() {
        let tick = |model: u32| TickCost {
            counts: [model, 1, 1, 1, 1, 10, 0],
        };
        let c = Comparison {
            costs: vec![tick(5), tick(7), tick(6)],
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
        // Whole ticks: 19, 21 and 20 counts.
        assert_eq!(
            s[7],
            Spread {
                median: 800,
                max: 840
            }
        );
        assert!(Comparison::default().instructions().is_none());
    }
}
