//! The framed binary protocol between the plant (host) and the controller (MCU): the byte
//! layout of every frame, its CRC and its framing, in one place both sides compile.
//!
//! Owns: the wire format (header, payloads, CRC-32, COBS), the rules by which a receiver
//! rejects a frame (and the names of those reasons), and the reply's diagnostics payload.
//! Does not own: how bytes are moved (the firmware's UART driver, the host's QEMU link),
//! what the controller computes from a state, or how a state becomes the controller's and
//! its report a reply (the crate's `walking` module).
//!
//! One concern per file, re-exported here flat: `payload.rs` (what each frame carries),
//! `bytes.rs` (the little-endian field reader and writer), `crc.rs`, `cobs.rs`, `frame.rs`
//! (one frame: encode, parse, the reasons to reject it) and `decoder.rs` (the receiving
//! stream: resynchronisation, sequence order, the rejection count).
//!
//! # Frame layout
//!
//! A frame is `COBS(header ‖ payload ‖ crc) ‖ 0x00`. Before COBS encoding:
//!
//! | offset | bytes | field |
//! |---|---|---|
//! | 0 | 1 | kind: [`State::KIND`] (`0x53`, host → MCU) or [`Reply::KIND`] (`0x52`, MCU → host) |
//! | 1 | 2 | payload length, `u16` little-endian |
//! | 3 | 4 | sequence number, `u32` little-endian (each sender counts its own frames) |
//! | 7 | `length` | payload ([`State`] or [`Reply`]) |
//! | 7 + length | 4 | CRC-32 (ISO-HDLC: reflected 0x04C11DB7, init and xor-out `0xFFFF_FFFF`) of bytes `0 .. 7 + length`, little-endian |
//!
//! Every `f64` is its IEEE-754 bits in little-endian order, so both sides see bit-identical
//! values (NaN payloads included); every integer is little-endian.
//!
//! COBS removes every 0x00 from the frame, so a 0x00 on the wire always ends a frame: after
//! garbage, a lost byte or a restart the receiver is back in step at the next 0x00. Runs of
//! 0x00 (empty frames) are idle line and ignored.
//!
//! # Rejection
//!
//! A [`Decoder`] hands a frame's payload on only if it decodes, is long enough, has the right
//! CRC, kind and length, its enumerated fields hold known codes, and its sequence number is
//! newer than the last accepted one (serial-number order, so the counter may wrap). Anything
//! else is a [`Rejection`], counted, and its bytes are dropped: a rejected frame is never
//! acted on.

mod bytes;
mod cobs;
mod crc;
mod decoder;
mod frame;
mod payload;
#[cfg(test)]
mod samples;

pub use bytes::{Reader, Writer};
pub use cobs::{cobs_decode, cobs_encode};
pub use crc::crc32;
pub use decoder::{Decoder, Event};
pub use frame::{Rejection, WireFrame, encode, parse};
pub use payload::{ControlStatus, Diagnostics, Payload, QpStatus, Reply, State, TickCost};

/// Bytes before the payload: kind, length, sequence.
pub const HEADER_LEN: usize = 7;
/// Bytes of the CRC-32 after the payload.
pub const CRC_LEN: usize = 4;
/// The largest frame before COBS encoding (header, payload and CRC) any receiver accepts.
pub const MAX_RAW: usize = 256;
/// The largest COBS-encoded frame, without its delimiter: COBS adds one byte per 254 and
/// one more.
pub const MAX_ENCODED: usize = MAX_RAW + MAX_RAW / 254 + 2;
/// The largest frame on the wire, delimiter included.
pub const MAX_WIRE: usize = MAX_ENCODED + 1;
/// The byte that ends every frame.
pub const DELIMITER: u8 = 0x00;

/// Joint-space coordinates on the wire: (p_x, p_z, θ_sf, θ_sa, θ_sk, θ_sh, θ_nsh, θ_nsk, θ_nsa),
/// the model's ([`controller::biped::DOF`]).
pub const COORDINATES: usize = controller::biped::DOF;
/// Actuated joints, one torque each on the wire: the model's.
pub use controller::biped::JOINTS;
