//! The target-independent part of the AMBER2 firmware: the wire protocol both ends of the
//! serial link compile, the frame server, the per-tick controller interface that the
//! firmware runs on the MCU and the host replays bit for bit, the robot loop behind it with
//! the configuration the firmware compiles in, and the probe API that splits a tick's cost
//! into parts (and hands the parts' cost to the reply).
//!
//! Owns: the wire format ([`protocol`]), the reply policy ([`Server`]), [`TickController`]
//! (one call per control tick: a sensor frame, or none, in → motor torques, status,
//! diagnostics out), [`Probe`], the firmware's [`Configuration`] and the translation of the
//! robot loop's output into the reply's fields. Does not own: the UART or timers (the
//! firmware), the robot loop and its walking controller themselves (`controller::robot`), or
//! the parts a tick is split into ([`Part`], re-exported from `controller::walking` with
//! [`TickObserver`]: the one vocabulary the loop's observer, the probe and the reply's cost
//! share).
//!
//! The crate is `no_std`, allocation-free and target-independent so that the very same code
//! runs on the Cortex-M7 and on the host, which is how the HIL test can demand bit-identical
//! torques.
#![cfg_attr(not(test), no_std)]
#![deny(missing_docs)]
#![cfg_attr(
    not(test),
    deny(clippy::unwrap_used, clippy::expect_used, clippy::panic)
)]

pub mod protocol;
mod robot;
pub mod sequence;
mod server;
pub mod text;

pub use controller::robot::{CommandError, RobotCommand, RobotLoop, SensorFrame, SupervisorState};
pub use controller::walking::{Part, SolvedClfs, TickObserver};
/// The standing controller, the loop's double-support modes and the types their set-up
/// takes, with the feature `standing` (an image that carries out the stand and walk
/// commands; not the shipped one, whose flash has no room for them).
#[cfg(feature = "standing")]
pub use controller::{
    SetupError,
    biped::{BipedModel, BipedState},
    robot::ModeParameters,
    standing,
};
pub use protocol::{
    Answer, Command, ControlStatus, Diagnostics, LoopDiagnostics, LoopStatus, QpStatus, Reply,
    TickCost, TickOutput,
};
pub use robot::{
    Configuration, control_status, diagnostics, frame_check, loop_status, tick_output,
};
pub use server::Server;

/// A controller the firmware calls once per control tick.
///
/// `tick` must not panic, allocate or block, and must return in bounded time whatever the
/// frame holds (NaN included): a bad frame is a status, not an error path.
pub trait TickController {
    /// Computes this tick's motor torques from the sensor frame that arrived (`None`: none
    /// did, or the one that did was rejected), telling `probe` which [`Part`] of the work it
    /// is in as it goes ([`TickObserver::enter`]).
    fn tick<P: Probe>(&mut self, frame: Option<&SensorFrame>, probe: &mut P) -> TickOutput;

    /// Back to waiting for the first frame of a walk (the reset command).
    fn reset(&mut self);

    /// Walk or stand from the next tick on (the stand and walk commands); refused by a loop
    /// that cannot (no standing controller). A controller without modes walks only.
    fn command(&mut self, command: RobotCommand) -> Result<(), CommandError> {
        match command {
            RobotCommand::Walk => Ok(()),
            RobotCommand::Stand => Err(CommandError::NoStandingController),
        }
    }
}

/// Where a frame's cost is counted. The controller reports its progress through a tick as a
/// [`TickObserver`]: [`TickObserver::enter`] says "from now until the next `enter`, the work
/// belongs to this [`Part`]"; the [`Server`] says when the work is the frame codec's again.
/// The firmware's probe timestamps both, the host's ([`NoProbe`]) compiles to nothing.
pub trait Probe: TickObserver {
    /// The work from here on is the frame codec's, outside the controller: the reply's
    /// encoding (a probe that starts before the frame's last byte counts its decoding
    /// there too).
    fn enter_framing(&mut self);

    /// What the controller's parts have cost so far, for the reply ([`TickCost::NONE`] for
    /// a probe that does not measure).
    fn cost(&self) -> TickCost {
        TickCost::NONE
    }
}

/// A probe that records nothing.
#[derive(Clone, Copy, Debug, Default)]
pub struct NoProbe;

impl TickObserver for NoProbe {
    #[inline(always)]
    fn enter(&mut self, _part: Part) {}
}

impl Probe for NoProbe {
    #[inline(always)]
    fn enter_framing(&mut self) {}
}
