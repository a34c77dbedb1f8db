//! What each frame carries: the [`Payload`] trait, the host's [`State`], the MCU's [`Reply`]
//! and its parts ([`ControlStatus`], [`QpStatus`], [`Diagnostics`], [`TickCost`]), each with
//! its wire codes and its field order.
//!
//! Owns: every payload's fields, their order on the wire, their lengths and the codes of its
//! enumerated fields. Does not own: the bytes' encoding (`bytes`), the header, CRC and COBS
//! around a payload (`frame`), or the reasons a frame is rejected ([`Rejection`], `frame`).

use controller::walking::Part;

use super::bytes::{Reader, Writer};
use super::frame::Rejection;
use super::{COORDINATES, JOINTS};

/// A frame's payload: its kind byte, its exact length, and how it is written and read.
///
/// `write` must write exactly `LEN` bytes and `read` must consume exactly `LEN` (the codec's
/// tests check both for every payload).
pub trait Payload: Sized {
    /// The kind byte that opens a frame of this payload.
    const KIND: u8;
    /// The payload's exact length in bytes.
    const LEN: usize;
    /// Appends the payload's fields in wire order.
    fn write(&self, w: &mut Writer<'_>);
    /// Reads the payload's fields in wire order; `None` if an enumerated field holds an
    /// unknown code.
    fn read(r: &mut Reader<'_>) -> Option<Self>;
}

/// Host → MCU: the measured state of one control tick.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct State {
    /// Plant time, s.
    pub time: f64,
    /// q, in the coordinate order of [`COORDINATES`].
    pub q: [f64; COORDINATES],
    /// q̇, same order.
    pub qd: [f64; COORDINATES],
    /// Index of the current step (0 for the first).
    pub step: u32,
    /// q⁺: the configuration latched at the start of the current step.
    pub q_plus: [f64; COORDINATES],
}

impl State {
    /// A state with every field zero.
    #[must_use]
    pub const fn zeroed() -> Self {
        Self {
            time: 0.0,
            q: [0.0; COORDINATES],
            qd: [0.0; COORDINATES],
            step: 0,
            q_plus: [0.0; COORDINATES],
        }
    }
}

impl Payload for State {
    const KIND: u8 = 0x53;
    const LEN: usize = 8 + 3 * 8 * COORDINATES + 4;

    fn write(&self, w: &mut Writer<'_>) {
        w.f64(self.time);
        w.f64s(&self.q);
        w.f64s(&self.qd);
        w.u32(self.step);
        w.f64s(&self.q_plus);
    }

    fn read(r: &mut Reader<'_>) -> Option<Self> {
        Some(Self {
            time: r.f64(),
            q: r.f64s(),
            qd: r.f64s(),
            step: r.u32(),
            q_plus: r.f64s(),
        })
    }
}

/// What the controller made of a tick, as the reply reports it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u8)]
#[non_exhaustive]
pub enum ControlStatus {
    /// Torques from a solved QP.
    Solved = 0,
    /// The QP did not solve; the torques are the controller's documented fallback.
    Fallback = 1,
    /// The state was not finite; the torques are the controller's documented safe value.
    InvalidState = 2,
    /// This reply answers a rejected frame: nothing was computed, and the torques and
    /// diagnostics are those of the last accepted frame (the command still in force).
    Rejected = 3,
    /// The controller could compute no torques (neither its QP nor its fallback solved);
    /// the torques are its last ones, held.
    Held = 4,
    /// The state was outside the model's domain (swing sole in the ground, a knee past its
    /// range) or its step latch was not this step's; the torques are the last ones, held.
    OutsideDomain = 5,
    /// The QP asked the ground for a wrench it cannot give (too little normal force, past
    /// the friction cone, the centre of pressure off the sole); the last torques, held.
    UngroundedWrench = 6,
}

impl ControlStatus {
    /// The status for a wire code, if it is one.
    #[must_use]
    pub const fn from_code(code: u8) -> Option<Self> {
        match code {
            0 => Some(Self::Solved),
            1 => Some(Self::Fallback),
            2 => Some(Self::InvalidState),
            3 => Some(Self::Rejected),
            4 => Some(Self::Held),
            5 => Some(Self::OutsideDomain),
            6 => Some(Self::UngroundedWrench),
            _ => None,
        }
    }
}

/// The QP's outcome as a wire code: qp-lite's [`Status`](qp_lite::Status) without its facts.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u8)]
#[non_exhaustive]
pub enum QpStatus {
    /// Solved.
    Solved = 0,
    /// Infeasible.
    Infeasible = 1,
    /// The iteration cap was reached.
    MaxIterations = 2,
    /// Not strictly convex on the equalities' null space.
    NotStrictlyConvex = 3,
    /// Round-off broke an invariant.
    NumericalError = 4,
    /// NaN/Inf or asymmetric data.
    InvalidInput = 5,
    /// No QP was solved this tick.
    NotRun = 255,
}

impl QpStatus {
    /// The status for a wire code, if it is one.
    #[must_use]
    pub const fn from_code(code: u8) -> Option<Self> {
        match code {
            0 => Some(Self::Solved),
            1 => Some(Self::Infeasible),
            2 => Some(Self::MaxIterations),
            3 => Some(Self::NotStrictlyConvex),
            4 => Some(Self::NumericalError),
            5 => Some(Self::InvalidInput),
            255 => Some(Self::NotRun),
            _ => None,
        }
    }
}

impl From<qp_lite::Status> for QpStatus {
    fn from(status: qp_lite::Status) -> Self {
        match status {
            qp_lite::Status::Solved => Self::Solved,
            qp_lite::Status::Infeasible(_) => Self::Infeasible,
            qp_lite::Status::MaxIterations => Self::MaxIterations,
            qp_lite::Status::NotStrictlyConvex { .. } => Self::NotStrictlyConvex,
            qp_lite::Status::NumericalError(_) => Self::NumericalError,
            // InvalidInput and any status qp-lite adds later.
            _ => Self::InvalidInput,
        }
    }
}

/// The tick's diagnostics. This struct, its `write` and its `read` are the one place its
/// fields are defined: add a field in all three and [`Diagnostics::LEN`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Diagnostics {
    /// Contact wrench on the stance foot (F^fx, F^fz, F^my), N and N·m.
    pub wrench: [f64; 3],
    /// The five barriers' margins h − k (CBF1 … CBF5; negative: outside the safe set).
    pub barriers: [f64; 5],
    /// The three CLF relaxations δ.
    pub clf_relaxations: [f64; 3],
    /// Active-set changes of the QP solve.
    pub qp_iterations: u32,
    /// The QP's outcome.
    pub qp_status: QpStatus,
}

impl Diagnostics {
    /// Length of the diagnostics on the wire.
    pub const LEN: usize = 8 * (3 + 5 + 3) + 4 + 1;

    /// Zero values, QP not run.
    #[must_use]
    pub const fn empty() -> Self {
        Self {
            wrench: [0.0; 3],
            barriers: [0.0; 5],
            clf_relaxations: [0.0; 3],
            qp_iterations: 0,
            qp_status: QpStatus::NotRun,
        }
    }

    fn write(&self, w: &mut Writer<'_>) {
        w.f64s(&self.wrench);
        w.f64s(&self.barriers);
        w.f64s(&self.clf_relaxations);
        w.u32(self.qp_iterations);
        w.u8(self.qp_status as u8);
    }

    fn read(r: &mut Reader<'_>) -> Option<Self> {
        Some(Self {
            wrench: r.f64s(),
            barriers: r.f64s(),
            clf_relaxations: r.f64s(),
            qp_iterations: r.u32(),
            qp_status: QpStatus::from_code(r.u8())?,
        })
    }
}

/// What the tick a reply answers cost on the MCU, part by part, as the firmware's SysTick
/// probe counted it. This struct, its `write` and its `read` are the one place its layout is
/// defined.
///
/// Counts are SysTick counts of the core clock: cycles on silicon; under QEMU's
/// `-icount shift=0` on mps2-an500, where SysTick counts at 25 MHz of virtual time and each
/// instruction takes 1 ns, one count is 40 instructions. All zero when the image does not
/// measure, and in the reply to a rejected frame (no tick ran).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TickCost {
    /// Counts per [`Part`], indexed by `part as usize` (the order of [`Part::ALL`]).
    pub counts: [u32; Part::COUNT],
}

impl TickCost {
    /// Number of parts: [`Part::COUNT`].
    pub const PART_COUNT: usize = Part::COUNT;
    /// The parts' names in wire order, [`Part::name`] of each of [`Part::ALL`] (for reports
    /// that index by position).
    pub const PARTS: [&'static str; Part::COUNT] = {
        let mut names = [""; Part::COUNT];
        let mut i = 0;
        while i < Part::COUNT {
            names[i] = Part::ALL[i].name();
            i += 1;
        }
        names
    };
    /// Length on the wire.
    pub const LEN: usize = 4 * Part::COUNT;
    /// Nothing measured.
    pub const NONE: Self = Self {
        counts: [0; Part::COUNT],
    };

    /// The whole tick: every part's counts, summed.
    #[must_use]
    pub fn total(&self) -> u64 {
        self.counts.iter().map(|&c| u64::from(c)).sum()
    }

    fn write(&self, w: &mut Writer<'_>) {
        for &c in &self.counts {
            w.u32(c);
        }
    }

    fn read(r: &mut Reader<'_>) -> Self {
        Self {
            counts: core::array::from_fn(|_| r.u32()),
        }
    }
}

/// MCU → host: the answer to one received frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Reply {
    /// Sequence number of the state frame these torques answer (for a rejected frame: of
    /// the last accepted one; 0 before any).
    pub echo: u32,
    /// Joint torques (θ_sa … θ_nsa order), N·m.
    pub torques: [f64; JOINTS],
    /// What the controller made of the tick, or [`ControlStatus::Rejected`].
    pub status: ControlStatus,
    /// The tick's diagnostics.
    pub diagnostics: Diagnostics,
    /// Frames the MCU has rejected since it started.
    pub rejected: u32,
    /// Why the most recent rejected frame was rejected (`None` if none was).
    pub last_rejection: Option<Rejection>,
    /// What computing these torques cost on the MCU ([`TickCost::NONE`] for a rejected
    /// frame, or an image that does not measure).
    pub cost: TickCost,
}

impl Payload for Reply {
    const KIND: u8 = 0x52;
    const LEN: usize = 4 + 8 * JOINTS + 1 + Diagnostics::LEN + 4 + 1 + TickCost::LEN;

    fn write(&self, w: &mut Writer<'_>) {
        w.u32(self.echo);
        w.f64s(&self.torques);
        w.u8(self.status as u8);
        self.diagnostics.write(w);
        w.u32(self.rejected);
        w.u8(self.last_rejection.map_or(0, |r| r as u8));
        self.cost.write(w);
    }

    fn read(r: &mut Reader<'_>) -> Option<Self> {
        let echo = r.u32();
        let torques = r.f64s();
        let status = ControlStatus::from_code(r.u8())?;
        let diagnostics = Diagnostics::read(r)?;
        let rejected = r.u32();
        let last_rejection = match r.u8() {
            0 => None,
            code => Some(Rejection::from_code(code)?),
        };
        let cost = TickCost::read(r);
        Some(Self {
            echo,
            torques,
            status,
            diagnostics,
            rejected,
            last_rejection,
            cost,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::super::samples::{payload_bytes, reply, state};
    use super::*;

    #[test]
    fn payloads_write_and_read_exactly_their_length() {
        assert_eq!(payload_bytes(&state(3)).len(), State::LEN);
        assert_eq!(payload_bytes(&reply()).len(), Reply::LEN);
        let mut buf = [0u8; 256];
        let mut w = Writer::new(&mut buf);
        Diagnostics::empty().write(&mut w);
        assert_eq!(w.len(), Diagnostics::LEN);
        let bytes = payload_bytes(&reply());
        let mut r = Reader::new(&bytes);
        assert_eq!(Reply::read(&mut r), Some(reply()));
        assert_eq!(r.position(), Reply::LEN);
    }

    #[test]
    fn every_control_status_has_its_own_code() {
        let all = [
            ControlStatus::Solved,
            ControlStatus::Fallback,
            ControlStatus::InvalidState,
            ControlStatus::Rejected,
            ControlStatus::Held,
            ControlStatus::OutsideDomain,
            ControlStatus::UngroundedWrench,
        ];
        for (code, status) in all.into_iter().enumerate() {
            assert_eq!(status as usize, code);
            assert_eq!(ControlStatus::from_code(code as u8), Some(status));
        }
        assert_eq!(ControlStatus::from_code(all.len() as u8), None);
    }
}
