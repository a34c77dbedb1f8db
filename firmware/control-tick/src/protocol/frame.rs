//! One frame: [`encode`] turns a payload and its sequence number into the bytes on the wire
//! (header, payload, CRC, COBS, delimiter), [`parse`] checks a decoded frame and reads its
//! payload back, and [`Rejection`] names every reason a frame is dropped.
//!
//! Owns: the header's layout, what the CRC covers, and the checks of one frame in isolation
//! (length, CRC, kind, the payload's own length and codes). Does not own: the stream a frame
//! arrives in, the sequence order or the rejection count ([`Decoder`](super::Decoder)).

use core::fmt;

use heapless::Vec;

use super::bytes::{Reader, Writer};
use super::cobs::cobs_encode;
use super::crc::crc32;
use super::payload::Payload;
use super::{CRC_LEN, DELIMITER, HEADER_LEN, MAX_RAW, MAX_WIRE};

/// Why a receiver dropped a frame. The discriminant is the wire code (0 means "none").
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u8)]
#[non_exhaustive]
pub enum Rejection {
    /// The bytes between two delimiters are not valid COBS.
    Encoding = 1,
    /// Too few bytes for a header and a CRC.
    Short = 2,
    /// More bytes arrived before a delimiter than any frame can have.
    Oversized = 3,
    /// The CRC does not match: the frame was corrupted.
    Crc = 4,
    /// The kind byte is not the one this receiver expects.
    Kind = 5,
    /// The length field disagrees with the bytes received or with the kind's payload length.
    Length = 6,
    /// An enumerated field holds an unknown code.
    Field = 7,
    /// The sequence number is not newer than the last accepted frame's (a repeat or a
    /// frame that arrived late).
    OutOfOrder = 8,
}

impl Rejection {
    /// The rejection for a wire code, if it is one.
    #[must_use]
    pub const fn from_code(code: u8) -> Option<Self> {
        match code {
            1 => Some(Self::Encoding),
            2 => Some(Self::Short),
            3 => Some(Self::Oversized),
            4 => Some(Self::Crc),
            5 => Some(Self::Kind),
            6 => Some(Self::Length),
            7 => Some(Self::Field),
            8 => Some(Self::OutOfOrder),
            _ => None,
        }
    }
}

impl fmt::Display for Rejection {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Self::Encoding => "invalid COBS encoding",
            Self::Short => "frame shorter than header and CRC",
            Self::Oversized => "frame longer than the largest accepted",
            Self::Crc => "CRC mismatch",
            Self::Kind => "unexpected frame kind",
            Self::Length => "length field disagrees with the frame",
            Self::Field => "unknown code in an enumerated field",
            Self::OutOfOrder => "sequence number not newer than the last accepted",
        })
    }
}

/// One frame, ready to send: COBS-encoded, delimiter included.
pub type WireFrame = Vec<u8, MAX_WIRE>;

/// Encodes `payload` as a complete frame with `sequence`, delimiter included.
///
/// Cannot fail for a payload that writes its `LEN` bytes: the sizes are checked when this
/// function is compiled for `P`. (Were a payload to write more, the frame would come out
/// empty, which every receiver ignores as idle line.)
#[must_use]
pub fn encode<P: Payload>(sequence: u32, payload: &P) -> WireFrame {
    const {
        assert!(HEADER_LEN + P::LEN + CRC_LEN <= MAX_RAW);
        assert!(P::LEN <= u16::MAX as usize);
    }
    let mut raw = [0u8; MAX_RAW];
    let mut w = Writer::new(&mut raw);
    w.u8(P::KIND);
    w.u16(P::LEN as u16);
    w.u32(sequence);
    payload.write(&mut w);
    let body_len = w.len();
    let overflow = w.overflowed();
    let crc = crc32(raw.get(..body_len).unwrap_or(&[]));
    let mut w = Writer::new(raw.get_mut(body_len..).unwrap_or(&mut []));
    w.u32(crc);
    let crc_fits = !w.overflowed();
    let mut frame = WireFrame::new();
    let encoded = cobs_encode(raw.get(..body_len + CRC_LEN).unwrap_or(&[]), &mut frame);
    if overflow || !crc_fits || !encoded || frame.push(DELIMITER).is_err() {
        frame.clear();
    }
    frame
}

/// Checks one decoded frame (header ‖ payload ‖ CRC) and reads its payload; the sequence
/// order is the [`Decoder`](super::Decoder)'s business.
pub fn parse<P: Payload>(raw: &[u8]) -> Result<(u32, P), Rejection> {
    if raw.len() < HEADER_LEN + CRC_LEN {
        return Err(Rejection::Short);
    }
    let (body, crc) = raw.split_at(raw.len() - CRC_LEN);
    if crc32(body) != Reader::new(crc).u32() {
        return Err(Rejection::Crc);
    }
    let mut r = Reader::new(body);
    if r.u8() != P::KIND {
        return Err(Rejection::Kind);
    }
    let length = usize::from(r.u16());
    let sequence = r.u32();
    if length != P::LEN || body.len() != HEADER_LEN + length {
        return Err(Rejection::Length);
    }
    let payload = P::read(&mut r).ok_or(Rejection::Field)?;
    if r.overran() || r.position() != body.len() {
        // Only a payload whose read disagrees with its LEN gets here.
        return Err(Rejection::Length);
    }
    Ok((sequence, payload))
}

#[cfg(test)]
mod tests {
    use super::super::cobs::cobs_decode;
    use super::super::payload::State;
    use super::super::samples::{payload_bytes, state};
    use super::*;

    #[test]
    fn frame_layout_is_as_documented() {
        let frame = encode(0x0102_0304, &state(5));
        assert_eq!(frame.last(), Some(&0));
        assert!(frame[..frame.len() - 1].iter().all(|&b| b != 0));
        let mut raw = [0u8; MAX_RAW];
        let n = cobs_decode(&frame[..frame.len() - 1], &mut raw).unwrap();
        assert_eq!(n, HEADER_LEN + State::LEN + CRC_LEN);
        assert_eq!(raw[0], 0x53);
        assert_eq!(u16::from_le_bytes([raw[1], raw[2]]) as usize, State::LEN);
        assert_eq!(&raw[3..7], &[4, 3, 2, 1]);
        assert_eq!(&raw[7..7 + State::LEN], &payload_bytes(&state(5))[..]);
        let crc = u32::from_le_bytes(raw[n - 4..n].try_into().unwrap());
        assert_eq!(crc, crc32(&raw[..n - 4]));
    }
}
