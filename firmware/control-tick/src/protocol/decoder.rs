//! The receiving end of a link: a [`Decoder`] takes bytes one at a time, cuts them into
//! frames at each delimiter, and reports each frame as an [`Event`]: accepted (its sequence
//! number newer than the last) or rejected, with the reason, counted.
//!
//! Owns: the receive buffer (one encoded frame), resynchronisation after garbage, the serial-
//! number order of sequence numbers and the rejection count. Does not own: the checks of a
//! frame in isolation ([`parse`]) or what is done with an accepted payload.

use core::marker::PhantomData;

use heapless::Vec;

use super::cobs::cobs_decode;
use super::frame::{Rejection, parse};
use super::payload::Message;
use super::{DELIMITER, MAX_ENCODED, MAX_RAW};

/// What a [`Decoder`] made of a completed frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Event<P> {
    /// A frame passed every check: act on it.
    Accepted {
        /// Its sequence number.
        sequence: u32,
        /// Its payload.
        payload: P,
    },
    /// A frame was dropped, for this reason; it has been counted.
    Rejected(Rejection),
}

/// The receiving end for frames of message `P` (one payload, or a choice by kind such as
/// [`Uplink`](super::Uplink)): feed it bytes as they arrive, one at a time,
/// and it reports each frame when its delimiter arrives. Constant memory (one encoded frame),
/// no allocation, constant work per byte except at a delimiter.
pub struct Decoder<P> {
    buf: Vec<u8, MAX_ENCODED>,
    overflowed: bool,
    last_sequence: Option<u32>,
    rejected: u32,
    last_rejection: Option<Rejection>,
    payload: PhantomData<P>,
}

impl<P: Message> Default for Decoder<P> {
    fn default() -> Self {
        Self::new()
    }
}

impl<P: Message> Decoder<P> {
    /// A decoder that has seen nothing.
    #[must_use]
    pub const fn new() -> Self {
        Self {
            buf: Vec::new(),
            overflowed: false,
            last_sequence: None,
            rejected: 0,
            last_rejection: None,
            payload: PhantomData,
        }
    }

    /// Frames rejected so far (saturating).
    #[must_use]
    pub fn rejected(&self) -> u32 {
        self.rejected
    }

    /// Why the most recent rejected frame was rejected.
    #[must_use]
    pub fn last_rejection(&self) -> Option<Rejection> {
        self.last_rejection
    }

    /// The sequence number of the last accepted frame.
    #[must_use]
    pub fn last_sequence(&self) -> Option<u32> {
        self.last_sequence
    }

    /// Takes one received byte; at a delimiter that ends a non-empty frame, says what the
    /// frame was.
    pub fn push(&mut self, byte: u8) -> Option<Event<P>> {
        if byte != DELIMITER {
            if !self.overflowed && self.buf.push(byte).is_err() {
                // Drop everything up to the next delimiter, then report once.
                self.overflowed = true;
            }
            return None;
        }
        if self.buf.is_empty() && !self.overflowed {
            return None;
        }
        let event = match self.finish() {
            Ok((sequence, payload)) => Event::Accepted { sequence, payload },
            Err(why) => {
                self.rejected = self.rejected.saturating_add(1);
                self.last_rejection = Some(why);
                Event::Rejected(why)
            }
        };
        self.buf.clear();
        self.overflowed = false;
        Some(event)
    }

    /// Out of line, so that the decoded frame's buffer (`MAX_RAW` bytes) is on the stack only
    /// while the frame is parsed, not under the tick a server runs on the payload next (the
    /// firmware's deepest stack).
    #[inline(never)]
    fn finish(&mut self) -> Result<(u32, P), Rejection> {
        if self.overflowed {
            return Err(Rejection::Oversized);
        }
        let mut raw = [0u8; MAX_RAW];
        let len = cobs_decode(&self.buf, &mut raw).ok_or(Rejection::Encoding)?;
        let (sequence, payload) = parse::<P>(raw.get(..len).unwrap_or(&[]))?;
        if let Some(last) = self.last_sequence {
            // Serial-number order (RFC 1982): newer means ahead by less than half the range.
            if (sequence.wrapping_sub(last) as i32) <= 0 {
                return Err(Rejection::OutOfOrder);
            }
        }
        self.last_sequence = Some(sequence);
        Ok((sequence, payload))
    }
}

#[cfg(test)]
mod tests {
    use super::super::payload::{Command, Payload, Uplink};
    use super::super::reply::Reply;
    use super::super::samples::{feed, payload_bytes, reply, sensor_frame, wire};
    use super::super::{MAX_ENCODED, encode};
    use super::*;
    use controller::robot::SensorFrame;

    fn sensor(k: u32) -> Uplink {
        Uplink::Sensor(sensor_frame(k))
    }

    #[test]
    fn f64_fields_are_little_endian_bits() {
        let mut s = sensor_frame(0);
        s.time = 1.0;
        s.contact[0].heel = f64::from_bits(0x7FF8_0000_0000_1234);
        let bytes = payload_bytes(&s);
        assert_eq!(&bytes[4..12], &1.0f64.to_bits().to_le_bytes());
        assert_eq!(&bytes[85..93], &[0x34, 0x12, 0, 0, 0, 0, 0xF8, 0x7F]);
        let mut d = Decoder::<Uplink>::new();
        let events = feed(&mut d, &encode(1, &s));
        let Event::Accepted {
            payload: Uplink::Sensor(payload),
            ..
        } = events[0]
        else {
            panic!("{events:?}")
        };
        assert_eq!(payload.contact[0].heel.to_bits(), 0x7FF8_0000_0000_1234);
    }

    #[test]
    fn round_trip_both_directions() {
        let mut d = Decoder::<Uplink>::new();
        for k in 1..50 {
            let events = feed(&mut d, &encode(k, &sensor_frame(k)));
            assert_eq!(
                events,
                [Event::Accepted {
                    sequence: k,
                    payload: sensor(k)
                }]
            );
        }
        assert_eq!(
            feed(&mut d, &encode(50, &Command::Reset)),
            [Event::Accepted {
                sequence: 50,
                payload: Uplink::Command(Command::Reset)
            }]
        );
        assert_eq!(d.rejected(), 0);
        let mut d = Decoder::<Reply>::new();
        assert_eq!(
            feed(&mut d, &encode(9, &reply())),
            [Event::Accepted {
                sequence: 9,
                payload: reply()
            }]
        );
    }

    #[test]
    fn every_rejection_is_counted_and_named() {
        let good = payload_bytes(&sensor_frame(1));
        let n = SensorFrame::LEN as u16;
        let mut d = Decoder::<Uplink>::new();
        let expect = |d: &mut Decoder<Uplink>, bytes: &[u8], why: Rejection, count: u32| {
            assert_eq!(feed(d, bytes), [Event::Rejected(why)], "{why:?}");
            assert_eq!(d.rejected(), count);
            assert_eq!(d.last_rejection(), Some(why));
        };
        // A zero code byte cannot appear inside COBS data; 0x05 promises four more bytes.
        expect(&mut d, &[0x05, 0x11, 0x00], Rejection::Encoding, 1);
        // Valid COBS, but only 3 bytes: no room for a header and a CRC.
        expect(&mut d, &[0x04, 0x53, 0x01, 0x02, 0x00], Rejection::Short, 2);
        // More than MAX_ENCODED non-zero bytes before the delimiter.
        let mut long = std::vec![0x07u8; MAX_ENCODED + 10];
        long.push(0);
        expect(&mut d, &long, Rejection::Oversized, 3);
        // One payload bit flipped after the CRC was computed.
        let mut corrupted = encode(2, &sensor_frame(1)).to_vec();
        corrupted[20] ^= 0x04;
        expect(&mut d, &corrupted, Rejection::Crc, 4);
        // A reply sent where a sensor frame or command is expected.
        expect(&mut d, &encode(3, &reply()), Rejection::Kind, 5);
        // Length field one short of the payload actually sent; and payload truncated.
        expect(&mut d, &wire(0x53, n - 1, 4, &good), Rejection::Length, 6);
        expect(
            &mut d,
            &wire(0x53, n, 5, &good[..good.len() - 8]),
            Rejection::Length,
            7,
        );
        // An oversized payload that still fits the buffer.
        let mut padded = good.clone();
        padded.extend_from_slice(&[1; 8]);
        expect(&mut d, &wire(0x53, n + 8, 6, &padded), Rejection::Length, 8);
        // A command of an unknown code; a frame of another version.
        expect(&mut d, &wire(0x43, 1, 7, &[9]), Rejection::Field, 9);
        let mut other = encode(8, &sensor_frame(1)).to_vec();
        let mut raw = [0u8; 512];
        let len = super::super::cobs_decode(&other[..other.len() - 1], &mut raw).unwrap();
        raw[1] = 3;
        let crc = super::super::crc32(&raw[..len - 4]);
        raw[len - 4..len].copy_from_slice(&crc.to_le_bytes());
        let mut cobs = heapless::Vec::<u8, 1024>::new();
        assert!(super::super::cobs_encode(&raw[..len], &mut cobs));
        other = cobs.to_vec();
        other.push(0);
        expect(&mut d, &other, Rejection::Version, 10);
        assert_eq!(d.last_sequence(), None, "nothing was accepted yet");
        // Accept 10, then a repeat of 10 and a late 9 are out of order; 11 is fine.
        let ok = feed(&mut d, &encode(10, &sensor_frame(10)));
        assert!(matches!(ok[..], [Event::Accepted { sequence: 10, .. }]));
        expect(
            &mut d,
            &encode(10, &sensor_frame(10)),
            Rejection::OutOfOrder,
            11,
        );
        expect(
            &mut d,
            &encode(9, &Command::Reset),
            Rejection::OutOfOrder,
            12,
        );
        let ok = feed(&mut d, &encode(11, &Command::Reset));
        assert!(matches!(ok[..], [Event::Accepted { sequence: 11, .. }]));
        assert_eq!(d.rejected(), 12);
        // An unknown status code in a reply (the answer byte).
        let mut r = payload_bytes(&reply());
        r[4] = 200;
        let mut dr = Decoder::<Reply>::new();
        assert_eq!(
            feed(&mut dr, &wire(0x52, Reply::LEN as u16, 1, &r)),
            [Event::Rejected(Rejection::Field)]
        );
        // A sensor frame where a reply is expected.
        assert_eq!(
            feed(&mut dr, &encode(2, &sensor_frame(2))),
            [Event::Rejected(Rejection::Kind)]
        );
    }

    #[test]
    fn sequence_order_survives_wrap_around() {
        let mut d = Decoder::<Uplink>::new();
        for seq in [u32::MAX - 1, u32::MAX, 0, 1] {
            let events = feed(&mut d, &encode(seq, &sensor_frame(0)));
            assert!(matches!(events[..], [Event::Accepted { .. }]), "{seq}");
        }
        assert_eq!(
            feed(&mut d, &encode(u32::MAX, &sensor_frame(0))),
            [Event::Rejected(Rejection::OutOfOrder)]
        );
    }

    #[test]
    fn resynchronises_after_garbage() {
        let mut d = Decoder::<Uplink>::new();
        let mut bytes = std::vec![0x42u8, 0x17, 0xFF, 0x03];
        bytes.extend_from_slice(&encode(1, &sensor_frame(1))); // glued to the garbage: lost
        bytes.extend_from_slice(&[0, 0, 0]); // idle line: ignored
        bytes.extend_from_slice(&encode(2, &sensor_frame(2)));
        let events = feed(&mut d, &bytes);
        assert_eq!(events.len(), 2);
        assert!(matches!(events[0], Event::Rejected(_)));
        assert_eq!(
            events[1],
            Event::Accepted {
                sequence: 2,
                payload: sensor(2)
            }
        );
        assert_eq!(d.rejected(), 1);
    }

    #[test]
    fn every_single_bit_flip_is_rejected() {
        for frame in [encode(7, &sensor_frame(7)), encode(7, &Command::Reset)] {
            for byte in 0..frame.len() {
                for bit in 0..8 {
                    let mut bad = frame.to_vec();
                    bad[byte] ^= 1 << bit;
                    let mut d = Decoder::<Uplink>::new();
                    let events = feed(&mut d, &bad);
                    assert!(
                        events.iter().all(|e| matches!(e, Event::Rejected(_))),
                        "byte {byte} bit {bit}: {events:?}"
                    );
                    assert_eq!(d.last_sequence(), None);
                }
            }
        }
    }
}
