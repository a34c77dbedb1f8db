//! One frame: [`encode`] turns a message and its sequence number into the bytes on the wire
//! (header, payload, CRC, COBS, delimiter), [`parse`] checks a decoded frame and reads its
//! payload back, and [`Rejection`] names every reason a frame is dropped.
//!
//! Owns: the header's layout, what the CRC covers, and the checks of one frame in isolation
//! (length, CRC, protocol version, kind, the payload's own length and codes). Does not own:
//! the stream a frame arrives in, the sequence order or the rejection count
//! ([`Decoder`](super::Decoder)).

use core::fmt;

use heapless::Vec;

use super::bytes::{Reader, Writer};
use super::cobs::cobs_encode;
use super::crc::crc32;
use super::payload::Message;
use super::{CRC_LEN, DELIMITER, HEADER_LEN, MAX_RAW, MAX_WIRE, VERSION};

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
    /// A field holds a value its layout does not allow: an unknown code, a reserved bit
    /// set, an absent reading's bytes not zero.
    Field = 7,
    /// The sequence number is not newer than the last accepted frame's (a repeat or a
    /// frame that arrived late).
    OutOfOrder = 8,
    /// The frame is of another protocol version ([`VERSION`] is this one's): the peer was
    /// built from other sources.
    Version = 9,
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
            9 => Some(Self::Version),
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
            Self::Field => "a field holds a value its layout does not allow",
            Self::OutOfOrder => "sequence number not newer than the last accepted",
            Self::Version => "another protocol version",
        })
    }
}

/// One frame, ready to send: COBS-encoded, delimiter included.
pub type WireFrame = Vec<u8, MAX_WIRE>;

/// Encodes `message` as a complete frame with `sequence`, delimiter included.
///
/// Cannot fail for a message that writes its payload's length: the sizes are checked when
/// this function is compiled for `M`. (Were a message to write another length, the frame
/// would come out empty, which every receiver ignores as idle line.)
#[must_use]
pub fn encode<M: Message>(sequence: u32, message: &M) -> WireFrame {
    const {
        assert!(HEADER_LEN + M::MAX_LEN + CRC_LEN <= MAX_RAW);
        assert!(M::MAX_LEN <= u16::MAX as usize);
    }
    let kind = message.frame_kind();
    let length = M::payload_length(kind).unwrap_or(usize::MAX);
    let mut raw = [0u8; MAX_RAW];
    let mut w = Writer::new(&mut raw);
    w.u8(kind);
    w.u8(VERSION);
    w.u16(length as u16);
    w.u32(sequence);
    message.write_payload(&mut w);
    let body_len = w.len();
    let wrong = w.overflowed() || body_len != HEADER_LEN.saturating_add(length);
    let crc = crc32(raw.get(..body_len).unwrap_or(&[]));
    let mut w = Writer::new(raw.get_mut(body_len..).unwrap_or(&mut []));
    w.u32(crc);
    let crc_fits = !w.overflowed();
    let mut frame = WireFrame::new();
    let encoded = cobs_encode(raw.get(..body_len + CRC_LEN).unwrap_or(&[]), &mut frame);
    if wrong || !crc_fits || !encoded || frame.push(DELIMITER).is_err() {
        frame.clear();
    }
    frame
}

/// Checks one decoded frame (header ‖ payload ‖ CRC) and reads its payload; the sequence
/// order is the [`Decoder`](super::Decoder)'s business.
///
/// The checks, in order: long enough for a header and a CRC, the CRC, the protocol version
/// (a frame of another version means nothing past its CRC), the kind, the length field
/// against the kind's payload and the bytes received, the payload's fields.
pub fn parse<M: Message>(raw: &[u8]) -> Result<(u32, M), Rejection> {
    if raw.len() < HEADER_LEN + CRC_LEN {
        return Err(Rejection::Short);
    }
    let (body, crc) = raw.split_at(raw.len() - CRC_LEN);
    if crc32(body) != Reader::new(crc).u32() {
        return Err(Rejection::Crc);
    }
    let mut r = Reader::new(body);
    let kind = r.u8();
    if r.u8() != VERSION {
        return Err(Rejection::Version);
    }
    let expected = M::payload_length(kind).ok_or(Rejection::Kind)?;
    let length = usize::from(r.u16());
    let sequence = r.u32();
    if length != expected || body.len() != HEADER_LEN + length {
        return Err(Rejection::Length);
    }
    let message = M::read_payload(kind, &mut r).ok_or(Rejection::Field)?;
    if r.overran() || r.position() != body.len() {
        // Only a payload whose read disagrees with its LEN gets here.
        return Err(Rejection::Length);
    }
    Ok((sequence, message))
}

#[cfg(test)]
mod tests {
    use super::super::cobs::cobs_decode;
    use super::super::payload::{Command, Payload, Uplink};
    use super::super::samples::{payload_bytes, sensor_frame};
    use super::*;
    use controller::robot::SensorFrame;

    fn raw_of(frame: &[u8]) -> std::vec::Vec<u8> {
        let mut raw = [0u8; MAX_RAW];
        let n = cobs_decode(&frame[..frame.len() - 1], &mut raw).unwrap();
        raw[..n].to_vec()
    }

    #[test]
    fn frame_layout_is_as_documented() {
        let frame = encode(0x0102_0304, &sensor_frame(5));
        assert_eq!(frame.last(), Some(&0));
        assert!(frame[..frame.len() - 1].iter().all(|&b| b != 0));
        let raw = raw_of(&frame);
        let n = raw.len();
        assert_eq!(n, HEADER_LEN + SensorFrame::LEN + CRC_LEN);
        assert_eq!(HEADER_LEN, 8);
        assert_eq!(raw[0], 0x53);
        assert_eq!(raw[1], VERSION);
        assert_eq!(VERSION, 2);
        assert_eq!(
            u16::from_le_bytes([raw[2], raw[3]]) as usize,
            SensorFrame::LEN
        );
        assert_eq!(&raw[4..8], &[4, 3, 2, 1]);
        assert_eq!(
            &raw[8..8 + SensorFrame::LEN],
            &payload_bytes(&sensor_frame(5))[..]
        );
        let crc = u32::from_le_bytes(raw[n - 4..n].try_into().unwrap());
        assert_eq!(crc, crc32(&raw[..n - 4]));
    }

    #[test]
    fn an_uplink_encodes_as_its_payload_does() {
        let frame = sensor_frame(2);
        assert_eq!(encode(7, &Uplink::Sensor(frame)), encode(7, &frame));
        assert_eq!(
            encode(8, &Uplink::Command(Command::Reset)),
            encode(8, &Command::Reset)
        );
        let raw = raw_of(&encode(8, &Command::Reset));
        assert_eq!(raw[..9], [0x43, VERSION, 1, 0, 8, 0, 0, 0, 1]);
        assert_eq!(
            parse::<Uplink>(&raw),
            Ok((8, Uplink::Command(Command::Reset)))
        );
        assert_eq!(parse::<SensorFrame>(&raw), Err(Rejection::Kind));
    }

    /// `raw` with byte `at` set to `value` and the CRC made right again.
    fn patched(raw: &[u8], at: usize, value: u8) -> std::vec::Vec<u8> {
        let mut out = raw.to_vec();
        out[at] = value;
        let n = out.len();
        let crc = crc32(&out[..n - 4]);
        out[n - 4..].copy_from_slice(&crc.to_le_bytes());
        out
    }

    #[test]
    fn another_protocol_version_is_refused_before_anything_else_is_read() {
        let raw = raw_of(&encode(3, &sensor_frame(3)));
        assert!(parse::<Uplink>(&raw).is_ok());
        for version in [0, 1, 3, 0xFF] {
            assert_eq!(
                parse::<Uplink>(&patched(&raw, 1, version)),
                Err(Rejection::Version),
                "{version}"
            );
        }
        // Even with an unknown kind: the kinds of another version mean nothing here.
        let other = patched(&patched(&raw, 0, 0x99), 1, 3);
        assert_eq!(parse::<Uplink>(&other), Err(Rejection::Version));
        // Version 1 had no version byte: its length's low byte stands there.
        let mut v1 = std::vec![0x53u8];
        v1.extend_from_slice(&228u16.to_le_bytes());
        v1.extend_from_slice(&1u32.to_le_bytes());
        v1.extend_from_slice(&[0u8; 228]);
        let crc = crc32(&v1);
        v1.extend_from_slice(&crc.to_le_bytes());
        assert_eq!(parse::<Uplink>(&v1), Err(Rejection::Version));
        // And a version-1 receiver reads this version's length as [2, 133]: 0x8502 bytes.
        assert_ne!(
            u16::from_le_bytes([raw[1], raw[2]]) as usize,
            SensorFrame::LEN
        );
    }

    #[test]
    fn a_payload_with_an_unknown_code_is_a_field_rejection() {
        let raw = raw_of(&encode(9, &Command::Reset));
        assert_eq!(
            parse::<Uplink>(&patched(&raw, HEADER_LEN, 4)),
            Err(Rejection::Field)
        );
        assert_eq!(Command::LEN, 1);
    }
}
