//! The framed binary protocol between the plant (host) and the robot loop (MCU): the byte
//! layout of every frame, its CRC and its framing, in one place both sides compile.
//!
//! Owns: the wire format (header with the protocol version, payloads, CRC-32, COBS), the
//! rules by which a receiver rejects a frame (and the names of those reasons), and the
//! reply's layout. Does not own: how bytes are moved (the firmware's UART driver, the host's
//! QEMU link), what the robot loop computes from a sensor frame, or how its output becomes a
//! reply (the crate's `robot` module).
//!
//! One concern per file, re-exported here flat: `payload.rs` (the traits, and what the host's
//! frames carry: the sensor frame, the command), `reply.rs` (what the MCU's reply carries),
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
//! | 0 | 1 | kind: `0x53` sensor frame or `0x43` command (host → MCU, [`Uplink`]), `0x52` reply (MCU → host, [`Reply`]) |
//! | 1 | 1 | protocol version, [`VERSION`] |
//! | 2 | 2 | payload length, `u16` little-endian |
//! | 4 | 4 | sequence number, `u32` little-endian (each sender counts its own frames) |
//! | 8 | `length` | payload |
//! | 8 + length | 4 | CRC-32 (ISO-HDLC: reflected 0x04C11DB7, init and xor-out `0xFFFF_FFFF`) of bytes `0 .. 8 + length`, little-endian |
//!
//! | kind | payload | bytes |
//! |---|---|---|
//! | `0x53` | the robot loop's `SensorFrame` (sequence, time, six encoder counts, flags, six rates, four loads, the IMU): see its [`Payload`] impl | 133 |
//! | `0x43` | a [`Command`]: `1` reset, `2` stand, `3` walk | 1 |
//! | `0x52` | a [`Reply`]: echo, [`Answer`], the [`TickOutput`] (motor torques, [`LoopStatus`], [`Diagnostics`], [`LoopDiagnostics`]), rejections, [`TickCost`] | 261 |
//!
//! Every `f64` is its IEEE-754 bits in little-endian order, so both sides see bit-identical
//! values (NaN payloads included); every integer is little-endian.
//!
//! COBS removes every 0x00 from the frame, so a 0x00 on the wire always ends a frame: after
//! garbage, a lost byte or a restart the receiver is back in step at the next 0x00. Runs of
//! 0x00 (empty frames) are idle line and ignored.
//!
//! # Versions
//!
//! This is version 2. Version 1 (a state frame of q, q̇, step and q⁺ for the walking
//! controller; torques in joint order back) had no version byte: its length's low byte stands
//! where the version is, so a version-1 frame is refused here as [`Rejection::Version`], and a
//! version-1 receiver reads this version's frames with a length field of 2 + 256 × (the low
//! byte of the length) and refuses them as its length rejection. Any later version changes
//! [`VERSION`]; a host and a firmware of different versions refuse each other's every frame,
//! count it and say so in the reply.
//!
//! # Rejection
//!
//! A [`Decoder`] hands a frame's payload on only if it decodes, is long enough, has the right
//! CRC, version, kind and length, its fields hold values their layout allows, and its
//! sequence number is newer than the last accepted one (serial-number order, so the counter
//! may wrap). Anything else is a [`Rejection`], counted, and its bytes are dropped: a
//! rejected frame is never acted on.

mod bytes;
mod cobs;
mod crc;
mod decoder;
mod frame;
mod payload;
mod reply;
#[cfg(test)]
mod samples;

pub use bytes::{Reader, Writer};
pub use cobs::{cobs_decode, cobs_encode};
pub use crc::crc32;
pub use decoder::{Decoder, Event};
pub use frame::{Rejection, WireFrame, encode, parse};
pub use payload::{Command, Message, Payload, Uplink};
pub use reply::{
    Answer, ControlStatus, Diagnostics, FootState, FrameCheck, LoopDiagnostics, LoopStatus,
    QpStatus, Reply, TickCost, TickOutput,
};

/// The protocol's version, the header's second byte: frames of any other are refused
/// ([`Rejection::Version`]).
pub const VERSION: u8 = 2;
/// Bytes before the payload: kind, version, length, sequence.
pub const HEADER_LEN: usize = 8;
/// Bytes of the CRC-32 after the payload.
pub const CRC_LEN: usize = 4;
/// The largest frame before COBS encoding (header, payload and CRC) any receiver accepts:
/// the reply's.
pub const MAX_RAW: usize = HEADER_LEN + max(<Reply as Payload>::LEN, Uplink::MAX_LEN) + CRC_LEN;
/// The largest COBS-encoded frame, without its delimiter: COBS adds one byte per 254 and
/// one more.
pub const MAX_ENCODED: usize = MAX_RAW + MAX_RAW / 254 + 2;
/// The largest frame on the wire, delimiter included.
pub const MAX_WIRE: usize = MAX_ENCODED + 1;
/// The byte that ends every frame.
pub const DELIMITER: u8 = 0x00;

/// Motors, one torque, count and rate each on the wire: the robot's
/// ([`controller::robot::MOTORS`]).
pub use controller::robot::MOTORS;

const fn max(a: usize, b: usize) -> usize {
    if a > b { a } else { b }
}
