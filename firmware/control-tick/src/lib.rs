//! The target-independent part of the AMBER2 firmware: the wire protocol both ends of the
//! serial link compile, the frame server, the per-tick controller interface that the
//! firmware runs on the MCU and the host replays bit for bit, the walking controller behind
//! it, and the probe API that splits a tick's cost into parts (and hands the parts' cost to
//! the reply).
//!
//! Owns: the wire format ([`protocol`]), the reply policy ([`Server`]), [`TickController`]
//! (one call per control tick: measured state in → torques, status, diagnostics out),
//! [`Probe`] and [`Part`], and [`Walking`], the walking controller behind that interface.
//! Does not own: the UART or timers (the firmware), or the walking controller itself
//! (`controller::walking`).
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

pub use protocol::{ControlStatus, Diagnostics, QpStatus, State, TickCost};
pub use server::Server;
pub use walking::{Walking, control_status, diagnostics};

/// What one tick produces.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TickOutput {
    /// Joint torques (θ_sa … θ_nsa), N·m.
    pub torques: [f64; 6],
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
    /// [`Part`] of the work it is in as it goes.
    fn tick<P: Probe>(&mut self, state: &State, probe: &mut P) -> TickOutput;
}

/// The parts a tick's cost is split into (thesis (4.37)'s pipeline).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u8)]
pub enum Part {
    /// D(q), H(q, q̇), kinematics, their factorisations.
    Model = 0,
    /// Outputs y and their Lie derivatives.
    Outputs = 1,
    /// The CLF rows.
    Clfs = 2,
    /// The CBF rows.
    Cbfs = 3,
    /// Cost, contact equalities, torque, ZMP and friction rows.
    QpAssembly = 4,
    /// The QP solve.
    QpSolve = 5,
    /// Whatever follows the solve: fallback, diagnostics.
    Finish = 6,
    /// Outside the controller: decoding the state frame and encoding the reply.
    Framing = 7,
}

impl Part {
    /// Number of parts.
    pub const COUNT: usize = 8;
    /// Every part, in discriminant order.
    pub const ALL: [Part; Part::COUNT] = [
        Part::Model,
        Part::Outputs,
        Part::Clfs,
        Part::Cbfs,
        Part::QpAssembly,
        Part::QpSolve,
        Part::Finish,
        Part::Framing,
    ];

    /// A short name for reports (for the controller's parts, the wire's name of the part:
    /// [`TickCost::PARTS`], as a test checks).
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Part::Model => "model",
            Part::Outputs => "outputs",
            Part::Clfs => "clfs",
            Part::Cbfs => "cbfs",
            Part::QpAssembly => "qp_assembly",
            Part::QpSolve => "qp_solve",
            Part::Finish => "finish",
            Part::Framing => "framing",
        }
    }
}

/// Where a controller reports its progress through a tick. `enter(part)` means "from now
/// until the next `enter`, the work belongs to `part`"; the firmware's probe timestamps it,
/// the host's ([`NoProbe`]) compiles to nothing.
pub trait Probe {
    /// The work from here on belongs to `part`.
    fn enter(&mut self, part: Part);

    /// What the controller's parts have cost so far, for the reply ([`TickCost::NONE`] for
    /// a probe that does not measure).
    fn cost(&self) -> TickCost {
        TickCost::NONE
    }
}

/// A probe that records nothing.
#[derive(Clone, Copy, Debug, Default)]
pub struct NoProbe;

impl Probe for NoProbe {
    #[inline(always)]
    fn enter(&mut self, _part: Part) {}
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The reply's cost carries the controller's parts in `Part` order, under the same names.
    #[test]
    fn the_controllers_parts_are_the_wires_parts() {
        for (i, name) in TickCost::PARTS.iter().enumerate() {
            assert_eq!(Part::ALL[i] as usize, i);
            assert_eq!(Part::ALL[i].name(), *name);
        }
        assert_eq!(Part::ALL[TickCost::PART_COUNT], Part::Framing);
        assert_eq!(Part::COUNT, TickCost::PART_COUNT + 1);
    }
}
