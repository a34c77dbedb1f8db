//! The target-independent part of the AMBER2 firmware: the wire protocol both ends of the
//! serial link compile, the frame server, the per-tick controller interface that the
//! firmware runs on the MCU and the host replays bit for bit, the walking controller behind
//! it, and the probe API that splits a tick's cost into parts (and hands the parts' cost to
//! the reply).
//!
//! Owns: the wire format ([`protocol`]), the reply policy ([`Server`]), [`TickController`]
//! (one call per control tick: measured state in → torques, status, diagnostics out),
//! [`Probe`], and [`Walking`], the walking controller behind that interface. Does not own:
//! the UART or timers (the firmware), the walking controller itself, or the parts a tick is
//! split into ([`Part`], re-exported from `controller::walking` with [`TickObserver`]: the
//! one vocabulary the controller's observer, the probe and the reply's cost share).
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
pub mod sequence;
mod server;
pub mod text;
mod walking;

pub use controller::walking::{Part, TickObserver};
pub use protocol::{ControlStatus, Diagnostics, JOINTS, QpStatus, State, TickCost};
pub use server::Server;
pub use walking::{Walking, control_status, diagnostics};

/// What one tick produces.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TickOutput {
    /// Joint torques (θ_sa … θ_nsa), N·m.
    pub torques: [f64; JOINTS],
    /// What the controller made of the tick.
    pub status: ControlStatus,
    /// The tick's diagnostics, as the reply carries them.
    pub diagnostics: Diagnostics,
}

/// A controller the firmware calls once per control tick.
///
/// `tick` must not panic, allocate or block, and must return in bounded time whatever the
/// state holds (NaN included): a bad state is a [`ControlStatus`], not an error path.
pub trait TickController {
    /// Computes this tick's torques from the measured `state`, telling `probe` which
    /// [`Part`] of the work it is in as it goes ([`TickObserver::enter`]).
    fn tick<P: Probe>(&mut self, state: &State, probe: &mut P) -> TickOutput;
}

/// Where a frame's cost is counted. The controller reports its progress through a tick as a
/// [`TickObserver`]: [`TickObserver::enter`] says "from now until the next `enter`, the work
/// belongs to this [`Part`]"; the [`Server`] says when the work is the frame codec's again.
/// The firmware's probe timestamps both, the host's ([`NoProbe`]) compiles to nothing.
pub trait Probe: TickObserver {
    /// The work from here on is the frame codec's, outside the controller: the reply's
    /// encoding (a probe that starts before the state's last byte counts its decoding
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
